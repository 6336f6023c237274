"""Linear spring-dashpot damping calibrated to the velocity-Verlet step actually taken.

Seed 001 Eqs. 13-16 give the damping g = -2 ln(eta)/sqrt(pi^2 + ln^2 eta) (gamma = g sqrt(m12 K))
for which the *continuous* collision has restitution eta. The engine integrates the contact with
velocity Verlet (dem/kernel_template.py ``advance``): in units of the pair, m12 = K = 1, step
h = dt sqrt(K/m12), overlap x > 0, approach speed u,

    u_{n+1/2} = u_n + h/2 a_n,   x_{n+1} = x_n + h u_{n+1/2},
    a_{n+1} = -(x_{n+1} + g u_{n+1/2})  if x_{n+1} > 0, else 0,   u_{n+1} = u_{n+1/2} + h/2 a_{n+1},

whose restitution differs at the 9-20 steps per contact of the shipped scenes: with the continuous
g the mean over entry phases is 0.2773 for eta = 0.3 at 9 steps per damped contact (-7.6 %), 0.4906
for 0.5. The error
is first order in h, because the dashpot force g u jumps on at the first and off after the last
step in overlap. ``discrete_restitution`` runs this recurrence itself (the same arithmetic as the
kernel, so nothing is approximated) for entries at PHASES equally spaced fractions of a step, and
returns the mean restitution; ``calibrated_damping_factor`` finds by root finding the g whose mean is
eta at this h. That is done once, when the parameter vectors are packed (dem/param_vectors.py),
never in the step loop. The phase average is what a bed sees (its collisions start at any phase);
a single collision still scatters about it with its entry phase (discrete_restitution_range), set by
the step, not by g: for eta = 0.9, 0.893 to 0.924 at 9 steps per undamped contact (-0.8 %, +2.6 %)
and 0.899 to 0.909 at 20 (-0.1 %, +1.05 %); for eta = 0.3, 0.297 to 0.389 at 9 steps
(docs/verification.md, dem.chung_ooi_damped_normal).
"""
from __future__ import annotations

import math
from functools import lru_cache

from numba import njit
from scipy.optimize import brentq

PHASES = 64
"""Entry phases averaged over: the first overlap is (k + 1/2)/PHASES of the step's travel."""


@njit(cache=True)
def _collision(g, h, phase):
    """Restitution of one discrete collision (m12 = K = 1, approach speed 1) whose first step in
    overlap has x = phase h; 0 if the pair has not separated after 100/h steps (overdamped)."""
    u = 1.0
    x = (phase - 1.0) * h
    a = 0.0
    touched = False
    for _ in range(int(100.0 / h) + 10):
        uh = u + 0.5 * h * a
        x += h * uh
        a = -(x + g * uh) if x > 0.0 else 0.0
        u = uh + 0.5 * h * a
        if x > 0.0:
            touched = True
        elif touched:
            return -u
    return 0.0


@njit(cache=True)
def _phase_stats(g, h, phases):
    lo, hi, total = 1e300, -1e300, 0.0
    for k in range(phases):
        e = _collision(g, h, (k + 0.5) / phases)
        total += e
        lo = min(lo, e)
        hi = max(hi, e)
    return total / phases, lo, hi


def discrete_restitution(g: float, h: float, phases: int = PHASES) -> float:
    """Mean over entry phases of the restitution of the velocity-Verlet collision with damping g
    and step h = dt sqrt(K/m12) (module docstring)."""
    return float(_phase_stats(g, h, phases)[0])


def discrete_restitution_range(g: float, h: float, phases: int = PHASES) -> tuple[float, float]:
    """(smallest, largest) restitution of a single collision over the entry phases."""
    _, lo, hi = _phase_stats(g, h, phases)
    return float(lo), float(hi)


@lru_cache(maxsize=256)
def calibrated_damping_factor(eta: float, h: float, start: float) -> float:
    """g for which discrete_restitution(g, h) = eta (Brent's root, 1e-12 in g; eta = 1 gives 0).
    ``start`` is the continuous g of seed 001 Eq. 16; the bracket [0, start] is widened until it
    holds the root. Raises ValueError when no damping reaches eta at this step."""
    if eta >= 1.0:
        return 0.0
    lo, hi = 0.0, max(start, 1e-6)
    while discrete_restitution(hi, h) > eta:
        lo, hi = hi, 2.0 * hi
        if hi > 4.0:
            raise ValueError(f"no damping gives restitution {eta} at h = dt sqrt(K/m12) = {h:.4g} "
                             f"({math.pi / h:.3g} steps per undamped contact): use a smaller time step")
    return brentq(lambda g: discrete_restitution(g, h) - eta, lo, hi, xtol=1e-12, rtol=1e-12)
