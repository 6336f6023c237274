"""`spoutbed run SCENE --model dem --out DIR`: CFD-DEM of a scene from its settled bed.

1. the bed: ``--settled FILE`` (settled.npz of `spoutbed settle`), else DIR/settle/settled.npz,
   settled first when missing (studies.dem_bed);
2. the gas mesh of the scene (studies.meshing) and the coupled loop (coupling.cfd_dem_loop) with
   the scene's drag law, void fraction and interphase forces (studies.coupling_params); the DEM
   runs at numerics.dt_dem, numerics.dt_gas / dt_dem sub-steps per gas step;
3. per gas step: the time series (pressure drop, bed height, particle kinetic energy) and, inside
   the averaging window, the particle and gas fields on the grid shared with the TFM
   (studies.particle_averages, studies.gas_averages);
4. a checkpoint (particles, contact history, gas, averages, series: one file, written atomically)
   every outputs.checkpoint_interval; ``--resume`` continues from it; snapshots (particles VTU,
   gas XDMF) every outputs.snapshot_interval under DIR/snapshots/NNNN/;
5. at the end only: DIR/result.nc (studies.results) and DIR/run.json (studies.cost), with the
   coupled particle-steps per second, the split of the wall time, the time before the first step
   (setup_wall_s: mesh, forms, kernels; wall_s_per_simulated_s includes it, the loop-only
   loop_wall_s_per_simulated_s does not) and the gas's own split per gas step (assembly, solve and
   Krylov iterations of its three systems; coupling.gas_vans.VansGas.split).

Every particle is accounted for: those leaving through the outlet are counted (run.json), and a
NaN or an escaped particle stops the run with the DEM's message and the last checkpoint intact.
"""
from __future__ import annotations

import math
import pathlib
import time

import numpy as np

from .errors import SceneError
from .run_window import check_window, fingerprint

CHECKPOINT = "checkpoint.npz"


def _settled_bed(scene, out, settled, log):
    """Path of the settled bed to start from, settling one into out/settle when none is given."""
    if settled is not None:
        path = pathlib.Path(settled)
        if not path.is_file():
            raise SceneError("--settled", "must name an existing settled.npz (from `spoutbed settle`)", str(path))
        return path
    path = out / "settle" / "settled.npz"
    if not path.exists():
        from .dem_bed import settle_scene
        log(f"no settled bed given: settling the scene's bed into {path.parent}")
        bed = settle_scene(scene, path.parent, log=log, resume=True)
        log(f"settled {bed.particles} particles, bed height {bed.bed_height * 1e3:.1f} mm, "
            f"packing {bed.packing_fraction:.3f} in {bed.wall_s:.0f} s")
    return path


class _Series:
    """Time series per gas step, kept as lists and checkpointed as arrays."""
    NAMES = ("time", "pressure_drop", "bed_height", "particle_kinetic_energy")

    def __init__(self, saved=None):
        self.data = {k: [] if saved is None else list(saved["s_" + k]) for k in self.NAMES}

    def append(self, *values):
        for k, v in zip(self.NAMES, values):
            self.data[k].append(float(v))

    def arrays(self):
        return {"s_" + k: np.asarray(v) for k, v in self.data.items()}


class _InletPressure:
    """Mean gas pressure over the inlet (Pa): the pressure drop to the outlet (p = 0 there)."""

    def __init__(self, gas, facet_tags):
        import ufl
        from dolfinx import fem
        from meshes.tags import INLET
        ds = ufl.Measure("ds", domain=gas.mesh, subdomain_data=facet_tags)
        self.area = fem.assemble_scalar(fem.form(1.0 * ds(INLET)))
        self.form = fem.form(gas.p * ds(INLET))
        self.assemble = fem.assemble_scalar

    def __call__(self):
        return self.assemble(self.form) / self.area


def _summary_lines(record, ds):
    return [f"CFD-DEM {record['scene']}: {record['simulated_s']:.3g} s simulated in {record['wall_s']:.0f} s wall "
            f"({record['wall_s_per_simulated_s']:.0f} s per simulated s), {record['cells']} cells, "
            f"{record['particles']} particles, {record['coupled_particle_steps_per_s']:.3g} coupled particle-steps/s",
            f"particles: {record['particles_in_bed']} in the bed, {record['particles_removed']} left through the "
            f"outlet; final pressure drop {float(ds['pressure_drop'][-1]):.0f} Pa",
            f"wrote {record['out']}/result.nc and run.json"]


