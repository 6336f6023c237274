"""The solids closures of the shipped scene at the place the coupled solver uses them (issue 14).

tests/tfm/test_closures.py checks each closure function against hand values; this file checks what
the solver does with them: the granular energy step the solver builds (TFMSolver.granular_energy,
tfm/granular_energy_step.py), the solver's algebraic Theta, its Johnson-Jackson wall term
(TFMSolver._wall_terms) and the solids stress and pressure functions of its residual
(tfm.coupled_forms.solids_viscous_stress, solids_pressure). Expected values come from the published
formulas, written out again in plain floats in published_closures.py (not imported from tfm/closures;
the frictional ones below), and from roots and decay rates computed here (scipy brentq, the linear
conduction mode):

  g0, p_s, mu_s, lambda_s, gamma and k as published_closures.py writes them (Lun et al. 1984;
  Syamlal, Rogers & O'Brien 1993);
  tau_w = -c_w u_slip, c_w = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta)/(6 alpha_max),
  q_w = c_w |u_slip|^2 - sqrt(3) pi (1 - e_w^2) alpha_s rho_s g0 Theta^(3/2)/(4 alpha_max)
                                                          Johnson & Jackson 1987 (MFIX/Fluent form),
      and over the depth D of the slot 2 c_w/D and 2 q_w/D per volume (front and back walls)
  p_fr = Fr (alpha_s - alpha_fr)^n/(alpha_max - alpha_s)^p, Fr 0.05 Pa, n 2, p 5   Johnson & Jackson 1987
       or p_fr = p_s above alpha_fr (Fluent's based-ktgf, the scene's; seed 001 Table 2)
  mu_fr = p_fr sin(phi)/(2 sqrt(I_2D)), I_2D = 1/2 (D:D - (tr D)^2/3)       Schaeffer 1987
  beta = phi_gs beta_Wen-Yu + (1 - phi_gs) beta_Ergun, phi_gs = arctan(262.5 (0.2 - alpha_s))/pi + 1/2
                                                                             Gidaspow 1994
with the granular energy balance of Lun et al. (1984) and the MFIX guide (seed 001 Eq. 3):
  3/2 alpha_s rho_s DTheta/Dt = -p_s tr D + 2 mu_s D:D + (lambda_s - 2/3 mu_s)(tr D)^2
                                + div(k grad Theta) - gamma - 3 beta Theta.

The set-ups make the discrete answer equal the continuous one, so the tolerances are round-off
(1e-9, 1e-10), except 2e-4 on the conduction rate (the flux's cell diameter is 5e-5 off there):
- a strip one cell high (triangles whose facets all span the whole height) with a velocity linear in
  y - H/2: every facet carries zero net flux, so a uniform Theta is the exact discrete solution and
  the steady Theta of the step is the root of the local balance (no transport, no conduction);
  the sides carry a tag the solver ignores (no condition), top and bottom are walls;
- conduction alone (e = 1: gamma = 0; u_s = 0; a gas of negligible density and viscosity) on
  quadrilaterals 100 times longer than high, where the two-point flux of the step is consistent:
  a cosine wave of Theta decays at the rate of the linear conduction mode.

Which test kills which mutant of scripts/mutate_closures.py is in docs/verification.md.
"""
import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import assemble_vector
from mpi4py import MPI
from scipy.optimize import brentq

from meshes import tags
from published_closures import (ALPHA_FR, ALPHA_MAX, D_P, DEPTH, E_SS, E_WALL, FR, MU_G, N_FR, P_FR, PHI_DEG,
                                 RHO_G, RHO_S, SPECULARITY, beta_gidaspow, conductivity_syamlal, dissipation_lun,
                                 g0_lun, lambda_lun, mu_syamlal_obrien, pressure_lun, wall_dissipation_jj,
                                 wall_shear_jj, wall_shear_li_benyahia, FRICTION_WALL)
from rectangles import rectangle_bundle
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params
from tfm.closures.frictional_stress import STRAIN_RATE_FLOOR
from tfm.coupled_forms import SLIP_FLOOR, SOLIDS_VISCOSITY_FLOOR, solids_pressure, solids_viscous_stress
from tfm.params import (FrictionalPressureJohnsonJackson, Gas, GranularTemperatureAlgebraic, GranularTemperaturePDE,
                        Particles, TFMParams, WallJohnsonJackson, WallJohnsonJacksonLiBenyahia,
                        WallNoSlip)
from tfm.solver import GAS_VELOCITY, SOLIDS_FRACTION, SOLIDS_VELOCITY, THETA_FLOOR, TFMSolver

