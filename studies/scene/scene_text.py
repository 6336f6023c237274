"""Plain-text views of a scene and of the effects registry, for the terminal and for docs."""
from ..citations import cite
from .derived import derived_quantities
from .scene import SECTIONS
from .schema import describe
from .toml_out import dumps


def resolved_table(scene) -> dict:
    """The scene with every default filled in, as a TOML-ready table."""
    import dataclasses
    table = {name: dataclasses.asdict(getattr(scene, name)) for name in SECTIONS}
    table["effects"] = {name: dict(c.values) for name, c in scene.effects.items()}
    return table


def unit_comments(scene) -> dict:
    notes = {}
    for name, cls in SECTIONS.items():
        for key, _, unit, *_ in describe(cls):
            if unit != "-":
                notes[f"{name}.{key}"] = unit
    for ename, c in scene.effects.items():
        for p in c.effect.params:
            if p.unit != "-":
                notes[f"effects.{ename}.{p.name}"] = p.unit
    return notes


def resolved_toml(scene) -> str:
    return dumps(resolved_table(scene), unit_comments(scene))


def check_text(scene) -> str:
    lines = [f"# scene {scene.name}: {scene.scene.title}", f"# source: {cite(scene.scene.source)}", "",
             resolved_toml(scene), "# derived quantities"]
    for d in derived_quantities(scene):
        value = f"{d.value:.6g}" if isinstance(d.value, float) else str(d.value)
        lines.append(f"#   {d.label:38s} {value:>12s} {d.unit:6s} {cite(d.note)}")
    return "\n".join(lines)


def effects_text(registry, model=None) -> str:
    lines = []
    for group in registry.groups.values():
        members = [e for e in registry.members(group.name) if model is None or model in e.models]
        if not members:
            continue
        need = f" (one required for {', '.join(group.required_for)})" if group.required_for else " (optional)"
        lines.append(f"{group.name}: {group.doc}{need}")
        for e in members:
            lines.append(f"  {e.name:32s} [{','.join(e.models)}] {cite(e.doc)}")
            lines.append(f"      {e.equation}")
            lines.append(f"      source: {cite(e.source)}")
            for p in e.params:
                lines.append(f"      {p.name} = {p.default!r} {p.unit}: {p.doc}")
            if e.requires:
                lines.append(f"      requires: {', '.join(e.requires)}")
        lines.append("")
    return "\n".join(lines).rstrip()