def run_scene(scene, out, resume=False, log=print, settled=None):
    """Run the scene through CFD-DEM into folder ``out``; returns summary lines."""
    from dem.checkpoint import load_extra, restart, save_checkpoint
    from dem.snapshot import write_snapshot
    from coupling.cfd_dem_loop import CfdDem
    from meshes.build import build_mesh
    from meshes.export import write_fields_xdmf

    from . import results
    from .coupling_params import coupling_params
    from .cost import CostMeter
    from .dem_bed import dem_config
    from .gas_averages import GasAverager
    from .meshing import geometry_of, mesh_spec_of
    from .particle_averages import ParticleAverager, bed_height
    from .progress import Progress
    from .scene_text import resolved_toml

    check_window(scene)
    params = coupling_params(scene)
    out = pathlib.Path(out)
    if resume and (out / "result.nc").exists() and (out / "run.json").exists():
        import json
        record = json.loads((out / "run.json").read_text())
        return [f"{out} holds a finished CFD-DEM run ({record.get('simulated_s', 0):.3g} s simulated, "
                f"{record.get('wall_s_per_simulated_s') or float('nan'):.0f} s per simulated s); kept as it is"]
    out.mkdir(parents=True, exist_ok=True)
    ckpt = out / CHECKPOINT
    n, o = scene.numerics, scene.outputs
    with CostMeter() as cost:
        resuming = resume and ckpt.exists()
        start = ckpt if resuming else _settled_bed(scene, out, settled, log)
        bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
        from dem.checkpoint import load_checkpoint
        state, _ = load_checkpoint(start)
        cfg = dem_config(scene, state.x.shape[0])
        sim = restart(cfg, start)
        if not resuming:   # the settled bed's clock restarts at 0 when the gas is switched on
            sim.time, sim.step_count = 0.0, 0
        loop = CfdDem(bundle.mesh, bundle.facet_tags, params, sim)
        x_grid, z_grid = results.averaging_grid(scene)
        parts = ParticleAverager(x_grid, z_grid, scene.geometry.depth)
        gas_avg = GasAverager(loop, x_grid, z_grid)
        extra = load_extra(start) if resuming else {}
        series = _Series(extra if resuming else None)
        n_initial = int(extra["n_initial"]) if resuming else sim.n
        settled_from = str(extra["settled_bed"]) if resuming else str(start)
        if resuming and str(extra.get("fingerprint", "")) != fingerprint(scene):
            raise SceneError("--resume", f"{ckpt} was written by a run of another scene (only end time, averaging "
                             "end and output intervals may change on resume); use a new --out")
        if resuming:
            loop.load_state({k[2:]: v for k, v in extra.items() if k.startswith("g_")})
            parts.load({"acc": extra["pa_acc"], "weight": extra["pa_weight"]})
            gas_avg.load({"acc": extra["ga_acc"], "weight": extra["ga_weight"]})
            log(f"resumed from {ckpt} at t = {loop.gas.time:.4g} s")
        inlet_p = _InletPressure(loop.gas, bundle.facet_tags)
        dt_gas = float(loop.gas.dt.value)
        total_steps = int(round(n.end_time / dt_gas))
        every_ckpt = max(1, int(round(o.checkpoint_interval / dt_gas)))
        every_snap = max(1, int(round(o.snapshot_interval / dt_gas)))
        packed = scene.particles.static_fraction
        bar = Progress(n.end_time, label="cfd-dem", unit="s simulated", start=loop.gas.time)
        log(f"CFD-DEM {scene.name}: {loop.n_cells} cells, {sim.n} particles, gas dt {dt_gas:g} s with "
            f"{params.substeps} DEM sub-steps of {sim.dt:g} s, drag {params.drag}, void fraction "
            f"{params.void_fraction.method}, model {params.gas.model}")
        steps_done, t_wall0, cfl = 0, time.perf_counter(), 0.0
        eps_range = (1.0, 0.0)   # void fraction at the particles over the run (clipped, as the gas sees it)

        def checkpoint():
            extra = {"n_initial": np.int64(n_initial), "fingerprint": np.asarray(fingerprint(scene)), "settled_bed": np.asarray(settled_from), **series.arrays(),
                     **{"g_" + k: v for k, v in loop.state_arrays().items()},
                     "pa_acc": parts.acc, "pa_weight": np.float64(parts.weight),
                     "ga_acc": gas_avg.acc, "ga_weight": np.float64(gas_avg.weight)}
            save_checkpoint(ckpt, sim, extra=extra)

        while loop.steps < total_steps:
            cfl = loop.step()
            steps_done += 1
            eps_range = (min(eps_range[0], float(loop.eps_p.min(initial=1.0))),
                         max(eps_range[1], float(loop.eps_p.max(initial=0.0))))
            t = loop.gas.time
            alpha = parts.sample(sim.x, sim.v, 4.0 / 3.0 * math.pi * sim.radius ** 3, sim.mass)
            series.append(t, inlet_p(), bed_height(alpha, z_grid, packed, o.grid_spacing),
                          sim.kinetic_energy(rotational=False))
            if n.average_start < t <= scene.average_end + 0.5 * dt_gas:
                parts.add(dt_gas)
                gas_avg.add(dt_gas)
            if loop.steps % every_snap == 0:
                snap = out / "snapshots" / f"{loop.steps // every_snap:04d}"
                if o.particles_vtk:
                    write_snapshot(snap / "particles.vtu", sim)
                if o.fields_xdmf:
                    write_fields_xdmf(snap, "gas", loop.gas.mesh, [loop.gas.u, loop.gas.p, loop.gas.eps], t)
            if loop.steps % every_ckpt == 0:
                checkpoint()
            bar.update(t, steps_done)
        bar.close(loop.gas.time, steps_done)
        checkpoint()
        wall = time.perf_counter() - t_wall0
    if sim.n + sim.removed != n_initial:
        raise RuntimeError(f"particle count: {sim.n} in the bed + {sim.removed} removed != {n_initial} at the start")
    fields = {**parts.fields(), **gas_avg.fields(scene.operating.outlet_pressure)}
    data = series.data
    ds = results.make_result(scene, "dem", data["time"], x_grid, z_grid,
                             {k: data[k] for k in ("pressure_drop", "bed_height", "particle_kinetic_energy")},
                             fields, resolved_toml(scene), attrs={"settled_bed": settled_from})
    cost.steps, cost.cells, cost.particles = steps_done, loop.n_cells, n_initial
    cost.simulated_s = steps_done * dt_gas
    gas_split = loop.gas.split()   # totals of this process's steps
    per_step = 1.0 / max(steps_done, 1)
    record = cost.record(
        scene=scene.name, model="dem", out=str(out), gas_dt_s=dt_gas, dem_dt_s=sim.dt, substeps=params.substeps,
        dem_steps=steps_done * params.substeps, last_cfl=cfl,
        coupled_particle_steps_per_s=n_initial * steps_done * params.substeps / wall if wall > 0 else None,
        setup_wall_s=round(cost.wall_s - wall, 3), loop_wall_s=round(wall, 3),
        loop_wall_s_per_simulated_s=wall / cost.simulated_s if cost.simulated_s > 0 else None,
        wall_split_s={k: round(v, 3) for k, v in loop.timing.items()},
        gas_split_ms_per_step={(k[:-2] if k.endswith("_s") else k):
                               round((1e3 if k.endswith("_s") else 1.0) * v * per_step, 3)
                               for k, v in gas_split.items()},
        void_fraction_range=list(eps_range), void_fraction_clip=params.void_fraction.clip_min,
        particles_in_bed=sim.n, particles_removed=sim.removed, unlocated_last_step=loop.unlocated,
        resumed=resuming, drag=params.drag, void_fraction=params.void_fraction.method, gas_model=params.gas.model)
    results.write_result(ds, out)
    results.write_cost(record, out)
    return _summary_lines(record, ds)
