"""Which triangle of a 2D x-z mesh holds each particle centre, found in numba.

Built once from the dolfinx cell geometry (affine triangles): per cell the inverse of the map from
the reference triangle, so that the barycentric coordinates of a point are
    (l1, l2) = J^-1 (X - X0),  l0 = 1 - l1 - l2,    J = [X1 - X0, X2 - X0],
and the gradients of the barycentrics (grad l_k, constant per cell) for interpolation. A uniform
background grid of square bins lists the cells whose bounding box meets each bin (CSR), so that a
point is tested against a handful of candidates. A 3D particle at (x, y, z) is located at (x, z).
A point inside no cell (within a relative tolerance) gets cell -1.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

TOL = 1e-10
"""Barycentric tolerance: a point on a shared edge belongs to one of its two cells."""


@dataclass
class CellGeometry:
    """Affine triangles: x0 (nc, 2) first vertex, jinv (nc, 2, 2) inverse Jacobian, grad
    (nc, 3, 2) gradients of the barycentrics, area (nc,); the bin grid lo (2,), size, shape (2,),
    bin_start (nbins + 1,), bin_cells (CSR list of candidate cells)."""
    x0: np.ndarray
    jinv: np.ndarray
    grad: np.ndarray
    area: np.ndarray
    lo: np.ndarray
    size: float
    shape: np.ndarray
    bin_start: np.ndarray
    bin_cells: np.ndarray

    @property
    def n_cells(self):
        return self.area.shape[0]


def cell_vertices(msh):
    """(nc, 3, 2) vertex coordinates of the local cells of a 2D affine triangle mesh, in the cell's
    local vertex order (that of the geometry dofmap, matching the dof layout of the spaces)."""
    if msh.topology.cell_type.name != "triangle" or msh.geometry.dim != 2:
        raise ValueError("particle_locate: needs a 2D mesh of affine triangles "
                         f"(got {msh.topology.cell_type.name} in {msh.geometry.dim}D)")
    n_local = msh.topology.index_map(2).size_local
    dofs = msh.geometry.dofmap.array.reshape(-1, 3)[:n_local]
    return msh.geometry.x[dofs][:, :, :2].copy()


def build_cell_geometry(msh, bin_factor=1.0) -> CellGeometry:
    """Inverse maps, barycentric gradients and the bin grid (bin side = bin_factor x mean cell size)."""
    xy = cell_vertices(msh)
    x0 = np.ascontiguousarray(xy[:, 0])
    jac = np.stack([xy[:, 1] - xy[:, 0], xy[:, 2] - xy[:, 0]], axis=2)     # columns X1-X0, X2-X0
    det = jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0]
    jinv = np.linalg.inv(jac)
    grad = np.empty((xy.shape[0], 3, 2))
    grad[:, 1] = jinv[:, 0, :]
    grad[:, 2] = jinv[:, 1, :]
    grad[:, 0] = -grad[:, 1] - grad[:, 2]
    area = 0.5 * np.abs(det)
    lo = xy.reshape(-1, 2).min(axis=0)
    hi = xy.reshape(-1, 2).max(axis=0)
    size = bin_factor * float(np.sqrt(2.0 * area.mean()))
    shape = np.maximum(np.ceil((hi - lo) / size).astype(np.int64), 1)
    start, cells = _bin_cells(xy, lo, size, shape)
    return CellGeometry(x0, np.ascontiguousarray(jinv), grad, area, lo, size, shape, start, cells)


def _bin_cells(xy, lo, size, shape):
    """CSR lists of the cells whose bounding box overlaps each bin (row-major bins, x fastest)."""
    bmin = np.clip(np.floor((xy.min(axis=1) - lo) / size).astype(np.int64), 0, shape - 1)
    bmax = np.clip(np.floor((xy.max(axis=1) - lo) / size).astype(np.int64), 0, shape - 1)
    counts = (bmax[:, 0] - bmin[:, 0] + 1) * (bmax[:, 1] - bmin[:, 1] + 1)
    owners = np.repeat(np.arange(xy.shape[0]), counts)
    bins = np.empty(counts.sum(), dtype=np.int64)
    _fill_bins(bmin, bmax, shape[0], counts, bins)
    order = np.argsort(bins, kind="stable")
    start = np.zeros(shape[0] * shape[1] + 1, dtype=np.int64)
    np.add.at(start, bins + 1, 1)
    return np.cumsum(start), owners[order].astype(np.int64)


@njit(cache=True)
def _fill_bins(bmin, bmax, nx, counts, bins):
    k = 0
    for c in range(bmin.shape[0]):
        for j in range(bmin[c, 1], bmax[c, 1] + 1):
            for i in range(bmin[c, 0], bmax[c, 0] + 1):
                bins[k] = j * nx + i
                k += 1


@njit(inline="always")
def barycentric(x0, jinv, c, px, pz, lam):
    """Barycentric coordinates of (px, pz) in cell c, written into lam (3,)."""
    dx = px - x0[c, 0]
    dz = pz - x0[c, 1]
    lam[1] = jinv[c, 0, 0] * dx + jinv[c, 0, 1] * dz
    lam[2] = jinv[c, 1, 0] * dx + jinv[c, 1, 1] * dz
    lam[0] = 1.0 - lam[1] - lam[2]


@njit(parallel=True, cache=True)
def _locate(points, x0, jinv, lo, size, nx, nz, bin_start, bin_cells, cells, lam_out):
    n = points.shape[0]
    for p in prange(n):
        px = points[p, 0]
        pz = points[p, 2]
        lam = np.empty(3)
        cells[p] = -1
        i = int(np.floor((px - lo[0]) / size))
        j = int(np.floor((pz - lo[1]) / size))
        if i < 0 or j < 0 or i >= nx or j >= nz:
            continue
        b = j * nx + i
        best, best_min = -1, -np.inf
        for k in range(bin_start[b], bin_start[b + 1]):
            c = bin_cells[k]
            barycentric(x0, jinv, c, px, pz, lam)
            m = min(lam[0], min(lam[1], lam[2]))
            if m > best_min:
                best_min = m
                best = c
                if m >= 0.0:
                    break
        if best >= 0 and best_min >= -TOL:
            cells[p] = best
            barycentric(x0, jinv, best, px, pz, lam)
            for a in range(3):
                lam_out[p, a] = lam[a]


def locate(geom: CellGeometry, points):
    """Cells (n,) int64 (-1 outside) and barycentrics (n, 3) of 3D points (n, 3), located at (x, z)."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    n = points.shape[0]
    cells = np.empty(n, dtype=np.int64)
    lam = np.zeros((n, 3))
    _locate(points, geom.x0, geom.jinv, geom.lo, geom.size, int(geom.shape[0]), int(geom.shape[1]),
            geom.bin_start, geom.bin_cells, cells, lam)
    return cells, lam
