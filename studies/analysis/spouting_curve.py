"""The pressure drop of a spouted bed against the gas velocity, rising and falling: its hysteresis,
the minimum spouting velocity and the peak pressure drop (Mathur & Epstein 1974, ch. 2).

A run follows a staircase of inlet velocities (``operating.inlet_schedule``, made by `staircase`):
from rest up through the levels f_1 < ... < f_n of the scene's inlet velocity, each reached by a
short ramp and held, then down through them again. For each hold the pressure drop is averaged over
its settled part (the last ``1 - settle`` of the hold), with the standard error of batch means
(studies/outputs/uncertainty.py, Eq. 1) over ``batches`` equal batches of that part.

- Superficial gas velocity over the column: U = f u_in D_i / D_c (the scene's inlet velocity u_in,
  orifice width or diameter D_i, column width or diameter D_c; planar: the depth cancels;
  axisymmetric: the ratio of areas, (D_i/D_c)^2).
- Minimum spouting velocity U_ms, from the falling branch as Mathur & Epstein define it: the bed
  keeps spouting as the flow is lowered, at a pressure drop nearly independent of U, until the spout
  collapses and the bed follows a fixed-bed branch dp ~ a U + b U^2 down to rest. U_ms is where the
  two branches meet, fitted by coupling.closures.fluidisation.fluidisation_fit (the construction of
  a fluidisation curve, applied to the falling points in increasing U).
- Their standard errors: by the delete-one-batch jackknife (studies/outputs/uncertainty.py, Eq. 2),
  batch k of every hold left out together.
- Peak pressure drop: the largest hold mean on the rising branch, and the largest instantaneous
  value of the whole rising part (the peak before the spout breaks through is short).
- The bed's weight per column area, W/A = m_s g / A_c, is printed beside them: a spouting bed carries
  part of its weight on the walls and the cone, so its pressure drop lies below W/A.

The inlet-outlet pressure drop includes the gas's own losses at the orifice and in the column (the
dynamic pressure of the jet, rho_g u^2/2, 6 Pa at 3 m/s, 440 Pa at 27 m/s); measurements subtract
the empty column's: here it is not subtracted.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..outputs import uncertainty as u

SETTLE = 0.5
"""Fraction of each hold left out of its average (the bed's transient after the ramp)."""

BATCHES = 5
"""Batches of a hold's settled part for the standard error of its mean."""


def staircase(levels, hold, ramp):
    """operating.inlet_schedule of a rising and falling staircase: from 0 at t = 0, each level of
    ``levels`` (fractions of the inlet velocity, strictly increasing) reached by a ramp of ``ramp`` s
    and held ``hold`` s, then back down through the levels below the top (the top held once)."""
    levels = [float(f) for f in levels]
    if len(levels) < 2 or any(b <= a for a, b in zip(levels, levels[1:])) or levels[0] <= 0:
        raise ValueError(f"levels must be at least two fractions > 0, strictly increasing (got {levels})")
    if not (hold > 0 and ramp > 0):
        raise ValueError(f"hold and ramp must be > 0 s (got {hold}, {ramp})")
    points, t = [[0.0, 0.0]], 0.0
    for f in levels + levels[-2::-1]:
        t += ramp
        points.append([t, f])
        t += hold
        points.append([t, f])
    return points


@dataclass(frozen=True)
class Hold:
    """One level of the staircase: fraction f of the inlet velocity held from start to end (s), on the
    rising or the falling branch."""
    fraction: float
    start: float
    end: float
    branch: str


def holds_of(schedule):
    """The holds of a schedule: consecutive points of equal fraction > 0; a hold above the previous
    one is on the rising branch, below it on the falling one."""
    holds, previous = [], 0.0
    for (t0, f0), (t1, f1) in zip(schedule, schedule[1:]):
        if f0 == f1 and f0 > 0 and t1 > t0:
            holds.append(Hold(float(f0), float(t0), float(t1), "rising" if f0 > previous else "falling"))
            previous = f0
    return holds


def _weights(time):
    """Each sample's share of the time axis (half the gaps either side)."""
    gaps = np.diff(time)
    w = np.zeros_like(time)
    w[:-1] += gaps / 2
    w[1:] += gaps / 2
    return w


def hold_mean(time, dp, hold, settle=SETTLE, batches=BATCHES):
    """(mean, standard error, batch means) of dp over the settled part of a hold: time-weighted, the
    error from ``batches`` equal batches of that part (NaN with fewer samples than batches)."""
    start = hold.start + settle * (hold.end - hold.start)
    inside = (time >= start) & (time <= hold.end)
    t, p = time[inside], dp[inside]
    if t.size < batches:
        return float("nan"), float("nan"), np.full(batches, np.nan)
    w = _weights(t)
    edges = np.linspace(start, hold.end, batches + 1)
    which = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, batches - 1)
    means = np.array([np.sum(p[which == k] * w[which == k]) / np.sum(w[which == k]) for k in range(batches)])
    sizes = np.array([np.sum(w[which == k]) for k in range(batches)])
    return float(np.sum(p * w) / np.sum(w)), float(u.standard_error(means, sizes)), means


