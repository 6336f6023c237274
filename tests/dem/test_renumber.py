"""dem.renumber.gathered against numpy's fancy indexing, for every shape and dtype the engine renumbers."""
import numpy as np

from dem.renumber import gathered


def test_gathered_equals_fancy_indexing():
    rng = np.random.default_rng(2)
    n = 500
    index = rng.permutation(n)[: n - 37].astype(np.int64)        # a renumbering that drops particles
    for a in (rng.random((n, 3)), rng.random(n), np.arange(n, dtype=np.int64), rng.random((n, 4, 3)),
              np.zeros((n, 0, 3)), rng.integers(0, 255, n).astype(np.uint8)):
        got = gathered(a, index)
        np.testing.assert_array_equal(got, a[index])
        assert got.dtype == a.dtype and got.flags.c_contiguous
