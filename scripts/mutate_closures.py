#!/usr/bin/env python3
"""Mutation run of the solids closures (issue 14): does a wrong closure fail a test?

For each entry of TARGETS (a function of tfm/closures/*.py, or the place in the solver that uses a
closure), mutants are made that
  half   return 0.5 * (value) from each return statement of the function,
  flip   return -(value),
  zero   return 0.0 * (value)                          (where the entry asks for it),
  text   one coefficient changed: a text replacement inside the function (halved, or its sign flipped),
each applied alone to a copy of the repository in a temporary directory (by default `git archive
HEAD`: the committed state; the files in the repository are never touched). The test files TESTS
are run on the copy with `pytest -x -q` (--all: without -x); a mutant is killed when they fail,
survived when they pass. The script prints the table (mutant, change, result, first failing test)
and exits 1 if any mutant survived, 2 if the unmutated copy already fails or a mutant cannot be
applied or a run could not decide (timeout; an FFCx cache entry left broken by an interrupted
compile, which the message names: remove it). Each run is niced and single-threaded (NUMBA_NUM_THREADS = OMP_NUM_THREADS = 1).

    scripts/mutate_closures.py                  # every mutant (49 runs of the test file, about 8 min)
    scripts/mutate_closures.py --list           # the mutants, without running them
    scripts/mutate_closures.py --only wall      # mutants whose name contains "wall"
    scripts/mutate_closures.py --all            # every failing test of each mutant, not only the first
    scripts/mutate_closures.py --source worktree --overlay tests/tfm/test_closure_physics.py

To add a closure, append a Target below: the file, the function ("name" or "Class.method") and,
if wanted, coefficient mutants as (old text, new text, what) replacing exactly one occurrence
inside that function. ``optional=True`` skips an entry whose function is not in the checked-out
version (a closure still being written).
"""
from __future__ import annotations

import argparse
import ast
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

TESTS = ["tests/tfm/test_closure_physics.py", "tests/tfm/test_granular_couette.py",
         "tests/tfm/test_homogeneous_shear.py"]
"""Run in this order with -x: a mutant test_closure_physics.py kills (seconds) does not reach the
sheared-strip cases (about 45 s together)."""
"""The tests a mutant must fail: the closures at the place the solver uses them."""


@dataclass(frozen=True)
class Target:
    path: str
    function: str
    returns: bool = True
    zero: bool = False
    coefficients: tuple = ()
    optional: bool = False
    note: str = ""
    label: str = ""


