"""Plücker lines, screws, twists and wrenches (Mason 2001, sections 3.2-3.3, 5.2).

Conventions
-----------
* A Plücker line is ``(q, q0)`` with direction ``q`` and moment ``q0 = p x q``
  for any point ``p`` on the line (eq. 3.111); ``(0, q0)`` is a line at
  infinity (figure 3.7).
* A screw of pitch ``h`` on the line ``(q, q0)`` has coordinates
  ``(q, q0 + h q)`` (eq. 3.130-3.131); infinite pitch gives ``(0, q)``.
* A spatial twist is ``(omega, v0)``: angular velocity, then the velocity of
  the body point at the origin (eq. 3.145). A spatial wrench is ``(f, n0)``:
  force, then moment about the origin (eq. 5.20-5.21).
* The reciprocal product ``(a, a0) * (b, b0) = a . b0 + a0 . b``
  (eq. 3.118, 3.152). Twist * wrench is power (eq. 5.22). Reciprocal = 0,
  repelling > 0, contrary < 0 (def. 3.3).
* Planar twists are ``(vx, vy, omega)``, planar wrenches ``(fx, fy, n)``;
  their power is the dot product.

Examples
--------
>>> import numpy as np
>>> from mechmanip.screws import line_through, reciprocal_product, line_distance
>>> l1 = line_through([1, 0, 0], [0, 1, 1])     # cube face diagonals (figure 3.9)
>>> l2 = line_through([0, 1, 1], [1, 0, -1])
>>> float(reciprocal_product(l1, l2))
-1.0
>>> round(float(line_distance(l1, l2) * np.sqrt(3)), 12)
1.0
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.rotation import axis_angle_from_rotation, transform_parts
from mechmanip.tolerances import GEOMETRY_ATOL, PLUCKER_RTOL, RANK_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "Line",
    "PlanarTwist",
    "PlanarWrench",
    "PoinsotReduction",
    "Reciprocity",
    "ScrewMotion",
    "Twist",
    "Wrench",
    "classify_reciprocity",
    "contact_screw",
    "line_angle",
    "line_distance",
    "line_moment",
    "line_through",
    "lines_intersect",
    "poinsot_reduction",
    "power_covector",
    "reciprocal_product",
    "reciprocal_twists",
    "screw_axis",
    "screw_from_displacement",
    "screw_from_line",
    "screw_pitch",
    "twist_is_feasible",
]


def _array_protocol(vector: FloatArray, dtype: Any = None, copy: bool | None = None) -> FloatArray:
    if dtype is None or np.dtype(dtype) == vector.dtype:
        return vector.copy() if copy else vector
    return vector.astype(dtype)


def _as_screw(value: ArrayLike | Line | Twist | Wrench, name: str) -> FloatArray:
    return as_vector(np.asarray(value), 6, name=name)


# ----------------------------------------------------------------------------
# Value types
# ----------------------------------------------------------------------------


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

    Examples
    --------
    >>> Line([0, 0, 1], [0, -1, 0]).point_nearest_origin() + 0.0
    array([1., 0., 0.])
    """

    direction: FloatArray
    moment: FloatArray

    def __init__(self, direction: ArrayLike, moment: ArrayLike) -> None:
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
        object.__setattr__(self, "direction", frozen_copy(q))
        object.__setattr__(self, "moment", frozen_copy(q0))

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
        return _array_protocol(self.vector, dtype, copy)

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
        return Line(self.direction / s, self.moment / s)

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

    def contains(self, point: ArrayLike, *, atol: float = 1e-9) -> bool:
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