SCENE = tfm_params(load_scene("zhao2008-slot"))
"""The shipped scene's TFM parameters: its closures, particles, gas and solids wall are used below."""
SCENE_JJ = WallJohnsonJackson(specularity=SPECULARITY, restitution_wall=E_WALL)
"""The Johnson-Jackson wall with seed 001's constant specularity."""

SIDE = 99
"""Facet tag of the strip's sides: none of meshes.tags, so the solver puts no condition there."""


FRICTIONAL_PRESSURES = [SCENE.closures.frictional_pressure] + (
    [] if SCENE.closures.frictional_pressure.effect == "frictional-pressure" else [FrictionalPressureJohnsonJackson()])
"""The scene's frictional pressure, and Johnson & Jackson's (1987) if the scene has another one:
'frictional-pressure' (Johnson & Jackson) or 'frictional-pressure-ktgf' (Fluent's based-ktgf,
seed 001 Table 2: the Lun pressure above alpha_fr)."""


def pressure_frictional(effect, a, theta):
    """p_fr of the effect: Fr (alpha_s - alpha_fr)^n/(alpha_max - alpha_s)^p (Johnson & Jackson
    1987), or the Lun p_s (based-ktgf), for alpha_s > alpha_fr; 0 below."""
    if a <= ALPHA_FR:
        return 0.0
    if effect == "frictional-pressure-ktgf":
        return pressure_lun(a, theta)
    assert effect == "frictional-pressure", effect
    return FR * (a - ALPHA_FR) ** N_FR / (ALPHA_MAX - a) ** P_FR


def pressure_solids_total(effect, a, theta):
    """The solids pressure of the momentum balance: Lun p_s plus the Johnson-Jackson p_fr, or Lun p_s
    alone with based-ktgf (the same pressure, counted once)."""
    extra = pressure_frictional(effect, a, theta) if effect == "frictional-pressure" else 0.0
    return pressure_lun(a, theta) + extra


def mu_schaeffer(effect, a, theta, i2d):
    return pressure_frictional(effect, a, theta) * math.sin(math.radians(PHI_DEG)) / (2.0 * math.sqrt(i2d))


def positive_root(balance):
    """The Theta (m2/s2) where ``balance(Theta)`` (production - sinks, W/m3) changes sign."""
    return brentq(balance, 1e-12, 10.0, xtol=1e-18, rtol=1e-15, maxiter=500)


# ----------------------------------------------------------------------------- set-ups
def strip(width=0.02, height=0.005, nx=4):
    """[-W/2, W/2] x [0, H], nx x 1 rectangles each cut into two triangles: every triangle has one
    wall facet (top or bottom, WALL) and its other facets span 0 <= y <= H; sides tagged SIDE."""
    m = mesh.create_rectangle(MPI.COMM_WORLD, [np.array([-width / 2, 0.0]), np.array([width / 2, height])],
                              [nx, 1], cell_type=mesh.CellType.triangle, diagonal=mesh.DiagonalType.right)
    m.topology.create_connectivity(1, 2)
    walls = np.concatenate([mesh.locate_entities_boundary(m, 1, lambda x: np.isclose(x[1], y)) for y in (0.0, height)])
    sides = mesh.locate_entities_boundary(m, 1, lambda x: np.isclose(np.abs(x[0]), width / 2))
    facets = np.concatenate([walls, sides])
    values = np.concatenate([np.full(len(walls), tags.WALL), np.full(len(sides), SIDE)]).astype(np.int32)
    order = np.argsort(facets)
    return SimpleNamespace(mesh=m, facet_tags=mesh.meshtags(m, 1, facets[order], values[order]),
                           width=width, height=height)


def quad_strip(length, nx, aspect):
    """[-L/2, L/2] x [0, L/(nx aspect)] in nx quadrilaterals, all boundaries WALL."""
    corners = [np.array([-length / 2, 0.0]), np.array([length / 2, length / nx / aspect])]
    m = mesh.create_rectangle(MPI.COMM_WORLD, corners, [nx, 1], cell_type=mesh.CellType.quadrilateral)
    m.topology.create_connectivity(1, 2)
    facets = mesh.locate_entities_boundary(m, 1, lambda x: np.full(x.shape[1], True))
    return SimpleNamespace(mesh=m, facet_tags=mesh.meshtags(m, 1, facets, np.full(len(facets), tags.WALL, np.int32)))


def make_solver(bundle, wall, granular_temperature=None, particles=None, gas=None, front_back_gap=None):
    """A P1-P1 TFMSolver with the scene's closures (its transported Theta unless given) and this wall;
    no front and back walls unless their gap is given."""
    closures = SCENE.closures
    if granular_temperature is not None:
        closures = dataclasses.replace(closures, granular_temperature=granular_temperature)
    params = TFMParams(particles=particles or SCENE.particles, gas=gas or SCENE.gas, closures=closures,
                       solids_wall=wall, element="P1-P1", initial_alpha_s=0.3, bed_height=1.0,
                       front_back_gap=front_back_gap)
    return TFMSolver(bundle.mesh, bundle.facet_tags, params)


