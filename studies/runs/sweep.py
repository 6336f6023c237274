"""`spoutbed sweep SCENE --vary numerics.mesh_ratio=2,3,4,5 --models tfm,dem --out DIR [--jobs N]`.

The matrix of models times values (several --vary give their cartesian product) runs as parallel
subprocesses ``python -m studies.cli run SCENE --model M --set KEY=V ... --out DIR/<name>``, with
<name> = ``<model>-<key>=<value>[,<key>=<value>...]``, e.g. ``dem-numerics.mesh_ratio=3``.

Resume: a run whose folder holds result.nc and run.json (both written atomically by `spoutbed run`)
is finished and skipped; any other is run again, with ``--resume`` when its folder holds a checkpoint.
So an interrupted or partly failed sweep, given the same command, runs only what is missing. A
finished result whose stored scene differs from the one the sweep would run (another --set, an
edited scene file) is refused, naming the first differing key, rather than silently kept.

One settled bed for the CFD-DEM runs: when no run varies a key that shapes the settled DEM bed
(studies.runs.bed_keys ``BED_KEYS``: geometry, particles, walls, effects, the DEM step), the bed is settled once into DIR/settle
(``spoutbed settle``, with ``--resume`` when its checkpoint is there) and every CFD-DEM run starts
from it (``--settled``), instead of each settling the same bed again; a sweep over such keys lets
each run settle its own. Should the shared settle fail, each run settles its own. DIR/settle/bed-scene.json
keeps the bed keys it was settled for: a later sweep into DIR that asks for other ones is refused
(naming the first differing key) before anything runs or is written.

Outputs in DIR, rewritten after every run (so they describe an interrupted sweep too):
- ``sweep.csv``: the index, one row per run: name, model, the varied keys, status (finished, failed,
  interrupted: stopped at its checkpoint by SIGINT/SIGTERM, not run), exit code, wall time [s], wall time per simulated second [s/s], cells, particles, folder, log.
- ``sweep.nc`` (at the end, when at least one run finished): the finished results combined along a
  ``run`` dimension (fields and series outer-joined on their coordinates), with per-run variables
  ``model``, one per varied key (dots as underscores, e.g. ``numerics_mesh_ratio``), ``wall_s`` [s],
  ``wall_s_per_simulated_s`` [s/s] (of the whole run across --resume), ``cells``, ``particles`` and
  ``scene`` (the resolved TOML).
- ``logs/<name>.log``: each run's stdout and stderr.

Every combination is validated (load_scene with its overrides, for its model) before anything runs
or is written; a bad value is a one-line SceneError naming the key (exit 2). The runner is injectable:
`run_sweep(..., runner=f)` calls ``f(job, argv, log_path) -> exit code`` instead of a subprocess; the
dask executor (``--executor dask``, studies/runs/sweep_dask.py) is such a runner, starting the same
subprocess on a dask worker, so all of the above holds on a cluster too.
"""
import itertools
import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from ..outputs import atomic, runs, tables
from ..driver.signals import Interrupted, deferred_stop
from ..errors import SceneError
from ..outputs.results import read_result, write_netcdf
from .bed_keys import shapes_bed
from ..scene.scene import SECTIONS, load_scene
from ..scene.scene_text import resolved_toml
from ..scene.schema import describe

INDEX, COMBINED, LOGS, SETTLE = "sweep.csv", "sweep.nc", "logs", "settle"
INTERRUPTED = (128 + signal.SIGINT, 128 + signal.SIGTERM)   # exit codes of a run stopped at its checkpoint by a signal
BED_SCENE = "bed-scene.json"   # in DIR/settle: the bed keys of the scene the shared bed was settled for


