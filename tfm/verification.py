"""Verification cases of the two-fluid model (issue 5) against analytic and hand-computed results.

Each case takes keyword overrides and returns records {name, measured, expected, rel_error, unit,
note, tolerance} (meshes.verification_record). ``CASES`` maps case names to functions, ``SLOW`` those
that take minutes (minimum_fluidisation, tfm.fluidisation); ``spoutbed verify`` runs them as ``tfm.NAME`` (studies/runs/verify.py).
The set-ups (``mms_errors``, ``HaffCooling``, ``ClosureStates``/``CLOSURE_CHECKS``,
``closed_box_transport``) are what tests/tfm/test_flow_mms.py, test_granular_energy_verification.py,
test_closures.py and test_solids_continuity.py call.
"""
from __future__ import annotations

import math

import numpy as np
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import NonlinearProblem
from dolfinx.nls.petsc import NewtonSolver
from mpi4py import MPI
from petsc4py import PETSc

from coupling.fem.cellwise import CellwiseFields
from meshes.verification_record import record
from tfm.closures import (algebraic_temperature, frictional_stress, granular_energy, granular_viscosity,
                          johnson_jackson_wall, radial_distribution, solids_pressure, strain_rate)
from tfm.coupled_forms import streamline_upwind
from tfm.phase_momentum import gas_stress, phase_continuity_residual, phase_momentum_residual
from tfm.pressure_stabilisation import pressure_stabilisation, stabilisation_parameter
from tfm.solids_continuity import SolidsContinuity
from tfm.fluidisation import minimum_fluidisation


# ----------------------------------------------------------------------------- manufactured solution
MMS_RHO, MMS_MU, MMS_BETA = 1.0, 0.1, 5.0
MMS_EXPECTED_ORDERS = {"|u|L2": 3.0, "|u|H1": 2.0, "|p|L2": 2.0}
"""Taylor-Hood P2-P1: the element's approximation orders."""
MMS_EXPECTED_ORDERS_P1 = {"|u|L2": 2.0, "|u|H1": 1.0, "|p|L2": 1.0}
"""PSPG-stabilised P1-P1 (tfm.pressure_stabilisation): the element's orders for u; for p the
proven lower bound O(h) (Franca & Hughes, Comput. Methods Appl. Mech. Eng. 69 (1988) 89), which
the smooth solution exceeds (measured 1.70 on N 32 -> 64 and 64 -> 128): checked one-sided."""
MMS_ONE_SIDED_P1 = {"|p|L2"}
MMS_CASES = {2: (MMS_EXPECTED_ORDERS, set(), 4, 4), 1: (MMS_EXPECTED_ORDERS_P1, MMS_ONE_SIDED_P1, 16, 4)}
"""velocity degree -> (expected orders, orders that are lower bounds, coarsest N, levels) of the verify case."""


def mms_exact_fields(x):
    """The manufactured fields on the unit square: alpha = 0.7 + 0.2 sin(pi x) cos(pi y),
    u = (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y)) (zero on the boundary),
    p = cos(pi x) cos(pi y)."""
    pi = math.pi
    alpha = 0.7 + 0.2 * ufl.sin(pi * x[0]) * ufl.cos(pi * x[1])
    u = ufl.as_vector((ufl.sin(pi * x[0]) ** 2 * ufl.sin(2 * pi * x[1]),
                       -ufl.sin(2 * pi * x[0]) * ufl.sin(pi * x[1]) ** 2))
    p = ufl.cos(pi * x[0]) * ufl.cos(pi * x[1])
    return alpha, u, p


def mms_errors(n, velocity_degree=2, stabilise=None, streamline=False):
    """Steady phase momentum and continuity of tfm/phase_momentum.py on Taylor-Hood P2-P1, on the
    n x n unit square (rho 1, mu 0.1, beta 5 against resting solids), with the sources f (momentum)
    and g = div(alpha u) that make ``mms_exact_fields`` the exact solution (UFL differentiation of the
    strong form); u = 0 on the boundary, p pinned at the corner (0, 0). Newton to 1e-12.
    ``stabilise`` (default: for P1) adds the PSPG term, ``streamline`` the SUPG term of
    tfm.coupled_forms.streamline_upwind, both with the strong residual including the source.
    Returns (|u_h - u|_L2, |u_h - u|_H1, |p_h - p|_L2 with the mean removed, Newton iterations)."""
    m = mesh.create_unit_square(MPI.COMM_WORLD, n, n)
    cell = m.ufl_cell()
    W = fem.FunctionSpace(m, ufl.MixedElement([ufl.VectorElement("CG", cell, velocity_degree),
                                                ufl.FiniteElement("CG", cell, 1)]))
    x = ufl.SpatialCoordinate(m)
    alpha, u_e, p_e = mms_exact_fields(x)
    rho, mu, beta = (fem.Constant(m, PETSc.ScalarType(c)) for c in (MMS_RHO, MMS_MU, MMS_BETA))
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
    strong = (ufl.div(alpha * rho * ufl.outer(u, u)) - ufl.div(gas_stress(alpha, mu, u)) + alpha * ufl.grad(p)
              + beta * u - f)
    if velocity_degree == 1 if stabilise is None else stabilise:
        F += pressure_stabilisation(stabilisation_parameter(alpha, rho, mu, beta, ufl.CellDiameter(m)), strong, q, dx)
    if streamline:
        F += streamline_upwind(alpha, rho, mu, beta, u, ufl.CellDiameter(m), None, v, strong, dx)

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
    if not converged:
        raise RuntimeError(f"MMS: Newton did not converge on the {n} x {n} mesh")

    u_h, p_h = w.split()
    e_u = u_h - u_e
    e_p = p_h - p_e

    def integral(expr):
        return m.comm.allreduce(fem.assemble_scalar(fem.form(expr * dx)), op=MPI.SUM)

    l2_u = math.sqrt(integral(ufl.inner(e_u, e_u)))
    h1_u = math.sqrt(integral(ufl.inner(ufl.grad(e_u), ufl.grad(e_u))))
    l2_p = math.sqrt(integral(e_p ** 2) - integral(e_p) ** 2)  # |Omega| = 1
    return l2_u, h1_u, l2_p, iterations


def mms_orders(sizes, velocity_degree=2):
    """(errors (len(sizes), 3), observed orders log2(e_coarse/e_fine) (len(sizes) - 1, 3)) for meshes
    n = sizes, each twice the previous; columns |u|L2, |u|H1, |p|L2."""
    errors = np.array([mms_errors(n, velocity_degree)[:3] for n in sizes])
    return errors, np.log2(errors[:-1] / errors[1:])


