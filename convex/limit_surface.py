"""Planar sliding and limit surfaces (Mason 2001, section 6.6).

A slider resting on a plane with a *support distribution* (normal forces
``N_i`` at points ``r_i``, uniform friction coefficient ``mu``) moving with the
planar twist ``q = (vx, vy, omega)`` (velocity of the body point at the origin,
then angular velocity) applies to the support the *frictional load*

    p(q) = sum_i mu N_i J_i^T v_i / |v_i|,   v_i = J_i q = (vx - omega y_i, vy + omega x_i),

with ``J_i^T f = (fx, fy, x_i fy - y_i fx)`` (eq. 6.13-6.14 and 6.24-6.25 with
the book's sign change for loads; the force of friction *on the slider* is
``-p``). A support at rest (``v_i = 0``, rotation about that point) may carry
any force of magnitude up to ``mu N_i``: the load is then a set, a flat facet
of the limit surface.

The *limit surface* bounds the set ``LS = sum_i {J_i^T f : |f| <= mu N_i}`` of
all frictional loads, the Minkowski sum of the per-support discs. Its support
function is the dissipated power ``h(q) = sum_i mu N_i |J_i q|`` and the load of
a twist maximises power (the maximum-power inequality, eq. 6.34): ``p . q =
h(q) >= p* . q`` for every ``p*`` in ``LS``. The inverse map, load to twist, is
the normal cone of ``LS`` at the load; it is a single ray at smooth points and
on facets, and a two-dimensional cone at the vertices that collinear supports
create (many motions, one load).

Continuous distributions (polygons, rings) are replaced by quadrature points;
they are flagged ``continuous`` because their facets are quadrature artefacts.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.limit_surface import barbell, frictional_load
>>> bar = barbell()                       # 2 N over (0, -1), (0, 1), mu = 1 (figure 6.14)
>>> frictional_load(bar, [1.0, 0.0, 0.0]).load
array([2., 0., 0.])
>>> frictional_load(bar, [0.0, 0.0, 1.0]).load
array([0., 0., 2.])
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ShapeError, SolverError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL, INTERIOR_POINT_ATOL, RANK_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_friction,
    as_positive,
    as_vector,
    frozen_copy,
)

__all__ = [
    "EllipsoidLimitSurface",
    "LimitSurfaceFacet",
    "LimitSurfaceVertex",
    "LoadSet",
    "NormalCone",
    "SupportDistribution",
    "barbell",
    "center_of_friction",
    "dissipated_power",
    "fit_ellipsoid",
    "friction_on_slider",
    "frictional_load",
    "limit_surface_facets",
    "limit_surface_gauge",
    "limit_surface_section",
    "limit_surface_vertices",
    "load_jacobians",
    "point_supports",
    "polygon_support",
    "ring_support",
    "sample_limit_surface",
    "twist_from_load",
]

# Internal thresholds on unit vectors: two normal-cone rays closer than _RAY_ATOL are
# one ray (or opposite: a half-plane); _CONE_ATOL is the generator tolerance of the
# inverse map's normal cone; section samples below _SNAP_ATOL print as 0.
_RAY_ATOL = 1e-9
_CONE_ATOL = 1e-7
_SNAP_ATOL = 1e-9


# ---------------------------------------------------------------------------
# Support distributions
# ---------------------------------------------------------------------------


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


def _signed_area(poly: FloatArray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _triangulate(poly: FloatArray) -> list[FloatArray]:
    """Ear-clipping triangulation of a simple counter-clockwise polygon."""
    idx = list(range(poly.shape[0]))
    tris: list[FloatArray] = []

    def cross(o: FloatArray, a: FloatArray, b: FloatArray) -> float:
        return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))

    guard = 0
    while len(idx) > 3 and guard < 10 * poly.shape[0] ** 2:
        guard += 1
        for k in range(len(idx)):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if cross(a, b, c) <= 0.0:
                continue
            inside = False
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                p = poly[j]
                if cross(a, b, p) >= 0 and cross(b, c, p) >= 0 and cross(c, a, p) >= 0:
                    inside = True
                    break
            if not inside:
                tris.append(np.array([a, b, c]))
                idx.pop(k)
                break
        else:
            raise ValidationError("Expected a simple polygon, got a self-intersecting one")
    tris.append(poly[idx])
    return tris


def polygon_support(
    vertices: ArrayLike,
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
    vertices : array_like, shape (m, 2)
        A simple polygon, either orientation.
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
    poly = as_finite_array(vertices, name="polygon vertices", shape=(None, 2))
    if poly.shape[0] < 3:
        raise ShapeError(f"Expected at least 3 polygon vertices, got {poly.shape[0]}")
    w = as_positive(total_force, name="total_force")
    m = int(subdivisions)
    if m < 1:
        raise ValidationError(f"Expected subdivisions >= 1, got {subdivisions!r}")
    area = _signed_area(poly)
    if abs(area) <= GEOMETRY_ATOL:
        raise ValidationError("Expected a polygon of positive area, got a degenerate one")
    if area < 0:
        poly = poly[::-1]
    nodes: list[FloatArray] = []
    weights: list[float] = []
    for tri in _triangulate(poly):
        a, b, c = tri
        e1, e2 = (b - a) / m, (c - a) / m
        sub_area = 0.5 * abs(float(e1[0] * e2[1] - e1[1] * e2[0]))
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


# ---------------------------------------------------------------------------
# The maximum-power map twist -> load
# ---------------------------------------------------------------------------


def load_jacobians(points: ArrayLike) -> FloatArray:
    """The maps ``J_i``: twist ``(vx, vy, omega)`` to the velocity of point ``r_i``.

    ``J_i^T`` maps a force at ``r_i`` to the wrench ``(fx, fy, x fy - y fx)``.

    Examples
    --------
    >>> load_jacobians([[1.0, 2.0]])[0]
    array([[ 1.,  0., -2.],
           [ 0.,  1.,  1.]])
    """
    pts = as_finite_array(points, name="points", shape=(None, 2))
    n = pts.shape[0]
    jac = np.zeros((n, 2, 3))
    jac[:, 0, 0] = 1.0
    jac[:, 1, 1] = 1.0
    jac[:, 0, 2] = -pts[:, 1]
    jac[:, 1, 2] = pts[:, 0]
    return jac


def dissipated_power(support: SupportDistribution, twist: ArrayLike) -> float:
    """The support function ``h(q) = sum_i mu N_i |v_i|`` of the limit surface.

    It is the frictional power of the twist, the largest ``p . q`` over all
    loads ``p`` in the limit surface (eq. 6.31-6.34).

    Examples
    --------
    >>> dissipated_power(barbell(), [0, 0, 1])
    2.0
    """
    q = as_vector(twist, 3, name="twist (vx, vy, omega)")
    v = load_jacobians(support.points) @ q
    return float(support.radii @ np.linalg.norm(v, axis=1))


@dataclass(frozen=True, slots=True, eq=False)
class LoadSet(ArrayValue):
    """The frictional load(s) of a twist: a point, or a flat facet of the limit surface.

    The set is ``load + sum_k {A_k u : |u| <= 1}`` over the supports ``k`` at
    rest; each ``A_k = mu N_k J_k^T`` maps the unit disc to an elliptical disc
    of loads (section 6.6, the barbell's facets).

    Attributes
    ----------
    twist : numpy.ndarray, shape (3,)
    load : numpy.ndarray, shape (3,)
        The load with zero force at the supports at rest (the facet centre).
    stationary : tuple of int
        Indices of the supports at rest.
    disc_axes : numpy.ndarray, shape (k, 3, 2)
        ``A_k`` for each stationary support.

    Examples
    --------
    >>> s = frictional_load(barbell(), [1.0, 0.0, 1.0])   # about the support (0, 1)
    >>> s.unique, s.stationary, s.load
    (False, (1,), array([1., 0., 1.]))
    """

    twist: FloatArray
    load: FloatArray
    stationary: tuple[int, ...]
    disc_axes: FloatArray

    @property
    def unique(self) -> bool:
        """True when the twist has one load (no support at rest)."""
        return len(self.stationary) == 0

    def sample(self, count: int, *, seed: int = 0) -> FloatArray:
        """Random loads of the set (uniform in each disc), shape ``(count, 3)``.

        Examples
        --------
        >>> frictional_load(barbell(), [1.0, 0.0, 0.0]).sample(2)
        array([[2., 0., 0.],
               [2., 0., 0.]])
        """
        rng = np.random.default_rng(seed)
        out = np.tile(self.load, (count, 1))
        for axes in self.disc_axes:
            ang = rng.uniform(0.0, 2.0 * math.pi, count)
            rad = np.sqrt(rng.uniform(0.0, 1.0, count))
            u = np.stack([rad * np.cos(ang), rad * np.sin(ang)], axis=1)
            out += u @ axes.T
        return out

    def contains(self, load: ArrayLike, *, atol: float = INTERIOR_POINT_ATOL) -> bool:
        """Whether ``load`` belongs to the set (a small SOCP when several discs).

        Examples
        --------
        >>> frictional_load(barbell(), [1.0, 0.0, 1.0]).contains([2.0, 0.0, 0.0])
        True
        """
        p = as_vector(load, 3, name="load") - self.load
        k = len(self.stationary)
        if k == 0:
            return bool(np.linalg.norm(p) <= atol * max(1.0, float(np.abs(self.load).max())))
        a = np.hstack(list(self.disc_axes))
        u, *_ = np.linalg.lstsq(a, p, rcond=None)
        if k == 1:
            ok_fit = np.linalg.norm(a @ u - p) <= atol * max(1.0, float(np.abs(p).max()))
            return bool(ok_fit and np.linalg.norm(u) <= 1.0 + atol)
        scale = max(1.0, float(np.abs(a).max()))
        best = _disc_sum_distance(self.disc_axes, p)
        return bool(best <= atol * scale)


def _disc_sum_distance(disc_axes: FloatArray, target: FloatArray) -> float:
    from mechmanip.convex.socp import project_onto_cone_sum

    # sum_k A_k u_k with |u_k| <= 1: homogenise as cones (t_k, u_k), t_k = 1.
    blocks = []
    k = disc_axes.shape[0]
    for i, axes in enumerate(disc_axes):
        blk = np.zeros((3 + k, 3))
        blk[:3, 1:] = axes
        blk[3 + i, 0] = 1.0
        blocks.append(blk)
    tgt = np.concatenate([target, np.ones(k)])
    return project_onto_cone_sum(blocks, tgt).distance


def frictional_load(
    support: SupportDistribution, twist: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> LoadSet:
    """The frictional load of a twist (eq. 6.24-6.25 with the load sign; section 6.6).

    ``p = sum_i mu N_i J_i^T v_i/|v_i|`` over the moving supports; supports
    with ``|v_i| <= atol |q|`` are at rest and contribute a disc (a facet).

    Parameters
    ----------
    support : SupportDistribution
    twist : array_like, shape (3,)
        ``(vx, vy, omega)``, non-zero.
    atol : float
        Relative speed below which a support counts as at rest.

    Returns
    -------
    LoadSet

    Raises
    ------
    ValidationError
        For the zero twist (a slider at rest may carry any load in ``LS``).

    Examples
    --------
    >>> frictional_load(barbell(), [0.0, 1.0, 0.0]).load
    array([0., 2., 0.])
    """
    q = as_vector(twist, 3, name="twist (vx, vy, omega)")
    scale = float(np.linalg.norm(q))
    if scale == 0.0:
        raise ValidationError(
            "Expected a non-zero twist, got (0, 0, 0): at rest any load of the "
            "limit set is possible"
        )
    jac = load_jacobians(support.points)
    v = jac @ q
    speed = np.linalg.norm(v, axis=1)
    size = max(1.0, float(np.abs(support.points).max()))
    still = (speed <= atol * scale * size) & (support.forces > 0.0)
    moving = ~still & (support.forces > 0.0)
    f = np.zeros_like(v)
    f[moving] = v[moving] / speed[moving, None] * support.radii[moving, None]
    load = np.einsum("nij,ni->j", jac, f)
    idx = tuple(int(i) for i in np.flatnonzero(still))
    axes = np.array([support.radii[i] * jac[i].T for i in idx]).reshape(len(idx), 3, 2)
    return LoadSet(frozen_copy(q), frozen_copy(load + 0.0), idx, frozen_copy(axes))


def friction_on_slider(support: SupportDistribution, twist: ArrayLike) -> FloatArray:
    """Force and moment of friction *on the slider* (eq. 6.13-6.14, 6.24-6.25).

    The negative of the frictional load; the supports at rest contribute zero.

    Examples
    --------
    >>> friction_on_slider(barbell(), [0.0, 0.0, 1.0])   # opposes the rotation
    array([ 0.,  0., -2.])
    """
    return np.asarray(-frictional_load(support, twist).load + 0.0, dtype=np.float64)


# ---------------------------------------------------------------------------
# The inverse map load -> twist: gauge and normal cone
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class NormalCone(ArrayValue):
    """The twists normal to the limit surface at a load: ``{q : p . q = h(q)}``.

    Attributes
    ----------
    load : numpy.ndarray, shape (3,)
        The load, scaled onto the limit surface.
    gauge : float
        The scale ``g`` with ``input = g * load`` (``g = 1`` on the surface).
    twist : numpy.ndarray, shape (3,)
        One normal twist of unit norm (the dual solution of the gauge SOCP).
    generators : numpy.ndarray, shape (k, 3)
        Unit twists whose non-negative combinations are the cone (``k = 1``:
        a ray, ``k = 2``: a vertex of the limit surface; ``k = 3``: a
        half-plane, at the rim of the flat limit set of a single support).
    forces : numpy.ndarray, shape (n, 2)
        A decomposition ``load = sum_i J_i^T f_i``, ``|f_i| <= mu N_i``.
    resting : tuple of int
        Loaded supports whose force is below its limit: they are at rest in
        every normal twist, so the load is on a facet (rotation about one).

    Examples
    --------
    >>> cone = twist_from_load(barbell(), [2.0, 0.0, 0.0])   # a vertex
    >>> cone.is_vertex, np.round(cone.generators * math.sqrt(2), 6)
    (True, array([[ 1.,  0.,  1.],
           [ 1.,  0., -1.]]))
    """

    load: FloatArray
    gauge: float
    twist: FloatArray
    generators: FloatArray
    forces: FloatArray
    resting: tuple[int, ...] = ()

    @property
    def is_vertex(self) -> bool:
        """True when several twists (a 2-D cone) give this load."""
        return int(self.generators.shape[0]) > 1

    @property
    def on_facet(self) -> bool:
        """True when the load lies on a flat facet (some support at rest)."""
        return bool(self.resting)


def _gauge_solve(
    support: SupportDistribution, load: FloatArray, tol: float
) -> tuple[float, FloatArray, FloatArray]:
    import clarabel
    from scipy import sparse

    keep = np.flatnonzero(support.forces > 0.0)
    pts, rad = support.points[keep], support.radii[keep]
    n = pts.shape[0]
    jac = load_jacobians(pts)
    if float(rad.max()) == 0.0:
        raise ValidationError("Expected mu > 0: a frictionless slider has the zero limit set")
    # x = (f_1, ..., f_n, t); minimise t s.t. sum J_i^T f_i = p, |f_i| <= c_i t
    eq = np.zeros((3, 2 * n + 1))
    for i in range(n):
        eq[:, 2 * i : 2 * i + 2] = jac[i].T
    rows = [sparse.csc_matrix(eq)]
    for i in range(n):
        blk = np.zeros((3, 2 * n + 1))
        blk[0, -1] = -rad[i]
        blk[1, 2 * i] = -1.0
        blk[2, 2 * i + 1] = -1.0
        rows.append(sparse.csc_matrix(blk))
    a = sparse.vstack(rows).tocsc()
    b = np.concatenate([load, np.zeros(3 * n)])
    cones: list[object] = [clarabel.ZeroConeT(3)] + [clarabel.SecondOrderConeT(3)] * n
    c = np.zeros(2 * n + 1)
    c[-1] = 1.0
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_feas = tol
    settings.tol_gap_abs = tol
    settings.tol_gap_rel = tol
    sol = clarabel.DefaultSolver(
        sparse.csc_matrix((2 * n + 1, 2 * n + 1)), c, a, b, cones, settings
    ).solve()
    status = str(sol.status)
    if status not in ("Solved", "AlmostSolved"):
        raise SolverError(f"Clarabel failed on the limit-surface gauge: status {status}")
    x = np.asarray(sol.x, dtype=np.float64)
    z = np.asarray(sol.z, dtype=np.float64)[:3]
    forces = np.zeros((support.points.shape[0], 2))
    forces[keep] = x[: 2 * n].reshape(n, 2)
    return float(x[-1]), forces, -z


def limit_surface_gauge(support: SupportDistribution, load: ArrayLike) -> float:
    """The gauge of the limit set: the least ``t`` with ``load`` in ``t * LS``.

    ``load / gauge`` is on the limit surface; a load is inside the limit set
    (the slider can stick) iff its gauge is at most 1. Solved as an SOCP by
    Clarabel, and certified by the decomposition it returns.

    Examples
    --------
    >>> round(limit_surface_gauge(barbell(), [1.0, 0.0, 0.0]), 6)
    0.5
    """
    return twist_from_load(support, load).gauge


def _cone_generators(
    e_rows: FloatArray, g_rows: FloatArray, hint: FloatArray, rtol: float
) -> FloatArray:
    """Unit generators of ``{q : E q = 0, G q >= 0}`` (at most 2-D here)."""
    if e_rows.shape[0]:
        _, s, vt = np.linalg.svd(e_rows)
        rank = int(np.sum(s > rtol * max(1.0, float(s[0]))))
        basis = vt[rank:].T
    else:
        basis = np.eye(3)
    d = basis.shape[1]
    if d == 0:
        return np.zeros((0, 3))
    if d == 1:
        b = basis[:, 0]
        if float(b @ hint) < 0:
            b = -b
        return np.array([b / np.linalg.norm(b)])
    if d == 2:
        g2 = g_rows @ basis if g_rows.shape[0] else np.zeros((0, 2))
        cand: list[FloatArray] = []
        for g in g2:
            perp = np.array([-g[1], g[0]])
            if np.linalg.norm(perp) > 0:
                cand += [perp, -perp]
        h2 = basis.T @ hint
        feas = [c / np.linalg.norm(c) for c in cand if np.all(g2 @ c >= -rtol * np.linalg.norm(c))]
        if not feas:
            return np.array([hint / np.linalg.norm(hint)])
        h2 = h2 / max(float(np.linalg.norm(h2)), 1e-300)
        ang = [math.atan2(h2[0] * c[1] - h2[1] * c[0], float(h2 @ c)) for c in feas]
        lo, hi = feas[int(np.argmin(ang))], feas[int(np.argmax(ang))]
        gens = [basis @ lo, basis @ hi]
        if np.linalg.norm(gens[0] - gens[1]) <= _RAY_ATOL:
            gens = gens[:1]
        elif float(lo @ hi) <= -1.0 + _RAY_ATOL:  # a half-plane (a flat limit set's rim)
            mid = np.array([-lo[1], lo[0]])
            if np.any(g2 @ mid < -rtol):
                mid = -mid
            gens.insert(1, basis @ mid)
        return np.array([g / np.linalg.norm(g) for g in gens])
    return np.array([hint / np.linalg.norm(hint)])


def _polish_twist(support: SupportDistribution, p: FloatArray, q0: FloatArray) -> FloatArray:
    """Damped Gauss-Newton on ``load(q) = p`` at a smooth point (every support moving)."""
    jac = load_jacobians(support.points)
    rad = support.radii

    def residual(q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray] | None:
        v = jac @ q
        sp = np.linalg.norm(v, axis=1)
        if np.any((sp <= 1e-9) & (rad > 0)):
            return None
        u = v / sp[:, None]
        return np.einsum("nij,ni->j", jac, u * rad[:, None]) - p, u, sp

    q = q0 / np.linalg.norm(q0)
    cur = residual(q)
    if cur is None:
        return q
    for _ in range(10):
        res, u, sp = cur
        norm = float(np.linalg.norm(res))
        if norm <= 1e-15 * max(1.0, float(np.abs(p).max())):
            break
        proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]
        dload = np.einsum("n,nki,nkl,nlj->ij", rad / sp, jac, proj, jac)
        # dload q = 0 (the load is homogeneous of degree 0): truncate that
        # direction, or round-off in it gives a huge step
        step, *_ = np.linalg.lstsq(dload, -res, rcond=1e-10)
        for _ in range(20):
            cand = q + step
            cand = cand / np.linalg.norm(cand)
            nxt = residual(cand)
            if nxt is not None and float(np.linalg.norm(nxt[0])) < norm:
                q, cur = cand, nxt
                break
            step = 0.5 * step
        else:
            break
    return q


def twist_from_load(
    support: SupportDistribution,
    load: ArrayLike,
    *,
    tol: float = 1e-10,
    saturation_rtol: float = 1e-5,
    atol: float = INTERIOR_POINT_ATOL,
) -> NormalCone:
    """The inverse map: the twists whose load is ``load`` (the normal cone; section 6.6).

    The gauge SOCP ``min t : load = sum_i J_i^T f_i, |f_i| <= t mu N_i`` gives
    a decomposition ``f`` of the scaled load and, as its dual, one normal
    twist. A twist ``q`` is normal at ``p = load/t`` iff every saturated
    support (``|f_i| = mu N_i``) moves along ``f_i`` (``J_i q = lambda f_i``,
    ``lambda >= 0``) and every unsaturated one is at rest; these linear
    conditions give the whole cone (two generators at a vertex). The result
    is re-checked: ``p . q = h(q)`` for every generator.

    Parameters
    ----------
    support : SupportDistribution
    load : array_like, shape (3,)
        Any non-zero load; it is scaled onto the surface.
    tol : float
        Clarabel tolerances.
    saturation_rtol : float
        Relative slack below which a support force counts as saturated.
    atol : float
        Accuracy of the power check.

    Raises
    ------
    ValidationError
        For the zero load (it has no normal) or ``mu = 0``.
    CertificateError
        If the power check fails.

    Examples
    --------
    >>> cone = twist_from_load(barbell(), [1.0, 0.0, 1.0])   # the centre of a facet
    >>> round(cone.gauge, 6), np.round(cone.twist * math.sqrt(2), 6), cone.resting
    (1.0, array([1., 0., 1.]), (1,))
    """
    p_in = as_vector(load, 3, name="load (fx, fy, n)")
    if not np.any(p_in):
        raise ValidationError("Expected a non-zero load, got (0, 0, 0): it has no normal twist")
    t, forces, dual = _gauge_solve(support, p_in, tol)
    if t <= 0:
        raise SolverError(f"Clarabel returned a non-positive gauge {t!r}")
    p = p_in / t
    f = forces / t
    rad = support.radii
    jac = load_jacobians(support.points)
    mags = np.linalg.norm(f, axis=1)
    e_rows: list[FloatArray] = []
    g_rows: list[FloatArray] = []
    resting: list[int] = []
    for i in range(support.points.shape[0]):
        if rad[i] <= 0.0:
            continue
        if mags[i] >= rad[i] * (1.0 - saturation_rtol):
            u = f[i] / mags[i]
            e_rows.append(np.array([-u[1], u[0]]) @ jac[i])
            g_rows.append(u @ jac[i])
        else:
            e_rows.extend(jac[i])
            resting.append(i)
    hint = dual / max(float(np.linalg.norm(dual)), 1e-300)
    if float(hint @ p) < 0:
        hint = -hint
    gens = _cone_generators(
        np.array(e_rows).reshape(-1, 3), np.array(g_rows).reshape(-1, 3), hint, _CONE_ATOL
    )
    if gens.shape[0] == 0:
        gens = np.array([hint])
    if gens.shape[0] == 1 and all(len(r) for r in g_rows) and len(e_rows) == len(g_rows):
        gens = np.array([_polish_twist(support, p, gens[0])])
    scale = max(1.0, float(np.abs(p).max()))
    for g in [*list(gens), hint]:
        gap = dissipated_power(support, g) - float(p @ g)
        if abs(gap) > atol * scale * 10:
            raise CertificateError(
                f"Normal twist {g} fails the maximum-power check: h(q) - p.q = {gap:.3g}"
            )
    return NormalCone(
        frozen_copy(p + 0.0),
        float(t),
        frozen_copy(hint + 0.0),
        frozen_copy(gens + 0.0),
        frozen_copy(f + 0.0),
        tuple(resting),
    )


# ---------------------------------------------------------------------------
# Facets, vertices, samples and sections
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class LimitSurfaceFacet(ArrayValue):
    """A flat facet: rotation about support ``index`` in the sense ``sign``.

    Examples
    --------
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
    out[np.abs(out) < _SNAP_ATOL] = 0.0
    return out


# ---------------------------------------------------------------------------
# The ellipsoid approximation (exercise 6.6; Howe and Cutkosky 1996)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class EllipsoidLimitSurface(ArrayValue):
    """``(fx^2 + fy^2)/a^2 + n_c^2/c^2 = 1`` about the centre of friction (exercise 6.6).

    ``a = b`` (part a: the projection on the force plane is the circle of
    radius ``mu f0``); the moment ``n_c`` is taken about ``center``. Part b:
    the twist of a load is the gradient ``(fx/a^2, fy/a^2, n_c/c^2)``; part c:
    the load of a twist ``(vx, vy, w)`` (at the centre) is
    ``(a^2 vx, a^2 vy, c^2 w) / sqrt(a^2 vx^2 + a^2 vy^2 + c^2 w^2)``.
    Twists and loads are given and returned in the slider frame (about the
    origin) and converted.

    Examples
    --------
    >>> e = EllipsoidLimitSurface(2.0, 1.0, [0.0, 0.0])
    >>> e.load([0.0, 0.0, 1.0]), e.twist([0.0, 0.0, 1.0])
    (array([0., 0., 1.]), array([0., 0., 1.]))
    """

    a: float
    c: float
    center: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "a", as_positive(self.a, name="a"))
        object.__setattr__(self, "c", as_positive(self.c, name="c"))
        object.__setattr__(self, "center", frozen_copy(as_vector(self.center, 2, name="center")))

    def _to_center(self, twist: FloatArray) -> FloatArray:
        cx, cy = self.center
        return np.array([twist[0] - twist[2] * cy, twist[1] + twist[2] * cx, twist[2]])

    def load(self, twist: ArrayLike) -> FloatArray:
        """Load of a twist (part c), about the origin.

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).load([1.0, 0.0, 0.0])
        array([2., 0., 0.])
        """
        q = self._to_center(as_vector(twist, 3, name="twist"))
        m = np.array([self.a**2, self.a**2, self.c**2])
        den = math.sqrt(float(q @ (m * q)))
        if den == 0.0:
            raise ValidationError("Expected a non-zero twist, got (0, 0, 0)")
        p = m * q / den
        cx, cy = self.center
        return np.array([p[0], p[1], p[2] + cx * p[1] - cy * p[0]]) + 0.0

    def twist(self, load: ArrayLike) -> FloatArray:
        """Unit twist of a load (part b: the gradient of the ellipsoid), about the origin.

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).twist([0.0, 3.0, 0.0])
        array([0., 1., 0.])
        """
        p = as_vector(load, 3, name="load")
        cx, cy = self.center
        pc = np.array([p[0], p[1], p[2] - cx * p[1] + cy * p[0]])
        g = pc / np.array([self.a**2, self.a**2, self.c**2])
        if not np.any(g):
            raise ValidationError("Expected a non-zero load, got (0, 0, 0)")
        q = np.array([g[0] + g[2] * cy, g[1] - g[2] * cx, g[2]])
        return np.asarray(q / np.linalg.norm(q), dtype=np.float64) + 0.0

    def level(self, load: ArrayLike) -> float:
        """``(fx^2 + fy^2)/a^2 + n_c^2/c^2`` of a load (1 on the ellipsoid).

        Examples
        --------
        >>> EllipsoidLimitSurface(2.0, 1.0, [0, 0]).level([2.0, 0.0, 0.0])
        1.0
        """
        p = as_vector(load, 3, name="load")
        cx, cy = self.center
        n_c = p[2] - cx * p[1] + cy * p[0]
        return float((p[0] ** 2 + p[1] ** 2) / self.a**2 + n_c**2 / self.c**2)


