"""Circulation rate and cycle times from synthetic DEM trajectories on a known loop, by hand."""
import numpy as np
import pytest

from studies.analysis import trajectories

T = 0.8          # s, period of the loop
N_P = 10         # particles
DT = T / 100     # s, frame interval


def loop(s):
    """Position on the loop at phase s in [0, 1): up the spout on x = 0 to z = 0.2 m, out to
    x = 0.05 m, down the annulus, back in along z = 0."""
    s = np.mod(s, 1.0)
    q = np.mod(s, 0.25) / 0.25
    x = np.select([s < 0.25, s < 0.5, s < 0.75], [0.0 * q, 0.05 * q, 0.05 + 0.0 * q], 0.05 * (1 - q))
    z = np.select([s < 0.25, s < 0.5, s < 0.75], [0.2 * q, 0.2 + 0.0 * q, 0.2 * (1 - q)], 0.0 * q)
    return x, z


def frames(periods=3, shuffle=False):
    t = np.arange(0, int(round(periods * T / DT)) + 1) * DT
    phase = (t[:, None] / T) + (np.arange(N_P)[None, :] + 0.5) / N_P / 1.0
    x, z = loop(phase)
    pos = np.stack([x, np.zeros_like(x), z], axis=-1)
    ids = np.tile(np.arange(N_P), (t.size, 1))
    if shuffle:
        rng = np.random.default_rng(1)
        for k in range(t.size):
            perm = rng.permutation(N_P)
            pos[k], ids[k] = pos[k, perm], ids[k, perm]
    return t, ids, pos


@pytest.mark.parametrize("shuffle", [False, True])
def test_circulation_rate_counts_annulus_down_and_spout_up(shuffle):
    """Each particle crosses z = 0.1 m once down in the annulus and once up in the spout per period:
    in 3 periods 30 crossings each way, 30 / 2.4 s = 12.5 1/s; with m_p = 1e-5 kg, 1.25e-4 kg/s."""
    t, ids, pos = frames(shuffle=shuffle)
    c = trajectories.circulation_rate(t, ids, pos, plane_z=0.1, spout_radius=0.01, particle_mass=1e-5)
    assert (c.down_annulus, c.up_spout) == (30, 30)
    assert c.down_annulus_per_s == pytest.approx(12.5) and c.mass_rate == pytest.approx(1.25e-4)
    assert c.units["mass_rate"] == "kg/s"


def test_cycle_time_is_the_loop_period():
    """Every counted entry into the spout base comes one period after the last: t_c = 0.8 s exactly
    (phases are whole frames, the spout edge 0.0111 m lies between frames); 10 particles, 2 or 3
    completed cycles each in 3.5 periods."""
    t, ids, pos = frames(periods=3.5)
    ct = trajectories.cycle_times(t, ids, pos, spout_radius=0.0111, base_z=0.02, top_z=0.15)
    assert ct.particles == N_P and ct.values.size >= 2 * N_P
    assert ct.mean == pytest.approx(T) and ct.std == pytest.approx(0.0, abs=1e-12)


def test_jitter_at_the_spout_edge_is_not_a_cycle():
    """A particle stepping in and out of the spout base three times without rising to top_z enters
    once: no cycle."""
    t = np.arange(8) * 0.01
    x = np.array([0.02, 0.005, 0.02, 0.005, 0.02, 0.005, 0.02, 0.005])
    pos = np.stack([x, np.zeros(8), np.full(8, 0.01)], axis=-1)[:, None, :]
    ct = trajectories.cycle_times(t, [7], pos, spout_radius=0.01, base_z=0.02, top_z=0.15)
    assert ct.values.size == 0 and ct.particles == 0


def test_inconsistent_frames_are_refused():
    t, ids, pos = frames()
    with pytest.raises(ValueError, match="positions must be"):
        trajectories.circulation_rate(t[:-1], ids, pos, 0.1, 0.01)
    ids[3, 0] = 99
    with pytest.raises(ValueError, match="same particle ids"):
        trajectories.circulation_rate(t, ids, pos, 0.1, 0.01)
