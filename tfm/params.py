"""Typed, validated parameters of the two-fluid model (SI units throughout).

Every dataclass is frozen and checks itself in ``__post_init__``; a bad value raises
``TFMParameterError`` (a meshes.parameter_fields.ParameterError) naming the field and the rule it breaks,
the field also as its attribute. Effect and parameter names are those of studies/scene/effect_catalog.py,
which ``studies/`` turns into these objects; the engine never reads files. An effect's parameters are
declared once, here (meshes.parameter_fields.declared: default, unit, doc, rule), and the catalog is built
from these fields.

Defaults are seed 001's Table 2 for the zhao2008-slot bed (glass, 2.03 mm, air).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Union

from coupling.closures.drag import DRAG_LAWS
from coupling.closures.front_back_gas import LAWS as FRONT_BACK_GAS_LAWS
from meshes import parameter_fields
from meshes.parameter_fields import UP_TO_ONE, ParameterError, declared
from coupling.boundary.inlet_schedule import check_schedule, inlet_fraction
from coupling.turbulence.params import GasKEpsilon  # noqa: F401  (the gas effect both models share)
from tfm.closures.johnson_jackson_wall import li_benyahia_specularity


ELEMENTS = {"P2-P1": 2, "P1-P1": 1}
"""Velocity-pressure pairs of the coupled solver and their velocity degree (the pressure is P1)."""
SOLIDS_TRANSPORT = ("upwind", "muscl")
"""Solids-fraction facet values: first-order upwind, or the limited linear reconstruction of
tfm.limited_slopes (second order where smooth)."""
PSPG_TAU = ("transient", "steady")
"""PSPG parameter of tfm.pressure_stabilisation: with alpha rho/dt (changes with dt) or with the
cell's advective rate 2 alpha rho |u_g|/h in its place (free of dt)."""
SOLIDS_CONVECTION = ("advective", "skew-symmetric")
"""Form of the solids momentum's convection (tfm.phase_momentum): the advective form
alpha rho (grad u) u, or its skew-symmetric form with half the solids continuity added, whose
convection does no work on the discrete kinetic energy however alpha_s jumps between cells."""
INITIAL_GUESSES = ("extrapolated", "last-step")
"""Newton's first iterate of a step (TimeStepping.initial_guess): the last state carried on at the
rate of the last step, w^n + dt (w^n - w^(n-1))/dt_(n-1), or the last state w^n itself."""
ADVECTION = ("upwind-viscosity", "supg", "supg-dilute-viscosity")
"""Stabilisation of a phase's momentum advection (tfm.coupled_forms): an isotropic artificial viscosity
alpha rho UPWIND_VISCOSITY |u| h (inconsistent: it stays when the mesh is refined only as h), or
streamline-upwind Petrov-Galerkin (consistent: the strong residual tested along the streamlines)."""


class TFMParameterError(ParameterError):
    """A TFM parameter breaks its rule; the message names the field, as do ``owner`` and ``field``."""


def _fail(obj, name, rule, value):
    parameter_fields.fail(obj, name, rule, value, TFMParameterError)


def check_declared(obj):
    """TFMParameterError for the first declared field of ``obj`` that breaks its rule."""
    parameter_fields.check_declared(obj, TFMParameterError)


OPEN_FRACTION = ("range", 0.0, 1.0, "()")
"""Rule of meshes.parameter_fields: a fraction in (0, 1) (UP_TO_ONE, (0, 1], comes from there)."""


