"""Cell/Verlet neighbour list (half list, CSR rows): equals brute force, carries history across
rebuilds and renumbering, serial == threaded, old padded checkpoints convert, the chunk plan covers
every particle and its halo every partner."""
import numpy as np

from dem.neighbour_cells import NeighbourList, find_pairs, padded_grid, bin_particles, plan_chunks


def _brute(x, r, reach):
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    cut = r[:, None] + r[None] + reach
    np.fill_diagonal(d, np.inf)
    return [set(np.flatnonzero(d[i] < cut[i])) for i in range(x.shape[0])]


def _empty_tris():
    return np.zeros((0, 3, 3)), np.zeros((0, 3)), np.zeros(0)


def _rows(nl):
    return [set(nl.nbr[nl.row(i)].tolist()) for i in range(nl.start.shape[0] - 1)]


def _random_bed(n, seed, cohesion):
    """n spheres of 1 mm radius at random in a 2 cm cube (overlaps allowed), listed with a 0.5 mm
    skin; returns the generator for the test's further draws."""
    rng = np.random.default_rng(seed)
    x = rng.random((n, 3)) * 0.02
    r = np.full(n, 1e-3)
    nl = NeighbourList(n, reach=0.5e-3, cohesion=cohesion, n_tri=0)
    nl.build(x, r, *_empty_tris())
    return rng, x, r, nl


def test_half_list_matches_brute_force_polydisperse():
    rng = np.random.default_rng(3)
    n = 600
    x = rng.random((n, 3)) * [0.05, 0.02, 0.03]
    r = rng.uniform(0.5e-3, 2e-3, n)
    nl = NeighbourList(n, reach=0.3e-3, cohesion=False, n_tri=0, capacity=4)
    nl.build(x, r, *_empty_tris())
    ref = _brute(x, r, 0.3e-3)
    # each pair once, in the row of its lower index
    assert _rows(nl) == [{j for j in s if j > i} for i, s in enumerate(ref)]
    assert nl.capacity >= max(len({j for j in s if j > i}) for i, s in enumerate(ref))   # grew from 4
    assert nl.nbr.shape == (sum(len({j for j in s if j > i}) for i, s in enumerate(ref)),)   # no padding


def test_pairs_in_contact_come_first_in_their_row():
    n = 800
    rng, x, r, nl = _random_bed(n, 9, False)
    mixed = 0
    for i in range(n):
        js = nl.nbr[nl.row(i)]
        touch = np.linalg.norm(x[js] - x[i], axis=1) < 2e-3
        assert not np.any(np.diff(touch.astype(int)) > 0)     # never a contact after a non-contact
        mixed += touch.any() and not touch.all()
    assert mixed > 10


def test_history_follows_the_pair_across_rebuilds():
    n = 300
    rng, x, r, nl = _random_bed(n, 4, True)
    for i in range(n):                      # history value encodes the pair
        for e in range(*nl.row(i).indices(nl.nbr.shape[0])):
            nl.hist[e] = (i, nl.nbr[e], 1.0)
            nl.bridge[e] = 1
    x2 = x + rng.normal(scale=1e-5, size=x.shape)
    nl.build(x2, r, *_empty_tris())
    carried = 0
    for i in range(n):
        for e in range(*nl.row(i).indices(nl.nbr.shape[0])):
            j = nl.nbr[e]
            assert tuple(nl.hist[e]) in ((i, j, 1.0), (0, 0, 0))
            carried += nl.hist[e, 2] == 1.0
            assert nl.bridge[e] == (1 if nl.hist[e, 2] == 1.0 else 0)
    assert carried > 0.9 * nl.nbr.shape[0]


def test_history_follows_the_pair_through_renumbering():
    """After a renumbering a pair may change rows: its spring comes along with the opposite sign
    (it is stored from the row particle's side), its bridge flag unchanged."""
    n = 300
    rng, x, r, nl = _random_bed(n, 6, True)
    spring = {}
    for i in range(n):
        for e in range(*nl.row(i).indices(nl.nbr.shape[0])):
            j = int(nl.nbr[e])
            nl.hist[e] = (i + 1.0, j + 1.0, 0.5)                # spring seen from i
            nl.bridge[e] = 1
            spring[(i, j)] = np.array([i + 1.0, j + 1.0, 0.5])
    perm = rng.permutation(n)                                 # new p is old perm[p]
    nl.permute(perm, n)
    nl.build(x[perm], r, *_empty_tris())
    flipped = 0
    for p in range(n):
        for e in range(*nl.row(p).indices(nl.nbr.shape[0])):
            a, b = int(perm[p]), int(perm[nl.nbr[e]])         # the pair in old numbering, seen from a
            if (a, b) in spring:
                np.testing.assert_array_equal(nl.hist[e], spring[(a, b)])
            else:
                np.testing.assert_array_equal(nl.hist[e], -spring[(b, a)])
                flipped += 1
            assert nl.bridge[e] == 1
    assert flipped > 0


