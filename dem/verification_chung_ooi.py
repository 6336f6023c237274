"""The benchmark impacts of Chung & Ooi (2011, Granular Matter 13:643) as DEM verification cases.

Every expected value is computed here from the published formula, never taken from the engine:
Hertz theory for the elastic normal impacts (Johnson 1985: t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5),
delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = 4/3 E* sqrt(R*) delta_max^(3/2)), the
harmonic oscillator for the linear law (t_c = pi sqrt(m*/K), delta_max = v sqrt(m*/K), F_max =
K delta_max), the damped oscillator for the restitution (e = exp(-pi zeta/sqrt(1 - zeta^2)),
zeta = gamma/(2 sqrt(m* K))), rigid-body impulse balance for the oblique impacts that slide
throughout (Maw, Barber & Fawcett 1976; Thornton's sliding branch: the tangential impulse is
mu (1 + e) m* v_n) and, for the impacts that stick, an independent fine-step integration of the
Hertz-Mindlin law as the engine documents it (dem/oblique_reference.py).

Material sets are those of Chung & Ooi's Tests 1-4: glass and limestone spheres of R = 10 mm at
10 m/s each (Test 1), aluminium and magnesium alloy spheres of R = 0.1 m at 0.2 m/s on a plane
(Test 2), aluminium oxide spheres of R = 2.5 mm at 3.9 m/s, mu = 0.092 (Tests 3-4). The plane is
1000 times stiffer than the sphere (as in YADE's implementation of the tests); the expected values
use that plane's modulus in E*. The engine has one particle material, so "different material" in
the two-sphere cases is a different density (Chung & Ooi's Tests 8-9 use one material).
"""
from __future__ import annotations

import math

import numpy as np

from dem.engine import Simulation
from dem.params import CoulombFriction, DEMConfig, GranularHooke, HertzMindlin, LinearSpringDashpot, Walls
from meshes.verification_record import record
from dem.walls import plane

MATERIALS = {  # E (Pa), nu, rho (kg/m3): Chung & Ooi (2011) Tables 1-4
    "glass": (4.8e10, 0.20, 2800.0),
    "limestone": (2.0e10, 0.25, 2500.0),
    "aluminium_alloy": (7.0e10, 0.30, 2699.0),
    "magnesium_alloy": (4.0e10, 0.35, 1800.0),
    "aluminium_oxide": (3.8e11, 0.23, 4000.0),
}
WALL_STIFFER = 1000.0
"""The plane's Young's modulus over the sphere's (a rigid plane, as YADE models the tests)."""


def sphere_mass(radius, density):
    return density * 4.0 / 3.0 * math.pi * radius ** 3


def hertz_modulus(e1, nu1, e2, nu2):
    """Hertz: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (Johnson 1985)."""
    return 1.0 / ((1.0 - nu1 ** 2) / e1 + (1.0 - nu2 ** 2) / e2)


def hertz_impact(m_star, r_star, e_star, v):
    """Elastic Hertz impact at approach speed v (Johnson 1985, Sec. 11.4; as Chung & Ooi 2011 use it):
    (contact duration 2.87 (m*^2/(R* E*^2 v))^(1/5), delta_max, F_max)."""
    t_c = 2.87 * (m_star ** 2 / (r_star * e_star ** 2 * v)) ** 0.2
    delta = (15.0 * m_star * v ** 2 / (16.0 * e_star * math.sqrt(r_star))) ** 0.4
    return t_c, delta, 4.0 / 3.0 * e_star * math.sqrt(r_star) * delta ** 1.5


def linear_impact(m_star, k, v):
    """Undamped linear spring: (pi sqrt(m*/K), v sqrt(m*/K), K v sqrt(m*/K))."""
    w = math.sqrt(k / m_star)
    return math.pi / w, v / w, k * v / w


def damped_restitution(gamma, m_star, k):
    """Linear spring-dashpot: e = exp(-pi zeta/sqrt(1 - zeta^2)), zeta = gamma/(2 sqrt(m* K))."""
    zeta = gamma / (2.0 * math.sqrt(m_star * k))
    return math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta ** 2))


