"""The load of plane walls on the particles (dem.engine.Simulation.plane_wall_loads), which the CFD-DEM
averages into the front and back walls' shear and normal stress of a pseudo-2D slot.

A 2.03 mm glass bead pressed into the plane y = 0 by an overlap delta, at rest across the wall and
sliding along it: the linear spring gives F_n = K delta (no normal velocity, so no dashpot force;
seed 001 Eq. 11), and friction-dshf opposes the slip with mu_f(v_r) F_n (seed 001 Eqs. 17-20), the
coefficient written out here from the paper. The same load is the wall part of the kernel's force.
"""
import math

import numpy as np
import pytest

from dem.engine import Simulation
from dem.params import DEMConfig, FrictionDSHF, LinearSpringDashpot, Walls

R, RHO, K, DELTA = 1.015e-3, 2380.0, 1000.0, 2e-6


def seed_mu(v):
    """seed 001 Eqs. 18-20 with its Table 3 values (0.5, 0.2, 0.1, 1 m/s, 10 m/s, 100 m/s)."""
    if v <= 1.0:
        return 0.5 + (0.5 - 0.2) * (v / 1.0 - 2.0) * v / 1.0
    if v <= 10.0:
        return 0.2
    ratio = (v - 10.0) / 100.0
    return 0.2 * (1 + ratio) / (1 + 0.2 / 0.1 * ratio)


def _bead_on_the_front_wall(v, w=(0.0, 0.0, 0.0), gravity=(0.0, 0.0, 0.0)):
    walls = Walls(planes=np.array([[0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]), domain_min=(-0.1, -0.1, -0.1),
                  domain_max=(0.1, 0.1, 0.1))
    cfg = DEMConfig(radii=np.array([R]), density=RHO, contact=LinearSpringDashpot(K, 0.9), dt=1e-6,
                    friction=FrictionDSHF(), walls=walls, gravity=gravity)
    sim = Simulation(cfg, np.array([[0.0, R - DELTA, 0.0]]), np.array([v], float))
    sim.w[:] = np.asarray(w, float)
    return sim


@pytest.mark.parametrize("speed", [0.5, 2.0, 30.0])
def test_a_bead_sliding_up_the_wall_feels_the_spring_and_the_papers_friction(speed):
    sim = _bead_on_the_front_wall((0.0, 0.0, speed))
    fx, fy, fz, fn = sim.plane_wall_loads()[0]
    normal = K * DELTA
    assert fn == pytest.approx(normal, rel=1e-9) and fy == pytest.approx(normal, rel=1e-9) and fx == 0.0
    assert fz == pytest.approx(-seed_mu(speed) * normal, rel=1e-9)


def test_spin_enters_through_the_contact_points_velocity():
    """The contact point lies r' = r - delta from the centre along n = -y, so it moves at
    v + omega x (r' n), whose z component is v_z - r' omega_x: omega_x = 2 v_z / r' reverses the slip
    (and the friction) at the same speed."""
    lever = R - DELTA
    sim = _bead_on_the_front_wall((0.0, 0.0, 2.0), w=(2.0 * 2.0 / lever, 0.0, 0.0))
    fz = sim.plane_wall_loads()[0, 2]
    assert fz == pytest.approx(+seed_mu(2.0) * K * DELTA, rel=1e-9)


def test_the_load_is_the_walls_part_of_the_kernels_force():
    sim = _bead_on_the_front_wall((0.1, -0.05, 0.7), w=(3.0, -1.0, 2.0), gravity=(0.0, 0.0, -9.81))
    load = sim.plane_wall_loads()[0]
    sim._forces()
    weight = np.array([0.0, 0.0, -9.81]) * RHO * 4.0 / 3.0 * math.pi * R ** 3
    assert np.allclose(sim.f[0] - weight, load[:3], rtol=1e-12, atol=1e-15)
    assert load[1] > K * DELTA   # the bead moves into the wall: the dashpot adds to the spring


def test_a_bead_off_the_wall_has_no_load():
    sim = _bead_on_the_front_wall((0.0, 0.0, 1.0))
    sim.x[0, 1] = 2 * R
    assert np.array_equal(sim.plane_wall_loads(), np.zeros((1, 4)))
