"""The inlet gas velocity in time, the same function for the TFM and the CFD-DEM gas.

    U(t) = U_in f(t),

U_in the scene's inlet velocity and f one of

- a linear ramp over t_r (``ramp_time``): f(t) = min(max(t, 0)/t_r, 1), f = 1 when t_r = 0;
- a schedule of points (t_i, f_i), t_0 = 0 < t_1 < ... (``schedule``): f linear between the points
  and f_last after the last one. A staircase (holds joined by short ramps) rising and falling gives
  the pressure drop of a spouted bed against the gas velocity and its hysteresis (Mathur & Epstein
  1974, ch. 2; studies/analysis/spouting_curve.py).
"""
import bisect


def check_schedule(schedule, ramp_time=0.0) -> str:
    """The rule a schedule breaks ('' when it keeps them, and for no schedule): at least two points
    (t_i, f_i), the first at t = 0, times strictly increasing, every value finite and f_i >= 0, and
    no ramp beside it (ramp_time 0: the schedule gives the velocity from t = 0)."""
    if not schedule:
        return ""
    if ramp_time > 0:
        return "must not be combined with a ramp_time > 0"
    points = tuple(schedule)
    if len(points) < 2:
        return "must hold at least two points [time, fraction]"
    for point in points:
        if len(point) != 2 or not all(isinstance(v, (int, float)) and v == v and abs(v) != float("inf")
                                      for v in point):
            return "must be points [time, fraction] of finite numbers"
        if point[1] < 0:
            return "must have fractions >= 0"
    times = [p[0] for p in points]
    if times[0] != 0:
        return "must start at time 0"
    if any(b <= a for a, b in zip(times, times[1:])):
        return "must have strictly increasing times"
    return ""


def inlet_fraction(t: float, ramp_time: float = 0.0, schedule=()) -> float:
    """f(t) of U(t) = U_in f(t): the schedule's piecewise-linear value when one is given, else the
    linear ramp over ramp_time (module docstring)."""
    if schedule:
        times = [p[0] for p in schedule]
        if t >= times[-1]:
            return float(schedule[-1][1])
        i = max(bisect.bisect_right(times, t) - 1, 0)
        (t0, f0), (t1, f1) = schedule[i], schedule[i + 1]
        return float(f0 + (f1 - f0) * (max(t, t0) - t0) / (t1 - t0))
    if ramp_time <= 0.0:
        return 1.0
    return min(max(t, 0.0) / ramp_time, 1.0)
