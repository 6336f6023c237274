"""Hard cases of the TFM from the scenes (validation runs, `make validate`): seed 001's packed start
at alpha_s = 0.65 under the full jet, the 85 m/s jet of vila-pseudo2d through its 2 mm orifice,
zhao2008-slot on cells of two particle diameters, and the axisymmetric conical bed. Each
must run 0.5 s without NaN or a failed step, keep alpha_s >= 0 (to the solver's BOUND_TOL) and
above alpha_max by no more than the largest gas pressure drop of the run compresses the soft
packing bound (tfm.closures.frictional_stress.PACKING_STIFFNESS: the 2 s runs of 2026-12-17 stay
6e-5 to 1.3e-4 above it under pressure drops up to 9e4 Pa at the start), and Theta >= 0 at every step, and conserve the solids: the volume in the bed plus what
left through the outlet equals the patched volume (tfm.run's bookkeeping; the implicit upwind
transport is conservative to round-off and the Newton tolerance)."""
import tomllib

import numpy as np
import pytest

from finished_run import finished_run
from studies.cli import main
from tfm.closures.frictional_stress import PACKING_STIFFNESS
from tfm.solver import BOUND_TOL

pytestmark = pytest.mark.validate

def _check(out):
    rec, ds = finished_run(out, ("pressure_drop", "bed_height", "particle_kinetic_energy"))
    packing_limit = tomllib.loads(ds.attrs["scene"])["particles"]["packing_limit"]   # of the run's resolved scene
    assert rec["simulated_s"] == pytest.approx(0.5)
    lo, hi = rec["alpha_s_range"]
    # above the packing limit only as far as the largest load on the solids, the gas pressure drop
    # across the bed, compresses the soft packing bound
    load = float(np.nanmax(ds["pressure_drop"].values))
    assert -BOUND_TOL <= lo <= hi <= packing_limit + load / PACKING_STIFFNESS
    assert rec["theta_min_m2_per_s2"] >= 0.0
    volume = rec.get("solids_volume_m2_per_m") or rec["solids_volume_m3"]   # planar or axisymmetric runs
    assert volume["relative_imbalance"] < 1e-8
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


def test_vila_85_m_per_s_jet_half_a_second(tmp_path):
    """vila-pseudo2d's 85 m/s jet through the 2 mm orifice (one cell, P2-P1), the bed patched at
    0.59 (the settled DEM bed's packing), on cells of 4 d_p away from the orifice (the TFM has no
    particle-size floor on its cells; 2,820 cells) with steps of 1e-4 s, cut when Newton needs it.
    Besides the checks of every hard case, the jet must be carried into the bed: the averaged gas
    speed near the orifice is of the inlet's order (as the CFD-DEM hard case asks)."""
    out = tmp_path / "vila"
    assert main(["run", "vila-pseudo2d", "--model", "tfm", "--out", str(out), "--set", "numerics.mesh_ratio=4",
                 "--set", "numerics.dt_gas=1e-4", "--set", "numerics.tfm_initial_fraction=0.59",
                 "--set", "numerics.end_time=0.5", "--set", "numerics.average_start=0.25",
                 "--set", "outputs.snapshot_interval=0.1"]) == 0
    rec, ds = _check(out)
    assert np.nanmax(ds["gas_velocity_z"].values) > 20.0


def test_conical_bed_half_a_second(tmp_path):
    """The conical scene as shipped through the axisymmetric TFM (tfm/form_geometry.py; the transported
    Theta with the skew-symmetric convection: with the advective one every variant tried stopped within
    0.31 s, docs/tfm.md), 0.5 s from the bed patched at 0.65 under the 40 m/s jet."""
    out = tmp_path / "conical"
    assert main(["run", "conical", "--model", "tfm", "--out", str(out), "--set", "numerics.end_time=0.5",
                 "--set", "numerics.average_start=0.25"]) == 0
    rec, ds = _check(out)
    assert rec["coordinates"] == "axisymmetric"
    assert np.nanmax(ds["gas_velocity_z"].values) > 20.0   # the jet enters the bed

