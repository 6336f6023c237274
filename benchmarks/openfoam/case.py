"""A scene as an OpenFOAM v1912 twoPhaseEulerFoam case folder (constant/, system/, 0/).

    case = write_case(scene, folder, end_time=0.2)   # -> CaseInfo (cells, patches, differences, ...)

The bed is the scene's outline meshed with the sizes of the project's gmsh recipe, orthogonal
(cartesian.py: v1912's twoPhaseEulerFoam diverges on the gmsh mesh itself), extruded one cell of
geometry.depth deep (polymesh.py); any planar Section (section.py, e.g. the gmsh mesh) can be passed
instead. The phases are `particles` (the scene's d, rho_s, e_ss, alpha_max) and `air` (the scene's
rho_g and mu_g at constant density, as in the project's TFM; both phases isothermal at TEMPERATURE
through a large heat capacity, ISOTHERMAL_CP, see closures.differences), a laminar gas or, with the
effect turbulence-k-epsilon, OpenFOAM's kEpsilon air (turbulence.py), kineticTheory solids
(closures.py), no virtual mass or lift.
The solids fraction is patched as the project's TFM does (numerics.tfm_initial_fraction in the
cells whose centre lies below the static bed height H0, 0 above), Theta = 1e-4 m2/s2, both phases
at rest. The gas enters the inlet at operating.inlet_velocity (ramped linearly over
operating.ramp_time when it is positive) as pure gas; the outlet holds the pressure. Time steps
adapt to MAX_COURANT, at most numerics.dt_gas. Fields are written every `write_interval` s (the
averages are taken from them, results.py); the mean gas pressure over the inlet and the outlet is
logged at every step (surfaceFieldValue function objects).

Schemes and solver settings follow OpenFOAM's own fluidisedBed tutorial (openfoam-examples,
multiphase/twoPhaseEulerFoam/RAS/fluidisedBed): Euler in time, vanLeer for the phase fractions,
limitedLinear for momentum, energy and Theta, PIMPLE with 3 outer correctors.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import closures as cl
from .foam_text import Raw, entries, foam_file, nonuniform
from .polymesh import write_polymesh
from .turbulence import air_fields, turbulence_air

MAX_COURANT = 0.5
"""maxCo of the adaptive time step (the gas jet's Courant number)."""
AIR_MOL_WEIGHT = 28.9       # kg/kmol (unused at constant density; thermo needs one)
TEMPERATURE = 293.15        # K of both phases (the run is isothermal)
ISOTHERMAL_CP = 1e6
"""J/(kg K) of both phases: v1912 always solves both energy equations, whose spurious sources near the
jet drove the gas temperature from 284 K to 234 K within 0.01 s at air's 1007; a thousand times the
heat capacity keeps T within 0.1 K (the run is isothermal and both densities are constant)."""
INITIAL_THETA = 1e-4        # m2/s2, as the project's TFM (tfm.solver.INITIAL_THETA)


@dataclass
class CaseInfo:
    """What was written: the folder, cells, patch face counts, cell centres (x, z), the closures'
    departures from the scene, and the run's times."""
    folder: Path
    cells: int
    patches: dict
    centroids: np.ndarray
    volumes: np.ndarray
    differences: list = field(default_factory=list)
    end_time: float = 0.0
    write_interval: float = 0.0
    max_dt: float = 0.0
    max_courant: float | None = None      # filled in after the run (runner.solve)


def _pairs(entry: dict | None) -> Raw:
    """A phase-pair list '( (particles in air) {...} )', empty when entry is None."""
    if entry is None:
        return Raw("()")
    return Raw("(\n    (particles in air)\n    {\n" + entries(entry, 2) + "    }\n)")


def phase_properties(scene, params) -> dict:
    p = params.particles
    return {
        "phases": Raw("(particles air)"),
        "particles": {"diameterModel": "constant", "constantCoeffs": {"d": p.d},
                      "alphaMax": p.alpha_max, "residualAlpha": 1e-6},
        "air": {"diameterModel": "constant", "constantCoeffs": {"d": 1.0}, "residualAlpha": 0.0},
        "blending": {"default": {"type": "none", "continuousPhase": "air"}},
        "sigma": Raw("(\n    (particles and air) 0\n)"),
        "aspectRatio": Raw("()"),
        "drag": _pairs(cl.drag_entry(params)),
        "virtualMass": _pairs(None),
        "heatTransfer": _pairs({"type": "RanzMarshall", "residualAlpha": 1e-3}),
        "lift": _pairs(None), "phaseTransfer": _pairs(None),
        "wallLubrication": _pairs(None), "turbulentDispersion": _pairs(None),
        "pMin": 1e4,
    }


def thermo(rho, mu=0.0, mol_weight=100.0, cp=ISOTHERMAL_CP, pr=1.0) -> dict:
    """thermophysicalProperties of a phase of constant density rho and viscosity mu."""
    return {"thermoType": {"type": "heRhoThermo", "mixture": "pureMixture", "transport": "const",
                           "thermo": "hConst", "equationOfState": "rhoConst", "specie": "specie",
                           "energy": "sensibleInternalEnergy"},
            "mixture": {"specie": {"molWeight": mol_weight}, "equationOfState": {"rho": rho},
                        "thermodynamics": {"Cp": cp, "Hf": 0.0}, "transport": {"mu": mu, "Pr": pr}}}


def turbulence_particles(params) -> dict:
    return {"simulationType": "RAS",
            "RAS": {"RASModel": "kineticTheory", "turbulence": True, "printCoeffs": True,
                    "kineticTheoryCoeffs": cl.kinetic_theory(params)}}


def control_dict(end_time, write_interval, max_dt) -> dict:
    pressure = lambda patch: {"type": "surfaceFieldValue", "libs": Raw('("libfieldFunctionObjects.so")'),
                              "regionType": "patch", "name": patch, "operation": "areaAverage",
                              "fields": Raw("(p)"), "writeFields": False, "log": False}
    return {"application": "twoPhaseEulerFoam", "startFrom": "startTime", "startTime": 0, "stopAt": "endTime",
            "endTime": end_time, "deltaT": min(1e-5, max_dt), "writeControl": "adjustableRunTime",
            "writeInterval": write_interval, "purgeWrite": 0, "writeFormat": "ascii", "writePrecision": 8,
            "writeCompression": "off", "timeFormat": "general", "timePrecision": 8, "runTimeModifiable": False,
            "adjustTimeStep": True, "maxCo": MAX_COURANT, "maxDeltaT": max_dt,
            "functions": {"inletPressure": pressure("inlet"), "outletPressure": pressure("outlet")}}


def fv_schemes() -> dict:
    lim = "Gauss limitedLinear 1"
    return {
        "ddtSchemes": {"default": "Euler"},
        "gradSchemes": {"default": "Gauss linear"},
        "divSchemes": {
            "default": "Gauss linear",
            '"div\\(phi,alpha.*\\)"': "Gauss vanLeer",
            '"div\\(phir,alpha.*\\)"': "Gauss vanLeer",
            '"div\\(alphaRhoPhi.*,U.*\\)"': "Gauss limitedLinearV 1",
            '"div\\(phi.*,U.*\\)"': "Gauss limitedLinearV 1",
            '"div\\(alphaRhoPhi.*,(h|e).*\\)"': lim,
            '"div\\(alphaRhoPhi.*,K.*\\)"': lim,
            '"div\\(alphaPhi.*,p\\)"': lim,
            '"div\\(alphaRhoPhi.*,Theta.*\\)"': lim,
            '"div\\(alphaRhoPhi.*,(k|epsilon).*\\)"': lim,   # the kEpsilon air (turbulence.py)
        },
        "laplacianSchemes": {"default": "Gauss linear uncorrected", "bounded": "Gauss linear uncorrected"},
        "interpolationSchemes": {"default": "linear"},
        "snGradSchemes": {"default": "uncorrected", "bounded": "uncorrected"},
    }


def fv_solution() -> dict:
    smooth = lambda tol: {"solver": "smoothSolver", "smoother": "symGaussSeidel", "tolerance": tol,
                          "relTol": 0, "minIter": 1}
    return {
        "solvers": {
            '"alpha.*"': {"nAlphaCorr": 1, "nAlphaSubCycles": 2, "smoothLimiter": 0.1,
                          "implicitPhasePressure": True, **smooth(1e-9)},
            "p_rgh": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-8, "relTol": 0},
            "p_rghFinal": {"solver": "GAMG", "smoother": "DIC", "tolerance": 1e-8, "relTol": 0},
            '"U.*"': smooth(1e-5), '"(h|e).*"': smooth(1e-6), '"Theta.*"': smooth(1e-6),
            '"(k|epsilon).*"': smooth(1e-8),
        },
        "PIMPLE": {"nOuterCorrectors": 3, "nCorrectors": 1, "nNonOrthogonalCorrectors": 0},
        "relaxationFactors": {"equations": {'".*"': 1}},
    }


