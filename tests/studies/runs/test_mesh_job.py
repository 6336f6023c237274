"""`spoutbed mesh` and `spoutbed demo` write the mesh, its picture and a quality report."""
import json

import numpy as np
import pytest

from meshes.build import build_mesh
from studies.cli import main
from studies.scene.meshing import geometry_of, mesh_spec_of
from studies.scene.scene import load_scene


def test_mesh_command_writes_everything(tmp_path, capsys):
    out = tmp_path / "mesh"
    assert main(["mesh", "zhao2008-slot", "--out", str(out), "--set", "numerics.mesh_ratio=5"]) == 0
    for name in ("mesh.xdmf", "mesh.h5", "mesh.vtu", "boundary.vtu", "mesh.png", "quality.json"):
        assert (out / name).stat().st_size > 0, name
    report = json.loads((out / "quality.json").read_text())
    assert report["cells"] > 1000 and 0 < report["worst_quality"] <= 1
    # d_m = 5 d_p away from the inlet; inlet cells 9 mm / 3 = 3 mm = 1.48 d_p
    assert report["h_max_over_dp"] == pytest.approx(5.0, rel=0.35)
    assert report["domain_measure"] == pytest.approx(report["analytic_measure"], rel=1e-9)
    assert "cells" in capsys.readouterr().out


def test_an_out_that_cannot_be_written_is_refused_before_meshing(tmp_path, capsys, monkeypatch):
    """issue 21: the folder is checked writable (and locked, as for run) before the mesh is built:
    one line naming --out, exit 2, nothing built."""
    from studies.runs import mesh_job
    monkeypatch.setattr(mesh_job, "build_mesh", lambda *a: pytest.fail("meshed before the folder was checked"))
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["mesh", "zhao2008-slot", "--out", str(blocker / "mesh")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--out: must be a folder this user can write" in err


def test_zhao_mesh_sensitivity_follows_inverse_square():
    """Cells fall about as (d_m/d_p)^-2 for the zhao2008-slot scene (slope of the log-log fit)."""
    scene = load_scene("zhao2008-slot")
    ratios = np.array([2.0, 3.0, 4.0, 5.0])
    cells = np.array([build_mesh(geometry_of(scene), mesh_spec_of(scene, r)).mesh.topology.index_map(2).size_global
                      for r in ratios])
    slope = np.polyfit(np.log(ratios), np.log(cells), 1)[0]
    print("zhao2008-slot cells at d_m/d_p = 2,3,4,5:", cells.tolist(), "slope", round(slope, 3))
    assert np.all(np.diff(cells) < 0)
    assert -2.3 < slope < -1.7


def test_demo_writes_the_mesh_picture(tmp_path):
    assert main(["demo", "--out", str(tmp_path / "demo")]) == 0
    assert (tmp_path / "demo" / "mesh" / "mesh.png").stat().st_size > 10_000
