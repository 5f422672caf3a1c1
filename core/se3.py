"""The Lie group of rigid motions: exponential coordinates, adjoints, interpolation.

Mason (2001) writes twists as ``(omega, v0)`` (eq. 3.145) and wrenches as
``(f, n0)`` (eq. 5.20-5.21); this module keeps that order. The formulas are the
standard ones of Murray, Li and Sastry, *A Mathematical Introduction to
Robotic Manipulation* (1994, "MLS"), chapter 2, and Lynch and Park, *Modern
Robotics* (2017, "LP"), chapter 3, whose twists are also ``(omega, v)``:

* ``twist_hat`` / ``twist_vee``: se(3) as 4x4 matrices ``[[ [omega], v0 ], [0, 0]]``
  (MLS eq. 2.28, LP eq. 3.71);
* ``adjoint``: the 6x6 ``Ad_T = [[R, 0], [[d] R, R]]`` (MLS eq. 2.58, LP def. 3.20),
  which maps twists *and* Mason's wrenches ``(f, n0)`` (for this pair the
  matrix is the same, so power ``f . v0 + n0 . omega`` is invariant);
* ``ad``: ``[[ [omega], 0 ], [ [v0], [omega] ]]`` (LP eq. 8.38), the Lie bracket;
* ``transform_from_twist`` / ``twist_from_transform``: the exponential map and its
  log (MLS prop. 2.8-2.9, LP prop. 3.25 and algorithm 3.1): the displacement
  of a screw motion (Chasles, theorem 2.7) and back;
* ``rotation_from_rotation_vector`` / ``rotation_vector_from_rotation``: SO(3)'s
  exponential map and log (Rodrigues, eq. 3.26; MLS eq. 2.14);
* ``screw_interpolation``: ``T0 exp(t log(T0^-1 T1))`` (screw-linear
  interpolation; LP section 9.2, Kavan et al. 2008);
* ``project_to_so3`` / ``project_to_se3``: the nearest rotation in the
  Frobenius norm, ``U diag(1, 1, det U V^T) V^T`` from the SVD (Higham 1989).

A 3-D pose has one form on input and output: the 6-vector ``(x, y, z, rx, ry, rz)``,
the position then the rotation vector (axis times angle, angle in ``[0, pi]`` on
output), as scene files and :class:`mechmanip.lcp.Simulator` take it
(``transform_from_pose`` / ``pose_from_transform``).

Every function takes one item or a stack (``(..., 6)``, ``(..., 4, 4)``,
``(..., 3)``) and checks the whole array once. The small-angle coefficients
are evaluated by their series below ``SERIES_ANGLE``, so 0, 1e-12, pi - 1e-9
and pi are all accurate to rounding.

Examples
--------
>>> import numpy as np
>>> from mechmanip.se3 import transform_from_twist, twist_from_transform
>>> xi = np.array([0, 0, 1, 0, -1, 0]) * np.pi / 2   # a quarter turn about x = 1, y = 0
>>> T = transform_from_twist(xi)
>>> np.round(T[:3, 3], 12) + 0.0
array([ 1., -1.,  0.])
>>> bool(np.allclose(twist_from_transform(T), xi, rtol=0, atol=1e-15))
True
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np

from mechmanip._spatial_kernels import run
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.quaternions import axis_angle_from_quaternion, quaternion_from_rotation
from mechmanip.rotation import cross_matrix, invert_transform, rodrigues_matrix, transform_parts
from mechmanip.tolerances import ROTATION_ATOL, SKEW_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector_stack

__all__ = [
    "ad",
    "adjoint",
    "pose_from_transform",
    "project_to_se3",
    "project_to_so3",
    "rotation_from_rotation_vector",
    "rotation_vector_from_rotation",
    "screw_interpolation",
    "transform_from_pose",
    "transform_from_twist",
    "transform_twists",
    "transform_wrenches",
    "twist_from_transform",
    "twist_hat",
    "twist_vee",
]

#: Below this angle the coefficients of the exponential and log are summed as series
#: (truncation below 1e-19 relative); above it the closed forms lose under 2 digits.
SERIES_ANGLE = 0.125


def _twists(xi: ArrayLike, name: str = "twist") -> FloatArray:
    return as_vector_stack(xi, 6, name=name)


def _assemble(r: FloatArray, d: FloatArray) -> FloatArray:
    out = np.zeros((*np.broadcast_shapes(r.shape[:-2], d.shape[:-1]), 4, 4))
    out[..., :3, :3] = r
    out[..., :3, 3] = d
    out[..., 3, 3] = 1.0
    return out


def _apply(m: FloatArray, v: FloatArray) -> FloatArray:
    """``M v`` for stacks, entry by entry."""
    fast = run("mul3", (m, 2), (v, 1))
    if fast is not None:
        return cast(FloatArray, fast)
    return np.stack(
        np.broadcast_arrays(
            *(
                m[..., i, 0] * v[..., 0] + m[..., i, 1] * v[..., 1] + m[..., i, 2] * v[..., 2]
                for i in range(3)
            )
        ),
        axis=-1,
    )


def twist_hat(xi: ArrayLike) -> FloatArray:
    """The 4x4 se(3) matrices ``[[ [omega], v0 ], [0, 0]]`` of twists ``(omega, v0)``.

    MLS eq. 2.28, LP eq. 3.71: ``twist_hat(xi) @ (p, 1)`` is the velocity
    ``v0 + omega x p`` of the body point at ``p`` (Mason eq. 3.147).

    Examples
    --------
    >>> twist_hat([0, 0, 1, 1, 0, 0]) @ [0, 1, 0, 1]
    array([0., 0., 0., 0.])
    """
    v = _twists(xi)
    out = np.zeros((*v.shape[:-1], 4, 4))
    out[..., :3, :3] = cross_matrix(v[..., :3])
    out[..., :3, 3] = v[..., 3:]
    return out


def twist_vee(m: ArrayLike, *, atol: float = SKEW_ATOL) -> FloatArray:
    """The twists ``(omega, v0)`` of se(3) matrices (the inverse of :func:`twist_hat`).

    Raises
    ------
    ShapeError
        Unless the input is ``(..., 4, 4)``.
    ValidationError
        If the rotation block is not skew-symmetric or the last row not zero (within ``atol``).

    Examples
    --------
    >>> twist_vee(twist_hat([1, 2, 3, 4, 5, 6]))
    array([1., 2., 3., 4., 5., 6.])
    """
    a = as_finite_array(m, name="se(3) matrix")
    if a.ndim < 2 or a.shape[-2:] != (4, 4):
        raise ShapeError(
            f"Expected se(3) matrix as an array of shape (4, 4) or (..., 4, 4), got {a.shape}"
        )
    w = a[..., :3, :3]
    defect = np.max(np.abs(w + np.swapaxes(w, -1, -2)), initial=0.0)
    last = np.max(np.abs(a[..., 3, :]), initial=0.0)
    if defect > atol or last > atol:
        raise ValidationError(
            "Expected se(3) matrices [[W, v], [0, 0]] with W skew-symmetric, got "
            f"max|W + W^T| = {defect:.3g} and max|last row| = {last:.3g} > atol = {atol:g}"
        )
    omega = 0.5 * np.stack(
        (w[..., 2, 1] - w[..., 1, 2], w[..., 0, 2] - w[..., 2, 0], w[..., 1, 0] - w[..., 0, 1]),
        axis=-1,
    )
    return np.concatenate((omega, a[..., :3, 3]), axis=-1)


def adjoint(t: ArrayLike) -> FloatArray:
    """The 6x6 adjoint ``Ad_T = [[R, 0], [[d] R, R]]`` of transforms ``T = (R, d)``.

    MLS eq. 2.58, LP def. 3.20. ``Ad_T xi`` is the twist ``xi`` after the
    displacement ``T`` (as :meth:`mechmanip.screws.Twist.transformed`); the same
    matrix moves Mason's wrenches ``(f, n0)``.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import transform
    >>> adjoint(transform(np.eye(3), [1, 0, 0])) @ [0, 0, 1, 0, 0, 0]
    array([ 0.,  0.,  1.,  0., -1.,  0.])
    """
    r, d = transform_parts(t)
    out = np.zeros((*r.shape[:-2], 6, 6))
    out[..., :3, :3] = r
    out[..., 3:, 3:] = r
    out[..., 3:, :3] = cross_matrix(d) @ r
    return out


def ad(xi: ArrayLike) -> FloatArray:
    """The 6x6 matrix ``ad_xi = [[ [omega], 0 ], [ [v0], [omega] ]]`` of twists (LP eq. 8.38).

    ``ad_xi1 xi2`` is the Lie bracket ``[xi1, xi2]``, the twist of
    ``hat(xi1) hat(xi2) - hat(xi2) hat(xi1)``; ``d/dt Ad_exp(t xi) = ad_xi`` at 0.

    Examples
    --------
    >>> ad([0, 0, 1, 0, 0, 0]) @ [1, 0, 0, 0, 0, 0]
    array([0., 1., 0., 0., 0., 0.])
    """
    v = _twists(xi)
    w = cross_matrix(v[..., :3])
    out = np.zeros((*v.shape[:-1], 6, 6))
    out[..., :3, :3] = w
    out[..., 3:, 3:] = w
    out[..., 3:, :3] = cross_matrix(v[..., 3:])
    return out


def _exp_coefficients(theta: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``sin t / t``, ``(1 - cos t) / t^2``, ``(t - sin t) / t^3``, accurate for every ``t >= 0``.

    The first two are computed as ``sin t / t`` and ``(sin(t/2) / (t/2))^2 / 2``,
    exact to rounding for ``t > 0``; the third cancels, and is summed as its
    series below :data:`SERIES_ANGLE`.
    """
    zero = theta == 0.0
    safe = np.where(zero, 1.0, theta)
    a = np.where(zero, 1.0, np.sin(safe) / safe)
    half = np.sin(0.5 * safe) / (0.5 * safe)
    b = np.where(zero, 0.5, 0.5 * half * half)
    t2 = theta * theta
    series = (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0 * (1.0 - t2 / 110.0)))) / 6.0
    c = np.where(theta < SERIES_ANGLE, series, (safe - np.sin(safe)) / (safe * safe * safe))
    return a, b, c


