"""Pendular liquid-bridge force (Willett et al. 2000) with the Lian et al. (1993) rupture distance."""
import math

from numba import njit

from dem._jit import FASTMATH


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def willett_force(gap, r_mean, gamma_cos, volume):
    """Attractive capillary force (N), Willett et al. 2000 (Langmuir 16:9396, Eq. 15 closed form):
    F = 2 pi R gamma cos(theta) / (1 + 1.05 S sqrt(R/V) + 2.5 S^2 R/V), S = max(gap, 0),
    R = 2 R1 R2/(R1 + R2). At contact (S <= 0) F = 2 pi R gamma cos(theta)."""
    s = gap if gap > 0.0 else 0.0
    q = r_mean / volume
    return 2.0 * math.pi * r_mean * gamma_cos / (1.0 + 1.05 * s * math.sqrt(q) + 2.5 * s * s * q)
