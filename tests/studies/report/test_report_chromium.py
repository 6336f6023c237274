"""`spoutbed report` as a reader sees it: the page rendered by headless Chromium (Debian's chromium,
installed by `make test` through the Makefile's APT_PKGS) in a 1280 x 800 window.

Two pages: the demo's (a `spoutbed compare` of synthetic CFD-DEM and TFM runs, tests/studies/
synthetic_bed.py, then the committed reference comparison docs/runs/zhao2008-slot-reference/compare in a part
of its own, as `spoutbed demo` writes it) and the reference comparison alone. A copy of each page
gets a script that, once every image has loaded, writes the boxes of the headings, figures and
tables (getBoundingClientRect, CSS px from the top of the page) into the DOM; `chromium --dump-dom`
gives them back. Asserted: the first figure starts above the fold with a third of it in view, the
key numbers (KEY_TABLES) come before the figures and the raw tables after them in every part, the
page is no wider than the window, the page's blocks do not overlap, and every number shown has at
most DIGITS significant digits. A screenshot of the window is written beside the page
(report-*.png in the test's tmp_path) for a look.
"""
import html
import json
import re
import shutil
import subprocess

import pytest
from synthetic_bed import synthetic_result, write_run

from studies.report import demo
from studies.report.report import DIGITS, KEY_TABLES, report

WIDTH, HEIGHT = 1280, 800
REFERENCE = demo.REFERENCE / "zhao2008-slot-reference" / "compare"

PROBE = """<script>
window.addEventListener("load", function () {
  var out = {width: window.innerWidth, height: window.innerHeight,
             page_width: document.documentElement.scrollWidth, items: []};
  document.querySelectorAll("body > *, .scroll > table").forEach(function (e) {
    var r = e.getBoundingClientRect(), img = e.querySelector("img"), code = e.querySelector("code");
    out.items.push({tag: e.tagName.toLowerCase(), cls: e.className, top: r.top + window.scrollY,
                    bottom: r.bottom + window.scrollY, right: r.right, text: e.textContent.slice(0, 80),
                    code: code ? code.textContent : "",
                    loaded: img ? img.complete && img.naturalHeight > 0 : true});
  });
  var pre = document.createElement("pre");
  pre.id = "positions";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>"""


def chromium():
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        pytest.fail("chromium is not installed: `make test` installs it (Debian's chromium, the Makefile's "
                    "APT_PKGS), or run `make apt`", pytrace=False)
    return found


def _run_chromium(tmp_path, *args):
    cmd = [chromium(), "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
           f"--user-data-dir={tmp_path / 'chromium-profile'}", f"--window-size={WIDTH},{HEIGHT}", *args]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def layout(page, tmp_path):
    """The probe's record of ``page`` rendered at WIDTH x HEIGHT: window size, page width, boxes."""
    probed = tmp_path / f"{page.stem}-probed.html"
    probed.write_text(page.read_text().replace("</body>", PROBE + "</body>"))
    dom = _run_chromium(tmp_path, "--virtual-time-budget=10000", "--dump-dom", probed.as_uri())
    found = re.search(r'<pre id="positions">(.*?)</pre>', dom, re.S)
    assert found, "the probe wrote no positions: " + dom[-500:]
    return json.loads(html.unescape(found.group(1))), dom


def screenshot(page, tmp_path):
    png = tmp_path / f"report-{page.stem}.png"
    _run_chromium(tmp_path, f"--screenshot={png}", page.as_uri())
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert (int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")) == (WIDTH, HEIGHT)
    return png


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """{name: report.html}: the demo's page and the reference comparison's page."""
    from studies.report.compare import compare
    root = tmp_path_factory.mktemp("report-chromium")
    runs = [write_run(root / m, synthetic_result(model=m, overrides=["numerics.mesh_ratio=4"], h_f=h,
                                                 solids_top=0.25, theta=m == "tfm"), wall_s_per_sim=w)
            for m, h, w in (("dem", 0.19, 60.0), ("tfm", 0.145, 40.0))]
    compare(runs, ["seed-reported"], root / "compare", warn=lambda line: None,
            command="spoutbed compare dem tfm --data seed-reported --out compare")
    demo_page = report(root / "compare", out=root / "demo.html",
                       also=[(demo.REFERENCE_HEADING, demo.REFERENCE_NOTE, REFERENCE)])
    return {"demo": demo_page, "reference": report(REFERENCE, out=root / "reference.html")}


def _parts(items):
    """The page's parts: split at each <h1> after the title, each a list of its items."""
    parts = [[]]
    for i, it in enumerate(items):
        if it["tag"] == "h1" and i > 0:
            parts.append([])
        parts[-1].append(it)
    return parts


@pytest.mark.parametrize("name", ["demo", "reference"])
def test_figures_above_the_fold_key_numbers_before_them_raw_tables_after(pages, name, tmp_path):
    page = pages[name]
    box, dom = layout(page, tmp_path)
    items = [it for it in box["items"] if it["tag"] != "pre"]
    figures = [it for it in items if it["tag"] == "figure"]
    assert figures and all(f["loaded"] for f in figures), "an image had not loaded when measured"
    first = figures[0]   # the fold: the bottom of the screenshot's 800 px (innerHeight varies with infobars)
    assert first["top"] < HEIGHT - (first["bottom"] - first["top"]) / 3, first
    assert box["page_width"] <= box["width"], "the page is wider than the window"
    for part in _parts(items):
        tops = {"key": [], "figure": [], "raw": []}
        for prev, it in zip(part, part[1:]):
            if it["tag"] == "figure":
                tops["figure"].append(it["top"])
            elif it["cls"] == "scroll" or it["tag"] == "details":   # a table, or one folded under its caption
                csv = it["code"] if it["tag"] == "details" else prev["code"]
                tops["key" if csv in KEY_TABLES else "raw"].append(it["top"])
        assert tops["figure"], part[0]["text"]
        assert max(tops["key"], default=0) < min(tops["figure"]), part[0]["text"]
        assert max(tops["figure"]) < min(tops["raw"], default=float("inf")), part[0]["text"]
    blocks = [it for it in items if it["tag"] != "table" and it["bottom"] > it["top"]]
    for a, b in zip(blocks, blocks[1:]):
        assert a["bottom"] <= b["top"] + 0.5, ("overlap", a["text"], b["text"])
    cells = re.findall(r"<td>([^<]*)</td>", dom)
    numbers = [c for c in cells if re.fullmatch(r"[+-]?\d*\.?\d+(e[+-]?\d+)?", c)]
    assert numbers
    for c in numbers:   # integers (cells, particles, batches) are shown as they are
        if "." in c or "e" in c:
            assert len(re.sub(r"e.*", "", c).lstrip("+-").replace(".", "").lstrip("0")) <= DIGITS, c
    png = screenshot(page, tmp_path)
    print(f"{name}: first figure {first['top']:.0f}-{first['bottom']:.0f} px of a {WIDTH} x {HEIGHT} window; {png}")
