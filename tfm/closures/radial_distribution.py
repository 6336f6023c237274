"""Radial distribution function at contact, g0 (effect radial-distribution-lun)."""
import ufl

G0_CAP_GAP = 1e-3
"""g0 is evaluated at min(alpha_s/alpha_max, 1 - G0_CAP_GAP), so it stays below about
3/G0_CAP_GAP = 3000 instead of diverging at the packing limit; it is also evaluated at
max(alpha_s, 0), so a small undershoot of alpha_s cannot produce a NaN from (negative)^(1/3).
Near packing the frictional pressure, not g0, holds the bed."""


def radial_distribution_lun(alpha_s, alpha_max, cap_gap=G0_CAP_GAP):
    """g0 = [1 - (alpha_s/alpha_max)^(1/3)]^-1 (Lun et al., J. Fluid Mech. 140 (1984) 223; Ogawa
    et al. 1980; seed 001 Table 2), with the ratio clipped to [0, 1 - cap_gap]."""
    ratio = ufl.min_value(ufl.max_value(alpha_s / alpha_max, 0.0), 1.0 - cap_gap)
    return 1.0 / (1.0 - ratio ** (1.0 / 3.0))
