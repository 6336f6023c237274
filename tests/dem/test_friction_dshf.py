"""friction-dshf, seed 001 Eqs. 17-21: the coefficient against the equations' limits."""
import pytest

from dem.friction_dshf import dshf_force, dshf_mu
from dem.params import FrictionDSHF

P = FrictionDSHF()   # seed 001 Table 3: 0.5, 0.2, 0.1, 1 m/s, 10 m/s, 100


def mu(v):
    return dshf_mu(v, P.mu_stick, P.mu_glide, P.mu_limit, P.v_glide, P.v_limit, P.slope_limit)


def test_limits_of_eqs_18_to_21():
    assert mu(0.0) == pytest.approx(0.5)                 # Eq. 18 at rest: mu_stick
    assert mu(1.0) == pytest.approx(0.2)                 # Eq. 18 meets Eq. 19 at v_glide
    assert mu(5.0) == 0.2                                # Eq. 19
    assert mu(10.0) == pytest.approx(0.2)                # Eq. 20 starts continuous at v_limit
    assert mu(1e9) == pytest.approx(0.1, rel=1e-4)       # Eq. 20 -> mu_limit
    # Eq. 18 at half the gliding speed: 0.5 + 0.3 (0.5 - 2) 0.5 = 0.275
    assert mu(0.5) == pytest.approx(0.275)
    assert P.mu_f(0.5) == pytest.approx(0.275)


def test_force_opposes_slip_and_is_capped():
    fx, fy, fz = dshf_force(2.0, 0.0, 0.0, 1.0, 1.0, 1.0, *[getattr(P, k) for k in
                            ("mu_stick", "mu_glide", "mu_limit", "v_glide", "v_limit", "slope_limit")])
    assert fx == pytest.approx(-0.2) and fy == 0.0 and fz == 0.0
    # tiny slip: the force that stops it within a step (m_t v/dt) is less than mu F_n
    fx, _, _ = dshf_force(1e-6, 0.0, 0.0, 1.0, 1e-5, 1e-5, 0.5, 0.2, 0.1, 1.0, 10.0, 100.0)
    assert fx == pytest.approx(-1e-6)
