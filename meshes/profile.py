"""The outline shared by both bed families: a column standing on a taper.

A slot bed (cut in the x-z plane) and a conical bed (cut in the r-z half
plane) have the same right-hand outline:

          0,H +--------------+ R,H        outlet
              |              |
              |              |            column
              |              + R,h_t      top of the taper
              |             /
              |           /               taper (V or cone; flat if h_t = 0)
          0,0 +-----+ r_i,0               inlet orifice, z = 0
              |     |                     optional inlet channel
        0,-L  +-----+ r_i,-L              inlet boundary when L > 0

The slot mirrors it about x = 0; the cone keeps the axis r = 0 as a
boundary.  Everything here is plain geometry on (horizontal, z) pairs, shared by meshes
(SlotGeometry, ConicalGeometry) and studies.runs.dem_bed (the V-base column of settle_slot_bed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def taper_height(half_width: float, inlet_half_width: float, included_angle: float) -> float:
    """Height of a V or cone of the given included angle from r_i out to R."""
    return (half_width - inlet_half_width) / math.tan(math.radians(included_angle) / 2.0)


@dataclass(frozen=True)
class TaperedProfile:
    """Right half of a column on a taper, in (horizontal, z) coordinates.

    Attributes are in metres: ``half_width`` R of the column,
    ``inlet_half_width`` r_i of the orifice, ``taper_height`` h_t (0 for a
    flat floor), ``height`` H of the top and ``inlet_length`` L of the
    channel below z = 0.
    """

    half_width: float
    inlet_half_width: float
    taper_height: float
    height: float
    inlet_length: float

    @property
    def z_bottom(self) -> float:
        """Height of the inlet boundary: -L with a channel, else 0."""
        return -self.inlet_length

    def wall_chain(self) -> list[tuple[float, float]]:
        """Vertices from the inlet corner (r_i, z_bottom) up to the top corner (R, H)."""
        chain = [(self.inlet_half_width, self.z_bottom)]
        if self.inlet_length > 0.0:
            chain.append((self.inlet_half_width, 0.0))
        chain.append((self.half_width, self.taper_height))
        chain.append((self.half_width, self.height))
        return chain

    def half_polygon(self) -> list[tuple[float, float]]:
        """Counter-clockwise half outline with the axis: inlet, walls, outlet, axis."""
        return [(0.0, self.z_bottom), *self.wall_chain(), (0.0, self.height)]

    def full_polygon(self) -> list[tuple[float, float]]:
        """Counter-clockwise outline mirrored about the axis (inlet edge last)."""
        chain = self.wall_chain()
        mirrored = [(-h, z) for h, z in reversed(chain)]
        return chain + mirrored

    def half_width_at(self, z):
        """Half width of the domain at height z (array-friendly); ValueError outside it."""
        z = np.asarray(z, dtype=float)
        if np.any(z < self.z_bottom) or np.any(z > self.height):
            raise ValueError(
                f"z: must lie in [{self.z_bottom}, {self.height}] (got {z.min()} .. {z.max()})"
            )
        if self.taper_height > 0.0:
            slope = (self.half_width - self.inlet_half_width) / self.taper_height
            taper = self.inlet_half_width + slope * np.clip(z, 0.0, None)
        else:
            taper = np.full_like(z, self.half_width)
        above = np.where(z >= self.taper_height, self.half_width, taper)
        result = np.where(z < 0.0, self.inlet_half_width, above)
        return float(result) if result.ndim == 0 else result

    def half_area(self) -> float:
        """Area of the half outline: column + trapezoidal taper + channel."""
        column = self.half_width * (self.height - self.taper_height)
        taper = 0.5 * (self.half_width + self.inlet_half_width) * self.taper_height
        channel = self.inlet_half_width * self.inlet_length
        return column + taper + channel

    def revolved_volume(self) -> float:
        """Volume of the half outline turned about the axis: cylinder + frustum + tube."""
        big, small = self.half_width, self.inlet_half_width
        cylinder = np.pi * big**2 * (self.height - self.taper_height)
        frustum = np.pi * self.taper_height / 3.0 * (big**2 + big * small + small**2)
        tube = np.pi * small**2 * self.inlet_length
        return float(cylinder + frustum + tube)

    def size_scale(self) -> float:
        """A length of the order of the whole domain (for geometric tolerances)."""
        return max(self.half_width, self.height + self.inlet_length)


def polygon_area(points) -> float:
    """Signed shoelace area of a polygon given as (n, 2) vertices (positive if CCW)."""
    p = np.asarray(points, dtype=float)
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