@dataclass(frozen=True, slots=True, init=False, eq=False)
class Twist(ArrayValue):
    """A spatial differential twist ``(omega, v0)`` (eq. 3.145).

    Parameters
    ----------
    angular : array_like, shape (3,)
        Angular velocity ``omega``.
    linear : array_like, shape (3,)
        Velocity ``v0`` of the body point at the origin.

    Examples
    --------
    >>> t = Twist([0, 0, 1], [0, -1, 0])     # rotation about the line x = 1, y = 0
    >>> t.velocity_at([1, 0, 0])
    array([0., 0., 0.])
    >>> t.pitch
    0.0
    """

    angular: FloatArray
    linear: FloatArray

    def __init__(self, angular: ArrayLike, linear: ArrayLike) -> None:
        object.__setattr__(self, "angular", frozen_copy(as_vector(angular, 3, name="angular")))
        object.__setattr__(self, "linear", frozen_copy(as_vector(linear, 3, name="linear")))

    @classmethod
    def from_vector(cls, coordinates: ArrayLike) -> Twist:
        """Build from the 6-vector ``(omega, v0)``."""
        v = as_vector(coordinates, 6, name="twist")
        return cls(v[:3], v[3:])

    @property
    def vector(self) -> FloatArray:
        """The 6-vector ``(omega, v0)`` (a new array)."""
        return np.concatenate((self.angular, self.linear))

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return _array_protocol(self.vector, dtype, copy)

    def velocity_at(self, point: ArrayLike) -> FloatArray:
        """Velocity ``v0 + omega x p`` of the body point at ``p`` (eq. 3.147)."""
        p = as_vector(point, 3, name="point")
        return np.asarray(self.linear + np.cross(self.angular, p), dtype=np.float64)

    def power(self, wrench: Wrench | ArrayLike) -> float:
        """Power of ``wrench`` on this twist: the reciprocal product (eq. 5.22).

        Examples
        --------
        >>> Twist([0, 0, 0], [1, 0, 0]).power(Wrench([2, 0, 0], [0, 0, 0]))
        2.0
        """
        return reciprocal_product(self, wrench)

    @property
    def pitch(self) -> float:
        """Pitch ``omega . v0 / omega . omega`` (eq. 3.135); ``inf`` for a translation."""
        return screw_pitch(self)

    @property
    def axis(self) -> Line:
        """The screw axis (see :func:`screw_axis`)."""
        return screw_axis(self)

    def transformed(self, t: ArrayLike) -> Twist:
        """The same motion expressed after the rigid displacement ``T = (R, d)``.

        ``omega' = R omega`` and ``v0' = R v0 + d x (R omega)`` (the adjoint map),
        so that power with a likewise transformed wrench is unchanged.

        Examples
        --------
        >>> import numpy as np
        >>> from mechmanip.rotation import transform
        >>> Twist([0, 0, 1], [0, 0, 0]).transformed(transform(np.eye(3), [1, 0, 0])).linear
        array([ 0., -1.,  0.])
        """
        r, d = transform_parts(t)
        w = r @ self.angular
        return Twist(w, r @ self.linear + np.cross(d, w))


@dataclass(frozen=True, slots=True, init=False, eq=False)
class Wrench(ArrayValue):
    """A spatial wrench ``(f, n0)``: force, then moment about the origin (eq. 5.20-5.21).

    Examples
    --------
    >>> w = Wrench.from_force_at([0, 0, -1], [1, 0, 0])     # weight acting at x = 1
    >>> w.moment + 0.0
    array([0., 1., 0.])
    >>> w.moment_about([1, 0, 0])
    array([0., 0., 0.])
    """

    force: FloatArray
    moment: FloatArray

    def __init__(self, force: ArrayLike, moment: ArrayLike) -> None:
        object.__setattr__(self, "force", frozen_copy(as_vector(force, 3, name="force")))
        object.__setattr__(self, "moment", frozen_copy(as_vector(moment, 3, name="moment")))

    @classmethod
    def from_vector(cls, coordinates: ArrayLike) -> Wrench:
        """Build from the 6-vector ``(f, n0)``."""
        v = as_vector(coordinates, 6, name="wrench")
        return cls(v[:3], v[3:])

    @classmethod
    def from_force_at(cls, force: ArrayLike, point: ArrayLike) -> Wrench:
        """The wrench of a pure force ``f`` acting at ``p``: ``(f, p x f)`` (eq. 5.12)."""
        f = as_vector(force, 3, name="force")
        p = as_vector(point, 3, name="point")
        return cls(f, np.cross(p, f))

    @property
    def vector(self) -> FloatArray:
        """The 6-vector ``(f, n0)`` (a new array)."""
        return np.concatenate((self.force, self.moment))

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return _array_protocol(self.vector, dtype, copy)

    def moment_about(self, point: ArrayLike) -> FloatArray:
        """Moment about ``p``: ``n0 - p x f``."""
        p = as_vector(point, 3, name="point")
        return np.asarray(self.moment - np.cross(p, self.force), dtype=np.float64)

    @property
    def pitch(self) -> float:
        """Pitch ``f . n0 / f . f``; ``inf`` for a pure couple."""
        return screw_pitch(self)

    def transformed(self, t: ArrayLike) -> Wrench:
        """The same wrench after the rigid displacement ``T = (R, d)``:
        ``f' = R f``, ``n0' = R n0 + d x (R f)``.
        """
        r, d = transform_parts(t)
        f = r @ self.force
        return Wrench(f, r @ self.moment + np.cross(d, f))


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
        return _array_protocol(self.vector, dtype, copy)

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
        return cls(float(f[0]), float(f[1]), float(p[0] * f[1] - p[1] * f[0]))

    @property
    def vector(self) -> FloatArray:
        """``(fx, fy, n)`` as a new array."""
        return np.array([self.fx, self.fy, self.moment])

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        return _array_protocol(self.vector, dtype, copy)

    def moment_about(self, point: ArrayLike) -> float:
        """Moment about ``p``: ``n - (px fy - py fx)``."""
        p = as_vector(point, 2, name="point")
        return float(self.moment - (p[0] * self.fy - p[1] * self.fx))

    def to_spatial(self) -> Wrench:
        """The spatial wrench ``(fx, fy, 0, 0, 0, n)``."""
        return Wrench([self.fx, self.fy, 0.0], [0.0, 0.0, self.moment])


