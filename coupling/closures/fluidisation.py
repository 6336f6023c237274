"""Minimum fluidisation and minimum spouting, written once for both models' verification cases
(pure numpy).

A bed of spheres of diameter d and density rho_s in a gas (rho_g, mu_g) starts to fluidise at the
superficial velocity U_mf where the gas pressure drop through the fixed bed equals the bed's
buoyant weight per unit area. Here:

- ``archimedes_number``: Ar = rho_g (rho_s - rho_g) g d^3 / mu_g^2;
- ``ergun_minimum_fluidisation``: U_mf of the Ergun (1952) equation at the bed's void fraction,
  Ar = 150 (1 - e)/e^3 Re_mf + 1.75/e^3 Re_mf^2 (spheres: sphericity 1; Kunii & Levenspiel 1991,
  Ch. 3, Eq. 3.20), the same balance as the Ergun drag of coupling.closures.drag;
- ``wen_yu_minimum_fluidisation``: U_mf of the Wen & Yu (1966) correlation,
  Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, which holds for beds whose e_mf is about 0.4 (its
  constants stand for 1/(phi e_mf^3) = 14 and (1 - e_mf)/(phi^2 e_mf^3) = 11);
- ``fluidisation_fit``: U_mf measured from pressure drops against U, the intersection of the
  fixed-bed branch dp = a U + b U^2 (Ergun's form, least squares through the origin) with the
  plateau (the mean of the points above), the split between the two chosen by least squares;
- ``mathur_gishler_minimum_spouting``: U_ms of Mathur & Gishler (1955),
  U_ms = (d/D_c) (D_i/D_c)^(1/3) sqrt(2 g H (rho_s - rho_g)/rho_g), for a bed of depth H in a column
  of diameter D_c spouted through an orifice of diameter D_i (conical-cylindrical beds, D_c up to
  about 0.6 m; Mathur & Epstein 1974, Eq. 4.1). A slot bed takes its widths for the diameters, an
  extension of the correlation's range, not a result of it;
- ``mcnab_spout_diameter``: the mean spout diameter of McNab (1972),
  D_s = 2.0 G^0.49 D_c^0.68 / rho_b^0.41 in SI units (D_s, D_c in m, G = rho_g U the gas's
  superficial mass flux over the column in kg/(m2 s), rho_b the bed's bulk density in kg/m3;
  Epstein & Grace 2011, ch. 5), for round conical-cylindrical beds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

WEN_YU_C1, WEN_YU_C2 = 33.7, 0.0408
"""Wen & Yu (1966): Re_mf = sqrt(C1^2 + C2 Ar) - C1."""


def archimedes_number(d, rho_s, rho_g, mu_g, g=9.81):
    """Ar = rho_g (rho_s - rho_g) g d^3 / mu_g^2 (Kunii & Levenspiel 1991, Ch. 3)."""
    return rho_g * (rho_s - rho_g) * g * d ** 3 / mu_g ** 2


def ergun_minimum_fluidisation(void_fraction, d, rho_s, rho_g, mu_g, g=9.81):
    """U_mf (m/s) of the Ergun (1952) equation at the void fraction e of the bed: the positive root of
    1.75/e^3 Re^2 + 150 (1 - e)/e^3 Re - Ar = 0, U_mf = Re mu_g/(rho_g d) (Kunii & Levenspiel 1991,
    Eq. 3.20 with sphericity 1)."""
    e = void_fraction
    a, b = 1.75 / e ** 3, 150.0 * (1.0 - e) / e ** 3
    ar = archimedes_number(d, rho_s, rho_g, mu_g, g)
    re = 2.0 * ar / (b + math.sqrt(b * b + 4.0 * a * ar))   # (-b + sqrt(b^2 + 4 a Ar))/(2a), no cancellation
    return re * mu_g / (rho_g * d)


def wen_yu_minimum_fluidisation(d, rho_s, rho_g, mu_g, g=9.81):
    """U_mf (m/s) of Wen & Yu (1966): Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, U_mf = Re_mf mu_g/(rho_g d)."""
    ar = archimedes_number(d, rho_s, rho_g, mu_g, g)
    re = WEN_YU_C2 * ar / (math.sqrt(WEN_YU_C1 ** 2 + WEN_YU_C2 * ar) + WEN_YU_C1)   # the same, no cancellation
    return re * mu_g / (rho_g * d)


def mcnab_spout_diameter(mass_flux, column_diameter, bulk_density):
    """D_s (m) of McNab (1972): D_s = 2.0 G^0.49 D_c^0.68 / rho_b^0.41 (module docstring; SI units)."""
    return 2.0 * mass_flux ** 0.49 * column_diameter ** 0.68 / bulk_density ** 0.41


def mathur_gishler_minimum_spouting(d, column_diameter, orifice_diameter, bed_depth, rho_s, rho_g, g=9.81):
    """U_ms (m/s, superficial over the column) of Mathur & Gishler (1955):
    U_ms = (d/D_c) (D_i/D_c)^(1/3) sqrt(2 g H (rho_s - rho_g)/rho_g)."""
    return ((d / column_diameter) * (orifice_diameter / column_diameter) ** (1.0 / 3.0)
            * math.sqrt(2.0 * g * bed_depth * (rho_s - rho_g) / rho_g))


def buoyant_bed_weight(solids_volume_per_area, rho_s, rho_g, g=9.81):
    """The pressure drop (Pa) that carries a fluidised bed: its buoyant weight per unit area,
    (rho_s - rho_g) g V_s/A, V_s/A the solids volume per unit area (alpha_s H of a uniform bed)."""
    return (rho_s - rho_g) * g * solids_volume_per_area


@dataclass(frozen=True)
class FluidisationFit:
    """The two branches fitted to (U, dp): fixed bed dp = a U + b U^2 on the points with index
    < split, plateau dp = plateau on the others; u_mf where they meet (m/s)."""
    a: float
    b: float
    plateau: float
    split: int
    u_mf: float

    def fixed_bed(self, u):
        """The fixed-bed branch a U + b U^2 (Pa) at U (m/s)."""
        return self.a * u + self.b * u * u


def _fixed_bed_fit(u, dp):
    """Least squares (a, b) of dp = a U + b U^2 (through the origin: no flow, no drag)."""
    (a, b), *_ = np.linalg.lstsq(np.column_stack([u, u * u]), dp, rcond=None)
    return float(a), float(b)


def _crossing(a, b, plateau):
    """The positive U with a U + b U^2 = plateau (the linear root when b is 0)."""
    if b == 0.0:
        return plateau / a
    disc = a * a + 4.0 * b * plateau
    if disc < 0.0:
        return math.nan
    return 2.0 * plateau / (a + math.sqrt(disc))


def fluidisation_fit(u, dp, min_points=2):
    """U_mf from pressure drops dp (Pa) measured at superficial velocities u (m/s, increasing): for
    every split with at least ``min_points`` on each side, the fixed-bed branch a U + b U^2 fitted
    to the lower points and the plateau (mean) to the upper ones; the split of least total squared
    residual is kept and U_mf is where its two branches meet (the classic construction of a
    fluidisation curve, Kunii & Levenspiel 1991, Ch. 3, Fig. 1)."""
    u, dp = np.asarray(u, dtype=float), np.asarray(dp, dtype=float)
    if u.size < 2 * min_points or np.any(np.diff(u) <= 0):
        raise ValueError(f"fluidisation_fit needs at least {2 * min_points} increasing velocities (got {u})")
    best = None
    for k in range(min_points, u.size - min_points + 1):
        a, b = _fixed_bed_fit(u[:k], dp[:k])
        plateau = float(dp[k:].mean())
        sse = float(np.sum((a * u[:k] + b * u[:k] ** 2 - dp[:k]) ** 2) + np.sum((dp[k:] - plateau) ** 2))
        if best is None or sse < best[0]:
            best = (sse, a, b, plateau, k)
    _, a, b, plateau, k = best
    return FluidisationFit(a, b, plateau, k, _crossing(a, b, plateau))
