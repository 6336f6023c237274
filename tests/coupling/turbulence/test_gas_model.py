"""The k-epsilon gas both models build (coupling/turbulence/gas_model.py) and its interaction terms.

- The particle interaction terms of the dispersed model for particles that do not follow the gas's
  fluctuations (-2 beta k, -2 C_3eps beta eps; Elghobashi & Abou-Arab 1983) through the real
  k-epsilon step, in a uniform box at rest, against the model's ODEs integrated by scipy: a factor 2
  or C_3eps that is wrong fails it.
- Durbin's (1996) realizable eddy viscosity against its formula, on both branches of the bound.
"""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI
from scipy.integrate import solve_ivp

from coupling.turbulence.gas_model import realizable_eddy_viscosity
from coupling.turbulence.k_epsilon import STANDARD
from coupling.turbulence.k_epsilon_step import KEpsilonStep

C3_EPS_PUBLISHED = 1.2   # Elghobashi & Abou-Arab (1983)


def _decay_with_particles(beta, k0, eps0, t_end, steps, alpha=0.7, rho=1.2):
    box = mesh.create_unit_square(MPI.COMM_SELF, 2, 2)
    space = fem.FunctionSpace(box, ("Lagrange", 1))
    model = KEpsilonStep(space, np.zeros(2), alpha, rho, 1.8e-5, t_end / steps, STANDARD, interaction=beta)
    model.set_state(k0, eps0)
    for _ in range(steps):
        model.step()
    return float(np.mean(model.k.x.array)), float(np.mean(model.eps.x.array))


def _expected(beta, k0, eps0, t_end, alpha=0.7, rho=1.2):
    """alpha rho dk/dt = -alpha rho eps - 2 beta k; alpha rho deps/dt = -C_2 alpha rho eps^2/k
    - 2 C_3eps beta eps (the published coefficients), by scipy."""
    rate = 2.0 * beta / (alpha * rho)

    def rhs(_, y):
        k, eps = y
        return [-eps - rate * k, -1.92 * eps ** 2 / k - C3_EPS_PUBLISHED * rate * eps]
    sol = solve_ivp(rhs, (0.0, t_end), [k0, eps0], method="LSODA", rtol=1e-11, atol=1e-14)
    return sol.y[0, -1], sol.y[1, -1]


def test_particle_interaction_terms_against_the_model_odes():
    """beta chosen so that the particles' damping rate 2 beta/(alpha rho) is twice the decay rate
    eps0/k0: first order in dt, within 1 % at 800 steps, and the damping visibly acts (k ends at
    less than half of what it is without particles)."""
    beta, k0, eps0, t_end = 8.4, 1.0, 10.0, 0.1
    k_ref, eps_ref = _expected(beta, k0, eps0, t_end)
    k_400, eps_400 = _decay_with_particles(beta, k0, eps0, t_end, 400)
    k_800, eps_800 = _decay_with_particles(beta, k0, eps0, t_end, 800)
    assert abs(k_800 / k_ref - 1.0) < 0.01 and abs(eps_800 / eps_ref - 1.0) < 0.01, (k_800, k_ref, eps_800, eps_ref)
    order = math.log2(abs(k_400 - k_ref) / abs(k_800 - k_ref))
    assert abs(order - 1.0) < 0.2, order
    k_free, _ = _expected(0.0, k0, eps0, t_end)
    assert k_ref < 0.5 * k_free


@pytest.mark.parametrize("shear, branch", [(1.0, "k/eps"), (1e4, "strain bound")])
def test_realizable_eddy_viscosity(shear, branch):
    """mu_t = rho C_mu k min(k/eps, 0.6/(sqrt(6) C_mu |S|)), |S|^2 = S_ij S_ij (Durbin 1996); simple
    shear u = (G y, 0): S_xy = S_yx = G/2, |S| = G/sqrt(2)."""
    box = mesh.create_unit_square(MPI.COMM_SELF, 2, 2)
    rho, k, eps = 1.2, 2.0, 5.0
    u = ufl.as_vector((shear * ufl.SpatialCoordinate(box)[1], 0.0))
    value = fem.assemble_scalar(fem.form(realizable_eddy_viscosity(rho, k, eps, ufl.grad(u)) * ufl.dx))
    time_scale = min(k / eps, 0.6 / (math.sqrt(6.0) * 0.09 * shear / math.sqrt(2.0)))
    assert (time_scale == k / eps) == (branch == "k/eps")
    assert value == pytest.approx(rho * 0.09 * k * time_scale, rel=1e-6)


