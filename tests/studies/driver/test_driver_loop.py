"""The run driver (studies.driver.loop) with a model whose answer is known in closed form: a body
falling from rest, x = g t^2 / 2, v = g t, stepped exactly (x += v dt + g dt^2 / 2, v += g dt) with
steps of varying length, as an adaptive solver takes them. The driver's own behaviour follows from
its contract alone: series per step, the averaging window (mean of x over (t0, t1] as the step
rule sums it, computed here), outputs at multiples of their intervals of simulated time,
checkpoint and resume (bit-identical to the straight run), SIGTERM (checkpoint, exit 143, resume),
a failed step (with and without the state), the refusals and the lock of the folder, stale
temporaries removed, and the cost of a resumed run summed over its parts."""
import json
import os
import signal

import numpy as np
import pytest

from studies.outputs import results
from studies.driver.adapter import StepFailed
from studies.driver.folder import locked
from studies.driver.loop import drive
from studies.errors import RunFailed, SceneError
from studies.scene.scene import load_scene

G = 9.81
DTS = (1.0e-3, 1.5e-3, 0.5e-3)      # the step lengths, in turn


def scene_of(end=0.02, start=0.005, **extra):
    sets = [f"numerics.end_time={end}", f"numerics.average_start={start}", "outputs.checkpoint_interval=0.004",
            "outputs.snapshot_interval=0.005", *(f"{k}={v}" for k, v in extra.items())]
    return load_scene("zhao2008-slot", sets, models=["tfm"])


class Falling:
    """A falling body as a driver adapter; ``fail_at``/``signal_at``: step number that fails/signals."""
    model, label, rank = "tfm", "Falling", 0
    series_names = ("pressure_drop", "bed_height", "particle_kinetic_energy")
    cells, particles = 1, 1

    def __init__(self, scene, fail_at=None, kept=True, signal_at=None):
        self.scene, self.fail_at, self.kept, self.signal_at = scene, fail_at, kept, signal_at
        self.snapshots = []

    @property
    def t(self):
        return self.time

    def peek(self, path):
        with np.load(path) as data:
            return {k[4:]: data[k] for k in data.files if k.startswith("run.")}

    def build(self, restart, log):
        self.time, self.x, self.v, self.n, self.sum, self.weight = 0.0, 0.0, 0.0, 0, 0.0, 0.0
        if restart is None:
            return {}
        with np.load(restart) as data:
            self.time, self.x, self.v, self.sum, self.weight = (float(data[k]) for k in
                                                                ("time", "x", "v", "sum", "weight"))
            self.n = int(data["n"])
            return {k[4:]: data[k] for k in data.files if k.startswith("run.")}

    def describe(self):
        return "a falling body"

    def step(self, until):
        self.n += 1
        if self.n == self.fail_at:
            raise StepFailed("the step failed (test)", state_kept=self.kept)
        dt = min(DTS[self.n % len(DTS)], until - self.time)
        self.x += self.v * dt + 0.5 * G * dt * dt
        self.v += G * dt
        self.time += dt
        if self.n == self.signal_at:
            os.kill(os.getpid(), signal.SIGTERM)
        return dt

    def sample(self):
        return self.x, self.v, 0.5 * self.v ** 2

    def accumulate(self, dt):
        self.sum += self.x * dt
        self.weight += dt

    def snapshot(self, folder, t):
        self.snapshots.append((folder.name, t))
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "body.vtu").write_text(f"{self.x!r}")
        return [folder / "body.vtu"]

    def save(self, path, run_arrays):
        np.savez(path, time=self.time, x=self.x, v=self.v, n=self.n, sum=self.sum, weight=self.weight,
                 **{"run." + k: v for k, v in run_arrays.items()})

    def sums(self):
        return {"sum": self.sum, "weight": self.weight}

    def fields_of(self, sums):
        if sums["weight"] <= 0:
            return {}
        x, z = results.averaging_grid(self.scene)
        mean = np.full((z.size, x.size), sums["sum"] / sums["weight"])
        return {k: mean for k, (dims, _, _, required) in results.VARIABLES.items() if dims == ("z", "x") and required}

    def result(self, series, fields):
        x, z = results.averaging_grid(self.scene)
        return results.make_result(self.scene, "tfm", series["t"], x, z,
                                   {k: series[k] for k in self.series_names}, fields, "[scene]\n")

    def record(self, loop_wall_s):
        return {"falling": True}

    def summary(self, record, ds):
        return ["done"]


