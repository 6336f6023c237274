"""A scene: one spouted bed with its materials, operating point, numerics, effects and outputs.

Scenes are TOML files (see scenes/ and docs/scene-keys.md). `load_scene` reads one, applies
``--set section.key=value`` overrides, and returns a validated, typed `Scene`; every error names
the key and the rule it broke. Only studies/ reads files: engines get typed parameters built from
a Scene.
"""
import importlib.resources
import pathlib
import tomllib
from dataclasses import dataclass
from typing import Optional

from . import rules as r
from .effect_catalog import REGISTRY
from .effects import MODELS, resolve
from ..errors import SceneError
from .overrides import apply_overrides
from .schema import REQUIRED, key, parse_section


@dataclass(frozen=True)
class SceneInfo:
    name: str = key(REQUIRED, doc="short identifier of the scene, used in file names and plots")
    title: str = key("", doc="one-line description")
    source: str = key("", doc="where the bed and its parameters come from")
    models: list[str] = key(["tfm", "dem"], doc="models this scene is meant for", rule=r.all_of(*MODELS))


@dataclass(frozen=True)
class Geometry:
    family: str = key(REQUIRED, doc="'slot' (rectangular column, flat or V base) or 'conical' (cylinder on cone)",
                      rule=r.one_of("slot", "conical"))
    kind: str = key(REQUIRED, doc="slot: 'pseudo2d' (2D mesh plus a depth) or '3d'; conical: 'axisymmetric' or '3d'",
                    rule=r.one_of("pseudo2d", "3d", "axisymmetric"))
    height: float = key(REQUIRED, unit="m", doc="column top above the inlet plane (z = 0)", rule=r.positive())
    inlet_length: float = key(0.0, unit="m", doc="length of the inlet channel or tube below the inlet plane",
                              rule=r.non_negative())
    width: Optional[float] = key(None, unit="m", doc="slot: column width W", rule=r.positive())
    depth: Optional[float] = key(None, unit="m", doc="slot: column depth D (pseudo-2D thickness)", rule=r.positive())
    inlet_width: Optional[float] = key(None, unit="m", doc="slot: width of the inlet slot (it spans the depth)",
                                       rule=r.positive())
    base: Optional[str] = key(None, doc="slot: 'flat' or 'v' (tapered base)", rule=r.one_of("flat", "v"))
    base_angle: Optional[float] = key(None, unit="deg", doc="slot with base 'v': included angle of the V (ignored for a flat base)",
                                      rule=r.open_interval(0.0, 180.0))
    column_diameter: Optional[float] = key(None, unit="m", doc="conical: cylinder diameter D_c", rule=r.positive())
    cone_angle: Optional[float] = key(None, unit="deg", doc="conical: included angle of the cone",
                                      rule=r.open_interval(0.0, 180.0))
    inlet_diameter: Optional[float] = key(None, unit="m", doc="conical: inlet orifice diameter D_i", rule=r.positive())


FAMILY_KEYS = {
    "slot": ("width", "depth", "inlet_width", "base"),
    "conical": ("column_diameter", "cone_angle", "inlet_diameter"),
}
FAMILY_KINDS = {"slot": ("pseudo2d", "3d"), "conical": ("axisymmetric", "3d")}


@dataclass(frozen=True)
class Gas:
    density: float = key(REQUIRED, unit="kg/m3", doc="gas density rho_g", rule=r.positive())
    viscosity: float = key(REQUIRED, unit="Pa s", doc="dynamic viscosity mu_g", rule=r.positive())


@dataclass(frozen=True)
class Particles:
    diameter: float = key(REQUIRED, unit="m", doc="particle diameter d_p", rule=r.positive())
    density: float = key(REQUIRED, unit="kg/m3", doc="particle (material) density rho_p", rule=r.positive())
    count: Optional[int] = key(None, doc="number of particles (DEM); derived from bed_height if absent",
                               rule=r.positive())
    bed_height: Optional[float] = key(None, unit="m", doc="static bed height H0 above the inlet plane; derived "
                                      "from count if absent", rule=r.positive())
    static_fraction: float = key(0.6, doc="solids fraction of the static DEM bed, links count and bed_height",
                                 rule=r.open_interval(0.0, 0.74))
    restitution: float = key(0.9, doc="particle-particle restitution e_ss of the kinetic theory (TFM)",
                             rule=r.Between("must lie in (0, 1]", 0.0, 1.0000001, False))
    packing_limit: float = key(0.65, doc="maximum solids fraction alpha_s,max of the TFM closures",
                               rule=r.open_interval(0.0, 0.74))


