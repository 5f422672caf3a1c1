"""Loops over stacks of 3x3 matrices, compiled with numba on first use.

NumPy's elementwise passes over 10,000 items cost more than the arithmetic
(each entry of a 3x3 product is its own pass, and stacked ``matmul`` is slow for
3x3); these kernels do one pass. They take contiguous ``(n, ...)`` float64
arrays of one length ``n`` and return new arrays. Without numba,
:func:`kernel` returns ``None`` and the callers use their NumPy forms.

Examples
--------
>>> import numpy as np
>>> k = kernel("mul33")
>>> k is None or bool(np.array_equal(k(np.eye(3)[None], np.eye(3)[None]), np.eye(3)[None]))
True
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = ["kernel", "run"]


def rodrigues(w: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``I + a [w] + b [w]^2`` for rows ``w``."""
    n = w.shape[0]
    out = np.empty((n, 3, 3))
    for i in range(n):
        x, y, z = w[i, 0], w[i, 1], w[i, 2]
        ai, bi = a[i], b[i]
        bx, by, bz = bi * x, bi * y, bi * z
        out[i, 0, 0] = 1.0 - (by * y + bz * z)
        out[i, 0, 1] = bx * y - ai * z
        out[i, 0, 2] = bx * z + ai * y
        out[i, 1, 0] = bx * y + ai * z
        out[i, 1, 1] = 1.0 - (bx * x + bz * z)
        out[i, 1, 2] = by * z - ai * x
        out[i, 2, 0] = bx * z - ai * y
        out[i, 2, 1] = by * z + ai * x
        out[i, 2, 2] = 1.0 - (bx * x + by * y)
    return out


def quaternion_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices of unit quaternion rows (Mason eq. 3.88)."""
    n = q.shape[0]
    out = np.empty((n, 3, 3))
    for i in range(n):
        q0, q1, q2, q3 = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        out[i, 0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
        out[i, 0, 1] = 2 * (q1 * q2 - q0 * q3)
        out[i, 0, 2] = 2 * (q1 * q3 + q0 * q2)
        out[i, 1, 0] = 2 * (q1 * q2 + q0 * q3)
        out[i, 1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
        out[i, 1, 2] = 2 * (q2 * q3 - q0 * q1)
        out[i, 2, 0] = 2 * (q1 * q3 - q0 * q2)
        out[i, 2, 1] = 2 * (q2 * q3 + q0 * q1)
        out[i, 2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    return out


def quaternion_rotate(q: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``x + 2 q0 (v x x) + 2 v x (v x x)`` for rows of unit quaternions and points."""
    n = q.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        q0, a, b, c = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        x0, x1, x2 = x[i, 0], x[i, 1], x[i, 2]
        t0 = 2.0 * (b * x2 - c * x1)
        t1 = 2.0 * (c * x0 - a * x2)
        t2 = 2.0 * (a * x1 - b * x0)
        out[i, 0] = x0 + q0 * t0 + (b * t2 - c * t1)
        out[i, 1] = x1 + q0 * t1 + (c * t0 - a * t2)
        out[i, 2] = x2 + q0 * t2 + (a * t1 - b * t0)
    return out


