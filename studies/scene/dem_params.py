"""From a scene to the DEM layer's typed parameters: contact law, friction, rolling, cohesion.

Only the effects the scene switched on are built; the rest stay None and are not compiled into
the particle kernel.
"""
import math

from dem import params as dp

from .effects import for_model


CONTACT_LAWS = {"contact-linear": dp.LinearSpringDashpot, "contact-hooke": dp.GranularHooke,
                "contact-hertz-mindlin": dp.HertzMindlin}
"""Contact effect of studies/scene/effect_catalog.py -> its dem.params law (the law's module: dem.contact_laws);
each effect's parameters are the dataclass's keyword arguments."""


def contact_law(effects):
    """The chosen contact effect as a dem.params contact law."""
    for name, law in CONTACT_LAWS.items():
        if name in effects:
            return law(**effects[name].values)
    return None


def friction_law(effects):
    if "friction-coulomb" in effects:
        v = effects["friction-coulomb"].values
        return dp.CoulombFriction(mu=v["mu"], mu_wall=v["mu_wall"])
    if "friction-dshf" in effects:
        return dp.FrictionDSHF(**effects["friction-dshf"].values)
    return None


def rolling_law(effects):
    if "rolling-friction" in effects:
        v = effects["rolling-friction"].values
        return dp.RollingFriction(mu_r=v["mu_r"], mu_r_wall=v["mu_r_wall"])
    return None


def cohesion_law(effects, diameter):
    """Liquid bridge: the scene gives the contact angle in degrees and the bridge volume as a
    fraction of one particle's volume; the DEM takes radians and m3."""
    if "cohesion-liquid-bridge" in effects:
        v = effects["cohesion-liquid-bridge"].values
        return dp.LiquidBridge(surface_tension=v["surface_tension"], contact_angle=math.radians(v["contact_angle"]),
                               bridge_volume=v["bridge_volume"] * math.pi * diameter ** 3 / 6.0)
    return None


def dem_laws(scene) -> dict:
    """Keyword arguments of dem.params.DEMConfig that come from the scene's effects and numerics."""
    effects = for_model(scene.effects, "dem")
    return dict(contact=contact_law(effects), friction=friction_law(effects), rolling=rolling_law(effects),
                cohesion=cohesion_law(effects, scene.particles.diameter),
                rotation="particle-rotation" in effects, dt=scene.numerics.dt_dem,
                gravity=(0.0, 0.0, -9.81))


def time_step_info(scene):
    """The DEM layer's critical time of the scene's contact law for two equal particles and the
    step as a fraction of it (dem.timestep.critical_time_step), or None without a contact law."""
    import numpy as np
    from dem.timestep import critical_time_step
    laws = dem_laws(scene)
    if laws["contact"] is None:
        return None
    return critical_time_step(dp.DEMConfig(radii=np.full(2, 0.5 * scene.particles.diameter),
                                           density=scene.particles.density, **laws))
