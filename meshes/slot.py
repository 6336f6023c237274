"""Recipe for the slot family: the x-z section mirrored about x = 0, extruded in y for 3D."""

from __future__ import annotations

from meshes import tags
from meshes.geometry import MeshSpec, SlotGeometry
from meshes.layout import Box, Layout, extrusion_layers


def slot_layout(geometry: SlotGeometry, spec: MeshSpec) -> Layout:
    """Layout of a slot bed: planar section for "2d", extruded over the depth in layers for "3d".

    Structured layers across the thin depth keep the tetrahedra away from the
    slivers an unstructured mesher leaves in a slab one or two cells thick.
    """
    kind = spec.kind
    profile = geometry.profile()
    half, inlet_half = profile.half_width, profile.inlet_half_width
    bottom, top, depth = profile.z_bottom, profile.height, geometry.depth
    across, through = (-half, half), (0.0, depth)

    regions = [
        (tags.INLET, Box(h=(-inlet_half, inlet_half), z=(bottom, bottom), y=through)),
        (tags.OUTLET, Box(h=across, z=(top, top), y=through)),
    ]
    if kind == "3d":
        regions += [
            (tags.FRONT, Box(h=across, z=(bottom, top), y=(0.0, 0.0))),
            (tags.BACK, Box(h=across, z=(bottom, top), y=(depth, depth))),
        ]
    return Layout(
        outline=tuple(profile.full_polygon()),
        sweep="extrude" if kind == "3d" else "none",
        depth=depth,
        layers=extrusion_layers(depth, spec.cell_size) if kind == "3d" else 0,
        regions=tuple(regions),
        refine=Box(h=(-inlet_half, inlet_half), z=(bottom, 0.0), y=through),
        profile=profile,
        measure_factor=2.0,
        revolved=False,
    )
