"""The standard error of a time average, from the run's own batches (non-overlapping batch means).

The averaging window is cut into batches of ``outputs.batch_interval`` of simulated time (the last
one may be shorter); each batch has its own average of every field. When the batches are longer
than the flow's correlation time their means are nearly independent, and the variance of the
window's mean follows from their scatter (the method of batch means: Conway 1963; Fishman 1978;
Flyvbjerg & Petersen 1989 for the blocking check):

    mean  = sum_k w_k m_k / W,      W = sum_k w_k
    SE^2  = B / (B - 1) * sum_k w_k^2 (m_k - mean)^2 / W^2                       (1)

(w_k the batch durations, B the batch count; with equal batches (1) is s_m^2 / B). A quantity
derived from the fields (a spout velocity, a fountain height, an NRMSE against data) gets its error
by the delete-one-batch jackknife (Quenouille 1956, Tukey 1958; for time series Kuensch 1989):
with theta_(k) the quantity of the mean of all batches but k,

    SE^2  = (B - 1) / B * sum_k (theta_(k) - theta_(.))^2,  theta_(.) = mean_k theta_(k)     (2)

which for a linear quantity of equal batches is (1) again. With fewer than MIN_BATCHES batches no
error is given (NaN): two or three batches say nothing about the scatter. ``lag1`` is the
correlation of consecutive batch means, the check that they are independent (near 0 when the
batches are long enough; results and reports print it).
"""
from __future__ import annotations

import numpy as np

MIN_BATCHES = 4
"""Fewest batches that give a standard error."""

MAX_BATCHES = 20
"""Batches a result keeps: more are merged, consecutive ones in equal groups (merge_batches)."""


def weighted_mean(values, weights):
    """sum_k w_k m_k / sum_k w_k over the first axis (NaN where every batch is NaN)."""
    values, w = np.asarray(values, float), _weights(weights, values)
    held = np.isfinite(values)
    ww = np.where(held, w, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return (np.where(held, values, 0.0) * ww).sum(axis=0) / ww.sum(axis=0)


def _weights(weights, values):
    w = np.asarray(weights, float)
    return w.reshape((-1,) + (1,) * (np.ndim(values) - 1))


def standard_error(values, weights):
    """Eq. (1) over the first axis of ``values`` (batch means, any trailing shape); NaN with fewer
    than MIN_BATCHES finite batches."""
    values, w = np.asarray(values, float), _weights(weights, values)
    held = np.isfinite(values)
    ww = np.where(held, w, 0.0)
    count = held.sum(axis=0)
    total = ww.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = (np.where(held, values, 0.0) * ww).sum(axis=0) / total
        dev = np.where(held, values - mean, 0.0)
        var = count / (count - 1.0) * (ww ** 2 * dev ** 2).sum(axis=0) / total ** 2
    return np.where(count >= MIN_BATCHES, np.sqrt(var), np.nan)


def jackknife(statistic, values, weights):
    """(theta of the full mean, Eq. (2) standard error): ``statistic`` maps a mean of the batches
    (values[k] of shape S, the batch axis first) to a float; NaN error with fewer than MIN_BATCHES."""
    values, w = np.asarray(values, float), np.asarray(weights, float)
    full = statistic(weighted_mean(values, w))
    b = values.shape[0]
    if b < MIN_BATCHES:
        return full, float("nan")
    thetas = np.array([statistic(weighted_mean(np.delete(values, k, axis=0), np.delete(w, k))) for k in range(b)])
    thetas = thetas[np.isfinite(thetas)]
    if thetas.size < MIN_BATCHES:
        return full, float("nan")
    n = thetas.size
    return full, float(np.sqrt((n - 1) / n * np.sum((thetas - thetas.mean()) ** 2)))


def merge_batches(values, weights, most=MAX_BATCHES):
    """At most ``most`` batches: consecutive batches merged in groups of g = ceil(B / most) (the
    last group holds the rest), each group's mean weighted by its batches' durations."""
    values, w = np.asarray(values, float), np.asarray(weights, float)
    if values.shape[0] <= most:
        return values, w
    groups = batch_groups(values.shape[0], most)
    return (np.stack([weighted_mean(values[s], w[s]) for s in groups]),
            np.array([w[s].sum() for s in groups]))


def batch_groups(b, most=MAX_BATCHES):
    """The slices of ``b`` batches that merge_batches merges (one per batch when b <= most)."""
    g = max(1, -(-b // most))
    return [slice(i, min(i + g, b)) for i in range(0, b, g)]


def lag1(values):
    """Correlation of consecutive batch means of a scalar series (NaN with fewer than MIN_BATCHES)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size < MIN_BATCHES:
        return float("nan")
    d = v - v.mean()
    den = float(np.sum(d * d))
    return float(np.sum(d[1:] * d[:-1]) / den) if den > 0 else 0.0
