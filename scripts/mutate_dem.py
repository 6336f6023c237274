#!/usr/bin/env python3
"""Mutation run of the DEM contact, friction and cohesion laws (issue 17): does a wrong law fail a test?

The machinery of scripts/mutate_closures.py (read its docstring: each mutant alone on a `git archive
HEAD` copy, pytest -x -q niced and single-threaded, exit 1 if a mutant survives, 2 if undecided),
with the targets below and the DEM test files TESTS. Every mutant changes a dem/ law file the
particle kernel is built from, so each run recompiles its kernels (numba; about a minute per
configuration): a full run takes about half an hour on a free core.

    scripts/mutate_dem.py                  # every mutant
    scripts/mutate_dem.py --list           # the mutants, without running them
    scripts/mutate_dem.py --only willett   # mutants whose name contains "willett"
"""
from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutate_closures as mc  # noqa: E402

TESTS = ["tests/dem/test_chung_ooi.py", "tests/dem/test_law_formulas.py", "tests/dem/test_effects.py",
         "tests/dem/test_friction_dshf.py", "tests/dem/test_dem_verification.py"]
"""Fast files first: -x stops a mutant at its first failing test."""

T = mc.Target
TARGETS = [
    T("dem/contact_laws/hertz_mindlin.py", "hertz_normal", returns=False,
      coefficients=(("fn = (4.0 / 3.0) * e_star", "fn = (2.0 / 3.0) * e_star", "Hertz 4/3 halved"),
                    ("s_t = 8.0 * g_star * a", "s_t = 2.0 * g_star * a", "Mindlin stiffness k_t / 4"),
                    ("s_t = 8.0 * g_star * a", "s_t = 4.0 * g_star * a", "Mindlin stiffness halved"),
                    ("+ c * math.sqrt(m_star * s_n) * vn", "- c * math.sqrt(m_star * s_n) * vn", "damping sign flipped"),
                    ("+ c * math.sqrt(m_star * s_n) * vn", "+ 0.5 * c * math.sqrt(m_star * s_n) * vn", "damping halved"))),
    T("dem/cohesion_liquid_bridge.py", "willett_force",
      coefficients=(("1.05 * s", "0.525 * s", "1.05 halved"), ("2.5 * s * s", "1.25 * s * s", "2.5 halved"))),
    T("dem/contact_laws/linear.py", "linear_damping_factor"),
    T("dem/contact_laws/linear.py", "linear_normal", returns=False,
      coefficients=(("return k * delta + gamma * vn", "return 0.5 * k * delta + gamma * vn", "spring K halved"),
                    ("return k * delta + gamma * vn", "return k * delta - gamma * vn", "dashpot sign flipped"),
                    ("kt_ratio * k, gt_ratio", "0.5 * kt_ratio * k, gt_ratio", "tangential spring halved"))),
    T("dem/contact_laws/hooke.py", "damping_scale"),
    T("dem/contact_laws/linear.py", "linear_restitution"),
    T("dem/contact_laws/hertz_mindlin.py", "discrete_damping_coefficient"),
    T("dem/contact_laws/hooke.py", "hooke_normal", returns=False,
      coefficients=(("return kn * delta + gn * scale * vn", "return 0.5 * kn * delta + gn * scale * vn", "k_n halved"),
                    ("return kn * delta + gn * scale * vn", "return kn * delta - gn * scale * vn", "gamma_n sign flipped"),
                    ("return kn * delta + gn * scale * vn", "return kn * delta + 0.5 * gn * scale * vn", "gamma_n halved"),
                    ("vn, kt, gt * scale", "vn, 0.5 * kt, gt * scale", "k_t halved"))),
    T("dem/contact_laws/hertz_mindlin.py", "exact_damping_coefficient"),
    T("dem/damping_calibration.py", "_collision", returns=False,
      coefficients=(("a = -(x ** p + g * x ** q * uh)", "a = -(x ** p + 0.5 * g * x ** q * uh)",
                     "damping of the calibration map halved"),
                    ("q = 0.5 * (p - 1.0)", "q = 0.25 * (p - 1.0)", "Hertz dashpot's overlap exponent 1/4 halved"))),
    T("dem/damping_calibration.py", "hertz_step"),
    T("dem/friction_coulomb.py", "coulomb_history", returns=False,
      coefficients=(("limit = mu * abs(fn)", "limit = 0.5 * mu * abs(fn)", "Coulomb limit halved"),
                    ("ftx = -kt * sx - gt * vtx", "ftx = kt * sx - gt * vtx", "spring sign flipped (x)"),
                    ("ftx = -kt * sx - gt * vtx", "ftx = -0.5 * kt * sx - gt * vtx", "spring halved (x)"))),
    T("dem/friction_dshf.py", "dshf_mu",
      coefficients=(("(s - 2.0) * s", "(s - 1.0) * s", "Eq. 18: 2 halved"),
                    ("(mu_glide / mu_limit) * v_ratio", "0.5 * (mu_glide / mu_limit) * v_ratio", "Eq. 21 mu_ratio halved"),
                    ("return mu_glide\n", "return 0.5 * mu_glide\n", "Eq. 19 mu_glide halved"))),
    T("dem/friction_dshf.py", "dshf_force", returns=False,
      coefficients=(("s = -mag / vt", "s = mag / vt", "force sign flipped"),
                    ("s = -mag / vt", "s = -0.5 * mag / vt", "force halved"))),
    T("dem/params.py", "LiquidBridge.rupture_distance",
      coefficients=(("0.5 * self.theta", "0.25 * self.theta", "theta/2 halved"),)),
    T("dem/rolling_friction.py", "rolling_torque", returns=False,
      coefficients=(("mag = mu_r * r_eff * abs(fn)", "mag = 0.5 * mu_r * r_eff * abs(fn)", "torque halved"),
                    ("s = -mag / wm", "s = mag / wm", "torque sign flipped"))),
]
"""Every law of dem/ the kernels call, where a coefficient or a sign can be wrong (the two the issue
named first: the Mindlin stiffness and the Willett force)."""


def main(argv=None):
    """The kernels of the mutants are compiled into a temporary cache, not the user's."""
    mc.TARGETS[:] = TARGETS
    mc.TESTS[:] = TESTS
    with tempfile.TemporaryDirectory(prefix="spoutbed-mutate-kernels-") as cache:
        os.environ["SPOUTBED_KERNEL_CACHE"] = cache
        return mc.main(argv, package="dem")


if __name__ == "__main__":
    sys.exit(main())
