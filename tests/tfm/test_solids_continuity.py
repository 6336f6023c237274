"""DG0 upwind solids continuity: mass in a closed box conserved, 0 <= alpha_s <= alpha_max.

A patched bed (alpha_s = 0.65 below y = 0.4, empty above) is stirred for 1000 steps by a rotating,
divergence-free velocity with no penetration at the walls: u = curl psi_h, psi_h the CG2 interpolant
of sin^2(pi x) sin^2(pi y) (zero on the walls, so u.n = 0 there and every cell's fluxes sum to zero).
"""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem, mesh
from mpi4py import MPI

from tfm.solids_continuity import SolidsContinuity

ALPHA_MAX = 0.65


@pytest.fixture(scope="module")
def box():
    m = mesh.create_unit_square(MPI.COMM_WORLD, 16, 16)
    psi = fem.Function(fem.FunctionSpace(m, ("CG", 2)))
    psi.interpolate(lambda x: np.sin(np.pi * x[0]) ** 2 * np.sin(np.pi * x[1]) ** 2 / np.pi)
    u = ufl.as_vector((psi.dx(1), -psi.dx(0)))
    alpha = fem.Function(fem.FunctionSpace(m, ("DG", 0)))
    return m, u, alpha


def test_mass_conserved_and_bounded_over_1000_steps(box):
    m, u, alpha = box
    alpha.interpolate(lambda x: np.where(x[1] < 0.4, ALPHA_MAX, 0.0))
    initial = alpha.x.array.copy()
    transport = SolidsContinuity(alpha, u)
    total = fem.form(alpha * ufl.dx)
    mass0 = fem.assemble_scalar(total)
    dt = 0.9 / transport.courant(1.0)  # Courant number 0.9
    assert transport.courant(dt) == pytest.approx(0.9)
    lo, hi, excess = 1.0, 0.0, 0.0
    for _ in range(1000):
        excess = max(excess, transport.step(dt, upper=ALPHA_MAX))
        lo, hi = min(lo, alpha.x.array.min()), max(hi, alpha.x.array.max())
    drift = abs(fem.assemble_scalar(total) - mass0) / mass0
    print(f"\nDG0 upwind, 1000 steps at Courant 0.9 (t = {1000 * dt:.3f}): relative mass drift {drift:.2e}, "
          f"alpha_s in [{lo:.3e}, {hi:.16f}], largest round-off excursion reset {excess:.1e}")
    assert excess < 1e-13
    assert drift < 1e-10
    assert lo >= 0.0 and hi <= ALPHA_MAX
    moved = np.mean(np.abs(alpha.x.array - initial) > 0.05)
    print(f"cells changed by more than 0.05: {moved:.0%}")
    assert moved > 0.5  # the bed was stirred, not left in place


def test_settling_flow_moves_solids_down_and_keeps_mass(box):
    """A uniform downward velocity with a closed floor: solids pile up at the bottom; total volume kept
    (the bound alpha_max is the momentum equation's job there, so only alpha_s >= 0 is checked)."""
    m, _, alpha = box
    x = ufl.SpatialCoordinate(m)
    u = ufl.as_vector((0.0 * x[0], -0.1 * ufl.sin(math.pi * x[1])))  # zero at floor and lid
    alpha.interpolate(lambda X: np.where(X[1] > 0.5, 0.3, 0.0))
    transport = SolidsContinuity(alpha, u)
    total = fem.form(alpha * ufl.dx)
    mass0 = fem.assemble_scalar(total)
    centre = fem.form(alpha * x[1] * ufl.dx)
    y0 = fem.assemble_scalar(centre) / mass0
    dt = 0.5 / transport.courant(1.0)
    for _ in range(200):
        transport.step(dt)
        assert alpha.x.array.min() >= 0.0
    assert abs(fem.assemble_scalar(total) - mass0) / mass0 < 1e-12
    assert fem.assemble_scalar(centre) / mass0 < y0 - 0.1
