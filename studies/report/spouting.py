"""`spoutbed spouting SCENE --model tfm|dem --out DIR --levels F1,F2,... [--hold S] [--ramp S]`: the
pressure drop of the scene's bed against the gas velocity, rising and falling, through one model.

One run of the scene (the run driver: checkpoints, resume, signals as `spoutbed run`) whose inlet
follows a staircase of fractions of operating.inlet_velocity (studies/analysis/spouting_curve.py),
then, beside its result.nc and run.json in DIR:

- ``spouting.csv``: per hold its branch, fraction, superficial velocity U (m/s), mean pressure drop
  and standard error (Pa);
- ``spouting.json``: U_ms of the falling branch, the spouting and peak pressure drops, the bed's
  weight per column area, and Mathur & Gishler's (1955) U_ms for the scene (its inputs named);
- ``spouting.png``: the curve with 2-standard-error bars, rising and falling, and U_ms marked.
"""
from __future__ import annotations

import math

import numpy as np

from ..analysis.spouting_curve import spouting_curve, staircase
from ..errors import SceneError
from ..outputs import atomic, tables
from ..outputs.runs import load_run, scene_table

COLUMNS = [tables.Column("branch", "branch"), tables.Column("fraction", "fraction of the inlet velocity"),
           tables.Column("velocity", "superficial gas velocity", "m/s"),
           tables.Column("dp", "mean pressure drop", "Pa", ".5g"),
           tables.Column("dp_se", "standard error", "Pa", ".3g")]


def parse_levels(text):
    """Fractions of the inlet velocity from '0.1,0.2,...' (one line naming --levels when broken)."""
    try:
        levels = [float(v) for v in text.split(",")]
    except ValueError:
        raise SceneError("--levels", "must be numbers separated by commas", text) from None
    if len(levels) < 2 or any(not math.isfinite(f) or f <= 0 for f in levels) or \
            any(b <= a for a, b in zip(levels, levels[1:])):
        raise SceneError("--levels", "must be at least two finite fractions > 0, strictly increasing", text)
    return levels


def spouting_overrides(levels, hold, ramp):
    """The --set overrides of the staircase run: the schedule, its end and an averaging window over
    the last hold (the fields are not the point of this run)."""
    for name, value in (("--hold", hold), ("--ramp", ramp)):
        if not (math.isfinite(value) and value > 0):
            raise SceneError(name, "must be a finite number of seconds > 0", value)
    schedule = staircase(levels, hold, ramp)
    end = schedule[-1][0]
    return [f"operating.inlet_schedule={schedule}", "operating.ramp_time=0", f"numerics.end_time={end!r}",
            f"numerics.average_start={end - hold!r}"]


def _area_ratio(geometry):
    """Inlet over column area: D_i/D_c for a slot, (D_i/D_c)^2 for a round bed."""
    if geometry["family"] == "slot":
        return geometry["inlet_width"] / geometry["width"], geometry["inlet_width"], geometry["width"]
    return (geometry["inlet_diameter"] / geometry["column_diameter"]) ** 2, geometry["inlet_diameter"], \
        geometry["column_diameter"]


