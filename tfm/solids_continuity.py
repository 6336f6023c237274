"""Solids continuity on DG0 with upwind facet fluxes: conservative and bounded (seed 001 Eq. 1).

d(alpha_s)/dt + div(alpha_s u_s) = 0 (rho_s constant), one value of alpha_s per cell. Tested with
the cell indicators w of DG0 and integrated by parts, the flux through each interior facet is the
upwind value times u_s . n, counted once with each sign (DG0 with upwind facet fluxes):

    |K| (alpha_K^(n+1) - alpha_K^n)/dt = - sum_{facets e of K} int_e (u.n_K)^+ alpha_K^n - (u.n_K)^- alpha_nbr^n ds

written in UFL with un = (u.n + |u.n|)/2 as

    alpha w/dt dx = alpha^n w/dt dx - (un('+') alpha^n('+') - un('-') alpha^n('-')) jump(w) dS
                    - un alpha^n w ds + (u.n)^- alpha_in w ds.

Forward Euler: what leaves one cell enters its neighbour, so the total solids volume changes only by
boundary fluxes (none through walls where u_s . n = 0), to round-off. Each new value is a convex
combination of old ones when the Courant number sum_out int_e (u.n)^+ ds dt / |K| <= 1 and the
discrete velocity is divergence free, so 0 <= alpha_s <= max alpha_s^n <= alpha_max; where the
solids velocity converges (a settling bed) the packing limit is held by the frictional pressure in the
momentum equation, not by this transport step.
"""
import numpy as np
import ufl
from ufl.domain import extract_unique_domain
from dolfinx import fem
from dolfinx.fem.petsc import assemble_vector
from petsc4py import PETSc


def reconstructed(alpha, reconstruction, side=None):
    """alpha (1 + q . (x - x_c)) on a facet (one ``side`` of an interior facet, or the boundary), with
    ``reconstruction`` = (q, x_c) the relative limited slopes and cell centres of tfm.limited_slopes
    (lagged; the factor is >= 0); alpha itself without one (first-order upwind)."""
    if reconstruction is None:
        return alpha if side is None else alpha(side)
    slope, centre = reconstruction
    x = ufl.SpatialCoordinate(extract_unique_domain(slope))
    if side is None:
        return alpha * (1.0 + ufl.dot(slope, x - centre))
    return alpha(side) * (1.0 + ufl.dot(slope(side), x - centre(side)))


def upwind_flux_form(alpha_n, w, u, ds=ufl.ds, alpha_inflow=None, reconstruction=None, dS=ufl.dS):
    """Net outflow of alpha per cell tested with w: the facet terms of the module docstring.

    ``w`` may be a component of a mixed test function; ``ds`` is where solids may cross the boundary
    (the whole boundary by default; the coupled solver passes the outlet only, so walls are
    impermeable to the transport whatever the discrete wall velocity). ``reconstruction`` = (s, x_c)
    takes the upwind value from the limited linear reconstruction (``reconstructed``): second order
    where the field is smooth (numerics.tfm_solids_transport = 'muscl'). ``dS``: the interior facets'
    measure (weighted by 2 pi r in axisymmetric forms, tfm.form_geometry)."""
    n = ufl.FacetNormal(extract_unique_domain(w))
    un = 0.5 * (ufl.dot(u, n) + abs(ufl.dot(u, n)))
    plus, minus = reconstructed(alpha_n, reconstruction, "+"), reconstructed(alpha_n, reconstruction, "-")
    form = ((un("+") * plus - un("-") * minus) * ufl.jump(w) * dS
            + un * reconstructed(alpha_n, reconstruction) * w * ds)
    if alpha_inflow is not None:
        form -= 0.5 * (ufl.dot(u, n) - abs(ufl.dot(u, n))) * alpha_inflow * w * ds
    return form


def outflow_rate_form(alpha, u, ds, reconstruction=None):
    """int (u.n)^+ alpha ds over ``ds`` (m2/s per metre of depth in 2D): the boundary term of
    ``upwind_flux_form`` with w = 1, the rate at which the solids volume leaves through ``ds``.
    Evaluated at the new state of a step of the implicit transport, dt times it is exactly what that
    step removed, so the solids volume plus the cumulative outflow stays constant to round-off."""
    n = ufl.FacetNormal(extract_unique_domain(alpha))
    return 0.5 * (ufl.dot(u, n) + abs(ufl.dot(u, n))) * reconstructed(alpha, reconstruction) * ds


ROUNDOFF = 1e-12
"""Bound excursions up to this size are round-off of the convex update and are reset onto the bound."""


class SolidsContinuity:
    """Explicit upwind transport of a DG0 alpha_s by a velocity u (UFL expression, may change in time).

    ``step(alpha, dt)`` updates ``alpha`` (a DG0 Function) in place. Forms are compiled once."""

    def __init__(self, alpha, u, ds=ufl.ds, alpha_inflow=None):
        V = alpha.function_space
        self.alpha = alpha
        self.w = ufl.TestFunction(V)
        self._flux = fem.form(upwind_flux_form(alpha, self.w, u, ds, alpha_inflow))
        n = ufl.FacetNormal(V.mesh)
        un = 0.5 * (ufl.dot(u, n) + abs(ufl.dot(u, n)))
        self._outflow = fem.form((un("+") * self.w("+") + un("-") * self.w("-")) * ufl.dS + un * self.w * ds)
        self._volume = assemble_vector(fem.form(self.w * ufl.dx))
        self._volume.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        self._n_owned = V.dofmap.index_map.size_local

    def _assemble(self, form):
        vec = assemble_vector(form)
        vec.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        return vec

    def courant(self, dt):
        """Largest dt sum_out int (u.n)^+ ds / |K| over the cells (must be <= 1)."""
        with self._assemble(self._outflow).localForm() as out, self._volume.localForm() as vol:
            local = float(np.max(dt * out.array[:self._n_owned] / vol.array[:self._n_owned], initial=0.0))
        return self.alpha.function_space.mesh.comm.allreduce(local, op=max)

    def step(self, dt, upper=None):
        """alpha <- alpha - dt (net outflow)/|K|; returns the largest excursion outside [0, upper].

        Excursions up to ROUNDOFF (round-off of the convex combination) are reset onto the bound;
        larger ones are left in place, so the caller sees them (returned value)."""
        flux = self._assemble(self._flux)
        a = self.alpha.x.array
        owned = slice(0, self._n_owned)
        with flux.localForm() as f, self._volume.localForm() as vol:
            a[owned] -= dt * f.array[owned] / vol.array[owned]
        excess = max(0.0, -float(a[owned].min(initial=0.0)))
        a[owned] = np.where((a[owned] < 0.0) & (a[owned] >= -ROUNDOFF), 0.0, a[owned])
        if upper is not None:
            excess = max(excess, float(a[owned].max(initial=upper)) - upper)
            a[owned] = np.where((a[owned] > upper) & (a[owned] <= upper + ROUNDOFF), upper, a[owned])
        self.alpha.x.scatter_forward()
        comm = self.alpha.function_space.mesh.comm
        return comm.allreduce(excess, op=max)
