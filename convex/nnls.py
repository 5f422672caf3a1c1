"""Non-negative least squares with a checked fallback.

``min |A x - b|`` subject to ``x >= 0``. The fast path is SciPy's
:func:`scipy.optimize.nnls`; its answer is accepted only if it satisfies the
KKT conditions (see :func:`kkt_violation`), because SciPy has been seen to return a wrong
solution with a reported residual of zero on small, well-posed problems. When
the check fails, a plain Lawson-Hanson active-set solver (Lawson and Hanson,
*Solving Least Squares Problems*, 1974, ch. 23) written here in NumPy is run
instead.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.nnls import nnls_checked
>>> x = nnls_checked(np.eye(2), np.array([1.0, -1.0]))
>>> x + 0.0
array([1., 0.])
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import nnls as _scipy_nnls

from mechmanip.errors import SolverError
from mechmanip.typing import FloatArray

__all__ = ["NNLS_KKT_RTOL", "kkt_violation", "lawson_hanson", "nnls_checked"]

#: Relative tolerance of the KKT check of an NNLS solution.
NNLS_KKT_RTOL: float = 1e-9


def kkt_violation(a: FloatArray, b: FloatArray, x: FloatArray) -> float:
    """Largest KKT violation of ``x`` for ``min |A x - b|, x >= 0``, relative to the data.

    With gradient ``g = A^T (A x - b)`` the conditions are ``x >= 0``,
    ``g >= 0`` and ``g_i = 0`` where ``x_i > 0``.

    Examples
    --------
    >>> import numpy as np
    >>> kkt_violation(np.eye(2), np.array([1.0, -1.0]), np.array([1.0, 0.0]))
    0.0
    """
    g = a.T @ (a @ x - b)
    scale = max(1.0, float(np.abs(a).max()) * max(float(np.abs(b).max()), 1.0))
    negative_x = float(max(0.0, -float(x.min()))) if x.size else 0.0
    negative_g = float(max(0.0, -float(g.min()))) if g.size else 0.0
    active = x > 0.0
    stationarity = float(np.abs(g[active]).max()) if np.any(active) else 0.0
    return max(negative_x, negative_g / scale, stationarity / scale)


def lawson_hanson(a: FloatArray, b: FloatArray, *, max_iter: int | None = None) -> FloatArray:
    """Lawson-Hanson active-set NNLS (reference implementation, small problems).

    Raises
    ------
    SolverError
        If the iteration bound (default ``3 n + 10``) is reached.

    Examples
    --------
    >>> import numpy as np
    >>> lawson_hanson(np.array([[1.0, 1.0]]), np.array([2.0])).sum()
    np.float64(2.0)
    """
    m, n = a.shape
    limit = 3 * n + 10 if max_iter is None else int(max_iter)
    eps = np.finfo(float).eps
    tol = 10.0 * eps * max(m, n) * max(1.0, float(np.abs(a).sum(axis=0).max()))
    x = np.zeros(n)
    passive = np.zeros(n, dtype=bool)
    w = a.T @ (b - a @ x)
    iterations = 0
    while (~passive).any() and float(np.where(passive, -np.inf, w).max()) > tol:
        iterations += 1
        if iterations > limit:
            raise SolverError(f"Lawson-Hanson NNLS did not converge in {limit} iterations")
        passive[int(np.argmax(np.where(passive, -np.inf, w)))] = True
        while True:
            s = np.zeros(n)
            s[passive] = np.linalg.lstsq(a[:, passive], b, rcond=None)[0]
            if float(s[passive].min()) > 0.0:
                break
            mask = passive & (s <= 0.0)
            alpha = float(np.min(x[mask] / (x[mask] - s[mask])))
            x = x + alpha * (s - x)
            passive &= x > tol
            x[~passive] = 0.0
        x = s
        w = a.T @ (b - a @ x)
    return x


def nnls_checked(a: FloatArray, b: FloatArray, *, rtol: float = NNLS_KKT_RTOL) -> FloatArray:
    """NNLS by SciPy, verified by its KKT conditions, with the Lawson-Hanson fallback.

    Raises
    ------
    SolverError
        If neither solver produces a KKT point within ``rtol``.

    Examples
    --------
    >>> import numpy as np
    >>> nnls_checked(np.array([[1.0, -1.0]]), np.array([-3.0]))
    array([0., 3.])
    """
    try:
        x, _ = _scipy_nnls(a, b)
    except RuntimeError:
        x = None
    if x is not None and kkt_violation(a, b, x) <= rtol:
        return np.asarray(x, dtype=np.float64)
    x = lawson_hanson(a, b)
    violation = kkt_violation(a, b, x)
    if violation > rtol:
        raise SolverError(f"NNLS failed: KKT violation {violation:.3g} > {rtol:g}")
    return x
