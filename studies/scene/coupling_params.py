"""From a scene to the coupling layer's typed parameters (coupling.params): gas, void fraction,
interphase forces, drag law and DEM sub-steps per gas step.

numerics.cfl bounds the gas CFL: each gas step spans the most DEM sub-steps, at most
numerics.dt_gas / numerics.dt_dem, that keep it (coupling.cfl_bound).

Only the effects the scene switched on are built: Saffman lift, Magnus and rotational drag stay
off (not compiled, coupling.interphase_forces) unless the scene names them, and so does the
k-epsilon gas (turbulence-k-epsilon, coupling.turbulence.gas_model); coarse-graining, when on,
gives the drag kernel its factor (coupling.momentum_exchange).
"""
from coupling.params import CouplingParams, GasParams, InterphaseFlags, VoidFractionParams

from .dem_params import coarse_graining
from .tfm_params import front_back_gas, gas_turbulence
from .effect_catalog import REGISTRY
from .effects import for_model
from ..errors import NotAvailable, SceneError

GRAVITY = 9.81  # m/s2, along -z (dem_params uses the same value)


def substeps(scene) -> int:
    """DEM steps per gas step: numerics.dt_gas / numerics.dt_dem, which must be a whole number."""
    n = scene.numerics
    ratio = n.dt_gas / n.dt_dem
    if abs(ratio - round(ratio)) > 1e-6 * ratio or round(ratio) < 1:
        raise SceneError("numerics.dt_gas", f"must be a whole multiple (>= 1) of numerics.dt_dem = {n.dt_dem:g} s",
                         n.dt_gas)
    return int(round(ratio))


def gas_model(effects) -> str:
    """'A' (vans-model-a, the default) or 'B' (vans-model-b)."""
    return "B" if "vans-model-b" in effects else "A"


def void_fraction_params(effects, diameter) -> VoidFractionParams:
    """Centre counts or the Helmholtz-smoothed field (its catalog defaults when the scene names neither); the
    scene gives the filter length in d_p (the scene form of VoidFractionParams.filter_length)."""
    if "void-fraction-centres" in effects:
        return VoidFractionParams("centres", filter_length=diameter, clip_min=effects["void-fraction-centres"]["clip_min"])
    v = effects["void-fraction-smoothed"].values if "void-fraction-smoothed" in effects else {
        p.name: p.default for p in REGISTRY.effects["void-fraction-smoothed"].params}
    return VoidFractionParams("smoothed", filter_length=v["length"] * diameter, clip_min=v["clip_min"])


def drag_law(effects) -> str:
    names = [n for n, c in effects.items() if c.effect.group == "drag"]
    return names[0] if names else "drag-gidaspow"


def coupling_params(scene) -> CouplingParams:
    """The CFD-DEM loop parameters of a pseudo-2D slot scene (the gas solver is planar 2D)."""
    g = scene.geometry
    if g.family != "slot" or g.kind != "pseudo2d":
        raise NotAvailable(f"CFD-DEM of a {g.family} bed of kind '{g.kind}' needs an axisymmetric or 3D gas "
                           "solver; the gas of coupling.gas_vans is planar 2D (pseudo-2D slot beds only); "
                           "nothing was written")
    effects = for_model(scene.effects, "dem")
    model = gas_model(effects)
    gas = GasParams(rho_g=scene.gas.density, mu_g=scene.gas.viscosity, model=model,
                    inlet_velocity=scene.operating.inlet_velocity, ramp_time=scene.operating.ramp_time,
                    inlet_schedule=tuple(tuple(p) for p in scene.operating.inlet_schedule),
                    wall=scene.walls.gas, depth=g.depth, gravity=GRAVITY, dt=scene.numerics.dt_gas,
                    degree=2 if scene.numerics.gas_element == "P2-P1" else 1,
                    turbulence=gas_turbulence(scene, "dem"),
                    front_back_gas=front_back_gas(scene))
    forces = InterphaseFlags.for_model(model, saffman="lift-saffman" in effects, magnus="magnus" in effects,
                                       rotational_drag="rotational-drag" in effects)
    grain = coarse_graining(effects)
    return CouplingParams(drag=drag_law(effects), substeps=substeps(scene), gas=gas,
                          void_fraction=void_fraction_params(effects, scene.particles.diameter), forces=forces,
                          cfl_max=scene.numerics.cfl, coarse_graining=None if grain is None else grain.factor)