@dataclass(frozen=True)
class Walls:
    gas: str = key("no-slip", doc="gas condition at walls: 'no-slip', 'slip', or 'wall-function' (the standard wall "
                   "functions of the k-epsilon gas, both models; needs the effect turbulence-k-epsilon: "
                   "coupling/turbulence/wall_function.py, docs/turbulence.md)", rule=r.one_of("no-slip", "slip", "wall-function"))
    front_back: bool = key(True, doc="pseudo-2D slot: front and back walls geometry.depth apart; the DEM "
                           "particles meet them, the gas of both models feels their depth-averaged friction "
                           "(walls.front_back_gas) and the planar TFM's solids their Johnson-Jackson shear over the "
                           "depth (tfm/front_back_walls.py)")
    front_back_gas: str = key("auto", doc="the gas's friction on the front and back walls, both models "
                              "(coupling/closures/front_back_gas.py): 'laminar' (plane Poiseuille, 12 mu_g u_g / D^2), "
                              "'turbulent' (Dean's channel friction C_f = 0.073 Re^-1/4 over the laminar floor), "
                              "'auto' (turbulent with walls.gas = 'wall-function', else laminar) or 'none' "
                              "(no gas friction there: the CFD-DEM gas before 2026-12-24)",
                              rule=r.one_of("auto", "laminar", "turbulent", "none"))


@dataclass(frozen=True)
class Operating:
    inlet_velocity: float = key(REQUIRED, unit="m/s", doc="gas velocity through the open inlet orifice (superficial: the volume "
                                "flux per inlet area, whatever the particles resting on the inlet)",
                                rule=r.positive())
    ramp_time: float = key(0.0, unit="s", doc="linear ramp of the inlet velocity from 0", rule=r.non_negative())
    inlet_schedule: list[list[float]] = key([], unit="[s, -]", doc="the inlet velocity in time as points [time, "
                                            "fraction of inlet_velocity] joined linearly, the last held (e.g. a "
                                            "staircase up and down for the pressure-drop curve of `spoutbed "
                                            "spouting`); empty: constant after ramp_time",
                                            rule=r.inlet_schedule())
    outlet_pressure: float = key(0.0, unit="Pa", doc="gauge pressure at the outlet")