DIMENSIONS = {"alpha": "[0 0 0 0 0 0 0]", "U": "[0 1 -1 0 0 0 0]", "p": "[1 -1 -2 0 0 0 0]",
              "p_rgh": "[1 -1 -2 0 0 0 0]", "T": "[0 0 0 1 0 0 0]", "Theta": "[0 2 -2 0 0 0 0]", "nut": "[0 2 -1 0 0 0 0]",
              "alphat": "[1 -1 -1 0 0 0 0]", "k": "[0 2 -2 0 0 0 0]", "epsilon": "[0 2 -3 0 0 0 0]"}


def field_text(name, internal, boundary: dict) -> str:
    """A 0/ field file: class from the value (vector or scalar), boundaryField with frontAndBack empty."""
    kind = name.split(".")[0]
    vector = kind == "U"
    body = {"dimensions": Raw(DIMENSIONS[kind]), "internalField": internal,
            "boundaryField": {**boundary, "frontAndBack": {"type": "empty"}}}
    return foam_file("volVectorField" if vector else "volScalarField", name, body, location="0")


def inlet_velocity(scene) -> dict:
    """U.air at the inlet: the scene's velocity upward, ramped over operating.ramp_time if positive."""
    u, ramp = scene.operating.inlet_velocity, scene.operating.ramp_time
    if ramp > 0:
        return {"type": "uniformFixedValue", "uniformValue": Raw(f"table ((0 (0 0 0)) ({ramp:.9g} (0 {u:.9g} 0)))"),
                "value": Raw("uniform (0 0 0)")}
    return {"type": "fixedValue", "value": Raw(f"uniform (0 {u:.9g} 0)")}


