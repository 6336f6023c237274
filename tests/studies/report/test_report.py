"""`spoutbed report DIR`: one self-contained HTML page (figures as base64 PNG, tables from CSV)."""
import base64
import json

from studies.report import figures
from studies.outputs import tables
from studies.cli import main


def _folder(tmp_path, with_index):
    d = tmp_path / "cmp"
    d.mkdir()
    fig, ax = figures.plt.subplots()
    ax.plot([0, 1], [0, 1])
    png = figures.png_bytes(fig)
    (d / "axial.png").write_bytes(png)
    cols = [tables.Column("model", "model"), tables.Column("h", "fountain height", "m")]
    (d / "table.csv").write_text(tables.to_csv(cols, [{"model": "tfm", "h": 0.15}, {"model": "dem<x>", "h": 0.2}]))
    if with_index:
        (d / "index.json").write_text(json.dumps({
            "command": "spoutbed compare a b --out cmp", "runs": ["a", "b"], "data": ["seed-reported"],
            "warnings": ["runs that are not comparable as they stand: b: particles.count = 3000 <small>"],
            "figures": [{"file": "axial.png", "caption": "Axial profiles (like seed 002 Fig. 2)."}],
            "tables": [{"file": "table.csv", "caption": "Runs."}]}))
    return d, png


def test_page_embeds_figures_and_tables(tmp_path, capsys):
    d, png = _folder(tmp_path, with_index=True)
    assert main(["report", str(d)]) == 0
    page = (d / "report.html").read_text()
    assert "data:image/png;base64," + base64.b64encode(png).decode() in page
    assert "<th>fountain height [m]</th>" in page and "<td>0.15</td>" in page
    assert "dem&lt;x&gt;" in page and "like seed 002 Fig. 2" in page
    assert "spoutbed compare a b --out cmp" in page
    warn, keys = page.index("<h2>Warnings</h2>"), page.index("<h2>Key numbers</h2>")
    assert warn < keys and "particles.count = 3000 &lt;small&gt;" in page[warn:keys]
    assert 'src="http' not in page and 'src="axial.png' not in page
    assert "report.html" in capsys.readouterr().out


def test_without_an_index_every_png_and_csv_is_taken(tmp_path):
    d, _ = _folder(tmp_path, with_index=False)
    out = tmp_path / "page.html"
    assert main(["report", str(d), "--out", str(out)]) == 0
    page = out.read_text()
    assert page.count("<figure>") == 1 and page.count("<table>") == 1
    assert not (d / "report.html").exists()


def test_refusals_exit_2_with_one_line_and_write_nothing(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    for argv, words in ((["report", str(empty)], "holds no figures"),
                        (["report", str(tmp_path / "nowhere")], "must be a folder")):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0]
    assert not (empty / "report.html").exists()
    d, _ = _folder(tmp_path, with_index=True)
    (d / "axial.png").unlink()
    assert main(["report", str(d)]) == 2
    assert "lists files that are missing" in capsys.readouterr().err
    assert not (d / "report.html").exists()


def test_key_numbers_first_then_figures_then_raw_tables_to_four_digits(tmp_path):
    """The reader sees the costs and errors (table.csv) before the figures, the raw profiles after
    them, and numbers to 4 significant digits (the CSV keeps them all)."""
    d, _ = _folder(tmp_path, with_index=True)
    cols = [tables.Column("z", "z", "m"), tables.Column("v", "v_z", "m/s")]
    (d / "profiles-1.csv").write_text(tables.to_csv(cols, [{"z": 0.0123456789, "v": 1.23456789e-5}]))
    index = json.loads((d / "index.json").read_text())
    index["tables"] = [{"file": "profiles-1.csv", "caption": "Profiles."}] + index["tables"]
    (d / "index.json").write_text(json.dumps(index))
    assert main(["report", str(d)]) == 0
    page = (d / "report.html").read_text()
    assert page.index("fountain height [m]") < page.index("<figure>") < page.index("Profiles.")
    assert "<td>0.01235</td>" in page and "<td>1.235e-05</td>" in page and "0.0123456789" not in page


def test_a_further_comparison_gets_its_own_labelled_part(tmp_path):
    """report(..., also=[(heading, note, folder)]): the demo's page, then the committed reference
    comparison under its own heading, each with its key numbers and figures."""
    from studies.report.report import report
    d, png = _folder(tmp_path, with_index=True)
    (tmp_path / "ref").mkdir()
    other, _ = _folder(tmp_path / "ref", with_index=True)
    page = report(d, also=[("The real answer", "full runs", other)]).read_text()
    assert page.count("<figure>") == 2 and page.count("Key numbers") == 2
    assert page.index("<figure>") < page.index("The real answer") < page.rindex("<figure>")
