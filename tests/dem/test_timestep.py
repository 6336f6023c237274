"""Critical time step: contact duration (linear), Rayleigh time (Hertz); refusal above the safe fraction."""
import math

import numpy as np
import pytest

from dem.errors import TimeStepError
from dem.params import DEMConfig, GranularHooke, HertzMindlin, LinearSpringDashpot
from dem.timestep import check_time_step, critical_time_step


def _cfg(law, dt, **kw):
    return DEMConfig(radii=np.full(4, 1e-3), density=2380.0, contact=law, dt=dt, **kw)


def test_linear_critical_is_seed001_collision_time():
    law = LinearSpringDashpot(1000.0, 0.9)
    m = 2380.0 * 4 / 3 * math.pi * 1e-9
    info = critical_time_step(_cfg(law, 1e-5))
    assert info.critical == pytest.approx(law.collision_time(m / 2))
    assert info.kind == "contact duration"
    assert info.fraction == pytest.approx(1e-5 / info.critical)
    assert "of the contact duration" in info.describe()


def test_hooke_and_hertz_critical():
    hooke = GranularHooke(k_n=1000.0, k_t=286.0, gamma_n=0.0, gamma_t=0.0)
    m = 2380.0 * 4 / 3 * math.pi * 1e-9
    assert critical_time_step(_cfg(hooke, 1e-5)).critical == pytest.approx(math.pi * math.sqrt(m / 2 / 1000.0))
    hz = HertzMindlin(2e11, 0.3, 0.9)
    info = critical_time_step(_cfg(hz, 1e-8))
    g = 2e11 / 2.6
    assert info.kind == "Rayleigh time"
    assert info.critical == pytest.approx(math.pi * 1e-3 * math.sqrt(2380.0 / g) / (0.1631 * 0.3 + 0.8766))


def test_step_above_safe_fraction_is_refused():
    law = LinearSpringDashpot(1000.0, 0.9)
    crit = critical_time_step(_cfg(law, 1e-5)).critical
    check_time_step(_cfg(law, 0.19 * crit))
    with pytest.raises(TimeStepError, match="time step too large.*contact duration"):
        check_time_step(_cfg(law, 0.21 * crit))
    hz = HertzMindlin(2e11, 0.3, 0.9)
    with pytest.raises(TimeStepError, match="Rayleigh time"):
        check_time_step(_cfg(hz, 1e-6))      # seed 002's dt with E = 200 GPa, 2 mm: 1.7 T_R
    assert issubclass(TimeStepError, ValueError)
