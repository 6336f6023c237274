"""Newton's first iterate of a TFM step (TimeStepping.initial_guess, tfm.solver TFMSolver._first_iterate).

The extrapolated start w^n + dt (w^n - w^(n-1))/dt_(n-1) changes the work of a step, never its
answer: checked on a column of gas blown through a settling bed (the flow changes every step) that
- both starts converge to the same states (to the Newton tolerance),
- the extrapolated one takes fewer Newton iterations,
- a run restarted from a checkpoint starts its next step from the same iterate as the run that went
  on, bit for bit, and lands on the same state to the Newton tolerance (the last step's rate of
  change is in the checkpoint),
- a start whose residual is larger than that of w^n is not taken.
"""
import numpy as np
import pytest

from rectangles import rectangle_bundle
from tfm.params import Closures, GranularTemperatureAlgebraic, Inlet, TFMParams, TimeStepping, WallNoSlip
from tfm.run import load_checkpoint, save_checkpoint
from tfm.solver import TFMSolver

STEPS = 30


def column_params(initial_guess):
    return TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                     solids_wall=WallNoSlip(), inlet=Inlet(velocity=0.5, ramp_time=0.01),
                     time=TimeStepping(dt=1e-3, t_end=1.0, dt_min=1e-7, initial_guess=initial_guess),
                     initial_alpha_s=0.55, bed_height=0.03, element="P1-P1")


@pytest.fixture(scope="module")
def column():
    return rectangle_bundle(0.02, 0.06, 4, 12, inlet=True, outlet=True)


def run(column, initial_guess, steps=STEPS):
    solver = TFMSolver(column.mesh, column.facet_tags, column_params(initial_guess))
    solver.patch_bed()
    iterations = [solver.step().newton_iterations for _ in range(steps)]
    return solver, iterations


@pytest.fixture(scope="module")
def runs(column):
    return {guess: run(column, guess) for guess in ("last-step", "extrapolated")}


def test_both_starts_reach_the_same_states(runs):
    (plain, _), (extrapolated, _) = runs["last-step"], runs["extrapolated"]
    assert plain.t == pytest.approx(extrapolated.t, rel=1e-12)
    a, b = plain.w_n.x.array, extrapolated.w_n.x.array
    for name, dofs in (("alpha_s", plain._alpha_dofs), ("u_g", plain._velocity_dofs[0]),
                       ("u_s", plain._velocity_dofs[1])):
        scale = max(np.abs(a[dofs]).max(), 1e-3)
        print(f"\n{name}: largest difference {np.abs(a[dofs] - b[dofs]).max() / scale:.2e} of {scale:.3g}", end="")
        assert np.abs(a[dofs] - b[dofs]).max() <= 1e-6 * scale


def test_the_extrapolated_start_saves_newton_iterations(runs):
    plain, extrapolated = runs["last-step"][1], runs["extrapolated"][1]
    print(f"\nNewton iterations per step: last-step {plain}, extrapolated {extrapolated}")
    # the first step has no rate to extrapolate with: the same work there; once the start-up is over
    # (the last 20 steps: 3 iterations each from w^n) at least a tenth fewer (measured 15 %)
    assert extrapolated[0] == plain[0]
    assert sum(extrapolated[10:]) <= 0.9 * sum(plain[10:])


def test_a_restart_starts_its_next_step_as_the_run_went_on(column, tmp_path):
    """The checkpoint carries the last step's rate: the restarted solver's first Newton start is the
    running one's, bit for bit, and its step lands on the same state (to the Newton tolerance: the
    restart factorises afresh where the run reuses its LU). Without the rate it starts from w^n."""
    solver, _ = run(column, "extrapolated", steps=4)
    save_checkpoint(solver, tmp_path / "state.npz")
    again = TFMSolver(column.mesh, column.facet_tags, column_params("extrapolated"))
    load_checkpoint(again, tmp_path / "state.npz")
    again.c.dt.value = solver.c.dt.value = solver.dt
    np.testing.assert_array_equal(again._first_iterate(), solver._first_iterate())
    reports = [s.step() for s in (solver, again)]
    assert reports[0].newton_iterations == reports[1].newton_iterations
    scale = np.abs(solver.w_n.x.array).max()
    assert np.abs(again.w_n.x.array - solver.w_n.x.array).max() <= 1e-9 * scale
    with np.load(tmp_path / "state.npz") as data:
        arrays = {k: data[k] for k in data.files if k != "w_rate"}
    fresh = TFMSolver(column.mesh, column.facet_tags, column_params("extrapolated"))
    fresh.load_state(arrays)
    assert fresh._first_iterate() is None


def test_a_start_worse_than_the_last_state_is_not_taken(column):
    solver, _ = run(column, "extrapolated", steps=3)
    assert solver._first_iterate() is not None
    solver._rate = -50.0 * solver._rate / np.abs(solver._rate).max()   # a rate pointing far off
    assert solver._first_iterate() is None
