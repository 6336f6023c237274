"""Verification of coarse-grained CFD-DEM (dem.coarse_graining): the minimum fluidisation of one bed
of 1 mm glass beads in air computed with particles (s = 1) and with parcels of s = 2 and 3.

The bed (coarse_grained_bed): frictionless DEM spheres (linear spring-dashpot K = 1000 N/m scaled with
d/2 mm, e = 0.9, as coupling.verification.fluidised_bed, then scaled to the parcels by
dem.coarse_graining.scaled_contact) in a column W = 36 d wide and D = 18 d deep (by default), so that at s = 3 it is
12 parcels wide and 6 deep (the 15 d x 3 d column of coupling.verification.fluidised_bed would be 5 x 1
parcels at s = 3: too few across it for a packing like the particles'); the solids of an 18 d layer at
a fraction of 0.6 (N = 0.6 W D 18 d / (pi d^3/6), N/s^3 parcels, rounded) are inserted at random in a
layer twice that height above a DEM-only distributor plate at z = 6 d and settle in still gas; then the
inlet follows a staircase of superficial velocities, each held, and the pressure drop (inlet pressure
minus the gas column) is averaged over the second part of each hold. The gas mesh (cells of 6 d x 6 d,
the width in cells of about 6 d, centre-count void fraction, slip walls, gas step 1 ms) and the staircase are the same at every s;
the DEM step is 0.1 of the parcels' collision time (so ~s times larger) and the DEM sub-steps per gas
step follow.
"""
from __future__ import annotations

import math
import time

import numpy as np

from coupling.params import CouplingParams, GasParams, InterphaseFlags, VoidFractionParams
from meshes.rectangle import tagged_rectangle
from meshes.verification_record import record

GRAVITY = 9.81
SETTLE_TIME = 0.25
"""s of still gas while the inserted bed settles onto the plate."""


def _staircase(levels, holds, settle=SETTLE_TIME, ramp=0.02):
    """inlet_schedule points (t, fraction) of a staircase: 0 until ``settle``, then each level reached
    by a linear ramp of ``ramp`` s and held for its hold; returns (points, [(start, end) of each hold's
    steady part: after its ramp])."""
    points, windows, t = [(0.0, 0.0), (settle, 0.0)], [], settle
    for level, hold in zip(levels, holds):
        points.append((t + ramp, level))
        windows.append((t + ramp, t + hold))
        points.append((t + hold, level))
        t += hold
    return tuple(points), windows


