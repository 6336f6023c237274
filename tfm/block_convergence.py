"""Newton convergence judged field by field (block-scaled tolerances) for the coupled TFM step.

One residual norm over the whole mixed vector mixes equations of different units and sizes (a gas
momentum row, a volume-fraction row), so a relative tolerance on it lets a small block stay
unconverged behind a large one: a final residual of 1.2e2 was accepted against an initial 3e11.
Here the step has converged when every block i (u_g, u_s, p, alpha_s rows) satisfies

    ||F_i|| <= max(rtol ||F_i^0||, atol ||s_i||),   s_i = the block's scale per row x sqrt(rows),

with the scales per row (tfm.solver.TFMSolver._block_scales) the size of one term of that equation
on a mean cell of area A: momentum rho_s g A (the bed weight the gas pressure carries), mixture
u_in sqrt(A) (the inflow through a cell), solids continuity alpha_max A / dt. It is the per-variable
test of most multiphysics Newton solvers (e.g. the nonlinear tolerances per variable of MOOSE and
of MFIX's normalised residuals, Syamlal 1998).

With ``decrease`` (alpha) the test also ends the solve when a full Newton step X - Y did not reduce
the residual enough, the sufficient-decrease (Armijo) test of a backtracking search with the
Newton slope -||F||^2 (Dennis and Schnabel 1996, sec. 6.3):

    ||F(X - Y)||^2 > (1 - 2 alpha) ||F(X)||^2   ->   DIVERGED_LINE_SEARCH,

so that the caller cuts dt instead of damping the step (tfm.solver.LINE_SEARCHES).
"""
from __future__ import annotations

import numpy as np
from mpi4py import MPI
from petsc4py import PETSc


class BlockConvergence:
    """SNES convergence test (``snes.setConvergenceTest(test)``) over named blocks of owned rows.

    ``blocks``: {name: owned row indices}; ``scales()``: {name: scale per row} at the current step;
    ``last``: the block norms and thresholds of the last iterate (for reports); ``decrease``: the
    Armijo fraction alpha of the module docstring, None for no decrease test."""

    def __init__(self, comm, blocks, scales, rtol, atol, max_it, decrease=None):
        self.comm, self.blocks, self.scales = comm, blocks, scales
        self.rtol, self.atol, self.max_it = rtol, atol, max_it
        self.decrease, self._fnorm = decrease, None
        counts = {k: comm.allreduce(len(v), op=MPI.SUM) for k, v in blocks.items()}
        self._sqrt_rows = {k: np.sqrt(max(n, 1)) for k, n in counts.items()}
        self.initial, self.last = {}, {}

    def norms(self, residual):
        """{block: ||F_block||_2} of the residual Vec (owned rows, summed over ranks)."""
        f = residual.array_r
        return {k: np.sqrt(self.comm.allreduce(float(np.dot(f[i], f[i])), op=MPI.SUM))
                for k, i in self.blocks.items()}

    def scaled_size(self, residual):
        """max over blocks of ||F_i|| / (||s_i||): the residual in units of one term of each block's
        equation per row, largest block (to compare two Newton starts)."""
        current, scales = self.norms(residual), self.scales()
        return max(current[k] / (scales[k] * self._sqrt_rows[k]) for k in current)

    def __call__(self, snes, it, norms):
        if not np.isfinite(norms[2]):
            return PETSc.SNES.ConvergedReason.DIVERGED_FNORM_NAN
        current = self.norms(snes.getFunction()[0])
        if it == 0:
            self.initial = current
        scales = self.scales()
        limits = {k: max(self.rtol * self.initial[k], self.atol * scales[k] * self._sqrt_rows[k]) for k in current}
        self.last = {k: (current[k], limits[k]) for k in current}
        if all(current[k] <= limits[k] for k in current):
            return PETSc.SNES.ConvergedReason.CONVERGED_FNORM_ABS
        previous, self._fnorm = self._fnorm, norms[2]
        if self.decrease is not None and it > 0 and norms[2] ** 2 > (1.0 - 2.0 * self.decrease) * previous ** 2:
            return PETSc.SNES.ConvergedReason.DIVERGED_LINE_SEARCH
        if it >= self.max_it:
            return PETSc.SNES.ConvergedReason.DIVERGED_MAX_IT
        return PETSc.SNES.ConvergedReason.ITERATING
