"""Residual of one backward-Euler step of the coupled two-fluid model (seed 001 Eqs. 1-2).

Unknowns of step n -> n+1, one mixed Function w = (u_g, u_s, p, alpha_s): velocities P2 (or P1 with
the PSPG term of tfm.pressure_stabilisation added to the mixture equation), gas pressure P1 (shared
by both phases), solids fraction DG0; alpha_g = 1 - alpha_s. Tested with (v_g, v_s, q, r):

  gas      a_g rho_g [(u_g - u_g^n)/dt + (grad u_g) u_g] = -a_g grad p + div tau_g + a_g rho_g g
                                                          + beta (u_s - u_g)
  solids   a rho_s [(u_s - u_s^n)/dt + (grad u_s) u_s] = -a grad p - grad P_s(alpha_s) + div tau_s
                                                          + a rho_s g + beta (u_g - u_s)
  (Eq. 2 in advective form, tfm.phase_momentum: continuity removes the u d(alpha rho)/dt terms; or,
  ``solids_convection`` 'skew-symmetric', with half the solids continuity residual times u added back,
  tfm.phase_momentum.skew_convection)
  mixture  div(a_g u_g + alpha_s u_s) = 0        (sum of the phase continuities, a_g + alpha_s = 1)
  solids continuity (alpha_s - alpha_s^n)/dt + div_h(alpha_s u_s) = 0   (DG0, upwind facet fluxes)

All four are solved together (Newton, tfm.solver), so
- drag is fully implicit in both velocities: the monolithic counterpart of partial elimination
  (Syamlal 1993; Passalacqua & Fox 2011), stiff beta neither limits dt nor needs under-relaxation;
- the solids pressure P_s = p_s,kin(alpha_s, Theta^n) + p_fr(alpha_s) is implicit through the new
  volume fraction, whose transport uses the new solids velocity: the packing limit is held by the
  frictional pressure, the discrete analogue of the dP_s/dalpha_s term in the
  alpha equation of Passalacqua & Fox (2011, Sec. 3);
- the solids continuity is implicit upwind: every interior facet flux leaves one cell and enters
  its neighbour, so the total solids volume changes only by the outlet flux, to round-off, after
  any Newton iterate (the flux terms cancel and the rest is linear in alpha_s); and with u_s given
  its matrix is an M-matrix, so the converged alpha_s >= 0 for any dt.

In the solids momentum a = max(alpha_s, ALPHA_FLOOR) (twoPhaseEulerFoam's alphaMin): empty cells
carry "virtual" particles at the floor fraction that follow drag and buoyancy, so the system is never
singular; gravity acts on alpha_s itself (virtual particles falling freely through the freeboard onto
the bed surface made the step diverge), as do the continuity equations. beta, g0 and the alpha_s
of the viscosities are lagged at the old state (Picard in time), as is the strain of the frictional
viscosity (bounded by MU_FRICTION_MAX); Theta is whatever the caller passes: tfm.solver passes the
algebraic Theta of the new u_s and alpha_s (implicit, tfm.solver.IMPLICIT_THETA), since a lagged
Theta made the kinetic-collisional pressure flip-flop, or the transported Theta of the last step.

Advection of each phase is stabilised by SUPG (``streamline_upwind``: consistent, along the
streamlines only; the default since 2026-12-17) or by the lagged isotropic artificial viscosity
UPWIND_VISCOSITY (``upwind_stress``, the earlier default, kept for comparison: it is not consistent
and widened the spout, docs/tfm.md). With front and back walls (a pseudo-2D slot,
tfm.front_back_walls) each phase has the linear sink of their depth-averaged shear. Beyond the
packing limit the solids pressure has the soft bound of tfm.closures.frictional_stress.

The forms are written once for planar (x, z) and axisymmetric (r, z) beds: the stresses and the
gradients they are contracted with come from ``geometry`` (tfm.form_geometry: 3x3 with the hoop
components u_r/r when axisymmetric) and the measures carry its weight (2 pi r); advection and the
streamline derivatives are the plane's in both (no swirl).
"""
import ufl

