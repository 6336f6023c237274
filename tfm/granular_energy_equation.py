"""Weak form of the granular energy balance (seed 001 Eq. 3; effect granular-temperature-pde).

3/2 [d(alpha_s rho_s Theta)/dt + div(alpha_s rho_s Theta u_s)]
    = (-p_s I + tau_s):grad u_s + div(k_Theta grad Theta) - gamma_Theta - 3 beta Theta

Time: backward Euler. The dissipation gamma = D Theta^(3/2) (seed 001 Eq. 4, D from
``closures.granular_energy.dissipation_coefficient``) is linearised as D sqrt(Theta^n) Theta^(n+1),
and the exchange -3 beta Theta is implicit, so each step is one linear solve whose sink terms are
implicit: for a homogeneous bed Theta^(n+1) = Theta^n / (1 + dt c sqrt(Theta^n)) > 0, which keeps
Theta >= 0 (first order in dt, tests/tfm/test_granular_energy_verification.py).
Production and the coefficients (k, D, beta, p_s, tau_s) are the caller's, evaluated from the
previous iterate. Wall flux q_w (Johnson-Jackson, into the domain) enters as a boundary source.

For v in V:  3/2 (alpha_s rho_s Theta - alpha_s^n rho_s Theta^n)/dt v - 3/2 alpha_s rho_s Theta u_s . grad v
             + k grad Theta . grad v + (D sqrt(Theta^n) + 3 beta) Theta v = production v  (+ q_w v ds)
(the convective term in conservative form; its boundary term vanishes where u_s . n = 0).
"""
import ufl


def granular_energy_form(theta, v, theta_n, alpha_s, alpha_s_n, rho_s, u_s, dt, conductivity,
                         dissipation_coefficient, beta, production, dx=ufl.dx, wall_flux=None, ds=None):
    """Residual F(theta; v) of the module docstring, linear in ``theta`` (a TrialFunction or Function).

    Returns F; ``ufl.lhs(F)`` and ``ufl.rhs(F)`` give the bilinear and linear forms."""
    accumulation = 1.5 * rho_s * (alpha_s * theta - alpha_s_n * theta_n) / dt * v * dx
    convection = -1.5 * rho_s * alpha_s * theta * ufl.inner(u_s, ufl.grad(v)) * dx
    conduction = conductivity * ufl.inner(ufl.grad(theta), ufl.grad(v)) * dx
    sinks = (dissipation_coefficient * ufl.sqrt(ufl.max_value(theta_n, 0.0)) + 3.0 * beta) * theta * v * dx
    sources = production * v * dx
    residual = accumulation + convection + conduction + sinks - sources
    if wall_flux is not None:
        residual -= wall_flux * v * ds
    return residual