TARGETS = [
    Target("tfm/closures/radial_distribution.py", "radial_distribution_lun",
           coefficients=(("(1.0 / 3.0)", "(1.0 / 6.0)", "exponent 1/3 halved"),)),
    Target("tfm/closures/solids_pressure.py", "solids_pressure_lun",
           coefficients=(("2.0 * (1.0 + e)", "1.0 * (1.0 + e)", "collisional coefficient 2 halved"),)),
    Target("tfm/closures/granular_viscosity.py", "collisional_viscosity"),
    Target("tfm/closures/granular_viscosity.py", "viscosity_syamlal_obrien",
           coefficients=(("6.0 * (3.0 - e)", "12.0 * (3.0 - e)", "kinetic part halved"),
                         ("0.4 * (1.0 + e)", "0.2 * (1.0 + e)", "coefficient 2/5 halved"))),
    Target("tfm/closures/granular_viscosity.py", "bulk_viscosity_lun"),
    Target("tfm/closures/granular_energy.py", "viscous_stress",
           coefficients=(("2.0 * mu_s * D", "1.0 * mu_s * D", "2 mu_s D halved"),
                         ("2.0 / 3.0 * mu_s", "1.0 / 3.0 * mu_s", "2/3 mu_s halved"))),
    Target("tfm/closures/granular_energy.py", "dissipation_coefficient",
           note="the collisional dissipation as the energy step uses it (gamma = this sqrt(Theta^n) Theta)"),
    Target("tfm/closures/granular_energy.py", "conductivity_syamlal",
           coefficients=(("16.0 / (15.0 * math.pi)", "8.0 / (15.0 * math.pi)", "collisional term halved"),
                         ("2.4 * eta", "1.2 * eta", "coefficient 12/5 halved"))),
    Target("tfm/granular_energy_step.py", "GranularEnergyStep.__init__", returns=False,
           label="energy_step_exchange",
           coefficients=(("3.0 * beta", "1.5 * beta", "exchange 3 beta Theta halved"),
                         ("3.0 * beta", "-3.0 * beta", "exchange 3 beta Theta sign flipped")),
           note="granular_energy.interphase_exchange is not called by the solver: the step writes 3 beta Theta itself"),
    Target("tfm/closures/johnson_jackson_wall.py", "wall_shear_coefficient", zero=True),
    Target("tfm/front_back_walls.py", "solids_sink_coefficient", optional=True,
           note="the Johnson-Jackson shear of the front and back walls in the solids momentum"),
    Target("tfm/granular_energy_step.py", "GranularEnergyStep.__init__", returns=False, optional=True,
           label="energy_step_front_back",
           coefficients=(("2.0 / front_back_gap", "1.0 / front_back_gap", "front/back wall flux halved"),
                         ("2.0 / front_back_gap", "-2.0 / front_back_gap", "front/back wall flux sign flipped")),
           note="the Johnson-Jackson wall flux of the front and back walls in the energy step"),
    Target("tfm/closures/johnson_jackson_wall.py", "li_benyahia_k",
           note="k = 7/2 mu_w (1 + e_w) of Li & Benyahia's specularity"),
    Target("tfm/closures/johnson_jackson_wall.py", "li_benyahia_phi0",
           coefficients=(("2.0 * k / (7.0 * math.pi)", "1.0 * k / (7.0 * math.pi)", "small-friction phi_0 halved"),)),
    Target("tfm/closures/johnson_jackson_wall.py", "li_benyahia_branches", returns=False,
           coefficients=(("phi0 - 7.0 * SQRT_6PI", "phi0 + 7.0 * SQRT_6PI", "linear branch's slope sign flipped"),
                         ("2.0 * k / (7.0 * SQRT_6PI", "1.0 * k / (7.0 * SQRT_6PI", "sliding branch halved"))),
    Target("tfm/closures/johnson_jackson_wall.py", "li_benyahia_specularity",
           coefficients=(("ufl.sqrt(3.0 * ufl.max_value", "ufl.sqrt(6.0 * ufl.max_value", "slip ratio's 3 Theta doubled"),
                         ("ufl.le(r, r_star)", "ufl.ge(r, r_star)", "branches swapped"))),
    Target("tfm/closures/johnson_jackson_wall.py", "wall_energy_flux", zero=True,
           coefficients=(("(1.0 - e_wall ** 2)", "0.5 * (1.0 - e_wall ** 2)", "wall dissipation halved"),)),
    Target("tfm/closures/frictional_stress.py", "frictional_viscosity_schaeffer", zero=True,
           coefficients=(("(2.0 * ufl.sqrt(", "(4.0 * ufl.sqrt(", "Schaeffer viscosity halved inside the bound"),)),
    Target("tfm/closures/frictional_stress.py", "frictional_pressure_johnson_jackson"),
    Target("tfm/closures/frictional_stress.py", "frictional_pressure_ktgf", optional=True),
    Target("tfm/closures/strain_rate.py", "second_invariant_deviatoric"),
    Target("tfm/closures/algebraic_temperature.py", "algebraic_granular_temperature",
           coefficients=(("3.0 * beta / a_s", "1.5 * beta / a_s", "exchange 3 beta halved"),
                         ("3.0 * beta / a_s", "-3.0 * beta / a_s", "exchange 3 beta sign flipped"))),
    Target("tfm/closures/algebraic_temperature.py", "algebraic_coefficients", returns=False,
           coefficients=(("k1 = 2.0 *", "k1 = 1.0 *", "K1 (collisional pressure) halved"),
                         ("k2 = 4.0 *", "k2 = 2.0 *", "first term of K2 (bulk viscosity) halved"),
                         ("k3 = 0.5 *", "k3 = 0.25 *", "K3 (shear viscosity) halved"),
                         ("k4 = 12.0 *", "k4 = 6.0 *", "K4 (dissipation) halved"))),
]
"""Every closure of the shipped scene zhao2008-slot (and the algebraic Theta) where the solver uses it."""


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str
    function: str
    what: str
    apply: object  # source text -> mutated source text


class NotApplicable(RuntimeError):
    """A target or a coefficient replacement does not match the checked-out source."""


def _function_node(tree, qualified):
    nodes = tree.body
    node = None
    for part in qualified.split("."):
        node = next((n for n in nodes if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and n.name == part), None)
        if node is None:
            return None
        nodes = node.body
    return node


def _offsets(source):
    starts, total = [], 0
    for line in source.splitlines(keepends=True):
        starts.append(total)
        total += len(line)
    return starts


