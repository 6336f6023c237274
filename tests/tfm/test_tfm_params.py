"""TFM parameter objects: seed 001 defaults, validation naming the field, effect names of the catalog."""
import pytest

from tfm import params as P


def test_defaults_are_seed_001_table_2():
    p = P.TFMParams()
    assert (p.particles.d, p.particles.rho_s, p.particles.e_ss, p.particles.alpha_max) == (2.03e-3, 2380.0, 0.9, 0.65)
    assert p.closures.frictional_viscosity.angle_of_internal_friction == 28.5
    assert p.closures.frictional_pressure.friction_packing_limit == 0.5
    assert p.solids_wall.specularity == 0.4
    assert p.time.dt == 1e-4 and p.initial_alpha_s == 0.65


@pytest.mark.parametrize("make, field", [
    (lambda: P.Particles(d=-1.0), "Particles.d"),
    (lambda: P.Particles(e_ss=1.2), "Particles.e_ss"),
    (lambda: P.Gas(mu_g=0.0), "Gas.mu_g"),
    (lambda: P.Closures(drag="drag-stokes"), "Closures.drag"),
    (lambda: P.Closures(granular_viscosity="viscosity-lun"), "Closures.granular_viscosity"),
    (lambda: P.Closures(frictional_pressure=None), "Closures.frictional_viscosity"),
    (lambda: P.FrictionalViscositySchaeffer(angle_of_internal_friction=95.0),
     "FrictionalViscositySchaeffer.angle_of_internal_friction"),
    (lambda: P.WallJohnsonJackson(specularity=1.5), "WallJohnsonJackson.specularity"),
    (lambda: P.TimeStepping(dt=1e-4, dt_min=1e-3), "TimeStepping.dt_min"),
    (lambda: P.TimeStepping(initial_guess="quadratic"), "TimeStepping.initial_guess"),
    (lambda: P.TFMParams(initial_alpha_s=0.7), "TFMParams.initial_alpha_s"),
    (lambda: P.TFMParams(particles=P.Particles(alpha_max=0.45), initial_alpha_s=0.4), "friction_packing_limit"),
    (lambda: P.GranularTemperaturePDE(conductivity="lun"), "GranularTemperaturePDE.conductivity"),
])
def test_bad_values_name_their_field(make, field):
    with pytest.raises(P.TFMParameterError, match=field.replace(".", r"\.")) as caught:
        make()
    assert f"{caught.value.owner}.{caught.value.field}".endswith(field)   # the field, not only the words


def test_inlet_ramp_is_linear_then_constant():
    inlet = P.Inlet(velocity=26.68, ramp_time=0.1)
    assert inlet.velocity_at(0.0) == 0.0
    assert inlet.velocity_at(0.05) == pytest.approx(13.34)
    assert inlet.velocity_at(0.5) == 26.68
    assert P.Inlet(velocity=10.0).velocity_at(0.0) == 10.0


def test_effect_names_are_in_the_catalog():
    from studies.scene.effect_catalog import REGISTRY

    c = P.Closures()
    names = [c.drag, c.granular_temperature.effect, c.radial_distribution, c.solids_pressure,
             c.granular_viscosity, c.bulk_viscosity, c.frictional_viscosity.effect, c.frictional_pressure.effect,
             P.GranularTemperatureAlgebraic.effect, "viscosity-gidaspow",
             P.WallJohnsonJackson.effect, P.WallNoSlip.effect, P.WallFreeSlip.effect]
    for name in names:
        assert name in REGISTRY.effects, name
    # parameter names too
    for cls in (P.FrictionalViscositySchaeffer, P.FrictionalPressureJohnsonJackson, P.WallJohnsonJackson):
        declared = {q.name for q in REGISTRY.effects[cls.effect].params}
        assert set(cls.__dataclass_fields__) == declared, cls
