"""`spoutbed verify` runs the coupling and tfm suites beside the DEM one, through the same code
(coupling/verification.py, tfm/verification.py, studies/runs/verify.py)."""
import json

import pytest

from studies.runs import verify
from studies.cli import main


def test_list_shows_every_suite_and_marks_the_slow_cases(capsys):
    assert main(["verify", "--list"]) == 0
    out = capsys.readouterr().out
    for name in ("dem.restitution_linear", "coupling.terminal_velocity", "coupling.ergun_packed_bed",
                 "coupling.momentum_exchange", "tfm.flow_mms", "tfm.granular_temperature_haff",
                 "tfm.closures", "tfm.solids_mass_closed_box"):
        assert name in out, name
    assert "coupling.fluidised_plateau [slow" in out and "dem.packing_fraction [slow" in out


def test_slow_cases_run_only_when_named():
    cases = verify.suites()
    assert {"dem.packing_fraction", "coupling.fluidised_plateau"} <= verify.slow_cases()
    assert "coupling.fluidised_plateau" not in verify.select([], cases)
    assert "coupling.fluidised_plateau" not in verify.select(["coupling"], cases)
    assert list(verify.select(["fluidised_plateau"], cases)) == ["coupling.fluidised_plateau"]
    assert set(verify.select(["tfm"], cases)) == {k for k in cases if k.startswith("tfm.")} - {"tfm.minimum_fluidisation"}
    assert set(verify.select(["minimum_fluidisation"], cases)) == {"tfm.minimum_fluidisation",
                                                                 "coupling.minimum_fluidisation"}


def test_coupling_and_tfm_cases_run_through_the_cli(capsys):
    assert main(["verify", "ergun_packed_bed", "tfm.closures", "solids_mass_closed_box"]) == 0
    out = capsys.readouterr().out
    assert "coupling.ergun_packed_bed" in out and "tfm.closures" in out and "tfm.solids_mass_closed_box" in out
    assert "FAIL" not in out


def test_set_reaches_a_coupling_case_and_json_carries_the_records(capsys):
    """--set particles.diameter changes the settling sphere; its expected v_t follows (Stokes: ~d^2)."""
    assert main(["verify", "coupling.terminal_velocity", "--json", "--set", "particles.diameter=70e-6"]) == 0
    settling, gas = json.loads(capsys.readouterr().out)
    assert settling["case"] == "coupling.terminal_velocity" and "d = 7e-05 m" in settling["note"]
    assert 0.2 < settling["expected"] < 0.45 and settling["rel_error"] < 0.02
    assert gas["rel_error"] <= gas["tolerance"]


def test_set_refused_when_no_selected_case_takes_it(capsys):
    assert main(["verify", "tfm.closures", "--set", "particles.diameter=3e-3"]) == 2
    assert "diameter" in capsys.readouterr().err


def test_a_value_an_engine_refuses_is_bad_input(capsys):
    """verify --set with a value the engine's parameters refuse: one line naming it, exit 2."""
    from studies.cli import main
    assert main(["verify", "tfm.front_back_poiseuille", "--set", "gap=-1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "gap=-1" in err[0] and "front_back_gap" in err[0], err


def test_a_value_no_case_can_take_is_refused_before_anything_runs(capsys, monkeypatch):
    """issue 21: verify --set diameter=-2e-3 (a traceback from the gas solver before), a speed or a
    count of 0, a word for a number, a fraction for a count: one line naming the key and the rule,
    exit 2, and no case is run."""
    monkeypatch.setattr(verify, "run_cases", lambda *a, **k: pytest.fail("a case ran"))
    for case, setting, rule in (("coupling.terminal_velocity", "diameter=-2e-3", "must be a finite number > 0"),
                                ("dem.restitution_linear", "speed=0", "must be a finite number > 0"),
                                ("dem.restitution_linear", "steps_per_contact=0", "must be a finite number > 0"),
                                ("dem.restitution_linear", "diameter=abc", "must be a number"),
                                ("dem.restitution_linear", "steps_per_contact=2.5", "must be a whole number")):
        assert main(["verify", case, "--set", setting]) == 2, setting
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and f"--set {setting.split('=')[0]}: {rule}" in err[0], err


def test_a_case_that_breaks_down_with_the_values_given_is_one_line(capsys, monkeypatch):
    """A case that fails other than by a ValueError with --set values: one line naming the case, the
    values and the error, exit 1; --debug shows the traceback; without --set it is not hidden."""
    def broken(diameter=2e-3):
        raise FloatingPointError("gas: linear solver preonly did not converge")
    monkeypatch.setattr(verify, "suites", lambda: {"dem.broken": broken})
    monkeypatch.setattr(verify, "slow_cases", lambda: set())
    with pytest.raises(SystemExit) as exc:
        main(["verify", "dem.broken", "--set", "diameter=3e-3"])
    assert exc.value.code.startswith("spoutbed: run failed: verify dem.broken with diameter=0.003: "
                                     "FloatingPointError: gas: linear solver") and "\n" not in exc.value.code
    with pytest.raises(FloatingPointError):
        main(["--debug", "verify", "dem.broken", "--set", "diameter=3e-3"])
    with pytest.raises(FloatingPointError):
        main(["verify", "dem.broken"])
