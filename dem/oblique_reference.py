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


def oblique_wall_impact(m, r, e_star, g_star, mu, v_n, v_t, dt, c=0.0, refine=50, w0=0.0):
    """(v_x, w_y, v_z) after the impact of a sphere (mass m, radius r, spin w0 about y) arriving at
    normal speed v_n and tangential speed v_t (along +x) on the plane z = 0.

    Two spheres impact as this sphere with m = m*, r = R* (the same m*, R* in the normal law, and the
    same tangential mass of the contact, 1/(1/m* + R*^2/(2/5 m* R*^2)) = 2/7 m*, as two solid spheres);
    only the lever arms differ, by delta/2 against delta, a relative O(delta/R)."""
    h = dt / refine
    inertia = 0.4 * m * r * r
    z, vz, vx, wy, xi = r + 0.5 * v_n * h, -v_n, v_t, w0, 0.0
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


def _hertz_mindlin(delta, vn, vt, xi, h, m_star, r_star, e_star, g_star, mu, c):
    """(fn, F_t, new xi) of the law in the module docstring; vt, xi: tangential 2-vectors (x, z)."""
    a = math.sqrt(r_star * delta)
    s_n, s_t = 2.0 * e_star * a, 8.0 * g_star * a
    fn = 4.0 / 3.0 * e_star * a * delta + c * math.sqrt(m_star * s_n) * vn
    g_t = c * math.sqrt(m_star * s_t)
    xi = [xi[0] + vt[0] * h, xi[1] + vt[1] * h]
    ft = [-s_t * xi[0] - g_t * vt[0], -s_t * xi[1] - g_t * vt[1]]
    mag = math.hypot(*ft)
    if mag > mu * abs(fn):
        ft = [ft[0] * mu * abs(fn) / mag, ft[1] * mu * abs(fn) / mag]
        xi = [-(ft[0] + g_t * vt[0]) / s_t, -(ft[1] + g_t * vt[1]) / s_t]
    return fn, ft, xi


def _in_plane(xi, n):
    """xi turned into the plane normal to n, its length kept (as the engine turns its spring)."""
    mag = math.hypot(*xi)
    s = xi[0] * n[0] + xi[1] * n[1]
    t = [xi[0] - s * n[0], xi[1] - s * n[1]]
    new = math.hypot(*t)
    return [t[0] * mag / new, t[1] * mag / new] if new > 0.0 else t


def oblique_pair_impact(m, r, e_star, g_star, mu, v_n, v_t, dt, c=0.0, refine=50):
    """Two spheres in the x-z plane (masses m[0], m[1], radii r[0], r[1], no spin), sphere 1 above
    sphere 0, approaching at v_n along z with relative tangential speed v_t (sphere 0 at +v_t/2,
    sphere 1 at -v_t/2 along x). The normal turns as they slide past each other; lever arms
    r_i - delta/2. Returns (v0x, v1x, w0y, w1y, normal at the largest overlap (n_x, n_z))."""
    h = dt / refine
    m_star, r_star = m[0] * m[1] / (m[0] + m[1]), r[0] * r[1] / (r[0] + r[1])
    inertia = [0.4 * m[i] * r[i] ** 2 for i in (0, 1)]
    p = [[0.0, 0.0], [0.0, r[0] + r[1] + 0.5 * v_n * h]]
    v = [[0.5 * v_t, 0.5 * v_n], [-0.5 * v_t, -0.5 * v_n]]
    w = [0.0, 0.0]
    f, tq, xi = [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]
    touched, deepest, n_mid = False, 0.0, (0.0, 1.0)
    for _ in range(int(1e7)):
        for i, sign in ((0, 1.0), (1, -1.0)):
            v[i] = [v[i][k] + 0.5 * h * sign * f[k] / m[i] for k in (0, 1)]
            w[i] += 0.5 * h * tq[i] / inertia[i]
            p[i] = [p[i][k] + h * v[i][k] for k in (0, 1)]
        d = math.hypot(p[1][0] - p[0][0], p[1][1] - p[0][1])
        delta = r[0] + r[1] - d
        if delta <= 0.0:
            if touched:
                return v[0][0], v[1][0], w[0], w[1], n_mid
            f, tq = [0.0, 0.0], [0.0, 0.0]
        else:
            touched = True
            n = [(p[1][0] - p[0][0]) / d, (p[1][1] - p[0][1]) / d]
            if delta > deepest:
                deepest, n_mid = delta, tuple(n)
            arm = [r[0] - 0.5 * delta, r[1] - 0.5 * delta]
            a = arm[0] * w[0] + arm[1] * w[1]
            vc = [v[0][0] - v[1][0] + a * n[1], v[0][1] - v[1][1] - a * n[0]]
            vn = vc[0] * n[0] + vc[1] * n[1]
            vt = [vc[0] - vn * n[0], vc[1] - vn * n[1]]
            fn, ft, xi = _hertz_mindlin(delta, vn, vt, _in_plane(xi, n), h, m_star, r_star, e_star, g_star, mu, c)
            f = [-fn * n[0] + ft[0], -fn * n[1] + ft[1]]           # on sphere 0; sphere 1 gets -f
            torque = n[1] * ft[0] - n[0] * ft[1]                    # (n x F_t)_y
            tq = [arm[0] * torque, arm[1] * torque]
        for i, sign in ((0, 1.0), (1, -1.0)):
            v[i] = [v[i][k] + 0.5 * h * sign * f[k] / m[i] for k in (0, 1)]
            w[i] += 0.5 * h * tq[i] / inertia[i]
    raise RuntimeError("the reference impact did not end")
