"""Template of the specialised particle force kernel.

Never imported with its default flags by the engine: ``dem.kernel_factory`` copies this source with
the flag block below replaced by one configuration's literal constants, writes it into the kernel
cache directory and imports it. Numba bakes module-level constants into the compiled code and prunes
the branches they switch off before type inference, so a disabled effect (rotation, rolling, cohesion,
a friction variant, another contact law) is never typed or compiled into that kernel: it costs nothing.

Pairs come from the half list of dem.neighbour_cells (CSR rows: the partners j > i of particle i
are nbr[nstart[i]:nstart[i+1]]): each contact is computed once, the partner gets the reaction. The
particles are cut into chunks (bounds) that threads run in parallel without races: a chunk writes
its own particles' forces, and the reactions on partners beyond it into its halo (hf, ht), folded in
before the next kick. ``advance`` runs many velocity-Verlet steps per call (equal, bit for bit, to the scheme written out
in numpy in tests/dem/test_chunks.py) and returns to Python only when a step needs it (rebuild, outlet,
bad particle). The law functions take and return scalars only (no arrays, no exceptions:
error_model="numpy"), so that they inline without reference counting.

Parameter vectors pp (particle-particle) and pw (particle-wall), float64[16]:
  law   0..4  the contact law's (its pack in dem.contact_laws: linear K, g, kt_ratio, gt_ratio |
              hooke kn, kt, gn, gt, per_mass | hertz_mindlin E*, G*, c)
  fric  5..10 coulomb: mu | dshf: mu_stick, mu_glide, mu_limit, v_glide, v_limit, slope_limit
  roll  11    mu_r
  coh   12..14 gamma cos(theta), bridge volume, rupture distance
"""
import math

import numpy as np
from numba import njit, prange

from dem._jit import FASTMATH, dual
from dem.cohesion_liquid_bridge import willett_force
from dem.friction_coulomb import coulomb_history
from dem.friction_dshf import dshf_force
from dem.geometry import closest_point
from dem.rolling_friction import rolling_torque

# --- flags (replaced by dem.kernel_factory) ---
LAW = 0            # the contact law: dem.contact_laws.LAWS[LAW] (0 linear, 1 hooke, 2 hertz_mindlin)
FRICTION = 1       # 0 none, 1 Coulomb history spring, 2 friction-dshf
ROLLING = False
COHESION = False
ROTATION = True
from dem.contact_laws.linear import normal_law  # noqa: E402  (fn, k_t, gamma_t) of the law LAW
# --- end flags ---

