"""`spoutbed run SCENE --model dem` with the k-epsilon gas (effect turbulence-k-epsilon in the CFD-DEM
gas, coupling.turbulence.gas_model through coupling.gas_vans): the eddy viscosity is written as a
field of result.nc, the run resumes from its checkpoint as a straight run goes, and the k-epsilon
step's cost is in the gas split; the shipped zhao2008-slot has seed 001's inlet values, and with the effect
switched off the gas gets no turbulence parameters (so none of it is built)."""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.outputs.results import read_result

from test_run_dem import SMALL


def _run(out, end, *extra):
    return main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), *SMALL,
                 "--set", f"numerics.end_time={end}", *extra])


def test_the_k_epsilon_gas_writes_mu_t_resumes_and_costs_its_split(tmp_path):
    first = tmp_path / "ke"
    assert _run(first, 0.004) == 0
    mu_t = read_result(first / "result.nc")["gas_viscosity_turbulent"].values
    assert np.isfinite(mu_t).any() and np.nanmin(mu_t) >= 0.0 and np.nanmax(mu_t) > 0.0
    gas = json.loads((first / "run.json").read_text())["gas_split_ms_per_step"]
    assert gas["turbulence"] > 0.0
    settled = str(first / "settle" / "settled.npz")
    straight = tmp_path / "straight"
    assert _run(straight, 0.006, "--settled", settled) == 0
    assert _run(first, 0.006, "--resume") == 0
    a, b = read_result(first / "result.nc"), read_result(straight / "result.nc")
    # k and eps come back from the checkpoint: the resumed eddy viscosity is the straight run's to the
    # iterative gas solvers' tolerance (their initial guesses are not kept), not the quiescent start's
    ref = b["gas_viscosity_turbulent"].values
    scale = np.nanmax(ref)
    assert np.nanmax(np.abs(a["gas_viscosity_turbulent"].values - ref)) <= 1e-6 * scale


def test_the_cfd_dem_gas_gets_turbulence_parameters_only_when_the_scene_switches_it_on():
    from studies.scene.coupling_params import coupling_params
    from studies.scene.scene import load_scene
    off = ["effects.turbulence-k-epsilon=off", "walls.gas=no-slip"]
    assert coupling_params(load_scene("zhao2008-slot", off, models=("dem",))).gas.turbulence is None
    params = coupling_params(load_scene("zhao2008-slot", [], models=("dem",))).gas.turbulence
    assert params.intensity == pytest.approx(0.0619) and params.length_scale == pytest.approx(7.875e-4)
