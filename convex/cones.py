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
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import nnls as _scipy_nnls

from mechmanip._values import ArrayValue
from mechmanip.convex.nnls import nnls_checked, reference_nnls
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.tolerances import RANK_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = [
    "CERTIFICATE_ATOL",
    "ConeMembership",
    "FullSpaceTest",
    "cone_contains",
    "cone_is_full_space",
    "generator_matrix",
]

#: Default tolerance of decisions and certificate checks, relative to the
#: scale of the data (the largest generator norm).
CERTIFICATE_ATOL: float = 1e-9

# HiGHS's default feasibility tolerances (1e-7) are looser than the certificate checks;
# near-degenerate cones (two nearly parallel generators) need the LPs solved tighter.
_HIGHS_TIGHT = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def generator_matrix(generators: ArrayLike, *, name: str = "generators") -> FloatArray:
    """Validate cone generators as a finite ``(k, d)`` array with ``k >= 1``, ``d >= 1``.

    Examples
    --------
    >>> generator_matrix([[1, 0], [0, 1]]).shape
    (2, 2)
    """
    g = as_finite_array(generators, name=name, shape=(None, None))
    if g.shape[0] == 0 or g.shape[1] == 0:
        raise ValidationError(
            f"Expected at least one generator of dimension >= 1, got shape {g.shape}"
        )
    return g


@dataclass(frozen=True, slots=True, eq=False)
class ConeMembership(ArrayValue):
    """Whether ``v`` is in ``pos(G)``, with the proof.

    Attributes
    ----------
    holds : bool
        ``v`` is in the cone.
    multipliers : numpy.ndarray, shape (k,)
        Non-negative ``x`` minimising ``|G^T x - v|`` (``G^T x = v`` when ``holds``).
    separating : numpy.ndarray, shape (d,) or None
        When ``v`` is outside: ``s`` with ``G s <= 0`` and ``s . v > 0``.
    residual : float
        ``|G^T x - v|``.

    Examples
    --------
    >>> m = cone_contains([[1.0, 0.0]], [-1.0, 0.0])
    >>> m.holds, m.separating
    (False, array([-1.,  0.]))
    """

    holds: bool
    multipliers: FloatArray
    separating: FloatArray | None
    residual: float


@dataclass(frozen=True, slots=True, eq=False)
class FullSpaceTest(ArrayValue):
    """Whether ``pos(G) = R^d`` (theorem 5.5), with the proof.

    Attributes
    ----------
    holds : bool
    multipliers : numpy.ndarray or None
        When ``holds``: strictly positive ``k`` with ``G^T k = 0``, scaled to
        ``sum(k) = 1``.
    escape : numpy.ndarray or None
        When not: a unit ``t`` with ``G t >= 0`` (no generator has a negative
        component along ``t``, so ``-t`` is not in the cone).
    margin : float
        ``min(k) * k.size`` (in ``(0, 1]``) when it holds; ``-|r| / |c|``, the
        relative residual of ``-c`` outside the cone, when it does not
        (``-1`` when the rank is short or there are at most ``d`` generators).
    rank : int
        Numerical rank of ``G``.

    Examples
    --------
    >>> cone_is_full_space([[1.0, 0.0], [0.0, 1.0]]).escape
    array([0.70710678, 0.70710678])
    """

    holds: bool
    multipliers: FloatArray | None
    escape: FloatArray | None
    margin: float
    rank: int
    seconds: float


def _scale(g: FloatArray) -> float:
    s = float(np.max(np.linalg.norm(g, axis=1)))
    return s if s > 0.0 else 1.0


def cone_contains(
    generators: ArrayLike, v: ArrayLike, *, atol: float = CERTIFICATE_ATOL
) -> ConeMembership:
    """Decide ``v in pos(G)`` and return the multipliers or a separating direction.

    Parameters
    ----------
    generators : array_like, shape (k, d)
        Rows are the cone's generators.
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
        If the separating direction fails its NumPy re-check.

    Examples
    --------
    >>> cone_contains([[1.0, 0.0], [1.0, 1.0]], [2.0, 1.0]).holds
    True
    """
    g = generator_matrix(generators)
    target = as_vector(v, g.shape[1], name="v")
    scale = max(_scale(g), float(np.linalg.norm(target)))
    try:
        x = nnls_checked(g.T, target)
    except SolverError:
        return _contains_lp(g, target, atol * scale)
    r = g.T @ x - target
    res = float(np.linalg.norm(r))
    if res <= atol * scale:
        return ConeMembership(True, frozen_copy(x), None, res)
    s = -r / res + 0.0
    if np.any(g @ s > atol * scale) or float(s @ target) <= 0.0:
        return _contains_lp(g, target, atol * scale)
    return ConeMembership(False, frozen_copy(x), frozen_copy(s), res)


