"""An independent simulator of square pushes and squeezes (Mason 2001, section 7.4, theorem 7.6).

The push and squeeze functions of :mod:`mechmanip.planning.push_functions`
are tables built from the radius and diameter functions; this module checks
them (and the plans of :mod:`mechmanip.planning.goldberg`) the other way, in
the world frame: the lowest vertex (relative to the pusher) is the contact,
the sign of its lever about the centre of friction says which way the part
turns (theorem 7.6), and the rest angle is found by stepping and bisection.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.orienting_simulator import simulate_push
>>> phi = simulate_push([[-2, -1], [2, -1], [2, 1], [-2, 1]], [0.3])
>>> np.round(phi, 9).tolist()  # the long edge comes to rest on the pusher
[0.0]
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.planning.goldberg import OrientingPlan
from mechmanip.planning.push_functions import PlanAction
from mechmanip.planning.radius_functions import TWO_PI, part_hull, wrap_angle
from mechmanip.tolerances import (
    ORIENTING_OFFSET_ATOL,
    ORIENTING_PROBE_ANGLE,
    ORIENTING_SWITCH_ATOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, as_vector

__all__ = ["simulate_plan", "simulate_push", "simulate_squeeze"]


def _simulate(
    polygon: ArrayLike,
    centre: ArrayLike,
    orientations: ArrayLike,
    pusher_angle: float,
    squeeze: bool,
    step: float,
    offset_atol: float,
    switch_atol: float = ORIENTING_SWITCH_ATOL,
    bisections: int = 60,
) -> FloatArray:
    hull = part_hull(polygon)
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
            _, nl, nh = contacts(b + sg * ORIENTING_PROBE_ANGLE)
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
    return wrap_angle(phi).reshape(np.shape(orientations))


def simulate_push(
    polygon: ArrayLike,
    orientations: ArrayLike,
    pusher_angle: float = 0.0,
    centre: ArrayLike = (0.0, 0.0),
    *,
    step: float = 2e-3,
    offset_atol: float = ORIENTING_OFFSET_ATOL,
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
    offset_atol: float = ORIENTING_OFFSET_ATOL,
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
    hull = part_hull(polygon)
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
    >>> from mechmanip.planning.goldberg import plan_pushes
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
