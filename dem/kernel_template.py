"""Template of the specialised particle force kernel.

Never imported with its default flags by the engine: ``dem.kernel_factory`` copies this source with
the flag block below replaced by one configuration's literal constants, writes it into the kernel
cache directory and imports it. Numba bakes module-level constants into the compiled code and prunes
the branches they switch off before type inference, so a disabled effect (rotation, rolling, cohesion,
a friction variant, another contact law) is never typed or compiled into that kernel: it costs nothing.

Parameter vectors pp (particle-particle) and pw (particle-wall), float64[16]:
  law   0..4  linear: K, g, kt_ratio, gt_ratio | hooke: kn, kt, gn, gt, per_mass | hertz: E*, G*, c
  fric  5..10 coulomb: mu | dshf: mu_stick, mu_glide, mu_limit, v_glide, v_limit, slope_limit
  roll  11    mu_r
  coh   12..14 gamma cos(theta), bridge volume, rupture distance
"""
import math

import numpy as np
from numba import njit, prange

from dem._jit import FASTMATH, dual
from dem.cohesion_liquid_bridge import willett_force
from dem.contact_hertz import hertz_normal
from dem.contact_linear import hooke_normal, linear_normal
from dem.friction_coulomb import coulomb_history
from dem.friction_dshf import dshf_force
from dem.geometry import closest_point_triangle
from dem.rolling_friction import rolling_torque

# --- flags (replaced by dem.kernel_factory) ---
LAW = 0            # 0 linear spring-dashpot, 1 granular Hooke, 2 Hertz-Mindlin
FRICTION = 1       # 0 none, 1 Coulomb history spring, 2 friction-dshf
ROLLING = False
COHESION = False
ROTATION = True
# --- end flags ---

@njit(cache=True, fastmath=FASTMATH)
def normal_law(delta, vn, m_eff, r_eff, p):
    """(fn, k_t, gamma_t) of the selected law (see dem.contact_linear, dem.contact_hertz)."""
    if LAW == 0:
        return linear_normal(delta, vn, m_eff, p[0], p[1], p[2], p[3])
    elif LAW == 1:
        return hooke_normal(delta, vn, m_eff, p[0], p[1], p[2], p[3], p[4])
    else:
        return hertz_normal(delta, vn, m_eff, r_eff, p[0], p[1], p[2])


@njit(cache=True, fastmath=FASTMATH)
def respond(h, i, k, nx, ny, nz, delta, vx, vy, vz, m_eff, r_eff, p, dt):
    """Force on particle i of one contact: -fn n + F_t. n points from i into its partner,
    (vx, vy, vz) is the velocity of i's contact point relative to the partner's.
    Returns (Fx, Fy, Fz, fn, ftx, fty, ftz)."""
    vn = vx * nx + vy * ny + vz * nz
    fn, kt, gt = normal_law(delta, vn, m_eff, r_eff, p)
    ftx, fty, ftz = 0.0, 0.0, 0.0
    if FRICTION == 1:
        ftx, fty, ftz = coulomb_history(h, i, k, nx, ny, nz, vx - vn * nx, vy - vn * ny, vz - vn * nz,
                                        dt, kt, gt, p[5], fn)
    elif FRICTION == 2:
        m_t = (2.0 / 7.0) * m_eff if ROTATION else m_eff
        ftx, fty, ftz = dshf_force(vx - vn * nx, vy - vn * ny, vz - vn * nz, fn, m_t, dt,
                                   p[5], p[6], p[7], p[8], p[9], p[10])
    return -fn * nx + ftx, -fn * ny + fty, -fn * nz + ftz, fn, ftx, fty, ftz