def _contains_lp(g: FloatArray, target: FloatArray, tol: float) -> ConeMembership:
    """Membership by LP (HiGHS) when NNLS gives no checkable answer: the separation LP
    ``max s . v : G s <= 0, |s|_inf <= 1`` has optimum 0 exactly when ``v`` is in the cone."""
    from scipy.optimize import linprog

    k, d = g.shape
    sep = linprog(
        -target, A_ub=g, b_ub=np.zeros(k), bounds=[(-1.0, 1.0)] * d, method="highs",
        options=_HIGHS_TIGHT,
    )  # fmt: skip
    if sep.status != 0:
        raise SolverError(f"cone membership: HiGHS failed on the separation LP ({sep.message})")
    s = np.asarray(sep.x, dtype=np.float64)
    if -float(sep.fun) > tol and np.any(s):
        s = s / float(np.linalg.norm(s)) + 0.0
        if float((g @ s).max()) > tol * math.sqrt(d) or float(s @ target) <= 0.0:
            raise CertificateError("cone membership: the separating direction failed its check")
        return ConeMembership(False, np.zeros(k), frozen_copy(s), math.nan)
    cost = np.concatenate([np.zeros(k), np.ones(2 * d)])
    fit = linprog(
        cost, A_eq=np.hstack([g.T, np.eye(d), -np.eye(d)]), b_eq=target, bounds=(0.0, None),
        method="highs", options=_HIGHS_TIGHT,
    )  # fmt: skip
    if fit.status != 0:
        raise SolverError(f"cone membership: HiGHS failed on the fitting LP ({fit.message})")
    x = np.asarray(fit.x[:k], dtype=np.float64)
    res = float(np.linalg.norm(g.T @ x - target))
    if res > 10.0 * tol:
        raise CertificateError(f"cone membership: the LP multipliers leave a residual {res:.3g}")
    return ConeMembership(True, frozen_copy(x), None, res)


