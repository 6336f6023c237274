"""The coupled TFM step (tfm/solver.py) and its driver (tfm/run.py) on small closed and open columns.

What is checked here, and against what:
- solids volume in a closed box (both element pairs, algebraic and transported Theta) is conserved to round-off by the coupled step (exact discrete
  identity of the DG0 upwind transport: interior fluxes cancel), with 0 <= alpha_s <= alpha_max
  (the negatives the Newton tolerance leaves removed conservatively) and Theta >= 0 at every step: 30 steps here, the 1000-step
  column is a validate run in test_coupled_physics.py.
- the adaptive step raises TFMStepError with the time and the floor in its message, keeping the last
  accepted state, when Newton cannot converge even at dt_min;
- tfm.run.TFMRecorder gives the time series and averages of a run, and a checkpoint restart
  reproduces the state (the time loop itself is the run driver's, tests/studies/driver/).
"""
import dataclasses

import numpy as np
import pytest

from rectangles import rectangle_bundle
from tfm.params import (Closures, GranularTemperatureAlgebraic, GranularTemperaturePDE, Inlet, TFMParams,
                        TimeStepping, WallNoSlip)
from tfm.run import TFMRecorder, load_checkpoint, sample_on_grid, save_checkpoint
from tfm.solver import BOUND_TOL, SOLIDS_SPEED_FACTOR, TFMSolver, TFMStepError

ALGEBRAIC = Closures(granular_temperature=GranularTemperatureAlgebraic())
TRANSPORTED = Closures(granular_temperature=GranularTemperaturePDE())


def settling_params(dt=1e-3, dt_min=1e-7, element="P2-P1", closures=ALGEBRAIC, transport="upwind"):
    return TFMParams(closures=closures, solids_wall=WallNoSlip(), time=TimeStepping(dt=dt, t_end=1.0, dt_min=dt_min),
                     initial_alpha_s=0.4, bed_height=0.03, element=element, solids_transport=transport)


@pytest.fixture(scope="module")
def box():
    return rectangle_bundle(0.02, 0.06, 4, 12)


@pytest.mark.parametrize("element, closures, transport", [("P2-P1", ALGEBRAIC, "upwind"), ("P1-P1", ALGEBRAIC, "upwind"),
                                                       ("P1-P1", TRANSPORTED, "upwind"), ("P1-P1", TRANSPORTED, "muscl")])
def test_closed_box_conserves_solids_and_stays_bounded(box, element, closures, transport):
    """The accepted states have alpha_s >= 0 exactly (tfm.positive_fraction removes the Newton
    tolerance's negatives conservatively), for first-order and limited transport."""
    solver = TFMSolver(box.mesh, box.facet_tags, settling_params(element=element, closures=closures,
                                                                 transport=transport))
    solver.patch_bed()
    volume = solver.alpha_values().sum()  # uniform crossed mesh: equal cell areas
    lo, hi, theta_lo, drift = 1.0, 0.0, 0.0, 0.0
    for _ in range(30):
        solver.step()
        a = solver.alpha_values()
        lo, hi = min(lo, a.min()), max(hi, a.max())
        theta_lo = min(theta_lo, solver.theta.x.array.min())
        drift = max(drift, abs(a.sum() - volume) / volume)
    print(f"\n{element} {closures.granular_temperature.effect}: 30 coupled steps to t = {solver.t:.4f} s: relative solids drift {drift:.1e}, "
          f"alpha_s in [{lo:.2e}, {hi:.5f}], min Theta {theta_lo:.1e}")
    assert drift < 1e-12
    assert lo >= 0.0 and hi <= 0.65
    assert theta_lo >= 0.0
    assert hi > 0.5  # the bed compacted


def test_step_failure_raises_with_state_kept(box):
    solver = TFMSolver(box.mesh, box.facet_tags, settling_params(dt=1e-3, dt_min=5e-4), newton_rtol=1e-30,
                       newton_atol=1e-300, newton_max_it=1)
    solver.patch_bed()
    before = solver.w_n.x.array.copy()
    with pytest.raises(TFMStepError, match=r"t = 0 s failed at dt = 0.0005 s \(floor dt_min = 0.0005 s\)"):
        solver.step()
    assert solver.t == 0.0
    np.testing.assert_array_equal(solver.w_n.x.array, before)


