"""`spoutbed compare RUN_DIR... [--data NAME|FILE.csv]... [--at z/W=0.2]... --out DIR`.

Runs of one bed (TFM and CFD-DEM, any meshes) against each other and against measurements:

| output | what | like |
|---|---|---|
| axial.png | v_z and alpha_s on the spout axis, all runs, measured symbols | seed 002 Fig. 2 |
| axial-by-model.png | v_z on the axis, one panel per model | seed 001 Fig. 9 |
| radial-vz.png | v_z across the bed, one panel per height | seed 002 Fig. 3 |
| radial-vz-by-model.png | v_z across the bed, one panel per model, a line per height | seed 001 Fig. 10 |
| radial-speed.png | \\|v\\| across the bed at measured heights (speeds measured, yue2020) | Yue et al. 2020 |
| mesh.png | alpha_s and v_z on the axis for each mesh ratio, per model (when meshes differ) | seed 001 Fig. 6 |
| granular-temperature.png | Theta on the axis (runs that carry it) | seed 001 Fig. 13 |
| front-back-walls.png | the front and back walls' shear on the solids, on the axis and at H0/2 | - |
| cost-error.png | each error against wall time per simulated second, one panel each, Pareto fronts | - |
| table.csv, table.md | model, mesh ratio, cells, particles, wall time per simulated second, | seed 001 |
| | errors, fountain height, maximum velocity, each with its standard error | section 4 |
| differences.csv, .md | every pair of runs: difference of fountain height, maximum velocity and mean | - |
| | NRMSE, its standard error, and whether it exceeds 2 standard errors | |
| gci.csv, gci.md | observed order, Richardson extrapolation, GCI of fountain height and | Celik et al. |
| | maximum velocity (models with three or more meshes) | 2008 |
| index.json | the figures and tables with captions, the runs, the data and the command | for `spoutbed report` |

Uncertainty: every number of the tables carries the standard error of the delete-one-batch
jackknife over the run's batches (studies.analysis.result_jackknife); profiles are drawn with bands of two
standard errors (the fields' own NAME_standard_error); the GCI table says whether the differences
between meshes stand out of that noise.

Refusals (SceneError, exit 2, nothing written): a folder without a readable result.nc, runs of
different geometries, a dataset measured in another bed, a height outside the averaging grid.
Flags (the ``flags`` column of table.csv and one warning line, studies.analysis.comparability): runs whose
beds or averaging windows differ, a bed other than the data's, a window too short for measurements,
a spout whose centre stands off the axis (then the axis profiles miss it).
Measured points outside a run's profile are counted (``points used`` columns, one warning line) and
an error is left out when too few remain (metrics.enough_points).
Every output is rendered in memory first and then written file by file through a temporary name.
"""
import json
import math
import pathlib

import numpy as np

from ..outputs import atomic, runs, tables
from ..analysis import comparability, experiment, metrics, profiles
from . import figures
from ..citations import cite
from ..errors import SceneError
from ..analysis.result_jackknife import batch_count, derived_with_error
from .figures import Panel, Series

DEFAULT_HEIGHTS = [("z/W", 0.2), ("z/W", 0.3), ("z/W", 0.4), ("z/W", 0.6)]  # seed 002 Fig. 3
QUANTITY_FIELD = {"v_z": "solids_velocity_z", "alpha_s": "solids_fraction"}
LABELS = {"v_z": "v_z [m/s]", "speed": "|v| [m/s]", "alpha_s": "alpha_s [-]"}
MODEL_NAMES = {"tfm": "TFM", "dem": "CFD-DEM", "openfoam-tfm": "OpenFOAM TFM"}


# ---- inputs --------------------------------------------------------------------------------------

def expand(dirs):
    """Run folders; a folder without result.nc whose subfolders are finished runs (a sweep's --out)
    stands for those subfolders."""
    out = []
    for d in map(pathlib.Path, dirs):
        inner = sorted(p for p in d.iterdir() if runs.is_finished(p)) if d.is_dir() else []
        out += inner if not (d / runs.RESULT).exists() and inner else [d]
    return out


def check_geometry(loaded):
    """All runs must share the [geometry] of their scenes (floats to 1e-9 relative)."""
    ref = loaded[0]
    g0 = ref.table["geometry"]
    for run in loaded[1:]:
        g = run.table["geometry"]
        for key in sorted(set(g0) | set(g)):
            a, b = g0.get(key), g.get(key)
            same = (math.isclose(a, b, rel_tol=1e-9) if isinstance(a, (int, float)) and isinstance(b, (int, float))
                    else a == b)
            if not same:
                raise SceneError(f"geometry.{key}", f"runs to compare must share one geometry: {ref.path} has "
                                 f"{a!r}, {run.path} has {b!r}")


