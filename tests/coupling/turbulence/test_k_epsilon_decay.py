"""coupling.k_epsilon_decay (coupling/verification_turbulence.py): the case passes, its closed form
agrees with a numerical integration of the model's ODEs, and it fails when the model is wrong (C_2
halved; the eps sink's sign flipped)."""
import dataclasses

import pytest
from scipy.integrate import solve_ivp

from coupling import verification_turbulence as vt
from coupling.turbulence import k_epsilon_step
from coupling.turbulence.k_epsilon import STANDARD
from studies.runs.verify import all_within_tolerance, suites


def _failed(records):
    return [r["name"] for r in records if r["tolerance"] is not None and not r["rel_error"] <= r["tolerance"]]


def test_the_case_passes_and_is_in_the_coupling_suite():
    assert suites()["coupling.k_epsilon_decay"] is vt.k_epsilon_decay
    records = vt.k_epsilon_decay()
    assert all_within_tolerance(records), _failed(records)
    assert {"name", "measured", "expected", "rel_error", "unit", "note", "tolerance"} <= set(records[0])
    named = {r["name"]: r for r in records}
    assert named["k(t_end), dt = t_end/400"]["tolerance"] == 0.01
    assert named["decay exponent n, late-time slope"]["expected"] == pytest.approx(1.0 / 0.92)
    order = [r for r in records if r["name"].startswith("order")][0]
    assert abs(order["measured"] - 1.0) <= 0.2


def test_the_closed_form_solves_the_model_odes():
    """k0 (1 + t/t0)^-n and eps0 (1 + t/t0)^-(n+1) against dk/dt = -eps, deps/dt = -C_2 eps^2/k."""
    k0, eps0, t = 1.0, 10.0, 0.7
    sol = solve_ivp(lambda _, y: [-y[1], -1.92 * y[1] ** 2 / y[0]], (0.0, t), [k0, eps0],
                    rtol=1e-12, atol=1e-14)
    k, eps = vt.decaying_turbulence(t, k0, eps0)
    assert sol.y[0, -1] == pytest.approx(k, rel=1e-8) and sol.y[1, -1] == pytest.approx(eps, rel=1e-8)


def test_halving_c_2_fails_the_case():
    """The expected values keep the published C_2 = 1.92: a model run with 0.96 fails."""
    records = vt.k_epsilon_decay(coefficients=dataclasses.replace(STANDARD, c_2=0.96), levels=2,
                                 coarsest_steps=200)
    assert not all_within_tolerance(records)
    assert "k(t_end), dt = t_end/400" in _failed(records)


def test_flipping_the_eps_sink_fails_the_case(monkeypatch):
    """The eps sink -C_2 rho eps^2/k turned into a source (its implicit coefficient negated)."""
    real = k_epsilon_step.eps_sink_rate
    monkeypatch.setattr(k_epsilon_step, "eps_sink_rate", lambda *a, **kw: -real(*a, **kw))
    records = vt.k_epsilon_decay(levels=2, coarsest_steps=200)
    assert not all_within_tolerance(records)
    assert {"k(t_end), dt = t_end/400", "eps(t_end), dt = t_end/400"} <= set(_failed(records))
