"""Spatial rotations and rigid displacements (Mason 2001, section 3.1 and 3.2).

Conventions
-----------
* Rotation matrices act on column vectors: ``x' = R x``.
* ``rot(n, theta)`` is a right-handed rotation by ``theta`` about the unit
  axis ``n`` (Rodrigues, eq. 3.26).
* Quaternions are scalar-first ``(q0, q1, q2, q3)`` with
  ``q = cos(theta/2) + sin(theta/2) n`` (eq. 3.64); ``q`` and ``-q`` give the
  same rotation; functions that return quaternions pick ``q0 >= 0``.
* Euler angles are ZYZ ``(alpha, beta, gamma)``:
  ``R = rot(z, alpha) rot(y, beta) rot(z, gamma)`` (eq. 3.33-3.36), returned
  with ``beta`` in ``[0, pi]`` and ``alpha, gamma`` in ``(-pi, pi]``.
* Homogeneous transforms are 4x4 ``[[R, d], [0, 1]]`` (eq. 3.102).

Examples
--------
>>> import numpy as np
>>> from mechmanip.rotation import rotation_from_axis_angle, axis_angle_from_rotation
>>> R = rotation_from_axis_angle([0, 0, 1], np.pi / 2)
>>> np.round(R @ [1, 0, 0], 12)
array([0., 1., 0.])
>>> axis, angle = axis_angle_from_rotation(R)
>>> np.round(axis, 12), round(angle, 12)
(array([0., 0., 1.]), 1.570796326795)
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.errors import ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL, ROTATION_ATOL, SKEW_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_rotation_matrix,
    as_unit_vector,
    as_vector,
)

__all__ = [
    "axis_angle_from_rotation",
    "compose_transforms",
    "cross_matrix",
    "differential_rotation",
    "euler_zyz_from_rotation",
    "invert_transform",
    "quaternion_angle",
    "quaternion_conjugate",
    "quaternion_distance",
    "quaternion_from_axis_angle",
    "quaternion_from_rotation",
    "quaternion_inverse",
    "quaternion_multiply",
    "quaternion_rotate",
    "random_quaternions",
    "random_rotations",
    "rotation_angle",
    "rotation_from_axis_angle",
    "rotation_from_euler_zyz",
    "rotation_from_quaternion",
    "transform",
    "transform_parts",
    "transform_point",
    "uncross_matrix",
]


def _wrap(angle: float) -> float:
    """Wrap an angle to ``(-pi, pi]``."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


# ----------------------------------------------------------------------------
# Cross-product matrices and differential rotations
# ----------------------------------------------------------------------------


def cross_matrix(v: ArrayLike) -> FloatArray:
    """Return the cross-product matrix ``[v]x`` with ``[v]x w = v x w`` (eq. 3.22).

    Parameters
    ----------
    v : array_like, shape (3,)

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The skew-symmetric matrix ``N`` of Rodrigues's formula.

    Examples
    --------
    >>> cross_matrix([1, 2, 3]) @ [4, 5, 6]
    array([-3.,  6., -3.])
    """
    x, y, z = as_vector(v, 3, name="v")
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def uncross_matrix(m: ArrayLike, *, atol: float = SKEW_ATOL) -> FloatArray:
    """Return ``v`` with ``cross_matrix(v) == m`` for a skew-symmetric ``m``.

    Raises
    ------
    ValidationError
        If ``m`` is not skew-symmetric within ``atol``.

    Examples
    --------
    >>> uncross_matrix(cross_matrix([1, 2, 3]))
    array([1., 2., 3.])
    """
    a = as_finite_array(m, name="m", shape=(3, 3))
    asym = float(np.max(np.abs(a + a.T)))
    if asym > atol:
        raise ValidationError(
            f"Expected m to be skew-symmetric, got max|m + m^T| = {asym:.3g} > atol = {atol:g}"
        )
    return np.array([a[2, 1] - a[1, 2], a[0, 2] - a[2, 0], a[1, 0] - a[0, 1]]) / 2.0


def differential_rotation(omega: ArrayLike, dt: float = 1.0) -> FloatArray:
    """Return the first-order rotation ``I + dt [omega]x`` (eq. 3.27-3.30).

    A differential rotation moves a point by ``dx = omega x x dt``; this is
    Rodrigues's formula linearised in the angle. It is *not* orthonormal;
    use :func:`rotation_from_axis_angle` for a finite rotation.

    Examples
    --------
    >>> differential_rotation([0, 0, 1e-3]) @ [1, 0, 0]
    array([1.   , 0.001, 0.   ])
    """
    step = float(dt)
    if not math.isfinite(step):
        raise ValidationError(f"Expected dt to be a finite number, got {dt!r}")
    return np.eye(3) + step * cross_matrix(omega)


