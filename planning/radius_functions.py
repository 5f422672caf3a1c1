"""Radius and diameter functions of a polygonal part (Mason 2001, section 7.4; exercises 7.9-7.11).

Conventions
-----------
Orientations are radians. ``theta`` is the book's angle of the pusher (the
support line) *relative to the part*: the support line of direction
``(cos theta, sin theta)`` touches the part below it, with outward normal
``u(theta) = (sin theta, -cos theta)`` in the part's frame.

* The **radius function** ``rad(theta) = max_i (v_i - c) . u(theta)`` is the
  directed distance from the centre of friction ``c`` to the support line, a
  maximum of one sinusoid per vertex (exercise 7.9). It is negative where the
  centre lies beyond the pusher (centres outside the part, exercise 7.10).
* The **diameter function** ``diam(theta) = rad(theta) + rad(theta + pi)`` is
  the distance between parallel supporting lines (exercise 7.11).

Both are returned exactly, as a :class:`PiecewiseSinusoid` whose breakpoints
are where the support vertex changes. The push and squeeze functions built on
them are in :mod:`mechmanip.planning.push_functions`.

Examples
--------
>>> from mechmanip.planning.radius_functions import radius_function
>>> f = radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
>>> float(f(0.0)), len(f.breakpoints)
(1.0, 4)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.planning.cobstacles import convex_hull
from mechmanip.tolerances import ORIENTING_ANGLE_ATOL, ORIENTING_PIECE_ATOL, ORIENTING_WRAP_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "ANGLE_ATOL",
    "TWO_PI",
    "PiecewiseSinusoid",
    "diameter",
    "diameter_function",
    "part_hull",
    "radius",
    "radius_function",
    "support_normal",
    "wrap_angle",
]

TWO_PI = 2.0 * math.pi

#: Default tolerance on angles (radians): breakpoints closer than this merge,
#: one-sided derivatives this small (times the part's size) count as zero, and
#: periods of push functions are recognised to this accuracy
#: (:data:`mechmanip.tolerances.ORIENTING_ANGLE_ATOL`).
ANGLE_ATOL: float = ORIENTING_ANGLE_ATOL


def wrap_angle(angle: ArrayLike, period: float = TWO_PI) -> FloatArray:
    """Angles reduced to ``[0, period)`` (within ``ORIENTING_WRAP_ATOL`` of ``period``: 0).

    Examples
    --------
    >>> wrap_angle([-np.pi / 2, 2 * np.pi]).tolist() == [1.5 * np.pi, 0.0]
    True
    """
    a = np.mod(np.asarray(angle, dtype=np.float64), period)
    return np.asarray(np.where(a >= period - ORIENTING_WRAP_ATOL, 0.0, a), dtype=np.float64)


def support_normal(theta: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Outward normal ``u(theta) = (sin theta, -cos theta)`` of the support line, as ``(x, y)``.

    Examples
    --------
    >>> [float(c) for c in support_normal(0.0)]
    [0.0, -1.0]
    """
    t = np.asarray(theta, dtype=np.float64)
    return np.sin(t), -np.cos(t)


def part_hull(polygon: ArrayLike, name: str = "polygon") -> FloatArray:
    """The convex hull of a part's vertices, counter-clockwise (what pushes and squeezes see).

    Raises
    ------
    ShapeError
        Not an ``(n, 2)`` array.
    ValidationError
        Fewer than 3 vertices or collinear ones.

    Examples
    --------
    >>> part_hull([[1, 1], [0, 0], [1, 0], [0.5, 0.2]])
    array([[0., 0.],
           [1., 0.],
           [1., 1.]])
    """
    pts = as_finite_array(polygon, name=name, shape=(None, 2))
    if pts.shape[0] < 3:
        raise ValidationError(f"Expected {name} with at least 3 vertices, got {pts.shape[0]}")
    hull = convex_hull(pts)
    if hull.shape[0] < 3:
        raise ValidationError(f"Expected {name} with non-zero area, got collinear vertices")
    return hull


