"""Verification cases of the DEM engine against analytic results.

Each function takes keyword overrides (diameter m, density kg/m3, stiffness N/m, restitution,
youngs_modulus Pa, poisson, speed m/s, mu, steps_per_contact, ...) and returns a list of records
{name, measured, expected, rel_error, unit, note}. ``CASES`` maps case names to functions; the
lead wires it into ``spoutbed verify`` (``--set key=value`` becomes a keyword override). The slow
packing fraction of the settled zhao2008-slot bed, a reference case's bed rather than the engine's,
is in studies/runs/verify_dem.py (``dem.packing_fraction`` all the same).
"""
from __future__ import annotations

import math

import numpy as np

from dem.contact_laws import law_module
from dem.contact_laws.hertz_mindlin import hertz_contact_time
from dem.engine import Simulation
from dem import verification_chung_ooi as chung_ooi
from dem.params import (CoulombFriction, DEMConfig, HertzMindlin, LinearSpringDashpot, Walls)
from meshes.verification_record import record
from dem.walls import plane


def _law(law: str, stiffness, restitution, youngs_modulus, poisson, speed):
    if law == "linear":
        return LinearSpringDashpot(stiffness=stiffness, restitution=restitution)
    if law == "hertz":
        return HertzMindlin(youngs_modulus=youngs_modulus, poisson=poisson, restitution=restitution,
                            impact_speed=speed)
    raise ValueError(f"law must be 'linear' or 'hertz' (got {law!r})")


def _contact_time_estimate(law, m_star, r_star, speed):
    return law_module(law).contact_time(law, m_star, r_star, speed)


def binary_collision(law="linear", diameter=2e-3, density=2380.0, stiffness=1000.0, restitution=0.9,
                     youngs_modulus=2e8, poisson=0.3, speed=1.0, steps_per_contact=400, friction=None):
    """Head-on collision of two equal spheres, each approaching at speed/2, no gravity.
    Returns (restitution measured, contact duration measured (s), m*, R*, kinetic energy before, after)."""
    r = 0.5 * diameter
    contact = _law(law, stiffness, restitution, youngs_modulus, poisson, speed)
    m = density * 4.0 / 3.0 * math.pi * r ** 3
    m_star, r_star = m / 2.0, r / 2.0
    tc = _contact_time_estimate(contact, m_star, r_star, speed)
    dt = tc / steps_per_contact
    fr = CoulombFriction(friction) if friction else None
    walls = Walls(domain_min=(-1, -1, -1), domain_max=(1, 1, 1))
    cfg = DEMConfig(radii=np.full(2, r), density=density, contact=contact, dt=dt, gravity=(0, 0, 0),
                    friction=fr, walls=walls, max_dt_fraction=0.5)
    gap = 3.0 * speed * dt
    x = np.array([[0.0, 0.0, 0.0], [2 * r + gap, 0.0, 0.0]])
    v = np.array([[0.5 * speed, 0, 0], [-0.5 * speed, 0, 0]])
    sim = Simulation(cfg, x, v)
    ke0 = sim.kinetic_energy()
    first = last = None
    for _ in range(20 * steps_per_contact):
        sim.run(1)
        d = sim.x[1, 0] - sim.x[0, 0]
        if d < 2 * r:
            first = sim.time if first is None else first
            last = sim.time
        elif first is not None:
            break
    e = (sim.v[1, 0] - sim.v[0, 0]) / speed
    # contact interval from the first to the last step in overlap, corrected by one step
    duration = (last - first) + dt
    return e, duration, m_star, r_star, ke0, sim.kinetic_energy()


def restitution_linear(diameter=2e-3, density=2380.0, stiffness=1000.0, restitution=0.9, speed=1.0,
                       steps_per_contact=400):
    """Seed 001 Eqs. 11-16: binary restitution equals eta (exact for the spring-dashpot); 1 %."""
    e, *_ = binary_collision("linear", diameter, density, stiffness, restitution, speed=speed,
                             steps_per_contact=steps_per_contact)
    return [record("restitution_linear", e, restitution, "-",
                   "head-on binary collision, linear spring-dashpot; analytic: e = eta", tolerance=0.01)]


def restitution_hertz(diameter=2e-3, density=2380.0, restitution=0.9, youngs_modulus=2e8, poisson=0.3,
                      speed=1.0, steps_per_contact=400):
    """Seed 002 Hertz + Tsuji damping calibrated to e: measured restitution vs the specified e; 1 %."""
    e, *_ = binary_collision("hertz", diameter, density, restitution=restitution,
                             youngs_modulus=youngs_modulus, poisson=poisson, speed=speed,
                             steps_per_contact=steps_per_contact)
    return [record("restitution_hertz", e, restitution, "-",
                   "head-on binary collision, Hertz with calibrated Tsuji damping", tolerance=0.01)]