def set_state(solver, alpha_s, u_s, u_g=None):
    """Both the new and the old state: alpha_s uniform, velocities callables of the coordinates
    (u_g = u_s unless given), p = 0."""
    for target in (solver.w, solver.w_n):
        target.x.array[:] = 0.0
        for index, field in ((SOLIDS_VELOCITY, u_s), (GAS_VELOCITY, u_g or u_s)):
            V, dofs = solver.W.sub(index).collapse()
            f = fem.Function(V)
            f.interpolate(lambda x, field=field: np.vstack(field(x)))
            target.x.array[dofs] = f.x.array
        _, dofs = solver.W.sub(SOLIDS_FRACTION).collapse()
        target.x.array[dofs] = alpha_s
        target.x.scatter_forward()


def steady_theta(solver, theta_0=1e-3, max_steps=400):
    """Theta after stepping the solver's granular energy step with dt = 1e3 s until it stops changing
    (relative 1e-14): the steady state of the lagged (Picard) iteration; returns the dof values."""
    solver.c.dt.value = 1e3
    solver.theta.x.array[:] = theta_0
    for _ in range(max_steps):
        old = solver.theta.x.array.copy()
        new = solver.granular_energy.step().x.array
        if np.all(np.abs(new - old) <= 1e-14 * np.abs(new)):
            break
    return solver.theta.x.array.copy()


def integral(expr, m):
    return fem.assemble_scalar(fem.form(expr * ufl.dx(domain=m)))


@pytest.fixture(scope="module")
def shear_strip():
    bundle = strip()
    return bundle, make_solver(bundle, WallNoSlip())


@pytest.fixture(scope="module")
def front_back_strip():
    bundle = strip()
    return bundle, make_solver(bundle, SCENE_JJ, front_back_gap=SCENE.front_back_gap)


LI_BENYAHIA = WallJohnsonJacksonLiBenyahia(friction_wall=FRICTION_WALL, restitution_wall=E_WALL)
WALL_SHEARS = {"constant": lambda a, theta, slip: wall_shear_jj(a, theta),
               "li-benyahia": wall_shear_li_benyahia}
"""c_w(alpha_s, Theta, slip) of the published walls: Johnson & Jackson's (1987) with the scene's constant
specularity, and with Li & Benyahia's (2012) for mu_w = FRICTION_WALL."""
WALL_STATES = [("constant", 0.3, 0.01), ("constant", 0.55, 1e-3),
               ("li-benyahia", 0.3, 0.01), ("li-benyahia", 0.3, 0.1), ("li-benyahia", 0.55, 1e-3)]
"""Walls and states (alpha_s, Theta) of the wall-term tests; at a slip of 0.5 m/s Li & Benyahia's slip
ratio r = 0.5/sqrt(3 Theta) is 2.9 and 9.1 on its sliding branch (r > r* = 2.08 for mu_w = 0.2) and 0.91
on its linear one."""


@pytest.fixture(scope="module")
def walled_strips():
    """Strips (lazily built) with each wall of WALL_SHEARS, without or with the front and back walls."""
    built = {}

    def get(wall, front_back):
        if (wall, front_back) not in built:
            bundle = strip()
            built[wall, front_back] = bundle, make_solver(
                bundle, SCENE_JJ if wall == "constant" else LI_BENYAHIA,
                front_back_gap=SCENE.front_back_gap if front_back else None)
        return built[wall, front_back]
    return get


def linear_flow(height, shear, compression=0.0, gas_slip=0.0):
    """u_s = (shear (y - H/2), -compression (y - H/2)) (D12 = shear/2, D22 = -compression), and
    u_g = u_s + (0, gas_slip)."""
    def u_s(x):
        return shear * (x[1] - height / 2), -compression * (x[1] - height / 2)

    def u_g(x):
        return shear * (x[1] - height / 2), -compression * (x[1] - height / 2) + gas_slip

    return u_s, u_g


