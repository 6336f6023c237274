"""The standard k-epsilon model of the gas (Launder & Spalding 1974), written once for UFL and numpy.

For a phase of volume fraction alpha, density rho, molecular viscosity mu and velocity u the model
carries the turbulent kinetic energy k (m2/s2) and its dissipation rate eps (m2/s3) in the
dispersed-phase form (the continuous phase of a gas-solid flow, as Fluent's "dispersed" k-epsilon
and OpenFOAM's kEpsilon of a phase write it; the turbulence interaction terms with the particles are
not included here):

    alpha rho (dk/dt + u.grad k)   = div(alpha (mu + mu_t/sigma_k) grad k) + alpha (P_k - rho eps)
    alpha rho (deps/dt + u.grad eps) = div(alpha (mu + mu_t/sigma_eps) grad eps)
                                      + alpha eps/k (C_1 P_k - C_2 rho eps)

    mu_t = rho C_mu k^2/eps,   P_k = mu_t 2 S:S,   S = (grad u + grad u^T)/2

(Launder & Spalding 1974; Pope 2000, Turbulent Flows, ch. 10.4). P_k is the
incompressible form: the -2/3 (rho k + mu_t div u) div u part of the compressible production is left
out. The functions below hold the algebra once: called with UFL operands they build UFL expressions
(coupling.turbulence.k_epsilon_step), with floats or numpy arrays they evaluate numbers.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np


@dataclass(frozen=True)
class KEpsilonCoefficients:
    """The five constants of the standard k-epsilon model, Launder & Spalding (1974) (Pope 2000,
    ch. 10.4): C_mu = 0.09, C_1 = 1.44 (C_eps1), C_2 = 1.92 (C_eps2), sigma_k = 1.0,
    sigma_eps = 1.3. Each must be a finite positive number (ValueError naming the field)."""

    c_mu: float = 0.09
    c_1: float = 1.44
    c_2: float = 1.92
    sigma_k: float = 1.0
    sigma_eps: float = 1.3

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"k-epsilon coefficient {f.name} must be a number, got {value!r}")
            if not math.isfinite(value) or value <= 0.0:
                raise ValueError(f"k-epsilon coefficient {f.name} must be finite and > 0, got {value!r}")


STANDARD = KEpsilonCoefficients()
"""Launder & Spalding (1974)."""


def eddy_viscosity(rho, k, eps, coefficients: KEpsilonCoefficients = STANDARD):
    """mu_t = rho C_mu k^2/eps (Pa s; Launder & Spalding 1974; Pope 2000, ch. 10.4)."""
    return rho * coefficients.c_mu * k ** 2 / eps


def bounded_eddy_viscosity(rho, k, eps, strain, realizability, coefficients: KEpsilonCoefficients = STANDARD):
    """mu_t = rho C_mu k T, T = min(k/eps, realizability/(sqrt(6) C_mu |S|)), |S| = (S:S)^(1/2), of a
    UFL strain rate S (Durbin 1996: with realizability 0.6 the normal Reynolds stresses stay >= 0)."""
    import ufl
    magnitude = ufl.sqrt(ufl.inner(strain, strain) + 1e-12)
    bound = realizability / (math.sqrt(6.0) * coefficients.c_mu * magnitude)
    return rho * coefficients.c_mu * k * ufl.min_value(k / eps, bound)


def strain_rate(grad_u):
    """S = (grad u + grad u^T)/2 (1/s) of a velocity gradient: a UFL tensor, or a numpy array whose
    last two axes are the tensor's."""
    if _is_ufl(grad_u):
        import ufl
        return ufl.sym(grad_u)
    grad_u = np.asarray(grad_u, dtype=float)
    return 0.5 * (grad_u + np.swapaxes(grad_u, -1, -2))


def production(mu_t, strain):
    """P_k = mu_t 2 S:S (W/m3, with S:S = S_ij S_ij): the work of the Boussinesq stress
    2 mu_t S on the mean flow, incompressible (Pope 2000, ch. 10.4)."""
    if _is_ufl(strain):
        import ufl
        return 2.0 * mu_t * ufl.inner(strain, strain)
    strain = np.asarray(strain, dtype=float)
    return 2.0 * mu_t * np.einsum("...ij,...ij->...", strain, strain)


def k_sink_rate(rho, k, eps):
    """rho eps/k (kg/m3/s): the k equation's sink alpha rho eps written as (alpha rho eps/k) k, the
    coefficient of k that a Patankar (1980) implicit treatment puts on the left (keeps k > 0)."""
    return rho * eps / k


def eps_sink_rate(rho, k, eps, coefficients: KEpsilonCoefficients = STANDARD):
    """C_2 rho eps/k (kg/m3/s): the eps equation's sink alpha C_2 rho eps^2/k written as
    (alpha C_2 rho eps/k) eps, implicit in eps as for k (Launder & Spalding 1974)."""
    return coefficients.c_2 * rho * eps / k


def eps_source(k, eps, p_k, coefficients: KEpsilonCoefficients = STANDARD):
    """C_1 eps/k P_k (W/m3/s): the eps equation's production (Launder & Spalding 1974)."""
    return coefficients.c_1 * eps / k * p_k


def _is_ufl(value) -> bool:
    """Whether ``value`` is a UFL expression (then ufl is imported; numpy users never import it)."""
    module = type(value).__module__ or ""
    return module.split(".")[0] in ("ufl", "dolfinx")
