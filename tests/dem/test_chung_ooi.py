"""Chung & Ooi (2011) benchmark impacts through the engine; every expected value is computed here
from the published formula (Hertz, Johnson 1985; the damped oscillator; the sliding impulse of Maw,
Barber & Fawcett 1976), or from the fine-step integration of the documented law where the impact
sticks (dem/oblique_reference.py)."""
import math

import numpy as np
import pytest

from dem.oblique_reference import oblique_wall_impact
from dem.params import CoulombFriction, GranularHooke, HertzMindlin, LinearSpringDashpot
from dem.verification import CASES
from dem.verification_chung_ooi import impact

GLASS = (4.8e10, 0.20, 2800.0)          # Chung & Ooi Test 1
AL_OXIDE = (3.8e11, 0.23, 4000.0)       # Tests 3-4


def mass(r, rho):
    return rho * 4.0 / 3.0 * math.pi * r ** 3


def hertz_theory(m, r, e_star, v):
    """t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5); delta_max = (15 m* v^2/(16 E* R*^(1/2)))^(2/5); F_max."""
    d = (15 * m * v * v / (16 * e_star * r ** 0.5)) ** 0.4
    return 2.87 * (m * m / (r * e_star ** 2 * v)) ** 0.2, d, 4 / 3 * e_star * r ** 0.5 * d ** 1.5


def _check(got, want, steps):
    assert got["duration"] == pytest.approx(want[0], rel=max(0.01, 2.0 / steps))
    assert got["delta_max"] == pytest.approx(want[1], rel=0.01)
    assert got["force_max"] == pytest.approx(want[2], rel=0.01)


@pytest.mark.parametrize("r2, rho2", [(0.010, 2800.0), (0.005, 5600.0)])
def test_hertz_elastic_impact_of_two_spheres(r2, rho2):
    """Test 1 (glass, R = 10 mm, 10 m/s each), and a smaller, denser partner (Tests 8-9)."""
    e, nu, rho = GLASS
    r1, v, n = 0.010, 20.0, 200
    m1, m2 = mass(r1, rho), mass(r2, rho2)
    m_star, r_star = m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2)
    e_star = e / (2 * (1 - nu ** 2))
    want = hertz_theory(m_star, r_star, e_star, v)
    law = HertzMindlin(youngs_modulus=e, poisson=nu, restitution=1.0)
    got = impact(law, [r1, r2], np.array([rho, rho2]), v, want[0] / n)
    _check(got, want, n)
    assert got["v_n_after"] == pytest.approx(v, rel=1e-3)


def test_hertz_elastic_impact_on_a_plane():
    """Test 2: aluminium alloy sphere, R = 0.1 m, 0.2 m/s, on a plane 1000 times stiffer."""
    e, nu, rho, r, v, n = 7.0e10, 0.30, 2699.0, 0.10, 0.2, 200
    e_star = 1 / ((1 - nu ** 2) / e + (1 - nu ** 2) / (1000 * e))
    want = hertz_theory(mass(r, rho), r, e_star, v)
    law = HertzMindlin(youngs_modulus=e, poisson=nu, restitution=1.0, youngs_modulus_wall=1000 * e, poisson_wall=nu)
    _check(impact(law, [r], rho, v, want[0] / n, wall=True), want, n)


@pytest.mark.parametrize("wall", [False, True])
def test_linear_elastic_impact(wall):
    """Harmonic oscillator: t_c = pi sqrt(m*/K), delta_max = v sqrt(m*/K), F_max = K delta_max."""
    k, r, v, n = 1e7, 0.010, 20.0, 200
    m_star = mass(r, 2800.0) / (1 if wall else 2)
    w = math.sqrt(k / m_star)
    got = impact(LinearSpringDashpot(k, 1.0), [r] if wall else [r, r], 2800.0, v, math.pi / w / n, wall=wall)
    _check(got, (math.pi / w, v / w, k * v / w), n)


def _mean_restitution(law, m_star, k, steps, phases=64, r=0.0025, rho=4000.0, v=3.9):
    dt = math.pi * math.sqrt(m_star / k) / steps
    return np.mean([impact(law, [r, r], rho, v, dt, phase=(i + 0.5) / phases)["v_n_after"] / v
                    for i in range(phases)])