def energy_balance(a, shear, compression=0.0, slip=0.0, algebraic=False):
    """Production - sinks (W/m3) of the homogeneous balance at Theta for the flow of ``linear_flow``:
    D:D = shear^2/2 + compression^2, tr D = -compression. The transported balance (tfm.granular_energy_step)
    has the whole Lun p_s; the algebraic closure of Syamlal et al. (1993) keeps its collisional part
    2 (1 + e) alpha_s^2 rho_s g0 Theta only (module docstring of tfm/closures/algebraic_temperature.py)."""
    ddot, trace = 0.5 * shear ** 2 + compression ** 2, -compression
    beta = beta_gidaspow(a, math.sqrt(slip ** 2 + SLIP_FLOOR ** 2))

    def balance(theta):
        mu, lam = mu_syamlal_obrien(a, theta), lambda_lun(a, theta)
        p = (2.0 * (1.0 + E_SS) * a ** 2 * RHO_S * g0_lun(a) * theta) if algebraic else pressure_lun(a, theta)
        return (-p * trace + 2.0 * mu * ddot + (lam - 2.0 / 3.0 * mu) * trace ** 2
                - dissipation_lun(a, theta) - 3.0 * beta * theta)

    return balance


# ----------------------------------------------------------------------------- the scene
def test_the_closures_here_are_those_of_the_shipped_scene():
    """zhao2008-slot runs the closures whose formulas are written above, with these constants
    (transported Theta, Syamlal conductivity, Gidaspow drag, Lun g0/p_s/lambda_s, Syamlal-O'Brien mu_s,
    Schaeffer viscosity on a Johnson-Jackson or based-ktgf frictional pressure, Johnson-Jackson walls
    with Li & Benyahia's specularity)."""
    c = SCENE.closures
    assert c.granular_temperature == GranularTemperaturePDE(conductivity="syamlal")
    assert (c.drag, c.radial_distribution, c.solids_pressure, c.granular_viscosity, c.bulk_viscosity) == (
        "drag-gidaspow", "radial-distribution-lun", "solids-pressure-lun", "viscosity-syamlal-obrien",
        "bulk-viscosity-lun")
    assert (c.frictional_viscosity.angle_of_internal_friction, c.frictional_viscosity.friction_packing_limit) == (
        PHI_DEG, ALPHA_FR)
    assert c.frictional_viscosity.effect == "frictional-viscosity-schaeffer"
    fp = c.frictional_pressure
    assert fp.effect in ("frictional-pressure", "frictional-pressure-ktgf")
    assert fp.friction_packing_limit == ALPHA_FR
    if fp.effect == "frictional-pressure":
        assert (fp.Fr, fp.n, fp.p) == (FR, N_FR, P_FR)
    # Li & Benyahia's frictional wall at the beads' sticking friction mu_stick = 0.5 of seed 001 Table 3
    assert SCENE.solids_wall == WallJohnsonJacksonLiBenyahia(friction_wall=0.5, restitution_wall=E_WALL)
    assert SCENE.particles == Particles(d=D_P, rho_s=RHO_S, e_ss=E_SS, alpha_max=ALPHA_MAX)
    assert SCENE.gas == Gas(rho_g=RHO_G, mu_g=MU_G)
    assert SCENE.front_back_gap == DEPTH


# ----------------------------------------------------------------------------- granular energy step
@pytest.mark.parametrize("alpha_s", [0.3, 0.55])
def test_simple_shear_theta_balances_viscous_production_and_dissipation(shear_strip, alpha_s):
    """u_s = u_g = (50 (y - H/2), 0) 1/s: the steady Theta of the solver's energy step is the root of
    mu_s(Theta) gamma_dot^2 = gamma(Theta) + 3 beta Theta (Syamlal-O'Brien mu_s, Lun gamma; beta of
    Gidaspow at zero slip, its viscous Ergun/Wen-Yu limit). At 0.55 (above the friction limit) the
    balance holds the kinetic-collisional viscosity only (MFIX: the frictional one stays out)."""
    bundle, solver = shear_strip
    u_s, _ = linear_flow(bundle.height, 50.0)
    set_state(solver, alpha_s, u_s)
    theta = steady_theta(solver)
    expected = positive_root(energy_balance(alpha_s, 50.0))
    print(f"\nalpha_s {alpha_s}: Theta {theta.mean():.10e}, root {expected:.10e}")
    assert np.ptp(theta) <= 1e-12 * expected
    assert theta.mean() == pytest.approx(expected, rel=1e-9)


def test_gas_slip_drains_three_beta_theta(shear_strip):
    """As above at alpha_s 0.3 and 10 1/s, with the gas slipping upwards at 1 m/s through the shear:
    the sink 3 beta Theta (Gidaspow beta at |u_g - u_s| = 1 m/s) lowers Theta by about 10 %."""
    bundle, solver = shear_strip
    u_s, u_g = linear_flow(bundle.height, 10.0, gas_slip=1.0)
    set_state(solver, 0.3, u_s, u_g)
    theta = steady_theta(solver)
    expected = positive_root(energy_balance(0.3, 10.0, slip=1.0))
    without_exchange = positive_root(lambda t: mu_syamlal_obrien(0.3, t) * 100.0 - dissipation_lun(0.3, t))
    print(f"\nTheta {theta.mean():.10e}, root {expected:.10e}, without 3 beta Theta {without_exchange:.4e}")
    assert without_exchange > 1.05 * expected  # the exchange matters here
    assert np.ptp(theta) <= 1e-12 * expected
    assert theta.mean() == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("alpha_s, compression", [(0.3, 20.0), (0.3, -20.0), (0.55, 20.0)])
