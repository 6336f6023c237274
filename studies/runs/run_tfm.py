"""`spoutbed run SCENE --model tfm --out DIR`: the two-fluid model of a scene, from the patched bed.

The time loop, cadences, checkpoint and resume, refusals, signals and the cost record are the run
driver's (studies.driver.loop); this module is the TFM's adapter to it (TFMRun):

1. the scene's TFM parameters (studies.scene.tfm_params): what the engine cannot do is refused here,
   before any meshing (NotAvailable, exit 3; nothing written), as is an empty averaging window;
2. the scene's mesh (studies.scene.meshing -> meshes.build, as `spoutbed mesh`) and the coupled solver
   (tfm.solver.TFMSolver); each driver step is one accepted solver step (dt cut inside the solver
   when Newton needs it, never past numerics.end_time);
3. per accepted step: the time series of tfm.run.TFMRecorder and of the results schema.
   pressure_drop is the mean gas pressure over the inlet minus the outlet's; bed_height is that of
   the CFD-DEM side (studies.runs.particle_averages.bed_height: the top of the highest grid row whose
   mean solids fraction exceeds half the packed value, here numerics.tfm_initial_fraction) on the
   solids fraction sampled onto the averaging grid; particle_kinetic_energy is
   int 1/2 alpha_s rho_s |u_s|^2 dA of the planar model times geometry.depth (J, the whole bed; the
   axisymmetric model's integral is over the bed's volume already);
4. inside the averaging window, the fields of tfm.run averaged over time and sampled onto the grid
   shared with CFD-DEM (studies.outputs.results.averaging_grid, tfm.grid_sampling; NaN outside the
   mesh): solids fraction; solids velocity and granular temperature phase-weighted (Favre,
   <alpha_s u_s>/<alpha_s>, as the particle side's mass-weighted bins; the velocity from the CG1
   nodes, the fraction and Theta from the cells); gas velocity and pressure
   plain time averages (as the CFD-DEM gas), the pressure as gauge (+ operating.outlet_pressure);
5. DIR/checkpoint.npz: solver state, recorder sums and the driver's series (tfm.run; one file per
   MPI rank); field snapshots (solids fraction, granular temperature, both velocities, pressure) as
   XDMF under DIR/snapshots/NNNN/ (meshes.export, written atomically) when outputs.fields_xdmf,
   all of them one time series in DIR/snapshots/fields.xdmf (studies.driver.snapshots);
6. run.json: the driver's cost record plus unknowns, Newton iterations, dt cuts, LU
   factorisations, the solids balance, the bounds of alpha_s and Theta, the spout viscosities.

A step that fails for good (tfm.solver.TFMStepError) stops the run with one line (RunFailed,
exit status 1) after checkpointing the last accepted state; no result is written.
"""
from __future__ import annotations

import time

import numpy as np

from ..driver.adapter import StepFailed
from ..driver.loop import drive
from ..errors import NotAvailable, SceneError


def _gather(comm, values):
    """This rank's owned values concatenated over the ranks (same array on every rank)."""
    if comm.size == 1:
        return np.asarray(values)
    return np.concatenate(comm.allgather(np.asarray(values)))


def _snapshot_functions(solver, outlet_pressure):
    """Named collapsed copies of the accepted state for XDMF (meshes.export interpolates P2 to CG1)."""
    from dolfinx import fem
    names = {0: "gas_velocity", 1: "solids_velocity", 2: "pressure", 3: "solids_fraction"}
    out = []
    for index, name in names.items():
        f = solver.sub_function(index, "accepted")
        f.name = name
        if index == 2:
            f.x.array[:] += outlet_pressure
        out.append(f)
    theta = fem.Function(solver.theta.function_space, name="granular_temperature")
    theta.x.array[:] = solver.theta.x.array
    out.append(theta)
    return out


