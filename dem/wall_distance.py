"""Distance from points to a set of triangles (insertion and checks): brute force, or through a
dem.wall_grid grid when only distances up to a margin matter (numba)."""
import math

import numpy as np
from numba import prange

from dem._jit import dual

from dem.geometry import closest_point, closest_point_triangle
from dem.wall_grid import grid_cell


@dual()
def min_triangle_distance(x, tris):
    """For each point, the distance (m) to the nearest of the triangles (T, 3, 3)."""
    n = x.shape[0]
    out = np.empty(n)
    for i in prange(n):
        best = np.inf
        for t in range(tris.shape[0]):
            cx, cy, cz, _ = closest_point_triangle(x[i, 0], x[i, 1], x[i, 2], tris[t])
            d = math.sqrt((x[i, 0] - cx) ** 2 + (x[i, 1] - cy) ** 2 + (x[i, 2] - cz) ** 2)
            if d < best:
                best = d
        out[i] = best
    return out


@dual()
def near_triangle_distance(x, tris, glo, ginv, gdims, gstart, gitems):
    """min_triangle_distance over the triangles a dem.wall_grid grid lists for each point's cell:
    exact where the nearest triangle is within the grid's margin, else at least the margin (inf
    when the cell lists none)."""
    n = x.shape[0]
    out = np.empty(n)
    for i in prange(n):
        best = np.inf
        g = grid_cell(x[i, 0], x[i, 1], x[i, 2], glo, ginv, gdims)
        if g >= 0:
            for s in range(gstart[g], gstart[g + 1]):
                t = gitems[s]
                cx, cy, cz, _ = closest_point(x[i, 0], x[i, 1], x[i, 2], tris[t, 0, 0], tris[t, 0, 1],
                                              tris[t, 0, 2], tris[t, 1, 0], tris[t, 1, 1], tris[t, 1, 2],
                                              tris[t, 2, 0], tris[t, 2, 1], tris[t, 2, 2])
                d = math.sqrt((x[i, 0] - cx) ** 2 + (x[i, 1] - cy) ** 2 + (x[i, 2] - cz) ** 2)
                if d < best:
                    best = d
        out[i] = best
    return out
