"""Unit quaternions of rotations, one at a time or in stacks (Mason 2001, section 3.1.4).

Conventions
-----------
* Quaternions are scalar-first ``(q0, q1, q2, q3)`` with
  ``q = cos(theta/2) + sin(theta/2) n`` (eq. 3.64); ``q`` and ``-q`` give the
  same rotation; every function here that returns a rotation's quaternion
  picks ``q0 >= 0`` (the products and conjugates return what the algebra gives).
* Every function accepts one quaternion ``(4,)`` or a stack ``(..., 4)``
  (rotation matrices ``(..., 3, 3)``, points ``(..., 3)``, angles ``(...)``),
  broadcasting the leading axes, and checks the whole array once. One item in
  gives exactly the result of the single-item formula; a stack gives the same
  numbers item by item to rounding.

:mod:`mechmanip.rotation` re-exports these functions.

Examples
--------
>>> import numpy as np
>>> from mechmanip.quaternions import quaternion_from_axis_angle, quaternion_rotate
>>> q = quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
>>> np.round(quaternion_rotate(q, [[1, 0, 0], [0, 1, 0]]), 12) + 0.0
array([[ 0.,  1.,  0.],
       [-1.,  0.,  0.]])
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np

from mechmanip._spatial_kernels import run
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL, ROTATION_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_real,
    as_rotation_matrix,
    as_rotation_stack,
    as_unit_vector,
    as_unit_vector_stack,
    as_vector_stack,
)

__all__ = [
    "axis_angle_from_quaternion",
    "quaternion_angle",
    "quaternion_conjugate",
    "quaternion_distance",
    "quaternion_from_axis_angle",
    "quaternion_from_rotation",
    "quaternion_inverse",
    "quaternion_multiply",
    "quaternion_rotate",
    "rotation_from_quaternion",
    "slerp",
]


def _stack(q: ArrayLike, name: str) -> FloatArray:
    return as_vector_stack(q, 4, name=name)


def _unit_stack(q: ArrayLike, name: str, atol: float) -> FloatArray:
    if (isinstance(q, np.ndarray) and q.ndim == 1) or (isinstance(q, list | tuple) and len(q) == 4):
        try:
            return as_unit_vector(q, 4, name=name, atol=atol)
        except ShapeError:  # e.g. a list of four quaternions: the stack check says what is wrong
            pass
    return as_unit_vector_stack(q, 4, name=name, atol=atol)


def _positive_scalar(q: FloatArray) -> FloatArray:
    """``q`` or ``-q``, whichever has ``q0 >= 0``."""
    out: FloatArray = np.where(q[..., :1] < 0.0, -q, q)
    return out


def _multiply(a: FloatArray, b: FloatArray) -> FloatArray:
    p0, pv = a[..., :1], a[..., 1:]
    q0, qv = b[..., :1], b[..., 1:]
    scalar = p0 * q0 - np.einsum("...i,...i->...", pv, qv)[..., None]
    return np.concatenate((scalar, p0 * qv + q0 * pv + np.cross(pv, qv)), axis=-1)


def quaternion_multiply(p: ArrayLike, q: ArrayLike) -> FloatArray:
    """Quaternion product ``p q`` (eq. 3.53-3.54, 3.60), of single quaternions or stacks.

    ``pq = (p0 q0 - p.q, p0 q + q0 p + p x q)`` in scalar-first order.

    Examples
    --------
    >>> quaternion_multiply([0, 1, 0, 0], [0, 0, 1, 0])   # i j = k
    array([0., 0., 0., 1.])
    >>> quaternion_multiply([[0, 1, 0, 0], [1, 0, 0, 0]], [0, 0, 1, 0])
    array([[0., 0., 0., 1.],
           [0., 0., 1., 0.]])
    """
    a = _stack(p, "p")
    b = _stack(q, "q")
    if a.ndim > 1 or b.ndim > 1:
        return _multiply(a, b)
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
    a = _stack(q, "q")
    a[..., 1:] *= -1.0
    return a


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
    a = _stack(q, "q")
    n2 = np.einsum("...i,...i->...", a, a)
    if np.any(n2 == 0.0):
        raise ValidationError(
            "Expected a non-zero quaternion, got (0, 0, 0, 0), which has no inverse"
        )
    out: FloatArray = quaternion_conjugate(a) / n2[..., None]
    return out


def quaternion_from_axis_angle(
    axis: ArrayLike, angle: float | ArrayLike, *, atol: float = UNIT_ATOL
) -> FloatArray:
    """Unit quaternion ``cos(theta/2) + sin(theta/2) n`` (eq. 3.64), with ``q0 >= 0``.

    For ``|theta| > pi`` the formula gives ``q0 < 0``; the quaternion of the
    same rotation with ``q0 >= 0``, its negative, is returned.

    Parameters
    ----------
    axis : array_like, shape (3,) or (..., 3)
        Unit axes (checked, not normalised).
    angle : float or array_like, shape (...)
        Angles in radians, broadcast against the axes' leading shape.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_axis_angle([0, 0, 1], np.pi), 12)
    array([0., 0., 0., 1.])
    >>> np.round(quaternion_from_axis_angle([0, 0, 1], 4.0), 3) + 0.0
    array([ 0.416,  0.   ,  0.   , -0.909])
    """
    if np.ndim(axis) == 1 and np.ndim(angle) == 0:
        n = as_unit_vector(axis, 3, name="axis", atol=atol)
        half = 0.5 * as_real(angle, name="angle")
        c, s = math.cos(half), math.sin(half)
        if c < 0.0:
            c, s = -c, -s
        return np.concatenate(([c], s * n))
    ns = as_unit_vector_stack(axis, 3, name="axis", atol=atol)
    halves = 0.5 * as_finite_array(angle, name="angle")[..., None]
    q = np.concatenate((np.cos(halves) + 0.0 * ns[..., :1], np.sin(halves) * ns), axis=-1)
    return _positive_scalar(q)


def quaternion_rotate(q: ArrayLike, point: ArrayLike, *, atol: float = UNIT_ATOL) -> FloatArray:
    """Rotate points by unit quaternions: the vector part of ``q x q*`` (eq. 3.66-3.72).

    Examples
    --------
    >>> import numpy as np
    >>> q = quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.round(quaternion_rotate(q, [1, 0, 0]), 12)
    array([0., 1., 0.])
    """
    u = _unit_stack(q, "q", atol)
    x = as_vector_stack(point, 3, name="point")
    if u.ndim > 1 or x.ndim > 1:
        fast = run("quaternion_rotate", (u, 1), (x, 1))
        if fast is not None:
            return cast(FloatArray, fast)
        q0, v = u[..., :1], u[..., 1:]
        t2 = 2.0 * np.cross(v, x)
        stacked: FloatArray = x + q0 * t2 + np.cross(v, t2)
        return stacked
    q0, a, b, c = u
    x0, x1, x2 = x
    # Expanded product: x + 2 q0 (v x x) + 2 v x (v x x).
    t0, t1, t2 = 2.0 * (b * x2 - c * x1), 2.0 * (c * x0 - a * x2), 2.0 * (a * x1 - b * x0)
    return np.array(
        [
            x0 + q0 * t0 + (b * t2 - c * t1),
            x1 + q0 * t1 + (c * t0 - a * t2),
            x2 + q0 * t2 + (a * t1 - b * t0),
        ]
    )


def rotation_from_quaternion(q: ArrayLike, *, atol: float = UNIT_ATOL) -> FloatArray:
    """Rotation matrices of unit quaternions (eq. 3.88), shape ``(..., 3, 3)``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_quaternion([0, 1, 0, 0]), 12)
    array([[ 1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0., -1.]])
    """
    u = _unit_stack(q, "q", atol)
    if u.ndim == 1:
        q0, q1, q2, q3 = u.tolist()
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
    fast = run("quaternion_matrix", (u, 1))
    if fast is not None:
        return cast(FloatArray, fast)
    q0, q1, q2, q3 = (np.ascontiguousarray(u[..., i]) for i in range(4))
    s00, s11, s22, s33 = q0 * q0, q1 * q1, q2 * q2, q3 * q3
    x01, x02, x03 = q0 * q1, q0 * q2, q0 * q3
    x12, x13, x23 = q1 * q2, q1 * q3, q2 * q3
    entries = (
        s00 + s11 - s22 - s33,
        2 * (x12 - x03),
        2 * (x13 + x02),
        2 * (x12 + x03),
        s00 - s11 + s22 - s33,
        2 * (x23 - x01),
        2 * (x13 - x02),
        2 * (x23 + x01),
        s00 - s11 - s22 + s33,
    )
    return np.stack(entries, axis=-1).reshape((*u.shape[:-1], 3, 3))


def _quaternions_of_matrices(r: FloatArray) -> FloatArray:
    """The largest-component method on a stack ``(..., 3, 3)`` of checked rotations."""
    r00, r11, r22 = r[..., 0, 0], r[..., 1, 1], r[..., 2, 2]
    sq = (
        1.0 + r00 + r11 + r22,
        1.0 + r00 - r11 - r22,
        1.0 - r00 + r11 - r22,
        1.0 - r00 - r11 + r22,
    )
    d0 = r[..., 2, 1] - r[..., 1, 2]
    d1 = r[..., 0, 2] - r[..., 2, 0]
    d2 = r[..., 1, 0] - r[..., 0, 1]
    s01 = r[..., 0, 1] + r[..., 1, 0]
    s02 = r[..., 0, 2] + r[..., 2, 0]
    s12 = r[..., 1, 2] + r[..., 2, 1]
    k = np.argmax(np.stack(sq), axis=0)
    # with k the largest, 4 qk q_i is sq[k] for i = k and a sum or difference otherwise
    f = 0.5 / np.sqrt(np.choose(k, sq))
    q0 = np.choose(k, (sq[0], d0, d1, d2)) * f
    sign = np.where(q0 < 0.0, -1.0, 1.0)
    f = f * sign
    q = np.stack(
        (
            q0 * sign,
            np.choose(k, (d0, sq[1], s01, s02)) * f,
            np.choose(k, (d1, s01, sq[2], s12)) * f,
            np.choose(k, (d2, s02, s12, sq[3])) * f,
        ),
        axis=-1,
    )
    norm = np.sqrt(np.einsum("...i,...i->...", q, q))
    out: FloatArray = q / norm[..., None]
    return out


def quaternion_from_rotation(rotation: ArrayLike, *, atol: float = ROTATION_ATOL) -> FloatArray:
    """Unit quaternions of rotation matrices by the largest-component method (eq. 3.89-3.98).

    Each of ``4 q_i^2`` is a combination of diagonal entries; the largest is
    computed from the diagonal and the other three from off-diagonal sums and
    differences divided by it, so no division by a small number occurs.

    Parameters
    ----------
    rotation : array_like, shape (3, 3) or (..., 3, 3)
        Rotation matrices (checked with tolerance ``atol``).

    Returns
    -------
    numpy.ndarray, shape (4,) or (..., 4)
        Scalar-first unit quaternions with ``q0 >= 0``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_rotation(np.diag([-1.0, -1.0, 1.0])), 12)
    array([0., 0., 0., 1.])
    """
    if np.ndim(rotation) > 2:
        return _quaternions_of_matrices(as_rotation_stack(rotation, atol=atol))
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


def _axis_angle_of_units(u: FloatArray, atol: float) -> tuple[FloatArray, FloatArray]:
    v = u[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(s, np.abs(u[..., 0]))
    sign = np.where(u[..., 0] >= 0.0, 1.0, -1.0)
    small = s <= atol
    axis = sign[..., None] * v / np.where(small, 1.0, s)[..., None]
    axis[small] = (0.0, 0.0, 1.0)
    return axis, np.where(small, 0.0, angle)


def axis_angle_from_quaternion(
    q: ArrayLike, *, atol: float = GEOMETRY_ATOL, unit_atol: float = UNIT_ATOL
) -> tuple[FloatArray, float | FloatArray]:
    """Axis and angle in ``[0, pi]`` of unit quaternions (eq. 3.64 inverted).

    ``theta = 2 atan2(|v|, |q0|)`` and ``n = sign(q0) v / |v|``: no arc cosine,
    so the angle is accurate to rounding at 0 and at pi alike.

    Parameters
    ----------
    q : array_like, shape (4,) or (..., 4)
    atol : float
        Below this ``|v| = sin(theta/2)`` the rotation is the identity, returned
        as axis ``(0, 0, 1)`` and angle 0.
    unit_atol : float
        Tolerance of the ``|q| = 1`` check.

    Returns
    -------
    axis : numpy.ndarray, shape (3,) or (..., 3)
    angle : float or numpy.ndarray of shape (...)

    Examples
    --------
    >>> axis, angle = axis_angle_from_quaternion([0, 0, -1, 0])
    >>> axis, round(angle, 12)
    (array([ 0., -1.,  0.]), 3.14159265359)
    """
    u = _unit_stack(q, "q", unit_atol)
    if u.ndim == 1:
        v = u[1:]
        s = math.sqrt(float(v @ v))
        if s <= atol:
            return np.array([0.0, 0.0, 1.0]), 0.0
        angle = 2.0 * math.atan2(s, abs(float(u[0])))
        return (v / s if u[0] >= 0.0 else -v / s), angle
    return _axis_angle_of_units(u, atol)


def quaternion_angle(q: ArrayLike, *, atol: float = UNIT_ATOL) -> float | FloatArray:
    """Rotation angle in ``[0, pi]`` of unit quaternions: ``2 atan2(|v|, |q0|)``.

    Examples
    --------
    >>> import numpy as np
    >>> round(quaternion_angle(quaternion_from_axis_angle([1, 0, 0], 3.0)), 12)
    3.0
    """
    u = _unit_stack(q, "q", atol)
    if u.ndim == 1:
        return 2.0 * math.atan2(float(np.linalg.norm(u[1:])), abs(float(u[0])))
    out: FloatArray = 2.0 * np.arctan2(np.linalg.norm(u[..., 1:], axis=-1), np.abs(u[..., 0]))
    return out


def quaternion_distance(
    p: ArrayLike, q: ArrayLike, *, atol: float = UNIT_ATOL
) -> float | FloatArray:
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
    a = _unit_stack(p, "p", atol)
    b = _unit_stack(q, "q", atol)
    # the product of two unit quaternions is unit to rounding: check it loosely
    return quaternion_angle(quaternion_multiply(quaternion_conjugate(a), b), atol=1e3 * atol)


def slerp(
    p: ArrayLike, q: ArrayLike, t: float | ArrayLike, *, atol: float = UNIT_ATOL
) -> FloatArray:
    """Spherical linear interpolation from rotation ``p`` (``t = 0``) to ``q`` (``t = 1``).

    Shoemake (1985): ``slerp(p, q, t) = p (p* q)^t``, along the shorter arc
    (``q`` is negated when ``p . q < 0``, the same rotation). The power is
    taken through the axis and half angle of ``r = p* q``,
    ``r^t = (cos(t phi/2), sin(t phi/2) n)`` with ``phi = 2 atan2(|r_v|, r0)``,
    so the result is exact at ``t = 0`` and accurate for nearly equal
    rotations, where the textbook ``sin((1-t) phi) / sin(phi)`` weights divide
    0 by 0. Rotations half a turn apart (``p . q = 0``) have two shortest
    arcs; the one toward the given ``q`` is taken. Returned with ``q0 >= 0``.

    Parameters
    ----------
    p, q : array_like, shape (4,) or (..., 4)
        Unit quaternions.
    t : float or array_like, shape (...)
        Interpolation parameters (values outside ``[0, 1]`` extrapolate).

    Examples
    --------
    >>> import numpy as np
    >>> a = quaternion_from_axis_angle([0, 0, 1], 0.0)
    >>> b = quaternion_from_axis_angle([0, 0, 1], 1.0)
    >>> bool(np.allclose(slerp(a, b, 0.25), quaternion_from_axis_angle([0, 0, 1], 0.25)))
    True
    """
    a = _unit_stack(p, "p", atol)
    b = _unit_stack(q, "q", atol)
    s = as_finite_array(t, name="t")[..., None]
    r = _positive_scalar(_multiply(quaternion_conjugate(a), b))
    v = r[..., 1:]
    sin_half = np.linalg.norm(v, axis=-1, keepdims=True)
    half = np.arctan2(sin_half, r[..., :1])
    n = v / np.where(sin_half == 0.0, 1.0, sin_half)
    power = np.concatenate((np.cos(s * half), np.sin(s * half) * n), axis=-1)
    out = _positive_scalar(_multiply(a, power))
    if out.ndim == 1:
        out = np.asarray(out, dtype=np.float64)
    return out
