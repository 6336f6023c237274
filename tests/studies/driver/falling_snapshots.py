"""The falling body of test_driver_loop (x = g t^2 / 2, v = g t) as a model whose snapshots are
what a run writes, through the same writers: its fields as a dolfinx XDMF + HDF5 step
(meshes.export.write_fields_xdmf) on a unit square of 2 x 2 squares cut into 8 triangles,
pressure = x (1 + X) (CG1), gas_velocity = (v, -x) (P2) and, per cell as the TFM's, solids_fraction
= x X at the cell's centroid (DG0); with ``FallingBed``, also its particles as particles.vtu
(dem.snapshot.write_snapshot, as run_dem writes them). Shared by the tests that read the series
(test_snapshot_series with meshio, test_snapshot_paraview with ParaView)."""
from types import SimpleNamespace

import numpy as np
from mpi4py import MPI

from test_driver_loop import Falling

RADII = (1.0e-3, 1.5e-3, 2.0e-3, 2.5e-3, 3.0e-3)   # m, of the particles of FallingBed
TOP = 0.5                                         # m, the particles' height at rest


class FallingFields(Falling):
    """The falling body whose snapshot is a dolfinx XDMF of three fields made of its state."""

    def snapshot(self, folder, t):
        from dolfinx import fem, mesh
        from meshes.export import write_fields_xdmf
        self.snapshots.append((folder.name, t))
        square = mesh.create_unit_square(MPI.COMM_WORLD, 2, 2)
        p = fem.Function(fem.FunctionSpace(square, ("CG", 1)), name="pressure")
        u = fem.Function(fem.VectorFunctionSpace(square, ("CG", 2)), name="gas_velocity")
        a = fem.Function(fem.FunctionSpace(square, ("DG", 0)), name="solids_fraction")
        x, v = self.x, self.v
        p.interpolate(lambda X: x * (1.0 + X[0]))
        u.interpolate(lambda X: np.vstack([np.full(X.shape[1], v), np.full(X.shape[1], -x)]))
        a.interpolate(lambda X: x * X[0])
        return [write_fields_xdmf(folder, "fields", square, [p, u, a], t)]


class FallingBed(FallingFields):
    """The falling body with, beside its fields, a row of particles of radii RADII falling with it:
    particle i at (0.01 i, TOP - x, 0) with velocity (0, -v, 0)."""

    def snapshot(self, folder, t):
        from dem.snapshot import write_snapshot
        n = len(RADII)
        x = np.column_stack([0.01 * np.arange(n), np.full(n, TOP - self.x), np.zeros(n)])
        sim = SimpleNamespace(x=x, radius=np.asarray(RADII), v=np.tile([0.0, -self.v, 0.0], (n, 1)),
                              w=np.zeros((n, 3)), ids=np.arange(n))
        return super().snapshot(folder, t) + [write_snapshot(folder / "particles.vtu", sim)]
