"""Plücker lines: directed lines of space and their reciprocal product (Mason 2001, section 3.2).

Conventions
-----------
* A Plücker line is ``(q, q0)`` with direction ``q`` and moment ``q0 = p x q``
  for any point ``p`` on the line (eq. 3.111); ``(0, q0)`` is a line at
  infinity (figure 3.7). ``k (q, q0)`` with ``k > 0`` is the same directed line.
* The reciprocal product ``(a, a0) * (b, b0) = a . b0 + a0 . b``
  (eq. 3.118, 3.152), of lines here and of screws, twists and wrenches in
  :mod:`mechmanip.screws`.

:func:`line_through` takes a point and a direction in space; the directed
line of the oriented plane through two points is
:func:`mechmanip.oriented_plane.oriented_line_through`.

Examples
--------
>>> import numpy as np
>>> from mechmanip.lines import line_through, reciprocal_product, line_distance
>>> l1 = line_through([1, 0, 0], [0, 1, 1])     # cube face diagonals (figure 3.9)
>>> l2 = line_through([0, 1, 1], [1, 0, -1])
>>> float(reciprocal_product(l1, l2))
-1.0
>>> round(float(line_distance(l1, l2) * np.sqrt(3)), 12)
1.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mechmanip._values import ArrayValue, array_protocol
from mechmanip.errors import ValidationError
from mechmanip.rotation import transform_parts
from mechmanip.tolerances import GEOMETRY_ATOL, INCIDENCE_ATOL, PLUCKER_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = [
    "Line",
    "line_angle",
    "line_distance",
    "line_moment",
    "line_through",
    "lines_intersect",
    "reciprocal_product",
]


@dataclass(frozen=True, slots=True, init=False, eq=False)
class Line(ArrayValue):
    """A directed line in Plücker coordinates ``(q, q0)``, ``q0 = p x q`` (eq. 3.110-3.114).

    The coordinates are homogeneous: ``k (q, q0)`` with ``k > 0`` is the same
    directed line (``k < 0`` reverses it). ``q . q0 = 0`` is required
    (eq. 3.112). A line with ``q = 0`` is a line at infinity, the
    intersection of the planes normal to ``q0``.

    Parameters
    ----------
    direction : array_like, shape (3,)
        ``q``.
    moment : array_like, shape (3,)
        ``q0``.
    point : array_like, shape (3,), optional
        A point known to lie on the line (checked: ``p x q = q0`` to rounding).
        It is kept as :attr:`anchor` and makes :func:`line_distance` exact far
        from the origin, where the moments ``q0`` of nearby lines are large and
        cancel. Not part of equality.

    Examples
    --------
    >>> Line([0, 0, 1], [0, -1, 0]).point_nearest_origin() + 0.0
    array([1., 0., 0.])
    """

    direction: FloatArray
    moment: FloatArray
    anchor: FloatArray | None = field(default=None, compare=False, repr=False)

    def __init__(
        self, direction: ArrayLike, moment: ArrayLike, *, point: ArrayLike | None = None
    ) -> None:
        q = as_vector(direction, 3, name="direction")
        q0 = as_vector(moment, 3, name="moment")
        scale = max(float(np.linalg.norm(q)), float(np.linalg.norm(q0)))
        if scale == 0.0:
            raise ValidationError(
                "Expected a line, got Plücker coordinates (0, 0), which are no line"
            )
        if abs(float(q @ q0)) > PLUCKER_RTOL * scale * scale:
            raise ValidationError(
                "Expected Plücker coordinates with q . q0 = 0 (eq. 3.112), "
                f"got q . q0 = {float(q @ q0):.3g}"
            )
        anchor = None
        if point is not None:
            anchor = as_vector(point, 3, name="point")
            defect = float(np.linalg.norm(np.cross(anchor, q) - q0))
            size = float(np.linalg.norm(anchor)) * float(np.linalg.norm(q)) + scale
            if not np.any(q) or defect > PLUCKER_RTOL * size:
                raise ValidationError(
                    f"Expected point on the line (p x q = q0), got |p x q - q0| = {defect:.3g}"
                )
            anchor = frozen_copy(anchor)
        object.__setattr__(self, "direction", frozen_copy(q))
        object.__setattr__(self, "moment", frozen_copy(q0))
        object.__setattr__(self, "anchor", anchor)

    @classmethod
    def from_vector(cls, coordinates: ArrayLike) -> Line:
        """Build from the 6-vector ``(q, q0)``.

        Examples
        --------
        >>> Line.from_vector([1, 0, 0, 0, 0, 0]).is_at_infinity
        False
        """
        v = as_vector(coordinates, 6, name="Plücker coordinates")
        return cls(v[:3], v[3:])

    @classmethod
    def through_points(cls, a: ArrayLike, b: ArrayLike) -> Line:
        """The line from point ``a`` toward point ``b``.

        Examples
        --------
        >>> Line.through_points([0, 0, 0], [0, 0, 2]).direction
        array([0., 0., 2.])
        """
        pa = as_vector(a, 3, name="a")
        pb = as_vector(b, 3, name="b")
        if np.array_equal(pa, pb):
            raise ValidationError("Expected two distinct points, got the same point twice")
        return line_through(pa, pb - pa)

    @classmethod
    def at_infinity(cls, normal: ArrayLike) -> Line:
        """The line at infinity ``(0, q0)`` of the planes normal to ``q0``.

        Examples
        --------
        >>> Line.at_infinity([0, 0, 1]).is_at_infinity
        True
        """
        return cls(np.zeros(3), as_vector(normal, 3, name="normal"))

    @property
    def vector(self) -> FloatArray:
        """The 6-vector ``(q, q0)`` (a new array)."""
        return np.concatenate((self.direction, self.moment))

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return array_protocol(self.vector, dtype, copy)

    def transformed(self, t: ArrayLike) -> Line:
        """The line after the rigid displacement ``T = (R, d)``: ``q' = R q``,
        ``q0' = R q0 + d x (R q)`` (the adjoint map, MLS eq. 2.58), its anchor moved too.

        Examples
        --------
        >>> import numpy as np
        >>> from mechmanip.rotation import transform
        >>> line = line_through([0, 0, 0], [0, 0, 1]).transformed(transform(np.eye(3), [1, 0, 0]))
        >>> line.point_nearest_origin() + 0.0, line.contains([1, 0, 5])
        (array([1., 0., 0.]), True)
        """
        r, d = transform_parts(t)
        q = r @ self.direction
        point = None if self.anchor is None else r @ self.anchor + d
        return Line(q, r @ self.moment + np.cross(d, q), point=point)

    def some_point(self) -> FloatArray:
        """A point of the line: its :attr:`anchor` when known, else :meth:`point_nearest_origin`.

        Examples
        --------
        >>> line_through([5, 0, 0], [0, 1, 0]).some_point()
        array([5., 0., 0.])
        """
        if self.anchor is not None:
            return np.array(self.anchor)
        return self.point_nearest_origin()

    @property
    def is_at_infinity(self) -> bool:
        """True when the direction vector is exactly zero."""
        return not bool(np.any(self.direction))

    def normalized(self) -> Line:
        """The same directed line scaled to ``|q| = 1`` (or ``|q0| = 1`` at infinity).

        Examples
        --------
        >>> Line([0, 0, 2], [0, -2, 0]).normalized().direction
        array([0., 0., 1.])
        """
        s = float(np.linalg.norm(self.moment if self.is_at_infinity else self.direction))
        return Line(self.direction / s, self.moment / s, point=self.anchor)

    def point_nearest_origin(self) -> FloatArray:
        """The point ``q x q0 / q . q`` of the line nearest the origin.

        Raises
        ------
        ValidationError
            For a line at infinity.
        """
        if self.is_at_infinity:
            raise ValidationError("A line at infinity has no finite point")
        q, q0 = self.direction, self.moment
        return np.asarray(np.cross(q, q0) / float(q @ q), dtype=np.float64)

    def distance_to_origin(self) -> float:
        """``|q0| / |q|`` (infinite for a line at infinity)."""
        if self.is_at_infinity:
            return math.inf
        return float(np.linalg.norm(self.moment) / np.linalg.norm(self.direction))

    def contains(self, point: ArrayLike, *, atol: float = INCIDENCE_ATOL) -> bool:
        """Whether ``point`` lies on the line: ``p x q = q0`` within ``atol`` (times ``|q|``).

        Examples
        --------
        >>> line_through([1, 0, 0], [0, 1, 0]).contains([1, 5, 0])
        True
        """
        if self.is_at_infinity:
            return False
        p = as_vector(point, 3, name="point")
        err = float(np.linalg.norm(np.cross(p, self.direction) - self.moment))
        return err <= atol * float(np.linalg.norm(self.direction))


def line_through(point: ArrayLike, direction: ArrayLike) -> Line:
    """The directed line through ``point`` along ``direction``: ``(q, p x q)`` (eq. 3.111).

    Raises
    ------
    ValidationError
        If the direction is zero.

    Examples
    --------
    >>> line_through([1, 0, 0], [0, 1, 1]).moment
    array([ 0., -1.,  1.])
    """
    p = as_vector(point, 3, name="point")
    q = as_vector(direction, 3, name="direction")
    if not np.any(q):
        raise ValidationError("Expected a non-zero line direction, got (0, 0, 0)")
    return Line(q, np.cross(p, q), point=p)


def reciprocal_product(a: ArrayLike | Line, b: ArrayLike | Line) -> float:
    """Reciprocal (virtual) product ``a . b0 + a0 . b`` of two screws (eq. 3.118, 3.152).

    For normalised lines it is the signed moment between them; for a twist and
    a wrench it is the power (eq. 5.22).

    Parameters
    ----------
    a, b : Line, Twist, Wrench or array_like of shape (6,)

    Examples
    --------
    >>> reciprocal_product([0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0])
    0.0
    """
    x = as_vector(np.asarray(a), 6, name="a")
    y = as_vector(np.asarray(b), 6, name="b")
    return float(x[:3] @ y[3:] + x[3:] @ y[:3])


def line_moment(l1: Line, l2: Line) -> float:
    """Signed moment between two directed lines: ``(l1 * l2) / (|q1| |q2|)`` (eq. 3.117).

    Equals ``-d sin(theta)`` in the orientation of the book's figure 3.8 sign
    convention of ``q1 . ((p2 - p1) x q2)``.

    Examples
    --------
    >>> l1 = line_through([1, 0, 0], [0, 1, 1]); l2 = line_through([0, 1, 1], [1, 0, -1])
    >>> round(line_moment(l1, l2), 12)
    -0.5
    """
    for name, line in (("l1", l1), ("l2", l2)):
        if line.is_at_infinity:
            raise ValidationError(f"Expected {name} to be a finite line, got a line at infinity")
    scale = float(np.linalg.norm(l1.direction) * np.linalg.norm(l2.direction))
    return reciprocal_product(l1, l2) / scale


def line_angle(l1: Line, l2: Line) -> float:
    """Angle in ``[0, pi]`` between the directions of two directed lines.

    ``atan2(|q1 x q2|, q1 . q2)``. The book's example of figure 3.9 gives
    ``sin(theta) = sqrt(3)/2`` and reports the undirected angle 60 degrees;
    for the directed lines this returns 120 degrees (``pi`` minus it).

    Examples
    --------
    >>> import numpy as np
    >>> l1 = line_through([1, 0, 0], [0, 1, 1]); l2 = line_through([0, 1, 1], [1, 0, -1])
    >>> round(float(np.degrees(line_angle(l1, l2))), 9)
    120.0
    """
    for name, line in (("l1", l1), ("l2", l2)):
        if line.is_at_infinity:
            raise ValidationError(f"Expected {name} to be a finite line, got a line at infinity")
    q1, q2 = l1.direction, l2.direction
    return math.atan2(float(np.linalg.norm(np.cross(q1, q2))), float(q1 @ q2))


def line_distance(l1: Line, l2: Line, *, atol: float = GEOMETRY_ATOL) -> float:
    """Shortest distance between two lines (eq. 3.120), parallel lines included.

    Eq. 3.120, ``d = |l1 * l2| / |q1 x q2|``, is evaluated about a point ``a``
    of ``l1`` instead of the origin (the product is the same about any point):
    ``l1 * l2 = q1 . m2`` with ``m2 = (b - a) x q2`` for a point ``b`` of ``l2``
    (or ``q02 - a x q2``). About the origin the moments of two lines near
    ``(1e6, 1e6, 1e6)`` are 1e6 times larger than the answer and cancel; about
    ``a`` nothing cancels, and with both lines' anchors
    (:func:`line_through` keeps them) the result is accurate to rounding.
    Parallel lines (``|q1 x q2| <= atol |q1| |q2|``), where eq. 3.120 fails,
    give ``|q1 x m2| / (|q1| |q2|)``.

    Examples
    --------
    >>> line_distance(line_through([0, 0, 0], [1, 0, 0]), line_through([0, 2, 0], [-1, 0, 0]))
    2.0
    >>> a = line_through([1e6, 1e6, 1e6], [1, 0, 0])
    >>> line_distance(a, line_through([1e6, 1e6 + 1, 1e6], [0, 0, 1]))
    1.0
    """
    for name, line in (("l1", l1), ("l2", l2)):
        if line.is_at_infinity:
            raise ValidationError(f"Expected {name} to be a finite line, got a line at infinity")
    q1, q2 = l1.direction, l2.direction
    a = l1.some_point()
    b = l2.anchor
    m2 = l2.moment - np.cross(a, q2) if b is None else np.cross(b - a, q2)
    c = np.cross(q1, q2)
    cross = float(np.linalg.norm(c))
    n1, n2 = float(np.linalg.norm(q1)), float(np.linalg.norm(q2))
    if cross > atol * n1 * n2:
        return abs(float(q1 @ m2)) / cross
    return float(np.linalg.norm(np.cross(q1, m2)) / (n1 * n2))


def lines_intersect(l1: Line, l2: Line, *, atol: float = INCIDENCE_ATOL) -> bool:
    """Whether two lines meet: ``l1 * l2 = 0`` (eq. 3.121); parallel lines meet at infinity.

    ``atol`` bounds ``|l1 * l2| / (|q1| |q2|) = d sin(theta)``, a length, so the
    test is invariant under rigid motions (a line at infinity is sized by ``|q0|``).

    Examples
    --------
    >>> lines_intersect(line_through([0, 0, 0], [1, 0, 0]), line_through([5, 0, 0], [0, 1, 0]))
    True
    >>> lines_intersect(line_through([0, 0, 0], [1, 0, 0]), line_through([0, 0, 1], [0, 1, 0]))
    False
    """

    def size(line: Line) -> float:
        return float(np.linalg.norm(line.moment if line.is_at_infinity else line.direction))

    return abs(reciprocal_product(l1, l2)) <= atol * size(l1) * size(l2)
