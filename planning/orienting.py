"""Parts orienting by square pushes and squeezes (Mason 2001, section 7.4; Goldberg 1993).

Conventions
-----------
Orientations are radians. ``theta`` is the book's angle of the pusher (the
support line) *relative to the part*: the support line of direction
``(cos theta, sin theta)`` touches the part below it, with outward normal
``u(theta) = (sin theta, -cos theta)`` in the part's frame. A part at world
orientation ``phi`` pushed by a pusher at world angle ``beta`` (a flat plate
along ``(cos beta, sin beta)`` moving along its normal ``(-sin beta, cos beta)``)
has ``theta = beta - phi``, "the negative of the usual convention".

* The **radius function** ``rad(theta) = max_i (v_i - c) . u(theta)`` is the
  directed distance from the centre of friction ``c`` to the support line, a
  maximum of one sinusoid per vertex (exercise 7.9). It is negative where the
  centre lies beyond the pusher (centres outside the part, exercise 7.10).
* Under a square push the part rotates so that ``theta`` *decreases* where
  ``rad'(theta) > 0`` and increases where ``rad'(theta) < 0`` (theorem 7.6:
  the contact normal dictates the rotation; ``rad'(theta)`` is the offset of
  the contact point from the centre of friction along the pusher). Maxima are
  unstable, minima stable.
* The **push function** is piecewise constant: each step maps the interval
  between adjacent unstable orientations to the stable one it encloses. The
  steps are **closed on the left and open on the right** (the book's
  convention): an unstable orientation goes to the stable orientation on its
  right (larger ``theta``). Every equilibrium maps to itself, so a
  semi-stable orientation at the right end of a step (a sinusoid's maximum on
  a breakpoint, exercise 7.17) stays. Where the centre of friction is a vertex
  the radius function is flat on that vertex's normal cone and the push
  function is the identity there (neutral equilibria, exercise 7.15).
* The **diameter function** ``diam(theta) = rad(theta) + rad(theta + pi)`` is
  the distance between parallel supporting lines (exercise 7.11); the
  **squeeze function** of a frictionless parallel-jaw gripper is built from it
  as the push function is from the radius function (exercise 7.14).

Plans are backward-chained interval algorithms (section 7.4, figures
7.24-7.25) in the possibilistic model: a set of possible orientations is
represented by a conservative interval, and each push must map the current
interval into the next one strictly. The plan is returned as pusher angles
``beta_i`` in a fixed frame, starting with ``beta_1 = 0``; the final
orientation is unique up to the period of the push (or squeeze) function,
which is reported together with the rotational symmetry of the part.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.orienting import plan_pushes
>>> rectangle = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
>>> plan = plan_pushes(rectangle)
>>> len(plan.pusher_angles), plan.symmetry_order
(2, 2)
>>> float(abs(plan.pusher_angles[1] - plan.pusher_angles[0]) / np.pi)
0.25
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.planning.cspace import convex_hull
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector, frozen_copy

__all__ = [
    "ANGLE_ATOL",
    "PLAN_MARGIN",
    "OrientingPlan",
    "PiecewiseSinusoid",
    "PlanAction",
    "TransferFunction",
    "diameter",
    "diameter_function",
    "execute_plan",
    "plan_orienting",
    "plan_pushes",
    "plan_squeezes",
    "push_function",
    "radius",
    "radius_function",
    "rotational_symmetry",
    "simulate_plan",
    "simulate_push",
    "simulate_squeeze",
    "squeeze_function",
    "transfer_function",
]

TWO_PI = 2.0 * math.pi

#: Default tolerance on angles (radians): breakpoints closer than this merge,
#: one-sided derivatives this small (times the part's size) count as zero, and
#: periods of push functions are recognised to this accuracy.
ANGLE_ATOL: float = 1e-9

#: Default slack (radians) by which each image must be narrower than the next
#: interval in a plan: the plan tolerates orientation errors of half of it.
PLAN_MARGIN: float = 1e-6

# Angles within _WRAP_ATOL of the period wrap to 0; the reference simulator probes the
# contact just past a rest angle, by _PROBE radians.
_WRAP_ATOL = 1e-12
_PROBE = 1e-9


def _wrap(angle: ArrayLike, period: float = TWO_PI) -> FloatArray:
    """Angles reduced to ``[0, period)`` (values within 1e-12 of ``period`` become 0)."""
    a = np.mod(np.asarray(angle, dtype=np.float64), period)
    return np.asarray(np.where(a >= period - _WRAP_ATOL, 0.0, a), dtype=np.float64)


def _u(theta: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Outward normal ``u(theta) = (sin theta, -cos theta)`` of the support line."""
    return np.sin(theta), -np.cos(theta)


def _polygon(polygon: ArrayLike, name: str = "polygon") -> FloatArray:
    pts = as_finite_array(polygon, name=name, shape=(None, 2))
    if pts.shape[0] < 3:
        raise ValidationError(f"Expected {name} with at least 3 vertices, got {pts.shape[0]}")
    hull = convex_hull(pts)
    if hull.shape[0] < 3:
        raise ValidationError(f"Expected {name} with non-zero area, got collinear vertices")
    return hull


def radius(polygon: ArrayLike, theta: ArrayLike, centre: ArrayLike = (0.0, 0.0)) -> FloatArray:
    """Radius function by brute force: the maximum of the vertex sinusoids (exercise 7.9).

    ``rad(theta) = max_i (v_i - c) . (sin theta, -cos theta)``: the directed
    distance from the centre ``c`` to the support line of direction ``theta``
    (negative when ``c`` lies beyond the line, exercise 7.10).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used; order does not matter).
    theta : array_like
        Support-line angles relative to the part (any shape).
    centre : array_like, shape (2,)
        Centre of friction (reference point).

    Returns
    -------
    numpy.ndarray
        Same shape as ``theta``.

    Examples
    --------
    >>> float(radius([[-2, -1], [2, -1], [2, 1], [-2, 1]], 0.0))
    1.0
    """
    pts = as_finite_array(polygon, name="polygon", shape=(None, 2))
    c = as_vector(centre, 2, name="centre")
    t = np.asarray(theta, dtype=np.float64)
    ux, uy = _u(t[..., None])
    v = pts - c
    return np.asarray(np.max(v[:, 0] * ux + v[:, 1] * uy, axis=-1), dtype=np.float64)


