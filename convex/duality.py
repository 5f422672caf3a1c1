"""Edges and faces of polyhedral convex cones, supplementary cones and twist cones.

Mason (2001), section 5.2, represents a polyhedral convex cone two ways: by its
edges, ``V = pos({e_i})`` (eq. 5.25), and by its faces, ``V = ∩ half(n_j)``
with ``half(n) = {v : n . v >= 0}`` (eq. 5.29-5.30). Treating one set as the
other gives the supplementary cone (def. 5.3, eq. 5.31-5.32):

    ``supp(pos({e_i})) = pos({n_j}) = ∩ half(e_i)``.

Section 5.4 applies this in twist space: the first-order feasible twists of a
body with unilateral frictionless contacts are the twists that do non-negative
power with every contact normal wrench (eq. 5.39), the supplementary cone of
the contact wrench cone (with the twist-wrench pairing given by power).

Conventions
-----------
Every cone ``C`` splits as ``C = L ⊕ C'``: ``L = C ∩ -C`` is the *lineality
space* (the largest linear subspace in ``C``; ``C`` is *pointed* when ``L =
{0}``) and ``C' = C ∩ L^⊥`` is a pointed cone of dimension ``m = r - l``
inside ``W = lin(C) ∩ L^⊥``, where ``r = dim lin(C)`` and ``l = dim L``. The
results below describe degenerate cones exactly as follows.

Faces (:class:`ConeFaces`), ``C = {x : N x >= 0}`` with the rows of ``N``:

* first the ``facet_count`` unit normals of the facets of ``C'`` inside ``W``
  (each orthogonal to ``L`` and to the orthogonal complement of ``lin(C)``);
  ``m = 0`` gives none and ``m = 1`` gives one, the direction of the ray
  ``C'`` itself (e.g. the inward normal of a half-space);
* then, for each vector ``u_j`` of an orthonormal basis of ``lin(C)^⊥``, the
  pair ``u_j, -u_j`` (in that order), which together say ``u_j . x = 0``.

So ``R^d`` has no faces, ``{0}`` (no generators, or only zero ones) has the
``2 d`` normals ``±e_j`` and a ray in ``R^d`` has ``1 + 2 (d - 1)``.

Edges (:class:`ConeEdges`), ``C = pos(E)`` with the rows of ``E``:

* first the ``edge_count`` unit extreme rays of ``C'`` (for a pointed cone,
  the edges of ``C`` without redundant or repeated generators);
* then, for each vector ``b_j`` of an orthonormal basis of ``L``, the pair
  ``b_j, -b_j``.

So ``{0}`` has no edges, ``R^d`` has the ``2 d`` edges ``±e_j`` and a
half-space has ``1 + 2 (d - 1)``. The two descriptions are exchanged by
duality: the faces of ``pos(G)`` are the edges of ``supp(pos(G))``.

Orthonormal bases of subspaces (lineality spaces, spans, complements) are made
canonical: Gram-Schmidt of the projections of ``e_1, ..., e_d`` taken in order
of decreasing residual and returned in coordinate order, each with a positive
pivot entry; a subspace spanned by coordinate axes gets those axes.

Method and tolerance
--------------------
Generators are scaled to unit length; all decisions then use one absolute
tolerance ``atol`` (default :data:`~mechmanip.convex.cones.CERTIFICATE_ATOL`):
rows shorter than ``atol`` times the longest are dropped, rays closer than
``atol`` are merged, singular values ``<= atol`` count as zero, and a
generator is on a facet when ``n . g <= atol``.

1. *Lineality* (Gordan's alternative). A linear programme (HiGHS dual
   simplex) maximises ``s`` subject to ``G c >= s``, ``|c|_inf <= 1``. If
   ``s > atol`` the cone is pointed and ``c`` is strictly inside its dual.
   Otherwise its dual solution is a convex combination ``lambda`` of the
   generators that (nearly) vanishes; each ``g_j`` with ``|G^T lambda| <=
   atol lambda_j`` has ``-g_j`` within ``atol`` of the cone and joins ``L``
   (if none does, the cone is degenerate at the scale of ``atol`` and the
   generators with at least half the largest weight join). The others are
   projected on ``L^⊥`` and the step repeats.
2. *Pointed part*, in ``W``: ``m = 1`` is a ray; ``m = 2`` is solved exactly
   by sorting angles about ``c``; ``m >= 3`` scales each generator onto the
   hyperplane ``c . x = 1`` and takes the convex hull (Qhull) of those points
   and the origin. The hull facets through the origin are the cone's facets;
   each normal is recomputed as the null vector of the generators it
   supports.
3. *Re-check* in NumPy: unit normals orthogonal to ``L``, every generator on
   the non-negative side of every normal within ``(d + 1) atol``, every facet
   touching ``m - 1`` generators and at least ``m`` facets. A failed check
   raises :class:`~mechmanip.errors.CertificateError`; this happens only for
   cones degenerate at the scale of ``atol``.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.duality import cone_faces, supplementary_cone
>>> quadrant = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
>>> cone_faces(quadrant).normals
array([[1., 0.],
       [0., 1.]])
>>> half_plane = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]]
>>> supplementary_cone(half_plane).edges
array([[0., 1.]])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts
from mechmanip.convex.cones import CERTIFICATE_ATOL
from mechmanip.errors import CertificateError, ShapeError, SolverError, ValidationError
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, frozen_copy

__all__ = [
    "HIGHS_TOLERANCE",
    "ConeEdges",
    "ConeFaces",
    "TwistCone",
    "cone_edges",
    "cone_faces",
    "supplementary_cone",
    "twist_cone",
]


#: Primal and dual feasibility tolerance handed to HiGHS (its smallest accepted
#: value; its default, 1e-7, is coarser than the decisions made here).
HIGHS_TOLERANCE: float = 1e-10


# ----------------------------------------------------------------------------
# Result types
# ----------------------------------------------------------------------------


def _freeze_rows(obj: object, names: Sequence[str]) -> None:
    for name in names:
        value = np.asarray(getattr(obj, name), dtype=np.float64)
        if value.ndim != 2:
            raise ShapeError(f"Expected {name} as a 2-d array of rows, got shape {value.shape}")
        object.__setattr__(obj, name, frozen_copy(value))


@dataclass(frozen=True, slots=True, eq=False)
class ConeFaces(ArrayValue):
    """The face normals of a cone ``pos(G) = {x : N x >= 0}`` (Mason 2001, eq. 5.29-5.30).

    Attributes
    ----------
    normals : numpy.ndarray, shape (p, d)
        Unit inward normals ``N``: first the ``facet_count`` facet normals,
        then a pair ``u, -u`` per basis vector ``u`` of ``lin(G)^⊥`` (see the
        module conventions). Empty (``(0, d)``) when ``pos(G) = R^d``.
    facet_count : int
        Number of proper facet normals at the start of ``normals``.
    lineality : numpy.ndarray, shape (l, d)
        Canonical orthonormal basis of the lineality space ``pos(G) ∩ -pos(G)``.
    span : numpy.ndarray, shape (r, d)
        Canonical orthonormal basis of the linear span ``lin(G)``.

    Examples
    --------
    A wedge in the plane ``z = 0`` of ``R^3``:

    >>> f = cone_faces([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    >>> f.normals
    array([[ 1.,  0.,  0.],
           [ 0.,  1.,  0.],
           [ 0.,  0.,  1.],
           [ 0.,  0., -1.]])
    >>> f.facet_count, f.dimension, f.pointed, f.full_space
    (2, 2, True, False)
    """

    normals: FloatArray
    facet_count: int
    lineality: FloatArray
    span: FloatArray

    def __post_init__(self) -> None:
        _freeze_rows(self, ("normals", "lineality", "span"))

    @property
    def ambient(self) -> int:
        """Dimension ``d`` of the space the cone lives in."""
        return int(self.normals.shape[1])

    @property
    def dimension(self) -> int:
        """Dimension ``r`` of the cone (of its linear span)."""
        return int(self.span.shape[0])

    @property
    def pointed(self) -> bool:
        """Whether the cone contains no line (``{0}`` and rays are pointed)."""
        return int(self.lineality.shape[0]) == 0

    @property
    def full_space(self) -> bool:
        """Whether the cone is all of ``R^d`` (it then has no faces, theorem 5.5)."""
        return int(self.lineality.shape[0]) == self.ambient

    @property
    def facets(self) -> FloatArray:
        """The proper facet normals, ``normals[:facet_count]``."""
        return self.normals[: self.facet_count]


@dataclass(frozen=True, slots=True, eq=False)
class ConeEdges(ArrayValue):
    """Irredundant generators of a cone ``C = pos(E)`` (Mason 2001, eq. 5.25, def. 5.3).

    Attributes
    ----------
    edges : numpy.ndarray, shape (p, d)
        Unit generators ``E``: first the ``edge_count`` extreme rays of the
        pointed part, then a pair ``b, -b`` per basis vector ``b`` of the
        lineality space (see the module conventions). Empty (``(0, d)``) when
        ``C = {0}``.
    edge_count : int
        Number of extreme rays at the start of ``edges``.
    lineality : numpy.ndarray, shape (l, d)
        Canonical orthonormal basis of ``C ∩ -C``.
    span : numpy.ndarray, shape (r, d)
        Canonical orthonormal basis of the linear span of ``C``.

    Examples
    --------
    >>> e = cone_edges([[1.0, 0.0], [0.0, 1.0]])  # x >= 0, y >= 0
    >>> e.edges
    array([[1., 0.],
           [0., 1.]])
    >>> e.edge_count, e.pointed, e.is_origin
    (2, True, False)
    """

    edges: FloatArray
    edge_count: int
    lineality: FloatArray
    span: FloatArray

    def __post_init__(self) -> None:
        _freeze_rows(self, ("edges", "lineality", "span"))

    @property
    def ambient(self) -> int:
        """Dimension ``d`` of the space the cone lives in."""
        return int(self.edges.shape[1])

    @property
    def dimension(self) -> int:
        """Dimension ``r`` of the cone (of its linear span)."""
        return int(self.span.shape[0])

    @property
    def pointed(self) -> bool:
        """Whether the cone contains no line."""
        return int(self.lineality.shape[0]) == 0

    @property
    def is_origin(self) -> bool:
        """Whether the cone is ``{0}`` (it then has no edges)."""
        return self.dimension == 0

    @property
    def full_space(self) -> bool:
        """Whether the cone is all of ``R^d``."""
        return int(self.lineality.shape[0]) == self.ambient

    @property
    def extreme_rays(self) -> FloatArray:
        """The extreme rays of the pointed part, ``edges[:edge_count]``."""
        return self.edges[: self.edge_count]


@dataclass(frozen=True, slots=True, eq=False)
class TwistCone(ArrayValue):
    """The cone of first-order feasible twists of a body with unilateral contacts (section 5.4).

    ``T = {t : w_i * t >= 0 for every contact normal wrench w_i}`` (eq. 5.39),
    where ``*`` is the power of a wrench on a twist: the dot product for planar
    twists ``(vx, vy, omega)`` and wrenches ``(fx, fy, n)``; ``f . v0 + n0 . omega``
    for spatial twists ``(omega, v0)`` and wrenches ``(f, n0)`` (eq. 5.22).

    Attributes
    ----------
    planar : bool
        Planar (3-d twist space) or spatial (6-d).
    wrenches : numpy.ndarray, shape (n, 3) or (n, 6)
        The normal wrench of each contact, in contact order: a unit force along
        the normal, i.e. the contact screw ``(n, p x n)`` (eq. 3.150, 5.33).
    generators : numpy.ndarray, shape (p, 3) or (p, 6)
        Twists with ``T = pos(generators)``: first ``edge_count`` extreme
        rays, then a pair ``b, -b`` per basis twist of the lineality space (as
        in :class:`ConeEdges`). Empty when the body is immobilized.
    edge_count : int
        Number of extreme rays at the start of ``generators``.
    lineality : numpy.ndarray, shape (l, 3) or (l, 6)
        Canonical orthonormal basis (in twist coordinates) of the twists
        reciprocal to every contact wrench: the motions that neither break
        nor press any contact.
    face_wrenches : numpy.ndarray, shape (q, 3) or (q, 6)
        Wrenches ``u`` with ``T = {t : u * t >= 0}``, the faces of ``T`` without
        redundancy, in the form of :class:`ConeFaces` (``facet_count`` facets,
        then ``±`` pairs closing the complement of ``lin(T)``), with the face
        covectors turned back into wrench coordinates.
    facet_count : int
        Number of proper facets at the start of ``face_wrenches``.

    Examples
    --------
    One frictionless contact pushing up at the origin of the plane: the body may
    lift off, slide and spin:

    >>> from mechmanip import Contact
    >>> cone = twist_cone([Contact.frictionless([0.0, 0.0], [0.0, 1.0])])
    >>> cone.generators
    array([[ 0.,  1.,  0.],
           [ 1.,  0.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.],
           [ 0.,  0., -1.]])
    >>> cone.edge_count, cone.dimension, cone.immobilized
    (1, 3, False)
    """

    planar: bool
    wrenches: FloatArray
    generators: FloatArray
    edge_count: int
    lineality: FloatArray
    face_wrenches: FloatArray
    facet_count: int

    def __post_init__(self) -> None:
        _freeze_rows(self, ("wrenches", "generators", "lineality", "face_wrenches"))

    @property
    def dimension(self) -> int:
        """Dimension of the cone of feasible twists (0 when immobilized)."""
        ambient = 3 if self.planar else 6
        return ambient - (int(self.face_wrenches.shape[0]) - self.facet_count) // 2

    @property
    def immobilized(self) -> bool:
        """Whether only the zero twist is feasible: first-order form closure (def. 7.3)."""
        return int(self.generators.shape[0]) == 0

    @property
    def full(self) -> bool:
        """Whether every twist is feasible (no contact constrains the body)."""
        return int(self.lineality.shape[0]) == (3 if self.planar else 6)


# ----------------------------------------------------------------------------
# Linear algebra helpers
# ----------------------------------------------------------------------------


def _orthonormal_rows(a: FloatArray, d: int, atol: float) -> FloatArray:
    """Orthonormal rows spanning the row space of ``a`` (singular values > atol)."""
    if a.shape[0] == 0:
        return np.zeros((0, d))
    _, sv, vt = np.linalg.svd(a, full_matrices=False)
    rank = int(np.sum(sv > atol))
    return np.asarray(vt[:rank], dtype=np.float64)


def _canonical(q: FloatArray, d: int) -> FloatArray:
    """A canonical orthonormal basis of the row space of the orthonormal rows ``q``."""
    r = int(q.shape[0])
    if r == 0:
        return np.zeros((0, d))
    if r == d:
        return np.eye(d)
    residual = q.T @ q  # column j: projection of e_j onto the subspace
    basis = np.zeros((r, d))
    pivots = np.zeros(r, dtype=np.int64)
    for i in range(r):
        norms = np.linalg.norm(residual, axis=0)
        j = int(np.argmax(norms))
        b = residual[:, j] / norms[j]
        basis[i], pivots[i] = b, j
        residual = residual - np.outer(b, b @ residual)
    return basis[np.argsort(pivots)] + 0.0


def _complement(basis: FloatArray, d: int) -> FloatArray:
    """Canonical orthonormal basis of the orthogonal complement of the orthonormal rows."""
    r = int(basis.shape[0])
    if r == 0:
        return np.eye(d)
    if r == d:
        return np.zeros((0, d))
    _, _, vt = np.linalg.svd(basis, full_matrices=True)
    return _canonical(np.asarray(vt[r:], dtype=np.float64), d)


def _pairs(basis: FloatArray) -> FloatArray:
    """Rows ``b_1, -b_1, b_2, -b_2, ...``."""
    out = np.empty((2 * basis.shape[0], basis.shape[1]))
    out[0::2] = basis
    out[1::2] = -basis + 0.0  # no negative zeros
    return out


def _unit_rows(g: FloatArray, atol: float) -> FloatArray:
    """The rows longer than ``atol`` times the longest, scaled to unit length."""
    norms = np.linalg.norm(g, axis=1)
    if g.shape[0] == 0 or float(norms.max()) == 0.0:
        return np.zeros((0, g.shape[1]))
    keep = norms > atol * float(norms.max())
    return np.asarray(g[keep] / norms[keep, None], dtype=np.float64)


def _unique_rays(u: FloatArray, atol: float) -> FloatArray:
    """Unit rows, each ray once (rows within ``atol`` of an earlier one dropped)."""
    dist = np.linalg.norm(u[:, None, :] - u[None, :, :], axis=2)
    repeated = np.array([bool(np.any(dist[i, :i] <= atol)) for i in range(u.shape[0])])
    return np.asarray(u[~repeated], dtype=np.float64).reshape(-1, u.shape[1])


@dataclass(frozen=True, slots=True)
class _Interior:
    c: FloatArray  # maximiser of min(h c) over |c|_inf <= 1
    margin: float  # min(h c), re-computed
    weights: FloatArray  # dual: convex weights minimising |h^T lambda|_1


def _interior_direction(h: FloatArray) -> _Interior:
    """``max_{|c|_inf <= 1} min(h c)`` by HiGHS dual simplex, with its dual weights.

    By LP duality the optimum equals ``min |h^T lambda|_1`` over convex weights
    ``lambda`` (Gordan's alternative): positive when ``pos(h)`` is pointed, and
    otherwise ``lambda`` is a vanishing combination of the generators.
    """
    from scipy.optimize import linprog

    k, m = h.shape
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    a_ub = np.hstack((-h, np.ones((k, 1))))
    res = linprog(
        cost,
        A_ub=a_ub,
        b_ub=np.zeros(k),
        bounds=[(-1.0, 1.0)] * m + [(None, None)],
        method="highs-ds",
        options={
            "primal_feasibility_tolerance": HIGHS_TOLERANCE,
            "dual_feasibility_tolerance": HIGHS_TOLERANCE,
        },
    )
    if res.status != 0 or res.x is None:
        raise SolverError(f"cone interior direction: HiGHS failed ({res.message})")
    c = np.asarray(res.x[:m], dtype=np.float64)
    weights = np.maximum(-np.asarray(res.ineqlin.marginals, dtype=np.float64), 0.0)
    total = float(weights.sum())
    if total <= 0.0:
        raise SolverError("cone interior direction: HiGHS returned no dual weights")
    return _Interior(c, float(np.min(h @ c)), weights / total)


def _facets_2d(h: FloatArray, c: FloatArray) -> FloatArray:
    """Inward normals of the two facets of a pointed cone in the plane with ``h c > 0``."""
    angle = np.arctan2(c[0] * h[:, 1] - c[1] * h[:, 0], h @ c)
    hi = h[int(np.argmax(angle))]
    lo = h[int(np.argmin(angle))]
    return np.array([[hi[1], -hi[0]], [-lo[1], lo[0]]])


def _facets_qhull(h: FloatArray, c: FloatArray, atol: float) -> FloatArray:
    """Facet normals of a full-dimensional pointed cone in ``R^m`` (``m >= 3``) by Qhull."""
    from scipy.spatial import ConvexHull, QhullError

    m = h.shape[1]
    points = np.vstack((np.zeros((1, m)), h / (h @ c)[:, None]))
    try:
        hull = ConvexHull(points)
    except (QhullError, ValueError) as exc:
        raise SolverError(f"cone faces: Qhull failed ({str(exc).splitlines()[0]})") from None
    eq = np.asarray(hull.equations, dtype=np.float64)
    # every point but the origin lies on c . x = 1: a hull facet either contains
    # the origin (offset 0) or lies on that hyperplane (offset -1/|c|)
    through_origin = np.abs(eq[:, -1]) < 0.5 / float(np.linalg.norm(c))
    out: dict[bytes, FloatArray] = {}
    for n in -eq[through_origin, :-1]:
        support = (h @ n) <= atol
        key = np.packbits(support).tobytes()
        if key in out:
            continue
        normal = n / float(np.linalg.norm(n))
        hs = h[support]
        if hs.shape[0] >= m - 1:
            # the null vector of the supporting generators, if it is no worse
            _, _, vt = np.linalg.svd(hs, full_matrices=True)
            refined = np.asarray(vt[m - 1], dtype=np.float64)
            refined = refined if float(refined @ normal) > 0.0 else -refined
            if float(np.min(h @ refined)) >= min(0.0, float(np.min(h @ normal))):
                normal = refined
        out[key] = normal
    return np.array(list(out.values())).reshape(len(out), m)


# ----------------------------------------------------------------------------
# Faces of pos(G)
# ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _FaceData:
    facets: FloatArray  # (q, d) facet normals of the pointed part, inside W
    lineality: FloatArray  # (l, d) canonical
    span: FloatArray  # (r, d) canonical
    complement: FloatArray  # (d - r, d) canonical


def _as_rows(value: ArrayLike, name: str) -> FloatArray:
    g = as_finite_array(value, name=name, shape=(None, None))
    if g.shape[1] == 0:
        raise ShapeError(f"Expected {name} with at least one column (d >= 1), got shape {g.shape}")
    return g


def _sorted_rows(rows: FloatArray, atol: float) -> FloatArray:
    """Rows in decreasing lexicographic order, entries within ``atol`` counting as equal."""
    if rows.shape[0] <= 1:
        return rows + 0.0
    order = np.lexsort((-np.round(rows / atol)).T[::-1])
    return np.asarray(rows[order], dtype=np.float64) + 0.0


def _pointed_coordinates(
    proj: FloatArray, lin: FloatArray, atol: float
) -> tuple[FloatArray, FloatArray]:
    """Canonical orthonormal basis ``W`` of the span of ``proj`` (rows orthogonal to ``L``)
    and the unit coordinates of the rows in it (rows shorter than ``atol`` dropped)."""
    d = int(proj.shape[1])
    w = _orthonormal_rows(proj, d, atol)
    if lin.shape[0] and w.shape[0]:  # thin directions of W are computed to ~eps / atol
        w = np.linalg.qr((w - (w @ lin.T) @ lin).T)[0].T
    w = np.eye(d) if w.shape[0] == d else _canonical(w, d)
    h = proj @ w.T
    length = np.linalg.norm(h, axis=1)
    keep = length > atol
    return w, np.asarray(h[keep] / length[keep, None], dtype=np.float64)


def _split_lineality(
    u: FloatArray, atol: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Split unit generators into the lineality space ``L`` and a pointed remainder.

    Returns the orthonormal basis of ``L``, the canonical basis of ``W`` (the
    span of the remainder projected on ``L^⊥``), the unit coordinates ``h`` of
    the remainder in ``W`` and a direction ``c`` (in ``W``) with ``h c > 0``.
    Repeatedly: a linear programme either shows the remainder pointed (margin
    ``> atol``) or gives convex weights ``lambda`` with ``h^T lambda`` nearly 0;
    every ``h_j`` with ``|h^T lambda| <= atol lambda_j`` (so ``-h_j`` is within
    ``atol`` of the cone) joins ``L``, and the rest is projected again. If no
    generator is certified so (a cone degenerate at the scale of ``atol``), those
    with at least half the largest weight join.
    """
    d = int(u.shape[1])
    in_l = np.zeros(u.shape[0], dtype=bool)
    while True:
        lin = _orthonormal_rows(u[in_l], d, atol)
        proj = u - (u @ lin.T) @ lin
        in_l |= np.linalg.norm(proj, axis=1) <= atol
        if np.all(in_l):
            return lin, np.zeros((0, d)), np.zeros((0, 0)), np.zeros(0)
        rest = np.flatnonzero(~in_l)
        w, h = _pointed_coordinates(proj[rest], lin, atol)
        if h.shape[0] < rest.size:  # rows that vanish in W lie in L within atol
            length = np.linalg.norm(proj[rest] @ w.T, axis=1)
            in_l[rest[length <= atol]] = True
            continue
        lp = _interior_direction(h)
        if lp.margin > atol:
            return lin, w, h, lp.c
        vanishing = float(np.linalg.norm(h.T @ lp.weights))
        joins = (lp.weights > 0.0) & (vanishing <= atol * lp.weights)
        if not np.any(joins):
            # degenerate at the scale of atol: neither certified pointed nor certified
            # to hold a line; the generators of largest weight join L
            joins = lp.weights >= 0.5 * float(lp.weights.max())
        in_l[rest[joins]] = True


def _faces(g: FloatArray, atol: float) -> _FaceData:
    d = int(g.shape[1])
    units = _unit_rows(g, atol)
    if units.shape[0] == 0:  # pos of nothing is the origin
        return _FaceData(np.zeros((0, d)), np.zeros((0, d)), np.zeros((0, d)), np.eye(d))
    lin, w, h, c = _split_lineality(_unique_rays(units, atol), atol)
    m = int(w.shape[0])
    facets_w = np.zeros((0, m))
    if m == 1:
        facets_w = np.sign(h[:1, :1])
    elif m == 2:
        facets_w = _facets_2d(h, c)
    elif m >= 3:
        facets_w = _facets_qhull(h, c, atol)
    facets = _sorted_rows(facets_w @ w, atol) if m > 0 else np.zeros((0, d))
    span = _canonical(np.vstack((lin, w)), d)
    data = _FaceData(facets, _canonical(lin, d), span, _complement(span, d))
    _check_faces(units, h, facets_w, data, m, atol)
    return data


def _check_faces(
    units: FloatArray, h: FloatArray, facets_w: FloatArray, data: _FaceData, m: int, atol: float
) -> None:
    """Re-check the faces: unit normals orthogonal to ``L``, every generator on the
    non-negative side of every face (within ``(d + 1) atol``), each facet touching
    at least ``m - 1`` generators, and at least ``m`` facets when ``m >= 2``."""
    d = int(units.shape[1])
    tol = (d + 1) * atol
    normals = np.vstack((data.facets, _pairs(data.complement)))
    if normals.shape[0]:
        worst_unit = float(np.max(np.abs(np.linalg.norm(normals, axis=1) - 1.0)))
        worst_side = float(np.min(units @ normals.T))
        worst_lin = float(np.max(np.abs(data.lineality @ normals.T), initial=0.0))
        if worst_unit > tol or worst_side < -tol or worst_lin > tol:
            raise CertificateError(
                "cone faces: face check failed "
                f"(| |n| - 1 | = {worst_unit:.3g}, min g . n = {worst_side:.3g}, "
                f"|L n| = {worst_lin:.3g})"
            )
    count = int(facets_w.shape[0])
    if (m == 1 and count != 1) or (m >= 2 and count < m):
        raise CertificateError(f"cone faces: {count} facets for a {m}-d pointed cone")
    for n in facets_w:
        touching = int(np.sum(h @ n <= atol))
        if touching < m - 1:
            raise CertificateError(
                f"cone faces: a facet touches {touching} generators, expected >= {m - 1}"
            )


def _faces_result(data: _FaceData) -> ConeFaces:
    normals = np.vstack((data.facets, _pairs(data.complement)))
    return ConeFaces(normals, int(data.facets.shape[0]), data.lineality, data.span)


def _edges_result(data: _FaceData, d: int) -> ConeEdges:
    """The cone {x : N x >= 0} = supp(pos(N)) from the faces of pos(N)."""
    edges = np.vstack((data.facets, _pairs(data.complement)))
    span = _complement(data.lineality, d)
    return ConeEdges(edges, int(data.facets.shape[0]), data.complement, span)


def cone_faces(generators: ArrayLike, *, atol: float = CERTIFICATE_ATOL) -> ConeFaces:
    """Inward face normals ``N`` with ``pos(G) = ∩ half(n_j) = {x : N x >= 0}`` (eq. 5.29-5.30).

    Handles repeated and redundant generators, ``k < d``, lower-dimensional
    and non-pointed cones, ``{0}`` and ``R^d``; the exact form of the answer
    for each is given in the module conventions (facets of the pointed part,
    then ``±`` pairs for the complement of the span).

    Parameters
    ----------
    generators : array_like, shape (k, d)
        Rows are the generators; ``k = 0`` (shape ``(0, d)``) is ``pos({}) = {0}``.
        Zero rows are ignored; only directions matter.
    atol : float
        The one tolerance of every decision, on generators scaled to unit
        length (see the module notes): default
        :data:`~mechmanip.convex.cones.CERTIFICATE_ATOL`.

    Returns
    -------
    ConeFaces

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError
        For a malformed generator array or tolerance.
    SolverError
        If HiGHS or Qhull fails; :class:`~mechmanip.errors.CertificateError`
        if the faces fail their NumPy re-check (for cones degenerate at the
        scale of ``atol``).

    References
    ----------
    Mason 2001, section 5.2, eq. 5.25 and 5.29-5.30; theorem 5.5.

    Examples
    --------
    The first octant, with a redundant generator inside:

    >>> import numpy as np
    >>> f = cone_faces([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    >>> np.round(f.normals, 12) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])

    A half-plane has one face and a line of lineality; the plane has none:

    >>> h = cone_faces([[1, 0], [0, 1], [-1, 0]])
    >>> h.normals, h.lineality
    (array([[0., 1.]]), array([[1., 0.]]))
    >>> cone_faces([[1, 0], [0, 1], [-1, -1]]).full_space
    True
    """
    g = _as_rows(generators, "generators")
    atol = as_positive(atol, name="atol")
    return _faces_result(_faces(g, atol))


def cone_edges(normals: ArrayLike, *, atol: float = CERTIFICATE_ATOL) -> ConeEdges:
    """Irredundant edges of the cone ``{x : N x >= 0} = ∩ half(n_j)`` given its face normals.

    By duality ``∩ half(n_j) = supp(pos(N))`` (def. 5.3), whose generators are
    the face normals of ``pos(N)``: this is :func:`cone_faces` of ``N`` read
    the other way round. The cone ``{0}`` has no edges; a non-pointed cone is
    given by the extreme rays of its pointed part followed by ``±`` pairs
    spanning its lineality space (module conventions).

    Parameters
    ----------
    normals : array_like, shape (q, d)
        Rows are inward face normals (redundant and repeated ones allowed);
        ``q = 0`` gives ``R^d``.
    atol : float
        As in :func:`cone_faces`.

    Returns
    -------
    ConeEdges

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError, SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, section 5.2, eq. 5.30-5.32.

    Examples
    --------
    The cone ``x >= 0, y >= 0, z >= x + y``, i.e. ``N x >= 0`` with three rows:

    >>> import numpy as np
    >>> e = cone_edges([[1, 0, 0], [0, 1, 0], [-1, -1, 1]])
    >>> np.round(e.edges, 12) + 0.0
    array([[0.70710678, 0.        , 0.70710678],
           [0.        , 0.70710678, 0.70710678],
           [0.        , 0.        , 1.        ]])
    >>> cone_edges([[1.0, 0.0], [-1.0, 0.0]]).edges  # the line x = 0
    array([[ 0.,  1.],
           [ 0., -1.]])
    """
    n = _as_rows(normals, "normals")
    atol = as_positive(atol, name="atol")
    return _edges_result(_faces(n, atol), int(n.shape[1]))


def supplementary_cone(generators: ArrayLike, *, atol: float = CERTIFICATE_ATOL) -> ConeEdges:
    """Generators of the supplementary cone ``supp(pos(G)) = ∩ half(g_i)`` (def. 5.3).

    ``supp(pos(G))`` is the positive span of the face normals of ``pos(G)``
    (eq. 5.32): the vectors with a non-negative dot product with every
    generator. ``supp(R^d) = {0}`` (no edges, ``is_origin``), ``supp({0}) =
    R^d``, the supplementary cone of a half-space is a ray, and ``supp(supp(V))
    = V`` for every polyhedral cone ``V``.

    Parameters
    ----------
    generators : array_like, shape (k, d)
        Rows generate ``V = pos(G)``; ``k = 0`` is ``V = {0}``.
    atol : float
        As in :func:`cone_faces`.

    Returns
    -------
    ConeEdges
        The edges of ``supp(V)`` in the module conventions.

    Raises
    ------
    ShapeError, NonFiniteError, ValidationError, SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, def. 5.3, eq. 5.31-5.32, figure 5.6.

    Examples
    --------
    A 90-degree wedge about the x axis and its supplementary cone:

    >>> import numpy as np
    >>> s = supplementary_cone([[1.0, 1.0], [1.0, -1.0]])
    >>> np.round(s.edges * np.sqrt(2), 12) + 0.0
    array([[ 1.,  1.],
           [ 1., -1.]])
    >>> supplementary_cone([[1, 0], [0, 1], [-1, -1]]).is_origin
    True
    """
    g = _as_rows(generators, "generators")
    atol = as_positive(atol, name="atol")
    return _edges_result(_faces(g, atol), int(g.shape[1]))


# ----------------------------------------------------------------------------
# Twist cones (section 5.4)
# ----------------------------------------------------------------------------


def _covectors(rows: FloatArray, planar: bool) -> FloatArray:
    """Rows ``a`` with ``a . t`` = power of the wrench rows on a twist ``t`` (and back)."""
    if planar:
        return rows.copy()
    return np.hstack((rows[:, 3:], rows[:, :3]))


def twist_cone(
    contacts: Sequence[Contact],
    *,
    planar: bool | None = None,
    atol: float = CERTIFICATE_ATOL,
) -> TwistCone:
    """The cone of first-order feasible twists for unilateral contacts (section 5.4, eq. 5.39).

    ``T = ∩ half(w_i) = {t : w_i * t >= 0}``, where ``w_i`` is the normal wrench
    (the contact screw) of contact ``i`` and ``*`` the power pairing:
    planar twists ``(vx, vy, omega)`` with planar wrenches ``(fx, fy, n)`` by
    the dot product; spatial twists ``(omega, v0)`` with wrenches ``(f, n0)``
    as ``f . v0 + n0 . omega`` (eq. 5.22). ``T`` is the supplementary cone of
    the wrench cone ``pos({w_i})`` with this pairing. Only the contact normals
    matter: friction does not change which motions are kinematically feasible
    to first order, so frictional contacts count by their normals.

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial; may be empty when ``planar`` is given.
    planar : bool, optional
        Twist space for an empty contact list; if given with contacts it must
        agree with them.
    atol : float
        As in :func:`cone_faces`, applied to the unit-scaled covectors of the
        contact wrenches (in the units of the contact points).

    Returns
    -------
    TwistCone

    Raises
    ------
    ValidationError
        For a mixture of planar and spatial contacts, a non-contact item, an
        empty list without ``planar``, or ``planar`` contradicting the contacts.
    SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, section 5.4, eq. 5.39; section 3.3 (contact screws, def. 3.3).

    Examples
    --------
    The square of figure 5.8 with four frictionless fingers is immobilized:

    >>> from mechmanip import Contact
    >>> fingers = [Contact.frictionless([-1, -1], [0, 1]), Contact.frictionless([-1, -1], [1, 0]),
    ...            Contact.frictionless([1, 1], [0, -1]), Contact.frictionless([1, 1], [-1, 0])]
    >>> twist_cone(fingers).immobilized
    True

    A block resting on two corners may only lift, tip about a corner, or slide:

    >>> import numpy as np
    >>> block = [Contact.frictionless([-1, 0], [0, 1]), Contact.frictionless([1, 0], [0, 1])]
    >>> cone = twist_cone(block)
    >>> np.round(cone.generators * np.sqrt(2), 12) + 0.0
    array([[ 0.        ,  1.        ,  1.        ],
           [ 0.        ,  1.        , -1.        ],
           [ 1.41421356,  0.        ,  0.        ],
           [-1.41421356,  0.        ,  0.        ]])
    """
    items = list(contacts)
    if items:
        items = validate_contacts(items)
        is_planar = items[0].is_planar
        if planar is not None and bool(planar) != is_planar:
            kind = "planar" if is_planar else "spatial"
            raise ValidationError(f"Expected planar={is_planar} for {kind} contacts, got {planar}")
    elif planar is None:
        raise ValidationError(
            "Expected planar=True or planar=False to fix the twist space of an empty contact list"
        )
    else:
        is_planar = bool(planar)
    atol = as_positive(atol, name="atol")
    d = 3 if is_planar else 6
    wrenches = np.array([c.normal_wrench() for c in items], dtype=np.float64).reshape(-1, d)
    cone = _edges_result(_faces(_covectors(wrenches, is_planar), atol), d)
    faces = _faces_result(_faces(cone.edges, atol))
    return TwistCone(
        is_planar,
        wrenches,
        cone.edges,
        cone.edge_count,
        cone.lineality,
        _covectors(faces.normals, is_planar),
        faces.facet_count,
    )
