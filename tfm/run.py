"""What a TFM run records of its solver: per-step series, time-averaged fields, checkpoints.

    recorder = TFMRecorder(solver, extra_series={"name": f})
    recorder.begin()                         # or recorder.load(saved) after load_checkpoint
    report = solver.step(); values = recorder.sample(report); recorder.accumulate(report.dt)
    save_checkpoint(solver, path, recorder.state()); result = recorder.result(series)

The run's time loop is the studies' run driver (studies.driver.loop); this module is the TFM's side
of it. Series per accepted step (SERIES, in this order): pressure drop (mean p over the inlet minus
0 at the outlet, Pa), bed height (2 x the solids centroid height, m: exact for a flat uniform bed),
solids kinetic energy (int 1/2 alpha_s rho_s |u_s|^2 dx, J per metre of depth, J axisymmetric), Newton iterations
and dt cuts of the step, the solids volume int alpha_s dx and the cumulative solids outflow through
the outlet (both m2 per metre of depth, m3 in axisymmetric runs: their sum stays at the initial volume,
tfm.solids_continuity.outflow_rate_form), the smallest and largest alpha_s and the smallest Theta of
the accepted state, plus any ``extra_series`` {name: f(solver)} the caller measures.

Averaged fields over the steps the caller accumulates, step-length weighted: alpha_s, Theta and the
viscosities of VISCOSITY_FIELDS on DG0 (one value per cell), u_s, u_g (vector) and p on CG1 (dofs of
a CG1 space), and the phase-weighted (Favre) averages <alpha_s u_s>/<alpha_s>, <alpha_s
Theta>/<alpha_s> on DG0 (cell midpoints; NaN where <alpha_s> < FAVRE_ALPHA_MIN, i.e. no solids ever
came), the averages a particle method's mass-weighted bins compare with, and <alpha_i u_s>/<alpha_i>
on the CG1 nodes, alpha_i the cells' area-weighted mean around node i: the solids velocity at a point
(on the axis of a mirror-symmetric mesh, whose nodes lie on it), not a cell's mean, which sits a third
of a cell or more away from it and so is lower by an amount that changes with the mesh. ``cell_centres`` and
``node_coordinates`` locate the DG0 and CG1 values, so ``sample_on_grid`` puts them on a regular
(x, z) grid; the first ``owned["cell"]`` / ``owned["node"]`` of them are this rank's own (the rest
ghosts).

A checkpoint (npz, written atomically; one file per MPI rank, ``checkpoint_path``) holds the solver
state (TFMSolver.state_arrays) and the caller's run state (arrays by name, stored as ``run.NAME``;
the recorder's running sums among them), so a restart continues the series and the averages where
they stopped. A failed step (TFMStepError) leaves the solver at its last accepted state, so a
checkpoint written then is a converged state.
"""
from __future__ import annotations

import pathlib
from dataclasses import dataclass, field

import numpy as np
import ufl
from dolfinx import fem
from dolfinx.fem.petsc import assemble_vector
from mpi4py import MPI
from petsc4py import PETSc

from meshes import tags
from meshes.atomic import write_npz
from tfm.grid_sampling import sample_on_grid  # noqa: F401 (re-exported)
from tfm.solids_continuity import outflow_rate_form
from tfm.solver import TFMSolver

__all__ = ["FAVRE_ALPHA_MIN", "SERIES", "WALL_FIELDS", "TFMRecorder", "TFMResult", "cell_centres", "checkpoint_path",
           "load_checkpoint", "sample_on_grid", "save_checkpoint"]

FAVRE_ALPHA_MIN = 1e-6
"""Time-averaged solids fraction below which a cell has no Favre solids velocity or Theta (NaN): only
the virtual particles of the momentum floor (tfm.coupled_forms.ALPHA_FLOOR) were ever there."""

VISCOSITY_FIELDS = ("solids_viscosity_kinetic", "solids_viscosity_artificial", "gas_viscosity_artificial")
"""Written by every run (0 for a phase without artificial viscosity)."""
TURBULENCE_FIELDS = ("gas_viscosity_turbulent",)
"""Written only by a run with the k-epsilon gas (coupling.turbulence.gas_model)."""
"""Averaged DG0 viscosities (Pa s) of TFMSolver.viscosity_expressions: physics beside numerics."""
WALL_FIELDS = ("front_back_wall_shear_z",)
"""Written only by a run with Johnson-Jackson front and back walls (tfm.front_back_walls): the averaged
vertical shear (Pa) of each of them on the solids, another of TFMSolver.viscosity_expressions."""

