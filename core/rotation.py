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
* Homogeneous transforms are 4x4 ``[[R, d], [0, 1]]`` (eq. 3.102); a 3-D
  pose is this one form on input and output.
* Every function accepts one item or a stack (rotations ``(..., 3, 3)``,
  transforms ``(..., 4, 4)``, vectors ``(..., 3)``, angles ``(...)``),
  broadcasting the leading axes and checking the whole array once; one item in
  gives exactly the single-item result.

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
from typing import cast

import numpy as np

from mechmanip._spatial_kernels import run
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.quaternions import (
    axis_angle_from_quaternion,
    quaternion_angle,
    quaternion_conjugate,
    quaternion_distance,
    quaternion_from_axis_angle,
    quaternion_from_rotation,
    quaternion_inverse,
    quaternion_multiply,
    quaternion_rotate,
    rotation_from_quaternion,
    slerp,
)
from mechmanip.tolerances import GEOMETRY_ATOL, ROTATION_ATOL, SKEW_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_real,
    as_rotation_matrix,
    as_rotation_stack,
    as_unit_vector,
    as_unit_vector_stack,
    as_vector,
    as_vector_stack,
)

__all__ = [
    "axis_angle_from_quaternion",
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
    "rodrigues_matrix",
    "rotation_angle",
    "rotation_from_axis_angle",
    "rotation_from_euler_zyz",
    "rotation_from_quaternion",
    "slerp",
    "transform",
    "transform_parts",
    "transform_point",
    "uncross_matrix",
]