def initial_fields(scene, params, centroids) -> dict:
    """{file name: text} of 0/ (module docstring)."""
    alpha = np.where(centroids[:, 1] < params.bed_height, params.initial_alpha_s, 0.0)
    wall = cl.solids_wall(params)
    T = TEMPERATURE
    uniform = lambda v: Raw(f"uniform {v}")
    zero_u, calc = Raw("uniform (0 0 0)"), lambda v: {"type": "calculated", "value": uniform(v)}
    gas_wall = {"type": "slip"} if scene.walls.gas == "slip" else {"type": "noSlip"}
    outlet_u = lambda phase: {"type": "pressureInletOutletVelocity", "phi": f"phi.{phase}", "value": zero_u}
    temperature = {"inlet": {"type": "fixedValue", "value": uniform(T)},
                   "outlet": {"type": "inletOutlet", "phi": "phi.air", "inletValue": uniform(T), "value": uniform(T)},
                   "walls": {"type": "zeroGradient"}}
    p0 = cl.OUTLET_PRESSURE
    return {
        "alpha.particles": field_text("alpha.particles", nonuniform(alpha), {
            "inlet": {"type": "fixedValue", "value": uniform(0)}, "outlet": {"type": "zeroGradient"},
            "walls": {"type": "zeroGradient"}}),
        "alpha.air": field_text("alpha.air", nonuniform(1.0 - alpha), {
            "inlet": {"type": "fixedValue", "value": uniform(1)}, "outlet": {"type": "zeroGradient"},
            "walls": {"type": "zeroGradient"}}),
        "U.air": field_text("U.air", zero_u, {"inlet": inlet_velocity(scene), "outlet": outlet_u("air"),
                                              "walls": gas_wall}),
        "U.particles": field_text("U.particles", zero_u, {
            "inlet": {"type": "fixedValue", "value": zero_u}, "outlet": outlet_u("particles"),
            "walls": {**wall["U"], "value": zero_u}}),
        "Theta.particles": field_text("Theta.particles", uniform(INITIAL_THETA), {
            "inlet": {"type": "fixedValue", "value": uniform(INITIAL_THETA)}, "outlet": {"type": "zeroGradient"},
            "walls": {**wall["Theta"], **({"value": uniform(INITIAL_THETA)} if "specularityCoefficient" in wall["Theta"]
                                          else {})}}),
        "p": field_text("p", uniform(p0), {k: calc(p0) for k in ("inlet", "outlet", "walls")}),
        "p_rgh": field_text("p_rgh", uniform(p0), {
            "inlet": {"type": "fixedFluxPressure", "value": uniform(p0)},
            "outlet": {"type": "prghPressure", "p": uniform(p0), "value": uniform(p0)},
            "walls": {"type": "fixedFluxPressure", "value": uniform(p0)}}),
        "T.air": field_text("T.air", uniform(T), temperature),
        "T.particles": field_text("T.particles", uniform(T), {**temperature, "outlet": {
            "type": "inletOutlet", "phi": "phi.particles", "inletValue": uniform(T), "value": uniform(T)}}),
        "nut.particles": field_text("nut.particles", uniform(0), {k: calc(0) for k in ("inlet", "outlet", "walls")}),
        "alphat.particles": field_text("alphat.particles", uniform(0),
                                       {k: calc(0) for k in ("inlet", "outlet", "walls")}),
        **air_fields(scene, params, field_text),
    }


