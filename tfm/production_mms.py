"""Manufactured solution of the production two-fluid step (both phases, time dependent, advective).

The coupled backward-Euler residual the solver runs (tfm.coupled_forms.coupled_residual: P1-P1 with
PSPG, the gas advection by SUPG and the solids by the scene's choice, Gidaspow drag, Syamlal-O'Brien
and Lun viscosities, Lun solids pressure with g0, based-ktgf friction and the soft packing bound,
DG0 solids fraction with implicit upwind facet fluxes, first order or from the vertex-limited
reconstruction of tfm.limited_slopes) plus the sources that make these fields the
exact solution on the unit square, t in [0, T] (Roache 2002, the method of manufactured solutions):

    alpha_s = 0.3 + 0.1 sin(pi x) sin(pi y) cos t          (below friction: 0.2 .. 0.4)
    u_q     = U_q (1 + sin t / 2) (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y)),  U_g 0.2, U_s 0.05 m/s
    p       = 10 cos(pi x) cos(pi y) (1 + sin t / 5) Pa,    Theta = 0.01 (1 + sin(pi x) sin(pi y) / 2) m2/s2

In axisymmetric coordinates (TFMParams.coordinates, tfm.form_geometry) the unit square is the (r, z)
half plane of a cylinder of radius 1 with its axis at r = 0, and the fields are regular there: the
scalars' bump is cos(pi r) sin(pi z) (d/dr = 0 on the axis), u_r = U_q (1 + sin t / 2)
sin^2(pi r) sin(2 pi z) (zero on the axis) and u_z = -U_q (1 + sin t / 2) cos^2(pi r / 2) sin^2(pi z)
(even in r, not zero on the axis). The strong sources then take the cylindrical divergences,
written out here from Bird, Stewart & Lightfoot (2002, Appendix B) independently of the weak forms:

    div u      = (1/r) d(r u_r)/dr + du_z/dz,
    (div T)_r  = dT_rr/dr + dT_rz/dz + (T_rr - T_thth)/r,   (div T)_z = dT_zr/dr + dT_zz/dz + T_zr/r,

with T_thth = 2 mu u_r/r + (lambda - 2/3 mu) div u - P in the stresses (the 3x3 tensors of the
coupled forms, so the hoop stresses are verified too). The velocities vanish on the walls r = 1,
z = 0, z = 1; on the axis u_r = 0 is imposed and u_z is free, as in tfm.solver.

The sources are the strong forms of the four balances at the exact fields (UFL differentiation,
with the same closure functions, evaluated at the exact state and time), so what is measured is the
discretisation error: lagged coefficients (O(dt)), backward Euler (O(dt)), P1 velocities, DG0
upwind transport (O(h)) and the stabilisation's inconsistency (the isotropic solids viscosity is
O(h); SUPG and PSPG leave out the viscous second derivatives and the solids-pressure gradient inside
cells, both small here). Velocities vanish on the boundary (Dirichlet), p is pinned at (0, 0).

- space: errors at T against the exact fields on N x N meshes at a dt small enough that the time
  error is below them; observed orders log2(e_N / e_2N);
- time: on one mesh, the difference between the solutions at dt and dt/2 at T (self-convergence,
  free of the spatial error); observed order log2(d_dt / d_dt/2).
"""
from __future__ import annotations

import math

import numpy as np
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import NonlinearProblem
from dolfinx.nls.petsc import NewtonSolver
from mpi4py import MPI
from petsc4py import PETSc

from tfm.coupled_forms import (exchange_coefficient, coupled_residual, momentum_fraction, solids_pressure,
                               solids_viscosities)
from tfm.closures.granular_energy import viscous_stress
from tfm.closures.strain_rate import strain_rate
from tfm.limited_slopes import LimitedSlopes
from tfm.params import TFMParams
from tfm.phase_momentum import gas_stress
from tfm.form_geometry import form_geometry
from tfm.solver import _constants, mixed_space

U_GAS, U_SOLIDS, P_SCALE, THETA_0 = 0.2, 0.05, 10.0, 0.01


