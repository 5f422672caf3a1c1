"""Linear complementarity problems: Lemke's method, QP and CasADi routes, all solutions.

The LCP ``(M, q)`` asks for ``z >= 0`` with ``w = M z + q >= 0`` and
``z . w = 0`` (Cottle, Pang and Stone, *The Linear Complementarity Problem*,
1992; Mason 2001, section 5.10 points to it for contact problems).

* :func:`lemke` is complementary pivoting with a covering vector ``d``
  (default all ones) and the lexicographic rule against cycling. It solves
  every LCP with a P-matrix, PSD or copositive-plus ``M`` that has a solution,
  and ends on a secondary ray otherwise (for copositive-plus ``M`` that proves
  there is no solution).
* :func:`solve_lcp` routes to Lemke, to Clarabel (``method="qp"``: for
  symmetric positive-semidefinite ``M`` the LCP is the optimality system of
  ``min z^T M z / 2 + q^T z, z >= 0``), or to CasADi (``"casadi-qp"`` with the
  ``daqp`` conic solver, ``"casadi-nlp"`` with IPOPT on the relaxed
  complementarity form).
* :func:`all_lcp_solutions` enumerates the complementary bases of a small LCP
  to expose non-uniqueness.

Every answer is re-checked: ``z >= 0``, ``w >= 0``, ``w = M z + q`` and
``z . w = 0`` within the stated tolerances, before it is returned.

Examples
--------
>>> import numpy as np
>>> from mechmanip.lcp.complementarity import lemke
>>> r = lemke(np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0]))
>>> r.status, r.z.round(12) + 0.0
(<LCPStatus.SOLVED: 'solved'>, array([1.33333333, 2.33333333]))
"""

from __future__ import annotations

import enum
import itertools
import math
import time
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.lcp._lemke_kernel import (
    CODE_ITERATION_LIMIT,
    CODE_RAY,
    HAVE_NUMBA,
    lemke_kernel,
)
from mechmanip.tolerances import RANK_RTOL, SYMMETRY_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, frozen_copy

__all__ = [
    "LCP_ATOL",
    "LCPResult",
    "LCPStatus",
    "all_lcp_solutions",
    "lcp_residual",
    "lemke",
    "solve_lcp",
]

#: Default tolerance of the complementarity check, relative to ``max(1, |M|, |q|)``.
LCP_ATOL: float = 1e-9


class LCPStatus(enum.Enum):
    """How an LCP solve ended."""

    SOLVED = "solved"
    RAY_TERMINATION = "ray_termination"
    ITERATION_LIMIT = "iteration_limit"
    INFEASIBLE = "infeasible"


@dataclass(frozen=True, slots=True, eq=False)
class LCPResult(ArrayValue):
    """The outcome of an LCP solve.

    Attributes
    ----------
    status : LCPStatus
    z, w : numpy.ndarray
        The solution and ``w = M z + q`` (for a ray or a limit: the last basic point).
    residual : float
        ``max(|min(z, 0)|, |min(w, 0)|, |z . w|)``, re-checked in NumPy.
    iterations : int
        Pivots (Lemke) or solver iterations.
    method : str
    seconds : float

    Examples
    --------
    >>> import numpy as np
    >>> lemke(np.eye(2), np.array([1.0, 2.0])).z
    array([0., 0.])
    """

    status: LCPStatus
    z: FloatArray
    w: FloatArray
    residual: float
    iterations: int
    method: str
    seconds: float

    @property
    def solved(self) -> bool:
        """Whether a solution was found."""
        return self.status is LCPStatus.SOLVED


