"""Volume-averaged incompressible Navier-Stokes for the gas of CFD-DEM, by a fractional step.

Equations (rho_g constant, u the interstitial gas velocity, eps the void fraction):

    d eps/dt + div(eps u) = 0                                              (seed 003 Eq. 1)
    rho eps (du/dt + u.grad u) = -c_p grad p + div(eps tau) - beta (u - u_s) + g_c rho g
                                                                           (seed 003 Eq. 2; seed 000 Eq. 4)
    tau = mu (grad u + grad u^T) - 2/3 mu (div u) I                         (seed 000 Eq. 5, lambda = 0)

written in non-conservative form with the continuity equation. Model A (Zhou et al., J. Fluid
Mech. 661 (2010) 482, set II): c_p = g_c = eps. Model B (set I): c_p = 1 and g_c = 1 (the gas
weight eps rho g plus the reaction (1 - eps) rho g of the buoyancy the particles receive), with
beta already divided by eps (coupling.momentum_exchange). beta (DG0, kg/m3/s) and beta u_s
(DG0 vector) are the cell sums of the particles' drag coefficients (semi-implicit drag: beta u
in the matrix, beta u_s explicit).

Fractional step (incremental pressure correction, IPCS), with A = rho eps/dt + beta (+ eps k, below):
1. predictor u*: the momentum equation with p^n, convection linearised on u^n, SUPG on P1/P2;
2. pressure increment phi: div(eps c_p/A grad phi) = div(eps u*) + (eps^{n+1} - eps^n)/dt,
   phi = 0 at the outlet, d phi/dn = 0 elsewhere; div(eps u*) is integrated by parts so that a
   DG0 void fraction is allowed;
3. correction: A u^{n+1} = A u* - c_p grad phi (L2 projection), p^{n+1} = p^n + phi.
Including beta in A keeps the projection consistent in dense beds where beta dt/(rho eps) >> 1.

Boundaries (meshes.tags): INLET u = -U(t)/eps_in n, U the superficial inlet velocity (ramped
linearly) and eps_in = int_inlet eps ds / |inlet| the mean void fraction on the inlet, so that the
volume flux int_inlet eps u.n ds = -U |inlet| is the orifice's whatever the particles resting on
it (the gas comes through the open orifice, eps = 1 there; seed 003 section 3: U_in = 85 m/s
through the 2 mm x 20 mm orifice). OUTLET p = 0 with backflow
stabilisation, WALL no-slip, slip (penalty on u.n) or, with the k-epsilon gas, standard wall
functions (the penalty and the log-law wall shear of coupling.turbulence.wall_function). 2D planar
meshes (x-z).

Turbulence (GasParams.turbulence, effect turbulence-k-epsilon; off by default and then not built):
the k-epsilon model of coupling.turbulence.gas_model with the gas fraction eps and the exchange
coefficient beta, advanced after each step with its u^{n+1}; its cellwise eddy viscosity mu_t joins
mu in tau (mu -> mu + mu_t) and in the viscous term of the SUPG parameter, lagged by one step.

Front and back walls (GasParams.front_back_gas; off by default and then not built): the depth-averaged
friction of the two walls of the pseudo-2D bed, depth D apart, -eps k(|u^n|) u with k of
coupling.closures.front_back_gas (12 mu/D^2 laminar, Dean's channel friction turbulent), the same
closure as the TFM's gas; implicit in u beside the drag (in A as well: A = rho eps/dt + beta + eps k).
k is cellwise (DG0, as beta), from the cell mean of u^n: as a UFL expression of u^n (a power 3/4 of
its speed) it raised the quadrature degree of all three forms, and the pressure system's assembly
took 11 ms a step instead of 1.6 (zhao2008-slot, d_m/d_p = 4).
"""
from __future__ import annotations

import time

import numpy as np
import ufl
from dolfinx import fem, mesh as dmesh
from dolfinx.fem.petsc import assemble_vector, create_vector
from mpi4py import MPI
from petsc4py import PETSc

from coupling.boundary.inlet_schedule import inlet_fraction
from coupling.closures.front_back_gas import sink_coefficient
from coupling.closures.math_ops import NUMPY_OPS
from coupling.fem import fast_assembly
from coupling.fem.petsc_options import configure
from coupling.fem.linear_system import LinearSystem, compiled
from coupling import krylov
from coupling import interpolate as ip
from coupling.params import GasParams
from coupling.turbulence.gas_model import GasTurbulence, wall_distance, wall_nodes
from coupling.turbulence.wall_function import shear_coefficient
from meshes.tags import INLET, OUTLET, WALL


