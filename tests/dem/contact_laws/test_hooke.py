"""dem.contact_laws.hooke: packing, critical time, contact time and static overlap (seed 003 Eq. 5)."""
import math

import numpy as np
import pytest

from dem.contact_laws import hooke
from dem.damping_calibration import discrete_restitution
from dem.params import DEMConfig, GranularHooke

M = 2380.0 * 4.0 / 3.0 * math.pi * 1e-9


def _cfg(law):
    return DEMConfig(radii=np.full(3, 1e-3), density=2380.0, contact=law, dt=1e-6)


def test_pack_holds_the_given_constants_when_continuous():
    law = GranularHooke(1000.0, 286.0, 0.01, 0.005, k_n_wall=1500.0, damping_per_unit_mass=True,
                        damping_calibration="continuous")
    assert hooke.pack(law, False, _cfg(law)) == [1000.0, 286.0, 0.01, 0.005, 1.0]
    assert hooke.pack(law, True, _cfg(law)) == [1500.0, 286.0, 0.01, 0.005, 1.0]


@pytest.mark.parametrize("wall", [False, True])
def test_pack_scales_gamma_n_to_the_constants_restitution_at_the_step(wall):
    """Default: gamma_n scaled so that the velocity-Verlet collision at dt has the e of the damped
    oscillator of the constants, e = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = gamma/(2 sqrt(m12 k))."""
    k, gamma, dt = 1000.0, 0.02, 1.6e-5          # 0.0727 of pi sqrt(m12/k) for the pair: 13.8 steps
    law = GranularHooke(k, 286.0, gamma, 0.0)
    m12 = M if wall else M / 2
    zeta = gamma / (2 * math.sqrt(m12 * k))
    e = math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
    packed = hooke.pack(law, wall, DEMConfig(radii=np.full(3, 1e-3), density=2380.0, contact=law, dt=dt))
    assert packed[:2] == [k, 286.0] and packed[3:] == [0.0, 0.0]
    assert packed[2] != pytest.approx(gamma, rel=1e-3)             # the step does change it
    g = packed[2] / math.sqrt(m12 * k)
    assert discrete_restitution(g, dt * math.sqrt(k / m12)) == pytest.approx(e, rel=1e-9)


def test_kernel_force_scales_damping_by_mass_when_asked():
    p = np.array([1000.0, 286.0, 2.0, 1.0, 1.0])
    fn, kt, gt = hooke.normal_law.py_func(1e-5, 0.1, M / 2, 1e-3, p)
    assert (fn, kt, gt) == pytest.approx((1000.0 * 1e-5 + 2.0 * M / 2 * 0.1, 286.0, M / 2))


def test_critical_time_is_the_damped_oscillator_duration():
    law = GranularHooke(1000.0, 286.0, 1e-4, 0.0)
    m12 = M / 2
    expected = math.pi / math.sqrt(1000.0 / m12 - (1e-4 / (2 * m12)) ** 2)
    assert hooke.critical_time(law, _cfg(law)) == pytest.approx(expected)
    assert hooke.contact_time(law, m12, 5e-4, 1.0) == pytest.approx(expected)
    assert hooke.static_overlap(law, 1.0, 1e-3) == pytest.approx(1e-3)


def test_bad_damping_calibration_is_refused_by_name():
    with pytest.raises(ValueError, match="damping_calibration"):
        GranularHooke(1000.0, 286.0, 0.01, 0.0, damping_calibration="exact")
