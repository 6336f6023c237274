"""A small tagged rectangle (x, z) for the verification cases and tests of both models."""
import numpy as np
from dolfinx import mesh as dmesh
from mpi4py import MPI

from meshes.tags import AXIS, INLET, OUTLET, WALL


def tagged_rectangle(width, height, nx, nz, x0=None, axis=False):
    """Rectangle [-W/2, W/2] x [0, H] of nx x nz x 2 triangles; INLET at z = 0 (whole floor),
    OUTLET at z = H, WALL at the sides. ``axis``: the (r, z) half plane of a pipe of radius W instead,
    [0, W] x [0, H] with AXIS at r = 0 and WALL at r = W. Returns (mesh, facet_tags)."""
    x0 = 0.0 if axis else -0.5 * width if x0 is None else x0
    msh = dmesh.create_rectangle(MPI.COMM_SELF, [np.array([x0, 0.0]), np.array([x0 + width, height])],
                                 [nx, nz], dmesh.CellType.triangle)
    fdim = 1
    tol = 1e-12 * max(width, height)
    groups = [
        (INLET, lambda x: np.isclose(x[1], 0.0, atol=tol)),
        (OUTLET, lambda x: np.isclose(x[1], height, atol=tol)),
        (WALL, lambda x: (np.isclose(x[0], x0, atol=tol) & (not axis)) | np.isclose(x[0], x0 + width, atol=tol)),
    ]
    if axis:
        groups.append((AXIS, lambda x: np.isclose(x[0], x0, atol=tol)))
    indices, values = [], []
    for tag, where in groups:
        f = dmesh.locate_entities_boundary(msh, fdim, where)
        indices.append(f)
        values.append(np.full(f.size, tag, dtype=np.int32))
    indices = np.concatenate(indices)
    values = np.concatenate(values)
    order = np.argsort(indices)
    return msh, dmesh.meshtags(msh, fdim, indices[order], values[order])


def stretched(n, length, first):
    """n + 1 node positions on [0, length] whose first interval is ``first`` and the rest grow
    geometrically (x_i = length (e^(a i/n) - 1)/(e^a - 1)); uniform when n first >= length."""
    from scipy.optimize import brentq
    if first * n >= length:
        return np.linspace(0.0, length, n + 1)
    a = brentq(lambda a: length * np.expm1(a / n) / np.expm1(a) - first, 1e-9, 200.0)
    return length * np.expm1(a * np.linspace(0.0, 1.0, n + 1)) / np.expm1(a)


def jet_half_plane(slot, half_width, length, nx, nz, first_x, first_z):
    """Half of a plane jet's domain, [0, half_width] x [0, length] (x across, z along the jet), of
    nx x nz x 2 triangles graded from the slot's edge (meshes.rectangle.stretched: first intervals
    first_x, first_z): INLET on z = 0 for x <= slot/2 (the half slot), WALL on the rest of the floor
    and on the symmetry axis x = 0 (a slip wall stands for the symmetry plane), OUTLET on the far
    side x = half_width and the top z = length (open: the jet entrains through them). Returns
    (mesh, facet_tags)."""
    msh = dmesh.create_rectangle(MPI.COMM_SELF, [np.array([0.0, 0.0]), np.array([1.0, 1.0])], [nx, nz],
                                 dmesh.CellType.triangle)
    X = msh.geometry.x
    X[:, 0] = np.interp(X[:, 0], np.linspace(0.0, 1.0, nx + 1), stretched(nx, half_width, first_x))
    X[:, 1] = np.interp(X[:, 1], np.linspace(0.0, 1.0, nz + 1), stretched(nz, length, first_z))
    tol = 1e-9 * max(half_width, length)
    facets = dmesh.locate_entities_boundary(msh, 1, lambda x: np.full(x.shape[1], True))
    mid = dmesh.compute_midpoints(msh, 1, facets)
    on_floor, on_axis = np.isclose(mid[:, 1], 0.0, atol=tol), np.isclose(mid[:, 0], 0.0, atol=tol)
    values = np.full(facets.size, OUTLET, dtype=np.int32)
    values[on_axis | on_floor] = WALL
    values[on_floor & (mid[:, 0] < 0.5 * slot)] = INLET
    order = np.argsort(facets)
    return msh, dmesh.meshtags(msh, 1, facets[order], values[order])