def diameter(polygon: ArrayLike, theta: ArrayLike) -> FloatArray:
    """Diameter function by brute force: width between parallel support lines (exercise 7.11).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (order does not matter).
    theta : array_like
        Support-line angles relative to the part.

    Returns
    -------
    numpy.ndarray
        ``rad(theta) + rad(theta + pi)`` (independent of the reference point).

    Examples
    --------
    >>> float(diameter([[-2, -1], [2, -1], [2, 1], [-2, 1]], np.pi / 2))
    4.0
    """
    t = np.asarray(theta, dtype=np.float64)
    return np.asarray(radius(polygon, t) + radius(polygon, t + math.pi), dtype=np.float64)


@dataclass(frozen=True, slots=True, eq=False)
class PiecewiseSinusoid(ArrayValue):
    """A maximum of sinusoids ``f(theta) = w_k . u(theta)`` on pieces of the circle.

    Attributes
    ----------
    breakpoints : numpy.ndarray, shape (m,)
        Increasing angles in ``[b_0, b_0 + 2 pi)``; piece ``k`` is
        ``[breakpoints[k], breakpoints[k + 1])`` (the last one wraps).
    vectors : numpy.ndarray, shape (m, 2)
        Active vector of each piece: a vertex minus the centre (radius
        function) or a difference of two vertices (diameter function).
    kind : str
        ``"radius"`` or ``"diameter"``.

    Examples
    --------
    >>> f = radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> len(f.breakpoints), float(f(0.0))
    (4, 1.0)
    """

    breakpoints: FloatArray
    vectors: FloatArray
    kind: str

    def __post_init__(self) -> None:
        self._freeze_arrays()

    def piece(self, theta: ArrayLike) -> np.ndarray:
        """Index of the piece containing each angle (closed on the left).

        Examples
        --------
        >>> radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]]).piece([0.0, 2.0])
        array([0, 1])
        """
        t = np.asarray(theta, dtype=np.float64)
        rel = np.mod(t - self.breakpoints[0], TWO_PI)
        return np.asarray(
            np.searchsorted(self.breakpoints - self.breakpoints[0], rel, side="right") - 1
        )

    def __call__(self, theta: ArrayLike) -> FloatArray:
        """Evaluate ``f(theta)``."""
        t = np.asarray(theta, dtype=np.float64)
        w = self.vectors[self.piece(t)]
        ux, uy = _u(t)
        return np.asarray(w[..., 0] * ux + w[..., 1] * uy, dtype=np.float64)

    def derivative(self, theta: ArrayLike) -> FloatArray:
        """Right derivative ``f'(theta+) = w_k . (cos theta, sin theta)``.

        Examples
        --------
        >>> f = radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
        >>> float(f.derivative(0.1)) > 0
        True
        """
        t = np.asarray(theta, dtype=np.float64)
        w = self.vectors[self.piece(t)]
        return np.asarray(w[..., 0] * np.cos(t) + w[..., 1] * np.sin(t), dtype=np.float64)


def _envelope(
    breaks: FloatArray, candidates: FloatArray, kind: str, atol: float
) -> PiecewiseSinusoid:
    b = np.sort(np.mod(breaks, TWO_PI))
    keep = [float(b[0])]
    for x in b[1:]:
        if x - keep[-1] > atol:
            keep.append(float(x))
    if len(keep) > 1 and keep[0] + TWO_PI - keep[-1] <= atol:
        keep.pop()
    bp = np.array(keep)
    ends = np.append(bp[1:], bp[0] + TWO_PI)
    mid = 0.5 * (bp + ends)
    ux, uy = _u(mid)
    values = candidates[:, 0][None, :] * ux[:, None] + candidates[:, 1][None, :] * uy[:, None]
    vec = candidates[np.argmax(values, axis=1)]
    # merge neighbouring pieces with the same active vector
    same = np.all(np.isclose(vec, np.roll(vec, 1, axis=0), rtol=0.0, atol=1e-15), axis=1)
    if np.all(same):
        same[0] = False
    start = int(np.argmin(same))
    order = np.roll(np.arange(bp.size), -start)
    bp, vec, same = bp[order], vec[order], same[order]
    sel = ~same
    bp_out = bp[sel]
    bp_out = np.where(bp_out < bp_out[0], bp_out + TWO_PI, bp_out)
    return PiecewiseSinusoid(frozen_copy(bp_out), frozen_copy(vec[sel]), kind)


def _edge_breaks(hull: FloatArray) -> FloatArray:
    e = np.roll(hull, -1, axis=0) - hull
    normal_angle = np.arctan2(-e[:, 0], e[:, 1])  # outward normal (e_y, -e_x) of a CCW edge
    return np.asarray(normal_angle + 0.5 * math.pi, dtype=np.float64)


def radius_function(
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, atol: float = ANGLE_ATOL
) -> PiecewiseSinusoid:
    """Piecewise radius function about a centre of friction (section 7.4, figure 7.22).

    The breakpoints are exact: the support vertex changes where the support
    line is parallel to an edge, ``theta = angle(outward edge normal) + pi/2``.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used).
    centre : array_like, shape (2,)
        Centre of friction; it may lie outside the polygon (exercise 7.10).
    atol : float
        Breakpoints closer than this merge.

    Returns
    -------
    PiecewiseSinusoid

    Raises
    ------
    ValidationError
        Fewer than 3 vertices or zero area.

    Examples
    --------
    >>> f = radius_function([[0, 0], [1, 0], [1, 1], [0, 1]], centre=[0.5, 0.5])
    >>> round(float(f(0.0)), 12), round(float(f(np.pi / 4)) ** 2, 12)
    (0.5, 0.5)
    """
    hull = _polygon(polygon)
    c = as_vector(centre, 2, name="centre")
    return _envelope(_edge_breaks(hull), hull - c, "radius", atol)


