"""Front and back walls of a pseudo-2D slot (tfm/front_back_walls.py) through the coupled solver:
laminar (plane Poiseuille) and turbulent (Dean's channel friction) gas walls.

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
    records = front_back_poiseuille()
    assert len(records) == 2
    for rec in records:
        assert rec["rel_error"] <= rec["tolerance"], rec


def test_turbulent_front_and_back_walls_are_deans_channel_friction():
    """Air at 5 m/s between walls 15 mm apart (Re = 5,135): the turbulent walls' pressure drop is
    Dean's (1978) developed channel flow, C_f = 0.073 Re^(-1/4), -dp/dz = C_f rho U^2 / D + rho g;
    3.7 times the laminar 12 mu U / D^2 at this Re."""
    rho, mu, u, gap = 1.225, 1.7894e-5, 5.0, 0.015
    reynolds = rho * u * gap / mu
    expected = (0.073 * reynolds ** -0.25 * rho * u ** 2 / gap + rho * G) * L
    dp = front_back_inlet_pressure(gap, mu, u, rho, L, law="turbulent")
    print(f"\nRe {reynolds:.0f}: inlet pressure {dp:.6f} Pa, Dean + gas column {expected:.6f} Pa")
    assert dp == pytest.approx(expected, rel=1e-3)
    laminar = front_back_inlet_pressure(gap, mu, u, rho, L)
    assert laminar == pytest.approx((12.0 * mu * u / gap ** 2 + rho * G) * L, rel=1e-3)


def test_slow_gas_between_turbulent_walls_keeps_the_laminar_friction():
    """Below Re = (12/0.073)^(4/3) = 897 the turbulent law's floor is plane Poiseuille: air at
    0.2 m/s in 15 mm, Re 205."""
    rho, mu, u, gap = 1.225, 1.7894e-5, 0.2, 0.015
    expected = (12.0 * mu * u / gap ** 2 + rho * G) * L
    assert front_back_inlet_pressure(gap, mu, u, rho, L, law="turbulent") == pytest.approx(expected, rel=1e-3)
