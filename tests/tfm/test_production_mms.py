"""The production TFM step against its manufactured solution (tfm/production_mms.py).

Observed orders of the fields of `spoutbed verify tfm.production_mms` (P1-P1, PSPG, gas SUPG,
solids SUPG outside the dilute limit, the vertex-limited solids-fraction reconstruction, backward
Euler: zhao2008-slot's numerics): in space P1 velocities 2, DG0
solids fraction 1, PSPG pressure at least 1; in time 1. The gas velocity does not converge in time
on N = 16 (the difference between the dt and dt/2 solutions stays at 4.3e-3 from T/16 on, with
SUPG or the upwind viscosity alike): the PSPG parameter tau = alpha/(alpha rho/dt + beta + ...)
changes with dt (with tau free of dt, measured 2026-12-17, u_g converges at order 1.07 and p at
1.07; cf. Bochev, Gunzburger & Shadid 2004 on dt-dependent stabilisation). Strict xfail until the
production tau is changed; the dt-free parameter (numerics.tfm_pspg_tau = 'steady') is checked
below, where u_g converges.
"""
import pytest

from tfm.verification import production_mms


@pytest.fixture(scope="module")
def records():
    return {r["name"]: r for r in production_mms()}


@pytest.mark.parametrize("name", ["u_g order in h, N 16->32", "u_s order in h, N 16->32",
                                  "alpha_s order in h, N 16->32", "p order in h, N 16->32",
                                  "u_s order in dt, T/16->T/32", "alpha_s order in dt, T/16->T/32",
                                  "p order in dt, T/16->T/32"])
def test_observed_order(records, name):
    r = records[name]
    print(f"\n{name}: {r['measured']:.3f} (expected {r['expected']:g}); {r['note']}")
    assert r["rel_error"] <= r["tolerance"], r


@pytest.mark.xfail(strict=True, reason="the gas velocity does not converge in time on N = 16: the PSPG tau "
                   "depends on dt (docs/tfm.md)")
def test_gas_velocity_order_in_time(records):
    r = records["u_g order in dt, T/16->T/32"]
    assert r["rel_error"] <= r["tolerance"], r


@pytest.fixture(scope="module")
def steady_tau_records():
    return {r["name"]: r for r in production_mms(pspg_tau="steady")}


@pytest.mark.parametrize("name", ["u_g order in h, N 16->32", "u_s order in h, N 16->32", "p order in h, N 16->32",
                                  "u_g order in dt, T/16->T/32", "u_s order in dt, T/16->T/32",
                                  "alpha_s order in dt, T/16->T/32", "p order in dt, T/16->T/32"])
def test_observed_order_with_the_dt_free_pspg_parameter(steady_tau_records, name):
    """numerics.tfm_pspg_tau = 'steady' (2 alpha rho |u_g|/h in place of alpha rho/dt): every field,
    the gas velocity too, converges at order 1 in time (measured 2026-12-18: u_g 1.06, p 1.08) and
    the space orders hold (u_g 1.89, p 2.04)."""
    r = steady_tau_records[name]
    print(f"\n{name}: {r['measured']:.3f} (expected {r['expected']:g}); {r['note']}")
    assert r["rel_error"] <= r["tolerance"], r
