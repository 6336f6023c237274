"""Insert and settle a scene's DEM bed: random non-overlapping insertion inside the column, settling
under gravity until the kinetic energy per particle falls below a threshold, then the bed height
and packing fraction. The settled state is a checkpoint that CFD-DEM runs start from.
"""
import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from dem.checkpoint import restart, save_checkpoint
from dem.engine import Simulation
from dem.insertion import insert_random
from dem.params import DEMConfig
from dem.settle import bed_height, packing_fraction, settle
from dem.snapshot import write_snapshot

from . import atomic
from .errors import SceneError
from .dem_params import dem_laws, time_step_info
from .dem_walls import particle_walls
from .derived import bed_height_for, derived_quantities
from .meshing import geometry_of

INSERT_FRACTION = 0.22   # mean solids fraction of the random insertion region (random addition jams near 0.38)
KE_SETTLED = 5e-12       # J per particle: v_rms about 1 mm/s for a 2 mm glass bead


@dataclass(frozen=True)
class SettledBed:
    particles: int
    steps: int
    simulated_s: float
    wall_s: float
    settled: bool
    ke_per_particle: float
    bed_height: float
    packing_fraction: float
    packing_window: tuple

    def report(self) -> dict:
        rec = asdict(self)
        rec["units"] = {"simulated_s": "s", "wall_s": "s", "ke_per_particle": "J", "bed_height": "m",
                        "packing_window": "m"}
        return rec


def particle_count(scene) -> int:
    return int(next(d.value for d in derived_quantities(scene) if d.label == "particles"))


def dem_config(scene, n, walls=None, dt=None):
    """The DEM configuration of the scene's particles (monodisperse) and effects; dt defaults to
    numerics.dt_dem."""
    laws = dem_laws(scene)
    if dt is not None:
        laws["dt"] = dt
    return DEMConfig(radii=np.full(n, 0.5 * scene.particles.diameter), density=scene.particles.density,
                     walls=walls if walls is not None else particle_walls(scene), **laws)


def settling_step(scene):
    """Settling only prepares a state at rest, so it runs at 90 % of the largest step the DEM accepts
    (dem.timestep) rather than at numerics.dt_dem when that is smaller."""
    info = time_step_info(scene)
    return max(scene.numerics.dt_dem, 0.9 * info.max_fraction * info.critical)


def _inside(scene, r):
    """Mask of candidate points at least one radius inside the column (slot: |x| test; cone: radius)."""
    geo, g = geometry_of(scene), scene.geometry
    # width_at/diameter_at take arrays (one call per batch of candidates, not one per point)
    if g.family == "slot":
        return lambda p: np.abs(p[:, 0]) <= 0.5 * np.asarray(geo.width_at(p[:, 2])) - r
    return lambda p: np.hypot(p[:, 0], p[:, 1]) <= 0.5 * np.asarray(geo.diameter_at(p[:, 2])) - r


def insert(scene, cfg, seed=0):
    """Random non-overlapping positions filling the column from just above the inlet plane."""
    r = 0.5 * scene.particles.diameter
    g = scene.geometry
    z_top = min(bed_height_for(scene, cfg.n, INSERT_FRACTION) + 2 * r, g.height - 2 * r)
    half = 0.5 * (g.width if g.family == "slot" else g.column_diameter)
    lo = (-half, 0.0 if g.family == "slot" else -half, r)
    hi = (half, g.depth if g.family == "slot" else half, z_top)
    try:
        return insert_random(cfg.radii, lo, hi, walls=cfg.walls, inside=_inside(scene, r), seed=seed, gap=0.1 * r)
    except ValueError as exc:  # the bed does not fit below the column top at the insertion fraction
        raise SceneError("particles.count", f"cannot be inserted in the column: {exc}") from None


def cross_section_fn(scene):
    from .derived import cross_section
    return lambda z: cross_section(scene, np.maximum(z, 0.0))


def measure(scene, sim):
    """Bed height (mean of the highest sphere tops over bins of 2 d_p) and the bulk packing fraction
    between 2 d_p above the inlet plane and 3 d_p below the surface (the loose top layer left out)."""
    d = scene.particles.diameter
    h = bed_height(sim.x, sim.radius, 2 * d)
    window = (2 * d, h - 3 * d)
    return h, packing_fraction(sim.x, sim.radius, window[0], window[1], cross_section_fn(scene)), window


def settle_scene(scene, out_dir, seed=0, max_steps=400_000, log=print, resume=False):
    """Insert (or resume from out_dir/checkpoint.npz), settle, measure; write settled.npz,
    particles.vtu and settle.json into out_dir. Returns SettledBed."""
    from .progress import Progress
    cfg = dem_config(scene, particle_count(scene), dt=settling_step(scene))
    ckpt = out_dir / "checkpoint.npz"
    t0 = time.perf_counter()
    if resume and ckpt.exists():
        sim = restart(cfg, ckpt)
        log(f"resumed from {ckpt} at step {sim.step_count}")
    else:
        sim = Simulation(cfg, insert(scene, cfg, seed))
        log(f"inserted {sim.n} particles in {time.perf_counter() - t0:.1f} s; {sim.timestep.describe()}")
    bar = Progress(math.log10(1e-2 / KE_SETTLED), label="settling", unit="decades of KE")

    def show(s, steps, ke):
        bar.update(max(0.0, math.log10(1e-2 / max(ke, 1e-30))), s.step_count)
    steps, ok, ke = settle(sim, KE_SETTLED, chunk=1000, max_steps=max_steps, checkpoint_path=ckpt, progress=show)
    bar.close(max(0.0, math.log10(1e-2 / max(ke, 1e-30))), sim.step_count)
    h, phi, window = measure(scene, sim)
    bed = SettledBed(sim.n, sim.step_count, sim.time, time.perf_counter() - t0, ok, ke, h, phi, window)
    save_checkpoint(out_dir / "settled.npz", sim)
    write_snapshot(out_dir / "particles.vtu", sim)
    atomic.write_json(out_dir / "settle.json", {"scene": scene.name, **bed.report()})
    return bed
