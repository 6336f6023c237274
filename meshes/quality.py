"""How good is a mesh: cell shapes, cell sizes against the particle diameter, and its measure.

Works under MPI: every figure is reduced over the ranks (owned cells only).
"""

from __future__ import annotations

import math

import numpy as np
from mpi4py import MPI

from meshes.arrays import node_coordinates, owned_cells
from meshes.simplex import longest_edges, radius_ratios

QUALITY_MEASURE = "radius ratio d*r_in/r_circ (1 = equilateral, 0 = flat)"


def quality_report(bundle, particle_diameter: float) -> dict:
    """Summary of a mesh as a flat dict of plain numbers and strings.

    Keys: cells, vertices, dimension (topological), kind, quality_measure
    (the normalised radius ratio d * inradius / circumradius of each cell,
    in (0, 1]), worst_quality and mean_quality of it, h_min and h_max (cell
    size = longest edge, m), h_min_over_dp, h_max_over_dp, domain_measure
    (area or volume integrated on the mesh, m^2 or m^3), analytic_measure
    (from the geometry) and measure_error (relative).  Axisymmetric meshes
    add revolved_volume and analytic_volume (m^3).
    """
    if not (particle_diameter > 0):
        raise ValueError(f"particle_diameter: must be > 0 (got {particle_diameter!r})")
    mesh, spec, geometry = bundle.mesh, bundle.spec, bundle.geometry
    comm = mesh.comm
    tdim = mesh.topology.dim
    vertices = node_coordinates(mesh)[owned_cells(mesh)]
    shape, size = radius_ratios(vertices), longest_edges(vertices)
    n_cells = mesh.topology.index_map(tdim).size_global
    analytic = geometry.volume() if spec.kind == "3d" else geometry.area()
    measure = domain_measure(bundle)
    report = {
        "cells": int(n_cells),
        "vertices": int(mesh.topology.index_map(0).size_global),
        "dimension": int(tdim),
        "kind": spec.kind,
        "quality_measure": QUALITY_MEASURE,
        "worst_quality": _reduce(comm, shape.min(initial=np.inf), MPI.MIN),
        "mean_quality": _reduce(comm, shape.sum(), MPI.SUM) / n_cells,
        "h_min": _reduce(comm, size.min(initial=np.inf), MPI.MIN),
        "h_max": _reduce(comm, size.max(initial=0.0), MPI.MAX),
        "domain_measure": measure,
        "analytic_measure": analytic,
        "measure_error": measure / analytic - 1.0,
    }
    report["h_min_over_dp"] = report["h_min"] / particle_diameter
    report["h_max_over_dp"] = report["h_max"] / particle_diameter
    if spec.kind == "axisymmetric":
        report["revolved_volume"] = revolved_volume(bundle)
        report["analytic_volume"] = geometry.volume()
    return report


def domain_measure(bundle) -> float:
    """Area (2D) or volume (3D) of the mesh, assembled with dolfinx and summed over ranks."""
    import ufl
    from dolfinx import fem

    mesh = bundle.mesh
    one = fem.Constant(mesh, 1.0)
    return _reduce(mesh.comm, fem.assemble_scalar(fem.form(one * ufl.dx(domain=mesh))), MPI.SUM)


def revolved_volume(bundle) -> float:
    """Volume of the axisymmetric half plane turned about r = 0: 2 pi * integral of r dA.

    Assembled with dolfinx; exact (to round-off) for the polygonal profile,
    since r is linear on every straight-sided triangle.
    """
    import ufl
    from dolfinx import fem

    if bundle.spec.kind != "axisymmetric":
        raise ValueError(f"kind: revolved_volume needs an axisymmetric mesh (got {bundle.spec.kind!r})")
    mesh = bundle.mesh
    r = ufl.SpatialCoordinate(mesh)[0]
    local = fem.assemble_scalar(fem.form(2.0 * math.pi * r * ufl.dx(domain=mesh)))
    return _reduce(mesh.comm, local, MPI.SUM)


def _reduce(comm, value, op) -> float:
    """A float reduced over all ranks of the communicator."""
    return float(comm.allreduce(float(value), op=op))
