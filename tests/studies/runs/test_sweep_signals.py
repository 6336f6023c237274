"""SIGTERM to a running `spoutbed sweep` (real TFM runs, two at a time, in their own processes):
the sweep passes the signal on to its runs, each writes its checkpoint and stops, the sweep waits
for them, rewrites its index and exits 143 with one line; no run is left running (their folder
locks are gone) and the same command then finishes every run from its checkpoint."""
import csv
import os
import signal
import subprocess
import sys
import time

TINY = ["--set", "effects.granular-temperature-pde=off", "--set", "effects.granular-temperature-algebraic=on",
        "--set", "numerics.mesh_ratio=25", "--set", "numerics.dt_gas=5e-4", "--set", "operating.ramp_time=0.1",
        "--set", "numerics.tfm_initial_fraction=0.55", "--set", "numerics.average_start=0",
        "--set", "numerics.end_time=0.04", "--set", "outputs.checkpoint_interval=0.001",
        "--set", "outputs.snapshot_interval=0.04"]


def sweep_command(out):
    return [sys.executable, "-m", "studies.cli", "sweep", "zhao2008-slot", "--vary", "numerics.inlet_cells=2,3",
            "--models", "tfm", "--jobs", "2", "--out", str(out), *TINY]


def test_sigterm_reaches_the_runs_and_the_sweep_resumes(tmp_path):
    out = tmp_path / "sweep"
    env = {**os.environ, "NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    sweep = subprocess.Popen(sweep_command(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    runs = [out / "tfm-numerics.inlet_cells=2", out / "tfm-numerics.inlet_cells=3"]
    deadline = time.time() + 120
    while not all((r / "checkpoint.npz").exists() for r in runs):        # both runs are stepping
        assert sweep.poll() is None and time.time() < deadline, sweep.communicate()
        time.sleep(0.2)
    sweep.send_signal(signal.SIGTERM)
    _, err = sweep.communicate(timeout=120)
    assert sweep.returncode == 143, err
    said = [line for line in err.splitlines() if line.startswith("spoutbed: interrupted")]
    assert len(said) == 1 and "SIGTERM" in said[0]
    for r in runs:
        assert not (r / ".lock").exists() and not (r / "result.nc").exists()     # stopped, not finished
        assert (r / "checkpoint.npz").exists()
    logs = [(out / "logs" / f"{r.name}.log").read_text() for r in runs]
    assert all("spoutbed: interrupted (SIGTERM)" in log for log in logs)
    # the same command resumes both runs from their checkpoints and finishes
    again = subprocess.run(sweep_command(out), capture_output=True, text=True, env=env, timeout=600)
    assert again.returncode == 0, again.stderr
    with open(out / "sweep.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted(r["status [-]"] for r in rows) == ["finished", "finished"]
    assert all("resuming from" in (out / "logs" / f"{r.name}.log").read_text() for r in runs)
