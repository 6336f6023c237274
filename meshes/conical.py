"""Recipe for the conical family: the r-z half plane, revolved about the axis for 3D."""

from __future__ import annotations

import math

from meshes import tags
from meshes.geometry import ConicalGeometry, MeshSpec
from meshes.layout import Box, Layout


def conical_layout(geometry: ConicalGeometry, spec: MeshSpec) -> Layout:
    """Layout of a conical bed: half plane with an axis for "axisymmetric", a solid of revolution for "3d"."""
    kind = spec.kind
    profile = geometry.profile()
    radius, inlet_radius = profile.half_width, profile.inlet_half_width
    bottom, top = profile.z_bottom, profile.height
    solid = kind == "3d"
    inlet_span = (-inlet_radius, inlet_radius) if solid else (0.0, inlet_radius)
    column_span = (-radius, radius) if solid else (0.0, radius)

    regions = [
        (tags.INLET, Box(h=inlet_span, z=(bottom, bottom), y=inlet_span)),
        (tags.OUTLET, Box(h=column_span, z=(top, top), y=column_span)),
    ]
    if not solid:
        regions.append((tags.AXIS, Box(h=(0.0, 0.0), z=(bottom, top))))
    return Layout(
        outline=tuple(profile.half_polygon()),
        sweep="revolve" if solid else "none",
        depth=0.0,
        layers=0,
        regions=tuple(regions),
        refine=Box(h=inlet_span, z=(bottom, 0.0), y=inlet_span),
        profile=profile,
        measure_factor=2.0 * math.pi if solid else 1.0,
        revolved=solid,
    )
