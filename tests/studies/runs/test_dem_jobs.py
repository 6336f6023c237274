"""`spoutbed verify` and `spoutbed settle`: the DEM engine driven from scenes and the command line."""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.runs.dem_walls import particle_walls
from studies.scene.scene import load_scene


def test_verify_prints_measured_expected_and_error(capsys):
    assert main(["verify", "restitution_linear", "energy_conservation"]) == 0
    out = capsys.readouterr().out
    assert "dem.restitution_linear" in out and "dem.energy_conservation" in out and "FAIL" not in out


def test_verify_takes_scene_style_overrides_as_json(capsys):
    """--set particles.diameter and --set restitution both reach the case (expected e follows)."""
    assert main(["verify", "restitution_linear", "--json", "--set", "particles.diameter=3e-3",
                 "--set", "restitution=0.7"]) == 0
    (rec,) = json.loads(capsys.readouterr().out)
    assert rec["expected"] == 0.7 and rec["rel_error"] < 0.01


def test_verify_refuses_an_unknown_parameter(capsys):
    assert main(["verify", "--set", "colour=3"]) == 2
    assert "colour" in capsys.readouterr().err


def test_slot_walls_close_the_column_and_cover_the_inlet():
    """Walls of zhao2008-slot: front/back planes at y = 0 and y = 15 mm, triangles of the V base and
    verticals, and a cover across the 9 mm orifice at z = 0; the outlet is the column top."""
    walls = particle_walls(load_scene("zhao2008-slot"))
    assert walls.planes.shape == (2, 6) and walls.outlet_height == 0.5
    tri = walls.triangles
    at_floor = np.all(np.abs(tri[:, :, 2]) < 1e-12, axis=1)
    assert at_floor.any(), "no wall across the orifice"
    cover = tri[at_floor]
    assert cover[:, :, 0].min() == pytest.approx(-0.0045) and cover[:, :, 0].max() == pytest.approx(0.0045)


def test_settle_a_small_bed_writes_state_and_report(tmp_path, capsys):
    """400 particles of the zhao2008-slot scene settle in the V base; nothing is lost, the report
    has units, the settled state and a VTK snapshot are written."""
    out = tmp_path / "bed"
    assert main(["settle", "zhao2008-slot", "--out", str(out), "--set", "particles.count=400",
                 "--set", "particles.bed_height=0.03"]) == 0
    report = json.loads((out / "settle.json").read_text())
    assert report["particles"] == 400 and report["settled"] and report["units"]["bed_height"] == "m"
    assert 0.01 < report["bed_height"] < 0.06
    assert (out / "settled.npz").exists() and (out / "particles.vtu").exists()
