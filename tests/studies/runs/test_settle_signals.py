"""`spoutbed settle` interrupted and resumed (issue 21 item 2): SIGTERM/SIGINT while settling write
a checkpoint, say one line and exit 143/130; `settle --resume` finishes the same bed, bit for bit
(the DEM restarts bit for bit from its checkpoint and dem.settle tests the kinetic energy at the
same steps of the bed's own count, so the resumed settling takes the same steps); a checkpoint of
another bed or seed is refused; periodic checkpoints by simulated time."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from studies.cli import main
from studies.runs import dem_bed, settle_checkpoints

SMALL = ["--set", "particles.count=1000"]   # settles in 27,000 steps (5 s on one core): the SIGTERM sent 0.5 s in
# lands mid-run (400 beads settled within 0.6 s on a fast core, and the signal came after the run)
NO_PERIODIC = ["--set", "outputs.checkpoint_interval=100"]   # only the signal's checkpoint
STATE = ("x", "v", "w", "time", "step")


def _state(path):
    with np.load(path) as data:
        return {k: np.array(data[k]) for k in STATE}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted settling of the small bed."""
    out = tmp_path_factory.mktemp("reference") / "bed"
    assert main(["settle", "zhao2008-slot", *SMALL, "--out", str(out)]) == 0
    return out


def _wait_for(path, text, proc, timeout=120.0):
    t0 = time.monotonic()
    while text not in path.read_text():
        assert proc.poll() is None, path.read_text()
        assert time.monotonic() - t0 < timeout, f"no {text!r} after {timeout} s"
        time.sleep(0.05)