@dual(fastmath=FASTMATH)
def forces(x, v, w, rad, mass, inertia, nbr, nn, hist, bridge, planes, phist,
           tris, tnorm, wnbr, wnn, whist, pp, pw, gx, gy, gz, dt, f, tq):
    """Total force f (N) and torque tq (N m) on every particle: gravity, particle-particle contacts
    (full neighbour list: each particle sums its own contacts, no scatter, no race), plane walls and
    triangle walls (closest-feature rule, see dem.walls). History arrays are per particle and slot."""
    n = x.shape[0]
    for i in prange(n):
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        ri = rad[i]
        mi = mass[i]
        fx, fy, fz = mi * gx, mi * gy, mi * gz
        tx, ty, tz = 0.0, 0.0, 0.0
        # ---------------------------------------------------------------- particle-particle
        for k in range(nn[i]):
            j = nbr[i, k]
            dx = x[j, 0] - xi0
            dy = x[j, 1] - xi1
            dz = x[j, 2] - xi2
            d2 = dx * dx + dy * dy + dz * dz
            rs = ri + rad[j]
            if d2 >= rs * rs:
                if COHESION:
                    if bridge[i, k] != 0:
                        d = math.sqrt(d2)
                        gap = d - rs
                        if gap < pp[14]:
                            fc = willett_force(gap, 2.0 * ri * rad[j] / rs, pp[12], pp[13])
                            fx += fc * dx / d
                            fy += fc * dy / d
                            fz += fc * dz / d
                        else:
                            bridge[i, k] = 0
                if FRICTION == 1:
                    hist[i, k, 0] = 0.0
                    hist[i, k, 1] = 0.0
                    hist[i, k, 2] = 0.0
                continue
            d = math.sqrt(d2)
            inv = 1.0 / d
            nx, ny, nz = dx * inv, dy * inv, dz * inv
            delta = rs - d
            rj = rad[j]
            mj = mass[j]
            m_eff = mi * mj / (mi + mj)
            r_eff = ri * rj / rs
            vx = v[i, 0] - v[j, 0]
            vy = v[i, 1] - v[j, 1]
            vz = v[i, 2] - v[j, 2]
            li = ri - 0.5 * delta
            if ROTATION:
                lj = rj - 0.5 * delta
                # w_i x (li n) + w_j x (lj n)
                ax = li * w[i, 0] + lj * w[j, 0]
                ay = li * w[i, 1] + lj * w[j, 1]
                az = li * w[i, 2] + lj * w[j, 2]
                vx += ay * nz - az * ny
                vy += az * nx - ax * nz
                vz += ax * ny - ay * nx
            Fx, Fy, Fz, fn, ftx, fty, ftz = respond(hist, i, k, nx, ny, nz, delta, vx, vy, vz,
                                                   m_eff, r_eff, pp, dt)
            fx += Fx
            fy += Fy
            fz += Fz
            if ROTATION and FRICTION != 0:
                tx += li * (ny * ftz - nz * fty)
                ty += li * (nz * ftx - nx * ftz)
                tz += li * (nx * fty - ny * ftx)
            if ROLLING:
                ie = inertia[i] * inertia[j] / (inertia[i] + inertia[j])
                mx, my, mz = rolling_torque(w[i, 0] - w[j, 0], w[i, 1] - w[j, 1], w[i, 2] - w[j, 2],
                                            fn, r_eff, ie, pp[11], dt)
                tx += mx
                ty += my
                tz += mz
            if COHESION:
                bridge[i, k] = 1
                fc = willett_force(0.0, 2.0 * ri * rj / rs, pp[12], pp[13])
                fx += fc * nx
                fy += fc * ny
                fz += fc * nz
        # ---------------------------------------------------------------- plane walls
        for p in range(planes.shape[0]):
            dist = (xi0 - planes[p, 0]) * planes[p, 3] + (xi1 - planes[p, 1]) * planes[p, 4] \
                + (xi2 - planes[p, 2]) * planes[p, 5]
            if dist >= ri:
                if FRICTION == 1:
                    phist[i, p, 0] = 0.0
                    phist[i, p, 1] = 0.0
                    phist[i, p, 2] = 0.0
                continue
            nx, ny, nz = -planes[p, 3], -planes[p, 4], -planes[p, 5]
            delta = ri - dist
            fxw, fyw, fzw, txw, tyw, tzw = wall_contact(phist, i, p, nx, ny, nz, delta, v, w, i, ri, mi,
                                                        inertia[i], pw, dt)
            fx += fxw
            fy += fyw
            fz += fzw
            tx += txw
            ty += tyw
            tz += tzw
        # ---------------------------------------------------------------- triangle walls
        if wnn[i] > 0:
            fxw, fyw, fzw, txw, tyw, tzw = triangle_contacts(i, xi0, xi1, xi2, ri, mi, inertia[i], v, w,
                                                             tris, tnorm, wnbr, wnn, whist, pw, dt)
            fx += fxw
            fy += fyw
            fz += fzw
            tx += txw
            ty += tyw
            tz += tzw
        f[i, 0] = fx
        f[i, 1] = fy
        f[i, 2] = fz
        if ROTATION:
            tq[i, 0] = tx
            tq[i, 1] = ty
            tq[i, 2] = tz


@njit(cache=True, fastmath=FASTMATH)
def wall_contact(h, hi, hk, nx, ny, nz, delta, v, w, i, ri, mi, ii, pw, dt):
    """Force and torque on particle i from a static wall touching it with overlap delta along n
    (n from the particle centre into the wall). Wall: infinite mass, R* = r, m* = m."""
    li = ri - delta
    vx, vy, vz = v[i, 0], v[i, 1], v[i, 2]
    if ROTATION:
        vx += li * (w[i, 1] * nz - w[i, 2] * ny)
        vy += li * (w[i, 2] * nx - w[i, 0] * nz)
        vz += li * (w[i, 0] * ny - w[i, 1] * nx)
    Fx, Fy, Fz, fn, ftx, fty, ftz = respond(h, hi, hk, nx, ny, nz, delta, vx, vy, vz, mi, ri, pw, dt)
    tx, ty, tz = 0.0, 0.0, 0.0
    if ROTATION and FRICTION != 0:
        tx = li * (ny * ftz - nz * fty)
        ty = li * (nz * ftx - nx * ftz)
        tz = li * (nx * fty - ny * ftx)
    if ROLLING:
        mx, my, mz = rolling_torque(w[i, 0], w[i, 1], w[i, 2], fn, ri, ii, pw[11], dt)
        tx += mx
        ty += my
        tz += mz
    return Fx, Fy, Fz, tx, ty, tz