def flow_mms(coarsest=None, levels=None, velocity_degree=2):
    """Manufactured solution of the gas momentum + continuity discretisation (variable volume
    fraction, drag, divergence-form convection): observed orders on the two finest meshes against
    the element's orders (P2-P1: |u|L2 3, |u|H1 2, |p|L2 2; stabilised P1-P1, velocity_degree 1:
    2, 1 and at least 1 for p); within 0.2 of each, or above a lower bound less 0.2."""
    expected_orders, lower_bounds, default_coarsest, default_levels = MMS_CASES[velocity_degree]
    coarsest = default_coarsest if coarsest is None else coarsest
    levels = default_levels if levels is None else levels
    sizes = [coarsest * 2 ** k for k in range(levels)]
    errors, rates = mms_orders(sizes, velocity_degree)
    records = []
    for col, (name, expected) in enumerate(expected_orders.items()):
        shown = ", ".join(f"{e:.3e}" for e in errors[:, col])
        rate, tolerance = rates[-1, col], 0.2 / expected
        what = "the element's order"
        if name in lower_bounds:  # one-sided: any order above the bound passes
            what = "at least this (a proven lower bound)"
            if rate >= expected - 0.2:
                tolerance = max(tolerance, abs(rate - expected) / expected)
        records.append(record(f"{name} order, N {sizes[-2]}->{sizes[-1]}", rate, expected, "-",
                              f"errors on N = {sizes}: {shown}; expected: {what}", tolerance=tolerance))
    return records


# ----------------------------------------------------------------------------- granular temperature
class HaffCooling:
    """Homogeneous cooling: a bed at rest (u_s = 0), uniform alpha_s and Theta, no production and no
    gas. Seed 001 Eq. 3 reduces to 3/2 alpha_s rho_s dTheta/dt = -D Theta^(3/2), i.e.
    dTheta/dt = -c Theta^(3/2), c = 2 D/(3 alpha_s rho_s) = 8 (1 - e^2) alpha_s g0/(d sqrt(pi)), whose
    exact solution is Theta(t) = Theta_0/(1 + c sqrt(Theta_0) t/2)^2 (Haff, J. Fluid Mech. 134
    (1983) 401). The scheme is the coupled solver's own granular energy step
    (tfm/granular_energy_step.py: DG0, backward Euler, dissipation linearised about the old Theta),
    driven alone on a 2 x 2 box of a TFMSolver whose bed is patched at alpha_s everywhere; the gas
    is given a negligible density and viscosity (1e-30), so that its drag exchange vanishes."""

    def __init__(self, diameter=2.03e-3, density=2380.0, restitution=0.9, alpha_s=0.5, theta_0=0.01,
                 t_end=0.02, alpha_max=0.65):
        from meshes.rectangle import tagged_rectangle
        from tfm.params import Closures, Gas, GranularTemperaturePDE, Particles, TFMParams, WallNoSlip
        from tfm.solver import TFMSolver

        self.d, self.rho_s, self.e, self.alpha_s = diameter, density, restitution, alpha_s
        self.theta_0, self.t_end, self.alpha_max = theta_0, t_end, alpha_max
        m, facet_tags = tagged_rectangle(1.0, 1.0, 2, 2)
        params = TFMParams(particles=Particles(d=diameter, rho_s=density, e_ss=restitution, alpha_max=alpha_max),
                           gas=Gas(rho_g=1e-30, mu_g=1e-30),
                           closures=Closures(granular_temperature=GranularTemperaturePDE()),
                           solids_wall=WallNoSlip(), element="P1-P1", initial_alpha_s=alpha_s, bed_height=2.0)
        self.solver = TFMSolver(m, facet_tags, params)
        self.solver.patch_bed()
        self.theta = self.solver.theta

    def exact(self, t):
        """Haff's law Theta(t) (m2/s2), with g0 of Lun et al. at alpha_s."""
        g0 = 1.0 / (1.0 - (self.alpha_s / self.alpha_max) ** (1.0 / 3.0))
        c = 8.0 * (1.0 - self.e ** 2) * self.alpha_s * g0 / (self.d * math.sqrt(math.pi))
        return self.theta_0 / (1.0 + 0.5 * c * math.sqrt(self.theta_0) * t) ** 2

    def run(self, n_steps):
        """n_steps steps of t_end/n_steps from Theta_0; returns (Theta dofs at t_end, lowest Theta
        seen, number of steps with a Theta < 0)."""
        self.solver.c.dt.value = self.t_end / n_steps
        self.theta.x.array[:] = self.theta_0
        lowest, negative = self.theta_0, 0
        for _ in range(n_steps):
            self.solver.granular_energy.step()
            step_min = float(self.theta.x.array.min())
            lowest, negative = min(lowest, step_min), negative + (step_min < 0.0)
        return self.theta.x.array.copy(), lowest, negative

    def convergence(self, steps=(10, 20, 40, 80, 160)):
        """{steps, errors (relative, of the mean Theta at t_end), orders, lowest, negative steps,
        spread (largest max - min of Theta over the dofs at t_end)} over the step counts."""
        exact = self.exact(self.t_end)
        errors, lowest, negative, spread = [], self.theta_0, 0, 0.0
        for n in steps:
            theta, low, neg = self.run(n)
            errors.append(abs(theta.mean() - exact) / exact)
            lowest, negative, spread = min(lowest, low), negative + neg, max(spread, float(np.ptp(theta)))
        orders = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
        return {"steps": list(steps), "errors": errors, "orders": orders, "lowest": lowest,
                "negative": negative, "spread": spread, "exact": exact, "theta": theta.mean()}


def granular_temperature_haff(diameter=2.03e-3, density=2380.0, restitution=0.9, alpha_s=0.5, theta_0=0.01,
                              t_end=0.02):
    """Granular temperature equation against Haff's law of homogeneous cooling,
    Theta(t) = Theta_0/(1 + c sqrt(Theta_0) t/2)^2: Theta(t_end) at dt = T/160 (1 %), first order in
    dt on the two finest pairs of steps (within 0.2), and Theta >= 0 at every step."""
    cooling = HaffCooling(diameter, density, restitution, alpha_s, theta_0, t_end)
    res = cooling.convergence()
    steps, errors, orders = res["steps"], res["errors"], res["orders"]
    note = (f"dt = T/{', T/'.join(map(str, steps))}; relative errors {', '.join(f'{e:.3e}' for e in errors)}; "
            f"alpha_s {alpha_s:g}, d {diameter:g} m, e {restitution:g}, Theta_0 {theta_0:g} m2/s2")
    return [record(f"Theta(t = {t_end:g} s), dt = T/{steps[-1]}", res["theta"], res["exact"], "m2/s2",
                   note + "; expected: Haff (1983)", tolerance=0.01),
            record(f"order in dt, T/{steps[-2]}->T/{steps[-1]}", orders[-1], 1.0, "-", note, tolerance=0.2),
            record(f"order in dt, T/{steps[-3]}->T/{steps[-2]}", orders[-2], 1.0, "-", note, tolerance=0.2),
            record("steps with Theta < 0", res["negative"], 0.0, "-",
                   f"over all {sum(steps)} steps; lowest Theta {res['lowest']:.4e} m2/s2", tolerance=0.0)]


