"""The scene fingerprint of checkpoints (studies.driver.window): it follows the keys away from their
defaults, so a key added to spoutbed later leaves the checkpoints of runs at its default resumable,
while any key the run set away from its default, and any effect switched on or off, still tells
another run."""
from studies.driver.window import RESUMABLE, fingerprint, fingerprints, legacy_fingerprint
from studies.scene.scene import load_scene
from studies.scene.scene_text import resolved_table

BASE = ["numerics.end_time=6.0", "numerics.average_start=1.0", "numerics.mesh_ratio=3"]


def _scene(*extra, models=("dem",)):
    return load_scene("zhao2008-slot", [*BASE, *extra], models=models)


def test_a_key_given_at_its_default_is_the_same_run():
    """operating.inlet_schedule = [] is its default: same fingerprint as the scene that leaves it out.
    The all-keys (legacy) fingerprint is the same too here, but it would not be for a key the code
    did not yet have when the checkpoint was written."""
    assert fingerprint(_scene("operating.inlet_schedule=[]")) == fingerprint(_scene())
    assert fingerprint(_scene("numerics.cfl=1.0")) == fingerprint(_scene())     # resumable and its default


def test_a_key_dropped_from_the_table_at_its_default_leaves_the_fingerprint():
    """What a key added to spoutbed later looks like to a checkpoint written before it: the table
    without that key. Dropping a key that sits at its default changes the all-keys hash only."""
    import studies.scene.scene_text as st
    scene = _scene()
    table = resolved_table(scene)
    assert table["operating"]["inlet_schedule"] == []
    original = st.resolved_table
    try:
        def older(sc):
            t = original(sc)
            del t["operating"]["inlet_schedule"]
            return t
        st.resolved_table = older
        older_new, older_legacy = fingerprint(scene), legacy_fingerprint(scene)
    finally:
        st.resolved_table = original
    assert older_new == fingerprint(scene)
    assert older_legacy != legacy_fingerprint(scene)


def test_keys_away_from_their_default_and_effects_still_tell_another_run():
    base = fingerprint(_scene())
    assert fingerprint(_scene("numerics.mesh_ratio=4")) != base
    assert fingerprint(_scene("gas.density=1.2")) != base
    assert fingerprint(_scene("effects.turbulence-k-epsilon.intensity=0.05")) != base   # not the scene's 0.0619
    assert fingerprint(_scene("effects.contact-linear.stiffness=999.0")) != base
    assert fingerprint(_scene("numerics.end_time=8.0")) == base                       # RESUMABLE
    assert "end_time" in RESUMABLE["numerics"]


def test_a_checkpoint_with_the_older_all_keys_fingerprint_resumes(tmp_path, monkeypatch):
    """A checkpoint written with legacy_fingerprint (as every checkpoint before 2026-12-24) is resumed
    by studies.driver.folder.check_resumable; one with neither fingerprint is refused."""
    import pytest
    from test_driver_loop import Falling, scene_of
    import studies.driver.loop as loop
    from studies.errors import SceneError
    scene = scene_of()
    for name, written, accepted in (("legacy", legacy_fingerprint, True), ("foreign", lambda sc: "0" * 16, False)):
        out = tmp_path / name
        monkeypatch.setattr(loop, "fingerprint", written)
        with pytest.raises(SystemExit):
            loop.drive(scene, out, Falling(scene, signal_at=7), log=lambda m: None)
        monkeypatch.setattr(loop, "fingerprint", fingerprint)
        if accepted:
            loop.drive(scene, out, Falling(scene), resume=True, log=lambda m: None)
            assert (out / "result.nc").exists()
        else:
            with pytest.raises(SceneError, match="^--resume: .*another scene"):
                loop.drive(scene, out, Falling(scene), resume=True, log=lambda m: None)
    assert fingerprints(scene) == (fingerprint(scene), legacy_fingerprint(scene))
