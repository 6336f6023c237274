"""The transported granular temperature (seed 001 Eqs. 3-4) as one linear DG0 step after each
accepted momentum step of the coupled solver (effect granular-temperature-pde).

    3/2 [d(alpha_s rho_s Theta)/dt + div(alpha_s rho_s Theta u_s)]
        = (-p_s I + tau_s):grad u_s + div(k_Theta grad Theta) - gamma_Theta - 3 beta Theta

with the new alpha_s, u_s, u_g of the step and the closures of tfm.closures at the old Theta^n:

- accumulation and convection as the solids continuity (tfm.solids_continuity): backward Euler,
  implicit upwind facet fluxes of alpha_s Theta, so a uniform Theta is transported exactly with the
  discrete solids mass; cells without solids carry the momentum floor fraction (ALPHA_FLOOR) so that
  every row has a mass;
- conduction div(k grad Theta): the two-point flux avg(k) [Theta] [v] / |(x_c+ - x_c-) . n| on
  interior facets, x_c the cell centroids (cell-centred finite volumes; exact for the flux normal to
  the line of centres). Until 2026-12-17 it divided by avg(h), the mean cell diameter, which on
  triangles is not the centre distance: the conduction of a Theta wave was 0.42 of the kinetic-theory
  rate on right triangles (tests/tfm/test_closure_physics.py); walls are adiabatic unless the wall is Johnson-Jackson, whose flux
  q_w (tfm.closures.johnson_jackson_wall.wall_energy_flux) enters with its slip production explicit
  and its wall-collision dissipation implicit, C sqrt(Theta^n) Theta;
- sinks implicit: dissipation gamma = D Theta^(3/2) linearised as D sqrt(Theta^n) Theta (Eq. 4),
  exchange 3 beta Theta, and the expansion part p_s div u_s > 0 of the pressure work (p_s / Theta
  does not depend on Theta, Lun et al. 1984);
- sources explicit and non-negative: tau_s : grad u_s = 2 mu_s D:D + (lambda_s - 2/3 mu_s)(tr D)^2
  with the kinetic-collisional viscosities (the frictional viscosity stays out of the balance, as in
  MFIX's Schaeffer model), and the compression work -p_s div u_s > 0.

The matrix is then an M-matrix (positive diagonal, non-positive neighbours) and the right-hand side
non-negative, so Theta^(n+1) >= 0 at every step without clipping. Above, Theta is capped by
tfm.theta_bounds (dilute cells; ``capped_cells`` counts where the cap acted in the last step). The momentum step of the next
time step uses this Theta (lagged): it enters the solids pressure and viscosities as a known field.
"""
from __future__ import annotations

import numpy as np
import ufl
from dolfinx import fem
from dolfinx.fem.petsc import assemble_matrix, assemble_vector, create_matrix, create_vector
from petsc4py import PETSc

from coupling.fem.petsc_options import configure
from meshes import tags
from tfm.closures.granular_energy import CONDUCTIVITIES, dissipation_coefficient, viscous_stress
from tfm.closures.granular_viscosity import VISCOSITIES, bulk_viscosity_lun
from tfm.closures.johnson_jackson_wall import wall_energy_flux, wall_shear_coefficient
from tfm.closures.radial_distribution import radial_distribution_lun
from tfm.closures.solids_pressure import solids_pressure_lun
from tfm.closures.strain_rate import strain_rate
from tfm.coupled_forms import exchange_coefficient, momentum_fraction
from tfm.form_geometry import PLANAR
from tfm.params import JohnsonJacksonWall
from tfm.solids_continuity import upwind_flux_form
from tfm.theta_bounds import theta_cap

CONDUCTIVITY_THETA_FLOOR = 1e-10
"""Added (m2/s2) to Theta^n inside k_Theta ~ sqrt(Theta): a cold bed still conducts a little."""


def centre_distance(mesh):
    """|(x_c+ - x_c-) . n| on interior facets: the distance between the centroids of the two cells,
    normal to the facet (the two-point flux's length)."""
    V0 = fem.VectorFunctionSpace(mesh, ("DG", 0))
    centres = fem.Function(V0)
    centres.interpolate(lambda x: x[:mesh.geometry.dim])
    n = ufl.FacetNormal(mesh)
    return abs(ufl.dot(centres("+") - centres("-"), n("+")))


