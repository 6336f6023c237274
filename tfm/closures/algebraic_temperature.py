"""Algebraic (local-equilibrium) granular temperature (effect granular-temperature-algebraic).

Seed 001 Eq. 3 without accumulation, convection and conduction: production by the solids stress
balances collisional dissipation and the loss to the gas,

    -p_s,col tr D + 2 mu_s D:D + (lambda_s - 2/3 mu_s) (tr D)^2 = gamma_Theta + 3 beta Theta,

with p_s,col = K1 alpha_s^2 Theta, mu_s = K3 alpha_s sqrt(Theta) (Syamlal-O'Brien),
lambda_s - 2/3 mu_s = K2 alpha_s sqrt(Theta) (Lun), gamma_Theta = K4 alpha_s^2 Theta^(3/2) (Eq. 4):

    K1 = 2 (1 + e) rho_s g0
    K2 = 4 d rho_s (1 + e) alpha_s g0 / (3 sqrt(pi)) - 2/3 K3
    K3 = d rho_s / 2 {sqrt(pi) / (3 (3 - e)) [1 + 2/5 (1 + e)(3e - 1) alpha_s g0] + 8 alpha_s g0 (1 + e) / (5 sqrt(pi))}
    K4 = 12 (1 - e^2) rho_s g0 / (d sqrt(pi))

Divided by alpha_s sqrt(Theta) this is a quadratic in x = sqrt(Theta):
K4 alpha_s x^2 + (K1 alpha_s tr D + 3 beta/alpha_s) x - (K2 (tr D)^2 + 2 K3 D:D) = 0, whose
non-negative root is the closed form of Syamlal et al. (MFIX 1993) and van Wachem et al. (AIChE J.
47 (2001) 1035) when beta = 0. The kinetic part of p_s is neglected, as in those sources (dense flow).
"""
import math

import ufl

ALPHA_S_FLOOR = 1e-6
"""alpha_s is floored here in the divisions of the closed form; Theta -> 0 in gas-only cells anyway."""


def algebraic_coefficients(alpha_s, rho_s, d, e, g0):
    """(K1, K2, K3, K4) of the module docstring."""
    sqrt_pi = math.sqrt(math.pi)
    k1 = 2.0 * (1.0 + e) * rho_s * g0
    k3 = 0.5 * d * rho_s * (sqrt_pi / (3.0 * (3.0 - e)) * (1.0 + 0.4 * (1.0 + e) * (3.0 * e - 1.0) * alpha_s * g0)
                            + 8.0 * alpha_s * g0 * (1.0 + e) / (5.0 * sqrt_pi))
    k2 = 4.0 * d * rho_s * (1.0 + e) * alpha_s * g0 / (3.0 * sqrt_pi) - 2.0 / 3.0 * k3
    k4 = 12.0 * (1.0 - e ** 2) * rho_s * g0 / (d * sqrt_pi)
    return k1, k2, k3, k4


def algebraic_granular_temperature(alpha_s, rho_s, d, e, g0, D, beta=0.0, trace=None):
    """Theta = {[-b + sqrt(b^2 + 4 a c)] / (2 a)}^2 with a = K4 alpha_s, b = K1 alpha_s tr D + 3 beta/alpha_s,
    c = K2 (tr D)^2 + 2 K3 D:D (module docstring); ``trace`` overrides tr D (axisymmetric)."""
    k1, k2, k3, k4 = algebraic_coefficients(alpha_s, rho_s, d, e, g0)
    a_s = ufl.max_value(alpha_s, ALPHA_S_FLOOR)
    tr = ufl.tr(D) if trace is None else trace
    a = k4 * a_s
    b = k1 * a_s * tr + 3.0 * beta / a_s
    c = k2 * tr ** 2 + 2.0 * k3 * ufl.inner(D, D)
    root = (-b + ufl.sqrt(b ** 2 + 4.0 * a * c)) / (2.0 * a)
    return ufl.max_value(root, 0.0) ** 2
