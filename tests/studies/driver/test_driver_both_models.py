"""The run driver's behaviour, the same for both models, on tiny runs of zhao2008-slot through the
CLI: SIGTERM in the middle of a run writes a checkpoint and exits 143, and `--resume` then ends
where the straight run ends (TFM to 1e-8: Newton's tolerance; CFD-DEM to 1e-5: the gas's iterative
solvers restart without their initial guesses); a folder holding a run is refused without
--resume (exit 2, nothing changed); a folder another process holds is refused (exit 2)."""
import os
import signal

import numpy as np
import pytest

from studies.cli import main
from studies.driver.folder import locked
from studies.outputs.results import read_result

TINY = {
    "tfm": ["--set", "effects.granular-temperature-pde=off", "--set", "effects.granular-temperature-algebraic=on",
            "--set", "numerics.mesh_ratio=25", "--set", "numerics.inlet_cells=2", "--set", "numerics.dt_gas=5e-4",
            "--set", "operating.ramp_time=0.1", "--set", "numerics.tfm_initial_fraction=0.55"],
    "dem": ["--set", "particles.count=400", "--set", "numerics.mesh_ratio=8"],
}
END = {"tfm": 0.003, "dem": 0.004}
RTOL = {"tfm": 1e-8, "dem": 1e-5}
COMMON = ["--set", "numerics.average_start=0", "--set", "outputs.checkpoint_interval=0.002",
          "--set", "outputs.snapshot_interval=0.002"]


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    """One settled bed for every CFD-DEM run here (the first run settles it)."""
    out = tmp_path_factory.mktemp("bed") / "first"
    assert main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), *TINY["dem"], *COMMON,
                 "--set", "numerics.end_time=0.0002"]) == 0
    return str(out / "settle" / "settled.npz")


def run(model, out, settled, *extra):
    bed = ["--settled", settled] if model == "dem" else []
    return main(["run", "zhao2008-slot", "--model", model, "--out", str(out), *TINY[model], *COMMON,
                 "--set", f"numerics.end_time={END[model]}", *bed, *extra])


def adapter_class(model):
    if model == "tfm":
        from studies.runs.run_tfm import TFMRun
        return TFMRun
    from studies.runs.run_dem import CfdDemRun
    return CfdDemRun


@pytest.mark.parametrize("model", ["tfm", "dem"])
def test_sigterm_then_resume_is_the_straight_run(model, settled, tmp_path, monkeypatch, capsys):
    straight, cut = tmp_path / "straight", tmp_path / "cut"
    assert run(model, straight, settled) == 0
    cls = adapter_class(model)
    step = cls.step
    calls = {"n": 0}

    def step_then_signal(self, until):
        calls["n"] += 1
        dt = step(self, until)
        if calls["n"] == 5:
            os.kill(os.getpid(), signal.SIGTERM)
        return dt
    monkeypatch.setattr(cls, "step", step_then_signal)
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        run(model, cut, settled)
    assert exc.value.code == 143
    said = [line for line in capsys.readouterr().err.splitlines() if line.startswith("spoutbed:")]
    assert len(said) == 1 and "SIGTERM" in said[0] and "checkpoint" in said[0]
    assert (cut / "checkpoint.npz").exists() and not (cut / "result.nc").exists()
    monkeypatch.setattr(cls, "step", step)
    assert run(model, cut, settled, "--resume") == 0
    a, b = read_result(straight / "result.nc"), read_result(cut / "result.nc")
    np.testing.assert_allclose(a["time"].values, b["time"].values, rtol=1e-12)
    for name in ("pressure_drop", "particle_kinetic_energy"):
        np.testing.assert_allclose(b[name].values, a[name].values, rtol=RTOL[model], atol=1e-12, err_msg=name)


@pytest.mark.parametrize("model", ["tfm", "dem"])
def test_a_folder_with_a_run_or_in_use_is_refused(model, settled, tmp_path, capsys):
    out = tmp_path / "run"
    assert run(model, out, settled) == 0
    stamp = (out / "result.nc").stat().st_mtime_ns
    capsys.readouterr()
    assert run(model, out, settled) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--out: already holds a run" in err
    with locked(out):
        assert run(model, out, settled, "--resume") == 2
    assert "is in use by another spoutbed process" in capsys.readouterr().err
    assert (out / "result.nc").stat().st_mtime_ns == stamp


