"""Parameters declared once (meshes.parameter_fields): the rule as data, its words, its check, and the
error that names the field."""
import math
from dataclasses import dataclass

import pytest

from meshes.parameter_fields import ParameterError, check_declared, declared, declared_fields, holds, rule_text


@pytest.mark.parametrize("rule, good, bad", [
    (("positive",), [1e-30, 3], [0, -1.0, math.inf, math.nan, True, "1"]),
    (("non_negative",), [0, 0.0, 2.5], [-1e-30, math.nan, None]),
    (("range", 0, 1, "(]"), [1, 0.5, 1e-12], [0, 1.0000001, -0.5]),
    (("range", 0.0, 1.0, "[]"), [0.0, 1.0], [-1e-12, 1.0 + 1e-12]),
    (("range", -1, 0.5, "()"), [-0.999, 0.0, 0.4999], [-1, 0.5]),
    (("range", 0.0, 89.0, "[)"), [0.0, 88.9], [89.0, -0.1]),
])
def test_rules_hold_for_the_values_inside_only(rule, good, bad):
    assert all(holds(rule, v) for v in good), good
    assert not any(holds(rule, v) for v in bad), bad


def test_rule_words_show_the_bounds_as_declared():
    assert rule_text(("positive",)) == "must be > 0"
    assert rule_text(("non_negative",)) == "must be >= 0"
    assert rule_text(("range", 0, 1, "(]")) == "must lie in (0, 1]"
    assert rule_text(("range", 0.0, 90.0, "()")) == "must lie in (0.0, 90.0)"


@dataclass(frozen=True)
class _Toy:
    a: float = declared(1.0, unit="m", doc="a length", rule=("positive",))
    plain: float = -5.0
    b: float = declared(0.5, unit="-", doc="a fraction", rule=("range", 0, 1, "()"), scene={"default": 0.25})
    effect = "toy-effect"

    def __post_init__(self):
        check_declared(self)


def test_declared_fields_carry_their_metadata_in_field_order():
    a, b = declared_fields(_Toy)
    assert (a.name, a.default, a.metadata["unit"], a.metadata["doc"], a.metadata["rule"]) == (
        "a", 1.0, "m", "a length", ("positive",))
    assert (b.name, b.metadata["scene"]) == ("b", {"default": 0.25})
    assert [f.name for f in declared_fields(_Toy, "b")] == ["b"]


def test_a_broken_rule_names_the_field_on_the_error():
    _Toy(plain=-1.0)   # undeclared fields are not checked here
    with pytest.raises(ParameterError) as caught:
        _Toy(b=1.0)
    err = caught.value
    assert (err.owner, err.field, err.effect, err.value) == ("_Toy", "b", "toy-effect", 1.0)
    assert str(err) == "_Toy.b must lie in (0, 1) (got 1.0)"
    assert err.detail == "must lie in (0, 1) (got 1.0)"
    assert isinstance(err, ValueError)
