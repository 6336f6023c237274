"""Gas forces and torques on particles besides drag, each an effect, built only when enabled.

Per particle (3D, SI): slip s = u_g - v (gas velocity (u_x, 0, u_z) at the particle), gas
vorticity curl u = (0, w_y, 0), relative spin Omega = 1/2 curl u - omega_p, d = 2 r, V = pi d^3/6.

- pressure gradient (model A, seed 000 Eq. 1):  F = -V grad p      (grad p of the located cell)
- buoyancy (model B, Zhou et al. 2010):          F = -rho_g V g,   g = (0, 0, -g)
- Saffman lift (lift-saffman, seed 000; Saffman 1965):
      F = 1.61 d^2 (mu rho_g)^1/2 |curl u|^-1/2 (s x curl u)
- Magnus (magnus, seed 000; Rubinow & Keller 1961):  F = pi/8 d^3 rho_g Omega x s
- rotational drag (rotational-drag, seed 001 Eqs. 6-8):
      T = rho_g/2 (d/2)^5 C_w |Omega| Omega,  C_w = 6.45/sqrt(Re_w) + 32.1/Re_w,
      Re_w = rho_g |Omega| d^2/(4 mu).
  Seed 001 Eq. 6 prints d omega/dt = 15/(16 pi rho_p) C_w (Omega); that is not dimensionally a
  rate (C_w is dimensionless). With I = m d^2/10 the torque above gives d omega/dt =
  15 rho_g/(16 pi rho_p) C_w |Omega| Omega, the seed's form with the rho_g and |Omega| restored
  (the Fluent/Dennis et al. 1980 form). C_w |Omega| is evaluated as
  6.45 sqrt(4 mu |Omega|/(rho_g d^2)) + 32.1 * 4 mu/(rho_g d^2), finite at Omega = 0.

``build_force_kernel(flags)`` returns a numba kernel that calls, for each enabled effect, its
numba function, and for each disabled one ``_zero_force`` / ``_zero_torque``: a disabled effect's
function is neither referenced by the kernel nor compiled (numba compiles a dispatcher only when
it is called; tests/coupling/test_interphase_forces.py checks ``.signatures``).
"""
from __future__ import annotations

import math

from numba import njit, prange

from coupling.params import InterphaseFlags


@njit
def pressure_gradient_force(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g):
    """F = -V grad p."""
    return -vol * gpx, 0.0, -vol * gpz


@njit
def buoyancy_force(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g):
    """F = -rho_g V g = (0, 0, rho_g V g)."""
    return 0.0, 0.0, rho_g * vol * g


@njit
def saffman_force(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g):
    """F = 1.61 d^2 sqrt(mu rho_g) |w|^-1/2 (s x w), w = (0, wy, 0): s x w = (-s_z wy, 0, s_x wy)."""
    aw = abs(wy)
    if aw == 0.0:
        return 0.0, 0.0, 0.0
    c = 1.61 * d * d * math.sqrt(mu_g * rho_g) / math.sqrt(aw)
    return -c * sz * wy, 0.0, c * sx * wy


@njit
def magnus_force(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g):
    """F = pi/8 d^3 rho_g Omega x s, Omega = 1/2 curl u - omega_p."""
    c = math.pi / 8.0 * d ** 3 * rho_g
    qx, qy, qz = -ox, 0.5 * wy - oy, -oz
    return c * (qy * sz - qz * sy), c * (qz * sx - qx * sz), c * (qx * sy - qy * sx)


@njit
def rotational_drag_torque(d, wy, ox, oy, oz, rho_g, mu_g):
    """T = rho_g/2 (d/2)^5 C_w |Omega| Omega (seed 001 Eqs. 6-8, dimensions restored)."""
    qx, qy, qz = -ox, 0.5 * wy - oy, -oz
    q = math.sqrt(qx * qx + qy * qy + qz * qz)
    nu4 = 4.0 * mu_g / (rho_g * d * d)
    cw_q = 6.45 * math.sqrt(nu4 * q) + 32.1 * nu4
    c = 0.5 * rho_g * (0.5 * d) ** 5 * cw_q
    return c * qx, c * qy, c * qz


@njit
def _zero_force(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g):
    """A disabled force: inlined to nothing."""
    return 0.0, 0.0, 0.0


@njit
def _zero_torque(d, wy, ox, oy, oz, rho_g, mu_g):
    """A disabled torque: inlined to nothing."""
    return 0.0, 0.0, 0.0


def selected_functions(flags: InterphaseFlags):
    """The numba functions the kernel of ``flags`` calls, by role."""
    return {
        "pressure_gradient": pressure_gradient_force if flags.pressure_gradient else _zero_force,
        "buoyancy": buoyancy_force if flags.buoyancy else _zero_force,
        "saffman": saffman_force if flags.saffman else _zero_force,
        "magnus": magnus_force if flags.magnus else _zero_force,
        "rotational_drag": rotational_drag_torque if flags.rotational_drag else _zero_torque,
    }


def build_force_kernel(flags: InterphaseFlags):
    """A numba kernel ``kernel(cells, u_p, vort_p, gradp_cell, v, w, radius, rho_g, mu_g, g, F, T)``
    that writes the enabled forces F (n, 3) and torques T (n, 3); u_p (n, 2) gas velocity and
    vort_p (n,) gas vorticity (y) at the particles, gradp_cell (nc, 2) grad p per cell."""
    fn = selected_functions(flags)
    f_pg, f_b, f_s, f_m, t_r = (fn["pressure_gradient"], fn["buoyancy"], fn["saffman"], fn["magnus"],
                                fn["rotational_drag"])

    @njit(parallel=True)
    def kernel(cells, u_p, vort_p, gradp_cell, v, w, radius, rho_g, mu_g, g, F, T):
        for p in prange(cells.shape[0]):
            c = cells[p]
            for k in range(3):
                F[p, k] = 0.0
                T[p, k] = 0.0
            if c < 0:
                continue
            d = 2.0 * radius[p]
            vol = math.pi / 6.0 * d ** 3
            sx = u_p[p, 0] - v[p, 0]
            sy = -v[p, 1]
            sz = u_p[p, 1] - v[p, 2]
            wy = vort_p[p]
            ox, oy, oz = w[p, 0], w[p, 1], w[p, 2]
            gpx, gpz = gradp_cell[c, 0], gradp_cell[c, 1]
            a = f_pg(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g)
            b = f_b(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g)
            s = f_s(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g)
            m = f_m(d, vol, sx, sy, sz, wy, ox, oy, oz, gpx, gpz, rho_g, mu_g, g)
            t = t_r(d, wy, ox, oy, oz, rho_g, mu_g)
            for k in range(3):
                F[p, k] = a[k] + b[k] + s[k] + m[k]
                T[p, k] = t[k]

    kernel.selected = fn
    return kernel


def needs_vorticity(flags: InterphaseFlags) -> bool:
    """Whether any enabled effect reads the gas vorticity (so the loop can skip computing it)."""
    return flags.saffman or flags.magnus or flags.rotational_drag
