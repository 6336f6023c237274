"""The plane jet case of coupling/verification_turbulence.py: its profile reader on a profile whose
half width, centreline speed and momentum flux are known, and (`make validate`: one to two minutes)
the case itself on its coarser mesh: the k-epsilon gas of coupling.gas_vans spreads the jet at the
measured rate and decays it as the self-similar jet does."""
import math

import numpy as np
import pytest

from coupling.verification_turbulence import jet_rows, k_epsilon_plane_jet


def test_jet_rows_of_a_gaussian_profile():
    """w = U0 exp(-ln 2 (x/b)^2) on a fine row: y_1/2 = b, U_0 = w(0), int_0^inf w^2 dx = U0^2 b
    sqrt(pi/(8 ln 2)) (the half of the integral of a Gaussian)."""
    slot, b, u0 = 0.01, 0.023, 3.0
    x = np.linspace(0.0, 0.3, 3001)
    coords = np.column_stack([np.concatenate([x, x]), np.concatenate([np.full(x.size, 0.2), np.full(x.size, 0.4)])])
    w = np.concatenate([u0 * np.exp(-math.log(2.0) * (x / b) ** 2), np.zeros(x.size)])
    (z, centre, half, flux), = jet_rows(coords, w, slot, [20.0])
    assert z == pytest.approx(0.2) and centre == pytest.approx(u0)
    assert half == pytest.approx(b, rel=1e-4)
    assert flux == pytest.approx(u0 ** 2 * b * math.sqrt(math.pi / (8.0 * math.log(2.0))), rel=1e-5)


@pytest.mark.validate
def test_the_plane_jet_spreads_and_decays_as_measured_on_the_coarse_mesh():
    """20 x 40 half plane to 0.4 s: spreading rate within 15 % of the measured 0.10 (0.1016 on
    2026-12-23) and centreline decay exponent within 10 % of -1/2 (half C_mu gives a spreading
    rate outside: see docs/turbulence.md)."""
    records = {r["name"]: r for r in k_epsilon_plane_jet(meshes=((20, 40),))}
    for name in ("plane jet spreading rate d y_1/2/dz", "plane jet centreline decay exponent"):
        r = records[name]
        assert r["rel_error"] <= r["tolerance"], r
