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


def _uniform_shear_step(realizability, shear=100.0, k0=1.0, dt=1e-3):
    """One KEpsilonStep in u = (S y, 0) on the unit square from uniform k0 and eps0 = S k0/10 (S k/eps
    = 10, beyond Durbin's bound): k stays uniform (no gradient to advect or diffuse). Returns
    (k after the step, eps0)."""
    import numpy as np
    from dolfinx import fem, mesh
    from mpi4py import MPI
    m = mesh.create_unit_square(MPI.COMM_WORLD, 4, 4)
    space = fem.FunctionSpace(m, ("Lagrange", 1))
    u = fem.Function(fem.VectorFunctionSpace(m, ("Lagrange", 1)))
    u.interpolate(lambda x: np.vstack([shear * x[1], 0.0 * x[0]]))
    step = k_epsilon_step.KEpsilonStep(space, u, 1.0, 1.2, 1e-12, dt, realizability=realizability)
    eps0 = shear * k0 / 10.0
    step.set_state(k0, eps0)
    step.step()
    return step.k.x.array, eps0


def test_the_realizability_bound_limits_the_transported_eddy_viscosity():
    """With realizability 0.6 the k equation's mu_t* (its production here) takes Durbin's (1996)
    time scale T = min(k/eps, 0.6/(sqrt(6) C_mu |S|)), |S| = S/sqrt(2) in simple shear; without it
    T = k/eps. Backward Euler with the lumped sink: k1 = (k0/dt + C_mu k0 T S^2)/(1/dt + eps0/k0)."""
    import numpy as np
    shear, k0, dt, c_mu = 100.0, 1.0, 1e-3, STANDARD.c_mu
    for realizability in (None, 0.6):
        k1, eps0 = _uniform_shear_step(realizability, shear, k0, dt)
        t_scale = k0 / eps0 if realizability is None else min(k0 / eps0, 0.6 / (math.sqrt(6.0) * c_mu * shear / math.sqrt(2.0)))
        expected = (k0 / dt + c_mu * k0 * t_scale * shear ** 2) / (1.0 / dt + eps0 / k0)
        assert np.allclose(k1, expected, rtol=1e-10), (realizability, k1.min(), k1.max(), expected)
    assert 0.6 / (math.sqrt(6.0) * c_mu * shear / math.sqrt(2.0)) < k0 / eps0   # the bound acts here
