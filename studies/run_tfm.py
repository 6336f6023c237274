"""`spoutbed run SCENE --model tfm --out DIR`: the two-fluid model of a scene, from the patched bed.

1. the scene's TFM parameters (studies.tfm_params): what the engine cannot do is refused here,
   before any meshing (NotAvailable, exit 3; nothing written), as is an empty averaging window;
2. the scene's mesh (studies.meshing -> meshes.build, as `spoutbed mesh`) and the coupled solver
   (tfm.solver.TFMSolver), run to numerics.end_time by tfm.run.run_tfm with a progress bar
   (simulated time, steps/s, ETA);
3. per accepted step: the time series of the results schema. pressure_drop is the mean gas
   pressure over the inlet minus the outlet's; bed_height is that of the CFD-DEM side
   (studies.particle_averages.bed_height: the top of the highest grid row whose mean solids
   fraction exceeds half the packed value, here numerics.tfm_initial_fraction) on the solids
   fraction sampled onto the averaging grid; particle_kinetic_energy is
   int 1/2 alpha_s rho_s |u_s|^2 dA of the planar model times geometry.depth (J, the whole bed);
4. inside the averaging window, the fields of tfm.run averaged over time and sampled onto the grid
   shared with CFD-DEM (studies.results.averaging_grid, tfm.grid_sampling; NaN outside the
   mesh): solids fraction; solids velocity and granular temperature phase-weighted (Favre,
   <alpha_s u_s>/<alpha_s>, as the particle side's mass-weighted bins); gas velocity and pressure
   plain time averages (as the CFD-DEM gas), the pressure as gauge (+ operating.outlet_pressure);
5. DIR/checkpoint.npz (state, series and running sums; tfm.run) every outputs.checkpoint_interval
   of simulated time and at the end; ``--resume`` continues from it (a finished run is kept and
   only reported); field snapshots (solids fraction, granular temperature, both velocities,
   pressure) as XDMF under DIR/snapshots/NNNN/ every outputs.snapshot_interval (meshes.export,
   written atomically) when outputs.fields_xdmf;
6. at the end only: DIR/result.nc (studies.results) and DIR/run.json (studies.cost: wall time per
   simulated second, cells, steps, cell-steps per second, the split of the wall time).

A step that fails for good (tfm.solver.TFMStepError) stops the run with one line (RunFailed,
exit status 1) after checkpointing the last accepted state; no result is written.
"""
from __future__ import annotations

import math
import os
import pathlib
import time

import numpy as np

from .errors import NotAvailable, RunFailed, SceneError
from .run_window import RESUMABLE, check_window, fingerprint

CHECKPOINT = "checkpoint.npz"

def _read_checkpoint_head(path):
    """(t, fingerprint, average_end, total wall s) of a checkpoint written by run_scene."""
    with np.load(path) as data:
        def get(name, default):
            return data[name][()] if name in data.files else default
        return (float(data["t"]), str(get("run.meta.fingerprint", "")), float(get("run.meta.average_end", math.nan)),
                float(get("run.meta.wall_s", 0.0)), int(get("run.meta.steps", 0)))


def _gather(comm, values):
    """This rank's owned values concatenated over the ranks (same array on every rank)."""
    if comm.size == 1:
        return np.asarray(values)
    return np.concatenate(comm.allgather(np.asarray(values)))


def _start(scene, out, resume, log):
    """(restart path or None, previous wall s, previous steps) or a list of summary lines when done."""
    ckpt, result = out / CHECKPOINT, out / "result.nc"
    if not resume:
        if ckpt.exists() or result.exists():
            raise SceneError("--out", "already holds a TFM run (checkpoint.npz or result.nc); pass --resume to "
                             "continue it or choose another folder", str(out))
        return None, 0.0, 0
    if not ckpt.exists():
        if result.exists():
            return [f"TFM {scene.name}: {result} exists and there is no checkpoint to continue; kept as it is"]
        log(f"no checkpoint in {out}: starting from the patched bed")
        return None, 0.0, 0
    t, fp, average_end, wall, steps = _read_checkpoint_head(ckpt)
    if fp != fingerprint(scene):
        raise SceneError("--resume", f"{ckpt} is a checkpoint of another scene or mesh (only "
                         + ", ".join(f"{s}.{k}" for s, ks in RESUMABLE.items() for k in ks)
                         + " may change on --resume); choose another --out")
    if average_end != scene.average_end and t > min(average_end, scene.average_end):
        raise SceneError("numerics.average_end", f"differs from the checkpointed run's ({average_end:g} s), "
                         f"whose averages already reach t = {t:g} s", scene.average_end)
    if t >= scene.numerics.end_time * (1.0 - 1e-12) and result.exists():
        return [f"TFM {scene.name}: already finished at t = {t:g} s in {out} (result.nc kept; raise "
                f"numerics.end_time to continue it)"]
    log(f"resuming from {ckpt} at t = {t:.6g} s")
    return ckpt, wall, steps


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


