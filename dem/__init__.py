"""dem: numba soft-sphere DEM. Arrays in, arrays out; imports only numpy, numba, meshio
and the light floors of meshes (meshes.atomic, meshes.profile, meshes.verification_record; no gmsh,
no dolfinx: tests/test_layers.py).

Public API (one idea per module):
  dem.params            Material, LinearSpringDashpot, GranularHooke, HertzMindlin, CoulombFriction,
                        FrictionDSHF, RollingFriction, LiquidBridge, Walls, DEMConfig
  dem.walls             plane, box_planes, extrude_segments, mesh_triangles, inlet_cover, make_walls,
                        polygon_contains, distance_to_walls
  dem.engine            Simulation(config, x, v=None, w=None).run(nsteps, checkpoint_every, checkpoint_path)
  dem.timestep          critical_time_step(config) -> TimeStepInfo, check_time_step(config)
  dem.contact_laws      one module per contact law (linear, hooke, hertz_mindlin) with its kernel
                        function, flag, packing and critical time; law_module(contact) looks it up
  dem.insertion         insert_random(radii, lo, hi, walls=None, inside=None, seed=0, gap=0.0)
  dem.settle            settle(sim, ke_per_particle=5e-12, ...), bed_height, packing_fraction,
                        sphere_slab_volume (a scene's bed: studies.runs.dem_bed)
  dem.checkpoint        save_checkpoint(path, sim), load_checkpoint(path), restart(config, path)
  dem.snapshot          write_particles_vtk(path, x, radius, v, w=None), write_snapshot(path, sim)
  dem.verification      CASES: name -> function(**overrides) -> [record]
  dem.errors            OverlapError, NonFiniteError, EscapedParticleError, TimeStepError
Kernels: dem.kernel_template (force kernel and compiled step loop), dem.kernel_factory
(per-configuration build), dem.neighbour_cells
(cell + half Verlet lists in CSR rows, chunk plan of the threads), dem.wall_grid (cell grid of the
triangle walls), contact/friction/cohesion law functions in dem.contact_laws.linear,
dem.contact_laws.hooke, dem.contact_laws.hertz_mindlin, dem.friction_coulomb, dem.friction_dshf,
dem.rolling_friction, dem.cohesion_liquid_bridge, dem.geometry.
"""

from dem import threading_layer as _threading_layer  # noqa: E402,F401  (OpenMP pool before any kernel)
