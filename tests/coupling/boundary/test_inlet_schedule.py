"""The inlet velocity in time (coupling.boundary.inlet_schedule), and both engines following it."""
import numpy as np
import pytest

from coupling.boundary.inlet_schedule import check_schedule, inlet_fraction

STAIRS = ((0.0, 0.0), (0.1, 0.4), (0.5, 0.4), (0.6, 0.8), (1.0, 0.8), (1.1, 0.4))


def test_schedule_is_linear_between_points_and_holds_after_the_last():
    t = np.linspace(-0.05, 1.5, 311)
    expected = np.interp(t, [p[0] for p in STAIRS], [p[1] for p in STAIRS])   # numpy's own interpolation
    got = np.array([inlet_fraction(x, 0.0, STAIRS) for x in t])
    assert np.max(np.abs(got - expected)) < 1e-14
    assert inlet_fraction(7.0, 0.0, STAIRS) == 0.4


def test_ramp_without_schedule():
    assert inlet_fraction(0.05, 0.2) == pytest.approx(0.25, rel=1e-15)
    assert inlet_fraction(0.5, 0.2) == 1.0
    assert inlet_fraction(-1.0, 0.2) == 0.0
    assert inlet_fraction(0.0, 0.0) == 1.0


@pytest.mark.parametrize("schedule, rule", [
    (((0.0, 1.0),), "at least two points"),
    (((0.1, 0.0), (1.0, 1.0)), "start at time 0"),
    (((0.0, 0.0), (1.0, 1.0), (1.0, 0.5)), "strictly increasing"),
    (((0.0, 0.0), (1.0, -0.1)), ">= 0"),
    (((0.0, 0.0), (1.0, float("nan"))), "finite"),
    (((0.0, 0.0), (1.0, 1.0, 2.0)), "points [time, fraction]"),
])
def test_broken_schedules_name_their_rule(schedule, rule):
    assert rule in check_schedule(schedule)


def test_both_engines_follow_the_schedule():
    from coupling.params import GasParams
    from tfm.params import Inlet
    inlet = Inlet(velocity=20.0, schedule=STAIRS)
    gas = GasParams(inlet_velocity=20.0, inlet_schedule=STAIRS)
    for t in (0.05, 0.3, 0.55, 1.05, 3.0):
        f = np.interp(t, [p[0] for p in STAIRS], [p[1] for p in STAIRS])
        assert inlet.velocity_at(t) == pytest.approx(20.0 * f, rel=1e-14)
        assert gas.inlet_velocity * inlet_fraction(t, gas.ramp_time, gas.inlet_schedule) == pytest.approx(20.0 * f, rel=1e-14)
    with pytest.raises(ValueError, match="ramp_time"):
        GasParams(inlet_schedule=STAIRS, ramp_time=0.1)
    with pytest.raises(ValueError, match="ramp_time"):
        Inlet(schedule=STAIRS, ramp_time=0.1)