def test_the_bound_leaves_the_log_layer_alone():
    """In a log layer production balances dissipation, so -uv = C_mu^(1/2) k and S k/eps = C_mu^(-1/2)
    (Pope 2000, ch. 7.1 and 10.4); its shear stress is realizable (the normal stresses are 2/3 k). The
    bound must give the standard mu_t = rho C_mu k^2/eps there: a bound with |S|^2 = 2 S:S cuts it to
    0.82 of it (the error that held a turbulent channel's eddy viscosity 18 % low)."""
    box = mesh.create_unit_square(MPI.COMM_SELF, 2, 2)
    rho, k, c_mu = 1.2, 1.0, 0.09
    shear = 100.0
    eps = shear * k * math.sqrt(c_mu)
    u = ufl.as_vector((shear * ufl.SpatialCoordinate(box)[1], 0.0))
    value = fem.assemble_scalar(fem.form(realizable_eddy_viscosity(rho, k, eps, ufl.grad(u)) * ufl.dx))
    assert value == pytest.approx(rho * c_mu * k ** 2 / eps, rel=1e-9)


@pytest.mark.parametrize("rate", [1.0, 50.0, 1e3])
def test_the_bound_keeps_the_normal_stresses_positive(rate):
    """Plane strain u = (a x, -a y), the strongest strain of a 2D gas: eigenvalues +-a, and the
    Boussinesq normal stress 2/3 k - 2 (mu_t/rho) a must stay >= 0 (realizability, Durbin 1996) at
    any a for k/eps large (a stagnation point's k is overpredicted)."""
    box = mesh.create_unit_square(MPI.COMM_SELF, 2, 2)
    rho, k, eps = 1.2, 4.0, 0.1
    x = ufl.SpatialCoordinate(box)
    u = ufl.as_vector((rate * x[0], -rate * x[1]))
    mu_t = fem.assemble_scalar(fem.form(realizable_eddy_viscosity(rho, k, eps, ufl.grad(u)) * ufl.dx))
    assert 2.0 / 3.0 * k - 2.0 * mu_t / rho * rate >= 0.0


def test_wall_speed_read_from_the_velocity_nodes_equals_its_p1_interpolation():
    """GasTurbulence reads the wall's gas speed from the nodes of a P2 velocity Function at the wall's
    P1 dofs (gas_model._nodes_at) instead of interpolating the velocity into P1: the same values, on a
    mesh whose dofs are numbered differently in the two spaces; an expression gets no nodes."""
    from coupling.turbulence.gas_model import _nodes_at
    square = mesh.create_unit_square(MPI.COMM_SELF, 7, 5)
    p1 = fem.FunctionSpace(square, ("Lagrange", 1))
    u = fem.Function(fem.VectorFunctionSpace(square, ("Lagrange", 2)))
    u.interpolate(lambda x: np.vstack([np.sin(3 * x[0]) + x[1] ** 2, np.cos(2 * x[1]) * x[0]]))
    walls = fem.locate_dofs_geometrical(p1, lambda x: np.isclose(x[0], 0.0) | np.isclose(x[1], 1.0))
    nodes = _nodes_at(u, p1, walls)
    at_p1 = fem.Function(fem.VectorFunctionSpace(square, ("Lagrange", 1)))
    at_p1.interpolate(u)
    want = np.linalg.norm(at_p1.x.array.reshape(-1, 2)[walls], axis=1)
    got = np.linalg.norm(u.x.array.reshape(-1, 2)[nodes], axis=1)
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-14)
    assert not np.array_equal(nodes, walls)
    assert _nodes_at(2.0 * u, p1, walls) is None