def _friction_packing_limit(doc):
    """The solids fraction alpha_fr above which friction acts (every frictional closure has one)."""
    return declared(0.5, unit="-", doc=doc, rule=OPEN_FRACTION)


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _positive(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (_number(value) and value > 0):
            _fail(obj, name, "must be a finite number > 0", value)


def _non_negative(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (_number(value) and value >= 0):
            _fail(obj, name, "must be a finite number >= 0", value)


def _in_open_unit(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (_number(value) and 0 < value < 1):
            _fail(obj, name, "must lie in (0, 1)", value)


def _restitution(obj, *names):
    for name in names:
        value = getattr(obj, name)
        if not (_number(value) and 0 < value <= 1):
            _fail(obj, name, "must lie in (0, 1]", value)


def _choice(obj, name, allowed):
    value = getattr(obj, name)
    if value not in allowed:
        _fail(obj, name, f"must be one of {', '.join(sorted(allowed))}", value)


@dataclass(frozen=True)
class Particles:
    """Solids: diameter d (m), density rho_s (kg/m3), particle-particle restitution e_ss (-),
    packing limit alpha_max (-)."""
    d: float = 2.03e-3
    rho_s: float = 2380.0
    e_ss: float = 0.9
    alpha_max: float = 0.65

    def __post_init__(self):
        _positive(self, "d", "rho_s")
        _restitution(self, "e_ss")
        _in_open_unit(self, "alpha_max")


@dataclass(frozen=True)
class Gas:
    """Gas: density rho_g (kg/m3), dynamic viscosity mu_g (Pa s). Air by default (seed 001)."""
    rho_g: float = 1.225
    mu_g: float = 1.7894e-5

    def __post_init__(self):
        _positive(self, "rho_g", "mu_g")


@dataclass(frozen=True)
class GranularTemperaturePDE:
    """Effect granular-temperature-pde (seed 001 Eqs. 3-4). conductivity: 'syamlal' (MFIX 1993) or
    'gidaspow' (1994)."""
    conductivity: str = "syamlal"
    effect = "granular-temperature-pde"

    def __post_init__(self):
        _choice(self, "conductivity", {"syamlal", "gidaspow"})


@dataclass(frozen=True)
class GranularTemperatureAlgebraic:
    """Effect granular-temperature-algebraic (Syamlal et al. 1993; van Wachem et al. 2001)."""
    effect = "granular-temperature-algebraic"


@dataclass(frozen=True)
class FrictionalViscositySchaeffer:
    """Effect frictional-viscosity-schaeffer: angle_of_internal_friction (deg), friction_packing_limit (-)."""
    angle_of_internal_friction: float = declared(28.5, unit="deg", doc="angle of internal friction phi",
                                                 rule=("range", 0.0, 90.0, "()"))
    friction_packing_limit: float = _friction_packing_limit("solids fraction above which friction acts")
    effect = "frictional-viscosity-schaeffer"

    def __post_init__(self):
        check_declared(self)


@dataclass(frozen=True)
class FrictionalViscositySrivastavaSundaresan(FrictionalViscositySchaeffer):
    """Effect frictional-viscosity-srivastava-sundaresan (Srivastava & Sundaresan 2003): as Schaeffer's,
    with the fluctuations Theta/d^2 beside the strain rate."""
    effect = "frictional-viscosity-srivastava-sundaresan"


@dataclass(frozen=True)
class FrictionalPressureJohnsonJackson:
    """Effect frictional-pressure: p_fr = Fr (a - a_fr)^n / max(a_max - a, gap_floor)^p; Fr (Pa), n, p,
    gap_floor (-)."""
    friction_packing_limit: float = _friction_packing_limit("solids fraction alpha_fr above which it acts")
    Fr: float = declared(0.05, unit="Pa", doc="coefficient Fr", rule=("positive",))
    n: float = declared(2.0, unit="-", doc="exponent n", rule=("positive",))
    p: float = declared(5.0, unit="-", doc="exponent p", rule=("positive",))
    gap_floor: float = declared(0.05, unit="-", doc="floor of alpha_max - alpha_s in the denominator",
                                rule=OPEN_FRACTION)
    effect = "frictional-pressure"

    def __post_init__(self):
        check_declared(self)


@dataclass(frozen=True)
class FrictionalPressureKTGF:
    """Effect frictional-pressure-ktgf (Fluent's based-ktgf): the kinetic-theory solids pressure above
    friction_packing_limit (-)."""
    friction_packing_limit: float = _friction_packing_limit("solids fraction alpha_fr above which it acts")
    effect = "frictional-pressure-ktgf"

    def __post_init__(self):
        check_declared(self)


FrictionalPressure = Union[FrictionalPressureJohnsonJackson, FrictionalPressureKTGF]
FrictionalViscosity = Union[FrictionalViscositySchaeffer, FrictionalViscositySrivastavaSundaresan]


@dataclass(frozen=True)
class Closures:
    """Which closure of each group (effect names of studies/scene/effect_catalog.py).

    Optional groups are None when the scene leaves them out: the term is then not in the forms."""
    drag: str = "drag-gidaspow"
    granular_temperature: Union[GranularTemperaturePDE, GranularTemperatureAlgebraic] = field(
        default_factory=GranularTemperaturePDE)
    radial_distribution: str = "radial-distribution-lun"
    solids_pressure: str = "solids-pressure-lun"
    granular_viscosity: str = "viscosity-syamlal-obrien"
    bulk_viscosity: Optional[str] = "bulk-viscosity-lun"
    frictional_viscosity: Optional[FrictionalViscosity] = field(default_factory=FrictionalViscositySchaeffer)
    frictional_pressure: Optional[FrictionalPressure] = field(default_factory=FrictionalPressureKTGF)

    def __post_init__(self):
        _choice(self, "drag", set(DRAG_LAWS))
        _choice(self, "radial_distribution", {"radial-distribution-lun"})
        _choice(self, "solids_pressure", {"solids-pressure-lun"})
        _choice(self, "granular_viscosity", {"viscosity-syamlal-obrien", "viscosity-gidaspow"})
        _choice(self, "bulk_viscosity", {"bulk-viscosity-lun", None})
        if not isinstance(self.granular_temperature, (GranularTemperaturePDE, GranularTemperatureAlgebraic)):
            _fail(self, "granular_temperature", "must be GranularTemperaturePDE or GranularTemperatureAlgebraic",
                  self.granular_temperature)
        if self.frictional_viscosity is not None and not isinstance(
                self.frictional_viscosity, (FrictionalViscositySchaeffer, FrictionalViscositySrivastavaSundaresan)):
            _fail(self, "frictional_viscosity", "must be a frictional viscosity of tfm.params", self.frictional_viscosity)
        if self.frictional_pressure is not None and not isinstance(
                self.frictional_pressure, (FrictionalPressureJohnsonJackson, FrictionalPressureKTGF)):
            _fail(self, "frictional_pressure", "must be a frictional pressure of tfm.params", self.frictional_pressure)
        if self.frictional_viscosity is not None and self.frictional_pressure is None:
            _fail(self, "frictional_viscosity", "needs a frictional_pressure (the viscosity scales with it)",
                  self.frictional_viscosity)
        if self.frictional_viscosity is not None and self.frictional_pressure is not None:
            a, b = (self.frictional_viscosity.friction_packing_limit,
                    self.frictional_pressure.friction_packing_limit)
            if a != b:
                _fail(self, "frictional_viscosity", f"friction_packing_limit must equal the frictional "
                      f"pressure's ({b})", a)


@dataclass(frozen=True)
class WallJohnsonJackson:
    """Effect wall-johnson-jackson: specularity phi' (-), particle-wall restitution_wall e_w (-)."""
    specularity: float = declared(0.4, unit="-", doc="specularity coefficient phi'",
                                  rule=("range", 0.0, 1.0, "[]"))
    restitution_wall: float = declared(0.9, unit="-", doc="particle-wall restitution e_w", rule=UP_TO_ONE)
    effect = "wall-johnson-jackson"

    def __post_init__(self):
        check_declared(self)

    def specularity_at(self, slip_speed, theta):
        """phi' at a wall where the solids slip at ``slip_speed`` with granular temperature ``theta``."""
        return self.specularity


@dataclass(frozen=True)
class WallJohnsonJacksonLiBenyahia:
    """Effect wall-johnson-jackson-li-benyahia: the Johnson-Jackson wall with the specularity of Li &
    Benyahia (2012) from the particle-wall friction_wall mu_w (-) and restitution_wall e_w (-) and the
    local slip ratio (tfm.closures.johnson_jackson_wall)."""
    friction_wall: float = declared(0.2, unit="-", doc="particle-wall friction coefficient mu_w",
                                    rule=("range", 0.0, 1.0, "(]"))
    restitution_wall: float = declared(0.9, unit="-", doc="particle-wall restitution e_w", rule=UP_TO_ONE)
    effect = "wall-johnson-jackson-li-benyahia"

    def __post_init__(self):
        check_declared(self)

    def specularity_at(self, slip_speed, theta):
        """phi'(|u_slip| / sqrt(3 Theta)) of Li & Benyahia (2012)."""
        return li_benyahia_specularity(slip_speed, theta, self.friction_wall, self.restitution_wall)


@dataclass(frozen=True)
class WallNoSlip:
    """Effect wall-solids-no-slip: u_s = 0 at walls."""
    effect = "wall-solids-no-slip"


@dataclass(frozen=True)
class WallFreeSlip:
    """Effect wall-solids-free-slip: u_s . n = 0, zero tangential stress."""
    effect = "wall-solids-free-slip"


JohnsonJacksonWall = (WallJohnsonJackson, WallJohnsonJacksonLiBenyahia)
"""The solids walls with the Johnson-Jackson shear and energy flux (constant or Li-Benyahia specularity)."""
SolidsWall = Union[WallJohnsonJackson, WallJohnsonJacksonLiBenyahia, WallNoSlip, WallFreeSlip]


@dataclass(frozen=True)
class Inlet:
    """Gas inlet: superficial velocity (m/s, into the domain: the volume flux per inlet area through the
    open orifice, whatever the solids resting on it; tfm.solver) reached by a linear ramp over ramp_time (s),
    or following schedule, points (t s, fraction of velocity -) joined linearly
    (coupling.boundary.inlet_schedule)."""
    velocity: float = 26.68
    ramp_time: float = 0.0
    schedule: tuple = ()

    def __post_init__(self):
        _positive(self, "velocity")
        _non_negative(self, "ramp_time")
        broken = check_schedule(self.schedule, self.ramp_time)
        if broken:
            _fail(self, "schedule", broken, self.schedule)

    def velocity_at(self, t: float) -> float:
        """u_in(t) = velocity f(t): f the ramp or the schedule (coupling.boundary.inlet_schedule)."""
        return self.velocity * inlet_fraction(t, self.ramp_time, self.schedule)


@dataclass(frozen=True)
class TimeStepping:
    """dt (s) and end time t_end (s); a failed step is cut down to at least dt_min (s). cfl_max: the
    largest gas Courant number max |u_g| dt / h a step may start with (tfm.solver.TFMSolver.step), or
    None (no bound). initial_guess: Newton's first iterate, one of INITIAL_GUESSES (it changes the
    work of a step, not its converged state)."""
    dt: float = 1e-4
    t_end: float = 2.0
    dt_min: float = 1e-7
    cfl_max: Optional[float] = None
    initial_guess: str = "extrapolated"

    def __post_init__(self):
        _positive(self, "dt", "t_end", "dt_min")
        if self.cfl_max is not None:
            _positive(self, "cfl_max")
        if self.dt_min > self.dt:
            _fail(self, "dt_min", f"must not exceed dt ({self.dt})", self.dt_min)
        _choice(self, "initial_guess", INITIAL_GUESSES)


COORDINATES = ("planar", "axisymmetric")
"""The coordinates of the TFM's forms (TFMParams.coordinates; their operators: tfm.form_geometry)."""


@dataclass(frozen=True)
class TFMParams:
    """Everything the TFM engine needs besides the mesh. gravity (m/s2) points along -y."""
    particles: Particles = field(default_factory=Particles)
    gas: Gas = field(default_factory=Gas)
    closures: Closures = field(default_factory=Closures)
    solids_wall: SolidsWall = field(default_factory=WallJohnsonJackson)
    inlet: Inlet = field(default_factory=Inlet)
    time: TimeStepping = field(default_factory=TimeStepping)
    gravity: float = 9.81
    initial_alpha_s: float = 0.65
    bed_height: float = 0.10
    element: str = "P2-P1"
    """Velocity-pressure pair: 'P2-P1' (Taylor-Hood) or 'P1-P1' (equal order with the pressure
    stabilisation of tfm.pressure_stabilisation; about 5x cheaper per step)."""
    gas_advection: str = "supg"
    """Stabilisation of the gas advection, one of ADVECTION (tfm.coupled_forms)."""
    solids_advection: str = "upwind-viscosity"
    """Stabilisation of the solids advection, one of ADVECTION (tfm.coupled_forms). 'supg' alone lets the
    dilute solids in the jet and above the bed develop grid-scale velocities (docs/tfm.md)."""
    solids_transport: str = "upwind"
    """Solids-fraction transport, one of SOLIDS_TRANSPORT."""
    pspg_tau: str = "transient"
    """The P1-P1 pressure stabilisation's parameter, one of PSPG_TAU (tfm.pressure_stabilisation)."""
    solids_convection: str = "advective"
    """Form of the solids momentum's convection, one of SOLIDS_CONVECTION (tfm.phase_momentum)."""
    front_back_gap: Optional[float] = None
    """Distance D (m) between the front and back walls of a pseudo-2D slot, or None (no such walls).
    When set, both phases feel the depth-averaged shear of those walls (tfm.front_back_walls)."""
    front_back_gas: Optional[str] = "laminar"
    """The gas's friction on those walls, one of coupling.closures.front_back_gas.LAWS: 'laminar'
    (the Hele-Shaw cell) or 'turbulent' (Dean's channel friction); None: none on the gas."""
    gas_turbulence: Optional[GasKEpsilon] = None
    """The gas's k-epsilon model (coupling.turbulence.gas_model), or None: a laminar gas (nothing of it is built)."""
    coordinates: str = "planar"
    """The coordinates of the mesh, one of tfm.form_geometry.COORDINATES: 'planar' (x, z; integrals per
    metre of depth) or 'axisymmetric' (r, z on the half plane r >= 0 with its axis tagged
    meshes.tags.AXIS; the cylindrical forms of tfm.form_geometry, integrals over the volume of
    revolution)."""

    def __post_init__(self):
        for name, kind in (("particles", Particles), ("gas", Gas), ("closures", Closures),
                           ("inlet", Inlet), ("time", TimeStepping)):
            if not isinstance(getattr(self, name), kind):
                _fail(self, name, f"must be a {kind.__name__}", getattr(self, name))
        if not isinstance(self.solids_wall, (*JohnsonJacksonWall, WallNoSlip, WallFreeSlip)):
            _fail(self, "solids_wall", "must be WallJohnsonJackson, WallJohnsonJacksonLiBenyahia, WallNoSlip or "
                  "WallFreeSlip", self.solids_wall)
        _non_negative(self, "gravity")
        _positive(self, "bed_height")
        _choice(self, "element", ELEMENTS)
        _choice(self, "gas_advection", ADVECTION)
        _choice(self, "solids_advection", ADVECTION)
        _choice(self, "solids_transport", SOLIDS_TRANSPORT)
        _choice(self, "pspg_tau", PSPG_TAU)
        _choice(self, "solids_convection", SOLIDS_CONVECTION)
        if self.front_back_gap is not None:
            _positive(self, "front_back_gap")
        if self.front_back_gas is not None:
            _choice(self, "front_back_gas", FRONT_BACK_GAS_LAWS)
        if self.gas_turbulence is not None and not isinstance(self.gas_turbulence, GasKEpsilon):
            _fail(self, "gas_turbulence", "must be a GasKEpsilon or None", self.gas_turbulence)
        _choice(self, "coordinates", COORDINATES)
        if self.coordinates == "axisymmetric":
            if self.front_back_gap is not None:
                _fail(self, "front_back_gap", "must be None in axisymmetric coordinates (front and back walls "
                      "belong to a pseudo-2D slot)", self.front_back_gap)
            if self.gas_turbulence is not None:
                _fail(self, "gas_turbulence", "must be None in axisymmetric coordinates (the k-epsilon gas is "
                      "planar so far)", self.gas_turbulence)
        value = self.initial_alpha_s
        if not (_number(value) and 0 <= value <= self.particles.alpha_max):
            _fail(self, "initial_alpha_s", f"must lie in [0, alpha_max = {self.particles.alpha_max}]", value)
        for group in (self.closures.frictional_pressure, self.closures.frictional_viscosity):
            if group is not None and group.friction_packing_limit >= self.particles.alpha_max:
                _fail(group, "friction_packing_limit",
                      f"must be below alpha_max = {self.particles.alpha_max}", group.friction_packing_limit)
