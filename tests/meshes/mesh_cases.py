"""The beds and sizes the meshes tests share (a uniquely named module, unlike conftest)."""

import ufl
from dolfinx import fem

from meshes import ConicalGeometry, MeshSpec, SlotGeometry

D_P = 2.03e-3  # m, glass beads of zhao2008 (seed 001)


def zhao_slot(base="v", inlet_length=0.0):
    """The zhao2008-like slot: 152 mm x 15 mm, 9 mm inlet, 60 deg V, 0.5 m tall."""
    return SlotGeometry(width=0.152, height=0.5, depth=0.015, inlet_width=0.009, base=base,
                        base_angle=60.0, inlet_length=inlet_length)


def he_cone(inlet_length=0.0):
    """The conical bed of CASES.md: D_c 152 mm, 60 deg cone, D_i 19 mm, 0.6 m tall."""
    return ConicalGeometry(column_diameter=0.152, height=0.6, cone_angle=60.0, inlet_diameter=0.019,
                           inlet_length=inlet_length)


def sensitivity_spec(ratio, kind="2d"):
    """cell_size = ratio d_p, inlet_cell_size = min(cell_size, w_i / 3), 30 mm refinement."""
    cell = ratio * D_P
    return MeshSpec(cell_size=cell, inlet_cell_size=min(cell, 0.009 / 3), refine_distance=0.03, kind=kind)


def tagged_measure(bundle, tag):
    """Length (2D) or area (3D) of the facets carrying ``tag``, assembled by dolfinx over ds(tag)."""
    mesh = bundle.mesh
    ds = ufl.Measure("ds", domain=mesh, subdomain_data=bundle.facet_tags)
    return mesh.comm.allreduce(fem.assemble_scalar(fem.form(fem.Constant(mesh, 1.0) * ds(tag))))
