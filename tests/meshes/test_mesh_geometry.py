"""Geometry value objects: analytic measures against hand computations, and refusal of nonsense."""

import math

import pytest
from mesh_cases import he_cone, zhao_slot

from meshes import ConicalGeometry, MeshSpec, SlotGeometry, build_mesh, estimate_cells
from meshes.profile import polygon_area


def test_v_slot_area_matches_hand_computation():
    """zhao2008 V slot, against the rectangle minus the two corner triangles cut by the V.

    h_v = (W - w_i)/2 / tan 30 = 0.0715 * sqrt(3) = 0.123842 m;
    A = W H - ((W - w_i)/2)^2 / tan 30 = 0.076 - 0.0715^2 * sqrt(3) = 0.0671453 m^2.
    """
    g = zhao_slot("v")
    assert g.v_height() == pytest.approx(0.0715 * math.sqrt(3), rel=1e-12)
    assert g.area() == pytest.approx(0.152 * 0.5 - 0.0715**2 * math.sqrt(3), rel=1e-12)
    assert g.area() == pytest.approx(0.0671453, rel=1e-6)
    assert g.volume() == pytest.approx(g.area() * 0.015, rel=1e-12)


def test_flat_slot_and_channel_areas_match_hand_computation():
    """Flat slot: A = W H = 0.076 m^2; a 20 mm channel adds w_i L = 0.009 * 0.02 = 1.8e-4 m^2."""
    assert zhao_slot("flat").area() == pytest.approx(0.076, rel=1e-12)
    assert zhao_slot("flat", inlet_length=0.02).area() == pytest.approx(0.076 + 1.8e-4, rel=1e-12)


@pytest.mark.parametrize("geometry", [zhao_slot("v"), zhao_slot("flat"), zhao_slot("v", 0.02)])
def test_slot_area_matches_shoelace_of_outline(geometry):
    """The closed-form area against the shoelace area of the outline polygon that gmsh is given."""
    outline = geometry.profile().full_polygon()
    assert polygon_area(outline) == pytest.approx(geometry.area(), rel=1e-12)


def test_cone_volume_and_area_match_hand_computation():
    """Cone, D_c 152 mm, 60 deg, D_i 19 mm, H 0.6 m: h_c = 0.0665 sqrt(3) = 0.115181 m,
    V = pi R^2 (H - h_c) + pi h_c / 3 (R^2 + R r + r^2) = 8.79745e-3 + 7.9466e-4 = 9.59210e-3 m^3,
    half-plane area R (H - h_c) + (R + r) h_c / 2 = 0.0417702 m^2.
    """
    g = he_cone()
    assert g.cone_height() == pytest.approx(0.0665 * math.sqrt(3), rel=1e-12)
    assert g.volume() == pytest.approx(9.59210e-3, rel=1e-6)
    assert g.area() == pytest.approx(0.0417702, rel=1e-6)
    assert polygon_area(g.profile().half_polygon()) == pytest.approx(g.area(), rel=1e-12)
    tube = he_cone(inlet_length=0.02).volume() - g.volume()
    assert tube == pytest.approx(math.pi * 0.0095**2 * 0.02, rel=1e-9)


def test_widths_along_the_height():
    """width_at / diameter_at: inlet size in the channel and at z = 0, linear in the taper, full above."""
    g = zhao_slot("v", inlet_length=0.02)
    assert g.width_at(-0.01) == pytest.approx(0.009)
    assert g.width_at(0.0) == pytest.approx(0.009)
    assert g.width_at(g.v_height() / 2) == pytest.approx((0.152 + 0.009) / 2)
    assert g.width_at(0.3) == pytest.approx(0.152)
    assert zhao_slot("flat").width_at(0.0) == pytest.approx(0.152)
    assert he_cone().diameter_at(0.5) == pytest.approx(0.152)
    with pytest.raises(ValueError, match="^z:"):
        g.width_at(0.6)


@pytest.mark.parametrize("make, field", [
    (lambda: SlotGeometry(0.152, 0.5, 0.015, inlet_width=0.2), "inlet_width"),
    (lambda: SlotGeometry(0.152, 0.5, 0.015, inlet_width=0.152), "inlet_width"),
    (lambda: SlotGeometry(-0.152, 0.5, 0.015, 0.009), "width"),
    (lambda: SlotGeometry(0.152, 0.5, 0.0, 0.009), "depth"),
    (lambda: SlotGeometry(0.152, 0.5, 0.015, 0.009, base="round"), "base"),
    (lambda: SlotGeometry(0.152, 0.5, 0.015, 0.009, base="v", base_angle=180.0), "base_angle"),
    (lambda: SlotGeometry(0.152, 0.1, 0.015, 0.009, base="v"), "height"),
    (lambda: SlotGeometry(0.152, 0.5, 0.015, 0.009, inlet_length=-0.01), "inlet_length"),
    (lambda: SlotGeometry(0.152, float("nan"), 0.015, 0.009), "height"),
    (lambda: ConicalGeometry(0.152, 0.6, cone_angle=0.0, inlet_diameter=0.019), "cone_angle"),
    (lambda: ConicalGeometry(0.152, 0.6, cone_angle=200.0, inlet_diameter=0.019), "cone_angle"),
    (lambda: ConicalGeometry(0.152, 0.6, 60.0, inlet_diameter=0.2), "inlet_diameter"),
    (lambda: ConicalGeometry(0.152, 0.6, 60.0, inlet_diameter=-0.019), "inlet_diameter"),
    (lambda: MeshSpec(cell_size=-0.008, inlet_cell_size=0.003, refine_distance=0.03), "cell_size"),
    (lambda: MeshSpec(cell_size=0.008, inlet_cell_size=-0.003, refine_distance=0.03), "inlet_cell_size"),
    (lambda: MeshSpec(cell_size=0.008, inlet_cell_size=0.01, refine_distance=0.03), "inlet_cell_size"),
    (lambda: MeshSpec(cell_size=0.008, inlet_cell_size=0.003, refine_distance=-1.0), "refine_distance"),
    (lambda: MeshSpec(0.008, 0.003, 0.03, kind="1d"), "kind"),
])
def test_invalid_input_names_the_field(make, field):
    """Each impossible input raises ValueError whose message starts with the offending field."""
    with pytest.raises(ValueError, match=f"^{field}: "):
        make()


def test_inlet_wider_than_column_message_gives_both_numbers():
    """The message states the rule and the numbers, as studies/ shows it to users."""
    with pytest.raises(ValueError, match=r"^inlet_width: must be < width \(0.2 >= 0.152\)$"):
        SlotGeometry(0.152, 0.5, 0.015, inlet_width=0.2)


@pytest.mark.parametrize("geometry, kind", [(zhao_slot(), "axisymmetric"), (he_cone(), "2d")])
def test_family_and_kind_must_match(geometry, kind):
    """A slot has no axisymmetric mesh, a cone no planar one: refused before any meshing."""
    spec = MeshSpec(0.008, 0.003, 0.03, kind=kind)
    with pytest.raises(ValueError, match="^kind: "):
        build_mesh(geometry, spec)
    with pytest.raises(ValueError, match="^kind: "):
        estimate_cells(geometry, spec)