def exact_fields(x, t, axisymmetric=False):
    """(alpha_s, u_g, u_s, p, Theta) of the module docstring as UFL of x and the time variable t."""
    pi = math.pi
    if axisymmetric:
        vortex = ufl.as_vector((ufl.sin(pi * x[0]) ** 2 * ufl.sin(2 * pi * x[1]),
                                -ufl.cos(0.5 * pi * x[0]) ** 2 * ufl.sin(pi * x[1]) ** 2))
        bump = ufl.cos(pi * x[0]) * ufl.sin(pi * x[1])
    else:
        vortex = ufl.as_vector((ufl.sin(pi * x[0]) ** 2 * ufl.sin(2 * pi * x[1]),
                                -ufl.sin(2 * pi * x[0]) * ufl.sin(pi * x[1]) ** 2))
        bump = ufl.sin(pi * x[0]) * ufl.sin(pi * x[1])
    alpha_s = 0.3 + 0.1 * bump * ufl.cos(t)
    pulse = 1.0 + 0.5 * ufl.sin(t)
    p = P_SCALE * ufl.cos(pi * x[0]) * ufl.cos(pi * x[1]) * (1.0 + 0.2 * ufl.sin(t))
    return alpha_s, U_GAS * pulse * vortex, U_SOLIDS * pulse * vortex, p, THETA_0 * (1.0 + 0.5 * bump)


def cylindrical_operators(x):
    """(gradient of a vector, divergence of a vector, divergence of a 3x3 tensor) in (r, theta, z)
    without swirl (module docstring), r = x[0]: typed here from Bird, Stewart & Lightfoot (2002),
    not taken from tfm.form_geometry, so that the sources check the forms' operators."""
    r = x[0]

    def gradient(u):
        return ufl.as_matrix([[u[0].dx(0), 0.0, u[0].dx(1)], [0.0, u[0] / r, 0.0], [u[1].dx(0), 0.0, u[1].dx(1)]])

    def vector(u):
        return u[0].dx(0) + u[1].dx(1) + u[0] / r

    def tensor(T):
        return ufl.as_vector((T[0, 0].dx(0) + T[0, 2].dx(1) + (T[0, 0] - T[1, 1]) / r,
                              T[2, 0].dx(0) + T[2, 2].dx(1) + T[2, 0] / r))
    return gradient, vector, tensor


def sources(closures, c, x, t, axisymmetric=False):
    """(f_g, f_s, g_mixture, g_alpha): the strong balances of tfm.coupled_forms at the exact fields;
    ``axisymmetric``: the 3x3 stresses and cylindrical divergences of ``cylindrical_operators``."""
    alpha_s, u_g, u_s, p, theta = exact_fields(x, t, axisymmetric)
    grad, div, div_tensor = cylindrical_operators(x) if axisymmetric else (ufl.grad, ufl.div, ufl.div)
    alpha_g = 1.0 - alpha_s
    a = momentum_fraction(alpha_s)
    beta = exchange_coefficient(closures, c, alpha_s, u_g, u_s)
    f_g = (alpha_g * c.rho_g * (ufl.diff(u_g, t) + ufl.grad(u_g) * u_g) + alpha_g * ufl.grad(p)
           - div_tensor(gas_stress(alpha_g, c.mu_g, u_g, grad)) + beta * (u_g - u_s) - alpha_g * c.rho_g * c.g)
    mu_s, lam_s = solids_viscosities(closures, c, alpha_s, theta, u_s, theta, grad)
    D = strain_rate(u_s, grad)
    sigma_s = viscous_stress(mu_s, lam_s, D) - solids_pressure(closures, c, alpha_s, theta, alpha_s) \
        * ufl.Identity(D.ufl_shape[0])
    f_s = (a * c.rho_s * (ufl.diff(u_s, t) + ufl.grad(u_s) * u_s) + a * ufl.grad(p) - div_tensor(sigma_s)
           + beta * (u_s - u_g) - alpha_s * c.rho_s * c.g)
    g_mix = div(alpha_g * u_g + alpha_s * u_s)
    g_alpha = ufl.diff(alpha_s, t) + div(alpha_s * u_s)
    return f_g, f_s, g_mix, g_alpha


