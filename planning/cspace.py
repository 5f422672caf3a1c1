"""Configuration-space obstacles and grids (Mason 2001, section 4.1).

A *C-space obstacle* is the set of configurations at which a moving body
collides with a fixed one. For a translating convex polygon ``A`` (its
vertices given relative to a reference point ``q``) and a convex obstacle
``B``, the bodies overlap exactly when ``a + q = b`` for some ``a in A`` and
``b in B``, so (eq. 4.1-4.4)::

    CO_A(B) = {b - a : a in A, b in B} = B (-) A = conv(vert(B) - vert(A)).

Non-convex bodies are split into convex pieces (triangles, by ear clipping)
and the pieces' C-obstacles are united (exercise 4.3); the union is a
`shapely <https://shapely.readthedocs.io>`_ geometry. A rotating polygon is
handled by slices in ``theta`` (figure 4.4), and configuration spaces that are
not polygons (the two-link arm of figure 4.5) by an :class:`OccupancyGrid`,
whose periodic axes give the torus its wrap-around neighbours.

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
>>> from mechmanip.planning.cspace import cspace_obstacle
>>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]  # reference point at a corner
>>> cspace_obstacle(square, [[2, 0], [3, 0], [3, 1], [2, 1]])
array([[ 1., -1.],
       [ 3., -1.],
       [ 3.,  1.],
       [ 1.,  1.]])
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, BoolArray, FloatArray, IntArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "CSpaceSlices",
    "Geometry",
    "OccupancyGrid",
    "convex_hull",
    "cspace_obstacle",
    "cspace_obstacle_disk",
    "cspace_obstacle_union",
    "cspace_slices",
    "ear_clipping",
    "free_components",
    "obstacle_geometry",
    "occupancy_grid",
    "place_polygon",
    "polygon_area",
    "polygon_grid",
    "rotate_polygon",
    "two_link_cspace",
    "two_link_points",
]

#: A shapely geometry (shapely is untyped): ``Polygon``, ``MultiPolygon`` or empty.
Geometry = Any


def _as_points(value: ArrayLike, name: str) -> FloatArray:
    pts = as_finite_array(value, name=name)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 1:
        raise ShapeError(
            f"Expected {name} as an array of shape (n, 2) with n >= 1, "
            f"got an array of shape {pts.shape}"
        )
    return pts


def polygon_area(polygon: ArrayLike) -> float:
    """Return the signed area of a polygon (shoelace formula; positive when counter-clockwise).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices in order.

    Returns
    -------
    float

    Examples
    --------
    >>> polygon_area([[0, 0], [2, 0], [2, 1], [0, 1]])
    2.0
    >>> polygon_area([[0, 0], [0, 1], [2, 1], [2, 0]])
    -2.0
    """
    p = _as_points(polygon, "polygon")
    x, y = p[:, 0], p[:, 1]
    return float(0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)))


def _as_simple_polygon(value: ArrayLike, name: str, atol: float) -> FloatArray:
    """Validate a simple polygon of positive area and return it counter-clockwise."""
    p = _as_points(value, name)
    if p.shape[0] >= 2 and np.array_equal(p[0], p[-1]):
        p = p[:-1]
    if p.shape[0] < 3:
        raise ValidationError(f"Expected {name} with at least 3 vertices, got {p.shape[0]}")
    area = polygon_area(p)
    scale = float(np.max(np.ptp(p, axis=0))) ** 2
    if abs(area) <= atol * max(scale, 1.0):
        raise ValidationError(f"Expected {name} with non-zero area, got area {area:.3g}")
    if not shapely.Polygon(p).is_valid:
        raise ValidationError(
            f"Expected {name} to be a simple polygon, got a self-intersecting one"
        )
    return p if area > 0 else p[::-1].copy()


def _cross(o: FloatArray, a: FloatArray, b: FloatArray) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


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
    pts = _as_points(points, "points")
    pts = np.asarray(np.unique(pts, axis=0), dtype=np.float64)  # sorted by x, then y
    if pts.shape[0] <= 2:
        return pts
    scale = float(np.max(np.ptp(pts, axis=0))) ** 2
    tol = atol * max(scale, 1.0)

    def chain(seq: FloatArray) -> list[FloatArray]:
        out: list[FloatArray] = []
        for p in seq:  # exact orientation test: a tolerance here can drop extreme points
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0.0:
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
        turns = [_cross(hull[k - 1], hull[k], hull[(k + 1) % len(hull)]) for k in range(len(hull))]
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
    p = _as_points(polygon, "polygon")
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
    p = _as_points(polygon, "polygon")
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
    a = _as_points(robot, "robot")
    b = _as_points(obstacle, "obstacle")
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
            turn = _cross(a, b, c)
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
                if _cross(a, b, q) >= -tol and _cross(b, c, q) >= -tol and _cross(c, a, q) >= -tol:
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
    if len(idx) == 3 and abs(_cross(p[idx[0]], p[idx[1]], p[idx[2]])) > tol:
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
    segs = _as_cells(quad_segs)
    geom = obstacle_geometry(obstacles)
    if r == 0.0:
        return geom
    return geom.buffer(r / math.cos(math.pi / (4 * segs)), quad_segs=segs)


@dataclass(frozen=True, slots=True, eq=False)
class CSpaceSlices(ArrayValue):
    """C-space obstacle of a rotating and translating robot, as slices of constant ``theta``.

    Attributes
    ----------
    thetas : numpy.ndarray, shape (k,)
        Orientations of the slices (radians).
    polygons : tuple of numpy.ndarray
        ``polygons[i]`` is ``CO_A(B)`` with ``A`` rotated by ``thetas[i]``
        about its reference point (counter-clockwise vertices).

    Examples
    --------
    >>> s = cspace_slices([[0, 0], [1, 0], [0, 1]], [[3, 0], [4, 0], [3, 1]], [0.0, np.pi])
    >>> s.contains([2.5, 0.2, 0.0]), s.contains([2.5, 0.2, np.pi])
    (True, False)
    """

    thetas: FloatArray
    polygons: tuple[FloatArray, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "thetas", frozen_copy(self.thetas))
        object.__setattr__(self, "polygons", tuple(frozen_copy(p) for p in self.polygons))
        if len(self.polygons) != self.thetas.shape[0]:
            raise ValidationError(
                f"Expected one polygon per theta, got {len(self.polygons)} for "
                f"{self.thetas.shape[0]} angles"
            )

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        assert isinstance(other, CSpaceSlices)
        return (
            np.array_equal(self.thetas, other.thetas)
            and len(self.polygons) == len(other.polygons)
            and all(
                np.array_equal(a, b) for a, b in zip(self.polygons, other.polygons, strict=True)
            )
        )

    def __hash__(self) -> int:
        return hash((self.thetas.tobytes(), tuple((p + 0.0).tobytes() for p in self.polygons)))

    def contains(self, configuration: ArrayLike) -> bool:
        """Whether ``(x, y, theta)`` collides, using the slice nearest in angle (mod 2 pi).

        Examples
        --------
        >>> s = cspace_slices([[0, 0], [1, 0], [0, 1]], [[3, 0], [4, 0], [3, 1]], [0.0])
        >>> s.contains([0, 0, 0])
        False
        """
        q = as_vector(configuration, 3, name="configuration")
        gap = np.abs(np.angle(np.exp(1j * (self.thetas - q[2]))))
        k = int(np.argmin(gap))
        return bool(shapely.intersects_xy(shapely.Polygon(self.polygons[k]), q[0], q[1]))


def cspace_slices(robot: ArrayLike, obstacle: ArrayLike, thetas: ArrayLike) -> CSpaceSlices:
    """Return ``CO_A(B)`` for the robot rotated to each angle (figure 4.4).

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Convex robot vertices relative to the reference point (the rotation centre).
    obstacle : array_like, shape (m, 2)
        Convex obstacle vertices.
    thetas : array_like, shape (k,)
        Orientations; the book's figure uses 5-degree steps.

    Returns
    -------
    CSpaceSlices

    References
    ----------
    Mason 2001, section 4.1, example 4, figure 4.4.

    Examples
    --------
    >>> tri = [[0, 0], [1, 0], [0, 1]]
    >>> s = cspace_slices(tri, [[2, 0], [3, 0], [2, 1]], np.deg2rad(np.arange(0, 360, 5)))
    >>> len(s.polygons)
    72
    """
    th = as_finite_array(thetas, name="thetas", shape=(None,))
    a = _as_points(robot, "robot")
    polys = tuple(cspace_obstacle(rotate_polygon(a, float(t)), obstacle) for t in th)
    return CSpaceSlices(th, polys)


@dataclass(frozen=True, slots=True, eq=False)
class OccupancyGrid(ArrayValue):
    """A regular grid over a box of configuration space, each cell free or occupied.

    Cell ``i`` along axis ``d`` has centre ``lower[d] + (i + 1/2) step[d]`` with
    ``step = (upper - lower) / shape``. A periodic axis wraps around (the last
    cell neighbours the first), as for joint angles on the torus of figure 4.5.

    Attributes
    ----------
    lower, upper : numpy.ndarray, shape (d,)
        Box bounds, ``lower < upper``.
    occupied : numpy.ndarray of bool, shape (n_1, ..., n_d)
        True where the cell is a collision.
    periodic : tuple of bool
        Which axes wrap around.

    Examples
    --------
    >>> g = OccupancyGrid([0, 0], [4, 2], np.zeros((4, 2), bool), (True, False))
    >>> g.center((3, 0)), sorted(g.neighbors((3, 0)))
    (array([3.5, 0.5]), [(0, 0), (2, 0), (3, 1)])
    """

    lower: FloatArray
    upper: FloatArray
    occupied: BoolArray
    periodic: tuple[bool, ...]

    def __post_init__(self) -> None:
        occ = np.array(self.occupied, dtype=bool, copy=True)
        d = occ.ndim
        lo = as_vector(self.lower, d, name="lower")
        hi = as_vector(self.upper, d, name="upper")
        if d < 1 or min(occ.shape) < 1:
            raise ShapeError(f"Expected a non-empty occupancy array, got shape {occ.shape}")
        if np.any(hi <= lo):
            raise ValidationError(f"Expected lower < upper, got lower {lo} and upper {hi}")
        per = tuple(bool(p) for p in self.periodic)
        if len(per) != d:
            raise ShapeError(f"Expected {d} periodic flags, got {len(per)}")
        occ.setflags(write=False)
        object.__setattr__(self, "occupied", occ)
        object.__setattr__(self, "lower", frozen_copy(lo))
        object.__setattr__(self, "upper", frozen_copy(hi))
        object.__setattr__(self, "periodic", per)

    @property
    def shape(self) -> tuple[int, ...]:
        """Cells along each axis.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).shape
        (5,)
        """
        return tuple(int(n) for n in self.occupied.shape)

    @property
    def step(self) -> FloatArray:
        """Cell size along each axis.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).step
        array([0.2])
        """
        return (self.upper - self.lower) / np.array(self.shape, dtype=np.float64)

    def center(self, index: Sequence[int]) -> FloatArray:
        """The configuration at the centre of a cell.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.zeros(5, bool), (False,)).center((0,))
        array([0.1])
        """
        i = np.asarray(index, dtype=np.float64)
        return np.asarray(self.lower + (i + 0.5) * self.step, dtype=np.float64)

    def centers(self) -> FloatArray:
        """All cell centres, shape ``(n_1, ..., n_d, d)``.

        Examples
        --------
        >>> OccupancyGrid([0, 0], [2, 1], np.zeros((2, 1), bool), (False, False)).centers()[:, 0]
        array([[0.5, 0.5],
               [1.5, 0.5]])
        """
        axes = [
            self.lower[k] + (np.arange(n) + 0.5) * self.step[k] for k, n in enumerate(self.shape)
        ]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)

    def index(self, configuration: ArrayLike) -> tuple[int, ...] | None:
        """The cell containing a configuration (periodic axes wrap), or None outside the box.

        Examples
        --------
        >>> g = OccupancyGrid([0, 0], [4, 2], np.zeros((4, 2), bool), (True, False))
        >>> g.index([4.5, 1.2]), g.index([1.0, 2.5])
        ((0, 1), None)
        """
        q = as_vector(configuration, len(self.shape), name="configuration")
        out = []
        for k, n in enumerate(self.shape):
            t = (q[k] - self.lower[k]) / self.step[k]
            if self.periodic[k]:
                i = math.floor(t) % n
            else:
                if t < 0.0 or t > n:
                    return None
                i = min(math.floor(t), n - 1)
            out.append(i)
        return tuple(out)

    def neighbors(self, index: Sequence[int]) -> Iterator[tuple[int, ...]]:
        """The ``2 d`` face neighbours of a cell, wrapping periodic axes and clipping others.

        Examples
        --------
        >>> g = OccupancyGrid([0], [1], np.zeros(3, bool), (False,))
        >>> list(g.neighbors((0,)))
        [(1,)]
        """
        idx = tuple(int(i) for i in index)
        for k, n in enumerate(self.shape):
            for delta in (-1, 1):
                j = idx[k] + delta
                if self.periodic[k]:
                    j %= n
                elif not 0 <= j < n:
                    continue
                if j == idx[k]:
                    continue
                yield (*idx[:k], j, *idx[k + 1 :])

    def is_free(self, index: Sequence[int]) -> bool:
        """Whether a cell is free.

        Examples
        --------
        >>> OccupancyGrid([0], [1], np.array([True, False]), (False,)).is_free((1,))
        True
        """
        return not bool(self.occupied[tuple(int(i) for i in index)])


def occupancy_grid(
    collides: Callable[[FloatArray], bool],
    lower: ArrayLike,
    upper: ArrayLike,
    shape: Sequence[int],
    *,
    periodic: Sequence[bool] | None = None,
) -> OccupancyGrid:
    """Sample a collision predicate at every cell centre.

    The grid is only as good as the sampling: a cell is marked by its centre,
    so thin obstacles between centres can be missed. For a point robot among
    polygons :func:`polygon_grid` marks cells conservatively instead.

    Parameters
    ----------
    collides : callable
        ``collides(q) -> bool`` for a configuration ``q`` of shape ``(d,)``.
    lower, upper : array_like, shape (d,)
        Bounds of the box.
    shape : sequence of int
        Cells along each axis.
    periodic : sequence of bool, optional
        Which axes wrap around (default none).

    Returns
    -------
    OccupancyGrid

    Examples
    --------
    >>> g = occupancy_grid(lambda q: q[0] > 0.5, [0], [1], [4])
    >>> g.occupied
    array([False, False,  True,  True])
    """
    d = len(shape)
    lo = as_vector(lower, d, name="lower")
    hi = as_vector(upper, d, name="upper")
    per = tuple(periodic) if periodic is not None else (False,) * d
    dims = tuple(_as_cells(n) for n in shape)
    blank = OccupancyGrid(lo, hi, np.zeros(dims, dtype=bool), per)
    centres = blank.centers().reshape(-1, d)
    occ = np.array([bool(collides(q)) for q in centres], dtype=bool).reshape(dims)
    return OccupancyGrid(lo, hi, occ, per)


def _as_cells(n: object) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or int(n) < 1:
        raise ValidationError(f"Expected a positive integer number of cells, got {n!r}")
    return int(n)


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


def polygon_grid(
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    lower: ArrayLike,
    upper: ArrayLike,
    shape: tuple[int, int],
    *,
    conservative: bool = True,
) -> OccupancyGrid:
    """Occupancy grid of a point robot among polygons (or a translating robot's C-obstacles).

    Parameters
    ----------
    obstacles : polygon, sequence of polygons, or shapely geometry
        The (C-space) obstacles.
    lower, upper : array_like, shape (2,)
        The box of the plane covered.
    shape : (int, int)
        Cells along x and y.
    conservative : bool
        If True (default) a cell is occupied when its closed square touches an
        obstacle, so the straight segment between the centres of two
        face-adjacent free cells never meets an obstacle; if False only cell
        centres are tested.

    Returns
    -------
    OccupancyGrid
        Non-periodic, indexed ``[ix, iy]``.

    Examples
    --------
    >>> g = polygon_grid([[1, 1], [2, 1], [2, 2], [1, 2]], [0, 0], [3, 3], (3, 3))
    >>> g.occupied.astype(int)
    array([[1, 1, 1],
           [1, 1, 1],
           [1, 1, 1]])
    >>> polygon_grid([[1, 1], [2, 1], [2, 2], [1, 2]], [0, 0], [3, 3], (3, 3),
    ...              conservative=False).occupied.astype(int)
    array([[0, 0, 0],
           [0, 1, 0],
           [0, 0, 0]])
    """
    geom = obstacle_geometry(obstacles)
    dims = (_as_cells(shape[0]), _as_cells(shape[1]))
    blank = OccupancyGrid(
        as_vector(lower, 2, name="lower"),
        as_vector(upper, 2, name="upper"),
        np.zeros(dims, dtype=bool),
        (False, False),
    )
    c = blank.centers().reshape(-1, 2)
    if conservative:
        h = blank.step / 2
        boxes = shapely.box(c[:, 0] - h[0], c[:, 1] - h[1], c[:, 0] + h[0], c[:, 1] + h[1])
        occ = shapely.intersects(boxes, geom)
    else:
        occ = shapely.intersects_xy(geom, c[:, 0], c[:, 1])
    return OccupancyGrid(
        blank.lower, blank.upper, np.asarray(occ, bool).reshape(dims), (False,) * 2
    )


def two_link_points(
    link_lengths: ArrayLike, joint_angles: ArrayLike, *, base: ArrayLike = (0.0, 0.0)
) -> FloatArray:
    """Return the base, elbow and tip of a planar two-link arm.

    ``theta1`` is the first link's angle from the x axis, ``theta2`` the
    second link's angle relative to the first (figure 4.5).

    Parameters
    ----------
    link_lengths : array_like, shape (2,)
        ``(l1, l2)``, positive.
    joint_angles : array_like, shape (2,) or (n, 2)
        ``(theta1, theta2)`` in radians, one pair or a batch.
    base : array_like, shape (2,)
        Position of the first joint.

    Returns
    -------
    numpy.ndarray, shape (3, 2) or (n, 3, 2)

    Examples
    --------
    >>> two_link_points([1, 1], [np.pi / 2, -np.pi / 2]).round(12) + 0.0
    array([[0., 0.],
           [0., 1.],
           [1., 1.]])
    """
    lengths = as_vector(link_lengths, 2, name="link_lengths")
    for k in range(2):
        as_positive(lengths[k], name=f"link_lengths[{k}]")
    q = as_finite_array(joint_angles, name="joint_angles")
    if q.shape[-1:] != (2,) or q.ndim > 2:
        raise ShapeError(
            f"Expected joint_angles of shape (2,) or (n, 2), got an array of shape {q.shape}"
        )
    b = as_vector(base, 2, name="base")
    qq = q.reshape(-1, 2)
    t1, t12 = qq[:, 0], qq[:, 0] + qq[:, 1]
    elbow = b + lengths[0] * np.stack([np.cos(t1), np.sin(t1)], axis=1)
    tip = elbow + lengths[1] * np.stack([np.cos(t12), np.sin(t12)], axis=1)
    pts = np.stack([np.broadcast_to(b, elbow.shape), elbow, tip], axis=1)
    return pts[0] if q.ndim == 1 else pts


def two_link_cspace(
    link_lengths: ArrayLike,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    shape: tuple[int, int] = (120, 120),
    *,
    base: ArrayLike = (0.0, 0.0),
) -> OccupancyGrid:
    """Sample the C-space of a planar two-link arm on a grid of joint angles (figure 4.5).

    The links are segments; a configuration collides when either link touches
    an obstacle. Both axes cover ``[-pi, pi)`` and are periodic: the C-space
    is a torus, flattened as in the book, and :meth:`OccupancyGrid.neighbors`
    wraps around. Obstacles between sampled angles can be missed; refine
    ``shape`` to check.

    Parameters
    ----------
    link_lengths : array_like, shape (2,)
        ``(l1, l2)``.
    obstacles : polygon, sequence of polygons, or shapely geometry
        Obstacles in the workspace.
    shape : (int, int)
        Samples of ``theta1`` and ``theta2`` (default 120 x 120, 3 degrees).
    base : array_like, shape (2,)
        Position of the first joint.

    Returns
    -------
    OccupancyGrid
        Indexed ``[i1, i2]``, both axes periodic.

    References
    ----------
    Mason 2001, section 4.1, example 5, figure 4.5; exercise 4.6.

    Examples
    --------
    >>> g = two_link_cspace([1, 1], [[1.5, -0.25], [2.5, -0.25], [2.5, 0.25], [1.5, 0.25]],
    ...                     (36, 36))
    >>> g.periodic, g.is_free(g.index([0.0, 0.0])), g.is_free(g.index([np.pi / 2, 0.0]))
    ((True, True), False, True)
    """
    geom = obstacle_geometry(obstacles)
    dims = (_as_cells(shape[0]), _as_cells(shape[1]))
    pi = np.full(2, np.pi)
    blank = OccupancyGrid(-pi, pi, np.zeros(dims, bool), (True, True))
    q = blank.centers().reshape(-1, 2)
    pts = two_link_points(link_lengths, q, base=base)
    lines = shapely.linestrings(pts)
    occ = np.asarray(shapely.intersects(lines, geom), dtype=bool).reshape(dims)
    return OccupancyGrid(blank.lower, blank.upper, occ, (True, True))


def free_components(grid: OccupancyGrid) -> tuple[int, IntArray]:
    """Label the connected components of the free cells (face neighbours, wrapping periodic axes).

    Parameters
    ----------
    grid : OccupancyGrid

    Returns
    -------
    count : int
        Number of free components.
    labels : numpy.ndarray of int, shape ``grid.shape``
        ``-1`` on occupied cells, otherwise the component number ``0 .. count-1``.

    References
    ----------
    Mason 2001, exercise 4.6 (components of the free space on the torus).

    Examples
    --------
    A wall across a periodic axis does not disconnect it; a second wall does:

    >>> occ = np.zeros((6, 1), bool); occ[2] = True
    >>> free_components(OccupancyGrid([0, 0], [6, 1], occ, (True, False)))[0]
    1
    >>> occ[5] = True
    >>> free_components(OccupancyGrid([0, 0], [6, 1], occ, (True, False)))[0]
    2
    """
    labels = np.full(grid.shape, -1, dtype=np.int64)
    count = 0
    for start in zip(*np.nonzero(~grid.occupied), strict=True):
        s = tuple(int(i) for i in start)
        if labels[s] >= 0:
            continue
        labels[s] = count
        stack = [s]
        while stack:
            cell = stack.pop()
            for nb in grid.neighbors(cell):
                if labels[nb] < 0 and not grid.occupied[nb]:
                    labels[nb] = count
                    stack.append(nb)
        count += 1
    return count, labels
