"""Pack the typed parameters into the two float vectors the kernels read (layout in
dem/kernel_template.py): pp for particle-particle contacts, pw for particle-wall contacts."""
from __future__ import annotations

import math

import numpy as np

from dem.contact_hertz import exact_damping_coefficient, liggghts_damping_coefficient
from dem.contact_linear import linear_damping_factor
from dem.params import (CoulombFriction, DEMConfig, FrictionDSHF, GranularHooke, HertzMindlin,
                        LinearSpringDashpot)

SIZE = 16


def _law(law, wall: bool) -> list:
    if isinstance(law, LinearSpringDashpot):
        k, eta = (law.stiffness_wall, law.restitution_wall) if wall else (law.stiffness, law.restitution)
        return [k, linear_damping_factor(eta), law.tangential_stiffness_ratio, law.tangential_damping_ratio, 0.0]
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
        vec[0:5] = _law(config.contact, wall)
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
