"""`spoutbed run SCENE --model dem --out DIR`: CFD-DEM of a scene from its settled bed.

The time loop, cadences, checkpoint and resume, refusals, signals and the cost record are the run
driver's (studies.driver.loop); this module is the CFD-DEM's adapter to it (CfdDemRun):

1. the bed: ``--settled FILE`` (settled.npz of `spoutbed settle`), else DIR/settle/settled.npz,
   settled first when missing (studies.runs.dem_bed);
2. the gas mesh of the scene (studies.scene.meshing) and the coupled loop (coupling.cfd_dem_loop) with
   the scene's drag law, void fraction and interphase forces (studies.scene.coupling_params); the DEM
   runs at numerics.dt_dem, at most numerics.dt_gas / dt_dem sub-steps per gas step (one driver
   step): each gas step spans the most sub-steps that keep its CFL <= numerics.cfl
   (coupling.cfl_bound), and where even one sub-step exceeds it the run stops (exit 1) with one
   line naming numerics.cfl, the state before that step checkpointed;
3. per gas step: the time series (pressure drop, bed height, particle kinetic energy) and, inside
   the averaging window, the particle and gas fields on the grid shared with the TFM
   (studies.runs.particle_averages, studies.runs.gas_averages);
4. the checkpoint (particles, contact history, gas, averages and the driver's series: one file,
   dem.checkpoint); snapshots (particles VTU when outputs.particles_vtk, gas XDMF when
   outputs.fields_xdmf; the time series DIR/snapshots/particles.pvd and gas.xdmf, studies.driver.snapshots);
5. run.json: the driver's cost record plus the coupled particle-steps per second, the split of the
   loop's wall time (locate, void, gas, forces, dem) and the gas's own split per gas step
   (assembly, solve and Krylov iterations of its three systems; coupling.gas_vans.VansGas.split).

Every particle is accounted for: those leaving through the outlet are counted (run.json), and a
NaN or an escaped particle (dem.errors.DEMError) stops the run with the DEM's message and the last
checkpoint on disk kept (exit 1).
"""
from __future__ import annotations

import math
import os
import pathlib

import numpy as np

from ..driver.adapter import StepFailed
from ..driver.loop import drive
from ..errors import SceneError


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


def _relative(path, out):
    """``path`` relative to the run folder ``out`` (``settle/settled.npz`` for the bed it settled,
    ``../settle/settled.npz`` for a sweep's shared bed), so that the record finds the bed from the run
    whatever the working directory was; absolute when the two share no root."""
    path, out = pathlib.Path(path).resolve(), pathlib.Path(out).resolve()
    try:
        return os.path.relpath(path, out)
    except ValueError:
        return str(path)


def check_settled_bed(scene, state, path):
    """SceneError on --settled unless the bed is of this scene: its count (particles.count or the count
    the bed height gives), diameter and density (to 1e-9 relative), every particle inside the column's
    box; returns its content hash (bed_sha256), recorded with the run."""
    from ..scene.dem_params import parcel_diameter
    from .dem_bed import particle_count
    p, g = scene.particles, scene.geometry
    n = state.x.shape[0] + int(state.removed)
    expected = particle_count(scene)
    rule = None
    if n != expected:
        rule = f"holds {n} particles, the scene {expected}"
    elif not np.allclose(2.0 * state.radius, parcel_diameter(scene), rtol=1e-9, atol=0.0):
        rule = (f"has particles of {2e3 * state.radius.min():.4g}-{2e3 * state.radius.max():.4g} mm, the scene "
                f"{parcel_diameter(scene) * 1e3:g} mm")
    elif not np.allclose(state.mass / (4.0 / 3.0 * math.pi * state.radius ** 3), p.density, rtol=1e-9, atol=0.0):
        rule = f"has particles of another density than particles.density ({p.density:g} kg/m3)"
    else:
        half = 0.5 * (g.width if g.family == "slot" else g.column_diameter)
        x, y, z = state.x[:, 0], state.x[:, 1], state.x[:, 2]
        lateral = np.abs(x) <= half * (1 + 1e-9)
        lateral &= ((y >= -1e-9) & (y <= g.depth * (1 + 1e-9))) if g.family == "slot" else (np.hypot(x, y) <= half * (1 + 1e-9))
        if not np.all(lateral & (z <= g.height)):
            rule = "has particles outside this scene's column"
    if rule is not None:
        raise SceneError("--settled", f"must be a bed settled for this scene ({rule}); settle it with "
                         "`spoutbed settle` or leave --settled out", str(path))
    return bed_sha256(path)


