"""Profile extraction on synthetic fields with known answers (tests/studies/synthetic_bed.py):
every expected number below follows by hand from the piecewise-linear fields defined there."""
import math

import numpy as np
import pytest
from synthetic_bed import synthetic_result

from studies.analysis import profiles
from studies.errors import SceneError


@pytest.fixture(scope="module")
def ds():
    return synthetic_result(theta=True)


def test_axial_profiles_on_the_axis(ds):
    """On x = 0 (between the columns at +-2 mm, both in the flat spout core) v_z = V(z), which at the
    row z = 0.030 m is V_max 0.030/0.06 = 0.5 m/s; the hold-up is 0.05 in the spout."""
    v, a = profiles.axial_velocity(ds), profiles.axial_holdup(ds)
    assert v.attrs["units"] == "m/s" and a.attrs["units"] == "1" and v.dims == ("z",)
    assert float(v.sel(z=0.030, method="nearest")) == pytest.approx(0.5)
    assert float(a.sel(z=0.050, method="nearest")) == pytest.approx(0.05)


def test_heights_in_three_forms(ds):
    """z/W = 0.2 with W = 0.152 m is 0.0304 m (seed 002 Fig. 3a); H/H0 = 0.3 with H0 = 0.10 m is 0.03 m."""
    assert profiles.height_z(ds, "z/W=0.2") == pytest.approx(0.0304)
    assert profiles.height_z(ds, "H/H0=0.3") == pytest.approx(0.03)
    assert profiles.height_z(ds, "z=30.4 mm") == pytest.approx(0.0304)
    with pytest.raises(SceneError, match="height"):
        profiles.parse_height("x=3")


def test_radial_velocity_and_speed_between_rows(ds):
    """At z = 0.0304 m (between rows 0.030 and 0.034, where V is linear) v_z(x) = 0.0304/0.06 f(x):
    0.50667 m/s in the core, a quarter of it at x = 14 mm (f = 0.25), -1/2 of it in the
    annulus; |v| = 1.25 |v_z|."""
    z = profiles.height_z(ds, "z/W=0.2")
    v, s = profiles.radial_velocity(ds, z), profiles.radial_speed(ds, z)
    core = 0.0304 / 0.06
    assert float(v.sel(x=0.002, method="nearest")) == pytest.approx(core)
    assert float(v.sel(x=0.014, method="nearest")) == pytest.approx(0.25 * core)
    assert float(v.sel(x=-0.05, method="nearest")) == pytest.approx(-0.5 * core)
    np.testing.assert_allclose(s.values, 1.25 * np.abs(v.values), rtol=1e-12)
    assert s.attrs["units"] == "m/s"


def test_fountain_height(ds):
    """V(z) falls through zero at H_f = 0.135 m; the bracketing rows 0.134 and 0.138 lie on one
    linear piece, so the interpolated crossing is exact."""
    assert profiles.fountain_height(ds) == pytest.approx(0.135, abs=1e-12)


@pytest.mark.parametrize("h_f", [0.118, 0.150, 0.2011])
def test_fountain_height_follows_the_field(h_f):
    ds = synthetic_result(h_f=h_f, solids_top=0.25)
    assert profiles.fountain_height(ds) == pytest.approx(h_f, abs=1e-9)


def test_fountain_ends_where_solids_vanish():
    """With V positive up to 0.3 m but solids only up to 0.16 m (alpha_s = 0 from the row 0.162 m),
    the axial v_z of the solids is 0 there: the fountain ends at that first empty row, 0.162 m."""
    ds = synthetic_result(h_f=0.30)
    assert profiles.fountain_height(ds) == pytest.approx(0.162)


def test_no_spout_through_the_bed_gives_nan():
    """A fountain below the bed surface (H_f = 0.08 m < H0): no crossing above the bed."""
    assert math.isnan(profiles.fountain_height(synthetic_result(h_f=0.08)))


def test_maximum_spout_velocity(ds):
    """The peak of V lies at z_peak = 0.06 m, between rows; the largest row value is at 0.062 m:
    V = (0.135 - 0.062) / 0.075 = 0.97333 m/s."""
    v, z = profiles.max_spout_velocity(ds)
    assert v == pytest.approx(0.073 / 0.075) and z == pytest.approx(0.062)


def test_spout_boundary_by_velocity_and_by_fraction(ds):
    """Velocity: f crosses 0 at |x| = R_s = 16 mm on both sides; fraction: alpha_s reaches the
    mid-value (0.05 + 0.6) / 2 = 0.325 at |x| = 8 + 12 (0.275 / 0.55) = 14 mm."""
    left, right = profiles.spout_boundary(ds, 0.05)
    assert (left, right) == (pytest.approx(-0.016), pytest.approx(0.016))
    assert profiles.spout_diameter(ds, 0.05, "fraction") == pytest.approx(0.028)
    with pytest.raises(SceneError, match="criterion"):
        profiles.spout_boundary(ds, 0.05, "colour")


