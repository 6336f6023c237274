"""The solids' convection at the surface of a packed bed (numerics.tfm_solids_convection): the packed
zhao2008-slot bed at d_m/d_p = 5 under a weak jet (the inlet raised to 0.05 of its velocity in
0.05 s and held, the first hold of `spoutbed spouting`), the scene as shipped otherwise.

With the advective form a node just above the bed surface, between cells of alpha_s 1e-7 to 0.05,
accelerates downwards far beyond gravity (its Galerkin convection takes the compression of the
denser cell below it; docs/tfm.md) and the run stops before t = 0.25 s with Newton failing at
the floor dt. With the skew-symmetric form the convection does no work on the discrete kinetic
energy (tests/tfm/test_phase_momentum.py) and the same 0.25 s run without a failed step, its
solids no faster than free fall from the bed's height allows.

About 2 CPU minutes per form on one core (validate).
"""
import math

import numpy as np
import pytest

from meshes.build import build_mesh
from studies.scene.meshing import geometry_of, mesh_spec_of
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params
from tfm.solver import TFMSolver, TFMStepError

pytestmark = pytest.mark.validate

WEAK_JET = ["numerics.mesh_ratio=5", "operating.inlet_schedule=[[0, 0], [0.05, 0.05], [0.4, 0.05]]",
            "numerics.end_time=0.25", "numerics.average_start=0.1"]
END = 0.25


def _run(convection):
    """(time reached, whether a step failed, steps with a cut, largest nodal |u_s| of any state)."""
    scene = load_scene("zhao2008-slot", WEAK_JET + [f"numerics.tfm_solids_convection={convection}"],
                       models=("tfm",))
    bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
    solver = TFMSolver(bundle.mesh, bundle.facet_tags, tfm_params(scene), gas_wall=scene.walls.gas)
    solver.patch_bed()
    dofs = solver.W.sub(1).collapse()[1]
    cut_steps, fastest, failed = 0, 0.0, False
    while solver.t < END - 1e-12:
        try:
            cut_steps += solver.step().cuts > 0
        except TFMStepError:
            failed = True
            break
        fastest = max(fastest, float(np.abs(solver.w_n.x.array[dofs]).max()))
    return solver.t, failed, cut_steps, fastest, solver.params


def test_advective_convection_runs_away_at_the_bed_surface():
    t, failed, _, _, _ = _run("advective")
    assert failed and t < END, "the advective form no longer fails here: the case tests nothing"


def test_skew_symmetric_convection_keeps_the_bed_surface():
    t, failed, cut_steps, fastest, params = _run("skew-symmetric")
    free_fall = math.sqrt(2.0 * params.gravity * params.bed_height)   # 1.4 m/s from the bed's top
    assert not failed and t == pytest.approx(END)
    assert cut_steps == 0
    assert fastest < free_fall
