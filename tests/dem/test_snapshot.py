"""VTK particle snapshots via meshio."""
import meshio
import numpy as np

from dem.snapshot import write_particles_vtk, write_snapshot
from dem.engine import Simulation

from conftest import free_space_config


def test_vtu_roundtrip(tmp_path):
    sim = Simulation(free_space_config(n=2), np.array([[0, 0, 0], [0.01, 0, 0.0]]),
                     np.array([[1, 2, 3], [4, 5, 6.0]]))
    sim.w[:] = [[0, 0, 7], [0, 0, 8]]
    path = write_snapshot(tmp_path / "p_0001.vtu", sim)
    m = meshio.read(path)
    np.testing.assert_allclose(m.points, sim.x)
    np.testing.assert_allclose(m.point_data["radius"], 1e-3)
    np.testing.assert_allclose(m.point_data["velocity"], sim.v)
    np.testing.assert_allclose(m.point_data["omega"], sim.w)
    assert list(tmp_path.iterdir()) == [path]            # no temporary file left
    legacy = write_particles_vtk(tmp_path / "p.vtk", sim.x, sim.radius, sim.v)
    assert meshio.read(legacy).points.shape == (2, 3)
