"""Boundary pieces as point clouds with connectivity: what the DEM needs for its walls."""

from __future__ import annotations

import numpy as np

from meshes.arrays import compact, node_coordinates, outward_facet_nodes, owned_tagged_facets


def boundary_facets(bundle, tag: int) -> tuple[np.ndarray, np.ndarray]:
    """Facets carrying ``tag`` as (points (n_vertices, gdim) float64, facets (n_facets, gdim) int32).

    Segments in 2D, triangles in 3D, numbered into ``points``; each facet is
    ordered so its normal points out of the fluid domain (into the wall):
    a segment p0 -> p1 has normal (t_z, -t_x), a triangle (p1 - p0) x (p2 - p0).
    Only this rank's facets are returned (all of them in a serial run).
    """
    mesh = bundle.mesh
    facets, _ = owned_tagged_facets(mesh, bundle.facet_tags, tag)
    nodes = outward_facet_nodes(mesh, facets)
    if nodes.size == 0:
        gdim = mesh.geometry.dim
        return np.empty((0, gdim), dtype=np.float64), np.empty((0, gdim), dtype=np.int32)
    return compact(node_coordinates(mesh), nodes)
