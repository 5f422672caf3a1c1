"""Polyhedral cones of the oriented plane, as drawings and as data (Mason 2001, 5.5-5.9).

Each graphical method draws a polyhedral convex cone of planar twists or
wrenches (a cone in R^3) as its central projection onto the oriented plane.
Here the cone of homogeneous triples ``(x, y, w)`` is computed exactly
(:class:`TripleCone`: irredundant generators and facets) and drawn
(:class:`ConeRegion`: the ``+`` and ``-`` polygons clipped to a viewing box
and the arcs of ideal points). The methods that build the cones (Reuleaux's
method, moment labeling, the force dual, oriented hulls) are gathered in
:mod:`mechmanip.graphical`.

Method
------
The cones are computed in R^3 by cross products, independently of the convex
engine: the facets of ``pos(G)`` are the planes ``g_i x g_j`` that have every
generator on their non-negative side (for cones of rank 3; ranks 2, 1, 0 are
handled in the span), and the generators of the supplementary cone are those
facet normals. Decisions use one absolute tolerance ``atol`` on unit triples
(default :data:`~mechmanip.tolerances.CONE_ATOL`).

A cone thinner than the tolerance is flat: when the unit generators have
``s_min / s_max <= max(10 atol sqrt(k), CONE_FLAT_RTOL)`` (singular values,
``k`` generators; :data:`~mechmanip.tolerances.CONE_FLAT_RTOL` ``= 1e-13``)
the cone is computed in their plane, since its facets could not be told
apart. Closure that rests on such a margin (frictionless normals within
about ``1e-8`` of concurrency at the default ``atol = 1e-9``) is reported as
*no* closure, while :func:`mechmanip.convex.closure.force_closure`, whose rank
tolerance is :data:`~mechmanip.tolerances.RANK_RTOL` ``= 1e-10``, reports
closure down to ratios of about ``1e-10``: the two can disagree only in that
band of ratios (pass a smaller ``atol`` to move it).

Examples
--------
>>> cone = triple_cone(np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]), atol=1e-9)
>>> region = cone_region(RegionKind.HULL, cone, (-1.0, 2.0, -1.0, 1.0), atol=1e-9)
>>> region.positive
array([[0., 0.],
       [1., 0.]])
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.oriented_plane import OrientedLine, OrientedPoint, unit_triple
from mechmanip.planar_twists import twists_from_centers, wrenches_from_duals
from mechmanip.tolerances import (
    CONE_ATOL,
    CONE_FLAT_RTOL,
    CONE_PAIR_ATOL,
    GEOMETRY_ATOL,
    PRINT_SNAP_ATOL,
    ROUNDOFF_ATOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = [
    "BOTH",
    "MINUS",
    "PLUS",
    "ConeRegion",
    "RegionKind",
    "TripleCone",
    "cone_region",
    "supplementary_region",
    "triple_cone",
    "unit_rows",
    "viewing_box",
]

#: A viewing box ``(xmin, xmax, ymin, ymax)``.
Box = tuple[float, float, float, float]

#: The labels of the oriented plane's points: positive, negative, both (on a line).
PLUS, MINUS, BOTH = "+", "-", "+/-"


# ---------------------------------------------------------------------------
# Exact cones in R^3
# ---------------------------------------------------------------------------


def unit_rows(g: FloatArray, atol: float) -> FloatArray:
    """Rows of ``g`` scaled to unit length; rows no longer than ``atol`` (of the longest) dropped.

    Examples
    --------
    >>> unit_rows(np.array([[3.0, 0.0, 4.0], [0.0, 0.0, 0.0]]), 1e-9)
    array([[0.6, 0. , 0.8]])
    """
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
    out = np.where(np.abs(rows) < ROUNDOFF_ATOL, 0.0, rows) + 0.0
    return np.asarray(out, dtype=np.float64)


def _complement(basis: FloatArray) -> FloatArray:
    """Orthonormal rows spanning the orthogonal complement of the orthonormal rows ``basis``."""
    r = basis.shape[0]
    if r == 0:
        return np.eye(3)
    _, _, vt = np.linalg.svd(np.vstack([basis, np.zeros((3 - r, 3))]) if r < 3 else basis)
    comp = vt[r:]
    for i in range(comp.shape[0]):  # canonical sign: first large entry positive
        j = int(np.argmax(np.abs(comp[i]) > GEOMETRY_ATOL))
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
    g = unit_rows(generators, atol)
    if g.shape[0] == 0:
        return _pairs(np.eye(3))
    sv = np.linalg.svd(g, compute_uv=False)
    # a cone thinner than the tolerance is flat: its facets could not be told apart
    flat = max(10.0 * atol * math.sqrt(g.shape[0]), CONE_FLAT_RTOL)
    rank = int(np.count_nonzero(sv > flat * float(sv[0])))
    merge = 10.0 * atol
    if rank == 3:
        i, j = np.triu_indices(g.shape[0], 1)
        cand = np.cross(g[i], g[j])
        norms = np.linalg.norm(cand, axis=1)
        ok = norms > CONE_PAIR_ATOL
        cand = cand[ok] / norms[ok, None]
        cand = np.vstack([cand, -cand])
        valid = cand[(cand @ g.T).min(axis=1) >= -atol] if cand.size else cand
        return _dedupe(valid, merge)
    if rank == 2:
        _, _, vt = np.linalg.svd(g)
        u = vt[2] / np.linalg.norm(vt[2])
        g2 = g - np.outer(g @ u, u)
        g2 = unit_rows(g2, atol)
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


@dataclass(frozen=True, slots=True, eq=False)
class TripleCone(ArrayValue):
    """A polyhedral cone of homogeneous triples: ``pos(generators) = {h : facets h >= 0}``.

    Built by :func:`triple_cone`; the arrays are read-only.

    Attributes
    ----------
    generators : numpy.ndarray of shape (k, 3)
        Irredundant: the extreme rays, then ``+-`` pairs spanning the
        lineality space. Empty for the cone ``{0}``.
    facets : numpy.ndarray of shape (p, 3)
        Irredundant inward normals: the facets, then ``+-`` pairs closing the
        span. Empty for all of R^3.

    Examples
    --------
    >>> cone = triple_cone(np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]), atol=1e-9)
    >>> cone.generators.shape, cone.dual().generators.shape == cone.facets.shape
    ((2, 3), True)
    """

    generators: FloatArray
    facets: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "generators", frozen_copy(self.generators))
        object.__setattr__(self, "facets", frozen_copy(self.facets))

    def dual(self) -> TripleCone:
        """The supplementary (dual) cone ``{y : y . x >= 0 for x in C}``: the descriptions swapped.

        Examples
        --------
        >>> triple_cone(np.zeros((0, 3)), atol=1e-9).dual().facets.shape  # dual of {0}: R^3
        (0, 3)
        """
        if self.generators.shape[0] == 0:  # dual of {0} is R^3
            return TripleCone(_pairs(np.eye(3)), np.zeros((0, 3)))
        if self.facets.shape[0] == 0:  # dual of R^3 is {0}
            return TripleCone(np.zeros((0, 3)), _pairs(np.eye(3)))
        return TripleCone(self.facets, self.generators)


def triple_cone(generators: FloatArray, atol: float) -> TripleCone:
    """Return both descriptions of ``pos(G)`` for rows ``G`` of triples: generators and facets.

    The generators are the facets of the dual cone ``pos(facets)``; they are
    empty exactly when the facets positively span R^3 (``pos(G) = {0}``).
    Both are re-checked against the given generators.

    Parameters
    ----------
    generators : numpy.ndarray of shape (k, 3)
        Any rows; rows shorter than ``atol`` (relative to the longest) are dropped.
    atol : float
        Tolerance on unit triples.

    Returns
    -------
    TripleCone

    Raises
    ------
    CertificateError
        If a generator violates a computed facet (the cone is degenerate at
        the scale of ``atol``).

    Examples
    --------
    >>> cone = triple_cone(np.eye(3), atol=1e-9)  # the positive octant
    >>> cone.facets[np.lexsort(cone.facets.T)]
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    facets = _facets(generators, atol)
    if facets.shape[0] == 0:  # all of R^3
        return TripleCone(_pairs(np.eye(3)), facets.reshape(0, 3))
    gens = _facets(facets, atol)
    # re-check: the given generators and the computed ones satisfy every facet
    g = unit_rows(generators, atol)
    for rows in (g, gens):
        if rows.shape[0] and float((rows @ facets.T).min()) < -100.0 * atol:
            raise CertificateError(
                "oriented-plane cone: a generator violates a computed facet (the cone is "
                "degenerate at the scale of atol)"
            )
    return TripleCone(_clean(gens).reshape(-1, 3), _clean(facets).reshape(-1, 3))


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


