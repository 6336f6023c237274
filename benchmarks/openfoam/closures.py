"""The scene's TFM closures as OpenFOAM v1912 twoPhaseEulerFoam entries, and where the two differ.

Mapping (the scene's effects as studies.scene.tfm_params resolves them for the project's TFM):

  scene (tfm.params)                       OpenFOAM v1912
  drag-gidaspow / -ergun / -wen-yu         drag GidaspowErgunWenYu / Ergun / WenYu (swarmCorrection none)
  viscosity-syamlal-obrien / -gidaspow     kineticTheory viscosityModel Syamlal / Gidaspow
  conductivity syamlal / gidaspow          conductivityModel Syamlal / Gidaspow
  radial-distribution-lun                  radialModel SinclairJackson (the same g0 = 1/(1 - (a/a_max)^1/3))
  solids-pressure-lun                      granularPressureModel Lun
  bulk-viscosity-lun                       kineticTheory's own lambda (Lun et al. 1984), always on
  granular-temperature-pde / -algebraic    equilibrium off / on
  frictional-viscosity-schaeffer +         frictionalStressModel JohnsonJacksonSchaeffer: Schaeffer's viscosity
    frictional-pressure(-ktgf)               with phi, Johnson-Jackson's p_fr with alphaMinFriction
  wall-johnson-jackson                     JohnsonJacksonParticleSlip / JohnsonJacksonParticleTheta walls
  wall-johnson-jackson-li-benyahia         the same with its zero-slip specularity phi_0 (listed as a difference)
  wall-solids-no-slip / -free-slip         noSlip / slip for U.particles, zeroGradient Theta
  particles.packing_limit, restitution     alphaMax, e

`differences(scene)` lists, one line each, what the OpenFOAM case cannot reproduce: the front and
back wall friction of the pseudo-2D model (a one-cell-deep case with empty patches has none), a
frictional pressure other than Johnson-Jackson's (v1912 has no kinetic-theory-based p_fr), a
compressible gas, and the rest found for the scene. Drag laws v1912 lacks are refused (SceneError).
"""
from __future__ import annotations

from studies.errors import SceneError
from tfm.closures.johnson_jackson_wall import li_benyahia_k, li_benyahia_phi0

from . import turbulence

DRAG = {"drag-gidaspow": "GidaspowErgunWenYu", "drag-ergun": "Ergun", "drag-wen-yu": "WenYu"}
VISCOSITY = {"viscosity-syamlal-obrien": "Syamlal", "viscosity-gidaspow": "Gidaspow"}
CONDUCTIVITY = {"syamlal": "Syamlal", "gidaspow": "Gidaspow"}
RADIAL = {"radial-distribution-lun": "SinclairJackson"}
PRESSURE = {"solids-pressure-lun": "Lun"}
JJ_DEFAULTS = {"Fr": 0.05, "eta": 2.0, "p": 5.0, "alphaDeltaMin": 0.05}
"""Johnson-Jackson frictional pressure coefficients when the scene's p_fr is not Johnson-Jackson's
(Fr in Pa; the values of OpenFOAM's fluidisedBed tutorial and of effect frictional-pressure)."""
RESIDUAL_ALPHA = 1e-4


def params_of(scene):
    """The project's TFM parameters of the scene (studies.scene.tfm_params: the TFM's own refusals)."""
    from studies.scene.tfm_params import tfm_params
    return tfm_params(scene)


def drag_entry(params) -> dict:
    """phaseProperties drag entry of the scene's drag law; SceneError for a law v1912 lacks."""
    law = params.closures.drag
    if law not in DRAG:
        raise SceneError(f"effects.{law}", "has no OpenFOAM v1912 drag model here (the peer knows "
                         + ", ".join(DRAG) + ")")
    return {"type": DRAG[law], "residualRe": 1e-3, "swarmCorrection": {"type": "none"}}


def frictional(params):
    """(frictionalStressModel coefficients dict, alphaMinFriction) of the scene's frictional closures."""
    c = params.closures
    fp, fv = c.frictional_pressure, c.frictional_viscosity
    phi = fv.angle_of_internal_friction if fv is not None else 28.5
    if fp is not None and fp.effect == "frictional-pressure":
        coeffs = {"Fr": fp.Fr, "eta": fp.n, "p": fp.p, "phi": phi, "alphaDeltaMin": fp.gap_floor}
    else:
        coeffs = {**JJ_DEFAULTS, "phi": phi}
        coeffs = {k: coeffs[k] for k in ("Fr", "eta", "p", "phi", "alphaDeltaMin")}
    limit = fp.friction_packing_limit if fp is not None else params.particles.alpha_max
    return coeffs, limit