def diameter_function(polygon: ArrayLike, *, atol: float = ANGLE_ATOL) -> PiecewiseSinusoid:
    """Piecewise diameter function: a maximum of sinusoids of vertex differences (ex. 7.11).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used).
    atol : float
        Breakpoints closer than this merge.

    Returns
    -------
    PiecewiseSinusoid
        Active vectors are differences of two vertices; period ``pi``.

    Examples
    --------
    >>> f = diameter_function([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> float(f(0.0)), float(f(np.pi / 2))
    (1.0, 2.0)
    """
    hull = _polygon(polygon)
    breaks = _edge_breaks(hull)
    diffs = (hull[:, None, :] - hull[None, :, :]).reshape(-1, 2)
    return _envelope(np.concatenate((breaks, breaks + math.pi)), diffs, "diameter", atol)


class PlanAction(enum.Enum):
    """What a plan's actions are."""

    PUSH = "push"
    SQUEEZE = "squeeze"


@dataclass(frozen=True, slots=True, eq=False)
class TransferFunction(ArrayValue):
    """A push or squeeze function: piecewise constant steps and identity pieces.

    Piece ``k`` covers ``[starts[k], ends[k])`` (closed left, open right; the
    last one wraps by ``2 pi``). A step maps its piece to ``destinations[k]``
    (``starts[k] <= destinations[k] <= ends[k]``); an identity piece (a flat of
    the radius function, neutral equilibria) maps every angle to itself and is
    closed on both ends. Every equilibrium maps to itself.

    Attributes
    ----------
    starts, ends, destinations : numpy.ndarray, shape (k,)
    identity : numpy.ndarray of bool, shape (k,)
    unstable : numpy.ndarray
        Unstable equilibria (maxima) in ``[0, 2 pi)``.
    action : PlanAction
    order : int
        Rotational symmetry order of the function: ``f(theta + 2 pi / order) =
        f(theta) + 2 pi / order`` (1 when there is none).

    Examples
    --------
    >>> p = push_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> p.order, p.stable.size
    (2, 4)
    """

    starts: FloatArray
    ends: FloatArray
    destinations: FloatArray
    identity: BoolArray
    unstable: FloatArray
    action: PlanAction
    order: int

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def period(self) -> float:
        """``2 pi / order``: the period of the function."""
        return TWO_PI / self.order

    @property
    def stable(self) -> FloatArray:
        """Stable orientations (destinations of steps) in ``[0, 2 pi)``, sorted."""
        d = np.mod(self.destinations[~self.identity], TWO_PI)
        return np.asarray(np.sort(d), dtype=np.float64)

    @property
    def step_widths(self) -> FloatArray:
        """Width of every piece (identity pieces included)."""
        return np.asarray(self.ends - self.starts, dtype=np.float64)

    def __call__(self, theta: ArrayLike, *, atol: float = ANGLE_ATOL) -> FloatArray:
        """Evaluate: the orientation in ``[0, 2 pi)`` after the push or squeeze.

        Examples
        --------
        >>> p = push_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
        >>> float(p(0.3))  # the long edge comes to rest on the pusher
        0.0
        """
        t = np.mod(np.asarray(theta, dtype=np.float64), TWO_PI)
        flat = t.reshape(-1)
        out = np.empty_like(flat)
        rel = np.mod(flat - self.starts[0], TWO_PI)
        k = np.searchsorted(self.starts - self.starts[0], rel, side="right") - 1
        out[:] = np.where(self.identity[k], flat, self.destinations[k])
        # identity pieces are closed on the right; equilibria map to themselves
        for j in np.flatnonzero(self.identity):
            e = np.mod(self.ends[j] - flat, TWO_PI)
            out = np.where((e <= atol) | (e >= TWO_PI - atol), flat, out)
        for d in self.destinations[~self.identity]:
            gap = np.mod(flat - d, TWO_PI)
            out = np.where(np.minimum(gap, TWO_PI - gap) <= atol, flat, out)
        return _wrap(out).reshape(t.shape)


def _sub_intervals(f: PiecewiseSinusoid, atol: float) -> list[tuple[float, float, int, bool]]:
    """Sub-intervals with a constant sign of ``f'`` and whether their left end is a zero point."""
    bp = f.breakpoints
    ends = np.append(bp[1:], bp[0] + TWO_PI)
    scale = float(np.max(np.linalg.norm(f.vectors, axis=1)))
    dtol = atol * max(scale, 1.0)
    out: list[tuple[float, float, int, bool]] = []
    for k in range(bp.size):
        s, e, w = float(bp[k]), float(ends[k]), f.vectors[k]
        amp = float(np.hypot(w[0], w[1]))
        if amp <= dtol:
            out.append((s, e, 0, True))
            continue
        gamma = math.atan2(w[1], w[0])
        cuts = []
        for z in (gamma + 0.5 * math.pi, gamma - 0.5 * math.pi):  # f' = amp cos(theta - gamma)
            z = s + math.remainder(z - s, TWO_PI)
            z = z if z >= s else z + TWO_PI
            if s + atol < z < e - atol:
                cuts.append(z)
        pts = [s, *sorted(cuts), e]
        d_prev = float(np.dot(f.vectors[k - 1], [math.cos(s), math.sin(s)]))
        d_here = float(np.dot(w, [math.cos(s), math.sin(s)]))
        for i in range(len(pts) - 1):
            a, b = pts[i], pts[i + 1]
            m = 0.5 * (a + b)
            sign = 1 if math.cos(m - gamma) > 0 else -1
            zero = i > 0 or min(abs(d_prev), abs(d_here)) <= dtol
            out.append((a, b, sign, zero))
    return out


