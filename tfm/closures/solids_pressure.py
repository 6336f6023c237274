"""Kinetic-collisional solids pressure (effect solids-pressure-lun)."""


def solids_pressure_lun(alpha_s, rho_s, theta, e, g0):
    """p_s = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0] (Lun et al., J. Fluid Mech. 140 (1984)
    223; seed 001 Table 2). The first term is the kinetic (streaming) part, the second collisional."""
    return alpha_s * rho_s * theta * (1.0 + 2.0 * (1.0 + e) * alpha_s * g0)
