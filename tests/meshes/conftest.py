"""Session-wide (coarse) meshes shared by the meshes tests.

Meshing and FFCx form compilation dominate the run time, so each mesh is
built once per session.  The beds themselves are in ``mesh_cases``.
"""

import pytest
from mesh_cases import he_cone, sensitivity_spec, zhao_slot

from meshes import MeshSpec, build_mesh


@pytest.fixture(scope="session")
def slot_v_2d():
    return build_mesh(zhao_slot("v"), sensitivity_spec(4))


@pytest.fixture(scope="session")
def slot_flat_2d():
    return build_mesh(zhao_slot("flat"), sensitivity_spec(4))


@pytest.fixture(scope="session")
def slot_channel_2d():
    return build_mesh(zhao_slot("v", inlet_length=0.02), sensitivity_spec(4))


@pytest.fixture(scope="session")
def slot_v_3d():
    return build_mesh(zhao_slot("v"), MeshSpec(0.012, 0.0045, 0.03, kind="3d"))


@pytest.fixture(scope="session")
def cone_axisymmetric():
    return build_mesh(he_cone(), MeshSpec(0.008, 0.004, 0.03, kind="axisymmetric"))


@pytest.fixture(scope="session")
def cone_3d():
    return build_mesh(he_cone(inlet_length=0.02), MeshSpec(0.02, 0.006, 0.05, kind="3d"))
