"""Shared numba options of the DEM kernels.

FASTMATH keeps only flags that cannot hide a NaN or reorder a comparison: fused multiply-add
contraction and reciprocal approximation of divisions. 'nnan'/'ninf' are never used, because the
step loop (kernel_template.advance) must see NaNs to report them.

The particle kernels and the law functions they call use error_model="numpy": a division by zero
gives inf/NaN (which the step loop's checks report, naming the particle) instead of raising, so
the law functions cannot raise, the compiler inlines them into the kernel loops and no reference
counting is done around them (measured here: the Coulomb history spring called out of line with
refcounts around it cost about 60 ns per contact).

``dual`` compiles a prange kernel twice: threaded (both cores) and serial. On a small system, or on
a machine whose other core is busy, waking a thread pool costs more than the work (measured here:
3-300 us per launch), so below PARALLEL_MIN particles (env SPOUTBED_DEM_PARALLEL_MIN, default 4000), or with one numba
thread, the serial build runs. The serial copy gets
its own qualified name, hence its own numba cache entry.
"""
import os
import types

import numba
from numba import njit

FASTMATH = {"contract", "arcp"}
PARALLEL_MIN = int(os.environ.get("SPOUTBED_DEM_PARALLEL_MIN", "4000"))


class Dual:
    """A kernel compiled threaded and serial; calling it picks by the first argument's length."""

    def __init__(self, parallel, serial):
        self.parallel = parallel
        self.serial = serial
        self.__doc__ = parallel.py_func.__doc__

    def pick(self, n: int):
        if n < PARALLEL_MIN or numba.get_num_threads() == 1:
            return self.serial
        return self.parallel

    def __call__(self, *args):
        return self.pick(args[0].shape[0])(*args)


def dual(fastmath=False, **options):
    """Decorator: Dual(njit(parallel=True)(f), njit(f-copy)) with cache=True (and further njit
    options, e.g. error_model)."""
    def wrap(func):
        par = njit(cache=True, parallel=True, fastmath=fastmath, **options)(func)
        clone = types.FunctionType(func.__code__, func.__globals__, func.__name__ + "_serial",
                                   func.__defaults__, func.__closure__)
        clone.__qualname__ = func.__qualname__ + "_serial"
        clone.__module__ = func.__module__
        clone.__doc__ = func.__doc__
        ser = njit(cache=True, fastmath=fastmath, **options)(clone)
        return Dual(par, ser)
    return wrap
