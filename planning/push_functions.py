"""Push and squeeze functions of a polygonal part (Mason 2001, section 7.4; figure 7.23).

Conventions
-----------
Angles as in :mod:`mechmanip.planning.radius_functions` (``theta`` is the
pusher's angle relative to the part).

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
* The **squeeze function** of a frictionless parallel-jaw gripper is built
  from the diameter function as the push function is from the radius function
  (exercise 7.14).

Examples
--------
>>> from mechmanip.planning.push_functions import push_function
>>> p = push_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
>>> p.order, float(p(0.3))
(2, 0.0)
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.planning.radius_functions import (
    ANGLE_ATOL,
    TWO_PI,
    PiecewiseSinusoid,
    diameter_function,
    part_hull,
    radius_function,
    wrap_angle,
)
from mechmanip.tolerances import ORIENTING_SYMMETRY_ATOL
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = [
    "PlanAction",
    "TransferFunction",
    "push_function",
    "rotational_symmetry",
    "squeeze_function",
    "transfer_function",
]


class PlanAction(enum.Enum):
    """What a plan's actions are: square pushes or frictionless parallel-jaw squeezes.

    Examples
    --------
    >>> PlanAction("squeeze")
    <PlanAction.SQUEEZE: 'squeeze'>
    """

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
        return wrap_angle(out).reshape(t.shape)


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
    polygon: ArrayLike, centre: ArrayLike = (0.0, 0.0), *, atol: float = ORIENTING_SYMMETRY_ATOL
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
    hull = part_hull(polygon) - as_vector(centre, 2, name="centre")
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
