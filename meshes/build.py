"""Entry point: a geometry and a mesh spec in, a tagged dolfinx mesh out.

    bundle = build_mesh(SlotGeometry(...), MeshSpec(cell_size=8e-3, ...))
    bundle.mesh, bundle.cell_tags, bundle.facet_tags   # dolfinx objects

gmsh runs on one rank only; ``dolfinx.io.gmshio.model_to_mesh`` then
distributes the mesh over the communicator.
"""

from __future__ import annotations

from contextlib import ExitStack
from dataclasses import dataclass
from typing import TYPE_CHECKING, Union

from mpi4py import MPI

from meshes.conical import conical_layout
from meshes.geometry import ConicalGeometry, MeshSpec, SlotGeometry, check_compatible
from meshes.layout import Layout
from meshes.occ_model import gmsh_session, mesh_layout
from meshes.sizing import expected_cells
from meshes.slot import slot_layout

if TYPE_CHECKING:
    import dolfinx

Geometry = Union[SlotGeometry, ConicalGeometry]

MAX_CELLS = 20_000_000
"""Refuse to mesh beyond this many estimated cells (gmsh would exhaust the memory first)."""


@dataclass
class MeshBundle:
    """A dolfinx mesh with its cell tags (``tags.FLUID``), facet tags (``tags.NAMES``) and origin."""

    mesh: dolfinx.mesh.Mesh
    cell_tags: dolfinx.cpp.mesh.MeshTags_int32
    facet_tags: dolfinx.cpp.mesh.MeshTags_int32
    geometry: Geometry
    spec: MeshSpec


def layout_for(geometry: Geometry, spec: MeshSpec) -> Layout:
    """The mesh recipe of a geometry in the kind asked for by the spec (ValueError if none)."""
    check_compatible(geometry, spec)
    if isinstance(geometry, SlotGeometry):
        return slot_layout(geometry, spec)
    return conical_layout(geometry, spec)


def build_mesh(geometry: Geometry, spec: MeshSpec, comm: MPI.Comm = MPI.COMM_WORLD,
               root: int = 0, max_cells: int = MAX_CELLS) -> MeshBundle:
    """Mesh the geometry with gmsh on rank ``root`` and distribute it over ``comm``.

    Raises ValueError (before any meshing) for an impossible geometry/kind
    pair or when estimate_cells exceeds ``max_cells``; RuntimeError on every
    rank if gmsh fails on the root.
    """
    from dolfinx.io import gmshio

    layout = layout_for(geometry, spec)
    expected = expected_cells(layout, spec)
    if expected > max_cells:
        raise ValueError(f"cell_size: about {expected:.3g} cells expected, more than max_cells = "
                         f"{max_cells:.3g} (cell_size {spec.cell_size}, inlet_cell_size {spec.inlet_cell_size})")
    with ExitStack() as stack:
        model, error = None, None
        if comm.rank == root:
            gmsh = stack.enter_context(gmsh_session())
            try:
                mesh_layout(gmsh, layout, spec)
                model = gmsh.model
            except Exception as exc:  # reported on every rank below
                error = f"{type(exc).__name__}: {exc}"
        error = comm.bcast(error, root=root)
        if error is not None:
            raise RuntimeError(f"gmsh failed to mesh {geometry} with {spec}: {error}")
        mesh, cell_tags, facet_tags = gmshio.model_to_mesh(model, comm, root, gdim=layout.tdim)
    mesh.name = "mesh"
    cell_tags.name = "cell_tags"
    facet_tags.name = "facet_tags"
    return MeshBundle(mesh, cell_tags, facet_tags, geometry, spec)


def estimate_cells(geometry: Geometry, spec: MeshSpec) -> int:
    """Cell count expected from ``build_mesh``, analytic and without gmsh (see ``sizing``)."""
    return expected_cells(layout_for(geometry, spec), spec)
