"""Plain numpy views of a dolfinx mesh: owned cells, tagged facets, and their gathering on one rank.

Indices returned here are geometry-node indices into ``mesh.geometry.x``
(what a picture or a file needs), not topological vertex indices.
Only entities owned by this rank are returned, so nothing is counted twice
when the ranks' pieces are put together.
"""

from __future__ import annotations

import numpy as np


def owned_cells(mesh) -> np.ndarray:
    """Geometry nodes of the cells owned by this rank, shape (n_cells, tdim + 1)."""
    tdim = mesh.topology.dim
    n_owned = mesh.topology.index_map(tdim).size_local
    return mesh.geometry.dofmap.array.reshape(-1, tdim + 1)[:n_owned]


def node_coordinates(mesh) -> np.ndarray:
    """Coordinates of this rank's geometry nodes, shape (n_nodes, gdim)."""
    return mesh.geometry.x[:, : mesh.geometry.dim]


def owned_cell_values(mesh, cell_tags) -> np.ndarray:
    """Tag value of each owned cell (0 where untagged), aligned with :func:`owned_cells`."""
    n_owned = mesh.topology.index_map(mesh.topology.dim).size_local
    values = np.zeros(n_owned, dtype=np.int32)
    keep = cell_tags.indices < n_owned
    values[cell_tags.indices[keep]] = cell_tags.values[keep]
    return values


def owned_tagged_facets(mesh, facet_tags, tag: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(facet indices, tag values) of the owned facets carrying ``tag`` (any tag if None)."""
    n_owned = mesh.topology.index_map(mesh.topology.dim - 1).size_local
    keep = facet_tags.indices < n_owned
    if tag is not None:
        keep &= facet_tags.values == tag
    return facet_tags.indices[keep], facet_tags.values[keep]


def outward_facet_nodes(mesh, facets: np.ndarray) -> np.ndarray:
    """Geometry nodes of boundary facets, ordered so the facet normal points out of the domain.

    Normal convention: a segment p0 -> p1 has normal (t_z, -t_x), the
    outward normal when the boundary is walked counter-clockwise; a triangle
    has normal (p1 - p0) x (p2 - p0).
    """
    from dolfinx.cpp.mesh import entities_to_geometry

    tdim = mesh.topology.dim
    mesh.topology.create_connectivity(tdim - 1, 0)
    mesh.topology.create_connectivity(tdim - 1, tdim)
    facets = np.asarray(facets, dtype=np.int32)
    nodes = entities_to_geometry(mesh._mesh, tdim - 1, facets, False).reshape(-1, tdim)
    if nodes.size == 0:
        return nodes
    x = node_coordinates(mesh)
    normals = facet_normals(x[nodes])
    inward = np.einsum("ij,ij->i", normals, x[nodes].mean(axis=1) - _adjacent_cell_centres(mesh, facets)) < 0
    nodes[inward, :2] = nodes[inward, 1::-1]
    return nodes


def facet_normals(vertices: np.ndarray) -> np.ndarray:
    """Unnormalised normals of segments (n, 2, 2) or triangles (n, 3, 3), see :func:`outward_facet_nodes`."""
    if vertices.shape[1] == 2:
        tangent = vertices[:, 1] - vertices[:, 0]
        return np.stack([tangent[:, 1], -tangent[:, 0]], axis=1)
    return np.cross(vertices[:, 1] - vertices[:, 0], vertices[:, 2] - vertices[:, 0])


def _adjacent_cell_centres(mesh, facets: np.ndarray) -> np.ndarray:
    """Centroid of the (first) cell attached to each facet."""
    tdim = mesh.topology.dim
    facet_to_cell = mesh.topology.connectivity(tdim - 1, tdim)
    cells = facet_to_cell.array[facet_to_cell.offsets[facets]]
    cell_nodes = mesh.geometry.dofmap.array.reshape(-1, tdim + 1)[cells]
    return node_coordinates(mesh)[cell_nodes].mean(axis=1)


def compact(points: np.ndarray, connectivity: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Keep only the points used by the connectivity and renumber it from 0 (int32)."""
    used, renumbered = np.unique(connectivity, return_inverse=True)
    return points[used].astype(np.float64), renumbered.reshape(connectivity.shape).astype(np.int32)


def gather_on_root(comm, points, connectivity, values, root: int = 0):
    """Concatenate every rank's (points, connectivity, values) on ``root``; None on the others."""
    pieces = comm.gather((points, connectivity, values), root=root)
    if comm.rank != root:
        return None
    offsets = np.cumsum([0] + [len(p) for p, _, _ in pieces[:-1]])
    return (
        np.concatenate([p for p, _, _ in pieces]),
        np.concatenate([c + offset for (_, c, _), offset in zip(pieces, offsets)]).astype(np.int32),
        np.concatenate([v for _, _, v in pieces]),
    )