# ----------------------------------------------------------------------------- the impacts
def _config(radii, density, contact, dt, friction=None, wall=False):
    planes = plane((0, 0, 0), (0, 0, 1))[None, :] if wall else np.zeros((0, 6))
    walls = Walls(planes=planes, domain_min=(-10, -10, -10), domain_max=(10, 10, 10))
    return DEMConfig(radii=np.asarray(radii, float), density=density, contact=contact, dt=dt, gravity=(0, 0, 0),
                     friction=friction, walls=walls, max_dt_fraction=0.5, skin=0.5 * float(min(radii)))


def impact(contact, radii, density, v_n, dt, wall=False, phase=0.5, v_t=0.0, spin=(0.0, 0.0), friction=None):
    """One impact along z: sphere 0 onto the plane z = 0 (wall) or onto sphere 1 above it (each
    moving at v_n/2 along z, sphere 0 at +v_t/2 and sphere 1 at -v_t/2 along x). The first step in
    overlap has overlap phase v_n dt. spin: initial angular velocities about y (rad/s).
    Returns dict: sim, duration (steps in overlap times dt), delta_max, force_max (sampled at the
    steps), v_n_after (separation speed), and the final velocities."""
    r = np.asarray(radii, float)
    gap = (3.0 - phase) * v_n * dt
    if wall:
        x = np.array([[0.0, 0.0, r[0] + gap]])
        v = np.array([[v_t, 0.0, -v_n]])
        w = np.array([[0.0, spin[0], 0.0]])
    else:
        x = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, r[0] + r[1] + gap]])
        v = np.array([[0.5 * v_t, 0.0, 0.5 * v_n], [-0.5 * v_t, 0.0, -0.5 * v_n]])
        w = np.array([[0.0, spin[0], 0.0], [0.0, spin[1], 0.0]])
    sim = Simulation(_config(r, density, contact, dt, friction, wall), x, v, w)
    steps, delta_max, force_max = 0, 0.0, 0.0
    for _ in range(100000):
        sim.run(1)
        delta = r[0] - sim.x[0, 2] if wall else r[0] + r[1] - (sim.x[1, 2] - sim.x[0, 2])
        if delta > 0.0:
            steps += 1
            delta_max = max(delta_max, delta)
            force_max = max(force_max, abs(sim.f[0, 2]))
        elif steps:
            break
    v_after = sim.v[0, 2] if wall else sim.v[1, 2] - sim.v[0, 2]
    return {"sim": sim, "duration": steps * dt, "delta_max": delta_max, "force_max": force_max,
            "v_n_after": float(v_after)}


def _hertz_law(material, restitution=1.0):
    e, nu, _ = MATERIALS[material]
    return HertzMindlin(youngs_modulus=e, poisson=nu, restitution=restitution,
                        youngs_modulus_wall=WALL_STIFFER * e, poisson_wall=nu)


def _pair(radii, density, wall):
    """(m*, R*) of the impact: the sphere alone against the wall, else the two spheres."""
    dens = np.broadcast_to(np.asarray(density, float), (len(radii),))
    m = [sphere_mass(r, d) for r, d in zip(radii, dens)]
    if wall:
        return m[0], radii[0]
    return m[0] * m[1] / (m[0] + m[1]), radii[0] * radii[1] / (radii[0] + radii[1])


def _elastic_records(tag, got, expected, tolerance):
    names = (("contact_duration", "s"), ("max_overlap", "m"), ("max_normal_force", "N"))
    return [record(f"{tag}: {name}", got[key], want, unit, tolerance=tolerance)
            for (name, unit), key, want in zip(names, ("duration", "delta_max", "force_max"), expected)]