def hertz_contact_duration(diameter=2e-3, density=2380.0, youngs_modulus=2e8, poisson=0.3, speed=1.0,
                           steps_per_contact=400):
    """Elastic Hertz collision lasts 2.87 (m*^2/(R* E*^2 v))^(1/5) (Johnson 1985); 2 %."""
    e, dur, m_star, r_star, *_ = binary_collision("hertz", diameter, density, restitution=1.0,
                                                  youngs_modulus=youngs_modulus, poisson=poisson, speed=speed,
                                                  steps_per_contact=steps_per_contact)
    e_star, _ = _law("hertz", 0, 1.0, youngs_modulus, poisson, speed).effective_moduli()
    return [record("hertz_contact_duration", dur, hertz_contact_time(m_star, r_star, e_star, speed), "s",
                   "undamped Hertz collision; analytic duration", tolerance=0.02)]


def energy_conservation(law="linear", diameter=2e-3, density=2380.0, stiffness=1000.0, youngs_modulus=2e8,
                        poisson=0.3, speed=1.0, steps_per_contact=100):
    """e = 1 and no friction: kinetic energy after a collision equals that before (to 1e-4)."""
    *_, ke0, ke1 = binary_collision(law, diameter, density, stiffness, 1.0, youngs_modulus, poisson, speed,
                                    steps_per_contact)
    return [record(f"energy_conservation_{law}", ke1 / ke0, 1.0, "-",
                   "elastic frictionless collision: KE_after/KE_before (velocity Verlet)", tolerance=1e-4)]


def rolling_five_sevenths(diameter=2e-3, density=2380.0, stiffness=1000.0, restitution=0.9, mu=0.3,
                          speed=1.0, steps_per_contact=50, law="linear", youngs_modulus=2e8, poisson=0.3):
    """A sphere launched sliding (v0, no spin) on a plane with Coulomb friction ends rolling at
    5/7 v0 (angular momentum about the contact point is conserved; Goldstein). Gravity -z."""
    r = 0.5 * diameter
    contact = _law(law, stiffness, restitution, youngs_modulus, poisson, speed)
    m = density * 4.0 / 3.0 * math.pi * r ** 3
    law = law_module(contact)
    tc = law.contact_time(contact, m, r, 0.1, wall=True)
    delta0 = law.static_overlap(contact, m * 9.81, r, wall=True)
    dt = tc / steps_per_contact
    walls = Walls(planes=plane((0, 0, 0), (0, 0, 1))[None, :], domain_min=(-10, -1, -1), domain_max=(10, 1, 1))
    cfg = DEMConfig(radii=np.array([r]), density=density, contact=contact, dt=dt, friction=CoulombFriction(mu),
                    walls=walls, max_dt_fraction=0.5)
    sim = Simulation(cfg, np.array([[0.0, 0.0, r - delta0]]), np.array([[speed, 0.0, 0.0]]))
    t_slide = 2.0 * speed / (7.0 * mu * 9.81)
    n = int(1.5 * t_slide / dt) + 10
    tail = []
    sim.run(int(1.2 * t_slide / dt))
    for _ in range(n - int(1.2 * t_slide / dt)):
        sim.run(1)
        tail.append(sim.v[0, 0])
    v_end = float(np.mean(tail))
    return [record("rolling_five_sevenths", v_end / speed, 5.0 / 7.0, "-",
                   f"sliding sphere ends rolling: v_end/v0 (mu = {mu}, sliding time {t_slide:.3g} s)",
                   tolerance=0.01)]


CASES = {
    "chung_ooi": chung_ooi.benchmark_set,
    "chung_ooi_elastic_normal": chung_ooi.elastic_normal,
    "chung_ooi_damped_normal": chung_ooi.damped_normal,
    "chung_ooi_hertz_speed_range": chung_ooi.hertz_speed_range,
    "chung_ooi_oblique_wall": chung_ooi.oblique_wall_angles,
    "chung_ooi_spinning_wall": chung_ooi.spinning_wall,
    "chung_ooi_oblique_spheres": chung_ooi.oblique_spheres,
    "chung_ooi_linear_oblique_wall": chung_ooi.linear_oblique_wall,
    "restitution_linear": restitution_linear,
    "restitution_hertz": restitution_hertz,
    "hertz_contact_duration": hertz_contact_duration,
    "rolling_five_sevenths": rolling_five_sevenths,
    "energy_conservation": energy_conservation,
}
SLOW = set()   # none here: the slow dem.packing_fraction (minutes of settling) is in studies/runs/verify_dem.py
