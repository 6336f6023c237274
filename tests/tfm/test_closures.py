"""Kinetic-theory closures against hand-computed values.

Glass beads of seed 001: rho_s 2380 kg/m3, d 2.03 mm, e 0.9, alpha_max 0.65, alpha_fr 0.5, phi 28.5 deg.
States (alpha_s, Theta m2/s2; strain rate D11, D12, D22 1/s):
  S1 (0.30, 0.01;  1.0, 0.5, -0.2)   below friction
  S2 (0.55, 0.001; 0.0, 2.0,  0.0)   pure shear, frictional
  S3 (0.60, 0.05; -0.5, 0.1,  0.3)   compressing, frictional
g0 by hand: S1 (0.3/0.65)^(1/3) = 0.77280, g0 = 1/0.22720 = 4.40148; S2 (0.84615)^(1/3) = 0.94584,
g0 = 18.4629; S3 (0.92308)^(1/3) = 0.97367, g0 = 37.9822.
"""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem
from petsc4py import PETSc

from coupling.cellwise import CellwiseFields
from tfm.closures import (algebraic_temperature, frictional_stress, granular_energy, granular_viscosity,
                          johnson_jackson_wall, radial_distribution, solids_pressure, strain_rate)

STATES = {"alpha_s": [0.3, 0.55, 0.6], "theta": [0.01, 1e-3, 0.05],
          "d11": [1.0, 0.0, -0.5], "d12": [0.5, 2.0, 0.1], "d22": [-0.2, 0.0, 0.3]}


class Setup:
    def __init__(self):
        self.cells = CellwiseFields(3, list(STATES) + ["beta"])
        m = self.cells.mesh

        def const(v):
            return fem.Constant(m, PETSc.ScalarType(v))

        self.rho_s, self.d, self.e = const(2380.0), const(2.03e-3), const(0.9)
        self.alpha_max, self.alpha_fr = const(0.65), const(0.5)
        f = self.cells
        self.a, self.theta = f["alpha_s"], f["theta"]
        self.D = ufl.as_matrix([[f["d11"], f["d12"]], [f["d12"], f["d22"]]])
        self.g0 = radial_distribution.radial_distribution_lun(self.a, self.alpha_max)
        self.kinetic_args = (self.a, self.rho_s, self.d, self.theta, self.e, self.g0)

    def values(self, expression, **extra):
        return self.cells.compile(expression)(**STATES, beta=extra.get("beta", 0.0))


@pytest.fixture(scope="module")
def s():
    return Setup()


def check(s, expression, expected, rtol=1e-12, **extra):
    np.testing.assert_allclose(s.values(expression, **extra), expected, rtol=rtol, atol=0.0)


def test_radial_distribution_lun(s):
    check(s, s.g0, [4.401483806246266, 18.4628960423368, 37.98221484167472])


def test_radial_distribution_capped_and_clipped(s):
    """At and beyond alpha_max g0 is 1/(1 - (1 - 1e-3)^(1/3)) = 2999.5; at alpha_s < 0 it is 1."""
    f = s.cells.compile(s.g0)
    capped = 1.0 / (1.0 - (1.0 - 1e-3) ** (1.0 / 3.0))
    np.testing.assert_allclose(f(alpha_s=[0.65, 0.9, -0.01]), [capped, capped, 1.0], rtol=1e-12)


def test_solids_pressure_lun(s):
    """S1: 0.3 * 2380 * 0.01 * (1 + 2 * 1.9 * 0.3 * 4.40148) = 7.14 * 6.01769 = 42.9663."""
    check(s, solids_pressure.solids_pressure_lun(s.a, s.rho_s, s.theta, s.e, s.g0),
          [42.96631758932211, 51.819975621585435, 6254.600718505911])


