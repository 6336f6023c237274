"""`spoutbed compare` on synthetic runs (tests/studies/synthetic_bed.py): every figure and table,
errors that match hand computations, and refusals (status 2, one line, nothing written)."""
import json
import math

import numpy as np
import pytest
from synthetic_bed import synthetic_result, write_run

from studies.report import compare
from studies.analysis import experiment, metrics, profiles
from studies.outputs import runs, tables
from studies.cli import main

# (model, mesh ratio, fountain height H_f in m, wall time per simulated second in s/s)
ZHAO_RUNS = [("tfm", 3, 0.150, 90.0), ("tfm", 4, 0.145, 40.0), ("tfm", 5, 0.140, 20.0),
             ("dem", 3, 0.200, 120.0), ("dem", 4, 0.190, 60.0)]


def _zhao_runs(root):
    return [write_run(root / f"{m}-{r}", synthetic_result(model=m, overrides=[f"numerics.mesh_ratio={r}"],
                                                          h_f=h, solids_top=0.25, theta=m == "tfm"), wall_s_per_sim=w)
            for m, r, h, w in ZHAO_RUNS]


@pytest.fixture(scope="module")
def zhao(tmp_path_factory):
    root = tmp_path_factory.mktemp("zhao")
    dirs = _zhao_runs(root)
    radial = root / "vz.csv"
    radial.write_text("# at: z/W = 0.2\nx [mm],v_z [m/s]\n0,0.5\n10,0.3\n20,-0.1\n")
    out = root / "cmp"
    code = main(["compare", *map(str, dirs), "--data", "seed-reported", "--data", str(radial), "--out", str(out)])
    assert code == 0
    return dirs, radial, out


def _table(out):
    headers, rows = tables.read_csv((out / "table.csv").read_text())
    return [dict(zip(headers, r)) for r in rows]


def test_every_figure_and_table_is_written(zhao):
    _, _, out = zhao
    for name in ("axial.png", "axial-by-model.png", "radial-vz.png", "radial-vz-by-model.png", "mesh.png",
                 "granular-temperature.png", "cost-error.png", "table.csv", "table.md", "gci.csv", "gci.md"):
        assert (out / name).stat().st_size > 100, name
        if name.endswith(".png"):
            assert (out / name).read_bytes()[:4] == b"\x89PNG"
    index = json.loads((out / "index.json").read_text())
    assert index["command"].startswith("spoutbed compare ") and "--data seed-reported" in index["command"]
    assert {f["file"] for f in index["figures"]} >= {"axial.png", "mesh.png", "cost-error.png"}
    assert not list(out.glob(".*tmp"))


def test_table_headers_carry_units_and_the_fountain_errors_of_seed_001(zhao):
    """Synthetic fountains of 150 mm (TFM, d_m/d_p = 3) and 200 mm (DEM, 3) against 135 mm measured:
    errors 15/135 = +0.1111 and 65/135 = +0.4815, seed 001's own numbers (section 4.2)."""
    _, _, out = zhao
    rows = _table(out)
    assert {"model [-]", "mesh ratio d_m/d_p [-]", "cells [-]", "particles [-]",
            "wall time per simulated second [s/s]", "fountain height [m]", "maximum spout velocity [m/s]",
            "NRMSE vz [-]", "RMSE vz [m/s]"} <= set(rows[0])
    assert float(rows[0]["fountain height [m]"]) == pytest.approx(0.150)
    assert float(rows[0]["fountain height error [-]"]) == pytest.approx(15 / 135)
    assert float(rows[3]["fountain height error [-]"]) == pytest.approx(65 / 135)
    assert float(rows[3]["wall time per simulated second [s/s]"]) == 120.0
    assert "| tfm | 3 |" in (out / "table.md").read_text()


def test_profile_errors_are_the_metrics_of_the_extracted_profiles(zhao):
    """The NRMSE in the table is metrics.nrmse of profiles.radial_velocity at z/W = 0.2 against the
    CSV points; by hand for the TFM run: at z = 0.0304 m the model is 0.50667 f(x) with f = 1 at
    x = 0, 0.75 at the column x = 10 mm, and at 20 mm the interpolation between the columns at 18 mm
    (f = -0.25) and 22 mm (-0.5), -0.375; so 0.50667, 0.38, -0.19 against 0.5, 0.3, -0.1, and
    NRMSE = sqrt((0.00667^2 + 0.08^2 + 0.09^2) / 3) / 0.6 = 0.11605."""
    dirs, radial, out = zhao
    ds = runs.load_run(dirs[0]).ds
    prof = experiment.load(str(radial)).profiles[0]
    v = profiles.radial_velocity(ds, profiles.height_z(ds, prof.at))
    m = 0.0304 / 0.06 * np.array([1.0, 0.75, -0.375])
    by_hand = np.sqrt(np.mean((m - [0.5, 0.3, -0.1]) ** 2)) / 0.6
    assert metrics.nrmse(v["x"], v.values, prof.coord, prof.values) == pytest.approx(by_hand)
    assert float(_table(out)[0]["NRMSE vz [-]"]) == pytest.approx(by_hand)


