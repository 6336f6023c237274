"""A fully developed shear flow of the solids through the coupled TFM solver (tfm.solver), for the
verification cases tfm.granular_couette and tfm.homogeneous_shear (tfm.verification).

The flow: solids between two parallel walls y = 0 and y = H, the lower moving at -U/2 and the upper at
+U/2 along x, fully developed (nothing depends on x), no gravity, no front and back walls: the steady
state of the solver's time steps (backward Euler, Newton on both phases and the solids fraction, the
transported granular temperature step after each one) from solids at rest (or from the uniform shear,
``start_uniform_shear``).

How the solver is made to carry it (its two verification options, tfm.solver):
- the mesh is one column of N square quadrilaterals, [0, H/N] x [0, H]; top and bottom are WALL,
  the sides carry SIDE, which the solver is given as ``periodic_sides``: the strip is then one period
  of a strip periodic in x (the sides keep the traction of the interior stress, a penalty removes the
  difference between them), and the walls' no-penetration is strong;
- ``wall_velocity`` moves the walls (the no-slip conditions take it, the Johnson-Jackson walls measure
  their slip against it);
- quadrilaterals, not triangles: no interior facet of the column is crossed by the flow along x (a
  triangle's diagonal would be, and the sides, without flux, would not return what it carries), so the
  DG0 solids fraction and granular temperature see the flow only through u_y, which is 0 in the
  steady state;
- the gas has density GAS_DENSITY and viscosity GAS_VISCOSITY, so small that its drag, the exchange
  3 beta Theta and its stresses are below 1e-10 of the solids' terms: a solids-only flow (a gas
  turbulence the params carry, as zhao2008-slot's k-epsilon, is left out with the gas).

Everything else is the production step: the closures given (those of the zhao2008-slot scene by
default, tfm.params: Syamlal-O'Brien viscosity, Lun pressure, bulk viscosity, g0 and dissipation,
Syamlal conductivity), P1-P1 with PSPG, the solids advection given (SUPG is consistent and vanishes in
this flow; 'upwind-viscosity', the scene's default, adds its isotropic 0.25 alpha_s rho_s |u_s| h), the
solids viscosity floor tfm.coupled_forms.SOLIDS_VISCOSITY_FLOOR alpha_s in the momentum balance (not in
the energy production). The time step is SHEAR_STEP / (U/H).
"""
from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import numpy as np
from dolfinx import fem, mesh
from dolfinx.fem.petsc import assemble_vector
from mpi4py import MPI

from meshes import tags
from tfm.params import Gas, TFMParameterError, TFMParams, TimeStepping
from tfm.solver import GAS_VELOCITY, SOLIDS_FRACTION, SOLIDS_VELOCITY, TFMSolver

SIDE = 99
"""Facet tag of the strip's sides (the solver's ``periodic_sides``); none of meshes.tags."""

GAS_DENSITY, GAS_VISCOSITY = 1e-9, 1e-13
"""kg/m3, Pa s: the negligible gas. Gidaspow's beta is then below 1e-6 kg/m3/s at a slip of 1 m/s (its
inertial Ergun term 1.75 alpha_s rho_g |slip|/d), against mu_s/H^2 of 1e3; with 1e-6 kg/m3 the gas,
started at rest and slow to follow, took 1.2e-8 off the homogeneous case's Theta through 3 beta Theta."""

SHEAR_STEP = 0.2
"""dt (U/H): the time step in units of the nominal shear time. The lagged coupling of the transported
Theta and the momentum oscillates instead of settling for larger steps (measured: alpha_s 0.45 at
U/H = 50 and 200 1/s oscillates at 0.5 and settles at 0.2; alpha_s 0.3 settles at 1, oscillates at 2)."""

STEADY_TOL = 1e-12
"""Steady when no field changes by more than this (u_s relative to U, alpha_s, Theta relative to its
largest value) in a step: the inertia left, alpha_s rho_s du/dt, is then below 1e-11 of the shear stress
(with 1e-10 the homogeneous case's wall stress was 4.3e-10 off); round-off changes are 1e-16."""


