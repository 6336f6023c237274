"""Batch-means standard errors (studies.outputs.uncertainty) against the exact variance of the mean of an
AR(1) series, x_n = phi x_{n-1} + e_n (e_n ~ N(0, s^2)), whose autocovariance is
s^2/(1 - phi^2) phi^|k|, so that (e.g. Priestley 1981)

    Var(mean of N) = s^2/(1-phi^2)/N [ (1+phi)/(1-phi) - 2 phi (1 - phi^N) / (N (1-phi)^2) ].

Over many independent series the squared batch-means error averages to this variance (to the
Monte-Carlo error of that average, and the small bias of batches of finite length); it shrinks as
1/sqrt(N) when a series is extended; and the jackknife of a linear statistic is the batch-means
error itself."""
import numpy as np
import pytest

from studies.outputs.uncertainty import jackknife, lag1, merge_batches, standard_error, weighted_mean

PHI, SIGMA = 0.9, 1.0


def ar1(rng, n, replicas):
    x = np.empty((replicas, n))
    x[:, 0] = rng.normal(0.0, SIGMA / np.sqrt(1 - PHI ** 2), replicas)
    e = rng.normal(0.0, SIGMA, (replicas, n))
    for i in range(1, n):
        x[:, i] = PHI * x[:, i - 1] + e[:, i]
    return x


def exact_variance_of_mean(n):
    var = SIGMA ** 2 / (1 - PHI ** 2)
    return var / n * ((1 + PHI) / (1 - PHI) - 2 * PHI * (1 - PHI ** n) / (n * (1 - PHI) ** 2))


def batch_means(x, batches):
    return x.reshape(x.shape[0], batches, -1).mean(axis=2)


@pytest.mark.parametrize("batches", [20, 40])
def test_batch_error_matches_the_exact_variance_of_the_mean(batches):
    n, replicas = 20_000, 400
    x = ar1(np.random.default_rng(1), n, replicas)
    means = batch_means(x, batches)
    se2 = np.array([standard_error(m, np.ones(batches)) ** 2 for m in means])
    exact = exact_variance_of_mean(n)
    # the mean of SE^2 over replicas: Monte-Carlo error about sqrt(2/(B-1)/replicas), i.e. 3.6 %
    # at B = 20; batches of 500-1000 steps against tau_int = 19 steps bias it by 2 tau/L < 8 %
    assert np.mean(se2) == pytest.approx(exact, rel=0.12)
    # and the spread of the replicas' means is the same variance (the estimator's target)
    assert np.var(x.mean(axis=1)) == pytest.approx(exact, rel=0.2)
    # ignoring the correlation (independent samples) would be 19 times too small: the test tells
    assert np.var(x[0]) / n < exact / 10


def test_the_error_shrinks_as_the_run_is_extended():
    """Batches of a fixed duration: four times the series, about half the error."""
    x = ar1(np.random.default_rng(2), 80_000, 200)
    short = np.mean([standard_error(m, np.ones(20)) for m in batch_means(x[:, :20_000], 20)])
    long = np.mean([standard_error(m, np.ones(80)) for m in batch_means(x, 80)])
    assert long / short == pytest.approx(0.5, rel=0.1)
    assert long == pytest.approx(np.sqrt(exact_variance_of_mean(80_000)), rel=0.1)


def test_jackknife_of_a_linear_statistic_is_the_batch_error():
    m = batch_means(ar1(np.random.default_rng(3), 4000, 1), 20)[0]
    w = np.ones(20)
    value, se = jackknife(lambda mean: 3.0 * float(mean) + 1.0, m, w)
    assert value == pytest.approx(3.0 * m.mean() + 1.0)
    assert se == pytest.approx(3.0 * standard_error(m, w), rel=1e-12)


def test_weights_merging_and_refusals():
    rng = np.random.default_rng(4)
    fields = rng.normal(size=(50, 3, 2))
    w = np.r_[np.ones(49), 0.5]                  # the last batch is half a batch
    merged, mw = merge_batches(fields, w)
    assert merged.shape[0] <= 20 and mw.sum() == pytest.approx(w.sum())
    np.testing.assert_allclose(weighted_mean(merged, mw), weighted_mean(fields, w), rtol=1e-12)
    assert np.all(np.isnan(standard_error(fields[:3], w[:3])))       # too few batches
    fields[:, 0, 0] = np.nan                                         # a bin never reached
    se = standard_error(fields, w)
    assert np.isnan(se[0, 0]) and np.all(np.isfinite(se.ravel()[1:]))
    assert abs(lag1(rng.normal(size=2000))) < 0.1 and lag1(np.arange(100.0)) > 0.9
