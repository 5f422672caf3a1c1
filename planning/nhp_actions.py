"""Action sets and collision checks for the nonholonomic planner (Mason 2001, 2.5, 4.2; ex. 2.4).

The book's unicycle (roll forward or back, turn in place; the rolling
constraint of eq. 2.9 holds on every step), the refrigerator walked on its
feet (exercise 2.4) and a collision predicate for planar robots among
polygons, all for :func:`mechmanip.planning.nhp.nonholonomic_planner`.

Examples
--------
>>> import numpy as np
>>> from mechmanip.planning.nhp_actions import unicycle_actions
>>> [a.name for a in unicycle_actions()]
['forward', 'reverse', 'left', 'right']
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import shapely

from mechmanip.errors import ShapeError
from mechmanip.planning.cobstacles import Geometry, obstacle_geometry, place_polygon
from mechmanip.planning.nhp import Action
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector

__all__ = [
    "collision_checker",
    "refrigerator_actions",
    "refrigerator_feet",
    "unicycle_actions",
    "unicycle_constraint",
]


def unicycle_constraint(configuration: ArrayLike, velocity: ArrayLike) -> float:
    """The unicycle's sideways velocity ``xdot sin(theta) - ydot cos(theta)`` (zero when rolling).

    Parameters
    ----------
    configuration : array_like, shape (3,)
        ``(x, y, theta)``.
    velocity : array_like, shape (3,)
        ``(xdot, ydot, thetadot)`` (or a displacement along a straight roll).

    Returns
    -------
    float

    References
    ----------
    Mason 2001, section 2.5, eq. 2.9.

    Examples
    --------
    >>> unicycle_constraint([0, 0, 0], [1, 0, 0]), unicycle_constraint([0, 0, 0], [0, 1, 0])
    (0.0, -1.0)
    """
    q = as_vector(configuration, 3, name="configuration")
    v = as_vector(velocity, 3, name="velocity")
    return float(v[0] * math.sin(q[2]) - v[1] * math.cos(q[2]))


def unicycle_actions(
    speed: float = 1.0, turn_rate: float = 1.0, *, turn_cost: float = 0.5
) -> tuple[Action, ...]:
    """The book's unicycle actions: roll forward, roll back, turn left, turn right (section 4.2).

    Configurations are ``(x, y, theta)``. Rolling for time ``t`` moves
    ``speed t`` along the heading; turning spins in place by ``turn_rate t``.
    Both are integrated exactly, so every step satisfies the rolling
    constraint (eq. 2.9). Costs per unit time are ``speed`` for rolling and
    ``turn_cost * turn_rate`` for turning.

    Parameters
    ----------
    speed, turn_rate : float
        Positive rates.
    turn_cost : float
        Cost of turning per radian (default 0.5, a length scale).

    Returns
    -------
    tuple of Action
        ``forward``, ``reverse``, ``left``, ``right``.

    Examples
    --------
    >>> fwd = unicycle_actions()[0]
    >>> fwd.name, fwd.step(np.array([0.0, 0.0, np.pi / 2]), 2.0)[:2].round(12) + 0.0
    ('forward', array([0., 2.]))
    """
    v = as_positive(speed, name="speed")
    om = as_positive(turn_rate, name="turn_rate")
    tc = as_positive(turn_cost, name="turn_cost")

    def roll(sign: float) -> Callable[[FloatArray, float], FloatArray]:
        def step(q: FloatArray, t: float) -> FloatArray:
            th = float(q[2])
            return np.array(
                [q[0] + sign * v * t * math.cos(th), q[1] + sign * v * t * math.sin(th), th]
            )

        return step

    def turn(sign: float) -> Callable[[FloatArray, float], FloatArray]:
        def step(q: FloatArray, t: float) -> FloatArray:
            return np.array([q[0], q[1], q[2] + sign * om * t])

        return step

    return (
        Action("forward", roll(1.0), v),
        Action("reverse", roll(-1.0), v),
        Action("left", turn(1.0), tc * om),
        Action("right", turn(-1.0), tc * om),
    )


def refrigerator_feet(width: float, depth: float) -> FloatArray:
    """Body-frame positions of a refrigerator's four feet, at the corners of its footprint.

    Examples
    --------
    >>> refrigerator_feet(2, 1)
    array([[-1. , -0.5],
           [ 1. , -0.5],
           [ 1. ,  0.5],
           [-1. ,  0.5]])
    """
    w = as_positive(width, name="width") / 2
    h = as_positive(depth, name="depth") / 2
    return np.array([[-w, -h], [w, -h], [w, h], [-w, h]])


def refrigerator_actions(width: float, depth: float, pivot_rate: float = 1.0) -> tuple[Action, ...]:
    """Walking a refrigerator: rotate about one of its four feet, either way (exercise 2.4).

    Configurations are ``(x, y, theta)`` of the footprint's centre. Rotating
    about foot ``f`` (body frame) by ``phi = pivot_rate t`` keeps the foot's
    world position ``p + R(theta) f`` fixed: ``theta' = theta + phi``,
    ``p' = p + R(theta) f - R(theta') f``. The cost of a step is the distance
    the centre travels along its arc, ``|f| |phi|`` (cost rate ``|f| pivot_rate``).

    Parameters
    ----------
    width, depth : float
        Footprint of the refrigerator (the feet are at its corners).
    pivot_rate : float
        Rotation rate about the pivot foot (rad per unit time).

    Returns
    -------
    tuple of Action
        Eight actions named ``"foot{i}+"`` / ``"foot{i}-"``, ``i = 0..3``.

    References
    ----------
    Mason 2001, exercise 2.4; exercises 4.8-4.9.

    Examples
    --------
    >>> acts = refrigerator_actions(2, 1)
    >>> acts[0].name, acts[0].step(np.zeros(3), np.pi).round(12) + 0.0  # half turn about (-1, -0.5)
    ('foot0+', array([-2.        , -1.        ,  3.14159265]))
    """
    feet = refrigerator_feet(width, depth)
    rate = as_positive(pivot_rate, name="pivot_rate")

    def pivot(f: FloatArray, sign: float) -> Callable[[FloatArray, float], FloatArray]:
        def step(q: FloatArray, t: float) -> FloatArray:
            th0 = float(q[2])
            th1 = th0 + sign * rate * t
            c0, s0, c1, s1 = math.cos(th0), math.sin(th0), math.cos(th1), math.sin(th1)
            x = q[0] + (c0 - c1) * f[0] - (s0 - s1) * f[1]
            y = q[1] + (s0 - s1) * f[0] + (c0 - c1) * f[1]
            return np.array([x, y, th1])

        return step

    out = []
    for i, f in enumerate(feet):
        radius = float(np.linalg.norm(f))
        for sign, tag in ((1.0, "+"), (-1.0, "-")):
            out.append(Action(f"foot{i}{tag}", pivot(f, sign), radius * rate))
    return tuple(out)


def collision_checker(
    robot: ArrayLike,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry = (),
    *,
    workspace: ArrayLike | Geometry | None = None,
    clearance: float = 0.0,
) -> Callable[[FloatArray], bool]:
    """A predicate ``collides(q)`` for a planar robot at ``q = (x, y)`` or ``(x, y, theta)``.

    The robot (a polygon relative to its reference point, or a single point
    ``[[0, 0]]``), grown by ``clearance``, collides when it touches an
    obstacle or leaves the workspace polygon.

    Parameters
    ----------
    robot : array_like, shape (n, 2)
        Robot polygon (``n >= 3``) or one point (``n = 1``).
    obstacles : polygons or shapely geometry, optional
    workspace : polygon or shapely geometry, optional
        Region the robot must stay inside (closed).
    clearance : float
        Distance the robot must keep from obstacles and walls (default 0).

    Returns
    -------
    callable

    Examples
    --------
    >>> collides = collision_checker([[0, 0]], [[[1, -1], [2, -1], [2, 1], [1, 1]]], clearance=0.5)
    >>> collides(np.array([0.4, 0.0])), collides(np.array([0.6, 0.0]))
    (False, True)
    """
    r = as_finite_array(robot, name="robot")
    if r.ndim != 2 or r.shape[1] != 2 or (r.shape[0] != 1 and r.shape[0] < 3):
        raise ShapeError(
            f"Expected robot as an array of shape (n, 2) with n = 1 or n >= 3, got {r.shape}"
        )
    margin = as_positive(clearance, name="clearance", allow_zero=True)
    has_obstacles = not (isinstance(obstacles, Sequence) and len(obstacles) == 0)
    geom = obstacle_geometry(obstacles) if has_obstacles else shapely.GeometryCollection()
    shapely.prepare(geom)
    room = None
    if workspace is not None:
        room = obstacle_geometry(workspace)
        shapely.prepare(room)

    def collides(q: FloatArray) -> bool:
        placed = place_polygon(r, q)
        body = shapely.Point(placed[0]) if placed.shape[0] == 1 else shapely.Polygon(placed)
        if margin > 0:
            body = body.buffer(margin)
        if has_obstacles and geom.intersects(body):
            return True
        return bool(room is not None and not room.covers(body))

    return collides
