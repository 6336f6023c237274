"""Hard cases of CFD-DEM from the scenes (validation runs, `make validate`): the 85 m/s jet of
vila-pseudo2d through an orifice one particle diameter wide, and zhao2008-slot on cells of two
particle diameters with the smoothed void fraction. Each must run to its end without NaN, keep
the void fraction the gas sees within [clip_min, 1] and account for every particle."""
import numpy as np
import pytest

from finished_run import finished_run
from studies.cli import main

pytestmark = pytest.mark.validate


def _check(out, n_particles):
    rec, ds = finished_run(out)
    lo, hi = rec["void_fraction_range"]
    assert rec["void_fraction_clip"] <= lo <= hi <= 1.0
    assert rec["particles_in_bed"] + rec["particles_removed"] == n_particles
    return rec, ds


def test_vila_85_m_per_s_jet_half_a_second(tmp_path):
    out = tmp_path / "vila"
    assert main(["run", "vila-pseudo2d", "--model", "dem", "--out", str(out), "--set", "numerics.end_time=0.5",
                 "--set", "numerics.average_start=0.25", "--set", "outputs.snapshot_interval=0.1"]) == 0
    rec, ds = _check(out, 42016)
    # the jet is carried into the bed: the averaged gas speed near the orifice is of the inlet's order
    assert np.nanmax(ds["gas_velocity_z"].values) > 20.0


def test_zhao_on_cells_of_two_particle_diameters(tmp_path):
    out = tmp_path / "zhao-2"
    assert main(["run", "zhao2008-slot", "--model", "dem", "--out", str(out), "--set", "numerics.mesh_ratio=2",
                 "--set", "numerics.end_time=0.3", "--set", "numerics.average_start=0.2",
                 "--set", "outputs.snapshot_interval=0.1"]) == 0
    _check(out, 15950)
