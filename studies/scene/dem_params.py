"""From a scene to the DEM layer's typed parameters: contact law, friction, rolling, cohesion.

Only the effects the scene switched on are built; the rest stay None and are not compiled into
the particle kernel. Each effect's parameters are its dem.params class's declared fields; a value the
class refuses (a rule across fields, such as friction-dshf's v_limit >= v_glide) is a SceneError
naming effects.EFFECT.FIELD, from the field the engine's error carries.
"""
import math

from dem import coarse_graining as cg
from dem import params as dp
from meshes.parameter_fields import ParameterError

from ..errors import SceneError
from .effects import for_model


CONTACT_LAWS = {"contact-linear": dp.LinearSpringDashpot, "contact-hooke": dp.GranularHooke,
                "contact-hertz-mindlin": dp.HertzMindlin}
"""Contact effect of studies/scene/effect_catalog.py -> its dem.params law (the law's module: dem.contact_laws);
each effect's parameters are the dataclass's keyword arguments."""


def built(law, **values):
    """law(**values), a ParameterError of an effect's field turned into a SceneError naming its key."""
    try:
        return law(**values)
    except ParameterError as exc:
        if exc.effect is None:
            raise
        key = f"effects.{exc.effect}.{exc.field}"
        raise SceneError(key, f"{exc.detail} (dem.params {exc.owner}.{exc.field})") from None


def contact_law(effects):
    """The chosen contact effect as a dem.params contact law."""
    for name, law in CONTACT_LAWS.items():
        if name in effects:
            return built(law, **effects[name].values)
    return None


def friction_law(effects):
    for law in (dp.CoulombFriction, dp.FrictionDSHF):
        if law.effect in effects:
            return built(law, **effects[law.effect].values)
    return None


def rolling_law(effects):
    if dp.RollingFriction.effect in effects:
        return built(dp.RollingFriction, **effects[dp.RollingFriction.effect].values)
    return None


def cohesion_law(effects, diameter):
    """Liquid bridge: the scene gives the bridge volume as a fraction of one particle's volume; the
    DEM takes m3."""
    if "cohesion-liquid-bridge" in effects:
        v = effects["cohesion-liquid-bridge"].values
        return built(dp.LiquidBridge, surface_tension=v["surface_tension"], contact_angle=v["contact_angle"],
                     bridge_volume=v["bridge_volume"] * math.pi * diameter ** 3 / 6.0)
    return None


def coarse_graining(effects):
    """The coarse-graining effect as a dem.coarse_graining.CoarseGraining, or None when off; an effect
    it does not scale beside it is a SceneError naming effects.coarse-graining."""
    if cg.CoarseGraining.effect not in effects:
        return None
    refused = cg.refused_combinations(effects)
    if refused:
        raise SceneError(f"effects.{cg.CoarseGraining.effect}", "cannot be combined with " + ", ".join(refused)
                         + " (not scaled to parcels: dem.coarse_graining)")
    return built(cg.CoarseGraining, **effects[cg.CoarseGraining.effect].values)


def parcel_diameter(scene) -> float:
    """The DEM's particle diameter: the scene's, or the parcels' s d under coarse-graining."""
    grain = coarse_graining(for_model(scene.effects, "dem"))
    d = scene.particles.diameter
    return d if grain is None else cg.parcel_diameter(d, grain.factor)


def dem_laws(scene) -> dict:
    """Keyword arguments of dem.params.DEMConfig that come from the scene's effects and numerics (the
    contact law scaled to the parcels under coarse-graining, dem.coarse_graining.scaled_contact)."""
    effects = for_model(scene.effects, "dem")
    grain = coarse_graining(effects)
    contact = contact_law(effects)
    if grain is not None and contact is not None:
        contact = cg.scaled_contact(contact, grain.factor, scene.particles.diameter)
    return dict(contact=contact, friction=friction_law(effects), rolling=rolling_law(effects),
                cohesion=cohesion_law(effects, scene.particles.diameter),
                rotation="particle-rotation" in effects, dt=scene.numerics.dt_dem,
                gravity=(0.0, 0.0, -9.81))


def time_step_info(scene):
    """The DEM layer's critical time of the scene's contact law for two equal particles (parcels) and the
    step as a fraction of it (dem.timestep.critical_time_step), or None without a contact law."""
    import numpy as np
    from dem.timestep import critical_time_step
    laws = dem_laws(scene)
    if laws["contact"] is None:
        return None
    return critical_time_step(dp.DEMConfig(radii=np.full(2, 0.5 * parcel_diameter(scene)),
                                           density=scene.particles.density, **laws))
