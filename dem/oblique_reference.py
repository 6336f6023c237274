"""Fine-step reference of an oblique sphere-plane impact with the Hertz-Mindlin law and the Coulomb
history spring, written out independently of the engine's kernels.

The law as dem/params.py documents it (HertzMindlin, CoulombFriction): F_n = 4/3 E* sqrt(R*)
delta^(3/2) + c sqrt(m S_n) v_n, tangential spring xi += v_c dt, F_t = -S_t xi - c sqrt(m S_t) v_c,
|F_t| <= mu |F_n| with xi reset to the limit when sliding (Cundall & Strack 1979), S_n =
2 E* sqrt(R* delta), S_t = 8 G* sqrt(R* delta), 1/G* = 2(2 - nu)(1 + nu)/E + 2(2 - nu_w)(1 + nu_w)/E_w
(Mindlin 1949 as Di Renzo & Di Maio 2004 write it), sphere inertia 2/5 m r^2, lever arm r - delta,
contact-point velocity v_c = v_x - (r - delta) w_y. Integrated by velocity Verlet at a step
``refine`` times finer than the engine's, the converged solution of the law against which the
engine at its own step is measured where no closed form exists (the impacts that stick).
"""
from __future__ import annotations

import math


def oblique_wall_impact(m, r, e_star, g_star, mu, v_n, v_t, dt, c=0.0, refine=50):
    """(v_x, w_y, v_z) after the impact of a sphere (mass m, radius r, no spin) arriving at normal
    speed v_n and tangential speed v_t (along +x) on the plane z = 0."""
    h = dt / refine
    inertia = 0.4 * m * r * r
    z, vz, vx, wy, xi = r + 0.5 * v_n * h, -v_n, v_t, 0.0, 0.0
    fz = fx = ty = 0.0
    touched = False
    for _ in range(int(1e7)):
        vz += 0.5 * h * fz / m
        vx += 0.5 * h * fx / m
        wy += 0.5 * h * ty / inertia
        z += h * vz
        delta = r - z
        if delta <= 0.0:
            fz = fx = ty = 0.0
            xi = 0.0
            if touched:
                return vx, wy, vz
        else:
            touched = True
            a = math.sqrt(r * delta)
            s_n, s_t = 2.0 * e_star * a, 8.0 * g_star * a
            fn = 4.0 / 3.0 * e_star * a * delta + c * math.sqrt(m * s_n) * (-vz)
            vc = vx - (r - delta) * wy
            xi += vc * h
            ft = -s_t * xi - c * math.sqrt(m * s_t) * vc
            if abs(ft) > mu * abs(fn):
                ft = math.copysign(mu * abs(fn), ft)
                xi = -(ft + c * math.sqrt(m * s_t) * vc) / s_t
            fz, fx, ty = fn, ft, -(r - delta) * ft
        vz += 0.5 * h * fz / m
        vx += 0.5 * h * fx / m
        wy += 0.5 * h * ty / inertia
    raise RuntimeError("the reference impact did not end")