def _own_returns(function):
    """Return statements of ``function`` itself (not of functions or lambdas nested in it)."""
    found, stack = [], list(function.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        if isinstance(node, ast.Return) and node.value is not None:
            found.append(node)
        stack.extend(ast.iter_child_nodes(node))
    return found


def _function_span(source, qualified):
    node = _function_node(ast.parse(source), qualified)
    if node is None:
        raise NotApplicable(f"no function {qualified}")
    starts = _offsets(source)
    last = node.end_lineno - 1
    return node, starts[node.lineno - 1], starts[last] + len(source.splitlines(True)[last])


def _wrap_returns(prefix, suffix, qualified):
    def apply(source):
        node, _, _ = _function_span(source, qualified)
        returns = _own_returns(node)
        if not returns:
            raise NotApplicable(f"{qualified} has no return value")
        starts = _offsets(source)
        spans = sorted(((starts[r.value.lineno - 1] + r.value.col_offset,
                         starts[r.value.end_lineno - 1] + r.value.end_col_offset) for r in returns), reverse=True)
        for begin, end in spans:
            source = source[:begin] + prefix + "(" + source[begin:end] + ")" + suffix + source[end:]
        return source
    return apply


def _replace_once(qualified, old, new):
    def apply(source):
        _, begin, end = _function_span(source, qualified)
        body = source[begin:end]
        if body.count(old) != 1:
            raise NotApplicable(f"{old!r} occurs {body.count(old)} times in {qualified} (expected once)")
        return source[:begin] + body.replace(old, new) + source[end:]
    return apply


def mutants(root):
    """The mutants of TARGETS for the sources under ``root`` (optional targets absent there skipped)."""
    out, skipped = [], []
    for t in TARGETS:
        file = root / t.path
        if not file.exists() or _function_node(ast.parse(file.read_text()), t.function) is None:
            if t.optional:
                skipped.append(t)
                continue
            raise NotApplicable(f"{t.path}: no function {t.function}")
        short = t.label or t.function
        kinds = []
        if t.returns:
            kinds += [("half", "returned value halved", _wrap_returns("0.5 * ", "", t.function)),
                      ("flip", "returned value sign flipped", _wrap_returns("-", "", t.function))]
        if t.zero:
            kinds.append(("zero", "returned value zeroed", _wrap_returns("0.0 * ", "", t.function)))
        for i, (old, new, what) in enumerate(t.coefficients, 1):
            kinds.append((f"c{i}", f"{what}: {old} -> {new}", _replace_once(t.function, old, new)))
        out += [Mutant(f"{short}:{kind}", t.path, t.function, what, apply) for kind, what, apply in kinds]
    return out, skipped


# ----------------------------------------------------------------------------- the copy
def export(source, destination, overlay):
    """The repository's files into ``destination``: HEAD (git archive) or the working tree (tracked and
    untracked, not ignored), then the ``overlay`` paths from the working tree."""
    if source == "head":
        archive = subprocess.run(["git", "-C", str(REPO), "archive", "--format=tar", "HEAD"], check=True,
                                 capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(destination)], input=archive, check=True)
    else:
        listed = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z", "-c", "-o", "--exclude-standard"],
                                check=True, capture_output=True).stdout.decode().split("\0")
        for rel in filter(None, listed):
            src = REPO / rel
            if src.is_file():
                (destination / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, destination / rel)
    for rel in overlay:
        (destination / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, destination / rel)


def _environment(copy):
    env = dict(os.environ)
    env.update(NUMBA_NUM_THREADS="1", OMP_NUM_THREADS="1", PYTHONDONTWRITEBYTECODE="1",
               PYTHONPATH=str(copy) + os.pathsep + env.get("PYTHONPATH", ""))
    return env


def _grouped(failed):
    """Failing test ids grouped by test function: 'test_a[0.3, 0.55]; test_b'; a test that raised in
    its set-up (pytest ERROR: a fixture could not even be built) is marked '(error)'."""
    groups = {}
    for kind, test in failed:
        name, _, param = test.partition("[")
        groups.setdefault(name + (" (error)" if kind == "ERROR" else ""), []).append(param.rstrip("]"))
    return "; ".join(name + (f"[{', '.join(p for p in params if p)}]" if any(params) else "")
                     for name, params in groups.items())


