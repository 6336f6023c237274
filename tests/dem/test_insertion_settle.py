"""Insertion, settling, bed height and packing fraction (the zhao2008-slot bed: tests/studies/runs/test_dem_bed.py)."""
import math

import numpy as np
import pytest

from dem.engine import Simulation
from dem.insertion import insert_random
from dem.params import CoulombFriction, DEMConfig, LinearSpringDashpot
from dem.settle import bed_height, packing_fraction, settle, sphere_slab_volume
from dem.walls import box_planes, make_walls


def test_insertion_too_dense_says_how_many_fit():
    with pytest.raises(ValueError, match=r"placed only \d+ of 2000"):
        insert_random(np.full(2000, 1e-3), (0, 0, 0), (0.02, 0.02, 0.02), max_rounds=5)


def test_sphere_slab_volume_and_packing_of_a_lattice():
    """Exact cap volumes: a simple cubic lattice has phi = pi/6 in any slab of whole layers."""
    assert sphere_slab_volume(0.0, 1.0, -2, 2) == pytest.approx(4 / 3 * math.pi)
    assert sphere_slab_volume(0.0, 1.0, 0, 2) == pytest.approx(2 / 3 * math.pi)
    g = np.arange(20) * 2e-3 + 1e-3
    x = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T
    r = np.full(len(x), 1e-3)
    phi = packing_fraction(x, r, 0.0123, 0.0323, lambda z: np.full_like(z, 0.04 ** 2))
    assert phi == pytest.approx(math.pi / 6, rel=1e-3)
    assert bed_height(x, r, 4e-3) == pytest.approx(0.04)


def test_settle_small_box_bed():
    lo, hi = (0, 0, 0), (0.03, 0.012, 0.05)
    walls = make_walls(box_planes(lo, hi, skip=("z1",)), domain_min=(-0.01, -0.01, -0.01), domain_max=(0.04, 0.02, 0.2))
    n = 800
    r = np.full(n, 1e-3)
    x = insert_random(r, lo, hi, walls=walls, seed=1)
    law = LinearSpringDashpot(1000.0, 0.5)
    cfg = DEMConfig(radii=r, density=2380.0, contact=law, dt=0.19 * law.collision_time(2380 * 4 / 3 * math.pi * 1e-9 / 2),
                    friction=CoulombFriction(0.3), walls=walls)
    sim = Simulation(cfg, x)
    steps, ok, ke = settle(sim, 5e-12, chunk=1000, max_steps=30000)
    assert ok and ke < 5e-12
    h = bed_height(sim.x, sim.radius, 4e-3)
    phi = packing_fraction(sim.x, sim.radius, 0.004, h - 0.006, lambda z: np.full_like(z, 0.03 * 0.012))
    assert 0.5 < phi < 0.64                      # narrow box: walls loosen it a little
