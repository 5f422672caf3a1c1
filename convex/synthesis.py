"""Grasp synthesis and existence: the GRASP procedure of Mason 2001, section 7.1.

**Synthesis.** Section 7.1's procedure GRASP puts fingers "everywhere" (a
dense, finite set of candidate contacts in closure) and, while some finger is
redundant, deletes a redundant finger. A finger is redundant when it can be
deleted without reducing the positive span of all the fingers; for a set in
closure, when the others are still in closure. Closure is monotone (a superset
of a closure set is in closure), so one pass over the candidates leaves a
*minimal* set: no single finger can be removed, hence no subset works.
By Steinitz's theorem (theorem 7.2) a minimal set has at most ``2d`` fingers,
``d`` the dimension of wrench space: at most 6 in the plane and 12 in space
(theorem 7.3); at least 4 and 7 without friction (theorem 5.6).

**Existence.** For a polygon, the wrenches of a contact on one edge are affine
in its position along the edge (the force is fixed, the moment is linear in
the point), so the contacts on an open edge generate the same closure
question as the contacts at its two endpoints with the edge's normal (and
friction cone). :func:`closure_exists_on_polygon` decides closure of these
``2 x (number of edges)`` endpoint contacts, which is exact, then runs GRASP on
them and moves each kept finger into the interior of its edge, so the answer
comes with an explicit grasp of at most 6 fingers.

Examples
--------
Dense frictionless candidates on the boundary of a square reduce to a minimal
grasp (four fingers, theorem 5.6):

>>> from mechmanip.convex.synthesis import grasp_synthesis, polygon_boundary_contacts
>>> square = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
>>> result = grasp_synthesis(polygon_boundary_contacts(square, per_edge=4))
>>> result.holds, result.count
(True, 4)
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, ContactModel, validate_contacts
from mechmanip.convex.closure import force_closure
from mechmanip.convex.statics_results import ClosureResult, warn_renamed
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.geometry import Polygon
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    GEOMETRY_ATOL,
    PYRAMID_EDGES,
    RANK_RTOL,
    SYNTHESIS_MIN_INSET,
)
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_friction, as_positive, frozen_copy

__all__ = [
    "ClosureExistence",
    "GraspSynthesis",
    "closure_exists_on_polygon",
    "grasp_synthesis",
    "polygon_boundary_contacts",
]


# SynthesisStatus (CLOSURE, NOT_CLOSURE) and ExistenceStatus (EXISTS, NONE) are now the one
# vocabulary mechmanip.results.Status (CLOSURE and EXISTS are HOLDS, NOT_CLOSURE and NONE
# are FAILS); the old names stay for one release and warn.
__getattr__ = module_getattr(
    "mechmanip.convex.synthesis",
    {
        "SynthesisStatus": ("mechmanip.results", "Status"),
        "ExistenceStatus": ("mechmanip.results", "Status"),
    },
)


def _stats(tests: int, status: Status, start: float) -> SolverStats:
    """GRASP's report: the closure decisions made, as iterations."""
    return SolverStats("grasp", status.value, tests, time.perf_counter() - start)


def _frozen_int(values: Sequence[int] | IntArray) -> IntArray:
    out = np.array(values, dtype=np.int64, copy=True).reshape(-1)
    out.setflags(write=False)
    return out