class ManufacturedRun:
    """The production step on the n x n unit square, stepped from the exact fields at t = 0 to T."""

    def __init__(self, n, dt, params: TFMParams = None):
        self.params = params or TFMParams(element="P1-P1")
        self.mesh = mesh.create_unit_square(MPI.COMM_WORLD, n, n)
        self.W = mixed_space(self.mesh, 1)
        self.w, self.w_n = fem.Function(self.W), fem.Function(self.W)
        self.c = _constants(self.mesh, self.params)
        self.c.dt.value = dt
        self.time = fem.Constant(self.mesh, PETSc.ScalarType(0.0))
        self.t = ufl.variable(self.time)
        x = ufl.SpatialCoordinate(self.mesh)
        self.geometry = form_geometry(self.params.coordinates, self.mesh)
        self.axisymmetric = self.params.coordinates == "axisymmetric"
        self.exact = exact_fields(x, self.t, self.axisymmetric)
        theta = self.exact[4]
        dx = self.geometry.measure(ufl.dx(metadata={"quadrature_degree": 4}))
        ds = self.geometry.measure(ufl.ds(domain=self.mesh))
        self.slopes = LimitedSlopes(self.W.sub(3).collapse()[0]) if self.params.solids_transport == "muscl" else None
        residual = coupled_residual(self.w, self.w_n, ufl.TestFunctions(self.W), theta, self.c, self.params.closures,
                                    dx, ds, ds, stabilise_pressure=True, gas_advection=self.params.gas_advection,
                                    solids_advection=self.params.solids_advection, theta_old=theta,
                                    sources=sources(self.params.closures, self.c, x, self.t, self.axisymmetric),
                                    reconstruction=None if self.slopes is None else (self.slopes.slope, self.slopes.centre),
                                    pspg_tau=self.params.pspg_tau, geometry=self.geometry,
                                    dS=self.geometry.measure(ufl.dS),
                                    solids_convection=self.params.solids_convection)
        self._p_corner = fem.Function(self.W.sub(2).collapse()[0])
        self.problem = NonlinearProblem(residual, self.w, bcs=self._bcs())
        self.newton = NewtonSolver(self.mesh.comm, self.problem)
        self.newton.rtol, self.newton.atol, self.newton.max_it = 1e-10, 1e-11, 25
        self.newton.krylov_solver.setType("preonly")
        self.newton.krylov_solver.getPC().setType("lu")
        self.newton.krylov_solver.getPC().setFactorSolverType("mumps")
        self._alpha_dofs = self.W.sub(3).collapse()[1]
        self._interpolate_exact(self.w_n)

    def _bcs(self):
        """Both velocities 0 on the boundary; axisymmetric: on the walls r = 1, z = 0, 1, and u_r = 0 on
        the axis r = 0 (module docstring)."""
        fdim = self.mesh.topology.dim - 1
        walls = ((lambda X: ~np.isclose(X[0], 0.0) | np.isclose(X[1], 0.0) | np.isclose(X[1], 1.0))
                 if self.axisymmetric else (lambda X: np.full(X.shape[1], True)))
        facets = mesh.locate_entities_boundary(self.mesh, fdim, walls)
        bcs = []
        for sub in (0, 1):
            V, _ = self.W.sub(sub).collapse()
            bcs.append(fem.dirichletbc(fem.Function(V), fem.locate_dofs_topological((self.W.sub(sub), V), fdim, facets),
                                       self.W.sub(sub)))
            if self.axisymmetric:
                axis = mesh.locate_entities_boundary(self.mesh, fdim, lambda X: np.isclose(X[0], 0.0))
                radial = self.W.sub(sub).sub(0)
                Vr, _ = radial.collapse()
                bcs.append(fem.dirichletbc(fem.Function(Vr), fem.locate_dofs_topological((radial, Vr), fdim, axis),
                                           radial))
        Q = self._p_corner.function_space
        corner = fem.locate_dofs_geometrical((self.W.sub(2), Q), lambda X: np.isclose(X[0], 0.0) & np.isclose(X[1], 0.0))
        bcs.append(fem.dirichletbc(self._p_corner, corner, self.W.sub(2)))
        return bcs

    def _interpolate_exact(self, target):
        """target = the exact (u_g, u_s, p, alpha_s) at the current time (P1 nodes, DG0 midpoints)."""
        alpha_s, u_g, u_s, p, _ = self.exact
        for index, expr in ((0, u_g), (1, u_s), (2, p), (3, alpha_s)):
            V, dofs = self.W.sub(index).collapse()
            f = fem.Function(V)
            f.interpolate(fem.Expression(ufl.replace(expr, {self.t: self.time}), V.element.interpolation_points()))
            target.x.array[dofs] = f.x.array

    def run(self, t_end):
        """Step to t_end; returns the number of steps."""
        dt = float(self.c.dt.value)
        steps = int(round(t_end / dt))
        for _ in range(steps):
            self.time.value = float(self.time.value) + dt
            self._p_corner.x.array[:] = P_SCALE * (1.0 + 0.2 * math.sin(float(self.time.value)))
            self.w.x.array[:] = self.w_n.x.array
            if self.slopes is not None:   # the limited slopes of the old alpha_s, as tfm.solver does
                self.slopes.update(self.w_n.x.array[self._alpha_dofs])
            _, converged = self.newton.solve(self.w)
            if not converged:
                raise RuntimeError(f"manufactured run: Newton failed at t = {float(self.time.value):g}")
            self.w_n.x.array[:] = self.w.x.array
        return steps

    def errors(self):
        """L2 errors at the current time: (u_g, u_s, alpha_s, p with the mean removed); over the volume
        of revolution (weight 2 pi r) when axisymmetric."""
        alpha_s, u_g, u_s, p, _ = [ufl.replace(e, {self.t: self.time}) for e in self.exact]
        ug_h, us_h, p_h, a_h = ufl.split(self.w_n)
        dx = self.geometry.measure(ufl.dx(domain=self.mesh, metadata={"quadrature_degree": 6}))

        def integral(expr):
            return self.mesh.comm.allreduce(fem.assemble_scalar(fem.form(expr * dx)), op=MPI.SUM)

        e_p = p_h - p
        return (math.sqrt(integral(ufl.inner(ug_h - u_g, ug_h - u_g))), math.sqrt(integral(ufl.inner(us_h - u_s, us_h - u_s))),
                math.sqrt(integral((a_h - alpha_s) ** 2)), math.sqrt(max(integral(e_p ** 2) - integral(e_p) ** 2 / integral(1.0), 0.0)))