@pytest.mark.parametrize("steps", [9, 20])
@pytest.mark.parametrize("e", [0.3, 0.5, 0.7, 0.9, 0.95])
def test_linear_restitution_at_the_shipped_steps(e, steps):
    """Test 3 at the scenes' 9 and 20 steps per contact: the discrete calibration gives e (mean over
    entry phases) within 1 %."""
    k = 1e7
    m_star = mass(0.0025, 4000.0) / 2
    assert _mean_restitution(LinearSpringDashpot(k, e), m_star, k, steps) == pytest.approx(e, rel=0.01)


def test_continuous_damping_misses_e_at_nine_steps():
    """Without the calibration (seed 001 Eq. 16 as for dt -> 0) e = 0.3 comes out > 1 % low at 9 steps."""
    k, m_star = 1e7, mass(0.0025, 4000.0) / 2
    law = LinearSpringDashpot(k, 0.3, damping_calibration="continuous")
    assert _mean_restitution(law, m_star, k, 9) < 0.3 * 0.99


def _hooke(e, m_star, k, calibration="discrete"):
    """Granular Hooke with gamma_n chosen for e by the damped oscillator (seed 001 Eq. 16), and the e
    its constants promise: e = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = gamma/(2 sqrt(m* k))."""
    ln = math.log(e)
    gamma = -2 * ln * math.sqrt(m_star * k) / math.sqrt(math.pi ** 2 + ln ** 2)
    zeta = gamma / (2 * math.sqrt(m_star * k))
    law = GranularHooke(k_n=k, k_t=2 / 7 * k, gamma_n=gamma, gamma_t=0.0, damping_calibration=calibration)
    return law, math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))


@pytest.mark.parametrize("e", [0.3, 0.5, 0.7, 0.9, 0.95])
def test_hooke_restitution_of_its_constants_at_nine_steps(e):
    """Test 3 at 9 steps per undamped contact: gamma_n rescaled to the step keeps the constants' e
    (mean over 64 entry phases) within 1 %."""
    k, m_star = 1e7, mass(0.0025, 4000.0) / 2
    law, expect = _hooke(e, m_star, k)
    assert _mean_restitution(law, m_star, k, 9) == pytest.approx(expect, rel=0.01)


def test_hooke_constants_as_given_miss_e_at_nine_steps():
    """damping_calibration "continuous" (the constants as given): e = 0.3 comes out > 1 % low at 9 steps."""
    k, m_star = 1e7, mass(0.0025, 4000.0) / 2
    law, expect = _hooke(0.3, m_star, k, "continuous")
    assert _mean_restitution(law, m_star, k, 9) < expect * 0.99


def _hertz_mean_restitution(e, steps, calibration="discrete", phases=64):
    """Test 3 for Hertz (aluminium oxide, R = 2.5 mm, 3.9 m/s): mean e over entry phases with dt the
    Johnson contact time at 3.9 m/s over ``steps``; the damping calibrated at the impact's speed."""
    e_mod, nu, rho = AL_OXIDE
    r, v = 0.0025, 3.9
    m_star = mass(r, rho) / 2
    t_c = hertz_theory(m_star, r / 2, e_mod / (2 * (1 - nu ** 2)), v)[0]
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=e, impact_speed=v,
                       damping_calibration=calibration)
    return np.mean([impact(law, [r, r], rho, v, t_c / steps, phase=(i + 0.5) / phases)["v_n_after"] / v
                    for i in range(phases)])


@pytest.mark.parametrize("e", [0.3, 0.5, 0.7, 0.9, 0.95])
def test_hertz_restitution_at_eighteen_steps(e):
    """Test 3 at 18 steps per contact (twice the linear law's 9, below the Rayleigh-time bound): the
    Tsuji damping calibrated to the velocity-Verlet collision gives e within 1 %."""
    assert _hertz_mean_restitution(e, 18) == pytest.approx(e, rel=0.01)


def test_hertz_continuous_calibration_misses_e_at_eighteen_steps():
    """damping_calibration "exact" (the continuous collision): e = 0.3 comes out > 1 % low at 18 steps."""
    assert _hertz_mean_restitution(0.3, 18, "exact") < 0.3 * 0.99


