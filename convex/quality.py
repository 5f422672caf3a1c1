"""Grasp quality: the Ferrari-Canny epsilon measure, L1 and L-infinity (Mason 2001, 7.1).

Section 7.1 measures a grasp only by its number of fingers and leaves "measures
of the quality of the grasp" to the literature (bibliographic notes, 7.6). The
most used measure is Ferrari and Canny's: the radius ``epsilon`` of the largest
ball about the origin of wrench space inside the set of resultant wrenches the
contacts can apply with unit effort. Every external wrench of magnitude at most
``epsilon`` can then be resisted with unit effort, and ``epsilon`` is the
smallest resistance over all directions.

With ``G_i`` the wrench generators of contact ``i`` (each with unit normal
force, :meth:`mechmanip.Contact.wrench_generators`) the two effort budgets are

``norm="L1"`` (total normal force 1)
    ``P_1 = conv(G_1 u ... u G_n)``;
``norm="Linf"`` (each normal force at most 1)
    ``P_inf = conv({0} u G_1) + ... + conv({0} u G_n)`` (Minkowski sum).

For either set ``P``, ``epsilon = min_{|a| = 1} h_P(a)`` with the support
function ``h_P(a) = max_{w in P} a . w``; the minimising ``a`` is the
``worst_direction``. When the origin is inside ``P`` this is the distance to
the nearest facet (the inscribed ball); when it is outside, it is the signed
distance ``-dist(0, P) < 0``, and it is 0 when the origin is on the boundary.
``epsilon > 0`` exactly when the grasp is in force closure (theorem 5.5).
``P_1`` is contained in ``P_inf``, so the L-infinity epsilon is never smaller;
``P_inf`` always contains the origin (all forces zero), so its epsilon is 0,
never negative, without closure.

Moments are taken about a reference point (``origin``: the centre of mass when
it is known, by default the contacts' centroid) and divided by a length scale
(``length_scale``: by default the grasp's radius, the largest distance from
the reference point to a contact, as GraspIt and Dex-Net use), so that forces
and moments are commensurable. With these defaults ``epsilon`` is independent
of the frame and of the units: translating, rotating (planar grasps,
frictionless spatial ones) or scaling a grasp leaves it unchanged. Both are
reported in the result (``reference``, ``length_scale``).

The book's value ``1 / sqrt(5)`` for the square of figure 5.8 is about the
square's centre with unit length scale (``length_scale=1``, the half side);
with the default scale, the radius ``sqrt(2)``, the same square scores
``1 / sqrt(6)``, at any size.

Near the boundary (``|epsilon|`` within the tolerance of 0) the decision is
taken by :func:`mechmanip.convex.closure.force_closure` with the same
generators, so that ``epsilon > 0`` exactly when it reports closure.

References
----------
C. Ferrari and J. Canny, "Planning optimal grasps", IEEE ICRA 1992.
M. T. Mason, *Mechanics of Robotic Manipulation*, 2001, sections 5.2 and 7.1.

Examples
--------
The square of figure 5.8: frictionless fingers at ``(-1, -1)`` pushing ``+y``
and ``+x`` and at ``(1, 1)`` pushing ``-y`` and ``-x``. The four wrenches are
the vertices of a tetrahedron whose facets are all at distance ``1 / sqrt(5)``:

>>> from mechmanip import Contact
>>> from mechmanip.convex.quality import ferrari_canny
>>> fingers = [Contact.frictionless([-1, -1], [0, 1]), Contact.frictionless([-1, -1], [1, 0]),
...            Contact.frictionless([1, 1], [0, -1]), Contact.frictionless([1, 1], [-1, 0])]
>>> round(ferrari_canny(fingers, length_scale=1.0).epsilon * 5**0.5, 12)
1.0
>>> ferrari_canny(fingers, norm="Linf", length_scale=1.0).epsilon
1.0

With the default length scale (the radius ``sqrt(2)``) it is ``1 / sqrt(6)``:

>>> r = ferrari_canny(fingers)
>>> round(r.epsilon * 6**0.5, 12), r.reference.tolist(), round(r.length_scale**2, 12)
(1.0, [0.0, 0.0], 2.0)
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.closure import force_closure
from mechmanip.convex.nearest_point import nearest_point
from mechmanip.convex.statics_results import warn_renamed
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import NEGATIVE, POSITIVE, Decision, SolverStats, Status
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    PYRAMID_EDGES,
    RANK_RTOL,
)
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_positive, as_vector, frozen_copy

__all__ = ["FerrariCannyResult", "ferrari_canny"]

_NORMS = ("L1", "Linf")
_METHODS = ("support", "hull")


# QualityStatus is now the one vocabulary mechmanip.results.Status: CLOSURE (HOLDS) when
# the origin is interior to the wrench set (epsilon > 0), NOT_CLOSURE (FAILS) when the set
# is full-dimensional but the origin is on its boundary or outside, DEGENERATE when the
# generators span a flat set. The old name stays for one release and warns.
__getattr__ = module_getattr(
    "mechmanip.convex.quality", {"QualityStatus": ("mechmanip.results", "Status")}
)


@dataclass(frozen=True, slots=True, eq=False)
class FerrariCannyResult(ArrayValue, Decision):
    """The Ferrari-Canny epsilon of a grasp, with the hull that proves it.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (alias ``CLOSURE``): the origin is interior to the wrench
        set, ``epsilon > 0``. ``FAILS`` (alias ``NOT_CLOSURE``): the set is
        full-dimensional but the origin is on its boundary or outside
        (``epsilon <= 0``). ``DEGENERATE``: the generators span a flat
        (lower-dimensional) set, so there is no closure and no
        full-dimensional hull (qhull is not used, or failed); ``epsilon`` is
        then ``-dist(0, P)`` (0 when the origin lies in the flat set).
        ``INACCURATE``: force closure holds, but by less than rounding, so
        that no positive ``epsilon`` could be measured (``epsilon = 0``).
    epsilon : float
        ``min_{|a|=1} h_P(a)``: the inscribed-ball radius when positive, the
        signed distance ``-dist(0, P)`` when negative (origin outside), 0 on
        the boundary. It is ``h_P(worst_direction)`` (computed exactly in
        NumPy), or 0 when that is positive but closure fails, and the true
        value lies in ``[epsilon - gap, epsilon]``.
    worst_direction : numpy.ndarray, shape (d,)
        Unit wrench direction ``a`` of the nearest facet (origin inside) or
        ``-y / |y|`` for the nearest point ``y`` of ``P`` (origin outside):
        with unit effort the contacts reach at most ``epsilon`` along ``a``.
    norm : str
        ``"L1"`` or ``"Linf"``.
    gap : float
        Certified bound on the error of ``epsilon``: a lower bound (the
        nearest facet of an inner polytope, or ``-|y|``) is within ``gap`` of
        it.
    points : numpy.ndarray, shape (m, d)
        Vertices of the hull below (``P`` itself, or an inner polytope).
    facet_normals : numpy.ndarray, shape (F, d)
        Unit outward normals ``a_f`` of the hull facets, ``a_f . w <= b_f``
        (empty for degenerate sets).
    facet_offsets : numpy.ndarray, shape (F,)
        Offsets ``b_f``; the facet distance from the origin (signed).
    exact_hull : bool
        True when the hull is all of ``P``; False when it is an inner polytope
        ``Q`` of ``P`` that shares ``P``'s nearest facet (L-infinity by support
        expansion, or the L1 hull reported for an L-infinity set without
        closure).
    wrenches : numpy.ndarray, shape (d, K)
        The generator columns used (moments about ``reference``, divided by
        ``length_scale``).
    owner : numpy.ndarray of int, shape (K,)
        Contact index of each column.
    rank : int
        Numerical rank of the generators.
    reference : numpy.ndarray, shape (2,) or (3,)
        The point the moments are taken about (``origin``, or the contacts'
        centroid).
    length_scale : float
        The length dividing the moments (``length_scale``, or the largest
        distance from ``reference`` to a contact; 1 if all contacts are at
        the reference point).
    stats : SolverStats
        ``"qhull"`` (hulls) or ``"support-expansion"`` (L-infinity by support
        points), with the support-expansion steps as ``iterations`` (0 for
        hull computations) and the wall time. Near the boundary ``attempts``
        ends with the force-closure test that decided (``"force_closure:nnls"``,
        ...).

    Examples
    --------
    One frictionless finger at the origin pushing ``+y``: the wrench set is
    the single point ``(0, 1, 0)``, at distance 1 from the origin.

    >>> from mechmanip import Contact
    >>> r = ferrari_canny([Contact.frictionless([0, 0], [0, 1])])
    >>> r.status, r.epsilon, r.worst_direction
    (<Status.DEGENERATE: 'degenerate'>, -1.0, array([ 0., -1.,  0.]))
    >>> r.reference.tolist(), r.length_scale
    ([0.0, 0.0], 1.0)
    """

    status: Status
    epsilon: float
    worst_direction: FloatArray
    norm: str
    gap: float
    points: FloatArray
    facet_normals: FloatArray
    facet_offsets: FloatArray
    exact_hull: bool
    wrenches: FloatArray
    owner: IntArray
    rank: int
    reference: FloatArray
    length_scale: float
    stats: SolverStats

    @property
    def degenerate(self) -> bool:
        """Whether the generators span only a flat set (no full-dimensional hull)."""
        return self.status is Status.DEGENERATE

    @property
    def iterations(self) -> int:
        """Deprecated: ``stats.iterations``."""
        warn_renamed(self, "iterations", "stats.iterations")
        return self.stats.iterations

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warn_renamed(self, "seconds", "stats.seconds")
        return self.stats.seconds


@dataclass(frozen=True, slots=True)
class _Hull:
    """Internal: one measured hull, before it is packed into a result.

    ``inside`` is set for an L1 set whose nearest facet is within the
    tolerance of the origin: the result if closure holds (``self`` is the
    result if it does not).
    """

    status: Status
    epsilon: float
    direction: FloatArray
    gap: float
    points: FloatArray
    normals: FloatArray
    offsets: FloatArray
    iterations: int = 0
    inside: _Hull | None = None


def _frozen_int(array: IntArray) -> IntArray:
    out = np.array(array, dtype=np.int64, copy=True)
    out.setflags(write=False)
    return out


def _generators_about(
    items: list[Contact],
    *,
    edges: int,
    inscribed: bool,
    origin: FloatArray,
    length_scale: float,
) -> tuple[FloatArray, IntArray]:
    """Generator columns with moments about ``origin``, divided by ``length_scale``.

    The moments are formed from the contact points relative to ``origin``
    (not by shifting moments about the coordinate origin), so that no digits
    are lost to a far-away frame.
    """
    local = [Contact(c.point - origin, c.normal, c.mu, c.model, c.torsion) for c in items]
    w, owner = wrench_matrix(local, edges=edges, inscribed=inscribed)
    w = np.array(w, dtype=np.float64, copy=True)
    w[2 if w.shape[0] == 3 else slice(3, None)] /= length_scale
    return w, owner


def _unit(v: FloatArray) -> FloatArray:
    return v / float(np.linalg.norm(v))


def _facets(hull: Any) -> tuple[FloatArray, FloatArray]:
    eq = np.asarray(hull.equations, dtype=np.float64)
    normals = eq[:, :-1]
    lengths = np.linalg.norm(normals, axis=1)
    return normals / lengths[:, None], -eq[:, -1] / lengths


def _qhull(points: FloatArray, *, incremental: bool = False) -> Any:
    """ConvexHull of a copy, joggled (``QJ``) if qhull fails.

    A copy because qhull's option ``Qbb`` rescales the caller's array in place.
    """
    try:
        return ConvexHull(points.copy(), incremental=incremental)
    except QhullError:
        return ConvexHull(points.copy(), incremental=incremental, qhull_options="QJ")


def _flat_or_outside(
    g: FloatArray,
    *,
    tol: float,
    rtol: float,
    status: Status,
    fallback: FloatArray,
    points: FloatArray,
    normals: FloatArray,
    offsets: FloatArray,
) -> _Hull:
    """Origin not interior: ``epsilon = -dist(0, conv g)``, certified by the nearest point.

    Any point ``y`` of the set and any unit ``a`` bound ``-|y| <= epsilon <=
    h(a)``; the better of ``a = -y / |y|`` and ``fallback`` (a facet normal or
    the normal of the flat set) is kept. The origin being not interior,
    ``epsilon <= 0`` too; within ``tol`` of the set it is reported as 0. The
    interval's width is the reported ``gap`` (no exception: near the
    boundary the direction ``-y / |y|`` of a tiny ``y`` is inexact).
    """
    y = nearest_point(g, rtol=rtol)
    dist = float(np.linalg.norm(y))
    directions = [_unit(fallback)] if dist == 0.0 else [-y / dist, _unit(fallback)]
    heights = [float(np.max(g @ a)) for a in directions]
    best = int(np.argmin(heights))
    eps = 0.0 if dist <= tol else min(heights[best], 0.0)
    return _Hull(status, eps, directions[best], eps + dist, points, normals, offsets)


def _l1_hull(g: FloatArray, *, tol: float, rtol: float) -> tuple[_Hull, int]:
    """Epsilon of ``conv(rows of g)`` (the L1 set), and the linear rank of ``g``."""
    d = g.shape[1]
    sv = np.linalg.svd(g, compute_uv=False)
    rank = int(np.sum(sv > rtol * float(sv[0]))) if sv[0] > 0.0 else 0
    centred = g - g.mean(axis=0)
    _, asv, avt = np.linalg.svd(centred, full_matrices=True)
    affine = int(np.sum(asv > rtol * max(float(sv[0]), 1.0)))
    empty_n, empty_b = np.zeros((0, d)), np.zeros(0)
    if affine < d:
        return _flat_or_outside(
            g, tol=tol, rtol=rtol, status=Status.DEGENERATE, fallback=avt[-1],
            points=g, normals=empty_n, offsets=empty_b,
        ), rank  # fmt: skip
    try:
        hull = _qhull(g)
    except QhullError:
        return _flat_or_outside(
            g, tol=tol, rtol=rtol, status=Status.DEGENERATE, fallback=avt[-1],
            points=g, normals=empty_n, offsets=empty_b,
        ), rank  # fmt: skip
    normals, offsets = _facets(hull)
    vertices = g[np.asarray(hull.vertices)]
    _check_facets(g, normals, offsets, tol)
    i = int(np.argmin(offsets))
    if offsets[i] > tol:
        a = normals[i]
        eps = float(np.max(g @ a))
        gap = eps - float(offsets[i])
        if abs(gap) > tol:
            raise CertificateError(f"epsilon: the nearest facet is not supporting (gap {gap:.3g})")
        return _Hull(
            Status.HOLDS, eps, a, max(gap, 0.0), vertices, normals, offsets
        ), rank  # fmt: skip
    outside = _flat_or_outside(
        g, tol=tol, rtol=rtol, status=Status.FAILS, fallback=normals[i],
        points=vertices, normals=normals, offsets=offsets,
    )  # fmt: skip
    if offsets[i] < -tol:
        return outside, rank
    # within tol of the boundary: measure the inside answer too; the caller decides
    directions = [normals[i]]
    exact = _facet_normal(g[np.asarray(hull.simplices)[i]], normals[i], rtol)
    if exact is not None:
        directions.append(exact)
    heights = [float(np.max(g @ a)) for a in directions]
    best = int(np.argmin(heights))
    lower = max(float(offsets[i]), 0.0)
    inside = _Hull(
        Status.HOLDS, heights[best], directions[best], max(heights[best] - lower, 0.0),
        vertices, normals, offsets,
    )  # fmt: skip
    return replace(outside, inside=inside), rank


def _violation(points: FloatArray, normals: FloatArray, offsets: FloatArray) -> float:
    """Largest amount by which a point violates a facet inequality ``a . w <= b``."""
    return float(np.max(points @ normals.T - offsets[None, :]))


def _check_facets(points: FloatArray, normals: FloatArray, offsets: FloatArray, tol: float) -> None:
    """Every point must satisfy every facet inequality (re-check of qhull's output)."""
    worst = _violation(points, normals, offsets)
    if worst > tol:
        raise CertificateError(f"epsilon: a hull facet cuts off an input point by {worst:.3g}")


def _linf_support(
    blocks: list[FloatArray], directions: FloatArray
) -> tuple[FloatArray, FloatArray, IntArray]:
    """Support function of ``sum_i conv({0} u G_i)``: values, support points, choices.

    ``choice[r, i]`` is the generator of contact ``i`` used (``-1``: zero force).
    """
    m, d = directions.shape
    values = np.zeros(m)
    points = np.zeros((m, d))
    choice = np.full((m, len(blocks)), -1, dtype=np.int64)
    rows = np.arange(m)
    for i, block in enumerate(blocks):
        dots = directions @ block.T
        j = np.argmax(dots, axis=1)
        best = dots[rows, j]
        positive = best > 0.0
        values += np.where(positive, best, 0.0)
        points += np.where(positive[:, None], block[j], 0.0)
        choice[positive, i] = j[positive]
    return values, points, choice


def _joggled_hull(points: FloatArray) -> Any:
    """Incremental qhull on joggled input (``QJ``): simplicial, no merges, robust to the
    many coplanar points of a Minkowski sum (the merging modes fail on them)."""
    return ConvexHull(points.copy(), incremental=True, qhull_options="QJ")


def _facet_normal(vertices: FloatArray, reference: FloatArray, rtol: float) -> FloatArray | None:
    """The unit normal of the hyperplane through ``d`` points, oriented like ``reference``.

    Used to undo qhull's joggle (``QJ`` perturbs the points by about ``1e-10``):
    the facet's own, unperturbed vertices give its exact normal, unless they
    are affinely dependent (then ``None``). Any unit direction ``a`` gives the
    valid upper bound ``h(a) >= epsilon``, so this can only tighten the answer.
    """
    diffs = vertices[1:] - vertices[0]
    _, sv, vt = np.linalg.svd(diffs, full_matrices=True)
    if sv.size < vertices.shape[1] - 1 or not sv[-1] > rtol * sv[0]:
        return None
    normal: FloatArray = vt[-1]
    return normal if float(normal @ reference) > 0.0 else -normal


def _linf_expand(
    blocks: list[FloatArray], g: FloatArray, *, tol: float, rtol: float, batch: int
) -> _Hull:
    """L-infinity epsilon by support expansion (the expanding-polytope idea of GJK/EPA).

    ``Q`` starts as ``conv(G) ⊂ P_inf`` (which holds the origin inside). Each
    step takes the ``batch`` facets of ``Q`` nearest the origin, queries the
    support points of ``P_inf`` along their normals, and adds those beyond
    their facet. Always ``d_Q <= epsilon <= h(a)`` (inner ball of ``Q ⊂ P``;
    any direction bounds the minimum), so the loop stops once ``h(a) - d_Q <=
    tol``. Each step adds a vertex of ``P_inf`` beyond the nearest facet, so it
    terminates. A hull that fails its checks is rebuilt once from its points.
    """
    hull = _joggled_hull(g)
    seen: set[bytes] = set()
    best, best_a = np.inf, np.zeros(g.shape[1])
    steps = 0
    rebuilt = False
    try:
        while True:
            normals, offsets = _facets(hull)
            points = np.asarray(hull.points)
            order = np.argsort(offsets)[:batch]
            nearest = float(offsets[order[0]])
            values, pts, choice = _linf_support(blocks, normals[order])
            r = int(np.argmin(values))
            done = min(best, float(values[r])) - nearest <= tol
            band = offsets <= min(best, float(values[r])) + tol
            if not nearest > tol or (
                done and _violation(points, normals[band], offsets[band]) > tol
            ):
                if rebuilt:
                    raise SolverError(
                        "L-infinity epsilon: qhull returned an inconsistent inner hull "
                        f"(nearest facet {nearest:.3g}) twice"
                    )
                hull.close()
                hull, rebuilt = _joggled_hull(points), True
                continue
            rebuilt = False
            if values[r] < best:
                best, best_a = float(values[r]), normals[order[r]]
            if done:
                simplex = np.asarray(hull.simplices)[order[0]]
                exact = _facet_normal(points[simplex], normals[order[0]], rtol)
                if exact is not None:
                    height = float(_linf_support(blocks, exact[None, :])[0][0])
                    if height < best:
                        best, best_a = height, exact
                break
            fresh = []
            for row in range(order.size):
                key = choice[row].tobytes()
                if values[row] > offsets[order[row]] + tol and key not in seen:
                    seen.add(key)
                    fresh.append(pts[row])
            if not fresh:
                raise SolverError("L-infinity epsilon: support expansion stalled")
            steps += 1
            try:
                hull.add_points(np.array(fresh))
            except QhullError:
                hull.close()
                hull = _joggled_hull(np.vstack((points, np.array(fresh))))
        vertices = points[np.asarray(hull.vertices)]
    finally:
        hull.close()
    return _Hull(
        Status.HOLDS, best, best_a, max(best - nearest, 0.0), vertices, normals, offsets,
        steps,
    )  # fmt: skip


def _vertices_of(points: FloatArray, rtol: float) -> FloatArray:
    """The extreme points of a finite set, in the affine subspace it spans."""
    centred = points - points.mean(axis=0)
    _, sv, vt = np.linalg.svd(centred, full_matrices=False)
    if not sv[0] > 0.0:
        return points[:1]
    r = int(np.sum(sv > rtol * float(sv[0])))
    if r == 1:
        t = centred @ vt[0]
        return points[[int(np.argmin(t)), int(np.argmax(t))]]
    try:
        hull = _qhull(centred @ vt[:r].T)
    except QhullError:
        return np.unique(points, axis=0)
    vertices: FloatArray = points[np.asarray(hull.vertices)]
    return vertices


def _linf_minkowski(blocks: list[FloatArray], *, tol: float, rtol: float) -> _Hull:
    """L-infinity epsilon from the explicit Minkowski sum, pruned to hull vertices per contact."""
    d = blocks[0].shape[1]
    total = np.zeros((1, d))
    for block in blocks:
        summand = np.vstack((np.zeros((1, d)), block))
        total = (total[:, None, :] + summand[None, :, :]).reshape(-1, d)
        total = _vertices_of(total, rtol)
    hull = _qhull(total)
    normals, offsets = _facets(hull)
    points = total[np.asarray(hull.vertices)]
    _check_facets(total, normals, offsets, tol)
    i = int(np.argmin(offsets))
    a = normals[i]
    eps = float(_linf_support(blocks, a[None, :])[0][0])
    gap = eps - float(offsets[i])
    if abs(gap) > tol:
        raise CertificateError(f"epsilon: the nearest facet is not supporting (gap {gap:.3g})")
    return _Hull(Status.HOLDS, eps, a, max(gap, 0.0), points, normals, offsets)


def ferrari_canny(
    contacts: Sequence[Contact],
    *,
    norm: str = "L1",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    length_scale: float | None = None,
    origin: ArrayLike | None = None,
    method: str = "support",
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
    torque_scale: float | None = None,
) -> FerrariCannyResult:
    """The Ferrari-Canny epsilon quality of a grasp (largest origin-centred ball in the wrench set).

    ``epsilon = min_{|a| = 1} h_P(a)`` for the set ``P`` of resultant wrenches
    at unit effort (see the module docstring):

    * ``norm="L1"``: ``P = conv(union of the generators)``, total normal
      force 1. Computed with qhull; when the origin is not inside, ``epsilon``
      is the **signed distance** ``-dist(0, P)`` (negative: origin outside),
      from the nearest point of ``P`` (one NNLS solve).
    * ``norm="Linf"``: ``P = sum_i conv({0} u G_i)``, each normal force at
      most 1. ``P`` contains the origin, so ``epsilon >= 0``, and it is 0
      exactly when the grasp is not in closure.

    ``epsilon > 0`` if and only if the contacts are in force closure with the
    same generators (:func:`mechmanip.convex.closure.force_closure` with
    ``friction="pyramid"``): when the nearest facet is within ``atol`` of the
    origin, that test decides (recorded in ``stats.attempts``), so the two
    agree up to the boundary; no exception is raised there.

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial; each contact's ``mu`` and model are used.
    norm : {"L1", "Linf"}
        Effort budget: total normal force, or the largest normal force.
    edges : int
        Friction-pyramid edges per spatial Coulomb contact.
    inscribed : bool
        Inscribed (conservative) or circumscribed pyramids.
    length_scale : float, optional
        Characteristic length ``> 0`` dividing the moment components
        (default: the grasp's radius, the largest distance from the reference
        point to a contact, or 1 if that is 0). Pass ``1.0`` for moments in
        the units of the data (the book's convention).
    origin : array_like, shape (2,) or (3,), optional
        Reference point of the moments: the centre of mass when known
        (default: the contacts' centroid). Moving the grasp rigidly together
        with ``origin`` leaves ``epsilon`` unchanged (exactly for planar
        grasps and frictionless spatial ones; spatial pyramids are oriented by
        the frame, see :func:`mechmanip.contact.tangent_basis`); so does
        scaling it with the default ``length_scale``.
    method : {"support", "hull"}
        L-infinity only. ``"support"`` (default) grows an inner polytope from
        support points of ``P`` until its nearest facet is a facet of ``P``;
        ``"hull"`` builds the whole Minkowski sum (pruned to hull vertices
        after each contact), whose size grows like ``prod(k_i + 1)``: about
        3,000 vertices and 450,000 facets, several seconds, for 4 spatial
        contacts with 8 edges.
    atol : float
        Tolerance of the decisions and certificate checks, relative to the
        largest generator norm (default
        :data:`mechmanip.tolerances.CERTIFICATE_ATOL`). ``epsilon`` within
        ``atol`` of 0 counts as "not in closure", and is reported as 0 when
        the origin is within ``atol`` of the set.
    rtol : float
        Relative singular-value threshold for the rank and for flat sets
        (default :data:`mechmanip.tolerances.RANK_RTOL`).
    torque_scale : float, optional
        Deprecated spelling of ``length_scale`` (one release, with a
        ``DeprecationWarning``).

    Returns
    -------
    FerrariCannyResult

    Raises
    ------
    ValidationError
        Empty or mixed contact lists, unknown ``norm`` or ``method``,
        ``length_scale <= 0``, a malformed ``origin``.
    CertificateError, SolverError
        If qhull's hull or the nearest point fails its NumPy re-check.

    Notes
    -----
    Degenerate sets (generators spanning a flat, or qhull failing twice, the
    second time joggled) are not errors: the result has status
    ``DEGENERATE`` and ``epsilon = -dist(0, P) <= 0``.

    The support expansion queries the 2d nearest facets per step (``d`` the
    wrench dimension) and uses an incremental, joggled (``QJ``) qhull, whose
    facet offsets are accurate to about ``1e-11``; the reported ``epsilon``
    is the exact support value along ``worst_direction``.

    References
    ----------
    Ferrari and Canny, "Planning optimal grasps", ICRA 1992; Mason 2001,
    theorem 5.5 and section 7.1.

    Examples
    --------
    Two fingers with ``mu = 0.5`` squeezing a unit disc along a diameter:

    >>> from mechmanip import Contact
    >>> grasp = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
    >>> l1 = ferrari_canny(grasp)
    >>> linf = ferrari_canny(grasp, norm="Linf")
    >>> l1.holds, round(l1.epsilon, 6), round(linf.epsilon, 6)
    (True, 0.333333, 0.57735)
    >>> l1.reference.tolist(), l1.length_scale
    ([0.0, 0.0], 1.0)

    Scaled by 1000 and moved far away, the grasp scores the same:

    >>> far = [Contact(1000 * c.point + 1e6, c.normal, mu=0.5) for c in grasp]
    >>> abs(ferrari_canny(far).epsilon - l1.epsilon) < 1e-12
    True

    Without friction the wrenches are collinear and the measure is 0:

    >>> flat = ferrari_canny([Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])])
    >>> flat.status.value, flat.epsilon
    ('degenerate', 0.0)
    """
    start = time.perf_counter()
    items = validate_contacts(contacts)
    if norm not in _NORMS:
        raise ValidationError(f"Expected norm to be 'L1' or 'Linf', got {norm!r}")
    if method not in _METHODS:
        raise ValidationError(f"Expected method to be 'support' or 'hull', got {method!r}")
    if torque_scale is not None:
        warnings.warn(
            "ferrari_canny(torque_scale=...) is now length_scale=...; the old name goes in "
            "the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        if length_scale is not None:
            raise ValidationError("Expected length_scale or torque_scale, not both")
        length_scale = torque_scale
    atol = as_positive(atol, name="atol")
    rtol = as_positive(rtol, name="rtol")
    dim = items[0].dim
    points = np.array([c.point for c in items])
    ref = points.mean(axis=0) if origin is None else as_vector(origin, dim, name="origin")
    if length_scale is None:
        radius = float(np.max(np.linalg.norm(points - ref, axis=1)))
        scale_length = radius if radius > 0.0 else 1.0
    else:
        scale_length = as_positive(length_scale, name="length_scale")
    w, owner = _generators_about(
        items, edges=edges, inscribed=inscribed, origin=ref, length_scale=scale_length
    )
    g = np.ascontiguousarray(w.T)
    tol = atol * float(np.max(np.linalg.norm(g, axis=1)))
    l1, rank = _l1_hull(g, tol=tol, rtol=rtol)
    attempts: tuple[str, ...] = ()
    near = l1.inside
    if near is not None:
        holds, note = _closure_decides(
            items, edges=edges, inscribed=inscribed, atol=atol, rtol=rtol
        )
        attempts = ("qhull", note)
        if holds is None:  # the closure test gave no answer: the sign of the nearest facet
            holds = float(np.min(near.offsets)) > 0.0
        if holds:
            l1 = (
                near if near.epsilon > 0.0 else replace(near, status=Status.INACCURATE, epsilon=0.0)
            )
    result, exact, solver = l1, True, "qhull"
    if norm == "Linf":
        blocks = [g[owner == i] for i in range(len(items))]
        if l1.status is Status.HOLDS and near is not None:
            # closure by less than the tolerance: bounds from the L1 set
            result, exact = _linf_bounds(l1, blocks), False
        elif l1.status is not Status.HOLDS:
            # the origin is in P_inf and on its boundary: h(a) = 0 along the L1 direction
            height = float(_linf_support(blocks, l1.direction[None, :])[0][0])
            result = _Hull(l1.status, 0.0, l1.direction, height, l1.points, l1.normals, l1.offsets)
            exact = False
        elif method == "support":
            exact, solver = False, "support-expansion"
            try:
                result = _linf_expand(blocks, g, tol=tol, rtol=rtol, batch=2 * g.shape[1])
            except SolverError as exc:  # (joggled qhull near the boundary): the bounds answer
                attempts = (*(attempts or ("qhull",)), f"support-expansion:{exc}", "l1-bounds")
                result, solver = _linf_bounds(l1, blocks), "l1-bounds"
        else:
            result = _linf_minkowski(blocks, tol=tol, rtol=rtol)
    return FerrariCannyResult(
        result.status,
        float(result.epsilon),
        frozen_copy(result.direction + 0.0),
        norm,
        float(result.gap),
        frozen_copy(result.points),
        frozen_copy(result.normals),
        frozen_copy(result.offsets),
        exact,
        frozen_copy(w),
        _frozen_int(owner),
        rank,
        frozen_copy(ref + 0.0),
        scale_length,
        SolverStats(solver, "ok", result.iterations, time.perf_counter() - start, attempts),
    )


def _linf_bounds(l1: _Hull, blocks: list[FloatArray]) -> _Hull:
    """L-infinity epsilon bounded by the L1 set: ``P_1`` is inside ``P_inf``, so the L1
    lower bound holds, and ``h_inf`` along every L1 facet normal bounds it above."""
    candidates = (
        np.vstack((l1.direction[None, :], l1.normals))
        if l1.normals.size
        else (l1.direction[None, :])
    )
    heights = _linf_support(blocks, candidates)[0]
    best = int(np.argmin(heights))
    lower = l1.epsilon - l1.gap
    height = float(heights[best])
    return replace(l1, epsilon=height, direction=candidates[best], gap=max(height - lower, 0.0))


def _closure_decides(
    items: list[Contact], *, edges: int, inscribed: bool, atol: float, rtol: float
) -> tuple[bool | None, str]:
    """Force closure of the same generators, for a set whose boundary is within ``atol``.

    Returns the decision (``None`` if the test answered neither yes nor no, or
    raised) and a note for ``stats.attempts``.
    """
    try:
        closure = force_closure(
            items, friction="pyramid", edges=edges, inscribed=inscribed, atol=atol, rtol=rtol
        )
    except (CertificateError, SolverError) as exc:
        return None, f"force_closure:{type(exc).__name__}"
    if closure.status in POSITIVE or closure.status in NEGATIVE:
        return closure.holds, f"force_closure:{closure.stats.solver}"
    return None, f"force_closure:{closure.status.value}"
