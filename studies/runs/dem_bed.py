"""Insert and settle a scene's DEM bed: random non-overlapping insertion inside the column, settling
under gravity until the kinetic energy per particle falls below a threshold, then the bed height
and packing fraction. The settled state is a checkpoint that CFD-DEM runs start from.

Also the zhao2008-slot bed without a scene (settle_slot_bed, slot_vbase_outline): the bed of the
slow verification case dem.packing_fraction (studies/runs/verify_dem.py).
"""
import math
import pathlib
import time
from dataclasses import asdict, dataclass, fields

import numpy as np

from dem.checkpoint import restart, save_checkpoint
from dem.engine import Simulation
from dem.errors import DEMError
from dem.insertion import insert_random
from dem.params import CoulombFriction, DEMConfig, FrictionDSHF, LinearSpringDashpot
from dem.settle import bed_height, packing_fraction, settle
from dem.snapshot import write_snapshot
from dem.walls import extrude_segments, make_walls, plane, polygon_contains
from meshes.profile import TaperedProfile, taper_height

from ..driver.folder import CHECKPOINT, remove_stale_temporaries
from ..driver.progress import Progress
from ..driver.signals import deferred_stop
from ..outputs import atomic
from ..errors import RunFailed, SceneError
from ..scene.dem_params import coarse_graining, dem_laws, parcel_diameter, time_step_info
from ..scene.effects import for_model
from dem.coarse_graining import parcel_count
from .dem_walls import particle_walls
from .settle_checkpoints import BED, REPORT, Checkpoints, kept_report, wall_before
from ..scene.derived import bed_height_for, derived_quantities
from ..scene.meshing import geometry_of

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
    part_wall_s: float = math.nan       # of this part when resumed (wall_s: the whole settling's)
    resumed_from_step: int = 0
    kept: bool = False                  # a finished bed found in the folder and kept

    def report(self) -> dict:
        rec = asdict(self)
        rec.pop("kept")
        rec["units"] = {"simulated_s": "s", "wall_s": "s", "part_wall_s": "s", "ke_per_particle": "J",
                        "bed_height": "m", "packing_window": "m"}
        return rec


def particle_count(scene) -> int:
    """The DEM's bodies: the scene's particles, or round(N/s^3) parcels under coarse-graining
    (dem.coarse_graining.parcel_count)."""
    n = int(next(d.value for d in derived_quantities(scene) if d.label == "particles"))
    grain = coarse_graining(for_model(scene.effects, "dem"))
    return n if grain is None else parcel_count(n, grain.factor)


