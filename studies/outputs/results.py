"""The results schema of one run: an xarray Dataset written as ``DIR/result.nc``.

Both engines write the same schema onto the same averaging grid, so studies compare TFM and
CFD-DEM directly. Coordinates: ``time`` (s) for time series, ``x`` (m, horizontal position from
the axis; the radius r in axisymmetric runs) and ``z`` (m, height above the inlet plane) for
fields time-averaged over the scene's window (3D runs are averaged over the depth). Every
variable carries ``units`` and ``long_name``; the Dataset carries the resolved scene (TOML),
the model, the code version and the averaging window. Written as NetCDF4, compressed, with the
CF-1.10 metadata of studies.outputs.cf_conventions. See docs/results.md.
"""
import datetime
import pathlib

import numpy as np
import xarray as xr

from . import atomic
from .cf_conventions import with_cf
from .version import code_version

SCHEMA_VERSION = "1"
SERIES, FIELD = ("time",), ("z", "x")

COORDS = {
    "time": ("s", "simulated time"),
    "x": ("m", "horizontal position from the bed axis (radius r in axisymmetric runs)"),
    "z": ("m", "height above the inlet plane"),
}

# name: (dims, units, long_name, required)
VARIABLES = {
    "pressure_drop": (SERIES, "Pa", "pressure drop between inlet and outlet", True),
    "bed_height": (SERIES, "m", "height of the dense bed (solids fraction above half the packed value)", True),
    "particle_kinetic_energy": (SERIES, "J", "translational kinetic energy of the solids", True),
    "solids_fraction": (FIELD, "1", "time-averaged solids volume fraction alpha_s", True),
    "solids_velocity_x": (FIELD, "m/s", "time-averaged horizontal solids velocity", True),
    "solids_velocity_z": (FIELD, "m/s", "time-averaged vertical solids velocity", True),
    "gas_velocity_x": (FIELD, "m/s", "time-averaged horizontal gas velocity", True),
    "gas_velocity_z": (FIELD, "m/s", "time-averaged vertical gas velocity", True),
    "pressure": (FIELD, "Pa", "time-averaged gauge pressure of the gas", True),
    "granular_temperature": (FIELD, "m2/s2", "time-averaged granular temperature Theta", False),
    "solids_viscosity_kinetic": (FIELD, "Pa s", "time-averaged kinetic-collisional solids shear viscosity mu_s "
                                 "(TFM)", False),
    "solids_viscosity_artificial": (FIELD, "Pa s", "time-averaged isotropic artificial viscosity of the solids "
                                    "momentum (TFM numerics, not physics)", False),
    "gas_viscosity_artificial": (FIELD, "Pa s", "time-averaged isotropic artificial viscosity of the gas "
                                 "momentum (TFM numerics, not physics)", False),
    "gas_viscosity_turbulent": (FIELD, "Pa s", "time-averaged eddy viscosity mu_t (realizable rho_g C_mu k^2/eps) of the "
                                "gas's k-epsilon model (both models, effect turbulence-k-epsilon)", False),
    "front_back_wall_shear_z": (FIELD, "Pa", "time-averaged vertical shear stress of each front or back wall of a "
                                "pseudo-2D slot on the solids (positive upward; CFD-DEM: the contact forces of "
                                "the beads touching them; TFM: the Johnson-Jackson depth-averaged closure)", False),
    "front_back_wall_normal_stress": (FIELD, "Pa", "time-averaged normal stress of the solids on each front or back "
                                      "wall of a pseudo-2D slot (CFD-DEM: the beads' contact forces)", False),
}

BATCH_FIELDS = ("solids_fraction", "solids_velocity_x", "solids_velocity_z", "granular_temperature",
                "gas_velocity_x", "gas_velocity_z", "pressure")
"""Fields whose batch means a result keeps (``NAME_batches``, dims batch, z, x; float32), for the
jackknife errors of the profiles and figures derived from them (studies.outputs.uncertainty)."""

