"""Walls: planes, extruded segments, triangles; closest-feature contact; the 50 m/s hard case."""
import math

import numpy as np
import pytest

from dem.engine import Simulation
from dem.params import DEMConfig, LinearSpringDashpot, Walls
from dem.walls import (box_planes, extrude_segments, inlet_cover, make_walls, plane, polygon_contains,
                       triangle_data)

R = 1e-3
M = 2380.0 * 4 / 3 * math.pi * R ** 3


def _single(walls, x, v, k=1e7, dt=None):
    law = LinearSpringDashpot(k, 0.9)
    dt = 0.05 * law.collision_time(M, wall=True) if dt is None else dt
    cfg = DEMConfig(radii=np.array([R]), density=2380.0, contact=law, dt=dt, gravity=(0, 0, 0), walls=walls)
    return Simulation(cfg, np.array([x], float), np.array([v], float))


def _floor_triangles(split):
    """A 2 cm square floor at z = 0 as two triangles (split along the diagonal)."""
    a, b, c, d = [-0.01, -0.01, 0], [0.01, -0.01, 0], [0.01, 0.01, 0], [-0.01, 0.01, 0]
    return np.array([[a, b, c], [a, c, d]]) if split else np.array([[a, b, c]])


@pytest.mark.parametrize("kind", ["plane", "triangles"])
def test_fast_particle_does_not_pass_through_wall(kind):
    """50 m/s head-on at a wall (K = 1e7 N/m, dt = t_c/20): it bounces back, never crosses."""
    if kind == "plane":
        walls = Walls(planes=plane((0, 0, 0), (0, 0, 1))[None], domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    else:
        walls = make_walls(triangles=_floor_triangles(True), domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    sim = _single(walls, (0.0005, 0.0003, 0.004), (0, 0, -50.0))
    zmin = np.inf
    for _ in range(400):
        sim.run(1)
        zmin = min(zmin, sim.x[0, 2])
    assert sim.v[0, 2] > 40.0                  # bounced (e = 0.9)
    assert zmin > 0.5 * R                       # the centre never came near the wall plane


def test_soft_wall_deep_overlap_still_pushes_back():
    """A triangle wall so soft that a 2 m/s particle's centre crosses its plane: the contact keeps
    the side it started on and pushes the particle back instead of through."""
    walls = make_walls(triangles=_floor_triangles(True), domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    law_k = 20.0                                # overlap v sqrt(m/k) ~ 1.4 R
    sim = _single(walls, (0.001, 0.002, 0.0012), (0, 0, -2.0), k=law_k)
    for _ in range(2000):
        sim.run(1)
    assert sim.x[0, 2] > 0 and sim.v[0, 2] > 0


def test_joint_of_coplanar_triangles_gives_one_contact():
    """Over the diagonal joint of two coplanar triangles the force equals a single plane's."""
    plane_walls = Walls(planes=plane((0, 0, 0), (0, 0, 1))[None], domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    tri_walls = make_walls(triangles=_floor_triangles(True), domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    for xy in ((0.0, 0.0), (0.0003, 0.0003), (0.002, -0.003), (0.0, 0.0001)):
        x = (xy[0], xy[1], 0.99 * R)
        f_plane = _single(plane_walls, x, (0, 0, 0)).f[0]
        f_tri = _single(tri_walls, x, (0, 0, 0)).f[0]
        np.testing.assert_allclose(f_tri, f_plane, rtol=1e-9, atol=1e-9 * abs(f_plane[2]))


def test_convex_edge_and_concave_corner():
    """Over the outer edge of a step the sphere touches the edge once; in a concave corner it
    touches both faces."""
    # L-shaped concave corner: floor z = 0 (x > 0) and wall x = 0 (z > 0), from segments
    pts = np.array([[0.0, 0.02], [0.0, 0.0], [0.02, 0.0]])
    tris = extrude_segments(pts, [[0, 1], [1, 2]], (-0.01, 0.01))
    walls = make_walls(triangles=tris, domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    f = _single(walls, (0.99 * R, 0.0, 0.99 * R), (0, 0, 0)).f[0]
    assert f[0] > 0 and f[2] > 0 and f[0] == pytest.approx(f[2], rel=1e-9)
    # convex edge: sphere beyond the end of a floor strip, touching its edge at 45 degrees
    tris = extrude_segments(np.array([[-0.02, 0.0], [0.0, 0.0]]), [[0, 1]], (-0.01, 0.01))
    walls = make_walls(triangles=tris, domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    s = 0.99 * R / math.sqrt(2)
    f = _single(walls, (s, 0.0, s), (0, 0, 0)).f[0]
    assert f[0] > 0 and f[0] == pytest.approx(f[2], rel=1e-9)
    f_single = _single(make_walls(planes=plane((0, 0, 0), (1, 0, 1))[None], domain_min=(-1, -1, -1),
                                  domain_max=(1, 1, 1)), (s, 0, s), (0, 0, 0)).f[0]
    np.testing.assert_allclose(f, f_single, rtol=1e-6)


def test_builders():
    assert box_planes((0, 0, 0), (1, 2, 3)).shape == (6, 6)
    assert box_planes((0, 0, 0), (1, 2, 3), skip=("z1",)).shape == (5, 6)
    pts = np.array([[-1.0, 0.0], [1.0, 0.0], [1.0, 1.0], [-1.0, 1.0]])
    segs = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    tris = extrude_segments(pts, segs, (0.0, 0.5))
    assert tris.shape == (8, 3, 3)
    assert np.allclose(tris[:, :, 1].min(), 0.0) and np.allclose(tris[:, :, 1].max(), 0.5)
    nrm, centre, radius = triangle_data(tris)
    assert np.allclose(np.linalg.norm(nrm, axis=1), 1.0)
    assert list(polygon_contains(pts, segs, [[0, 0.5], [2, 0.5], [0, -0.1]])) == [True, False, False]
    cover = inlet_cover(pts[:2], [[0, 1]], depth_range=(0.0, 0.5))
    assert cover.shape == (2, 3, 3)
    with pytest.raises(ValueError, match="depth_range"):
        inlet_cover(pts[:2], [[0, 1]])
    tri3 = inlet_cover(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]), [[0, 1, 2]])
    assert tri3.shape == (1, 3, 3)
