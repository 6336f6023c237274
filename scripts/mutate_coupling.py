#!/usr/bin/env python3
"""Mutation run of the CFD-DEM drag laws and interphase forces (issue 17): does a wrong law fail a test?

The machinery of scripts/mutate_closures.py (read its docstring: each mutant alone on a `git archive
HEAD` copy, pytest -x -q niced and single-threaded, exit 1 if a mutant survives, 2 if undecided),
with the targets below (every law of coupling/closures/drag.py and every function of
coupling/interphase_forces.py) and the coupling test files TESTS. The interphase functions return
tuples (F_x, F_y, F_z): their "half" and "flip" mutants scale each component (TUPLE_RETURNS).

    scripts/mutate_coupling.py                  # every mutant
    scripts/mutate_coupling.py --list           # the mutants, without running them
    scripts/mutate_coupling.py --only koch      # mutants whose name contains "koch"
"""
from __future__ import annotations

import ast
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutate_closures as mc  # noqa: E402

TESTS = ["tests/coupling/closures/test_front_back_gas.py", "tests/coupling/test_interphase_verification.py", "tests/coupling/test_interphase_forces.py",
         "tests/coupling/test_drag.py", "tests/coupling/test_coupling_verification.py"]
"""The front and back walls' gas friction and the grid of published drag values first (seconds), then
the cases through the coupling loop."""

