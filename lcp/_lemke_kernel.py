"""The pivoting kernel of Lemke's method, in plain Python/NumPy and, when numba is
installed, compiled with numba (same source, same arithmetic).

:func:`lemke_kernel` first equilibrates the LCP: ``z = c D z'`` and
``w = b D^-1 w'`` with a diagonal ``D`` and scalars ``b``, ``c``, all powers of
two (so the scaling is exact in floating point and never overflows: only
exponents are added), chosen so that ``M' = D M D / g`` has entries of
magnitude at most about one in every row and column (symmetric Ruiz passes)
and ``q' = D q / b`` has ``max(-q') ~ 1``. The LCP ``(M', q')`` has the same
complementary bases as ``(M, q)``, and Lemke's path on it with covering vector
``d'`` is the path on ``(M, q)`` with covering ``D^-1 d'`` (Lemke's theorems
hold for every positive covering vector), so the pivot and tie tolerances,
applied to ``M'``, are relative to the data's own scale: ``lemke(s M, t q)``
pivots exactly as ``lemke(M, q)`` for powers of two ``s``, ``t`` and returns
``z t / s``.

It pivots on the tableau ``[I | -M' | -d' | q']`` of ``w' - M' z' - d' z0 = q'``
with the lexicographic rule against cycling, and returns ``z`` (unscaled), the
``z``-part of the secondary ray when it ends on one (unscaled, largest entry 1),
the pivot count and a termination code. It is private:
:func:`mechmanip.lcp.complementarity.lemke` validates input, calls it, and
re-checks the answer against the original data.

Examples
--------
>>> import numpy as np
>>> from mechmanip.lcp._lemke_kernel import lemke_kernel
>>> z, ray, pivots, code = lemke_kernel(np.eye(2), np.array([-1.0, 1.0]), np.ones(2),
...                                     False, 1000, 1e-12, 1e-12)
>>> z, code, pivots
(array([1., 0.]), 0, 2)
"""

from __future__ import annotations

import math
import types
from typing import Any

import numpy as np

__all__ = [
    "CODE_ITERATION_LIMIT",
    "CODE_RAY",
    "CODE_SOLVED",
    "HAVE_NUMBA",
    "lemke_kernel",
    "residuals",
]

CODE_SOLVED = 0
CODE_RAY = 1
CODE_ITERATION_LIMIT = 2

#: Exponent of a zero entry (below every exponent of a double).
_NO_EXPONENT = -100_000
#: Ruiz passes of the symmetric equilibration (each halves the log-spread of the scales).
_PASSES = 8


def _exponent(x: float) -> int:
    """The integer e with 2**e nearest x > 0 (in ratio); _NO_EXPONENT for 0."""
    if x <= 0.0:
        return _NO_EXPONENT
    mant, e = math.frexp(x)  # x = mant 2**e, mant in [1/2, 1)
    if mant < 0.7071067811865476:  # 1/sqrt(2): nearer 2**(e-1)
        return e - 1
    return e


