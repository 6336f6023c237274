"""O(N) neighbour search: a cell list feeding a half Verlet list with skin, and the triangle candidates.

Each pair (i, j) with |x_i - x_j| < r_i + r_j + reach is listed once, in the row of its lower index
(j > i, a half list, as LAMMPS/LIGGGHTS' newton pair lists): the force kernel computes every contact
once and gives the partner the opposite force. Rows are stored compressed (CSR): the partners of
particle i are nbr[start[i]:start[i+1]], each slot with its contact history hist[e] (the tangential
spring of the row's particle) and, with cohesion, its bridge flag bridge[e]; no padding, so a step
streams only the pairs there are (a padded list of 17 slots per particle cost 30 % more at 64k).
On a rebuild each new pair looks itself up in the old rows of both its particles (after a
renumbering the pair may have changed rows: the spring, stored from the other side, then changes
sign) and carries the history across; pairs in contact come first in their row. Rebuild when a
pair or a triangle may have come into contact unseen (dem.kernel_template.stale: the largest
displacement since the last build beyond skin/2 and the spread of all displacements, the diagonal
of the box spanning them and 0, beyond the skin). Particles renumbered in cell order before a build
are searched with the half stencil.

Threads without races: ``plan_chunks`` cuts the particles into K contiguous chunks of about equal work
(one per core). A chunk writes the forces of its own particles directly; the reaction on a partner in
a later chunk goes into the chunk's halo buffer, added in before the next kick (see
dem.kernel_template). K depends only on N and the machine's core count, not on the number of threads
running, so a run gives the same figures on one thread or on all.
"""

import os

import numpy as np
from numba import njit, prange

from dem._jit import PARALLEL_MIN, dual
from dem.geometry import closest_point
from dem.wall_grid import grid_cell, triangle_grid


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
def find_pairs(x, rad, reach, lo, inv_cell, dims, start, order, tmp, cnt, half):
    """Partners j > i of every particle i (|x_i - x_j| < r_i + r_j + reach) into the rows of tmp
    (width = capacity); cnt[i] their number (it may exceed the capacity: grow and redo). The grid
    (lo, inv_cell, dims) must have a layer of empty cells all round (``padded_grid``), so that the
    3 x 3 neighbour rows of a cell need no bounds test; each row of 3 cells is one contiguous run of
    ``order``. Returns the largest count.

    half: the particles are numbered in the cell order of this grid (``order`` is the identity, as
    after NeighbourList.spatial_order): every particle of a later cell has a larger index, so the
    partners j > i lie in the forward half of the 27 cells (LAMMPS' half stencil with newton on):
    the rest of i's own row of 3 cells after i, and the 3 x 3 rows (dz, dy) = (0, 1), (1, -1),
    (1, 0), (1, 1). 14 cells scanned instead of 27, no j > i test."""
    n = x.shape[0]
    cap = tmp.shape[1]
    last = cap - 1
    d0 = dims[0]
    d01 = dims[0] * dims[1]
    rows = 5 if half else 9
    most = 0
    for i in prange(n):
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        ri = rad[i] + reach
        c0 = min(max(int((xi0 - lo[0]) * inv_cell), 1), dims[0] - 2)
        c1 = min(max(int((xi1 - lo[1]) * inv_cell), 1), dims[1] - 2)
        c2 = min(max(int((xi2 - lo[2]) * inv_cell), 1), dims[2] - 2)
        c_ = 0
        for r in range(rows):
            if half:
                # row 0: (dz, dy) = (0, 0) from i on; rows 1-4: (0, 1), (1, -1), (1, 0), (1, 1)
                dz = 0 if r < 2 else 1
                dy = 0 if r == 0 else (1 if r == 1 else r - 3)
            else:
                dz = r // 3 - 1
                dy = r % 3 - 1
            c = (c2 + dz) * d01 + (c1 + dy) * d0 + c0
            first = i + 1 if (half and r == 0) else start[c - 1]
            for s in range(first, start[c + 2]):
                j = order[s]
                dx = x[j, 0] - xi0
                dy_ = x[j, 1] - xi1
                dz_ = x[j, 2] - xi2
                cut = ri + rad[j]
                # few candidates are partners (under 10 %): a branch that is mostly not taken
                if (half or j > i) & (dx * dx + dy_ * dy_ + dz_ * dz_ < cut * cut):
                    # beyond the capacity the last slot is overwritten; the count says so
                    tmp[i, min(c_, last)] = j
                    c_ += 1
        cnt[i] = c_
        most = max(most, c_)
    return most


