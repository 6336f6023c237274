"""Two-way drag exchange between the particles and the gas cells.

Per particle i in cell c (seed 000 Eq. 1; coupling.closures.drag's convention F = beta V_p (u_g - u_s)/alpha_s):

    K_i = beta(eps_i, |u_c - v_i|, d_i, rho_g, mu_g) V_i / (1 - eps_i)     [model A]
    K_i = the same / eps_i                                                 [model B: drag/eps]
    F_i = K_i (u_c - v_i)                                                  (force on the particle)

with u_c the cell mean of the gas velocity (coupling.interpolate.cell_mean_velocity) and eps_i
the void fraction at the particle. The gas receives per cell (DG0 fields of coupling.gas_vans)

    beta_c = sum_{i in c} K_i / V_c,    (beta u_s)_c = sum_{i in c} K_i v_i / V_c,

and its drag term -beta_c u + (beta u_s)_c is implicit in u. Because the particles see the cell
mean, int_c (beta_c u - (beta u_s)_c) dV = sum_{i in c} F_i exactly: the momentum the particles
receive is the momentum the gas loses, to round-off (tests/coupling/test_momentum_exchange.py).
The gas is planar (x, z): the y component of F_i (the particle's own y velocity) has no gas reaction.

Coarse-grained (dem.coarse_graining, factor s): particle i is a parcel of diameter d_i standing for
s^3 particles of d_i/s, and K_i = beta(eps_i, |u_c - v_i|, d_i/s, rho_g, mu_g) V_i/(1 - eps_i): the
drag law at the particles' diameter and Reynolds number, times the parcel's volume s^3 V_p, which is
s^3 times one particle's K (Sakai & Koshizuka 2009). Off, the kernel is the one above, unchanged.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from coupling.closures.drag import jit_law, law_for

EPS_MAX_DRAG = 1.0 - 1e-6
"""Void fraction cap inside K: beta/(1 - eps) is finite as eps -> 1 but 0/0 at eps = 1; at 1 - 1e-6
the C_D Re laws are at their single-sphere limit to better than 1e-6."""

_KERNELS = {}


def exchange_kernel(drag: str, model: str, coarse_graining=None):
    """The numba function ``coefficients(cells, eps_p, u_cell, v, radius, rho_g, mu_g, out)`` that
    writes K_i (kg/s) for the drag effect name ``drag``, gas model "A" or "B" and the coarse-graining
    factor s (None: off, and the division by s is not compiled); compiled once per combination."""
    key = (drag, model, None if coarse_graining is None else float(coarse_graining))
    if key in _KERNELS:
        return _KERNELS[key]
    beta = jit_law(law_for(drag))
    divide_by_eps = model == "B"
    parcels = coarse_graining is not None
    s = 1.0 if coarse_graining is None else float(coarse_graining)

    @njit(parallel=True)
    def coefficients(cells, eps_p, u_cell, v, radius, rho_g, mu_g, out):
        for p in prange(cells.shape[0]):
            c = cells[p]
            if c < 0:
                out[p] = 0.0
                continue
            e = min(eps_p[p], EPS_MAX_DRAG)
            sx = u_cell[c, 0] - v[p, 0]
            sy = -v[p, 1]
            sz = u_cell[c, 1] - v[p, 2]
            slip = np.sqrt(sx * sx + sy * sy + sz * sz)
            d = 2.0 * radius[p]
            vol = np.pi / 6.0 * d ** 3
            if parcels:
                k = beta(e, slip, d / s, rho_g, mu_g) * vol / (1.0 - e)    # dem.coarse_graining.drag_diameter
            else:
                k = beta(e, slip, d, rho_g, mu_g) * vol / (1.0 - e)
            if divide_by_eps:
                k /= e
            out[p] = k

    _KERNELS[key] = coefficients
    return coefficients


@njit(parallel=True, cache=True)
def drag_forces(cells, coeff, u_cell, v, out):
    """F_i = K_i (u_c - v_i) (n, 3); zero outside the mesh."""
    for p in prange(cells.shape[0]):
        c = cells[p]
        if c < 0:
            out[p, 0] = 0.0
            out[p, 1] = 0.0
            out[p, 2] = 0.0
            continue
        out[p, 0] = coeff[p] * (u_cell[c, 0] - v[p, 0])
        out[p, 1] = coeff[p] * (-v[p, 1])
        out[p, 2] = coeff[p] * (u_cell[c, 1] - v[p, 2])


@njit(cache=True)
def deposit(cells, coeff, v, cell_volume, beta_out, beta_us_out):
    """beta_c = sum K_i / V_c and (beta u_s)_c = sum K_i (v_x, v_z)_i / V_c (serial: a scatter-add)."""
    for c in range(cell_volume.shape[0]):
        beta_out[c] = 0.0
        beta_us_out[c, 0] = 0.0
        beta_us_out[c, 1] = 0.0
    for p in range(cells.shape[0]):
        c = cells[p]
        if c >= 0:
            beta_out[c] += coeff[p]
            beta_us_out[c, 0] += coeff[p] * v[p, 0]
            beta_us_out[c, 1] += coeff[p] * v[p, 2]
    for c in range(cell_volume.shape[0]):
        beta_out[c] /= cell_volume[c]
        beta_us_out[c, 0] /= cell_volume[c]
        beta_us_out[c, 1] /= cell_volume[c]


class DragExchange:
    """K_i, F_i and the cell fields for one drag law and gas model on cells of volume V_c."""

    def __init__(self, drag: str, model: str, cell_volume, rho_g: float, mu_g: float, coarse_graining=None):
        self.kernel = exchange_kernel(drag, model, coarse_graining)
        self.cell_volume = np.ascontiguousarray(cell_volume, dtype=np.float64)
        self.rho_g, self.mu_g = float(rho_g), float(mu_g)

    def coefficients(self, cells, eps_p, u_cell, v, radius):
        """K_i (n,) kg/s."""
        out = np.empty(cells.shape[0])
        self.kernel(cells, eps_p, u_cell, v, radius, self.rho_g, self.mu_g, out)
        return out

    def forces(self, cells, coeff, u_cell, v):
        """F_i (n, 3) N on the particles."""
        out = np.empty((cells.shape[0], 3))
        drag_forces(cells, coeff, u_cell, v, out)
        return out

    def cell_fields(self, cells, coeff, v):
        """(beta_c (nc,), (beta u_s)_c (nc, 2)) for coupling.gas_vans.VansGas.set_drag (per cell)."""
        nc = self.cell_volume.shape[0]
        beta, beta_us = np.empty(nc), np.empty((nc, 2))
        deposit(cells, coeff, v, self.cell_volume, beta, beta_us)
        return beta, beta_us
