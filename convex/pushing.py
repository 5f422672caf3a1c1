"""Quasistatic pushing (Mason 2001, sections 7.2-7.3).

A slider with support distribution (see :mod:`mechmanip.convex.limit_surface`)
is pushed by a pusher whose motion is given. This module holds

* the directed lines of pushing, motion and force and the friction-cone edges
  (definition 7.5), and the voting theorem for the rotation direction
  (theorem 7.6);
* the bounds on the slider's instantaneous centre: Peshkin's tip line, the
  bisector bound and the vertical strip bound (section 7.3);
* the set of pusher rotation centres that give stable edge-edge pushing
  (figure 7.19), as exact polygons in the oriented plane;
* the slider's motion by the minimum-power principle (section 7.6 notes:
  Peshkin and Sanderson 1989), a second-order cone program solved by Clarabel,
  checked by a direct force balance against the limit surface;
* a quasistatic simulator of a polygonal slider pushed by a point or a line
  pusher along a given path.

Planar twists are ``(vx, vy, omega)`` (velocity of the body point at the
origin); at a pusher contact ``normal`` is the unit normal along which the
pusher pushes on the slider, and the contact's tangent is the left direction
``t = (-ny, nx)`` (left of the pushing direction). Contact modes are ``"s"``
separate, ``"f"`` fixed (sticking), ``"l"`` the slider slides left relative to
the pusher (force on the right edge of the friction cone), ``"r"`` right.

Examples
--------
>>> from mechmanip.convex.limit_surface import point_supports
>>> from mechmanip.convex.pushing import PusherContact, minimum_power_motion, voting_theorem
>>> square = point_supports([[-1, -1], [1, -1], [1, 1], [-1, 1]], [1, 1, 1, 1], 0.5)
>>> push = minimum_power_motion(square, [PusherContact([0.5, -1.0], [0, 1], [0, 1])], 0.3)
>>> push.modes, bool(push.twist[2] > 0)      # pushed right of centre: turns CCW
('f', True)
>>> voting_theorem([0.5, -1.0], [0, 1], 0.3, [0, 1], [0, 0]).rotation
1
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import planar_cross
from mechmanip.convex.limit_surface import (
    SupportDistribution,
    dissipated_power,
    frictional_load,
    load_jacobians,
)
from mechmanip.errors import CertificateError, ShapeError, SolverError, ValidationError
from mechmanip.planar import OrientedPoint, instantaneous_center
from mechmanip.tolerances import GEOMETRY_ATOL, INTERIOR_POINT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_friction,
    as_positive,
    as_unit_vector,
    as_vector,
    frozen_copy,
)

__all__ = [
    "DirectedLine",
    "IcStrip",
    "PushTrajectory",
    "PushedMotion",
    "PusherContact",
    "StablePushingRegion",
    "Vote",
    "bisector_bound",
    "friction_cone_edges",
    "ic_satisfies_bounds",
    "line_of_force",
    "line_of_motion",
    "line_of_pushing",
    "minimum_power_motion",
    "peshkin_bound",
    "push_bounds",
    "simulate_pushing",
    "stable_pushing_region",
    "vertical_strip_bound",
    "voting_theorem",
]

# Internal thresholds: a secant step needs a residual change above _SECANT_RTOL of the
# scale; contacts carrying less than _LOADED_RTOL of the friction scale are unloaded;
# a contact sticks when its tangential force is below (1 - _STICK_RTOL) of the cone's
# edge; segment parameters within _SEGMENT_ATOL of [0, 1] are on the segment; normals
# within _PARALLEL_ATOL are parallel; contact points closer than _SAME_POINT_ATOL are one.
_SECANT_RTOL = 1e-14
_LOADED_RTOL = 1e-7
_STICK_RTOL = 1e-6
_SEGMENT_ATOL = 1e-9
_PARALLEL_ATOL = 1e-6
_SAME_POINT_ATOL = 1e-7


def _perp(v: FloatArray) -> FloatArray:
    return np.array([-v[1], v[0]])


def _point_velocity(twist: FloatArray, point: FloatArray) -> FloatArray:
    return np.array([twist[0] - twist[2] * point[1], twist[1] + twist[2] * point[0]])


# ---------------------------------------------------------------------------
# Directed lines and the voting theorem (section 7.2)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class DirectedLine(ArrayValue):
    """A directed line through ``point`` along the unit ``direction`` (definition 7.5).

    Examples
    --------
    >>> line = DirectedLine([1.0, 0.0], [0.0, 1.0])
    >>> line.moment_about([0.0, 0.0])      # passes the origin counter-clockwise
    1.0
    """

    point: FloatArray
    direction: FloatArray

    def __post_init__(self) -> None:
        p = as_vector(self.point, 2, name="line point")
        d = as_vector(self.direction, 2, name="line direction")
        norm = float(np.linalg.norm(d))
        if norm <= GEOMETRY_ATOL:
            raise ValidationError("Expected a non-zero line direction, got (0, 0)")
        object.__setattr__(self, "point", frozen_copy(p))
        object.__setattr__(self, "direction", frozen_copy(d / norm))

    def moment_about(self, center: ArrayLike) -> float:
        """Moment of the unit line about ``center``: ``(p - c) x d`` (positive = CCW).

        Examples
        --------
        >>> DirectedLine([0, 1], [1, 0]).moment_about([0, 0])
        -1.0
        """
        c = as_vector(center, 2, name="center")
        return planar_cross(self.point - c, self.direction) + 0.0


def line_of_pushing(contact_point: ArrayLike, pusher_velocity: ArrayLike) -> DirectedLine:
    """The line of pushing: through the contact, along the pusher's velocity (def. 7.5).

    Examples
    --------
    >>> line_of_pushing([0, 0], [0, 2]).direction
    array([0., 1.])
    """
    return DirectedLine(
        as_vector(contact_point, 2, name="contact point"),
        as_vector(pusher_velocity, 2, name="pusher velocity"),
    )


def line_of_motion(contact_point: ArrayLike, slider_twist: ArrayLike) -> DirectedLine:
    """The line of motion: through the contact, along the slider point's velocity.

    Examples
    --------
    >>> line_of_motion([1, 0], [0, 0, 1]).direction    # rotation about the origin
    array([0., 1.])
    """
    p = as_vector(contact_point, 2, name="contact point")
    q = as_vector(slider_twist, 3, name="slider twist")
    return DirectedLine(p, _point_velocity(q, p))


def line_of_force(contact_point: ArrayLike, force: ArrayLike) -> DirectedLine:
    """The line of force: through the contact, along the force on the slider.

    Examples
    --------
    >>> line_of_force([0, 0], [3, 4]).direction
    array([0.6, 0.8])
    """
    return DirectedLine(
        as_vector(contact_point, 2, name="contact point"), as_vector(force, 2, name="force")
    )


def friction_cone_edges(
    contact_point: ArrayLike, normal: ArrayLike, mu: float
) -> tuple[DirectedLine, DirectedLine]:
    """The left and right edges ``(l_L, l_R)`` of the pusher's friction cone.

    The left edge is the normal turned counter-clockwise by ``atan(mu)``.

    Examples
    --------
    >>> left, right = friction_cone_edges([0, 0], [0, 1], 1.0)
    >>> np.round(left.direction * math.sqrt(2), 12), np.round(right.direction * math.sqrt(2), 12)
    (array([-1.,  1.]), array([1., 1.]))
    """
    p = as_vector(contact_point, 2, name="contact point")
    n = as_unit_vector(normal, 2, name="normal")
    m = as_friction(mu)
    t = _perp(n)
    return DirectedLine(p, n + m * t), DirectedLine(p, n - m * t)


@dataclass(frozen=True, slots=True, eq=False)
class Vote(ArrayValue):
    """The vote of theorem 7.6.

    Attributes
    ----------
    moments : numpy.ndarray, shape (3,)
        Moments about the centre of friction of ``l_P``, ``l_L``, ``l_R``.
    votes : tuple of int
        Their signs.
    rotation : int
        The majority: ``+1`` counter-clockwise, ``-1`` clockwise, ``0`` when
        the votes do not decide (a line through the centre of friction).

    Examples
    --------
    >>> voting_theorem([0, -1], [0, 1], 0.2, [0, 1], [0, 0]).votes   # through the centre
    (0, -1, 1)
    """

    moments: FloatArray
    votes: tuple[int, int, int]
    rotation: int


def voting_theorem(
    contact_point: ArrayLike,
    normal: ArrayLike,
    mu: float,
    pusher_velocity: ArrayLike,
    center_of_friction: ArrayLike,
    *,
    atol: float = GEOMETRY_ATOL,
) -> Vote:
    """The rotation sense of a pushed slider by the vote of three lines (theorem 7.6).

    ``l_P``, ``l_L`` and ``l_R`` vote with the sign of their moment about the
    centre of friction; the slider turns with the majority.

    Parameters
    ----------
    contact_point, normal : array_like, shape (2,)
        The contact and the normal along which the pusher pushes.
    mu : float
        Pusher-slider friction.
    pusher_velocity : array_like, shape (2,)
        Must push: ``pusher_velocity . normal > 0``.
    center_of_friction : array_like, shape (2,)

    Raises
    ------
    ValidationError
        If the pusher does not move into the slider.

    Examples
    --------
    >>> voting_theorem([1.0, -1.0], [0, 1], 0.2, [0, 1], [0, 0]).rotation
    1
    """
    p = as_vector(contact_point, 2, name="contact point")
    n = as_unit_vector(normal, 2, name="normal")
    v = as_vector(pusher_velocity, 2, name="pusher velocity")
    if float(v @ n) <= 0.0:
        raise ValidationError(
            f"Expected a pusher velocity into the slider (v . normal > 0), got {float(v @ n)!r}"
        )
    c = as_vector(center_of_friction, 2, name="center of friction")
    left, right = friction_cone_edges(p, n, mu)
    lines = (line_of_pushing(p, v), left, right)
    moments = np.array([ln.moment_about(c) for ln in lines])
    size = max(1.0, float(np.linalg.norm(p - c)))
    votes = tuple(0 if abs(m) <= atol * size else (1 if m > 0 else -1) for m in moments)
    total = sum(votes)
    return Vote(frozen_copy(moments), (votes[0], votes[1], votes[2]), int(np.sign(total)))


# ---------------------------------------------------------------------------
# Bounds on the instantaneous centre (section 7.3)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class IcStrip(ArrayValue):
    """The strip ``lower <= (x - origin) . axis <= upper`` of the plane.

    Examples
    --------
    >>> s = IcStrip([0, 0], [1, 0], -1.0, 2.0)
    >>> s.contains([1.5, 7.0]), s.contains([3.0, 0.0])
    (True, False)
    """

    origin: FloatArray
    axis: FloatArray
    lower: float
    upper: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", frozen_copy(as_vector(self.origin, 2, name="origin")))
        object.__setattr__(self, "axis", frozen_copy(as_vector(self.axis, 2, name="axis")))

    def coordinate(self, point: ArrayLike) -> float:
        """``(x - origin) . axis``.

        Examples
        --------
        >>> IcStrip([1, 0], [1, 0], 0.0, 1.0).coordinate([3, 5])
        2.0
        """
        return float((as_vector(point, 2, name="point") - self.origin) @ self.axis)

    def contains(self, point: ArrayLike, *, rtol: float = 1e-9) -> bool:
        """Whether a finite point lies in the (closed) strip.

        Examples
        --------
        >>> IcStrip([0, 0], [0, 1], 0.0, 1.0).contains([5, 1])
        True
        """
        s = self.coordinate(point)
        tol = rtol * max(1.0, abs(self.lower), abs(self.upper))
        return self.lower - tol <= s <= self.upper + tol


def peshkin_bound(contact_point: ArrayLike, center: ArrayLike, radius: float) -> float:
    """Peshkin's tip line for a point push: the IC satisfies ``(x - c).(p - c) >= -a^2``.

    The tip line is dual to the contact point ``p`` with respect to the disc
    of radius ``a`` about the centre of friction ``c`` that circumscribes the
    slider (figures 7.10-7.11); it lies ``a^2/|p - c|`` from ``c``, opposite
    ``p``. Returns the bound's value ``-a^2`` of the coordinate along
    ``p - c``. The bound rests on Peshkin's (unproven) conjecture that
    dipods give the extreme centres, and the book notes the true locus
    bulges slightly past the line: dipods on the circumscribing circle put
    the centre up to about ``0.03 a^2`` past it (tests/test_pushing.py),
    while supports spread inside the slider stayed within it in every
    randomized test.

    Examples
    --------
    >>> peshkin_bound([0, -1], [0, 0], 2.0)
    -4.0
    """
    as_vector(contact_point, 2, name="contact point")
    as_vector(center, 2, name="center")
    a = as_positive(radius, name="radius")
    return -(a**2)


def bisector_bound(contact_point: ArrayLike, center: ArrayLike) -> float:
    """The bisector bound: ``(x - c).(p - c) <= |p - c|^2 / 2`` for the IC ``x``.

    The IC is at least as close to the centre of friction ``c`` as to the
    contact ``p``: it lies on ``c``'s side of their perpendicular bisector
    (figure 7.12; a proof is sketched in exercise 7.6). Returns the upper
    value of the coordinate along ``p - c``.

    Examples
    --------
    >>> bisector_bound([0, -2], [0, 0])
    2.0
    """
    p = as_vector(contact_point, 2, name="contact point")
    c = as_vector(center, 2, name="center")
    return 0.5 * float((p - c) @ (p - c))


def push_bounds(contact_point: ArrayLike, center: ArrayLike, radius: float) -> IcStrip:
    """The strip between Peshkin's tip line and the bisector (section 7.3).

    Examples
    --------
    >>> s = push_bounds([0, -1], [0, 0], 1.0)
    >>> s.lower, s.upper, s.contains([5.0, 0.0])
    (-1.0, 0.5, True)
    """
    p = as_vector(contact_point, 2, name="contact point")
    c = as_vector(center, 2, name="center")
    if float(np.linalg.norm(p - c)) <= GEOMETRY_ATOL:
        raise ValidationError("Expected the contact away from the centre of friction")
    return IcStrip(c, p - c, peshkin_bound(p, c, radius), bisector_bound(p, c))


def vertical_strip_bound(support_region: ArrayLike, force: ArrayLike) -> IcStrip:
    """The vertical strip bound: the IC projects onto the line of action inside the
    projection of the support region (figures 7.13-7.14).

    Parameters
    ----------
    support_region : array_like, shape (m, 2)
        Points whose convex hull contains every support (vertices or supports).
    force : array_like, shape (2,)
        Direction of the applied force.

    Examples
    --------
    >>> vertical_strip_bound([[-1, -1], [1, -1], [1, 1], [-1, 1]], [0, 1]).contains([9, 0.5])
    True
    """
    pts = as_finite_array(support_region, name="support region", shape=(None, 2))
    f = as_vector(force, 2, name="force")
    norm = float(np.linalg.norm(f))
    if norm <= GEOMETRY_ATOL:
        raise ValidationError("Expected a non-zero force direction")
    u = f / norm
    proj = pts @ u
    return IcStrip(np.zeros(2), u, float(proj.min()), float(proj.max()))


def ic_satisfies_bounds(
    twist: ArrayLike,
    contact_point: ArrayLike,
    force: ArrayLike,
    support_points: ArrayLike,
    *,
    center: ArrayLike | None = None,
    radius: float | None = None,
    rtol: float = 1e-9,
) -> tuple[bool, bool, bool]:
    """Check a slider twist against the Peshkin, bisector and vertical-strip bounds.

    ``center`` (the centre of friction) defaults to the supports' centroid,
    ``radius`` to the farthest support from it. Ideal centres (translations)
    satisfy the Peshkin and bisector bounds when the translation is along
    ``p - c`` (their strip is then bounded in the IC's direction), and the
    strip bound when the translation is along the force.

    Returns
    -------
    (peshkin, bisector, strip) : tuple of bool

    Examples
    --------
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> ic_satisfies_bounds([0.0, 1.5, 1.0], [0.5, -1.0], [0, 1], sq)   # IC (-1.5, 0)
    (True, True, True)
    """
    q = as_vector(twist, 3, name="twist")
    p = as_vector(contact_point, 2, name="contact point")
    f = as_vector(force, 2, name="force")
    pts = as_finite_array(support_points, name="support points", shape=(None, 2))
    c = pts.mean(axis=0) if center is None else as_vector(center, 2, name="center")
    a = float(np.max(np.linalg.norm(pts - c, axis=1))) if radius is None else radius
    ic = instantaneous_center(q)
    if ic.is_at_infinity(atol=1e-12):
        v = q[:2] / np.linalg.norm(q[:2])
        u = (p - c) / np.linalg.norm(p - c)
        par = abs(planar_cross(v, f / np.linalg.norm(f))) <= 1e-6
        ok_pb = abs(planar_cross(v, u)) <= 1e-6
        return ok_pb, ok_pb, par
    x = ic.euclidean
    strip = push_bounds(p, c, a)
    s = strip.coordinate(x)
    tol = rtol * max(1.0, a * a)
    ok_p = s >= strip.lower - tol
    ok_b = s <= strip.upper + tol
    ok_v = vertical_strip_bound(pts, f).contains(x, rtol=rtol)
    return bool(ok_p), bool(ok_b), bool(ok_v)


# ---------------------------------------------------------------------------
# Stable edge-edge pushing (figure 7.19)
# ---------------------------------------------------------------------------


def _clip(poly: FloatArray, a: FloatArray, b: float) -> FloatArray:
    """Sutherland-Hodgman: keep ``a . x <= b``."""
    if poly.shape[0] == 0:
        return poly
    out: list[FloatArray] = []
    vals = poly @ a - b
    n = poly.shape[0]
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        vp, vq = vals[i], vals[(i + 1) % n]
        if vp <= 0:
            out.append(p)
        if (vp < 0 < vq) or (vq < 0 < vp):
            out.append(p + (q - p) * (vp / (vp - vq)))
    return np.array(out).reshape(-1, 2)


def _poly_area(poly: FloatArray) -> float:
    if poly.shape[0] < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)))


@dataclass(frozen=True, slots=True, eq=False)
class StablePushingRegion(ArrayValue):
    """Pusher rotation centres that give stable edge-edge pushing (figure 7.19).

    The centres are in the slider's frame. Finite centres form convex
    polygons, each with a rotation sense, clipped to the square ``|x|, |y| <=
    extent`` about the centre of friction (the true pieces are unbounded and
    reach the line at infinity); translations form an interval of directions.

    Attributes
    ----------
    pieces : tuple of (int, numpy.ndarray)
        ``(sign, polygon (k, 2))`` pairs.
    translation_angles : tuple of float or None
        Open interval ``(lo, hi)`` of the angles of stable translation
        velocities, or None.
    contact_segment : numpy.ndarray, shape (2, 2)
    normal : numpy.ndarray, shape (2,)
    mu : float
    center : numpy.ndarray, shape (2,)
    extent : float

    Examples
    --------
    >>> r = stable_pushing_region([[-1, -1], [1, -1]], [0, 1], 0.5,
    ...                           [[-1, -1], [1, -1], [1, 1], [-1, 1]])
    >>> r.contains(OrientedPoint.at_infinity([-1, 0]))   # translation along +y
    True
    >>> r.contains(OrientedPoint.finite(30.0, 0.0, sign=-1)), r.contains(OrientedPoint.finite(0, 0))
    (True, False)
    """

    pieces: tuple[tuple[int, FloatArray], ...]
    translation_angles: tuple[float, float] | None
    contact_segment: FloatArray
    normal: FloatArray
    mu: float
    center: FloatArray
    extent: float

    @property
    def is_empty(self) -> bool:
        """True when no rotation centre and no translation is stable."""
        return not self.pieces and self.translation_angles is None

    def contains(self, center: OrientedPoint | ArrayLike, *, atol: float = 1e-9) -> bool:
        """Whether a pusher rotation centre (an oriented point) is in the region.

        Examples
        --------
        >>> r = stable_pushing_region([[-1, -1], [1, -1]], [0, 1], 0.5,
        ...                           [[-1, -1], [1, -1], [1, 1], [-1, 1]])
        >>> r.contains(OrientedPoint.finite(-30.0, 0.0, sign=1))
        True
        """
        pt = center if isinstance(center, OrientedPoint) else OrientedPoint(np.asarray(center))
        if pt.is_at_infinity(atol=1e-12):
            if self.translation_angles is None:
                return False
            w = pt.direction
            ang = math.atan2(-w[0], w[1])
            lo, hi = self.translation_angles
            ang = lo + (ang - lo) % (2 * math.pi)
            return lo < ang < hi
        x = pt.euclidean
        for sign, poly in self.pieces:
            if sign != pt.sign:
                continue
            n = poly.shape[0]
            ok = True
            for i in range(n):
                e = poly[(i + 1) % n] - poly[i]
                if planar_cross(e, x - poly[i]) < -atol * max(1.0, float(np.linalg.norm(e))):
                    ok = False
                    break
            if ok:
                return True
        return False

    def sample(self, count: int, *, seed: int = 0) -> list[OrientedPoint]:
        """Random centres of the region (area-weighted over the finite pieces).

        Examples
        --------
        >>> r = stable_pushing_region([[-1, -1], [1, -1]], [0, 1], 0.5,
        ...                           [[-1, -1], [1, -1], [1, 1], [-1, 1]])
        >>> all(r.contains(c) for c in r.sample(5))
        True
        """
        rng = np.random.default_rng(seed)
        if not self.pieces:
            return []
        areas = np.array([_poly_area(p) for _, p in self.pieces])
        out: list[OrientedPoint] = []
        while len(out) < count:
            k = int(rng.choice(len(self.pieces), p=areas / areas.sum()))
            sign, poly = self.pieces[k]
            lo, hi = poly.min(axis=0), poly.max(axis=0)
            x = rng.uniform(lo, hi)
            cand = OrientedPoint.finite(float(x[0]), float(x[1]), sign=sign)
            if self.contains(cand):
                out.append(cand)
        return out


def stable_pushing_region(
    contact_segment: ArrayLike,
    normal: ArrayLike,
    mu: float,
    support_region: ArrayLike,
    *,
    center: ArrayLike | None = None,
    radius: float | None = None,
    extent: float | None = None,
    samples: int | None = None,
) -> StablePushingRegion:
    """The rotation centres of stable edge-edge pushing (section 7.3, figure 7.19).

    The pusher touches the slider along ``contact_segment`` and pushes along
    ``normal`` with friction ``mu``. A pusher centre is kept when

    1. the pusher moves into the slider at both ends of the contact;
    2. (no slip, figures 7.15-7.16) it is outside the vertical strips of both
       friction-cone edges, and the strips that do contain it are those of
       directions inside the cone;
    3. (no roll, figures 7.17-7.18) it is outside the Peshkin-bisector strips
       of both ends of the contact, and inside the strip of some interior
       point of the contact.

    Each condition is a union of half-plane intersections, so the region is a
    union of convex polygons, computed exactly by clipping (and bounded by
    ``extent``). Translations are stable when their direction is strictly
    inside the friction cone and the line through the centre of friction
    along it crosses the open contact segment (theorem 6.1).

    Condition 3 is exact, with no sampling of the contact: let
    ``p(t) = p0 + t (p1 - p0)``, ``u(t) = p(t) - c`` and ``y = x - c`` for a
    centre ``x``. The strip of ``p(t)`` is ``g1(t) >= 0`` and ``g2(t) >= 0``
    with ``g1(t) = y . u(t) + a^2`` (Peshkin's tip line), linear in ``t``, and
    ``g2(t) = |u(t)|^2 / 2 - y . u(t)`` (the bisector), a convex quadratic.
    Let ``x`` be outside both end strips. If ``g1 < 0`` at both ends it is
    negative on all of ``[0, 1]``; if ``g1 >= 0`` at both ends then ``g2 < 0``
    at both ends, hence on ``[0, 1]`` by convexity: no interior strip holds
    ``x``. Otherwise ``g1`` changes sign at a unique ``t*`` in ``(0, 1)``, and
    there ``g2(t*) = |u(t*)|^2 / 2 + a^2 > 0``: ``x`` is in the strip of
    ``p(t*)``. So condition 3 holds exactly when ``x`` is beyond Peshkin's
    line of one end and beyond the bisector of the other (figure 7.18: two
    wedges swept by the rotating tip line). The code keeps exactly these
    cells and re-checks the witness ``t*`` at a point of every piece.

    Parameters
    ----------
    contact_segment : array_like, shape (2, 2)
        The two ends of the contact, in the slider frame.
    normal : array_like, shape (2,)
        Unit normal along which the pusher pushes.
    mu : float
        Pusher-slider friction.
    support_region : array_like, shape (m, 2)
        Vertices of a convex region containing every support.
    center : array_like, optional
        Centre of friction; default the centroid of ``support_region`` (its
        vertices' mean for a triangle or a parallelogram).
    radius : float, optional
        Circumscribing radius for Peshkin's bound; default the farthest
        region vertex from ``center``.
    extent : float, optional
        Half-size of the clipping square; default ``50 * radius``.
    samples : int, optional
        Deprecated and ignored (a ``DeprecationWarning`` is issued): condition
        3 once tested this many points of the contact; it is now exact.

    Raises
    ------
    CertificateError
        If a kept piece fails the re-check of its no-roll witness ``t*``.

    Examples
    --------
    >>> r = stable_pushing_region([[-1, -1], [1, -1]], [0, 1], 0.5,
    ...                           [[-1, -1], [1, -1], [1, 1], [-1, 1]])
    >>> sorted({s for s, _ in r.pieces}), r.is_empty
    ([-1, 1], False)
    """
    seg = as_finite_array(contact_segment, name="contact segment", shape=(2, 2))
    n = as_unit_vector(normal, 2, name="normal")
    m = as_friction(mu)
    region = as_finite_array(support_region, name="support region", shape=(None, 2))
    if region.shape[0] < 1:
        raise ShapeError("Expected at least one support-region point")
    c = _polygon_centroid(region) if center is None else as_vector(center, 2, name="center")
    a = float(np.max(np.linalg.norm(region - c, axis=1))) if radius is None else radius
    a = as_positive(a, name="radius")
    big = 50.0 * a if extent is None else as_positive(extent, name="extent")
    if float(np.linalg.norm(seg[1] - seg[0])) <= GEOMETRY_ATOL:
        raise ValidationError("Expected a contact segment of positive length")
    if samples is not None:
        warnings.warn(
            "stable_pushing_region(samples=...) is deprecated and ignored: the no-roll "
            "condition is computed exactly",
            DeprecationWarning,
            stacklevel=2,
        )
    t = _perp(n)
    phi = math.atan(m)
    d_left = n * math.cos(phi) + t * math.sin(phi)
    d_right = n * math.cos(phi) - t * math.sin(phi)
    strips: list[tuple[FloatArray, float, float]] = []
    for d in (d_left, d_right):
        proj = region @ d
        strips.append((d, float(proj.min()), float(proj.max())))
    for v in seg:
        u = v - c
        base = float(u @ c)
        strips.append((u, -(a**2) + base, 0.5 * float(u @ u) + base))
    box = c + big * np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    pieces: list[tuple[int, FloatArray]] = []
    min_area = 1e-12 * big * big
    # an end at the centre of friction: its strip -a^2 <= 0 <= 0 is the whole plane
    degenerate = min(float(np.linalg.norm(v - c)) for v in seg) <= GEOMETRY_ATOL * max(1.0, a)
    for sign in () if degenerate else (1, -1):
        base_poly = box
        for v in seg:
            # condition 1 at the end v: the pusher turning about s with this sign
            # moves v with sign * perp(v - s), whose normal part is
            # sign * ((v - s) x n); it is positive iff sign * (s x n) < sign * (v x n),
            # a half-plane in s since s x n = s . (n_y, -n_x)
            coef = sign * np.array([n[1], -n[0]])
            base_poly = _clip(base_poly, coef, sign * planar_cross(v, n))
        if _poly_area(base_poly) <= min_area:
            continue
        for mask in range(1 << len(strips)):
            # roll (condition 3, exact; see the docstring): beyond Peshkin's tip line
            # (bit 1) at one end of the contact and beyond the bisector (bit 0) at the other
            if (mask >> 2 & 1) == (mask >> 3 & 1):
                continue
            poly = base_poly
            for k, (d, lo, hi) in enumerate(strips):
                poly = _clip(poly, d, lo) if mask >> k & 1 else _clip(poly, -d, -hi)
                if poly.shape[0] < 3:
                    break
            if _poly_area(poly) <= min_area:
                continue
            probe = _polygon_centroid(poly)
            # slip: the strips containing the probe are those of directions in the cone
            line_normal = _perp(c - probe)
            nrm = float(np.linalg.norm(line_normal))
            if nrm > 0:
                ln = line_normal / nrm
                cosang = abs(float(ln @ n))
                if cosang <= math.cos(phi):
                    continue
            # roll: re-check the witness, an interior contact point whose strip holds probe
            if _roll_witness(probe, seg, c, a) is None:
                raise CertificateError(
                    "A no-roll cell has no interior contact point whose strip contains it"
                )
            pieces.append((sign, frozen_copy(poly)))
    trans = _stable_translations(seg, n, phi, c)
    return StablePushingRegion(
        tuple(pieces), trans, frozen_copy(seg), frozen_copy(n), m, frozen_copy(c + 0.0), big
    )


def _roll_witness(
    x: FloatArray, seg: FloatArray, c: FloatArray, a: float, *, rtol: float = 1e-9
) -> float | None:
    """The ``t*`` in ``(0, 1)`` whose Peshkin-bisector strip holds ``x``, if ``x`` is
    outside both end strips and some interior strip holds it (else None).

    ``t*`` is the root of the linear ``g1(t) = (x - c) . u(t) + a^2``; the strip
    holds ``x`` there when ``g2(t*) = |u(t*)|^2 / 2 - (x - c) . u(t*) >= 0``,
    which is re-evaluated here rather than assumed.
    """
    y = x - c
    u0, u1 = seg[0] - c, seg[1] - c
    tol = rtol * max(1.0, a * a, float(np.linalg.norm(y)) * a)

    def inside(u: FloatArray) -> bool:
        s = float(y @ u)
        return bool(-(a**2) - tol <= s <= 0.5 * float(u @ u) + tol)

    if inside(u0) or inside(u1):
        return None
    g0, g1 = float(y @ u0) + a**2, float(y @ u1) + a**2
    if (g0 < 0) == (g1 < 0):
        return None
    ts = g0 / (g0 - g1)
    if not 0.0 < ts < 1.0:
        return None
    u = u0 + ts * (u1 - u0)
    return ts if 0.5 * float(u @ u) - float(y @ u) >= -tol else None


def _polygon_centroid(poly: FloatArray) -> FloatArray:
    if poly.shape[0] < 3:
        return np.asarray(poly.mean(axis=0), dtype=np.float64)
    x, y = poly[:, 0], poly[:, 1]
    xs, ys = np.roll(x, -1), np.roll(y, -1)
    cr = x * ys - xs * y
    area = 0.5 * float(cr.sum())
    if abs(area) <= GEOMETRY_ATOL:
        return np.asarray(poly.mean(axis=0), dtype=np.float64)
    return np.array([float(((x + xs) * cr).sum()), float(((y + ys) * cr).sum())]) / (6.0 * area)


def _stable_translations(
    seg: FloatArray, n: FloatArray, phi: float, c: FloatArray
) -> tuple[float, float] | None:
    base = math.atan2(n[1], n[0])
    lo, hi = base - phi, base + phi
    a0 = math.atan2(*(c - seg[0])[::-1])
    a1 = math.atan2(*(c - seg[1])[::-1])
    # directions from the segment's ends to c, unwrapped near the normal
    a0 = base + math.remainder(a0 - base, 2 * math.pi)
    a1 = base + math.remainder(a1 - base, 2 * math.pi)
    s_lo, s_hi = min(a0, a1), max(a0, a1)
    if s_hi - s_lo >= math.pi:
        return None
    lo, hi = max(lo, s_lo), min(hi, s_hi)
    return (lo, hi) if hi > lo else None


# ---------------------------------------------------------------------------
# Minimum-power motion (Peshkin and Sanderson 1989)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class PusherContact(ArrayValue):
    """A pusher contact: point and pushing normal on the slider, pusher velocity there.

    Examples
    --------
    >>> PusherContact([0, -1], [0, 1], [0, 2]).velocity
    array([0., 2.])
    """

    point: FloatArray
    normal: FloatArray
    velocity: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "point", frozen_copy(as_vector(self.point, 2, name="point")))
        object.__setattr__(
            self, "normal", frozen_copy(as_unit_vector(self.normal, 2, name="normal"))
        )
        object.__setattr__(
            self, "velocity", frozen_copy(as_vector(self.velocity, 2, name="velocity"))
        )


@dataclass(frozen=True, slots=True, eq=False)
class PushedMotion(ArrayValue):
    """The slider's quasistatic motion, with contact forces and the balance check.

    Attributes
    ----------
    twist : numpy.ndarray, shape (3,)
        Slider twist (zero when the pusher does not push).
    forces : numpy.ndarray, shape (k, 2)
        ``(normal, tangential)`` force of each pusher contact on the slider
        (tangential along the left tangent).
    modes : str
        One of ``s f l r`` per contact; a loaded contact sticks (``f``) when
        its slip is at most ``10 atol`` times the fastest pusher speed.
    power : float
        Frictional power of the support, ``h(q)``.
    residual : float
        ``|load(q) - sum_i J_i^T f_i|`` of the force balance, re-checked with
        the limit surface.
    iterations : int
        Fixed-point iterations on the friction bounds.

    Examples
    --------
    >>> from mechmanip.convex.limit_surface import point_supports
    >>> s = point_supports([[0, 0]], [1.0], 0.5)
    >>> m = minimum_power_motion(s, [PusherContact([0, -1], [0, 1], [0, 1])], 0.0)
    >>> m.twist.round(9) + 0.0, m.modes
    (array([0., 1., 0.]), 'f')
    """

    twist: FloatArray
    forces: FloatArray
    modes: str
    power: float
    residual: float
    iterations: int


def _solve_min_power(
    support: SupportDistribution,
    contacts: Sequence[PusherContact],
    bounds: FloatArray,
    tol: float,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    import clarabel
    from scipy import sparse

    keep = np.flatnonzero(support.forces > 0.0)
    pts, rad = support.points[keep], support.radii[keep]
    ns, nc = pts.shape[0], len(contacts)
    nx = 3 + ns + nc
    cost = np.zeros(nx)
    cost[3 : 3 + ns] = rad
    cost[3 + ns :] = bounds
    rows: list[FloatArray] = []
    rhs: list[float] = []
    for k, ct in enumerate(contacts):
        jk = load_jacobians(ct.point[None])[0]
        tk = _perp(ct.normal)
        row = np.zeros(nx)
        row[:3] = -(ct.normal @ jk)
        rows.append(row)
        rhs.append(-float(ct.normal @ ct.velocity))
        for sgn in (1.0, -1.0):
            row = np.zeros(nx)
            row[:3] = sgn * (tk @ jk)
            row[3 + ns + k] = -1.0
            rows.append(row)
            rhs.append(sgn * float(tk @ ct.velocity))
    jac = load_jacobians(pts)
    for j in range(ns):
        blk = np.zeros((3, nx))
        blk[0, 3 + j] = -1.0
        blk[1:, :3] = -jac[j]
        rows.extend(blk)
        rhs.extend([0.0, 0.0, 0.0])
    a = sparse.csc_matrix(np.array(rows))
    b = np.array(rhs)
    cones: list[object] = [clarabel.NonnegativeConeT(3 * nc)] + [clarabel.SecondOrderConeT(3)] * ns
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_feas = tol
    settings.tol_gap_abs = tol
    settings.tol_gap_rel = tol
    sol = clarabel.DefaultSolver(sparse.csc_matrix((nx, nx)), cost, a, b, cones, settings).solve()
    status = str(sol.status)
    if status not in ("Solved", "AlmostSolved"):
        raise SolverError(f"Clarabel failed on the minimum-power program: status {status}")
    x = np.asarray(sol.x, dtype=np.float64)
    z = np.asarray(sol.z, dtype=np.float64)
    lam = z[0 : 3 * nc : 3]
    tau = z[2 : 3 * nc : 3] - z[1 : 3 * nc : 3]
    return x[:3].copy(), lam.copy(), tau.copy()


def minimum_power_motion(
    support: SupportDistribution,
    contacts: Sequence[PusherContact],
    mu: float,
    *,
    tol: float = 1e-10,
    max_iterations: int = 200,
    fixed_point_rtol: float = 1e-9,
    atol: float = INTERIOR_POINT_ATOL,
) -> PushedMotion:
    """The slider's motion by the minimum-power principle, as a convex program.

    With the friction bounds ``g_k`` of the pusher contacts held fixed, the
    quasistatic motion minimises the power

        h(q) + sum_k g_k |t_k . (J_k q - u_k)|
        subject to  n_k . (J_k q - u_k) >= 0        (no penetration),

    an SOCP (``h(q) = sum_i mu_s N_i |J_i q|``; Clarabel). Its multipliers are
    the contact forces: normal ``lambda_k`` and tangential ``|tau_k| <= g_k``
    opposing slip. Setting ``g_k = mu lambda_k`` and repeating until the
    bounds stop changing (secant steps) turns these Tresca bounds into
    Coulomb's law. Newton's method on the quasistatic equations, in the
    contact modes of that solution, then polishes the interior-point answer.
    The answer is re-checked by a force balance: the load of ``q`` from the limit
    surface (:func:`~mechmanip.convex.limit_surface.frictional_load`) equals
    the contact wrench ``sum_k J_k^T (lambda_k n_k + tau_k t_k)``, with
    Coulomb's conditions at every contact.

    Parameters
    ----------
    support : SupportDistribution
        Slider supports, in the frame of ``contacts``.
    contacts : sequence of PusherContact
    mu : float
        Pusher-slider friction coefficient.
    tol : float
        Clarabel tolerances.
    max_iterations : int
        Cap on fixed-point iterations (damped after the first half).
    fixed_point_rtol : float
        Relative change of the bounds that ends the iteration.
    atol : float
        Relative accuracy of the force-balance check.

    Raises
    ------
    ValidationError
        If the slider can turn without dissipation (all its support at one
        point whose line to the contact leaves the friction cone, or
        ``mu = 0`` at the support): there is no quasistatic motion.
    SolverError
        If the fixed point is not reached.
    CertificateError
        If the force balance or Coulomb's conditions fail the check.

    Examples
    --------
    >>> from mechmanip.convex.limit_surface import point_supports
    >>> bar = point_supports([[-1, 0], [1, 0]], [1, 1], 1.0)
    >>> m = minimum_power_motion(bar, [PusherContact([0, -0.5], [0, 1], [0, 1])], 0.5)
    >>> m.twist.round(9) + 0.0, m.modes       # a centred push translates the barbell
    (array([0., 1., 0.]), 'f')
    """
    cts = list(contacts)
    if not cts:
        raise ValidationError("Expected at least one pusher contact")
    m = as_friction(mu)
    if support.mu == 0.0:
        raise ValidationError(
            "Expected support friction mu > 0, got 0: a frictionless slider offers no "
            "resistance and has no quasistatic motion"
        )
    # start above the answer: the support's friction bounds the pushing force's scale
    bounds = np.full(len(cts), m * support.mu * support.total_force)
    scale_u = max(float(np.max([np.linalg.norm(c.velocity) for c in cts])), 1e-300)
    q = np.zeros(3)
    lam = np.zeros(len(cts))
    tau = np.zeros(len(cts))
    its = 0
    prev: tuple[FloatArray, FloatArray] | None = None
    for its in range(1, max_iterations + 1):
        q, lam, tau = _solve_min_power(support, cts, bounds, tol)
        lam = np.maximum(lam, 0.0)
        resid = m * lam - bounds  # fixed point: resid = 0
        change = float(np.max(np.abs(resid)))
        ref = max(1.0, float(np.max(np.abs(m * lam))))
        if m == 0.0 or change <= fixed_point_rtol * ref:
            break
        new = bounds + resid
        if prev is not None and its < max_iterations // 2:
            # secant step per contact on resid(g) = 0, safeguarded
            dg, dr = bounds - prev[0], resid - prev[1]
            ok = np.abs(dr) > _SECANT_RTOL * ref
            sec = np.where(ok, bounds - resid * dg / np.where(ok, dr, 1.0), new)
            new = np.where(sec >= 0.0, sec, new)
        elif its >= max_iterations // 2:
            new = bounds + 0.5 * resid
        prev = (bounds, resid)
        bounds = new
    else:
        raise SolverError(
            f"Minimum-power fixed point not reached in {max_iterations} iterations "
            f"(last change {change:.3g})"
        )
    forces = np.stack([lam, tau], axis=1)
    q, forces = _polish_motion(support, cts, q, forces, m, scale_u)
    modes, residual = _check_push(support, cts, m, q, forces, scale_u, atol)
    if set(modes) == {"s"}:  # the pusher does not push: the slider stays at rest
        pushes = [float(c.normal @ c.velocity) > 1e3 * atol * scale_u for c in cts]
        if any(pushes):
            raise ValidationError(
                "Expected a slider that resists the push, got one that can turn without "
                "dissipation (all its support at one point, whose line to the contact "
                "leaves the friction cone, or mu = 0 at the support): no quasistatic motion"
            )
        q, forces = np.zeros(3), np.zeros_like(forces)
    return PushedMotion(
        frozen_copy(q + 0.0),
        frozen_copy(forces + 0.0),
        modes,
        dissipated_power(support, q) if np.any(q) else 0.0,
        residual,
        its,
    )


def _polish_motion(
    support: SupportDistribution,
    cts: Sequence[PusherContact],
    q0: FloatArray,
    forces0: FloatArray,
    mu: float,
    scale_u: float,
) -> tuple[FloatArray, FloatArray]:
    """Newton's method on the quasistatic equations in the solver's contact modes.

    Interior-point answers are accurate to about the square root of the
    solver tolerance where support speeds are small. With the modes read off
    the solution (a contact is loaded, and sticks or slides with the sense of
    its friction), the unknowns are the twist and, per loaded contact, the
    normal force (and the tangential force when it sticks); the equations are
    the force balance ``load(q) = sum_k J_k^T f_k`` and the kinematic
    conditions ``n . w = 0`` (and ``t . w = 0`` when sticking). The system is
    square, and a few damped Newton steps restore full accuracy; the polished
    answer is kept only if it reduces the residual.
    """
    keep = support.forces > 0.0
    jac = load_jacobians(support.points[keep])
    rad = support.radii[keep]
    fscale = max(support.mu * support.total_force, float(np.abs(forces0).max()), 1e-300)
    if float(np.linalg.norm(q0)) <= 1e-6 * scale_u:
        return q0, forces0  # at rest: nothing to polish
    # per loaded contact: (index, sticking?, sense of friction when sliding)
    plan: list[tuple[int, bool, float]] = []
    for k, (lam, tau) in enumerate(forces0):
        if lam <= _LOADED_RTOL * fscale:
            continue
        sticking = abs(tau) < mu * lam * (1.0 - _STICK_RTOL)
        plan.append((k, sticking, 1.0 if tau >= 0 else -1.0))

    def unpack(x: FloatArray) -> FloatArray:
        f = np.zeros_like(forces0)
        i = 3
        for k, sticking, sense in plan:
            if sticking:
                f[k] = x[i : i + 2]
                i += 2
            else:
                f[k] = (x[i], sense * mu * x[i])
                i += 1
        return f

    def system(x: FloatArray) -> tuple[FloatArray, FloatArray] | None:
        q = x[:3]
        v = jac @ q
        sp = np.linalg.norm(v, axis=1)
        if np.any(sp <= 1e-6 * max(1.0, float(np.linalg.norm(q)))):
            return None
        u = v / sp[:, None]
        load = np.einsum("nij,ni->j", jac, u * rad[:, None])
        proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]
        dload = np.einsum("n,nki,nkl,nlj->ij", rad / sp, jac, proj, jac)
        f = unpack(x)
        res = [load / fscale]
        jrows = [np.hstack([dload / fscale, np.zeros((3, x.size - 3))])]
        col = 3
        for k, sticking, sense in plan:
            ct = cts[k]
            t = _perp(ct.normal)
            jk = load_jacobians(ct.point[None])[0]
            gn = jk.T @ ct.normal  # wrench of a unit normal force
            gt = jk.T @ t
            res[0] = res[0] - (f[k, 0] * gn + f[k, 1] * gt) / fscale
            w = jk @ q - ct.velocity
            if sticking:
                jrows[0][:, col] = -gn / fscale
                jrows[0][:, col + 1] = -gt / fscale
                col += 2
                res.append(np.array([ct.normal @ w, t @ w]) / scale_u)
                rows = np.zeros((2, x.size))
                rows[0, :3] = ct.normal @ jk / scale_u
                rows[1, :3] = t @ jk / scale_u
            else:
                jrows[0][:, col] = -(gn + sense * mu * gt) / fscale
                col += 1
                res.append(np.array([ct.normal @ w]) / scale_u)
                rows = np.zeros((1, x.size))
                rows[0, :3] = ct.normal @ jk / scale_u
            jrows.append(rows)
        return np.concatenate(res), np.vstack(jrows)

    x0 = [q0]
    for k, sticking, _ in plan:
        x0.append(forces0[k] if sticking else forces0[k, :1])
    x = np.concatenate(x0)
    cur = system(x)
    if cur is None or not plan:
        return q0, forces0
    start_norm = float(np.linalg.norm(cur[0]))
    for _ in range(10):
        res, jmat = cur
        norm = float(np.linalg.norm(res))
        if norm <= 1e-14:
            break
        step, *_ = np.linalg.lstsq(jmat, -res, rcond=None)
        for _ in range(12):
            nxt = system(x + step)
            if nxt is not None and float(np.linalg.norm(nxt[0])) < norm:
                x, cur = x + step, nxt
                break
            step = 0.5 * step
        else:
            break
    if float(np.linalg.norm(cur[0])) >= start_norm:
        return q0, forces0
    return x[:3].copy(), unpack(x)


def _check_push(
    support: SupportDistribution,
    cts: Sequence[PusherContact],
    mu: float,
    q: FloatArray,
    forces: FloatArray,
    scale_u: float,
    atol: float,
) -> tuple[str, float]:
    fscale = max(support.mu * support.total_force, float(np.abs(forces).max()), 1e-300)
    wrench = np.zeros(3)
    modes = []
    for ct, (lam, tau) in zip(cts, forces, strict=True):
        t = _perp(ct.normal)
        f = lam * ct.normal + tau * t
        wrench += np.array([f[0], f[1], planar_cross(ct.point, f)])
        w = _point_velocity(q, ct.point) - ct.velocity
        wn, wt = float(w @ ct.normal), float(w @ t)
        if lam < -atol * fscale or abs(tau) > mu * lam + atol * fscale:
            raise CertificateError(f"Contact force ({lam:.3g}, {tau:.3g}) is outside the cone")
        if lam <= 10 * atol * fscale:
            modes.append("s")
            continue
        if abs(wn) > 1e3 * atol * scale_u:
            raise CertificateError(f"A loaded contact separates or penetrates (w.n = {wn:.3g})")
        if abs(wt) <= 10 * atol * scale_u:
            modes.append("f")
        else:
            if abs(tau + np.sign(wt) * mu * lam) > 1e2 * atol * fscale:
                raise CertificateError("A sliding contact's friction does not oppose its slip")
            modes.append("l" if wt > 0 else "r")
    qn = float(np.linalg.norm(q))
    if qn <= 1e3 * atol * scale_u:
        residual = 0.0
        from mechmanip.convex.limit_surface import limit_surface_gauge

        big = float(np.linalg.norm(wrench)) > 1e2 * atol * fscale
        if big and limit_surface_gauge(support, wrench) > 1.0 + 1e2 * atol:
            raise CertificateError("The slider is at rest but the pusher load exceeds friction")
        return "".join(modes), residual
    # supports slower than 1e-4 |q| count as at rest: near a facet (rotation about a
    # support) interior-point twists are accurate to about sqrt(tol) only
    loads = frictional_load(support, q, atol=1e-4)
    if loads.unique:
        residual = float(np.linalg.norm(loads.load - wrench))
        if residual > 1e2 * atol * fscale:
            raise CertificateError(f"Force balance fails: |load - pusher wrench| = {residual:.3g}")
    else:
        if not loads.contains(wrench, atol=1e2 * atol):
            raise CertificateError("Force balance fails: the pusher wrench is not on the facet")
        residual = 0.0
    return "".join(modes), residual


# ---------------------------------------------------------------------------
# Quasistatic simulation
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class PushTrajectory(ArrayValue):
    """A simulated push.

    Attributes
    ----------
    slider_poses : numpy.ndarray, shape (K + 1, 3)
        ``(x, y, theta)`` of the slider frame in the world.
    pusher_poses : numpy.ndarray, shape (K + 1, 3)
    twists : numpy.ndarray, shape (K, 3)
        Slider world twists.
    modes : tuple of str
        Contact modes per step (empty string: no contact).
    contact_counts : numpy.ndarray, shape (K,)

    Examples
    --------
    >>> from mechmanip.convex.limit_surface import polygon_support
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> path = [[0.0, -1.0 + 0.02 * k, 0.0] for k in range(11)]
    >>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.3)
    >>> np.round(traj.slider_poses[-1], 6)
    array([0. , 0.2, 0. ])
    """

    slider_poses: FloatArray
    pusher_poses: FloatArray
    twists: FloatArray
    modes: tuple[str, ...]
    contact_counts: FloatArray


def _pose_matrix(pose: FloatArray) -> FloatArray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.array([[c, -s, pose[0]], [s, c, pose[1]], [0.0, 0.0, 1.0]])


def _apply(pose: FloatArray, pts: FloatArray) -> FloatArray:
    t = _pose_matrix(pose)
    return np.asarray(pts @ t[:2, :2].T + t[:2, 2], dtype=np.float64)


def _world_twist(p0: FloatArray, p1: FloatArray, dt: float) -> FloatArray:
    """World twist taking pose p0 to p1 in time dt (exact for constant twist)."""
    dth = math.remainder(p1[2] - p0[2], 2 * math.pi)
    d = p1[:2] - p0[:2]
    if abs(dth) <= 1e-12:
        return np.array([d[0] / dt, d[1] / dt, 0.0])
    # rotation centre s of the displacement: p1 = R (p0 - s) + s
    rot = np.array([[math.cos(dth), -math.sin(dth)], [math.sin(dth), math.cos(dth)]])
    s = np.linalg.solve(np.eye(2) - rot, p1[:2] - rot @ p0[:2])
    w = dth / dt
    return np.array([w * s[1], -w * s[0], w])


def _integrate(pose: FloatArray, twist: FloatArray, dt: float) -> FloatArray:
    w = twist[2]
    if abs(w * dt) <= 1e-14:
        return np.array([pose[0] + twist[0] * dt, pose[1] + twist[1] * dt, pose[2]])
    s = np.array([-twist[1] / w, twist[0] / w])
    ang = w * dt
    rot = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]])
    xy = rot @ (pose[:2] - s) + s
    return np.array([xy[0], xy[1], pose[2] + ang])


def _point_contacts(
    poly: FloatArray, pusher_pt: FloatArray, tol: float
) -> list[tuple[FloatArray, FloatArray]]:
    """The contact of a point with a convex polygon: its nearest edge, if within ``tol``."""
    n = poly.shape[0]
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.linalg.norm(edges, axis=1)
    inward = np.stack([-edges[:, 1], edges[:, 0]], axis=1) / lengths[:, None]
    depths = np.einsum("ij,ij->i", pusher_pt - poly, inward)  # > 0 inside each edge
    k = int(np.argmin(depths))
    if depths[k] < -tol:
        return []
    s = float((pusher_pt - poly[k]) @ edges[k]) / float(lengths[k] ** 2)
    if not -_SEGMENT_ATOL <= s <= 1 + _SEGMENT_ATOL and n > 2:
        return []
    point = poly[k] + min(max(s, 0.0), 1.0) * edges[k]
    return [(point, inward[k])]


def _poly_diameter(poly: FloatArray) -> float:
    return float(np.max(np.linalg.norm(poly[:, None] - poly[None], axis=2)))


def _line_contacts(
    poly: FloatArray, a: FloatArray, b: FloatArray, normal: FloatArray, tol: float
) -> list[tuple[FloatArray, FloatArray]]:
    out: list[tuple[FloatArray, FloatArray]] = []
    e = b - a
    length2 = float(e @ e)
    for v in poly:
        gap = float((v - a) @ normal)
        s = float((v - a) @ e) / length2
        if gap <= tol and -_SEGMENT_ATOL <= s <= 1 + _SEGMENT_ATOL:
            out.append((v.copy(), normal.copy()))
    for end in (a, b):
        for pt, nrm in _point_contacts(poly, end, tol):
            if abs(float(nrm @ normal)) > 1 - _PARALLEL_ATOL and all(
                float(np.linalg.norm(pt - o[0])) > _SAME_POINT_ATOL for o in out
            ):
                out.append((pt, normal.copy()))
    return out


def simulate_pushing(
    slider: ArrayLike,
    support: SupportDistribution,
    pusher_path: ArrayLike,
    mu: float,
    *,
    pusher: ArrayLike | None = None,
    slider_pose: ArrayLike = (0.0, 0.0, 0.0),
    duration: float = 1.0,
    contact_tol: float = 1e-6,
) -> PushTrajectory:
    """Quasistatic simulation of a polygonal slider pushed along a pusher path.

    At each step the pusher's twist is the one taking its pose to the next;
    contacts are found (the pusher point on a slider edge; or, for a line
    pusher, slider vertices on the pusher's face and the face's ends on
    slider edges), the slider's twist follows from
    :func:`minimum_power_motion`, and the slider moves by the exact planar
    exponential. Penetration left by the finite step is removed by
    translating the slider along the contact normal.

    Parameters
    ----------
    slider : array_like, shape (m, 2)
        Convex polygon (counter-clockwise) in the slider frame.
    support : SupportDistribution
        Supports in the slider frame.
    pusher_path : array_like, shape (K + 1, 3)
        Pusher poses ``(x, y, theta)``.
    mu : float
        Pusher-slider friction.
    pusher : array_like, shape (2, 2), optional
        A line pusher: the ends of its face in the pusher frame, pushing
        along the face's left normal. Default: a point pusher at the pusher
        frame's origin.
    slider_pose : array_like, shape (3,)
    duration : float
        Total time of the path (twists scale with it; quasistatic motion
        does not depend on it).
    contact_tol : float
        Gap below which a contact is active.

    Examples
    --------
    >>> from mechmanip.convex.limit_surface import polygon_support
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> path = [[0.5, -1.0 + 0.05 * k, 0.0] for k in range(6)]   # off-centre point push
    >>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.3)
    >>> bool(traj.slider_poses[-1, 2] > 0), traj.modes[0]     # turns CCW, sliding
    (True, 'r')
    """
    poly = as_finite_array(slider, name="slider polygon", shape=(None, 2))
    path = as_finite_array(pusher_path, name="pusher path", shape=(None, 3))
    if path.shape[0] < 2:
        raise ShapeError("Expected a pusher path of at least 2 poses")
    m = as_friction(mu)
    pose = as_vector(slider_pose, 3, name="slider pose")
    face = None if pusher is None else as_finite_array(pusher, name="pusher face", shape=(2, 2))
    dt = as_positive(duration, name="duration") / (path.shape[0] - 1)
    poses = [pose.copy()]
    twists: list[FloatArray] = []
    modes: list[str] = []
    counts: list[int] = []
    for k in range(path.shape[0] - 1):
        qp = _world_twist(path[k], path[k + 1], dt)
        world_poly = _apply(pose, poly)
        if face is None:
            found = _point_contacts(world_poly, path[k, :2], contact_tol)
        else:
            ends = _apply(path[k], face)
            e = ends[1] - ends[0]
            found = _line_contacts(
                world_poly, ends[0], ends[1], _perp(e) / np.linalg.norm(e), contact_tol
            )
        if not found:
            twists.append(np.zeros(3))
            modes.append("")
            counts.append(0)
            poses.append(pose.copy())
            continue
        ws = support.transformed(float(pose[2]), pose[:2])
        cts = [PusherContact(p, nrm, _point_velocity(qp, p)) for p, nrm in found]
        motion = minimum_power_motion(ws, cts, m)
        q = motion.twist
        new_pose = _integrate(pose, q, dt)
        # remove penetration left by the finite step; keep loaded contacts closed
        loaded = any(mode != "s" for mode in motion.modes)
        new_poly = _apply(new_pose, poly)
        pusher_pose = path[k + 1]
        if face is None:
            depth_fix = _point_penetration(new_poly, pusher_pose[:2], close=loaded)
        else:
            ends = _apply(pusher_pose, face)
            e = ends[1] - ends[0]
            nrm = _perp(e) / np.linalg.norm(e)
            gaps = (new_poly - ends[0]) @ nrm
            s = (new_poly - ends[0]) @ e / float(e @ e)
            inside = (s >= -_SEGMENT_ATOL) & (s <= 1 + _SEGMENT_ATOL)
            depth = float(-np.min(gaps[inside])) if np.any(inside) else 0.0
            depth_fix = nrm * depth if (depth > 0 or loaded) else np.zeros(2)
        new_pose[:2] += depth_fix
        twists.append(q)
        modes.append(motion.modes)
        counts.append(len(cts))
        poses.append(new_pose)
        pose = new_pose
    return PushTrajectory(
        frozen_copy(np.array(poses)),
        frozen_copy(path.copy()),
        frozen_copy(np.array(twists).reshape(-1, 3)),
        tuple(modes),
        frozen_copy(np.array(counts, dtype=np.float64)),
    )


def _point_penetration(poly: FloatArray, pt: FloatArray, *, close: bool) -> FloatArray:
    found = _point_contacts(poly, pt, math.inf if close else 0.0)
    if not found:
        return np.zeros(2)
    p, nrm = found[0]
    depth = float((pt - p) @ nrm)
    return np.asarray(nrm * depth, dtype=np.float64) if (depth > 0 or close) else np.zeros(2)
