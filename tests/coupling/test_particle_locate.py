"""Locating particle centres in cells and interpolating gas fields at them (numba)."""
import numpy as np
import pytest
from dolfinx import fem

from coupling import interpolate as ip
from coupling.particle_locate import build_cell_geometry, locate
from meshes.rectangle import tagged_rectangle


@pytest.fixture(scope="module")
def setup():
    msh, _ = tagged_rectangle(0.1, 0.2, 7, 9)
    nc = msh.topology.index_map(2).size_local
    geom = build_cell_geometry(msh)
    V = fem.VectorFunctionSpace(msh, ("CG", 2))
    Q = fem.FunctionSpace(msh, ("CG", 1))
    D0 = fem.FunctionSpace(msh, ("DG", 0))
    return msh, geom, V, Q, D0, ip.cell_dofs(V, Q, D0, nc)


def _points(n, seed=0):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-0.05, 0.05, n), rng.uniform(0, 0.01, n), rng.uniform(0, 0.2, n)])


def test_every_point_inside_is_located_in_a_cell_that_holds_it(setup):
    _, geom, *_ = setup
    pts = _points(5000)
    cells, lam = locate(geom, pts)
    assert np.all(cells >= 0)
    assert lam.min() > -1e-10 and np.allclose(lam.sum(axis=1), 1.0)
    outside = np.array([[0.2, 0.0, 0.1], [0.0, 0.0, -0.01]])
    assert np.all(locate(geom, outside)[0] == -1)


def test_p2_velocity_vorticity_and_pressure_gradient_are_exact_for_their_polynomials(setup):
    _, geom, V, Q, _, dofs = setup
    u = fem.Function(V)
    u.interpolate(lambda x: np.stack([x[0] ** 2 + 3 * x[1] * x[0], x[1] ** 2 - x[0] * x[1] + 1]))
    p = fem.Function(Q)
    p.interpolate(lambda x: 2 * x[0] - 5 * x[1])
    pts = _points(1000, 1)
    cells, lam = locate(geom, pts)
    x, z = pts[:, 0], pts[:, 2]
    out = np.empty((1000, 2))
    ip.velocity_at(cells, lam, u.x.array, dofs.vel, 2, out)
    assert np.abs(out[:, 0] - (x ** 2 + 3 * z * x)).max() < 1e-12
    assert np.abs(out[:, 1] - (z ** 2 - x * z + 1)).max() < 1e-12
    w = np.empty(1000)
    ip.vorticity_at(cells, lam, u.x.array, dofs.vel, geom.grad, 2, w)
    assert np.abs(w - (3 * x + z)).max() < 1e-10          # du_x/dz - du_z/dx = 3x - (-z)
    g = np.empty((geom.n_cells, 2))
    ip.cell_gradient_p1(p.x.array, dofs.p, geom.grad, g)
    assert np.abs(g - [2.0, -5.0]).max() < 1e-10


def test_cell_mean_of_p2_velocity_equals_its_integral(setup):
    msh, geom, V, _, D0, dofs = setup
    import ufl
    u = fem.Function(V)
    u.interpolate(lambda x: np.stack([np.sin(30 * x[0]) + x[1] ** 2, x[0] * x[1]]))
    mean = np.empty((geom.n_cells, 2))
    ip.cell_mean_velocity(u.x.array, dofs.vel, 2, mean)
    w = ufl.TestFunction(D0)
    for k in range(2):
        integ = fem.petsc.assemble_vector(fem.form(u[k] * w * ufl.dx)).array
        assert np.allclose(ip.from_dg0(dofs, integ) / geom.area, mean[:, k], rtol=1e-12, atol=1e-14)
