"""Kinetic-theory closures against hand-computed values.

The states S1-S3 and the values are tfm.verification.CLOSURE_STATES / CLOSURE_CHECKS (what
`spoutbed verify tfm.closures` runs); each check's ``hand`` text shows the working for S1.
Glass beads of seed 001: rho_s 2380 kg/m3, d 2.03 mm, e 0.9, alpha_max 0.65, alpha_fr 0.5, phi 28.5 deg.
"""
import math

import numpy as np
import pytest

from coupling.fem.cellwise import CellwiseFields
from tfm.closures import granular_viscosity, radial_distribution
from tfm.verification import CLOSURE_CHECKS, ClosureStates, closure_values, closures


@pytest.fixture(scope="module")
def s():
    return ClosureStates()


@pytest.mark.parametrize("check", CLOSURE_CHECKS, ids=[c["name"] for c in CLOSURE_CHECKS])
def test_closure_against_hand_computed_values(s, check):
    np.testing.assert_allclose(closure_values(s, check), check["expected"], rtol=check["rtol"], atol=0.0)


def test_verify_case_has_one_record_per_closure_within_tolerance():
    records = closures()
    assert len(records) == len(CLOSURE_CHECKS)
    assert all(r["rel_error"] <= r["tolerance"] for r in records), records


def test_radial_distribution_capped_and_clipped(s):
    """At and beyond alpha_max g0 is 1/(1 - (1 - 1e-3)^(1/3)) = 2999.5; at alpha_s < 0 it is 1."""
    f = s.cells.compile(s.g0)
    capped = 1.0 / (1.0 - (1.0 - 1e-3) ** (1.0 / 3.0))
    np.testing.assert_allclose(f(alpha_s=[0.65, 0.9, -0.01]), [capped, capped, 1.0], rtol=1e-12)


def test_gidaspow_viscosity_dilute_limit_is_chapman_enskog():
    """alpha_s -> 0, g0 -> 1, e = 1: mu_s -> 5 sqrt(pi)/96 rho_s d sqrt(Theta) (kinetic theory of gases)."""
    c = CellwiseFields(1, ["alpha_s"])
    g0 = radial_distribution.radial_distribution_lun(c["alpha_s"], 0.65)
    mu = granular_viscosity.viscosity_gidaspow(c["alpha_s"], 2380.0, 2e-3, 0.04, 1.0, g0)
    value = c.compile(mu)(alpha_s=1e-12)[0]
    # g0(1e-12) = 1 + (1e-12/0.65)^(1/3) + ... = 1.000115, hence 2e-4
    assert value == pytest.approx(5.0 * math.sqrt(math.pi) / 96.0 * 2380.0 * 2e-3 * 0.2, rel=2e-4)