@dataclass(frozen=True)
class SpoutingCurve:
    """The holds' superficial velocities U (m/s), mean pressure drops and standard errors (Pa), and
    what follows from them, with the jackknife standard errors of U_ms (m/s) and of the spouting
    pressure drop (Pa) (module docstring)."""
    holds: tuple
    velocity: np.ndarray
    dp: np.ndarray
    dp_se: np.ndarray
    u_ms: float
    u_ms_se: float
    spouting_dp: float
    spouting_dp_se: float
    peak_hold_dp: float
    peak_dp: float


def spouting_curve(time, dp, schedule, inlet_velocity, area_ratio, settle=SETTLE, batches=BATCHES):
    """The curve of a run that followed ``schedule``: hold means and errors, U_ms from the falling
    branch, the spouting pressure drop (the plateau of that fit) and the rising branch's peaks.
    area_ratio = inlet area / column area (D_i/D_c planar, (D_i/D_c)^2 axisymmetric)."""
    time, dp = np.asarray(time, float), np.asarray(dp, float)
    holds = holds_of(schedule)
    means = [hold_mean(time, dp, h, settle, batches) for h in holds]
    stats = np.array([m[:2] for m in means]).reshape(-1, 2)
    per_batch = np.array([m[2] for m in means]).T.reshape(batches, len(holds))   # (batch, hold)
    velocity = np.array([h.fraction * inlet_velocity * area_ratio for h in holds])
    falling = np.array([h.branch == "falling" for h in holds])
    rising_end = max((h.end for h in holds if h.branch == "rising"), default=0.0)
    up = time <= rising_end
    u_ms, plateau = _minimum_spouting(velocity[falling], stats[falling, 0])
    weights = np.ones(batches)       # equal batches of each hold's settled part
    _, u_ms_se = u.jackknife(lambda d: _minimum_spouting(velocity[falling], d[falling])[0], per_batch, weights)
    _, plateau_se = u.jackknife(lambda d: _minimum_spouting(velocity[falling], d[falling])[1], per_batch, weights)
    return SpoutingCurve(tuple(holds), velocity, stats[:, 0], stats[:, 1], u_ms, u_ms_se, plateau, plateau_se,
                         float(np.nanmax(np.where(falling, np.nan, stats[:, 0]))) if (~falling).any() else float("nan"),
                         float(dp[up].max()) if up.any() else float("nan"))


def _minimum_spouting(velocity, dp):
    """(U_ms, spouting pressure drop) where the falling branch's fixed-bed part meets its plateau
    (coupling.closures.fluidisation.fluidisation_fit on the points in increasing U); NaN when the
    branch has fewer than four finite points."""
    from coupling.closures.fluidisation import fluidisation_fit
    order = np.argsort(velocity)
    v, p = velocity[order], dp[order]
    held = np.isfinite(p)
    if held.sum() < 4:
        return float("nan"), float("nan")
    fit = fluidisation_fit(v[held], p[held])
    return float(fit.u_mf), float(fit.plateau)