def check_data(data, loaded):
    """A dataset measured in a bed of another width cannot be compared with these runs."""
    width = runs.column_width(loaded[0].ds)
    for d in data:
        if d.width is not None and not math.isclose(d.width, width, rel_tol=0.01):
            raise SceneError("--data", f"{d.name} was measured in a column {d.width:g} m wide; the runs' column "
                             f"is {width:g} m wide", d.name)


def radial_heights(data, at, ds):
    """Heights (kind, value) for radial profiles: --at, then those of the measured radial profiles,
    without repeats; seed 002's z/W = 0.2, 0.3, 0.4, 0.6 when there are none. Each must lie on the grid."""
    hs = [profiles.parse_height(a) for a in at] + [p.at for d in data for p in d.profiles if p.axis == "x"]
    hs = hs or DEFAULT_HEIGHTS
    out, seen = [], set()
    for h in hs:
        z = round(profiles.height_z(ds, h), 9)
        if z not in seen:
            profiles.at_height(ds, "solids_velocity_z", z)   # refuses heights off the grid
            seen.add(z)
            out.append(h)
    return out


# ---- errors of one run ---------------------------------------------------------------------------

def model_profile(ds, prof):
    """(coordinate in m, values) of the model quantity matching the measured profile `prof`."""
    field = profiles.speed(ds) if prof.quantity == "speed" else ds[QUANTITY_FIELD[prof.quantity]]
    if prof.axis == "z":
        p = profiles.on_axis(ds, field)
        return p["z"].values, p.values
    try:
        p = profiles.at_height(ds, field, profiles.height_z(ds, prof.at))
    except SceneError as exc:
        raise SceneError(f"--data {prof.name}", exc.rule, exc.got) from None
    return p["x"].values, p.values


def profile_errors(ds, prof) -> dict:
    """RMSE (units of the profile), NRMSE by the measured range (-) and peak error (-) of one profile,
    and the number of measured points they use ("points": those inside the run's profile, not above
    its solids nor beyond its outermost cell centre); the errors are NaN when these points are too
    few (metrics.enough_points: fewer than metrics.MIN_POINTS or than metrics.MIN_FRACTION of the
    points given)."""
    xm, ym = model_profile(ds, prof)
    used = metrics.points_used(xm, ym, prof.coord, prof.values)
    if not metrics.enough_points(used, prof.coord.size):
        return {"rmse": math.nan, "nrmse": math.nan, "peak": math.nan, "points": used}
    return {"rmse": metrics.rmse(xm, ym, prof.coord, prof.values),
            "nrmse": metrics.nrmse(xm, ym, prof.coord, prof.values, "range"),
            "peak": metrics.peak_error(metrics.model_on_points(xm, ym, prof.coord), prof.values), "points": used}


def characteristics(ds, data) -> dict:
    """The run's characteristic numbers and errors against ``data``, from its averaged fields only
    (so that studies.analysis.result_jackknife can evaluate them on every delete-one-batch view)."""
    fh = profiles.fountain_height(ds)
    vmax, zmax = profiles.max_spout_velocity(ds)
    centre = profiles.spout_centre_mid_bed(ds)[0]
    width, z_width = profiles.spout_width_mid_bed(ds, centre=centre)
    row = {"fountain_height": fh, "max_velocity": vmax, "z_max_velocity": zmax, "spout_width": width,
           "z_spout_width": z_width, "spout_centre": centre}
    nrmses = []
    for d in data:
        for prof in d.profiles:
            e = profile_errors(ds, prof)
            row[f"rmse:{prof.name}"], row[f"nrmse:{prof.name}"] = e["rmse"], e["nrmse"]
            row[f"peak:{prof.name}"], row[f"points:{prof.name}"] = e["peak"], e["points"]
            nrmses.append(e["nrmse"])
        for key, value in (("fountain_height", fh), ("max_velocity", vmax)):
            ref = experiment.experimental_reference(d, ds.attrs["scene_name"], key)
            if ref is not None:
                row[f"{key}_error"] = metrics.relative_error(value, ref.value)
    finite = [v for v in nrmses if np.isfinite(v)]
    row["nrmse_mean"] = float(np.mean(finite)) if finite else math.nan
    return row


