"""result.nc is NetCDF4, compressed, and follows CF-1.10 as cf-xarray reads it: axes T, X, Z found
from the metadata, cell bounds of the averaging grid (centre +- h/2, h = outputs.grid_spacing),
cell_methods on every time-averaged field and its standard error named as ancillary variable."""
import cf_xarray  # noqa: F401  (registers the .cf accessor)
import netCDF4
import numpy as np
import xarray as xr

from studies.outputs import results
from synthetic_bed import synthetic_result


def test_result_file_is_cf_netcdf4(tmp_path):
    ds = synthetic_result()
    x, z = ds["x"].values, ds["z"].values
    fields = {k: np.stack([ds[k].values * (1 + 0.01 * j) for j in range(5)]) for k in results.BATCH_FIELDS if k in ds}
    ds = results.with_uncertainty(ds, fields, np.full(5, 0.1), 0.1 * np.arange(1, 6), 0.1)
    path = results.write_result(ds, tmp_path)
    with netCDF4.Dataset(path) as nc:
        assert nc.data_model == "NETCDF4" and nc.Conventions == "CF-1.10"
        assert nc["solids_fraction"].filters()["zlib"] and nc["solids_fraction_batches"].dtype == np.float32
    cf = xr.open_dataset(path)
    assert cf.cf.axes == {"T": ["time"], "X": ["x"], "Z": ["z"]}
    assert cf.cf.bounds["x"] == ["x_bounds"] and cf.cf.bounds["z"] == ["z_bounds"]
    h = 0.004                                              # zhao2008-slot's outputs.grid_spacing
    np.testing.assert_allclose(cf["x_bounds"].values, np.c_[x - h / 2, x + h / 2], rtol=0, atol=1e-12)
    np.testing.assert_allclose(cf["z_bounds"].values, np.c_[z - h / 2, z + h / 2], rtol=0, atol=1e-12)
    for name in ("solids_fraction", "solids_velocity_z", "pressure"):
        assert cf[name].attrs["cell_methods"].startswith("time: mean")
        assert cf[name].attrs["ancillary_variables"] == name + "_standard_error"
    assert cf["z"].attrs["positive"] == "up"
    # and the schema reads it back unchanged
    back = results.read_result(path)
    np.testing.assert_array_equal(back["solids_fraction"].values, ds["solids_fraction"].values)