@dataclass(frozen=True, slots=True, eq=False)
class GraspSynthesis(ArrayValue, Decision):
    """The result of the GRASP procedure, with its proofs.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (alias ``CLOSURE``) when a minimal closure grasp was found;
        ``FAILS`` (alias ``NOT_CLOSURE``) when the candidates themselves are
        not in closure (then nothing is removed, and ``closure`` holds the
        escaping twist).
    kept : numpy.ndarray of int, shape (count,)
        Indices of the kept fingers in the candidate list, increasing.
    contacts : tuple of Contact
        The kept fingers.
    closure : ClosureResult
        Closure of the kept fingers: the multipliers that prove it (or, for
        ``NOT_CLOSURE``, the escaping twist of all the candidates).
    necessity : numpy.ndarray, shape (count, d)
        Row ``r``: a unit twist ``t`` (twist coordinates, as
        :attr:`ClosureResult.escape_twist`) on which every wrench of every kept
        finger except ``kept[r]`` does non-negative power, ``W^T
        power_covector(t) >= 0``: a motion the others cannot resist, the proof
        that finger ``kept[r]`` is not redundant (empty for ``NOT_CLOSURE``).
    removed : numpy.ndarray of int
        Candidate indices in the order they were deleted.
    closure_tests : int
        Number of closure decisions made.
    stats : SolverStats
        ``"grasp"``, with the closure decisions as ``iterations`` and the wall time.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> pinch = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5),
    ...          Contact([0, 1], [0, -1], mu=0.5)]
    >>> r = grasp_synthesis(pinch)
    >>> r.kept, r.count, r.necessity.shape
    (array([0, 1]), 2, (2, 3))
    """

    status: Status
    kept: IntArray
    contacts: tuple[Contact, ...]
    closure: ClosureResult
    necessity: FloatArray
    removed: IntArray
    closure_tests: int
    stats: SolverStats

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warn_renamed(self, "seconds", "stats.seconds")
        return self.stats.seconds

    @property
    def count(self) -> int:
        """Number of kept fingers."""
        return int(self.kept.size)


def _as_order(order: Sequence[int] | ArrayLike | None, n: int) -> list[int]:
    if order is None:
        return list(range(n))
    try:
        values = np.asarray(order)
    except (TypeError, ValueError):
        values = np.asarray([], dtype=object)
    if (
        values.ndim != 1
        or not np.issubdtype(values.dtype, np.integer)
        or values.size != n
        or not np.array_equal(np.sort(values), np.arange(n))
    ):
        raise ValidationError(
            f"Expected order to be a permutation of range({n}) (the candidate indices), "
            f"got {order!r}"
        )
    return [int(i) for i in values]


def grasp_synthesis(
    candidates: Sequence[Contact],
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    torque_scale: float = 1.0,
    order: Sequence[int] | ArrayLike | None = None,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
) -> GraspSynthesis:
    """Procedure GRASP (Mason 2001, 7.1): delete redundant fingers until the grasp is minimal.

    Starting from ``candidates`` (which must be in force closure), each
    candidate in turn (in ``order``) is deleted if the remaining fingers are
    still in force closure. Because closure is monotone, the survivors form a
    minimal closure grasp: a final pass re-tests each kept finger and records
    the twist that escapes without it (``necessity``). By Steinitz's theorem
    (7.2) the result has at most ``2d`` fingers: 6 in the plane, 12 in space
    (theorem 7.3).

    Parameters
    ----------
    candidates : sequence of Contact
        All planar or all spatial.
    friction, edges, inscribed, torque_scale, atol, rtol
        Passed to :func:`mechmanip.convex.closure.force_closure` for every
        decision.
    order : sequence of int, optional
        The order in which deletion is tried: a permutation of
        ``range(len(candidates))`` (default: the given order). Different
        orders can give different minimal grasps.

    Returns
    -------
    GraspSynthesis
        With status ``NOT_CLOSURE`` (and nothing removed) when the candidates
        are not in closure to begin with; this is an answer, not an error.

    Raises
    ------
    ValidationError
        Empty or mixed candidates, a bad ``order`` or closure option.
    CertificateError
        If the minimal set had more than ``2d`` fingers, contradicting
        Steinitz's theorem (only possible through numerical trouble).

    Examples
    --------
    Eight frictionless fingers on a square, two per edge: four suffice.

    >>> from mechmanip import Contact
    >>> fingers = polygon_boundary_contacts([[0, 0], [2, 0], [2, 2], [0, 2]], per_edge=2)
    >>> r = grasp_synthesis(fingers)
    >>> r.count, r.kept
    (4, array([1, 2, 5, 6]))
    >>> grasp_synthesis(fingers[:3]).status
    <Status.FAILS: 'fails'>
    """
    start = time.perf_counter()
    items = validate_contacts(candidates)
    sequence = _as_order(order, len(items))
    scale = as_positive(torque_scale, name="torque_scale")
    tests = 0

    def decide(indices: Sequence[int]) -> ClosureResult:
        nonlocal tests
        tests += 1
        return force_closure(
            [items[i] for i in indices], friction=friction, edges=edges, inscribed=inscribed,
            length_scale=scale, atol=atol, rtol=rtol,
        )  # fmt: skip

    d = items[0].wrench_dim
    initial = decide(range(len(items)))
    if not initial.holds:
        return GraspSynthesis(
            Status.FAILS, _frozen_int(range(len(items))), tuple(items), initial,
            frozen_copy(np.zeros((0, d))), _frozen_int([]), tests,
            _stats(tests, Status.FAILS, start),
        )  # fmt: skip
    kept = list(range(len(items)))
    removed: list[int] = []
    for i in sequence:
        if len(kept) == 1:
            break
        trial = [j for j in kept if j != i]
        if decide(trial).holds:
            kept = trial
            removed.append(i)
    # The certifying pass: every kept finger must be necessary. A deletion that
    # now succeeds (closure decisions are made with a tolerance, so monotonicity
    # can fail at the margin) is performed and the pass restarts.
    while True:
        escapes = []
        for i in kept:
            without = decide([j for j in kept if j != i]) if len(kept) > 1 else None
            if without is not None and without.holds:
                kept = [j for j in kept if j != i]
                removed.append(i)
                break
            if without is None or without.escape_twist is None:
                escapes.append(np.eye(d)[0])  # no other finger: every twist escapes
            else:
                escapes.append(np.asarray(without.escape_twist))
        else:
            break
    if len(kept) > 2 * d:
        raise CertificateError(
            f"GRASP kept {len(kept)} fingers, but Steinitz's theorem bounds a minimal "
            f"closure grasp by 2d = {2 * d}; the closure decisions are unreliable here"
        )
    final = decide(kept)
    if not final.holds:
        raise CertificateError("GRASP: the kept fingers failed their final closure check")
    kept_sorted = sorted(kept)
    rows = [escapes[kept.index(i)] for i in kept_sorted]
    return GraspSynthesis(
        Status.HOLDS, _frozen_int(kept_sorted), tuple(items[i] for i in kept_sorted),
        final, frozen_copy(np.array(rows).reshape(len(rows), d)), _frozen_int(removed), tests,
        _stats(tests, Status.HOLDS, start),
    )  # fmt: skip


