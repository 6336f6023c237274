"""`spoutbed report DIR [--out FILE]`: one self-contained HTML page of the figures and tables in DIR.

Figures (PNG) are embedded as base64 data URIs and tables (CSV, headers ``name [unit]``) as HTML
tables, so the page travels alone. When DIR holds the index.json of `spoutbed compare`, its order,
captions, runs, command and warnings (runs not comparable as they stand, measured points left out)
are used; otherwise every *.png and *.csv under DIR, by path. The page
is written atomically to DIR/report.html (or FILE); the page is a jinja2 template: first the key
numbers (KEY_TABLES: costs, errors with their standard errors, which runs differ), then the
figures, then the other tables, numbers to DIGITS significant digits, tables of more than FOLD_ROWS
rows folded under their caption. A folder without figures or tables is refused (SceneError, exit 2,
nothing written).
"""
import base64
import datetime
import json
import math
import pathlib

import jinja2
from markupsafe import Markup

from ..outputs import atomic, tables
from ..errors import SceneError
from ..outputs.version import code_version

STYLE = """body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222;line-height:1.35}
h1{font-size:1.5em;margin:.3em 0}h1~h1{margin-top:2em;padding-top:.5em;border-top:2px solid #bbb}
h2{font-size:1.2em;margin:1em 0 .4em}.meta{font-size:.85em;color:#444;margin:.2em 0}
ul.warnings{font-size:.85em;margin:.3em 0;padding-left:1.5em}figure{margin:1em 0 1.5em}img{max-width:100%}
figcaption,.caption{font-size:.85em;color:#444;margin:.3em 0}summary{cursor:pointer}
.scroll{overflow-x:auto;margin:0 0 1em}table{border-collapse:collapse;font-size:.8em}
td,th{border:1px solid #bbb;padding:2px 6px}th{background:#eee;font-size:.9em}
td{text-align:right;white-space:nowrap}code{background:#f4f4f4;padding:1px 3px}"""
"""Compact enough at 1280 x 800 that the first figure is above the fold after the key numbers
(tests/studies/report/test_report_chromium.py); a table wider than the page scrolls in its own box and
its rows stay one line high."""

KEY_TABLES = ("table.csv", "differences.csv")
"""The tables a reader needs first (costs, errors with their standard errors, which runs differ):
shown before the figures; every other table (profiles, raw data) comes after them."""

DIGITS = 4
"""Significant digits of the numbers in the page's tables (the CSV files keep every digit)."""

FOLD_ROWS = 20
"""A table of more rows (the raw profiles) is folded under its caption, a click opens it, so that
the parts after it (the demo's reference comparison) are not thousands of pixels down."""

TEMPLATE = jinja2.Environment(autoescape=True).from_string("""<!doctype html>
<html><head><meta charset="utf-8"><title>spoutbed report: {{ name }}</title><style>{{ style }}</style></head>
<body>
<h1>spoutbed report: {{ folder }}</h1>
<p class="meta">Made {{ created }} by {{ version }}.</p>
{% for s in sections %}
{% if s.heading %}<h1>{{ s.heading }}</h1>{% if s.note %}<p>{{ s.note }}</p>{% endif %}{% endif %}
{% if s.command %}<p class="meta">Regenerate with <code>{{ s.command }}</code></p>{% endif %}
{% if s.runs %}<p class="meta">Runs: {% for r in s.runs %}<code>{{ r }}</code>{% if not loop.last %}, {% endif %}{% endfor %}
{%- if s.data %}; data: {{ s.data | join(", ") }}{% endif %}</p>{% endif %}
{% if s.warnings %}<h2>Warnings</h2><ul class="warnings">{% for w in s.warnings %}<li>{{ w }}</li>{% endfor %}</ul>{% endif %}
{% if s.key_tables %}<h2>Key numbers</h2>{% for t in s.key_tables %}{{ table(t) }}{% endfor %}{% endif %}
{% if s.figures %}<h2>Figures</h2>{% for f in s.figures %}
<figure><img alt="{{ f.name }}" src="data:image/png;base64,{{ f.data }}"><figcaption>{{ f.caption }} <code>{{ f.name }}</code></figcaption></figure>
{% endfor %}{% endif %}
{% if s.other_tables %}<h2>Tables</h2>{% for t in s.other_tables %}{{ table(t) }}{% endfor %}{% endif %}
{% endfor %}
</body></html>
""")

