"""C-space obstacles of translating polygons, decompositions and unions (Mason 2001, 4.1).

A *C-space obstacle* is the set of configurations at which a moving body
collides with a fixed one. For a translating convex polygon ``A`` (its
vertices given relative to a reference point ``q``) and a convex obstacle
``B``, the bodies overlap exactly when ``a + q = b`` for some ``a in A`` and
``b in B``, so (eq. 4.1-4.4)::

    CO_A(B) = {b - a : a in A, b in B} = B (-) A = conv(vert(B) - vert(A)).

Non-convex bodies are split into convex pieces (triangles, by ear clipping)
and the pieces' C-obstacles are united (exercise 4.3); the union is a
`shapely <https://shapely.readthedocs.io>`_ geometry. Polygons are validated
as :class:`mechmanip.geometry.Polygon` (simple, non-zero area) and their
areas are :func:`mechmanip.geometry.polygon_area`.

Conventions
-----------
* Polygons are ``(n, 2)`` arrays of vertices; returned polygons are
  counter-clockwise without a repeated first vertex.
* A robot polygon is given in its own frame, relative to its reference point.
  At configuration ``(x, y, theta)`` a robot vertex ``a`` is at
  ``(x, y) + R(theta) a``.
* Bodies are closed sets: touching counts as a collision, so the boundary of
  ``CO_A(B)`` belongs to the obstacle.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.cobstacles import cspace_obstacle
>>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]  # reference point at a corner
>>> cspace_obstacle(square, [[2, 0], [3, 0], [3, 1], [2, 1]])
array([[ 1., -1.],
       [ 3., -1.],
       [ 3.,  1.],
       [ 1.,  1.]])
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import shapely

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Polygon, cross2, polygon_area
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive

__all__ = [
    "Geometry",
    "as_count",
    "as_points",
    "convex_hull",
    "cspace_obstacle",
    "cspace_obstacle_disk",
    "cspace_obstacle_union",
    "ear_clipping",
    "obstacle_geometry",
    "place_polygon",
    "rotate_polygon",
]

#: A shapely geometry (shapely is untyped): ``Polygon``, ``MultiPolygon`` or empty.
Geometry = Any


def _turn(o: FloatArray, a: FloatArray, b: FloatArray) -> float:
    """``(a - o) x (b - o)``: positive for a left turn at ``a``."""
    return float(cross2(a - o, b - o))


def as_points(value: ArrayLike, name: str = "points") -> FloatArray:
    """Planar points as a finite ``(n, 2)`` array, ``n >= 1``.

    Examples
    --------
    >>> as_points([[0, 1]])
    array([[0., 1.]])
    """
    pts = as_finite_array(value, name=name)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 1:
        raise ShapeError(
            f"Expected {name} as an array of shape (n, 2) with n >= 1, "
            f"got an array of shape {pts.shape}"
        )
    return pts


def _as_simple_polygon(value: ArrayLike, name: str, atol: float) -> FloatArray:
    """Validate a simple polygon of positive area (a :class:`~mechmanip.geometry.Polygon`).

    Returns its vertices counter-clockwise; a repeated closing vertex is dropped.
    """
    p = as_points(value, name)
    if p.shape[0] >= 2 and np.array_equal(p[0], p[-1]):
        p = p[:-1]
    if p.shape[0] < 3:
        raise ValidationError(f"Expected {name} with at least 3 vertices, got {p.shape[0]}")
    area = polygon_area(p)
    scale = float(np.max(np.ptp(p, axis=0))) ** 2
    if abs(area) <= atol * max(scale, 1.0):
        raise ValidationError(f"Expected {name} with non-zero area, got area {area:.3g}")
    try:
        return Polygon(p).vertices
    except ShapeError as exc:
        raise ValidationError(f"Expected {name} to be a simple polygon: {exc}") from exc


def convex_hull(points: ArrayLike, *, atol: float = GEOMETRY_ATOL) -> FloatArray:
    """Return the convex hull of planar points, counter-clockwise (Andrew's monotone chain).

    Collinear and repeated points are dropped, so a degenerate hull is returned
    as 1 point or 2 segment end points.

    Parameters
    ----------
    points : array_like, shape (n, 2)
        The points, ``n >= 1``.
    atol : float
        Cross products of at most ``atol`` times the squared extent count as
        collinear (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    numpy.ndarray, shape (k, 2)
        Hull vertices, counter-clockwise, starting from the lowest-leftmost one.

    Raises
    ------
    ShapeError, NonFiniteError
        If ``points`` is not a finite ``(n, 2)`` array.

    Examples
    --------
    >>> convex_hull([[0, 0], [2, 0], [1, 1], [1, 0.5], [0, 2], [2, 2]])
    array([[0., 0.],
           [2., 0.],
           [2., 2.],
           [0., 2.]])
    >>> convex_hull([[0, 0], [1, 1], [2, 2]])
    array([[0., 0.],
           [2., 2.]])
    """
    pts = as_points(points, "points")
    pts = np.asarray(np.unique(pts, axis=0), dtype=np.float64)  # sorted by x, then y
    if pts.shape[0] <= 2:
        return pts
    scale = float(np.max(np.ptp(pts, axis=0))) ** 2
    tol = atol * max(scale, 1.0)

    def chain(seq: FloatArray) -> list[FloatArray]:
        out: list[FloatArray] = []
        for p in seq:  # exact orientation test: a tolerance here can drop extreme points
            while len(out) >= 2 and _turn(out[-2], out[-1], p) <= 0.0:
                out.pop()
            out.append(p)
        return out

    lower = chain(pts)
    upper = chain(pts[::-1])
    hull = lower[:-1] + upper[:-1]
    if len(hull) >= 3 and abs(polygon_area(np.array(hull))) * 2 <= tol:
        # all (nearly) collinear: the two points farthest apart span the hull
        arr = np.array(hull)
        gaps = np.linalg.norm(arr[:, None, :] - arr[None, :, :], axis=-1)
        i, j = np.unravel_index(int(np.argmax(gaps)), gaps.shape)
        return np.asarray(arr[sorted((int(i), int(j)))], dtype=np.float64)
    # drop vertices (nearly) on the segment joining their neighbours, flattest first
    while len(hull) > 3:
        turns = [_turn(hull[k - 1], hull[k], hull[(k + 1) % len(hull)]) for k in range(len(hull))]
        k = int(np.argmin(turns))
        if turns[k] > tol:
            break
        del hull[k]
    return np.array(hull, dtype=np.float64).reshape(-1, 2)


def rotate_polygon(polygon: ArrayLike, theta: float) -> FloatArray:
    """Return the vertices rotated by ``theta`` about the origin (the reference point).

    Examples
    --------
    >>> rotate_polygon([[1, 0], [0, 1]], np.pi / 2).round(12) + 0.0
    array([[ 0.,  1.],
           [-1.,  0.]])
    """
    p = as_points(polygon, "polygon")
    c, s = math.cos(theta), math.sin(theta)
    return np.asarray(p @ np.array([[c, s], [-s, c]]), dtype=np.float64)


def place_polygon(polygon: ArrayLike, configuration: ArrayLike) -> FloatArray:
    """Return a robot polygon placed at configuration ``(x, y)`` or ``(x, y, theta)``.

    A robot vertex ``a`` (relative to the reference point) goes to
    ``(x, y) + R(theta) a``.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Robot vertices relative to its reference point.
    configuration : array_like, shape (2,) or (3,)
        Reference-point position, and optionally the orientation.

    Returns
    -------
    numpy.ndarray, shape (n, 2)

    Examples
    --------
    >>> place_polygon([[1, 0], [0, 1]], [2, 3])
    array([[3., 3.],
           [2., 4.]])
    """
    q = as_finite_array(configuration, name="configuration")
    if q.shape not in ((2,), (3,)):
        raise ShapeError(
            f"Expected configuration as a vector of shape (2,) or (3,), got an array of shape "
            f"{q.shape}"
        )
    p = as_points(polygon, "polygon")
    if q.shape == (3,):
        p = rotate_polygon(p, float(q[2]))
    return p + q[:2]


def cspace_obstacle(robot: ArrayLike, obstacle: ArrayLike) -> FloatArray:
    """Return the C-space obstacle of a translating convex robot: ``conv(vert(B) - vert(A))``.

    The robot ``A`` and the obstacle ``B`` are the convex hulls of the given
    points; robot points are relative to its reference point. The reference
    point at ``q`` puts the robot in contact with or overlapping ``B`` exactly
    when ``q`` lies in the returned (closed) polygon.

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Vertices of ``A`` relative to the reference point (any order; only the
        hull matters).
    obstacle : array_like, shape (m, 2)
        Vertices of ``B`` in the world frame.

    Returns
    -------
    numpy.ndarray, shape (k, 2)
        Vertices of ``CO_A(B) = B (-) A``, counter-clockwise; fewer than 3 rows
        when both bodies are degenerate (points or parallel segments).

    Raises
    ------
    ShapeError, NonFiniteError
        If an input is not a finite ``(n, 2)`` array.

    References
    ----------
    Mason 2001, section 4.1, example 3, eq. 4.1-4.4; figure 4.3.

    Examples
    --------
    Exercise 4.1: a unit square robot with its reference point at its centre,
    and a unit equilateral triangle obstacle. The C-obstacle has the three
    triangle edges and four square edges:

    >>> square = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) / 2
    >>> triangle = [[0, 0], [1, 0], [0.5, np.sqrt(3) / 2]]
    >>> co = cspace_obstacle(square, triangle)
    >>> len(co), round(polygon_area(co), 6)  # 1 + sqrt(3)/4 + (1 + sqrt(3)/2) * 1
    (6, 3.299038)
    """
    a = as_points(robot, "robot")
    b = as_points(obstacle, "obstacle")
    differences = (b[:, None, :] - a[None, :, :]).reshape(-1, 2)
    return convex_hull(differences)


def ear_clipping(polygon: ArrayLike, *, atol: float = GEOMETRY_ATOL) -> list[FloatArray]:
    """Split a simple polygon into triangles by ear clipping (a convex decomposition).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        A simple polygon, ``n >= 3``, of non-zero area, in either orientation.
    atol : float
        Relative tolerance for collinear vertices and zero area (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`); collinear vertices are
        removed without producing a triangle.

    Returns
    -------
    list of numpy.ndarray, shape (3, 2)
        Counter-clockwise triangles whose union is the polygon and whose
        interiors are disjoint (at most ``n - 2`` of them).

    Raises
    ------
    ValidationError
        If the polygon has fewer than 3 vertices, zero area or crosses itself.

    References
    ----------
    Mason 2001, exercise 4.3 (divide a concave object into convex polygons).

    Examples
    --------
    >>> l_shape = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
    >>> pieces = ear_clipping(l_shape)
    >>> len(pieces), sum(polygon_area(t) for t in pieces)
    (4, 3.0)
    """
    p = _as_simple_polygon(polygon, "polygon", atol)
    scale = float(np.max(np.ptp(p, axis=0))) ** 2
    tol = atol * max(scale, 1.0)
    idx = list(range(p.shape[0]))
    triangles: list[FloatArray] = []
    while len(idx) > 3:  # each pass removes one vertex or raises, so at most n passes
        n = len(idx)
        clipped = False
        for k in range(n):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = p[i0], p[i1], p[i2]
            turn = _turn(a, b, c)
            if abs(turn) <= tol:  # collinear vertex: drop it
                del idx[k]
                clipped = True
                break
            if turn < 0:
                continue  # reflex vertex
            inside = False
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                q = p[j]
                if _turn(a, b, q) >= -tol and _turn(b, c, q) >= -tol and _turn(c, a, q) >= -tol:
                    inside = True
                    break
            if inside:
                continue
            triangles.append(np.array([a, b, c]))
            del idx[k]
            clipped = True
            break
        if not clipped:  # numerical trouble; cannot happen for a valid simple polygon
            raise ValidationError("ear clipping found no ear; is the polygon simple?")
    if len(idx) == 3 and abs(_turn(p[idx[0]], p[idx[1]], p[idx[2]])) > tol:
        triangles.append(p[idx].copy())
    return triangles


def _pieces(polygon: ArrayLike, name: str, atol: float) -> list[FloatArray]:
    p = _as_simple_polygon(polygon, name, atol)
    hull = convex_hull(p)
    if hull.shape[0] == p.shape[0] and abs(polygon_area(hull) - polygon_area(p)) <= atol * max(
        1.0, abs(polygon_area(p))
    ):
        return [p]  # already convex: one piece
    return ear_clipping(p, atol=atol)


def cspace_obstacle_union(
    robot: ArrayLike, obstacles: ArrayLike | Sequence[ArrayLike], *, atol: float = GEOMETRY_ATOL
) -> Geometry:
    """Return the C-space obstacle of a translating polygon among polygons, convex or not.

    Each body is split into convex pieces (itself when convex, otherwise
    triangles from :func:`ear_clipping`); the C-obstacle is the union over all
    piece pairs of :func:`cspace_obstacle` (exercise 4.3), computed by shapely.

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Simple robot polygon, relative to its reference point.
    obstacles : array_like, shape (m, 2), or sequence of such
        One simple obstacle polygon, or several.
    atol : float
        Degeneracy tolerance passed to the decomposition (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    shapely.Polygon or shapely.MultiPolygon
        The closed C-obstacle region (it may have holes).

    Raises
    ------
    ValidationError
        If a polygon is degenerate or self-intersecting.

    References
    ----------
    Mason 2001, section 4.1, eq. 4.4; exercise 4.3.

    Examples
    --------
    A unit square translating past an L-shaped obstacle; the union equals the
    C-obstacle of the L's convex hull minus the notch the square cannot enter:

    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> l_shape = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]
    >>> co = cspace_obstacle_union(square, l_shape)
    >>> round(co.area, 9), co.geom_type
    (12.0, 'Polygon')
    """
    robot_pieces = _pieces(robot, "robot", atol)
    obstacle_list = _polygon_list(obstacles)
    polys = []
    for k, ob in enumerate(obstacle_list):
        for piece_b in _pieces(ob, f"obstacles[{k}]", atol):
            for piece_a in robot_pieces:
                co = cspace_obstacle(piece_a, piece_b)
                polys.append(shapely.Polygon(co))
    return shapely.unary_union(polys)


def cspace_obstacle_disk(
    radius: float,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    *,
    quad_segs: int = 16,
) -> Geometry:
    """C-space obstacle of a round robot: the obstacles grown by its radius (figure 4.2).

    The centre of a disk of radius ``r`` collides exactly when it is within
    ``r`` of an obstacle. The rounded corners are approximated by polygons
    of ``4 quad_segs`` sides per full circle that *circumscribe* the true
    arcs (the buffer distance is ``r / cos(pi / (4 quad_segs))``), so the
    returned region contains the exact C-obstacle and is at most
    ``r (1 / cos(pi / (4 quad_segs)) - 1)`` larger (0.12 % of ``r`` by default).

    Parameters
    ----------
    radius : float
        Robot radius, ``>= 0``.
    obstacles : polygon, sequence of polygons, or shapely geometry
    quad_segs : int
        Segments per quarter circle (default 16).

    Returns
    -------
    shapely.Polygon or shapely.MultiPolygon

    References
    ----------
    Mason 2001, section 4.1, example 2, figure 4.2.

    Examples
    --------
    >>> co = cspace_obstacle_disk(0.5, [[[0, 0], [1, 0], [1, 1], [0, 1]]])
    >>> round(co.area, 3), round(1 + 4 * 0.5 + np.pi * 0.25, 3)  # square + sides + disk
    (3.788, 3.785)
    """
    r = as_positive(radius, name="radius", allow_zero=True)
    segs = as_count(quad_segs, name="quad_segs")
    geom = obstacle_geometry(obstacles)
    if r == 0.0:
        return geom
    return geom.buffer(r / math.cos(math.pi / (4 * segs)), quad_segs=segs)


def as_count(value: object, *, name: str = "count") -> int:
    """A positive integer count (cells, segments, samples, expansions), validated.

    Raises
    ------
    ValidationError
        Not an integer, or less than 1.

    Examples
    --------
    >>> as_count(np.int64(3), name="cells")
    3
    >>> as_count(0, name="cells")
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected cells as a positive integer, got 0
    """
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or int(value) < 1:
        raise ValidationError(f"Expected {name} as a positive integer, got {value!r}")
    return int(value)


def _polygon_list(obstacles: Any) -> list[Any]:
    """One polygon (an (n, 2) array-like) becomes a one-item list; a sequence stays a list."""
    if hasattr(obstacles, "geom_type"):
        return [obstacles]
    if isinstance(obstacles, np.ndarray):
        return [obstacles] if obstacles.ndim == 2 else list(obstacles)
    items = list(obstacles)
    if items and not hasattr(items[0], "geom_type") and np.ndim(items[0]) == 1:
        return [items]
    return items


def obstacle_geometry(obstacles: ArrayLike | Sequence[ArrayLike] | Geometry) -> Geometry:
    """The union of obstacle polygons as one shapely geometry (a geometry passes through).

    Examples
    --------
    >>> obstacle_geometry([[[0, 0], [1, 0], [0, 1]]]).area
    0.5
    """
    if hasattr(obstacles, "geom_type"):
        return obstacles
    obstacles = _polygon_list(obstacles)
    polys = []
    for k, ob in enumerate(obstacles):
        if hasattr(ob, "geom_type"):
            polys.append(ob)
        else:
            polys.append(shapely.Polygon(_as_simple_polygon(ob, f"obstacles[{k}]", GEOMETRY_ATOL)))
    return shapely.unary_union(polys) if polys else shapely.GeometryCollection()