from coupling.closures.drag import law_for
from coupling.closures.math_ops import UFL_OPS
from tfm.closures.frictional_stress import (frictional_pressure_johnson_jackson, frictional_pressure_ktgf,
                                            frictional_viscosity_schaeffer, frictional_viscosity_srivastava_sundaresan,
                                            packing_pressure)
from tfm.closures.granular_energy import viscous_stress
from tfm.closures.granular_viscosity import VISCOSITIES, bulk_viscosity_lun
from tfm.closures.radial_distribution import radial_distribution_lun
from tfm.closures.solids_pressure import solids_pressure_lun
from tfm.closures.strain_rate import second_invariant_deviatoric, strain_rate
from tfm.form_geometry import PLANAR
from tfm.front_back_walls import sink
from tfm.params import FrictionalPressureJohnsonJackson, FrictionalPressureKTGF, FrictionalViscositySrivastavaSundaresan
from tfm.phase_momentum import gas_stress, phase_momentum_residual
from tfm.pressure_stabilisation import pressure_stabilisation, stabilisation_parameter
from tfm.solids_continuity import upwind_flux_form

ALPHA_FLOOR = 1e-6
"""Floor of alpha_s in the solids momentum coefficients (inertia, buoyancy, gravity, drag)."""

SOLIDS_VISCOSITY_FLOOR = 0.05
"""Pa s per unit solids fraction added to mu_s: without it, dilute solids at Theta = 0 have neither
pressure nor viscosity, the inviscid two-fluid system is ill-posed and grid-scale velocity modes grow
at a rate independent of dt (seen at the top of a settling bed). 0.05 Pa s is below the kinetic
viscosity of these beads at Theta = 0.01 m2/s2 (about 0.1 Pa s at alpha_s = 0.3)."""

UPWIND_VISCOSITY = 0.25
"""Artificial viscosity alpha rho UPWIND_VISCOSITY |u^n| h added to each phase (h the cell diameter,
u^n the old velocity, lagged): the streamline diffusion of first-order upwinding, |u| h_node / 2 with
the P2 node spacing h/2. Without it the Galerkin P2 advection of the nearly inviscid dilute solids
(and of the jet) has cell Peclet numbers of 10^2-10^4 and the virtual particles above a bed surface
develop grid-scale velocities that grow without bound (|u_s| 0.2 -> 190 m/s in 0.02 s)."""

DILUTE_FRACTION = 0.12
"""alpha_s below which the solids advection 'supg-dilute-viscosity' blends SUPG into the upwind
viscosity (``dilute_weight``)."""

SLIP_FLOOR = 1e-8
"""Added (squared) under the slip's square root: |u_g - u_s| is smooth at zero slip."""


def momentum_fraction(alpha_s):
    """a = max(alpha_s, ALPHA_FLOOR): the solids fraction of the solids momentum balance."""
    return ufl.max_value(alpha_s, ALPHA_FLOOR)


def exchange_coefficient(closures, c, alpha_s, u_g, u_s):
    """beta(alpha_g, |u_g - u_s|) of the chosen drag law (coupling.closures.drag, seed 001 Eqs. 22-28)."""
    slip = ufl.sqrt(ufl.inner(u_g - u_s, u_g - u_s) + SLIP_FLOOR ** 2)
    alpha_g = 1.0 - momentum_fraction(alpha_s)
    return law_for(closures.drag)(UFL_OPS, alpha_g, slip, c.d, c.rho_g, c.mu_g)


