"""The momentum the particles receive through drag equals the momentum the gas loses (round-off)."""
import numpy as np
import pytest
import ufl
from dolfinx import fem

from coupling import interpolate as ip
from coupling.closures.drag import jit_law, law_for
from coupling.momentum_exchange import DragExchange
from coupling.particle_locate import build_cell_geometry, locate
from meshes.rectangle import tagged_rectangle
from coupling.void_fraction import particle_volumes, raw_void_fraction

DEPTH = 0.01


@pytest.mark.parametrize("model", ["A", "B"])
def test_drag_reaction_summed_to_cells_balances_particle_forces(model):
    msh, _ = tagged_rectangle(0.05, 0.08, 6, 9)
    geom = build_cell_geometry(msh)
    V = fem.VectorFunctionSpace(msh, ("CG", 2))
    D0 = fem.FunctionSpace(msh, ("DG", 0))
    D0v = fem.VectorFunctionSpace(msh, ("DG", 0))
    dofs = ip.cell_dofs(V, fem.FunctionSpace(msh, ("CG", 1)), D0, geom.n_cells)
    rng = np.random.default_rng(3)
    n = 400
    x = np.column_stack([rng.uniform(-0.025, 0.025, n), rng.uniform(0, DEPTH, n), rng.uniform(0, 0.08, n)])
    v = rng.normal(size=(n, 3))
    r = np.full(n, 1e-3)
    u = fem.Function(V)
    u.x.array[:] = rng.normal(size=u.x.array.size) * 3.0
    cells, _ = locate(geom, x)
    eps = np.clip(raw_void_fraction(cells, particle_volumes(r), geom.area, DEPTH), 0.35, 1.0)
    eps_p = eps[cells]
    ex = DragExchange("drag-gidaspow", model, geom.area * DEPTH, 1.225, 1.8e-5)
    u_cell = np.empty((geom.n_cells, 2))
    ip.cell_mean_velocity(u.x.array, dofs.vel, 2, u_cell)
    K = ex.coefficients(cells, eps_p, u_cell, v, r)
    F = ex.forces(cells, K, u_cell, v)
    beta, beta_us = ex.cell_fields(cells, K, v)
    b, bu = fem.Function(D0), fem.Function(D0v)
    b.x.array[:] = ip.to_dg0(dofs, beta)
    bu.x.array[:] = ip.to_dg0(dofs, beta_us).reshape(-1)
    for k, comp in ((0, 0), (1, 2)):
        gas_loss = fem.assemble_scalar(fem.form(DEPTH * (b * u[k] - bu[k]) * ufl.dx))
        given = F[:, comp].sum()
        assert abs(gas_loss - given) <= 1e-12 * np.abs(F[:, comp]).sum()
    # convention of coupling.closures.drag: F = beta V_p (u_g - u_s) / alpha_s (and / eps in model B)
    i = 7
    e = eps_p[i]
    slip = np.array([u_cell[cells[i], 0], 0.0, u_cell[cells[i], 1]]) - v[i]
    beta_i = jit_law(law_for("drag-gidaspow"))(e, np.linalg.norm(slip), 2e-3, 1.225, 1.8e-5)
    expect = beta_i * particle_volumes(r[i]) / (1 - e) * slip / (e if model == "B" else 1.0)
    assert np.allclose(F[i], expect, rtol=1e-12)