for _name, (_dims, _units, _long, _) in list(VARIABLES.items()):
    if _dims == FIELD:
        VARIABLES[_name + "_standard_error"] = (FIELD, _units, "standard error of the " + _long + " (batch means)", False)
        if _name in BATCH_FIELDS:
            VARIABLES[_name + "_batches"] = (("batch",) + FIELD, _units, "batch means of the " + _long, False)
VARIABLES["batch_duration"] = (("batch",), "s", "averaged time in each batch", False)
VARIABLES["batch_end"] = (("batch",), "s", "simulated time at the end of each batch", False)
VARIABLES["pressure_drop_batches"] = (("batch",), "Pa", "batch means of the pressure drop", False)

MODELS = ("tfm", "dem", "openfoam-tfm")
"""Models a result may come from: the project's two, and the OpenFOAM v1912 twoPhaseEulerFoam peer of
`spoutbed bench tfm` (benchmarks/openfoam/results.py)."""


def averaging_grid(scene):
    """Cell centres (x, z) of the grid shared by both models, spacing outputs.grid_spacing."""
    g, h = scene.geometry, scene.outputs.grid_spacing
    half = 0.5 * (g.width if g.family == "slot" else g.column_diameter)
    lo = 0.0 if g.kind == "axisymmetric" else -half
    nx = max(1, int(round((half - lo) / h)))
    nz = max(1, int(round((g.height + g.inlet_length) / h)))
    x = lo + (np.arange(nx) + 0.5) * (half - lo) / nx
    z = -g.inlet_length + (np.arange(nz) + 0.5) * (g.height + g.inlet_length) / nz
    return x, z


