"""How loud the libraries are: quiet unless `spoutbed --verbose`.

A first run compiles the gas forms: FFCx hands each to cffi, whose build (setuptools' distutils)
raises the root logger to INFO and logs every compiler command ("INFO:root:x86_64-linux-gnu-gcc
..."), through the stderr handler that ``import ffcx`` installs with ``logging.basicConfig()``.
`configure` installs that handler first, with a level of its own (WARNING, or INFO when verbose):
distutils moves the root logger's level, never a handler's, so its INFO lines stop at the handler.
The loggers of ffcx, ufl, dolfinx and numba and the root logger get the same level.

Verbosity reaches the `spoutbed run` subprocesses of a sweep through the environment variable
VERBOSE_ENV ("1"), which `configure(True)` sets and `configure` honours.
"""
from __future__ import annotations

import logging
import os
import sys

LIBRARIES = ("ffcx", "ufl", "dolfinx", "numba")
VERBOSE_ENV = "SPOUTBED_VERBOSE"
FORMAT = logging.BASIC_FORMAT   # "LEVEL:logger:message", as ffcx's basicConfig() writes them


def verbose_requested(flag: bool) -> bool:
    """True when --verbose was given here or to the process that started this one."""
    return bool(flag) or os.environ.get(VERBOSE_ENV) == "1"


def configure(verbose: bool = False) -> int:
    """Set the level of the root logger, of its stderr handler and of LIBRARIES' loggers: INFO when
    ``verbose`` (or VERBOSE_ENV is "1"), WARNING otherwise; returns the level."""
    verbose = verbose_requested(verbose)
    level = logging.INFO if verbose else logging.WARNING
    if verbose:
        os.environ[VERBOSE_ENV] = "1"
    root = logging.getLogger()
    streams = [h for h in root.handlers if type(h) is logging.StreamHandler]   # basicConfig's, or ours
    if not streams:
        streams = [logging.StreamHandler(sys.stderr)]
        streams[0].setFormatter(logging.Formatter(FORMAT))
        root.addHandler(streams[0])
    for handler in streams:   # other handlers (a test runner's capture) are left as they are
        handler.setLevel(level)
    root.setLevel(level)
    for name in LIBRARIES:
        logging.getLogger(name).setLevel(level)
    return level
