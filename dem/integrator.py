"""Velocity Verlet (symplectic, second order) for translation and rotation: the reference kicks.

Per step: v(t+dt/2) = v + dt/2 F(t)/m; x(t+dt) = x + dt v(t+dt/2); F(t+dt) from x(t+dt) and
v(t+dt/2) (velocity-dependent contact terms use the half-step velocity, as in LAMMPS' nve);
v(t+dt) = v(t+dt/2) + dt/2 F(t+dt)/m. Angular velocity the same with T/I (spheres, I = 2/5 m r^2;
orientation is not tracked: spheres need none). Gravity is part of F (in the force kernel).
Without rotation the translational functions run and w is never touched; with rotation the fused
*_rot functions advance both in one pass.
The engine runs these same kicks, in the same order, inside its compiled step loop
(``advance`` in dem/kernel_template.py: many steps per call, no Python per step);
tests/dem/test_chunks.py checks that the two agree bit for bit. These functions stay as the
readable reference and for callers that step by hand.
No fastmath here: NaNs must stay visible to the checks.
"""
import math

from numba import prange

from dem._jit import dual


@dual()
def first_half(x, v, f, inv_mass, dt, xref, lo, hi, outlet_z):
    """Kick-drift. Returns (largest squared displacement since xref (m^2), number of particles with
    a non-finite or out-of-domain position, number of particles above outlet_z)."""
    n = x.shape[0]
    h = 0.5 * dt
    disp = 0.0
    bad = 0
    above = 0
    for i in prange(n):
        im = inv_mass[i]
        d2 = 0.0
        ok = True
        for c in range(3):
            v[i, c] += h * f[i, c] * im
            x[i, c] += dt * v[i, c]
            e = x[i, c] - xref[i, c]
            d2 += e * e
            if not (x[i, c] >= lo[c] and x[i, c] <= hi[c]):   # also false for NaN
                ok = False
        if not ok:
            bad += 1
        if x[i, 2] > outlet_z:
            above += 1
        disp = max(disp, d2)
    return disp, bad, above


@dual()
def second_half(v, f, inv_mass, dt):
    """Final kick: v += dt/2 F/m."""
    n = v.shape[0]
    h = 0.5 * dt
    for i in prange(n):
        im = inv_mass[i]
        for c in range(3):
            v[i, c] += h * f[i, c] * im


@dual()
def first_half_rot(x, v, w, f, tq, inv_mass, inv_inertia, dt, xref, lo, hi, outlet_z):
    """first_half plus the rotational kick w += dt/2 T/I in one pass; a non-finite w counts as bad."""
    n = x.shape[0]
    h = 0.5 * dt
    disp = 0.0
    bad = 0
    above = 0
    for i in prange(n):
        im = inv_mass[i]
        ii = inv_inertia[i]
        d2 = 0.0
        ok = True
        for c in range(3):
            v[i, c] += h * f[i, c] * im
            x[i, c] += dt * v[i, c]
            w[i, c] += h * tq[i, c] * ii
            e = x[i, c] - xref[i, c]
            d2 += e * e
            if not (x[i, c] >= lo[c] and x[i, c] <= hi[c]) or not math.isfinite(w[i, c]):
                ok = False
        if not ok:
            bad += 1
        if x[i, 2] > outlet_z:
            above += 1
        disp = max(disp, d2)
    return disp, bad, above


@dual()
def second_half_rot(v, w, f, tq, inv_mass, inv_inertia, dt):
    """second_half plus the rotational kick w += dt/2 T/I in one pass."""
    n = v.shape[0]
    h = 0.5 * dt
    for i in prange(n):
        im = inv_mass[i]
        ii = inv_inertia[i]
        for c in range(3):
            v[i, c] += h * f[i, c] * im
            w[i, c] += h * tq[i, c] * ii
