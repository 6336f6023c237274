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
    """Hash of the scene's keys that are away from their defaults, without the RESUMABLE keys: a
    checkpoint resumes only the same run, and a key added to spoutbed after the checkpoint was
    written does not change it while the run leaves that key at its default. The effects chosen
    count whatever their parameters (an effect at its defaults is still on)."""
    from ..scene.scene import SECTIONS
    from ..scene.schema import describe
    table = _resolved_without(scene)
    for name, cls in SECTIONS.items():
        values = table.get(name, {})
        for key, _, _, default, *_ in describe(cls):
            if default != "required" and key in values and values[key] == default:
                del values[key]
    for name, chosen in scene.effects.items():
        values = table["effects"][name]
        for p in chosen.effect.params:
            if p.name in values and values[p.name] == p.default:
                del values[p.name]
    return _hash(table)


def legacy_fingerprint(scene) -> str:
    """The fingerprint of checkpoints written before 2026-12-24: every key, defaults included (a
    key added to spoutbed since such a checkpoint was written makes it another scene's)."""
    return _hash(_resolved_without(scene))


def fingerprints(scene) -> tuple:
    """The fingerprints a checkpoint of this scene may carry: fingerprint(), then legacy_fingerprint()."""
    return fingerprint(scene), legacy_fingerprint(scene)


def _resolved_without(scene) -> dict:
    """The resolved scene table (every default filled in) without the RESUMABLE keys."""
    from ..scene.scene_text import resolved_table
    table = resolved_table(scene)
    for section, keys in RESUMABLE.items():
        for k in keys:
            table.get(section, {}).pop(k, None)
    return table


def _hash(table) -> str:
    return hashlib.sha256(json.dumps(table, sort_keys=True, default=str).encode()).hexdigest()[:16]