SERIES = ("pressure_drop", "bed_height", "solids_kinetic_energy", "newton_iterations", "cuts",
          "solids_volume", "solids_outflow", "alpha_s_min", "alpha_s_max", "theta_min")


@dataclass
class TFMResult:
    """Time series (1-D arrays over accepted steps, from t = 0 across restarts), time-averaged fields
    (numpy, local dofs) and where they live."""
    series: dict
    averages: dict
    cell_centres: np.ndarray
    averaged_time: float
    solver: TFMSolver = field(repr=False)
    favre: dict = field(default_factory=dict)
    node_coordinates: np.ndarray = None
    owned: dict = field(default_factory=dict)
    steps: int = 0
    """Accepted steps of this call (a restart does not count the earlier ones)."""
    initial_solids_volume: float = float("nan")
    """int alpha_s dx at t = 0 (m2 per metre of depth; NaN after a restart from an older checkpoint)."""

    def solids_balance(self) -> dict:
        """Solids volume at the start and end, cumulative outflow (m2 per metre of depth) and the
        relative imbalance |V_end + outflow - V_0| / V_0 over the whole run."""
        if len(self.series.get("solids_volume", ())) == 0:
            return None
        v0 = self.initial_solids_volume
        v1, out = float(self.series["solids_volume"][-1]), float(self.series["solids_outflow"][-1])
        return {"initial": v0, "final": v1, "outflow": out, "relative_imbalance": abs(v1 + out - v0) / v0}


class _Diagnostics:
    """Compiled scalar forms of the time series and CG1/DG0 interpolation of the averaged fields."""

    def __init__(self, solver):
        u_g, u_s, p, alpha_s = ufl.split(solver.w_n)
        ds, c = solver.ds, solver.c
        self.inlet_area = fem.assemble_scalar(fem.form(1.0 * ds(tags.INLET)))
        self.p_inlet = fem.form(p * ds(tags.INLET))
        x = ufl.SpatialCoordinate(solver.mesh)
        self.solids = fem.form(alpha_s * solver.dx)
        self.moment = fem.form(alpha_s * x[1] * solver.dx)
        self.kinetic = fem.form(0.5 * alpha_s * c.rho_s * ufl.inner(u_s, u_s) * solver.dx)
        self.outflow = fem.form(outflow_rate_form(alpha_s, u_s, ds(tags.OUTLET), solver.reconstruction))
        mesh = solver.mesh
        self.V1 = fem.VectorFunctionSpace(mesh, ("CG", 1))
        self.Q1 = fem.FunctionSpace(mesh, ("CG", 1))
        self.V0 = fem.VectorFunctionSpace(mesh, ("DG", 0))
        pts = self.Q1.element.interpolation_points()
        self.exprs = {"u_g": fem.Expression(u_g, pts), "u_s": fem.Expression(u_s, pts), "p": fem.Expression(p, pts)}
        self.cg1 = {"u_g": fem.Function(self.V1), "u_s": fem.Function(self.V1), "p": fem.Function(self.Q1)}
        self.flux_expr = fem.Expression(alpha_s * u_s, self.V0.element.interpolation_points())
        self.flux = fem.Function(self.V0)
        q = ufl.TestFunction(self.Q1)
        self.node_alpha_form = fem.form(alpha_s * q * ufl.dx)
        self.node_area = self._assembled(fem.form(q * ufl.dx))
        Q0 = solver.theta.function_space
        self.viscosity_exprs = {k: fem.Expression(e, Q0.element.interpolation_points())
                                for k, e in solver.viscosity_expressions().items()}
        self.viscosity = fem.Function(Q0)
        self.comm = mesh.comm

    @staticmethod
    def _assembled(form):
        """The CG1 vector of ``form``, its owned entries summed over the ranks and its ghosts updated."""
        vec = assemble_vector(form)
        vec.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        vec.ghostUpdate(addv=PETSc.InsertMode.INSERT, mode=PETSc.ScatterMode.FORWARD)
        with vec.localForm() as local:
            return local.array.copy()

    def node_alpha(self):
        """alpha_s at the CG1 nodes: the lumped L2 projection of the DG0 field,
        alpha_i = int alpha_s phi_i dA / int phi_i dA, the area-weighted mean of the cells around node i."""
        return self._assembled(self.node_alpha_form) / self.node_area

    def _sum(self, form):
        return self.comm.allreduce(fem.assemble_scalar(form), op=MPI.SUM)

    def series(self):
        """(pressure drop, bed height, solids kinetic energy, solids volume, solids outflow rate) of
        the accepted state."""
        area = self.comm.allreduce(self.inlet_area, op=MPI.SUM)
        dp = self._sum(self.p_inlet) / area if area > 0 else float("nan")
        solids = self._sum(self.solids)
        height = 2.0 * self._sum(self.moment) / solids if solids > 0 else 0.0
        return dp, height, self._sum(self.kinetic), solids, self._sum(self.outflow)

    def bounds(self, solver):
        """(min alpha_s, max alpha_s, min Theta) over the owned cells of all ranks."""
        n = solver.mesh.topology.index_map(solver.mesh.topology.dim).size_local
        alpha, theta = solver.alpha_values()[:n], solver.theta.x.array[:n]
        lo = self.comm.allreduce(float(np.min(alpha, initial=np.inf)), op=MPI.MIN)
        hi = self.comm.allreduce(float(np.max(alpha, initial=-np.inf)), op=MPI.MAX)
        return lo, hi, self.comm.allreduce(float(np.min(theta, initial=np.inf)), op=MPI.MIN)

    def fields(self, solver):
        """Current alpha_s, Theta (DG0), u_s, u_g, p (CG1) and alpha_s u_s, alpha_s Theta (DG0) as arrays."""
        alpha = solver.alpha_values().copy()
        theta = solver.theta.x.array.copy()
        out = {"alpha_s": alpha, "theta": theta, "alpha_s_theta": alpha * theta}
        for name, expr in self.exprs.items():
            self.cg1[name].interpolate(expr)
            out[name] = self.cg1[name].x.array.copy()
        self.flux.interpolate(self.flux_expr)
        out["alpha_s_u_s"] = self.flux.x.array.copy()
        node_alpha = self.node_alpha()
        out["alpha_s_node"] = node_alpha
        out["alpha_s_node_u_s"] = np.repeat(node_alpha, 2) * out["u_s"]
        for name, expr in self.viscosity_exprs.items():
            self.viscosity.interpolate(expr)
            out[name] = self.viscosity.x.array.copy()
        return out

    def node_coordinates(self):
        return self.Q1.tabulate_dof_coordinates()[:, :2].copy()