def straight_answer(end=0.02, start=0.005, batch=None):
    """Times, positions and the window mean of x of the straight run, by the step rule above; with
    ``batch`` (s) also the batch means of x and their durations (a batch ends with the first step
    ending at or after start + k batch; the last one ends with the run)."""
    t, x, v, n, ts, xs, acc, w = 0.0, 0.0, 0.0, 0, [], [], 0.0, 0.0
    means, durations, b_acc, b_w, k = [], [], 0.0, 0.0, 1
    while t < end - 1e-9 * end:
        n += 1
        dt = min(DTS[n % len(DTS)], end - t)
        x += v * dt + 0.5 * G * dt * dt
        v += G * dt
        t += dt
        ts.append(t)
        xs.append(x)
        if start + 1e-9 * end < t <= end + 1e-9 * end:
            acc, w = acc + x * dt, w + dt
            b_acc, b_w = b_acc + x * dt, b_w + dt
            if batch and t >= start + k * batch - 1e-9 * end:
                means.append(b_acc / b_w)
                durations.append(b_w)
                b_acc, b_w = 0.0, 0.0
                k = int(np.floor((t - start) / batch + 1e-9)) + 1
    if b_w > 0:
        means.append(b_acc / b_w)
        durations.append(b_w)
    if batch:
        return np.array(ts), np.array(xs), acc / w, np.array(means), np.array(durations)
    return np.array(ts), np.array(xs), acc / w


def test_series_window_and_outputs(tmp_path):
    scene = scene_of()
    model = Falling(scene)
    assert drive(scene, tmp_path / "run", model, log=lambda m: None) == ["done"]
    ds = results.read_result(tmp_path / "run" / "result.nc")
    ts, xs, mean = straight_answer()
    np.testing.assert_allclose(ds["time"].values, ts, rtol=1e-15)
    np.testing.assert_allclose(ds["pressure_drop"].values, xs, rtol=1e-13)
    np.testing.assert_allclose(ds["pressure_drop"].values[-1], 0.5 * G * 0.02 ** 2, rtol=1e-12)   # exact rule
    np.testing.assert_allclose(ds["solids_fraction"].values, mean, rtol=1e-13)
    # one snapshot each time t passes a multiple of 5 ms, named by that multiple
    assert [name for name, _ in model.snapshots] == ["0001", "0002", "0003", "0004"]
    for name, t in model.snapshots:
        k = int(name)
        assert 5e-3 * k - 1e-12 <= t < 5e-3 * k + max(DTS)
    record = json.loads((tmp_path / "run" / "run.json").read_text())
    assert record["steps"] == ts.size and record["total_steps"] == ts.size and record["falling"] is True
    assert record["simulated_s"] == pytest.approx(0.02) and record["averaged_s"] == pytest.approx(0.015)
    assert not (tmp_path / "run" / ".lock").exists()


def test_interrupted_by_sigterm_then_resumed_is_the_straight_run(tmp_path, capsys):
    scene = scene_of()
    out = tmp_path / "run"
    with pytest.raises(SystemExit) as exc:
        drive(scene, out, Falling(scene, signal_at=7), log=lambda m: None)
    assert exc.value.code == 143
    said = [line for line in capsys.readouterr().err.splitlines() if line.startswith("spoutbed:")]
    assert len(said) == 1 and "SIGTERM" in said[0] and "--resume" in said[0]     # beside the progress bar
    assert (out / "checkpoint.npz").exists() and not (out / "result.nc").exists()
    with np.load(out / "checkpoint.npz") as data:
        assert int(data["n"]) == 7 and data["run.series.t"].shape == (7,)
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL      # handlers restored
    drive(scene, out, Falling(scene), resume=True, log=lambda m: None)
    straight = tmp_path / "straight"
    drive(scene, straight, Falling(scene), log=lambda m: None)
    a, b = results.read_result(out / "result.nc"), results.read_result(straight / "result.nc")
    for name in ("time", "pressure_drop", "bed_height", "solids_fraction"):
        np.testing.assert_array_equal(a[name].values, b[name].values)
    part, whole = (json.loads((p / "run.json").read_text()) for p in (out, straight))
    assert part["resumed"] and part["steps"] + 7 == whole["steps"] == part["total_steps"]
    assert part["total_simulated_s"] == pytest.approx(0.02) and part["simulated_s"] < 0.02
    assert part["total_wall_s"] >= part["wall_s"]


