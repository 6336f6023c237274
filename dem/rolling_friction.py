"""Constant directional torque rolling resistance (Ai et al. 2011, Powder Technol. 206:269, model A;
LIGGGHTS 'rolling_friction cdt') with the coefficient mu_r of seed 002."""
import math

from numba import njit

from dem._jit import FASTMATH


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def rolling_torque(wx, wy, wz, fn, r_eff, inertia_eff, mu_r, dt):
    """M_r = -mu_r R* |F_n| w_rel/|w_rel| on particle i (w_rel = w_i - w_j), capped at
    inertia_eff |w_rel|/dt so that it can stop, but never reverse, the relative rolling in a step."""
    wm = math.sqrt(wx * wx + wy * wy + wz * wz)
    if wm <= 0.0:
        return 0.0, 0.0, 0.0
    mag = mu_r * r_eff * abs(fn)
    cap = inertia_eff * wm / dt
    if mag > cap:
        mag = cap
    s = -mag / wm
    return s * wx, s * wy, s * wz
