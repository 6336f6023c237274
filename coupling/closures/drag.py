"""Gas-particle drag laws, written once for both models.

Each law returns the interphase momentum exchange coefficient beta (kg/m3/s) of the two-fluid
momentum equations, R_gs = beta (u_g - u_s) (seed 001 Eq. 29), from

    alpha_g  gas volume fraction (-), alpha_s = 1 - alpha_g
    slip     |u_g - u_s| (m/s)
    d        particle diameter (m)
    rho_g    gas density (kg/m3)
    mu_g     gas dynamic viscosity (Pa s)

and a math namespace ``ops`` (``coupling.closures.math_ops``): with ``UFL_OPS`` the same function builds the
UFL expression of the TFM forms, ``jit_law(law)`` compiles it with ``NUMBA_OPS`` into a scalar numba
function for CFD-DEM (per particle: the drag force on one particle of volume V_p is
F = beta V_p (u_g - u_s) / alpha_s), and with ``PY_OPS`` it evaluates floats. One formula, one place
(one formula, one place).

The laws are written in their "C_D Re" form (the slip is carried by Re) so that every law is finite
at zero slip, where the drag tends to its Stokes limit.

On the two seeds' Gidaspow equations (a reading of the sources, tested in tests/coupling):
- seed 002 Eq. 3 writes rho_p in the Wen-Yu term; seed 001 Eq. 23 and Gidaspow (1994) have rho_g,
  which is right: the inertial drag scales with the fluid's density, and with rho_p the Wen-Yu branch
  would be rho_p/rho_g (about 2000) times the Ergun branch at the switch.
- seed 001 Eq. 22 writes 150 (1-alpha_g)^2 mu/(alpha_g^2 d^2) + 1.75 (1-alpha_g) rho_g |u|/(alpha_g d),
  one factor 1/alpha_g more than seed 002 Eq. 2, Gidaspow (1994) and the MFIX and Fluent guides. The
  latter form is used: with the gas momentum term -alpha_g grad p it reproduces the Ergun (1952)
  pressure drop of a packed bed exactly (see ``ergun_pressure_gradient``).
"""
from numba import njit
from numba.extending import register_jitable

from .math_ops import NUMBA_OPS

SMALL = 1e-300
"""Floor of Re and alpha_s inside log and division: below any physical value, so it changes no
result in double precision, but keeps log10(0) and 0 ln 0 out of the unused branches."""


@register_jitable
def particle_reynolds(ops, slip, d, rho_g, mu_g):
    """Re = rho_g d |u_g - u_s| / mu_g (seed 001 Eq. 26)."""
    return rho_g * d * slip / mu_g


@register_jitable
def ergun(ops, alpha_g, slip, d, rho_g, mu_g):
    """Ergun (1952) drag in the Gidaspow (1994) form (seed 002 Eq. 2; effect drag-ergun).

    beta = 150 alpha_s^2 mu_g / (alpha_g d^2) + 1.75 alpha_s rho_g |u_g - u_s| / d
    """
    alpha_s = 1.0 - alpha_g
    return 150.0 * alpha_s ** 2 * mu_g / (alpha_g * d ** 2) + 1.75 * alpha_s * rho_g * slip / d


@register_jitable
def wen_yu(ops, alpha_g, slip, d, rho_g, mu_g):
    """Wen & Yu (1966) drag (seed 001 Eqs. 23-26; effect drag-wen-yu).

    beta = 3/4 C_D alpha_s alpha_g rho_g |u_g - u_s| alpha_g^-2.65 / d,
    C_D = 24/(alpha_g Re) [1 + 0.15 (alpha_g Re)^0.687] for Re < 1000, 0.44 otherwise,
    with Re of Eq. 26 (the switch is on Re as the seeds write it). Carried as C_D Re:
    beta = 3/4 (C_D Re) alpha_s alpha_g^-1.65 mu_g / d^2.
    """
    alpha_s = 1.0 - alpha_g
    re = particle_reynolds(ops, slip, d, rho_g, mu_g)
    cd_re = ops.where(ops.lt(re, 1000.0),
                      24.0 / alpha_g * (1.0 + 0.15 * ops.pow(alpha_g * re, 0.687)),
                      0.44 * re)
    return 0.75 * cd_re * alpha_s * ops.pow(alpha_g, -1.65) * mu_g / d ** 2


@register_jitable
def gidaspow_switch(ops, alpha_s):
    """phi_gs = arctan[150 * 1.75 (0.2 - alpha_s)] / pi + 0.5 (seed 001 Eq. 27; seed 002 Eq. 5)."""
    return ops.atan(150.0 * 1.75 * (0.2 - alpha_s)) / ops.pi + 0.5


