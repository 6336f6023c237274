"""Turn a :class:`~meshes.layout.Layout` into a tagged, meshed gmsh model (OpenCASCADE kernel).

gmsh is imported lazily: importing it resets the SIGINT handler until the
next ``gmsh.finalize()``, which :func:`gmsh_session` always calls.
"""

from __future__ import annotations

import math
from contextlib import contextmanager

from meshes import tags
from meshes.geometry import MeshSpec
from meshes.layout import Layout
from meshes.sizing import add_inlet_refinement

TRIANGLE_ALGORITHM = {"none": 6, "extrude": 6, "revolve": 1}
"""gmsh surface algorithm per sweep: Frontal-Delaunay (6) on planes; MeshAdapt (1) on the
curved walls of a revolved solid, where it leaves the tetrahedra far fewer slivers
(worst radius ratio about 0.1-0.3 against 0.01-0.3 on coarse cones)."""

TETRAHEDRON_ALGORITHM = 1
"""Delaunay: the same mesh run after run (gmsh 4.8's HXT is not reproducible)."""


@contextmanager
def gmsh_session(model_name: str = "spoutbed"):
    """Initialise gmsh quietly with a fresh model, yield the module, always finalise.

    gmsh has one global state per process: do not hold another gmsh session
    open around this one.
    """
    import gmsh

    gmsh.initialize(readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(model_name)
        yield gmsh
    finally:
        gmsh.finalize()


def mesh_layout(gmsh, layout: Layout, spec: MeshSpec) -> None:
    """Draw the layout, tag its regions, refine near the inlet and generate the cells."""
    domain = draw(gmsh, layout, mirrored=spec.mirrored)
    refine = tag_regions(gmsh, layout, domain)
    add_inlet_refinement(gmsh, refine, layout.tdim, spec)
    gmsh.option.setNumber("Mesh.Algorithm", TRIANGLE_ALGORITHM[layout.sweep])
    gmsh.option.setNumber("Mesh.Algorithm3D", TETRAHEDRON_ALGORITHM)
    gmsh.model.mesh.generate(layout.tdim)


MIRROR_X = (-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)
"""The reflection x -> -x as gmsh's 4 x 4 affine matrix (by rows)."""


def draw(gmsh, layout: Layout, mirrored: bool = False) -> list[int]:
    """Add the outline as a plane surface, sweep it if asked; return the domain entity tags.

    An extrusion is structured (``layout.layers`` layers, tetrahedra from split
    prisms); a revolution is meshed unstructured. ``mirrored`` (planar outlines symmetric about
    x = 0): the surface is split along the axis and the half x < 0 meshed as the mirror image of
    the half x > 0 (gmsh's periodic meshing with the reflection MIRROR_X).
    """
    occ = gmsh.model.occ
    points = [occ.addPoint(*layout.embed(h, z)) for h, z in layout.outline]
    lines = [occ.addLine(a, b) for a, b in zip(points, points[1:] + points[:1])]
    surface = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    if mirrored:
        return _mirrored_halves(gmsh, surface, layout)
    if layout.sweep == "extrude":
        occ.extrude([(2, surface)], 0.0, layout.depth, 0.0, numElements=[layout.layers])
    elif layout.sweep == "revolve":
        occ.revolve([(2, surface)], 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0 * math.pi)
    occ.synchronize()
    return [tag for _, tag in gmsh.model.getEntities(layout.tdim)]


def _mirrored_halves(gmsh, surface: int, layout: Layout) -> list[int]:
    """Split the planar ``surface`` along x = 0 between the outline's lowest and highest points on
    the axis and make the left half's mesh the reflection of the right one's; return both halves."""
    occ = gmsh.model.occ
    heights = [z for _, z in layout.outline]
    axis = occ.addLine(occ.addPoint(*layout.embed(0.0, min(heights))), occ.addPoint(*layout.embed(0.0, max(heights))))
    occ.fragment([(2, surface)], [(1, axis)])
    occ.synchronize()
    halves = [tag for _, tag in gmsh.model.getEntities(2)]
    side = {tag: occ.getCenterOfMass(2, tag)[0] for tag in halves}
    left, right = [t for t in halves if side[t] < 0.0], [t for t in halves if side[t] > 0.0]
    if len(left) != 1 or len(right) != 1:
        raise RuntimeError(f"mirrored mesh: the axis split the outline into {len(halves)} pieces, not two halves")
    gmsh.model.mesh.setPeriodic(2, left, right, list(MIRROR_X))
    return left + right


def tag_regions(gmsh, layout: Layout, domain: list[int]) -> list[int]:
    """Add physical groups (named as in ``tags.NAMES``); return the boundary entities to refine near.

    A boundary piece lying inside a region's box gets that region's tag,
    every other boundary piece is a wall, the domain cells are fluid.
    """
    tdim, eps = layout.tdim, layout.tolerance
    boundary = _boundary_of(gmsh, tdim, domain)
    claimed: dict[int, set[int]] = {}
    for tag, box in layout.regions:
        inside = _inside(gmsh, box, tdim, eps) & boundary
        if not inside:
            raise RuntimeError(f"no boundary piece found for tag {tag} in {box}")
        overlap = [other for other, pieces in claimed.items() if pieces & inside]
        if overlap:
            raise RuntimeError(f"boundary pieces claimed by tags {tag} and {overlap}")
        claimed[tag] = inside
    claimed[tags.WALL] = boundary.difference(*claimed.values())

    names = {tag: name for name, tag in tags.NAMES.items()}
    for tag, pieces in claimed.items():
        if pieces:
            gmsh.model.addPhysicalGroup(tdim - 1, sorted(pieces), tag)
            gmsh.model.setPhysicalName(tdim - 1, tag, names[tag])
    for name, tag in tags.CELL_NAMES.items():
        gmsh.model.addPhysicalGroup(tdim, domain, tag)
        gmsh.model.setPhysicalName(tdim, tag, name)
    return sorted(_inside(gmsh, layout.refine, tdim, eps) & boundary)


def _boundary_of(gmsh, tdim: int, domain: list[int]) -> set[int]:
    """Tags of the (tdim-1)-entities bounding the domain."""
    pieces = gmsh.model.getBoundary([(tdim, t) for t in domain], combined=True, oriented=False)
    return {abs(t) for _, t in pieces}


def _inside(gmsh, box, tdim: int, eps: float) -> set[int]:
    """Tags of the (tdim-1)-entities lying entirely inside the box."""
    found = gmsh.model.getEntitiesInBoundingBox(*box.gmsh_bounds(tdim, eps), dim=tdim - 1)
    return {t for _, t in found}