def write_case(scene, folder, end_time: float, write_interval: float | None = None, section=None) -> CaseInfo:
    """Write the OpenFOAM case of ``scene`` into ``folder`` (module docstring); returns CaseInfo.
    ``write_interval`` defaults to a fiftieth of the averaging window (the scene's window, cut at end_time)."""
    from .cartesian import cartesian_section
    params = cl.params_of(scene)
    section = section if section is not None else cartesian_section(scene)
    folder = Path(folder)
    depth = scene.geometry.depth
    patches = write_polymesh(section, depth, folder)
    max_dt = scene.numerics.dt_gas
    if write_interval is None:
        start = min(scene.numerics.average_start, end_time)
        write_interval = max((min(scene.average_end, end_time) - start) / 50, max_dt)
    files = {
        "constant/g": foam_file("uniformDimensionedVectorField", "g",
                                {"dimensions": Raw("[0 1 -2 0 0 0 0]"), "value": Raw("(0 -9.81 0)")}, "constant"),
        "constant/phaseProperties": foam_file("dictionary", "phaseProperties", phase_properties(scene, params),
                                              "constant"),
        "constant/thermophysicalProperties.air": foam_file(
            "dictionary", "thermophysicalProperties.air",
            thermo(scene.gas.density, mu=scene.gas.viscosity, mol_weight=AIR_MOL_WEIGHT, pr=0.7), "constant"),
        "constant/thermophysicalProperties.particles": foam_file(
            "dictionary", "thermophysicalProperties.particles", thermo(params.particles.rho_s), "constant"),
        "constant/turbulenceProperties.air": foam_file("dictionary", "turbulenceProperties.air",
                                                       turbulence_air(params), "constant"),
        "constant/turbulenceProperties.particles": foam_file("dictionary", "turbulenceProperties.particles",
                                                             turbulence_particles(params), "constant"),
        "system/controlDict": foam_file("dictionary", "controlDict", control_dict(end_time, write_interval, max_dt),
                                        "system"),
        "system/fvSchemes": foam_file("dictionary", "fvSchemes", fv_schemes(), "system"),
        "system/fvSolution": foam_file("dictionary", "fvSolution", fv_solution(), "system"),
    }
    files.update({f"0/{k}": v for k, v in initial_fields(scene, params, section.centroids).items()})
    for rel, text in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return CaseInfo(folder, len(section.cells), patches, section.centroids, section.areas * depth,
                    cl.differences(scene, params), end_time, write_interval, max_dt)
