"""Tables of results as CSV (headers ``name [unit]``) and as markdown, from one column list.

A column is (key, name, unit, format): `key` indexes the row dicts, `name [unit]` is the header
(unit '-' for counts and dimensionless numbers), `format` a format spec for the markdown (CSV keeps
full precision). Missing and NaN values are written empty in CSV and as '-' in markdown.
"""
import csv
import io
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Column:
    key: str
    name: str
    unit: str = "-"
    fmt: str = ".4g"

    @property
    def header(self) -> str:
        return f"{self.name} [{self.unit}]"


def _missing(v) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))


def to_csv(columns, rows) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([c.header for c in columns])
    for row in rows:
        w.writerow(["" if _missing(row.get(c.key)) else row.get(c.key) for c in columns])
    return buf.getvalue()


def _cell(value, fmt) -> str:
    if _missing(value):
        return "-"
    if isinstance(value, float):
        return format(value, fmt)
    return str(value).replace("|", "\\|")


def to_markdown(columns, rows) -> str:
    lines = ["| " + " | ".join(c.header.replace("|", "\\|") for c in columns) + " |",
             "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_cell(row.get(c.key), c.fmt) for c in columns) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def read_csv(text: str):
    """(headers, rows as lists of strings) of a CSV written by `to_csv` (for `spoutbed report`)."""
    rows = list(csv.reader(io.StringIO(text)))
    return (rows[0], rows[1:]) if rows else ([], [])