def frictional_pressure(closures, c, alpha_s, theta, g0):
    """p_fr of the scene's frictional-pressure effect (tfm.closures.frictional_stress), 0 without one:
    Johnson-Jackson with its gap floor, or the kinetic-theory pressure above alpha_fr (based-ktgf)."""
    fp = closures.frictional_pressure
    if fp is None:
        return 0.0 * alpha_s
    if isinstance(fp, FrictionalPressureKTGF):
        return frictional_pressure_ktgf(alpha_s, fp.friction_packing_limit, c.rho_s, theta, c.e, g0)
    return frictional_pressure_johnson_jackson(alpha_s, fp.friction_packing_limit, c.alpha_max, fp.Fr, fp.n, fp.p,
                                               fp.gap_floor)


def solids_pressure(closures, c, alpha_s, theta, alpha_s_old):
    """P_s = p_s,Lun(alpha_s, Theta, g0(alpha_s_old)) [+ p_fr(alpha_s) of Johnson-Jackson] + p_pack(alpha_s)
    (seed 001 Table 2; the based-ktgf frictional pressure is the Lun pressure itself, counted once; the
    soft packing bound of tfm.closures.frictional_stress.packing_pressure); g0 is lagged (its
    derivative is infinite at alpha_s = 0)."""
    g0 = radial_distribution_lun(alpha_s_old, c.alpha_max)
    pressure = solids_pressure_lun(alpha_s, c.rho_s, theta, c.e, g0) + packing_pressure(alpha_s, c.alpha_max)
    if isinstance(closures.frictional_pressure, FrictionalPressureJohnsonJackson):
        pressure = pressure + frictional_pressure(closures, c, alpha_s, theta, g0)
    return pressure


def solids_viscosities(closures, c, alpha_s, theta, u_s_old, theta_old=None, grad=ufl.grad):
    """(mu_s, lambda_s) with mu_s = mu_kin-col + mu_fr + SOLIDS_VISCOSITY_FLOOR a, all at the old state
    (alpha_s, Theta, u_s_old) (MFIX guide; Schaeffer 1987). The frictional pressure inside mu_fr takes
    ``theta_old`` (default ``theta``): with the implicit algebraic Theta, a based-ktgf pressure
    p_s(Theta(u_s)) over sqrt(I_2D(u_s_old)) made the first Newton step of a bed at rest fail.
    ``grad``: the gradient of the coordinates (tfm.form_geometry) in the strain of I_2D."""
    g0 = radial_distribution_lun(alpha_s, c.alpha_max)
    args = (alpha_s, c.rho_s, c.d, theta, c.e, g0)
    mu = VISCOSITIES[closures.granular_viscosity](*args)
    fv = closures.frictional_viscosity
    if fv is not None:
        i2d = second_invariant_deviatoric(strain_rate(u_s_old, grad))
        p_fr = frictional_pressure(closures, c, alpha_s, theta if theta_old is None else theta_old, g0)
        if isinstance(fv, FrictionalViscositySrivastavaSundaresan):
            mu = mu + frictional_viscosity_srivastava_sundaresan(p_fr, alpha_s, fv.friction_packing_limit, i2d,
                                                                 theta, c.d, fv.angle_of_internal_friction)
        else:
            mu = mu + frictional_viscosity_schaeffer(p_fr, alpha_s, fv.friction_packing_limit, i2d,
                                                     fv.angle_of_internal_friction)
    lam = bulk_viscosity_lun(*args) if closures.bulk_viscosity is not None else 0.0 * alpha_s
    return mu + momentum_fraction(alpha_s) * SOLIDS_VISCOSITY_FLOOR, lam


def solids_viscous_stress(closures, c, alpha_s, theta, u_s_old, u_s, grad=ufl.grad):
    """tau_s(u_s) = 2 mu_s D + (lambda_s - 2/3 mu_s) tr D I with the viscosities of
    ``solids_viscosities`` (old state); ``grad`` as there."""
    mu, lam = solids_viscosities(closures, c, alpha_s, theta, u_s_old, grad=grad)
    return viscous_stress(mu, lam, strain_rate(u_s, grad))