def elastic_normal(law="hertz", material="glass", radius=0.010, radius_2=None, density_2=None, speed=20.0,
                   stiffness=1e7, wall=False, steps_per_contact=200):
    """Chung & Ooi Tests 1-2 (and 8-9 with radius_2, density_2): elastic normal impact of two spheres
    (relative speed ``speed``) or of a sphere on a plane (wall=True): contact duration, largest
    overlap and largest normal force against Hertz theory (law 'hertz') or the harmonic oscillator
    (law 'linear', stiffness K); 1 %, the duration to one step (2 % tolerance at 100 steps)."""
    e_mod, nu, rho = MATERIALS[material]
    radii = [radius] if wall else [radius, radius if radius_2 is None else radius_2]
    density = rho if (wall or density_2 is None) else np.array([rho, density_2])
    m_star, r_star = _pair(radii, density, wall)
    if law == "hertz":
        contact = _hertz_law(material)
        e_star = hertz_modulus(e_mod, nu, WALL_STIFFER * e_mod if wall else e_mod, nu)
        expected = hertz_impact(m_star, r_star, e_star, speed)
    elif law == "linear":
        contact = LinearSpringDashpot(stiffness=stiffness, restitution=1.0)
        expected = linear_impact(m_star, stiffness, speed)
    else:
        raise ValueError(f"law must be 'hertz' or 'linear' (got {law!r})")
    dt = expected[0] / steps_per_contact
    got = impact(contact, radii, density, speed, dt, wall=wall)
    tag = f"{law} {material} {'sphere-plane' if wall else 'sphere-sphere'}"
    recs = _elastic_records(tag, got, expected, 0.01)
    recs[0]["tolerance"] = max(0.01, 2.0 / steps_per_contact)
    recs.append(record(f"{tag}: restitution (elastic)", got["v_n_after"] / speed, 1.0, "-", tolerance=0.01))
    return recs


def _restitution_law(law, restitution, material, m_star, stiffness, speed, calibration=None):
    """The contact law of the damped impact and the restitution it promises, the latter computed from
    the law's constants (Hooke: the damped oscillator of its gamma_n; the others: the given e).
    Hertz is calibrated at the impact's own speed; calibration: the law's damping_calibration (None:
    its default)."""
    e_mod, nu, _ = MATERIALS[material]
    how = {} if calibration is None else {"damping_calibration": calibration}
    if law == "hertz":
        return HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=restitution, impact_speed=speed,
                            **how), restitution
    if law == "linear":
        return LinearSpringDashpot(stiffness=stiffness, restitution=restitution, **how), restitution
    if law == "hooke":
        ln = math.log(restitution)
        gamma = -2.0 * ln * math.sqrt(m_star * stiffness) / math.sqrt(math.pi ** 2 + ln ** 2)
        law_ = GranularHooke(k_n=stiffness, k_t=2.0 / 7.0 * stiffness, gamma_n=gamma, gamma_t=0.0, **how)
        return law_, damped_restitution(gamma, m_star, stiffness)
    raise ValueError(f"law must be 'linear', 'hooke' or 'hertz' (got {law!r})")


def _phase_restitutions(contact, radius, rho, speed, dt, phases):
    """Restitution of the equal-sphere impact at each of ``phases`` entry phases (k + 1/2)/phases."""
    return [impact(contact, [radius, radius], rho, speed, dt, phase=(k + 0.5) / phases)["v_n_after"] / speed
            for k in range(phases)]


def damped_normal(law="linear", restitution=0.9, material="aluminium_oxide", radius=0.0025, speed=3.9,
                  stiffness=1e7, steps_per_contact=9, phases=64, calibration=None):
    """Chung & Ooi Test 3: normal impact of two equal spheres with damping; the restitution, averaged
    over ``phases`` entry phases (the first overlap at (k + 1/2)/phases of a step's travel), against the
    target e (1 %); the smallest and largest single impact are reported beside it with the same 1 %.
    steps_per_contact: of the undamped contact (9 and 20 in the shipped scenes). calibration: the law's
    damping_calibration (None: its default; Hertz calibrated at ``speed``)."""
    _, _, rho = MATERIALS[material]
    m_star, r_star = _pair([radius, radius], rho, False)
    contact, target = _restitution_law(law, restitution, material, m_star, stiffness, speed, calibration)
    if law == "hertz":
        e_star = hertz_modulus(contact.youngs_modulus, contact.poisson, contact.youngs_modulus, contact.poisson)
        t_c = hertz_impact(m_star, r_star, e_star, speed)[0]
    else:
        t_c = linear_impact(m_star, stiffness, speed)[0]
    e = _phase_restitutions(contact, radius, rho, speed, t_c / steps_per_contact, phases)
    tag = f"{law}{f' ({calibration})' if calibration else ''} e={restitution:g} at {steps_per_contact:g} steps/contact"
    return [record(f"{tag}: mean restitution", np.mean(e), target, "-", tolerance=0.01),
            record(f"{tag}: smallest single", min(e), target, "-", tolerance=0.01),
            record(f"{tag}: largest single", max(e), target, "-", tolerance=0.01)]


