"""The rebuild test of the step loop (dem.kernel_template.stale) against the geometry it stands for:
lists built with skin s miss no contact while every pair's relative displacement |d_i - d_j| and
every particle's displacement |d_i| (triangle walls) stay within s."""
import numpy as np
import pytest

from dem.kernel_template import stale

SKIN = 1.0e-3
HALF2 = (0.5 * SKIN) ** 2


def _stale(d):
    """stale() of displacement vectors d (n, 3), with the reductions the step loop makes."""
    disp2 = float((d ** 2).sum(axis=1).max())
    lo, hi = np.minimum(d.min(axis=0), 0.0), np.maximum(d.max(axis=0), 0.0)
    return stale(disp2, float(((hi - lo) ** 2).sum()), HALF2)


@pytest.mark.parametrize("moves, expected", [
    ([[0.3, 0, 0], [-0.3, 0, 0]], False),     # head-on, 0.6 s closer: safe
    ([[0.6, 0, 0], [-0.6, 0, 0]], True),      # 1.2 s closer: stale
    ([[0.9, 0, 0], [0, 0, 0]], False),        # one particle 0.9 s, the rest at rest: safe
    ([[1.1, 0, 0], [0, 0, 0]], True),         # 1.1 s: may touch an unlisted triangle
    ([[0.8, 0.0, 0.3], [0.8, 0.0, 0.3]], False),   # all translated by 0.85 s together: safe
    ([[0, 0, 0.6], [0.0, 0, -0.45]], True),   # up and down: 1.05 s apart
])
def test_stale_on_simple_moves(moves, expected):
    assert _stale(np.asarray(moves, float) * SKIN) is expected


def test_never_safe_when_a_pair_or_a_particle_moved_beyond_the_skin():
    """Random displacement fields (a spout-like one-way stream over a bed at rest, and isotropic):
    whenever stale() says the lists hold, max |d_i - d_j| <= s and max |d_i| <= s, computed here
    pair by pair; and it says so for fields the usual 2 max |d| <= s test would rebuild for."""
    rng = np.random.default_rng(1)
    later = 0
    for trial in range(4000):
        n = 40
        d = rng.normal(scale=rng.uniform(0.05, 0.6) * SKIN, size=(n, 3))
        if trial % 2:
            d[:, 2] = np.abs(d[:, 2]) * rng.uniform(1, 4)         # a stream that moves one way
            d[: n // 2] *= 0.05                                    # and a bed nearly at rest
        rel = np.linalg.norm(d[:, None] - d[None], axis=2).max()
        own = np.linalg.norm(d, axis=1).max()
        if not _stale(d):
            assert rel <= SKIN and own <= SKIN
            later += own > 0.5 * SKIN
    assert later > 100