def _wrap(angle: float) -> float:
    """Wrap an angle to ``(-pi, pi]``."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def _wrap_array(angle: FloatArray) -> FloatArray:
    """Wrap angles to ``(-pi, pi]`` elementwise (as :func:`_wrap`)."""
    wrapped = np.remainder(angle + math.pi, 2.0 * math.pi) - math.pi
    # math.remainder rounds half to even; (-pi, pi] is what the single path returns
    out: FloatArray = np.where(wrapped <= -math.pi, math.pi, wrapped)
    return out


# ----------------------------------------------------------------------------
# Cross-product matrices and differential rotations
# ----------------------------------------------------------------------------


def cross_matrix(v: ArrayLike) -> FloatArray:
    """Return the cross-product matrices ``[v]x`` with ``[v]x w = v x w`` (eq. 3.22).

    Parameters
    ----------
    v : array_like, shape (3,) or (..., 3)

    Returns
    -------
    numpy.ndarray, shape (3, 3) or (..., 3, 3)
        The skew-symmetric matrix ``N`` of Rodrigues's formula (the so(3) hat).

    Examples
    --------
    >>> cross_matrix([1, 2, 3]) @ [4, 5, 6]
    array([-3.,  6., -3.])
    >>> cross_matrix([[1, 0, 0], [0, 1, 0]]).shape
    (2, 3, 3)
    """
    a = as_vector_stack(v, 3, name="v")
    if a.ndim == 1:
        x, y, z = a
        return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    out = np.zeros((*a.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -a[..., 2], a[..., 1]
    out[..., 1, 0], out[..., 1, 2] = a[..., 2], -a[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -a[..., 1], a[..., 0]
    return out


def uncross_matrix(m: ArrayLike, *, atol: float = SKEW_ATOL) -> FloatArray:
    """Return ``v`` with ``cross_matrix(v) == m`` for skew-symmetric ``m`` (so(3) vee).

    Raises
    ------
    ValidationError
        If ``m`` is not skew-symmetric within ``atol``.

    Examples
    --------
    >>> uncross_matrix(cross_matrix([1, 2, 3]))
    array([1., 2., 3.])
    """
    a = as_finite_array(m, name="m")
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        a = as_finite_array(m, name="m", shape=(3, 3))
    asym = float(np.max(np.abs(a + np.swapaxes(a, -1, -2)))) if a.size else 0.0
    if asym > atol:
        raise ValidationError(
            f"Expected m to be skew-symmetric, got max|m + m^T| = {asym:.3g} > atol = {atol:g}"
        )
    out: FloatArray = (
        np.stack(
            (
                a[..., 2, 1] - a[..., 1, 2],
                a[..., 0, 2] - a[..., 2, 0],
                a[..., 1, 0] - a[..., 0, 1],
            ),
            axis=-1,
        )
        / 2.0
    )
    return out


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
    step = as_real(dt, name="dt")
    return np.eye(3) + step * cross_matrix(omega)


# ----------------------------------------------------------------------------
# Axis-angle
# ----------------------------------------------------------------------------


def rotation_from_axis_angle(
    axis: ArrayLike, angle: float | ArrayLike, *, atol: float = UNIT_ATOL
) -> FloatArray:
    """Rotation matrices ``rot(n, theta)`` by Rodrigues's formula (eq. 3.26).

    ``R = I + sin(theta) N + (1 - cos(theta)) N^2`` with ``N = [n]x``.

    Parameters
    ----------
    axis : array_like, shape (3,) or (..., 3)
        Unit rotation axes ``n`` (checked, not normalised).
    angle : float or array_like, shape (...)
        Rotation angles ``theta`` in radians, right-handed about ``n``.
    atol : float
        Tolerance on ``|n| = 1``.

    Returns
    -------
    numpy.ndarray, shape (3, 3) or (..., 3, 3)

    Raises
    ------
    NormalError
        If an axis is zero or not a unit vector.
    NonFiniteError
        For a NaN or infinite angle.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_axis_angle([1, 0, 0], np.pi / 2) @ [0, 1, 0], 12)
    array([0., 0., 1.])
    >>> rotation_from_axis_angle([0, 0, 1], [0.1, 0.2, 0.3]).shape
    (3, 3, 3)
    """
    if np.ndim(axis) == 1 and np.ndim(angle) == 0:
        x, y, z = as_unit_vector(axis, 3, name="axis", atol=atol).tolist()
        theta = as_real(angle, name="angle")
        # I + s N + c N^2 with N = [n]x written out (N^2 = n n^T - I)
        s, c = math.sin(theta), 1.0 - math.cos(theta)
        return np.array(
            [
                [1.0 + c * (-z * z - y * y), -s * z + c * (y * x), s * y + c * (z * x)],
                [s * z + c * (x * y), 1.0 + c * (-z * z - x * x), -s * x + c * (z * y)],
                [-s * y + c * (x * z), s * x + c * (y * z), 1.0 + c * (-y * y - x * x)],
            ]
        )
    ns = as_unit_vector_stack(axis, 3, name="axis", atol=atol)
    theta_s = as_finite_array(angle, name="angle")
    return rodrigues_matrix(ns, np.sin(theta_s), 1.0 - np.cos(theta_s))


def rodrigues_matrix(w: FloatArray, a: FloatArray, b: FloatArray) -> FloatArray:
    """``I + a [w] + b [w]^2`` entry by entry, for stacks ``w (..., 3)`` and ``a, b (...)``.

    Rodrigues' formula (eq. 3.26) with ``a = sin(theta)``, ``b = 1 - cos(theta)``;
    the exponential of a twist (:mod:`mechmanip.se3`) uses it with other
    coefficients. The caller has validated ``w`` (no checks here: a hot path).

    Examples
    --------
    >>> rodrigues_matrix(np.array([0.0, 0.0, 1.0]), np.array(1.0), np.array(1.0)).round(12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    fast = run("rodrigues", (w, 1), (np.asarray(a), 0), (np.asarray(b), 0))
    if fast is not None:
        return cast(FloatArray, fast)
    x, y, z = w[..., 0], w[..., 1], w[..., 2]
    bx, by, bz = b * x, b * y, b * z
    ax, ay, az = a * x, a * y, a * z
    entries = np.broadcast_arrays(
        1.0 - (by * y + bz * z),
        bx * y - az,
        bx * z + ay,
        bx * y + az,
        1.0 - (bx * x + bz * z),
        by * z - ax,
        bx * z - ay,
        by * z + ax,
        1.0 - (bx * x + by * y),
    )
    return np.stack(entries, axis=-1).reshape((*entries[0].shape, 3, 3))


def _mul33(a: FloatArray, b: FloatArray) -> FloatArray:
    """Stacked 3x3 products entry by entry (NumPy's stacked matmul is slow for 3x3)."""
    fast = run("mul33", (a, 2), (b, 2))
    if fast is not None:
        return cast(FloatArray, fast)
    entries = np.broadcast_arrays(
        *(
            a[..., i, 0] * b[..., 0, j] + a[..., i, 1] * b[..., 1, j] + a[..., i, 2] * b[..., 2, j]
            for i in range(3)
            for j in range(3)
        )
    )
    return np.stack(entries, axis=-1).reshape((*entries[0].shape, 3, 3))


def _mul3(a: FloatArray, v: FloatArray) -> FloatArray:
    """Stacked ``A v`` for ``A (..., 3, 3)`` and ``v (..., 3)``, entry by entry."""
    fast = run("mul3", (a, 2), (v, 1))
    if fast is not None:
        return cast(FloatArray, fast)
    entries = np.broadcast_arrays(
        *(
            a[..., i, 0] * v[..., 0] + a[..., i, 1] * v[..., 1] + a[..., i, 2] * v[..., 2]
            for i in range(3)
        )
    )
    return np.stack(entries, axis=-1)


def axis_angle_from_rotation(
    rotation: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> tuple[FloatArray, float | FloatArray]:
    """Axes and angles of rotation matrices, robust at ``theta = 0`` and ``theta = pi``.

    The conversion goes through the largest-component quaternion
    (:func:`quaternion_from_rotation`), then ``theta = 2 atan2(|v|, q0)``, which
    is well conditioned everywhere, unlike ``acos((trace - 1) / 2)``.

    Parameters
    ----------
    rotation : array_like, shape (3, 3) or (..., 3, 3)
        Rotation matrices.
    atol : float
        Below this sine of the half angle the rotation is taken as the
        identity, and the axis ``(0, 0, 1)`` is returned with angle 0.

    Returns
    -------
    axis : numpy.ndarray, shape (3,) or (..., 3)
        Unit axes.
    angle : float or numpy.ndarray of shape (...)
        Angles in ``[0, pi]``.

    Examples
    --------
    >>> import numpy as np
    >>> axis, angle = axis_angle_from_rotation(np.diag([1.0, -1.0, -1.0]))
    >>> axis, round(angle, 12)
    (array([1., 0., 0.]), 3.14159265359)
    """
    return axis_angle_from_quaternion(quaternion_from_rotation(rotation), atol=atol)


def rotation_angle(rotation: ArrayLike) -> float | FloatArray:
    """The angles in ``[0, pi]`` of rotation matrices.

    Examples
    --------
    >>> import numpy as np
    >>> round(rotation_angle(rotation_from_axis_angle([0, 1, 0], -0.5)), 12)
    0.5
    """
    return axis_angle_from_rotation(rotation)[1]


# ----------------------------------------------------------------------------
# ZYZ Euler angles
# ----------------------------------------------------------------------------


def rotation_from_euler_zyz(
    alpha: float | ArrayLike, beta: float | ArrayLike, gamma: float | ArrayLike
) -> FloatArray:
    """Rotation matrices of ZYZ Euler angles: ``rot(z, alpha) rot(y, beta) rot(z, gamma)``
    (eq. 3.36); the three angles may be arrays, broadcast together.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_euler_zyz(np.pi / 2, 0.0, 0.0) @ [1, 0, 0], 12)
    array([0., 1., 0.])
    >>> rotation_from_euler_zyz([0.1, 0.2], 0.3, 0.4).shape
    (2, 3, 3)
    """
    if np.ndim(alpha) == 0 and np.ndim(beta) == 0 and np.ndim(gamma) == 0:
        a, b, g = (
            as_real(x, name=n) for x, n in ((alpha, "alpha"), (beta, "beta"), (gamma, "gamma"))
        )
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
    angles = np.broadcast_arrays(
        as_finite_array(alpha, name="alpha"),
        as_finite_array(beta, name="beta"),
        as_finite_array(gamma, name="gamma"),
    )
    ca, cb, cg = (np.cos(x) for x in angles)
    sa, sb, sg = (np.sin(x) for x in angles)
    out = np.empty((*angles[0].shape, 3, 3))
    out[..., 0, 0] = ca * cb * cg - sa * sg
    out[..., 0, 1] = -ca * cb * sg - sa * cg
    out[..., 0, 2] = ca * sb
    out[..., 1, 0] = sa * cb * cg + ca * sg
    out[..., 1, 1] = -sa * cb * sg + ca * cg
    out[..., 1, 2] = sa * sb
    out[..., 2, 0] = -sb * cg
    out[..., 2, 1] = sb * sg
    out[..., 2, 2] = cb
    return out


def _euler_zyz_stack(r: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The single-item method of :func:`euler_zyz_from_rotation`, elementwise."""
    a_s = np.arctan2(r[..., 1, 2] + 0.0, r[..., 0, 2] + 0.0)
    g_s = np.arctan2(r[..., 2, 1] + 0.0, -r[..., 2, 0] + 0.0)
    upper = r[..., 2, 2] >= 0.0
    sigma = np.where(
        upper, np.arctan2(r[..., 1, 0] - r[..., 0, 1], r[..., 1, 1] + r[..., 0, 0]), a_s + g_s
    )
    delta = np.where(
        upper,
        a_s - g_s,
        np.arctan2(-(r[..., 1, 0] + r[..., 0, 1]) + 0.0, r[..., 1, 1] - r[..., 0, 0]),
    )
    alpha = 0.5 * (sigma + delta)
    gamma = 0.5 * (sigma - delta)
    beta = np.arctan2(
        r[..., 0, 2] * np.cos(alpha) + r[..., 1, 2] * np.sin(alpha) + 0.0, r[..., 2, 2]
    )
    flip = beta < 0.0
    beta = np.where(flip, -beta, beta)
    alpha = np.where(flip, alpha + math.pi, alpha)
    gamma = np.where(flip, gamma + math.pi, gamma)
    return _wrap_array(alpha), beta, _wrap_array(gamma)


def euler_zyz_from_rotation(
    rotation: ArrayLike, *, atol: float = ROTATION_ATOL
) -> tuple[float, float, float] | tuple[FloatArray, FloatArray, FloatArray]:
    """ZYZ Euler angles of rotation matrices, uniform at ``sin(beta) = 0`` (eq. 3.38-3.48).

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
    rotation : array_like, shape (3, 3) or (..., 3, 3)
    atol : float
        Tolerance of the rotation-matrix check.

    Returns
    -------
    (alpha, beta, gamma) : tuple of float (of arrays of shape (...) for a stack)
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
    if np.ndim(rotation) > 2:
        return _euler_zyz_stack(as_rotation_stack(rotation, atol=atol))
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
    return rotation_from_quaternion(q.reshape(-1, 4)) if q.size else np.empty((0, 3, 3))


# ----------------------------------------------------------------------------
# Homogeneous transforms
# ----------------------------------------------------------------------------


def transform(
    rotation: ArrayLike, translation: ArrayLike, *, atol: float = ROTATION_ATOL
) -> FloatArray:
    """The 4x4 homogeneous transforms ``[[R, d], [0, 1]]`` of ``x -> R x + d`` (eq. 3.102).

    ``rotation`` ``(..., 3, 3)`` and ``translation`` ``(..., 3)`` broadcast.

    Examples
    --------
    >>> import numpy as np
    >>> transform(np.eye(3), [1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    >>> transform(np.eye(3), [[1, 2, 3], [4, 5, 6]]).shape
    (2, 4, 4)
    """
    if np.ndim(rotation) == 2 and np.ndim(translation) == 1:
        r = as_rotation_matrix(rotation, atol=atol)
        d = as_vector(translation, 3, name="translation")
        t = np.eye(4)
        t[:3, :3] = r
        t[:3, 3] = d
        return t
    rs = as_rotation_stack(rotation, atol=atol)
    ds = as_vector_stack(translation, 3, name="translation")
    shape = np.broadcast_shapes(rs.shape[:-2], ds.shape[:-1])
    out = np.zeros((*shape, 4, 4))
    out[..., :3, :3] = rs
    out[..., :3, 3] = ds
    out[..., 3, 3] = 1.0
    return out


def transform_parts(t: ArrayLike, *, atol: float = ROTATION_ATOL) -> tuple[FloatArray, FloatArray]:
    """Split homogeneous transforms into ``(R, d)``, checking their structure.

    Raises
    ------
    ShapeError
        If ``t`` is not 4x4 (or a stack of them).
    ValidationError
        If a last row is not ``(0, 0, 0, 1)`` or a block is not a rotation.

    Examples
    --------
    >>> import numpy as np
    >>> R, d = transform_parts(np.eye(4))
    >>> d
    array([0., 0., 0.])
    """
    if np.ndim(t) > 2:
        m = as_finite_array(t, name="transform")
        if m.shape[-2:] != (4, 4):
            raise ShapeError(
                f"Expected transform as an array of shape (..., 4, 4), got an array of shape "
                f"{m.shape}"
            )
        fast = run("transform_defects", (m, 2)) if m.size else None
        if fast is not None and float(np.max(fast[0])) <= atol:
            bad = (fast[1] > atol) | (np.abs(fast[2] - 1.0) > atol)
            if not np.any(bad):
                return m[..., :3, :3].copy(), m[..., :3, 3].copy()
        row = float(np.max(np.abs(m[..., 3, :] - [0.0, 0.0, 0.0, 1.0]))) if m.size else 0.0
        if row > atol:
            raise ValidationError(
                f"Expected transforms with last row (0, 0, 0, 1), got a deviation of {row:.3g}"
            )
        r = as_rotation_stack(m[..., :3, :3], name="transform rotation block", atol=atol)
        return r, m[..., :3, 3].copy()
    m = as_finite_array(t, name="transform", shape=(4, 4))
    w, x, y, z = m[3].tolist()
    if max(abs(w), abs(x), abs(y), abs(z - 1.0)) > atol:
        raise ValidationError(f"Expected transform with last row (0, 0, 0, 1), got {(w, x, y, z)}")
    return as_rotation_matrix(m[:3, :3], name="transform rotation block", atol=atol), m[:3, 3]


def _checked_transforms(t: ArrayLike) -> FloatArray:
    """``t`` as a float array of transforms, checked by :func:`transform_parts`."""
    m = as_finite_array(t, name="transform")
    transform_parts(m)
    return m


def _assemble(r: FloatArray, d: FloatArray) -> FloatArray:
    out = np.zeros((*np.broadcast_shapes(r.shape[:-2], d.shape[:-1]), 4, 4))
    out[..., :3, :3] = r
    out[..., :3, 3] = d
    out[..., 3, 3] = 1.0
    return out


def invert_transform(t: ArrayLike) -> FloatArray:
    """Inverses of transforms by their structure: ``[[R^T, -R^T d], [0, 1]]`` (eq. 3.108).

    Examples
    --------
    >>> import numpy as np
    >>> T = transform(rotation_from_axis_angle([0, 0, 1], 0.3), [1, 2, 3])
    >>> bool(np.allclose(invert_transform(T) @ T, np.eye(4)))
    True
    """
    r, d = transform_parts(t)
    if r.ndim == 2:
        out = np.eye(4)
        out[:3, :3] = r.T
        out[:3, 3] = -r.T @ d
        return out
    rt = np.swapaxes(r, -1, -2)
    return _assemble(rt, -_mul3(rt, d))


def compose_transforms(t2: ArrayLike, t1: ArrayLike) -> FloatArray:
    """Compositions ``T2 T1`` (``T1`` first): ``[[R2 R1, R2 d1 + d2], [0, 1]]`` (eq. 3.109).

    Examples
    --------
    >>> import numpy as np
    >>> T = compose_transforms(transform(np.eye(3), [1, 0, 0]), transform(np.eye(3), [0, 1, 0]))
    >>> T[:3, 3]
    array([1., 1., 0.])
    """
    if np.ndim(t2) > 2 or np.ndim(t1) > 2:
        a, b = _checked_transforms(t2), _checked_transforms(t1)
        fast = run("compose", (a, 2), (b, 2))
        if fast is not None:
            return cast(FloatArray, fast)
    r2, d2 = transform_parts(t2)
    r1, d1 = transform_parts(t1)
    if r1.ndim == 2 and r2.ndim == 2:
        out = np.eye(4)
        out[:3, :3] = r2 @ r1
        out[:3, 3] = r2 @ d1 + d2
        return out
    return _assemble(_mul33(r2, r1), _mul3(r2, d1) + d2)


def transform_point(t: ArrayLike, point: ArrayLike) -> FloatArray:
    """Apply homogeneous transforms to points (eq. 3.103): ``R p + d``.

    One transform and a stack of points ``(..., 3)``, a stack of transforms and
    one point, or stacks of both (broadcast).

    Examples
    --------
    >>> import numpy as np
    >>> transform_point(transform(np.eye(3), [1, 0, 0]), [0, 0, 1])
    array([1., 0., 1.])
    >>> transform_point(transform(np.eye(3), [1, 0, 0]), [[0, 0, 1], [0, 0, 2]])
    array([[1., 0., 1.],
           [1., 0., 2.]])
    """
    r, d = transform_parts(t)
    p = as_vector_stack(point, 3, name="point")
    if r.ndim == 2:
        if p.ndim == 1:
            return r @ p + d
        out: FloatArray = p @ r.T + d
        return out
    stacked: FloatArray = _mul3(r, p) + d
    return stacked