def test_solids_faster_than_anything_drives_them_are_rejected(box):
    """A trial state whose solids outrun SOLIDS_SPEED_FACTOR times the fastest gas and the free fall over
    the box (sqrt(2 g 0.06 m) = 1.085 m/s, the gas at rest) is refused as a step's result; just below, not."""
    solver = TFMSolver(box.mesh, box.facet_tags, settling_params())
    solver.patch_bed()
    bound = SOLIDS_SPEED_FACTOR * (2.0 * 9.81 * 0.06) ** 0.5
    solids = solver._velocity_dofs[1]
    solver.w.x.array[:] = solver.w_n.x.array
    solver.w.x.array[solids[1::2]] = 0.999 * bound
    assert solver._bounds_violation() is None
    solver.w.x.array[solids[1::2]] = 1.001 * bound
    why = solver._bounds_violation()
    assert why is not None and "beyond 2 x the fastest gas or free fall (2.17 m/s)" in why


def test_run_series_averages_and_restart(tmp_path):
    column = rectangle_bundle(0.02, 0.06, 4, 12, inlet=True, outlet=True)
    params = TFMParams(closures=ALGEBRAIC, solids_wall=WallNoSlip(), inlet=Inlet(velocity=0.5, ramp_time=0.01),
                       time=TimeStepping(dt=1e-3, t_end=1.0, dt_min=1e-7), initial_alpha_s=0.55, bed_height=0.03)
    ckpt = tmp_path / "state.npz"
    solver = TFMSolver(column.mesh, column.facet_tags, params)
    solver.patch_bed()
    recorder = TFMRecorder(solver)
    recorder.begin()
    series = {k: [] for k in ("t",) + recorder.names}
    while solver.t < 0.003 * (1 - 1e-12):
        solver.dt = min(solver.dt, 0.003 - solver.t)
        report = solver.step()
        for k, v in zip(series, (report.t,) + recorder.sample(report)):
            series[k].append(v)
        recorder.accumulate(report.dt)
    save_checkpoint(solver, ckpt, recorder.state())
    result = recorder.result(series)
    assert result.series["t"][-1] == pytest.approx(0.003)
    assert len(result.series["pressure_drop"]) == len(result.series["t"]) >= 3
    assert np.all(np.isfinite(result.series["pressure_drop"]))
    assert result.series["bed_height"][-1] == pytest.approx(0.03, rel=0.05)
    assert set(result.averages) == {"alpha_s", "theta", "u_s", "u_g", "p", "solids_viscosity_kinetic",
                                    "solids_viscosity_artificial"}   # no gas artificial viscosity with SUPG
    assert result.averages["alpha_s"].shape == (len(result.cell_centres),)
    grid = sample_on_grid(result.cell_centres, result.averages["alpha_s"], np.linspace(-0.009, 0.009, 5),
                          np.linspace(0.001, 0.059, 7))
    assert grid.shape == (7, 5) and np.all(np.isfinite(grid))
    # restart from the checkpoint: same state as the run's end
    again = TFMSolver(column.mesh, column.facet_tags, params)
    load_checkpoint(again, ckpt)
    assert again.t == pytest.approx(0.003)
    np.testing.assert_array_equal(again.w_n.x.array, result.solver.w_n.x.array)


