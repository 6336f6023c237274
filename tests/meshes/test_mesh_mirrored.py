"""MeshSpec(mirrored=True): the planar slot meshed as its half x > 0 and the mirror image of it
(meshes.occ_model.draw). Expected values: the reflection x -> -x maps the node set onto itself
exactly, the domain keeps the outline's analytic area (slot: W H minus the two triangles beside the
V base) and every boundary tag its analytic length (inlet w_i, outlet W); the gmsh mesh without it is
not symmetric (which is why the option exists)."""
import math

import numpy as np
import pytest
from mesh_cases import sensitivity_spec, tagged_measure, zhao_slot
from scipy.spatial import cKDTree

from meshes import MeshSpec, build_mesh, quality_report, tags


def _mirror_distance(bundle):
    """Largest distance from a node's mirror image x -> -x to the nearest node (m)."""
    x = bundle.mesh.geometry.x[:, :2]
    return float(cKDTree(x).query(x * [-1.0, 1.0])[0].max())


def _spec(ratio, mirrored):
    s = sensitivity_spec(ratio)
    return MeshSpec(cell_size=s.cell_size, inlet_cell_size=s.inlet_cell_size, refine_distance=s.refine_distance,
                    mirrored=mirrored)


@pytest.mark.parametrize("base", ["v", "flat"])
def test_the_mirrored_slot_is_its_own_mirror_image_with_the_outlines_measures(base):
    geometry = zhao_slot(base)
    bundle = build_mesh(geometry, _spec(4, True))
    assert _mirror_distance(bundle) < 1e-12
    w, h, w_i = 0.152, 0.5, 0.009
    # the V of included angle 60 deg rises z_v = (W - w_i)/2 / tan(30 deg) from the orifice to the walls
    z_v = (w - w_i) / 2 / math.tan(math.radians(30.0)) if base == "v" else 0.0
    area = w * h - (w - w_i) / 2 * z_v
    assert quality_report(bundle, 2.03e-3)["domain_measure"] == pytest.approx(area, rel=1e-12)
    assert tagged_measure(bundle, tags.INLET) == pytest.approx(w_i, rel=1e-12)
    assert tagged_measure(bundle, tags.OUTLET) == pytest.approx(w, rel=1e-12)


def test_the_gmsh_mesh_without_it_is_not_symmetric():
    assert _mirror_distance(build_mesh(zhao_slot("v"), _spec(4, False))) > 1e-4


def test_only_planar_meshes_are_mirrored():
    with pytest.raises(ValueError, match="mirrored"):
        MeshSpec(cell_size=8e-3, inlet_cell_size=3e-3, refine_distance=0.03, kind="3d", mirrored=True)
