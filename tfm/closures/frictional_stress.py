"""Frictional stress of dense solids: frictional pressures, frictional viscosities, packing bound.

Effects (one group each, studies/scene/effect_catalog.py):
- frictional pressure: frictional-pressure-ktgf (Fluent's "based-ktgf", seed 001 Table 2),
  frictional-pressure (Johnson & Jackson 1987 with the finite gap floor of OpenFOAM's
  JohnsonJacksonSchaeffer model);
- frictional viscosity: frictional-viscosity-schaeffer (Schaeffer 1987),
  frictional-viscosity-srivastava-sundaresan (Srivastava & Sundaresan 2003).
All vanish at and below the friction packing limit alpha_fr (0.5 in seed 001 Table 2). Beyond the
packing limit alpha_max every solids pressure is continued by the soft packing bound
``packing_pressure``: the bed is held there by a stiff but finite pressure, not by rejecting steps.
"""
import math

import ufl

from tfm.closures.solids_pressure import solids_pressure_lun

STRAIN_RATE_FLOOR = 1e-8
"""Added to I_2D (1/s^2) before its square root: a bed at rest has finite frictional viscosity."""

MU_FRICTION_MAX = 1e3
"""Upper bound of the frictional viscosity (Pa s), as MFIX's mu_s_max: a resting bed is nearly rigid."""

PACKING_STIFFNESS = 1e8
"""Pa per unit solids fraction beyond alpha_max (``packing_pressure``): a static bed 1 m deep
(rho_s g H alpha_s of about 1.5e4 Pa for glass) is held 1.5e-4 above the packing limit."""

GAP_FLOOR = 0.05
"""Default floor of alpha_max - alpha_s in the Johnson-Jackson pressure: OpenFOAM's alphaDeltaMin of
the JohnsonJacksonSchaeffer model in the twoPhaseEulerFoam fluidisedBed tutorial. With seed 001's
alpha_fr 0.5 and alpha_max 0.65 the pressure is then 3.6 kPa at most (Fr = 0.05 Pa, n = 2, p = 5)."""


def packing_pressure(alpha_s, alpha_max, stiffness=PACKING_STIFFNESS):
    """p_pack = stiffness max(alpha_s - alpha_max, 0): the soft bound of the packing limit, added to
    the solids pressure whatever the frictional model (zero in every admissible state)."""
    return stiffness * ufl.max_value(alpha_s - alpha_max, 0.0)


def frictional_pressure_johnson_jackson(alpha_s, alpha_fr, alpha_max, fr=0.05, n=2.0, p=5.0,
                                        gap_floor=GAP_FLOOR):
    """p_fr = Fr (alpha_s - alpha_fr)^n / max(alpha_max - alpha_s, gap_floor)^p for alpha_s > alpha_fr,
    else 0 (Johnson & Jackson, J. Fluid Mech. 176 (1987) 67, Fr = 0.05 Pa, n = 2, p = 5; the gap floor
    is alphaDeltaMin of OpenFOAM's JohnsonJacksonSchaeffer frictional stress)."""
    excess = ufl.max_value(alpha_s - alpha_fr, 0.0)
    gap = ufl.max_value(alpha_max - alpha_s, gap_floor)
    return fr * excess ** n / gap ** p


def frictional_pressure_ktgf(alpha_s, alpha_fr, rho_s, theta, e, g0):
    """p_fr = p_s,Lun = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0] for alpha_s > alpha_fr, else 0:
    Fluent's "based-ktgf" frictional pressure (the kinetic-theory solids pressure taken as the
    frictional one; seed 001 Table 2; Lun et al. 1984). It is the pressure the frictional viscosity
    scales with; the solids momentum carries the kinetic-theory pressure once."""
    return ufl.conditional(ufl.gt(alpha_s, alpha_fr), solids_pressure_lun(alpha_s, rho_s, theta, e, g0), 0.0)


def frictional_viscosity_schaeffer(pressure, alpha_s, alpha_fr, i2d, angle_deg=28.5,
                                   strain_floor=STRAIN_RATE_FLOOR, mu_max=MU_FRICTION_MAX):
    """mu_fr = p_fr sin(phi) / (2 sqrt(I_2D)) for alpha_s > alpha_fr, else 0 (Schaeffer, J. Differ.
    Equations 66 (1987) 19; seed 001 Table 2, phi = 28.5 deg), bounded by mu_max.

    ``pressure`` is the frictional pressure of the scene's frictional-pressure effect; ``i2d`` the
    deviatoric second invariant of the strain rate."""
    mu = pressure * ufl.sin(angle_deg * math.pi / 180.0) / (2.0 * ufl.sqrt(i2d + strain_floor))
    return ufl.conditional(ufl.gt(alpha_s, alpha_fr), ufl.min_value(mu, mu_max), 0.0)


def frictional_viscosity_srivastava_sundaresan(pressure, alpha_s, alpha_fr, i2d, theta, d, angle_deg=28.5,
                                               mu_max=MU_FRICTION_MAX):
    """mu_fr = sqrt(2) p_fr sin(phi) / (2 sqrt(S:S + Theta/d^2)) for alpha_s > alpha_fr, else 0, with
    S the deviatoric strain rate (S:S = 2 I_2D): Srivastava & Sundaresan, Powder Technol. 129 (2003)
    72, Eq. 19 at the critical state (the dilatancy factor n - (n - 1)(p/p_c)^(1/(n-1)) equal to 1).
    The fluctuations Theta/d^2 keep it finite in a bed at rest; bounded by mu_max."""
    mu = (math.sqrt(2.0) * pressure * ufl.sin(angle_deg * math.pi / 180.0)
          / (2.0 * ufl.sqrt(2.0 * i2d + theta / d ** 2 + STRAIN_RATE_FLOOR)))
    return ufl.conditional(ufl.gt(alpha_s, alpha_fr), ufl.min_value(mu, mu_max), 0.0)
