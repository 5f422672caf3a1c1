"""The pivoting kernel of Lemke's method, in plain Python/NumPy and, when numba is
installed, compiled with numba (same source, same arithmetic).

The kernel works on the tableau ``[I | -M | -d | q]`` of ``w - M z - d z0 = q``
and returns the final basis, the tableau's right-hand side, the pivot count and
a termination code. It is private: :func:`mechmanip.lcp.complementarity.lemke` validates
input, calls it, and re-checks the answer.

Examples
--------
>>> import numpy as np
>>> from mechmanip.lcp._lemke_kernel import lemke_kernel
>>> basis, rhs, pivots, code = lemke_kernel(np.eye(2), np.array([-1.0, 1.0]), np.ones(2),
...                                         1000, 1e-12, 1e-9)
>>> code, pivots
(0, 2)
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["CODE_ITERATION_LIMIT", "CODE_RAY", "CODE_SOLVED", "HAVE_NUMBA", "lemke_kernel"]

CODE_SOLVED = 0
CODE_RAY = 1
CODE_ITERATION_LIMIT = 2


def _lemke_python(
    m: np.ndarray,
    q: np.ndarray,
    d: np.ndarray,
    max_iterations: int,
    pivot_atol: float,
    tie_atol: float,
) -> tuple[np.ndarray, np.ndarray, int, int]:
    n = q.shape[0]
    width = 2 * n + 2
    t = np.zeros((n, width))
    for i in range(n):
        t[i, i] = 1.0
        for j in range(n):
            t[i, n + j] = -m[i, j]
        t[i, 2 * n] = -d[i]
        t[i, width - 1] = q[i]
    basis = np.arange(n)
    z0 = 2 * n
    rhs = width - 1
    # first pivot: z0 enters where -q_i / d_i is largest (lexicographic ties on the w columns)
    r = -1
    best = 0.0
    for i in range(n):
        val = -q[i] / d[i]
        if r < 0 or val > best + tie_atol:
            r, best = i, val
        elif abs(val - best) <= tie_atol:
            # lexicographic: larger -(row of B^-1)/d wins, i.e. compare -t[i, j] / d_i
            for j in range(n):
                a = -t[i, j] / d[i]
                b = -t[r, j] / d[r]
                if a > b + tie_atol:
                    r = i
                    break
                if b > a + tie_atol:
                    break
    entering = z0
    pivots = 0
    while pivots < max_iterations:
        # pivot on (r, entering)
        piv = t[r, entering]
        for j in range(width):
            t[r, j] /= piv
        for i in range(n):
            if i != r:
                f = t[i, entering]
                if f != 0.0:
                    for j in range(width):
                        t[i, j] -= f * t[r, j]
        leaving = basis[r]
        basis[r] = entering
        pivots += 1
        if leaving == z0:
            return basis, t[:, rhs].copy(), pivots, CODE_SOLVED
        entering = leaving + n if leaving < n else leaving - n
        # ratio test with lexicographic tie-breaking
        r = -1
        best = 0.0
        for i in range(n):
            a = t[i, entering]
            if a > pivot_atol:
                ratio = t[i, rhs] / a
                if r < 0 or ratio < best - tie_atol:
                    r, best = i, ratio
                elif abs(ratio - best) <= tie_atol:
                    # prefer z0 leaving, then lexicographically smaller B^-1 rows
                    if basis[i] == z0:
                        r, best = i, ratio
                    elif basis[r] != z0:
                        ar = t[r, entering]
                        for j in range(n):
                            u = t[i, j] / a
                            v = t[r, j] / ar
                            if u < v - tie_atol:
                                r, best = i, ratio
                                break
                            if v < u - tie_atol:
                                break
        if r < 0:
            return basis, t[:, rhs].copy(), pivots, CODE_RAY
    return basis, t[:, rhs].copy(), pivots, CODE_ITERATION_LIMIT


try:  # numba is optional: the same source runs as Python when it is missing
    from numba import njit

    _lemke_compiled: Any = njit(cache=True, nogil=True)(_lemke_python)
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only without numba
    _lemke_compiled = _lemke_python
    HAVE_NUMBA = False


def lemke_kernel(
    m: np.ndarray,
    q: np.ndarray,
    d: np.ndarray,
    max_iterations: int,
    pivot_atol: float,
    tie_atol: float,
    *,
    compiled: bool = True,
) -> tuple[np.ndarray, np.ndarray, int, int]:
    """Run the pivots; ``compiled=False`` forces the Python kernel (used by the tests).

    Examples
    --------
    >>> import numpy as np
    >>> lemke_kernel(np.eye(1), np.array([-2.0]), np.ones(1), 10, 1e-12, 1e-9)[3]
    0
    """
    fn = _lemke_compiled if compiled else _lemke_python
    basis, rhs, pivots, code = fn(
        np.ascontiguousarray(m, dtype=np.float64),
        np.ascontiguousarray(q, dtype=np.float64),
        np.ascontiguousarray(d, dtype=np.float64),
        int(max_iterations),
        float(pivot_atol),
        float(tie_atol),
    )
    return np.asarray(basis), np.asarray(rhs), int(pivots), int(code)