def test_solids_on_the_inlet_do_not_throttle_the_inflow():
    """The inlet velocity is superficial (the gas comes through the open orifice): from a bed patched
    at alpha_s = 0.5 over the whole inlet floor, after a step of 1e-4 s the gas volume flux through
    the inlet, int_inlet alpha_g u_g.n ds, is -U W (hand value: the inflow the inlet prescribes) to
    the change of alpha_s on the inlet within the step (here below 1e-3); imposing U on the
    interstitial u_g gave (1 - 0.5) U W, less the wall corners' share. The imposed interstitial speed is
    U / 0.5 times W over the integral of the plug profile (P2 on 4 cells: zero at the two wall corners,
    whose quadratic basis functions carry h/6 each: W / (W - h/3) by hand)."""
    import ufl
    from dolfinx import fem
    from meshes import tags
    width, u_sup = 0.02, 0.5
    col = rectangle_bundle(width, 0.06, 4, 12, inlet=True, outlet=True)
    params = TFMParams(closures=ALGEBRAIC, solids_wall=WallNoSlip(), inlet=Inlet(velocity=u_sup),
                       time=TimeStepping(dt=1e-4, t_end=1.0, dt_min=1e-7), initial_alpha_s=0.5, bed_height=0.03)
    solver = TFMSolver(col.mesh, col.facet_tags, params)
    solver.patch_bed()
    ds = ufl.Measure("ds", domain=col.mesh, subdomain_data=col.facet_tags)
    gas_on_inlet = fem.assemble_scalar(fem.form((1 - ufl.split(solver.w_n)[3]) * ds(tags.INLET))) / width
    assert abs(gas_on_inlet - 0.5) < 1e-12
    solver.step()
    u_g, _, _, alpha_s = ufl.split(solver.w)
    flux = fem.assemble_scalar(fem.form((1 - alpha_s) * ufl.dot(u_g, ufl.FacetNormal(col.mesh)) * ds(tags.INLET)))
    print(f"\ninlet gas volume flux {flux:.6e} m2/s, prescribed {-u_sup * width:.6e}")
    assert abs(flux + u_sup * width) < 1e-3 * u_sup * width
    h = width / 4
    peak = solver._inlet_value.x.array[1::2].max()
    assert abs(peak - u_sup / 0.5 * width / (width - h / 3)) < 1e-9 * peak


def test_a_p1_inlet_one_cell_wide_is_refused():
    """P1-P1 on an inlet of one cell: both of its velocity dofs are shared with the no-slip floor, so
    no gas could enter; the solver says so instead of running a bed without a jet."""
    col = rectangle_bundle(0.02, 0.04, 5, 10, inlet=True, outlet=True, inlet_width=0.004)
    params = TFMParams(closures=ALGEBRAIC, solids_wall=WallNoSlip(), inlet=Inlet(velocity=1.0), element="P1-P1",
                       time=TimeStepping(dt=1e-4, t_end=1.0), initial_alpha_s=0.5, bed_height=0.02)
    with pytest.raises(ValueError, match="no gas could enter"):
        TFMSolver(col.mesh, col.facet_tags, params)
    TFMSolver(col.mesh, col.facet_tags, dataclasses.replace(params, element="P2-P1"))  # a midside dof: accepted


def test_gas_courant_bound_cuts_the_step_and_stops_below_the_floor(box):
    """TimeStepping.cfl_max: with u_g = (0, U) at every node, max |u_g|/h is U over the longest vertex
    distance of a cell (5 mm on this crossed 5 mm grid, computed here from the mesh), so a step of
    1e-3 s starts cut to cfl h / U; a bound needing less than dt_min stops with TFMStepError."""
    coords = box.mesh.geometry.x[:, :2]
    cells = [box.mesh.geometry.dofmap.links(k) for k in range(box.mesh.topology.index_map(2).size_local)]
    h = max(max(np.linalg.norm(coords[a] - coords[b]) for a in c for b in c) for c in cells)
    U, cfl = 10.0, 0.5
    base = settling_params(dt=1e-3, dt_min=1e-4)
    solver = TFMSolver(box.mesh, box.facet_tags,
                       dataclasses.replace(base, time=dataclasses.replace(base.time, cfl_max=cfl)))
    solver.patch_bed()
    u_dofs = solver.W.sub(0).collapse()[1]
    solver.w_n.x.array[np.asarray(u_dofs).reshape(-1, 2)[:, 1]] = U
    assert solver.gas_courant_rate() == pytest.approx(U / h, rel=1e-12)
    assert solver._courant_limited(1e-3) == pytest.approx(cfl * h / U, rel=1e-12)
    assert solver._courant_limited(1e-4) == 1e-4          # already below the bound: unchanged
    tight = TFMSolver(box.mesh, box.facet_tags,
                      dataclasses.replace(base, time=dataclasses.replace(base.time, cfl_max=1e-3)))
    tight.w_n.x.array[:] = solver.w_n.x.array
    with pytest.raises(TFMStepError, match="gas CFL bound"):
        tight.step()
