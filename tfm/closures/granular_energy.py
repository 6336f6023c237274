"""Terms of the granular energy (granular temperature) balance, seed 001 Eq. 3.

3/2 [d(alpha_s rho_s Theta)/dt + div(alpha_s rho_s Theta u_s)]
    = (-p_s I + tau_s) : grad u_s + div(k_Theta grad Theta) - gamma_Theta + phi_s

(seed 001 prints "- div(k grad Theta)"; the conduction term enters with a plus sign, as in Lun et
al. 1984 and the MFIX guide: heat flows down the temperature gradient).
"""
import math

import ufl


def collisional_dissipation(alpha_s, rho_s, d, theta, e, g0):
    """gamma_Theta = 12 (1 - e^2) alpha_s^2 rho_s g0 Theta^(3/2) / (d sqrt(pi)) (seed 001 Eq. 4;
    Lun et al. 1984)."""
    return 12.0 * (1.0 - e ** 2) * alpha_s ** 2 * rho_s * g0 * theta ** 1.5 / (d * math.sqrt(math.pi))


def dissipation_coefficient(alpha_s, rho_s, d, e, g0):
    """gamma_Theta / Theta^(3/2): the factor kept when the dissipation is linearised as
    gamma ~ coefficient * sqrt(Theta_old) * Theta (implicit in Theta)."""
    return 12.0 * (1.0 - e ** 2) * alpha_s ** 2 * rho_s * g0 / (d * math.sqrt(math.pi))


def interphase_exchange(beta, theta):
    """phi_s = -3 beta Theta (seed 001 Eq. 3; Gidaspow 1994): fluctuation energy lost to the gas."""
    return -3.0 * beta * theta


def conductivity_syamlal(alpha_s, rho_s, d, theta, e, g0):
    """k_Theta = 15 d rho_s alpha_s sqrt(pi Theta) / (4 (41 - 33 eta))
    [1 + 12/5 eta^2 (4 eta - 3) alpha_s g0 + 16/(15 pi) (41 - 33 eta) eta alpha_s g0], eta = (1 + e)/2
    (Syamlal, Rogers & O'Brien, MFIX theory guide 1993)."""
    eta = 0.5 * (1.0 + e)
    return (15.0 * d * rho_s * alpha_s * ufl.sqrt(math.pi * theta) / (4.0 * (41.0 - 33.0 * eta))
            * (1.0 + 2.4 * eta ** 2 * (4.0 * eta - 3.0) * alpha_s * g0
               + 16.0 / (15.0 * math.pi) * (41.0 - 33.0 * eta) * eta * alpha_s * g0))


def conductivity_gidaspow(alpha_s, rho_s, d, theta, e, g0):
    """k_Theta = 150 rho_s d sqrt(pi Theta) / (384 (1 + e) g0) [1 + 6/5 alpha_s g0 (1 + e)]^2
    + 2 alpha_s^2 rho_s d (1 + e) g0 sqrt(Theta/pi) (Gidaspow, Multiphase Flow and Fluidization 1994)."""
    return (150.0 * rho_s * d * ufl.sqrt(math.pi * theta) / (384.0 * (1.0 + e) * g0)
            * (1.0 + 1.2 * alpha_s * g0 * (1.0 + e)) ** 2
            + 2.0 * alpha_s ** 2 * rho_s * d * (1.0 + e) * g0 * ufl.sqrt(theta / math.pi))


def viscous_stress(mu_s, lambda_s, D, trace=None):
    """tau_s = 2 mu_s D + (lambda_s - 2/3 mu_s) tr(D) I (MFIX guide); ``trace`` overrides tr D."""
    tr = ufl.tr(D) if trace is None else trace
    return 2.0 * mu_s * D + (lambda_s - 2.0 / 3.0 * mu_s) * tr * ufl.Identity(D.ufl_shape[0])


CONDUCTIVITIES = {"syamlal": conductivity_syamlal, "gidaspow": conductivity_gidaspow}