# Relative residuals at which the iterative solvers stop. "gmres" (predictor) and "cg"
# (correction): the serial solvers of coupling.krylov, GMRES and CG with symmetric Gauss-Seidel
# applied by Eisenstat's trick; their residual is b - A x mapped by D (D + L)^{-1} (GMRES, as
# PETSc's PCEISENSTAT) or D^{1/2} (D + L)^{-1} (CG), D the diagonal and L the strictly lower part
# of A, relative to the same map of b. Measured on zhao2008-slot at 0.1 s against LU (six
# consecutive steps): at 1e-10 the predictor's solution is within 2e-10..6e-10 of LU's (max-norm,
# relative to max |u|) and the correction's within 2e-10..5e-10, below the 1.0e-9..2.2e-9
# (predictor) and 1.5e-9 (correction) that the SOR-GMRES and Jacobi-CG of PETSc left at 1e-9
# before: the tolerance was tightened so that the faster solvers are not less accurate (at 1e-9
# Eisenstat-GMRES left up to 5e-9). "gmres_sor"/"cg_jacobi": the PETSc solvers of parallel runs
# (dolfinx's assembly), unchanged: their algebraic error is about 1e-9 of the solution per solve
# and a few 1e-8 after 40 steps of the test against LU (limit 1e-7), five orders below the
# splitting and discretisation errors of the step (O(dt), O(h^2) on cells of 4 d_p).
RTOL = {"gmres": 1e-10, "cg": 1e-10, "gmres_sor": 1e-9, "cg_jacobi": 1e-9}

def _solver(comm, A, kind, prefix):
    """A PETSc KSP for one system of the fractional step (the serial velocity systems are solved
    by coupling.krylov instead: _Linear, _ComponentwiseMass).

    "lu": direct (MUMPS), the reference for the velocity systems; "cholesky": PETSc's own sparse
    Cholesky (nested-dissection ordering) for the small symmetric positive definite P1 pressure
    system, whose operator changes every step (eps, beta): a factorisation each step, four to
    five times cheaper than MUMPS at this size (about 1,300 dofs), same solution to round-off (a
    factorisation kept as the preconditioner of CG for later steps needed 6-7 iterations already
    one step later, no cheaper than factorising again); "gmres_sor": GMRES with symmetric SOR (one
    local sweep each way, omega = 1) for the predictor and "cg_jacobi": conjugate gradients with
    Jacobi for the velocity correction (a mass matrix weighted by rho eps/dt + beta), the
    iterative solvers of parallel runs (dolfinx's assembly into blocked matrices). They start from
    the previous solution (the correction from u*) and stop at the relative residual ``RTOL``.
    """
    ksp = PETSc.KSP().create(comm)
    ksp.setOperators(A)
    pc = ksp.getPC()
    if kind in ("lu", "cholesky"):
        ksp.setType("preonly")
        if kind == "lu":
            pc.setType("lu")
            pc.setFactorSolverType("mumps")
        else:
            pc.setType("cholesky")
            pc.setFactorSolverType("petsc")
            pc.setFactorOrdering("nd")
        return configure(ksp, prefix)
    ksp.setType({"gmres_sor": "gmres", "cg_jacobi": "cg"}[kind])
    pc.setType({"gmres_sor": "sor", "cg_jacobi": "jacobi"}[kind])
    ksp.setTolerances(rtol=RTOL[kind], atol=1e-30, max_it=1000)
    ksp.setInitialGuessNonzero(True)
    return configure(ksp, prefix)


K_EPSILON_ITERATIVE = {"ksp_type": "gmres", "pc_type": "ilu", "ksp_rtol": 1e-10}
"""The k and eps solves of the iterative gas (GasParams.linear_solver): ILU(0)-GMRES, 3 iterations a
solve on zhao2008-slot (within 5e-14 of LU, 1.1 ms a solve less); prefixes gas_k_, gas_epsilon_."""


