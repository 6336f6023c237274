"""The effects registry: every physical effect a scene can switch on, with its equation and source.

An effect is one documented unit (a drag law, a contact law, rolling friction, Saffman lift, ...):
its name, the group it belongs to (a group such as ``drag`` takes at most one member), the models it
applies to, its equation with the source's equation number, and its parameters with units and
defaults. A scene lists the effects it wants under ``[effects.NAME]``; engines build only those.
Unknown or conflicting effects and unknown or invalid parameters fail here, before any meshing,
with a message naming the key.
"""
from dataclasses import MISSING, dataclass, field

from meshes.parameter_fields import declared_fields

from ..errors import SceneError
from . import rules
from .schema import coerce

MODELS = ("tfm", "dem")


@dataclass(frozen=True)
class Param:
    name: str
    unit: str
    default: float
    doc: str
    rule: object = None
    kind: type = float
    source: object = field(default=None, compare=False)
    """The engine's dataclass field this parameter is declared by (declared_params), or None."""


def declared_params(cls, *names) -> tuple:
    """The Params of an engine class's declared fields (meshes.parameter_fields.declared; only
    ``names`` if given): name, unit, default, doc and rule are the field's, or its scene form's where
    the scene gives the parameter otherwise; the field is the Param's ``source``."""
    return tuple(_declared_param(f) for f in declared_fields(cls, *names))


def _declared_param(f) -> Param:
    meta, scene = f.metadata, f.metadata["scene"]
    default = scene.get("default", f.default)
    if default is MISSING or default is None:
        raise TypeError(f"{f.name}: an effect parameter needs a default (the field's or its scene form's)")
    return Param(scene.get("name", f.name), scene.get("unit", meta["unit"]), default, scene.get("doc", meta["doc"]),
                 rules.declared(meta["rule"]), source=f)


@dataclass(frozen=True)
class Effect:
    name: str
    group: str
    models: tuple
    equation: str
    source: str
    doc: str
    params: tuple = ()
    requires: tuple = ()

    def param(self, name):
        return next(p for p in self.params if p.name == name)


@dataclass(frozen=True)
class Group:
    name: str
    doc: str
    required_for: tuple = ()   # models for which exactly one member must be chosen


@dataclass
class Registry:
    groups: dict = field(default_factory=dict)
    effects: dict = field(default_factory=dict)

    def add_group(self, group: Group):
        self.groups[group.name] = group

    def add(self, effect: Effect):
        if effect.group not in self.groups:
            raise KeyError(f"effect {effect.name}: undeclared group {effect.group}")
        if effect.name in self.effects:
            raise KeyError(f"effect {effect.name} declared twice")
        self.effects[effect.name] = effect

    def members(self, group: str):
        return [e for e in self.effects.values() if e.group == group]


@dataclass(frozen=True)
class Chosen:
    """An effect a scene switched on, with every parameter resolved (defaults filled in)."""
    effect: Effect
    values: dict

    @property
    def name(self):
        return self.effect.name

    def __getitem__(self, param):
        return self.values[param]


def resolve(registry: Registry, table: dict, models) -> dict:
    """Validate the scene's ``[effects]`` table for `models`; return {name: Chosen}."""
    if not isinstance(table, dict):
        raise SceneError("effects", "must be a table of effect tables", table)
    chosen = {}
    for name, params in table.items():
        where = f"effects.{name}"
        if name not in registry.effects:
            raise SceneError(where, "unknown effect (see `spoutbed effects`)")
        if not isinstance(params, dict):
            raise SceneError(where, "must be a table of parameters ({} for the defaults)", params)
        chosen[name] = Chosen(registry.effects[name], _resolve_params(registry.effects[name], params, where))
    _check_groups(registry, chosen, models)
    return chosen


def _resolve_params(effect: Effect, params: dict, where: str) -> dict:
    known = {p.name: p for p in effect.params}
    for pname in params:
        if pname not in known:
            raise SceneError(f"{where}.{pname}", "unknown parameter (known: " + (", ".join(known) or "none") + ")")
    values = {}
    for p in effect.params:
        value = coerce(params.get(p.name, p.default), p.kind, f"{where}.{p.name}")
        if p.rule is not None and not p.rule.holds(value):
            raise SceneError(f"{where}.{p.name}", p.rule.text, value)
        values[p.name] = value
    return values


def _check_groups(registry: Registry, chosen: dict, models):
    by_group = {}
    for c in chosen.values():
        by_group.setdefault(c.effect.group, []).append(c.name)
    for group, names in by_group.items():
        if len(names) > 1:
            raise SceneError("effects", f"group '{group}' takes one effect, the scene chose {len(names)}: "
                             + ", ".join(names))
    for c in chosen.values():
        for need in c.effect.requires:
            if need not in chosen:
                raise SceneError(f"effects.{c.name}", f"requires effect '{need}' to be on as well")
    for model in models:
        for group in registry.groups.values():
            if model in group.required_for and not any(
                    model in c.effect.models for c in chosen.values() if c.effect.group == group.name):
                options = ", ".join(e.name for e in registry.members(group.name) if model in e.models)
                raise SceneError("effects", f"model '{model}' needs one '{group.name}' effect (one of: {options})")


def for_model(chosen: dict, model: str) -> dict:
    """The chosen effects that apply to `model`; the rest are not built for it and cost nothing."""
    return {n: c for n, c in chosen.items() if model in c.effect.models}
