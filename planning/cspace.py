"""Configuration-space obstacles and grids (Mason 2001, section 4.1).

This module gathers the public names of three modules, one per topic:

* :mod:`mechmanip.planning.cobstacles`: C-obstacles of translating polygons,
  convex decomposition and unions, round robots;
* :mod:`mechmanip.planning.cspace_slices`: a rotating robot, slice by slice;
* :mod:`mechmanip.planning.cspace_grids`: occupancy grids and the two-link arm.

``polygon_area`` is a deprecated alias of :func:`mechmanip.geometry.polygon_area`
(the same signed shoelace area, positive counter-clockwise).

A *C-space obstacle* is the set of configurations at which a moving body
collides with a fixed one. For a translating convex polygon ``A`` (its
vertices given relative to a reference point ``q``) and a convex obstacle
``B``, the bodies overlap exactly when ``a + q = b`` for some ``a in A`` and
``b in B``, so (eq. 4.1-4.4)::

    CO_A(B) = {b - a : a in A, b in B} = B (-) A = conv(vert(B) - vert(A)).

Non-convex bodies are split into convex pieces (triangles, by ear clipping)
and the pieces' C-obstacles are united (exercise 4.3); the union is a
`shapely <https://shapely.readthedocs.io>`_ geometry. A rotating polygon is
handled by slices in ``theta`` (figure 4.4), and configuration spaces that are
not polygons (the two-link arm of figure 4.5) by an :class:`OccupancyGrid`,
whose periodic axes give the torus its wrap-around neighbours.

Conventions
-----------
* Polygons are ``(n, 2)`` arrays of vertices; returned polygons are
  counter-clockwise without a repeated first vertex.
* A robot polygon is given in its own frame, relative to its reference point.
  At configuration ``(x, y, theta)`` a robot vertex ``a`` is at
  ``(x, y) + R(theta) a``.
* Bodies are closed sets: touching counts as a collision, so the boundary of
  ``CO_A(B)`` belongs to the obstacle.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.cspace import cspace_obstacle
>>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]  # reference point at a corner
>>> cspace_obstacle(square, [[2, 0], [3, 0], [3, 1], [2, 1]])
array([[ 1., -1.],
       [ 3., -1.],
       [ 3.,  1.],
       [ 1.,  1.]])
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
from mechmanip.planning.cobstacles import (
    Geometry,
    convex_hull,
    cspace_obstacle,
    cspace_obstacle_disk,
    cspace_obstacle_union,
    ear_clipping,
    obstacle_geometry,
    place_polygon,
    rotate_polygon,
)
from mechmanip.planning.cspace_grids import (
    OccupancyGrid,
    free_components,
    occupancy_grid,
    polygon_grid,
    two_link_cspace,
    two_link_points,
)
from mechmanip.planning.cspace_slices import CSpaceSlices, cspace_slices

__all__ = [
    "CSpaceSlices",
    "Geometry",
    "OccupancyGrid",
    "convex_hull",
    "cspace_obstacle",
    "cspace_obstacle_disk",
    "cspace_obstacle_union",
    "cspace_slices",
    "ear_clipping",
    "free_components",
    "obstacle_geometry",
    "occupancy_grid",
    "place_polygon",
    "polygon_grid",
    "rotate_polygon",
    "two_link_cspace",
    "two_link_points",
]

__getattr__ = module_getattr(__name__, {"polygon_area": ("mechmanip.geometry", "polygon_area")})
