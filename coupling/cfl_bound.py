"""The CFL bound of the coupled step: how many DEM sub-steps the next gas step may span.

The DEM runs at its own fixed step dt_DEM (its damping is built for it), so the gas step of
CFD-DEM is a whole number k of DEM steps, dt_gas = k dt_DEM with 1 <= k <= K (K =
CouplingParams.substeps, the scene's numerics.dt_gas / numerics.dt_dem). With a bound C_max
(CouplingParams.cfl_max) the loop (coupling.cfd_dem_loop.CfdDem) takes each gas step at

    k = min(K, floor(TARGET C_max / (s dt_DEM))),  at least 1,

s = CFL / dt of the last gas step (max |u| / h, 1/s), so that the step would meet TARGET C_max at
the last step's speed; a step whose CFL still exceeds C_max (the gas sped up) is taken again, the
particles not yet moved, with ``fewer`` sub-steps; at k = 1 above C_max the bound cannot be kept
and CflBoundExceeded is raised, the gas restored to the state before the step.
"""
from __future__ import annotations

import math

TARGET = 0.9
"""Fraction of C_max the predicted step aims at: a margin for a gas that speeds up between two
steps, so that few steps are taken twice."""


class CflBoundExceeded(FloatingPointError):
    """The gas CFL exceeds the bound even at one DEM sub-step per gas step."""

    def __init__(self, cfl: float, bound: float, dt: float, time: float):
        super().__init__(f"gas CFL {cfl:.3g} above the bound {bound:g} at t = {time:.6g} s even with one DEM "
                         f"sub-step of {dt:g} s per gas step")
        self.cfl, self.bound, self.dt, self.time = cfl, bound, dt, time


def substeps_for(cfl_per_second: float, dt_dem: float, bound: float, most: int) -> int:
    """k = min(most, floor(TARGET bound / (cfl_per_second dt_dem))), at least 1; ``most`` when the
    gas is at rest (cfl_per_second = 0, e.g. before the first step)."""
    if not cfl_per_second > 0.0:
        return most
    k = math.floor(TARGET * bound / (cfl_per_second * dt_dem))
    return max(1, min(most, k))


def fewer(k: int, cfl: float, bound: float) -> int:
    """Sub-steps for a step taken again after ``k`` of them gave ``cfl`` > ``bound``: the CFL
    scaled to TARGET bound, at least one fewer, at least 1."""
    return max(1, min(k - 1, math.floor(k * TARGET * bound / cfl)))
