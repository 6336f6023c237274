"""Verification cases against analytic solutions (each docstring names the analytic result)."""
import pytest

from dem.verification import CASES, energy_conservation, hertz_contact_duration, restitution_hertz, \
    restitution_linear, rolling_five_sevenths


def _one(records):
    assert len(records) >= 1
    rec = records[0]
    assert set(rec) == {"name", "measured", "expected", "rel_error", "unit", "note", "tolerance"}
    return rec


def test_restitution_linear_within_1_percent():
    """Analytic: the spring-dashpot of seed 001 Eqs. 11-16 gives e = eta exactly."""
    for eta in (0.9, 0.5):
        assert _one(restitution_linear(restitution=eta))["rel_error"] < 0.01


def test_restitution_hertz_within_1_percent():
    """Analytic: with the calibrated Tsuji damping the Hertz collision restitution equals e."""
    assert _one(restitution_hertz(restitution=0.9))["rel_error"] < 0.01
    assert _one(restitution_hertz(restitution=0.7, speed=3.0))["rel_error"] < 0.01


def test_hertz_contact_duration_within_2_percent():
    """Analytic: t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5) (Johnson 1985)."""
    assert _one(hertz_contact_duration())["rel_error"] < 0.02
    assert _one(hertz_contact_duration(speed=0.2, diameter=1e-3))["rel_error"] < 0.02


def test_sliding_sphere_ends_rolling_at_five_sevenths():
    """Analytic: angular momentum about the contact point gives v_end = 5/7 v0."""
    assert _one(rolling_five_sevenths())["rel_error"] < 0.01
    assert _one(rolling_five_sevenths(law="hertz", mu=0.5))["rel_error"] < 0.01


def test_elastic_collision_conserves_energy():
    """Analytic: e = 1 and no friction: kinetic energy after = before (tolerance 1e-4)."""
    assert _one(energy_conservation())["rel_error"] < 1e-4
    assert _one(energy_conservation(law="hertz"))["rel_error"] < 1e-4


def test_overrides_and_cases_registry():
    from studies.runs import verify
    assert set(CASES) >= {"restitution_linear", "restitution_hertz", "hertz_contact_duration",
                          "rolling_five_sevenths", "energy_conservation"}
    assert "dem.packing_fraction" in verify.suites()   # the zhao2008 bed's case: studies/runs/verify_dem.py
    rec = _one(CASES["restitution_linear"](diameter=3e-3, density=1000.0, stiffness=500.0, restitution=0.8))
    assert rec["expected"] == 0.8 and rec["rel_error"] < 0.01
    with pytest.raises(TypeError):
        CASES["restitution_linear"](no_such_key=1)