def hertz_speed_range(restitutions=(0.3, 0.5, 0.7, 0.9, 0.95), material="aluminium_oxide", radius=0.0025, speed=3.9,
                      steps_per_contact=18, factors=(0.1, 0.316, 1.0, 3.16, 10.0), phases=64):
    """Test 3 for Hertz away from the calibration speed: the time step is t_c(speed)/steps_per_contact
    and the damping calibrated at ``speed`` (discrete) or on the continuous collision (exact); the
    impacts come at factor x speed, where the steps per contact are steps_per_contact factor^(-1/5).
    Mean restitution over entry phases against e (1 %)."""
    _, _, rho = MATERIALS[material]
    m_star, r_star = _pair([radius, radius], rho, False)
    e_mod, nu, _ = MATERIALS[material]
    dt = hertz_impact(m_star, r_star, hertz_modulus(e_mod, nu, e_mod, nu), speed)[0] / steps_per_contact
    recs = []
    for e in restitutions:
        for calibration in ("discrete", "exact"):
            law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=e, impact_speed=speed,
                               damping_calibration=calibration)
            for f in factors:
                got = np.mean(_phase_restitutions(law, radius, rho, f * speed, dt, phases))
                tag = (f"hertz ({calibration}) e={e:g} at {f * speed:.3g} m/s ({steps_per_contact * f ** -0.2:.3g} "
                       f"steps/contact; dt of {steps_per_contact:g} at {speed:g} m/s)")
                recs.append(record(f"{tag}: mean restitution", got, e, "-", tolerance=0.01))
    return recs


# ----------------------------------------------------------------------------- oblique impacts
def mindlin_modulus(e1, nu1, e2, nu2):
    """Mindlin: 1/G* = 2(2 - nu1)(1 + nu1)/E1 + 2(2 - nu2)(1 + nu2)/E2 (Di Renzo & Di Maio 2004)."""
    return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / e1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / e2)


def normalised_incidence(nu, mu, v_t, v_n):
    """Maw, Barber & Fawcett (1976): psi_1 = 2(1 - nu)/(2 - nu) v_t/(mu v_n); the contact slides from
    its start when psi_1 > 1 and throughout (a sphere on a plane) when psi_1 >= 4 chi - 1,
    chi = (1 - nu)/(2 - nu) (1 + m r^2/I) = 3.5 (1 - nu)/(2 - nu)."""
    return 2.0 * (1.0 - nu) / (2.0 - nu) * v_t / (mu * v_n)


def sliding_rebound(m, r, mu, e, v_n, v_t, w0=0.0):
    """Impulse balance of a sphere-plane impact that slides throughout (Maw et al. 1976, Thornton's
    sliding branch): tangential impulse mu (1 + e) m v_n against the initial slip v_t - r w0 of the
    contact point; solid sphere I = 2/5 m r^2. Returns (v_x after, w_y after, slip after)."""
    j = math.copysign(mu * (1.0 + e) * m * v_n, v_t - r * w0)
    vx = v_t - j / m
    wy = w0 + j * r / (0.4 * m * r * r)
    return vx, wy, vx - r * wy


def _oblique_records(tag, vx, wy, vz, want_vx, want_wy, v_t, r, tolerance=0.01):
    theta = math.degrees(math.atan2(vx - r * wy, vz))
    if v_t == 0.0:   # a spinning sphere dropped normally: the tangential velocity itself
        return [record(f"{tag}: tangential velocity", vx, want_vx, "m/s", tolerance=tolerance),
                record(f"{tag}: angular velocity", wy, want_wy, "rad/s", tolerance=tolerance),
                record(f"{tag}: rebound angle", theta, math.degrees(math.atan2(want_vx - r * want_wy, vz)), "deg",
                       tolerance=tolerance)]
    return [record(f"{tag}: tangential restitution", vx / v_t, want_vx / v_t, "-", tolerance=tolerance),
            record(f"{tag}: angular velocity", wy, want_wy, "rad/s", tolerance=tolerance),
            record(f"{tag}: rebound angle", theta, math.degrees(math.atan2(want_vx - r * want_wy, vz)), "deg",
                   tolerance=tolerance)]


