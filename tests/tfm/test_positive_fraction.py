"""tfm/positive_fraction.py: the Newton tolerance's negatives removed without changing the solids volume."""
import numpy as np
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from tfm.positive_fraction import PositiveFraction


def _field(values):
    m = mesh.create_rectangle(MPI.COMM_WORLD, [[0.0, 0.0], [0.3, 0.1]], [6, 4], diagonal=mesh.DiagonalType.crossed)
    Q = fem.FunctionSpace(m, ("DG", 0))
    f = fem.Function(Q)
    f.x.array[:] = values(f.x.array.size)
    return Q, f


def _volume(f):
    return fem.assemble_scalar(fem.form(f * ufl.dx))


def test_negatives_are_zeroed_and_the_volume_is_kept():
    """Cells at -1e-8 .. 0 among a bed of 0.1 .. 0.6: afterwards min = 0 exactly, int alpha dx the same
    to round-off, the deficit returned equals the negatives' volume (areas from the mesh), and each
    positive value is scaled by the same factor (P - D)/P."""
    rng = np.random.default_rng(5)

    def values(n):
        a = rng.uniform(0.1, 0.6, n)
        a[rng.choice(n, 10, replace=False)] = -rng.uniform(0.0, 1e-8, 10)
        return a

    Q, f = _field(values)
    before, old = _volume(f), f.x.array.copy()
    area = 0.3 * 0.1 / f.x.array.size           # equal cells of the crossed mesh
    deficit = PositiveFraction(Q, np.arange(f.x.array.size)).apply(f.x.array)
    assert f.x.array.min() == 0.0
    assert abs(_volume(f) - before) <= 1e-15 * before
    negatives = old < 0
    np.testing.assert_allclose(deficit, area * -old[negatives].sum(), rtol=1e-12)
    ratio = f.x.array[~negatives] / old[~negatives]
    positive = before + deficit                 # int max(alpha, 0) dx, since int alpha dx = P - D
    np.testing.assert_allclose(ratio, (positive - deficit) / positive, rtol=1e-14)


def test_a_field_without_negatives_is_left_as_it_is():
    Q, f = _field(lambda n: np.linspace(0.0, 0.65, n))
    old = f.x.array.copy()
    corrector = PositiveFraction(Q, np.arange(f.x.array.size))
    assert corrector.apply(f.x.array) == 0.0
    assert np.array_equal(f.x.array, old) and corrector.removed == 0.0