def read_settled_bed(path):
    """The particle state of settled bed ``path``; SceneError on --settled when it is not one (another
    format, a truncated file, a checkpoint of the gas model)."""
    from dem.checkpoint import load_checkpoint
    try:
        return load_checkpoint(path)[0]
    except Exception as exc:      # a zip without the DEM's arrays, not a zip, truncated: all the same to the user
        raise SceneError("--settled", f"must be a settled bed (settled.npz of `spoutbed settle`); it cannot be read "
                         f"as one ({type(exc).__name__}: {exc})", str(path)) from None


def bed_sha256(path) -> str:
    """The content hash a run records of the bed it starts from: sha256 of the file, first 16 hex digits."""
    import hashlib
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()[:16]


def check_resumed_bed(settled, extra):
    """SceneError on --settled when a resumed run is given a bed other than the one it started from
    (its sha256 in the checkpoint's ``extra``): the checkpoint continues that bed, not this one."""
    if settled is None:
        return
    stored = str(extra.get("settled_bed_sha256", ""))
    if not pathlib.Path(settled).is_file() or bed_sha256(settled) != stored:
        raise SceneError("--settled", f"is not the bed the checkpointed run started from ({extra.get('settled_bed')}, "
                         f"sha256 {stored}); leave --settled out on --resume, or start a new run in another folder",
                         str(settled))


def dem_steps_to(until, t, dt_dem) -> int:
    """Whole DEM steps from ``t`` to ``until`` (at least 1; a remainder below 1e-6 of a step is
    round-off), so that the last gas step ends on ``until``."""
    return max(1, math.ceil((until - t) / dt_dem - 1e-6))


def cfl_refusal(exc) -> str:
    """The line of a run stopped by the CFL bound (coupling.cfl_bound.CflBoundExceeded)."""
    return (f"numerics.cfl: the gas CFL reached {exc.cfl:.3g}, above numerics.cfl = {exc.bound:g}, at t = "
            f"{exc.time:.6g} s even with the gas step cut to one DEM step (numerics.dt_dem = {exc.dt:g} s): raise "
            "numerics.cfl or lower numerics.dt_dem and run again")


def _summary_lines(record, ds):
    return [f"CFD-DEM {record['scene']}: {record['simulated_s']:.3g} s simulated in {record['wall_s']:.0f} s wall "
            f"({record['wall_s_per_simulated_s']:.0f} s per simulated s), {record['cells']} cells, "
            f"{record['particles']} particles, {record['coupled_particle_steps_per_s']:.3g} coupled particle-steps/s",
            f"particles: {record['particles_in_bed']} in the bed, {record['particles_removed']} left through the "
            f"outlet; final pressure drop {float(ds['pressure_drop'][-1]):.0f} Pa",
            f"wrote {record['out']}/result.nc and run.json"]


def _gas_snapshot_functions(gas, outlet_pressure):
    """The gas fields under the names the TFM's snapshots use: gas_velocity, pressure (gauge, +
    operating.outlet_pressure) and gas_fraction (the void fraction the gas sees)."""
    from dolfinx import fem
    out = []
    for source, name in ((gas.u, "gas_velocity"), (gas.p, "pressure"), (gas.eps, "gas_fraction")):
        f = fem.Function(source.function_space, name=name)
        f.x.array[:] = source.x.array
        if name == "pressure":
            f.x.array[:] += outlet_pressure
        out.append(f)
    return out


