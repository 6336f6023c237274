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
dolfinx rectangle for verification).  The outline both families share is ``common.profile``.
Internals: ``layout`` / ``slot`` / ``conical`` (mesh recipes),
``occ_model`` (gmsh), ``sizing`` (the inlet refinement law), ``simplex`` and
``arrays`` (numpy helpers).
"""

from meshes import tags
from meshes.boundary import boundary_facets
from meshes.build import MeshBundle, build_mesh, estimate_cells
from meshes.export import plot_mesh, write_mesh
from meshes.geometry import ConicalGeometry, MeshSpec, SlotGeometry
from meshes.quality import quality_report, revolved_volume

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
