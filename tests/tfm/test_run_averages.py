"""tfm.run's averaged solids velocity at the CG1 nodes: the nodal solids fraction is the cells'
area-weighted mean around each node (the lumped L2 projection of DG0 onto CG1), and the phase-weighted
velocity <alpha_i u_s>/<alpha_i> is weighted by it and by the step lengths."""
import numpy as np
import pytest

from rectangles import rectangle_bundle
from tfm.params import Closures, GranularTemperatureAlgebraic, TFMParams, TimeStepping, WallNoSlip
from tfm.run import TFMRecorder
from tfm.solver import TFMSolver


@pytest.fixture(scope="module")
def recorder():
    column = rectangle_bundle(0.02, 0.06, 4, 12, diagonal="right")
    z = column.mesh.geometry.x[:, 1]
    z[:] = 0.06 * (z / 0.06) ** 1.5      # rows of different heights: cells of different areas
    params = TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                       solids_wall=WallNoSlip(), time=TimeStepping(dt=1e-3, t_end=1.0, dt_min=1e-7),
                       initial_alpha_s=0.4, bed_height=0.03, element="P1-P1")
    solver = TFMSolver(column.mesh, column.facet_tags, params)
    solver.patch_bed()
    return TFMRecorder(solver)


def _cells_and_areas(Q1):
    """CG1 dofs of each cell and the cell areas, from the dofs' coordinates."""
    mesh = Q1.mesh
    n = mesh.topology.index_map(mesh.topology.dim).size_local
    dofs = np.array([Q1.dofmap.cell_dofs(c) for c in range(n)])
    xy = Q1.tabulate_dof_coordinates()[:, :2][dofs]
    e1, e2 = xy[:, 1] - xy[:, 0], xy[:, 2] - xy[:, 0]
    return dofs, 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


def _set_state(solver, alpha, u_z):
    """The accepted state's alpha_s (per cell) and a vertical solids velocity u_z(x, z)."""
    solver.w_n.x.array[solver._alpha_dofs] = alpha
    solver.w_n.sub(1).interpolate(lambda x: np.vstack([0.0 * x[0], u_z(x)]))
    solver.w_n.x.scatter_forward()


def _expected_node_alpha(dofs, area, alpha, nodes):
    weight = np.bincount(dofs.ravel(), weights=np.repeat(area, 3), minlength=nodes)
    return np.bincount(dofs.ravel(), weights=np.repeat(area * alpha, 3), minlength=nodes) / weight


def test_nodal_fraction_is_the_area_weighted_mean_of_the_cells_around_the_node(recorder):
    solver, diag = recorder.solver, recorder.diagnostics
    dofs, area = _cells_and_areas(diag.Q1)
    centre = diag.Q1.tabulate_dof_coordinates()[:, :2][dofs].mean(axis=1)
    alpha = 0.1 + 3.0 * (centre[:, 0] + 0.01) ** 2 + 2.0 * centre[:, 1]     # varies cell to cell
    _set_state(solver, alpha, lambda x: 0.0 * x[0])
    got = diag.node_alpha()
    np.testing.assert_allclose(got, _expected_node_alpha(dofs, area, alpha, len(got)), rtol=1e-12)


def test_phase_weighted_nodal_velocity_weights_by_nodal_fraction_and_step(recorder):
    """Two states of different alpha_s and u_s, held for 1 and 3 time units."""
    solver, diag = recorder.solver, recorder.diagnostics
    dofs, area = _cells_and_areas(diag.Q1)
    nodes = diag.Q1.tabulate_dof_coordinates()[:, :2]
    centre = nodes[dofs].mean(axis=1)
    states = [(0.05 + 5.0 * centre[:, 1], lambda x: 1.0 - (x[0] / 0.01) ** 2, 1.0),
              (0.6 - 8.0 * centre[:, 1], lambda x: 0.2 + 3.0 * x[1], 3.0)]
    recorder.sums, recorder.weight = None, 0.0
    num = np.zeros(len(nodes))
    den = np.zeros(len(nodes))
    for alpha, u_z, weight in states:
        _set_state(solver, alpha, u_z)
        recorder.accumulate(weight)
        a_node = _expected_node_alpha(dofs, area, alpha, len(nodes))
        num += weight * a_node * u_z(nodes.T)
        den += weight * a_node
    favre = recorder.result({}).favre["u_s_node"].reshape(-1, 2)
    np.testing.assert_allclose(favre[:, 1], num / den, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(favre[:, 0], 0.0, atol=1e-12)
    # the plain time average of the nodal velocity differs by far more than that tolerance
    plain = sum(w * u_z(nodes.T) for _, u_z, w in states) / 4.0
    assert np.max(np.abs(plain - num / den)) > 0.1


def test_sums_of_a_checkpoint_without_the_nodal_fields_keep_the_cell_velocity(recorder):
    """Sums saved before the nodal fields existed (a checkpoint of older code: no alpha_s_node,
    alpha_s_node_u_s) resume as they are: later steps add to the fields they have and no others, the
    result has the cell-centre Favre velocity and no nodal one, and that cell velocity is the
    alpha_s-weighted mean of the two states computed here (so the resumed run's averages stay one
    consistent kind)."""
    solver, diag = recorder.solver, recorder.diagnostics
    dofs, _ = _cells_and_areas(diag.Q1)
    centre = diag.Q1.tabulate_dof_coordinates()[:, :2][dofs].mean(axis=1)
    first, second = 0.1 + 4.0 * centre[:, 1], 0.5 - 3.0 * centre[:, 1]
    recorder.sums, recorder.weight = None, 0.0
    _set_state(solver, first, lambda x: 0.5 + 0.0 * x[0])
    recorder.accumulate(2.0)
    saved = recorder.state()
    old = {k: v for k, v in saved.items() if not k.startswith("rec.sum.alpha_s_node")}
    assert len(old) == len(saved) - 2
    recorder.load(old)
    _set_state(solver, second, lambda x: 2.0 + 0.0 * x[0])
    recorder.accumulate(1.0)
    assert "alpha_s_node" not in recorder.sums and "alpha_s_node_u_s" not in recorder.sums
    favre = recorder.result({}).favre
    assert "u_s_node" not in favre
    want = (2.0 * first * 0.5 + 1.0 * second * 2.0) / (2.0 * first + 1.0 * second)
    np.testing.assert_allclose(favre["u_s"].reshape(-1, 2)[: len(want), 1], want, rtol=1e-10)
