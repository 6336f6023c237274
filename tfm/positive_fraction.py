"""Conservative removal of the solids fraction's round-off negatives after each converged TFM step.

The transport of alpha_s (tfm.solids_continuity, first order or limited) has an M-matrix for a given
solids velocity, so its exact solution is >= 0; the coupled Newton step solves it only to the block
tolerance of its alpha_s rows (tfm.block_convergence), which leaves cells next to empty ones at
-1e-14 (first order) to -1e-8 (limited reconstruction: its lagged slopes make those rows converge
less far). Left in the state, such negatives accumulate step after step near the bed surface (the
limited transport reached -1.0e-8 in 0.0003 s of zhao2008-slot's start). After each accepted step,

    a_k <- max(a_k, 0) (P - D) / P,   D = sum_k A_k max(-a_k, 0),   P = sum_k A_k max(a_k, 0),

with A_k the cell areas (volumes of revolution in axisymmetric runs): the negatives are set to zero and their volume D is taken from the
positive cells in proportion to their content, so int alpha_s dx is unchanged to round-off and
0 <= alpha_s holds exactly. D is at most the Newton tolerance times the number of cells (1e-8 of a
bed's volume here); the solver sums it (``removed``) for the run's record. This is the clipping
with conservative redistribution used by bound-preserving schemes when a solver tolerance, not
the scheme, breaks the bound (e.g. Kuzmin, Lohner & Turek 2012, Flux-Corrected Transport, ch. 6,
on synchronised limiting and repair of small bound violations).
"""
from __future__ import annotations

import numpy as np
import ufl
from dolfinx import fem
from mpi4py import MPI


class PositiveFraction:
    """``apply(array)``: the correction of the module docstring on the alpha_s dofs ``parent_dofs``
    (dofs of the collapsed DG0 space ``Q`` in the mixed vector's local array) of ``array``, in place on
    the owned dofs; returns D (m2 in 2D, m3 in 3D). The caller scatters the ghosts forward. ``dx``:
    the measure of the cell sizes A_k (the solver's: 2 pi r weighted, m3, in axisymmetric runs)."""

    def __init__(self, Q, parent_dofs, dx=ufl.dx):
        self.comm = Q.mesh.comm
        self.owned = Q.dofmap.index_map.size_local
        self.dofs = np.asarray(parent_dofs)[:self.owned]
        areas = fem.assemble_vector(fem.form(ufl.TestFunction(Q) * dx))
        self.area = areas.array[:self.owned].copy()
        self.removed = 0.0

    def apply(self, array):
        """Zero the negatives of array[dofs] and rescale the positives (module docstring); returns D."""
        a = array[self.dofs]
        deficit = self.comm.allreduce(float(np.dot(self.area, np.maximum(-a, 0.0))), op=MPI.SUM)
        if deficit == 0.0:
            return 0.0
        positive = self.comm.allreduce(float(np.dot(self.area, np.maximum(a, 0.0))), op=MPI.SUM)
        array[self.dofs] = np.maximum(a, 0.0) * ((positive - deficit) / positive)
        self.removed += deficit
        return deficit
