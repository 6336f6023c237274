"""Seed 003's PIV-style analysis of block-like movement, applied to particle snapshots.

Seed 003 (Vila et al., section 4) processes PIV vector fields of a pseudo-2D bed, dry and wet:
1. vectors of the particle velocity on interrogation windows (multi-pass 128 px and 32 px windows
   with 50 % and 70 % overlap), windows outside the bed filtered out;
2. histograms of the vector magnitude |U| and of |U_x| in 100 bins, normalised by the number of
   values and drawn on a logarithmic count axis (their Fig. 5); dry and wet share one bin width
   (1.4 px/s for |U|), so the wet bed fills fewer bins;
3. the number of vectors per bin in each frame, and its sample autocorrelation over 50 frames (Fig. 6);
4. the intersections of that per-frame count with its mean: the relative number of intersections
   and the mean number of frames between them (Fig. 7, Table 1; dry first bin 0.18 / 5.52 frames,
   wet 0.035 / 26.14). Few intersections, long gaps: blocks of particles moving together.

Here step 1 bins particle snapshots (DEM frames, positions and velocities projected on the x-z
plane the camera sees) into square windows of side `window` (m) with fractional `overlap`; a
window's vector is the mean velocity of the particles whose centres lie in it, and empty windows
(outside the bed, in the dilute spout) give no vector. Steps 2-4 are the seed's, unchanged.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..outputs.tables import Column

BINS = 100
MAX_LAG = 50


# ---- 1. PIV windows ------------------------------------------------------------------------------

def window_centres(lo, hi, window, overlap):
    """Centres (m) of windows of side `window` stepping window (1 - overlap) from lo to hi."""
    if not 0.0 <= overlap < 1.0:
        raise ValueError("overlap must lie in [0, 1)")
    step = window * (1.0 - overlap)
    n = int(math.floor((hi - lo - window) / step + 1e-9)) + 1
    return lo + 0.5 * window + step * np.arange(max(n, 0))


def _span(coord, first, window, step, n):
    """Index range [lo, hi] of the windows c_j = first + j step that hold coordinate `coord`
    (c_j - w/2 <= coord < c_j + w/2), clipped to [0, n - 1]; lo > hi when there is none."""
    lo = np.ceil((coord - first - 0.5 * window) / step - 1e-12).astype(int)
    hi = np.ceil((coord - first + 0.5 * window) / step - 1e-12).astype(int) - 1
    return np.clip(lo, 0, n), np.clip(hi, -1, n - 1)


def piv_vectors(positions, velocities, xc, zc, window):
    """Window vectors (n_t, n_z, n_x, 2) of mean particle velocity (u_x, u_z) in m/s, NaN in empty
    windows. positions and velocities are (n_t, n_p, d): x first, z last (the camera's plane).
    Each particle adds to every window holding it, through a 2D difference array (exact for any
    overlap, O(n_p + windows) per frame)."""
    pos, vel = np.asarray(positions, float), np.asarray(velocities, float)
    nx, nz = xc.size, zc.size
    sx = xc[1] - xc[0] if nx > 1 else window
    sz = zc[1] - zc[0] if nz > 1 else window
    out = np.full((pos.shape[0], nz, nx, 2), np.nan)
    for t in range(pos.shape[0]):
        x0, x1 = _span(pos[t, :, 0], xc[0], window, sx, nx)
        z0, z1 = _span(pos[t, :, -1], zc[0], window, sz, nz)
        ok = (x0 <= x1) & (z0 <= z1)
        sums = []
        for w in (np.ones(ok.sum()), vel[t, ok, 0], vel[t, ok, -1]):
            d = np.zeros((nz + 1, nx + 1))
            np.add.at(d, (z0[ok], x0[ok]), w)
            np.add.at(d, (z0[ok], x1[ok] + 1), -w)
            np.add.at(d, (z1[ok] + 1, x0[ok]), -w)
            np.add.at(d, (z1[ok] + 1, x1[ok] + 1), w)
            sums.append(d.cumsum(0).cumsum(1)[:nz, :nx])
        n = np.rint(sums[0])
        with np.errstate(invalid="ignore", divide="ignore"):
            out[t, ..., 0] = np.where(n > 0, sums[1] / n, np.nan)
            out[t, ..., 1] = np.where(n > 0, sums[2] / n, np.nan)
    return out


def magnitudes(vectors):
    """(|U|, |U_x|) per frame and window (m/s), NaN where a window holds no vector."""
    return np.hypot(vectors[..., 0], vectors[..., 1]), np.abs(vectors[..., 0])


# ---- 2. histograms -------------------------------------------------------------------------------

def common_edges(*values, bins=BINS):
    """`bins` equal bins over [0, max] of all the given arrays: one bin width for dry and wet (seed 003)."""
    top = max(float(np.nanmax(v)) for v in values)
    return np.linspace(0.0, top if top > 0 else 1.0, bins + 1)


def histogram(values, edges):
    """Fraction of all valid values in each bin (-), sum 1 (seed 003 Fig. 5: standardised by the
    number of obtained values; drawn with a logarithmic axis)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    counts, _ = np.histogram(v, bins=edges)
    return counts / max(v.size, 1)


def counts_per_frame(values, edges):
    """(n_t, n_bins) number of vectors of each frame in each bin."""
    v = np.asarray(values, float).reshape(len(values), -1)
    return np.array([np.histogram(f[np.isfinite(f)], bins=edges)[0] for f in v])


# ---- 3. autocorrelation --------------------------------------------------------------------------

def autocorrelation(series, max_lag=MAX_LAG):
    """Sample autocorrelation r_k = sum_{t<N-k} (c_t - m)(c_{t+k} - m) / sum_t (c_t - m)^2, k = 0 ...
    max_lag, m the mean (Box and Jenkins); seed 003 Fig. 6 uses 50 frames. Zeros for a constant series."""
    c = np.asarray(series, float) - np.mean(series)
    den = float(np.dot(c, c))
    lags = range(min(max_lag, c.size - 1) + 1)
    return np.array([np.dot(c[: c.size - k], c[k:]) / den if den > 0 else (1.0 if k == 0 else 0.0) for k in lags])


# ---- 4. intersections with the mean --------------------------------------------------------------

@dataclass(frozen=True)
class Intersections:
    count: int             # intersections of c_t with its mean
    relative: float        # count / number of frames (-)
    mean_gap: float        # mean number of frames between successive intersections (frames)


def mean_intersections(series) -> Intersections:
    """Intersections of the per-frame count c_t with its mean m (seed 003 section 4, Table 1): a sign
    change of c_t - m between successive frames (frames equal to the mean are skipped, so touching
    is not crossing), located at the frame after the change. relative = count / N frames;
    mean_gap = mean difference of successive intersection frames (NaN below two)."""
    c = np.asarray(series, float)
    d = c - c.mean()
    idx = np.nonzero(d != 0)[0]
    sign = np.sign(d[idx])
    where = idx[1:][sign[1:] != sign[:-1]]
    gap = float(np.mean(np.diff(where))) if where.size > 1 else math.nan
    return Intersections(int(where.size), where.size / c.size if c.size else math.nan, gap)


def middle_bin(counts) -> int:
    """Index of the middle of the occupied velocity range: half the highest occupied bin (0-based
    index 49 = bin number 50 when all 100 bins are occupied; seed 003 Fig. 7 has bin 50 dry, 12 wet)."""
    occupied = np.nonzero(np.asarray(counts).sum(axis=0) > 0)[0]
    return max(int((occupied[-1] + 1) // 2) - 1, 0) if occupied.size else 0


TABLE1 = [Column("function", "function"), Column("bin", "bin number", "-", "d"),
          Column("relative", "relative number of intersections", "-", ".3g"),
          Column("mean_gap", "frames between intersections (mean)", "frames", ".3g")]


def block_table(cases: dict):
    """Rows of seed 003 Table 1 for `cases` {label: counts per frame (n_t, n_bins)}: the first bin and
    the middle bin of each case (bin numbers 1-based as in the seed)."""
    rows = []
    for label, counts in cases.items():
        for which, b in (("first", 0), ("middle", middle_bin(counts))):
            x = mean_intersections(counts[:, b])
            rows.append({"function": f"Vectors in {which} bin ({label})", "bin": b + 1,
                         "relative": x.relative, "mean_gap": x.mean_gap})
    return rows


@dataclass
class PivAnalysis:
    """Everything seed 003 derives from one run's vectors, on the bin `edges` (m/s)."""
    edges: np.ndarray
    histogram_speed: np.ndarray      # fraction per bin of |U|
    histogram_ux: np.ndarray         # fraction per bin of |U_x| (on its own edges, edges_ux)
    edges_ux: np.ndarray
    counts: np.ndarray               # (n_t, n_bins) vectors of |U| per bin per frame
    autocorrelation_first: np.ndarray
    autocorrelation_middle: np.ndarray


def analyse(vectors, edges=None, edges_ux=None) -> PivAnalysis:
    """Steps 2-4 on window vectors (piv_vectors); pass the edges of another run to share bins."""
    u, ux = magnitudes(vectors)
    edges = common_edges(u) if edges is None else edges
    edges_ux = common_edges(ux) if edges_ux is None else edges_ux
    counts = counts_per_frame(u, edges)
    return PivAnalysis(edges, histogram(u, edges), histogram(ux, edges_ux), edges_ux, counts,
                       autocorrelation(counts[:, 0]), autocorrelation(counts[:, middle_bin(counts)]))


def figure(analyses: dict):
    """Seed 003 Figs. 5 and 6 for {label: PivAnalysis}: (a) |U| and (b) |U_x| histograms on a log
    axis, autocorrelation of the vector count of (c) the first and (d) the middle bin over 50 frames."""
    from ..report.figures import Panel, Series, panels
    hist_u = Panel("|U| histogram", "|U| [m/s]", "fraction of vectors [-]", logy=True)
    hist_x = Panel("|U_x| histogram", "|U_x| [m/s]", "fraction of vectors [-]", logy=True)
    acf_1 = Panel("autocorrelation, first bin", "lag [frames]", "r_k [-]", zero_line=True)
    acf_m = Panel("autocorrelation, middle bin", "lag [frames]", "r_k [-]", zero_line=True)
    for k, (label, a) in enumerate(analyses.items()):
        hist_u.bars.append(Series(label, a.edges, np.where(a.histogram_speed > 0, a.histogram_speed, np.nan), k))
        hist_x.bars.append(Series(label, a.edges_ux, np.where(a.histogram_ux > 0, a.histogram_ux, np.nan), k))
        acf_1.lines.append(Series(label, np.arange(a.autocorrelation_first.size), a.autocorrelation_first, k))
        acf_m.lines.append(Series(label, np.arange(a.autocorrelation_middle.size), a.autocorrelation_middle, k))
    return panels([hist_u, hist_x, acf_1, acf_m])
