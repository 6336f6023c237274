"""Coarse-grained DEM (dem.coarse_graining): a parcel pair's restitution is the particles', the
contact force at the same strain is s^2 times the particles' (the bulk stress of Bierwisch et al.
2009), s = 1 changes nothing, parcel counts, and the refused combinations."""
import math

import numpy as np
import pytest

from dem.coarse_graining import CoarseGraining, parcel_count, refused_combinations, scaled_contact
from dem.engine import Simulation
from dem.params import DEMConfig, GranularHooke, HertzMindlin, LinearSpringDashpot, Walls
from meshes.parameter_fields import ParameterError

D, RHO = 1e-3, 2500.0
FREE = Walls(domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
LAWS = {
    "linear": LinearSpringDashpot(stiffness=500.0, restitution=0.8),
    "hooke": GranularHooke(k_n=500.0, k_t=500.0, gamma_n=2e-4, gamma_t=0.0, damping_calibration="continuous"),
    "hertz": HertzMindlin(youngs_modulus=5e7, poisson=0.3, restitution=0.8, impact_speed=1.0),
}


def _hooke_restitution(k, gamma, m12):
    """The damped oscillator's restitution, by hand: e = exp(-gamma/(2 m12) pi/w),
    w = sqrt(k/m12 - (gamma/(2 m12))^2)."""
    a = gamma / (2 * m12)
    return math.exp(-a * math.pi / math.sqrt(k / m12 - a * a))


def _pair_restitution(law, s, speed=0.5, dt=2e-7):
    """Head-on collision of two parcels of s D without gravity: -(relative speed after)/(before)."""
    r = 0.5 * s * D
    cfg = DEMConfig(radii=np.full(2, r), density=RHO, contact=scaled_contact(law, s, D), dt=dt, gravity=(0, 0, 0),
                    walls=FREE, rotation=False)
    sim = Simulation(cfg, np.array([[-r - 1e-6 * s, 0, 0], [r + 1e-6 * s, 0, 0]]),
                     np.array([[speed, 0, 0], [-speed, 0, 0]]))
    for _ in range(200):
        sim.run(100)
        if sim.x[1, 0] - sim.x[0, 0] > 2 * r + 1e-6 * s:
            break
    return (sim.v[1, 0] - sim.v[0, 0]) / (2 * speed)


@pytest.mark.parametrize("name", sorted(LAWS))
def test_parcel_pair_restitution_is_the_particles(name):
    """At s = 2 and 3 a parcel pair bounces with the particle pair's restitution (0.5 %), and that is
    the law's: 0.8 for the linear and Hertz laws, the damped oscillator's for Hooke's constants."""
    law = LAWS[name]
    m12 = 0.5 * RHO * math.pi / 6 * D ** 3
    expected = _hooke_restitution(500.0, 2e-4, m12) if name == "hooke" else 0.8
    e1 = _pair_restitution(law, 1.0)
    assert e1 == pytest.approx(expected, rel=5e-3)
    for s in (2.0, 3.0):
        assert _pair_restitution(law, s) == pytest.approx(e1, rel=5e-3)


def _static_force(law, s, strain):
    """Normal force between two parcels of s D at rest overlapping by strain * s D (N)."""
    r = 0.5 * s * D
    cfg = DEMConfig(radii=np.full(2, r), density=RHO, contact=scaled_contact(law, s, D), dt=1e-7, gravity=(0, 0, 0),
                    walls=FREE, rotation=False, overlap_threshold=0.1)
    sim = Simulation(cfg, np.array([[0.0, 0, 0], [2 * r * (1 - strain), 0, 0]]))
    return sim.f[1, 0]


@pytest.mark.parametrize("name", sorted(LAWS))
def test_contact_force_at_the_same_strain_scales_as_s_squared(name):
    """Bierwisch et al. (2009): at the same overlap per diameter a parcel contact carries s^2 times
    the particles' force, so the stress F/(s d)^2 of a packing is the same; particle forces by hand
    (K delta, k_n delta, 4/3 E* sqrt(R*) delta^3/2)."""
    strain = 0.01
    delta = strain * D
    law = LAWS[name]
    if name == "hertz":
        e_star = 1.0 / (2 * (1 - 0.3 ** 2) / 5e7)
        by_hand = 4.0 / 3.0 * e_star * math.sqrt(0.25 * D) * delta ** 1.5
    else:
        by_hand = 500.0 * delta
    for s in (1.0, 2.0, 3.0):
        assert _static_force(law, s, strain) == pytest.approx(s * s * by_hand, rel=1e-9)


def test_s_one_is_the_law_itself_and_the_same_run():
    """s = 1: scaled_contact returns the law unchanged, and a settling pair of parcels takes bit for
    bit the steps of the particles."""
    for law in LAWS.values():
        assert scaled_contact(law, 1.0, D) is law
    runs = []
    for law in (LAWS["linear"], scaled_contact(LAWS["linear"], 1.0, D)):
        cfg = DEMConfig(radii=np.full(2, 0.5 * D), density=RHO, contact=law, dt=1e-6, walls=Walls(
            planes=np.array([[0, 0, 0, 0, 0, 1.0]]), domain_min=(-1, -1, -1), domain_max=(1, 1, 1)))
        sim = Simulation(cfg, np.array([[0.0, 0, 0.003], [0.0002, 0, 0.0045]]))
        sim.run(3000)
        runs.append((sim.x.copy(), sim.v.copy()))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])


def test_hertz_reference_speed_is_the_particles():
    """Velocities are not scaled, so the Hertz damping is calibrated at the particle's sqrt(2 g d)."""
    law = scaled_contact(HertzMindlin(youngs_modulus=5e7, poisson=0.3, restitution=0.8), 3.0, D)
    assert law.impact_speed == pytest.approx(math.sqrt(2 * 9.81 * D), rel=1e-15)
    assert law.youngs_modulus == 5e7


def test_hooke_damping_per_unit_mass_scales_as_one_over_s():
    law = GranularHooke(k_n=100.0, k_t=50.0, gamma_n=8.0, gamma_t=4.0, damping_per_unit_mass=True)
    scaled = scaled_contact(law, 2.0, D)
    assert (scaled.k_n, scaled.k_t, scaled.gamma_n, scaled.gamma_t) == (200.0, 100.0, 4.0, 2.0)
    absolute = scaled_contact(GranularHooke(k_n=100.0, k_t=50.0, gamma_n=8.0, gamma_t=4.0), 2.0, D)
    assert (absolute.gamma_n, absolute.gamma_n_wall) == (32.0, 32.0)


def test_parcel_count_rounds_to_the_nearest_whole_parcel():
    assert parcel_count(7426, 2.0) == 928          # 928.25
    assert parcel_count(7426, 3.0) == 275          # 275.04
    assert parcel_count(1000, 2.0) == 125
    assert parcel_count(3, 3.0) == 1


def test_factor_below_one_is_refused_and_combinations():
    with pytest.raises(ParameterError) as err:
        CoarseGraining(0.5)
    assert err.value.field == "factor" and err.value.effect == "coarse-graining"
    assert refused_combinations({"contact-linear": 1, "rolling-friction": 1, "magnus": 1}) == [
        "rolling-friction", "magnus"]
    assert refused_combinations({"contact-linear": 1, "friction-coulomb": 1}) == []
