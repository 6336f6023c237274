"""Granular energy equation against Haff's law (homogeneous cooling).

A bed at rest (u_s = 0), uniform alpha_s and Theta, no production and no gas: seed 001 Eq. 3 reduces to
3/2 alpha_s rho_s dTheta/dt = -gamma = -D Theta^(3/2), i.e. dTheta/dt = -c Theta^(3/2) with
c = 2 D/(3 alpha_s rho_s) = 8 (1 - e^2) alpha_s g0 / (d sqrt(pi)), whose exact solution is
Theta(t) = Theta_0 / (1 + c sqrt(Theta_0) t / 2)^2 (Haff, J. Fluid Mech. 134 (1983) 401).
The discrete scheme of tfm/granular_energy_equation.py (backward Euler, dissipation linearised about
the old Theta) must converge at first order in dt and keep Theta > 0.
"""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import LinearProblem
from mpi4py import MPI
from petsc4py import PETSc

from tfm.closures.granular_energy import conductivity_syamlal, dissipation_coefficient
from tfm.closures.radial_distribution import radial_distribution_lun
from tfm.granular_energy_equation import granular_energy_form

RHO_S, D_P, E_SS, ALPHA_MAX, ALPHA_S, THETA_0, T_END = 2380.0, 2.03e-3, 0.9, 0.65, 0.5, 0.01, 0.02


def haff(t):
    g0 = 1.0 / (1.0 - (ALPHA_S / ALPHA_MAX) ** (1.0 / 3.0))
    c = 8.0 * (1.0 - E_SS ** 2) * ALPHA_S * g0 / (D_P * math.sqrt(math.pi))
    return THETA_0 / (1.0 + 0.5 * c * math.sqrt(THETA_0) * t) ** 2


class Cooling:
    """One compiled problem; the step size is a Constant."""

    def __init__(self):
        m = mesh.create_unit_square(MPI.COMM_WORLD, 2, 2)
        V = fem.FunctionSpace(m, ("CG", 1))
        const = lambda v: fem.Constant(m, PETSc.ScalarType(v))  # noqa: E731
        self.dt = const(1.0)
        alpha_s, rho_s, d, e = const(ALPHA_S), const(RHO_S), const(D_P), const(E_SS)
        u_s = fem.Constant(m, PETSc.ScalarType((0.0, 0.0)))
        self.theta_n = fem.Function(V)
        g0 = radial_distribution_lun(alpha_s, ALPHA_MAX)
        F = granular_energy_form(
            ufl.TrialFunction(V), ufl.TestFunction(V), self.theta_n, alpha_s, alpha_s, rho_s, u_s, self.dt,
            conductivity=conductivity_syamlal(alpha_s, rho_s, d, self.theta_n, e, g0),
            dissipation_coefficient=dissipation_coefficient(alpha_s, rho_s, d, e, g0),
            beta=const(0.0), production=const(0.0))
        self.theta = fem.Function(V)
        self.problem = LinearProblem(ufl.lhs(F), ufl.rhs(F), u=self.theta,
                                     petsc_options={"ksp_type": "preonly", "pc_type": "lu"})

    def run(self, n_steps):
        self.dt.value = T_END / n_steps
        self.theta_n.x.array[:] = THETA_0
        lowest = THETA_0
        for _ in range(n_steps):
            self.problem.solve()
            lowest = min(lowest, self.theta.x.array.min())
            self.theta_n.x.array[:] = self.theta.x.array
        return self.theta.x.array, lowest


@pytest.fixture(scope="module")
def cooling():
    return Cooling()


def test_haff_cooling_first_order_in_dt(cooling):
    exact = haff(T_END)
    assert exact < THETA_0 / 10  # strong cooling over the run
    steps = [10, 20, 40, 80, 160]
    errors = []
    for n in steps:
        theta, lowest = cooling.run(n)
        assert lowest > 0.0
        assert np.ptp(theta) < 1e-12 * THETA_0  # stays homogeneous
        errors.append(abs(theta.mean() - exact) / exact)
    rates = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
    print("\nHaff cooling: dt = T/" + ", T/".join(map(str, steps)))
    print("relative errors", ["%.3e" % x for x in errors])
    print("observed orders", ["%.3f" % r for r in rates])
    assert abs(rates[-1] - 1.0) < 0.2 and abs(rates[-2] - 1.0) < 0.2
    assert errors[-1] < 0.05
