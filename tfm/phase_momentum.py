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

The solids may take instead the skew-symmetric convection (``skew_convection``): the advective form
plus half the phase's continuity residual times u (Temam's device; for a variable density, Guermond &
Quartapelle 2000), which does no work on the discrete kinetic energy for any cellwise alpha.
"""
import ufl


def gas_stress(alpha, mu, u, grad=ufl.grad):
    """tau = alpha mu (grad u + grad u^T - 2/3 div(u) I), div u = tr grad u; ``grad`` the gradient of
    the coordinates (tfm.form_geometry: 3x3 with its hoop component in axisymmetric forms)."""
    g = grad(u)
    return alpha * mu * (g + g.T - 2.0 / 3.0 * ufl.tr(g) * ufl.Identity(g.ufl_shape[0]))


def phase_momentum_residual(u, v, p, alpha, rho, stress, beta, u_other, gravity, dx=ufl.dx,
                            u_n=None, alpha_n=None, dt=None, advective=False, grad=ufl.grad, skew_ds=None):
    """Residual of the momentum balance of the module docstring (steady when dt is None).

    ``stress`` is the phase's viscous stress tensor (``gas_stress`` or the solids' tau_s - p_s I).
    ``advective=True`` uses the form that continuity makes equivalent,
    alpha rho [(u - u^n)/dt + (grad u) u]: its discrete kinetic energy does not grow where the
    discrete velocity converges (div u < 0), which the divergence form's alpha rho u div u term does
    for a phase whose own continuity is not imposed on the velocity space (the solids).
    ``grad``: the gradient of the test function the stress is contracted with (tfm.form_geometry;
    the advection's gradient is the (r, z) plane's in either coordinates). The divergence form
    (``advective=False``) is planar only. ``skew_ds`` (the whole boundary's measure), with
    ``advective=True``: the convection in the skew-symmetric form of ``skew_convection`` and the
    inertia alpha^n rho (u - u^n)/dt (the old fraction: with the 1/2 rho (alpha - alpha^n)/dt u of
    ``skew_convection`` the discrete kinetic energy balance is exact, and the velocity's mass
    (alpha + alpha^n)/2 stays positive) instead of alpha rho [(u - u^n)/dt + (grad u) u]."""
    if not advective and grad is not ufl.grad:
        raise ValueError("phase_momentum_residual: the divergence form of the convection is planar only; "
                         "use advective=True with another coordinate system's gradient")
    if advective:
        convection = (alpha * rho * ufl.inner(ufl.grad(u) * u, v) * dx if skew_ds is None
                      else skew_convection(alpha, rho, u, v, dx, skew_ds, alpha_n, dt))
        residual = (convection
                    + ufl.inner(stress, grad(v)) * dx
                    + alpha * ufl.inner(ufl.grad(p), v) * dx
                    + beta * ufl.inner(u - u_other, v) * dx
                    - alpha * rho * ufl.inner(gravity, v) * dx)
        if dt is not None:
            mass = alpha if skew_ds is None else alpha_n
            residual += mass * rho * ufl.inner(u - u_n, v) / dt * dx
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


def skew_convection(alpha, rho, u, v, dx, ds, alpha_n=None, dt=None):
    """The convection of alpha rho [du/dt + (grad u) u] with half the continuity residual
    r = d(alpha)/dt + div(alpha u) added (zero for the exact solution: a consistent change),

        alpha rho (grad u) u + 1/2 rho r u,

    in weak form, the divergence integrated by parts so that alpha (DG0 or anything else) is never
    differentiated in space:

        1/2 alpha rho [((grad u) u) . v - ((grad v) u) . u] dx + 1/2 alpha rho (u . n)(u . v) ds
        [+ 1/2 rho (alpha - alpha^n)/dt u . v dx  with dt].

    Tested with v = u the dx part vanishes identically: the convection puts no kinetic energy into
    the discrete solution, whatever alpha does between cells (Temam 1968 for constant density;
    Guermond & Quartapelle 2000 for a variable one). The advective form alpha rho (grad u) u alone
    does not have this property where alpha jumps by orders of magnitude from cell to cell: at the
    surface of a packed bed its Galerkin form accelerated nearly empty nodes at several hundred
    m/s2 (docs/tfm.md). The caller adds the inertia alpha^n rho (u - u^n)/dt; with it and the
    1/2 rho (alpha - alpha^n)/dt u . v here, tested with v = u,

        alpha^n (u - u^n) . u + 1/2 (alpha - alpha^n) |u|^2
            = 1/2 (alpha |u|^2 - alpha^n |u^n|^2) + 1/2 alpha^n |u - u^n|^2,

    the change of the kinetic energy plus a dissipation of backward Euler (an identity of the
    algebra, tested in tests/tfm/test_phase_momentum.py)."""
    n = ufl.FacetNormal(ufl.domain.extract_unique_domain(u))
    form = (0.5 * alpha * rho * (ufl.inner(ufl.grad(u) * u, v) - ufl.inner(ufl.grad(v) * u, u)) * dx
            + 0.5 * alpha * rho * ufl.dot(u, n) * ufl.inner(u, v) * ds)
    if dt is not None:
        form += 0.5 * rho * (alpha - alpha_n) / dt * ufl.inner(u, v) * dx
    return form
