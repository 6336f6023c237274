"""The k-epsilon gas of the TFM (coupling/turbulence/gas_model.py built by tfm/solver.py, effect
turbulence-k-epsilon; the model's own tests are in tests/coupling/turbulence/test_gas_model.py).

Through the CLI: a tiny run of zhao2008-slot, whose scene has the effect (seed 001's inlet values and
wall functions), writes the eddy viscosity (>= 0) and resumes from its checkpoint; with the effect
switched off nothing of it is built or written.
"""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.outputs.results import read_result

TINY = ["--set", "numerics.mesh_ratio=25", "--set", "numerics.inlet_cells=2", "--set", "numerics.dt_gas=5e-4",
        "--set", "numerics.average_start=0", "--set", "operating.ramp_time=0.1",
        "--set", "numerics.tfm_initial_fraction=0.55", "--set", "outputs.snapshot_interval=0.002",
        "--set", "outputs.checkpoint_interval=0.002"]
LAMINAR = ["--set", "effects.turbulence-k-epsilon=off", "--set", "walls.gas=no-slip"]


def _run(out, end_time, *extra):
    return main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), *TINY,
                 "--set", f"numerics.end_time={end_time}", *extra])


def test_a_run_with_the_k_epsilon_gas_writes_mu_t_and_resumes(tmp_path):
    out = tmp_path / "ke"
    assert _run(out, 0.004) == 0
    mu_t = read_result(out / "result.nc")["gas_viscosity_turbulent"].values
    assert np.isfinite(mu_t).any() and np.nanmin(mu_t) >= 0.0 and np.nanmax(mu_t) > 0.0
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--resume", *TINY,
                 "--set", "numerics.end_time=0.006"]) == 0
    assert json.loads((out / "run.json").read_text())["total_simulated_s"] == pytest.approx(0.006)


def test_a_laminar_run_builds_and_writes_nothing_of_it(tmp_path):
    out = tmp_path / "laminar"
    assert _run(out, 0.002, *LAMINAR) == 0
    assert "gas_viscosity_turbulent" not in read_result(out / "result.nc")
