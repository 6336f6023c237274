"""One XDMF time series per run (studies.driver.snapshots): the driver's field snapshots, each a
one-step XDMF + HDF5 file of dolfinx under DIR/snapshots/NNNN/ (meshes.export.write_fields_xdmf),
are listed in one file DIR/snapshots/STEM.xdmf that meshio.xdmf.TimeSeriesReader opens and reads
step by step with the times of DIR/snapshots/index.json; a run that fails, leaving a snapshot
written after its last checkpoint, and is resumed ends with the series of the straight run (that
snapshot once, written again, not twice). The falling body of test_driver_loop as the model, its
fields on a unit square of 2 x 2 cells: pressure = x (1 + X), gas_velocity = (v, -x) (P2), read
here, and a cell field (falling_snapshots.FallingFields)."""
import json

import meshio
import numpy as np
import pytest

from studies.driver.loop import drive
from studies.errors import RunFailed
from falling_snapshots import FallingFields
from test_driver_loop import scene_of


def read_series(path):
    """[(t, points, point data)] of every step of an XDMF time series, by meshio."""
    steps = []
    with meshio.xdmf.TimeSeriesReader(path) as reader:
        points, _ = reader.read_points_cells()
        for k in range(reader.num_steps):
            t, point_data, _ = reader.read_data(k)
            steps.append((t, points, point_data))
    return steps


def snapshot_times(out):
    return [e["t"] for e in json.loads((out / "snapshots" / "index.json").read_text())["snapshots"]]


def test_one_xdmf_series_holds_every_snapshot_with_its_time(tmp_path):
    scene = scene_of()
    out = tmp_path / "run"
    model = FallingFields(scene)
    drive(scene, out, model, log=lambda m: None)
    assert [name for name, _ in model.snapshots] == ["0001", "0002", "0003", "0004"]
    steps = read_series(out / "snapshots" / "fields.xdmf")
    assert [t for t, _, _ in steps] == snapshot_times(out) == [t for _, t in model.snapshots]
    v = 0.0
    for t, points, data in steps:
        x, v = 0.5 * 9.81 * t * t, 9.81 * t                 # the body at the snapshot (exact step rule)
        assert set(data) == {"pressure", "gas_velocity"} and data["pressure"].shape[0] == points.shape[0] == 9
        np.testing.assert_allclose(data["pressure"][:, 0], x * (1.0 + points[:, 0]), rtol=1e-9)
        np.testing.assert_allclose(data["gas_velocity"][:, :2], np.tile([v, -x], (9, 1)), rtol=1e-9)
    assert v > 0.0


def test_a_resumed_run_ends_with_the_series_of_the_straight_run(tmp_path):
    """Step 12 fails with its state spoiled: the last checkpoint is at 8 ms, the snapshot 0002
    (10.5 ms) came after it; resumed, the run writes 0002 again and the series lists it once."""
    scene = scene_of()
    out, straight = tmp_path / "cut", tmp_path / "straight"
    with pytest.raises(RunFailed):
        drive(scene, out, FallingFields(scene, fail_at=12, kept=False), log=lambda m: None)
    before = read_series(out / "snapshots" / "fields.xdmf")
    assert [t for t, _, _ in before] == snapshot_times(out) and len(before) == 2
    with np.load(out / "checkpoint.npz") as data:
        assert float(data["run.t"]) < before[1][0]          # 0002 is after the checkpoint
    resumed = FallingFields(scene)
    drive(scene, out, resumed, resume=True, log=lambda m: None)
    assert [name for name, _ in resumed.snapshots] == ["0002", "0003", "0004"]
    drive(scene, straight, FallingFields(scene), log=lambda m: None)
    a, b = (read_series(p / "snapshots" / "fields.xdmf") for p in (out, straight))
    assert [t for t, _, _ in a] == [t for t, _, _ in b] == snapshot_times(out) and len(a) == 4
    for (_, pa, da), (_, pb, db) in zip(a, b):
        np.testing.assert_array_equal(pa, pb)
        for name in ("pressure", "gas_velocity"):
            np.testing.assert_array_equal(da[name], db[name])


def test_snapshots_after_the_checkpoint_leave_the_series_on_resume(tmp_path):
    """The same failed run resumed with numerics.end_time lowered to 9 ms, before 0002's time: no
    snapshot is written again, and the series (and the index) list 0001 alone from the resume on."""
    out = tmp_path / "cut"
    with pytest.raises(RunFailed):
        drive(scene_of(), out, FallingFields(scene_of(), fail_at=12, kept=False), log=lambda m: None)
    assert len(read_series(out / "snapshots" / "fields.xdmf")) == 2
    shorter = scene_of(end=0.009)
    resumed = FallingFields(shorter)
    drive(shorter, out, resumed, resume=True, log=lambda m: None)
    assert resumed.snapshots == []
    steps = read_series(out / "snapshots" / "fields.xdmf")
    assert [t for t, _, _ in steps] == snapshot_times(out) and len(steps) == 1 and steps[0][0] < 0.008
