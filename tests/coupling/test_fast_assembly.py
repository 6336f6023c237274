"""coupling.fem.fast_assembly against dolfinx's own assembly of the gas forms and of a mixed Jacobian with
an interior-facet upwind flux (declared facet blocks), and the numba CFL against the UFL expression
it replaced."""
import numpy as np
import pytest
import ufl
from dolfinx import fem
from dolfinx import mesh as dmesh
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, set_bc
from mpi4py import MPI
from petsc4py import PETSc

from coupling.fem.fast_assembly import FastMatrix, FastVector, supported, supported_linear
from coupling.gas_vans import VansGas
from coupling.params import GasParams
from meshes.rectangle import tagged_rectangle
from meshes.tags import INLET, OUTLET, WALL
from tfm.solids_continuity import upwind_flux_form


def _gas(degree=2, wall="no-slip"):
    """A jet into a packed lower half, a few steps in: every coefficient of the forms non-trivial."""
    msh, ft = tagged_rectangle(0.03, 0.06, 6, 12)
    gas = VansGas(msh, ft, GasParams(inlet_velocity=2.0, ramp_time=0.001, dt=2e-4, depth=0.01, degree=degree,
                                     wall=wall))
    xe = gas.E.tabulate_dof_coordinates()
    gas.set_void_fraction(np.where(xe[:, 1] < 0.02, 0.45 + 5.0 * xe[:, 0] ** 2, 1.0), first=True)
    xd = gas.D0.tabulate_dof_coordinates()
    beta = np.where(xd[:, 1] < 0.02, 2e4 * (1.0 + 10.0 * xd[:, 0]), 0.0)
    gas.set_drag(beta, np.stack([0.1 * beta, -0.05 * beta], axis=1))
    for _ in range(3):
        gas.step()
    return gas


@pytest.mark.parametrize("threads", [False, True])
@pytest.mark.parametrize("degree,wall", [(2, "no-slip"), (1, "slip")])
def test_matrices_and_lifted_vectors_equal_dolfinx(degree, wall, threads, monkeypatch):
    # threads: every block through the numba-parallel kernel loop into a buffer (the small test
    # mesh would otherwise stay below fast_assembly.PARALLEL_MIN_ENTRIES, and one numba thread
    # takes the fused tabulate-and-scatter loop); else every block through the fused loop. The
    # predictor's matrix is numbered from the inlet upwards (FastMatrix's order): compared in dof
    # numbering.
    from coupling.fem import fast_assembly
    monkeypatch.setattr(fast_assembly, "_threaded", lambda entries: threads)
    gas = _gas(degree, wall)
    for system in (gas.predictor, gas.pressure, gas.correction):
        assert system.fast is not None and system.fast_b is not None
        assert supported(system.a) and supported_linear(system.L)
        system.fast.assemble()
        ref = assemble_matrix(system.a, bcs=system.bcs)
        ref.assemble()
        _, _, ref_values = ref.getValuesCSR()
        _, _, values = system.fast.dof_ordered().getValuesCSR()    # what PETSc sees, not only our array
        assert np.abs(values - ref_values).max() <= 1e-13 * np.abs(ref_values).max()

        b = system.b.duplicate()
        with b.localForm() as loc:
            system.fast_b.assemble(loc.array_w)
        b_ref = system.b.duplicate()
        b_ref.set(0.0)
        assemble_vector(b_ref, system.L)
        apply_lifting(b_ref, [system.a], [system.bcs])
        set_bc(b, system.bcs)
        set_bc(b_ref, system.bcs)
        assert np.abs(b.array - b_ref.array).max() <= 1e-13 * max(np.abs(b_ref.array).max(), 1e-300)


def test_solver_sees_each_reassembly():
    """The matrices share their value arrays with numpy: after new coefficients, the solvers must
    use the new operator (the pressure's Cholesky factors rebuilt; coupling.krylov's GMRES and CG
    read the values in place), against LU of dolfinx's matrix of the same form."""
    gas = _gas()
    for system, scale in ((gas.pressure, 1.0), (gas.pressure, 3.0), (gas.correction, 1.0), (gas.correction, 3.0),
                          (gas.predictor, 1.0), (gas.predictor, 3.0)):
        gas.beta.x.array[:] *= scale
        system.fast.assemble()
        ref = assemble_matrix(system.a, bcs=system.bcs)
        ref.assemble()
        rhs = ref.createVecLeft()
        rhs.set(1.0)
        if system is gas.pressure:
            x = rhs.duplicate()
            system.ksp.solve(rhs, x)
            x = x.array
        elif system is gas.correction:   # both columns of the pair solve at once
            n = rhs.getSize()
            X = np.zeros((n, 2))
            system.cg.solve(system.fast.data, np.ones((n, 2)), X)
            assert np.array_equal(X[:, 0], X[:, 1])
            x = X[:, 0]
        else:                            # the predictor: unknowns in FastMatrix's order
            order = system.fast.order
            xo = np.zeros(order.size)
            system.krylov.solve(system.values, np.ones(order.size), xo)
            x = np.empty(order.size)
            x[order] = xo
        lu = PETSc.KSP().create(ref.getComm())
        lu.setOperators(ref)
        lu.setType("preonly")
        lu.getPC().setType("lu")
        x_ref = rhs.duplicate()
        lu.solve(rhs, x_ref)
        assert np.abs(x - x_ref.array).max() <= 1e-7 * np.abs(x_ref.array).max()


def test_direct_reference_keeps_dolfinx_assembly():
    msh, ft = tagged_rectangle(0.02, 0.04, 2, 4)
    gas = VansGas(msh, ft, GasParams(linear_solver="direct", depth=0.01))
    assert gas.predictor.fast is None and gas.correction.fast is None and gas.pressure.fast is None


