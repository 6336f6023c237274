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
    (0.2, 0.1) exactly, and the vertex limiter leaves it where every vertex of the cell is interior
    (the cells around an interior vertex bracket its value); cells at the boundary are local extrema
    in some direction and may be limited."""
    slopes, a = _slopes(lambda x: 0.3 + 0.2 * x[0] + 0.1 * x[1])
    s = slopes.slopes(a)
    centres = slopes.centres
    corners = centres[:, None, :] + slopes.vertex_offsets
    interior = np.all((corners > 1e-12) & (corners < 1.0 - 1e-12), axis=(1, 2))
    cells = np.array([k for k in np.flatnonzero(interior & slopes.has.all(axis=1))
                      if np.all(slopes.has[slopes.neighbours[k]])])
    assert cells.size > 50
    np.testing.assert_allclose(s[cells], np.tile([0.2, 0.1], (cells.size, 1)), rtol=0, atol=1e-12)


def test_reconstruction_stays_within_the_cells_around_each_vertex():
    """A random field in [0, 0.65] on crossed triangles: at every vertex of every cell (so, the
    reconstruction being linear along a facet, at every point of its facets) a_K + s_K . (x_v - x_K)
    lies within [max(0, min), max] of the cells sharing that vertex, computed here from the mesh."""
    rng = np.random.default_rng(3)
    slopes, a = _slopes(lambda x: rng.uniform(0.0, 0.65, x.shape[1]), diagonal=mesh.DiagonalType.crossed)
    s = slopes.slopes(a)
    around = {}
    for k, vs in enumerate(slopes.vertices):
        for v in vs:
            around.setdefault(int(v), []).append(a[k])
    lo = np.array([[max(0.0, min(around[int(v)])) for v in vs] for vs in slopes.vertices])
    hi = np.array([[max(around[int(v)]) for v in vs] for vs in slopes.vertices])
    corners = a[:, None] + np.einsum("kji,ki->kj", slopes.vertex_offsets, s)
    assert np.all(corners <= hi + 1e-14) and np.all(corners >= lo - 1e-14)
    assert np.abs(s).max() > 0.0   # the limiter does not simply switch the slopes off


def test_the_facet_factor_stays_non_negative_next_to_an_empty_cell():
    """Where a full cell borders empty ones, the relative factor 1 + q . (x_v - x_K) of the flux is
    >= 0 at every vertex (a midpoint-limited slope let it fall below zero at the facet ends)."""
    slopes, a = _slopes(lambda x: np.where(x[0] + 0.3 * x[1] < 0.55, 0.6 * (1.0 - x[0]), 0.0))
    slopes.update(a[np.argsort(slopes._q_dof)])
    q = slopes.slope.x.array.reshape(-1, 2)[slopes._v_dof]
    factors = 1.0 + np.einsum("kji,ki->kj", slopes.vertex_offsets, q)
    assert np.abs(q).max() > 0.0 and factors.min() >= -1e-14


def test_a_step_gets_no_slope_at_its_edge():
    """Across a step the cells next to the jump are local extrema: their slope is zero (no overshoot)."""
    slopes, a = _slopes(lambda x: np.where(x[0] < 0.5, 0.6, 0.0))
    assert np.abs(slopes.slopes(a)).max() == 0.0
