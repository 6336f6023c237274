"""The scene's planar mesh as plain arrays, meshed by the project's own gmsh recipe (meshes/).

The same layout, sizing and gmsh options as `spoutbed mesh` and the TFM (meshes.build.layout_for,
meshes.occ_model.mesh_layout), read back from gmsh instead of handed to dolfinx: node coordinates
(x, z), counter-clockwise cells, and the boundary edges of each tag (inlet, outlet, wall).

With ``recombine`` gmsh recombines the triangles into quadrilaterals (Blossom) at the same cell
size. The peer does not run on either by default: OpenFOAM v1912's twoPhaseEulerFoam diverges within
its first steps on both (the gas velocity at the orifice, then the energy equations), as on any
non-orthogonal mesh (cartesian.py); they stay here to try a case on the project's own mesh
(case.write_case(..., section=scene_section(scene))).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from meshes import tags


@dataclass
class Section:
    """A planar polygon mesh: points (n, 2) as (x, z) in m; cells, a list of counter-clockwise node
    index tuples (triangles or quadrilaterals); edges {tag name: (k, 2) node pairs} of the boundary."""
    points: np.ndarray
    cells: list
    edges: dict

    def _shoelace(self):
        """(signed areas (m,), area centroids (m, 2)) of the cells."""
        areas, cents = np.empty(len(self.cells)), np.empty((len(self.cells), 2))
        for c, cell in enumerate(self.cells):
            p = self.points[list(cell)]
            q = np.roll(p, -1, axis=0)
            cross = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
            a = 0.5 * cross.sum()
            areas[c] = a
            cents[c] = ((p + q) * cross[:, None]).sum(axis=0) / (6.0 * a)
        return areas, cents

    @property
    def centroids(self) -> np.ndarray:
        """(m, 2) cell area centroids: the cell centres of the extruded prisms as well."""
        return self._shoelace()[1]

    @property
    def areas(self) -> np.ndarray:
        """(m,) cell areas (m2), positive for counter-clockwise cells."""
        return self._shoelace()[0]


def counter_clockwise(points, cells):
    """The cells with any clockwise one (negative signed area) reversed."""
    out = []
    for cell in cells:
        p = points[list(cell)]
        q = np.roll(p, -1, axis=0)
        out.append(tuple(int(v) for v in (cell if (p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]).sum() > 0 else cell[::-1])))
    return out


def scene_section(scene, recombine: bool = False) -> Section:
    """Mesh the scene's planar section with the project's gmsh recipe (pseudo-2D slot scenes);
    quadrilaterals when ``recombine`` (module docstring)."""
    from meshes.build import layout_for
    from meshes.occ_model import gmsh_session, mesh_layout
    from studies.scene.meshing import geometry_of, mesh_spec_of
    spec = mesh_spec_of(scene)
    layout = layout_for(geometry_of(scene), spec)
    if layout.tdim != 2:
        raise ValueError("geometry.kind: the OpenFOAM peer extrudes planar (pseudo2d) meshes only")
    with gmsh_session("spoutbed-openfoam") as gmsh:
        if recombine:
            gmsh.option.setNumber("Mesh.RecombineAll", 1)
            gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)     # Blossom
        mesh_layout(gmsh, layout, spec)
        return _read_section(gmsh)


def _read_section(gmsh) -> Section:
    """Nodes, cells (triangles and quadrilaterals) and tagged boundary edges of the current gmsh model."""
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(node_tags)}
    points = np.asarray(coords, float).reshape(-1, 3)[:, :2]
    cells = []
    for etype, width in ((2, 3), (3, 4)):          # 3-node triangles, 4-node quadrilaterals
        _, nodes = gmsh.model.mesh.getElementsByType(etype)
        cells += [tuple(index[int(t)] for t in nodes[i:i + width]) for i in range(0, len(nodes), width)]
    names = {tag: name for name, tag in tags.NAMES.items()}
    edges = {}
    for dim, tag in gmsh.model.getPhysicalGroups(1):
        pairs = []
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            types, _, nodes = gmsh.model.mesh.getElements(1, entity)
            for etype, enodes in zip(types, nodes):
                if etype == 1:            # 2-node line
                    pairs += [index[int(t)] for t in enodes]
        edges[names[tag]] = np.array(pairs, dtype=np.int64).reshape(-1, 2)
    used = np.unique(np.concatenate([np.asarray(c) for c in cells]))
    return _compact(points, counter_clockwise(points, cells), edges, used)


def _compact(points, cells, edges, used):
    """Drop nodes no cell uses (gmsh keeps geometry points), renumbering the rest."""
    new = -np.ones(len(points), dtype=np.int64)
    new[used] = np.arange(len(used))
    return Section(points[used], [tuple(int(new[v]) for v in c) for c in cells],
                   {k: new[v] for k, v in edges.items()})