def summary(run, data) -> dict:
    """One table row: cost, characteristic numbers and errors of `run` against `data`, each number
    with its standard error (KEY_se: the delete-one-batch jackknife, studies.analysis.result_jackknife)."""
    ds = run.ds
    values, errors = derived_with_error(ds, lambda view: characteristics(view, data))
    row = {"run": str(run.path), "model": run.model, "mesh_ratio": runs.mesh_ratio(ds),
           "cells": run.cost.get("cells"), "particles": run.cost.get("particles") if run.model == "dem" else None,
           "wall_per_sim": run.cost.get("total_wall_s_per_simulated_s") or run.cost.get("wall_s_per_simulated_s"),
           "batches": batch_count(ds), "batch_lag1": ds.attrs.get("batch_lag1_pressure_drop", math.nan),
           **values, **{k + "_se": v for k, v in errors.items()}}
    for d in data:
        for key in ("fountain_height", "max_velocity"):
            ref = experiment.experimental_reference(d, ds.attrs["scene_name"], key)
            if ref is not None:
                row[f"{key}_measured"] = ref.value
    row["spout_width_mcnab"] = mcnab_spout_width(runs.scene_table(ds))
    return row


def mcnab_spout_width(table) -> float:
    """McNab's (1972) spout diameter for a round bed (coupling.closures.fluidisation), from the scene:
    G = rho_g u_in (D_i/D_c)^2, the gas's superficial mass flux over the column, and the bulk density
    rho_s particles.static_fraction; NaN for a slot (the correlation is for round beds)."""
    from coupling.closures.fluidisation import mcnab_spout_diameter
    from ..scene.scene import scene_from_table
    scene = scene_from_table(table)
    g, p = scene.geometry, scene.particles
    if g.family != "conical":
        return math.nan
    flux = scene.gas.density * scene.operating.inlet_velocity * (g.inlet_diameter / g.column_diameter) ** 2
    return mcnab_spout_diameter(flux, g.column_diameter, p.density * p.static_fraction)


SIGNIFICANCE = 2.0
"""Two runs differ in a quantity when |a - b| > SIGNIFICANCE sqrt(se_a^2 + se_b^2) (about 95 %)."""

DIFFERENCE_KEYS = (("fountain_height", "fountain height", "m"), ("max_velocity", "maximum spout velocity", "m/s"),
                   ("spout_width", "spout width at half the bed height", "m"), ("nrmse_mean", "mean NRMSE", "-"))


def verdict(a, se_a, b, se_b) -> str:
    """'differ', 'no difference' (inside SIGNIFICANCE combined standard errors) or 'no error' when
    either run has none (too few batches)."""
    if not (np.isfinite(a) and np.isfinite(b)):
        return "-"
    sigma = math.hypot(se_a, se_b)
    if not np.isfinite(sigma):
        return "no error"
    return "differ" if abs(a - b) > SIGNIFICANCE * sigma else "no difference"


def difference_rows(labels, rows):
    """Every pair of runs, for each of DIFFERENCE_KEYS: the difference, its standard error and the verdict."""
    out = []
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            a, b = rows[i], rows[j]
            for key, name, unit in DIFFERENCE_KEYS:
                va, vb = a.get(key, math.nan), b.get(key, math.nan)
                sa, sb = a.get(key + "_se", math.nan), b.get(key + "_se", math.nan)
                if not (np.isfinite(va) or np.isfinite(vb)):
                    continue
                out.append({"run_a": labels[i], "run_b": labels[j], "quantity": name, "unit": unit,
                            "a": va, "b": vb, "difference": vb - va, "difference_se": math.hypot(sa, sb),
                            "verdict": verdict(va, sa, vb, sb)})
    return out


DIFFERENCE_COLUMNS = [tables.Column("run_a", "run A"), tables.Column("run_b", "run B"),
                      tables.Column("quantity", "quantity"), tables.Column("unit", "unit"),
                      tables.Column("a", "A", "see unit", ".4g"), tables.Column("b", "B", "see unit", ".4g"),
                      tables.Column("difference", "B - A", "see unit", "+.3g"),
                      tables.Column("difference_se", "standard error of B - A", "see unit", ".2g"),
                      tables.Column("verdict", f"|B - A| > {SIGNIFICANCE:g} standard errors?")]


ERROR_MEASURES = (("nrmse_mean", "mean NRMSE of the measured profiles [-]"),
                  ("fountain_height_error", "|fountain height error| [-]"),
                  ("max_velocity_error", "|maximum spout velocity error| [-]"))


def error_measures(rows):
    """(key, axis label) of each error the cost figure plots, in ERROR_MEASURES order, keeping those
    some run has: the mean NRMSE over the measured profiles and the magnitudes of the fountain-height
    and maximum-velocity errors (relative to the measured values)."""
    return [(k, lab) for k, lab in ERROR_MEASURES if any(np.isfinite(r.get(k, math.nan)) for r in rows)]