# ----------------------------------------------------------------------------- closures
CLOSURE_STATES = {"alpha_s": [0.3, 0.55, 0.6], "theta": [0.01, 1e-3, 0.05],
                  "d11": [1.0, 0.0, -0.5], "d12": [0.5, 2.0, 0.1], "d22": [-0.2, 0.0, 0.3]}
"""Glass beads of seed 001 (rho_s 2380 kg/m3, d 2.03 mm, e 0.9, alpha_max 0.65, alpha_fr 0.5,
phi 28.5 deg) at three states (alpha_s, Theta m2/s2; strain rate D11, D12, D22 1/s):
  S1 (0.30, 0.01;  1.0, 0.5, -0.2)   below friction
  S2 (0.55, 0.001; 0.0, 2.0,  0.0)   pure shear, frictional
  S3 (0.60, 0.05; -0.5, 0.1,  0.3)   compressing, frictional
g0 by hand: S1 (0.3/0.65)^(1/3) = 0.77280, g0 = 1/0.22720 = 4.40148; S2 (0.84615)^(1/3) = 0.94584,
g0 = 18.4629; S3 (0.92308)^(1/3) = 0.97367, g0 = 37.9822."""


class ClosureStates:
    """The closures' arguments as DG0 fields, one state of CLOSURE_STATES per cell (CellwiseFields)."""

    def __init__(self):
        self.cells = CellwiseFields(3, list(CLOSURE_STATES) + ["beta"])
        m = self.cells.mesh

        def const(v):
            return fem.Constant(m, PETSc.ScalarType(v))

        self.rho_s, self.d, self.e = const(2380.0), const(2.03e-3), const(0.9)
        self.alpha_max, self.alpha_fr = const(0.65), const(0.5)
        f = self.cells
        self.a, self.theta, self.beta = f["alpha_s"], f["theta"], f["beta"]
        self.D = ufl.as_matrix([[f["d11"], f["d12"]], [f["d12"], f["d22"]]])
        self.g0 = radial_distribution.radial_distribution_lun(self.a, self.alpha_max)
        self.kinetic_args = (self.a, self.rho_s, self.d, self.theta, self.e, self.g0)
        self.p_fr = frictional_stress.frictional_pressure_johnson_jackson(self.a, self.alpha_fr, self.alpha_max)
        self.wall_args = (self.a, self.rho_s, self.theta, self.g0, self.alpha_max, 0.4)

    def values(self, expression, beta=0.0):
        """The expression at S1, S2, S3 (ndarray (3,))."""
        return self.cells.compile(expression)(**CLOSURE_STATES, beta=beta)


UNITS = {"radial_distribution_lun": "-", "solids_pressure_lun": "Pa", "viscosity_syamlal_obrien": "Pa s",
         "viscosity_gidaspow": "Pa s", "bulk_viscosity_lun": "Pa s", "frictional_pressure_jj": "Pa",
         "second_invariant_deviatoric": "1/s2", "frictional_viscosity_schaeffer": "Pa s",
         "collisional_dissipation": "W/m3", "dissipation_coefficient*Theta^1.5": "W/m3", "interphase_exchange": "W/m3",
         "conductivity_syamlal": "kg/m/s", "conductivity_gidaspow": "kg/m/s", "algebraic_theta": "m2/s2",
         "algebraic_theta_beta_500": "m2/s2", "jj_wall_shear_coefficient": "kg/m2/s", "jj_wall_energy_flux": "W/m2"}


def _check(name, build, expected, rtol, hand, beta=0.0):
    return {"name": name, "build": build, "expected": expected, "rtol": rtol, "hand": hand, "beta": beta,
            "unit": UNITS[name]}