def oblique_wall(angle=45.0, material="aluminium_oxide", radius=0.0025, speed=3.9, mu=0.092, restitution=1.0,
                 steps_per_contact=20, spin=0.0):
    """Chung & Ooi Test 4: oblique impact of a sphere on a plane at incident angle ``angle`` (deg from the
    normal, resultant speed ``speed``; Test 6 with ``spin`` rad/s about y), Hertz-Mindlin with the
    Coulomb history spring: tangential
    restitution v_x2/v_x1, angular velocity and contact-patch rebound angle; 1 %. Expected: the
    fine-step integration of the same law (dem/oblique_reference.py; where the impact sticks the
    Mindlin stiffness decides) and, where psi_1 >= 4 chi - 1, the sliding impulse balance (Maw et
    al. 1976)."""
    e_mod, nu, rho = MATERIALS[material]
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=restitution,
                       youngs_modulus_wall=WALL_STIFFER * e_mod, poisson_wall=nu)
    v_n, v_t = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    m = sphere_mass(radius, rho)
    e_star = hertz_modulus(e_mod, nu, WALL_STIFFER * e_mod, nu)
    dt = hertz_impact(m, radius, e_star, v_n)[0] / steps_per_contact
    got = impact(law, [radius], rho, v_n, dt, wall=True, v_t=v_t, spin=(spin, 0.0), friction=CoulombFriction(mu))
    sim = got["sim"]
    psi = normalised_incidence(nu, mu, abs(v_t - radius * spin), v_n)
    chi = 3.5 * (1.0 - nu) / (2.0 - nu)
    tag = f"{material} {angle:g} deg{f' spin {spin:g}' if spin else ''} (psi_1 {psi:.3g}) {steps_per_contact:g} steps"
    from dem.contact_laws.hertz_mindlin import exact_damping_coefficient
    from dem.oblique_reference import oblique_wall_impact
    g_star = mindlin_modulus(e_mod, nu, WALL_STIFFER * e_mod, nu)
    c = exact_damping_coefficient(restitution)
    ref_vx, ref_wy, _ = oblique_wall_impact(m, radius, e_star, g_star, mu, v_n, v_t, dt, c, w0=spin)
    recs = _oblique_records(tag + " vs fine step", sim.v[0, 0], sim.w[0, 1], sim.v[0, 2], ref_vx, ref_wy, v_t,
                            radius)
    if psi >= 4.0 * chi - 1.0:
        want_vx, want_wy, _ = sliding_rebound(m, radius, mu, restitution, v_n, v_t, spin)
        recs += _oblique_records(tag + " vs sliding", sim.v[0, 0], sim.w[0, 1], sim.v[0, 2], want_vx, want_wy,
                                 v_t, radius)
    return recs


def oblique_wall_angles(angles=(5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 80.0), material="aluminium_oxide",
                        radius=0.0025, speed=3.9, mu=0.092, restitution=1.0, steps_per_contact=20):
    """Chung & Ooi Test 4 over incident angles (oblique_wall at each)."""
    kw = dict(material=material, radius=radius, speed=speed, mu=mu, restitution=restitution,
              steps_per_contact=steps_per_contact)
    return [rec for a in angles for rec in oblique_wall(angle=a, **kw)]


def spinning_wall(spins=(20.0, 100.0, 500.0, 2000.0), speed=0.2, radius=0.0025, material="aluminium_oxide",
                  mu=0.092, restitution=1.0, steps_per_contact=20):
    """Chung & Ooi Test 6: a sphere spinning at each of ``spins`` rad/s about y hits the plane normally
    at ``speed``; oblique_wall(angle=0, spin=...) at each (r w0 / v_n from 0.25 to 25)."""
    kw = dict(material=material, mu=mu, restitution=restitution, steps_per_contact=steps_per_contact)
    return [rec for w in spins for rec in oblique_wall(angle=0.0, speed=speed, radius=radius, spin=w, **kw)]


