"""Typed, validated parameters of the CFD-DEM gas solver and coupling (SI units throughout).

Frozen dataclasses that check themselves; a bad value raises ``ParameterError`` (meshes.parameter_fields,
a ValueError) naming the field, also as its attribute.
Engines take these, never files (``studies/`` turns scene keys into them).

Coordinates: the gas lives on a 2D planar x-z mesh (mesh coordinate 0 = x, 1 = z, gravity along
-z); particles are 3D (x, y, z) with y across the depth of the pseudo-2D bed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from coupling.closures.front_back_gas import LAWS as FRONT_BACK_GAS_LAWS
from coupling.boundary.inlet_schedule import check_schedule
from coupling.turbulence.params import GasKEpsilon
from meshes.parameter_fields import check_declared, declared, fail

MODELS = ("A", "B")
WALLS = ("no-slip", "slip", "wall-function")
VOID_METHODS = ("centres", "smoothed")


def _fail(obj, name, rule, value=None):
    fail(obj, name, rule, *(() if value is None else (value,)))


def _positive(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            _fail(obj, name, "must be a finite number > 0", value)


def _non_negative(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
            _fail(obj, name, "must be a finite number >= 0", value)


def _one_of(obj, name, choices):
    if getattr(obj, name) not in choices:
        _fail(obj, name, f"must be one of {choices}", getattr(obj, name))


@dataclass(frozen=True)
class GasParams:
    """Gas of the volume-averaged Navier-Stokes solver (coupling.gas_vans).

    rho_g kg/m3, mu_g Pa s; model "A" (pressure in both phases, -eps grad p) or "B" (-grad p in
    the gas only), Zhou et al., J. Fluid Mech. 661 (2010) 482; inlet_velocity m/s (superficial:
    the volume flux per inlet area through the open orifice, normal to the inlet, into the domain;
    VansGas.inlet_speed divides it by the void fraction on the inlet, so that particles resting on
    the inlet do not throttle the inflow) reached by a linear ramp over ramp_time s (0: at once), or
    following inlet_schedule, points (t s, fraction of inlet_velocity -) joined linearly
    (coupling.boundary.inlet_schedule);
    wall "no-slip", "slip" (u.n = 0 by a penalty) or "wall-function" (u.n = 0 by the penalty and the
    log-law wall shear of the k-epsilon gas, coupling.turbulence.wall_function; needs turbulence); depth m of the pseudo-2D bed (enters only
    the cell volumes of the void fraction); gravity m/s2 along -z; dt s the gas step, adapted to
    cfl_target between dt_min and dt_max when adaptive; degree 2 (P2-P1 Taylor-Hood) or 1 (P1-P1,
    stabilised by the splitting); supg: residual-based streamline upwinding of the predictor;
    linear_solver "iterative" (GMRES for the predictor, CG for the correction, sparse Cholesky for
    the pressure; in serial runs matrices assembled by coupling.fem.fast_assembly and the velocity
    systems solved by coupling.krylov, Eisenstat-SSOR preconditioned) or "direct" (MUMPS
    LU for predictor and correction, the same Cholesky for the pressure, dolfinx's assembly;
    slower, kept as the reference); turbulence: the k-epsilon model of the gas
    (coupling.turbulence.gas_model, effect turbulence-k-epsilon) or None, a laminar gas of which
    nothing turbulent is built; front_back_gas: the gas's friction on the front and back walls of
    the pseudo-2D bed, depth apart, one of coupling.closures.front_back_gas.LAWS ('laminar', the
    Hele-Shaw cell; 'turbulent', Dean's channel friction), or None: no such walls for the gas.
    """
    rho_g: float = 1.225
    mu_g: float = 1.7894e-5
    model: str = "A"
    inlet_velocity: float = 1.0
    ramp_time: float = 0.0
    inlet_schedule: tuple = ()
    wall: str = "no-slip"
    depth: float = 0.015
    gravity: float = 9.81
    dt: float = 1e-4
    adaptive: bool = False
    cfl_target: float = 0.5
    dt_min: float = 1e-6
    dt_max: float = 1e-3
    degree: int = 2
    supg: bool = True
    wall_penalty: float = 1e3
    linear_solver: str = "iterative"
    turbulence: Optional[GasKEpsilon] = None
    front_back_gas: Optional[str] = None

    def __post_init__(self):
        if self.turbulence is not None and not isinstance(self.turbulence, GasKEpsilon):
            _fail(self, "turbulence", "must be a GasKEpsilon or None", self.turbulence)
        if self.front_back_gas is not None and self.front_back_gas not in FRONT_BACK_GAS_LAWS:
            _fail(self, "front_back_gas", f"must be one of {', '.join(FRONT_BACK_GAS_LAWS)} or None", self.front_back_gas)
        _positive(self, "rho_g", "mu_g", "depth", "dt", "cfl_target", "dt_min", "dt_max", "wall_penalty")
        _non_negative(self, "ramp_time", "gravity")
        if not (isinstance(self.inlet_velocity, (int, float)) and math.isfinite(self.inlet_velocity)):
            _fail(self, "inlet_velocity", "must be a finite number", self.inlet_velocity)
        broken = check_schedule(self.inlet_schedule, self.ramp_time)
        if broken:
            _fail(self, "inlet_schedule", broken, self.inlet_schedule)
        _one_of(self, "model", MODELS)
        _one_of(self, "wall", WALLS)
        if self.wall == "wall-function" and self.turbulence is None:
            _fail(self, "wall", "'wall-function' needs the k-epsilon gas (turbulence)", self.wall)
        _one_of(self, "linear_solver", ("iterative", "direct"))
        if self.degree not in (1, 2):
            _fail(self, "degree", "must be 1 (P1-P1) or 2 (P2-P1)", self.degree)
        if self.dt_min > self.dt_max:
            _fail(self, "dt_min", "must be <= dt_max", self.dt_min)


@dataclass(frozen=True)
class VoidFractionParams:
    """Particle-to-mesh void fraction (coupling.void_fraction, coupling.helmholtz_filter).

    method "centres" (raw, DG0) or "smoothed" (Helmholtz filter of the raw field, CG1, length
    filter_length m, about 2-3 d_p); the field passed to the gas is clipped to [clip_min, 1]. The
    parameters of the effects void-fraction-centres (clip_min) and void-fraction-smoothed (the filter
    length, which a scene gives in particle diameters, and clip_min) are declared here, once
    (meshes.parameter_fields.declared).
    """
    method: str = "smoothed"
    filter_length: float = declared(5e-3, unit="m", doc="filter length L", rule=("positive",), scene={
        "name": "length", "unit": "d_p", "default": 2.5, "doc": "filter length L in particle diameters"})
    clip_min: float = declared(0.3, unit="-", doc="lowest void fraction passed to the gas",
                               rule=("range", 0.0, 1.0, "()"))

    def __post_init__(self):
        _one_of(self, "method", VOID_METHODS)
        check_declared(self)


@dataclass(frozen=True)
class InterphaseFlags:
    """Which particle-side gas forces are built (coupling.interphase_forces); off = not compiled.

    pressure_gradient: -V_p grad p (model A); buoyancy: -rho_g V_p g (model B); saffman
    (lift-saffman), magnus (magnus), rotational_drag (rotational-drag, seed 001 Eqs. 6-8).
    """
    pressure_gradient: bool = True
    buoyancy: bool = False
    saffman: bool = False
    magnus: bool = False
    rotational_drag: bool = False

    @classmethod
    def for_model(cls, model: str, **effects) -> "InterphaseFlags":
        """Model A carries the pressure-gradient force, model B buoyancy (Zhou et al. 2010)."""
        return cls(pressure_gradient=(model == "A"), buoyancy=(model == "B"), **effects)


@dataclass(frozen=True)
class CouplingParams:
    """The CFD-DEM loop (coupling.cfd_dem_loop): drag effect name (coupling.closures.drag.DRAG_LAWS),
    DEM sub-steps per gas step (the DEM step is gas dt / substeps), gas, void fraction, forces;
    cfl_max: the largest gas CFL (coupling.cfl_bound: each gas step spans the most sub-steps, at
    most ``substeps``, that keep it; None: every gas step spans ``substeps``, unbounded);
    coarse_graining: the factor s of dem.coarse_graining when the particles are parcels of s d, whose
    drag is s^3 that of one particle of diameter d (None: off, the drag kernel of the particles' own
    diameter)."""
    drag: str = "drag-gidaspow"
    substeps: int = 10
    gas: GasParams = GasParams()
    void_fraction: VoidFractionParams = VoidFractionParams()
    forces: InterphaseFlags = InterphaseFlags()
    cfl_max: float | None = None
    coarse_graining: float | None = None

    def __post_init__(self):
        from coupling.closures.drag import DRAG_LAWS
        _one_of(self, "drag", tuple(DRAG_LAWS))
        if not (isinstance(self.substeps, int) and self.substeps >= 1):
            _fail(self, "substeps", "must be an integer >= 1", self.substeps)
        if self.cfl_max is not None:
            _positive(self, "cfl_max")
        if self.coarse_graining is not None:
            from dem.coarse_graining import CoarseGraining
            CoarseGraining(self.coarse_graining)
