"""Distance from points to a set of triangles (insertion and checks; brute force, numba)."""
import math

import numpy as np
from numba import prange

from dem._jit import dual

from dem.geometry import closest_point_triangle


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