def rotation_from_rotation_vector(v: ArrayLike) -> FloatArray:
    """Rotation matrices ``exp([v]) = rot(v / |v|, |v|)`` of rotation vectors (eq. 3.26).

    ``R = I + (sin t / t) [v] + ((1 - cos t) / t^2) [v]^2`` with ``t = |v|``
    (MLS eq. 2.14), both coefficients by series near 0; ``v = 0`` is the identity.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_from_rotation_vector([0, 0, np.pi / 2]) @ [1, 0, 0], 12) + 0.0
    array([0., 1., 0.])
    """
    w = as_vector_stack(v, 3, name="rotation vector")
    if w.ndim == 1:
        x, y, z = (float(c) for c in w)
        t = math.sqrt(x * x + y * y + z * z)
        a, b = (
            (1.0, 0.5)
            if t == 0.0
            else (math.sin(t) / t, 0.5 * (math.sin(0.5 * t) / (0.5 * t)) ** 2)
        )
        bx, by, bz, ax, ay, az = b * x, b * y, b * z, a * x, a * y, a * z
        return np.array(
            [
                [1.0 - (by * y + bz * z), bx * y - az, bx * z + ay],
                [bx * y + az, 1.0 - (bx * x + bz * z), by * z - ax],
                [bx * z - ay, by * z + ax, 1.0 - (bx * x + by * y)],
            ]
        )
    a_s, b_s, _ = _exp_coefficients(_norm3(w))
    return rodrigues_matrix(w, a_s, b_s)