def _oblique(angle, steps, mu=0.092):
    e_mod, nu, rho = AL_OXIDE
    r, speed = 0.0025, 3.9
    v_n, v_t = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    e_star = 1 / ((1 - nu ** 2) / e_mod + (1 - nu ** 2) / (1000 * e_mod))
    g_star = 1 / (2 * (2 - nu) * (1 + nu) / e_mod + 2 * (2 - nu) * (1 + nu) / (1000 * e_mod))
    m = mass(r, rho)
    dt = hertz_theory(m, r, e_star, v_n)[0] / steps
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=1.0, youngs_modulus_wall=1000 * e_mod,
                       poisson_wall=nu)
    sim = impact(law, [r], rho, v_n, dt, wall=True, v_t=v_t, friction=CoulombFriction(mu))["sim"]
    return sim, m, r, e_star, g_star, v_n, v_t, dt, mu


@pytest.mark.parametrize("angle", [45.0, 60.0, 80.0])
def test_oblique_impact_that_slides_throughout(angle):
    """Test 4, psi_1 = 2(1 - nu)/(2 - nu) v_t/(mu v_n) >= 4 chi - 1: tangential impulse mu (1 + e) m v_n
    (e = 1): v_x2 = v_t - 2 mu v_n, w_2 = 5/2 * 2 mu v_n / r (lever r - delta: 0.2 %)."""
    sim, m, r, *_, v_n, v_t, dt, mu = _oblique(angle, 20)
    nu = AL_OXIDE[1]
    assert 2 * (1 - nu) / (2 - nu) * v_t / (mu * v_n) >= 4 * 3.5 * (1 - nu) / (2 - nu) - 1
    assert sim.v[0, 0] / v_t == pytest.approx(1 - 2 * mu * v_n / v_t, rel=0.01)
    assert sim.w[0, 1] == pytest.approx(2.5 * 2 * mu * v_n / r, rel=0.01)


@pytest.mark.parametrize("angle", [5.0, 10.0, 20.0])
def test_oblique_impact_that_sticks_sees_the_mindlin_stiffness(angle):
    """Test 4 at small angles, 100 steps per contact: against the law integrated at 50 times finer
    steps with S_t = 8 G* sqrt(R* delta) (1 %); with S_t / 4 the reference moves beyond 1 %."""
    sim, m, r, e_star, g_star, v_n, v_t, dt, mu = _oblique(angle, 100)
    vx, wy, _ = oblique_wall_impact(m, r, e_star, g_star, mu, v_n, v_t, dt)
    assert sim.v[0, 0] == pytest.approx(vx, rel=0.01)
    assert sim.w[0, 1] == pytest.approx(wy, rel=0.01)
    vx4, wy4, _ = oblique_wall_impact(m, r, e_star, g_star / 4, mu, v_n, v_t, dt)
    assert abs(wy4 / wy - 1) > 0.02 or abs(vx4 / vx - 1) > 0.02


def test_cases_registered():
    assert {"chung_ooi", "chung_ooi_elastic_normal", "chung_ooi_damped_normal", "chung_ooi_oblique_wall"} <= set(CASES)
    recs = CASES["chung_ooi_elastic_normal"](material="limestone")
    assert all(r["rel_error"] <= r["tolerance"] for r in recs)


@pytest.mark.parametrize("spin", [100.0, 500.0])
def test_spinning_sphere_dropped_on_a_plane_slides(spin):
    """Test 6: a sphere spinning at w0 about y hits the plane normally at 0.2 m/s; its contact point
    slips at -r w0, so the friction impulse mu (1 + e) m v_n pushes it along +x: v_x = 2 mu v_n,
    w = w0 - 5/2 * 2 mu v_n / r (e = 1)."""
    from dem.verification_chung_ooi import impact as hit
    e_mod, nu, rho = AL_OXIDE
    r, v_n, mu = 0.0025, 0.2, 0.092
    e_star = 1 / ((1 - nu ** 2) / e_mod + (1 - nu ** 2) / (1000 * e_mod))
    dt = hertz_theory(mass(r, rho), r, e_star, v_n)[0] / 20
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=1.0, youngs_modulus_wall=1000 * e_mod,
                       poisson_wall=nu)
    sim = hit(law, [r], rho, v_n, dt, wall=True, spin=(spin, 0.0), friction=CoulombFriction(mu))["sim"]
    assert sim.v[0, 0] == pytest.approx(2 * mu * v_n, rel=0.01)
    assert sim.w[0, 1] == pytest.approx(spin - 2.5 * 2 * mu * v_n / r, rel=0.01)