def artificial_viscosities(closures, alpha_s, u_g, u_s, h, rho_g, rho_s, gas_advection, solids_advection):
    """{'solids': mu_art,s[, 'gas': mu_art,g]} (Pa s): the isotropic artificial viscosities in the
    momentum of each phase, SOLIDS_VISCOSITY_FLOOR a (+ the upwind viscosity of ``upwind_stress`` where
    the solids advection uses it) and, only where the gas advection uses it, the gas upwind viscosity
    (with SUPG the gas has none). For output beside the kinetic-theory viscosity."""
    a = momentum_fraction(alpha_s)
    out = {"solids": SOLIDS_VISCOSITY_FLOOR * a}
    if solids_advection == "upwind-viscosity":
        out["solids"] = out["solids"] + upwind_viscosity(a, rho_s, u_s, h)
    elif solids_advection == "supg-dilute-viscosity":
        out["solids"] = out["solids"] + dilute_weight(alpha_s) * upwind_viscosity(a, rho_s, u_s, h)
    if gas_advection == "upwind-viscosity":
        out["gas"] = upwind_viscosity(1.0 - alpha_s, rho_g, u_g, h)
    return out


def dilute_weight(alpha_sn):
    """w = (1 - alpha_s^n / DILUTE_FRACTION)^2 below DILUTE_FRACTION, 0 above: the share of the upwind
    viscosity (and 1 - w that of SUPG) in the solids advection 'supg-dilute-viscosity'. Where the
    solids are (alpha_s >= 0.05: bed, spout, fountain core) their advection is stabilised by SUPG
    alone (consistent); in the dilute limit, down to the floor-fraction "virtual" particles of the
    freeboard, whose pressureless, nearly inviscid momentum SUPG alone let grow to 10^3 m/s
    (docs/tfm.md), by the upwind viscosity, as the first-order schemes of twoPhaseEulerFoam and
    MFiX treat them."""
    x = ufl.max_value(1.0 - alpha_sn / DILUTE_FRACTION, 0.0)
    return x * x


def upwind_viscosity(alpha_n, rho, u_n, h):
    """mu_up = alpha^n rho UPWIND_VISCOSITY |u^n| h (Pa s)."""
    return alpha_n * rho * UPWIND_VISCOSITY * ufl.sqrt(ufl.inner(u_n, u_n) + SLIP_FLOOR ** 2) * h


def upwind_stress(alpha_n, rho, u_n, u, h, grad=ufl.grad):
    """2 mu_up D(u) with mu_up = alpha^n rho UPWIND_VISCOSITY |u^n| h (lagged; see UPWIND_VISCOSITY);
    ``grad`` the gradient of the coordinates (tfm.form_geometry)."""
    return 2.0 * upwind_viscosity(alpha_n, rho, u_n, h) * strain_rate(u, grad)


def streamline_upwind(alpha_n, rho, mu, beta, u_n, h, dt, v, residual, dx):
    """SUPG (Brooks & Hughes, Comput. Methods Appl. Mech. Eng. 32 (1982) 199; Tezduyar 1992) of one
    phase: the strong momentum residual R tested with the streamline derivative of the test function,

        s(w; v) = tau_m R . (grad v) u^n dx,
        tau_m = [(2/dt)^2 + (2 |u^n|/h)^2 + (4 mu/(alpha rho h^2))^2 + (beta/(alpha rho))^2]^(-1/2)  (s),

    (alpha, u^n, mu lagged; steady without dt: no 2/dt term; mu is the phase's dynamic viscosity per
    unit volume of mixture, so mu/(alpha rho) is its kinematic viscosity). Consistent (R = 0 for the
    exact solution) and diffusive along u^n only: at high cell Peclet number it acts as a streamline
    viscosity alpha rho |u| h / 2, with no crosswind part to spread a jet; where drag dominates (inside
    a bed) tau_m -> alpha rho/beta and the term vanishes with the residual."""
    speed2 = ufl.inner(u_n, u_n) + SLIP_FLOOR ** 2
    nu = mu / (alpha_n * rho)
    rate2 = 4.0 * speed2 / h ** 2 + (4.0 * nu / h ** 2) ** 2 + (beta / (alpha_n * rho)) ** 2
    if dt is not None:
        rate2 = rate2 + (2.0 / dt) ** 2
    tau_m = 1.0 / ufl.sqrt(rate2)
    return tau_m * ufl.inner(residual, ufl.grad(v) * u_n) * dx