# ----------------------------------------------------------------------------
# Polygons
# ----------------------------------------------------------------------------


def _polygon(vertices: ArrayLike, *, atol: float) -> FloatArray:
    """Validate a simple, counter-clockwise polygon given as an (n, 2) vertex array.

    The model's :class:`~mechmanip.geometry.Polygon` decides (at least three
    distinct consecutive vertices, positive area, no crossing edges); a
    clockwise list is refused rather than reversed, because the contacts'
    inward normals depend on the order. ``atol`` is kept for the callers'
    keyword and must be a valid tolerance.
    """
    as_positive(atol, name="geometry_atol")
    return Polygon(vertices, orient=False).vertices


def _edge_contacts(v: FloatArray, params: Sequence[tuple[int, float]], mu: float) -> list[Contact]:
    """Contacts on polygon edges: (edge index, parameter t in [0, 1]) -> inward-normal contact."""
    n = v.shape[0]
    out = []
    for edge, t in params:
        a, b = v[edge], v[(edge + 1) % n]
        direction = b - a
        normal = np.array([-direction[1], direction[0]]) / float(np.linalg.norm(direction)) + 0.0
        point = a + t * direction
        if mu == 0.0:
            out.append(Contact(point, normal, 0.0, ContactModel.FRICTIONLESS))
        else:
            out.append(Contact(point, normal, mu))
    return out


