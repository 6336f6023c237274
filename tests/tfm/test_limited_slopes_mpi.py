"""tfm/limited_slopes.py under `mpirun -n 2`: the slopes of every cell are the serial ones.

A field of many local extrema (a hash of the cell centre, in [0, 0.65]) on crossed triangles, so that
the vertex bounds of cells on the partition depend on cells of the other rank: each rank's owned
cells (and their ghost copies) must carry the serial run's limited slopes, matched by cell centre.
"""
import numpy as np

SCRIPT = '''
import sys
import numpy as np
from dolfinx import fem, mesh
from mpi4py import MPI
from tfm.limited_slopes import LimitedSlopes

m = mesh.create_unit_square(MPI.COMM_WORLD, 12, 12, diagonal=mesh.DiagonalType.crossed)
Q = fem.FunctionSpace(m, ("DG", 0))
f = fem.Function(Q)
f.interpolate(lambda x: 0.65 * np.mod(np.sin(12.9898 * x[0] + 78.233 * x[1]) * 43758.5453, 1.0))
slopes = LimitedSlopes(Q)
slopes.update(f.x.array)
q = slopes.slope.x.array.reshape(-1, 2)[slopes._v_dof]
np.savez(f"{sys.argv[1]}.{MPI.COMM_WORLD.rank}.npz", centres=slopes.centres, q=q,
         owned=np.arange(len(q)) < m.topology.index_map(2).size_local)
'''


def _run(run_ranks, ranks):
    stem = run_ranks(SCRIPT, ranks)
    return [np.load(f"{stem}.{r}.npz") for r in range(ranks)]


def _by_centre(parts, owned_only=True):
    out = {}
    for part in parts:
        for c, q, own in zip(part["centres"], part["q"], part["owned"]):
            if own or not owned_only:
                out.setdefault((round(c[0], 9), round(c[1], 9)), []).append(q)
    return out


def test_two_ranks_give_the_serial_slopes(run_ranks):
    serial = {k: v[0] for k, v in _by_centre(_run(run_ranks, 1)).items()}
    parts = _run(run_ranks, 2)
    owned = _by_centre(parts)
    assert sorted(owned) == sorted(serial) and all(len(v) == 1 for v in owned.values())
    limited = sum(1 for k in serial if 0.0 < np.abs(serial[k]).max())
    assert limited > 100       # the field has slopes to compare
    for k, copies in _by_centre(parts, owned_only=False).items():   # owned and ghost copies
        for q in copies:
            np.testing.assert_allclose(q, serial[k], rtol=1e-12, atol=1e-12)
    assert sum(len(v) for v in _by_centre(parts, owned_only=False).values()) > len(serial)  # ghosts compared
