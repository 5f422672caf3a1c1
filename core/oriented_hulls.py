"""Convex hulls in the oriented plane and the arrangements that cover it (Mason 2001, 5.5, 5.8).

The hull of oriented points is the central projection of the cone their
homogeneous triples span (section 5.5, figure 5.10); it is the whole oriented
plane exactly when the triples positively span R^3, the graphical test of
force closure (section 5.8, figure 5.19).

Examples
--------
>>> from mechmanip.oriented_hulls import covers_oriented_plane
>>> covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]]).holds
True
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.cone_regions import (
    ConeRegion,
    RegionKind,
    cone_region,
    triple_cone,
    unit_rows,
    viewing_box,
)
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.oriented_plane import OrientedPoint
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import CONE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "PlaneCover",
    "closure_arrangements",
    "covers_oriented_plane",
    "oriented_hull",
]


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
    tol = as_positive(atol, name="atol")
    h = _triples(points, "points")
    finite = h[np.abs(h[:, 2]) > tol] if h.shape[0] else h
    xy = finite[:, :2] / finite[:, 2:3] if finite.shape[0] else None
    return cone_region(RegionKind.HULL, triple_cone(h, tol), viewing_box(box, xy, far=True), tol)


@dataclass(frozen=True, slots=True, eq=False)
class PlaneCover(Decision, ArrayValue):
    """Whether the hull of oriented points is the whole oriented plane, with the proof.

    Attributes
    ----------
    status : Status
        ``HOLDS``: the hull is everything, the triples positively span R^3
        (theorem 5.5); ``FAILS``: it is not.
    multipliers : numpy.ndarray of shape (k,) or None
        When it holds: strictly positive ``k`` with ``sum k_i h_i = 0`` and
        ``sum k = 1`` (re-checked).
    separating_vector : numpy.ndarray of shape (3,) or None
        When not: a unit covector ``l`` with ``l . h_i >= 0`` for every point, a
        directed line with all the points on its non-negative side, so the
        pole ``-l`` is not in the hull (re-checked).
    stats : SolverStats
        ``"facets"`` (the cone's facets decided) or ``"nnls"`` (the multipliers).

    Examples
    --------
    >>> cover = covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]])
    >>> cover.holds, bool(np.all(cover.multipliers > 0)), cover.separating_vector
    (True, True, None)
    """

    status: Status
    multipliers: FloatArray | None
    separating_vector: FloatArray | None
    stats: SolverStats

    @property
    def escape(self) -> FloatArray | None:
        """Deprecated: use :attr:`separating_vector`."""
        warnings.warn(
            "PlaneCover.escape is deprecated; use .separating_vector "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.separating_vector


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
    >>> h = np.array([[1, 0, 1], [0, 1, 1], [-1, -1, 1]])
    >>> cover.holds, bool(np.all(h @ cover.separating_vector >= 0))
    (False, True)
    """
    start = time.perf_counter()
    tol = as_positive(atol, name="atol")
    h = unit_rows(_triples(points, "points"), tol)
    cone = triple_cone(h, tol)
    if cone.facets.shape[0]:
        escape = cone.facets[0]
        if h.shape[0] and float((h @ escape).min()) < -10.0 * tol:
            raise CertificateError("oriented-plane cover: the escaping line failed its check")
        stats = SolverStats("facets", "separated", 0, time.perf_counter() - start)
        return PlaneCover(Status.FAILS, None, frozen_copy(escape), stats)
    from scipy.optimize import nnls

    try:
        x, _ = nnls(h.T, -h.sum(axis=0))
    except RuntimeError as exc:  # scipy's iteration limit
        raise SolverError(f"oriented-plane cover: NNLS for the multipliers failed ({exc})") from exc
    k = (1.0 + x) / float(h.shape[0] + x.sum())
    if float(np.linalg.norm(h.T @ k)) > 1e3 * tol or float(k.min()) <= 0.0:
        raise CertificateError("oriented-plane cover: the positive multipliers failed their check")
    stats = SolverStats("nnls", "solved", 0, time.perf_counter() - start)
    return PlaneCover(Status.HOLDS, frozen_copy(k), None, stats)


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