def test_compression_adds_pressure_work_and_bulk_viscosity(shear_strip, alpha_s, compression):
    """u_s = u_g = (20 (y - H/2), -c (y - H/2)): tr D = -c. Compressed (c > 0) the solids gain the
    work -p_s tr D (Lun p_s) and the bulk-viscous (lambda_s - 2/3 mu_s)(tr D)^2; expanded (c < 0)
    the pressure work is a sink. The steady Theta is the root of the full homogeneous balance."""
    bundle, solver = shear_strip
    u_s, _ = linear_flow(bundle.height, 20.0, compression)
    set_state(solver, alpha_s, u_s)
    theta = steady_theta(solver)
    expected = positive_root(energy_balance(alpha_s, 20.0, compression))
    print(f"\nalpha_s {alpha_s}, c {compression}: Theta {theta.mean():.10e}, root {expected:.10e}")
    assert np.ptp(theta) <= 1e-12 * expected
    assert theta.mean() == pytest.approx(expected, rel=1e-9)


def _sheared_strip(strip, shear=20.0, a=0.3):
    """(height, shear, alpha_s, steady Theta, bulk balance) of a wall strip in simple shear."""
    bundle, solver = strip
    u_s, _ = linear_flow(bundle.height, shear)
    set_state(solver, a, u_s)
    return bundle.height, shear, a, steady_theta(solver), energy_balance(a, shear)


@pytest.mark.parametrize("wall", ["constant", "li-benyahia"])
def test_johnson_jackson_walls_heat_and_cool_the_strip(walled_strips, wall):
    """Simple shear 20 1/s at alpha_s 0.3 between Johnson-Jackson walls: the solids slip past each wall at
    gamma_dot H/2, which produces c_w |u_slip|^2 per wall area, while wall collisions dissipate
    sqrt(3) pi (1 - e_w^2) alpha_s rho_s g0 Theta^(3/2)/(4 alpha_max) (Johnson & Jackson 1987).
    Each cell of the strip (area h H/2) has one wall facet (length h), so the steady uniform Theta is
    the root of the bulk balance + (2/H) q_w = 0, which is also the steady energy balance of the
    whole strip (conduction only moves energy inside it). With Li & Benyahia's (2012) wall c_w takes
    the specularity at that slip and Theta."""
    height, shear, a, theta, bulk = _sheared_strip(walled_strips(wall, False))
    slip = shear * height / 2

    def balance(t):
        return bulk(t) + 2.0 / height * (WALL_SHEARS[wall](a, t, slip) * slip ** 2 - wall_dissipation_jj(a, t))

    expected, no_walls = positive_root(balance), positive_root(bulk)
    print(f"\nTheta {theta.mean():.10e}, root {expected:.10e} (without the walls {no_walls:.4e})")
    assert abs(expected / no_walls - 1.0) > 0.05  # the walls matter here
    assert np.ptp(theta) <= 1e-12 * expected
    assert theta.mean() == pytest.approx(expected, rel=1e-9)


def test_front_and_back_walls_heat_and_cool_the_slot(front_back_strip):
    """The Johnson-Jackson walls case with the scene's front and back walls, D = 15 mm apart
    (tfm.front_back_walls): averaged over the depth they add 2/D q_w per volume, with the whole in-plane
    velocity slipping past them; over each cell of the strip the mean of |u_s|^2 = gamma_dot^2 (y - H/2)^2
    is gamma_dot^2 H^2/12 (either triangle). The steady uniform Theta is the root of
    bulk + (2/H) q_w(gamma_dot^2 H^2/4) + (2/D) q_w(gamma_dot^2 H^2/12) = 0 (Johnson & Jackson 1987)."""
    height, shear, a, theta, bulk = _sheared_strip(front_back_strip)

    def wall_flux(t, slip_sq):
        return wall_shear_jj(a, t) * slip_sq - wall_dissipation_jj(a, t)

    def balance(t):
        return (bulk(t) + 2.0 / height * wall_flux(t, (shear * height / 2) ** 2)
                + 2.0 / DEPTH * wall_flux(t, shear ** 2 * height ** 2 / 12.0))

    expected = positive_root(balance)
    in_plane_only = positive_root(lambda t: bulk(t) + 2.0 / height * wall_flux(t, (shear * height / 2) ** 2))
    print(f"\nTheta {theta.mean():.10e}, root {expected:.10e} (without front and back walls {in_plane_only:.4e})")
    assert abs(expected / in_plane_only - 1.0) > 0.05  # the front and back walls matter here
    assert np.ptp(theta) <= 1e-12 * expected
    assert theta.mean() == pytest.approx(expected, rel=1e-9)


