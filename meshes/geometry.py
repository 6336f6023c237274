"""Bed geometries and mesh resolution, as validated value objects.

Coordinates: z is vertical with z = 0 at the inlet plane (the floor, or the
apex of the V / cone where the orifice opens); x is horizontal and centred
on the axis.  An optional inlet channel of length ``inlet_length`` runs
from z = -inlet_length up to z = 0.  All lengths are in metres and angles
in degrees.  Every constructor refuses nonsense with a ValueError that
starts with the offending field name.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

from meshes.profile import TaperedProfile, taper_height

KINDS = ("2d", "3d", "axisymmetric")
SLOT_BASES = ("flat", "v")


def _require(ok: bool, field: str, rule: str, detail: str) -> None:
    """Raise ``ValueError("field: rule (detail)")`` unless ``ok``."""
    if not ok:
        raise ValueError(f"{field}: {rule} ({detail})")


def _require_positive(obj, *fields: str) -> None:
    """Each named attribute must be a finite number > 0."""
    for name in fields:
        value = getattr(obj, name)
        _require(_is_number(value) and math.isfinite(value) and value > 0,
                 name, "must be a finite number > 0", f"got {value!r}")


def _require_non_negative(obj, name: str) -> None:
    """The named attribute must be a finite number >= 0."""
    value = getattr(obj, name)
    _require(_is_number(value) and math.isfinite(value) and value >= 0,
             name, "must be a finite number >= 0", f"got {value!r}")


def _require_angle(obj, name: str) -> None:
    """The named attribute must be an included angle strictly inside (0, 180) degrees."""
    value = getattr(obj, name)
    _require(_is_number(value) and 0.0 < value < 180.0,
             name, "must lie strictly between 0 and 180 degrees", f"got {value!r}")


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


@dataclass(frozen=True)
class SlotGeometry:
    """Pseudo-2D rectangular column (x-z section, thickness ``depth`` in y), flat or V base."""

    width: float
    height: float
    depth: float
    inlet_width: float
    base: str = "flat"
    base_angle: float = 60.0
    inlet_length: float = 0.0

    def __post_init__(self):
        _require_positive(self, "width", "height", "depth", "inlet_width")
        _require_non_negative(self, "inlet_length")
        _require(self.inlet_width < self.width, "inlet_width", "must be < width",
                 f"{self.inlet_width} >= {self.width}")
        _require(self.base in SLOT_BASES, "base", f"must be one of {SLOT_BASES}",
                 f"got {self.base!r}")
        if self.base == "v":
            _require_angle(self, "base_angle")
        _require(self.height > self.v_height(), "height",
                 "must exceed the V base height v_height()", f"{self.height} <= {self.v_height():.6g}")

    def v_height(self) -> float:
        """Height of the V base, (W - w_i)/2 / tan(angle/2); 0 for a flat base."""
        if self.base == "flat":
            return 0.0
        return taper_height(self.width / 2, self.inlet_width / 2, self.base_angle)

    def profile(self) -> TaperedProfile:
        """The right half of the x-z outline."""
        return TaperedProfile(self.width / 2, self.inlet_width / 2, self.v_height(),
                              self.height, self.inlet_length)

    def area(self) -> float:
        """Area of the x-z domain: W (H - h_v) + (W + w_i) h_v / 2 + w_i L."""
        return 2.0 * self.profile().half_area()

    def volume(self) -> float:
        """Volume of the pseudo-2D bed: area() * depth."""
        return self.area() * self.depth

    def width_at(self, z):
        """Width of the domain at height z (inlet_width inside the channel); array-friendly."""
        return 2.0 * self.profile().half_width_at(z)


@dataclass(frozen=True)
class ConicalGeometry:
    """Cylindrical column on a cone, with a round inlet orifice at the apex."""

    column_diameter: float
    height: float
    cone_angle: float
    inlet_diameter: float
    inlet_length: float = 0.0

    def __post_init__(self):
        _require_positive(self, "column_diameter", "height", "inlet_diameter")
        _require_non_negative(self, "inlet_length")
        _require_angle(self, "cone_angle")
        _require(self.inlet_diameter < self.column_diameter, "inlet_diameter",
                 "must be < column_diameter", f"{self.inlet_diameter} >= {self.column_diameter}")
        _require(self.height > self.cone_height(), "height",
                 "must exceed the cone height cone_height()", f"{self.height} <= {self.cone_height():.6g}")

    def cone_height(self) -> float:
        """Height of the cone, (D_c - D_i)/2 / tan(angle/2)."""
        return taper_height(self.column_diameter / 2, self.inlet_diameter / 2, self.cone_angle)

    def profile(self) -> TaperedProfile:
        """The r-z half-plane outline (axis at r = 0)."""
        return TaperedProfile(self.column_diameter / 2, self.inlet_diameter / 2, self.cone_height(),
                              self.height, self.inlet_length)

    def volume(self) -> float:
        """Volume: frustum pi h/3 (R^2 + R r + r^2) + cylinder pi R^2 (H - h_c) + tube pi r^2 L."""
        return self.profile().revolved_volume()

    def area(self) -> float:
        """Area of the r-z half plane: R (H - h_c) + (R + r) h_c / 2 + r L."""
        return self.profile().half_area()

    def diameter_at(self, z):
        """Diameter of the domain at height z (inlet_diameter inside the tube); array-friendly."""
        return 2.0 * self.profile().half_width_at(z)


@dataclass(frozen=True)
class MeshSpec:
    """Target resolution: ``cell_size`` far away, ``inlet_cell_size`` at the inlet.

    The size grows linearly from ``inlet_cell_size`` at the inlet to
    ``cell_size`` at distance ``refine_distance``.  ``kind`` is "2d" (planar,
    for the pseudo-2D slot), "3d" or "axisymmetric" (conical half plane).
    ``mirrored`` ("2d" only): the half x > 0 is meshed and its mirror image is the half x < 0, so
    the mesh is symmetric about the axis node for node (meshes.occ_model.draw).
    """

    cell_size: float
    inlet_cell_size: float
    refine_distance: float
    kind: str = "2d"
    mirrored: bool = False

    def __post_init__(self):
        _require_positive(self, "cell_size", "inlet_cell_size", "refine_distance")
        _require(self.inlet_cell_size <= self.cell_size, "inlet_cell_size", "must be <= cell_size",
                 f"{self.inlet_cell_size} > {self.cell_size}")
        _require(self.kind in KINDS, "kind", f"must be one of {KINDS}", f"got {self.kind!r}")
        _require(not self.mirrored or self.kind == "2d", "mirrored", "applies to planar ('2d') meshes only",
                 f"kind {self.kind!r}")

    @property
    def tdim(self) -> int:
        """Topological dimension of the cells: 3 for "3d", else 2."""
        return 3 if self.kind == "3d" else 2


def check_compatible(geometry, spec: MeshSpec) -> None:
    """Refuse geometry/kind pairs that have no mesh: slot x axisymmetric, cone x 2d."""
    if isinstance(geometry, SlotGeometry):
        _require(spec.kind in ("2d", "3d"), "kind", "a SlotGeometry meshes as '2d' or '3d'",
                 f"got {spec.kind!r}")
    elif isinstance(geometry, ConicalGeometry):
        _require(spec.kind in ("axisymmetric", "3d"), "kind",
                 "a ConicalGeometry meshes as 'axisymmetric' or '3d' (a planar conical-base bed is "
                 "a SlotGeometry with base='v')", f"got {spec.kind!r}")
    else:
        raise TypeError(f"geometry: expected SlotGeometry or ConicalGeometry, got {type(geometry).__name__}")