def viewing_box(
    box: ArrayLike | None, points: FloatArray | None = None, *, far: bool = False
) -> Box:
    """Return a checked viewing box ``(xmin, xmax, ymin, ymax)``, or a default one around points.

    Parameters
    ----------
    box : array_like of shape (4,), optional
        The box; ``xmin < xmax`` and ``ymin < ymax``. When None, a square
        around ``points`` (twice their extent plus a margin), or
        ``(-3, 3, -3, 3)`` without points.
    points : numpy.ndarray of shape (k, 2), optional
    far : bool
        Leave out points farther than 20 from the origin (the duals of lines
        passing close to the origin), which would shrink the drawing to a dot.

    Raises
    ------
    ValidationError
        If the box is empty or inverted.

    Examples
    --------
    >>> viewing_box(None, np.array([[0.0, 0.0], [1.0, 1.0]]))
    (-1.5, 2.5, -1.5, 2.5)
    >>> viewing_box((0, 1, 0, 2))
    (0.0, 1.0, 0.0, 2.0)
    """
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
            if abs(det) <= GEOMETRY_ATOL:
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
    return np.asarray(
        np.where(np.abs(snapped) < PRINT_SNAP_ATOL, 0.0, snapped) + 0.0, dtype=np.float64
    )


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
        a0 = uniq[0] + (2 * math.pi if uniq[0] <= -math.pi + GEOMETRY_ATOL else 0.0)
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
        if start <= -math.pi + GEOMETRY_ATOL:  # keep starts in (-pi, pi]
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

    >>> from mechmanip.graphical import oriented_hull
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
        >>> from mechmanip.graphical import oriented_hull
        >>> oriented_hull([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]]).covers_plane
        True
        """
        return int(self.facets.shape[0]) == 0

    @property
    def is_empty(self) -> bool:
        """Whether the region has no point at all (the cone is ``{0}``).

        Examples
        --------
        >>> from mechmanip.graphical import oriented_hull
        >>> oriented_hull(np.zeros((0, 3))).is_empty
        True
        """
        return int(self.generators.shape[0]) == 0

    @property
    def lineality(self) -> int:
        """Dimension of the largest linear subspace in the cone (0 for a pointed cone).

        Examples
        --------
        >>> from mechmanip.graphical import oriented_hull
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
            if float(np.max(np.abs(g[i] + g[j]))) <= CONE_ATOL
        )
        return pairs

    @property
    def dimension(self) -> int:
        """Dimension of the cone's span (2 for a segment or line of the oriented plane).

        Examples
        --------
        >>> from mechmanip.graphical import oriented_hull
        >>> oriented_hull([[0, 0, 1], [1, 0, 1]]).dimension
        2
        """
        if self.is_empty:
            return 0
        return int(np.linalg.matrix_rank(self.generators, tol=CONE_ATOL))

    def contains(self, point: OrientedPoint | ArrayLike) -> bool:
        """Whether the oriented point (or homogeneous triple) is in the region.

        Exact: ``facets @ h >= -atol`` for the unit triple ``h``.

        Examples
        --------
        >>> from mechmanip.graphical import oriented_hull
        >>> r = oriented_hull([[0, 0, 1], [1, 0, 1]])
        >>> r.contains(OrientedPoint.finite(0.25, 0.0)), r.contains([1, 0, 0])
        (True, False)
        """
        h = unit_triple(point)
        if self.facets.shape[0] == 0:
            return True
        return bool(float((self.facets @ h).min()) >= -self.atol)

    def label(self, xy: ArrayLike) -> str:
        """The label of the Euclidean point ``(x, y)``: ``'+'``, ``'-'``, ``'+/-'`` or ``''``.

        Examples
        --------
        >>> from mechmanip.graphical import oriented_hull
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
        >>> from mechmanip.graphical import reuleaux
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
        >>> from mechmanip.graphical import moment_labeling, oriented_line_through
        >>> from mechmanip import Contact
        >>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
        >>> m = moment_labeling(fingers)
        >>> m.contains_wrench([0.0, 1.0, -0.5]), m.contains_wrench([0.0, 1.0, 0.7])
        (True, False)

        By the line of action: upward through ``(-1, 0)``, left of the strip, is possible.

        >>> m.contains_wrench(oriented_line_through([-1.0, 0.0, 1.0], [-1.0, 1.0, 1.0]))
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
        >>> from mechmanip.graphical import reuleaux
        >>> from mechmanip import Contact
        >>> reuleaux([Contact([0.0, 0.0], [0.0, 1.0])]).twist_generators()[0]
        array([0., 1., 0.])
        """
        cone = TripleCone(self.generators, self.facets)
        if self.kind in (RegionKind.FORCE_DUAL, RegionKind.HULL):
            cone = cone.dual()
        return twists_from_centers(cone.generators.reshape(-1, 3))

    def wrench_generators(self) -> FloatArray:
        """Generators ``(fx, fy, n)`` of the wrench cone (see :meth:`contains_wrench`).

        Examples
        --------
        >>> from mechmanip.graphical import force_dual_hull
        >>> force_dual_hull([[0.0, 1.0, -1.0]]).wrench_generators()
        array([[ 0.        ,  0.70710678, -0.70710678]])
        """
        cone = TripleCone(self.generators, self.facets)
        if self.kind in (RegionKind.REULEAUX, RegionKind.MOMENT_LABELING):
            cone = cone.dual()
        return wrenches_from_duals(cone.generators.reshape(-1, 3))


