"""A scene's DEM bed under coarse-graining (studies.runs.dem_bed, studies.scene.dem_params): N/s^3
parcels of s d, rounded, into the same bed height, the contact law scaled; s = 1 the bed of the effect
off; effects it does not scale refused with one line naming effects.coarse-graining."""
import dataclasses

import numpy as np
import pytest

from studies.errors import SceneError
from studies.runs.dem_bed import dem_config, insertion_top, particle_count
from studies.scene.scene import load_scene

SCENE = "vila-pseudo2d"   # contact-hooke, friction-coulomb, rotation: all scaled


def _scene(*sets):
    return load_scene(SCENE, ["particles.count=4000", *sets], models=["dem"])


def test_parcels_stand_for_s_cubed_particles_in_the_same_bed_height():
    off, on = _scene(), _scene("effects.coarse-graining.factor=2")
    d = off.particles.diameter
    assert particle_count(off) == 4000 and particle_count(on) == 500        # 4000 / 2^3
    assert particle_count(_scene("effects.coarse-graining.factor=3")) == 148   # 148.1, the nearest whole
    c_off, c_on = dem_config(off, 4000), dem_config(on, 500)
    assert np.all(c_on.radii == d) and np.all(c_off.radii == 0.5 * d)
    assert c_on.contact.k_n == 2 * c_off.contact.k_n and c_on.contact.gamma_n == 4 * c_off.contact.gamma_n
    # the same solids volume, so the same insertion height up to the extra parcel radius of its margin
    assert insertion_top(on, c_on) - insertion_top(off, c_off) == pytest.approx(d, rel=1e-6)


def test_s_one_is_the_bed_of_the_effect_off():
    off, one = _scene(), _scene("effects.coarse-graining.factor=1")
    assert particle_count(one) == particle_count(off)
    a, b = dem_config(off, 4000), dem_config(one, 4000)
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name == "walls":
            assert np.array_equal(x.planes, y.planes) and np.array_equal(x.triangles, y.triangles)
        else:
            assert np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y, f.name


@pytest.mark.parametrize("effect", ["rolling-friction", "cohesion-liquid-bridge", "lift-saffman"])
def test_unscaled_effects_are_refused(effect):
    """Refused when the scene is read (its DEM step rows are derived), before anything is built."""
    with pytest.raises(SceneError) as err:
        _scene("effects.coarse-graining.factor=2", f"effects.{effect}=on")
    assert err.value.key == "effects.coarse-graining" and effect in str(err.value)


def test_off_in_every_shipped_scene():
    import pathlib
    for path in sorted((pathlib.Path(__file__).parents[3] / "scenes").glob("*.toml")):
        assert "coarse-graining" not in load_scene(path.stem).effects, path.stem
