"""A mesh recipe as plain data: what outline to draw, how to sweep it, where each tag lies.

The family modules (``slot``, ``conical``) turn a geometry into a
:class:`Layout`; ``occ_model`` turns any layout into a gmsh model.  Keeping
the recipe free of gmsh lets it be read, tested and reused (the cell
estimate integrates over the same half profile) without a mesher.

Bed coordinates are (h, y, z): h horizontal (x, or r for the axisymmetric
half plane), y the depth / second horizontal direction, z vertical.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from meshes.profile import TaperedProfile


def extrusion_layers(depth: float, cell_size: float) -> int:
    """Number of layers across an extruded depth: the fewest no thicker than the cell size."""
    return max(1, math.ceil(depth / cell_size - 1e-9))


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in bed coordinates; ``y`` is ignored for planar meshes."""

    h: tuple[float, float]
    z: tuple[float, float]
    y: tuple[float, float] = (0.0, 0.0)

    def gmsh_bounds(self, tdim: int, eps: float) -> tuple[float, ...]:
        """(xmin, ymin, zmin, xmax, ymax, zmax) in gmsh coordinates, widened by eps.

        Planar meshes live in gmsh's x-y plane as (h, z, 0); 3D meshes as (h, y, z).
        """
        if tdim == 2:
            lo, hi = (self.h[0], self.z[0], 0.0), (self.h[1], self.z[1], 0.0)
        else:
            lo, hi = (self.h[0], self.y[0], self.z[0]), (self.h[1], self.y[1], self.z[1])
        return tuple(v - eps for v in lo) + tuple(v + eps for v in hi)


@dataclass(frozen=True)
class Layout:
    """Everything needed to mesh one geometry in one kind.

    outline:   closed polygon in the (h, z) section, counter-clockwise.
    sweep:     "none" (planar cells), "extrude" (along +y by ``depth`` in
               ``layers`` structured layers of prisms, each split into three
               tetrahedra) or "revolve" (a full turn about the z axis).
    regions:   (tag, Box) pairs: a boundary piece lying inside a box gets its
               tag; every other boundary piece is a wall.
    refine:    boundary pieces inside this box attract the inlet refinement.
    profile:   the right half of the section (for estimates and tolerances).
    measure_factor, revolved:  the measure of the (unswept or revolved) domain is
               measure_factor * integral over the half section of (h if revolved else 1) dA:
               2 for a mirrored section, 1 for a half plane, 2 pi for a revolved one.
    """

    outline: tuple[tuple[float, float], ...]
    sweep: str
    depth: float
    layers: int
    regions: tuple[tuple[int, Box], ...]
    refine: Box
    profile: TaperedProfile
    measure_factor: float
    revolved: bool

    @property
    def tdim(self) -> int:
        """Topological dimension of the cells."""
        return 2 if self.sweep == "none" else 3

    @property
    def tolerance(self) -> float:
        """Geometric tolerance for locating boundary pieces in boxes (m)."""
        return 1e-6 * self.profile.size_scale()

    def embed(self, h: float, z: float) -> tuple[float, float, float]:
        """gmsh coordinates of the section point (h, z): (h, z, 0) if planar, else (h, 0, z)."""
        return (h, z, 0.0) if self.sweep == "none" else (h, 0.0, z)
