"""The gas's shear on the front and back walls of a pseudo-2D slot, averaged over its depth D.

Both models resolve (x, z) and average over the depth between two parallel walls that the gas
sticks to. Each wall's shear tau_w becomes a momentum sink per unit volume of gas, 2 tau_w / D,
written as a coefficient k times the depth-mean velocity u (f = -k u); in a bed the gas fills
alpha_g of the volume and the sink is alpha_g k u. The wall shear is that of a fully developed flow
between the plates at the local depth-mean speed U = |u| and Re = rho U D / mu:

- laminar, plane Poiseuille flow (the Hele-Shaw cell; Batchelor 1967, Secs. 4.2 and 4.8): the
  profile 6 U (y/D)(1 - y/D) has tau_w = 6 mu U / D, the skin-friction coefficient
  C_f = tau_w / (rho U^2 / 2) = 12 / Re, and k = 12 mu / D^2;
- turbulent, Dean's (1978) correlation for fully developed plane channel flow,
  C_f = 0.073 Re^(-1/4) (Pope 2000, Sec. 7.1), with the laminar value as its floor:
  C_f = max(12/Re, 0.073 Re^(-1/4)) (the two meet at Re = (12/0.073)^(4/3) = 897, below the
  channel's transition: between 900 and about 2,000 the turbulent branch overstates the friction
  of a flow that may still be laminar).

So k = C_f rho U / D (= 12 mu / D^2 on the laminar branch). Written once with a math namespace
``ops`` (coupling.closures.math_ops): UFL_OPS for the forms of both models, PY_OPS for floats.
"""

LAMINAR = "laminar"
TURBULENT = "turbulent"
LAWS = (LAMINAR, TURBULENT)
DEAN_COEFFICIENT = 0.073   # C_f = 0.073 Re^(-1/4), Dean (1978)


def sink_coefficient(ops, law, speed, rho_g, mu_g, gap):
    """k (kg/m3/s), f = -k u per unit volume of gas, both walls D = gap apart, at the depth-mean
    gas speed |u| (m/s): 12 mu/D^2 (laminar), C_f rho |u| / D (turbulent)."""
    laminar = 12.0 * mu_g / gap ** 2
    if law == LAMINAR:
        return laminar
    if law != TURBULENT:
        raise ValueError(f"front and back gas walls: law {law!r} is not one of {LAWS}")
    # C_f rho U / D with C_f = max(12/Re, 0.073 Re^-1/4) and Re = rho U D/mu:
    # = max(12 mu/D^2, 0.073 rho^(3/4) U^(3/4) mu^(1/4) / D^(5/4)), finite at U = 0
    turbulent = DEAN_COEFFICIENT * (rho_g * speed) ** 0.75 * mu_g ** 0.25 / gap ** 1.25
    return ops.where(ops.gt(turbulent, laminar), turbulent, laminar)
