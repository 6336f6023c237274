"""Johnson-Jackson partial-slip wall for the solids (effect wall-johnson-jackson).

Johnson & Jackson, J. Fluid Mech. 176 (1987) 67, in the form of the Fluent and MFIX guides; seed 001
section 3.5 uses specularity 0.4. Both terms enter the weak forms as boundary integrals.
"""
import math

import ufl

SQRT3 = math.sqrt(3.0)


def wall_shear_coefficient(alpha_s, rho_s, theta, g0, alpha_max, specularity):
    """c_w in tau_w = -c_w u_s,slip: c_w = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta) / (6 alpha_max)."""
    return math.pi * SQRT3 * specularity * alpha_s * rho_s * g0 * ufl.sqrt(theta) / (6.0 * alpha_max)


def wall_energy_flux(alpha_s, rho_s, theta, g0, alpha_max, specularity, e_wall, slip_speed_sq):
    """q_w = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta) |u_s,slip|^2 / (6 alpha_max)
    - sqrt(3) pi (1 - e_w^2) alpha_s rho_s g0 Theta^(3/2) / (4 alpha_max):
    energy produced by slip minus that dissipated in wall collisions (into the domain, W/m2)."""
    production = wall_shear_coefficient(alpha_s, rho_s, theta, g0, alpha_max, specularity) * slip_speed_sq
    dissipation = SQRT3 * math.pi * (1.0 - e_wall ** 2) * alpha_s * rho_s * g0 * theta ** 1.5 / (4.0 * alpha_max)
    return production - dissipation
