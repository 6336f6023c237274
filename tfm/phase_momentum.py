"""Weak forms of one phase's continuity and momentum balances (seed 001 Eqs. 1-2).

Momentum of phase q with the other phase moving at u_o (drag R = beta (u_o - u_q), Eq. 29):

    d(alpha rho u)/dt + div(alpha rho u u) = -alpha grad p + div tau + alpha rho g + beta (u_o - u) [- grad p_s]

tested with v:

    (alpha rho u - alpha^n rho u^n)/dt . v + div(alpha rho u (x) u) . v + tau : grad v + alpha grad p . v
    + beta (u - u_o) . v - alpha rho g . v = 0

with the gas stress tau = alpha mu (grad u + grad u^T - 2/3 div u I) (Newtonian, per unit volume of
mixture). The solids use the same operator with tau_s - p_s I from tfm.closures. Continuity of an
incompressible phase: (alpha - alpha^n)/dt + div(alpha u) = 0, tested with q.
The convective term is kept in the divergence form of the equation; with continuous P2 velocities it
is integrable as written (tests/tfm/test_flow_mms.py: P2-P1, orders 3/2/2 in h).
"""
import ufl


def gas_stress(alpha, mu, u, grad=ufl.grad):
    """tau = alpha mu (grad u + grad u^T - 2/3 div(u) I), div u = tr grad u; ``grad`` the gradient of
    the coordinates (tfm.form_geometry: 3x3 with its hoop component in axisymmetric forms)."""
    g = grad(u)
    return alpha * mu * (g + g.T - 2.0 / 3.0 * ufl.tr(g) * ufl.Identity(g.ufl_shape[0]))


def phase_momentum_residual(u, v, p, alpha, rho, stress, beta, u_other, gravity, dx=ufl.dx,
                            u_n=None, alpha_n=None, dt=None, advective=False, grad=ufl.grad):
    """Residual of the momentum balance of the module docstring (steady when dt is None).

    ``stress`` is the phase's viscous stress tensor (``gas_stress`` or the solids' tau_s - p_s I).
    ``advective=True`` uses the form that continuity makes equivalent,
    alpha rho [(u - u^n)/dt + (grad u) u]: its discrete kinetic energy does not grow where the
    discrete velocity converges (div u < 0), which the divergence form's alpha rho u div u term does
    for a phase whose own continuity is not imposed on the velocity space (the solids).
    ``grad``: the gradient of the test function the stress is contracted with (tfm.form_geometry;
    the advection's gradient is the (r, z) plane's in either coordinates). The divergence form
    (``advective=False``) is planar only."""
    if not advective and grad is not ufl.grad:
        raise ValueError("phase_momentum_residual: the divergence form of the convection is planar only; "
                         "use advective=True with another coordinate system's gradient")
    if advective:
        residual = (alpha * rho * ufl.inner(ufl.grad(u) * u, v) * dx
                    + ufl.inner(stress, grad(v)) * dx
                    + alpha * ufl.inner(ufl.grad(p), v) * dx
                    + beta * ufl.inner(u - u_other, v) * dx
                    - alpha * rho * ufl.inner(gravity, v) * dx)
        if dt is not None:
            residual += alpha * rho * ufl.inner(u - u_n, v) / dt * dx
        return residual
    residual = (ufl.inner(ufl.div(alpha * rho * ufl.outer(u, u)), v) * dx
                + ufl.inner(stress, grad(v)) * dx
                + alpha * ufl.inner(ufl.grad(p), v) * dx
                + beta * ufl.inner(u - u_other, v) * dx
                - alpha * rho * ufl.inner(gravity, v) * dx)
    if dt is not None:
        residual += ufl.inner(alpha * rho * u - alpha_n * rho * u_n, v) / dt * dx
    return residual


def phase_continuity_residual(u, q, alpha, dx=ufl.dx, alpha_n=None, dt=None):
    """Residual of (alpha - alpha^n)/dt + div(alpha u) = 0 tested with q (steady when dt is None)."""
    residual = ufl.div(alpha * u) * q * dx
    if dt is not None:
        residual += (alpha - alpha_n) / dt * q * dx
    return residual
