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

Fractional step (incremental pressure correction, IPCS), with A = rho eps/dt + beta:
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
stabilisation, WALL no-slip or slip (penalty on u.n). 2D planar meshes (x-z).
"""
from __future__ import annotations

import time

import numpy as np
import ufl
from dolfinx import fem, mesh as dmesh
from dolfinx.fem.petsc import (apply_lifting, assemble_matrix, assemble_vector, create_matrix,
                               create_vector, set_bc)
from mpi4py import MPI
from petsc4py import PETSc

from coupling import fast_assembly
from coupling import interpolate as ip
from coupling.params import GasParams
from meshes.tags import INLET, OUTLET, WALL


# Relative residual (to the right-hand side) at which the iterative solvers stop. The algebraic
# error they leave is then about 1e-9 of the solution per solve (measured against LU on
# zhao2008-slot) and a few 1e-8 after 40 steps of the test against LU (limit 1e-7): five orders
# below the splitting and discretisation errors of the step (O(dt), O(h^2) on cells of 4 d_p).
# 1e-10 cost one (GMRES) and two to three (CG) more iterations per solve for a digit the scheme
# cannot use; 1e-8 would leave 1.6e-7 after those 40 steps.
RTOL = {"gmres": 1e-9, "cg": 1e-9}


def _solver(comm, A, kind):
    """A PETSc KSP for one system of the fractional step.

    "lu": direct (MUMPS), the reference for the velocity systems; "cholesky": PETSc's own sparse
    Cholesky (nested-dissection ordering) for the small symmetric positive definite P1 pressure
    system, whose operator changes every step (eps, beta): a factorisation each step, four to
    five times cheaper than MUMPS at this size (about 1,300 dofs), same solution to round-off;
    "cg": conjugate gradients with Jacobi for the velocity correction, a mass matrix weighted by
    rho eps/dt + beta (symmetric positive definite, condition number of the mass matrix, a few
    iterations; per component in serial runs, _ComponentwiseMass); "gmres": GMRES with symmetric
    SOR (one local sweep each way, omega = 1) for the predictor, whose matrix is dominated by
    rho eps/dt + beta at the gas steps used here. SOR
    needs no set-up, where the block Jacobi / ILU(0) used before refactorised the reassembled
    matrix every step: on zhao2008-slot at 1 s, the same 9 iterations in 60% of the time. The
    iterative solvers start from the previous solution (the correction from u*) and stop at the
    relative residual ``RTOL`` (their results agree with LU to 1e-7 after 40 steps, tested).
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
        return ksp
    ksp.setType("cg" if kind == "cg" else "gmres")
    pc.setType("jacobi" if kind == "cg" else "sor")
    ksp.setTolerances(rtol=RTOL[kind], atol=1e-30, max_it=1000)
    ksp.setInitialGuessNonzero(True)
    return ksp


class _Linear:
    """One linear step: bilinear and linear forms compiled once, matrix reassembled each call.

    ``fast``: matrix and right-hand side are reassembled by coupling.fast_assembly (the same FFCx
    kernels called from numba into CSR and vector arrays, equal to dolfinx's to round-off) where
    the forms allow it (serial runs); otherwise, and always for the direct reference solver, by
    dolfinx, into PETSc's blocked format (BAIJ, 2x2 blocks of the vector P2 space) for the
    iterative velocity systems: the same matrix, inserted in half the time of AIJ.
    """

    def __init__(self, a, L, bcs, target, kind="lu", fast=False):
        self.a, self.L, self.bcs, self.target = fem.form(a), fem.form(L), bcs, target
        self.fast = fast_assembly.FastMatrix(self.a, bcs) if fast and fast_assembly.supported(self.a) else None
        self.fast_b = (fast_assembly.FastVector(self.L, self.fast, bcs)
                       if self.fast is not None and fast_assembly.supported_linear(self.L) else None)
        if self.fast is not None:
            self.A = self.fast.A
        else:
            blocked = kind in ("gmres", "cg") and target.function_space.dofmap.index_map_bs > 1
            self.A = create_matrix(self.a, "baij" if blocked else None)
        self.b = create_vector(self.L)
        self.ksp = _solver(target.function_space.mesh.comm, self.A, kind)
        self.assemble_s, self.solve_s, self.iterations = 0.0, 0.0, 0   # totals over the calls

    def solve(self):
        """Assemble A and b (with Dirichlet lifting) and solve into ``target``."""
        t0 = time.perf_counter()
        if self.fast is not None:
            self.fast.assemble()
        else:
            self.A.zeroEntries()
            assemble_matrix(self.A, self.a, bcs=self.bcs)
            self.A.assemble()
        if self.fast_b is not None:
            with self.b.localForm() as loc:
                self.fast_b.assemble(loc.array_w)   # with the lifting of self.fast's element matrices
        else:
            with self.b.localForm() as loc:
                loc.set(0.0)
            assemble_vector(self.b, self.L)
            apply_lifting(self.b, [self.a], [self.bcs])
        self.b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        set_bc(self.b, self.bcs)
        t1 = time.perf_counter()
        self.ksp.solve(self.b, self.target.vector)
        self.assemble_s += t1 - t0
        self.solve_s += time.perf_counter() - t1
        self.iterations += self.ksp.getIterationNumber()
        if self.ksp.getConvergedReason() < 0:
            raise FloatingPointError(f"gas: linear solver {self.ksp.getType()} did not converge "
                                     f"(reason {self.ksp.getConvergedReason()}, {self.ksp.getIterationNumber()} "
                                     "iterations)")
        self.target.x.scatter_forward()


