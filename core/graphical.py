"""Mason's planar graphical methods: Reuleaux's method, moment labeling and the force dual.

Each method draws a polyhedral convex cone of planar twists or wrenches (a
cone in R^3) as its central projection onto the oriented plane (Mason 2001,
sections 2.5 and 5.5-5.9). Here every construction is computed exactly, as a
cone of homogeneous triples ``(x, y, w)`` of the oriented plane, and returned
as data (:class:`ConeRegion`): the cone's irredundant generators, its facets,
and the labeled regions of the drawing (the ``+`` and ``-`` polygons clipped
to a viewing box and the arcs of ideal points).

Conventions
-----------
The conventions of :mod:`mechmanip.planar` are used throughout:

* the instantaneous centre of a twist ``(vx, vy, omega)`` is the oriented
  point ``(-vy, vx, omega)``; the twist of a centre ``(x, y, w)`` is
  ``(y, -x, w)`` (:func:`~mechmanip.planar.twist_from_center`);
* the force dual of a wrench ``(fx, fy, n)`` is ``(-fy, fx, n)`` (eq. 5.42),
  and the wrench of a dual point ``(x, y, w)`` is ``(y, -x, w)``.

Both maps are the same rotation of coordinates, so the power of a wrench on a
twist is the dot product of their triples: ``w . t = dual(w) . center(t)``.
The moment of a wrench about the point ``p`` is ``dual(w) . (px, py, 1)``, so

* the **line of action** of a wrench is the directed line of the oriented
  plane whose covector is its dual: moments are positive on its left;
* the label of ``p`` by a wrench is the sign of that moment (section 5.7);
* a directed line ``l`` (covector) and the oriented point with the same triple
  are **duals** (figures 5.15-5.16): the lines through a point ``P`` have duals
  on the line ``P*``.

The three methods are then (table of section 5.9):

* **Reuleaux** (sections 2.5, 5.6): the centres of the first-order feasible
  twists ``T = {t : w_i . t >= 0}`` of unilateral contacts with normal
  wrenches ``w_i``; in triples ``{h : d_i . h >= 0}``, ``d_i = dual(w_i)``.
* **Moment labeling** (section 5.7): the same construction for any wrenches
  (contact normals or friction-cone edges): the projection of the cone
  supplementary to the wrench cone ``W = pos({w_i})``. A wrench is in ``W``
  exactly when its moment is non-negative about every ``+`` point and
  non-positive about every ``-`` point of the labeling, that is when its line
  of action has the ``+`` region on its left and the ``-`` region on its
  right (figure 5.14).
* **Force dual** (section 5.8): the projection of ``W`` itself through the
  dual map, the hull of the duals of the generators; it covers the oriented
  plane exactly when ``W`` is all of wrench space (force closure).

Moment labeling and force dual of the same wrenches are supplementary cones:
:func:`supplementary_region` converts between them (each vertex of one is an
edge of the other), and Reuleaux's region of frictionless contacts is the
moment labeling of their normals.

Method
------
The cones are computed in R^3 by cross products, independently of the convex
engine: the facets of ``pos(G)`` are the planes ``g_i x g_j`` that have every
generator on their non-negative side (for cones of rank 3; ranks 2, 1, 0 are
handled in the span), and the generators of the supplementary cone are those
facet normals. Decisions use one absolute tolerance ``atol`` on unit triples.

A cone thinner than the tolerance is flat: when the unit generators have
``s_min / s_max <= max(10 atol sqrt(k), 1e-13)`` (singular values, ``k``
generators) the cone is computed in their plane, since its facets could not be
told apart. Closure that rests on such a margin (frictionless normals within
about ``1e-8`` of concurrency at the default ``atol = 1e-9``) is reported as
*no* closure, while :func:`mechmanip.convex.closure.force_closure`, whose rank
tolerance is :data:`~mechmanip.tolerances.RANK_RTOL` ``= 1e-10``, reports
closure down to ratios of about ``1e-10``: the two can disagree only in that
band of ratios (pass a smaller ``atol`` to move it).

Examples
--------
Two antiparallel frictionless fingers on a square (figure 2.19a): the body can
only turn clockwise about centres in the strip between the normals.

>>> from mechmanip import Contact
>>> from mechmanip.graphical import reuleaux
>>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
>>> region = reuleaux(fingers, box=(-2, 2, -2, 2))
>>> region.label([0.0, 0.0]), region.label([1.0, 0.0])
('-', '')
>>> region.negative
array([[-0.5, -2. ],
       [ 0.5, -2. ],
       [ 0.5,  2. ],
       [-0.5,  2. ]])
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, planar_cross, validate_contacts
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.planar import OrientedPoint
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "CONE_ATOL",
    "ConeRegion",
    "OrientedLine",
    "PlaneCover",
    "RegionKind",
    "ZigzagLocus",
    "closure_arrangements",
    "covers_oriented_plane",
    "dual_line",
    "dual_point",
    "force_dual_hull",
    "friction_cone_segment",
    "line_of_action",
    "line_through",
    "moment_label",
    "moment_labeling",
    "oriented_hull",
    "reuleaux",
    "supplementary_region",
    "twist_of_center",
    "wrench_of_dual",
    "zigzag_locus",
]

#: Default tolerance of the cone computations, on unit homogeneous triples.
CONE_ATOL: float = 1e-9

Box = tuple[float, float, float, float]

#: Smallest ``|g_i x g_j|`` of a generator pair that defines a candidate facet.
_PAIR_MIN = 1e-6

# Presentation and bookkeeping thresholds (not decisions): noise below _NOISE is zeroed
# in results, _PRINT_SNAP snaps polygon vertices, _SIGN_ATOL picks canonical signs and
# _ANGLE_ATOL keeps arc starts in (-pi, pi].
_NOISE = 1e-15
_PRINT_SNAP = 1e-13
_SIGN_ATOL = 1e-12
_ANGLE_ATOL = 1e-12

PLUS, MINUS, BOTH = "+", "-", "+/-"


# ---------------------------------------------------------------------------
# Coordinates: twists, wrenches and oriented points
# ---------------------------------------------------------------------------


def _to_point_rows(rows: FloatArray) -> FloatArray:
    """Twist or wrench rows ``(a, b, c)`` to oriented-plane triples ``(-b, a, c)``."""
    return np.column_stack([-rows[:, 1], rows[:, 0], rows[:, 2]]) + 0.0


def _from_point_rows(rows: FloatArray) -> FloatArray:
    """Oriented-plane triples ``(x, y, w)`` to twist or wrench rows ``(y, -x, w)``."""
    return np.column_stack([rows[:, 1], -rows[:, 0], rows[:, 2]]) + 0.0


def twist_of_center(points: ArrayLike) -> FloatArray:
    """Return the twists ``(y, -x, w)`` whose instantaneous centres are the triples ``(x, y, w)``.

    The row-wise inverse of :func:`mechmanip.planar.instantaneous_center`
    (section 5.6), for arrays of triples.

    Parameters
    ----------
    points : array_like of shape (k, 3) or (3,)
        Homogeneous triples (or one triple).

    Returns
    -------
    numpy.ndarray of the same shape

    Examples
    --------
    >>> twist_of_center([2.0, 0.0, 1.0])  # unit rotation about (2, 0)
    array([ 0., -2.,  1.])
    """
    a = np.asarray(as_finite_array(points, name="points"))
    if a.shape == (3,):
        return np.asarray(_from_point_rows(a[None, :])[0])
    return _from_point_rows(as_finite_array(a, name="points", shape=(None, 3)))


def wrench_of_dual(points: ArrayLike) -> FloatArray:
    """Return the wrenches ``(y, -x, w)`` whose force duals are the triples ``(x, y, w)``.

    The row-wise inverse of :func:`mechmanip.planar.force_dual` (eq. 5.42).

    Parameters
    ----------
    points : array_like of shape (k, 3) or (3,)

    Returns
    -------
    numpy.ndarray of the same shape

    Examples
    --------
    >>> wrench_of_dual([-1.0, 0.0, -1.0])  # the finger at (-1, -1) pushing +y
    array([ 0.,  1., -1.])
    """
    return twist_of_center(points)


def _triples(points: Sequence[OrientedPoint] | ArrayLike, name: str) -> FloatArray:
    if isinstance(points, OrientedPoint):
        return np.array([points.homogeneous])
    if isinstance(points, (list, tuple)) and any(isinstance(p, OrientedPoint) for p in points):
        rows = []
        for i, p in enumerate(points):
            if isinstance(p, OrientedPoint):
                rows.append(p.homogeneous)
            else:
                rows.append(as_vector(p, 3, name=f"{name}[{i}]"))
        return _nonzero_rows(np.array(rows, dtype=np.float64).reshape(-1, 3), name)
    a = as_finite_array(points, name=name)
    if a.size == 0:
        return np.zeros((0, 3))
    return _nonzero_rows(as_finite_array(a, name=name, shape=(None, 3)), name)


def _nonzero_rows(rows: FloatArray, name: str) -> FloatArray:
    """The triples of oriented points: ``(0, 0, 0)`` is no point (a zero wrench is fine)."""
    zero = np.flatnonzero(~rows.any(axis=1))
    if zero.size:
        raise ValidationError(
            f"Expected {name} to be non-zero homogeneous triples, got (0, 0, 0) at row {zero[0]}"
        )
    return rows


def _wrench_rows(wrenches: Any, name: str) -> FloatArray:
    """Contacts (their wrench generators: friction edges or normals) or wrench rows."""
    if isinstance(wrenches, Contact):
        wrenches = [wrenches]
    if isinstance(wrenches, (list, tuple)) and wrenches and isinstance(wrenches[0], Contact):
        items = validate_contacts(list(wrenches))
        if not items[0].is_planar:
            raise ValidationError("Expected planar contacts (2-d points), got spatial contacts")
        return np.vstack([c.wrench_generators() for c in items])
    a = as_finite_array(wrenches, name=name)
    if a.size == 0:
        return np.zeros((0, 3))
    return as_finite_array(a, name=name, shape=(None, 3))


def _normal_rows(contacts: Sequence[Contact]) -> FloatArray:
    items = validate_contacts(list(contacts))
    if not items[0].is_planar:
        raise ValidationError("Expected planar contacts (2-d points), got spatial contacts")
    return np.array([c.normal_wrench() for c in items], dtype=np.float64)


# ---------------------------------------------------------------------------
# Exact cones in R^3
# ---------------------------------------------------------------------------


def _unit_rows(g: FloatArray, atol: float) -> FloatArray:
    if g.shape[0] == 0:
        return g.reshape(0, 3)
    norms = np.linalg.norm(g, axis=1)
    keep = norms > atol * max(1.0, float(norms.max()))
    return np.asarray(g[keep] / norms[keep, None], dtype=np.float64)


def _dedupe(rows: FloatArray, tol: float) -> FloatArray:
    out: list[FloatArray] = []
    for r in rows:
        if not any(float(np.max(np.abs(r - s))) <= tol for s in out):
            out.append(r)
    return np.array(out, dtype=np.float64).reshape(-1, 3)


def _clean(rows: FloatArray) -> FloatArray:
    """Round away signed zeros and 1e-17 noise so that results print and compare cleanly."""
    out = np.where(np.abs(rows) < _NOISE, 0.0, rows) + 0.0
    return np.asarray(out, dtype=np.float64)


def _complement(basis: FloatArray) -> FloatArray:
    """Orthonormal rows spanning the orthogonal complement of the orthonormal rows ``basis``."""
    r = basis.shape[0]
    if r == 0:
        return np.eye(3)
    _, _, vt = np.linalg.svd(np.vstack([basis, np.zeros((3 - r, 3))]) if r < 3 else basis)
    comp = vt[r:]
    for i in range(comp.shape[0]):  # canonical sign: first large entry positive
        j = int(np.argmax(np.abs(comp[i]) > _SIGN_ATOL))
        if comp[i, j] < 0:
            comp[i] = -comp[i]
    return np.asarray(comp, dtype=np.float64)


def _pairs(basis: FloatArray) -> FloatArray:
    rows = []
    for b in basis:
        rows.extend([b, -b])
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


def _facets(generators: FloatArray, atol: float) -> FloatArray:
    """Rows ``N`` with ``pos(G) = {x : N x >= 0}``, irredundant (facets, then ``+-`` pairs).

    Rank 3: facets are the supporting planes through two non-parallel
    generators, ``+-(g_i x g_j)``. Rank 2: in-plane facets ``+-(u x g_i)`` and
    the pair ``+-u`` for the plane normal ``u``. Rank 1: the ray's direction
    (if it is not a line) and ``+-`` a basis of the complement. Rank 0: the
    six ``+-e_j``.
    """
    g = _unit_rows(generators, atol)
    if g.shape[0] == 0:
        return _pairs(np.eye(3))
    sv = np.linalg.svd(g, compute_uv=False)
    # a cone thinner than the tolerance is flat: its facets could not be told apart
    flat = max(10.0 * atol * math.sqrt(g.shape[0]), 1e-13)
    rank = int(np.count_nonzero(sv > flat * float(sv[0])))
    merge = 10.0 * atol
    if rank == 3:
        i, j = np.triu_indices(g.shape[0], 1)
        cand = np.cross(g[i], g[j])
        norms = np.linalg.norm(cand, axis=1)
        ok = norms > _PAIR_MIN
        cand = cand[ok] / norms[ok, None]
        cand = np.vstack([cand, -cand])
        valid = cand[(cand @ g.T).min(axis=1) >= -atol] if cand.size else cand
        return _dedupe(valid, merge)
    if rank == 2:
        _, _, vt = np.linalg.svd(g)
        u = vt[2] / np.linalg.norm(vt[2])
        g2 = g - np.outer(g @ u, u)
        g2 = _unit_rows(g2, atol)
        cand = np.cross(u, g2)
        cand = cand / np.linalg.norm(cand, axis=1)[:, None]
        cand = np.vstack([cand, -cand])
        valid = _dedupe(cand[(cand @ g2.T).min(axis=1) >= -atol], merge)
        return np.vstack([valid, _pairs(u[None, :])])
    # rank 1: a ray or a line
    d = g[0]
    line = bool((g @ d).min() < 0.0)
    comp = _complement(d[None, :])
    rows = [] if line else [d[None, :]]
    return np.vstack([*rows, _pairs(comp)])


@dataclass(frozen=True, slots=True)
class _Cone:
    generators: FloatArray  # irredundant: extreme rays, then +- pairs of the lineality
    facets: FloatArray  # irredundant: facets, then +- pairs closing the span


def _cone(generators: FloatArray, atol: float) -> _Cone:
    """Both descriptions of ``pos(G)``: irredundant generators and facets.

    The generators are the facets of the dual cone ``pos(facets)``; they are
    empty exactly when the facets positively span R^3 (``pos(G) = {0}``).
    """
    facets = _facets(generators, atol)
    if facets.shape[0] == 0:  # all of R^3
        return _Cone(_pairs(np.eye(3)), facets.reshape(0, 3))
    gens = _facets(facets, atol)
    # re-check: the given generators and the computed ones satisfy every facet
    g = _unit_rows(generators, atol)
    for rows in (g, gens):
        if rows.shape[0] and float((rows @ facets.T).min()) < -100.0 * atol:
            raise CertificateError(
                "oriented-plane cone: a generator violates a computed facet (the cone is "
                "degenerate at the scale of atol)"
            )
    return _Cone(_clean(gens).reshape(-1, 3), _clean(facets).reshape(-1, 3))


def _dual_cone(c: _Cone) -> _Cone:
    """The supplementary (dual) cone ``{y : y . x >= 0 for x in C}``: swap the descriptions."""
    if c.generators.shape[0] == 0:  # dual of {0} is R^3
        return _Cone(_pairs(np.eye(3)), np.zeros((0, 3)))
    if c.facets.shape[0] == 0:  # dual of R^3 is {0}
        return _Cone(np.zeros((0, 3)), _pairs(np.eye(3)))
    return _Cone(c.facets, c.generators)


# ---------------------------------------------------------------------------
# Regions of the oriented plane
# ---------------------------------------------------------------------------


class RegionKind(enum.Enum):
    """What the points of a :class:`ConeRegion` stand for (table of section 5.9)."""

    HULL = "hull"
    REULEAUX = "reuleaux"
    MOMENT_LABELING = "moment labeling"
    FORCE_DUAL = "force dual"


#: Default viewing boxes leave out finite points farther than this from the origin (the
#: duals of lines passing close to the origin), which would shrink the drawing to a dot.
_FAR = 20.0


def _as_box(box: ArrayLike | None, points: FloatArray | None = None, *, far: bool = False) -> Box:
    if box is None:
        if points is not None and far and points.shape[0]:
            points = points[np.linalg.norm(points, axis=1) <= _FAR]
        if points is None or points.shape[0] == 0:
            return (-3.0, 3.0, -3.0, 3.0)
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
        half = max(2.0 * half, 1.0) + 1.0
        return (
            float(centre[0] - half),
            float(centre[0] + half),
            float(centre[1] - half),
            float(centre[1] + half),
        )
    b = as_vector(box, 4, name="box (xmin, xmax, ymin, ymax)")
    if not (b[0] < b[1] and b[2] < b[3]):
        raise ValidationError(
            f"Expected box (xmin, xmax, ymin, ymax) with xmin < xmax and ymin < ymax, got "
            f"({b[0]:g}, {b[1]:g}, {b[2]:g}, {b[3]:g})"
        )
    return (float(b[0]), float(b[1]), float(b[2]), float(b[3]))


def _clip_polygon(facets: FloatArray, box: Box, atol: float) -> FloatArray:
    """Vertices (counter-clockwise) of ``{p in box : N (p, 1) >= 0}``; 0, 1, 2 or more rows.

    Vertex enumeration: every intersection of two boundary lines (facet lines
    and box sides) that satisfies all constraints.
    """
    xmin, xmax, ymin, ymax = box
    scale = max(abs(xmin), abs(xmax), abs(ymin), abs(ymax), 1.0)
    rows = [np.array([1.0, 0.0, -xmin]), np.array([-1.0, 0.0, xmax])]
    rows += [np.array([0.0, 1.0, -ymin]), np.array([0.0, -1.0, ymax])]
    for n in facets:
        a = float(np.hypot(n[0], n[1]))
        if a <= atol:
            if n[2] < -atol:
                return np.zeros((0, 2))
            continue
        rows.append(n / a)
    c = np.array(rows)
    tol = atol * scale * 10.0
    pts = []
    for i in range(len(c)):
        for j in range(i + 1, len(c)):
            m = np.array([c[i, :2], c[j, :2]])
            det = float(np.linalg.det(m))
            if abs(det) <= 1e-12:
                continue
            p = np.linalg.solve(m, -np.array([c[i, 2], c[j, 2]]))
            if float((c[:, :2] @ p + c[:, 2]).min()) >= -tol:
                pts.append(p)
    if not pts:
        return np.zeros((0, 2))
    v = np.array(pts)
    uniq: list[FloatArray] = []
    for p in v:
        if not any(float(np.max(np.abs(p - q))) <= 10.0 * tol for q in uniq):
            uniq.append(p)
    v = np.array(uniq)
    if v.shape[0] >= 3:
        centre = v.mean(axis=0)
        order = np.argsort(np.arctan2(v[:, 1] - centre[1], v[:, 0] - centre[0]))
        v = v[order]
        # drop vertices in the middle of an edge (collinear with their neighbours)
        keep = []
        for k in range(v.shape[0]):
            a, b, cc = v[k - 1], v[k], v[(k + 1) % v.shape[0]]
            cross = (b[0] - a[0]) * (cc[1] - a[1]) - (b[1] - a[1]) * (cc[0] - a[0])
            if abs(cross) > tol * scale:
                keep.append(k)
        v = v[keep] if len(keep) >= 3 else v
    elif v.shape[0] == 2:
        v = v[np.lexsort((v[:, 1], v[:, 0]))]
    # snap rounding noise (1e-16 relative) so that vertices print as the numbers they are
    snapped = np.round(v, 12)
    return np.asarray(np.where(np.abs(snapped) < _PRINT_SNAP, 0.0, snapped) + 0.0, dtype=np.float64)


def _ideal_arcs(facets: FloatArray, atol: float) -> FloatArray:
    """Arcs ``[start, end]`` (radians) of ideal points ``(cos a, sin a, 0)`` in the cone."""
    cons = np.array([n[:2] for n in facets if float(np.hypot(n[0], n[1])) > atol]).reshape(-1, 2)
    if cons.shape[0] == 0:
        return np.array([[-math.pi, math.pi]])
    cons = cons / np.linalg.norm(cons, axis=1)[:, None]
    cand = np.concatenate(
        [np.arctan2(cons[:, 0], -cons[:, 1]), np.arctan2(-cons[:, 0], cons[:, 1])]
    )

    def feasible(a: float) -> bool:
        return bool((cons @ np.array([math.cos(a), math.sin(a)])).min() >= -atol)

    ang = np.sort(np.array([a for a in cand if feasible(float(a))]))
    if ang.size == 0:
        return np.zeros((0, 2))
    uniq = [float(ang[0])]
    for a in ang[1:]:
        if float(a) - uniq[-1] > math.sqrt(atol):
            uniq.append(float(a))
    if len(uniq) > 1 and uniq[0] + 2 * math.pi - uniq[-1] <= math.sqrt(atol):
        uniq.pop()
    n = len(uniq)
    if n == 1:
        a0 = uniq[0] + (2 * math.pi if uniq[0] <= -math.pi + _ANGLE_ATOL else 0.0)
        return np.array([[a0, a0]])
    # gap k runs from uniq[k] to uniq[k + 1] (cyclically); it is inside or outside
    inside = []
    for k in range(n):
        lo, hi = uniq[k], uniq[(k + 1) % n] + (2 * math.pi if k == n - 1 else 0.0)
        inside.append(feasible(0.5 * (lo + hi)))
    if all(inside):
        return np.array([[-math.pi, math.pi]])
    k = next(i for i in range(n) if not inside[i - 1])  # the gap before angle k is outside
    arcs: list[list[float]] = []
    visited = 0
    while visited < n:
        steps = 0
        while inside[(k + steps) % n]:
            steps += 1
        start, end = uniq[k], uniq[(k + steps) % n]
        while end < start:
            end += 2 * math.pi
        if start <= -math.pi + _ANGLE_ATOL:  # keep starts in (-pi, pi]
            start, end = start + 2 * math.pi, end + 2 * math.pi
        arcs.append([start, end])
        visited += steps + 1
        k = (k + steps + 1) % n
    return np.array(sorted(arcs))


@dataclass(frozen=True, slots=True, eq=False)
class ConeRegion(ArrayValue):
    """A polyhedral cone of the oriented plane, as a drawing and as data (Mason 2001, 5.5-5.9).

    The cone ``C`` of homogeneous triples ``h = (x, y, w)`` is given two ways,
    ``C = pos(generators) = {h : facets @ h >= 0}``, and drawn as its central
    projection: the ``+`` region (``(x, y)`` with ``(x, y, 1)`` in ``C``), the
    ``-`` region (``-(x, y, 1)`` in ``C``) and the ideal points
    ``(cos a, sin a, 0)`` in ``C``.

    Attributes
    ----------
    kind : RegionKind
        What a point stands for: a rotation centre (``REULEAUX``), a twist of
        the supplementary cone of a wrench cone (``MOMENT_LABELING``), the dual
        of a wrench (``FORCE_DUAL``), or a plain point (``HULL``).
    generators : numpy.ndarray of shape (k, 3)
        Unit triples: the extreme rays, then a pair ``b, -b`` per basis vector
        of the lineality space. Empty when ``C = {0}`` (an empty drawing).
    facets : numpy.ndarray of shape (p, 3)
        Unit inward normals (directed lines of the oriented plane): the facets,
        then pairs ``u, -u`` closing the span. Empty when ``C`` is everything.
    box : tuple of float
        ``(xmin, xmax, ymin, ymax)``, the viewing box of the polygons.
    positive, negative : numpy.ndarray of shape (m, 2)
        Vertices of the ``+`` and ``-`` regions clipped to the box,
        counter-clockwise; 2 rows for a segment, 1 for a point, 0 if empty.
    ideal : numpy.ndarray of shape (j, 2)
        Arcs ``[start, end]`` (radians, ``end >= start``) of ideal points in
        ``C``; ``[[-pi, pi]]`` is the whole line at infinity, a zero-length
        arc a single ideal point.
    atol : float
        Tolerance of the membership tests on unit triples.

    Examples
    --------
    The hull of the points ``(0, 0)`` and ``(1, 0)`` labelled ``+``:

    >>> r = oriented_hull([[0, 0, 1], [1, 0, 1]], box=(-1, 2, -1, 1))
    >>> r.positive, r.negative.shape, r.ideal.shape
    (array([[0., 0.],
           [1., 0.]]), (0, 2), (0, 2))
    >>> r.contains([0.5, 0, 1]), r.contains([0.5, 0, -1]), r.label([2.0, 0.0])
    (True, False, '')
    """

    kind: RegionKind
    generators: FloatArray
    facets: FloatArray
    box: Box
    positive: FloatArray
    negative: FloatArray
    ideal: FloatArray
    atol: float

    def __post_init__(self) -> None:
        for name in ("generators", "facets", "positive", "negative", "ideal"):
            object.__setattr__(self, name, frozen_copy(getattr(self, name)))

    # -- the cone -----------------------------------------------------------

    @property
    def covers_plane(self) -> bool:
        """Whether the region is the whole oriented plane (the cone is R^3, no facets).

        For a force-dual region this is force closure; for Reuleaux or moment
        labeling regions the supplementary statement is :attr:`is_empty`.

        Examples
        --------
        >>> oriented_hull([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]]).covers_plane
        True
        """
        return int(self.facets.shape[0]) == 0

    @property
    def is_empty(self) -> bool:
        """Whether the region has no point at all (the cone is ``{0}``).

        Examples
        --------
        >>> oriented_hull(np.zeros((0, 3))).is_empty
        True
        """
        return int(self.generators.shape[0]) == 0

    @property
    def lineality(self) -> int:
        """Dimension of the largest linear subspace in the cone (0 for a pointed cone).

        Examples
        --------
        >>> oriented_hull([[0, 0, 1], [0, 0, -1]]).lineality  # antipodal pair
        1
        """
        if self.is_empty:
            return 0
        if self.covers_plane:
            return 3
        g = self.generators
        pairs = sum(
            1
            for i in range(g.shape[0])
            for j in range(i + 1, g.shape[0])
            if float(np.max(np.abs(g[i] + g[j]))) <= 1e-9
        )
        return pairs

    @property
    def dimension(self) -> int:
        """Dimension of the cone's span (2 for a segment or line of the oriented plane).

        Examples
        --------
        >>> oriented_hull([[0, 0, 1], [1, 0, 1]]).dimension
        2
        """
        if self.is_empty:
            return 0
        return int(np.linalg.matrix_rank(self.generators, tol=1e-9))

    def contains(self, point: OrientedPoint | ArrayLike) -> bool:
        """Whether the oriented point (or homogeneous triple) is in the region.

        Exact: ``facets @ h >= -atol`` for the unit triple ``h``.

        Examples
        --------
        >>> r = oriented_hull([[0, 0, 1], [1, 0, 1]])
        >>> r.contains(OrientedPoint.finite(0.25, 0.0)), r.contains([1, 0, 0])
        (True, False)
        """
        h = _unit_triple(point)
        if self.facets.shape[0] == 0:
            return True
        return bool(float((self.facets @ h).min()) >= -self.atol)

    def label(self, xy: ArrayLike) -> str:
        """The label of the Euclidean point ``(x, y)``: ``'+'``, ``'-'``, ``'+/-'`` or ``''``.

        Examples
        --------
        >>> oriented_hull([[0, 0, 1], [0, 0, -1]]).label([0, 0])
        '+/-'
        """
        p = as_vector(xy, 2, name="point (x, y)")
        plus = self.contains(np.array([p[0], p[1], 1.0]))
        minus = self.contains(np.array([-p[0], -p[1], -1.0]))
        return BOTH if plus and minus else PLUS if plus else MINUS if minus else ""

    # -- twists and wrenches ---------------------------------------------------

    def contains_twist(self, twist: ArrayLike) -> bool:
        """Whether a planar twist ``(vx, vy, omega)`` is in the twist cone this region shows.

        For ``REULEAUX`` and ``MOMENT_LABELING`` regions the region *is* the
        twist cone (its points are instantaneous centres); for ``FORCE_DUAL``
        the twist cone is the supplementary cone (the twists on which every
        wrench of the cone does non-negative power).

        Examples
        --------
        >>> from mechmanip import Contact
        >>> r = reuleaux([Contact([0.0, 0.0], [0.0, 1.0])])
        >>> r.contains_twist([0.0, 1.0, 0.0]), r.contains_twist([0.0, -1.0, 0.0])
        (True, False)
        """
        t = as_vector(twist, 3, name="planar twist (vx, vy, omega)")
        h = np.array([-t[1], t[0], t[2]])
        if self.kind is RegionKind.FORCE_DUAL:
            return _in_dual(self.generators, h, self.atol)
        return self.contains(h) if np.any(h) else True

    def contains_wrench(self, wrench: ArrayLike | OrientedLine) -> bool:
        """Whether a planar wrench ``(fx, fy, n)`` is in the wrench cone this region shows.

        For ``FORCE_DUAL`` regions: its dual is in the region. For
        ``MOMENT_LABELING`` (and ``REULEAUX``, read as the labeling of the
        contact normals): its moment is ``>= 0`` about every ``+`` point and
        ``<= 0`` about every ``-`` point, including the points at infinity;
        equivalently its line of action keeps the ``+`` region on its left and
        the ``-`` region on its right (figure 5.14). Decided exactly on the
        region's generators.

        Parameters
        ----------
        wrench : array_like of shape (3,), or OrientedLine
            The wrench, or its directed line of action (:func:`line_of_action`),
            which fixes the wrench up to a positive scale.

        Examples
        --------
        >>> from mechmanip import Contact
        >>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
        >>> m = moment_labeling(fingers)
        >>> m.contains_wrench([0.0, 1.0, -0.5]), m.contains_wrench([0.0, 1.0, 0.7])
        (True, False)

        By the line of action: upward through ``(-1, 0)``, left of the strip, is possible.

        >>> m.contains_wrench(line_through([-1.0, 0.0, 1.0], [-1.0, 1.0, 1.0]))
        True
        """
        if isinstance(wrench, OrientedLine):
            h = np.array(wrench.covector)
        else:
            w = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
            h = np.array([-w[1], w[0], w[2]])
        if self.kind is RegionKind.FORCE_DUAL or self.kind is RegionKind.HULL:
            return self.contains(h) if np.any(h) else True
        return _in_dual(self.generators, h, self.atol)

    def twist_generators(self) -> FloatArray:
        """Generators ``(vx, vy, omega)`` of the twist cone (see :meth:`contains_twist`).

        Examples
        --------
        >>> from mechmanip import Contact
        >>> reuleaux([Contact([0.0, 0.0], [0.0, 1.0])]).twist_generators()[0]
        array([0., 1., 0.])
        """
        cone = _Cone(self.generators, self.facets)
        if self.kind in (RegionKind.FORCE_DUAL, RegionKind.HULL):
            cone = _dual_cone(cone)
        return _from_point_rows(cone.generators.reshape(-1, 3))

    def wrench_generators(self) -> FloatArray:
        """Generators ``(fx, fy, n)`` of the wrench cone (see :meth:`contains_wrench`).

        Examples
        --------
        >>> force_dual_hull([[0.0, 1.0, -1.0]]).wrench_generators()
        array([[ 0.        ,  0.70710678, -0.70710678]])
        """
        cone = _Cone(self.generators, self.facets)
        if self.kind in (RegionKind.REULEAUX, RegionKind.MOMENT_LABELING):
            cone = _dual_cone(cone)
        return _from_point_rows(cone.generators.reshape(-1, 3))


def _unit_triple(point: OrientedPoint | ArrayLike) -> FloatArray:
    if isinstance(point, OrientedPoint):
        return point.homogeneous
    h = as_vector(point, 3, name="homogeneous point (x, y, w)")
    n = float(np.linalg.norm(h))
    if n == 0.0:
        raise ValidationError("Expected a non-zero homogeneous triple, got (0, 0, 0)")
    return np.asarray(h / n)


def _in_dual(generators: FloatArray, h: FloatArray, atol: float) -> bool:
    """Whether ``h`` has non-negative product with every generator (the supplementary cone)."""
    n = float(np.linalg.norm(h))
    if n == 0.0 or generators.shape[0] == 0:
        return True
    return bool(float((generators @ (h / n)).min()) >= -atol)


def _region(kind: RegionKind, cone: _Cone, box: Box, atol: float) -> ConeRegion:
    facets = cone.facets
    if cone.generators.shape[0] == 0:
        empty = np.zeros((0, 2))
        return ConeRegion(kind, cone.generators, facets, box, empty, empty, empty, atol)
    positive = _clip_polygon(facets, box, atol)
    negative = _clip_polygon(-facets, box, atol)
    ideal = _ideal_arcs(facets, atol) if facets.shape[0] else np.array([[-math.pi, math.pi]])
    return ConeRegion(kind, cone.generators, facets, box, positive, negative, ideal, atol)


def _atol(atol: float) -> float:
    return as_positive(atol, name="atol")


# ---------------------------------------------------------------------------
# Lines of the oriented plane and the dual map (sections 5.5, 5.8)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class OrientedLine(ArrayValue):
    """A directed line of the oriented plane: a covector ``l`` up to positive scale.

    The points on the line are the ``h`` with ``l . h = 0``; ``l . h > 0`` is
    its positive side. For ``+`` points it is the Euclidean line
    ``a x + b y + c = 0`` (``l = (a, b, c)``) directed with the positive side on
    its left, i.e. along ``(b, -a)``; ``-`` points see the sides swapped.
    ``l = (0, 0, 1)`` is the line at infinity (every finite ``+`` point on its
    positive side). The line of action of a wrench is the line whose covector
    is the wrench's force dual (:func:`line_of_action`), and a line and the
    point with the same triple are duals (:func:`dual_point`, figure 5.15).

    Parameters
    ----------
    covector : array_like of shape (3,)
        Not all zero; stored with unit length.

    Examples
    --------
    >>> line = OrientedLine([0.0, 1.0, 0.0])  # the x axis, directed along +x
    >>> line.direction, line.side([0.0, 1.0, 1.0]), line.side([0.0, -1.0, 1.0])
    (array([1., 0.]), 1, -1)
    >>> line.side([0.0, 1.0, -1.0])  # the - point at (0, -1) is on the positive side
    1
    """

    covector: FloatArray

    def __post_init__(self) -> None:
        c = as_vector(self.covector, 3, name="line covector (a, b, c)")
        n = float(np.linalg.norm(c))
        if n == 0.0:
            raise ValidationError("Expected a line covector (a, b, c) not all zero, got (0, 0, 0)")
        object.__setattr__(self, "covector", frozen_copy(c / n + 0.0))

    @property
    def at_infinity(self) -> bool:
        """Whether this is the line at infinity (``a = b = 0``).

        Examples
        --------
        >>> OrientedLine([0, 0, -2]).at_infinity
        True
        """
        return bool(float(np.hypot(self.covector[0], self.covector[1])) <= 1e-12)

    @property
    def direction(self) -> FloatArray:
        """Unit direction ``(b, -a) / |(a, b)|`` of the line as seen in the ``+`` plane.

        Examples
        --------
        >>> OrientedLine([1.0, 0.0, 0.0]).direction  # the y axis, directed along -y
        array([ 0., -1.])
        """
        a, b, _ = self.covector
        n = math.hypot(a, b)
        if n <= 1e-12:
            raise ValidationError("Expected a finite line, got the line at infinity")
        return np.array([b / n, -a / n]) + 0.0

    @property
    def point_nearest_origin(self) -> FloatArray:
        """The Euclidean point of the line closest to the origin, ``-c (a, b) / (a^2 + b^2)``.

        Examples
        --------
        >>> OrientedLine([0.0, 1.0, -2.0]).point_nearest_origin  # y = 2
        array([0., 2.])
        """
        a, b, c = self.covector
        n2 = a * a + b * b
        if n2 <= 1e-24:
            raise ValidationError("Expected a finite line, got the line at infinity")
        return np.array([-c * a / n2, -c * b / n2]) + 0.0

    def side(self, point: OrientedPoint | ArrayLike, *, atol: float = CONE_ATOL) -> int:
        """``+1``, ``-1`` or ``0``: the sign of ``l . h`` for the unit triple of ``point``.

        Examples
        --------
        >>> OrientedLine([0, 1, 0]).side([5, 0, 1])
        0
        """
        v = float(self.covector @ _unit_triple(point))
        return 0 if abs(v) <= atol else (1 if v > 0 else -1)


def line_through(
    a: OrientedPoint | ArrayLike, b: OrientedPoint | ArrayLike, *, atol: float = CONE_ATOL
) -> OrientedLine:
    """Return the directed line through two oriented points, from ``a`` towards ``b``.

    The covector is ``a x b`` (section 5.5): for two ``+`` points the line runs
    from ``a`` to ``b`` with its positive side on the left, and it is the line
    of action of a force at ``a`` pointing at ``b``. Two points that are not
    antipodes determine one great circle; two ideal points give the line at
    infinity.

    Parameters
    ----------
    a, b : OrientedPoint or array_like of shape (3,)
    atol : float
        The points must not be equal or antipodal: ``|a x b| > atol`` for
        the unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    OrientedLine

    Raises
    ------
    ValidationError
        If the points coincide or are antipodes.

    References
    ----------
    Mason 2001, section 5.5.

    Examples
    --------
    >>> line = line_through(OrientedPoint.finite(0, 0), OrientedPoint.finite(1, 1))
    >>> line.direction
    array([0.70710678, 0.70710678])
    >>> line_through([1, 0, 0], [0, 1, 0]).at_infinity
    True
    """
    ha, hb = _unit_triple(a), _unit_triple(b)
    c = np.cross(ha, hb)
    if float(np.linalg.norm(c)) <= atol:
        raise ValidationError(
            "Expected two points that are neither equal nor antipodes, got triples "
            f"{np.round(ha, 6)} and {np.round(hb, 6)}: they do not determine a line"
        )
    return OrientedLine(c)


def line_of_action(wrench: ArrayLike) -> OrientedLine:
    """Return the directed line of action of a planar wrench ``(fx, fy, n)``.

    Its covector is the force dual ``(-fy, fx, n)``: the moment of the wrench
    about a point ``p`` is ``(-fy, fx, n) . (px, py, 1)``, zero on the line,
    positive on its left (the ``+`` side of the moment labeling, section 5.7).

    Parameters
    ----------
    wrench : array_like of shape (3,)
        Not zero; a pure couple gives the line at infinity.

    Returns
    -------
    OrientedLine

    References
    ----------
    Mason 2001, sections 5.1 and 5.7.

    Examples
    --------
    >>> line = line_of_action([0.0, 1.0, -1.0])  # force +y acting at x = -1
    >>> line.direction, line.point_nearest_origin
    (array([0., 1.]), array([-1.,  0.]))
    """
    w = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
    if not np.any(w):
        raise ValidationError("Expected a non-zero planar wrench, got (0, 0, 0)")
    return OrientedLine(np.array([-w[1], w[0], w[2]]))


def dual_point(line: OrientedLine) -> OrientedPoint:
    """Return the oriented point dual to a directed line (figure 5.15).

    The dual of ``l = (a, b, c)`` is the point with the same triple: on the
    perpendicular from the origin to the line, on the other side of the
    origin, at the inverse of the line's distance (exercise 5.6), labelled
    with the sign of ``c``. For a line of action this is the force dual of
    the wrench (eq. 5.42).

    Examples
    --------
    >>> dual_point(line_of_action([0.0, 1.0, -1.0]))
    OrientedPoint.finite(1.0, 0.0, sign=-1)
    """
    if not isinstance(line, OrientedLine):
        raise ValidationError(f"Expected an OrientedLine, got {type(line).__name__}")
    return OrientedPoint(line.covector)


def dual_line(point: OrientedPoint | ArrayLike) -> OrientedLine:
    """Return the directed line dual to an oriented point (figure 5.16).

    The dual of ``P`` is the locus of the duals of all lines through ``P``:
    the line whose covector is ``P``'s triple (``l . P = 0`` for the lines
    through ``P``, so their duals ``l`` satisfy ``P . l = 0``). ``dual_point``
    and ``dual_line`` are inverse: ``P** = P``.

    Examples
    --------
    >>> line = dual_line(OrientedPoint.finite(0.0, 2.0))
    >>> line.point_nearest_origin  # y = -1/2
    array([ 0. , -0.5])
    """
    return OrientedLine(_unit_triple(point))


# ---------------------------------------------------------------------------
# Convex hulls in the oriented plane (section 5.5)
# ---------------------------------------------------------------------------


def oriented_hull(
    points: Sequence[OrientedPoint] | ArrayLike,
    *,
    box: ArrayLike | None = None,
    atol: float = CONE_ATOL,
) -> ConeRegion:
    """Return the convex hull of oriented points: the projection of ``pos`` of their triples.

    Two points of the same sign give the segment between them; of opposite
    signs, the line through them minus the segment between them (crossing the
    line at infinity); antipodes give just the two points (section 5.5,
    figure 5.10). The hull of a set of points is the central projection of the
    cone their triples span, so every case, including ideal points and hulls
    that cross the line at infinity, follows from the cone.

    Parameters
    ----------
    points : sequence of OrientedPoint or array_like of shape (k, 3)
        The points (homogeneous triples, any positive scale); may be empty.
    box : array_like of shape (4,), optional
        ``(xmin, xmax, ymin, ymax)`` for the polygons; default around the
        finite points within 20 of the origin.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``HULL``.

    References
    ----------
    Mason 2001, section 5.5, figure 5.10, exercise 5.2.

    Examples
    --------
    A ``+`` point and a ``-`` point: two rays that meet at infinity.

    >>> r = oriented_hull([OrientedPoint.finite(0, 0), OrientedPoint.finite(1, 0, sign=-1)],
    ...                   box=(-2, 2, -1, 1))
    >>> r.positive, r.negative
    (array([[-2.,  0.],
           [ 0.,  0.]]), array([[1., 0.],
           [2., 0.]]))
    >>> np.degrees(r.ideal)  # the ideal point at the -x end of the line
    array([[180., 180.]])
    """
    tol = _atol(atol)
    h = _triples(points, "points")
    finite = h[np.abs(h[:, 2]) > tol] if h.shape[0] else h
    xy = finite[:, :2] / finite[:, 2:3] if finite.shape[0] else None
    return _region(RegionKind.HULL, _cone(h, tol), _as_box(box, xy, far=True), tol)


@dataclass(frozen=True, slots=True, eq=False)
class PlaneCover(ArrayValue):
    """Whether the hull of oriented points is the whole oriented plane, with the proof.

    Attributes
    ----------
    holds : bool
        The hull is everything: the triples positively span R^3 (theorem 5.5).
    multipliers : numpy.ndarray of shape (k,) or None
        When it holds: strictly positive ``k`` with ``sum k_i h_i = 0`` and
        ``sum k = 1`` (re-checked).
    escape : numpy.ndarray of shape (3,) or None
        When not: a unit covector ``l`` with ``l . h_i >= 0`` for every point, a
        directed line with all the points on its non-negative side, so the
        pole ``-l`` is not in the hull (re-checked).

    Examples
    --------
    >>> cover = covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]])
    >>> cover.holds, bool(np.all(cover.multipliers > 0)), cover.escape
    (True, True, None)
    """

    holds: bool
    multipliers: FloatArray | None
    escape: FloatArray | None


def covers_oriented_plane(
    points: Sequence[OrientedPoint] | ArrayLike, *, atol: float = CONE_ATOL
) -> PlaneCover:
    """Decide whether the convex hull of oriented points is the whole oriented plane.

    This is the graphical test of force closure and first-order form closure
    (section 5.8, figure 5.19): the duals of the contact wrenches cover the
    oriented plane exactly when their cone is all of wrench space. The
    decision comes from the facets of the cone (:func:`oriented_hull`); the
    multipliers are then found by non-negative least squares, ``k = 1 + x``
    with ``x >= 0`` minimising ``|H^T x + sum h_i|``.

    Parameters
    ----------
    points : sequence of OrientedPoint or array_like of shape (k, 3)
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    PlaneCover

    Raises
    ------
    CertificateError
        If the certificate fails its re-check (the cone is degenerate at the
        scale of ``atol``).
    SolverError
        If scipy's NNLS for the multipliers stops at its iteration limit.

    References
    ----------
    Mason 2001, section 5.8 (arrangements yielding closure), theorem 5.5.

    Examples
    --------
    Three ``+`` points never cover: every point is on the positive side of the
    escaping line, so its pole is outside the hull.

    >>> cover = covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1]])
    >>> cover.holds, bool(np.all(np.array([[1, 0, 1], [0, 1, 1], [-1, -1, 1]]) @ cover.escape >= 0))
    (False, True)
    """
    tol = _atol(atol)
    h = _unit_rows(_triples(points, "points"), tol)
    cone = _cone(h, tol)
    if cone.facets.shape[0]:
        escape = cone.facets[0]
        if h.shape[0] and float((h @ escape).min()) < -10.0 * tol:
            raise CertificateError("oriented-plane cover: the escaping line failed its check")
        return PlaneCover(False, None, frozen_copy(escape))
    from scipy.optimize import nnls

    try:
        x = nnls(h.T, -h.sum(axis=0))[0]
    except RuntimeError as exc:  # scipy's iteration limit
        raise SolverError(f"oriented-plane cover: NNLS for the multipliers failed ({exc})") from exc
    k = (1.0 + x) / float(h.shape[0] + x.sum())
    if float(np.linalg.norm(h.T @ k)) > 1e3 * tol or float(k.min()) <= 0.0:
        raise CertificateError("oriented-plane cover: the positive multipliers failed their check")
    return PlaneCover(True, frozen_copy(k), None)


# ---------------------------------------------------------------------------
# Reuleaux's method, moment labeling, force dual (sections 2.5, 5.6-5.8, 6.4)
# ---------------------------------------------------------------------------


def _contact_points(contacts: Any) -> FloatArray | None:
    if isinstance(contacts, Contact):
        return np.array([contacts.point])
    if isinstance(contacts, (list, tuple)) and contacts and isinstance(contacts[0], Contact):
        return np.array([c.point for c in contacts if isinstance(c, Contact)])
    return None


def moment_label(wrench: ArrayLike, xy: ArrayLike, *, atol: float = CONE_ATOL) -> str:
    """The moment label of the point ``(x, y)`` for one wrench: ``'+'``, ``'-'`` or ``'+/-'``.

    The sign of the wrench's moment about the point: ``'+'`` left of the line
    of action, ``'-'`` right of it, ``'+/-'`` on it (section 5.7). For the
    normal wrench of a unilateral contact it is Reuleaux's label (figure
    2.18): the rotations about the point that do not push into the contact.

    Parameters
    ----------
    wrench : array_like of shape (3,)
    xy : array_like of shape (2,)
    atol : float
        The point is on the line when ``|moment| <= atol * |wrench|``.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> w = Contact([0.0, 0.0], [0.0, 1.0]).normal_wrench()  # pushing up at the origin
    >>> moment_label(w, [-1, 0]), moment_label(w, [1, 0]), moment_label(w, [0, 3])
    ('+', '-', '+/-')
    """
    w = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
    p = as_vector(xy, 2, name="point (x, y)")
    if not np.any(w):
        raise ValidationError("Expected a non-zero planar wrench, got (0, 0, 0): it labels nothing")
    m = float(-w[1] * p[0] + w[0] * p[1] + w[2])
    if abs(m) <= atol * float(np.linalg.norm(w)):
        return BOTH
    return PLUS if m > 0 else MINUS


def reuleaux(
    contacts: Sequence[Contact], *, box: ArrayLike | None = None, atol: float = CONE_ATOL
) -> ConeRegion:
    """Reuleaux's method: the signed rotation centres allowed by unilateral contacts.

    Each contact normal labels the plane: centres to its left admit only
    positive rotations, to its right only negative ones, and on it both
    (figure 2.18); the consistently labelled points remain (figure 2.19).
    Exactly, the region is the central projection of the cone of first-order
    feasible twists ``T = {t : w_i . t >= 0}`` (eq. 5.39, section 5.6) through
    the instantaneous-centre map, including centres at infinity
    (translations). Friction does not change the kinematics: only the normals
    are used.

    Parameters
    ----------
    contacts : sequence of Contact
        Planar contacts.
    box : array_like of shape (4,), optional
        Viewing box ``(xmin, xmax, ymin, ymax)``; default around the contacts.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``REULEAUX``; empty when the contacts immobilise the body to
        first order (form closure).

    Raises
    ------
    ValidationError
        For an empty, spatial or mixed contact list.

    References
    ----------
    Mason 2001, sections 2.5 and 5.6, figures 2.18-2.19.

    Examples
    --------
    Three fingers on a triangle (figure 2.19b) leave a triangle of centres:

    >>> from mechmanip import Contact
    >>> fingers = [Contact([0.0, 0.0], [0.0, 1.0]),
    ...            Contact.from_direction([1.5, 0.866], [-0.866, -0.5]),
    ...            Contact.from_direction([-0.5, 0.866], [0.866, -0.5])]
    >>> r = reuleaux(fingers)
    >>> len(r.positive), len(r.negative), r.is_empty
    (0, 3, False)
    """
    tol = _atol(atol)
    w = _normal_rows(contacts)
    d = _to_point_rows(w)
    cone = _dual_cone(_cone(d, tol))
    return _region(RegionKind.REULEAUX, cone, _as_box(box, _contact_points(contacts)), tol)


def moment_labeling(
    wrenches: Sequence[Contact] | ArrayLike,
    *,
    box: ArrayLike | None = None,
    atol: float = CONE_ATOL,
) -> ConeRegion:
    """Moment labeling: the labeled regions that represent the cone of possible resultants.

    Each wrench labels the plane by the sign of its moment (``+`` left of its
    line of action, ``-`` right); the consistently labelled points remain
    (section 5.7, figure 5.13). The region is the projection of the cone
    supplementary to ``W = pos({w_i})``; a wrench is a possible resultant
    exactly when :meth:`ConeRegion.contains_wrench` holds (figure 5.14). Empty
    regions (no ``+``, no ``-``, no ideal point) mean ``W`` is all of wrench
    space: force closure (figure 6.10).

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts (their friction-cone edges, or normals when
        frictionless) or wrench rows ``(fx, fy, n)``.
    box : array_like of shape (4,), optional
        Viewing box; default around the contacts.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``MOMENT_LABELING``.

    References
    ----------
    Mason 2001, section 5.7, figures 5.11-5.14; section 6.4, figures 6.7-6.8, 6.10.

    Examples
    --------
    A block on a table (figure 6.8): support corners at ``x = -1, 1``, ``mu = 0.5``.
    Gravity through the centre of mass is balanced; a sideways push beyond
    friction is not.

    >>> from mechmanip import Contact
    >>> block = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.5), Contact([1.0, 0.0], [0.0, 1.0], mu=0.5)]
    >>> m = moment_labeling(block)
    >>> m.contains_wrench([0.0, 1.0, 0.0]), m.contains_wrench([-0.6, 1.0, 0.0])
    (True, False)
    """
    tol = _atol(atol)
    w = _wrench_rows(wrenches, "wrenches")
    cone = _dual_cone(_cone(_to_point_rows(w), tol))
    return _region(RegionKind.MOMENT_LABELING, cone, _as_box(box, _contact_points(wrenches)), tol)


def force_dual_hull(
    wrenches: Sequence[Contact] | ArrayLike,
    *,
    box: ArrayLike | None = None,
    atol: float = CONE_ATOL,
) -> ConeRegion:
    """The force-dual method: the hull of the duals of the wrenches (section 5.8).

    Each wrench ``(fx, fy, n)`` maps to its dual ``(-fy, fx, n)`` (eq. 5.42);
    the hull of the duals is the projection of the wrench cone ``W`` itself,
    each point the dual of a possible resultant (figure 5.17). It covers the
    oriented plane exactly when ``W`` is all of wrench space: force closure
    (first-order form closure for frictionless contacts).

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts (friction-cone edges or normals) or wrench rows.
    box : array_like of shape (4,), optional
        Viewing box; default around the finite duals within 20 of the origin.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``FORCE_DUAL``.

    References
    ----------
    Mason 2001, section 5.8, figure 5.17; section 6.4, figure 6.7.

    Examples
    --------
    The square with four frictionless fingers (figure 5.8) is in form closure:

    >>> from mechmanip import Contact
    >>> fingers = [Contact([-1, -1], [0, 1]), Contact([-1, -1], [1, 0]),
    ...            Contact([1, 1], [0, -1]), Contact([1, 1], [-1, 0])]
    >>> force_dual_hull(fingers).covers_plane
    True
    """
    tol = _atol(atol)
    d = _to_point_rows(_wrench_rows(wrenches, "wrenches"))
    finite = d[np.abs(d[:, 2]) > tol * np.linalg.norm(d, axis=1)] if d.shape[0] else d
    xy = finite[:, :2] / finite[:, 2:3] if finite.shape[0] else None
    return _region(RegionKind.FORCE_DUAL, _cone(d, tol), _as_box(box, xy, far=True), tol)


def friction_cone_segment(
    contact: Contact, *, box: ArrayLike | None = None, atol: float = CONE_ATOL
) -> ConeRegion:
    """The force dual of one planar friction cone: a segment of the oriented plane (figure 6.7).

    The cone ``pos(n - mu t, n + mu t)`` of a Coulomb contact maps to the
    oriented segment between the duals of its two edges (a point when
    ``mu = 0``). Its moment labeling (:func:`moment_labeling` of the contact)
    is the outside of the cone drawn the usual way.

    Parameters
    ----------
    contact : Contact
        A planar contact.
    box : array_like of shape (4,), optional
    atol : float

    Returns
    -------
    ConeRegion
        Of kind ``FORCE_DUAL``.

    References
    ----------
    Mason 2001, section 6.4, figure 6.7.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> seg = friction_cone_segment(Contact([1.0, -1.0], [0.0, 1.0], mu=0.5), box=(-3, 3, -3, 3))
    >>> np.round(seg.positive, 6)  # both edges have positive moment: a + segment
    array([[-2.      , -1.      ],
           [-0.666667,  0.333333]])
    """
    if not isinstance(contact, Contact) or not contact.is_planar:
        raise ValidationError(f"Expected a planar Contact, got {contact!r}")
    return force_dual_hull([contact], box=box, atol=atol)


def supplementary_region(region: ConeRegion, *, box: ArrayLike | None = None) -> ConeRegion:
    """Convert between moment labeling and force dual: the projection of the supplementary cone.

    The force-dual region ``D`` of a wrench cone and its moment labeling
    ``M`` are supplementary cones, ``M = {h : h . d >= 0 for d in D}``, so
    the conversion exchanges generators and facets: each vertex of one figure
    is dual to an edge of the other (section 5.8, comparing figures 5.13 and
    5.17). A Reuleaux region (the twist cone of frictionless contacts) maps to
    the force dual of the contact normals, a hull to the region of lines that
    keep it on their positive side.

    Parameters
    ----------
    region : ConeRegion
    box : array_like of shape (4,), optional
        Viewing box of the result; default the same box.

    Returns
    -------
    ConeRegion
        ``FORCE_DUAL`` for a moment labeling or Reuleaux region,
        ``MOMENT_LABELING`` for a force-dual region, ``HULL`` for a hull.

    References
    ----------
    Mason 2001, sections 5.8-5.9.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
    >>> d = supplementary_region(reuleaux(fingers))
    >>> d.kind.name, d.negative  # the segment of figure 5.17, left
    ('FORCE_DUAL', array([[-2.,  0.],
           [ 2.,  0.]]))
    """
    if not isinstance(region, ConeRegion):
        raise ValidationError(f"Expected a ConeRegion, got {type(region).__name__}")
    kind = {
        RegionKind.REULEAUX: RegionKind.FORCE_DUAL,
        RegionKind.MOMENT_LABELING: RegionKind.FORCE_DUAL,
        RegionKind.FORCE_DUAL: RegionKind.MOMENT_LABELING,
        RegionKind.HULL: RegionKind.HULL,
    }[region.kind]
    cone = _dual_cone(_Cone(region.generators, region.facets))
    b = region.box if box is None else _as_box(box)
    return _region(kind, cone, b, region.atol)


# ---------------------------------------------------------------------------
# The zigzag locus (figure 5.18)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class ZigzagLocus(ArrayValue):
    """The force duals of all contact normals of a convex polygon (figure 5.18).

    A finger on edge ``i`` pushes along the edge's inward normal ``n_i`` from
    a point ``p``; its dual ``(-n_y, n_x, p x n)`` moves along the line
    through the origin parallel to the edge (perpendicular to the normal) as
    ``p`` runs along it, through infinity and changing sign where the normal
    line passes the origin. A finger on a vertex ``v`` pushes along
    any normal between those of the two edges; its duals run along the line
    ``v*`` dual to the vertex. The locus is the closed chain of these oriented
    segments, alternating edge and vertex pieces: the zigzag.

    Attributes
    ----------
    vertices : numpy.ndarray of shape (n, 2)
        The polygon, counter-clockwise.
    segments : numpy.ndarray of shape (2n, 2, 3)
        Endpoints (unit triples) of the oriented segments, in order: edge 0
        (from vertex 0 to vertex 1), vertex 1, edge 1, vertex 2, ..., vertex 0.
        Each segment is the short arc between its endpoints (never antipodal).
    kinds : tuple of str
        ``'edge'`` or ``'vertex'`` for each segment.

    Examples
    --------
    >>> z = zigzag_locus([[-1, -1], [1, -1], [1, 1], [-1, 1]])
    >>> z.segments.shape, z.kinds[:2]
    ((8, 2, 3), ('edge', 'vertex'))
    >>> z.contains_normal([0.0, -1.0], [0.0, 1.0])  # a finger pushing up on the bottom edge
    True
    """

    vertices: FloatArray
    segments: FloatArray
    kinds: tuple[str, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "vertices", frozen_copy(self.vertices))
        object.__setattr__(self, "segments", frozen_copy(self.segments))

    def sample(self, per_segment: int = 32) -> FloatArray:
        """Unit triples along the locus, ``per_segment`` per segment, shape (2n * per_segment, 3).

        Examples
        --------
        >>> zigzag_locus([[0, 0], [1, 0], [0, 1]]).sample(4).shape
        (24, 3)
        """
        k = int(per_segment)
        if k < 2:
            raise ValidationError(f"Expected per_segment >= 2, got {per_segment!r}")
        s = np.linspace(0.0, 1.0, k)[:, None]
        out = []
        for a, b in self.segments:
            h = (1.0 - s) * a + s * b
            out.append(h / np.linalg.norm(h, axis=1)[:, None])
        return np.vstack(out)

    def contains_normal(self, point: ArrayLike, normal: ArrayLike, *, atol: float = 1e-9) -> bool:
        """Whether the force dual of the unit force ``normal`` at ``point`` is on the locus.

        Examples
        --------
        >>> z = zigzag_locus([[0, 0], [1, 0], [0, 1]])
        >>> z.contains_normal([0.5, 0.0], [0.0, 1.0]), z.contains_normal([0.5, 0.0], [0.0, -1.0])
        (True, False)
        """
        h = _normal_dual(as_vector(point, 2, name="point"), as_vector(normal, 2, name="normal"))
        for a, b in self.segments:
            plane = np.cross(a, b)
            pn = float(np.linalg.norm(plane))
            if pn > atol and abs(float(plane @ h)) > atol * pn:
                continue
            if pn <= atol:  # degenerate segment: a single point
                if float(np.max(np.abs(h - a))) <= math.sqrt(atol):
                    return True
                continue
            # on the great circle: inside the short arc from a to b
            if (
                float(np.cross(a, h) @ plane) >= -atol
                and float(np.cross(h, b) @ plane) >= -atol
                and float(h @ (a + b)) > 0.0
            ):
                return True
        return False


def _normal_dual(p: FloatArray, n: FloatArray) -> FloatArray:
    """Unit force dual of the force ``n`` acting at ``p`` (eq. 5.42)."""
    if not np.any(n):
        raise ValidationError("Expected a non-zero normal, got (0, 0)")
    w = np.array([[n[0], n[1], planar_cross(p, n)]])
    h = _to_point_rows(w)[0]
    return np.asarray(h / np.linalg.norm(h))


def zigzag_locus(vertices: ArrayLike) -> ZigzagLocus:
    """Return the zigzag locus of a convex polygon's contact normals (figure 5.18).

    Parameters
    ----------
    vertices : array_like of shape (n, 2)
        A convex polygon, either orientation (it is reordered
        counter-clockwise), ``n >= 3``, without repeated vertices.

    Returns
    -------
    ZigzagLocus

    Raises
    ------
    ValidationError
        If the polygon has fewer than 3 vertices, zero area, or is not convex.

    References
    ----------
    Mason 2001, section 5.8, figure 5.18, exercise 5.7.

    Examples
    --------
    >>> z = zigzag_locus([[0, 0], [2, 0], [0, 2]])
    >>> z.segments[0]  # edge 0 (bottom, inward normal +y): duals (-1, 0, x) for x in [0, 2]
    array([[-1.        ,  0.        ,  0.        ],
           [-0.4472136 ,  0.        ,  0.89442719]])
    """
    v = as_finite_array(vertices, name="vertices", shape=(None, 2))
    n = v.shape[0]
    if n < 3:
        raise ValidationError(f"Expected a polygon with at least 3 vertices, got {n}")
    area = 0.5 * float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
    if abs(area) <= 1e-12:
        raise ValidationError("Expected a polygon with non-zero area, got a degenerate one")
    if area < 0:
        v = v[::-1].copy()
    e = np.roll(v, -1, axis=0) - v
    lengths = np.linalg.norm(e, axis=1)
    if np.any(lengths <= GEOMETRY_ATOL):
        raise ValidationError("Expected a polygon without repeated vertices")
    turns = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
    if np.any(turns < -GEOMETRY_ATOL * lengths * np.roll(lengths, -1)):
        raise ValidationError("Expected a convex polygon, got one with a reflex vertex")
    normals = np.column_stack([-e[:, 1], e[:, 0]]) / lengths[:, None]  # inward (left) normals
    dual = _normal_dual
    segments = []
    kinds: list[str] = []
    for i in range(n):
        j = (i + 1) % n
        segments.append([dual(v[i], normals[i]), dual(v[j], normals[i])])
        kinds.append("edge")
        segments.append([dual(v[j], normals[i]), dual(v[j], normals[j])])
        kinds.append("vertex")
    return ZigzagLocus(v, _clean(np.array(segments)), tuple(kinds))


# ---------------------------------------------------------------------------
# Irreducible arrangements yielding closure (figure 5.19)
# ---------------------------------------------------------------------------


def closure_arrangements() -> dict[str, FloatArray]:
    """Examples of irreducible arrangements of oriented points whose hull is the whole plane.

    A set of points covers the oriented plane when their triples positively
    span R^3; it is irreducible when no point can be dropped. Such sets have
    4, 5 or 6 points (Steinitz); figure 5.19 draws their arrangements. The
    examples returned are one of each size and kind:

    * ``'four: point inside triangle'``: three ``+`` points and a ``-`` point
      inside their triangle (its antipode is inside, so the hull wraps around);
    * ``'four: crossing segments'``: two ``+`` and two ``-`` points whose
      segments cross (Nguyen's facing cones, exercise 5.8);
    * ``'five'``: three ideal points spanning the line at infinity and an
      antipodal pair;
    * ``'six'``: three antipodal pairs in general position.

    Returns
    -------
    dict of str to numpy.ndarray of shape (k, 3)
        Homogeneous triples (finite points with ``w = +-1``).

    References
    ----------
    Mason 2001, section 5.8, figure 5.19; exercises 5.8-5.9.

    Examples
    --------
    >>> sets = closure_arrangements()
    >>> all(covers_oriented_plane(p).holds for p in sets.values())
    True
    >>> sorted(len(p) for p in sets.values())
    [4, 4, 5, 6]
    """
    return {
        "four: point inside triangle": np.array(
            [[1.0, 0.0, 1.0], [-0.5, 0.9, 1.0], [-0.5, -0.9, 1.0], [-0.1, -0.05, -1.0]]
        ),
        "four: crossing segments": np.array(
            [[1.0, 0.2, 1.0], [-1.0, 0.1, 1.0], [-0.1, 1.0, -1.0], [0.2, -1.0, -1.0]]
        ),
        "five": np.array(
            [
                [1.0, 0.0, 0.0],
                [-0.5, 0.8, 0.0],
                [-0.4, -0.9, 0.0],
                [0.3, 0.2, 1.0],
                [-0.3, -0.2, -1.0],
            ]
        ),
        "six": np.array(
            [
                [1.0, 0.1, 1.0],
                [-1.0, -0.1, -1.0],
                [-0.2, 1.0, 1.0],
                [0.2, -1.0, -1.0],
                [-1.2, -0.9, 1.0],
                [1.2, 0.9, -1.0],
            ]
        ),
    }
