"""`mpirun -n 2 spoutbed run SCENE --model tfm` gives the serial run's results to solver tolerance.

The run is the tiny zhao2008-slot TFM of test_run_tfm.py (d_m/d_p = 25, dt 5e-4 s, 3 ms) with the
jet at full speed on a bed patched at 0.59, once in this process's interpreter serially and once
under two MPI ranks (dolfinx distributes the mesh, PETSc/MUMPS solves in parallel), both with the
scene's limited second-order solids transport (its vertex bounds reduced across the ranks). Reference: the
serial run; every averaged field and time series must agree to 1e-8 of its largest magnitude (the
Newton tolerance is 1e-9 relative), the summary must be printed once, and one result.nc written.
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from studies.outputs.results import read_result

MPIRUN = shutil.which("mpirun")
ARGS = ["run", "zhao2008-slot", "--model", "tfm",
        "--set", "effects.granular-temperature-pde=off", "--set", "effects.granular-temperature-algebraic=on",
        "--set", "numerics.mesh_ratio=25", "--set", "numerics.inlet_cells=2", "--set", "numerics.dt_gas=5e-4",
        "--set", "numerics.average_start=0", "--set", "numerics.end_time=0.003",
        "--set", "numerics.tfm_initial_fraction=0.59", "--set", "outputs.snapshot_interval=0.003"]


def _spoutbed(out, ranks):
    cmd = [sys.executable, "-m", "studies.cli", *ARGS, "--out", str(out)]
    if ranks > 1:
        cmd = [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), *cmd]
    # this process has initialised MPI (singleton): its OMPI_/PMIX_ variables would tie the child to it
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)


@pytest.mark.skipif(MPIRUN is None, reason="mpirun is not installed")
def test_two_ranks_reproduce_the_serial_run(tmp_path):
    serial = _spoutbed(tmp_path / "serial", 1)
    assert serial.returncode == 0, serial.stderr[-2000:]
    parallel = _spoutbed(tmp_path / "mpi", 2)
    assert parallel.returncode == 0, parallel.stderr[-2000:]
    assert parallel.stdout.count("wrote ") == 1, parallel.stdout
    a, b = read_result(tmp_path / "serial" / "result.nc"), read_result(tmp_path / "mpi" / "result.nc")
    compared = 0
    for name in a.data_vars:
        x, y = a[name].values, b[name].values
        if x.dtype.kind != "f" or not np.isfinite(x).any():
            continue
        scale = max(np.nanmax(np.abs(x)), 1e-300)
        assert np.array_equal(np.isnan(x), np.isnan(y)), name
        assert np.nanmax(np.abs(x - y)) <= 1e-8 * scale, (name, np.nanmax(np.abs(x - y)), scale)
        compared += 1
    assert compared >= 8
    assert json.loads((tmp_path / "mpi" / "run.json").read_text())["mpi_ranks"] == 2
