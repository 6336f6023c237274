"""Frictional stress of dense solids: Johnson-Jackson pressure and Schaeffer viscosity.

Effects frictional-pressure and frictional-viscosity-schaeffer. Both vanish at and below the
friction packing limit alpha_fr (0.5 in seed 001 Table 2).
"""
import math

import ufl

PACKING_GAP_FLOOR = 1e-3
"""Beyond alpha_max - PACKING_GAP_FLOOR the Johnson-Jackson pressure is continued by its tangent
(value 1.1e12 Pa and slope 5.6e15 Pa with the defaults), so it stays finite, C1 and strictly
increasing at and past the packing limit: a compressed bed is always pushed back, which an implicit
(Newton) treatment of the solids pressure needs, and a bed cannot creep past alpha_max at no cost."""

STRAIN_RATE_FLOOR = 1e-8
"""Added to I_2D (1/s^2) before its square root: a bed at rest has finite frictional viscosity."""

MU_FRICTION_MAX = 1e3
"""Upper bound of the Schaeffer viscosity (Pa s), as MFIX's mu_s_max: a resting bed is nearly rigid."""


def frictional_pressure_johnson_jackson(alpha_s, alpha_fr, alpha_max, fr=0.05, n=2.0, p=5.0,
                                        gap_floor=PACKING_GAP_FLOOR):
    """p_fr = Fr (alpha_s - alpha_fr)^n / (alpha_max - alpha_s)^p for alpha_s > alpha_fr, else 0
    (Johnson & Jackson, J. Fluid Mech. 176 (1987) 67; Fr = 0.05 Pa, n = 2, p = 5); for alpha_s above
    a0 = alpha_max - gap_floor the tangent p_fr(a0) + p_fr'(a0) (alpha_s - a0),
    p_fr'(a0) = p_fr(a0) [n/(a0 - alpha_fr) + p/gap_floor]."""
    excess = ufl.max_value(alpha_s - alpha_fr, 0.0)
    gap = ufl.max_value(alpha_max - alpha_s, gap_floor)
    a0 = alpha_max - gap_floor
    p0 = fr * (a0 - alpha_fr) ** n / gap_floor ** p
    slope0 = p0 * (n / (a0 - alpha_fr) + p / gap_floor)
    return ufl.conditional(ufl.gt(alpha_s, a0), p0 + slope0 * (alpha_s - a0), fr * excess ** n / gap ** p)


def frictional_viscosity_schaeffer(pressure, alpha_s, alpha_fr, i2d, angle_deg=28.5,
                                   strain_floor=STRAIN_RATE_FLOOR, mu_max=MU_FRICTION_MAX):
    """mu_fr = p sin(phi) / (2 sqrt(I_2D)) for alpha_s > alpha_fr, else 0 (Schaeffer, J. Differ.
    Equations 66 (1987) 19; seed 001 Table 2, phi = 28.5 deg), bounded by mu_max.

    ``pressure`` is the frictional pressure (Johnson-Jackson here; Fluent's "based-ktgf" option would
    pass the kinetic solids pressure); ``i2d`` the deviatoric second invariant of the strain rate."""
    mu = pressure * ufl.sin(angle_deg * math.pi / 180.0) / (2.0 * ufl.sqrt(i2d + strain_floor))
    return ufl.conditional(ufl.gt(alpha_s, alpha_fr), ufl.min_value(mu, mu_max), 0.0)
