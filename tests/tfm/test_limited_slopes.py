"""tfm/limited_slopes.py: least-squares gradients limited by Barth & Jespersen (1989)."""
import numpy as np
from dolfinx import fem, mesh
from mpi4py import MPI

from tfm.limited_slopes import LimitedSlopes


def _slopes(field, n=8, diagonal=mesh.DiagonalType.right):
    m = mesh.create_unit_square(MPI.COMM_WORLD, n, n, diagonal=diagonal)
    Q = fem.FunctionSpace(m, ("DG", 0))
    f = fem.Function(Q)
    f.interpolate(field)
    slopes = LimitedSlopes(Q)
    slopes.update(f.x.array)
    return slopes, f.x.array[slopes._q_dof]


def test_a_linear_field_is_reconstructed_exactly_inside():
    """a = 0.3 + 0.2 x + 0.1 y: the least-squares gradient of any cell whose neighbours all exist is
    (0.2, 0.1) exactly, and the limiter leaves it (the neighbours bracket the facet values); cells
    on the boundary are local extrema in some direction and may be limited."""
    slopes, a = _slopes(lambda x: 0.3 + 0.2 * x[0] + 0.1 * x[1])
    s = slopes.slopes(a)
    inner = np.flatnonzero(slopes.has.all(axis=1))   # all faces interior
    cells = np.array([k for k in inner if np.all(slopes.has[slopes.neighbours[k]])])   # and the neighbours' too
    assert cells.size > 50
    np.testing.assert_allclose(s[cells], np.tile([0.2, 0.1], (cells.size, 1)), rtol=0, atol=1e-12)


def test_facet_values_stay_within_the_neighbours_range():
    """A random field in [0, 0.65] on crossed triangles: every reconstructed facet value
    a_K + s_K . (x_f - x_K) lies within [min, max] of K and its neighbours (so within [0, 0.65])."""
    rng = np.random.default_rng(3)
    slopes, a = _slopes(lambda x: rng.uniform(0.0, 0.65, x.shape[1]), diagonal=mesh.DiagonalType.crossed)
    s = slopes.slopes(a)
    nb = np.where(slopes.has, slopes.neighbours, 0)
    hi = np.maximum(a, np.where(slopes.has, a[nb], -np.inf).max(axis=1))
    lo = np.minimum(a, np.where(slopes.has, a[nb], np.inf).min(axis=1))
    faces = a[:, None] + np.einsum("kji,ki->kj", slopes.facet_offsets, s)
    assert np.all(faces <= hi[:, None] + 1e-14) and np.all(faces >= lo[:, None] - 1e-14)
    assert np.abs(s).max() > 0.0   # the limiter does not simply switch the slopes off


def test_a_step_gets_no_slope_at_its_edge():
    """Across a step the cells next to the jump are local extrema: their slope is zero (no overshoot)."""
    slopes, a = _slopes(lambda x: np.where(x[0] < 0.5, 0.6, 0.0))
    assert np.abs(slopes.slopes(a)).max() == 0.0
