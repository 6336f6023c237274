"""`spoutbed verify`: named verification cases of the engines, each against an analytic result.

A case is a function with keyword parameters (diameter, density, stiffness, restitution, ...)
returning records {name, measured, expected, rel_error, unit, note, tolerance}. ``--set`` reaches
those keywords: ``--set particles.diameter=3e-3`` and ``--set diameter=3e-3`` both set
``diameter`` (the last part of the key names it) in every selected case that takes it.
"""
import inspect
import json

from .errors import SceneError
from .overrides import parse_override


def suites() -> dict:
    """{case name: function} of every engine that has landed."""
    from dem.verification import CASES as dem_cases
    return {f"dem.{name}": fn for name, fn in dem_cases.items()}


def slow_cases() -> set:
    """Cases that take minutes: run only when named."""
    from dem.verification import SLOW
    return {f"dem.{name}" for name in SLOW}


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


def select(names, cases) -> dict:
    if not names:
        slow = slow_cases()
        return {k: v for k, v in cases.items() if k not in slow}
    chosen = {}
    for name in names:
        hits = {k: v for k, v in cases.items() if name in (k, k.split(".", 1)[1]) or k.startswith(name + ".")}
        if not hits:
            raise SceneError("CASE", "unknown verification case (known: " + ", ".join(cases) + ")", name)
        chosen.update(hits)
    return chosen


def check_keywords(cases: dict, items):
    """Refuse, before anything runs, a --set that no selected case takes."""
    accepted = set().union(*(keywords(fn) for fn in cases.values()))
    for k in _overrides(items):
        if k not in accepted:
            raise SceneError(f"--set {k}", "no selected verification case takes it (they take: "
                             + ", ".join(sorted(accepted)) + ")")


def run_cases(cases: dict, items=()) -> list:
    kw = _overrides(items)
    records = []
    for name, fn in cases.items():
        mine = {k: v for k, v in kw.items() if k in keywords(fn)}
        records += [{"case": name, **rec} for rec in fn(**mine)]
    return records


def listing(cases) -> str:
    lines = []
    for name, fn in cases.items():
        doc = (inspect.getdoc(fn) or "").splitlines()
        lines.append(f"{name}: {doc[0] if doc else ''}")
        lines.append("    " + ", ".join(f"{k}={v!r}" for k, v in keywords(fn).items()))
    return "\n".join(lines)


def table(records) -> str:
    head = (f"{'case':28s} {'quantity':40s} {'measured':>12s} {'expected':>12s} {'rel.err':>9s} "
            f"{'tol':>7s}  verdict")
    lines = [head, "-" * len(head)]
    for r in records:
        tol = r.get("tolerance")
        verdict = "-" if tol is None else ("ok" if r["rel_error"] <= tol else "FAIL")
        lines.append(f"{r['case']:28s} {r['name'][:40]:40s} {r['measured']:12.6g} {r['expected']:12.6g} "
                     f"{r['rel_error']:9.2e} {'' if tol is None else format(tol, '7.0e'):>7s}  {verdict}"
                     + (f"  [{r['unit']}]" if r.get("unit") else ""))
    return "\n".join(lines)


def to_json(records) -> str:
    return json.dumps(records, indent=2)


def all_within_tolerance(records) -> bool:
    return all(r["rel_error"] <= r["tolerance"] for r in records if r.get("tolerance") is not None)
