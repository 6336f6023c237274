"""Interphase forces: values, and an effect that is off is neither referenced nor compiled."""
import math
import subprocess
import sys
import textwrap

import numpy as np

from coupling.interphase_forces import build_force_kernel
from coupling.params import InterphaseFlags

OFF_CHECK = textwrap.dedent("""
    import numpy as np
    from coupling import interphase_forces as f
    from coupling.params import InterphaseFlags
    k = f.build_force_kernel(InterphaseFlags(pressure_gradient=True))
    n = 5
    F, T = np.empty((n, 3)), np.empty((n, 3))
    k(np.zeros(n, np.int64), np.ones((n, 2)), np.ones(n), np.ones((1, 2)), np.zeros((n, 3)),
      np.zeros((n, 3)), np.full(n, 1e-3), 1.2, 1.8e-5, 9.81, F, T)
    assert k.signatures, "kernel was not compiled"
    assert f.pressure_gradient_force.signatures, "enabled force not compiled"
    refs = set(map(id, [c.cell_contents for c in k.py_func.__closure__]))
    for name in ("saffman_force", "magnus_force", "rotational_drag_torque", "buoyancy_force"):
        fn = getattr(f, name)
        assert fn.signatures == [], name + " was compiled"
        assert id(fn) not in refs, name + " is referenced by the kernel"
    assert np.all(T == 0.0)
    print("OK")
""")


def test_disabled_effects_are_not_compiled_or_referenced():
    out = subprocess.run([sys.executable, "-c", OFF_CHECK], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "OK" in out.stdout


def _run(flags, u_p, vort, gradp, v, w, r=1e-3, rho=1.2, mu=1.8e-5, g=9.81):
    k = build_force_kernel(flags)
    F, T = np.empty((1, 3)), np.empty((1, 3))
    k(np.zeros(1, np.int64), np.array([u_p], float), np.array([vort], float), np.array([gradp], float),
      np.array([v], float), np.array([w], float), np.array([r]), rho, mu, g, F, T)
    return F[0], T[0]


def test_hydrostatic_pressure_gradient_force_is_buoyancy():
    rho, g, r = 1.2, 9.81, 1e-3
    F_pg, _ = _run(InterphaseFlags(pressure_gradient=True), (0, 0), 0, (0, -rho * g), (0, 0, 0), (0, 0, 0))
    F_b, _ = _run(InterphaseFlags(pressure_gradient=False, buoyancy=True), (0, 0), 0, (0, 0), (0, 0, 0), (0, 0, 0))
    expect = rho * g * 4 / 3 * math.pi * r ** 3
    assert np.allclose(F_pg, [0, 0, expect]) and np.allclose(F_b, F_pg)


def test_saffman_magnus_and_rotational_drag_directions_and_sizes():
    flags = InterphaseFlags(pressure_gradient=False, saffman=True, magnus=True, rotational_drag=True)
    # gas moving up (+z) faster at larger x: du_z/dx = 10 so w_y = -10; particle at rest, no spin
    F, T = _run(flags, (0.0, 1.0), -10.0, (0, 0), (0, 0, 0), (0, 0, 0))
    d, rho, mu = 2e-3, 1.2, 1.8e-5
    saff = 1.61 * d ** 2 * math.sqrt(mu * rho) / math.sqrt(10.0) * (-1.0 * -10.0)   # -s_z w_y
    magn = math.pi / 8 * d ** 3 * rho * (-5.0) * 1.0                                # Omega_y s_z
    assert saff > 0                       # lift towards the faster gas (+x)
    assert np.allclose(F, [saff + magn, 0.0, 0.0], rtol=1e-12)
    # torque spins the particle towards half the gas vorticity
    assert T[1] < 0 and T[0] == 0 and T[2] == 0
    F0, T0 = _run(flags, (0.0, 0.0), 0.0, (0, 0), (0, 0, 0), (0, 0, 0))
    assert np.all(F0 == 0) and np.all(T0 == 0)
