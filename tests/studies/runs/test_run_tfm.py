"""`spoutbed run SCENE --model tfm`: a tiny run of the shipped zhao2008-slot scene end to end (results
schema, run.json rates, checkpoint, resume, snapshots) and the refusals (exit 3 for what the engine
cannot do, exit 2 for bad input, exit 1 with the checkpoint kept when the solver fails; the refusal of
the transported granular temperature is tests/studies/test_cli.py::test_run_tfm_refuses_what_the_engine_lacks).

The tiny run: d_m/d_p = 25 with one cell across the inlet (92 cells), dt 5e-4 s, a 0.1 s inlet ramp
and the bed patched at 0.55 (the frictional pressure is 12.5 Pa there, not the 1.1e12 Pa of the
tangent continuation at alpha_max = 0.65, which kicks the bed top on the first step), 3 ms.
"""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.errors import RunFailed
from studies.outputs.results import VARIABLES, read_result
from tfm.solver import BOUND_TOL

ALGEBRAIC = ["--set", "effects.granular-temperature-pde=off", "--set", "effects.granular-temperature-algebraic=on"]
TINY = ["--set", "numerics.mesh_ratio=25", "--set", "numerics.inlet_cells=2", "--set", "numerics.dt_gas=5e-4",
        "--set", "numerics.average_start=0", "--set", "operating.ramp_time=0.1",
        "--set", "numerics.tfm_initial_fraction=0.55", "--set", "outputs.snapshot_interval=0.001",
        "--set", "outputs.checkpoint_interval=0.001"]


def run(out, end_time, *extra, theta=ALGEBRAIC):
    return main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), *theta, *TINY,
                 "--set", f"numerics.end_time={end_time}", *extra])


def test_tiny_run_with_the_scenes_transported_theta(tmp_path):
    """The shipped scene's own granular temperature (effect granular-temperature-pde): the run
    records it, and Theta >= 0 in the averaged field (tfm/granular_energy_step.py keeps it so)."""
    out = tmp_path / "pde"
    assert run(out, 0.002, theta=[]) == 0
    ds = read_result(out / "result.nc")
    assert "granular-temperature-pde" in ds.attrs["tfm_granular_temperature"]
    assert json.loads((out / "run.json").read_text())["granular_temperature"] == "granular-temperature-pde"
    theta = ds["granular_temperature"].values
    assert np.isfinite(theta).any() and np.nanmin(theta) >= 0.0


@pytest.fixture(scope="module")
def straight(tmp_path_factory):
    out = tmp_path_factory.mktemp("tfm") / "straight"
    assert run(out, 0.003) == 0
    return out


def test_tiny_run_writes_the_results_schema(straight, capsys):
    ds = read_result(straight / "result.nc")
    assert ds.attrs["model"] == "tfm" and ds.attrs["scene_name"] == "zhao2008-slot"
    for name in VARIABLES:          # granular_temperature, the k-epsilon gas's mu_t, the front/back walls' shear
        if not name.startswith("front_back_wall_normal_stress"):   # the CFD-DEM's beads' contacts only
            assert name in ds, name
    assert ds["time"].values[-1] == pytest.approx(0.003)
    dp = ds["pressure_drop"].values
    assert np.all(np.isfinite(dp)) and np.all(dp > 0)
    assert np.all(np.isfinite(ds["bed_height"].values)) and np.all(ds["bed_height"].values > 0)
    alpha = ds["solids_fraction"].values
    inside = np.isfinite(alpha)
    assert 0.5 < inside.mean() < 1.0           # NaN only beside the V base
    assert np.nanmin(alpha) >= -BOUND_TOL and np.nanmax(alpha) <= 0.65 + BOUND_TOL
    theta = ds["granular_temperature"].values
    assert np.nanmin(theta) >= 0.0
    record = json.loads((straight / "run.json").read_text())
    for key in ("wall_s_per_simulated_s", "cell_steps_per_s", "wall_s", "cells", "steps"):
        assert record[key] is not None and record[key] > 0, key
    assert record["simulated_s"] == pytest.approx(0.003) and record["model"] == "tfm"
    assert record["steps"] == ds.sizes["time"]
    # solids bookkeeping (tfm.run): volume + cumulative outflow = initial volume (the implicit
    # upwind transport is conservative to round-off and Newton tolerance), bounds of every step
    balance = record["solids_volume_m2_per_m"]
    assert balance["initial"] > 0 and balance["relative_imbalance"] < 1e-10
    lo, hi = record["alpha_s_range"]
    assert -BOUND_TOL <= lo <= hi <= 0.65 + BOUND_TOL
    assert record["theta_min_m2_per_s2"] >= 0.0
    assert (straight / "checkpoint.npz").exists()
    assert sorted(p.name for p in (straight / "snapshots").iterdir() if p.is_dir()) == ["0001", "0002", "0003"]
    assert {"index.json", "fields.pvd"} <= {p.name for p in (straight / "snapshots").iterdir()}   # the time series
    assert (straight / "snapshots" / "0003" / "fields.xdmf").exists()


