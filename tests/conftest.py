"""Fixtures shared by the tests of every layer."""
import os
import shutil
import subprocess
import sys

import pytest

MPIRUN = shutil.which("mpirun")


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
