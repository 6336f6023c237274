"""Bad input: every invalid scene exits with status 2 and one line naming the key and the rule,
with no traceback and nothing written (table-driven, through the real CLI entry point)."""
import subprocess
import sys

import pytest

from studies.cli import main

CASES = [
    # (scene, overrides, key named in the message, words of the rule)
    ("zhao2008-slot", ["particles.density=0"], "particles.density", "must be > 0"),
    ("zhao2008-slot", ["particles.density=-2380"], "particles.density", "must be > 0"),
    ("zhao2008-slot", ["gas.density=0"], "gas.density", "must be > 0"),
    ("zhao2008-slot", ["particles.diameter=0"], "particles.diameter", "must be > 0"),
    ("zhao2008-slot", ["particles.diameter=-1e-3"], "particles.diameter", "must be > 0"),
    ("zhao2008-slot", ["geometry.inlet_width=0.2"], "geometry.inlet_width", "must be < width"),
    ("conical", ["geometry.cone_angle=180"], "geometry.cone_angle", "(0.0, 180.0)"),
    ("conical", ["geometry.cone_angle=0"], "geometry.cone_angle", "(0.0, 180.0)"),
    ("conical", ["geometry.cone_angle=-30"], "geometry.cone_angle", "(0.0, 180.0)"),
    ("zhao2008-slot", ["geometry.base_angle=200"], "geometry.base_angle", "(0.0, 180.0)"),
    ("zhao2008-slot", ["geometry.height=0.1"], "geometry.height", "must exceed the V base height"),
    ("conical", ["geometry.height=0.1"], "geometry.height", "must exceed the cone height"),
    ("conical", ["geometry.inlet_diameter=0.2"], "geometry.inlet_diameter", "must be < column_diameter"),
    ("zhao2008-slot", ["particles.bed_height=0.6"], "particles.bed_height", "below the column top"),
    ("zhao2008-slot", ["geometry.colour=1"], "geometry.colour", "unknown key"),
    ("zhao2008-slot", ["turbulence.model=1"], "turbulence", "unknown section"),
    ("zhao2008-slot", ["effects.drag-magic=on"], "effects.drag-magic", "unknown effect"),
    ("zhao2008-slot", ["effects.contact-linear.spring=3"], "effects.contact-linear.spring", "unknown parameter"),
    ("zhao2008-slot", ["effects.contact-linear.stiffness=-5"], "effects.contact-linear.stiffness", "must be > 0"),
    # a rule across two fields, kept by the engine (dem.params.FrictionDSHF) and named from its error's field
    ("zhao2008-slot", ["effects.friction-dshf.v_limit=0.5"], "effects.friction-dshf.v_limit", "must be >= v_glide"),
    ("zhao2008-slot", ["effects.drag-ergun=on"], "effects", "group 'drag' takes one"),
    ("zhao2008-slot", ["effects.drag-gidaspow=off"], "effects", "needs one 'drag' effect"),
    ("zhao2008-slot", ["effects.particle-rotation=off"], "effects.rotational-drag", "requires effect"),
    ("zhao2008-slot", ["particles.diameter=abc"], "particles.diameter", "must be a number"),
    ("zhao2008-slot", ['particles.density="heavy"'], "particles.density", "must be a number"),
    ("zhao2008-slot", ["particles.count=1.5"], "particles.count", "must be an integer"),
    ("zhao2008-slot", ["numerics.mesh_ratio=0.5"], "numerics.mesh_ratio", "must be >= 1 for model 'dem'"),
    ("zhao2008-slot", ["numerics.tfm_initial_guess=quadratic"], "numerics.tfm_initial_guess", "must be one of"),
    ("zhao2008-slot", ["geometry.kind=axisymmetric"], "geometry.kind", "family 'slot' takes"),
    ("conical", ["numerics.mirror_mesh=true"], "numerics.mirror_mesh", "pseudo-2D slot only"),
    ("zhao2008-slot", ["numerics.mirror_mesh=yes"], "numerics.mirror_mesh", "must be"),
    ("zhao2008-slot", ["geometry.cone_angle=60"], "geometry.cone_angle", "belongs to family 'conical'"),
    ("zhao2008-slot", ["numerics.average_start=3"], "numerics.average_start", "before the end"),
    ("zhao2008-slot", ["numerics.dt_dem=1e-3"], "numerics.dt_dem", "must not exceed numerics.dt_gas"),
    ("zhao2008-slot", ["numerics.dt_dem=1e-4"], "numerics.dt_dem", "of the DEM contact duration"),
    ("zhao2008-slot", ["numerics.inlet_cells=1"], "numerics.inlet_cells", "must be >= 2 for the TFM"),
    ("yue2020-rect", ["numerics.dt_dem=1e-4"], "numerics.dt_dem", "of the DEM Rayleigh time"),
    ("zhao2008-slot", ["geometry.width"], "--set", "section.key=value"),
    ("no-such-scene", [], "SCENE", "no such file"),
]


@pytest.mark.parametrize("scene,overrides,key,rule", CASES, ids=[f"{c[1][0] if c[1] else c[0]}" for c in CASES])
@pytest.mark.parametrize("command", ["check", "mesh"])
def test_bad_scene_exits_2_with_one_line(tmp_path, capsys, scene, overrides, key, rule, command):
    out = tmp_path / "out"
    argv = [command, scene] + [a for o in overrides for a in ("--set", o)]
    if command == "mesh":
        argv += ["--out", str(out)]
    code = main(argv)
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert code == 2
    assert len(lines) == 1, captured.err
    assert lines[0].startswith("spoutbed: error: ")
    assert key in lines[0] and rule in lines[0], lines[0]
    assert "Traceback" not in captured.err
    assert not out.exists(), "bad input must write nothing"


def test_dem_rule_only_for_dem():
    """d_m/d_p below 1 is a DEM rule: a TFM-only check accepts it, a DEM run refuses it."""
    assert main(["check", "zhao2008-slot", "--model", "tfm", "--set", "numerics.mesh_ratio=0.5"]) == 0
    assert main(["run", "zhao2008-slot", "--model", "dem", "--out", "/nonexistent/x",
                 "--set", "numerics.mesh_ratio=0.5"]) == 2


def test_real_process_exit_status_and_single_line(tmp_path):
    """The installed console script: status 2, one stderr line, no traceback, no output folder."""
    out = tmp_path / "mesh"
    proc = subprocess.run([sys.executable, "-m", "studies.cli", "mesh", "conical", "--set",
                           "geometry.cone_angle=190", "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0 and "geometry.cone_angle" in proc.stderr
    assert "Traceback" not in proc.stderr and not out.exists()
