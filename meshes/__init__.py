"""meshes: gmsh meshes of spouted beds for dolfinx, with named boundary tags.  Knows no physics.

Two families, each in the kinds it supports:

* :class:`SlotGeometry` (pseudo-2D rectangular column, flat or V base): "2d" or "3d";
* :class:`ConicalGeometry` (cylinder on a cone): "axisymmetric" or "3d".

    from meshes import SlotGeometry, MeshSpec, build_mesh, tags
    bundle = build_mesh(SlotGeometry(0.152, 0.5, 0.015, 0.009, base="v"),
                        MeshSpec(cell_size=8e-3, inlet_cell_size=3e-3, refine_distance=0.03))
    inlet_facets = bundle.facet_tags.find(tags.INLET)

Modules: ``geometry`` (validated inputs), ``tags`` (region ids), ``build``
(``build_mesh``, ``estimate_cells``), ``quality`` (``quality_report``,
``revolved_volume``), ``export`` (``write_mesh``, ``plot_mesh``),
``boundary`` (``boundary_facets`` for DEM walls), ``rectangle`` (``tagged_rectangle``, a small
dolfinx rectangle for verification).  The outline both families share is ``profile``;
``atomic`` (atomic file writes), ``verification_record`` and ``parameter_fields`` (engine parameters
declared once) are floors dem stands on too.
Internals: ``layout`` / ``slot`` / ``conical`` (mesh recipes),
``occ_model`` (gmsh), ``sizing`` (the inlet refinement law), ``simplex`` and
``arrays`` (numpy helpers).
"""

from importlib import import_module

_EXPORTS = {"tags": None, "boundary_facets": "boundary", "MeshBundle": "build", "build_mesh": "build",
            "estimate_cells": "build", "plot_mesh": "export", "write_mesh": "export",
            "ConicalGeometry": "geometry", "MeshSpec": "geometry", "SlotGeometry": "geometry",
            "quality_report": "quality", "revolved_volume": "quality"}
"""Public names and the module holding each, imported on first use (PEP 562): the light floors of
this package (``atomic``, ``profile``, ``verification_record``, ``parameter_fields``: standard library and
numpy only) are
what dem imports, and importing them must not load gmsh or dolfinx."""


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'meshes' has no attribute {name!r}")
    module = _EXPORTS[name]
    value = import_module("meshes.tags") if module is None else getattr(import_module(f"meshes.{module}"), name)
    globals()[name] = value
    return value


__all__ = [
    "ConicalGeometry",
    "MeshBundle",
    "MeshSpec",
    "SlotGeometry",
    "boundary_facets",
    "build_mesh",
    "estimate_cells",
    "plot_mesh",
    "quality_report",
    "revolved_volume",
    "tags",
    "write_mesh",
]