def _arcs(f: PiecewiseSinusoid, atol: float) -> list[tuple[float, float, int]]:
    subs = _sub_intervals(f, atol)
    n = len(subs)
    # a junction is a boundary when the sign changes or the derivative vanishes there
    boundary = [subs[i][3] or subs[i][2] != subs[i - 1][2] for i in range(n)]
    if not any(boundary):
        raise ValidationError("Expected a part whose radius function has equilibria")
    first = boundary.index(True)
    subs = subs[first:] + [(a + TWO_PI, b + TWO_PI, s, z) for a, b, s, z in subs[:first]]
    boundary = boundary[first:] + boundary[:first]
    arcs: list[tuple[float, float, int]] = []
    for (a, b, s, _), is_b in zip(subs, boundary, strict=True):
        if is_b or not arcs:
            arcs.append((a, b, s))
        else:
            arcs[-1] = (arcs[-1][0], b, s)
    return arcs


def _symmetry_order(starts: FloatArray, dests: FloatArray, identity: BoolArray, atol: float) -> int:
    n = starts.size

    def close(x: FloatArray, y: float) -> bool:
        r = np.mod(x - y + math.pi, TWO_PI) - math.pi
        return bool(np.all(np.abs(r) <= 1e3 * atol))

    for k in range(n, 1, -1):
        if n % k:
            continue
        m, shift = n // k, TWO_PI / k
        idx = (np.arange(n) + m) % n
        if (
            np.array_equal(identity[idx], identity)
            and close(starts[idx] - starts, shift)
            and close(dests[idx] - dests, shift)
        ):
            return k
    return 1


def transfer_function(
    f: PiecewiseSinusoid, action: PlanAction | str = PlanAction.PUSH, *, atol: float = ANGLE_ATOL
) -> TransferFunction:
    """The push (or squeeze) function of a radius (or diameter) function (figure 7.23).

    The part rotates down the function: arcs where ``f' > 0`` move to their
    left ends, arcs where ``f' < 0`` to their right ends, flats stay.

    Parameters
    ----------
    f : PiecewiseSinusoid
    action : PlanAction or str
        Label of the result (``"push"`` or ``"squeeze"``).
    atol : float
        Angle tolerance (see :data:`ANGLE_ATOL`).

    Returns
    -------
    TransferFunction

    Examples
    --------
    >>> tf = transfer_function(radius_function([[0, 0], [1, 0], [1, 1], [0, 1]], [0.5, 0.5]))
    >>> tf.order, np.round(tf.stable / np.pi, 6).tolist()
    (4, [0.0, 0.5, 1.0, 1.5])
    """
    act = PlanAction(action)
    arcs = _arcs(f, atol)
    pieces: list[tuple[float, float, float, bool]] = []
    unstable: list[float] = []
    for i, (a, b, s) in enumerate(arcs):
        prev_sign = arcs[i - 1][2]
        if s == 0:
            pieces.append((a, b, a, True))
        elif s > 0:
            if pieces and not pieces[-1][3] and pieces[-1][2] == a and prev_sign < 0:
                pieces[-1] = (pieces[-1][0], b, a, False)  # merge the '-' then '+' valley
            else:
                pieces.append((a, b, a, False))
        else:
            pieces.append((a, b, b, False))
        if s < 0 and prev_sign > 0:
            unstable.append(a)
    # the first arc may close a valley with the last one across the wrap
    if (
        len(pieces) > 1
        and not pieces[0][3]
        and not pieces[-1][3]
        and arcs[0][2] > 0
        and arcs[-1][2] < 0
        and math.isclose(pieces[-1][2], pieces[0][0] + TWO_PI, abs_tol=atol)
        and pieces[0][2] == pieces[0][0]
    ):
        _, e0, _, _ = pieces.pop(0)
        s1, _, d1, _ = pieces.pop()
        pieces.append((s1, e0 + TWO_PI, d1, False))
    starts = np.array([p[0] for p in pieces])
    ends = np.array([p[1] for p in pieces])
    dests = np.array([p[2] for p in pieces])
    ident = np.array([p[3] for p in pieces], dtype=bool)
    shift = math.floor(starts[0] / TWO_PI) * TWO_PI
    starts, ends, dests = starts - shift, ends - shift, dests - shift
    order = _symmetry_order(starts, dests, ident, atol)
    return TransferFunction(
        frozen_copy(starts),
        frozen_copy(ends),
        frozen_copy(dests),
        ident,
        frozen_copy(np.sort(np.mod(np.array(unstable, dtype=np.float64), TWO_PI))),
        act,
        order,
    )


def push_function(
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, atol: float = ANGLE_ATOL
) -> TransferFunction:
    """Push function of a polygon under square pushes (section 7.4, figure 7.23).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    centre : array_like, shape (2,)
        Centre of friction.
    atol : float
        Angle tolerance.

    Returns
    -------
    TransferFunction
        Steps closed on the left, open on the right.

    Examples
    --------
    >>> p = push_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> np.round(p.step_widths / np.pi, 4).tolist()
    [0.2952, 0.7048, 0.2952, 0.7048]
    """
    return transfer_function(
        radius_function(polygon, centre, atol=atol), PlanAction.PUSH, atol=atol
    )


def squeeze_function(polygon: ArrayLike, *, atol: float = ANGLE_ATOL) -> TransferFunction:
    """Squeeze function of a frictionless parallel-jaw gripper (exercise 7.14).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
        Vertices (the convex hull is used).
    atol : float
        Angle tolerance.

    Returns
    -------
    TransferFunction
        Steps closed on the left, open on the right; its order is even (the
        jaws cannot tell ``theta`` from ``theta + pi``).

    Examples
    --------
    >>> s = squeeze_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> s.order, np.round(s.stable / np.pi, 6).tolist()  # period pi: the two jaws
    (2, [0.0, 0.5, 1.0, 1.5])
    """
    f = diameter_function(polygon, atol=atol)
    return transfer_function(f, PlanAction.SQUEEZE, atol=atol)


