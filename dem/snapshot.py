"""Particle snapshots as VTK (meshio): points with radius, velocity and angular velocity."""
from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np

from meshes.atomic import atomic_path


def write_particles_vtk(path, x, radius, v, w=None, ids=None) -> Path:
    """Write a .vtu/.vtk point cloud (vertex cells) with point data radius (m), diameter (m),
    velocity (m/s), omega (rad/s) and id; open in ParaView with a Point Gaussian or glyph filter.
    Written to a temporary name then os.replace'd, so a reader never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    x = np.asarray(x, float).reshape(-1, 3)
    n = x.shape[0]
    data = {"radius": np.asarray(radius, float), "diameter": 2 * np.asarray(radius, float),
            "velocity": np.asarray(v, float).reshape(n, 3),
            "omega": np.zeros((n, 3)) if w is None else np.asarray(w, float).reshape(n, 3),
            "id": np.arange(n) if ids is None else np.asarray(ids)}
    mesh = meshio.Mesh(points=x, cells=[("vertex", np.arange(n).reshape(-1, 1))], point_data=data)
    with atomic_path(path) as tmp:
        meshio.write(tmp, mesh, file_format="vtu" if path.suffix == ".vtu" else "vtk")
    return path


def write_snapshot(path, sim) -> Path:
    """Snapshot of a dem.engine.Simulation."""
    return write_particles_vtk(path, sim.x, sim.radius, sim.v, sim.w, sim.ids)
