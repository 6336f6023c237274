"""Solids circulation rate and particle cycle times from DEM trajectories.

Seeds 001 (section 4.3, Table 4) and 002 (section 3, after Golshan et al. 2016) name these as what
only CFD-DEM gives: the solids circulation rate (how much solid the spout lifts per second) and the
cycle time (how long a particle takes to go up the spout, fall through the fountain, come down the
annulus and re-enter the spout at the base).

Input: `times` (n_t,) in s; `ids` (n_p,) or (n_t, n_p), particle identifiers per frame (frames may list
particles in any order: they are re-ordered by id); `positions` (n_t, n_p, d) in m with d = 2 (x, z)
or 3 (x, y, z): x horizontal from the axis, z the height above the inlet plane (studies/outputs/results.py),
y the depth. The spout is |x| < r_s (slot) or sqrt(x^2 + y^2) < r_s (``radial=True``, conical beds),
with r_s (m) a number or a function of z (the spout widens up the bed, seed 001 section 4.1), e.g.
from studies.analysis.profiles.spout_boundary.
"""
import math
from dataclasses import dataclass

import numpy as np


def aligned(times, ids, positions, radial=False):
    """(t (n_t,), h (n_t, n_p), z (n_t, n_p)) with particles in one order in every frame; h is the
    horizontal coordinate: x, or sqrt(x^2 + y^2) when `radial`."""
    t = np.asarray(times, float)
    pos = np.asarray(positions, float)
    if pos.ndim != 3 or pos.shape[0] != t.size or pos.shape[2] not in (2, 3):
        raise ValueError(f"positions must be (n_t={t.size}, n_p, 2 or 3), got {pos.shape}")
    if np.any(np.diff(t) <= 0):
        raise ValueError("times must increase")
    ids = np.asarray(ids)
    if ids.ndim == 2:
        order = np.argsort(ids, axis=1, kind="stable")
        pos = np.take_along_axis(pos, order[:, :, None], axis=1)
        if not np.all(np.take_along_axis(ids, order, axis=1) == np.sort(ids[0])):
            raise ValueError("every frame must hold the same particle ids")
    h = np.hypot(pos[..., 0], pos[..., 1]) if radial and pos.shape[2] == 3 else pos[..., 0]
    return t, h, pos[..., -1]


def _radius(spout_radius, z):
    return spout_radius(z) if callable(spout_radius) else np.full_like(z, float(spout_radius))


@dataclass(frozen=True)
class Circulation:
    """Plane crossings per second (1/s) and the circulation rate (kg/s) through the plane z = plane_z."""
    plane_z: float             # m
    duration: float            # s, t[-1] - t[0]
    down_annulus: int          # downward crossings outside the spout
    up_spout: int              # upward crossings inside the spout
    down_annulus_per_s: float  # 1/s
    up_spout_per_s: float      # 1/s
    mass_rate: float           # kg/s, particle_mass * down_annulus_per_s (NaN without a mass)

    units = {"plane_z": "m", "duration": "s", "down_annulus_per_s": "1/s", "up_spout_per_s": "1/s",
             "mass_rate": "kg/s"}


def crossings(t, h, z, plane_z):
    """Crossings of the plane z = plane_z between successive frames: (time (s), h (m) at the
    crossing, +1 upward / -1 downward), time and h interpolated linearly between the two frames:
    s = (plane_z - z_k) / (z_{k+1} - z_k), t_c = t_k + s (t_{k+1} - t_k), h_c = h_k + s (h_{k+1} - h_k)."""
    z0, z1 = z[:-1], z[1:]
    up = (z0 < plane_z) & (z1 >= plane_z)
    down = (z0 > plane_z) & (z1 <= plane_z)
    k, p = np.nonzero(up | down)
    s = (plane_z - z0[k, p]) / (z1[k, p] - z0[k, p])
    tc = t[k] + s * (t[k + 1] - t[k])
    hc = h[k, p] + s * (h[k + 1, p] - h[k, p])
    return tc, hc, np.where(up[k, p], 1, -1)


def circulation_rate(times, ids, positions, plane_z, spout_radius, particle_mass=None, radial=False):
    """Solids circulation through a horizontal plane: W_s = m_p N_down / T (kg/s), N_down the downward
    crossings of z = plane_z in the annulus (|h| >= r_s) during T = t_end - t_start; the upward
    spout crossings N_up / T are reported beside it (in a steady bed the two balance)."""
    t, h, z = aligned(times, ids, positions, radial)
    tc, hc, direction = crossings(t, h, z, plane_z)
    in_spout = np.abs(hc) < _radius(spout_radius, np.full_like(hc, plane_z))
    n_down = int(np.sum((direction < 0) & ~in_spout))
    n_up = int(np.sum((direction > 0) & in_spout))
    duration = float(t[-1] - t[0])
    mass = math.nan if particle_mass is None else float(particle_mass) * n_down / duration
    return Circulation(float(plane_z), duration, n_down, n_up, n_down / duration, n_up / duration, mass)


@dataclass(frozen=True)
class CycleTimes:
    """Times between successive entries of a particle into the spout at the base (s)."""
    values: np.ndarray          # s, every completed cycle of every particle
    particles: int              # particles that completed at least one cycle
    mean: float                 # s
    std: float                  # s (sample standard deviation, NaN below two cycles)

    units = {"values": "s", "mean": "s", "std": "s"}


def cycle_times(times, ids, positions, spout_radius, base_z, top_z, radial=False) -> CycleTimes:
    """Cycle time t_c = t_(j+1) - t_j between successive counted entries of a particle into the spout
    base (|h| < r_s and z < base_z, having been outside it in the previous frame), entries timed at
    the frame where the particle is first inside. An entry is counted only if the particle has risen
    to z >= top_z since the previous counted entry (it has been up the spout and back down the
    annulus), so jitter across the spout edge at the base is not a cycle. Resolution: one frame."""
    t, h, z = aligned(times, ids, positions, radial)
    inside = (np.abs(h) < _radius(spout_radius, z)) & (z < base_z)
    n_p = h.shape[1]
    last = np.full(n_p, np.nan)          # time of the last counted entry
    armed = np.ones(n_p, bool)           # risen to top_z since then (or never counted yet)
    cycles = [[] for _ in range(n_p)]
    for k in range(1, t.size):
        armed |= z[k] >= top_z
        entry = inside[k] & ~inside[k - 1] & armed
        for p in np.nonzero(entry)[0]:
            if np.isfinite(last[p]):
                cycles[p].append(t[k] - last[p])
            last[p] = t[k]
        armed &= ~entry
    values = np.array([c for per in cycles for c in per], float)
    std = float(np.std(values, ddof=1)) if values.size > 1 else math.nan
    return CycleTimes(values, sum(1 for per in cycles if per),
                      float(values.mean()) if values.size else math.nan, std)
