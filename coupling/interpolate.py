"""Gas fields at the particles, from the located cell's dofs (numba, no per-particle Python).

Fields on affine triangles in barycentric coordinates l0, l1, l2 (coupling.particle_locate):
- P1 scalar/vector: f = sum_k f_k l_k, grad f = sum_k f_k grad l_k (constant per cell);
- P2 vector (basix/DOLFINx order: vertices 0-2, then edges 0-2, edge k opposite vertex k):
  phi_k = l_k (2 l_k - 1), phi_{3+k} = 4 l_i l_j ({i, j} = {0, 1, 2} minus k), so
  grad phi_k = (4 l_k - 1) grad l_k and grad phi_{3+k} = 4 (l_i grad l_j + l_j grad l_i);
- cell means: P1 the mean of the vertex values; P2 the mean of the edge values (the vertex
  functions of P2 integrate to zero on a triangle, each edge function to A/3). Exact.
Mesh coordinates (X, Z) are the particles' (x, z); the vorticity of the planar gas velocity is along y:
w_y = du_x/dz - du_z/dx.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

_EDGE = np.array([[1, 2], [0, 2], [0, 1]], dtype=np.int64)


@dataclass
class CellDofs:
    """Per-cell dof indices: vel (nc, 3 or 6) of the velocity space's nodes (block size 2: the
    x component of node d is entry 2d, z is 2d+1 of Function.x.array), p (nc, 3) of the CG1
    pressure, dg0 (nc,) of DG0 fields; degree of the velocity space."""
    vel: np.ndarray
    p: np.ndarray
    dg0: np.ndarray
    degree: int


def dof_table(space, n_cells):
    """(nc, dofs per cell) int64 dof (node) indices of a space's local cells."""
    per_cell = space.dofmap.dof_layout.num_dofs
    return np.ascontiguousarray(space.dofmap.list.array.reshape(-1, per_cell)[:n_cells], dtype=np.int64)


def cell_dofs(V, Q, D0, n_cells):
    """CellDofs of a vector velocity space V (CG1 or CG2), a CG1 space Q and a DG0 space D0."""
    degree = V.ufl_element().degree()
    return CellDofs(dof_table(V, n_cells), dof_table(Q, n_cells), dof_table(D0, n_cells)[:, 0].copy(), int(degree))


def to_dg0(dofs: CellDofs, cell_values):
    """DG0 dof array (n_dofs, ...) from values per cell (nc, ...)."""
    cell_values = np.asarray(cell_values)
    out = np.empty_like(cell_values)
    out[dofs.dg0] = cell_values
    return out


def from_dg0(dofs: CellDofs, dof_values):
    """Values per cell from a DG0 dof array."""
    return np.asarray(dof_values)[dofs.dg0]


@njit(inline="always")
def _p2_weights(lam, w):
    for k in range(3):
        w[k] = lam[k] * (2.0 * lam[k] - 1.0)
    w[3] = 4.0 * lam[1] * lam[2]
    w[4] = 4.0 * lam[0] * lam[2]
    w[5] = 4.0 * lam[0] * lam[1]


@njit(parallel=True, cache=True)
def velocity_at(cells, lam, u, vel_dofs, degree, out):
    """out[p] = u(x_p) (n, 2); zero for particles outside the mesh (cell -1)."""
    for p in prange(cells.shape[0]):
        c = cells[p]
        out[p, 0] = 0.0
        out[p, 1] = 0.0
        if c < 0:
            continue
        w = np.empty(6)
        if degree == 2:
            _p2_weights(lam[p], w)
            nd = 6
        else:
            for k in range(3):
                w[k] = lam[p, k]
            nd = 3
        for k in range(nd):
            d = vel_dofs[c, k]
            out[p, 0] += w[k] * u[2 * d]
            out[p, 1] += w[k] * u[2 * d + 1]