def rotational_symmetry(
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, atol: float = 1e-9
) -> int:
    """Order of the rotational symmetry of a polygon's hull about a centre (1 if none).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    centre : array_like, shape (2,)
    atol : float
        Vertex match tolerance relative to the polygon's size.

    Examples
    --------
    >>> rotational_symmetry([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    2
    >>> rotational_symmetry([[-2, -1], [2, -1], [2, 1], [-2, 1]], centre=[0.1, 0])
    1
    """
    hull = _polygon(polygon) - as_vector(centre, 2, name="centre")
    n = hull.shape[0]
    size = float(np.max(np.linalg.norm(hull, axis=1)))
    for k in range(n, 1, -1):
        if n % k:
            continue
        c, s = math.cos(TWO_PI / k), math.sin(TWO_PI / k)
        rot = hull @ np.array([[c, s], [-s, c]])
        gaps = np.linalg.norm(rot[:, None, :] - hull[None, :, :], axis=-1)
        if np.all(np.min(gaps, axis=1) <= atol * max(size, 1.0)):
            return k
    return 1


@dataclass(frozen=True, slots=True, eq=False)
class OrientingPlan(ArrayValue):
    """A Goldberg plan of square pushes or squeezes, with its interval reasoning.

    To execute it on a part whose vertices are given in its own frame, placed
    at an unknown world orientation ``phi`` (rotation about the centre of
    friction): for each ``beta`` in :attr:`pusher_angles`, push with a flat
    pusher along the world direction ``(cos beta, sin beta)``, moving along
    ``(-sin beta, cos beta)``, until the part is stable (for squeezes, close
    two parallel jaws of that direction). Afterwards ``phi`` equals
    :attr:`final_orientation` modulo :attr:`period`, whatever it was before.

    Attributes
    ----------
    pusher_angles : numpy.ndarray, shape (n,)
        ``beta_i``: the pusher (or jaw) direction of each action in a fixed
        frame, ``beta_1 = 0``.
    intervals : numpy.ndarray, shape (n, 2)
        ``[a_i, a_i + L_i]``: the interval ``Theta_i`` of ``theta`` (relative
        to the i-th pusher) that the i-th action accepts; ``Theta_1`` is the
        whole circle modulo :attr:`period`.
    images : numpy.ndarray, shape (n, 2)
        ``p(Theta_i)``: the hull of the orientations after the i-th action.
    margins : numpy.ndarray, shape (n - 1,)
        Slack ``(L_{i+1} - |p(Theta_i)|) / 2`` on each side of each image
        inside the next interval.
    final_orientation : float
        World orientation ``phi`` of the part after the plan, in ``[0, period)``.
    period : float
        The final orientation is unique modulo this angle.
    symmetry_order : int
        Rotational symmetry order of the push/squeeze function (``2 pi / period``).
    part_symmetry : int
        Rotational symmetry order of the part (about the centre of friction
        for pushes, about any point for squeezes).
    complete : bool
        True when ``Theta_1`` is the whole circle (every initial orientation is
        oriented up to ``period``).
    action : PlanAction

    Examples
    --------
    >>> plan = plan_pushes([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> plan.complete, round(plan.period / np.pi, 12)
    (True, 1.0)
    """

    pusher_angles: FloatArray
    intervals: FloatArray
    images: FloatArray
    margins: FloatArray
    final_orientation: float
    period: float
    symmetry_order: int
    part_symmetry: int
    complete: bool
    action: PlanAction

    def __post_init__(self) -> None:
        self._freeze_arrays()


def _one_period(tf: TransferFunction) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray]:
    m = tf.starts.size // tf.order
    return tf.starts[:m], tf.ends[:m], tf.destinations[:m], tf.identity[:m]


class _Unrolled:
    """A transfer function restricted to one period and unrolled over the integers."""

    def __init__(self, tf: TransferFunction) -> None:
        self.s, self.e, self.d, self.ident = _one_period(tf)
        self.m = self.s.size
        self.T = tf.period

    def piece(self, j: int) -> tuple[float, float, float, bool]:
        q, r = divmod(j, self.m)
        off = q * self.T
        return (
            float(self.s[r]) + off,
            float(self.e[r]) + off,
            float(self.d[r]) + off,
            bool(self.ident[r]),
        )

    def forward(self, j: int, limit: float) -> tuple[float, float, float, float]:
        """Widest ``(a, b)``, ``a = s_j``, ``P(b-) - P(a+) <= limit``: ``(a, b, P(a+), width)``."""
        a, _, d, ident = self.piece(j)
        v0 = a if ident else d
        y = v0 + limit
        b, last = a, v0
        for k in range(j, j + self.m + 1):
            s, e, dk, idk = self.piece(k)
            if idk:
                if e <= y:
                    b, last = e, e
                    continue
                if y > s:
                    b, last = y, y
                break
            if dk <= y:
                b, last = e, dk
                continue
            break
        b = min(b, a + self.T)
        # last <= v0 + limit by construction; clamp the rounding of (v0 + limit) - v0
        return a, b, v0, min(max(last - v0, 0.0), limit)

    def backward(self, j: int, limit: float) -> tuple[float, float, float, float]:
        """Widest ``(a, b)``, ``b = e_j``, ``P(b-) - P(a+) <= limit``: ``(a, b, P(a+), width)``."""
        _, b, d, ident = self.piece(j)
        v1 = b if ident else d
        y = v1 - limit
        a, first = b, v1
        for k in range(j, j - self.m - 1, -1):
            s, e, dk, idk = self.piece(k)
            if idk:
                if s >= y:
                    a, first = s, s
                    continue
                if y < e:
                    a, first = y, y
                break
            if dk >= y:
                a, first = s, dk
                continue
            break
        a = max(a, b - self.T)
        return a, b, first, min(max(v1 - first, 0.0), limit)

    def full_image(self) -> tuple[float, float]:
        """Smallest arc ``[c, c + w]`` (mod T) holding every value of the function."""
        spans = []
        for r in range(self.m):
            if self.ident[r]:
                spans.append((float(self.s[r]), float(self.e[r])))
            else:
                spans.append((float(self.d[r]), float(self.d[r])))
        spans = sorted(((a % self.T, a % self.T + (b - a)) for a, b in spans))
        # gaps between the covered part so far (running maximum of the ends: a point may
        # sort after a span that already covers it) and the next start, then the wrap-around
        cover = spans[0][1]
        best_gap, best_start = -math.inf, spans[0][0]
        for lo, hi in spans[1:]:
            if lo - cover > best_gap:
                best_gap, best_start = lo - cover, lo
            cover = max(cover, hi)
        if spans[0][0] + self.T - cover > best_gap:
            best_gap, best_start = spans[0][0] + self.T - cover, spans[0][0]
        return best_start, min(max(self.T - best_gap, 0.0), self.T)


