"""Random non-overlapping insertion (random sequential addition) in a region inside the walls."""
from __future__ import annotations

import numpy as np
from numba import njit

from dem.neighbour_cells import grid_for


@njit(cache=True)
def _rsa(cand, radii, start_k, lo, inv_cell, dims, head, nxt, pos, gap):
    """Try candidates in order for particles start_k, start_k+1, ...; a candidate is accepted when
    it overlaps no accepted particle (centre distance >= r_i + r_j + gap). Linked-list cell grid of
    cell size >= 2 r_max + gap. Returns the number of particles placed so far."""
    n = radii.shape[0]
    k = start_k
    for c in range(cand.shape[0]):
        if k >= n:
            break
        x0, x1, x2 = cand[c, 0], cand[c, 1], cand[c, 2]
        r = radii[k]
        i0 = min(max(int((x0 - lo[0]) * inv_cell), 0), dims[0] - 1)
        i1 = min(max(int((x1 - lo[1]) * inv_cell), 0), dims[1] - 1)
        i2 = min(max(int((x2 - lo[2]) * inv_cell), 0), dims[2] - 1)
        ok = True
        for a2 in range(max(i2 - 1, 0), min(i2 + 2, dims[2])):
            for a1 in range(max(i1 - 1, 0), min(i1 + 2, dims[1])):
                for a0 in range(max(i0 - 1, 0), min(i0 + 2, dims[0])):
                    j = head[(a2 * dims[1] + a1) * dims[0] + a0]
                    while j >= 0:
                        d2 = (pos[j, 0] - x0) ** 2 + (pos[j, 1] - x1) ** 2 + (pos[j, 2] - x2) ** 2
                        lim = r + radii[j] + gap
                        if d2 < lim * lim:
                            ok = False
                            break
                        j = nxt[j]
                    if not ok:
                        break
                if not ok:
                    break
            if not ok:
                break
        if ok:
            pos[k, 0], pos[k, 1], pos[k, 2] = x0, x1, x2
            cell = (i2 * dims[1] + i1) * dims[0] + i0
            nxt[k] = head[cell]
            head[cell] = k
            k += 1
    return k


def insert_random(radii, lo, hi, walls=None, inside=None, seed=0, gap=0.0, max_rounds=200):
    """Positions (N, 3) of non-overlapping spheres of the given radii, uniformly random in the box
    [lo, hi] (m), keeping at least r_max + gap from every wall of ``walls`` (dem.params.Walls) and,
    if given, where ``inside(points) -> bool mask`` is true. Raises ValueError, saying how many fit,
    when the region cannot take them (random sequential addition jams near 38 % solids)."""
    radii = np.ascontiguousarray(radii, dtype=np.float64)
    n = radii.size
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    rmax = float(radii.max())
    rng = np.random.default_rng(seed)
    cell = 2 * rmax + gap
    glo, inv_cell, dims = grid_for(np.vstack([lo, hi]), cell)
    head = -np.ones(int(np.prod(dims)), dtype=np.int64)
    nxt = -np.ones(n, dtype=np.int64)
    pos = np.zeros((n, 3))
    k = 0
    batch = max(4 * n, 1000)
    for _ in range(max_rounds):
        cand = lo + (hi - lo) * rng.random((batch, 3))
        if inside is not None:
            cand = cand[np.asarray(inside(cand), dtype=bool)]
        if walls is not None and (walls.planes.shape[0] or walls.triangles.shape[0]):
            from dem.walls import distance_to_walls
            cand = cand[distance_to_walls(cand, walls, within=rmax + gap) >= rmax + gap]
        k = _rsa(np.ascontiguousarray(cand), radii, k, glo, inv_cell, dims, head, nxt, pos, gap)
        if k >= n:
            return pos
    raise ValueError(f"insert_random: placed only {k} of {n} particles in the region {lo.tolist()}..{hi.tolist()} "
                     f"after {max_rounds} rounds; enlarge the region (random insertion jams near 38 % solids)")