class CfdDemRun:
    """The CFD-DEM's adapter to the run driver (studies.driver.adapter.Adapter)."""
    model, label, rank = "dem", "CFD-DEM", 0
    series_names = ("pressure_drop", "bed_height", "particle_kinetic_energy")

    def __init__(self, scene, params, out, settled=None):
        self.scene, self.params, self.out, self.settled = scene, params, pathlib.Path(out), settled
        self.cells = 0

    @property
    def t(self):
        return self.loop.gas.time

    def peek(self, path):
        from dem.checkpoint import load_extra
        return {k[4:]: v for k, v in load_extra(path).items() if k.startswith("run.")}

    def build(self, restart, log):
        from coupling.cfd_dem_loop import CfdDem
        from dem.checkpoint import load_checkpoint, load_extra
        from dem.checkpoint import restart as restart_dem
        from meshes.build import build_mesh

        from ..outputs import results
        from .dem_bed import dem_config
        from .gas_averages import GasAverager
        from ..scene.meshing import geometry_of, mesh_spec_of
        from .particle_averages import ParticleAverager

        scene = self.scene
        if restart is not None:
            check_resumed_bed(self.settled, load_extra(restart))
        start = restart if restart is not None else _settled_bed(scene, self.out, self.settled, log)
        state = load_checkpoint(start)[0] if restart is not None else read_settled_bed(start)
        if restart is None:
            self.bed_hash = check_settled_bed(scene, state, start)
        bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
        from .dem_walls import particle_walls
        walls = particle_walls(scene, bundle if mesh_spec_of(scene).kind != "axisymmetric" else None)
        sim = self.sim = restart_dem(dem_config(scene, state.x.shape[0], walls=walls), start)   # one mesh per run
        if restart is None:   # the settled bed's clock restarts at 0 when the gas is switched on
            sim.time, sim.step_count = 0.0, 0
        loop = self.loop = CfdDem(bundle.mesh, bundle.facet_tags, self.params, sim)
        self.cells = loop.n_cells
        self.x_grid, self.z_grid = results.averaging_grid(scene)
        self.parts = ParticleAverager(self.x_grid, self.z_grid, scene.geometry.depth,
                                      wall_loads=sim.planes.shape[0] > 0)
        self.gas_avg = GasAverager(loop, self.x_grid, self.z_grid)
        self.inlet_p = _InletPressure(loop.gas, bundle.facet_tags)
        extra = load_extra(start) if restart is not None else {}
        self.n_initial = int(extra["n_initial"]) if restart is not None else sim.n
        self.settled_from = str(extra["settled_bed"]) if restart is not None else _relative(start, self.out)
        if restart is not None:
            self.bed_hash = str(extra.get("settled_bed_sha256", ""))
        if restart is not None:
            loop.load_state({k[2:]: v for k, v in extra.items() if k.startswith("g_")})
            self.parts.load({"acc": extra["pa_acc"], "weight": extra["pa_weight"]})
            self.gas_avg.load({"acc": extra["ga_acc"], "weight": extra["ga_weight"]})
        self.steps, self.cfl, self.max_cfl = 0, 0.0, 0.0
        self.substeps_range = (self.params.substeps, 0)   # fewest and most DEM sub-steps of a gas step
        self.eps_range = (1.0, 0.0)   # void fraction at the particles over the run (clipped, as the gas sees it)
        return {k[4:]: v for k, v in extra.items() if k.startswith("run.")}

    @property
    def particles(self):
        return self.n_initial

    def describe(self):
        p, sim = self.params, self.sim
        return (f"CFD-DEM {self.scene.name}: {self.loop.n_cells} cells, {sim.n} particles, gas dt up to "
                f"{p.substeps * sim.dt:g} s: up to {p.substeps} DEM sub-steps of {sim.dt:g} s, as many as keep the "
                f"gas CFL <= {p.cfl_max:g}, drag "
                f"{p.drag}, void fraction {p.void_fraction.method}, model {p.gas.model}")

    def step(self, until):
        from coupling.cfl_bound import CflBoundExceeded
        from dem.errors import DEMError
        try:
            self.cfl = self.loop.step(most=dem_steps_to(until, self.t, self.sim.dt))
            self.max_cfl = max(self.max_cfl, self.cfl)
        except DEMError as exc:
            raise StepFailed(str(exc), state_kept=False) from None
        except CflBoundExceeded as exc:
            raise StepFailed(cfl_refusal(exc), state_kept=True) from None
        except FloatingPointError as exc:   # the gas's solvers (coupling.gas_vans): the gas state is spoiled
            raise StepFailed(f"gas step at t = {self.t:.6g} s: {exc}", state_kept=False) from None
        self.steps += 1
        self.substeps_range = (min(self.substeps_range[0], self.loop.last_substeps),
                               max(self.substeps_range[1], self.loop.last_substeps))
        eps = self.loop.eps_p
        self.eps_range = (min(self.eps_range[0], float(eps.min(initial=1.0))),
                          max(self.eps_range[1], float(eps.max(initial=0.0))))
        return float(self.loop.gas.dt.value)

    def sample(self):
        from .particle_averages import bed_height
        sim, o = self.sim, self.scene.outputs
        loads = sim.plane_wall_loads() if self.parts.wall_loads else None
        self._alpha = self.parts.sample(sim.x, sim.v, 4.0 / 3.0 * math.pi * sim.radius ** 3, sim.mass, loads)
        return (self.inlet_p(), bed_height(self._alpha, self.z_grid, self.scene.particles.static_fraction,
                                           o.grid_spacing), sim.kinetic_energy(rotational=False))

    def accumulate(self, dt):
        self.parts.add(dt)
        self.gas_avg.add(dt)

    def snapshot(self, folder, t):
        from dem.snapshot import write_snapshot
        from meshes.export import write_fields_vtu, write_fields_xdmf
        o, gas = self.scene.outputs, self.loop.gas
        written = []
        if o.particles_vtk:
            written.append(write_snapshot(folder / "particles.vtu", self.sim))
        if o.fields_xdmf:
            functions = _gas_snapshot_functions(gas, self.scene.operating.outlet_pressure)
            written.append(write_fields_xdmf(folder, "gas", gas.mesh, functions, t))
            written.append(write_fields_vtu(folder / "gas.vtu", gas.mesh, functions))
        return written

    def save(self, path, run_arrays):
        from dem.checkpoint import save_checkpoint
        extra = {"n_initial": np.int64(self.n_initial), "settled_bed": np.asarray(self.settled_from),
                 "settled_bed_sha256": np.asarray(self.bed_hash),
                 **{"run." + k: v for k, v in run_arrays.items()},
                 **{"g_" + k: v for k, v in self.loop.state_arrays().items()},
                 "pa_acc": self.parts.acc, "pa_weight": np.float64(self.parts.weight),
                 "ga_acc": self.gas_avg.acc, "ga_weight": np.float64(self.gas_avg.weight)}
        save_checkpoint(path, self.sim, extra=extra)

    def sums(self):
        return {"pa_acc": self.parts.acc.copy(), "pa_weight": np.float64(self.parts.weight),
                "ga_acc": self.gas_avg.acc.copy(), "ga_weight": np.float64(self.gas_avg.weight)}

    def fields_of(self, sums):
        """The schema's fields on the averaging grid of running sums ``sums`` (as ``sums()``)."""
        if float(sums["pa_weight"]) <= 0.0:
            return {}
        return {**self.parts.fields_of(sums["pa_acc"], float(sums["pa_weight"])),
                **self.gas_avg.fields_of(sums["ga_acc"], float(sums["ga_weight"]),
                                         self.scene.operating.outlet_pressure)}

    def result(self, series, fields):
        from ..outputs import results
        from ..scene.scene_text import resolved_toml
        sim = self.sim
        if sim.n + sim.removed != self.n_initial:
            raise RuntimeError(f"particle count: {sim.n} in the bed + {sim.removed} removed != {self.n_initial} "
                               "at the start")
        return results.make_result(self.scene, "dem", series["t"], self.x_grid, self.z_grid,
                                   {k: series[k] for k in self.series_names}, fields, resolved_toml(self.scene),
                                   attrs={"settled_bed": self.settled_from, "settled_bed_sha256": self.bed_hash})

    def record(self, loop_wall_s):
        p, sim, loop = self.params, self.sim, self.loop
        steps, dt_gas, wall = self.steps, float(loop.gas.dt.value), loop_wall_s
        per_step = 1.0 / max(steps, 1)
        gas_split = loop.gas.split()   # totals of this process's steps
        dem_steps = loop.dem_substeps
        return dict(
            gas_dt_s=dt_gas, dem_dt_s=sim.dt, substeps=p.substeps, dem_steps=dem_steps, last_cfl=self.cfl,
            max_gas_cfl=self.max_cfl, cfl_bound=p.cfl_max, substeps_range=list(self.substeps_range),
            gas_steps_retaken=loop.gas_retakes,
            coupled_particle_steps_per_s=self.n_initial * dem_steps / wall if wall > 0 else None,
            wall_split_s={k: round(v, 3) for k, v in loop.timing.items()},
            gas_split_ms_per_step={(k[:-2] if k.endswith("_s") else k):
                                   round((1e3 if k.endswith("_s") else 1.0) * v * per_step, 3)
                                   for k, v in gas_split.items()},
            void_fraction_range=list(self.eps_range), void_fraction_clip=p.void_fraction.clip_min,
            particles_in_bed=sim.n, particles_removed=sim.removed, unlocated_last_step=loop.unlocated,
            drag=p.drag, void_fraction=p.void_fraction.method, gas_model=p.gas.model)

    def summary(self, record, ds):
        return _summary_lines(record, ds)


def run_scene(scene, out, resume=False, log=print, settled=None):
    """Run the scene through CFD-DEM into folder ``out``; returns summary lines."""
    from ..scene.coupling_params import coupling_params
    params = coupling_params(scene)
    return drive(scene, out, CfdDemRun(scene, params, out, settled), resume=resume, log=log)
