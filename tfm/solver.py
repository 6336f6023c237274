"""The coupled two-fluid time step on dolfinx: Newton on tfm.coupled_forms, adaptive dt, bounds.

    solver = TFMSolver(mesh, facet_tags, params)     # tags of meshes.tags (INLET, OUTLET, WALL)
    solver.patch_bed()                               # alpha_s = initial_alpha_s below bed_height
    report = solver.step()                           # one accepted step (dt may have been cut)

Elements: params.element 'P2-P1' (Taylor-Hood velocities) or 'P1-P1' (PSPG-stabilised equal order,
tfm.pressure_stabilisation: 9k instead of 24k unknowns on zhao2008-slot at d_m/d_p = 4, and
about 5x less work per step). Each step is one nonlinear solve of the backward-Euler system (PETSc SNES, Newton with a
backtracking line search), with the algebraic granular temperature of the new state inside it
(IMPLICIT_THETA); Theta is then stored (DG0) for output and the Johnson-Jackson wall. With the
transported granular temperature (GranularTemperaturePDE) the step uses the Theta of the previous
step, and each accepted step is followed by one linear DG0 step of the granular energy balance
(tfm.granular_energy_step) from the new state. Newton starts from the last state carried on at the
last step's rate of change (TimeStepping.initial_guess 'extrapolated'), or from the last state. Each Newton
correction solves the assembled Jacobian (coupling.fem.fast_assembly, serial or MPI, with only the
SOLIDS_FLUX_BLOCKS of the interior-facet terms in its pattern) by GMRES (right-preconditioned, so to KRYLOV_RTOL of the
true residual: an inexact Newton step) preconditioned by an LU factorisation (MUMPS, pivoting, its
own fill-reducing ordering) of the Jacobian of an earlier iterate, often of an earlier step. The
factorisation (2 s for the 24k unknowns of zhao2008-slot at d_m/d_p = 4, against 0.3 s for
assembling the Jacobian) is renewed only when the last GMRES solve needed more than
REFACTOR_AFTER iterations or stopped short of KRYLOV_RTOL (its correction is still used: the decrease
test of the monotone try, LINE_SEARCHES, judges it). A step that fails with old factorisations is retried once at the same dt with a
new factorisation at every Newton iterate (the scheme without reuse) before dt is cut. A step is
rejected and retried from the saved state with dt/2 when Newton fails (or the factorisation), when a
field is not finite, when alpha_s < -BOUND_TOL or alpha_s > alpha_max + OVERPACK_TOL, or when the solids
move faster than anything can drive them (SOLIDS_SPEED_FACTOR); dt grows back
(x2 after GROW_AFTER accepted steps) up to params.time.dt. Below params.time.dt_min the solver
raises TFMStepError and keeps the last accepted state: unconverged fields are never returned. A
step starts at most at the gas Courant number params.time.cfl_max (``_courant_limited``). An
accepted state's alpha_s has the Newton tolerance's round-off negatives removed conservatively
(tfm.positive_fraction), so 0 <= alpha_s holds exactly.

Boundaries (meshes.tags): INLET gas u_g = (0, c u_in(t)) on the inlet's velocity dofs (Inlet.velocity_at,
a plug profile along +z; the dofs it shares with a no-slip wall stay 0), with u_in the superficial
velocity through the open orifice and c = u_in |inlet| / int_inlet (1 - alpha_s^n) u_in phi ds for the
plug phi (1 on the inlet dofs, 0 on the wall corners): the gas volume flux int_inlet alpha_g u_g.n ds is
then -u_in |inlet| (to the change of alpha_s within the step) however dense the solids resting on the
inlet and however few cells span it; solids u_s = 0 and no solids inflow; OUTLET p = 0, natural (do-nothing) stress for both phases,
solids leave by upwind outflow; WALL gas no-slip, solids no-slip (WallNoSlip) or u_s . n = 0 by a
penalty with zero (WallFreeSlip) or Johnson-Jackson shear c_w u_slip (WallJohnsonJackson, WallJohnsonJacksonLiBenyahia: the latter's
specularity from the old state's slip ratio). The
solids transport never crosses walls (tfm.solids_continuity), whatever the wall velocity.
A domain without OUTLET facets is closed: p is pinned to 0 at its highest vertex.
Axisymmetric runs (params.coordinates, tfm.form_geometry): AXIS u_r = 0 for both phases, every other
field natural there (the measures' weight 2 pi r vanishes on the axis).

Two verification options (constructor keywords, not scene keys) make a strip one cell wide carry a
fully developed shear flow (tfm.sheared_strip): ``wall_velocity``, a velocity of the WALL facets
(tangential to them) that the no-slip conditions of both phases take as their value and the solids slip
walls measure their slip against (normal penalty on (u_s - u_w) . n, Johnson-Jackson shear
c_w (u_s - u_w)_t and energy flux c_w |(u_s - u_w)_t|^2); and ``periodic_sides``, the facet tag of
the strip's two sides x = x_0 and x = x_0 + h, which makes it one period of a strip periodic in x: there
each phase keeps the traction of its interior stress (the term -(sigma n) . v ds of
tfm.coupled_forms ``ds_periodic``), so a flow independent of x satisfies every equation of the side
nodes as it does the periodic ones (each side row is half the periodic row), and the penalty
PERIODIC_PENALTY (du_g/dx . dv_g/dx + du_s/dx . dv_s/dx) dx, zero for such a flow, removes the
difference between the two sides, which nothing else fixes. The DG0 fields need nothing: no flux
crosses the sides, as the periodic fluxes of a field independent of x would sum to zero. The strip's
walls are then y = const, and their no-penetration is strong, u_y = 0 on WALL for the phases whose
walls slip: the normal penalty of the general slip wall lets the solids into it at
u . n = p_s dt / (WALL_PENALTY rho_s h), and the dilatation this gives the wall cells (the expansion
sink p_s div u_s of the granular energy) grows as dt / h^2 (docs/verification.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import ufl
from dolfinx import fem
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, create_matrix, create_vector, set_bc
from mpi4py import MPI
from petsc4py import PETSc

from coupling.fem.facet_block_pattern import check_dropped, facet_block_matrix
from coupling.fem.fast_assembly import FastMatrix, supported as fast_assembly_supported
from coupling.fem.petsc_options import configure
from meshes import tags
from tfm.block_convergence import BlockConvergence
from tfm.closures.algebraic_temperature import algebraic_granular_temperature
from tfm.closures.johnson_jackson_wall import wall_shear_coefficient
from tfm.closures.radial_distribution import radial_distribution_lun
from tfm.closures.strain_rate import strain_rate
from tfm.closures.granular_viscosity import VISCOSITIES
from tfm.coupled_forms import artificial_viscosities, coupled_residual, exchange_coefficient, momentum_fraction
from tfm.form_geometry import form_geometry
from tfm.front_back_walls import gas_sink_coefficient, solids_sink_coefficient
from tfm.limited_slopes import LimitedSlopes
from tfm.positive_fraction import PositiveFraction
from tfm.granular_energy_step import GranularEnergyStep
from coupling.turbulence.gas_model import GasTurbulence, wall_distance, wall_nodes
from coupling.turbulence.wall_function import shear_coefficient
from tfm.theta_bounds import theta_cap
from tfm.params import ELEMENTS, GranularTemperaturePDE, JohnsonJacksonWall, TFMParams, WallNoSlip

BOUND_TOL = 1e-8
"""A step whose alpha_s falls below 0 by more than this is rejected (dt cut). It is what the Newton
test of the alpha_s rows can guarantee: their block converges at ||F|| <= NEWTON_BLOCK_ATOL x
(alpha_max A/dt per row) x sqrt(rows) (tfm.block_convergence), a residual that one cell's alpha_s
error e meets with e A/dt, so e <= NEWTON_BLOCK_ATOL alpha_max sqrt(cells): 6.5e-9 on 10^4 cells.
A tighter bound rejects states the solver calls converged (the limited transport, muscl, left
alpha_s = -1.0e-10 at every dt against the earlier bound of 1e-10)."""

OVERPACK_TOL = 1e-3
"""A step whose alpha_s exceeds alpha_max by more than this is rejected (dt cut). The packing limit is
held by the soft bound of tfm.closures.frictional_stress.packing_pressure (1e5 Pa at this excess, the
weight of a glass bed 7 m deep), so this is a safeguard, not what holds the bed."""

SOLIDS_SPEED_FACTOR = 2.0
"""A step whose solids move faster than this times the fastest speed anything in the bed can give them
(the fastest gas of the old or the trial state, or free fall over the mesh's height, sqrt(2 g H)) is
rejected (dt cut): drag and gravity cannot drive solids beyond those, so such a state is a spurious root
of the Newton iteration, not a solution. Seen: zhao2008-slot with Li & Benyahia's walls at mu_w = 0.2,
where the spout breaking through its bed's surface was accepted at t = 0.312 s with 2,467 m/s at one
node beside gas of 50 m/s, and the next step failed at the floor dt (SNES reason -6). With this bound
that run stops one step earlier, at the floor dt, saying so; it does not carry the run through (a
fifth of the scene's step does)."""

GROW_AFTER = 5
"""Accepted steps in a row after which a cut dt is doubled again (up to params.time.dt)."""

WALL_PENALTY = 1e4
"""Normal-velocity penalty of the slip walls per area, times h and the phase's own resistance: for the
solids their inertia rho_s/dt; for the gas rho_g/dt_0 + beta^n (dt_0 the scene's step, beta^n the
drag coefficient of the step before), so that the gas's normal velocity through a wall is about
1e-4 of what the pressure gradient there would drive, in a packed bed (where beta dominates) as in
the free jet, and at any dt. The gas's was 1e4 rho_s h/dt before 2026-12-24: 2,000 times its
inertia, and growing as dt was cut; its round-off with 30 m/s of gas sliding along the floor by the
orifice exceeded the gas block's Newton tolerance, so that zhao2008-slot with slip or wall-function
gas walls failed at t = 0.08 s at every dt."""
GAS_WALLS = ("no-slip", "slip", "wall-function")
"""The gas conditions at walls (TFMSolver gas_wall): u_g = 0; u_g . n = 0 without shear; u_g . n = 0
with the log-law shear of the k-epsilon gas (_wall_terms)."""


PERIODIC_PENALTY = 10.0
"""Pa s: the penalty on du/dx of the ``periodic_sides`` option (module docstring). An x-independent
state satisfies the equations exactly whatever its value; it only has to make the side-to-side
difference mode stiff (the solids viscosities of a sheared strip are 0.1-1 Pa s)."""


THETA_ALPHA_MIN = 1e-4
"""Theta = 0 in cells with less solids than this (no particles to fluctuate)."""

INITIAL_THETA = 1e-4
"""Theta (m2/s2) of the patched bed when Theta is transported: Theta = 0 is a fixed point of the
balance (every production term carries sqrt(Theta)), so the bed starts with a small agitation, a
fluctuation speed sqrt(3 Theta) of 1.7 cm/s (the algebraic balance needs none)."""

THETA_FLOOR = 1e-10
"""Added (m2/s2) to the implicit Theta: sqrt(Theta) of the viscosities has a finite derivative at rest."""

IMPLICIT_THETA = True
"""The algebraic Theta enters the step's solids stresses as a function of the new u_s and alpha_s
(inside Newton). Lagged at the old strain, its kinetic-collisional pressure (8.5 kPa at alpha_s =
0.375, Theta = 1 m2/s2) fed back on the next step's strain and a packed bed erupted after 0.03-0.1 s."""

def quadrature_degree(velocity_degree):
    """Cell quadrature of the coupled residual: 2k for P_k velocities (exact for their mass and
    viscous terms)."""
    return 2 * velocity_degree

NEWTON_BLOCK_ATOL = 1e-10
"""Absolute Newton tolerance of each field block, as a fraction of its scale (tfm.block_convergence):
a converged step leaves no block with a residual above 1e-10 of one term of its equation per row
(1e-8 left a resumed run 2.8e-8 away from the straight one, tests/studies/runs/test_run_tfm.py)."""

LINE_SEARCHES = ("monotone", "basic")
"""The two Newton tries of a step, both with full steps X - Y (PETSc line search basic): monotone
first, which ends the solve at the first step that does not reduce ||F||_2 enough (Armijo fraction
SUFFICIENT_DECREASE, tfm.block_convergence), then basic, which takes the steps unchecked. A step
starts with the one that converged the last step; the other is tried, with fresh factorisations,
before dt is cut. Where the full step fails, dt is cut rather than the step damped: the time step is
the continuation parameter (Kelley and Keyes 1998). The Jacobian is that of the step's residual
with some coefficients held at the old state (g0 and beta in the implicit Theta, the limited slopes
of the solids fraction), so its direction need not decrease ||F||; damped steps along it creep and
can end on a spurious root. Which try converges depends on the flow (zhao2008-slot at d_m/d_p = 5,
0.06 s, CPU time of one process, 2026-12-23, with the bt that acted as the monotone try, below):

- the packed bed under a weak jet (15 % of the inlet velocity): the monotone try rejected the first
  Newton step of 45 time steps, each rejection cutting dt: 345 steps, 119 LU, 50 s; unchecked full
  steps converge in 2 iterations: 120 steps, no cut, 24 LU, 13 s;
- the packed start under the full jet: unchecked full steps failed (NaN states) 157 times in 150
  steps, the monotone try does not (150 steps, 7 cuts, 64 LU, 24 s with it alone).

Against a damped Newton step, measured on zhao2008-slot (CPU time of one process beside another,
2026-12-24), against PETSc's backtracking (bt) in place of the monotone try:

- packed start under the full jet, d_m/d_p = 2, 34,668 unknowns: bt took 421 s and 143 LU for the
  first 20 steps (4.7 ms of flow), crawling at lambda = 0.1 to max_it 25; bt that gives up below
  lambda = 0.1 (snes_linesearch_minlambda) stopped the run at t = 12 ms on a converged state whose
  solids ran at 54 m/s, faster than any gas; the monotone try: 20 steps in 194 s and 62 LU, 50 ms
  in 193 steps, 284 LU, 1,040 s (54 failed tries, 265 s of it);
- d_m/d_p = 4 to 50 ms: bt 107 steps, 198 LU, 101 s; bt giving up below 0.1: 137 LU, 79 s;
  monotone 107 steps, 131 LU, 84 s;
- the packed bed under a weak jet (tests/tfm/test_line_search.py, 16 steps): bt 62 Newton
  iterations, 37 LU; bt giving up below 0.1: 47, 12; monotone 47, 12.

(Until 2026-12-24 the first try was PETSc's bt handed the solver's own state vector, which the
residual callback overwrites: every trial point after the full step moved the base point, so
backtracking never succeeded and bt acted as the monotone try does now (the same steps and
failed tries on the three cases above, LU within one), which the runs and figures before that date used.)"""

SUFFICIENT_DECREASE = 1e-4
"""Armijo fraction alpha of the monotone try, PETSc's bt default (tfm.block_convergence)."""

SEARCH_BACKOFF = 500
"""Accepted steps after the other try failed before it is tried again; only the monotone try is
made at every cut dt whatever its last try (figures with the bt that acted as it, LINE_SEARCHES: at
t = 1.283 s of the zhao2008-slot staircase, 0.2 of the inlet velocity, unchecked full steps failed
down to the floor dt where the monotone try went on at half the dt; tried at every cut dt,
unchecked full steps took 89 LU in the first 0.06 s of the packed start under the full jet against
64 with the monotone try alone). A try refactorises at every Newton iterate: at the packed start
under the full jet the one failed try of unchecked full steps cost 21 LU factorisations (the first
0.06 s took 85 LU against 64 with the monotone try alone). 500 steps are 0.25 s at the scene's dt,
shorter than a hold of `spoutbed spouting`."""

KRYLOV_RTOL = 1e-6
"""GMRES stops when the true residual of the Newton correction is this fraction of the Newton
residual (right preconditioning). A fresh MUMPS factorisation alone solves to 2e-6..3e-7 (measured
on Jacobians of the packed start of zhao2008-slot), so this is as exact as the direct solve it
replaces; the Newton tolerances decide convergence."""

KRYLOV_MAX_IT = 30
"""GMRES iterations (and restart length) per Newton correction; a solve that stops there is used as
it is and the factorisation is renewed at the next Jacobian."""

REFACTOR_AFTER = 12
"""The LU preconditioner is renewed at the next Jacobian when the last linear solve took more GMRES
iterations than this (a fresh factorisation needs 1)."""


class TFMStepError(RuntimeError):
    """A step failed even at the smallest allowed dt; the solver state is the last accepted one.
    ``field``: the parameter whose bound stopped it ("TimeStepping.cfl_max"), or None."""

    def __init__(self, message, field=None):
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class StepReport:
    """One accepted step: time reached, dt used, Newton iterations, number of dt cuts before success."""
    t: float
    dt: float
    newton_iterations: int
    cuts: int


def _constants(mesh, params):
    """fem.Constants of everything that may change between runs or steps (forms compile once)."""
    def const(value):
        return fem.Constant(mesh, PETSc.ScalarType(value))

    c = type("Constants", (), {})()
    c.dt = const(params.time.dt)
    c.rho_g, c.mu_g = const(params.gas.rho_g), const(params.gas.mu_g)
    c.rho_s, c.d = const(params.particles.rho_s), const(params.particles.d)
    c.e, c.alpha_max = const(params.particles.e_ss), const(params.particles.alpha_max)
    c.g = fem.Constant(mesh, np.array([0.0, -params.gravity], dtype=PETSc.ScalarType))
    return c


GAS_VELOCITY, SOLIDS_VELOCITY, PRESSURE, SOLIDS_FRACTION = range(4)
"""Sub-space indices of the fields in mixed_space."""

SOLIDS_FLUX_BLOCKS = ((SOLIDS_FRACTION, SOLIDS_FRACTION), (SOLIDS_FRACTION, SOLIDS_VELOCITY))
"""(test, trial) sub-spaces coupled by the only interior-facet integral of the Jacobian, the upwind
flux of the solids continuity (tfm.solids_continuity.upwind_flux_form: tested by alpha_s, a function
of alpha_s and u_s). The fast Jacobian (coupling.fem.fast_assembly) inserts only these blocks of the facet
tensors: 317k nonzeros on zhao2008-slot P1-P1 instead of dolfinx's 554k."""


def mixed_space(mesh, velocity_degree=2):
    """W = (u_g Pk vector, u_s Pk vector, p P1, alpha_s DG0), k = velocity_degree, in the order of
    GAS_VELOCITY, SOLIDS_VELOCITY, PRESSURE, SOLIDS_FRACTION."""
    cell = mesh.ufl_cell()
    vec = ufl.VectorElement("CG", cell, velocity_degree)
    return fem.FunctionSpace(mesh, ufl.MixedElement([vec, vec, ufl.FiniteElement("CG", cell, 1),
                                                     ufl.FiniteElement("DG", cell, 0)]))


class _NewtonProblem:
    """F and J callbacks of PETSc SNES for the residual F(w) with Dirichlet conditions bcs.

    J assembles the Jacobian A at every Newton iterate; the preconditioner matrix P is a copy of A
    taken only when ``refresh()`` says so (P unchanged: PETSc keeps its factorisation).

    A is assembled by coupling.fem.fast_assembly.FastMatrix (``fast``, serial or MPI) with only the
    ``facet_blocks`` of the interior-facet integrals in its pattern (same values as dolfinx's, about
    half the nonzeros, so a cheaper assembly, LU and triangular solves); where the form does not
    qualify (``fast`` None) dolfinx assembles into matrices of the same reduced pattern
    (coupling.fem.facet_block_pattern, its dropped entries checked at the first Jacobian). F is
    dolfinx's in both."""

    def __init__(self, residual, w, bcs, refresh=lambda: True, facet_blocks=None):
        self.w, self.bcs = w, bcs
        self.refresh = refresh
        self.facet_blocks = facet_blocks
        self.L = fem.form(residual)
        self.a = fem.form(ufl.derivative(residual, w, ufl.TrialFunction(w.function_space)))
        self.fast = (FastMatrix(self.a, bcs, facet_blocks) if fast_assembly_supported(self.a, distributed=True)
                     else None)
        self._checked = self.fast is not None or facet_blocks is None

    def matrices(self):
        """(A, P) for SNES: the FastMatrix and a matrix of its pattern, or dolfinx-assembled matrices
        of the facet-block pattern (dolfinx's own pattern without ``facet_blocks``)."""
        if self.fast is not None:
            return self.fast.A, self.fast.A.duplicate(copy=True)
        if self.facet_blocks is not None:
            return tuple(facet_block_matrix(self.a, self.facet_blocks) for _ in range(2))
        return create_matrix(self.a), create_matrix(self.a)

    def _set_state(self, x):
        """w := x, ghosts included (x must not be w's own vector while SNES searches along a line:
        TFMSolver._newton_once)."""
        if x.handle != self.w.vector.handle:
            x.ghostUpdate(addv=PETSc.InsertMode.INSERT, mode=PETSc.ScatterMode.FORWARD)
            x.copy(self.w.vector)
        self.w.x.scatter_forward()

    def F(self, snes, x, b):
        self._set_state(x)
        with b.localForm() as local:
            local.set(0.0)
        assemble_vector(b, self.L)
        apply_lifting(b, [self.a], bcs=[self.bcs], x0=[x], scale=-1.0)
        b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        set_bc(b, self.bcs, x, -1.0)

    def J(self, snes, x, A, P):
        self._set_state(x)   # as F (SNES evaluated F there last, but J depends on x alone)
        if self.fast is not None:
            self.fast.assemble()   # into A, which is self.fast.A
        else:
            A.zeroEntries()
            assemble_matrix(A, self.a, bcs=self.bcs)
            A.assemble()
            if not self._checked:   # once, at a real iterate: the dropped facet entries are zero
                check_dropped(A, self.a, self.bcs)
                self._checked = True
        if P.handle != A.handle and self.refresh():
            if P.assembled:
                A.copy(P, structure=PETSc.Mat.Structure.SAME_NONZERO_PATTERN)
            else:  # the first time P gets its pattern (and values) from the form itself
                assemble_matrix(P, self.a, bcs=self.bcs)
                P.assemble()


class TFMSolver:
    """Coupled TFM on a 2D mesh with facet tags of meshes.tags: planar (x, z) or, with
    params.coordinates 'axisymmetric', the (r, z) half plane of a bed of revolution, whose AXIS facets
    hold the symmetry condition u_r = 0 of both phases (tfm.form_geometry)."""

    def __init__(self, mesh, facet_tags, params: TFMParams, newton_rtol=1e-9, newton_atol=1e-10,
                 newton_max_it=25, gas_wall="no-slip", wall_velocity=None, periodic_sides=None):
        if mesh.topology.dim != 2:
            raise ValueError(f"TFMSolver is planar or axisymmetric 2D (mesh has dimension {mesh.topology.dim})")
        self.geometry = form_geometry(params.coordinates, mesh)
        self.transported_theta = isinstance(params.closures.granular_temperature, GranularTemperaturePDE)
        self.mesh, self.facet_tags, self.params = mesh, facet_tags, params
        if gas_wall not in GAS_WALLS:
            raise ValueError(f"gas_wall must be one of {', '.join(GAS_WALLS)}, got {gas_wall!r}")
        if gas_wall == "wall-function" and params.gas_turbulence is None:
            raise ValueError("gas_wall 'wall-function' needs the k-epsilon gas (params.gas_turbulence)")
        self.gas_wall = gas_wall
        self.gas_wall_slip = gas_wall != "no-slip"   # u_g . n = 0 by the penalty, no Dirichlet condition
        self.velocity_degree = ELEMENTS[params.element]
        self.W = mixed_space(mesh, self.velocity_degree)
        self._wall_velocity_callable = wall_velocity
        self.wall_velocity = None if wall_velocity is None else self._wall_value(SOLIDS_VELOCITY)
        self.periodic_sides = periodic_sides
        self.w, self.w_n = fem.Function(self.W), fem.Function(self.W)
        # Newton's own iterate: the residual callback writes every state it is asked for into w, so
        # the line search's base point must be another vector (``_newton_once``)
        self._x = self.w.vector.duplicate()
        self.theta = fem.Function(fem.FunctionSpace(mesh, ("DG", 0)), name="theta")
        self.c = _constants(mesh, params)
        self.t = 0.0
        self.dt = params.time.dt
        self._accepted_in_row = 0
        self._inlet_value = None
        self.bcs = self._dirichlet_conditions()
        ds = self.geometry.measure(ufl.Measure("ds", domain=mesh, subdomain_data=facet_tags))
        self.ds = ds
        self.dx = self.geometry.measure(ufl.dx(domain=mesh))
        """The cell measure of the forms (weighted by 2 pi r when axisymmetric: integrals in m3)."""
        self._inlet_length = mesh.comm.allreduce(fem.assemble_scalar(fem.form(1.0 * ds(tags.INLET))))
        alpha_sn = ufl.split(self.w_n)[3]
        self._inlet_plug_flux = fem.form((1.0 - alpha_sn) * self._inlet_plug[1] * ds(tags.INLET))
        plug = mesh.comm.allreduce(fem.assemble_scalar(fem.form(self._inlet_plug[1] * ds(tags.INLET))))
        if self._inlet_length > 0.0 and plug <= 0.0:
            raise ValueError("TFM: every gas velocity dof of the inlet lies on a no-slip wall (a P1 inlet one "
                             "cell wide), so no gas could enter: use at least two cells across the inlet or P2-P1")
        theta = self.theta if self.transported_theta or not IMPLICIT_THETA else self._algebraic_theta(implicit=True)
        self.slopes = None
        if params.solids_transport == "muscl":
            self.slopes = LimitedSlopes(self.W.sub(3).collapse()[0])
        self.reconstruction = (self.slopes.slope, self.slopes.centre) if self.slopes is not None else None
        self.turbulence = self._gas_turbulence() if params.gas_turbulence is not None else None
        residual = coupled_residual(self.w, self.w_n, ufl.TestFunctions(self.W), theta, self.c,
                                    params.closures,
                                    self.geometry.measure(ufl.dx(
                                        metadata={"quadrature_degree": quadrature_degree(self.velocity_degree)})),
                                    ds(tags.OUTLET), ds, stabilise_pressure=self.velocity_degree == 1,
                                    gas_advection=params.gas_advection, solids_advection=params.solids_advection,
                                    front_back=self._front_back_coefficients(),
                                    theta_old=self.theta, reconstruction=self.reconstruction,
                                    ds_periodic=None if periodic_sides is None else ds(periodic_sides),
                                    pspg_tau=params.pspg_tau,
                                    gas_eddy_viscosity=None if self.turbulence is None
                                    else self.turbulence.eddy_viscosity,
                                    geometry=self.geometry,
                                    dS=self.geometry.measure(ufl.dS),
                                    solids_convection=params.solids_convection) + self._wall_terms(ds)
        if periodic_sides is not None:
            residual += self._x_periodic_terms()
        self._refactor = True
        self._stale_used = False
        self._always_refactor = False
        self.factorisations = 0
        self._problem = _NewtonProblem(residual, self.w, self.bcs, refresh=self._refresh_factor,
                                       facet_blocks=SOLIDS_FLUX_BLOCKS)
        comm, tdim = mesh.comm, mesh.topology.dim
        cells = comm.allreduce(mesh.topology.index_map(tdim).size_local, op=MPI.SUM)
        area = comm.allreduce(fem.assemble_scalar(fem.form(1.0 * ufl.dx(domain=mesh))), op=MPI.SUM)
        volume = comm.allreduce(fem.assemble_scalar(fem.form(1.0 * self.dx)), op=MPI.SUM)
        self._mean_cell_area, self._mean_cell_volume = area / cells, volume / cells
        self._newton_settings = (newton_rtol, newton_atol, newton_max_it)
        self._snes_of = {LINE_SEARCHES[0]: self._make_snes(*self._newton_settings, line_search=LINE_SEARCHES[0])}
        self._snes = self._active = self._snes_of[LINE_SEARCHES[0]]
        self.line_search = LINE_SEARCHES[0]
        self.line_search_switches = 0
        self._accepted_total, self._search_failed_at = 0, {}
        if self.transported_theta:
            self.granular_energy = GranularEnergyStep(self.w, self.w_n, self.theta, self.c, params.closures,
                                              params.closures.granular_temperature, params.solids_wall, ds,
                                              self.geometry.measure(ufl.dx(
                                                  metadata={"quadrature_degree": 2 * self.velocity_degree})),
                                              front_back_gap=params.front_back_gap, wall_velocity=self.wall_velocity,
                                              geometry=self.geometry)
        else:
            self._theta_expr = fem.Expression(self._algebraic_theta(),
                                              self.theta.function_space.element.interpolation_points())
        Q_alpha, self._alpha_dofs = self.W.sub(3).collapse()
        self._velocity_dofs = [self.W.sub(k).collapse()[1] for k in (GAS_VELOCITY, SOLIDS_VELOCITY)]
        heights = mesh.geometry.x[:, 1]
        height = (mesh.comm.allreduce(float(heights.max()), op=MPI.MAX)
                  - mesh.comm.allreduce(float(heights.min()), op=MPI.MIN))
        self._free_fall_speed = math.sqrt(2.0 * params.gravity * height)
        self._courant = fem.Function(Q_alpha)
        self._courant_expr = fem.Expression(
            ufl.sqrt(ufl.inner(ufl.split(self.w_n)[0], ufl.split(self.w_n)[0])) / ufl.CellDiameter(mesh),
            Q_alpha.element.interpolation_points())
        self.positivity = PositiveFraction(Q_alpha, self._alpha_dofs, self.dx)
        self._rate = None
        """(w^n - w^(n-1))/dt_(n-1) of the last accepted step, for the extrapolated Newton start
        (``_first_iterate``); None after patch_bed, set_alpha or a checkpoint without it."""
        self.courant_rate = None
        """gas_courant_rate() of the last accepted state (set in _accept; None after patch_bed or
        load_state): what the next step's CFL limit and the run's record both read."""

    # ---- set-up -----------------------------------------------------------------------------
    def _facets(self, tag):
        return self.facet_tags.indices[self.facet_tags.values == tag]

    def _wall_value(self, sub, inlet=None):
        """The wall velocity (``wall_velocity`` of the constructor) in the collapsed space of velocity
        ``sub``, 0 at the dofs of the ``inlet`` facets that are not also on a wall."""
        V, _ = self.W.sub(sub).collapse()
        value = fem.Function(V, name="wall_velocity")
        value.interpolate(self._wall_velocity_callable)
        if inlet is not None and len(inlet):
            fdim = self.mesh.topology.dim - 1
            on_inlet = fem.locate_dofs_topological((self.W.sub(sub), V), fdim, inlet)[1]
            on_wall = fem.locate_dofs_topological((self.W.sub(sub), V), fdim, self._facets(tags.WALL))[1]
            value.x.array[np.setdiff1d(on_inlet, on_wall)] = 0.0
        return value

    def _dirichlet_conditions(self):
        """Inlet gas velocity (ramped), gas no-slip walls, solids at rest on inlet (and walls if no-slip),
        p = 0 on the outlet or at the highest vertex of a closed domain. No-slip walls move with
        ``wall_velocity`` when one is given."""
        fdim = self.mesh.topology.dim - 1
        bcs = []
        wall, inlet, outlet = self._facets(tags.WALL), self._facets(tags.INLET), self._facets(tags.OUTLET)
        no_slip_solids = isinstance(self.params.solids_wall, WallNoSlip)
        for sub, rest_facets in ((0, wall), (1, np.concatenate([wall, inlet]) if no_slip_solids else inlet)):
            if sub == 0 and self.gas_wall_slip:
                continue
            V, _ = self.W.sub(sub).collapse()
            moving = self._wall_velocity_callable is not None and (sub == 0 or no_slip_solids)
            value = self._wall_value(sub, inlet) if moving else fem.Function(V)
            dofs = fem.locate_dofs_topological((self.W.sub(sub), V), fdim, rest_facets)
            bcs.append(fem.dirichletbc(value, dofs, self.W.sub(sub)))
        V, _ = self.W.sub(0).collapse()
        self._inlet_value = fem.Function(V)
        inlet_dofs = fem.locate_dofs_topological((self.W.sub(0), V), fdim, inlet)
        wall_dofs = fem.locate_dofs_topological((self.W.sub(0), V), fdim, wall)
        keep = np.ones(len(inlet_dofs[0]), bool) if self.gas_wall_slip else ~np.isin(inlet_dofs[0], wall_dofs[0])
        self._inlet_plug = fem.Function(V)   # phi of the module docstring, along +z
        self._inlet_plug.x.array[inlet_dofs[1][keep]] = 1.0
        self._inlet_plug.x.array[0::2] = 0.0
        self._inlet_plug.x.scatter_forward()
        bcs.insert(0, fem.dirichletbc(self._inlet_value, [inlet_dofs[0][keep], inlet_dofs[1][keep]], self.W.sub(0)))
        Q, _ = self.W.sub(2).collapse()
        zero_p = fem.Function(Q)
        if self.mesh.comm.allreduce(len(outlet), op=MPI.SUM) > 0:
            p_dofs = fem.locate_dofs_topological((self.W.sub(2), Q), fdim, outlet)
        else:
            top = self.mesh.comm.allreduce(float(self.mesh.geometry.x[:, 1].max()), op=MPI.MAX)
            p_dofs = fem.locate_dofs_geometrical((self.W.sub(2), Q), lambda x: np.isclose(x[1], top))
            p_dofs = [p_dofs[0][:1], p_dofs[1][:1]]
        bcs.append(fem.dirichletbc(zero_p, p_dofs, self.W.sub(2)))
        if self.params.coordinates == "axisymmetric":   # symmetry on the axis: u_r = 0 (tfm.form_geometry)
            axis = self._facets(tags.AXIS)
            for sub in (GAS_VELOCITY, SOLIDS_VELOCITY):
                radial = self.W.sub(sub).sub(0)
                V, _ = radial.collapse()
                bcs.append(fem.dirichletbc(fem.Function(V), fem.locate_dofs_topological((radial, V), fdim, axis),
                                           radial))
        if self.periodic_sides is not None:   # strong u_y = 0 on the strip's walls (module docstring)
            slipping = ([GAS_VELOCITY] if self.gas_wall_slip else []) + ([] if no_slip_solids else [SOLIDS_VELOCITY])
            for sub in slipping:
                normal = self.W.sub(sub).sub(1)
                V, _ = normal.collapse()
                bcs.append(fem.dirichletbc(fem.Function(V), fem.locate_dofs_topological((normal, V), fdim, wall),
                                           normal))
        return bcs

    def _wall_terms(self, ds):
        """Solids slip walls: penalty on u_s . n, and the Johnson-Jackson shear c_w u_slip . v (1987),
        u_slip the tangential part of u_s - u_w with u_w the ``wall_velocity`` (0 without one);
        with gas_wall 'slip' the same normal penalty on u_g (zero shear: a verification option, it makes
        a column one-dimensional); with 'wall-function' that penalty and the log-law wall shear
        alpha_g rho_g u_tau/u+ u_g,t . v_g of the k-epsilon gas, u_tau lagged (GasTurbulence
        friction_velocity; coupling.turbulence.wall_function)."""
        wall = self.params.solids_wall
        u_g, u_s, _, alpha_s = ufl.split(self.w)
        v_g, v_s, _, _ = ufl.TestFunctions(self.W)
        u_gn, u_sn, _, alpha_sn = ufl.split(self.w_n)
        n = ufl.FacetNormal(self.mesh)
        h = ufl.CellDiameter(self.mesh)
        c = self.c
        form = 0
        if self.gas_wall_slip:
            beta_n = exchange_coefficient(self.params.closures, c, alpha_sn, u_gn, u_sn)
            resistance = c.rho_g / self.params.time.dt + beta_n   # the gas's own, per unit volume (WALL_PENALTY)
            form += WALL_PENALTY * resistance * h * ufl.dot(u_g, n) * ufl.dot(v_g, n) * ds(tags.WALL)
        if self.gas_wall == "wall-function":
            y_p = wall_distance(self.mesh, self.velocity_degree)
            shear = shear_coefficient(c.rho_g, self.turbulence.friction_velocity, c.mu_g / c.rho_g, y_p)
            form += (1.0 - alpha_sn) * shear * ufl.dot(u_g - ufl.dot(u_g, n) * n, v_g) * ds(tags.WALL)
        if isinstance(wall, WallNoSlip):
            return form
        relative = u_s if self.wall_velocity is None else u_s - self.wall_velocity
        form += WALL_PENALTY * c.rho_s * h / c.dt * ufl.dot(relative, n) * ufl.dot(v_s, n) * ds(tags.WALL)
        if isinstance(wall, JohnsonJacksonWall):
            a = momentum_fraction(alpha_sn)
            g0 = radial_distribution_lun(a, c.alpha_max)
            relative_n = u_sn if self.wall_velocity is None else u_sn - self.wall_velocity
            slip_n = relative_n - ufl.dot(relative_n, n) * n
            specularity = wall.specularity_at(ufl.sqrt(ufl.dot(slip_n, slip_n)), self.theta)
            c_w = wall_shear_coefficient(a, c.rho_s, self.theta, g0, c.alpha_max, specularity)
            tangential = relative - ufl.dot(relative, n) * n
            form += c_w * ufl.dot(tangential, v_s) * ds(tags.WALL)
        return form

    def _x_periodic_terms(self):
        """PERIODIC_PENALTY (du_g/dx . dv_g/dx + du_s/dx . dv_s/dx) dx of the ``periodic_sides`` option
        (module docstring): zero for velocities independent of x."""
        u_g, u_s, _, _ = ufl.split(self.w)
        v_g, v_s, _, _ = ufl.TestFunctions(self.W)
        return PERIODIC_PENALTY * (ufl.inner(u_g.dx(0), v_g.dx(0)) + ufl.inner(u_s.dx(0), v_s.dx(0))) * ufl.dx

    def _gas_turbulence(self):
        """coupling.turbulence.gas_model.GasTurbulence of params.gas_turbulence, its inlet the INLET facets,
        on the accepted state's gas velocity and fraction 1 - alpha_s."""
        space = fem.FunctionSpace(self.mesh, ("Lagrange", 1))
        inlet = fem.locate_dofs_topological(space, self.mesh.topology.dim - 1, self._facets(tags.INLET))
        u_gn, u_sn, _, alpha_sn = ufl.split(self.w_n)
        beta = exchange_coefficient(self.params.closures, self.c, alpha_sn, u_gn, u_sn)
        walls, distance = (wall_nodes(space, self.facet_tags, tags.WALL) if self.gas_wall == "wall-function"
                           else (None, None))
        return GasTurbulence(self.mesh, u_gn, 1.0 - alpha_sn, self.c.rho_g, self.c.mu_g, beta, self.params.gas_turbulence,
                             inlet, self.params.inlet.velocity_at, wall_dofs=walls, wall_distance=distance,
                             velocity_wall_distance=None if distance is None else distance / self.velocity_degree)

    def _front_back_coefficients(self):
        """(k_g, k_s) of tfm.front_back_walls at the old state, or None without front and back walls.
        k_s is None unless the solids wall is Johnson-Jackson (the depth-averaged form of a no-slip or
        free-slip wall is not defined: the former has no slip to average, the latter no shear)."""
        gap = self.params.front_back_gap
        if gap is None:
            return None
        c = self.c
        u_gn, u_sn, _, alpha_sn = ufl.split(self.w_n)
        law = self.params.front_back_gas
        k_g = None if law is None else gas_sink_coefficient(1.0 - alpha_sn, ufl.sqrt(ufl.dot(u_gn, u_gn)), c.rho_g,
                                                            c.mu_g, gap, law)
        wall = self.params.solids_wall
        if not isinstance(wall, JohnsonJacksonWall):
            return k_g, None
        a = momentum_fraction(alpha_sn)
        g0 = radial_distribution_lun(a, c.alpha_max)
        specularity = wall.specularity_at(ufl.sqrt(ufl.dot(u_sn, u_sn)), self.theta)
        return k_g, solids_sink_coefficient(a, c.rho_s, self.theta, g0, c.alpha_max, specularity, gap)

    def _make_snes(self, rtol, atol, max_it, line_search):
        """Newton (PETSc newtonls) with full steps, checked for decrease when ``line_search`` is
        monotone (LINE_SEARCHES), on the coupled residual, its Jacobian
        into the problem's matrix A, LU (MUMPS) of a copy P as GMRES's preconditioner."""
        snes = PETSc.SNES().create(self.mesh.comm)
        b = create_vector(self._problem.L)
        A, P = self._problem.matrices()
        snes.setFunction(self._problem.F, b)
        snes.setJacobian(self._problem.J, A, P)
        snes.setType("newtonls")
        snes.setTolerances(rtol=rtol, atol=atol, stol=1e-14, max_it=max_it)
        monotone = line_search == LINE_SEARCHES[0]
        self.convergence = BlockConvergence(self.mesh.comm, self._block_rows(), self._block_scales,
                                            rtol=rtol, atol=NEWTON_BLOCK_ATOL, max_it=max_it,
                                            decrease=SUFFICIENT_DECREASE if monotone else None)
        snes.setConvergenceTest(self.convergence)
        ksp = snes.getKSP()
        ksp.setType("gmres")
        ksp.setGMRESRestart(KRYLOV_MAX_IT)
        ksp.setPCSide(PETSc.PC.Side.RIGHT)
        ksp.setTolerances(rtol=KRYLOV_RTOL, atol=0.0, max_it=KRYLOV_MAX_IT)
        pc = ksp.getPC()
        pc.setType("lu")
        # MUMPS with its own ordering: PETSc's nested dissection handed to MUMPS (ICNTL(7) = 1) gave
        # 2.6x the fill and 5x the factorisation time; PETSc's own LU does not pivot (zero pivots at
        # the packed start) and solved to 1e-1 relative residual where MUMPS gives 1e-6.
        pc.setFactorSolverType("mumps")
        snes.setErrorIfNotConverged(False)
        snes.setMaxLinearSolveFailures(max_it + 1)  # a short GMRES solve is a usable inexact step
        # full steps (LINE_SEARCHES) through the options database (petsc4py here has no
        # SNES.getLineSearch), unless the user gave a line search; then the user's options over these
        opts, name = PETSc.Options(), "tfm_snes_linesearch_type"
        ours = not opts.hasName(name)
        if ours:
            opts[name] = "basic"
        configure(snes, "tfm_")   # coupling.fem.petsc_options
        if ours:
            opts.delValue(name)
        self._b, self._A, self._P = b, A, P
        return snes

    def _block_rows(self):
        """{field: owned rows of the mixed vector} for u_g, u_s, p, alpha_s (tfm.block_convergence)."""
        owned = self.W.dofmap.index_map.size_local * self.W.dofmap.index_map_bs
        rows = {}
        for name, index in (("u_g", GAS_VELOCITY), ("u_s", SOLIDS_VELOCITY), ("p", PRESSURE),
                            ("alpha_s", SOLIDS_FRACTION)):
            dofs = np.asarray(self.W.sub(index).collapse()[1], dtype=np.int32)
            rows[name] = dofs[dofs < owned]
        return rows

    def _block_scales(self):
        """Size of one term of each block's equation per row, on a mean cell of area A and of measure V
        in the forms' measure (V = A planar, the mean 2 pi r A axisymmetric; tfm.block_convergence):
        momentum rho_s g V, mixture u_in V / sqrt(A), continuity alpha_max V / dt."""
        A, V, p = self._mean_cell_area, self._mean_cell_volume, self.params
        momentum = p.particles.rho_s * max(p.gravity, 1.0) * V
        return {"u_g": momentum, "u_s": momentum, "p": max(p.inlet.velocity, 1e-3) * V / np.sqrt(A),
                "alpha_s": p.particles.alpha_max * V / float(self.c.dt.value)}

    def _refresh_factor(self):
        """True when the preconditioner should be refactorised from the current Jacobian (first use,
        after a failed or slow linear solve); otherwise the old factorisation stays."""
        ksp = self._active.getKSP()
        if self._refactor or self._always_refactor or ksp.getIterationNumber() > REFACTOR_AFTER \
                or ksp.getConvergedReason() < 0:
            self._refactor = False
            self.factorisations += 1
            return True
        self._stale_used = True
        return False

    def _algebraic_theta(self, implicit=False):
        """Theta of tfm.closures.algebraic_temperature at the new state (drag exchange included).

        ``implicit``: the form used inside the Newton step, with g0 and beta at the old state (their
        derivatives are infinite at alpha_s = 0 and at zero slip) and alpha_s, u_s new."""
        u_g, u_s, _, alpha_s = ufl.split(self.w)
        c = self.c
        a = momentum_fraction(alpha_s)
        if implicit:
            u_gn, u_sn, _, alpha_sn = ufl.split(self.w_n)
            g0 = radial_distribution_lun(momentum_fraction(alpha_sn), c.alpha_max)
            beta = exchange_coefficient(self.params.closures, c, alpha_sn, u_gn, u_sn)
        else:
            g0 = radial_distribution_lun(a, c.alpha_max)
            beta = exchange_coefficient(self.params.closures, c, alpha_s, u_g, u_s)
        theta = algebraic_granular_temperature(a, c.rho_s, c.d, c.e, g0, strain_rate(u_s, self.geometry.grad), beta)
        cap = theta_cap(alpha_s, ufl.min_value)
        theta = ufl.conditional(ufl.gt(alpha_s, THETA_ALPHA_MIN), ufl.min_value(theta, cap), 0.0)
        return theta + THETA_FLOOR if implicit else theta

    def viscosity_expressions(self):
        """UFL of the accepted state: the kinetic-collisional solids viscosity, the isotropic
        artificial viscosities of both phases (tfm.coupled_forms.artificial_viscosities) and, with the
        k-epsilon gas, its eddy viscosity mu_t, in Pa s; with Johnson-Jackson front and back walls, the
        vertical shear each of them exerts on the solids, -c_w u_s,z in Pa (tfm.front_back_walls)."""
        u_g, u_s, _, alpha_s = ufl.split(self.w_n)
        c, cl = self.c, self.params.closures
        a = momentum_fraction(alpha_s)
        g0 = radial_distribution_lun(a, c.alpha_max)
        kinetic = VISCOSITIES[cl.granular_viscosity](a, c.rho_s, c.d, ufl.max_value(self.theta, 0.0), c.e, g0)
        art = artificial_viscosities(cl, alpha_s, u_g, u_s, ufl.CellDiameter(self.mesh), c.rho_g, c.rho_s,
                                     self.params.gas_advection, self.params.solids_advection)
        out = {"solids_viscosity_kinetic": kinetic, "solids_viscosity_artificial": art["solids"]}
        if "gas" in art:
            out["gas_viscosity_artificial"] = art["gas"]
        if self.turbulence is not None:
            out["gas_viscosity_turbulent"] = self.turbulence.eddy_viscosity
        front_back = self._front_back_coefficients()
        if front_back is not None and front_back[1] is not None:
            # k_s = 2 c_w / D of both walls over the depth: each wall's shear on the solids is -c_w u_s
            out["front_back_wall_shear_z"] = -0.5 * self.params.front_back_gap * front_back[1] * u_s[1]
        return out

    # ---- state ------------------------------------------------------------------------------
    def sub_function(self, index, which="current"):
        """A collapsed copy of component ``index`` (0 u_g, 1 u_s, 2 p, 3 alpha_s)."""
        w = self.w if which == "current" else self.w_n
        return w.sub(index).collapse()

    def alpha_values(self):
        """alpha_s per cell (DG0 dof values of the accepted state, owned and ghost)."""
        return self.w_n.x.array[self._alpha_dofs]

    def patch_bed(self, alpha_s=None, bed_height=None):
        """alpha_s = initial_alpha_s in cells whose centre lies below bed_height (seed 001: 0.65 below
        0.10 m), 0 above; both phases at rest, p = 0, Theta = 0 (INITIAL_THETA when transported)."""
        self.courant_rate = None
        alpha_s = self.params.initial_alpha_s if alpha_s is None else alpha_s
        bed_height = self.params.bed_height if bed_height is None else bed_height
        self.w_n.x.array[:] = 0.0
        Q, dofs = self.W.sub(3).collapse()
        f = fem.Function(Q)
        f.interpolate(lambda x: np.where(x[1] < bed_height, alpha_s, 0.0))
        self.w_n.x.array[dofs] = f.x.array
        self.w_n.x.scatter_forward()
        self.w.x.array[:] = self.w_n.x.array
        self._rate = None
        self.theta.x.array[:] = INITIAL_THETA if self.transported_theta else 0.0
        if self.turbulence is not None:
            self.turbulence.reset()

    def set_alpha(self, func):
        """alpha_s = func(x) (a callable of the (3, n) coordinates, as Function.interpolate)."""
        Q, dofs = self.W.sub(3).collapse()
        f = fem.Function(Q)
        f.interpolate(func)
        self.w_n.x.array[dofs] = f.x.array
        self.w.x.array[:] = self.w_n.x.array
        self._rate = None

    def state_arrays(self):
        """The solver state as plain arrays (checkpoint): local dofs of w_n and Theta, t, dt, the
        count of accepted steps since the last cut (when dt grows back) and the line search's state
        (the one in use, when the other last failed) and the last step's rate of change of w (the
        extrapolated Newton start), so a restart steps as the run did."""
        return {"w": self.w_n.x.array.copy(), "theta": self.theta.x.array.copy(),
                **({} if self._rate is None else {"w_rate": self._rate.copy()}),
                "t": np.array(self.t), "dt": np.array(self.dt), "accepted_in_row": np.array(self._accepted_in_row),
                "negatives_removed": np.array(self.positivity.removed),
                "line_search": np.array(LINE_SEARCHES.index(self.line_search)),
                "accepted_total": np.array(self._accepted_total),
                "search_failed_at": np.array([self._search_failed_at.get(n, -SEARCH_BACKOFF) for n in LINE_SEARCHES]),
                **({} if self.turbulence is None else
                   {f"turbulence_{k}": v for k, v in self.turbulence.state().items()})}

    def load_state(self, arrays):
        """Restore a state written by ``state_arrays`` (same mesh and partition)."""
        w = np.asarray(arrays["w"])
        if w.shape != self.w_n.x.array.shape:
            raise ValueError(f"checkpoint has {w.shape[0]} dofs, this solver {self.w_n.x.array.shape[0]}")
        self.w_n.x.array[:] = w
        self.w.x.array[:] = w
        self._rate = np.array(arrays["w_rate"]) if "w_rate" in arrays else None
        self.theta.x.array[:] = arrays["theta"]
        self.t, self.dt = float(arrays["t"]), float(arrays["dt"])
        self._accepted_in_row = int(arrays.get("accepted_in_row", 0))
        self.positivity.removed = float(arrays.get("negatives_removed", 0.0))
        self.line_search = LINE_SEARCHES[int(arrays.get("line_search", 0))]
        self._accepted_total = int(arrays.get("accepted_total", 0))
        failed = arrays.get("search_failed_at", [-SEARCH_BACKOFF] * len(LINE_SEARCHES))
        self._search_failed_at = {n: int(v) for n, v in zip(LINE_SEARCHES, failed)}
        if self.turbulence is not None:
            if "turbulence_k" not in arrays:
                raise ValueError("checkpoint has no k and epsilon of the gas, this solver runs the k-epsilon model")
            self.turbulence.load_state({"k": arrays["turbulence_k"], "eps": arrays["turbulence_eps"]})
        self.courant_rate = None

    # ---- stepping ---------------------------------------------------------------------------
    def _set_inlet(self, t):
        """u_g on the inlet: c u_in(t) phi, so that the gas volume flux is u_in |inlet| (module docstring)."""
        plug_flux = self.mesh.comm.allreduce(fem.assemble_scalar(self._inlet_plug_flux))
        scale = self._inlet_length / plug_flux if plug_flux > 0.0 else 1.0
        self._inlet_value.x.array[:] = scale * self.params.inlet.velocity_at(t) * self._inlet_plug.x.array

    def _newton(self, cut=False):
        """Solve F(w) = 0 from the old state; (converged, iterations, reason). The step starts with
        the line search that converged the last step (LINE_SEARCHES) from ``_first_iterate``; a solve
        that failed with old factorisations or from an extrapolated start is retried once from the old
        state, refactorising at every iterate; one that
        still failed is retried once with the other line search before the caller cuts dt, and that
        search is kept when it converges. Unchecked full steps (basic) are tried only when they have not failed a try
        in the last SEARCH_BACKOFF accepted steps; the monotone try (LINE_SEARCHES[0]) also at every
        ``cut`` dt of a step whatever its last try."""
        self._stale_used = False
        snes = self._snes_with(self.line_search)
        start = self._first_iterate()
        result = self._newton_once(snes, start)
        if not result[0] and (self._stale_used or start is not None):
            result = self._refactoring(snes)
        other = next(name for name in LINE_SEARCHES if name != self.line_search)
        rested = self._accepted_total - self._search_failed_at.get(other, -SEARCH_BACKOFF) >= SEARCH_BACKOFF
        if not result[0] and (rested or (cut and other == LINE_SEARCHES[0])):
            retried = self._refactoring(self._snes_with(other))
            if retried[0]:
                self.line_search, result = other, retried
                self.line_search_switches += 1
            else:
                self._search_failed_at[other] = self._accepted_total
        return result

    def _snes_with(self, line_search):
        """The Newton solver of that line search, made at its first use (a run may resume in either)."""
        if line_search not in self._snes_of:
            self._snes_of[line_search] = self._make_snes(*self._newton_settings, line_search=line_search)
        return self._snes_of[line_search]

    def _refactoring(self, snes):
        """_newton_once with a fresh factorisation at every Newton iterate."""
        self._always_refactor = True
        try:
            return self._newton_once(snes)
        finally:
            self._always_refactor = False

    def _first_iterate(self):
        """Newton's start of the first try of a step (TimeStepping.initial_guess): with 'extrapolated'
        the last state carried on at the last step's rate, w^n + dt (w^n - w^(n-1))/dt_(n-1) (alpha_s
        clipped to [0, alpha_max]), when its block-scaled residual (tfm.block_convergence) is below
        that of w^n; otherwise None (start from w^n), as always with 'last-step' or without a last
        step. On zhao2008-slot (d_m/d_p = 4) 2.03 against 3.00 Newton iterations per step over 60 steps
        from t = 0.3 s, 2.07 against 2.37 over the scene's 2 s;
        the comparison keeps an oscillating march (the sheared strip's, tfm.sheared_strip) from
        starting where the oscillation is doubled; a try that fails is repeated from w^n (``_newton``)."""
        if self._rate is None or self.params.time.initial_guess != "extrapolated":
            return None
        guess = self.w_n.x.array + float(self.c.dt.value) * self._rate
        alpha = self._alpha_dofs
        guess[alpha] = np.clip(guess[alpha], 0.0, self.params.particles.alpha_max)
        sizes = [self._residual_size(start) for start in (self.w_n.x.array, guess)]
        return guess if sizes[1] < sizes[0] else None

    def _residual_size(self, start):
        """BlockConvergence.scaled_size of the residual at ``start`` (dofs of w, boundary values set)."""
        self.w.x.array[:] = start
        set_bc(self.w.vector, self.bcs)
        self.w.x.scatter_forward()
        self._problem.F(None, self.w.vector, self._b)
        return self.convergence.scaled_size(self._b)

    def _newton_once(self, snes, start=None):
        """One Newton solve from ``start`` (an array of w's dofs) or from w^n; (converged, iterations, reason)."""
        self._active = snes
        self.w.x.array[:] = self.w_n.x.array if start is None else start
        set_bc(self.w.vector, self.bcs)
        self.w.x.scatter_forward()
        self.w.vector.copy(self._x)
        try:
            snes.solve(None, self._x)
        except PETSc.Error as exc:  # a failed factorisation
            return False, snes.getIterationNumber(), f"PETSc error {exc}"
        finally:   # the iterate Newton ended on, not the line search's last trial
            self._x.copy(self.w.vector)
            self.w.x.scatter_forward()
        reason = snes.getConvergedReason()
        ksp_reason = snes.getKSP().getConvergedReason()
        if reason <= 0:
            return False, snes.getIterationNumber(), f"SNES reason {reason} (KSP reason {ksp_reason})"
        return True, snes.getIterationNumber(), "converged"

    def _bounds_violation(self):
        """None if the trial state is finite and 0 <= alpha_s <= alpha_max (to BOUND_TOL), else why."""
        comm = self.mesh.comm
        finite = comm.allreduce(bool(np.all(np.isfinite(self.w.x.array))), op=MPI.LAND)
        if not finite:
            return "non-finite values"
        a = self.w.x.array[self._alpha_dofs]
        lo = comm.allreduce(float(a.min()), op=MPI.MIN)
        hi = comm.allreduce(float(a.max()), op=MPI.MAX)
        a_max = self.params.particles.alpha_max
        if lo < -BOUND_TOL or hi > a_max + OVERPACK_TOL:
            return f"alpha_s in [{lo:.3e}, {hi:.12f}] outside [0, {a_max}]"
        solids, bound = self._solids_speed_and_bound()
        if solids > bound:
            return f"solids at {solids:.4g} m/s, beyond {SOLIDS_SPEED_FACTOR:g} x the fastest gas or free fall ({bound:.4g} m/s)"
        return None

    def _solids_speed_and_bound(self):
        """(max |u_s| of the trial state, SOLIDS_SPEED_FACTOR x max(max |u_g| old and trial, sqrt(2 g H))), m/s."""
        comm, dim = self.mesh.comm, self.mesh.geometry.dim

        def fastest(array, dofs):
            v = array[dofs].reshape(-1, dim)
            return comm.allreduce(float(np.sqrt((v * v).sum(axis=1)).max(initial=0.0)), op=MPI.MAX)

        gas, solids = self._velocity_dofs
        drive = max(fastest(self.w.x.array, gas), fastest(self.w_n.x.array, gas), self._free_fall_speed)
        return fastest(self.w.x.array, solids), SOLIDS_SPEED_FACTOR * drive

    def step(self) -> StepReport:
        """Advance one step of (at most) the current dt; cut dt and retry on failure (module docstring)."""
        dt, cuts = self._courant_limited(self.dt), 0
        if self.slopes is not None:   # lagged limited slopes of the step's old alpha_s
            self.slopes.update(self.alpha_values())
        while True:
            self.c.dt.value = dt
            self._set_inlet(self.t + dt)
            ok, iterations, why = self._newton(cut=cuts > 0)
            if ok:
                violation = self._bounds_violation()
                if violation is not None:
                    ok, why = False, violation
            if ok:
                return self._accept(dt, iterations, cuts)
            cuts += 1
            self._accepted_in_row = 0
            dt *= 0.5
            if dt < self.params.time.dt_min:
                self.w.x.array[:] = self.w_n.x.array
                raise TFMStepError(f"TFM step from t = {self.t:.6g} s failed at dt = {2 * dt:.3g} s "
                                   f"(floor dt_min = {self.params.time.dt_min:.3g} s): {why}. "
                                   f"The state is that of t = {self.t:.6g} s.")

    def gas_courant_rate(self):
        """max |u_g^n| / h over the cells (1/s), h UFL's CellDiameter: the gas Courant number of a step
        of dt is dt times it."""
        self._courant.interpolate(self._courant_expr)
        return self.mesh.comm.allreduce(float(np.max(self._courant.x.array, initial=0.0)), op=MPI.MAX)

    def _courant_limited(self, dt):
        """dt, cut so that the step starts at a gas Courant number of at most params.time.cfl_max
        (from the old state's gas velocity). The implicit step is stable beyond 1; the bound keeps
        the jet's time resolution (a run at dt 1e-2 s gave five times the pressure drop of one at
        1e-4 s). A bound needing a step below dt_min stops the run (TFMStepError)."""
        cfl = self.params.time.cfl_max
        if cfl is None:
            return dt
        rate = self.courant_rate if self.courant_rate is not None else self.gas_courant_rate()
        if rate * dt <= cfl:
            return dt
        limited = cfl / rate
        if limited < self.params.time.dt_min:
            raise TFMStepError(f"TFM step from t = {self.t:.6g} s: the gas CFL bound {cfl:g} needs dt = "
                               f"{limited:.3g} s, below the floor dt_min = {self.params.time.dt_min:.3g} s "
                               f"(|u_g|/h = {rate:.4g} 1/s). The state is that of t = {self.t:.6g} s.",
                               field="TimeStepping.cfl_max")
        return limited

    def _accept(self, dt, iterations, cuts):
        self.positivity.apply(self.w.x.array)   # the Newton tolerance's negatives, conservatively
        self.w.x.scatter_forward()
        self._rate = (self.w.x.array - self.w_n.x.array) / dt
        self.t += dt
        if self.transported_theta:  # Theta^(n+1) from the new state, then the new state becomes old
            self.granular_energy.step()
            self.w_n.x.array[:] = self.w.x.array
        else:
            self.w_n.x.array[:] = self.w.x.array
            self.theta.interpolate(self._theta_expr)
        if self.turbulence is not None:  # k, eps and mu_t with the accepted gas velocity
            self.turbulence.step(dt, self.t)
        self._accepted_in_row += 1
        self._accepted_total += 1
        self.dt = dt
        if cuts == 0 and self._accepted_in_row >= GROW_AFTER and dt < self.params.time.dt:
            self.dt = min(2.0 * dt, self.params.time.dt)
            self._accepted_in_row = 0
        self.courant_rate = self.gas_courant_rate()
        return StepReport(self.t, dt, iterations, cuts)

