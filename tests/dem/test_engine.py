"""Engine hard cases: overlap threshold, NaN and escape errors naming step and particle (checkpoint
left intact), outlet removal counted, restart from a checkpoint continues the same run."""

import numpy as np
import pytest

from dem.checkpoint import load_checkpoint, restart, save_checkpoint
from dem.engine import Simulation
from dem.errors import EscapedParticleError, NonFiniteError, OverlapError
from dem.insertion import insert_random
from dem.params import CoulombFriction, DEMConfig, LinearSpringDashpot, Walls
from dem.walls import box_planes, make_walls

from conftest import free_space_config


def _box_bed(n=400, seed=0, outlet=None, **kw):
    lo, hi = (0, 0, 0), (0.03, 0.01, 0.04)
    walls = make_walls(box_planes(lo, hi, skip=("z1",)), outlet_height=outlet,
                       domain_min=(-0.01, -0.01, -0.01), domain_max=(0.04, 0.02, 0.2))
    r = np.full(n, 1e-3)
    x = insert_random(r, lo, hi, walls=walls, seed=seed)
    cfg = DEMConfig(radii=r, density=2380.0, contact=LinearSpringDashpot(1000.0, 0.9), dt=4e-5,
                    friction=CoulombFriction(0.3), walls=walls, **kw)
    return cfg, x


def test_initial_overlap_beyond_threshold_names_particles():
    cfg = free_space_config(n=3)
    x = np.array([[0, 0, 0], [1.9e-3, 0, 0], [0.01, 0, 0]])       # 0 and 1 overlap by 10 %
    with pytest.raises(OverlapError, match=r"\(0, 1\) by 10.0%"):
        Simulation(cfg, x)
    Simulation(cfg, np.array([[0, 0, 0], [1.99e-3, 0, 0], [0.01, 0, 0]]))   # 1 % is accepted
    walls = Walls(planes=np.array([[0, 0, 0, 0, 0, 1.0]]), domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    with pytest.raises(OverlapError, match="overlap a wall"):
        Simulation(free_space_config(n=1, walls=walls), np.array([[0, 0, 0.5e-3]]))


def test_nan_stops_with_step_and_particle_and_keeps_checkpoint(tmp_path):
    cfg, x = _box_bed(200)
    sim = Simulation(cfg, x)
    ck = tmp_path / "bed.npz"
    sim.run(100, checkpoint_every=50, checkpoint_path=ck)
    saved = load_checkpoint(ck)[0]
    assert saved.step == 100
    victim = 17
    sim.v[victim, 0] = np.nan
    with pytest.raises(NonFiniteError, match=r"step 101: particle 17 has a non-finite state"):
        sim.run(100, checkpoint_every=1, checkpoint_path=ck)
    again = load_checkpoint(ck)[0]
    assert again.step == 100 and np.array_equal(again.x, saved.x)


def test_escaped_particle_is_named():
    walls = Walls(domain_min=(-0.01, -0.01, -0.01), domain_max=(0.01, 0.01, 0.01))
    sim = Simulation(free_space_config(n=1, walls=walls, dt=1e-5), np.array([[0, 0, 0.0]]),
                     np.array([[0, 0, 10.0]]))
    with pytest.raises(EscapedParticleError, match=r"step 101: particle 0 escaped"):
        sim.run(1000)


def test_outlet_removes_and_counts():
    cfg = free_space_config(n=3, walls=Walls(outlet_height=0.01, domain_min=(-1, -1, -1), domain_max=(1, 1, 1)),
                            dt=1e-5)
    x = np.array([[0, 0, 0.0], [0.01, 0, 0.0], [0.02, 0, 0.0]])
    v = np.array([[0, 0, 1.0], [0, 0, 0.0], [0, 0, 2.0]])
    sim = Simulation(cfg, x, v)
    gone = sim.run(1000)     # 0.01 s: particle 2 reaches 0.02 m, particle 0 exactly 0.01 m
    gone += sim.run(100)
    assert gone == 2 and sim.removed == 2 and sim.n == 1
    assert sorted(sim.removed_ids) == [0, 2] and list(sim.ids) == [1]


def test_restart_continues_the_run(tmp_path):
    cfg, x = _box_bed(300, seed=2)
    a = Simulation(cfg, x)
    a.run(400)
    save_checkpoint(tmp_path / "c.npz", a)
    a.run(300)
    b = restart(cfg, tmp_path / "c.npz")
    assert b.step_count == 400
    b.run(300)
    np.testing.assert_array_equal(b.x, a.x)          # bit for bit: lists and springs restored as saved
    np.testing.assert_array_equal(b.ids, a.ids)
    assert np.sum(b.nlist.hist != 0) > 0          # tangential springs came back with the restart


def test_settled_bed_rests_and_energy_decays():
    cfg, x = _box_bed(300, seed=3)
    sim = Simulation(cfg, x)
    sim.run(5000)
    ke = sim.kinetic_energy() / sim.n
    assert ke < 1e-9
    assert np.all(sim.x[:, 2] > 0.9e-3)           # nobody through the floor


def test_external_force_accelerates_a_free_particle_exactly():
    """A constant external force F on a free sphere without gravity: v(t) = F t / m (velocity Verlet
    is exact for constant force); the force array follows the particle through renumbering."""
    import math as _m
    from dem.engine import Simulation
    from dem.params import DEMConfig, LinearSpringDashpot, Walls
    r, rho = 1e-3, 2500.0
    cfg = DEMConfig(radii=np.full(1, r), density=rho, contact=LinearSpringDashpot(1000.0, 0.9), dt=1e-5,
                    gravity=(0.0, 0.0, 0.0), walls=Walls(domain_min=(-1, -1, -1), domain_max=(1, 1, 1)))
    sim = Simulation(cfg, np.zeros((1, 3)))
    sim.external_force = np.array([[2e-5, 0.0, 0.0]])
    sim.run(1000)
    m = rho * 4 / 3 * _m.pi * r ** 3
    assert sim.v[0, 0] == pytest.approx(2e-5 * 1000 * 1e-5 / m, rel=1e-12)
