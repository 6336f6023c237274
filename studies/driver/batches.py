"""The averaging window cut into batches (outputs.batch_interval) for the standard errors of
studies.outputs.uncertainty: the driver closes a batch each time simulated time passes average_start + k
batch_interval; the batch's fields are the adapter's fields of the running sums' increase over the
batch (Adapter.sums, Adapter.fields_of), so each batch is averaged as the whole window is (plain or
phase-weighted alike). The batches are checkpointed with the run; beyond KEEP_BATCHES consecutive
pairs are merged (weighted by their durations), which keeps a long run's checkpoint bounded and
leaves every mean unchanged.
"""
from __future__ import annotations

import math

import numpy as np

from ..outputs.uncertainty import MAX_BATCHES, weighted_mean

KEEP_BATCHES = 4 * MAX_BATCHES


def _subtract(a, b):
    """a - b by name (a name b lacks, e.g. sums that began after b was taken, counts from 0)."""
    return {k: np.asarray(a[k]) - np.asarray(b.get(k, 0.0)) for k in a}


class Batches:
    """Closed batches (fields by name, durations, end times) and the sums where the open one began."""

    def __init__(self, start, interval, saved):
        self.start, self.interval = start, interval
        self.fields = {k[len("batch.fields."):]: list(v) for k, v in saved.items() if k.startswith("batch.fields.")}
        self.durations = [float(v) for v in np.atleast_1d(saved.get("batch.durations", []))]
        self.ends = [float(v) for v in np.atleast_1d(saved.get("batch.ends", []))]
        self.began = {k[len("batch.began."):]: v for k, v in saved.items() if k.startswith("batch.began.")} or None
        self.began_averaged = float(saved.get("batch.began_averaged", 0.0))

    def next_end(self, t, tol):
        """The end of the batch holding time t."""
        return self.start + (math.floor((t - self.start) / self.interval + tol) + 1) * self.interval

    def open(self, adapter):
        """Remember the sums where the first batch begins (a run's first step in the window)."""
        if self.began is None:
            self.began, self.began_averaged = adapter.sums(), 0.0

    def _current(self, adapter, averaged):
        now = adapter.sums()
        return now, adapter.fields_of(_subtract(now, self.began)), averaged - self.began_averaged

    def close(self, adapter, averaged, t):
        """Close the open batch at time t (``averaged``: the window's time so far)."""
        now, fields, duration = self._current(adapter, averaged)
        if duration > 0 and fields:
            self._append(fields, duration, t)
        self.began, self.began_averaged = now, averaged
        if len(self.durations) > KEEP_BATCHES:
            self._merge_pairs()

    def _append(self, fields, duration, t):
        for k, v in fields.items():
            self.fields.setdefault(k, []).append(np.asarray(v, float))
        self.durations.append(duration)
        self.ends.append(t)

    def _merge_pairs(self):
        n = len(self.durations) // 2 * 2
        w = np.asarray(self.durations[:n])
        for k, v in self.fields.items():
            stacked = np.asarray(v[:n])
            merged = [weighted_mean(stacked[i:i + 2], w[i:i + 2]) for i in range(0, n, 2)]
            self.fields[k] = merged + v[n:]
        self.durations = [float(w[i] + w[i + 1]) for i in range(0, n, 2)] + self.durations[n:]
        self.ends = self.ends[1:n:2] + self.ends[n:]

    def final(self, adapter, averaged, t):
        """(fields {name: (B, ...)}, durations, ends) of the closed batches and the open one, left open."""
        fields = {k: list(v) for k, v in self.fields.items()}
        durations, ends = list(self.durations), list(self.ends)
        if self.began is not None:
            _, current, duration = self._current(adapter, averaged)
            if duration > 0 and current:
                for k, v in current.items():
                    fields.setdefault(k, []).append(np.asarray(v, float))
                durations.append(duration)
                ends.append(t)
        return {k: np.asarray(v) for k, v in fields.items()}, np.asarray(durations), np.asarray(ends)

    def state(self):
        out = {"batch.fields." + k: np.asarray(v) for k, v in self.fields.items()}
        out["batch.durations"] = np.asarray(self.durations, float)
        out["batch.ends"] = np.asarray(self.ends, float)
        if self.began is not None:
            out.update({"batch.began." + k: np.asarray(v) for k, v in self.began.items()})
            out["batch.began_averaged"] = np.float64(self.began_averaged)
        return out
