"""Integer tags of the mesh regions, shared by every builder and every solver.

Facet tags: INLET, OUTLET, WALL, FRONT (y = 0) and BACK (y = depth) of the
3D slot, AXIS (r = 0) of the axisymmetric half plane.  Cell tag: FLUID.
"""

INLET = 1
OUTLET = 2
WALL = 3
FRONT = 4
BACK = 5
AXIS = 6

FLUID = 1

NAMES = {
    "inlet": INLET,
    "outlet": OUTLET,
    "wall": WALL,
    "front": FRONT,
    "back": BACK,
    "axis": AXIS,
}
"""Facet tag ids by name (the gmsh physical-group names)."""

CELL_NAMES = {"fluid": FLUID}
"""Cell tag ids by name."""
