"""coupling/fem/facet_block_pattern.py: dolfinx's assembler into a pattern with only the declared
facet blocks (the TFM Jacobian's in MPI runs)."""
import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import assemble_matrix, create_matrix
from mpi4py import MPI

from coupling.fem.facet_block_pattern import check_dropped, facet_block_matrix
from tfm.solver import SOLIDS_FLUX_BLOCKS, SOLIDS_FRACTION, SOLIDS_VELOCITY, mixed_space


def _form(extra_block=False):
    """A form on the TFM's mixed space whose facet integral couples alpha_s rows to alpha_s and u_s
    (an upwind-like flux); with ``extra_block`` also alpha_s rows to the pressure gradient (a block
    outside the declared ones: the gradient of the neighbour cell's far-vertex pressure basis
    function is not zero on the facet, where that function itself is)."""
    m = mesh.create_unit_square(MPI.COMM_WORLD, 6, 6)
    W = mixed_space(m, 1)
    u, v = ufl.TrialFunctions(W), ufl.TestFunctions(W)
    n = ufl.FacetNormal(m)
    a_s, q, u_s = u[SOLIDS_FRACTION], v[SOLIDS_FRACTION], u[SOLIDS_VELOCITY]
    cells = (ufl.inner(ufl.grad(u[0]), ufl.grad(v[0])) + ufl.inner(u_s, v[1]) + u[2] * v[2] + a_s * q) * ufl.dx
    facets = ufl.jump(q) * (ufl.avg(a_s) + ufl.dot(ufl.avg(u_s), n("+"))) * ufl.dS
    if extra_block:
        facets += ufl.jump(q) * ufl.dot(ufl.avg(ufl.grad(u[2])), n("+")) * ufl.dS
    return fem.form(cells + facets)


def _products(A, B):
    x = B.createVecRight()
    x.setArray(np.linspace(0.3, 1.7, x.getLocalSize()))
    y_a, y_b = A.createVecLeft(), B.createVecLeft()
    A.mult(x, y_a)
    B.mult(x, y_b)
    return y_a.array, y_b.array


def test_same_matrix_with_fewer_nonzeros():
    """The facet-block matrix acts as dolfinx's to round-off and holds fewer entries (dolfinx couples
    every field of the two cells of a facet)."""
    a = _form()
    A = facet_block_matrix(a, SOLIDS_FLUX_BLOCKS)
    assemble_matrix(A, a)
    A.assemble()
    full = create_matrix(a)
    assemble_matrix(full, a)
    full.assemble()
    y, y_full = _products(A, full)
    np.testing.assert_allclose(y, y_full, rtol=0, atol=1e-13 * np.abs(y_full).max())
    assert A.getInfo()["nz_used"] < 0.7 * full.getInfo()["nz_used"]
    check_dropped(A, a, [])    # does not raise


def test_a_coupled_block_left_out_is_reported():
    """A form whose facet integral also couples alpha_s to grad p: the entries dropped are not zero, and
    the first-assembly check says so."""
    a = _form(extra_block=True)
    A = facet_block_matrix(a, SOLIDS_FLUX_BLOCKS)
    assemble_matrix(A, a)
    A.assemble()
    with pytest.raises(ValueError, match="dropped facet entries are not zero"):
        check_dropped(A, a, [])


def test_only_square_mixed_forms():
    m = mesh.create_unit_square(MPI.COMM_WORLD, 2, 2)
    V = fem.VectorFunctionSpace(m, ("CG", 1))
    a = fem.form(ufl.inner(ufl.TrialFunction(V), ufl.TestFunction(V)) * ufl.dx)
    with pytest.raises(ValueError, match="block size 1"):
        facet_block_matrix(a, SOLIDS_FLUX_BLOCKS)