class _ComponentwiseMass:
    """The velocity correction A u = A u* - c_p grad phi (L2 projection with the weight
    A = rho eps/dt + beta) solved per component: its vector matrix is the scalar weighted mass
    matrix times the 2x2 identity, so one scalar matrix (P2: 36 entries per cell instead of 144)
    and one CG solve per component give the same u as the vector system. ``a`` is the scalar
    bilinear form on V.sub(0)'s collapsed space, ``L`` the vector right-hand side on V; the
    solves start from u* and stop at RTOL["cg"] (coupling.fast_assembly assembles both)."""

    def __init__(self, a, L, V, target):
        self.a, self.L, self.bcs, self.target = fem.form(a), fem.form(L), [], target
        self.fast = fast_assembly.FastMatrix(self.a, [])
        self.fast_b = fast_assembly.FastVector(self.L)
        self.A = self.fast.A
        self.b = create_vector(self.L)
        self.ksp = _solver(V.mesh.comm, self.A, "cg")
        self.maps = [np.asarray(V.sub(k).collapse()[1], dtype=np.int64) for k in range(V.num_sub_spaces)]
        self.b_k, self.x_k = self.A.createVecLeft(), self.A.createVecRight()
        self.assemble_s, self.solve_s, self.iterations = 0.0, 0.0, 0

    def solve(self):
        """Assemble, then solve each component into ``target`` (which holds u* on entry)."""
        t0 = time.perf_counter()
        self.fast.assemble()
        with self.b.localForm() as loc:
            b = self.fast_b.assemble(loc.array_w)
        t1 = time.perf_counter()
        u = self.target.x.array
        for dofs in self.maps:
            self.b_k.array[:] = b[dofs]
            self.x_k.array[:] = u[dofs]
            self.ksp.solve(self.b_k, self.x_k)
            self.iterations += self.ksp.getIterationNumber()
            if self.ksp.getConvergedReason() < 0:
                raise FloatingPointError(f"gas: linear solver cg did not converge (reason "
                                         f"{self.ksp.getConvergedReason()}, "
                                         f"{self.ksp.getIterationNumber()} iterations)")
            u[dofs] = self.x_k.array
        self.target.x.scatter_forward()
        self.assemble_s += t1 - t0
        self.solve_s += time.perf_counter() - t1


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
        self._forms(facet_tags)
        self._cfl_setup()
        self.time, self.steps, self.last_cfl = 0.0, 0, 0.0
        self.step_s = 0.0   # wall seconds inside step(), for split()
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
        """|inlet| (m, the inlet's length in the plane) and the form int_inlet eps ds."""
        ds = ufl.Measure("ds", domain=self.mesh, subdomain_data=facet_tags)
        self._inlet_length = self.mesh.comm.allreduce(fem.assemble_scalar(fem.form(1.0 * ds(INLET))))
        self._inlet_eps = fem.form(self.eps * ds(INLET))

    def inlet_void_fraction(self):
        """eps_in = int_inlet eps ds / |inlet|: the mean void fraction on the inlet (1 without particles)."""
        return self.mesh.comm.allreduce(fem.assemble_scalar(self._inlet_eps)) / self._inlet_length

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

    def _coefficients(self):
        """c_p and g_c of the module docstring: eps (model A) or 1 (model B)."""
        if self.params.model == "A":
            return self.eps, self.eps
        return 1.0, 1.0

    def _forms(self, facet_tags):
        msh, prm = self.mesh, self.params
        u, v = ufl.TrialFunction(self.V), ufl.TestFunction(self.V)
        phi, q = ufl.TrialFunction(self.Q), ufl.TestFunction(self.Q)
        eps, eps_n, u_n, dt, rho, mu = self.eps, self.eps_n, self.u_n, self.dt, self.rho, self.mu
        beta, beta_us, g = self.beta, self.beta_us, self.g
        c_p, g_c = self._coefficients()
        n, h = ufl.FacetNormal(msh), ufl.CellDiameter(msh)
        ds = ufl.Measure("ds", domain=msh, subdomain_data=facet_tags)
        dx = ufl.dx(metadata={"quadrature_degree": 2 * prm.degree + 1})

        def tau(w):
            return mu * (ufl.grad(w) + ufl.grad(w).T) - 2.0 / 3.0 * mu * ufl.div(w) * ufl.Identity(2)

        # 1. predictor: residual R(u) of the momentum equation with p^n
        residual = (rho * eps * ((u - u_n) / dt + ufl.dot(ufl.grad(u), u_n)) + beta * u - beta_us
                    + c_p * ufl.grad(self.p) - g_c * rho * g)
        F = (ufl.inner(rho * eps * ((u - u_n) / dt + ufl.dot(ufl.grad(u), u_n)), v) * dx
             + ufl.inner(eps * tau(u), ufl.grad(v)) * dx
             + ufl.inner(beta * u - beta_us, v) * dx
             + ufl.inner(c_p * ufl.grad(self.p) - g_c * rho * g, v) * dx)
        un_out = ufl.dot(u_n, n)
        F += 0.5 * rho * eps * (abs(un_out) - un_out) * ufl.inner(u, v) * ds(OUTLET)   # backflow
        if prm.supg:
            nu = mu / rho
            speed = ufl.sqrt(ufl.dot(u_n, u_n))
            tau_s = 1.0 / ufl.sqrt((2.0 / dt) ** 2 + (2.0 * speed / h) ** 2 + (4.0 * nu / h ** 2) ** 2
                                   + (beta / (rho * eps)) ** 2)
            F += tau_s * ufl.inner(residual, ufl.dot(ufl.grad(v), u_n)) * dx
        if prm.wall == "slip":
            F += prm.wall_penalty * mu * eps / h * ufl.dot(u, n) * ufl.dot(v, n) * ds(WALL)
        fast = prm.linear_solver == "iterative"
        self.predictor = _Linear(ufl.lhs(F), ufl.rhs(F), self.bcs_u, self.u_star,
                                 "gmres" if prm.linear_solver == "iterative" else "lu", fast=fast)

        # 2. pressure increment
        A_coef = rho * eps / dt + beta
        a_p = eps * c_p / A_coef * ufl.inner(ufl.grad(phi), ufl.grad(q)) * ufl.dx
        L_p = (ufl.inner(eps * self.u_star, ufl.grad(q)) * ufl.dx
               - eps * ufl.dot(self.u_star, n) * q * ds(INLET)
               - (eps - eps_n) / dt * q * ufl.dx)
        self.pressure = _Linear(a_p, L_p, self.bcs_p, self.phi, "cholesky", fast=fast)

        # 3. velocity correction
        L_c = A_coef * ufl.inner(self.u_star, v) * dx - c_p * ufl.inner(ufl.grad(self.phi), v) * dx
        if fast and msh.comm.size == 1:
            # the weighted mass matrix is the same for both components: solved per component on
            # the scalar space (a quarter of the matrix entries, half of the CG work)
            S, _ = self.V.sub(0).collapse()
            w, z = ufl.TrialFunction(S), ufl.TestFunction(S)
            self.correction = _ComponentwiseMass(A_coef * w * z * dx, L_c, self.V, self.u)
        else:
            a_c = A_coef * ufl.inner(u, v) * dx
            self.correction = _Linear(a_c, L_c, [], self.u, "cg" if fast else "lu", fast=fast)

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
        """U(t) = U min(1, t / ramp_time) (linear ramp): the superficial inlet velocity."""
        prm = self.params
        if prm.ramp_time <= 0.0:
            return prm.inlet_velocity
        return prm.inlet_velocity * min(1.0, t / prm.ramp_time)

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
        self.predictor.solve()
        self.pressure.solve()
        self.u.x.array[:] = self.u_star.x.array   # the correction's initial guess: u^{n+1} - u* = O(dt grad phi)
        self.correction.solve()
        self.p.x.array[:] += self.phi.x.array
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
        """Wall seconds spent in each system's assembly and solve, its Krylov iterations, and the
        rest of the steps (copies, CFL), totals since this object was made (not restored by a
        restart): the cost split of the gas."""
        out, used = {}, 0.0
        for name, system in (("predictor", self.predictor), ("pressure", self.pressure),
                             ("correction", self.correction)):
            out[f"{name}_assemble_s"] = system.assemble_s
            out[f"{name}_solve_s"] = system.solve_s
            out[f"{name}_iterations"] = system.iterations
            used += system.assemble_s + system.solve_s
        out["other_s"] = self.step_s - used
        return out

    def max_speed(self):
        """Largest nodal gas speed (m/s)."""
        uu = self.u.x.array.reshape(-1, 2)
        return float(np.sqrt((uu ** 2).sum(axis=1)).max())