def dem_config(scene, n, walls=None, dt=None):
    """The DEM configuration of the scene's particles (monodisperse) and effects; dt defaults to
    numerics.dt_dem."""
    laws = dem_laws(scene)
    if dt is not None:
        laws["dt"] = dt
    return DEMConfig(radii=np.full(n, 0.5 * parcel_diameter(scene)), density=scene.particles.density,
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


def insertion_top(scene, cfg):
    """Top of the insertion region: the height that holds the bodies' volume at INSERT_FRACTION
    (parcels: the volume of the particles they stand for, so the same bed height), plus a diameter."""
    r = float(cfg.radii[0])
    same_volume = cfg.n * (2.0 * r / scene.particles.diameter) ** 3     # in particles of the scene's diameter
    return min(bed_height_for(scene, same_volume, INSERT_FRACTION) + 2 * r, scene.geometry.height - 2 * r)


def insert(scene, cfg, seed=0):
    """Random non-overlapping positions filling the column from just above the inlet plane up to
    insertion_top."""
    r = float(cfg.radii[0])
    g = scene.geometry
    z_top = insertion_top(scene, cfg)
    half = 0.5 * (g.width if g.family == "slot" else g.column_diameter)
    lo = (-half, 0.0 if g.family == "slot" else -half, r)
    hi = (half, g.depth if g.family == "slot" else half, z_top)
    try:
        return insert_random(cfg.radii, lo, hi, walls=cfg.walls, inside=_inside(scene, r), seed=seed, gap=0.1 * r)
    except ValueError as exc:  # the bed does not fit below the column top at the insertion fraction
        raise SceneError("particles.count", f"cannot be inserted in the column: {exc}") from None


def cross_section_fn(scene):
    from ..scene.derived import cross_section
    return lambda z: cross_section(scene, np.maximum(z, 0.0))


def measure(scene, sim):
    """Bed height (mean of the highest sphere tops over bins of 2 d_p) and the bulk packing fraction
    between 2 d_p above the inlet plane and 3 d_p below the surface (the loose top layer left out)."""
    d = parcel_diameter(scene)
    h = bed_height(sim.x, sim.radius, 2 * d)
    window = (2 * d, h - 3 * d)
    return h, packing_fraction(sim.x, sim.radius, window[0], window[1], cross_section_fn(scene)), window


def _decades(ke):
    """Decades the kinetic energy per particle (J) lies below 1e-2 J: the settling bar's progress."""
    return max(0.0, math.log10(1e-2 / max(ke, 1e-30)))


def settle_scene(scene, out_dir, seed=0, max_steps=400_000, log=print, resume=False):
    """Insert (or resume from out_dir/checkpoint.npz), settle, measure; write settled.npz,
    particles.vtu and settle.json into out_dir, then remove the checkpoint. Returns SettledBed.
    Checkpoints, SIGINT/SIGTERM and which folder may be used: studies.runs.settle_checkpoints (a
    finished bed kept on ``resume`` is returned with ``kept`` set). A resumed settling takes the
    steps an uninterrupted one takes (dem.settle tests at the same steps), so its bed is the same."""
    out_dir = pathlib.Path(out_dir)
    record = kept_report(scene, out_dir, seed, resume)
    if record is not None:
        log(f"{out_dir / BED} is the settled bed of this scene and seed: kept as it is")
        return SettledBed(**{f.name: record[f.name] for f in fields(SettledBed) if f.name in record}, kept=True)
    if out_dir.exists() and remove_stale_temporaries(out_dir):
        log(f"removed the temporary files of an interrupted write in {out_dir}")
    cfg = dem_config(scene, particle_count(scene), dt=settling_step(scene))
    ckpt = out_dir / CHECKPOINT
    t0 = time.perf_counter()
    if resume and ckpt.exists():
        sim, before = restart(cfg, ckpt), wall_before(ckpt)
        log(f"resumed from {ckpt} at step {sim.step_count}")
    else:
        sim, before = Simulation(cfg, insert(scene, cfg, seed)), 0.0
        log(f"inserted {sim.n} particles in {time.perf_counter() - t0:.1f} s; {sim.timestep.describe()}")
    from_step = sim.step_count
    bar = Progress(_decades(KE_SETTLED), label="settling", unit="decades of KE")
    done = [0.0]       # decades of KE so far, shown by the bar

    def show(s, steps, ke):
        done[0] = _decades(ke)
        bar.update(done[0], s.step_count)
    with deferred_stop() as stop:
        kept = Checkpoints(scene, ckpt, sim, seed, stop, wall_before=before, t0=t0,
                           before_line=lambda s: bar.close(done[0], s.step_count))
        try:
            steps, ok, ke = settle(sim, KE_SETTLED, chunk=1000, max_steps=max_steps, progress=show, between=kept)
        except DEMError as exc:     # a NaN or an escaped particle: the state is spoiled, nothing more is saved
            bar.close(done[0], sim.step_count)
            raise RunFailed(f"settling {out_dir}: {exc} ({kept.kept()}; no bed was written)") from None
        kept.stop_if_signalled(sim)     # a signal in the last steps
    bar.close(_decades(ke), sim.step_count)
    h, phi, window = measure(scene, sim)
    part = time.perf_counter() - t0
    bed = SettledBed(sim.n, sim.step_count, sim.time, kept.wall_s(), ok, ke, h, phi, window, part, from_step)
    save_checkpoint(out_dir / BED, sim)
    write_snapshot(out_dir / "particles.vtu", sim)
    atomic.write_json(out_dir / REPORT, {"scene": scene.name, "seed": seed, "bed_fingerprint": kept.fingerprint,
                                         **bed.report()})
    ckpt.unlink(missing_ok=True)
    return bed


# ----------------------------------------------------------------------------- zhao2008-slot stand-in
# The V-base bed of Zhao et al. (2008) built from literals, without a scene: the bed of the
# dem.packing_fraction verification case (studies/runs/verify_dem.py). Moved from dem/settle.py (a zhao2008
# bed is no part of the engine).
@dataclass(frozen=True)
class SettleResult:
    """steps taken, simulated time (s), wall time (s), final KE per particle (J), settled flag,
    bed height (m), packing fraction (-) in z_range (m), particle count."""
    steps: int
    time: float
    wall_time: float
    ke_per_particle: float
    settled: bool
    bed_height: float
    packing_fraction: float
    z_range: tuple
    n: int


def slot_vbase_outline(width=0.152, inlet_width=0.009, included_angle_deg=60.0, height=0.30):
    """Closed 2D outline (x, z) of a slot bed with a V base, as (points, segments): left wall, left V
    side, the inlet across the bottom (segment 2), right V side, right wall, and the open top (last
    segment, the outlet). Returns (points, segments, V height).
    A stand-in for meshes.boundary_facets when the DEM runs without a scene (verification); x centred on 0."""
    half, ih = width / 2, inlet_width / 2
    hv = _profile(width, inlet_width, included_angle_deg, height).taper_height
    pts = np.array([[-half, height], [-half, hv], [-ih, 0.0], [ih, 0.0], [half, hv], [half, height]])
    segs = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 0]])
    return pts, segs, hv