def test_gci_of_the_three_tfm_meshes(zhao):
    """Fountain heights 0.150, 0.145, 0.140 m on d_m/d_p = 3, 4, 5: the observed order from the
    unequal ratios 4/3 and 5/4 and the extrapolation, as metrics.gci gives them; two DEM meshes: no row."""
    _, _, out = zhao
    headers, rows = tables.read_csv((out / "gci.csv").read_text())
    rows = [dict(zip(headers, r)) for r in rows]
    assert {r["model [-]"] for r in rows} == {"tfm"}
    fh = [r for r in rows if r["quantity [-]"] == "fountain_height"][0]
    g = metrics.gci(0.150, 0.145, 0.140, 3.0, 4.0, 5.0)
    assert float(fh["observed order p [-]"]) == pytest.approx(g.order)
    assert float(fh["f_ext Richardson extrapolation [see unit]"]) == pytest.approx(g.extrapolated)


def test_pareto_front_by_hand():
    """Costs 90, 40, 20, 120, 60 with errors 0.10, 0.12, 0.30, 0.05, 0.12: cheapest first, 20 (0.30),
    40 (0.12) and 90 (0.10) each beat every cheaper run, 60 (0.12) does not, 120 (0.05) does."""
    assert compare.pareto_front([90, 40, 20, 120, 60], [0.10, 0.12, 0.30, 0.05, 0.12]) == [2, 1, 0, 3]


def test_yue2020_speeds(tmp_path):
    """A run of the yue2020-rect bed against the yue2020 PIV speeds: one NRMSE per measured height,
    each the metric of profiles.radial_speed at that height, and a radial-speed figure of six panels."""
    run = runs.load_run(write_run(tmp_path / "dem", synthetic_result("yue2020-rect", model="dem")))
    data = experiment.load("yue2020")
    row = compare.summary(run, [data])
    for prof in data.profiles:
        s = profiles.radial_speed(run.ds, prof.at[1])
        want = metrics.nrmse(s["x"], s.values, prof.coord, prof.values)
        assert row[f"nrmse:{prof.name}"] == pytest.approx(want) and np.isfinite(want)
    heights = compare.radial_heights([data], [], run.ds)
    assert [round(profiles.height_z(run.ds, h), 6) for h in heights] == [0.03, 0.06, 0.09, 0.12, 0.15, 0.16]
    figs = compare.radial_figures([run], ["DEM"], [data], heights)
    assert len(figs["radial-speed.png"][0].axes) == 6


def test_a_sweep_folder_stands_for_its_runs(tmp_path):
    for m in ("tfm", "dem"):
        write_run(tmp_path / "sweep" / m, synthetic_result(model=m))
    (tmp_path / "sweep" / "logs").mkdir()
    assert [p.name for p in compare.expand([tmp_path / "sweep"])] == ["dem", "tfm"]


def _refused(capsys, argv, out):
    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert not out.exists()
    return err[0]


def test_refusals_exit_2_with_one_line_and_write_nothing(tmp_path, capsys, zhao):
    dirs, _, _ = zhao
    out = tmp_path / "out"
    yue = write_run(tmp_path / "yue", synthetic_result("yue2020-rect"))
    line = _refused(capsys, ["compare", str(dirs[0]), str(yue), "--out", str(out)], out)
    assert "geometry." in line and "share one geometry" in line
    (tmp_path / "empty").mkdir()
    assert "result.nc: is missing" in _refused(capsys, ["compare", str(tmp_path / "empty"), "--out", str(out)], out)
    bad = tmp_path / "corrupt"
    bad.mkdir()
    (bad / "result.nc").write_bytes(b"CDF\x01 truncated")
    assert "not a readable spoutbed result" in _refused(capsys, ["compare", str(bad), "--out", str(out)], out)
    assert "measured in a column 0.28 m wide" in _refused(
        capsys, ["compare", str(dirs[0]), "--data", "yue2020", "--out", str(out)], out)
    csv = tmp_path / "bad.csv"
    csv.write_text("x [mm],v_z [furlong/s]\n0,1\n1,2\n")
    assert "unit of v_z" in _refused(capsys, ["compare", str(dirs[0]), "--data", str(csv), "--out", str(out)], out)
    assert "within the averaging grid" in _refused(
        capsys, ["compare", str(dirs[0]), "--at", "z=2.0", "--out", str(out)], out)


