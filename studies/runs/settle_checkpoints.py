"""A settling's folder and checkpoints (`spoutbed settle`, and the bed `run --model dem` settles
into DIR/settle): which folder may be settled into, when a checkpoint is written, what it holds and
which settling it may continue.

- A folder holding a settled bed (settled.npz and settle.json) or a settling checkpoint
  (checkpoint.npz) is refused without ``--resume``; with it, a finished bed of the same bed keys
  and seed is kept and reported, a checkpoint continues only the settling it was written by.
- DIR/checkpoint.npz (dem.checkpoint, written atomically) each time simulated time passes a
  multiple of ``outputs.checkpoint_interval`` (studies.driver.loop.next_multiple, as a run's), and on
  SIGINT/SIGTERM after the steps in progress (studies.driver.signals, as a run's): one line naming
  the checkpoint, exit 130/143. Besides the particles and their contact history it holds
  ``run.model`` = "settle", the fingerprint of the scene's bed keys (studies.runs.bed_keys), the
  insertion seed and the wall time spent so far (settle.json gives the whole settling's).
"""
import json
import math
import time

import numpy as np

from dem.checkpoint import load_extra, save_checkpoint

from ..driver.folder import CHECKPOINT, checkpoint_model
from ..driver.loop import next_multiple
from ..driver.signals import Interrupted
from ..driver.window import WINDOW_TOL
from ..errors import SceneError
from .bed_keys import bed_fingerprint

SETTLE_MODEL = "settle"            # run.model of a settling checkpoint
BED, REPORT = "settled.npz", "settle.json"


def kept_report(scene, out, seed, resume):
    """settle.json's record of a finished bed in ``out`` to keep (``resume``), or None when the
    settling is to run (from out/checkpoint.npz when ``resume`` and it is there); SceneError for a
    folder it may not use."""
    ckpt, bed, report = out / CHECKPOINT, out / BED, out / REPORT
    finished = bed.exists() and report.exists()
    if not resume:
        if bed.exists() or ckpt.exists():
            raise SceneError("--out", f"already holds a settled bed ({BED}) or a settling checkpoint ({CHECKPOINT}); "
                             "pass --resume to keep or continue it, or choose another folder", str(out))
        return None
    if finished:
        try:
            record = json.loads(report.read_text())
        except (OSError, ValueError) as exc:
            raise SceneError("--resume", f"{report} is not readable ({exc}); remove the folder to settle again") from None
        _check_same_bed(scene, report, record.get("bed_fingerprint"), record.get("seed"), seed)
        return record
    if ckpt.exists():
        check_resumable(scene, ckpt, seed)
    return None


def check_resumable(scene, path, seed):
    """SceneError unless checkpoint ``path`` is a settling's of this scene's bed keys and seed."""
    model = checkpoint_model(path)
    if model and model != SETTLE_MODEL:
        raise SceneError("--resume", f"{path} is a checkpoint of a {model} run, not of a settling; choose another --out")
    try:
        extra = load_extra(path)
    except Exception as exc:      # a truncated zip, another format: all the same to the user
        raise SceneError("--resume", f"{path} is not a readable settling checkpoint ({type(exc).__name__}: {exc}); "
                         "remove it to start again") from None
    if str(extra.get("run.model", "")) != SETTLE_MODEL:
        raise SceneError("--resume", f"{path} is not a settling checkpoint of this version (it names no bed); "
                         "remove it to start again")
    _check_same_bed(scene, path, str(extra["bed_fingerprint"]), int(extra["seed"]), seed)


def _check_same_bed(scene, path, fingerprint, stored_seed, seed):
    if fingerprint != bed_fingerprint(scene):
        raise SceneError("--resume", f"{path} is of another bed (a geometry, particles, walls, effects key or "
                         "numerics.dt_dem differs); choose another --out")
    if stored_seed != seed:
        raise SceneError("--seed", f"differs from the seed the bed in {path.parent} was inserted with ({stored_seed}); "
                         "give that seed or choose another --out", seed)


class Checkpoints:
    """The settling's checkpoints, called between its steps (dem.settle ``between``): one each time
    simulated time passes a multiple of the interval, one on SIGINT/SIGTERM (``stop`` of
    studies.driver.signals.deferred_stop), then Interrupted (one line, exit 130/143)."""

    def __init__(self, scene, path, sim, seed, stop, wall_before=0.0, t0=None, before_line=None):
        self.path, self.stop, self.before_line = path, stop, before_line
        self.interval = scene.outputs.checkpoint_interval
        self.next = next_multiple(sim.time, self.interval)
        self.fingerprint, self.seed = bed_fingerprint(scene), seed
        self.extra = {"run.model": np.asarray(SETTLE_MODEL), "bed_fingerprint": np.asarray(self.fingerprint),
                      "seed": np.int64(seed)}
        self.wall_before, self.t0 = wall_before, time.perf_counter() if t0 is None else t0
        self.saved_step = sim.step_count if sim.step_count > 0 else None   # a resumed settling's checkpoint

    def wall_s(self):
        """Wall time of the whole settling so far (s), across resumes."""
        return self.wall_before + time.perf_counter() - self.t0

    def save(self, sim):
        save_checkpoint(self.path, sim, {**self.extra, "wall_s": np.float64(self.wall_s())})
        self.saved_step = sim.step_count

    def kept(self) -> str:
        """What a failed settling leaves: the last checkpoint, or none."""
        if self.saved_step is None:
            return "no settling checkpoint was written"
        return f"the last settling checkpoint ({self.path}, step {self.saved_step}) is kept"

    def __call__(self, sim):
        if sim.time >= self.next - WINDOW_TOL * self.interval:
            self.save(sim)
            self.next = next_multiple(sim.time, self.interval)
        self.stop_if_signalled(sim)

    def stop_if_signalled(self, sim):
        signum = self.stop.requested()
        if signum:
            if self.before_line is not None:
                self.before_line(sim)
            self.save(sim)
            raise Interrupted(signum, f"settling checkpoint at step {sim.step_count} (t = {sim.time:.6g} s) in "
                              f"{self.path}; --resume continues it")


def wall_before(path) -> float:
    """Wall time (s) the settling of checkpoint ``path`` had taken when it was written."""
    return float(load_extra(path).get("wall_s", math.nan))
