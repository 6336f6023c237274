"""Rolling friction, liquid-bridge cohesion, granular Hooke and dshf in the running engine."""
import math

import numpy as np
import pytest

from dem.cohesion_liquid_bridge import willett_force
from dem.engine import Simulation
from dem.params import (CoulombFriction, DEMConfig, FrictionDSHF, GranularHooke, LinearSpringDashpot,
                        LiquidBridge, RollingFriction, Walls)
from dem.walls import plane

from conftest import free_space_config

R = 1e-3
M = 2380.0 * 4 / 3 * math.pi * R ** 3


def _floor(**kw):
    return Walls(planes=plane((0, 0, 0), (0, 0, 1))[None], domain_min=(-10, -1, -1), domain_max=(10, 1, 1))


def _rolling_sphere(rolling, steps=20000):
    law = LinearSpringDashpot(1000.0, 0.9)
    dt = law.collision_time(M, wall=True) / 50
    cfg = DEMConfig(radii=np.array([R]), density=2380.0, contact=law, dt=dt, friction=CoulombFriction(0.5),
                    rolling=rolling, walls=_floor())
    delta = M * 9.81 / 1000.0
    sim = Simulation(cfg, np.array([[0, 0, R - delta]]), np.array([[0.1, 0, 0]]), np.array([[0, 0.1 / R, 0]]))
    sim.run(steps)
    return sim


def test_rolling_friction_decelerates_a_rolling_sphere():
    """Constant torque mu_r R |F_n|: a rolling sphere decelerates at 5/7 mu_r g (until at rest)."""
    free = _rolling_sphere(None, 2000)
    assert free.v[0, 0] == pytest.approx(0.1, rel=1e-3)
    mu_r = 0.05
    sim = _rolling_sphere(RollingFriction(mu_r), 2000)
    t = sim.time
    assert sim.v[0, 0] == pytest.approx(0.1 - 5 / 7 * mu_r * 9.81 * t, rel=0.02)
    sim.run(60000)                                    # long enough to stop: it stays stopped
    assert abs(sim.v[0, 0]) < 1e-4 and abs(sim.w[0, 1]) < 1e-1


def test_willett_force_and_rupture():
    lb = LiquidBridge(surface_tension=0.072, contact_angle=0.0, bridge_volume=1e-12)
    assert lb.rupture_distance() == pytest.approx(1e-4)
    assert willett_force(0.0, R, 0.072, 1e-12) == pytest.approx(2 * math.pi * R * 0.072)
    s = 5e-5
    expect = 2 * math.pi * R * 0.072 / (1 + 1.05 * s * math.sqrt(R / 1e-12) + 2.5 * s * s * R / 1e-12)
    assert willett_force(s, R, 0.072, 1e-12) == pytest.approx(expect)


def test_liquid_bridge_holds_pair_until_rupture():
    """Two wet spheres in contact, pulled apart slowly: attracted until the gap exceeds S_c, then free."""
    lb = LiquidBridge(surface_tension=0.072, contact_angle=0.0, bridge_volume=1e-12)
    cfg = free_space_config(n=2, cohesion=lb, dt=2e-6)
    x = np.array([[0, 0, 0], [2 * R - 1e-7, 0, 0]])
    sim = Simulation(cfg, x, np.array([[-0.2, 0, 0], [0.2, 0, 0]]))
    gaps, forces = [], []
    for _ in range(3000):
        sim.run(1)
        gaps.append(np.linalg.norm(sim.x[1] - sim.x[0]) - 2 * R)
        forces.append(sim.f[0, 0])
    gaps, forces = np.array(gaps), np.array(forces)
    inside = (gaps > 1e-6) & (gaps < 0.9e-4)
    assert inside.any() and np.all(forces[inside] > 0)            # particle 0 pulled towards +x
    beyond = gaps > 1.01e-4
    assert beyond.any() and np.all(forces[beyond] == 0)
    # the same geometry without cohesion: no force once apart
    sim2 = Simulation(free_space_config(n=2, dt=2e-6), np.array([[0, 0, 0], [2 * R + 5e-5, 0, 0]]))
    assert sim2.f[0, 0] == 0.0


def test_granular_hooke_and_dshf_run():
    """Seed 003 Hooke with given constants and seed 001 dshf friction: a sliding sphere stops slipping."""
    law = GranularHooke(k_n=1000.0, k_t=286.0, gamma_n=2e-3, gamma_t=1e-3)
    dt = math.pi * math.sqrt(M / 1000.0) / 50
    cfg = DEMConfig(radii=np.array([R]), density=2380.0, contact=law, dt=dt, friction=FrictionDSHF(), walls=_floor())
    sim = Simulation(cfg, np.array([[0, 0, R - M * 9.81 / 1000]]), np.array([[0.5, 0, 0]]))
    sim.run(int(0.3 / dt))
    assert sim.v[0, 0] == pytest.approx(5 / 7 * 0.5, rel=0.01)
    assert sim.w[0, 1] * R == pytest.approx(sim.v[0, 0], rel=0.01)
