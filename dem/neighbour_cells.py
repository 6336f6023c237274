"""O(N) neighbour search: a cell list feeding a full Verlet list with skin, and the triangle candidates.

Pairs (i, j) with |x_i - x_j| < r_i + r_j + reach are listed for both i and j (a full list), so the
force kernel can run one thread per particle with no scatter. Every slot carries its contact history
(tangential spring and, with cohesion, the bridge flag); on a rebuild the new list looks each partner
up in the particle's old slots and carries the history across. Rebuild when the largest displacement
since the last build exceeds skin/2 (then no pair can have come into contact unseen).
"""

import numpy as np
from numba import njit, prange

from dem._jit import dual
from dem.geometry import closest_point_triangle


@njit(cache=True)
def bin_particles(x, lo, inv_cell, dims):
    """Counting sort of particles into cells of a regular grid anchored at lo.
    Returns (start (ncell+1,), order (N,)): particles of cell c are order[start[c]:start[c+1]]."""
    n = x.shape[0]
    ncell = dims[0] * dims[1] * dims[2]
    cell = np.empty(n, dtype=np.int64)
    count = np.zeros(ncell + 1, dtype=np.int64)
    for i in range(n):
        c0 = min(max(int((x[i, 0] - lo[0]) * inv_cell), 0), dims[0] - 1)
        c1 = min(max(int((x[i, 1] - lo[1]) * inv_cell), 0), dims[1] - 1)
        c2 = min(max(int((x[i, 2] - lo[2]) * inv_cell), 0), dims[2] - 1)
        c = (c2 * dims[1] + c1) * dims[0] + c0
        cell[i] = c
        count[c + 1] += 1
    for c in range(ncell):
        count[c + 1] += count[c]
    fill = count[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        c = cell[i]
        order[fill[c]] = i
        fill[c] += 1
    return count, order


@dual()
def build_pairs(x, rad, reach, lo, inv_cell, dims, start, order,
                old_nbr, old_nn, old_hist, old_bridge, nbr, nn, hist, bridge):
    """Full neighbour list into nbr/nn (capacity nbr.shape[1]) with history carried from the old
    list. Returns the largest number of neighbours any particle has (> capacity: grow and redo)."""
    n = x.shape[0]
    cap = nbr.shape[1]
    has_bridge = bridge.shape[0] > 0
    most = 0
    for i in prange(n):
        c0 = min(max(int((x[i, 0] - lo[0]) * inv_cell), 0), dims[0] - 1)
        c1 = min(max(int((x[i, 1] - lo[1]) * inv_cell), 0), dims[1] - 1)
        c2 = min(max(int((x[i, 2] - lo[2]) * inv_cell), 0), dims[2] - 1)
        cnt = 0
        # carry history only if this particle has any (most free particles have none)
        carry = False
        for o in range(old_nn[i]):
            if old_hist[i, o, 0] != 0.0 or old_hist[i, o, 1] != 0.0 or old_hist[i, o, 2] != 0.0:
                carry = True
                break
            if has_bridge and old_bridge[i, o] != 0:
                carry = True
                break
        for a2 in range(max(c2 - 1, 0), min(c2 + 2, dims[2])):
            for a1 in range(max(c1 - 1, 0), min(c1 + 2, dims[1])):
                for a0 in range(max(c0 - 1, 0), min(c0 + 2, dims[0])):
                    c = (a2 * dims[1] + a1) * dims[0] + a0
                    for s in range(start[c], start[c + 1]):
                        j = order[s]
                        if j == i:
                            continue
                        dx = x[j, 0] - x[i, 0]
                        dy = x[j, 1] - x[i, 1]
                        dz = x[j, 2] - x[i, 2]
                        cut = rad[i] + rad[j] + reach
                        if dx * dx + dy * dy + dz * dz < cut * cut:
                            if cnt < cap:
                                nbr[i, cnt] = j
                                h0, h1, h2 = 0.0, 0.0, 0.0
                                b = 0
                                if carry:
                                    for o in range(old_nn[i]):
                                        if old_nbr[i, o] == j:
                                            h0, h1, h2 = old_hist[i, o, 0], old_hist[i, o, 1], old_hist[i, o, 2]
                                            if has_bridge:
                                                b = old_bridge[i, o]
                                            break
                                hist[i, cnt, 0] = h0
                                hist[i, cnt, 1] = h1
                                hist[i, cnt, 2] = h2
                                if has_bridge:
                                    bridge[i, cnt] = b
                            cnt += 1
        nn[i] = min(cnt, cap)
        most = max(most, cnt)
    return most


@dual()
def build_triangle_candidates(x, rad, reach, tris, centre, tri_radius, old_w, old_wn, old_h, wnbr, wnn, whist):
    """Triangles closer than r_i + reach to particle i (bounding-sphere test first, then the exact
    closest point), with history carried.
    Returns the largest candidate count (> capacity: grow and redo)."""
    n = x.shape[0]
    nt = centre.shape[0]
    cap = wnbr.shape[1]
    hw = whist.shape[2]
    most = 0
    for i in prange(n):
        cnt = 0
        for t in range(nt):
            dx = centre[t, 0] - x[i, 0]
            dy = centre[t, 1] - x[i, 1]
            dz = centre[t, 2] - x[i, 2]
            cut = rad[i] + reach + tri_radius[t]
            if dx * dx + dy * dy + dz * dz < cut * cut:
                qx, qy, qz, _ = closest_point_triangle(x[i, 0], x[i, 1], x[i, 2], tris[t])
                near = rad[i] + reach
                if (qx - x[i, 0]) ** 2 + (qy - x[i, 1]) ** 2 + (qz - x[i, 2]) ** 2 >= near * near:
                    continue
                if cnt < cap:
                    wnbr[i, cnt] = t
                    for q in range(hw):
                        whist[i, cnt, q] = 0.0
                    for o in range(old_wn[i]):
                        if old_w[i, o] == t:
                            for q in range(hw):
                                whist[i, cnt, q] = old_h[i, o, q]
                            break
                cnt += 1
        wnn[i] = min(cnt, cap)
        most = max(most, cnt)
    return most


def grid_for(x: np.ndarray, cell: float, max_cells: int = 50_000_000):
    """Grid anchor, inverse cell size and dims covering all particles."""
    lo = x.min(axis=0) - 1e-9
    hi = x.max(axis=0) + 1e-9
    dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    if int(np.prod(dims)) > max_cells:
        # very sparse systems: coarser cells keep memory bounded (still correct, just slower)
        scale = (np.prod(dims) / max_cells) ** (1.0 / 3.0)
        cell = cell * scale * 1.01
        dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    return lo, 1.0 / cell, dims


class NeighbourList:
    """Owns the pair list, its history, and the triangle candidate list of one particle set."""

    def __init__(self, n: int, reach: float, cohesion: bool, n_tri: int, capacity: int = 16):
        self.reach = float(reach)
        self.capacity = capacity
        self.cohesion = cohesion
        self.nbr = np.zeros((n, capacity), dtype=np.int32)
        self.nn = np.zeros(n, dtype=np.int32)
        self.hist = np.zeros((n, capacity, 3))
        self.bridge = np.zeros((n, capacity) if cohesion else (0, 0), dtype=np.uint8)
        self.wcap = 8 if n_tri else 0
        self.wnbr = np.zeros((n, self.wcap), dtype=np.int32)
        self.wnn = np.zeros(n, dtype=np.int32)
        self.whist = np.zeros((n, self.wcap, 4))
        self.builds = 0

    def take(self, keep: np.ndarray) -> None:
        """Keep only the particles selected by the boolean mask (after outlet removal)."""
        self.permute(np.flatnonzero(keep), keep.size)

    def permute(self, old_index: np.ndarray, n_old: int) -> None:
        """Renumber: new particle p is old particle old_index[p] (particles not listed are dropped).
        Slot partners are remapped (dropped partners become -1); rebuild before the next force call."""
        new_of_old = -np.ones(n_old, dtype=np.int64)
        new_of_old[old_index] = np.arange(old_index.size)
        self.nn = np.ascontiguousarray(self.nn[old_index])
        rows = self.nbr[old_index]
        used = np.arange(rows.shape[1])[None, :] < self.nn[:, None]
        self.nbr = np.ascontiguousarray(np.where(used, new_of_old[np.where(used, rows, 0)], -1).astype(np.int32))
        self.hist = np.ascontiguousarray(self.hist[old_index])
        if self.cohesion:
            self.bridge = np.ascontiguousarray(self.bridge[old_index])
        self.wnbr = np.ascontiguousarray(self.wnbr[old_index])
        self.wnn = np.ascontiguousarray(self.wnn[old_index])
        self.whist = np.ascontiguousarray(self.whist[old_index])

    def spatial_order(self, x: np.ndarray, rad: np.ndarray) -> np.ndarray:
        """Cell-sorted particle order (for renumbering particles so neighbours sit close in memory)."""
        cell = 2.0 * float(rad.max()) + self.reach
        lo, inv_cell, dims = grid_for(x, cell)
        _, order = bin_particles(x, lo, inv_cell, dims)
        return order

    def build(self, x: np.ndarray, rad: np.ndarray, tris: np.ndarray, tri_centre: np.ndarray,
              tri_radius: np.ndarray) -> None:
        n = x.shape[0]
        cell = 2.0 * float(rad.max()) + self.reach
        lo, inv_cell, dims = grid_for(x, cell)
        start, order = bin_particles(x, lo, inv_cell, dims)
        while True:
            nbr = np.empty((n, self.capacity), dtype=np.int32)
            nn = np.empty(n, dtype=np.int32)
            hist = np.empty((n, self.capacity, 3))
            bridge = np.empty((n, self.capacity) if self.cohesion else (0, 0), dtype=np.uint8)
            most = build_pairs(x, rad, self.reach, lo, inv_cell, dims, start, order,
                               self.nbr, self.nn, self.hist, self.bridge, nbr, nn, hist, bridge)
            if most <= self.capacity:
                break
            self.capacity = int(most * 1.25) + 1
        self.nbr, self.nn, self.hist, self.bridge = nbr, nn, hist, bridge
        if tri_centre.shape[0]:
            while True:
                wnbr = np.empty((n, self.wcap), dtype=np.int32)
                wnn = np.empty(n, dtype=np.int32)
                whist = np.empty((n, self.wcap, 4))
                most = build_triangle_candidates(x, rad, self.reach, tris, tri_centre, tri_radius,
                                                 self.wnbr, self.wnn, self.whist, wnbr, wnn, whist)
                if most <= self.wcap:
                    break
                self.wcap = int(most * 1.25) + 1
            self.wnbr, self.wnn, self.whist = wnbr, wnn, whist
        self.builds += 1
