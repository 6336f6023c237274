"""The layers hold: each package imports only the layers below it (README, Layout).

Every import of every module counts, also those inside functions and the relative ones. From the
bottom: ``meshes`` (gmsh builders; its floors ``meshes.atomic``, ``meshes.profile``,
``meshes.verification_record`` and ``meshes.parameter_fields`` use the standard library and numpy
only), ``dem`` (numba, no
dolfinx: of meshes only those floors), ``coupling`` (CFD-DEM, whose floors ``coupling.closures``,
``coupling.fem``, ``coupling.turbulence`` and ``coupling.boundary`` hold what both models share: drag
laws and their math, FEM helpers, the gas's k-epsilon model, the inlet velocity in time; of the project they import only each other and the mesh floors), ``tfm`` (of
coupling only those floors, nothing of dem), ``studies`` on all.
"""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT = {"meshes", "dem", "coupling", "tfm", "studies", "scenes"}
MESH_FLOORS = ("meshes.atomic", "meshes.profile", "meshes.verification_record", "meshes.parameter_fields")
MODEL_FLOORS = ("coupling.closures", "coupling.fem", "coupling.turbulence", "coupling.boundary")
ALLOWED = {
    "meshes": ("meshes",),
    "dem": ("dem",) + MESH_FLOORS,
    "coupling": ("meshes", "dem", "coupling"),
    "tfm": ("meshes", "tfm") + MODEL_FLOORS,
    "studies": tuple(PROJECT),
}
"""Per package, the project modules (or packages) it may import: a name is allowed when it equals
one of these or lies inside one."""


def imported_modules(path: Path) -> dict:
    """{project module imported: first line importing it} of one module."""
    tree = ast.parse(path.read_text(), str(path))
    parts = path.relative_to(ROOT).with_suffix("").parts
    found = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:   # relative: resolved against the module's own package
                base = parts[:len(parts) - node.level]
                names = [".".join(base + ((node.module,) if node.module else ()))]
            else:
                names = [node.module]
            if names[0] in ("meshes", "coupling"):   # from meshes import profile: the submodules count
                names = [f"{names[0]}.{alias.name}" for alias in node.names]
        else:
            continue
        for name in names:
            if name.split(".")[0] in PROJECT:
                found.setdefault(name, node.lineno)
    return found


def _allowed(name, package):
    return any(name == a or name.startswith(a + ".") for a in ALLOWED[package])


def modules(package):
    return sorted((ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_package_imports_only_the_layers_below(package):
    assert modules(package), f"no modules in {package}/"
    broken = [f"{path.relative_to(ROOT)}:{line} imports {name}"
              for path in modules(package)
              for name, line in imported_modules(path).items() if not _allowed(name, package)]
    assert not broken, f"{package} may import only {sorted(ALLOWED[package])}:\n" + "\n".join(broken)


def test_the_model_floors_import_only_floors():
    """coupling.closures, coupling.fem, coupling.turbulence and coupling.boundary, which tfm may import, import of the
    project nothing but those floors and the mesh floors (meshes.parameter_fields: the declared
    parameters), so that tfm reaches nothing else of coupling through them."""
    floors = [p for floor in MODEL_FLOORS for p in sorted((ROOT / floor.replace(".", "/")).rglob("*.py"))]
    assert floors
    broken = [f"{path.relative_to(ROOT)}:{line} imports {name}" for path in floors
              for name, line in imported_modules(path).items()
              if not any(name == f or name.startswith(f + ".") for f in MODEL_FLOORS + MESH_FLOORS)]
    assert not broken, "\n".join(broken)


def test_the_check_sees_an_import_above_its_layer(tmp_path, monkeypatch):
    """The rule's own check: a tfm module importing the CFD-DEM gas solver and a dem module importing
    the gmsh builders inside a function are both caught; the floors pass."""
    for package, text in (("tfm", "from coupling.gas_vans import GasSolver\nfrom coupling.closures.drag import law_for\n"),
                          ("dem", "from meshes.atomic import atomic_path\ndef f():\n    from meshes.geometry import SlotGeometry\n")):
        (tmp_path / package).mkdir()
        (tmp_path / package / "m.py").write_text(text)
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    for package, above in (("tfm", "coupling.gas_vans"), ("dem", "meshes.geometry")):
        with pytest.raises(AssertionError, match=f"imports {above}") as caught:
            test_package_imports_only_the_layers_below(package)
        assert "imports coupling.closures" not in str(caught.value) and "imports meshes.atomic" not in str(caught.value)


def test_dem_loads_neither_dolfinx_nor_gmsh():
    """Importing every dem module (in a fresh interpreter) leaves dolfinx and gmsh unloaded."""
    names = [".".join(p.relative_to(ROOT).with_suffix("").parts) for p in modules("dem") if p.name != "__init__.py"]
    code = "import sys\n" + "".join(f"import {n}\n" for n in names) + "print('dolfinx' in sys.modules, 'gmsh' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[-2:] == ["False", "False"], out.stdout


STUDIES_FLOW = ("scene", "outputs", "driver", "runs", "analysis", "report")
"""studies/ subpackages in the order a study flows (docs/design.md): each imports of studies only
the package's own floor (cli, commands, errors, citations, log_levels and the data), itself and
those before it."""
STUDIES_FLOOR = ("studies.errors", "studies.citations", "studies.log_levels")
STUDIES_BACKWARD = {("studies/analysis/piv.py", "studies.report.figures")}
"""The one import against the flow: the block-movement analysis draws its figures, inside the
function that draws them."""


@pytest.mark.parametrize("index", range(len(STUDIES_FLOW)))
def test_studies_subpackages_follow_the_flow(index):
    own = STUDIES_FLOW[index]
    allowed = STUDIES_FLOOR + tuple(f"studies.{g}" for g in STUDIES_FLOW[:index + 1])
    broken = []
    for path in modules(f"studies/{own}"):
        rel = str(path.relative_to(ROOT))
        for name, line in imported_modules(path).items():
            if not name.startswith("studies") or (rel, name) in STUDIES_BACKWARD:
                continue
            if not any(name == a or name.startswith(a + ".") for a in allowed):
                broken.append(f"{rel}:{line} imports {name}")
    assert not broken, f"studies/{own} may import only {allowed}:\n" + "\n".join(broken)


def test_studies_has_no_flat_modules_but_its_floor():
    flat = sorted(p.stem for p in (ROOT / "studies").glob("*.py"))
    assert flat == ["__init__", "citations", "cli", "commands", "errors", "log_levels"], flat
