"""Standard wall functions of the k-epsilon gas (Launder & Spalding 1974), applied at the wall nodes
of a mesh whose first cells reach into the log layer: the wall's velocity nodes stand for the flow
at y_p, half the height of the wall's cell (the first cell's centre in a finite-volume code), and

    u . n = 0,   wall shear tau_w = -rho u_tau u_t/u+(y_p+),   u_tau = C_mu^(1/4) k^(1/2),
    u+ = (1/kappa) ln(E y+) for y+ = y_p u_tau/nu >= Y_PLUS, u+ = y+ below (viscous sublayer),
    zero flux of k,   eps = u_tau^3/(kappa y_p) = C_mu^(3/4) k^(3/2)/(kappa y_p),

with kappa = 0.41 and E = 9.8 (the log law u+ = (1/kappa) ln y+ + 5.2, Pope 2000 ch. 7.1). u_tau
from k is the equilibrium of production and dissipation in the log layer (u_tau^2 = C_mu^(1/2) k).
The shear is implicit in u with its coefficient rho u_tau/u+ lagged (k of the previous step).
Written once for UFL and numpy.
"""
from __future__ import annotations

import numpy as np

KAPPA = 0.41
"""von Karman constant of the log law (Pope 2000, ch. 7.1)."""
E_LOG = 9.8
"""E of u+ = (1/kappa) ln(E y+), the log law with B = ln(E)/kappa = 5.57 (Launder & Spalding 1974)."""


def _crossing(kappa=KAPPA, e=E_LOG):
    """y+ where the linear law u+ = y+ meets the log law u+ = ln(E y+)/kappa (fixed point)."""
    y = 11.0
    for _ in range(100):
        y = np.log(e * y) / kappa
    return float(y)


Y_PLUS = _crossing()
"""y+ at which the linear law u+ = y+ meets the log law (kappa 0.41, E 9.8): 11.53."""


def _is_ufl(x) -> bool:
    return hasattr(x, "ufl_shape")


def friction_velocity(k, c_mu):
    """u_tau = C_mu^(1/4) k^(1/2) (m/s)."""
    if _is_ufl(k):
        import ufl
        return c_mu ** 0.25 * ufl.sqrt(k)
    return c_mu ** 0.25 * np.sqrt(k)


def u_plus(y_plus):
    """u+ of the wall law at y+: y+ in the viscous sublayer (y+ < Y_PLUS), (1/kappa) ln(E y+) above."""
    if _is_ufl(y_plus):
        import ufl
        return ufl.conditional(ufl.lt(y_plus, Y_PLUS), y_plus, ufl.ln(E_LOG * ufl.max_value(y_plus, Y_PLUS)) / KAPPA)
    y_plus = np.asarray(y_plus, dtype=float)
    return np.where(y_plus < Y_PLUS, y_plus, np.log(E_LOG * np.maximum(y_plus, Y_PLUS)) / KAPPA)


def shear_coefficient(rho, k, nu, y_p, c_mu):
    """rho u_tau/u+(y_p u_tau/nu) (kg/m2/s): the wall shear stress is this times -u_t. In the viscous
    sublayer it is mu/y_p (rho u_tau/y+ = rho nu/y_p), the no-slip shear of the wall cell."""
    u_tau = friction_velocity(k, c_mu)
    if _is_ufl(k):
        import ufl
        u_tau = ufl.max_value(u_tau, 1e-12)
    else:
        u_tau = np.maximum(u_tau, 1e-12)
    return rho * u_tau / u_plus(y_p * u_tau / nu)


def wall_epsilon(k, y_p, c_mu):
    """eps = u_tau^3/(kappa y_p) = C_mu^(3/4) k^(3/2)/(kappa y_p) (m2/s3) at the wall nodes."""
    return c_mu ** 0.75 * np.asarray(k, dtype=float) ** 1.5 / (KAPPA * y_p)

