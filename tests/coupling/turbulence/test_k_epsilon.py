"""The standard k-epsilon model's pieces (coupling.turbulence): the Launder & Spalding (1974)
coefficients and their validation, the eddy viscosity and production (numpy and UFL), the inlet k
and epsilon against the hand formulas of the Fluent and OpenFOAM convention, and the step of
coupling.turbulence.k_epsilon_step in homogeneous shear and under the Kolmogorov bound of its time
scale against the model's ODEs."""
import dataclasses
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI
from scipy.integrate import solve_ivp

from coupling.fem.cellwise import CellwiseFields
from coupling.turbulence import inlet
from coupling.turbulence.k_epsilon import (STANDARD, KEpsilonCoefficients, eddy_viscosity, production,
                                           strain_rate)
from coupling.turbulence.k_epsilon_step import KEpsilonStep


def test_the_coefficients_are_launder_and_spalding_1974():
    assert dataclasses.astuple(STANDARD) == (0.09, 1.44, 1.92, 1.0, 1.3)
    with pytest.raises(dataclasses.FrozenInstanceError):
        STANDARD.c_2 = 1.0


@pytest.mark.parametrize("field", ["c_mu", "c_1", "c_2", "sigma_k", "sigma_eps"])
@pytest.mark.parametrize("bad", [0.0, -0.5, math.nan, math.inf, "1.3", True, None])
def test_a_bad_coefficient_is_refused_naming_the_field(field, bad):
    with pytest.raises(ValueError, match=rf"\b{field}\b"):
        KEpsilonCoefficients(**{field: bad})


def test_eddy_viscosity_and_production_by_hand():
    """mu_t = rho C_mu k^2/eps; in simple shear u = (gamma y, 0) 2 S:S = gamma^2, so P_k = mu_t gamma^2."""
    rho, k, eps, gamma = 1.2, 2.0, 5.0, 40.0
    mu_t = eddy_viscosity(rho, k, eps)
    assert mu_t == pytest.approx(1.2 * 0.09 * 4.0 / 5.0, rel=1e-15)
    grad_u = np.array([[0.0, gamma], [0.0, 0.0]])
    assert np.allclose(strain_rate(grad_u), [[0.0, 20.0], [20.0, 0.0]])
    assert production(mu_t, strain_rate(grad_u)) == pytest.approx(mu_t * gamma ** 2, rel=1e-14)
    many = np.stack([grad_u, 2.0 * grad_u, np.eye(2)])      # and a pure stretching: 2 S:S = 2 * 2
    assert np.allclose(production(1.0, strain_rate(many)), [gamma ** 2, 4.0 * gamma ** 2, 4.0])
    assert eddy_viscosity(rho, k, eps, dataclasses.replace(STANDARD, c_mu=0.18)) == pytest.approx(2.0 * mu_t)


def test_the_ufl_forms_give_the_same_numbers():
    """The same functions with UFL operands (what k_epsilon_step builds) evaluate to the hand values."""
    cells = CellwiseFields(3, ["rho", "k", "eps", "gamma"])
    g = cells["gamma"]
    mu_t = eddy_viscosity(cells["rho"], cells["k"], cells["eps"])
    p_k = cells.compile(production(mu_t, strain_rate(ufl.as_matrix([[0.0, g], [0.0, 0.0]]))))
    values = dict(rho=[1.2, 1.0, 900.0], k=[2.0, 0.1, 1e-3], eps=[5.0, 0.3, 1e-2], gamma=[40.0, 1.0, 7.0])
    rho, k, eps, gamma = (np.array(values[n]) for n in ("rho", "k", "eps", "gamma"))
    assert np.allclose(p_k(**values), rho * 0.09 * k ** 2 / eps * gamma ** 2, rtol=1e-13)