@dual()
def fill_rows(x, rad, tmp, nstart, old_of_new, old_start, old_nbr, old_hist, old_bridge, nbr, hist, bridge):
    """The CSR rows (nbr, hist, bridge at nstart) of the partners in tmp, each pair's history taken
    from the old rows of both its particles (the old rows are in the numbering before the last
    renumbering: particle i was old_of_new[i]; a pair found in the partner's old row takes the
    spring with the opposite sign); pairs in contact first in their row (the force kernel's contact
    test then changes its outcome once per row rather than at random: fewer mispredicted branches)."""
    n = x.shape[0]
    n_old = old_start.shape[0] - 1
    has_bridge = bridge.shape[0] > 0 and old_bridge.shape[0] > 0
    # which old rows hold any history at all (most rows of a loose system hold none)
    carry = np.zeros(max(n, n_old), dtype=np.bool_)
    for o_i in prange(n_old):
        for o in range(old_start[o_i], old_start[o_i + 1]):
            if old_hist[o, 0] != 0.0 or old_hist[o, 1] != 0.0 or old_hist[o, 2] != 0.0:
                carry[o_i] = True
                break
            if has_bridge and old_bridge[o] != 0:
                carry[o_i] = True
                break
    for i in prange(n):
        e0 = nstart[i]
        m = nstart[i + 1] - e0
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        o_i = old_of_new[i]
        p = 0
        for k in range(m):
            j = tmp[i, k]
            o_j = old_of_new[j]
            h0, h1, h2 = 0.0, 0.0, 0.0
            b = 0
            found = False
            if o_i < n_old and carry[o_i]:
                for o in range(old_start[o_i], old_start[o_i + 1]):
                    if old_nbr[o] == o_j:
                        h0, h1, h2 = old_hist[o, 0], old_hist[o, 1], old_hist[o, 2]
                        if has_bridge:
                            b = old_bridge[o]
                        found = True
                        break
            if not found and o_j < n_old and carry[o_j]:
                for o in range(old_start[o_j], old_start[o_j + 1]):
                    if old_nbr[o] == o_i:
                        h0, h1, h2 = -old_hist[o, 0], -old_hist[o, 1], -old_hist[o, 2]
                        if has_bridge:
                            b = old_bridge[o]
                        break
            dx = x[j, 0] - xi0
            dy = x[j, 1] - xi1
            dz = x[j, 2] - xi2
            rs = rad[i] + rad[j]
            slot = e0 + k
            if dx * dx + dy * dy + dz * dz < rs * rs:
                # the pair goes to slot e0 + p; the pair there (not touching) moves to slot e0 + k
                q_ = e0 + p
                if p != k:
                    nbr[slot] = nbr[q_]
                    hist[slot, 0] = hist[q_, 0]
                    hist[slot, 1] = hist[q_, 1]
                    hist[slot, 2] = hist[q_, 2]
                    if has_bridge:
                        bridge[slot] = bridge[q_]
                slot = q_
                p += 1
            nbr[slot] = j
            hist[slot, 0] = h0
            hist[slot, 1] = h1
            hist[slot, 2] = h2
            if bridge.shape[0] > 0:
                bridge[slot] = b


def padded_grid(x: np.ndarray, cell: float):
    """grid_for with one layer of empty cells all round (for build_pairs)."""
    lo, inv_cell, dims = grid_for(x, cell)
    return lo - 1.0 / inv_cell, inv_cell, dims + 2