def fit_ellipsoid(
    support: SupportDistribution, *, method: str = "extremes", samples: int = 200, seed: int = 0
) -> EllipsoidLimitSurface:
    """Fit the ellipsoid approximation of exercise 6.6 to a support distribution.

    ``method="extremes"`` matches the exact surface on its axes: ``a = mu f0``
    (pure translation, theorem 6.1) and ``c = sum_i mu N_i |r_i - r0|`` (pure
    rotation about the centre of friction ``r0``). ``method="least_squares"``
    fits ``1/a^2`` and ``1/c^2`` to loads of random twists.

    Examples
    --------
    >>> e = fit_ellipsoid(barbell())
    >>> e.a, e.c
    (2.0, 2.0)
    """
    r0 = center_of_friction(support)
    a = support.mu * support.total_force
    c = float(support.radii @ np.linalg.norm(support.points - r0, axis=1))
    if a <= 0.0 or c <= 0.0:
        raise ValidationError("Expected mu > 0 and supports away from the centre of friction")
    if method == "extremes":
        return EllipsoidLimitSurface(a, c, r0)
    if method != "least_squares":
        raise ValidationError(f"Expected method 'extremes' or 'least_squares', got {method!r}")
    loads = sample_limit_surface(support, samples, seed=seed)
    n_c = loads[:, 2] - r0[0] * loads[:, 1] + r0[1] * loads[:, 0]
    design = np.stack([loads[:, 0] ** 2 + loads[:, 1] ** 2, n_c**2], axis=1)
    coef, *_ = np.linalg.lstsq(design, np.ones(len(loads)), rcond=None)
    if np.any(coef <= 0):
        raise SolverError(f"Least-squares ellipsoid fit gave non-positive coefficients {coef}")
    return EllipsoidLimitSurface(1.0 / math.sqrt(coef[0]), 1.0 / math.sqrt(coef[1]), r0)