def test_spout_widens_up_the_bed():
    """R_s(z) = 10 mm + 0.1 z: at the rows z = 0.022, 0.042, 0.082 m the diameter is 2 R_s(z)."""
    ds = synthetic_result(r_s=lambda z: 0.010 + 0.1 * z)
    zs = np.array([0.022, 0.042, 0.082])
    d = profiles.spout_diameter_profile(ds, zs)
    np.testing.assert_allclose(d.values, 2 * (0.010 + 0.1 * zs), atol=1e-12)
    assert d.attrs["units"] == "m"


def test_spout_width_at_half_the_static_bed():
    """zhao2008-slot's static bed is H0 = 0.1 m: the width is read at z = 0.05 m (a row of the
    averaging grid), where R_s(z) = 10 mm + 0.1 z gives D_s = 2 R_s(0.05) = 30 mm."""
    ds = synthetic_result(r_s=lambda z: 0.010 + 0.1 * z)
    width, z = profiles.spout_width_mid_bed(ds)
    assert z == pytest.approx(0.05)
    assert width == pytest.approx(2 * (0.010 + 0.1 * 0.05), rel=1e-9)


@pytest.mark.parametrize("x_c", [0.0, 0.024, -0.012])
def test_spout_centre_follows_a_spout_moved_off_the_axis(x_c):
    """The pattern moved by x_c, a multiple of the 4 mm grid spacing: the grid's columns lie
    symmetrically about x_c over the upward flux (|x - x_c| < R_s = 16 mm), so the flux-weighted
    centre is x_c itself and the width about it 2 R_s; the axis profile then no longer holds the
    spout's maximum."""
    ds = synthetic_result(x_c=x_c)
    centre, z = profiles.spout_centre_mid_bed(ds)
    assert z == pytest.approx(0.05)
    assert centre == pytest.approx(x_c, abs=1e-12)
    # the width is read out from that centre: v_z falls through zero at |x - x_c| = R_s on both sides
    assert profiles.spout_width_mid_bed(ds)[0] == pytest.approx(2 * 0.016, abs=1e-12)
    assert profiles.spout_boundary(ds, 0.05, centre=centre) == (pytest.approx(x_c - 0.016), pytest.approx(x_c + 0.016))
    if abs(x_c) > 0.016:   # the axis is outside the spout: its v_z is the annulus's -V/2
        assert float(profiles.axial_velocity(ds).interp(z=0.05)) < 0.0


def test_a_spout_leaning_on_the_wall_is_as_wide_as_it_reaches():
    """Moved to x_c = 66 mm the spout (|x - x_c| < 16 mm) runs past the outermost grid column, 74 mm:
    v_z there is still V (f = 1), so its right edge is that column and its left one x_c - R_s = 50 mm
    (a column, where f = 0): 24 mm wide, whatever the truncated flux puts its centre at."""
    ds = synthetic_result(x_c=0.066)
    assert 0.050 < profiles.spout_centre_mid_bed(ds)[0] < 0.066
    assert profiles.spout_width_mid_bed(ds)[0] == pytest.approx(0.024, abs=1e-12)


def test_spout_centre_is_nan_where_no_solids_rise():
    """Above the solids (solids_top = 0.16 m) alpha_s = 0 everywhere: no upward flux, no centre."""
    assert math.isnan(profiles.spout_centre(synthetic_result(), 0.17))


def test_granular_temperature_when_present(ds):
    """Theta = 1e-3 (1 + z): 1.05e-3 m2/s2 at z = 0.05 m on the axis and across the bed."""
    th = profiles.granular_temperature_axis(ds)
    assert float(th.interp(z=0.05)) == pytest.approx(1.05e-3)
    assert th.attrs["units"] == "m2/s2"
    np.testing.assert_allclose(profiles.granular_temperature_at(ds, 0.05).values, 1.05e-3)
    assert profiles.granular_temperature_axis(synthetic_result()) is None


def test_height_outside_the_grid_is_refused(ds):
    with pytest.raises(SceneError, match="within the averaging grid"):
        profiles.radial_velocity(ds, 0.9)


def test_axisymmetric_runs_use_the_innermost_column():
    """Conical scene, r = 2, 6, ... mm: on the axis the r = 2 mm column (f = 1, V(0.030) = 0.5 m/s);
    the spout edge at r = 16 mm gives a diameter of 32 mm; H0 = 0.325 m is above the synthetic
    fountain, so the fountain is searched from z = 0.1 m given explicitly."""
    ds = synthetic_result("conical")
    assert float(profiles.axial_velocity(ds).sel(z=0.030, method="nearest")) == pytest.approx(0.5)
    assert profiles.spout_boundary(ds, 0.05) == (pytest.approx(-0.016), pytest.approx(0.016))
    assert profiles.fountain_height(ds, above=0.1) == pytest.approx(0.135)
    assert math.isnan(profiles.fountain_height(ds))
