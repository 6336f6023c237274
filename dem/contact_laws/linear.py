"""Linear spring-dashpot contact law of seed 001 (Fluent DEM): force, packing and critical time.

Force (seed 001 Eqs. 11-16), delta > 0 the overlap, v_n > 0 the approach speed:
    F = K delta + gamma v_n (Eq. 11), gamma = -2 m12 ln(eta)/t_coll (Eq. 13),
    t_coll = f_loss sqrt(m12/K) (Eq. 14), m12 = m1 m2/(m1 + m2) (Eq. 15), f_loss = sqrt(pi^2 + ln^2 eta) (Eq. 16);
so gamma = g sqrt(m12 K) with g = -2 ln(eta)/sqrt(pi^2 + ln^2 eta), and a binary collision has
restitution eta and lasts t_coll. The tangential spring of the history friction (seed 001 gives none):
k_t = kt_ratio K, gamma_t = gt_ratio gamma.

Packing (p[0:5] of the pp/pw vector): K, g, kt_ratio, gt_ratio, 0. The g is Eq. 16's
(damping_calibration "continuous") or, by default ("discrete"), the g whose velocity-Verlet collision
at the configuration's dt has restitution eta (dem/damping_calibration.py), for a pair of two particles
of the median mass (wall: one such particle against the wall of infinite mass, m12 = m).

Critical time: the contact duration t_coll (Eq. 14) of the lightest pair and of the lightest particle
against a wall, whichever is shorter; dt is accepted up to MAX_DT_FRACTION of it.

Convention of all kernel law functions: delta > 0 the overlap (m), vn > 0 the approach speed (m/s)
along the normal n from particle i to its partner; the returned fn > 0 is repulsive (N); each returns
(fn, k_t, gamma_t): the normal force and the tangential spring (N/m) and dashpot (kg/s) used by the
history-spring friction.
"""
from __future__ import annotations

import math

from numba import njit

from dem._jit import FASTMATH
from dem.contact_laws.pairs import lightest_pair_mass, median_pair
from dem.damping_calibration import calibrated_damping_factor, linear_step
from dem.params import DEMConfig, LinearSpringDashpot

PARAMS = LinearSpringDashpot
FLAG = 0
CRITICAL_KIND = "contact duration"
MAX_DT_FRACTION = 0.2


def linear_damping_factor(eta: float) -> float:
    """Seed 001 Eqs. 13, 14, 16 combined: gamma = -2 m12 ln(eta)/(f_loss sqrt(m12/K))
    = g sqrt(m12 K) with g = -2 ln(eta)/sqrt(pi^2 + ln^2 eta) (returned, dimensionless)."""
    ln = math.log(eta)
    return -2.0 * ln / math.sqrt(math.pi ** 2 + ln ** 2)


def linear_restitution(g: float) -> float:
    """The restitution of the continuous collision of damping g (the inverse of linear_damping_factor):
    eta = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = g/2; 0 when overdamped (zeta >= 1)."""
    zeta = 0.5 * g
    return math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta ** 2)) if zeta < 1.0 else 0.0


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def linear_normal(delta, vn, m12, k, g, kt_ratio, gt_ratio):
    """Seed 001 Eq. 11: fn = K delta + gamma vn with gamma = g sqrt(m12 K) (Eqs. 13-16,
    g from linear_damping_factor). Tangential: k_t = kt_ratio K, gamma_t = gt_ratio gamma."""
    gamma = g * math.sqrt(m12 * k)
    return k * delta + gamma * vn, kt_ratio * k, gt_ratio * gamma


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def normal_law(delta, vn, m_eff, r_eff, p):
    """The law in the force kernel: linear_normal with p = (K, g, kt_ratio, gt_ratio, -)."""
    return linear_normal(delta, vn, m_eff, p[0], p[1], p[2], p[3])


def discrete_linear_damping(eta: float, k: float, wall: bool, config: DEMConfig) -> float:
    """The g whose velocity-Verlet collision at config.dt has restitution eta (mean over entry phases,
    dem/damping_calibration.py), for the median pair (m12 = m/2 of the median mass m; wall: m12 = m)."""
    m12, _ = median_pair(config, wall)
    return calibrated_damping_factor(eta, linear_step(config.dt, k, m12), linear_damping_factor(eta))


def linear_damping(law: LinearSpringDashpot, wall: bool, config: DEMConfig) -> float:
    """g of gamma = g sqrt(m12 K): seed 001 Eq. 16, or (damping_calibration "discrete") the g of
    discrete_linear_damping."""
    k, eta = (law.stiffness_wall, law.restitution_wall) if wall else (law.stiffness, law.restitution)
    if law.damping_calibration == "continuous":
        return linear_damping_factor(eta)
    return discrete_linear_damping(eta, k, wall, config)


def pack(law: LinearSpringDashpot, wall: bool, config: DEMConfig) -> list:
    """p[0:5] = K, g, kt_ratio, gt_ratio, 0 of the particle-particle (wall False) or particle-wall pair."""
    k = law.stiffness_wall if wall else law.stiffness
    g = linear_damping(law, wall, config)
    return [k, g, law.tangential_stiffness_ratio, law.tangential_damping_ratio, 0.0]


def critical_time(law: LinearSpringDashpot, config: DEMConfig) -> float:
    """Seed 001 Eq. 14's t_coll of the lightest particle pair or particle-wall contact, s."""
    masses = config.masses()
    m_pair, m_wall = lightest_pair_mass(masses), float(masses.min())
    return min(law.collision_time(m_pair), law.collision_time(m_wall, wall=True))


def contact_time(law: LinearSpringDashpot, m_star: float, r_star: float, speed: float, wall: bool = False) -> float:
    """Seed 001 Eq. 14: t_coll = f_loss sqrt(m*/K), independent of r_star and of the speed, s."""
    return law.collision_time(m_star, wall=wall)


def static_overlap(law: LinearSpringDashpot, force: float, r_star: float, wall: bool = False) -> float:
    """Overlap under a constant normal load: delta = F/K, m."""
    return force / (law.stiffness_wall if wall else law.stiffness)
