"""`spoutbed sweep --executor dask [--scheduler ADDR]`: real tiny TFM runs (`python -m studies.cli run`
subprocesses started by dask tasks) on a two-worker LocalCluster, resumed across executors (local ->
dask scheduler -> a LocalCluster the sweep starts), refused like a local sweep; bad executor input
refused in one line with nothing written; --executor-option reaching a dask-jobqueue cluster; the
stop event reaching a run on a worker; SIGTERM to a dask sweep, then resumed."""
import os
import signal
import subprocess
import sys
import threading
import time
import types

import dask
import pytest
import xarray as xr
from test_sweep_signals import TINY, sweep_command

from studies.runs import sweep, sweep_dask
from studies.cli import main

distributed = pytest.importorskip("distributed")

SHORT = [*TINY, "--set", "numerics.end_time=0.01", "--set", "outputs.checkpoint_interval=0.005",
         "--set", "outputs.snapshot_interval=0.01"]   # the later --set wins: 20 steps of 5e-4 s


@pytest.fixture(autouse=True)
def one_thread(monkeypatch):
    monkeypatch.setenv("NUMBA_NUM_THREADS", "1")
    monkeypatch.setenv("OMP_NUM_THREADS", "1")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address="127.0.0.1:0") as c:
        yield c


def _sweep(out, cells, *extra):
    return ["sweep", "zhao2008-slot", "--vary", f"numerics.inlet_cells={cells}", "--models", "tfm",
            "--out", str(out), *SHORT, *extra]


SEEN = []
REAL_TASK = sweep_dask.run_on_worker


def recording_task(argv, *args, **kwargs):
    """The sweep's task, noting on the worker (this process: processes=False) where it ran and what."""
    SEEN.append((distributed.get_worker().address, argv[0]))
    return REAL_TASK(argv, *args, **kwargs)


@pytest.fixture
def on_workers(monkeypatch):
    """The dask tasks the sweep ran: (worker address, spoutbed command). A module-level function, so that
    dask pickles it by reference and the worker appends to this list."""
    SEEN.clear()
    monkeypatch.setattr(sweep_dask, "run_on_worker", recording_task)
    return SEEN


def test_a_sweep_resumes_on_any_executor(tmp_path, cluster, capsys, on_workers):
    out = tmp_path / "sweep"
    assert main(_sweep(out, "2")) == 0                                     # local: run 1 of 2
    first = (out / "tfm-numerics.inlet_cells=2" / "result.nc").stat().st_mtime_ns
    capsys.readouterr()
    # the running scheduler: the finished run is skipped, the other runs in a dask task
    assert main(_sweep(out, "2,3", "--executor", "dask", "--scheduler", cluster.scheduler_address)) == 0
    err = capsys.readouterr().err
    assert "tfm-numerics.inlet_cells=2: finished before, skipped" in err, err
    assert (out / "tfm-numerics.inlet_cells=2" / "result.nc").stat().st_mtime_ns == first
    assert len(on_workers) == 1 and on_workers[0][0] in cluster.scheduler.workers and on_workers[0][1] == "run"
    ds = xr.load_dataset(out / sweep.COMBINED)
    assert list(ds["run"].values) == ["tfm-numerics.inlet_cells=2", "tfm-numerics.inlet_cells=3"]
    assert list(ds["numerics_inlet_cells"].values) == [2.0, 3.0] and ds["wall_s"].attrs["units"] == "s"
    log = (out / sweep.LOGS / "tfm-numerics.inlet_cells=3.log").read_text()
    assert "wrote" in log and "result.nc" in log
    # a run that died after its checkpoint: a LocalCluster started by the sweep resumes only it
    (out / "tfm-numerics.inlet_cells=3" / "result.nc").unlink()
    assert main(_sweep(out, "2,3", "--executor", "dask", "--jobs", "2")) == 0
    assert "resuming from" in (out / sweep.LOGS / "tfm-numerics.inlet_cells=3.log").read_text()
    assert (out / "tfm-numerics.inlet_cells=2" / "result.nc").stat().st_mtime_ns == first
    rows = (out / sweep.INDEX).read_text().splitlines()[1:]
    assert len(rows) == 2 and all(",finished,0," in r for r in rows)
    capsys.readouterr()
    # another --set into the same folder: refused before any task, as a local sweep refuses it
    index = (out / sweep.INDEX).read_text()
    code = main(_sweep(out, "2,3", "--set", "numerics.end_time=0.02", "--executor", "dask", "--scheduler",
                       cluster.scheduler_address))
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "numerics.end_time" in err[0], err
    assert len(on_workers) == 2 and (out / sweep.INDEX).read_text() == index
    assert dask.config.get("scheduler", None) is None   # no worker client left itself as dask's default


