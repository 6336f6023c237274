"""The libraries' logs stay quiet unless `spoutbed --verbose` (studies/log_levels.py): a first run
compiles its forms without a line of the compiler's commands on stderr."""
import logging
import os
import pathlib
import subprocess
import sys

import pytest

from studies import log_levels

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def bare_root(monkeypatch):
    """The root logger without handlers, restored afterwards; VERBOSE_ENV unset."""
    root = logging.getLogger()
    saved = root.handlers[:], root.level, {n: logging.getLogger(n).level for n in log_levels.LIBRARIES}
    monkeypatch.delenv(log_levels.VERBOSE_ENV, raising=False)
    root.handlers = [h for h in root.handlers if type(h) is not logging.StreamHandler]
    yield root
    root.handlers, root.level = saved[0], saved[1]
    for name, level in saved[2].items():
        logging.getLogger(name).setLevel(level)


def _emitted(root, level):
    """Whether a record of ``level`` from the root logger passes the stderr handler of configure."""
    [handler] = [h for h in root.handlers if type(h) is logging.StreamHandler]
    return root.isEnabledFor(level) and handler.level <= level


def test_quiet_even_when_distutils_raises_the_root_level(bare_root):
    """Without --verbose the handler drops INFO even after the root logger is set to INFO, as cffi's
    build does while it compiles; WARNING passes; the libraries' loggers are at WARNING."""
    assert log_levels.configure(False) == logging.WARNING
    bare_root.setLevel(logging.INFO)          # what distutils' set_verbosity(1) does
    assert not _emitted(bare_root, logging.INFO) and _emitted(bare_root, logging.WARNING)
    assert all(logging.getLogger(n).level == logging.WARNING for n in log_levels.LIBRARIES)


def test_verbose_lets_info_through_and_reaches_subprocesses(bare_root):
    assert log_levels.configure(True) == logging.INFO
    assert _emitted(bare_root, logging.INFO) and os.environ[log_levels.VERBOSE_ENV] == "1"
    os.environ.pop(log_levels.VERBOSE_ENV)


def test_a_first_run_prints_no_compiler_lines(tmp_path):
    """`spoutbed verify coupling.ergun_packed_bed` with an empty form cache (XDG_CACHE_HOME): its
    forms are compiled (the cache fills) and stderr holds no 'INFO:' line (with --verbose, about 50)."""
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache"), "NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    env.pop(log_levels.VERBOSE_ENV, None)
    done = subprocess.run([sys.executable, "-m", "studies.cli", "verify", "coupling.ergun_packed_bed"], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert list((tmp_path / "cache" / "fenics").glob("*.so")), "no form was compiled: the test proves nothing"
    assert "INFO:" not in done.stderr, done.stderr[:500]
