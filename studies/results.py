"""The results schema of one run: an xarray Dataset written as ``DIR/result.nc``.

Both engines write the same schema onto the same averaging grid, so studies compare TFM and
CFD-DEM directly. Coordinates: ``time`` (s) for time series, ``x`` (m, horizontal position from
the axis; the radius r in axisymmetric runs) and ``z`` (m, height above the inlet plane) for
fields time-averaged over the scene's window (3D runs are averaged over the depth). Every
variable carries ``units`` and ``long_name``; the Dataset carries the resolved scene (TOML),
the model, the code version and the averaging window. See docs/results.md.
"""
import datetime
import pathlib

import numpy as np
import xarray as xr

from . import atomic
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
}

MODELS = ("tfm", "dem")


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
        ds.to_netcdf(tmp, engine="scipy")
    return path


def read_result(path):
    ds = xr.load_dataset(path, engine="scipy")
    check_result(ds)
    return ds


def write_cost(record: dict, out_dir):
    """Write ``out_dir/run.json`` (see cost.Cost.record) atomically."""
    path = pathlib.Path(out_dir) / "run.json"
    atomic.write_json(path, record)
    return path
