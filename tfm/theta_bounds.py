"""Upper bound of the granular temperature, shared by the algebraic and the transported Theta.

Theta <= THETA_MAX min(alpha_s / THETA_DILUTE_ALPHA, 1)^2. THETA_MAX = 1 m2/s2 is a fluctuation
speed sqrt(3 Theta) of 1.7 m/s, above spouted-bed values (below 1 m2/s2, seed 001 Fig. 13). The
balance has no dissipation left as alpha_s -> 0 (gamma ~ alpha_s^2) while production by shear stays
~ alpha_s, so grid-scale shear between a bed surface and the virtual particles above it drives Theta
without bound in dilute cells (1e4 m2/s2 at alpha_s = 0.02 above the zhao2008-slot jet within
0.13 s of the transported balance with SUPG advection, measured 2026-12-17), and the kinetic
pressure of those cells (Theta/h per unit solids mass) blows them away. The cap is a limiter, not
kinetic theory: where it acts, the run says so (tfm.granular_energy_step counts the capped cells).
"""
THETA_MAX = 1.0
"""m2/s2."""

THETA_DILUTE_ALPHA = 0.1
"""Below this solids fraction the cap falls as (alpha_s/THETA_DILUTE_ALPHA)^2."""


def theta_cap(alpha_s, minimum):
    """THETA_MAX min(alpha_s / THETA_DILUTE_ALPHA, 1)^2; ``minimum`` is ufl.min_value or numpy.minimum."""
    return THETA_MAX * minimum(alpha_s / THETA_DILUTE_ALPHA, 1.0) ** 2