CLOSURE_CHECKS = [
    _check("radial_distribution_lun", lambda s: s.g0,
           [4.401483806246266, 18.4628960423368, 37.98221484167472], 1e-12,
           "g0 = 1/(1 - (alpha_s/alpha_max)^(1/3)): S1 1/0.22720 = 4.40148"),
    _check("solids_pressure_lun", lambda s: solids_pressure.solids_pressure_lun(s.a, s.rho_s, s.theta, s.e, s.g0),
           [42.96631758932211, 51.819975621585435, 6254.600718505911], 1e-12,
           "S1: 0.3 * 2380 * 0.01 * (1 + 2 * 1.9 * 0.3 * 4.40148) = 7.14 * 6.01769 = 42.9663 Pa"),
    _check("viscosity_syamlal_obrien", lambda s: granular_viscosity.viscosity_syamlal_obrien(*s.kinetic_args),
           [0.21930150910122342, 0.8986608797531916, 15.443996950726216], 1e-12,
           "S1: col = 0.8 * 0.09 * 2380 * 2.03e-3 * 4.40148 * 1.9 * sqrt(0.01/pi) = 0.164128; kin = 0.3 * 2380 "
           "* 2.03e-3 * sqrt(0.01 pi)/(6 * 2.1) * (1 + 0.4 * 1.9 * 1.7 * 0.3 * 4.40148) = 0.020355 * 2.71061 "
           "= 0.055173; mu_s = 0.219302 Pa s"),
    _check("viscosity_gidaspow", lambda s: granular_viscosity.viscosity_gidaspow(*s.kinetic_args),
           [0.26058060788270626, 0.9489578748805104, 16.178773595242376], 1e-12,
           "S1: kin = 10 * 2380 * 2.03e-3 * sqrt(0.01 pi)/(96 * 1.9 * 4.40148) * (1 + 0.8 * 4.40148 * 0.3 "
           "* 1.9)^2 = 0.010652 * 9.1118 = 0.096452; mu_s = 0.164128 + 0.096452 = 0.260581 Pa s"),
    _check("bulk_viscosity_lun", lambda s: granular_viscosity.bulk_viscosity_lun(*s.kinetic_args),
           [0.27354703638374445, 1.2195948997723791, 21.113400460515056], 1e-12,
           "lambda_s = 5/3 mu_s,col: S1 5/3 * 0.164128 = 0.273547 Pa s"),
    _check("frictional_pressure_jj", lambda s: s.p_fr, [0.0, 12.5, 1600.0], 1e-11,
           "S1 below alpha_fr: 0. S2: 0.05 * 0.05^2/0.1^5 = 12.5 Pa. S3: 0.05 * 0.1^2/0.05^5 = 1600 Pa"),
    _check("second_invariant_deviatoric", lambda s: strain_rate.second_invariant_deviatoric(s.D),
           [0.6633333333333333, 4.0, 0.17333333333333334], 1e-12,
           "I_2D = 1/6[(D11-D22)^2 + D22^2 + D11^2] + D12^2 (D33 = 0): S1 (1.44 + 0.04 + 1)/6 + 0.25 = 0.66333; "
           "S2 4; S3 (0.64 + 0.09 + 0.25)/6 + 0.01 = 0.173333 1/s2"),
    _check("frictional_viscosity_schaeffer",
           lambda s: frictional_stress.frictional_viscosity_schaeffer(
               s.p_fr, s.a, s.alpha_fr, strain_rate.second_invariant_deviatoric(s.D)),
           [0.0, 1.4911211239473792, 916.8785897791184], 1e-11,
           "S2: 12.5 sin(28.5 deg)/(2 sqrt(4 + 1e-8)) = 12.5 * 0.477159/4 = 1.49112 Pa s; S3: 1600 * 0.477159 "
           "/(2 * 0.416333) = 916.88 Pa s (below the 1000 Pa s bound); S1 0"),
    _check("collisional_dissipation",
           lambda s: granular_energy.collisional_dissipation(s.a, s.rho_s, s.d, s.theta, s.e, s.g0),
           [597.4237005153485, 266.358176562193, 230557.16487252244], 1e-12,
           "S1: 12 (1 - 0.81) 0.09 * 2380 * 4.40148 * 0.01^1.5/(2.03e-3 sqrt(pi)) = 597.424 W/m3"),
    _check("dissipation_coefficient*Theta^1.5",
           lambda s: granular_energy.dissipation_coefficient(s.a, s.rho_s, s.d, s.e, s.g0) * s.theta ** 1.5,
           [597.4237005153485, 266.358176562193, 230557.16487252244], 1e-12,
           "D Theta^(3/2) equals the collisional dissipation (the same hand values)"),
    _check("interphase_exchange", lambda s: granular_energy.interphase_exchange(s.beta, s.theta),
           [-15.0, -1.5, -75.0], 1e-12, "phi_s = -3 beta Theta, beta 500: S1 -15, S2 -1.5, S3 -75 W/m3", beta=500.0),
    _check("conductivity_syamlal", lambda s: granular_energy.conductivity_syamlal(*s.kinetic_args),
           [0.7385774396427481, 2.905687228528762, 49.7472079013471], 1e-12,
           "eta = 0.95; S1: 15 * 2.03e-3 * 2380 * 0.3 * sqrt(0.01 pi)/(4 * 9.65) * (1 + 2.4 * 0.9025 * 0.8 "
           "* 0.3 * 4.40148 + 16/(15 pi) * 9.65 * 0.95 * 0.3 * 4.40148) = 0.100005 * 7.38537 = 0.738577 kg/m/s"),
    _check("conductivity_gidaspow", lambda s: granular_energy.conductivity_gidaspow(*s.kinetic_args),
           [1.0537148228953934, 3.5884403975996113, 60.74040782571928], 1e-12,
           "Gidaspow (1994): k = 150 rho_s d sqrt(pi Theta)/(384 (1+e) g0) [1 + 6/5 alpha_s g0 (1+e)]^2 "
           "+ 2 alpha_s^2 rho_s d g0 (1+e) sqrt(Theta/pi); S1: 0.0400 * 16.085 + 0.41032 = 1.053714 kg/m/s"),
    _check("algebraic_theta",
           lambda s: algebraic_temperature.algebraic_granular_temperature(s.a, s.rho_s, s.d, s.e, s.g0, s.D,
                                                                         beta=s.beta),
           [3.5857572841003506e-06, 5.3982101325482516e-05, 5.2546003632598005e-06], 1e-9,
           "roots of -p_col tr D + 2 mu_s D:D + (lambda_s - 2/3 mu_s)(tr D)^2 = gamma + 3 beta Theta, "
           "p_col = 2 (1 + e) rho_s g0 alpha_s^2 Theta, Syamlal-O'Brien mu_s, Lun lambda_s, by 300 geometric "
           "bisections on [1e-30, 100] (not the closed form); beta 0"),
    _check("algebraic_theta_beta_500",
           lambda s: algebraic_temperature.algebraic_granular_temperature(s.a, s.rho_s, s.d, s.e, s.g0, s.D,
                                                                         beta=s.beta),
           [2.0942151818051464e-06, 5.2689433349520774e-05, 5.032757393628546e-06], 1e-9,
           "as above with the exchange sink 3 beta Theta, beta 500 kg/m3/s", beta=500.0),
    _check("jj_wall_shear_coefficient",
           lambda s: johnson_jackson_wall.wall_shear_coefficient(*s.wall_args),
           [175.38934430867909, 426.5258481607243, 6768.608265419968], 1e-12,
           "S1: c_w = pi sqrt(3) 0.4 * 0.3 * 2380 * 4.40148 * 0.1/(6 * 0.65) = 175.389 kg/m2/s (specularity 0.4)"),
    _check("jj_wall_energy_flux",
           lambda s: johnson_jackson_wall.wall_energy_flux(*s.wall_args, 0.9, 0.25),
           [42.59768699897043, 106.32756237336656, 1451.0203968994056], 1e-12,
           "S1, |u_slip|^2 = 0.25, e_w = 0.9: q_w = 175.389 * 0.25 - sqrt(3) pi 0.19 * 0.3 * 2380 * 4.40148 "
           "* 1e-3/(4 * 0.65) = 43.847 - 1.2500 = 42.598 W/m2"),
]
"""Every kinetic-theory closure at S1-S3 against values computed by hand (the ``hand`` text shows the
working for S1) or, for the algebraic Theta, by bisection of its defining balance; rtol per check."""


def closure_values(states: ClosureStates, check: dict) -> np.ndarray:
    """One CLOSURE_CHECKS entry evaluated at S1, S2, S3."""
    return states.values(check["build"](states), beta=check["beta"])


def closures():
    """Every closure (Lun g0 and solids pressure; Syamlal-O'Brien, Gidaspow and Lun viscosities;
    Johnson-Jackson frictional pressure, Schaeffer viscosity; dissipation, exchange, conductivities;
    algebraic Theta; Johnson-Jackson wall terms) at three states against hand-computed values;
    the record shows the state with the largest relative error (tolerance 1e-12 to 1e-9)."""
    states = ClosureStates()
    records = []
    for check in CLOSURE_CHECKS:
        got, want = closure_values(states, check), np.asarray(check["expected"], float)
        rel = np.where(want != 0, np.abs(got - want) / np.where(want != 0, np.abs(want), 1.0), np.abs(got))
        i = int(np.argmax(rel))
        records.append(record(f"{check['name']} (S{i + 1})", got[i], want[i], check["unit"],
                              "expected: by hand; " + check["hand"], tolerance=check["rtol"]))
    return records


