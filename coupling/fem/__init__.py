"""dolfinx helpers shared by the two models: fast_assembly, cellwise."""