def test_resume_continues_then_skips(straight, tmp_path, capsys):
    out = tmp_path / "resumed"
    assert run(out, 0.002) == 0
    capsys.readouterr()
    assert run(out, 0.003, "--resume") == 0
    err = capsys.readouterr().err
    assert "resuming from" in err and "t = 0.002" in err
    a, b = read_result(out / "result.nc"), read_result(straight / "result.nc")
    np.testing.assert_allclose(a["time"].values, b["time"].values, rtol=1e-12)
    np.testing.assert_allclose(a["pressure_drop"].values, b["pressure_drop"].values, rtol=1e-8)
    np.testing.assert_allclose(a["solids_fraction"].values, b["solids_fraction"].values, rtol=1e-8, atol=1e-12)
    stamp = (out / "result.nc").stat().st_mtime_ns
    assert run(out, 0.003, "--resume") == 0
    assert "already finished" in capsys.readouterr().out
    assert (out / "result.nc").stat().st_mtime_ns == stamp
    # a finished folder is not overwritten without --resume, nor resumed with another scene
    assert run(out, 0.003) == 2
    assert "--out" in capsys.readouterr().err
    assert run(out, 0.004, "--resume", "--set", "gas.density=1.2") == 2
    assert "another scene" in capsys.readouterr().err


def test_solver_failure_keeps_the_checkpoint(tmp_path, monkeypatch, capsys):
    from tfm.solver import TFMSolver, TFMStepError
    step = TFMSolver.step
    calls = {"n": 0}

    def failing(self):
        calls["n"] += 1
        if calls["n"] == 4:
            raise TFMStepError(f"TFM step from t = {self.t:.6g} s failed (test)")
        return step(self)
    monkeypatch.setattr(TFMSolver, "step", failing)
    out = tmp_path / "failed"
    with pytest.raises(SystemExit) as exc:
        run(out, 0.003)
    message = str(exc.value.code)
    assert message.startswith("spoutbed: run failed: TFM step from t = 0.0015 s") and "\n" not in message
    assert not (out / "result.nc").exists() and not (out / "run.json").exists()
    with np.load(out / "checkpoint.npz") as data:
        assert float(data["t"]) == pytest.approx(0.0015) and data["run.series.t"].shape == (3,)


@pytest.mark.parametrize("args, status, words", [
    (ALGEBRAIC + ["--set", "geometry.kind=3d", "--set", "numerics.mirror_mesh=false"], 3, ("geometry.kind", "2D meshes only")),
    (ALGEBRAIC + ["--set", "numerics.end_time=0.5", "--set", "numerics.average_start=1.0"], 2,
     ("numerics.average_start",)),
    (ALGEBRAIC + ["--set", "numerics.tfm_initial_fraction=0.7"], 2, ("numerics.tfm_initial_fraction",)),
])
def test_refusals_write_nothing(tmp_path, capsys, args, status, words):
    out = tmp_path / "refused"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), *args]) == status
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1
    for word in words:
        assert word in err
    assert not out.exists()


def test_axisymmetric_conical_scene_runs(tmp_path):
    """The conical scene through the axisymmetric TFM (tfm/form_geometry.py), 2 ms on a coarse mesh:
    run.json says so and gives the solids volume of the bed of revolution in m3, alpha_s times the
    cone's frustum (19 -> 152 mm over (R_c - R_i)/tan 30 deg) and the cylinder above it up to H0,
    computed here; the averaging grid is radial (x >= 0)."""
    import math
    out = tmp_path / "cone"
    assert main(["run", "conical", "--model", "tfm", "--out", str(out), "--set", "numerics.mesh_ratio=12",
                 "--set", "numerics.inlet_cells=2", "--set", "numerics.end_time=0.002",
                 "--set", "numerics.average_start=0.001"]) == 0
    rec = json.loads((out / "run.json").read_text())
    assert rec["coordinates"] == "axisymmetric" and "solids_volume_m2_per_m" not in rec
    r_i, r_c, h0, alpha = 0.0095, 0.076, 0.325, 0.65
    h_cone = (r_c - r_i) / math.tan(math.radians(30.0))
    volume = math.pi * h_cone / 3 * (r_i ** 2 + r_i * r_c + r_c ** 2) + math.pi * r_c ** 2 * (h0 - h_cone)
    # the patched cells are those whose centre lies below H0: a mesh-sized band of the surface
    assert rec["solids_volume_m3"]["initial"] == pytest.approx(alpha * volume, rel=0.03)
    assert rec["solids_volume_m3"]["relative_imbalance"] < 1e-12
    ds = read_result(out / "result.nc")
    assert float(ds["x"].min()) >= 0.0 and "axisymmetric" in ds.attrs["tfm_model"]


def test_a_cfl_bound_below_the_floor_stops_the_run_naming_its_key(tmp_path):
    """numerics.tfm_cfl so small that the step it needs lies below the failed-step floor: the run
    fails (RunFailed: one line, exit 1 from the command line) naming the scene key, the last accepted
    state checkpointed, no result."""
    out = tmp_path / "cfl"
    with pytest.raises(RunFailed) as failed:
        run(out, 0.004, "--set", "numerics.tfm_cfl=1e-5")
    line = str(failed.value)
    assert "\n" not in line and "run failed: numerics.tfm_cfl: " in line and "gas CFL bound" in line, line
    assert (out / "checkpoint.npz").exists() and not (out / "result.nc").exists()
