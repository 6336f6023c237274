"""`spoutbed verify`: named verification cases of the engines, each against an analytic result.

Suites: ``dem.*`` (dem/verification.py, the DEM engine; studies/runs/verify_dem.py adds the packing
fraction of the settled zhao2008-slot bed, a reference case's bed), ``coupling.*``
(coupling/verification.py, CFD-DEM: terminal velocity, Ergun, fluidised plateau, momentum exchange;
coupling/verification_interphase.py adds Saffman, Magnus, rotational drag and the Di Felice, Beetstra
and Koch-Hill packed beds; coupling/verification_turbulence.py the k-epsilon model's decaying
homogeneous turbulence) and ``tfm.*`` (tfm/verification.py, two-fluid model: manufactured
solution, Haff cooling, closures, solids mass). Each module declares ``CASES`` {name: function} and ``SLOW`` (names run only when
asked for).

A case is a function with keyword parameters (diameter, density, stiffness, restitution, ...)
returning records {name, measured, expected, rel_error, unit, note, tolerance}. ``--set`` reaches
those keywords: ``--set particles.diameter=3e-3`` and ``--set diameter=3e-3`` both set
``diameter`` (the last part of the key names it) in every selected case that takes it.
A case is named by its full name (``coupling.terminal_velocity``) or its name without the suite
(``terminal_velocity``); a suite's name (``coupling``) selects its cases but the slow ones, which run
only when named themselves.
"""
import importlib
import inspect
import json
import math
import textwrap

from ..citations import cite
from ..errors import RunFailed, SceneError
from ..scene.overrides import parse_override

SUITES = ("dem", "coupling", "tfm")
"""The engines' verification modules, ``SUITE.verification``; a case is shown as ``SUITE.NAME``."""
ADDED = {"dem": ("studies.runs.verify_dem",),
         "coupling": ("coupling.verification_interphase", "coupling.verification_turbulence",
                      "coupling.verification_coarse_graining")}
"""Modules whose cases join a suite after the engine's own: studies.runs.verify_dem (cases on a reference
case's bed rather than on the engine alone), coupling.verification_interphase (the optional
interphase effects and the drag laws beyond Ergun), coupling.verification_turbulence (the gas's
k-epsilon model, not yet coupled into either model: decaying homogeneous turbulence),
coupling.verification_coarse_graining (minimum fluidisation with parcels of s = 1, 2, 3)."""


def _modules() -> dict:
    """{suite: [its modules]}: the engine's ``SUITE.verification`` first, then those ADDED to it."""
    return {suite: [importlib.import_module(name) for name in (f"{suite}.verification",) + ADDED.get(suite, ())]
            for suite in SUITES}


def suites() -> dict:
    """{case name: function} of every suite, names prefixed with the suite."""
    return {f"{suite}.{name}": fn for suite, mods in _modules().items() for mod in mods
            for name, fn in mod.CASES.items()}


def slow_cases() -> set:
    """Cases that take a minute or more: run only when named (or their suite is)."""
    return {f"{suite}.{name}" for suite, mods in _modules().items() for mod in mods
            for name in getattr(mod, "SLOW", ())}


def keywords(fn) -> dict:
    """{name: default} of the keyword parameters a case takes."""
    return {n: p.default for n, p in inspect.signature(fn).parameters.items()
            if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)}


def _overrides(items) -> dict:
    kw = {}
    for item in items:
        key = item.partition("=")[0]
        parts, value = parse_override(item if "." in key else "case." + item)
        kw[parts[-1]] = value
    return kw


def select(names, cases, include_slow=False) -> dict:
    """The cases named (see the module docstring); with no names every case but the slow ones
    (all of them when ``include_slow``, as for --list)."""
    slow = set() if include_slow else slow_cases()
    if not names:
        return {k: v for k, v in cases.items() if k not in slow}
    chosen = {}
    for name in names:
        hits = {k: v for k, v in cases.items() if name in (k, k.split(".", 1)[1])
                or (k.startswith(name + ".") and k not in slow)}
        if not hits and any(k.startswith(name + ".") for k in cases):
            continue                               # a suite whose cases are all slow
        if not hits:
            raise SceneError("CASE", "unknown verification case (known: " + ", ".join(cases) + ")", name)
        chosen.update(hits)
    return chosen


