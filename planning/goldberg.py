"""Goldberg's plans of square pushes and squeezes that orient a part (Mason 2001, section 7.4).

Plans are backward-chained interval algorithms (section 7.4, figures
7.24-7.25) in the possibilistic model: a set of possible orientations is
represented by a conservative interval, and each push must map the current
interval into the next one strictly. The plan is returned as pusher angles
``beta_i`` in a fixed frame, starting with ``beta_1 = 0``; the final
orientation is unique up to the period of the push (or squeeze) function,
which is reported together with the rotational symmetry of the part. Every
plan is a :class:`~mechmanip.results.Decision` re-checked against the push
function itself (:func:`check_orienting_plan`) before it is returned.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.goldberg import plan_pushes
>>> plan = plan_pushes([[-2, -1], [2, -1], [2, 1], [-2, 1]])
>>> len(plan.pusher_angles), plan.symmetry_order, plan.holds
(2, 2, True)
>>> float(abs(plan.pusher_angles[1] - plan.pusher_angles[0]) / np.pi)
0.25
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.planning.push_functions import (
    PlanAction,
    TransferFunction,
    push_function,
    rotational_symmetry,
    squeeze_function,
)
from mechmanip.planning.radius_functions import ANGLE_ATOL, TWO_PI, part_hull, wrap_angle
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import ORIENTING_CHECK_INSET, ORIENTING_PLAN_MARGIN
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_positive, frozen_copy

__all__ = [
    "PLAN_MARGIN",
    "OrientingPlan",
    "check_orienting_plan",
    "execute_plan",
    "plan_orienting",
    "plan_pushes",
    "plan_squeezes",
]

#: Default slack (radians) by which each image must be narrower than the next
#: interval in a plan: the plan tolerates orientation errors of half of it
#: (:data:`mechmanip.tolerances.ORIENTING_PLAN_MARGIN`).
PLAN_MARGIN: float = ORIENTING_PLAN_MARGIN


@dataclass(frozen=True, slots=True, eq=False)
class OrientingPlan(Decision, ArrayValue):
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
    status : Status
        :attr:`Status.FOUND` (``HOLDS``) when ``Theta_1`` is the whole circle:
        every initial orientation is oriented up to ``period`` (the re-checked
        certificate is the chain of intervals); :attr:`Status.LIMIT` when the
        intervals stopped growing first (numerically; the plan then orients
        the orientations of ``Theta_1`` only).
    action : PlanAction
    stats : SolverStats
        ``solver="goldberg"``, ``status`` ``"complete"`` or ``"stalled"``,
        ``iterations`` the number of intervals, ``seconds`` the time to plan
        and re-check.

    The decision is :attr:`holds` (``status in POSITIVE``); ``complete`` is
    its deprecated old name.

    Examples
    --------
    >>> plan = plan_pushes([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> plan.holds, plan.status, round(plan.period / np.pi, 12)
    (True, <Status.HOLDS: 'holds'>, 1.0)
    """

    pusher_angles: FloatArray
    intervals: FloatArray
    images: FloatArray
    margins: FloatArray
    final_orientation: float
    period: float
    symmetry_order: int
    part_symmetry: int
    status: Status
    action: PlanAction
    stats: SolverStats

    def __post_init__(self) -> None:
        if not isinstance(self.status, Status):
            raise ValidationError(f"Expected status as a Status, got {self.status!r}")
        self._freeze_arrays()

    @property
    def complete(self) -> bool:
        """Deprecated: use :attr:`holds` (whether ``Theta_1`` is the whole circle)."""
        return self._deprecated_holds("complete")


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


def check_orienting_plan(
    tf: TransferFunction, plan: OrientingPlan, *, edge: float = ORIENTING_CHECK_INSET
) -> None:
    """Re-check a plan with the transfer function itself (not the planner's interval algebra).

    Every orientation of each ``Theta_i`` (sampled at the pieces it covers, ``edge``
    inside their ends) must land, relative to the next pusher, inside ``Theta_{i+1}``;
    the last action must send all of ``Theta_n`` to the final orientation.

    Parameters
    ----------
    tf : TransferFunction
        The push or squeeze function the plan was made for.
    plan : OrientingPlan
    edge : float
        Inset (radians) of the samples from the ends of the pieces.

    Raises
    ------
    CertificateError
        The plan fails the check (at the action named in the message).

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> check_orienting_plan(push_function(rect), plan_pushes(rect)) is None
    True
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
       circle modulo the period (status ``FOUND``), or when it no longer
       grows (status ``LIMIT``).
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
    >>> plan.holds, plan.period == 2 * np.pi, plan.stats.solver
    (True, True, 'goldberg')
    """
    started = time.perf_counter()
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
        Status.FOUND if complete else Status.LIMIT,
        tf.action,
        SolverStats("goldberg", "complete" if complete else "stalled", n),
    )
    check_orienting_plan(tf, plan)
    seconds = time.perf_counter() - started
    return dataclasses.replace(plan, stats=dataclasses.replace(plan.stats, seconds=seconds))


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
    >>> plan.holds, round(plan.period / np.pi, 12)
    (True, 1.0)
    """
    tf = squeeze_function(polygon)
    hull = part_hull(polygon)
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
        phi = wrap_angle(beta - tf(beta - phi))
    return np.asarray(phi, dtype=np.float64)