def make_result(scene, model: str, time, x, z, series: dict, fields: dict, scene_toml: str, attrs=None):
    """Assemble a result Dataset; `series` and `fields` map schema names to arrays."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    data = {}
    for name, values in {**series, **fields}.items():
        if name not in VARIABLES:
            raise ValueError(f"{name}: not a variable of the results schema")
        dims, units, long_name, _ = VARIABLES[name]
        data[name] = xr.Variable(dims, np.asarray(values, dtype=float), {"units": units, "long_name": long_name})
    coords = {}
    for name, values in (("time", time), ("x", x), ("z", z)):
        units, long_name = COORDS[name]
        coords[name] = xr.Variable((name,), np.asarray(values, dtype=float), {"units": units, "long_name": long_name})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({
        "schema_version": SCHEMA_VERSION,
        "scene_name": scene.name,
        "scene": scene_toml,
        "model": model,
        "geometry_family": scene.geometry.family,
        "geometry_kind": scene.geometry.kind,
        "averaging_window_s": np.array([scene.numerics.average_start, scene.average_end]),
        "code_version": code_version(),
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        **(attrs or {}),
    })
    check_result(ds)
    return ds


def with_uncertainty(ds, fields, durations, ends, interval):
    """``ds`` with the standard error of every averaged field (NAME_standard_error, Eq. (1) of
    studies.outputs.uncertainty over the batches), the batch means of BATCH_FIELDS and of the pressure drop
    (at most uncertainty.MAX_BATCHES, merged), their durations and ends, and the attributes
    ``batch_interval_s``, ``batches`` and ``batch_lag1_pressure_drop`` (the correlation of
    consecutive batch means of the pressure drop: near 0 when the batches outlast the flow's memory)."""
    from . import uncertainty as u
    ds = ds.copy()
    t = ds["time"].values
    dt = np.diff(np.r_[0.0, t])
    starts = np.r_[ends[0] - durations[0], ends[:-1]] if len(ends) else np.zeros(0)
    dp = np.array([np.sum(ds["pressure_drop"].values[m] * dt[m]) / np.sum(dt[m]) if np.any(m) else np.nan
                   for m in ((t > a) & (t <= b) for a, b in zip(starts, ends))])
    for name, values in fields.items():
        if name in ds and values.shape[1:] == ds[name].shape:
            dims, units, long_name, _ = VARIABLES[name + "_standard_error"]
            ds[name + "_standard_error"] = xr.Variable(dims, u.standard_error(values, durations),
                                                       {"units": units, "long_name": long_name})
    merged_w = u.merge_batches(durations, durations)[1] if len(durations) else durations
    for name in BATCH_FIELDS:
        if name in fields and name in ds and fields[name].shape[1:] == ds[name].shape:
            dims, units, long_name, _ = VARIABLES[name + "_batches"]
            values = u.merge_batches(fields[name], durations)[0]
            ds[name + "_batches"] = xr.Variable(dims, values.astype(np.float32), {"units": units, "long_name": long_name})
    merged_dp = u.merge_batches(dp, durations)[0] if len(dp) else dp
    merged_ends = np.array([ends[g][-1] for g in u.batch_groups(len(ends))]) if len(ends) else ends
    for name, values in (("batch_duration", merged_w), ("batch_end", merged_ends),
                         ("pressure_drop_batches", merged_dp)):
        dims, units, long_name, _ = VARIABLES[name]
        ds[name] = xr.Variable(dims, np.asarray(values, float), {"units": units, "long_name": long_name})
    ds = ds.assign_coords(batch=("batch", np.arange(len(merged_w)), {"long_name": "batch index", "units": "1"}))
    ds.attrs.update({"batch_interval_s": float(interval), "batches": int(len(merged_w)),
                     "batches_before_merging": int(len(durations)),
                     "batch_lag1_pressure_drop": u.lag1(dp),
                     "uncertainty": "standard errors from non-overlapping batch means of the averaging window "
                                    "(Eq. 1 of studies/outputs/uncertainty.py); NaN with fewer than "
                                    f"{u.MIN_BATCHES} batches"})
    check_result(ds)
    return ds


def check_result(ds):
    """Raise ValueError unless `ds` follows the schema (required variables, dimensions, units)."""
    for key in ("schema_version", "scene_name", "scene", "model", "code_version"):
        if key not in ds.attrs:
            raise ValueError(f"result lacks attribute {key!r}")
    for name, (dims, units, _, required) in VARIABLES.items():
        if name not in ds:
            if required:
                raise ValueError(f"result lacks variable {name!r}")
            continue
        if ds[name].dims != dims:
            raise ValueError(f"{name}: dimensions {ds[name].dims} instead of {dims}")
        if ds[name].attrs.get("units") != units:
            raise ValueError(f"{name}: units {ds[name].attrs.get('units')!r} instead of {units!r}")


def write_result(ds, out_dir):
    """Write ``out_dir/result.nc`` atomically (NetCDF, readable by xarray, ParaView, ncdump)."""
    check_result(ds)
    path = pathlib.Path(out_dir) / "result.nc"
    with atomic.atomic_path(path) as tmp:
        write_netcdf(with_cf(ds), tmp)
    return path


COMPRESSION = {"zlib": True, "complevel": 4}
"""NetCDF4 compression of every data variable (deflate, level 4)."""


def write_netcdf(ds, path):
    """``ds`` as NetCDF4 (HDF5), every numeric data variable compressed (COMPRESSION; HDF5 does not
    filter variable-length strings). The library's own failures (a full disk is 'NetCDF: HDF error',
    a RuntimeError) are raised as an OSError naming ``path``: one line, exit 1, from the command line."""
    try:
        ds.to_netcdf(path, engine="netcdf4", format="NETCDF4",
                     encoding={name: dict(COMPRESSION) for name, v in ds.data_vars.items() if v.dtype.kind in "fiub"})
    except RuntimeError as exc:
        import errno
        raise OSError(errno.EIO, f"the NetCDF library could not write the file ({exc}; a full disk?)", str(path)) from exc


def read_result(path):
    ds = xr.load_dataset(path, engine="netcdf4")       # reads the NetCDF3 of older results too
    check_result(ds)
    return ds


def write_cost(record: dict, out_dir):
    """Write ``out_dir/run.json`` (see cost.Cost.record) atomically."""
    path = pathlib.Path(out_dir) / "run.json"
    atomic.write_json(path, record)
    return path