def test_shear_viscosity_syamlal_obrien(s):
    """S1: col = 0.8 * 0.09 * 2380 * 2.03e-3 * 4.40148 * 1.9 * sqrt(0.01/pi) = 0.164128;
    kin = 0.3 * 2380 * 2.03e-3 * sqrt(0.01 pi) / (6 * 2.1) * (1 + 0.4 * 1.9 * 1.7 * 0.3 * 4.40148)
    = 0.020355 * 2.71061 = 0.055173; mu_s = 0.219302."""
    check(s, granular_viscosity.viscosity_syamlal_obrien(*s.kinetic_args),
          [0.21930150910122342, 0.8986608797531916, 15.443996950726216])


def test_shear_viscosity_gidaspow(s):
    """S1: kin = 10 * 2380 * 2.03e-3 * sqrt(0.01 pi) / (96 * 1.9 * 4.40148) * (1 + 0.8 * 4.40148 * 0.3
    * 1.9)^2 = 0.010652 * 9.1118 = 0.096452; mu_s = 0.164128 + 0.096452 = 0.260581."""
    check(s, granular_viscosity.viscosity_gidaspow(*s.kinetic_args),
          [0.26058060788270626, 0.9489578748805104, 16.178773595242376])


def test_bulk_viscosity_lun(s):
    """lambda_s = 5/3 mu_s,col: S1 5/3 * 0.164128 = 0.273547."""
    check(s, granular_viscosity.bulk_viscosity_lun(*s.kinetic_args),
          [0.27354703638374445, 1.2195948997723791, 21.113400460515056])


def test_johnson_jackson_frictional_pressure(s):
    """S1 below alpha_fr: 0. S2: 0.05 * 0.05^2 / 0.1^5 = 12.5 Pa. S3: 0.05 * 0.1^2 / 0.05^5 = 1600 Pa."""
    check(s, frictional_stress.frictional_pressure_johnson_jackson(s.a, s.alpha_fr, s.alpha_max),
          [0.0, 12.5, 1600.0], rtol=1e-11)


def test_deviatoric_second_invariant(s):
    """I_2D = 1/6[(D11-D22)^2 + D22^2 + D11^2] + D12^2 (D33 = 0): S1 (1.44 + 0.04 + 1)/6 + 0.25 = 0.66333;
    S2 4; S3 (0.64 + 0.09 + 0.25)/6 + 0.01 = 0.173333."""
    check(s, strain_rate.second_invariant_deviatoric(s.D), [0.6633333333333333, 4.0, 0.17333333333333334])


def test_schaeffer_frictional_viscosity(s):
    """S2: 12.5 sin(28.5 deg) / (2 sqrt(4 + 1e-8)) = 12.5 * 0.477159 / 4 = 1.49112 Pa s;
    S3: 1600 * 0.477159 / (2 * 0.416333) = 916.88 Pa s (below the 1000 Pa s bound); S1 0."""
    p_fr = frictional_stress.frictional_pressure_johnson_jackson(s.a, s.alpha_fr, s.alpha_max)
    i2d = strain_rate.second_invariant_deviatoric(s.D)
    check(s, frictional_stress.frictional_viscosity_schaeffer(p_fr, s.a, s.alpha_fr, i2d),
          [0.0, 1.4911211239473792, 916.8785897791184], rtol=1e-11)


def test_collisional_dissipation(s):
    """S1: 12 (1 - 0.81) 0.09 * 2380 * 4.40148 * 0.01^1.5 / (2.03e-3 sqrt(pi)) = 597.424 W/m3."""
    check(s, granular_energy.collisional_dissipation(s.a, s.rho_s, s.d, s.theta, s.e, s.g0),
          [597.4237005153485, 266.358176562193, 230557.16487252244])


def test_dissipation_coefficient_times_theta_to_three_halves(s):
    coefficient = granular_energy.dissipation_coefficient(s.a, s.rho_s, s.d, s.e, s.g0)
    check(s, coefficient * s.theta ** 1.5, [597.4237005153485, 266.358176562193, 230557.16487252244])


