"""`spoutbed run SCENE --model dem`: a small CFD-DEM of the default scene end to end (settle, couple,
average, write), resumed from its checkpoint, and its refusals."""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.outputs.results import read_result

# numerics.cfl = 3: this coarse bed's jet reaches a gas CFL of 1.84 at dt_gas = 1e-4 s in its first 4 ms, so
# under the default bound of 1 (or 2, with the step's 0.9 margin) some gas steps would be cut
# (tests/studies/runs/test_run_dem_cfl.py); these tests keep the fixed step
SMALL = ["--set", "particles.count=400", "--set", "numerics.mesh_ratio=8", "--set", "numerics.average_start=0",
         "--set", "outputs.checkpoint_interval=0.002", "--set", "outputs.snapshot_interval=0.002",
         "--set", "numerics.cfl=3"]


def _run(out, end, *extra):
    return main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), *SMALL,
                 "--set", f"numerics.end_time={end}", *extra])


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("dem") / "run"
    assert _run(out, 0.004) == 0
    return out


def test_run_writes_the_results_schema_and_the_cost(first_run):
    ds = read_result(first_run / "result.nc")
    assert ds.attrs["model"] == "dem" and ds.sizes["time"] == 40
    assert np.allclose(np.diff(ds["time"].values), 1e-4)
    assert np.all(np.isfinite(ds["pressure_drop"].values)) and ds["pressure_drop"].values[-1] > 0
    # the settled bed: about 400 particles of 2.03 mm in the V base, solids fraction near packing
    alpha = ds["solids_fraction"].values
    assert 0.3 < np.nanmax(alpha) < 0.74 and ds["bed_height"].values[-1] > 0.005
    assert np.all(np.isfinite(ds["gas_velocity_z"].values[len(ds.z) // 2]))
    rec = json.loads((first_run / "run.json").read_text())
    assert rec["particles_in_bed"] + rec["particles_removed"] == 400
    assert rec["coupled_particle_steps_per_s"] > 0 and rec["wall_s_per_simulated_s"] > 0
    assert set(rec["wall_split_s"]) == {"locate", "void", "gas", "forces", "dem"}
    # the loop-only rate leaves out the set-up; the gas's own split per gas step
    assert 0 < rec["loop_wall_s_per_simulated_s"] <= rec["wall_s_per_simulated_s"] and rec["setup_wall_s"] >= 0
    gas = rec["gas_split_ms_per_step"]
    assert {f"{s}_{k}" for s in ("predictor", "pressure", "correction") for k in ("assemble", "solve", "iterations")} \
        <= set(gas)
    assert gas["pressure_iterations"] == 1.0 and gas["predictor_iterations"] >= 1.0
    assert sum(v for k, v in gas.items() if not k.endswith("iterations")) <= 1e3 * (rec["wall_split_s"]["gas"] + 1e-3) / 40
    assert (first_run / "snapshots" / "0002" / "particles.vtu").exists()
    assert (first_run / "snapshots" / "0002" / "gas.xdmf").exists()


def test_resume_continues_from_the_checkpoint(first_run, tmp_path):
    """A run resumed at 4 ms to 6 ms agrees with a straight 6 ms run from the same settled bed
    (to the iterative solvers' tolerance: the restart does not keep their initial guesses)."""
    settled = str(first_run / "settle" / "settled.npz")
    straight = tmp_path / "straight"
    assert _run(straight, 0.006, "--settled", settled) == 0
    resumed = tmp_path / "resumed"
    resumed.mkdir()
    (resumed / "checkpoint.npz").write_bytes((first_run / "checkpoint.npz").read_bytes())
    assert _run(resumed, 0.006, "--settled", settled, "--resume") == 0
    a, b = read_result(straight / "result.nc"), read_result(resumed / "result.nc")
    # a bed outside the run folder is recorded relative to it (it was the path as given, relative to
    # the working directory of the run, which the record does not keep)
    assert a.attrs["settled_bed"].startswith("..") and (straight / a.attrs["settled_bed"]).samefile(settled)
    assert b.sizes["time"] == 60
    assert np.array_equal(a["time"].values[:40], b["time"].values[:40])
    for name in ("pressure_drop", "particle_kinetic_energy"):
        assert np.allclose(a[name].values, b[name].values, rtol=1e-5, atol=1e-12), name


def test_resuming_a_finished_run_keeps_it(first_run, capsys):
    before = (first_run / "result.nc").read_bytes()
    assert _run(first_run, 0.004, "--resume") == 0
    assert "kept as it is" in capsys.readouterr().out
    assert (first_run / "result.nc").read_bytes() == before


def test_resume_of_another_scene_is_refused(first_run, tmp_path, capsys):
    """A checkpoint resumes only the run that wrote it: a different mesh ratio is refused, nothing written."""
    other = tmp_path / "other"
    other.mkdir()
    (other / "checkpoint.npz").write_bytes((first_run / "checkpoint.npz").read_bytes())
    assert _run(other, 0.006, "--resume", "--set", "numerics.mesh_ratio=10") == 2
    assert "--resume" in capsys.readouterr().err and not (other / "result.nc").exists()


def test_resume_with_another_settled_bed_is_refused(first_run, tmp_path, capsys):
    """issue 21 item 1: --resume continues the bed the run started from; a --settled of other
    content (here the same bed with one particle moved by a micrometre) is refused in one line,
    exit 2, nothing written (it was ignored: the run went on and recorded its first bed)."""
    other = tmp_path / "other"
    other.mkdir()
    (other / "checkpoint.npz").write_bytes((first_run / "checkpoint.npz").read_bytes())
    with np.load(first_run / "settle" / "settled.npz") as data:
        arrays = {k: np.array(data[k]) for k in data.files}
    arrays["x"][0, 2] += 1e-6
    moved = tmp_path / "moved.npz"
    np.savez(moved, **arrays)
    assert _run(other, 0.006, "--resume", "--settled", str(moved)) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("spoutbed: error: --settled: is not the bed the checkpointed run")
    assert sorted(p.name for p in other.iterdir()) == ["checkpoint.npz"]


@pytest.mark.parametrize("content", [b"not a bed\n", "npz of other arrays"], ids=["garbage", "other-arrays"])
def test_a_settled_file_that_is_no_bed_is_refused(tmp_path, capsys, content):
    """issue 21 item 4: a --settled file that is not a settled bed (not a zip; a zip of other
    arrays, as a TFM checkpoint is) is one line naming --settled, exit 2, nothing written (it was a
    31-line traceback, exit 1)."""
    bed = tmp_path / "bed.npz"
    if isinstance(content, bytes):
        bed.write_bytes(content)
    else:
        np.savez(bed, alpha_s=np.zeros(4))
    out = tmp_path / "run"
    assert _run(out, 0.002, "--settled", str(bed)) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("spoutbed: error: --settled: must be a settled bed")
    assert not out.exists()


def test_empty_averaging_window_is_refused(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), "--set", "numerics.end_time=0.5",
                 "--set", "numerics.average_start=1.0"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "numerics.average_start" in err and not out.exists()


def test_dt_gas_must_be_a_multiple_of_dt_dem(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), "--set", "numerics.dt_gas=1e-4",
                 "--set", "numerics.dt_dem=3e-5"]) == 2
    assert "numerics.dt_gas" in capsys.readouterr().err and not out.exists()


def test_a_conical_cfd_dem_is_not_available():
    """The gas solver is planar: an axisymmetric bed is refused by name (exit 3), never run as planar."""
    from studies.scene.coupling_params import coupling_params
    from studies.errors import NotAvailable
    from studies.scene.scene import load_scene
    with pytest.raises(NotAvailable, match="planar 2D"):
        coupling_params(load_scene("conical", []))


@pytest.mark.parametrize("setting, words", [("particles.count=401", "holds 400 particles, the scene 401"),
                                            ("particles.diameter=2.0e-3", "has particles of 2.03-2.03 mm"),
                                            ("particles.density=2500", "another density")])
def test_a_settled_bed_of_another_scene_is_refused(first_run, tmp_path, capsys, setting, words):
    settled = str(first_run / "settle" / "settled.npz")
    out = tmp_path / "other"
    capsys.readouterr()
    assert _run(out, 0.002, "--settled", settled, "--set", setting) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("spoutbed: error: --settled:") and words in err
    assert not (out / "result.nc").exists()


def test_the_settled_bed_is_recorded_by_content(first_run):
    import hashlib
    ds = read_result(first_run / "result.nc")
    assert ds.attrs["settled_bed"] == "settle/settled.npz"          # relative to the run folder
    digest = hashlib.sha256((first_run / "settle" / "settled.npz").read_bytes()).hexdigest()[:16]
    assert ds.attrs["settled_bed_sha256"] == digest