def test_failed_step_checkpoints_the_kept_state_only(tmp_path):
    scene = scene_of()
    with pytest.raises(RunFailed, match=r"the step failed \(test\) \(checkpoint of that state: .*checkpoint.npz"):
        drive(scene, tmp_path / "kept", Falling(scene, fail_at=12), log=lambda m: None)
    with np.load(tmp_path / "kept" / "checkpoint.npz") as data:
        assert data["run.series.t"].shape == (11,)
    # a spoiled state: the last checkpoint on disk is kept, and said so: the one of the first step
    # ending at or after 8 ms (the second multiple of the 4 ms interval; step 12 ends after it)
    ts = straight_answer()[0]
    saved = ts[ts >= 0.008 - 1e-12][0]
    assert saved < ts[11]
    with pytest.raises(RunFailed, match=rf"the last checkpoint \(.*t = {saved:.6g} s\) is kept"):
        drive(scene, tmp_path / "spoiled", Falling(scene, fail_at=12, kept=False), log=lambda m: None)
    with np.load(tmp_path / "spoiled" / "checkpoint.npz") as data:
        assert float(data["run.t"]) == saved
    with pytest.raises(RunFailed, match="no checkpoint was written"):
        drive(scene, tmp_path / "early", Falling(scene, fail_at=2, kept=False), log=lambda m: None)
    for folder in ("kept", "spoiled", "early"):
        assert not (tmp_path / folder / "result.nc").exists()


def test_refusals_of_a_folder_that_holds_a_run(tmp_path, capsys):
    scene = scene_of()
    out = tmp_path / "run"
    drive(scene, out, Falling(scene), log=lambda m: None)
    stamp = (out / "result.nc").stat().st_mtime_ns
    with pytest.raises(SceneError, match="^--out: already holds a run"):
        drive(scene, out, Falling(scene), log=lambda m: None)
    lines = drive(scene, out, Falling(scene), resume=True, log=lambda m: None)
    assert "already finished at t = 0.02 s" in lines[0] and "kept as it is" in lines[0]
    assert (out / "result.nc").stat().st_mtime_ns == stamp
    with pytest.raises(SceneError, match="^--resume: .*another scene"):
        drive(scene_of(**{"gas.density": 1.2}), out, Falling(scene), resume=True, log=lambda m: None)
    other_model = Falling(scene)
    other_model.model = "dem"
    with pytest.raises(SceneError, match="^--resume: .*checkpoint of the tfm model, not of dem"):
        drive(scene, out, other_model, resume=True, log=lambda m: None)
    (out / "checkpoint.npz").write_bytes(b"PK\x03\x04 truncated")
    with pytest.raises(SceneError, match="^--resume: .*not a readable spoutbed checkpoint"):
        drive(scene_of(end=0.03), out, Falling(scene), resume=True, log=lambda m: None)
    assert (out / "result.nc").stat().st_mtime_ns == stamp


def test_a_checkpoint_of_the_other_models_layout_is_named_as_such(tmp_path):
    """The two models lay their checkpoints out differently (dem.checkpoint keeps the driver's arrays
    as ``e_run.*``, the TFM as ``run.*``), so one model cannot read the other's: the refusal names
    the model, and does not call a good checkpoint unreadable nor tell the user to remove it."""
    scene = scene_of()
    out = tmp_path / "run"
    out.mkdir()
    np.savez(out / "checkpoint.npz", x=np.zeros((3, 3)), **{"e_run.model": np.asarray("dem"), "e_run.t": 0.01})
    with pytest.raises(SceneError, match="^--resume: .*checkpoint of the dem model, not of tfm; choose another --out$"):
        drive(scene, out, Falling(scene), resume=True, log=lambda m: None)
    assert not (out / "result.nc").exists()


KILLED_MID_CHECKPOINT = """
import os, signal, sys
import numpy as np
sys.path.insert(0, {tests!r})
from test_driver_loop import Falling, scene_of
from meshes.atomic import atomic_path
from studies.driver.loop import drive

class KilledWhileSaving(Falling):
    saves = 0

    def save(self, path, run_arrays):
        KilledWhileSaving.saves += 1
        with atomic_path(path) as tmp:
            if KilledWhileSaving.saves == 2:     # half of the second checkpoint on disk, then SIGKILL
                tmp.write_bytes(b"PK\\x03\\x04 half a checkpoint")
                os.kill(os.getpid(), signal.SIGKILL)
            with open(tmp, "wb") as fh:
                np.savez(fh, time=self.time, x=self.x, v=self.v, n=self.n, sum=self.sum, weight=self.weight,
                         **{{"run." + k: v for k, v in run_arrays.items()}})

scene = scene_of()
drive(scene, {out!r}, KilledWhileSaving(scene), log=lambda m: None)
"""