DRAG, FORCES = "coupling/closures/drag.py", "coupling/interphase_forces.py"
T = mc.Target
TARGETS = [
    T("coupling/closures/front_back_gas.py", "sink_coefficient",
      coefficients=(("laminar = 12.0 * mu_g", "laminar = 6.0 * mu_g", "laminar 12 mu/D^2 halved"),
                    ("turbulent = DEAN_COEFFICIENT *", "turbulent = 0.5 * DEAN_COEFFICIENT *", "Dean's 0.073 halved"),
                    ("speed) ** 0.75", "speed) ** 0.375", "Re exponent 3/4 halved"))),
    T(DRAG, "particle_reynolds"),
    T(DRAG, "ergun", coefficients=(("150.0 * alpha_s", "75.0 * alpha_s", "viscous 150 halved"),
                                   ("1.75 * alpha_s", "0.875 * alpha_s", "inertial 1.75 halved"))),
    T(DRAG, "wen_yu", coefficients=(("24.0 / alpha_g", "12.0 / alpha_g", "24/Re halved"),
                                    ("0.15 * ops.pow", "0.075 * ops.pow", "0.15 halved"),
                                    ("0.44 * re", "0.22 * re", "C_D 0.44 halved"),
                                    ("ops.pow(alpha_g, -1.65)", "ops.pow(alpha_g, -0.825)", "exponent -2.65 + 1 halved"))),
    T(DRAG, "gidaspow_switch", coefficients=(("1.75 * (0.2 - alpha_s)", "1.75 * (0.1 - alpha_s)", "switch at 0.2 halved"),)),
    T(DRAG, "gidaspow"),
    T(DRAG, "di_felice", coefficients=(("3.7 - 0.65 * ops", "3.7 - 0.325 * ops", "chi 0.65 halved"),
                                       ("(1.5 - ops.log10", "(0.75 - ops.log10", "chi 1.5 halved"),
                                       ("(0.63 * ops.sqrt(re) + 4.8)", "(0.315 * ops.sqrt(re) + 4.8)", "C_D 0.63 halved"),
                                       ("(0.63 * ops.sqrt(re) + 4.8)", "(0.63 * ops.sqrt(re) + 2.4)", "C_D 4.8 halved"),
                                       ("ops.pow(alpha_g, 1.0 - chi)", "ops.pow(alpha_g, 2.0 - chi)", "voidage exponent + 1"))),
    T(DRAG, "beetstra", coefficients=(("10.0 * phi / alpha_g", "5.0 * phi / alpha_g", "Carman-Kozeny 10 halved"),
                                      ("1.5 * ops.sqrt(phi)", "0.75 * ops.sqrt(phi)", "1.5 sqrt(phi) halved"),
                                      ("0.413 / (24.0", "0.2065 / (24.0", "0.413 halved"),
                                      ("3.0 * phi * alpha_g * re", "1.5 * phi * alpha_g * re", "3 phi (1-phi) halved"),
                                      ("8.4 * ops.pow", "4.2 * ops.pow", "8.4 halved"),
                                      ("ops.pow(10.0, 3.0 * phi)", "ops.pow(10.0, 1.5 * phi)", "10^(3 phi) exponent halved"),
                                      ("(1.0 + 4.0 * phi)", "(1.0 + 2.0 * phi)", "(1 + 4 phi)/2 exponent: 4 halved"))),
    T(DRAG, "_koch_hill_f_low", coefficients=(("3.0 * ops.sqrt(0.5 * phi)", "1.5 * ops.sqrt(0.5 * phi)", "3 sqrt(phi/2) halved"),
                                              ("135.0 / 64.0", "135.0 / 128.0", "135/64 halved"),
                                              ("0.681 * phi", "0.3405 * phi", "0.681 halved"),
                                              ("ops.lt(phi, 0.4)", "ops.lt(phi, 0.2)", "switch at phi 0.4 halved"))),
    T(DRAG, "koch_hill", coefficients=(("w, 17.14, -8.48, 8.16", "w, 8.57, -8.48, 8.16", "F_0: 17.14 halved"),
                                       ("w, 17.14, -8.48, 8.16", "w, 17.14, -4.24, 8.16", "F_0: -8.48 halved"),
                                       ("w, 17.14, -8.48, 8.16", "w, 17.14, -8.48, 4.08", "F_0: 8.16 halved"),
                                       ("w, 17.89, -11.03, 15.41", "w, 8.945, -11.03, 15.41", "F_2: 17.89 halved"),
                                       ("w, 17.89, -11.03, 15.41", "w, 17.89, -5.515, 15.41", "F_2: -11.03 halved"),
                                       ("w, 17.89, -11.03, 15.41", "w, 17.89, -11.03, 7.705", "F_2: 15.41 halved"),
                                       ("ops.exp(-10.0 * (0.4", "ops.exp(-5.0 * (0.4", "w: 10 halved"),
                                       ("re = 0.5 * alpha_g", "re = 0.25 * alpha_g", "Re radius-based: 1/2 halved"),
                                       ("/ phi) / 40.0", "/ phi) / 80.0", "F_1 dilute halved"),
                                       ("0.11 + 5.1e-4 * ops", "0.055 + 5.1e-4 * ops", "F_1: 0.11 halved"),
                                       ("ops.exp(11.6 * phi)", "ops.exp(5.8 * phi)", "F_1: 11.6 halved"),
                                       ("0.9351 * phi + 0.03667", "0.46755 * phi + 0.03667", "F_3 dilute: 0.9351 halved"),
                                       ("0.9351 * phi + 0.03667", "0.9351 * phi + 0.018335", "F_3 dilute: 0.03667 halved"),
                                       ("0.0673 + 0.212 * phi + 0.0232 / (1.0 - phi) ** 5)", "0.03365 + 0.212 * phi + 0.0232 / (1.0 - phi) ** 5)", "F_3: 0.0673 halved"),
                                       ("0.212 * phi", "0.106 * phi", "F_3: 0.212 halved"),
                                       ("0.0232 / (1.0", "0.0116 / (1.0", "F_3: 0.0232 halved"),
                                       ("1.0 + 0.375 * re", "1.0 + 0.1875 * re", "dilute 1 + 3/8 Re halved"),
                                       ("ops.lt(phi, 0.0953)", "ops.lt(phi, 0.04765)", "F_3 switch 0.0953 halved"),
                                       ("18.0 * mu_g * alpha_g ** 2", "9.0 * mu_g * alpha_g ** 2", "18 halved"))),
    T(FORCES, "pressure_gradient_force", returns=False),
    T(FORCES, "buoyancy_force", returns=False),
    T(FORCES, "saffman_force", returns=False,
      coefficients=(("1.61 * d * d", "0.805 * d * d", "1.61 halved"),
                    ("/ math.sqrt(aw)", "/ aw", "|w|^-1/2 -> |w|^-1"))),
    T(FORCES, "magnus_force", returns=False,
      coefficients=(("math.pi / 8.0", "math.pi / 16.0", "pi/8 halved"),
                    ("0.5 * wy - oy", "0.25 * wy - oy", "half the vorticity halved"))),
    T(FORCES, "rotational_drag_torque", returns=False,
      coefficients=(("6.45 * math.sqrt", "3.225 * math.sqrt", "6.45 halved"),
                    ("32.1 * nu4", "16.05 * nu4", "32.1 halved"),
                    ("0.5 * wy - oy", "0.25 * wy - oy", "half the vorticity halved"),
                    ("nu4 = 4.0 * mu_g", "nu4 = 2.0 * mu_g", "Re_w: 4 halved"))),
    T(FORCES, "selected_functions", returns=False,
      coefficients=(('"saffman": saffman_force if flags.saffman else _zero_force',
                     '"saffman": _zero_force', "Saffman never selected"),)),
    T(FORCES, "build_force_kernel", returns=False,
      coefficients=(("sx = u_p[p, 0] - v[p, 0]", "sx = u_p[p, 0] + v[p, 0]", "slip x: particle velocity sign"),
                    ("sz = u_p[p, 1] - v[p, 2]", "sz = u_p[p, 1] + v[p, 2]", "slip z: particle velocity sign"),
                    ("vol = math.pi / 6.0", "vol = math.pi / 12.0", "particle volume halved"),
                    ("d = 2.0 * radius[p]", "d = 1.0 * radius[p]", "diameter halved"))),
    T(FORCES, "needs_vorticity", returns=False,
      coefficients=(("flags.saffman or flags.magnus", "flags.magnus", "Saffman without vorticity"),)),
]
"""Every drag law and every interphase function, with the coefficients of each paper's formula."""

