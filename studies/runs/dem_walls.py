"""The bed boundary of a scene as DEM walls: the meshes layer's tagged boundary, handed to dem/.

Slot family: the 2D mesh's wall segments above the inlet plane, extruded over the depth, with
front and back planes; 3D and conical beds: the 3D boundary triangles. The inlet orifice is
covered by a wall at z = 0 (the papers' beds have a grid or a narrow tube there), so particles
never fall into the inlet channel; particles above the column top leave through the outlet.
"""
import numpy as np

from dem.walls import extrude_segments, inlet_cover, make_walls, mesh_triangles, plane
from meshes import tags
from meshes.boundary import boundary_facets
from meshes.build import build_mesh
from meshes.geometry import MeshSpec

from ..scene.meshing import geometry_of, mesh_spec_of


def wall_mesh(scene):
    """The mesh whose boundary bounds the particles: the scene's own for slot beds (2D section)
    and 3D beds; a 3D mesh of the same geometry for axisymmetric scenes (particles are 3D)."""
    spec = mesh_spec_of(scene)
    if spec.kind == "axisymmetric":
        spec = MeshSpec(cell_size=spec.cell_size, inlet_cell_size=spec.inlet_cell_size,
                        refine_distance=spec.refine_distance, kind="3d")
    return build_mesh(geometry_of(scene), spec)


def _above_inlet_plane(points, facets, z_axis):
    keep = np.all(points[facets][:, :, z_axis] >= -1e-12, axis=1)
    return facets[keep]


def _orifice_cover_2d(scene):
    half = 0.5 * scene.geometry.inlet_width
    return np.array([[-half, 0.0], [half, 0.0]]), np.array([[0, 1]])


def particle_walls(scene, bundle=None):
    """dem.params.Walls bounding the scene's particles (outlet at the column top)."""
    g = scene.geometry
    bundle = bundle if bundle is not None else wall_mesh(scene)
    points, facets = boundary_facets(bundle, tags.WALL)
    planes = []
    if points.shape[1] == 2:
        depth = (0.0, g.depth)
        tris = [extrude_segments(points, _above_inlet_plane(points, facets, 1), depth),
                inlet_cover(*_orifice_cover_2d(scene), depth_range=depth)]
        if scene.walls.front_back:
            planes = [plane((0, 0, 0), (0, 1, 0)), plane((0, g.depth, 0), (0, -1, 0))]
        half = 0.5 * g.width
        lo, hi = (-half, 0.0, -0.01), (half, g.depth, g.height)
    else:
        tris = [mesh_triangles(points, _above_inlet_plane(points, facets, 2)), _orifice_cover_3d(bundle)]
        half = 0.5 * (g.width if g.family == "slot" else g.column_diameter)
        lo, hi = (-half, -half if g.family == "conical" else 0.0, -0.01), (half, half if g.family == "conical"
                                                                          else g.depth, g.height)
    margin = 0.05 * max(hi[0] - lo[0], hi[2] - lo[2])
    return make_walls(np.array(planes).reshape(-1, 6), tris, outlet_height=g.height,
                      domain_min=tuple(np.subtract(lo, margin)), domain_max=tuple(np.add(hi, margin)))


def _orifice_cover_3d(bundle):
    """Triangles across the orifice at z = 0: the inlet facets themselves when the inlet opens in
    the floor, else the section of the channel at z = 0 (its inlet facets lifted to the plane)."""
    points, facets = boundary_facets(bundle, tags.INLET)
    lifted = points.copy()
    lifted[:, 2] = 0.0
    return mesh_triangles(lifted, facets)
