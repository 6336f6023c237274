"""Spouted-bed correlations of coupling/closures/fluidisation.py against the published formulas,
worked by hand."""
import pytest

from coupling.closures.fluidisation import mcnab_spout_diameter


def test_mcnab_spout_diameter_by_hand():
    """McNab (1972), D_s = 2.0 G^0.49 D_c^0.68 / rho_b^0.41 (SI). The conical scene: air 1.2 kg/m3 at
    40 m/s through 19 mm into a 152 mm column, G = 1.2 x 40 x (19/152)^2 = 0.75 kg/(m2 s); glass
    2500 kg/m3 at 0.6, rho_b = 1500 kg/m3: 0.75^0.49 = 0.8685, 0.152^0.68 = 0.2776,
    1500^0.41 = 20.05, D_s = 2 x 0.8685 x 0.2776 / 20.05 = 0.02405 m."""
    g = 1.2 * 40.0 * (0.019 / 0.152) ** 2
    assert g == pytest.approx(0.75, rel=1e-12)
    assert mcnab_spout_diameter(g, 0.152, 1500.0) == pytest.approx(0.02405, rel=2e-3)
    # the exponents: doubling each input scales D_s by 2^0.49, 2^0.68 and 2^-0.41
    base = mcnab_spout_diameter(g, 0.152, 1500.0)
    assert mcnab_spout_diameter(2 * g, 0.152, 1500.0) / base == pytest.approx(2 ** 0.49, rel=1e-12)
    assert mcnab_spout_diameter(g, 0.304, 1500.0) / base == pytest.approx(2 ** 0.68, rel=1e-12)
    assert mcnab_spout_diameter(g, 0.152, 3000.0) / base == pytest.approx(2 ** -0.41, rel=1e-12)
