"""Planar twists and wrenches, and their points of the oriented plane (Mason 2001, 5.1-5.8).

* A planar twist is ``(vx, vy, omega)``: the velocity of the body point at the
  origin, then the angular velocity (counter-clockwise positive).
* A planar wrench is ``(fx, fy, n)``: the force, then the moment about the
  origin. The power of a wrench on a twist is their dot product.
* The instantaneous centre of a twist ``(vx, vy, omega)`` is the oriented point
  ``(-vy, vx, omega)``, i.e. ``(-vy/omega, vx/omega)`` labelled with the sign
  of ``omega`` (section 5.6); the force dual of a wrench ``(fx, fy, n)`` is
  ``(-fy, fx, n)`` (eq. 5.42). Both maps are the same rotation of
  coordinates, and their inverses are ``(x, y, w) -> (y, -x, w)``.

One function per direction and kind: :func:`instantaneous_center` and
:func:`force_dual` (one twist or wrench to an :class:`OrientedPoint`),
:func:`twist_from_center` and :func:`wrench_from_dual` (one point back, with a
chosen scale), and the row-wise :func:`duals_of_wrenches`,
:func:`twists_from_centers` and :func:`wrenches_from_duals` for arrays of
homogeneous triples.

Examples
--------
>>> from mechmanip.planar_twists import PlanarTwist, instantaneous_center
>>> instantaneous_center(PlanarTwist.rotation_about([1.0, 2.0], -1.0))
OrientedPoint.finite(1.0, 2.0, sign=-1)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._values import array_protocol
from mechmanip.errors import ValidationError
from mechmanip.geometry import cross2
from mechmanip.oriented_plane import OrientedPoint, as_oriented_point
from mechmanip.screws import Twist, Wrench
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector

__all__ = [
    "PlanarTwist",
    "PlanarWrench",
    "duals_of_wrenches",
    "force_dual",
    "instantaneous_center",
    "twist_from_center",
    "twists_from_centers",
    "wrench_from_dual",
    "wrenches_from_duals",
]


# ---------------------------------------------------------------------------
# Values (sections 2.2, 5.1, 5.6)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class PlanarTwist:
    """A planar differential twist ``(vx, vy, omega)``: velocity of the point at the origin
    and angular velocity (section 2.2, 5.6).

    Examples
    --------
    >>> t = PlanarTwist(0.0, -1.0, 1.0)     # rotation about (1, 0)
    >>> t.velocity_at([1, 0])
    array([0., 0.])
    >>> t.to_spatial().vector
    array([ 0.,  0.,  1.,  0., -1.,  0.])
    """

    vx: float
    vy: float
    omega: float

    def __post_init__(self) -> None:
        v = as_vector([self.vx, self.vy, self.omega], 3, name="planar twist")
        object.__setattr__(self, "vx", float(v[0]))
        object.__setattr__(self, "vy", float(v[1]))
        object.__setattr__(self, "omega", float(v[2]))

    @classmethod
    def from_vector(cls, coordinates: ArrayLike) -> PlanarTwist:
        """Build from ``(vx, vy, omega)``."""
        v = as_vector(coordinates, 3, name="planar twist")
        return cls(float(v[0]), float(v[1]), float(v[2]))

    @classmethod
    def rotation_about(cls, center: ArrayLike, omega: float) -> PlanarTwist:
        """The twist of rotation at rate ``omega`` about the point ``center``.

        Examples
        --------
        >>> PlanarTwist.rotation_about([1, 0], 1.0).vector
        array([ 0., -1.,  1.])
        """
        c = as_vector(center, 2, name="center")
        w = float(omega)
        return cls(w * c[1], -w * c[0], w)

    @property
    def vector(self) -> FloatArray:
        """``(vx, vy, omega)`` as a new array."""
        return np.array([self.vx, self.vy, self.omega])

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return array_protocol(self.vector, dtype, copy)

    def velocity_at(self, point: ArrayLike) -> FloatArray:
        """Velocity ``v0 + omega z x p`` of the body point at ``p``."""
        p = as_vector(point, 2, name="point")
        return np.array([self.vx - self.omega * p[1], self.vy + self.omega * p[0]])

    def power(self, wrench: PlanarWrench | ArrayLike) -> float:
        """Power ``vx fx + vy fy + omega n``."""
        w = as_vector(np.asarray(wrench), 3, name="planar wrench")
        return float(self.vector @ w)

    def to_spatial(self) -> Twist:
        """The spatial twist ``(0, 0, omega, vx, vy, 0)`` (eq. 3.168)."""
        return Twist([0.0, 0.0, self.omega], [self.vx, self.vy, 0.0])


@dataclass(frozen=True, slots=True)
class PlanarWrench:
    """A planar wrench ``(fx, fy, n)``: force and moment about the origin (section 5.1).

    Examples
    --------
    >>> PlanarWrench.from_force_at([0, 1], [2, 0]).vector
    array([0., 1., 2.])
    """

    fx: float
    fy: float
    moment: float

    def __post_init__(self) -> None:
        v = as_vector([self.fx, self.fy, self.moment], 3, name="planar wrench")
        object.__setattr__(self, "fx", float(v[0]))
        object.__setattr__(self, "fy", float(v[1]))
        object.__setattr__(self, "moment", float(v[2]))

    @classmethod
    def from_vector(cls, coordinates: ArrayLike) -> PlanarWrench:
        """Build from ``(fx, fy, n)``."""
        v = as_vector(coordinates, 3, name="planar wrench")
        return cls(float(v[0]), float(v[1]), float(v[2]))

    @classmethod
    def from_force_at(cls, force: ArrayLike, point: ArrayLike) -> PlanarWrench:
        """A pure force at ``p``: ``(fx, fy, px fy - py fx)``."""
        f = as_vector(force, 2, name="force")
        p = as_vector(point, 2, name="point")
        return cls(float(f[0]), float(f[1]), float(cross2(p, f)))

    @property
    def vector(self) -> FloatArray:
        """``(fx, fy, n)`` as a new array."""
        return np.array([self.fx, self.fy, self.moment])

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return array_protocol(self.vector, dtype, copy)

    def moment_about(self, point: ArrayLike) -> float:
        """Moment about ``p``: ``n - (px fy - py fx)``."""
        p = as_vector(point, 2, name="point")
        return float(self.moment - (p[0] * self.fy - p[1] * self.fx))

    def to_spatial(self) -> Wrench:
        """The spatial wrench ``(fx, fy, 0, 0, 0, n)``."""
        return Wrench([self.fx, self.fy, 0.0], [0.0, 0.0, self.moment])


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
    return _scaled_inverse(
        as_oriented_point(center, name="center"), omega, what="centre", name="omega"
    )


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
    return _scaled_inverse(
        as_oriented_point(dual, name="dual"), moment, what="dual point", name="moment"
    )


# ---------------------------------------------------------------------------
# Row-wise conversions of homogeneous triples
# ---------------------------------------------------------------------------


def _rotate_rows(rows: ArrayLike, name: str, sign: float) -> FloatArray:
    """``(a, b, c) -> (-sign b, sign a, c)`` for one triple or rows of triples."""
    a = np.asarray(as_finite_array(rows, name=name))
    one = a.shape == (3,)
    r = a[None, :] if one else as_finite_array(a, name=name, shape=(None, 3))
    out = np.column_stack([-sign * r[:, 1], sign * r[:, 0], r[:, 2]]) + 0.0
    return np.asarray(out[0] if one else out, dtype=np.float64)


def duals_of_wrenches(wrenches: ArrayLike) -> FloatArray:
    """Return the force duals ``(-fy, fx, n)`` of wrench rows ``(fx, fy, n)``, as triples.

    The row-wise :func:`force_dual` (eq. 5.42), for arrays; zero rows are
    kept (they are no point, but a zero wrench is a valid generator).

    Parameters
    ----------
    wrenches : array_like of shape (k, 3) or (3,)

    Returns
    -------
    numpy.ndarray of the same shape

    References
    ----------
    Mason 2001, section 5.8, eq. 5.42.

    Examples
    --------
    >>> duals_of_wrenches([[0.0, 1.0, -1.0], [1.0, 0.0, 0.0]])
    array([[-1.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    return _rotate_rows(wrenches, "wrenches", 1.0)


def twists_from_centers(points: ArrayLike) -> FloatArray:
    """Return the twists ``(y, -x, w)`` whose instantaneous centres are the triples ``(x, y, w)``.

    The row-wise inverse of :func:`instantaneous_center` (section 5.6), for
    arrays of triples; :func:`twist_from_center` takes one point and chooses
    the scale.

    Parameters
    ----------
    points : array_like of shape (k, 3) or (3,)
        Homogeneous triples (or one triple).

    Returns
    -------
    numpy.ndarray of the same shape

    References
    ----------
    Mason 2001, section 5.6.

    Examples
    --------
    >>> twists_from_centers([2.0, 0.0, 1.0])  # unit rotation about (2, 0)
    array([ 0., -2.,  1.])
    """
    return _rotate_rows(points, "points", -1.0)


def wrenches_from_duals(points: ArrayLike) -> FloatArray:
    """Return the wrenches ``(y, -x, w)`` whose force duals are the triples ``(x, y, w)``.

    The row-wise inverse of :func:`force_dual` (eq. 5.42), for arrays;
    :func:`wrench_from_dual` takes one point and chooses the scale.

    Parameters
    ----------
    points : array_like of shape (k, 3) or (3,)

    Returns
    -------
    numpy.ndarray of the same shape

    References
    ----------
    Mason 2001, section 5.8, eq. 5.42.

    Examples
    --------
    >>> wrenches_from_duals([-1.0, 0.0, -1.0])  # the finger at (-1, -1) pushing +y
    array([ 0.,  1., -1.])
    """
    return _rotate_rows(points, "points", -1.0)
