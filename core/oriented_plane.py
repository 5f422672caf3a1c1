"""The oriented plane: points, directed lines and their duals (Mason 2001, section 5.5).

A point of the oriented plane (def. 5.5) is a homogeneous triple ``(x, y, w)``
up to *positive* scale: ``w > 0`` is the positive plane (label ``+``),
``w < 0`` the negative plane (label ``-``), both with Euclidean coordinates
``(x/w, y/w)``, and ``w = 0`` an ideal point in the direction ``(x, y)``.
Antipodal triples ``h`` and ``-h`` are different points. A directed line is a
covector ``l`` up to positive scale, with the points ``l . h = 0`` on it and
``l . h > 0`` on its positive (left) side; a line and the point with the same
triple are duals (figures 5.15-5.16).

The instantaneous centres of twists and the force duals of wrenches, which
map planar twists and wrenches into this plane, are in
:mod:`mechmanip.planar_twists`; the cones drawn in it (Reuleaux's method,
moment labeling, the force dual) in :mod:`mechmanip.graphical`.

Examples
--------
>>> from mechmanip.oriented_plane import OrientedPoint, oriented_line_through
>>> line = oriented_line_through(OrientedPoint.finite(0, 0), OrientedPoint.finite(1, 0))
>>> line.direction, line.side(OrientedPoint.finite(0, 1))
(array([1., 0.]), 1)
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.tolerances import CONE_ATOL, GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = [
    "OrientedLine",
    "OrientedPoint",
    "as_oriented_point",
    "dual_line",
    "dual_point",
    "line_of_action",
    "oriented_line_through",
    "same_point",
    "unit_triple",
]


def _fmt(values: Iterable[float]) -> str:
    return "(" + ", ".join(f"{v:.6g}" for v in values) + ")"


# ---------------------------------------------------------------------------
# The oriented plane (section 5.5)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class OrientedPoint(ArrayValue):
    """A point of Mason's oriented plane: a homogeneous triple up to positive scale.

    The triple ``(x, y, w)`` and every ``(k x, k y, k w)`` with ``k > 0`` are
    the same point (Mason 2001, def. 5.5, eq. 5.41). ``w > 0`` gives the point
    ``(x/w, y/w)`` of the positive plane (label ``+``), ``w < 0`` the point
    ``(x/w, y/w)`` of the negative plane (label ``-``), and ``w = 0`` an ideal
    point (on the line at infinity) in the direction ``(x, y)``. Antipodes
    ``h`` and ``-h`` are different points: the oriented plane is a sphere,
    not the projective plane.

    The triple is stored normalised to unit length as a read-only array, so
    the test ``|w| <= atol`` for an ideal point is scale free.

    Parameters
    ----------
    homogeneous : array_like of shape (3,)
        Homogeneous coordinates ``(x, y, w)``, finite and not all zero. Prefer
        the constructors :meth:`finite`, :meth:`at_infinity` and
        :meth:`from_homogeneous`.

    Raises
    ------
    ShapeError, NonFiniteError
        If the triple has the wrong shape or is not finite.
    ValidationError
        If the triple is ``(0, 0, 0)``.

    Notes
    -----
    ``==`` compares the stored normalised triples exactly (and ``hash`` agrees
    with it, see :class:`mechmanip._values.ArrayValue`); use :func:`same_point`
    for a comparison with a tolerance.
    The properties :attr:`sign`, :attr:`euclidean` and :attr:`direction` treat
    ``|w| <= GEOMETRY_ATOL`` (of the unit triple) as an ideal point; the
    methods :meth:`is_finite` and :meth:`is_at_infinity` take the tolerance as
    a keyword.

    References
    ----------
    Mason 2001, section 5.5, definition 5.5; Stolfi (1988), oriented projective
    geometry.

    Examples
    --------
    >>> import numpy as np
    >>> p = OrientedPoint.finite(2.0, 1.0, sign=-1)
    >>> p.sign, p.euclidean
    (-1, array([2., 1.]))
    >>> np.round(p.homogeneous * np.sqrt(6), 12)
    array([-2., -1., -1.])
    >>> p == OrientedPoint.from_homogeneous([-4, -2, -2])
    True
    >>> same_point(p, OrientedPoint.finite(2.0, 1.0))  # the antipode is another point
    False
    >>> q = OrientedPoint.at_infinity([0, 3])
    >>> q.sign, q.is_at_infinity(), q.direction
    (0, True, array([0., 1.]))
    >>> np.asarray(q)
    array([0., 1., 0.])
    """

    homogeneous: FloatArray

    def __post_init__(self) -> None:
        h = as_vector(self.homogeneous, 3, name="homogeneous coordinates (x, y, w)")
        scale = float(np.max(np.abs(h)))
        if scale == 0.0:
            raise ValidationError(
                "Expected homogeneous coordinates (x, y, w) not all zero, got (0, 0, 0): "
                "the zero triple is not a point of the oriented plane"
            )
        h = h / scale
        # "+ 0.0" turns -0.0 into 0.0 so equal points print and hash alike.
        object.__setattr__(self, "homogeneous", frozen_copy(h / np.linalg.norm(h) + 0.0))

    # -- constructors -------------------------------------------------------

    @classmethod
    def from_homogeneous(cls, h: ArrayLike) -> OrientedPoint:
        """Return the oriented point of the homogeneous triple ``h = (x, y, w)``.

        Parameters
        ----------
        h : array_like of shape (3,)
            Finite, not all zero; any positive multiple gives the same point.

        Returns
        -------
        OrientedPoint

        Raises
        ------
        ShapeError, NonFiniteError, ValidationError

        Examples
        --------
        >>> OrientedPoint.from_homogeneous([2, 4, -2])
        OrientedPoint.finite(-1.0, -2.0, sign=-1)
        """
        return cls(as_vector(h, 3, name="homogeneous coordinates (x, y, w)"))

    @classmethod
    def finite(cls, x: float, y: float, sign: int = 1) -> OrientedPoint:
        """Return the point ``(x, y)`` of the positive (``sign=1``) or negative plane.

        The homogeneous triple is ``sign * (x, y, 1)``.

        Parameters
        ----------
        x, y : float
            Euclidean coordinates.
        sign : {1, -1}
            The label of the point.

        Returns
        -------
        OrientedPoint

        Raises
        ------
        ValidationError
            If ``sign`` is not ``1`` or ``-1``.
        NonFiniteError
            If ``x`` or ``y`` is not finite.

        Examples
        --------
        >>> OrientedPoint.finite(0, 0).homogeneous
        array([0., 0., 1.])
        >>> OrientedPoint.finite(1, 0, sign=-1).euclidean
        array([1., 0.])
        """
        if isinstance(sign, bool) or sign not in (1, -1):
            raise ValidationError(f"Expected sign to be +1 or -1, got {sign!r}")
        xy = as_vector([x, y], 2, name="point (x, y)")
        return cls(float(sign) * np.array([xy[0], xy[1], 1.0]))

    @classmethod
    def at_infinity(cls, direction: ArrayLike) -> OrientedPoint:
        """Return the ideal point in the direction ``(dx, dy)``: triple ``(dx, dy, 0)``.

        Parameters
        ----------
        direction : array_like of shape (2,)
            Any non-zero vector; only its direction matters.

        Returns
        -------
        OrientedPoint

        Raises
        ------
        ShapeError, NonFiniteError
        ValidationError
            If ``direction`` is the zero vector.

        Examples
        --------
        >>> OrientedPoint.at_infinity([-2, 0])
        OrientedPoint.at_infinity((-1.0, 0.0))
        """
        d = as_vector(direction, 2, name="direction")
        if not np.any(d):
            raise ValidationError("Expected direction of an ideal point to be non-zero, got (0, 0)")
        return cls(np.array([d[0], d[1], 0.0]))

    # -- queries ------------------------------------------------------------

    def is_finite(self, *, atol: float = GEOMETRY_ATOL) -> bool:
        """Return True when the point is in the positive or negative plane.

        Parameters
        ----------
        atol : float
            The point is ideal when ``|w| <= atol`` for the unit-length triple
            (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

        Examples
        --------
        >>> OrientedPoint.from_homogeneous([1, 0, 1e-14]).is_finite()
        False
        >>> OrientedPoint.from_homogeneous([1, 0, 1e-14]).is_finite(atol=0.0)
        True
        """
        return bool(abs(float(self.homogeneous[2])) > atol)

    def is_at_infinity(self, *, atol: float = GEOMETRY_ATOL) -> bool:
        """Return True for an ideal point: ``|w| <= atol`` of the unit-length triple.

        Examples
        --------
        >>> OrientedPoint.at_infinity([1, 1]).is_at_infinity()
        True
        """
        return not self.is_finite(atol=atol)

    @property
    def sign(self) -> int:
        """The label: ``1`` (positive plane), ``-1`` (negative plane) or ``0`` (ideal).

        Uses the default tolerance ``GEOMETRY_ATOL`` on the unit-length triple.

        Examples
        --------
        >>> OrientedPoint.finite(3, 4, sign=-1).sign
        -1
        """
        w = float(self.homogeneous[2])
        if abs(w) <= GEOMETRY_ATOL:
            return 0
        return 1 if w > 0 else -1

    @property
    def euclidean(self) -> FloatArray:
        """The Euclidean coordinates ``(x/w, y/w)`` of a finite point, shape (2,).

        Raises
        ------
        ValidationError
            If the point is at infinity (``|w| <= GEOMETRY_ATOL``).

        Examples
        --------
        >>> OrientedPoint.from_homogeneous([-2, -4, -2]).euclidean
        array([1., 2.])
        """
        if self.sign == 0:
            raise ValidationError(
                "Expected a finite point of the oriented plane, got a point at infinity "
                f"in direction {_fmt(self.homogeneous[:2])}; use .direction for ideal points"
            )
        h = self.homogeneous
        return np.array([h[0] / h[2], h[1] / h[2]]) + 0.0

    @property
    def direction(self) -> FloatArray:
        """The unit direction ``(x, y) / |(x, y)|`` of an ideal point, shape (2,).

        This is the point of the unit circle that represents the ideal point
        in the book's drawings (section 5.5).

        Raises
        ------
        ValidationError
            If the point is finite.

        Examples
        --------
        >>> OrientedPoint.at_infinity([0, -5]).direction
        array([ 0., -1.])
        """
        if self.sign != 0:
            raise ValidationError(
                "Expected a point at infinity, got the finite point "
                f"{_fmt(self.euclidean)} with sign {self.sign:+d}; use .euclidean"
            )
        xy = self.homogeneous[:2]
        return np.array(xy / np.linalg.norm(xy))

    def antipode(self) -> OrientedPoint:
        """Return the antipodal point ``-h`` (same Euclidean position, opposite sign).

        Examples
        --------
        >>> OrientedPoint.finite(1, 2).antipode()
        OrientedPoint.finite(1.0, 2.0, sign=-1)
        """
        return OrientedPoint(-self.homogeneous)

    # -- protocol -----------------------------------------------------------

    def __array__(self, dtype: npt.DTypeLike | None = None, copy: bool | None = None) -> FloatArray:
        """Return the unit homogeneous triple, so ``np.asarray(point)`` has shape (3,)."""
        if dtype is not None:
            return self.homogeneous.astype(dtype)
        if copy:
            return self.homogeneous.copy()
        return self.homogeneous

    def __repr__(self) -> str:
        x, y, w = (float(v) for v in self.homogeneous)
        if w == 0.0:
            n = math.hypot(x, y)
            return f"OrientedPoint.at_infinity(({x / n + 0.0!r}, {y / n + 0.0!r}))"
        ex, ey = x / w + 0.0, y / w + 0.0
        if math.isfinite(ex) and math.isfinite(ey):
            return f"OrientedPoint.finite({ex!r}, {ey!r}, sign={1 if w > 0 else -1})"
        return f"OrientedPoint.from_homogeneous(({x!r}, {y!r}, {w!r}))"


def as_oriented_point(value: OrientedPoint | ArrayLike, *, name: str = "point") -> OrientedPoint:
    """Return ``value`` as an :class:`OrientedPoint` (a point, or a homogeneous triple).

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError
        If a triple is malformed or zero; the message names ``name``.

    Examples
    --------
    >>> as_oriented_point([2, 0, 2])
    OrientedPoint.finite(1.0, 0.0, sign=1)
    """
    if isinstance(value, OrientedPoint):
        return value
    return OrientedPoint(as_vector(value, 3, name=f"{name} (homogeneous x, y, w)"))


def same_point(
    a: OrientedPoint | ArrayLike, b: OrientedPoint | ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> bool:
    """Return True when ``a`` and ``b`` are the same point of the oriented plane.

    The unit-length homogeneous triples are compared component-wise,
    ``max |a - b| <= atol``: a chordal distance on the sphere of def. 5.5, so
    it works uniformly for finite and ideal points. Antipodal points (same
    Euclidean position, opposite labels) are different points.

    Parameters
    ----------
    a, b : OrientedPoint or array_like of shape (3,)
        Points, or homogeneous triples (any positive scale).
    atol : float
        Tolerance on the unit triples (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    bool

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError
        If a triple is malformed or zero.

    References
    ----------
    Mason 2001, section 5.5.

    Examples
    --------
    >>> same_point([1, 2, 1], [2, 4, 2])
    True
    >>> same_point([1, 2, 1], [-1, -2, -1])
    False
    >>> same_point(OrientedPoint.finite(1, 2), [1, 2, 1 + 1e-9], atol=1e-8)
    True
    """
    pa = as_oriented_point(a, name="a")
    pb = as_oriented_point(b, name="b")
    return bool(np.max(np.abs(pa.homogeneous - pb.homogeneous)) <= atol)


def unit_triple(point: OrientedPoint | ArrayLike) -> FloatArray:
    """Return the unit homogeneous triple of an oriented point (or of a non-zero triple).

    Parameters
    ----------
    point : OrientedPoint or array_like of shape (3,)

    Returns
    -------
    numpy.ndarray of shape (3,)
        ``h / |h|``; an :class:`OrientedPoint` is already stored this way.

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the triple is ``(0, 0, 0)``.

    Examples
    --------
    >>> unit_triple([0.0, 3.0, 4.0])
    array([0. , 0.6, 0.8])
    """
    if isinstance(point, OrientedPoint):
        return point.homogeneous
    h = as_vector(point, 3, name="homogeneous point (x, y, w)")
    n = float(np.linalg.norm(h))
    if n == 0.0:
        raise ValidationError("Expected a non-zero homogeneous triple, got (0, 0, 0)")
    return np.asarray(h / n)


# ---------------------------------------------------------------------------
# Lines of the oriented plane and the dual map (sections 5.5, 5.8)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class OrientedLine(ArrayValue):
    """A directed line of the oriented plane: a covector ``l`` up to positive scale.

    The points on the line are the ``h`` with ``l . h = 0``; ``l . h > 0`` is
    its positive side. For ``+`` points it is the Euclidean line
    ``a x + b y + c = 0`` (``l = (a, b, c)``) directed with the positive side on
    its left, i.e. along ``(b, -a)``; ``-`` points see the sides swapped.
    ``l = (0, 0, 1)`` is the line at infinity (every finite ``+`` point on its
    positive side). The line of action of a wrench is the line whose covector
    is the wrench's force dual (:func:`line_of_action`), and a line and the
    point with the same triple are duals (:func:`dual_point`, figure 5.15).

    Parameters
    ----------
    covector : array_like of shape (3,)
        Not all zero; stored with unit length.

    Examples
    --------
    >>> line = OrientedLine([0.0, 1.0, 0.0])  # the x axis, directed along +x
    >>> line.direction, line.side([0.0, 1.0, 1.0]), line.side([0.0, -1.0, 1.0])
    (array([1., 0.]), 1, -1)
    >>> line.side([0.0, 1.0, -1.0])  # the - point at (0, -1) is on the positive side
    1
    """

    covector: FloatArray

    def __post_init__(self) -> None:
        c = as_vector(self.covector, 3, name="line covector (a, b, c)")
        n = float(np.linalg.norm(c))
        if n == 0.0:
            raise ValidationError("Expected a line covector (a, b, c) not all zero, got (0, 0, 0)")
        object.__setattr__(self, "covector", frozen_copy(c / n + 0.0))

    @property
    def at_infinity(self) -> bool:
        """Whether this is the line at infinity (``a = b = 0``).

        Examples
        --------
        >>> OrientedLine([0, 0, -2]).at_infinity
        True
        """
        return bool(float(np.hypot(self.covector[0], self.covector[1])) <= GEOMETRY_ATOL)

    @property
    def direction(self) -> FloatArray:
        """Unit direction ``(b, -a) / |(a, b)|`` of the line as seen in the ``+`` plane.

        Examples
        --------
        >>> OrientedLine([1.0, 0.0, 0.0]).direction  # the y axis, directed along -y
        array([ 0., -1.])
        """
        a, b, _ = self.covector
        n = math.hypot(a, b)
        if n <= GEOMETRY_ATOL:
            raise ValidationError("Expected a finite line, got the line at infinity")
        return np.array([b / n, -a / n]) + 0.0

    @property
    def point_nearest_origin(self) -> FloatArray:
        """The Euclidean point of the line closest to the origin, ``-c (a, b) / (a^2 + b^2)``.

        Examples
        --------
        >>> OrientedLine([0.0, 1.0, -2.0]).point_nearest_origin  # y = 2
        array([0., 2.])
        """
        a, b, c = self.covector
        n2 = a * a + b * b
        if n2 <= GEOMETRY_ATOL * GEOMETRY_ATOL:
            raise ValidationError("Expected a finite line, got the line at infinity")
        return np.array([-c * a / n2, -c * b / n2]) + 0.0

    def side(self, point: OrientedPoint | ArrayLike, *, atol: float = CONE_ATOL) -> int:
        """``+1``, ``-1`` or ``0``: the sign of ``l . h`` for the unit triple of ``point``.

        Examples
        --------
        >>> OrientedLine([0, 1, 0]).side([5, 0, 1])
        0
        """
        v = float(self.covector @ unit_triple(point))
        return 0 if abs(v) <= atol else (1 if v > 0 else -1)


def oriented_line_through(
    a: OrientedPoint | ArrayLike, b: OrientedPoint | ArrayLike, *, atol: float = CONE_ATOL
) -> OrientedLine:
    """Return the directed line through two oriented points, from ``a`` towards ``b``.

    The covector is ``a x b`` (section 5.5): for two ``+`` points the line runs
    from ``a`` to ``b`` with its positive side on the left, and it is the line
    of action of a force at ``a`` pointing at ``b``. Two points that are not
    antipodes determine one great circle; two ideal points give the line at
    infinity.

    Parameters
    ----------
    a, b : OrientedPoint or array_like of shape (3,)
    atol : float
        The points must not be equal or antipodal: ``|a x b| > atol`` for
        the unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    OrientedLine

    Raises
    ------
    ValidationError
        If the points coincide or are antipodes.

    References
    ----------
    Mason 2001, section 5.5.

    Examples
    --------
    >>> line = oriented_line_through(OrientedPoint.finite(0, 0), OrientedPoint.finite(1, 1))
    >>> line.direction
    array([0.70710678, 0.70710678])
    >>> oriented_line_through([1, 0, 0], [0, 1, 0]).at_infinity
    True
    """
    ha, hb = unit_triple(a), unit_triple(b)
    c = np.cross(ha, hb)
    if float(np.linalg.norm(c)) <= atol:
        raise ValidationError(
            "Expected two points that are neither equal nor antipodes, got triples "
            f"{np.round(ha, 6)} and {np.round(hb, 6)}: they do not determine a line"
        )
    return OrientedLine(c)


def line_of_action(wrench: ArrayLike) -> OrientedLine:
    """Return the directed line of action of a planar wrench ``(fx, fy, n)``.

    Its covector is the force dual ``(-fy, fx, n)``: the moment of the wrench
    about a point ``p`` is ``(-fy, fx, n) . (px, py, 1)``, zero on the line,
    positive on its left (the ``+`` side of the moment labeling, section 5.7).

    Parameters
    ----------
    wrench : array_like of shape (3,)
        Not zero; a pure couple gives the line at infinity.

    Returns
    -------
    OrientedLine

    References
    ----------
    Mason 2001, sections 5.1 and 5.7.

    Examples
    --------
    >>> line = line_of_action([0.0, 1.0, -1.0])  # force +y acting at x = -1
    >>> line.direction, line.point_nearest_origin
    (array([0., 1.]), array([-1.,  0.]))
    """
    w = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
    if not np.any(w):
        raise ValidationError("Expected a non-zero planar wrench, got (0, 0, 0)")
    return OrientedLine(np.array([-w[1], w[0], w[2]]))


def dual_point(line: OrientedLine) -> OrientedPoint:
    """Return the oriented point dual to a directed line (figure 5.15).

    The dual of ``l = (a, b, c)`` is the point with the same triple: on the
    perpendicular from the origin to the line, on the other side of the
    origin, at the inverse of the line's distance (exercise 5.6), labelled
    with the sign of ``c``. For a line of action this is the force dual of
    the wrench (eq. 5.42).

    Examples
    --------
    >>> dual_point(line_of_action([0.0, 1.0, -1.0]))
    OrientedPoint.finite(1.0, 0.0, sign=-1)
    """
    if not isinstance(line, OrientedLine):
        raise ValidationError(f"Expected an OrientedLine, got {type(line).__name__}")
    return OrientedPoint(line.covector)


def dual_line(point: OrientedPoint | ArrayLike) -> OrientedLine:
    """Return the directed line dual to an oriented point (figure 5.16).

    The dual of ``P`` is the locus of the duals of all lines through ``P``:
    the line whose covector is ``P``'s triple (``l . P = 0`` for the lines
    through ``P``, so their duals ``l`` satisfy ``P . l = 0``). ``dual_point``
    and ``dual_line`` are inverse: ``P** = P``.

    Examples
    --------
    >>> line = dual_line(OrientedPoint.finite(0.0, 2.0))
    >>> line.point_nearest_origin  # y = -1/2
    array([ 0. , -0.5])
    """
    return OrientedLine(unit_triple(point))
