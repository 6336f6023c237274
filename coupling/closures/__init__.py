"""Closures shared by the two models (TFM as UFL, CFD-DEM per particle in numba): drag, math_ops."""
