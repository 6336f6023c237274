"""The standard error of anything derived from a run's averaged fields, by the delete-one-batch
jackknife over the batch means the result keeps (studies.outputs.results.with_uncertainty,
studies.outputs.uncertainty Eq. 2):

    value, se = derived_with_error(ds, statistic)

``statistic(ds)`` returns a dict of floats (a fountain height, a maximum velocity, the NRMSE of a
profile against data...); it is evaluated on the run's own fields (the value) and on B views of the
result in which every batch-kept field is the duration-weighted mean of all batches but one (the
jackknife replicates); se[key] = sqrt((B-1)/B sum_k (theta_(k) - theta_(.))^2). A result without
batches, or with fewer than uncertainty.MIN_BATCHES, gives NaN errors.
"""
from __future__ import annotations

import math

import numpy as np

from ..outputs.results import BATCH_FIELDS
from ..outputs.uncertainty import MIN_BATCHES, weighted_mean


def batch_count(ds) -> int:
    return int(ds.sizes.get("batch", 0)) if "batch_duration" in ds else 0


def replicates(ds):
    """The B delete-one-batch views of ``ds`` ([] with fewer than MIN_BATCHES batches)."""
    b = batch_count(ds)
    if b < MIN_BATCHES:
        return []
    w = ds["batch_duration"].values
    kept = [n for n in BATCH_FIELDS if n + "_batches" in ds]
    views = []
    for k in range(b):
        view = ds.copy()
        others = np.delete(np.arange(b), k)
        for name in kept:
            values = ds[name + "_batches"].values.astype(float)[others]
            view[name] = (ds[name].dims, weighted_mean(values, w[others]), ds[name].attrs)
        views.append(view)
    return views


def derived_with_error(ds, statistic):
    """(statistic(ds), {key: jackknife standard error}); NaN errors without enough batches."""
    value = statistic(ds)
    views = replicates(ds)
    if not views:
        return value, {k: math.nan for k in value}
    thetas = [statistic(v) for v in views]
    errors = {}
    for key in value:
        t = np.array([th.get(key, math.nan) for th in thetas], float)
        t = t[np.isfinite(t)]
        n = t.size
        errors[key] = float(np.sqrt((n - 1) / n * np.sum((t - t.mean()) ** 2))) if n >= MIN_BATCHES else math.nan
    return value, errors