def _conduction_rate(bundle, length, cells, a=0.3, t0=0.01, steps=50):
    """A cosine wave of Theta (amplitude 1e-3 t0) on ``bundle`` with e = 1, solids at rest, a gas of
    negligible density and viscosity, stepped ``steps`` times with dt = 1/(lambda steps): (solver, t0,
    measured decay rate, the scheme-exact rate log(1 + lambda_h dt)/dt, the continuum rate lambda)."""
    solver = make_solver(bundle, WallNoSlip(), particles=dataclasses.replace(SCENE.particles, e_ss=1.0),
                         gas=Gas(rho_g=1e-30, mu_g=1e-30))
    set_state(solver, a, lambda x: (0.0 * x[0], 0.0 * x[0]))
    x = solver.theta.function_space.tabulate_dof_coordinates()[:, 0]
    mode = np.cos(np.pi * (x + length / 2) / length)
    solver.theta.x.array[:] = t0 * (1.0 + 1e-3 * mode)

    def amplitude():
        th = solver.theta.x.array
        return np.dot(th - th.mean(), mode) / np.dot(mode, mode)

    lam = conductivity_syamlal(a, t0, e=1.0) * (math.pi / length) ** 2 / (1.5 * a * RHO_S)
    dt = 1.0 / lam / steps
    solver.c.dt.value = dt
    a0 = amplitude()
    for _ in range(steps):
        solver.granular_energy.step()
    rate = -math.log(amplitude() / a0) / (steps * dt)
    half = math.pi * (length / cells) / (2 * length)
    return solver, t0, rate, math.log(1.0 + lam * (math.sin(half) / half) ** 2 * dt) / dt, lam


def test_conduction_relaxes_a_theta_wave_at_the_kinetic_theory_rate():
    """e = 1 (no dissipation), solids at rest, negligible gas: Theta = T0 [1 + 1e-3 cos(pi (x + L/2)/L)]
    between adiabatic walls decays as 3/2 alpha_s rho_s dTheta/dt = k d2Theta/dx2, the mode at
    lambda = k(T0) (pi/L)^2 / (3/2 alpha_s rho_s) (Syamlal k; nonlinear k changes the mode at O(1e-6)).
    On the 20 cells of 100:1 quadrilaterals the step's two-point flux avg(k) [Theta] divided by the
    distance between the cell centres (hx) has the exact decay per backward-Euler step
    1/(1 + lambda_h dt) with the cell-centred eigenvalue lambda_h = lambda [sin(pi hx/2L)/(pi hx/2L)]^2
    (together 0.46 % below exp(-lambda dt) here): the measured rate is compared with that (2e-4)."""
    length, cells = 0.05, 20
    solver, t0, rate, expected, lam = _conduction_rate(quad_strip(length, cells, aspect=100), length, cells)
    print(f"\nmode rate {rate:.6e} 1/s; scheme-exact {expected:.6e}; continuum {lam:.6e}")
    assert solver.theta.x.array.mean() == pytest.approx(t0, rel=1e-12)  # e = 1: no energy lost
    assert rate == pytest.approx(expected, rel=2e-4)


def test_conduction_on_the_solvers_triangles_at_the_kinetic_theory_rate():
    """The conduction case on right-angled triangles of aspect 1 (the solver's meshes are triangles),
    20 x 2 squares over L = 0.05 m: expected as above with the cell-centred factor for hx = L/20
    (2 % allowed for the triangles' spatial error, 0.2 % on squares)."""
    length, cells = 0.05, 20
    bundle = rectangle_bundle(length, length / 10, cells, 2, diagonal="right")
    _, _, rate, expected, _ = _conduction_rate(bundle, length, cells)
    print(f"\ntriangles: mode rate {rate:.6e} 1/s, expected {expected:.6e} (ratio {rate / expected:.4f})")
    assert rate == pytest.approx(expected, rel=0.02)


# ----------------------------------------------------------------------------- algebraic Theta
@pytest.fixture(scope="module")
def algebraic_strip():
    bundle = strip()
    return bundle, make_solver(bundle, WallNoSlip(), granular_temperature=GranularTemperatureAlgebraic())


