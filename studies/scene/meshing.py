"""From a scene to the meshes layer's typed geometry and sizing (meshes knows no scenes)."""
from meshes.geometry import ConicalGeometry, MeshSpec, SlotGeometry

from ..errors import SceneError

MESH_KIND = {"pseudo2d": "2d", "3d": "3d", "axisymmetric": "axisymmetric"}


def geometry_of(scene):
    """The meshes layer's geometry; its rules (inlet narrower than the column, column taller than
    the base, ...) are the single source of the geometric checks, reported under geometry.KEY."""
    try:
        return _geometry(scene.geometry)
    except ValueError as exc:
        field, _, rule = str(exc).partition(": ")
        raise SceneError(f"geometry.{field}", rule) from None


def _geometry(g):
    if g.family == "slot":
        return SlotGeometry(width=g.width, height=g.height, depth=g.depth, inlet_width=g.inlet_width,
                            base=g.base, base_angle=g.base_angle if g.base == "v" else 60.0,
                            inlet_length=g.inlet_length)
    return ConicalGeometry(column_diameter=g.column_diameter, height=g.height, cone_angle=g.cone_angle,
                           inlet_diameter=g.inlet_diameter, inlet_length=g.inlet_length)


def inlet_size(scene) -> float:
    g = scene.geometry
    return g.inlet_width if g.family == "slot" else g.inlet_diameter


def mesh_spec_of(scene, mesh_ratio=None) -> MeshSpec:
    """Cell size d_m = mesh_ratio d_p, refined to inlet/inlet_cells at the orifice."""
    n = scene.numerics
    cell = (mesh_ratio if mesh_ratio is not None else n.mesh_ratio) * scene.particles.diameter
    return MeshSpec(cell_size=cell, inlet_cell_size=min(cell, inlet_size(scene) / n.inlet_cells),
                    refine_distance=n.refine_distance, kind=MESH_KIND[scene.geometry.kind], mirrored=n.mirror_mesh)
