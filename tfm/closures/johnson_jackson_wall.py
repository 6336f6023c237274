"""Johnson-Jackson partial-slip wall for the solids (effects wall-johnson-jackson and
wall-johnson-jackson-li-benyahia).

Johnson & Jackson, J. Fluid Mech. 176 (1987) 67, in the form of the Fluent and MFIX guides; seed 001
section 3.5 uses specularity 0.4. Both terms enter the weak forms as boundary integrals.

The specularity phi' is either a constant (wall-johnson-jackson) or that of Li & Benyahia (2012),
who derived it from the particle-wall friction coefficient mu_w and restitution e_w of a flat
frictional wall and the slip ratio r = |u_slip| / sqrt(3 Theta) (their Eqs. for phi(r) and the fit
of phi_0(k)):

    k = 7/2 mu_w (1 + e_w)
    phi' = phi_0 - 7 sqrt(6 pi) phi_0^2 r / (8 k)     for r <= r* = 4 k / (7 sqrt(6 pi) phi_0)
    phi' = 2 k / (7 sqrt(6 pi) r)                     for r > r* (every collision slides: Coulomb)

The two branches meet at r* with the same value and slope. Above r* the wall shear
c_w |u_slip| = pi sqrt(3)/6 phi' alpha_s rho_s g0 sqrt(Theta) |u_slip| / alpha_max no longer
depends on the slip: it is mu_w times a normal stress proportional to alpha_s rho_s g0 Theta.
"""
import math

import ufl

SQRT3 = math.sqrt(3.0)
SQRT_6PI = math.sqrt(6.0 * math.pi)

PHI0_FIT = (-0.0012596340709032689, 0.10645510095633175, -0.04281476447854031, 0.009759402181229842,
            -0.0012508257938705263, 0.00008369829630479206, -0.000002269550565981776)
"""phi_0(k) = sum c_i k^i for k > 0.2: Li & Benyahia's (2012) fit of their phi at r -> 0, with the
coefficients of MFIX's implementation of their wall (keyword BC_JJ_M)."""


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


def li_benyahia_k(friction_wall, restitution_wall):
    """k = 7/2 mu_w (1 + e_w) (Li & Benyahia 2012)."""
    return 3.5 * friction_wall * (1.0 + restitution_wall)


def li_benyahia_phi0(k):
    """phi_0, the specularity as the slip ratio goes to zero: 2 k / (7 pi) for k <= 0.2 (their small-
    friction limit), the polynomial PHI0_FIT above."""
    if k <= 0.2:
        return 2.0 * k / (7.0 * math.pi)
    return sum(c * k ** i for i, c in enumerate(PHI0_FIT))


def li_benyahia_parts(friction_wall, restitution_wall):
    """(k, phi_0, r*) of Li & Benyahia's (2012) specularity for mu_w and e_w (module docstring)."""
    k = li_benyahia_k(friction_wall, restitution_wall)
    phi0 = li_benyahia_phi0(k)
    return k, phi0, 4.0 * k / (7.0 * SQRT_6PI * phi0)


def li_benyahia_branches(r, k, phi0, r_star, maximum):
    """(phi_0 - 7 sqrt(6 pi) phi_0^2 r / (8 k), 2 k / (7 sqrt(6 pi) max(r, r*))): the two branches of
    phi'(r), the first for r <= r*, the second above; ``maximum`` is ufl.max_value or numpy.maximum."""
    return (phi0 - 7.0 * SQRT_6PI * phi0 ** 2 * r / (8.0 * k), 2.0 * k / (7.0 * SQRT_6PI * maximum(r, r_star)))


THETA_MIN = 1e-10
"""Theta (m2/s2) below which the slip ratio takes THETA_MIN (an algebraic Theta can be 0)."""


def li_benyahia_specularity(slip_speed, theta, friction_wall, restitution_wall):
    """phi'(r) of Li & Benyahia (2012), r = |u_slip| / sqrt(3 max(Theta, THETA_MIN)), as UFL:
    ``slip_speed`` (m/s) and ``theta`` (m2/s2) UFL expressions (tfm.granular_couette_ode has the numpy
    form)."""
    k, phi0, r_star = li_benyahia_parts(friction_wall, restitution_wall)
    r = slip_speed / ufl.sqrt(3.0 * ufl.max_value(theta, THETA_MIN))
    linear, sliding = li_benyahia_branches(r, k, phi0, r_star, ufl.max_value)
    return ufl.conditional(ufl.le(r, r_star), linear, sliding)
