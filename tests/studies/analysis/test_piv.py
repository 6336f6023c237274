"""Seed 003's PIV-style analysis: windows, histograms, autocorrelation, intersections (by hand)."""
import numpy as np
import pytest

from studies.report import figures
from studies.analysis import piv
from studies.outputs import tables


def test_window_centres():
    """0.1 m with 20 mm windows at 50 % overlap: step 10 mm, (0.1 - 0.02) / 0.01 + 1 = 9 windows."""
    np.testing.assert_allclose(piv.window_centres(0.0, 0.1, 0.02, 0.5), np.arange(1, 10) * 0.01)
    with pytest.raises(ValueError):
        piv.window_centres(0.0, 0.1, 0.02, 1.0)


def test_overlapping_windows_against_brute_force():
    """Every window's vector equals the mean velocity of the particles inside [c - w/2, c + w/2),
    computed particle by particle, for 70 % overlap (seed 003's second pass)."""
    rng = np.random.default_rng(3)
    pos = rng.uniform(0, 0.1, (2, 300, 3))
    vel = rng.normal(0, 1, (2, 300, 3))
    w = 0.02
    xc = piv.window_centres(0, 0.1, w, 0.7)
    zc = piv.window_centres(0, 0.1, w, 0.7)
    vec = piv.piv_vectors(pos, vel, xc, zc, w)
    for t in range(2):
        for j, z0 in enumerate(zc):
            for i, x0 in enumerate(xc):
                inside = ((pos[t, :, 0] >= x0 - w / 2) & (pos[t, :, 0] < x0 + w / 2)
                          & (pos[t, :, 2] >= z0 - w / 2) & (pos[t, :, 2] < z0 + w / 2))
                expect = vel[t, inside][:, [0, 2]].mean(axis=0) if inside.any() else [np.nan, np.nan]
                np.testing.assert_allclose(vec[t, j, i], expect, atol=1e-12)


def test_empty_windows_give_no_vector():
    """One particle at (0.005, 0.005) with velocity (3, 4): the window holding it has |U| = 5, the
    others none (filtered as outside the bed)."""
    xc = zc = piv.window_centres(0, 0.04, 0.01, 0.0)
    vec = piv.piv_vectors([[[0.005, 0.0, 0.005]]], [[[3.0, 0.0, 4.0]]], xc, zc, 0.01)
    u, ux = piv.magnitudes(vec)
    assert u[0, 0, 0] == pytest.approx(5.0) and ux[0, 0, 0] == pytest.approx(3.0)
    assert np.isnan(u).sum() == 15


def test_histogram_of_100_bins_normalised_by_the_number_of_values():
    """Values 0 ... 99 (and NaNs, ignored) on 100 equal bins over [0, 99]: 1/100 in every bin."""
    v = np.r_[np.arange(100.0), np.nan, np.nan]
    edges = piv.common_edges(v)
    assert edges.size == 101 and edges[-1] == 99.0
    np.testing.assert_allclose(piv.histogram(v, edges), 0.01)


def test_shared_edges_make_the_slower_bed_fill_fewer_bins():
    """Dry speeds up to 1.0 m/s and wet up to 0.24 m/s on the dry bins (width 0.01 m/s): the wet
    bed fills 24 bins, its middle bin is number 12 (seed 003 Fig. 7: bins 50 dry, 12 wet)."""
    dry, wet = np.linspace(0, 1.0, 500), np.linspace(0, 0.2399, 500)
    edges = piv.common_edges(dry, wet)
    assert piv.middle_bin(piv.counts_per_frame(dry[None, :], edges)) + 1 == 50
    assert piv.middle_bin(piv.counts_per_frame(wet[None, :], edges)) + 1 == 12


def test_autocorrelation_by_hand():
    """c = 1, -1, 1, -1 (mean 0, sum of squares 4): r1 = (-1 - 1 - 1) / 4 = -0.75, r2 = 2/4 = 0.5."""
    np.testing.assert_allclose(piv.autocorrelation([1, -1, 1, -1], 50), [1.0, -0.75, 0.5, -0.25])


def test_intersections_with_the_mean_by_hand():
    """0,0,2,2,0,0,2,2 (mean 1) changes side at frames 2, 4, 6: 3 intersections, 3/8 = 0.375 per
    frame, 2 frames apart. 0,2,1,0,2 (mean 1): frame 2 sits on the mean and is skipped; sides
    -,+,-,+ change at frames 1, 3, 4: gaps 2 and 1, mean 1.5."""
    x = piv.mean_intersections([0, 0, 2, 2, 0, 0, 2, 2])
    assert (x.count, x.relative, x.mean_gap) == (3, 0.375, 2.0)
    y = piv.mean_intersections([0, 2, 1, 0, 2])
    assert (y.count, y.mean_gap) == (3, 1.5)


def test_block_table_tells_blocks_from_noise():
    """Counts that switch every 26 frames (blocks, like seed 003's wet first bin, 26.14 frames)
    against counts that switch every 2 frames: mean gaps 26 and 2, relative 1/26-ish and 1/2-ish."""
    frames = np.arange(520)
    blocky = np.zeros((520, 100)); blocky[:, 0] = (frames // 26) % 2; blocky[:, 99] = 1
    noisy = np.zeros((520, 100)); noisy[:, 0] = (frames // 2) % 2; noisy[:, 99] = 1
    noisy[:, 49] = (frames // 2) % 2
    rows = piv.block_table({"wet": blocky, "dry": noisy})
    by = {r["function"]: r for r in rows}
    assert by["Vectors in first bin (wet)"]["mean_gap"] == pytest.approx(26.0)
    assert by["Vectors in first bin (wet)"]["relative"] == pytest.approx(19 / 520)
    assert by["Vectors in first bin (dry)"]["mean_gap"] == pytest.approx(2.0)
    assert by["Vectors in middle bin (dry)"]["bin"] == 50


def test_analyse_pipeline_shapes():
    rng = np.random.default_rng(0)
    pos, vel = rng.uniform(0, 0.1, (20, 200, 3)), rng.normal(0, 0.3, (20, 200, 3))
    c = piv.window_centres(0, 0.1, 0.02, 0.5)
    a = piv.analyse(piv.piv_vectors(pos, vel, c, c, 0.02))
    assert a.counts.shape == (20, 100) and a.histogram_speed.sum() == pytest.approx(1.0)
    assert a.autocorrelation_first.size == 20 and a.autocorrelation_first[0] == pytest.approx(1.0)
    wet = piv.analyse(piv.piv_vectors(pos, 0.3 * vel, c, c, 0.02), edges=a.edges, edges_ux=a.edges_ux)
    png = figures.png_bytes(piv.figure({"dry": a, "wet": wet}))
    assert png[:4] == b"\x89PNG"
    table = tables.to_csv(piv.TABLE1, piv.block_table({"dry": a.counts, "wet": wet.counts}))
    assert table.splitlines()[0] == ("function [-],bin number [-],relative number of intersections [-],"
                                     "frames between intersections (mean) [frames]")
