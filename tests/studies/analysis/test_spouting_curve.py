"""The pressure-drop curve of a staircase run (studies/analysis/spouting_curve.py) on a synthetic
spouted bed whose curve is known, and Mathur & Gishler's U_ms by hand."""
import math

import numpy as np
import pytest

from coupling.closures.fluidisation import mathur_gishler_minimum_spouting
from studies.analysis.spouting_curve import holds_of, spouting_curve, staircase

LEVELS = [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5]
U_IN, RATIO = 26.68, 9.0 / 152.0        # zhao2008-slot: inlet velocity, orifice over column width
U_MS, DP_S = 0.30, 900.0                # the synthetic bed: spouts above U_ms at DP_S


def falling_dp(u):
    """The synthetic falling branch: a fixed bed dp = a U + b U^2 through (U_ms, DP_S), flat above."""
    a, b = 2000.0, (DP_S - 2000.0 * U_MS) / U_MS ** 2
    return np.where(u < U_MS, a * u + b * u * u, DP_S)


def rising_dp(u):
    """The rising branch: a denser fixed bed to a peak of 1.5 DP_S at 0.35 m/s, then the plateau."""
    return np.where(u < 0.35, 1.5 * DP_S * u / 0.35, DP_S)


def synthetic_run(noise=0.0, seed=1):
    schedule = staircase(LEVELS, hold=0.4, ramp=0.05)
    holds = holds_of(schedule)
    t = np.arange(0.0, schedule[-1][0] + 1e-9, 1e-3)
    dp = np.zeros_like(t)
    for h in holds:
        m = (t >= h.start) & (t <= h.end)
        law = rising_dp if h.branch == "rising" else falling_dp
        dp[m] = law(np.array(h.fraction * U_IN * RATIO))
    dp += noise * np.random.default_rng(seed).standard_normal(t.size)
    return t, dp, schedule


def test_staircase_goes_up_and_back_down():
    s = staircase([0.1, 0.2, 0.3], hold=0.5, ramp=0.1)
    assert s[0] == [0.0, 0.0]
    assert [p[1] for p in s[1:]] == [0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.2, 0.2, 0.1, 0.1]
    assert s[-1][0] == pytest.approx(5 * 0.6)
    branches = [(h.fraction, h.branch) for h in holds_of(s)]
    assert branches == [(0.1, "rising"), (0.2, "rising"), (0.3, "rising"), (0.2, "falling"), (0.1, "falling")]
    with pytest.raises(ValueError):
        staircase([0.2, 0.1], 0.5, 0.1)


def test_minimum_spouting_and_peaks_of_a_known_curve():
    t, dp, schedule = synthetic_run()
    curve = spouting_curve(t, dp, schedule, U_IN, RATIO)
    u = np.array([h.fraction * U_IN * RATIO for h in curve.holds])
    assert np.allclose(curve.velocity, u, rtol=1e-14)
    # the levels bracket U_ms = 0.30 between 0.25 and 0.3 of U_in (0.395 and 0.474 m/s): the fixed-bed
    # branch below is fitted exactly, so its crossing with the plateau is U_ms itself
    assert curve.u_ms == pytest.approx(U_MS, rel=1e-6)
    assert curve.spouting_dp == pytest.approx(DP_S, rel=1e-9)
    assert curve.u_ms_se < 1e-9 and curve.spouting_dp_se < 1e-9     # no scatter, no error
    rising = np.array([h.branch == "rising" for h in curve.holds])
    assert curve.peak_hold_dp == pytest.approx(np.max(rising_dp(u[rising])), rel=1e-12)
    assert curve.peak_dp == pytest.approx(np.max(rising_dp(u[rising])), rel=1e-12)


def test_noise_gives_standard_errors_that_cover_the_truth():
    t, dp, schedule = synthetic_run(noise=50.0)
    curve = spouting_curve(t, dp, schedule, U_IN, RATIO)
    truth = np.array([(rising_dp if h.branch == "rising" else falling_dp)(np.array(v))
                      for h, v in zip(curve.holds, curve.velocity)])
    # white noise of 50 Pa on 200 samples per settled half-hold: SE = 50/sqrt(200) = 3.5 Pa
    assert np.all(np.abs(curve.dp_se / (50.0 / math.sqrt(200)) - 1.0) < 0.9)
    assert np.mean(np.abs(curve.dp - truth) < 3 * curve.dp_se) > 0.9
    assert curve.u_ms == pytest.approx(U_MS, rel=0.05)
    # the jackknife errors of the derived numbers: finite, non-zero, and covering the truth
    assert 0 < curve.u_ms_se < 0.05 and abs(curve.u_ms - U_MS) < 4 * curve.u_ms_se + 1e-3
    plateau_holds = [k for k, (h, v) in enumerate(zip(curve.holds, curve.velocity))
                     if h.branch == "falling" and v >= U_MS]
    # the plateau is the mean of those holds: its error about SE / sqrt(holds)
    expected = 50.0 / math.sqrt(200) / math.sqrt(len(plateau_holds))
    assert 0.3 * expected < curve.spouting_dp_se < 3 * expected


def test_mathur_gishler_by_hand():
    # zhao2008-slot: d 2.03 mm, D_c 152 mm, D_i 9 mm, H 0.1 m, glass in air
    d, dc, di, h, rs, rg = 2.03e-3, 0.152, 9e-3, 0.1, 2380.0, 1.225
    by_hand = d / dc * (di / dc) ** (1 / 3) * (2 * 9.81 * h * (rs - rg) / rg) ** 0.5
    assert mathur_gishler_minimum_spouting(d, dc, di, h, rs, rg) == pytest.approx(by_hand, rel=1e-14)
    assert by_hand == pytest.approx(0.3213, abs=5e-4)   # 0.01336 * 0.3898 * 61.72
