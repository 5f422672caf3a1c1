"""The point of a polytope nearest the origin (Wolfe's method, warm-started by NNLS).

Grasp quality measures the signed distance from the origin of wrench space to
the convex hull of the contact wrenches (:mod:`mechmanip.convex.quality`).
Near the boundary the distance is tiny and its certificate, the support value
along ``-y / |y|``, is only as good as the direction of ``y``: this module
returns a nearest point exact to rounding relative to ``|y|``.

References
----------
P. Wolfe, "Finding the nearest point in a polytope", Math. Programming 11 (1976).

Examples
--------
>>> from mechmanip.convex.nearest_point import nearest_point
>>> nearest_point([[2.0, 1.0], [2.0, -3.0], [5.0, 0.0]]).tolist()
[2.0, 0.0]
"""

from __future__ import annotations

import numpy as np

from mechmanip.convex.nnls import nnls_checked
from mechmanip.errors import ShapeError, SolverError
from mechmanip.tolerances import QUALITY_NEAREST_RTOL, RANK_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive

__all__ = ["nearest_point"]


def _affine_minimum(p: FloatArray) -> FloatArray:
    """Weights (summing to 1) of the point of the affine hull of the rows of ``p`` nearest 0."""
    if p.shape[0] == 1:
        return np.ones(1)
    c = np.linalg.lstsq((p[1:] - p[0]).T, -p[0], rcond=None)[0]
    return np.concatenate(([1.0 - float(c.sum())], c))


def _wolfe(g: FloatArray, support: list[int], weights: FloatArray) -> tuple[FloatArray, list[int]]:
    """Wolfe's nearest point of ``conv(rows of g)`` to the origin, from a convex combination.

    P. Wolfe, "Finding the nearest point in a polytope", Math. Programming
    11 (1976). Each major step adds the generator most beyond the current
    point's supporting plane; minor steps move to the nearest point of the
    affine hull of the support, dropping generators whose weight would turn
    negative. Each iterate is a convex combination, so ``|y|`` always bounds
    the distance from above. Returns the point and its support.
    """
    gmax = QUALITY_NEAREST_RTOL * float(np.max(np.linalg.norm(g, axis=1)))
    s, lam = list(support), np.asarray(weights, dtype=np.float64)
    y = lam @ g[s]
    best = list(s)
    for _ in range(4 * (g.shape[0] + g.shape[1])):
        dots = g @ y
        j = int(np.argmin(dots))
        if dots[j] >= float(y @ y) - gmax * float(np.linalg.norm(y)) or j in s:
            break
        s, lam = [*s, j], np.append(lam, 0.0)
        while True:
            mu = _affine_minimum(g[s])
            if np.all(mu > 0.0):
                lam = mu
                break
            step = lam - mu
            neg = (mu <= 0.0) & (step > 0.0)
            if not neg.any():
                lam = np.clip(mu, 0.0, None)
                lam /= float(lam.sum())
                break
            theta = float(np.min(lam[neg] / step[neg]))
            lam = lam + theta * (mu - lam)
            lam[np.flatnonzero(neg)[np.argmin(lam[neg])]] = 0.0
            keep = lam > 0.0
            s, lam = [k for k, kept in zip(s, keep, strict=True) if kept], lam[keep]
            lam /= float(lam.sum())
        candidate = lam @ g[s]
        if float(candidate @ candidate) >= float(y @ y):
            break
        y, best = candidate, list(s)
    return np.asarray(y, dtype=np.float64), best


def _normal_to_face(g: FloatArray, y: FloatArray, support: list[int], rtol: float) -> FloatArray:
    """``y`` made orthogonal to the support's affine hull, to rounding relative to ``|y|``.

    The nearest point ``y`` of a face is orthogonal to its directions. An
    error of ``1e-16 |g|`` along them tilts ``-y / |y|`` by ``1e-16 |g| /
    |y|``, which for ``|y| = 1e-8 |g|`` spoils the certificate ``h(-y / |y|)
    = -|y|``; projecting twice leaves a relative error near ``1e-16``.
    """
    if len(support) < 2:
        return y
    u, sv, _ = np.linalg.svd((g[support[1:]] - g[support[0]]).T, full_matrices=False)
    basis = u[:, sv > rtol * float(sv[0])] if sv[0] > 0.0 else u[:, :0]
    out = g[support[0]] - basis @ (basis.T @ g[support[0]])
    out = out - basis @ (basis.T @ out)
    return np.asarray(out, dtype=np.float64)


def nearest_point(g: ArrayLike, *, rtol: float = RANK_RTOL) -> FloatArray:
    """The point of ``conv(rows of g)`` nearest the origin: NNLS, polished by Wolfe's method.

    ``min_{x >= 0} |G^T x|^2 + (1 . x - 1)^2`` has the solution ``x = s z``
    with ``z`` the simplex weights of the nearest point and ``s = 1 / (1 +
    |G^T z|^2)``: for fixed ``z`` the best ``s`` gives ``q / (1 + q)``,
    increasing in ``q = |G^T z|^2``. The NNLS answer is accurate only to its
    KKT tolerance, too coarse for a point at ``1e-8`` from the origin, so its
    support starts Wolfe's exact active-set iteration. If NNLS fails, Wolfe's
    method starts from the generator nearest the origin.

    Parameters
    ----------
    g : array_like, shape (k, d)
        The points, one per row (finite).
    rtol : float
        Relative singular-value threshold of the support's affine hull
        (default :data:`mechmanip.tolerances.RANK_RTOL`).

    Returns
    -------
    numpy.ndarray, shape (d,)
        The nearest point: a convex combination of the rows, so ``|y|``
        bounds the distance from above, and ``max(g @ (-y / |y|))`` (a
        support value) bounds ``-dist`` from above.

    Examples
    --------
    The segment from ``(1, -1)`` to ``(1, 1)`` is nearest the origin at ``(1, 0)``:

    >>> nearest_point([[1.0, -1.0], [1.0, 1.0]]).tolist()
    [1.0, 0.0]
    """
    g = as_finite_array(g, name="g")
    if g.ndim != 2 or g.shape[0] == 0:
        raise ShapeError(f"Expected g of shape (k, d) with k >= 1, got {g.shape}")
    rtol = as_positive(rtol, name="rtol")
    k, d = g.shape
    a = np.vstack((g.T, np.ones((1, k))))
    b = np.zeros(d + 1)
    b[-1] = 1.0
    try:
        x = nnls_checked(a, b)
    except SolverError:
        x = np.zeros(k)
    support = np.flatnonzero(x > 0.0)
    if support.size == 0 or support.size > d + 1:
        start = int(np.argmin(np.einsum("ij,ij->i", g, g)))
        y, face = _wolfe(g, [start], np.ones(1))
    else:
        y, face = _wolfe(g, support.tolist(), x[support] / float(x[support].sum()))
    return _normal_to_face(g, y, face, rtol)