# ----------------------------------------------------------------------------- solids continuity
def closed_box_transport(cells=16, steps=1000, courant=0.9, alpha_max=0.65):
    """A patched bed (alpha_s = alpha_max below y = 0.4, empty above) in the closed unit box, stirred
    by DG0 upwind transport (tfm/solids_continuity.py) for ``steps`` steps at the given Courant number
    with the rotating, divergence-free velocity u = curl psi_h, psi_h the CG2 interpolant of
    sin^2(pi x) sin^2(pi y)/pi (zero on the walls, so u.n = 0 there). Returns a dict: mass0, mass
    (int alpha_s dx before and after), lowest, highest alpha_s seen, excess (largest round-off
    excursion reset onto a bound), out_of_bounds (steps with an alpha_s outside [0, alpha_max] after
    the step), moved (fraction of cells changed by more than 0.05), t (s simulated), dt."""
    m = mesh.create_unit_square(MPI.COMM_WORLD, cells, cells)
    psi = fem.Function(fem.FunctionSpace(m, ("CG", 2)))
    psi.interpolate(lambda x: np.sin(np.pi * x[0]) ** 2 * np.sin(np.pi * x[1]) ** 2 / np.pi)
    u = ufl.as_vector((psi.dx(1), -psi.dx(0)))
    alpha = fem.Function(fem.FunctionSpace(m, ("DG", 0)))
    alpha.interpolate(lambda x: np.where(x[1] < 0.4, alpha_max, 0.0))
    initial = alpha.x.array.copy()
    transport = SolidsContinuity(alpha, u)
    total = fem.form(alpha * ufl.dx)
    mass0 = fem.assemble_scalar(total)
    dt = courant / transport.courant(1.0)
    lo, hi, excess, out = 1.0, 0.0, 0.0, 0
    for _ in range(steps):
        excess = max(excess, transport.step(dt, upper=alpha_max))
        a = alpha.x.array
        lo, hi = min(lo, float(a.min())), max(hi, float(a.max()))
        out += bool(a.min() < 0.0 or a.max() > alpha_max)
    return {"mass0": mass0, "mass": fem.assemble_scalar(total), "lowest": lo, "highest": hi, "excess": excess,
            "out_of_bounds": out, "moved": float(np.mean(np.abs(alpha.x.array - initial) > 0.05)),
            "t": steps * dt, "dt": dt, "courant": transport.courant(dt)}


def solids_mass_closed_box(cells=16, steps=1000, courant=0.9):
    """Solids mass in a closed box stirred for 1000 steps by the DG0 upwind solids continuity stays
    what it was (relative 1e-10; expected: the initial mass, exact for the discrete fluxes), and
    0 <= alpha_s <= alpha_max after every step."""
    res = closed_box_transport(cells, steps, courant)
    note = (f"{cells} x {cells} x 2 cells, {steps} steps at Courant {courant:g} (t = {res['t']:.3f}), "
            f"{100 * res['moved']:.0f} % of the cells changed by > 0.05")
    return [record(f"solids volume after {steps} steps", res["mass"], res["mass0"], "m2",
                   note + "; expected: the initial volume", tolerance=1e-10),
            record("steps with alpha_s outside [0, 0.65]", res["out_of_bounds"], 0.0, "-",
                   f"alpha_s in [{res['lowest']:.3e}, {res['highest']:.16g}]; largest round-off excursion reset "
                   f"{res['excess']:.1e}", tolerance=0.0)]


def front_back_inlet_pressure(gap, viscosity=1e-3, velocity=0.2, density=1.0, height=0.05, steps=40,
                              law="laminar"):
    """Inlet-mean gas pressure (Pa) of gas alone driven up a slip-walled column 0.01 m wide and
    ``height`` high between front and back walls ``gap`` apart (None: no such walls) with the gas
    friction ``law`` (coupling.closures.front_back_gas), after ``steps`` steps of 2e-3 s (the
    plug flow is set by continuity at once; the laminar relaxation time rho D^2/(12 mu) is passed many
    times); P1-P1, the production forms."""
    from meshes.rectangle import tagged_rectangle
    from meshes import tags
    from tfm.params import Closures, Gas, GranularTemperatureAlgebraic, Inlet, TFMParams, TimeStepping, WallFreeSlip
    from tfm.solver import TFMSolver
    msh, facet_tags = tagged_rectangle(0.01, height, 2, 10)
    params = TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                       gas=Gas(rho_g=density, mu_g=viscosity), solids_wall=WallFreeSlip(), inlet=Inlet(velocity=velocity),
                       time=TimeStepping(dt=2e-3, t_end=1.0), initial_alpha_s=0.0, bed_height=1e-3,
                       element="P1-P1", front_back_gap=gap, front_back_gas=law)
    solver = TFMSolver(msh, facet_tags, params, gas_wall="slip")
    solver.patch_bed()
    for _ in range(steps):
        solver.step()
    p = ufl.split(solver.w_n)[2]
    area = fem.assemble_scalar(fem.form(1.0 * solver.ds(tags.INLET)))
    return fem.assemble_scalar(fem.form(p * solver.ds(tags.INLET))) / area


def front_back_poiseuille(gap=0.01, viscosity=1e-3, velocity=0.2, turbulent_gap=0.015, turbulent_velocity=5.0):
    """Gas between the front and back walls of a slot (tfm.front_back_walls) against developed flow
    between plates: the pressure drop over the column, less its hydrostatic part, is 12 mu U L / D^2
    for the laminar walls (plane Poiseuille, Batchelor 1967, Sec. 4.2) and C_f rho U^2 L / D with
    Dean's (1978) C_f = 0.073 Re^(-1/4), Re = rho U D / mu, for the turbulent ones (air at
    ``turbulent_velocity`` in ``turbulent_gap``, zhao2008-slot's depth); each to 1e-3."""
    height, density, g = 0.05, 1.0, 9.81
    dp = front_back_inlet_pressure(gap, viscosity, velocity, density, height) - density * g * height
    expected = 12.0 * viscosity * velocity * height / gap ** 2
    air, mu_air = 1.225, 1.7894e-5
    reynolds = air * turbulent_velocity * turbulent_gap / mu_air
    dp_t = (front_back_inlet_pressure(turbulent_gap, mu_air, turbulent_velocity, air, height, law="turbulent")
            - air * g * height)
    expected_t = 0.073 * reynolds ** -0.25 * air * turbulent_velocity ** 2 * height / turbulent_gap
    return [record(f"friction pressure drop, D = {gap:g} m", dp, expected, "Pa",
                   f"gas alone, mu {viscosity:g} Pa s, U {velocity:g} m/s, column {height:g} m; expected: "
                   f"12 mu U L / D^2 (plane Poiseuille, Batchelor 1967)", tolerance=1e-3),
            record(f"turbulent friction pressure drop, D = {turbulent_gap:g} m", dp_t, expected_t, "Pa",
                   f"air, U {turbulent_velocity:g} m/s, Re = rho U D/mu = {reynolds:.0f}, column {height:g} m; "
                   "expected: C_f rho U^2 L / D, C_f = 0.073 Re^-1/4 (Dean 1978)", tolerance=1e-3)]