class GranularEnergyStep:
    """Assembles and solves the module docstring's DG0 system; ``step()`` overwrites ``theta``.

    ``w``, ``w_n``: the coupled solver's new and old mixed states (u_g, u_s, p, alpha_s); ``theta``:
    the DG0 Function holding Theta^n on entry and Theta^(n+1) after ``step``; ``c``: its constants;
    ``pde``: tfm.params.GranularTemperaturePDE; ``ds``: the tagged boundary measure; ``wall_velocity``:
    the velocity u_w of the WALL facets (a Function; None: at rest), against which the Johnson-Jackson
    slip u_s - u_w is measured; ``geometry``: the coordinates' operators (tfm.form_geometry), whose
    measures ``dx`` and ``ds`` already are (weighted by 2 pi r when axisymmetric)."""

    def __init__(self, w, w_n, theta, c, closures, pde, solids_wall, ds, dx=ufl.dx, front_back_gap=None,
                 wall_velocity=None, geometry=PLANAR):
        self.theta = theta
        Q = theta.function_space
        T, v = ufl.TrialFunction(Q), ufl.TestFunction(Q)
        u_g, u_s, _, alpha_s = ufl.split(w)
        alpha_sn = ufl.split(w_n)[3]
        a, a_n = momentum_fraction(alpha_s), momentum_fraction(alpha_sn)
        th_n = ufl.max_value(theta, 0.0)
        g0 = radial_distribution_lun(a, c.alpha_max)

        k = CONDUCTIVITIES[pde.conductivity](a, c.rho_s, c.d, th_n + CONDUCTIVITY_THETA_FLOOR, c.e, g0)
        args = (a, c.rho_s, c.d, th_n, c.e, g0)
        mu = VISCOSITIES[closures.granular_viscosity](*args)
        lam = bulk_viscosity_lun(*args) if closures.bulk_viscosity is not None else 0.0 * a
        D = strain_rate(u_s, geometry.grad)
        viscous_production = ufl.inner(viscous_stress(mu, lam, D), D)
        pressure_per_theta = solids_pressure_lun(a, c.rho_s, 1.0, c.e, g0)
        div_u = geometry.div(u_s)
        dS = geometry.measure(ufl.dS)
        beta = exchange_coefficient(closures, c, alpha_s, u_g, u_s)

        form = (1.5 * c.rho_s * (a * T - a_n * th_n) / c.dt * v * dx
                + 1.5 * c.rho_s * upwind_flux_form(a * T, v, u_s, ds(tags.OUTLET), dS=dS)
                + ufl.avg(k) * ufl.jump(T) * ufl.jump(v) / centre_distance(Q.mesh) * dS
                + (dissipation_coefficient(a, c.rho_s, c.d, c.e, g0) * ufl.sqrt(th_n) + 3.0 * beta
                   + pressure_per_theta * ufl.max_value(div_u, 0.0)) * T * v * dx
                - (viscous_production + pressure_per_theta * th_n * ufl.max_value(-div_u, 0.0)) * v * dx)
        if isinstance(solids_wall, JohnsonJacksonWall):
            n = ufl.FacetNormal(Q.mesh)
            relative = u_s if wall_velocity is None else u_s - wall_velocity
            slip = relative - ufl.dot(relative, n) * n
            wall = self._wall_flux(a, c, g0, th_n, solids_wall, T, slip)
            form += wall * v * ds(tags.WALL)
            if front_back_gap is not None:  # both front and back walls, over the depth (tfm.front_back_walls)
                form += 2.0 / front_back_gap * self._wall_flux(a, c, g0, th_n, solids_wall, T, u_s) * v * dx
        self.a, self.L = fem.form(ufl.lhs(form)), fem.form(ufl.rhs(form))
        self._alpha_dofs = w.function_space.sub(3).collapse()[1]
        self._w = w
        self.capped_cells = 0
        self.A = create_matrix(self.a)
        self.b = create_vector(self.L)
        self.ksp = PETSc.KSP().create(Q.mesh.comm)
        self.ksp.setOperators(self.A)
        self.ksp.setType("preonly")
        pc = self.ksp.getPC()
        pc.setType("lu")
        pc.setFactorSolverType("mumps")
        configure(self.ksp, "tfm_theta_")

    def _alpha_values(self):
        """alpha_s per cell of the new state (DG0 dofs in the order of theta's space)."""
        return self._w.x.array[self._alpha_dofs]

    @staticmethod
    def _wall_flux(a, c, g0, th_n, wall, T, slip):
        """-q_w of tfm.closures.johnson_jackson_wall with its dissipation implicit, C sqrt(Theta^n) T,
        and its slip production c_w |slip|^2 explicit (the wall's term of the weak form, per area)."""
        specularity = wall.specularity_at(ufl.sqrt(ufl.inner(slip, slip)), th_n)
        production = wall_shear_coefficient(a, c.rho_s, th_n, g0, c.alpha_max, specularity) * ufl.inner(slip, slip)
        per_theta_3_2 = -wall_energy_flux(a, c.rho_s, 1.0, g0, c.alpha_max, specularity,
                                          wall.restitution_wall, 0.0)
        return per_theta_3_2 * ufl.sqrt(th_n) * T - production

    def step(self):
        """Theta^(n+1) from the solver's accepted state; returns it (the ``theta`` Function)."""
        self.A.zeroEntries()
        assemble_matrix(self.A, self.a)
        self.A.assemble()
        with self.b.localForm() as local:
            local.set(0.0)
        assemble_vector(self.b, self.L)
        self.b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        self.ksp.solve(self.b, self.theta.vector)
        theta = self.theta.x.array
        cap = theta_cap(np.maximum(self._alpha_values(), 0.0), np.minimum)
        self.capped_cells = int(np.count_nonzero(theta > cap))
        np.minimum(theta, cap, out=theta)
        self.theta.x.scatter_forward()
        return self.theta
