"""Fully developed granular Couette flow between Johnson-Jackson walls as a boundary-value ODE, solved
by scipy.integrate.solve_bvp: the reference of the verification case tfm.granular_couette.

Solids between walls y = 0 and y = H sliding along x at u_b and u_t, no gas, no gravity. For a
flow u_s = (u(y), 0) the steady balances of the kinetic theory (Lun et al., J. Fluid Mech. 140 (1984)
223; Syamlal, Rogers & O'Brien, MFIX theory guide 1993; seed 001 Eqs. 2-3) are

  x momentum   d/dy (mu_m du/dy) = 0                        ->  mu_m du/dy = tau, a constant
  y momentum   d p_s(alpha, Theta)/dy = 0                   ->  p_s uniform
  energy       d/dy (k dTheta/dy) + mu_s (du/dy)^2 - gamma = 0
  mass         int_0^H alpha dy = alpha_mean H

(mu_m the viscosity of the momentum balance, mu_s the one producing fluctuation energy: the same
closure, or mu_s plus a numerical floor in the momentum only, as in tfm.coupled_forms). Johnson &
Jackson (J. Fluid Mech. 176 (1987) 67) walls, in the form of the MFIX and Fluent guides, with n the
outward normal and s = u - u_wall the slip:

  momentum     mu_m du/dn = -c_w s,     c_w = pi sqrt(3) phi' alpha rho_s g0 sqrt(Theta) / (6 alpha_max)
  energy       k dTheta/dn = c_w s^2 - D_w,   D_w = sqrt(3) pi (1 - e_w^2) alpha rho_s g0 Theta^(3/2) / (4 alpha_max)

As a first-order system in Y = (u, Theta, q = k dTheta/dy, alpha, m = int_0^y alpha) with the unknown
parameter tau:

  u' = tau/mu_m,  Theta' = q/k,  q' = gamma - mu_s (tau/mu_m)^2,
  alpha' = -(dp_s/dTheta)/(dp_s/dalpha) Theta'   (p_s constant),  m' = alpha,

with the six conditions m(0) = 0, m(H) = alpha_mean H, tau = c_w s at y = 0, tau = -c_w s at y = H,
-q = c_w s^2 - D_w at y = 0 and q = c_w s^2 - D_w at y = H.

The closures are the caller's, plain functions of (alpha, Theta) on numpy arrays (``closures`` below;
the wall shear also of the slip s, for a specularity that depends on it); ``PublishedClosures`` holds
those of the zhao2008-slot scene written out from the papers. Nothing here calls tfm/closures but
the parts of Li & Benyahia's (2012) specularity (k, the fit of phi_0, the two branches), which
tests/tfm/published_closures.py checks against its own copy of the paper's formulas. The
derivatives of p_s are central differences (relative step 1e-6).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Optional

import numpy as np
from scipy.integrate import solve_bvp

from tfm.closures.johnson_jackson_wall import li_benyahia_branches, li_benyahia_parts

BVP_TOL = 1e-9
"""solve_bvp's relative collocation residual (the solution changes by < 1e-9 of its scale below 1e-7)."""


@dataclass(frozen=True)
class PublishedClosures:
    """The kinetic-theory closures of the scene as published, numpy in (alpha, Theta):
    rho_s (kg/m3), d (m), e (-), alpha_max (-), specularity phi' (-), e_wall (-); viscosity_floor (Pa s per
    unit solids fraction) is added to the momentum viscosity only (tfm.coupled_forms.SOLIDS_VISCOSITY_FLOOR)."""
    rho_s: float = 2380.0
    d: float = 2.03e-3
    e: float = 0.9
    alpha_max: float = 0.65
    specularity: float = 0.4
    e_wall: float = 0.9
    viscosity_floor: float = 0.0
    friction_wall: Optional[float] = None
    """mu_w: when given, the specularity of Li & Benyahia (2012) from mu_w, e_wall and the slip ratio
    in place of ``specularity``."""

    def g0(self, a):
        """[1 - (alpha/alpha_max)^(1/3)]^-1 (Lun et al. 1984; Ogawa et al. 1980)."""
        return 1.0 / (1.0 - (a / self.alpha_max) ** (1.0 / 3.0))

    def pressure(self, a, theta):
        """p_s = alpha rho_s Theta [1 + 2 (1 + e) alpha g0] (Lun et al. 1984)."""
        return a * self.rho_s * theta * (1.0 + 2.0 * (1.0 + self.e) * a * self.g0(a))

    def viscosity(self, a, theta):
        """mu_s = 4/5 alpha^2 rho_s d g0 (1 + e) sqrt(Theta/pi)
        + alpha rho_s d sqrt(pi Theta) / (6 (3 - e)) [1 + 2/5 (1 + e)(3e - 1) alpha g0] (Syamlal et al. 1993)."""
        g0, e = self.g0(a), self.e
        return (0.8 * a ** 2 * self.rho_s * self.d * g0 * (1.0 + e) * np.sqrt(theta / math.pi)
                + a * self.rho_s * self.d * np.sqrt(math.pi * theta) / (6.0 * (3.0 - e))
                * (1.0 + 0.4 * (1.0 + e) * (3.0 * e - 1.0) * a * g0))

    def momentum_viscosity(self, a, theta):
        """mu_s + viscosity_floor alpha."""
        return self.viscosity(a, theta) + self.viscosity_floor * a

    def conductivity(self, a, theta):
        """k = 15 d rho_s alpha sqrt(pi Theta) / (4 (41 - 33 eta)) [1 + 12/5 eta^2 (4 eta - 3) alpha g0
        + 16/(15 pi) (41 - 33 eta) eta alpha g0], eta = (1 + e)/2 (Syamlal et al. 1993)."""
        eta, g0 = 0.5 * (1.0 + self.e), self.g0(a)
        return (15.0 * self.d * self.rho_s * a * np.sqrt(math.pi * theta) / (4.0 * (41.0 - 33.0 * eta))
                * (1.0 + 2.4 * eta ** 2 * (4.0 * eta - 3.0) * a * g0
                   + 16.0 / (15.0 * math.pi) * (41.0 - 33.0 * eta) * eta * a * g0))

    def dissipation(self, a, theta):
        """gamma = 12 (1 - e^2) alpha^2 rho_s g0 Theta^(3/2) / (d sqrt(pi)) (Lun et al. 1984)."""
        return 12.0 * (1.0 - self.e ** 2) * a ** 2 * self.rho_s * self.g0(a) * theta ** 1.5 / (self.d * math.sqrt(math.pi))

    def wall_specularity(self, theta, slip):
        """phi': ``specularity``, or with ``friction_wall`` phi'(|slip| / sqrt(3 Theta)) of Li & Benyahia
        (2012) (tfm.closures.johnson_jackson_wall)."""
        if self.friction_wall is None:
            return self.specularity
        k, phi0, r_star = li_benyahia_parts(self.friction_wall, self.e_wall)
        r = np.abs(slip) / np.sqrt(3.0 * theta)
        linear, sliding = li_benyahia_branches(r, k, phi0, r_star, np.maximum)
        return np.where(r <= r_star, linear, sliding)

    def wall_shear(self, a, theta, slip=0.0):
        """c_w = pi sqrt(3) phi' alpha rho_s g0 sqrt(Theta) / (6 alpha_max) (Johnson & Jackson 1987), phi'
        of ``wall_specularity`` at the solids' ``slip`` past the wall (m/s)."""
        return (math.pi * math.sqrt(3.0) * self.wall_specularity(theta, slip) * a * self.rho_s * self.g0(a)
                * np.sqrt(theta) / (6.0 * self.alpha_max))

    def wall_dissipation(self, a, theta):
        """D_w = sqrt(3) pi (1 - e_w^2) alpha rho_s g0 Theta^(3/2) / (4 alpha_max) (Johnson & Jackson 1987)."""
        return math.sqrt(3.0) * math.pi * (1.0 - self.e_wall ** 2) * a * self.rho_s * self.g0(a) * theta ** 1.5 / (
            4.0 * self.alpha_max)


