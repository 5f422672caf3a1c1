"""Facets, vertices, samples and sections of the limit surface (Mason 2001, section 6.6).

A discrete support distribution's limit surface has two flat facets per loaded
support (rotations about that support, figure 6.15), and vertices exactly when
the supports are collinear (the barbell); samples and plane sections of the
limit set are what the plots draw.

Examples
--------
>>> from mechmanip.convex.support_distributions import barbell
>>> len(limit_surface_facets(barbell())), len(limit_surface_vertices(barbell()))
(4, 4)
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.limit_surface_inverse import limit_surface_gauge
from mechmanip.convex.limit_surface_map import LoadSet, frictional_load
from mechmanip.convex.support_distributions import (
    SupportDistribution,
    center_of_friction,
)
from mechmanip.errors import ValidationError
from mechmanip.tolerances import LIMIT_SURFACE_SNAP_ATOL, RANK_RTOL
from mechmanip.typing import FloatArray
from mechmanip.validation import frozen_copy

__all__ = [
    "LimitSurfaceFacet",
    "LimitSurfaceVertex",
    "limit_surface_facets",
    "limit_surface_section",
    "limit_surface_vertices",
    "sample_limit_surface",
]


@dataclass(frozen=True, slots=True, eq=False)
class LimitSurfaceFacet(ArrayValue):
    """A flat facet: rotation about support ``index`` in the sense ``sign``.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> [f.sign for f in limit_surface_facets(barbell())]
    [1, -1, 1, -1]
    """

    index: int
    sign: int
    twist: FloatArray
    loads: LoadSet


@dataclass(frozen=True, slots=True, eq=False)
class LimitSurfaceVertex(ArrayValue):
    """A vertex of the limit surface of collinear supports: one load, a cone of twists.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> len(limit_surface_vertices(barbell()))
    4
    """

    load: FloatArray
    generators: FloatArray


def limit_surface_facets(support: SupportDistribution) -> list[LimitSurfaceFacet]:
    """The flat facets of a discrete support distribution (two per loaded point).

    Quadrature (``continuous``) distributions return none: their facets are
    artefacts of the quadrature.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> f = limit_surface_facets(barbell())[0]
    >>> f.index, f.twist, f.loads.load
    (0, array([-1.,  0.,  1.]), array([-1.,  0.,  1.]))
    """
    if support.continuous:
        return []
    out: list[LimitSurfaceFacet] = []
    for i in np.flatnonzero(support.forces > 0.0):
        x, y = support.points[i]
        for sign in (1, -1):
            q = np.array([sign * y, -sign * x, float(sign)]) + 0.0
            out.append(LimitSurfaceFacet(int(i), sign, frozen_copy(q), frictional_load(support, q)))
    return out


def limit_surface_vertices(
    support: SupportDistribution, *, rtol: float = RANK_RTOL
) -> list[LimitSurfaceVertex]:
    """The vertices of the limit surface, present iff all supports are collinear.

    For ``k`` distinct collinear support positions there are ``2k`` vertices:
    rotation centres on the line in each of the ``k - 1`` gaps between
    supports, and beyond the ends (through translation perpendicular to the
    line), each in both senses. Each vertex carries the two twists bounding
    its normal cone (centres at the gap's end supports).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> v = limit_surface_vertices(barbell())
    >>> np.round(np.array([x.load for x in v]), 6)
    array([[ 0.,  0.,  2.],
           [-2.,  0.,  0.],
           [ 0.,  0., -2.],
           [ 2.,  0.,  0.]])
    """
    keep = support.forces > 0.0
    pts = support.points[keep]
    r0 = center_of_friction(support)
    cen = pts - r0
    _, s, vt = np.linalg.svd(cen, full_matrices=True)
    size = max(1.0, float(np.abs(pts).max()))
    if s.size >= 2 and s[1] > rtol * size * math.sqrt(pts.shape[0]):
        return []
    d = vt[0]
    if d[int(np.argmax(np.abs(d)))] < 0:
        d = -d  # canonical direction along the line of supports
    pos = np.unique(np.round(cen @ d, 12))
    if pos.size < 2:
        return []  # one support point: the limit set is a flat disc

    def twist_at(sv: float, w: float) -> FloatArray:
        x, y = r0 + sv * d
        return np.array([w * y, -w * x, w])

    out: list[LimitSurfaceVertex] = []
    for w in (1.0, -1.0):
        for a, b in itertools.pairwise(pos):
            q = twist_at(0.5 * (a + b), w)
            gens = np.array([twist_at(a, w), twist_at(b, w)])
            gens /= np.linalg.norm(gens, axis=1, keepdims=True)
            out.append(LimitSurfaceVertex(frictional_load(support, q).load, frozen_copy(gens)))
        normal = np.array([-d[1], d[0]]) * w
        q = np.array([normal[0], normal[1], 0.0])
        # translation along `normal` = w perp(d): every support moves along it for
        # centres on the line beyond the ends; about the top end (supports at
        # s < top) the rate must be -w, about the bottom end +w
        gens = np.array([twist_at(float(pos[-1]), -w), twist_at(float(pos[0]), w)])
        gens /= np.linalg.norm(gens, axis=1, keepdims=True)
        out.append(LimitSurfaceVertex(frictional_load(support, q).load, frozen_copy(gens)))
    return out


def sample_limit_surface(support: SupportDistribution, count: int, *, seed: int = 0) -> FloatArray:
    """Loads of random unit twists (points of the limit surface), shape ``(count, 3)``.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> p = sample_limit_surface(barbell(), 5)
    >>> p.shape
    (5, 3)
    """
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(int(count), 3))
    return np.array([frictional_load(support, qi).load for qi in q]).reshape(-1, 3)


def limit_surface_section(
    support: SupportDistribution,
    axes: tuple[int, int] = (0, 2),
    *,
    count: int = 90,
) -> FloatArray:
    """Boundary of a plane section of the limit set through the origin, shape ``(count, 3)``.

    For each direction ``d`` in the plane spanned by the coordinate ``axes``
    (0 = fx, 1 = fy, 2 = n), the point ``d / gauge(d)`` (one SOCP each).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> sec = limit_surface_section(barbell(), (0, 2), count=8)   # the square (figure 6.15)
    >>> np.round(sec[:3], 6)
    array([[2., 0., 0.],
           [1., 0., 1.],
           [0., 0., 2.]])
    """
    i, j = axes
    if {i, j} - {0, 1, 2} or i == j:
        raise ValidationError(f"Expected two distinct axes among 0, 1, 2, got {axes!r}")
    out = np.zeros((int(count), 3))
    for k, th in enumerate(np.linspace(0.0, 2.0 * math.pi, int(count), endpoint=False)):
        d = np.zeros(3)
        d[i], d[j] = math.cos(th), math.sin(th)
        out[k] = d / limit_surface_gauge(support, d)
    out[np.abs(out) < LIMIT_SURFACE_SNAP_ATOL] = 0.0
    return out
