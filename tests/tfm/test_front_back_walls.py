"""Front and back walls of a pseudo-2D slot (tfm/front_back_walls.py) through the coupled solver.

Gas alone driven up a column whose side walls slip (so the in-plane flow is a plug) between front
and back walls D apart: in steady state the depth-averaged momentum balance is plane Poiseuille flow
between parallel plates, -dp/dz = 12 mu U / D^2 + rho_g g (Batchelor 1967, Sec. 4.2: the mean
velocity of pressure-driven flow between plates is U = -dp/dz D^2 / (12 mu)). The expected value
is computed here from that formula, not from the code.
"""
import pytest

from tfm.verification import front_back_inlet_pressure, front_back_poiseuille

MU, U, RHO, L, G = 1e-3, 0.2, 1.0, 0.05, 9.81


@pytest.mark.parametrize("gap", [0.01, 0.02])
def test_gas_between_front_and_back_walls_is_plane_poiseuille(gap):
    dp = front_back_inlet_pressure(gap, MU, U, RHO, L)
    expected = (12.0 * MU * U / gap ** 2 + RHO * G) * L
    print(f"\nD = {gap} m: inlet pressure {dp:.6f} Pa, plane Poiseuille + gas column {expected:.6f} Pa")
    assert dp == pytest.approx(expected, rel=1e-3)


def test_no_front_back_walls_leaves_the_gas_column_only():
    assert front_back_inlet_pressure(None, MU, U, RHO, L) == pytest.approx(RHO * G * L, rel=1e-3)


def test_verify_case_is_within_its_tolerance():
    (rec,) = front_back_poiseuille()
    assert rec["rel_error"] <= rec["tolerance"], rec
