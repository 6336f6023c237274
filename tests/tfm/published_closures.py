"""The kinetic-theory closures of the shipped scene zhao2008-slot, written out from the published
formulas in plain floating point (numpy, so that they also take arrays), for the tests that check the
TFM solver against them (test_closure_physics.py, test_granular_couette.py, test_homogeneous_shear.py).
Nothing here comes from tfm/closures; test_closure_physics.py checks that the scene runs these closures
with these constants.

  g0 = [1 - (alpha_s/alpha_max)^(1/3)]^-1                                  Lun et al. 1984 (Ogawa 1980)
  p_s = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0]                      Lun et al. 1984
  mu_s = 4/5 alpha_s^2 rho_s d g0 (1 + e) sqrt(Theta/pi)
       + alpha_s rho_s d sqrt(pi Theta)/(6 (3 - e)) [1 + 2/5 (1 + e)(3e - 1) alpha_s g0]
                                                          Syamlal, Rogers & O'Brien, MFIX guide 1993
  lambda_s = 4/3 alpha_s^2 rho_s d g0 (1 + e) sqrt(Theta/pi)                Lun et al. 1984
  gamma = 12 (1 - e^2) alpha_s^2 rho_s g0 Theta^(3/2)/(d sqrt(pi))          Lun et al. 1984
  k = 15 d rho_s alpha_s sqrt(pi Theta)/(4 (41 - 33 eta)) [1 + 12/5 eta^2 (4 eta - 3) alpha_s g0
      + 16/(15 pi)(41 - 33 eta) eta alpha_s g0], eta = (1 + e)/2        Syamlal, Rogers & O'Brien 1993
  beta = phi_gs beta_Wen-Yu + (1 - phi_gs) beta_Ergun, phi_gs = arctan(262.5 (0.2 - alpha_s))/pi + 1/2
                                                                             Gidaspow 1994
  c_w = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta)/(6 alpha_max)         Johnson & Jackson 1987
  D_w = sqrt(3) pi (1 - e_w^2) alpha_s rho_s g0 Theta^(3/2)/(4 alpha_max)  (wall collisions; the
        wall energy flux is c_w |u_slip|^2 - D_w)                          Johnson & Jackson 1987
  phi'(r) = phi_0 - 7 sqrt(6 pi) phi_0^2 r/(8 k) if r <= 4 k/(7 sqrt(6 pi) phi_0), else
        2 k/(7 sqrt(6 pi) r); r = |u_slip|/sqrt(3 Theta), k = 7/2 mu_w (1 + e_w),
        phi_0 = 2 k/(7 pi) (k <= 0.2) or their sixth-degree fit in k        Li & Benyahia 2012
"""
import math

import numpy as np

RHO_S, D_P, E_SS, ALPHA_MAX = 2380.0, 2.03e-3, 0.9, 0.65          # seed 001 Table 2
RHO_G, MU_G = 1.225, 1.7894e-5                                     # air
SPECULARITY, E_WALL = 0.4, 0.9                                     # seed 001 section 3.5; e_w default
FRICTION_WALL = 0.2                                                # mu_w of a Li & Benyahia wall
ALPHA_FR, PHI_DEG, FR, N_FR, P_FR = 0.5, 28.5, 0.05, 2.0, 5.0      # seed 001 Table 2; Johnson & Jackson 1987
DEPTH = 0.015                                                      # slot depth, seed 001 section 3.1


def g0_lun(a):
    return 1.0 / (1.0 - (a / ALPHA_MAX) ** (1.0 / 3.0))


def pressure_lun(a, theta, e=E_SS):
    return a * RHO_S * theta * (1.0 + 2.0 * (1.0 + e) * a * g0_lun(a))


