"""Renumbering particles: the per-particle arrays gathered into a new order in one compiled pass.

New particle p is old particle index[p] (``out[p] = a[index[p]]``). The engine renumbers its
particles in cell order at every neighbour-list build (dem.engine.Simulation._rebuild), eleven
arrays each time; numpy's fancy indexing, one allocation and one pass per array, cost 2 ms at 16k
particles on the zhao2008-slot bed (process CPU time), of a rebuild every 5 to 6 DEM steps in its
spout. Every array is handled as a view of shape (n, k), so one compiled loop serves them all.
"""
import numpy as np
from numba import njit


@njit(cache=True)
def gather_rows(a, index, out):
    """out[p, :] = a[index[p], :] for every p (a, out: C-contiguous (n, k) of one dtype)."""
    k = a.shape[1]
    for p in range(index.shape[0]):
        i = index[p]
        for q in range(k):
            out[p, q] = a[i, q]


def gathered(a: np.ndarray, index: np.ndarray) -> np.ndarray:
    """a[index] along the first axis, as a new C-contiguous array of a's dtype and trailing shape."""
    a = np.ascontiguousarray(a)
    out = np.empty((index.shape[0],) + a.shape[1:], dtype=a.dtype)
    k = int(np.prod(a.shape[1:], dtype=np.int64))
    gather_rows(a.reshape(a.shape[0], k), index, out.reshape(index.shape[0], k))
    return out