def coarse_grained_bed(factor=1.0, diameter=1e-3, density=2500.0, drag="drag-gidaspow", model="A",
                       levels=(0.3, 0.45, 0.6, 1.5, 2.0), holds=(0.1, 0.1, 0.1, 0.5, 0.5), u_ref=None, seed=1,
                       width_d=36, depth_d=18):
    """Run the bed of the module docstring at coarse-graining factor ``factor`` through the velocity
    staircase ``levels`` (fractions of ``u_ref``, m/s; default Ergun's U_mf at e = 0.4) held for
    ``holds`` s, in a column ``width_d`` d wide and ``depth_d`` d deep. Returns a dict: u (m/s) and dp (Pa) per hold (dp the mean over the hold's second
    half), its standard error from 4 batches, the buoyant bed weight per area (Pa), the void fraction of
    the gas cells inside the settled bed (the two cell rows above the plate), parcels, parcel mass,
    DEM sub-steps, wall and CPU time (s) of the coupled run (the settling included)."""
    from coupling.cfd_dem_loop import CfdDem
    from coupling.closures.fluidisation import ergun_minimum_fluidisation
    from coupling.verification import _inlet_pressure
    from dem.coarse_graining import parcel_count, scaled_contact
    from dem.engine import Simulation
    from dem.insertion import insert_random
    from dem.params import DEMConfig, LinearSpringDashpot, Walls
    from dem.walls import box_planes

    s, d = float(factor), diameter
    dp_parcel = s * d
    width, depth, height, plate, layer = width_d * d, depth_d * d, 90 * d, 6 * d, 18 * d
    air = GasParams()
    u_ref = ergun_minimum_fluidisation(0.4, d, density, air.rho_g, air.mu_g) if u_ref is None else u_ref
    schedule, windows = _staircase(levels, holds)
    t_end = schedule[-1][0]
    gas = GasParams(inlet_velocity=u_ref, inlet_schedule=schedule, depth=depth, wall="slip", dt=1e-3, model=model)
    particles = int(round(0.6 * width * depth * layer / (math.pi / 6 * d ** 3)))
    n = parcel_count(particles, s)
    walls = Walls(planes=box_planes((-width / 2, 0.0, plate), (width / 2, depth, height), skip=("z1",)),
                  outlet_height=height, domain_min=(-width, -depth, -height), domain_max=(width, 2 * depth, 2 * height))
    radii = np.full(n, 0.5 * dp_parcel)
    x = insert_random(radii, (-width / 2, 0.0, plate), (width / 2, depth, plate + 2 * layer), walls=walls, seed=seed)
    contact = scaled_contact(LinearSpringDashpot(stiffness=1000.0 * d / 2e-3, restitution=0.9), s, d)
    mass = float(DEMConfig(radii=radii[:1], density=density, contact=contact, dt=1.0).masses()[0])
    substeps = max(1, math.ceil(gas.dt / (0.1 * contact.collision_time(mass / 2))))
    sim = Simulation(DEMConfig(radii=radii, density=density, contact=contact, dt=gas.dt / substeps, walls=walls), x)
    sim.external_force, sim.external_torque = np.zeros((n, 3)), np.zeros((n, 3))
    msh, ft = tagged_rectangle(width, height, int(round(width_d / 6)), 15)
    prm = CouplingParams(drag=drag, substeps=substeps, gas=gas,
                         void_fraction=VoidFractionParams(method="centres", clip_min=0.3),
                         forces=InterphaseFlags.for_model(model), coarse_graining=s)
    loop = CfdDem(msh, ft, prm, sim)
    steps = int(round(t_end / gas.dt))
    times, dp, count = np.empty(steps), np.empty(steps), np.empty(steps, dtype=int)
    eps_bed = math.nan
    t0, c0 = time.perf_counter(), time.process_time()
    for k in range(steps):
        loop.step()
        times[k], count[k] = loop.gas.time, sim.n
        dp[k] = _inlet_pressure(loop.gas) - gas.rho_g * gas.gravity * height
        if math.isnan(eps_bed) and times[k] >= SETTLE_TIME - 0.5 * gas.dt:
            eps_bed = _bed_void_fraction(loop, plate, 6 * d)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    means, errors = [], []
    for start, end in windows:
        sel = dp[(times > 0.5 * (start + end)) & (times <= end + 1e-9)]
        means.append(float(sel.mean()))
        errors.append(float(np.std([b.mean() for b in np.array_split(sel, 4)], ddof=1) / 2.0))
    weight = float(count[-1] * mass * (1.0 - air.rho_g / density) * GRAVITY / (width * depth))
    return {"u": np.asarray(levels) * u_ref, "dp": np.array(means), "dp_se": np.array(errors), "weight": weight,
            "eps_bed": eps_bed, "parcels": n, "particles": particles, "thrown_out": int(n - count[-1]),
            "substeps": substeps, "wall_s": wall, "cpu_s": cpu, "u_ref": u_ref}


def _bed_void_fraction(loop, plate, cell_height):
    """Mean void fraction of the gas cells whose centroid lies in the two cell rows above the plate
    (inside the settled bed, below its surface), as the gas sees it (centre counts, unclipped)."""
    from coupling.particle_locate import cell_vertices, locate
    from coupling.void_fraction import particle_volumes, raw_void_fraction
    pt = loop.particles
    cells, _ = locate(loop.geom, pt.x)
    raw = raw_void_fraction(cells, particle_volumes(pt.radius), loop.geom.area, loop.params.gas.depth)
    z = cell_vertices(loop.gas.mesh)[:, :, 1].mean(axis=1)
    rows = (z > plate) & (z < plate + 2 * cell_height)
    return float(np.sum(raw[rows] * loop.geom.area[rows]) / np.sum(loop.geom.area[rows]))