@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def respond(sx, sy, sz, nx, ny, nz, delta, vx, vy, vz, m_eff, r_eff, p, dt):
    """Force on particle i of one contact: -fn n + F_t. n points from i into its partner,
    (vx, vy, vz) is the velocity of i's contact point relative to the partner's, (sx, sy, sz) the
    contact's tangential spring (history friction only).
    Returns (Fx, Fy, Fz, fn, ftx, fty, ftz, sx, sy, sz) with the spring to store."""
    vn = vx * nx + vy * ny + vz * nz
    fn, kt, gt = normal_law(delta, vn, m_eff, r_eff, p)
    ftx, fty, ftz = 0.0, 0.0, 0.0
    if FRICTION == 1:
        ftx, fty, ftz, sx, sy, sz = coulomb_history(sx, sy, sz, nx, ny, nz, vx - vn * nx, vy - vn * ny,
                                                    vz - vn * nz, dt, kt, gt, p[5], fn)
    elif FRICTION == 2:
        m_t = (2.0 / 7.0) * m_eff if ROTATION else m_eff
        ftx, fty, ftz = dshf_force(vx - vn * nx, vy - vn * ny, vz - vn * nz, fn, m_t, dt,
                                   p[5], p[6], p[7], p[8], p[9], p[10])
    return -fn * nx + ftx, -fn * ny + fty, -fn * nz + ftz, fn, ftx, fty, ftz, sx, sy, sz


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def chunk_forces(c, x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
                 tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
                 bounds, hlen, hf, ht, ext_f, ext_tq):
    """Total force f (N) and torque tq (N m) on the particles of chunk c (bounds[c]:bounds[c+1]):
    gravity, external arrays (when given, else shape (0, 3)), particle-particle contacts (half
    list: each contact once, the partner gets the reaction), plane walls and triangle walls
    (closest-feature rule, see dem.walls). Reactions on partners beyond the chunk go to the chunk's
    halo hf/ht[c] (partner j at row j - bounds[c+1]), added by fold_halos. Writes only its own
    particles' rows and its own halo: chunks run in parallel without races."""
    a = bounds[c]
    b = bounds[c + 1]
    for o in range(hlen[c]):
        for q in range(3):
            hf[c, o, q] = 0.0
            if ROTATION or ROLLING:
                ht[c, o, q] = 0.0
    has_ef = ext_f.shape[0] > 0
    has_et = ext_tq.shape[0] > 0
    for i in range(a, b):
        mi = mass[i]
        f[i, 0] = mi * gx
        f[i, 1] = mi * gy
        f[i, 2] = mi * gz
        if has_ef:
            f[i, 0] += ext_f[i, 0]
            f[i, 1] += ext_f[i, 1]
            f[i, 2] += ext_f[i, 2]
        if ROTATION or ROLLING:
            tq[i, 0] = 0.0
            tq[i, 1] = 0.0
            tq[i, 2] = 0.0
            if has_et:
                tq[i, 0] += ext_tq[i, 0]
                tq[i, 1] += ext_tq[i, 1]
                tq[i, 2] += ext_tq[i, 2]
        elif has_et:
            tq[i, 0] = ext_tq[i, 0]
            tq[i, 1] = ext_tq[i, 1]
            tq[i, 2] = ext_tq[i, 2]
    for i in range(a, b):
        xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
        ri = rad[i]
        mi = mass[i]
        fx, fy, fz = 0.0, 0.0, 0.0
        tx, ty, tz = 0.0, 0.0, 0.0
        # ---------------------------------------------------------------- particle-particle
        for e in range(nstart[i], nstart[i + 1]):
            j = nbr[e]
            dx = x[j, 0] - xi0
            dy = x[j, 1] - xi1
            dz = x[j, 2] - xi2
            d2 = dx * dx + dy * dy + dz * dz
            rs = ri + rad[j]
            if d2 >= rs * rs:
                if COHESION:
                    if bridge[e] != 0:
                        d = math.sqrt(d2)
                        gap = d - rs
                        if gap < pp[14]:
                            fc = willett_force(gap, 2.0 * ri * rad[j] / rs, pp[12], pp[13])
                            cx_, cy_, cz_ = fc * dx / d, fc * dy / d, fc * dz / d
                            fx += cx_
                            fy += cy_
                            fz += cz_
                            if j < b:
                                f[j, 0] -= cx_
                                f[j, 1] -= cy_
                                f[j, 2] -= cz_
                            else:
                                o = j - b
                                hf[c, o, 0] -= cx_
                                hf[c, o, 1] -= cy_
                                hf[c, o, 2] -= cz_
                        else:
                            bridge[e] = 0
                if FRICTION == 1:
                    # a spring is reset when its contact ends; mostly it is zero already (read, do
                    # not write: no memory traffic for cache lines that do not change)
                    if hist[e, 0] != 0.0 or hist[e, 1] != 0.0 or hist[e, 2] != 0.0:
                        hist[e, 0] = 0.0
                        hist[e, 1] = 0.0
                        hist[e, 2] = 0.0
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
            lj = rj - 0.5 * delta
            if ROTATION:
                # w_i x (li n) + w_j x (lj n)
                ax = li * w[i, 0] + lj * w[j, 0]
                ay = li * w[i, 1] + lj * w[j, 1]
                az = li * w[i, 2] + lj * w[j, 2]
                vx += ay * nz - az * ny
                vy += az * nx - ax * nz
                vz += ax * ny - ay * nx
            sx, sy, sz = 0.0, 0.0, 0.0
            if FRICTION == 1:
                sx, sy, sz = hist[e, 0], hist[e, 1], hist[e, 2]
            Fx, Fy, Fz, fn, ftx, fty, ftz, sx, sy, sz = respond(sx, sy, sz, nx, ny, nz, delta, vx, vy, vz,
                                                               m_eff, r_eff, pp, dt)
            if FRICTION == 1:
                hist[e, 0] = sx
                hist[e, 1] = sy
                hist[e, 2] = sz
            if COHESION:
                bridge[e] = 1
                fc = willett_force(0.0, 2.0 * ri * rj / rs, pp[12], pp[13])
                Fx += fc * nx
                Fy += fc * ny
                Fz += fc * nz
            fx += Fx
            fy += Fy
            fz += Fz
            # torques: on i li n x F_t, on the partner (n and F_t both reversed) lj n x F_t;
            # rolling resistance: M on i, -M on the partner
            sx, sy, sz = 0.0, 0.0, 0.0
            if ROTATION and FRICTION != 0:
                cx_ = ny * ftz - nz * fty
                cy_ = nz * ftx - nx * ftz
                cz_ = nx * fty - ny * ftx
                tx += li * cx_
                ty += li * cy_
                tz += li * cz_
                sx, sy, sz = lj * cx_, lj * cy_, lj * cz_
            if ROLLING:
                ie = inertia[i] * inertia[j] / (inertia[i] + inertia[j])
                mx, my, mz = rolling_torque(w[i, 0] - w[j, 0], w[i, 1] - w[j, 1], w[i, 2] - w[j, 2],
                                            fn, r_eff, ie, pp[11], dt)
                tx += mx
                ty += my
                tz += mz
                sx -= mx
                sy -= my
                sz -= mz
            if j < b:
                f[j, 0] -= Fx
                f[j, 1] -= Fy
                f[j, 2] -= Fz
                if (ROTATION and FRICTION != 0) or ROLLING:
                    tq[j, 0] += sx
                    tq[j, 1] += sy
                    tq[j, 2] += sz
            else:
                o = j - b
                hf[c, o, 0] -= Fx
                hf[c, o, 1] -= Fy
                hf[c, o, 2] -= Fz
                if (ROTATION and FRICTION != 0) or ROLLING:
                    ht[c, o, 0] += sx
                    ht[c, o, 1] += sy
                    ht[c, o, 2] += sz
        # ---------------------------------------------------------------- plane walls
        # pmask[i] bit b: particle i touched plane b (planes 62 and up share bit 62) at the last
        # force call, so its spring may need a reset; the other springs are zero and not read
        mask = pmask[i]
        touched = 0
        for p in range(planes.shape[0]):
            dist = (xi0 - planes[p, 0]) * planes[p, 3] + (xi1 - planes[p, 1]) * planes[p, 4] \
                + (xi2 - planes[p, 2]) * planes[p, 5]
            bit = 1 << min(p, 62)
            if dist >= ri:
                if FRICTION == 1:
                    if mask & bit:
                        phist[i, p, 0] = 0.0
                        phist[i, p, 1] = 0.0
                        phist[i, p, 2] = 0.0
                continue
            touched |= bit
            nx, ny, nz = -planes[p, 3], -planes[p, 4], -planes[p, 5]
            delta = ri - dist
            fxw, fyw, fzw, txw, tyw, tzw = wall_contact(phist, i, p, nx, ny, nz, delta, v, w, ri, mi, inertia[i], pw, dt)
            fx += fxw
            fy += fyw
            fz += fzw
            tx += txw
            ty += tyw
            tz += tzw
        if FRICTION == 1:
            if touched != mask:
                pmask[i] = touched
        # ---------------------------------------------------------------- triangle walls
        if wnn[i] > 0:
            fxw, fyw, fzw, txw, tyw, tzw = triangle_contacts(i, xi0, xi1, xi2, ri, mi, inertia[i], v, w,
                                                             tris, tnorm, wnbr, wnn, whist, wscr, c, pw, dt)
            fx += fxw
            fy += fyw
            fz += fzw
            tx += txw
            ty += tyw
            tz += tzw
        f[i, 0] += fx
        f[i, 1] += fy
        f[i, 2] += fz
        if ROTATION or ROLLING:
            tq[i, 0] += tx
            tq[i, 1] += ty
            tq[i, 2] += tz