def polygon_boundary_contacts(
    vertices: ArrayLike,
    *,
    per_edge: int = 3,
    mu: float = 0.0,
    inset: float = 0.1,
    atol: float = GEOMETRY_ATOL,
) -> list[Contact]:
    """Candidate contacts on every edge of a simple counter-clockwise polygon.

    On edge ``i`` (from vertex ``i`` to vertex ``i + 1``) the contacts are at
    ``v_i + t (v_{i+1} - v_i)`` for ``per_edge`` parameters ``t`` evenly spaced
    in ``[inset, 1 - inset]`` (the midpoint when ``per_edge = 1``), so every
    point is strictly inside its edge; the normal is the inward edge normal
    (the edge direction turned by +90 degrees). Contact ``k`` lies on edge
    ``k // per_edge``.

    Parameters
    ----------
    vertices : array_like, shape (n, 2)
        Polygon vertices in counter-clockwise order, ``n >= 3``; convex or
        simple non-convex.
    per_edge : int
        Contacts per edge, ``>= 1``.
    mu : float
        Friction coefficient; ``0`` gives frictionless contacts.
    inset : float
        Fraction of the edge length kept free at each end, ``0 < inset < 0.5``.
    atol : float
        Geometric tolerance (relative to the polygon size) for zero-length
        edges, zero area and touching edges (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    list of Contact
        ``n * per_edge`` planar contacts.

    Raises
    ------
    ShapeError, NonFiniteError
        Malformed vertices.
    ValidationError
        Fewer than 3 vertices, clockwise or self-intersecting polygons,
        repeated vertices, bad ``per_edge`` or ``inset``.
    FrictionError
        Negative ``mu``.

    Examples
    --------
    >>> c = polygon_boundary_contacts([[0, 0], [4, 0], [0, 3]], per_edge=1)
    >>> c[0].point, c[0].normal
    (array([2., 0.]), array([0., 1.]))
    >>> polygon_boundary_contacts([[0, 0], [0, 3], [4, 0]])
    Traceback (most recent call last):
    ...
    mechmanip.errors.ShapeError: Expected counter-clockwise polygon vertices
    """
    v = _polygon(vertices, atol=atol)
    if isinstance(per_edge, bool) or not isinstance(per_edge, (int, np.integer)) or per_edge < 1:
        raise ValidationError(f"Expected per_edge to be an integer >= 1, got {per_edge!r}")
    friction = as_friction(mu, name="mu")
    fraction = as_positive(inset, name="inset")
    if not fraction < 0.5:
        raise ValidationError(f"Expected 0 < inset < 0.5, got {inset!r}")
    count = int(per_edge)
    ts = [0.5] if count == 1 else list(np.linspace(fraction, 1.0 - fraction, count))
    params = [(edge, float(t)) for edge in range(v.shape[0]) for t in ts]
    return _edge_contacts(v, params, friction)


@dataclass(frozen=True, slots=True, eq=False)
class ClosureExistence(ArrayValue, Decision):
    """Whether some finite set of edge contacts grasps a polygon in closure, with a witness.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (alias ``EXISTS``) or ``FAILS`` (alias ``NONE``).
    endpoint_closure : ClosureResult
        The exact decision: closure of the contacts at both endpoints of every
        edge (edge normals, friction ``mu``). When it fails, its escape twist
        ``t`` has ``w . t >= 0`` for every wrench any edge contact can apply.
    grasp : tuple of Contact
        ``HOLDS``: a minimal closure grasp (at most 6 fingers) with every
        finger strictly inside an edge; empty for ``FAILS``.
    closure : ClosureResult or None
        The closure certificate of ``grasp`` (``None`` for ``FAILS``).
    edges : numpy.ndarray of int
        Edge index of each finger of ``grasp``.
    params : numpy.ndarray
        Edge parameter ``t`` in ``(0, 1)`` of each finger.
    inset : float
        The inset finally used to move the fingers off the vertices.
    stats : SolverStats
        ``"grasp"``, with the closure decisions of the final GRASP run as
        ``iterations`` and the wall time.

    Examples
    --------
    >>> r = closure_exists_on_polygon([[0, 0], [3, 0], [0, 1]])
    >>> r.holds, len(r.grasp) <= 6
    (True, True)
    """

    status: Status
    endpoint_closure: ClosureResult
    grasp: tuple[Contact, ...]
    closure: ClosureResult | None
    edges: IntArray
    params: FloatArray
    inset: float
    stats: SolverStats

    @property
    def exists(self) -> bool:
        """Deprecated name of :attr:`holds`."""
        return self._deprecated_holds("exists")

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warn_renamed(self, "seconds", "stats.seconds")
        return self.stats.seconds