@register_jitable
def gidaspow(ops, alpha_g, slip, d, rho_g, mu_g):
    """Gidaspow (1994) drag with the arctan blend (seed 001 Eq. 28; seed 002 Eq. 1; drag-gidaspow).

    beta = phi_gs beta_WenYu + (1 - phi_gs) beta_Ergun
    """
    phi = gidaspow_switch(ops, 1.0 - alpha_g)
    return (phi * wen_yu(ops, alpha_g, slip, d, rho_g, mu_g)
            + (1.0 - phi) * ergun(ops, alpha_g, slip, d, rho_g, mu_g))


@register_jitable
def di_felice(ops, alpha_g, slip, d, rho_g, mu_g):
    """Di Felice (1994) voidage-function drag (Int. J. Multiphase Flow 20, 153; drag-di-felice).

    Per particle F = 1/2 C_D rho_g (pi d^2/4) alpha_g^2 |u| u alpha_g^-chi with Re = alpha_g rho_g d |u|/mu_g,
    C_D = (0.63 + 4.8 Re^-1/2)^2 (Dalla Valle), chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
    With n = 6 alpha_s/(pi d^3) particles per volume, beta = n F/|u| = 3/4 C_D rho_g alpha_s
    alpha_g^(2-chi) |u| / d = 3/4 (C_D Re) alpha_s alpha_g^(1-chi) mu_g / d^2.
    """
    alpha_s = 1.0 - alpha_g
    re = alpha_g * particle_reynolds(ops, slip, d, rho_g, mu_g)
    chi = 3.7 - 0.65 * ops.exp(-0.5 * (1.5 - ops.log10(re + SMALL)) ** 2)
    cd_re = (0.63 * ops.sqrt(re) + 4.8) ** 2
    return 0.75 * cd_re * alpha_s * ops.pow(alpha_g, 1.0 - chi) * mu_g / d ** 2


@register_jitable
def beetstra(ops, alpha_g, slip, d, rho_g, mu_g):
    """Beetstra, van der Hoef & Kuipers (AIChE J. 53 (2007) 489, Eq. 7; seed 003; drag-beetstra).

    F = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt(phi))
        + 0.413 Re/(24 (1-phi)^2) [1/(1-phi) + 3 phi (1-phi) + 8.4 Re^-0.343]
          / [1 + 10^(3 phi) Re^-(1+4 phi)/2],
    phi = alpha_s, Re = alpha_g rho_g d |u|/mu_g (superficial slip), beta = 18 mu_g alpha_g alpha_s F/d^2
    (F normalised by the Stokes drag of the superficial slip, van der Hoef et al. 2005 Eq. 9).
    The inertial term is multiplied through by Re^((1+4 phi)/2) so that it is finite at Re = 0.
    """
    phi = 1.0 - alpha_g
    re = alpha_g * particle_reynolds(ops, slip, d, rho_g, mu_g)
    f_0 = 10.0 * phi / alpha_g ** 2 + alpha_g ** 2 * (1.0 + 1.5 * ops.sqrt(phi))
    a = 0.5 * (1.0 + 4.0 * phi)
    re_a = ops.pow(re, a)
    f_1 = (0.413 / (24.0 * alpha_g ** 2)
           * (re / alpha_g + 3.0 * phi * alpha_g * re + 8.4 * ops.pow(re, 0.657))
           * re_a / (re_a + ops.pow(10.0, 3.0 * phi)))
    return 18.0 * mu_g * alpha_g * phi * (f_0 + f_1) / d ** 2


@register_jitable
def _koch_hill_f_low(ops, phi, w, c1, c2, c3):
    """(1-w) [1 + 3 sqrt(phi/2) + 135/64 phi ln phi + c1 phi] / [1 + 0.681 phi + c2 phi^2 + c3 phi^3]
    + w 10 phi/(1-phi)^3 for phi < 0.4, else 10 phi/(1-phi)^3 (Benyahia et al. 2006, F_0 and F_2)."""
    dense = 10.0 * phi / (1.0 - phi) ** 3
    dilute = ((1.0 + 3.0 * ops.sqrt(0.5 * phi) + 135.0 / 64.0 * phi * ops.log(phi) + c1 * phi)
              / (1.0 + 0.681 * phi + c2 * phi ** 2 + c3 * phi ** 3))
    return ops.where(ops.lt(phi, 0.4), (1.0 - w) * dilute + w * dense, dense)


