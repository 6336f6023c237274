"""A run's snapshot series opened by ParaView's own readers (Debian's paraview 5.11 through
pvpython, headless: no window is opened, nothing rendered): the fields' XDMF series
DIR/snapshots/fields.xdmf by the reader paraview.simple.OpenDataFile picks and by each of the
three XDMF readers ParaView offers, the particles' collection DIR/snapshots/particles.pvd by its PVD
reader. The run is the falling body of test_driver_loop driven by the run driver, its snapshots
written by the writers of a real run (falling_snapshots.FallingBed).

Expected values, from the model's rules alone: steps of 1.0, 1.5, 0.5 ms in turn (the first of
1.5 ms) end at 1.5, 2, 3, 4.5, 5, 6, 7.5, 8, 9, 10.5, ... ms; a snapshot is taken at the end of the
first step at or past each multiple of outputs.snapshot_interval = 5 ms up to numerics.end_time
= 20 ms: at 5, 10.5, 15 and 20 ms. There the body has fallen x = g t^2 / 2 at v = g t (exact
step rule), so on the unit square pressure = x (1 + X) ranges over [x, 2 x], gas_velocity is
(v, -x, 0) everywhere, and solids_fraction = x X at the centroids of the 8 triangles (X = 1/6, 1/3,
2/3, 5/6) over [x / 6, 5 x / 6]; the 5 particles (radii 1 to 3 mm) sit at height TOP - x, moving (0, -v, 0)."""
import json
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

from falling_snapshots import RADII, TOP, FallingBed
from studies.driver.loop import drive
from test_driver_loop import G, scene_of

PVPYTHON = shutil.which("pvpython")
SCRIPT = pathlib.Path(__file__).with_name("paraview_read.py")
TIMES = (0.005, 0.0105, 0.015, 0.02)                  # s, the snapshots' times (docstring)
XDMF_READERS = ("", ":XDMFReader", ":Xdmf3ReaderS", ":Xdmf3ReaderT")   # "": the one OpenDataFile picks
RTOL = 1e-12                                          # the files hold doubles: read back as written

pytestmark = pytest.mark.skipif(PVPYTHON is None, reason="ParaView is absent (pvpython not found): "
                                "Debian's paraview and python3-paraview, installed by `make setup`")


@pytest.fixture(scope="module")
def paraview(tmp_path_factory):
    """{FILE[:READER]: what ParaView read (paraview_read.py)} of a driven run's two series."""
    scene = scene_of()
    out = tmp_path_factory.mktemp("paraview") / "run"
    drive(scene, out, FallingBed(scene), log=lambda m: None)
    specs = [str(out / "snapshots" / "fields.xdmf") + r for r in XDMF_READERS]
    specs.append(str(out / "snapshots" / "particles.pvd"))
    done = subprocess.run([PVPYTHON, str(SCRIPT), *specs], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    read = json.loads(done.stdout.strip().splitlines()[-1])
    return {spec[len(str(out / "snapshots")) + 1:]: value for spec, value in read.items()}


@pytest.mark.parametrize("reader", XDMF_READERS)
def test_paraview_reads_the_fields_xdmf_series_step_by_step(paraview, reader):
    series = paraview["fields.xdmf" + reader]
    assert series["reader"].lower() == (reader[1:] or "Xdmf3ReaderS").lower()   # XDMFReader: XdmfReader
    np.testing.assert_allclose(series["times"], TIMES, rtol=RTOL)
    assert [s["t"] for s in series["steps"]] == series["times"]
    for t, step in zip(TIMES, series["steps"]):
        x, v = 0.5 * G * t * t, G * t
        points, cells = step["point_arrays"], step["cell_arrays"]
        assert (step["points"], step["cells"]) == (9, 8)
        assert set(points) == {"pressure", "gas_velocity"} and set(cells) == {"solids_fraction"}
        np.testing.assert_allclose(points["pressure"], [[x, 2.0 * x]], rtol=RTOL)
        np.testing.assert_allclose(points["gas_velocity"], [[v, v], [-x, -x], [0.0, 0.0]], rtol=RTOL)
        np.testing.assert_allclose(cells["solids_fraction"], [[x / 6.0, 5.0 * x / 6.0]], rtol=RTOL)


def test_paraview_reads_the_particles_pvd_series_step_by_step(paraview):
    series = paraview["particles.pvd"]
    assert series["reader"] == "PVDReader"
    np.testing.assert_allclose(series["times"], TIMES, rtol=RTOL)
    n = len(RADII)
    for t, step in zip(TIMES, series["steps"]):
        x, v = 0.5 * G * t * t, G * t
        arrays = step["point_arrays"]
        assert step["points"] == n and {"radius", "velocity"} <= set(arrays)
        np.testing.assert_allclose(step["bounds"][2:4], [TOP - x, TOP - x], rtol=RTOL)
        np.testing.assert_allclose(arrays["radius"], [[min(RADII), max(RADII)]], rtol=RTOL)
        np.testing.assert_allclose(arrays["velocity"][1], [-v, -v], rtol=RTOL)
