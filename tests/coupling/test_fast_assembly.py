"""coupling.fast_assembly against dolfinx's own assembly of the gas forms, and the numba CFL
against the UFL expression it replaced."""
import numpy as np
import pytest
import ufl
from dolfinx import fem
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, set_bc
from petsc4py import PETSc

from coupling.fast_assembly import FastMatrix, FastVector, supported, supported_linear
from coupling.gas_vans import VansGas
from coupling.params import GasParams
from coupling.rectangle_mesh import tagged_rectangle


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
    # threads: every block through the numba-parallel kernel loop (the small test mesh would
    # otherwise stay below fast_assembly.PARALLEL_MIN_ENTRIES)
    from coupling import fast_assembly
    monkeypatch.setattr(fast_assembly, "PARALLEL_MIN_ENTRIES", 0 if threads else 10 ** 12)
    gas = _gas(degree, wall)
    for system in (gas.predictor, gas.pressure, gas.correction):
        assert system.fast is not None and system.fast_b is not None
        assert supported(system.a) and supported_linear(system.L)
        system.fast.assemble()
        ref = assemble_matrix(system.a, bcs=system.bcs)
        ref.assemble()
        _, _, ref_values = ref.getValuesCSR()
        _, _, values = system.fast.A.getValuesCSR()    # what PETSc sees, not only our array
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
    """The matrix shares its value array with numpy: after new coefficients, the solvers must use
    the new operator (the pressure's Cholesky factors and the preconditioners rebuilt)."""
    gas = _gas()
    for system, scale in ((gas.pressure, 1.0), (gas.pressure, 3.0), (gas.correction, 1.0), (gas.correction, 3.0)):
        gas.beta.x.array[:] *= scale
        system.fast.assemble()
        rhs = system.fast.A.createVecLeft()
        rhs.set(1.0)
        x = rhs.duplicate()
        system.ksp.solve(rhs, x)
        ref = assemble_matrix(system.a, bcs=system.bcs)
        ref.assemble()
        lu = PETSc.KSP().create(ref.getComm())
        lu.setOperators(ref)
        lu.setType("preonly")
        lu.getPC().setType("lu")
        x_ref = rhs.duplicate()
        lu.solve(rhs, x_ref)
        assert np.abs(x.array - x_ref.array).max() <= 1e-7 * np.abs(x_ref.array).max()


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
    msh, _ = tagged_rectangle(0.02, 0.04, 2, 4)
    V = fem.FunctionSpace(msh, ("CG", 1))
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    interior = fem.form(ufl.avg(u) * ufl.avg(v) * ufl.dS)
    assert not supported(interior)
    with pytest.raises(ValueError, match="not supported"):
        FastMatrix(interior, [])
    with pytest.raises(ValueError, match="not supported"):
        FastVector(fem.form(ufl.avg(v) * ufl.dS))
