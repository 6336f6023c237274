"""Granular Couette flow between Johnson-Jackson walls through the coupled TFM solver, against the
fully developed 1D solution computed here by scipy (issue 14).

Solver: tfm/sheared_strip.py (what `spoutbed verify tfm.granular_couette` runs): the coupled step on a
strip periodic in x, N square cells across the gap H = 1 cm (about 5 bead diameters), walls moving at
-U/2 and +U/2 (U = 1 m/s) with the scene's Johnson-Jackson condition (specularity 0.4, e_w 0.9) on the
slip u_s - u_wall, mean alpha_s 0.3, the scene's closures with the transported Theta, no gravity, a
negligible gas, SUPG solids advection (consistent: zero in this flow), from rest to the steady state.

Reference: the boundary-value ODE of tfm/granular_couette_ode.py,

    mu_m du/dy = tau,   p_s(alpha, Theta) uniform,   d/dy(k dTheta/dy) + mu_s (du/dy)^2 - gamma = 0,
    int alpha dy = 0.3 H;   walls: mu_m du/dn = -c_w (u - u_wall),  k dTheta/dn = c_w (u - u_wall)^2 - D_w,

solved by scipy.integrate.solve_bvp with the closures of published_closures.py (the published formulas
written out in the tests, not tfm/closures): mu_s Syamlal, Rogers & O'Brien (1993), k Syamlal et al.
(1993), p_s, g0, gamma Lun et al. (1984), c_w and D_w Johnson & Jackson (1987); mu_m = mu_s +
SOLIDS_VISCOSITY_FLOOR alpha (the momentum's documented floor; the energy production has mu_s alone).

Tolerances, from the discretisation: the scheme is first order in h (likely because the wall terms take the
wall cell's alpha_s and Theta for their values at the wall; not isolated), measured orders 0.96-0.99 on N = 8..128 for every
field; the errors at N = 64 are 6.6e-5 (u/U), 1.0e-3 (Theta), 1.2e-4 (alpha_s), 5.3e-4 and 7.7e-4
(the wall's shear and normal stresses; the normal one is p_s), so the bounds are twice those; with the
first-order error removed (Richardson, 2 f_64 - f_32) the wall stresses, slip and mean Theta agree to
1e-5, bound 3e-5. Halving the specularity, the wall
shear coefficient, the viscosity, the conductivity or the dissipation moves these by 1e-2 to 1e-1
(docs/verification.md lists the mutants caught).
"""
import dataclasses
import math
from types import SimpleNamespace

import numpy as np
import pytest

from published_closures import (E_WALL, FRICTION_WALL, SPECULARITY, conductivity_syamlal, dissipation_lun,
                                mu_syamlal_obrien, pressure_lun, specularity_li_benyahia, wall_dissipation_jj,
                                wall_shear_jj, wall_shear_li_benyahia)
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params
from tfm.coupled_forms import SOLIDS_VISCOSITY_FLOOR
from tfm.granular_couette_ode import PublishedClosures, couette
from tfm.params import WallJohnsonJackson, WallJohnsonJacksonLiBenyahia
from tfm.sheared_strip import ShearedStrip
from tfm.verification import granular_couette

SCENE = dataclasses.replace(tfm_params(load_scene("zhao2008-slot")),
                            solids_wall=WallJohnsonJackson(specularity=SPECULARITY, restitution_wall=E_WALL))
"""The shipped scene's closures with seed 001's constant specularity at the walls."""
HEIGHT, SPEED, ALPHA = 0.01, 1.0, 0.3
CELLS = (16, 32, 64)

CLOSURES = SimpleNamespace(
    viscosity=mu_syamlal_obrien,
    momentum_viscosity=lambda a, theta: mu_syamlal_obrien(a, theta) + SOLIDS_VISCOSITY_FLOOR * a,
    conductivity=conductivity_syamlal, dissipation=dissipation_lun, pressure=pressure_lun,
    wall_shear=wall_shear_jj, wall_dissipation=wall_dissipation_jj)
"""The closures of the reference, from published_closures.py."""


@pytest.fixture(scope="module")
def reference():
    return couette(CLOSURES, HEIGHT, ALPHA, -SPEED / 2, SPEED / 2)


def steady_strip(cells, solids_wall=None, solids_advection="supg"):
    params = dataclasses.replace(SCENE, solids_wall=solids_wall or SCENE.solids_wall, solids_advection=solids_advection)
    strip = ShearedStrip(params, HEIGHT, cells, SPEED, ALPHA)
    strip.run()
    return strip