def _validate(m: ArrayLike, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
    qq = as_finite_array(q, name="q", shape=(None,))
    n = qq.shape[0]
    if n == 0:
        raise ValidationError("Expected an LCP of size n >= 1, got q of length 0")
    mm = as_finite_array(m, name="M", shape=(n, n))
    return mm, qq


def lcp_residual(m: ArrayLike, q: ArrayLike, z: ArrayLike) -> float:
    """Complementarity residual ``max(|min(z,0)|, |min(w,0)|, |z.w|)`` with ``w = M z + q``.

    Examples
    --------
    >>> import numpy as np
    >>> lcp_residual(np.eye(1), np.array([-1.0]), np.array([1.0]))
    0.0
    """
    mm, qq = _validate(m, q)
    zz = as_finite_array(z, name="z", shape=(qq.shape[0],))
    w = mm @ zz + qq
    return max(
        float(max(0.0, -float(zz.min()))), float(max(0.0, -float(w.min()))), abs(float(zz @ w))
    )


def _finish(
    m: FloatArray,
    q: FloatArray,
    z: FloatArray,
    status: LCPStatus,
    iterations: int,
    method: str,
    start: float,
    atol: float,
) -> LCPResult:
    z = np.where(np.abs(z) <= 0.0, 0.0, z) + 0.0
    w = m @ z + q
    residual = max(
        float(max(0.0, -float(z.min()))), float(max(0.0, -float(w.min()))), abs(float(z @ w))
    )
    scale = max(1.0, float(np.abs(m).max()), float(np.abs(q).max()))
    if status is LCPStatus.SOLVED and residual > atol * scale * max(1.0, float(np.abs(z).max())):
        raise CertificateError(
            f"{method}: the solution fails its complementarity check (residual {residual:.3g})"
        )
    return LCPResult(
        status, frozen_copy(z), frozen_copy(w), residual, iterations, method,
        time.perf_counter() - start,
    )  # fmt: skip


def lemke(
    m: ArrayLike,
    q: ArrayLike,
    *,
    covering: ArrayLike | None = None,
    max_iter: int | None = None,
    pivot_tol: float = 1e-12,
    tie_tol: float = 1e-12,
    atol: float = LCP_ATOL,
    compiled: bool = True,
) -> LCPResult:
    """Solve the LCP ``(M, q)`` by Lemke's complementary pivoting.

    Parameters
    ----------
    m : array_like, shape (n, n)
    q : array_like, shape (n,)
    covering : array_like, shape (n,), optional
        Covering vector ``d > 0`` (default all ones).
    max_iter : int, optional
        Pivot bound (default ``50 n + 100``).
    pivot_tol : float
        Entries at or below this are not pivots (``1e-12``).
    tie_tol : float
        Ratios within this are ties, broken lexicographically (``1e-12``).
    atol : float
        Tolerance of the complementarity re-check, relative to the data.
    compiled : bool
        Use the numba-compiled kernel when numba is installed (default).

    Returns
    -------
    LCPResult
        ``SOLVED``, ``RAY_TERMINATION`` (no solution found: for copositive-plus
        ``M`` there is none) or ``ITERATION_LIMIT``.

    Raises
    ------
    ValidationError
        Bad shapes, NaN, a non-positive covering vector.
    CertificateError
        If a returned solution fails its re-check.

    Examples
    --------
    A P-matrix LCP has a unique solution:

    >>> import numpy as np
    >>> r = lemke([[1.0, 0.0], [0.0, 1.0]], [-1.0, 2.0])
    >>> r.z, r.w
    (array([1., 0.]), array([0., 2.]))

    With ``M = -I`` and ``q = (1, -1)`` no solution exists; Lemke ends on a ray:

    >>> lemke([[-1.0, 0.0], [0.0, -1.0]], [1.0, -1.0]).status
    <LCPStatus.RAY_TERMINATION: 'ray_termination'>
    """
    start = time.perf_counter()
    mm, qq = _validate(m, q)
    n = qq.shape[0]
    d = np.ones(n) if covering is None else as_finite_array(covering, name="covering", shape=(n,))
    if np.any(d <= 0.0):
        raise ValidationError("Expected a covering vector with every entry > 0")
    limit = 50 * n + 100 if max_iter is None else int(max_iter)
    if limit < 1:
        raise ValidationError(f"Expected max_iter >= 1, got {max_iter!r}")
    method = "lemke" + ("/numba" if compiled and HAVE_NUMBA else "/python")
    if float(qq.min()) >= 0.0:
        return _finish(mm, qq, np.zeros(n), LCPStatus.SOLVED, 0, method, start, atol)
    basis, rhs, pivots, code = lemke_kernel(mm, qq, d, limit, pivot_tol, tie_tol, compiled=compiled)
    z = np.zeros(n)
    for row, var in enumerate(basis):
        if n <= var < 2 * n:
            z[var - n] = rhs[row]
    if code == CODE_RAY:
        status = LCPStatus.RAY_TERMINATION
    elif code == CODE_ITERATION_LIMIT:
        status = LCPStatus.ITERATION_LIMIT
    else:
        status = LCPStatus.SOLVED
    return _finish(mm, qq, np.maximum(z, 0.0), status, pivots, method, start, atol)


def _solve_qp_clarabel(m: FloatArray, q: FloatArray, atol: float, start: float) -> LCPResult:
    import clarabel
    from scipy import sparse

    n = q.shape[0]
    sym = 0.5 * (m + m.T)
    if float(np.abs(m - m.T).max()) > SYMMETRY_RTOL * max(1.0, float(np.abs(m).max())):
        raise ValidationError("Expected a symmetric M for method='qp' (use 'lemke' otherwise)")
    if float(np.linalg.eigvalsh(sym).min()) < -RANK_RTOL * max(1.0, float(np.abs(m).max())):
        raise ValidationError("Expected a positive-semidefinite M for method='qp'")
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_feas = 1e-10
    settings.tol_gap_abs = 1e-10
    settings.tol_gap_rel = 1e-10
    solver = clarabel.DefaultSolver(
        sparse.triu(sparse.csc_matrix(sym)).tocsc(), q, -sparse.identity(n, format="csc"),
        np.zeros(n), [clarabel.NonnegativeConeT(n)], settings,
    )  # fmt: skip
    sol = solver.solve()
    status = str(sol.status)
    if status in ("DualInfeasible", "AlmostDualInfeasible"):  # unbounded QP: no LCP solution
        return _finish(m, q, np.zeros(n), LCPStatus.INFEASIBLE, int(sol.iterations), "clarabel-qp",
                       start, atol)  # fmt: skip
    if status not in ("Solved", "AlmostSolved"):
        raise SolverError(f"Clarabel failed on the LCP's QP: status {status}")
    z = np.maximum(np.asarray(sol.x, dtype=np.float64), 0.0)
    return _finish(m, q, z, LCPStatus.SOLVED, int(sol.iterations), "clarabel-qp", start, 1e3 * atol)


def _solve_casadi(
    m: FloatArray, q: FloatArray, method: str, atol: float, start: float
) -> LCPResult:
    import casadi as ca

    n = q.shape[0]
    if method == "casadi-qp":
        if float(np.abs(m - m.T).max()) > SYMMETRY_RTOL * max(1.0, float(np.abs(m).max())):
            raise ValidationError("Expected a symmetric M for method='casadi-qp'")
        # the low-level conic interface: numeric data, no symbolic graph to build
        h = ca.DM(0.5 * (m + m.T))
        a = ca.DM(0, n)
        solver = ca.conic("lcp", "daqp", {"h": h.sparsity(), "a": a.sparsity()},
                          {"error_on_fail": False})  # fmt: skip
        sol = solver(h=h, g=ca.DM(q), a=a, lbx=ca.DM.zeros(n), ubx=ca.DM.inf(n))
        stats = solver.stats()
    else:
        z = ca.SX.sym("z", n)
        mz = ca.DM(m) @ z + ca.DM(q)
        nlp = {"x": z, "f": ca.dot(z, mz), "g": mz}
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-12,
                "error_on_fail": False}  # fmt: skip
        solver = ca.nlpsol("lcp", "ipopt", nlp, opts)
        sol = solver(lbx=0, lbg=0, x0=np.ones(n))
        stats = solver.stats()
    zz = np.maximum(np.asarray(sol["x"], dtype=np.float64).reshape(n), 0.0)
    if not stats.get("success", False):
        return _finish(m, q, zz, LCPStatus.INFEASIBLE, int(stats.get("iter_count", 0)), method,
                       start, atol)  # fmt: skip
    return _finish(m, q, zz, LCPStatus.SOLVED, int(stats.get("iter_count", 0)), method, start,
                   1e4 * atol)  # fmt: skip


