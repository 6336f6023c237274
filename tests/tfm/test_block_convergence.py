"""tfm/block_convergence.py: Newton converges only when every field block has."""
from types import SimpleNamespace

import numpy as np
import pytest
from mpi4py import MPI
from petsc4py import PETSc

from tfm.block_convergence import BlockConvergence


def _snes(values):
    vec = PETSc.Vec().createWithArray(np.asarray(values, dtype=PETSc.ScalarType), comm=MPI.COMM_SELF)
    return SimpleNamespace(getFunction=lambda: (vec, None))


def _test(scales):
    blocks = {"momentum": np.array([0, 1], dtype=np.int32), "fraction": np.array([2], dtype=np.int32)}
    return BlockConvergence(MPI.COMM_SELF, blocks, lambda: scales, rtol=1e-9, atol=1e-8, max_it=25)


def test_a_small_block_is_not_hidden_by_a_large_one():
    """Initial residual 1e6 in the momentum rows, 1e-3 in the fraction row (scale 1e-6 per row). After
    an iterate with the momentum at 1e-4 the whole-vector norm has fallen by 1e10 (a global rtol of
    1e-9 would stop here), but the fraction row has not moved: the block test iterates on."""
    test = _test({"momentum": 1.0, "fraction": 1e-6})
    iterating = PETSc.SNES.ConvergedReason.ITERATING
    assert test(_snes([1e6, 1e6, 1e-3]), 0, (0.0, 0.0, np.sqrt(2e12 + 1e-6))) == iterating
    global_fnorm = np.linalg.norm([1e-4, 1e-4, 1e-3])
    assert global_fnorm / np.sqrt(2e12) < 1e-9
    assert test(_snes([1e-4, 1e-4, 1e-3]), 1, (0.0, 0.0, global_fnorm)) == iterating
    # limit of the fraction row: max(rtol 1e-3, atol x scale x sqrt(1 row)) = max(1e-12, 1e-14)
    assert test(_snes([1e-4, 1e-4, 2e-12]), 2, (0.0, 0.0, 1.4e-4)) == iterating
    assert test(_snes([1e-4, 1e-4, 5e-13]), 3, (0.0, 0.0, 1.4e-4)) == PETSc.SNES.ConvergedReason.CONVERGED_FNORM_ABS
    assert test.last["fraction"] == pytest.approx((5e-13, 1e-12), rel=1e-12)


def test_each_block_also_converges_relative_to_its_own_start():
    """rtol 1e-9 of each block's initial norm: 1e6 -> 1e-3 is converged for the momentum even though
    1e-3 is above its absolute limit 1e-8 x 1 x sqrt(2)."""
    test = _test({"momentum": 1.0, "fraction": 1.0})
    test(_snes([1e6, 1e6, 1.0]), 0, (0.0, 0.0, 1e6))
    assert test(_snes([1e-3 / np.sqrt(2), 1e-3 / np.sqrt(2), 1e-9]), 1, (0.0, 0.0, 1e-3)) == \
        PETSc.SNES.ConvergedReason.CONVERGED_FNORM_ABS


def test_nan_and_iteration_limit():
    test = _test({"momentum": 1.0, "fraction": 1.0})
    test(_snes([1.0, 1.0, 1.0]), 0, (0.0, 0.0, 1.7))
    assert test(_snes([1.0, 1.0, 1.0]), 1, (0.0, 0.0, np.nan)) == PETSc.SNES.ConvergedReason.DIVERGED_FNORM_NAN
    assert test(_snes([0.5, 0.5, 0.5]), 25, (0.0, 0.0, 0.9)) == PETSc.SNES.ConvergedReason.DIVERGED_MAX_IT


def test_a_full_step_without_sufficient_decrease_ends_the_solve():
    """With decrease alpha the solve ends (DIVERGED_LINE_SEARCH) at an iterate whose ||F||^2 is above
    (1 - 2 alpha) ||F_prev||^2 (Dennis and Schnabel 1996, Sec. 6.3), computed here from the formula:
    just below the bound iterates on, just above it diverges; without alpha the same rise iterates on."""
    alpha = 1e-2
    f0 = np.linalg.norm([1.0, 1.0, 1.0])
    bound = np.sqrt(1.0 - 2.0 * alpha) * f0
    iterating = PETSc.SNES.ConvergedReason.ITERATING
    for decrease, above, expected in ((alpha, 1 - 1e-9, iterating), (alpha, 1 + 1e-9, PETSc.SNES.ConvergedReason.DIVERGED_LINE_SEARCH),
                                      (None, 1 + 1e-9, iterating), (None, 2.0, iterating)):
        test = BlockConvergence(MPI.COMM_SELF, {"all": np.array([0, 1, 2], dtype=np.int32)}, lambda: {"all": 1e-12},
                                rtol=1e-12, atol=1e-12, max_it=25, decrease=decrease)
        assert test(_snes([1.0, 1.0, 1.0]), 0, (0.0, 0.0, f0)) == iterating
        fnorm = above * bound
        assert test(_snes(np.full(3, fnorm / np.sqrt(3))), 1, (0.0, 0.0, fnorm)) == expected, (decrease, above)
    # the test compares each iterate with the one before it, not with the start
    test = BlockConvergence(MPI.COMM_SELF, {"all": np.array([0, 1, 2], dtype=np.int32)}, lambda: {"all": 1e-12},
                            rtol=1e-12, atol=1e-12, max_it=25, decrease=alpha)
    for it, fnorm in enumerate((f0, 0.5 * f0, 0.6 * f0)):
        reason = test(_snes(np.full(3, fnorm / np.sqrt(3))), it, (0.0, 0.0, fnorm))
    assert reason == PETSc.SNES.ConvergedReason.DIVERGED_LINE_SEARCH
