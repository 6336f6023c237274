"""Quantities derived from a scene, printed by `spoutbed check` (each with its formula)."""
import math
from dataclasses import dataclass

import numpy as np

from meshes.build import estimate_cells

from .meshing import geometry_of, inlet_size, mesh_spec_of

G = 9.81


@dataclass(frozen=True)
class Derived:
    label: str
    value: float
    unit: str
    note: str = ""


def particle_volume(d):
    return math.pi * d ** 3 / 6.0


def cross_section(scene, z):
    """Horizontal cross-section area of the column at height z (m2); z >= 0, a number or an array
    (one call for all heights: the geometry's width_at/diameter_at take arrays)."""
    geo, g = geometry_of(scene), scene.geometry
    if g.family == "slot":
        return np.asarray(geo.width_at(z)) * g.depth
    return math.pi / 4.0 * np.asarray(geo.diameter_at(z)) ** 2


def volume_below(scene, height, n=4001):
    """Column volume between the inlet plane and `height` (m3), by the trapezoid rule on n points."""
    z = np.linspace(0.0, height, n)
    return float(np.trapz(cross_section(scene, z), z))


def bed_height_for(scene, count, fraction):
    """Height H0 whose column volume holds `count` particles at solids fraction `fraction` (bisection)."""
    target = count * particle_volume(scene.particles.diameter) / fraction
    lo, hi = 0.0, scene.geometry.height
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if volume_below(scene, mid, 801) < target else (lo, mid)
    return 0.5 * (lo + hi)


def inlet_area(scene):
    g = scene.geometry
    return g.inlet_width * g.depth if g.family == "slot" else math.pi / 4.0 * g.inlet_diameter ** 2


def hydraulic_diameter(scene):
    """4 A / P of the inlet (seed 001 section 3.5: 4A/2p = 0.01125 m for the 9 x 15 mm slot)."""
    g = scene.geometry
    if g.family == "slot":
        return 2.0 * g.inlet_width * g.depth / (g.inlet_width + g.depth)
    return g.inlet_diameter


def top_area(scene):
    g = scene.geometry
    return g.width * g.depth if g.family == "slot" else math.pi / 4.0 * g.column_diameter ** 2


def derived_quantities(scene):
    p, gas, op = scene.particles, scene.gas, scene.operating
    vp = particle_volume(p.diameter)
    mp = p.density * vp
    rows = [Derived("particle mass", mp, "kg", "rho_p pi d_p^3 / 6")]
    if p.count is not None:
        count, how = p.count, "given"
    else:
        count = int(round(p.static_fraction * volume_below(scene, p.bed_height) / vp))
        how = f"bed_height x static_fraction {p.static_fraction}"
    rows.append(Derived("particles", count, "-", how))
    rows.append(Derived("bed mass", count * mp, "kg", "particles x particle mass"))
    if p.bed_height is not None:
        frac = count * vp / volume_below(scene, p.bed_height)
        rows.append(Derived("static bed height H0", p.bed_height, "m", f"given; solids fraction {frac:.3f}"))
    else:
        rows.append(Derived("static bed height H0", bed_height_for(scene, count, p.static_fraction), "m",
                            f"from count at solids fraction {p.static_fraction}"))
    u_sup = op.inlet_velocity * inlet_area(scene) / top_area(scene)
    rows.append(Derived("superficial velocity U", u_sup, "m/s", "inlet velocity x inlet area / column area"))
    dh = hydraulic_diameter(scene)
    rows.append(Derived("inlet hydraulic diameter", dh, "m", "4 A / P"))
    rows.append(Derived("inlet Reynolds number", gas.density * op.inlet_velocity * dh / gas.viscosity, "-",
                        "rho_g U_in D_h / mu_g"))
    rows.append(Derived("particle Reynolds number at inlet", gas.density * op.inlet_velocity * p.diameter
                        / gas.viscosity, "-", "rho_g U_in d_p / mu_g"))
    umf = math.sqrt(p.diameter * (p.density - gas.density) * G / (24.5 * gas.density))
    rows.append(Derived("minimum fluidisation velocity", umf, "m/s", "seed 003 Eq. 6 (Re > 1000 limit)"))
    spec = mesh_spec_of(scene)
    rows.append(Derived("cell size d_m", spec.cell_size, "m", f"mesh_ratio {scene.numerics.mesh_ratio} x d_p"))
    rows.append(Derived("inlet cell size", spec.inlet_cell_size, "m",
                        f"inlet {inlet_size(scene)} m / inlet_cells {scene.numerics.inlet_cells}"))
    rows.append(Derived("estimated cells", estimate_cells(geometry_of(scene), spec), "-", f"{spec.kind} mesh"))
    rows.extend(dem_step_rows(scene, count))
    return rows


def dem_step_rows(scene, count):
    """DEM contact time and the step as a fraction of it (empty when no DEM contact law is chosen),
    after the parcels' count and diameter under coarse-graining (``count``: the scene's particles)."""
    from .dem_params import coarse_graining, time_step_info  # the DEM layer's formula, one place
    from .effects import for_model
    info = time_step_info(scene)
    if info is None:
        return []
    grain = coarse_graining(for_model(scene.effects, "dem"))
    parcels = [] if grain is None else _parcel_rows(scene, count, grain.factor)
    return parcels + [Derived(info.kind, info.critical, "s", "two equal parcels" if parcels else "two equal particles"),
            Derived("DEM step / " + info.kind, info.fraction, "-",
                    f"dt_dem {scene.numerics.dt_dem} s; accepted up to {info.max_fraction:g}")]


def _parcel_rows(scene, n, s):
    """The DEM's parcels standing for ``n`` particles under coarse-graining (dem.coarse_graining):
    their count and diameter."""
    from dem.coarse_graining import parcel_count
    return [Derived("DEM parcels", parcel_count(n, s), "-", f"round(particles / s^3), s = {s:g}"),
            Derived("parcel diameter", s * scene.particles.diameter, "m", "s d_p")]