@njit(cache=True, error_model="numpy", inline="always")
def fold_halos(i, f, tq, bounds, hlen, hf, ht):
    """Add the reactions other chunks left for particle i in their halos (in chunk order)."""
    for c in range(bounds.shape[0] - 2):
        o = i - bounds[c + 1]
        if o >= 0 and o < hlen[c]:
            f[i, 0] += hf[c, o, 0]
            f[i, 1] += hf[c, o, 1]
            f[i, 2] += hf[c, o, 2]
            if ROTATION or ROLLING:
                tq[i, 0] += ht[c, o, 0]
                tq[i, 1] += ht[c, o, 1]
                tq[i, 2] += ht[c, o, 2]


@dual(error_model="numpy")
def forces(x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
           tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
           bounds, hlen, hf, ht, ext_f, ext_tq):
    """f and tq of every particle (chunk_forces over all chunks, then the halos folded in)."""
    n = x.shape[0]
    for c in prange(bounds.shape[0] - 1):
        chunk_forces(c, x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
                     tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
                     bounds, hlen, hf, ht, ext_f, ext_tq)
    if bounds.shape[0] > 2:
        for i in prange(n):
            fold_halos(i, f, tq, bounds, hlen, hf, ht)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def plane_wall_loads(x, v, w, rad, mass, planes, phist, pw, dt, out):
    """out[i] = (F_x, F_y, F_z, F_n): the force the plane walls exert on particle i in its present
    state (the contacts of chunk_forces, evaluated again with the stored springs, which are not
    changed) and the sum of their normal force magnitudes (N); zero for a particle touching no plane."""
    for i in range(x.shape[0]):
        out[i, 0] = 0.0
        out[i, 1] = 0.0
        out[i, 2] = 0.0
        out[i, 3] = 0.0
        ri = rad[i]
        for p in range(planes.shape[0]):
            dist = (x[i, 0] - planes[p, 0]) * planes[p, 3] + (x[i, 1] - planes[p, 1]) * planes[p, 4] \
                + (x[i, 2] - planes[p, 2]) * planes[p, 5]
            if dist >= ri:
                continue
            Fx, Fy, Fz, fn, ftx, fty, ftz, sx, sy, sz = wall_response(phist, i, p, -planes[p, 3], -planes[p, 4],
                                                                      -planes[p, 5], ri - dist, v, w, ri, mass[i],
                                                                      pw, dt)
            out[i, 0] += Fx
            out[i, 1] += Fy
            out[i, 2] += Fz
            out[i, 3] += abs(fn)