def cell_centres(mesh):
    """(n_cells, 2) centroid coordinates of the local cells (DG0 dof order)."""
    V0 = fem.FunctionSpace(mesh, ("DG", 0))
    return V0.tabulate_dof_coordinates()[:, :2].copy()


def checkpoint_path(path, comm=MPI.COMM_WORLD):
    """The checkpoint file of this rank: ``path`` itself in serial and on rank 0, PATH.rankR.npz on rank R."""
    path = pathlib.Path(path)
    return path if comm.rank == 0 else path.with_name(f"{path.stem}.rank{comm.rank}{path.suffix}")


def save_checkpoint(solver, path, run_state=None):
    """Write the solver state (TFMSolver.state_arrays) and the optional run state (series and running
    sums, arrays by name) to ``path`` (npz), atomically."""
    arrays = solver.state_arrays()
    for name, value in (run_state or {}).items():
        arrays["run." + name] = np.asarray(value)
    write_npz(path, arrays)


def load_checkpoint(solver, path):
    """Restore a state written by ``save_checkpoint``; returns the run state saved with it ({} if none)."""
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    solver.load_state({k: v for k, v in arrays.items() if not k.startswith("run.")})
    return {k[4:]: v for k, v in arrays.items() if k.startswith("run.")}


def _phase_weighted(alpha, weighted, components=1):
    """<alpha_s f>/<alpha_s> from the averages ``weighted`` = <alpha_s f> (blocked by ``components``)
    and ``alpha`` = <alpha_s>; NaN where <alpha_s> < FAVRE_ALPHA_MIN (no solids ever came)."""
    has = np.repeat(alpha >= FAVRE_ALPHA_MIN, components)
    return np.where(has, weighted / np.where(has, np.repeat(alpha, components), 1.0), np.nan)


