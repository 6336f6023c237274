"""A cell grid over the triangle walls, so that finding the triangles near a point is O(1), not O(T).

Cells of size ``cell`` cover the triangles' bounding box grown by ``margin``; each cell lists every
triangle whose bounding box, grown by ``margin``, overlaps the cell. So a point farther than
``margin`` from all triangles of its cell (or outside the grid) is farther than ``margin`` from every
triangle. Walls are static: the grid is built once per simulation (and once per insertion).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit


@dataclass(frozen=True)
class TriangleGrid:
    """lo (3,) grid anchor (m), inv_cell (1/m), dims (3,) cells, start (ncell+1,) and items:
    triangles of cell c are items[start[c]:start[c+1]]; margin (m) the guaranteed reach."""
    lo: np.ndarray
    inv_cell: float
    dims: np.ndarray
    start: np.ndarray
    items: np.ndarray
    margin: float


@njit(cache=True)
def _fill(tris, margin, lo, inv_cell, dims, count_only, start, items):
    """Count (count_only) or list the triangles of every cell (bounding boxes grown by margin)."""
    fill = start[:-1].copy()
    for t in range(tris.shape[0]):
        c_lo = np.empty(3, dtype=np.int64)
        c_hi = np.empty(3, dtype=np.int64)
        for q in range(3):
            a = min(tris[t, 0, q], tris[t, 1, q], tris[t, 2, q]) - margin
            b = max(tris[t, 0, q], tris[t, 1, q], tris[t, 2, q]) + margin
            c_lo[q] = min(max(int((a - lo[q]) * inv_cell), 0), dims[q] - 1)
            c_hi[q] = min(max(int((b - lo[q]) * inv_cell), 0), dims[q] - 1)
        for c2 in range(c_lo[2], c_hi[2] + 1):
            for c1 in range(c_lo[1], c_hi[1] + 1):
                for c0 in range(c_lo[0], c_hi[0] + 1):
                    c = (c2 * dims[1] + c1) * dims[0] + c0
                    if count_only:
                        start[c + 1] += 1
                    else:
                        items[fill[c]] = t
                        fill[c] += 1


def triangle_grid(tris: np.ndarray, margin: float, cell: float, max_cells: int = 4_000_000) -> TriangleGrid:
    """The grid of the triangles (T, 3, 3) for queries up to ``margin`` (m) away, cells of about
    ``cell`` (m; coarsened to stay below max_cells)."""
    tris = np.ascontiguousarray(tris, dtype=np.float64).reshape(-1, 3, 3)
    if tris.shape[0] == 0:
        return TriangleGrid(np.zeros(3), 1.0, np.ones(3, dtype=np.int64), np.zeros(2, dtype=np.int64),
                            np.zeros(0, dtype=np.uint32), float(margin))
    pts = tris.reshape(-1, 3)
    lo = pts.min(axis=0) - margin - 1e-9
    hi = pts.max(axis=0) + margin + 1e-9
    cell = max(float(cell), 1e-12)
    dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    if int(np.prod(dims)) > max_cells:
        cell *= (np.prod(dims) / max_cells) ** (1.0 / 3.0) * 1.01
        dims = np.maximum(np.ceil((hi - lo) / cell).astype(np.int64), 1)
    inv = 1.0 / cell
    start = np.zeros(int(np.prod(dims)) + 1, dtype=np.int64)
    _fill(tris, float(margin), lo, inv, dims, True, start, np.zeros(0, dtype=np.uint32))
    np.cumsum(start, out=start)
    items = np.zeros(int(start[-1]), dtype=np.uint32)
    _fill(tris, float(margin), lo, inv, dims, False, start, items)
    return TriangleGrid(lo, inv, dims, start, items, float(margin))


@njit(cache=True)
def grid_cell(px, py, pz, lo, inv_cell, dims):
    """The cell index of a point, or -1 outside the grid (then no triangle is within its margin)."""
    a = (px - lo[0]) * inv_cell
    b = (py - lo[1]) * inv_cell
    c = (pz - lo[2]) * inv_cell
    if not (a >= 0.0 and b >= 0.0 and c >= 0.0):
        return -1
    i0, i1, i2 = int(a), int(b), int(c)
    if i0 >= dims[0] or i1 >= dims[1] or i2 >= dims[2]:
        return -1
    return (i2 * dims[1] + i1) * dims[0] + i0
