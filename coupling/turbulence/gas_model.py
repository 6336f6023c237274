"""The k-epsilon model of a gas phase, as both models' gases use it (effect turbulence-k-epsilon,
``GasKEpsilon``): the TFM's gas (tfm.solver) and the CFD-DEM gas (coupling.gas_vans).

The gas's k and epsilon (coupling.turbulence.k_epsilon_step, the dispersed-phase form of the
standard model, Launder & Spalding 1974) are advanced after each accepted gas step with that
step's gas velocity u_g and gas fraction alpha_g (the TFM's 1 - alpha_s, the CFD-DEM's void
fraction eps); their eddy viscosity

    mu_t = rho_g C_mu k min(k/eps, 0.6/(sqrt(6) C_mu |S|))

(the standard rho_g C_mu k^2/eps with Durbin's 1996 realizability bound on the time scale;
cellwise, DG0) joins mu_g in the gas stress of the next step, lagged by one step:
tau_g = alpha_g (mu_g + mu_t) (grad u_g + grad u_g^T - 2/3 div u_g I) (tfm.coupled_forms;
coupling.gas_vans, where mu_t also enters the SUPG parameter's viscous term).

Boundaries: at the inlet k = 3/2 (I U(t))^2 and eps = C_mu^(3/4) k^(3/2)/l (coupling.turbulence.inlet:
the convention of Fluent and OpenFOAM; U(t) the scene's superficial inlet velocity with its ramp or
schedule), everywhere else zero flux of both. Not yet in the model, said in docs/turbulence.md: wall
functions (the walls carry no flux of k or eps and mu_t is not reduced next to them), the particles'
own fluctuations and the drift velocity in the interaction terms, any turbulent dispersion of the
solids. The interaction terms are those of particles that do not follow the gas's fluctuations:
-2 beta k and -2 C_3eps beta eps (coupling.turbulence.k_epsilon_step; Elghobashi & Abou-Arab 1983),
beta the gas-particle exchange coefficient per unit volume (kg/m3/s), which keep the dense bed's gas
nearly free of turbulence.

Start: k = 1e-6 m2/s2 (quiescent gas) with eps from the same length scale, so mu_t starts at about
rho_g C_mu^(1/4) sqrt(k) l, far below mu_g.
"""
from __future__ import annotations

import numpy as np
import ufl
from dolfinx import fem

from coupling.turbulence.inlet import inlet_epsilon, inlet_k
from coupling.turbulence.k_epsilon import STANDARD, strain_rate
from coupling.turbulence.k_epsilon_step import KEpsilonStep
from coupling.turbulence.params import GasKEpsilon  # noqa: F401  (the effect's parameters, declared there)
from coupling.turbulence.wall_function import wall_epsilon

INITIAL_K = 1e-6
"""k of the quiescent gas at the start (m2/s2)."""
PRODUCTION_LIMIT = 10.0
"""P_k <= 10 rho_g eps (Menter 1994), coupling.turbulence.k_epsilon_step."""
REALIZABILITY = 0.6
"""Durbin's (1996) time-scale bound: mu_t = rho_g C_mu k min(k/eps, 0.6/(sqrt(6) C_mu |S|)),
|S| = sqrt(2 S:S), so that the normal Reynolds stresses stay >= 0 where the strain is large."""


def realizable_eddy_viscosity(rho, k, eps, grad_u, c=STANDARD):
    """mu_t = rho C_mu k T, T = min(k/eps, REALIZABILITY/(sqrt(6) C_mu |S|)) (Durbin 1996)."""
    strain = strain_rate(grad_u)
    magnitude = ufl.sqrt(2.0 * ufl.inner(strain, strain) + 1e-12)
    bound = REALIZABILITY / (np.sqrt(6.0) * c.c_mu * magnitude)
    return rho * c.c_mu * k * ufl.min_value(k / eps, bound)


