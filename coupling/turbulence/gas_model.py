"""The k-epsilon model of a gas phase, as both models' gases use it (effect turbulence-k-epsilon,
``GasKEpsilon``): the TFM's gas (tfm.solver) and the CFD-DEM gas (coupling.gas_vans).

The gas's k and epsilon (coupling.turbulence.k_epsilon_step, the dispersed-phase form of the
standard model, Launder & Spalding 1974) are advanced after each accepted gas step with that
step's gas velocity u_g and gas fraction alpha_g (the TFM's 1 - alpha_s, the CFD-DEM's void
fraction eps); their eddy viscosity

    mu_t = rho_g C_mu k min(k/eps, 0.6/(sqrt(6) C_mu |S|)),   |S| = (S:S)^(1/2)

(the standard rho_g C_mu k^2/eps with Durbin's 1996 realizability bound on the time scale;
cellwise, DG0) joins mu_g in the gas stress of the next step, lagged by one step:
tau_g = alpha_g (mu_g + mu_t) (grad u_g + grad u_g^T - 2/3 div u_g I) (tfm.coupled_forms;
coupling.gas_vans, where mu_t also enters the SUPG parameter's viscous term).

Boundaries: at the inlet k = 3/2 (I U(t))^2 and eps = C_mu^(3/4) k^(3/2)/l (coupling.turbulence.inlet:
the convention of Fluent and OpenFOAM; U(t) the scene's superficial inlet velocity with its ramp or
schedule); at walls with standard wall functions (``wall_dofs``; the gas's walls.gas =
"wall-function") k and eps of the log layer from the wall law's u_tau (coupling.turbulence.wall_function),
everywhere else zero flux of both. Not yet in the model, said in docs/turbulence.md: the particles'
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
from dolfinx.fem.petsc import assemble_vector
from petsc4py import PETSc
from scipy.spatial import cKDTree

from coupling.turbulence.inlet import inlet_epsilon, inlet_k
from coupling.turbulence.k_epsilon import STANDARD, bounded_eddy_viscosity, strain_rate
from coupling.turbulence.k_epsilon_step import KEpsilonStep
from coupling.turbulence.params import GasKEpsilon  # noqa: F401  (the effect's parameters, declared there)
from coupling.turbulence.wall_function import log_law_friction_velocity, wall_epsilon, wall_k

INITIAL_K = 1e-6
"""k of the quiescent gas at the start (m2/s2)."""
PRODUCTION_LIMIT = 10.0
"""P_k <= 10 rho_g eps (Menter 1994), coupling.turbulence.k_epsilon_step."""
REALIZABILITY = 0.6
"""Durbin's (1996) time-scale bound: mu_t = rho_g C_mu k min(k/eps, 0.6/(sqrt(6) C_mu |S|)),
|S| = (S_ij S_ij)^(1/2), so that the normal Reynolds stresses stay >= 0 where the strain is large.
The sqrt(6) is that of realizability: the smallest normal stress 2/3 k - 2 nu_t lambda_max of the
Boussinesq stress is >= 0 for T <= 1/(3 C_mu lambda_max), and the largest eigenvalue of a
traceless strain is at most (2/3)^(1/2) |S|. In a log layer (S k/eps = C_mu^(-1/2)) the bound at
0.6 is 0.6 (2/6)^(1/2) / C_mu^(1/2) = 1.15 times k/eps there: it leaves the wall layer alone."""


def _nodes_at(u, space, dofs):
    """The nodes of the Lagrange vector Function ``u`` at the P1 ``dofs`` of ``space`` (u's value
    there is the value of those nodes: P1 and P2 have nodes at the vertices), or None when u is not
    such a Function (a UFL expression: GasTurbulence then interpolates it into P1, 2 ms a step on
    zhao2008-slot's 2,474 cells)."""
    if not isinstance(u, fem.Function) or u.function_space.ufl_element().family() not in ("Lagrange", "Q"):
        return None
    nodes = u.function_space.tabulate_dof_coordinates()
    at = space.tabulate_dof_coordinates()[dofs]
    dist, index = cKDTree(nodes).query(at)
    scale = float(np.ptp(nodes, axis=0).max()) or 1.0
    if dofs.size and float(dist.max()) > 1e-10 * scale:
        return None
    return index.astype(np.int64)


def _number(value) -> float:
    """A number of a float or a dolfinx Constant."""
    return float(np.asarray(getattr(value, "value", value)))


def wall_distance(mesh, degree=1):
    """y_p of the wall functions (UFL, on wall facets): half the spacing of a degree-p field's nodes
    normal to the wall, |cell|/|facet|/p (the wall cell's height h is 2 |cell|/|facet|; the nodes of a
    degree-p field are h/p apart), the first cell centre's distance of a finite-volume code whose
    cells are that spacing high."""
    return ufl.CellVolume(mesh) / ufl.FacetArea(mesh) / degree


def wall_nodes(space, facet_tags, wall_tag):
    """(P1 dofs of the facets tagged ``wall_tag``, y_p at each): y_p of the P1 fields of the wall
    functions (``wall_distance`` of degree 1), averaged over the wall at each dof with the
    weights of the P1 test function (int_wall y_p q ds / int_wall q ds). A velocity of degree p has
    its nodes h/p apart: its y_p is this divided by p (coupling.gas_vans, tfm.solver)."""
    msh = space.mesh
    dofs = fem.locate_dofs_topological(space, msh.topology.dim - 1, facet_tags.indices[facet_tags.values == wall_tag])
    ds = ufl.Measure("ds", domain=msh, subdomain_data=facet_tags)
    q = ufl.TestFunction(space)
    y_p = wall_distance(msh)
    local = []
    for w in (y_p, 1.0):
        vec = assemble_vector(fem.form(w * q * ds(wall_tag)))
        vec.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        vec.ghostUpdate(addv=PETSc.InsertMode.INSERT, mode=PETSc.ScatterMode.FORWARD)
        with vec.localForm() as values:   # owned and ghost entries: dofs holds both under MPI
            local.append(values.array[dofs].copy())
    return dofs, local[0] / local[1]


def realizable_eddy_viscosity(rho, k, eps, grad_u, c=STANDARD):
    """mu_t = rho C_mu k T, T = min(k/eps, REALIZABILITY/(sqrt(6) C_mu |S|)), |S| = (S:S)^(1/2)
    (Durbin 1996)."""
    return bounded_eddy_viscosity(rho, k, eps, strain_rate(grad_u), REALIZABILITY, c)


class GasTurbulence:
    """k, eps and mu_t of a gas: ``step(dt, t)`` after each accepted gas step; ``eddy_viscosity``
    the DG0 Function the gas stress reads."""

    def __init__(self, mesh, u_g, alpha_g, rho_g, mu_g, beta, model, inlet_dofs, inlet_speed, wall_dofs=None,
                 wall_distance=None, velocity_wall_distance=None, quadrature_degree=None, petsc_options=None):
        """``u_g``, ``alpha_g``: the gas velocity and fraction of the accepted state (Functions or UFL
        expressions, read when ``step`` runs); ``beta``: the gas-particle exchange coefficient of that
        state (UFL, kg/m3/s); ``model``: GasKEpsilon; ``inlet_dofs``: the P1 dofs of the inlet
        facets; ``inlet_speed``: t -> U(t) (m/s); ``wall_dofs``: the P1 dofs of walls that carry
        standard wall functions (coupling.turbulence.wall_function: u_tau from the wall law at the
        tangential speed of each, a distance ``velocity_wall_distance`` (m) from the wall, k and eps
        there from u_tau, eps at ``wall_distance``), or None (zero flux of both at every wall). The
        wall's u_tau is ``friction_velocity`` (P1, zero away from those dofs), for the gas's wall shear.
        ``quadrature_degree``, ``petsc_options``: those of KEpsilonStep (None: UFL's estimate, LU)."""
        self.model, self._inlet_speed = model, inlet_speed
        space = fem.FunctionSpace(mesh, ("Lagrange", 1))
        self._k_in, self._eps_in = fem.Constant(mesh, 0.0), fem.Constant(mesh, 0.0)
        bcs = ([fem.dirichletbc(self._k_in, inlet_dofs, space)], [fem.dirichletbc(self._eps_in, inlet_dofs, space)])
        self._wall_dofs, self._wall_distance = wall_dofs, wall_distance
        self._velocity_wall_distance = velocity_wall_distance
        self.friction_velocity = None
        if wall_dofs is not None:
            self._nu = _number(mu_g) / _number(rho_g)
            self.friction_velocity = fem.Function(space, name="gas_friction_velocity")
            self._k_wall, self._eps_wall = fem.Function(space), fem.Function(space)
            self._u_g = u_g
            self._wall_velocity_nodes = _nodes_at(u_g, space, wall_dofs)
            if self._wall_velocity_nodes is None:   # an expression: interpolated into P1 at each step
                self._u_nodes = fem.Function(fem.VectorFunctionSpace(mesh, ("Lagrange", 1)))
                self._u_at_nodes = fem.Expression(u_g, self._u_nodes.function_space.element.interpolation_points())
            # before the inlet's: the inlet's value wins on the corners
            bcs[0].insert(0, fem.dirichletbc(self._k_wall, wall_dofs))
            bcs[1].insert(0, fem.dirichletbc(self._eps_wall, wall_dofs))
        self.k_eps = KEpsilonStep(space, u_g, alpha_g, rho_g, mu_g, dt=1.0, k_bcs=bcs[0], eps_bcs=bcs[1],
                                  interaction=beta, production_limit=PRODUCTION_LIMIT, realizability=REALIZABILITY,
                                  quadrature_degree=quadrature_degree, petsc_options=petsc_options)
        self.eddy_viscosity = fem.Function(fem.FunctionSpace(mesh, ("DG", 0)), name="gas_eddy_viscosity")
        self._mu_t = fem.Expression(realizable_eddy_viscosity(rho_g, self.k_eps.k, self.k_eps.eps, ufl.grad(u_g)),
                                    self.eddy_viscosity.function_space.element.interpolation_points())
        self.reset()

    def reset(self):
        """The quiescent start: k = INITIAL_K, eps = C_mu^(3/4) k^(3/2)/l, mu_t from them."""
        self.k_eps.set_state(INITIAL_K, inlet_epsilon(INITIAL_K, self.model.length_scale))
        self._update_wall()
        self._update_viscosity()

    def step(self, dt, t):
        """k and eps over dt to time t (the inlet values of U(t)), then mu_t."""
        k_in = inlet_k(self._inlet_speed(t), self.model.intensity)
        self._k_in.value = max(k_in, INITIAL_K)
        self._eps_in.value = inlet_epsilon(float(self._k_in.value), self.model.length_scale)
        self._update_wall()
        self.k_eps.dt.value = dt
        self.k_eps.step()
        self._update_viscosity()

    def _update_wall(self):
        """u_tau, k and eps of the wall nodes from the gas speed there, |u| (its tangential part: the
        gas's wall penalty holds u . n = 0; coupling.turbulence.wall_function)."""
        if self._wall_dofs is None:
            return
        if self._wall_velocity_nodes is not None:
            speed = np.linalg.norm(self._u_g.x.array.reshape(-1, 2)[self._wall_velocity_nodes], axis=1)
        else:
            self._u_nodes.interpolate(self._u_at_nodes)
            speed = np.linalg.norm(self._u_nodes.x.array.reshape(-1, 2)[self._wall_dofs], axis=1)
        u_tau = log_law_friction_velocity(speed, self._velocity_wall_distance, self._nu)
        dofs = self._wall_dofs
        self.friction_velocity.x.array[dofs] = u_tau
        self._k_wall.x.array[dofs] = np.maximum(wall_k(u_tau, STANDARD.c_mu), self.k_eps.k_min)
        self._eps_wall.x.array[dofs] = np.maximum(wall_epsilon(u_tau, self._wall_distance), self.k_eps.eps_min)

    def _update_viscosity(self):
        self.eddy_viscosity.interpolate(self._mu_t)

    def state(self) -> dict:
        """The arrays a checkpoint keeps."""
        return {"k": self.k_eps.k.x.array.copy(), "eps": self.k_eps.eps.x.array.copy()}

    def load_state(self, arrays):
        """Restore k and eps of ``state()`` and mu_t from them."""
        self.k_eps.set_state(np.asarray(arrays["k"]), np.asarray(arrays["eps"]))
        self._update_wall()
        self._update_viscosity()
