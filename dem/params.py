"""Typed, validated parameter objects of the DEM engine (SI units throughout).

Every dataclass is frozen and checks itself in ``__post_init__``; a bad value raises
``ParameterError`` (meshes.parameter_fields, a ValueError) naming the field and the rule it breaks, the
field also as its attribute. Engines take these objects, never files. The parameters of the effects
(class attribute ``effect``: the name in studies/scene/effect_catalog.py) are declared once, here
(meshes.parameter_fields.declared: unit, doc, rule and the scene's default), and the catalog is built
from these fields.

Contact laws (one of): ``LinearSpringDashpot`` (seed 001 Eqs. 11-16), ``GranularHooke`` (seed 003
Eq. 5), ``HertzMindlin`` (seed 002 Table 1-2). Tangential friction (optional, one of):
``CoulombFriction`` (history spring with Coulomb limit), ``FrictionDSHF`` (seed 001 Eqs. 17-21).
Optional effects: ``RollingFriction`` (seed 002 mu_r), ``LiquidBridge`` (Willett et al. 2000).
``DEMConfig`` groups particles, gravity, time step, the laws and the walls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Union

import numpy as np

from meshes.parameter_fields import UP_TO_ONE, check_declared, declared, fail

POSITIVE, NON_NEGATIVE = ("positive",), ("non_negative",)
RESTITUTION = UP_TO_ONE
POISSON = ("range", -1, 0.5, "()")
"""Rules of meshes.parameter_fields."""


def _fail(obj, name: str, rule: str, value=None) -> None:
    fail(obj, name, rule, *(() if value is None else (value,)))


def _positive(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            _fail(obj, name, "must be a finite number > 0", value)


def _non_negative(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
            _fail(obj, name, "must be a finite number >= 0", value)


def _wall_defaults(obj, *names: str) -> None:
    """A *_wall field left None takes the particle-particle value of ``name``."""
    for name in names:
        if getattr(obj, name + "_wall") is None:
            object.__setattr__(obj, name + "_wall", getattr(obj, name))


@dataclass(frozen=True)
class Material:
    """A particle material. density: kg/m3."""
    density: float

    def __post_init__(self):
        _positive(self, "density")


# ----------------------------------------------------------------------------- contact laws
@dataclass(frozen=True)
class LinearSpringDashpot:
    """Linear spring-dashpot normal law, seed 001 Eqs. 11-16.

    F = [K delta + gamma (u12 . e12)] e12 (Eq. 11), gamma = -2 m12 ln(eta) / t_coll (Eq. 13),
    t_coll = f_loss sqrt(m12/K) (Eq. 14), m12 = m1 m2/(m1+m2) (Eq. 15),
    f_loss = sqrt(pi^2 + ln^2 eta) (Eq. 16). With these, a binary collision has restitution eta
    exactly and lasts t_coll.

    stiffness K: N/m; restitution eta: -; *_wall: the particle-wall values (wall of infinite mass,
    m12 = m). Tangential spring (used only with CoulombFriction): k_t = tangential_stiffness_ratio K,
    gamma_t = tangential_damping_ratio gamma (seed 001 gives no tangential spring; 2/7 makes the
    tangential and normal periods equal for solid spheres).

    damping_calibration: "discrete" (default) takes g of gamma = g sqrt(m12 K) such that the
    velocity-Verlet collision at the configuration's dt has restitution eta (mean over entry
    phases; dem/damping_calibration.py), for the pair of two particles of the median mass (the wall
    value: one such particle); "continuous" keeps Eq. 16's g, exact only as dt -> 0.
    """
    stiffness: float = declared(unit="N/m", doc="spring constant K, particle-particle", rule=POSITIVE,
                                scene={"default": 1000.0})
    restitution: float = declared(unit="-", doc="restitution eta, particle-particle", rule=RESTITUTION,
                                  scene={"default": 0.9})
    stiffness_wall: Optional[float] = declared(None, unit="N/m", doc="spring constant K, particle-wall",
                                               rule=POSITIVE, scene={"default": 1000.0})
    restitution_wall: Optional[float] = declared(None, unit="-", doc="restitution eta, particle-wall",
                                                 rule=RESTITUTION, scene={"default": 0.9})
    tangential_stiffness_ratio: float = 2.0 / 7.0
    tangential_damping_ratio: float = 1.0
    damping_calibration: str = "discrete"
    effect = "contact-linear"

    def __post_init__(self):
        _wall_defaults(self, "stiffness", "restitution")
        check_declared(self)
        _positive(self, "tangential_stiffness_ratio")
        _non_negative(self, "tangential_damping_ratio")
        if self.damping_calibration not in ("discrete", "continuous"):
            _fail(self, "damping_calibration", "must be 'discrete' or 'continuous'", self.damping_calibration)

    @staticmethod
    def f_loss(eta: float) -> float:
        """Seed 001 Eq. 16: f_loss = sqrt(pi^2 + ln^2 eta)."""
        return math.sqrt(math.pi ** 2 + math.log(eta) ** 2)

    def collision_time(self, m12: float, wall: bool = False) -> float:
        """Seed 001 Eq. 14: t_coll = f_loss sqrt(m12/K), s."""
        k, eta = (self.stiffness_wall, self.restitution_wall) if wall else (self.stiffness, self.restitution)
        return self.f_loss(eta) * math.sqrt(m12 / k)

    def damping(self, m12: float, wall: bool = False) -> float:
        """Seed 001 Eq. 13: gamma = -2 m12 ln(eta)/t_coll, kg/s."""
        eta = self.restitution_wall if wall else self.restitution
        return -2.0 * m12 * math.log(eta) / self.collision_time(m12, wall)


@dataclass(frozen=True)
class GranularHooke:
    """Granular Hooke law with given constants, seed 003 Eq. 5.

    F = (k_n delta_n - gamma_n v_n) + (k_t delta_t - gamma_t v_t).
    k_n, k_t: N/m. gamma_n, gamma_t: kg/s (absolute), or 1/s when damping_per_unit_mass is True, in
    which case they are multiplied by the effective mass m12 (the LIGGGHTS hooke/stiffness default).
    The tangential part is used only when a friction law is on. *_wall: particle-wall values.
    damping_calibration: "discrete" (default) scales gamma_n so that the velocity-Verlet collision of
    the median pair at the configuration's dt has the restitution of the constants' continuous
    collision (dem/contact_laws/hooke.py); "continuous" packs the constants as given.
    """
    k_n: float = declared(unit="N/m", doc="normal stiffness, particle-particle", rule=POSITIVE,
                          scene={"default": 1000.0})
    k_t: float = declared(unit="N/m", doc="tangential stiffness, particle-particle", rule=POSITIVE,
                          scene={"default": 1000.0})
    gamma_n: float = declared(unit="kg/s", doc="normal damping constant, particle-particle", rule=NON_NEGATIVE,
                              scene={"default": 0.0})
    gamma_t: float = declared(unit="kg/s", doc="tangential damping constant, particle-particle", rule=NON_NEGATIVE,
                              scene={"default": 0.0})
    k_n_wall: Optional[float] = declared(None, unit="N/m", doc="normal stiffness, particle-wall", rule=POSITIVE,
                                         scene={"default": 1000.0})
    k_t_wall: Optional[float] = declared(None, unit="N/m", doc="tangential stiffness, particle-wall", rule=POSITIVE,
                                         scene={"default": 1000.0})
    gamma_n_wall: Optional[float] = declared(None, unit="kg/s", doc="normal damping constant, particle-wall",
                                             rule=NON_NEGATIVE, scene={"default": 0.0})
    gamma_t_wall: Optional[float] = declared(None, unit="kg/s", doc="tangential damping constant, particle-wall",
                                             rule=NON_NEGATIVE, scene={"default": 0.0})
    damping_per_unit_mass: bool = False
    damping_calibration: str = "discrete"
    effect = "contact-hooke"

    def __post_init__(self):
        _wall_defaults(self, "k_n", "k_t", "gamma_n", "gamma_t")
        check_declared(self)
        if self.damping_calibration not in ("discrete", "continuous"):
            _fail(self, "damping_calibration", "must be 'discrete' or 'continuous'", self.damping_calibration)


@dataclass(frozen=True)
class HertzMindlin:
    """Hertz normal + Mindlin (no-slip) tangential law, seed 002 Table 1 and Table 2.

    F_n = (4/3) E* sqrt(R*) delta^(3/2) + eta_n delta^(1/4) v_n (seed 002, Table 1),
    F_t = -8 G* sqrt(R* delta) delta_t - eta_t v_t (Mindlin stiffness S_t = 8 G* sqrt(R* delta)).
    1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2, 1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2,
    1/R* = 1/R1 + 1/R2, 1/m* = 1/m1 + 1/m2.
    Damping has the Tsuji et al. (1992, Powder Technol. 71:239) form eta_n = c sqrt(m* S_n), with
    S_n = 2 E* sqrt(R* delta) (as in LIGGGHTS' hertz model, where c = -2 sqrt(5/6) ln e /
    sqrt(ln^2 e + pi^2)). Because that c reproduces e only approximately for the nonlinear spring,
    ``damping_calibration="exact"`` takes c from the continuous dimensionless Hertz-Tsuji collision
    (its restitution is independent of impact speed), solved once by bisection; ``"discrete"``
    (default) from the velocity-Verlet collision at the configuration's dt and the impact speed
    ``impact_speed`` (m/s; None: sqrt(2 |g| d) of the median diameter d, a fall through one
    diameter), whose restitution depends on the speed through the contact time
    (dem/contact_laws/hertz_mindlin.py); ``"liggghts"`` keeps the LIGGGHTS expression. The
    tangential dashpot uses the same c with S_t.

    youngs_modulus E: Pa, poisson nu: -, restitution e: -. The *_wall values are the wall
    material's E and nu and the particle-wall restitution.
    """
    youngs_modulus: float = declared(unit="Pa", doc="Young's modulus of the particles", rule=POSITIVE,
                                     scene={"default": 200e9})
    poisson: float = declared(unit="-", doc="Poisson's ratio of the particles", rule=POISSON, scene={"default": 0.3})
    restitution: float = declared(unit="-", doc="restitution, particle-particle", rule=RESTITUTION,
                                  scene={"default": 0.9})
    youngs_modulus_wall: Optional[float] = declared(None, unit="Pa", doc="Young's modulus of the walls",
                                                    rule=POSITIVE, scene={"default": 200e9})
    poisson_wall: Optional[float] = declared(None, unit="-", doc="Poisson's ratio of the walls", rule=POISSON,
                                             scene={"default": 0.34})
    restitution_wall: Optional[float] = declared(None, unit="-", doc="restitution, particle-wall", rule=RESTITUTION,
                                                 scene={"default": 0.92})
    damping_calibration: str = "discrete"
    impact_speed: Optional[float] = None
    effect = "contact-hertz-mindlin"

    def __post_init__(self):
        _wall_defaults(self, "youngs_modulus", "poisson", "restitution")
        check_declared(self)
        if self.damping_calibration not in ("discrete", "exact", "liggghts"):
            _fail(self, "damping_calibration", "must be 'discrete', 'exact' or 'liggghts'", self.damping_calibration)
        if self.impact_speed is not None:
            _positive(self, "impact_speed")

    def effective_moduli(self, wall: bool = False) -> tuple[float, float]:
        """(E*, G*) in Pa for a particle-particle (same material) or particle-wall pair."""
        e1, n1 = self.youngs_modulus, self.poisson
        e2, n2 = (self.youngs_modulus_wall, self.poisson_wall) if wall else (e1, n1)
        e_star = 1.0 / ((1 - n1 ** 2) / e1 + (1 - n2 ** 2) / e2)
        g_star = 1.0 / (2 * (2 - n1) * (1 + n1) / e1 + 2 * (2 - n2) * (1 + n2) / e2)
        return e_star, g_star


ContactLaw = Union[LinearSpringDashpot, GranularHooke, HertzMindlin]


# ----------------------------------------------------------------------------- friction, rolling, cohesion
@dataclass(frozen=True)
class CoulombFriction:
    """Tangential history spring with the Coulomb limit |F_t| <= mu |F_n| (Cundall and Strack 1979;
    LAMMPS/LIGGGHTS 'tangential history'). mu, mu_wall: - (particle-particle, particle-wall)."""
    mu: float = declared(unit="-", doc="friction coefficient, particle-particle", rule=NON_NEGATIVE,
                         scene={"default": 0.3})
    mu_wall: Optional[float] = declared(None, unit="-", doc="friction coefficient, particle-wall", rule=NON_NEGATIVE,
                                        scene={"default": 0.4})
    effect = "friction-coulomb"

    def __post_init__(self):
        _wall_defaults(self, "mu")
        check_declared(self)


@dataclass(frozen=True)
class FrictionDSHF:
    """Velocity-dependent Coulomb friction 'friction-dshf', seed 001 Eqs. 17-21.

    F_friction = mu_f(v_r) F_normal (Eq. 17), opposite to the tangential relative velocity v_r, with
    mu_f = mu_stick + (mu_stick - mu_glide)(v_r/v_glide - 2) v_r/v_glide for v_r <= v_glide (Eq. 18),
    mu_glide for v_glide < v_r <= v_limit (Eq. 19), mu_glide (1 + v_ratio)/(1 + mu_ratio v_ratio)
    above (Eq. 20), mu_ratio = mu_glide/mu_limit, v_ratio = (v_r - v_limit)/slope_limit (Eq. 21).
    There is no tangential spring; to stop chatter the force is capped at the impulse that brings the
    contact's tangential slip to rest within one step (our regularisation, not the seed's).
    mu_*: -; v_glide, v_limit: m/s; slope_limit: m/s (the seed's table prints 's').
    The same values apply to walls unless *_wall given via ``wall`` (a FrictionDSHF or None).
    """
    mu_stick: float = declared(0.5, unit="-", doc="sticking friction coefficient", rule=NON_NEGATIVE)
    mu_glide: float = declared(0.2, unit="-", doc="gliding friction coefficient", rule=NON_NEGATIVE)
    mu_limit: float = declared(0.1, unit="-", doc="high-velocity limit friction coefficient", rule=POSITIVE)
    v_glide: float = declared(1.0, unit="m/s", doc="gliding velocity", rule=POSITIVE)
    v_limit: float = declared(10.0, unit="m/s", doc="limit velocity", rule=POSITIVE)
    slope_limit: float = declared(100.0, unit="m/s", doc="speed scale of the approach to mu_limit", rule=POSITIVE)
    wall: Optional["FrictionDSHF"] = None
    effect = "friction-dshf"

    def __post_init__(self):
        check_declared(self)
        if self.v_limit < self.v_glide:
            _fail(self, "v_limit", f"must be >= v_glide = {self.v_glide}", self.v_limit)
        if self.wall is not None and not isinstance(self.wall, FrictionDSHF):
            _fail(self, "wall", "must be a FrictionDSHF or None", self.wall)

    def mu_f(self, v_r: float) -> float:
        """Seed 001 Eqs. 18-21 (Python reference of the kernel function)."""
        from dem.friction_dshf import dshf_mu
        return float(dshf_mu(v_r, self.mu_stick, self.mu_glide, self.mu_limit,
                             self.v_glide, self.v_limit, self.slope_limit))


@dataclass(frozen=True)
class RollingFriction:
    """Constant directional torque rolling resistance (Ai et al. 2011, Powder Technol. 206:269,
    model A; LIGGGHTS 'rolling_friction cdt'), with the coefficient mu_r of seed 002 Table 2:
    M_r = -mu_r R* |F_n| w_rel/|w_rel|, capped at the torque that stops w_rel within one step.
    mu_r, mu_r_wall: - (particle-particle, particle-wall)."""
    mu_r: float = declared(unit="-", doc="rolling friction coefficient, particle-particle", rule=NON_NEGATIVE,
                           scene={"default": 0.03})
    mu_r_wall: Optional[float] = declared(None, unit="-", doc="rolling friction coefficient, particle-wall",
                                          rule=NON_NEGATIVE, scene={"default": 0.032})
    effect = "rolling-friction"

    def __post_init__(self):
        _wall_defaults(self, "mu_r")
        check_declared(self)


@dataclass(frozen=True)
class LiquidBridge:
    """Pendular liquid-bridge cohesion between particles (wet runs of seed 003).

    Force (Willett et al. 2000, Langmuir 16:9396, closed form for equal spheres, Eq. 15 there):
    F = 2 pi R gamma cos(theta) / (1 + 1.05 S sqrt(R/V) + 2.5 S^2 R/V), S = gap (m), V = bridge
    volume, R = 2 R1 R2/(R1 + R2) for unequal spheres (Derjaguin approximation).
    Rupture distance (Lian et al. 1993, J. Colloid Interface Sci. 161:138):
    S_c = (1 + theta/2) V^(1/3), theta in radians. A bridge forms on contact and acts until the gap
    exceeds S_c (hysteresis, tracked per pair). Particle-particle only.
    surface_tension gamma: N/m; contact_angle: deg (``theta`` in rad); bridge_volume V: m3 (a scene
    gives it as a fraction of one particle's volume, studies.scene.dem_params).
    """
    surface_tension: float = declared(unit="N/m", doc="liquid surface tension (water 0.072)", rule=POSITIVE,
                                      scene={"default": 0.072})
    contact_angle: float = declared(unit="deg", doc="liquid-solid contact angle", rule=("range", 0.0, 89.0, "[]"),
                                    scene={"default": 0.0})
    bridge_volume: float = declared(unit="m3", doc="liquid volume per bridge", rule=POSITIVE, scene={
        "unit": "-", "default": 1e-3, "doc": "liquid volume per bridge as a fraction of a particle volume"})
    effect = "cohesion-liquid-bridge"

    def __post_init__(self):
        check_declared(self)

    @property
    def theta(self) -> float:
        """The contact angle in radians."""
        return math.radians(self.contact_angle)

    def rupture_distance(self) -> float:
        """Lian et al. (1993): S_c = (1 + theta/2) V^(1/3), m."""
        return (1.0 + 0.5 * self.theta) * self.bridge_volume ** (1.0 / 3.0)


Friction = Union[CoulombFriction, FrictionDSHF]


# ----------------------------------------------------------------------------- walls
@dataclass(frozen=True)
class Walls:
    """Wall geometry (build with dem.walls helpers).

    planes: (P, 6) array of (point, inward unit normal) rows, one-sided half-spaces.
    triangles: (T, 3, 3) array of triangle vertices (m); contact with the closest feature.
    outlet_height: particles whose centre rises above it (m) are removed and counted; None = no outlet.
    domain_min, domain_max: (3,) bounds (m); a particle outside them is an escape error.
    """
    planes: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3, 3)))
    outlet_height: Optional[float] = None
    domain_min: tuple = (-1e3, -1e3, -1e3)
    domain_max: tuple = (1e3, 1e3, 1e3)

    def __post_init__(self):
        planes = np.ascontiguousarray(np.asarray(self.planes, dtype=np.float64).reshape(-1, 6))
        tris = np.ascontiguousarray(np.asarray(self.triangles, dtype=np.float64).reshape(-1, 3, 3))
        if not np.all(np.isfinite(planes)):
            _fail(self, "planes", "must be finite")
        norms = np.linalg.norm(planes[:, 3:], axis=1)
        if np.any(norms < 1e-12):
            _fail(self, "planes", "normals must be non-zero")
        planes[:, 3:] /= norms[:, None]
        if not np.all(np.isfinite(tris)):
            _fail(self, "triangles", "must be finite")
        area2 = np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)
        if np.any(area2 <= 0):
            _fail(self, "triangles", f"must be non-degenerate (zero area: {np.flatnonzero(area2 <= 0)[:5].tolist()})")
        object.__setattr__(self, "planes", planes)
        object.__setattr__(self, "triangles", tris)
        lo, hi = np.asarray(self.domain_min, float), np.asarray(self.domain_max, float)
        if lo.shape != (3,) or hi.shape != (3,) or np.any(hi <= lo):
            _fail(self, "domain_max", "must be a 3-vector above domain_min", (self.domain_min, self.domain_max))
        object.__setattr__(self, "domain_min", tuple(map(float, lo)))
        object.__setattr__(self, "domain_max", tuple(map(float, hi)))
        if self.outlet_height is not None and not math.isfinite(self.outlet_height):
            _fail(self, "outlet_height", "must be finite or None", self.outlet_height)


# ----------------------------------------------------------------------------- the configuration
@dataclass(frozen=True)
class DEMConfig:
    """Everything a DEM run needs besides the initial positions.

    radii: (N,) m; density: scalar or (N,) kg/m3; gravity: (3,) m/s2; dt: s;
    contact: the contact law; friction, rolling, cohesion: optional effects (None = off and not
    compiled); rotation: integrate angular velocity (off = not compiled; rolling needs it);
    walls: Walls; skin: Verlet skin (m), default 0.25 d_min; max_dt_fraction: the largest dt as a
    fraction of the critical time (contact duration for linear laws, default 0.2; Rayleigh time for
    Hertz, default 0.3) accepted; overlap_threshold: largest initial overlap accepted, as a
    fraction of the smaller radius.
    """
    radii: np.ndarray
    density: Union[float, np.ndarray]
    contact: ContactLaw
    dt: float
    gravity: tuple = (0.0, 0.0, -9.81)
    friction: Optional[Friction] = None
    rolling: Optional[RollingFriction] = None
    cohesion: Optional[LiquidBridge] = None
    rotation: bool = True
    walls: Walls = field(default_factory=Walls)
    skin: Optional[float] = None
    max_dt_fraction: Optional[float] = None
    overlap_threshold: float = 0.05

    def __post_init__(self):
        radii = np.ascontiguousarray(np.asarray(self.radii, dtype=np.float64).ravel())
        if radii.size == 0 or not np.all(np.isfinite(radii)) or np.any(radii <= 0):
            _fail(self, "radii", "must be a non-empty array of finite radii > 0")
        object.__setattr__(self, "radii", radii)
        dens = np.asarray(self.density, dtype=np.float64)
        dens = np.full(radii.size, float(dens)) if dens.ndim == 0 else np.ascontiguousarray(dens.ravel())
        if dens.shape != radii.shape or not np.all(np.isfinite(dens)) or np.any(dens <= 0):
            _fail(self, "density", f"must be > 0, scalar or one value per particle ({radii.size})")
        object.__setattr__(self, "density", dens)
        from dem.contact_laws import law_module, parameter_types   # the laws import this module
        laws = [t.__name__ for t in parameter_types()]
        if not isinstance(self.contact, parameter_types()):
            _fail(self, "contact", f"must be {', '.join(laws[:-1])} or {laws[-1]}", type(self.contact).__name__)
        if self.friction is not None and not isinstance(self.friction, (CoulombFriction, FrictionDSHF)):
            _fail(self, "friction", "must be CoulombFriction, FrictionDSHF or None", type(self.friction).__name__)
        if self.rolling is not None and not isinstance(self.rolling, RollingFriction):
            _fail(self, "rolling", "must be RollingFriction or None")
        if self.cohesion is not None and not isinstance(self.cohesion, LiquidBridge):
            _fail(self, "cohesion", "must be LiquidBridge or None")
        if self.rolling is not None and not self.rotation:
            _fail(self, "rolling", "needs rotation=True (rolling friction acts on angular velocity)")
        if not isinstance(self.walls, Walls):
            _fail(self, "walls", "must be a dem.params.Walls")
        _positive(self, "dt")
        g = np.asarray(self.gravity, dtype=np.float64)
        if g.shape != (3,) or not np.all(np.isfinite(g)):
            _fail(self, "gravity", "must be a finite 3-vector", self.gravity)
        object.__setattr__(self, "gravity", tuple(map(float, g)))
        if self.skin is None:
            object.__setattr__(self, "skin", 0.5 * float(radii.min()))
        _positive(self, "skin")
        if self.max_dt_fraction is None:
            object.__setattr__(self, "max_dt_fraction", law_module(self.contact).MAX_DT_FRACTION)
        _positive(self, "max_dt_fraction")
        if self.max_dt_fraction > 0.5:
            _fail(self, "max_dt_fraction", "must be <= 0.5 (beyond it explicit contact integration is unstable)",
                  self.max_dt_fraction)
        _non_negative(self, "overlap_threshold")

    @property
    def n(self) -> int:
        return int(self.radii.size)

    def masses(self) -> np.ndarray:
        """m = rho 4/3 pi r^3, kg."""
        return self.density * (4.0 / 3.0) * math.pi * self.radii ** 3
