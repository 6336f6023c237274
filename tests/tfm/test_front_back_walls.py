"""Front and back walls of a pseudo-2D slot (tfm/front_back_walls.py) through the coupled solver.

Gas alone driven up a column whose side walls slip (so the in-plane flow is a plug) between front
and back walls D apart: in steady state the depth-averaged momentum balance is plane Poiseuille flow
between parallel plates, -dp/dz = 12 mu U / D^2 + rho_g g (Batchelor 1967, Sec. 4.2: the mean
velocity of pressure-driven flow between plates is U = -dp/dz D^2 / (12 mu)). The expected value
is computed here from that formula, not from the code.
"""
import numpy as np
import pytest
import ufl
from dolfinx import fem

from meshes import tags
from rectangles import rectangle_bundle
from tfm.params import Closures, Gas, GranularTemperatureAlgebraic, Inlet, TFMParams, TimeStepping, WallFreeSlip
from tfm.solver import TFMSolver


def _steady_pressure_drop(gap, element="P1-P1"):
    """(inlet-mean pressure, column height, U, mu, rho_g) after the gas column has relaxed."""
    width, height, U, mu, rho = 0.01, 0.05, 0.2, 1e-3, 1.0
    column = rectangle_bundle(width, height, 2, 10, inlet=True, outlet=True)
    params = TFMParams(closures=Closures(granular_temperature=GranularTemperatureAlgebraic()),
                       gas=Gas(rho_g=rho, mu_g=mu), solids_wall=WallFreeSlip(), inlet=Inlet(velocity=U),
                       time=TimeStepping(dt=2e-3, t_end=1.0), initial_alpha_s=0.0, bed_height=1e-3,
                       element=element, front_back_gap=gap)
    solver = TFMSolver(column.mesh, column.facet_tags, params, gas_wall_slip=True)
    solver.patch_bed()
    for _ in range(40):   # relaxation time rho D^2/(12 mu) = 8.3e-3 s at D = 1 cm: 80 of them
        solver.step()
    p = ufl.split(solver.w_n)[2]
    area = fem.assemble_scalar(fem.form(1.0 * solver.ds(tags.INLET)))
    return fem.assemble_scalar(fem.form(p * solver.ds(tags.INLET))) / area, height, U, mu, rho, params.gravity


@pytest.mark.parametrize("gap", [0.01, 0.02])
def test_gas_between_front_and_back_walls_is_plane_poiseuille(gap):
    dp, height, U, mu, rho, g = _steady_pressure_drop(gap)
    expected = (12.0 * mu * U / gap ** 2 + rho * g) * height
    print(f"\nD = {gap} m: inlet pressure {dp:.6f} Pa, plane Poiseuille + gas column {expected:.6f} Pa")
    assert dp == pytest.approx(expected, rel=1e-3)


def test_no_front_back_walls_leaves_the_gas_column_only():
    dp, height, U, mu, rho, g = _steady_pressure_drop(None)
    assert dp == pytest.approx(rho * g * height, rel=1e-3)