def _pressure_slopes(closures, a, theta, step=1e-6):
    """(dp_s/dalpha, dp_s/dTheta) by central differences."""
    da, dt = step * a, step * theta
    p = closures.pressure
    return ((p(a + da, theta) - p(a - da, theta)) / (2.0 * da),
            (p(a, theta + dt) - p(a, theta - dt)) / (2.0 * dt))


def homogeneous_theta(closures, alpha, shear_rate):
    """Theta with mu_s(Theta) shear_rate^2 = gamma(Theta): since mu_s ~ sqrt(Theta) and gamma ~ Theta^(3/2)
    at fixed alpha, Theta = mu_s(alpha, 1) shear_rate^2 / gamma(alpha, 1) (the closed form of homogeneous
    simple shear; m2/s2)."""
    return closures.viscosity(alpha, 1.0) * shear_rate ** 2 / closures.dissipation(alpha, 1.0)


def couette(closures, height, alpha_mean, u_bottom, u_top, points=41, tol=BVP_TOL):
    """The module docstring's BVP; returns SimpleNamespace(tau (Pa), u, theta, alpha (callables of y),
    result (scipy's)). Raises RuntimeError when solve_bvp does not converge."""
    def rhs(y, Y, params):
        u, theta, q, a, _ = Y
        tau = params[0]
        du = tau / closures.momentum_viscosity(a, theta)
        dtheta = q / closures.conductivity(a, theta)
        p_alpha, p_theta = _pressure_slopes(closures, a, theta)
        return np.vstack([du, dtheta, closures.dissipation(a, theta) - closures.viscosity(a, theta) * du ** 2,
                          -p_theta / p_alpha * dtheta, a])

    def wall_flux(Y, u_wall):
        u, theta, _, a, _ = Y
        c_w = closures.wall_shear(a, theta, u - u_wall)
        return c_w * (u - u_wall), c_w * (u - u_wall) ** 2 - closures.wall_dissipation(a, theta)

    def bc(Y0, YH, params):
        tau = params[0]
        shear_0, flux_0 = wall_flux(Y0, u_bottom)
        shear_H, flux_H = wall_flux(YH, u_top)
        return np.array([Y0[4], YH[4] - alpha_mean * height, tau - shear_0, tau + shear_H,
                         -Y0[2] - flux_0, YH[2] - flux_H])

    y = np.linspace(0.0, height, points)
    rate = (u_top - u_bottom) / height
    theta_0 = homogeneous_theta(closures, alpha_mean, rate)
    guess = np.vstack([u_bottom + rate * y, np.full_like(y, theta_0), np.zeros_like(y),
                       np.full_like(y, alpha_mean), alpha_mean * y])
    tau_0 = closures.momentum_viscosity(alpha_mean, theta_0) * rate
    result = solve_bvp(rhs, bc, y, guess, p=[tau_0], tol=tol, bc_tol=tol, max_nodes=100000)
    if not result.success:
        raise RuntimeError(f"granular Couette BVP: solve_bvp did not converge ({result.message})")
    return SimpleNamespace(tau=float(result.p[0]), u=lambda s: result.sol(s)[0], theta=lambda s: result.sol(s)[1],
                           alpha=lambda s: result.sol(s)[3], result=result)
