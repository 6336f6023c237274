"""`spoutbed demo` (what `make demo` runs): the default study of the embedded scene, coarse and short
so that it finishes in minutes on a laptop. It shows every stage a real study has (check, mesh,
CFD-DEM from a settled bed, TFM from the patched bed, comparison with the measurements, report)
on settings that are printed and stored in each run's result; the figures are a demonstration of
the pipeline, not converged results (those are under docs/runs/ with the commands that made them).
"""
import pathlib
import sys

from ..driver import progress
from ..scene.scene import load_scene

SCENE = "zhao2008-slot"
DEMO_PARTICLES = 3000          # instead of 15950: a shallower bed of the same beads
COMMON = ["numerics.mesh_ratio=8", "numerics.end_time=0.06", "numerics.average_start=0.03",
          "outputs.snapshot_interval=0.03", "outputs.checkpoint_interval=0.03"]
TFM_ONLY = ["effects.granular-temperature-pde=off", "effects.granular-temperature-algebraic=on",
            "numerics.dt_gas=5e-4", "numerics.tfm_initial_fraction=0.55", "operating.ramp_time=0.1"]
"""The demo's TFM settings: the algebraic granular temperature, an implicit step of 5e-4 s, and a bed
patched below the packing limit with a ramped jet (docs/tfm.md, "The packed start")."""


REFERENCE = pathlib.Path(__file__).resolve().parents[2] / "docs" / "runs"
REFERENCE_RUNS = ("zhao2008-slot-reference/tfm", "zhao2008-slot-reference/dem-10s")
"""The committed runs of the scene as shipped (the k-epsilon gas with wall functions on the mirror-symmetric
mesh), one per model."""
REFERENCE_HEADING = "The real answer: the committed reference runs of zhao2008-slot (docs/runs)"
REFERENCE_NOTE = ("The demo above is coarse and short, so its errors say nothing about the models. These are the "
                  "full runs of the shipped scene committed with the project (their commands are in "
                  "docs/runs/*/README.md), compared the same way.")


def demo_overrides(user_overrides):
    """The coarse settings: fewer particles with the matching static bed height, a coarse mesh, 60 ms."""
    from ..scene.derived import bed_height_for
    scene = load_scene(SCENE, user_overrides)
    h0 = bed_height_for(scene, DEMO_PARTICLES, scene.particles.static_fraction)
    return [f"particles.count={DEMO_PARTICLES}", f"particles.bed_height={h0:.5f}", *COMMON, *user_overrides]


def run_demo(out, user_overrides=(), stream=sys.stderr):
    from .compare import compare
    from ..runs.mesh_job import mesh_scene
    from .report import report
    from ..runs.run_dem import run_scene as run_dem
    from ..runs.run_tfm import run_scene as run_tfm
    from ..scene.scene_text import check_text

    def log(message):
        print(message, file=stream)

    total = 7
    progress.step(1, total, f"check: scene {SCENE}", stream)
    print(check_text(load_scene(SCENE, list(user_overrides))))
    progress.step(2, total, "mesh: build, picture and quality report", stream)
    mesh_scene(load_scene(SCENE, list(user_overrides)), out / "mesh")
    sets = demo_overrides(list(user_overrides))
    log("demo settings (coarse and short; not converged): " + " ".join(sets))
    progress.step(3, total, "CFD-DEM: settle the bed, then run it", stream)
    for line in run_dem(load_scene(SCENE, sets, models=["dem"]), out / "dem", resume=True, log=log):
        log(line)
    progress.step(4, total, "TFM: from the patched bed (" + " ".join(TFM_ONLY) + ")", stream)
    for line in run_tfm(load_scene(SCENE, sets + TFM_ONLY, models=["tfm"]), out / "tfm", resume=True, log=log):
        log(line)
    progress.step(5, total, "compare: TFM against CFD-DEM against the reported measurements", stream)
    written = compare([out / "dem", out / "tfm"], ["seed-reported"], out / "compare",
                      command=f"spoutbed compare {out / 'dem'} {out / 'tfm'} --data seed-reported --out "
                              f"{out / 'compare'}", warn=lambda line: log(f"warning: {line}"))
    table = out / "compare" / "table.md"
    if table.exists():
        print(table.read_text())
    also = []
    if all((REFERENCE / run / "result.nc").exists() for run in REFERENCE_RUNS):
        progress.step(6, total, "reference: the committed zhao2008-slot runs (docs/runs), compared", stream)
        compare([REFERENCE / run for run in REFERENCE_RUNS], ["seed-reported"], out / "reference",
                command="spoutbed compare " + " ".join(f"docs/runs/{r}" for r in REFERENCE_RUNS)
                        + f" --data seed-reported --out {out / 'reference'}", warn=lambda line: log(f"warning: {line}"))
        also = [(REFERENCE_HEADING, REFERENCE_NOTE, out / "reference")]
    else:
        log("the committed reference runs (docs/runs) are not beside this installation; the report shows the demo only")
    progress.step(total, total, "report: one HTML page", stream)
    page = report(out / "compare", also=also)
    log(f"demo done: {len(written)} comparison files in {out / 'compare'}; report {page}")
    return page
