"""Verification cases of the CFD-DEM's optional interphase effects and of the drag laws beyond Ergun
(issue 17): each run through the coupling loop and compared with the published formula, typed here
from the paper (never the code's own function).

- ``saffman_lift``: spheres held in a linear shear flow of the gas solver (the field prescribed on
  the gas's own P2 velocity, which holds it exactly), against Saffman (1965); the Mei (1992)
  finite-Re correction, which the code does not apply, reported beside it.
- ``magnus_lift``: spinning spheres in a uniform stream and in a shear flow, against Rubinow &
  Keller (1961) with the spin relative to the fluid's rotation.
- ``rotational_drag``: the torque of the Dennis, Singh & Ingham (1980) law at several spin Reynolds
  numbers, and the spin decay of a sphere in still gas against that law's closed-form solution.
- ``di_felice_packed_bed``, ``beetstra_packed_bed``, ``koch_hill_packed_bed``: the pressure
  gradient through a fixed bed (coupling.verification.packed_bed) at several void fractions and
  Reynolds numbers, against Di Felice (1994), Beetstra, van der Hoef & Kuipers (2007) and Hill,
  Koch & Ladd (2001) in the form of Benyahia, Syamlal & O'Brien (2006).

Same contract as coupling/verification.py (``CASES``, ``SLOW``; records of
meshes.verification_record); studies/runs/verify.py adds these to the ``coupling`` suite.
"""
from __future__ import annotations

import math

import numpy as np

from coupling.cfd_dem_loop import CfdDem
from coupling.params import CouplingParams, GasParams, InterphaseFlags, VoidFractionParams
from coupling.prescribed_particles import ExplicitParticles
from coupling.verification import _inlet_pressure, packed_bed
from meshes.rectangle import tagged_rectangle
from meshes.verification_record import record

AIR = GasParams()
"""rho_g 1.225 kg/m3, mu_g 1.7894e-5 Pa s."""


# ----------------------------------------------------------------------------- published formulas
def saffman_lift(radius, mu, rho, lag, shear):
    """Saffman (1965, with the 1968 corrigendum): a sphere of radius a lagging a linear shear flow of
    rate kappa by V along the streamlines is lifted across them by F = 6.46 mu a^2 V sqrt(|kappa|/nu),
    towards the faster fluid when it lags. Signed, along the velocity gradient:
    F = 6.46 mu a^2 V kappa / sqrt(|kappa| nu), nu = mu/rho."""
    nu = mu / rho
    return 6.46 * mu * radius ** 2 * lag * shear / math.sqrt(abs(shear) * nu)


def mei_factor(re_p, re_g):
    """Mei (1992): F/F_Saffman = (1 - 0.3314 b^1/2) exp(-Re_p/10) + 0.3314 b^1/2 for Re_p <= 40,
    0.0524 (b Re_p)^1/2 above; b = Re_G/(2 Re_p), Re_p = |V| d/nu, Re_G = |kappa| d^2/nu."""
    b = 0.5 * re_g / re_p
    if re_p <= 40.0:
        return (1.0 - 0.3314 * math.sqrt(b)) * math.exp(-re_p / 10.0) + 0.3314 * math.sqrt(b)
    return 0.0524 * math.sqrt(b * re_p)


def rubinow_keller_lift(radius, rho, spin, velocity):
    """Rubinow & Keller (1961): F = pi a^3 rho Omega x V on a sphere of radius a spinning at Omega
    and moving at V relative to the fluid (vectors, 3D)."""
    return math.pi * radius ** 3 * rho * np.cross(spin, velocity)