def kinetic_theory(params) -> dict:
    """kineticTheoryCoeffs of constant/turbulenceProperties.particles."""
    c = params.closures
    gt = c.granular_temperature
    coeffs, alpha_min_friction = frictional(params)
    return {
        "equilibrium": gt.effect != "granular-temperature-pde",
        "e": params.particles.e_ss,
        "alphaMax": params.particles.alpha_max,
        "alphaMinFriction": alpha_min_friction,
        "residualAlpha": RESIDUAL_ALPHA,
        "viscosityModel": VISCOSITY[c.granular_viscosity],
        "conductivityModel": CONDUCTIVITY[getattr(gt, "conductivity", "syamlal")],
        "granularPressureModel": PRESSURE[c.solids_pressure],
        "frictionalStressModel": "JohnsonJacksonSchaeffer",
        "radialModel": RADIAL[c.radial_distribution],
        "JohnsonJacksonSchaefferCoeffs": coeffs,
    }


def solids_wall(params) -> dict:
    """Wall entries of U.particles and Theta.particles: {'U': dict, 'Theta': dict}."""
    w = params.solids_wall
    if w.effect in ("wall-johnson-jackson", "wall-johnson-jackson-li-benyahia"):
        phi = specularity(w)
        return {"U": {"type": "JohnsonJacksonParticleSlip", "specularityCoefficient": phi},
                "Theta": {"type": "JohnsonJacksonParticleTheta", "restitutionCoefficient": w.restitution_wall,
                          "specularityCoefficient": phi}}
    return {"U": {"type": "noSlip" if w.effect == "wall-solids-no-slip" else "slip"},
            "Theta": {"type": "zeroGradient"}}


def specularity(wall) -> float:
    """The constant specularity of the OpenFOAM walls: the scene's, or for a Li-Benyahia wall its
    phi_0 (the value as the slip ratio goes to 0; v1912 has no slip-dependent specularity)."""
    if wall.effect == "wall-johnson-jackson":
        return wall.specularity
    return li_benyahia_phi0(li_benyahia_k(wall.friction_wall, wall.restitution_wall))


def differences(scene, params) -> list[str]:
    """One line for each way the OpenFOAM case departs from the scene's TFM (module docstring)."""
    c = params.closures
    out = []
    if params.front_back_gap is not None:
        out.append(f"front/back walls: the scene's TFM carries the friction of walls {params.front_back_gap * 1e3:g} mm "
                   "apart; the OpenFOAM case is one cell deep with empty front/back patches and has none")
    if params.solids_wall.effect == "wall-johnson-jackson-li-benyahia":
        out.append(f"solids walls: the scene's specularity falls with the slip ratio (Li & Benyahia 2012); "
                   f"OpenFOAM v1912's is constant, here its value at zero slip, {specularity(params.solids_wall):.4g}")
    fp = c.frictional_pressure
    if fp is not None and fp.effect == "frictional-pressure-ktgf":
        out.append("frictional pressure: the scene's is kinetic-theory based (Fluent's based-ktgf); OpenFOAM v1912 "
                   f"uses Johnson-Jackson's Fr (a - a_fr)^eta / max(a_max - a, {JJ_DEFAULTS['alphaDeltaMin']:g})^p "
                   f"with Fr = {JJ_DEFAULTS['Fr']:g} Pa, eta = {JJ_DEFAULTS['eta']:g}, p = {JJ_DEFAULTS['p']:g}")
    if fp is None:
        out.append("frictional stress: the scene has none; OpenFOAM's kineticTheory always carries one "
                   "(JohnsonJacksonSchaeffer with alphaMinFriction = alphaMax)")
    fv = c.frictional_viscosity
    if fv is not None and fv.effect != "frictional-viscosity-schaeffer":
        out.append(f"frictional viscosity: the scene's {fv.effect} is replaced by Schaeffer's")
    if fv is None and fp is not None:
        out.append("frictional viscosity: the scene has none; JohnsonJacksonSchaeffer adds Schaeffer's")
    if c.bulk_viscosity is None:
        out.append("bulk viscosity: the scene has none; OpenFOAM's kineticTheory always adds Lun's lambda")
    out += turbulence.differences(scene, params)
    out.append("energy: v1912 twoPhaseEulerFoam always solves both phases' energy equations; both phases have a "
               "constant density (the scene's rho_g and rho_s, as the project's TFM) and a heat capacity of 1e6 J/(kg K), "
               "which keeps the isothermal run's temperatures from drifting")
    out.append("time step: OpenFOAM adapts dt to maxCo (explicit-phase PIMPLE); the project's TFM takes its "
               "implicit coupled step of numerics.tfm_dt")
    out.append("averages: OpenFOAM's fields are averaged over the times it writes (a fiftieth of the window apart), "
               "the TFM's over every step")
    return out


OUTLET_PRESSURE = 1e5
"""Absolute pressure at the outlet of the OpenFOAM case (Pa); results subtract it (gauge)."""
