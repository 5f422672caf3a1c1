"""Stable edge-edge pushing: the pusher rotation centres that hold the slider (Mason 2001,
section 7.3, figures 7.15-7.19).

A pusher touching a slider along an edge, turning about a centre in the
region computed here, moves the slider with it, rigidly, whatever the support
distribution inside the support region: no slip at the contact (figures
7.15-7.16) and no roll about either end of it (figures 7.17-7.18). The region
is a union of convex polygons in the oriented plane, computed exactly by
clipping :class:`mechmanip.geometry.Polygon` by half-planes, plus an interval
of stable translation directions.

Examples
--------
>>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
>>> r = stable_pushing_region(rect[:2], [0, 1], 0.5, rect)
>>> r.contains(OrientedPoint.at_infinity([-1, 0]))     # the straight push along +y
True
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ShapeError, ValidationError
from mechmanip.geometry import Polygon, cross2, perp, polygon_area
from mechmanip.planar import OrientedPoint
from mechmanip.tolerances import GEOMETRY_ATOL, PUSH_BOUND_RTOL, PUSH_REGION_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_finite_array,
    as_friction,
    as_positive,
    as_unit_vector,
    as_vector,
    frozen_copy,
)

__all__ = ["StablePushingRegion", "stable_pushing_region"]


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

    def contains(
        self, center: OrientedPoint | ArrayLike, *, atol: float = PUSH_REGION_ATOL
    ) -> bool:
        """Whether a pusher rotation centre (an oriented point) is in the region.

        Examples
        --------
        >>> r = stable_pushing_region([[-1, -1], [1, -1]], [0, 1], 0.5,
        ...                           [[-1, -1], [1, -1], [1, 1], [-1, 1]])
        >>> r.contains(OrientedPoint.finite(-30.0, 0.0, sign=1))
        True
        """
        pt = center if isinstance(center, OrientedPoint) else OrientedPoint(np.asarray(center))
        if pt.is_at_infinity(atol=GEOMETRY_ATOL):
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
            e = np.roll(poly, -1, axis=0) - poly
            slack = atol * np.maximum(1.0, np.linalg.norm(e, axis=1))
            if np.all(cross2(e, x - poly) >= -slack):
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
        areas = np.array([polygon_area(p) for _, p in self.pieces])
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
    c = _region_center(region) if center is None else as_vector(center, 2, name="center")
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
    t = perp(n)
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
    box = Polygon.rectangle(2.0 * big, 2.0 * big, c)
    pieces: list[tuple[int, FloatArray]] = []
    min_area = GEOMETRY_ATOL * big * big
    # an end at the centre of friction: its strip -a^2 <= 0 <= 0 is the whole plane
    degenerate = min(float(np.linalg.norm(v - c)) for v in seg) <= GEOMETRY_ATOL * max(1.0, a)
    for sign in () if degenerate else (1, -1):
        base_poly: Polygon | None = box
        for v in seg:
            # condition 1 at the end v: the pusher turning about s with this sign
            # moves v with sign * perp(v - s), whose normal part is
            # sign * ((v - s) x n); it is positive iff sign * (s x n) < sign * (v x n),
            # a half-plane in s since s x n = s . (n_y, -n_x)
            coef = sign * np.array([n[1], -n[0]])
            if base_poly is not None:
                base_poly = base_poly.clip(coef, sign * float(cross2(v, n)))
        if base_poly is None or base_poly.area <= min_area:
            continue
        for mask in range(1 << len(strips)):
            # roll (condition 3, exact; see the docstring): beyond Peshkin's tip line
            # (bit 1) at one end of the contact and beyond the bisector (bit 0) at the other
            if (mask >> 2 & 1) == (mask >> 3 & 1):
                continue
            poly: Polygon | None = base_poly
            for k, (d, lo, hi) in enumerate(strips):
                if poly is None:
                    break
                poly = poly.clip(d, lo) if mask >> k & 1 else poly.clip(-d, -hi)
            if poly is None or poly.area <= min_area:
                continue
            probe = poly.centroid
            # slip: the strips containing the probe are those of directions in the cone
            line_normal = perp(c - probe)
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
            pieces.append((sign, frozen_copy(poly.vertices)))
    trans = _stable_translations(seg, n, phi, c)
    return StablePushingRegion(
        tuple(pieces), trans, frozen_copy(seg), frozen_copy(n), m, frozen_copy(c + 0.0), big
    )


def _roll_witness(
    x: FloatArray, seg: FloatArray, c: FloatArray, a: float, *, rtol: float = PUSH_BOUND_RTOL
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


def _region_center(region: FloatArray) -> FloatArray:
    """The area centroid of the support region (its points' mean when they bound no area)."""
    try:
        return np.asarray(Polygon(region).centroid, dtype=np.float64)
    except ShapeError:
        return np.asarray(region.mean(axis=0), dtype=np.float64)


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