def power_covector(twist: ArrayLike | Twist | PlanarTwist) -> FloatArray:
    """The vector ``u`` with ``w . u`` = power of any wrench ``w`` on ``twist`` (eq. 5.22).

    Planar twists pair with planar wrenches by the plain dot product, so ``u``
    is the twist itself. A spatial twist ``(omega, v0)`` has power
    ``f . v0 + n0 . omega`` with the wrench ``(f, n0)``, so ``u = (v0, omega)``.
    The map is its own inverse: it also turns such a ``u`` back into a twist.

    Examples
    --------
    >>> power_covector([1, 2, 3, 4, 5, 6])
    array([4., 5., 6., 1., 2., 3.])
    >>> power_covector([1, 2, 3])
    array([1., 2., 3.])
    """
    from mechmanip.validation import as_vector_of_size

    v = as_vector_of_size(np.asarray(twist, dtype=np.float64), (3, 6), name="twist")
    if v.shape[0] == 3:
        return v
    return np.concatenate((v[3:], v[:3]))


# ----------------------------------------------------------------------------
# Lines
# ----------------------------------------------------------------------------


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
    return Line(q, np.cross(p, q))


def reciprocal_product(
    a: ArrayLike | Line | Twist | Wrench, b: ArrayLike | Line | Twist | Wrench
) -> float:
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
    x = _as_screw(a, "a")
    y = _as_screw(b, "b")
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

    For non-parallel lines ``d = |l1 * l2| / |q1 x q2|``. For parallel lines
    (``|q1 x q2| <= atol |q1| |q2|``), where eq. 3.120 fails, the distance is
    ``|q1 x (r2 - r1)| / |q1|`` with ``r1, r2`` the points nearest the origin.

    Examples
    --------
    >>> line_distance(line_through([0, 0, 0], [1, 0, 0]), line_through([0, 2, 0], [-1, 0, 0]))
    2.0
    """
    for name, line in (("l1", l1), ("l2", l2)):
        if line.is_at_infinity:
            raise ValidationError(f"Expected {name} to be a finite line, got a line at infinity")
    q1, q2 = l1.direction, l2.direction
    cross = float(np.linalg.norm(np.cross(q1, q2)))
    if cross > atol * float(np.linalg.norm(q1) * np.linalg.norm(q2)):
        return abs(reciprocal_product(l1, l2)) / cross
    r = l2.point_nearest_origin() - l1.point_nearest_origin()
    return float(np.linalg.norm(np.cross(q1, r)) / np.linalg.norm(q1))


def lines_intersect(l1: Line, l2: Line, *, atol: float = 1e-9) -> bool:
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


# ----------------------------------------------------------------------------
# Screws
# ----------------------------------------------------------------------------


def screw_pitch(screw: ArrayLike | Twist | Wrench, *, atol: float = GEOMETRY_ATOL) -> float:
    """Pitch ``s . s0 / s . s`` of screw coordinates (eq. 3.135); ``inf`` when ``s = 0``.

    The pitch is infinite when ``|s| <= atol |s0|`` (a relative test, so scaling
    the homogeneous coordinates never changes the answer).

    Examples
    --------
    >>> screw_pitch([0, 0, 1, 0, 0, 2])
    2.0
    >>> screw_pitch([0, 0, 0, 1, 0, 0])
    inf
    """
    v = _as_screw(screw, "screw")
    s, s0 = v[:3], v[3:]
    ss = float(s @ s)
    if ss == 0.0 or math.sqrt(ss) <= atol * float(np.linalg.norm(s0)):
        if not np.any(s0):
            raise ValidationError("Expected non-zero screw coordinates, got the zero 6-vector")
        return math.inf
    return float(s @ s0) / ss


def screw_axis(screw: ArrayLike | Twist | Wrench, *, atol: float = GEOMETRY_ATOL) -> Line:
    """Axis of a screw: the line along ``s`` through ``s x s0 / s . s`` (eq. 3.136).

    For infinite pitch (``s = 0``) the axis direction is ``s0`` through the
    origin (any parallel line serves, section 3.2).

    Examples
    --------
    >>> screw_axis([0, 0, 1, 0, -1, 3]).point_nearest_origin() + 0.0
    array([1., 0., 0.])
    """
    v = _as_screw(screw, "screw")
    h = screw_pitch(v, atol=atol)
    s, s0 = v[:3], v[3:]
    if math.isinf(h):
        return Line(s0, np.zeros(3))
    r = np.cross(s, s0) / float(s @ s)
    return Line(s, np.cross(r, s))


def screw_from_line(line: Line, pitch: float) -> FloatArray:
    """Screw coordinates ``(q, q0 + h q)`` of pitch ``h`` on ``line``; ``(0, q)`` for ``h = inf``
    (eq. 3.130-3.133).

    Examples
    --------
    >>> screw_from_line(line_through([0, 0, 0], [0, 0, 1]), 0.5)
    array([0. , 0. , 1. , 0. , 0. , 0.5])
    """
    h = float(pitch)
    if math.isnan(h):
        raise ValidationError("Expected a pitch that is a number or inf, got NaN")
    if math.isinf(h):
        return np.concatenate((np.zeros(3), line.direction))
    return np.concatenate((line.direction, line.moment + h * line.direction))


@dataclass(frozen=True, slots=True, eq=False)
class ScrewMotion(ArrayValue):
    """Chasles decomposition of a displacement (theorem 2.7): rotate by ``angle`` about
    ``axis`` and translate by ``translation`` along it.

    ``axis`` has a unit direction; ``pitch = translation / angle`` (``inf`` for
    a pure translation, where ``angle = 0`` and the axis passes through the
    origin along the translation).

    Examples
    --------
    >>> from mechmanip.rotation import transform
    >>> m = screw_from_displacement(transform(np.eye(3), [0, 0, 2]))
    >>> m.angle, m.translation, m.pitch
    (0.0, 2.0, inf)
    """

    axis: Line
    angle: float
    translation: float
    pitch: float

    def twist_coordinates(self) -> FloatArray:
        """Screw coordinates scaled by the magnitude (eq. 3.137-3.140):
        ``theta (q, q0 + h q)``, or ``(0, d q)`` for a translation."""
        if math.isinf(self.pitch):
            return np.concatenate((np.zeros(3), self.translation * self.axis.direction))
        return self.angle * screw_from_line(self.axis, self.pitch)


def screw_from_displacement(t: ArrayLike, *, atol: float = GEOMETRY_ATOL) -> ScrewMotion:
    """Screw axis, angle, translation and pitch of a rigid displacement ``x -> R x + d``
    (Chasles, theorem 2.7, section 3.2).

    With ``R = rot(n, theta)`` the translation along the axis is ``t = n . d``
    and the axis passes through ``c = (d_perp + cot(theta/2) n x d_perp) / 2``
    where ``d_perp = d - t n``, the solution of ``(I - R) c = d_perp``
    orthogonal to ``n``.

    Parameters
    ----------
    t : array_like, shape (4, 4)
        Homogeneous transform.
    atol : float
        Rotation angles at or below this are pure translations.

    Returns
    -------
    ScrewMotion
        For the identity: angle 0, translation 0, pitch 0, axis ``z``.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import rotation_from_axis_angle, transform
    >>> T = transform(rotation_from_axis_angle([0, 0, 1], np.pi), [2, 0, 3])
    >>> m = screw_from_displacement(T)
    >>> np.round(m.axis.point_nearest_origin(), 12) + 0.0, round(m.angle, 12), m.translation
    (array([1., 0., 0.]), 3.14159265359, 3.0)
    """
    r, d = transform_parts(t)
    n, theta = axis_angle_from_rotation(r, atol=atol)
    if theta <= atol:
        dist = float(np.linalg.norm(d))
        if dist == 0.0:
            return ScrewMotion(Line([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]), 0.0, 0.0, 0.0)
        return ScrewMotion(Line(d / dist, np.zeros(3)), 0.0, dist, math.inf)
    along = float(n @ d)
    perp = d - along * n
    c = 0.5 * (perp + np.cross(n, perp) / math.tan(0.5 * theta))
    return ScrewMotion(Line(n, np.cross(c, n)), theta, along, along / theta)


@dataclass(frozen=True, slots=True, eq=False)
class PoinsotReduction(ArrayValue):
    """A wrench reduced to a force along ``line`` plus a parallel couple (Poinsot, section 5.1).

    ``force`` is the force vector, ``couple`` the couple vector parallel to it
    (``pitch * force``); for a pure couple, ``force`` is zero, ``pitch`` is
    ``inf`` and ``line`` is the line at infinity normal to the couple.

    Examples
    --------
    >>> poinsot_reduction(Wrench([0, 0, 0], [0, 0, 3])).pitch
    inf
    """

    line: Line
    force: FloatArray
    couple: FloatArray
    pitch: float


def poinsot_reduction(
    wrench: Wrench | ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> PoinsotReduction:
    """Reduce a wrench ``(f, n0)`` to a force on a line and a couple parallel to it.

    The line passes through ``r = f x n0 / f . f`` along ``f``; the couple is
    ``h f`` with pitch ``h = f . n0 / f . f`` (eq. 3.135-3.136 applied to wrenches).

    Examples
    --------
    >>> red = poinsot_reduction(Wrench([0, 0, 2], [0, -2, 1]))
    >>> red.line.point_nearest_origin() + 0.0, red.couple, red.pitch
    (array([1., 0., 0.]), array([0., 0., 1.]), 0.5)
    """
    v = _as_screw(wrench, "wrench")
    f, n0 = v[:3], v[3:]
    h = screw_pitch(v, atol=atol)
    if math.isinf(h):
        return PoinsotReduction(
            Line.at_infinity(n0), frozen_copy(np.zeros(3)), frozen_copy(n0), math.inf
        )
    r = np.cross(f, n0) / float(f @ f)
    return PoinsotReduction(Line(f, np.cross(r, f)), frozen_copy(f), frozen_copy(h * f), h)


# ----------------------------------------------------------------------------
# First-order kinematic constraint (section 3.3)
# ----------------------------------------------------------------------------


def contact_screw(point: ArrayLike, normal: ArrayLike) -> Line:
    """Contact screw ``(u, p x u)`` of a contact normal ``u`` at point ``p`` (eq. 3.150).

    The first-order constraint ``u . v_p = 0`` (or ``>= 0``) reads
    ``(u, p x u) * (omega, v0) = 0`` (``>= 0``) (eq. 3.146-3.151).

    Examples
    --------
    >>> contact_screw([0, 0, 1], [1, 0, 0]).vector
    array([1., 0., 0., 0., 1., 0.])
    """
    return line_through(point, normal)


class Reciprocity(enum.Enum):
    """Sign of a reciprocal product (def. 3.3)."""

    RECIPROCAL = 0
    REPELLING = 1
    CONTRARY = -1


def classify_reciprocity(
    a: ArrayLike | Line | Twist | Wrench,
    b: ArrayLike | Line | Twist | Wrench,
    *,
    atol: float = 1e-9,
) -> Reciprocity:
    """Whether two screws are reciprocal, repelling or contrary (def. 3.3).

    ``atol`` is relative to the product of the norms of both screws' coordinates
    taken about a point of ``a``'s axis, so the answer does not depend on the origin.

    Examples
    --------
    >>> classify_reciprocity(contact_screw([0, 0, 0], [0, 0, 1]), Twist([0, 0, 0], [0, 0, 1]))
    <Reciprocity.REPELLING: 1>
    """
    x = _as_screw(a, "a")
    y = _as_screw(b, "b")
    value = reciprocal_product(x, y)
    if abs(value) <= atol * _product_scale(x, y):
        return Reciprocity.RECIPROCAL
    return Reciprocity.REPELLING if value > 0 else Reciprocity.CONTRARY


def _product_scale(a: FloatArray, b: FloatArray) -> float:
    """A translation-invariant size for ``|a * b|``: the norms of both screws' coordinates
    taken about a point ``r`` of ``a``'s axis (the product is the same about any point)."""
    s, s0 = a[:3], a[3:]
    w, w0 = b[:3], b[3:]
    ss = float(s @ s)
    r = np.cross(s, s0) / ss if ss > 0.0 else np.zeros(3)
    b0_r = w0 - np.cross(r, w)
    a0_r = s0 - np.cross(r, s)
    size_a = math.sqrt(ss + float(a0_r @ a0_r))
    size_b = math.sqrt(float(w @ w) + float(b0_r @ b0_r))
    return size_a * size_b


