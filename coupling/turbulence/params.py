"""The parameters of the gas turbulence effect, declared once for both models (dolfinx-free: the
engines' parameter modules import it without loading the finite elements)."""
from __future__ import annotations

from dataclasses import dataclass

from meshes.parameter_fields import UP_TO_ONE, check_declared, declared


@dataclass(frozen=True)
class GasKEpsilon:
    """Effect turbulence-k-epsilon: the standard k-epsilon model of the gas (Launder & Spalding 1974;
    coupling.turbulence), inlet k = 3/2 (I U)^2 and eps = C_mu^(3/4) k^(3/2)/l from the turbulence
    ``intensity`` I (-) and ``length_scale`` l (m); the eddy viscosity mu_t = rho_g C_mu k^2/eps
    joins mu_g in the gas stress."""
    intensity: float = declared(0.05, unit="-", doc="inlet turbulence intensity I = u'/U", rule=UP_TO_ONE)
    length_scale: float = declared(1e-3, unit="m", doc="inlet turbulence length scale l (0.07 times the hydraulic "
                                   "diameter in Fluent's convention)", rule=("positive",))
    effect = "turbulence-k-epsilon"

    def __post_init__(self):
        check_declared(self)
