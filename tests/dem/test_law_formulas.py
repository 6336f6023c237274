"""Liquid-bridge cohesion and friction-dshf through the running engine, against the published
formulas written out here: Willett et al. (2000) capillary force, Lian et al. (1993) rupture
distance, seed 001 Eqs. 17-21 for the slip of a sphere sliding on a plane (integrated here)."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dem.engine import Simulation
from dem.params import DEMConfig, FrictionDSHF, LinearSpringDashpot, LiquidBridge, Walls
from dem.walls import plane

GAMMA, THETA_DEG, VOLUME = 0.072, 20.0, 2e-12   # the engine takes the contact angle in degrees
THETA = math.radians(THETA_DEG)                  # the formulas below, in radians


def willett(s, r1, r2):
    """Willett et al. (2000), Eq. 15: F = 2 pi R gamma cos(theta) / (1 + 1.05 S^ + 2.5 S^2),
    S^ = S sqrt(R/V), R = 2 R1 R2/(R1 + R2)."""
    r = 2 * r1 * r2 / (r1 + r2)
    sh = s * math.sqrt(r / VOLUME)
    return 2 * math.pi * r * GAMMA * math.cos(THETA) / (1 + 1.05 * sh + 2.5 * sh * sh)


def _wet_pair(r1, r2, speed=0.2, dt=1e-6):
    law = LinearSpringDashpot(1000.0, 0.9)
    cfg = DEMConfig(radii=np.array([r1, r2]), density=2380.0, contact=law, dt=dt, gravity=(0, 0, 0),
                    cohesion=LiquidBridge(GAMMA, THETA_DEG, VOLUME),
                    walls=Walls(domain_min=(-1, -1, -1), domain_max=(1, 1, 1)))
    x = np.array([[0.0, 0, 0], [r1 + r2 - 1e-8, 0, 0]])
    return Simulation(cfg, x, np.array([[-speed, 0, 0], [speed, 0, 0]]))


@pytest.mark.parametrize("r2", [1e-3, 0.5e-3])
def test_capillary_force_against_separation(r2):
    """A wet pair drawn apart: the force on each sphere is Willett's at the current gap (1 %), for
    equal and unequal spheres, until the gap passes Lian's S_c = (1 + theta/2) V^(1/3)."""
    r1 = 1e-3
    s_c = (1 + THETA / 2) * VOLUME ** (1 / 3)
    sim = _wet_pair(r1, r2)
    checked = 0
    for _ in range(4000):
        sim.run(1)
        gap = sim.x[1, 0] - sim.x[0, 0] - r1 - r2
        if 0.02 * s_c < gap < 0.98 * s_c:
            assert sim.f[0, 0] == pytest.approx(willett(gap, r1, r2), rel=0.01)
            assert sim.f[1, 0] == pytest.approx(-willett(gap, r1, r2), rel=0.01)
            checked += 1
        elif gap > 1.02 * s_c:
            assert sim.f[0, 0] == 0.0
    assert checked > 100 and gap > 1.02 * s_c


def test_bridge_ruptures_at_the_lian_distance():
    """The last gap with a force and the first without bracket S_c within the travel of one step."""
    r = 1e-3
    s_c = (1 + THETA / 2) * VOLUME ** (1 / 3)
    sim = _wet_pair(r, r)
    last_on = first_off = None
    for _ in range(4000):
        sim.run(1)
        gap = sim.x[1, 0] - sim.x[0, 0] - 2 * r
        if sim.f[0, 0] > 0:
            last_on = gap
        elif gap > 0 and first_off is None:
            first_off = gap
            break
    step = (sim.v[1, 0] - sim.v[0, 0]) * sim.dt * 1.01
    assert last_on <= s_c <= first_off and first_off - last_on <= step


P = FrictionDSHF()   # seed 001 Table 3


def dshf_mu(v):
    """Seed 001 Eqs. 18-21."""
    if v <= P.v_glide:
        s = v / P.v_glide
        return P.mu_stick + (P.mu_stick - P.mu_glide) * (s - 2) * s
    if v <= P.v_limit:
        return P.mu_glide
    vr = (v - P.v_limit) / P.slope_limit
    return P.mu_glide * (1 + vr) / (1 + P.mu_glide / P.mu_limit * vr)


@pytest.mark.parametrize("v0", [0.8, 3.0, 14.0])
def test_dshf_slip_of_a_sphere_sliding_on_a_plane(v0):
    """A sphere launched sliding without spin: its slip v_r = v - w r obeys
    dv_r/dt = -(7/2) g mu_f(v_r) (dv/dt = -mu g, r dw/dt = 5/2 mu g), which the test integrates with
    the seed's mu_f; the engine's slip at half and at 90 % of the sliding time within 1 % (the
    velocity of the centre within 0.1 %). v0 = 14 m/s reaches Eq. 20, 3 m/s Eq. 19, 0.8 Eq. 18."""
    g, r = 9.81, 1e-3
    law = LinearSpringDashpot(1000.0, 0.9)
    m = 2380.0 * 4 / 3 * math.pi * r ** 3
    dt = law.collision_time(m, wall=True) / 50
    walls = Walls(planes=plane((0, 0, 0), (0, 0, 1))[None], domain_min=(-100, -1, -1), domain_max=(100, 1, 1))
    cfg = DEMConfig(radii=np.array([r]), density=2380.0, contact=law, dt=dt, friction=P, walls=walls)
    sim = Simulation(cfg, np.array([[-90.0, 0, r - m * g / 1000.0]]), np.array([[v0, 0, 0]]))
    stop = solve_ivp(lambda t, y: [-3.5 * g * dshf_mu(y[0])], (0, 100), [v0], events=lambda t, y: y[0] - 1e-3,
                     rtol=1e-10, atol=1e-12).t_events[0][0]
    for frac in (0.5, 0.9):
        t = frac * stop
        ref = solve_ivp(lambda t, y: [-3.5 * g * dshf_mu(y[0])], (0, t), [v0], rtol=1e-10, atol=1e-12).y[0, -1]
        sim.run(int(round((t - sim.time) / dt)))
        slip = sim.v[0, 0] - sim.w[0, 1] * r
        assert slip == pytest.approx(ref, rel=0.01)
        assert sim.v[0, 0] == pytest.approx(v0 - (v0 - ref) / 3.5, rel=1e-3)