@pytest.mark.parametrize("model", ["tfm", "dem"])
def test_batches_and_standard_errors_of_a_run(model, settled, tmp_path):
    """Batches of 0.5 ms: the duration-weighted mean of the batch means of the solids fraction (a
    plain time average in both models) is the window's mean, and the standard errors are finite
    where the bed is, zero-free, and of Eq. (1) of studies.outputs.uncertainty over those batches."""
    from studies.outputs.uncertainty import standard_error
    out = tmp_path / "run"
    assert run(model, out, settled, "--set", "outputs.batch_interval=0.0005") == 0
    ds = read_result(out / "result.nc")
    w = ds["batch_duration"].values
    assert ds.attrs["batches"] == len(w) == round(END[model] / 0.0005) and w.sum() == pytest.approx(END[model])
    batches = ds["solids_fraction_batches"].values.astype(float)
    mean = np.tensordot(w, batches, axes=1) / w.sum()
    alpha = ds["solids_fraction"].values
    inside = np.isfinite(alpha) & np.all(np.isfinite(batches), axis=0)
    np.testing.assert_allclose(mean[inside], alpha[inside], rtol=1e-5, atol=1e-7)
    se = ds["solids_fraction_standard_error"].values
    bed = inside & (alpha > 0.3)
    assert bed.sum() >= 5 and np.all(np.isfinite(se[bed]))        # 400 beads: a few bins of bed
    np.testing.assert_allclose(se[bed], standard_error(batches, w)[bed], rtol=1e-4, atol=1e-7)


def test_a_full_disk_at_the_end_is_one_line_and_keeps_the_checkpoint(settled, tmp_path, monkeypatch, capsys):
    """The result cannot be written (ENOSPC injected into the write of result.nc): one line, exit 1,
    no result.nc, and the final checkpoint is there, so --resume writes the result later."""
    import errno
    from studies.outputs import results
    real = results.write_result

    def full_disk(ds, out_dir):
        raise OSError(errno.ENOSPC, "No space left on device", str(out_dir) + "/result.nc")
    monkeypatch.setattr(results, "write_result", full_disk)
    out = tmp_path / "run"
    capsys.readouterr()
    assert run("tfm", out, settled) == 1
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("spoutbed: error: No space left on device") and "result.nc" in err
    assert not (out / "result.nc").exists() and (out / "checkpoint.npz").exists()
    monkeypatch.setattr(results, "write_result", real)
    assert run("tfm", out, settled, "--resume") == 0 and (out / "result.nc").exists()


def test_an_out_that_cannot_be_a_folder_is_refused_before_computing(settled, tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert run("tfm", blocker / "run", settled) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--out: must be a folder this user can write" in err


@pytest.mark.parametrize("model, stems, series", [("tfm", ["fields"], "fields"), ("dem", ["gas", "particles"], "gas")])
def test_snapshots_are_paraview_time_series(model, stems, series, settled, tmp_path):
    """Snapshots every 1 ms: DIR/snapshots/STEM.pvd lists each VTU with its simulated time, and every
    listed file opens with meshio with the fields both models name alike; the fields' one XDMF file
    DIR/snapshots/SERIES.xdmf holds every snapshot, read step by step with its time by meshio."""
    import json
    import xml.etree.ElementTree as ET
    import meshio
    out = tmp_path / "run"
    assert run(model, out, settled, "--set", "outputs.snapshot_interval=0.001") == 0
    index = json.loads((out / "snapshots" / "index.json").read_text())["snapshots"]
    assert [e["number"] for e in index] == list(range(1, round(END[model] / 0.001) + 1))
    for stem in stems:
        sets = ET.parse(out / "snapshots" / f"{stem}.pvd").getroot().find("Collection").findall("DataSet")
        times = [float(d.get("timestep")) for d in sets]
        assert times == [e["t"] for e in index] and all(0.001 * (k + 1) - 1e-9 <= t for k, t in enumerate(times))
        for d in sets:
            data = meshio.read(out / "snapshots" / d.get("file"))
            if stem == "particles":
                assert data.points.shape[0] == 400 and "velocity" in data.point_data
            else:
                assert {"gas_velocity", "pressure"} <= set(data.point_data)
                assert np.all(np.isfinite(data.point_data["pressure"]))
    with meshio.xdmf.TimeSeriesReader(out / "snapshots" / f"{series}.xdmf") as reader:
        points, _ = reader.read_points_cells()
        assert reader.num_steps == len(index)
        for k, entry in enumerate(index):
            t, point_data, _ = reader.read_data(k)
            assert t == entry["t"] and {"gas_velocity", "pressure"} <= set(point_data)
            assert point_data["pressure"].shape[0] == points.shape[0] and np.all(np.isfinite(point_data["pressure"]))
