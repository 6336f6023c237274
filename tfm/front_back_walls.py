"""Depth-averaged shear of the front and back walls of a pseudo-2D slot (walls.front_back).

The planar model resolves (x, z) and averages over the depth D between two parallel walls, which the
CFD-DEM beads meet and the gas sticks to. Averaged over the depth, each wall's shear becomes a
momentum sink per unit volume of mixture, linear in the depth-mean velocity:

- gas, the developed flow between the plates at the local depth-mean speed
  (coupling.closures.front_back_gas, shared with the CFD-DEM gas): laminar plane Poiseuille flow
  (the Hele-Shaw cell; Batchelor 1967, Secs. 4.2 and 4.8), whose profile 6 U (y/D)(1 - y/D) has the
  wall shear 6 mu U / D on each wall, so the two walls take 12 mu U / D^2 per unit volume; or,
  with the turbulent walls of a k-epsilon gas (walls.gas = "wall-function"), Dean's (1978)
  channel friction C_f = 0.073 Re^(-1/4), 2 tau_w / D = C_f rho_g |u_g| u_g / D. With the gas
  filling alpha_g of the volume (the gas stress of tfm.phase_momentum carries alpha_g) the sink is
      f_g = -alpha_g k(|u_g|) u_g,   k = 12 mu_g / D^2 (laminar) or C_f rho_g |u_g| / D;
- solids, the Johnson-Jackson partial-slip shear (Johnson & Jackson 1987) of both walls over the depth,
      f_s = -2 c_w u_s / D,   c_w = pi sqrt(3) phi' alpha_s rho_s g0 sqrt(Theta) / (6 alpha_max)
  (tfm.closures.johnson_jackson_wall), and in the granular energy balance the wall flux q_w of both
  walls over the depth, 2 q_w / D (slip production minus wall-collision dissipation).

Verified by the plane Poiseuille case (tfm.verification, tests/tfm/test_front_back_walls.py): gas
driven through a slot gives the mean velocity -dp/dx D^2 / (12 mu).
"""
import ufl

from coupling.closures.front_back_gas import sink_coefficient
from coupling.closures.math_ops import UFL_OPS
from tfm.closures.johnson_jackson_wall import wall_shear_coefficient


def gas_sink_coefficient(alpha_g, speed, rho_g, mu_g, gap, law):
    """alpha_g k (kg/m3/s): f_g = -(this) u_g, both plates at the gas speed |u_g| (law 'laminar':
    k = 12 mu_g / D^2, the Hele-Shaw cell; 'turbulent': Dean's channel friction)."""
    return alpha_g * sink_coefficient(UFL_OPS, law, speed, rho_g, mu_g, gap)


def solids_sink_coefficient(alpha_s, rho_s, theta, g0, alpha_max, specularity, gap):
    """2 c_w / D (kg/m3/s): f_s = -(this) u_s, the Johnson-Jackson shear of both walls over the depth."""
    return 2.0 * wall_shear_coefficient(alpha_s, rho_s, theta, g0, alpha_max, specularity) / gap


def sink(coefficient, u, v):
    """The sink's weak form per unit volume: coefficient u . v (added to the momentum residual)."""
    return coefficient * ufl.inner(u, v)
