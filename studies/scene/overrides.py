"""``--set section.key=value`` overrides, applied to the TOML table before validation.

The value is read as a TOML value (``2``, ``1.5e-3``, ``true``, ``["tfm"]``); anything that does
not parse as one is taken as a string, so ``--set geometry.base=v`` works. Effects are switched
with ``--set effects.NAME=on`` (defaults) or ``=off``, and tuned with ``effects.NAME.param=value``.
"""
import copy
import tomllib

from ..errors import SceneError


def parse_value(text: str):
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def parse_override(item: str):
    """'section.key=value' -> (['section', 'key'], value)."""
    if "=" not in item:
        raise SceneError("--set", "must look like section.key=value", item)
    path, _, text = item.partition("=")
    parts = [p.strip() for p in path.split(".")]
    if len(parts) < 2 or not all(parts):
        raise SceneError("--set", "must name section.key", item)
    return parts, parse_value(text.strip())


def apply_overrides(table: dict, overrides) -> dict:
    table = copy.deepcopy(table)
    for item in overrides:
        parts, value = parse_override(item)
        if parts[0] == "effects" and len(parts) == 2:
            effects = table.setdefault("effects", {})
            if value in ("off", False):
                effects.pop(parts[1], None)
            elif value in ("on", True):
                effects.setdefault(parts[1], {})
            else:
                raise SceneError(f"effects.{parts[1]}", "takes on or off (or set effects.NAME.param=value)", value)
            continue
        node = table
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise SceneError(".".join(parts), "does not name a table key")
        node[parts[-1]] = value
    return table
