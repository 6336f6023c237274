"""`spoutbed compare` says what it cannot compare as it stands: measured points outside a run's
profile (counted in table.csv, one warning line, no error from too few of them) and runs that differ
in bed, averaging window or data (the flags column, one warning line), on synthetic runs
(tests/studies/synthetic_bed.py: the zhao2008-slot grid has cell centres at |x| <= 74 mm and
z <= 498 mm)."""
import json

import pytest
from synthetic_bed import synthetic_result, write_run

from studies.analysis import metrics
from studies.outputs import tables
from studies.cli import main


def _run(root, name, *overrides, model="tfm"):
    return write_run(root / name, synthetic_result(model=model, overrides=list(overrides)))


def _compare(capsys, dirs, out, *data):
    code = main(["compare", *map(str, dirs), *(a for d in data for a in ("--data", str(d))), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 0, err
    headers, rows = tables.read_csv((out / "table.csv").read_text())
    return [dict(zip(headers, r)) for r in rows], [line for line in err if line.startswith("spoutbed: warning:")]


def _csv(path, header, rows):
    path.write_text(header + "\n" + "\n".join(f"{a},{b}" for a, b in rows) + "\n")
    return path


@pytest.fixture(scope="module")
def runs_pair(tmp_path_factory):
    """Two runs of the shipped bed and window (comparable) and their folder."""
    root = tmp_path_factory.mktemp("flags")
    return root, [_run(root, "tfm"), _run(root, "dem", model="dem")]


def test_points_beyond_the_wall_are_counted_and_too_few_give_no_error(runs_pair, capsys, tmp_path):
    """Radial v_z at z/W = 0.2 at x = 0, 80, 90, 100 mm: only x = 0 lies inside the cell centres
    (|x| <= 74 mm), 1 of 4 points, below metrics.MIN_POINTS: no RMSE, no NRMSE, the count in the
    table and one warning line naming the profile and '1 of 4'."""
    root, dirs = runs_pair
    csv = _csv(tmp_path / "wide.csv", "# at: z/W = 0.2\nx [mm],v_z [m/s]", [(0, 0.5), (80, 0.1), (90, 0.1), (100, 0.0)])
    rows, warnings = _compare(capsys, dirs, tmp_path / "out", csv)
    assert rows[0]["points used wide (of 4) [-]"] == "1"
    assert rows[0]["RMSE wide [m/s]"] == "" and rows[0]["NRMSE wide [-]"] == ""
    [line] = warnings
    assert "wide 1 of 4, no error" in line and "points used columns of table.csv" in line
    assert json.loads((tmp_path / "out" / "index.json").read_text())["warnings"] == [line[len("spoutbed: warning: "):]]


def test_points_above_the_profile_are_counted_and_enough_keep_their_error(runs_pair, capsys, tmp_path):
    """Axial v_z at z = 10, 20, 30 mm and at 600 mm, above the grid's top (498 mm): 3 of 4 used,
    at least MIN_POINTS and MIN_FRACTION of 4, so the error is computed, and the warning says 3 of
    4 without 'no error'."""
    root, dirs = runs_pair
    assert metrics.enough_points(3, 4) and not metrics.enough_points(1, 4)
    csv = _csv(tmp_path / "axis.csv", "z [mm],v_z [m/s]", [(10, 0.2), (20, 0.3), (30, 0.5), (600, 0.0)])
    rows, [line] = _compare(capsys, dirs, tmp_path / "out", csv)
    assert rows[1]["points used axis (of 4) [-]"] == "3" and float(rows[1]["RMSE axis [m/s]"]) >= 0.0
    assert "axis 3 of 4" in line and "no error" not in line


def test_comparable_runs_carry_no_flag_and_no_warning(runs_pair, capsys, tmp_path):
    """The shipped bed (15,950 beads, H0 = 0.1 m), the same 1 s window, against seed-reported and
    a profile inside the grid: the flags column is empty and stderr holds no warning."""
    root, dirs = runs_pair
    csv = _csv(tmp_path / "in.csv", "# at: z/W = 0.2\nx [mm],v_z [m/s]", [(0, 0.5), (10, 0.3), (20, -0.1)])
    rows, warnings = _compare(capsys, dirs, tmp_path / "out", "seed-reported", csv)
    flags = [k for k in rows[0] if k.startswith("flags")][0]
    assert [r[flags] for r in rows] == ["", ""] and warnings == []


def test_runs_of_another_bed_and_window_are_flagged(runs_pair, capsys, tmp_path):
    """A 3,000-bead bed averaged over 10 ms (1.99-2 s) beside the shipped bed over 1 s, against
    seed-reported (measured in the full bed): both runs flagged for the count and the window start,
    the small one also against the data's bed and for its short window; one warning line."""
    root, dirs = runs_pair
    small = _run(root, "small", "particles.count=3000", "numerics.average_start=1.99", model="dem")
    rows, [line] = _compare(capsys, [dirs[0], small], tmp_path / "out", "seed-reported")
    flags = [k for k in rows[0] if k.startswith("flags")][0]
    assert "particles.count = 15950 (the runs have 15950, 3000)" in rows[0][flags]
    assert "numerics.average_start = 1 (the runs have 1, 1.99)" in rows[0][flags]
    assert "bed differs" not in rows[0][flags] and "shorter" not in rows[0][flags]
    small_flags = rows[1][flags]
    assert "bed differs from the bed of data seed-reported (scene zhao2008-slot): particles.count 3000 against 15950" \
        in small_flags
    assert "averaging window 0.01 s, shorter than the 0.5 s" in small_flags
    assert line.startswith("spoutbed: warning: runs that are not comparable") and "flags column" in line


def test_a_short_window_is_not_flagged_without_data(runs_pair, capsys, tmp_path):
    """Runs compared with each other only: a 10 ms window shared by both is no flag (nothing
    measured to be too short for)."""
    root, _ = runs_pair
    a = _run(root, "a", "numerics.average_start=1.99")
    b = _run(root, "b", "numerics.average_start=1.99", model="dem")
    rows, warnings = _compare(capsys, [a, b], tmp_path / "out")
    assert warnings == []


@pytest.mark.parametrize("x_c, flagged", [(0.008, False), (0.012, True), (-0.024, True)])
def test_a_spout_off_the_axis_is_flagged(runs_pair, capsys, tmp_path, x_c, flagged):
    """The synthetic spout moved sideways by x_c: its centre at H0/2 is x_c (tests/studies/analysis/
    test_profiles.py), the table carries it, and a centre farther from the axis than zhao2008-slot's
    9 mm orifice is wide is a flag on that run alone, with the centre in mm."""
    root, dirs = runs_pair
    moved = write_run(root / f"moved{x_c:+.3f}", synthetic_result(x_c=x_c))
    rows, warnings = _compare(capsys, [dirs[0], moved], tmp_path / "out")
    flags = [k for k in rows[0] if k.startswith("flags")][0]
    centre = [k for k in rows[0] if k.startswith("spout centre x at H0/2")][0]
    assert float(rows[1][centre]) == pytest.approx(x_c, abs=1e-4) and float(rows[0][centre]) == pytest.approx(0.0)
    assert rows[0][flags] == ""
    if flagged:
        assert rows[1][flags] == (f"spout off the axis: centre x = {x_c * 1e3:+.1f} mm at z = 50 mm, beyond the "
                                  "9 mm orifice width (axis profiles miss it)")
        assert len(warnings) == 1 and "spout off the axis" in warnings[0]
    else:
        assert rows[1][flags] == "" and warnings == []