class _Linear:
    """One linear step: bilinear and linear forms compiled once, matrix reassembled each call.

    ``fast``: matrix and right-hand side are reassembled by coupling.fem.fast_assembly (the same FFCx
    kernels called from numba into CSR and vector arrays, equal to dolfinx's to round-off) where
    the forms allow it (serial runs); otherwise, and always for the direct reference solver, by
    dolfinx, into PETSc's blocked format (BAIJ, 2x2 blocks of the vector P2 space) for the
    iterative velocity systems: the same matrix, inserted in half the time of AIJ, solved by the
    fallback solvers of ``_solver`` ("gmres_sor", "cg_jacobi").

    Fast "gmres" (the predictor): the matrix is assembled in 2x2 node blocks (BSR) with its
    unknowns in ``order`` and solved by coupling.krylov (numba GMRES with Eisenstat-SSOR, PETSc's
    KSPGMRES + PCEISENSTAT written out for BSR, a third of PETSc's time per product with A); the
    right-hand side and the initial guess are gathered into ``order`` and the solution scattered
    back (10k values each way).
    """

    def __init__(self, a, L, bcs, target, kind, prefix, fast=False, order=None):
        self.bcs, self.target = bcs, target
        self.krylov = None
        blocked = kind in ("gmres", "cg") and target.function_space.dofmap.index_map_bs > 1
        nodes = ({"order": np.arange(target.x.array.size) if order is None else order, "block": 2}
                 if kind == "gmres" else {})   # the predictor's node-blocked BSR matrix (coupling.krylov)
        self.system = LinearSystem(a, L, bcs, fast=fast, matrix_type="baij" if blocked else None, **nodes)
        self.a, self.L, self.fast, self.fast_b = self.system.a, self.system.L, self.system.fast, self.system.fast_b
        self.A, self.b = self.system.A, self.system.b
        if self.fast is not None and kind == "gmres":
            indptr, indices, self.values = self.fast.bsr
            self.krylov = krylov.Bsr2Gmres(indptr, indices, RTOL["gmres"])
            self.order = self.fast.order
            self.b_ordered, self.x_ordered = np.empty(self.order.size), np.empty(self.order.size)
        elif self.fast is None and kind in ("gmres", "cg"):
            kind = {"gmres": "gmres_sor", "cg": "cg_jacobi"}[kind]
        self.ksp = _solver(target.function_space.mesh.comm, self.A, kind, prefix) if self.krylov is None else None
        self.assemble_s, self.solve_s, self.iterations = 0.0, 0.0, 0   # totals over the calls

    def solve(self):
        """Assemble A and b (with Dirichlet lifting) and solve into ``target``."""
        t0 = time.perf_counter()
        self.system.assemble()
        t1 = time.perf_counter()
        if self.krylov is not None:
            x = self.target.x.array
            np.take(self.b.array, self.order, out=self.b_ordered)
            np.take(x, self.order, out=self.x_ordered)
            its = self.krylov.solve(self.values, self.b_ordered, self.x_ordered)
            x[self.order] = self.x_ordered
            failed = None if self.krylov.converged else (f"GMRES (coupling.krylov) stopped at relative residual "
                                                         f"{self.krylov.residual:.3g} after {its} iterations")
        else:
            self.ksp.solve(self.b, self.target.vector)
            its = self.ksp.getIterationNumber()
            reason = self.ksp.getConvergedReason()
            failed = (None if reason >= 0 else
                      f"{self.ksp.getType()} did not converge (reason {reason}, {its} iterations)")
        self.assemble_s += t1 - t0
        self.solve_s += time.perf_counter() - t1
        self.iterations += its
        if failed:
            raise FloatingPointError(f"gas: linear solver {failed}")
        self.target.x.scatter_forward()


