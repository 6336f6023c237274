"""Engine parameters declared once, shared by every layer: a dataclass field that carries its unit,
a one-line doc and its rule as plain data. The engine checks the rule (``check_declared``) and raises
``ParameterError`` naming the class and the field; studies/ builds the scene's effect catalog from
the same fields (studies.scene.effects.declared_params), so a default, unit, doc or rule is written
in one place only.

A floor of meshes (standard library only) because dem, coupling and tfm all stand on it and may
import of meshes only its floors (tests/test_layers.py).

Rules are tuples, read as:

  ("positive",)            a finite number > 0
  ("non_negative",)        a finite number >= 0
  ("range", lo, hi, ends)  a finite number between lo and hi; ends is "()", "[]", "(]" or "[)"
                           (open or closed at each end)

``scene``: how a scene gives the parameter where that differs from the engine field (a dict with
any of name, unit, default, doc): the default of a field the engine requires or takes None for ("as
the particle-particle value"), or a length the scene gives in particle diameters. The rule is the
field's in either form.
"""
from __future__ import annotations

import dataclasses
import math

_TEXT = {"positive": "must be > 0", "non_negative": "must be >= 0"}

UP_TO_ONE = ("range", 0, 1, "(]")
"""The rule of a number in (0, 1]: a restitution coefficient, a turbulence intensity."""


_NOT_GIVEN = object()


class ParameterError(ValueError):
    """An engine parameter breaks its rule: ``owner`` is the class (or function) name, ``field`` the
    field (or argument) name, ``rule`` the rule in words, ``value`` what was given, ``detail`` the
    message after "owner.field " (the rule and the value); ``effect`` the effect name of the owner
    (its class attribute ``effect``) or None."""

    def __init__(self, owner, field, rule, value=_NOT_GIVEN, effect=None):
        shown = "" if value is _NOT_GIVEN else f" (got {value!r})"
        self.owner, self.field, self.rule, self.effect, self.detail = owner, field, rule, effect, rule + shown
        super().__init__(f"{owner}.{field} {self.detail}")
        self.value = None if value is _NOT_GIVEN else value


def fail(obj, field, rule, value=_NOT_GIVEN, error=ParameterError):
    """Raise ``error`` (ParameterError or a subclass) for ``obj.field`` breaking ``rule`` (words)."""
    raise error(type(obj).__name__, field, rule, value, getattr(type(obj), "effect", None))


def declared(default=dataclasses.MISSING, *, unit, doc, rule=None, scene=None):
    """A dataclass field with its unit, one-line doc, rule (module docstring) and scene form."""
    metadata = {"unit": unit, "doc": doc, "rule": rule, "scene": dict(scene or {})}
    return dataclasses.field(default=default, metadata=metadata)


def rule_text(rule) -> str:
    """The rule in words: "must be > 0", "must lie in (0, 1]" (bounds as declared)."""
    if rule[0] == "range":
        _, lo, hi, ends = rule
        return f"must lie in {ends[0]}{lo}, {hi}{ends[1]}"
    return _TEXT[rule[0]]


def holds(rule, value) -> bool:
    """Whether ``value`` (a finite number, not a bool) keeps ``rule``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return False
    if rule[0] == "positive":
        return value > 0
    if rule[0] == "non_negative":
        return value >= 0
    _, lo, hi, ends = rule
    above = value >= lo if ends[0] == "[" else value > lo
    below = value <= hi if ends[1] == "]" else value < hi
    return above and below


def declared_fields(cls, *names):
    """The fields of dataclass ``cls`` declared with ``declared``, in field order (only ``names`` if
    given, in that order)."""
    fields = {f.name: f for f in dataclasses.fields(cls) if "unit" in f.metadata}
    return [fields[n] for n in names] if names else list(fields.values())


def check_declared(obj, error=ParameterError):
    """``error`` for the first declared field of ``obj`` whose value breaks its rule."""
    for f in declared_fields(type(obj)):
        rule, value = f.metadata["rule"], getattr(obj, f.name)
        if rule is not None and not holds(rule, value):
            fail(obj, f.name, rule_text(rule), value, error)
