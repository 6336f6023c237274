"""Verification of the CFD-DEM coupling: terminal velocity of a settling sphere, Ergun pressure drop."""
import math

import numpy as np
from coupling_meshes import tagged_rectangle
from explicit_particles import ExplicitParticles

from coupling.cfd_dem_loop import CfdDem
from coupling.drag import ergun_pressure_gradient, jit_law, law_for
from coupling.momentum_exchange import EPS_MAX_DRAG
from coupling.params import CouplingParams, GasParams, InterphaseFlags, VoidFractionParams


def _terminal_velocity(law, eps, d, rho_p, rho_g, mu_g, g=9.81):
    """Bisection of K(v) v = (rho_p - rho_g) V g, K = beta V/(1 - eps): the drag law by hand."""
    beta = jit_law(law_for(law))
    vol = math.pi / 6 * d ** 3
    e = min(eps, EPS_MAX_DRAG)
    def excess(v):
        return beta(e, v, d, rho_g, mu_g) * vol / (1 - e) * v - (rho_p - rho_g) * vol * g
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def test_single_sphere_in_still_gas_reaches_its_drag_law_terminal_velocity():
    d, rho_p = 100e-6, 2500.0
    msh, ft = tagged_rectangle(0.04, 0.3, 4, 24)
    gas = GasParams(inlet_velocity=0.0, depth=0.01, wall="no-slip")
    prm = CouplingParams(drag="drag-wen-yu", substeps=10, gas=gas,
                         void_fraction=VoidFractionParams(method="smoothed", filter_length=0.01, clip_min=0.3),
                         forces=InterphaseFlags.for_model("A"))
    particles = ExplicitParticles([[0.003, 0.005, 0.28]], 0.5 * d, rho_p, dt=1e-4)
    loop = CfdDem(msh, ft, prm, particles)
    loop.run(300)                      # 0.3 s, about 6 relaxation times
    v_t = _terminal_velocity("drag-wen-yu", float(loop.eps_p[0]), d, rho_p, gas.rho_g, gas.mu_g)
    v = -particles.v[0, 2]
    print(f"settling sphere: v = {v:.5f} m/s, drag-law terminal velocity {v_t:.5f} m/s, "
          f"error {100 * abs(v / v_t - 1):.3f}%")
    assert abs(v / v_t - 1) < 0.02
    assert loop.gas.max_speed() < 0.05 * v_t          # the gas stays (nearly) still


def test_packed_bed_below_minimum_fluidisation_gives_the_ergun_pressure_drop():
    """One fixed 2 mm sphere at the centroid of each triangle, depth chosen so eps = 0.4 exactly."""
    d, eps, U = 2e-3, 0.4, 0.3          # U well below U_mf (about 1 m/s for 2 mm glass)
    width, height, nx, nz = 0.02, 0.05, 4, 10
    msh, ft = tagged_rectangle(width, height, nx, nz)
    area = width * height / (2 * nx * nz)
    depth = (math.pi / 6 * d ** 3) / ((1 - eps) * area)
    xy = msh.geometry.x[msh.geometry.dofmap.array.reshape(-1, 3)][:, :, :2].mean(axis=1)
    x = np.column_stack([xy[:, 0], np.full(xy.shape[0], 0.5 * depth), xy[:, 1]])
    gas = GasParams(inlet_velocity=U / eps, depth=depth, wall="slip", dt=1e-3)
    prm = CouplingParams(drag="drag-ergun", substeps=1, gas=gas,
                         void_fraction=VoidFractionParams(method="centres", clip_min=0.3),
                         forces=InterphaseFlags.for_model("A"))
    particles = ExplicitParticles(x, 0.5 * d, 2500.0, dt=1e-3, fixed=True)
    loop = CfdDem(msh, ft, prm, particles)
    loop.run(60)
    assert np.allclose(loop.eps_p, eps, rtol=1e-12)
    p = loop.gas.p.x.array
    coords = loop.gas.Q.tabulate_dof_coordinates()
    p_in = p[np.isclose(coords[:, 1], 0.0)].mean()
    measured = p_in / height - gas.rho_g * gas.gravity          # minus the gas column's weight
    ergun = ergun_pressure_gradient(eps, U, d, gas.rho_g, gas.mu_g)
    print(f"packed bed: -dp/dz = {measured:.2f} Pa/m, Ergun {ergun:.2f} Pa/m, "
          f"error {100 * abs(measured / ergun - 1):.3f}%")
    assert abs(measured / ergun - 1) < 0.05
