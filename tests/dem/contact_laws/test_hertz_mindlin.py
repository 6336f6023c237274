"""dem.contact_laws.hertz_mindlin: packing, Rayleigh time, Hertz contact time and static overlap."""
import math

import numpy as np
import pytest

from dem.contact_laws import hertz_mindlin as hm
from dem.damping_calibration import HERTZ, discrete_restitution
from dem.params import DEMConfig, HertzMindlin


def _cfg(law):
    return DEMConfig(radii=np.array([1e-3, 0.5e-3]), density=np.array([2380.0, 2500.0]), contact=law, dt=1e-9)


def test_pack_holds_moduli_and_damping_coefficient():
    law = HertzMindlin(2e8, 0.3, 0.9, youngs_modulus_wall=4e8, restitution_wall=0.5, damping_calibration="exact")
    e_star, g_star = law.effective_moduli()
    assert hm.pack(law, False, _cfg(law)) == [e_star, g_star, hm.exact_damping_coefficient(0.9), 0.0, 0.0]
    e_w, g_w = law.effective_moduli(wall=True)
    assert hm.pack(law, True, _cfg(law)) == [e_w, g_w, hm.exact_damping_coefficient(0.5), 0.0, 0.0]
    lig = HertzMindlin(2e8, 0.3, 0.9, damping_calibration="liggghts")
    assert hm.pack(lig, False, _cfg(lig))[2] == hm.liggghts_damping_coefficient(0.9)


@pytest.mark.parametrize("speed, wall", [(None, False), (None, True), (2.0, False)])
def test_discrete_damping_holds_e_at_the_step_and_reference_speed(speed, wall):
    """Default: c whose velocity-Verlet collision of the median pair at dt and the reference speed
    (given, or sqrt(2 g d) of the median diameter) has e; the step in units of
    T = (m*^2/(k^2 v))^(1/5), k = 4/3 E* sqrt(R*)."""
    law = HertzMindlin(2e8, 0.3, 0.3, youngs_modulus_wall=1e30, poisson_wall=0.0, impact_speed=speed)  # rigid wall
    radii, rho = np.full(3, 1e-3), 2380.0
    m = rho * 4 / 3 * math.pi * 1e-9
    m_star, r_star = (m, 1e-3) if wall else (m / 2, 0.5e-3)
    e_star = 2e8 / (1 - 0.09) if wall else 2e8 / (2 * (1 - 0.09))
    v = speed or math.sqrt(2 * 9.81 * 2e-3)
    k = 4 / 3 * e_star * math.sqrt(r_star)
    t_unit = (m_star ** 2 / (k ** 2 * v)) ** 0.2
    dt = 3.2186 * t_unit / 18                                  # 18 steps per undamped contact
    c = hm.pack(law, wall, DEMConfig(radii=radii, density=rho, contact=law, dt=dt))[2]
    assert c != pytest.approx(hm.exact_damping_coefficient(0.3), rel=0.01)
    assert discrete_restitution(c * math.sqrt(1.5), dt / t_unit, exponent=HERTZ) == pytest.approx(0.3, rel=1e-9)


def test_discrete_damping_without_gravity_needs_the_impact_speed():
    law = HertzMindlin(2e8, 0.3, 0.3)
    cfg = DEMConfig(radii=np.full(2, 1e-3), density=2380.0, contact=law, dt=1e-7, gravity=(0, 0, 0))
    with pytest.raises(ValueError, match="impact_speed"):
        hm.pack(law, False, cfg)


def test_critical_time_is_the_rayleigh_time_of_the_smallest_particle():
    law = HertzMindlin(2e8, 0.3, 0.9)
    g = 2e8 / 2.6
    expected = math.pi * 0.5e-3 * math.sqrt(2500.0 / g) / (0.1631 * 0.3 + 0.8766)
    assert hm.critical_time(law, _cfg(law)) == pytest.approx(expected)


def test_static_overlap_inverts_the_kernel_force():
    law = HertzMindlin(2e8, 0.3, 0.9)
    p = np.array(hm.pack(law, True, _cfg(law)))
    delta = hm.static_overlap(law, 1e-4, 1e-3, wall=True)
    fn, _, _ = hm.normal_law.py_func(delta, 0.0, 1e-5, 1e-3, p)
    assert fn == pytest.approx(1e-4, rel=1e-12)
    e_star, _ = law.effective_moduli(wall=True)
    assert hm.contact_time(law, 1e-5, 1e-3, 2.0, wall=True) == hm.hertz_contact_time(1e-5, 1e-3, e_star, 2.0)


def test_bad_impact_speed_is_refused_by_name():
    with pytest.raises(ValueError, match="impact_speed"):
        HertzMindlin(2e8, 0.3, 0.9, impact_speed=0.0)
