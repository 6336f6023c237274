"""Homogeneous simple shear through the coupled TFM solver against its closed form (issue 14).

The set-up is tfm/sheared_strip.py (what `spoutbed verify tfm.homogeneous_shear` runs): the solver on
a strip periodic in x, 4 square cells across the gap H, no-slip walls moving at -U/2 and +U/2 (both
phases), uniform alpha_s, no gravity, a negligible gas, the scene's closures with the transported Theta,
from rest to the steady state. No-slip walls carry no energy flux, so the steady state is uniform:
u = gamma_dot (y - H/2) with gamma_dot = U/H, and production = dissipation,

    mu_s(Theta) gamma_dot^2 = gamma(Theta)  ->  Theta = mu_s(alpha_s, 1) gamma_dot^2 / gamma(alpha_s, 1)

(mu_s ~ sqrt(Theta), Syamlal, Rogers & O'Brien 1993; gamma ~ Theta^(3/2), Lun et al. 1984: the
formulas of published_closures.py, not tfm/closures), with the upper wall's shear stress
(mu_s(Theta) + SOLIDS_VISCOSITY_FLOOR alpha_s) gamma_dot (the momentum's documented floor) and its
normal stress p_s(alpha_s, Theta) = alpha_s rho_s Theta [1 + 2 (1 + e) alpha_s g0] (Lun et al. 1984).
The discrete state is exact (linear u, uniform cell values), so the tolerance is 1e-9 (measured 1e-11:
what is left is the exchange 3 beta Theta with the negligible gas).

The algebraic Theta (Syamlal et al. 1993; the same balance when tr D = 0) has the same uniform state,
but does not hold it: a perturbation of alpha_s grows with it and decays with the transported Theta,
whose conduction evens Theta out (from rest, the algebraic strip ends with its solids in the centre).
"""
import dataclasses

import numpy as np
import pytest

from published_closures import dissipation_lun, mu_syamlal_obrien, pressure_lun
from studies.scene.scene import load_scene
from studies.scene.tfm_params import tfm_params
from tfm.coupled_forms import SOLIDS_VISCOSITY_FLOOR
from tfm.params import GranularTemperatureAlgebraic, WallNoSlip
from tfm.sheared_strip import ShearedStrip
from tfm.verification import homogeneous_shear

SCENE = tfm_params(load_scene("zhao2008-slot"))
HEIGHT, CELLS = 0.01, 4


def strip(alpha_s, shear_rate, granular_temperature=None):
    """The scene's closures (its transported Theta unless given), no-slip walls, SUPG solids advection
    (consistent, zero in this flow; the scene's upwind viscosity 0.25 alpha_s rho_s |u| h would vary
    across the gap with |u|)."""
    closures = SCENE.closures if granular_temperature is None else dataclasses.replace(
        SCENE.closures, granular_temperature=granular_temperature)
    params = dataclasses.replace(SCENE, closures=closures, solids_wall=WallNoSlip(), solids_advection="supg")
    return ShearedStrip(params, HEIGHT, CELLS, shear_rate * HEIGHT, alpha_s)


def closed_form_theta(alpha_s, shear_rate):
    return mu_syamlal_obrien(alpha_s, 1.0) * shear_rate ** 2 / dissipation_lun(alpha_s, 1.0)


@pytest.mark.parametrize("alpha_s, shear_rate", [(0.3, 100.0), (0.45, 200.0)])
def test_steady_state_is_the_closed_form(alpha_s, shear_rate):
    sheared = strip(alpha_s, shear_rate)
    steps = sheared.run()
    pr = sheared.profiles()
    theta = closed_form_theta(alpha_s, shear_rate)
    tau = (mu_syamlal_obrien(alpha_s, theta) + SOLIDS_VISCOSITY_FLOOR * alpha_s) * shear_rate
    got = sheared.wall_shear_stress()
    print(f"\nalpha_s {alpha_s}, {shear_rate} 1/s, {steps} steps: Theta {pr.theta.mean():.12e} (closed form "
          f"{theta:.12e}), wall stress {got:.10f} Pa ({tau:.10f}), x variation {pr.x_variation:.1e}")
    assert np.ptp(pr.theta) <= 1e-9 * theta and np.ptp(pr.alpha) <= 1e-9   # measured 9e-11, 1e-16
    assert np.abs(pr.u - shear_rate * (pr.y_nodes - HEIGHT / 2)).max() <= 1e-9 * shear_rate * HEIGHT  # 2e-11
    assert pr.x_variation <= 1e-10
    assert pr.theta.mean() == pytest.approx(theta, rel=1e-9)
    assert got == pytest.approx(tau, rel=1e-9)
    assert sheared.wall_normal_stress() == pytest.approx(pressure_lun(alpha_s, theta), rel=1e-9)


def _perturbation_growth(granular_temperature, steps=300, amplitude=1e-3):
    """max |alpha_s - 0.3| after ``steps`` steps from the uniform shear state at 100 1/s with
    alpha_s = 0.3 + amplitude cos(pi y/H) (the cell centres' cosines sum to 0: same solids), over amplitude."""
    theta = closed_form_theta(0.3, 100.0)
    sheared = strip(0.3, 100.0, granular_temperature)
    sheared.start_uniform_shear(None if granular_temperature is not None else theta)
    sheared.solver.set_alpha(lambda x: 0.3 + amplitude * np.cos(np.pi * x[1] / HEIGHT))
    for _ in range(steps):
        sheared.solver.step()
    return np.abs(sheared.profiles().alpha - 0.3).max() / amplitude


def test_algebraic_theta_has_the_same_uniform_state():
    """One step from the uniform shear state, the solver's algebraic Theta is the closed form."""
    sheared = strip(0.3, 100.0, GranularTemperatureAlgebraic())
    sheared.start_uniform_shear()
    sheared.solver.step()
    assert sheared.profiles().theta == pytest.approx(closed_form_theta(0.3, 100.0), rel=1e-9)


def test_uniform_state_holds_with_the_transported_theta_only():
    """Over 300 steps (0.6 s) a perturbation 1e-3 cos(pi y/H) of alpha_s decays with the transported
    Theta (measured: to 1.5e-4 of itself) and grows with the algebraic one (5.8 times)."""
    transported, algebraic = _perturbation_growth(None), _perturbation_growth(GranularTemperatureAlgebraic())
    print(f"\nperturbation after 0.6 s: transported x{transported:.3g}, algebraic x{algebraic:.3g}")
    assert transported < 0.1
    assert algebraic > 3.0


def test_verify_case_is_within_its_tolerances():
    records = homogeneous_shear()
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records


@pytest.mark.parametrize("setting", ["shear_rate=-5", "cells=0", "cells=2.5", "alpha_s=0"])
def test_bad_input_is_one_line_and_exit_2(capsys, setting):
    from studies.cli import main
    assert main(["verify", "tfm.homogeneous_shear", "--set", setting]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and setting in err[0] and setting.split("=")[0] in err[0].split(":", 3)[-1], err
