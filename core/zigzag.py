"""The zigzag locus: force duals of all contact normals of a convex polygon (Mason 2001, fig. 5.18).

Examples
--------
>>> from mechmanip.zigzag import zigzag_locus
>>> zigzag_locus([[-1, -1], [1, -1], [1, 1], [-1, 1]]).kinds[:2]
('edge', 'vertex')
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.geometry import Polygon, cross2, perp
from mechmanip.planar_twists import duals_of_wrenches
from mechmanip.tolerances import CONE_ATOL, ROUNDOFF_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_vector, frozen_copy

__all__ = ["ZigzagLocus", "zigzag_locus"]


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

    def contains_normal(
        self, point: ArrayLike, normal: ArrayLike, *, atol: float = CONE_ATOL
    ) -> bool:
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
    h = duals_of_wrenches(np.array([n[0], n[1], float(cross2(p, n))]))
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
    if v.shape[0] < 3:
        raise ValidationError(f"Expected a polygon with at least 3 vertices, got {v.shape[0]}")
    polygon = Polygon(v)  # counter-clockwise; refuses zero area and repeated vertices
    if not polygon.is_convex:
        raise ValidationError("Expected a convex polygon, got one with a reflex vertex")
    v = np.array(polygon.vertices)
    n = v.shape[0]
    e = polygon.edges
    normals = perp(e) / np.linalg.norm(e, axis=1)[:, None]  # inward (left) normals
    dual = _normal_dual
    segments = []
    kinds: list[str] = []
    for i in range(n):
        j = (i + 1) % n
        segments.append([dual(v[i], normals[i]), dual(v[j], normals[i])])
        kinds.append("edge")
        segments.append([dual(v[j], normals[i]), dual(v[j], normals[j])])
        kinds.append("vertex")
    s = np.array(segments)
    s = np.where(np.abs(s) < ROUNDOFF_ATOL, 0.0, s) + 0.0  # print and compare cleanly
    return ZigzagLocus(v, s, tuple(kinds))