class _ComponentwiseMass:
    """The velocity correction A u = A u* - c_p grad phi (L2 projection with the weight
    A = rho eps/dt + beta) solved per component: its vector matrix is the scalar weighted mass
    matrix M times the 2x2 identity, so one scalar matrix (P2: 36 entries per cell instead of 144)
    and a CG solve per component give the same u as the vector system. ``a`` is the scalar
    bilinear form of M on V.sub(0)'s collapsed space, ``L`` the vector form of -c_p grad phi on V
    (coupling.fem.fast_assembly assembles both); the right-hand side is M u* + L, M u* a product with
    the assembled matrix (the form int A u*.v dx at the same quadrature, without a second kernel
    over u*, eps and beta). The two components are solved together by coupling.krylov.CsrPairCg
    (CG with Eisenstat-SSOR, both right-hand sides in one pass over the matrix per sweep), from
    u* (``target`` on entry) and to RTOL["cg"], on u's own array seen as (nodes, 2) (serial
    dolfinx numbers the collapsed component k as dofs 2 i + k, checked)."""

    def __init__(self, a, L, V, target):
        self.a, self.L, self.bcs, self.target = compiled(a), compiled(L), [], target
        self.fast = fast_assembly.FastMatrix(self.a, [])
        self.fast_b = fast_assembly.FastVector(self.L)
        self.A = self.fast.A
        self.b = create_vector(self.L)
        maps = [np.asarray(V.sub(k).collapse()[1], dtype=np.int64) for k in range(V.num_sub_spaces)]
        n = maps[0].size
        if len(maps) != 2 or any(not np.array_equal(m, 2 * np.arange(n) + k) for k, m in enumerate(maps)):
            raise ValueError("gas: the velocity components are not interleaved (2 i + k) in V's dofs")
        self.cg = krylov.CsrPairCg(self.fast.indptr, self.fast.indices, RTOL["cg"])
        self.assemble_s, self.solve_s, self.iterations = 0.0, 0.0, 0

    def solve(self):
        """Assemble, then solve both components into ``target`` (which holds u* on entry)."""
        t0 = time.perf_counter()
        self.fast.assemble()
        with self.b.localForm() as loc:
            b = self.fast_b.assemble(loc.array_w)
        u = self.target.x.array
        n = u.size // 2
        B, X = b[:2 * n].reshape(n, 2), u[:2 * n].reshape(n, 2)
        krylov.add_csr_pair_product(self.fast.indptr, self.fast.indices, self.fast.data, X, B)   # + M u*
        t1 = time.perf_counter()
        its = self.cg.solve(self.fast.data, B, X)
        self.iterations += its
        if not self.cg.converged:
            raise FloatingPointError(f"gas: linear solver CG (coupling.krylov) stopped at relative residual "
                                     f"{self.cg.residual:.3g} after {its} iterations")
        self.target.x.scatter_forward()
        self.assemble_s += t1 - t0
        self.solve_s += time.perf_counter() - t1


def _tangential(w, n):
    """w - (w . n) n: the part of w along the boundary."""
    return w - ufl.dot(w, n) * n


def inlet_normal(msh, facet_tags):
    """Mean outward unit normal of the INLET facets (the jet enters along its opposite)."""
    ds = ufl.Measure("ds", domain=msh, subdomain_data=facet_tags)
    n = ufl.FacetNormal(msh)
    comps = [msh.comm.allreduce(fem.assemble_scalar(fem.form(n[i] * ds(INLET)))) for i in range(2)]
    vec = np.array(comps)
    norm = np.linalg.norm(vec)
    if norm == 0.0:
        raise ValueError("gas: the mesh has no INLET facets (meshes.tags.INLET)")
    return vec / norm


def outlet_height(msh, facet_tags):
    """Largest z (mesh coordinate 1) of the OUTLET facets' vertices."""
    facets = facet_tags.indices[facet_tags.values == OUTLET]
    if facets.size == 0:
        raise ValueError("gas: the mesh has no OUTLET facets (meshes.tags.OUTLET)")
    msh.topology.create_connectivity(1, 0)
    verts = dmesh.compute_incident_entities(msh, facets, 1, 0)
    return float(msh.comm.allreduce(msh.geometry.x[verts, 1].max(), op=MPI.MAX))