def _norm3(w: FloatArray) -> FloatArray:
    out: FloatArray = np.sqrt(w[..., 0] * w[..., 0] + w[..., 1] * w[..., 1] + w[..., 2] * w[..., 2])
    return out


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a x b`` for stacks, entry by entry."""
    return np.stack(
        np.broadcast_arrays(
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ),
        axis=-1,
    )


def rotation_vector_from_rotation(
    rotation: ArrayLike, *, atol: float = ROTATION_ATOL
) -> FloatArray:
    """Rotation vectors ``theta n`` (``theta`` in ``[0, pi]``) of rotation matrices, the SO(3) log.

    Through the largest-component quaternion and ``theta = 2 atan2(|q_v|, q0)``,
    ``theta n = 2 atan2(|q_v|, q0) q_v / |q_v|``, accurate at 0 and at pi (where
    ``acos((tr R - 1) / 2)`` loses half the digits). At pi both ``n`` and ``-n``
    are right; the one of the quaternion with ``q0 >= 0`` is returned.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(rotation_vector_from_rotation(np.diag([-1.0, 1.0, -1.0])), 12) + 0.0
    array([0.        , 3.14159265, 0.        ])
    """
    q = quaternion_from_rotation(rotation, atol=atol)
    axis, angle = axis_angle_from_quaternion(q, atol=0.0)
    out: FloatArray = axis * np.asarray(angle)[..., None]
    return out


def transform_from_twist(xi: ArrayLike, theta: float | ArrayLike = 1.0) -> FloatArray:
    """The displacement ``exp(hat(xi) theta)`` of twists ``xi = (omega, v0)``: a screw motion.

    MLS prop. 2.8, LP prop. 3.25, with ``omega`` not necessarily unit: for
    ``t = |omega| theta``, ``R = exp([omega theta])`` and
    ``d = (I theta + ((1 - cos t)/t^2) [omega theta] theta + ((t - sin t)/t^3)
    [omega theta]^2 theta) v0``; ``omega = 0`` is the translation ``v0 theta``.
    The inverse of :func:`twist_from_transform` and of
    :meth:`mechmanip.screws.ScrewMotion.twist_coordinates` (Chasles, theorem 2.7).

    Parameters
    ----------
    xi : array_like, shape (6,) or (..., 6)
    theta : float or array_like, shape (...)
        Magnitudes (time or angle) multiplying the twists.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(transform_from_twist([0, 0, 1, 0, 0, 1], np.pi)[:3, 3], 12)
    array([0.        , 0.        , 3.14159265])
    """
    v = _twists(xi) * as_finite_array(theta, name="theta")[..., None]
    w, v0 = v[..., :3], v[..., 3:]
    a, b, c = _exp_coefficients(_norm3(w))
    wv = _cross(w, v0)
    d = v0 + b[..., None] * wv + c[..., None] * _cross(w, wv)
    return _assemble(rodrigues_matrix(w, a, b), d)


def twist_from_transform(t: ArrayLike, *, atol: float = ROTATION_ATOL) -> FloatArray:
    """The twists ``xi`` with ``exp(hat(xi)) = T``: the SE(3) log (MLS prop. 2.9, LP alg. 3.1).

    ``omega = theta n`` is the rotation vector (angle in ``[0, pi]``) and
    ``v0 = (I - [omega]/2 + D [omega]^2) d`` with ``D = (1 - (t/2) cot(t/2)) / t^2``,
    by series near 0; at ``t = pi`` ``D = 1/pi^2`` (no singularity below ``2 pi``).
    The same numbers as :meth:`ScrewMotion.twist_coordinates` of
    :func:`mechmanip.screws.screw_from_displacement`, for stacks at once.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import transform
    >>> twist_from_transform(transform(np.eye(3), [1, 2, 3]))
    array([0., 0., 0., 1., 2., 3.])
    """
    r, d = transform_parts(t, atol=atol)
    w = rotation_vector_from_rotation(r, atol=atol)
    theta = _norm3(w)
    t2 = theta * theta
    small = theta < SERIES_ANGLE
    safe = np.where(small, 1.0, theta)
    closed = (1.0 - 0.5 * safe / np.tan(0.5 * safe)) / (safe * safe)
    series = 1.0 / 12.0 + t2 / 720.0 * (1.0 + t2 / 42.0 * (1.0 + t2 / 40.0 * (1.0 + t2 / 39.6)))
    coefficient = np.where(small, series, closed)
    wd = _cross(w, d)
    v0 = d - 0.5 * wd + coefficient[..., None] * _cross(w, wd)
    return np.concatenate((w, v0), axis=-1)


def transform_twists(t: ArrayLike, xi: ArrayLike) -> FloatArray:
    """Twists ``(omega, v0)`` after displacements ``T``: ``Ad_T xi`` (MLS eq. 2.58).

    ``omega' = R omega``, ``v0' = R v0 + d x (R omega)``; one transform and
    many twists, many transforms and one twist, or both broadcast. Power with
    :func:`transform_wrenches` of the same ``T`` is unchanged.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import transform
    >>> transform_twists(transform(np.eye(3), [1, 0, 0]), [[0, 0, 1, 0, 0, 0]]) + 0.0
    array([[ 0.,  0.,  1.,  0., -1.,  0.]])
    """
    r, d = transform_parts(t)
    v = _twists(xi)
    w = _apply(r, v[..., :3])
    return np.concatenate((w, _apply(r, v[..., 3:]) + _cross(d, w)), axis=-1)


def transform_wrenches(t: ArrayLike, wrench: ArrayLike) -> FloatArray:
    """Wrenches ``(f, n0)`` after displacements ``T``: ``f' = R f``, ``n0' = R n0 + d x R f``.

    Mason's wrench order ``(f, n0)`` transforms by the same matrix as twists
    (:func:`adjoint`), so this is :func:`transform_twists` applied to wrenches.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import transform
    >>> transform_wrenches(transform(np.eye(3), [0, 1, 0]), [1, 0, 0, 0, 0, 0]) + 0.0
    array([ 1.,  0.,  0.,  0.,  0., -1.])
    """
    return transform_twists(t, as_vector_stack(wrench, 6, name="wrench"))


def screw_interpolation(t0: ArrayLike, t1: ArrayLike, s: float | ArrayLike) -> FloatArray:
    """Screw-linear interpolation ``T0 exp(s log(T0^-1 T1))`` from ``T0`` (s = 0) to ``T1`` (s = 1).

    The body moves along the single screw motion (Chasles, theorem 2.7) taking
    ``T0`` to ``T1``, rotating and translating uniformly in ``s`` (LP section
    9.2; Kavan et al. 2008, "ScLERP"). Its rotation is :func:`slerp
    <mechmanip.quaternions.slerp>` of the two rotations.

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.rotation import rotation_from_axis_angle, transform
    >>> T1 = transform(rotation_from_axis_angle([0, 0, 1], np.pi), [2, 0, 0])
    >>> np.round(screw_interpolation(np.eye(4), T1, 0.5)[:3, 3], 12) + 0.0   # a quarter turn
    array([ 1., -1.,  0.])
    """
    inv0 = invert_transform(t0)
    r0, d0 = transform_parts(t0)
    ri, di = transform_parts(inv0)
    r1, d1 = transform_parts(t1)
    relative = _assemble(ri @ r1, _apply(ri, d1) + di)
    step = transform_from_twist(twist_from_transform(relative), s)
    return _assemble(r0 @ step[..., :3, :3], _apply(r0, step[..., :3, 3]) + d0)


def project_to_so3(m: ArrayLike) -> FloatArray:
    """The rotations nearest to ``3 x 3`` matrices in the Frobenius norm (Higham 1989).

    ``U diag(1, 1, det(U V^T)) V^T`` from the SVD ``M = U S V^T``: the
    orthonormal polar factor, with the sign fixed so that ``det = +1``. Use it to
    re-orthonormalise drifted or ``float32`` data before the checked functions.

    Raises
    ------
    ValidationError
        For a matrix of rank below 2, whose nearest rotation is not unique.

    Examples
    --------
    >>> import numpy as np
    >>> R = project_to_so3(np.float32([[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1]]))
    >>> float(np.abs(R.T @ R - np.eye(3)).max()) < 1e-15
    True
    """
    a = as_finite_array(m, name="matrix")
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise ShapeError(f"Expected matrix as an array of shape (..., 3, 3), got {a.shape}")
    u, sv, vt = np.linalg.svd(a)
    if np.any(sv[..., 1] <= ROTATION_ATOL * np.maximum(sv[..., 0], np.finfo(float).tiny)):
        raise ValidationError(
            "Expected a matrix of rank >= 2 to project onto SO(3), got a nearly singular one"
        )
    sign = np.sign(np.linalg.det(u @ vt))
    u[..., :, 2] *= np.where(sign == 0.0, 1.0, sign)[..., None]
    out: FloatArray = u @ vt
    return out


def project_to_se3(t: ArrayLike) -> FloatArray:
    """The nearest rigid transforms: the rotation block by :func:`project_to_so3`, the last
    row set to ``(0, 0, 0, 1)``, the translation kept.

    Examples
    --------
    >>> import numpy as np
    >>> T = np.eye(4, dtype=np.float32); T[0, 1] = 1e-4; T[:3, 3] = 1, 2, 3
    >>> bool(np.allclose(project_to_se3(T)[:3, 3], [1, 2, 3]))
    True
    """
    a = as_finite_array(t, name="transform")
    if a.ndim < 2 or a.shape[-2:] != (4, 4):
        raise ShapeError(f"Expected transform as an array of shape (..., 4, 4), got {a.shape}")
    return _assemble(project_to_so3(a[..., :3, :3]), a[..., :3, 3])


def transform_from_pose(pose: ArrayLike) -> FloatArray:
    """The 4x4 transforms of 3-D poses ``(x, y, z, rx, ry, rz)``: position, rotation vector.

    Examples
    --------
    >>> import numpy as np
    >>> T = transform_from_pose([1, 2, 3, 0, 0, np.pi / 2])
    >>> np.round(T[:3, :], 12) + 0.0
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0.,  0.,  2.],
           [ 0.,  0.,  1.,  3.]])
    """
    p = as_vector_stack(pose, 6, name="pose")
    return _assemble(rotation_from_rotation_vector(p[..., 3:]), p[..., :3])


def pose_from_transform(t: ArrayLike, *, atol: float = ROTATION_ATOL) -> FloatArray:
    """The poses ``(x, y, z, rx, ry, rz)`` of 4x4 transforms (rotation angle in ``[0, pi]``).

    The inverse of :func:`transform_from_pose` (for rotation vectors of norm
    below pi; a half turn comes back as one of its two equal vectors).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(pose_from_transform(transform_from_pose([1, 2, 3, 0.1, 0.2, 0.3])), 12)
    array([1. , 2. , 3. , 0.1, 0.2, 0.3])
    """
    r, d = transform_parts(t, atol=atol)
    return np.concatenate((d, rotation_vector_from_rotation(r, atol=atol)), axis=-1)
