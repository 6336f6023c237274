"""Minimum fluidisation: the shared correlations (coupling/closures/fluidisation.py) against values
worked by hand, the two-branch fit on made-up curves, the fixed-bed branch of the CFD-DEM case
(coupling.verification.minimum_fluidisation) and, under `make validate`, the whole case."""
import math

import numpy as np
import pytest

from coupling import verification as cv
from coupling.closures.fluidisation import (archimedes_number, buoyant_bed_weight, ergun_minimum_fluidisation,
                                            fluidisation_fit, wen_yu_minimum_fluidisation)
from coupling.closures.drag import ergun_pressure_gradient

AIR = dict(rho_g=1.225, mu_g=1.7894e-5)
BEADS = dict(d=1e-3, rho_s=2500.0)


def test_archimedes_number_of_1_mm_glass_in_air_by_hand():
    """Ar = rho_g (rho_s - rho_g) g d^3/mu^2 = 1.225 x 2498.775 x 9.81 x 1e-9 / (1.7894e-5)^2
    = 3.00284e-5 / 3.20195e-10 = 9.3782e4 (worked by hand)."""
    assert archimedes_number(**BEADS, **AIR) == pytest.approx(9.3782e4, rel=1e-4)


def test_wen_yu_of_1_mm_glass_in_air_by_hand():
    """Wen & Yu (1966): Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 = sqrt(1135.69 + 3826.30) - 33.7
    = 70.441 - 33.7 = 36.741; U_mf = Re mu/(rho_g d) = 36.741 x 1.7894e-5/1.225e-3 = 0.53669 m/s."""
    assert wen_yu_minimum_fluidisation(**BEADS, **AIR) == pytest.approx(0.53669, rel=1e-4)


def test_ergun_of_1_mm_glass_at_void_fraction_04_by_hand():
    """Ergun (1952) at U_mf, e = 0.4: 1.75/e^3 = 27.344, 150 (1 - e)/e^3 = 1406.25, so
    27.344 Re^2 + 1406.25 Re - 93782 = 0, Re = (-1406.25 + sqrt(1406.25^2 + 4 x 27.344 x 93782))/(2 x 27.344)
    = (-1406.25 + 3497.84)/54.688 = 38.246; U_mf = 38.246 x 1.7894e-5/1.225e-3 = 0.55868 m/s."""
    assert ergun_minimum_fluidisation(0.4, **BEADS, **AIR) == pytest.approx(0.55868, rel=1e-4)


def test_wen_yu_limits_are_the_viscous_and_inertial_forms():
    """Small Ar: Re_mf -> 0.0408 Ar/(2 x 33.7) = Ar/1652, U_mf = d^2 (rho_s - rho_g) g/(1650 mu) to the
    rounding of the constants; large Ar: Re_mf -> sqrt(0.0408 Ar), U_mf^2 = d (rho_s - rho_g) g/(24.5 rho_g)."""
    d, rho_s, rho_g, mu, g = 50e-6, 2500.0, 1.225, 1.7894e-5, 9.81
    viscous = d ** 2 * (rho_s - rho_g) * g / (1650.0 * mu)
    assert wen_yu_minimum_fluidisation(d, rho_s, rho_g, mu) == pytest.approx(viscous, rel=3e-3)
    d = 0.2
    inertial = math.sqrt(d * (rho_s - rho_g) * g / (24.5 * rho_g))
    assert wen_yu_minimum_fluidisation(d, rho_s, rho_g, mu) == pytest.approx(inertial, rel=3e-3)


@pytest.mark.parametrize("eps", [0.35, 0.4, 0.45])
def test_ergun_minimum_fluidisation_is_where_the_ergun_drag_carries_the_bed(eps):
    """The quadratic's root against the other road: bisection of the Ergun drag law's fixed-bed
    pressure gradient against the buoyant weight (coupling.verification.minimum_fluidisation_velocity),
    and the pressure gradient there is (1 - e)(rho_s - rho_g) g."""
    u = ergun_minimum_fluidisation(eps, **BEADS, **AIR)
    assert u == pytest.approx(cv.minimum_fluidisation_velocity("drag-ergun", eps, 1e-3, 2500.0, 1.225, 1.7894e-5),
                              rel=1e-9)
    weight = (1 - eps) * (2500.0 - 1.225) * 9.81
    assert ergun_pressure_gradient(eps, u, 1e-3, 1.225, 1.7894e-5) == pytest.approx(weight, rel=1e-12)
    assert buoyant_bed_weight(1 - eps, 2500.0, 1.225) == pytest.approx(weight, rel=1e-15)