def _check_plan(tf: TransferFunction, plan: OrientingPlan, edge: float = 1e-9) -> None:
    """Re-check a plan with the transfer function itself (not the planner's interval algebra).

    Every orientation of each ``Theta_i`` (sampled at the pieces it covers, ``edge``
    inside their ends) must land, relative to the next pusher, inside ``Theta_{i+1}``;
    the last action must send all of ``Theta_n`` to the final orientation.
    """
    T = plan.period
    bounds = np.concatenate((tf.starts, tf.ends))
    for i, (a, b) in enumerate(plan.intervals):
        inner = bounds[(bounds > a) & (bounds < b)]
        inner = np.concatenate((inner % TWO_PI, (inner + T) % TWO_PI))  # one period's copies
        cuts = np.unique(np.concatenate(([a, b], a + np.mod(inner - a, T))))
        cuts = cuts[(cuts >= a) & (cuts <= b)]
        cuts = cuts[np.append(True, np.diff(cuts) > 2 * edge)]
        mids = 0.5 * (cuts[1:] + cuts[:-1])
        theta = np.concatenate((mids, cuts[1:] - edge, cuts[:-1] + edge))
        phi = plan.pusher_angles[i] - tf(theta)  # world orientation after the action
        if i + 1 < len(plan.intervals):
            lo, hi = plan.intervals[i + 1]
            rel = np.mod(plan.pusher_angles[i + 1] - phi - lo, T)
            ok = bool(np.all(rel <= hi - lo + ANGLE_ATOL)) or hi - lo >= T - ANGLE_ATOL
        else:
            gap = np.mod(phi - plan.final_orientation + 0.5 * T, T) - 0.5 * T
            ok = bool(np.all(np.abs(gap) <= 1e3 * ANGLE_ATOL))
        if not ok:
            raise CertificateError(f"Orienting plan fails its re-check at action {i + 1}")


def plan_orienting(
    tf: TransferFunction,
    *,
    part_symmetry: int = 1,
    margin: float = PLAN_MARGIN,
) -> OrientingPlan:
    """Goldberg's backward-chaining interval planner (section 7.4, figures 7.24-7.25).

    1. ``Theta_n`` is the widest step of the push function.
    2. ``Theta_{n-i}`` is the widest interval whose image is narrower than
       ``Theta_{n-i+1}`` (by at least ``margin``); stop when it is the whole
       circle modulo the period, or when it no longer grows (reported as
       ``complete = False``).
    3. Pusher angles: ``beta_1 = 0`` and
       ``beta_{i+1} = beta_i + a_{i+1} + eps_i - c_i`` where ``[a_{i+1},
       a_{i+1} + L_{i+1}] = Theta_{i+1}``, ``[c_i, c_i + w_i] = p(Theta_i)`` and
       ``eps_i = (L_{i+1} - w_i) / 2`` centres each image in the next interval.

    Parameters
    ----------
    tf : TransferFunction
        Push or squeeze function.
    part_symmetry : int
        Symmetry order of the part, copied into the result.
    margin : float
        Minimum slack by which an image must be narrower than the next interval.

    Returns
    -------
    OrientingPlan
        Re-checked with the transfer function: every orientation of each
        ``Theta_i`` lands inside ``Theta_{i+1}`` relative to the next pusher,
        and ``Theta_n`` goes to the final orientation.

    Raises
    ------
    CertificateError
        The re-check fails.

    Examples
    --------
    >>> plan = plan_orienting(push_function([[0, 0], [3, 0], [1, 2]], [1.2, 0.6]))
    >>> plan.complete, plan.period == 2 * np.pi
    (True, True)
    """
    margin = as_positive(margin, name="margin")
    u = _Unrolled(tf)
    T = u.T
    steps = [j for j in range(u.m) if not u.ident[j]]
    j_best = max(steps, key=lambda j: u.e[j] - u.s[j])
    a, b, dest = float(u.s[j_best]), float(u.e[j_best]), float(u.d[j_best])
    # stages from last to first: (a, width, image start, image width)
    stages: list[tuple[float, float, float, float]] = [(a, b - a, dest, 0.0)]
    complete = b - a >= T - ANGLE_ATOL
    while not complete:
        width = stages[-1][1]
        c_full, w_full = u.full_image()
        if w_full <= width - margin:
            stages.append((c_full, T, c_full, w_full))  # a_1 is arbitrary for the whole circle
            complete = True
            break
        best: tuple[float, float, float, float] | None = None
        for j in range(u.m):
            for lo, hi, img0, w in (u.forward(j, width - margin), u.backward(j, width - margin)):
                if hi - lo >= T - ANGLE_ATOL or w > width - margin:
                    continue
                if best is None or hi - lo > best[1]:
                    best = (lo, hi - lo, img0, w)
        if best is None or best[1] <= width + margin:
            break
        stages.append(best)
    stages.reverse()
    n = len(stages)
    betas = np.zeros(n)
    margins = np.zeros(max(n - 1, 0))
    for i in range(n - 1):
        _, _, c_i, w_i = stages[i]
        a_next, l_next, _, _ = stages[i + 1]
        eps = 0.5 * (l_next - w_i)
        margins[i] = eps
        betas[i + 1] = betas[i] + a_next + eps - c_i
    final = float(np.mod(betas[-1] - stages[-1][2], T))
    if final > T - ANGLE_ATOL:
        final = 0.0
    intervals = np.array([[s[0], s[0] + s[1]] for s in stages])
    images = np.array([[s[2], s[2] + s[3]] for s in stages])
    plan = OrientingPlan(
        frozen_copy(np.mod(betas, TWO_PI)),
        frozen_copy(intervals),
        frozen_copy(images),
        frozen_copy(margins),
        final,
        T,
        tf.order,
        int(part_symmetry),
        complete,
        tf.action,
    )
    _check_plan(tf, plan)
    return plan