@dataclass(frozen=True)
class Numerics:
    mesh_ratio: float = key(4.0, doc="cell size over particle diameter d_m/d_p", rule=r.positive())
    inlet_cells: int = key(3, doc="cells across the inlet (refinement near the orifice)", rule=r.at_least(1))
    refine_distance: float = key(0.03, unit="m", doc="distance from the inlet over which cells grow to d_m",
                                 rule=r.positive())
    mirror_mesh: bool = key(False, doc="pseudo-2D slot: mesh the half x > 0 and take its mirror image for x < 0, so "
                            "that the mesh is symmetric about the axis node for node (gmsh's own meshes are not: "
                            "at zhao2008-slot's d_m/d_p = 4 their asymmetry picks the wall the CFD-DEM jet attaches "
                            "to, docs/runs/zhao2008-slot-dem-attachment)")
    dt_gas: float = key(1e-4, unit="s", doc="gas (and TFM) time step, the upper bound when adaptive",
                        rule=r.positive())
    dt_dem: float = key(5e-5, unit="s", doc="DEM time step", rule=r.positive())
    cfl: float = key(1.0, doc="CFD-DEM: largest gas CFL number max |u_g| dt / h (h the longest edge of a cell; the TFM's bound is "
                     "numerics.tfm_cfl): "
                     "each gas step spans the most whole DEM steps, at most dt_gas / dt_dem, that keep it; a step "
                     "above it is taken again with fewer, and where even one DEM step exceeds it the run stops "
                     "(exit 1, one line; the state before that step is checkpointed, --resume may raise it). "
                     "1: the gas crosses at most a cell per step (zhao2008-slot reaches 2.4 at dt_gas = 1e-4 s "
                     "while its jet opens the bed; there 2.5 instead of 1 costs 1.5x less CPU time, with the spout "
                     "1.8 % slower and 4 % wider, beyond their errors, and the fountain unchanged: "
                     "docs/runs/zhao2008-slot-reference)", rule=r.positive())
    end_time: float = key(2.0, unit="s", doc="simulated time", rule=r.positive())
    average_start: float = key(1.0, unit="s", doc="start of the time-averaging window", rule=r.non_negative())
    average_end: Optional[float] = key(None, unit="s", doc="end of the averaging window (default end_time)",
                                       rule=r.positive())
    gas_element: str = key("P2-P1", doc="CFD-DEM gas elements: 'P2-P1' (Taylor-Hood) or 'P1-P1' (about 3x "
                           "cheaper, but its pressure modes imprint a cell-scale pattern on dense beds: for tests)",
                           rule=r.one_of("P1-P1", "P2-P1"))
    tfm_element: str = key("P1-P1", doc="TFM velocity-pressure elements: 'P1-P1' (equal order, PSPG-stabilised, "
                           "tfm/pressure_stabilisation.py) or 'P2-P1' (Taylor-Hood, about 5x the cost per step)",
                           rule=r.one_of("P1-P1", "P2-P1"))
    tfm_gas_advection: str = key("supg", doc="TFM stabilisation of the gas advection: 'supg' (streamline "
                                 "upwind Petrov-Galerkin, consistent, tfm/coupled_forms.py) or 'upwind-viscosity' "
                                 "(isotropic artificial viscosity alpha_g rho_g |u| h / 4, the default until "
                                 "2026-12-17)", rule=r.one_of("upwind-viscosity", "supg"))
    tfm_solids_advection: str = key("upwind-viscosity", doc="TFM stabilisation of the solids advection: "
                                    "'upwind-viscosity' (isotropic alpha_s rho_s |u_s| h / 4; written to result.nc "
                                    "as solids_viscosity_artificial), 'supg' (consistent, but alone not stable "
                                    "for the dilute solids of a jet) or 'supg-dilute-viscosity' (SUPG where "
                                    "alpha_s >= 0.12, blended into the upwind viscosity below: docs/tfm.md)", rule=r.one_of("upwind-viscosity", "supg", "supg-dilute-viscosity"))
    tfm_solids_transport: str = key("muscl", doc="TFM solids-fraction transport: 'muscl' (the default since "
                                    "2026-12-18: limited linear reconstruction, vertex-based Barth-Jespersen limiter, "
                                    "lagged slopes; bounded, second order where smooth; serial or MPI) or 'upwind' "
                                    "(first order, DG0)", rule=r.one_of("upwind", "muscl"))
    tfm_dt: Optional[float] = key(None, unit="s", doc="TFM time step (its upper bound: failed steps are cut); "
                                  "default numerics.dt_gas. The coupled TFM step is implicit, so it may exceed "
                                  "the CFD-DEM gas step", rule=r.positive())
    tfm_pspg_tau: str = key("transient", doc="TFM P1-P1 pressure stabilisation parameter: 'transient' "
                            "(alpha rho/dt in it; the discrete problem changes with dt) or 'steady' "
                            "(2 alpha rho |u_g|/h instead, free of dt; tfm/pressure_stabilisation.py, docs/tfm.md)",
                            rule=r.one_of("transient", "steady"))
    tfm_solids_convection: str = key("advective", doc="TFM form of the solids momentum's convection: "
                                     "'advective' (alpha_s rho_s (grad u_s) u_s) or 'skew-symmetric' (with half the "
                                     "solids continuity residual times u_s added, integrated by parts: no kinetic "
                                     "energy from the convection however alpha_s jumps between cells; "
                                     "tfm/phase_momentum.py, docs/tfm.md)",
                                     rule=r.one_of("advective", "skew-symmetric"))
    tfm_initial_guess: str = key("extrapolated", doc="TFM: Newton's first iterate of each step: "
                                 "'extrapolated' (the last state carried on at the last step's rate of change, "
                                 "solids fraction clipped to [0, packing limit], taken when its residual is the "
                                 "smaller; 2.07 against 2.37 Newton iterations per step over zhao2008-slot's 2 s) "
                                 "or 'last-step' (the last state). Changes "
                                 "the work of a step, not its converged state (to the Newton tolerance)",
                                 rule=r.one_of("extrapolated", "last-step"))
    tfm_cfl: float = key(20.0, doc="TFM: largest gas CFL number max |u_g| dt / h a step may start with (h "
                         "the cell diameter, u_g of the last step): dt is cut below numerics.tfm_dt where the jet "
                         "needs it, and the run stops (exit 1, one line) if that would be below the failed-step "
                         "floor. The implicit step is stable beyond 1; the bound keeps the jet's time "
                         "resolution (the zhao2008-slot runs reach 9.8 / 12.2 at d_m/d_p = 5 / 4 at dt 5e-4 s; "
                         "at dt 1e-2 s, CFL above 100, it gave five times the pressure drop)", rule=r.positive())
    tfm_initial_fraction: float = key(0.65, doc="TFM: solids fraction patched below bed_height at t = 0",
                                      rule=r.open_interval(0.0, 0.74))


