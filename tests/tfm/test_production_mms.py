"""The production TFM step against its manufactured solution (tfm/production_mms.py).

Observed orders of the fields of `spoutbed verify tfm.production_mms` (P1-P1, PSPG with the dt-free
parameter, gas SUPG, solids SUPG outside the dilute limit, the vertex-limited solids-fraction
reconstruction, the skew-symmetric solids convection, backward Euler: zhao2008-slot's numerics): in space P1 velocities 2, DG0 solids
fraction 1, PSPG pressure at least 1; in time every field 1.

With the PSPG parameter that holds alpha rho/dt (numerics.tfm_pspg_tau = 'transient', the default of
the scenes that do not choose) the gas velocity does not converge in time on N = 16 (the difference
between the dt and dt/2 solutions stays at 4.3e-3 from T/16 on): tau changes with dt (cf. Bochev,
Gunzburger & Shadid 2004 on dt-dependent stabilisation). That failure is kept as a strict xfail, so
the test notices if it ever changes.
"""
import pytest

from tfm.verification import production_mms


@pytest.fixture(scope="module")
def records():
    return {r["name"]: r for r in production_mms()}


@pytest.mark.parametrize("name", ["u_g order in h, N 16->32", "u_s order in h, N 16->32",
                                  "alpha_s order in h, N 16->32", "p order in h, N 16->32",
                                  "u_g order in dt, T/16->T/32", "u_s order in dt, T/16->T/32",
                                  "alpha_s order in dt, T/16->T/32", "p order in dt, T/16->T/32"])
def test_observed_order(records, name):
    """numerics.tfm_pspg_tau = 'steady' (2 alpha rho |u_g|/h in place of alpha rho/dt), zhao2008-slot's
    choice: every field converges at order 1 in time (measured 2026-12-18: u_g 1.06, u_s 1.10,
    alpha_s 1.02, p 1.08) and the space orders hold (u_g 1.89, u_s 1.99, p 2.04); with the
    skew-symmetric solids convection (2026-12-25) 1.055, 1.096, 1.018, 1.074 in time and 1.894,
    1.990, 2.044 in space."""
    r = records[name]
    print(f"\n{name}: {r['measured']:.3f} (expected {r['expected']:g}); {r['note']}")
    assert r["rel_error"] <= r["tolerance"], r


@pytest.fixture(scope="module")
def transient_tau_records():
    return {r["name"]: r for r in production_mms(pspg_tau="transient")}


@pytest.mark.parametrize("name", ["u_s order in h, N 16->32", "alpha_s order in h, N 16->32",
                                  "u_s order in dt, T/16->T/32", "alpha_s order in dt, T/16->T/32"])
def test_observed_order_with_the_transient_pspg_parameter(transient_tau_records, name):
    r = transient_tau_records[name]
    assert r["rel_error"] <= r["tolerance"], r


@pytest.mark.xfail(strict=True, reason="with the transient PSPG parameter the gas velocity does not converge "
                   "in time on N = 16: tau depends on dt (docs/tfm.md)")
def test_gas_velocity_order_in_time_with_the_transient_pspg_parameter(transient_tau_records):
    r = transient_tau_records["u_g order in dt, T/16->T/32"]
    assert r["rel_error"] <= r["tolerance"], r


@pytest.fixture(scope="module")
def axisymmetric_records():
    from tfm.verification import production_mms_axisymmetric
    return {r["name"]: r for r in production_mms_axisymmetric()}


@pytest.mark.parametrize("name", ["u_g order in h, N 32->64", "u_s order in h, N 32->64",
                                  "alpha_s order in h, N 32->64", "p order in h, N 32->64",
                                  "u_g order in dt, T/16->T/32", "u_s order in dt, T/16->T/32",
                                  "alpha_s order in dt, T/16->T/32", "p order in dt, T/16->T/32"])
def test_observed_order_axisymmetric(axisymmetric_records, name):
    """The same step in the (r, z) half plane (tfm/form_geometry.py: hoop stresses, 2 pi r weights,
    u_r = 0 on the axis), its sources from the cylindrical operators typed in tfm/production_mms.py
    (measured 2026-12-24: u_g 1.92, u_s 2.00, alpha_s 1.00, p 2.18 in h on N 32 -> 64; 1.05, 1.10,
    1.00, 1.13 in dt). Halving the hoop strain u_r/r in tfm/form_geometry.py fails u_g, u_s and p in h
    (0.84, -0.11, -0.04)."""
    r = axisymmetric_records[name]
    print(f"\n{name}: {r['measured']:.3f} (expected {r['expected']:g}); {r['note']}")
    assert r["rel_error"] <= r["tolerance"], r
