"""Metrics against hand computations (each docstring gives the arithmetic)."""
import math

import numpy as np
import pytest

from studies.analysis import metrics


def test_rmse_interpolates_the_model_onto_the_measured_points():
    """Model y = x on [0, 4]; measurements at x = 1, 2.5, 3 of 1.5, 2.5, 2: the model there is
    1, 2.5, 3, the errors -0.5, 0, 1, RMSE = sqrt((0.25 + 0 + 1) / 3) = 0.645497."""
    xm, ym = [0, 2, 4], [0, 2, 4]
    assert metrics.rmse(xm, ym, [1, 2.5, 3], [1.5, 2.5, 2]) == pytest.approx(math.sqrt(1.25 / 3))


def test_points_outside_the_model_are_left_out():
    """The point at x = 5 lies beyond the model's x = 4: RMSE over x = 1 only, |1 - 1.5| = 0.5."""
    assert metrics.rmse([0, 4], [0, 4], [1, 5], [1.5, 99.0]) == pytest.approx(0.5)
    assert math.isnan(metrics.rmse([0, 4], [0, 4], [5, 6], [1, 1]))


def test_model_gaps_leave_points_out():
    """Model NaN at x = 2 (no solids there): the points at 1.5 and 2 have a NaN bracket and are left
    out; the point at 3.5 lies between 3 and 4 (3.5 against 3.0): RMSE 0.5."""
    m = [0, 1, np.nan, 3, 4]
    assert list(np.isnan(metrics.model_on_points(range(5), m, [1.5, 2, 3.5]))) == [True, True, False]
    assert metrics.rmse(range(5), m, [1.5, 2, 3.5], [9, 9, 3.0]) == pytest.approx(0.5)


def test_nrmse_normalisations():
    """Same case: measured range 2.5 - 1.5 = 1.0, mean 2.0, max 2.5 -> 0.645497, 0.322749, 0.258199."""
    args = ([0, 2, 4], [0, 2, 4], [1, 2.5, 3], [1.5, 2.5, 2])
    r = math.sqrt(1.25 / 3)
    assert metrics.nrmse(*args) == pytest.approx(r / 1.0)
    assert metrics.nrmse(*args, norm="mean") == pytest.approx(r / 2.0)
    assert metrics.nrmse(*args, norm="max") == pytest.approx(r / 2.5)
    with pytest.raises(ValueError):
        metrics.nrmse(*args, norm="median")


def test_relative_errors_of_seed_001():
    """Seed 001 section 4.2: fountain height 150 mm (TFM) and 200 mm (DEM) against 135 mm measured:
    15/135 = 0.1111 and 65/135 = 0.4815. Peak 0.8 against 1.0 m/s: -0.2."""
    assert metrics.relative_error(0.150, 0.135) == pytest.approx(0.111111, rel=1e-5)
    assert metrics.relative_error(0.200, 0.135) == pytest.approx(0.481481, rel=1e-5)
    assert metrics.peak_error([0.1, 0.8, 0.3], [0.2, 1.0, np.nan]) == pytest.approx(-0.2)
    assert math.isnan(metrics.relative_error(1.0, 0.0))


def test_observed_order_with_constant_ratio():
    """f = 1 + 0.01 h^2 on h = 1, 2, 4: f = 1.01, 1.04, 1.16; p = ln(0.12 / 0.03) / ln 2 = 2."""
    assert metrics.observed_order(1.01, 1.04, 1.16, 2.0, 2.0) == pytest.approx(2.0)


def test_observed_order_with_unequal_ratios():
    """f = 1 + 0.01 h^2 on h = 1, 1.5, 3 (r21 = 1.5, r32 = 2): f = 1.01, 1.0225, 1.09. At p = 2:
    ln(0.0675 / 0.0125) + ln((1.5^2 - 1) / (2^2 - 1)) = ln(5.4 * 1.25 / 3) = ln 2.25 = 2 ln 1.5."""
    assert metrics.observed_order(1.01, 1.0225, 1.09, 1.5, 2.0) == pytest.approx(2.0, abs=1e-9)


def test_richardson_and_gci_by_hand():
    """Same f on h = 1, 2, 4, given coarse first: f_ext = (4 * 1.01 - 1.04) / 3 = 1.0 exactly;
    e21 = 0.03 / 1.01 = 0.0297030; GCI21 = 1.25 * 0.0297030 / 3 = 0.0123762;
    GCI32 = 1.25 * (0.12 / 1.04) / 3 = 0.0480769; GCI32 / (4 GCI21) = 1.01 / 1.04 = 0.971154."""
    g = metrics.gci(1.16, 1.04, 1.01, 4.0, 2.0, 1.0)
    assert g.order == pytest.approx(2.0)
    assert g.extrapolated == pytest.approx(1.0)
    assert g.approx_rel_error == pytest.approx(0.03 / 1.01)
    assert g.extrap_rel_error == pytest.approx(0.01)
    assert g.gci_fine == pytest.approx(1.25 * 0.03 / 1.01 / 3)
    assert g.gci_coarse == pytest.approx(1.25 * 0.12 / 1.04 / 3)
    assert g.asymptotic_ratio == pytest.approx(1.01 / 1.04)
    assert not g.oscillatory


def test_oscillatory_convergence_is_flagged():
    """f = 1.0, 1.1, 0.8 on h = 1, 2, 4: eps21 = 0.1, eps32 = -0.3, s = -1; the fixed point
    p = |ln 3 + ln((2^p + 1)/(2^p + 1))| / ln 2 = ln 3 / ln 2 = 1.58496."""
    g = metrics.gci(1.0, 1.1, 0.8, 1.0, 2.0, 4.0)
    assert g.oscillatory and g.order == pytest.approx(math.log(3) / math.log(2))


def test_gci_needs_three_distinct_meshes():
    with pytest.raises(ValueError):
        metrics.gci(1.0, 1.1, 1.2, 1.0, 1.0, 2.0)
    assert math.isnan(metrics.gci(1.0, 1.0, 1.2, 1.0, 2.0, 4.0).order)


def test_points_used_and_the_minimum_for_an_error():
    """Model on [0, 4], NaN at x = 2: of the points 1, 2, 3, 5 the ones at 2 (NaN bracket) and 5
    (beyond 4) have no model value, 2 of 4 used; 2 of 4 meet MIN_POINTS = 2 and half of 4, 1 of 4
    and 2 of 5 do not."""
    assert metrics.points_used([0, 1, 2, 3, 4], [0, 1, np.nan, 3, 4], [1, 2, 3, 5], [1, 1, 1, 1]) == 2
    assert (metrics.MIN_POINTS, metrics.MIN_FRACTION) == (2, 0.5)
    assert metrics.enough_points(2, 4) and not metrics.enough_points(1, 4) and not metrics.enough_points(2, 5)
