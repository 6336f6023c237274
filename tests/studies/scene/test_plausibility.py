"""Impossible scenes refused before anything runs (studies.scene.plausibility): one line naming the key,
exit 2, nothing written; the shipped scenes pass."""
import pytest

from studies.scene import plausibility
from studies.cli import main
from studies.scene.scene import load_scene, shipped_scenes


@pytest.mark.parametrize("name", sorted(shipped_scenes()))
def test_shipped_scenes_are_plausible(name):
    load_scene(name)


@pytest.mark.parametrize("setting, key, words", [
    ("particles.diameter=2.03", "particles.diameter", "looks like millimetres (2.03 mm = 0.00203 m)"),
    ("particles.diameter=0.0095", "particles.diameter", "must not exceed the inlet (0.009 m)"),
    ("particles.density=1.0", "particles.density", "must exceed the gas density"),
    ("particles.density=2.5", "particles.density", "looks like g/cm3 (2.5 g/cm3 = 2500 kg/m3)"),
    ("gas.viscosity=0.01", "gas.viscosity", "for a gas"),
    ("particles.count=2000000", "particles.count", "more than the column's"),
    ("particles.density=inf", "particles.density", "must be a finite number"),
    ("numerics.end_time=inf", "numerics.end_time", "must be a finite number"),
    ("operating.inlet_velocity=inf", "operating.inlet_velocity", "must be a finite number"),
    ("outputs.checkpoint_interval=inf", "outputs.checkpoint_interval", "must be a finite number"),
    ("operating.outlet_pressure=inf", "operating.outlet_pressure", "must be a finite number"),
])
def test_impossible_input_is_one_line_naming_the_key(setting, key, words, tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--set", setting]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith(f"spoutbed: error: {key}:") and words in err
    assert not out.exists()


def test_a_mesh_beyond_the_memory_is_refused(monkeypatch, capsys):
    """zhao2008-slot at d_m/d_p = 4 is about 2,500 cells: 0.3 GB + 2,500 x 60 kB = 0.45 GB for the TFM;
    on a machine of 0.4 GB it is refused, on one of 1 GB it passes."""
    monkeypatch.setattr(plausibility, "physical_memory", lambda: 0.4e9)
    assert main(["check", "zhao2008-slot", "--model", "tfm"]) == 2
    err = capsys.readouterr().err
    assert "numerics.mesh_ratio: gives about" in err and "GB for model 'tfm'" in err
    monkeypatch.setattr(plausibility, "physical_memory", lambda: 1.0e9)
    assert main(["check", "zhao2008-slot", "--model", "tfm"]) == 0
