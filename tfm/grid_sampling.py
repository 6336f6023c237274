"""Finite-element values (at cell centres or CG1 nodes) onto a regular (x, z) grid of points, and a
Function's values at given points (``point_values``).

    sampler = GridSampler(points, x, z, inside=grid_inside(mesh, x, z))
    grid = sampler(values)            # (len(z), len(x)); NaN where ``inside`` is False

The values are interpolated linearly over the Delaunay triangulation of the points (scipy's
LinearNDInterpolator; the triangulation is built once and reused for every call, so sampling at
every step is cheap), and taken from the nearest point at grid points inside the mesh but outside
the convex hull of the points (a cell-centre hull stops half a cell short of the walls). Grid
points outside the mesh (beside a V base) are NaN, as in the CFD-DEM gas sampling
(studies.runs.gas_averages), so the two models' fields compare cell by cell.
"""
from __future__ import annotations

import numpy as np


def grid_points(x, z):
    """(len(z) * len(x), 2) points of the grid, row by row (z rows, x columns)."""
    X, Z = np.meshgrid(np.asarray(x, float), np.asarray(z, float))
    return np.column_stack([X.ravel(), Z.ravel()])


def grid_inside(mesh, x, z):
    """Boolean (len(z), len(x)): True where the grid point lies in a cell of ``mesh`` (any rank's)."""
    from dolfinx import geometry
    from mpi4py import MPI

    pts2 = grid_points(x, z)
    pts = np.zeros((len(pts2), 3))
    pts[:, :2] = pts2
    tree = geometry.BoundingBoxTree(mesh, mesh.topology.dim)
    cells = geometry.compute_colliding_cells(mesh, geometry.compute_collisions(tree, pts), pts)
    local = np.array([len(cells.links(i)) > 0 for i in range(len(pts))], dtype=bool)
    found = np.zeros(len(pts), dtype=np.int8)
    mesh.comm.Allreduce(local.astype(np.int8), found, op=MPI.MAX)  # buffer form: elementwise on arrays
    return found.astype(bool).reshape(len(z), len(x))


class GridSampler:
    """Linear interpolation from fixed scattered points to the grid (module docstring)."""

    def __init__(self, points, x, z, inside=None):
        from scipy.interpolate import NearestNDInterpolator
        from scipy.spatial import Delaunay

        points = np.asarray(points, float)[:, :2]
        # the triangulation of a point set with cocircular points (a mirror-symmetric mesh has many)
        # depends on the points' order: taken in lexicographic order, it does not depend on how the
        # points were gathered (one process or several)
        self.order = np.lexsort((points[:, 1], points[:, 0]))
        self.points = points[self.order]
        self.shape = (len(z), len(x))
        self.grid = grid_points(x, z)
        self.tri = Delaunay(self.points)
        self.simplex = self.tri.find_simplex(self.grid)
        self.hull = self.simplex >= 0
        # barycentric weights of the grid points in their triangles (scipy's transform)
        T = self.tri.transform[self.simplex[self.hull]]
        b = np.einsum("ijk,ik->ij", T[:, :2, :], self.grid[self.hull] - T[:, 2, :])
        self.weights = np.column_stack([b, 1.0 - b.sum(axis=1)])
        self.vertices = self.tri.simplices[self.simplex[self.hull]]
        self._nearest = NearestNDInterpolator(self.points, np.arange(len(self.points)))
        self.nearest = self._nearest(self.grid[~self.hull]).astype(int)
        self.inside = np.ones(self.shape, bool) if inside is None else np.asarray(inside, bool)

    def __call__(self, values):
        values = np.asarray(values, float)[self.order]
        out = np.empty(len(self.grid))
        out[self.hull] = np.einsum("ij,ij->i", values[self.vertices], self.weights)
        out[~self.hull] = values[self.nearest]
        out = out.reshape(self.shape)
        return np.where(self.inside, out, np.nan)


def sample_on_grid(centres, values, x, z):
    """Values at the points ``centres`` -> array (len(z), len(x)) on the regular grid x (columns),
    z (rows): linear inside the convex hull of the points, nearest point outside it."""
    return GridSampler(centres, x, z)(values)


def point_values(function, points):
    """Values of a dolfinx Function (or a sub-function of a mixed one) at (n, 2) points of one process's
    mesh (serial verification cases): (n,) for a scalar, (n, k) for a k-vector. A point outside the
    mesh raises ValueError."""
    from dolfinx import geometry

    mesh = function.function_space.mesh
    pts = np.zeros((len(points), 3))
    pts[:, :2] = np.asarray(points, float)[:, :2]
    tree = geometry.BoundingBoxTree(mesh, mesh.topology.dim)
    cells = geometry.compute_colliding_cells(mesh, geometry.compute_collisions(tree, pts), pts)
    first = []
    for i in range(len(pts)):
        links = cells.links(i)
        if len(links) == 0:
            raise ValueError(f"point {pts[i, :2]} lies outside the mesh")
        first.append(links[0])
    values = function.eval(pts, np.asarray(first, dtype=np.int32))
    return values[:, 0] if values.shape[1] == 1 else values
