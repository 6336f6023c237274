"""Rectangular (x, z) meshes with the facet tags of meshes.tags, for the coupled-solver tests."""
from types import SimpleNamespace

import numpy as np
from dolfinx import mesh
from mpi4py import MPI

from meshes import tags


def rectangle_bundle(width, height, nx, nz, inlet=False, outlet=False, diagonal="crossed", inlet_width=None):
    """[-width/2, width/2] x [0, height]: floor INLET (whole floor) or WALL, top OUTLET or WALL, sides WALL.
    ``inlet_width``: only the floor facets with |x| < inlet_width/2 are INLET (a jet), the rest WALL.

    Returns an object with ``.mesh`` and ``.facet_tags`` like meshes.build.MeshBundle."""
    m = mesh.create_rectangle(MPI.COMM_WORLD, [np.array([-width / 2, 0.0]), np.array([width / 2, height])],
                              [nx, nz], cell_type=mesh.CellType.triangle,
                              diagonal=getattr(mesh.DiagonalType, diagonal))
    fdim = 1
    m.topology.create_connectivity(fdim, 2)
    found = []
    half = width if inlet_width is None else inlet_width / 2
    for tag, where in ((tags.INLET if inlet else tags.WALL,
                        lambda x: np.isclose(x[1], 0.0) & (np.abs(x[0]) <= half + 1e-12)),
                       (tags.WALL, lambda x: np.isclose(x[1], 0.0)),
                       (tags.OUTLET if outlet else tags.WALL, lambda x: np.isclose(x[1], height)),
                       (tags.WALL, lambda x: np.isclose(np.abs(x[0]), width / 2))):
        facets = mesh.locate_entities_boundary(m, fdim, where)
        found.append((facets, np.full(len(facets), tag, dtype=np.int32)))
    facets = np.concatenate([f for f, _ in found])
    values = np.concatenate([v for _, v in found])
    facets, first = np.unique(facets, return_index=True)
    return SimpleNamespace(mesh=m, facet_tags=mesh.meshtags(m, fdim, facets, values[first]))
