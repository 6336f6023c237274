"""Mesh sensitivity series of the zhao2008 V slot (d_p = 2.03 mm) and the analytic cell estimate."""

import time

import numpy as np
import pytest
from mesh_cases import he_cone, sensitivity_spec, zhao_slot

from meshes import MeshSpec, build_mesh, estimate_cells

RATIOS = (2, 3, 4, 5)


@pytest.fixture(scope="module")
def series():
    """Cell counts for d_m / d_p = 2, 3, 4, 5 (inlet cells min(d_m, w_i / 3), 30 mm refinement)."""
    geometry = zhao_slot("v")
    counts = {}
    for ratio in RATIOS:
        bundle = build_mesh(geometry, sensitivity_spec(ratio))
        counts[ratio] = bundle.mesh.topology.index_map(2).size_global
    print("\nzhao2008 V slot, cells per d_m/d_p:", counts)
    return counts


def test_cell_count_scales_as_inverse_square_of_cell_size(series):
    """Planar cells fill the area: N ~ A / h^2, so the slope of log N against log(d_m/d_p) is
    -2, a little flatter because the inlet refinement does not coarsen with d_m.
    Least-squares slope must lie in [-2.3, -1.7]."""
    slope = np.polyfit(np.log(RATIOS), np.log([series[r] for r in RATIOS]), 1)[0]
    print(f"slope d log N / d log(d_m/d_p) = {slope:.3f}")
    assert -2.3 <= slope <= -1.7
    assert all(series[a] > series[b] for a, b in zip(RATIOS, RATIOS[1:]))


@pytest.mark.parametrize("ratio", RATIOS)
def test_estimate_within_25_percent(series, ratio):
    """estimate_cells (integral of 1 / equilateral-cell area over the size law, no gmsh)
    against the real gmsh cell count: within 25 %."""
    estimate = estimate_cells(zhao_slot("v"), sensitivity_spec(ratio))
    print(f"d_m/d_p = {ratio}: estimate {estimate}, gmsh {series[ratio]}")
    assert estimate == pytest.approx(series[ratio], rel=0.25)


@pytest.mark.parametrize("bundle_name", ["slot_channel_2d", "slot_flat_2d", "slot_v_3d",
                                         "cone_axisymmetric", "cone_3d"])
def test_estimate_other_kinds(bundle_name, request):
    """The same estimate for channels, flat bases, 3D and axisymmetric meshes: within 25 %."""
    bundle = request.getfixturevalue(bundle_name)
    real = bundle.mesh.topology.index_map(bundle.mesh.topology.dim).size_global
    assert estimate_cells(bundle.geometry, bundle.spec) == pytest.approx(real, rel=0.25)


def test_estimate_is_fast():
    """`spoutbed check` calls it interactively: well under a second even for a fine 3D cone."""
    start = time.perf_counter()
    estimate_cells(he_cone(), MeshSpec(0.003, 0.001, 0.03, kind="3d"))
    assert time.perf_counter() - start < 0.5
