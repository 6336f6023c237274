"""One time step of the k-epsilon transport equations of a phase, on P1 continuous fields (dolfinx).

The dispersed-phase form of coupling.turbulence.k_epsilon (Launder & Spalding 1974; Pope 2000,
Turbulent Flows, ch. 10.4), for a phase of volume fraction alpha, density rho, molecular viscosity
mu and velocity u, all given (dolfinx Functions, Constants or numbers):

    alpha rho (dk/dt + u.grad k)     = div(alpha (mu + mu_t/sigma_k) grad k) + alpha (P_k - rho eps)
    alpha rho (deps/dt + u.grad eps) = div(alpha (mu + mu_t/sigma_eps) grad eps)
                                       + alpha (C_1 eps/k P_k - C_2 rho eps^2/k)

(with the phase's continuity d(alpha rho)/dt + div(alpha rho u) = 0 this is the conservative form
of Fluent's dispersed k-epsilon and OpenFOAM's phase kEpsilon). Weak form with test function v and
zero flux on every boundary without a Dirichlet condition, backward Euler in time:

    (alpha rho (k - k^n)/dt, v) + (alpha rho u.grad k, v) + (alpha (mu + mu_t*/sigma_k) grad k, grad v)
        + (alpha rho eps*/k* k, v) = (alpha P_k*, v)
    (alpha rho (e - e^n)/dt, v) + (alpha rho u.grad e, v) + (alpha (mu + mu_t*/sigma_eps) grad e, grad v)
        + (alpha C_2 rho e*/k e, v) = (alpha C_1 e*/k P_k*, v)

where every ratio eps/k (the sinks and the eps production) is taken with the time scale bounded below
by the Kolmogorov scale, k/eps -> T = max(k/eps, C_T (nu/eps)^1/2) with C_T = 6 and nu = mu/rho
(Durbin 1991; the time scale of his realizable models): where k has been clipped far below its
neighbours (a Galerkin undershoot at a jet's edge, k = 1e-15 beside eps of order 1) the rates stay
finite (sqrt(eps/nu)/C_T instead of eps/k = 1e15 1/s, which sent eps to 1e10 m2/s3 and the gas to
NaN in a plane jet); wherever k/eps exceeds the bound, as in the homogeneous verification cases, it
changes nothing. The equations are
linearised by Picard: * marks the latest iterate (at the first the old step's values), mu_t* and
P_k* are evaluated there, k is solved first and e with that new k. The sinks are implicit,
Patankar's (1980) rule for a positive variable: rho eps = (rho eps*/k*) k with a coefficient >= 0
on the left. The time and sink terms are mass-lumped (vertex quadrature), so that without
advection the matrix is an M-matrix on a non-obtuse mesh and k, eps stay positive; Galerkin
advection can still undershoot at a high cell Peclet number, and each solve is therefore bounded
below by ``k_min``, ``eps_min`` (as OpenFOAM's bound()). One Picard iteration (the default) is the
usual linearised implicit step, first order in dt; iterated to convergence it is the fully implicit
backward Euler step.

With particles (``interaction`` = beta, the gas-particle exchange coefficient, kg/m3/s) the
turbulence interaction terms of the dispersed model (Elghobashi & Abou-Arab 1983; the dispersed
k-epsilon of Fluent's theory guide) for particles too heavy to follow the gas's fluctuations
(k_pq = 0, drift velocity neglected): Pi_k = -2 beta k in the k equation and C_3eps eps/k Pi_k =
-2 C_3eps beta eps in the epsilon equation, C_3eps = 1.2, both implicit sinks.

``production_limit`` (None, or a factor such as 10): P_k <= factor rho eps*, Menter's (1994)
production limiter, which keeps k from running away where the strain is extreme (an impinging jet,
a stagnation point), a known defect of the standard model there.

``realizability`` (None, or Durbin's 0.6): mu_t* of the diffusivities and of P_k* with the time scale
bounded above, T = min(k*/eps*, realizability/(sqrt(6) C_mu |S|)) (Durbin 1996), the eddy viscosity the
gas's stress takes (coupling.turbulence.gas_model). Without it, where eps* has been clipped to
``eps_min`` beside a k of order 1 (a Galerkin undershoot on a jet's axis) mu_t* = rho C_mu k^2/eps* is
of order 1e15 Pa s and the k solve returns inf (measured: CFD-DEM zhao2008-slot, d_m/d_p = 4, wall
functions, t = 0.028 s).

Both models' gases use it through coupling.turbulence.gas_model (docs/turbulence.md).
"""
from __future__ import annotations

