"""The cell-size law near the inlet, as a gmsh field and as an analytic cell count.

Size law (one formula for both uses): with d the distance to the inlet
(the inlet boundary plus the walls of the inlet channel, if any),

    h(d) = h_i + (h - h_i) * min(d / d_r, 1),

h_i = ``inlet_cell_size``, h = ``cell_size``, d_r = ``refine_distance``.
gmsh realises it with a Distance field feeding a Threshold field;
:func:`expected_cells` integrates the number of cells it implies.
"""

from __future__ import annotations

import math

import numpy as np

from meshes.geometry import MeshSpec
from meshes.layout import Layout

REGULAR_CELL_MEASURE = {2: math.sqrt(3.0) / 4.0, 3: 1.0 / (6.0 * math.sqrt(2.0))}
"""Area (volume) of the equilateral triangle (regular tetrahedron) of unit edge."""

GMSH_CELLS_PER_IDEAL_CELL = {2: 1.03, 3: 0.55}
"""Cells gmsh makes per ideal (equilateral) cell of the target size.

Frontal-Delaunay triangles match the target closely (a few per cent more);
Delaunay tetrahedra come out larger than the regular tetrahedron of edge h,
about half the ideal count.  Calibrated on the slot and conical beds of the
tests: 2D within about 5 %, 3D within about 15 %.
"""

TETS_PER_PRISM = 3


def size_at_distance(distance, spec: MeshSpec):
    """Target cell size (m) at a distance (m) from the inlet: the size law above."""
    ramp = np.clip(np.asarray(distance, dtype=float) / spec.refine_distance, 0.0, 1.0)
    return spec.inlet_cell_size + (spec.cell_size - spec.inlet_cell_size) * ramp


def add_inlet_refinement(gmsh, entities: list[int], tdim: int, spec: MeshSpec) -> None:
    """Make the size law the background mesh size, measured from the given boundary entities.

    ``entities`` are curves (tdim 2) or surfaces (tdim 3).  Sizes from points,
    curvature and boundary extension are switched off so the field alone rules.
    """
    field = gmsh.model.mesh.field
    distance = field.add("Distance")
    field.setNumbers(distance, "CurvesList" if tdim == 2 else "SurfacesList", entities)
    field.setNumber(distance, "NumPointsPerCurve", 100 if tdim == 2 else 40)
    threshold = field.add("Threshold")
    field.setNumber(threshold, "InField", distance)
    field.setNumber(threshold, "SizeMin", spec.inlet_cell_size)
    field.setNumber(threshold, "SizeMax", spec.cell_size)
    field.setNumber(threshold, "DistMin", 0.0)
    field.setNumber(threshold, "DistMax", spec.refine_distance)
    field.setAsBackgroundMesh(threshold)
    for option in ("MeshSizeExtendFromBoundary", "MeshSizeFromPoints", "MeshSizeFromCurvature"):
        gmsh.option.setNumber(f"Mesh.{option}", 0)


def expected_cells(layout: Layout, spec: MeshSpec) -> int:
    """Analytic cell count of the layout meshed with the size law; no gmsh, a few tens of ms.

    Unstructured cells: GMSH_CELLS_PER_IDEAL_CELL times the integral over the
    domain of 1 / (measure of the regular cell of size h(d)).  An extruded slot:
    the triangles of its section, times the layers, times three tetrahedra
    per prism.
    """
    if layout.sweep == "extrude":
        section = ideal_cell_integral(layout, spec, tdim=2, revolved=False)
        return max(1, round(GMSH_CELLS_PER_IDEAL_CELL[2] * section)) * layout.layers * TETS_PER_PRISM
    integral = ideal_cell_integral(layout, spec, tdim=layout.tdim, revolved=layout.revolved)
    return max(1, round(GMSH_CELLS_PER_IDEAL_CELL[layout.tdim] * integral))


def ideal_cell_integral(layout: Layout, spec: MeshSpec, tdim: int, revolved: bool,
                        samples: int = 1200) -> float:
    """Integral of 1 / (regular tdim-cell of edge h(d)) over the section (or its revolution).

    Midpoint rule over the half section {0 <= h <= half_width(z)}: ``samples``
    points in z, ``samples // 4`` across, scaled by the layout's measure factor.
    """
    profile = layout.profile
    z_edges = np.linspace(profile.z_bottom, profile.height, samples + 1)
    z = 0.5 * (z_edges[1:] + z_edges[:-1])
    s = (np.arange(samples // 4) + 0.5) / (samples // 4)
    half_width = profile.half_width_at(z)
    h = s[None, :] * half_width[:, None]
    dA = (np.diff(z_edges) * half_width)[:, None] / s.size
    weight = h if revolved else 1.0
    size = size_at_distance(_distance_to_inlet(h, z[:, None], profile), spec)
    density = 1.0 / (REGULAR_CELL_MEASURE[tdim] * size**tdim)
    return layout.measure_factor * float(np.sum(density * weight * dA))


def _distance_to_inlet(h, z, profile):
    """Distance in the half section from (h, z) to the inlet segment and the channel wall."""
    bottom, radius = profile.z_bottom, profile.inlet_half_width
    to_inlet = np.hypot(np.clip(h - radius, 0.0, None), z - bottom)
    if profile.inlet_length <= 0.0:
        return to_inlet
    to_wall = np.hypot(h - radius, z - np.clip(z, bottom, 0.0))
    return np.minimum(to_inlet, to_wall)
