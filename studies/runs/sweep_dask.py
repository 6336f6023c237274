"""The dask executor of `spoutbed sweep`: ``--executor dask [--scheduler ADDR]``, ``--executor dask-slurm``
or ``dask-pbs``, with ``--executor-option KEY=VALUE`` passed to the cluster it starts.

Only where the runs execute changes: each run is still the subprocess ``python -m studies.cli run ...`` (or
``settle``) of the local executor, started by a dask task on a worker in the sweep's working directory,
its output in DIR/logs/<name>.log; so resume, refusal, the shared bed, the index and sweep.nc are those
of studies/runs/sweep.py. The workers must see DIR at the same path (a shared file system, as a cluster's
home or scratch is): the sweep reads each run's result.nc and run.json there.

- ``dask`` without --scheduler: a LocalCluster of --jobs workers of one thread each, in this process
  (``processes=False``; any --executor-option goes to LocalCluster, e.g. ``processes=true``).
- ``dask --scheduler ADDR``: a Client of the running scheduler at ADDR (e.g. ``tcp://10.0.0.5:8786``);
  every unfinished run is submitted at once and the cluster runs one per worker thread.
- ``dask-slurm`` / ``dask-pbs``: dask_jobqueue's SLURMCluster / PBSCluster built with the
  --executor-option keys (``queue=``, ``account=``, ``cores=``, ``memory=``, ``walltime=``, ...) and scaled
  to --jobs workers.

A run's engine threads (NUMBA_NUM_THREADS, OMP_NUM_THREADS, unless set in the worker's environment) are
the worker's CPUs over its threads. SIGINT/SIGTERM to the sweep writes a stop file DIR/.sweep-stop-<token>
that every task looks for each second: each sends SIGTERM to its run, which checkpoints and stops (exit
143), as a local sweep's runs do. (A file, not a dask Event: an Event in a task opens a worker client that
sets itself as dask's default scheduler, and two such in one process, a LocalCluster's two workers, can
leave that default behind for the sweep's later xarray work.)
"""
import contextlib
import datetime
import os
import pathlib
import signal
import subprocess
import sys
import tomllib
import uuid

from . import sweep
from ..errors import NotAvailable, SceneError
from ..log_levels import VERBOSE_ENV

EXECUTORS = ("local", "dask", "dask-slurm", "dask-pbs")
JOBQUEUE = {"dask-slurm": "SLURMCluster", "dask-pbs": "PBSCluster"}
CONNECT_TIMEOUT = 10.0   # s to reach a --scheduler before the sweep is refused
POLL_S = 1.0             # s between a task's looks for the stop file


def parse_options(items):
    """['queue=normal', 'cores=4', 'processes=true'] -> {'queue': 'normal', 'cores': 4, 'processes': True}:
    each value read as a TOML value when it is one (numbers, true/false, "quoted", [lists]), else as text
    (so are times and dates: walltime=04:00:00 stays '04:00:00')."""
    out = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key.isidentifier():
            raise SceneError("--executor-option", "must look like key=value (a keyword of the cluster)", item)
        try:
            value = tomllib.loads(f"v = {text.strip()}")["v"]
        except tomllib.TOMLDecodeError:
            value = text.strip()
        out[key] = text.strip() if isinstance(value, (datetime.date, datetime.time)) else value   # walltime=04:00:00
    return out


def check(executor, scheduler, options):
    """The rules between --executor, --scheduler and --executor-option (SceneError, before anything runs)."""
    if executor not in EXECUTORS:
        raise SceneError("--executor", f"must be one of {', '.join(EXECUTORS)}", executor)
    if scheduler is not None and executor != "dask":
        raise SceneError("--scheduler", "needs --executor dask", scheduler)
    if options and executor == "local":
        raise SceneError("--executor-option", "needs a dask executor (--executor dask, dask-slurm or dask-pbs)",
                         options[0])
    if options and scheduler is not None:
        raise SceneError("--executor-option", "goes to a cluster the sweep starts; with --scheduler the running "
                         "scheduler keeps its own options", options[0])
    return parse_options(options)


