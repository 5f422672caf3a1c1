"""Lie brackets, involutive closure and the Frobenius test for kinematic constraints.

Mason 2001, section 2.5 (and 4.2). A vector field on a configuration space with
coordinates ``q`` (an ``n x 1`` SymPy matrix) is a column ``f(q)``; the Lie
bracket is (def. 2.15)

.. math:: [f, g] = \\frac{\\partial g}{\\partial q} f - \\frac{\\partial f}{\\partial q} g .

A regular distribution is integrable (its Pfaffian constraints are holonomic)
if and only if it is involutive, i.e. closed under brackets (theorem 2.8,
Frobenius). The *accessibility rank* is the dimension of the involutive
closure; when it equals ``n`` every configuration is reachable (Chow).

Generic ranks are computed numerically at seeded random configurations (a
symbolic identity that vanishes at several random points vanishes everywhere
with probability one); ranks *at* a configuration are computed exactly when the
substituted entries are exact numbers.

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic.nonholonomic import accessibility_rank, lie_bracket
>>> x, y, t = sp.symbols("x y theta")
>>> g1 = sp.Matrix([0, 0, 1])
>>> g2 = sp.Matrix([sp.cos(t), sp.sin(t), 0])
>>> lie_bracket(g1, g2, [x, y, t]).T
Matrix([[-sin(theta), cos(theta), 0]])
>>> accessibility_rank([g1, g2], [x, y, t])
3
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, SolverError, ValidationError
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.symbolic.compile import as_symbols, to_numpy
from mechmanip.tolerances import BRACKET_ODE_ATOL, ODE_RTOL, RANK_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector

__all__ = [
    "BracketMotion",
    "FrobeniusResult",
    "InvolutiveClosure",
    "accessibility_rank",
    "bracket_motion",
    "frobenius_test",
    "involutive_closure",
    "is_involutive",
    "iterated_bracket",
    "lie_bracket",
    "pfaffian_vector_fields",
]

#: Number of seeded random configurations used for generic ranks.
GENERIC_SAMPLES = 4


def _field(f: Any, n: int, name: str) -> sp.ImmutableMatrix:
    try:
        m = sp.ImmutableMatrix(f)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected {name} as a column of {n} expressions, got {f!r}") from exc
    if m.shape == (1, n) and n != 1:
        m = m.T
    if m.shape != (n, 1):
        raise ShapeError(
            f"Expected {name} as a vector field of shape ({n}, 1), got shape {m.shape}"
        )
    return m


def _fields(fields: Sequence[Any], n: int) -> list[sp.ImmutableMatrix]:
    if isinstance(fields, sp.MatrixBase):
        raise ValidationError("Expected fields as a sequence of column matrices, got one matrix")
    out = [_field(f, n, f"fields[{i}]") for i, f in enumerate(fields)]
    if not out:
        raise ValidationError("Expected at least one vector field, got none")
    return out


def lie_bracket(f: Any, g: Any, q: Sequence[Any], *, simplify: bool = False) -> sp.ImmutableMatrix:
    """Lie bracket ``[f, g] = (dg/dq) f - (df/dq) g`` of two vector fields (Mason 2001, def. 2.15).

    Parameters
    ----------
    f, g : sympy column matrices, shape (n, 1)
        Vector fields in the coordinates ``q`` (a row or list of n entries is
        accepted).
    q : sequence of n sympy.Symbol
        The configuration coordinates.
    simplify : bool
        Apply ``sympy.simplify`` to each entry (default False: derivations stay
        fast; brackets are ``expand``-free as computed).

    Returns
    -------
    sympy.ImmutableMatrix, shape (n, 1)

    Raises
    ------
    ShapeError
        If a field does not have n entries.
    ValidationError
        If ``q`` is not a sequence of distinct symbols.

    References
    ----------
    Mason 2001, eq. 2.16-2.20 (the unicycle: ``[g1, g2] = (-sin t, cos t, 0)``).

    Examples
    --------
    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> lie_bracket([1, 0], [0, x], [x, y]).T
    Matrix([[0, 1]])
    """
    qs = as_symbols(q, name="q")
    n = len(qs)
    F, G = _field(f, n, "f"), _field(g, n, "g")
    qm = sp.Matrix(qs)
    out = G.jacobian(qm) * F - F.jacobian(qm) * G
    if simplify:
        out = out.applyfunc(sp.simplify)
    return sp.ImmutableMatrix(out)


def iterated_bracket(
    fields: Sequence[Any], word: Sequence[int], q: Sequence[Any]
) -> sp.ImmutableMatrix:
    """Right-nested bracket ``[f_i1, [f_i2, [..., f_ik]]]`` named by a word of indices.

    Parameters
    ----------
    fields : sequence of sympy column matrices
        The generating vector fields.
    word : sequence of int
        Indices into ``fields``; ``(0,)`` is ``f_0`` itself and ``(0, 1)`` is
        ``[f_0, f_1]``.
    q : sequence of sympy.Symbol
        Coordinates.

    Returns
    -------
    sympy.ImmutableMatrix

    Raises
    ------
    ValidationError
        If the word is empty or an index is out of range.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> g = [sp.Matrix([0, 0, 1]), sp.Matrix([sp.cos(t), sp.sin(t), 0])]
    >>> iterated_bracket(g, (0, 0, 1), [x, y, t]).T
    Matrix([[-cos(theta), -sin(theta), 0]])
    """
    qs = as_symbols(q, name="q")
    fs = _fields(fields, len(qs))
    if len(word) == 0:
        raise ValidationError("Expected a non-empty word of field indices")
    for i in word:
        if not isinstance(i, int | np.integer) or not 0 <= int(i) < len(fs):
            raise ValidationError(f"Expected indices in range(0, {len(fs)}), got {i!r} in {word}")
    out = fs[int(word[-1])]
    for i in reversed(word[:-1]):
        out = lie_bracket(fs[int(i)], out, qs)
    return out


def _sample_points(n: int, samples: int, seed: int) -> FloatArray:
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.3, 1.3, size=(samples, n))


def _numeric_rank(columns: FloatArray, rtol: float) -> int:
    if columns.size == 0:
        return 0
    norms = np.linalg.norm(columns, axis=0)
    keep = norms > 0
    if not np.any(keep):
        return 0
    scaled = columns[:, keep] / norms[keep]
    s = np.linalg.svd(scaled, compute_uv=False)
    return int(np.sum(s > rtol * s[0]))


class _Evaluator:
    """Evaluates fields at fixed seeded points; caches compiled fields."""

    def __init__(self, q: tuple[sp.Symbol, ...], samples: int, seed: int) -> None:
        self.q = q
        self.points = _sample_points(len(q), samples, seed)

    def values(self, f: sp.ImmutableMatrix) -> FloatArray:
        fn = to_numpy(f, self.q, backend="math")
        rows = []
        for p in self.points:
            try:
                rows.append(np.array(fn(*p), dtype=np.float64))
            except (ZeroDivisionError, ValueError, OverflowError):
                rows.append(np.full(len(self.q), np.nan))
        return np.array(rows)  # (samples, n)

    def rank(self, vals: list[FloatArray], rtol: float) -> int:
        if not vals:
            return 0
        stacked = np.stack(vals, axis=2)  # (samples, n, k)
        best = 0
        for m in stacked:
            if np.all(np.isfinite(m)):
                best = max(best, _numeric_rank(m, rtol))
        return best


@dataclass(frozen=True, slots=True, eq=False)
class InvolutiveClosure(ArrayValue):
    """The involutive closure of a distribution: a basis of brackets and its generic rank.

    Attributes
    ----------
    basis : tuple of sympy.ImmutableMatrix
        Generators followed by the brackets that raised the rank, in the order
        found (breadth first by bracket length).
    words : tuple of tuple of int
        For each basis element, its right-nested bracket word (see
        :func:`iterated_bracket`).
    rank : int
        Generic dimension of the closure (the accessibility rank).
    distribution_rank : int
        Generic dimension of the distribution spanned by the generators alone.
    dimension : int
        Dimension n of the configuration space.
    depth : int
        Longest bracket word used.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> g1, g2 = sp.Matrix([0, 0, 1]), sp.Matrix([sp.cos(t), sp.sin(t), 0])
    >>> c = involutive_closure([g1, g2], [x, y, t])
    >>> c.rank, c.words
    (3, ((0,), (1,), (0, 1)))
    """

    basis: tuple[sp.ImmutableMatrix, ...]
    words: tuple[tuple[int, ...], ...]
    rank: int
    distribution_rank: int
    dimension: int
    depth: int

    @property
    def involutive(self) -> bool:
        """Whether the generators already span their closure (generically).

        Examples
        --------
        >>> import sympy as sp
        >>> x, y = sp.symbols("x y")
        >>> involutive_closure([sp.Matrix([1, 0])], [x, y]).involutive
        True
        """
        return self.rank == self.distribution_rank

    def matrix(self) -> sp.ImmutableMatrix:
        """The basis as the columns of an ``n x k`` matrix.

        Examples
        --------
        >>> import sympy as sp
        >>> x, y = sp.symbols("x y")
        >>> involutive_closure([sp.Matrix([1, 0])], [x, y]).matrix().shape
        (2, 1)
        """
        return sp.ImmutableMatrix.hstack(*self.basis)


def involutive_closure(
    fields: Sequence[Any],
    q: Sequence[Any],
    *,
    max_depth: int | None = None,
    rank_rtol: float = RANK_RTOL,
    samples: int = GENERIC_SAMPLES,
    seed: int = 0,
) -> InvolutiveClosure:
    """Involutive closure of ``span(fields)`` by breadth-first bracketing (Mason 2001, def. 2.17).

    At bracket length k the brackets ``[f_i, h]`` of every generator with every
    element ``h`` kept at length k-1 are formed; an element is kept when it
    raises the generic rank. When a whole length adds nothing, the span is
    closed under ``ad f_i`` for all generators, hence (by the Jacobi identity)
    involutive, and the search stops. It also stops at full rank ``n``.

    Parameters
    ----------
    fields : sequence of sympy column matrices, shape (n, 1)
        Generators of the distribution.
    q : sequence of n sympy.Symbol
        Coordinates.
    max_depth : int, optional
        Longest bracket word to try (default: no limit; the search ends after
        at most ``n - rank + 1`` lengths since each kept length raises the rank).
    rank_rtol : float
        Relative singular-value threshold of the numerical rank (after
        normalising columns). Default :data:`mechmanip.tolerances.RANK_RTOL`.
    samples : int
        Number of seeded random configurations for generic ranks (default 4).
    seed : int
        Seed of those configurations.

    Returns
    -------
    InvolutiveClosure

    Raises
    ------
    ShapeError, ValidationError
        For bad fields, coordinates or options.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, th, ph = sp.symbols("x y theta phi")
    >>> car = [sp.Matrix([sp.cos(th), sp.sin(th), sp.tan(ph), 0]), sp.Matrix([0, 0, 0, 1])]
    >>> involutive_closure(car, [x, y, th, ph]).rank
    4
    """
    qs = as_symbols(q, name="q")
    n = len(qs)
    fs = _fields(fields, n)
    if max_depth is not None and (not isinstance(max_depth, int) or max_depth < 1):
        raise ValidationError(f"Expected max_depth as a positive int or None, got {max_depth!r}")
    if not isinstance(samples, int) or samples < 1:
        raise ValidationError(f"Expected samples as a positive int, got {samples!r}")
    rtol = as_positive(rank_rtol, name="rank_rtol")
    ev = _Evaluator(qs, samples, seed)
    basis: list[sp.ImmutableMatrix] = []
    words: list[tuple[int, ...]] = []
    vals: list[FloatArray] = []
    rank = 0
    for i, f in enumerate(fs):
        v = ev.values(f)
        r = ev.rank([*vals, v], rtol)
        if r > rank:
            basis.append(f)
            words.append((i,))
            vals.append(v)
            rank = r
    distribution_rank = rank
    frontier = list(range(len(basis)))
    depth = 1
    while rank < n and frontier and (max_depth is None or depth < max_depth):
        depth += 1
        new_frontier: list[int] = []
        candidates = sorted(
            ((i, *words[k]), i, k) for k in frontier for i in range(len(fs)) if words[k] != (i,)
        )
        for word, i, k in candidates:
            h = lie_bracket(fs[i], basis[k], qs)
            v = ev.values(h)
            r = ev.rank([*vals, v], rtol)
            if r > rank:
                basis.append(h)
                words.append(word)
                vals.append(v)
                new_frontier.append(len(basis) - 1)
                rank = r
                if rank == n:
                    break
        frontier = new_frontier
    used = max((len(w) for w in words), default=0)
    return InvolutiveClosure(tuple(basis), tuple(words), rank, distribution_rank, n, used)


def accessibility_rank(
    fields: Sequence[Any],
    q: Sequence[Any],
    *,
    at: ArrayLike | dict[Any, Any] | None = None,
    rank_rtol: float = RANK_RTOL,
    max_depth: int | None = None,
) -> int:
    """Dimension of the involutive closure, generically or at one configuration.

    Parameters
    ----------
    fields : sequence of sympy column matrices
        Generators of the distribution.
    q : sequence of sympy.Symbol
        Coordinates.
    at : array_like of n numbers, or dict {symbol: value}, optional
        A configuration. Exact SymPy numbers give an exact rank; floats give a
        numerical rank with ``rank_rtol``. Without ``at`` the generic rank is
        returned.
    rank_rtol : float
        Relative singular-value threshold (numerical ranks). Default
        :data:`mechmanip.tolerances.RANK_RTOL`.
    max_depth : int, optional
        Longest bracket word (see :func:`involutive_closure`).

    Returns
    -------
    int

    Raises
    ------
    ValidationError
        If ``at`` does not fix every coordinate.

    Notes
    -----
    At a configuration every right-nested bracket word up to ``max_depth``
    (default n) is evaluated, ``k + k**2 + ... + k**n`` brackets for k fields,
    because fields may vanish there while their brackets do not; this is meant
    for the book's small systems. Generic ranks sample seeded configurations in
    ``[-1.3, 1.3]**n`` and skip samples where a field is undefined.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> f, g = sp.Matrix([1, 0]), sp.Matrix([0, x])
    >>> accessibility_rank([f, g], [x, y]), accessibility_rank([g], [x, y], at=[0, 0])
    (2, 0)
    """
    qs = as_symbols(q, name="q")
    if at is None:
        return involutive_closure(fields, qs, max_depth=max_depth, rank_rtol=rank_rtol).rank
    n = len(qs)
    fs = _fields(fields, n)
    rtol = as_positive(rank_rtol, name="rank_rtol")
    if isinstance(at, dict):
        subs = {sp.sympify(k): sp.sympify(v) for k, v in at.items()}
    else:
        values = list(np.asarray(at, dtype=object).ravel())
        if len(values) != n:
            raise ShapeError(f"Expected at with {n} values, got {len(values)}")
        subs = {s: sp.sympify(v) for s, v in zip(qs, values, strict=True)}
    missing = [s for s in qs if s not in subs]
    if missing:
        raise ValidationError(f"Expected a value for every coordinate, missing {missing}")
    # At a point the rank can rise at any bracket length (the fields may vanish
    # there), so every right-nested word up to max_depth (default n) is tried.
    depth = n if max_depth is None else max_depth
    exact = all(not v.has(sp.Float) for v in subs.values())
    columns: list[sp.ImmutableMatrix] = []
    level = list(fs)
    rank = 0
    for _ in range(depth):
        columns.extend(h.subs(subs) for h in level)
        m = sp.Matrix.hstack(*columns)
        if m.free_symbols:
            raise ValidationError(f"Fields keep free symbols {m.free_symbols} after substitution")
        if exact:
            rank = int(m.rank(simplify=True))
        else:
            rank = _numeric_rank(np.array(m.evalf(), dtype=np.float64), rtol)
        if rank == n:
            break
        level = [lie_bracket(f, h, qs) for h in level for f in fs]
    return rank


def is_involutive(fields: Sequence[Any], q: Sequence[Any], *, rank_rtol: float = RANK_RTOL) -> bool:
    """Whether every pairwise bracket of the fields lies in their span (generically).

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> is_involutive([sp.Matrix([sp.cos(t), sp.sin(t), 0])], [x, y, t])
    True
    """
    return involutive_closure(fields, q, max_depth=2, rank_rtol=rank_rtol).involutive


@dataclass(frozen=True, slots=True, eq=False)
class FrobeniusResult(Decision, ArrayValue):
    """Outcome of the Frobenius test (Mason 2001, theorem 2.8), a decision.

    Attributes
    ----------
    status : Status
        ``Status.HOLDS`` when the (regular) distribution is involutive, hence
        integrable (holonomic); ``Status.FAILS`` otherwise, with a witness.
        ``.holds`` is the decision (the old ``.holonomic`` warns).
    distribution_rank : int
        Generic dimension of the distribution.
    closure_rank : int
        Generic dimension of its involutive closure.
    witness : sympy.ImmutableMatrix or None
        A bracket outside the distribution when not holonomic.
    witness_word : tuple of int or None
        Its bracket word.
    stats : SolverStats
        ``solver`` ``"generic-rank"`` (ranks at seeded random configurations),
        ``iterations`` the brackets taken into the closure. Not compared by ``==``.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> r = frobenius_test([sp.Matrix([0, 0, 1]), sp.Matrix([sp.cos(t), sp.sin(t), 0])], [x, y, t])
    >>> r.status, r.holds, r.witness_word
    (<Status.FAILS: 'fails'>, False, (0, 1))
    """

    status: Status
    distribution_rank: int
    closure_rank: int
    witness: sp.ImmutableMatrix | None
    witness_word: tuple[int, ...] | None
    stats: SolverStats = field(compare=False)

    @property
    def holonomic(self) -> bool:
        """Deprecated: use ``.holds``."""
        warnings.warn(
            "FrobeniusResult.holonomic is deprecated; use .holds "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.holds


def frobenius_test(
    fields: Sequence[Any], q: Sequence[Any], *, rank_rtol: float = RANK_RTOL
) -> FrobeniusResult:
    """Frobenius test: a regular distribution is integrable iff involutive (Mason 2001, thm 2.8).

    Parameters
    ----------
    fields : sequence of sympy column matrices
        A basis of the distribution of allowed velocities.
    q : sequence of sympy.Symbol
        Coordinates.
    rank_rtol : float
        Relative threshold of the generic numerical rank.

    Returns
    -------
    FrobeniusResult

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> frobenius_test([sp.Matrix([sp.cos(t), sp.sin(t), 0])], [x, y, t]).holds
    True
    """
    started = time.perf_counter()
    c = involutive_closure(fields, q, rank_rtol=rank_rtol)
    k = c.distribution_rank
    status = Status.HOLDS if c.involutive else Status.FAILS
    word = "involutive" if c.involutive else "not involutive"
    stats = SolverStats("generic-rank", word, c.rank - k, time.perf_counter() - started)
    if c.involutive:
        return FrobeniusResult(status, k, c.rank, None, None, stats)
    return FrobeniusResult(status, k, c.rank, c.basis[k], c.words[k], stats)


def pfaffian_vector_fields(
    W: Any, q: Sequence[Any], *, simplify: bool = True
) -> tuple[sp.ImmutableMatrix, ...]:
    """Vector fields spanning the velocities allowed by Pfaffian constraints ``W(q) qdot = 0``.

    A basis of the right null space of ``W`` (Mason 2001, def. 2.11-2.13), with
    denominators cleared so that the fields are defined where ``W`` is.

    Parameters
    ----------
    W : sympy matrix, shape (k, n)
        Constraint rows ``w_i(q)``.
    q : sequence of n sympy.Symbol
        Coordinates.
    simplify : bool
        Cancel common factors in each field (default True).

    Returns
    -------
    tuple of sympy.ImmutableMatrix, each (n, 1)

    Raises
    ------
    ShapeError
        If ``W`` does not have n columns.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> [f.T for f in pfaffian_vector_fields(sp.Matrix([[sp.sin(t), -sp.cos(t), 0]]), [x, y, t])]
    [Matrix([[cos(theta), sin(theta), 0]]), Matrix([[0, 0, 1]])]
    """
    qs = as_symbols(q, name="q")
    n = len(qs)
    try:
        Wm = sp.Matrix(W)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected W as a k x {n} matrix, got {W!r}") from exc
    if Wm.shape[1] != n:
        if Wm.shape[0] == n and Wm.shape[1] == 1:
            Wm = Wm.T
        else:
            raise ShapeError(f"Expected W with {n} columns (one per coordinate), got {Wm.shape}")
    out: list[sp.ImmutableMatrix] = []
    for v in Wm.nullspace():
        entries = [sp.together(e) for e in v]
        dens = [sp.fraction(e)[1] for e in entries]
        common = sp.lcm_list(dens) if dens else sp.Integer(1)
        v2 = sp.Matrix([sp.cancel(e * common) if simplify else e * common for e in entries])
        if simplify:
            v2 = v2.applyfunc(sp.trigsimp)
        out.append(sp.ImmutableMatrix(v2))
    return tuple(out)


@dataclass(frozen=True, slots=True, eq=False)
class BracketMotion(ArrayValue):
    """Result of the four-step manoeuvre f, g, -f, -g (a Lie-bracket motion).

    Attributes
    ----------
    path : numpy.ndarray, shape (4 * steps + 1, n)
        Configurations along the manoeuvre.
    start, end : numpy.ndarray, shape (n,)
        First and last configuration.
    displacement : numpy.ndarray, shape (n,)
        ``end - start``.
    predicted : numpy.ndarray, shape (n,)
        ``eps**2 [f, g](start)``.
    eps : float
        Duration of each leg.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> g1, g2 = sp.Matrix([0, 0, 1]), sp.Matrix([sp.cos(t), sp.sin(t), 0])
    >>> m = bracket_motion(g1, g2, [x, y, t], [0, 0, 0], 0.01)
    >>> m.relative_error < 0.05
    True
    """

    path: FloatArray
    start: FloatArray
    end: FloatArray
    displacement: FloatArray
    predicted: FloatArray
    eps: float

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def relative_error(self) -> float:
        """``|displacement - predicted| / |predicted|`` (of order eps).

        Examples
        --------
        >>> import sympy as sp
        >>> x, y = sp.symbols("x y")
        >>> bracket_motion([1, 0], [0, x], [x, y], [0, 0], 0.1).relative_error < 1e-9
        True
        """
        p = float(np.linalg.norm(self.predicted))
        d = float(np.linalg.norm(self.displacement - self.predicted))
        return d / p if p > 0 else float("inf") if d > 0 else 0.0


def bracket_motion(
    f: Any,
    g: Any,
    q: Sequence[Any],
    q0: ArrayLike,
    eps: float,
    *,
    steps: int = 25,
    rtol: float = ODE_RTOL,
    atol: float = BRACKET_ODE_ATOL,
) -> BracketMotion:
    """Integrate the manoeuvre: follow f, g, -f, -g for time eps each (Mason 2001, section 2.5).

    The first-order terms cancel and the net displacement is
    ``eps**2 [f, g](q0) + O(eps**3)``.

    Parameters
    ----------
    f, g : sympy column matrices, shape (n, 1)
        Vector fields.
    q : sequence of n sympy.Symbol
        Coordinates.
    q0 : array_like, shape (n,)
        Starting configuration.
    eps : float
        Duration of each leg, > 0.
    steps : int
        Output samples per leg (for plotting), default 25.
    rtol, atol : float
        Integrator tolerances of ``scipy.integrate.solve_ivp`` (DOP853).

    Returns
    -------
    BracketMotion

    Raises
    ------
    SolverError
        If the integrator fails.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, t = sp.symbols("x y theta")
    >>> m = bracket_motion([0, 0, 1], [sp.cos(t), sp.sin(t), 0], [x, y, t], [0, 0, 0], 0.1)
    >>> (m.displacement.round(3) + 0.0).tolist()
    [0.0, 0.01, 0.0]
    """
    from scipy.integrate import solve_ivp

    qs = as_symbols(q, name="q")
    n = len(qs)
    F, G = _field(f, n, "f"), _field(g, n, "g")
    start = as_vector(q0, n, name="q0")
    h = as_positive(eps, name="eps")
    if not isinstance(steps, int) or steps < 1:
        raise ValidationError(f"Expected steps as a positive int, got {steps!r}")
    fn, gn = to_numpy(F, qs, backend="math"), to_numpy(G, qs, backend="math")
    legs = [(fn, 1.0), (gn, 1.0), (fn, -1.0), (gn, -1.0)]
    current = start.copy()
    path = [current.copy()]
    for fld, sign in legs:

        def rhs(_t: float, y: FloatArray, fld: Any = fld, sign: float = sign) -> FloatArray:
            return sign * np.array(fld(*y), dtype=np.float64)

        sol = solve_ivp(
            rhs,
            (0.0, h),
            current,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            t_eval=np.linspace(0.0, h, steps + 1),
        )
        if not sol.success:
            raise SolverError(f"solve_ivp failed on a bracket-motion leg: {sol.message}")
        path.extend(sol.y.T[1:])
        current = sol.y[:, -1].copy()
    bracket = to_numpy(lie_bracket(F, G, qs), qs, backend="math")
    predicted = h * h * np.array(bracket(*start), dtype=np.float64)
    p = as_finite_array(np.array(path), name="path")
    return BracketMotion(p, start, current, current - start, predicted, h)
