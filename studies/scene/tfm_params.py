"""From a scene to the TFM engine's typed parameters (tfm.params.TFMParams); the engine reads no scenes.

Only the scene's TFM effects (studies.scene.effects.for_model) are built, each into its tfm.params object
with the parameters the scene gave (defaults of studies/scene/effect_catalog.py filled in):

  group (effect_catalog)   scene effect                        tfm.params
  drag                     drag-gidaspow, -ergun, ...          Closures.drag (coupling.closures.drag.DRAG_LAWS)
  granular-temperature     granular-temperature-pde            GranularTemperaturePDE (tfm.granular_energy_step)
                           granular-temperature-algebraic      GranularTemperatureAlgebraic
  radial-distribution      radial-distribution-lun             Closures.radial_distribution
  solids-pressure          solids-pressure-lun                 Closures.solids_pressure
  granular-viscosity       viscosity-syamlal-obrien, -gidaspow Closures.granular_viscosity
  bulk-viscosity           bulk-viscosity-lun (or none)        Closures.bulk_viscosity
  frictional-viscosity     frictional-viscosity-schaeffer,     FrictionalViscositySchaeffer,
                           -srivastava-sundaresan              FrictionalViscositySrivastavaSundaresan (or None)
  frictional-pressure      frictional-pressure-ktgf,           FrictionalPressureKTGF,
                           frictional-pressure                 FrictionalPressureJohnsonJackson (or None)
  solids-wall              wall-johnson-jackson(-li-benyahia), WallJohnsonJackson(LiBenyahia), WallNoSlip,
                           wall-solids-no-slip, -free-slip     WallFreeSlip
  gas-turbulence           turbulence-k-epsilon (or none)      GasKEpsilon (coupling.turbulence.gas_model; or None)

and the rest of the scene as (seed 001 Table 2 for zhao2008-slot):

  particles.diameter, density, restitution, packing_limit -> Particles(d, rho_s, e_ss, alpha_max)
  gas.density, viscosity                                  -> Gas(rho_g, mu_g)
  operating.inlet_velocity, ramp_time                     -> Inlet(velocity, ramp_time): u_in(t) ramped linearly
  numerics.tfm_dt (or dt_gas), end_time, tfm_cfl          -> TimeStepping(dt, t_end, dt_min = DT_MIN_FRACTION dt,
                                                             cfl_max)
  numerics.tfm_initial_fraction, static bed height H0     -> initial_alpha_s, bed_height (patched bed, seed 001)
  numerics.tfm_element                                    -> element ('P1-P1' or 'P2-P1')
  numerics.tfm_gas_advection, tfm_solids_advection       -> gas_advection, solids_advection ('supg' or
                                                             'upwind-viscosity')
  numerics.tfm_solids_transport                           -> solids_transport ('upwind' or 'muscl')
  walls.front_back, geometry.depth                        -> front_back_gap (D, or None without those walls)
  walls.front_back_gas (auto: walls.gas decides)          -> front_back_gas (their gas friction, or None)
  walls.gas                                               -> the TFMSolver option gas_wall

operating.outlet_pressure is a constant gauge offset of an incompressible gas: the engine keeps
p = 0 at the outlet and studies.runs.run_tfm adds the offset to the pressure field it writes, as the
CFD-DEM side does. numerics.cfl is not used: the coupled step is implicit and its dt adapts by
cutting failed steps (tfm.solver), not by a CFL number. H0 is particles.bed_height, or derived from
particles.count at particles.static_fraction (studies.scene.derived, as `spoutbed check` prints it).

What the engine cannot do is refused here, before any meshing, as studies.errors.NotAvailable
(exit 3) naming the scene key: geometries other than the planar pseudo-2D slot and the axisymmetric
conical bed (geometry.kind '3d'), drag laws without a definition in coupling.closures.drag. Nothing is ever
replaced silently. Values the engine rejects (e.g. an initial fraction
above the packing limit) are SceneErrors naming the scene key.
"""
from __future__ import annotations

from coupling.closures.drag import DRAG_LAWS
from tfm import params as tp

from .effects import for_model
from ..errors import NotAvailable, SceneError

DT_MIN_FRACTION = 1e-3
"""The smallest dt a failed step may be cut to, as a fraction of numerics.dt_gas (ten halvings)."""

COORDINATES = {"pseudo2d": "planar", "axisymmetric": "axisymmetric"}
"""geometry.kind -> the coordinates (tfm.params.TFMParams.coordinates) of the 2D coupled solver
(tfm.solver.TFMSolver) that runs it: the slot's plane, the conical bed's (r, z) half plane."""

