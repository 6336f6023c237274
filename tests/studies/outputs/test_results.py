"""The results schema: a run's Dataset round-trips through result.nc with units and provenance."""
import json

import numpy as np
import pytest

from studies.outputs import results
from studies.outputs.cost import CostMeter
from studies.scene.scene import load_scene
from studies.scene.scene_text import resolved_toml


def _dataset(scene):
    x, z = results.averaging_grid(scene)
    t = np.linspace(0.0, 0.1, 5)
    series = {"pressure_drop": np.full(5, 1200.0), "bed_height": np.full(5, 0.1),
              "particle_kinetic_energy": np.zeros(5)}
    fields = {n: np.zeros((z.size, x.size)) for n, v in results.VARIABLES.items() if v[0] == results.FIELD}
    return results.make_result(scene, "tfm", t, x, z, series, fields, resolved_toml(scene))


def test_grid_covers_the_column_at_the_requested_spacing():
    """Hand computation: 152 mm / 4 mm = 38 columns, 500 mm / 4 mm = 125 rows, centres inside."""
    scene = load_scene("zhao2008-slot")
    x, z = results.averaging_grid(scene)
    assert (x.size, z.size) == (38, 125)
    assert x[0] == pytest.approx(-0.076 + 0.002) and z[-1] == pytest.approx(0.5 - 0.002)


def test_axisymmetric_grid_is_radial():
    x, _ = results.averaging_grid(load_scene("conical"))
    assert x.min() > 0 and x.max() < 0.076


def test_round_trip_with_units_and_provenance(tmp_path):
    scene = load_scene("zhao2008-slot")
    path = results.write_result(_dataset(scene), tmp_path)
    ds = results.read_result(path)
    assert ds.attrs["model"] == "tfm" and ds.attrs["scene_name"] == "zhao2008-slot"
    assert "[geometry]" in ds.attrs["scene"] and ds.attrs["code_version"].startswith("spoutbed")
    assert ds["pressure"].attrs["units"] == "Pa" and ds["z"].attrs["units"] == "m"
    assert float(ds["pressure_drop"][0]) == 1200.0
    assert not list(tmp_path.glob(".*tmp"))


def test_a_netcdf_write_that_fails_is_an_oserror_naming_the_result(tmp_path, monkeypatch):
    """issue 21 item 4: the NetCDF library's failure (a full disk is 'NetCDF: HDF error', a
    RuntimeError: a 61-line traceback from `spoutbed run`) is an OSError naming result.nc, which the
    command line reports in one line (exit 1); the result there before is kept, no .tmp is left."""
    import pathlib
    import xarray as xr
    scene = load_scene("zhao2008-slot")
    path = results.write_result(_dataset(scene), tmp_path)
    before = path.read_bytes()

    def full(self, target, *args, **kwargs):
        pathlib.Path(target).write_bytes(b"half")
        raise RuntimeError("NetCDF: HDF error")
    monkeypatch.setattr(xr.Dataset, "to_netcdf", full)
    with pytest.raises(OSError) as failed:
        results.write_result(_dataset(scene), tmp_path)
    assert failed.value.filename == str(path) and "NetCDF: HDF error" in failed.value.strerror
    assert path.read_bytes() == before and not list(tmp_path.glob(".*tmp"))


def test_schema_refuses_missing_or_wrong_variables():
    scene = load_scene("zhao2008-slot")
    ds = _dataset(scene)
    with pytest.raises(ValueError, match="lacks variable 'pressure'"):
        results.check_result(ds.drop_vars("pressure"))
    ds["pressure"].attrs["units"] = "bar"
    with pytest.raises(ValueError, match="units"):
        results.check_result(ds)
    with pytest.raises(ValueError, match="not a variable"):
        results.make_result(scene, "tfm", [0.0], [0.0], [0.0], {"nonsense": [1.0]}, {}, "")


def test_cost_record(tmp_path):
    """run.json holds the cost keys the issue names, with derived rates computed by hand here."""
    with CostMeter() as cost:
        sum(i * i for i in range(200000))
    cost.steps, cost.cells, cost.simulated_s = 100, 50, 0.01
    rec = cost.record(model="tfm")
    for k in ("wall_s", "cpu_s", "peak_rss_mb", "steps", "cells", "particles", "simulated_s"):
        assert k in rec
    assert rec["wall_s"] > 0 and rec["peak_rss_mb"] > 10
    assert rec["wall_s_per_simulated_s"] == pytest.approx(rec["wall_s"] / 0.01)
    assert rec["cell_steps_per_s"] == pytest.approx(5000 / rec["wall_s"])
    path = results.write_cost(rec, tmp_path)
    assert json.loads(path.read_text())["model"] == "tfm"