@pytest.mark.parametrize("alpha_s", [0.3, 0.55])
def test_algebraic_theta_of_the_solver_is_the_root_of_the_local_balance(algebraic_strip, alpha_s):
    """The solver's algebraic Theta (TFMSolver._algebraic_theta: what it stores after each step, and
    the implicit one inside Newton, + THETA_FLOOR) for shear 20 1/s, compression 20 1/s and gas
    slip 1 m/s, against the root of -p_col tr D + 2 mu_s D:D + (lambda_s - 2/3 mu_s)(tr D)^2 =
    gamma + 3 beta Theta, p_col = 2 (1 + e) alpha_s^2 rho_s g0 Theta (Syamlal et al. 1993)."""
    bundle, solver = algebraic_strip
    u_s, u_g = linear_flow(bundle.height, 20.0, 20.0, gas_slip=1.0)
    set_state(solver, alpha_s, u_s, u_g)
    points = solver.theta.function_space.element.interpolation_points()
    expected = positive_root(energy_balance(alpha_s, 20.0, 20.0, slip=1.0, algebraic=True))
    for implicit, offset in ((False, 0.0), (True, THETA_FLOOR)):
        solver.theta.interpolate(fem.Expression(solver._algebraic_theta(implicit=implicit), points))
        got = solver.theta.x.array
        print(f"\nalpha_s {alpha_s}, implicit {implicit}: Theta {got.mean():.10e}, root {expected + offset:.10e}")
        np.testing.assert_allclose(got, expected + offset, rtol=1e-9)


# ----------------------------------------------------------------------------- momentum balance
def _uniform_theta(solver, value):
    solver.theta.x.array[:] = value
    return solver.theta


@pytest.mark.parametrize("frictional", FRICTIONAL_PRESSURES, ids=lambda fp: fp.effect)
@pytest.mark.parametrize("alpha_s", [0.3, 0.55, 0.6])
def test_solids_stress_of_the_momentum_balance(shear_strip, alpha_s, frictional):
    """tau_s from tfm.coupled_forms.solids_viscous_stress (what the solver's residual takes) for
    u_s = (2 (y - H/2), -c (y - H/2)), c = 1 1/s, at Theta 0.01: the domain means of tau_xy, tau_xx
    and tau_yy against mu_s gamma_dot, (lambda_s - 2/3 mu_s) tr D and 2 mu_s D_yy + (lambda_s - 2/3 mu_s) tr D,
    with mu_s = Syamlal-O'Brien + Schaeffer (above alpha_fr 0.5, with the frictional pressure's p_fr and
    I_2D of this flow + the documented STRAIN_RATE_FLOOR) + the documented SOLIDS_VISCOSITY_FLOOR alpha_s."""
    bundle, solver = shear_strip
    shear, compression, theta = 2.0, 1.0, 0.01
    u_s_field, _ = linear_flow(bundle.height, shear, compression)
    set_state(solver, alpha_s, u_s_field)
    _, u_s, _, alpha = ufl.split(solver.w)
    closures = dataclasses.replace(solver.params.closures, frictional_pressure=frictional)
    tau = solids_viscous_stress(closures, solver.c, alpha, _uniform_theta(solver, theta), u_s, u_s)
    area = bundle.width * bundle.height
    got = [integral(tau[i, j], bundle.mesh) / area for i, j in ((0, 1), (0, 0), (1, 1))]
    d_yy, trace = -compression, -compression
    i2d = 0.5 * (0.5 * shear ** 2 + compression ** 2 - trace ** 2 / 3.0)
    mu = mu_syamlal_obrien(alpha_s, theta) + SOLIDS_VISCOSITY_FLOOR * alpha_s
    if alpha_s > ALPHA_FR:
        mu += mu_schaeffer(frictional.effect, alpha_s, theta, i2d + STRAIN_RATE_FLOOR)
    bulk = (lambda_lun(alpha_s, theta) - 2.0 / 3.0 * mu) * trace
    expected = [mu * shear, bulk, 2.0 * mu * d_yy + bulk]
    print(f"\nalpha_s {alpha_s}: tau_xy, tau_xx, tau_yy {got}, expected {expected}")
    np.testing.assert_allclose(got, expected, rtol=1e-10)