def pareto_front(costs, errors):
    """Indices of the runs no other run beats on both cost and error, cheapest first: sorted by cost,
    a run is on the front when its error is below every cheaper run's. NaNs are left out."""
    order = sorted((c, e, i) for i, (c, e) in enumerate(zip(costs, errors)) if np.isfinite(c) and np.isfinite(e))
    front, best = [], math.inf
    for c, e, i in order:
        if e < best:
            front.append(i)
            best = e
    return front


# ---- tables --------------------------------------------------------------------------------------

def table_columns(data):
    C = tables.Column
    cols = [C("model", "model"), C("mesh_ratio", "mesh ratio d_m/d_p", "-", "g"), C("cells", "cells"),
            C("particles", "particles"), C("wall_per_sim", "wall time per simulated second", "s/s", ".4g"),
            C("batches", "batches of the averages"), C("batch_lag1", "lag-1 correlation of the batches", "-", ".2f"),
            C("nrmse_mean", "mean NRMSE", "-", ".3f"), C("nrmse_mean_se", "standard error", "-", ".2g")]
    for d in data:
        for p in d.profiles:
            cols += [C(f"nrmse:{p.name}", f"NRMSE {p.name}", "-", ".3f"),
                     C(f"rmse:{p.name}", f"RMSE {p.name}", p.units, ".3g"),
                     C(f"points:{p.name}", f"points used {p.name} (of {p.coord.size})")]
    cols += [C("fountain_height", "fountain height", "m", ".4f"),
             C("fountain_height_se", "standard error", "m", ".2g"),
             C("fountain_height_error", "fountain height error", "-", "+.3f"),
             C("max_velocity", "maximum spout velocity", "m/s", ".3f"),
             C("max_velocity_se", "standard error", "m/s", ".2g"),
             C("z_max_velocity", "height of maximum velocity", "m", ".4f"),
             C("max_velocity_error", "maximum velocity error", "-", "+.3f"),
             C("spout_width", "spout width at H0/2", "m", ".4f"),
             C("spout_width_se", "standard error", "m", ".2g"),
             C("spout_width_mcnab", "McNab (1972) spout diameter, round beds", "m", ".4f"),
             C("z_spout_width", "height of the spout width", "m", ".4f"),
             C("spout_centre", "spout centre x at H0/2", "m", "+.4f"),
             C("spout_centre_se", "standard error", "m", ".2g"),
             C("flags", "flags: differences in bed, window or data (studies/analysis/comparability.py)"),
             C("run", "run folder")]
    return cols


def points_warning(labels, rows, data):
    """The one warning line for measured points that lie outside runs' profiles, or None: per run,
    each profile with fewer points used than given, and whether its error was left out."""
    parts = []
    for lab, row in zip(labels, rows):
        short = []
        for p in (p for d in data for p in d.profiles):
            used = row.get(f"points:{p.name}", p.coord.size)
            if used < p.coord.size:
                kept = "" if metrics.enough_points(used, p.coord.size) else (
                    f", no error: fewer than {metrics.MIN_POINTS} or than {metrics.MIN_FRACTION:g} of the points")
                short.append(f"{p.name} {used} of {p.coord.size}{kept}")
        if short:
            parts.append(f"{lab}: " + "; ".join(short))
    if not parts:
        return None
    return ("measured points outside the runs' profiles (above their solids or beyond their outermost cells) "
            "are left out of the errors (points used columns of table.csv): " + " | ".join(parts))


GCI_COLUMNS = [tables.Column("model", "model"), tables.Column("quantity", "quantity"),
               tables.Column("unit", "unit of f1, f2, f3 and f_ext"),
               tables.Column("meshes", "mesh ratios, finest first"),
               tables.Column("f1", "f1 finest mesh", "see unit", ".5g"),
               tables.Column("f2", "f2 middle mesh", "see unit", ".5g"),
               tables.Column("f3", "f3 coarsest mesh", "see unit", ".5g"),
               tables.Column("order", "observed order p", "-", ".3g"),
               tables.Column("extrapolated", "f_ext Richardson extrapolation", "see unit", ".5g"),
               tables.Column("gci_fine", "GCI fine (Fs = 1.25)", "-", ".3g"),
               tables.Column("asymptotic_ratio", "GCI32 / (r21^p GCI21)", "-", ".3g"),
               tables.Column("oscillatory", "oscillatory"),
               tables.Column("se", "largest standard error of f1, f2, f3", "see unit", ".2g"),
               tables.Column("resolved", f"mesh differences beyond {SIGNIFICANCE:g} standard errors?")]