@dual()
def build_triangle_candidates(x, rad, reach, tris, centre, tri_radius, glo, ginv, gdims, gstart, gitems,
                              old_of_new, old_w, old_wn, old_h, wnbr, wnn, whist):
    """Triangles closer than r_i + reach to particle i: those the wall grid (dem.wall_grid, margin
    >= r_max + reach) lists for the particle's cell, bounding-sphere test first, then the exact
    closest point; history carried from the old candidates of particle old_of_new[i]. Returns the
    largest candidate count (> capacity: grow and redo)."""
    n = x.shape[0]
    cap = wnbr.shape[1]
    hw = whist.shape[2]
    most = 0
    for i in prange(n):
        cnt = 0
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        g = grid_cell(xi0, xi1, xi2, glo, ginv, gdims)
        if g >= 0:
            for s in range(gstart[g], gstart[g + 1]):
                t = gitems[s]
                dx = centre[t, 0] - xi0
                dy = centre[t, 1] - xi1
                dz = centre[t, 2] - xi2
                cut = rad[i] + reach + tri_radius[t]
                if dx * dx + dy * dy + dz * dz < cut * cut:
                    qx, qy, qz, _ = closest_point(xi0, xi1, xi2, tris[t, 0, 0], tris[t, 0, 1], tris[t, 0, 2],
                                                  tris[t, 1, 0], tris[t, 1, 1], tris[t, 1, 2], tris[t, 2, 0],
                                                  tris[t, 2, 1], tris[t, 2, 2])
                    near = rad[i] + reach
                    if (qx - xi0) ** 2 + (qy - xi1) ** 2 + (qz - xi2) ** 2 >= near * near:
                        continue
                    if cnt < cap:
                        wnbr[i, cnt] = t
                        for q in range(hw):
                            whist[i, cnt, q] = 0.0
                        o_i = old_of_new[i]
                        for o in range(old_wn[o_i]):
                            if old_w[o_i, o] == t:
                                for q in range(hw):
                                    whist[i, cnt, q] = old_h[o_i, o, q]
                                break
                    cnt += 1
        wnn[i] = min(cnt, cap)
        most = max(most, cnt)
    return most


@njit(cache=True)
def plan_chunks(nstart, nbr, wnn, k, bounds, hlen):
    """Cut particles 0..N-1 into k contiguous chunks of about equal work (2 + partners + 4 per
    triangle candidate each): bounds (k+1,) chunk c is bounds[c]:bounds[c+1]. hlen[c]: how many
    particles after the chunk its pairs reach (the halo its reactions go to); hlen[k-1] = 0.
    Returns max(hlen)."""
    n = nstart.shape[0] - 1
    total = 0.0
    for i in range(n):
        total += 2.0 + (nstart[i + 1] - nstart[i]) + 4.0 * wnn[i]
    bounds[0] = 0
    acc = 0.0
    c = 1
    for i in range(n):
        acc += 2.0 + (nstart[i + 1] - nstart[i]) + 4.0 * wnn[i]
        while c < k and acc >= total * c / k:
            bounds[c] = i + 1
            c += 1
    while c <= k:
        bounds[c] = n
        c += 1
    bounds[k] = n
    most = 0
    for c in range(k):
        b = bounds[c + 1]
        far = 0
        for e in range(nstart[bounds[c]], nstart[b]):
            o = nbr[e] - b + 1
            if o > far:
                far = o
        hlen[c] = far
        most = max(most, far)
    return most


