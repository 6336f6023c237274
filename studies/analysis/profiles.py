"""Profiles and characteristic numbers of a spouted bed from one result Dataset (studies/outputs/results.py).

What seed 002 (Figs. 2 and 3) and seed 001 (Figs. 9, 10 and 13) plot, and what their text reads off:
- axial profiles on the spout axis x = 0: vertical solids velocity v_z(z) and hold-up alpha_s(z);
- radial profiles v_z(x) and speed |v|(x) at a height given as z (m), z/W or H/H0;
- fountain height: z where the axial v_z crosses zero above the bed (seed 001 section 4.2: "z at
  which v_z = 0", 135 mm measured);
- spout boundary, diameter and lateral centre (whether the spout stands over the orifice); maximum
  spout velocity (about 1 m/s measured, seed 001 section 4.2);
- granular temperature Theta on the axis and across the bed when the run carries it (seed 001 Fig. 13).

Every profile is an xarray.DataArray with ``units`` and ``long_name``; scalars are floats in SI units
named in each docstring. Interpolation is linear throughout.
"""
import math
import re

import numpy as np
import xarray as xr

from ..outputs import runs
from ..errors import SceneError

HEIGHT_KINDS = ("z", "z/W", "H/H0")
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
ALPHA_MIN = 1e-4   # below this solids fraction a cell holds no solids: its velocity is not a solids velocity


# ---- heights -----------------------------------------------------------------------------------

def parse_height(text: str):
    """``'z=0.0304'``, ``'z=30.4 mm'``, ``'z/W=0.2'`` or ``'H/H0=0.3'`` -> (kind, value); z in m."""
    m = re.fullmatch(r"\s*(z|z/W|H/H0)\s*=\s*([-+0-9.eE]+)\s*(m|cm|mm)?\s*", text)
    if not m:
        raise SceneError("height", "must look like z=0.03, z=30 mm, z/W=0.2 or H/H0=0.3", text)
    kind, value, unit = m.group(1), float(m.group(2)), m.group(3)
    if unit and kind != "z":
        raise SceneError("height", f"{kind} is a ratio and takes no unit", text)
    return kind, value * LENGTH_UNITS[unit or "m"]


def height_z(ds, height) -> float:
    """Height z (m) above the inlet plane of (kind, value): z itself, z = (z/W) W with W the column
    width (geometry.width, or column_diameter for conical beds), or z = (H/H0) H0 with H0 the static
    bed height (particles.bed_height). Seed 002 Fig. 3 heights 3.04 ... 9.12 cm are z/W = 0.2 ... 0.6
    with W = 152 mm; the yue2020 data are at H/H0 = 0.15 ... 0.80 with H0 = 0.200 m."""
    kind, value = parse_height(height) if isinstance(height, str) else height
    if kind == "z":
        return float(value)
    if kind == "z/W":
        return float(value) * runs.column_width(ds)
    return float(value) * runs.bed_height(ds)


def height_label(height) -> str:
    kind, value = parse_height(height) if isinstance(height, str) else height
    return f"z = {value * 100:.3g} cm" if kind == "z" else f"{kind} = {value:g}"


# ---- interpolation helpers ---------------------------------------------------------------------

def _annotate(values, dims, coords, units, long_name):
    return xr.DataArray(values, dims=dims, coords=coords, attrs={"units": units, "long_name": long_name})


def on_axis(ds, name) -> xr.DataArray:
    """Field `name` (a variable name, or a (z, x) DataArray such as `speed`) on the spout axis x = 0
    as a function of z. Slot beds: linear interpolation between the two cell-centre columns astride
    x = 0; axisymmetric beds: the innermost column (r = h/2), since d/dr vanishes on the axis."""
    field = ds[name] if isinstance(name, str) else name
    x = ds["x"].values
    if runs.is_axisymmetric(ds) or x.min() >= 0.0 or x.max() <= 0.0:
        prof = field.isel(x=int(np.argmin(np.abs(x))))
    else:
        prof = field.interp(x=0.0)
    return _annotate(prof.values, ("z",), {"z": ds["z"]}, field.attrs["units"],
                     field.attrs["long_name"] + " on the spout axis x = 0")


def at_height(ds, name, z: float) -> xr.DataArray:
    """Field `name` (a variable name, or a (z, x) DataArray such as `speed`) across the bed at
    height z (m), linear in z between the averaging-grid rows."""
    field = ds[name] if isinstance(name, str) else name
    zs = ds["z"].values
    if not zs.min() <= z <= zs.max():
        raise SceneError("height", f"must lie within the averaging grid, z in [{zs.min():.4g}, {zs.max():.4g}] m",
                         z)
    prof = field.interp(z=z)
    return _annotate(prof.values, ("x",), {"x": ds["x"]}, field.attrs["units"],
                     field.attrs["long_name"] + f" at z = {z:.4g} m")