@pytest.mark.parametrize("angle", [10.0, 45.0])
def test_oblique_impact_of_two_spheres_of_other_size_and_density(angle):
    """Tests 7-9: 2.5 mm aluminium oxide on a 5 mm sphere of density 2700, 100 steps per contact:
    the engine against the law integrated for the pair at 50 times finer steps (1 %), and at 45 deg
    (sliding) the velocities against the impulse balance with J_t = mu (1 + e) m* v_n about the
    line of centres at the largest overlap (1 %)."""
    from dem.oblique_reference import oblique_pair_impact
    e_mod, nu, rho = AL_OXIDE
    r, rho2, mu, speed = [0.0025, 0.005], 2700.0, 0.092, 3.9
    m = [mass(r[0], rho), mass(r[1], rho2)]
    m_star, r_star = m[0] * m[1] / (m[0] + m[1]), r[0] * r[1] / (r[0] + r[1])
    v_n, v_t = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    e_star = e_mod / (2 * (1 - nu ** 2))
    g_star = e_mod / (4 * (2 - nu) * (1 + nu))
    dt = hertz_theory(m_star, r_star, e_star, v_n)[0] / 100
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=1.0)
    sim = impact(law, r, np.array([rho, rho2]), v_n, dt, v_t=v_t, friction=CoulombFriction(mu))["sim"]
    got = [sim.v[0, 0], sim.v[1, 0], sim.w[0, 1], sim.w[1, 1]]
    *ref, (nx, nz) = oblique_pair_impact(m, r, e_star, g_star, mu, v_n, v_t, dt)
    assert got == pytest.approx(ref, rel=0.01)
    if angle == 45.0:
        u_n, u_t = v_t * nx + v_n * nz, v_t * nz - v_n * nx
        j_n, j_t = -2 * m_star * u_n, -2 * mu * m_star * u_n * math.copysign(1, u_t)
        jx = j_n * nx + j_t * nz
        want = [0.5 * v_t + jx / m[0], -0.5 * v_t - jx / m[1], j_t / (0.4 * m[0] * r[0]), j_t / (0.4 * m[1] * r[1])]
        assert got == pytest.approx(want, rel=0.01)


@pytest.mark.parametrize("hooke", [False, True])
@pytest.mark.parametrize("kt_ratio", [2.0 / 7.0, 8.0 / 7.0])
def test_linear_impact_that_sticks_turns_the_contact_point(kt_ratio, hooke):
    """Linear law, mu = 10, e = 1, a sphere on a plane: the contact point's tangential velocity swings
    at sqrt(k_t/m_t), m_t = 2/7 m, for the normal contact time pi sqrt(m/K), so it leaves at
    v_c2 = v_t cos(pi sqrt(7/2 k_t/K)) (Di Maio & Di Renzo 2004); the tangential impulse 2/7 m
    (v_t - v_c2) gives v_x2 and w_2. For k_t/K = m^2 2/7 the spring is back at zero when F_n is
    (no slip at the end): with the default 2/7, v_c2 = -v_t; with 8/7, +v_t. The same for granular
    Hooke with k_t given."""
    k, r, rho, v_n, v_t, n = 1e10, 0.010, 2800.0, 1.0, 0.5, 50
    m = mass(r, rho)
    law = LinearSpringDashpot(k, 1.0, tangential_stiffness_ratio=kt_ratio)
    if hooke:
        law = GranularHooke(k_n=k, k_t=kt_ratio * k, gamma_n=0.0, gamma_t=0.0)
    sim = impact(law, [r], rho, v_n, math.pi * math.sqrt(m / k) / n, wall=True, v_t=v_t,
                 friction=CoulombFriction(10.0))["sim"]
    v_c2 = v_t * math.cos(math.pi * math.sqrt(3.5 * kt_ratio))
    j = 2.0 / 7.0 * m * (v_t - v_c2)
    # 1 % of the incident tangential speed (and spin scale v_t/r): the 8/7 case expects w_2 = 0
    assert sim.v[0, 0] == pytest.approx(v_t - j / m, abs=0.01 * v_t)
    assert sim.w[0, 1] == pytest.approx(j * r / (0.4 * m * r * r), abs=0.01 * v_t / r)
