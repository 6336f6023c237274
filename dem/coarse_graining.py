"""Coarse-grained DEM (effect coarse-graining): parcels of diameter s d, each standing for s^3 particles
of diameter d, with the scaling of Bierwisch et al. (2009).

Bierwisch, Kraft, Riedel and Moseler (2009, J. Mech. Phys. Solids 57: 10-31) scale the particle
system by a length factor s at the same material, the same bulk density and the same velocity field:
every length of a contact scales with s, the parcel's mass with s^3, and the contact forces with s^2,
so that the bulk stress (force per parcel cross-section, ~ F/(s d)^2) and the strain (overlap per
diameter) are those of the original packing, and the parcel's restitution is the particle's. For the
contact laws of dem.params that gives:

- linear spring-dashpot (seed 001):     K_s = s K (N/m; the tangential spring k_t = ratio K follows),
  restitution eta unchanged; the damping gamma = -2 m12 ln(eta)/t_coll is computed from the parcel's
  m12 (~ s^3) and K_s, so gamma ~ s^2 and t_coll = f_loss sqrt(m12/K_s) ~ s;
- granular Hooke (seed 003):            k_n, k_t ~ s; gamma_n, gamma_t ~ s^2 when absolute (kg/s),
  ~ 1/s when per unit mass (1/s: gamma m12 ~ s^2); with these gamma/(2 m12) t_c and the restitution
  are unchanged;
- Hertz-Mindlin (seed 002):             the same E, nu and e at the parcel's radius: F_n = 4/3 E*
  sqrt(s R) (s delta)^3/2 = s^2 F_n, the Tsuji damping c sqrt(m* S_n) ~ s^2 with the same c; as
  velocities are unchanged, the reference impact speed of the discrete damping calibration is the
  particle's sqrt(2 |g| d), not the parcel's (dem.contact_laws.hertz_mindlin.reference_speed);
- Coulomb and speed-dependent friction: the same coefficients (forces ratio).

Gas-particle forces on a parcel (Sakai & Koshizuka 2009, Chem. Eng. Sci. 64: 533-539, the same
assumption of s^3 particles moving together):

- drag: F_parcel = s^3 F(d), the drag of one particle at its own diameter d and particle Reynolds
  number rho_g d |u_g - u_s| / mu_g, times the particles it stands for; with the per-particle
  coefficient K = beta V_p/(1 - eps) of coupling.momentum_exchange this is beta evaluated at d
  (``drag_diameter``) times the parcel's volume V_parcel = s^3 V_p;
- gravity, buoyancy and the pressure-gradient force: by the parcel's volume (its mass is s^3 m),
  exactly s^3 times one particle's, so nothing changes in their formulas;
- void fraction: from the parcels' volumes. A parcel's volume is the volume of the s^3 particles it
  stands for (pi (s d)^3/6 = s^3 pi d^3/6), so the centre-count field is the particles' (up to where
  the centres fall): the same thing, no correction.

Collision frequency: at the same solids fraction and velocity field the parcels' mean free path is
s times the particles', so each parcel collides s times less often (and each collision lasts s times
longer, t_c ~ s); the dissipation per volume is the same because the restitution is. The DEM step may
be s times larger at the same fraction of the contact time: with N/s^3 parcels the DEM costs about
s^-4 of the particles' (the gas, on the same mesh, costs the same).

Not scaled (refused by ``refused_combinations``, rather than run with a scaling nothing here checks):
rolling friction (with the same mu_r its torque mu_r R* |F_n| ~ s^3 against the parcel's inertia
~ s^5 would keep the spin self-similar, but no case verifies it), liquid-bridge cohesion (the bridge
force 2 pi R gamma ~ s falls short of the s^2 of the contact forces; published coarse-grained
cohesion models scale it differently) and the shear lift, Magnus force and rotational drag of
coupling.interphase_forces (their d^2, d^3 and d^5 would be the parcel's, not s^3 times a particle's).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from meshes.parameter_fields import check_declared, declared

FACTOR_RULE = ("range", 1.0, math.inf, "[)")


@dataclass(frozen=True)
class CoarseGraining:
    """Parcels of diameter factor * d standing for factor^3 particles of diameter d (Bierwisch et al.
    2009 contact scaling, Sakai & Koshizuka 2009 drag per parcel)."""
    factor: float = declared(unit="-", doc="parcel diameter over particle diameter s (parcels stand for s^3 "
                             "particles)", rule=FACTOR_RULE, scene={"default": 2.0})
    effect = "coarse-graining"

    def __post_init__(self):
        check_declared(self)


def parcel_count(particles: int, s: float) -> int:
    """Parcels standing for ``particles`` particles: round(N / s^3), at least 1 (the nearest whole
    number, so the solids volume N_parcels (s d)^3 differs from N d^3 by at most half a parcel)."""
    return max(1, int(round(particles / s ** 3)))


def parcel_diameter(d: float, s: float) -> float:
    """s d, m."""
    return s * d


def drag_diameter(parcel_d, s: float):
    """The diameter the drag law is evaluated at: the particle's, parcel_d / s (m)."""
    return parcel_d / s


def scaled_contact(law, s: float, particle_diameter: float, gravity: float = 9.81):
    """The dem.params contact law of the parcels (module docstring): s = 1 returns ``law`` itself."""
    if s == 1.0:
        return law
    from dem.params import GranularHooke, HertzMindlin, LinearSpringDashpot
    if isinstance(law, LinearSpringDashpot):
        return dataclasses.replace(law, stiffness=s * law.stiffness, stiffness_wall=s * law.stiffness_wall)
    if isinstance(law, GranularHooke):
        damp = 1.0 / s if law.damping_per_unit_mass else s * s
        return dataclasses.replace(law, k_n=s * law.k_n, k_t=s * law.k_t, k_n_wall=s * law.k_n_wall,
                                   k_t_wall=s * law.k_t_wall, gamma_n=damp * law.gamma_n,
                                   gamma_t=damp * law.gamma_t, gamma_n_wall=damp * law.gamma_n_wall,
                                   gamma_t_wall=damp * law.gamma_t_wall)
    if isinstance(law, HertzMindlin):
        if law.impact_speed is None and law.damping_calibration == "discrete":
            return dataclasses.replace(law, impact_speed=math.sqrt(2.0 * abs(gravity) * particle_diameter))
        return law
    raise TypeError(f"coarse-graining has no scaling for the contact law {type(law).__name__}")


REFUSED = ("rolling-friction", "cohesion-liquid-bridge", "lift-saffman", "magnus", "rotational-drag")
"""Effects coarse-graining does not scale (module docstring)."""


def refused_combinations(effect_names) -> list:
    """The effects among ``effect_names`` that coarse-graining refuses to run with."""
    return [name for name in REFUSED if name in effect_names]
