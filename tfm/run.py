"""Run the coupled TFM to an end time: time series, time-averaged fields, checkpoints.

    result = run_tfm(bundle, params, end_time, on_step=callback, checkpoint=path, average_from=t0)

``bundle`` is a meshes.build.MeshBundle (or anything with ``.mesh`` and ``.facet_tags``). Time series
per accepted step: t, dt, pressure drop (mean p over the inlet minus 0 at the outlet, Pa), bed height
(2 x the solids centroid height, m: exact for a flat uniform bed), solids kinetic energy
(int 1/2 alpha_s rho_s |u_s|^2 dx, J per metre of depth). Averaged fields (from ``average_from``,
step-length weighted): alpha_s and Theta on DG0 (one value per cell), u_s, u_g (vector) and p on CG1
(dofs of a CG1 space), plus the cell centres, so ``sample_on_grid`` puts them on a regular (x, z) grid.
A checkpoint (npz: solver dof arrays, t, dt) is written atomically every ``checkpoint_every`` steps
and at the end; ``restart=path`` continues from one.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import ufl
from dolfinx import fem
from mpi4py import MPI

from meshes import tags
from meshes.atomic import atomic_path
from tfm.solver import TFMSolver


@dataclass
class TFMResult:
    """Time series (1-D arrays over accepted steps) and time-averaged fields (numpy, local dofs)."""
    series: dict
    averages: dict
    cell_centres: np.ndarray
    averaged_time: float
    solver: TFMSolver = field(repr=False)


class _Diagnostics:
    """Compiled scalar forms of the time series and CG1 interpolation of the averaged fields."""

    def __init__(self, solver):
        u_g, u_s, p, alpha_s = ufl.split(solver.w_n)
        ds, c = solver.ds, solver.c
        self.inlet_area = fem.assemble_scalar(fem.form(1.0 * ds(tags.INLET)))
        self.p_inlet = fem.form(p * ds(tags.INLET))
        x = ufl.SpatialCoordinate(solver.mesh)
        self.solids = fem.form(alpha_s * ufl.dx)
        self.moment = fem.form(alpha_s * x[1] * ufl.dx)
        self.kinetic = fem.form(0.5 * alpha_s * c.rho_s * ufl.inner(u_s, u_s) * ufl.dx)
        mesh = solver.mesh
        self.V1 = fem.VectorFunctionSpace(mesh, ("CG", 1))
        self.Q1 = fem.FunctionSpace(mesh, ("CG", 1))
        pts = self.Q1.element.interpolation_points()
        self.exprs = {"u_g": fem.Expression(u_g, pts), "u_s": fem.Expression(u_s, pts), "p": fem.Expression(p, pts)}
        self.cg1 = {"u_g": fem.Function(self.V1), "u_s": fem.Function(self.V1), "p": fem.Function(self.Q1)}
        self.comm = mesh.comm

    def _sum(self, form):
        return self.comm.allreduce(fem.assemble_scalar(form), op=MPI.SUM)

    def series(self):
        """(pressure drop, bed height, solids kinetic energy) of the accepted state."""
        area = self.comm.allreduce(self.inlet_area, op=MPI.SUM)
        dp = self._sum(self.p_inlet) / area if area > 0 else float("nan")
        solids = self._sum(self.solids)
        height = 2.0 * self._sum(self.moment) / solids if solids > 0 else 0.0
        return dp, height, self._sum(self.kinetic)

    def fields(self, solver):
        """Current alpha_s, Theta (DG0) and u_s, u_g, p (CG1) as arrays."""
        out = {"alpha_s": solver.alpha_values().copy(), "theta": solver.theta.x.array.copy()}
        for name, expr in self.exprs.items():
            self.cg1[name].interpolate(expr)
            out[name] = self.cg1[name].x.array.copy()
        return out


def cell_centres(mesh):
    """(n_cells, 2) centroid coordinates of the local cells (DG0 dof order)."""
    V0 = fem.FunctionSpace(mesh, ("DG", 0))
    return V0.tabulate_dof_coordinates()[:, :2].copy()


def sample_on_grid(centres, values, x, z):
    """Values at cell centres -> array (len(z), len(x)) on the regular grid x (columns), z (rows),
    linear inside the convex hull of the centres, nearest cell outside it (scipy.interpolate)."""
    from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator

    X, Z = np.meshgrid(np.asarray(x, float), np.asarray(z, float))
    linear = LinearNDInterpolator(centres, values)(X, Z)
    nearest = NearestNDInterpolator(centres, values)(X, Z)
    return np.where(np.isnan(linear), nearest, linear)


def save_checkpoint(solver, path):
    """Write the solver state (TFMSolver.state_arrays) to ``path`` (npz), atomically."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **solver.state_arrays())


def load_checkpoint(solver, path):
    """Restore a state written by ``save_checkpoint``."""
    with np.load(path) as data:
        solver.load_state({k: data[k] for k in data.files})


def run_tfm(bundle, params, end_time, on_step=None, checkpoint=None, checkpoint_every=100, restart=None,
            average_from=0.0, solver=None) -> TFMResult:
    """Advance the patched bed (or ``restart``) to ``end_time``; see the module docstring.

    ``on_step(solver, report)`` is called after every accepted step. A TFMStepError propagates with
    the last checkpoint intact (it is written only from accepted states)."""
    solver = solver or TFMSolver(bundle.mesh, bundle.facet_tags, params)
    if restart is not None:
        load_checkpoint(solver, restart)
    else:
        solver.patch_bed()
    diag = _Diagnostics(solver)
    series = {"t": [], "dt": [], "pressure_drop": [], "bed_height": [], "solids_kinetic_energy": []}
    sums, weight, steps = None, 0.0, 0
    while solver.t < end_time * (1.0 - 1e-12):
        solver.dt = min(solver.dt, end_time - solver.t)
        report = solver.step()
        steps += 1
        dp, height, ke = diag.series()
        for key, value in zip(series, (report.t, report.dt, dp, height, ke)):
            series[key].append(value)
        if report.t > average_from:
            now = diag.fields(solver)
            sums = {k: v * report.dt for k, v in now.items()} if sums is None else \
                {k: sums[k] + now[k] * report.dt for k in sums}
            weight += report.dt
        if on_step is not None:
            on_step(solver, report)
        if checkpoint is not None and steps % checkpoint_every == 0:
            save_checkpoint(solver, checkpoint)
    if checkpoint is not None:
        save_checkpoint(solver, checkpoint)
    averages = {k: v / weight for k, v in sums.items()} if sums else {}
    return TFMResult({k: np.asarray(v) for k, v in series.items()}, averages, cell_centres(solver.mesh),
                     weight, solver)