def radius(polygon: ArrayLike, theta: ArrayLike, centre: ArrayLike = (0.0, 0.0)) -> FloatArray:
    """Radius function by brute force: the maximum of the vertex sinusoids (exercise 7.9).

    ``rad(theta) = max_i (v_i - c) . (sin theta, -cos theta)``: the directed
    distance from the centre ``c`` to the support line of direction ``theta``
    (negative when ``c`` lies beyond the line, exercise 7.10).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used; order does not matter).
    theta : array_like
        Support-line angles relative to the part (any shape).
    centre : array_like, shape (2,)
        Centre of friction (reference point).

    Returns
    -------
    numpy.ndarray
        Same shape as ``theta``.

    Examples
    --------
    >>> float(radius([[-2, -1], [2, -1], [2, 1], [-2, 1]], 0.0))
    1.0
    """
    pts = as_finite_array(polygon, name="polygon", shape=(None, 2))
    c = as_vector(centre, 2, name="centre")
    t = np.asarray(theta, dtype=np.float64)
    ux, uy = support_normal(t[..., None])
    v = pts - c
    return np.asarray(np.max(v[:, 0] * ux + v[:, 1] * uy, axis=-1), dtype=np.float64)


def diameter(polygon: ArrayLike, theta: ArrayLike) -> FloatArray:
    """Diameter function by brute force: width between parallel support lines (exercise 7.11).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (order does not matter).
    theta : array_like
        Support-line angles relative to the part.

    Returns
    -------
    numpy.ndarray
        ``rad(theta) + rad(theta + pi)`` (independent of the reference point).

    Examples
    --------
    >>> float(diameter([[-2, -1], [2, -1], [2, 1], [-2, 1]], np.pi / 2))
    4.0
    """
    t = np.asarray(theta, dtype=np.float64)
    return np.asarray(radius(polygon, t) + radius(polygon, t + math.pi), dtype=np.float64)


@dataclass(frozen=True, slots=True, eq=False)
class PiecewiseSinusoid(ArrayValue):
    """A maximum of sinusoids ``f(theta) = w_k . u(theta)`` on pieces of the circle.

    Attributes
    ----------
    breakpoints : numpy.ndarray, shape (m,)
        Increasing angles in ``[b_0, b_0 + 2 pi)``; piece ``k`` is
        ``[breakpoints[k], breakpoints[k + 1])`` (the last one wraps).
    vectors : numpy.ndarray, shape (m, 2)
        Active vector of each piece: a vertex minus the centre (radius
        function) or a difference of two vertices (diameter function).
    kind : str
        ``"radius"`` or ``"diameter"``.

    Examples
    --------
    >>> f = radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> len(f.breakpoints), float(f(0.0))
    (4, 1.0)
    """

    breakpoints: FloatArray
    vectors: FloatArray
    kind: str

    def __post_init__(self) -> None:
        self._freeze_arrays()

    def piece(self, theta: ArrayLike) -> np.ndarray:
        """Index of the piece containing each angle (closed on the left).

        Examples
        --------
        >>> radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]]).piece([0.0, 2.0])
        array([0, 1])
        """
        t = np.asarray(theta, dtype=np.float64)
        rel = np.mod(t - self.breakpoints[0], TWO_PI)
        return np.asarray(
            np.searchsorted(self.breakpoints - self.breakpoints[0], rel, side="right") - 1
        )

    def __call__(self, theta: ArrayLike) -> FloatArray:
        """Evaluate ``f(theta)``."""
        t = np.asarray(theta, dtype=np.float64)
        w = self.vectors[self.piece(t)]
        ux, uy = support_normal(t)
        return np.asarray(w[..., 0] * ux + w[..., 1] * uy, dtype=np.float64)

    def derivative(self, theta: ArrayLike) -> FloatArray:
        """Right derivative ``f'(theta+) = w_k . (cos theta, sin theta)``.

        Examples
        --------
        >>> f = radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
        >>> float(f.derivative(0.1)) > 0
        True
        """
        t = np.asarray(theta, dtype=np.float64)
        w = self.vectors[self.piece(t)]
        return np.asarray(w[..., 0] * np.cos(t) + w[..., 1] * np.sin(t), dtype=np.float64)


