"""Centre-based void fraction of a pseudo-2D bed on a 2D mesh (effect void-fraction-centres).

    eps_c = 1 - sum_{p with centre in c} V_p / V_c,    V_c = A_c * depth,

The cell area A_c comes from coupling.particle_locate; the depth is the
thickness of the pseudo-2D bed. The raw field conserves the particle volume exactly:
sum_c (1 - eps_c) V_c = sum_p V_p over located particles. ``clip`` bounds the field passed to the gas.
"""
import numpy as np
from numba import njit


@njit(cache=True)
def _cell_volume_sums(cells, volumes, n_cells, out):
    for c in range(n_cells):
        out[c] = 0.0
    for p in range(cells.shape[0]):
        c = cells[p]
        if c >= 0:
            out[c] += volumes[p]


def particle_volumes(radius):
    """V_p = 4/3 pi r^3 (m3)."""
    return 4.0 / 3.0 * np.pi * np.asarray(radius, dtype=np.float64) ** 3


def solid_volume_per_cell(cells, volumes, n_cells):
    """sum of V_p over the particles whose centre is in each cell (n_cells,), m3."""
    out = np.empty(n_cells)
    _cell_volume_sums(np.ascontiguousarray(cells, dtype=np.int64), np.ascontiguousarray(volumes, dtype=np.float64),
                      n_cells, out)
    return out


def raw_void_fraction(cells, volumes, area, depth):
    """eps_c = 1 - sum V_p / (A_c depth) per cell (DG0 values); may fall below 0 in tiny cells."""
    return 1.0 - solid_volume_per_cell(cells, volumes, area.shape[0]) / (area * depth)


def clip(eps, clip_min, clip_max=1.0):
    """eps clipped to [clip_min, clip_max] (a copy)."""
    return np.clip(eps, clip_min, clip_max)
