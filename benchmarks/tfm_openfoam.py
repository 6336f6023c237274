"""TFM cost beside OpenFOAM: the project's TFM and an OpenFOAM v1912 twoPhaseEulerFoam peer of the
same scene, run for the same simulated time, each on one core, one after the other.

1. the scene with numerics.end_time = --end and its averaging window scaled by the same factor
   (the shipped zhao2008-slot averages 1-2 s of 2 s: --end 0.2 averages 0.1-0.2 s);
2. the TFM through `spoutbed run SCENE --model tfm` (a subprocess, one thread) into DIR/tfm;
3. the peer (benchmarks/openfoam: the scene's bed on an orthogonal mesh one cell deep, the matching
   v1912 closures) into DIR/openfoam/case, checked by checkMesh, run, and read back into
   DIR/openfoam/result.nc + run.json (model openfoam-tfm), so `spoutbed compare DIR/tfm
   DIR/openfoam` puts the two side by side;
4. printed: for each code the cells, wall and CPU seconds per simulated second, the time step, the
   maximum spout velocity and the fountain height (studies.analysis.profiles, on the averaged fields), the
   cost ratio OpenFOAM / TFM and the load average before and after each run; the closures' departures
   from the scene; all of it also in DIR/bench.json.

    spoutbed bench tfm zhao2008-slot                      # --end 0.2 s, into bench-tfm/
    spoutbed bench tfm zhao2008-slot --end 2 --out bench-tfm-2s   # the scene's full 2 s (hours)
    python benchmarks/tfm_openfoam.py zhao2008-slot --end 0.1 --only openfoam
"""
from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from studies.errors import NotAvailable, RunFailed, SceneError  # noqa: E402

CODES = ("tfm", "openfoam")


def window_overrides(scene, end: float) -> list[str]:
    """--set overrides running the scene to `end` with its averaging window scaled to it."""
    if not (isinstance(end, (int, float)) and math.isfinite(end) and end > 0):
        raise SceneError("--end", "must be a positive number of simulated seconds", end)
    n = scene.numerics
    f = end / n.end_time
    out = [f"numerics.end_time={end:.9g}", f"numerics.average_start={n.average_start * f:.9g}"]
    if n.average_end is not None:
        out.append(f"numerics.average_end={n.average_end * f:.9g}")
    return out


def kept(out, end, log=print):
    """run.json of a finished run in out (None when there is none); SceneError when it ran to
    another simulated time than `end` (its figures would not be those asked for)."""
    from studies.outputs import runs
    if not runs.is_finished(out):
        return None
    record = json.loads((Path(out) / "run.json").read_text())
    simulated = record.get("total_simulated_s") or record.get("simulated_s")
    if not math.isclose(simulated, end, rel_tol=1e-6):
        raise SceneError("--out", f"{out} holds a finished run of {simulated:g} s, not --end {end:g} s: give another "
                         "folder or remove that one")
    log(f"  {out} holds a finished run of {end:g} s; kept")
    return record


def run_tfm(scene_arg, overrides, out, end, log=print) -> dict:
    """`spoutbed run SCENE --model tfm` into out (kept when already finished); its run.json."""
    record = kept(out, end, log)
    if record is not None:
        return record
    cmd = [sys.executable, "-m", "studies.cli", "run", scene_arg, "--model", "tfm", "--out", str(Path(out).resolve())]
    cmd += [a for o in overrides for a in ("--set", o)]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
    log(f"  TFM: spoutbed run {scene_arg} --model tfm --out {out} " + " ".join(f"--set {o}" for o in overrides))
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RunFailed(f"the TFM run failed (exit {proc.returncode}): " + (proc.stderr.strip().splitlines()
                                                                               or ["?"])[-1])
    return json.loads((Path(out) / "run.json").read_text())


def run_openfoam(scene, out, log=print) -> dict:
    """Write, check, run and read back the peer case into out; its run.json."""
    from benchmarks.openfoam import case as of_case
    from benchmarks.openfoam import results as of_results
    from benchmarks.openfoam import runner
    from studies.outputs import results
    record = kept(out, scene.numerics.end_time, log)
    if record is not None:
        return record
    if not runner.install(log):
        raise NotAvailable("OpenFOAM v1912 (twoPhaseEulerFoam) is not installed; as root: apt-get install -y "
                           "openfoam openfoam-examples")
    folder = Path(out) / "case"
    if folder.exists():
        shutil.rmtree(folder)
    t0 = time.perf_counter()
    info = of_case.write_case(scene, folder, end_time=scene.numerics.end_time)
    mesh = runner.check_mesh(folder)
    if not mesh["ok"]:
        raise RunFailed(f"checkMesh refused the peer case (see {folder}/log.checkMesh)")
    setup = time.perf_counter() - t0
    log(f"  OpenFOAM: {info.cells} cells (checkMesh: OK, max non-orthogonality {mesh['max_non_orthogonality']:g} deg), "
        f"running twoPhaseEulerFoam to {info.end_time:g} s ...")
    run = runner.solve(folder)
    if not run["ok"]:
        raise RunFailed(f"twoPhaseEulerFoam failed at t = {run['last_time']:g} s (see {folder}/log.solver): "
                        + run["tail"].splitlines()[-1])
    ds = of_results.build_result(scene, info)
    results.write_result(ds, out)
    timing = {**run, "setup_wall_s": round(setup, 3), "max_co": of_case.MAX_COURANT}
    info.max_courant = run["max_courant"]
    record = of_results.cost_record(scene, info, timing, run["steps"], run["dts"])
    results.write_cost(record, out)
    _prune(folder)
    return record