import numpy as np
import ufl
from dolfinx import fem

from coupling.fem.linear_system import LinearSystem
from coupling.fem.petsc_options import ksp_with

from .k_epsilon import STANDARD, KEpsilonCoefficients, bounded_eddy_viscosity, eddy_viscosity, eps_sink_rate, eps_source
from .k_epsilon import k_sink_rate, production, strain_rate

KOLMOGOROV_C_T = 6.0
"""C_T of the Kolmogorov bound on the time scale, T = max(k/eps, C_T (nu/eps)^1/2) (Durbin 1991)."""
C3_EPS = 1.2
"""C_3eps of the particle interaction term of the epsilon equation (Elghobashi & Abou-Arab 1983)."""
LU = {"ksp_type": "preonly", "pc_type": "lu"}
"""The default linear solver of each step: direct (small meshes; pass petsc_options otherwise)."""


def _coefficient(mesh, value):
    """A UFL operand of ``value``: a Function, Constant or UFL expression as is, a number or array
    as a dolfinx Constant."""
    if isinstance(value, (ufl.core.expr.Expr, fem.Constant)):
        return value
    return fem.Constant(mesh, np.asarray(value, dtype=np.float64))


class KEpsilonStep:
    """k and eps (P1 Functions ``k``, ``eps`` on ``space``) advanced by ``step()`` over ``dt``.

    ``space``: a scalar P1 FunctionSpace; ``u`` (vector), ``alpha``, ``rho``, ``mu``: the phase's
    fields, given; ``k_bcs``, ``eps_bcs``: dolfinx DirichletBCs on ``space`` (inlets), zero flux
    elsewhere; ``picard``: iterations per step (>= 1); ``quadrature_degree``: the degree of the
    quadrature of the non-lumped terms (None: UFL's estimate, which for the production and the
    eddy viscosity's powers and bounds is 9 to 13, 19 to 37 points a triangle; the CFD-DEM gas
    takes that of its momentum forms, 2 p + 1 for its velocity of degree p)."""

    def __init__(self, space, u, alpha, rho, mu, dt, coefficients: KEpsilonCoefficients = STANDARD,
                 k_bcs=(), eps_bcs=(), picard=1, k_min=1e-15, eps_min=1e-15, petsc_options=None,
                 interaction=None, production_limit=None, realizability=None, quadrature_degree=None):
        element = space.ufl_element()
        if element.family() not in ("Lagrange", "Q") or element.degree() != 1 or element.value_shape():
            raise ValueError(f"space must be scalar P1 (Lagrange degree 1), got {element}")
        if int(picard) < 1:
            raise ValueError(f"picard must be >= 1, got {picard!r}")
        if float(dt) <= 0.0:
            raise ValueError(f"dt must be > 0, got {dt!r}")
        mesh = space.mesh
        self.space, self.coefficients, self.picard = space, coefficients, int(picard)
        self._dx = (ufl.dx(domain=mesh) if quadrature_degree is None
                    else ufl.dx(domain=mesh, metadata={"quadrature_degree": int(quadrature_degree)}))
        self.k_min, self.eps_min = float(k_min), float(eps_min)
        self.dt = fem.Constant(mesh, float(dt))
        self.k, self.eps = fem.Function(space, name="k"), fem.Function(space, name="epsilon")
        self._old = (fem.Function(space), fem.Function(space))
        self._lag = (fem.Function(space), fem.Function(space))
        u, alpha, rho, mu = (_coefficient(mesh, x) for x in (u, alpha, rho, mu))
        c, (k_n, e_n), (k_l, e_l) = coefficients, self._old, self._lag
        strain = strain_rate(ufl.grad(u))
        mu_t = (eddy_viscosity(rho, k_l, e_l, c) if realizability is None
                else bounded_eddy_viscosity(rho, k_l, e_l, strain, realizability, c))
        p_k = production(mu_t, strain)
        if production_limit is not None:   # Menter (1994): P_k <= limit rho eps, where strain is extreme
            p_k = ufl.min_value(p_k, float(production_limit) * rho * e_l)
        # the turbulence time scale k/eps bounded below by the Kolmogorov scale (module docstring)
        k_l_bounded, k_bounded = (ufl.max_value(kk, KOLMOGOROV_C_T * ufl.sqrt(mu / rho * e_l)) for kk in (k_l, self.k))
        k_sink, eps_sink = k_sink_rate(rho, k_l_bounded, e_l), eps_sink_rate(rho, k_bounded, e_l, c)
        if interaction is not None:   # particles that do not follow the gas's fluctuations (module docstring)
            beta = _coefficient(mesh, interaction)
            k_sink = k_sink + 2.0 * beta / alpha
            eps_sink = eps_sink + C3_EPS * 2.0 * beta / alpha
        k_forms = self._forms(k_n, u, alpha, rho, mu + mu_t / c.sigma_k, k_sink, p_k)
        eps_forms = self._forms(e_n, u, alpha, rho, mu + mu_t / c.sigma_eps, eps_sink, eps_source(k_bounded, e_l, p_k, c))
        opts = LU if petsc_options is None else petsc_options
        self._k_equation = _Equation(*k_forms, k_bcs, self.k, opts, "gas_k_")
        self._eps_equation = _Equation(*eps_forms, eps_bcs, self.eps, opts, "gas_epsilon_")

    def _forms(self, old, u, alpha, rho, diffusivity, sink_rate, source):
        """(a, L) of one equation of the module docstring, for the unknown phi:
        (alpha rho (phi - old)/dt, v) + (alpha rho u.grad phi, v) + (alpha diffusivity grad phi, grad v)
        + (alpha sink_rate phi, v) = (alpha source, v), the time and sink terms lumped. For k:
        diffusivity mu + mu_t*/sigma_k, sink_rate rho eps*/k*, source P_k*; for eps: mu + mu_t*/sigma_eps,
        C_2 rho eps*/k, C_1 eps*/k P_k*."""
        phi, v = ufl.TrialFunction(self.space), ufl.TestFunction(self.space)
        dx, lumped = self._dx, _lumped(self.space.mesh)
        a = (alpha * (rho / self.dt + sink_rate) * phi * v * lumped
             + alpha * rho * ufl.dot(u, ufl.grad(phi)) * v * dx
             + alpha * diffusivity * ufl.dot(ufl.grad(phi), ufl.grad(v)) * dx)
        L = alpha * rho / self.dt * old * v * lumped + alpha * source * v * dx
        return a, L

    def set_state(self, k, eps):
        """Set k and eps from numbers, arrays of the dofs, or callables x -> values (interpolated)."""
        for field, value in ((self.k, k), (self.eps, eps)):
            if callable(value):
                field.interpolate(value)
            else:
                field.x.array[:] = np.broadcast_to(np.asarray(value, dtype=float), field.x.array.shape)

    def step(self):
        """Advance k and eps over dt: ``picard`` linearised solves of k then eps, each bounded below."""
        for old, new in zip(self._old, (self.k, self.eps)):
            old.x.array[:] = new.x.array
        for _ in range(self.picard):
            for lag, new in zip(self._lag, (self.k, self.eps)):
                lag.x.array[:] = new.x.array
            self._k_equation.solve()
            np.maximum(self.k.x.array, self.k_min, out=self.k.x.array)
            self._eps_equation.solve()
            np.maximum(self.eps.x.array, self.eps_min, out=self.eps.x.array)

    def eddy_viscosity(self, rho):
        """mu_t = rho C_mu k^2/eps of the current fields, a UFL expression (coupling.turbulence.k_epsilon)."""
        return eddy_viscosity(rho, self.k, self.eps, self.coefficients)


class _Equation:
    """One of the two equations: its forms' LinearSystem (coupling.fem.fast_assembly where the forms
    qualify, dolfinx otherwise: the same matrix and right-hand side to round-off) and a KSP of the
    code's ``settings`` with the user's PETSc options under ``prefix`` (coupling.fem.petsc_options)."""

    def __init__(self, a, L, bcs, target, settings, prefix):
        self.system, self.target = LinearSystem(a, L, bcs), target
        self.ksp = ksp_with(target.function_space.mesh.comm, self.system.A, settings, prefix)

    def solve(self):
        """Assemble at the current coefficients and solve into ``target``."""
        _, b = self.system.assemble()
        self.ksp.solve(b, self.target.vector)
        self.target.x.scatter_forward()


def _lumped(mesh):
    """The measure of a lumped P1 mass: the vertex quadrature rule, which makes (f k, v) diagonal."""
    return ufl.dx(domain=mesh, metadata={"quadrature_rule": "vertex", "quadrature_degree": 1})