def settle_slot_bed(n=15950, diameter=2.03e-3, density=2380.0, stiffness=1000.0, restitution=0.9,
                    friction="dshf", mu=0.3, dt=None, depth=0.015, width=0.152, inlet_width=0.009,
                    included_angle_deg=60.0, ke_per_particle=5e-12, seed=1, max_steps=60_000,
                    top_layer=3.0, bottom_skip=0.02, checkpoint_path=None) -> SettleResult:
    """Insert and settle the zhao2008-slot bed (Zhao et al. 2008; seed 001 DEM: linear K = 1000 N/m,
    eta = 0.9, friction-dshf) in the V-base column: front/back planes, V sides and verticals as
    extruded segments, a wall across the inlet. Bulk packing between z = bottom_skip and
    (bed height - top_layer d)."""
    r = 0.5 * diameter
    height = 0.45
    pts, segs, hv = slot_vbase_outline(width, inlet_width, included_angle_deg, height)
    tris = extrude_segments(pts, segs[:-1], (0.0, depth))      # the top stays open
    planes = np.array([plane((0, 0, 0), (0, 1, 0)), plane((0, depth, 0), (0, -1, 0))])
    walls = make_walls(planes, tris, outlet_height=None, domain_min=(-width, -0.01, -0.05),
                       domain_max=(width, depth + 0.01, height + 0.1))
    law = LinearSpringDashpot(stiffness=stiffness, restitution=restitution)
    fr = FrictionDSHF() if friction == "dshf" else CoulombFriction(mu) if friction == "coulomb" else None
    radii = np.full(n, r)
    m = density * 4 / 3 * math.pi * r ** 3
    t_c = law.collision_time(m / 2)
    dt = 0.19 * t_c if dt is None else dt
    cfg = DEMConfig(radii=radii, density=density, contact=law, dt=dt, friction=fr, walls=walls)
    # insertion: above z = 0.01 inside the outline, 22 % solids on average (RSA near walls jams early)
    vol = n * 4 / 3 * math.pi * r ** 3 / 0.22
    area_needed = vol / depth
    geo = _profile(width, inlet_width, included_angle_deg, 2.0)
    z_top = _height_for_area(area_needed, geo, z0=0.01)

    def inside(p):
        return polygon_contains(pts, segs, p[:, [0, 2]])
    x = insert_random(radii, (-width / 2, 0.0, 0.01), (width / 2, depth, z_top), walls=walls, inside=inside,
                      seed=seed, gap=0.1 * r)
    sim = Simulation(cfg, x)
    t0 = time.perf_counter()
    steps, ok, ke = settle(sim, ke_per_particle, chunk=1000, max_steps=max_steps, checkpoint_path=checkpoint_path)
    wall = time.perf_counter() - t0
    h = bed_height(sim.x, sim.radius, 2 * diameter)
    z_lo, z_hi = bottom_skip, h - top_layer * diameter

    def area(z):
        return depth * 2.0 * geo.half_width_at(z)
    phi = packing_fraction(sim.x, sim.radius, z_lo, z_hi, area)
    return SettleResult(steps, sim.time, wall, ke, ok, h, phi, (z_lo, z_hi), sim.n)


def _profile(width, inlet_width, included_angle_deg, height):
    """The V-base column's right half outline: meshes.profile, the one definition of its widths that
    meshes.SlotGeometry uses too."""
    return TaperedProfile(width / 2, inlet_width / 2, taper_height(width / 2, inlet_width / 2, included_angle_deg),
                          height, 0.0)


def _height_for_area(area, geo, z0):
    """Top z such that the column's section area between z0 and it equals area."""
    zz = np.linspace(z0, geo.height, 20001)
    w = 2.0 * geo.half_width_at(zz)
    cum = np.concatenate([[0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(zz))])
    return float(np.interp(area, cum, zz))
