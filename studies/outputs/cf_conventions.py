"""The CF-1.10 metadata of a result (Eaton et al., NetCDF Climate and Forecast Metadata Conventions
1.10, 2022), added when it is written, so that CF tools (cf-xarray, cfchecks, ParaView's NetCDF
reader, Panoply) find the axes, the cell bounds and what each field is:

- global ``Conventions = "CF-1.10"``, ``title``, ``source`` (the code version), ``history``;
- coordinates: ``time`` (standard_name time, axis T), ``x`` (axis X), ``z`` (axis Z, positive up),
  with ``x_bounds``/``z_bounds``: each averaging-grid cell spans its centre +- h/2;
- time-averaged fields: ``cell_methods = "time: mean (comment: ...)"`` naming the averaging window,
  and ``ancillary_variables`` naming their standard error; batch means say they are means within a
  batch.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

CONVENTIONS = "CF-1.10"
FIELD = ("z", "x")


def _bounds(centres):
    """(n, 2) cell bounds of cell-centred coordinates: midpoints between centres, the ends mirrored."""
    c = np.asarray(centres, float)
    if c.size == 1:
        return np.array([[c[0] - 0.5, c[0] + 0.5]])
    edges = np.r_[c[0] - 0.5 * (c[1] - c[0]), 0.5 * (c[1:] + c[:-1]), c[-1] + 0.5 * (c[-1] - c[-2])]
    return np.stack([edges[:-1], edges[1:]], axis=1)


def with_cf(ds):
    """A copy of result ``ds`` carrying the CF-1.10 metadata of the module docstring."""
    ds = ds.copy()
    start, end = (float(v) for v in np.atleast_1d(ds.attrs.get("averaging_window_s", [np.nan, np.nan]))[:2])
    ds.attrs.update({"Conventions": CONVENTIONS,
                     "title": f"spoutbed {ds.attrs.get('model', '')} run of {ds.attrs.get('scene_name', '')}",
                     "source": f"spoutbed {ds.attrs.get('code_version', '')}",
                     "history": f"{ds.attrs.get('created', '')} written by spoutbed"})
    ds["time"].attrs.update(standard_name="time", axis="T")
    ds["x"].attrs.update(axis="X", bounds="x_bounds")
    ds["z"].attrs.update(axis="Z", positive="up", bounds="z_bounds")
    for name in ("x", "z"):
        ds[name + "_bounds"] = xr.Variable((name, "nv"), _bounds(ds[name].values), {"units": "m"})
    window = f"over the averaging window ({start:g}, {end:g}] s, attribute averaging_window_s"
    for name, var in ds.data_vars.items():
        if var.dims == FIELD:
            var.attrs["cell_methods"] = f"time: mean (comment: {window})"
            if name + "_standard_error" in ds:
                var.attrs["ancillary_variables"] = name + "_standard_error"
        elif var.dims == ("batch",) + FIELD:
            var.attrs["cell_methods"] = "time: mean (comment: within each batch of the averaging window)"
    return ds