def plan_pushes(
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, margin: float = PLAN_MARGIN
) -> OrientingPlan:
    """Plan square pushes that orient a polygon up to symmetry (section 7.4).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    centre : array_like, shape (2,)
        Centre of friction.
    margin : float
        See :func:`plan_orienting`.

    Returns
    -------
    OrientingPlan

    Examples
    --------
    The rectangle of figures 7.22-7.25: a push, a rotation of the pusher by
    ``pi / 4`` and another push orient it up to its 180-degree symmetry.

    >>> plan = plan_pushes([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> np.round(plan.intervals[:, 1] - plan.intervals[:, 0], 4).tolist()
    [3.1416, 2.2143]
    """
    tf = push_function(polygon, centre)
    return plan_orienting(tf, part_symmetry=rotational_symmetry(polygon, centre), margin=margin)


def plan_squeezes(polygon: ArrayLike, *, margin: float = PLAN_MARGIN) -> OrientingPlan:
    """Plan frictionless parallel-jaw squeezes that orient a polygon (exercise 7.14; Goldberg).

    The final orientation is unique modulo the period of the squeeze function
    (at most ``pi``: the jaws cannot tell a part from its half-turn).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    margin : float
        See :func:`plan_orienting`.

    Returns
    -------
    OrientingPlan
        Jaw angles in :attr:`OrientingPlan.pusher_angles`.

    Examples
    --------
    >>> plan = plan_squeezes([[0, -4], [6, -4], [-6, 8]])
    >>> plan.complete, round(plan.period / np.pi, 12)
    (True, 1.0)
    """
    tf = squeeze_function(polygon)
    hull = _polygon(polygon)
    return plan_orienting(
        tf, part_symmetry=rotational_symmetry(hull, hull.mean(axis=0)), margin=margin
    )


def execute_plan(tf: TransferFunction, plan: OrientingPlan, orientations: ArrayLike) -> FloatArray:
    """Apply a plan with the push/squeeze function table: final world orientations in ``[0, 2 pi)``.

    Each action with pusher angle ``beta`` maps ``phi`` to ``beta - P(beta - phi)``.

    Parameters
    ----------
    tf : TransferFunction
        The push or squeeze function the plan was made for.
    plan : OrientingPlan
    orientations : array_like
        Initial world orientations ``phi``.

    Returns
    -------
    numpy.ndarray
        Final world orientations, same shape as ``orientations``.

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> phi = execute_plan(push_function(rect), plan_pushes(rect), np.linspace(0, 6, 7))
    >>> np.unique(np.round(np.mod(phi, np.pi), 9)).size
    1
    """
    phi = np.asarray(orientations, dtype=np.float64)
    for beta in plan.pusher_angles:
        phi = _wrap(beta - tf(beta - phi))
    return np.asarray(phi, dtype=np.float64)


def _simulate(
    polygon: ArrayLike,
    centre: ArrayLike,
    orientations: ArrayLike,
    pusher_angle: float,
    squeeze: bool,
    step: float,
    offset_atol: float,
    switch_atol: float = 1e-9,
    bisections: int = 60,
) -> FloatArray:
    hull = _polygon(polygon)
    v = hull - as_vector(centre, 2, name="centre")
    phi0 = np.asarray(orientations, dtype=np.float64).reshape(-1)
    beta = float(pusher_angle)
    size = float(np.max(np.linalg.norm(v, axis=1)))
    tol = offset_atol * max(size, 1.0)
    switch_tol = switch_atol * max(size, 1.0)
    h = as_positive(step, name="step")

    rows_cache: dict[int, np.ndarray] = {}

    def contacts(phi: FloatArray) -> tuple[FloatArray, np.ndarray, np.ndarray]:
        """Lever of the contact force(s) about the centre, and the contact vertices."""
        c, s = np.cos(phi - beta)[:, None], np.sin(phi - beta)[:, None]
        x = c * v[:, 0] - s * v[:, 1]
        y = s * v[:, 0] + c * v[:, 1]
        rows = rows_cache.setdefault(phi.size, np.arange(phi.size))
        low, high = np.argmin(y, axis=1), np.argmax(y, axis=1)
        d = x[rows, low] - (x[rows, high] if squeeze else 0.0)
        return np.asarray(d, dtype=np.float64), low, high

    def direction(phi: FloatArray) -> FloatArray:
        d = contacts(phi)[0]
        return np.asarray(np.where(np.abs(d) <= tol, 0.0, np.sign(d)), dtype=np.float64)

    def lever(phi: FloatArray, low: np.ndarray, high: np.ndarray) -> FloatArray:
        """The lever with given contact vertices (their x in the pusher's frame)."""
        c, s = np.cos(phi - beta), np.sin(phi - beta)
        d = c * v[low, 0] - s * v[low, 1]
        if squeeze:
            d = d - (c * v[high, 0] - s * v[high, 1])
        return np.asarray(d, dtype=np.float64)

    phi = phi0.copy()
    sign = direction(phi)
    lo = phi.copy()
    hi = phi.copy()
    settled = np.zeros(phi.size, dtype=bool)  # stopped exactly at a contact switch
    active = sign != 0
    moving_sign = sign.copy()
    for _ in range(math.ceil(TWO_PI / h) + 2):
        if not np.any(active):
            break
        idx = np.flatnonzero(active)
        _, low0, high0 = contacts(phi[idx])
        nxt = phi[idx] + h * moving_sign[idx]
        d_new, low1, high1 = contacts(nxt)
        new = np.where(np.abs(d_new) <= tol, 0.0, np.sign(d_new))
        flip = new != moving_sign[idx]
        keep = np.ones(idx.size, dtype=bool)
        switched = np.flatnonzero(~flip & ((low0 != low1) | (high0 != high1)))
        if switched.size:
            # an edge came flush with the pusher: if the new contact vertex's normal
            # passes through the centre, the part is in (semi-stable) equilibrium there
            a0 = phi[idx[switched]]
            sg = moving_sign[idx[switched]]
            low_changed = low0[switched] != low1[switched]
            i0 = np.where(low_changed, low0[switched], high0[switched])
            i1 = np.where(low_changed, low1[switched], high1[switched])
            dv = v[i0] - v[i1]  # the two vertices are level where sin(a) dx + cos(a) dy = 0
            root = np.arctan2(-dv[:, 1], dv[:, 0]) + beta
            root = a0 + sg * np.mod(sg * (root - a0), math.pi)
            b = root
            _, nl, nh = contacts(b + sg * _PROBE)
            stop = np.abs(lever(b, nl, nh)) <= switch_tol
            g = idx[switched[stop]]
            phi[g] = b[stop]
            settled[g] = True
            active[g] = False
            keep[switched[stop]] = False
        done = idx[flip & keep]
        lo[done], hi[done] = phi[done], nxt[flip & keep]
        active[done] = False
        move = ~flip & keep
        phi[idx[move]] = nxt[move]
    idx = np.flatnonzero((moving_sign != 0) & ~settled)
    a, b, sg = lo[idx], hi[idx], moving_sign[idx]
    for _ in range(bisections):
        mid = 0.5 * (a + b)
        same = direction(mid) == sg
        a = np.where(same, mid, a)
        b = np.where(same, b, mid)
    phi[idx] = 0.5 * (a + b)
    return _wrap(phi).reshape(np.shape(orientations))


