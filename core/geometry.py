"""Shapes of the model: polygons, discs, boxes, spheres and point sets, with their mass properties.

Every engine that needs a body's outline, area, centroid, inertia or contact
features takes them from here: the simulator (contact points and faces), the
contact-mode analysis and tray tilting (polygon mass properties), pushing (the
slider's outline), scene files, and the symbolic engine's exact inertia
integrals (which these numbers are tested against).

Conventions
-----------
* Polygon vertices are counter-clockwise; a clockwise list is reversed on
  construction (``Polygon(..., orient=False)`` refuses it instead).
* Inertia is about the centroid, for uniform density and the given mass:
  planar shapes return the polar moment ``J`` (a float), spatial shapes the
  3 x 3 matrix in the shape's axes.
* Faces are the flat pieces of boundary another body's point can touch:
  :class:`Faces` holds the outward unit normal ``n``, the offset ``c`` of the
  plane ``n . x = c`` (the shape on ``n . x <= c``), the tangent ``t`` (planar:
  ``(-ny, nx)``; spatial: ``t1``, with ``t2 = n x t1``) and the coordinate
  range of the face along each tangent.

Examples
--------
>>> sq = Polygon.rectangle(2.0, 2.0)
>>> sq.area, sq.centroid, sq.inertia(mass=6.0)
(4.0, array([0., 0.]), 4.0)
>>> Box([1.0, 2.0, 3.0]).inertia(mass=12.0).diagonal()
array([13., 10.,  5.])
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip._values import ArrayValue, array_protocol
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "Box",
    "Disc",
    "Faces",
    "PointSet",
    "Polygon",
    "Shape",
    "Sphere",
    "cross2",
    "perp",
    "polygon_area",
]


def cross2(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """The planar cross product ``a_x b_y - a_y b_x``, over the last axis (broadcasts).

    Examples
    --------
    >>> float(cross2([1.0, 0.0], [0.0, 1.0]))
    1.0
    >>> cross2([[1.0, 0.0], [0.0, 1.0]], [1.0, 1.0])
    array([ 1., -1.])
    """
    aa = np.asarray(a, dtype=np.float64)
    bb = np.asarray(b, dtype=np.float64)
    if aa.shape[-1:] != (2,) or bb.shape[-1:] != (2,):
        raise ShapeError(f"Expected planar vectors (..., 2), got {aa.shape} and {bb.shape}")
    return np.asarray(aa[..., 0] * bb[..., 1] - aa[..., 1] * bb[..., 0])


def perp(v: ArrayLike) -> FloatArray:
    """``v`` rotated by +90 degrees: ``(-v_y, v_x)``, over the last axis.

    Examples
    --------
    >>> perp([1.0, 0.0])
    array([0., 1.])
    """
    vv = np.asarray(v, dtype=np.float64)
    if vv.shape[-1:] != (2,):
        raise ShapeError(f"Expected planar vectors (..., 2), got shape {vv.shape}")
    return np.stack([-vv[..., 1], vv[..., 0]], axis=-1) + 0.0


def polygon_area(vertices: ArrayLike) -> float:
    """Signed area of a closed polygon (shoelace formula): positive when counter-clockwise.

    Examples
    --------
    >>> polygon_area([[0, 0], [1, 0], [0, 1]])
    0.5
    >>> polygon_area([[0, 0], [0, 1], [1, 0]])
    -0.5
    """
    v = as_finite_array(vertices, name="vertices", shape=(None, 2))
    if v.shape[0] == 0:
        return 0.0
    p = v - v[0]  # about the first vertex: no cancellation far from the origin
    return 0.5 * float(np.sum(cross2(p, np.roll(p, -1, axis=0))))


@dataclass(frozen=True, slots=True, eq=False)
class Faces(ArrayValue):
    """Flat faces of a shape's boundary (body frame).

    Attributes
    ----------
    normal : numpy.ndarray, shape (f, d)
        Outward unit normals.
    offset : numpy.ndarray, shape (f,)
        ``c`` of the plane ``n . x = c``; the shape lies on ``n . x <= c``.
    tangent : numpy.ndarray, shape (f, d)
        Planar: ``(-ny, nx)``. Spatial: ``t1`` (unit, normal to ``n``); ``t2 = n x t1``.
    lower, upper : numpy.ndarray, shape (f, d - 1)
        The face's coordinate range along each tangent.

    Examples
    --------
    >>> Polygon.rectangle(2.0, 1.0).faces().offset
    array([0.5, 1. , 0.5, 1. ])
    """

    normal: FloatArray
    offset: FloatArray
    tangent: FloatArray
    lower: FloatArray
    upper: FloatArray

    def __post_init__(self) -> None:
        n = as_finite_array(self.normal, name="normal", shape=(None, None))
        f, d = n.shape
        if d not in (2, 3):
            raise ShapeError(f"Expected face normals of shape (f, 2) or (f, 3), got {n.shape}")
        object.__setattr__(self, "normal", frozen_copy(n))
        object.__setattr__(
            self, "offset", frozen_copy(as_finite_array(self.offset, name="offset", shape=(f,)))
        )
        object.__setattr__(
            self,
            "tangent",
            frozen_copy(as_finite_array(self.tangent, name="tangent", shape=(f, d))),
        )
        for name in ("lower", "upper"):
            arr = as_finite_array(getattr(self, name), name=name, shape=(f, d - 1))
            object.__setattr__(self, name, frozen_copy(arr))

    @property
    def count(self) -> int:
        """Number of faces."""
        return int(self.offset.shape[0])

    @property
    def dim(self) -> int:
        """2 (edges of a polygon) or 3 (rectangles of a box)."""
        return int(self.normal.shape[1])

    @classmethod
    def empty(cls, dim: int) -> Faces:
        """No faces (discs, spheres, point sets).

        Examples
        --------
        >>> Faces.empty(3).count
        0
        """
        if dim not in (2, 3):
            raise ValidationError(f"Expected dim 2 or 3, got {dim!r}")
        return cls(
            np.zeros((0, dim)),
            np.zeros(0),
            np.zeros((0, dim)),
            np.zeros((0, dim - 1)),
            np.zeros((0, dim - 1)),
        )


@dataclass(frozen=True, slots=True, eq=False, init=False)
class Polygon(ArrayValue):
    """A simple polygon (convex or not), counter-clockwise.

    Parameters
    ----------
    vertices : array_like, shape (k, 2), k >= 3
    orient : bool
        Reverse a clockwise list (default). With ``False``, a clockwise list is
        refused.

    Raises
    ------
    ShapeError
        Fewer than 3 vertices, zero area, repeated consecutive vertices, or
        self-intersecting edges.

    Examples
    --------
    >>> tri = Polygon([[0, 0], [0, 3], [3, 0]])  # clockwise: reversed
    >>> tri.vertices[0], tri.area, tri.is_convex
    (array([3., 0.]), 4.5, True)
    """

    vertices: FloatArray

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        """The vertices, so that every function taking a vertex array takes a Polygon.

        Examples
        --------
        >>> np.asarray(Polygon.rectangle(2.0, 2.0)).shape
        (4, 2)
        """
        return array_protocol(self.vertices, dtype, copy)

    def __init__(self, vertices: ArrayLike, *, orient: bool = True) -> None:
        v = as_finite_array(vertices, name="vertices", shape=(None, 2))
        if v.shape[0] < 3:
            raise ShapeError(f"Expected a polygon of at least 3 vertices, got {v.shape[0]}")
        size = float(np.ptp(v, axis=0).max())  # the polygon's own scale, frame-free
        edges = np.roll(v, -1, axis=0) - v
        if size == 0.0 or np.any(np.linalg.norm(edges, axis=1) <= GEOMETRY_ATOL * size):
            raise ShapeError(
                "Expected distinct consecutive polygon vertices, got a zero-length edge"
            )
        area = polygon_area(v)
        if abs(area) <= GEOMETRY_ATOL * size * size:
            raise ShapeError(f"Expected a polygon of non-zero area, got {area!r}")
        if area < 0.0:
            if not orient:
                raise ShapeError("Expected counter-clockwise polygon vertices")
            v = v[::-1].copy()
        import shapely

        if not shapely.Polygon((v - v[0]) / size).is_valid:
            raise ShapeError("Expected a simple polygon (its edges cross)")
        object.__setattr__(self, "vertices", frozen_copy(v))

    @classmethod
    def rectangle(cls, width: float, height: float, center: ArrayLike = (0.0, 0.0)) -> Polygon:
        """The axis-aligned ``width x height`` rectangle about ``center``.

        Examples
        --------
        >>> Polygon.rectangle(4.0, 2.0).vertices[0]
        array([-2., -1.])
        """
        w = as_positive(width, name="width") / 2
        h = as_positive(height, name="height") / 2
        c = as_vector(center, 2, name="center")
        return cls(np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) + c)

    @classmethod
    def regular(cls, sides: int, radius: float, center: ArrayLike = (0.0, 0.0)) -> Polygon:
        """A regular polygon with ``sides`` vertices on the circle of ``radius``, one on +x.

        Examples
        --------
        >>> round(Polygon.regular(4, 1.0).area, 12)
        2.0
        """
        if isinstance(sides, bool) or not isinstance(sides, int | np.integer) or sides < 3:
            raise ValidationError(f"Expected an integer number of sides >= 3, got {sides!r}")
        r = as_positive(radius, name="radius")
        t = 2 * np.pi * np.arange(int(sides)) / int(sides)
        return cls(r * np.stack([np.cos(t), np.sin(t)], axis=1) + as_vector(center, 2))

    @property
    def dim(self) -> int:
        """2."""
        return 2

    @property
    def area(self) -> float:
        """Area (positive)."""
        return polygon_area(self.vertices)

    @property
    def measure(self) -> float:
        """Area (the shape protocol's size measure)."""
        return self.area

    @property
    def centroid(self) -> FloatArray:
        """Area centroid ``(1/6A) sum (p_i + p_{i+1}) (p_i x p_{i+1})``."""
        v = self.vertices
        # about the first vertex, for accuracy far from the origin
        p = v - v[0]
        q = np.roll(p, -1, axis=0)
        c = cross2(p, q)
        centroid = ((p + q) * c[:, None]).sum(axis=0) / (3.0 * c.sum())
        return np.asarray(centroid + v[0])

    def second_moment(self) -> float:
        """Polar second moment of area about the centroid, ``integral |x - c|^2 dA``.

        Examples
        --------
        >>> Polygon.rectangle(2.0, 2.0).second_moment()  # (4 / 12) (4 + 4)
        2.6666666666666665
        """
        p = self.vertices - self.centroid
        q = np.roll(p, -1, axis=0)
        c = cross2(p, q)
        return float(np.sum(c * ((p * p).sum(1) + (p * q).sum(1) + (q * q).sum(1))) / 12.0)

    def inertia(self, mass: float) -> float:
        """Moment of inertia about the centroid for uniform density and ``mass``.

        Examples
        --------
        >>> Polygon.rectangle(2.0, 1.0).inertia(mass=12.0)  # m (w^2 + h^2) / 12
        5.0
        """
        return as_positive(mass, name="mass") * self.second_moment() / self.area

    @property
    def is_convex(self) -> bool:
        """Whether every turn is a left turn (collinear vertices allowed)."""
        return self.convexity(strict=False)

    def convexity(self, *, strict: bool, atol: float = GEOMETRY_ATOL) -> bool:
        """Whether every turn is a left turn; ``strict`` refuses collinear vertices.

        Each turn ``e_i x e_{i+1}`` is compared with ``atol |e_i| |e_{i+1}|``, so
        the test is the same at every scale.

        Examples
        --------
        >>> square = Polygon([[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]])
        >>> square.convexity(strict=False), square.convexity(strict=True)
        (True, False)
        """
        p = self.vertices
        e = np.roll(p, -1, axis=0) - p
        f = np.roll(e, -1, axis=0)
        turns = cross2(e, f)
        size = np.linalg.norm(e, axis=1) * np.linalg.norm(f, axis=1)
        if strict:
            return bool(np.all(turns > atol * size))
        return bool(np.all(turns >= -atol * size))

    @property
    def edges(self) -> FloatArray:
        """Edge vectors ``p_{i+1} - p_i``, shape (k, 2)."""
        return np.asarray(np.roll(self.vertices, -1, axis=0) - self.vertices)

    @property
    def outward_normals(self) -> FloatArray:
        """Unit outward normal of each edge (the edge rotated by -90 degrees), shape (k, 2)."""
        e = self.edges
        n = np.stack([e[:, 1], -e[:, 0]], axis=1)
        return np.asarray(n / np.linalg.norm(n, axis=1, keepdims=True)) + 0.0

    @property
    def contact_points(self) -> FloatArray:
        """The vertices: where a polygon touches a face first."""
        return self.vertices

    @property
    def radius(self) -> float:
        """0: the boundary passes through the contact points."""
        return 0.0

    def faces(self) -> Faces:
        """Each edge as a face (outward normal, offset, tangent ``(-ny, nx)``, range).

        Examples
        --------
        >>> f = Polygon.rectangle(2.0, 2.0).faces()
        >>> f.normal[0], f.lower[0], f.upper[0]
        (array([ 0., -1.]), array([-1.]), array([1.]))
        """
        n = self.outward_normals
        t = perp(n)
        a = self.vertices
        b = np.roll(a, -1, axis=0)
        offset = (n * a).sum(axis=1)
        sa, sb = (t * a).sum(axis=1), (t * b).sum(axis=1)
        lower = np.minimum(sa, sb)[:, None]
        upper = np.maximum(sa, sb)[:, None]
        return Faces(n, offset, t, lower, upper)

    def contains(self, points: ArrayLike, *, atol: float = GEOMETRY_ATOL) -> FloatArray:
        """Whether each point is inside or on the boundary (within ``atol`` times the size).

        Returns
        -------
        numpy.ndarray of bool, shape (m,)

        Examples
        --------
        >>> Polygon.rectangle(2.0, 2.0).contains([[0, 0], [1, 1], [2, 0]])
        array([ True,  True, False])
        """
        import shapely

        pts = as_finite_array(points, name="points", shape=(None, 2))
        size = math.sqrt(self.area)
        region = shapely.Polygon(self.vertices).buffer(atol * size)
        return np.asarray(shapely.covers(region, shapely.points(pts)))

    def transformed(self, rotation: float = 0.0, translation: ArrayLike = (0.0, 0.0)) -> Polygon:
        """The polygon rotated by ``rotation`` about the origin, then translated.

        Examples
        --------
        >>> Polygon.rectangle(2.0, 2.0).transformed(0.0, [1.0, 0.0]).centroid
        array([1., 0.])
        """
        theta = float(rotation)
        if not math.isfinite(theta):
            raise ValidationError(f"Expected a finite rotation angle, got {rotation!r}")
        c, s = math.cos(theta), math.sin(theta)
        r = np.array([[c, -s], [s, c]])
        return Polygon(self.vertices @ r.T + as_vector(translation, 2, name="translation"))

    def clip(self, normal: ArrayLike, offset: float) -> Polygon | None:
        """The part of the polygon on ``normal . x <= offset`` (``None`` when empty or flat).

        Convex polygons are clipped by Sutherland-Hodgman; others through shapely
        (the largest piece is returned).

        Examples
        --------
        >>> Polygon.rectangle(2.0, 2.0).clip([1.0, 0.0], 0.0).area
        2.0
        """
        n = as_vector(normal, 2, name="normal")
        c = float(offset)
        if not math.isfinite(c) or not np.any(n):
            raise ValidationError("Expected a non-zero normal and a finite offset")
        if self.is_convex:
            out: list[FloatArray] = []
            v = self.vertices
            d = v @ n - c
            for i in range(v.shape[0]):
                j = (i + 1) % v.shape[0]
                if d[i] <= 0.0:
                    out.append(v[i])
                if (d[i] < 0.0 < d[j]) or (d[j] < 0.0 < d[i]):
                    t = d[i] / (d[i] - d[j])
                    out.append(v[i] + t * (v[j] - v[i]))
            pts = np.array(out) if out else np.zeros((0, 2))
        else:
            import shapely

            big = 4.0 * float(np.abs(self.vertices).max()) + 4.0 * abs(c) + 1.0
            t = np.array([-n[1], n[0]]) / np.linalg.norm(n)
            nn = n / np.linalg.norm(n)
            base = nn * c / np.linalg.norm(n)
            half = shapely.Polygon(
                [
                    base + big * t,
                    base - big * t,
                    base - big * t - big * nn,
                    base + big * t - big * nn,
                ]
            )
            piece = shapely.Polygon(self.vertices).intersection(half)
            if piece.is_empty:
                return None
            if piece.geom_type != "Polygon":
                piece = max(piece.geoms, key=lambda g: g.area)
            pts = np.asarray(piece.exterior.coords)[:-1]
        if pts.shape[0] >= 2:
            # a cut through a vertex yields that vertex twice: keep one copy
            step = np.linalg.norm(pts - np.roll(pts, 1, axis=0), axis=1)
            size = max(float(np.abs(pts).max()), 1.0)
            pts = pts[step > GEOMETRY_ATOL * size]
        try:
            return Polygon(pts) if pts.shape[0] >= 3 else None
        except ShapeError:
            return None

    def support(self, direction: ArrayLike) -> FloatArray:
        """The vertex farthest along ``direction``.

        Examples
        --------
        >>> Polygon.rectangle(2.0, 2.0).support([1.0, 1.0])
        array([1., 1.])
        """
        d = as_vector(direction, 2, name="direction")
        return np.asarray(self.vertices[int(np.argmax(self.vertices @ d))])


@dataclass(frozen=True, slots=True, eq=False, init=False)
class Disc(ArrayValue):
    """A disc of ``radius`` about ``center``.

    Examples
    --------
    >>> Disc(0.5).inertia(mass=2.0)
    0.25
    """

    radius: float
    center: FloatArray

    def __init__(self, radius: float, center: ArrayLike = (0.0, 0.0)) -> None:
        object.__setattr__(self, "radius", as_positive(radius, name="radius"))
        object.__setattr__(self, "center", frozen_copy(as_vector(center, 2, name="center")))

    @property
    def dim(self) -> int:
        """2."""
        return 2

    @property
    def area(self) -> float:
        """``pi r^2``."""
        return math.pi * self.radius**2

    @property
    def measure(self) -> float:
        """Area."""
        return self.area

    @property
    def centroid(self) -> FloatArray:
        """The centre."""
        return self.center

    def inertia(self, mass: float) -> float:
        """``m r^2 / 2`` about the centre."""
        return 0.5 * as_positive(mass, name="mass") * self.radius**2

    @property
    def contact_points(self) -> FloatArray:
        """The centre; the boundary is ``radius`` beyond it."""
        return self.center.reshape(1, 2)

    def faces(self) -> Faces:
        """No flat faces."""
        return Faces.empty(2)


@dataclass(frozen=True, slots=True, eq=False, init=False)
class Box(ArrayValue):
    """A rectangular box with side lengths ``size`` about ``center``, axis-aligned.

    Examples
    --------
    >>> Box([2.0, 2.0, 2.0]).volume
    8.0
    """

    size: FloatArray
    center: FloatArray

    def __init__(self, size: ArrayLike, center: ArrayLike = (0.0, 0.0, 0.0)) -> None:
        s = as_vector(size, 3, name="size")
        for value in s:
            as_positive(float(value), name="size")
        object.__setattr__(self, "size", frozen_copy(s))
        object.__setattr__(self, "center", frozen_copy(as_vector(center, 3, name="center")))

    @property
    def dim(self) -> int:
        """3."""
        return 3

    @property
    def volume(self) -> float:
        """``a b c``."""
        return float(np.prod(self.size))

    @property
    def measure(self) -> float:
        """Volume."""
        return self.volume

    @property
    def centroid(self) -> FloatArray:
        """The centre."""
        return self.center

    def inertia(self, mass: float) -> FloatArray:
        """``m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2)`` about the centre."""
        m = as_positive(mass, name="mass")
        a, b, c = self.size
        return np.diag(
            [m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12]
        )

    @property
    def contact_points(self) -> FloatArray:
        """The eight corners."""
        h = self.size / 2
        signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
        return np.asarray(signs * h + self.center)

    @property
    def radius(self) -> float:
        """0: corners are on the boundary."""
        return 0.0

    def faces(self) -> Faces:
        """The six rectangles (normal ``+-e_k``, ``t1 = e_{k+1}``, ranges along t1 and t2).

        Examples
        --------
        >>> Box([2.0, 4.0, 6.0]).faces().offset
        array([1., 1., 2., 2., 3., 3.])
        """
        half = self.size / 2
        normals, offsets, tangents, lower, upper = [], [], [], [], []
        for k in range(3):
            for sign in (1.0, -1.0):
                n, t1 = np.zeros(3), np.zeros(3)
                n[k], t1[(k + 1) % 3] = sign, 1.0
                t2 = np.cross(n, t1)
                h = np.array([half[(k + 1) % 3], half[int(np.argmax(np.abs(t2)))]])
                c1, c2 = float(self.center @ t1), float(self.center @ t2)
                normals.append(n)
                offsets.append(half[k] + float(self.center @ n))
                tangents.append(t1)
                lower.append([c1 - h[0], c2 - h[1]])
                upper.append([c1 + h[0], c2 + h[1]])
        return Faces(
            np.array(normals),
            np.array(offsets),
            np.array(tangents),
            np.array(lower),
            np.array(upper),
        )


@dataclass(frozen=True, slots=True, eq=False, init=False)
class Sphere(ArrayValue):
    """A ball of ``radius`` about ``center``.

    Examples
    --------
    >>> Sphere(1.0).inertia(mass=5.0).diagonal()
    array([2., 2., 2.])
    """

    radius: float
    center: FloatArray

    def __init__(self, radius: float, center: ArrayLike = (0.0, 0.0, 0.0)) -> None:
        object.__setattr__(self, "radius", as_positive(radius, name="radius"))
        object.__setattr__(self, "center", frozen_copy(as_vector(center, 3, name="center")))

    @property
    def dim(self) -> int:
        """3."""
        return 3

    @property
    def volume(self) -> float:
        """``4/3 pi r^3``."""
        return 4.0 / 3.0 * math.pi * self.radius**3

    @property
    def measure(self) -> float:
        """Volume."""
        return self.volume

    @property
    def centroid(self) -> FloatArray:
        """The centre."""
        return self.center

    def inertia(self, mass: float) -> FloatArray:
        """``2/5 m r^2`` on the diagonal."""
        return np.asarray(0.4 * as_positive(mass, name="mass") * self.radius**2 * np.eye(3))

    @property
    def contact_points(self) -> FloatArray:
        """The centre; the boundary is ``radius`` beyond it."""
        return self.center.reshape(1, 3)

    def faces(self) -> Faces:
        """No flat faces."""
        return Faces.empty(3)


@dataclass(frozen=True, slots=True, eq=False, init=False)
class PointSet(ArrayValue):
    """Contact points (planar or spatial), a surface offset ``radius`` and optional faces.

    A point set has no area or volume of its own: bodies made of one take
    their inertia explicitly (point masses, hand-built contact geometry).

    Examples
    --------
    >>> PointSet([[0, 0], [1, 0]]).contact_points.shape
    (2, 2)
    """

    points: FloatArray
    radius: float
    face_set: Faces

    def __init__(self, points: ArrayLike, radius: float = 0.0, faces: Faces | None = None) -> None:
        pts = as_finite_array(points, name="points", shape=(None, None))
        if pts.shape[0] == 0 or pts.shape[1] not in (2, 3):
            raise ShapeError(f"Expected points of shape (k, 2) or (k, 3), got {pts.shape}")
        if faces is None:
            faces = Faces.empty(pts.shape[1])
        if not isinstance(faces, Faces) or faces.dim != pts.shape[1]:
            raise ShapeError(f"Expected Faces of dimension {pts.shape[1]} for these points")
        object.__setattr__(self, "points", frozen_copy(pts))
        object.__setattr__(self, "radius", as_positive(radius, name="radius", allow_zero=True))
        object.__setattr__(self, "face_set", faces)

    @property
    def dim(self) -> int:
        """2 or 3."""
        return int(self.points.shape[1])

    @property
    def measure(self) -> float:
        """0 (points have no area or volume)."""
        return 0.0

    @property
    def centroid(self) -> FloatArray:
        """The mean of the points."""
        return np.asarray(self.points.mean(axis=0))

    @property
    def contact_points(self) -> FloatArray:
        """The points."""
        return self.points

    def faces(self) -> Faces:
        """The faces given (none by default)."""
        return self.face_set


#: The shapes of the model.
Shape = Polygon | Disc | Box | Sphere | PointSet
