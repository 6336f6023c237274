"""Velocity-dependent sliding friction 'friction-dshf' of seed 001 (Eqs. 17-21) as kernel functions."""
import math

from numba import njit

from dem._jit import FASTMATH


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def dshf_mu(vr, mu_stick, mu_glide, mu_limit, v_glide, v_limit, slope_limit):
    """Friction coefficient mu_f(v_r), seed 001:
    Eq. 18 (v_r <= v_glide): mu_stick + (mu_stick - mu_glide)(v_r/v_glide - 2) v_r/v_glide;
    Eq. 19 (v_glide < v_r <= v_limit): mu_glide;
    Eq. 20 (v_r > v_limit): mu_glide (1 + v_ratio)/(1 + mu_ratio v_ratio), with Eq. 21
    mu_ratio = mu_glide/mu_limit, v_ratio = (v_r - v_limit)/slope_limit."""
    if vr <= v_glide:
        s = vr / v_glide
        return mu_stick + (mu_stick - mu_glide) * (s - 2.0) * s
    if vr <= v_limit:
        return mu_glide
    v_ratio = (vr - v_limit) / slope_limit
    return mu_glide * (1.0 + v_ratio) / (1.0 + (mu_glide / mu_limit) * v_ratio)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def dshf_force(vtx, vty, vtz, fn, m_t, dt, mu_stick, mu_glide, mu_limit, v_glide, v_limit, slope_limit):
    """Seed 001 Eq. 17: F_t = -mu_f(|v_t|) |F_n| v_t/|v_t|, capped at m_t |v_t|/dt (the force that
    stops the slip of a contact of tangential effective mass m_t within one step)."""
    vt = math.sqrt(vtx * vtx + vty * vty + vtz * vtz)
    if vt <= 0.0:
        return 0.0, 0.0, 0.0
    mag = dshf_mu(vt, mu_stick, mu_glide, mu_limit, v_glide, v_limit, slope_limit) * abs(fn)
    cap = m_t * vt / dt
    if mag > cap:
        mag = cap
    s = -mag / vt
    return s * vtx, s * vty, s * vtz
