"""Pair overlap scans over the neighbour list (initial-overlap check, contact counts)."""
import math

import numpy as np
from numba import njit


@njit(cache=True)
def find_overlaps(x, rad, nbr, nn, threshold):
    """Pairs (i < j) whose overlap exceeds threshold * min(r_i, r_j): rows (i, j, overlap/min r)."""
    out = []
    for i in range(x.shape[0]):
        for k in range(nn[i]):
            j = nbr[i, k]
            if j <= i:
                continue
            d = math.sqrt((x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2 + (x[j, 2] - x[i, 2]) ** 2)
            rel = (rad[i] + rad[j] - d) / min(rad[i], rad[j])
            if rel > threshold:
                out.append((float(i), float(j), rel))
    res = np.zeros((len(out), 3))
    for q in range(len(out)):
        res[q, 0], res[q, 1], res[q, 2] = out[q]
    return res


@njit(cache=True)
def count_contacts(x, rad, nbr, nn):
    """Number of touching pairs counted from both sides (sum over particles of their contacts)."""
    c = 0
    for i in range(x.shape[0]):
        for k in range(nn[i]):
            j = nbr[i, k]
            d2 = (x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2 + (x[j, 2] - x[i, 2]) ** 2
            if d2 < (rad[i] + rad[j]) ** 2:
                c += 1
    return c
