"""Rules that tie several scene keys together (each error names the key it blames)."""
from ..errors import SceneError
from .meshing import geometry_of
from .scene import FAMILY_KEYS, FAMILY_KINDS


def check_scene(scene, models):
    _check_geometry(scene)
    _check_mirror(scene)
    _check_bed(scene)
    from .plausibility import check_plausible
    check_plausible(scene, models)
    _check_numerics(scene, models)
    _check_walls(scene, models)


def _check_mirror(scene):
    """numerics.mirror_mesh: the planar slot only (its outline is symmetric about x = 0)."""
    if scene.numerics.mirror_mesh and not (scene.geometry.family == "slot" and scene.geometry.kind == "pseudo2d"):
        raise SceneError("numerics.mirror_mesh", "applies to the pseudo-2D slot only (geometry.family 'slot', "
                         "geometry.kind 'pseudo2d')", True)


def _check_walls(scene, models):
    """walls.front_back_gas other than 'auto' needs the front and back walls; walls.gas =
    'wall-function' needs the k-epsilon gas."""
    w = scene.walls
    if w.front_back_gas != "auto" and not w.front_back:
        raise SceneError("walls.front_back_gas", "needs walls.front_back = true (the friction of walls the slot "
                         "does not have)", w.front_back_gas)
    if scene.walls.gas != "wall-function":
        return
    if "turbulence-k-epsilon" not in scene.effects:
        raise SceneError("walls.gas", "'wall-function' needs the effect turbulence-k-epsilon (the wall functions "
                         "are those of the k-epsilon gas)", scene.walls.gas)


def _check_geometry(scene):
    g = scene.geometry
    if g.kind not in FAMILY_KINDS[g.family]:
        raise SceneError("geometry.kind", f"family '{g.family}' takes one of " + ", ".join(FAMILY_KINDS[g.family]),
                         g.kind)
    for fam, keys in FAMILY_KEYS.items():
        for k in keys:
            given = getattr(g, k) is not None
            if fam == g.family and not given:
                raise SceneError(f"geometry.{k}", f"is required for family '{g.family}'")
            if fam != g.family and given:
                raise SceneError(f"geometry.{k}", f"belongs to family '{fam}', not '{g.family}'")
    if g.family == "slot" and g.base == "v" and g.base_angle is None:
        raise SceneError("geometry.base_angle", "is required for base 'v'")
    geometry_of(scene)  # the geometric rules live in meshes.geometry


def _check_bed(scene):
    p, g = scene.particles, scene.geometry
    if p.count is None and p.bed_height is None:
        raise SceneError("particles.bed_height", "is required when particles.count is not given")
    if p.bed_height is not None and p.bed_height >= g.height:
        raise SceneError("particles.bed_height", f"must be below the column top geometry.height ({g.height} m)",
                         p.bed_height)


def _check_numerics(scene, models):
    n = scene.numerics
    if scene.operating.inlet_schedule and scene.operating.ramp_time > 0:
        raise SceneError("operating.inlet_schedule", "must not be combined with operating.ramp_time > 0 (the "
                         "schedule gives the inlet velocity from time 0)", scene.operating.inlet_schedule)
    if "dem" in models and n.mesh_ratio < 1.0:
        raise SceneError("numerics.mesh_ratio", "must be >= 1 for model 'dem' (cells at least one particle)",
                         n.mesh_ratio)
    if n.average_start >= scene.average_end:
        raise SceneError("numerics.average_start", f"must be before the end of the averaging window "
                         f"({scene.average_end} s)", n.average_start)
    if scene.average_end > n.end_time:
        raise SceneError("numerics.average_end", f"must not exceed numerics.end_time ({n.end_time} s)",
                         scene.average_end)
    if "tfm" in models and n.tfm_element == "P1-P1" and n.inlet_cells < 2:
        raise SceneError("numerics.inlet_cells", "must be >= 2 for the TFM with numerics.tfm_element = 'P1-P1' (an "
                         "inlet one cell wide has both its P1 gas velocity dofs on the no-slip floor)", n.inlet_cells)
    if "dem" in models and n.dt_dem > n.dt_gas:
        raise SceneError("numerics.dt_dem", f"must not exceed numerics.dt_gas ({n.dt_gas} s)", n.dt_dem)
    if "dem" in models:
        from .dem_params import time_step_info
        info = time_step_info(scene)
        if info is not None and info.fraction > info.max_fraction:
            raise SceneError("numerics.dt_dem", f"must be <= {info.max_fraction:g} of the DEM {info.kind} "
                             f"{info.critical:.4g} s, i.e. <= {info.max_fraction * info.critical:.4g} s", n.dt_dem)
