"""studies.runs.particle_averages: particles binned onto the averaging grid, time-averaged, with the
front and back walls' load per wall and unit area; the expected values are worked out by hand."""
import numpy as np
import pytest

from studies.runs.particle_averages import ParticleAverager

H, D = 0.01, 0.015
X, Z = np.array([-0.005, 0.005]), np.array([0.005, 0.015])   # 2 x 2 bins of 10 mm, the full depth D


def _two_beads():
    x = np.array([[0.004, 0.001, 0.002], [0.006, 0.014, 0.008]])   # both in the bin x > 0, z < 10 mm
    v = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 3.0]])
    return x, v, np.full(2, 2e-9), np.full(2, 5e-6)


def test_the_walls_shear_and_normal_stress_are_per_wall_and_unit_area():
    """Loads (F_x, F_y, F_z, |F_n|) of 0.02 N and 0.04 N normal with -0.004 N and -0.008 N of shear, held
    for 1 ms then 3 ms with the second bead off the walls: time-averaged sum of F_z over the bin
    = (1 (-0.012) + 3 (-0.004)) / 4 = -0.006 N over the two walls' 2 h^2 = 2e-4 m2: -30 Pa; normal
    (1 0.06 + 3 0.02) / 4 = 0.03 N: 150 Pa."""
    avg = ParticleAverager(X, Z, D, min_particles=1, wall_loads=True)
    x, v, vol, m = _two_beads()
    loads = np.array([[0.0, 0.02, -0.004, 0.02], [0.0, -0.04, -0.008, 0.04]])
    avg.sample(x, v, vol, m, loads)
    avg.add(1e-3)
    loads[1] = 0.0
    avg.sample(x, v, vol, m, loads)
    avg.add(3e-3)
    f = avg.fields()
    assert f["front_back_wall_shear_z"][0, 1] == pytest.approx(-30.0)
    assert f["front_back_wall_normal_stress"][0, 1] == pytest.approx(150.0)
    assert f["solids_fraction"][0, 1] == pytest.approx(4e-9 / (H * H * D))
    assert f["solids_velocity_z"][0, 1] == pytest.approx(2.0)
    assert f["granular_temperature"][0, 1] == pytest.approx(1.0 / 3.0)   # <(v_z - 2)^2> / 3
    assert np.isnan(f["front_back_wall_shear_z"][1, 0])                  # no bead ever there


def test_without_front_and_back_walls_there_are_no_wall_fields():
    avg = ParticleAverager(X, Z, D)
    x, v, vol, m = _two_beads()
    avg.sample(x, v, vol, m)
    avg.add(1e-3)
    assert "front_back_wall_shear_z" not in avg.fields() and avg.acc.shape[1] == 6


def test_a_checkpoint_from_before_the_wall_loads_gives_nan_loads_not_zero():
    old = ParticleAverager(X, Z, D)
    x, v, vol, m = _two_beads()
    old.sample(x, v, vol, m)
    old.add(1e-3)
    new = ParticleAverager(X, Z, D, wall_loads=True)
    new.load(old.state())
    f = new.fields()
    assert f["solids_fraction"][0, 1] == pytest.approx(old.fields()["solids_fraction"][0, 1])
    assert np.isnan(f["front_back_wall_shear_z"]).all()
