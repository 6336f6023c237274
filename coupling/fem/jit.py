"""C compiler flags of the FFCx kernels of the forms assembled every step (the CFD-DEM gas's
fractional step, coupling.gas_vans; the k-epsilon step, coupling.turbulence.k_epsilon_step).

-O3 -march=native makes the P2 predictor's element kernel about 1.4x faster than dolfinx's default
-O2 (zhao2008-slot, 2,444 cells: 1.9 -> 1.36 ms); the element tensors change in the last bits only
(fused multiply-adds). The host tag enters FFCx's module signature, so a kernel cache shared between
machines never hands one CPU code compiled for another.
"""
import hashlib
import platform


def _host_tag():
    """A short hash of the machine type and the CPU's model name and flags."""
    try:
        with open("/proc/cpuinfo") as f:
            info = "".join(sorted({line for line in f if line.startswith(("model name", "flags"))}))
    except OSError:
        info = platform.processor()
    return hashlib.sha1((platform.machine() + info).encode()).hexdigest()[:12]


JIT_OPTIONS = {"cffi_extra_compile_args": ["-O3", "-march=native", "-g0", f"-DSPOUTBED_HOST_{_host_tag()}"]}
"""jit_params of dolfinx's fem.form and LinearProblem."""