def test_interphase_exchange(s):
    """phi_s = -3 beta Theta: beta 500, S1 -15, S2 -1.5, S3 -75."""
    check(s, granular_energy.interphase_exchange(s.cells["beta"], s.theta), [-15.0, -1.5, -75.0], beta=500.0)


def test_conductivity_syamlal(s):
    """eta = 0.95; S1: 15 * 2.03e-3 * 2380 * 0.3 * sqrt(0.01 pi) / (4 * 9.65) * (1 + 2.4 * 0.9025 * 0.8
    * 0.3 * 4.40148 + 16/(15 pi) * 9.65 * 0.95 * 0.3 * 4.40148) = 0.100005 * 7.38537 = 0.738577."""
    check(s, granular_energy.conductivity_syamlal(*s.kinetic_args),
          [0.7385774396427481, 2.905687228528762, 49.7472079013471])


def test_conductivity_gidaspow(s):
    check(s, granular_energy.conductivity_gidaspow(*s.kinetic_args),
          [1.0537148228953934, 3.5884403975996113, 60.74040782571928])


@pytest.mark.parametrize("beta, expected", [
    (0.0, [3.5857572841003506e-06, 5.3982101325482516e-05, 5.2546003632598005e-06]),
    (500.0, [2.0942151818051464e-06, 5.2689433349520774e-05, 5.032757393628546e-06]),
])
def test_algebraic_granular_temperature(s, beta, expected):
    """The expected Theta are not from the closed form: they are roots of the balance
    -p_col tr D + 2 mu_s D:D + (lambda_s - 2/3 mu_s)(tr D)^2 = gamma + 3 beta Theta, with p_col =
    2 (1 + e) rho_s g0 alpha_s^2 Theta, the Syamlal-O'Brien mu_s and the Lun lambda_s, found by
    300 geometric bisections on [1e-30, 100] (tests/tfm docstring states)."""
    theta = algebraic_temperature.algebraic_granular_temperature(
        s.a, s.rho_s, s.d, s.e, s.g0, s.D, beta=s.cells["beta"])
    check(s, theta, expected, rtol=1e-9, beta=beta)


def test_johnson_jackson_wall_terms(s):
    """S1: c_w = pi sqrt(3) 0.4 * 0.3 * 2380 * 4.40148 * 0.1 / (6 * 0.65) = 175.389 kg/m2/s; with
    |u_slip|^2 = 0.25 and e_w = 0.9: q_w = 175.389 * 0.25 - sqrt(3) pi 0.19 * 0.3 * 2380 * 4.40148
    * 1e-3/(4 * 0.65) = 43.847 - 1.2500 = 42.598 W/m2."""
    args = (s.a, s.rho_s, s.theta, s.g0, s.alpha_max, 0.4)
    check(s, johnson_jackson_wall.wall_shear_coefficient(*args),
          [175.38934430867909, 426.5258481607243, 6768.608265419968])
    check(s, johnson_jackson_wall.wall_energy_flux(*args, 0.9, 0.25),
          [42.59768699897043, 106.32756237336656, 1451.0203968994056])


def test_gidaspow_viscosity_dilute_limit_is_chapman_enskog():
    """alpha_s -> 0, g0 -> 1, e = 1: mu_s -> 5 sqrt(pi)/96 rho_s d sqrt(Theta) (kinetic theory of gases)."""
    c = CellwiseFields(1, ["alpha_s"])
    g0 = radial_distribution.radial_distribution_lun(c["alpha_s"], 0.65)
    mu = granular_viscosity.viscosity_gidaspow(c["alpha_s"], 2380.0, 2e-3, 0.04, 1.0, g0)
    value = c.compile(mu)(alpha_s=1e-12)[0]
    # g0(1e-12) = 1 + (1e-12/0.65)^(1/3) + ... = 1.000115, hence 2e-4
    assert value == pytest.approx(5.0 * math.sqrt(math.pi) / 96.0 * 2380.0 * 2e-3 * 0.2, rel=2e-4)