def mul33(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Products of rows of 3x3 matrices."""
    n = a.shape[0]
    out = np.empty((n, 3, 3))
    for i in range(n):
        for r in range(3):
            for c in range(3):
                out[i, r, c] = (
                    a[i, r, 0] * b[i, 0, c] + a[i, r, 1] * b[i, 1, c] + a[i, r, 2] * b[i, 2, c]
                )
    return out


def mul3(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``A v`` for rows of 3x3 matrices and 3-vectors."""
    n = a.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        for r in range(3):
            out[i, r] = a[i, r, 0] * v[i, 0] + a[i, r, 1] * v[i, 1] + a[i, r, 2] * v[i, 2]
    return out


def rotation_defects(r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``max|R^T R - I|`` and ``det R`` of rows of 3x3 matrices."""
    n = r.shape[0]
    err = np.empty(n)
    det = np.empty(n)
    for i in range(n):
        a, b, c = r[i, 0, 0], r[i, 0, 1], r[i, 0, 2]
        d, e, f = r[i, 1, 0], r[i, 1, 1], r[i, 1, 2]
        g, h, k = r[i, 2, 0], r[i, 2, 1], r[i, 2, 2]
        m = abs(a * a + d * d + g * g - 1.0)
        m = max(m, abs(b * b + e * e + h * h - 1.0))
        m = max(m, abs(c * c + f * f + k * k - 1.0))
        m = max(m, abs(a * b + d * e + g * h))
        m = max(m, abs(a * c + d * f + g * k))
        m = max(m, abs(b * c + e * f + h * k))
        err[i] = m
        det[i] = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)
    return err, det


def unit_rows(x: np.ndarray, atol: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows rescaled to norm 1, and ``(index, norm)`` of the first row off by more than ``atol``
    (index -1 when none is)."""
    n, m = x.shape
    out = np.empty((n, m))
    bad = np.array([-1.0, 1.0])
    tol = atol[0]
    for i in range(n):
        s = 0.0
        for j in range(m):
            s += x[i, j] * x[i, j]
        norm = np.sqrt(s)
        if abs(norm - 1.0) > tol and bad[0] < 0.0:
            bad[0] = i
            bad[1] = norm
        for j in range(m):
            out[i, j] = x[i, j] / norm
    return out, bad


def compose(t2: np.ndarray, t1: np.ndarray) -> np.ndarray:
    """``T2 T1`` for rows of rigid 4x4 transforms (the last rows taken as (0, 0, 0, 1))."""
    n = t1.shape[0]
    out = np.zeros((n, 4, 4))
    for i in range(n):
        for r in range(3):
            for c in range(4):
                out[i, r, c] = (
                    t2[i, r, 0] * t1[i, 0, c]
                    + t2[i, r, 1] * t1[i, 1, c]
                    + t2[i, r, 2] * t1[i, 2, c]
                )
            out[i, r, 3] += t2[i, r, 3]
        out[i, 3, 3] = 1.0
    return out


def transform_defects(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per row of 4x4 matrices: ``max|last row - (0, 0, 0, 1)|``, ``max|R^T R - I|``, ``det R``."""
    n = t.shape[0]
    row = np.empty(n)
    err = np.empty(n)
    det = np.empty(n)
    for i in range(n):
        row[i] = max(abs(t[i, 3, 0]), abs(t[i, 3, 1]), abs(t[i, 3, 2]), abs(t[i, 3, 3] - 1.0))
        a, b, c = t[i, 0, 0], t[i, 0, 1], t[i, 0, 2]
        d, e, f = t[i, 1, 0], t[i, 1, 1], t[i, 1, 2]
        g, h, k = t[i, 2, 0], t[i, 2, 1], t[i, 2, 2]
        m = abs(a * a + d * d + g * g - 1.0)
        m = max(m, abs(b * b + e * e + h * h - 1.0))
        m = max(m, abs(c * c + f * f + k * k - 1.0))
        m = max(m, abs(a * b + d * e + g * h))
        m = max(m, abs(a * c + d * f + g * k))
        m = max(m, abs(b * c + e * f + h * k))
        err[i] = m
        det[i] = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)
    return row, err, det


_SOURCES: dict[str, Callable[..., Any]] = {
    f.__name__: f
    for f in (
        rodrigues,
        quaternion_matrix,
        quaternion_rotate,
        mul33,
        mul3,
        rotation_defects,
        unit_rows,
        compose,
        transform_defects,
    )
}
_COMPILED: dict[str, Callable[..., Any] | None] = {}


def kernel(name: str) -> Callable[..., Any] | None:
    """The numba-compiled kernel ``name`` (compiled and cached on first use), or ``None``.

    Examples
    --------
    >>> kernel("no such kernel") is None
    True
    """
    if name in _COMPILED:
        return _COMPILED[name]
    source = _SOURCES.get(name)
    compiled: Callable[..., Any] | None = None
    if source is not None:
        try:
            from numba import njit
        except ImportError:  # pragma: no cover - numba is a dependency; the NumPy forms remain
            compiled = None
        else:
            compiled = njit(cache=True, nogil=True)(source)
    _COMPILED[name] = compiled
    return compiled


def run(name: str, *args: tuple[np.ndarray, int]) -> Any:
    """Call kernel ``name`` on arrays broadcast over their leading axes, or return ``None``.

    Each argument is ``(array, trailing)``: the array and how many trailing axes
    are its item (1 for a vector, 2 for a matrix, 0 for a number). The result
    (or each result of a tuple) is reshaped to the broadcast leading shape.

    Examples
    --------
    >>> import numpy as np
    >>> out = run("mul3", (np.eye(3), 2), (np.ones((2, 5, 3)), 1))
    >>> out is None or out.shape == (2, 5, 3)
    True
    """
    k = kernel(name)
    if k is None:
        return None
    lead = np.broadcast_shapes(*(a.shape[: a.ndim - t] for a, t in args))
    flat = [
        np.ascontiguousarray(
            np.broadcast_to(a, (*lead, *a.shape[a.ndim - t :])), dtype=np.float64
        ).reshape((-1, *a.shape[a.ndim - t :]))
        for a, t in args
    ]
    out = k(*flat)
    if isinstance(out, tuple):
        return tuple(o.reshape((*lead, *o.shape[1:])) for o in out)
    return out.reshape((*lead, *out.shape[1:]))