def mu_syamlal_obrien(a, theta, e=E_SS):
    g0 = g0_lun(a)
    collisional = 0.8 * a ** 2 * RHO_S * D_P * g0 * (1.0 + e) * np.sqrt(theta / math.pi)
    kinetic = (a * RHO_S * D_P * np.sqrt(math.pi * theta) / (6.0 * (3.0 - e))
               * (1.0 + 0.4 * (1.0 + e) * (3.0 * e - 1.0) * a * g0))
    return collisional + kinetic


def lambda_lun(a, theta, e=E_SS):
    return 4.0 / 3.0 * a ** 2 * RHO_S * D_P * g0_lun(a) * (1.0 + e) * np.sqrt(theta / math.pi)


def dissipation_lun(a, theta, e=E_SS):
    return 12.0 * (1.0 - e ** 2) * a ** 2 * RHO_S * g0_lun(a) * theta ** 1.5 / (D_P * math.sqrt(math.pi))


def conductivity_syamlal(a, theta, e=E_SS):
    eta, g0 = 0.5 * (1.0 + e), g0_lun(a)
    return (15.0 * D_P * RHO_S * a * np.sqrt(math.pi * theta) / (4.0 * (41.0 - 33.0 * eta))
            * (1.0 + 12.0 / 5.0 * eta ** 2 * (4.0 * eta - 3.0) * a * g0
               + 16.0 / (15.0 * math.pi) * (41.0 - 33.0 * eta) * eta * a * g0))


def beta_gidaspow(a, slip, rho_g=RHO_G, mu_g=MU_G):
    alpha_g = 1.0 - a
    ergun = 150.0 * a ** 2 * mu_g / (alpha_g * D_P ** 2) + 1.75 * a * rho_g * slip / D_P
    re = rho_g * D_P * slip / mu_g
    c_d = 24.0 / (alpha_g * re) * (1.0 + 0.15 * (alpha_g * re) ** 0.687) if re < 1000.0 else 0.44
    wen_yu = 0.75 * c_d * a * alpha_g * rho_g * slip * alpha_g ** -2.65 / D_P
    phi = math.atan(150.0 * 1.75 * (0.2 - a)) / math.pi + 0.5
    return phi * wen_yu + (1.0 - phi) * ergun


def wall_shear_jj(a, theta, slip=None):
    return math.pi * math.sqrt(3.0) * SPECULARITY * a * RHO_S * g0_lun(a) * np.sqrt(theta) / (6.0 * ALPHA_MAX)


def wall_dissipation_jj(a, theta):
    return math.sqrt(3.0) * math.pi * (1.0 - E_WALL ** 2) * a * RHO_S * g0_lun(a) * theta ** 1.5 / (4.0 * ALPHA_MAX)


def specularity_li_benyahia(slip, theta, mu_w=FRICTION_WALL, e_w=E_WALL):
    k = 3.5 * mu_w * (1.0 + e_w)
    if k <= 0.2:
        phi0 = 2.0 * k / (7.0 * math.pi)
    else:
        phi0 = (-0.0012596340709032689 + 0.10645510095633175 * k - 0.04281476447854031 * k ** 2
                + 0.009759402181229842 * k ** 3 - 0.0012508257938705263 * k ** 4
                + 0.00008369829630479206 * k ** 5 - 0.000002269550565981776 * k ** 6)
    r = np.abs(slip) / np.sqrt(3.0 * theta)
    r_max = 4.0 * k / (7.0 * math.sqrt(6.0 * math.pi) * phi0)
    sliding = 2.0 * k / (7.0 * math.sqrt(6.0 * math.pi) * np.maximum(r, 1e-300))
    return np.where(r <= r_max, phi0 - 7.0 * math.sqrt(6.0 * math.pi) * phi0 ** 2 / (8.0 * k) * r, sliding)


def wall_shear_li_benyahia(a, theta, slip, mu_w=FRICTION_WALL, e_w=E_WALL):
    return (math.pi * math.sqrt(3.0) * specularity_li_benyahia(slip, theta, mu_w, e_w) * a * RHO_S * g0_lun(a)
            * np.sqrt(theta) / (6.0 * ALPHA_MAX))
