"""The DEM time loop: particle arrays, neighbour list, specialised kernels, checks and removal.

``Simulation(config, x)`` validates the step (dem.timestep), refuses initial overlaps beyond
config.overlap_threshold, builds the kernels for the configuration's effects only
(dem.kernel_factory) and advances by velocity Verlet (kernel_template.advance). The steps run
inside one compiled call (``advance`` of the kernel module), which returns to Python only to rebuild
the neighbour list, to remove particles above the outlet, to report a bad particle, for a callback
or a checkpoint. After every drift it checks for NaN/escaped particles (raises naming step and
particle, before anything is written) and removes particles above the outlet (counted, never lost
silently).
"""
from __future__ import annotations


import numba
import numpy as np

from dem import kernel_factory, param_vectors
from dem.errors import EscapedParticleError, NonFiniteError, OverlapError
from dem.neighbour_cells import NeighbourList, chunk_count
from dem.overlap import find_overlaps
from dem.params import DEMConfig
from dem.renumber import gathered
from dem.state import ParticleState
from dem.timestep import check_time_step
from dem.walls import distance_to_walls, triangle_data


def plane_mask(phist: np.ndarray) -> np.ndarray:
    """Bit b of row i: particle i's spring with plane b is not zero (planes 62 and up share bit 62)
    - the planes whose contact may have to be reset (derived, so checkpoints need not hold it)."""
    n, planes = phist.shape[0], phist.shape[1]
    mask = np.zeros(n, dtype=np.int64)
    for p in range(planes):
        mask |= np.where(np.any(phist[:, p] != 0.0, axis=1), np.int64(1) << min(p, 62), 0)
    return mask


