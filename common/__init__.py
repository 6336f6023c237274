"""common: the floor below the models; imports nothing of the project above it.

Modules and subpackages, each a floor of its own that the models import:

  common.atomic     atomic file writes (stdlib only): below meshes and dem
  common.verification_record  the record every engine's verification case returns
  common.profile    the outline of a column on a taper (meshes' slot and conical families, dem's V base)
  common.closures   closures shared by both models, written once for UFL, numba and Python:
                    ``drag`` (gas-particle drag laws), ``math_ops`` (the math namespaces)
  common.fem        dolfinx helpers: ``fast_assembly`` (FFCx kernels from numba into PETSc),
                    ``cellwise`` (a UFL expression evaluated at many states, one per DG0 cell)

Layers (bottom to top; each imports only from below, checked by tests/test_layers.py):
common; meshes and dem, each on common alone; coupling (CFD-DEM) on those; tfm on common and
meshes (not dem, not coupling); studies on all.
"""
