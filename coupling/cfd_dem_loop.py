"""The CFD-DEM loop: one gas step, then DEM sub-steps with the gas forces held, from a settled bed.

Per gas step of dt = substeps * dt_DEM:
1. locate the particle centres (coupling.particle_locate);
2. void fraction: raw centre counts (coupling.void_fraction), Helmholtz-smoothed when asked
   (coupling.helmholtz_filter), clipped to [clip_min, 1]; passed to the gas (eps^n -> eps^{n+1});
3. drag coefficients K_i from the slip to the cell-mean gas velocity, deposited as beta and
   beta u_s (coupling.momentum_exchange); the gas step (coupling.gas_vans) is implicit in u;
4. forces on the particles from the new gas field: drag K_i (u_c - v_i) (exactly the momentum the
   gas lost in step 3, up to the change of v_i inside the step) plus the enabled interphase forces
   and torques (coupling.interphase_forces);
5. these are written to ``particles.external_force`` / ``external_torque`` and the DEM advances
   ``substeps`` steps (they are held constant over the sub-steps).

With ``params.cfl_max`` the gas step of 3 spans k <= substeps DEM steps, the most that keep the gas
CFL at or below it (coupling.cfl_bound); a gas step above the bound is taken again with fewer
before the particles move, and at k = 1 the step stops with cfl_bound.CflBoundExceeded, the gas
as it was before the step. ``last_substeps`` is the k of the last step, ``dem_substeps`` their sum
and ``gas_retakes`` the gas steps taken again, since this object was made.

``particles`` is any object with arrays x, v, w (N, 3), radius, mass (N,), assignable
external_force, external_torque (N, 3), a step dt and ``run(nsteps)``: dem.engine.Simulation or
coupling's prescribed-particle integrators. Particle counts may change inside ``run`` (outlet
removal): every array is re-read at each gas step.
"""
from __future__ import annotations

import time

import numpy as np
from dolfinx import fem

from coupling import cfl_bound
from coupling import interpolate as ip
from coupling.gas_vans import VansGas
from coupling.helmholtz_filter import HelmholtzFilter
from coupling.interphase_forces import build_force_kernel, needs_vorticity
from coupling.momentum_exchange import DragExchange
from coupling.params import CouplingParams
from coupling.particle_locate import build_cell_geometry, locate
from coupling.void_fraction import clip, particle_volumes, raw_void_fraction


