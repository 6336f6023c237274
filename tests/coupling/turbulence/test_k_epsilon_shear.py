"""coupling.k_epsilon_homogeneous_shear (coupling/verification_turbulence.py): the case passes, its
equilibrium is the fixed point of the model's ODEs integrated numerically, and it fails when the
production's C_1 term is wrong (C_1 halved) or the production is dropped."""
import dataclasses
import math

from scipy.integrate import solve_ivp

from coupling import verification_turbulence as vt
from coupling.turbulence import k_epsilon_step
from coupling.turbulence.k_epsilon import STANDARD
from studies.runs.verify import all_within_tolerance, suites


def test_the_case_passes_and_is_in_the_coupling_suite():
    assert suites()["coupling.k_epsilon_homogeneous_shear"] is vt.k_epsilon_homogeneous_shear
    records = vt.k_epsilon_homogeneous_shear()
    assert all_within_tolerance(records), records
    assert records[0]["expected"] == 0.92 / 0.44


def test_the_equilibrium_is_where_the_odes_go():
    """dk/dt = C_mu k^2/eps S^2 - eps, deps/dt = (C_1 C_mu k S^2 - C_2 eps^2/k) integrated to S t = 60."""
    def rhs(_, y):
        k, eps = math.exp(y[0]), math.exp(y[1])      # logs: k grows by e^13
        p = 0.09 * k ** 2 / eps
        return [(p - eps) / k, (1.44 * p - 1.92 * eps) / k]

    y = solve_ivp(rhs, (0.0, 60.0), [0.0, 0.0], rtol=1e-10, atol=1e-12).y[:, -1]
    p_eps, sk_eps, growth = vt.shear_equilibrium()
    assert math.isclose(math.exp(y[0] - y[1]), sk_eps, rel_tol=1e-6)
    assert math.isclose(rhs(0, y)[0], growth, rel_tol=1e-6)


def test_halving_c_1_fails_the_case():
    records = vt.k_epsilon_homogeneous_shear(coefficients=dataclasses.replace(STANDARD, c_1=0.72))
    assert not all_within_tolerance(records)


def test_dropping_the_production_fails_the_case(monkeypatch):
    monkeypatch.setattr(k_epsilon_step, "production", lambda mu_t, strain: 0.0 * mu_t)
    records = vt.k_epsilon_homogeneous_shear()
    assert not all_within_tolerance(records)
