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
(<Status.HOLDS: 'holds'>, array([1.33333333, 2.33333333]))
>>> r.holds, r.stats.solver, r.stats.iterations
(True, 'lemke/numba', 3)

Results follow the package's protocol (:mod:`mechmanip.results`): ``status``
is a :class:`~mechmanip.results.Status` (``SOLVED``, ``RAY_TERMINATION``,
``ITERATION_LIMIT``, ``INFEASIBLE``: aliases of ``HOLDS``, ``RAY_TERMINATION``,
``LIMIT``, ``FAILS``), the decision is ``.holds``, the certificate is ``z`` and
``stats`` says what ran. The old names (``LCPStatus``, ``.solved``,
``.iterations``, ``.method``, ``.seconds``; the keywords ``max_iter``,
``pivot_tol``, ``tie_tol``) warn and go in the next release.
"""

from __future__ import annotations

import itertools
import math
import time
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.lcp._lemke_kernel import (
    CODE_ITERATION_LIMIT,
    CODE_RAY,
    CODE_SOLVED,
    HAVE_NUMBA,
    lemke_kernel,
)
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.tolerances import (
    LCP_ATOL,
    LCP_NLP_CHECK_FACTOR,
    LCP_NLP_SOLVER_ATOL,
    LCP_QP_CHECK_FACTOR,
    LCP_QP_SOLVER_ATOL,
    LEMKE_PIVOT_ATOL,
    LEMKE_TIE_ATOL,
    RANK_RTOL,
    SYMMETRY_RTOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, frozen_copy

__all__ = [
    "LCP_ATOL",
    "LCPResult",
    "all_lcp_solutions",
    "lcp_residual",
    "lemke",
    "solve_lcp",
]

#: Deprecated names of this module (removed in the next release).
__getattr__ = module_getattr(
    "mechmanip.lcp.complementarity", {"LCPStatus": ("mechmanip.results", "Status")}
)

#: Renamed keywords of :func:`lemke`: old spelling -> the tolerance table's spelling.
_LEMKE_RENAMED = {"max_iter": "max_iterations", "pivot_tol": "pivot_atol", "tie_tol": "tie_atol"}


def _renamed_keywords(
    function: str, given: dict[str, Any], renamed: dict[str, str]
) -> dict[str, Any]:
    """Map old keyword spellings to new ones, warning once per old keyword used."""
    out: dict[str, Any] = {}
    for old, value in given.items():
        if old not in renamed:
            raise TypeError(f"{function}() got an unexpected keyword argument {old!r}")
        warnings.warn(
            f"{function}(..., {old}=) is deprecated; use {renamed[old]}= "
            "(the old keyword goes in the next release)",
            DeprecationWarning,
            stacklevel=3,
        )
        out[renamed[old]] = value
    return out


def _warn_moved(old: str, new: str) -> None:
    warnings.warn(
        f"LCPResult.{old} is deprecated; use LCPResult.{new} "
        "(the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=3,
    )


@dataclass(frozen=True, slots=True, eq=False)
class LCPResult(Decision, ArrayValue):
    """The outcome of an LCP solve.

    Attributes
    ----------
    status : Status
        ``SOLVED`` (alias of ``HOLDS``: ``z`` passed its re-check),
        ``RAY_TERMINATION`` (Lemke ended on a secondary ray: for copositive-plus
        ``M`` there is no solution), ``ITERATION_LIMIT`` (alias of ``LIMIT``) or
        ``INFEASIBLE`` (alias of ``FAILS``: the QP route found the LCP unsolvable,
        or the CasADi route failed).
    z, w : numpy.ndarray
        The certificate ``z`` and ``w = M z + q`` (for a ray or a limit: the
        last basic point).
    residual : float
        ``max(|min(z, 0)|, |min(w, 0)|, |z . w|)``, re-checked in NumPy.
    stats : SolverStats
        ``solver``: ``"lemke/numba"``, ``"lemke/python"``, ``"clarabel-qp"``,
        ``"casadi-qp"`` or ``"casadi-nlp"``; the solver's own status word;
        pivots or solver iterations; seconds; ``inaccurate`` when Clarabel
        flagged its answer.

    Examples
    --------
    >>> import numpy as np
    >>> r = lemke(np.eye(2), np.array([1.0, 2.0]))
    >>> r.z, r.holds, r.stats.status
    (array([0., 0.]), True, 'solved (q >= 0)')
    """

    status: Status
    z: FloatArray
    w: FloatArray
    residual: float
    stats: SolverStats

    @property
    def solved(self) -> bool:
        """Deprecated: :attr:`holds`."""
        return self._deprecated_holds("solved")

    @property
    def iterations(self) -> int:
        """Deprecated: ``stats.iterations``."""
        _warn_moved("iterations", "stats.iterations")
        return self.stats.iterations

    @property
    def method(self) -> str:
        """Deprecated: ``stats.solver``."""
        _warn_moved("method", "stats.solver")
        return self.stats.solver

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        _warn_moved("seconds", "stats.seconds")
        return self.stats.seconds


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
    status: Status,
    stats: SolverStats,
    start: float,
    atol: float,
) -> LCPResult:
    z = np.where(np.abs(z) <= 0.0, 0.0, z) + 0.0
    w = m @ z + q
    residual = max(
        float(max(0.0, -float(z.min()))), float(max(0.0, -float(w.min()))), abs(float(z @ w))
    )
    scale = max(1.0, float(np.abs(m).max()), float(np.abs(q).max()))
    if status is Status.SOLVED and residual > atol * scale * max(1.0, float(np.abs(z).max())):
        raise CertificateError(
            f"{stats.solver}: the solution fails its complementarity check "
            f"(residual {residual:.3g})"
        )
    stats = SolverStats(
        stats.solver, stats.status, stats.iterations, time.perf_counter() - start,
        stats.attempts, stats.inaccurate,
    )  # fmt: skip
    return LCPResult(status, frozen_copy(z), frozen_copy(w), residual, stats)


#: Lemke kernel's termination code -> (status, the kernel's word for it).
_KERNEL_STATUS: dict[int, tuple[Status, str]] = {
    CODE_SOLVED: (Status.SOLVED, "solved"),
    CODE_RAY: (Status.RAY_TERMINATION, "ray termination"),
    CODE_ITERATION_LIMIT: (Status.ITERATION_LIMIT, "iteration limit"),
}


def lemke(
    m: ArrayLike,
    q: ArrayLike,
    *,
    covering: ArrayLike | None = None,
    max_iterations: int | None = None,
    pivot_atol: float = LEMKE_PIVOT_ATOL,
    tie_atol: float = LEMKE_TIE_ATOL,
    atol: float = LCP_ATOL,
    compiled: bool = True,
    **deprecated: Any,
) -> LCPResult:
    """Solve the LCP ``(M, q)`` by Lemke's complementary pivoting.

    Parameters
    ----------
    m : array_like, shape (n, n)
    q : array_like, shape (n,)
    covering : array_like, shape (n,), optional
        Covering vector ``d > 0`` (default all ones).
    max_iterations : int, optional
        Pivot bound (default ``50 n + 100``). Old spelling ``max_iter`` (deprecated).
    pivot_atol : float
        Tableau entries at or below this are not pivots
        (:data:`~mechmanip.tolerances.LEMKE_PIVOT_ATOL`, ``1e-12``; an absolute
        threshold: see issue 16 for scaling). Old spelling ``pivot_tol`` (deprecated).
    tie_atol : float
        Ratios within this are ties, broken lexicographically
        (:data:`~mechmanip.tolerances.LEMKE_TIE_ATOL`, ``1e-12``). Old spelling
        ``tie_tol`` (deprecated).
    atol : float
        Tolerance of the complementarity re-check, relative to the data
        (:data:`~mechmanip.tolerances.LCP_ATOL`).
    compiled : bool
        Use the numba-compiled kernel when numba is installed (default).

    Returns
    -------
    LCPResult
        ``SOLVED``, ``RAY_TERMINATION`` (no solution found: for copositive-plus
        ``M`` there is none) or ``ITERATION_LIMIT``; ``stats.iterations`` is
        the pivot count.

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
    <Status.RAY_TERMINATION: 'ray_termination'>
    """
    start = time.perf_counter()
    if deprecated:
        renamed = _renamed_keywords("lemke", deprecated, _LEMKE_RENAMED)
        max_iterations = renamed.get("max_iterations", max_iterations)
        pivot_atol = renamed.get("pivot_atol", pivot_atol)
        tie_atol = renamed.get("tie_atol", tie_atol)
    mm, qq = _validate(m, q)
    n = qq.shape[0]
    d = np.ones(n) if covering is None else as_finite_array(covering, name="covering", shape=(n,))
    if np.any(d <= 0.0):
        raise ValidationError("Expected a covering vector with every entry > 0")
    limit = 50 * n + 100 if max_iterations is None else int(max_iterations)
    if limit < 1:
        raise ValidationError(f"Expected max_iterations >= 1, got {max_iterations!r}")
    method = "lemke" + ("/numba" if compiled and HAVE_NUMBA else "/python")
    if float(qq.min()) >= 0.0:
        stats = SolverStats(method, "solved (q >= 0)", 0)
        return _finish(mm, qq, np.zeros(n), Status.SOLVED, stats, start, atol)
    basis, rhs, pivots, code = lemke_kernel(
        mm, qq, d, limit, pivot_atol, tie_atol, compiled=compiled
    )
    z = np.zeros(n)
    for row, var in enumerate(basis):
        if n <= var < 2 * n:
            z[var - n] = rhs[row]
    status, word = _KERNEL_STATUS[code]
    stats = SolverStats(method, word, pivots)
    return _finish(mm, qq, np.maximum(z, 0.0), status, stats, start, atol)


def _solve_qp_clarabel(m: FloatArray, q: FloatArray, atol: float, start: float) -> LCPResult:
    import clarabel
    from scipy import sparse

    n = q.shape[0]
    sym = 0.5 * (m + m.T)
    if float(np.abs(m - m.T).max()) > SYMMETRY_RTOL * max(1.0, float(np.abs(m).max())):
        raise ValidationError("Expected a symmetric M for method='qp' (use 'lemke' otherwise)")
    if float(np.linalg.eigvalsh(sym).min()) < -RANK_RTOL * max(1.0, float(np.abs(m).max())):
        raise ValidationError("Expected a positive-semidefinite M for method='qp'")
    sol = solve_conic(
        sparse.triu(sparse.csc_matrix(sym)).tocsc(), q, -sparse.identity(n, format="csc"),
        np.zeros(n), [clarabel.NonnegativeConeT(n)],
        settings={"tol_feas": LCP_QP_SOLVER_ATOL, "tol_gap_abs": LCP_QP_SOLVER_ATOL,
                  "tol_gap_rel": LCP_QP_SOLVER_ATOL},
    )  # fmt: skip
    stats = SolverStats(
        "clarabel-qp", sol.stats.status, sol.stats.iterations, inaccurate=sol.stats.inaccurate
    )
    if sol.status is Status.UNBOUNDED:  # an unbounded QP: the LCP has no solution
        return _finish(m, q, np.zeros(n), Status.INFEASIBLE, stats, start, atol)
    if sol.status is not Status.OPTIMAL:
        raise SolverError(f"Clarabel failed on the LCP's QP: status {sol.stats.status}")
    z = np.maximum(sol.x, 0.0)
    return _finish(m, q, z, Status.SOLVED, stats, start, LCP_QP_CHECK_FACTOR * atol)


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
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": LCP_NLP_SOLVER_ATOL,
                "error_on_fail": False}  # fmt: skip
        solver = ca.nlpsol("lcp", "ipopt", nlp, opts)
        sol = solver(lbx=0, lbg=0, x0=np.ones(n))
        stats = solver.stats()
    zz = np.maximum(np.asarray(sol["x"], dtype=np.float64).reshape(n), 0.0)
    success = bool(stats.get("success", False))
    word = str(stats.get("return_status", "success" if success else "failed"))
    info = SolverStats(method, word, int(stats.get("iter_count", 0)))
    if not success:
        return _finish(m, q, zz, Status.INFEASIBLE, info, start, atol)
    return _finish(m, q, zz, Status.SOLVED, info, start, LCP_NLP_CHECK_FACTOR * atol)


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
        routes are checked at :data:`~mechmanip.tolerances.LCP_QP_CHECK_FACTOR`
        (``1e3``) and :data:`~mechmanip.tolerances.LCP_NLP_CHECK_FACTOR`
        (``1e4``) times it).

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
