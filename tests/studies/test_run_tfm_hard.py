"""Hard cases of the TFM from the scenes (validation runs, `make validate`): seed 001's packed start
at alpha_s = 0.65 under the full jet, and zhao2008-slot on cells of two particle diameters. Each
must run 0.5 s without NaN or a failed step, keep 0 <= alpha_s <= alpha_max (to the solver's
BOUND_TOL) and Theta >= 0 at every step, and conserve the solids: the volume in the bed plus what
left through the outlet equals the patched volume (tfm.run's bookkeeping; the implicit upwind
transport is conservative to round-off and the Newton tolerance)."""
import json

import numpy as np
import pytest

from studies.cli import main
from studies.results import read_result
from tfm.solver import BOUND_TOL

pytestmark = pytest.mark.validate

PACKING_LIMIT = 0.65   # particles.packing_limit of zhao2008-slot


def _check(out):
    rec = json.loads((out / "run.json").read_text())
    assert rec["simulated_s"] == pytest.approx(0.5)
    lo, hi = rec["alpha_s_range"]
    assert -BOUND_TOL <= lo <= hi <= PACKING_LIMIT + BOUND_TOL
    assert rec["theta_min_m2_per_s2"] >= 0.0
    assert rec["solids_volume_m2_per_m"]["relative_imbalance"] < 1e-8
    ds = read_result(out / "result.nc")
    for name in ("pressure_drop", "bed_height", "particle_kinetic_energy"):
        assert np.all(np.isfinite(ds[name].values)), name
    return rec, ds


def test_packed_start_under_the_full_jet(tmp_path):
    """The shipped scene as seed 001 sets it: bed patched at 0.65 below H0, transported Theta."""
    out = tmp_path / "packed"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--set", "numerics.end_time=0.5",
                 "--set", "numerics.average_start=0.25", "--set", "numerics.dt_gas=5e-4"]) == 0
    _check(out)


def test_cells_of_two_particle_diameters(tmp_path):
    out = tmp_path / "zhao-2"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--set", "numerics.mesh_ratio=2",
                 "--set", "numerics.end_time=0.5", "--set", "numerics.average_start=0.25",
                 "--set", "numerics.dt_gas=5e-4", "--set", "numerics.tfm_initial_fraction=0.59",
                 "--set", "particles.bed_height=0.1094"]) == 0
    _check(out)
