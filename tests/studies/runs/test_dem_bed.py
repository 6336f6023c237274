"""The zhao2008-slot bed without a scene (studies/runs/dem_bed.py: slot_vbase_outline, settle_slot_bed,
moved from dem/settle.py): random insertion inside its V-base outline; the full settled bed is a
validate run."""
import numpy as np
import pytest

from dem.insertion import insert_random
from dem.walls import box_planes, distance_to_walls, extrude_segments, make_walls, polygon_contains
from studies.runs.dem_bed import settle_slot_bed, slot_vbase_outline


def test_random_insertion_is_non_overlapping_and_inside():
    pts, segs, hv = slot_vbase_outline()
    tris = extrude_segments(pts, segs[:-1], (0.0, 0.015))
    walls = make_walls(box_planes((-1, 0, -1), (1, 0.015, 1), skip=("x0", "x1", "z0", "z1")), tris)
    r = np.random.default_rng(0).uniform(0.8e-3, 1.2e-3, 1500)
    x = insert_random(r, (-0.076, 0, 0), (0.076, 0.015, 0.08), walls=walls,
                      inside=lambda p: polygon_contains(pts, segs, p[:, [0, 2]]), seed=4)
    d = np.linalg.norm(x[:, None] - x[None], axis=2) - (r[:, None] + r[None])
    np.fill_diagonal(d, 1.0)
    assert d.min() >= 0.0
    assert np.all(distance_to_walls(x, walls) >= r.max() - 1e-12)
    assert np.all(polygon_contains(pts, segs, x[:, [0, 2]]))


@pytest.mark.validate
def test_zhao2008_slot_bed_packing():
    """Acceptance: the settled zhao2008-slot bed has bulk packing 0.55-0.64 (make validate)."""
    res = settle_slot_bed()
    assert res.settled and 0.55 <= res.packing_fraction <= 0.64