_KEYS = {
    ("Particles", "d"): "particles.diameter", ("Particles", "rho_s"): "particles.density",
    ("Particles", "e_ss"): "particles.restitution", ("Particles", "alpha_max"): "particles.packing_limit",
    ("Gas", "rho_g"): "gas.density", ("Gas", "mu_g"): "gas.viscosity",
    ("Inlet", "velocity"): "operating.inlet_velocity", ("Inlet", "ramp_time"): "operating.ramp_time",
    ("Inlet", "schedule"): "operating.inlet_schedule",
    ("TimeStepping", "dt"): "numerics.tfm_dt", ("TimeStepping", "t_end"): "numerics.end_time",
    ("TimeStepping", "dt_min"): "numerics.tfm_dt", ("TimeStepping", "cfl_max"): "numerics.tfm_cfl",
    ("TimeStepping", "initial_guess"): "numerics.tfm_initial_guess",
    ("TFMParams", "initial_alpha_s"): "numerics.tfm_initial_fraction",
    ("TFMParams", "bed_height"): "particles.bed_height", ("TFMParams", "element"): "numerics.tfm_element",
    ("TFMParams", "gas_advection"): "numerics.tfm_gas_advection",
    ("TFMParams", "solids_advection"): "numerics.tfm_solids_advection",
    ("TFMParams", "solids_transport"): "numerics.tfm_solids_transport",
    ("TFMParams", "pspg_tau"): "numerics.tfm_pspg_tau",
    ("TFMParams", "solids_convection"): "numerics.tfm_solids_convection",
    ("TFMParams", "front_back_gap"): "geometry.depth", ("TFMParams", "front_back_gas"): "walls.front_back_gas",
    ("Closures", "frictional_viscosity"): "effects.frictional-viscosity-schaeffer",
}
"""(class, field) of a tfm.params parameter -> the scene key it comes from. A field of an effect's
class (one with an ``effect`` name) is effects.EFFECT.FIELD; any other field of Closures is the
effects table (scene_key)."""


FRICTIONAL_PRESSURES = {"frictional-pressure": tp.FrictionalPressureJohnsonJackson,
                        "frictional-pressure-ktgf": tp.FrictionalPressureKTGF}
FRICTIONAL_VISCOSITIES = {"frictional-viscosity-schaeffer": tp.FrictionalViscositySchaeffer,
                          "frictional-viscosity-srivastava-sundaresan": tp.FrictionalViscositySrivastavaSundaresan}


def scene_key(owner, field, effect=None):
    """The scene key of tfm.params parameter ``owner.field`` (a TFMParameterError's owner, field and
    effect), or None."""
    if (owner, field) in _KEYS:
        return _KEYS[owner, field]
    if effect is not None:
        return f"effects.{effect}.{field}"
    return "effects" if owner == "Closures" else None


def scene_key_of(field):
    """The scene key of an engine parameter named "Class.field" (tfm.params, as TFMStepError names it), or None."""
    owner, _, name = field.partition(".")
    return scene_key(owner, name, getattr(getattr(tp, owner, None), "effect", None))


def _built(make):
    """make() with a TFMParameterError turned into a SceneError naming the scene key of its field."""
    try:
        return make()
    except tp.TFMParameterError as exc:
        key = scene_key(exc.owner, exc.field, exc.effect) or "scene"
        raise SceneError(key, f"{exc.detail} (tfm.params {exc.owner}.{exc.field})") from None


def _in_group(effects, group):
    """The chosen effect of ``group`` (studies.scene.effects.Chosen) or None."""
    return next((c for c in effects.values() if c.effect.group == group), None)


def check_geometry(scene):
    """NotAvailable unless the 2D coupled solver can mesh-and-run the scene's geometry."""
    g = scene.geometry
    if g.kind not in COORDINATES:
        raise NotAvailable(f"geometry.kind = '{g.kind}': the TFM runs 2D meshes only so far (geometry.kind "
                           f"'pseudo2d' of the slot family, 'axisymmetric' of the conical one); the 3D forms "
                           f"of tfm/ have not landed. Nothing was written")


def closures(scene) -> tp.Closures:
    """tp.Closures of the scene's TFM effects (module docstring); NotAvailable for what the engine lacks."""
    effects = for_model(scene.effects, "tfm")
    drag = _in_group(effects, "drag")
    if drag.name not in DRAG_LAWS:
        raise NotAvailable(f"effects.{drag.name}: no definition in coupling.closures.drag (known: "
                           f"{', '.join(DRAG_LAWS)}). Nothing was written")
    viscosity = _in_group(effects, "frictional-viscosity")
    pressure = _in_group(effects, "frictional-pressure")
    if viscosity is not None and pressure is None:
        raise SceneError(f"effects.{viscosity.name}", "requires a frictional-pressure effect in "
                         "the TFM (the frictional viscosity scales with p_fr)")
    if viscosity is not None and viscosity["friction_packing_limit"] != pressure["friction_packing_limit"]:
        raise SceneError(f"effects.{viscosity.name}.friction_packing_limit",
                         f"must equal effects.{pressure.name}.friction_packing_limit "
                         f"({pressure['friction_packing_limit']})", viscosity["friction_packing_limit"])
    bulk = _in_group(effects, "bulk-viscosity")
    return _built(lambda: tp.Closures(
        drag=drag.name,
        granular_temperature=tp.GranularTemperaturePDE() if "granular-temperature-pde" in effects
        else tp.GranularTemperatureAlgebraic(),
        radial_distribution=_in_group(effects, "radial-distribution").name,
        solids_pressure=_in_group(effects, "solids-pressure").name,
        granular_viscosity=_in_group(effects, "granular-viscosity").name,
        bulk_viscosity=bulk.name if bulk is not None else None,
        frictional_viscosity=_built(lambda: FRICTIONAL_VISCOSITIES[viscosity.name](**viscosity.values))
        if viscosity is not None else None,
        frictional_pressure=_built(lambda: FRICTIONAL_PRESSURES[pressure.name](**pressure.values))
        if pressure is not None else None))


