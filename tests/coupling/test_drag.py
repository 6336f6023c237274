"""Drag laws: hand-computed values, UFL and numba from one definition, the Gidaspow switch, Ergun.

Hand computations use the laws in the form the sources print them (C_D, then beta with the slip),
not the C_D Re form of coupling/closures/drag.py, so they also check that rearrangement. States:
A: alpha_g 0.50, slip 1.00 m/s, d 2.03 mm, air (1.225 kg/m3, 1.7894e-5 Pa s): Re = 138.971
B: alpha_g 0.85, slip 5.00 m/s, d 2.03 mm, air: Re = 694.856
C: alpha_g 0.95, slip 26.68 m/s, d 1.00 mm, air: Re = 1826.48 (C_D = 0.44 branch)
D: alpha_g 0.70, slip 0.20 m/s, d 2.50 mm, 1.2 kg/m3, 1.8e-5 Pa s: Re = 33.333
E: D with slip 0.02 m/s: Re = 3.3333 (Koch-Hill low-Re branch)
"""
import math

import numpy as np
import pytest
from numba import njit

from coupling.closures import drag
from coupling.fem.cellwise import CellwiseFields
from coupling.closures.math_ops import PY_OPS, UFL_OPS

AIR = (1.225, 1.7894e-5)
STATES = {
    "A": (0.50, 1.00, 2.03e-3) + AIR,
    "B": (0.85, 5.00, 2.03e-3) + AIR,
    "C": (0.95, 26.68, 1.0e-3) + AIR,
    "D": (0.70, 0.20, 2.5e-3, 1.2, 1.8e-5),
    "E": (0.70, 0.02, 2.5e-3, 1.2, 1.8e-5),
}

# beta (kg/m3/s) by hand, see each test's docstring
HAND = {
    "drag-ergun": {"A": 853.686391322284, "B": 809.2671700071231, "C": 2866.825921052634,
                   "D": 105.94285714285718},
    "drag-wen-yu": {"A": 923.1858727867865, "B": 234.8567879655736, "C": 586.8970268459739,
                    "D": 92.2797418248624},
    "drag-gidaspow": {"A": 853.967295234343, "B": 248.76063061920502, "C": 605.3241490515015,
                      "D": 105.77725704241698},
    "drag-di-felice": {"A": 698.928773216445, "B": 292.31236908345966, "C": 737.2512587739435,
                       "D": 82.98184230617014},
    "drag-beetstra": {"A": 818.3744434834349, "B": 376.68675224717333, "C": 946.2993448484193,
                      "D": 111.45302760997481},
    "drag-koch-hill": {"A": 701.6279, "B": 415.2034, "D": 105.5145, "E": 76.3746},
}
HAND_RTOL = {"drag-koch-hill": 2e-5}


def test_ergun_by_hand():
    """A: 150 (0.5^2)(1.7894e-5)/(0.5 (2.03e-3)^2) = 325.65; 1.75 (0.5)(1.225)(1.0)/2.03e-3 = 528.03;
    beta = 853.686. D: 150 (0.09)(1.8e-5)/(0.7 (2.5e-3)^2) = 55.543 + 1.75 (0.3)(1.2)(0.2)/2.5e-3 = 50.4,
    beta = 105.943."""
    _check_hand("drag-ergun")


def test_wen_yu_by_hand():
    """A: alpha_g Re = 69.486, C_D = 24/69.486 (1 + 0.15 * 69.486^0.687) = 0.34539 * 2.3835 = 0.82321;
    beta = 3/4 C_D (0.5)(0.5)(1.225)(1.0)(0.5^-2.65)/2.03e-3 = 923.19.
    C: Re = 1826 > 1000, C_D = 0.44; beta = 0.75 (0.44)(0.05)(0.95)(1.225)(26.68)(0.95^-2.65)/1e-3 = 586.90."""
    _check_hand("drag-wen-yu")


def test_gidaspow_by_hand():
    """phi_gs = atan(262.5 (0.2 - alpha_s))/pi + 0.5. A (alpha_s 0.5): atan(-78.75) = -1.55810,
    phi = 0.0040418, beta = phi 923.19 + (1 - phi) 853.686 = 853.967.
    B (alpha_s 0.15): atan(13.125) = 1.49475, phi = 0.97579, beta = 0.97579 * 234.857 + 0.02421 * 809.27
    = 248.761."""
    _check_hand("drag-gidaspow")


