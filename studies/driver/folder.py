"""One folder, one run: the lock on ``--out`` and what a folder may already hold.

A run (and settle, sweep, compare) takes an exclusive lock on DIR/.lock (fcntl.flock: the kernel releases it when the process
ends, however it ends, so a lock is never stale; the file holds the pid for the message). A folder
holding a checkpoint or a result is refused without ``--resume``; with it, a checkpoint resumes only
the run that wrote it (same model, same scene fingerprint: studies.driver.window), and a finished
run is kept and reported. Temporary files of an atomic write that a killed process left behind
(``.NAME-XXXX.tmp``, meshes.atomic) are removed once the lock is held.
"""
from __future__ import annotations

import contextlib
import fcntl
import math
import os
import pathlib

from ..errors import SceneError
from .window import RESUMABLE, WINDOW_TOL, fingerprints

CHECKPOINT, RESULT, COST, LOCK = "checkpoint.npz", "result.nc", "run.json", ".lock"


@contextlib.contextmanager
def locked(out: pathlib.Path):
    """Hold the exclusive lock of folder ``out`` (created if missing); SceneError on --out when
    another process holds it."""
    path = out / LOCK
    created = not out.exists()
    while True:
        try:
            out.mkdir(parents=True, exist_ok=True)
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise SceneError("--out", f"must be a folder this user can write ({exc.strerror})", str(out)) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(fd, 32).decode(errors="replace").strip() or "unknown"
            os.close(fd)
            raise SceneError("--out", f"is in use by another spoutbed process (pid {holder}); wait for it "
                             "or choose another folder", str(out)) from None
        try:
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same = False
        if same:      # not a file its previous holder removed while we opened it
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.write(fd, str(os.getpid()).encode())
        yield
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)
        os.close(fd)
        if created:      # a folder made only for the lock goes again when nothing was written into it
            with contextlib.suppress(OSError):
                out.rmdir()


def remove_stale_temporaries(out: pathlib.Path) -> int:
    """Remove the ``.NAME-XXXX.tmp`` files of interrupted atomic writes under ``out``; their count."""
    stale = [p for p in out.rglob(".*.tmp") if p.is_file()]
    for p in stale:
        p.unlink(missing_ok=True)
    return len(stale)


def finished_line(label, scene_name, out, t, record):
    """The report of a folder whose run is already finished at ``t``."""
    per_s = record.get("total_wall_s_per_simulated_s") or record.get("wall_s_per_simulated_s")
    return (f"{label} {scene_name}: already finished at t = {t:g} s in {out}"
            + (f" ({per_s:.4g} s per simulated s)" if per_s else "")
            + "; result.nc kept as it is (raise numerics.end_time to continue it)")


def check_resumable(adapter, scene, path, run):
    """SceneError unless the run arrays ``run`` of checkpoint ``path`` are of this model and scene,
    with an averaging end the averages so far allow."""
    model = str(run.get("model", ""))
    if model != adapter.model:
        raise SceneError("--resume", f"{path} is a checkpoint of the {model or 'unknown'} model, not of "
                         f"{adapter.model}; choose another --out")
    if str(run.get("fingerprint", "")) not in fingerprints(scene):
        raise SceneError("--resume", f"{path} is a checkpoint of another scene or mesh (only "
                         + ", ".join(f"{s}.{k}" for s, ks in RESUMABLE.items() for k in ks)
                         + " may change on --resume); choose another --out")
    t, average_end = float(run["t"]), float(run.get("average_end", math.nan))
    # the averages have passed the smaller end (to WINDOW_TOL: the clock is summed step by step)
    reached = t > min(average_end, scene.average_end) + WINDOW_TOL * scene.numerics.end_time
    if average_end != scene.average_end and reached:
        raise SceneError("numerics.average_end", f"differs from the checkpointed run's ({average_end:g} s), "
                         f"whose averages already reach t = {t:g} s", scene.average_end)


def read_checkpoint(adapter, path):
    """The run arrays of checkpoint ``path``; SceneError when it cannot be read."""
    try:
        run = adapter.peek(path)
        float(run["t"])
    except Exception as exc:   # a truncated zip, another format, a missing key: all the same to the user
        model = checkpoint_model(path)
        if model and model != adapter.model:      # the other model's checkpoints are laid out otherwise
            raise SceneError("--resume", f"{path} is a checkpoint of the {model} model, not of {adapter.model}; "
                             "choose another --out") from None
        raise SceneError("--resume", f"{path} is not a readable spoutbed checkpoint ({type(exc).__name__}: "
                         f"{exc}); remove it to start again") from None
    return run


def checkpoint_model(path) -> str:
    """The model a checkpoint names, whichever model's layout it has ('' when it names none):
    ``run.model`` (the TFM's and the driver's) or ``e_run.model`` (dem.checkpoint's extra arrays)."""
    import numpy as np
    try:
        with np.load(path) as data:
            for key in ("run.model", "e_run.model"):
                if key in data.files:
                    return str(data[key])
    except Exception:
        pass
    return ""