FIELDS = ("u_g", "u_s", "alpha_s", "p")


def space_orders(sizes=(8, 16, 32), dt=2.5e-4, t_end=0.01, params=None):
    """(errors (len(sizes), 4), orders (len(sizes) - 1, 4)) of FIELDS at t_end."""
    errors = []
    for n in sizes:
        run = ManufacturedRun(n, dt, params)
        run.run(t_end)
        errors.append(run.errors())
    errors = np.array(errors)
    return errors, np.log2(errors[:-1] / errors[1:])


def time_orders(n=16, steps=(4, 8, 16), t_end=0.2, params=None):
    """(differences (len(steps) - 1, 4), orders) of the solutions at t_end between dt = T/s and T/2s."""
    states = []
    for s in steps:
        run = ManufacturedRun(n, t_end / s, params)
        run.run(t_end)
        states.append(run.w_n.x.array.copy())
    V = [run.W.sub(i).collapse()[1] for i in range(4)]
    order = (0, 1, 3, 2)   # FIELDS order: u_g, u_s, alpha_s, p
    diffs = np.array([[np.linalg.norm(states[k][V[i]] - states[k + 1][V[i]]) for i in order]
                      for k in range(len(steps) - 1)])
    return diffs, np.log2(diffs[:-1] / diffs[1:])
