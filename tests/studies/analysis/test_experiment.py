"""Experimental data shipped as package data, and a user's CSV with units in the header."""
import numpy as np
import pytest

from studies.analysis import experiment
from studies.errors import SceneError


def test_yue2020_profiles_in_si_units():
    """Six files; spouted_bed_data_015.csv starts x = -136.394 mm, 0.01468 m/s, at H/H0 = 0.15 of
    H0 = 0.200 m, i.e. z = 0.030 m; the last is at 0.80 * 0.2 = 0.160 m."""
    data = experiment.load("yue2020")
    assert len(data.profiles) == 6 and data.case == "yue2020-rect" and data.width == 0.280
    first = data.profiles[0]
    assert first.quantity == "speed" and first.units == "m/s" and first.axis == "x"
    assert first.at == ("z", pytest.approx(0.030))
    assert first.coord[0] == pytest.approx(-0.136394) and first.values[0] == pytest.approx(0.01468)
    assert data.profiles[-1].at[1] == pytest.approx(0.160)
    assert np.all(np.diff(first.coord) > 0) and first.coord.size == 40


def test_seed_reported_values_in_si():
    """seed 001 section 4.2: fountain height 135 mm measured -> 0.135 m; maximum 1.0 m/s."""
    data = experiment.load("seed-reported")
    fh = experiment.experimental_reference(data, "zhao2008-slot", "fountain_height")
    vmax = experiment.experimental_reference(data, "zhao2008-slot", "max_velocity")
    assert fh.value == pytest.approx(0.135) and fh.unit == "m"
    assert vmax.value == pytest.approx(1.0) and vmax.unit == "m/s"
    wall = [r for r in data.reported if r.unit == "s" and "TFM on Intel" in r.kind]
    assert wall[0].value == pytest.approx(150 * 60)
    assert experiment.experimental_reference(data, "no-such-case", "fountain_height") is None


def test_user_csv_radial(tmp_path):
    """x [mm] and v_z [cm/s] are converted: 10 mm -> 0.01 m, 95 cm/s -> 0.95 m/s; rows sorted by x."""
    p = tmp_path / "zhao_vz.csv"
    p.write_text("# source: digitized\n# at: z/W = 0.2\nx [mm],v_z [cm/s]\n10,95\n0,102\n20,40\n")
    prof = experiment.load(str(p)).profiles[0]
    assert prof.axis == "x" and prof.at == ("z/W", 0.2) and prof.source == "digitized"
    np.testing.assert_allclose(prof.coord, [0.0, 0.01, 0.02])
    np.testing.assert_allclose(prof.values, [1.02, 0.95, 0.40])


def test_user_csv_axial_holdup_in_percent(tmp_path):
    p = tmp_path / "holdup.csv"
    p.write_text("z [cm],alpha_s [%]\n1,5\n3,7.5\n")
    prof = experiment.load_csv(p).profiles[0]
    assert prof.axis == "z" and prof.at is None
    np.testing.assert_allclose(prof.coord, [0.01, 0.03]); np.testing.assert_allclose(prof.values, [0.05, 0.075])


BAD = [
    ("x,v_z\n0,1\n1,2\n", "column 1", "must be one of x"),
    ("x [mm],v_z [km/h]\n0,1\n1,2\n", "column 2", "unit of v_z must be one of"),
    ("x [inch],v_z [m/s]\n0,1\n1,2\n", "column 1", "unit of x must be one of"),
    ("x [mm],temperature [K]\n0,1\n1,2\n", "column 2", "must be one of v_z"),
    ("x [mm],v_z [m/s],extra [m]\n0,1,2\n", ":1", "two columns"),
    ("# at: z = 3 cm\nx [mm],v_z [m/s]\n0,1\n1,fast\n", ":4", "two numbers"),
    ("# at: z = 3 cm\nx [mm],v_z [m/s]\n0,1\n1,nan\n2,3\n", ":4", "two finite numbers"),
    ("# at: z = 3 cm\nx [mm],v_z [m/s]\ninf,1\n1,2\n", ":3", "two finite numbers"),
    ("x [mm],v_z [m/s]\n0,1\n1,2\n", "bad.csv", "needs a line '# at:"),
    ("# at: z/W = 0.2\nz [m],v_z [m/s]\n0,1\n1,2\n", ":1", "takes no '# at:'"),
    ("# at: depth = 3\nx [mm],v_z [m/s]\n0,1\n1,2\n", ":1", "must look like"),
    ("# at: z = 3 cm\nx [mm],v_z [m/s]\n0,1\n", "bad.csv", "at least two data rows"),
    ("", "bad.csv", "no header line"),
]


@pytest.mark.parametrize("text,key,rule", BAD, ids=[b[2][:20] for b in BAD])
def test_bad_user_csv_is_refused_naming_file_and_rule(tmp_path, text, key, rule):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(SceneError) as err:
        experiment.load(str(p))
    assert key in err.value.key and rule in err.value.rule
    assert "\n" not in str(err.value)


def test_unknown_dataset_name_is_refused():
    with pytest.raises(SceneError, match="dataset name"):
        experiment.load("zhao2008")