def _scales(m: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, int, int]:
    """Exponents of D (symmetric Ruiz), of g (max |D M D|) and of b (max -D q)."""
    n = q.shape[0]
    em = np.empty((n, n), dtype=np.int64)
    for i in range(n):
        for j in range(n):
            em[i, j] = _exponent(abs(m[i, j]))
    ed = np.zeros(n, dtype=np.int64)
    shift = np.zeros(n, dtype=np.int64)
    for _ in range(_PASSES):
        moved = False
        for i in range(n):
            r = _NO_EXPONENT
            for j in range(n):
                if em[i, j] > _NO_EXPONENT:
                    r = max(r, em[i, j] + ed[j])
                if em[j, i] > _NO_EXPONENT:
                    r = max(r, em[j, i] + ed[j])
            shift[i] = 0
            if r > _NO_EXPONENT:
                # D_i <- D_i / sqrt(max row/column entry of D M D); integer halving
                s = -((r + ed[i]) // 2)
                shift[i] = s
                if s != 0:
                    moved = True
        for i in range(n):
            ed[i] += shift[i]
        if not moved:
            break
    eg = _NO_EXPONENT
    for i in range(n):
        for j in range(n):
            if em[i, j] > _NO_EXPONENT:
                eg = max(eg, em[i, j] + ed[i] + ed[j])
    if eg == _NO_EXPONENT:  # M = 0
        eg = 0
    eb = _NO_EXPONENT
    for i in range(n):
        if q[i] < 0.0:
            eb = max(eb, _exponent(-q[i]) + ed[i])
    return ed, eg, eb


def _pivots(
    m: np.ndarray,
    q: np.ndarray,
    d: np.ndarray,
    max_iterations: int,
    pivot_atol: float,
    tie_atol: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, int]:
    """Lemke's pivots on ``(M, q, d)``: basis, right-hand side, ray z-part, pivots, code."""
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
    ray = np.zeros(n)
    z0 = 2 * n
    rhs = width - 1
    # first pivot: z0 enters where -q_i / d_i is largest (lexicographic ties on the w columns)
    r = -1
    best = 0.0
    for i in range(n):
        val = -q[i] / d[i]
        if r < 0 or val > best + tie_atol * max(1.0, abs(best)):
            r, best = i, val
        elif abs(val - best) <= tie_atol * max(1.0, abs(best)):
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
            return basis, t[:, rhs].copy(), ray, pivots, CODE_SOLVED
        entering = leaving + n if leaving < n else leaving - n
        # ratio test with lexicographic tie-breaking, ties relative to the ratio
        r = -1
        best = 0.0
        for i in range(n):
            a = t[i, entering]
            if a > pivot_atol:
                ratio = t[i, rhs] / a
                tie = tie_atol * max(1.0, abs(best))
                if r < 0 or ratio < best - tie:
                    r, best = i, ratio
                elif abs(ratio - best) <= tie:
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
            # secondary ray: the entering variable grows, basic ones change by -t[:, entering]
            if n <= entering < 2 * n:
                ray[entering - n] = 1.0
            for i in range(n):
                if n <= basis[i] < 2 * n:
                    ray[basis[i] - n] = max(0.0, -t[i, entering])
            return basis, t[:, rhs].copy(), ray, pivots, CODE_RAY
    return basis, t[:, rhs].copy(), ray, pivots, CODE_ITERATION_LIMIT


def _lemke_python(
    m: np.ndarray,
    q: np.ndarray,
    d: np.ndarray,
    use_d: bool,
    max_iterations: int,
    pivot_atol: float,
    tie_atol: float,
) -> tuple[np.ndarray, np.ndarray, int, int]:
    n = q.shape[0]
    ed, eg, eb = _scales(m, q)
    ms = np.empty((n, n))
    for i in range(n):
        for j in range(n):
            ms[i, j] = np.ldexp(m[i, j], int(ed[i] + ed[j] - eg))
    qs = np.empty(n)
    for i in range(n):
        qs[i] = np.ldexp(q[i], int(ed[i] - eb))
    ds = np.ones(n)
    if use_d:
        ee = _NO_EXPONENT
        for i in range(n):
            ee = max(ee, _exponent(d[i]) + ed[i])
        for i in range(n):
            ds[i] = np.ldexp(d[i], int(ed[i] - ee))
    basis, values, ray_s, pivots, code = _pivots(ms, qs, ds, max_iterations, pivot_atol, tie_atol)
    z = np.zeros(n)
    for row in range(n):
        var = basis[row]
        if n <= var < 2 * n and values[row] > 0.0:
            z[var - n] = np.ldexp(values[row], int(ed[var - n] + eb - eg))
    ray = np.zeros(n)
    if code == CODE_RAY:
        top = _NO_EXPONENT
        for j in range(n):
            if ray_s[j] > 0.0:
                top = max(top, _exponent(ray_s[j]) + ed[j])
        for j in range(n):
            ray[j] = np.ldexp(ray_s[j], int(ed[j] - top))
    return z, ray, pivots, code


#: Rounding of one product term, 2 ** -52 (a w_i below (n + 1) times this times the largest
#: row's magnitude is rounding, not a violation).
_ROUNDING = float(np.finfo(np.float64).eps)


def residuals(m: np.ndarray, q: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, float, float]:
    """``(w, relative, absolute)``: ``w = M z + q``, the scale-free residual
    ``max_i |min(z_i / max|z|, w_i / (|M| |z| + |q|)_i)|`` (a ``w_i`` at the
    rounding level of the largest row counts as 0) and
    ``max(-min z, -min w, |z . w|)``; ``inf`` when anything is not finite. The
    re-check of :mod:`mechmanip.lcp.complementarity`, independent of the pivots.

    Examples
    --------
    >>> residuals(np.eye(1), np.array([-1.0]), np.array([1.0]))
    (array([0.]), 0.0, 0.0)
    """
    n = q.shape[0]
    w = np.empty(n)
    sizes = np.empty(n)
    top = 0.0
    for j in range(n):
        top = max(top, abs(z[j]))
    finite = top - top == 0.0
    whole = 0.0
    for i in range(n):
        acc = q[i]
        size = abs(q[i])
        for j in range(n):
            acc += m[i, j] * z[j]
            size += abs(m[i, j]) * abs(z[j])
        w[i] = acc
        sizes[i] = size
        whole = max(whole, size)
        finite = finite and acc - acc == 0.0 and size - size == 0.0
    # a w_i at the rounding level of the whole product M z + q counts as 0: Lemke's
    # pivots mix the rows, so its error is relative to the largest row, not each row
    rounding = _ROUNDING * (n + 1) * whole
    relative = 0.0
    absolute = 0.0
    dot = 0.0
    for i in range(n):
        acc = w[i]
        zr = z[i] / top if top > 0.0 else z[i]
        wr = acc / sizes[i] if sizes[i] > 0.0 and abs(acc) > rounding else 0.0
        relative = max(relative, abs(min(zr, wr)))
        absolute = max(absolute, -z[i], -acc)
        dot += z[i] * acc
    absolute = max(absolute, abs(dot))
    if not (finite and relative - relative == 0.0):
        return w, math.inf, math.inf
    if absolute - absolute != 0.0:
        absolute = math.inf
    return w, relative, absolute


_PURE = {f.__name__: f for f in (_exponent, _scales, _pivots, _lemke_python)}

try:  # numba is optional: the same source runs as Python when it is missing
    from numba import njit

    _exponent = njit(cache=True, nogil=True)(_exponent)
    _scales = njit(cache=True, nogil=True)(_scales)
    _pivots = njit(cache=True, nogil=True)(_pivots)
    _lemke_compiled: Any = njit(cache=True, nogil=True)(_lemke_python)
    residuals = njit(cache=True, nogil=True)(residuals)
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only without numba
    HAVE_NUMBA = False

# the pure-Python kernel: copies of the functions whose globals name the Python helpers
_NAMESPACE = dict(globals())
for _name, _fn in _PURE.items():
    _NAMESPACE[_name] = types.FunctionType(_fn.__code__, _NAMESPACE, _name, _fn.__defaults__)
_lemke_pure: Any = _NAMESPACE["_lemke_python"]
if not HAVE_NUMBA:  # pragma: no cover
    _lemke_compiled = _lemke_pure


def lemke_kernel(
    m: np.ndarray,
    q: np.ndarray,
    d: np.ndarray,
    use_d: bool,
    max_iterations: int,
    pivot_atol: float,
    tie_atol: float,
    *,
    compiled: bool = True,
) -> tuple[np.ndarray, np.ndarray, int, int]:
    """Equilibrate and pivot: ``(z, ray, pivots, code)``.

    ``m``, ``q``, ``d`` must be C-contiguous float64 arrays (the caller
    validates). ``use_d=False`` pivots with the covering vector of ones in the
    equilibrated problem; ``compiled=False`` forces the Python kernel (used by
    the tests).

    Examples
    --------
    >>> import numpy as np
    >>> z, ray, pivots, code = lemke_kernel(-np.eye(1), np.array([-2.0]), np.ones(1),
    ...                                     False, 10, 1e-12, 1e-12)
    >>> code, ray
    (1, array([1.]))
    """
    if compiled:
        return _lemke_compiled(m, q, d, use_d, max_iterations, pivot_atol, tie_atol)  # type: ignore[no-any-return]
    with np.errstate(over="ignore", under="ignore"):  # an unrepresentable z is inf, as compiled
        return _lemke_pure(m, q, d, use_d, max_iterations, pivot_atol, tie_atol)  # type: ignore[no-any-return]