def analyse(out):
    """Write spouting.csv, spouting.json and spouting.png of the finished staircase run in ``out``;
    return the summary lines."""
    from coupling.closures.fluidisation import mathur_gishler_minimum_spouting
    run = load_run(out)
    table = scene_table(run.ds)
    g, op, p, gas = table["geometry"], table["operating"], table["particles"], table["gas"]
    schedule = op.get("inlet_schedule") or []
    if not schedule:
        raise SceneError("operating.inlet_schedule", f"is empty in the run in {out}: not a staircase run")
    ratio, d_i, d_c = _area_ratio(g)
    ds = run.ds
    curve = spouting_curve(ds["time"].values, ds["pressure_drop"].values, schedule, op["inlet_velocity"], ratio)
    from ..outputs.runs import bed_height
    bed_depth = float(bed_height(run.ds))
    mg = mathur_gishler_minimum_spouting(p["diameter"], d_c, d_i, bed_depth, p["density"], gas["density"])
    weight = _weight_per_area(run, table)
    rows = [{"branch": h.branch, "fraction": h.fraction, "velocity": v, "dp": m, "dp_se": s}
            for h, v, m, s in zip(curve.holds, curve.velocity, curve.dp, curve.dp_se)]
    atomic.write_text(out / "spouting.csv", tables.to_csv(COLUMNS, rows))
    summary = {
        "minimum_spouting_velocity_m_s": curve.u_ms,
        "minimum_spouting_velocity_standard_error_m_s": curve.u_ms_se,
        "minimum_spouting_velocity_source": "falling branch: fixed-bed branch a U + b U^2 meets the spouting "
                                            "plateau (coupling.closures.fluidisation.fluidisation_fit)",
        "spouting_pressure_drop_Pa": curve.spouting_dp,
        "spouting_pressure_drop_standard_error_Pa": curve.spouting_dp_se,
        "peak_hold_pressure_drop_Pa": curve.peak_hold_dp,
        "peak_instantaneous_pressure_drop_Pa": curve.peak_dp,
        "bed_weight_per_column_area_Pa": weight,
        "mathur_gishler_minimum_spouting_velocity_m_s": mg,
        "mathur_gishler_inputs": {"d_m": p["diameter"], "D_c_m": d_c, "D_i_m": d_i, "H_m": bed_depth,
                                  "rho_s_kg_m3": p["density"], "rho_g_kg_m3": gas["density"]},
        "model": run.model, "holds": len(rows),
    }
    atomic.write_json(out / "spouting.json", summary)
    _figure(out, curve, mg)
    return [tables.to_markdown(COLUMNS, rows).rstrip(),
            f"U_ms {curve.u_ms:.4g} +- {curve.u_ms_se:.2g} m/s (falling branch); Mathur-Gishler {mg:.4g} m/s "
            f"(d {p['diameter']} m, D_c {d_c} m, D_i {d_i} m, H {bed_depth:.4g} m)",
            f"spouting pressure drop {curve.spouting_dp:.4g} +- {curve.spouting_dp_se:.2g} Pa; peak {curve.peak_hold_dp:.4g} Pa (hold mean), "
            f"{curve.peak_dp:.4g} Pa (instantaneous); bed weight per column area {weight:.4g} Pa",
            f"wrote {out / 'spouting.csv'}, {out / 'spouting.json'}, {out / 'spouting.png'}"]


def _weight_per_area(run, table):
    """m_s g / A_c: the weight of the solids the run carries over the column's cross-section (Pa): a
    TFM run's patched solids volume (run.json: m3 axisymmetric, m2 per metre of depth planar, times
    geometry.depth) times rho_s, otherwise the scene's particles."""
    from ..runs.dem_bed import particle_count
    from ..scene.coupling_params import GRAVITY
    from ..scene.scene import scene_from_table
    p, g = table["particles"], table["geometry"]
    area = g["width"] * g["depth"] if g["family"] == "slot" else math.pi * g["column_diameter"] ** 2 / 4.0
    if "solids_volume_m3" in run.cost:
        mass = run.cost["solids_volume_m3"]["initial"] * p["density"]
    elif "solids_volume_m2_per_m" in run.cost:
        mass = run.cost["solids_volume_m2_per_m"]["initial"] * g["depth"] * p["density"]
    else:
        mass = particle_count(scene_from_table(table)) * p["density"] * math.pi * p["diameter"] ** 3 / 6.0
    return mass * GRAVITY / area


def _figure(out, curve, mg):
    from .figures import png_bytes
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for branch, colour, marker in (("rising", "C0", "o"), ("falling", "C3", "s")):
        m = np.array([h.branch == branch for h in curve.holds])
        ax.errorbar(curve.velocity[m], curve.dp[m], yerr=2 * np.nan_to_num(curve.dp_se[m]), fmt=marker + "-",
                    color=colour, mfc="none", capsize=3, label=f"{branch} flow")
    if math.isfinite(curve.u_ms):
        ax.axvline(curve.u_ms, color="C3", ls=":", label=f"U_ms {curve.u_ms:.3g} m/s (falling branch)")
    ax.axvline(mg, color="k", ls="--", label=f"Mathur-Gishler {mg:.3g} m/s")
    ax.set_xlabel("superficial gas velocity U [m/s]")
    ax.set_ylabel("pressure drop [Pa]")
    ax.legend(fontsize=8)
    atomic.write_bytes(out / "spouting.png", png_bytes(fig))
