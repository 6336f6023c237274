"""The gas's friction on the front and back walls (coupling/closures/front_back_gas.py): the
closure against values worked by hand, and through the CFD-DEM gas solver (coupling.gas_vans)
against developed flow between plates. The expected values are computed here from the published
formulas: plane Poiseuille, tau_w = 6 mu U / D (Batchelor 1967), and Dean's (1978) channel friction
C_f = 0.073 Re^(-1/4), Re = rho U D / mu."""
import pytest

from coupling import verification as cv
from coupling.closures.front_back_gas import sink_coefficient
from coupling.closures.math_ops import PY_OPS

RHO, MU, GAP, G, L = 1.225, 1.7894e-5, 0.015, 9.81, 0.05


def test_laminar_coefficient_is_the_hele_shaw_cell_by_hand():
    """12 mu / D^2 = 12 x 1.7894e-5 / 2.25e-4 = 0.95435 kg/m3/s, whatever the speed."""
    for speed in (0.0, 1.0, 30.0):
        assert sink_coefficient(PY_OPS, "laminar", speed, RHO, MU, GAP) == pytest.approx(0.95435, rel=1e-4)


def test_turbulent_coefficient_is_deans_friction_by_hand():
    """At 25 m/s: Re = 1.225 x 25 x 0.015 / 1.7894e-5 = 25,671.7, Re^(1/4) = 12.658, C_f = 0.073/12.658
    = 5.7672e-3, k = C_f rho U / D = 5.7672e-3 x 1.225 x 25 / 0.015 = 11.775 kg/m3/s."""
    assert sink_coefficient(PY_OPS, "turbulent", 25.0, RHO, MU, GAP) == pytest.approx(11.775, rel=1e-3)


def test_turbulent_coefficient_falls_to_the_laminar_one_below_re_897():
    """(12/0.073)^(4/3) = 897.6: at U = 0.8 m/s (Re 822) and at rest, the floor 12 mu / D^2."""
    laminar = 12.0 * MU / GAP ** 2
    for speed in (0.0, 0.8):
        assert sink_coefficient(PY_OPS, "turbulent", speed, RHO, MU, GAP) == pytest.approx(laminar, rel=1e-12)
    assert sink_coefficient(PY_OPS, "turbulent", 1.0, RHO, MU, GAP) > laminar


def test_an_unknown_law_is_refused():
    with pytest.raises(ValueError, match="front and back gas walls"):
        sink_coefficient(PY_OPS, "rough", 1.0, RHO, MU, GAP)


@pytest.mark.parametrize("law, speed", [("laminar", 0.5), ("turbulent", 5.0)])
def test_cfd_dem_gas_between_front_and_back_walls(law, speed):
    """Air alone up a slip-walled column: the pressure drop less the gas column is the walls'
    friction, 12 mu U L / D^2 (laminar) or C_f rho U^2 L / D (turbulent), to 1e-3."""
    reynolds = RHO * speed * GAP / MU
    friction = (12.0 * MU * speed / GAP ** 2 if law == "laminar"
                else 0.073 * reynolds ** -0.25 * RHO * speed ** 2 / GAP)
    dp = cv.front_back_channel_pressure(law, GAP, speed, L) - RHO * G * L
    print(f"\n{law}, Re {reynolds:.0f}: {dp:.6f} Pa against {friction * L:.6f} Pa")
    assert dp == pytest.approx(friction * L, rel=1e-3)


def test_cfd_dem_gas_without_front_and_back_walls_has_no_friction():
    """front_back_gas None (the default: nothing built): the drop is the gas column's, to 1e-5 of it."""
    assert cv.front_back_channel_pressure(None, GAP, 5.0, L) == pytest.approx(RHO * G * L, rel=1e-5)


def test_verify_case_is_within_its_tolerance():
    records = cv.front_back_friction()
    assert len(records) == 2
    for rec in records:
        assert rec["rel_error"] <= rec["tolerance"], rec