def _worker_threads():
    try:
        from distributed import get_worker
        worker = get_worker()
        nthreads = getattr(worker, "nthreads", None) or worker.state.nthreads
    except Exception:
        nthreads = 1
    try:
        cpus = len(os.sched_getaffinity(0))   # a batch job's allocation, not the node's
    except AttributeError:
        cpus = os.cpu_count() or 1
    return max(1, cpus // max(1, nthreads))


def run_on_worker(argv, log_path, cwd, stop_path, verbose=False, command=None):
    """The dask task: ``python -m studies.cli ARGV`` (or ``command + ARGV``) in ``cwd`` with its output in
    ``log_path``; returns its exit code. When the sweep's stop file appears, the run gets SIGTERM and stops
    at its checkpoint."""
    env = dict(os.environ)
    threads = str(_worker_threads())
    env.setdefault("NUMBA_NUM_THREADS", threads)
    env.setdefault("OMP_NUM_THREADS", threads)
    if verbose:
        env[VERBOSE_ENV] = "1"
    log_path = pathlib.Path(log_path)
    log_path.parent.mkdir(parents=True, exist_ok=True)
    with open(log_path, "w") as log:
        child = subprocess.Popen([*(command or [sys.executable, "-m", "studies.cli"]), *argv], stdout=log,
                                 stderr=subprocess.STDOUT, env=env, cwd=cwd, start_new_session=True)
        # its own session: the one signal it gets is the stop file's (a second one, e.g. a terminal's Ctrl-C
        # to a LocalCluster's process group, could land after the run restored its handlers and kill it)
        while True:
            try:
                return child.wait(timeout=POLL_S)
            except subprocess.TimeoutExpired:
                pass
            if os.path.exists(stop_path):
                child.send_signal(signal.SIGTERM)
                return child.wait()


def dask_runner(client, stop_path, command=None):
    """A sweep runner (``f(job, argv, log_path) -> exit code``) that runs each job as a task on ``client``
    (``command``: instead of the worker's ``python -m studies.cli``, as in sweep.subprocess_runner)."""
    cwd = os.getcwd()
    verbose = os.environ.get(VERBOSE_ENV) == "1"

    def run(job, argv, log_path):
        log_path = pathlib.Path(cwd, log_path)
        future = client.submit(run_on_worker, argv, str(log_path), cwd, str(stop_path), verbose, command, pure=False,
                               key=f"spoutbed-{job.name}-{uuid.uuid4().hex[:8]}")
        try:
            return future.result()
        except Exception as exc:     # the worker died, the task could not start: a failed run, said in its log
            with contextlib.suppress(OSError):
                log_path.parent.mkdir(parents=True, exist_ok=True)
                with open(log_path, "a") as log:
                    log.write(f"spoutbed: the dask task of this run failed: {type(exc).__name__}: {exc}\n")
            return 1
    return run


def _start_cluster(executor, n_workers, options):
    if executor == "dask":
        from distributed import LocalCluster
        kwargs = {"n_workers": n_workers, "threads_per_worker": 1, "processes": False,
                  "dashboard_address": "127.0.0.1:0",
                  **options}
        return LocalCluster(**kwargs)
    try:
        import dask_jobqueue
    except ImportError:
        raise NotAvailable(f"--executor {executor} needs dask-jobqueue (pip install dask-jobqueue)") from None
    cluster = getattr(dask_jobqueue, JOBQUEUE[executor])(**options)
    cluster.scale(n_workers)
    return cluster


@contextlib.contextmanager
def executor(kind, scheduler, n_workers, options, out):
    """Yield the runner of ``kind`` (None for local: run_sweep's own subprocess runner), with its cluster
    or its connection to ``scheduler`` open (``out``: the sweep's folder, where a signal leaves the stop
    file); a scheduler that does not answer, or options the cluster refuses, are a SceneError before
    anything is written."""
    if kind == "local":
        yield None
        return
    try:
        from distributed import Client
    except ImportError:
        raise NotAvailable("--executor dask needs dask.distributed (pip install 'dask[distributed]')") from None
    with contextlib.ExitStack() as stack:
        if scheduler is not None:
            try:
                client = Client(scheduler, timeout=CONNECT_TIMEOUT, set_as_default=False)
            except Exception as exc:
                raise SceneError("--scheduler", f"must be the address of a running dask scheduler (none answered "
                                 f"in {CONNECT_TIMEOUT:g} s: {type(exc).__name__})", scheduler) from None
        else:
            try:
                cluster = _start_cluster(kind, n_workers, options)
            except (TypeError, ValueError) as exc:
                raise SceneError("--executor-option", f"was refused by the {kind} cluster ({exc})",
                                 ", ".join(f"{k}={v}" for k, v in options.items())) from None
            stack.callback(cluster.close)
            client = Client(cluster, set_as_default=False)
        stack.callback(client.close)
        stop_path = pathlib.Path(out).resolve() / f".sweep-stop-{uuid.uuid4().hex}"

        def stop(signum):
            with contextlib.suppress(OSError):
                stop_path.parent.mkdir(parents=True, exist_ok=True)
                stop_path.touch()
        sweep.STOPPERS.add(stop)
        stack.callback(sweep.STOPPERS.discard, stop)
        stack.callback(stop_path.unlink, missing_ok=True)
        yield dask_runner(client, stop_path)