# ----------------------------------------------------------------------------
# Axis-angle
# ----------------------------------------------------------------------------


def rotation_from_axis_angle(
    axis: ArrayLike, angle: float, *, atol: float = UNIT_ATOL
) -> FloatArray:
    """Rotation matrix ``rot(n, theta)`` by Rodrigues's formula (eq. 3.26).

    ``R = I + sin(theta) N + (1 - cos(theta)) N^2`` with ``N = [n]x``.

    Parameters
    ----------
    axis : array_like, shape (3,)
        Unit rotation axis ``n`` (checked, not normalised).
    angle : float
        Rotation angle ``theta`` in radians, right-handed about ``n``.
    atol : float
        Tolerance on ``|n| = 1``.

    Returns
    -------
    numpy.ndarray, shape (3, 3)

    Raises
    ------
    NormalError
        If the axis is zero or not a unit vector.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_axis_angle([1, 0, 0], np.pi / 2) @ [0, 1, 0], 12)
    array([0., 0., 1.])
    """
    n = as_unit_vector(axis, 3, name="axis", atol=atol)
    theta = float(angle)
    if not math.isfinite(theta):
        raise ValidationError(f"Expected angle to be a finite number, got {angle!r}")
    big_n = cross_matrix(n)
    return np.eye(3) + math.sin(theta) * big_n + (1.0 - math.cos(theta)) * (big_n @ big_n)


