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

Moments are taken about a reference point ``origin`` (the coordinate origin by
default; pass the centre of mass for a frame-independent measure) and divided
by ``torque_scale``, a characteristic length that makes forces and moments
commensurable.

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
>>> round(ferrari_canny(fingers).epsilon * 5**0.5, 12)
1.0
>>> ferrari_canny(fingers, norm="Linf").epsilon
1.0
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.nnls import nnls_checked
from mechmanip.convex.statics_results import warn_renamed
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import CERTIFICATE_ATOL, PYRAMID_EDGES, RANK_RTOL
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
    epsilon : float
        ``min_{|a|=1} h_P(a)``: the inscribed-ball radius when positive, the
        signed distance ``-dist(0, P)`` when negative (origin outside), 0 on
        the boundary. It equals ``h_P(worst_direction)`` (computed exactly in
        NumPy) and is optimal to within ``gap``.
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
        The generator columns used (moments about ``origin``, divided by
        ``torque_scale``).
    owner : numpy.ndarray of int, shape (K,)
        Contact index of each column.
    rank : int
        Numerical rank of the generators.
    stats : SolverStats
        ``"qhull"`` (hulls) or ``"support-expansion"`` (L-infinity by support
        points), with the support-expansion steps as ``iterations`` (0 for
        hull computations) and the wall time.

    Examples
    --------
    One frictionless finger at the origin pushing ``+y``: the wrench set is
    the single point ``(0, 1, 0)``, at distance 1 from the origin.

    >>> from mechmanip import Contact
    >>> r = ferrari_canny([Contact.frictionless([0, 0], [0, 1])])
    >>> r.status, r.epsilon, r.worst_direction
    (<Status.DEGENERATE: 'degenerate'>, -1.0, array([ 0., -1.,  0.]))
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
    """Internal: one measured hull, before it is packed into a result."""

    status: Status
    epsilon: float
    direction: FloatArray
    gap: float
    points: FloatArray
    normals: FloatArray
    offsets: FloatArray
    iterations: int = 0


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
    torque_scale: float,
) -> tuple[FloatArray, IntArray]:
    """Generator columns with moments about ``origin``, divided by ``torque_scale``."""
    w, owner = wrench_matrix(items, edges=edges, inscribed=inscribed)
    w = np.array(w, dtype=np.float64, copy=True)
    if w.shape[0] == 3:
        w[2] -= origin[0] * w[1] - origin[1] * w[0]
        w[2] /= torque_scale
    else:
        w[3:] -= np.cross(origin, w[:3].T).T
        w[3:] /= torque_scale
    return w, owner


def _unit(v: FloatArray) -> FloatArray:
    return v / float(np.linalg.norm(v))


def _min_norm_point(g: FloatArray) -> FloatArray:
    """The point of ``conv(rows of g)`` nearest the origin, by one NNLS solve.

    ``min_{x >= 0} |G^T x|^2 + (1 . x - 1)^2`` has the solution ``x = s z``
    with ``z`` the simplex weights of the nearest point and ``s = 1 / (1 +
    |G^T z|^2)``: for fixed ``z`` the best ``s`` gives ``q / (1 + q)``,
    increasing in ``q = |G^T z|^2``.
    """
    k, d = g.shape
    a = np.vstack((g.T, np.ones((1, k))))
    b = np.zeros(d + 1)
    b[-1] = 1.0
    x = nnls_checked(a, b)
    total = float(x.sum())
    if not total > 0.0:
        raise SolverError("minimum-norm point: the NNLS solution is zero")
    return np.asarray(g.T @ (x / total), dtype=np.float64)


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
    status: Status,
    fallback: FloatArray,
    points: FloatArray,
    normals: FloatArray,
    offsets: FloatArray,
) -> _Hull:
    """Origin not interior: ``epsilon = -dist(0, conv g)``, certified by the nearest point."""
    y = _min_norm_point(g)
    dist = float(np.linalg.norm(y))
    if dist > tol:
        a = -y / dist
        eps = float(np.max(g @ a))
        gap = eps + dist  # -|y| <= epsilon <= h(a)
        if not -tol <= gap <= tol:
            raise CertificateError(
                "epsilon: the nearest-point certificate failed "
                f"(h(a) = {eps:.3g}, |y| = {dist:.3g})"
            )
        return _Hull(status, eps, a, max(gap, 0.0), points, normals, offsets)
    a = _unit(fallback)
    height = float(np.max(g @ a))
    if abs(height) > tol:
        raise CertificateError(
            f"epsilon: the origin is in the hull, but h(a) = {height:.3g} along the "
            "reported boundary direction"
        )
    return _Hull(status, 0.0, a, abs(height), points, normals, offsets)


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
            g, tol=tol, status=Status.DEGENERATE, fallback=avt[-1],
            points=g, normals=empty_n, offsets=empty_b,
        ), rank  # fmt: skip
    try:
        hull = _qhull(g)
    except QhullError:
        return _flat_or_outside(
            g, tol=tol, status=Status.DEGENERATE, fallback=avt[-1],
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
    return _flat_or_outside(
        g, tol=tol, status=Status.FAILS, fallback=normals[i],
        points=vertices, normals=normals, offsets=offsets,
    ), rank  # fmt: skip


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
    torque_scale: float = 1.0,
    origin: ArrayLike | None = None,
    method: str = "support",
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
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
    ``friction="pyramid"``).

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
    torque_scale : float
        Characteristic length ``> 0`` dividing the moment components.
    origin : array_like, shape (2,) or (3,), optional
        Reference point of the moments (default: the coordinate origin).
        Moving the grasp rigidly together with ``origin`` leaves ``epsilon``
        unchanged (exactly for planar grasps and frictionless spatial ones;
        spatial pyramids are oriented by the frame, see
        :func:`mechmanip.contact.tangent_basis`).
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

    Returns
    -------
    FerrariCannyResult

    Raises
    ------
    ValidationError
        Empty or mixed contact lists, unknown ``norm`` or ``method``,
        ``torque_scale <= 0``, a malformed ``origin``.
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
    scale_length = as_positive(torque_scale, name="torque_scale")
    atol = as_positive(atol, name="atol")
    rtol = as_positive(rtol, name="rtol")
    dim = items[0].dim
    ref = np.zeros(dim) if origin is None else as_vector(origin, dim, name="origin")
    w, owner = _generators_about(
        items, edges=edges, inscribed=inscribed, origin=ref, torque_scale=scale_length
    )
    g = np.ascontiguousarray(w.T)
    tol = atol * float(np.max(np.linalg.norm(g, axis=1)))
    l1, rank = _l1_hull(g, tol=tol, rtol=rtol)
    result, exact, solver = l1, True, "qhull"
    if norm == "Linf":
        blocks = [g[owner == i] for i in range(len(items))]
        if l1.status is not Status.HOLDS:
            # the origin is in P_inf and on its boundary: h(a) = 0 along the L1 direction
            height = float(_linf_support(blocks, l1.direction[None, :])[0][0])
            result = _Hull(l1.status, 0.0, l1.direction, height, l1.points, l1.normals, l1.offsets)
            exact = False
        elif method == "support":
            result = _linf_expand(blocks, g, tol=tol, rtol=rtol, batch=2 * g.shape[1])
            exact, solver = False, "support-expansion"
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
        SolverStats(solver, "ok", result.iterations, time.perf_counter() - start),
    )