def test_di_felice_by_hand():
    """A: Re = alpha_g rho d u/mu = 69.486, C_D = (0.63 + 4.8/sqrt(69.486))^2 = 1.4584,
    chi = 3.7 - 0.65 exp(-(1.5 - 1.84189)^2/2) = 3.0869; per particle F = 1/2 C_D rho pi d^2/4 alpha_g^2
    u^2 alpha_g^-chi, beta = [6 alpha_s/(pi d^3)] F/u = 698.93."""
    _check_hand("drag-di-felice")


def test_beetstra_by_hand():
    """A: phi 0.5, Re = 69.486: F_0 = 10 (0.5)/0.25 + 0.25 (1 + 1.5 sqrt 0.5) = 20.5152;
    F_1 = 0.413 (69.486)/(24 * 0.25) [2 + 0.75 + 8.4 * 69.486^-0.343] / [1 + 10^1.5 * 69.486^-1.5] = 16.09;
    beta = 18 mu (0.5)(0.5)(F_0 + F_1)/d^2 = 818.37."""
    _check_hand("drag-beetstra")


def test_koch_hill_by_hand():
    """A: phi = 0.5 >= 0.4: F_0 = F_2 = 10 (0.5)/0.5^3 = 40; F_1 = 0.11 + 5.1e-4 e^5.8 = 0.27845;
    F_3 = 0.0673 + 0.106 + 0.0232/0.5^5 = 0.9157; Re = 0.5 * 0.5 * 138.97 = 34.743 > Re_2 = F_3/F_1 = 3.289,
    so F = F_2 + F_3 Re = 71.814 and beta = 18 mu 0.5^2 0.5 F/d^2 = 701.63.
    B: phi 0.15, w = exp(-25/1.5) = 5.8e-8: F_0 = 3.79232/0.93889 = 4.03916, F_2 = 3.90482/0.905984
    = 4.31004, F_1 = 0.11290, F_3 = 0.0673 + 0.0318 + 0.0232/0.85^5 = 0.151387; Re = 0.5 * 0.85 * 694.86
    = 295.31 > Re_2 = [F_3 + sqrt(F_3^2 - 4 F_1 (F_0 - F_2))]/(2 F_1) = 2.358, F = 4.31004 + 0.151387 * 295.31
    = 49.0167, beta = 18 mu 0.85^2 0.15 F/d^2 = 415.20.
    D: phi 0.3, w = exp(-10/3) = 0.035674: F_0 = 0.964326 * 6.54201/0.66142 + 0.035674 * 8.74636 = 9.85002,
    F_2 = 0.964326 * 6.76701/0.62767 + 0.035674 * 8.74636 = 10.70856, F_1 = 0.11 + 5.1e-4 e^3.48 = 0.126554,
    F_3 = 0.0673 + 0.0636 + 0.0232/0.7^5 = 0.268938; Re = 0.5 * 0.7 * 33.333 = 11.667 > Re_2 = 3.8755:
    F = 10.70856 + 0.268938 * 11.667 = 13.8462, beta = 18 (1.8e-5)(0.49)(0.3) F/(2.5e-3)^2 = 105.51.
    E: D at a tenth of the slip: Re = 1.1667 < Re_2, F = F_0 + F_1 Re^2 = 9.85002 + 0.126554 * 1.36111
    = 10.0223, beta = 76.375.
    """
    _check_hand("drag-koch-hill")


def _check_hand(name):
    law = drag.law_for(name)
    beta_jit = drag.jit_law(law)
    rtol = HAND_RTOL.get(name, 1e-12)
    for key, expected in HAND[name].items():
        state = STATES[key]
        assert law(PY_OPS, *state) == pytest.approx(expected, rel=rtol), (name, key)
        assert beta_jit(*state) == pytest.approx(expected, rel=rtol), (name, key)


ARGS = ("alpha_g", "slip", "d", "rho_g", "mu_g")
N_RANDOM = 2000


@pytest.fixture(scope="module")
def cells():
    return CellwiseFields(N_RANDOM, ARGS)


def _random_states(seed=0):
    rng = np.random.default_rng(seed)
    states = {
        "alpha_g": rng.uniform(0.35, 1.0, N_RANDOM),
        "slip": rng.uniform(0.0, 30.0, N_RANDOM) * rng.choice([1.0, 1e-3], N_RANDOM),
        "d": rng.uniform(0.5e-3, 5e-3, N_RANDOM),
        "rho_g": rng.uniform(1.0, 1.3, N_RANDOM),
        "mu_g": rng.uniform(1.6e-5, 1.9e-5, N_RANDOM),
    }
    states["alpha_g"][:20] = 1.0 - np.geomspace(1e-6, 1e-2, 20)  # very dilute: Koch-Hill branches
    states["slip"][20:40] = 0.0  # Stokes limit
    return states


