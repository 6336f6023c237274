"""Granular energy equation against Haff's law (homogeneous cooling).

A bed at rest (u_s = 0), uniform alpha_s and Theta, no production and no gas: seed 001 Eq. 3 reduces to
3/2 alpha_s rho_s dTheta/dt = -gamma = -D Theta^(3/2), i.e. dTheta/dt = -c Theta^(3/2) with
c = 2 D/(3 alpha_s rho_s) = 8 (1 - e^2) alpha_s g0 / (d sqrt(pi)), whose exact solution is
Theta(t) = Theta_0 / (1 + c sqrt(Theta_0) t / 2)^2 (Haff, J. Fluid Mech. 134 (1983) 401).
The discrete scheme is the coupled solver's granular energy step (tfm/granular_energy_step.py: DG0,
backward Euler, dissipation linearised about the old Theta); it must converge at first order in dt
and keep Theta > 0. The set-up is
tfm.verification.HaffCooling (what `spoutbed verify tfm.granular_temperature_haff` runs).
"""
import pytest

from tfm.verification import HaffCooling, granular_temperature_haff


@pytest.fixture(scope="module")
def cooling():
    return HaffCooling()


def test_haff_cooling_first_order_in_dt(cooling):
    assert cooling.exact(cooling.t_end) < cooling.theta_0 / 10  # strong cooling over the run
    res = cooling.convergence(steps=(10, 20, 40, 80, 160))
    errors, rates = res["errors"], res["orders"]
    print("\nHaff cooling: dt = T/" + ", T/".join(map(str, res["steps"])))
    print("relative errors", ["%.3e" % x for x in errors])
    print("observed orders", ["%.3f" % r for r in rates])
    assert res["lowest"] > 0.0 and res["negative"] == 0
    assert res["spread"] < 1e-12 * cooling.theta_0  # stays homogeneous
    assert abs(rates[-1] - 1.0) < 0.2 and abs(rates[-2] - 1.0) < 0.2
    assert errors[-1] < 0.05


def test_verify_case_follows_its_parameters():
    """A more elastic bed cools more slowly; the case's expected value is Haff's law for it."""
    records = granular_temperature_haff(restitution=0.95)
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records
    assert records[0]["expected"] == pytest.approx(HaffCooling(restitution=0.95).exact(0.02), rel=1e-15)
