"""Boundary tags: which ids each family/kind carries, their gmsh names, and the inlet's exact size."""

import numpy as np
import pytest
from mesh_cases import he_cone, tagged_measure, zhao_slot

from meshes import MeshSpec, boundary_facets, tags
from meshes.build import layout_for
from meshes.occ_model import draw, gmsh_session, tag_regions

EXPECTED = {
    "slot_v_2d": {"inlet", "outlet", "wall"},
    "slot_flat_2d": {"inlet", "outlet", "wall"},
    "slot_channel_2d": {"inlet", "outlet", "wall"},
    "slot_v_3d": {"inlet", "outlet", "wall", "front", "back"},
    "cone_axisymmetric": {"inlet", "outlet", "wall", "axis"},
    "cone_3d": {"inlet", "outlet", "wall"},
}


def test_tag_constants():
    """The ids agreed with the solvers, and NAMES as their inverse."""
    assert (tags.INLET, tags.OUTLET, tags.WALL, tags.FRONT, tags.BACK, tags.AXIS) == (1, 2, 3, 4, 5, 6)
    assert tags.FLUID == 1
    assert tags.NAMES == {"inlet": 1, "outlet": 2, "wall": 3, "front": 4, "back": 5, "axis": 6}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_facet_tags_present(name, request):
    """The dolfinx facet tags carry exactly the expected ids, every cell is FLUID."""
    bundle = request.getfixturevalue(name)
    present = set(np.unique(bundle.facet_tags.values).tolist())
    assert present == {tags.NAMES[n] for n in EXPECTED[name]}
    n_cells = bundle.mesh.topology.index_map(bundle.mesh.topology.dim).size_local
    assert len(bundle.cell_tags.indices) == n_cells
    assert set(bundle.cell_tags.values.tolist()) == {tags.FLUID}


@pytest.mark.parametrize("geometry, kind, expected", [
    (zhao_slot("v"), "2d", "slot_v_2d"),
    (zhao_slot("flat", 0.02), "3d", "slot_v_3d"),
    (he_cone(), "axisymmetric", "cone_axisymmetric"),
    (he_cone(0.02), "3d", "cone_3d"),
])
def test_gmsh_physical_names(geometry, kind, expected):
    """The gmsh physical groups are named as in tags.NAMES (checked on the CAD model, no meshing)."""
    spec = MeshSpec(0.01, 0.005, 0.03, kind=kind)
    layout = layout_for(geometry, spec)
    with gmsh_session() as gmsh:
        tag_regions(gmsh, layout, draw(gmsh, layout))
        dim = layout.tdim - 1
        named = {gmsh.model.getPhysicalName(dim, t): t for _, t in gmsh.model.getPhysicalGroups(dim)}
        fluid = [gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups(layout.tdim)]
    assert named == {n: tags.NAMES[n] for n in EXPECTED[expected]}
    assert fluid == ["fluid"]


@pytest.mark.parametrize("name", ["slot_v_2d", "slot_flat_2d", "slot_channel_2d"])
def test_inlet_length_is_inlet_width(name, request):
    """2D: the INLET facets' total length (dolfinx ds) equals inlet_width = 9 mm to 1e-10."""
    bundle = request.getfixturevalue(name)
    assert tagged_measure(bundle, tags.INLET) == pytest.approx(0.009, rel=1e-10)
    assert tagged_measure(bundle, tags.OUTLET) == pytest.approx(0.152, rel=1e-10)


def test_slot_3d_inlet_area_is_slot_area(slot_v_3d):
    """3D slot: INLET area equals w_i * D = 9 mm x 15 mm to 1e-10; front and back are the section."""
    assert tagged_measure(slot_v_3d, tags.INLET) == pytest.approx(0.009 * 0.015, rel=1e-10)
    area = slot_v_3d.geometry.area()
    assert tagged_measure(slot_v_3d, tags.FRONT) == pytest.approx(area, rel=1e-10)
    assert tagged_measure(slot_v_3d, tags.BACK) == pytest.approx(area, rel=1e-10)


def test_axisymmetric_inlet_and_axis_lengths(cone_axisymmetric):
    """Axisymmetric: INLET is the radius D_i/2 = 9.5 mm, AXIS the full height 0.6 m (to 1e-10)."""
    assert tagged_measure(cone_axisymmetric, tags.INLET) == pytest.approx(0.0095, rel=1e-10)
    assert tagged_measure(cone_axisymmetric, tags.AXIS) == pytest.approx(0.6, rel=1e-10)


def test_cone_3d_inlet_area_is_faceted_disk(cone_3d):
    """3D cone: the INLET is a disk meshed by triangles with vertices on its circle, so its
    area is the inscribed polygon's, pi r^2 sinc-like: smaller than pi r^2 by about
    (2 pi / n)^2 / 6 for n boundary edges.  Compared with that inscribed-polygon area to 1e-10.
    """
    points, _ = boundary_facets(cone_3d, tags.INLET)
    radius = np.hypot(points[:, 0], points[:, 1])
    rim = np.isclose(radius, 0.0095, rtol=1e-6)
    angles = np.sort(np.arctan2(points[rim, 1], points[rim, 0]))
    gaps = np.diff(np.append(angles, angles[0] + 2 * np.pi))
    inscribed = 0.5 * 0.0095**2 * np.sum(np.sin(gaps))
    assert tagged_measure(cone_3d, tags.INLET) == pytest.approx(inscribed, rel=1e-10)
    assert inscribed == pytest.approx(np.pi * 0.0095**2, rel=(2 * np.pi / rim.sum())**2)
