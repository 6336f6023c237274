"""Pack the typed parameters into the two float vectors the kernels read (layout in
dem/kernel_template.py): pp for particle-particle contacts, pw for particle-wall contacts."""
from __future__ import annotations

import math

import numpy as np

from dem.contact_hertz import exact_damping_coefficient, liggghts_damping_coefficient
from dem.contact_linear import linear_damping_factor
from dem.damping_calibration import calibrated_damping_factor
from dem.params import (CoulombFriction, DEMConfig, FrictionDSHF, GranularHooke, HertzMindlin,
                        LinearSpringDashpot)

SIZE = 16


def linear_damping(law: LinearSpringDashpot, wall: bool, dt: float, masses) -> float:
    """g of gamma = g sqrt(m12 K): seed 001 Eq. 16, or (damping_calibration "discrete") the g whose
    velocity-Verlet collision at this dt has restitution eta, for the pair of two particles of the
    median mass m (m12 = m/2; wall: m12 = m)."""
    k, eta = (law.stiffness_wall, law.restitution_wall) if wall else (law.stiffness, law.restitution)
    g = linear_damping_factor(eta)
    if law.damping_calibration == "continuous":
        return g
    m = float(np.median(masses))
    m12 = m if wall else 0.5 * m
    return calibrated_damping_factor(eta, dt * math.sqrt(k / m12), g)


def _law(law, wall: bool, config: DEMConfig) -> list:
    if isinstance(law, LinearSpringDashpot):
        k = law.stiffness_wall if wall else law.stiffness
        g = linear_damping(law, wall, config.dt, config.masses())
        return [k, g, law.tangential_stiffness_ratio, law.tangential_damping_ratio, 0.0]
    if isinstance(law, GranularHooke):
        sfx = "_wall" if wall else ""
        return [getattr(law, "k_n" + sfx), getattr(law, "k_t" + sfx), getattr(law, "gamma_n" + sfx),
                getattr(law, "gamma_t" + sfx), 1.0 if law.damping_per_unit_mass else 0.0]
    if isinstance(law, HertzMindlin):
        e_star, g_star = law.effective_moduli(wall)
        e = law.restitution_wall if wall else law.restitution
        c = exact_damping_coefficient(e) if law.damping_calibration == "exact" else liggghts_damping_coefficient(e)
        return [e_star, g_star, c, 0.0, 0.0]
    raise TypeError(type(law).__name__)


def _friction(fr, wall: bool) -> list:
    if fr is None:
        return [0.0] * 6
    if isinstance(fr, CoulombFriction):
        return [fr.mu_wall if wall else fr.mu, 0, 0, 0, 0, 0]
    if isinstance(fr, FrictionDSHF):
        src = fr.wall if (wall and fr.wall is not None) else fr
        return [src.mu_stick, src.mu_glide, src.mu_limit, src.v_glide, src.v_limit, src.slope_limit]
    raise TypeError(type(fr).__name__)


def pack(config: DEMConfig) -> tuple[np.ndarray, np.ndarray]:
    """(pp, pw) float64 vectors of length SIZE."""
    out = []
    for wall in (False, True):
        vec = np.zeros(SIZE)
        vec[0:5] = _law(config.contact, wall, config)
        vec[5:11] = _friction(config.friction, wall)
        if config.rolling is not None:
            vec[11] = config.rolling.mu_r_wall if wall else config.rolling.mu_r
        if config.cohesion is not None:
            c = config.cohesion
            vec[12] = c.surface_tension * math.cos(c.contact_angle)
            vec[13] = c.bridge_volume
            vec[14] = c.rupture_distance()
        out.append(vec)
    return out[0], out[1]
