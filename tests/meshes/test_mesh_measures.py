"""Domain measures of the meshes against the analytic geometry and the CAD model."""

import pytest
from mesh_cases import D_P, he_cone

from meshes import MeshSpec, build_mesh, quality_report, revolved_volume
from meshes.build import layout_for
from meshes.occ_model import draw, gmsh_session


@pytest.mark.parametrize("name", ["slot_v_2d", "slot_flat_2d", "slot_channel_2d", "slot_v_3d"])
def test_slot_mesh_measure_is_analytic(name, request):
    """Slot section (and its extrusion) is a polygon, so meshing is exact: mesh area (volume)
    assembled by dolfinx equals SlotGeometry.area() (volume()) to 1e-6 relative."""
    report = quality_report(request.getfixturevalue(name), D_P)
    assert report["domain_measure"] == pytest.approx(report["analytic_measure"], rel=1e-6)


def test_axisymmetric_revolved_volume_is_cone_volume(cone_axisymmetric):
    """2 pi * integral of r dA over the half-plane mesh equals ConicalGeometry.volume() to 1e-6
    (D_c 152 mm, 60 deg, D_i 19 mm, 0.6 m); the half-plane area equals area() likewise."""
    geometry = cone_axisymmetric.geometry
    assert revolved_volume(cone_axisymmetric) == pytest.approx(geometry.volume(), rel=1e-6)
    report = quality_report(cone_axisymmetric, D_P)
    assert report["domain_measure"] == pytest.approx(geometry.area(), rel=1e-6)
    assert report["revolved_volume"] == pytest.approx(geometry.volume(), rel=1e-6)


def test_revolved_volume_refuses_planar_meshes(slot_v_2d):
    """A planar slot section has no volume of revolution."""
    with pytest.raises(ValueError, match="^kind: "):
        revolved_volume(slot_v_2d)


@pytest.mark.parametrize("inlet_length", [0.0, 0.02])
def test_cone_cad_volume_is_analytic(inlet_length):
    """The OCC solid of revolution (gmsh.model.occ.getMass) equals ConicalGeometry.volume() to 1e-6."""
    geometry = he_cone(inlet_length)
    layout = layout_for(geometry, MeshSpec(0.02, 0.006, 0.05, kind="3d"))
    with gmsh_session() as gmsh:
        (volume,) = draw(gmsh, layout)
        cad = gmsh.model.occ.getMass(3, volume)
    assert cad == pytest.approx(geometry.volume(), rel=1e-6)


def test_cone_tet_volume_converges_to_cad_volume():
    """Tetrahedra have their vertices on the curved walls, so the mesh is the CAD solid minus
    a faceting error, O(h^2): a regular n-gon inscribed in a circle of radius R misses
    (2 pi / n)^2 / 6 = (h/R)^2 / 6 of its area for edges h = 2 pi R / n, i.e. 1.7 % at
    h = 24 mm and 0.4 % at 12 mm (R = 76 mm).  Uniform meshes at these two sizes: each error
    below (h/R)^2 / 4 (1.5 times the estimate, for the irregular surface triangulation) and
    the error falls by more than 2.5 on halving h (4 for clean O(h^2); measured about 3.9)."""
    geometry = he_cone()
    errors = {}
    for h in (0.024, 0.012):
        bundle = build_mesh(geometry, MeshSpec(h, h, 0.05, kind="3d"))
        errors[h] = abs(quality_report(bundle, D_P)["measure_error"])
        print(f"h = {h * 1e3:.0f} mm: relative volume error {errors[h]:.2e}")
        assert errors[h] < (h / 0.076) ** 2 / 4
    assert errors[0.012] < errors[0.024] / 2.5


@pytest.mark.parametrize("name", ["slot_v_2d", "slot_v_3d", "cone_axisymmetric", "cone_3d"])
def test_quality_report_is_sane(name, request):
    """Report keys and ranges: qualities in (0, 1], 2D Frontal-Delaunay far from degenerate,
    cell sizes (longest edges) between half the inlet size and 2.5 times the far size."""
    bundle = request.getfixturevalue(name)
    report = quality_report(bundle, D_P)
    spec = bundle.spec
    assert report["kind"] == spec.kind and report["dimension"] == spec.tdim
    assert 0 < report["worst_quality"] <= report["mean_quality"] <= 1
    assert report["worst_quality"] > (0.5 if spec.tdim == 2 else 0.05)
    assert 0.5 * spec.inlet_cell_size < report["h_min"] < report["h_max"] < 2.5 * spec.cell_size
    assert report["h_max_over_dp"] == pytest.approx(report["h_max"] / D_P)
    assert "radius ratio" in report["quality_measure"]
    assert report["cells"] > 0 and report["vertices"] > 0