@dataclass(frozen=True)
class Job:
    name: str
    model: str
    settings: tuple          # ((key, value text), ...)
    out: pathlib.Path
    scene_toml: str = ""     # the resolved scene the run will carry (to recognise its finished result)

    def argv(self, scene, overrides, settled=None):
        """Arguments of `spoutbed run` for this job (after the program name); ``settled``: the
        settled bed a CFD-DEM run starts from."""
        args = ["run", str(scene), "--model", self.model]
        for item in [*overrides, *(f"{k}={v}" for k, v in self.settings)]:
            args += ["--set", item]
        args += ["--out", str(self.out)]
        if self.model == "dem" and settled is not None:
            args += ["--settled", str(settled)]
        if self.out.is_dir() and any(self.out.glob("checkpoint*")):
            args.append("--resume")
        return args


@dataclass
class Outcome:
    job: Job
    status: str = "not run"  # finished, failed, interrupted (exit 130/143: at its checkpoint), not run
    code: int | None = None
    cost: dict = field(default_factory=dict)


def parse_vary(items):
    """['numerics.mesh_ratio=2,3,4,5', ...] -> [('numerics.mesh_ratio', ['2', '3', '4', '5']), ...]."""
    out = []
    for item in items:
        key, sep, values = item.partition("=")
        vals = [v.strip() for v in values.split(",") if v.strip()]
        if not sep or "." not in key or not vals:
            raise SceneError("--vary", "must look like section.key=v1,v2,...", item)
        out.append((key.strip(), vals))
    keys = [k for k, _ in out]
    if len(set(keys)) != len(keys):
        raise SceneError("--vary", "names a key twice", ",".join(keys))
    return out


def parse_models(text):
    models = [m.strip() for m in text.split(",") if m.strip()]
    if not models or any(m not in ("tfm", "dem") for m in models):
        raise SceneError("--models", "must be a comma-separated list of tfm and dem", text)
    return models


def plan(scene, overrides, vary, models, out):
    """Every (model, values) combination as a Job, each validated as its run would load it."""
    out = pathlib.Path(out)
    jobs = []
    combos = list(itertools.product(*[[(k, v) for v in vals] for k, vals in vary])) if vary else [()]
    for model in models:
        for combo in combos:
            resolved = resolved_toml(load_scene(scene, [*overrides, *(f"{k}={v}" for k, v in combo)], models=[model]))
            name = model + ("-" + ",".join(f"{k}={v}" for k, v in combo) if combo else "")
            jobs.append(Job(name, model, tuple(combo), out / name, resolved))
    return jobs


def _flat(table, prefix=""):
    out = {}
    for k, v in table.items():
        out.update(_flat(v, f"{prefix}{k}.") if isinstance(v, dict) else {f"{prefix}{k}": v})
    return out


def check_finished(job):
    """A finished run in the job's folder must carry the job's scene: a result of other settings
    (another --set, an edited scene file) is refused rather than silently kept."""
    if not job.scene_toml:
        return
    try:
        stored = _flat(tomllib.loads(read_result(job.out / runs.RESULT).attrs["scene"]))
    except Exception:   # unreadable: the folder is not a finished run after all
        raise SceneError(str(job.out / runs.RESULT), "is not a readable spoutbed result; remove it to rerun") from None
    wanted = _flat(tomllib.loads(job.scene_toml))
    defaults = _key_defaults()
    for key in sorted(set(stored) | set(wanted)):
        if key not in stored and key in defaults and wanted.get(key) == defaults[key]:
            continue    # a key added since that run, asked for at its default: the run had it so
        if stored.get(key) != wanted.get(key):
            raise SceneError(str(job.out), f"holds a finished run of another scene ({key} is {stored.get(key)!r}, "
                             f"the sweep asks for {wanted.get(key)!r}); give a new --out or remove the folder")


def _key_defaults():
    """{section.key: default} of the scene keys that have one (studies/scene/scene.py SECTIONS)."""
    import dataclasses
    from ..scene.scene import SECTIONS
    out = {}
    for name, cls in SECTIONS.items():
        for f in dataclasses.fields(cls):
            if f.default is not dataclasses.MISSING:
                out[f"{name}.{f.name}"] = f.default
            elif f.default_factory is not dataclasses.MISSING:
                out[f"{name}.{f.name}"] = f.default_factory()
    return out


