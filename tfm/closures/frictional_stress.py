"""Frictional stress of dense solids: Johnson-Jackson pressure and Schaeffer viscosity.

Effects frictional-pressure and frictional-viscosity-schaeffer. Both vanish at and below the
friction packing limit alpha_fr (0.5 in seed 001 Table 2).
"""
import math

import ufl

PACKING_GAP_FLOOR = 1e-3
"""(alpha_max - alpha_s) is floored at this value in the Johnson-Jackson denominator, so the pressure
is very large (1e12 Pa with the defaults) but finite at and beyond the packing limit."""

STRAIN_RATE_FLOOR = 1e-8
"""Added to I_2D (1/s^2) before its square root: a bed at rest has finite frictional viscosity."""

MU_FRICTION_MAX = 1e3
"""Upper bound of the Schaeffer viscosity (Pa s), as MFIX's mu_s_max: a resting bed is nearly rigid."""


def frictional_pressure_johnson_jackson(alpha_s, alpha_fr, alpha_max, fr=0.05, n=2.0, p=5.0,
                                        gap_floor=PACKING_GAP_FLOOR):
    """p_fr = Fr (alpha_s - alpha_fr)^n / (alpha_max - alpha_s)^p for alpha_s > alpha_fr, else 0
    (Johnson & Jackson, J. Fluid Mech. 176 (1987) 67; Fr = 0.05 Pa, n = 2, p = 5)."""
    excess = ufl.max_value(alpha_s - alpha_fr, 0.0)
    gap = ufl.max_value(alpha_max - alpha_s, gap_floor)
    return fr * excess ** n / gap ** p


def frictional_viscosity_schaeffer(pressure, alpha_s, alpha_fr, i2d, angle_deg=28.5,
                                   strain_floor=STRAIN_RATE_FLOOR, mu_max=MU_FRICTION_MAX):
    """mu_fr = p sin(phi) / (2 sqrt(I_2D)) for alpha_s > alpha_fr, else 0 (Schaeffer, J. Differ.
    Equations 66 (1987) 19; seed 001 Table 2, phi = 28.5 deg), bounded by mu_max.

    ``pressure`` is the frictional pressure (Johnson-Jackson here; Fluent's "based-ktgf" option would
    pass the kinetic solids pressure); ``i2d`` the deviatoric second invariant of the strain rate."""
    mu = pressure * ufl.sin(angle_deg * math.pi / 180.0) / (2.0 * ufl.sqrt(i2d + strain_floor))
    return ufl.conditional(ufl.gt(alpha_s, alpha_fr), ufl.min_value(mu, mu_max), 0.0)
