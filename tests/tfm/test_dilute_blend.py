"""tfm/coupled_forms.py dilute_weight: the blend of the solids advection 'supg-dilute-viscosity'.

The weight w of the upwind viscosity (1 - w that of SUPG) is 1 for empty cells, falls smoothly to 0
at DILUTE_FRACTION and stays 0 above, where the solids advection is SUPG alone: checked on a DG0 field
holding fractions from 0 to 0.65, and through the artificial viscosity the run writes out (zero where
alpha_s >= DILUTE_FRACTION apart from the viscosity floor, the full upwind viscosity when empty)."""
import numpy as np
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from tfm.coupled_forms import (DILUTE_FRACTION, SOLIDS_VISCOSITY_FLOOR, ALPHA_FLOOR, UPWIND_VISCOSITY,
                               artificial_viscosities, dilute_weight)
from tfm.params import Closures

FRACTIONS = np.array([0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 1.5, 5.0]) * DILUTE_FRACTION


def _cells(values):
    m = mesh.create_unit_square(MPI.COMM_WORLD, 2, 2)   # 8 cells, one fraction each
    Q = fem.FunctionSpace(m, ("DG", 0))
    a = fem.Function(Q)
    a.x.array[:] = values
    return m, Q, a


def _evaluate(Q, expr):
    f = fem.Function(Q)
    f.interpolate(fem.Expression(expr, Q.element.interpolation_points()))
    return f.x.array


def test_weight_is_one_when_empty_zero_from_the_dilute_fraction_and_decreasing():
    _, Q, a = _cells(FRACTIONS)
    w = _evaluate(Q, dilute_weight(a))
    assert w[0] == 1.0 and np.all(w[FRACTIONS >= DILUTE_FRACTION] == 0.0)
    assert np.all(np.diff(w) <= 0.0) and 0.0 < w[3] < w[1] < 1.0
    assert w[4] < 1e-5   # it reaches zero smoothly (zero slope at the cut)


def test_written_artificial_viscosity_follows_the_blend():
    """mu_art = floor a + w mu_up, mu_up = a rho_s UPWIND_VISCOSITY |u| h: at 1 m/s, rho_s 2500, h of the mesh."""
    m, Q, a = _cells(FRACTIONS)
    V = fem.VectorFunctionSpace(m, ("DG", 0))
    u = fem.Function(V)
    u.x.array.reshape(-1, 2)[:, 1] = 1.0
    h = ufl.CellDiameter(m)
    mu = artificial_viscosities(Closures(), a, u, u, h, 1.2, 2500.0, "supg", "supg-dilute-viscosity")
    got = _evaluate(Q, mu["solids"])
    h_cell = np.sqrt(2.0) / 2.0
    frac = np.maximum(FRACTIONS, ALPHA_FLOOR)
    dense = FRACTIONS >= DILUTE_FRACTION
    np.testing.assert_allclose(got[dense], SOLIDS_VISCOSITY_FLOOR * frac[dense], rtol=1e-12)
    np.testing.assert_allclose(got[0], ALPHA_FLOOR * (SOLIDS_VISCOSITY_FLOOR + 2500.0 * UPWIND_VISCOSITY * h_cell),
                               rtol=1e-6)
    assert "gas" not in mu
