"""Physically impossible or implausible scenes, refused before anything is built (exit 2, one line
naming the key): each rule here ties a key to what the bed makes of it.

- particles.diameter: smaller than the orifice (a particle wider than the inlet blocks it), than the
  slot's depth (a pseudo-2D bed holds particles side by side) and than a fifth of the column's width;
  a diameter of 0.1 m or more is named as a likely unit slip (a value in millimetres given as metres);
- particles.density above the gas's (a bed that does not sink cannot be spouted) and at least
  MIN_SOLIDS_DENSITY (below it a value in g/cm3 given as kg/m3 is the likely reading);
- gas.viscosity at most MAX_GAS_VISCOSITY (gases are 1e-5 to 5e-5 Pa s; above it is a liquid or a
  unit slip);
- the bed of particles.count at particles.static_fraction below the column top;
- the estimated mesh within the machine's memory, at MEMORY_PER_CELL per cell of the model (measured
  on this project's runs: peak resident memory less the 0.3 GB of the libraries, over the cells; the
  TFM's direct solver about 35 kB per cell at 11,668 cells, the CFD-DEM's gas about 40 kB per cell
  with its particles) plus MEMORY_PER_PARTICLE for CFD-DEM.
"""
from __future__ import annotations

import os

from ..errors import SceneError

MAX_GAS_VISCOSITY = 1e-3
"""Pa s; air is 1.8e-5."""

MIN_SOLIDS_DENSITY = 10.0
"""kg/m3; the lightest spouted solids (expanded polystyrene beads) are about 15-30, glass 2,500:
2.5 is glass in g/cm3."""

MEMORY_PER_CELL = {"tfm": 60e3, "dem": 60e3}
"""Bytes per mesh cell, with a margin of 1.5 over the figures of the module docstring."""

MEMORY_PER_PARTICLE = 4e3
"""Bytes per DEM particle (state, contact history, neighbour lists; 175,800 particles on 11,668 cells
peaked at 1.0 GB)."""

MEMORY_BASE = 0.3e9
"""Bytes of the libraries (dolfinx, PETSc, numba) before the first cell."""


def check_plausible(scene, models):
    """SceneError naming the first key that makes the scene impossible (module docstring)."""
    _check_particle_size(scene)
    p, gas = scene.particles, scene.gas
    if p.density <= gas.density:
        raise SceneError("particles.density", f"must exceed the gas density gas.density ({gas.density:g} kg/m3): "
                         "a bed that does not sink cannot be spouted", p.density)
    if p.density < MIN_SOLIDS_DENSITY:
        raise SceneError("particles.density", f"must be at least {MIN_SOLIDS_DENSITY:g} kg/m3 for a granular solid; "
                         f"{p.density:g} kg/m3 looks like g/cm3 ({p.density:g} g/cm3 = {p.density * 1e3:g} kg/m3)",
                         p.density)
    if gas.viscosity > MAX_GAS_VISCOSITY:
        raise SceneError("gas.viscosity", f"must be at most {MAX_GAS_VISCOSITY:g} Pa s for a gas (air: 1.8e-5 Pa s)",
                         gas.viscosity)
    _check_bed_in_column(scene)
    _check_memory(scene, models)


def _unit_hint(d):
    return f"; {d:g} m looks like millimetres ({d:g} mm = {d * 1e-3:g} m)" if d >= 0.1 else ""


def _check_particle_size(scene):
    g, d = scene.geometry, scene.particles.diameter
    inlet = g.inlet_width if g.family == "slot" else g.inlet_diameter
    if d > inlet:
        raise SceneError("particles.diameter", f"must not exceed the inlet ({inlet:g} m): a particle wider than the "
                         "orifice blocks it" + _unit_hint(d), d)
    width = g.width if g.family == "slot" else g.column_diameter
    if d > width / 5.0:
        raise SceneError("particles.diameter", f"must be at most a fifth of the column width ({width:g} m)"
                         + _unit_hint(d), d)
    if g.family == "slot" and g.depth is not None and d >= g.depth:
        raise SceneError("particles.diameter", f"must be below the slot depth geometry.depth ({g.depth:g} m)"
                         + _unit_hint(d), d)


def _check_bed_in_column(scene):
    p, g = scene.particles, scene.geometry
    if p.count is None:
        return
    from .derived import particle_volume, volume_below
    bed = p.count * particle_volume(p.diameter) / p.static_fraction
    column = volume_below(scene, g.height, 801)
    if bed >= column:
        raise SceneError("particles.count", f"{p.count} particles at packing {p.static_fraction:g} fill "
                         f"{bed:.3g} m3, more than the column's {column:.3g} m3", p.count)


def physical_memory() -> float:
    """Bytes of this machine's memory."""
    return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


def _check_memory(scene, models):
    from meshes.build import estimate_cells
    from .meshing import geometry_of, mesh_spec_of
    cells = estimate_cells(geometry_of(scene), mesh_spec_of(scene))
    particles = scene.particles.count or 0
    available = physical_memory()
    for model in models:
        need = MEMORY_BASE + cells * MEMORY_PER_CELL[model] + (particles * MEMORY_PER_PARTICLE if model == "dem" else 0)
        if need > available:
            raise SceneError("numerics.mesh_ratio", f"gives about {cells:,} cells, which need about {need / 1e9:.3g} GB "
                             f"for model '{model}' against the machine's {available / 1e9:.3g} GB; raise it",
                             scene.numerics.mesh_ratio)