def solids_wall(scene) -> tp.SolidsWall:
    """The solids wall condition of the scene's solids-wall effect.

    The Johnson-Jackson wall enters the solids momentum through its shear and, with the transported
    granular temperature, the granular energy through its flux (restitution_wall); with the
    algebraic balance there is no energy equation and only the shear acts."""
    wall = _in_group(for_model(scene.effects, "tfm"), "solids-wall")
    if wall.name == "wall-johnson-jackson":
        return _built(lambda: tp.WallJohnsonJackson(**wall.values))
    if wall.name == "wall-johnson-jackson-li-benyahia":
        return _built(lambda: tp.WallJohnsonJacksonLiBenyahia(**wall.values))
    return {"wall-solids-no-slip": tp.WallNoSlip, "wall-solids-free-slip": tp.WallFreeSlip}[wall.name]()


def gas_turbulence(scene, engine="tfm"):
    """tp.GasKEpsilon of the scene's turbulence-k-epsilon effect for ``engine`` ("tfm" or "dem": the
    two gases share the effect), or None (laminar gas)."""
    model = _in_group(for_model(scene.effects, engine), "gas-turbulence")
    return None if model is None else _built(lambda: tp.GasKEpsilon(**model.values))


def static_bed_height(scene) -> float:
    """H0: particles.bed_height, else derived from particles.count (studies.scene.derived, as `spoutbed check`)."""
    if scene.particles.bed_height is not None:
        return scene.particles.bed_height
    from .derived import bed_height_for
    return bed_height_for(scene, scene.particles.count, scene.particles.static_fraction)


def tfm_dt(scene) -> float:
    """numerics.tfm_dt, or numerics.dt_gas when the scene gives none."""
    n = scene.numerics
    return n.tfm_dt if n.tfm_dt is not None else n.dt_gas


def front_back_gap(scene):
    """geometry.depth when the slot has front and back walls (walls.front_back), else None."""
    return scene.geometry.depth if scene.walls.front_back else None


def front_back_gas(scene):
    """The gas's friction on the front and back walls (coupling.closures.front_back_gas), for both
    models: walls.front_back_gas, where 'auto' is 'turbulent' (Dean's channel friction) with the
    k-epsilon gas's wall functions (walls.gas = "wall-function") and 'laminar' (the Hele-Shaw cell)
    otherwise; None for 'none' or a slot without those walls."""
    law = scene.walls.front_back_gas
    if not scene.walls.front_back or law == "none":
        return None
    if law == "auto":
        return "turbulent" if scene.walls.gas == "wall-function" else "laminar"
    return law


def tfm_params(scene) -> tp.TFMParams:
    """The scene as tp.TFMParams (module docstring); NotAvailable or SceneError before any meshing."""
    check_geometry(scene)
    c = closures(scene)
    wall = solids_wall(scene)
    p, g, op, n = scene.particles, scene.gas, scene.operating, scene.numerics
    particles = _built(lambda: tp.Particles(d=p.diameter, rho_s=p.density, e_ss=p.restitution,
                                            alpha_max=p.packing_limit))
    gas = _built(lambda: tp.Gas(rho_g=g.density, mu_g=g.viscosity))
    inlet = _built(lambda: tp.Inlet(velocity=op.inlet_velocity, ramp_time=op.ramp_time,
                                     schedule=tuple(tuple(p) for p in op.inlet_schedule)))
    dt = tfm_dt(scene)
    time = _built(lambda: tp.TimeStepping(dt=dt, t_end=n.end_time, dt_min=DT_MIN_FRACTION * dt,
                                          cfl_max=n.tfm_cfl, initial_guess=n.tfm_initial_guess))
    return _built(lambda: tp.TFMParams(particles=particles, gas=gas, closures=c, solids_wall=wall, inlet=inlet,
                                       time=time, initial_alpha_s=n.tfm_initial_fraction, element=n.tfm_element,
                                       gas_advection=n.tfm_gas_advection,
                                       solids_advection=n.tfm_solids_advection, pspg_tau=n.tfm_pspg_tau,
                                       solids_convection=n.tfm_solids_convection,
                                       solids_transport=n.tfm_solids_transport,
                                       front_back_gap=front_back_gap(scene), front_back_gas=front_back_gas(scene),
                                       gas_turbulence=gas_turbulence(scene),
                                       coordinates=COORDINATES[scene.geometry.kind],
                                       bed_height=static_bed_height(scene)))