def dennis_torque(radius, rho, mu, spin):
    """Dennis, Singh & Ingham (1980), as in seed 001 Eqs. 6-8: a sphere spinning at Omega relative to
    the fluid feels T = -C_w rho/2 a^5 |Omega| Omega, C_w = 6.45/sqrt(Re_w) + 32.1/Re_w,
    Re_w = |Omega| a^2/nu (20 < Re_w < 1000)."""
    spin = np.asarray(spin, float)
    rate = float(np.linalg.norm(spin))
    re_w = rho * rate * radius ** 2 / mu
    c_w = 6.45 / math.sqrt(re_w) + 32.1 / re_w
    return -c_w * 0.5 * rho * radius ** 5 * rate * spin


def dennis_spin_decay(omega0, t, radius, density, rho, mu):
    """Spin of a sphere (I = 2/5 m a^2) in still fluid under dennis_torque: dw/dt = -(A sqrt(w) + B) w,
    A = 6.45 k sqrt(nu)/a, B = 32.1 k nu/a^2, k = rho a^5/(2 I). With x = sqrt(w),
    dx/dt = -(A x + B) x/2, so x/(A x + B) = x0/(A x0 + B) exp(-B t/2):
    w(t) = [B q/(1 - A q)]^2, q = x0/(A x0 + B) exp(-B t/2)."""
    nu = mu / rho
    inertia = 0.4 * density * 4.0 / 3.0 * math.pi * radius ** 3 * radius ** 2
    k = rho * radius ** 5 / (2.0 * inertia)
    a_, b_ = 6.45 * k * math.sqrt(nu) / radius, 32.1 * k * nu / radius ** 2
    x0 = math.sqrt(omega0)
    q = x0 / (a_ * x0 + b_) * math.exp(-0.5 * b_ * t)
    return (b_ * q / (1.0 - a_ * q)) ** 2


def di_felice_force(void, superficial, d, rho, mu):
    """Di Felice (1994): the drag on one sphere of a suspension at the superficial velocity U,
    F = f(eps) F_0, F_0 = C_D0 rho pi d^2 U^2/8, C_D0 = (0.63 + 4.8 Re^-1/2)^2 (Dalla Valle),
    f = eps^-chi, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2), Re = rho d U/mu."""
    re = rho * d * superficial / mu
    cd0 = (0.63 + 4.8 / math.sqrt(re)) ** 2
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re)) ** 2)
    return cd0 * rho * math.pi * d ** 2 * superficial ** 2 / 8.0 * void ** (-chi)


def beetstra_force(void, superficial, d, rho, mu):
    """Beetstra, van der Hoef & Kuipers (2007, Eq. 7): the drag on one sphere, F_d = 3 pi mu d U F,
    F = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 phi^1/2)
        + 0.413 Re/(24 (1-phi)^2) [1/(1-phi) + 3 phi (1-phi) + 8.4 Re^-0.343]/[1 + 10^(3 phi) Re^-(1+4 phi)/2],
    phi = 1 - eps, Re = rho d U/mu (U superficial)."""
    phi, re = 1.0 - void, rho * d * superficial / mu
    stokes = 10.0 * phi / (1.0 - phi) ** 2 + (1.0 - phi) ** 2 * (1.0 + 1.5 * math.sqrt(phi))
    inertial = (0.413 * re / (24.0 * (1.0 - phi) ** 2)
                * (1.0 / (1.0 - phi) + 3.0 * phi * (1.0 - phi) + 8.4 * re ** -0.343)
                / (1.0 + 10.0 ** (3.0 * phi) * re ** (-(1.0 + 4.0 * phi) / 2.0)))
    return 3.0 * math.pi * mu * d * superficial * (stokes + inertial)


