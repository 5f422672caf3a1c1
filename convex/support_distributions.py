"""Support distributions of a planar slider (Mason 2001, section 6.6).

A slider resting on a plane presses on it with normal forces ``N_i`` at support
points ``r_i``; with one friction coefficient ``mu`` these determine the
frictional load of every motion (:mod:`mechmanip.convex.limit_surface_map`).
Discrete supports, the barbell of figure 6.14, quadrature of a pressure over a
polygon (:class:`mechmanip.geometry.Polygon`) and a ring (the dinner plate of
exercise 6.8), and the centre of friction (definition 6.1).

Examples
--------
>>> from mechmanip.convex.support_distributions import center_of_friction, point_supports
>>> center_of_friction(point_supports([[0, 0], [2, 0]], [1.0, 1.0], 0.5))
array([1., 0.])
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Polygon, cross2
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_friction, as_positive, as_vector, frozen_copy

__all__ = [
    "SupportDistribution",
    "barbell",
    "center_of_friction",
    "point_supports",
    "polygon_support",
    "ring_support",
]


@dataclass(frozen=True, slots=True, eq=False)
class SupportDistribution(ArrayValue):
    """Normal forces at support points, with one friction coefficient (section 6.6).

    Attributes
    ----------
    points : numpy.ndarray, shape (n, 2)
        Support points in the slider's frame (the frame of twists and loads).
    forces : numpy.ndarray, shape (n,)
        Normal force at each point, ``>= 0``, not all zero.
    mu : float
        Coefficient of friction between slider and support.
    continuous : bool
        True when the points are quadrature nodes of a continuous distribution.

    Examples
    --------
    >>> s = SupportDistribution([[0.0, 0.0], [2.0, 0.0]], [1.0, 3.0], 0.5)
    >>> s.total_force, s.radii
    (4.0, array([0.5, 1.5]))
    """

    points: FloatArray
    forces: FloatArray
    mu: float
    continuous: bool = False

    def __post_init__(self) -> None:
        pts = as_finite_array(self.points, name="support points", shape=(None, 2))
        frc = as_finite_array(self.forces, name="support forces", shape=(None,))
        if pts.shape[0] == 0:
            raise ShapeError("Expected at least one support point, got none")
        if frc.shape[0] != pts.shape[0]:
            raise ShapeError(
                f"Expected one support force per point ({pts.shape[0]}), got {frc.shape[0]}"
            )
        if np.any(frc < 0.0):
            raise ValidationError(
                f"Expected non-negative support forces, got minimum {float(frc.min())!r}"
            )
        if not np.any(frc > 0.0):
            raise ValidationError("Expected a positive total support force, got all zero")
        object.__setattr__(self, "points", frozen_copy(pts))
        object.__setattr__(self, "forces", frozen_copy(frc))
        object.__setattr__(self, "mu", as_friction(self.mu))
        object.__setattr__(self, "continuous", bool(self.continuous))

    @property
    def total_force(self) -> float:
        """Total normal force ``f0 = sum N_i`` (eq. 6.17)."""
        return float(self.forces.sum())

    @property
    def radii(self) -> FloatArray:
        """Per-support maximum friction force ``mu N_i`` (the limit-curve radii)."""
        return np.asarray(self.mu * self.forces, dtype=np.float64)

    def transformed(self, rotation: float, translation: ArrayLike) -> SupportDistribution:
        """Return the distribution rotated by ``rotation`` then translated.

        Examples
        --------
        >>> s = point_supports([[1.0, 0.0]], [1.0], 0.5).transformed(math.pi / 2, [0, 1])
        >>> np.round(s.points, 12)
        array([[0., 2.]])
        """
        t = as_vector(translation, 2, name="translation")
        c, s = math.cos(rotation), math.sin(rotation)
        rot = np.array([[c, -s], [s, c]])
        return SupportDistribution(self.points @ rot.T + t, self.forces, self.mu, self.continuous)


def point_supports(points: ArrayLike, forces: ArrayLike, mu: float) -> SupportDistribution:
    """Discrete point supports (the general discrete case of section 6.6).

    Parameters
    ----------
    points : array_like, shape (n, 2)
    forces : array_like, shape (n,)
        Normal forces ``N_i >= 0``.
    mu : float

    Returns
    -------
    SupportDistribution

    Examples
    --------
    >>> point_supports([[0, 0]], [2.0], 0.25).radii
    array([0.5])
    """
    return SupportDistribution(
        as_finite_array(points, name="support points", shape=(None, 2)),
        as_finite_array(forces, name="support forces", shape=(None,)),
        mu,
    )


def barbell(
    total_force: float = 2.0, mu: float = 1.0, *, half_length: float = 1.0, axis: str = "y"
) -> SupportDistribution:
    """The barbell of figure 6.14: the weight split evenly over two supports.

    The book's construction (``LS_a`` in the plane ``n - fx = 0``) puts the
    supports at ``(0, -1)`` and ``(0, 1)``; ``axis="x"`` places them at
    ``(-1, 0)`` and ``(1, 0)`` instead.

    Parameters
    ----------
    total_force : float
        Weight (exercise 6.7: 2 N).
    mu : float
        Friction coefficient (exercise 6.7: 1).
    half_length : float
        Distance of each support from the origin.
    axis : {"y", "x"}

    Examples
    --------
    >>> barbell().points
    array([[ 0., -1.],
           [ 0.,  1.]])
    """
    w = as_positive(total_force, name="total_force")
    h = as_positive(half_length, name="half_length")
    if axis == "y":
        pts = np.array([[0.0, -h], [0.0, h]])
    elif axis == "x":
        pts = np.array([[-h, 0.0], [h, 0.0]])
    else:
        raise ValidationError(f"Expected axis 'x' or 'y', got {axis!r}")
    return point_supports(pts, [w / 2.0, w / 2.0], mu)


def _triangulate(poly: Polygon) -> list[FloatArray]:
    """Ear-clipping triangulation of a simple polygon (counter-clockwise, as the model keeps it)."""
    v = poly.vertices
    idx = list(range(v.shape[0]))
    tris: list[FloatArray] = []
    guard = 0
    while len(idx) > 3 and guard < 10 * v.shape[0] ** 2:
        guard += 1
        for k in range(len(idx)):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = v[i0], v[i1], v[i2]
            if float(cross2(b - a, c - a)) <= 0.0:
                continue
            others = v[[j for j in idx if j not in (i0, i1, i2)]]
            inside = (
                (cross2(b - a, others - a) >= 0)
                & (cross2(c - b, others - b) >= 0)
                & (cross2(a - c, others - c) >= 0)
            )
            if not np.any(inside):
                tris.append(np.array([a, b, c]))
                idx.pop(k)
                break
        else:
            raise ValidationError("Expected a simple polygon, got a self-intersecting one")
    tris.append(v[idx])
    return tris


def polygon_support(
    vertices: Polygon | ArrayLike,
    total_force: float,
    mu: float,
    *,
    subdivisions: int = 6,
    pressure: Callable[[FloatArray], FloatArray] | None = None,
) -> SupportDistribution:
    """A pressure distribution over a simple polygon, by quadrature.

    The polygon is triangulated (ear clipping) and every triangle cut into
    ``subdivisions**2`` similar triangles; each carries its area times the
    pressure at its centroid. A uniform pressure (``pressure=None``) puts the
    centre of friction exactly at the polygon's centroid.

    Parameters
    ----------
    vertices : Polygon or array_like, shape (m, 2)
        A simple polygon (:class:`mechmanip.geometry.Polygon`, or its vertices
        in either orientation).
    total_force : float
        Total normal force (the forces are scaled to this sum).
    mu : float
    subdivisions : int
    pressure : callable, optional
        Maps points ``(k, 2)`` to non-negative pressures ``(k,)``.

    Examples
    --------
    >>> s = polygon_support([[0, 0], [2, 0], [2, 2], [0, 2]], 1.0, 0.5, subdivisions=2)
    >>> s.points.shape, np.round(center_of_friction(s), 12)
    ((8, 2), array([1., 1.]))
    """
    poly = vertices if isinstance(vertices, Polygon) else Polygon(vertices)
    w = as_positive(total_force, name="total_force")
    m = int(subdivisions)
    if m < 1:
        raise ValidationError(f"Expected subdivisions >= 1, got {subdivisions!r}")
    nodes: list[FloatArray] = []
    weights: list[float] = []
    for tri in _triangulate(poly):
        a, b, c = tri
        e1, e2 = (b - a) / m, (c - a) / m
        sub_area = 0.5 * abs(float(cross2(e1, e2)))
        for i in range(m):
            for j in range(m - i):
                base = a + i * e1 + j * e2
                nodes.append(base + (e1 + e2) / 3.0)
                weights.append(sub_area)
                if i + j < m - 1:
                    nodes.append(base + 2.0 * (e1 + e2) / 3.0)
                    weights.append(sub_area)
    pts = np.array(nodes)
    wts = np.array(weights)
    if pressure is not None:
        pr = as_finite_array(pressure(pts), name="pressure values", shape=(pts.shape[0],))
        wts = wts * pr
    if np.any(wts < 0) or not np.any(wts > 0):
        raise ValidationError("Expected a non-negative pressure with positive total")
    return SupportDistribution(pts, wts * (w / wts.sum()), mu, continuous=True)


def ring_support(
    radius: float,
    total_force: float,
    mu: float,
    *,
    center: ArrayLike = (0.0, 0.0),
    nodes: int = 256,
) -> SupportDistribution:
    """A uniform ring of support (exercise 6.8, the dinner plate), by the midpoint rule.

    Examples
    --------
    >>> s = ring_support(1.0, 1.0, 0.25, nodes=8)
    >>> s.points.shape, round(s.total_force, 12)
    ((8, 2), 1.0)
    """
    r = as_positive(radius, name="radius")
    w = as_positive(total_force, name="total_force")
    c = as_vector(center, 2, name="center")
    n = int(nodes)
    if n < 3:
        raise ValidationError(f"Expected at least 3 ring nodes, got {nodes!r}")
    t = (np.arange(n) + 0.5) * (2.0 * math.pi / n)
    pts = c + r * np.stack([np.cos(t), np.sin(t)], axis=1)
    return SupportDistribution(pts, np.full(n, w / n), mu, continuous=True)


def center_of_friction(support: SupportDistribution) -> FloatArray:
    """The centre of friction: the centroid of the support distribution (definition 6.1).

    Examples
    --------
    >>> center_of_friction(point_supports([[0, 0], [3, 0]], [2.0, 1.0], 0.5))
    array([1., 0.])
    """
    return np.asarray(support.forces @ support.points / support.total_force, dtype=np.float64)