def coupled_residual(w, w_n, tests, theta, c, closures, dx, ds_outflow, ds_all, stabilise_pressure=False,
                     gas_advection="supg", solids_advection="supg", front_back=None, theta_old=None,
                     sources=None, reconstruction=None, ds_periodic=None, pspg_tau="transient",
                     gas_eddy_viscosity=None, geometry=PLANAR, dS=ufl.dS, solids_convection="advective"):
    """F(w; tests) of the module docstring; ``c`` holds the fem.Constants (dt, rho_g, mu_g, rho_s, d,
    e, alpha_max, gravity vector g), ``ds_outflow`` the boundary solids may leave through, ``ds_all``
    the whole boundary (mixture-flux boundary term). ``stabilise_pressure`` adds to the mixture
    continuity the equal-order pressure stabilisation of tfm.pressure_stabilisation with the gas
    momentum residual (P1-P1 elements). ``gas_advection`` and ``solids_advection``
    (tfm.params.ADVECTION) stabilise each phase's advection by the isotropic ``upwind_stress`` or by
    ``streamline_upwind`` (SUPG). ``front_back`` = (k_g, k_s), the sink coefficients of the front and
    back walls (tfm.front_back_walls, lagged), or None: f_q = -k_q u_q in each phase's momentum.
    ``theta_old``: the last step's Theta, for the frictional pressure of the frictional viscosity.
    ``sources`` = (f_g, f_s, g_mixture, g_alpha), body sources of the four equations (a manufactured
    solution's, tfm.production_mms), or None: subtracted from the Galerkin terms and from the strong
    residuals of SUPG and PSPG, so that the stabilisation stays consistent with them.
    ``reconstruction`` = (s, x_c): the solids fraction's facet values from the limited slopes of
    tfm.limited_slopes (lagged), or None (first-order upwind).
    ``pspg_tau``: the PSPG parameter of tfm.pressure_stabilisation, "transient" (alpha rho/dt in
    it) or "steady" (2 alpha rho |u_g^n|/h instead: free of dt; tfm.params.PSPG_TAU).
    ``gas_eddy_viscosity``: mu_t of the gas's k-epsilon model (coupling.turbulence.gas_model, lagged), added to
    mu_g in the gas stress and in the stabilisation parameters, or None (laminar gas).
    ``ds_periodic``: the sides of a strip periodic in x (tfm.solver ``periodic_sides``), where each
    phase keeps the traction of its interior stress, -(sigma n) . v ds: no condition there, so that a
    flow independent of x satisfies the side rows as it does the periodic ones; or None.
    ``geometry``: the coordinates' operators (tfm.form_geometry.Planar or Axisymmetric) of the
    stresses and their contraction with the test functions; ``dx``, ``ds_*`` and ``dS`` (the interior
    facets of the solids flux) are then that geometry's measures (weighted by 2 pi r when axisymmetric).
    ``solids_convection``: 'advective' or 'skew-symmetric' (tfm.params.SOLIDS_CONVECTION; the latter
    tfm.phase_momentum.skew_convection, its boundary term over ``ds_all``)."""
    u_g, u_s, p, alpha_s = ufl.split(w)
    u_gn, u_sn, _, alpha_sn = ufl.split(w_n)
    v_g, v_s, q, r = tests
    alpha_g, alpha_gn = 1.0 - alpha_s, 1.0 - alpha_sn
    a, a_n = momentum_fraction(alpha_s), momentum_fraction(alpha_sn)
    beta = exchange_coefficient(closures, c, alpha_sn, u_gn, u_sn)
    h = ufl.CellDiameter(extract_domain(w))
    k_g, k_s = front_back if front_back is not None else (None, None)
    grad = geometry.grad
    mu_s, lam_s = solids_viscosities(closures, c, alpha_sn, theta, u_sn, theta_old, grad)
    sigma_s = (viscous_stress(mu_s, lam_s, strain_rate(u_s, grad))
               - solids_pressure(closures, c, alpha_s, theta, alpha_sn) * geometry.identity())
    if solids_advection == "upwind-viscosity":
        sigma_s = sigma_s + upwind_stress(a_n, c.rho_s, u_sn, u_s, h, grad)
    elif solids_advection == "supg-dilute-viscosity":
        sigma_s = sigma_s + dilute_weight(alpha_sn) * upwind_stress(a_n, c.rho_s, u_sn, u_s, h, grad)

    mu_g = c.mu_g if gas_eddy_viscosity is None else c.mu_g + gas_eddy_viscosity
    tau_g = gas_stress(alpha_g, mu_g, u_g, grad)
    if gas_advection == "upwind-viscosity":
        tau_g = tau_g + upwind_stress(alpha_gn, c.rho_g, u_gn, u_g, h, grad)
    gas = phase_momentum_residual(u_g, v_g, p, alpha_g, c.rho_g, tau_g, beta, u_s,
                                  c.g, dx=dx, u_n=u_gn, alpha_n=alpha_gn, dt=c.dt, advective=True, grad=grad)
    f_g, f_s, g_mix, g_alpha = sources if sources is not None else (None,) * 4
    r_g = gas_strong_residual(u_g, u_gn, p, alpha_g, beta, u_s, c)
    if f_g is not None:
        gas -= ufl.inner(f_g, v_g) * dx
        r_g = r_g - f_g
    if k_g is not None:
        gas += sink(k_g, u_g, v_g) * dx
        r_g = r_g + k_g * u_g
    if gas_advection == "supg":
        gas += streamline_upwind(alpha_gn, c.rho_g, alpha_gn * mu_g, beta, u_gn, h, c.dt, v_g, r_g, dx)
    gravity_on_solids = ufl.max_value(alpha_s, 0.0) / a * c.g  # a (alpha_s/a) rho_s g = alpha_s rho_s g
    solids = phase_momentum_residual(u_s, v_s, p, a, c.rho_s, sigma_s, beta, u_g, gravity_on_solids, dx=dx,
                                     u_n=u_sn, alpha_n=a_n, dt=c.dt, advective=True, grad=grad,
                                     skew_ds=ds_all if solids_convection == "skew-symmetric" else None)
    if k_s is not None:
        solids += sink(k_s, u_s, v_s) * dx
    if f_s is not None:
        solids -= ufl.inner(f_s, v_s) * dx
    if solids_advection in ("supg", "supg-dilute-viscosity"):
        r_s = solids_strong_residual(u_s, u_sn, p, a, alpha_s, beta, u_g, c)
        if k_s is not None:
            r_s = r_s + k_s * u_s
        if f_s is not None:
            r_s = r_s - f_s
        if solids_advection == "supg-dilute-viscosity":
            r_s = (1.0 - dilute_weight(alpha_sn)) * r_s
        solids += streamline_upwind(a_n, c.rho_s, mu_s, beta, u_sn, h, c.dt, v_s, r_s, dx)
    n = ufl.FacetNormal(extract_domain(w))
    if ds_periodic is not None:
        gas -= ufl.inner(tau_g * n, v_g) * ds_periodic
        solids -= ufl.inner(sigma_s * n, v_s) * ds_periodic
    gas += backflow_stabilisation(alpha_gn, c.rho_g, u_gn, u_g, v_g, n, ds_outflow)
    solids += backflow_stabilisation(a_n, c.rho_s, u_sn, u_s, v_s, n, ds_outflow)
    mixture_flux = alpha_g * u_g + alpha_s * u_s
    mixture = -ufl.inner(mixture_flux, ufl.grad(q)) * dx + ufl.inner(mixture_flux, n) * q * ds_all
    if stabilise_pressure:
        if pspg_tau == "steady":
            speed = ufl.sqrt(ufl.inner(u_gn, u_gn) + SLIP_FLOOR ** 2)
            tau = stabilisation_parameter(alpha_gn, c.rho_g, mu_g, beta, h, speed=speed)
        else:
            tau = stabilisation_parameter(alpha_gn, c.rho_g, mu_g, beta, h, c.dt)
        mixture += pressure_stabilisation(tau, r_g, q, dx)
    transport = (alpha_s - alpha_sn) / c.dt * r * dx + upwind_flux_form(alpha_s, r, u_s, ds_outflow,
                                                                         reconstruction=reconstruction, dS=dS)
    if g_mix is not None:
        mixture -= g_mix * q * dx
    if g_alpha is not None:
        transport -= g_alpha * r * dx
    return gas + solids + mixture + transport