def pair_sliding_rebound(m, r, mu, e, v_n, v_t, normal):
    """Impulse balance of a two-sphere impact that slides throughout, about the line of centres
    ``normal`` (n_x, n_z) at the largest overlap (it turns as the spheres slide past each other):
    relative velocity u = (v_t, v_n) split into u_n = u . n and u_t = u . t, t = (n_z, -n_x);
    normal impulse (1 + e) m* u_n, tangential mu (1 + e) m* u_n against u_t (Maw et al. 1976), on
    sphere 0 and reversed on sphere 1; spins w_i = r_i J_t / (2/5 m_i r_i^2).
    Returns (v0x, v1x, w0y, w1y)."""
    m_star = m[0] * m[1] / (m[0] + m[1])
    nx, nz = normal
    tx, tz = nz, -nx
    u_n, u_t = v_t * nx + v_n * nz, v_t * tx + v_n * tz
    j_n = -(1.0 + e) * m_star * u_n
    j_t = -math.copysign(mu * (1.0 + e) * m_star * u_n, u_t)
    jx = j_n * nx + j_t * tx
    return (0.5 * v_t + jx / m[0], -0.5 * v_t - jx / m[1], r[0] * j_t / (0.4 * m[0] * r[0] ** 2),
            r[1] * j_t / (0.4 * m[1] * r[1] ** 2))


def oblique_spheres(angle=45.0, radius_2=0.0025, density_2=4000.0, material="aluminium_oxide", radius=0.0025,
                    speed=3.9, mu=0.092, restitution=1.0, steps_per_contact=20):
    """Chung & Ooi Tests 7-9: oblique impact of two spheres (the second of other size and density):
    relative approach speed ``speed`` at ``angle`` from the line of centres, Hertz-Mindlin with the
    Coulomb spring. Velocities and spins after the impact (1 %) against the fine-step integration
    of the law for the pair (dem/oblique_reference.py) and, where psi_1 >= 4 chi - 1, against the
    sliding impulse balance about the line of centres at the largest overlap (Maw et al. 1976)."""
    from dem.contact_laws.hertz_mindlin import exact_damping_coefficient
    from dem.oblique_reference import oblique_pair_impact
    e_mod, nu, rho = MATERIALS[material]
    law = HertzMindlin(youngs_modulus=e_mod, poisson=nu, restitution=restitution)
    radii, dens = [radius, radius_2], np.array([rho, density_2])
    m = [sphere_mass(radius, rho), sphere_mass(radius_2, density_2)]
    m_star, r_star = _pair(radii, dens, False)
    v_n, v_t = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    e_star, g_star = hertz_modulus(e_mod, nu, e_mod, nu), mindlin_modulus(e_mod, nu, e_mod, nu)
    dt = hertz_impact(m_star, r_star, e_star, v_n)[0] / steps_per_contact
    sim = impact(law, radii, dens, v_n, dt, v_t=v_t, friction=CoulombFriction(mu))["sim"]
    *ref, normal = oblique_pair_impact(m, radii, e_star, g_star, mu, v_n, v_t, dt,
                                       exact_damping_coefficient(restitution))
    got = (sim.v[0, 0], sim.v[1, 0], sim.w[0, 1], sim.w[1, 1])
    psi = normalised_incidence(nu, mu, v_t, v_n)
    tag = f"spheres {radius * 1e3:g}/{radius_2 * 1e3:g} mm {angle:g} deg (psi_1 {psi:.3g}) {steps_per_contact:g} steps"
    names = (("v_x sphere 1", "m/s"), ("v_x sphere 2", "m/s"), ("w_y sphere 1", "rad/s"), ("w_y sphere 2", "rad/s"))
    recs = [record(f"{tag} vs fine step: {n}", g, w, u, tolerance=0.01) for (n, u), g, w in zip(names, got, ref)]
    if psi >= 4.0 * 3.5 * (1.0 - nu) / (2.0 - nu) - 1.0:
        want = pair_sliding_rebound(m, radii, mu, restitution, v_n, v_t, normal)
        recs += [record(f"{tag} vs sliding: {n}", g, w, u, tolerance=0.01) for (n, u), g, w in zip(names, got, want)]
    return recs