def _favre(averages):
    """Phase-weighted averages: u_s and Theta on DG0 (cell midpoints), and u_s on the CG1 nodes
    ("u_s_node", <alpha_i u_s>/<alpha_i> with alpha_i the nodal alpha_s of _Diagnostics.node_alpha;
    absent in sums of a checkpoint written before it)."""
    if not averages:
        return {}
    alpha = averages["alpha_s"]
    out = {"u_s": _phase_weighted(alpha, averages["alpha_s_u_s"], 2),
           "theta": _phase_weighted(alpha, averages["alpha_s_theta"])}
    if "alpha_s_node_u_s" in averages:
        out["u_s_node"] = _phase_weighted(averages["alpha_s_node"], averages["alpha_s_node_u_s"], 2)
    return out


class TFMRecorder:
    """The series values, the running field sums and the solids bookkeeping of one run of ``solver``."""

    def __init__(self, solver, extra_series=None):
        self.solver = solver
        self.diagnostics = _Diagnostics(solver)
        self.extra = dict(extra_series or {})
        self.names = SERIES + tuple(self.extra)
        self.sums, self.weight, self.outflow = None, 0.0, 0.0
        self.initial_solids_volume = float("nan")

    def begin(self):
        """A run from the patched bed: its solids volume is the reference of the balance."""
        self.initial_solids_volume = self.diagnostics.series()[3]

    def sample(self, report):
        """The values of ``names`` after the accepted step ``report`` (tfm.solver.StepReport)."""
        dp, height, ke, volume, outflow_rate = self.diagnostics.series()
        self.outflow += report.dt * outflow_rate
        values = (dp, height, ke, report.newton_iterations, report.cuts, volume, self.outflow)
        values += self.diagnostics.bounds(self.solver)
        return values + tuple(f(self.solver) for f in self.extra.values())

    def accumulate(self, weight):
        """Add the accepted state's fields to the running sums, times ``weight`` (the step, s)."""
        fields = self.diagnostics.fields(self.solver)
        if self.sums is None:
            self.sums = {k: v * weight for k, v in fields.items()}
        else:
            for k in self.sums:    # sums of an older checkpoint may lack a field: it stays absent
                self.sums[k] += fields[k] * weight
        self.weight += weight

    def state(self) -> dict:
        """The running sums and the bookkeeping as arrays (``rec.`` names), for a checkpoint."""
        out = {"rec.sum." + k: v for k, v in (self.sums or {}).items()}
        out.update({"rec.weight": np.float64(self.weight), "rec.outflow": np.float64(self.outflow),
                    "rec.initial_solids_volume": np.float64(self.initial_solids_volume)})
        return out

    def load(self, saved: dict):
        """Continue from ``state()`` (the run state load_checkpoint returned)."""
        self.sums = {k[8:]: np.array(v) for k, v in saved.items() if k.startswith("rec.sum.")} or None
        self.weight = float(saved.get("rec.weight", 0.0))
        self.outflow = float(saved.get("rec.outflow", 0.0))
        self.initial_solids_volume = float(saved.get("rec.initial_solids_volume", np.nan))

    def averages_of(self, sums, weight):
        """(plain, Favre) averages of running sums ``sums`` (as ``self.sums``) over the time ``weight``."""
        averages = {k: v / weight for k, v in sums.items()} if sums and weight > 0 else {}
        plain = {k: v for k, v in averages.items() if k in ("alpha_s", "theta", "u_s", "u_g", "p") + VISCOSITY_FIELDS
                 + TURBULENCE_FIELDS + WALL_FIELDS}
        return plain, _favre(averages)

    def result(self, series, steps=0) -> TFMResult:
        """The TFMResult of the run: ``series`` (lists by name, the caller's), the averages so far."""
        solver = self.solver
        plain, favre = self.averages_of(self.sums, self.weight)
        owned = {"cell": solver.mesh.topology.index_map(solver.mesh.topology.dim).size_local,
                 "node": self.diagnostics.Q1.dofmap.index_map.size_local}
        return TFMResult({k: np.asarray(v) for k, v in series.items()}, plain, cell_centres(solver.mesh),
                         self.weight, solver, favre=favre,
                         node_coordinates=self.diagnostics.node_coordinates(), owned=owned, steps=steps,
                         initial_solids_volume=self.initial_solids_volume)
