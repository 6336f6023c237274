"""An OpenFOAM run of the peer case as a project result: DIR/result.nc and DIR/run.json.

The written times of the case (every write interval, case.py) are read back (foam_text): solids
fraction, both velocities, pressure and Theta at the cell centres. As the project's runs do
(studies.runs.run_tfm, docs/results.md):

- series at the written times: `bed_height` (studies.runs.particle_averages.bed_height on the solids
  fraction sampled onto the grid, packed value numerics.tfm_initial_fraction),
  `particle_kinetic_energy` (sum of 1/2 alpha_s rho_s |u_s|^2 V over the one-cell-deep case, whose
  depth is geometry.depth), `pressure_drop` (the mean gas pressure over the inlet minus the
  outlet's, logged at every step by the case's surfaceFieldValue function objects and taken at the
  written times);
- fields: the written times inside the averaging window averaged with equal weights (the write
  interval is uniform), solids velocity and Theta phase-weighted <alpha_s f>/<alpha_s> (NaN where
  <alpha_s> < 1e-6), gas velocity and gauge pressure plain, sampled onto the project's averaging
  grid (studies.outputs.results.averaging_grid) by tfm.grid_sampling.GridSampler from the cell centres, NaN
  outside the scene's outline; batch means over outputs.batch_interval for the standard errors.

model = "openfoam-tfm" (studies.outputs.results.MODELS); run.json carries the cost, the time steps and
the closures' departures from the scene.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import closures as cl
from .foam_text import internal_field

MODEL = "openfoam-tfm"
ALPHA_MIN = 1e-6
FIELDS = {"alpha": "alpha.particles", "u_s": "U.particles", "u_g": "U.air", "p": "p", "theta": "Theta.particles"}


def written_times(case) -> list[tuple[float, Path]]:
    """(time, folder) of every written time after 0, in order."""
    out = []
    for d in Path(case).iterdir():
        try:
            t = float(d.name)
        except ValueError:
            continue
        if d.is_dir() and t > 0 and (d / "alpha.particles").exists():
            out.append((t, d))
    return sorted(out)


def read_time(folder, cells) -> dict:
    """The fields of one written time at the cell centres (FIELDS)."""
    return {k: internal_field(Path(folder) / name, cells) for k, name in FIELDS.items()}


def pressure_log(case) -> tuple[np.ndarray, np.ndarray]:
    """(times, inlet minus outlet mean pressure in Pa) of every step (surfaceFieldValue logs)."""
    def read(name):
        files = sorted(Path(case).glob(f"postProcessing/{name}/*/surfaceFieldValue.dat"))
        rows = [line.split() for f in files for line in f.read_text().splitlines() if line and line[0] != "#"]
        a = np.array(rows, dtype=float) if rows else np.zeros((0, 2))
        return a[:, 0], a[:, 1]
    ti, pi = read("inletPressure")
    to, po = read("outletPressure")
    n = min(len(ti), len(to))
    return ti[:n], pi[:n] - po[:n]


def grid_inside(scene, x, z):
    """Boolean (len(z), len(x)): grid points inside the scene's outline (meshes.profile)."""
    from studies.scene.meshing import geometry_of
    profile = geometry_of(scene).profile()
    zz = np.clip(z, profile.z_bottom, profile.height)
    return np.abs(x)[None, :] <= profile.half_width_at(zz)[:, None]


def averages(snapshots) -> dict:
    """Plain and phase-weighted means of a list of read_time dicts (module docstring)."""
    mean = lambda k: np.mean([s[k] for s in snapshots], axis=0)
    alpha = mean("alpha")
    weighted = lambda k: np.mean([s["alpha"][:, None] * s[k] if s[k].ndim == 2 else s["alpha"] * s[k]
                                  for s in snapshots], axis=0)
    safe = np.where(alpha > ALPHA_MIN, alpha, np.nan)
    us = weighted("u_s") / safe[:, None]
    return {"alpha": alpha, "u_s": us, "u_g": mean("u_g"), "p": mean("p"), "theta": weighted("theta") / safe}


def grid_fields(scene, avg, sampler) -> dict:
    """The schema's fields on the grid from averages() (pressure as gauge + operating.outlet_pressure)."""
    gauge = avg["p"] - cl.OUTLET_PRESSURE + scene.operating.outlet_pressure
    return {"solids_fraction": sampler(avg["alpha"]),
            "solids_velocity_x": sampler(np.nan_to_num(avg["u_s"][:, 0])),
            "solids_velocity_z": sampler(np.nan_to_num(avg["u_s"][:, 1])),
            "granular_temperature": sampler(np.nan_to_num(avg["theta"])),
            "gas_velocity_x": sampler(avg["u_g"][:, 0]), "gas_velocity_z": sampler(avg["u_g"][:, 1]),
            "pressure": sampler(gauge)}


def _masked(fields, alpha_grid):
    """Phase-weighted fields NaN where the grid's mean solids fraction is below ALPHA_MIN."""
    empty = ~(alpha_grid > ALPHA_MIN)
    for k in ("solids_velocity_x", "solids_velocity_z", "granular_temperature"):
        fields[k] = np.where(empty, np.nan, fields[k])
    return fields


