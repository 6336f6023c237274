"""A small tagged rectangle (x, z) for the verification cases and tests of both models."""
import numpy as np
from dolfinx import mesh as dmesh
from mpi4py import MPI

from meshes.tags import INLET, OUTLET, WALL


def tagged_rectangle(width, height, nx, nz, x0=None):
    """Rectangle [-W/2, W/2] x [0, H] of nx x nz x 2 triangles; INLET at z = 0 (whole floor),
    OUTLET at z = H, WALL at the sides. Returns (mesh, facet_tags)."""
    x0 = -0.5 * width if x0 is None else x0
    msh = dmesh.create_rectangle(MPI.COMM_SELF, [np.array([x0, 0.0]), np.array([x0 + width, height])],
                                 [nx, nz], dmesh.CellType.triangle)
    fdim = 1
    tol = 1e-12 * max(width, height)
    groups = [
        (INLET, lambda x: np.isclose(x[1], 0.0, atol=tol)),
        (OUTLET, lambda x: np.isclose(x[1], height, atol=tol)),
        (WALL, lambda x: np.isclose(x[0], x0, atol=tol) | np.isclose(x[0], x0 + width, atol=tol)),
    ]
    indices, values = [], []
    for tag, where in groups:
        f = dmesh.locate_entities_boundary(msh, fdim, where)
        indices.append(f)
        values.append(np.full(f.size, tag, dtype=np.int32))
    indices = np.concatenate(indices)
    values = np.concatenate(values)
    order = np.argsort(indices)
    return msh, dmesh.meshtags(msh, fdim, indices[order], values[order])