class GasTurbulence:
    """k, eps and mu_t of a gas: ``step(dt, t)`` after each accepted gas step; ``eddy_viscosity``
    the DG0 Function the gas stress reads."""

    def __init__(self, mesh, u_g, alpha_g, rho_g, mu_g, beta, model, inlet_dofs, inlet_speed, wall_dofs=None,
                 wall_distance=None):
        """``u_g``, ``alpha_g``: the gas velocity and fraction of the accepted state (Functions or UFL
        expressions, read when ``step`` runs); ``beta``: the gas-particle exchange coefficient of that
        state (UFL, kg/m3/s); ``model``: GasKEpsilon; ``inlet_dofs``: the P1 dofs of the inlet
        facets; ``inlet_speed``: t -> U(t) (m/s); ``wall_dofs``: the P1 dofs of walls that carry
        standard wall functions (coupling.turbulence.wall_function: eps there from the k of the
        step before and the distance y_p of each, ``wall_distance`` (m); zero flux of k), or None
        (zero flux of both at every wall)."""
        self.model, self._inlet_speed = model, inlet_speed
        space = fem.FunctionSpace(mesh, ("Lagrange", 1))
        self._k_in, self._eps_in = fem.Constant(mesh, 0.0), fem.Constant(mesh, 0.0)
        bcs = ([fem.dirichletbc(self._k_in, inlet_dofs, space)], [fem.dirichletbc(self._eps_in, inlet_dofs, space)])
        self._wall_dofs, self._wall_distance = wall_dofs, wall_distance
        if wall_dofs is not None:   # before the inlet's: the inlet's value wins on the corners
            self._eps_wall = fem.Function(space)
            bcs[1].insert(0, fem.dirichletbc(self._eps_wall, wall_dofs))
        self.k_eps = KEpsilonStep(space, u_g, alpha_g, rho_g, mu_g, dt=1.0, k_bcs=bcs[0], eps_bcs=bcs[1],
                                  interaction=beta, production_limit=PRODUCTION_LIMIT)
        self.eddy_viscosity = fem.Function(fem.FunctionSpace(mesh, ("DG", 0)), name="gas_eddy_viscosity")
        self._mu_t = fem.Expression(realizable_eddy_viscosity(rho_g, self.k_eps.k, self.k_eps.eps, ufl.grad(u_g)),
                                    self.eddy_viscosity.function_space.element.interpolation_points())
        self.reset()

    def reset(self):
        """The quiescent start: k = INITIAL_K, eps = C_mu^(3/4) k^(3/2)/l, mu_t from them."""
        self.k_eps.set_state(INITIAL_K, inlet_epsilon(INITIAL_K, self.model.length_scale))
        self._update_viscosity()

    def step(self, dt, t):
        """k and eps over dt to time t (the inlet values of U(t)), then mu_t."""
        k_in = inlet_k(self._inlet_speed(t), self.model.intensity)
        self._k_in.value = max(k_in, INITIAL_K)
        self._eps_in.value = inlet_epsilon(float(self._k_in.value), self.model.length_scale)
        if self._wall_dofs is not None:
            k_wall = self.k_eps.k.x.array[self._wall_dofs]
            self._eps_wall.x.array[self._wall_dofs] = np.maximum(
                wall_epsilon(k_wall, self._wall_distance, STANDARD.c_mu), self.k_eps.eps_min)
        self.k_eps.dt.value = dt
        self.k_eps.step()
        self._update_viscosity()

    def _update_viscosity(self):
        self.eddy_viscosity.interpolate(self._mu_t)

    def state(self) -> dict:
        """The arrays a checkpoint keeps."""
        return {"k": self.k_eps.k.x.array.copy(), "eps": self.k_eps.eps.x.array.copy()}

    def load_state(self, arrays):
        """Restore k and eps of ``state()`` and mu_t from them."""
        self.k_eps.set_state(np.asarray(arrays["k"]), np.asarray(arrays["eps"]))
        self._update_viscosity()
