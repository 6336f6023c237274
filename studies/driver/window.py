"""What both engines' runs check before anything is built: the averaging window, and the scene
fingerprint that lets a checkpoint resume only the run that wrote it."""
import hashlib
import json

from ..errors import SceneError


def check_window(scene):
    """SceneError unless the averaging window [average_start, average_end] holds simulated time."""
    n = scene.numerics
    if not n.average_start < scene.average_end <= n.end_time:
        raise SceneError("numerics.average_start", f"must lie below the end of the averaging window "
                         f"({scene.average_end:g} s, numerics.end_time {n.end_time:g} s) so that the run has "
                         f"fields to average", n.average_start)


WINDOW_TOL = 1e-9
"""Relative tolerance (of numerics.end_time) on the ends of the averaging window and the output times."""


RESUMABLE = {"scene": ("title", "source"), "numerics": ("end_time", "average_end", "cfl"),
             "outputs": ("snapshot_interval", "checkpoint_interval", "particles_vtk", "fields_xdmf")}
"""Scene keys that may change between a run and its --resume (the rest must match the checkpoint)."""


def fingerprint(scene) -> str:
    """Hash of the resolved scene without the RESUMABLE keys: a checkpoint resumes only the same run."""
    from ..scene.scene_text import resolved_table
    table = resolved_table(scene)
    for section, keys in RESUMABLE.items():
        for k in keys:
            table.get(section, {}).pop(k, None)
    return hashlib.sha256(json.dumps(table, sort_keys=True, default=str).encode()).hexdigest()[:16]
