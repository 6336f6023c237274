"""Centre-based void fraction and its Helmholtz smoothing conserve the particle volume."""
import numpy as np
import ufl
from dolfinx import fem

from coupling import interpolate as ip
from coupling.helmholtz_filter import HelmholtzFilter
from coupling.particle_locate import build_cell_geometry, locate
from meshes.rectangle import tagged_rectangle
from coupling.void_fraction import clip, particle_volumes, raw_void_fraction

DEPTH = 0.004
D_P = 2e-3


def _bed(n=3000, seed=2):
    """3000 spheres of 2 mm in the lower half of a 40 x 60 mm mesh with 2 mm cells (one d_p)."""
    msh, _ = tagged_rectangle(0.04, 0.06, 20, 30)
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.uniform(-0.019, 0.019, n), rng.uniform(0.001, DEPTH - 0.001, n),
                         rng.uniform(0.001, 0.03, n)])
    return msh, x, np.full(n, 0.5 * D_P)


def test_raw_void_fraction_recovers_the_particle_volume_exactly():
    msh, x, r = _bed()
    geom = build_cell_geometry(msh)
    cells, _ = locate(geom, x)
    vol = particle_volumes(r)
    eps = raw_void_fraction(cells, vol, geom.area, DEPTH)
    total = np.sum((1.0 - eps) * geom.area * DEPTH)
    assert abs(total - vol.sum()) <= 1e-13 * vol.sum()
    assert eps.min() < 0.3          # cells of one d_p are unusable raw


def test_helmholtz_filter_conserves_volume_and_clipped_field_stays_in_bounds():
    msh, x, r = _bed()
    geom = build_cell_geometry(msh)
    cells, _ = locate(geom, x)
    vol = particle_volumes(r)
    D0 = fem.FunctionSpace(msh, ("DG", 0))
    V = fem.VectorFunctionSpace(msh, ("CG", 1))
    dofs = ip.cell_dofs(V, fem.FunctionSpace(msh, ("CG", 1)), D0, geom.n_cells)
    raw = raw_void_fraction(cells, vol, geom.area, DEPTH)
    filt = HelmholtzFilter(msh, 2.5 * D_P)
    smooth = filt(ip.to_dg0(dofs, raw))
    e = fem.Function(filt.V)
    e.x.array[:] = smooth
    solid = fem.assemble_scalar(fem.form((1.0 - e) * DEPTH * ufl.dx))
    assert abs(solid - vol.sum()) <= 1e-10 * vol.sum()
    assert smooth.min() > raw.min() + 0.2          # smoothing lifts the one-d_p cells
    clipped = clip(smooth, 0.35)
    assert clipped.min() >= 0.35 and clipped.max() <= 1.0