TABLE = jinja2.Environment(autoescape=True).from_string(
    "{% if fold %}<details><summary class=\"caption\">{% else %}<p class=\"caption\">{% endif %}"
    "{{ caption }} <code>{{ name }}</code>{% if fold %} ({{ rows | length }} rows){% endif %}"
    "{% if fold %}</summary>{% else %}</p>{% endif %}"
    "<div class=\"scroll\"><table><thead><tr>{% for h in headers %}<th>{{ h }}</th>{% endfor %}"
    "</tr></thead><tbody>{% for r in rows %}<tr>{% for c in r %}<td>{{ c }}</td>{% endfor %}</tr>{% endfor %}"
    "</tbody></table></div>{% if fold %}</details>{% endif %}")


def contents(folder):
    """(figures, tables, index): lists of (path, caption) and the compare index (or {})."""
    folder = pathlib.Path(folder)
    index_path = folder / "index.json"
    if index_path.is_file():
        try:
            index = json.loads(index_path.read_text())
        except ValueError:
            raise SceneError(str(index_path), "is not valid JSON") from None
        figs = [(folder / f["file"], f.get("caption", "")) for f in index.get("figures", [])]
        tabs = [(folder / t["file"], t.get("caption", "")) for t in index.get("tables", [])]
        missing = [str(p) for p, _ in figs + tabs if not p.is_file()]
        if missing:
            raise SceneError(str(index_path), "lists files that are missing", missing[0])
        return figs, tabs, index
    figs = [(p, str(p.relative_to(folder))) for p in sorted(folder.rglob("*.png"))]
    tabs = [(p, str(p.relative_to(folder))) for p in sorted(folder.rglob("*.csv"))]
    return figs, tabs, {}


def shown(cell: str) -> str:
    """A table cell as the page shows it: numbers to DIGITS significant digits, text as it is."""
    try:
        value = float(cell)
    except ValueError:
        return cell
    if not math.isfinite(value) or cell.strip().lstrip("+-").isdigit():
        return cell
    return f"{value:.{DIGITS}g}" if not cell.startswith("+") else f"{value:+.{DIGITS}g}"


EMPTY_CELLS = ("", "-")
"""What a table cell holds when its quantity does not apply to a run."""


def table_html(path, caption) -> str:
    """The table of CSV ``path``; a column that holds nothing (EMPTY_CELLS) for every row is left off the
    page (the CSV keeps it): a slot bed's McNab diameter, the NRMSE of runs compared without data."""
    headers, rows = tables.read_csv(pathlib.Path(path).read_text())
    rows = [r + [""] * (len(headers) - len(r)) for r in rows]
    keep = [j for j in range(len(headers)) if not rows or any(r[j].strip() not in EMPTY_CELLS for r in rows)]
    return TABLE.render(caption=caption, name=pathlib.Path(path).name, headers=[headers[j] for j in keep],
                        rows=[[shown(r[j]) for j in keep] for r in rows], fold=len(rows) > FOLD_ROWS)


def section(figs, tabs, index, heading="", note="") -> dict:
    """One part of the page: the key tables (KEY_TABLES), the figures, then every other table."""
    return {"heading": heading, "note": note, "command": index.get("command"), "runs": index.get("runs", []),
            "data": index.get("data", []), "warnings": index.get("warnings", []),
            "key_tables": [t for t in tabs if t[0].name in KEY_TABLES],
            "other_tables": [t for t in tabs if t[0].name not in KEY_TABLES],
            "figures": [{"name": p.name, "caption": c, "data": base64.b64encode(p.read_bytes()).decode("ascii")}
                        for p, c in figs]}


def page(folder, sections) -> str:
    return TEMPLATE.render(
        name=pathlib.Path(folder).name, style=Markup(STYLE), folder=str(folder),
        created=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        version=code_version(), sections=sections, table=lambda t: Markup(table_html(*t)))


def report(folder, out=None, also=()):
    """Write the page; returns its path. ``also``: (heading, note, folder) of further comparisons
    shown after this one under their own heading (the demo adds the committed reference runs)."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        raise SceneError("DIR", "must be a folder of figures and tables (e.g. the --out of spoutbed compare)",
                         str(folder))
    figs, tabs, index = contents(folder)
    if not figs and not tabs:
        raise SceneError("DIR", "holds no figures (*.png) or tables (*.csv)", str(folder))
    out = pathlib.Path(out) if out else folder / "report.html"
    if out.is_dir():
        raise SceneError("--out", "must be a file name, not a folder", str(out))
    sections = [section(figs, tabs, index)]
    for heading, note, other in also:
        sections.append(section(*contents(other), heading=heading, note=note))
    atomic.write_text(out, page(folder, sections))
    return out