@njit(cache=True, inline="always")
def stale(disp2, spread2, half2):
    """Whether the lists may miss a contact, from the displacements d_i since the last build
    (Verlet lists with skin s, half2 = (s/2)^2): a pair listed at build time neither way comes into
    contact unless |d_i - d_j| > s, and a triangle unlisted unless |d_i| > s. Two bounds of
    |d_i - d_j| hold for every pair: 2 max_k |d_k| (the usual test: max |d| > s/2, disp2 =
    max_k |d_k|^2), and the diagonal of the box spanning all the d_k and 0, sqrt(sum_q (max_k d_kq -
    min_k d_kq)^2) (spread2 its square), which also bounds every |d_i| (0 is in the box). Stale
    when both exceed s: a spout whose particles move one way over a bed at rest reaches the second
    at twice the time of the first."""
    return disp2 > half2 and spread2 > 4.0 * half2


@dual(error_model="numpy")
def advance(nmax, drifted, inv_mass, inv_inertia, xref, lo, hi, outlet_z, half2,
            x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
            tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
            bounds, hlen, hf, ht, ext_f, ext_tq):
    """Up to nmax steps of velocity Verlet (symplectic, second order) in one call: v += dt/2 F/m;
    x += dt v; F from the new x and the half-step v (velocity-dependent contact terms use it, as in
    LAMMPS' nve); v += dt/2 F/m; the angular velocity the same with T/I (spheres, I = 2/5 m r^2, no
    orientation tracked), only when rotation is on.

    Per step: one pass over particles (the halos of the last force call folded in, the final kick
    v += dt/2 F/m of the previous step, the first kick and the drift x += dt v of this one, and the
    checks), then the force kernel. No fast-math flags (dem._jit.FASTMATH is for the law
    functions): the steps equal the plain scheme to the last bit and NaNs stay visible.
    drifted != 0: the caller stopped after a drift (event) and the forces of that step are still
    to be computed. Returns (drifts done, stopped after a drift (1) or clean (0), largest squared
    displacement since xref, number of bad (non-finite or out-of-domain) particles, number above
    the outlet). The call stops right after the drift of a step with a bad particle, a particle
    above outlet_z or lists that may have gone stale (``stale``; the caller reports, removes or
    rebuilds, then calls again with drifted = 1); after nmax drifts it finishes the last step and
    returns clean. half2 = (skin / 2)^2."""
    n = x.shape[0]
    h = 0.5 * dt
    nchunk = bounds.shape[0] - 1
    fold = nchunk > 1
    done = 0
    kick2 = False
    if drifted != 0:
        for c in prange(nchunk):
            chunk_forces(c, x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
                         tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
                         bounds, hlen, hf, ht, ext_f, ext_tq)
        kick2 = True
    while True:
        drift = done < nmax
        disp = 0.0
        lo0, lo1, lo2 = 0.0, 0.0, 0.0
        hi0, hi1, hi2 = 0.0, 0.0, 0.0
        bad = 0
        above = 0
        for i in prange(n):
            im = inv_mass[i]
            ii = inv_inertia[i]
            if kick2:
                if fold:
                    fold_halos(i, f, tq, bounds, hlen, hf, ht)
                for q in range(3):
                    v[i, q] += h * f[i, q] * im
                    if ROTATION:
                        w[i, q] += h * tq[i, q] * ii
            if drift:
                d2 = 0.0
                ok = True
                for q in range(3):
                    v[i, q] += h * f[i, q] * im
                    x[i, q] += dt * v[i, q]
                    if ROTATION:
                        w[i, q] += h * tq[i, q] * ii
                    if not (x[i, q] >= lo[q] and x[i, q] <= hi[q]):   # also false for NaN
                        ok = False
                    if ROTATION:
                        if not math.isfinite(w[i, q]):
                            ok = False
                e0 = x[i, 0] - xref[i, 0]
                e1 = x[i, 1] - xref[i, 1]
                e2 = x[i, 2] - xref[i, 2]
                d2 = e0 * e0 + e1 * e1 + e2 * e2
                if not ok:
                    bad += 1
                if x[i, 2] > outlet_z:
                    above += 1
                disp = max(disp, d2)
                lo0 = min(lo0, e0)
                lo1 = min(lo1, e1)
                lo2 = min(lo2, e2)
                hi0 = max(hi0, e0)
                hi1 = max(hi1, e1)
                hi2 = max(hi2, e2)
        if not drift:
            return done, 0, disp, bad, above
        done += 1
        spread2 = (hi0 - lo0) ** 2 + (hi1 - lo1) ** 2 + (hi2 - lo2) ** 2
        if bad > 0 or above > 0 or stale(disp, spread2, half2):
            return done, 1, disp, bad, above
        for c in prange(nchunk):
            chunk_forces(c, x, v, w, rad, mass, inertia, nbr, nstart, hist, bridge, planes, phist, pmask,
                         tris, tnorm, wnbr, wnn, whist, wscr, pp, pw, gx, gy, gz, dt, f, tq,
                         bounds, hlen, hf, ht, ext_f, ext_tq)
        kick2 = True