@njit(cache=True, fastmath=FASTMATH)
def triangle_contacts(i, px, py, pz, ri, mi, ii, v, w, tris, tnorm, wnbr, wnn, whist, pw, dt):
    """Contacts of particle i with its candidate triangles, one per locally closest surface point.

    A candidate whose closest point c_k lies on an edge or vertex counts only if every other
    touching triangle that contains c_k gives the same closest point (c_k is then a local minimum
    of the distance to the whole surface); coincident points count once. So a sphere over a joint
    of two triangles feels one contact, in a concave corner two, and cannot slip through a joint.
    whist[i, k, 3] keeps the side of the triangle the particle touched it from; if its centre
    crosses the triangle's plane while in contact the contact keeps pushing it back to that side."""
    nw = wnn[i]
    m = nw
    cx = np.empty(m)
    cy = np.empty(m)
    cz = np.empty(m)
    dd = np.empty(m)
    bnd = np.empty(m, dtype=np.bool_)
    touch = np.zeros(m, dtype=np.bool_)
    crossed = np.zeros(m, dtype=np.bool_)
    for k in range(m):
        t = wnbr[i, k]
        qx, qy, qz, on_b = closest_point_triangle(px, py, pz, tris[t])
        ex, ey, ez = px - qx, py - qy, pz - qz
        dist = math.sqrt(ex * ex + ey * ey + ez * ez)
        cx[k], cy[k], cz[k], dd[k], bnd[k] = qx, qy, qz, dist, on_b
        side = (px - tris[t, 0, 0]) * tnorm[t, 0] + (py - tris[t, 0, 1]) * tnorm[t, 1] \
            + (pz - tris[t, 0, 2]) * tnorm[t, 2]
        s0 = whist[i, k, 3]
        if s0 != 0.0 and side * s0 < 0.0 and dist < 2.0 * ri:
            crossed[k] = True
            touch[k] = True
        elif dist < ri:
            touch[k] = True
            if s0 == 0.0:
                whist[i, k, 3] = 1.0 if side >= 0.0 else -1.0
        else:
            whist[i, k, 0] = 0.0
            whist[i, k, 1] = 0.0
            whist[i, k, 2] = 0.0
            whist[i, k, 3] = 0.0
    eps = 1e-9 * ri
    fx, fy, fz, tx, ty, tz = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    for a in range(m):
        if not touch[a]:
            continue
        keep = True
        if not crossed[a]:
            for b in range(m):
                if b == a or not touch[b] or crossed[b]:
                    continue
                sep = abs(cx[a] - cx[b]) + abs(cy[a] - cy[b]) + abs(cz[a] - cz[b])
                if sep < eps:
                    if b < a:
                        keep = False
                        break
                    continue
                if bnd[a] and dd[b] < dd[a]:
                    qx, qy, qz, _ = closest_point_triangle(cx[a], cy[a], cz[a], tris[wnbr[i, b]])
                    if abs(qx - cx[a]) + abs(qy - cy[a]) + abs(qz - cz[a]) < eps:
                        keep = False
                        break
        if not keep:
            whist[i, a, 0] = 0.0
            whist[i, a, 1] = 0.0
            whist[i, a, 2] = 0.0
            continue
        if crossed[a]:
            nx, ny, nz = (px - cx[a]) / max(dd[a], 1e-300), (py - cy[a]) / max(dd[a], 1e-300), \
                (pz - cz[a]) / max(dd[a], 1e-300)
            if dd[a] <= 1e-300:
                s0 = whist[i, a, 3]
                t = wnbr[i, a]
                nx, ny, nz = -s0 * tnorm[t, 0], -s0 * tnorm[t, 1], -s0 * tnorm[t, 2]
            delta = ri + dd[a]
        elif dd[a] > 1e-300:
            nx, ny, nz = (cx[a] - px) / dd[a], (cy[a] - py) / dd[a], (cz[a] - pz) / dd[a]
            delta = ri - dd[a]
        else:
            s0 = whist[i, a, 3]
            t = wnbr[i, a]
            nx, ny, nz = -s0 * tnorm[t, 0], -s0 * tnorm[t, 1], -s0 * tnorm[t, 2]
            delta = ri
        a0, a1, a2, b0, b1, b2 = wall_contact(whist, i, a, nx, ny, nz, delta, v, w, i, ri, mi, ii, pw, dt)
        fx += a0
        fy += a1
        fz += a2
        tx += b0
        ty += b1
        tz += b2
    return fx, fy, fz, tx, ty, tz
