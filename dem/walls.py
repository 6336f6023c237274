"""Wall geometry builders: planes, extruded 2D boundaries, triangle meshes, the inlet cover.

All walls are static. Planes are one-sided half-spaces (point + inward normal): the front and back
of a pseudo-2D bed, or a box. Mesh walls are triangles: a 2D slot boundary given as (points,
segments) - exactly what ``meshes.boundary_facets(bundle, tag)`` returns for a 2D mesh - is extruded
over the depth into two triangles per segment; a 3D boundary is used as is. Contact is with the
closest feature (face, edge or vertex) by the rule in ``kernel_template.triangle_contacts``, so a
particle cannot fall through a joint. Particles must not fall into the inlet orifice: pass the inlet
facets to ``inlet_cover`` and add them as a wall (the papers' beds have a grid or a narrow tube there;
the gas is not affected, only particles). Particles above ``Walls.outlet_height`` are removed and
counted by the engine.
"""
from __future__ import annotations

import numpy as np

from dem.params import Walls


def plane(point, normal) -> np.ndarray:
    """One plane row (point, unit normal pointing into the particle side), shape (6,)."""
    p = np.asarray(point, dtype=float)
    nrm = np.asarray(normal, dtype=float)
    return np.concatenate([p, nrm / np.linalg.norm(nrm)])


def box_planes(lo, hi, skip=()) -> np.ndarray:
    """The six inward planes of the box [lo, hi]; skip: names among 'x0 x1 y0 y1 z0 z1' to leave out."""
    rows = []
    for axis, name in enumerate("xyz"):
        e = np.zeros(3)
        e[axis] = 1.0
        if name + "0" not in skip:
            rows.append(plane(np.asarray(lo, float), e))
        if name + "1" not in skip:
            rows.append(plane(np.asarray(hi, float), -e))
    return np.array(rows).reshape(-1, 6)


def embed_2d(points2d: np.ndarray, axes=(0, 2), depth_axis=1, depth_value=0.0) -> np.ndarray:
    """Lift 2D points (a, b) to 3D with a on axes[0], b on axes[1] and depth_value on depth_axis.
    The slot meshes are x-z sections (axes (0, 2)), extruded in y."""
    p = np.asarray(points2d, dtype=float)
    out = np.zeros((p.shape[0], 3))
    out[:, axes[0]] = p[:, 0]
    out[:, axes[1]] = p[:, 1]
    out[:, depth_axis] = depth_value
    return out


def extrude_segments(points2d, segments, depth_range, axes=(0, 2), depth_axis=1) -> np.ndarray:
    """Triangles (2 m, 3, 3) of the 2D segments extruded over depth_range = (y0, y1)."""
    seg = np.asarray(segments, dtype=np.int64).reshape(-1, 2)
    a = embed_2d(points2d, axes, depth_axis, depth_range[0])
    b = embed_2d(points2d, axes, depth_axis, depth_range[1])
    p0, p1 = a[seg[:, 0]], a[seg[:, 1]]
    q0, q1 = b[seg[:, 0]], b[seg[:, 1]]
    t1 = np.stack([p0, p1, q1], axis=1)
    t2 = np.stack([p0, q1, q0], axis=1)
    return np.ascontiguousarray(np.concatenate([t1, t2], axis=0))


def mesh_triangles(points3d, triangles) -> np.ndarray:
    """Triangles (m, 3, 3) from a 3D boundary (points (n, 3), facets (m, 3))."""
    p = np.asarray(points3d, dtype=float)
    return np.ascontiguousarray(p[np.asarray(triangles, dtype=np.int64).reshape(-1, 3)])


def inlet_cover(points, facets, depth_range=None, axes=(0, 2), depth_axis=1) -> np.ndarray:
    """A wall across the inlet orifice from its boundary facets: segments (2D, extruded over
    depth_range) or triangles (3D). Particles rest on it; gas code ignores it."""
    points = np.asarray(points, dtype=float)
    if points.shape[1] == 2:
        if depth_range is None:
            raise ValueError("inlet_cover: depth_range is needed for 2D (segment) facets")
        return extrude_segments(points, facets, depth_range, axes, depth_axis)
    return mesh_triangles(points, facets)