def test_bad_executor_input_is_refused_in_one_line_nothing_written(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(sweep_dask, "CONNECT_TIMEOUT", 1.0)
    out = tmp_path / "out"
    cases = [(["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler: needs --executor dask"),
             (["--executor-option", "queue=normal"], "--executor-option: needs a dask executor"),
             (["--executor", "ray"], "--executor: must be one of"),
             (["--executor", "dask", "--executor-option", "queue"], "--executor-option: must look like key=value"),
             (["--executor", "dask", "--executor-option", "no_such_keyword=1"], "--executor-option: was refused"),
             (["--executor", "dask", "--scheduler", "tcp://127.0.0.1:1"], "--scheduler: must be the address of a "
                                                                           "running dask scheduler")]
    for extra, said in cases:
        code = main(_sweep(out, "2,3", *extra))
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and said in err[0], (extra, err)
        assert not out.exists()
    assert sweep_dask.parse_options(["cores=4", "memory=8GB", "processes=true", "walltime=04:00:00",
                                     'job_extra_directives=["--constraint=cpu"]']) == \
        {"cores": 4, "memory": "8GB", "processes": True, "walltime": "04:00:00",
         "job_extra_directives": ["--constraint=cpu"]}


def test_executor_options_reach_the_jobqueue_cluster(tmp_path, monkeypatch):
    """dask-slurm builds dask_jobqueue.SLURMCluster from the --executor-option keys and scales it to --jobs
    workers (a stand-in module: no Slurm here); its runner runs a command on those workers."""
    made = {}

    class SLURMCluster(distributed.LocalCluster):
        def __init__(self, **kwargs):
            made.update(kwargs)
            super().__init__(n_workers=0, threads_per_worker=1, processes=False, dashboard_address="127.0.0.1:0")

        def scale(self, n=0, **kw):
            made["scaled"] = n
            return super().scale(n)

    monkeypatch.setitem(sys.modules, "dask_jobqueue", types.SimpleNamespace(SLURMCluster=SLURMCluster))
    options = sweep_dask.check("dask-slurm", None, ["queue=normal", "account=bed", "cores=1", "memory=2GB"])
    with sweep_dask.executor("dask-slurm", None, 2, options, tmp_path) as runner:
        assert made == {"queue": "normal", "account": "bed", "cores": 1, "memory": "2GB", "scaled": 2}
        job = sweep.Job("help", "tfm", (), tmp_path / "help")
        assert runner(job, ["--help"], tmp_path / "logs" / "help.log") == 0
    assert "usage: spoutbed" in (tmp_path / "logs" / "help.log").read_text()


def test_a_signal_to_the_sweep_stops_the_run_on_its_worker(tmp_path, cluster):
    """forward_signal (the sweep's SIGTERM/SIGINT handler) writes the stop file through the executor's stopper;
    the task sends SIGTERM to its run (here a sleeping Python) and returns its exit code."""
    with sweep_dask.executor("dask", cluster.scheduler_address, 1, {}, tmp_path) as runner:
        assert runner is not None and len(sweep.STOPPERS) == 1
        sweep.forward_signal(signal.SIGTERM)
        assert len(list(tmp_path.glob(".sweep-stop-*"))) == 1
    assert not sweep.STOPPERS and not list(tmp_path.glob(".sweep-stop-*"))   # gone with the executor
    client = distributed.Client(cluster, set_as_default=False)
    stop_path = tmp_path / ".sweep-stop-test"
    sweep.STOPPERS.add(stopper := (lambda signum: stop_path.touch()))
    try:
        runner = sweep_dask.dask_runner(client, stop_path, command=[sys.executable, "-c"])
        got = {}
        job = sweep.Job("sleeper", "tfm", (), tmp_path / "sleeper")
        thread = threading.Thread(target=lambda: got.update(code=runner(job, ["import time; time.sleep(60)"],
                                                                       tmp_path / "sleeper.log")))
        t0 = time.perf_counter()
        thread.start()
        time.sleep(1.5)
        sweep.forward_signal(signal.SIGTERM)
        thread.join(30)
        assert got["code"] == -signal.SIGTERM and time.perf_counter() - t0 < 20
    finally:
        sweep.STOPPERS.discard(stopper)
        client.close()


def test_sigterm_to_a_dask_sweep_stops_its_runs_at_their_checkpoints(tmp_path):
    """The local sweep's signal test on a LocalCluster of two workers: SIGTERM to the sweep, each run stops
    at its checkpoint (143, one line in its log), the sweep exits 143; the same command finishes both."""
    out = tmp_path / "sweep"
    # 0.2 s, not the local test's 0.04 s: the second run waits for the first one's form compilation,
    # and a run of 0.04 s could end inside the stop file's one-second poll (a failure seen in CI)
    command = [*sweep_command(out), "--set", "numerics.end_time=0.2", "--executor", "dask"]
    env = {**os.environ, "NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    runs = [out / "tfm-numerics.inlet_cells=2", out / "tfm-numerics.inlet_cells=3"]
    deadline = time.time() + 120
    while not all((r / "checkpoint.npz").exists() for r in runs):
        assert proc.poll() is None and time.time() < deadline, proc.communicate()
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 143, err
    assert all(",interrupted,143," in row for row in (out / sweep.INDEX).read_text().splitlines()[1:])
    for r in runs:
        assert not (r / ".lock").exists() and not (r / "result.nc").exists() and (r / "checkpoint.npz").exists()
        assert "spoutbed: interrupted (SIGTERM)" in (out / sweep.LOGS / f"{r.name}.log").read_text()
    again = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert again.returncode == 0, again.stderr
    assert all("resuming from" in (out / sweep.LOGS / f"{r.name}.log").read_text() for r in runs)