def closure_exists_on_polygon(
    vertices: ArrayLike,
    *,
    mu: float = 0.0,
    inset: float = 0.1,
    min_inset: float = SYNTHESIS_MIN_INSET,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
    geometry_atol: float = GEOMETRY_ATOL,
) -> ClosureExistence:
    """Existence of a force-closure grasp by point contacts on a polygon's edges (7.1).

    The wrenches a contact on edge ``i`` can apply are ``c (n_i, p x n_i)``
    (and the friction-cone edges, for ``mu > 0``) with ``p`` moving along the
    edge: each generator is affine in the edge parameter, so the contacts on
    the closed edge span the same cone as the two endpoint contacts, and the
    open edge spans its interior part. Closure is an open condition, so a
    closure grasp with fingers strictly inside edges exists if and only if the
    ``2 n`` endpoint contacts are in closure: the decision is exact.

    When it exists, GRASP (:func:`grasp_synthesis`) reduces the endpoint
    contacts to a minimal grasp, each kept finger is moved a fraction
    ``inset`` of its edge away from its vertex (halving ``inset`` until the
    moved grasp is in closure, down to ``min_inset``), and GRASP is run again
    on the moved fingers: the witness has at most 6 fingers (theorem 7.3).
    Without friction every polygon has a closure grasp (theorem 7.1: it is not
    a surface of revolution; Mishra, Schwartz and Sharir show 4 frictionless
    fingers suffice). A disc has none (all normals pass through its centre),
    although every regular polygon approximating it has one.

    Parameters
    ----------
    vertices : array_like, shape (n, 2)
        Simple polygon, counter-clockwise.
    mu : float
        Friction coefficient of the fingers (0: frictionless).
    inset : float
        Initial fraction of the edge length between a finger and its vertex,
        ``0 < inset < 0.5``.
    min_inset : float
        Smallest inset tried before giving up (``> 0``).
    atol, rtol : float
        Closure tolerances (see :func:`mechmanip.convex.closure.force_closure`).
    geometry_atol : float
        Polygon validation tolerance (see :func:`polygon_boundary_contacts`).

    Returns
    -------
    ClosureExistence

    Raises
    ------
    ValidationError
        Malformed polygons or parameters.
    SolverError
        If the endpoint contacts are in closure but no moved grasp is, down to
        ``min_inset`` (closure holds only marginally, within the tolerance).

    References
    ----------
    B. Mishra, J. T. Schwartz and M. Sharir, "On the existence and synthesis
    of multifinger positive grips", Algorithmica 2, 1987; Mason 2001, 7.1.

    Examples
    --------
    >>> r = closure_exists_on_polygon([[-1, -1], [1, -1], [1, 1], [-1, 1]])
    >>> r.holds, len(r.grasp), bool(r.closure.holds)
    (True, 4, True)
    >>> r.edges, r.params
    (array([0, 1, 2, 3]), array([0.9, 0.1, 0.9, 0.1]))
    """
    start = time.perf_counter()
    v = _polygon(vertices, atol=geometry_atol)
    friction = as_friction(mu, name="mu")
    fraction = as_positive(inset, name="inset")
    if not fraction < 0.5:
        raise ValidationError(f"Expected 0 < inset < 0.5, got {inset!r}")
    smallest = as_positive(min_inset, name="min_inset")
    n = v.shape[0]
    ends = [(edge, t) for edge in range(n) for t in (0.0, 1.0)]
    endpoints = _edge_contacts(v, ends, friction)
    decision = force_closure(endpoints, atol=atol, rtol=rtol)
    if not decision.holds:
        return ClosureExistence(
            Status.FAILS, decision, (), None, _frozen_int([]), frozen_copy(np.zeros(0)),
            fraction, _stats(1, Status.FAILS, start),
        )  # fmt: skip
    reduced = grasp_synthesis(endpoints, atol=atol, rtol=rtol)
    chosen = [ends[i] for i in reduced.kept]
    step = fraction
    while step >= smallest:
        moved = [(edge, step if t == 0.0 else 1.0 - step) for edge, t in chosen]
        fingers = _edge_contacts(v, moved, friction)
        witness = grasp_synthesis(fingers, atol=atol, rtol=rtol)
        if witness.holds:
            final = [moved[i] for i in witness.kept]
            return ClosureExistence(
                Status.HOLDS, decision, witness.contacts, witness.closure,
                _frozen_int([e for e, _ in final]), frozen_copy(np.array([t for _, t in final])),
                step, _stats(witness.closure_tests, Status.HOLDS, start),
            )  # fmt: skip
        step /= 2.0
    raise SolverError(
        "closure exists at the polygon's vertices only within the tolerance: no grasp with "
        f"fingers inset by {smallest:g} or more of an edge is in closure"
    )
