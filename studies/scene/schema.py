"""Scene sections as dataclasses whose fields carry their unit, documentation and rule.

`key(...)` declares a field; `parse_section` turns a TOML table into the dataclass, refusing
unknown keys, wrong types and broken rules with a `SceneError` naming ``section.key``.
The same metadata generates docs/scene-keys.md, so the documentation cannot drift from the code.
"""
import dataclasses
import math
import typing

from ..errors import SceneError

REQUIRED = dataclasses.MISSING


def key(default=REQUIRED, *, unit="-", doc="", rule=None):
    """A scene key: default (or REQUIRED), SI unit, one-line documentation, value rule."""
    meta = {"unit": unit, "doc": doc, "rule": rule}
    if isinstance(default, list):
        return dataclasses.field(default_factory=lambda d=tuple(default): list(d), metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def _type_name(tp) -> str:
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(tp, str(tp))


def coerce(value, tp, where: str):
    """Check `value` against the annotated type `tp`, converting int to float where a float belongs."""
    origin = typing.get_origin(tp)
    if origin is typing.Union:  # Optional[X]
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return None if value is None else coerce(value, args[0], where)
    if origin is list:
        if not isinstance(value, list):
            raise SceneError(where, "must be a list", value)
        (item,) = typing.get_args(tp)
        return [coerce(v, item, f"{where}[{i}]") for i, v in enumerate(value)]
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SceneError(where, "must be a number", value)
        if not math.isfinite(value):
            raise SceneError(where, "must be a finite number", value)
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                return int(value)
            raise SceneError(where, "must be an integer", value)
        return value
    if tp is bool or tp is str:
        if not isinstance(value, tp):
            raise SceneError(where, f"must be {_type_name(tp)}", value)
        return value
    raise TypeError(f"unsupported scene key type {tp!r} at {where}")


def parse_section(cls, table, section: str):
    """Build dataclass `cls` from TOML `table`; every error names ``section.key`` and the rule."""
    if not isinstance(table, dict):
        raise SceneError(section, "must be a table", table)
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for name in table:
        if name not in fields:
            raise SceneError(f"{section}.{name}", "unknown key (known: " + ", ".join(fields) + ")")
    values = {}
    for name, f in fields.items():
        where = f"{section}.{name}"
        if name not in table:
            if f.default is REQUIRED and f.default_factory is REQUIRED:
                raise SceneError(where, "is required")
            continue
        value = coerce(table[name], hints[name], where)
        rule = f.metadata.get("rule")
        if rule is not None and value is not None and not rule.holds(value):
            raise SceneError(where, rule.text, value)
        values[name] = value
    return cls(**values)


def describe(cls):
    """(name, type, unit, default, doc, rule text) for every key of a section, for docs and `check`."""
    hints = typing.get_type_hints(cls)
    rows = []
    for f in dataclasses.fields(cls):
        if f.default is not REQUIRED:
            default = f.default
        elif f.default_factory is not REQUIRED:
            default = f.default_factory()
        else:
            default = "required"
        rule = f.metadata.get("rule")
        rows.append((f.name, hints[f.name], f.metadata.get("unit", "-"), default,
                     f.metadata.get("doc", ""), rule.text if rule else ""))
    return rows
