"""Limited linear reconstruction of a cellwise-constant (DG0) field: the second-order part of the
solids transport (numerics.tfm_solids_transport = 'muscl').

For each cell K the least-squares gradient over its face neighbours j (Barth 1991),

    G_K = argmin sum_j (a_K + G . (x_j - x_K) - a_j)^2,

limited at the vertices of K (the vertex-based form of the Barth & Jespersen 1989 limiter; Kuzmin
2010): phi_K = min over the vertices v of K of min(1, (M_v - a_K)/(G . (x_v - x_K))) where
G . (x_v - x_K) > 0, (m_v - a_K)/(G . (x_v - x_K)) where < 0, with M_v, m_v the largest and smallest
a over the cells that share v (m_v no lower than 0); s_K = phi_K G_K. The reconstruction
a_K + s_K . (x - x_K) is linear along each facet, so bounding it at the vertices bounds it at every
point of every facet: within the range of the cells around, and >= 0. (Limited at the facet
midpoints only, the face values at the facet ends fell below zero, the implicit flux then had
coefficients of the wrong sign and a zhao2008-slot start made alpha_s = -1.5e-8 per step of 4e-6 s.)
For a linear field the vertex values lie within the range of the cells around each interior
vertex, so the limiter leaves the exact gradient there (second order where the field is smooth).

The slopes are of the old state and enter the implicit upwind flux multiplicatively: the facet
value of cell K is alpha_K^(n+1) (1 + q_K . (x - x_K)) with the relative slope q_K = s_K / alpha_K^n,
whose factor is >= 0 on the whole facet by the limiter. The flux stays linear in the new alpha_s
with non-negative coefficients, so the transport matrix keeps the M-matrix signs of first-order
upwind (alpha_s >= 0 for any dt) and is conservative; it is second order where the field is smooth,
first order where the limiter acts. (An additive correction alpha^(n+1) + s . (x_f - x_K) drained
nearly empty cells below zero: alpha_s = -1.0e-10 at t = 0.064 s of zhao2008-slot.)

Under MPI (dolfinx's shared-facet ghosting: every face neighbour of an owned cell is local) each rank
computes the slopes of its owned cells, and the ghosts take their owners' slopes. A vertex on the
partition is shared by cells of several ranks, so M_v and m_v are reduced over the ranks (a maximum
of the vertex's local extrema by a reverse scatter of the P1 vertex vector, then copied back to the
ghosts): the bounds, and so the slopes, are those of the serial run.
"""
from __future__ import annotations

import numpy as np
from dolfinx import fem
from petsc4py import PETSc


EMPTY_CELL = 1e-6
"""Cells with less solids than this keep the first-order upwind value (relative slope 0)."""


