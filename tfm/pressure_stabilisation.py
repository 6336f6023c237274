"""Pressure stabilisation of the equal-order (P1-P1) velocity-pressure pair of the two-fluid model.

P1 velocities with a P1 pressure do not satisfy the inf-sup condition: the discrete continuity
constraint admits spurious pressure modes (without this term the saddle-point matrix is singular,
tests/tfm/test_flow_mms.py). Pressure-stabilising Petrov-Galerkin (PSPG; Hughes, Franca & Balestra,
Comput. Methods Appl. Mech. Eng. 59 (1986) 85; Tezduyar, Adv. Appl. Mech. 28 (1992) 1) adds to the
continuity residual the strong momentum residual R of a phase, tested with grad q:

    s(w; q) = tau R . grad q dx,      tau = alpha / (alpha rho/dt + beta + 4 alpha mu/h^2)

    R = alpha rho [(u - u^n)/dt + (grad u) u] + alpha grad p + beta (u - u_other) - alpha rho g [- f]

(per unit volume of mixture, as tfm.phase_momentum; viscous second derivatives vanish inside P1
cells with cellwise-constant alpha and are left out, as usual for linear elements). Its pressure
part tau alpha grad p . grad q is the Brezzi-Pitkaranta term with the phase mobility tau alpha: the
flux alpha u a pressure gradient drives within one step against inertia, drag and viscous
resistance at the cell scale. Because R vanishes for the exact solution the term is consistent: in
a packed bed (drag-dominated, Darcy) it does not carry any of the flow, which the pressure-only
(Brezzi-Pitkaranta) form does (half the gas flux in the Ergun column of
tests/tfm/test_coupled_physics.py, measured before this form replaced it). The coupled solver
stabilises with the gas momentum residual: alpha_g >= 1 - alpha_max keeps tau alpha_g > 0
everywhere, and the gas residual has no solids-pressure gradient, which a DG0 alpha_s cannot
express inside a cell. tau is lagged (old state); R is implicit.
"""
import ufl


def stabilisation_parameter(alpha, rho, mu, beta, h, dt=None, speed=None):
    """tau = alpha / (alpha rho/dt + beta + 4 alpha mu/h^2) (module docstring); without dt, the
    time scale of the step is replaced by the cell's advective one when ``speed`` |u^n| is given,
    tau = alpha / (2 alpha rho |u^n|/h + beta + 4 alpha mu/h^2), the dt-free parameter of the steady
    SUPG/PSPG literature (Tezduyar 1992's advective and viscous limits): the discrete problem then
    does not change with dt, which a dt in tau makes it do (Bochev, Gunzburger & Shadid 2004)."""
    resistance = beta + 4.0 * alpha * mu / h ** 2
    if dt is not None:
        resistance = resistance + alpha * rho / dt
    elif speed is not None:
        resistance = resistance + 2.0 * alpha * rho * speed / h
    return alpha / resistance


def pressure_stabilisation(tau, residual, q, dx):
    """s(w; q) = tau R . grad q dx, added to the continuity residual tested with q."""
    return tau * ufl.inner(residual, ufl.grad(q)) * dx
