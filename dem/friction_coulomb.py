"""Tangential history spring with the Coulomb limit (Cundall and Strack 1979; the LAMMPS/LIGGGHTS
'tangential history' model) as a kernel function."""
import math

from numba import njit

from dem._jit import FASTMATH


@njit(cache=True, fastmath=FASTMATH, error_model="numpy")
def coulomb_history(sx, sy, sz, nx, ny, nz, vtx, vty, vtz, dt, kt, gt, mu, fn):
    """Advance the spring xi = (sx, sy, sz) of one contact; returns (F_t, new xi): the tangential
    force on the particle and the spring to store.

    xi is first rotated into the current tangent plane (magnitude kept), then xi += v_t dt,
    F_t = -k_t xi - gamma_t v_t; if |F_t| > mu |F_n| it is scaled to mu |F_n| and the spring
    reset to xi = -(F_t + gamma_t v_t)/k_t, so sliding stores no extra energy.
    Scalars in and out (no array argument), so that the compiler inlines it into the kernels."""
    mag2 = sx * sx + sy * sy + sz * sz
    if mag2 > 0.0:
        sn = sx * nx + sy * ny + sz * nz
        sx -= sn * nx
        sy -= sn * ny
        sz -= sn * nz
        new2 = sx * sx + sy * sy + sz * sz
        if new2 > 0.0:
            scale = math.sqrt(mag2 / new2)
            sx *= scale
            sy *= scale
            sz *= scale
    sx += vtx * dt
    sy += vty * dt
    sz += vtz * dt
    ftx = -kt * sx - gt * vtx
    fty = -kt * sy - gt * vty
    ftz = -kt * sz - gt * vtz
    ft2 = ftx * ftx + fty * fty + ftz * ftz
    limit = mu * abs(fn)
    if ft2 > limit * limit:
        scale = limit / math.sqrt(ft2)
        ftx *= scale
        fty *= scale
        ftz *= scale
        if kt > 0.0:
            sx = -(ftx + gt * vtx) / kt
            sy = -(fty + gt * vty) / kt
            sz = -(ftz + gt * vtz) / kt
    return ftx, fty, ftz, sx, sy, sz