def chunk_count(n: int) -> int:
    """Chunks of the force kernel: one per core of the machine from PARALLEL_MIN particles on
    (independent of how many threads run them), else 1; at least 2000 particles a chunk, so that
    the halos stay a small part of each chunk on machines with many cores."""
    if n < PARALLEL_MIN:
        return 1
    return max(1, min(os.cpu_count() or 1, 64, n // 2000))


@njit(cache=True)
def bounding_box(x):
    """(lo, hi): the componentwise minimum and maximum of the rows of x (n, 3), n >= 1, in one
    pass (numpy's x.min(axis=0) and x.max(axis=0) took 0.9 ms at 16k particles, here, at every
    neighbour-list build)."""
    lo = x[0].copy()
    hi = x[0].copy()
    for i in range(1, x.shape[0]):
        for q in range(x.shape[1]):
            v = x[i, q]
            if v < lo[q]:
                lo[q] = v
            if v > hi[q]:
                hi[q] = v
    return lo, hi


def grid_for(x: np.ndarray, cell: float, max_cells: int = 50_000_000):
    """Grid anchor, inverse cell size and dims covering all particles."""
    lo, hi = bounding_box(np.ascontiguousarray(x, dtype=np.float64))
    lo -= 1e-9
    hi += 1e-9
    dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    if int(np.prod(dims)) > max_cells:
        # very sparse systems: coarser cells keep memory bounded (still correct, just slower)
        scale = (np.prod(dims) / max_cells) ** (1.0 / 3.0)
        cell = cell * scale * 1.01
        dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    return lo, 1.0 / cell, dims


class NeighbourList:
    """Owns the half pair list (CSR: start, nbr, hist, bridge), the triangle candidate list of one
    particle set, and the chunk plan of the threaded force kernel (bounds, hlen, halo buffers)."""

    def __init__(self, n: int, reach: float, cohesion: bool, n_tri: int, capacity: int = 8):
        self.reach = float(reach)
        self.capacity = max(int(capacity), 1)        # width of the search rows (grows as needed)
        self.cohesion = cohesion
        self.start = np.zeros(n + 1, dtype=np.int64)
        self.nbr = np.zeros(0, dtype=np.uint32)
        self.hist = np.zeros((0, 3))
        self.bridge = np.zeros(0, dtype=np.uint8)
        self.wcap = 8 if n_tri else 0
        self.wnbr = np.zeros((n, self.wcap), dtype=np.uint32)
        self.wnn = np.zeros(n, dtype=np.uint32)
        self.whist = np.zeros((n, self.wcap, 4))
        self.builds = 0
        self._grid = None           # dem.wall_grid.TriangleGrid of the triangle walls (built on first use)
        self._grid_tris = None
        self._tmp = None            # search rows of the last build
        self._own = None            # the buffers behind nbr/hist/bridge (built lists are views of them)
        self._spare = None          # the previous build's buffers, reused by the next build
        self._wspare = None
        self.planned = False
        self.bounds = np.array([0, n], dtype=np.int64)
        self.hlen = np.zeros(1, dtype=np.int64)
        self.hf = np.zeros((1, 0, 3))
        self.ht = np.zeros((1, 0, 3))

    @property
    def nn(self) -> np.ndarray:
        """Partners of each particle (the row lengths)."""
        return np.diff(self.start).astype(np.uint32)

    def row(self, i: int) -> slice:
        """The slots of particle i's partners."""
        return slice(int(self.start[i]), int(self.start[i + 1]))

    def take(self, keep: np.ndarray) -> None:
        """Keep only the particles selected by the boolean mask (after outlet removal)."""
        self.permute(np.flatnonzero(keep), keep.size)

    def permute(self, old_index: np.ndarray, n_old: int) -> None:
        """Renumber: new particle p is old particle old_index[p] (particles not listed are dropped).
        Rows move with their particles and partners are renumbered (dropped partners get an index
        no particle has; a pair may now sit in the row of its higher index, which the next build
        handles); rebuild before the next force call."""
        old_index = np.asarray(old_index, dtype=np.int64)
        new_of_old = -np.ones(n_old, dtype=np.int64)
        new_of_old[old_index] = np.arange(old_index.size)
        counts = np.diff(self.start)[old_index]
        start = np.zeros(old_index.size + 1, dtype=np.int64)
        np.cumsum(counts, out=start[1:])
        slots = np.repeat(self.start[old_index] - start[:-1], counts) + np.arange(int(start[-1]))
        partners = self.nbr[slots].astype(np.int64)
        valid = partners < n_old
        renamed = np.where(valid, new_of_old[np.where(valid, partners, 0)], -1)
        self.start = start
        self.nbr = np.ascontiguousarray(renamed.astype(np.uint32))
        self.hist = np.ascontiguousarray(self.hist[slots])
        self.bridge = np.ascontiguousarray(self.bridge[slots]) if self.bridge.shape[0] else self.bridge
        self.wnbr = np.ascontiguousarray(self.wnbr[old_index])
        self.wnn = np.ascontiguousarray(self.wnn[old_index])
        self.whist = np.ascontiguousarray(self.whist[old_index])
        self._own = self._spare = self._wspare = None
        self.planned = False

    def restore(self, history: dict, n_tri: int) -> None:
        """Lists and history as saved by dem.engine.Simulation.history() ('list': 'csr'); checkpoints
        of the earlier padded lists are converted: the padded half list ('list': 'half') and the
        full list (each pair in both rows; no 'list' entry), whose row of the lower index keeps
        the pair."""
        kind = str(np.asarray(history["list"]).reshape(-1)[0]) if "list" in history else "full"
        nbr, nn, hist = np.asarray(history["nbr"]), np.asarray(history["nn"]), np.asarray(history["hist"])
        bridge = np.asarray(history["bridge"])
        if kind != "csr":
            nbr, nn, hist, bridge = _padded_to_csr(nbr, nn, hist, bridge if self.cohesion else None,
                                                   half=kind == "half")
        self.start = np.zeros(nn.shape[0] + 1, dtype=np.int64)
        np.cumsum(nn, out=self.start[1:])
        self.nbr = np.ascontiguousarray(nbr, dtype=np.uint32).reshape(-1)
        self.hist = np.ascontiguousarray(hist, dtype=np.float64).reshape(-1, 3)
        self.bridge = (np.ascontiguousarray(bridge, dtype=np.uint8).reshape(-1) if self.cohesion
                       else np.zeros(0, dtype=np.uint8))
        if n_tri:
            self.wnbr = np.ascontiguousarray(history["wnbr"], dtype=np.uint32)
            self.wnn = np.ascontiguousarray(history["wnn"], dtype=np.uint32)
            self.whist = np.ascontiguousarray(history["whist"], dtype=np.float64)
            self.wcap = self.wnbr.shape[1]
        self.builds = int(history.get("builds", 1))
        self._own = self._spare = self._wspare = None
        self.planned = False

    def history(self) -> dict:
        """The lists as dem.checkpoint saves them (arrays are the list's own: copy to keep)."""
        return {"nbr": self.nbr, "nn": self.nn, "hist": self.hist, "bridge": self.bridge,
                "wnbr": self.wnbr, "wnn": self.wnn, "whist": self.whist, "builds": np.int64(self.builds),
                "list": np.str_("csr")}

    def spatial_order(self, x: np.ndarray, rad: np.ndarray) -> np.ndarray:
        """Cell-sorted particle order (for renumbering particles so neighbours sit close in memory):
        the order of the grid ``build`` bins them on, so that after the renumbering ``build`` finds
        them in cell order and searches the half stencil."""
        lo, inv_cell, dims = padded_grid(x, self._cell(rad))
        _, order = bin_particles(x, lo, inv_cell, dims)
        return order

    def _cell(self, rad: np.ndarray) -> float:
        """Cell size of the search grid: the largest pair distance that is listed."""
        return 2.0 * float(rad.max()) + self.reach

    def _csr_arrays(self, e: int):
        sp = self._spare
        if sp is not None and sp[0].shape[0] >= e:
            return sp[0][:e], sp[1][:e], sp[2][:e] if sp[2].shape[0] else sp[2], sp
        size = int(e * 1.2) + 64
        full = (np.empty(size, dtype=np.uint32), np.empty((size, 3)),
                np.empty(size if self.cohesion else 0, dtype=np.uint8))
        return full[0][:e], full[1][:e], full[2][:e] if self.cohesion else full[2], full

    def _warrays(self, n):
        sp = self._wspare
        if sp is not None and sp[0].shape == (n, self.wcap):
            return sp
        return (np.empty((n, self.wcap), dtype=np.uint32), np.empty(n, dtype=np.uint32),
                np.empty((n, self.wcap, 4)))

    def build(self, x: np.ndarray, rad: np.ndarray, tris: np.ndarray, tri_centre: np.ndarray,
              tri_radius: np.ndarray, old_of_new: np.ndarray | None = None) -> None:
        """New lists of the particles at x. The old lists (their contact histories carried over)
        are in the particles' numbering before the last renumbering: particle i was old_of_new[i]
        (None: the same numbering). Particles in the cell order of ``spatial_order`` get the half
        stencil search (find_pairs, half)."""
        n = x.shape[0]
        old_of_new = np.arange(n, dtype=np.int64) if old_of_new is None else np.asarray(old_of_new, np.int64)
        lo, inv_cell, dims = padded_grid(x, self._cell(rad))
        start, order = bin_particles(x, lo, inv_cell, dims)
        half = bool(np.array_equal(order, np.arange(n)))
        cnt = np.empty(n, dtype=np.int64)
        while True:
            if self._tmp is None or self._tmp.shape != (n, self.capacity):
                self._tmp = np.empty((n, self.capacity), dtype=np.uint32)
            most = find_pairs(x, rad, self.reach, lo, inv_cell, dims, start, order, self._tmp, cnt, half)
            if most <= self.capacity:
                break
            self.capacity = int(most * 1.25) + 1
        nstart = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(cnt, out=nstart[1:])
        nbr, hist, bridge, full = self._csr_arrays(int(nstart[-1]))
        fill_rows(x, rad, self._tmp, nstart, old_of_new, self.start, self.nbr, self.hist, self.bridge, nbr, hist,
                  bridge)
        self._spare = self._own
        self._own = full
        self.start, self.nbr, self.hist, self.bridge = nstart, nbr, hist, bridge
        if tri_centre.shape[0]:
            margin = float(rad.max()) + self.reach
            gr = self._grid
            if gr is None or gr.margin < margin or self._grid_tris is not tris:
                gr = self._grid = triangle_grid(tris, margin, 2.0 * margin)
                self._grid_tris = tris
            while True:
                wnbr, wnn, whist = self._warrays(n)
                most = build_triangle_candidates(x, rad, self.reach, tris, tri_centre, tri_radius, gr.lo,
                                                 gr.inv_cell, gr.dims, gr.start, gr.items, old_of_new,
                                                 self.wnbr, self.wnn, self.whist, wnbr, wnn, whist)
                if most <= self.wcap:
                    break
                self._wspare = None
                self.wcap = int(most * 1.25) + 1
            self._wspare = (self.wnbr, self.wnn, self.whist)
            self.wnbr, self.wnn, self.whist = wnbr, wnn, whist
        self.builds += 1
        self.planned = False

    def plan(self, k: int) -> None:
        """Chunk plan of the force kernel for k chunks (after every build or renumbering)."""
        n = self.start.shape[0] - 1
        bounds = np.empty(k + 1, dtype=np.int64)
        hlen = np.zeros(k, dtype=np.int64)
        most = plan_chunks(self.start, self.nbr, self.wnn, k, bounds, hlen) if n else 0
        if n == 0:
            bounds[:] = 0
        self.bounds, self.hlen = bounds, hlen
        if self.hf.shape[0] != k or self.hf.shape[1] < most:
            size = int(most * 1.2) + 16 if k > 1 else 0
            self.hf = np.zeros((k, size, 3))
            self.ht = np.zeros((k, size, 3))
        self.planned = True


def _padded_to_csr(nbr, nn, hist, bridge, half):
    """A padded list (rows of nbr (n, cap) with nn used slots) -> CSR (nbr, nn, hist, bridge);
    a full list (half=False) keeps only the partners j > i."""
    n, cap = nbr.shape
    used = np.arange(cap)[None, :] < nn[:, None]
    keep = used if half else used & (nbr.astype(np.int64) > np.arange(n)[:, None])
    counts = keep.sum(axis=1).astype(np.uint32)
    out_bridge = bridge[keep] if bridge is not None else np.zeros(0, dtype=np.uint8)
    return nbr[keep], counts, hist[keep], out_bridge
