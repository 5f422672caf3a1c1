"""Parts orienting by square pushes and squeezes (Mason 2001, section 7.4; Goldberg 1993).

This module gathers the public names of four modules, one per topic:

* :mod:`mechmanip.planning.radius_functions`: radius and diameter functions;
* :mod:`mechmanip.planning.push_functions`: push and squeeze functions;
* :mod:`mechmanip.planning.goldberg`: Goldberg's orienting plans;
* :mod:`mechmanip.planning.orienting_simulator`: an independent simulator.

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
>>> len(plan.pusher_angles), plan.symmetry_order, plan.holds
(2, 2, True)
>>> float(abs(plan.pusher_angles[1] - plan.pusher_angles[0]) / np.pi)
0.25
"""

from __future__ import annotations

from mechmanip.planning.goldberg import (
    PLAN_MARGIN,
    OrientingPlan,
    check_orienting_plan,
    execute_plan,
    plan_orienting,
    plan_pushes,
    plan_squeezes,
)
from mechmanip.planning.orienting_simulator import simulate_plan, simulate_push, simulate_squeeze
from mechmanip.planning.push_functions import (
    PlanAction,
    TransferFunction,
    push_function,
    rotational_symmetry,
    squeeze_function,
    transfer_function,
)
from mechmanip.planning.radius_functions import (
    ANGLE_ATOL,
    PiecewiseSinusoid,
    diameter,
    diameter_function,
    radius,
    radius_function,
)

__all__ = [
    "ANGLE_ATOL",
    "PLAN_MARGIN",
    "OrientingPlan",
    "PiecewiseSinusoid",
    "PlanAction",
    "TransferFunction",
    "check_orienting_plan",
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