def test_cost_figure_marks_the_front_when_a_run_has_no_error(monkeypatch):
    """A run without an error (NaN: no fountain found) is left out of the cost figure, and the front
    is marked among the others: runs b (cost 50, error 0.2) and c (cost 80, error 0.1) are both on
    it (by hand), so the panel holds runs [1, 2] with the front [1, 2]."""
    seen = {}
    monkeypatch.setattr(compare.figures, "cost_error", lambda labels, costs, panels: seen.update(panels=panels))
    rows = [{"wall_per_sim": 10.0, "fountain_height_error": math.nan},
            {"wall_per_sim": 50.0, "fountain_height_error": -0.2},
            {"wall_per_sim": 80.0, "fountain_height_error": 0.1}]
    assert "cost-error.png" in compare.cost_figure(["a", "b", "c"], rows)
    [panel] = seen["panels"]
    assert (panel.runs, panel.errors, panel.front) == ([1, 2], [0.2, 0.1], [1, 2])


def test_cost_figure_has_one_panel_per_error(monkeypatch):
    """Fountain-height and maximum-velocity errors each get a panel with its own front (by hand):
    fountain |errors| 0.5, 0.2, 0.1 at costs 10, 50, 80 all improve on the cheaper ones, front
    [0, 1, 2]; velocity |errors| 0.1, 0.3 (c has none): b is worse and dearer than a, front [0]. The
    figure itself renders to a PNG."""
    rows = [{"wall_per_sim": 10.0, "fountain_height_error": 0.5, "max_velocity_error": -0.1},
            {"wall_per_sim": 50.0, "fountain_height_error": -0.2, "max_velocity_error": 0.3},
            {"wall_per_sim": 80.0, "fountain_height_error": 0.1, "max_velocity_error": math.nan}]
    fig, caption = compare.cost_figure(["a", "b", "c"], rows)["cost-error.png"]
    assert compare.figures.png_bytes(fig).startswith(b"\x89PNG")
    assert "against |fountain height error|, |maximum spout velocity error|, one panel each" in caption
    seen = {}
    monkeypatch.setattr(compare.figures, "cost_error", lambda labels, costs, panels: seen.update(panels=panels))
    compare.cost_figure(["a", "b", "c"], rows)
    fountain, velocity = seen["panels"]
    assert (fountain.runs, fountain.errors, fountain.front) == ([0, 1, 2], [0.5, 0.2, 0.1], [0, 1, 2])
    assert (velocity.runs, velocity.errors, velocity.front) == ([0, 1], [0.1, 0.3], [0])


def test_the_front_and_back_walls_shear_is_drawn_for_the_runs_that_carry_it(tmp_path):
    """A run with front_back_wall_shear_z (-20 Pa where the solids rise, +40 Pa elsewhere) gets the
    figure front-back-walls.png: on the axis the -20 Pa, at H0/2 both signs; without the field, none."""
    with_walls = synthetic_result(model="dem")
    rising = with_walls["solids_velocity_z"].values > 0
    shear = np.where(rising, -20.0, 40.0)
    with_walls["front_back_wall_shear_z"] = (("z", "x"), shear, {"units": "Pa", "long_name": "wall shear"})
    a = write_run(tmp_path / "walls", with_walls)
    b = write_run(tmp_path / "plain", synthetic_result(model="tfm"))
    figs = compare.wall_figure([runs.load_run(a), runs.load_run(b)], ["dem", "tfm"])
    (fig, caption), = figs.values()
    assert list(figs) == ["front-back-walls.png"] and "Johnson-Jackson" in caption
    axis, across = fig.axes[:2]
    (on_axis,) = [ln for ln in axis.get_lines() if ln.get_label() == "dem"]
    (mid_bed,) = [ln for ln in across.get_lines() if ln.get_label() == "dem"]
    rising_on_axis = profiles.on_axis(with_walls, "solids_velocity_z").values > 0
    assert np.allclose(np.asarray(on_axis.get_ydata())[rising_on_axis], -20.0)
    assert {-20.0, 40.0} <= set(np.round(np.asarray(mid_bed.get_ydata(), float), 9))
    assert compare.wall_figure([runs.load_run(b)], ["tfm"]) == {}
