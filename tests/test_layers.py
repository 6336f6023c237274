"""The layers hold: each package imports only the packages below it (README, Layout).

Every import of every module counts, also those inside functions and the relative ones. From the
bottom: ``common`` (closures shared by both models, FEM helpers, atomic writes) imports nothing of the
project; ``meshes`` and ``dem`` stand on ``common``; ``coupling`` (CFD-DEM) on those; ``tfm`` on
``common`` and ``meshes`` alone (not on the CFD-DEM's ``coupling`` or ``dem``); ``studies`` on all.
"""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PROJECT = {"common", "meshes", "dem", "coupling", "tfm", "studies", "scenes"}
ALLOWED = {
    "common": {"common"},
    "meshes": {"common", "meshes"},
    "dem": {"common", "dem"},
    "coupling": {"common", "meshes", "dem", "coupling"},
    "tfm": {"common", "meshes", "tfm"},
    "studies": PROJECT,
}


def imported_packages(path: Path, package: str) -> dict:
    """{top-level project package: first line importing it} of one module."""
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
        else:
            continue
        for name in names:
            top = name.split(".")[0]
            if top in PROJECT:
                found.setdefault(top, node.lineno)
    return found


def modules(package):
    return sorted((ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_package_imports_only_the_layers_below(package):
    assert modules(package), f"no modules in {package}/"
    broken = [f"{path.relative_to(ROOT)}:{line} imports {top}"
              for path in modules(package)
              for top, line in imported_packages(path, package).items() if top not in ALLOWED[package]]
    assert not broken, f"{package} may import only {sorted(ALLOWED[package])}:\n" + "\n".join(broken)


def test_the_check_sees_an_import_above_its_layer(tmp_path, monkeypatch):
    """The rule's own check: a tfm module importing coupling and a dem module importing meshes
    inside a function are both caught."""
    for package, text in (("tfm", "from coupling.gas_vans import GasSolver\n"),
                          ("dem", "def f():\n    from meshes.geometry import SlotGeometry\n")):
        (tmp_path / package).mkdir()
        (tmp_path / package / "m.py").write_text(text)
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    for package, above in (("tfm", "coupling"), ("dem", "meshes")):
        with pytest.raises(AssertionError, match=f"imports {above}"):
            test_package_imports_only_the_layers_below(package)