AXIS_COLUMNS = [tables.Column("z", "z", "m", ".4f"), tables.Column("v_z", "solids v_z on the axis", "m/s", ".4g"),
                tables.Column("alpha_s", "solids hold-up on the axis", "-", ".4g"),
                tables.Column("theta", "granular temperature on the axis", "m2/s2", ".4g")]


def axis_profiles_csv(ds) -> str:
    """The axial profiles of one run as CSV (z, v_z, alpha_s, Theta) with units in the header."""
    v, a = profiles.axial_velocity(ds), profiles.axial_holdup(ds)
    th = profiles.granular_temperature_axis(ds)
    rows = [{"z": float(z), "v_z": float(vz), "alpha_s": float(al),
             "theta": float(th.values[i]) if th is not None else None}
            for i, (z, vz, al) in enumerate(zip(v["z"].values, v.values, a.values))]
    return tables.to_csv(AXIS_COLUMNS, rows)


def by_model(loaded):
    groups = {}
    for run in loaded:
        groups.setdefault(run.model, []).append(run)
    return {m: sorted(rs, key=lambda r: runs.mesh_ratio(r.ds)) for m, rs in groups.items()}


def mesh_differences_resolved(f, se) -> str:
    """Whether the changes between the three meshes stand out of the runs' noise (verdict on
    f1 - f2 and f2 - f3): a GCI of differences inside the uncertainty measures noise, not the mesh."""
    v = [verdict(f[i], se[i], f[i + 1], se[i + 1]) for i in (0, 1)]
    if "no error" in v:
        return "unknown: no standard errors"
    if v == ["differ", "differ"]:
        return "yes"
    return "no: " + " and ".join(n for n, x in zip(("f1-f2", "f2-f3"), v) if x == "no difference") + \
        " inside the uncertainty"


def gci_rows(loaded, rows):
    """GCI of fountain height (m) and maximum spout velocity (m/s) from the three finest distinct mesh
    ratios of each model (h = d_m = mesh_ratio d_p, so h ratios are mesh-ratio ratios)."""
    value = {r["run"]: r for r in rows}
    out = []
    for model, rs in by_model(loaded).items():
        distinct = {}
        for run in rs:
            distinct.setdefault(runs.mesh_ratio(run.ds), run)
        if len(distinct) < 3:
            continue
        (h1, a), (h2, b), (h3, c) = sorted(distinct.items())[:3]
        for key, unit in (("fountain_height", "m"), ("max_velocity", "m/s")):
            f = [value[str(r.path)][key] for r in (a, b, c)]
            if not all(np.isfinite(f)):
                continue
            try:
                g = metrics.gci(f[0], f[1], f[2], h1, h2, h3)
            except ValueError:
                continue
            se = [value[str(r.path)].get(key + "_se", math.nan) for r in (a, b, c)]
            out.append({"model": model, "quantity": key, "unit": unit, "meshes": f"{h1:g}/{h2:g}/{h3:g}",
                        "f1": f[0], "f2": f[1], "f3": f[2], "se": max(se), **g.record(),
                        "resolved": mesh_differences_resolved(f, se)})
    return out


# ---- figures -------------------------------------------------------------------------------------

def _measured(data, axis, quantity, ds, z=None):
    """Measured profiles as symbol Series, coordinates in cm; radial ones only at height z."""
    out = []
    for d in data:
        for p in d.profiles:
            if p.axis == axis and p.quantity == quantity and (
                    z is None or math.isclose(profiles.height_z(ds, p.at), z, abs_tol=1e-9)):
                out.append(Series(f"measured: {p.name}", p.coord * 100, p.values, None))
    return out


def _fountain_points(data, ds):
    out = []
    for d in data:
        ref = experiment.experimental_reference(d, ds.attrs["scene_name"], "fountain_height")
        if ref is not None:
            out.append(Series(f"measured fountain height ({d.name})", [ref.value * 100], [0.0], None))
    return out


def _band(ds, name, z=None):
    """SIGNIFICANCE standard errors of field ``name`` on the axis (or across the bed at height z),
    from NAME_standard_error (interpolated as the field is: a slight overestimate between points),
    or None when the run has none."""
    se = name + "_standard_error"
    if se not in ds or not np.isfinite(ds[se].values).any():
        return None
    prof = profiles.on_axis(ds, se) if z is None else profiles.at_height(ds, se, z)
    return SIGNIFICANCE * prof.values


BAND_NOTE = (f" Shaded bands: {SIGNIFICANCE:g} standard errors of the time averages (batch means of each run; "
             "no band where a run has too few batches).")


def _labels(loaded):
    labels = [r.label for r in loaded]
    return [f"{lab} ({r.path.name})" if labels.count(lab) > 1 else lab for lab, r in zip(labels, loaded)]


