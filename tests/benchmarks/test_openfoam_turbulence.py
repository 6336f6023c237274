"""The scene's gas turbulence in the OpenFOAM peer (benchmarks/openfoam/turbulence.py): zhao2008-slot,
whose scene has the k-epsilon gas with wall functions, gets OpenFOAM's kEpsilon air with the inlet k and
eps of the published formulas (k = 3/2 (I U)^2, eps = C_mu^(3/4) k^(3/2)/l: the Fluent User's Guide's and
OpenFOAM's turbulentIntensityKineticEnergyInlet / turbulentMixingLengthDissipationRateInlet, written out
here) and OpenFOAM's standard wall functions; its laminar form gets a laminar air and no turbulence
fields. Whether OpenFOAM runs the case: tests/benchmarks/test_openfoam_case.py (make validate)."""
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from benchmarks.openfoam import case  # noqa: E402
from studies.scene.scene import load_scene  # noqa: E402

LAMINAR = ["effects.turbulence-k-epsilon=off", "walls.gas=no-slip"]


def _case(tmp_path, *overrides):
    sc = load_scene("zhao2008-slot", list(overrides), models=["tfm"])
    return sc, case.write_case(sc, tmp_path, end_time=0.05)


def _patch(text, patch):
    """{keyword: value} of one patch of a 0/ field file."""
    body = re.search(patch + r"\s*\{([^}]*)\}", text).group(1)
    return dict(re.findall(r"(\S+)\s+([^;]+);", body))


def test_the_k_epsilon_air_has_the_inlet_values_of_the_published_formulas(tmp_path):
    sc, info = _case(tmp_path)
    intensity, length, speed = 0.0619, 7.875e-4, 26.68
    k = 1.5 * (intensity * speed) ** 2
    eps = 0.09 ** 0.75 * k ** 1.5 / length
    assert re.search(r"simulationType\s+RAS;", (tmp_path / "constant/turbulenceProperties.air").read_text())
    assert re.search(r"RASModel\s+kEpsilon;", (tmp_path / "constant/turbulenceProperties.air").read_text())
    k_in = _patch((tmp_path / "0/k.air").read_text(), "inlet")
    eps_in = _patch((tmp_path / "0/epsilon.air").read_text(), "inlet")
    assert k_in["type"] == "fixedValue" and float(k_in["value"].split()[1]) == pytest.approx(k, rel=1e-8)
    assert float(eps_in["value"].split()[1]) == pytest.approx(eps, rel=1e-8)
    walls = {name: _patch((tmp_path / f"0/{name}.air").read_text(), "walls")["type"]
             for name in ("k", "epsilon", "nut", "alphat")}
    assert walls == {"k": "kqRWallFunction", "epsilon": "epsilonWallFunction", "nut": "nutkWallFunction",
                     "alphat": "compressible::alphatWallFunction"}
    assert _patch((tmp_path / "0/U.air").read_text(), "walls")["type"] == "noSlip"
    assert any(d.startswith("gas turbulence: OpenFOAM's kEpsilon") for d in info.differences)
    schemes = (tmp_path / "system/fvSchemes").read_text()
    assert "(k|epsilon)" in schemes and "(k|epsilon)" in (tmp_path / "system/fvSolution").read_text()


def test_the_k_epsilon_air_without_wall_functions_has_zero_flux_walls(tmp_path):
    _case(tmp_path, "walls.gas=no-slip")
    for name in ("k", "epsilon"):
        assert _patch((tmp_path / f"0/{name}.air").read_text(), "walls")["type"] == "zeroGradient"
    assert _patch((tmp_path / "0/nut.air").read_text(), "walls")["type"] == "calculated"


def test_the_laminar_scene_has_a_laminar_air_and_no_turbulence_fields(tmp_path):
    _, info = _case(tmp_path, *LAMINAR)
    assert re.search(r"simulationType\s+laminar;", (tmp_path / "constant/turbulenceProperties.air").read_text())
    assert not any((tmp_path / f"0/{name}.air").exists() for name in ("k", "epsilon", "nut", "alphat"))
    assert not any(d.startswith("gas turbulence") for d in info.differences)
