"""The TFM Jacobian assembled by coupling.fem.fast_assembly (serial runs, tfm.solver._NewtonProblem)
against dolfinx's assemble_matrix of the same UFL derivative.

What is checked here, and against what:
- on a P1-P1 jet column with Johnson-Jackson walls, two steps in (u_s and alpha_s non-trivial, so
  the upwind flux couples alpha_s to both alpha_s and u_s across the facets), the fast Jacobian
  equals dolfinx's entry by entry to 1e-12 of its largest entry, dolfinx's entries outside the
  fast pattern (the undeclared interior-facet blocks) are all zero, and the fast pattern is smaller;
- the same steps run with the fast Jacobian and with dolfinx's (the fast path switched off) give the
  same fields to 1e-8 of each field's largest value, with the same dt and Newton iteration counts.
"""
import numpy as np
import pytest
from dolfinx.fem.petsc import assemble_matrix

import tfm.solver as solver_module
from rectangles import rectangle_bundle
from tfm.params import Closures, GranularTemperatureAlgebraic, Inlet, TFMParams, TimeStepping, WallJohnsonJackson
from tfm.solver import GAS_VELOCITY, PRESSURE, SOLIDS_FRACTION, SOLIDS_VELOCITY, TFMSolver

STEPS = 4


def _jet_solver():
    """A 0.02 x 0.04 m column, 0.006 m jet at 2 m/s into a bed of alpha_s = 0.55 below 0.02 m."""
    column = rectangle_bundle(0.02, 0.04, 4, 8, inlet=True, outlet=True, inlet_width=0.006)
    params = TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                       solids_wall=WallJohnsonJackson(), inlet=Inlet(velocity=2.0, ramp_time=0.002),
                       time=TimeStepping(dt=5e-4, t_end=1.0), initial_alpha_s=0.55, bed_height=0.02,
                       element="P1-P1")
    solver = TFMSolver(column.mesh, column.facet_tags, params)
    solver.patch_bed()
    return solver


def _entries(A):
    """{(row, col): value} of an assembled PETSc matrix."""
    indptr, indices, values = A.getValuesCSR()
    rows = np.repeat(np.arange(indptr.size - 1), np.diff(indptr))
    return dict(zip(zip(rows.tolist(), indices.tolist()), values.tolist()))


def test_fast_jacobian_equals_dolfinx_after_steps():
    solver = _jet_solver()
    problem = solver._problem
    assert problem.fast is not None
    assert solver._snes.getJacobian()[0].handle == problem.fast.A.handle
    for _ in range(2):
        solver.step()
    u_s = solver.sub_function(SOLIDS_VELOCITY).x.array
    assert np.abs(u_s).max() > 1e-6   # the solids move: the facet flux depends on u_s
    problem.fast.assemble()
    ref = assemble_matrix(problem.a, bcs=solver.bcs)
    ref.assemble()
    mine, theirs = _entries(problem.fast.A), _entries(ref)
    scale = max(abs(x) for x in theirs.values())
    assert set(mine) <= set(theirs)
    assert max(abs(mine.get(k, 0.0) - x) for k, x in theirs.items()) <= 1e-12 * scale
    assert len(mine) < 0.8 * len(theirs)


def _run(monkeypatch, fast):
    """STEPS steps of the jet column; (fields per sub-space, reports)."""
    with monkeypatch.context() as m:
        if not fast:
            m.setattr(solver_module, "fast_assembly_supported", lambda form, **kw: False)
        solver = _jet_solver()
        assert (solver._problem.fast is not None) == fast
        reports = [solver.step() for _ in range(STEPS)]
    fields = {i: solver.sub_function(i, "old").x.array.copy()
              for i in (GAS_VELOCITY, SOLIDS_VELOCITY, PRESSURE, SOLIDS_FRACTION)}
    return fields, reports


def test_fast_and_dolfinx_jacobians_give_the_same_steps(monkeypatch):
    fast_fields, fast_reports = _run(monkeypatch, fast=True)
    ref_fields, ref_reports = _run(monkeypatch, fast=False)
    assert [(r.dt, r.newton_iterations) for r in fast_reports] == [(r.dt, r.newton_iterations) for r in ref_reports]
    assert fast_reports[-1].t == pytest.approx(ref_reports[-1].t, rel=1e-14)
    for i, ref in ref_fields.items():
        assert np.abs(ref).max() > 0.0
        assert np.abs(fast_fields[i] - ref).max() <= 1e-8 * np.abs(ref).max(), f"sub-space {i}"
