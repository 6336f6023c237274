"""Differential operators and measures of the TFM's weak forms: planar (x, z) or axisymmetric (r, z).

Planar: the 2D operators and measures of UFL (integrals per metre of depth).

Axisymmetric flow without swirl on the half plane r >= 0, u = (u_r, u_z) (the components of a
Function on the (r, z) mesh), in cylindrical coordinates (Bird, Stewart & Lightfoot 2002,
Appendix B.7), components ordered (r, theta, z):

    grad u = | du_r/dr   0       du_r/dz |        div u = tr grad u = (1/r) d(r u_r)/dr + du_z/dz
             | 0         u_r/r   0       |
             | du_z/dr   0       du_z/dz |

and a volume integral over the bed is int 2 pi r (...) dr dz. So every integral of the forms carries
the weight 2 pi r (the measures of ``Axisymmetric``; fluxes in m3/s, volumes in m3, the inlet's area
pi R_i^2), the stress and strain-rate tensors are 3x3 with their hoop components, and contracted
with the 3x3 gradient of a test function they give the hoop terms of the weak forms:

    int tau : grad v 2 pi r dr dz    holds    tau_thth v_r / r,     the hoop stress of div tau,
    int P div v 2 pi r dr dz         holds    P v_r / r,            that of grad P.

Advection (grad u) u, the streamline derivative (grad v) u of SUPG and the gradients of scalars stay
those of the (r, z) plane: without swirl (u_theta = 0) the cylindrical convective derivative has no
extra term and a scalar's theta derivative vanishes. On the axis the symmetry conditions are
u_r = 0 for vector fields (imposed by the solver) and zero normal flux for scalars (natural: the
weight r vanishes there).
"""
from __future__ import annotations

import math

import ufl

COORDINATES = ("planar", "axisymmetric")
"""The coordinate systems of the forms (tfm.params.TFMParams.coordinates)."""


class WeightedMeasure:
    """A UFL measure whose integrands are multiplied by a weight: ``expr * m`` is ``(expr w) * measure``,
    and ``m(subdomain)`` is the weighted measure of the subdomain. On interior facets the weight, a
    continuous function of x, needs no restriction."""

    def __init__(self, measure, weight):
        self.measure, self.weight = measure, weight

    def __rmul__(self, integrand):
        return (integrand * self.weight) * self.measure

    def __call__(self, *args, **kwargs):
        return WeightedMeasure(self.measure(*args, **kwargs), self.weight)


class Planar:
    """The planar (x, z) operators: UFL's own, measures per metre of depth."""

    def grad(self, u):
        """grad u (2x2)."""
        return ufl.grad(u)

    def div(self, u):
        """div u."""
        return ufl.div(u)

    def identity(self):
        """The identity of the stress tensors (2x2)."""
        return ufl.Identity(2)

    def measure(self, m):
        """``m`` itself (no weight)."""
        return m


class Axisymmetric(Planar):
    """The cylindrical (r, z) operators of the module docstring on a mesh with x[0] = r >= 0."""

    def __init__(self, mesh):
        self.r = ufl.SpatialCoordinate(mesh)[0]

    def grad(self, u):
        """The 3x3 cylindrical gradient of u = (u_r, u_z), components (r, theta, z)."""
        g = ufl.grad(u)
        return ufl.as_matrix([[g[0, 0], 0.0, g[0, 1]],
                              [0.0, u[0] / self.r, 0.0],
                              [g[1, 0], 0.0, g[1, 1]]])

    def div(self, u):
        """(1/r) d(r u_r)/dr + du_z/dz."""
        return ufl.div(u) + u[0] / self.r

    def identity(self):
        """The identity of the stress tensors (3x3)."""
        return ufl.Identity(3)

    def measure(self, m):
        """``m`` with the weight 2 pi r of a volume (or surface) of revolution."""
        return WeightedMeasure(m, 2.0 * math.pi * self.r)


def form_geometry(coordinates, mesh):
    """Planar(mesh) or Axisymmetric(mesh) for tfm.params.TFMParams.coordinates."""
    if coordinates not in COORDINATES:
        raise ValueError(f"coordinates must be one of {', '.join(COORDINATES)}, got {coordinates!r}")
    return Axisymmetric(mesh) if coordinates == "axisymmetric" else Planar()


PLANAR = Planar()
"""The planar operators (what the forms use by default)."""
