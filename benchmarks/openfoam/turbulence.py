"""The scene's gas turbulence as OpenFOAM v1912 twoPhaseEulerFoam entries for the air phase.

Without the effect turbulence-k-epsilon the air is laminar (`simulationType laminar`) and no field of
turbulence is written. With it (tfm.params gas_turbulence), as OpenFOAM's own
multiphase/twoPhaseEulerFoam/RAS/fluidisedBed tutorial does it:

  constant/turbulenceProperties.air   RAS, RASModel kEpsilon (the standard model, phase-weighted:
                                      Launder & Spalding 1974, C_mu 0.09, C_1 1.44, C_2 1.92, sigma 1, 1.3)
  0/k.air, 0/epsilon.air              inlet: fixed k = 3/2 (I U)^2 and eps = C_mu^(3/4) k^(3/2)/l of the
                                      scene's intensity I, length scale l and inlet velocity U (the
                                      project's coupling.turbulence.inlet); start and outlet backflow:
                                      the project's quiescent k = INITIAL_K and its eps
  0/nut.air, 0/alphat.air             calculated; at the walls nutkWallFunction, kqRWallFunction,
                                      epsilonWallFunction and compressible::alphatWallFunction when
                                      walls.gas = "wall-function", zero gradient of k and eps otherwise
                                      (the project's no-slip wall with zero flux of both)

`differences(params)` says what the OpenFOAM air lacks: the particles' damping of the gas's turbulence
(-2 beta k and -2 C_3eps beta eps, Elghobashi & Abou-Arab 1983), the realizability bound and the
production limiter of the project's model (docs/turbulence.md).
"""
from __future__ import annotations

from coupling.turbulence.gas_model import INITIAL_K
from coupling.turbulence.inlet import inlet_epsilon, inlet_k

from .foam_text import Raw

WALL_FUNCTIONS = {"k": "kqRWallFunction", "epsilon": "epsilonWallFunction", "nut": "nutkWallFunction",
                  "alphat": "compressible::alphatWallFunction"}
TURBULENT_PRANDTL = 0.85   # Prt of alphatWallFunction (the tutorial's)


def turbulence_air(params) -> dict:
    """The body of constant/turbulenceProperties.air."""
    if params.gas_turbulence is None:
        return {"simulationType": "laminar"}
    return {"simulationType": "RAS", "RAS": {"RASModel": "kEpsilon", "turbulence": True, "printCoeffs": True}}


def inlet_values(scene, params) -> tuple[float, float]:
    """(k in m2/s2, eps in m2/s3) at the inlet at the scene's full inlet velocity."""
    t = params.gas_turbulence
    k = inlet_k(scene.operating.inlet_velocity, t.intensity)
    return float(k), float(inlet_epsilon(k, t.length_scale))


def air_fields(scene, params, field_text) -> dict:
    """{0/ file name: text} of k.air, epsilon.air, nut.air and alphat.air; {} for a laminar air.
    ``field_text(name, internal, boundary)`` writes one field (case.field_text)."""
    t = params.gas_turbulence
    if t is None:
        return {}
    uniform = lambda v: Raw(f"uniform {v:.9g}")
    k_in, eps_in = inlet_values(scene, params)
    k0 = INITIAL_K
    eps0 = float(inlet_epsilon(k0, t.length_scale))
    wall_functions = scene.walls.gas == "wall-function"
    out = {}
    for name, inlet, start in (("k", k_in, k0), ("epsilon", eps_in, eps0)):
        wall = ({"type": WALL_FUNCTIONS[name], "value": uniform(start)} if wall_functions
                else {"type": "zeroGradient"})
        out[f"{name}.air"] = field_text(f"{name}.air", uniform(start), {
            "inlet": {"type": "fixedValue", "value": uniform(inlet)},
            "outlet": {"type": "inletOutlet", "phi": "phi.air", "inletValue": uniform(start), "value": uniform(start)},
            "walls": wall})
    calculated = {"type": "calculated", "value": uniform(0.0)}
    for name, extra in (("nut", {}), ("alphat", {"Prt": TURBULENT_PRANDTL})):
        wall = {"type": WALL_FUNCTIONS[name], **extra, "value": uniform(0.0)} if wall_functions else calculated
        out[f"{name}.air"] = field_text(f"{name}.air", uniform(0.0),
                                        {"inlet": calculated, "outlet": calculated, "walls": wall})
    return out


def differences(scene, params) -> list[str]:
    """One line for each way OpenFOAM's air turbulence departs from the scene's (module docstring)."""
    if params.gas_turbulence is None:
        return []
    out = ["gas turbulence: OpenFOAM's kEpsilon of the air has no damping by the particles (the scene's "
           "-2 beta k and -2 C_3eps beta eps sinks), no realizability bound on the eddy viscosity and no "
           "production limiter"]
    if scene.operating.ramp_time > 0:
        out.append("gas turbulence: the inlet's k and eps are those of the full inlet velocity from t = 0; the "
                   "scene's follow its ramp")
    return out
