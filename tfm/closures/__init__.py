"""Kinetic-theory closures of the two-fluid model, as UFL functions of fields.

Convention (MFIX theory guide, Syamlal, Rogers & O'Brien 1993): the solids stress is
sigma_s = -p_s I + tau_s, tau_s = 2 mu_s D(u_s) + (lambda_s - 2/3 mu_s) tr D(u_s) I, with mu_s and
lambda_s the full viscosities (no extra alpha_s in front of the stress).
"""