class LimitedSlopes:
    """Precomputed neighbours of the local cells; ``update(values)`` writes the relative limited slopes
    q = s / alpha of the DG0 values (dof order of the scalar space ``Q``) into ``self.slope`` (a DG0
    vector Function); ``self.centre`` holds the cell centroids. Vertices are the dofs of a P1 space
    (owned and ghost), which carry the cross-rank reduction of the vertex bounds."""

    def __init__(self, Q):
        mesh = Q.mesh
        tdim = mesh.topology.dim
        mesh.topology.create_connectivity(tdim, tdim - 1)
        mesh.topology.create_connectivity(tdim - 1, tdim)
        c2f = mesh.topology.connectivity(tdim, tdim - 1)
        f2c = mesh.topology.connectivity(tdim - 1, tdim)
        n_cells = mesh.topology.index_map(tdim).size_local + mesh.topology.index_map(tdim).num_ghosts
        V0 = fem.VectorFunctionSpace(mesh, ("DG", 0))
        self.slope, self.centre = fem.Function(V0), fem.Function(V0)
        self._q_dof = np.array([Q.dofmap.cell_dofs(k)[0] for k in range(n_cells)])
        self._v_dof = np.array([V0.dofmap.cell_dofs(k)[0] for k in range(n_cells)])
        self.centres = V0.tabulate_dof_coordinates()[self._v_dof, :2]
        self.centre.x.array.reshape(-1, 2)[self._v_dof] = self.centres
        per = c2f.links(0).size
        self.neighbours = np.full((n_cells, per), -1, dtype=np.int64)
        for k in range(n_cells):
            for i, f in enumerate(c2f.links(k)):
                cells = f2c.links(f)
                other = cells[cells != k]
                if other.size:
                    self.neighbours[k, i] = other[0]
        self.has = self.neighbours >= 0
        V1 = fem.FunctionSpace(mesh, ("CG", 1))
        self.vertices = np.array([V1.dofmap.cell_dofs(k) for k in range(n_cells)], dtype=np.int64)
        corners = V1.tabulate_dof_coordinates()[self.vertices.ravel(), :2]
        self.vertex_offsets = corners.reshape(n_cells, -1, 2) - self.centres[:, None, :]
        self.n_vertices = V1.dofmap.index_map.size_local + V1.dofmap.index_map.num_ghosts
        self._extremum = fem.Function(V1) if mesh.comm.size > 1 else None
        nb = np.where(self.has, self.neighbours, 0)
        d = np.where(self.has[..., None], self.centres[nb] - self.centres[:, None, :], 0.0)
        self._d = d
        normal = np.einsum("kji,kjl->kil", d, d)
        self._inverse = np.linalg.pinv(normal)

    def update(self, values):
        """self.slope = q = s / a, the relative limited slopes of ``values`` (DG0 dof order of Q); 0 in
        cells below EMPTY_CELL."""
        a = np.asarray(values)[self._q_dof]
        full = a >= EMPTY_CELL
        q = np.where(full[:, None], self.slopes(a) / np.where(full, a, 1.0)[:, None], 0.0)
        self.slope.x.array.reshape(-1, 2)[self._v_dof] = q
        self.slope.x.scatter_forward()

    def slopes(self, a):
        """Vertex-limited least-squares gradients of the cell values ``a`` (cell order; module
        docstring), (n_cells, 2)."""
        nb = np.where(self.has, self.neighbours, 0)
        diff = np.where(self.has, a[nb] - a[:, None], 0.0)
        grad = np.einsum("kil,kl->ki", self._inverse, np.einsum("kji,kj->ki", self._d, diff))
        lo, hi = self.vertex_bounds(a)
        delta = np.einsum("kji,ki->kj", self.vertex_offsets, grad)
        with np.errstate(divide="ignore", invalid="ignore"):
            up = np.where(delta > 1e-300, (hi - a[:, None]) / delta, np.inf)
            down = np.where(delta < -1e-300, (lo - a[:, None]) / delta, np.inf)
        phi = np.clip(np.minimum(up, down).min(axis=1), 0.0, 1.0)
        return grad * phi[:, None]

    def vertex_bounds(self, a):
        """(m, M), each (n_cells, vertices per cell): the smallest (no lower than 0) and largest value
        of ``a`` over the cells sharing each vertex of each cell."""
        flat = self.vertices.ravel()
        values = np.repeat(a, self.vertices.shape[1])
        lo, hi = np.full(self.n_vertices, np.inf), np.full(self.n_vertices, -np.inf)
        np.minimum.at(lo, flat, values)
        np.maximum.at(hi, flat, values)
        if self._extremum is not None:
            lo, hi = -self._across_ranks(-lo), self._across_ranks(hi)
        return np.maximum(lo[self.vertices], 0.0), hi[self.vertices]

    def _across_ranks(self, local):
        """The largest of each vertex's values over the ranks that hold it (owned and ghost entries
        of ``local``, P1 dof order): reverse scatter with MAX, then forward to the ghosts."""
        vec = self._extremum.vector
        with vec.localForm() as form:
            form.array[:] = local
        vec.ghostUpdate(addv=PETSc.InsertMode.MAX_VALUES, mode=PETSc.ScatterMode.REVERSE)
        vec.ghostUpdate(addv=PETSc.InsertMode.INSERT, mode=PETSc.ScatterMode.FORWARD)
        with vec.localForm() as form:
            return form.array.copy()
