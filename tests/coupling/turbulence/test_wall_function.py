"""The standard wall functions of the k-epsilon gas (coupling/turbulence/wall_function.py) against
hand values of the wall law (Pope's 2000 log law u+ = ln(y+)/0.41 + 5.2 above the viscous sublayer), numpy and UFL alike,
the refusal of a wall-function wall without the k-epsilon gas, and the wall functions through the
CFD-DEM gas in a developed turbulent channel (the TFM's: tests/tfm/test_gas_wall_function.py)."""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from coupling.params import GasParams
from coupling.turbulence.params import GasKEpsilon
from coupling.turbulence.wall_function import Y_PLUS, log_law_friction_velocity, shear_coefficient, u_plus
from coupling.turbulence.wall_function import wall_epsilon, wall_k
from meshes.parameter_fields import ParameterError
from studies.cli import main

C_MU = 0.09


def log_law(y_plus):
    """Pope's (2000, ch. 7.1) log law, kappa = 0.41 and B = 5.2."""
    return math.log(y_plus) / 0.41 + 5.2


def test_the_wall_law_by_hand():
    """u+ = y+ in the sublayer and ln(y+)/0.41 + 5.2 above; the two meet at Y_PLUS = 11.06, and u+ is
    continuous there."""
    assert u_plus(5.0) == pytest.approx(5.0)
    assert u_plus(100.0) == pytest.approx(math.log(100.0) / 0.41 + 5.2)
    assert log_law(Y_PLUS) == pytest.approx(Y_PLUS, rel=1e-9) and Y_PLUS == pytest.approx(11.06, abs=0.01)
    assert u_plus(Y_PLUS * (1 - 1e-9)) == pytest.approx(u_plus(Y_PLUS * (1 + 1e-9)), rel=1e-6)


def test_shear_and_wall_values_by_hand():
    """u_tau = 0.25 m/s, y_p = 1.5 mm, air: y+ = y_p u_tau/nu = 25, shear coefficient rho u_tau/u+ with
    u+ = ln(y+)/0.41 + 5.2, k = u_tau^2/0.09^(1/2), eps = u_tau^3/(0.41 y_p); in the sublayer the
    coefficient is mu/y_p."""
    rho, nu, u_tau, y_p = 1.2, 1.5e-5, 0.25, 1.5e-3
    y_plus = y_p * u_tau / nu
    assert shear_coefficient(rho, u_tau, nu, y_p) == pytest.approx(rho * u_tau / log_law(y_plus))
    assert wall_k(u_tau, C_MU) == pytest.approx(u_tau ** 2 / 0.3)
    assert wall_epsilon(u_tau, y_p) == pytest.approx(u_tau ** 3 / (0.41 * y_p))
    slow = 1e-3   # y+ = 0.1: viscous sublayer
    assert shear_coefficient(rho, slow, nu, y_p) == pytest.approx(rho * nu / y_p)


@pytest.mark.parametrize("u_tau", [1e-3, 0.05, 0.25, 0.477, 3.0])
def test_the_friction_velocity_solves_the_wall_law(u_tau):
    """The speed the wall law gives at y_p (u_tau y+ in the sublayer, u_tau (ln(y+)/0.41 + 5.2) above,
    y+ = y_p u_tau/nu: y+ 0.1 to 300) back to its u_tau, and its shear rho u_tau^2 with the
    coefficient of that u_tau."""
    rho, nu, y_p = 1.2, 1.5e-5, 1.5e-3
    y_plus = y_p * u_tau / nu
    speed = u_tau * (y_plus if y_plus < 11.06 else log_law(y_plus))
    found = float(log_law_friction_velocity(np.array([speed]), y_p, nu)[0])
    assert found == pytest.approx(u_tau, rel=1e-10)
    assert shear_coefficient(rho, found, nu, y_p) * speed == pytest.approx(rho * u_tau ** 2, rel=1e-9)


def test_the_friction_velocity_of_a_still_wall_is_zero():
    assert np.all(log_law_friction_velocity(np.zeros(3), 1e-3, 1.5e-5) == 0.0)


def test_the_ufl_shear_coefficient_is_the_numpy_one():
    box = mesh.create_unit_square(MPI.COMM_SELF, 1, 1)
    u_tau = fem.Constant(box, 0.25)
    value = fem.assemble_scalar(fem.form(shear_coefficient(1.2, u_tau, 1.5e-5, 1.5e-3) * ufl.dx))
    assert value == pytest.approx(float(shear_coefficient(1.2, np.float64(0.25), 1.5e-5, 1.5e-3)))


