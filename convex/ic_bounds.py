"""Bounds on the instantaneous centre of a pushed slider (Mason 2001, section 7.3).

Whatever the support distribution, the slider's rotation centre lies between
Peshkin's tip line and the perpendicular bisector of the contact and the
centre of friction (figures 7.10-7.12), and projects onto the line of action
of the pushing force inside the projection of the support region (the
vertical strip bound, figures 7.13-7.14).

Examples
--------
>>> s = push_bounds([0, -1], [0, 0], 1.0)
>>> s.lower, s.upper
(-1.0, 0.5)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.geometry import cross2
from mechmanip.planar import instantaneous_center
from mechmanip.tolerances import GEOMETRY_ATOL, PUSH_BOUND_RTOL, PUSH_PARALLEL_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "IcStrip",
    "bisector_bound",
    "ic_satisfies_bounds",
    "peshkin_bound",
    "push_bounds",
    "vertical_strip_bound",
]


@dataclass(frozen=True, slots=True, eq=False)
class IcStrip(ArrayValue):
    """The strip ``lower <= (x - origin) . axis <= upper`` of the plane.

    Examples
    --------
    >>> s = IcStrip([0, 0], [1, 0], -1.0, 2.0)
    >>> s.contains([1.5, 7.0]), s.contains([3.0, 0.0])
    (True, False)
    """

    origin: FloatArray
    axis: FloatArray
    lower: float
    upper: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", frozen_copy(as_vector(self.origin, 2, name="origin")))
        object.__setattr__(self, "axis", frozen_copy(as_vector(self.axis, 2, name="axis")))

    def coordinate(self, point: ArrayLike) -> float:
        """``(x - origin) . axis``.

        Examples
        --------
        >>> IcStrip([1, 0], [1, 0], 0.0, 1.0).coordinate([3, 5])
        2.0
        """
        return float((as_vector(point, 2, name="point") - self.origin) @ self.axis)

    def contains(self, point: ArrayLike, *, rtol: float = PUSH_BOUND_RTOL) -> bool:
        """Whether a finite point lies in the (closed) strip.

        Examples
        --------
        >>> IcStrip([0, 0], [0, 1], 0.0, 1.0).contains([5, 1])
        True
        """
        s = self.coordinate(point)
        tol = rtol * max(1.0, abs(self.lower), abs(self.upper))
        return self.lower - tol <= s <= self.upper + tol


def peshkin_bound(contact_point: ArrayLike, center: ArrayLike, radius: float) -> float:
    """Peshkin's tip line for a point push: the IC satisfies ``(x - c).(p - c) >= -a^2``.

    The tip line is dual to the contact point ``p`` with respect to the disc
    of radius ``a`` about the centre of friction ``c`` that circumscribes the
    slider (figures 7.10-7.11); it lies ``a^2/|p - c|`` from ``c``, opposite
    ``p``. Returns the bound's value ``-a^2`` of the coordinate along
    ``p - c``. The bound rests on Peshkin's (unproven) conjecture that
    dipods give the extreme centres, and the book notes the true locus
    bulges slightly past the line: dipods on the circumscribing circle put
    the centre up to about ``0.03 a^2`` past it (tests/test_pushing.py),
    while supports spread inside the slider stayed within it in every
    randomized test.

    Examples
    --------
    >>> peshkin_bound([0, -1], [0, 0], 2.0)
    -4.0
    """
    as_vector(contact_point, 2, name="contact point")
    as_vector(center, 2, name="center")
    a = as_positive(radius, name="radius")
    return -(a**2)


def bisector_bound(contact_point: ArrayLike, center: ArrayLike) -> float:
    """The bisector bound: ``(x - c).(p - c) <= |p - c|^2 / 2`` for the IC ``x``.

    The IC is at least as close to the centre of friction ``c`` as to the
    contact ``p``: it lies on ``c``'s side of their perpendicular bisector
    (figure 7.12; a proof is sketched in exercise 7.6). Returns the upper
    value of the coordinate along ``p - c``.

    Examples
    --------
    >>> bisector_bound([0, -2], [0, 0])
    2.0
    """
    p = as_vector(contact_point, 2, name="contact point")
    c = as_vector(center, 2, name="center")
    return 0.5 * float((p - c) @ (p - c))


def push_bounds(contact_point: ArrayLike, center: ArrayLike, radius: float) -> IcStrip:
    """The strip between Peshkin's tip line and the bisector (section 7.3).

    Examples
    --------
    >>> s = push_bounds([0, -1], [0, 0], 1.0)
    >>> s.lower, s.upper, s.contains([5.0, 0.0])
    (-1.0, 0.5, True)
    """
    p = as_vector(contact_point, 2, name="contact point")
    c = as_vector(center, 2, name="center")
    if float(np.linalg.norm(p - c)) <= GEOMETRY_ATOL:
        raise ValidationError("Expected the contact away from the centre of friction")
    return IcStrip(c, p - c, peshkin_bound(p, c, radius), bisector_bound(p, c))


def vertical_strip_bound(support_region: ArrayLike, force: ArrayLike) -> IcStrip:
    """The vertical strip bound: the IC projects onto the line of action inside the
    projection of the support region (figures 7.13-7.14).

    Parameters
    ----------
    support_region : array_like, shape (m, 2)
        Points whose convex hull contains every support (vertices or supports).
    force : array_like, shape (2,)
        Direction of the applied force.

    Examples
    --------
    >>> vertical_strip_bound([[-1, -1], [1, -1], [1, 1], [-1, 1]], [0, 1]).contains([9, 0.5])
    True
    """
    pts = as_finite_array(support_region, name="support region", shape=(None, 2))
    f = as_vector(force, 2, name="force")
    norm = float(np.linalg.norm(f))
    if norm <= GEOMETRY_ATOL:
        raise ValidationError("Expected a non-zero force direction")
    u = f / norm
    proj = pts @ u
    return IcStrip(np.zeros(2), u, float(proj.min()), float(proj.max()))


def ic_satisfies_bounds(
    twist: ArrayLike,
    contact_point: ArrayLike,
    force: ArrayLike,
    support_points: ArrayLike,
    *,
    center: ArrayLike | None = None,
    radius: float | None = None,
    rtol: float = PUSH_BOUND_RTOL,
) -> tuple[bool, bool, bool]:
    """Check a slider twist against the Peshkin, bisector and vertical-strip bounds.

    ``center`` (the centre of friction) defaults to the supports' centroid,
    ``radius`` to the farthest support from it. Ideal centres (translations)
    satisfy the Peshkin and bisector bounds when the translation is along
    ``p - c`` (their strip is then bounded in the IC's direction), and the
    strip bound when the translation is along the force.

    Returns
    -------
    (peshkin, bisector, strip) : tuple of bool

    Examples
    --------
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> ic_satisfies_bounds([0.0, 1.5, 1.0], [0.5, -1.0], [0, 1], sq)   # IC (-1.5, 0)
    (True, True, True)
    """
    q = as_vector(twist, 3, name="twist")
    p = as_vector(contact_point, 2, name="contact point")
    f = as_vector(force, 2, name="force")
    pts = as_finite_array(support_points, name="support points", shape=(None, 2))
    c = pts.mean(axis=0) if center is None else as_vector(center, 2, name="center")
    a = float(np.max(np.linalg.norm(pts - c, axis=1))) if radius is None else radius
    ic = instantaneous_center(q)
    if ic.is_at_infinity(atol=GEOMETRY_ATOL):
        v = q[:2] / np.linalg.norm(q[:2])
        u = (p - c) / np.linalg.norm(p - c)
        par = abs(float(cross2(v, f / np.linalg.norm(f)))) <= PUSH_PARALLEL_ATOL
        ok_pb = abs(float(cross2(v, u))) <= PUSH_PARALLEL_ATOL
        return ok_pb, ok_pb, par
    x = ic.euclidean
    strip = push_bounds(p, c, a)
    s = strip.coordinate(x)
    tol = rtol * max(1.0, a * a)
    ok_p = s >= strip.lower - tol
    ok_b = s <= strip.upper + tol
    ok_v = vertical_strip_bound(pts, f).contains(x, rtol=rtol)
    return bool(ok_p), bool(ok_b), bool(ok_v)