@pytest.mark.parametrize("name", list(drag.DRAG_LAWS))
def test_ufl_and_numba_agree(cells, name):
    """The same function, built as UFL (compiled by FFCx) and by numba, at 2000 random states."""
    law = drag.law_for(name)
    fields = [cells[a] for a in ARGS]
    evaluate = cells.compile(law(UFL_OPS, *fields))
    states = _random_states()
    from_ufl = evaluate(**states)
    beta_jit = drag.jit_law(law)
    from_numba = np.array([beta_jit(*(states[a][i] for a in ARGS)) for i in range(N_RANDOM)])
    assert np.all(np.isfinite(from_numba)) and np.all(from_numba > 0.0)
    np.testing.assert_allclose(from_ufl, from_numba, rtol=1e-12, atol=0.0)


def test_gidaspow_switch_half_at_alpha_s_0_2_and_blend_continuous():
    """phi_gs(0.2) = 0.5 exactly; beta(alpha_g) has no jump across alpha_g = 0.8."""
    assert drag.gidaspow_switch(PY_OPS, 0.2) == 0.5
    assert drag.gidaspow_switch(PY_OPS, 0.6) < 1e-2 and drag.gidaspow_switch(PY_OPS, 0.05) > 0.99
    beta = drag.jit_law(drag.gidaspow)
    alpha_g = np.linspace(0.79, 0.81, 20001)  # step 1e-6
    values = np.array([beta(a, 2.0, 2.03e-3, *AIR) for a in alpha_g])
    jumps = np.abs(np.diff(values)) / values[:-1]
    # a smooth blend changes by about |dbeta/dalpha| h / beta < 1e-3 per step here
    assert jumps.max() < 1e-3
    mid = values[10000]
    erg, wy = (drag.ergun(PY_OPS, 0.8, 2.0, 2.03e-3, *AIR), drag.wen_yu(PY_OPS, 0.8, 2.0, 2.03e-3, *AIR))
    assert mid == pytest.approx(0.5 * (erg + wy), rel=1e-9)


@pytest.mark.parametrize("alpha_g", [0.36, 0.4, 0.45])
@pytest.mark.parametrize("superficial", [0.05, 0.5, 1.5])
def test_packed_bed_pressure_drop_is_ergun(alpha_g, superficial):
    """Fixed bed: 0 = -alpha_g dp/dx - beta u_slip, u_slip = U/alpha_g, so -dp/dx = beta U/alpha_g^2.
    With the Ergun beta this is Ergun's equation; Gidaspow's blend is Ergun to 0.2 % in a packed bed."""
    d, rho_g, mu_g = 2.03e-3, *AIR
    slip = superficial / alpha_g
    expected = drag.ergun_pressure_gradient(alpha_g, superficial, d, rho_g, mu_g)
    for law, rtol in ((drag.ergun, 1e-12), (drag.gidaspow, 2e-3)):
        beta = drag.jit_law(law)(alpha_g, slip, d, rho_g, mu_g)
        assert beta * superficial / alpha_g ** 2 == pytest.approx(expected, rel=rtol)


def test_jitted_law_callable_from_a_particle_loop():
    """CFD-DEM calls the compiled law inside its own numba loop."""
    beta = drag.jit_law(drag.gidaspow)

    @njit
    def loop(alpha_g, slip):
        out = np.empty(alpha_g.size)
        for i in range(alpha_g.size):
            out[i] = beta(alpha_g[i], slip[i], 2.03e-3, 1.225, 1.7894e-5)
        return out

    a = np.array([0.5, 0.85])
    s = np.array([1.0, 5.0])
    np.testing.assert_allclose(loop(a, s), [HAND["drag-gidaspow"]["A"], HAND["drag-gidaspow"]["B"]],
                               rtol=1e-12)


def test_finite_at_zero_slip_and_dilute_limit():
    """Zero slip gives the Stokes-limit beta, not NaN; alpha_s -> 0 gives beta -> 0."""
    for name, law in drag.DRAG_LAWS.items():
        b = drag.jit_law(law)
        assert math.isfinite(b(0.6, 0.0, 2e-3, *AIR)) and b(0.6, 0.0, 2e-3, *AIR) > 0, name
        assert b(1.0, 1.0, 2e-3, *AIR) == 0.0, name


def test_names_are_the_catalog_effects():
    from studies.scene.effect_catalog import REGISTRY

    assert set(drag.DRAG_LAWS) == {e.name for e in REGISTRY.members("drag")}
    with pytest.raises(KeyError, match="drag-gidaspow"):
        drag.law_for("drag-nonsense")