class VansGas:
    """The gas of CFD-DEM on a 2D mesh with facet tags INLET, OUTLET, WALL.

    Fields (dolfinx Functions): u (velocity), p (pressure), eps / eps_n (void fraction, new and
    previous, in ``eps_space``: DG0 for raw centre counts or CG1 for the smoothed field), beta
    (DG0 drag coefficient) and beta_us (DG0 vector, beta times the particle velocity).
    ``step()`` advances one step of ``dt``; ``set_void_fraction`` and ``set_drag`` feed it.
    """

    def __init__(self, msh, facet_tags, params: GasParams, eps_space=None):
        if msh.geometry.dim != 2:
            raise ValueError(f"gas: VansGas needs a 2D planar mesh, got geometric dimension {msh.geometry.dim}")
        self.mesh, self.params = msh, params
        self.V = fem.VectorFunctionSpace(msh, ("CG", params.degree))
        self.Q = fem.FunctionSpace(msh, ("CG", 1))
        self.E = eps_space if eps_space is not None else fem.FunctionSpace(msh, ("CG", 1))
        self.D0 = fem.FunctionSpace(msh, ("DG", 0))
        self.D0v = fem.VectorFunctionSpace(msh, ("DG", 0))
        self._functions()
        self._constants()
        self.n_in = inlet_normal(msh, facet_tags)
        self._inlet_measure(facet_tags)
        self.z_out = outlet_height(msh, facet_tags)
        self._boundary_conditions(facet_tags)
        self.turbulence = self._turbulence(facet_tags) if params.turbulence is not None else None
        self._forms(facet_tags)
        self._cfl_setup()
        self.time, self.steps, self.last_cfl = 0.0, 0, 0.0
        self.step_s = self.turbulence_s = 0.0   # wall seconds inside step() and its k-epsilon part, for split()
        self.set_hydrostatic_pressure()

    # ------------------------------------------------------------------ setup
    def _functions(self):
        V, Q, E, D0, D0v = self.V, self.Q, self.E, self.D0, self.D0v
        self.u, self.u_n, self.u_star = fem.Function(V, name="u_g"), fem.Function(V), fem.Function(V)
        self.p, self.phi = fem.Function(Q, name="p"), fem.Function(Q)
        self.eps, self.eps_n = fem.Function(E, name="eps"), fem.Function(E)
        self.eps.x.array[:] = 1.0
        self.eps_n.x.array[:] = 1.0
        self.beta = fem.Function(D0, name="beta")
        self.beta_us = fem.Function(D0v, name="beta_us")

    def _inlet_measure(self, facet_tags):
        """|inlet| (m, the inlet's length in the plane) and the weights w of int_inlet eps ds =
        sum_d w_d eps_d over the owned dofs of eps_space (the assembled form int_inlet e ds of the
        test function e: the integral is linear in eps' dofs, so a dot product gives it where
        assemble_scalar cost 0.1 ms per gas step)."""
        ds = ufl.Measure("ds", domain=self.mesh, subdomain_data=facet_tags)
        self._inlet_length = self.mesh.comm.allreduce(fem.assemble_scalar(fem.form(1.0 * ds(INLET))))
        weights = assemble_vector(fem.form(ufl.TestFunction(self.E) * ds(INLET)))
        weights.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        owned = self.E.dofmap.index_map.size_local * self.E.dofmap.index_map_bs
        w = weights.array[:owned]
        self._inlet_dofs = np.flatnonzero(w)
        self._inlet_weights = w[self._inlet_dofs].copy()

    def inlet_void_fraction(self):
        """eps_in = int_inlet eps ds / |inlet|: the mean void fraction on the inlet (1 without particles)."""
        local = float(self._inlet_weights @ self.eps.x.array[self._inlet_dofs])
        return self.mesh.comm.allreduce(local) / self._inlet_length

    def _constants(self):
        prm, msh = self.params, self.mesh
        self.dt = fem.Constant(msh, PETSc.ScalarType(prm.dt))
        self.rho = fem.Constant(msh, PETSc.ScalarType(prm.rho_g))
        self.mu = fem.Constant(msh, PETSc.ScalarType(prm.mu_g))
        self.g = fem.Constant(msh, np.array([0.0, -prm.gravity], dtype=PETSc.ScalarType))
        self.u_in = fem.Constant(msh, np.zeros(2, dtype=PETSc.ScalarType))

    def _boundary_conditions(self, facet_tags):
        fdim = self.mesh.topology.dim - 1
        def dofs(space, tag):
            return fem.locate_dofs_topological(space, fdim, facet_tags.indices[facet_tags.values == tag])
        # the inlet comes last so that it wins on the inlet's corner nodes: the inflow is then
        # U times the inlet width exactly, even for an inlet one P1 cell wide
        self.bcs_u = []
        if self.params.wall == "no-slip":
            self.bcs_u.append(fem.dirichletbc(np.zeros(2, dtype=PETSc.ScalarType), dofs(self.V, WALL), self.V))
        self.bcs_u.append(fem.dirichletbc(self.u_in, dofs(self.V, INLET), self.V))
        self.bcs_p = [fem.dirichletbc(PETSc.ScalarType(0.0), dofs(self.Q, OUTLET), self.Q)]

    def _turbulence(self, facet_tags):
        """coupling.turbulence.gas_model.GasTurbulence of params.turbulence on this gas's u, eps and
        beta, its inlet the INLET facets at the superficial inlet velocity U(t)."""
        fdim = self.mesh.topology.dim - 1
        inlet = fem.locate_dofs_topological(self.Q, fdim, facet_tags.indices[facet_tags.values == INLET])
        prm = self.params
        walls, distance = (wall_nodes(self.Q, facet_tags, WALL) if prm.wall == "wall-function" else (None, None))
        return GasTurbulence(self.mesh, self.u, self.eps, prm.rho_g, prm.mu_g, self.beta, prm.turbulence,
                             inlet, self.inlet_superficial_speed, wall_dofs=walls, wall_distance=distance,
                             velocity_wall_distance=None if distance is None else distance / prm.degree,
                             quadrature_degree=2 * prm.degree + 1,
                             petsc_options=K_EPSILON_ITERATIVE if prm.linear_solver == "iterative" else None)

    def _wall_shear_coefficient(self):
        """rho u_tau/u+(y_p+) with u_tau of the wall law at the previous step's velocity and y_p of the
        velocity's nodes (coupling.turbulence.gas_model.wall_distance, coupling.turbulence.wall_function)."""
        y_p = wall_distance(self.mesh, self.params.degree)
        return shear_coefficient(self.rho, self.turbulence.friction_velocity, self.mu / self.rho, y_p)

    def _front_back_coefficient(self):
        """eps k(|u^n|) (kg/m3/s): the front and back walls' friction on the gas, depth apart, lagged
        one step in its speed (coupling.closures.front_back_gas, the law params.front_back_gas); k
        is the DG0 Function that _update_front_back fills."""
        self.front_back_k = fem.Function(self.D0, name="front_back_gas_coefficient")
        return self.eps * self.front_back_k

    def _update_front_back(self):
        """k(|u^n|) of every cell, at the speed of the cell mean of u^n (exact for P1 and P2)."""
        prm = self.params
        ip.cell_mean_velocity(self.u_n.x.array, self._vel_dofs, prm.degree, self._u_cell)
        speed = np.hypot(self._u_cell[:, 0], self._u_cell[:, 1])
        k = sink_coefficient(NUMPY_OPS, prm.front_back_gas, speed, prm.rho_g, prm.mu_g, prm.depth)
        self.front_back_k.x.array[: speed.shape[0]] = k
        self.front_back_k.x.scatter_forward()

    def effective_viscosity(self):
        """mu, or mu + mu_t with the k-epsilon gas (Pa s): the viscosity of tau and of SUPG."""
        return self.mu if self.turbulence is None else self.mu + self.turbulence.eddy_viscosity

    def _coefficients(self):
        """c_p and g_c of the module docstring: eps (model A) or 1 (model B)."""
        if self.params.model == "A":
            return self.eps, self.eps
        return 1.0, 1.0

    def _forms(self, facet_tags):
        msh, prm = self.mesh, self.params
        u, v = ufl.TrialFunction(self.V), ufl.TestFunction(self.V)
        phi, q = ufl.TrialFunction(self.Q), ufl.TestFunction(self.Q)
        eps, eps_n, u_n, dt, rho, mu = self.eps, self.eps_n, self.u_n, self.dt, self.rho, self.effective_viscosity()
        beta, beta_us, g = self.beta, self.beta_us, self.g
        c_p, g_c = self._coefficients()
        n, h = ufl.FacetNormal(msh), ufl.CellDiameter(msh)
        ds = ufl.Measure("ds", domain=msh, subdomain_data=facet_tags)
        dx = ufl.dx(metadata={"quadrature_degree": 2 * prm.degree + 1})

        def tau(w):
            return mu * (ufl.grad(w) + ufl.grad(w).T) - 2.0 / 3.0 * mu * ufl.div(w) * ufl.Identity(2)

        # the particles' drag and the front and back walls' friction, both implicit in u: f = -resist u (+ beta u_s)
        resist = beta if prm.front_back_gas is None else beta + self._front_back_coefficient()

        # 1. predictor: residual R(u) of the momentum equation with p^n
        residual = (rho * eps * ((u - u_n) / dt + ufl.dot(ufl.grad(u), u_n)) + resist * u - beta_us
                    + c_p * ufl.grad(self.p) - g_c * rho * g)
        F = (ufl.inner(rho * eps * ((u - u_n) / dt + ufl.dot(ufl.grad(u), u_n)), v) * dx
             + ufl.inner(eps * tau(u), ufl.grad(v)) * dx
             + ufl.inner(resist * u - beta_us, v) * dx
             + ufl.inner(c_p * ufl.grad(self.p) - g_c * rho * g, v) * dx)
        un_out = ufl.dot(u_n, n)
        F += 0.5 * rho * eps * (abs(un_out) - un_out) * ufl.inner(u, v) * ds(OUTLET)   # backflow
        if prm.supg:
            nu = mu / rho
            speed = ufl.sqrt(ufl.dot(u_n, u_n))
            tau_s = 1.0 / ufl.sqrt((2.0 / dt) ** 2 + (2.0 * speed / h) ** 2 + (4.0 * nu / h ** 2) ** 2
                                   + (resist / (rho * eps)) ** 2)
            F += tau_s * ufl.inner(residual, ufl.dot(ufl.grad(v), u_n)) * dx
        if prm.wall in ("slip", "wall-function"):
            F += prm.wall_penalty * mu * eps / h * ufl.dot(u, n) * ufl.dot(v, n) * ds(WALL)
        if prm.wall == "wall-function":   # the log-law wall shear, implicit in u, coefficient lagged
            F += eps * self._wall_shear_coefficient() * ufl.inner(_tangential(u, n), v) * ds(WALL)
        fast = prm.linear_solver == "iterative"
        self.predictor = _Linear(ufl.lhs(F), ufl.rhs(F), self.bcs_u, self.u_star,
                                 "gmres" if prm.linear_solver == "iterative" else "lu", "gas_predictor_", fast=fast,
                                 order=self._upward_order() if fast else None)

        # 2. pressure increment
        A_coef = rho * eps / dt + resist
        a_p = eps * c_p / A_coef * ufl.inner(ufl.grad(phi), ufl.grad(q)) * ufl.dx
        L_p = (ufl.inner(eps * self.u_star, ufl.grad(q)) * ufl.dx
               - eps * ufl.dot(self.u_star, n) * q * ds(INLET)
               - (eps - eps_n) / dt * q * ufl.dx)
        self.pressure = _Linear(a_p, L_p, self.bcs_p, self.phi, "cholesky", "gas_pressure_", fast=fast)

        # 3. velocity correction
        gradient = -c_p * ufl.inner(ufl.grad(self.phi), v) * dx
        L_c = A_coef * ufl.inner(self.u_star, v) * dx + gradient
        if fast and msh.comm.size == 1:
            # the weighted mass matrix is the same for both components: solved per component on
            # the scalar space (a quarter of the matrix entries, half of the CG work); the
            # right-hand side's first term is that matrix times u* (same quadrature)
            S, _ = self.V.sub(0).collapse()
            w, z = ufl.TrialFunction(S), ufl.TestFunction(S)
            self.correction = _ComponentwiseMass(A_coef * w * z * dx, gradient, self.V, self.u)
        else:
            a_c = A_coef * ufl.inner(u, v) * dx
            self.correction = _Linear(a_c, L_c, [], self.u, "cg" if fast else "lu", "gas_correction_", fast=fast)

    def _upward_order(self):
        """The velocity dofs node by node in increasing z (mesh coordinate 1; both components of a
        node together, ties in dof order): the predictor's unknowns for its Gauss-Seidel sweeps,
        which then run along the jet, from the inlet upwards (9 instead of 11 GMRES iterations on
        zhao2008-slot at 0.1 s, same tolerance)."""
        bs = self.V.dofmap.index_map_bs
        n_nodes = self.V.dofmap.index_map.size_local
        z = self.V.tabulate_dof_coordinates()[:n_nodes, 1]
        nodes = np.argsort(z, kind="stable")
        return (nodes[:, None] * bs + np.arange(bs)[None, :]).reshape(-1)

    def _cfl_setup(self):
        """What ``cfl()`` needs: per cell the velocity dofs, 1/h (h = UFL's CellDiameter, the
        longest edge of the triangle) and the centroid (the DG0 interpolation point)."""
        msh = self.mesh
        n_cells = msh.topology.index_map(2).size_local
        gdm = msh.geometry.dofmap.array.reshape(-1, 3)[:n_cells]
        X = msh.geometry.x[gdm][:, :, :2]
        h = np.max([np.linalg.norm(X[:, i] - X[:, j], axis=1) for i, j in ((0, 1), (0, 2), (1, 2))], axis=0)
        self._inv_h = np.ascontiguousarray(1.0 / h)
        self._vel_dofs = ip.dof_table(self.V, n_cells)
        self._u_cell = np.zeros((n_cells, 2))       # cell means of u^n (the front and back walls' speed)

    # ------------------------------------------------------------------ inputs
    def set_hydrostatic_pressure(self):
        """p = rho g (z_out - z): the rest state, so that the first steps carry no pressure wave."""
        rho_g, grav, z_out = self.params.rho_g, self.params.gravity, self.z_out
        self.p.interpolate(lambda x: rho_g * grav * (z_out - x[1]))

    def set_void_fraction(self, values, first=False):
        """New void fraction (dofs of eps_space); the old one becomes eps_n (both when ``first``)."""
        if first:
            self.eps_n.x.array[:] = values
        else:
            self.eps_n.x.array[:] = self.eps.x.array
        self.eps.x.array[:] = values

    def set_drag(self, beta_cell, beta_us_cell):
        """Cell drag coefficient (n_cells,) kg/m3/s and beta u_s (n_cells, 2) N/m3."""
        self.beta.x.array[:] = beta_cell
        self.beta_us.x.array[:] = np.asarray(beta_us_cell).reshape(-1)

    def inlet_superficial_speed(self, t):
        """U(t) = U f(t), f the linear ramp or the schedule (coupling.boundary.inlet_schedule): the
        superficial inlet velocity."""
        prm = self.params
        return prm.inlet_velocity * inlet_fraction(t, prm.ramp_time, prm.inlet_schedule)

    def inlet_speed(self, t):
        """U(t)/eps_in: the interstitial inlet speed that carries the superficial U(t) through
        the void fraction on the inlet (int_inlet eps u.n ds = -U |inlet| exactly, u constant there)."""
        return self.inlet_superficial_speed(t) / self.inlet_void_fraction()

    # ------------------------------------------------------------------ the step
    def cfl(self):
        """max over cells of |u| dt / h, |u| at the centroid, h the longest edge (numba, the
        values of the UFL expression sqrt(u.u) dt / CellDiameter interpolated into DG0)."""
        local = ip.max_centroid_speed_over_h(self.u.x.array, self._vel_dofs, self.params.degree, self._inv_h)
        return float(self.mesh.comm.allreduce(local * float(self.dt.value), op=MPI.MAX))

    def step(self, report_every=0):
        """Advance one step of dt (adapted to the CFL target first when adaptive); returns the CFL."""
        t_start = time.perf_counter()
        prm = self.params
        if prm.adaptive and self.steps > 0:
            c = max(self.last_cfl, 1e-12)
            dt = float(np.clip(float(self.dt.value) * min(prm.cfl_target / c, 1.2), prm.dt_min, prm.dt_max))
            self.dt.value = dt
        t_new = self.time + float(self.dt.value)
        self.u_in.value[:] = -self.inlet_speed(t_new) * self.n_in
        self.u_n.x.array[:] = self.u.x.array
        self.u_star.x.array[:] = self.u.x.array   # the predictor's initial guess: u* = u^n + O(dt)
        if self.params.front_back_gas is not None:
            self._update_front_back()
        self.predictor.solve()
        self.pressure.solve()
        self.u.x.array[:] = self.u_star.x.array   # the correction's initial guess: u^{n+1} - u* = O(dt grad phi)
        self.correction.solve()
        self.p.x.array[:] += self.phi.x.array
        if self.turbulence is not None:   # k, eps and mu_t with the new velocity, for the next step
            t_k = time.perf_counter()
            self.turbulence.step(float(self.dt.value), t_new)
            self.turbulence_s += time.perf_counter() - t_k
        self.time, self.steps = t_new, self.steps + 1
        self.last_cfl = self.cfl()
        self.step_s += time.perf_counter() - t_start
        if not np.all(np.isfinite(self.u.x.array)):
            raise FloatingPointError(f"gas: non-finite velocity at step {self.steps} (t = {self.time:.6g} s, "
                                     f"CFL {self.last_cfl:.3g})")
        if report_every and self.steps % report_every == 0:
            print(f"gas step {self.steps}: t = {self.time:.5g} s, dt = {float(self.dt.value):.3g} s, "
                  f"CFL = {self.last_cfl:.3g}, max|u| = {self.max_speed():.4g} m/s", flush=True)
        return self.last_cfl

    def split(self) -> dict:
        """Wall seconds spent in each system's assembly and solve, its Krylov iterations, the k-epsilon
        step (turbulence_s, with the k-epsilon gas only) and the rest of the steps (copies, CFL),
        totals since this object was made (not restored by a
        restart): the cost split of the gas."""
        out, used = {}, 0.0
        for name, system in (("predictor", self.predictor), ("pressure", self.pressure),
                             ("correction", self.correction)):
            out[f"{name}_assemble_s"] = system.assemble_s
            out[f"{name}_solve_s"] = system.solve_s
            out[f"{name}_iterations"] = system.iterations
            used += system.assemble_s + system.solve_s
        if self.turbulence is not None:
            out["turbulence_s"] = self.turbulence_s
            used += self.turbulence_s
        out["other_s"] = self.step_s - used
        return out

    def max_speed(self):
        """Largest nodal gas speed (m/s)."""
        uu = self.u.x.array.reshape(-1, 2)
        return float(np.sqrt((uu ** 2).sum(axis=1)).max())
