"""Verification cases of the CFD-DEM coupling (issue 4) against analytic results.

Each case takes keyword overrides (diameter m, density kg/m3, drag effect name, gas model "A"/"B",
...) and returns records {name, measured, expected, rel_error, unit, note, tolerance}
(meshes.verification_record). ``CASES`` maps case names to functions, ``SLOW`` names those that take
a minute or more; ``spoutbed verify`` runs them as ``coupling.NAME`` (studies/runs/verify.py) and
tests/coupling/test_coupling_verification.py calls the same functions.

The gas lives on a 2D x-z rectangle (meshes.rectangle) of a pseudo-2D bed of depth D;
particles are 3D with y across the depth. Air: rho_g 1.225 kg/m3, mu_g 1.7894e-5 Pa s (GasParams).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import ufl
from dolfinx import fem

from coupling.cfd_dem_loop import CfdDem
from coupling.closures.drag import ergun_pressure_gradient, jit_law, law_for
from coupling.momentum_exchange import EPS_MAX_DRAG
from coupling.params import CouplingParams, GasParams, InterphaseFlags, VoidFractionParams
from coupling.prescribed_particles import ExplicitParticles
from dem.engine import Simulation
from meshes.rectangle import tagged_rectangle
from meshes.verification_record import record

GRAVITY = 9.81
SETTLING_DEPTH = 0.01
"""Depth (m) of the column of settling_sphere (its width is 0.04 m)."""


# ----------------------------------------------------------------------------- hand computations
def terminal_velocity(drag, eps, d, rho_p, rho_g, mu_g, g=GRAVITY):
    """The drag law's terminal velocity by hand: bisection (200 halvings of [0, 100] m/s) of
    K(v) v = (rho_p - rho_g) V g, K = beta(eps, v) V/(1 - eps) the per-particle coefficient of
    coupling.momentum_exchange (model A: drag plus the pressure-gradient force, whose hydrostatic
    part is the buoyancy rho_g V g)."""
    beta = jit_law(law_for(drag))
    vol = math.pi / 6 * d ** 3
    e = min(eps, EPS_MAX_DRAG)

    def excess(v):
        return beta(e, v, d, rho_g, mu_g) * vol / (1 - e) * v - (rho_p - rho_g) * vol * g

    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def minimum_fluidisation_velocity(drag, eps, d, rho_p, rho_g, mu_g, g=GRAVITY):
    """U_mf by hand: the superficial velocity at which the drag law's pressure gradient through a
    fixed bed, -dp/dz - rho_g g = beta(eps, U/eps) U/eps^2, equals the bed's buoyant weight per
    volume (1 - eps)(rho_p - rho_g) g; bisection on [0, 100] m/s."""
    beta = jit_law(law_for(drag))
    weight = (1 - eps) * (rho_p - rho_g) * g
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if beta(eps, mid / eps, d, rho_g, mu_g) * mid / eps ** 2 < weight else (lo, mid)
    return 0.5 * (lo + hi)


def _inlet_pressure(gas):
    """Mean pressure on the P1 dofs of the floor z = 0 (the INLET of meshes.rectangle)."""
    coords = gas.Q.tabulate_dof_coordinates()
    return float(gas.p.x.array[np.isclose(coords[:, 1], 0.0)].mean())


# ----------------------------------------------------------------------------- set-ups
def settling_sphere(diameter=100e-6, density=2500.0, drag="drag-wen-yu", coarse_graining=None):
    """One sphere released at rest near the top of a closed-bottom column of still air (no inlet
    flow, no-slip walls, smoothed void fraction), moved by coupling.prescribed_particles under
    gravity and the gas forces of model A. Runs 6 relaxation times tau = v_t/g (300 gas steps of 10
    particle steps); the column is 0.3 m tall or 1.2 times the fall, whichever is more.
    Returns (loop, particles, v_t of the drag law at the particle's void fraction). The column is
    0.04 m wide and 0.01 m deep: a sphere of a fifth of that depth or more is refused (ValueError),
    since its void fraction would be clipped and its expected velocity meaningless. With
    ``coarse_graining`` s the sphere is a parcel of diameter s d standing for s^3 particles of d
    (dem.coarse_graining), and v_t is one particle's at the parcel's void fraction."""
    s = 1.0 if coarse_graining is None else float(coarse_graining)
    if not s * diameter < 0.2 * SETTLING_DEPTH:
        raise ValueError(f"diameter must be below {0.2 * SETTLING_DEPTH:g} m, a fifth of the settling column's "
                         f"{SETTLING_DEPTH:g} m depth (got {diameter!r})")
    gas = GasParams(inlet_velocity=0.0, depth=SETTLING_DEPTH, wall="no-slip")
    v_guess = terminal_velocity(drag, 1.0, diameter, density, gas.rho_g, gas.mu_g)
    t_run = 6.0 * v_guess / GRAVITY
    height = max(0.3, 1.2 * v_guess * t_run + 0.02)
    msh, ft = tagged_rectangle(0.04, height, 4, 24)
    gas = GasParams(inlet_velocity=0.0, depth=SETTLING_DEPTH, wall="no-slip", dt=t_run / 300)
    prm = CouplingParams(drag=drag, substeps=10, gas=gas,
                         void_fraction=VoidFractionParams(method="smoothed", filter_length=0.01, clip_min=0.3),
                         forces=InterphaseFlags.for_model("A"), coarse_graining=coarse_graining)
    particles = ExplicitParticles([[0.003, 0.005, height - 0.02]], 0.5 * s * diameter, density, dt=t_run / 3000)
    loop = CfdDem(msh, ft, prm, particles)
    loop.run(300)
    v_t = terminal_velocity(drag, float(loop.eps_p[0]), diameter, density, gas.rho_g, gas.mu_g)
    return loop, particles, v_t


def packed_bed(diameter=2e-3, void_fraction=0.4, velocity=0.3, model="A", drag="drag-ergun"):
    """A fixed bed: one immobile sphere at the centroid of each of the 80 triangles of a
    20 mm x 50 mm column (4 x 10 x 2 cells), the depth chosen so that every cell's void fraction is
    ``void_fraction`` exactly (centre counts); air enters the whole floor at the superficial
    ``velocity``, slip walls, the ``drag`` law (Ergun by default), 60 gas steps of 1 ms.
    Returns (loop, column height)."""
    d, eps = diameter, void_fraction
    width, height, nx, nz = 0.02, 0.05, 4, 10
    msh, ft = tagged_rectangle(width, height, nx, nz)
    area = width * height / (2 * nx * nz)
    depth = (math.pi / 6 * d ** 3) / ((1 - eps) * area)
    xy = msh.geometry.x[msh.geometry.dofmap.array.reshape(-1, 3)][:, :, :2].mean(axis=1)
    x = np.column_stack([xy[:, 0], np.full(xy.shape[0], 0.5 * depth), xy[:, 1]])
    gas = GasParams(inlet_velocity=velocity, depth=depth, wall="slip", dt=1e-3, model=model)
    prm = CouplingParams(drag=drag, substeps=1, gas=gas,
                         void_fraction=VoidFractionParams(method="centres", clip_min=min(0.3, 0.5 * eps)),
                         forces=InterphaseFlags.for_model(model))
    particles = ExplicitParticles(x, 0.5 * d, 2500.0, dt=1e-3, fixed=True)
    loop = CfdDem(msh, ft, prm, particles)
    loop.run(60)
    return loop, height


def front_back_channel_pressure(law, gap=0.015, velocity=5.0, height=0.05, steps=120, dt=2e-4):
    """Inlet-mean pressure (Pa) of air alone (no particles) driven up a slip-walled column 0.01 m wide
    and ``height`` high (2 x 10 cells) between front and back walls ``gap`` apart with the gas
    friction ``law`` (coupling.closures.front_back_gas; None: no such walls), after ``steps`` gas
    steps of ``dt``; the production solver (coupling.gas_vans, P2-P1). The plug flow is set by
    continuity at once; the incremental pressure relaxes to it over some 100 steps whatever the
    step: at 5 m/s without walls the drop less the gas column is 0.03-0.6 Pa off after 20-40 steps,
    below 1e-4 Pa after 80-120 (dt 2e-4, 5e-4 and 1e-3 s, measured 2026-12-24)."""
    from coupling.gas_vans import VansGas
    msh, ft = tagged_rectangle(0.01, height, 2, 10)
    gas = VansGas(msh, ft, GasParams(inlet_velocity=velocity, depth=gap, wall="slip", dt=dt, front_back_gas=law))
    for _ in range(steps):
        gas.step()
    return _inlet_pressure(gas)


def drag_impulse_balance(model="A", diameter=1e-3, density=2500.0, drag="drag-gidaspow", steps=20, seed=3):
    """300 free spheres (coupling.prescribed_particles, no contacts) thrown at random velocities
    (mean 0.5 m/s along +x, spread 1 m/s) into a 1.5 m/s air stream through a 40 mm x 80 mm column
    (smoothed void fraction), for ``steps`` gas steps of 1 ms. After every step the momentum the gas
    loses to drag, D int (beta u - beta u_s) dA (the drag term of coupling.gas_vans, assembled from
    its own fields), is added up beside the impulse the particles receive (CfdDem.drag_impulse).
    Returns (gas-side impulse (2,), particle-side impulse (x, z)) in N s."""
    rng = np.random.default_rng(seed)
    width, height, depth, n = 0.04, 0.08, 0.01, 300
    msh, ft = tagged_rectangle(width, height, 8, 16)
    x = np.column_stack([rng.uniform(-0.45, 0.45, n) * width, rng.uniform(0.1, 0.9, n) * depth,
                         rng.uniform(0.1, 0.6, n) * height])
    gas = GasParams(inlet_velocity=1.5, depth=depth, wall="no-slip", dt=1e-3, model=model)
    prm = CouplingParams(drag=drag, substeps=5, gas=gas,
                         void_fraction=VoidFractionParams(method="smoothed", filter_length=3 * diameter,
                                                          clip_min=0.3),
                         forces=InterphaseFlags.for_model(model))
    particles = ExplicitParticles(x, 0.5 * diameter, density, dt=gas.dt / prm.substeps)
    particles.v[:] = rng.normal(0.0, 1.0, (n, 3)) + np.array([0.5, 0.0, 0.0])
    loop = CfdDem(msh, ft, prm, particles)
    g = loop.gas
    lost = [fem.form(depth * (g.beta * g.u[k] - g.beta_us[k]) * ufl.dx) for k in (0, 1)]
    gas_side = np.zeros(2)
    for _ in range(steps):
        loop.step()
        gas_side += float(g.dt.value) * np.array([fem.assemble_scalar(f) for f in lost])
    return gas_side, loop.drag_impulse[[0, 2]].copy()


class FluidisedSeries(NamedTuple):
    """What fluidised_bed records at every gas step (the first six) and the bed's constants."""
    times: np.ndarray      # s
    dp: np.ndarray         # inlet pressure minus the gas column rho_g g H, Pa
    outflow: np.ndarray    # the gas's net outflow of vertical momentum, int rho_g eps u_z (u . n) ds / W, Pa
    plate: np.ndarray      # the plate's upward force on the spheres per cross-section area, Pa (_PlateMeter)
    momentum: np.ndarray   # the spheres' vertical momentum per cross-section area, kg/m/s
    count: np.ndarray      # spheres in the column (those thrown above the top leave through the outlet)
    mass: float            # of one sphere, kg
    area: float            # cross-section W D, m2
    u: float               # superficial gas velocity, m/s
    u_mf: float            # the drag law's U_mf at eps 0.45, m/s


class _PlateMeter(Simulation):
    """A DEM simulation that sums the vertical impulse of its plane walls on the particles over
    every step (the z components of plane_wall_loads after each step, times dt): in a box of
    frictionless spheres only the floor pushes vertically. take_impulse() returns the sum since
    the last call (N s)."""
    _impulse = 0.0

    def run(self, nsteps, **kwargs):
        return super().run(nsteps, callback=self._meter, **kwargs)

    def _meter(self, sim):
        self._impulse += float(sim.plane_wall_loads()[:, 2].sum()) * sim.dt

    def take_impulse(self) -> float:
        impulse, self._impulse = self._impulse, 0.0
        return impulse


def fluidised_bed(diameter=2e-3, density=2500.0, drag="drag-gidaspow", model="A", velocity_ratio=2.0,
                  t_end=1.3, seed=1):
    """A bed of frictionless DEM spheres (dem.engine.Simulation, linear spring-dashpot k = 1000 N/m
    scaled with d/2 mm, e = 0.9) in a column 15 d wide, 3 d deep and 150 d tall whose floor is a
    DEM-only distributor plate at z = 5 d above the gas inlet (the gas enters the plenum below the
    plate at the superficial velocity U = velocity_ratio U_mf, with U_mf the drag law's at eps = 0.45).
    The spheres (55 % of a 15 d layer) are inserted at random in a layer twice that height and fall
    into the gas stream (ramped over 0.05 s). Centre-count void fraction on cells of 2.5 d (with it,
    the pressure-gradient forces on the particles sum to exactly the solids' share of the gas
    pressure force), slip gas walls, gas step 1 ms. Returns a FluidisedSeries."""
    from dem.insertion import insert_random
    from dem.params import DEMConfig, LinearSpringDashpot, Walls
    from dem.walls import box_planes

    d, r = diameter, 0.5 * diameter
    width, depth, height, plate = 15 * d, 3 * d, 150 * d, 5 * d
    air = GasParams()
    u_mf = minimum_fluidisation_velocity(drag, 0.45, d, density, air.rho_g, air.mu_g)
    u_in = velocity_ratio * u_mf
    gas = GasParams(inlet_velocity=u_in, ramp_time=0.05, depth=depth, wall="slip", dt=1e-3, model=model)
    n = int(0.55 * width * depth * 15 * d / (math.pi / 6 * d ** 3))
    walls = Walls(planes=box_planes((-width / 2, 0.0, plate), (width / 2, depth, height), skip=("z1",)),
                  outlet_height=height, domain_min=(-width, -depth, -height), domain_max=(width, 2 * depth, 2 * height))
    x = insert_random(np.full(n, r), (-width / 2, 0.0, plate), (width / 2, depth, plate + 30 * d), walls=walls,
                      seed=seed)
    contact = LinearSpringDashpot(stiffness=1000.0 * d / 2e-3, restitution=0.9)
    probe = DEMConfig(radii=np.full(n, r), density=density, contact=contact, dt=1.0, walls=walls)
    mass = float(probe.masses()[0])
    substeps = max(1, math.ceil(gas.dt / (0.1 * contact.collision_time(mass / 2))))
    cfg = DEMConfig(radii=np.full(n, r), density=density, contact=contact, dt=gas.dt / substeps, walls=walls)
    sim = _PlateMeter(cfg, x)
    sim.external_force, sim.external_torque = np.zeros((n, 3)), np.zeros((n, 3))
    msh, ft = tagged_rectangle(width, height, 6, 60)
    prm = CouplingParams(drag=drag, substeps=substeps, gas=gas,
                         void_fraction=VoidFractionParams(method="centres", clip_min=0.3),
                         forces=InterphaseFlags.for_model(model))
    loop = CfdDem(msh, ft, prm, sim)
    steps = int(round(t_end / gas.dt))
    g_u, n_out = loop.gas.u, ufl.FacetNormal(msh)
    outflow = fem.form(gas.rho_g * loop.gas.eps * g_u[1] * ufl.dot(g_u, n_out) * ufl.ds)
    times, dp, flux, plate, momentum = (np.empty(steps) for _ in range(5))
    count = np.empty(steps, dtype=int)
    for k in range(steps):
        loop.step()
        times[k], count[k] = loop.gas.time, sim.n
        dp[k] = _inlet_pressure(loop.gas) - gas.rho_g * gas.gravity * height
        flux[k] = fem.assemble_scalar(outflow) / width
        plate[k] = sim.take_impulse() / (gas.dt * width * depth)
        momentum[k] = mass * float(sim.v[:, 2].sum()) / (width * depth)
    return FluidisedSeries(times, dp, flux, plate, momentum, count, mass, width * depth, u_in, u_mf)


def _carried_by_gas_and_plate(bed: FluidisedSeries, density, t_average, label, context):
    """Two records of a fluidised_bed run over its gas steps after t_average, each over the bed's
    buoyant weight per area W = N m_p (1 - rho_g/rho_p) g/(W D) (N the spheres in the column at each
    step, averaged). The spheres' vertical momentum balance over the window T: the gas's force on
    them (the pressure drop less the gas's net outflow of vertical momentum) and the plate's carry
    the weight and change the spheres' momentum P,
        (mean(dp - outflow + F_plate/A) - (P_end - P_start)/(A T)) / W = 1   (1 %);
    and the gas's share, mean(dp)/W, with the standard error of 10 batch means (reported: the plate
    carries what a collapsing slug lays on it)."""
    window = bed.times > t_average
    first = int(np.argmax(window))
    span = float(bed.times[-1] - bed.times[first - 1])
    weight = float((bed.count[window] * bed.mass * (1.0 - GasParams().rho_g / density) * GRAVITY / bed.area).mean())
    gas, held, flux = (a[window] / weight for a in (bed.dp, bed.plate, bed.outflow))
    inertia = float(bed.momentum[-1] - bed.momentum[first - 1]) / span / weight
    batches = np.array([b.mean() for b in np.array_split(gas, 10)])
    error = float(batches.std(ddof=1) / math.sqrt(len(batches)))
    half = len(gas) // 2
    note = (f"{context}, mean of {len(gas)} gas steps over {bed.times[first - 1]:.3g}-{bed.times[-1]:.3g} s, "
            f"weight {weight:.4g} Pa")
    return [record(f"momentum balance at {label} (plateau)", float((gas - flux + held).mean()) - inertia, 1.0,
                   "-", note + f"; of the weight: gas {gas.mean():.4f}, momentum outflow {flux.mean():.4f}, plate "
                   f"{held.mean():.4f}, the spheres' momentum change {inertia:.4f}; expected: the bed's weight",
                   tolerance=0.01),
            record(f"dp/weight at {label} (plateau)", float(gas.mean()), 1.0, "-",
                   note + f"; +- {error:.4f} (standard error, 10 batch means), halves {gas[:half].mean():.4f}, "
                   f"{gas[half:].mean():.4f}; the gas's share of the weight (reported)")]


# ----------------------------------------------------------------------------- cases
def single_sphere_terminal_velocity(diameter=100e-6, density=2500.0, drag="drag-wen-yu"):
    """A sphere settling in still air reaches the terminal velocity of its drag law, found by hand
    (bisection of drag + pressure-gradient force = weight at the particle's void fraction); 2 %.
    The gas stays nearly still: its largest speed is below 5 % of v_t."""
    loop, particles, v_t = settling_sphere(diameter, density, drag)
    v = -float(particles.v[0, 2])
    note = (f"d = {diameter:g} m, rho_p = {density:g} kg/m3, {drag}, eps at the particle "
            f"{float(loop.eps_p[0]):.6f}, {loop.steps} gas steps to t = {loop.gas.time:.3g} s")
    return [record("settling velocity", v, v_t, "m/s", note + "; expected: drag-law terminal velocity",
                   tolerance=0.02),
            record("largest gas speed / v_t", loop.gas.max_speed() / v_t, 0.0, "-",
                   "the drag reaction stirs the still air only a little", tolerance=0.05)]


def ergun_packed_bed(diameter=2e-3, void_fraction=0.4, velocity=0.3, model="A"):
    """Air through a fixed bed of spheres below minimum fluidisation: the inlet pressure minus the
    gas column, over the bed height, against the Ergun (1952) equation
    -dp/dz = 150 alpha_s^2 mu U/(eps^3 d^2) + 1.75 alpha_s rho_g U^2/(eps^3 d) (Ergun drag); 5 %."""
    loop, height = packed_bed(diameter, void_fraction, velocity, model)
    gas = loop.params.gas
    measured = _inlet_pressure(loop.gas) / height - gas.rho_g * gas.gravity
    ergun = ergun_pressure_gradient(void_fraction, velocity, diameter, gas.rho_g, gas.mu_g)
    u_mf = minimum_fluidisation_velocity("drag-ergun", void_fraction, diameter, 2500.0, gas.rho_g, gas.mu_g)
    eps_range = (float(loop.eps_p.min()), float(loop.eps_p.max()))
    return [record("-dp/dz through the packed bed", measured, ergun, "Pa/m",
                   f"U = {velocity:g} m/s superficial = {velocity / u_mf:.2f} U_mf of 2500 kg/m3 spheres "
                   f"(U_mf = {u_mf:.3g} m/s), d = {diameter:g} m, eps in [{eps_range[0]:.12g}, {eps_range[1]:.12g}], "
                   f"model {model}; expected: Ergun (1952)", tolerance=0.05)]


def fluidised_plateau(diameter=2e-3, density=2500.0, drag="drag-gidaspow", model="A",
                      velocity_ratios=(2.0, 2.5), t_end=2.3, t_average=0.3):
    """Above minimum fluidisation the bed's buoyant weight per unit area, N m_p (1 - rho_g/rho_p) g/(W D)
    with N the particles in the column at each step, is carried by the gas and the distributor plate:
    the spheres' momentum balance over the window from t_average to t_end against the weight, 1 %,
    at every velocity (the plateau; _carried_by_gas_and_plate); the gas's share is reported with its
    standard error. A slugging DEM bed of about 700 frictionless spheres; slow (1.5 to 2 minutes per
    velocity on one core).

    The average is over 2 s because the slugs make the pressure drop swing by +-25 % at a few Hz,
    and the distributor carries part of the bed while a slug collapses onto it (2.6 % of the weight
    at 2 U_mf, 4 % at 2.5). The balance closes to 0.8 % at 2 U_mf and 1.1 % at 2.5 U_mf (2026-12-24;
    0.3 % for the 1 mm beads of minimum_fluidisation at lower speeds). The rest grows with the gas
    speed; its cause is not established (the inlet pressure, measured as the nodal or the integral
    mean alike, is not the discrete equations' own reaction force at a Dirichlet inlet: the
    likeliest)."""
    records = []
    for ratio in velocity_ratios:
        bed = fluidised_bed(diameter, density, drag, model, ratio, t_end)
        context = (f"U = {bed.u:.3g} m/s (U_mf = {bed.u_mf:.3g} m/s at eps 0.45, {drag}, model {model}), "
                   f"{bed.count[0]} particles of {diameter:g} m ({bed.count[0] - bed.count[-1]} thrown out)")
        records += _carried_by_gas_and_plate(bed, density, t_average, f"{ratio:g} U_mf", context)
    return records


def front_back_friction(gap=0.015, laminar_velocity=0.5, turbulent_velocity=5.0):
    """Air alone between the front and back walls of the pseudo-2D bed (front_back_channel_pressure)
    against developed flow between plates: the pressure drop less the gas column is 12 mu U L / D^2
    for the laminar walls (plane Poiseuille, Batchelor 1967, Sec. 4.2; at ``laminar_velocity``) and
    C_f rho U^2 L / D with Dean's (1978) C_f = 0.073 Re^(-1/4), Re = rho U D / mu, for the turbulent
    ones (at ``turbulent_velocity``); each to 1e-3, after 120 steps at CFL 0.2. The same closure as the TFM's gas
    (tfm.front_back_poiseuille)."""
    air, height = GasParams(), 0.05
    column = air.rho_g * air.gravity * height
    records = []
    for law, u in (("laminar", laminar_velocity), ("turbulent", turbulent_velocity)):
        reynolds = air.rho_g * u * gap / air.mu_g
        if law == "laminar":
            expected, source = 12.0 * air.mu_g * u * height / gap ** 2, "12 mu U L / D^2 (plane Poiseuille)"
        else:
            expected = 0.073 * reynolds ** -0.25 * air.rho_g * u ** 2 * height / gap
            source = "C_f rho U^2 L / D, C_f = 0.073 Re^-1/4 (Dean 1978)"
        dp = front_back_channel_pressure(law, gap, u, height) - column
        records.append(record(f"{law} friction pressure drop, D = {gap:g} m", dp, expected, "Pa",
                              f"air alone, U {u:g} m/s, Re = rho U D/mu = {reynolds:.0f}, column {height:g} m; "
                              f"expected: {source}", tolerance=1e-3))
    return records


def momentum_exchange(diameter=1e-3, density=2500.0, drag="drag-gidaspow", steps=20):
    """The momentum the particles receive by drag equals the momentum the gas loses, summed over a
    coupled run of free particles in an air stream, in models A and B (x and z components); 1e-10.
    Expected: the impulse on the particles; measured: the gas's loss assembled from its own fields."""
    records = []
    for model in ("A", "B"):
        gas_side, particle_side = drag_impulse_balance(model, diameter, density, drag, steps)
        for k, axis in enumerate("xz"):
            records.append(record(f"drag impulse {axis}, model {model}", gas_side[k], particle_side[k], "N s",
                                  f"{steps} gas steps, 300 particles of {diameter:g} m, {drag}; measured: gas "
                                  "loss D int(beta u - beta u_s) dA dt", tolerance=1e-10))
    return records



def minimum_fluidisation(diameter=1e-3, density=2500.0, void_fraction=0.4, drag="drag-gidaspow", model="A",
                         fixed_ratios=(0.5, 0.7, 0.9), fluidised_ratios=(1.3, 1.6, 2.0), t_end=2.3, t_average=0.3):
    """Minimum fluidisation of CFD-DEM beds of 1 mm glass in air: the pressure drop against the
    superficial velocity U (ratios of U_mf of Ergun at ``void_fraction``). Fixed-bed branch: the
    packed_bed column (eps exactly ``void_fraction``, 50 mm) at fixed_ratios, against Ergun (1952), 5 %;
    plateau: the fluidised_bed DEM bed at fluidised_ratios, whose buoyant weight the gas's pressure
    drop and the distributor plate carry together (against 1, 1 %); the gas's share f of it, taken
    onto the packed column's bed as f (1 - eps)(rho_p - rho_g) g H, is the plateau of the fit. U_mf where the fitted branches meet
    (coupling.closures.fluidisation) against Ergun's U_mf at ``void_fraction`` and Wen & Yu (1966),
    10 %. Slow (the DEM bed: about 30 s of one core per velocity, 2 minutes on a loaded machine)."""
    from coupling.closures.fluidisation import (ergun_minimum_fluidisation, fluidisation_fit,
                                                wen_yu_minimum_fluidisation)
    air = GasParams()
    rho_g, mu_g, eps = air.rho_g, air.mu_g, void_fraction
    u_ergun = ergun_minimum_fluidisation(eps, diameter, density, rho_g, mu_g)
    u_wen_yu = wen_yu_minimum_fluidisation(diameter, density, rho_g, mu_g)
    u_law = minimum_fluidisation_velocity(drag, 0.45, diameter, density, rho_g, mu_g)   # fluidised_bed's scale
    records, u, dp = [], [], []
    for ratio in fixed_ratios:
        loop, height = packed_bed(diameter, eps, ratio * u_ergun, model, drag)
        gradient = _inlet_pressure(loop.gas) / height - rho_g * GRAVITY
        expected = ergun_pressure_gradient(eps, ratio * u_ergun, diameter, rho_g, mu_g)
        u.append(ratio * u_ergun)
        dp.append(gradient * height)
        records.append(record(f"-dp/dz at {ratio:g} U_mf (fixed bed)", gradient, expected, "Pa/m",
                              f"U = {ratio * u_ergun:.4g} m/s, packed_bed at eps {eps:g}, {drag}; expected: Ergun (1952)",
                              tolerance=0.05))
    weight_per_volume = (1.0 - eps) * (density - rho_g) * GRAVITY
    for ratio in fluidised_ratios:
        bed = fluidised_bed(diameter, density, drag, model, ratio * u_ergun / u_law, t_end)
        context = f"U = {bed.u:.4g} m/s, {bed.count[0]} DEM spheres ({bed.count[0] - bed.count[-1]} thrown out)"
        balance, share = _carried_by_gas_and_plate(bed, density, t_average, f"{ratio:g} U_mf", context)
        u.append(bed.u)
        dp.append(share["measured"] * weight_per_volume * height)
        records += [balance, share]
    fit = fluidisation_fit(np.array(u), np.array(dp))
    fitted = (f"fit on the packed column ({height:g} m at eps {eps:g}): fixed bed dp = {fit.a:.5g} U + {fit.b:.5g} U^2 "
              f"on the {fit.split} lowest velocities, plateau {fit.plateau:.5g} Pa (the bed weight "
              f"{weight_per_volume * height:.5g} Pa); {diameter:g} m beads of {density:g} kg/m3 in air")
    return records + [
        record("U_mf (intersection) vs Ergun", fit.u_mf, u_ergun, "m/s",
               fitted + f"; expected: Ergun (1952) at e = {eps:g}", tolerance=0.1),
        record("U_mf (intersection) vs Wen-Yu", fit.u_mf, u_wen_yu, "m/s",
               fitted + "; expected: Wen & Yu (1966), a correlation of beds with e_mf about 0.4 "
               f"(Ergun at e = {eps:g} gives {u_ergun / u_wen_yu:.3f} of it)", tolerance=0.1)]

CASES = {
    "terminal_velocity": single_sphere_terminal_velocity,
    "ergun_packed_bed": ergun_packed_bed,
    "fluidised_plateau": fluidised_plateau,
    "momentum_exchange": momentum_exchange,
    "front_back_friction": front_back_friction,
    "minimum_fluidisation": minimum_fluidisation,
}
SLOW = {"fluidised_plateau", "minimum_fluidisation"}   # run only when named: a minute or more of coupled DEM per velocity
