"""Finite planar displacements, rotation centres and centrodes (Mason 2001, section 2.2).

* A planar displacement ``x -> R(theta) x + d`` has rotation angle ``theta``
  in ``(-pi, pi]``; its rotation centre is labelled with the sign of ``theta``
  and a translation's centre is the ideal point ``(-dy, dx, 0)``, the limit of
  the instantaneous-centre convention as ``theta -> 0`` (theorems 2.3-2.4).
* A pose ``(x, y, theta)`` places a moving frame in the fixed frame: a point
  with moving coordinates ``m`` is at ``(x, y) + R(theta) m``. The centrodes of
  a one-parameter motion are the loci of its instantaneous centre in the fixed
  and the moving plane (figures 2.7-2.8).

Examples
--------
>>> import numpy as np
>>> from mechmanip.displacements import rotation_center
>>> c = rotation_center([0, 0], [1, 0], [2, 0], [2, 1])  # quarter turn about (1, 1)
>>> c.sign, np.round(c.euclidean, 12)
(1, array([1., 1.]))
"""

from __future__ import annotations

import math
import operator
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import perp
from mechmanip.oriented_plane import OrientedPoint
from mechmanip.planar_twists import instantaneous_center
from mechmanip.tolerances import GEOMETRY_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_finite_array, as_real, as_vector, frozen_copy

__all__ = [
    "Centrodes",
    "centrodes",
    "centrodes_from_derivatives",
    "displacement_from_points",
    "rotation_center",
    "rotation_center_of_displacement",
]


def _rot2(theta: float) -> FloatArray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _fmt(values: Iterable[float]) -> str:
    return "(" + ", ".join(f"{v:.6g}" for v in values) + ")"


# ---------------------------------------------------------------------------
# Finite displacements (section 2.2, theorems 2.3-2.4, figure 2.6)
# ---------------------------------------------------------------------------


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
    th = _wrap_angle(as_real(theta, name="theta"))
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
    rel = perp(rates[:, :2])  # centre minus frame origin, times theta'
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
    >>> from mechmanip.linkages import elliptic_trammel_poses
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
