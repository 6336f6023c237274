"""Value rules for scene keys: each states itself in words, so an error can say which rule broke."""
from dataclasses import dataclass

from meshes import parameter_fields


@dataclass(frozen=True)
class Rule:
    text: str

    def holds(self, value) -> bool:  # pragma: no cover - abstract
        raise NotImplementedError


@dataclass(frozen=True)
class Greater(Rule):
    bound: float = 0.0

    def holds(self, value):
        return value > self.bound


@dataclass(frozen=True)
class AtLeast(Rule):
    bound: float = 0.0

    def holds(self, value):
        return value >= self.bound


@dataclass(frozen=True)
class Between(Rule):
    """lo < value < hi (open) or lo <= value <= hi (closed)."""
    lo: float = 0.0
    hi: float = 1.0
    closed: bool = False

    def holds(self, value):
        return self.lo <= value <= self.hi if self.closed else self.lo < value < self.hi


@dataclass(frozen=True)
class OneOf(Rule):
    choices: tuple = ()

    def holds(self, value):
        return value in self.choices


@dataclass(frozen=True)
class AllOf(Rule):
    """Every element of a list is one of `choices`."""
    choices: tuple = ()

    def holds(self, value):
        return all(v in self.choices for v in value)


@dataclass(frozen=True)
class Declared(Rule):
    """The rule of an engine parameter field, kept as its plain data (meshes.parameter_fields): the
    words and the check are the engine's own."""
    data: tuple = ()

    def holds(self, value):
        return parameter_fields.holds(self.data, value)


def declared(data):
    return Declared(parameter_fields.rule_text(data), tuple(data))


@dataclass(frozen=True)
class InletSchedule(Rule):
    """Points [time s, fraction -] of the inlet velocity (coupling.boundary.inlet_schedule)."""

    def holds(self, value):
        from coupling.boundary.inlet_schedule import check_schedule
        return check_schedule(value) == ""


def inlet_schedule():
    return InletSchedule("must be empty or at least two points [time, fraction], the first at time 0, times "
                         "strictly increasing, fractions >= 0")


def positive():
    return Greater("must be > 0", 0.0)


def non_negative():
    return AtLeast("must be >= 0", 0.0)


def at_least(bound):
    return AtLeast(f"must be >= {bound}", bound)


def open_interval(lo, hi):
    return Between(f"must lie in ({lo}, {hi})", lo, hi, False)


def closed_interval(lo, hi):
    return Between(f"must lie in [{lo}, {hi}]", lo, hi, True)


def one_of(*choices):
    return OneOf("must be one of " + ", ".join(repr(c) for c in choices), tuple(choices))


def all_of(*choices):
    return AllOf("every entry must be one of " + ", ".join(repr(c) for c in choices), tuple(choices))
