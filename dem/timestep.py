"""Critical time of a configuration and the check of the step against it.

Linear laws: the contact duration (seed 001 Eq. 14 for the spring-dashpot; pi/sqrt(k/m12 -
(gamma/2 m12)^2) for granular Hooke) of the lightest pair, particle-wall included. Hertz: the
Rayleigh time T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766) of the smallest particle (Li et al. 2005,
the usual choice for Hertzian DEM). The step is accepted up to config.max_dt_fraction of it
(defaults 0.2 of the contact duration, 0.3 of the Rayleigh time).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dem.contact_hertz import rayleigh_time
from dem.errors import TimeStepError
from dem.params import DEMConfig, GranularHooke, HertzMindlin, LinearSpringDashpot


@dataclass(frozen=True)
class TimeStepInfo:
    """critical: s; kind: 'contact duration' or 'Rayleigh time'; fraction = dt/critical."""
    critical: float
    kind: str
    dt: float
    fraction: float
    max_fraction: float

    def describe(self) -> str:
        return (f"dt = {self.dt:.4g} s is {self.fraction:.3f} of the {self.kind} {self.critical:.4g} s "
                f"(accepted up to {self.max_fraction:g})")


def _lightest_pair_mass(masses: np.ndarray) -> float:
    m = np.sort(masses)
    return float(m[0] * m[1] / (m[0] + m[1])) if m.size > 1 else float(m[0] / 2.0)


def _hooke_duration(k: float, gamma: float, m12: float) -> float:
    w2 = k / m12 - (gamma / (2.0 * m12)) ** 2
    return math.pi / math.sqrt(w2) if w2 > 0 else math.pi * math.sqrt(m12 / k)


def critical_time_step(config: DEMConfig) -> TimeStepInfo:
    """The critical time of the configuration and the fraction of it that config.dt is."""
    law = config.contact
    masses = config.masses()
    m_pair, m_wall = _lightest_pair_mass(masses), float(masses.min())
    if isinstance(law, LinearSpringDashpot):
        crit = min(law.collision_time(m_pair), law.collision_time(m_wall, wall=True))
        kind = "contact duration"
    elif isinstance(law, GranularHooke):
        def gam(g, m):
            return g * m if law.damping_per_unit_mass else g
        crit = min(_hooke_duration(law.k_n, gam(law.gamma_n, m_pair), m_pair),
                   _hooke_duration(law.k_n_wall, gam(law.gamma_n_wall, m_wall), m_wall))
        kind = "contact duration"
    elif isinstance(law, HertzMindlin):
        i = int(np.argmin(config.radii))
        crit = rayleigh_time(float(config.radii[i]), float(config.density[i]), law.youngs_modulus, law.poisson)
        kind = "Rayleigh time"
    else:  # pragma: no cover - DEMConfig validates the type
        raise TypeError(type(law).__name__)
    return TimeStepInfo(crit, kind, config.dt, config.dt / crit, config.max_dt_fraction)


def check_time_step(config: DEMConfig) -> TimeStepInfo:
    """Raise TimeStepError when dt exceeds max_dt_fraction of the critical time."""
    info = critical_time_step(config)
    if info.fraction > info.max_fraction * (1 + 1e-12):
        raise TimeStepError(
            f"time step too large: {info.describe()}; use dt <= {info.max_fraction * info.critical:.4g} s"
            f" (or a softer/heavier contact: the {info.kind} sets the stable step)")
    return info
