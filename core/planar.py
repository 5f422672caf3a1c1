"""Planar kinematics and statics: the oriented plane, twists, centres, centrodes and mobility.

One namespace for the planar model, gathered from the modules that hold it,
one book section each:

* :mod:`mechmanip.oriented_plane` (section 5.5): :class:`OrientedPoint` and
  :func:`same_point`;
* :mod:`mechmanip.planar_twists` (sections 2.2, 5.1, 5.6, 5.8):
  :class:`PlanarTwist`, :class:`PlanarWrench`, instantaneous centres and force
  duals, and their inverses (:func:`twist_from_center`,
  :func:`wrench_from_dual`, row-wise :func:`twists_from_centers`,
  :func:`wrenches_from_duals`, :func:`duals_of_wrenches`);
* :mod:`mechmanip.displacements` (section 2.2): finite displacements,
  rotation centres and centrodes;
* :mod:`mechmanip.linkages` (sections 2.2, 2.6): the four-bar, the elliptic
  trammel and Grübler's formula.

Conventions
-----------
* A planar twist is ``(vx, vy, omega)``: the velocity of the body point at the
  origin, then the angular velocity (counter-clockwise positive).
* A planar wrench is ``(fx, fy, n)``: the force, then the moment about the
  origin.
* A point of the oriented plane (def. 5.5) is a homogeneous triple
  ``(x, y, w)`` up to *positive* scale. ``w > 0`` is the positive plane (label
  ``+``), ``w < 0`` the negative plane (label ``-``), both with Euclidean
  coordinates ``(x/w, y/w)``; ``w = 0`` is an ideal point (a point at infinity)
  in the direction ``(x, y)``. Antipodal triples ``h`` and ``-h`` are different
  points.
* The instantaneous centre of a twist ``(vx, vy, omega)`` is the oriented point
  ``(-vy, vx, omega)``, i.e. ``(-vy/omega, vx/omega)`` labelled with the sign of
  ``omega`` (section 5.6); the force dual of a wrench ``(fx, fy, n)`` is
  ``(-fy, fx, n)`` (eq. 5.42).
* A planar displacement ``x -> R(theta) x + d`` has rotation angle ``theta``
  in ``(-pi, pi]``; its rotation centre is labelled with the sign of ``theta``
  and a translation's centre is the ideal point ``(-dy, dx, 0)``, the limit of
  the instantaneous-centre convention as ``theta -> 0``.
* A pose ``(x, y, theta)`` places a moving frame in the fixed frame: a point
  with moving coordinates ``m`` is at ``(x, y) + R(theta) m``.

Graphical methods
-----------------
Mason's graphical methods (sections 2.5, 5.5-5.9, 6.4) are in
:mod:`mechmanip.graphical`; their plots are the ``plot_*`` functions of
:mod:`mechmanip.plotting`. Their 22 names used to be reachable here too
(``mechmanip.planar.reuleaux``, ...); they still are for one release, as
deprecated aliases that warn (``line_through`` is now
``mechmanip.graphical.oriented_line_through``, ``twist_of_center`` and
``wrench_of_dual`` are :func:`twists_from_centers` and
:func:`wrenches_from_duals`).

Examples
--------
>>> import numpy as np
>>> from mechmanip.planar import instantaneous_center, rotation_center, grubler
>>> instantaneous_center([0.0, -2.0, 1.0])
OrientedPoint.finite(2.0, 0.0, sign=1)
>>> instantaneous_center([1.0, 0.0, 0.0])
OrientedPoint.at_infinity((0.0, 1.0))
>>> c = rotation_center([0, 0], [1, 0], [2, 0], [2, 1])  # quarter turn about (1, 1)
>>> c.sign, np.round(c.euclidean, 12)
(1, array([1., 1.]))
>>> grubler(4, [1, 1, 1, 1])  # the four-bar linkage
1
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
from mechmanip.displacements import (
    Centrodes,
    centrodes,
    centrodes_from_derivatives,
    displacement_from_points,
    rotation_center,
    rotation_center_of_displacement,
)
from mechmanip.linkages import (
    elliptic_trammel_poses,
    four_bar_instantaneous_center,
    four_bar_joints,
    four_bar_poses,
    grubler,
    grubler_loops,
)
from mechmanip.oriented_plane import OrientedPoint, same_point
from mechmanip.planar_twists import (
    PlanarTwist,
    PlanarWrench,
    duals_of_wrenches,
    force_dual,
    instantaneous_center,
    twist_from_center,
    twists_from_centers,
    wrench_from_dual,
    wrenches_from_duals,
)

__all__ = [
    "Centrodes",
    "OrientedPoint",
    "PlanarTwist",
    "PlanarWrench",
    "centrodes",
    "centrodes_from_derivatives",
    "displacement_from_points",
    "duals_of_wrenches",
    "elliptic_trammel_poses",
    "force_dual",
    "four_bar_instantaneous_center",
    "four_bar_joints",
    "four_bar_poses",
    "grubler",
    "grubler_loops",
    "instantaneous_center",
    "rotation_center",
    "rotation_center_of_displacement",
    "same_point",
    "twist_from_center",
    "twists_from_centers",
    "wrench_from_dual",
    "wrenches_from_duals",
]

#: The graphical methods' names that used to be re-exported here (PEP 562 aliases that
#: warn; removed in the next release). Resolved by name at call time, so this module does
#: not import mechmanip.graphical (which imports the planar model).
MOVED_TO_GRAPHICAL: dict[str, tuple[str, str]] = {
    name: ("mechmanip.graphical", name)
    for name in (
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
        "reuleaux",
        "supplementary_region",
        "zigzag_locus",
    )
}
MOVED_TO_GRAPHICAL["line_through"] = ("mechmanip.graphical", "oriented_line_through")
MOVED_TO_GRAPHICAL["twist_of_center"] = ("mechmanip.planar", "twists_from_centers")
MOVED_TO_GRAPHICAL["wrench_of_dual"] = ("mechmanip.planar", "wrenches_from_duals")

__getattr__ = module_getattr("mechmanip.planar", MOVED_TO_GRAPHICAL)
