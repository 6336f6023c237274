"""Write a mesh to disk (XDMF for dolfinx/ParaView, VTU via meshio) and draw it (PNG).

Every file is written under a temporary name in the target directory and
moved into place with ``os.replace``: a failure never leaves a partial file
under the final name.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from meshes import tags
from meshes.atomic import atomic_path
from meshes.arrays import (
    compact,
    facet_normals,
    gather_on_root,
    node_coordinates,
    outward_facet_nodes,
    owned_cell_values,
    owned_cells,
    owned_tagged_facets,
)

MESHIO_CELL_TYPE = {1: "line", 2: "triangle", 3: "tetra"}
TAG_COLOURS = {
    tags.INLET: "tab:red",
    tags.OUTLET: "tab:blue",
    tags.WALL: "black",
    tags.FRONT: "tab:green",
    tags.BACK: "tab:purple",
    tags.AXIS: "tab:orange",
}
TAG_NAMES = {tag: name for name, tag in tags.NAMES.items()}


def write_mesh(bundle, out_dir) -> dict[str, Path]:
    """Write mesh.xdmf (+ mesh.h5), mesh.vtu and boundary.vtu into ``out_dir``; return their paths.

    mesh.xdmf holds the mesh named "mesh" and the tags named "cell_tags" and
    "facet_tags" (read back with ``XDMFFile.read_mesh(name="mesh")`` and
    ``read_meshtags(mesh, name="facet_tags")``).  mesh.vtu has the cells with
    cell data "tag"; boundary.vtu the tagged boundary facets with cell data
    "tag".  Collective under MPI; the VTU files are gathered on rank 0.
    """
    out_dir = Path(out_dir)
    comm = bundle.mesh.comm
    if comm.rank == 0:
        out_dir.mkdir(parents=True, exist_ok=True)
    paths = {"xdmf": out_dir / "mesh.xdmf", "h5": out_dir / "mesh.h5",
             "vtu": out_dir / "mesh.vtu", "boundary_vtu": out_dir / "boundary.vtu"}
    _write_xdmf(bundle, out_dir)
    cells, facets = _gathered_cells(bundle), _gathered_facets(bundle)
    if comm.rank == 0:
        _write_vtu(paths["vtu"], cells)
        _write_vtu(paths["boundary_vtu"], facets)
    comm.barrier()
    return paths


def plot_mesh(bundle, png_path, title: str | None = None) -> Path:
    """Draw the mesh to a PNG (axes in mm, equal aspect, boundaries coloured by tag, with a legend).

    2D and axisymmetric: the triangulation with its tagged boundary on top.
    3D: the boundary seen from y = -inf, i.e. projected on the x-z plane;
    facets facing the viewer are filled in their tag's colour, facets seen
    edge-on (inlet, outlet, walls of the slot) are drawn as coloured lines.
    """
    png_path = Path(png_path)
    cells, facets = _gathered_cells(bundle), _gathered_facets(bundle)
    if bundle.mesh.comm.rank != 0:
        return png_path
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    fig, ax = plt.subplots(figsize=(6, 8), dpi=150)
    try:
        if bundle.mesh.topology.dim == 2:
            present = _draw_planar(ax, cells, facets)
        else:
            present = _draw_projected(ax, facets)
        ax.set_aspect("equal")
        horizontal = "r" if bundle.spec.kind == "axisymmetric" else "x"
        ax.set_xlabel(f"{horizontal} (mm)")
        ax.set_ylabel("z (mm)")
        n_cells = bundle.mesh.topology.index_map(bundle.mesh.topology.dim).size_global
        ax.set_title(title or f"{type(bundle.geometry).__name__}, {bundle.spec.kind}: {n_cells} cells")
        handles = [Line2D([], [], color=TAG_COLOURS[t], lw=3, label=TAG_NAMES[t]) for t in present]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
        fig.tight_layout()
        with atomic_path(png_path) as tmp:
            fig.savefig(tmp, format="png")
    finally:
        plt.close(fig)
    return png_path


def _draw_planar(ax, cells, facets) -> list[int]:
    """Triangulation in light grey, tagged boundary segments on top; return the tags drawn."""
    from matplotlib.collections import LineCollection

    points, triangles, _ = cells
    mm = 1e3 * points
    ax.triplot(mm[:, 0], mm[:, 1], triangles, color="0.6", lw=0.3)
    f_points, segments, values = facets
    present = sorted(set(values.tolist()))
    for tag in present:
        lines = 1e3 * f_points[segments[values == tag]]
        ax.add_collection(LineCollection(lines, colors=TAG_COLOURS[tag], linewidths=2.0, zorder=3))
    return present


def _draw_projected(ax, facets) -> list[int]:
    """Boundary triangles seen from -y: facing ones filled, edge-on ones as lines; return the tags drawn."""
    from matplotlib.collections import LineCollection, PolyCollection

    points, triangles, values = facets
    vertices = points[triangles]
    normals = facet_normals(vertices)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    facing = normals[:, 1] < -1e-3
    edge_on = np.abs(normals[:, 1]) <= 1e-3
    xz = 1e3 * vertices[:, :, [0, 2]]
    present = sorted(set(values[facing | edge_on].tolist()))
    for tag in present:
        mine = values == tag
        ax.add_collection(PolyCollection(xz[mine & facing], facecolors=TAG_COLOURS[tag], alpha=0.25,
                                         edgecolors="0.3", linewidths=0.2))
        outline = xz[mine & edge_on][:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2, 2)
        ax.add_collection(LineCollection(outline, colors=TAG_COLOURS[tag], linewidths=2.0, zorder=3))
    ax.autoscale_view()
    return present


def _staged_xdmf(comm, out_dir: Path, stem: str, write) -> Path:
    """Call write(XDMFFile) on STEM.xdmf + STEM.h5 in a private subdirectory of out_dir, then move
    both into out_dir (the .xdmf last, so a reader never finds it without its data)."""
    from dolfinx.io import XDMFFile

    out_dir = Path(out_dir)
    if comm.rank == 0:
        out_dir.mkdir(parents=True, exist_ok=True)
    staging = comm.bcast(tempfile.mkdtemp(prefix=f".{stem}-", dir=out_dir) if comm.rank == 0 else None)
    try:
        with XDMFFile(comm, str(Path(staging) / f"{stem}.xdmf"), "w") as xdmf:
            write(xdmf)
        comm.barrier()
        if comm.rank == 0:
            for name in (f"{stem}.h5", f"{stem}.xdmf"):
                os.replace(Path(staging) / name, out_dir / name)
    finally:
        comm.barrier()
        if comm.rank == 0:
            shutil.rmtree(staging, ignore_errors=True)
    return out_dir / f"{stem}.xdmf"


def _write_xdmf(bundle, out_dir: Path) -> None:
    """Write mesh.xdmf + mesh.h5 (mesh, cell and facet tags) atomically into out_dir."""
    mesh = bundle.mesh
    tdim = mesh.topology.dim
    mesh.topology.create_connectivity(tdim - 1, tdim)

    def write(xdmf):
        xdmf.write_mesh(mesh)
        xdmf.write_meshtags(bundle.cell_tags)
        xdmf.write_meshtags(bundle.facet_tags)
    _staged_xdmf(mesh.comm, out_dir, "mesh", write)


def write_fields_xdmf(out_dir, stem: str, mesh, functions, time: float = 0.0) -> Path:
    """Write dolfinx Functions (named, on `mesh`) at `time` as OUT_DIR/STEM.xdmf + .h5, atomically,
    for ParaView. Functions of degree above 1 are interpolated onto CG1 of the same shape first
    (XDMF stores vertex values)."""
    from dolfinx import fem

    def linear(f):
        element = f.function_space.ufl_element()
        if element.degree() <= 1:
            return f
        shape = f.function_space.dofmap.index_map_bs
        space = fem.VectorFunctionSpace(mesh, ("CG", 1), dim=shape) if shape > 1 else fem.FunctionSpace(mesh, ("CG", 1))
        g = fem.Function(space, name=f.name)
        g.interpolate(f)
        return g

    def write(xdmf):
        xdmf.write_mesh(mesh)
        for f in functions:
            xdmf.write_function(linear(f), time)
    return _staged_xdmf(mesh.comm, out_dir, stem, write)


def write_fields_vtu(path, mesh, functions) -> Path:
    """Write dolfinx Functions (named, on `mesh`) as a VTU of point data at the mesh nodes (serial:
    one process holds the whole mesh), atomically, for ParaView time series (.pvd). Functions of
    degree above 1 are interpolated onto CG1 first; vectors are padded to 3 components. Simplex
    meshes of degree 1 (those of meshes.build)."""
    import meshio
    from dolfinx import fem

    if mesh.comm.size != 1:
        raise NotImplementedError("write_fields_vtu: serial runs only (under MPI the XDMF snapshots hold the fields)")
    tdim, gdim = mesh.topology.dim, mesh.geometry.dim
    cells = owned_cells(mesh)
    nodes_per_cell = cells.shape[1]
    points = np.zeros((mesh.geometry.x.shape[0], 3))
    points[:, :gdim] = node_coordinates(mesh)
    data = {}
    for f in functions:
        bs = f.function_space.dofmap.index_map_bs
        space = fem.VectorFunctionSpace(mesh, ("CG", 1), dim=bs) if bs > 1 else fem.FunctionSpace(mesh, ("CG", 1))
        g = fem.Function(space)
        g.interpolate(f)
        node_dof = np.empty(points.shape[0], dtype=np.int64)     # geometry node -> CG1 dof, cell by cell
        dofs = space.dofmap.list.array.reshape(-1, nodes_per_cell)[: cells.shape[0]]
        node_dof[cells.ravel()] = dofs.ravel()
        values = g.x.array.reshape(-1, bs)[node_dof]
        data[f.name] = np.pad(values, ((0, 0), (0, 3 - bs))) if bs > 1 else values[:, 0]
    out = meshio.Mesh(points, [(MESHIO_CELL_TYPE[tdim], cells)], point_data=data)
    path = Path(path)
    with atomic_path(path) as tmp:
        meshio.write(tmp, out, file_format="vtu")
    return path


def _write_vtu(path: Path, piece) -> None:
    """Write (points, simplices, tag values) as a VTU file with cell data "tag"."""
    import meshio

    points, simplices, values = piece
    padded = np.zeros((len(points), 3))
    padded[:, : points.shape[1]] = points
    cell_type = MESHIO_CELL_TYPE[simplices.shape[1] - 1]
    data = meshio.Mesh(padded, [(cell_type, simplices)], cell_data={"tag": [values.astype(np.int32)]})
    with atomic_path(path) as tmp:
        meshio.write(tmp, data, file_format="vtu")


def _gathered_cells(bundle):
    """(points, cells, cell tag values) of the whole mesh on rank 0, None elsewhere."""
    mesh = bundle.mesh
    points, cells = compact(node_coordinates(mesh), owned_cells(mesh))
    return gather_on_root(mesh.comm, points, cells, owned_cell_values(mesh, bundle.cell_tags))


def _gathered_facets(bundle):
    """(points, outward facets, facet tag values) of all tagged facets on rank 0, None elsewhere."""
    mesh = bundle.mesh
    facets, values = owned_tagged_facets(mesh, bundle.facet_tags)
    nodes = outward_facet_nodes(mesh, facets)
    if nodes.size:
        points, nodes = compact(node_coordinates(mesh), nodes)
    else:
        points, nodes = np.empty((0, mesh.geometry.dim)), nodes.astype(np.int32)
    return gather_on_root(mesh.comm, points, nodes, values)