@njit(cache=True, fastmath=FASTMATH, error_model="numpy", inline="always")
def wall_response(h, hi, hk, nx, ny, nz, delta, v, w, ri, mi, pw, dt):
    """respond() of particle hi against a static wall touching it with overlap delta along n
    (n from the particle centre into the wall) at the velocity of its contact point; h[hi, hk] is
    the contact's history row (read, not written). Wall: infinite mass, R* = r, m* = m."""
    i = hi
    li = ri - delta
    vx, vy, vz = v[i, 0], v[i, 1], v[i, 2]
    if ROTATION:
        vx += li * (w[i, 1] * nz - w[i, 2] * ny)
        vy += li * (w[i, 2] * nx - w[i, 0] * nz)
        vz += li * (w[i, 0] * ny - w[i, 1] * nx)
    sx, sy, sz = 0.0, 0.0, 0.0
    if FRICTION == 1:
        sx, sy, sz = h[hi, hk, 0], h[hi, hk, 1], h[hi, hk, 2]
    return respond(sx, sy, sz, nx, ny, nz, delta, vx, vy, vz, mi, ri, pw, dt)


@njit(cache=True, fastmath=FASTMATH, error_model="numpy", inline="always")
def wall_contact(h, hi, hk, nx, ny, nz, delta, v, w, ri, mi, ii, pw, dt):
    """Force and torque on particle hi from a static wall touching it with overlap delta along n
    (n from the particle centre into the wall); h[hi, hk] is the contact's history row.
    Wall: infinite mass, R* = r, m* = m. Inlined into the kernel (array arguments)."""
    i = hi
    li = ri - delta
    Fx, Fy, Fz, fn, ftx, fty, ftz, sx, sy, sz = wall_response(h, hi, hk, nx, ny, nz, delta, v, w, ri, mi, pw, dt)
    if FRICTION == 1:
        h[hi, hk, 0] = sx
        h[hi, hk, 1] = sy
        h[hi, hk, 2] = sz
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


