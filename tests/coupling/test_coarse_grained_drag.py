"""Coarse-grained CFD-DEM (dem.coarse_graining in coupling.momentum_exchange): the drag on a parcel
is s^3 times the drag of one particle at the particle's diameter and Reynolds number, a single
parcel settles at one particle's terminal velocity, and s = 1 is bit for bit the effect off."""
import math

import numpy as np
import pytest

from coupling.momentum_exchange import DragExchange
from coupling.params import CouplingParams
from coupling.verification import settling_sphere, terminal_velocity
from meshes.parameter_fields import ParameterError

RHO_G, MU_G = 1.225, 1.7894e-5


def _coefficients(factor, radius, eps, slip, drag="drag-ergun"):
    """K (kg/s) of one body of ``radius`` in a cell with gas at rest, moving down at ``slip``."""
    ex = DragExchange(drag, "A", np.array([1.0]), RHO_G, MU_G, coarse_graining=factor)
    cells, u = np.zeros(1, dtype=np.int64), np.zeros((1, 2))
    v = np.array([[0.0, 0.0, -slip]])
    return ex.coefficients(cells, np.array([eps]), u, v, np.array([radius]))[0]


@pytest.mark.parametrize("s", [2.0, 3.0])
def test_drag_per_parcel_is_s_cubed_the_particles(s):
    """Ergun by hand at the particle's d: beta = 150 (1-e)^2 mu/(e d^2) + 1.75 (1-e) rho |u|/d,
    K = beta V/(1 - e); a parcel of s d takes s^3 that (1e-12), not the Ergun of s d; also for the
    Reynolds-dependent Wen-Yu law against the particle's own coefficient."""
    d, eps, slip = 1e-3, 0.45, 0.4
    beta = 150 * (1 - eps) ** 2 * MU_G / (eps * d ** 2) + 1.75 * (1 - eps) * RHO_G * slip / d
    by_hand = beta * math.pi / 6 * d ** 3 / (1 - eps)
    assert _coefficients(None, 0.5 * d, eps, slip) == pytest.approx(by_hand, rel=1e-12)
    assert _coefficients(s, 0.5 * s * d, eps, slip) == pytest.approx(s ** 3 * by_hand, rel=1e-12)
    assert _coefficients(None, 0.5 * s * d, eps, slip) != pytest.approx(s ** 3 * by_hand, rel=1e-3)
    one = _coefficients(None, 0.5 * d, 0.9, 2.0, "drag-wen-yu")
    assert _coefficients(s, 0.5 * s * d, 0.9, 2.0, "drag-wen-yu") == pytest.approx(s ** 3 * one, rel=1e-12)


def test_s_one_coefficients_are_bit_identical():
    rng = np.random.default_rng(2)
    n = 50
    args = (np.zeros(n, dtype=np.int64), rng.uniform(0.35, 0.99, n), rng.normal(0, 1, (1, 2)),
            rng.normal(0, 1, (n, 3)), rng.uniform(1e-4, 2e-3, n))
    off = DragExchange("drag-gidaspow", "B", np.array([1e-6]), RHO_G, MU_G).coefficients(*args)
    on = DragExchange("drag-gidaspow", "B", np.array([1e-6]), RHO_G, MU_G, coarse_graining=1.0).coefficients(*args)
    assert np.array_equal(off, on)


def test_factor_is_checked_by_the_coupling_params():
    with pytest.raises(ParameterError) as err:
        CouplingParams(coarse_graining=0.9)
    assert err.value.field == "factor"


@pytest.fixture(scope="module")
def settled():
    """The settling sphere of 100 um, off and as a parcel of s = 1 and s = 3."""
    return {s: settling_sphere(100e-6, 2500.0, "drag-wen-yu", coarse_graining=s) for s in (None, 1.0, 3.0)}


def test_single_parcel_settles_at_one_particles_terminal_velocity(settled):
    """A parcel of 300 um (s = 3) falls at the terminal velocity of one 100 um particle at its void
    fraction (2 %), which is 0.3 of a 300 um sphere's own."""
    loop, particles, _ = settled[3.0]
    eps = float(loop.eps_p[0])
    v_one = terminal_velocity("drag-wen-yu", eps, 100e-6, 2500.0, RHO_G, MU_G)
    assert -particles.v[0, 2] == pytest.approx(v_one, rel=0.02)
    assert v_one < 0.5 * terminal_velocity("drag-wen-yu", eps, 300e-6, 2500.0, RHO_G, MU_G)


def test_settling_at_s_one_is_bit_identical_to_the_effect_off(settled):
    (l0, p0, _), (l1, p1, _) = settled[None], settled[1.0]
    assert np.array_equal(p0.x, p1.x) and np.array_equal(p0.v, p1.v)
    assert np.array_equal(l0.gas.u.x.array, l1.gas.u.x.array) and np.array_equal(l0.gas.p.x.array, l1.gas.p.x.array)


def test_staircase_of_the_fluidisation_case():
    """coupling.verification_coarse_graining's inlet staircase: still gas while the bed settles, then each
    level after a 0.02 s ramp, held; the averaging windows start after the ramps."""
    from coupling.boundary.inlet_schedule import check_schedule
    from coupling.verification_coarse_graining import _staircase
    points, windows = _staircase((0.5, 1.5), (0.1, 0.5), settle=0.25)
    assert points == ((0.0, 0.0), (0.25, 0.0), (0.27, 0.5), (0.35, 0.5), (0.37, 1.5), (0.85, 1.5))
    assert windows == [(0.27, 0.35), (0.37, 0.85)]
    assert check_schedule(points) == ""