@pytest.mark.parametrize("frictional", FRICTIONAL_PRESSURES, ids=lambda fp: fp.effect)
@pytest.mark.parametrize("alpha_s", [0.3, 0.55, 0.6])
def test_solids_pressure_of_the_momentum_balance(shear_strip, alpha_s, frictional):
    """P_s from tfm.coupled_forms.solids_pressure (the solver's residual) at Theta 0.01: Lun's kinetic-
    collisional p_s (g0 at the old alpha_s, here the same) plus, with the Johnson-Jackson frictional
    pressure, its 12.5 Pa at 0.55 and 1600 Pa at 0.6 (with based-ktgf the Lun p_s is that pressure,
    counted once)."""
    bundle, solver = shear_strip
    set_state(solver, alpha_s, lambda x: (0.0 * x[0], 0.0 * x[0]))
    alpha = ufl.split(solver.w)[3]
    alpha_n = ufl.split(solver.w_n)[3]
    closures = dataclasses.replace(solver.params.closures, frictional_pressure=frictional)
    p = solids_pressure(closures, solver.c, alpha, _uniform_theta(solver, 0.01), alpha_n)
    got = integral(p, bundle.mesh) / (bundle.width * bundle.height)
    expected = pressure_solids_total(frictional.effect, alpha_s, 0.01)
    print(f"\nalpha_s {alpha_s}: P_s {got:.10e} Pa, expected {expected:.10e} ({frictional.effect})")
    assert got == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("wall, alpha_s, theta", WALL_STATES)
def test_johnson_jackson_wall_shear_of_the_momentum_balance(walled_strips, wall, alpha_s, theta):
    """The solver's wall term (TFMSolver._wall_terms) for solids sliding at u_s = (0.5, 0) m/s along the
    strip's two walls (u_s . n = 0 there, so the normal penalty is zero), tested with v_s = (1, 0):
    the tangential force c_w u_slip over the two walls, c_w of Johnson & Jackson (1987) with a constant
    specularity or Li & Benyahia's (2012)."""
    bundle, solver = walled_strips(wall, False)
    speed = 0.5
    set_state(solver, alpha_s, lambda x: (speed + 0.0 * x[0], 0.0 * x[0]))
    _uniform_theta(solver, theta)
    vector = assemble_vector(fem.form(solver._wall_terms(solver.ds)))
    direction = fem.Function(solver.W)
    V, dofs = solver.W.sub(SOLIDS_VELOCITY).collapse()
    e_x = fem.Function(V)
    e_x.interpolate(lambda x: np.vstack([1.0 + 0.0 * x[0], 0.0 * x[0]]))
    direction.x.array[dofs] = e_x.x.array
    got = vector.dot(direction.vector)
    expected = WALL_SHEARS[wall](alpha_s, theta, speed) * speed * 2.0 * bundle.width
    print(f"\n{wall}, alpha_s {alpha_s}: wall force {got:.10e} N/m, expected {expected:.10e}")
    assert got == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("wall, alpha_s, theta", WALL_STATES)
def test_front_and_back_walls_of_the_momentum_balance(walled_strips, wall, alpha_s, theta):
    """The solids sink of the front and back walls the solver's residual takes
    (TFMSolver._front_back_coefficients, f_s = -k_s u_s): k_s = 2 c_w/D, the Johnson-Jackson (1987)
    shear of both walls over the scene's depth D = 15 mm, the solids slipping at |u_s| past them."""
    bundle, solver = walled_strips(wall, True)
    set_state(solver, alpha_s, lambda x: (0.5 + 0.0 * x[0], 0.0 * x[0]))
    _uniform_theta(solver, theta)
    k_s = solver._front_back_coefficients()[1]
    got = integral(k_s, bundle.mesh) / (bundle.width * bundle.height)
    expected = 2.0 * WALL_SHEARS[wall](alpha_s, theta, 0.5) / DEPTH
    print(f"\n{wall}, alpha_s {alpha_s}: k_s {got:.10e} kg/m3/s, expected {expected:.10e}")
    assert got == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("wall, alpha_s, theta", WALL_STATES)
def test_the_written_front_and_back_wall_shear_is_the_closures(walled_strips, wall, alpha_s, theta):
    """result.nc's front_back_wall_shear_z of the TFM (TFMSolver.viscosity_expressions): each wall's
    vertical shear on solids rising at 0.5 m/s, -c_w u_s,z with c_w of Johnson & Jackson (1987) (a
    constant specularity or Li & Benyahia's), the value the CFD-DEM's bead contacts are set beside."""
    bundle, solver = walled_strips(wall, True)
    set_state(solver, alpha_s, lambda x: (0.0 * x[0], 0.5 + 0.0 * x[0]))
    _uniform_theta(solver, theta)
    shear = solver.viscosity_expressions()["front_back_wall_shear_z"]
    got = integral(shear, bundle.mesh) / (bundle.width * bundle.height)
    expected = -WALL_SHEARS[wall](alpha_s, theta, 0.5) * 0.5
    print(f"\n{wall}, alpha_s {alpha_s}: wall shear {got:.10e} Pa, expected {expected:.10e}")
    assert got == pytest.approx(expected, rel=1e-10)