def axial_figures(loaded, labels, data):
    ds0 = loaded[0].ds
    vz = Panel("v_z on the spout axis", "z [cm]", LABELS["v_z"], zero_line=True,
               points=_measured(data, "z", "v_z", ds0) + _fountain_points(data, ds0))
    al = Panel("solids hold-up on the spout axis", "z [cm]", LABELS["alpha_s"],
               points=_measured(data, "z", "alpha_s", ds0))
    per_model = {}
    for k, (run, lab) in enumerate(zip(loaded, labels)):
        v, a = profiles.axial_velocity(run.ds), profiles.axial_holdup(run.ds)
        vz.lines.append(Series(lab, v["z"] * 100, v.values, k, band=_band(run.ds, "solids_velocity_z")))
        al.lines.append(Series(lab, a["z"] * 100, a.values, k, band=_band(run.ds, "solids_fraction")))
        panel = per_model.setdefault(run.model, Panel(
            f"{MODEL_NAMES.get(run.model, run.model)}: v_z on the axis", "z [cm]", LABELS["v_z"], zero_line=True,
            points=_measured(data, "z", "v_z", ds0) + _fountain_points(data, ds0)))
        panel.lines.append(Series(lab, v["z"] * 100, v.values, k, band=_band(run.ds, "solids_velocity_z")))
    return {"axial.png": (figures.panels([vz, al]), "Axial profiles on the spout axis x = 0: (a) vertical "
                          "solids velocity, (b) solids hold-up; lines: runs, empty symbols: measurements (like "
                          "seed 002 Fig. 2)." + BAND_NOTE),
            "axial-by-model.png": (figures.panels(list(per_model.values())), "Vertical solids velocity on the "
                                   "spout axis, one panel per model (like seed 001 Fig. 9)." + BAND_NOTE)}


def radial_figures(loaded, labels, data, heights):
    ds0 = loaded[0].ds
    zs = [profiles.height_z(ds0, h) for h in heights]
    by_height = [Panel(f"v_z at {profiles.height_label(h)}", "x [cm]", LABELS["v_z"], zero_line=True,
                       points=_measured(data, "x", "v_z", ds0, z)) for h, z in zip(heights, zs)]
    speed = [Panel(f"|v| at {profiles.height_label(h)}", "x [cm]", LABELS["speed"],
                   points=_measured(data, "x", "speed", ds0, z)) for h, z in zip(heights, zs)]
    per_model = {}
    for k, (run, lab) in enumerate(zip(loaded, labels)):
        panel = per_model.setdefault(run.model, Panel(f"{MODEL_NAMES.get(run.model, run.model)}: v_z across the bed",
                                                      "x [cm]", LABELS["v_z"], zero_line=True))
        rank = sum(1 for r in loaded[:k] if r.model == run.model)
        style = ("-", "--", ":", "-.")[rank % 4]        # one line style per run of the model
        for j, (h, z) in enumerate(zip(heights, zs)):
            v, s = profiles.radial_velocity(run.ds, z), profiles.radial_speed(run.ds, z)
            by_height[j].lines.append(Series(lab, v["x"] * 100, v.values, k, band=_band(run.ds, "solids_velocity_z", z)))
            speed[j].lines.append(Series(lab, s["x"] * 100, s.values, k))
            panel.lines.append(Series(f"{lab}, {profiles.height_label(h)}", v["x"] * 100, v.values, j, style))
    for panel in per_model.values():
        for j, z in enumerate(zs):
            panel.points += [Series(s.label, s.x, s.y, j) for s in _measured(data, "x", "v_z", ds0, z)]
    out = {"radial-vz.png": (figures.panels(by_height), "Vertical solids velocity across the bed at "
                             + ", ".join(profiles.height_label(h) for h in heights) + " (like seed 002 Fig. 3)."
                             + BAND_NOTE),
           "radial-vz-by-model.png": (figures.panels(list(per_model.values())), "Vertical solids velocity across "
                                      "the bed, one panel per model, one colour per height (like seed 001 Fig. 10).")}
    if any(p.points for p in speed):
        keep = [p for p in speed if p.points]
        out["radial-speed.png"] = (figures.panels(keep, ncols=3), "Solids speed |v| across the bed at the "
                                   "measured heights; empty symbols: measurements.")
    return out