def check_arguments(params: TFMParams, height, cells, wall_speed, alpha_s):
    """Refuse a strip that cannot be run or compared (TFMParameterError naming the argument and its rule):
    height and wall_speed > 0, cells a whole number >= 1, alpha_s in (0, alpha_lim) with alpha_lim the
    friction packing limit of ``params`` (the references have no frictional stress) or alpha_max."""
    def refuse(name, rule, value):
        raise TFMParameterError("ShearedStrip", name, rule, value)

    for name, value in (("height", height), ("wall_speed", wall_speed)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            refuse(name, "must be a finite number > 0", value)
    if not (isinstance(cells, int) and not isinstance(cells, bool) and cells >= 1):
        refuse("cells", "must be a whole number >= 1", cells)
    friction = [g.friction_packing_limit for g in (params.closures.frictional_pressure,
                                                   params.closures.frictional_viscosity) if g is not None]
    limit = min(friction, default=params.particles.alpha_max)
    if not (isinstance(alpha_s, (int, float)) and 0 < alpha_s < limit):
        refuse("alpha_s", f"must lie in (0, {limit:g}) (below friction and packing)", alpha_s)


def strip_mesh(height, cells):
    """One column of ``cells`` square quadrilaterals [0, H/cells] x [0, H]; returns (mesh, facet tags)
    with the top and bottom WALL and the sides SIDE."""
    width = height / cells
    m = mesh.create_rectangle(MPI.COMM_SELF, [np.array([0.0, 0.0]), np.array([width, height])], [1, cells],
                              cell_type=mesh.CellType.quadrilateral)
    m.topology.create_connectivity(1, 2)

    def facets_at(coordinate, *values):  # one value at a time: a wall facet has a vertex on each side
        return np.concatenate([mesh.locate_entities_boundary(m, 1, lambda x, v=v: np.isclose(x[coordinate], v))
                               for v in values])

    walls, sides = facets_at(1, 0.0, height), facets_at(0, 0.0, width)
    facets = np.concatenate([walls, sides])
    values = np.concatenate([np.full(len(walls), tags.WALL), np.full(len(sides), SIDE)]).astype(np.int32)
    order = np.argsort(facets)
    return m, mesh.meshtags(m, 1, facets[order], values[order])


class ShearedStrip:
    """The module docstring's flow: ``params`` (a TFMParams: particles, closures, solids wall, solids
    advection; its gas, gravity, front and back walls (none), element and time stepping are replaced
    here, and its solids convection is the advective form), gap ``height`` H (m) in
    ``cells`` cells, wall speed difference ``wall_speed`` U (m/s), mean solids fraction ``alpha_s``.

    The advective convection alpha rho (grad u) u vanishes for the strip's flow u = (u(y), 0), so the
    strip verifies the closures whichever convection a scene runs. The skew-symmetric form
    (tfm.phase_momentum.skew_convection) does not fit a one-cell strip standing for a periodic domain:
    its -1/2 alpha rho ((grad v) u) . u term puts opposite terms on the two sides' duplicated nodes,
    which cancel only where the nodes are one; with its boundary term on the sides the side-to-side
    mode took up the energy carried in through one side (the 64-cell Couette strip's LU failed at
    t = 0.06 s), without it the steady state came out x-dependent (normal stress 5 % off)."""

    def __init__(self, params: TFMParams, height, cells, wall_speed, alpha_s):
        check_arguments(params, height, cells, wall_speed, alpha_s)
        self.height, self.cells, self.wall_speed, self.alpha_s = height, cells, wall_speed, alpha_s
        self.width = height / cells
        dt = SHEAR_STEP * height / wall_speed
        m, facet_tags = strip_mesh(height, cells)
        params = dataclasses.replace(params, gas=Gas(rho_g=GAS_DENSITY, mu_g=GAS_VISCOSITY), gravity=0.0,
                                     front_back_gap=None, gas_turbulence=None, solids_convection="advective",
                                     element="P1-P1", time=TimeStepping(dt=dt, t_end=1e6 * dt, dt_min=1e-3 * dt),
                                     initial_alpha_s=alpha_s, bed_height=2.0 * height)
        self.solver = TFMSolver(m, facet_tags, params, wall_velocity=self.wall_velocity, periodic_sides=SIDE)
        self.solver.patch_bed()
        self.steps = 0
        V, dofs = self.solver.W.sub(SOLIDS_VELOCITY).collapse()
        self._velocity_dofs = np.asarray(dofs).reshape(-1, 2)   # (node, component) -> index in w
        self._velocity_xy = V.tabulate_dof_coordinates()[:, :2]

    def wall_velocity(self, x):
        """(U (y/H - 1/2), 0): -U/2 on the lower wall, +U/2 on the upper (Function.interpolate form)."""
        return np.vstack([self.wall_speed * (x[1] / self.height - 0.5), 0.0 * x[0]])

    def start_uniform_shear(self, theta=None):
        """Both phases at the uniform shear u = (U (y/H - 1/2), 0) (the walls' velocity), instead of at
        rest; Theta = ``theta`` everywhere if given (the transported Theta's start)."""
        s = self.solver
        for sub in (GAS_VELOCITY, SOLIDS_VELOCITY):
            V, dofs = s.W.sub(sub).collapse()
            profile = fem.Function(V)
            profile.interpolate(self.wall_velocity)
            s.w_n.x.array[dofs] = profile.x.array
        s.w.x.array[:] = s.w_n.x.array
        if theta is not None:
            s.theta.x.array[:] = theta

    def run(self, max_steps=5000):
        """Step until steady (STEADY_TOL); returns the number of steps taken. Raises RuntimeError if the
        strip is not steady after ``max_steps``."""
        s = self.solver
        alpha_dofs = s.W.sub(SOLIDS_FRACTION).collapse()[1]
        for _ in range(max_steps):
            old, theta_old = s.w_n.x.array.copy(), s.theta.x.array.copy()
            s.step()
            self.steps += 1
            change = np.abs(s.w_n.x.array - old)
            changes = (change[self._velocity_dofs].max() / self.wall_speed, change[alpha_dofs].max(),
                       np.abs(s.theta.x.array - theta_old).max() / s.theta.x.array.max())
            if max(changes) < STEADY_TOL:
                return self.steps
        raise RuntimeError(f"sheared strip not steady after {max_steps} steps (t = {s.t:.3g} s): changes per step "
                           "u_s %.1e, alpha_s %.1e, Theta %.1e" % changes)

    def profiles(self):
        """SimpleNamespace, sorted by y: ``y_nodes`` and ``u`` (u_s,x at the nodes, the mean of the two
        sides), ``x_variation`` (largest difference between the sides, of either component, / U),
        ``y_cells`` (cell centres), ``alpha``, ``theta`` (DG0 values)."""
        s = self.solver
        values = s.w_n.x.array[self._velocity_dofs]
        row = np.round(self._velocity_xy[:, 1] / self.height * self.cells).astype(int)
        left = np.isclose(self._velocity_xy[:, 0], 0.0)
        sides = np.zeros((2, self.cells + 1, 2))
        sides[0, row[left]], sides[1, row[~left]] = values[left], values[~left]
        centres = s.theta.function_space.tabulate_dof_coordinates()[:, 1]
        order = np.argsort(centres)
        return SimpleNamespace(y_nodes=np.arange(self.cells + 1) * self.height / self.cells,
                               u=0.5 * (sides[0, :, 0] + sides[1, :, 0]),
                               x_variation=np.abs(sides[0] - sides[1]).max() / self.wall_speed,
                               y_cells=centres[order], alpha=s.alpha_values()[order], theta=s.theta.x.array[order])

    def wall_shear_stress(self):
        """The shear stress sigma_xy (Pa) the upper wall exerts on the solids (``_upper_wall_reaction``)."""
        return self._upper_wall_reaction(0)

    def wall_normal_stress(self):
        """The compressive normal stress -sigma_yy (Pa) on the upper wall (``_upper_wall_reaction``):
        in this flow the solids pressure p_s (tr D = 0, D_yy = 0)."""
        return -self._upper_wall_reaction(1)

    def _upper_wall_reaction(self, component):
        """The solver's residual without its wall terms and without Dirichlet conditions, summed over
        the upper wall's u_s dofs of ``component``, per width. Tested with v = 1 on that wall and 0 a
        cell below, the residual's bulk terms are sigma_x,component (sigma_y,component) of the top row of
        cells times the width; a Johnson-Jackson wall's shear c_w u_slip balances the shear, the strong
        u_y = 0 the normal stress, and a no-slip wall's reaction is both."""
        s = self.solver
        top = self._velocity_dofs[np.isclose(self._velocity_xy[:, 1], self.height), component]
        total = assemble_vector(s._problem.L).array[top].sum()
        wall = s._wall_terms(s.ds)
        if not isinstance(wall, int):  # slip walls: 0 for no-slip ones
            total -= assemble_vector(fem.form(wall)).array[top].sum()
        return total / self.width