def pipe_flow(radius=0.005, height=0.06, viscosity=1e-3, velocity=0.2, density=1.0, cells=(6, 36), steps=60,
              dt=2e-3):
    """Gas alone (solids fraction 0) driven up a pipe of ``radius`` by a plug inlet of mean speed
    ``velocity``, no-slip wall, through the whole axisymmetric solver (TFMParams.coordinates
    'axisymmetric', P2-P1, the production forms), ``steps`` steps of ``dt`` from rest: the flow is
    developed after some R^2/nu (60 steps of 2e-3 s are 4.8 of them here). Returns the solver at the
    last step."""
    from meshes.rectangle import tagged_rectangle
    from tfm.params import Closures, Gas, GranularTemperatureAlgebraic, Inlet, TFMParams, TimeStepping, WallFreeSlip
    from tfm.solver import TFMSolver
    msh, facet_tags = tagged_rectangle(radius, height, cells[0], cells[1], axis=True)
    params = TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                       gas=Gas(rho_g=density, mu_g=viscosity), solids_wall=WallFreeSlip(),
                       inlet=Inlet(velocity=velocity), time=TimeStepping(dt=dt, t_end=1.0), initial_alpha_s=0.0,
                       bed_height=1e-3, element="P2-P1", coordinates="axisymmetric")
    solver = TFMSolver(msh, facet_tags, params)
    solver.patch_bed()
    for _ in range(steps):
        solver.step()
    return solver


def pipe_poiseuille(radius=0.005, viscosity=1e-3, velocity=0.2, density=1.0):
    """Developed laminar pipe flow through the axisymmetric solver (``pipe_flow``) against
    Hagen-Poiseuille (Batchelor 1967, Sec. 4.2): u_z(r) = 2 U (1 - r^2/R^2) and
    -dp/dz = 8 mu U / R^2 + rho g (the hydrostatic part added), each to 1e-3. Both are in the P2-P1
    spaces exactly, so what is measured is whether the cylindrical operators and the 2 pi r weights of
    tfm.form_geometry give the pipe's equations: the same mesh and forms in planar coordinates (where
    the AXIS facets carry no condition) gave 0.19 m/s on the axis and -dp/dz 25 Pa/m (2026-12-24)."""
    from tfm.grid_sampling import point_values
    height, g = 0.06, 9.81
    solver = pipe_flow(radius, height, viscosity, velocity, density)
    u_g = solver.w_n.sub(0).collapse()
    p = solver.w_n.sub(2).collapse()
    r = np.linspace(0.0, radius, 11)
    profile = point_values(u_g, np.column_stack([r, np.full_like(r, height / 2)]))[:, 1]
    exact = 2.0 * velocity * (1.0 - (r / radius) ** 2)
    low, high = height / 3, 2 * height / 3
    p_low, p_high = point_values(p, [[0.0, low], [0.0, high]])
    gradient = (p_low - p_high) / (high - low)
    expected = 8.0 * viscosity * velocity / radius ** 2 + density * g
    reynolds = density * velocity * 2 * radius / viscosity
    note = (f"gas alone, R {radius:g} m, mu {viscosity:g} Pa s, U {velocity:g} m/s (Re {reynolds:.2g}), pipe "
            f"{height:g} m, P2-P1 on 6 x 36 x 2 cells, 60 steps of 2e-3 s")
    return [record("centreline gas velocity at mid-height", profile[0], 2.0 * velocity, "m/s",
                   note + "; expected: 2 U (Hagen-Poiseuille)", tolerance=1e-3),
            record("largest |u_z - 2U(1 - r^2/R^2)| / 2U at mid-height", float(np.max(np.abs(profile - exact))) /
                   (2.0 * velocity), 0.0, "-", note + "; 11 radii", tolerance=1e-3),
            record(f"-dp/dz on the axis, z {low:g} to {high:g} m", gradient, expected, "Pa/m",
                   note + "; expected: 8 mu U / R^2 + rho g (Hagen-Poiseuille plus hydrostatics)", tolerance=1e-3)]


# ----------------------------------------------------------------------------- sheared strip
COUETTE_CELLS = (16, 32, 64)
"""Cells across the gap of the granular Couette case."""
COUETTE_TOLERANCES = {"constant": {"tau": 1.5e-3, "richardson": 1e-4, "u": 2e-4, "theta": 3e-3, "alpha": 4e-4},
                      "li-benyahia": {"tau": 5.5e-3, "richardson": 2.5e-4, "u": 7.5e-4, "theta": 5e-3, "alpha": 1e-3}}
"""Tolerances of the granular Couette records by wall: the wall shear stress at N 64, the Richardson
extrapolations, the largest errors of u/U, Theta/max Theta, alpha_s/mean at N 64. About 2-3 times
those measured with each wall at the case's defaults (constant phi' 0.4: 5.3e-4, 1e-5, 6.6e-5, 1.0e-3,
1.2e-4; Li & Benyahia with mu_w 0.2: 2.7e-3, 1.1e-4, 3.7e-4, 2.3e-3, 4.5e-4; the slip is then 76 % of
U/2 against 20 %, and the first-order constant of the walls' terms grows with it)."""


def _sheared_strip(wall, height, cells, wall_speed, alpha_s, granular_temperature=None, solids_advection="supg"):
    """A tfm.sheared_strip.ShearedStrip with the scene's closures (tfm.params defaults: those of
    zhao2008-slot, the transported Theta unless ``granular_temperature`` is given) and this solids wall."""
    import dataclasses
    from tfm.params import Closures, TFMParams
    from tfm.sheared_strip import ShearedStrip
    closures = Closures() if granular_temperature is None else dataclasses.replace(
        Closures(), granular_temperature=granular_temperature)
    return ShearedStrip(TFMParams(closures=closures, solids_wall=wall, solids_advection=solids_advection),
                        height, cells, wall_speed, alpha_s)


