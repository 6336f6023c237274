"""Cell/Verlet neighbour list: equals brute force, carries history across rebuilds, serial == threaded."""
import numpy as np

from dem.neighbour_cells import NeighbourList, build_pairs, grid_for, bin_particles


def _brute(x, r, reach):
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    cut = r[:, None] + r[None] + reach
    np.fill_diagonal(d, np.inf)
    return [set(np.flatnonzero(d[i] < cut[i])) for i in range(x.shape[0])]


def _empty_tris():
    return np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0)


def test_full_list_matches_brute_force_polydisperse():
    rng = np.random.default_rng(3)
    n = 600
    x = rng.random((n, 3)) * [0.05, 0.02, 0.03]
    r = rng.uniform(0.5e-3, 2e-3, n)
    nl = NeighbourList(n, reach=0.3e-3, cohesion=False, n_tri=0, capacity=4)
    nl.build(x, r, *_empty_tris())
    ref = _brute(x, r, 0.3e-3)
    for i in range(n):
        assert set(nl.nbr[i, :nl.nn[i]]) == ref[i]
    assert nl.capacity >= max(len(s) for s in ref)      # grew from 4


def test_history_follows_the_pair_across_rebuilds():
    rng = np.random.default_rng(4)
    n = 300
    x = rng.random((n, 3)) * 0.02
    r = np.full(n, 1e-3)
    nl = NeighbourList(n, reach=0.5e-3, cohesion=True, n_tri=0)
    nl.build(x, r, *_empty_tris())
    for i in range(n):                      # history value encodes the pair
        for k in range(nl.nn[i]):
            nl.hist[i, k] = (i, nl.nbr[i, k], 1.0)
            nl.bridge[i, k] = 1
    x2 = x + rng.normal(scale=1e-5, size=x.shape)
    nl.build(x2, r, *_empty_tris())
    carried = 0
    for i in range(n):
        for k in range(nl.nn[i]):
            j = nl.nbr[i, k]
            assert tuple(nl.hist[i, k]) in ((i, j, 1.0), (0, 0, 0))
            carried += nl.hist[i, k, 2] == 1.0
            assert nl.bridge[i, k] == (1 if nl.hist[i, k, 2] == 1.0 else 0)
    assert carried > 0.9 * nl.nn.sum()


def test_serial_and_threaded_builds_agree():
    rng = np.random.default_rng(5)
    n = 2000
    x = rng.random((n, 3)) * 0.04
    r = np.full(n, 1e-3)
    lo, inv, dims = grid_for(x, 2.5e-3)
    start, order = bin_particles(x, lo, inv, dims)
    out = []
    for fn in (build_pairs.serial, build_pairs.parallel):
        nbr = np.zeros((n, 40), np.int32)
        nn = np.zeros(n, np.int32)
        hist = np.zeros((n, 40, 3))
        fn(x, r, 0.5e-3, lo, inv, dims, start, order, nbr, nn, hist, np.zeros((0, 0), np.uint8),
           np.zeros((n, 40), np.int32), nn, hist, np.zeros((0, 0), np.uint8))
        out.append([set(nbr[i, :nn[i]]) for i in range(n)])
    assert out[0] == out[1]
