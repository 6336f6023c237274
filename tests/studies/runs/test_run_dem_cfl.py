"""numerics.cfl bounds the gas CFL of CFD-DEM (coupling.cfl_bound): the gas step is cut to fewer DEM
sub-steps where the CFL would exceed it, and where even one sub-step exceeds it the run stops with
one line naming the key (exit 1), the state before that step checkpointed; a small bed of 400
beads on cells of 8 d_p."""
import json

import numpy as np
import pytest

from coupling import cfl_bound
from studies.cli import main
from studies.outputs.results import read_result

SMALL = ["--set", "particles.count=400", "--set", "numerics.mesh_ratio=8", "--set", "numerics.average_start=0",
         "--set", "outputs.checkpoint_interval=0.002", "--set", "outputs.snapshot_interval=1"]


def _run(out, settled, *extra):
    return main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), *SMALL, "--settled", str(settled),
                 *extra])


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    out = tmp_path_factory.mktemp("cfl") / "bed"
    assert main(["settle", "zhao2008-slot", "--out", str(out), "--set", "particles.count=400"]) == 0
    return out / "settled.npz"


def test_substeps_by_hand():
    """Bound 1, DEM step 1e-5 s, at most 40 sub-steps. A gas at 3,000 1/s (CFL per second) gives
    floor(0.9 / (3000 1e-5)) = 30; at rest, or slow (10 1/s: 9,000), the most, 40; at 2e5 1/s, 0 ->
    at least 1. A step of 30 sub-steps at CFL 1.5 is taken again with floor(30 0.9 / 1.5) = 18, one
    at CFL 1.01 with 26 (floor(26.7)), at 2 sub-steps with 1 whatever the CFL."""
    assert cfl_bound.substeps_for(3000.0, 1e-5, 1.0, 40) == 30
    assert cfl_bound.substeps_for(0.0, 1e-5, 1.0, 40) == cfl_bound.substeps_for(10.0, 1e-5, 1.0, 40) == 40
    assert cfl_bound.substeps_for(2e5, 1e-5, 1.0, 40) == 1
    assert cfl_bound.fewer(30, 1.5, 1.0) == 18 and cfl_bound.fewer(30, 1.01, 1.0) == 26
    assert cfl_bound.fewer(2, 1.0001, 1.0) == 1


def test_the_gas_step_is_cut_to_keep_the_bound(settled, tmp_path):
    """numerics.dt_gas = 1e-3 s (40 DEM steps of 2.5e-5 s) under numerics.cfl = 1: every gas step
    keeps CFL <= 1 (max_gas_cfl), some span fewer than 40 DEM steps, each a whole number of
    them, and the 10 ms are all simulated (400,000 particle-steps)."""
    out = tmp_path / "cut"
    assert _run(out, settled, "--set", "numerics.dt_gas=1e-3", "--set", "numerics.cfl=1",
                "--set", "numerics.end_time=0.01") == 0
    rec = json.loads((out / "run.json").read_text())
    assert rec["cfl_bound"] == 1.0 and 0.0 < rec["max_gas_cfl"] <= 1.0
    assert rec["substeps"] == 40 and 1 <= rec["substeps_range"][0] < 40
    dt = np.diff(read_result(out / "result.nc")["time"].values)
    assert np.allclose(dt / 2.5e-5, np.round(dt / 2.5e-5)) and dt.min() < 1e-3 - 1e-12
    assert rec["dem_steps"] == 400 and rec["steps"] < 400


def test_a_bound_one_dem_step_cannot_keep_stops_the_run(settled, tmp_path):
    """numerics.cfl = 1e-4, far below what the jet gives at one DEM step of 2.5e-5 s: exit 1, one
    line naming numerics.cfl, the state before the step checkpointed, no result; --resume with the
    bound raised finishes the run."""
    out = tmp_path / "stop"
    with pytest.raises(SystemExit) as stop:   # studies.errors.RunFailed: its text is the line, exit 1
        _run(out, settled, "--set", "numerics.cfl=1e-4", "--set", "numerics.end_time=0.002")
    line = str(stop.value.code)
    assert "\n" not in line and line.startswith("spoutbed: run failed: numerics.cfl: the gas CFL reached")
    assert "above numerics.cfl = 0.0001" in line and "checkpoint of that state" in line
    assert (out / "checkpoint.npz").exists() and not (out / "result.nc").exists()
    assert _run(out, settled, "--set", "numerics.cfl=1", "--set", "numerics.end_time=0.002", "--resume") == 0
    assert json.loads((out / "run.json").read_text())["max_gas_cfl"] <= 1.0


def test_a_failing_gas_solve_stops_the_run_in_one_line(settled, tmp_path, monkeypatch):
    """A gas solver that gives up (coupling.gas_vans raises FloatingPointError: a Krylov solve at a
    non-finite residual, a non-finite velocity) ends the run with one line, exit 1, no result and no
    traceback; the state is spoiled, so only a checkpoint already on disk is kept."""
    from coupling.gas_vans import VansGas
    step, calls = VansGas.step, {"n": 0}

    def failing(self, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] > 3:
            raise FloatingPointError("gas: linear solver GMRES (coupling.krylov) stopped at relative residual nan")
        return step(self, *args, **kwargs)
    monkeypatch.setattr(VansGas, "step", failing)
    out = tmp_path / "nan"
    with pytest.raises(SystemExit) as stop:
        _run(out, settled, "--set", "numerics.end_time=0.002")
    line = str(stop.value.code)
    assert "\n" not in line and line.startswith("spoutbed: run failed: gas step at t = "), line
    assert "relative residual nan" in line and "no result was written" in line
    assert not (out / "result.nc").exists()
