"""Sketch of the coupled two-fluid time step (the plan; the implementation is tfm/coupled_forms.py + tfm/solver.py,
which solve steps 3-5 monolithically by Newton instead of segregated with partial elimination).

This module holds only the plan the solver will follow; the pieces that exist are named.
Sources: Syamlal, Rogers & O'Brien, MFIX theory guide (1993); Passalacqua & Fox, Powder Technol. 213
(2011) 174 (the scheme of OpenFOAM's twoPhaseEulerFoam with kinetic theory).

Unknowns per step n -> n+1: alpha_s (DG0), u_g and u_s (P2, or P1 stabilised), p (P1, shared), Theta
(DG0, or algebraic).

1. Closures from the old state (tfm.closures, coupling.closures.drag with UFL_OPS): g0, p_s, mu_s, lambda_s,
   p_fr, mu_fr, k_Theta, beta(alpha_g, |u_g - u_s|) - all lagged (Picard) within the step.
2. Granular temperature: one linear solve of tfm.granular_energy_step (implicit sinks, so
   Theta >= 0), or the algebraic closed form (tfm.closures.algebraic_temperature).
3. Momentum predictors of both phases with the old pressure (tfm.phase_momentum), drag implicit by
   partial elimination: per node, the 2x2 system
       (A_g + beta) u_g - beta u_s = b_g,   -beta u_g + (A_s + beta) u_s = b_s
   (A_q the diagonal of the phase's momentum operator, b_q its explicit part) is solved for each
   velocity with the other eliminated, so stiff drag (beta dt/(alpha rho) >> 1 in the packed bed)
   neither limits dt nor needs under-relaxation.
4. Pressure correction: the mixture volume constraint d(alpha_g + alpha_s)/dt = 0, i.e.
   div(alpha_g u_g + alpha_s u_s) = 0 with u_q = u_q* - (alpha_q/a_q) grad p', gives an elliptic
   equation for p' with coefficient alpha_g^2/a_g + alpha_s^2/a_s (a_q the eliminated diagonals).
   The solids pressure gradient grad(p_s + p_fr) is treated implicitly through the volume fraction:
   its derivative dp_s/dalpha_s (large near alpha_max) enters the alpha_s correction, so the packing
   limit is held by the frictional pressure, not by clipping (Passalacqua & Fox 2011, Sec. 3).
5. Solids continuity with the corrected flux: tfm.solids_continuity (DG0, upwind facet fluxes,
   conservative; bounded for Courant <= 1); alpha_g = 1 - alpha_s.
6. Repeat 3-5 (outer iterations) until the volume-fraction and pressure corrections fall below
   tolerance; if not converged, cut dt (TimeStepping.dt_min floor) and retry from the saved state.

Boundaries (tfm.params): gas inlet velocity with linear ramp (Inlet.velocity_at), outlet p = 0,
gas no-slip walls; solids Johnson-Jackson (tfm.closures.johnson_jackson_wall: shear c_w u_slip and
granular-energy flux q_w as boundary integrals), no-slip or free-slip.
"""