def solve_lcp(
    m: ArrayLike, q: ArrayLike, *, method: str = "lemke", atol: float = LCP_ATOL
) -> LCPResult:
    """Solve the LCP ``(M, q)`` by the chosen method (see the module docstring).

    Parameters
    ----------
    method : {"lemke", "qp", "casadi-qp", "casadi-nlp"}
        ``"qp"`` and ``"casadi-qp"`` need symmetric PSD ``M``; ``"casadi-nlp"``
        (IPOPT on ``min z.(Mz+q), z >= 0, Mz+q >= 0``) is a local method.
    atol : float
        Complementarity tolerance of the re-check (interior-point and NLP
        routes are checked at ``1e3`` and ``1e4`` times it).

    Examples
    --------
    >>> import numpy as np
    >>> M, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-1.0, -1.0])
    >>> [solve_lcp(M, q, method=k).z.round(6).tolist() for k in ("lemke", "qp", "casadi-qp")]
    [[0.333333, 0.333333], [0.333333, 0.333333], [0.333333, 0.333333]]
    """
    start = time.perf_counter()
    mm, qq = _validate(m, q)
    if method == "lemke":
        return lemke(mm, qq, atol=atol)
    if method == "qp":
        return _solve_qp_clarabel(mm, qq, atol, start)
    if method in ("casadi-qp", "casadi-nlp"):
        return _solve_casadi(mm, qq, method, atol, start)
    raise ValidationError(
        f"Expected method 'lemke', 'qp', 'casadi-qp' or 'casadi-nlp', got {method!r}"
    )


