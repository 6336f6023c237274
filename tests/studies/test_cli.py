"""The CLI: check prints the resolved scene and derived quantities; run refuses what an engine lacks."""
import pytest

from studies.cli import main
from studies.report.docs_gen import effects_md, scene_keys_md


def test_check_prints_resolved_scene_and_derived(capsys):
    assert main(["check", "zhao2008-slot", "--set", "numerics.mesh_ratio=3"]) == 0
    out = capsys.readouterr().out
    assert "mesh_ratio = 3.0" in out and "[effects.contact-linear]" in out
    for label in ("particles", "bed mass", "superficial velocity U", "inlet Reynolds number", "estimated cells"):
        assert label in out
    # hand computation: U = 26.68 m/s x 9 mm / 152 mm = 1.5797 m/s (seed 001: 1.58 m/s)
    line = next(l for l in out.splitlines() if "superficial velocity U" in l)
    assert float(line.split()[4]) == pytest.approx(26.68 * 9 / 152, rel=1e-5)


def test_check_derives_count_from_bed_height(capsys):
    """Flat 0.28 x 0.04 m bed, H0 0.2 m, fraction 0.6, d 2.5 mm: 0.6 x 2.24e-3 m3 / 8.18e-9 m3 = 164,285."""
    assert main(["check", "yue2020-rect", "--set", "particles.count=0"]) == 2
    capsys.readouterr()
    import tomllib
    from studies.scene.derived import derived_quantities
    from studies.scene.scene import scene_from_table, read_scene_text
    table = tomllib.loads(read_scene_text("yue2020-rect"))
    del table["particles"]["count"]
    rows = {d.label: d.value for d in derived_quantities(scene_from_table(table))}
    assert rows["particles"] == pytest.approx(0.6 * 0.28 * 0.04 * 0.2 / (3.14159265 * 2.5e-3 ** 3 / 6), rel=1e-4)


def test_run_tfm_refuses_what_the_engine_lacks(tmp_path, capsys):
    """A 3D conical bed needs the 3D TFM, which has not landed: exit 3, one line naming the key,
    nothing written."""
    out = tmp_path / "run"
    assert main(["run", "conical", "--model", "tfm", "--out", str(out), "--set", "geometry.kind=3d"]) == 3
    err = capsys.readouterr().err
    assert "geometry.kind = '3d'" in err and "Nothing was written" in err and not out.exists()
    assert len(err.strip().splitlines()) == 1


def test_effects_listing(capsys):
    assert main(["effects", "--model", "dem"]) == 0
    out = capsys.readouterr().out
    assert "contact-linear" in out and "seed 001 Eqs. 11-16" in out and "granular-temperature-pde" not in out


def test_committed_docs_match_the_code():
    """docs/scene-keys.md and docs/effects.md are generated; regenerate with `spoutbed docs`."""
    import pathlib
    docs = pathlib.Path(__file__).resolve().parents[2] / "docs"
    assert (docs / "scene-keys.md").read_text() == scene_keys_md()
    assert (docs / "effects.md").read_text() == effects_md()


def test_check_reports_dem_contact_time(capsys):
    """Hand computation, seed 001 Eqs. 14-16: m = 2380 pi (2.03e-3)^3/6 = 1.0425e-5 kg, m12 = m/2,
    t_coll = sqrt(pi^2 + ln^2 0.9) sqrt(m12/1000) = 2.2694e-4 s; dt 2.5e-5 s is 0.1102 of it."""
    assert main(["check", "zhao2008-slot"]) == 0
    out = capsys.readouterr().out
    tc = float(next(l for l in out.splitlines() if "#   contact duration" in l).split()[3])
    frac = float(next(l for l in out.splitlines() if "DEM step / contact duration" in l).split()[6])
    import math
    m = 2380 * math.pi * 2.03e-3 ** 3 / 6
    expected = math.sqrt(math.pi ** 2 + math.log(0.9) ** 2) * math.sqrt(m / 2 / 1000.0)
    assert tc == pytest.approx(expected, rel=1e-4) and frac == pytest.approx(2.5e-5 / expected, rel=1e-4)


def test_sigterm_outside_a_runs_steps_is_one_line_and_143(tmp_path, capsys, monkeypatch):
    """issue 21: SIGTERM while a command sets up or writes (here: while meshing, before anything is
    written) says one line and exits 143, as SIGINT exits 130; the lock and the folder made for it
    go, and the previous SIGTERM handler is back afterwards."""
    import os
    import signal
    import time
    from studies.runs import mesh_job

    def killed(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)
        pytest.fail("SIGTERM did not stop the command")
    monkeypatch.setattr(mesh_job, "build_mesh", killed)
    out = tmp_path / "mesh"
    assert main(["mesh", "zhao2008-slot", "--out", str(out)]) == 143
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("spoutbed: interrupted (SIGTERM)"), err
    assert not out.exists() and signal.getsignal(signal.SIGTERM) is signal.SIG_DFL

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(mesh_job, "build_mesh", interrupted)
    assert main(["mesh", "zhao2008-slot", "--out", str(out)]) == 130
    assert capsys.readouterr().err.startswith("spoutbed: interrupted (SIGINT)")


@pytest.mark.parametrize("argv", [["settle", "zhao2008-slot", "--set", "particles.count=400"],
                                  ["sweep", "zhao2008-slot", "--vary", "numerics.mesh_ratio=25", "--models", "tfm"],
                                  ["compare", "RUN"], ["mesh", "zhao2008-slot"]],
                         ids=["settle", "sweep", "compare", "mesh"])
def test_a_folder_another_process_holds_is_refused(argv, tmp_path, capsys):
    """issue 21 item 1: settle, sweep, compare (and mesh) hold the lock of --out as run does; a
    second command into a folder in use stops at once in one line, exit 2, nothing written."""
    import os
    from studies.driver.folder import locked
    out = tmp_path / "out"
    argv = [str(tmp_path / "no-run") if a == "RUN" else a for a in argv]
    with locked(out):
        assert main([*argv, "--out", str(out)]) == 2
        assert sorted(os.listdir(out)) == [".lock"]
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and f"--out: is in use by another spoutbed process (pid {os.getpid()})" in err