def linear_oblique_wall(stiffness=1e10, radius=0.010, density=2800.0, v_n=1.0, v_t=0.5, mu=10.0,
                        tangential_stiffness_ratio=2.0 / 7.0, steps_per_contact=20):
    """Oblique impact of a sphere on a plane with the linear law and the Coulomb spring, e = 1:
    v_x2 / v_t and w_2 r / v_t, 1 % (of v_t where the expected value is 0).
    Sticking (k_t/K = 2/7 or 8/7, mu above the largest F_t/F_n = (k_t/K)(v_t/v_n) or its cosine-
    weighted peak): the contact point's tangential velocity swings at sqrt(k_t/m_t), m_t = 2/7 m,
    for pi sqrt(m/K) and leaves at v_t cos(pi sqrt(7/2 k_t/K)), the spring back at zero when F_n is
    (Di Maio & Di Renzo 2004). Sliding throughout ((k_t/K) v_t/v_n > mu and v_t > 7 mu v_n): the
    impulse mu (1 + e) m v_n. Otherwise the records are reported without a tolerance."""
    m = sphere_mass(radius, density)
    law = LinearSpringDashpot(stiffness, 1.0, tangential_stiffness_ratio=tangential_stiffness_ratio)
    dt = math.pi * math.sqrt(m / stiffness) / steps_per_contact
    sim = impact(law, [radius], density, v_n, dt, wall=True, v_t=v_t, friction=CoulombFriction(mu))["sim"]
    ratio = tangential_stiffness_ratio * v_t / v_n       # F_t/F_n while sticking, at its largest
    harmonic = any(abs(tangential_stiffness_ratio - q * q * 2.0 / 7.0) < 1e-12 for q in (1, 2))
    if harmonic and mu >= ratio:
        kind, j = "sticking", 2.0 / 7.0 * m * (v_t - v_t * math.cos(math.pi * math.sqrt(3.5 * tangential_stiffness_ratio)))
    elif ratio > mu and v_t > 7.0 * mu * v_n:
        kind, j = "sliding", 2.0 * mu * m * v_n
    else:
        kind, j = "partial slip (no closed form)", float("nan")
    tol = None if kind.startswith("partial") else 0.01
    tag = f"linear k_t/K {tangential_stiffness_ratio:.4g} mu {mu:g} {steps_per_contact:g} steps {kind}"
    return [record(f"{tag}: v_x / v_t", sim.v[0, 0] / v_t, 1.0 - j / (m * v_t), "-", tolerance=tol),
            record(f"{tag}: w_y r / v_t", sim.w[0, 1] * radius / v_t, j * radius ** 2 / (0.4 * m * radius ** 2) / v_t,
                   "-", tolerance=tol)]


def benchmark_set(restitutions=(0.3, 0.5, 0.7, 0.9, 0.95), steps=(9, 20)):
    """Chung & Ooi (2011) Tests 1-4 and two differently sized spheres of different density, for the
    laws that apply: elastic normal impacts (Hertz: glass, limestone, aluminium and magnesium alloy;
    linear), damped normal impacts at ``steps`` steps per contact (linear, Hooke; Hertz at twice
    as many, below its Rayleigh-time bound), Hertz's at speeds 10 times below and above the one its
    damping is calibrated at (hertz_speed_range), oblique and spinning impacts on a plane and oblique
    impacts of two spheres (equal; 5 mm of density 2700 on 2.5 mm of 4000) at 20 and 100 steps."""
    recs = []
    for material in ("glass", "limestone"):
        recs += elastic_normal(material=material)
    for material in ("aluminium_alloy", "magnesium_alloy"):
        recs += elastic_normal(material=material, radius=0.10, speed=0.2, wall=True)
    recs += elastic_normal(law="linear") + elastic_normal(law="linear", wall=True)
    for n in (9, 20):
        recs += linear_oblique_wall(steps_per_contact=n)
        recs += linear_oblique_wall(tangential_stiffness_ratio=8.0 / 7.0, steps_per_contact=n)
        recs += linear_oblique_wall(mu=0.05, steps_per_contact=n)
    recs += elastic_normal(radius_2=0.005, density_2=5600.0)
    for law in ("linear", "hooke", "hertz"):
        for e in restitutions:
            for n in steps:
                recs += damped_normal(law=law, restitution=e, steps_per_contact=2 * n if law == "hertz" else n)
    recs += hertz_speed_range()
    for n in (20, 100):
        recs += oblique_wall_angles(steps_per_contact=n) + spinning_wall(steps_per_contact=n)
        for angle in (10.0, 45.0):
            recs += oblique_spheres(angle=angle, steps_per_contact=n)
            recs += oblique_spheres(angle=angle, radius_2=0.005, density_2=2700.0, steps_per_contact=n)
    return recs