def _constraint_matrix(screws: ArrayLike | list[Line]) -> FloatArray:
    if isinstance(screws, list | tuple) and len(screws) == 0:
        return np.zeros((0, 6))
    if isinstance(screws, list | tuple) and screws and isinstance(screws[0], Line):
        rows = np.array([np.asarray(s) for s in screws])
    else:
        rows = as_finite_array(screws, name="contact screws", shape=(None, 6))
    rows = as_finite_array(rows, name="contact screws", shape=(None, 6))
    # (c, c0) * (t, t0) = c . t0 + c0 . t  ->  row [c0, c] acting on (t, t0)
    return np.hstack((rows[:, 3:], rows[:, :3]))


def reciprocal_twists(screws: ArrayLike | list[Line], *, rtol: float = RANK_RTOL) -> FloatArray:
    """Basis of the twists reciprocal to every given screw (bilateral constraints, section 3.3).

    Parameters
    ----------
    screws : sequence of Line or array_like, shape (k, 6)
        Contact screws.
    rtol : float
        Singular values below ``rtol`` times the largest count as zero.

    Returns
    -------
    numpy.ndarray, shape (m, 6)
        Orthonormal rows spanning ``{t : c_i * t = 0 for all i}``.

    Examples
    --------
    Three vertical bilateral constraints leave the planar twists (eq. 3.161-3.168):

    >>> basis = reciprocal_twists([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0], [0, 0, 1, 1, 0, 0]])
    >>> basis.shape
    (3, 6)
    >>> bool(abs(basis[:, [0, 1, 5]]).max() < 1e-12)
    True
    """
    a = _constraint_matrix(screws)
    if a.shape[0] == 0:
        return np.eye(6)
    _, sv, vt = np.linalg.svd(a)
    tol = rtol * (float(sv[0]) if sv.size else 0.0)
    rank = int(np.sum(sv > tol))
    return np.asarray(vt[rank:], dtype=np.float64)


def twist_is_feasible(
    twist: Twist | ArrayLike,
    screws: ArrayLike | list[Line],
    *,
    unilateral: bool = True,
    atol: float = 1e-9,
) -> bool:
    """First-order feasibility of a twist against contact screws (section 3.3).

    A bilateral constraint requires the twist to be reciprocal to the contact
    screw; a unilateral one requires reciprocal or repelling (def. 3.3).

    Examples
    --------
    >>> floor = [contact_screw([0, 0, 0], [0, 0, 1])]
    >>> twist_is_feasible(Twist([0, 0, 0], [0, 0, 1]), floor)
    True
    >>> twist_is_feasible(Twist([0, 0, 0], [0, 0, -1]), floor)
    False
    """
    t = _as_screw(twist, "twist")
    a = _constraint_matrix(screws)
    # rows of a are (c0, c); the screws themselves are (c, c0)
    products = a @ t
    scale = atol * np.array([_product_scale(np.concatenate((row[3:], row[:3])), t) for row in a])
    if unilateral:
        return bool(np.all(products >= -scale))
    return bool(np.all(np.abs(products) <= scale))