@dataclass(frozen=True)
class Outputs:
    grid_spacing: float = key(0.004, unit="m", doc="spacing of the averaging grid shared by both models",
                              rule=r.positive())
    snapshot_interval: float = key(0.05, unit="s", doc="interval of field and particle snapshots",
                                   rule=r.positive())
    checkpoint_interval: float = key(0.1, unit="s", doc="interval of restart checkpoints", rule=r.positive())
    batch_interval: float = key(0.1, unit="s", doc="length of the batches the averaging window is cut into; the "
                                "scatter of their means gives the standard error of every averaged field and "
                                "figure (studies/outputs/uncertainty.py); batches should outlast the flow's correlation "
                                "time (result.nc gives the lag-1 correlation of their pressure-drop means)",
                                rule=r.positive())
    particles_vtk: bool = key(True, doc="write particle snapshots as VTK (DEM)")
    fields_xdmf: bool = key(True, doc="write field snapshots as XDMF")


SECTIONS = {
    "scene": SceneInfo, "geometry": Geometry, "gas": Gas, "particles": Particles, "walls": Walls,
    "operating": Operating, "numerics": Numerics, "outputs": Outputs,
}


@dataclass(frozen=True)
class Scene:
    scene: SceneInfo
    geometry: Geometry
    gas: Gas
    particles: Particles
    walls: Walls
    operating: Operating
    numerics: Numerics
    outputs: Outputs
    effects: dict          # name -> effects.Chosen
    raw: dict              # the resolved TOML table (overrides applied), for provenance

    @property
    def name(self):
        return self.scene.name

    @property
    def average_end(self):
        return self.numerics.average_end if self.numerics.average_end is not None else self.numerics.end_time


def shipped_scenes() -> dict:
    """{name: path} of the scene files shipped in the package (scenes/*.toml)."""
    root = importlib.resources.files("scenes")
    return {p.name[:-5]: p for p in root.iterdir() if p.name.endswith(".toml")}


def read_scene_text(ref: str) -> str:
    """The TOML text of a scene given as a file path or as the name of a shipped scene."""
    path = pathlib.Path(ref)
    if path.is_file():
        return path.read_text()
    shipped = shipped_scenes()
    if ref in shipped:
        return shipped[ref].read_text()
    raise SceneError("SCENE", "no such file and no shipped scene of that name (shipped: "
                     + ", ".join(sorted(shipped)) + ")", ref)


def load_scene(ref: str, overrides=(), models=None) -> Scene:
    """Read, override and validate a scene. `models` restricts the model-specific checks."""
    try:
        table = tomllib.loads(read_scene_text(ref))
    except tomllib.TOMLDecodeError as exc:
        raise SceneError("SCENE", f"is not valid TOML: {exc}") from None
    table = apply_overrides(table, overrides)
    return scene_from_table(table, models)


def scene_from_table(table: dict, models=None) -> Scene:
    for name in table:
        if name not in SECTIONS and name != "effects":
            raise SceneError(name, "unknown section (known: " + ", ".join([*SECTIONS, "effects"]) + ")")
    parts = {name: parse_section(cls, table.get(name, {}), name) for name, cls in SECTIONS.items()}
    models = tuple(models) if models is not None else tuple(parts["scene"].models)
    effects = resolve(REGISTRY, table.get("effects", {}), models)
    scene = Scene(**parts, effects=effects, raw=table)
    from .scene_rules import check_scene  # cross-key rules need the whole scene
    check_scene(scene, models)
    return scene


def replace(scene: Scene, section: str, **values) -> Scene:
    """A copy of `scene` with keys of one section replaced (re-validated), e.g. for sweeps."""
    table = {k: dict(v) if isinstance(v, dict) else v for k, v in scene.raw.items()}
    table.setdefault(section, {}).update(values)
    return scene_from_table(table, scene.scene.models)