@njit(parallel=True, cache=True)
def vorticity_at(cells, lam, u, vel_dofs, grad, degree, out):
    """out[p] = du_x/dz - du_z/dx at x_p (the y component of curl u); zero outside the mesh."""
    for p in prange(cells.shape[0]):
        c = cells[p]
        out[p] = 0.0
        if c < 0:
            continue
        dudz = 0.0
        dwdx = 0.0
        if degree == 2:
            for k in range(3):
                s = 4.0 * lam[p, k] - 1.0
                d = vel_dofs[c, k]
                dudz += u[2 * d] * s * grad[c, k, 1]
                dwdx += u[2 * d + 1] * s * grad[c, k, 0]
            for k in range(3):
                i = _EDGE[k, 0]
                j = _EDGE[k, 1]
                d = vel_dofs[c, 3 + k]
                gx = 4.0 * (lam[p, i] * grad[c, j, 0] + lam[p, j] * grad[c, i, 0])
                gz = 4.0 * (lam[p, i] * grad[c, j, 1] + lam[p, j] * grad[c, i, 1])
                dudz += u[2 * d] * gz
                dwdx += u[2 * d + 1] * gx
        else:
            for k in range(3):
                d = vel_dofs[c, k]
                dudz += u[2 * d] * grad[c, k, 1]
                dwdx += u[2 * d + 1] * grad[c, k, 0]
        out[p] = dudz - dwdx


@njit(parallel=True, cache=True)
def cell_mean_velocity(u, vel_dofs, degree, out):
    """out[c] = (1/A_c) int_c u dA (nc, 2), exact for P1 and P2."""
    for c in prange(vel_dofs.shape[0]):
        first = 3 if degree == 2 else 0
        sx = 0.0
        sz = 0.0
        for k in range(first, first + 3):
            d = vel_dofs[c, k]
            sx += u[2 * d]
            sz += u[2 * d + 1]
        out[c, 0] = sx / 3.0
        out[c, 1] = sz / 3.0


@njit(parallel=True, cache=True)
def cell_gradient_p1(f, dofs, grad, out):
    """out[c] = grad f on cell c (nc, 2) of a CG1 scalar f."""
    for c in prange(dofs.shape[0]):
        gx = 0.0
        gz = 0.0
        for k in range(3):
            v = f[dofs[c, k]]
            gx += v * grad[c, k, 0]
            gz += v * grad[c, k, 1]
        out[c, 0] = gx
        out[c, 1] = gz


@njit(parallel=True, cache=True)
def scalar_p1_at(cells, lam, f, dofs, out):
    """out[p] = f(x_p) of a CG1 scalar; NaN outside the mesh."""
    for p in prange(cells.shape[0]):
        c = cells[p]
        if c < 0:
            out[p] = np.nan
            continue
        s = 0.0
        for k in range(3):
            s += lam[p, k] * f[dofs[c, k]]
        out[p] = s


@njit(parallel=True, cache=True)
def cell_values_at(cells, values, out):
    """out[p] = values[cell of p] (per-cell values, NaN outside the mesh)."""
    for p in prange(cells.shape[0]):
        c = cells[p]
        out[p] = values[c] if c >= 0 else np.nan


@njit(cache=True)
def max_centroid_speed_over_h(u, vel_dofs, degree, inv_h):
    """max over cells of |u(centroid)| / h_c (1/s), with inv_h = 1 / h_c; serial (one pass over
    the cells is cheaper than waking the thread pool). At the centroid (l_k = 1/3) the P2 vertex
    functions are -1/9 and the edge functions 4/9; the P1 functions 1/3."""
    best = 0.0
    for c in range(vel_dofs.shape[0]):
        ux = 0.0
        uz = 0.0
        if degree == 2:
            for k in range(3):
                d = vel_dofs[c, k]
                ux -= u[2 * d] / 9.0
                uz -= u[2 * d + 1] / 9.0
            for k in range(3, 6):
                d = vel_dofs[c, k]
                ux += 4.0 * u[2 * d] / 9.0
                uz += 4.0 * u[2 * d + 1] / 9.0
        else:
            for k in range(3):
                d = vel_dofs[c, k]
                ux += u[2 * d] / 3.0
                uz += u[2 * d + 1] / 3.0
        s = np.sqrt(ux * ux + uz * uz) * inv_h[c]
        if s > best:
            best = s
    return best