def make_walls(planes=None, triangles=None, outlet_height=None, domain_min=None, domain_max=None,
               margin=0.0) -> Walls:
    """Walls from plane rows and triangle arrays; the domain defaults to their bounding box grown by
    margin (m) - a particle leaving it is reported as escaped."""
    planes = np.zeros((0, 6)) if planes is None else np.asarray(planes, float).reshape(-1, 6)
    tris = [np.zeros((0, 3, 3))] if triangles is None else [np.asarray(t, float).reshape(-1, 3, 3)
                                                            for t in (triangles if isinstance(triangles, (list, tuple)) else [triangles])]
    tris = np.concatenate(tris, axis=0)
    if domain_min is None or domain_max is None:
        pts = [tris.reshape(-1, 3)] if tris.size else []
        pts += [planes[:, :3]] if planes.size else []
        if not pts:
            raise ValueError("make_walls: give domain_min/domain_max when there are no walls")
        allp = np.concatenate(pts, axis=0)
        lo, hi = allp.min(axis=0) - margin, allp.max(axis=0) + margin
        domain_min = lo if domain_min is None else domain_min
        domain_max = hi if domain_max is None else domain_max
    return Walls(planes=planes, triangles=tris, outlet_height=outlet_height,
                 domain_min=tuple(domain_min), domain_max=tuple(domain_max))


def triangle_data(tris: np.ndarray):
    """Unit normals (T, 3), bounding-sphere centres (T, 3) and radii (T,) of triangles."""
    tris = np.asarray(tris, float).reshape(-1, 3, 3)
    nrm = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-300)
    centre = tris.mean(axis=1)
    radius = np.linalg.norm(tris - centre[:, None, :], axis=2).max(axis=1) if len(tris) else np.zeros(0)
    return (np.ascontiguousarray(nrm), np.ascontiguousarray(centre), np.ascontiguousarray(radius))


def polygon_contains(points2d, segments, query2d) -> np.ndarray:
    """Even-odd test: which 2D query points lie inside the closed outline given as segments."""
    p = np.asarray(points2d, float)
    seg = np.asarray(segments, np.int64).reshape(-1, 2)
    q = np.asarray(query2d, float).reshape(-1, 2)
    a, b = p[seg[:, 0]], p[seg[:, 1]]
    inside = np.zeros(q.shape[0], dtype=bool)
    for k in range(seg.shape[0]):
        ya, yb = a[k, 1], b[k, 1]
        crosses = (ya > q[:, 1]) != (yb > q[:, 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = a[k, 0] + (q[:, 1] - ya) * (b[k, 0] - a[k, 0]) / (yb - ya)
        inside ^= crosses & (q[:, 0] < xint)
    return inside


def distance_to_walls(x: np.ndarray, walls: Walls, within: float | None = None) -> np.ndarray:
    """Smallest distance (m) from each point to any wall (signed for planes; vectorised numpy).
    With ``within`` (m), distances to triangles are exact only up to ``within`` (beyond it, some value
    above ``within``): enough for "is any wall closer than ...", and O(N) through dem.wall_grid."""
    x = np.asarray(x, float).reshape(-1, 3)
    best = np.full(x.shape[0], np.inf)
    for row in walls.planes:
        best = np.minimum(best, (x - row[:3]) @ row[3:])
    if walls.triangles.shape[0]:
        xc = np.ascontiguousarray(x)
        if within is None:
            from dem.wall_distance import min_triangle_distance
            best = np.minimum(best, min_triangle_distance(xc, walls.triangles))
        else:
            from dem.wall_distance import near_triangle_distance
            from dem.wall_grid import triangle_grid
            margin = float(within)
            g = triangle_grid(walls.triangles, margin, max(2.0 * margin, 1e-6))
            best = np.minimum(best, near_triangle_distance(xc, walls.triangles, g.lo, g.inv_cell, g.dims,
                                                           g.start, g.items))
    return best