@njit(cache=True, fastmath=FASTMATH, error_model="numpy", inline="always")
def triangle_contacts(i, px, py, pz, ri, mi, ii, v, w, tris, tnorm, wnbr, wnn, whist, wscr, c, pw, dt):
    """Contacts of particle i with its candidate triangles, one per locally closest surface point.

    A candidate whose closest point c_k lies on an edge or vertex counts only if every other
    touching triangle that contains c_k gives the same closest point (c_k is then a local minimum
    of the distance to the whole surface); coincident points count once. So a sphere over a joint
    of two triangles feels one contact, in a concave corner two, and cannot slip through a joint.
    whist[i, k, 3] keeps the side of the triangle the particle touched it from; if its centre
    crosses the triangle's plane while in contact the contact keeps pushing it back to that side.
    wscr[c]: (capacity, 7) scratch rows of the calling chunk c (closest point, distance,
    on-boundary, touching, crossed), so that no array is allocated per particle. Inlined into the
    kernel (array arguments)."""
    m = wnn[i]
    for k in range(m):
        t = wnbr[i, k]
        qx, qy, qz, on_b = closest_point(px, py, pz, tris[t, 0, 0], tris[t, 0, 1], tris[t, 0, 2], tris[t, 1, 0],
                                          tris[t, 1, 1], tris[t, 1, 2], tris[t, 2, 0], tris[t, 2, 1], tris[t, 2, 2])
        ex, ey, ez = px - qx, py - qy, pz - qz
        dist = math.sqrt(ex * ex + ey * ey + ez * ez)
        wscr[c, k, 0], wscr[c, k, 1], wscr[c, k, 2], wscr[c, k, 3] = qx, qy, qz, dist
        wscr[c, k, 4] = 1.0 if on_b else 0.0
        wscr[c, k, 5] = 0.0
        wscr[c, k, 6] = 0.0
        side = (px - tris[t, 0, 0]) * tnorm[t, 0] + (py - tris[t, 0, 1]) * tnorm[t, 1] \
            + (pz - tris[t, 0, 2]) * tnorm[t, 2]
        s0 = whist[i, k, 3]
        if s0 != 0.0 and side * s0 < 0.0 and dist < 2.0 * ri:
            wscr[c, k, 6] = 1.0
            wscr[c, k, 5] = 1.0
        elif dist < ri:
            wscr[c, k, 5] = 1.0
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
        if wscr[c, a, 5] == 0.0:
            continue
        keep = True
        if wscr[c, a, 6] == 0.0:
            for b in range(m):
                if b == a or wscr[c, b, 5] == 0.0 or wscr[c, b, 6] != 0.0:
                    continue
                sep = abs(wscr[c, a, 0] - wscr[c, b, 0]) + abs(wscr[c, a, 1] - wscr[c, b, 1]) + abs(wscr[c, a, 2] - wscr[c, b, 2])
                if sep < eps:
                    if b < a:
                        keep = False
                        break
                    continue
                if wscr[c, a, 4] != 0.0 and wscr[c, b, 3] < wscr[c, a, 3]:
                    tb = wnbr[i, b]
                    qx, qy, qz, _ = closest_point(wscr[c, a, 0], wscr[c, a, 1], wscr[c, a, 2], tris[tb, 0, 0], tris[tb, 0, 1],
                                                  tris[tb, 0, 2], tris[tb, 1, 0], tris[tb, 1, 1], tris[tb, 1, 2],
                                                  tris[tb, 2, 0], tris[tb, 2, 1], tris[tb, 2, 2])
                    if abs(qx - wscr[c, a, 0]) + abs(qy - wscr[c, a, 1]) + abs(qz - wscr[c, a, 2]) < eps:
                        keep = False
                        break
        if not keep:
            whist[i, a, 0] = 0.0
            whist[i, a, 1] = 0.0
            whist[i, a, 2] = 0.0
            continue
        if wscr[c, a, 6] != 0.0:
            nx, ny, nz = (px - wscr[c, a, 0]) / max(wscr[c, a, 3], 1e-300), (py - wscr[c, a, 1]) / max(wscr[c, a, 3], 1e-300), \
                (pz - wscr[c, a, 2]) / max(wscr[c, a, 3], 1e-300)
            if wscr[c, a, 3] <= 1e-300:
                s0 = whist[i, a, 3]
                t = wnbr[i, a]
                nx, ny, nz = -s0 * tnorm[t, 0], -s0 * tnorm[t, 1], -s0 * tnorm[t, 2]
            delta = ri + wscr[c, a, 3]
        elif wscr[c, a, 3] > 1e-300:
            nx, ny, nz = (wscr[c, a, 0] - px) / wscr[c, a, 3], (wscr[c, a, 1] - py) / wscr[c, a, 3], (wscr[c, a, 2] - pz) / wscr[c, a, 3]
            delta = ri - wscr[c, a, 3]
        else:
            s0 = whist[i, a, 3]
            t = wnbr[i, a]
            nx, ny, nz = -s0 * tnorm[t, 0], -s0 * tnorm[t, 1], -s0 * tnorm[t, 2]
            delta = ri
        a0, a1, a2, b0, b1, b2 = wall_contact(whist, i, a, nx, ny, nz, delta, v, w, ri, mi, ii, pw, dt)
        fx += a0
        fy += a1
        fz += a2
        tx += b0
        ty += b1
        tz += b2
    return fx, fy, fz, tx, ty, tz
