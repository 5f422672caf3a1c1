"""Screws, twists and wrenches (Mason 2001, sections 3.2-3.3, 5.1-5.2).

Conventions
-----------
* A screw of pitch ``h`` on the Plücker line ``(q, q0)`` (:mod:`mechmanip.lines`)
  has coordinates ``(q, q0 + h q)`` (eq. 3.130-3.131); infinite pitch gives
  ``(0, q)``.
* A spatial twist is ``(omega, v0)``: angular velocity, then the velocity of
  the body point at the origin (eq. 3.145). A spatial wrench is ``(f, n0)``:
  force, then moment about the origin (eq. 5.20-5.21).
* The reciprocal product ``(a, a0) * (b, b0) = a . b0 + a0 . b``
  (eq. 3.118, 3.152). Twist * wrench is power (eq. 5.22). Reciprocal = 0,
  repelling > 0, contrary < 0 (def. 3.3).

The Plücker lines of :mod:`mechmanip.lines` are re-exported here. Planar
twists and wrenches live with the planar things, in :mod:`mechmanip.planar`
(``mechmanip.screws.PlanarTwist`` is a deprecated alias).

Examples
--------
>>> import numpy as np
>>> from mechmanip.screws import Twist, Wrench, screw_axis
>>> t = Twist([0, 0, 1], [0, -1, 0])     # rotation about the line x = 1, y = 0
>>> t.power(Wrench.from_force_at([0, 0, -1], [1, 0, 0]))
0.0
>>> screw_axis(t).point_nearest_origin() + 0.0
array([1., 0., 0.])
"""

from __future__ import annotations

import enum
import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue, array_protocol
from mechmanip.errors import NonFiniteError, ShapeError, ValidationError
from mechmanip.lines import (
    Line,
    line_angle,
    line_distance,
    line_moment,
    line_through,
    lines_intersect,
    reciprocal_product,
)
from mechmanip.rotation import axis_angle_from_rotation, transform_parts
from mechmanip.tolerances import GEOMETRY_ATOL, RANK_RTOL, RECIPROCAL_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "Line",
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

#: Planar twists and wrenches moved to mechmanip.planar (deprecated aliases, one release).
__getattr__ = module_getattr(
    "mechmanip.screws",
    {
        "PlanarTwist": ("mechmanip.planar_twists", "PlanarTwist"),
        "PlanarWrench": ("mechmanip.planar_twists", "PlanarWrench"),
    },
)


def _renamed_atol(function: str, rtol: float, atol: float | None) -> float:
    """``rtol``, or the deprecated keyword ``atol`` (a relative tolerance) with a warning."""
    if atol is None:
        return rtol
    warnings.warn(
        f"{function}(..., atol=) is deprecated; use rtol= (the tolerance is relative to the "
        "screws' size; the old keyword goes in the next release)",
        DeprecationWarning,
        stacklevel=3,
    )
    return atol


def _as_screw(value: ArrayLike | Line | Twist | Wrench, name: str) -> FloatArray:
    return as_vector(np.asarray(value), 6, name=name)


# ----------------------------------------------------------------------------
# Twists and wrenches (sections 3.3, 5.1)
# ----------------------------------------------------------------------------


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
        return array_protocol(self.vector, dtype, copy)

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
        return array_protocol(self.vector, dtype, copy)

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


def power_covector(twist: ArrayLike | Twist) -> FloatArray:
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
    if pitch is None or isinstance(pitch, str | bytes | bool | complex) or np.ndim(pitch) != 0:
        raise ShapeError(f"Expected a pitch that is a real number or inf, got {pitch!r}")
    h = float(pitch)
    if math.isnan(h):
        raise NonFiniteError("Expected a pitch that is a number or inf, got NaN")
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
    n, angle = axis_angle_from_rotation(r, atol=atol)
    theta = float(angle)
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
    rtol: float = RECIPROCAL_RTOL,
    atol: float | None = None,
) -> Reciprocity:
    """Whether two screws are reciprocal, repelling or contrary (def. 3.3).

    ``rtol`` is relative to the product of the norms of both screws' coordinates
    taken about a point of ``a``'s axis, so the answer does not depend on the origin
    (default :data:`~mechmanip.tolerances.RECIPROCAL_RTOL`). The old keyword
    ``atol`` (the same relative tolerance) is deprecated.

    Examples
    --------
    >>> classify_reciprocity(contact_screw([0, 0, 0], [0, 0, 1]), Twist([0, 0, 0], [0, 0, 1]))
    <Reciprocity.REPELLING: 1>
    """
    rtol = _renamed_atol("classify_reciprocity", rtol, atol)
    x = _as_screw(a, "a")
    y = _as_screw(b, "b")
    value = reciprocal_product(x, y)
    if abs(value) <= rtol * _product_scale(x, y):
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
    rtol: float = RECIPROCAL_RTOL,
    atol: float | None = None,
) -> bool:
    """First-order feasibility of a twist against contact screws (section 3.3).

    A bilateral constraint requires the twist to be reciprocal to the contact
    screw; a unilateral one requires reciprocal or repelling (def. 3.3), each
    decided as in :func:`classify_reciprocity` with the relative tolerance
    ``rtol`` (the old keyword ``atol`` is deprecated).

    Examples
    --------
    >>> floor = [contact_screw([0, 0, 0], [0, 0, 1])]
    >>> twist_is_feasible(Twist([0, 0, 0], [0, 0, 1]), floor)
    True
    >>> twist_is_feasible(Twist([0, 0, 0], [0, 0, -1]), floor)
    False
    """
    rtol = _renamed_atol("twist_is_feasible", rtol, atol)
    t = _as_screw(twist, "twist")
    a = _constraint_matrix(screws)
    # rows of a are (c0, c); the screws themselves are (c, c0)
    products = a @ t
    scale = rtol * np.array([_product_scale(np.concatenate((row[3:], row[:3])), t) for row in a])
    if unilateral:
        return bool(np.all(products >= -scale))
    return bool(np.all(np.abs(products) <= scale))
