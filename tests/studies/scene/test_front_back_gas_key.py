"""walls.front_back_gas: the gas's friction on a slot's front and back walls, the same law for both
models (studies.scene.tfm_params.front_back_gas into TFMParams.front_back_gas and
GasParams.front_back_gas); bad values and a friction of walls the slot does not have are refused."""
import pytest

from studies.errors import SceneError
from studies.scene.coupling_params import coupling_params
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params


@pytest.mark.parametrize("overrides, law", [
    ([], "turbulent"),                                     # zhao2008-slot: the k-epsilon gas's wall functions
    (["walls.front_back_gas=laminar"], "laminar"),
    (["walls.front_back_gas=none"], None),
    (["effects.turbulence-k-epsilon=off", "walls.gas=no-slip"], "laminar"),   # auto without wall functions
    (["walls.front_back=false"], None),
])
def test_both_models_get_the_same_front_and_back_gas_law(overrides, law):
    scene = load_scene("zhao2008-slot", overrides)
    assert tfm_params(scene).front_back_gas == law
    assert coupling_params(scene).gas.front_back_gas == law


@pytest.mark.parametrize("overrides, words", [
    (["walls.front_back_gas=rough"], "must be one of"),
    (["walls.front_back=false", "walls.front_back_gas=laminar"], "needs walls.front_back = true"),
])
def test_bad_front_and_back_gas_is_refused_naming_the_key(overrides, words):
    with pytest.raises(SceneError) as caught:
        load_scene("zhao2008-slot", overrides)
    assert caught.value.key == "walls.front_back_gas" and words in str(caught.value)
