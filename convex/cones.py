"""Polyhedral convex cones by their generators (Mason 2001, section 5.2).

A cone ``pos(G)`` is the set of non-negative combinations of the rows of
``G`` (shape ``(k, d)``). Membership, and the full-space test of theorem 5.5,
are decided by one non-negative least-squares problem whose optimality
conditions are also the certificate:

* ``v`` is in ``pos(G)`` iff ``min_{x >= 0} |G^T x - v| = 0``; the minimiser
  ``x`` gives the multipliers. When the residual ``r = G^T x - v`` is not zero,
  the KKT conditions give ``G r >= 0`` and ``r . v = -|r|^2 < 0``: ``-r``
  separates ``v`` from the cone (Farkas's lemma).
* ``pos(G) = R^d`` iff ``rank G = d`` and ``-c`` is in ``pos(G)``, where
  ``c`` is the sum of the generators: then ``k = 1 + x`` is a strictly
  positive combination with ``G^T k = 0`` (theorem 5.5). Otherwise the
  residual (or a null vector of ``G^T`` when the rank is short) is a non-zero
  ``t`` with ``G t >= 0``: a direction no generator can oppose.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.cones import cone_contains, cone_is_full_space
>>> square = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
>>> cone_is_full_space(square).holds
True
>>> cone_contains(square[:2], [1.0, 2.0]).multipliers
array([1., 2.])

Both take a :class:`~mechmanip.convex.polyhedral.PolyhedralCone` as well as
the rows of ``G``, and return a :class:`~mechmanip.results.Decision` (``holds``,
``status``, ``stats``) with its proof under the canonical certificate names
(``multipliers``, ``separating_vector``).
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.optimize import nnls as _scipy_nnls

from mechmanip._values import ArrayValue
from mechmanip.convex.nnls import nnls_checked, reference_nnls
from mechmanip.convex.polyhedral import PolyhedralCone
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.solvers import LPSolution, solve_lp
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    GRAM_RANK_RTOL,
    HIGHS_FEASIBILITY_ATOL,
    RANK_RTOL,
    SCALE_FLOOR,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "CERTIFICATE_ATOL",
    "ConeMembership",
    "FullSpaceTest",
    "cone_contains",
    "cone_is_full_space",
    "full_space_test",
    "generator_matrix",
]

# HiGHS's default feasibility tolerances (1e-7) are looser than the certificate checks;
# near-degenerate cones (two nearly parallel generators) need the LPs solved tighter.
HIGHS_TIGHT = {
    "primal_feasibility_tolerance": HIGHS_FEASIBILITY_ATOL,
    "dual_feasibility_tolerance": HIGHS_FEASIBILITY_ATOL,
}


def generator_matrix(
    generators: ArrayLike | PolyhedralCone, *, name: str = "generators"
) -> FloatArray:
    """Validate cone generators as a finite ``(k, d)`` array with ``k >= 1``, ``d >= 1``.

    A :class:`~mechmanip.convex.polyhedral.PolyhedralCone` gives its generators
    (it must have them: :func:`mechmanip.convex.duality.cone_edges` finds the
    generators of a cone given by its faces).

    Examples
    --------
    >>> generator_matrix([[1, 0], [0, 1]]).shape
    (2, 2)
    >>> generator_matrix(PolyhedralCone.from_generators([[1.0, 2.0]]))
    array([[1., 2.]])
    """
    if isinstance(generators, PolyhedralCone):
        if generators.generators is None:
            raise ValidationError(
                "Expected a cone with generators, got one given by face normals only "
                "(cone_edges(cone).cone has both)"
            )
        generators = generators.generators
    g = as_finite_array(generators, name=name, shape=(None, None))
    if g.shape[0] == 0 or g.shape[1] == 0:
        raise ValidationError(
            f"Expected at least one generator of dimension >= 1, got shape {g.shape}"
        )
    return g


@dataclass(frozen=True, slots=True, eq=False)
class ConeMembership(ArrayValue, Decision):
    """Whether ``v`` is in ``pos(G)``, with the proof.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (``v`` is in the cone) or ``FAILS``; :attr:`holds` is the decision.
    multipliers : numpy.ndarray, shape (k,)
        Non-negative ``x`` minimising ``|G^T x - v|`` (``G^T x = v`` when it holds).
    separating_vector : numpy.ndarray, shape (d,) or None
        When ``v`` is outside: a unit ``y`` with ``G y >= 0`` and ``y . v < 0``
        (Farkas's lemma; :data:`mechmanip.results.CERTIFICATE_NAMES`).
    residual : float
        ``|G^T x - v|``.
    stats : SolverStats
        ``"nnls"`` (SciPy's NNLS, KKT-checked, with a BVLS fallback) or
        ``"highs"`` when the LP fallback answered (``attempts`` then lists both).

    Examples
    --------
    >>> m = cone_contains([[1.0, 0.0]], [-1.0, 0.0])
    >>> m.holds, m.separating_vector
    (False, array([1., 0.]))
    """

    status: Status
    multipliers: FloatArray
    separating_vector: FloatArray | None
    residual: float
    stats: SolverStats

    @property
    def separating(self) -> FloatArray | None:
        """Deprecated: ``-separating_vector`` (``G s <= 0``, ``s . v > 0``), the old sign."""
        warnings.warn(
            "ConeMembership.separating is deprecated; use .separating_vector, which has "
            "the opposite sign (G y >= 0, y . v < 0); the old name goes in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        y = self.separating_vector
        return None if y is None else frozen_copy(-y + 0.0)


@dataclass(frozen=True, slots=True, eq=False)
class FullSpaceTest(ArrayValue, Decision):
    """Whether ``pos(G) = R^d`` (theorem 5.5), with the proof.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (the generators positively span ``R^d``) or ``FAILS``.
    multipliers : numpy.ndarray or None
        When it holds: strictly positive ``k`` with ``G^T k = 0``, scaled to
        ``sum(k) = 1``.
    separating_vector : numpy.ndarray or None
        When not: a unit ``t`` with ``G t >= 0`` (no generator has a negative
        component along ``t``, so ``-t`` is not in the cone).
    margin : float
        ``min(k) * k.size`` (in ``(0, 1]``) when it holds; ``-|r| / |c|``, the
        relative residual of ``-c`` outside the cone, when it does not
        (``-1`` when the rank is short or there are at most ``d`` generators).
    rank : int
        Numerical rank of ``G``.
    stats : SolverStats
        ``"nnls"``, ``"bvls"`` (the reference solver, after a failed NNLS
        certificate), ``"highs"`` (the LP fallback near the boundary) or
        ``"closed-form"`` (at most ``d`` generators).

    Examples
    --------
    >>> cone_is_full_space([[1.0, 0.0], [0.0, 1.0]]).separating_vector
    array([0.70710678, 0.70710678])
    """

    status: Status
    multipliers: FloatArray | None
    separating_vector: FloatArray | None
    margin: float
    rank: int
    stats: SolverStats

    @property
    def escape(self) -> FloatArray | None:
        """Deprecated name of :attr:`separating_vector`."""
        warnings.warn(
            "FullSpaceTest.escape is deprecated; use .separating_vector "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.separating_vector

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warnings.warn(
            "FullSpaceTest.seconds is deprecated; use .stats.seconds "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.stats.seconds


def _scale(g: FloatArray) -> float:
    s = float(np.max(np.linalg.norm(g, axis=1)))
    return s if s > 0.0 else 1.0


def _nnls_stats(start: float, solver: str = "nnls", attempts: tuple[str, ...] = ()) -> SolverStats:
    return SolverStats(solver, "solved", 0, time.perf_counter() - start, attempts)


def _lp_stats(sol: LPSolution, start: float, attempts: tuple[str, ...]) -> SolverStats:
    s = sol.stats
    return SolverStats(
        "highs", s.status, s.iterations, time.perf_counter() - start, attempts, s.inaccurate
    )


def cone_contains(
    generators: ArrayLike | PolyhedralCone, v: ArrayLike, *, atol: float = CERTIFICATE_ATOL
) -> ConeMembership:
    """Decide ``v in pos(G)`` and return the multipliers or a separating vector.

    Parameters
    ----------
    generators : array_like, shape (k, d), or PolyhedralCone
        Rows are the cone's generators (a cone value must have generators).
    v : array_like, shape (d,)
    atol : float
        Membership holds when the residual is at most ``atol`` times
        ``max(|v|, max |g_i|)``.

    Returns
    -------
    ConeMembership

    Raises
    ------
    CertificateError
        If the separating vector fails its NumPy re-check.
    SolverError
        If HiGHS fails on the LP fallback.

    Examples
    --------
    >>> cone_contains([[1.0, 0.0], [1.0, 1.0]], [2.0, 1.0]).holds
    True
    """
    start = time.perf_counter()
    g = generator_matrix(generators)
    target = as_vector(v, g.shape[1], name="v")
    scale = max(_scale(g), float(np.linalg.norm(target)))
    try:
        x = nnls_checked(g.T, target)
    except SolverError:
        return _contains_lp(g, target, atol * scale, start)
    r = g.T @ x - target
    res = float(np.linalg.norm(r))
    if res <= atol * scale:
        return ConeMembership(Status.HOLDS, frozen_copy(x), None, res, _nnls_stats(start))
    y = r / res + 0.0  # G y >= 0 and y . v = -|r|^2 / |r| < 0 at a KKT point
    if np.any(g @ y < -atol * scale) or float(y @ target) >= 0.0:
        return _contains_lp(g, target, atol * scale, start)
    return ConeMembership(Status.FAILS, frozen_copy(x), frozen_copy(y), res, _nnls_stats(start))


def _contains_lp(g: FloatArray, target: FloatArray, tol: float, start: float) -> ConeMembership:
    """Membership by LP (HiGHS) when NNLS gives no checkable answer: the separation LP
    ``min y . v : G y >= 0, |y|_inf <= 1`` has optimum 0 exactly when ``v`` is in the cone."""
    k, d = g.shape
    sep = solve_lp(target, a_ub=-g, b_ub=np.zeros(k), bounds=[(-1.0, 1.0)] * d, options=HIGHS_TIGHT)
    if sep.status is not Status.OPTIMAL or sep.x is None:
        raise SolverError(
            f"cone membership: HiGHS failed on the separation LP ({sep.stats.status})"
        )
    y = sep.x
    if -sep.objective > tol and np.any(y):
        y = y / float(np.linalg.norm(y)) + 0.0
        if float((g @ y).min()) < -tol * math.sqrt(d) or float(y @ target) >= 0.0:
            raise CertificateError("cone membership: the separating vector failed its check")
        stats = _lp_stats(sep, start, ("nnls", "highs"))
        return ConeMembership(Status.FAILS, np.zeros(k), frozen_copy(y), math.nan, stats)
    cost = np.concatenate([np.zeros(k), np.ones(2 * d)])
    fit = solve_lp(
        cost, a_eq=np.hstack([g.T, np.eye(d), -np.eye(d)]), b_eq=target, bounds=(0.0, None),
        options=HIGHS_TIGHT,
    )  # fmt: skip
    if fit.status is not Status.OPTIMAL or fit.x is None:
        raise SolverError(f"cone membership: HiGHS failed on the fitting LP ({fit.stats.status})")
    x = np.asarray(fit.x[:k], dtype=np.float64)
    res = float(np.linalg.norm(g.T @ x - target))
    if res > 10.0 * tol or float(x.min(initial=0.0)) < -tol:
        raise CertificateError(f"cone membership: the LP multipliers leave a residual {res:.3g}")
    stats = _lp_stats(fit, start, ("nnls", "highs"))
    return ConeMembership(Status.HOLDS, frozen_copy(x), None, res, stats)


def cone_is_full_space(
    generators: ArrayLike | PolyhedralCone,
    *,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
) -> FullSpaceTest:
    """Decide ``pos(G) = R^d`` (theorem 5.5) with a certificate either way.

    Parameters
    ----------
    generators : array_like, shape (k, d), or PolyhedralCone
    atol : float
        Tolerance of the membership residual and of the certificate checks,
        relative to the largest generator norm.
    rtol : float
        Relative singular-value threshold for the rank.

    Returns
    -------
    FullSpaceTest

    Raises
    ------
    CertificateError
        If a certificate fails its NumPy re-check (a solver failure, never an answer).

    Examples
    --------
    Three vectors at 120 degrees positively span the plane; two do not:

    >>> import numpy as np
    >>> a = np.radians([90.0, 210.0, 330.0])
    >>> cone_is_full_space(np.column_stack([np.cos(a), np.sin(a)])).holds
    True
    >>> cone_is_full_space(np.column_stack([np.cos(a), np.sin(a)])[:2]).holds
    False
    """
    start = time.perf_counter()
    g = generator_matrix(generators)
    return full_space_test(g, atol=atol, rtol=rtol, start=start)


def _rank(g: FloatArray, rtol: float) -> int:
    """Numerical rank of ``g`` (rows are generators) at relative tolerance ``rtol``.

    Fast path: ``det(G^T G) / trace(G^T G)^d`` bounds ``(s_min / s_max)^2`` from
    below, so a value above ``max(rtol^2, GRAM_RANK_RTOL)`` proves full rank
    without an SVD (the margin over ``rtol^2`` absorbs the rounding of the
    determinant).
    """
    d = int(g.shape[1])
    gram = g.T @ g
    trace = float(np.trace(gram))
    if trace > 0.0 and float(np.linalg.det(gram)) > max(rtol * rtol, GRAM_RANK_RTOL) * trace**d:
        return d
    sv = np.linalg.svd(g, compute_uv=False)
    largest = float(sv[0])
    if largest <= 0.0:
        return 0
    return int(np.count_nonzero(sv > rtol * largest))


def _too_few_generators(g: FloatArray, *, rtol: float, start: float) -> FullSpaceTest:
    """At most ``d`` generators never positively span ``R^d``; the escape is exact.

    A short rank gives a null twist (``G t = 0``). A full-rank square ``G``
    gives ``t = G^-1 1``, with ``G t = 1 > 0``. Deciding this combinatorially
    keeps nearly singular triples (three planar normals through nearly one
    point) from passing the tolerance of the multiplier test.
    """
    d = int(g.shape[1])
    rank = _rank(g, rtol)
    full = rank == d
    raw = np.linalg.solve(g, np.ones(d)) if full else np.linalg.svd(g, full_matrices=True)[2][-1]
    t: FloatArray = np.asarray(raw, dtype=np.float64) / float(np.linalg.norm(raw)) + 0.0
    sv = np.linalg.svd(g, compute_uv=False)
    if float((g @ t).min()) < -2.0 * rtol * float(sv[0]):
        raise CertificateError("full-space test: the escape of a short generator set failed")
    stats = _nnls_stats(start, "closed-form")
    return FullSpaceTest(Status.FAILS, None, frozen_copy(t), -1.0, rank, stats)


def _escape_checks(g: FloatArray, t: FloatArray, band: float) -> bool:
    """``t`` (unit) is an escape at ``band``: every generator's power ``g . t >= -band``."""
    return float((g @ t).min()) >= -band


def _multipliers_check(g: FloatArray, m: FloatArray, band: float) -> bool:
    """``m`` (summing to 1) is strictly positive with ``|G^T m| <= band``."""
    if not float(m.min()) > 0.0:
        return False
    e = g.T @ m
    return math.sqrt(float(e @ e)) <= band


def _polished(g: FloatArray, m: FloatArray) -> FloatArray:
    """``m`` with its balance residual removed by the least-norm correction, summing to 1."""
    e = g.T @ m
    delta = np.linalg.lstsq(g.T, -e, rcond=None)[0]
    out = m + delta
    total = float(out.sum())
    return out / total if total > 0.0 else m


def _null_twist(
    g: FloatArray, rank: int, rtol: float, band: float, stats: SolverStats
) -> FullSpaceTest:
    """A twist reciprocal to every generator of a rank-deficient ``g`` (``t`` and ``-t``
    both escape)."""
    sv = np.linalg.svd(g, compute_uv=False)
    vt = np.linalg.svd(g, full_matrices=True)[2]
    t = vt[-1] / float(np.linalg.norm(vt[-1]))
    if float(np.max(np.abs(g @ t))) > 2.0 * rtol * float(sv[0]) + band:
        raise CertificateError("full-space test: the null twist failed its check")
    return FullSpaceTest(Status.FAILS, None, frozen_copy(t), -1.0, rank, stats)


def full_space_test(
    g: FloatArray, *, atol: float = CERTIFICATE_ATOL, rtol: float = RANK_RTOL, start: float
) -> FullSpaceTest:
    """Theorem 5.5 by one NNLS solve on validated generator rows; both certificates checked.

    The fast path of :func:`cone_is_full_space` (and of the closure tests),
    without validation: ``g`` must be a finite ``(k, d)`` float array, and
    ``start`` the :func:`time.perf_counter` value the reported time counts
    from. SciPy's NNLS is used directly; if its answer fails the certificate
    check (it is then not a KKT point), the slower reference BVLS solver is
    used instead, and near the boundary LPs (HiGHS at tight tolerances: the
    escape LP, the multiplier LP, the boundary LP, then all three again on
    generators scaled to unit length).

    Both certificates are checked strictly at ``band = atol * max|g_i|``: an
    escape is a unit ``t`` with ``g_i . t >= -band`` for every ``i``;
    multipliers are ``k > 0``, ``sum k = 1``, with ``|G^T k| <= band``. An
    escape that checks proves that ``0`` lies within ``band`` of the boundary
    of ``conv{g_i}`` (or outside it); multipliers that check, that ``0`` is
    within ``band`` of a point strictly inside. So the decision agrees with
    the exact one whenever the signed distance of ``0`` to the boundary of
    ``conv{g_i}`` exceeds ``band``; closer than that, either answer may be
    given, and its certificate still checks at ``band``.

    Examples
    --------
    >>> import time
    >>> square = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
    >>> full_space_test(square, start=time.perf_counter()).multipliers
    array([0.25, 0.25, 0.25, 0.25])
    """
    k, d = g.shape
    if k <= d:
        return _too_few_generators(g, rtol=rtol, start=start)
    wt = g.T
    size = math.sqrt(float(np.max(np.einsum("ij,ij->i", g, g))))
    band = atol * max(size, SCALE_FLOOR)
    c = wt.sum(axis=1)
    for attempt in range(2):
        x = _scipy_nnls(wt, -c)[0] if attempt == 0 else reference_nnls(wt, -c)
        solver, attempts = ("nnls", ()) if attempt == 0 else ("bvls", ("nnls", "bvls"))
        r = wt @ x + c
        res = math.sqrt(float(r @ r))
        if res > band:
            # -c is outside pos(G) (a KKT point has G r >= 0): the residual escapes
            t = r / res + 0.0
            if _escape_checks(g, t, band):
                c_norm = math.sqrt(float(c @ c))
                margin = -res / c_norm if c_norm > 0.0 else -1.0
                stats = _nnls_stats(start, solver, attempts)
                return FullSpaceTest(
                    Status.FAILS, None, frozen_copy(t), margin, _rank(g, rtol), stats
                )
        multipliers = (1.0 + x) / float(k + x.sum())
        if _multipliers_check(g, multipliers, band):
            rank = _rank(g, rtol)
            stats = _nnls_stats(start, solver, attempts)
            if rank < d:
                return _null_twist(g, rank, rtol, band, stats)
            margin = float(multipliers.min()) * k
            return FullSpaceTest(Status.HOLDS, frozen_copy(multipliers), None, margin, rank, stats)
    return _full_space_lp(g, band=band, rtol=rtol, start=start)


def _escape_lp(g: FloatArray, c: FloatArray | None) -> FloatArray | None:
    """``max s : G t >= s`` over ``|t|_inf <= 1`` (``c`` None) or over ``c . t = 1``
    (HiGHS, tight); the unit ``t`` of the optimum, or None."""
    k, d = g.shape
    cost = np.zeros(d + 1)
    cost[-1] = -1.0
    if c is None:
        lp = solve_lp(
            cost, a_ub=np.hstack([-g, np.ones((k, 1))]), b_ub=np.zeros(k),
            bounds=[(-1.0, 1.0)] * d + [(None, None)], options=HIGHS_TIGHT,
        )  # fmt: skip
    else:
        lp = solve_lp(
            cost, a_ub=np.hstack([-g, np.ones((k, 1))]), b_ub=np.zeros(k),
            a_eq=np.concatenate([c, [0.0]])[None, :], b_eq=np.ones(1),
            bounds=[(None, None)] * (d + 1), options=HIGHS_TIGHT,
        )  # fmt: skip
    if lp.status is not Status.OPTIMAL or lp.x is None:
        return None
    t = np.asarray(lp.x[:d], dtype=np.float64)
    size = float(np.linalg.norm(t))
    return t / size + 0.0 if size > 0.0 else None


def _multiplier_lp(g: FloatArray) -> FloatArray | None:
    """``max s : G^T k = 0, k >= s, sum k = 1`` (HiGHS, tight); the optimal ``k``, or None."""
    k, d = g.shape
    cost = np.zeros(k + 1)
    cost[-1] = -1.0
    lp = solve_lp(
        cost,
        a_ub=np.hstack([-np.eye(k), np.ones((k, 1))]),
        b_ub=np.zeros(k),
        a_eq=np.vstack([np.hstack([g.T, np.zeros((d, 1))]), np.hstack([np.ones(k), [0.0]])]),
        b_eq=np.concatenate([np.zeros(d), [1.0]]),
        bounds=[(0.0, None)] * k + [(None, None)],
        options=HIGHS_TIGHT,
    )
    if lp.status is not Status.OPTIMAL or lp.x is None:
        return None
    return np.asarray(lp.x[:k], dtype=np.float64)


def _full_space_lp(g: FloatArray, *, band: float, rtol: float, start: float) -> FullSpaceTest:
    """Fallback near the boundary of closure, where NNLS residuals are too small to give a
    usable certificate. Tried in turn, each answer checked at ``band`` against ``g``
    itself: the escape LP ``max s : G t >= s, |t|_inf <= 1``; the multiplier LP ``max s :
    G^T k = 0, k >= s, sum k = 1`` (its optimum polished by the least-norm correction of
    the balance); the boundary LP ``max s : G t >= s, c . t = 1`` (``c`` the sum of the
    generators: any ``t`` with ``G t >= 0``, ``G t != 0`` has ``c . t > 0``); then the
    three again on the generators scaled to unit length (the same cone, differently
    conditioned: multipliers ``k_i / |g_i|``).
    """
    k, d = g.shape
    sv = np.linalg.svd(g, compute_uv=False)
    rank = int(np.count_nonzero(sv > rtol * float(sv[0])))
    attempts: list[str] = ["nnls", "bvls"]

    def stats(name: str) -> SolverStats:
        attempts.append(name)
        return SolverStats("highs", "optimal", 0, time.perf_counter() - start, tuple(attempts))

    if rank < d:
        return _null_twist(g, rank, rtol, band, stats("svd"))
    norms = np.linalg.norm(g, axis=1)
    for suffix, h in (("", g), ("-unit", g / np.where(norms > 0.0, norms, 1.0)[:, None])):
        t = _escape_lp(h, None)
        if t is not None and _escape_checks(g, t, band):
            margin = -max(float((g @ t).min()), 0.0) / max(float(norms.max()), SCALE_FLOOR)
            return FullSpaceTest(
                Status.FAILS, None, frozen_copy(t), margin, rank, stats("highs" + suffix)
            )
        attempts.append("highs" + suffix)
        m = _multiplier_lp(h)
        if m is not None:
            if suffix:
                m = m / np.where(norms > 0.0, norms, 1.0)
                m = m / float(m.sum())
            for candidate in (m, _polished(g, m)):
                if _multipliers_check(g, candidate, band):
                    margin = float(candidate.min()) * k
                    return FullSpaceTest(
                        Status.HOLDS, frozen_copy(candidate), None, margin, rank,
                        stats("highs-multipliers" + suffix),
                    )  # fmt: skip
        attempts.append("highs-multipliers" + suffix)
        t = _escape_lp(h, h.sum(axis=0))
        if t is not None and _escape_checks(g, t, band):
            return FullSpaceTest(
                Status.FAILS, None, frozen_copy(t), 0.0, rank, stats("highs-boundary" + suffix)
            )
        attempts.append("highs-boundary" + suffix)
    raise CertificateError(
        "full-space test: no solver (NNLS, BVLS, HiGHS escape, multiplier and boundary LPs, "
        f"also on unit generators) produced a certificate that checks at {band:.3g}"
    )