def cone_is_full_space(
    generators: ArrayLike, *, atol: float = CERTIFICATE_ATOL, rtol: float = RANK_RTOL
) -> FullSpaceTest:
    """Decide ``pos(G) = R^d`` (theorem 5.5) with a certificate either way.

    Parameters
    ----------
    generators : array_like, shape (k, d)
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
    return _full_space(g, atol=atol, rtol=rtol, start=start)


def _rank(g: FloatArray, rtol: float) -> int:
    """Numerical rank of ``g`` (rows are generators) at relative tolerance ``rtol``.

    Fast path: ``det(G^T G) / trace(G^T G)^d`` bounds ``(s_min / s_max)^2`` from
    below, so a value above ``max(rtol^2, 1e-12)`` proves full rank without an
    SVD (the margin over ``rtol^2`` absorbs the rounding of the determinant).
    """
    d = int(g.shape[1])
    gram = g.T @ g
    trace = float(np.trace(gram))
    if trace > 0.0 and float(np.linalg.det(gram)) > max(rtol * rtol, 1e-12) * trace**d:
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
    return FullSpaceTest(False, None, frozen_copy(t), -1.0, rank, time.perf_counter() - start)


def _full_space(g: FloatArray, *, atol: float, rtol: float, start: float) -> FullSpaceTest:
    """Theorem 5.5 by one NNLS solve; both certificates are checked before returning.

    SciPy's NNLS is used directly; if its answer fails the certificate check (it
    is then not a KKT point), the slower reference BVLS solver is used instead.
    """
    k, d = g.shape
    if k <= d:
        return _too_few_generators(g, rtol=rtol, start=start)
    wt = g.T
    scale = max(float(g.max()), -float(g.min()), 1e-300)  # max-norm scale of the data
    tol = atol * scale * max(1.0, float(k))
    c = wt.sum(axis=1)
    for attempt in range(2):
        x = _scipy_nnls(wt, -c)[0] if attempt == 0 else reference_nnls(wt, -c)
        r = wt @ x + c
        res = math.sqrt(float(r @ r))
        if res > tol:
            # -c is outside pos(G): the KKT residual is an escape direction, G r >= 0.
            t = r / res + 0.0
            if float((g @ t).min()) >= -tol:
                c_norm = math.sqrt(float(c @ c))
                margin = -res / c_norm if c_norm > 0.0 else -1.0
                return FullSpaceTest(
                    False, None, frozen_copy(t), margin, _rank(g, rtol), time.perf_counter() - start
                )
            continue  # not a KKT point: retry with the reference solver
        rank = _rank(g, rtol)
        if rank < d:
            # a twist reciprocal to every generator: both it and its negative escape
            sv = np.linalg.svd(g, compute_uv=False)
            vt = np.linalg.svd(g, full_matrices=True)[2]
            t = vt[-1] / float(np.linalg.norm(vt[-1]))
            if float(np.max(np.abs(g @ t))) > 2.0 * rtol * float(sv[0]) + atol * scale:
                raise CertificateError("full-space test: the null twist failed its check")
            seconds = time.perf_counter() - start
            return FullSpaceTest(False, None, frozen_copy(t), -1.0, rank, seconds)
        multipliers = (1.0 + x) / float(k + x.sum())
        e = wt @ multipliers
        err = math.sqrt(float(e @ e))
        if err <= 10.0 * tol / k:
            margin = float(multipliers.min()) * k
            return FullSpaceTest(
                True, frozen_copy(multipliers), None, margin, rank, time.perf_counter() - start
            )
    return _full_space_lp(g, tol=tol, rtol=rtol, start=start)


def _full_space_lp(g: FloatArray, *, tol: float, rtol: float, start: float) -> FullSpaceTest:
    """Fallback near the boundary of closure, where NNLS residuals are too small to give a
    usable escape direction: decide by the LP ``max s : G t >= s, |t|_inf <= 1``
    (HiGHS). ``s > -tol`` gives an escape ``t`` (``G t >= -tol``); otherwise the
    dual LP ``max s : G^T k = 0, k >= s, sum k = 1`` gives the positive multipliers.
    """
    from scipy.optimize import linprog

    k, d = g.shape
    sv = np.linalg.svd(g, compute_uv=False)
    rank = int(np.count_nonzero(sv > rtol * float(sv[0])))
    cost = np.zeros(d + 1)
    cost[-1] = -1.0
    primal = linprog(
        cost,
        A_ub=np.hstack([-g, np.ones((k, 1))]),
        b_ub=np.zeros(k),
        bounds=[(-1.0, 1.0)] * d + [(None, None)],
        method="highs",
    )
    if primal.status != 0:
        raise SolverError(f"full-space test: HiGHS failed on the escape LP ({primal.message})")
    t = np.asarray(primal.x[:d], dtype=np.float64)
    if -float(primal.fun) > -tol and np.any(t):
        t = t / float(np.linalg.norm(t)) + 0.0
        if float((g @ t).min()) >= -tol * math.sqrt(d):
            return FullSpaceTest(
                False, None, frozen_copy(t), 0.0, rank, time.perf_counter() - start
            )
    cost = np.zeros(k + 1)
    cost[-1] = -1.0
    dual = linprog(
        cost,
        A_ub=np.hstack([-np.eye(k), np.ones((k, 1))]),
        b_ub=np.zeros(k),
        A_eq=np.vstack([np.hstack([g.T, np.zeros((d, 1))]), np.hstack([np.ones(k), [0.0]])]),
        b_eq=np.concatenate([np.zeros(d), [1.0]]),
        bounds=[(0.0, None)] * k + [(None, None)],
        method="highs",
    )
    if dual.status != 0 or rank < d:
        raise CertificateError("full-space test: no solver produced a certificate that checks")
    multipliers = np.asarray(dual.x[:k], dtype=np.float64)
    e = g.T @ multipliers
    if not float(multipliers.min()) > 0.0 or math.sqrt(float(e @ e)) > 10.0 * tol:
        raise CertificateError("full-space test: the LP multipliers failed their check")
    margin = float(multipliers.min()) * k
    return FullSpaceTest(
        True, frozen_copy(multipliers), None, margin, rank, time.perf_counter() - start
    )