def homogeneous_shear(alpha_s=0.3, shear_rate=100.0, height=0.01, cells=4):
    """Homogeneous simple shear through the coupled solver (tfm.sheared_strip): uniform alpha_s between
    no-slip walls moving at -U/2 and +U/2, U = shear_rate H, adiabatic (a no-slip wall carries no
    energy flux). The steady state is uniform: u linear, Theta the closed form of production =
    dissipation,
        mu_s(Theta) gamma_dot^2 = gamma(Theta)  ->  Theta = mu_s(alpha_s, 1) gamma_dot^2 / gamma(alpha_s, 1)
    (mu_s ~ sqrt(Theta): Syamlal, Rogers & O'Brien 1993; gamma ~ Theta^(3/2): Lun et al. 1984), the
    upper wall's shear stress (mu_s(Theta) + SOLIDS_VISCOSITY_FLOOR alpha_s) gamma_dot (the momentum's
    documented viscosity floor, tfm.coupled_forms) and its normal stress p_s(alpha_s, Theta) (Lun et
    al. 1984). With the transported Theta (the scene's) from rest
    to the steady state; each within 1e-9 (the discrete state is exact). The algebraic Theta (Syamlal et
    al. 1993: the same balance when tr D = 0) is compared at the uniform state, one step from it (1e-9):
    from rest it does not reach that state, which it does not hold against a perturbation
    (docs/verification.md)."""
    from tfm.coupled_forms import SOLIDS_VISCOSITY_FLOOR
    from tfm.granular_couette_ode import PublishedClosures, homogeneous_theta
    from tfm.params import GranularTemperatureAlgebraic, TFMParameterError, TFMParams, WallNoSlip
    from tfm.sheared_strip import check_arguments
    if not (isinstance(shear_rate, (int, float)) and math.isfinite(shear_rate) and shear_rate > 0):
        raise TFMParameterError("homogeneous_shear", "shear_rate", "must be a finite number > 0", shear_rate)
    check_arguments(TFMParams(), height, cells, shear_rate * height, alpha_s)
    published = PublishedClosures()
    theta = homogeneous_theta(published, alpha_s, shear_rate)
    tau = (published.viscosity(alpha_s, theta) + SOLIDS_VISCOSITY_FLOOR * alpha_s) * shear_rate
    note = (f"alpha_s {alpha_s:g}, gamma_dot {shear_rate:g} 1/s, H {height:g} m in {cells} cells; expected: "
            "mu_s gamma_dot^2 = gamma (Syamlal et al. 1993; Lun et al. 1984)")
    strip = _sheared_strip(WallNoSlip(), height, cells, shear_rate * height, alpha_s)
    strip.run()
    profiles = strip.profiles()
    algebraic = _sheared_strip(WallNoSlip(), height, cells, shear_rate * height, alpha_s,
                               GranularTemperatureAlgebraic())
    algebraic.start_uniform_shear()
    algebraic.solver.step()
    return [record("Theta (transported, from rest)", profiles.theta.mean(), theta, "m2/s2",
                   note + f"; spread over the cells {np.ptp(profiles.theta):.1e}; {strip.steps} steps", tolerance=1e-9),
            record("upper wall shear stress (transported)", strip.wall_shear_stress(), tau, "Pa",
                   note + "; expected: (mu_s(Theta) + 0.05 alpha_s) gamma_dot", tolerance=1e-9),
            record("upper wall normal stress (transported)", strip.wall_normal_stress(),
                   published.pressure(alpha_s, theta), "Pa", note + "; expected: p_s (Lun et al. 1984)", tolerance=1e-9),
            record("Theta (algebraic, one step from the uniform state)", algebraic.profiles().theta.mean(), theta,
                   "m2/s2", note, tolerance=1e-9)]


def granular_couette(height=0.01, wall_speed=1.0, alpha_s=0.3, specularity=0.4, restitution_wall=0.9,
                     solids_advection="supg", friction_wall=0.0):
    """Granular Couette flow between Johnson-Jackson walls through the coupled solver
    (tfm.sheared_strip: a strip periodic in x, walls at -U/2 and +U/2, transported Theta, the scene's
    closures) against the fully developed 1D solution of tfm.granular_couette_ode (solve_bvp: mu_m u' =
    tau, p_s uniform, (k Theta')' + mu_s u'^2 - gamma = 0, mean alpha_s given; Johnson & Jackson 1987
    wall shear c_w u_slip and energy flux c_w u_slip^2 - D_w; Syamlal et al. 1993 viscosity and
    conductivity, Lun et al. 1984 g0, pressure and dissipation; nothing from tfm/closures but the parts
    of Li & Benyahia's specularity, tfm.granular_couette_ode). On
    N = 16, 32, 64 cells the scheme is first order (likely the walls' c_w, q_w taking the wall cell's
    alpha_s and Theta): the orders in h of the wall shear stress and of the largest Theta error, N 32 -> 64,
    within 0.2 of 1; the Richardson extrapolation from N 32 and 64 (2 f_64 - f_32) of the wall shear
    and normal stresses (the normal one is p_s), the wall slip speed and the mean Theta within COUETTE_TOLERANCES
    (1e-4 with a constant specularity);
    the wall shear stress and the largest errors of u/U, Theta/max Theta and alpha_s/mean at N 64
    within COUETTE_TOLERANCES (2-3 times those measured at the defaults: the first-order constant
    changes with the parameters, the orders and the extrapolation are what carry over).
    With the scene's solids_advection 'upwind-viscosity' the isotropic 0.25 alpha_s rho_s |u_s| h
    is added (inconsistent: first order, the records show by how much). With friction_wall mu_w > 0 the
    walls are Li & Benyahia's (2012), their specularity from mu_w, restitution_wall and the slip ratio
    (effect wall-johnson-jackson-li-benyahia; ``specularity`` is then not used), in the solver and in
    the BVP alike."""
    from tfm.coupled_forms import SOLIDS_VISCOSITY_FLOOR
    from tfm.granular_couette_ode import PublishedClosures, couette
    from tfm.params import TFMParams, WallJohnsonJackson, WallJohnsonJacksonLiBenyahia
    from tfm.sheared_strip import check_arguments
    if friction_wall:
        wall = WallJohnsonJacksonLiBenyahia(friction_wall=friction_wall, restitution_wall=restitution_wall)
    else:
        wall = WallJohnsonJackson(specularity=specularity, restitution_wall=restitution_wall)
    check_arguments(TFMParams(solids_advection=solids_advection), height, COUETTE_CELLS[0], wall_speed, alpha_s)
    reference = couette(PublishedClosures(specularity=specularity, e_wall=restitution_wall,
                                          viscosity_floor=SOLIDS_VISCOSITY_FLOOR, friction_wall=friction_wall or None),
                        height, alpha_s, -0.5 * wall_speed, 0.5 * wall_speed)
    y = np.polynomial.legendre.leggauss(64)
    mean_theta = 0.5 * float(np.dot(y[1], reference.theta(0.5 * height * (y[0] + 1.0))))
    published = PublishedClosures()
    exact = {"tau": reference.tau, "normal": float(published.pressure(reference.alpha(height), reference.theta(height))),
             "slip": 0.5 * wall_speed - float(reference.u(height)), "theta": mean_theta}
    got, errors = {}, {}
    for n in COUETTE_CELLS:
        strip = _sheared_strip(wall, height, n, wall_speed, alpha_s, solids_advection=solids_advection)
        strip.run()
        pr = strip.profiles()
        got[n] = {"tau": strip.wall_shear_stress(), "normal": strip.wall_normal_stress(),
                  "slip": 0.5 * wall_speed - pr.u[-1], "theta": pr.theta.mean()}
        errors[n] = {"u": np.abs(pr.u - reference.u(pr.y_nodes)).max() / wall_speed,
                     "theta": np.abs(pr.theta - reference.theta(pr.y_cells)).max() / reference.theta(pr.y_cells).max(),
                     "alpha": np.abs(pr.alpha - reference.alpha(pr.y_cells)).max() / alpha_s}
    coarse, fine = COUETTE_CELLS[-2:]
    walls = f"mu_w {friction_wall:g} (Li & Benyahia)" if friction_wall else f"phi' {specularity:g}"
    note = (f"H {height:g} m, U {wall_speed:g} m/s, alpha_s {alpha_s:g}, {walls}, e_w "
            f"{restitution_wall:g}, solids {solids_advection}; N = {COUETTE_CELLS}: wall shear stress "
            + ", ".join(f"{got[n]['tau']:.6g}" for n in COUETTE_CELLS) + " Pa, largest Theta errors "
            + ", ".join(f"{errors[n]['theta']:.2e}" for n in COUETTE_CELLS) + "; expected: the BVP (solve_bvp)")

    def order(values_coarse, values_fine):
        return math.log2(values_coarse / values_fine)

    tol = COUETTE_TOLERANCES["li-benyahia" if friction_wall else "constant"]
    records = [record(f"wall shear stress, N {fine}", got[fine]["tau"], exact["tau"], "Pa", note, tolerance=tol["tau"]),
               record(f"order in h, wall shear stress, N {coarse}->{fine}",
                      order(abs(got[coarse]["tau"] - exact["tau"]), abs(got[fine]["tau"] - exact["tau"])), 1.0, "-",
                      note, tolerance=0.2),
               record(f"order in h, largest Theta error, N {coarse}->{fine}",
                      order(errors[coarse]["theta"], errors[fine]["theta"]), 1.0, "-", note, tolerance=0.2)]
    for key, name, unit in (("tau", "wall shear stress", "Pa"), ("normal", "wall normal stress", "Pa"),
                            ("slip", "wall slip speed", "m/s"), ("theta", "mean Theta", "m2/s2")):
        records.append(record(f"{name}, Richardson N {coarse}/{fine}", 2.0 * got[fine][key] - got[coarse][key],
                              exact[key], unit, note, tolerance=tol["richardson"]))
    for key, what in (("u", "|u - u_BVP|/U"), ("theta", "|Theta - Theta_BVP|/max Theta"),
                      ("alpha", "|alpha_s - alpha_BVP|/alpha_mean")):
        records.append(record(f"largest {what}, N {fine}", errors[fine][key], 0.0, "-", note, tolerance=tol[key]))
    return records


