"""Pair overlap scans over the neighbour list (initial-overlap check, contact counts)."""
import math

import numpy as np
from numba import njit


@njit(cache=True)
def find_overlaps(x, rad, nbr, start, threshold):
    """Pairs (i < j) of the CSR list (partners of i: nbr[start[i]:start[i+1]]) whose overlap exceeds
    threshold * min(r_i, r_j): rows (i, j, overlap/min r)."""
    out = []
    for i in range(x.shape[0]):
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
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
def count_contacts(x, rad, nbr, start):
    """Number of touching pairs in the CSR list (a half list holds each pair once)."""
    c = 0
    for i in range(x.shape[0]):
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
            d2 = (x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2 + (x[j, 2] - x[i, 2]) ** 2
            if d2 < (rad[i] + rad[j]) ** 2:
                c += 1
    return c
