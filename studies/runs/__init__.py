"""Runs of a scene: the two models' adapters to the run driver, the settled DEM bed, meshing, sweeps and the verification cases."""