def _silent(message):
    """The log of MPI ranks other than 0."""


def run_scene(scene, out, resume=False, log=print):
    """Run the scene through the TFM into folder ``out``; returns summary lines (module docstring)."""
    from .tfm_params import gas_wall_slip, tfm_params

    params = tfm_params(scene)       # refusals first: nothing meshed, nothing written
    check_window(scene)
    out = pathlib.Path(out)
    start = _start(scene, out, resume, log)
    if isinstance(start, list):
        return start
    restart, wall_before, steps_before = start

    from meshes.build import build_mesh
    from meshes.export import write_fields_xdmf
    from tfm.grid_sampling import GridSampler, grid_inside
    from tfm.run import cell_centres, run_tfm
    from tfm.solver import TFMSolver, TFMStepError

    from . import results
    from .cost import CostMeter
    from .meshing import geometry_of, mesh_spec_of
    from .particle_averages import bed_height
    from .progress import Progress
    from .scene_text import resolved_toml

    n, o = scene.numerics, scene.outputs
    timing = {}
    with CostMeter() as cost:
        t0 = time.perf_counter()
        try:
            bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
        except ValueError as exc:
            raise SceneError("numerics.mesh_ratio", f"gives a mesh the builder refuses: {exc}") from None
        timing["mesh_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        mesh = bundle.mesh
        comm = mesh.comm
        if comm.rank != 0:  # under mpirun only rank 0 speaks
            log = _silent
        try:
            solver = TFMSolver(mesh, bundle.facet_tags, params, gas_wall_slip=gas_wall_slip(scene))
        except (NotImplementedError, ValueError) as exc:
            raise NotAvailable(f"the TFM solver cannot run this scene: {exc}. Nothing was written") from None
        cells = comm.allreduce(mesh.topology.index_map(mesh.topology.dim).size_local)
        dofs = solver.W.dofmap.index_map.size_global * solver.W.dofmap.index_map_bs
        x_grid, z_grid = results.averaging_grid(scene)
        inside = grid_inside(mesh, x_grid, z_grid)
        n_cells_owned = mesh.topology.index_map(mesh.topology.dim).size_local
        cell_sampler = GridSampler(_gather(comm, cell_centres(mesh)[:n_cells_owned]), x_grid, z_grid, inside)
        spacing = float(z_grid[1] - z_grid[0]) if len(z_grid) > 1 else o.grid_spacing
        packed = params.initial_alpha_s

        def dense_bed_height(s):
            alpha = cell_sampler(_gather(comm, s.alpha_values()[:n_cells_owned]))
            return bed_height(alpha, z_grid, packed, spacing)

        timing["setup_s"] = time.perf_counter() - t0
        out.mkdir(parents=True, exist_ok=True)
        ckpt = out / CHECKPOINT
        t_start = 0.0
        if restart is not None:
            with np.load(restart) as data:
                t_start = float(data["t"])
        bar = Progress(max(n.end_time - t_start, 1e-300), label="tfm" if restart is None else
                       f"tfm from {t_start:g} s", unit="s simulated",
                       stream=None if comm.rank == 0 else open(os.devnull, "w"))
        log(f"TFM {scene.name}: {cells} cells, {params.element} elements, {dofs} unknowns, dt {params.time.dt:g} s (cut down to "
            f"{params.time.dt_min:g} s on failure), drag {params.closures.drag}, granular temperature {params.closures.granular_temperature.effect}, "
            f"solids wall {params.solids_wall.effect}, {comm.size} MPI rank(s)")
        snaps = {"next": (math.floor(t_start / o.snapshot_interval + 1e-9) + 1) * o.snapshot_interval,
                 "written": 0, "wall": 0.0}
        loop = {"steps": 0, "t0": time.perf_counter()}

        def on_step(s, report):
            loop["steps"] += 1
            if o.fields_xdmf and s.t >= snaps["next"] * (1.0 - 1e-9):
                w0 = time.perf_counter()
                index = int(round(snaps["next"] / o.snapshot_interval))
                write_fields_xdmf(out / "snapshots" / f"{index:04d}", "fields", mesh,
                                  _snapshot_functions(s, scene.operating.outlet_pressure), s.t)
                snaps["next"] = (math.floor(s.t / o.snapshot_interval + 1e-9) + 1) * o.snapshot_interval
                snaps["written"] += 1
                snaps["wall"] += time.perf_counter() - w0
            bar.update(s.t - t_start, loop["steps"])

        def meta():
            return {"fingerprint": np.asarray(fingerprint(scene)), "average_end": np.float64(scene.average_end),
                    "wall_s": np.float64(wall_before + time.perf_counter() - loop["t0"]),
                    "steps": np.int64(steps_before + loop["steps"])}

        try:
            result = run_tfm(bundle, params, n.end_time, on_step=on_step, checkpoint=ckpt,
                             checkpoint_interval=o.checkpoint_interval, restart=restart,
                             average_from=n.average_start, average_to=scene.average_end, solver=solver,
                             extra_series={"dense_bed_height": dense_bed_height}, checkpoint_meta=meta)
        except TFMStepError as exc:
            bar.close(solver.t - t_start, loop["steps"])
            raise RunFailed(f"{exc} Checkpoint of that state: {ckpt} (--resume continues from it); "
                            f"no result was written.") from None
        bar.close(solver.t - t_start, loop["steps"])
        timing["steps_s"] = time.perf_counter() - loop["t0"] - snaps["wall"]
        timing["snapshots_s"] = snaps["wall"]
        if not result.averages:
            raise SceneError("numerics.average_end", f"the averaging window ({n.average_start:g}, "
                             f"{scene.average_end:g}] s held no accepted step; widen it")
        t0 = time.perf_counter()
        ds = _result_dataset(scene, result, comm, cell_sampler, x_grid, z_grid, inside, cells, resolved_toml(scene))
        timing["result_s"] = time.perf_counter() - t0
    series = result.series
    steps = result.steps
    cost.steps, cost.cells, cost.simulated_s = steps, cells, float(solver.t - t_start)
    newton = series["newton_iterations"][-steps:] if steps else np.zeros(0)
    cuts = series["cuts"][-steps:] if steps else np.zeros(0)
    dts = series["dt"][-steps:] if steps else np.zeros(0)
    record = cost.record(
        scene=scene.name, model="tfm", out=str(out), dofs=int(dofs), element=params.element, mpi_ranks=comm.size,
        mesh_ratio=n.mesh_ratio, dt_max_s=params.time.dt, dt_min_s=params.time.dt_min,
        dt_mean_s=float(np.mean(dts)) if steps else None, dt_smallest_used_s=float(np.min(dts)) if steps else None,
        newton_iterations=int(np.sum(newton)), newton_per_step=float(np.mean(newton)) if steps else None,
        dt_cuts=int(np.sum(cuts)), lu_factorisations=int(solver.factorisations), resumed_from_s=t_start,
        total_wall_s=wall_before + cost.wall_s, total_steps=steps_before + steps,
        wall_split_s={k: round(v, 3) for k, v in timing.items()}, snapshots=snaps["written"],
        solids_volume_m2_per_m=result.solids_balance(),
        alpha_s_range=[float(np.min(series["alpha_s_min"])), float(np.max(series["alpha_s_max"]))] if steps else None,
        theta_min_m2_per_s2=float(np.min(series["theta_min"])) if steps else None,
        drag=params.closures.drag, granular_temperature=params.closures.granular_temperature.effect, solids_wall=params.solids_wall.effect,
        gas_advection=params.gas_advection, solids_advection=params.solids_advection,
        front_back_gap_m=params.front_back_gap,
        spout_viscosity=spout_viscosity_ratio(scene, ds))
    if comm.rank == 0:
        results.write_result(ds, out)
        results.write_cost(record, out)
    dp = ds["pressure_drop"].values
    window = (ds["time"].values > n.average_start) & (ds["time"].values <= scene.average_end * (1 + 1e-12))
    per_s = record["wall_s_per_simulated_s"]
    return [f"TFM {scene.name}: {cost.simulated_s:.4g} s simulated in {cost.wall_s:.1f} s wall "
            f"({f'{per_s:.4g}' if per_s else '-'} s per simulated s), {cells} cells, {steps} steps "
            f"({record['newton_per_step'] or 0:.1f} Newton iterations each, {record['dt_cuts']} dt cuts, "
            f"{record['lu_factorisations']} LU factorisations), "
            f"{record['cell_steps_per_s'] or 0:.4g} cell-steps/s",
            f"pressure drop {np.mean(dp[window]):.0f} Pa averaged over ({n.average_start:g}, "
            f"{scene.average_end:g}] s (last {dp[-1]:.0f} Pa); bed height {float(ds['bed_height'][-1]) * 1e3:.1f} mm",
            f"wrote {out / 'result.nc'}, {out / 'run.json'}" + (f", {snaps['written']} snapshots in "
                                                                 f"{out / 'snapshots'}" if snaps["written"] else "")]


SPOUT_REGION = "|x| <= geometry.inlet_width, 0 < z <= H0 (the static bed height)"
"""Where run.json averages the viscosities for ``spout_viscosity_ratio``."""


def spout_viscosity_ratio(scene, ds):
    """Spout means (SPOUT_REGION, over the averaging-grid cells) of the time-averaged kinetic and
    artificial solids viscosities (Pa s) and their ratio artificial / kinetic; None without them."""
    if "solids_viscosity_kinetic" not in ds:
        return None
    from .tfm_params import static_bed_height
    inside = (abs(ds["x"]) <= scene.geometry.inlet_width) & (ds["z"] > 0.0) & (ds["z"] <= static_bed_height(scene))
    kinetic = float(ds["solids_viscosity_kinetic"].where(inside).mean())
    artificial = float(ds["solids_viscosity_artificial"].where(inside).mean())
    return {"region": SPOUT_REGION, "kinetic_pa_s": kinetic, "artificial_pa_s": artificial,
            "artificial_over_kinetic": artificial / kinetic if kinetic > 0 else None}


def _result_dataset(scene, result, comm, cell_sampler, x, z, inside, cells, scene_toml):
    """The results-schema Dataset of a finished run (module docstring, items 3-4)."""
    from tfm.grid_sampling import GridSampler
    from tfm.run import VISCOSITY_FIELDS

    from . import results
    own_c, own_n = result.owned["cell"], result.owned["node"]
    node_sampler = GridSampler(_gather(comm, result.node_coordinates[:own_n]), x, z, inside)
    avg, favre = result.averages, result.favre

    def cells_of(values, comp=None, dim=1):
        v = values[:own_c * dim]
        return cell_sampler(_gather(comm, v if comp is None else v[comp::dim]))

    def nodes_of(values, comp=None, dim=1):
        v = values[:own_n * dim]
        return node_sampler(_gather(comm, v if comp is None else v[comp::dim]))

    fields = {
        "solids_fraction": cells_of(avg["alpha_s"]),
        "solids_velocity_x": cells_of(favre["u_s"], 0, 2),
        "solids_velocity_z": cells_of(favre["u_s"], 1, 2),
        "granular_temperature": cells_of(favre["theta"]),
        "gas_velocity_x": nodes_of(avg["u_g"], 0, 2),
        "gas_velocity_z": nodes_of(avg["u_g"], 1, 2),
        "pressure": nodes_of(avg["p"]) + scene.operating.outlet_pressure,
    }
    fields.update({name: cells_of(avg[name]) if name in avg else np.zeros_like(fields["solids_fraction"])
                   for name in VISCOSITY_FIELDS})   # a phase without artificial viscosity has 0
    s = result.series
    series = {"pressure_drop": s["pressure_drop"], "bed_height": s["dense_bed_height"],
              "particle_kinetic_energy": s["solids_kinetic_energy"] * scene.geometry.depth}
    attrs = {
        "tfm_model": "planar 2D two-fluid model in (x, z), per unit depth; kinetic energy times geometry.depth",
        "tfm_granular_temperature": ("transported, DG0 step after each momentum step (effect granular-temperature-pde)"
                                     if result.solver.transported_theta else
                                     "algebraic (effect granular-temperature-algebraic)"),
        "tfm_element": result.solver.params.element,
        "tfm_gas_advection": result.solver.params.gas_advection,
        "tfm_solids_advection": result.solver.params.solids_advection,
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
