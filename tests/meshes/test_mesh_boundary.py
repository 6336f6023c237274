"""boundary_facets: the tagged boundary as points and segments/triangles for DEM walls."""

import numpy as np
import pytest

from meshes import boundary_facets, tags
from meshes.arrays import facet_normals
from meshes.simplex import measures

ALL_TAGS = {
    "slot_v_2d": (tags.INLET, tags.OUTLET, tags.WALL),
    "slot_channel_2d": (tags.INLET, tags.OUTLET, tags.WALL),
    "slot_v_3d": (tags.INLET, tags.OUTLET, tags.WALL, tags.FRONT, tags.BACK),
    "cone_3d": (tags.INLET, tags.OUTLET, tags.WALL),
}


@pytest.mark.parametrize("name", sorted(ALL_TAGS))
def test_outward_normals_close_the_boundary(name, request):
    """Divergence theorem on the whole boundary, with the facets' own orientation:
    sum of n dS = 0 and sum of (x . n) dS = d |Omega|, |Omega| the assembled domain measure."""
    bundle = request.getfixturevalue(name)
    gdim = bundle.mesh.geometry.dim
    total_flux, moment = np.zeros(gdim), 0.0
    for tag in ALL_TAGS[name]:
        points, facets = boundary_facets(bundle, tag)
        assert points.dtype == np.float64 and facets.dtype == np.int32
        assert points.shape[1] == gdim and facets.shape[1] == gdim
        vertices = points[facets]
        n_dS = facet_normals(vertices) / (1.0 if gdim == 2 else 2.0)  # length- or area-weighted
        total_flux += n_dS.sum(axis=0)
        moment += np.einsum("ij,ij->", vertices.mean(axis=1), n_dS)
    from meshes.quality import domain_measure
    scale = domain_measure(bundle) ** ((gdim - 1) / gdim)
    assert np.abs(total_flux).max() < 1e-12 * scale
    assert moment == pytest.approx(gdim * domain_measure(bundle), rel=1e-10)


def test_wall_segments_cover_the_v_slot_wall(slot_v_2d):
    """2D V slot walls: two V flanks (h_v / cos 30 each) and two column sides (H - h_v each)."""
    geometry = slot_v_2d.geometry
    points, facets = boundary_facets(slot_v_2d, tags.WALL)
    h_v = geometry.v_height()
    expected = 2 * h_v / np.cos(np.radians(30.0)) + 2 * (geometry.height - h_v)
    assert measures(points[facets]).sum() == pytest.approx(expected, rel=1e-10)
    assert np.all(points[:, 1] >= -1e-12) and np.all(np.abs(points[:, 0]) <= 0.076 + 1e-12)


def test_unknown_tag_gives_empty_arrays(slot_v_2d):
    """A tag absent from the mesh (AXIS on a slot) gives empty, correctly shaped arrays."""
    points, facets = boundary_facets(slot_v_2d, tags.AXIS)
    assert points.shape == (0, 2) and facets.shape == (0, 2) and facets.dtype == np.int32
