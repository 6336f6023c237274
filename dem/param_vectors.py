"""Pack the typed parameters into the two float vectors the kernels read (layout in
dem/kernel_template.py): pp for particle-particle contacts, pw for particle-wall contacts. The
contact law packs its own p[0:5] (``pack`` of its module in dem.contact_laws)."""
from __future__ import annotations

import math

import numpy as np

from dem.contact_laws import law_module
from dem.params import CoulombFriction, DEMConfig, FrictionDSHF

SIZE = 16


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
        vec[0:5] = law_module(config.contact).pack(config.contact, wall, config)
        vec[5:11] = _friction(config.friction, wall)
        if config.rolling is not None:
            vec[11] = config.rolling.mu_r_wall if wall else config.rolling.mu_r
        if config.cohesion is not None:
            c = config.cohesion
            vec[12] = c.surface_tension * math.cos(c.theta)
            vec[13] = c.bridge_volume
            vec[14] = c.rupture_distance()
        out.append(vec)
    return out[0], out[1]