def coarse_graining_fluidisation(factors=(1.0, 2.0, 3.0), diameter=1e-3, density=2500.0, drag="drag-gidaspow",
                                 model="A", seed=1, width_d=36, depth_d=18):
    """Minimum fluidisation of the same bed of 1 mm glass with particles and with parcels of s = 2, 3
    (module docstring): per s, U_mf where the fixed-bed branch a U + b U^2 meets the plateau
    (coupling.closures.fluidisation.fluidisation_fit) and the plateau pressure drop; against s = 1
    (5 %), the plateau against the bed's buoyant weight per area (5 %), U_mf against Ergun (1952) at
    the void fraction of the settled bed's gas cells (5 %) and Wen & Yu (1966) (10 %, as the case
    coupling.minimum_fluidisation). The wall time of each run is stated (the cost reduction). Slow:
    the s = 1 bed of about 13,000 particles takes about ten minutes of one core."""
    from coupling.closures.fluidisation import (ergun_minimum_fluidisation, fluidisation_fit,
                                                wen_yu_minimum_fluidisation)
    air = GasParams()
    u_wen_yu = wen_yu_minimum_fluidisation(diameter, density, air.rho_g, air.mu_g)
    runs = {s: coarse_grained_bed(s, diameter, density, drag, model, seed=seed, width_d=width_d, depth_d=depth_d)
            for s in factors}
    fits = {s: fluidisation_fit(r["u"], r["dp"]) for s, r in runs.items()}
    base = factors[0]
    records = []
    for s, r in runs.items():
        fit = fits[s]
        u_ergun = ergun_minimum_fluidisation(r["eps_bed"], diameter, density, air.rho_g, air.mu_g)
        note = (f"s = {s:g}, column {width_d:g} d x {depth_d:g} d ({width_d / s:.0f} x {depth_d / s:.0f} parcels): "
                f"{r['parcels']} parcels of {s * diameter * 1e3:g} mm for {r['particles']} particles "
                f"({r['thrown_out']} thrown out), {r['substeps']} DEM steps per 1 ms gas step, wall "
                f"{r['wall_s']:.1f} s, CPU {r['cpu_s']:.1f} s; dp {', '.join(f'{p:.1f}+-{e:.1f}' for p, e in zip(r['dp'], r['dp_se']))} Pa at "
                f"U {', '.join(f'{u:.4f}' for u in r['u'])} m/s; fixed bed dp = {fit.a:.5g} U + {fit.b:.5g} U^2 on "
                f"{fit.split} points; bed void fraction {r['eps_bed']:.4f}; {drag}, model {model}")
        records.append(record(f"plateau dp / bed weight, s = {s:g}", fit.plateau / r["weight"], 1.0, "-",
                              note + f"; expected: the buoyant weight {r['weight']:.2f} Pa", tolerance=0.05))
        records.append(record(f"U_mf vs Ergun, s = {s:g}", fit.u_mf, u_ergun, "m/s",
                              note + f"; expected: Ergun (1952) at e = {r['eps_bed']:.4f}", tolerance=0.05))
        records.append(record(f"U_mf vs Wen-Yu, s = {s:g}", fit.u_mf, u_wen_yu, "m/s",
                              note + "; expected: Wen & Yu (1966)", tolerance=0.1))
        if s != base:
            ratio = runs[base]["cpu_s"] / r["cpu_s"]
            records.append(record(f"U_mf, s = {s:g} vs s = {base:g}", fit.u_mf, fits[base].u_mf, "m/s",
                                  note + f"; CPU time {ratio:.2f}x less than s = {base:g}; expected: s = {base:g}",
                                  tolerance=0.05))
            records.append(record(f"plateau dp, s = {s:g} vs s = {base:g}", fit.plateau, fits[base].plateau, "Pa",
                                  note + f"; expected: s = {base:g}", tolerance=0.05))
    return records


CASES = {"coarse_graining_fluidisation": coarse_graining_fluidisation}
SLOW = {"coarse_graining_fluidisation"}