class Simulation:
    """A running particle system. Arrays (N, 3): x, v, w (positions m, velocities m/s, angular
    velocities rad/s); (N,): radius m, mass kg, ids (original indices, used in every message)."""

    def __init__(self, config: DEMConfig, x, v=None, w=None, *, radius=None, mass=None, ids=None,
                 time: float = 0.0, step: int = 0, removed: int = 0, history=None):
        self.config = config
        self.x = np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(-1, 3)).copy()
        n = self.x.shape[0]
        self.radius = np.ascontiguousarray(config.radii if radius is None else radius, dtype=np.float64).copy()
        self.mass = np.ascontiguousarray(config.masses() if mass is None else mass, dtype=np.float64).copy()
        if self.radius.shape != (n,) or self.mass.shape != (n,):
            raise ValueError(f"Simulation: {n} positions but {self.radius.size} radii and {self.mass.size} masses")
        self.v = np.zeros((n, 3)) if v is None else np.ascontiguousarray(v, dtype=np.float64).reshape(n, 3).copy()
        self.w = np.zeros((n, 3)) if w is None else np.ascontiguousarray(w, dtype=np.float64).reshape(n, 3).copy()
        self.ids = np.arange(n, dtype=np.int64) if ids is None else np.asarray(ids, dtype=np.int64).copy()
        if not np.all(np.isfinite(self.x)) or not np.all(np.isfinite(self.v)) or not np.all(np.isfinite(self.w)):
            bad = int(np.flatnonzero(~np.all(np.isfinite(np.hstack([self.x, self.v, self.w])), axis=1))[0])
            raise ValueError(f"Simulation: particle {self.ids[bad]} starts with a non-finite position or velocity")
        self.time, self.step_count, self.removed = float(time), int(step), int(removed)
        self.removed_ids: list[int] = []
        self.timestep = check_time_step(config)
        self.dt = config.dt
        self.flags = kernel_factory.flags_for(config)
        self.k = kernel_factory.kernels(self.flags)
        self.pp, self.pw = param_vectors.pack(config)
        self.g = np.asarray(config.gravity, dtype=np.float64)
        walls = config.walls
        self.planes = walls.planes
        self.tris = walls.triangles
        self.tnorm, self.tcentre, self.tradius = triangle_data(self.tris)
        self.lo = np.asarray(walls.domain_min, dtype=np.float64)
        self.hi = np.asarray(walls.domain_max, dtype=np.float64)
        self.outlet_z = np.inf if walls.outlet_height is None else float(walls.outlet_height)
        self._check_domain("start")
        reach = config.skin + (config.cohesion.rupture_distance() if config.cohesion is not None else 0.0)
        self.skin = config.skin
        # renumber in cell order at every rebuild: on the settled bench beds (dem-bench.md) a bed
        # in cell order runs 5-8 % faster per particle-step at 4k-128k, and the renumbering itself
        # did not show in the timings (sorted at every build: 119.7 ns against 118.6 ns at 64k)
        self.sort_every = 1
        self.nlist = NeighbourList(n, reach, config.cohesion is not None, self.tris.shape[0])
        self._no_ext = np.zeros((0, 3))
        self._wscr = np.zeros((0, 0, 7))
        self.phist = np.zeros((n, self.planes.shape[0], 3))
        self.pmask = np.zeros(n, dtype=np.int64)
        self._update_inertia()
        xref = None
        if history is not None:
            xref = self._restore_history(history)
        else:
            self.nlist.build(self.x, self.radius, self.tris, self.tcentre, self.tradius)
            if step == 0:
                self._check_overlaps()
        self.xref = self.x.copy() if xref is None else np.ascontiguousarray(xref, dtype=np.float64).copy()
        # forces and torques from outside the DEM (the gas in CFD-DEM), (N, 3), added at every step;
        # None (the default) adds nothing and costs nothing
        self._external = {"f": None, "tq": None}
        if history is not None and "f" in history:
            # the saved forces were computed with half-step velocities; recomputing them would also
            # advance the tangential springs a second time
            self.f = np.ascontiguousarray(history["f"], dtype=np.float64).copy()
            self.tq = np.ascontiguousarray(history["tq"], dtype=np.float64).copy()
            # the external arrays already inside the saved f and tq, so that the next replacement
            # takes them out again (as in the uninterrupted run)
            for name in ("f", "tq"):
                if "external_" + name in history:
                    self._external[name] = np.ascontiguousarray(history["external_" + name], dtype=np.float64).copy()
        else:
            self.f = np.zeros((n, 3))
            self.tq = np.zeros((n, 3))
            self._forces()

    # ------------------------------------------------------------------ setup helpers
    def _update_inertia(self):
        self.inv_mass = 1.0 / self.mass
        self.inertia = 0.4 * self.mass * self.radius ** 2   # solid sphere
        self.inv_inertia = 1.0 / self.inertia

    def _check_domain(self, when):
        outside = np.flatnonzero(np.any((self.x < self.lo) | (self.x > self.hi), axis=1))
        if outside.size:
            i = int(outside[0])
            raise EscapedParticleError(
                f"particle {self.ids[i]} is outside the domain {tuple(self.lo)}..{tuple(self.hi)} at {when}: "
                f"x = {self.x[i].tolist()} ({outside.size} particles outside)")

    def _check_overlaps(self):
        thr = self.config.overlap_threshold
        pairs = find_overlaps(self.x, self.radius, self.nlist.nbr, self.nlist.start, thr)
        msgs = []
        if pairs.shape[0]:
            show = ", ".join(f"({self.ids[a]}, {self.ids[b]}) by {o * 100:.1f}%" for a, b, o in
                             ((int(p[0]), int(p[1]), p[2]) for p in pairs[:8]))
            msgs.append(f"{pairs.shape[0]} particle pairs overlap more than {thr * 100:g}% of the smaller "
                        f"radius: {show}")
        if self.planes.shape[0] or self.tris.shape[0]:
            dist = distance_to_walls(self.x, self.config.walls, within=float(self.radius.max()))
            deep = np.flatnonzero(dist < self.radius * (1.0 - thr))
            if deep.size:
                show = ", ".join(f"{self.ids[i]} ({(1 - dist[i] / self.radius[i]) * 100:.1f}%)" for i in deep[:8])
                msgs.append(f"{deep.size} particles overlap a wall more than {thr * 100:g}% of their radius: {show}")
        if msgs:
            raise OverlapError("initial overlaps beyond the threshold: " + "; ".join(msgs)
                               + ". Insert with dem.insertion.insert_random or raise DEMConfig.overlap_threshold.")

    def _restore_history(self, history):
        """Put the saved neighbour lists, contact history and list reference positions back as they
        were (restart continues bit for bit)."""
        n = self.x.shape[0]
        if history["nn"].shape[0] != n:
            raise ValueError(f"restart: history is for {history['nn'].shape[0]} particles, state has {n}")
        self.nlist.restore(history, self.tris.shape[0])
        self.phist = np.ascontiguousarray(history["phist"])
        self.pmask = plane_mask(self.phist)
        return history.get("xref")

    # ------------------------------------------------------------------ the loop
    def _kernel_args(self):
        """The arrays of the force kernel, in its argument order (after the plan is current)."""
        nl = self._plan()
        ef = self._external["f"]
        et = self._external["tq"]
        return (self.x, self.v, self.w, self.radius, self.mass, self.inertia, nl.nbr, nl.start, nl.hist,
                nl.bridge, self.planes, self.phist, self.pmask, self.tris, self.tnorm, nl.wnbr, nl.wnn, nl.whist,
                self._wscr, self.pp, self.pw, self.g[0], self.g[1], self.g[2], self.dt, self.f, self.tq,
                nl.bounds, nl.hlen, nl.hf, nl.ht, self._no_ext if ef is None else ef,
                self._no_ext if et is None else et)

    def _plan(self) -> NeighbourList:
        """The chunk plan of the threaded kernels, renewed after a build or a renumbering."""
        nl = self.nlist
        k = chunk_count(self.x.shape[0])
        if not nl.planned or nl.bounds.shape[0] != k + 1:
            nl.plan(k)
        if self._wscr.shape[0] != k or self._wscr.shape[1] != nl.wcap:
            self._wscr = np.zeros((k, nl.wcap, 7))
        return nl

    def _pick(self, dual):
        return dual.serial if numba.get_num_threads() == 1 or self.nlist.bounds.shape[0] <= 2 else dual.parallel

    def _forces(self):
        """f and tq at the current positions and velocities (gravity, contacts, walls, external)."""
        args = self._kernel_args()
        self._pick(self.k.forces)(*args)

    def _report_bad(self):
        xv = np.hstack([self.x, self.v, self.w])
        nonfinite = np.flatnonzero(~np.all(np.isfinite(xv), axis=1))
        if nonfinite.size:
            i = int(nonfinite[0])
            raise NonFiniteError(
                f"step {self.step_count}: particle {self.ids[i]} has a non-finite state (x = {self.x[i].tolist()}, "
                f"v = {self.v[i].tolist()}); {nonfinite.size} particles affected. The run stopped before "
                f"writing anything; the last checkpoint is intact.")
        outside = np.flatnonzero(np.any((self.x < self.lo) | (self.x > self.hi), axis=1))
        i = int(outside[0])
        raise EscapedParticleError(
            f"step {self.step_count}: particle {self.ids[i]} escaped the domain {tuple(self.lo)}..{tuple(self.hi)} "
            f"(x = {self.x[i].tolist()}, v = {self.v[i].tolist()}); {outside.size} particles outside. "
            f"The run stopped before writing anything; the last checkpoint is intact.")

    _PARTICLE_ARRAYS = ("x", "v", "w", "f", "tq", "xref", "radius", "mass", "ids", "phist", "pmask")

    def _renumber(self, index: np.ndarray) -> None:
        """The particle arrays in a new order: new p is old index[p] (unlisted particles are
        dropped); the neighbour lists are left in the old numbering."""
        for name in self._PARTICLE_ARRAYS:
            setattr(self, name, gathered(getattr(self, name), index))
        self._external = {k: None if a is None else gathered(a, index) for k, a in self._external.items()}
        self._update_inertia()

    def _permute(self, index: np.ndarray) -> None:
        """Renumber particles and their neighbour lists: new p is old index[p] (unlisted particles
        are dropped)."""
        n_old = self.x.shape[0]
        self._renumber(index)
        self.nlist.permute(index, n_old)

    def _remove_above_outlet(self) -> int:
        keep = self.x[:, 2] <= self.outlet_z
        gone = int((~keep).sum())
        self.removed_ids.extend(self.ids[~keep].tolist())
        self._permute(np.flatnonzero(keep))
        self.removed += gone
        return gone

    def _rebuild(self) -> None:
        """New neighbour lists; every sort_every-th time particles are first renumbered in cell
        order (as LAMMPS' atom sorting), so that neighbours are close in memory and the search
        takes the half stencil; the new lists take the contact histories from the old ones through
        the renumbering (NeighbourList.build's old_of_new) instead of renumbering the old lists."""
        old_of_new = None
        if self.sort_every and self.nlist.builds % self.sort_every == 0 and self.x.shape[0] > 1000:
            old_of_new = self.nlist.spatial_order(self.x, self.radius)
            self._renumber(old_of_new)
        self.nlist.build(self.x, self.radius, self.tris, self.tcentre, self.tradius, old_of_new)
        self.xref[:] = self.x

    def run(self, nsteps: int, checkpoint_every: int | None = None, checkpoint_path=None, callback=None) -> int:
        """Advance nsteps steps; returns how many particles left through the outlet meanwhile.
        With checkpoint_every and checkpoint_path, saves an atomic checkpoint every so many steps;
        callback(sim), if given, is called after every step.

        The steps run in the compiled ``advance``; it comes back here after a drift that needs
        Python (a bad particle: raise; particles above the outlet: remove; lists that may miss a
        contact, dem.kernel_template.stale: rebuild), then continues with that step's forces ("drifted")."""
        half2 = (0.5 * self.skin) ** 2
        gone = 0
        left = int(nsteps)
        drifted = 0
        every = int(checkpoint_every) if checkpoint_every and checkpoint_path is not None else 0
        while left > 0 or drifted:
            # new steps this call may start; a step in progress (drifted) is finished first
            chunk = left
            if callback is not None:
                chunk = 0 if drifted else min(chunk, 1)
            if every:
                to_mark = every - self.step_count % every
                chunk = min(chunk, to_mark % every if drifted else to_mark)
            args = self._kernel_args()           # first: it renews the chunk plan that _pick looks at
            done, drifted, _, bad, above = self._pick(self.k.advance)(
                chunk, drifted, self.inv_mass, self.inv_inertia, self.xref, self.lo, self.hi, self.outlet_z,
                half2, *args)
            self.step_count += done
            for _ in range(done):
                self.time += self.dt
            left -= done
            if drifted:
                if bad:
                    self._report_bad()
                if above:
                    gone += self._remove_above_outlet()
                if self.x.shape[0]:
                    self._rebuild()
                continue
            if callback is not None:
                callback(self)
            if every and self.step_count % every == 0:
                from dem.checkpoint import save_checkpoint
                save_checkpoint(checkpoint_path, self)
        return gone

    # ------------------------------------------------------------------ external (fluid) forces
    def _set_external(self, name, value):
        """Replace an external force/torque array; the force of the current step is corrected at
        once, so the next half-step kick already uses it (velocity Verlet stays consistent)."""
        old = self._external[name]
        new = None if value is None else np.ascontiguousarray(value, dtype=np.float64).reshape(self.x.shape)
        target = getattr(self, name)
        if old is not None:
            target -= old
        if new is not None:
            target += new
        self._external[name] = new

    external_force = property(lambda self: self._external["f"], lambda self, v: self._set_external("f", v),
                              doc="(N, 3) force (N) added to every particle's contact force, or None")
    external_torque = property(lambda self: self._external["tq"], lambda self, v: self._set_external("tq", v),
                               doc="(N, 3) torque (N m) added to every particle's contact torque, or None")

    # ------------------------------------------------------------------ observables
    @property
    def n(self) -> int:
        return int(self.x.shape[0])

    def plane_wall_loads(self) -> np.ndarray:
        """(n, 4): the force (N) the plane walls exert on each particle in the present state, x, y, z,
        and the sum of their normal force magnitudes (kernel plane_wall_loads: the contacts of the last
        force call, evaluated again; nothing in the state changes)."""
        out = np.empty((self.x.shape[0], 4))
        self.k.plane_wall_loads(self.x, self.v, self.w, self.radius, self.mass, self.planes, self.phist, self.pw,
                                self.dt, out)
        return out

    def kinetic_energy(self, rotational: bool = True) -> float:
        """Total kinetic energy (J): 1/2 sum m v^2 (+ 1/2 sum I w^2)."""
        ke = 0.5 * float(np.sum(self.mass * np.einsum("ij,ij->i", self.v, self.v)))
        if rotational:
            ke += 0.5 * float(np.sum(self.inertia * np.einsum("ij,ij->i", self.w, self.w)))
        return ke

    def contacts_per_particle(self) -> float:
        from dem.overlap import count_contacts
        # the half list holds each touching pair once; each counts for both its particles
        return 2.0 * count_contacts(self.x, self.radius, self.nlist.nbr, self.nlist.start) / max(self.n, 1)

    def state(self) -> ParticleState:
        return ParticleState(x=self.x.copy(), v=self.v.copy(), w=self.w.copy(), radius=self.radius.copy(),
                             mass=self.mass.copy(), ids=self.ids.copy(), time=self.time, step=self.step_count,
                             removed=self.removed)

    def history(self) -> dict:
        """Everything besides the state that a bit-for-bit restart needs; the external force and
        torque arrays only when they are set. The arrays are the simulation's own (no copies):
        save or copy them before the simulation runs on."""
        ext = {"external_" + k: a for k, a in self._external.items() if a is not None}
        return {**ext, **self.nlist.history(), "phist": self.phist, "xref": self.xref, "f": self.f, "tq": self.tq}

    @classmethod
    def from_state(cls, config: DEMConfig, state: ParticleState, history=None) -> "Simulation":
        return cls(config, state.x, state.v, state.w, radius=state.radius, mass=state.mass, ids=state.ids,
                   time=state.time, step=state.step, removed=state.removed, history=history)