def axis_angle_from_rotation(
    rotation: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> tuple[FloatArray, float]:
    """Axis and angle of a rotation matrix, robust at ``theta = 0`` and ``theta = pi``.

    The conversion goes through the largest-component quaternion
    (:func:`quaternion_from_rotation`), then ``theta = 2 atan2(|v|, q0)``, which
    is well conditioned everywhere, unlike ``acos((trace - 1) / 2)``.

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        A rotation matrix.
    atol : float
        Below this sine of the half angle the rotation is taken as the
        identity, and the axis ``(0, 0, 1)`` is returned with angle 0.

    Returns
    -------
    axis : numpy.ndarray, shape (3,)
        Unit axis.
    angle : float
        Angle in ``[0, pi]``.

    Examples
    --------
    >>> import numpy as np
    >>> axis, angle = axis_angle_from_rotation(np.diag([1.0, -1.0, -1.0]))
    >>> axis, round(angle, 12)
    (array([1., 0., 0.]), 3.14159265359)
    """
    q = quaternion_from_rotation(rotation)
    return _axis_angle_from_unit_quaternion(q, atol=atol)


def _axis_angle_from_unit_quaternion(q: FloatArray, *, atol: float) -> tuple[FloatArray, float]:
    v = q[1:]
    s = float(np.linalg.norm(v))
    if s <= atol:
        return np.array([0.0, 0.0, 1.0]), 0.0
    angle = 2.0 * math.atan2(s, abs(float(q[0])))
    axis = v / s if q[0] >= 0.0 else -v / s
    return axis, angle


def rotation_angle(rotation: ArrayLike) -> float:
    """The angle in ``[0, pi]`` of a rotation matrix.

    Examples
    --------
    >>> import numpy as np
    >>> round(rotation_angle(rotation_from_axis_angle([0, 1, 0], -0.5)), 12)
    0.5
    """
    return axis_angle_from_rotation(rotation)[1]


# ----------------------------------------------------------------------------
# Quaternions
# ----------------------------------------------------------------------------


def _as_quaternion(q: ArrayLike, name: str = "q") -> FloatArray:
    return as_vector(q, 4, name=name)


def _as_unit_quaternion(q: ArrayLike, name: str = "q", atol: float = UNIT_ATOL) -> FloatArray:
    return as_unit_vector(q, 4, name=name, atol=atol)


def quaternion_multiply(p: ArrayLike, q: ArrayLike) -> FloatArray:
    """Quaternion product ``p q`` (eq. 3.53-3.54, 3.60).

    ``pq = (p0 q0 - p.q, p0 q + q0 p + p x q)`` in scalar-first order.

    Examples
    --------
    >>> quaternion_multiply([0, 1, 0, 0], [0, 0, 1, 0])   # i j = k
    array([0., 0., 0., 1.])
    """
    a = _as_quaternion(p, "p")
    b = _as_quaternion(q, "q")
    p0, pv = a[0], a[1:]
    q0, qv = b[0], b[1:]
    out = np.empty(4)
    out[0] = p0 * q0 - pv @ qv
    out[1:] = p0 * qv + q0 * pv + np.cross(pv, qv)
    return out


def quaternion_conjugate(q: ArrayLike) -> FloatArray:
    """Quaternion conjugate ``q* = (q0, -q1, -q2, -q3)`` (eq. 3.55).

    Examples
    --------
    >>> quaternion_conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    a = _as_quaternion(q)
    return np.array([a[0], -a[1], -a[2], -a[3]])


def quaternion_inverse(q: ArrayLike) -> FloatArray:
    """Quaternion inverse ``q* / |q|^2`` (eq. 3.63).

    Raises
    ------
    ValidationError
        For the zero quaternion, which has no inverse.

    Examples
    --------
    >>> quaternion_inverse([0, 0, 2, 0])
    array([ 0. , -0. , -0.5, -0. ])
    """
    a = _as_quaternion(q)
    n2 = float(a @ a)
    if n2 == 0.0:
        raise ValidationError(
            "Expected a non-zero quaternion, got (0, 0, 0, 0), which has no inverse"
        )
    return quaternion_conjugate(a) / n2


def quaternion_from_axis_angle(
    axis: ArrayLike, angle: float, *, atol: float = UNIT_ATOL
) -> FloatArray:
    """Unit quaternion ``cos(theta/2) + sin(theta/2) n`` (eq. 3.64).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_axis_angle([0, 0, 1], np.pi), 12)
    array([0., 0., 0., 1.])
    """
    n = as_unit_vector(axis, 3, name="axis", atol=atol)
    if not math.isfinite(float(angle)):
        raise ValidationError(f"Expected angle to be a finite number, got {angle!r}")
    half = 0.5 * float(angle)
    return np.concatenate(([math.cos(half)], math.sin(half) * n))


def quaternion_rotate(q: ArrayLike, point: ArrayLike, *, atol: float = UNIT_ATOL) -> FloatArray:
    """Rotate a point by a unit quaternion: the vector part of ``q x q*`` (eq. 3.66-3.72).

    Examples
    --------
    >>> import numpy as np
    >>> q = quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.round(quaternion_rotate(q, [1, 0, 0]), 12)
    array([0., 1., 0.])
    """
    u = _as_unit_quaternion(q, atol=atol)
    x = as_vector(point, 3, name="point")
    q0, v = u[0], u[1:]
    # Expanded product: x + 2 q0 (v x x) + 2 v x (v x x).
    t = 2.0 * np.cross(v, x)
    out: FloatArray = x + q0 * t + np.cross(v, t)
    return out


def rotation_from_quaternion(q: ArrayLike, *, atol: float = UNIT_ATOL) -> FloatArray:
    """Rotation matrix of a unit quaternion (eq. 3.88).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_quaternion([0, 1, 0, 0]), 12)
    array([[ 1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0., -1.]])
    """
    u = _as_unit_quaternion(q, atol=atol)
    q0, q1, q2, q3 = u
    return np.array(
        [
            [
                q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3,
                2 * (q1 * q2 - q0 * q3),
                2 * (q1 * q3 + q0 * q2),
            ],
            [
                2 * (q1 * q2 + q0 * q3),
                q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3,
                2 * (q2 * q3 - q0 * q1),
            ],
            [
                2 * (q1 * q3 - q0 * q2),
                2 * (q2 * q3 + q0 * q1),
                q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
            ],
        ]
    )


def quaternion_from_rotation(rotation: ArrayLike, *, atol: float = ROTATION_ATOL) -> FloatArray:
    """Unit quaternion of a rotation matrix by the largest-component method (eq. 3.89-3.98).

    Each of ``4 q_i^2`` is a combination of diagonal entries; the largest is
    computed from the diagonal and the other three from off-diagonal sums and
    differences divided by it, so no division by a small number occurs.

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        A rotation matrix (checked with tolerance ``atol``).

    Returns
    -------
    numpy.ndarray, shape (4,)
        Scalar-first unit quaternion with ``q0 >= 0``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_rotation(np.diag([-1.0, -1.0, 1.0])), 12)
    array([0., 0., 0., 1.])
    """
    r = as_rotation_matrix(rotation, atol=atol)
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    # 4 q_i^2 for i = 0..3
    sq = np.array(
        [
            1.0 + trace,
            1.0 + r[0, 0] - r[1, 1] - r[2, 2],
            1.0 - r[0, 0] + r[1, 1] - r[2, 2],
            1.0 - r[0, 0] - r[1, 1] + r[2, 2],
        ]
    )
    k = int(np.argmax(sq))
    qk = 0.5 * math.sqrt(sq[k])
    f = 0.25 / qk
    if k == 0:
        q = np.array(
            [qk, (r[2, 1] - r[1, 2]) * f, (r[0, 2] - r[2, 0]) * f, (r[1, 0] - r[0, 1]) * f]
        )
    elif k == 1:
        q = np.array(
            [(r[2, 1] - r[1, 2]) * f, qk, (r[0, 1] + r[1, 0]) * f, (r[0, 2] + r[2, 0]) * f]
        )
    elif k == 2:
        q = np.array(
            [(r[0, 2] - r[2, 0]) * f, (r[0, 1] + r[1, 0]) * f, qk, (r[1, 2] + r[2, 1]) * f]
        )
    else:
        q = np.array(
            [(r[1, 0] - r[0, 1]) * f, (r[0, 2] + r[2, 0]) * f, (r[1, 2] + r[2, 1]) * f, qk]
        )
    if q[0] < 0.0:
        q = -q
    return q / float(np.linalg.norm(q))


def quaternion_angle(q: ArrayLike, *, atol: float = UNIT_ATOL) -> float:
    """Rotation angle in ``[0, pi]`` of a unit quaternion: ``2 atan2(|v|, |q0|)``.

    Examples
    --------
    >>> import numpy as np
    >>> round(quaternion_angle(quaternion_from_axis_angle([1, 0, 0], 3.0)), 12)
    3.0
    """
    u = _as_unit_quaternion(q, atol=atol)
    return 2.0 * math.atan2(float(np.linalg.norm(u[1:])), abs(float(u[0])))


def quaternion_distance(p: ArrayLike, q: ArrayLike, *, atol: float = UNIT_ATOL) -> float:
    """The angle of the rotation taking ``p`` to ``q``: a metric on rotations in ``[0, pi]``.

    It is the angle of ``p* q``; since ``q`` and ``-q`` are the same rotation
    the result is the same for either sign (exercise 3.12).

    Examples
    --------
    >>> import numpy as np
    >>> a = quaternion_from_axis_angle([0, 0, 1], 0.25)
    >>> b = quaternion_from_axis_angle([0, 0, 1], -0.5)
    >>> round(quaternion_distance(a, -b), 12)
    0.75
    """
    a = _as_unit_quaternion(p, "p", atol=atol)
    b = _as_unit_quaternion(q, "q", atol=atol)
    # the product of two unit quaternions is unit to rounding: check it loosely
    return quaternion_angle(quaternion_multiply(quaternion_conjugate(a), b), atol=1e3 * atol)


# ----------------------------------------------------------------------------
# ZYZ Euler angles
# ----------------------------------------------------------------------------


def rotation_from_euler_zyz(alpha: float, beta: float, gamma: float) -> FloatArray:
    """Rotation matrix of ZYZ Euler angles: ``rot(z, alpha) rot(y, beta) rot(z, gamma)`` (eq. 3.36).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_euler_zyz(np.pi / 2, 0.0, 0.0) @ [1, 0, 0], 12)
    array([0., 1., 0.])
    """
    a, b, g = as_vector([alpha, beta, gamma], 3, name="Euler angles")
    ca, sa = math.cos(a), math.sin(a)
    cb, sb = math.cos(b), math.sin(b)
    cg, sg = math.cos(g), math.sin(g)
    return np.array(
        [
            [ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb],
            [sa * cb * cg + ca * sg, -sa * cb * sg + ca * cg, sa * sb],
            [-sb * cg, sb * sg, cb],
        ]
    )


def euler_zyz_from_rotation(
    rotation: ArrayLike, *, atol: float = ROTATION_ATOL
) -> tuple[float, float, float]:
    """ZYZ Euler angles of a rotation matrix, uniform at ``sin(beta) = 0`` (eq. 3.38-3.48).

    Following Mason, the sum ``sigma = alpha + gamma`` and difference
    ``delta = alpha - gamma`` are found first, from

    * ``r22 + r11 = cos(sigma)(1 + cos beta)``, ``r21 - r12 = sin(sigma)(1 + cos beta)``,
    * ``r22 - r11 = cos(delta)(1 - cos beta)``, ``r21 + r12 = -sin(delta)(1 - cos beta)``.

    Those forms lose precision in ``delta`` as ``beta -> 0`` (and in ``sigma``
    as ``beta -> pi``), where the lost angle is scaled by ``1 -/+ cos(beta)``,
    a second-order small number. This routine therefore takes the
    better-conditioned of the two equivalent expressions for each: when
    ``cos(beta) >= 0`` it uses Mason's ``sigma`` and ``delta = atan2(r23, r13)
    - atan2(r32, -r31)``, which is scaled only by ``sin(beta)``; otherwise
    Mason's ``delta`` and ``sigma = atan2(r23, r13) + atan2(r32, -r31)``. No
    case is special: at ``beta = 0`` the undetermined difference comes out as
    ``atan2(0, 0) = 0``, and at ``beta = pi`` the undetermined sum does.
    Then ``beta = atan2(r13 cos(alpha) + r23 sin(alpha), r33)`` (eq. 3.48).

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
    atol : float
        Tolerance of the rotation-matrix check.

    Returns
    -------
    (alpha, beta, gamma) : tuple of float
        ``beta`` in ``[0, pi]``; ``alpha`` and ``gamma`` in ``(-pi, pi]``. At
        ``beta = 0`` only ``alpha + gamma`` is determined and ``gamma`` is set so
        that ``alpha = gamma``; at ``beta = pi`` only ``alpha - gamma`` is, with
        ``alpha = -gamma``.

    Examples
    --------
    >>> import numpy as np
    >>> a, b, g = euler_zyz_from_rotation(rotation_from_euler_zyz(0.3, 1.2, -2.0))
    >>> round(a, 12), round(b, 12), round(g, 12)
    (0.3, 1.2, -2.0)
    >>> a, b, g = euler_zyz_from_rotation(rotation_from_euler_zyz(0.3, 0.0, 0.5))
    >>> round(a, 12), round(b, 12), round(g, 12)
    (0.4, 0.0, 0.4)
    """
    r = as_rotation_matrix(rotation, atol=atol)
    # "+ 0.0" turns -0.0 into +0.0: atan2(0, -0) would be pi where the angle is undetermined
    a_s = math.atan2(r[1, 2] + 0.0, r[0, 2] + 0.0)  # alpha, scaled by sin(beta)
    g_s = math.atan2(r[2, 1] + 0.0, -r[2, 0] + 0.0)  # gamma, scaled by sin(beta)
    if r[2, 2] >= 0.0:
        sigma = math.atan2(r[1, 0] - r[0, 1], r[1, 1] + r[0, 0])
        delta = a_s - g_s
    else:
        delta = math.atan2(-(r[1, 0] + r[0, 1]) + 0.0, r[1, 1] - r[0, 0])
        sigma = a_s + g_s
    alpha = 0.5 * (sigma + delta)
    gamma = 0.5 * (sigma - delta)
    beta = math.atan2(r[0, 2] * math.cos(alpha) + r[1, 2] * math.sin(alpha) + 0.0, r[2, 2])
    if beta < 0.0:  # (alpha + pi, -beta, gamma + pi) is the same rotation
        beta, alpha, gamma = -beta, alpha + math.pi, gamma + math.pi
    return _wrap(alpha), beta, _wrap(gamma)


# ----------------------------------------------------------------------------
# Random rotations
# ----------------------------------------------------------------------------


def random_quaternions(n: int, *, rng: np.random.Generator | int | None = None) -> FloatArray:
    """Quaternions of ``n`` rotations drawn uniformly (Haar measure) from SO(3).

    A unit quaternion uniform on the 3-sphere gives a uniform rotation
    (exercise 3.16); it is obtained by normalising a standard normal 4-vector.
    Returned with ``q0 >= 0``.

    Parameters
    ----------
    n : int
        Number of samples (``>= 0``).
    rng : numpy.random.Generator or int or None
        Generator or seed.

    Returns
    -------
    numpy.ndarray, shape (n, 4)

    Examples
    --------
    >>> q = random_quaternions(3, rng=0)
    >>> q.shape, bool(abs(np.linalg.norm(q, axis=1) - 1).max() < 1e-15)
    ((3, 4), True)
    """
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 0:
        raise ValidationError(f"Expected n to be a non-negative integer, got {n!r}")
    gen = np.random.default_rng(rng)
    q: FloatArray = gen.standard_normal((int(n), 4))
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 0] < 0.0] *= -1.0
    return q


def random_rotations(n: int, *, rng: np.random.Generator | int | None = None) -> FloatArray:
    """``n`` rotation matrices drawn uniformly from SO(3), shape ``(n, 3, 3)``.

    See :func:`random_quaternions`.

    Examples
    --------
    >>> R = random_rotations(2, rng=1)
    >>> R.shape, bool(np.allclose(R[0].T @ R[0], np.eye(3)))
    ((2, 3, 3), True)
    """
    q = random_quaternions(n, rng=rng)
    q0, q1, q2, q3 = q.T
    out = np.empty((q.shape[0], 3, 3))
    out[:, 0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
    out[:, 0, 1] = 2 * (q1 * q2 - q0 * q3)
    out[:, 0, 2] = 2 * (q1 * q3 + q0 * q2)
    out[:, 1, 0] = 2 * (q1 * q2 + q0 * q3)
    out[:, 1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
    out[:, 1, 2] = 2 * (q2 * q3 - q0 * q1)
    out[:, 2, 0] = 2 * (q1 * q3 - q0 * q2)
    out[:, 2, 1] = 2 * (q2 * q3 + q0 * q1)
    out[:, 2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    return out


# ----------------------------------------------------------------------------
# Homogeneous transforms
# ----------------------------------------------------------------------------


def transform(
    rotation: ArrayLike, translation: ArrayLike, *, atol: float = ROTATION_ATOL
) -> FloatArray:
    """The 4x4 homogeneous transform ``[[R, d], [0, 1]]`` of ``x -> R x + d`` (eq. 3.102).

    Examples
    --------
    >>> import numpy as np
    >>> transform(np.eye(3), [1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    """
    r = as_rotation_matrix(rotation, atol=atol)
    d = as_vector(translation, 3, name="translation")
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = d
    return t


def transform_parts(t: ArrayLike, *, atol: float = ROTATION_ATOL) -> tuple[FloatArray, FloatArray]:
    """Split a homogeneous transform into ``(R, d)``, checking its structure.

    Raises
    ------
    ShapeError
        If ``t`` is not 4x4.
    ValidationError
        If the last row is not ``(0, 0, 0, 1)`` or the block is not a rotation.

    Examples
    --------
    >>> import numpy as np
    >>> R, d = transform_parts(np.eye(4))
    >>> d
    array([0., 0., 0.])
    """
    m = as_finite_array(t, name="transform", shape=(4, 4))
    if float(np.max(np.abs(m[3] - [0.0, 0.0, 0.0, 1.0]))) > atol:
        raise ValidationError(
            f"Expected transform with last row (0, 0, 0, 1), got {tuple(m[3].tolist())}"
        )
    return as_rotation_matrix(m[:3, :3], name="transform rotation block", atol=atol), m[
        :3, 3
    ].copy()


def invert_transform(t: ArrayLike) -> FloatArray:
    """Inverse of a transform by its structure: ``[[R^T, -R^T d], [0, 1]]`` (eq. 3.108).

    Examples
    --------
    >>> import numpy as np
    >>> T = transform(rotation_from_axis_angle([0, 0, 1], 0.3), [1, 2, 3])
    >>> bool(np.allclose(invert_transform(T) @ T, np.eye(4)))
    True
    """
    r, d = transform_parts(t)
    out = np.eye(4)
    out[:3, :3] = r.T
    out[:3, 3] = -r.T @ d
    return out


def compose_transforms(t2: ArrayLike, t1: ArrayLike) -> FloatArray:
    """Composition ``T2 T1`` (``T1`` first): ``[[R2 R1, R2 d1 + d2], [0, 1]]`` (eq. 3.109).

    Examples
    --------
    >>> import numpy as np
    >>> T = compose_transforms(transform(np.eye(3), [1, 0, 0]), transform(np.eye(3), [0, 1, 0]))
    >>> T[:3, 3]
    array([1., 1., 0.])
    """
    r2, d2 = transform_parts(t2)
    r1, d1 = transform_parts(t1)
    out = np.eye(4)
    out[:3, :3] = r2 @ r1
    out[:3, 3] = r2 @ d1 + d2
    return out


def transform_point(t: ArrayLike, point: ArrayLike) -> FloatArray:
    """Apply a homogeneous transform to a point (eq. 3.103).

    Examples
    --------
    >>> import numpy as np
    >>> transform_point(transform(np.eye(3), [1, 0, 0]), [0, 0, 1])
    array([1., 0., 1.])
    """
    r, d = transform_parts(t)
    return r @ as_vector(point, 3, name="point") + d
