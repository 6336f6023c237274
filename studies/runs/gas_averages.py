"""The gas of a CFD-DEM run sampled on the averaging grid shared with the TFM and time-averaged.

The grid points are located once in the gas mesh (coupling.particle_locate, the particle locator
used for points); each sample interpolates the velocity (P1 or P2) and the P1 pressure there
(coupling.interpolate), and with the k-epsilon gas (coupling.turbulence.gas_model) also takes the
cellwise eddy viscosity mu_t of the point's cell. Points outside the mesh (beside a V base) stay NaN.
"""
from __future__ import annotations

import numpy as np

from coupling import interpolate as ip
from coupling.particle_locate import locate


class GasAverager:
    def __init__(self, loop, x, z):
        X, Z = np.meshgrid(np.asarray(x, float), np.asarray(z, float))
        self.shape = X.shape
        pts = np.zeros((X.size, 3))
        pts[:, 0], pts[:, 2] = X.ravel(), Z.ravel()
        self.loop = loop
        self.cells, self.lam = locate(loop.geom, pts)
        n = X.size
        self._u, self._p = np.empty((n, 2)), np.empty(n)
        self.turbulent = loop.gas.turbulence is not None
        if self.turbulent:   # the DG0 dof of each point's cell (0 outside: masked in fields_of)
            self._mu_t_dofs = loop.dofs.dg0[np.maximum(self.cells, 0)]
        self.acc = np.zeros((n, 4 if self.turbulent else 3))
        self.weight = 0.0

    def add(self, weight):
        """Sample the current gas fields and add them with weight (s)."""
        g, d = self.loop.gas, self.loop.dofs
        ip.velocity_at(self.cells, self.lam, g.u.x.array, d.vel, d.degree, self._u)
        ip.scalar_p1_at(self.cells, self.lam, g.p.x.array, d.p, self._p)
        self.acc[:, :2] += weight * self._u
        self.acc[:, 2] += weight * self._p
        if self.turbulent:
            self.acc[:, 3] += weight * g.turbulence.eddy_viscosity.x.array[self._mu_t_dofs]
        self.weight += float(weight)

    def fields(self, outlet_pressure=0.0):
        """Time-averaged gas velocity x/z (m/s), gauge pressure (Pa) and, with the k-epsilon gas, eddy
        viscosity (Pa s) as (nz, nx) arrays."""
        return self.fields_of(self.acc, self.weight, outlet_pressure)

    def fields_of(self, acc, weight, outlet_pressure=0.0):
        """The fields of running sums ``acc`` (as ``self.acc``) over the time ``weight`` (s)."""
        a = acc / weight
        inside = self.cells >= 0
        out = {}
        columns = [("gas_velocity_x", 0, 0.0), ("gas_velocity_z", 1, 0.0), ("pressure", 2, outlet_pressure)]
        if self.turbulent:
            columns.append(("gas_viscosity_turbulent", 3, 0.0))
        for name, col, shift in columns:
            out[name] = np.where(inside, a[:, col] + shift, np.nan).reshape(self.shape)
        return out

    def state(self):
        return {"acc": self.acc.copy(), "weight": np.float64(self.weight)}

    def load(self, state):
        self.acc[:] = state["acc"]
        self.weight = float(state["weight"])