def test_old_padded_checkpoint_lists_convert():
    """A full padded list (each pair in both rows, as older checkpoints hold it) restores to the
    half list with the lower-index row's spring."""
    rng = np.random.default_rng(10)
    n = 200
    x = rng.random((n, 3)) * 0.015
    r = np.full(n, 1e-3)
    ref = _brute(x, r, 0.5e-3)
    cap = max(len(s) for s in ref) + 2
    nbr = np.zeros((n, cap), np.int32)
    nn = np.zeros(n, np.int32)
    hist = np.zeros((n, cap, 3))
    for i, s in enumerate(ref):
        js = sorted(s)
        nn[i] = len(js)
        nbr[i, :len(js)] = js
        for k, j in enumerate(js):
            hist[i, k] = (min(i, j), max(i, j), 1.0 if i < j else -1.0)
    nl = NeighbourList(n, reach=0.5e-3, cohesion=False, n_tri=0)
    nl.restore({"nbr": nbr, "nn": nn, "hist": hist, "bridge": np.zeros((0, 0), np.uint8), "builds": 3}, 0)
    assert _rows(nl) == [{j for j in s if j > i} for i, s in enumerate(ref)]
    for i in range(n):
        for e in range(*nl.row(i).indices(nl.nbr.shape[0])):
            assert tuple(nl.hist[e]) == (i, nl.nbr[e], 1.0)


def test_chunk_plan_covers_particles_and_halos():
    rng = np.random.default_rng(7)
    n = 3000
    x = rng.random((n, 3)) * [0.1, 0.01, 0.03]
    r = np.full(n, 1e-3)
    nl = NeighbourList(n, reach=0.5e-3, cohesion=False, n_tri=0)
    nl.build(x, r, *_empty_tris())
    for k in (1, 2, 3, 8):
        bounds = np.empty(k + 1, np.int64)
        hlen = np.zeros(k, np.int64)
        most = plan_chunks(nl.start, nl.nbr, nl.wnn, k, bounds, hlen)
        assert bounds[0] == 0 and bounds[-1] == n and np.all(np.diff(bounds) >= 0)
        assert hlen[-1] == 0 and most == hlen.max()
        for c in range(k):
            for i in range(bounds[c], bounds[c + 1]):
                for j in nl.nbr[nl.row(i)]:
                    assert j < bounds[c + 1] + hlen[c]


def test_serial_and_threaded_searches_agree():
    rng = np.random.default_rng(5)
    n = 2000
    x = rng.random((n, 3)) * 0.04
    r = np.full(n, 1e-3)
    lo, inv, dims = padded_grid(x, 2.5e-3)
    start, order = bin_particles(x, lo, inv, dims)
    out = []
    for fn in (find_pairs.serial, find_pairs.parallel):
        tmp = np.zeros((n, 40), np.uint32)
        cnt = np.zeros(n, np.int64)
        fn(x, r, 0.5e-3, lo, inv, dims, start, order, tmp, cnt, False)
        out.append([set(tmp[i, :cnt[i]].tolist()) for i in range(n)])
    assert out[0] == out[1]
    assert out[0] == [{j for j in s if j > i} for i, s in enumerate(_brute(x, r, 0.5e-3))]


def test_half_stencil_of_cell_ordered_particles_matches_brute_force():
    """Particles renumbered in the cell order of spatial_order: build finds them in order and
    searches the forward half of the 27 cells; the rows equal brute force's partners j > i, serial
    and threaded, polydisperse (cells sized by the largest pair)."""
    rng = np.random.default_rng(12)
    n = 2500
    x0 = rng.random((n, 3)) * [0.05, 0.012, 0.03]
    r = rng.uniform(0.6e-3, 1.2e-3, n)
    nl = NeighbourList(n, reach=0.4e-3, cohesion=False, n_tri=0)
    order = nl.spatial_order(x0, r)
    x, r = x0[order], r[order]
    lo, inv, dims = padded_grid(x, 2 * r.max() + 0.4e-3)
    start, again = bin_particles(x, lo, inv, dims)
    np.testing.assert_array_equal(again, np.arange(n))          # the build's binning finds them in order
    want = [{j for j in s if j > i} for i, s in enumerate(_brute(x, r, 0.4e-3))]
    for fn in (find_pairs.serial, find_pairs.parallel):
        tmp = np.zeros((n, 40), np.uint32)
        cnt = np.zeros(n, np.int64)
        fn(x, r, 0.4e-3, lo, inv, dims, start, again, tmp, cnt, True)
        assert [set(tmp[i, :cnt[i]].tolist()) for i in range(n)] == want
    nl.build(x, r, *_empty_tris())
    assert _rows(nl) == want


def test_history_follows_the_pair_through_a_renumbered_build():
    """build(..., old_of_new) with the old lists left in the old numbering carries every spring
    as permute() then build() does: the same rows and the same histories."""
    n = 1500
    rng, x, r, nl = _random_bed(n, 8, True)
    for i in range(n):
        for e in range(*nl.row(i).indices(nl.nbr.shape[0])):
            nl.hist[e] = (i + 1.0, nl.nbr[e] + 1.0, 0.25)
            nl.bridge[e] = 1
    twin = NeighbourList(n, reach=0.5e-3, cohesion=True, n_tri=0)
    twin.restore({k: np.copy(v) for k, v in nl.history().items()}, 0)
    x2 = x + rng.normal(scale=2e-5, size=x.shape)
    order = nl.spatial_order(x2, r)
    nl.build(x2[order], r, *_empty_tris(), old_of_new=order)
    twin.permute(order, n)
    twin.build(x2[order], r, *_empty_tris())
    np.testing.assert_array_equal(nl.start, twin.start)
    for i in range(n):
        a, b = nl.row(i), twin.row(i)
        got = dict(zip(nl.nbr[a].tolist(), map(tuple, nl.hist[a])))
        assert got == dict(zip(twin.nbr[b].tolist(), map(tuple, twin.hist[b])))
        assert dict(zip(nl.nbr[a].tolist(), nl.bridge[a])) == dict(zip(twin.nbr[b].tolist(), twin.bridge[b]))
    assert np.count_nonzero(nl.hist[:, 2]) > 0.9 * nl.nbr.shape[0]
