"""The standard wall functions of the k-epsilon gas (coupling/turbulence/wall_function.py) against
hand values of the wall law (kappa = 0.41, E = 9.8; Launder & Spalding 1974), numpy and UFL alike,
and the refusals of a wall-function wall without the k-epsilon gas or in the TFM."""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from coupling.params import GasParams
from coupling.turbulence.params import GasKEpsilon
from coupling.turbulence.wall_function import Y_PLUS, shear_coefficient, u_plus, wall_epsilon
from meshes.parameter_fields import ParameterError
from studies.cli import main

C_MU = 0.09


def test_the_wall_law_by_hand():
    """u+ = y+ in the sublayer and ln(9.8 y+)/0.41 above; the two meet at Y_PLUS = 11.53, and u+ is
    continuous there."""
    assert u_plus(5.0) == pytest.approx(5.0)
    assert u_plus(100.0) == pytest.approx(math.log(980.0) / 0.41)
    assert math.log(9.8 * Y_PLUS) / 0.41 == pytest.approx(Y_PLUS, rel=1e-9) and Y_PLUS == pytest.approx(11.53, abs=0.01)
    assert u_plus(Y_PLUS * (1 - 1e-9)) == pytest.approx(u_plus(Y_PLUS * (1 + 1e-9)), rel=1e-6)


def test_shear_and_wall_epsilon_by_hand():
    """k = 0.68 m2/s2, y_p = 1.5 mm, air: u_tau = 0.09^(1/4) sqrt(k), y+ = y_p u_tau/nu, shear
    coefficient rho u_tau/u+, eps = u_tau^3/(0.41 y_p); in the sublayer the coefficient is mu/y_p."""
    rho, nu, k, y_p = 1.2, 1.5e-5, 0.68, 1.5e-3
    u_tau = C_MU ** 0.25 * math.sqrt(k)
    y_plus = y_p * u_tau / nu
    assert shear_coefficient(rho, k, nu, y_p, C_MU) == pytest.approx(rho * u_tau * 0.41 / math.log(9.8 * y_plus))
    assert wall_epsilon(k, y_p, C_MU) == pytest.approx(u_tau ** 3 / (0.41 * y_p))
    tiny_k = 1e-6   # y+ = 0.1: viscous sublayer
    assert shear_coefficient(rho, tiny_k, nu, y_p, C_MU) == pytest.approx(rho * nu / y_p)


def test_the_ufl_shear_coefficient_is_the_numpy_one():
    box = mesh.create_unit_square(MPI.COMM_SELF, 1, 1)
    k = fem.Constant(box, 0.68)
    value = fem.assemble_scalar(fem.form(shear_coefficient(1.2, k, 1.5e-5, 1.5e-3, C_MU) * ufl.dx))
    assert value == pytest.approx(float(shear_coefficient(1.2, np.float64(0.68), 1.5e-5, 1.5e-3, C_MU)))


def test_a_wall_function_wall_needs_the_k_epsilon_gas():
    with pytest.raises(ParameterError, match="wall"):
        GasParams(wall="wall-function")
    assert GasParams(wall="wall-function", turbulence=GasKEpsilon()).wall == "wall-function"


@pytest.mark.parametrize("extra, said", [
    ([], "needs the effect turbulence-k-epsilon"),
    (["--set", "effects.turbulence-k-epsilon.intensity=0.05"], "not available in the TFM"),
])
def test_the_scene_refuses_it_in_one_line(tmp_path, capsys, extra, said):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--set", "walls.gas=wall-function",
                 *extra]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("spoutbed: error: walls.gas: ") and said in err
    assert not out.exists()
