"""The granular energy step (tfm/granular_energy_step.py) in axisymmetric coordinates, against its
balance written out by hand for a uniform radial expansion.

Solids at a uniform alpha_s and Theta^n = Theta_0 moving with u_s = (k r, 0) (u_r = k r), a gas of
negligible density and viscosity (no drag exchange), and the radial side r = R open (tagged OUTLET)
so that nothing is held back at a wall. In cylindrical coordinates (Bird, Stewart & Lightfoot 2002,
Appendix B) D = diag(k, k, 0) in (r, theta, z): D:D = 2 k^2, tr D = div u = 2 k; in the plane
(u_x = k x) D = diag(k, 0): D:D = k^2, div u = k. With n = 2 (axisymmetric) or 1 (planar), one
backward-Euler step of 3/2 [d(alpha rho Theta)/dt + div(alpha rho Theta u)] = tau:grad u - p_s div u
- gamma (seed 001 Eq. 3, the step's linearisation: gamma = D_c sqrt(Theta^n) Theta, the expansion
work implicit, the compression work explicit) gives the same Theta in every cell,

    Theta [3/2 alpha rho (1/dt + n k) + D_c sqrt(Theta_0) + (p_s/Theta) max(n k, 0)]
        = 3/2 alpha rho Theta_0 / dt + 2 mu_s D:D + (lambda_s - 2/3 mu_s) (n k)^2
          + (p_s/Theta) Theta_0 max(-n k, 0),

with mu_s, lambda_s, p_s and D_c = gamma/Theta^(3/2) of the published closures at Theta_0
(tests/tfm/published_closures.py). The hoop strain u_r/r, the cylindrical divergence and the 2 pi r
weights of the facet fluxes each change the answer. Only expansions (k > 0) are run: under
compression solids would enter through r = R, which the step's outlet-only boundary flux does not
take in, so the cells there would not share the interior's Theta.
"""
import math

import numpy as np
import pytest
from dolfinx import mesh as dmesh

from meshes.rectangle import tagged_rectangle
from meshes.tags import OUTLET, WALL
from tests.tfm.published_closures import (ALPHA_MAX, D_P, E_SS, RHO_S, dissipation_lun, lambda_lun,
                                          mu_syamlal_obrien, pressure_lun)

ALPHA, THETA_0, DT, RADIUS = 0.3, 0.01, 1e-3, 0.02


def _solver(coordinates):
    from tfm.params import Closures, Gas, GranularTemperaturePDE, Inlet, Particles, TFMParams, WallNoSlip
    from tfm.solver import TFMSolver
    axisymmetric = coordinates == "axisymmetric"
    msh, tags = tagged_rectangle(RADIUS, 0.01, 8, 4, axis=axisymmetric, x0=None if axisymmetric else 0.0)
    values = tags.values.copy()
    mid = dmesh.compute_midpoints(msh, 1, tags.indices)
    values[(values == WALL) & np.isclose(mid[:, 0], RADIUS)] = OUTLET   # the open radial side
    tags = dmesh.meshtags(msh, 1, tags.indices, values)
    params = TFMParams(particles=Particles(d=D_P, rho_s=RHO_S, e_ss=E_SS, alpha_max=ALPHA_MAX),
                       gas=Gas(rho_g=1e-30, mu_g=1e-30), inlet=Inlet(velocity=1.0),
                       closures=Closures(granular_temperature=GranularTemperaturePDE(), frictional_viscosity=None,
                                         frictional_pressure=None),
                       solids_wall=WallNoSlip(), element="P1-P1", initial_alpha_s=ALPHA, bed_height=1.0,
                       coordinates=coordinates)
    solver = TFMSolver(msh, tags, params)
    solver.c.dt.value = DT
    return solver


def _expanding_step(solver, rate):
    """Theta after one granular energy step with u_s = (rate x[0], 0) in both states."""
    solver.patch_bed()
    V, dofs = solver.W.sub(1).collapse()
    from dolfinx import fem
    u = fem.Function(V)
    u.interpolate(lambda x: np.vstack([rate * x[0], 0.0 * x[0]]))
    for state in (solver.w, solver.w_n):
        state.x.array[dofs] = u.x.array
    solver.w.x.array[solver._alpha_dofs] = ALPHA
    solver.theta.x.array[:] = THETA_0
    return solver.granular_energy.step().x.array.copy()


def _expected(rate, n):
    """Theta of the module docstring's balance, n = 2 axisymmetric, 1 planar."""
    mu, lam = mu_syamlal_obrien(ALPHA, THETA_0), lambda_lun(ALPHA, THETA_0)
    p_per_theta = pressure_lun(ALPHA, 1.0)
    d_c = dissipation_lun(ALPHA, THETA_0) / THETA_0 ** 1.5
    div, dd = n * rate, n * rate ** 2
    mass = 1.5 * ALPHA * RHO_S
    lhs = mass * (1.0 / DT + div) + d_c * math.sqrt(THETA_0) + p_per_theta * max(div, 0.0)
    rhs = (mass * THETA_0 / DT + 2.0 * mu * dd + (lam - 2.0 / 3.0 * mu) * div ** 2
           + p_per_theta * THETA_0 * max(-div, 0.0))
    return rhs / lhs


@pytest.mark.parametrize("coordinates,n", [("axisymmetric", 2), ("planar", 1)])
@pytest.mark.parametrize("rate", [20.0, 2.0])
def test_uniform_radial_expansion(coordinates, n, rate):
    theta = _expanding_step(_solver(coordinates), rate)
    expected = _expected(rate, n)
    print(f"\n{coordinates}, k = {rate:g} 1/s: Theta {theta.min():.10g}..{theta.max():.10g}, expected {expected:.10g} "
          f"(the other coordinates' balance: {_expected(rate, 3 - n):.6g})")
    assert abs(_expected(rate, 2) - _expected(rate, 1)) > 0.005 * expected   # the case tells the two apart
    assert np.allclose(theta, expected, rtol=1e-9, atol=0.0)