def test_inlet_k_and_epsilon_by_hand():
    """The zhao2008-slot jet (26.7 m/s through 9 mm) at I = 5 %, l = 0.07 x 9 mm:
    k = 3/2 (0.05 x 26.7)^2 = 2.6733 m2/s2, eps = 0.09^0.75 k^1.5/l."""
    k, eps = inlet.inlet_turbulence(26.7, 0.05, 0.07 * 9e-3)
    assert k == pytest.approx(1.5 * 1.335 ** 2, rel=1e-14)
    assert k == pytest.approx(2.6733375, rel=1e-12)
    assert eps == pytest.approx(0.16431676725154984 * 2.6733375 ** 1.5 / 6.3e-4, rel=1e-12)
    assert inlet.inlet_k(np.array([0.0, 10.0]), 0.1) == pytest.approx([0.0, 1.5])
    assert inlet.inlet_epsilon(1.5, 0.01, dataclasses.replace(STANDARD, c_mu=0.1)) == pytest.approx(
        0.1 ** 0.75 * 1.5 ** 1.5 / 0.01)


@pytest.mark.parametrize("call, named", [
    (lambda: inlet.inlet_k(10.0, 0.0), "turbulence intensity"),
    (lambda: inlet.inlet_k(10.0, 1.5), "turbulence intensity"),
    (lambda: inlet.inlet_k(10.0, math.nan), "turbulence intensity"),
    (lambda: inlet.inlet_k(-1.0, 0.05), "inlet speed"),
    (lambda: inlet.inlet_epsilon(1.0, 0.0), "turbulence length scale"),
    (lambda: inlet.inlet_epsilon(1.0, -0.01), "turbulence length scale"),
    (lambda: inlet.inlet_epsilon(-1.0, 0.01), "inlet k"),
    (lambda: inlet.inlet_turbulence(10.0, 0.05, math.inf), "turbulence length scale"),
])
def test_a_bad_inlet_value_is_refused_naming_it(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_the_step_in_homogeneous_shear_follows_the_model_odes():
    """Uniform k, eps in u = (gamma y, 0) with zero-flux walls stay uniform, and follow
    dk/dt = C_mu k^2/eps gamma^2 - eps, deps/dt = C_1 C_mu k gamma^2 - C_2 eps^2/k (alpha, rho
    cancel); first order in dt: the error halves with dt."""
    gamma, k0, eps0, t_end = 10.0, 1.0, 1.0, 0.2

    def rhs(_, y):
        k, eps = y
        return [0.09 * k ** 2 / eps * gamma ** 2 - eps, 1.44 * 0.09 * k * gamma ** 2 - 1.92 * eps ** 2 / k]

    k_ode = solve_ivp(rhs, (0.0, t_end), [k0, eps0], rtol=1e-11, atol=1e-12).y[0, -1]
    box = mesh.create_unit_square(MPI.COMM_SELF, 3, 3)
    space = fem.FunctionSpace(box, ("Lagrange", 1))
    x = ufl.SpatialCoordinate(box)
    errors = []
    for steps in (200, 400):
        model = KEpsilonStep(space, ufl.as_vector((gamma * x[1], 0.0)), 0.6, 1.225, 1.8e-5, t_end / steps)
        model.set_state(k0, eps0)
        for _ in range(steps):
            model.step()
        assert np.ptp(model.k.x.array) < 1e-10 * model.k.x.array.max()
        errors.append(abs(model.k.x.array.mean() - k_ode) / k_ode)
    assert errors[1] < 0.01, errors
    assert 1.7 < errors[0] / errors[1] < 2.3, errors


DURBIN_C_T = 6.0   # Durbin (1991): T = max(k/eps, C_T (nu/eps)^1/2)


def test_the_time_scale_is_bounded_by_the_kolmogorov_scale():
    """Uniform k far below the Kolmogorov bound (k0 = 1e-10 m2/s2 beside eps0 = 1 m2/s3, nu =
    1.5e-5 m2/s: k0/eps0 = 1e-10 s against C_T (nu/eps0)^1/2 = 2.3e-2 s), at rest: with
    T = max(k/eps, C_T (nu/eps)^1/2) the model is dk/dt = -k/T and deps/dt = -C_2 eps/T, integrated by
    scipy; the step follows it within 1 % at 400 steps, first order. Without the bound the rates
    would be eps/k = 1e10 1/s and k would vanish (checked on 2026-12-23: C_T = 1e-12 fails with a
    relative error of 1.0, C_T = 3 with 0.64)."""
    rho, mu = 1.2, 1.8e-5
    nu, k0, eps0, t_end = mu / rho, 1e-10, 1.0, 0.05

    def rhs(_, y):
        k, eps = y
        T = max(k / eps, DURBIN_C_T * math.sqrt(nu / eps))
        return [-k / T, -1.92 * eps / T]

    k_ode, eps_ode = solve_ivp(rhs, (0.0, t_end), [k0, eps0], method="LSODA", rtol=1e-11, atol=1e-30).y[:, -1]
    box = mesh.create_unit_square(MPI.COMM_SELF, 2, 2)
    space = fem.FunctionSpace(box, ("Lagrange", 1))
    errors = []
    for steps in (200, 400):
        model = KEpsilonStep(space, np.zeros(2), 1.0, rho, mu, t_end / steps, k_min=1e-30, eps_min=1e-30)
        model.set_state(k0, eps0)
        for _ in range(steps):
            model.step()
        k, eps = model.k.x.array.mean(), model.eps.x.array.mean()
        assert abs(eps / eps_ode - 1.0) < 0.01, (eps, eps_ode)
        errors.append(abs(k - k_ode) / k_ode)
    assert errors[1] < 0.01, errors
    assert 1.7 < errors[0] / errors[1] < 2.3, errors
    assert k_ode > 0.1 * k0   # the bound acts: eps/k0 = 1e10 1/s would have taken k to nothing


def test_the_step_refuses_a_space_other_than_p1():
    box = mesh.create_unit_square(MPI.COMM_SELF, 1, 1)
    with pytest.raises(ValueError, match="P1"):
        KEpsilonStep(fem.FunctionSpace(box, ("Lagrange", 2)), np.zeros(2), 1.0, 1.0, 1e-5, 0.1)
    with pytest.raises(ValueError, match="picard"):
        KEpsilonStep(fem.FunctionSpace(box, ("Lagrange", 1)), np.zeros(2), 1.0, 1.0, 1e-5, 0.1, picard=0)


def test_an_inlet_advected_into_a_box_keeps_k_and_eps_positive():
    """Inlet k, eps (inlet.inlet_turbulence, Dirichlet on x = 0) carried by u = (U, 0) into a box of
    low turbulence: k and eps stay positive and finite, and the inlet values enter the box."""
    box = mesh.create_unit_square(MPI.COMM_SELF, 8, 4)
    space = fem.FunctionSpace(box, ("Lagrange", 1))
    k_in, eps_in = inlet.inlet_turbulence(2.0, 0.1, 0.05)
    dofs = fem.locate_dofs_geometrical(space, lambda x: np.isclose(x[0], 0.0))
    bcs = ([fem.dirichletbc(float(k_in), dofs, space)], [fem.dirichletbc(float(eps_in), dofs, space)])
    model = KEpsilonStep(space, np.array([2.0, 0.0]), 1.0, 1.225, 1.8e-5, 0.02, k_bcs=bcs[0], eps_bcs=bcs[1])
    model.set_state(1e-4 * k_in, 1e-4 * eps_in)
    for _ in range(20):
        model.step()
    for field in (model.k, model.eps):
        assert np.all(np.isfinite(field.x.array)) and field.x.array.min() > 0.0
    assert np.allclose(model.k.x.array[dofs], k_in) and model.k.x.array.mean() > 0.1 * k_in
