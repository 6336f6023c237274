"""Whether runs may be compared with each other and with the data, as flags for `spoutbed compare`.

`compare` refuses runs of different geometries (studies.report.compare.check_geometry); what it can still
compute but a reader must be told of is flagged, one list of short texts per run (the ``flags``
column of table.csv, and one warning line):

- the bed: particles.count (given, or the count of the static bed height), particles.diameter,
  particles.density and the static bed height H0 (studies.outputs.runs.bed_height) differ between the runs;
- the averaging window: numerics.average_start or the window's end (the result's
  ``averaging_window_s``) differ between the runs;
- the data: the run's bed is not the bed the data were measured in (the shipped scene of the data
  set's case: ``yue2020`` -> yue2020-rect, ``seed-reported`` -> the run's own scene name when the
  data report an experiment for it; a user's CSV names no bed and is not checked);
- a window shorter than MIN_WINDOW_S when data are given;
- a spout that does not stand over the orifice: its centre at half the bed height
  (studies.analysis.profiles.spout_centre) farther from the axis than the orifice is wide, so the
  profiles on the axis (those measured, and the spout maximum and fountain read from them) miss it.

Values are equal to 1e-9 relative (what a TOML round trip keeps).
"""
from __future__ import annotations

import math

import numpy as np

from . import experiment
from ..outputs import runs
from ..errors import SceneError

MIN_WINDOW_S = 0.5
"""Shortest averaging window (s of simulated time) compared with measurements without a flag. The
measured profiles and numbers are time averages over seconds (seed 001 averages from 1 s to 2 s),
and the spouts of the reference runs wander on times of 0.1-0.4 s (docs/runs/zhao2008-slot-tfm:
batches of 0.1 s correlated at 0.66; docs/runs/zhao2008-slot-dem: batches of 0.4 s), so a shorter
average holds a few independent samples of the flow at best."""

BED_KEYS = ("particles.count", "particles.diameter", "particles.density", "bed height H0")


def _same(a, b) -> bool:
    return math.isclose(a, b, rel_tol=1e-9) if isinstance(a, float) or isinstance(b, float) else a == b


def bed_of_scene(scene) -> dict:
    """{BED_KEYS entry: value} of a scene: the particle count, diameter (m), density (kg/m3) and
    static bed height H0 (m)."""
    from ..runs.dem_bed import particle_count
    from ..scene.derived import bed_height_for
    p = scene.particles
    h0 = p.bed_height if p.bed_height is not None else bed_height_for(scene, p.count, p.static_fraction)
    return dict(zip(BED_KEYS, (particle_count(scene), float(p.diameter), float(p.density), float(h0))))


def window_of_run(run) -> tuple:
    """(start, end) of the run's averaging window in s."""
    start, end = (float(v) for v in run.ds.attrs["averaging_window_s"])
    return start, end


def data_bed(data, scene_name):
    """(scene name, bed_of_scene) of the shipped scene the data set was measured in for a run of
    ``scene_name``, or None when the data name no bed (a user's CSV) or that scene is not shipped."""
    from ..scene.scene import load_scene, shipped_scenes
    case = data.case
    if case is None and any(experiment.experimental_reference(data, scene_name, q) is not None
                            for q in ("fountain_height", "max_velocity")):
        case = scene_name
    if case is None or case not in shipped_scenes():
        return None
    try:
        return case, bed_of_scene(load_scene(case))
    except SceneError:
        return None


def _fmt(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def differing(values, name) -> list:
    """One flag per run for a quantity ``name`` whose ``values`` (one per run) are not all equal:
    'NAME = v (the runs have v1, v2)'; [] per run when they agree."""
    distinct = []
    for v in values:
        if not any(_same(v, d) for d in distinct):
            distinct.append(v)
    if len(distinct) < 2:
        return [[] for _ in values]
    have = ", ".join(_fmt(d) for d in distinct)
    return [[f"{name} = {_fmt(v)} (the runs have {have})"] for v in values]


def against_data(bed, data, scene_name) -> list:
    """Flags of one run's bed against the bed of each data set."""
    out = []
    for d in data:
        ref = data_bed(d, scene_name)
        if ref is None:
            continue
        case, want = ref
        off = [f"{k} {_fmt(bed[k])} against {_fmt(want[k])}" for k in BED_KEYS if not _same(bed[k], want[k])]
        if off:
            out.append(f"bed differs from the bed of data {d.name} (scene {case}): " + ", ".join(off))
    return out


def short_window(window, data) -> list:
    """A flag when data are given and the window is shorter than MIN_WINDOW_S."""
    length = window[1] - window[0]
    if data and length < MIN_WINDOW_S:
        return [f"averaging window {length:.3g} s, shorter than the {MIN_WINDOW_S:g} s a comparison with "
                "time-averaged measurements needs"]
    return []


def off_axis(run, scene) -> list:
    """A flag when the spout's centre at H0/2 lies farther from the axis than geometry.inlet_width
    (``scene``: the one the run was made with)."""
    from . import profiles
    x_c, z = profiles.spout_centre_mid_bed(run.ds)
    width = getattr(scene.geometry, "inlet_width", None)
    if width is None or not np.isfinite(x_c) or abs(x_c) <= width:
        return []
    return [f"spout off the axis: centre x = {x_c * 1e3:+.1f} mm at z = {z * 1e3:.0f} mm, beyond the "
            f"{width * 1e3:g} mm orifice width (axis profiles miss it)"]


def flags(loaded, data) -> list:
    """One list of flag texts per run (empty when the run is comparable)."""
    from ..scene.scene import scene_from_table
    scenes = [scene_from_table(r.table) for r in loaded]
    beds = [bed_of_scene(sc) for sc in scenes]
    windows = [window_of_run(r) for r in loaded]
    out = [[] for _ in loaded]
    columns = [[b[k] for b in beds] for k in BED_KEYS]
    columns += [[w[0] for w in windows], [w[1] for w in windows]]
    names = [*BED_KEYS, "numerics.average_start", "end of the averaging window"]
    for name, values in zip(names, columns):
        for run_flags, extra in zip(out, differing(values, name)):
            run_flags += extra
    for k, run in enumerate(loaded):
        out[k] += (against_data(beds[k], data, run.ds.attrs["scene_name"]) + short_window(windows[k], data)
                   + off_axis(run, scenes[k]))
    return out


def warning(labels, run_flags) -> str | None:
    """The one warning line of `compare` for the flagged runs, or None when there are none."""
    parts = [f"{lab}: " + "; ".join(f) for lab, f in zip(labels, run_flags) if f]
    if not parts:
        return None
    return "runs that are not comparable as they stand (flags column of table.csv): " + " | ".join(parts)
