"""Planar kinematics: the oriented plane, rotation centres, centrodes and mobility.

This module follows Mason (2001), sections 2.2 (planar kinematics, centrodes),
2.6 (kinematic mechanisms, Grübler's formula), 5.5 (the oriented plane),
5.6 (instantaneous centres and Reuleaux's method) and 5.8 (force dual).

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
Mason's graphical methods (sections 2.5, 5.5-5.9, 6.4, 7.5) live in
:mod:`mechmanip.graphical` and are also reachable here, loaded on first use
(PEP 562): the oriented-plane geometry (:class:`OrientedLine`,
``line_through``, ``line_of_action``, ``dual_point``, ``dual_line``,
``oriented_hull``, ``covers_oriented_plane`` and :class:`PlaneCover`), the
regions as data (:class:`ConeRegion`, :class:`RegionKind`, ``CONE_ATOL``),
Reuleaux's method (``reuleaux``), moment labeling (``moment_labeling``,
``moment_label``), the force dual (``force_dual_hull``,
``friction_cone_segment``, ``zigzag_locus`` and :class:`ZigzagLocus`,
``closure_arrangements``) and the conversions (``supplementary_region``,
``twist_of_center``, ``wrench_of_dual``). The plots are the ``plot_*``
functions of :mod:`mechmanip.plotting`.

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

import math
import operator
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_real, as_vector, frozen_copy

#: Names of :mod:`mechmanip.graphical` reachable as ``mechmanip.planar.<name>`` (PEP 562).
_GRAPHICAL_NAMES = (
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
    "line_through",
    "moment_label",
    "moment_labeling",
    "oriented_hull",
    "reuleaux",
    "supplementary_region",
    "twist_of_center",
    "wrench_of_dual",
    "zigzag_locus",
)

if TYPE_CHECKING:  # pragma: no cover - the runtime path is __getattr__ below
    from mechmanip.graphical import (
        CONE_ATOL,
        ConeRegion,
        OrientedLine,
        PlaneCover,
        RegionKind,
        ZigzagLocus,
        closure_arrangements,
        covers_oriented_plane,
        dual_line,
        dual_point,
        force_dual_hull,
        friction_cone_segment,
        line_of_action,
        line_through,
        moment_label,
        moment_labeling,
        oriented_hull,
        reuleaux,
        supplementary_region,
        twist_of_center,
        wrench_of_dual,
        zigzag_locus,
    )
else:

    def __getattr__(name: str) -> object:
        """Load the graphical methods on first use (they import this module)."""
        if name in _GRAPHICAL_NAMES:
            import importlib

            value = getattr(importlib.import_module("mechmanip.graphical"), name)
            globals()[name] = value
            return value
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted({*globals(), *_GRAPHICAL_NAMES})


__all__ = [
    "CONE_ATOL",
    "Centrodes",
    "ConeRegion",
    "OrientedLine",
    "OrientedPoint",
    "PlaneCover",
    "RegionKind",
    "ZigzagLocus",
    "centrodes",
    "centrodes_from_derivatives",
    "closure_arrangements",
    "covers_oriented_plane",
    "displacement_from_points",
    "dual_line",
    "dual_point",
    "elliptic_trammel_poses",
    "force_dual",
    "force_dual_hull",
    "four_bar_instantaneous_center",
    "four_bar_joints",
    "four_bar_poses",
    "friction_cone_segment",
    "grubler",
    "grubler_loops",
    "instantaneous_center",
    "line_of_action",
    "line_through",
    "moment_label",
    "moment_labeling",
    "oriented_hull",
    "reuleaux",
    "rotation_center",
    "rotation_center_of_displacement",
    "same_point",
    "supplementary_region",
    "twist_from_center",
    "twist_of_center",
    "wrench_from_dual",
    "wrench_of_dual",
    "zigzag_locus",
]


def _rot2(theta: float) -> FloatArray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _perp(v: FloatArray) -> FloatArray:
    """Rotate the last axis by +90 degrees: ``(x, y) -> (-y, x)``."""
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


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


def _as_point(value: OrientedPoint | ArrayLike, name: str) -> OrientedPoint:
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
    pa = _as_point(a, "a")
    pb = _as_point(b, "b")
    return bool(np.max(np.abs(pa.homogeneous - pb.homogeneous)) <= atol)


# ---------------------------------------------------------------------------
# Instantaneous centres and force duals (sections 5.6, 5.8)
# ---------------------------------------------------------------------------


def instantaneous_center(twist: ArrayLike) -> OrientedPoint:
    """Return the instantaneous centre of a planar twist as an oriented point.

    For ``(vx, vy, omega)`` the centre is the homogeneous triple
    ``(-vy, vx, omega)``: the point ``(-vy/omega, vx/omega)`` labelled with the
    sign of ``omega``; a translation (``omega = 0``) gives the ideal point in
    the direction ``(-vy, vx)``, perpendicular to the velocity. The body point
    at a finite centre has zero velocity.

    Parameters
    ----------
    twist : array_like of shape (3,)
        ``(vx, vy, omega)``: velocity of the body point at the origin, then
        angular velocity. A ``PlanarTwist`` (anything ``np.asarray`` turns
        into a 3-vector) is accepted.

    Returns
    -------
    OrientedPoint

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the twist is zero (it has no centre).

    References
    ----------
    Mason 2001, section 5.6; corollary 2.2.

    Examples
    --------
    >>> instantaneous_center([0, 0, 1])
    OrientedPoint.finite(0.0, 0.0, sign=1)
    >>> c = instantaneous_center([1.0, 2.0, -0.5])
    >>> c.sign, c.euclidean
    (-1, array([ 4., -2.]))
    >>> instantaneous_center([1, 0, 0]).is_at_infinity()
    True
    """
    v = as_vector(twist, 3, name="planar twist (vx, vy, omega)")
    if not np.any(v):
        raise ValidationError(
            "Expected a non-zero planar twist (vx, vy, omega), got (0, 0, 0): "
            "the zero twist has no instantaneous centre"
        )
    return OrientedPoint(np.array([-v[1], v[0], v[2]]))


def force_dual(wrench: ArrayLike) -> OrientedPoint:
    """Return the force dual of a planar wrench: the oriented point ``(-fy, fx, n)``.

    For ``(fx, fy, n)`` the dual is the point ``(-fy/n, fx/n)`` labelled with
    the sign of ``n`` (Mason 2001, eq. 5.42). It lies on the perpendicular from
    the origin to the line of force, on the other side of the origin, at the
    inverse of the line's distance from the origin (exercise 5.6). A force
    through the origin (``n = 0``) maps to an ideal point; a pure couple
    (``f = 0``) maps to the origin.

    Parameters
    ----------
    wrench : array_like of shape (3,)
        ``(fx, fy, n)``: force, then moment about the origin. A
        ``PlanarWrench`` is accepted.

    Returns
    -------
    OrientedPoint

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the wrench is zero.

    References
    ----------
    Mason 2001, section 5.8, eq. 5.42.

    Examples
    --------
    >>> force_dual([0.0, 1.0, -1.0])  # finger at (-1, -1) pushing +y (figure 5.8)
    OrientedPoint.finite(1.0, 0.0, sign=-1)
    >>> force_dual([1, 0, 0])
    OrientedPoint.at_infinity((0.0, 1.0))
    """
    f = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
    if not np.any(f):
        raise ValidationError(
            "Expected a non-zero planar wrench (fx, fy, n), got (0, 0, 0): "
            "the zero wrench has no force dual"
        )
    return OrientedPoint(np.array([-f[1], f[0], f[2]]))


def _scaled_inverse(
    point: OrientedPoint, third: float | None, *, what: str, name: str
) -> FloatArray:
    h = point.homogeneous
    out = np.array([h[1], -h[0], h[2]]) + 0.0
    if third is None:
        return out
    value = float(third)
    if not math.isfinite(value) or value == 0.0:
        raise ValidationError(f"Expected {name} to be finite and non-zero, got {third!r}")
    if point.sign == 0:
        raise ValidationError(
            f"Expected a finite {what} when {name} is given, got a point at infinity: "
            f"its {name} is zero; omit {name} and scale the unit-norm result instead"
        )
    if (value > 0) != (point.sign > 0):
        raise ValidationError(
            f"Expected {name} with the sign of the {what} ({point.sign:+d}), got {value!r}: "
            "an oriented point fixes the sense of rotation"
        )
    return np.array(out * (value / h[2]) + 0.0)


def twist_from_center(
    center: OrientedPoint | ArrayLike, *, omega: float | None = None
) -> FloatArray:
    """Return a planar twist ``(vx, vy, omega)`` whose instantaneous centre is ``center``.

    The inverse of :func:`instantaneous_center`: the homogeneous triple
    ``(x, y, w)`` maps to the twist ``k (y, -x, w)`` with ``k > 0``. An
    oriented point fixes a twist only up to positive scale, so:

    * ``omega=None`` returns the representative of unit Euclidean norm
      (``k = 1`` for the unit triple); for an ideal point this is a unit
      translation.
    * ``omega=w0`` returns the twist with angular velocity ``w0``, which must
      be non-zero with the sign of the centre; the centre must be finite.

    Parameters
    ----------
    center : OrientedPoint or array_like of shape (3,)
        The instantaneous centre (or its homogeneous triple).
    omega : float, optional
        The angular velocity of the returned twist.

    Returns
    -------
    numpy.ndarray of shape (3,)

    Raises
    ------
    ValidationError
        If ``omega`` is zero, not finite, of the wrong sign, or given for an
        ideal centre.

    References
    ----------
    Mason 2001, section 5.6.

    Examples
    --------
    >>> twist_from_center(OrientedPoint.finite(2, 0), omega=0.5)
    array([ 0. , -1. ,  0.5])
    >>> twist_from_center(OrientedPoint.at_infinity([0, 1]))
    array([1., 0., 0.])
    """
    return _scaled_inverse(_as_point(center, "center"), omega, what="centre", name="omega")


def wrench_from_dual(dual: OrientedPoint | ArrayLike, *, moment: float | None = None) -> FloatArray:
    """Return a planar wrench ``(fx, fy, n)`` whose force dual is ``dual``.

    The inverse of :func:`force_dual` (eq. 5.42): the triple ``(x, y, w)`` maps
    to ``k (y, -x, w)`` with ``k > 0``. With ``moment=None`` the representative
    of unit Euclidean norm is returned; with ``moment=n0`` the wrench whose
    moment about the origin is ``n0`` (non-zero, with the sign of the dual,
    which must be finite).

    Parameters
    ----------
    dual : OrientedPoint or array_like of shape (3,)
        The force dual (or its homogeneous triple).
    moment : float, optional
        The moment of the returned wrench about the origin.

    Returns
    -------
    numpy.ndarray of shape (3,)

    Raises
    ------
    ValidationError
        If ``moment`` is zero, not finite, of the wrong sign, or given for an
        ideal dual.

    References
    ----------
    Mason 2001, section 5.8, eq. 5.42.

    Examples
    --------
    >>> wrench_from_dual(OrientedPoint.finite(1, 0, sign=-1), moment=-1)
    array([ 0.,  1., -1.])
    """
    return _scaled_inverse(_as_point(dual, "dual"), moment, what="dual point", name="moment")


# ---------------------------------------------------------------------------
# Finite displacements (section 2.2, theorems 2.3-2.4, figure 2.6)
# ---------------------------------------------------------------------------


def _as_angle(value: float, name: str) -> float:
    return as_real(value, name=name)


def _wrap_angle(theta: float) -> float:
    """Wrap to (-pi, pi]."""
    t = math.remainder(theta, 2.0 * math.pi)
    if t <= -math.pi:
        t += 2.0 * math.pi
    return t


def _center_homogeneous(theta: float, d: FloatArray) -> FloatArray:
    # Fixed point c of x -> R x + d solves (I - R) c = d with
    # I - R = 2 sin(theta/2) M, M = [[s, c], [-c, s]] orthogonal (s, c of theta/2),
    # so c = M^T d / (2 sin(theta/2)): homogeneous (M^T d, 2 sin(theta/2)).
    s, c = math.sin(theta / 2.0), math.cos(theta / 2.0)
    return np.array([s * d[0] - c * d[1], c * d[0] + s * d[1], 2.0 * s])


def displacement_from_points(
    a: ArrayLike,
    b: ArrayLike,
    a_moved: ArrayLike,
    b_moved: ArrayLike,
    *,
    rtol: float = UNIT_ATOL,
    atol: float = GEOMETRY_ATOL,
) -> tuple[float, FloatArray]:
    """Return the displacement ``x -> R(theta) x + d`` that moves ``a, b`` to ``a_moved, b_moved``.

    A planar displacement is determined by the motion of two points
    (theorem 2.3). ``theta`` is the angle from ``b - a`` to
    ``b_moved - a_moved``, in ``(-pi, pi]``; ``d`` maps the midpoint of
    ``a, b`` to the midpoint of the moved pair (which averages the two points
    symmetrically when the data are slightly non-rigid).

    Parameters
    ----------
    a, b : array_like of shape (2,)
        Two distinct points before the displacement.
    a_moved, b_moved : array_like of shape (2,)
        The same points after it.
    rtol : float
        Accepted relative difference of ``|b - a|`` and
        ``|b_moved - a_moved|`` (default :data:`mechmanip.tolerances.UNIT_ATOL`).
    atol : float
        Distance below which ``a`` and ``b`` count as coincident (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    theta : float
        Rotation angle in ``(-pi, pi]``.
    d : numpy.ndarray of shape (2,)
        Translation.

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If ``a`` and ``b`` coincide or the pairs are not rigidly related.

    References
    ----------
    Mason 2001, section 2.2, theorem 2.3.

    Examples
    --------
    >>> theta, d = displacement_from_points([0, 0], [1, 0], [2, 0], [2, 1])
    >>> round(theta, 12), d
    (1.570796326795, array([2., 0.]))
    """
    pa = as_vector(a, 2, name="a")
    pb = as_vector(b, 2, name="b")
    qa = as_vector(a_moved, 2, name="a_moved")
    qb = as_vector(b_moved, 2, name="b_moved")
    u, v = pb - pa, qb - qa
    lu, lv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
    if lu <= atol:
        raise ValidationError(
            f"Expected distinct points a and b, got a = {_fmt(pa)} and b = {_fmt(pb)} "
            f"(|b - a| = {lu:.3g} <= atol = {atol:.3g}): two coincident points do not "
            "determine a displacement"
        )
    if abs(lv - lu) > rtol * max(lu, lv):
        raise ValidationError(
            "Expected a rigid displacement with |b_moved - a_moved| == |b - a|, got "
            f"|b - a| = {lu:.12g} and |b_moved - a_moved| = {lv:.12g} "
            f"(relative difference {abs(lv - lu) / max(lu, lv):.3g} > rtol = {rtol:.3g})"
        )
    theta = math.atan2(float(u[0] * v[1] - u[1] * v[0]), float(u @ v))
    if theta <= -math.pi:
        theta = math.pi
    d = 0.5 * (qa + qb) - _rot2(theta) @ (0.5 * (pa + pb))
    return theta, d


def rotation_center_of_displacement(
    theta: float, translation: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> OrientedPoint:
    """Return the rotation centre of the displacement ``x -> R(theta) x + d``.

    With ``theta`` wrapped to ``(-pi, pi]`` and ``s, c = sin(theta/2),
    cos(theta/2)``, the fixed point solves ``(I - R) p = d`` where
    ``I - R = 2 s [[s, c], [-c, s]]``; hence the homogeneous centre

    ``(s dx - c dy,  c dx + s dy,  2 s)``,

    labelled with the sign of ``theta``. It is smooth in ``theta`` and tends to
    ``(-dy, dx, 0)`` as ``theta -> 0``: a translation rotates about the ideal
    point perpendicular to ``d``, the same convention as
    :func:`instantaneous_center` for the twist ``(dx, dy, theta)``.

    Parameters
    ----------
    theta : float
        Rotation angle (radians); any real value, wrapped to ``(-pi, pi]``.
    translation : array_like of shape (2,)
        ``d``.
    atol : float
        The displacement is the identity, which has no unique centre, when
        ``|theta| <= atol`` and ``|d| <= atol`` (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    OrientedPoint

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If ``theta`` is not finite or the displacement is the identity.

    References
    ----------
    Mason 2001, section 2.2, theorem 2.4 and figure 2.6.

    Examples
    --------
    >>> import numpy as np
    >>> c = rotation_center_of_displacement(np.pi, [2.0, 0.0])  # half turn about (1, 0)
    >>> c.sign, np.round(c.euclidean, 12)
    (1, array([1., 0.]))
    >>> rotation_center_of_displacement(0.0, [1.0, 0.0])
    OrientedPoint.at_infinity((0.0, 1.0))
    """
    th = _wrap_angle(_as_angle(theta, "theta"))
    d = as_vector(translation, 2, name="translation")
    if abs(th) <= atol and float(np.linalg.norm(d)) <= atol:
        raise ValidationError(
            f"Expected a displacement other than the identity, got theta = {th:.3g} and "
            f"d = {_fmt(d)} (both within atol = {atol:.3g}): every point is fixed, "
            "so there is no unique rotation centre"
        )
    return OrientedPoint(_center_homogeneous(th, d))


def rotation_center(
    a: ArrayLike,
    b: ArrayLike,
    a_moved: ArrayLike,
    b_moved: ArrayLike,
    *,
    rtol: float = UNIT_ATOL,
    atol: float = GEOMETRY_ATOL,
) -> OrientedPoint:
    """Return the rotation centre of the displacement moving ``a, b`` to ``a_moved, b_moved``.

    Every planar displacement is a rotation about a point of the projective
    plane (theorem 2.4); labelled with the sign of the rotation angle it is a
    point of the oriented plane. Geometrically the centre is the intersection
    of the perpendicular bisectors of ``a a_moved`` and ``b b_moved``
    (figure 2.6a); numerically it is computed from the displacement
    ``(theta, d)`` of :func:`displacement_from_points` by the smooth formula
    of :func:`rotation_center_of_displacement`, which needs no special case
    when the bisectors coincide and gives the ideal point ``(-dy, dx, 0)`` for
    a translation.

    Parameters
    ----------
    a, b : array_like of shape (2,)
        Two distinct points before the displacement.
    a_moved, b_moved : array_like of shape (2,)
        The same points after it.
    rtol : float
        Accepted relative difference of the distances ``|b - a|`` and
        ``|b_moved - a_moved|`` (default :data:`mechmanip.tolerances.UNIT_ATOL`).
    atol : float
        Distance below which ``a`` and ``b`` count as coincident, and below
        which both points count as unmoved (the identity, which has no unique
        centre). Default :data:`mechmanip.tolerances.GEOMETRY_ATOL`.

    Returns
    -------
    OrientedPoint
        Sign ``+1`` for a counter-clockwise rotation (``0 < theta <= pi``),
        ``-1`` for clockwise, ideal for a translation.

    Raises
    ------
    ShapeError, NonFiniteError
        If a point is not a finite 2-vector.
    ValidationError
        If ``a`` and ``b`` coincide, the pairs are not rigidly related, or
        the displacement is the identity.

    References
    ----------
    Mason 2001, section 2.2, theorems 2.3-2.4 and figure 2.6.

    Examples
    --------
    >>> import numpy as np
    >>> c = rotation_center([1, 0], [2, 0], [1, 0], [1, -1])  # clockwise about (1, 0)
    >>> c.sign, np.round(c.euclidean, 12)
    (-1, array([1., 0.]))
    >>> rotation_center([0, 0], [1, 0], [0, 3], [1, 3])  # translation by (0, 3)
    OrientedPoint.at_infinity((-1.0, 0.0))
    """
    theta, d = displacement_from_points(a, b, a_moved, b_moved, rtol=rtol, atol=atol)
    moved = max(
        float(np.linalg.norm(np.subtract(a_moved, a))),
        float(np.linalg.norm(np.subtract(b_moved, b))),
    )
    if moved <= atol:
        raise ValidationError(
            f"Expected a displacement other than the identity, got points that move by at "
            f"most {moved:.3g} <= atol = {atol:.3g}: every point is fixed, so there is "
            "no unique rotation centre"
        )
    return OrientedPoint(_center_homogeneous(theta, d))


# ---------------------------------------------------------------------------
# Centrodes (section 2.2, figures 2.7-2.8)
# ---------------------------------------------------------------------------


def _frozen_bool(array: BoolArray) -> BoolArray:
    out = np.array(array, dtype=np.bool_, copy=True)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, slots=True, eq=False)
class Centrodes:
    """The sampled fixed and moving centrodes of a one-parameter planar motion.

    The fixed centrode is the locus of the instantaneous centre in the fixed
    plane; the moving centrode is the same locus in the moving plane. As the
    motion proceeds the moving centrode rolls without slipping on the fixed
    one, touching it at the instantaneous centre (Mason 2001, section 2.2).
    Returned by :func:`centrodes` and :func:`centrodes_from_derivatives`.

    Attributes
    ----------
    poses : numpy.ndarray of shape (N, 3)
        The poses ``(x, y, theta)`` of the moving frame.
    rates : numpy.ndarray of shape (N, 3)
        Their derivatives ``(x', y', theta')`` with respect to the parameter.
    fixed : numpy.ndarray of shape (N, 2)
        Centre in fixed coordinates, ``(x, y) + (-y', x') / theta'``; NaN rows
        where the centre is at infinity.
    moving : numpy.ndarray of shape (N, 2)
        Centre in moving coordinates, ``R(theta)^T (fixed - (x, y))``; NaN rows
        where the centre is at infinity.
    finite : numpy.ndarray of bool, shape (N,)
        False where the centre is at infinity (or the sample is stationary).

    Examples
    --------
    >>> import numpy as np
    >>> poses = [[0, 0, 0], [0, 0, 0.1], [0, 0, 0.2]]  # rotation about the origin
    >>> result = centrodes(poses)
    >>> np.round(result.fixed, 12) + 0.0
    array([[0., 0.],
           [0., 0.],
           [0., 0.]])
    >>> bool(result.finite.all())
    True
    """

    poses: FloatArray
    rates: FloatArray
    fixed: FloatArray
    moving: FloatArray
    finite: BoolArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "poses", frozen_copy(self.poses))
        object.__setattr__(self, "rates", frozen_copy(self.rates))
        object.__setattr__(self, "fixed", frozen_copy(self.fixed))
        object.__setattr__(self, "moving", frozen_copy(self.moving))
        object.__setattr__(self, "finite", _frozen_bool(self.finite))

    @property
    def twists(self) -> FloatArray:
        """The planar twists ``(vx, vy, omega)`` (fixed frame, origin point), shape (N, 3).

        ``v = (x', y') - omega x (x, y)``, i.e. the velocity of the body point
        momentarily at the fixed origin.

        Examples
        --------
        >>> r = centrodes_from_derivatives([[1, 0, 0]], [[0, 1, 1]])
        >>> r.twists
        array([[0., 0., 1.]])
        """
        p, r = self.poses, self.rates
        w = r[:, 2]
        return np.column_stack([r[:, 0] + w * p[:, 1], r[:, 1] - w * p[:, 0], w])

    def center(self, index: int) -> OrientedPoint:
        """Return the instantaneous centre at sample ``index`` as an oriented point.

        Unlike :attr:`fixed` this also represents ideal centres and the sense
        of rotation (the sign of ``theta'``).

        Raises
        ------
        ValidationError
            If the sample is stationary (zero rates).

        Examples
        --------
        >>> r = centrodes_from_derivatives([[1, 0, 0]], [[0, 1, 1]])
        >>> r.center(0)
        OrientedPoint.finite(0.0, 0.0, sign=1)
        """
        return instantaneous_center(self.twists[operator.index(index)])


def _centrodes(poses: FloatArray, rates: FloatArray, atol: float) -> Centrodes:
    w = rates[:, 2]
    rel = _perp(rates[:, :2])  # centre minus frame origin, times theta'
    norm = np.linalg.norm(rates, axis=1)
    finite = np.abs(w) > atol * norm
    with np.errstate(divide="ignore", invalid="ignore"):
        offset = np.where(finite[:, None], rel / np.where(finite, w, 1.0)[:, None], np.nan)
    fixed = poses[:, :2] + offset
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    moving = np.column_stack(
        [c * offset[:, 0] + s * offset[:, 1], -s * offset[:, 0] + c * offset[:, 1]]
    )
    return Centrodes(poses=poses, rates=rates, fixed=fixed, moving=moving, finite=finite)


def centrodes_from_derivatives(
    poses: ArrayLike, rates: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> Centrodes:
    """Return the fixed and moving centrodes from poses and their exact rates.

    At a pose ``(x, y, theta)`` moving with rates ``(x', y', theta')`` the
    instantaneous centre is ``c = (x, y) + (-y', x') / theta'`` in the fixed
    frame (the fixed centrode) and ``R(theta)^T (c - (x, y))`` in the moving
    frame (the moving centrode).

    Parameters
    ----------
    poses : array_like of shape (N, 3)
        Rows ``(x, y, theta)`` of the moving frame in the fixed frame.
    rates : array_like of shape (N, 3)
        Rows ``(x', y', theta')``, derivatives with respect to any parameter.
    atol : float
        A sample's centre is at infinity (NaN row, ``finite`` False) when
        ``|theta'| <= atol * |(x', y', theta')|``, the :meth:`OrientedPoint.is_at_infinity`
        test for the centre relative to the frame origin; stationary samples
        (all rates zero) are also marked not finite. Default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`.

    Returns
    -------
    Centrodes

    Raises
    ------
    ShapeError, NonFiniteError

    References
    ----------
    Mason 2001, section 2.2 (centrodes), figures 2.7-2.8.

    Examples
    --------
    >>> import numpy as np
    >>> r = centrodes_from_derivatives([[0, 0, 0], [0, 0, 0]], [[1, 0, 1], [1, 0, 0]])
    >>> r.fixed
    array([[ 0.,  1.],
           [nan, nan]])
    >>> r.finite
    array([ True, False])
    """
    p = as_finite_array(poses, name="poses", shape=(None, 3))
    r = as_finite_array(rates, name="rates", shape=(None, 3))
    if r.shape != p.shape:
        raise ShapeError(
            f"Expected rates with the shape of poses {p.shape}, got an array of shape {r.shape}"
        )
    return _centrodes(p, r, atol)


def centrodes(
    poses: ArrayLike, s: ArrayLike | None = None, *, atol: float = GEOMETRY_ATOL
) -> Centrodes:
    """Return the sampled fixed and moving centrodes of a one-parameter planar motion.

    The rates ``(x', y', theta')`` are estimated with second-order finite
    differences in ``s`` (:func:`numpy.gradient` with ``edge_order=2``, also at
    the ends) after unwrapping ``theta``, then passed to
    :func:`centrodes_from_derivatives`. The error is ``O(h^2)`` in the sample
    spacing ``h``.

    Parameters
    ----------
    poses : array_like of shape (N, 3)
        Rows ``(x, y, theta)`` of the moving frame in the fixed frame, sampled
        along the motion, ``N >= 3``. Jumps of ``theta`` by ``2 pi`` (wrapping)
        are removed with :func:`numpy.unwrap`.
    s : array_like of shape (N,), optional
        Strictly increasing parameter values; default ``0, 1, ..., N - 1``.
        The centrodes do not depend on the parameterisation.
    atol : float
        Tolerance for centres at infinity, see
        :func:`centrodes_from_derivatives` (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    Centrodes

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If fewer than 3 samples are given or ``s`` is not strictly increasing.

    References
    ----------
    Mason 2001, section 2.2 (centrodes), figures 2.7-2.8.

    Examples
    --------
    The elliptic trammel of figure 2.8: the fixed centrode is the circle of
    radius ``L`` about the axes' intersection.

    >>> import numpy as np
    >>> angles = np.linspace(0.2, 1.2, 201)
    >>> result = centrodes(elliptic_trammel_poses(2.0, angles), angles)
    >>> bool(np.allclose(np.linalg.norm(result.fixed, axis=1), 2.0, atol=1e-4))
    True
    """
    p = as_finite_array(poses, name="poses", shape=(None, 3))
    n = p.shape[0]
    if n < 3:
        raise ValidationError(
            f"Expected at least 3 poses for second-order finite differences, got {n}"
        )
    if s is None:
        t = np.arange(n, dtype=np.float64)
    else:
        t = as_finite_array(s, name="s", shape=(n,))
        if not np.all(np.diff(t) > 0):
            raise ValidationError("Expected s to be strictly increasing, got a non-increasing step")
    q = p.copy()
    q[:, 2] = np.unwrap(q[:, 2])
    rates = np.asarray(np.gradient(q, t, axis=0, edge_order=2), dtype=np.float64)
    return _centrodes(p, rates, atol)


# ---------------------------------------------------------------------------
# Mechanisms: the four-bar linkage and the elliptic trammel (figures 2.7-2.8)
# ---------------------------------------------------------------------------


def _check_branch(branch: int) -> float:
    if isinstance(branch, bool) or branch not in (1, -1):
        raise ValidationError(f"Expected branch to be +1 or -1, got {branch!r}")
    return float(branch)


def four_bar_joints(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angles: ArrayLike,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> tuple[FloatArray, FloatArray]:
    """Return the moving joints ``A`` (crank-coupler) and ``B`` (coupler-rocker) of a four-bar.

    The crank ``O_a A`` turns about the ground pivot ``O_a`` at the absolute
    angle ``phi`` from the fixed x-axis, so ``A = O_a + crank (cos phi, sin phi)``;
    ``B`` is an intersection of the circle of radius ``coupler`` about ``A``
    with the circle of radius ``rocker`` about ``O_b``. The assembly branch
    chooses which: ``branch=+1`` puts ``B`` to the left of the directed line
    from ``A`` to ``O_b``, ``branch=-1`` to the right.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        The ground pivots ``O_a`` (crank) and ``O_b`` (rocker).
    crank, coupler, rocker : float
        Link lengths ``|O_a A|``, ``|A B|``, ``|O_b B|``, positive.
    crank_angles : array_like of shape (N,)
        Crank angles ``phi`` (radians).
    branch : {1, -1}
        Assembly branch.
    atol : float
        Length tolerance of the closure test ``|coupler - rocker| <= |A O_b| <=
        coupler + rocker`` (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`);
        within it the configuration is taken as the toggle position.

    Returns
    -------
    A, B : numpy.ndarray of shape (N, 2)

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If a length is not positive, ``branch`` is not ``+1`` or ``-1``, or
        the linkage cannot be assembled at some crank angle (the message names
        the first such angle).

    References
    ----------
    Mason 2001, section 2.2, figure 2.7; section 2.6.

    Examples
    --------
    >>> import numpy as np
    >>> A, B = four_bar_joints([0, 0], [2, 0], 1.0, 2.0, 1.0, [np.pi / 2])
    >>> np.round(A, 12) + 0.0, np.round(B, 12) + 0.0
    (array([[0., 1.]]), array([[2., 1.]]))
    """
    oa = as_vector(ground_a, 2, name="ground_a")
    ob = as_vector(ground_b, 2, name="ground_b")
    r1 = as_positive(crank, name="crank")
    r2 = as_positive(coupler, name="coupler")
    r3 = as_positive(rocker, name="rocker")
    phi = as_finite_array(crank_angles, name="crank_angles", shape=(None,))
    sign = _check_branch(branch)
    a = oa + r1 * np.column_stack([np.cos(phi), np.sin(phi)])
    d = ob - a
    dist = np.linalg.norm(d, axis=1)
    slack = np.minimum(r2 + r3 - dist, dist - abs(r2 - r3))
    bad = np.flatnonzero((slack < -atol) | (dist <= atol))
    if bad.size:
        i = int(bad[0])
        raise ValidationError(
            f"Expected a four-bar linkage that closes at every crank angle, but at crank angle "
            f"{phi[i]:.6g} (index {i}) the distance from A to ground_b is {dist[i]:.6g}, "
            f"outside [|coupler - rocker|, coupler + rocker] = [{abs(r2 - r3):.6g}, "
            f"{r2 + r3:.6g}]: the linkage cannot be assembled there"
        )
    e = d / dist[:, None]
    along = (r2**2 - r3**2 + dist**2) / (2.0 * dist)
    height = np.sqrt(np.maximum(r2**2 - along**2, 0.0))
    b = a + along[:, None] * e + sign * height[:, None] * _perp(e)
    return a, b


def four_bar_poses(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angles: ArrayLike,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> FloatArray:
    """Return the poses of the coupler of a planar four-bar linkage.

    The coupler frame has its origin at the crank-coupler joint ``A`` and its
    x-axis toward the coupler-rocker joint ``B`` (see :func:`four_bar_joints`
    for the geometry, the assembly branch and the closure test). The angle
    column is unwrapped, so it is continuous along the samples.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        Ground pivots of the crank and of the rocker.
    crank, coupler, rocker : float
        Link lengths, positive.
    crank_angles : array_like of shape (N,)
        Absolute crank angles (radians).
    branch : {1, -1}
        Assembly branch.
    atol : float
        Closure tolerance (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    numpy.ndarray of shape (N, 3)
        Rows ``(x, y, theta)`` of the coupler frame.

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the linkage cannot be assembled at some crank angle.

    References
    ----------
    Mason 2001, section 2.2, figures 2.7-2.8.

    Examples
    --------
    >>> import numpy as np
    >>> poses = four_bar_poses([0, 0], [2, 0], 1.0, 2.0, 1.0, [np.pi / 2])
    >>> np.round(poses, 12) + 0.0
    array([[0., 1., 0.]])
    >>> four_bar_poses([0, 0], [5, 0], 1.0, 1.0, 1.0, [0.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected a four-bar linkage ... at crank angle 0 (index 0) ...
    """
    a, b = four_bar_joints(
        ground_a, ground_b, crank, coupler, rocker, crank_angles, branch=branch, atol=atol
    )
    theta = np.unwrap(np.arctan2(b[:, 1] - a[:, 1], b[:, 0] - a[:, 0]))
    return np.column_stack([a, theta])


def four_bar_instantaneous_center(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angle: float,
    *,
    branch: int = 1,
    atol: float = GEOMETRY_ATOL,
) -> OrientedPoint:
    """Return the instantaneous centre of a four-bar's coupler by Kennedy's theorem.

    The velocity of ``A`` is perpendicular to the crank and that of ``B`` to
    the rocker, so the coupler's centre lies on both the crank line
    ``O_a A`` and the rocker line ``O_b B`` (the theorem of three centres;
    Mason's construction of figure 2.7). The lines are intersected in
    homogeneous coordinates, so parallel lines give the ideal point along
    them (the coupler translates). The label is the sense of the coupler's
    rotation when the crank turns counter-clockwise (``phi`` increasing): the
    representative is chosen so that the twist about it moves ``A`` the way
    the crank does.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        Ground pivots of the crank and of the rocker.
    crank, coupler, rocker : float
        Link lengths, positive.
    crank_angle : float
        The crank angle ``phi`` (radians).
    branch : {1, -1}
        Assembly branch (see :func:`four_bar_joints`).
    atol : float
        Length tolerance for closure and for the dead-point test: the centre
        is undefined when ``A`` lies within ``atol`` of the rocker line
        (coupler and rocker aligned, where the crank cannot drive the
        linkage). Default :data:`mechmanip.tolerances.GEOMETRY_ATOL`.

    Returns
    -------
    OrientedPoint

    Raises
    ------
    ValidationError
        If the linkage cannot be assembled, or the crank is at a dead point.

    References
    ----------
    Mason 2001, section 2.2, figure 2.7.

    Examples
    --------
    A parallelogram linkage translates, so its centre is at infinity:

    >>> import numpy as np
    >>> four_bar_instantaneous_center([0, 0], [2, 0], 1.0, 2.0, 1.0, np.pi / 2).is_at_infinity()
    True
    >>> c = four_bar_instantaneous_center([0, 0], [3, 0], 1.0, 2.0, 2.0, np.pi / 2)
    >>> c.sign, np.round(c.euclidean, 6)
    (-1, array([0.      , 4.480702]))
    """
    phi = _as_angle(crank_angle, "crank_angle")
    a_all, b_all = four_bar_joints(
        ground_a, ground_b, crank, coupler, rocker, [phi], branch=branch, atol=atol
    )
    oa = as_vector(ground_a, 2, name="ground_a")
    ob = as_vector(ground_b, 2, name="ground_b")
    a, b = a_all[0], b_all[0]
    crank_line = np.cross(np.append(oa, 1.0), np.append(a, 1.0))
    rocker_line = np.cross(np.append(ob, 1.0), np.append(b, 1.0))
    rocker_line = rocker_line / np.linalg.norm(rocker_line[:2])
    if abs(float(rocker_line @ np.append(a, 1.0))) <= atol:
        raise ValidationError(
            f"Expected a configuration the crank can drive, got a dead point at crank angle "
            f"{phi:.6g}: coupler and rocker are aligned, so the coupler's instantaneous "
            "centre is A itself and the crank cannot move"
        )
    crank_line = crank_line / np.linalg.norm(crank_line[:2])
    h = np.cross(crank_line, rocker_line)
    # Orient the ray: the twist (h1, -h0, h2) about h must move A like the crank does.
    v_a = np.array([h[1] - h[2] * a[1], -h[0] + h[2] * a[0]])
    if float(v_a @ _perp(a - oa)) < 0.0:
        h = -h
    return OrientedPoint(h)


def elliptic_trammel_poses(length: float, angles: ArrayLike) -> FloatArray:
    """Return the coupler poses of the elliptic trammel (double slider) of figure 2.8.

    A coupler of length ``L`` has end ``A`` sliding on the fixed x-axis and
    end ``B`` on the fixed y-axis. With the coupler angle ``theta`` from the
    x-axis, ``B - A = L (cos theta, sin theta)``, so ``A = (-L cos theta, 0)``
    and ``B = (0, L sin theta)``. The coupler frame has its origin at ``A``
    and its x-axis toward ``B``. The book notes this mechanism's centrodes
    are circles (the fixed one of radius ``L`` about the origin, the moving one
    of radius ``L/2`` about the coupler's midpoint), points of the coupler
    sweep ellipses and the coupler envelopes an astroid.

    Parameters
    ----------
    length : float
        Coupler length ``L > 0``.
    angles : array_like of shape (N,)
        Coupler angles ``theta`` (radians).

    Returns
    -------
    numpy.ndarray of shape (N, 3)
        Rows ``(-L cos theta, 0, theta)``.

    Raises
    ------
    ShapeError, NonFiniteError
        If ``length`` is not positive or the angles are not a finite 1-D array.

    References
    ----------
    Mason 2001, section 2.2, figures 2.7-2.8.

    Examples
    --------
    >>> import numpy as np
    >>> elliptic_trammel_poses(2.0, [0.0, np.pi / 2]).round(12) + 0.0
    array([[-2.        ,  0.        ,  0.        ],
           [ 0.        ,  0.        ,  1.57079633]])
    """
    ell = as_positive(length, name="length")
    theta = as_finite_array(angles, name="angles", shape=(None,))
    return np.column_stack([-ell * np.cos(theta), np.zeros_like(theta), theta])


# ---------------------------------------------------------------------------
# Mobility: Grübler's formula (section 2.6)
# ---------------------------------------------------------------------------


def _as_count(value: int, name: str, minimum: int) -> int:
    if isinstance(value, bool):
        raise ValidationError(f"Expected {name} to be an integer, got {value!r}")
    try:
        n = operator.index(value)
    except TypeError:
        raise ValidationError(f"Expected {name} to be an integer, got {value!r}") from None
    if n < minimum:
        raise ValidationError(f"Expected {name} >= {minimum}, got {n}")
    return int(n)


def _joint_freedoms(joint_freedoms: Iterable[int], m: int) -> list[int]:
    if isinstance(joint_freedoms, (str, bytes)):
        raise ValidationError(
            f"Expected joint_freedoms as a sequence of integers, got {joint_freedoms!r}"
        )
    try:
        values = list(joint_freedoms)
    except TypeError:
        raise ValidationError(
            f"Expected joint_freedoms as a sequence of integers, got {joint_freedoms!r}"
        ) from None
    out = []
    for i, f in enumerate(values):
        k = _as_count(f, f"joint_freedoms[{i}]", 0)
        if k > m:
            raise ValidationError(
                f"Expected joint_freedoms[{i}] between 0 and {m} (the freedoms of a free "
                f"body), got {k}"
            )
        out.append(k)
    return out


def grubler(n_links: int, joint_freedoms: Iterable[int], *, spatial: bool = False) -> int:
    """Return the mobility of a linkage by Grübler's formula.

    ``M = m (N - g - 1) + sum_i f_i`` where ``N`` counts the links including
    the fixed (ground) link, ``g`` is the number of joints, ``f_i`` the
    freedoms of joint ``i``, and ``m = 3`` for planar, ``6`` for spatial
    linkages (eq. 2.21-2.25). The formula assumes independent joint
    constraints; it can undercount (e.g. the spatial formula applied to a
    planar mechanism) and a negative value means an overconstrained
    structure.

    Parameters
    ----------
    n_links : int
        Number of links ``N >= 1``, counting the ground.
    joint_freedoms : iterable of int
        Freedoms of each joint (revolute and prismatic 1, cylindrical 2,
        spherical 3, ...), each between 0 and ``m``.
    spatial : bool
        Use the spatial formula (``m = 6``) instead of the planar (``m = 3``).

    Returns
    -------
    int

    Raises
    ------
    ValidationError
        If a count is not an integer or out of range.

    References
    ----------
    Mason 2001, section 2.6, eq. 2.21-2.25; section 4.3 (figure 4.7).

    Examples
    --------
    >>> grubler(4, [1, 1, 1, 1])  # four-bar
    1
    >>> grubler(5, [1] * 5)  # five-bar
    2
    >>> grubler(3, [1, 1, 1])  # triangle: a structure
    0
    >>> grubler(11, [1] * 9 + [3] * 3, spatial=True)  # three-finger hand, figure 4.7
    6
    """
    m = 6 if spatial else 3
    n = _as_count(n_links, "n_links", 1)
    freedoms = _joint_freedoms(joint_freedoms, m)
    return m * (n - len(freedoms) - 1) + sum(freedoms)


def grubler_loops(joint_freedoms: Iterable[int], n_loops: int, *, spatial: bool = False) -> int:
    """Return the mobility of a linkage with ``l`` independent loops: ``M = sum f_i - m l``.

    The loop form of Grübler's formula (section 2.6): each independent loop
    adds ``m`` constraints (``m = 3`` planar, ``6`` spatial); it equals
    :func:`grubler` when ``l = g - N + 1``.

    Parameters
    ----------
    joint_freedoms : iterable of int
        Freedoms of each joint, each between 0 and ``m``.
    n_loops : int
        Number of independent loops ``l >= 0``.
    spatial : bool
        Use ``m = 6`` instead of ``m = 3``.

    Returns
    -------
    int

    Raises
    ------
    ValidationError
        If a count is not an integer or out of range.

    References
    ----------
    Mason 2001, section 2.6; section 4.3.

    Examples
    --------
    >>> grubler_loops([1, 1, 1, 1], 1)  # four-bar
    1
    >>> grubler_loops([1] * 9 + [3] * 3, 2, spatial=True)  # figure 4.7
    6
    """
    m = 6 if spatial else 3
    freedoms = _joint_freedoms(joint_freedoms, m)
    loops = _as_count(n_loops, "n_loops", 0)
    return sum(freedoms) - m * loops