@register_jitable
def koch_hill(ops, alpha_g, slip, d, rho_g, mu_g):
    """Hill, Koch & Ladd (J. Fluid Mech. 448 (2001) 243) in the form of Benyahia, Syamlal & O'Brien
    (Powder Technol. 162 (2006) 166), as in the MFIX guide (drag-koch-hill).

    phi = alpha_s, Re = alpha_g rho_g d |u| / (2 mu_g) (radius-based, superficial slip),
    w = exp(-10 (0.4 - phi)/phi);
    F_0 = (1-w)[1 + 3 sqrt(phi/2) + 135/64 phi ln phi + 17.14 phi]/[1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3]
          + w 10 phi/(1-phi)^3                                  (10 phi/(1-phi)^3 for phi >= 0.4)
    F_1 = sqrt(2/phi)/40 for phi <= 0.1, 0.11 + 5.1e-4 exp(11.6 phi) above
    F_2 = as F_0 with 17.89, -11.03, 15.41
    F_3 = 0.9351 phi + 0.03667 for phi < 0.0953, 0.0673 + 0.212 phi + 0.0232/(1-phi)^5 above
    F = 1 + 3/8 Re (phi <= 0.01, Re <= Re_1) or F_0 + F_1 Re^2 (phi > 0.01, Re <= Re_2), else F_2 + F_3 Re,
    Re_1 = (F_2 - 1)/(3/8 - F_3), Re_2 = [F_3 + sqrt(F_3^2 - 4 F_1 (F_0 - F_2))]/(2 F_1);
    beta = 18 mu_g alpha_g^2 alpha_s F / d^2.
    """
    alpha_s = 1.0 - alpha_g
    phi = ops.where(ops.gt(alpha_s, SMALL), alpha_s, SMALL)
    re = 0.5 * alpha_g * particle_reynolds(ops, slip, d, rho_g, mu_g)
    w = ops.exp(-10.0 * (0.4 - phi) / phi)
    f_0 = _koch_hill_f_low(ops, phi, w, 17.14, -8.48, 8.16)
    f_2 = _koch_hill_f_low(ops, phi, w, 17.89, -11.03, 15.41)
    f_1 = ops.where(ops.le(phi, 0.1), ops.sqrt(2.0 / phi) / 40.0, 0.11 + 5.1e-4 * ops.exp(11.6 * phi))
    f_3 = ops.where(ops.lt(phi, 0.0953), 0.9351 * phi + 0.03667,
                    0.0673 + 0.212 * phi + 0.0232 / (1.0 - phi) ** 5)
    re_1 = (f_2 - 1.0) / (0.375 - f_3)
    re_2 = (f_3 + ops.sqrt(f_3 ** 2 - 4.0 * f_1 * (f_0 - f_2))) / (2.0 * f_1)
    high = f_2 + f_3 * re
    f = ops.where(ops.le(phi, 0.01),
                  ops.where(ops.le(re, re_1), 1.0 + 0.375 * re, high),
                  ops.where(ops.le(re, re_2), f_0 + f_1 * re ** 2, high))
    return 18.0 * mu_g * alpha_g ** 2 * alpha_s * f / d ** 2


DRAG_LAWS = {
    "drag-gidaspow": gidaspow,
    "drag-ergun": ergun,
    "drag-wen-yu": wen_yu,
    "drag-di-felice": di_felice,
    "drag-beetstra": beetstra,
    "drag-koch-hill": koch_hill,
}
"""Drag laws by their effect names (studies/scene/effect_catalog.py)."""


def law_for(effect_name):
    """The drag law of an effect name, or a KeyError naming the known ones."""
    try:
        return DRAG_LAWS[effect_name]
    except KeyError:
        raise KeyError(f"unknown drag law {effect_name!r}; known: {', '.join(DRAG_LAWS)}") from None


_JITTED = {}


def jit_law(law):
    """Scalar numba function beta(alpha_g, slip, d, rho_g, mu_g) built from ``law`` with NUMBA_OPS.

    Callable from Python and from other numba functions (the CFD-DEM particle loop). Compiled once
    per law and process.
    """
    if law not in _JITTED:
        ops = NUMBA_OPS

        @njit(error_model="numpy")
        def beta(alpha_g, slip, d, rho_g, mu_g):
            return law(ops, alpha_g, slip, d, rho_g, mu_g)

        beta.__doc__ = law.__doc__
        _JITTED[law] = beta
    return _JITTED[law]


def ergun_pressure_gradient(alpha_g, superficial_velocity, d, rho_g, mu_g):
    """Ergun (1952): -dp/dx = 150 alpha_s^2 mu U/(alpha_g^3 d^2) + 1.75 alpha_s rho_g U^2/(alpha_g^3 d).

    U is the superficial gas velocity through a fixed bed. The reference for the packed-bed check:
    in the gas momentum balance of a fixed bed, 0 = -alpha_g dp/dx - beta u_slip with
    u_slip = U/alpha_g, so -dp/dx = beta U / alpha_g^2 must equal this for the Ergun beta.
    """
    alpha_s = 1.0 - alpha_g
    u = superficial_velocity
    return (150.0 * alpha_s ** 2 * mu_g * u / (alpha_g ** 3 * d ** 2)
            + 1.75 * alpha_s * rho_g * u ** 2 / (alpha_g ** 3 * d))