class CfdDem:
    """A coupled gas + particles system on a 2D x-z mesh of a pseudo-2D bed."""

    def __init__(self, msh, facet_tags, params: CouplingParams, particles):
        self.params, self.particles = params, particles
        gp, vp = params.gas, params.void_fraction
        self.geom = build_cell_geometry(msh)
        self.n_cells = self.geom.n_cells
        self.cell_volume = self.geom.area * gp.depth
        self.filter = HelmholtzFilter(msh, vp.filter_length) if vp.method == "smoothed" else None
        eps_space = self.filter.V if self.filter is not None else fem.FunctionSpace(msh, ("DG", 0))
        self.gas = VansGas(msh, facet_tags, gp, eps_space=eps_space)
        g = self.gas
        self.dofs = ip.cell_dofs(g.V, g.Q, g.D0, self.n_cells)
        self.eps_dofs = ip.dof_table(eps_space, self.n_cells)
        self.exchange = DragExchange(params.drag, gp.model, self.cell_volume, gp.rho_g, gp.mu_g,
                                     params.coarse_graining)
        self.force_kernel = build_force_kernel(params.forces)
        self.with_vorticity = needs_vorticity(params.forces)
        self.gas.dt.value = params.substeps * particles.dt
        self.steps, self.drag_impulse = 0, np.zeros(3)
        self.unlocated = 0
        self.last_substeps, self.dem_substeps, self.gas_retakes = params.substeps, 0, 0
        self.timing = {"locate": 0.0, "void": 0.0, "gas": 0.0, "forces": 0.0, "dem": 0.0}
        self._started = False

    # ------------------------------------------------------------------ pieces of a step
    def void_fraction(self, cells):
        """(eps dof values for the gas, eps at each particle) from the located particle centres."""
        vp = self.params.void_fraction
        raw = raw_void_fraction(cells, particle_volumes(self.particles.radius), self.geom.area,
                                self.params.gas.depth)
        eps_p = np.empty(cells.shape[0])
        if self.filter is None:
            eps_cell = clip(raw, vp.clip_min)
            ip.cell_values_at(cells, eps_cell, eps_p)
            return ip.to_dg0(self.dofs, eps_cell), eps_p
        smooth = clip(self.filter(ip.to_dg0(self.dofs, raw)), vp.clip_min)
        ip.scalar_p1_at(cells, self._lam, smooth, self.eps_dofs, eps_p)
        return smooth, eps_p

    def cell_mean_velocity(self):
        """u_c (nc, 2): the gas velocity each particle's drag sees."""
        out = np.empty((self.n_cells, 2))
        ip.cell_mean_velocity(self.gas.u.x.array, self.dofs.vel, self.dofs.degree, out)
        return out

    def gas_forces(self, cells, coeff):
        """(F, T) on the particles from the current gas field: drag plus the enabled effects."""
        pt, g, prm = self.particles, self.gas, self.params.gas
        u_cell = self.cell_mean_velocity()
        drag = self.exchange.forces(cells, coeff, u_cell, pt.v)
        n = cells.shape[0]
        u_p, vort = np.empty((n, 2)), np.zeros(n)
        ip.velocity_at(cells, self._lam, g.u.x.array, self.dofs.vel, self.dofs.degree, u_p)
        if self.with_vorticity:
            ip.vorticity_at(cells, self._lam, g.u.x.array, self.dofs.vel, self.geom.grad, self.dofs.degree, vort)
        gradp = np.empty((self.n_cells, 2))
        ip.cell_gradient_p1(g.p.x.array, self.dofs.p, self.geom.grad, gradp)
        F, T = np.empty((n, 3)), np.empty((n, 3))
        self.force_kernel(cells, u_p, vort, gradp, pt.v, pt.w, pt.radius, prm.rho_g, prm.mu_g, prm.gravity, F, T)
        return drag, F, T

    def forces_in_current_gas(self):
        """(drag, F, T) on the particles where they are, from the gas field as it stands, without a
        gas step or a particle move: what step() applies after its gas step (for cases that
        prescribe the gas field, coupling/verification_interphase.py)."""
        pt = self.particles
        cells, self._lam = locate(self.geom, pt.x)
        eps_p = self.void_fraction(cells)[1]
        coeff = self.exchange.coefficients(cells, eps_p, self.cell_mean_velocity(), pt.v, pt.radius)
        return self.gas_forces(cells, coeff)

    # ------------------------------------------------------------------ the step
    def _gas_arrays(self):
        """What a gas step changes and a step taken again must start from (with the k-epsilon gas,
        k and eps too)."""
        g = self.gas
        turbulence = None if g.turbulence is None else g.turbulence.state()
        return g.u.x.array.copy(), g.p.x.array.copy(), g.time, g.steps, g.last_cfl, float(g.dt.value), turbulence

    def _restore_gas(self, saved):
        g = self.gas
        g.u.x.array[:], g.p.x.array[:] = saved[0], saved[1]
        g.time, g.steps, g.last_cfl, g.dt.value = saved[2:6]
        if saved[6] is not None:
            g.turbulence.load_state(saved[6])

    def bounded_gas_step(self, report_every=0, most=None):
        """(CFL, DEM sub-steps k) of one gas step of k dt_DEM, k at most ``most`` (default and
        largest params.substeps): k = most without a bound, else coupling.cfl_bound's k, the step
        taken again with fewer while its CFL exceeds the bound."""
        g, bound = self.gas, self.params.cfl_max
        most = self.params.substeps if most is None else max(1, min(int(most), self.params.substeps))
        dt_dem = self.particles.dt
        k = most if bound is None else cfl_bound.substeps_for(g.last_cfl / float(g.dt.value), dt_dem, bound, most)
        saved = None if bound is None else self._gas_arrays()
        while True:
            g.dt.value = k * dt_dem
            cfl = g.step(report_every=report_every)
            if bound is None or cfl <= bound:
                return cfl, k
            self._restore_gas(saved)
            if k == 1:
                raise cfl_bound.CflBoundExceeded(cfl, bound, dt_dem, g.time)
            self.gas_retakes += 1
            k = cfl_bound.fewer(k, cfl, bound)

    def step(self, report_every=0, most=None):
        """One gas step and its DEM sub-steps (at most ``most``, default params.substeps); returns
        the gas CFL."""
        pt, tm = self.particles, self.timing
        t0 = time.perf_counter()
        cells, self._lam = locate(self.geom, pt.x)
        self.unlocated = int((cells < 0).sum())
        t1 = time.perf_counter()
        eps_dofs, eps_p = self.void_fraction(cells)
        self.gas.set_void_fraction(eps_dofs, first=not self._started)
        self._started = True
        coeff = self.exchange.coefficients(cells, eps_p, self.cell_mean_velocity(), pt.v, pt.radius)
        beta, beta_us = self.exchange.cell_fields(cells, coeff, pt.v)
        self.gas.set_drag(ip.to_dg0(self.dofs, beta), ip.to_dg0(self.dofs, beta_us))
        t2 = time.perf_counter()
        cfl, substeps = self.bounded_gas_step(report_every, most)
        t3 = time.perf_counter()
        drag, F, T = self.gas_forces(cells, coeff)
        # assigned, not written in place: dem.engine.Simulation corrects the force of its current
        # step when the external arrays are replaced (velocity Verlet stays consistent)
        pt.external_force = drag + F
        pt.external_torque = T
        dt_gas = float(self.gas.dt.value)
        self.drag_impulse += drag.sum(axis=0) * dt_gas
        t4 = time.perf_counter()
        pt.run(substeps)
        self.last_substeps, self.dem_substeps = substeps, self.dem_substeps + substeps
        t5 = time.perf_counter()
        for key, a, b in (("locate", t0, t1), ("void", t1, t2), ("gas", t2, t3), ("forces", t3, t4), ("dem", t4, t5)):
            tm[key] += b - a
        self.steps += 1
        self.eps_p = eps_p
        return cfl

    # ------------------------------------------------------------------ restart
    def state_arrays(self) -> dict:
        """The gas and loop state (the particles checkpoint themselves): u, p, eps, eps_n, time,
        dt, step counts and the drag impulse; k and eps of the k-epsilon gas (turbulence_k,
        turbulence_eps) when it has one."""
        g = self.gas
        return {"u": g.u.x.array.copy(), "p": g.p.x.array.copy(), "eps": g.eps.x.array.copy(),
                "eps_n": g.eps_n.x.array.copy(), "time": np.float64(g.time), "dt": np.float64(g.dt.value),
                "gas_steps": np.int64(g.steps), "last_cfl": np.float64(g.last_cfl),
                "loop_steps": np.int64(self.steps), "drag_impulse": self.drag_impulse.copy(),
                "started": np.int64(self._started),
                **({} if g.turbulence is None else
                   {f"turbulence_{k}": v for k, v in g.turbulence.state().items()})}

    def load_state(self, state: dict) -> None:
        """Continue from ``state_arrays()`` of the same mesh and parameters."""
        g = self.gas
        for name in ("u", "p", "eps", "eps_n"):
            target = getattr(g, name).x.array
            if state[name].shape != target.shape:
                raise ValueError(f"restart: gas field {name} has {state[name].size} values, the mesh needs "
                                 f"{target.size} (different mesh or degree)")
            target[:] = state[name]
        g.time, g.dt.value = float(state["time"]), float(state["dt"])
        g.steps, g.last_cfl = int(state["gas_steps"]), float(state["last_cfl"])
        self.steps, self.drag_impulse = int(state["loop_steps"]), np.array(state["drag_impulse"], float)
        self._started = bool(state["started"])
        if g.turbulence is not None:
            if "turbulence_k" not in state:
                raise ValueError("restart: the gas has the k-epsilon model, the checkpoint holds no k and epsilon")
            g.turbulence.load_state({"k": state["turbulence_k"], "eps": state["turbulence_eps"]})

    def run(self, n_gas_steps, report_every=0):
        """n gas steps; returns the last CFL."""
        cfl = 0.0
        for _ in range(int(n_gas_steps)):
            cfl = self.step(report_every=report_every)
        return cfl
