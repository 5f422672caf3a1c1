"""Enumerating the faces of a polyhedral convex cone from its generators (Mason 2001, 5.2).

The numerical method behind :func:`mechmanip.convex.duality.cone_faces`,
:func:`~mechmanip.convex.duality.cone_edges` and
:func:`~mechmanip.convex.duality.supplementary_cone`: :func:`enumerate_faces`
splits ``pos(G)`` into its lineality space ``L`` and a pointed part inside
``W = lin(G) ∩ L^⊥`` and returns the facet normals of the pointed part, with
canonical orthonormal bases of ``L``, of the span and of its complement
(:class:`FaceData`); the conventions of the results are those of
:mod:`mechmanip.convex.duality`.

Method and tolerance
--------------------
Generators are scaled to unit length; all decisions then use one absolute
tolerance ``atol`` (default :data:`~mechmanip.tolerances.CERTIFICATE_ATOL`):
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
>>> from mechmanip.convex.face_enumeration import enumerate_faces
>>> data = enumerate_faces(np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]))
>>> data.facets
array([[1., 0.],
       [0., 1.]])
>>> data.lineality.shape, data.complement.shape
((0, 2), (0, 2))
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mechmanip.errors import CertificateError, SolverError
from mechmanip.results import Status
from mechmanip.solvers import solve_lp
from mechmanip.tolerances import CERTIFICATE_ATOL, HIGHS_FEASIBILITY_ATOL
from mechmanip.typing import FloatArray

__all__ = ["FaceData", "enumerate_faces", "orthogonal_complement", "signed_pairs"]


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


def orthogonal_complement(basis: FloatArray, d: int) -> FloatArray:
    """Canonical orthonormal basis of the orthogonal complement of the orthonormal rows.

    Examples
    --------
    >>> orthogonal_complement(np.array([[1.0, 0.0, 0.0]]), 3)
    array([[0., 1., 0.],
           [0., 0., 1.]])
    """
    r = int(basis.shape[0])
    if r == 0:
        return np.eye(d)
    if r == d:
        return np.zeros((0, d))
    _, _, vt = np.linalg.svd(basis, full_matrices=True)
    return _canonical(np.asarray(vt[r:], dtype=np.float64), d)


def signed_pairs(basis: FloatArray) -> FloatArray:
    """Rows ``b_1, -b_1, b_2, -b_2, ...`` (no negative zeros).

    Examples
    --------
    >>> signed_pairs(np.array([[0.0, 1.0]]))
    array([[ 0.,  1.],
           [ 0., -1.]])
    """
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
    k, m = h.shape
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    a_ub = np.hstack((-h, np.ones((k, 1))))
    res = solve_lp(
        cost,
        a_ub=a_ub,
        b_ub=np.zeros(k),
        bounds=[(-1.0, 1.0)] * m + [(None, None)],
        options={
            "primal_feasibility_tolerance": HIGHS_FEASIBILITY_ATOL,
            "dual_feasibility_tolerance": HIGHS_FEASIBILITY_ATOL,
        },
    )
    if res.status is not Status.OPTIMAL or res.x is None or res.ineqlin is None:
        raise SolverError(f"cone interior direction: HiGHS failed ({res.stats.status})")
    c = np.asarray(res.x[:m], dtype=np.float64)
    weights = np.maximum(-res.ineqlin, 0.0)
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
class FaceData:
    """The faces of ``pos(G)`` as :func:`enumerate_faces` finds them (all bases canonical).

    Attributes
    ----------
    facets : numpy.ndarray, shape (q, d)
        Unit facet normals of the pointed part, inside ``W = lin(G) ∩ L^⊥``.
    lineality : numpy.ndarray, shape (l, d)
        Orthonormal basis of the lineality space ``L``.
    span : numpy.ndarray, shape (r, d)
        Orthonormal basis of ``lin(G)``.
    complement : numpy.ndarray, shape (d - r, d)
        Orthonormal basis of ``lin(G)^⊥``.

    Examples
    --------
    >>> enumerate_faces(np.array([[1.0, 0.0], [-1.0, 0.0]])).lineality
    array([[1., 0.]])
    """

    facets: FloatArray
    lineality: FloatArray
    span: FloatArray
    complement: FloatArray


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


def enumerate_faces(g: FloatArray, atol: float = CERTIFICATE_ATOL) -> FaceData:
    """The facets, lineality space, span and complement of ``pos(G)``, re-checked.

    ``g`` must be a finite ``(k, d)`` array (validated by the callers); only
    directions matter. See the module notes for the method and ``atol``.

    Raises
    ------
    SolverError
        If HiGHS or Qhull fails.
    CertificateError
        If the faces fail their NumPy re-check (cones degenerate at the scale
        of ``atol``).

    Examples
    --------
    >>> enumerate_faces(np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])).complement
    array([[0., 0., 1.]])
    """
    d = int(g.shape[1])
    units = _unit_rows(g, atol)
    if units.shape[0] == 0:  # pos of nothing is the origin
        return FaceData(np.zeros((0, d)), np.zeros((0, d)), np.zeros((0, d)), np.eye(d))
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
    data = FaceData(facets, _canonical(lin, d), span, orthogonal_complement(span, d))
    _check_faces(units, h, facets_w, data, m, atol)
    return data


def _check_faces(
    units: FloatArray, h: FloatArray, facets_w: FloatArray, data: FaceData, m: int, atol: float
) -> None:
    """Re-check the faces: unit normals orthogonal to ``L``, every generator on the
    non-negative side of every face (within ``(d + 1) atol``), each facet touching
    at least ``m - 1`` generators, and at least ``m`` facets when ``m >= 2``."""
    d = int(units.shape[1])
    tol = (d + 1) * atol
    normals = np.vstack((data.facets, signed_pairs(data.complement)))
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