def speed(ds) -> xr.DataArray:
    """Solids speed |v| = sqrt(v_x^2 + v_z^2) (m/s) of the time-averaged velocity components. The
    results carry averaged components, so this is |<v>|, not <|v|> (the two differ where the motion
    fluctuates; the yue2020 PIV speeds are of the averaged vectors, Yue et al. 2020)."""
    vx, vz = ds["solids_velocity_x"], ds["solids_velocity_z"]
    return _annotate(np.hypot(vx.values, vz.values), vx.dims, {d: ds[d] for d in vx.dims}, "m/s",
                     "time-averaged solids speed |v|")


# ---- the profiles of seed 002 Figs. 2-3 and seed 001 Figs. 9-10 --------------------------------

def axial_velocity(ds) -> xr.DataArray:
    """Vertical solids velocity v_z (m/s) on the axis against z (seed 002 Fig. 2a, seed 001 Fig. 9)."""
    return on_axis(ds, "solids_velocity_z")


def axial_holdup(ds) -> xr.DataArray:
    """Solids hold-up alpha_s (-) on the axis against z (seed 002 Fig. 2b, seed 001 Fig. 6)."""
    return on_axis(ds, "solids_fraction")


def radial_velocity(ds, z: float) -> xr.DataArray:
    """v_z (m/s) against x at height z (seed 002 Fig. 3, seed 001 Fig. 10)."""
    return at_height(ds, "solids_velocity_z", z)


def radial_speed(ds, z: float) -> xr.DataArray:
    """|v| (m/s) against x at height z (the quantity of the yue2020 PIV data)."""
    return at_height(ds, speed(ds), z)


def granular_temperature_axis(ds):
    """Theta (m2/s2) on the axis against z, or None when the run carries no granular temperature."""
    return on_axis(ds, "granular_temperature") if "granular_temperature" in ds else None


def granular_temperature_at(ds, z: float):
    """Theta (m2/s2) against x at height z, or None when the run carries no granular temperature."""
    return at_height(ds, "granular_temperature", z) if "granular_temperature" in ds else None


# ---- characteristic numbers ---------------------------------------------------------------------

def first_crossing(coord, values, level=0.0, rising=False, start=None) -> float:
    """First coordinate at or after `start` where `values` cross `level` (falling: from > level to
    <= level; rising: from < level to >= level), linearly interpolated between the two bracketing
    points: c = c_i + (level - f_i) (c_{i+1} - c_i) / (f_{i+1} - f_i). NaN when there is none."""
    c, f = np.asarray(coord, float), np.asarray(values, float)
    sign = -1.0 if rising else 1.0
    g = sign * (f - level)               # a falling crossing of g through 0 in both cases
    for i in range(len(c) - 1):
        if start is not None and c[i + 1] < start:
            continue
        if g[i] > 0.0 >= g[i + 1]:
            return float(c[i] + g[i] * (c[i + 1] - c[i]) / (g[i] - g[i + 1]))
    return math.nan


def _axis_velocity_of_solids(ds):
    """Axial v_z with cells without solids (alpha_s < ALPHA_MIN, or NaN) set to 0: where solids
    vanish before v_z reaches zero, the fountain ends at the first empty cell."""
    v, a = axial_velocity(ds).values, axial_holdup(ds).values
    return np.where(np.isfinite(v) & np.isfinite(a) & (a >= ALPHA_MIN), v, 0.0)


def fountain_height(ds, above=None) -> float:
    """Fountain height (m above the inlet plane): the first z at or above `above` (default the
    static bed height H0) where the axial solids v_z falls through zero, linearly interpolated
    (seed 001 section 4.2: z at which v_z = 0; 135 mm measured for zhao2008-slot). NaN when the
    axial v_z is not positive at `above` (no spout through the bed) or never falls to zero."""
    z = axial_velocity(ds)["z"].values
    v = _axis_velocity_of_solids(ds)
    above = runs.bed_height(ds) if above is None else above
    if np.interp(above, z, v) <= 0.0:
        return math.nan
    return first_crossing(z, v, 0.0, rising=False, start=above)


def max_spout_velocity(ds):
    """(v_max in m/s, z in m): the largest axial solids v_z over cells that hold solids and the
    height where it occurs (seed 001 section 4.2: about 1 m/s measured)."""
    z = axial_velocity(ds)["z"].values
    v = _axis_velocity_of_solids(ds)
    i = int(np.argmax(v))
    return float(v[i]), float(z[i])


def _outward(ds, prof, side, origin=0.0):
    """(distance from x = origin in m, values) along one side of it, starting at it."""
    x = ds["x"].values
    at_origin = (float(np.interp(origin, x, prof)) if x.min() < origin < x.max()
                 else float(prof[np.argmin(np.abs(x - origin))]))
    keep = x > origin if side > 0 else x < origin
    order = np.argsort(np.abs(x[keep] - origin))
    return np.r_[0.0, np.abs(x[keep] - origin)[order]], np.r_[at_origin, prof[keep][order]]


