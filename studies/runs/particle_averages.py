"""Particles onto the averaging grid shared with the TFM (studies.outputs.results.averaging_grid).

Each grid cell (spacing h in x and z, the full depth D of the pseudo-2D bed) is a bin. Per
sample (one per gas step) the particles are binned by centre:

    alpha_s(bin) = sum V_p / (h^2 D)                             solids fraction
    u_s(bin)     = sum m_p v_p / sum m_p                          mass-weighted velocity
    Theta(bin)   = 1/3 [sum m_p |v_p|^2 / sum m_p - |u_s(bin)|^2]  granular temperature

With plane front and back walls (a pseudo-2D slot) each sample also bins the load of those walls on
the particles (dem.engine.Simulation.plane_wall_loads), per wall and unit area of it:

    tau_z(bin)   = sum F_z,walls / (2 h^2)         vertical shear of each wall on the solids (Pa)
    sigma_n(bin) = sum |F_n,walls| / (2 h^2)       normal stress on each wall (Pa)

the depth-averaged wall load the TFM's front/back closure (tfm.front_back_walls) stands for.

Theta is the kinetic granular temperature of kinetic theory, 1/3 <|C|^2> with C = v - u_s the
peculiar velocity (Gidaspow 1994, Eq. 8.6), taken over the particles in a bin at one instant, so
that it measures the fluctuation about the local mean, not the unsteadiness of the mean flow;
bins holding fewer than ``min_particles`` are left out of the Theta average. Time averages
over the window weight each sample by its step; the velocities and Theta by mass as well
(Favre averages, as the TFM's phase-weighted fields).
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _bin_index(x, z, x0, z0, h, nx, nz):
    i = int(np.floor((x - x0) / h))
    k = int(np.floor((z - z0) / h))
    if i < 0 or i >= nx or k < 0 or k >= nz:
        return -1
    return k * nx + i


@njit(cache=True)
def bin_sums(x, v, volume, mass, x0, z0, h, nx, nz, out):
    """out (nz*nx, 7): per bin sum V, sum m, sum m v_x, m v_y, m v_z, sum m |v|^2, count."""
    out[:] = 0.0
    for p in range(x.shape[0]):
        b = _bin_index(x[p, 0], x[p, 2], x0, z0, h, nx, nz)
        if b < 0:
            continue
        m = mass[p]
        out[b, 0] += volume[p]
        out[b, 1] += m
        out[b, 2] += m * v[p, 0]
        out[b, 3] += m * v[p, 1]
        out[b, 4] += m * v[p, 2]
        out[b, 5] += m * (v[p, 0] ** 2 + v[p, 1] ** 2 + v[p, 2] ** 2)
        out[b, 6] += 1.0


@njit(cache=True)
def bin_loads(x, loads, x0, z0, h, nx, nz, out):
    """out (nz*nx, 2): per bin sum of the walls' vertical force F_z and of their normal force magnitudes
    (loads as dem.engine.Simulation.plane_wall_loads: columns 2 and 3)."""
    out[:] = 0.0
    for p in range(x.shape[0]):
        if loads[p, 3] == 0.0:
            continue
        b = _bin_index(x[p, 0], x[p, 2], x0, z0, h, nx, nz)
        if b < 0:
            continue
        out[b, 0] += loads[p, 2]
        out[b, 1] += loads[p, 3]


@njit(cache=True)
def accumulate(sums, weight, min_particles, acc):
    """acc (nbins, 6) += weight x [sum V, sum m, sum m v_x, sum m v_z, m Theta, m (Theta bins)]."""
    for b in range(sums.shape[0]):
        m = sums[b, 1]
        acc[b, 0] += weight * sums[b, 0]
        acc[b, 1] += weight * m
        acc[b, 2] += weight * sums[b, 2]
        acc[b, 3] += weight * sums[b, 4]
        if sums[b, 6] >= min_particles and m > 0.0:
            ux, uy, uz = sums[b, 2] / m, sums[b, 3] / m, sums[b, 4] / m
            theta = (sums[b, 5] / m - ux * ux - uy * uy - uz * uz) / 3.0
            acc[b, 4] += weight * m * max(theta, 0.0)
            acc[b, 5] += weight * m


class ParticleAverager:
    """Time averages of the particle fields on the grid x (nx,), z (nz,) of spacing h."""

    def __init__(self, x, z, depth, min_particles=3, wall_loads=False):
        self.x, self.z = np.asarray(x, float), np.asarray(z, float)
        self.h = float(self.x[1] - self.x[0]) if self.x.size > 1 else float(self.z[1] - self.z[0])
        self.x0, self.z0 = self.x[0] - 0.5 * self.h, self.z[0] - 0.5 * self.h
        self.nx, self.nz = self.x.size, self.z.size
        self.bin_volume = self.h * self.h * depth
        self.min_particles = float(min_particles)
        self.wall_loads = bool(wall_loads)
        self.sums = np.zeros((self.nx * self.nz, 7))
        self.load_sums = np.zeros((self.nx * self.nz, 2))
        self.acc = np.zeros((self.nx * self.nz, 8 if self.wall_loads else 6))
        self.weight = 0.0

    def sample(self, x, v, volume, mass, loads=None):
        """Bin one instant (with ``loads``, the front and back walls' load on each particle, when the
        averager keeps wall loads); returns the instantaneous solids fraction (nz, nx)."""
        bin_sums(x, v, volume, mass, self.x0, self.z0, self.h, self.nx, self.nz, self.sums)
        if self.wall_loads:
            bin_loads(x, loads, self.x0, self.z0, self.h, self.nx, self.nz, self.load_sums)
        return self.sums[:, 0].reshape(self.nz, self.nx) / self.bin_volume

    def add(self, weight):
        """Add the last sample with weight (s) to the time average."""
        accumulate(self.sums, float(weight), self.min_particles, self.acc)
        if self.wall_loads:
            self.acc[:, 6:8] += float(weight) * self.load_sums
        self.weight += float(weight)

    def fields(self):
        """Time-averaged solids fraction, solids velocity x/z, Theta (and the front and back walls'
        shear and normal stress when kept), as (nz, nx) arrays (NaN where no particle ever was, for
        all but the solids fraction)."""
        return self.fields_of(self.acc, self.weight)

    def fields_of(self, a, w):
        """The fields of running sums ``a`` (as ``acc``) over the time ``w`` (s)."""
        shape = (self.nz, self.nx)
        with np.errstate(invalid="ignore", divide="ignore"):
            alpha = a[:, 0] / (w * self.bin_volume)
            m = np.where(a[:, 1] > 0, a[:, 1], np.nan)
            theta = np.where(a[:, 5] > 0, a[:, 4] / np.where(a[:, 5] > 0, a[:, 5], 1.0), np.nan)
            out = {"solids_fraction": alpha.reshape(shape), "solids_velocity_x": (a[:, 2] / m).reshape(shape),
                   "solids_velocity_z": (a[:, 3] / m).reshape(shape), "granular_temperature": theta.reshape(shape)}
            if a.shape[1] > 6:   # per wall and unit area of it; NaN where no particle ever was
                area = w * 2.0 * self.h * self.h
                held = np.isfinite(m)
                out["front_back_wall_shear_z"] = np.where(held, a[:, 6] / area, np.nan).reshape(shape)
                out["front_back_wall_normal_stress"] = np.where(held, a[:, 7] / area, np.nan).reshape(shape)
            return out

    def state(self):
        return {"acc": self.acc.copy(), "weight": np.float64(self.weight)}

    def load(self, state):
        """Running sums of a checkpoint; one written before the wall loads were kept gives NaN loads."""
        acc = np.asarray(state["acc"])
        self.acc[:, :acc.shape[1]] = acc[:, :self.acc.shape[1]]
        self.acc[:, acc.shape[1]:] = np.nan
        self.weight = float(state["weight"])


def bed_height(alpha, z, packed, h):
    """Top of the dense bed: the highest grid row whose mean solids fraction over the bins that
    hold solids exceeds packed/2 (results schema), plus h/2 to reach the row's upper edge; 0 when none."""
    held = alpha > 0
    rows = np.where(held, alpha, 0.0).sum(axis=1) / np.maximum(held.sum(axis=1), 1)
    dense = np.flatnonzero(rows > 0.5 * packed)
    return float(z[dense[-1]] + 0.5 * h) if dense.size else 0.0