def mesh_figure(loaded, labels):
    """Seed 001 Fig. 6 (hold-up on the axis for d_m/d_p = 3, 4, 5), with v_z beside it, per model."""
    panel_list = []
    index = {id(r): k for k, r in enumerate(loaded)}
    for model, rs in by_model(loaded).items():
        if len({runs.mesh_ratio(r.ds) for r in rs}) < 2:
            continue
        name = MODEL_NAMES.get(model, model)
        a = Panel(f"{name}: hold-up on the axis, by mesh", "z [cm]", LABELS["alpha_s"])
        v = Panel(f"{name}: v_z on the axis, by mesh", "z [cm]", LABELS["v_z"], zero_line=True)
        for r in rs:
            k = index[id(r)]
            pa, pv = profiles.axial_holdup(r.ds), profiles.axial_velocity(r.ds)
            a.lines.append(Series(labels[k], pa["z"] * 100, pa.values, k, band=_band(r.ds, "solids_fraction")))
            v.lines.append(Series(labels[k], pv["z"] * 100, pv.values, k, band=_band(r.ds, "solids_velocity_z")))
        panel_list += [a, v]
    if not panel_list:
        return {}
    return {"mesh.png": (figures.panels(panel_list), "Mesh sensitivity: solids hold-up and vertical velocity on "
                         "the spout axis for each mesh ratio d_m/d_p (like seed 001 Fig. 6)." + BAND_NOTE +
                         " Where the bands of two meshes overlap, their difference is inside the statistics "
                         "(differences.csv and gci.csv say so per quantity).")}


def theta_figure(loaded, labels):
    panel = Panel("granular temperature on the axis", "z [cm]", "Theta [m2/s2]")
    for k, (run, lab) in enumerate(zip(loaded, labels)):
        th = profiles.granular_temperature_axis(run.ds)
        if th is not None:
            panel.lines.append(Series(lab, th["z"] * 100, th.values, k, band=_band(run.ds, "granular_temperature")))
    if not panel.lines:
        return {}
    return {"granular-temperature.png": (figures.panels([panel]), "Granular temperature on the spout axis "
                                         "(seed 001 Fig. 13 shows its field for the TFM).")}


def wall_figure(loaded, labels):
    """front-back-walls.png: the vertical shear of each front or back wall on the solids, on the axis
    and across the bed at half the static bed height, for the runs that carry it (pseudo-2D slots)."""
    axis = Panel("front/back wall shear on the solids, axis", "z [cm]", "tau_z [Pa]", zero_line=True)
    across = Panel("front/back wall shear on the solids at H0/2", "x [cm]", "tau_z [Pa]", zero_line=True)
    name = "front_back_wall_shear_z"
    for k, (run, lab) in enumerate(zip(loaded, labels)):
        if name not in run.ds:
            continue
        prof = profiles.on_axis(run.ds, name)
        axis.lines.append(Series(lab, prof["z"] * 100, prof.values, k, band=_band(run.ds, name)))
        z = 0.5 * runs.bed_height(run.ds)
        row = profiles.at_height(run.ds, name, z)
        across.lines.append(Series(lab, row["x"] * 100, row.values, k, band=_band(run.ds, name, z)))
    if not axis.lines:
        return {}
    return {"front-back-walls.png": (figures.panels([axis, across]), "Vertical shear of each front or back wall "
                                     "on the solids (positive upward): CFD-DEM from the beads' contact forces on "
                                     "those walls, TFM from its depth-averaged Johnson-Jackson closure; negative "
                                     "where the walls hold rising solids back, positive where they carry the "
                                     "weight of the sinking annulus." + BAND_NOTE)}


def cost_figure(labels, rows):
    """cost-error.png: one panel per error measure, each run at (wall time per simulated second,
    |error|), runs without that error left out of that panel, its Pareto front marked."""
    costs = [float(r["wall_per_sim"]) if r.get("wall_per_sim") is not None else math.nan for r in rows]
    panels = []
    for key, label in error_measures(rows):
        errors = [abs(float(r.get(key, math.nan))) for r in rows]
        ok = [i for i in range(len(rows)) if np.isfinite(costs[i]) and np.isfinite(errors[i]) and costs[i] > 0]
        if ok:
            front = pareto_front([costs[i] for i in ok], [errors[i] for i in ok])   # positions in ok
            bars = [SIGNIFICANCE * float(rows[i].get(key + "_se", math.nan)) for i in ok]
            panels.append(figures.CostPanel(label, ok, [errors[i] for i in ok], [ok[j] for j in front], bars))
    if not panels:
        return {}
    fig = figures.cost_error(labels, costs, panels)
    names = ", ".join(p.error_label.rsplit(" [", 1)[0] for p in panels)
    return {"cost-error.png": (fig, f"Cost against error: wall time per simulated second (run.json) against {names}, "
                               "one panel each; filled symbols and the step line: the Pareto front of the panel; "
                               f"error bars: {SIGNIFICANCE:g} standard errors (jackknife over each run's batches).")}


