"""Scenes load into typed, validated objects; overrides reach every key; shipped scenes are complete."""
import tomllib

import pytest

from studies.scene.effects import for_model
from studies.scene.scene import load_scene, scene_from_table, shipped_scenes
from studies.scene.scene_text import resolved_toml

CASE_NAMES = {"zhao2008-slot", "yue2020-rect", "vila-pseudo2d", "rong2010-conical2d", "conical"}


def test_every_reference_case_is_shipped():
    assert CASE_NAMES <= set(shipped_scenes())


@pytest.mark.parametrize("name", sorted(CASE_NAMES))
def test_shipped_scene_loads_and_round_trips(name):
    """The resolved TOML printed by `check` loads back into the same scene."""
    scene = load_scene(name)
    again = scene_from_table(tomllib.loads(resolved_toml(scene)))
    assert again.geometry == scene.geometry and again.particles == scene.particles
    assert again.numerics == scene.numerics and set(again.effects) == set(scene.effects)
    assert all(again.effects[k].values == scene.effects[k].values for k in scene.effects)


def test_zhao_values_from_the_papers():
    s = load_scene("zhao2008-slot")
    assert (s.geometry.width, s.geometry.depth, s.geometry.inlet_width) == (0.152, 0.015, 0.009)
    assert s.particles.count == 15950 and s.particles.diameter == 2.03e-3
    assert s.effects["contact-linear"]["stiffness"] == 1000.0
    assert s.effects["friction-dshf"]["mu_stick"] == 0.5  # default from seed 001
    assert s.effects["frictional-viscosity-schaeffer"]["angle_of_internal_friction"] == 28.5


def test_override_any_key_and_effect_params():
    s = load_scene("zhao2008-slot", ["numerics.mesh_ratio=3", "geometry.base=flat",
                                     "effects.contact-linear.stiffness=2e3", "effects.lift-saffman=on",
                                     "scene.models=[\"dem\"]"])
    assert s.numerics.mesh_ratio == 3.0 and isinstance(s.numerics.mesh_ratio, float)
    assert s.geometry.base == "flat"
    assert s.effects["contact-linear"]["stiffness"] == 2000.0
    assert "lift-saffman" in s.effects and s.scene.models == ["dem"]


def test_effects_split_by_model():
    """An effect of the other model is not handed to an engine (it costs nothing there)."""
    s = load_scene("zhao2008-slot")
    dem, tfm = for_model(s.effects, "dem"), for_model(s.effects, "tfm")
    assert "contact-linear" in dem and "contact-linear" not in tfm
    assert "granular-temperature-pde" in tfm and "granular-temperature-pde" not in dem
    assert "drag-gidaspow" in dem and "drag-gidaspow" in tfm