BACKFLOW = 1.0
"""Coefficient of ``backflow_stabilisation`` (at least 1/2 for the energy estimate; Braack & Mucha 2014)."""


def backflow_stabilisation(alpha_n, rho, u_n, u, v, n, ds_outflow):
    """BACKFLOW alpha rho (u^n.n)^- u.v ds on the outflow boundary, (u.n)^- = max(-u.n, 0): the
    directional do-nothing condition (Braack & Mucha, J. Comput. Math. 32 (2014) 507; Moghadam et al.,
    Comput. Mech. 48 (2011) 277). Zero where the flow leaves, so consistent with the do-nothing
    outlet; where a phase re-enters, its inflowing kinetic energy is removed instead of fed back.
    Without it the gas at the zhao2008-slot outlet reached 1e4 m/s after 1.88 s with SUPG advection."""
    inflow = 0.5 * (abs(ufl.dot(u_n, n)) - ufl.dot(u_n, n))
    return BACKFLOW * alpha_n * rho * inflow * ufl.inner(u, v) * ds_outflow


def gas_strong_residual(u_g, u_gn, p, alpha_g, beta, u_s, c):
    """R_g = alpha_g rho_g [(u_g - u_g^n)/dt + (grad u_g) u_g] + alpha_g grad p + beta (u_g - u_s)
    - alpha_g rho_g g: the gas momentum balance in strong form without its viscous second
    derivatives (zero inside P1 cells), for tfm.pressure_stabilisation and SUPG."""
    return (alpha_g * c.rho_g * ((u_g - u_gn) / c.dt + ufl.grad(u_g) * u_g) + alpha_g * ufl.grad(p)
            + beta * (u_g - u_s) - alpha_g * c.rho_g * c.g)


def solids_strong_residual(u_s, u_sn, p, a, alpha_s, beta, u_g, c):
    """R_s = a rho_s [(u_s - u_s^n)/dt + (grad u_s) u_s] + a grad p + beta (u_s - u_g) - alpha_s rho_s g:
    the solids momentum balance in strong form inside a cell, for SUPG. The solids-pressure gradient
    and the viscous second derivatives are zero there (P_s is a function of the cellwise-constant
    alpha_s and Theta; P1 velocities), so, as for the gas, they are left out."""
    return (a * c.rho_s * ((u_s - u_sn) / c.dt + ufl.grad(u_s) * u_s) + a * ufl.grad(p)
            + beta * (u_s - u_g) - ufl.max_value(alpha_s, 0.0) * c.rho_s * c.g)


def extract_domain(expr):
    """The mesh (ufl domain) of a UFL expression."""
    return ufl.domain.extract_unique_domain(expr)