def test_killed_during_a_checkpoint_write_resumes_from_the_one_before(tmp_path):
    """Fault injection: the run process is SIGKILLed in the middle of writing its second checkpoint.
    The first checkpoint is intact under its name, the half-written one is only a .tmp beside it,
    the lock dies with the process, and --resume removes the .tmp and ends on the straight run's
    answer."""
    import pathlib
    import subprocess
    import sys
    out = tmp_path / "run"
    script = KILLED_MID_CHECKPOINT.format(tests=str(pathlib.Path(__file__).parent), out=str(out))
    child = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert child.returncode == -signal.SIGKILL, child.stderr
    stale = list(out.glob(".checkpoint.npz-*.tmp"))
    assert len(stale) == 1 and not (out / "result.nc").exists()
    ts = straight_answer()[0]
    first = ts[ts >= 0.004 - 1e-12][0]          # the first checkpoint: the first step ending at or after 4 ms
    with np.load(out / "checkpoint.npz") as data:
        assert float(data["run.t"]) == first
    scene = scene_of()
    logged = []
    drive(scene, out, Falling(scene), resume=True, log=logged.append)
    assert not stale[0].exists() and any("removed 1 temporary file" in m for m in logged)
    straight = tmp_path / "straight"
    drive(scene, straight, Falling(scene), log=lambda m: None)
    a, b = results.read_result(out / "result.nc"), results.read_result(straight / "result.nc")
    for name in ("time", "pressure_drop", "solids_fraction"):
        np.testing.assert_array_equal(a[name].values, b[name].values)


def test_a_folder_in_use_is_refused_and_stale_temporaries_go(tmp_path):
    scene = scene_of()
    out = tmp_path / "run"
    with locked(out):
        with pytest.raises(SceneError, match=rf"^--out: is in use by another spoutbed process \(pid {os.getpid()}\)"):
            drive(scene, out, Falling(scene), log=lambda m: None)
    assert not (out / "result.nc").exists()
    stale = out / "snapshots" / ".result.nc-abc123.tmp"
    stale.parent.mkdir(parents=True)
    stale.write_text("half a file")
    logged = []
    drive(scene, out, Falling(scene), log=logged.append)
    assert not stale.exists() and any("removed 1 temporary file" in m for m in logged)


def test_batches_give_the_standard_error_and_grow_when_the_run_is_extended(tmp_path):
    """Batches of 1 ms over (5, 20] ms: their means of x, their durations and the standard error
    of Eq. (1) (studies.outputs.uncertainty) computed here from the closed-form steps; then the finished run
    extended to 30 ms (--resume with a later end) has the batches of a straight 30 ms run."""
    from studies.outputs.uncertainty import MAX_BATCHES, merge_batches
    scene = scene_of(**{"outputs.batch_interval": 0.001, "numerics.average_end": 0.02})
    out = tmp_path / "run"
    drive(scene, out, Falling(scene), log=lambda m: None)
    ds = results.read_result(out / "result.nc")
    _, _, mean, means, durations = straight_answer(batch=0.001)
    assert means.size == ds.attrs["batches_before_merging"]
    merged, w = merge_batches(means, durations)
    assert ds.attrs["batches"] == merged.size <= MAX_BATCHES
    np.testing.assert_allclose(ds["batch_duration"].values, w, rtol=1e-12)
    np.testing.assert_allclose(ds["solids_fraction_batches"].values[:, 0, 0], merged, rtol=1e-6)   # float32
    by_hand = np.sqrt(means.size / (means.size - 1) * np.sum(durations ** 2 * (means - mean) ** 2)) / durations.sum()
    np.testing.assert_allclose(ds["solids_fraction_standard_error"].values, by_hand, rtol=1e-12)
    # a falling body's x rises steadily: consecutive batch means are strongly correlated, and said so
    assert ds.attrs["batch_lag1_pressure_drop"] > 0.5
    # extended: the averaging window reaches the new end
    longer = scene_of(end=0.03, **{"outputs.batch_interval": 0.001, "numerics.average_end": 0.03})
    drive(longer, out, Falling(longer), resume=True, log=lambda m: None)
    straight = tmp_path / "straight"
    drive(longer, straight, Falling(longer), log=lambda m: None)
    a, b = results.read_result(out / "result.nc"), results.read_result(straight / "result.nc")
    assert a.attrs["batches_before_merging"] == b.attrs["batches_before_merging"] > means.size
    for name in ("solids_fraction", "solids_fraction_standard_error", "batch_duration"):
        np.testing.assert_allclose(a[name].values, b[name].values, rtol=1e-12)