def test_a_wall_function_wall_needs_the_k_epsilon_gas():
    with pytest.raises(ParameterError, match="wall"):
        GasParams(wall="wall-function")
    assert GasParams(wall="wall-function", turbulence=GasKEpsilon()).wall == "wall-function"


@pytest.mark.parametrize("model", ["tfm", "dem"])
def test_the_scene_refuses_it_without_the_effect_in_one_line(tmp_path, capsys, model):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", model, "--out", str(out), "--set", "walls.gas=wall-function",
                 "--set", "effects.turbulence-k-epsilon=off"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("spoutbed: error: walls.gas: ")
    assert "needs the effect turbulence-k-epsilon" in err
    assert not out.exists()


@pytest.fixture(scope="module")
def channel():
    """The CFD-DEM gas in a plane channel of half height 50 mm, 300 half heights long, 8 x 150 cells,
    10 m/s, run to 3 s (two passes; coupling.verification_turbulence.channel_flow): developed over
    z/L = 0.6-0.8 (the pressure gradient of its two halves differs by 6e-4)."""
    from coupling.verification_turbulence import channel_flow
    return channel_flow(8, 150, 10.0, 0.05, 300.0, 3.0)


def test_the_channel_pressure_gradient_is_the_log_law_wall_shear(channel):
    """Developed flow: -h dp/dz = tau_w, with tau_w = rho u_tau^2 of Pope's log law at the gas speed
    of the wall's velocity nodes (solved here by scipy), y_p half the distance from the wall to the
    nearest interior velocity node. Within 1 % (measured 0.4 % on 2026-12-24)."""
    from scipy.optimize import brentq
    gas, h, rho, nu = channel, 0.05, 1.2, 1.8e-5 / 1.2
    length = 300.0 * h
    xu = gas.V.tabulate_dof_coordinates()[:gas.V.dofmap.index_map.size_local, :2]
    w = gas.u.x.array.reshape(-1, 2)[:, 1]
    interior = np.abs(xu[:, 0]) < h - 1e-9
    y_p = 0.5 * (h - np.abs(xu[interior, 0]).max())
    wall = ~interior & (xu[:, 1] > 0.6 * length) & (xu[:, 1] < 0.8 * length)
    u_tau = [brentq(lambda t: t * (math.log(y_p * t / nu) / 0.41 + 5.2) - abs(s), 1e-4, 10.0) for s in w[wall]]
    tau_w = rho * np.mean(np.square(u_tau))
    xp = gas.Q.tabulate_dof_coordinates()[:, :2]
    z = np.linspace(0.6, 0.8, 9) * length
    p = [gas.p.x.array[np.abs(xp[:, 1] - zz) < 0.5 * length / 150].mean() for zz in z]
    slope = np.polyfit(z, p, 1)[0]
    print(f"\nchannel: y_p {y_p * 1e3:.3f} mm, tau_w of the log law {tau_w:.5f} Pa, -h dp/dz {-h * slope:.5f} Pa")
    assert -h * slope == pytest.approx(tau_w, rel=0.01)


def test_the_channel_wall_nodes_carry_the_log_layer_k_and_epsilon(channel):
    """k = u_tau^2/C_mu^(1/2), eps = u_tau^3/(0.41 y_p) at the P1 wall nodes off the inlet, u_tau the
    wall law's at each node's speed (imposed at the last step's start, so compared with that u_tau)."""
    turbulence = channel.turbulence
    dofs, y_p = turbulence._wall_dofs, turbulence._wall_distance
    above_inlet = turbulence.k_eps.space.tabulate_dof_coordinates()[dofs, 1] > 1e-9
    u_tau = turbulence.friction_velocity.x.array[dofs][above_inlet]
    assert np.all(u_tau > 0.1)
    assert np.allclose(turbulence.k_eps.k.x.array[dofs][above_inlet], u_tau ** 2 / math.sqrt(C_MU), rtol=1e-9)
    assert np.allclose(turbulence.k_eps.eps.x.array[dofs][above_inlet], u_tau ** 3 / (0.41 * y_p[above_inlet]),
                       rtol=1e-9)
