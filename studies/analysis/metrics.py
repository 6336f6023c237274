"""Errors of a model against measurements, and discretisation error against mesh refinement.

Against experiment (each a plain number; relative errors are fractions, not per cent):
- `rmse`, `nrmse`: root-mean-square error of a profile, the model interpolated onto the measured
  points; NRMSE normalised by the range of the measurements (or their mean or maximum).
- `relative_error`, `peak_error`: (model - measured) / |measured|, for the fountain height and the
  maximum spout velocity that seed 001 section 4.2 compares.
- `points_used`, `enough_points`: how many measured points lie inside the model's profile (a point
  above the bed's solids or beyond the outermost cell centre has no model value), and whether they
  are enough for an error: at least MIN_POINTS and at least MIN_FRACTION of the points given.

Against the finest mesh (three meshes, h1 < h2 < h3): the observed order p, Richardson extrapolation
and Roache's grid convergence index, in the form of the ASME procedure (Celik, Ghia, Roache, Freitas,
Coleman, Raad, "Procedure for estimation and reporting of uncertainty due to discretization in CFD
applications", J. Fluids Eng. 130 (2008) 078001, steps 1-5; GCI from P. J. Roache, J. Fluids Eng.
116 (1994) 405-413, safety factor 1.25 for three or more meshes).
"""
import math
from dataclasses import asdict, dataclass

import numpy as np

NORMALISATIONS = ("range", "mean", "max")


def model_on_points(x_model, y_model, x_points):
    """The model profile linearly interpolated onto `x_points`; NaN outside the model's range and
    where the bracketing model values are NaN."""
    xm, ym = np.asarray(x_model, float), np.asarray(y_model, float)
    ok = np.isfinite(xm)
    xm, ym = xm[ok], ym[ok]
    order = np.argsort(xm)
    xm, ym = xm[order], ym[order]
    xp = np.asarray(x_points, float)
    out = np.interp(xp, xm, ym) if xm.size else np.full(xp.shape, np.nan)
    return np.where((xp >= xm[0]) & (xp <= xm[-1]), out, np.nan) if xm.size else out


MIN_POINTS = 2
"""The fewest measured points an error is computed from: the fewest a data file may hold
(docs/data-format.md) and the fewest whose range normalises an NRMSE."""
MIN_FRACTION = 0.5
"""The smallest share of a profile's measured points that must lie inside the model's profile for
an error of that profile: fewer, and the error would speak for a part of the profile only."""


def points_used(x_model, y_model, x_exp, y_exp) -> int:
    """How many measured points the errors use: finite, inside the model's range, with a finite
    model value there (the points `rmse` and `nrmse` average over)."""
    return int(_pairs(x_model, y_model, x_exp, y_exp)[0].size)


def enough_points(used: int, given: int) -> bool:
    """True when ``used`` of ``given`` measured points may carry an error: used >= MIN_POINTS and
    used >= MIN_FRACTION given."""
    return used >= MIN_POINTS and used >= MIN_FRACTION * given


def _pairs(x_model, y_model, x_exp, y_exp):
    m = model_on_points(x_model, y_model, x_exp)
    e = np.asarray(y_exp, float)
    ok = np.isfinite(m) & np.isfinite(e)
    return m[ok], e[ok]


def rmse(x_model, y_model, x_exp, y_exp) -> float:
    """RMSE = sqrt( (1/N) sum_i (m(x_i) - e_i)^2 ) over the N measured points x_i inside the model's
    range, m(x_i) the model interpolated linearly onto x_i. Units of the profile. NaN if N = 0."""
    m, e = _pairs(x_model, y_model, x_exp, y_exp)
    return float(np.sqrt(np.mean((m - e) ** 2))) if m.size else math.nan


def nrmse(x_model, y_model, x_exp, y_exp, norm: str = "range") -> float:
    """NRMSE = RMSE / S (-), S = max_i e_i - min_i e_i ('range', the default), mean_i |e_i| ('mean')
    or max_i |e_i| ('max') over the same measured points as the RMSE."""
    if norm not in NORMALISATIONS:
        raise ValueError(f"norm must be one of {NORMALISATIONS}, got {norm!r}")
    m, e = _pairs(x_model, y_model, x_exp, y_exp)
    if not m.size:
        return math.nan
    scale = {"range": np.ptp(e), "mean": np.mean(np.abs(e)), "max": np.max(np.abs(e))}[norm]
    return float(np.sqrt(np.mean((m - e) ** 2)) / scale) if scale > 0 else math.nan


def relative_error(model: float, reference: float) -> float:
    """(model - reference) / |reference| (-); e.g. seed 001 fountain heights, TFM 150 mm against
    135 mm measured: +0.111."""
    if reference == 0 or not np.isfinite(reference) or not np.isfinite(model):
        return math.nan
    return float((model - reference) / abs(reference))


