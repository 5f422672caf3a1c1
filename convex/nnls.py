"""Non-negative least squares with a checked fallback.

``min |A x - b|`` subject to ``x >= 0``. The fast path is SciPy's
:func:`scipy.optimize.nnls`; its answer is accepted only if it satisfies the
KKT conditions (see :func:`kkt_violation`), because SciPy has been seen to return a wrong
solution with a reported residual of zero on small, well-posed problems. When
the check fails, SciPy's bounded-variable least squares (BVLS, slower but
robust on degenerate problems) is run instead.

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
from mechmanip.tolerances import BVLS_ATOL, NNLS_KKT_RTOL, SCALE_FLOOR
from mechmanip.typing import FloatArray

__all__ = ["NNLS_KKT_RTOL", "kkt_violation", "nnls_checked", "reference_nnls"]


def kkt_violation(a: FloatArray, b: FloatArray, x: FloatArray) -> float:
    """Largest KKT violation of ``x`` for ``min |A x - b|, x >= 0``, relative to the data.

    With gradient ``g = A^T (A x - b)`` the conditions are ``x >= 0``,
    ``g >= 0`` and ``g_i = 0`` where ``x_i > 0``. The gradient is compared with
    ``max|A| (max|A| sum|x| + max|b|)``, the size of the terms it is computed
    from, so that ill-conditioned problems with large multipliers are judged
    at the precision they can be solved to.

    Examples
    --------
    >>> import numpy as np
    >>> kkt_violation(np.eye(2), np.array([1.0, -1.0]), np.array([1.0, 0.0]))
    0.0
    """
    g = a.T @ (a @ x - b)
    a_max = float(np.abs(a).max()) if a.size else 0.0
    b_max = float(np.abs(b).max()) if b.size else 0.0
    scale = max(SCALE_FLOOR, a_max * (a_max * float(np.abs(x).sum()) + b_max))
    negative_x = float(max(0.0, -float(x.min()))) if x.size else 0.0
    negative_g = float(max(0.0, -float(g.min()))) if g.size else 0.0
    active = x > 0.0
    stationarity = float(np.abs(g[active]).max()) if np.any(active) else 0.0
    return max(negative_x, negative_g / scale, stationarity / scale)


def reference_nnls(a: FloatArray, b: FloatArray) -> FloatArray:
    """NNLS by bounded-variable least squares (:func:`scipy.optimize.lsq_linear`, BVLS).

    Slower than :func:`scipy.optimize.nnls` but robust on degenerate problems;
    used as the fallback when the fast answer fails its KKT check.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(reference_nnls(np.array([[1.0, 1.0]]), np.array([2.0])).sum()), 12)
    2.0
    """
    from scipy.optimize import lsq_linear

    result = lsq_linear(a, b, bounds=(0.0, np.inf), method="bvls", tol=BVLS_ATOL, max_iter=1000)
    return np.maximum(np.asarray(result.x, dtype=np.float64), 0.0)


def nnls_checked(a: FloatArray, b: FloatArray, *, rtol: float = NNLS_KKT_RTOL) -> FloatArray:
    """NNLS by SciPy, verified by its KKT conditions, with the BVLS fallback.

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
    x = reference_nnls(a, b)
    violation = kkt_violation(a, b, x)
    if violation > rtol:
        raise SolverError(f"NNLS failed: KKT violation {violation:.3g} > {rtol:g}")
    return x
