"""Contact damping calibrated to the velocity-Verlet step actually taken (linear, Hooke and Hertz laws).

The three laws share one dimensionless collision: in units of the pair (effective mass, spring
constant and impact speed 1), overlap x > 0, approach speed u, spring exponent p,

    x'' = -(x^p + g x^((p - 1)/2) x'),

the dashpot growing as the square root of the spring's stiffness: p = 1 is the linear spring-dashpot
of seed 001 (gamma = g sqrt(m12 K); granular Hooke, seed 003, has the same form with g =
gamma_n/sqrt(m12 k_n)), p = 3/2 the Hertz spring with Tsuji et al.'s (1992) damping (g = c sqrt(3/2),
dem/contact_laws/hertz_mindlin.py). The continuous collision's restitution depends on g alone (Eq. 16
of seed 001 for p = 1; the RK4 collision of hertz_mindlin for p = 3/2). The engine integrates it with
velocity Verlet (dem/kernel_template.py ``advance``), step h in these units,

    u_{n+1/2} = u_n + h/2 a_n,   x_{n+1} = x_n + h u_{n+1/2},
    a_{n+1} = -(x_{n+1}^p + g x_{n+1}^((p-1)/2) u_{n+1/2})  if x_{n+1} > 0, else 0,
    u_{n+1} = u_{n+1/2} + h/2 a_{n+1},

whose restitution differs at the 9-20 steps per contact of the shipped scenes: for p = 1 with the
continuous g the mean over entry phases is 0.2773 for eta = 0.3 at 9 steps per damped contact
(-7.6 %), 0.4906 for 0.5. The error is first order in h, because the dashpot force jumps on at the
first and off after the last step in overlap. ``discrete_restitution`` runs this recurrence itself
(the kernel's arithmetic, so nothing is approximated) for entries at PHASES equally spaced fractions
of a step, and returns the mean restitution; ``calibrated_damping_factor`` finds by root finding the
g whose mean is eta at this h. That is done once, when the parameter vectors are packed
(dem/param_vectors.py), never in the step loop. The phase average is what a bed sees (its
collisions start at any phase); a single collision still scatters about it with its entry phase
(discrete_restitution_range), set by the step, not by g: for p = 1, eta = 0.9, 0.893 to 0.924 at 9
steps per undamped contact (-0.8 %, +2.6 %) and 0.899 to 0.909 at 20 (-0.1 %, +1.05 %); for eta =
0.3, 0.297 to 0.389 at 9 steps (docs/verification.md, dem.chung_ooi_damped_normal).

For p = 1 the step in units is h = dt sqrt(K/m12) at any impact speed. For p = 3/2 the time unit is
T = (m*^2/(k^2 v))^(1/5), k = 4/3 E* sqrt(R*) (the Hertz spring F = k delta^(3/2)), so h = dt/T grows
as v^(1/5): the calibration holds at one impact speed (hertz_step), the others keep a smaller error.
"""
from __future__ import annotations

import math
from functools import lru_cache

from numba import njit
from scipy.optimize import brentq

PHASES = 64
"""Entry phases averaged over: the first overlap is (k + 1/2)/PHASES of the step's travel."""

LINEAR = 1.0
HERTZ = 1.5
"""Spring exponents p of the dimensionless collision (module docstring)."""


@njit(cache=True)
def _collision(g, h, phase, p):
    """Restitution of one discrete collision (units of the pair, approach speed 1, spring x^p, dashpot
    g x^((p-1)/2) u) whose first step in overlap has x = phase h; 0 if the pair has not separated after
    100/h steps (overdamped)."""
    q = 0.5 * (p - 1.0)
    u = 1.0
    x = (phase - 1.0) * h
    a = 0.0
    touched = False
    for _ in range(int(100.0 / h) + 10):
        uh = u + 0.5 * h * a
        x += h * uh
        a = -(x ** p + g * x ** q * uh) if x > 0.0 else 0.0
        u = uh + 0.5 * h * a
        if x > 0.0:
            touched = True
        elif touched:
            return -u
    return 0.0


@njit(cache=True)
def _phase_stats(g, h, phases, p):
    lo, hi, total = 1e300, -1e300, 0.0
    for k in range(phases):
        e = _collision(g, h, (k + 0.5) / phases, p)
        total += e
        lo = min(lo, e)
        hi = max(hi, e)
    return total / phases, lo, hi


def discrete_restitution(g: float, h: float, phases: int = PHASES, exponent: float = LINEAR) -> float:
    """Mean over entry phases of the restitution of the velocity-Verlet collision with damping g and
    step h (module docstring; exponent LINEAR: h = dt sqrt(K/m12))."""
    return float(_phase_stats(g, h, phases, exponent)[0])


def discrete_restitution_range(g: float, h: float, phases: int = PHASES,
                               exponent: float = LINEAR) -> tuple[float, float]:
    """(smallest, largest) restitution of a single collision over the entry phases."""
    _, lo, hi = _phase_stats(g, h, phases, exponent)
    return float(lo), float(hi)


@lru_cache(maxsize=256)
def calibrated_damping_factor(eta: float, h: float, start: float, exponent: float = LINEAR) -> float:
    """g for which discrete_restitution(g, h, exponent=exponent) = eta (Brent's root, 1e-12 in g;
    eta = 1 gives 0). ``start`` is the continuous g (seed 001 Eq. 16; for Hertz c sqrt(3/2) of the
    continuous collision); the bracket [0, start] is widened until it holds the root. Raises
    ValueError when no damping reaches eta at this step."""
    if eta >= 1.0:
        return 0.0
    lo, hi = 0.0, max(start, 1e-6)
    limit = 8.0 * max(start, 0.5)
    while discrete_restitution(hi, h, exponent=exponent) > eta:
        lo, hi = hi, 2.0 * hi
        if hi > limit:
            raise ValueError(f"no damping gives restitution {eta} at a step of {h:.4g} contact time units "
                             f"(spring exponent {exponent:g}): use a smaller time step")
    return brentq(lambda g: discrete_restitution(g, h, exponent=exponent) - eta, lo, hi, xtol=1e-12, rtol=1e-12)


def linear_step(dt: float, k: float, m12: float) -> float:
    """h = dt sqrt(K/m12) of the linear collision (any impact speed)."""
    return dt * math.sqrt(k / m12)


def hertz_step(dt: float, k: float, m_star: float, speed: float) -> float:
    """h = dt/T, T = (m*^2/(k^2 v))^(1/5), of the Hertz collision m* x'' = -k x^(3/2) at impact speed v."""
    return dt / (m_star ** 2 / (k ** 2 * speed)) ** 0.2
