"""coupling/fem/fast_assembly.py's FastMatrix under `mpirun -n 2` (the TFM Jacobian's assembly in
MPI runs): the distributed matrix equals dolfinx's on every rank's rows, also at a second assembly
with new coefficients, with Dirichlet rows on the partition (their diagonal set once, by the owner)."""
import numpy as np

SCRIPT = '''
import sys
import numpy as np
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import assemble_matrix
from mpi4py import MPI
from petsc4py import PETSc
from coupling.fem.fast_assembly import FastMatrix
from tfm.solver import SOLIDS_FLUX_BLOCKS, mixed_space

m = mesh.create_unit_square(MPI.COMM_WORLD, 10, 10)
W = mixed_space(m, 1)
c = fem.Function(W)
u, v = ufl.TrialFunctions(W), ufl.TestFunctions(W)
n = ufl.FacetNormal(m)
k = 1.0 + c.sub(3) ** 2 + ufl.dot(c.sub(1), c.sub(1))
a_s, q, u_s = u[3], v[3], u[1]
flux = ufl.conditional(ufl.gt(ufl.dot(ufl.avg(c.sub(1)), n("+")), 0.0), a_s("+"), a_s("-"))
form = fem.form((k * ufl.inner(ufl.grad(u[0]), ufl.grad(v[0])) + ufl.inner(u_s, v[1]) + ufl.inner(ufl.grad(u[2]), ufl.grad(v[2]))
                 + k * a_s * q + ufl.div(u_s) * q) * ufl.dx + k * ufl.inner(u[0], v[0]) * ufl.ds
                + ufl.jump(q) * (flux + ufl.dot(ufl.avg(u_s), n("+"))) * ufl.dS)
V0, _ = W.sub(0).collapse()
left = fem.locate_dofs_topological((W.sub(0), V0), 1, mesh.locate_entities_boundary(m, 1, lambda x: x[0] < 1e-12))
bc = fem.dirichletbc(fem.Function(V0), left, W.sub(0))
fast = FastMatrix(form, [bc], SOLIDS_FLUX_BLOCKS)
errors = []
for seed in (1, 2):
    rng = np.random.default_rng(seed + 10 * MPI.COMM_WORLD.rank)
    c.x.array[:] = rng.uniform(-1.0, 1.0, c.x.array.size)
    c.x.scatter_forward()
    A = fast.assemble()           # the first call checks itself against dolfinx
    ref = assemble_matrix(form, bcs=[bc])
    ref.assemble()
    x = ref.createVecRight()
    x.array[:] = np.sin(np.arange(x.getOwnershipRange()[0], x.getOwnershipRange()[1]))
    y, y_ref = A.createVecLeft(), ref.createVecLeft()
    A.mult(x, y)
    ref.mult(x, y_ref)
    errors.append(np.abs(y.array - y_ref.array).max(initial=0.0) / max(np.abs(y_ref.array).max(initial=0.0), 1e-300))
owned = W.dofmap.index_map.size_local
shared_bc = int(np.sum(bc.dof_indices()[0] >= owned))
np.savez(f"{sys.argv[1]}.{MPI.COMM_WORLD.rank}.npz", errors=np.array(errors), shared_bc=shared_bc,
         nnz=A.getInfo(PETSc.Mat.InfoType.GLOBAL_SUM)["nz_used"], nnz_ref=ref.getInfo(PETSc.Mat.InfoType.GLOBAL_SUM)["nz_used"])
'''


def test_two_ranks_assemble_dolfinx_matrix(run_ranks):
    stem = run_ranks(SCRIPT, 2)
    parts = [np.load(f"{stem}.{r}.npz") for r in range(2)]
    for part in parts:
        assert part["errors"].max() <= 1e-13, part["errors"]
        assert part["nnz"] < 0.8 * part["nnz_ref"]       # the declared facet blocks only
    assert sum(int(p["shared_bc"]) for p in parts) > 0  # Dirichlet dofs in a ghost layer


def test_serial_is_the_same_case(run_ranks):
    part = np.load(f"{run_ranks(SCRIPT, 1)}.0.npz")
    assert part["errors"].max() <= 1e-13 and part["nnz"] < 0.8 * part["nnz_ref"]
