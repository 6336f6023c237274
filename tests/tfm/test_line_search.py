"""Newton's two tries (tfm.solver.LINE_SEARCHES): the packed zhao2008-slot bed under a weak jet,
where full steps checked for decrease (monotone) end the solve and cut dt, converges with unchecked
full steps; the choice survives a checkpoint; a line search the user chooses (PETSc's bt) searches
along the Newton direction from Newton's iterate."""
import numpy as np
import pytest
from petsc4py import PETSc

from meshes.build import build_mesh
from studies.scene.meshing import geometry_of, mesh_spec_of
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params
from tfm import solver as tfm_solver
from tfm.solver import TFMSolver

WEAK_JET = ["numerics.mesh_ratio=8", "operating.inlet_schedule=[[0, 0], [0.05, 0.15]]",
            "numerics.end_time=0.1", "numerics.average_start=0.05"]
STEPS = 16


def _solver(monotone_only=False):
    scene = load_scene("zhao2008-slot", WEAK_JET, models=("tfm",))
    bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
    solver = TFMSolver(bundle.mesh, bundle.facet_tags, tfm_params(scene), gas_wall=scene.walls.gas)
    solver.patch_bed()
    if monotone_only:     # unchecked full steps "failed just now": never tried within the run
        solver._search_failed_at = {"basic": 0}
    return solver


@pytest.fixture(scope="module")
def stepped():
    """(solver with both tries, its cuts), (monotone try only, its cuts) after STEPS steps."""
    out = []
    for only in (False, True):
        s = _solver(monotone_only=only)
        if only:
            s_backoff, tfm_solver.SEARCH_BACKOFF = tfm_solver.SEARCH_BACKOFF, 10 ** 9
        try:
            cuts = sum(s.step().cuts for _ in range(STEPS))
        finally:
            if only:
                tfm_solver.SEARCH_BACKOFF = s_backoff
        out.append((s, cuts))
    return out


def test_unchecked_full_steps_take_over_where_the_monotone_try_cuts_dt(stepped):
    (both, cuts), (monotone_only, monotone_cuts) = stepped
    assert monotone_cuts >= 1, "the case no longer shows the monotone try failing: it tests nothing"
    assert cuts < monotone_cuts
    assert both.line_search == "basic" and both.line_search_switches >= 1
    assert monotone_only.line_search == tfm_solver.LINE_SEARCHES[0] and monotone_only.line_search_switches == 0
    # both paths solve the same steps to the Newton tolerance: the states differ by the time
    # steps the cuts changed, not by a solver failing quietly
    assert np.all(np.isfinite(both.w.x.array))
    a = both.alpha_values()
    assert a.min() >= -tfm_solver.BOUND_TOL and a.max() <= both.params.particles.alpha_max + tfm_solver.OVERPACK_TOL


def test_backtracking_tries_points_between_the_iterate_and_the_full_step():
    """With the user's ``-tfm_snes_linesearch_type bt`` (docs/petsc-options.md) PETSc tries
    W = X - lambda Y with lambda shrinking by 0.1..0.5 per try, all from the Newton iterate X at
    which the Jacobian was formed. The residual callback writes every trial into the solver's state,
    so X must be a vector of its own: were it the state itself, each trial would move the base point
    (distances 1, 1.1, 1.11 ... of |Y| from X) and backtracking could never succeed (as until
    2026-12-24). Records the first step's F and J points and checks every Newton iteration that
    tried more than one point."""
    options = PETSc.Options()
    options["tfm_snes_linesearch_type"] = "bt"
    try:
        solver = _solver()
    finally:
        options.delValue("tfm_snes_linesearch_type")
    calls = []
    residual, jacobian = solver._problem.F, solver._problem.J

    def F(snes, x, b):
        calls.append(("F", x.array.copy()))
        return residual(snes, x, b)

    def J(snes, x, A, P):
        calls.append(("J", x.array.copy()))
        return jacobian(snes, x, A, P)

    snes = solver._snes_with(solver.line_search)
    snes.setFunction(F, solver._b)
    snes.setJacobian(J, solver._A, solver._P)
    solver.step()
    searches, base = [], None
    for kind, x in calls:
        if kind == "J":
            base = x
            searches.append([])
        elif base is not None:
            searches[-1].append(np.linalg.norm(x - base))
    backtracked = [d for d in searches if len(d) > 1]
    assert backtracked, "no Newton iteration of the step backtracked: the check tests nothing"
    for distances in backtracked:
        assert distances[0] > 0.0
        ratios = np.array(distances[1:]) / np.array(distances[:-1])
        assert np.all(ratios <= 0.5 * (1 + 1e-9)) and np.all(ratios >= 0.1 * (1 - 1e-9)), ratios


def test_the_line_search_state_is_checkpointed(stepped):
    (both, _), _ = stepped
    arrays = both.state_arrays()
    kept = (both.line_search, both._accepted_total, dict(both._search_failed_at))
    first = tfm_solver.LINE_SEARCHES[0]
    both.line_search, both._accepted_total, both._search_failed_at = first, 0, {}
    both.load_state(arrays)
    assert (both.line_search, both._accepted_total, both._search_failed_at.get(first, -tfm_solver.SEARCH_BACKOFF)) == \
        (kept[0], kept[1], kept[2].get(first, -tfm_solver.SEARCH_BACKOFF))


def test_a_run_resumed_with_full_steps_steps_on():
    """A checkpoint taken while unchecked full steps were in use loads into a fresh solver, which
    has made only the monotone try's solver, and steps on (the Newton solver of the other search is made at
    its first use)."""
    first = _solver()
    for _ in range(4):
        first.step()
    assert first.line_search == "basic"
    arrays = first.state_arrays()
    resumed = _solver()
    resumed.load_state(arrays)
    assert resumed.line_search == "basic"
    report = resumed.step()
    first_report = first.step()
    assert report.t == pytest.approx(first_report.t, rel=1e-14)
    assert np.max(np.abs(resumed.w.x.array - first.w.x.array)) <= 1e-8 * np.max(np.abs(first.w.x.array))
