"""Manufactured solution of the phase momentum operator (tfm/phase_momentum.py) on Taylor-Hood P2-P1
and on the stabilised equal-order pair P1-P1.

The set-up is tfm.verification.mms_errors (what `spoutbed verify tfm.flow_mms` runs): steady gas
momentum with a non-uniform volume fraction, drag against resting solids and the divergence-form
convection, on the unit square (rho = 1, mu = 0.1, beta = 5):
  alpha = 0.7 + 0.2 sin(pi x) cos(pi y)
  u = (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y))   (zero on the boundary)
  p = cos(pi x) cos(pi y)
The source terms f and g = div(alpha u) follow from the exact fields by UFL differentiation.
Expected orders in h: |u|_L2 3, |u|_H1 2, |p|_L2 2 (mean removed; p pinned at a corner).
"""
from tfm.verification import MMS_EXPECTED_ORDERS, flow_mms, mms_orders


def test_phase_momentum_taylor_hood_orders():
    ns = [4, 8, 16, 32]
    errors, rates = mms_orders(ns)
    print("\nMMS phase momentum, P2-P1, N =", ns)
    for col, name in enumerate(MMS_EXPECTED_ORDERS):
        print(f"{name}: errors {['%.3e' % e for e in errors[:, col]]}, orders {['%.3f' % r for r in rates[:, col]]}")
    for col, expected in enumerate(MMS_EXPECTED_ORDERS.values()):
        assert abs(rates[-1, col] - expected) < 0.2, (col, rates[:, col])


def test_verify_case_reports_the_three_orders():
    records = flow_mms(coarsest=4, levels=3)
    assert [r["expected"] for r in records] == [3.0, 2.0, 2.0]
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records


def test_stabilised_equal_order_orders():
    """The same manufactured solution on P1-P1 with the PSPG stabilisation of
    tfm/pressure_stabilisation.py: expected |u|_L2 2, |u|_H1 1 (the element's orders) and |p|_L2 at
    least 1 (the Franca-Hughes estimate; measured 1.70), on N 32 -> 64 (orders 1.88, 1.01, 1.70)."""
    records = flow_mms(coarsest=16, levels=3, velocity_degree=1)
    assert [r["expected"] for r in records] == [2.0, 1.0, 1.0]
    u_l2, u_h1, p_l2 = (r["measured"] for r in records)
    assert abs(u_l2 - 2.0) < 0.2 and abs(u_h1 - 1.0) < 0.2
    assert p_l2 > 1.0 - 0.2
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records


def test_equal_order_without_stabilisation_is_singular():
    """The stabilisation is what makes P1-P1 solvable: the same manufactured problem on N = 32
    without it has a singular saddle-point matrix (the direct solver fails: spurious pressure
    modes), with it the pressure error is 1.2e-2 (tfm.verification.mms_errors)."""
    import pytest
    from tfm.verification import mms_errors
    assert mms_errors(32, velocity_degree=1)[2] < 0.02
    with pytest.raises(RuntimeError):
        mms_errors(32, velocity_degree=1, stabilise=False)


def test_streamline_upwind_keeps_the_equal_order_orders():
    """SUPG of the gas advection (tfm.coupled_forms.streamline_upwind) is consistent: added to the
    P1-P1 manufactured problem (with its strong residual, source included) the errors still fall
    at the element's orders, |u|_L2 2, |u|_H1 1 and |p|_L2 at least 1, on N 16 -> 32 -> 64 (an
    inconsistent artificial viscosity of order h would cap |u|_L2 at order 1)."""
    import math
    from tfm.verification import mms_errors
    ns = [16, 32, 64]
    errors = [mms_errors(n, velocity_degree=1, streamline=True)[:3] for n in ns]
    orders = [math.log(errors[-2][k] / errors[-1][k]) / math.log(2.0) for k in range(3)]
    print("\nMMS P1-P1 + SUPG errors", errors, "orders", orders)
    assert abs(orders[0] - 2.0) < 0.2 and abs(orders[1] - 1.0) < 0.2
    assert orders[2] > 1.0 - 0.2