def fields_figures(loaded, labels):
    """One map of the averaged fields per run (studies.report.field_maps)."""
    from .field_maps import field_maps
    out = {}
    for k, (run, lab) in enumerate(zip(loaded, labels)):
        bed = runs.bed_height(run.ds)
        z_max = 3.0 * bed if bed and np.isfinite(bed) else None
        out[f"fields-{k + 1}.png"] = (field_maps(run.ds, lab, z_max=z_max), f"Time-averaged fields of {lab}: "
                                      "solids fraction with solids velocity arrows, vertical solids velocity, gas "
                                      "speed, granular temperature (like seed 001 Figs. 7, 8 and 13).")
    return out


# ---- the command ---------------------------------------------------------------------------------

def build(loaded, data, heights, command="", warn=None):
    """{file name: bytes} of every output, and the index; nothing is written here. The warnings (runs
    not comparable as they stand, measured points left out) go to ``warn`` one line each and into
    index.json."""
    labels = _labels(loaded)
    rows = [summary(r, data) for r in loaded]
    run_flags = comparability.flags(loaded, data)
    for row, f in zip(rows, run_flags):
        row["flags"] = "; ".join(f) or None
    warnings = [w for w in (comparability.warning(labels, run_flags), points_warning(labels, rows, data)) if w]
    for line in warnings:
        (warn or (lambda _: None))(line)
    figs = {**axial_figures(loaded, labels, data), **radial_figures(loaded, labels, data, heights),
            **mesh_figure(loaded, labels), **theta_figure(loaded, labels), **wall_figure(loaded, labels),
            **cost_figure(labels, rows),
            **fields_figures(loaded, labels)}
    out = {name: figures.png_bytes(fig) for name, (fig, _) in figs.items()}
    cols = table_columns(data)
    out["table.csv"] = tables.to_csv(cols, rows).encode()
    out["table.md"] = tables.to_markdown(cols, rows).encode()
    index_tables = [{"file": "table.csv", "caption": "Runs: cost, errors against the measurements, fountain height "
                     "and maximum spout velocity (errors relative, (model - measured) / measured)."}]
    diffs = difference_rows(labels, rows)
    if diffs:
        out["differences.csv"] = tables.to_csv(DIFFERENCE_COLUMNS, diffs).encode()
        out["differences.md"] = tables.to_markdown(DIFFERENCE_COLUMNS, diffs).encode()
        index_tables.append({"file": "differences.csv", "caption": "Do the runs differ? Each pair of runs: the "
                             "difference of fountain height, maximum spout velocity and mean NRMSE, its standard "
                             "error (jackknife over the batches of each run, combined) and whether it exceeds "
                             f"{SIGNIFICANCE:g} standard errors; 'no difference' means the runs cannot be told apart "
                             "by their statistics."})
    g = gci_rows(loaded, rows)
    if g:
        out["gci.csv"] = tables.to_csv(GCI_COLUMNS, g).encode()
        out["gci.md"] = tables.to_markdown(GCI_COLUMNS, g).encode()
        index_tables.append({"file": "gci.csv", "caption": "Grid convergence (Roache's GCI, Fs = 1.25, three finest "
                             "meshes per model; Celik et al. 2008)."})
    for k, run in enumerate(loaded):
        name = f"profiles-{k + 1}.csv"
        out[name] = axis_profiles_csv(run.ds).encode()
        index_tables.append({"file": name, "caption": f"Profiles on the spout axis of {labels[k]}: vertical "
                             "solids velocity, solids hold-up and (when present) granular temperature."})
    index = {"command": command, "runs": [str(r.path) for r in loaded], "data": [d.name for d in data],
             "warnings": warnings,
             "figures": [{"file": n, "caption": cite(c)} for n, (_, c) in figs.items()], "tables": index_tables}
    out["index.json"] = (json.dumps(index, indent=2) + "\n").encode()
    return out


def compare(run_dirs, data_refs=(), out=".", at=(), command="", warn=None):
    """Check every input, render every output, then write them into `out`; returns the paths.
    ``warn(line)`` receives each warning (build)."""
    out = pathlib.Path(out)
    if out.exists() and not out.is_dir():
        raise SceneError("--out", "must be a folder, not a file", str(out))
    loaded = [runs.load_run(d) for d in expand(run_dirs)]
    check_geometry(loaded)
    data = [experiment.load(ref) for ref in data_refs]
    check_data(data, loaded)
    heights = radial_heights(data, at, loaded[0].ds)
    outputs = build(loaded, data, heights, command, warn)
    written = []
    for name, blob in outputs.items():
        with atomic.atomic_path(out / name) as tmp:
            tmp.write_bytes(blob)
        written.append(out / name)
    return written