def _envelope(
    breaks: FloatArray, candidates: FloatArray, kind: str, atol: float
) -> PiecewiseSinusoid:
    b = np.sort(np.mod(breaks, TWO_PI))
    keep = [float(b[0])]
    for x in b[1:]:
        if x - keep[-1] > atol:
            keep.append(float(x))
    if len(keep) > 1 and keep[0] + TWO_PI - keep[-1] <= atol:
        keep.pop()
    bp = np.array(keep)
    ends = np.append(bp[1:], bp[0] + TWO_PI)
    mid = 0.5 * (bp + ends)
    ux, uy = support_normal(mid)
    values = candidates[:, 0][None, :] * ux[:, None] + candidates[:, 1][None, :] * uy[:, None]
    vec = candidates[np.argmax(values, axis=1)]
    # merge neighbouring pieces with the same active vector
    previous = np.roll(vec, 1, axis=0)
    same = np.all(np.isclose(vec, previous, rtol=0.0, atol=ORIENTING_PIECE_ATOL), axis=1)
    if np.all(same):
        same[0] = False
    start = int(np.argmin(same))
    order = np.roll(np.arange(bp.size), -start)
    bp, vec, same = bp[order], vec[order], same[order]
    sel = ~same
    bp_out = bp[sel]
    bp_out = np.where(bp_out < bp_out[0], bp_out + TWO_PI, bp_out)
    return PiecewiseSinusoid(frozen_copy(bp_out), frozen_copy(vec[sel]), kind)


def _edge_breaks(hull: FloatArray) -> FloatArray:
    e = np.roll(hull, -1, axis=0) - hull
    normal_angle = np.arctan2(-e[:, 0], e[:, 1])  # outward normal (e_y, -e_x) of a CCW edge
    return np.asarray(normal_angle + 0.5 * math.pi, dtype=np.float64)


def radius_function(
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, atol: float = ANGLE_ATOL
) -> PiecewiseSinusoid:
    """Piecewise radius function about a centre of friction (section 7.4, figure 7.22).

    The breakpoints are exact: the support vertex changes where the support
    line is parallel to an edge, ``theta = angle(outward edge normal) + pi/2``.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used).
    centre : array_like, shape (2,)
        Centre of friction; it may lie outside the polygon (exercise 7.10).
    atol : float
        Breakpoints closer than this merge.

    Returns
    -------
    PiecewiseSinusoid

    Raises
    ------
    ValidationError
        Fewer than 3 vertices or zero area.

    Examples
    --------
    >>> f = radius_function([[0, 0], [1, 0], [1, 1], [0, 1]], centre=[0.5, 0.5])
    >>> round(float(f(0.0)), 12), round(float(f(np.pi / 4)) ** 2, 12)
    (0.5, 0.5)
    """
    hull = part_hull(polygon)
    c = as_vector(centre, 2, name="centre")
    return _envelope(_edge_breaks(hull), hull - c, "radius", atol)


def diameter_function(polygon: ArrayLike, *, atol: float = ANGLE_ATOL) -> PiecewiseSinusoid:
    """Piecewise diameter function: a maximum of sinusoids of vertex differences (ex. 7.11).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used).
    atol : float
        Breakpoints closer than this merge.

    Returns
    -------
    PiecewiseSinusoid
        Active vectors are differences of two vertices; period ``pi``.

    Examples
    --------
    >>> f = diameter_function([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> float(f(0.0)), float(f(np.pi / 2))
    (1.0, 2.0)
    """
    hull = part_hull(polygon)
    breaks = _edge_breaks(hull)
    diffs = (hull[:, None, :] - hull[None, :, :]).reshape(-1, 2)
    return _envelope(np.concatenate((breaks, breaks + math.pi)), diffs, "diameter", atol)