def scalars(strip):
    """Wall shear and normal stresses (Pa), slip at the upper wall (m/s), mean Theta (m2/s2)."""
    return np.array([strip.wall_shear_stress(), strip.wall_normal_stress(), SPEED / 2 - strip.profiles().u[-1],
                     strip.profiles().theta.mean()])


def reference_scalars(ref):
    """The same from the reference: tau, p_s (uniform, at the wall), slip, mean Theta (Gauss-Legendre)."""
    nodes, weights = np.polynomial.legendre.leggauss(64)
    mean_theta = 0.5 * np.dot(weights, ref.theta(0.5 * HEIGHT * (nodes + 1.0)))
    return np.array([ref.tau, pressure_lun(ref.alpha(HEIGHT), ref.theta(HEIGHT)), SPEED / 2 - ref.u(HEIGHT),
                     mean_theta])


def profile_errors(strip, ref):
    """Largest errors of u/U (nodes), Theta/max Theta and alpha_s/mean (cell centres), and of the wall
    shear and normal stresses (relative)."""
    pr = strip.profiles()
    theta = ref.theta(pr.y_cells)
    stresses = np.abs(scalars(strip)[:2] / reference_scalars(ref)[:2] - 1.0)
    return np.array([np.abs(pr.u - ref.u(pr.y_nodes)).max() / SPEED, np.abs(pr.theta - theta).max() / theta.max(),
                     np.abs(pr.alpha - ref.alpha(pr.y_cells)).max() / ALPHA, *stresses])


@pytest.fixture(scope="module")
def strips():
    return {n: steady_strip(n) for n in CELLS}


def test_the_reference_solves_its_problem(reference):
    """The BVP's solution, checked with the closures above: p_s uniform and the mean alpha_s 0.3 (the
    y momentum and the mass), the Johnson-Jackson shear c_w slip equal to tau at both walls, and tau
    unchanged (1e-9) by a 100 times looser solve_bvp tolerance."""
    y = np.linspace(0.0, HEIGHT, 201)
    a, theta, u = reference.alpha(y), reference.theta(y), reference.u(y)
    p = pressure_lun(a, theta)
    nodes, weights = np.polynomial.legendre.leggauss(64)
    mean_alpha = 0.5 * np.dot(weights, reference.alpha(0.5 * HEIGHT * (nodes + 1.0)))
    print(f"\ntau {reference.tau:.10f} Pa, slip {SPEED / 2 - u[-1]:.6f} m/s, Theta {theta.min():.6e}..{theta.max():.6e}, "
          f"alpha_s {a.min():.5f}..{a.max():.5f}, p_s {p.mean():.6f} Pa")
    assert np.ptp(p) <= 1e-8 * p.mean()
    assert mean_alpha == pytest.approx(ALPHA, rel=1e-10)
    assert wall_shear_jj(a[0], theta[0]) * (u[0] + SPEED / 2) == pytest.approx(reference.tau, rel=1e-8)
    assert wall_shear_jj(a[-1], theta[-1]) * (SPEED / 2 - u[-1]) == pytest.approx(reference.tau, rel=1e-8)
    # the walls shape the flow: slip 20 % of U/2, Theta 10 % and alpha_s 0.012 from wall to centre
    assert SPEED / 2 - u[-1] > 0.1 * SPEED / 2 and np.ptp(theta) > 0.05 * theta.mean() and np.ptp(a) > 0.005
    loose = couette(CLOSURES, HEIGHT, ALPHA, -SPEED / 2, SPEED / 2, tol=1e-7)
    assert loose.tau == pytest.approx(reference.tau, rel=1e-9)


def test_the_reference_closures_are_those_of_the_verify_case():
    """tfm.granular_couette_ode.PublishedClosures (the verify case's reference) against the formulas
    here, at three states."""
    published = PublishedClosures(viscosity_floor=SOLIDS_VISCOSITY_FLOOR)
    a, theta = np.array([0.1, 0.3, 0.45]), np.array([1e-3, 0.02, 0.3])
    for name in vars(CLOSURES):
        np.testing.assert_allclose(getattr(published, name)(a, theta), getattr(CLOSURES, name)(a, theta), rtol=1e-13)


