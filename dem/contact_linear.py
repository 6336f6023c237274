"""Linear normal laws as kernel functions: seed 001 spring-dashpot and seed 003 granular Hooke.

Convention in all contact functions: delta > 0 is the overlap (m), vn > 0 the approach speed (m/s)
along the normal n pointing from particle i to its partner; the returned fn > 0 is repulsive (N).
Each returns (fn, k_t, gamma_t): the normal force and the tangential spring (N/m) and dashpot (kg/s)
used by the history-spring friction.
"""
import math

from numba import njit

from dem._jit import FASTMATH


def linear_damping_factor(eta: float) -> float:
    """Seed 001 Eqs. 13, 14, 16 combined: gamma = -2 m12 ln(eta)/(f_loss sqrt(m12/K))
    = g sqrt(m12 K) with g = -2 ln(eta)/sqrt(pi^2 + ln^2 eta) (returned, dimensionless)."""
    ln = math.log(eta)
    return -2.0 * ln / math.sqrt(math.pi ** 2 + ln ** 2)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def linear_normal(delta, vn, m12, k, g, kt_ratio, gt_ratio):
    """Seed 001 Eq. 11: fn = K delta + gamma vn with gamma = g sqrt(m12 K) (Eqs. 13-16,
    g from linear_damping_factor). Tangential: k_t = kt_ratio K, gamma_t = gt_ratio gamma."""
    gamma = g * math.sqrt(m12 * k)
    return k * delta + gamma * vn, kt_ratio * k, gt_ratio * gamma


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def hooke_normal(delta, vn, m12, kn, kt, gn, gt, per_mass):
    """Seed 003 Eq. 5 (normal part): fn = k_n delta + gamma_n vn; gamma_n, gamma_t in kg/s, or
    multiplied by m12 when per_mass != 0 (LIGGGHTS hooke/stiffness convention)."""
    scale = m12 if per_mass != 0.0 else 1.0
    return kn * delta + gn * scale * vn, kt, gt * scale
