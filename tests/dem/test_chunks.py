"""The threaded force kernel: chunks with halos give the forces of one chunk (each contact once,
the reaction to the partner), serial == threaded, and a run does not depend on the chunk count
beyond rounding."""
import numpy as np
import pytest

import dem.engine as engine
from dem.engine import Simulation
from dem.insertion import insert_random
from dem.params import CoulombFriction, DEMConfig, LinearSpringDashpot, RollingFriction
from dem.walls import box_planes, make_walls


def _bed(n=600, seed=4, **kw):
    lo, hi = (0, 0, 0), (0.03, 0.01, 0.06)
    walls = make_walls(box_planes(lo, hi, skip=("z1",)), domain_min=(-0.01, -0.01, -0.01), domain_max=(0.04, 0.02, 0.2))
    r = np.random.default_rng(seed).uniform(0.8e-3, 1.2e-3, n)
    x = insert_random(r, lo, hi, walls=walls, seed=seed)
    cfg = DEMConfig(radii=r, density=2380.0, contact=LinearSpringDashpot(1000.0, 0.9), dt=2e-5,
                    friction=CoulombFriction(0.3), walls=walls, **kw)
    return cfg, x


@pytest.fixture
def chunks(monkeypatch):
    """Set the number of force-kernel chunks of new simulations."""
    def use(k):
        monkeypatch.setattr(engine, "chunk_count", lambda n: k)
    return use


def _settled(cfg, x, k, chunks, steps=10000):
    chunks(k)
    sim = Simulation(cfg, x)
    sim.run(steps)
    return sim


def _forces(sim, k, kernel):
    """f, tq and springs of one force call with k chunks (springs restored afterwards)."""
    nl = sim.nlist
    hist0 = nl.hist.copy()
    nl.plan(k)
    f, tq = np.zeros_like(sim.f), np.zeros_like(sim.tq)
    kernel(sim.x, sim.v, sim.w, sim.radius, sim.mass, sim.inertia, nl.nbr, nl.start, nl.hist, nl.bridge,
           sim.planes, sim.phist.copy(), sim.pmask.copy(), sim.tris, sim.tnorm, nl.wnbr, nl.wnn, nl.whist, np.zeros((k, nl.wcap, 7)),
           sim.pp, sim.pw, sim.g[0], sim.g[1], sim.g[2], sim.dt, f, tq, nl.bounds, nl.hlen,
           nl.hf, nl.ht, np.zeros((0, 3)), np.zeros((0, 3)))
    springs = nl.hist.copy()
    nl.hist[:] = hist0
    return f, tq, springs, nl.hlen.copy()


@pytest.mark.parametrize("rolling", [False, True])
def test_chunked_forces_equal_one_chunk(chunks, rolling):
    cfg, x = _bed(rolling=RollingFriction(0.05) if rolling else None)
    sim = _settled(cfg, x, 1, chunks)
    assert sim.contacts_per_particle() > 2.0
    ref_f, ref_tq, ref_s, _ = _forces(sim, 1, sim.k.forces.serial)
    scale_f, scale_t = np.abs(ref_f).max(), np.abs(ref_tq).max()
    for k in (2, 3, 7):
        for kernel in (sim.k.forces.serial, sim.k.forces.parallel):
            f, tq, springs, hlen = _forces(sim, k, kernel)
            assert hlen[:-1].max() > 0                      # pairs do cross the chunk boundaries
            assert np.abs(f - ref_f).max() <= 1e-12 * scale_f
            assert np.abs(tq - ref_tq).max() <= 1e-12 * scale_t
            np.testing.assert_array_equal(springs, ref_s)   # each contact's spring once, as with one chunk


def test_run_does_not_depend_on_chunks_beyond_rounding(chunks, tmp_path):
    """A settled bed restarted with 1 and with 3 chunks: the same run to rounding."""
    from dem.checkpoint import restart, save_checkpoint
    cfg, x = _bed(n=500, seed=6)
    base = _settled(cfg, x, 1, chunks)
    save_checkpoint(tmp_path / "bed.npz", base)
    runs = []
    for k in (1, 3):
        chunks(k)
        sim = restart(cfg, tmp_path / "bed.npz")
        sim.run(1000)
        assert sim.nlist.bounds.shape[0] == k + 1
        runs.append(sim)
    a, b = runs
    assert a.contacts_per_particle() > 2.0
    np.testing.assert_array_equal(a.ids, b.ids)
    assert np.abs(a.x - b.x).max() < 1e-12              # m
    assert np.abs(a.v - b.v).max() < 1e-9               # m/s


def test_serial_equals_threaded_run(chunks):
    cfg, x = _bed(n=500, seed=8)
    chunks(2)
    a = Simulation(cfg, x)
    b = Simulation(cfg, x)
    b._pick = lambda dual: dual.serial                   # force the serial build of every kernel
    a._pick = lambda dual: dual.parallel
    a.run(400)
    b.run(400)
    np.testing.assert_array_equal(a.x, b.x)             # same chunks, same sums: bit for bit
    np.testing.assert_array_equal(a.w, b.w)


def _verlet_by_hand(sim, steps):
    """Velocity Verlet written out in numpy, the independent reference: v += dt/2 F/m, x += dt v,
    F from the new x (and the half-step v), v += dt/2 F/m; with rotation w += dt/2 T/I at both
    kicks (spheres: orientation is not tracked). The same operations in the same order as the
    engine's compiled loop, so equal to the last bit."""
    h, dt = 0.5 * sim.dt, sim.dt
    im, ii = sim.inv_mass[:, None], sim.inv_inertia[:, None]
    for _ in range(steps):
        sim.v += h * sim.f * im
        if sim.flags.rotation:
            sim.w += h * sim.tq * ii
        sim.x += dt * sim.v
        sim._forces()
        sim.v += h * sim.f * im
        if sim.flags.rotation:
            sim.w += h * sim.tq * ii


@pytest.mark.parametrize("rotation", [True, False])
def test_fused_steps_equal_velocity_verlet_by_hand(rotation):
    """The engine's compiled step loop (kernel_template.advance) does exactly the velocity-Verlet
    kicks and drift of _verlet_by_hand around the force kernel: bit for bit."""
    cfg, x = _bed(n=300, seed=11, rotation=rotation)
    a = Simulation(cfg, x)
    a.run(20000)                                      # a bed at rest, in contact
    b = Simulation.from_state(cfg, a.state(), history={k: np.copy(v) for k, v in a.history().items()})
    a.run(30)
    _verlet_by_hand(b, 30)
    assert a.nlist.builds == b.nlist.builds                 # no rebuild in between (else compare after it)
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.v, b.v)
    np.testing.assert_array_equal(a.w, b.w)