TUPLE_RETURNS = [(FORCES, name) for name in ("pressure_gradient_force", "buoyancy_force", "saffman_force",
                                             "magnus_force", "rotational_drag_torque")]
"""Functions returning (x, y, z): half and flip scale every component of every return."""


def _scale_components(prefix, qualified):
    """A mutant prefixing every component of every returned tuple of ``qualified`` (``0.5 * ``, ``-``)."""
    def apply(source):
        node, _, _ = mc._function_span(source, qualified)
        starts = mc._offsets(source)
        spans = []
        for ret in mc._own_returns(node):
            parts = ret.value.elts if isinstance(ret.value, ast.Tuple) else [ret.value]
            spans += [(starts[p.lineno - 1] + p.col_offset, starts[p.end_lineno - 1] + p.end_col_offset) for p in parts]
        for begin, end in sorted(spans, reverse=True):
            source = source[:begin] + prefix + "(" + source[begin:end] + ")" + source[end:]
        return source
    return apply


def mutants(root, _targets_mutants=mc.mutants):
    """mutate_closures' mutants of TARGETS, then the component-wise half and flip of TUPLE_RETURNS."""
    found, skipped = _targets_mutants(root)
    for path, function in TUPLE_RETURNS:
        found += [mc.Mutant(f"{function}:half", path, function, "every returned component halved",
                            _scale_components("0.5 * ", function)),
                  mc.Mutant(f"{function}:flip", path, function, "every returned component sign flipped",
                            _scale_components("-", function))]
    return found, skipped


def main(argv=None):
    mc.TARGETS[:] = TARGETS
    mc.TESTS[:] = TESTS
    mc.mutants = mutants
    return mc.main(argv, package="coupling")


if __name__ == "__main__":
    sys.exit(main())