def test_fit_finds_the_intersection_of_a_made_up_curve():
    """dp = 1000 U + 500 U^2 below, 1500 Pa above: they meet at U = 1 m/s; the split is found by itself."""
    u = np.array([0.3, 0.6, 0.9, 1.2, 1.5, 2.0])
    dp = np.where(u < 1.0, 1000 * u + 500 * u ** 2, 1500.0)
    fit = fluidisation_fit(u, dp)
    assert fit.split == 3
    assert fit.u_mf == pytest.approx(1.0, rel=1e-12)
    assert (fit.a, fit.b, fit.plateau) == pytest.approx((1000.0, 500.0, 1500.0), rel=1e-10)


def test_fit_with_a_scattered_plateau_keeps_the_split():
    """+-3 % about the plateau (a bubbling bed): the split stays, U_mf moves by the plateau's mean."""
    u = np.array([0.3, 0.6, 0.9, 1.2, 1.5, 2.0])
    dp = np.where(u < 1.0, 1000 * u + 500 * u ** 2, 1500.0 * np.array([1, 1, 1, 1.03, 0.97, 1.02]))
    fit = fluidisation_fit(u, dp)
    assert fit.split == 3
    assert fit.fixed_bed(fit.u_mf) == pytest.approx(fit.plateau, rel=1e-12)
    assert fit.u_mf == pytest.approx(1.0, rel=0.01)


def test_fit_refuses_too_few_or_unordered_points():
    with pytest.raises(ValueError):
        fluidisation_fit([0.1, 0.2, 0.3], [1.0, 2.0, 2.0])
    with pytest.raises(ValueError):
        fluidisation_fit([0.1, 0.3, 0.2, 0.4], [1.0, 2.0, 2.0, 2.0])


@pytest.mark.parametrize("ratio", [0.5, 0.9])
def test_fixed_bed_branch_of_the_cfd_dem_case_is_ergun(ratio):
    """The case's fixed-bed points: the packed_bed column of 1 mm spheres at eps 0.4, Gidaspow drag
    (its Ergun branch; the Wen-Yu share is 0.3 %), at 0.5 and 0.9 U_mf of Ergun: within 1 %."""
    u = ratio * ergun_minimum_fluidisation(0.4, **BEADS, **AIR)
    loop, height = cv.packed_bed(1e-3, 0.4, u, "A", "drag-gidaspow")
    gradient = cv._inlet_pressure(loop.gas) / height - 1.225 * 9.81
    expected = ergun_pressure_gradient(0.4, u, 1e-3, 1.225, 1.7894e-5)
    print(f"\n{ratio} U_mf: -dp/dz {gradient:.2f} Pa/m, Ergun {expected:.2f} Pa/m")
    assert gradient == pytest.approx(expected, rel=0.01)


@pytest.fixture(scope="module")
def case_records():
    """The whole slow case, run once (3 packed beds and 3 DEM beds of 709 spheres; about 2 minutes)."""
    records = cv.minimum_fluidisation()
    for rec in records:
        print(f"{rec['name']}: {rec['measured']:.5g} vs {rec['expected']:.5g} {rec['unit']} ({rec['rel_error']:.2e})")
    return {rec["name"]: rec for rec in records}


@pytest.mark.validate
def test_cfd_dem_pressure_drops_and_minimum_fluidisation(case_records):
    """Every checked record within its tolerance: the fixed-bed gradients against Ergun (5 %), the
    plateau's weight carried by the gas and the distributor plate together at 1.3, 1.6 and 2 U_mf
    (1 %), U_mf against Ergun and Wen-Yu (10 %)."""
    assert {"U_mf (intersection) vs Ergun", "U_mf (intersection) vs Wen-Yu"} <= set(case_records)
    checked = [rec for rec in case_records.values() if rec["tolerance"] is not None]
    assert sum(name.startswith("momentum balance at") for name in case_records) == 3
    for rec in checked:
        assert rec["rel_error"] <= rec["tolerance"], rec