CHILDREN = set()
"""The run processes a sweep has started and not yet waited for (a signal is passed on to them)."""
STOPPERS = set()
"""Callables ``f(signum)`` that pass a signal on to runs elsewhere (the dask executor's stop event)."""


STOPPING = threading.Event()
"""Set by forward_signal: no run starts after it (a pool thread that has taken the next job of the
queue before the sweep could cancel it skips it; a child started while the signal arrived gets it)."""
_SIGNUM = [0]


def forward_signal(signum):
    """Pass SIGINT/SIGTERM on to every running child: each checkpoints and stops (exit 130/143)."""
    _SIGNUM[0] = _SIGNUM[0] or signum
    STOPPING.set()
    for child in list(CHILDREN):
        if child.poll() is None:
            child.send_signal(signum)
    for stop in list(STOPPERS):
        stop(signum)


def subprocess_runner(command=None, threads=None):
    """A runner that starts ``command + argv`` (default: this Python, ``-m studies.cli``) with its
    output in the log; `threads` sets NUMBA_NUM_THREADS and OMP_NUM_THREADS unless already set."""
    command = list(command or [sys.executable, "-m", "studies.cli"])

    def run(job, argv, log_path):
        env = dict(os.environ)
        if threads:
            env.setdefault("NUMBA_NUM_THREADS", str(threads))
            env.setdefault("OMP_NUM_THREADS", str(threads))
        log_path.parent.mkdir(parents=True, exist_ok=True)
        with open(log_path, "w") as log:
            child = subprocess.Popen(command + argv, stdout=log, stderr=subprocess.STDOUT, env=env)
            CHILDREN.add(child)
            if STOPPING.is_set():     # the signal came while it was starting: it stops at once
                child.send_signal(_SIGNUM[0] or signal.SIGTERM)
            try:
                return child.wait()
            finally:
                CHILDREN.discard(child)
    return run


def _read_cost(job):
    """run.json of the job, its wall time and rate those of the whole run across --resume (total_*)."""
    try:
        cost = json.loads((job.out / runs.COST).read_text())
    except (OSError, ValueError):
        return {}
    if cost.get("total_wall_s") is not None:
        cost.update(wall_s=cost["total_wall_s"], wall_s_per_simulated_s=cost.get("total_wall_s_per_simulated_s"))
    return cost


def shared_bed(todo, scene, overrides, out, runner, log):
    """Path of the bed every CFD-DEM run in ``todo`` starts from, settled once into out/settle
    (module docstring); None when there is no such run, when a run varies a key of BED_KEYS, or
    when the settle failed (then each run settles its own)."""
    dem = [j for j in todo if j.model == "dem" and not any(j.out.glob("checkpoint*"))]   # resumed runs need none
    if not dem or any(shapes_bed(k) for j in dem for k, _ in j.settings):
        return None
    folder = pathlib.Path(out) / SETTLE
    bed = folder / "settled.npz"
    wanted = {k: v for k, v in _flat(tomllib.loads(dem[0].scene_toml)).items() if shapes_bed(k)} if dem[0].scene_toml else {}
    if bed.exists():
        _check_bed(folder, wanted)
        log(f"{SETTLE}: the shared bed {bed} is there, kept")
        return bed
    job = Job(SETTLE, "dem", (), folder)
    argv = ["settle", str(scene), *[a for o in overrides for a in ("--set", o)], "--out", str(folder)]
    if (folder / "checkpoint.npz").exists():
        argv.append("--resume")
    t0 = time.perf_counter()
    code = runner(job, argv, pathlib.Path(out) / LOGS / f"{SETTLE}.log")
    if code in INTERRUPTED:
        log(f"{SETTLE}: interrupted at its checkpoint (exit {code}); the same command resumes it")
        return None
    if code != 0 or not bed.exists():
        log(f"{SETTLE}: failed (exit {code}), see {LOGS}/{SETTLE}.log; each CFD-DEM run settles its own bed")
        return None
    atomic.write_text(folder / BED_SCENE, json.dumps(wanted, indent=1, sort_keys=True, default=str))
    log(f"{SETTLE}: one bed for the {len(dem)} CFD-DEM runs, settled in {time.perf_counter() - t0:.1f} s")
    return bed


