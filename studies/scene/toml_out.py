"""Write a scene table back as TOML (the resolved scene `spoutbed check` prints and results carry)."""
import math


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v) or math.isnan(v):
            return {True: "inf", False: "-inf"}[v > 0] if math.isinf(v) else "nan"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} as TOML")


def dumps(table: dict, comments: dict | None = None) -> str:
    """TOML text of nested tables; `comments` maps 'section.key' to a trailing comment (units)."""
    comments = comments or {}
    lines = []

    def emit(prefix, node):
        scalars = {k: v for k, v in node.items() if not isinstance(v, dict)}
        tables = {k: v for k, v in node.items() if isinstance(v, dict)}
        if prefix and (scalars or not tables):
            lines.append(f"[{prefix}]")
        for k, v in scalars.items():
            if v is None:
                continue
            note = comments.get(f"{prefix}.{k}")
            lines.append(f"{k} = {_value(v)}" + (f"  # {note}" if note else ""))
        if prefix and (scalars or not tables):
            lines.append("")
        for k, v in tables.items():
            emit(f"{prefix}.{k}" if prefix else k, v)

    emit("", table)
    return "\n".join(lines).rstrip() + "\n"
