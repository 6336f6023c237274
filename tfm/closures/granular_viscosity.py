"""Kinetic-collisional shear viscosity mu_s and bulk viscosity lambda_s of the solids.

Effects viscosity-syamlal-obrien, viscosity-gidaspow and bulk-viscosity-lun. The viscosities are the
full ones of the MFIX guide and Gidaspow (1994): the collisional part carries alpha_s^2 (Fluent's
guide prints each with one alpha_s as a trailing factor). The Gidaspow kinetic part tends to the
dilute Chapman-Enskog value 5 sqrt(pi)/96 rho_s d sqrt(Theta) at e = 1.
"""
import math

import ufl


def collisional_viscosity(alpha_s, rho_s, d, theta, e, g0):
    """mu_s,col = 4/5 alpha_s^2 rho_s d g0 (1 + e) sqrt(Theta/pi) (Lun et al. 1984; Gidaspow 1994)."""
    return 0.8 * alpha_s ** 2 * rho_s * d * g0 * (1.0 + e) * ufl.sqrt(theta / math.pi)


def viscosity_syamlal_obrien(alpha_s, rho_s, d, theta, e, g0):
    """mu_s = mu_s,col + alpha_s rho_s d sqrt(pi Theta) / (6 (3 - e)) [1 + 2/5 (1 + e)(3e - 1) alpha_s g0]
    (Syamlal, Rogers & O'Brien, MFIX theory guide 1993; seed 001 Table 2)."""
    kinetic = (alpha_s * rho_s * d * ufl.sqrt(math.pi * theta) / (6.0 * (3.0 - e))
               * (1.0 + 0.4 * (1.0 + e) * (3.0 * e - 1.0) * alpha_s * g0))
    return collisional_viscosity(alpha_s, rho_s, d, theta, e, g0) + kinetic


def viscosity_gidaspow(alpha_s, rho_s, d, theta, e, g0):
    """mu_s = mu_s,col + 10 rho_s d sqrt(pi Theta) / (96 (1 + e) g0) [1 + 4/5 g0 alpha_s (1 + e)]^2
    (Gidaspow, Multiphase Flow and Fluidization, 1994)."""
    kinetic = (10.0 * rho_s * d * ufl.sqrt(math.pi * theta) / (96.0 * (1.0 + e) * g0)
               * (1.0 + 0.8 * g0 * alpha_s * (1.0 + e)) ** 2)
    return collisional_viscosity(alpha_s, rho_s, d, theta, e, g0) + kinetic


def bulk_viscosity_lun(alpha_s, rho_s, d, theta, e, g0):
    """lambda_s = 4/3 alpha_s^2 rho_s d g0 (1 + e) sqrt(Theta/pi) (Lun et al. 1984; seed 001 Table 2)."""
    return 4.0 / 3.0 * alpha_s ** 2 * rho_s * d * g0 * (1.0 + e) * ufl.sqrt(theta / math.pi)


VISCOSITIES = {
    "viscosity-syamlal-obrien": viscosity_syamlal_obrien,
    "viscosity-gidaspow": viscosity_gidaspow,
}
"""Shear viscosity closures by effect name (studies/scene/effect_catalog.py)."""
