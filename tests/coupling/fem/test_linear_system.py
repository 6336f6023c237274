"""coupling/fem/linear_system.py: A and b of a(u, v) = L(v) with Dirichlet conditions, assembled by
fast_assembly where the forms qualify and by dolfinx otherwise, equal to dolfinx's own sequence
(assemble_matrix with the conditions, assemble_vector, apply_lifting, set_bc) and to each other,
again after the coefficients change."""
import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, set_bc
from mpi4py import MPI

from coupling.fem.linear_system import LinearSystem


def _problem():
    """An advection-diffusion-reaction form of P1 on the unit square with a coefficient c (P1) in
    every term, u = 1 + x on the left side."""
    msh = mesh.create_unit_square(MPI.COMM_WORLD, 6, 5)
    V = fem.FunctionSpace(msh, ("Lagrange", 1))
    c = fem.Function(V)
    c.interpolate(lambda x: 1.0 + x[0] * x[1])
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    a = (c * ufl.dot(ufl.grad(u), ufl.grad(v)) + c ** 2 * u.dx(0) * v + 3.0 * c * u * v) * ufl.dx
    L = c * v * ufl.dx + c * v * ufl.ds
    g = fem.Function(V)
    g.interpolate(lambda x: 1.0 + x[0])
    bc = fem.dirichletbc(g, fem.locate_dofs_geometrical(V, lambda x: np.isclose(x[0], 0.0)))
    return a, L, [bc], c


def _reference(system):
    A = assemble_matrix(system.a, bcs=system.bcs)
    A.assemble()
    b = assemble_vector(system.L)
    apply_lifting(b, [system.a], [system.bcs])
    set_bc(b, system.bcs)
    return A, b


@pytest.mark.parametrize("fast", [True, False])
def test_the_system_is_dolfinx_s_before_and_after_the_coefficient_changes(fast):
    a, L, bcs, c = _problem()
    system = LinearSystem(a, L, bcs, fast=fast)
    assert (system.fast is not None) == (fast and MPI.COMM_WORLD.size == 1)
    assert (system.fast_b is not None) == (system.fast is not None)
    for scale in (1.0, 2.5):
        c.x.array[:] *= scale
        A, b = system.assemble()
        A_ref, b_ref = _reference(system)
        dense, dense_ref = A[:, :], A_ref[:, :]
        assert np.abs(dense - dense_ref).max() <= 1e-13 * np.abs(dense_ref).max()
        assert np.abs(b.array - b_ref.array).max() <= 1e-13 * np.abs(b_ref.array).max()
        assert np.abs(b_ref.array).max() > 0.0 and np.abs(dense_ref).max() > 0.0


def test_the_fast_and_the_dolfinx_systems_solve_alike():
    """The solution through each path, by one LU, the same to round-off, the Dirichlet values held."""
    from petsc4py import PETSc
    a, L, bcs, _ = _problem()
    solutions = []
    for fast in (True, False):
        A, b = LinearSystem(a, L, bcs, fast=fast).assemble()
        ksp = PETSc.KSP().create(MPI.COMM_WORLD)
        ksp.setOperators(A)
        ksp.setType("preonly")
        ksp.getPC().setType("lu")
        x = b.duplicate()
        ksp.solve(b, x)
        solutions.append(x.array.copy())
    assert np.abs(solutions[0] - solutions[1]).max() <= 1e-12 * np.abs(solutions[1]).max()
    dofs = bcs[0].dof_indices()[0]
    assert np.allclose(solutions[0][dofs], bcs[0].g.x.array[dofs])
