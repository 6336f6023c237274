"""Settle a bed under gravity and measure it: bed height and bulk packing fraction.

Settling runs in chunks until the mean translational kinetic energy per particle falls below a
threshold (default 5e-12 J, i.e. v_rms about 1 mm/s for 2 mm glass - the criterion of
peers/liggghts_bed.sh), with an optional checkpoint after every chunk.

Packing fraction is measured in the bulk: a horizontal slab that excludes the bottom (the floor or
V-base apex, where the wall orders the first layers) and a top layer of ``top_layer`` diameters below
the free surface (the surface is rough and half-filled, so including it would bias the figure low).
The solid volume is the exact volume of each sphere inside the slab (spherical caps), divided by
the slab volume, integral of the cross-section area A(z) (width x depth of the column at z).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from meshes.profile import TaperedProfile, taper_height
from dem.checkpoint import save_checkpoint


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


def sphere_slab_volume(z, r, a, b) -> np.ndarray:
    """Volume (m3) of spheres (centres z, radii r) inside the slab a <= z <= b:
    integral of pi (r^2 - u^2) du over the overlap of [a - z, b - z] with [-r, r]."""
    z, r = np.asarray(z, float), np.asarray(r, float)
    u0 = np.clip(a - z, -r, r)
    u1 = np.clip(b - z, -r, r)

    def prim(u):
        return math.pi * (r * r * u - u ** 3 / 3.0)
    return np.maximum(prim(u1) - prim(u0), 0.0)


def bed_height(x, radius, bin_width: float, axis: int = 0) -> float:
    """Mean over horizontal bins (bin_width along axis) of the highest sphere top z + r (m)."""
    x = np.asarray(x, float)
    top = x[:, 2] + radius
    h = x[:, axis]
    bins = np.floor((h - h.min()) / bin_width).astype(np.int64)
    best = np.full(bins.max() + 1, -np.inf)
    np.maximum.at(best, bins, top)
    return float(best[np.isfinite(best)].mean())


def packing_fraction(x, radius, z_lo: float, z_hi: float, cross_section: Callable) -> float:
    """Solid fraction in the slab z_lo..z_hi: sum of sphere-slab volumes / integral A(z) dz,
    A(z) the column cross-section (m2) at height z (vectorised callable)."""
    if z_hi <= z_lo:
        raise ValueError(f"packing_fraction: empty slab {z_lo}..{z_hi} (bed too shallow?)")
    solid = sphere_slab_volume(np.asarray(x)[:, 2], radius, z_lo, z_hi).sum()
    zz = np.linspace(z_lo, z_hi, 401)
    area = np.asarray(cross_section(zz), float)
    volume = float(np.sum(0.5 * (area[1:] + area[:-1]) * np.diff(zz)))
    return float(solid / volume)


def settle(sim, ke_per_particle: float = 5e-12, chunk: int = 1000, max_steps: int = 200_000,
           checkpoint_path=None, progress: Optional[Callable] = None) -> tuple:
    """Run sim in chunks until mean translational KE per particle < ke_per_particle (J).
    Returns (steps, settled, ke_per_particle_final)."""
    steps = 0
    ke = sim.kinetic_energy(rotational=False) / max(sim.n, 1)
    while steps < max_steps:
        sim.run(chunk)
        steps += chunk
        ke = sim.kinetic_energy(rotational=False) / max(sim.n, 1)
        if checkpoint_path is not None:
            save_checkpoint(checkpoint_path, sim)
        if progress is not None:
            progress(sim, steps, ke)
        if ke < ke_per_particle:
            return steps, True, ke
    return steps, False, ke


# ----------------------------------------------------------------------------- zhao2008-slot stand-in
def slot_vbase_outline(width=0.152, inlet_width=0.009, included_angle_deg=60.0, height=0.30):
    """Closed 2D outline (x, z) of a slot bed with a V base, as (points, segments): left wall, left V
    side, the inlet across the bottom (segment 2), right V side, right wall, and the open top (last
    segment, the outlet). Returns (points, segments, V height).
    A stand-in for meshes.boundary_facets when dem runs alone (verification); x centred on 0."""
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
    from dem.engine import Simulation
    from dem.insertion import insert_random
    from dem.params import CoulombFriction, DEMConfig, FrictionDSHF, LinearSpringDashpot
    from dem.walls import extrude_segments, make_walls, plane, polygon_contains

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