def _in_dual(generators: FloatArray, h: FloatArray, atol: float) -> bool:
    """Whether ``h`` has non-negative product with every generator (the supplementary cone)."""
    n = float(np.linalg.norm(h))
    if n == 0.0 or generators.shape[0] == 0:
        return True
    return bool(float((generators @ (h / n)).min()) >= -atol)


def cone_region(kind: RegionKind, cone: TripleCone, box: Box, atol: float) -> ConeRegion:
    """Draw a cone of triples as a :class:`ConeRegion`: its polygons in ``box`` and ideal arcs.

    Parameters
    ----------
    kind : RegionKind
        What the region's points stand for.
    cone : TripleCone
    box : tuple of float
        ``(xmin, xmax, ymin, ymax)`` (see :func:`viewing_box`).
    atol : float
        Tolerance on unit triples.

    Returns
    -------
    ConeRegion

    Examples
    --------
    >>> cone = triple_cone(np.array([[0.0, 0.0, -1.0]]), atol=1e-9)  # the - origin
    >>> cone_region(RegionKind.HULL, cone, (-1.0, 1.0, -1.0, 1.0), 1e-9).negative
    array([[0., 0.]])
    """
    facets = cone.facets
    if cone.generators.shape[0] == 0:
        empty = np.zeros((0, 2))
        return ConeRegion(kind, cone.generators, facets, box, empty, empty, empty, atol)
    positive = _clip_polygon(facets, box, atol)
    negative = _clip_polygon(-facets, box, atol)
    ideal = _ideal_arcs(facets, atol) if facets.shape[0] else np.array([[-math.pi, math.pi]])
    return ConeRegion(kind, cone.generators, facets, box, positive, negative, ideal, atol)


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
    >>> from mechmanip.graphical import reuleaux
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
    cone = TripleCone(region.generators, region.facets).dual()
    b = region.box if box is None else viewing_box(box)
    return cone_region(kind, cone, b, region.atol)