def _check_bed(folder, wanted):
    """The shared bed in ``folder`` must have been settled for the bed keys the sweep asks for."""
    try:
        stored = json.loads((folder / BED_SCENE).read_text())
    except (OSError, ValueError):
        raise SceneError(str(folder), f"holds a settled bed without its {BED_SCENE}; remove the folder to "
                         "settle again") from None
    wanted = json.loads(json.dumps(wanted, default=str))   # the stored form
    for key in sorted(set(stored) | set(wanted)):
        if stored.get(key) != wanted.get(key):
            raise SceneError(str(folder), f"holds a bed settled for another scene ({key} is {stored.get(key)!r}, "
                             f"the sweep asks for {wanted.get(key)!r}); give a new --out or remove the folder")


def _execute(job, scene, overrides, runner, log_dir, settled=None):
    """(Outcome, wall s) of running ``job``; (None, 0) when the sweep was signalled before it started."""
    if STOPPING.is_set():
        return None, 0.0
    t0 = time.perf_counter()
    code = runner(job, job.argv(scene, overrides, settled), log_dir / f"{job.name}.log")
    finished = runs.is_finished(job.out)
    status = "finished" if finished and code == 0 else "interrupted" if code in INTERRUPTED else "failed"
    return Outcome(job, status, code, _read_cost(job) if finished else {}), time.perf_counter() - t0