@pytest.mark.parametrize("degree", [1, 2])
def test_cfl_equals_the_ufl_expression(degree):
    gas = _gas(degree)
    expr = fem.Expression(ufl.sqrt(ufl.dot(gas.u, gas.u)) * gas.dt / ufl.CellDiameter(gas.mesh),
                          gas.D0.element.interpolation_points())
    f = fem.Function(gas.D0)
    f.interpolate(expr)
    assert gas.cfl() == pytest.approx(float(f.x.array.max()), rel=1e-12)
    assert gas.cfl() > 0.0


def test_unsupported_forms_are_refused():
    quads = dmesh.create_rectangle(MPI.COMM_SELF, [np.zeros(2), np.ones(2)], [2, 2], dmesh.CellType.quadrilateral)
    V = fem.FunctionSpace(quads, ("CG", 1))
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    non_affine = fem.form(u * v * ufl.dx)
    assert not supported(non_affine)
    with pytest.raises(ValueError, match="not supported"):
        FastMatrix(non_affine, [])
    msh, _ = tagged_rectangle(0.02, 0.04, 2, 4)
    v = ufl.TestFunction(fem.FunctionSpace(msh, ("CG", 1)))
    with pytest.raises(ValueError, match="not supported"):
        FastVector(fem.form(ufl.avg(v) * ufl.dS))


def _upwind_jacobian():
    """Jacobian of a mixed (u P1 vector, p P1, alpha DG0) residual whose interior-facet terms are
    tested by alpha only: the upwind flux of tfm.solids_continuity with the unknown alpha and u
    (both Newton unknowns, as in the TFM) at a state where u.n changes sign across the mesh, and
    u(+).u(-) jump(r), of degree 2 so that the two facet quadrature points of the two cells must be
    matched by the facet permutations. u fixed on the floor. Returns (J form, bcs, sub-space index
    of u, of alpha)."""
    msh, ft = tagged_rectangle(0.02, 0.04, 5, 9)
    cell = msh.ufl_cell()
    W = fem.FunctionSpace(msh, ufl.MixedElement([ufl.VectorElement("CG", cell, 1), ufl.FiniteElement("CG", cell, 1),
                                                 ufl.FiniteElement("DG", cell, 0)]))
    w = fem.Function(W)
    rng = np.random.default_rng(7)
    w.x.array[:] = rng.uniform(-1.0, 1.0, w.x.array.size)
    alpha_dofs = W.sub(2).collapse()[1]
    w.x.array[alpha_dofs] = rng.uniform(0.0, 0.6, len(alpha_dofs))
    u, p, alpha = ufl.split(w)
    v, q, r = ufl.TestFunctions(W)
    ds = ufl.Measure("ds", domain=msh, subdomain_data=ft)
    residual = (alpha * r * ufl.dx + upwind_flux_form(alpha, r, u, ds(OUTLET))
                + 0.1 * ufl.dot(u("+"), u("-")) * ufl.jump(r) * ufl.dS
                + (1.0 + alpha ** 2) * ufl.inner(ufl.grad(u), ufl.grad(v)) * ufl.dx - p * ufl.div(v) * ufl.dx
                + ufl.div(u) * q * ufl.dx + alpha * ufl.dot(u, v) * ds(WALL))
    J = fem.form(ufl.derivative(residual, w, ufl.TrialFunction(W)))
    V, _ = W.sub(0).collapse()
    floor = fem.locate_dofs_topological((W.sub(0), V), 1, ft.find(INLET))
    return J, [fem.dirichletbc(fem.Function(V), floor, W.sub(0))], 0, 2


def _entries(A):
    """{(row, col): value} of an assembled PETSc matrix."""
    indptr, indices, values = A.getValuesCSR()
    rows = np.repeat(np.arange(indptr.size - 1), np.diff(indptr))
    return dict(zip(zip(rows.tolist(), indices.tolist()), values.tolist()))


@pytest.mark.parametrize("threads", [False, True])
def test_interior_facet_blocks_equal_dolfinx_with_fewer_nonzeros(threads, monkeypatch):
    """Against dolfinx's assemble_matrix of the same Jacobian: equal entry by entry (dolfinx's
    entries outside the declared blocks are zeros), and fewer nonzeros."""
    from coupling.fem import fast_assembly
    monkeypatch.setattr(fast_assembly, "_threaded", lambda entries: threads)
    J, bcs, U, ALPHA = _upwind_jacobian()
    fast = FastMatrix(J, bcs, facet_blocks=[(ALPHA, ALPHA), (ALPHA, U)])
    fast.assemble()
    ref = assemble_matrix(J, bcs=bcs)
    ref.assemble()
    mine, theirs = _entries(fast.A), _entries(ref)
    scale = max(abs(x) for x in theirs.values())
    assert set(mine) <= set(theirs)
    assert max(abs(mine.get(k, 0.0) - x) for k, x in theirs.items()) <= 1e-12 * scale
    assert fast.A.getInfo()["nz_used"] < 0.8 * ref.getInfo()["nz_used"]
    assert max(abs(mine[k]) for k in mine if k[0] != k[1]) > 0.0
    full = FastMatrix(J, bcs)          # no declared blocks: dolfinx's whole facet tensors
    full.assemble()
    assert full.A.getInfo()["nz_used"] == ref.getInfo()["nz_used"]


def test_undeclared_facet_coupling_is_refused():
    """The upwind flux depends on u: declaring only the (alpha, alpha) block must fail."""
    J, bcs, U, ALPHA = _upwind_jacobian()
    fast = FastMatrix(J, bcs, facet_blocks=[(ALPHA, ALPHA)])
    with pytest.raises(ValueError, match=f"test sub-space {ALPHA} to trial sub-space {U}"):
        fast.assemble()