def test_profiles_converge_to_the_reference_at_first_order(strips, reference):
    errors = {n: profile_errors(strips[n], reference) for n in CELLS}
    for n in CELLS:
        print(f"\nN {n}: largest errors u/U {errors[n][0]:.3e}, Theta {errors[n][1]:.3e}, alpha_s {errors[n][2]:.3e}, "
              f"wall stresses {errors[n][3]:.3e} (shear), {errors[n][4]:.3e} (normal); x variation "
              f"{strips[n].profiles().x_variation:.1e}", end="")
    orders = [np.log2(errors[c] / errors[f]) for c, f in zip(CELLS[:-1], CELLS[1:])]
    print("\norders", [np.round(o, 3) for o in orders])
    for o in orders:
        assert np.all(np.abs(o - 1.0) < 0.15), o
    assert np.all(errors[64] < [1.3e-4, 2e-3, 2.5e-4, 1.1e-3, 1.6e-3]), errors[64]
    assert all(strips[n].profiles().x_variation < 1e-7 for n in CELLS)  # fully developed
    for n in CELLS:  # the discrete y momentum: p_s the same in every cell
        pr = strips[n].profiles()
        assert np.ptp(pressure_lun(pr.alpha, pr.theta)) < 1e-9 * strips[n].wall_normal_stress()


def test_richardson_extrapolation_is_the_reference(strips, reference):
    """2 f_64 - f_32 of the wall shear and normal stresses, the wall slip and the mean Theta (first-order
    error removed; measured 6.6e-6, 9.1e-6, 7.1e-6, 7.8e-6)."""
    extrapolated = 2.0 * scalars(strips[64]) - scalars(strips[32])
    exact = reference_scalars(reference)
    print(f"\nextrapolated {extrapolated}, reference {exact}, relative {extrapolated / exact - 1}")
    np.testing.assert_allclose(extrapolated, exact, rtol=3e-5)


def test_a_halved_specularity_is_seen(reference):
    """The solver given phi' = 0.2 while the reference keeps the scene's 0.4 (published_closures): the
    wall shear stress at N = 32 is off by far more than the first-order bound (measured 1.1e-3 there)."""
    wall = dataclasses.replace(SCENE.solids_wall, specularity=SCENE.solids_wall.specularity / 2)
    error = profile_errors(steady_strip(32, solids_wall=wall), reference)
    print(f"\nphi' halved: errors u/U {error[0]:.3e}, Theta {error[1]:.3e}, alpha_s {error[2]:.3e}, stress {error[3]:.3e}")
    assert error[3] > 10 * 1.1e-3 and error[0] > 10 * 1.3e-4


def test_scene_upwind_viscosity_is_a_first_order_excess(reference):
    """The scene's solids advection, 'upwind-viscosity' (tfm.coupled_forms.UPWIND_VISCOSITY: isotropic
    0.25 alpha_s rho_s |u_s| h beside mu_s), stiffens the strip: the wall shear stress is 7.3 % and
    3.7 % above the reference at N = 16 and 32 (h = H/16, H/32), first order (it vanishes with h)."""
    got = {n: steady_strip(n, solids_advection="upwind-viscosity").wall_shear_stress() for n in (16, 32)}
    excess = {n: got[n] / reference.tau - 1.0 for n in got}
    print(f"\nupwind viscosity: wall stress +{excess[16]:.4f} (N 16), +{excess[32]:.4f} (N 32), order "
          f"{math.log2(excess[16] / excess[32]):.3f}")
    assert 0.05 < excess[16] < 0.1 and excess[32] > 0.0
    assert abs(math.log2(excess[16] / excess[32]) - 1.0) < 0.1


def test_verify_case_is_within_its_tolerances():
    records = granular_couette()
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records


