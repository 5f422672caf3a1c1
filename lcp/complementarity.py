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
  complementarity form); when a route fails, or finds no solution, Lemke decides.
* :func:`all_lcp_solutions` enumerates the complementary bases of a small LCP
  to expose non-uniqueness.

Every answer is re-checked before it is returned, with a scale-free residual
(:func:`lcp_relative_residual`: each ``w_i`` against ``(|M| |z| + |q|)_i``, each
``z_i`` against ``max |z|``), so that ``lemke(s M, t q)`` answers ``z t / s`` for
any scales and a ``z`` that misses the check is never ``SOLVED`` (it is
``INACCURATE``). "No solution" is ``INFEASIBLE`` only with a re-checked
certificate ``infeasibility``: a Farkas vector ``y >= 0`` with ``M' y <= 0`` and
``q . y < 0``, which proves ``{z >= 0, M z + q >= 0}`` empty (for any ``z >= 0``,
``y . (M z + q) = (M' y) . z + q . y < 0``). For copositive-plus ``M`` Lemke's
secondary ray supplies it: at a ray ``(z + l z_h, w + l w_h, z0 + l z0_h)``,
complementarity along the ray gives ``z_h' M z_h + z0_h d . z_h = 0``, so
copositivity forces ``z0_h = 0`` and ``z_h' M z_h = 0``, copositive-plus then
``M' z_h = -M z_h = -w_h <= 0``, and ``z_h . w = 0`` gives
``q . z_h = -z0 d . z_h < 0`` (Cottle, Pang and Stone, thm. 4.4.12). Otherwise a
Farkas LP is tried; a ray without a certificate is ``RAY_TERMINATION`` ("a ray,
not a proof": undecided).

Examples
--------
>>> import numpy as np
>>> from mechmanip.lcp.complementarity import lemke
>>> r = lemke(np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0]))
>>> r.status, r.z.round(12) + 0.0
(<Status.HOLDS: 'holds'>, array([1.33333333, 2.33333333]))
>>> r.holds, r.stats.solver, r.stats.iterations, r.relative_residual < 1e-15
(True, 'lemke/numba', 3, True)

Results follow the package's protocol (:mod:`mechmanip.results`): ``status``
is a :class:`~mechmanip.results.Status` (``SOLVED``, ``INFEASIBLE``,
``RAY_TERMINATION``, ``ITERATION_LIMIT``, ``INACCURATE``; ``SOLVED`` and
``INFEASIBLE`` are aliases of ``HOLDS`` and ``FAILS``), the decision is
``.holds``, the certificates are ``z`` and ``infeasibility`` and ``stats`` says
what ran. The old names (``LCPStatus``, ``.solved``, ``.iterations``,
``.method``, ``.seconds``; the keywords ``max_iter``, ``pivot_tol``,
``tie_tol``, ``atol``) warn and go in the next release.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._deprecation import module_getattr, renamed_keywords, warn_deprecated
from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.lcp._lemke_kernel import (
    CODE_RAY,
    CODE_SOLVED,
    HAVE_NUMBA,
    lemke_kernel,
    residuals,
)
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.solvers import solve_conic, solve_lp
from mechmanip.tolerances import (
    LCP_ATOL,
    LCP_NLP_SOLVER_ATOL,
    LCP_QP_SOLVER_ATOL,
    LCP_RTOL,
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
    "lcp_relative_residual",
    "lcp_residual",
    "lemke",
    "solve_lcp",
]

#: Deprecated names of this module (removed in the next release).
__getattr__ = module_getattr(
    "mechmanip.lcp.complementarity", {"LCPStatus": ("mechmanip.results", "Status")}
)

#: Renamed keywords of :func:`lemke`: old spelling -> the tolerance table's spelling.
_LEMKE_RENAMED = {
    "max_iter": "max_iterations",
    "pivot_tol": "pivot_atol",
    "tie_tol": "tie_atol",
    "atol": "rtol",
}


def _warn_moved(old: str, new: str) -> None:
    warn_deprecated(f"LCPResult.{old}", f"LCPResult.{new}", stacklevel=4)


@dataclass(frozen=True, slots=True, eq=False)
class LCPResult(Decision, ArrayValue):
    """The outcome of an LCP solve.

    Attributes
    ----------
    status : Status
        ``SOLVED`` (alias of ``HOLDS``: ``z`` passed its scale-free re-check),
        ``INFEASIBLE`` (alias of ``FAILS``: no solution, proved by
        ``infeasibility``), ``RAY_TERMINATION`` (Lemke ended on a secondary ray
        and no certificate exists: "a ray, not a proof", undecided),
        ``ITERATION_LIMIT`` (alias of ``LIMIT``) or ``INACCURATE`` (a ``z`` that
        failed its re-check).
    z, w : numpy.ndarray
        The certificate ``z`` and ``w = M z + q`` (for a ray or a limit: the
        last basic point).
    residual : float
        ``max(|min(z, 0)|, |min(w, 0)|, |z . w|)`` in the data's units (``inf``
        when it overflows): :func:`lcp_residual`.
    stats : SolverStats
        ``solver``: ``"lemke/numba"``, ``"lemke/python"`` (with
        ``" (covering 2)"`` for the second Lemke attempt), ``"highs (Farkas
        LP)"``, ``"clarabel-qp"``, ``"casadi-qp"`` or ``"casadi-nlp"``; the
        solver's own status word; pivots or solver iterations; seconds; the
        ``attempts`` when a first method did not answer; ``inaccurate`` when
        Clarabel flagged its answer.
    relative_residual : float
        The scale-free residual of the re-check (:func:`lcp_relative_residual`).
    infeasibility : numpy.ndarray or None
        For ``INFEASIBLE``: ``y >= 0`` (largest entry 1) with ``M' y <= 0`` and
        ``q . y < 0`` (each within ``rtol`` of ``|M|' y`` and ``|q| . y``),
        which proves ``{z >= 0, M z + q >= 0}`` empty; otherwise None.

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
    relative_residual: float = math.nan
    infeasibility: FloatArray | None = None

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

    In the units of the data (not scale-free: see :func:`lcp_relative_residual`);
    ``inf`` when it overflows.

    Examples
    --------
    >>> import numpy as np
    >>> lcp_residual(np.eye(1), np.array([-1.0]), np.array([1.0]))
    0.0
    """
    mm, qq = _validate(m, q)
    zz = as_finite_array(z, name="z", shape=(qq.shape[0],))
    return _absolute_residual(mm @ zz + qq, zz)


def _absolute_residual(w: FloatArray, z: FloatArray) -> float:
    with np.errstate(all="ignore"):
        value = max(0.0, -float(z.min()), -float(w.min()), abs(float(z @ w)))
    return value if math.isfinite(value) else math.inf


def lcp_relative_residual(m: ArrayLike, q: ArrayLike, z: ArrayLike) -> float:
    """Scale-free residual ``max_i |min(z_i / |z|_inf, w_i / (|M| |z| + |q|)_i)|``.

    ``w = M z + q``; each ``w_i`` is measured against the magnitude of the terms
    it sums (so rounding in ``M z + q`` counts as ``~1e-16``), each ``z_i``
    against the largest entry of ``z``. It is unchanged by ``(M, q) -> (s M, t q)``
    with ``z -> z t / s`` and by scaling rows of ``(M, q)``, and is ``inf`` (a
    failed check) when anything overflows. Lemke's and the QP routes' answers
    are re-checked with it (:data:`~mechmanip.tolerances.LCP_RTOL`).

    Examples
    --------
    >>> import numpy as np
    >>> M, q = 1e13 * np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0])
    >>> float(lcp_relative_residual(M, q, np.array([4.0, 7.0]) / 3e13)) < 1e-15
    True
    >>> lcp_relative_residual(M, q, np.array([0.0, 3e-13]))  # the old, wrong answer
    0.25
    """
    mm, qq = _validate(m, q)
    zz = as_finite_array(z, name="z", shape=(qq.shape[0],))
    return _relative_residual(mm, qq, zz)[1]


def _relative_residual(m: FloatArray, q: FloatArray, z: FloatArray) -> tuple[FloatArray, float]:
    w, relative, _ = residuals(m, q, np.ascontiguousarray(z))
    return w, relative


def _farkas_holds(m: FloatArray, q: FloatArray, y: FloatArray, rtol: float) -> bool:
    """Whether ``y >= 0`` proves ``{z >= 0, M z + q >= 0}`` empty (see :class:`LCPResult`)."""
    with np.errstate(all="ignore"):
        top = float(y.max()) if y.size else 0.0
        if not (math.isfinite(top) and top > 0.0) or float(y.min()) < 0.0:
            return False
        y = y / top
        g = m.T @ y
        qy = float(q @ y)
        ok = bool(np.all(g <= rtol * (np.abs(m).T @ y))) and qy < -rtol * float(np.abs(q) @ y)
    return ok and math.isfinite(qy)


def _farkas_lp(m: FloatArray, q: FloatArray) -> FloatArray | None:
    """A Farkas vector from an LP (HiGHS): ``y >= 0, M' y <= 0, q . y <= -1``, or None."""
    n = q.shape[0]
    mu = float(np.abs(m).max()) or 1.0
    beta = float(np.abs(q).max()) or 1.0
    a_ub = np.vstack([m.T / mu, (q / beta)[None, :]])
    b_ub = np.concatenate([np.zeros(n), [-1.0]])
    sol = solve_lp(np.zeros(n), a_ub=a_ub, b_ub=b_ub, bounds=(0, None))
    if sol.status is not Status.OPTIMAL or sol.x is None:
        return None
    return np.maximum(np.asarray(sol.x, dtype=np.float64), 0.0)


def _polish(m: FloatArray, q: FloatArray, z: FloatArray, support: np.ndarray) -> FloatArray:
    """Newton steps on the complementary basis ``w_S = 0``, ``z = 0`` off ``S``."""
    idx = np.flatnonzero(support)
    out = np.where(support, z, 0.0)
    if idx.size == 0:
        return out
    sub = m[np.ix_(idx, idx)]
    with np.errstate(all="ignore"):
        for _ in range(2):
            w = m @ out + q
            step = np.linalg.lstsq(sub, -w[idx], rcond=None)[0]
            out[idx] = np.maximum(out[idx] + step, 0.0)
    return out


def _make(
    m: FloatArray,
    q: FloatArray,
    z: FloatArray,
    status: Status,
    stats: SolverStats,
    start: float,
    rtol: float,
    infeasibility: FloatArray | None = None,
) -> LCPResult:
    """The result, after the re-check: SOLVED only if ``z`` passes, INFEASIBLE only with a
    certificate that passes."""
    z = np.where(np.abs(z) <= 0.0, 0.0, z) + 0.0
    w, relative, absolute = residuals(m, q, z)
    word = stats.status
    if status is Status.SOLVED and not relative <= rtol:
        status, word = Status.INACCURATE, f"{word}; re-check failed (residual {relative:.2g})"
    if status is Status.INFEASIBLE and (
        infeasibility is None or not _farkas_holds(m, q, infeasibility, rtol)
    ):
        status, word, infeasibility = Status.RAY_TERMINATION, f"{word}; not a proof", None
    stats = SolverStats(
        stats.solver, word, stats.iterations, time.perf_counter() - start,
        stats.attempts, stats.inaccurate,
    )  # fmt: skip
    cert = None if infeasibility is None else frozen_copy(infeasibility / infeasibility.max())
    z.setflags(write=False)
    w.setflags(write=False)
    return LCPResult(status, z, w, absolute, stats, relative, cert)


def _lemke_attempts(
    m: FloatArray,
    q: FloatArray,
    covering: FloatArray,
    use_covering: bool,
    limit: int,
    pivot_atol: float,
    tie_atol: float,
    rtol: float,
    compiled: bool,
    start: float,
) -> LCPResult:
    """Lemke, then Lemke with another covering vector, then a Farkas LP: the first that
    answers (a re-checked z or a re-checked certificate) is returned."""
    n = q.shape[0]
    method = "lemke" + ("/numba" if compiled and HAVE_NUMBA else "/python")
    other = 1.0 + np.arange(n, dtype=np.float64) % 7 / 7.0  # any d > 0 is a covering vector
    plan = ((method, covering, use_covering), (f"{method} (covering 2)", other, True))
    tried: list[str] = []
    kept: tuple[Status, FloatArray, str, int, str] | None = None
    for label, d, use_d in plan:
        tried.append(label)
        z, ray, pivots, code = lemke_kernel(m, q, d, use_d, limit, pivot_atol, tie_atol,
                                            compiled=compiled)  # fmt: skip
        attempts = tuple(tried) if len(tried) > 1 else ()
        if code == CODE_SOLVED:
            if _relative_residual(m, q, z)[1] <= rtol:
                stats = SolverStats(label, "solved", pivots, attempts=attempts)
                return _make(m, q, z, Status.SOLVED, stats, start, rtol)
            polished = _polish(m, q, z, z > 0.0)
            if _relative_residual(m, q, polished)[1] <= rtol:
                stats = SolverStats(label, "solved (refined on its basis)", pivots,
                                    attempts=attempts)  # fmt: skip
                return _make(m, q, polished, Status.SOLVED, stats, start, rtol)
            if kept is None or kept[0] is not Status.INACCURATE:
                kept = (Status.INACCURATE, z, "solved", pivots, label)
        elif code == CODE_RAY:
            if _farkas_holds(m, q, ray, rtol):
                word = "ray termination: the ray's z-part proves no solution"
                stats = SolverStats(label, word, pivots, attempts=attempts)
                return _make(m, q, z, Status.INFEASIBLE, stats, start, rtol, ray)
            if kept is None or kept[0] is Status.ITERATION_LIMIT:
                kept = (Status.RAY_TERMINATION, z, "ray termination", pivots, label)
        elif kept is None:
            kept = (Status.ITERATION_LIMIT, z, "iteration limit", pivots, label)
    assert kept is not None
    status, z, word, pivots, label = kept
    if status is Status.RAY_TERMINATION:  # no certificate from the rays: ask an LP
        tried.append("highs (Farkas LP)")
        farkas = _farkas_lp(m, q)
        if farkas is not None and _farkas_holds(m, q, farkas, rtol):
            word = "ray termination; a Farkas LP proves no solution"
            stats = SolverStats("highs (Farkas LP)", word, pivots, attempts=tuple(tried))
            return _make(m, q, z, Status.INFEASIBLE, stats, start, rtol, farkas)
        word = "ray termination; {z >= 0, Mz + q >= 0} is feasible: a ray, not a proof"
    stats = SolverStats(label, word, pivots, attempts=tuple(tried))
    return _make(m, q, z, status, stats, start, rtol)


def lemke(
    m: ArrayLike,
    q: ArrayLike,
    *,
    covering: ArrayLike | None = None,
    max_iterations: int | None = None,
    pivot_atol: float = LEMKE_PIVOT_ATOL,
    tie_atol: float = LEMKE_TIE_ATOL,
    rtol: float = LCP_RTOL,
    compiled: bool = True,
    validate: bool = True,
    **deprecated: Any,
) -> LCPResult:
    """Solve the LCP ``(M, q)`` by Lemke's complementary pivoting.

    The data are first equilibrated by powers of two (rows and columns of ``M``
    to magnitude ~1, ``max(-q)`` to 1; see :mod:`mechmanip.lcp._lemke_kernel`),
    so the pivot and tie tolerances are relative to the problem's scale and
    ``lemke(s * M, t * q).z == lemke(M, q).z * t / s``. The answer is then
    re-checked against the original data with :func:`lcp_relative_residual`.
    When an attempt fails (a ``z`` that misses the re-check even after Newton
    steps on its basis, or a ray whose ``z``-part is no certificate) Lemke runs
    again with another covering vector, and a ray without a certificate is
    finally settled by a Farkas LP; ``stats.attempts`` lists what ran.

    Parameters
    ----------
    m : array_like, shape (n, n)
    q : array_like, shape (n,)
    covering : array_like, shape (n,), optional
        Covering vector ``d > 0`` (default all ones in the equilibrated problem).
    max_iterations : int, optional
        Pivot bound (default ``50 n + 100``). Old spelling ``max_iter`` (deprecated).
    pivot_atol : float
        Entries of the equilibrated tableau at or below this are not pivots
        (:data:`~mechmanip.tolerances.LEMKE_PIVOT_ATOL`, ``1e-12``). Old spelling
        ``pivot_tol`` (deprecated).
    tie_atol : float
        Ratios within this (relative) are ties, broken lexicographically
        (:data:`~mechmanip.tolerances.LEMKE_TIE_ATOL`, ``1e-12``). Old spelling
        ``tie_tol`` (deprecated).
    rtol : float
        Tolerance of the scale-free re-checks (:data:`~mechmanip.tolerances.LCP_RTOL`).
        Old spelling ``atol`` (deprecated).
    compiled : bool
        Use the numba-compiled kernel when numba is installed (default).
    validate : bool
        ``False`` skips input validation: for trusted callers in a loop (the
        simulator), which must pass C-contiguous finite float64 arrays of
        shapes ``(n, n)``, ``(n,)`` and a positive covering vector. The answer is
        re-checked all the same.

    Returns
    -------
    LCPResult
        ``SOLVED`` (``z`` re-checked), ``INFEASIBLE`` (with the re-checked
        certificate ``infeasibility``), ``RAY_TERMINATION`` (a ray and no
        certificate: for an ``M`` that is not copositive-plus the LCP may still be
        feasible, "a ray, not a proof"), ``ITERATION_LIMIT`` or ``INACCURATE``
        (a ``z`` that failed its re-check); ``stats.iterations`` is the pivot count.

    Raises
    ------
    ValidationError
        Bad shapes, NaN, a non-positive covering vector.

    Examples
    --------
    A P-matrix LCP has a unique solution, at every scale:

    >>> import numpy as np
    >>> r = lemke([[1.0, 0.0], [0.0, 1.0]], [-1.0, 2.0])
    >>> r.z, r.w
    (array([1., 0.]), array([0., 2.]))
    >>> M, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0])
    >>> lemke(1e13 * M, q).z * 1e13 / lemke(M, q).z
    array([1., 1.])

    With ``M = -I`` and ``q = (1, -1)`` no solution exists: Lemke ends on a ray
    whose ``z``-part ``y`` proves it (``y >= 0``, ``M' y <= 0``, ``q . y < 0``):

    >>> r = lemke([[-1.0, 0.0], [0.0, -1.0]], [1.0, -1.0])
    >>> r.status, r.infeasibility
    (<Status.FAILS: 'fails'>, array([0., 1.]))
    """
    start = time.perf_counter()
    if deprecated:
        renamed = renamed_keywords("lemke", deprecated, _LEMKE_RENAMED)
        max_iterations = renamed.get("max_iterations", max_iterations)
        pivot_atol = renamed.get("pivot_atol", pivot_atol)
        tie_atol = renamed.get("tie_atol", tie_atol)
        rtol = renamed.get("rtol", rtol)
    if validate:
        mm, qq = _validate(m, q)
        n = qq.shape[0]
        d = (
            np.ones(n)
            if covering is None
            else as_finite_array(covering, name="covering", shape=(n,))
        )
        if np.any(d <= 0.0):
            raise ValidationError("Expected a covering vector with every entry > 0")
        limit = 50 * n + 100 if max_iterations is None else int(max_iterations)
        if limit < 1:
            raise ValidationError(f"Expected max_iterations >= 1, got {max_iterations!r}")
    else:
        mm, qq = m, q  # type: ignore[assignment]
        n = qq.shape[0]
        d = np.ones(n) if covering is None else covering  # type: ignore[assignment]
        limit = 50 * n + 100 if max_iterations is None else int(max_iterations)
    if float(qq.min()) >= 0.0:
        method = "lemke" + ("/numba" if compiled and HAVE_NUMBA else "/python")
        stats = SolverStats(method, "solved (q >= 0)", 0)
        return _make(mm, qq, np.zeros(n), Status.SOLVED, stats, start, rtol)
    return _lemke_attempts(
        mm, qq, d, covering is not None, limit, pivot_atol, tie_atol, rtol, compiled, start
    )


def _check_psd(m: FloatArray, method: str) -> FloatArray:
    """The symmetric M of a QP route, or a ValidationError naming what is wrong."""
    top = float(np.abs(m).max())
    if float(np.abs(m - m.T).max()) > SYMMETRY_RTOL * top:
        raise ValidationError(
            f"Expected a symmetric M for method={method!r} (the LCP is a QP's optimality "
            "system only then); use method='lemke'"
        )
    sym = 0.5 * (m + m.T)
    low = float(np.linalg.eigvalsh(sym).min()) if top > 0.0 else 0.0
    if low < -RANK_RTOL * top:
        raise ValidationError(
            f"Expected a positive-semidefinite M for method={method!r}, got smallest "
            f"eigenvalue {low:.3g} (the QP is not convex); use method='lemke'"
        )
    return sym


def _scaled(m: FloatArray, q: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """``(M / mu, q / beta, beta / mu)``: the LCP normalised to ``max|M| = max|q| = 1``."""
    mu = float(np.abs(m).max()) or 1.0
    beta = float(np.abs(q).max()) or 1.0
    return m / mu, q / beta, beta / mu


def _routed(
    m: FloatArray, q: FloatArray, z: FloatArray | None, stats: SolverStats, rtol: float,
    start: float,
) -> LCPResult:  # fmt: skip
    """A QP/NLP route's answer, re-checked (and polished on its basis); without one, Lemke."""
    if z is None:  # the route failed or calls the LCP unsolvable: Lemke decides, with proof
        r = lemke(m, q, rtol=rtol, validate=False)
        tried = (stats.solver, *(r.stats.attempts or (r.stats.solver,)))
        word = f"{r.stats.status} (after {stats.solver}: {stats.status})"
        new = SolverStats(r.stats.solver, word, r.stats.iterations, attempts=tried)
        return _make(m, q, r.z, r.status, new, start, rtol, r.infeasibility)
    z = np.maximum(z, 0.0)
    w, relative = _relative_residual(m, q, z)
    if relative > rtol:
        size = np.abs(m) @ z + np.abs(q)
        top = float(z.max()) or 1.0
        polished = _polish(m, q, z, z / top > np.divide(w, size, out=np.zeros_like(w),
                                                         where=size > 0.0))  # fmt: skip
        if _relative_residual(m, q, polished)[1] <= rtol:
            z = polished
            stats = SolverStats(stats.solver, f"{stats.status} (polished on its basis)",
                                stats.iterations, inaccurate=stats.inaccurate)  # fmt: skip
    return _make(m, q, z, Status.SOLVED, stats, start, rtol)


def _solve_qp_clarabel(m: FloatArray, q: FloatArray, rtol: float, start: float) -> LCPResult:
    import clarabel
    from scipy import sparse

    n = q.shape[0]
    ms, qs, unit = _scaled(_check_psd(m, "qp"), q)
    sol = solve_conic(
        sparse.triu(sparse.csc_matrix(ms)).tocsc(), qs, -sparse.identity(n, format="csc"),
        np.zeros(n), [clarabel.NonnegativeConeT(n)],
        settings={"tol_feas": LCP_QP_SOLVER_ATOL, "tol_gap_abs": LCP_QP_SOLVER_ATOL,
                  "tol_gap_rel": LCP_QP_SOLVER_ATOL},
    )  # fmt: skip
    stats = SolverStats(
        "clarabel-qp", sol.stats.status, sol.stats.iterations, inaccurate=sol.stats.inaccurate
    )
    z = sol.x * unit if sol.status is Status.OPTIMAL else None
    return _routed(m, q, z, stats, rtol, start)


def _solve_casadi(
    m: FloatArray, q: FloatArray, method: str, rtol: float, start: float
) -> LCPResult:
    import casadi as ca

    n = q.shape[0]
    if method == "casadi-qp":
        ms, qs, unit = _scaled(_check_psd(m, method), q)
        # the low-level conic interface: numeric data, no symbolic graph to build
        h = ca.DM(ms)
        a = ca.DM(0, n)
        solver = ca.conic("lcp", "daqp", {"h": h.sparsity(), "a": a.sparsity()},
                          {"error_on_fail": False})  # fmt: skip
        sol = solver(h=h, g=ca.DM(qs), a=a, lbx=ca.DM.zeros(n), ubx=ca.DM.inf(n))
    else:
        ms, qs, unit = _scaled(m, q)
        z = ca.SX.sym("z", n)
        mz = ca.DM(ms) @ z + ca.DM(qs)
        nlp = {"x": z, "f": ca.dot(z, mz), "g": mz}
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": LCP_NLP_SOLVER_ATOL,
                "error_on_fail": False}  # fmt: skip
        solver = ca.nlpsol("lcp", "ipopt", nlp, opts)
        sol = solver(lbx=0, lbg=0, x0=np.ones(n))
    info = solver.stats()
    success = bool(info.get("success", False))
    word = str(info.get("return_status", "success" if success else "failed"))
    stats = SolverStats(method, word, int(info.get("iter_count", 0)))
    zz = np.asarray(sol["x"], dtype=np.float64).reshape(n) * unit
    return _routed(m, q, zz if success and np.all(np.isfinite(zz)) else None, stats, rtol, start)


def solve_lcp(
    m: ArrayLike,
    q: ArrayLike,
    *,
    method: str = "lemke",
    rtol: float = LCP_RTOL,
    **deprecated: Any,
) -> LCPResult:
    """Solve the LCP ``(M, q)`` by the chosen method (see the module docstring).

    Parameters
    ----------
    method : {"lemke", "qp", "casadi-qp", "casadi-nlp"}
        ``"qp"`` and ``"casadi-qp"`` need symmetric positive-semidefinite ``M``
        (refused otherwise); ``"casadi-nlp"`` (IPOPT on ``min z.(Mz+q), z >= 0,
        Mz+q >= 0``) is a local method. The QP and NLP data are normalised to
        ``max|M| = max|q| = 1`` first.
    rtol : float
        Tolerance of the scale-free re-check (:func:`lcp_relative_residual`,
        :data:`~mechmanip.tolerances.LCP_RTOL`). An interior-point or NLP answer
        that misses it is polished by Newton steps on its complementary basis;
        one that still misses it is ``INACCURATE``. When the route fails or finds
        no solution, Lemke decides (a solution or a re-checked certificate) and
        ``stats.attempts`` records both. Old spelling ``atol`` (deprecated).

    Examples
    --------
    >>> import numpy as np
    >>> M, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-1.0, -1.0])
    >>> [solve_lcp(M, q, method=k).z.round(6).tolist() for k in ("lemke", "qp", "casadi-qp")]
    [[0.333333, 0.333333], [0.333333, 0.333333], [0.333333, 0.333333]]
    >>> r = solve_lcp(np.zeros((1, 1)), [-1.0], method="qp")  # unbounded QP: Lemke's proof
    >>> r.status, r.stats.attempts, r.infeasibility
    (<Status.FAILS: 'fails'>, ('clarabel-qp', 'lemke/numba'), array([1.]))
    """
    start = time.perf_counter()
    if deprecated:
        rtol = renamed_keywords("solve_lcp", deprecated, {"atol": "rtol"}).get("rtol", rtol)
    mm, qq = _validate(m, q)
    if method == "lemke":
        return lemke(mm, qq, rtol=rtol)
    if method == "qp":
        return _solve_qp_clarabel(mm, qq, rtol, start)
    if method in ("casadi-qp", "casadi-nlp"):
        return _solve_casadi(mm, qq, method, rtol, start)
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
