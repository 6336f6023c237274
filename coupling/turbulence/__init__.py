"""Gas turbulence shared by the two models (a floor, like coupling.closures and coupling.fem: it
imports only dolfinx, ufl, numpy and those floors, so tfm may import it).

- ``k_epsilon``: the standard k-epsilon model of Launder & Spalding (1974): its coefficients, the
  eddy viscosity and the production, written once for UFL and numpy.
- ``inlet``: inlet k and epsilon from a turbulence intensity and a length scale.
- ``k_epsilon_step``: one backward-Euler step of the k and epsilon transport equations of a phase
  of volume fraction alpha, on P1 fields.
- ``params``: the effect's parameters (GasKEpsilon), declared once for both models.
- ``gas_model``: k, eps and the realizable eddy viscosity of a gas (GasTurbulence), which the TFM's
  gas (tfm.solver) and the CFD-DEM gas (coupling.gas_vans) both build (docs/turbulence.md).
"""
