"""Shape and size of simplices (triangles, tetrahedra) from their vertex coordinates.

Every function takes ``vertices`` of shape (n_cells, tdim + 1, gdim) and
returns one value per cell.  Plain numpy; no mesh library involved.
"""

from __future__ import annotations

import math
from itertools import combinations

import numpy as np


def measures(vertices: np.ndarray) -> np.ndarray:
    """Length, area or volume of each simplex: sqrt(det(E E^T)) / tdim! for edge vectors E."""
    edges = vertices[:, 1:, :] - vertices[:, :1, :]
    tdim = edges.shape[1]
    gram = np.einsum("nik,njk->nij", edges, edges)
    return np.sqrt(np.clip(np.linalg.det(gram), 0.0, None)) / math.factorial(tdim)


def edge_lengths(vertices: np.ndarray) -> np.ndarray:
    """Lengths of all edges, shape (n_cells, n_edges), edges in ``combinations`` order."""
    pairs = list(combinations(range(vertices.shape[1]), 2))
    return np.stack([np.linalg.norm(vertices[:, i] - vertices[:, j], axis=1) for i, j in pairs], axis=1)


def longest_edges(vertices: np.ndarray) -> np.ndarray:
    """Cell size as the longest edge of each cell (m)."""
    return edge_lengths(vertices).max(axis=1)


def radius_ratios(vertices: np.ndarray) -> np.ndarray:
    """Normalised radius ratio d * r_in / r_circ in (0, 1]: 1 for the equilateral cell, 0 if flat."""
    tdim = vertices.shape[1] - 1
    return _triangle_radius_ratio(vertices) if tdim == 2 else _tetrahedron_radius_ratio(vertices)


def _triangle_radius_ratio(vertices):
    """2 r/R = 16 A^2 / ((a + b + c) a b c) for sides a, b, c and area A."""
    sides = edge_lengths(vertices)
    area = measures(vertices)
    return 16.0 * area**2 / (sides.sum(axis=1) * sides.prod(axis=1))


def _tetrahedron_radius_ratio(vertices):
    """3 r/R with r = 3V/S (S the surface) and R from the opposite-edge products (Crelle's formula)."""
    volume = measures(vertices)
    faces = [vertices[:, list(face)] for face in combinations(range(4), 3)]
    surface = sum(measures(face) for face in faces)
    inradius = 3.0 * volume / surface
    ab, ac, ad, bc, bd, cd = edge_lengths(vertices).T  # combinations order
    p, q, r = ab * cd, ac * bd, ad * bc
    crelle = (p + q + r) * (p + q - r) * (p - q + r) * (-p + q + r)
    circumradius = np.sqrt(np.clip(crelle, 0.0, None)) / (24.0 * volume)
    return 3.0 * inradius / circumradius
