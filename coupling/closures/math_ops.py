"""Small math namespaces that let one closure formula serve UFL, numba and plain Python.

A closure such as a drag law is written once as ``law(ops, a, b, ...)`` using only the names below.
Called with ``UFL_OPS`` and UFL operands it builds a UFL expression (the TFM forms); compiled by
``coupling.closures.drag.jit_law`` with ``NUMBA_OPS`` it becomes a scalar numba function (per particle in
CFD-DEM); with ``PY_OPS`` it evaluates plain floats (documentation, quick checks); with ``NUMPY_OPS``
numpy arrays elementwise (a coefficient at every cell of a mesh).

Names: sqrt, exp, log (natural), log10, atan, pow(a, b) = a**b, lt/le/gt/ge(a, b) conditions,
where(condition, if_true, if_false), and pi.

``NUMBA_OPS`` is a real module object because numba resolves attribute access on modules passed as
arguments (``ops.sqrt``) at compile time; its functions are compiled with ``error_model="numpy"`` so
that an unused branch of a ``where`` that divides by zero yields inf instead of raising.
"""
import math
import types

import numpy as np
from numba import njit

_jit = njit(error_model="numpy", inline="always")


def _make_ufl_ops():
    import ufl

    return types.SimpleNamespace(
        name="ufl",
        sqrt=ufl.sqrt, exp=ufl.exp, log=ufl.ln, log10=lambda x: ufl.ln(x) / math.log(10.0),
        atan=ufl.atan, pow=lambda a, b: a ** b,
        lt=ufl.lt, le=ufl.le, gt=ufl.gt, ge=ufl.ge, where=ufl.conditional, pi=math.pi,
    )


def _make_numba_ops():
    mod = types.ModuleType("spoutbed_numba_ops")
    mod.name = "numba"
    mod.sqrt = _jit(lambda x: np.sqrt(x))
    mod.exp = _jit(lambda x: np.exp(x))
    mod.log = _jit(lambda x: np.log(x))
    mod.log10 = _jit(lambda x: np.log10(x))
    mod.atan = _jit(lambda x: np.arctan(x))
    mod.pow = _jit(lambda a, b: a ** b)
    mod.lt = _jit(lambda a, b: a < b)
    mod.le = _jit(lambda a, b: a <= b)
    mod.gt = _jit(lambda a, b: a > b)
    mod.ge = _jit(lambda a, b: a >= b)
    mod.where = _jit(lambda c, a, b: a if c else b)
    mod.pi = math.pi
    return mod


PY_OPS = types.SimpleNamespace(
    name="python",
    sqrt=math.sqrt, exp=math.exp, log=math.log, log10=math.log10, atan=math.atan,
    pow=lambda a, b: a ** b,
    lt=lambda a, b: a < b, le=lambda a, b: a <= b, gt=lambda a, b: a > b, ge=lambda a, b: a >= b,
    where=lambda c, a, b: a if c else b, pi=math.pi,
)
NUMBA_OPS = _make_numba_ops()
NUMPY_OPS = types.SimpleNamespace(
    name="numpy",
    sqrt=np.sqrt, exp=np.exp, log=np.log, log10=np.log10, atan=np.arctan, pow=np.power,
    lt=np.less, le=np.less_equal, gt=np.greater, ge=np.greater_equal, where=np.where, pi=math.pi,
)
"""Elementwise over numpy arrays (a closure evaluated at every cell at once)."""


class _LazyUFL:
    """UFL_OPS built on first use, so that numba-only users never import ufl."""

    _ops = None

    def __getattr__(self, name):
        if _LazyUFL._ops is None:
            _LazyUFL._ops = _make_ufl_ops()
        return getattr(_LazyUFL._ops, name)


UFL_OPS = _LazyUFL()
