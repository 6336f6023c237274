"""The scene's bed as an orthogonal (Cartesian, graded) quadrilateral mesh for OpenFOAM.

OpenFOAM v1912's twoPhaseEulerFoam (Debian's build) diverges within a few steps on any mesh that is
not orthogonal: on the scene's gmsh mesh (triangular prisms, and the same mesh recombined into
quadrilaterals), and on its own fluidisedBed tutorial once the tutorial's blockMesh grid is sheared
by 5.7 degrees or its interior points are moved by a tenth of a cell (13 degrees non-orthogonality):
the gas velocity and then the energy equations blow up even in a gas at rest without particles.
So the peer meshes the scene's outline itself, with the sizes of the project's recipe:

- columns: numerics.inlet_cells uniform cells across the orifice (inlet_width / inlet_cells), then
  growing linearly, as the project's gmsh size field does (meshes.sizing), to d_m = mesh_ratio d_p
  over numerics.refine_distance, and d_m out to the walls (the last cells stretched to fit);
- rows: the orifice size at the inlet plane, growing the same way to d_m;
- a cell is kept when its centre lies inside the scene's profile (meshes.profile.TaperedProfile), so
  a V base becomes a staircase of horizontal and vertical wall faces (the solids above the V have
  the same inventory to within the staircase's area, printed as `area_ratio`).

The orifice is exact (its edges are cell edges); faces on z = z_bottom inside it are the inlet, on
z = H the outlet, every other boundary face a wall.
"""
from __future__ import annotations

import numpy as np

from .section import Section


def graded(start: float, stop: float, fine: float, coarse: float, distance: float) -> np.ndarray:
    """Edges from start to stop: cell size fine at start growing linearly to coarse over
    `distance`, then coarse; the cells past the fine one stretched so the last edge is stop."""
    edges = [start]
    while edges[-1] < stop - 1e-12:
        s = edges[-1] - start
        h = fine + (coarse - fine) * min(s / distance, 1.0) if distance > 0 else coarse
        edges.append(edges[-1] + h)
    e = np.array(edges)
    if len(e) > 2 and e[-1] - stop > 0.5 * (e[-1] - e[-2]):
        e = e[:-1]              # the last cell would be less than half its size: drop it
    e[1:] = e[1] + (e[1:] - e[1]) * (stop - e[1]) / (e[-1] - e[1]) if len(e) > 2 else [stop]
    return e


def axes(scene):
    """(x edges, z edges) of the grid (module docstring)."""
    from studies.scene.meshing import geometry_of, mesh_spec_of
    profile = geometry_of(scene).profile()
    spec = mesh_spec_of(scene)
    fine, coarse, dist = spec.inlet_cell_size, spec.cell_size, scene.numerics.refine_distance
    ri, R = profile.inlet_half_width, profile.half_width
    n_in = scene.numerics.inlet_cells
    centre = np.linspace(-ri, ri, n_in + 1)
    side = graded(ri, R, ri * 2 / n_in, coarse, dist)
    x = np.concatenate([-side[::-1], centre[1:-1], side])
    z0 = profile.z_bottom
    z = graded(z0, profile.height, fine, coarse, dist - z0)
    return x, z, profile


def cartesian_section(scene) -> Section:
    """The orthogonal quadrilateral mesh of the scene's outline (module docstring)."""
    x, z, profile = axes(scene)
    nx, nz = len(x) - 1, len(z) - 1
    xc, zc = 0.5 * (x[1:] + x[:-1]), 0.5 * (z[1:] + z[:-1])
    keep = np.abs(xc)[None, :] < profile.half_width_at(zc)[:, None]        # (nz, nx)
    node = lambda i, k: k * (nx + 1) + i
    cells, where = [], {}
    for k in range(nz):
        for i in range(nx):
            if keep[k, i]:
                where[(i, k)] = len(cells)
                cells.append((node(i, k), node(i + 1, k), node(i + 1, k + 1), node(i, k + 1)))
    edges = {"inlet": [], "outlet": [], "wall": []}
    inside = lambda i, k: 0 <= i < nx and 0 <= k < nz and keep[k, i]
    ri = profile.inlet_half_width
    for (i, k) in where:
        sides = (((i, k - 1), (node(i, k), node(i + 1, k)), "bottom"), ((i, k + 1), (node(i, k + 1), node(i + 1, k + 1)), "top"),
                 ((i - 1, k), (node(i, k), node(i, k + 1)), "left"), ((i + 1, k), (node(i + 1, k), node(i + 1, k + 1)), "right"))
        for other, pair, side in sides:
            if inside(*other):
                continue
            if side == "bottom" and k == 0 and abs(xc[i]) < ri:
                edges["inlet"].append(pair)
            elif side == "top" and k == nz - 1:
                edges["outlet"].append(pair)
            else:
                edges["wall"].append(pair)
    X, Z = np.meshgrid(x, z)
    points = np.column_stack([X.ravel(), Z.ravel()])
    used = np.unique(np.array(cells).ravel())
    new = -np.ones(len(points), dtype=np.int64)
    new[used] = np.arange(len(used))
    return Section(points[used], [tuple(int(new[v]) for v in c) for c in cells],
                   {name: new[np.array(v, dtype=np.int64).reshape(-1, 2)] for name, v in edges.items()})


def area_ratio(scene, section) -> float:
    """Area of the mesh over the area of the scene's outline (1 for a flat base; the staircase of a V)."""
    from studies.scene.meshing import geometry_of
    return float(section.areas.sum() / (2.0 * geometry_of(scene).profile().half_area()))
