"""The particle state a run carries and saves (arrays in SI units)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class ParticleState:
    """x, v, w: (N, 3) m, m/s, rad/s; radius (N,) m; mass (N,) kg; ids (N,) original indices;
    time s; step; removed: particles that left through the outlet so far.
    Contact history (per-particle fixed-width slots: neighbour ids + tangential springs, carried
    across neighbour-list rebuilds) lives in dem.neighbour_cells.NeighbourList and is saved with
    the state by dem.checkpoint."""
    x: np.ndarray
    v: np.ndarray
    w: np.ndarray
    radius: np.ndarray
    mass: np.ndarray
    ids: np.ndarray
    time: float = 0.0
    step: int = 0
    removed: int = 0

    @property
    def n(self) -> int:
        return int(self.x.shape[0])