def run_tests(copy, python, tests, timeout, stop_first=True):
    """(return code, failing tests ('' if none), seconds) of pytest -q on the copy: with -x (the
    first failing test) unless ``stop_first`` is False (every failing test)."""
    start = time.time()
    try:
        proc = subprocess.run([python, "-m", "pytest", *(["-x"] if stop_first else []), "-q", "-p",
                               "no:cacheprovider", "-rfE", *tests],
                              cwd=copy, env=_environment(copy), capture_output=True, text=True, timeout=timeout,
                              preexec_fn=lambda: os.nice(10))
    except subprocess.TimeoutExpired:
        return -1, f"(timeout after {timeout} s)", time.time() - start
    if "JIT compilation timed out" in proc.stdout:  # a broken FFCx cache entry, not the physics
        orphan = re.search(r"remove (\S+\.c)\)", proc.stdout)
        return -2, f"(FFCx cache: a failed earlier compile left {orphan.group(1) if orphan else 'a .c file'})", \
            time.time() - start
    failed = [(kind, test.split("::", 1)[-1])
              for kind, test in re.findall(r"^(FAILED|ERROR) (\S+)", proc.stdout, flags=re.M)]
    found = _grouped(failed)
    if proc.returncode not in (0, 1) and not found:
        tail = (proc.stdout + proc.stderr).strip().splitlines()[-1:] or [""]
        found = f"(pytest exit {proc.returncode}: {tail[0][:100]})"
    return proc.returncode, found, time.time() - start


def main(argv=None, package="tfm"):
    """package: the one whose import must come from the copy (scripts/mutate_dem.py passes dem)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", choices=("head", "worktree"), default="head",
                        help="what to copy: the committed HEAD (default) or the working tree")
    parser.add_argument("--overlay", nargs="*", default=[], help="working-tree files copied over the source")
    parser.add_argument("--only", default=None, help="run only mutants whose name contains this")
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    parser.add_argument("--all", action="store_true",
                        help="run each mutant's whole test file (no -x) and report every failing test")
    parser.add_argument("--tests", nargs="*", default=TESTS, help=f"test files (default {' '.join(TESTS)})")
    parser.add_argument("--python", default=str(REPO / ".venv" / "bin" / "python"))
    parser.add_argument("--timeout", type=float, default=1200.0, help="seconds per test run")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="spoutbed-mutate-") as tmp:
        copy = Path(tmp)
        export(args.source, copy, args.overlay)
        try:
            found, skipped = mutants(copy)
            for m in found:  # every mutant applies to this version of the sources
                m.apply((copy / m.path).read_text())
        except NotApplicable as exc:
            print(f"mutant does not apply: {exc}", file=sys.stderr)
            return 2
        if args.only:
            found = [m for m in found if args.only in m.name]
        for t in skipped:
            print(f"skipped (not in this version): {t.path} {t.function}")
        if args.list:
            for m in found:
                print(f"{m.name:48s} {m.path}  {m.what}")
            return 0

        where = subprocess.run([args.python, "-c", f"import {package}; print({package}.__file__)"], cwd=copy,
                               env=_environment(copy), capture_output=True, text=True).stdout.strip()
        if not where.startswith(str(copy)):
            print(f"the copy's {package} is not the one imported ({where}); refusing to run", file=sys.stderr)
            return 2
        rc, first, seconds = run_tests(copy, args.python, args.tests, args.timeout)
        print(f"unmutated copy ({args.source}): pytest exit {rc} in {seconds:.0f} s")
        if rc != 0:
            print(f"the unmutated tests fail ({first}); no mutation run", file=sys.stderr)
            return 2

        rows = []
        for i, m in enumerate(found, 1):
            path = copy / m.path
            original = path.read_text()
            path.write_text(m.apply(original))
            try:
                rc, first, seconds = run_tests(copy, args.python, args.tests, args.timeout, not args.all)
            finally:
                path.write_text(original)
            result = "survived" if rc == 0 else "error" if rc < 0 else "killed"
            rows.append((m, result, first, seconds))
            print(f"[{i}/{len(found)}] {m.name}: {result} {first} ({seconds:.0f} s)", flush=True)

    print()
    print(f"| mutant | file | change | result | {'failing tests' if args.all else 'first failing test'} |")
    print("|---|---|---|---|---|")
    for m, result, first, _ in rows:
        print(f"| {m.name} | {m.path} | {m.what} | {result} | {first} |")
    survived = [m.name for m, result, _, _ in rows if result == "survived"]
    errors = [m.name for m, result, _, _ in rows if result == "error"]
    print(f"\n{len(rows) - len(survived) - len(errors)} of {len(rows)} mutants killed"
          + (f"; survived: {', '.join(survived)}" if survived else "")
          + (f"; not decided (timeout or FFCx cache error): {', '.join(errors)}" if errors else ""))
    return 1 if survived else 2 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