def test_sigterm_checkpoints_and_resume_gives_the_same_bed(tmp_path, reference, capsys):
    out, err_path = tmp_path / "bed", tmp_path / "stderr"
    env = {**os.environ, "NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    with open(err_path, "w") as err:
        proc = subprocess.Popen([sys.executable, "-m", "studies.cli", "settle", "zhao2008-slot", *SMALL, *NO_PERIODIC,
                                 "--out", str(out)], stdout=subprocess.DEVNULL, stderr=err, env=env)
        try:
            _wait_for(err_path, "inserted 1000 particles", proc)     # logged just before the first step
            time.sleep(0.5)
            proc.send_signal(signal.SIGTERM)
            assert proc.wait(timeout=60) == 143
        finally:
            proc.kill()
    last = err_path.read_text().replace("\r", "\n").strip().splitlines()[-1]
    assert last.startswith("spoutbed: interrupted (SIGTERM): settling checkpoint at step ")
    assert f"in {out / 'checkpoint.npz'}; --resume continues it" in last
    kept = _state(out / "checkpoint.npz")
    assert 0 < int(kept["step"]) < int(_state(reference / "settled.npz")["step"])
    assert f"at step {int(kept['step'])} " in last
    assert not (out / "settled.npz").exists()

    stray = out / ".checkpoint.npz-killed.tmp"      # what a write killed midway leaves
    stray.write_bytes(b"partial")
    assert main(["settle", "zhao2008-slot", *SMALL, *NO_PERIODIC, "--out", str(out)]) == 2   # no --resume
    assert "--out: already holds a settled bed (settled.npz) or a settling checkpoint" in capsys.readouterr().err
    assert main(["settle", "zhao2008-slot", *SMALL, *NO_PERIODIC, "--out", str(out), "--resume"]) == 0
    assert not stray.exists() and not (out / "checkpoint.npz").exists()
    resumed, straight = _state(out / "settled.npz"), _state(reference / "settled.npz")
    for k in STATE:
        assert np.array_equal(resumed[k], straight[k]), k
    report = json.loads((out / "settle.json").read_text())
    assert report["resumed_from_step"] == int(kept["step"]) and report["wall_s"] > report["part_wall_s"] > 0


def test_sigint_checkpoints_in_process_and_exits_130(tmp_path, monkeypatch, capsys):
    """SIGINT through the same handler (here sent by the process to itself after 2,000 steps)."""
    settle = dem_bed.settle

    def interrupted_after(sim, *args, between=None, **kwargs):
        def hook(s):
            if s.step_count == 2000:
                os.kill(os.getpid(), signal.SIGINT)
            between(s)
        return settle(sim, *args, between=hook, **kwargs)
    monkeypatch.setattr(dem_bed, "settle", interrupted_after)
    out = tmp_path / "bed"
    before = signal.getsignal(signal.SIGINT)   # Python's default handler, or SIG_IGN under nohup/&
    with pytest.raises(SystemExit) as stopped:
        main(["settle", "zhao2008-slot", *SMALL, *NO_PERIODIC, "--out", str(out)])
    assert stopped.value.code == 130
    lines = capsys.readouterr().err.replace("\r", "\n").strip().splitlines()
    assert lines[-1].startswith("spoutbed: interrupted (SIGINT): settling checkpoint at step 2000 ")
    assert int(_state(out / "checkpoint.npz")["step"]) == 2000
    assert signal.getsignal(signal.SIGINT) is before   # restored as it was


def test_a_checkpoint_of_another_bed_or_seed_is_refused(tmp_path, monkeypatch, capsys):
    """--resume of a settling checkpoint with another bed key or seed: one line, exit 2, nothing
    changed; a finished bed resumed is kept and reported."""
    out = tmp_path / "bed"
    monkeypatch.setattr(dem_bed, "settle", lambda sim, *a, between=None, **k: (os.kill(os.getpid(), signal.SIGTERM),
                                                                             between(sim)))
    with pytest.raises(SystemExit):
        main(["settle", "zhao2008-slot", *SMALL, "--out", str(out)])
    monkeypatch.undo()
    before = (out / "checkpoint.npz").read_bytes()
    capsys.readouterr()
    assert main(["settle", "zhao2008-slot", "--set", "particles.count=401", "--out", str(out), "--resume"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--resume: " in err and "is of another bed" in err
    assert main(["settle", "zhao2008-slot", *SMALL, "--seed", "3", "--out", str(out), "--resume"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--seed: differs from the seed" in err and "(0)" in err
    assert (out / "checkpoint.npz").read_bytes() == before and not (out / "settled.npz").exists()


def test_finished_bed_is_kept_on_resume_and_refused_for_another_seed(reference, capsys):
    before = (reference / "settled.npz").read_bytes()
    assert main(["settle", "zhao2008-slot", *SMALL, "--out", str(reference), "--resume"]) == 0
    assert "kept " in capsys.readouterr().out
    assert main(["settle", "zhao2008-slot", *SMALL, "--seed", "1", "--out", str(reference), "--resume"]) == 2
    assert (reference / "settled.npz").read_bytes() == before


def test_periodic_checkpoints_by_simulated_time(tmp_path, monkeypatch):
    """A checkpoint each time simulated time passes a multiple of outputs.checkpoint_interval
    (0.1 s here, about 2,450 steps of 4.1e-5 s), at the first poll (100 steps) after it."""
    times = []
    save = settle_checkpoints.save_checkpoint
    monkeypatch.setattr(settle_checkpoints, "save_checkpoint",
                        lambda path, sim, extra: (times.append(sim.time), save(path, sim, extra)))
    out = tmp_path / "bed"
    assert main(["settle", "zhao2008-slot", *SMALL, "--set", "outputs.checkpoint_interval=0.1", "--out", str(out)]) == 0
    dt = dem_bed.settling_step(dem_bed_scene())
    simulated = json.loads((out / "settle.json").read_text())["simulated_s"]
    marks = np.arange(1, int(simulated / 0.1) + 1) * 0.1
    polls = np.ceil(marks / (100 * dt) - 1e-9) * 100 * dt      # the first poll at or after each mark
    marks = marks[polls < simulated - 0.5 * dt]    # a mark whose poll is the last step or later has none
    assert len(times) == len(marks) >= 5
    assert np.all(np.asarray(times) >= marks) and np.all(np.asarray(times) < marks + 100 * dt + 1e-12)


def dem_bed_scene():
    from studies.scene.scene import load_scene
    return load_scene("zhao2008-slot", ["particles.count=400"], models=["dem"])


def test_a_blow_up_while_settling_is_one_line_naming_the_checkpoint_kept(tmp_path, monkeypatch, capsys):
    """issue 21 item 4: a DEM failure while settling (a NaN, an escaped particle; injected here
    after 300 steps and one checkpoint) is one line, exit 1, naming the checkpoint kept (it was a
    traceback); before any checkpoint, the line says none was written."""
    from dem.errors import NonFiniteError

    def blows_up(sim, *args, between=None, **kwargs):
        sim.run(300)
        if kept_one:
            between.save(sim)
        raise NonFiniteError(f"particle 7 has a non-finite velocity at step {sim.step_count}")
    monkeypatch.setattr(dem_bed, "settle", blows_up)
    for kept_one, words in ((True, "checkpoint.npz, step 300) is kept"), (False, "no settling checkpoint was written")):
        out = tmp_path / f"bed-{kept_one}"
        with pytest.raises(SystemExit) as failed:
            main(["settle", "zhao2008-slot", *SMALL, "--out", str(out)])
        assert str(failed.value.code).startswith("spoutbed: run failed: settling ")     # exit status 1
        assert "particle 7 has a non-finite velocity at step 300" in str(failed.value.code)
        assert words in str(failed.value.code) and "\n" not in str(failed.value.code)
        assert (out / "checkpoint.npz").exists() == kept_one and not (out / "settled.npz").exists()