def _hkl_low(phi, c1, c2, c3):
    """Benyahia et al. (2006) F_0 (c = 17.14, -8.48, 8.16) and F_2 (17.89, -11.03, 15.41):
    (1-w)[1 + 3 (phi/2)^1/2 + 135/64 phi ln phi + c1 phi]/[1 + 0.681 phi + c2 phi^2 + c3 phi^3]
    + w 10 phi/(1-phi)^3, w = exp(-10 (0.4 - phi)/phi), for 0.01 < phi < 0.4; 10 phi/(1-phi)^3 above."""
    dense = 10.0 * phi / (1.0 - phi) ** 3
    if phi >= 0.4:
        return dense
    w = math.exp(-10.0 * (0.4 - phi) / phi)
    dilute = ((1.0 + 3.0 * math.sqrt(phi / 2.0) + 135.0 / 64.0 * phi * math.log(phi) + c1 * phi)
              / (1.0 + 0.681 * phi + c2 * phi ** 2 + c3 * phi ** 3))
    return (1.0 - w) * dilute + w * dense


def koch_hill_beta(void, superficial, d, rho, mu):
    """Hill, Koch & Ladd (2001) extended by Benyahia, Syamlal & O'Brien (2006): beta = 18 mu eps^2
    phi F/d^2 with Re = rho d U/(2 mu) (radius-based, U superficial) and
    F = 1 + 3/8 Re                 (phi <= 0.01, Re <= (F_2 - 1)/(3/8 - F_3)),
        F_0 + F_1 Re^2             (phi > 0.01, Re <= [F_3 + (F_3^2 - 4 F_1 (F_0 - F_2))^1/2]/(2 F_1)),
        F_2 + F_3 Re               (otherwise);
    F_1 = (2/phi)^1/2/40 (phi <= 0.1), 0.11 + 0.00051 exp(11.6 phi) (phi > 0.1);
    F_3 = 0.9351 phi + 0.03667 (phi < 0.0953), 0.0673 + 0.212 phi + 0.0232/(1-phi)^5 (phi >= 0.0953)."""
    phi, re = 1.0 - void, rho * d * superficial / (2.0 * mu)
    f0, f2 = _hkl_low(phi, 17.14, -8.48, 8.16), _hkl_low(phi, 17.89, -11.03, 15.41)
    f1 = math.sqrt(2.0 / phi) / 40.0 if phi <= 0.1 else 0.11 + 0.00051 * math.exp(11.6 * phi)
    f3 = 0.9351 * phi + 0.03667 if phi < 0.0953 else 0.0673 + 0.212 * phi + 0.0232 / (1.0 - phi) ** 5
    if phi <= 0.01:
        f = 1.0 + 3.0 / 8.0 * re if re <= (f2 - 1.0) / (3.0 / 8.0 - f3) else f2 + f3 * re
    else:
        re_2 = (f3 + math.sqrt(f3 ** 2 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1)
        f = f0 + f1 * re ** 2 if re <= re_2 else f2 + f3 * re
    return 18.0 * mu * void ** 2 * phi * f / d ** 2


def fixed_bed_gradient_from_force(force, void, d):
    """-dp/dz of a fixed bed from the drag F_d on each sphere: the gas momentum balance
    0 = -eps dp/dz - n F_d (the pressure-gradient force carries the rest: model A, Zhou et al. 2010),
    n = 6 (1 - eps)/(pi d^3), so -dp/dz = n F_d/eps; with F_d of Beetstra's F = 10 phi/(1-phi)^2 (their
    Stokes limit) this is Carman-Kozeny's 180 mu U phi^2/(eps^3 d^2)."""
    return 6.0 * (1.0 - void) / (math.pi * d ** 3) * force / void


# ----------------------------------------------------------------------------- set-ups
def prescribed_gas_loop(x, radius, flags, velocity, width=0.04, height=0.04, cells=4):
    """A CfdDem on a ``width`` x ``height`` rectangle (``cells`` x ``cells`` x 2 triangles, slip walls,
    Wen-Yu drag, centre-count void fraction) with immobile spheres at ``x`` (n, 3) and the gas
    velocity set to ``velocity`` (X (2, m) -> (u_x, u_z)); a linear field is held exactly by the gas's
    P2 (and P1) velocity, so its vorticity at the particles is exact too."""
    msh, ft = tagged_rectangle(width, height, cells, cells)
    gas = GasParams(inlet_velocity=0.0, depth=0.01, wall="slip", dt=1e-3)
    prm = CouplingParams(drag="drag-wen-yu", substeps=1, gas=gas, forces=flags,
                         void_fraction=VoidFractionParams(method="centres", clip_min=0.3))
    loop = CfdDem(msh, ft, prm, ExplicitParticles(x, radius, 2500.0, dt=1e-3, fixed=True))
    loop.gas.u.interpolate(velocity)
    return loop


def _vector_records(label, force, expected, unit, note, tolerance=0.01):
    """Two records of a vector: its component along the expected one (against |expected|) and the
    size of the rest relative to |expected| (against 0)."""
    size = float(np.linalg.norm(expected))
    along = float(np.dot(force, expected)) / size
    across = float(np.linalg.norm(np.asarray(force) - along * np.asarray(expected) / size)) / size
    return [record(f"{label}: along", along, size, unit, note, tolerance=tolerance),
            record(f"{label}: across", across, 0.0, "-", "the rest over |expected|: the direction",
                   tolerance=tolerance)]


# ----------------------------------------------------------------------------- cases
def saffman_lift_case(diameter=100e-6, shear_rate=200.0):
    """Saffman lift on spheres held in a linear shear flow of the gas (u_z = kappa x + 0.1 m/s, and
    u_x = -kappa z), each lagging or leading the flow along the streamlines, against Saffman (1965)
    F = 6.46 mu a^2 V sqrt(kappa/nu) towards the faster fluid for a lagging sphere; 1 %.
    Reported beside it (no tolerance): the code's force over the Mei (1992) finite-Re value at
    Re_p = 0.1 to 50 (the code applies no Mei correction)."""
    a, kappa = 0.5 * diameter, shear_rate
    flags = InterphaseFlags(pressure_gradient=False, saffman=True)
    lags = np.array([-0.02, -0.005, 0.005, 0.02])
    records = []
    layouts = (("u_z(x)", lambda X: np.vstack([0.0 * X[0], kappa * X[0] + 0.1]), 2, 0, kappa),
               ("u_x(z)", lambda X: np.vstack([-kappa * X[1], 0.0 * X[0]]), 0, 2, -kappa))
    for name, field, along, across, grad in layouts:
        x = np.column_stack([np.linspace(-0.012, 0.012, lags.size), np.full(lags.size, 0.005),
                             np.linspace(0.01, 0.03, lags.size)])
        loop = prescribed_gas_loop(x, a, flags, field)
        gas_u = np.array([kappa * x[:, 0] + 0.1, -kappa * x[:, 2]])[0 if along == 2 else 1]
        loop.particles.v[:, along] = gas_u - lags
        _, force, _ = loop.forces_in_current_gas()
        for i, lag in enumerate(lags):
            expected = np.zeros(3)
            expected[across] = saffman_lift(a, AIR.mu_g, AIR.rho_g, lag, grad)
            re_p = abs(lag) * diameter * AIR.rho_g / AIR.mu_g
            records += _vector_records(f"Saffman {name}, V {lag:+g}", force[i], expected, "N",
                                       f"d = {diameter:g} m, kappa = {kappa:g} 1/s, Re_p = {re_p:.3g}; "
                                       "expected: Saffman (1965) 6.46 mu a^2 V sqrt(kappa/nu)")
    return records + _mei_records(diameter, kappa, flags)


def _mei_records(diameter, kappa, flags):
    """The code's Saffman force over Mei's (1992) finite-Re value, at Re_p = 0.1, 1, 10 and 50 (no
    tolerance: the code applies Saffman's formula at every Re)."""
    nu = AIR.mu_g / AIR.rho_g
    re_g = kappa * diameter ** 2 / nu
    lags = np.array([0.1, 1.0, 10.0, 50.0]) * nu / diameter
    x = np.column_stack([np.zeros(lags.size), np.full(lags.size, 0.005), np.linspace(0.01, 0.03, lags.size)])
    loop = prescribed_gas_loop(x, 0.5 * diameter, flags, lambda X: np.vstack([0.0 * X[0], kappa * X[0]]))
    loop.particles.v[:, 2] = -lags
    _, force, _ = loop.forces_in_current_gas()
    out = []
    for i, lag in enumerate(lags):
        re_p = lag * diameter / nu
        mei = saffman_lift(0.5 * diameter, AIR.mu_g, AIR.rho_g, lag, kappa) * mei_factor(re_p, re_g)
        out.append(record(f"Saffman/Mei, Re_p {re_p:.3g}", force[i, 0], mei, "N",
                          f"Re_G = {re_g:.3g}, Mei (1992) factor {mei_factor(re_p, re_g):.4f}; reported only: "
                          "the code has no Mei correction"))
    return out


def magnus_lift_case(diameter=2e-3):
    """Magnus lift on spinning spheres (spins of 100 to 1000 rad/s about every axis) moving through
    a uniform stream (u = (0.3, 1.0) m/s) and through a shear flow (u_z = -400 x), against Rubinow &
    Keller (1961) F = pi a^3 rho Omega x V with V the sphere's velocity relative to the gas and Omega
    its spin relative to the fluid's rotation (half the vorticity); 1 %."""
    a = 0.5 * diameter
    flags = InterphaseFlags(pressure_gradient=False, magnus=True)
    spins = np.array([[0.0, 500.0, 0.0], [300.0, 0.0, -100.0], [-200.0, 1000.0, 400.0]])
    v = np.array([[0.0, 0.0, 0.0], [1.0, 0.2, -0.5], [-0.4, 0.0, 2.0]])
    x = np.column_stack([np.array([-0.01, 0.0, 0.01]), np.full(3, 0.005), np.array([0.01, 0.02, 0.03])])
    records = []
    for name, field, gas_u, vort in (
            ("uniform", lambda X: np.vstack([0.3 + 0.0 * X[0], 1.0 + 0.0 * X[0]]),
             lambda p: np.array([0.3, 0.0, 1.0]), 0.0),
            ("shear", lambda X: np.vstack([0.0 * X[0], -400.0 * X[0]]),
             lambda p: np.array([0.0, 0.0, -400.0 * p[0]]), 400.0)):
        loop = prescribed_gas_loop(x, a, flags, field)
        loop.particles.v[:], loop.particles.w[:] = v, spins
        _, force, _ = loop.forces_in_current_gas()
        for i in range(3):
            fluid_rotation = np.array([0.0, 0.5 * vort, 0.0])
            expected = rubinow_keller_lift(a, AIR.rho_g, spins[i] - fluid_rotation, v[i] - gas_u(x[i]))
            records += _vector_records(f"Magnus {name} #{i}", force[i], expected, "N",
                                       f"d = {diameter:g} m, spin {spins[i].tolist()} rad/s, v {v[i].tolist()} m/s; "
                                       "expected: Rubinow & Keller (1961) pi a^3 rho Omega x V")
    return records


def rotational_drag_case(diameter=2e-3, density=2500.0, spin=3000.0, t_end=4.0, steps=400):
    """Rotational drag: the torque on spheres spinning at Re_w = 20 to 1000 in still gas and in a
    shear flow, against the law of Dennis, Singh & Ingham (1980) T = -C_w rho/2 a^5 |Omega| Omega,
    C_w = 6.45/Re_w^1/2 + 32.1/Re_w (seed 001 Eqs. 6-8), 1e-9; and the spin of a free sphere
    decaying in still gas for ``t_end`` (``steps`` gas steps, the torque held over each) against
    that law's closed-form solution; 1 %. Reported beside it: the torque at Re_w = 0.1 over
    Stokes's 8 pi mu a^3 Omega (the law is fitted for 20 < Re_w < 1000)."""
    a, nu = 0.5 * diameter, AIR.mu_g / AIR.rho_g
    rates = np.array([20.0, 100.0, 1000.0, 0.1]) * nu / a ** 2
    axes = np.array([[0.0, 1.0, 0.0], [0.6, 0.0, 0.8], [1.0, 2.0, -2.0], [0.0, 1.0, 0.0]])
    spins = rates[:, None] * axes / np.linalg.norm(axes, axis=1)[:, None]
    x = np.column_stack([np.linspace(-0.012, 0.012, 4), np.full(4, 0.005), np.linspace(0.01, 0.03, 4)])
    flags = InterphaseFlags(pressure_gradient=False, rotational_drag=True)
    records = []
    for name, field, vort in (("still", lambda X: np.zeros((2, X.shape[1])), 0.0),
                              ("shear", lambda X: np.vstack([300.0 * X[1], 0.0 * X[0]]), 300.0)):
        loop = prescribed_gas_loop(x, a, flags, field)
        loop.particles.w[:] = spins
        _, _, torque = loop.forces_in_current_gas()
        for i in range(3):
            relative = spins[i] - np.array([0.0, 0.5 * vort, 0.0])
            records += _vector_records(f"torque {name} Re_w {rates[i] * a ** 2 / nu:.3g}", torque[i],
                                       dennis_torque(a, AIR.rho_g, AIR.mu_g, relative), "N m",
                                       f"d = {diameter:g} m, spin {np.round(spins[i], 3).tolist()} rad/s; expected: "
                                       "Dennis et al. (1980) -C_w rho/2 a^5 |Omega| Omega", tolerance=1e-9)
        if vort == 0.0:
            stokes = -8.0 * math.pi * AIR.mu_g * a ** 3 * spins[3, 1]
            records.append(record("torque/Stokes, Re_w 0.1", torque[3, 1], stokes, "N m",
                                  "reported only: Stokes 8 pi mu a^3 Omega; the law is fitted for Re_w 20-1000"))
    return records + [_spin_decay_record(diameter, density, spin, t_end, steps)]


def _spin_decay_record(diameter, density, spin, t_end, steps):
    """A free sphere (no gravity, still gas: no drag) spun up to ``spin`` about y, run ``steps`` gas
    steps of the coupled loop to ``t_end``; its spin against dennis_spin_decay."""
    a = 0.5 * diameter
    msh, ft = tagged_rectangle(0.02, 0.02, 2, 2)
    gas = GasParams(inlet_velocity=0.0, depth=0.01, wall="no-slip", dt=t_end / steps)
    prm = CouplingParams(drag="drag-wen-yu", substeps=1, gas=gas,
                         forces=InterphaseFlags(pressure_gradient=False, rotational_drag=True),
                         void_fraction=VoidFractionParams(method="centres", clip_min=0.3))
    particles = ExplicitParticles([[0.0, 0.005, 0.01]], a, density, dt=t_end / steps, gravity=(0.0, 0.0, 0.0))
    particles.w[0, 1] = spin
    loop = CfdDem(msh, ft, prm, particles)
    loop.run(steps)
    expected = dennis_spin_decay(spin, loop.gas.time, a, density, AIR.rho_g, AIR.mu_g)
    return record(f"spin after {loop.gas.time:g} s", particles.w[0, 1], expected, "rad/s",
                  f"d = {diameter:g} m, rho_p = {density:g} kg/m3, from {spin:g} rad/s (Re_w "
                  f"{spin * a ** 2 * AIR.rho_g / AIR.mu_g:.3g}), {steps} steps; expected: closed form of the "
                  "Dennis et al. (1980) torque", tolerance=0.01)


VOID_FRACTIONS = (0.4, 0.5, 0.7, 0.9)
VELOCITIES = (0.01, 1.0)
"""Superficial m/s: Re = rho d U/mu = 1.4 and 137 for 2 mm spheres in air (viscous and inertial)."""


def _packed_bed_records(drag, expected_gradient, source, void_fractions, velocities, diameter):
    """-dp/dz of coupling.verification.packed_bed with ``drag`` at each void fraction and superficial
    velocity, against ``expected_gradient(eps, U, d, rho_g, mu_g)``; 1 %. (Its 60 gas steps matter in
    dilute beds: after 5 the pressure is still 2 % (eps 0.9) to 30 % (eps 0.995) off its steady value.)"""
    records = []
    for eps in void_fractions:
        for u in velocities:
            loop, height = packed_bed(diameter, eps, u, drag=drag)
            measured = _inlet_pressure(loop.gas) / height - AIR.rho_g * AIR.gravity
            re = AIR.rho_g * diameter * u / AIR.mu_g
            records.append(record(f"-dp/dz eps {eps:g} U {u:g} m/s", measured,
                                  expected_gradient(eps, u, diameter, AIR.rho_g, AIR.mu_g), "Pa/m",
                                  f"{drag}, d = {diameter:g} m, Re = rho d U/mu = {re:.3g}; expected: {source}",
                                  tolerance=0.01))
    return records


def di_felice_packed_bed(diameter=2e-3, void_fractions=VOID_FRACTIONS, velocities=VELOCITIES):
    """Air through a fixed bed with the Di Felice drag: the inlet pressure minus the gas column over
    the bed height, at void fractions 0.4-0.9 and Re 1.4 and 137, against n F_d/eps with F_d of Di
    Felice (1994); 1 %."""
    def expected(eps, u, d, rho, mu):
        return fixed_bed_gradient_from_force(di_felice_force(eps, u, d, rho, mu), eps, d)
    return _packed_bed_records("drag-di-felice", expected, "Di Felice (1994)", void_fractions, velocities,
                               diameter)


def beetstra_packed_bed(diameter=2e-3, void_fractions=VOID_FRACTIONS, velocities=VELOCITIES):
    """Air through a fixed bed with the Beetstra drag, as di_felice_packed_bed, against n F_d/eps with
    F_d of Beetstra, van der Hoef & Kuipers (2007); 1 %."""
    def expected(eps, u, d, rho, mu):
        return fixed_bed_gradient_from_force(beetstra_force(eps, u, d, rho, mu), eps, d)
    return _packed_bed_records("drag-beetstra", expected, "Beetstra et al. (2007)", void_fractions, velocities,
                               diameter)


def koch_hill_packed_bed(diameter=2e-3, void_fractions=(0.4, 0.7, 0.9, 0.95, 0.995),
                         velocities=(0.005, 0.04, 1.0)):
    """Air through a fixed bed with the Koch-Hill drag, as di_felice_packed_bed at void fractions 0.4
    to 0.995 (each branch of the correlation in phi) and radius-based Re = 0.34, 2.7, 68 (1 + 3/8 Re
    and F_0 + F_1 Re^2 where they apply, F_2 + F_3 Re), against beta U/eps^2 (the two-fluid fixed-bed
    balance 0 = -eps dp/dz - beta U/eps) with beta of Hill, Koch & Ladd (2001) as Benyahia et al.
    (2006) extend it; 1 %."""
    def expected(eps, u, d, rho, mu):
        return koch_hill_beta(eps, u, d, rho, mu) * u / eps ** 2
    return _packed_bed_records("drag-koch-hill", expected, "Benyahia et al. (2006)", void_fractions, velocities,
                               diameter)


CASES = {
    "saffman_lift": saffman_lift_case,
    "magnus_lift": magnus_lift_case,
    "rotational_drag": rotational_drag_case,
    "di_felice_packed_bed": di_felice_packed_bed,
    "beetstra_packed_bed": beetstra_packed_bed,
    "koch_hill_packed_bed": koch_hill_packed_bed,
}
SLOW = set()
