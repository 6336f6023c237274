"""Parameter objects: validation messages name the field and the rule; seed 001 Eqs. 13-16."""
import math

import numpy as np
import pytest

from dem.params import (CoulombFriction, DEMConfig, FrictionDSHF, GranularHooke, HertzMindlin,
                        LinearSpringDashpot, LiquidBridge, Material, RollingFriction, Walls)
from meshes.parameter_fields import ParameterError


@pytest.mark.parametrize("make, field", [
    (lambda: Material(density=-1.0), "density"),
    (lambda: LinearSpringDashpot(stiffness=0.0, restitution=0.9), "stiffness"),
    (lambda: LinearSpringDashpot(stiffness=1e3, restitution=1.5), "restitution"),
    (lambda: LinearSpringDashpot(1e3, 0.9, restitution_wall=0.0), "restitution_wall"),
    (lambda: GranularHooke(k_n=1e3, k_t=-1, gamma_n=0.1, gamma_t=0.1), "k_t"),
    (lambda: HertzMindlin(youngs_modulus=2e11, poisson=0.6, restitution=0.9), "poisson"),
    (lambda: HertzMindlin(2e11, 0.3, 0.9, damping_calibration="magic"), "damping_calibration"),
    (lambda: CoulombFriction(mu=-0.1), "mu"),
    (lambda: FrictionDSHF(v_glide=2.0, v_limit=1.0), "v_limit"),
    (lambda: RollingFriction(mu_r=float("nan")), "mu_r"),
    (lambda: LiquidBridge(0.072, 95.0, 1e-12), "contact_angle"),
])
def test_validation_names_field(make, field):
    with pytest.raises(ParameterError, match=field) as caught:
        make()
    assert caught.value.field == field   # the field itself, not only the words


def test_dshf_gliding_coefficient_may_be_zero():
    """mu_glide >= 0, as the scene catalog always allowed (the engine wanted > 0 when the two were declared
    apart): Eqs. 18-20 then give mu_stick at rest, 0 from v_glide on."""
    law = FrictionDSHF(mu_glide=0.0)
    assert law.mu_f(0.0) == 0.5 and law.mu_f(2.0) == 0.0 and law.mu_f(50.0) == 0.0


def test_wall_values_default_to_particle_values():
    law = LinearSpringDashpot(1000.0, 0.9)
    assert law.stiffness_wall == 1000.0 and law.restitution_wall == 0.9
    assert CoulombFriction(0.3).mu_wall == 0.3
    hm = HertzMindlin(2e11, 0.3, 0.9, youngs_modulus_wall=7e10, poisson_wall=0.34, restitution_wall=0.92)
    assert hm.effective_moduli(wall=True)[0] != hm.effective_moduli()[0]


def test_linear_damping_is_seed001_eq13_16():
    """gamma = -2 m12 ln(eta)/t_coll, t_coll = f_loss sqrt(m12/K), f_loss = sqrt(pi^2 + ln^2 eta)."""
    law = LinearSpringDashpot(1000.0, 0.9)
    m12 = 5e-6
    t = math.sqrt(math.pi ** 2 + math.log(0.9) ** 2) * math.sqrt(m12 / 1000.0)
    assert law.collision_time(m12) == pytest.approx(t, rel=1e-14)
    assert law.damping(m12) == pytest.approx(-2 * m12 * math.log(0.9) / t, rel=1e-14)


def test_config_validation():
    law = LinearSpringDashpot(1000.0, 0.9)
    with pytest.raises(ValueError, match="radii"):
        DEMConfig(radii=np.array([1e-3, -1e-3]), density=2380.0, contact=law, dt=1e-5)
    with pytest.raises(ValueError, match="density"):
        DEMConfig(radii=np.full(3, 1e-3), density=np.ones(2), contact=law, dt=1e-5)
    with pytest.raises(ValueError, match="rolling"):
        DEMConfig(radii=np.full(3, 1e-3), density=2380.0, contact=law, dt=1e-5,
                  rolling=RollingFriction(0.03), rotation=False)
    with pytest.raises(ValueError, match="max_dt_fraction"):
        DEMConfig(radii=np.full(3, 1e-3), density=2380.0, contact=law, dt=1e-5, max_dt_fraction=0.9)
    with pytest.raises(ValueError, match="contact"):
        DEMConfig(radii=np.full(3, 1e-3), density=2380.0, contact="hooke", dt=1e-5)
    with pytest.raises(ValueError, match="triangles"):
        Walls(triangles=np.zeros((1, 3, 3)))