def spout_boundary(ds, z: float, criterion: str = "velocity", centre: float = 0.0):
    """(x_left, x_right) in m: the spout edges at height z, moving out from x = centre (the axis by
    default; spout_width_mid_bed starts from the spout's own centre, spout_centre).

    criterion 'velocity': the first |x - centre| where v_z falls through zero (upward spout, downward
    annulus; seed 001 section 1 and Fig. 10), or the last grid point with a value when the upward
    stream runs on to the wall. criterion 'fraction': the first |x - centre| where
    alpha_s rises through the mid-value (alpha_s(centre, z) + max_x alpha_s(x, z)) / 2 between the
    dilute spout and the densest annulus at that height. Axisymmetric runs have no left side:
    x_left = -x_right."""
    if criterion == "velocity":
        prof, level, rising = radial_velocity(ds, z).values, 0.0, False
    elif criterion == "fraction":
        prof = at_height(ds, "solids_fraction", z).values
        at_centre = _outward(ds, prof, +1, centre)[1][0]
        level, rising = 0.5 * (at_centre + np.nanmax(prof)), True
    else:
        raise SceneError("criterion", "must be 'velocity' or 'fraction'", criterion)
    edge = _edge if criterion == "velocity" else first_crossing
    right = centre + edge(*_outward(ds, prof, +1, centre), level, rising)
    if runs.is_axisymmetric(ds) or ds["x"].values.min() >= 0.0:
        return -right, right
    left = centre - edge(*_outward(ds, prof, -1, centre), level, rising)
    return left, right


def _edge(distance, values, level, rising):
    """The spout's edge along one side: first_crossing, or, where the upward stream runs on to the
    last point with a value (the wall inside the bed: a jet attached to the base; where the solids
    end above it), that last point."""
    found = first_crossing(distance, values, level, rising)
    finite = np.flatnonzero(np.isfinite(values))
    if math.isnan(found) and finite.size and values[finite[-1]] > level:
        return float(distance[finite[-1]])
    return found


def spout_diameter(ds, z: float, criterion: str = "velocity", centre: float = 0.0) -> float:
    """Spout width (slot) or diameter (conical) D_s = x_right - x_left (m) at height z, measured out
    from x = centre (see spout_boundary)."""
    left, right = spout_boundary(ds, z, criterion, centre)
    return right - left


def spout_width_mid_bed(ds, criterion: str = "velocity", centre: float | None = None):
    """(D_s, z) in m: the spout width (slot) or diameter (conical) at half the static bed height H0
    (studies.outputs.runs.bed_height), one number to set runs side by side (seed 001 section 4.1: the
    spout widens up the bed, so a fixed fraction of the bed rather than a fixed height). Measured out
    from the spout's own centre there (spout_centre; the axis when no solids rise), so that a spout
    standing beside the axis still has its width (up to the wall's last grid point when it leans on
    it); for a spout over the orifice the edges are those found from the axis. ``centre``: that
    centre when the caller has it (spout_centre_mid_bed)."""
    z = 0.5 * runs.bed_height(ds)
    centre = spout_centre(ds, z) if centre is None else centre
    return spout_diameter(ds, z, criterion, centre if np.isfinite(centre) else 0.0), z


def spout_centre(ds, z: float) -> float:
    """x_c (m): the lateral centre of the upward solids flux at height z,
    x_c = sum x alpha_s max(v_z, 0) / sum alpha_s max(v_z, 0) over the averaging grid's row.

    On a symmetric spout x_c = 0; a spout that leans or has attached to one wall of the base has
    |x_c| of the order of its own width, and then the profiles on the axis x = 0 (the measured ones)
    do not describe it (studies.analysis.comparability flags it). Axisymmetric runs: 0 by construction.
    NaN when no solids rise at z."""
    if runs.is_axisymmetric(ds) or ds["x"].values.min() >= 0.0:
        return 0.0
    v = np.nan_to_num(radial_velocity(ds, z).values, nan=0.0)
    a = np.nan_to_num(at_height(ds, "solids_fraction", z).values, nan=0.0)
    flux = np.where(a >= ALPHA_MIN, a * np.maximum(v, 0.0), 0.0)
    total = flux.sum()
    return float((ds["x"].values * flux).sum() / total) if total > 0.0 else math.nan


def spout_centre_mid_bed(ds):
    """(x_c, z) in m: spout_centre at half the static bed height H0, where spout_width_mid_bed is read."""
    z = 0.5 * runs.bed_height(ds)
    return spout_centre(ds, z), z


def spout_diameter_profile(ds, z_values, criterion: str = "velocity") -> xr.DataArray:
    """D_s(z) (m) at the heights `z_values` (m); seed 001 section 4.1: it grows up the bed."""
    z_values = np.asarray(z_values, float)
    d = [spout_diameter(ds, z, criterion) for z in z_values]
    return _annotate(np.array(d), ("z",), {"z": ("z", z_values, {"units": "m"})}, "m",
                     f"spout diameter ({criterion} criterion)")
