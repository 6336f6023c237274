"""Hertz-Mindlin contact law of seed 002 with Tsuji damping: force, packing and critical time.

Force (seed 002 Table 1): F_n = (4/3) E* sqrt(R*) delta^(3/2) + eta_n delta^(1/4) v_n and
F_t = -(16/3) G_eff sqrt(R_eff delta) delta_t. We use the Mindlin no-slip stiffness in its usual
(LIGGGHTS/Di Renzo and Di Maio 2004) form S_t = 8 G* sqrt(R* delta) with 1/G* = sum 2(2-nu)(1+nu)/E;
the seed's 16/3 G_eff is the same law with G_eff defined differently (the seed does not define it).
1/E* = sum (1-nu^2)/E, 1/R* = 1/R1 + 1/R2, 1/m* = 1/m1 + 1/m2 (dem.params.HertzMindlin).
Damping (Tsuji et al. 1992, Powder Technol. 71:239; LIGGGHTS hertz): gamma_n = c sqrt(m* S_n),
S_n = 2 E* sqrt(R* delta), gamma_t = c sqrt(m* S_t), S_t = 8 G* sqrt(R* delta).

Packing (p[0:5] of the pp/pw vector): E*, G*, c, 0, 0, with the particle-particle or particle-wall
moduli and c from the restitution e: "exact", the c whose continuous dimensionless Hertz-Tsuji
collision has restitution e (exact_damping_coefficient); by default ("discrete"), the c whose
velocity-Verlet collision at the configuration's dt has the mean restitution e over entry phases
(dem/damping_calibration.py, exponent 3/2, g = c sqrt(3/2)), for the median pair
(dem.contact_laws.pairs.median_pair) at the reference impact speed (discrete_damping_coefficient);
or LIGGGHTS' c = -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) ("liggghts"). The step in contact-time
units grows as v^(1/5), so the discrete calibration is exact at the reference speed only: with 18
steps per contact there (e = 0.3) impacts 10 times slower have a mean restitution 0.8 % high, 10
times faster 1.5 % low; below 0.5 % for e >= 0.5 (docs/verification.md, dem.chung_ooi_hertz_speed_range).

Critical time: the Rayleigh time T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766) of the smallest
particle (Li et al. 2005, the usual choice for Hertzian DEM); dt accepted up to MAX_DT_FRACTION of it.
The duration of a binary collision is Johnson's (1985, Sec. 11.4) 2.87 (m*^2/(R* E*^2 v))^(1/5).
Kernel law conventions: dem.contact_laws.linear.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numba import njit

from dem._jit import FASTMATH
from dem.contact_laws.pairs import median_pair
from dem.damping_calibration import HERTZ, calibrated_damping_factor, hertz_step
from dem.params import DEMConfig, HertzMindlin

PARAMS = HertzMindlin
FLAG = 2
CRITICAL_KIND = "Rayleigh time"
MAX_DT_FRACTION = 0.3


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def hertz_normal(delta, vn, m_star, r_star, e_star, g_star, c):
    """Returns (fn, k_t, gamma_t): fn = (4/3) E* sqrt(R* delta) delta + c sqrt(m* S_n) vn,
    S_n = 2 E* sqrt(R* delta); k_t = S_t = 8 G* sqrt(R* delta); gamma_t = c sqrt(m* S_t)."""
    a = math.sqrt(r_star * delta)          # contact radius
    s_n = 2.0 * e_star * a
    s_t = 8.0 * g_star * a
    fn = (4.0 / 3.0) * e_star * a * delta + c * math.sqrt(m_star * s_n) * vn
    return fn, s_t, c * math.sqrt(m_star * s_t)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def normal_law(delta, vn, m_eff, r_eff, p):
    """The law in the force kernel: hertz_normal with p = (E*, G*, c, -, -)."""
    return hertz_normal(delta, vn, m_eff, r_eff, p[0], p[1], p[2])


def liggghts_damping_coefficient(e: float) -> float:
    """LIGGGHTS hertz: c = -2 sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2)."""
    if e >= 1.0:
        return 0.0
    ln = math.log(e)
    return -2.0 * math.sqrt(5.0 / 6.0) * ln / math.sqrt(ln ** 2 + math.pi ** 2)


@njit(cache=True)
def _dimensionless_restitution(alpha):
    """Restitution of u'' = -u^(3/2) - alpha u^(1/4) u', u(0) = 0, u'(0) = 1 (RK4).

    This is the Hertz-Tsuji collision in units delta0, T chosen so that the impact speed is 1;
    the damping of gamma_n = c sqrt(m* S_n) enters as alpha = c sqrt(3/2). The result does not
    depend on impact speed, masses or moduli."""
    h = 2e-4
    u, p = 0.0, 1.0
    t = 0.0
    while t < 50.0:
        k1u = p
        k1p = -max(u, 0.0) ** 1.5 - alpha * max(u, 0.0) ** 0.25 * p
        u2, p2 = u + 0.5 * h * k1u, p + 0.5 * h * k1p
        k2u = p2
        k2p = -max(u2, 0.0) ** 1.5 - alpha * max(u2, 0.0) ** 0.25 * p2
        u3, p3 = u + 0.5 * h * k2u, p + 0.5 * h * k2p
        k3u = p3
        k3p = -max(u3, 0.0) ** 1.5 - alpha * max(u3, 0.0) ** 0.25 * p3
        u4, p4 = u + h * k3u, p + h * k3p
        k4u = p4
        k4p = -max(u4, 0.0) ** 1.5 - alpha * max(u4, 0.0) ** 0.25 * p4
        un = u + h * (k1u + 2 * k2u + 2 * k3u + k4u) / 6.0
        pn = p + h * (k1p + 2 * k2p + 2 * k3p + k4p) / 6.0
        t += h
        if un <= 0.0 and t > h:
            # linear interpolation of the exit speed at u = 0
            s = u / (u - un)
            return -(p + s * (pn - p))
        u, p = un, pn
    return 0.0


@lru_cache(maxsize=64)
def exact_damping_coefficient(e: float) -> float:
    """c such that a Hertz-Tsuji collision has restitution e exactly (bisection on the
    dimensionless collision of _dimensionless_restitution; tolerance 1e-7 in e)."""
    if e >= 1.0:
        return 0.0
    lo, hi = 0.0, 10.0
    while _dimensionless_restitution(hi * math.sqrt(1.5)) > e:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _dimensionless_restitution(mid * math.sqrt(1.5)) > e:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-9:
            break
    return 0.5 * (lo + hi)


def hertz_contact_time(m_star: float, r_star: float, e_star: float, v: float) -> float:
    """Undamped Hertz contact duration 2.87 (m*^2/(R* E*^2 v))^(1/5) (Johnson 1985, Sec. 11.4).

    The constant is 2 (5/4)^(2/5) (3/4)^(2/5) (2/5) B(2/5, 1/2) = 2.8686 for F = (4/3) E* sqrt(R*) d^1.5."""
    const = 2.0 * 1.25 ** 0.4 * 0.75 ** 0.4 * 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)
    return const * (m_star ** 2 / (r_star * e_star ** 2 * v)) ** 0.2


def rayleigh_time(radius: float, density: float, youngs: float, poisson: float) -> float:
    """Rayleigh time T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766), G = E/(2(1+nu)) (Li et al. 2005)."""
    g = youngs / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(density / g) / (0.1631 * poisson + 0.8766)


def reference_speed(law: HertzMindlin, config: DEMConfig) -> float:
    """The impact speed the discrete damping is calibrated at: law.impact_speed, or sqrt(2 |g| d) of
    the median diameter d (a fall through one diameter), m/s. Without gravity it must be given."""
    if law.impact_speed is not None:
        return law.impact_speed
    g = math.sqrt(sum(c * c for c in config.gravity))
    if g == 0.0:
        raise ValueError("HertzMindlin.impact_speed must be given (m/s) for damping_calibration 'discrete' "
                         "without gravity")
    return math.sqrt(4.0 * g * float(np.median(config.radii)))


def discrete_damping_coefficient(e: float, e_star: float, wall: bool, config: DEMConfig, speed: float) -> float:
    """The c whose velocity-Verlet Hertz-Tsuji collision (m* x'' = -k x^(3/2) - c sqrt(m* S_n) x',
    k = 4/3 E* sqrt(R*)) of the median pair at config.dt and impact speed ``speed`` has mean restitution
    e: g = c sqrt(3/2) of dem/damping_calibration.py at h = dt (k^2 v/m*^2)^(1/5)."""
    m_star, r_star = median_pair(config, wall)
    k = 4.0 / 3.0 * e_star * math.sqrt(r_star)
    root = math.sqrt(1.5)
    h = hertz_step(config.dt, k, m_star, speed)
    return calibrated_damping_factor(e, h, exact_damping_coefficient(e) * root, HERTZ) / root


def damping_coefficient(law: HertzMindlin, wall: bool, config: DEMConfig) -> float:
    """c of gamma_n = c sqrt(m* S_n) by law.damping_calibration (module docstring)."""
    e = law.restitution_wall if wall else law.restitution
    if law.damping_calibration == "liggghts":
        return liggghts_damping_coefficient(e)
    if law.damping_calibration == "exact" or e >= 1.0:
        return exact_damping_coefficient(e)
    e_star, _ = law.effective_moduli(wall)
    return discrete_damping_coefficient(e, e_star, wall, config, reference_speed(law, config))


def pack(law: HertzMindlin, wall: bool, config: DEMConfig) -> list:
    """p[0:5] = E*, G*, c, 0, 0 of the particle-particle (wall False) or particle-wall pair."""
    e_star, g_star = law.effective_moduli(wall)
    return [e_star, g_star, damping_coefficient(law, wall, config), 0.0, 0.0]


def critical_time(law: HertzMindlin, config: DEMConfig) -> float:
    """The Rayleigh time of the smallest particle (its own density), s."""
    i = int(np.argmin(config.radii))
    return rayleigh_time(float(config.radii[i]), float(config.density[i]), law.youngs_modulus, law.poisson)


def contact_time(law: HertzMindlin, m_star: float, r_star: float, speed: float, wall: bool = False) -> float:
    """The undamped Hertz duration (hertz_contact_time) at approach speed `speed`, s."""
    e_star, _ = law.effective_moduli(wall)
    return hertz_contact_time(m_star, r_star, e_star, speed)


def static_overlap(law: HertzMindlin, force: float, r_star: float, wall: bool = False) -> float:
    """Overlap under a constant normal load: F = (4/3) E* sqrt(R*) delta^(3/2) solved for delta, m."""
    e_star, _ = law.effective_moduli(wall)
    return (force / (4.0 / 3.0 * e_star * math.sqrt(r_star))) ** (2.0 / 3.0)