def run_sweep(jobs, scene, overrides, out, n_jobs=1, runner=None, log=None):
    """Run the unfinished jobs, `n_jobs` at a time; returns the Outcomes in plan order. The index is
    rewritten after each run and when interrupted; the combined dataset at the end."""
    out = pathlib.Path(out)
    if out.exists() and not out.is_dir():
        raise SceneError("--out", "must be a folder, not a file", str(out))
    log = log or (lambda m: print(m, file=sys.stderr))
    runner = runner or subprocess_runner(threads=max(1, (os.cpu_count() or 1) // max(1, n_jobs)))
    outcomes = {j.name: Outcome(j) for j in jobs}
    for job in jobs:
        if runs.is_finished(job.out):
            check_finished(job)
    todo = []
    for k, job in enumerate(jobs, 1):
        if runs.is_finished(job.out):
            outcomes[job.name] = Outcome(job, "finished", 0, _read_cost(job))
            log(f"[{k}/{len(jobs)}] {job.name}: finished before, skipped")
        else:
            todo.append(job)
    STOPPING.clear()
    _SIGNUM[0] = 0
    with deferred_stop(on_signal=forward_signal) as stop:
        settled = shared_bed(todo, scene, overrides, out, runner, log)   # refuses a bed of another scene first
        write_index(out, jobs, outcomes)
        with ThreadPoolExecutor(max_workers=max(1, n_jobs)) as pool:
            futures = {pool.submit(_execute, job, scene, overrides, runner, out / LOGS, settled): job for job in todo}
            try:
                for fut in as_completed(futures):
                    if stop.requested():        # no new run starts; those running were signalled
                        for other in futures:
                            other.cancel()
                    if fut.cancelled():
                        continue
                    outcome, wall = fut.result()
                    if outcome is None:         # not started: the sweep had been signalled
                        continue
                    outcomes[outcome.job.name] = outcome
                    note = ("" if outcome.status == "finished"
                            else f" (exit {outcome.code}), see {LOGS}/{outcome.job.name}.log")
                    log(f"{outcome.job.name}: {outcome.status} in {wall:.1f} s{note}")
                    write_index(out, jobs, outcomes)
            except BaseException:
                for fut in futures:
                    fut.cancel()
                forward_signal(signal.SIGTERM)
                write_index(out, jobs, outcomes)
                raise
        if stop.requested():
            write_index(out, jobs, outcomes)
            raise Interrupted(stop.requested(), f"the runs in progress were stopped at their checkpoints; the "
                              f"same command resumes the sweep ({out / INDEX})")
    ordered = [outcomes[j.name] for j in jobs]
    combine(out, ordered)
    return ordered


# ---- outputs -------------------------------------------------------------------------------------

def _index_columns(jobs):
    C = tables.Column
    keys = [k for k, _ in jobs[0].settings] if jobs else []
    return ([C("name", "run"), C("model", "model")] + [C(k, k) for k in keys]
            + [C("status", "status"), C("code", "exit code"), C("wall_s", "wall time", "s"),
               C("wall_s_per_simulated_s", "wall time per simulated second", "s/s"), C("cells", "cells"),
               C("particles", "particles"), C("folder", "folder"), C("log", "log")])


def write_index(out, jobs, outcomes):
    """sweep.csv (atomically): one row per job, in plan order."""
    rows = []
    for job in jobs:
        o = outcomes[job.name]
        rows.append({"name": job.name, "model": job.model, **dict(job.settings), "status": o.status, "code": o.code,
                     **{k: o.cost.get(k) for k in ("wall_s", "wall_s_per_simulated_s", "cells", "particles")},
                     "folder": job.out.name, "log": f"{LOGS}/{job.name}.log"})
    atomic.write_text(pathlib.Path(out) / INDEX, tables.to_csv(_index_columns(jobs), rows))


def key_unit(key: str) -> str:
    """Unit of a scene key 'section.key' from the scene schema ('-' when dimensionless or unknown)."""
    section, _, name = key.partition(".")
    for k, _, unit, *_ in describe(SECTIONS[section]) if section in SECTIONS else ():
        if k == name:
            return unit
    return "-"


def _per_run(values, units, long_name):
    return xr.Variable(("run",), np.asarray(values), {"units": units, "long_name": long_name})


def combine(out, outcomes):
    """sweep.nc: the finished runs' results along a `run` dimension (outer join on z, x and time)."""
    done = [o for o in outcomes if o.status == "finished"]
    if not done:
        return None
    dss = [read_result(o.job.out / runs.RESULT) for o in done]
    combined = xr.concat(dss, dim="run", join="outer", combine_attrs="drop", data_vars="all", coords="minimal")
    combined = combined.assign_coords(run=("run", [o.job.name for o in done]))
    combined["model"] = _per_run([o.job.model for o in done], "-", "model of the run")
    for key in [k for k, _ in done[0].job.settings]:
        vals = [dict(o.job.settings)[key] for o in done]
        try:
            vals = [float(v) for v in vals]
        except ValueError:
            pass
        combined[key.replace(".", "_")] = _per_run(vals, key_unit(key), f"scene key {key}")
    for key, units in (("wall_s", "s"), ("wall_s_per_simulated_s", "s/s"), ("cells", "-"), ("particles", "-")):
        vals = [o.cost.get(key) for o in done]
        combined[key] = _per_run([np.nan if v is None else float(v) for v in vals], units, f"run.json {key}")
    combined["scene"] = _per_run([ds.attrs["scene"] for ds in dss], "-", "resolved scene (TOML)")
    for name, ds in zip(("time", "x", "z"), (dss[0],) * 3):
        combined[name].attrs.update(ds[name].attrs)
    for name in combined.data_vars:
        if name in dss[0]:
            combined[name].attrs.update(dss[0][name].attrs)
    combined.attrs.update({"title": "spoutbed sweep", "scene_name": dss[0].attrs["scene_name"],
                           "runs": ", ".join(o.job.name for o in done), "code_version": dss[0].attrs["code_version"]})
    path = pathlib.Path(out) / COMBINED
    with atomic.atomic_path(path) as tmp:
        write_netcdf(combined, tmp)
    return path