def peak_error(y_model, y_exp) -> float:
    """Relative error of the peak: (max m - max e) / |max e| (-), NaNs ignored (NaN if all are)."""
    m, e = np.asarray(y_model, float), np.asarray(y_exp, float)
    if not np.isfinite(m).any() or not np.isfinite(e).any():
        return math.nan
    return relative_error(float(np.nanmax(m)), float(np.nanmax(e)))


# ---- discretisation error ----------------------------------------------------------------------

@dataclass(frozen=True)
class GridConvergence:
    """Result of a three-mesh study; f1 is the finest-mesh value. Relative errors are fractions."""
    order: float               # observed order p (-)
    extrapolated: float        # Richardson-extrapolated value f_ext (units of f)
    approx_rel_error: float    # e_a21 = |(f1 - f2) / f1|
    extrap_rel_error: float    # e_ext21 = |(f_ext - f1) / f_ext|
    gci_fine: float            # GCI21 = Fs e_a21 / (r21^p - 1)
    gci_coarse: float          # GCI32 = Fs e_a32 / (r32^p - 1), e_a32 = |(f2 - f3) / f2|
    asymptotic_ratio: float    # GCI32 / (r21^p GCI21); about 1 in the asymptotic range
    oscillatory: bool          # (f3 - f2) / (f2 - f1) < 0

    def record(self) -> dict:
        return asdict(self)


def observed_order(f1, f2, f3, r21, r32, tol=1e-12, max_iter=200) -> float:
    """Observed order p (-) from three meshes (Celik et al. 2008, step 3), solved by fixed point:
    p = |ln|eps32/eps21| + q(p)| / ln r21,  q(p) = ln((r21^p - s) / (r32^p - s)),
    eps21 = f2 - f1, eps32 = f3 - f2, s = sign(eps32/eps21). With r21 = r32 = r it is the classic
    p = ln((f3 - f2)/(f2 - f1)) / ln r. NaN when eps21 or eps32 vanish."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return math.nan
    s = math.copysign(1.0, e32 / e21)
    ratio = math.log(abs(e32 / e21))
    p = abs(ratio) / math.log(r21)
    for _ in range(max_iter):
        num, den = r21 ** p - s, r32 ** p - s
        if num <= 0 or den <= 0:
            return math.nan
        new = abs(ratio + math.log(num / den)) / math.log(r21)
        if abs(new - p) < tol:
            return new
        p = new
    return p


def richardson(f1, f2, r21, p) -> float:
    """Richardson extrapolation f_ext = (r21^p f1 - f2) / (r21^p - 1) (Celik et al. 2008, step 4);
    f1 on the finer mesh, r21 = h2/h1 > 1."""
    rp = r21 ** p
    return (rp * f1 - f2) / (rp - 1.0)


def gci(f1, f2, f3, h1, h2, h3, safety: float = 1.25) -> GridConvergence:
    """Grid convergence index of three meshes of representative cell sizes h1 < h2 < h3 (here
    h = d_m, proportional to numerics.mesh_ratio at fixed d_p) with values f1, f2, f3:
    r21 = h2/h1, r32 = h3/h2, p from `observed_order`, f_ext from `richardson`,
    GCI21 = Fs |(f1 - f2)/f1| / (r21^p - 1)  (Roache 1994; Celik et al. 2008 step 5), Fs = 1.25.
    Roache's asymptotic-range check GCI32 / (r21^p GCI21) is about 1 when the meshes are fine enough."""
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip((h1, h2, h3), (f1, f2, f3)))
    r21, r32 = h2 / h1, h3 / h2
    if r21 <= 1 or r32 <= 1:
        raise ValueError("three distinct mesh sizes are needed")
    p = observed_order(f1, f2, f3, r21, r32)
    nan = math.nan
    if not np.isfinite(p) or p == 0:
        return GridConvergence(p, nan, abs((f1 - f2) / f1) if f1 else nan, nan, nan, nan, nan,
                               (f3 - f2) * (f2 - f1) < 0)
    f_ext = richardson(f1, f2, r21, p)
    e21 = abs((f1 - f2) / f1) if f1 else nan
    e32 = abs((f2 - f3) / f2) if f2 else nan
    g21 = safety * e21 / (r21 ** p - 1.0)
    g32 = safety * e32 / (r32 ** p - 1.0)
    return GridConvergence(order=p, extrapolated=f_ext, approx_rel_error=e21,
                           extrap_rel_error=abs((f_ext - f1) / f_ext) if f_ext else nan,
                           gci_fine=g21, gci_coarse=g32, asymptotic_ratio=g32 / (r21 ** p * g21) if g21 else nan,
                           oscillatory=(f3 - f2) * (f2 - f1) < 0)
