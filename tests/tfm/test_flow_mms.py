"""Manufactured solution of the phase momentum operator (tfm/phase_momentum.py) on Taylor-Hood P2-P1.

Steady gas momentum with a non-uniform volume fraction, drag against resting solids and the
divergence-form convection, on the unit square (rho = 1, mu = 0.1, beta = 5):
  alpha = 0.7 + 0.2 sin(pi x) cos(pi y)
  u = (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y))   (zero on the boundary)
  p = cos(pi x) cos(pi y)
The source terms f and g = div(alpha u) follow from the exact fields by UFL differentiation.
Expected orders in h: |u|_L2 3, |u|_H1 2, |p|_L2 2 (mean removed; p pinned at a corner).
"""
import math

import numpy as np
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import NonlinearProblem
from dolfinx.nls.petsc import NewtonSolver
from mpi4py import MPI
from petsc4py import PETSc

from tfm.phase_momentum import gas_stress, phase_continuity_residual, phase_momentum_residual

RHO, MU, BETA = 1.0, 0.1, 5.0


def exact_fields(x):
    pi = math.pi
    alpha = 0.7 + 0.2 * ufl.sin(pi * x[0]) * ufl.cos(pi * x[1])
    u = ufl.as_vector((ufl.sin(pi * x[0]) ** 2 * ufl.sin(2 * pi * x[1]),
                       -ufl.sin(2 * pi * x[0]) * ufl.sin(pi * x[1]) ** 2))
    p = ufl.cos(pi * x[0]) * ufl.cos(pi * x[1])
    return alpha, u, p


def solve_on(n):
    m = mesh.create_unit_square(MPI.COMM_WORLD, n, n)
    cell = m.ufl_cell()
    W = fem.FunctionSpace(m, ufl.MixedElement([ufl.VectorElement("CG", cell, 2), ufl.FiniteElement("CG", cell, 1)]))
    x = ufl.SpatialCoordinate(m)
    alpha, u_e, p_e = exact_fields(x)
    rho, mu, beta = (fem.Constant(m, PETSc.ScalarType(c)) for c in (RHO, MU, BETA))
    zero = fem.Constant(m, PETSc.ScalarType((0.0, 0.0)))

    # f = the exact momentum operator, g = div(alpha u): the strong forms of the equations
    f = (ufl.div(alpha * rho * ufl.outer(u_e, u_e)) - ufl.div(gas_stress(alpha, mu, u_e))
         + alpha * ufl.grad(p_e) + beta * u_e)
    g = ufl.div(alpha * u_e)

    w = fem.Function(W)
    u, p = ufl.split(w)
    v, q = ufl.TestFunctions(W)
    dx = ufl.dx(metadata={"quadrature_degree": 8})
    F = (phase_momentum_residual(u, v, p, alpha, rho, gas_stress(alpha, mu, u), beta, zero, zero, dx=dx)
         - ufl.inner(f, v) * dx
         + phase_continuity_residual(u, q, alpha, dx=dx) - g * q * dx)

    fdim = m.topology.dim - 1
    facets = mesh.locate_entities_boundary(m, fdim, lambda X: np.full(X.shape[1], True))
    V, _ = W.sub(0).collapse()
    Q, _ = W.sub(1).collapse()
    u_bc = fem.Function(V)
    p_bc = fem.Function(Q)
    p_bc.x.array[:] = 1.0  # p_e(0, 0)
    corner = fem.locate_dofs_geometrical((W.sub(1), Q), lambda X: np.isclose(X[0], 0.0) & np.isclose(X[1], 0.0))
    bcs = [fem.dirichletbc(u_bc, fem.locate_dofs_topological((W.sub(0), V), fdim, facets), W.sub(0)),
           fem.dirichletbc(p_bc, corner, W.sub(1))]

    problem = NonlinearProblem(F, w, bcs=bcs)
    solver = NewtonSolver(m.comm, problem)
    solver.rtol, solver.atol, solver.max_it = 1e-12, 1e-13, 12
    ksp = solver.krylov_solver
    ksp.setType("preonly")
    ksp.getPC().setType("lu")
    iterations, converged = solver.solve(w)
    assert converged

    u_h, p_h = w.split()
    dxq = ufl.dx(metadata={"quadrature_degree": 8})
    e_u = u_h - u_e
    e_p = p_h - p_e

    def integral(expr):
        return m.comm.allreduce(fem.assemble_scalar(fem.form(expr * dxq)), op=MPI.SUM)

    l2_u = math.sqrt(integral(ufl.inner(e_u, e_u)))
    h1_u = math.sqrt(integral(ufl.inner(ufl.grad(e_u), ufl.grad(e_u))))
    l2_p = math.sqrt(integral(e_p ** 2) - integral(e_p) ** 2)  # |Omega| = 1
    return l2_u, h1_u, l2_p, iterations


def test_phase_momentum_taylor_hood_orders():
    ns = [4, 8, 16, 32]
    errors = np.array([solve_on(n)[:3] for n in ns])
    rates = np.log2(errors[:-1] / errors[1:])
    print("\nMMS phase momentum, P2-P1, N =", ns)
    for name, col in zip(("|u|L2", "|u|H1", "|p|L2"), range(3)):
        print(f"{name}: errors {['%.3e' % e for e in errors[:, col]]}, orders {['%.3f' % r for r in rates[:, col]]}")
    for col, expected in enumerate((3.0, 2.0, 2.0)):
        assert abs(rates[-1, col] - expected) < 0.2, (col, rates[:, col])