def _prune(folder):
    """Keep the case's set-up, logs and last written time; drop the other written times."""
    from benchmarks.openfoam.results import written_times
    times = written_times(folder)
    for _, d in times[:-1]:
        shutil.rmtree(d)


def figures(out, record) -> dict:
    """The row of the table of one finished run folder."""
    from studies.analysis import profiles
    from studies.outputs import runs
    run = runs.load_run(out)
    vmax, zmax = profiles.max_spout_velocity(run.ds)
    sim = record["simulated_s"]
    dt = record.get("dt_mean_s")
    return {"cells": record["cells"], "steps": record["steps"], "simulated_s": sim,
            "wall_s": record["wall_s"], "cpu_s": record["cpu_s"],
            "wall_s_per_simulated_s": record["wall_s"] / sim, "cpu_s_per_simulated_s": record["cpu_s"] / sim,
            "loop_wall_s_per_simulated_s": record.get("loop_wall_s_per_simulated_s"),
            "dt_mean_s": dt, "dt_range_s": [record.get("dt_smallest_used_s", record.get("dt_min_s")),
                                            record.get("dt_max_s")],
            "max_spout_velocity_m_s": vmax, "max_spout_velocity_z_m": zmax,
            "fountain_height_m": profiles.fountain_height(run.ds)}


def table(rows, loads) -> str:
    """The printed comparison (module docstring, item 4)."""
    names = {"tfm": "spoutbed TFM", "openfoam": "OpenFOAM v1912"}
    head = (f"{'code':16s} {'cells':>6s} {'steps':>6s} {'wall s/sim s':>12s} {'cpu s/sim s':>11s} {'mean dt s':>10s} "
            f"{'max v_s m/s':>11s} {'fountain mm':>11s}  load before -> after")
    lines = [head]
    for code, r in rows.items():
        f = r["fountain_height_m"]
        lines.append(f"{names[code]:16s} {r['cells']:6d} {r['steps']:6d} {r['wall_s_per_simulated_s']:12.1f} "
                     f"{r['cpu_s_per_simulated_s']:11.1f} {r['dt_mean_s']:10.3g} {r['max_spout_velocity_m_s']:11.3f} "
                     f"{'-' if f != f else f'{f * 1e3:.1f}':>11s}  {loads[code][0]:.2f} -> {loads[code][1]:.2f}")
    if len(rows) == 2:
        w = rows["openfoam"]["wall_s_per_simulated_s"] / rows["tfm"]["wall_s_per_simulated_s"]
        c = rows["openfoam"]["cpu_s_per_simulated_s"] / rows["tfm"]["cpu_s_per_simulated_s"]
        lines.append(f"cost ratio OpenFOAM / TFM: {w:.2f} (wall), {c:.2f} (CPU); above 1 the TFM is cheaper")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", metavar="SCENE", help="scene file (TOML) or name of a shipped scene")
    ap.add_argument("--end", type=float, default=0.2, help="simulated seconds of both runs (default 0.2)")
    ap.add_argument("--out", default="bench-tfm", metavar="DIR", help="results folder (default bench-tfm)")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE")
    ap.add_argument("--only", choices=CODES, help="run one of the two codes only")
    args = ap.parse_args(argv)
    from studies.scene.scene import load_scene
    base = load_scene(args.scene, args.overrides, models=["tfm"])
    overrides = args.overrides + window_overrides(base, args.end)
    scene = load_scene(args.scene, overrides, models=["tfm"])
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise SceneError("--out", "must be a folder, not a file", str(out))
    out.mkdir(parents=True, exist_ok=True)
    from benchmarks.openfoam.closures import differences, params_of
    print(f"TFM beside OpenFOAM on {scene.name}: {args.end:g} s simulated, averaging window "
          f"({scene.numerics.average_start:g}, {scene.average_end:g}] s, one core each, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}")
    rows, loads, records = {}, {}, {}
    for code in ([args.only] if args.only else CODES):
        load0 = os.getloadavg()[0]
        folder = out / code
        records[code] = (run_tfm(args.scene, overrides, folder, args.end) if code == "tfm"
                         else run_openfoam(scene, folder))
        loads[code] = (load0, os.getloadavg()[0])
        rows[code] = figures(folder, records[code])
    print(table(rows, loads))
    notes = differences(scene, params_of(scene))
    if "openfoam" in rows:
        notes.insert(0, f"mesh: the TFM's {rows.get('tfm', {}).get('cells', 'gmsh')} triangles against the peer's "
                        f"{rows['openfoam']['cells']} orthogonal quadrilaterals at the same d_m/d_p = "
                        f"{scene.numerics.mesh_ratio:g} (v1912 twoPhaseEulerFoam diverges on non-orthogonal meshes, "
                        "benchmarks/openfoam/cartesian.py)")
    print("where the OpenFOAM case differs from the scene:\n" + "\n".join(f"  - {n}" for n in notes))
    if len(rows) == 2:
        print(f"compare them: spoutbed compare {out / 'tfm'} {out / 'openfoam'} --out {out / 'compare'}")
    from studies.outputs import atomic
    atomic.write_json(out / "bench.json", {"scene": scene.name, "end_s": args.end, "overrides": overrides,
                                           "rows": rows, "load": loads, "differences": notes})
    return 0


if __name__ == "__main__":
    sys.exit(main())
