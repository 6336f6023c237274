"""The operators and measures of tfm/form_geometry.py against integrals worked by hand, and the
axisymmetric solver against Hagen-Poiseuille pipe flow (`spoutbed verify tfm.pipe_poiseuille`).

On the (r, z) rectangle [0, R] x [0, H] with the weight 2 pi r:
  int 1                      = pi R^2 H                         (the cylinder's volume)
  int div u, u = (r^2, z)    = int (3 r + 1) 2 pi r = 2 pi R^3 H + pi R^2 H
  int (grad u)_thth, same u  = int r 2 pi r = 2 pi R^3 H / 3   (the hoop strain u_r / r)
  int 1 over the wall r = R  = 2 pi R H                         (the lateral surface)
"""
import math

import numpy as np
import pytest
import ufl
from dolfinx import fem

from meshes.rectangle import tagged_rectangle
from meshes.tags import WALL
from tfm.form_geometry import Axisymmetric, Planar, form_geometry

R, H = 0.3, 0.5


@pytest.fixture(scope="module")
def half_plane():
    msh, tags = tagged_rectangle(R, H, 6, 5, axis=True)
    return msh, tags, Axisymmetric(msh)


def _integral(expr, measure):
    return fem.assemble_scalar(fem.form(expr * measure))


def test_volume_and_surface_of_revolution(half_plane):
    msh, tags, geo = half_plane
    assert _integral(1.0, geo.measure(ufl.dx(domain=msh))) == pytest.approx(math.pi * R ** 2 * H, rel=1e-12)
    ds = geo.measure(ufl.Measure("ds", domain=msh, subdomain_data=tags))
    assert _integral(1.0, ds(WALL)) == pytest.approx(2.0 * math.pi * R * H, rel=1e-12)


def test_cylindrical_divergence_and_hoop_strain(half_plane):
    msh, _, geo = half_plane
    x = ufl.SpatialCoordinate(msh)
    u = ufl.as_vector((x[0] ** 2, x[1]))
    dx = geo.measure(ufl.dx(domain=msh))
    assert _integral(geo.div(u), dx) == pytest.approx(2 * math.pi * R ** 3 * H + math.pi * R ** 2 * H, rel=1e-12)
    assert _integral(geo.grad(u)[1, 1], dx) == pytest.approx(2 * math.pi * R ** 3 * H / 3, rel=1e-12)
    assert _integral(ufl.tr(geo.grad(u)) - geo.div(u), dx) == pytest.approx(0.0, abs=1e-14)
    assert geo.identity().ufl_shape == (3, 3)


def test_planar_is_ufl_itself():
    msh, _ = tagged_rectangle(R, H, 2, 2)
    geo = form_geometry("planar", msh)
    assert isinstance(geo, Planar) and not isinstance(geo, Axisymmetric)
    assert geo.measure(ufl.dx) is ufl.dx and geo.identity().ufl_shape == (2, 2)
    with pytest.raises(ValueError, match="coordinates must be one of"):
        form_geometry("spherical", msh)


def test_hagen_poiseuille_through_the_solver():
    """Developed pipe flow: centre speed 2U, the parabolic profile, -dp/dz = 8 mu U/R^2 + rho g, each
    to 1e-3 (measured 2026-12-24: 2.3e-6, 2.3e-6, 1.4e-5; P2-P1 holds the exact solution)."""
    from tfm.verification import pipe_poiseuille
    records = pipe_poiseuille()
    for r in records:
        print(f"\n{r['name']}: {r['measured']:.6g} against {r['expected']:.6g} ({r['rel_error']:.1e})")
    assert len(records) == 3 and all(r["rel_error"] <= r["tolerance"] for r in records), records
    assert records[2]["expected"] == pytest.approx(8 * 1e-3 * 0.2 / 0.005 ** 2 + 1.0 * 9.81, rel=1e-15)


def test_axisymmetric_refuses_what_it_lacks():
    from tfm.params import TFMParameterError, TFMParams
    with pytest.raises(TFMParameterError, match="front_back_gap"):
        TFMParams(coordinates="axisymmetric", front_back_gap=0.015)
    with pytest.raises(TFMParameterError, match="coordinates"):
        TFMParams(coordinates="polar")
