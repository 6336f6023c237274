"""Fixtures shared by the tests of every layer."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

MPIRUN = shutil.which("mpirun")

JIT_WAIT_S = 1800
"""How long a process of the test session waits for a form another one is compiling (s)."""


def pytest_configure(config):
    """Give the session a dolfinx JIT configuration of its own, with a long wait.

    `make test` runs the tests in parallel workers (pytest-xdist). When two processes compile the
    same form at once, FFCx's cache makes the second wait for the first's module, by default 10 s
    (dolfinx.jit's "timeout"), and then fail with a TimeoutError; a TFM Jacobian takes longer than
    that to compile on an empty cache. dolfinx reads its JIT parameters from
    $XDG_CONFIG_HOME/dolfinx/dolfinx_jit_parameters.json: the controller (not a worker, which
    inherits it) points XDG_CONFIG_HOME at a folder of the session's holding that file, before the
    workers start, so the workers and every command line they run wait up to JIT_WAIT_S.
    """
    if hasattr(config, "workerinput"):
        return
    home = Path(tempfile.mkdtemp(prefix="spoutbed-tests-config-"))
    (home / "dolfinx").mkdir()
    (home / "dolfinx" / "dolfinx_jit_parameters.json").write_text(json.dumps({"timeout": JIT_WAIT_S}))
    config._spoutbed_config_home = home
    os.environ["XDG_CONFIG_HOME"] = str(home)


def pytest_unconfigure(config):
    """Remove the session's configuration folder (pytest_configure)."""
    home = getattr(config, "_spoutbed_config_home", None)
    if home is not None:
        shutil.rmtree(home, ignore_errors=True)


@pytest.fixture
def run_ranks(tmp_path):
    """run_ranks(source, ranks) runs the Python ``source`` as a script (its first argument: a path
    stem in tmp_path, ``stem.RANK.npz`` for what each rank saves) on ``ranks`` MPI ranks (under
    mpirun when ranks > 1; skipped without mpirun) and returns the stem. The child gets a clean MPI
    environment (this process may be an MPI singleton) and the checkout on its path."""
    def run(source, ranks):
        if ranks > 1 and MPIRUN is None:
            pytest.skip("mpirun is not installed")
        script = tmp_path / "script.py"
        script.write_text(source)
        stem = tmp_path / f"n{ranks}"
        cmd = [sys.executable, str(script), str(stem)]
        if ranks > 1:
            cmd = [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), *cmd]
        env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
        env["PYTHONPATH"] = os.pathsep.join([os.getcwd(), env.get("PYTHONPATH", "")])
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
        assert done.returncode == 0, done.stderr[-2000:]
        return stem
    return run