def all_lcp_solutions(
    m: ArrayLike, q: ArrayLike, *, max_size: int = 16, atol: float = LCP_ATOL
) -> list[FloatArray]:
    """Every solution of a small LCP at a complementary basis (``2^n`` bases).

    For each index set ``S`` the candidate has ``w_S = 0`` and ``z`` zero off
    ``S``: it solves ``M_SS z_S = -q_S`` and is kept when ``z >= 0`` and
    ``w >= 0``. Singular ``M_SS`` are solved by least squares and kept only if
    the equations hold. This finds every solution for nondegenerate LCPs
    (whose solution set is finite); solution continua are represented by their
    basic points. Used to show the non-uniqueness behind Painlevé's paradoxes.

    Raises
    ------
    ValidationError
        If ``n > max_size`` (the enumeration is exponential).

    Examples
    --------
    ``M = [[1, 2], [2, 1]]`` (not a P-matrix) with ``q = (-1, -1)`` has three solutions:

    >>> import numpy as np
    >>> sols = all_lcp_solutions([[1.0, 2.0], [2.0, 1.0]], [-1.0, -1.0])
    >>> sorted(np.round(s, 6).tolist() for s in sols)
    [[0.0, 1.0], [0.333333, 0.333333], [1.0, 0.0]]
    """
    mm, qq = _validate(m, q)
    n = qq.shape[0]
    if n > max_size:
        raise ValidationError(f"Expected n <= max_size = {max_size} for enumeration, got {n}")
    scale = max(1.0, float(np.abs(mm).max()), float(np.abs(qq).max()))
    tol = atol * scale
    found: list[FloatArray] = []
    for size in range(n + 1):
        for subset in itertools.combinations(range(n), size):
            idx = list(subset)
            z = np.zeros(n)
            if idx:
                sub = mm[np.ix_(idx, idx)]
                sol, *_ = np.linalg.lstsq(sub, -qq[idx], rcond=None)
                if float(np.abs(sub @ sol + qq[idx]).max()) > tol * max(
                    1.0, float(np.abs(sol).max())
                ):
                    continue
                z[idx] = sol
            w = mm @ z + qq
            if float(z.min()) < -tol or float(w.min()) < -tol:
                continue
            z = np.maximum(z, 0.0) + 0.0
            if not any(np.allclose(z, f, atol=math.sqrt(tol)) for f in found):
                found.append(frozen_copy(z))
    return found
