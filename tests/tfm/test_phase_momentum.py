"""The skew-symmetric convection of tfm/phase_momentum.py against the identities that define it.

For a velocity u and any solids fraction alpha (here DG0 with jumps of seven orders of magnitude
between neighbouring cells, as at the surface of a packed bed):

- work: the convection tested with u itself is the kinetic energy carried through the boundary and
  nothing else, b(u; u, u) = 1/2 int_dOmega alpha rho (u . n) |u|^2 ds; the advective form
  alpha rho (grad u) u tested with u is not (it differs by -1/2 int div(alpha u) |u|^2, which the
  jumps of alpha make large);
- time derivative: alpha^n rho (u - u^n)/dt . u + 1/2 rho (alpha - alpha^n)/dt |u|^2
  = [alpha rho |u|^2 - alpha^n rho |u^n|^2 + alpha^n rho |u - u^n|^2] / (2 dt)  (pointwise algebra);
- consistency: for a smooth alpha and u with div(alpha u) = 0 (alpha = 1 + x, alpha u = (1, 0) plus
  the curl of a stream function) the skew form is the advective one; the assembled vectors agree to
  the discretisation error, which shrinks with h.
"""
import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from tfm.phase_momentum import skew_convection

RHO = 2500.0


def _scalar(form):
    return fem.assemble_scalar(fem.form(form))


def _vector(form):
    return fem.assemble_vector(fem.form(form)).array


def _jumping_fields(n=8, seed=3):
    """A P1 velocity with a nonzero normal part on the boundary and a DG0 alpha of 1e-8..0.6."""
    msh = mesh.create_unit_square(MPI.COMM_SELF, n, n)
    V = fem.VectorFunctionSpace(msh, ("Lagrange", 1))
    Q = fem.FunctionSpace(msh, ("DG", 0))
    rng = np.random.default_rng(seed)
    u, u_n, alpha, alpha_n = fem.Function(V), fem.Function(V), fem.Function(Q), fem.Function(Q)
    u.x.array[:] = rng.uniform(-2.0, 2.0, u.x.array.size)
    u_n.x.array[:] = rng.uniform(-2.0, 2.0, u_n.x.array.size)
    alpha.x.array[:] = 10.0 ** rng.uniform(-8.0, np.log10(0.6), alpha.x.array.size)
    alpha_n.x.array[:] = 10.0 ** rng.uniform(-8.0, np.log10(0.6), alpha_n.x.array.size)
    return msh, V, u, u_n, alpha, alpha_n


def test_skew_convection_does_no_work_inside_the_domain():
    msh, V, u, _, alpha, _ = _jumping_fields()
    v = ufl.TestFunction(V)
    n = ufl.FacetNormal(msh)
    boundary_flux = _scalar(0.5 * alpha * RHO * ufl.dot(u, n) * ufl.inner(u, u) * ufl.ds)
    skew = _vector(skew_convection(alpha, RHO, u, v, ufl.dx, ufl.ds)) @ u.x.array
    advective = _vector(alpha * RHO * ufl.inner(ufl.grad(u) * u, v) * ufl.dx) @ u.x.array
    scale = _scalar(alpha * RHO * ufl.inner(u, u) * ufl.sqrt(ufl.inner(ufl.grad(u), ufl.grad(u))) * ufl.dx)
    assert abs(boundary_flux) > 1e-3 * scale                       # the boundary term is tested, not zero
    assert skew == pytest.approx(boundary_flux, rel=1e-11, abs=1e-12 * scale)
    assert abs(advective - boundary_flux) > 0.05 * scale            # the advective form does work


def test_skew_time_derivative_is_the_kinetic_energy_change():
    msh, V, u, u_n, alpha, alpha_n = _jumping_fields(seed=5)
    v = ufl.TestFunction(V)
    dt = 1e-3
    time_part = (skew_convection(alpha, RHO, u, v, ufl.dx, ufl.ds, alpha_n, dt)
                 - skew_convection(alpha, RHO, u, v, ufl.dx, ufl.ds))
    inertia = alpha_n * RHO * ufl.inner(u - u_n, v) / dt * ufl.dx
    tested = _vector(inertia + time_part) @ u.x.array
    energy = _scalar((alpha * RHO * ufl.inner(u, u) - alpha_n * RHO * ufl.inner(u_n, u_n)
                      + alpha_n * RHO * ufl.inner(u - u_n, u - u_n)) / (2.0 * dt) * ufl.dx)
    assert tested == pytest.approx(energy, rel=1e-11)


def _consistency_gap(n):
    """||F_skew - F_adv|| / ||F_adv|| on an N x N mesh for alpha = 1 + x and
    alpha u = (1, 0) + (dpsi/dy, -dpsi/dx), so that div(alpha u) = 0 exactly (u interpolated in P2)."""
    msh = mesh.create_unit_square(MPI.COMM_SELF, n, n)
    x = ufl.SpatialCoordinate(msh)
    alpha = 1.0 + x[0]
    psi = 0.1 * ufl.sin(np.pi * x[0]) * ufl.sin(np.pi * x[1])
    u_exact = ufl.as_vector((1.0 + psi.dx(1), -psi.dx(0))) / alpha
    V = fem.VectorFunctionSpace(msh, ("Lagrange", 2))
    u = fem.Function(V)
    u.interpolate(fem.Expression(u_exact, V.element.interpolation_points()))
    v = ufl.TestFunction(V)
    dx = ufl.dx(metadata={"quadrature_degree": 8})
    skew = _vector(skew_convection(alpha, RHO, u, v, dx, ufl.ds(metadata={"quadrature_degree": 8})))
    advective = _vector(alpha * RHO * ufl.inner(ufl.grad(u) * u, v) * dx)
    return np.linalg.norm(skew - advective) / np.linalg.norm(advective)


def test_skew_convection_is_the_advective_form_where_continuity_holds():
    coarse, fine = _consistency_gap(8), _consistency_gap(16)
    assert fine < 0.3 * coarse          # the gap is discretisation error: it falls with h (order >= 1.7)
    assert fine < 1e-3
