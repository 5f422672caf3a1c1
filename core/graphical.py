"""Mason's planar graphical methods: Reuleaux's method, moment labeling and the force dual.

Each method draws a polyhedral convex cone of planar twists or wrenches (a
cone in R^3) as its central projection onto the oriented plane (Mason 2001,
sections 2.5 and 5.5-5.9). Here every construction is computed exactly, as a
cone of homogeneous triples ``(x, y, w)`` of the oriented plane, and returned
as data (:class:`ConeRegion`): the cone's irredundant generators, its facets,
and the labeled regions of the drawing (the ``+`` and ``-`` polygons clipped
to a viewing box and the arcs of ideal points).

Conventions
-----------
The conventions of :mod:`mechmanip.planar` are used throughout:

* the instantaneous centre of a twist ``(vx, vy, omega)`` is the oriented
  point ``(-vy, vx, omega)``; the twist of a centre ``(x, y, w)`` is
  ``(y, -x, w)`` (:func:`~mechmanip.planar.twists_from_centers`);
* the force dual of a wrench ``(fx, fy, n)`` is ``(-fy, fx, n)`` (eq. 5.42),
  and the wrench of a dual point ``(x, y, w)`` is ``(y, -x, w)``.

Both maps are the same rotation of coordinates, so the power of a wrench on a
twist is the dot product of their triples: ``w . t = dual(w) . center(t)``.
The moment of a wrench about the point ``p`` is ``dual(w) . (px, py, 1)``, so

* the **line of action** of a wrench is the directed line of the oriented
  plane whose covector is its dual: moments are positive on its left;
* the label of ``p`` by a wrench is the sign of that moment (section 5.7);
* a directed line ``l`` (covector) and the oriented point with the same triple
  are **duals** (figures 5.15-5.16): the lines through a point ``P`` have duals
  on the line ``P*``.

The three methods of the table of section 5.9 (Reuleaux's twist cone,
moment labeling of the supplementary cone, the force dual of the wrench cone)
are described in :mod:`mechmanip.wrench_regions`.

Moment labeling and force dual of the same wrenches are supplementary cones:
:func:`supplementary_region` converts between them (each vertex of one is an
edge of the other), and Reuleaux's region of frictionless contacts is the
moment labeling of their normals.

Modules
-------
This module gathers, one book section each: :mod:`mechmanip.oriented_plane`
(points, directed lines and duals, section 5.5), :mod:`mechmanip.cone_regions`
(exact cones and their drawings, :class:`ConeRegion`; the method and its
tolerance are described there), :mod:`mechmanip.oriented_hulls` (hulls and
covers, sections 5.5 and 5.8, figure 5.19), :mod:`mechmanip.wrench_regions`
(Reuleaux, moment labeling, force dual, sections 2.5 and 5.6-5.8) and
:mod:`mechmanip.zigzag` (figure 5.18).

Renamed (the old names warn, and go in the next release): ``line_through``
is :func:`oriented_line_through` (``mechmanip.spatial.line_through`` is the
line of space through a point along a direction); ``twist_of_center`` and
``wrench_of_dual`` are :func:`mechmanip.planar.twists_from_centers` and
:func:`mechmanip.planar.wrenches_from_duals`.

Examples
--------
Two antiparallel frictionless fingers on a square (figure 2.19a): the body can
only turn clockwise about centres in the strip between the normals.

>>> from mechmanip import Contact
>>> from mechmanip.graphical import reuleaux
>>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
>>> region = reuleaux(fingers, box=(-2, 2, -2, 2))
>>> region.label([0.0, 0.0]), region.label([1.0, 0.0])
('-', '')
>>> region.negative
array([[-0.5, -2. ],
       [ 0.5, -2. ],
       [ 0.5,  2. ],
       [-0.5,  2. ]])
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
from mechmanip.cone_regions import ConeRegion, RegionKind, supplementary_region
from mechmanip.oriented_hulls import (
    PlaneCover,
    closure_arrangements,
    covers_oriented_plane,
    oriented_hull,
)
from mechmanip.oriented_plane import (
    OrientedLine,
    dual_line,
    dual_point,
    line_of_action,
    oriented_line_through,
)
from mechmanip.tolerances import CONE_ATOL
from mechmanip.wrench_regions import (
    force_dual_hull,
    friction_cone_segment,
    moment_label,
    moment_labeling,
    reuleaux,
)
from mechmanip.zigzag import ZigzagLocus, zigzag_locus

__all__ = [
    "CONE_ATOL",
    "ConeRegion",
    "OrientedLine",
    "PlaneCover",
    "RegionKind",
    "ZigzagLocus",
    "closure_arrangements",
    "covers_oriented_plane",
    "dual_line",
    "dual_point",
    "force_dual_hull",
    "friction_cone_segment",
    "line_of_action",
    "moment_label",
    "moment_labeling",
    "oriented_hull",
    "oriented_line_through",
    "reuleaux",
    "supplementary_region",
    "zigzag_locus",
]

#: Renamed names (deprecated aliases that warn; removed in the next release).
__getattr__ = module_getattr(
    "mechmanip.graphical",
    {
        "line_through": ("mechmanip.graphical", "oriented_line_through"),
        "twist_of_center": ("mechmanip.planar", "twists_from_centers"),
        "wrench_of_dual": ("mechmanip.planar", "wrenches_from_duals"),
    },
)