def simulate_push(
    polygon: ArrayLike,
    orientations: ArrayLike,
    pusher_angle: float = 0.0,
    centre: ArrayLike = (0.0, 0.0),
    *,
    step: float = 2e-3,
    offset_atol: float = 1e-12,
) -> FloatArray:
    """Simulate a square push in the world frame, independently of the push-function table.

    The part (vertices about the centre of friction, at world orientation
    ``phi``) is pushed by a flat pusher at angle ``beta`` moving along its
    normal. At each orientation the lowest vertex (relative to the pusher)
    is the contact; by theorem 7.6 the part turns counter-clockwise when the
    contact lies to the right of the centre of friction (seen from the
    pusher) and clockwise when to the left. The orientation is advanced in
    steps of ``step`` until the direction reverses (an edge settles on the
    pusher, or the contact normal crosses the centre), then the rest angle is
    bisected; a contact whose normal passes within ``offset_atol`` (relative
    to the part's size) of the centre does not turn.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    orientations : array_like
        Initial world orientations ``phi``.
    pusher_angle : float
    centre : array_like, shape (2,)
    step : float
        Angular step of the integration; finer than the narrowest step of the
        push function.
    offset_atol : float

    Returns
    -------
    numpy.ndarray
        Final orientations in ``[0, 2 pi)``.

    Examples
    --------
    >>> phi = simulate_push([[-2, -1], [2, -1], [2, 1], [-2, 1]], [0.3, 2.5, 2.0])
    >>> np.round(phi, 9).tolist()  # long edge down (phi = 0 or pi), or a short edge
    [0.0, 3.141592654, 1.570796327]
    """
    return _simulate(polygon, centre, orientations, pusher_angle, False, step, offset_atol)


def simulate_squeeze(
    polygon: ArrayLike,
    orientations: ArrayLike,
    jaw_angle: float = 0.0,
    *,
    step: float = 2e-3,
    offset_atol: float = 1e-12,
) -> FloatArray:
    """Simulate a frictionless parallel-jaw squeeze (simultaneous contact), independently.

    The moment of the two jaw forces about any point is ``x_bottom - x_top``
    (the lateral offsets of the two contacts along the jaws); the part turns
    with its sign until it reverses.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    orientations : array_like
        Initial world orientations ``phi``.
    jaw_angle : float
        World direction of the jaws.
    step, offset_atol : float
        See :func:`simulate_push`.

    Returns
    -------
    numpy.ndarray
        Final orientations in ``[0, 2 pi)``.

    Examples
    --------
    >>> phi = simulate_squeeze([[-2, -1], [2, -1], [2, 1], [-2, 1]], [0.3])
    >>> np.round(phi, 9).tolist()
    [0.0]
    """
    hull = _polygon(polygon)
    return _simulate(hull, hull.mean(axis=0), orientations, jaw_angle, True, step, offset_atol)


def simulate_plan(
    polygon: ArrayLike,
    plan: OrientingPlan,
    orientations: ArrayLike,
    centre: ArrayLike = (0.0, 0.0),
    *,
    step: float = 2e-3,
) -> FloatArray:
    """Run a plan with the independent simulator (:func:`simulate_push` / :func:`simulate_squeeze`).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    plan : OrientingPlan
    orientations : array_like
        Initial world orientations ``phi``.
    centre : array_like, shape (2,)
        Centre of friction (pushes only).
    step : float
        See :func:`simulate_push`.

    Returns
    -------
    numpy.ndarray
        Final orientations in ``[0, 2 pi)``.

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> phi = simulate_plan(rect, plan_pushes(rect), np.linspace(0, 6, 7))
    >>> np.unique(np.round(np.mod(phi, np.pi), 6)).size
    1
    """
    phi = np.asarray(orientations, dtype=np.float64)
    for beta in plan.pusher_angles:
        if plan.action is PlanAction.PUSH:
            phi = simulate_push(polygon, phi, float(beta), centre, step=step)
        else:
            phi = simulate_squeeze(polygon, phi, float(beta), step=step)
    return phi
