"""Masses of the lightest contacts of a configuration (the laws' critical times) and of the median pair
(the pair their damping is calibrated for)."""
from __future__ import annotations

import numpy as np


def lightest_pair_mass(masses: np.ndarray) -> float:
    """m12 = m1 m2/(m1 + m2) of the two lightest particles (of one particle with itself if alone), kg."""
    m = np.sort(masses)
    return float(m[0] * m[1] / (m[0] + m[1])) if m.size > 1 else float(m[0] / 2.0)


def median_pair(config, wall: bool) -> tuple[float, float]:
    """(m12, R12) of the pair the damping is calibrated for: two particles of the median mass and the
    median radius (m/2, R/2), or one such particle against a wall of infinite mass and radius (m, R)."""
    m, r = float(np.median(config.masses())), float(np.median(config.radii))
    return (m, r) if wall else (0.5 * m, 0.5 * r)