POSITIVE = frozenset({"diameter", "radius", "radius_2", "density", "density_2", "stiffness", "youngs_modulus",
                      "viscosity", "rho", "speed", "steps_per_contact", "phases", "cells"})
"""Case keywords that are sizes, material constants, speeds or counts: finite and above zero."""


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def check_keywords(cases: dict, items):
    """Refuse, before anything runs, a --set that no selected case takes, a value that is not a
    number where the cases' default is one (nor a whole number where it is one), and a POSITIVE
    keyword that is not finite and above 0."""
    accepted = set().union(*(keywords(fn) for fn in cases.values()))
    for k, value in _overrides(items).items():
        if k not in accepted:
            raise SceneError(f"--set {k}", "no selected verification case takes it (they take: "
                             + ", ".join(sorted(accepted)) + ")")
        numbers = [keywords(fn)[k] for fn in cases.values() if _is_number(keywords(fn).get(k))]
        given = f"(given {k}={value!r})"
        if numbers and not _is_number(value):
            raise SceneError(f"--set {k}", f"must be a number (the case's default is {numbers[0]!r}) {given}")
        if numbers and all(isinstance(d, int) for d in numbers) and isinstance(value, float):
            raise SceneError(f"--set {k}", f"must be a whole number (the case's default is {numbers[0]!r}) {given}")
        if k in POSITIVE and _is_number(value) and not (math.isfinite(value) and value > 0):
            raise SceneError(f"--set {k}", f"must be a finite number > 0 {given}")


def run_cases(cases: dict, items=(), debug=False) -> list:
    kw = _overrides(items)
    records = []
    for name, fn in cases.items():
        mine = {k: v for k, v in kw.items() if k in keywords(fn)}
        try:
            found = fn(**mine)
        except ValueError as exc:   # an engine refused a value given by --set (bad input, exit 2)
            if not mine:
                raise
            given = ", ".join(f"{k}={v!r}" for k, v in mine.items())
            raise SceneError("--set", f"{name} with {given}: {exc}") from None
        except Exception as exc:    # the case broke down with the values given by --set (exit 1)
            if not mine or debug:
                raise
            given = ", ".join(f"{k}={v!r}" for k, v in mine.items())
            raise RunFailed(f"verify {name} with {given}: {type(exc).__name__}: {exc} (without these "
                            "values the case runs; --debug shows the traceback)") from None
        records += [{"case": name, **rec, "note": cite(rec.get("note", ""))} for rec in found]
    return records


def listing(cases) -> str:
    """Each case's name, the first paragraph of its docstring (what it compares against) and its
    keyword parameters; slow cases are marked."""
    slow = slow_cases()
    lines = []
    for name, fn in cases.items():
        paragraph = cite(" ".join((inspect.getdoc(fn) or "").split("\n\n")[0].split()))
        mark = " [slow: runs only when named]" if name in slow else ""
        lines.append(f"{name}{mark}")
        lines += textwrap.wrap(paragraph, 100, initial_indent="    ", subsequent_indent="    ")
        lines.append("    " + (", ".join(f"{k}={v!r}" for k, v in keywords(fn).items()) or "(no parameters)"))
    return "\n".join(lines)


def table(records) -> str:
    head = (f"{'case':32s} {'quantity':40s} {'measured':>12s} {'expected':>12s} {'rel.err':>9s} "
            f"{'tol':>7s}  verdict")
    lines = [head, "-" * len(head)]
    for r in records:
        tol = r.get("tolerance")
        verdict = "-" if tol is None else ("ok" if r["rel_error"] <= tol else "FAIL")
        lines.append(f"{r['case']:32s} {r['name'][:40]:40s} {r['measured']:12.6g} {r['expected']:12.6g} "
                     f"{r['rel_error']:9.2e} {'' if tol is None else format(tol, '7.0e'):>7s}  {verdict}"
                     + (f"  [{r['unit']}]" if r.get("unit") else ""))
    return "\n".join(lines)


def to_json(records) -> str:
    return json.dumps(records, indent=2)


def all_within_tolerance(records) -> bool:
    return all(r["rel_error"] <= r["tolerance"] for r in records if r.get("tolerance") is not None)
