"""Settle a bed under gravity and measure it: bed height and bulk packing fraction.

Settling runs in chunks until the mean translational kinetic energy per particle falls below a
threshold (default 5e-12 J, i.e. v_rms about 1 mm/s for 2 mm glass - the criterion of
peers/liggghts_bed.sh), with an optional checkpoint after every chunk and a hook between steps
(a caller's checkpoints by simulated time, its stop on a signal).

Packing fraction is measured in the bulk: a horizontal slab that excludes the bottom (the floor or
V-base apex, where the wall orders the first layers) and a top layer of ``top_layer`` diameters below
the free surface (the surface is rough and half-filled, so including it would bias the figure low).
The solid volume is the exact volume of each sphere inside the slab (spherical caps), divided by
the slab volume, integral of the cross-section area A(z) (width x depth of the column at z).
"""
from __future__ import annotations

import math
import time
from typing import Callable, Optional

import numpy as np

from dem.checkpoint import save_checkpoint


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
           checkpoint_path=None, progress: Optional[Callable] = None, between: Optional[Callable] = None,
           poll: int = 100) -> tuple:
    """Run sim until the mean translational KE per particle < ke_per_particle (J), tested at every
    multiple of ``chunk`` of sim's own step count, and up to step max_steps of that count: a settle
    resumed from a checkpoint tests at the steps an uninterrupted one does and stops at the same
    one (a checkpoint at a test step that had passed stops at once).
    After each test: a checkpoint to ``checkpoint_path``, then ``progress(sim, steps, ke)``.
    ``between(sim)``: called every ``poll`` steps that do not end the settle, e.g. to checkpoint by
    simulated time or to stop on a signal (it may raise).
    Returns (steps taken by this call, settled, final KE per particle)."""
    steps = 0
    ke = sim.kinetic_energy(rotational=False) / max(sim.n, 1)
    if sim.step_count > 0 and sim.step_count % chunk == 0 and ke < ke_per_particle:
        return steps, True, ke
    while sim.step_count < max_steps:
        n = min(chunk - sim.step_count % chunk, max_steps - sim.step_count)
        if between is not None:
            n = min(n, poll)
        sim.run(n)
        steps += n
        if sim.step_count % chunk == 0 or sim.step_count >= max_steps:
            ke = sim.kinetic_energy(rotational=False) / max(sim.n, 1)
            if checkpoint_path is not None:
                save_checkpoint(checkpoint_path, sim)
            if progress is not None:
                progress(sim, steps, ke)
            if ke < ke_per_particle:
                return steps, True, ke
        if between is not None:
            between(sim)
    return steps, False, ke
