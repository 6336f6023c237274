"""A value the engine refuses becomes a SceneError naming the scene key, found from the field the engine
error carries (meshes.parameter_fields.ParameterError), not from its message."""
import pytest

from studies.errors import SceneError
from studies.scene.scene import load_scene
from studies.scene.tfm_params import scene_key_of, tfm_params


@pytest.mark.parametrize("overrides, key, words", [
    # passes the scene's own rules, refused by tfm.params.TFMParams (the fraction above alpha_max)
    (["numerics.tfm_initial_fraction=0.64", "particles.packing_limit=0.6"], "numerics.tfm_initial_fraction",
     "(tfm.params TFMParams.initial_alpha_s)"),
    # an effect's field: effects.EFFECT.FIELD, the effect named by the engine class
    (["particles.packing_limit=0.45", "numerics.tfm_initial_fraction=0.4"],
     "effects.frictional-pressure-ktgf.friction_packing_limit", "must be below alpha_max = 0.45"),
])
def test_tfm_refusal_names_the_scene_key(overrides, key, words):
    scene = load_scene("zhao2008-slot", overrides, models=["tfm"])
    with pytest.raises(SceneError) as caught:
        tfm_params(scene)
    assert caught.value.key == key
    assert words in str(caught.value), str(caught.value)


def test_step_error_fields_name_their_scene_key():
    assert scene_key_of("TimeStepping.cfl_max") == "numerics.tfm_cfl"
    assert scene_key_of("WallJohnsonJackson.specularity") == "effects.wall-johnson-jackson.specularity"
    assert scene_key_of("Closures.drag") == "effects"
    assert scene_key_of("Nothing.at_all") is None
