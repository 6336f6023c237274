"""Evaluate a UFL expression of scalar fields at many states at once: one state per DG0 cell.

Closures written with UFL (drag laws, kinetic-theory closures) are checked and tabulated through
this: each named argument is a DG0 Function on an interval mesh of n cells, the expression is
compiled once (fem.Expression) and interpolated for any values of those fields.
"""
import numpy as np
from dolfinx import fem, mesh
from mpi4py import MPI


class CellwiseFields:
    """n scalar DG0 fields named ``names`` on an n-cell interval (serial, one state per cell)."""

    def __init__(self, n_states, names):
        self.n = int(n_states)
        self.mesh = mesh.create_unit_interval(MPI.COMM_SELF, self.n)
        self.space = fem.FunctionSpace(self.mesh, ("DG", 0))
        self.fields = {name: fem.Function(self.space, name=name) for name in names}

    def __getitem__(self, name):
        return self.fields[name]

    def compile(self, expression):
        """A function ``evaluate(**values) -> ndarray(n)`` of the UFL ``expression`` of the fields."""
        compiled = fem.Expression(expression, self.space.element.interpolation_points())
        out = fem.Function(self.space)

        def evaluate(**values):
            for name, value in values.items():
                self.fields[name].x.array[:] = np.broadcast_to(np.asarray(value, dtype=float), (self.n,))
            out.interpolate(compiled)
            return out.x.array.copy()

        return evaluate