def build_result(scene, info, log=print):
    """The results-schema Dataset of the finished case ``info`` (case.CaseInfo) and the batches."""
    from studies.outputs import results
    from studies.runs.particle_averages import bed_height
    from studies.scene.scene_text import resolved_toml
    from tfm.grid_sampling import GridSampler
    x, z = results.averaging_grid(scene)
    sampler = GridSampler(info.centroids, x, z, grid_inside(scene, x, z))
    spacing = float(z[1] - z[0]) if len(z) > 1 else scene.outputs.grid_spacing
    n, rho_s = scene.numerics, scene.particles.density
    start, end = n.average_start, min(scene.average_end, info.end_time)
    times, series, window = [], {"bed_height": [], "particle_kinetic_energy": []}, []
    for t, folder in written_times(info.folder):
        snap = read_time(folder, info.cells)
        times.append(t)
        series["bed_height"].append(bed_height(sampler(snap["alpha"]), z, n.tfm_initial_fraction, spacing))
        series["particle_kinetic_energy"].append(float(np.sum(0.5 * snap["alpha"] * rho_s * np.sum(snap["u_s"] ** 2, axis=1)
                                                              * info.volumes)))
        if start < t <= end * (1 + 1e-9):
            window.append((t, snap))
    if not window:
        from studies.errors import SceneError
        raise SceneError("numerics.average_start", f"the OpenFOAM run wrote no time inside the averaging window "
                         f"({start:g}, {end:g}] s; lengthen --end")
    pt, dp = pressure_log(info.folder)
    series["pressure_drop"] = np.interp(times, pt, dp) if len(pt) else np.full(len(times), np.nan)
    snaps = [s for _, s in window]
    fields = _masked(grid_fields(scene, averages(snaps), sampler), sampler(averages(snaps)["alpha"]))
    air = "kEpsilon air" if cl.params_of(scene).gas_turbulence is not None else "laminar air"
    attrs = {"openfoam": f"OpenFOAM v1912 twoPhaseEulerFoam (Debian openfoam 1912), kineticTheory particles, {air}",
             "averaging": "the written times inside the window, equal weights; solids velocity and granular_temperature "
                          "phase-weighted <alpha_s f>/<alpha_s>, the rest plain",
             "averaged_time_s": float(end - start), "averaged_snapshots": len(snaps), "end_time_s": float(times[-1]),
             "mesh_cells": int(info.cells), "mesh_ratio": float(n.mesh_ratio),
             "closure_differences": "; ".join(info.differences)}
    ds = results.make_result(scene, MODEL, times, x, z, series, fields, resolved_toml(scene), attrs=attrs)
    return results.with_uncertainty(ds, *batches(scene, sampler, window, start, end), scene.outputs.batch_interval)


def batches(scene, sampler, window, start, end):
    """(fields {name: (B, nz, nx)}, durations, ends) of the window cut into outputs.batch_interval."""
    interval = scene.outputs.batch_interval
    count = max(1, int(math.floor((end - start) / interval + 1e-9)))
    groups = {}
    for t, snap in window:
        k = min(int((t - start) / interval - 1e-9), count - 1)
        groups.setdefault(k, []).append(snap)
    fields, durations, ends = {}, [], []
    for k in sorted(groups):
        avg = averages(groups[k])
        f = _masked(grid_fields(scene, avg, sampler), sampler(avg["alpha"]))
        for name, v in f.items():
            fields.setdefault(name, []).append(v)
        durations.append(min(interval, end - start - k * interval) if k == count - 1 else interval)
        ends.append(start + k * interval + durations[-1])
    return {k: np.asarray(v) for k, v in fields.items()}, np.asarray(durations), np.asarray(ends)


def cost_record(scene, info, timing, steps, dts) -> dict:
    """run.json of the OpenFOAM run (studies.outputs.cost fields plus the peer's own keys)."""
    from studies.outputs.cost import Cost
    simulated = info.end_time
    c = Cost(wall_s=timing["wall_s"], cpu_s=timing["cpu_s"], peak_rss_mb=timing["peak_rss_mb"], steps=steps,
             cells=info.cells, simulated_s=simulated)
    return c.record(
        scene=scene.name, model=MODEL, solver="OpenFOAM v1912 twoPhaseEulerFoam", mpi_ranks=1,
        solver_execution_s=timing.get("execution_s"), setup_wall_s=timing.get("setup_wall_s"),
        dt_mean_s=float(np.mean(dts)) if len(dts) else None, dt_min_s=float(np.min(dts)) if len(dts) else None,
        dt_max_s=float(np.max(dts)) if len(dts) else None, max_courant=info.max_courant,
        max_co_setting=timing.get("max_co"), write_interval_s=info.write_interval, mesh_ratio=scene.numerics.mesh_ratio,
        mesh="orthogonal Cartesian quadrilaterals one cell deep (benchmarks/openfoam/cartesian.py)",
        closure_differences=info.differences)
