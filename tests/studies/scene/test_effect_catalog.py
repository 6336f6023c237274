"""The effect catalog declares no parameter itself: each effect parameter is an engine dataclass field
(meshes.parameter_fields.declared) and the catalog's Param is read from it."""
import dataclasses
import inspect
from types import MappingProxyType

from coupling import params as cp
from dem import coarse_graining as cg
from dem import params as dp
from studies.scene import effect_catalog
from tfm import params as tp
from coupling.turbulence import params as turbulence_params

ENGINE_MODULES = (tp, dp, cp, cg, turbulence_params)


def _field(cls, name):
    return next(f for f in dataclasses.fields(cls) if f.name == name)


def _engine_fields():
    """Every dataclass field of the engines' parameter modules, by identity."""
    return {id(f): (cls, f) for module in ENGINE_MODULES for _, cls in inspect.getmembers(module, inspect.isclass)
            if dataclasses.is_dataclass(cls) and cls.__module__ == module.__name__ for f in dataclasses.fields(cls)}


def test_the_catalog_param_is_the_engine_field():
    """The specularity of wall-johnson-jackson is tfm.params.WallJohnsonJackson.specularity itself: the same
    field object, its default, unit, doc and rule data."""
    field = _field(tp.WallJohnsonJackson, "specularity")
    param = effect_catalog.REGISTRY.effects["wall-johnson-jackson"].param("specularity")
    assert param.source is field
    assert (param.default, param.unit, param.doc) == (field.default, field.metadata["unit"], field.metadata["doc"])
    assert param.rule.data == field.metadata["rule"]


def test_changing_the_engine_field_changes_the_catalog(monkeypatch):
    """A new default, unit or rule on the engine field is what the rebuilt catalog holds and checks."""
    field = _field(tp.WallJohnsonJackson, "specularity")
    meta = dict(field.metadata, unit="percent", rule=("range", 0.0, 0.5, "[]"))
    monkeypatch.setattr(field, "default", 0.25)
    monkeypatch.setattr(field, "metadata", MappingProxyType(meta))
    param = effect_catalog.build_registry().effects["wall-johnson-jackson"].param("specularity")
    assert (param.default, param.unit) == (0.25, "percent")
    assert param.rule.text == "must lie in [0.0, 0.5]"
    assert param.rule.holds(0.5) and not param.rule.holds(0.6)


def test_every_effect_parameter_comes_from_an_engine_field():
    fields = _engine_fields()
    alone = [f"{e.name}.{p.name}" for e in effect_catalog.REGISTRY.effects.values() for p in e.params
             if id(p.source) not in fields]
    assert not alone, f"declared only in studies/: {alone}"
    some = [p for e in effect_catalog.REGISTRY.effects.values() for p in e.params]
    assert len(some) > 40   # the check saw the parameters (about fifty today)


def test_a_scene_form_is_declared_on_the_engine_field():
    """Where the scene gives a parameter otherwise than the engine takes it, the field says so: the wall's
    Poisson ratio defaults to 0.34 in a scene but to the particles' value (None) in dem.params, and the
    bridge volume is a fraction of a particle volume in a scene but m3 in the engine."""
    catalog = effect_catalog.REGISTRY.effects
    field = _field(dp.HertzMindlin, "poisson_wall")
    param = catalog["contact-hertz-mindlin"].param("poisson_wall")
    assert param.source is field and field.default is None
    assert param.default == field.metadata["scene"]["default"]
    assert dp.HertzMindlin(2e11, 0.3, 0.9).poisson_wall == 0.3
    bridge = catalog["cohesion-liquid-bridge"].param("bridge_volume")
    assert (bridge.unit, bridge.source.metadata["unit"]) == ("-", "m3")


def test_the_void_fraction_length_is_the_filter_length_in_particle_diameters():
    """void-fraction-smoothed.length is VoidFractionParams.filter_length's scene form: L = length d_p (m)."""
    from studies.scene.coupling_params import coupling_params
    from studies.scene.scene import load_scene
    param = effect_catalog.REGISTRY.effects["void-fraction-smoothed"].param("length")
    assert param.source is _field(cp.VoidFractionParams, "filter_length")
    scene = load_scene("zhao2008-slot", ["effects.void-fraction-smoothed.length=3"], models=["dem"])
    assert coupling_params(scene).void_fraction.filter_length == 3 * scene.particles.diameter
