"""Granular Hooke contact law of seed 003 (LIGGGHTS hooke/stiffness): force, packing and critical time.

Force (seed 003 Eq. 5): F = (k_n delta_n - gamma_n v_n) + (k_t delta_t - gamma_t v_t), v the relative
velocity; with delta > 0 the overlap and v_n > 0 the approach speed the normal part is
    f_n = k_n delta + gamma_n v_n,
with the given constants k_n, k_t (N/m) and gamma_n, gamma_t (kg/s), or (damping_per_unit_mass)
gamma in 1/s multiplied by the effective mass m12 = m1 m2/(m1 + m2), the LIGGGHTS hooke/stiffness
convention. The tangential pair (k_t, gamma_t) is used by the history friction only.

Packing (p[0:5] of the pp/pw vector): k_n, k_t, gamma_n, gamma_t, per_mass (1.0 or 0.0). The constants
state a restitution: for the median pair (dem.contact_laws.pairs.median_pair) the oscillator has
g = gamma_n m12^(per_mass)/sqrt(m12 k_n) of the linear law's gamma = g sqrt(m12 K), and its continuous
collision the restitution eta = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = g/2. With damping_calibration
"continuous" gamma_n is packed as given; by default ("discrete") it is scaled by g_d/g, g_d the damping
whose velocity-Verlet collision at the configuration's dt has that eta (the linear law's calibration,
dem/damping_calibration.py), so a collision of the step taken keeps the restitution the constants
promise. gamma_t is packed as given; an overdamped pair (zeta >= 1) or gamma_n = 0 is not rescaled.

Critical time: the contact duration of the damped oscillator m12 x'' + gamma x' + k_n x = 0,
t_c = pi/sqrt(k_n/m12 - (gamma/2 m12)^2) (pi sqrt(m12/k_n) when overdamped), of the lightest pair
and the lightest particle against a wall, whichever is shorter; dt accepted up to MAX_DT_FRACTION.
Kernel law conventions: dem.contact_laws.linear.
"""
from __future__ import annotations

import math

from numba import njit

from dem._jit import FASTMATH
from dem.contact_laws.linear import discrete_linear_damping, linear_restitution
from dem.contact_laws.pairs import lightest_pair_mass, median_pair
from dem.params import DEMConfig, GranularHooke

PARAMS = GranularHooke
FLAG = 1
CRITICAL_KIND = "contact duration"
MAX_DT_FRACTION = 0.2


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def hooke_normal(delta, vn, m12, kn, kt, gn, gt, per_mass):
    """Seed 003 Eq. 5 (normal part): fn = k_n delta + gamma_n vn; gamma_n, gamma_t in kg/s, or
    multiplied by m12 when per_mass != 0 (LIGGGHTS hooke/stiffness convention)."""
    scale = m12 if per_mass != 0.0 else 1.0
    return kn * delta + gn * scale * vn, kt, gt * scale


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def normal_law(delta, vn, m_eff, r_eff, p):
    """The law in the force kernel: hooke_normal with p = (k_n, k_t, gamma_n, gamma_t, per_mass)."""
    return hooke_normal(delta, vn, m_eff, p[0], p[1], p[2], p[3], p[4])


def damping_scale(law: GranularHooke, wall: bool, config: DEMConfig) -> float:
    """g_d/g (module docstring): the factor on gamma_n that gives the velocity-Verlet collision of the
    median pair at config.dt the restitution of the constants' continuous collision; 1 when
    damping_calibration is "continuous", gamma_n = 0 or the pair is overdamped."""
    k, gamma = (law.k_n_wall, law.gamma_n_wall) if wall else (law.k_n, law.gamma_n)
    m12, _ = median_pair(config, wall)
    g = _gamma(law, gamma, m12) / math.sqrt(m12 * k)
    eta = linear_restitution(g)
    if law.damping_calibration == "continuous" or g == 0.0 or eta == 0.0:
        return 1.0
    return discrete_linear_damping(eta, k, wall, config) / g


def pack(law: GranularHooke, wall: bool, config: DEMConfig) -> list:
    """p[0:5] = k_n, k_t, gamma_n (times damping_scale), gamma_t, per_mass of the particle-particle or
    particle-wall pair."""
    sfx = "_wall" if wall else ""
    return [getattr(law, "k_n" + sfx), getattr(law, "k_t" + sfx),
            getattr(law, "gamma_n" + sfx) * damping_scale(law, wall, config),
            getattr(law, "gamma_t" + sfx), 1.0 if law.damping_per_unit_mass else 0.0]


def _damped_duration(k: float, gamma: float, m12: float) -> float:
    """pi/sqrt(k/m12 - (gamma/2 m12)^2), or the undamped pi sqrt(m12/k) when that is not real, s."""
    w2 = k / m12 - (gamma / (2.0 * m12)) ** 2
    return math.pi / math.sqrt(w2) if w2 > 0 else math.pi * math.sqrt(m12 / k)


def _gamma(law: GranularHooke, gamma: float, m12: float) -> float:
    return gamma * m12 if law.damping_per_unit_mass else gamma


def critical_time(law: GranularHooke, config: DEMConfig) -> float:
    """The damped contact duration of the lightest particle pair or particle-wall contact, s."""
    masses = config.masses()
    m_pair, m_wall = lightest_pair_mass(masses), float(masses.min())
    return min(_damped_duration(law.k_n, _gamma(law, law.gamma_n, m_pair), m_pair),
               _damped_duration(law.k_n_wall, _gamma(law, law.gamma_n_wall, m_wall), m_wall))


def contact_time(law: GranularHooke, m_star: float, r_star: float, speed: float, wall: bool = False) -> float:
    """The damped oscillator's contact duration for effective mass m_star (no r_star, no speed), s."""
    k, gamma = (law.k_n_wall, law.gamma_n_wall) if wall else (law.k_n, law.gamma_n)
    return _damped_duration(k, _gamma(law, gamma, m_star), m_star)


def static_overlap(law: GranularHooke, force: float, r_star: float, wall: bool = False) -> float:
    """Overlap under a constant normal load: delta = F/k_n, m."""
    return force / (law.k_n_wall if wall else law.k_n)