class TFMRun:
    """The TFM's adapter to the run driver (studies.driver.adapter.Adapter)."""
    model, label = "tfm", "TFM"

    def __init__(self, scene, params, gas_wall):
        from mpi4py import MPI
        from tfm.run import SERIES
        self.scene, self.params, self.gas_wall = scene, params, gas_wall
        self.rank = MPI.COMM_WORLD.rank
        self.series_names = SERIES + ("dense_bed_height",)
        self.timing = {}
        self.particles = 0

    @property
    def t(self):
        return self.solver.t

    def peek(self, path):
        with np.load(path) as data:
            return {k[4:]: data[k] for k in data.files if k.startswith("run.") and not k.startswith("run.rec.")}

    def build(self, restart, log):
        from meshes.build import build_mesh
        from tfm.grid_sampling import GridSampler, grid_inside
        from tfm.run import TFMRecorder, cell_centres, checkpoint_path, load_checkpoint
        from tfm.solver import TFMSolver

        from ..outputs import results
        from ..scene.meshing import geometry_of, mesh_spec_of
        from .particle_averages import bed_height

        scene, params = self.scene, self.params
        t0 = time.perf_counter()
        try:
            bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
        except ValueError as exc:
            raise SceneError("numerics.mesh_ratio", f"gives a mesh the builder refuses: {exc}") from None
        self.timing["mesh_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        mesh = self.mesh = bundle.mesh
        comm = self.comm = mesh.comm
        try:
            solver = self.solver = TFMSolver(mesh, bundle.facet_tags, params, gas_wall=self.gas_wall)
        except (NotImplementedError, ValueError) as exc:
            raise NotAvailable(f"the TFM solver cannot run this scene: {exc}. Nothing was written") from None
        self.cells = comm.allreduce(mesh.topology.index_map(mesh.topology.dim).size_local)
        self.dofs = solver.W.dofmap.index_map.size_global * solver.W.dofmap.index_map_bs
        self.x_grid, self.z_grid = x_grid, z_grid = results.averaging_grid(scene)
        self.inside = grid_inside(mesh, x_grid, z_grid)
        own = mesh.topology.index_map(mesh.topology.dim).size_local
        self.cell_sampler = GridSampler(_gather(comm, cell_centres(mesh)[:own]), x_grid, z_grid, self.inside)
        spacing = float(z_grid[1] - z_grid[0]) if len(z_grid) > 1 else scene.outputs.grid_spacing

        def dense_bed_height(s):
            alpha = self.cell_sampler(_gather(comm, s.alpha_values()[:own]))
            return bed_height(alpha, z_grid, params.initial_alpha_s, spacing)

        self.recorder = TFMRecorder(solver, extra_series={"dense_bed_height": dense_bed_height})
        self.max_cfl = 0.0
        run = {}
        if restart is None:
            solver.patch_bed()
            self.recorder.begin()
        else:
            saved = load_checkpoint(solver, checkpoint_path(restart, comm))
            self.recorder.load(saved)
            run = {k: v for k, v in saved.items() if not k.startswith("rec.")}
        self.checkpoint_path = lambda path: checkpoint_path(path, comm)
        self.timing["solver_setup_s"] = time.perf_counter() - t0
        self.steps = 0
        return run

    def describe(self):
        p = self.params
        return (f"TFM {self.scene.name}: {self.cells} cells, {p.element} elements, {self.dofs} unknowns, dt "
                f"{p.time.dt:g} s (cut down to {p.time.dt_min:g} s on failure), drag {p.closures.drag}, granular "
                f"temperature {p.closures.granular_temperature.effect}, solids wall {p.solids_wall.effect}, "
                f"{self.comm.size} MPI rank(s)")

    def step(self, until):
        from tfm.solver import TFMStepError
        solver = self.solver
        solver.dt = min(solver.dt, until - solver.t)
        try:
            self.report = solver.step()
        except TFMStepError as exc:
            from ..scene.tfm_params import scene_key_of
            key = scene_key_of(exc.field) if exc.field else None
            raise StepFailed(f"{key}: {exc}" if key else str(exc), state_kept=True) from None
        self.steps += 1
        return self.report.dt

    def sample(self):
        self.max_cfl = max(self.max_cfl, self.solver.courant_rate * self.report.dt)
        return self.recorder.sample(self.report)

    def accumulate(self, dt):
        self.recorder.accumulate(dt)

    def snapshot(self, folder, t):
        if not self.scene.outputs.fields_xdmf:
            return []
        from meshes.export import write_fields_vtu, write_fields_xdmf
        functions = _snapshot_functions(self.solver, self.scene.operating.outlet_pressure)
        written = [write_fields_xdmf(folder, "fields", self.mesh, functions, t)]
        if self.comm.size == 1:
            written.append(write_fields_vtu(folder / "fields.vtu", self.mesh, functions))
        return written

    def save(self, path, run_arrays):
        from tfm.run import save_checkpoint
        save_checkpoint(self.solver, self.checkpoint_path(path), {**run_arrays, **self.recorder.state()})

    def sums(self):
        r = self.recorder
        return {"weight": np.float64(r.weight), **{"sum." + k: v.copy() for k, v in (r.sums or {}).items()}}

    def fields_of(self, sums):
        """The schema's fields on the averaging grid of running sums ``sums`` (as ``sums()``)."""
        from tfm.run import TURBULENCE_FIELDS, VISCOSITY_FIELDS, WALL_FIELDS
        from tfm.grid_sampling import GridSampler
        plain, favre = self.recorder.averages_of({k[4:]: v for k, v in sums.items() if k.startswith("sum.")},
                                                 float(sums["weight"]))
        if not plain:
            return {}
        comm, own_c = self.comm, self.mesh.topology.index_map(self.mesh.topology.dim).size_local
        if not hasattr(self, "node_sampler"):
            nodes = self.recorder.diagnostics.node_coordinates()
            own_n = self.recorder.diagnostics.Q1.dofmap.index_map.size_local
            self.own_n = own_n
            self.node_sampler = GridSampler(_gather(comm, nodes[:own_n]), self.x_grid, self.z_grid, self.inside)

        def cells_of(values, comp=None, dim=1):
            v = values[:own_c * dim]
            return self.cell_sampler(_gather(comm, v if comp is None else v[comp::dim]))

        def nodes_of(values, comp=None, dim=1):
            v = values[:self.own_n * dim]
            return self.node_sampler(_gather(comm, v if comp is None else v[comp::dim]))

        # the solids velocity from the nodes (tfm.run); from the cells in sums of older checkpoints
        u_s, sample_u_s = (favre["u_s_node"], nodes_of) if "u_s_node" in favre else (favre["u_s"], cells_of)
        fields = {
            "solids_fraction": cells_of(plain["alpha_s"]),
            "solids_velocity_x": sample_u_s(u_s, 0, 2),
            "solids_velocity_z": sample_u_s(u_s, 1, 2),
            "granular_temperature": cells_of(favre["theta"]),
            "gas_velocity_x": nodes_of(plain["u_g"], 0, 2),
            "gas_velocity_z": nodes_of(plain["u_g"], 1, 2),
            "pressure": nodes_of(plain["p"]) + self.scene.operating.outlet_pressure,
        }
        fields.update({name: cells_of(plain[name]) if name in plain else np.zeros_like(fields["solids_fraction"])
                       for name in VISCOSITY_FIELDS})   # a phase without artificial viscosity has 0
        fields.update({name: cells_of(plain[name]) for name in TURBULENCE_FIELDS + WALL_FIELDS if name in plain})
        return fields

    def result(self, series, fields):
        from ..scene.scene_text import resolved_toml
        self.tfm_result = self.recorder.result(series, self.steps)
        self.dataset = _result_dataset(self.scene, self.tfm_result, fields, self.x_grid, self.z_grid, self.cells,
                                       resolved_toml(self.scene))
        return self.dataset

    def record(self, loop_wall_s):
        params, solver, series = self.params, self.solver, self.tfm_result.series
        steps = self.steps
        part = slice(len(series["dt"]) - steps, None)
        newton, cuts, dts = series["newton_iterations"][part], series["cuts"][part], series["dt"][part]
        return dict(
            dofs=int(self.dofs), element=params.element, coordinates=params.coordinates, mpi_ranks=self.comm.size,
            mesh_ratio=self.scene.numerics.mesh_ratio, dt_max_s=params.time.dt, dt_min_s=params.time.dt_min,
            dt_mean_s=float(np.mean(dts)) if steps else None, dt_smallest_used_s=float(np.min(dts)) if steps else None,
            newton_iterations=int(np.sum(newton)), newton_per_step=float(np.mean(newton)) if steps else None,
            dt_cuts=int(np.sum(cuts)), lu_factorisations=int(solver.factorisations),
            line_search_switches=int(solver.line_search_switches), line_search_last=solver.line_search,
            wall_split_s={k: round(v, 3) for k, v in self.timing.items()},
            **{f"solids_volume_{volume_unit(params)}": self.tfm_result.solids_balance(),
               f"alpha_s_negatives_removed_{volume_unit(params)}": float(solver.positivity.removed)},
            alpha_s_range=[float(np.min(series["alpha_s_min"])), float(np.max(series["alpha_s_max"]))] if steps else None,
            theta_min_m2_per_s2=float(np.min(series["theta_min"])) if steps else None,
            drag=params.closures.drag, granular_temperature=params.closures.granular_temperature.effect,
            solids_wall=params.solids_wall.effect, gas_advection=params.gas_advection,
            solids_advection=params.solids_advection, solids_transport=params.solids_transport,
            pspg_tau=params.pspg_tau, front_back_gap_m=params.front_back_gap,
            max_gas_cfl=self.max_cfl,
            spout_viscosity=spout_viscosity_ratio(self.scene, self.dataset))

    def summary(self, record, ds):
        n, out = self.scene.numerics, record["out"]
        dp = ds["pressure_drop"].values
        window = (ds["time"].values > n.average_start) & (ds["time"].values <= self.scene.average_end * (1 + 1e-12))
        per_s = record["wall_s_per_simulated_s"]
        return [f"TFM {self.scene.name}: {record['simulated_s']:.4g} s simulated in {record['wall_s']:.1f} s wall "
                f"({f'{per_s:.4g}' if per_s else '-'} s per simulated s), {self.cells} cells, {record['steps']} steps "
                f"({record['newton_per_step'] or 0:.1f} Newton iterations each, {record['dt_cuts']} dt cuts, "
                f"{record['lu_factorisations']} LU factorisations), "
                f"{record['cell_steps_per_s'] or 0:.4g} cell-steps/s",
                f"pressure drop {np.mean(dp[window]):.0f} Pa averaged over ({n.average_start:g}, "
                f"{self.scene.average_end:g}] s (last {dp[-1]:.0f} Pa); bed height "
                f"{float(ds['bed_height'][-1]) * 1e3:.1f} mm",
                f"wrote {out}/result.nc, {out}/run.json" + (f", {record['snapshots']} snapshots in "
                                                            f"{out}/snapshots" if record["snapshots"] else "")]


def run_scene(scene, out, resume=False, log=print):
    """Run the scene through the TFM into folder ``out``; returns summary lines (module docstring)."""
    from ..scene.tfm_params import tfm_params
    params = tfm_params(scene)       # refusals first: nothing meshed, nothing written
    return drive(scene, out, TFMRun(scene, params, scene.walls.gas), resume=resume, log=log)


SPOUT_REGION = ("|x| <= the inlet's width (geometry.inlet_width, or inlet_diameter of a conical bed), "
                "0 < z <= H0 (the static bed height)")
"""Where run.json averages the viscosities for ``spout_viscosity_ratio``."""


def volume_unit(params):
    """The unit of the solids volumes of run.json: m2 per metre of depth (planar), m3 (axisymmetric)."""
    return "m3" if params.coordinates == "axisymmetric" else "m2_per_m"


def spout_viscosity_ratio(scene, ds):
    """Spout means (SPOUT_REGION, over the averaging-grid cells) of the time-averaged kinetic and
    artificial solids viscosities (Pa s) and their ratio artificial / kinetic; None without them."""
    if "solids_viscosity_kinetic" not in ds:
        return None
    from ..scene.meshing import inlet_size
    from ..scene.tfm_params import static_bed_height
    inside = (abs(ds["x"]) <= inlet_size(scene)) & (ds["z"] > 0.0) & (ds["z"] <= static_bed_height(scene))
    kinetic = float(ds["solids_viscosity_kinetic"].where(inside).mean())
    artificial = float(ds["solids_viscosity_artificial"].where(inside).mean())
    return {"region": SPOUT_REGION, "kinetic_pa_s": kinetic, "artificial_pa_s": artificial,
            "artificial_over_kinetic": artificial / kinetic if kinetic > 0 else None}


def _result_dataset(scene, result, fields, x, z, cells, scene_toml):
    """The results-schema Dataset of a finished run (module docstring, items 3-4)."""
    from ..outputs import results
    s = result.series
    axisymmetric = result.solver.params.coordinates == "axisymmetric"
    depth = 1.0 if axisymmetric else scene.geometry.depth   # the axisymmetric integrals are over the volume
    series = {"pressure_drop": s["pressure_drop"], "bed_height": s["dense_bed_height"],
              "particle_kinetic_energy": s["solids_kinetic_energy"] * depth}
    attrs = {
        "tfm_model": ("axisymmetric 2D two-fluid model in (r, z), integrals over the bed's volume of revolution"
                      if axisymmetric else
                      "planar 2D two-fluid model in (x, z), per unit depth; kinetic energy times geometry.depth"),
        "tfm_granular_temperature": ("transported, DG0 step after each momentum step (effect granular-temperature-pde)"
                                     if result.solver.transported_theta else
                                     "algebraic (effect granular-temperature-algebraic)"),
        "tfm_element": result.solver.params.element,
        "tfm_gas_advection": result.solver.params.gas_advection,
        "tfm_solids_advection": result.solver.params.solids_advection,
        "tfm_solids_transport": result.solver.params.solids_transport,
        "tfm_pspg_tau": result.solver.params.pspg_tau,
        "tfm_front_back_gap_m": (float(result.solver.params.front_back_gap)
                                 if result.solver.params.front_back_gap is not None else "none"),
        "averaging": "solids_velocity_* and granular_temperature phase-weighted <alpha_s f>/<alpha_s> (NaN where "
                     "<alpha_s> < 1e-6); solids_fraction, gas velocity and pressure plain time averages",
        "averaged_time_s": float(result.averaged_time),
        "end_time_s": float(result.solver.t),
        "mesh_cells": int(cells),
        "mesh_ratio": float(scene.numerics.mesh_ratio),
    }
    return results.make_result(scene, "tfm", s["t"], x, z, series, fields, scene_toml, attrs=attrs)