@pytest.mark.parametrize("setting", ["wall_speed=0", "height=-0.01", "alpha_s=0.55", "specularity=2"])
def test_bad_input_is_one_line_and_exit_2(capsys, setting):
    from studies.cli import main
    assert main(["verify", "tfm.granular_couette", "--set", setting]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and setting in err[0] and setting.split("=")[0] in err[0].split(":", 3)[-1], err


# ----------------------------------------------------------------------------- Li & Benyahia's walls
def test_the_verify_case_reference_has_li_benyahia_specularity():
    """PublishedClosures(friction_wall=mu_w).wall_shear, the BVP's wall with Li & Benyahia's (2012)
    specularity, against the paper's formulas written out in published_closures.py, on both of its
    branches (slip ratio r from 0.03 to 30) and for a small friction (k = 7/2 mu_w (1 + e_w) <= 0.2, the
    analytic phi_0 = 2 k/(7 pi))."""
    a = np.full(6, 0.3)
    theta = np.array([1e-4, 1e-3, 1e-2, 0.1, 1e-2, 1e-3])
    slip = np.array([0.3, 0.1, 0.05, 0.01, 0.5, 1.0])
    for mu_w in (FRICTION_WALL, 0.02, 0.5):
        published = PublishedClosures(friction_wall=mu_w, e_wall=E_WALL)
        np.testing.assert_allclose(published.wall_shear(a, theta, slip),
                                   wall_shear_li_benyahia(a, theta, slip, mu_w=mu_w), rtol=1e-13)
    r = slip / np.sqrt(3.0 * theta)
    assert r.min() < 0.1 and r.max() > 10


def test_li_benyahia_specularity_is_continuous_and_coulomb_when_sliding():
    """Li & Benyahia's phi'(r) (published_closures.py) joins its branches with the same value and slope,
    and on the sliding branch the wall shear c_w |u_slip| no longer depends on the slip and grows as
    mu_w: Coulomb friction."""
    theta, a = 1e-2, 0.3
    k = 3.5 * FRICTION_WALL * (1.0 + E_WALL)
    r_star = 4.0 * k / (7.0 * math.sqrt(6.0 * math.pi) * specularity_li_benyahia(0.0, theta))
    slip_star = r_star * math.sqrt(3.0 * theta)
    left, right = specularity_li_benyahia(slip_star * (1 - 1e-7), theta), specularity_li_benyahia(slip_star * (1 + 1e-7), theta)
    assert right == pytest.approx(left, rel=1e-6)
    h = 1e-4 * slip_star
    slopes = [(specularity_li_benyahia(s + h, theta) - specularity_li_benyahia(s - h, theta)) / (2 * h)
              for s in (slip_star * 0.99, slip_star * 1.01)]
    assert slopes[1] == pytest.approx(slopes[0], rel=0.05)
    stresses = [wall_shear_li_benyahia(a, theta, s) * s for s in (2 * slip_star, 5 * slip_star)]
    assert stresses[1] == pytest.approx(stresses[0], rel=1e-12)
    doubled = wall_shear_li_benyahia(a, theta, 5 * slip_star * 2, mu_w=2 * FRICTION_WALL) * 5 * slip_star * 2
    assert doubled == pytest.approx(2 * stresses[0], rel=1e-12)


@pytest.fixture(scope="module")
def li_benyahia_reference():
    closures = SimpleNamespace(**{**vars(CLOSURES), "wall_shear": wall_shear_li_benyahia})
    return couette(closures, HEIGHT, ALPHA, -SPEED / 2, SPEED / 2)


@pytest.mark.validate
def test_li_benyahia_verify_case_is_within_its_tolerances(li_benyahia_reference):
    """spoutbed verify tfm.granular_couette --set friction_wall=0.2: the solver with Li & Benyahia's walls
    against the BVP with them (orders in h, Richardson extrapolation, errors at N 64; measured 2.7e-3 for
    the wall shear stress at N 64, 1.1e-4 for the worst Richardson); the BVP's slip ratio at the walls
    lies on the sliding branch, r > r* = 2.08."""
    records = granular_couette(friction_wall=FRICTION_WALL)
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records
    ref = li_benyahia_reference
    tau = [r for r in records if r["name"] == "wall shear stress, N 64"][0]
    assert tau["expected"] == pytest.approx(ref.tau, rel=1e-6)
    r = (SPEED / 2 - ref.u(HEIGHT)) / math.sqrt(3.0 * ref.theta(HEIGHT))
    assert r > 2.08


def test_the_published_wall_friction_gives_the_bvp_wall_shear(li_benyahia_reference):
    """`make test`'s share of the verify case above (`make validate`, about a minute): the solver with
    mu_w = 0.2 at N 32 has the BVP's wall shear stress within twice its discretisation error there
    (5.4e-3 measured), the bar the halved friction below fails by far."""
    wall = WallJohnsonJacksonLiBenyahia(friction_wall=FRICTION_WALL, restitution_wall=E_WALL)
    error = steady_strip(32, solids_wall=wall).wall_shear_stress() / li_benyahia_reference.tau - 1.0
    assert abs(error) < 2 * 5.4e-3, error


def test_a_halved_wall_friction_is_seen(li_benyahia_reference):
    """The solver given mu_w = 0.1 against the BVP with the 0.2 of published_closures: the wall shear
    stress at N 32 is off by far more than its discretisation error there (measured 5.4e-3)."""
    wall = WallJohnsonJacksonLiBenyahia(friction_wall=FRICTION_WALL / 2, restitution_wall=E_WALL)
    error = steady_strip(32, solids_wall=wall).wall_shear_stress() / li_benyahia_reference.tau - 1.0
    print(f"\nmu_w halved: wall shear stress {error:+.3e}")
    assert abs(error) > 10 * 5.4e-3