PRODUCTION_SPACE_ORDERS = {"u_g": 2.0, "u_s": 2.0, "alpha_s": 1.0, "p": 1.0}
"""P1 velocities (L2: 2), DG0 upwind solids fraction (1), PSPG pressure (at least 1, one-sided)."""
PRODUCTION_TIME_ORDER = 1.0
"""Backward Euler with lagged coefficients."""


def production_mms(solids_advection="supg-dilute-viscosity", gas_advection="supg", solids_transport="muscl",
                   pspg_tau="steady", coordinates="planar", sizes=(8, 16, 32), solids_convection="skew-symmetric"):
    """The production step (tfm.production_mms: both phases, time dependent, advective, the
    stabilisation and transport zhao2008-slot runs with: gas SUPG, solids SUPG outside the dilute
    limit, the vertex-limited reconstruction, the dt-free PSPG parameter, the skew-symmetric solids
    convection) against its manufactured
    solution: observed orders in space (N ``sizes``, dt 5e-4 s over 0.005 s; the order of the last
    two) and in time (self-convergence on N 16, dt = 0.2 s / 16 -> / 32), each within 0.2 of the
    expected order (the pressure's one-sided). ``coordinates``: 'planar' or 'axisymmetric'
    (tfm.form_geometry; the (r, z) fields of tfm.production_mms)."""
    from tfm.params import TFMParams
    from tfm.production_mms import FIELDS, space_orders, time_orders
    params = TFMParams(element="P1-P1", solids_advection=solids_advection, gas_advection=gas_advection,
                       solids_transport=solids_transport, pspg_tau=pspg_tau, coordinates=coordinates,
                       solids_convection=solids_convection)
    errors, space = space_orders(sizes, dt=5e-4, t_end=0.005, params=params)
    diffs, time = time_orders(16, (8, 16, 32), 0.2, params=params)
    records = []
    for col, name in enumerate(FIELDS):
        expected = PRODUCTION_SPACE_ORDERS[name]
        tolerance = 0.2 / expected
        if name == "p" and space[-1, col] >= expected - 0.2:
            tolerance = max(tolerance, abs(space[-1, col] - expected) / expected)
        records.append(record(f"{name} order in h, N {sizes[-2]}->{sizes[-1]}", space[-1, col], expected, "-",
                              f"{coordinates}; L2 errors on N = " + ", ".join(map(str, sizes)) + ": "
                              + ", ".join(f"{e:.3e}" for e in errors[:, col])
                              + f"; gas {gas_advection}, solids {solids_advection}, transport {solids_transport}, "
                              f"PSPG tau {pspg_tau}, solids convection {solids_convection}",
                              tolerance=tolerance))
    for col, name in enumerate(FIELDS):
        records.append(record(f"{name} order in dt, T/16->T/32", time[-1, col], PRODUCTION_TIME_ORDER, "-",
                              f"{coordinates}; differences between dt and dt/2 on N = 16: "
                              + ", ".join(f"{d:.3e}" for d in diffs[:, col]), tolerance=0.2))
    return records


def production_mms_axisymmetric():
    """``production_mms`` in the (r, z) half plane with its axis (tfm.production_mms): the cylindrical
    operators, hoop stresses, 2 pi r weights and the axis condition of tfm.form_geometry and
    tfm.solver. On N 16 -> 32 the gas velocity's order is still rising (1.62 on 8 -> 16, 1.78 on
    16 -> 32, 1.92 on 32 -> 64, measured 2026-12-24), so its sizes are 16, 32, 64."""
    return production_mms(coordinates="axisymmetric", sizes=(16, 32, 64))


def flow_mms_p1(coarsest=None, levels=None):
    """flow_mms on the stabilised equal-order pair (TFMParams.element 'P1-P1')."""
    return flow_mms(coarsest, levels, velocity_degree=1)


CASES = {
    "flow_mms": flow_mms,
    "flow_mms_p1": flow_mms_p1,
    "granular_temperature_haff": granular_temperature_haff,
    "closures": closures,
    "solids_mass_closed_box": solids_mass_closed_box,
    "front_back_poiseuille": front_back_poiseuille,
    "pipe_poiseuille": pipe_poiseuille,
    "production_mms": production_mms,
    "production_mms_axisymmetric": production_mms_axisymmetric,
    "homogeneous_shear": homogeneous_shear,
    "granular_couette": granular_couette,
    "minimum_fluidisation": minimum_fluidisation,
}
SLOW = {"minimum_fluidisation"}   # run only when named: minutes of a bubbling bed
