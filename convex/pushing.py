"""Quasistatic pushing (Mason 2001, sections 7.2-7.3): the public names in one place.

The code lives in one module per topic; this module re-exports every public
name, so ``from mechmanip.convex.pushing import ...`` keeps working:

* :mod:`mechmanip.convex.push_lines`: the directed lines of pushing, motion
  and force, the friction-cone edges (definition 7.5) and the voting theorem
  (theorem 7.6);
* :mod:`mechmanip.convex.ic_bounds`: Peshkin's tip line, the bisector bound
  and the vertical strip bound on the instantaneous centre (section 7.3);
* :mod:`mechmanip.convex.stable_pushing`: the pusher rotation centres of
  stable edge-edge pushing (figure 7.19);
* :mod:`mechmanip.convex.minimum_power`: the slider's motion by the
  minimum-power principle (Peshkin and Sanderson 1989), an SOCP re-checked by
  a force balance against the limit surface;
* :mod:`mechmanip.convex.push_simulation`: a quasistatic simulator of a
  polygonal slider pushed by a point or a line pusher.

Planar twists are ``(vx, vy, omega)`` (velocity of the body point at the
origin); at a pusher contact ``normal`` is the unit normal along which the
pusher pushes on the slider, and the contact's tangent is the left direction
``t = (-ny, nx)``. Contact modes are ``"s"`` separate, ``"f"`` fixed
(sticking), ``"l"`` the slider slides left relative to the pusher (force on
the right edge of the friction cone), ``"r"`` right.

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

from mechmanip.convex.ic_bounds import (
    IcStrip,
    bisector_bound,
    ic_satisfies_bounds,
    peshkin_bound,
    push_bounds,
    vertical_strip_bound,
)
from mechmanip.convex.minimum_power import PushedMotion, PusherContact, minimum_power_motion
from mechmanip.convex.push_lines import (
    DirectedLine,
    Vote,
    friction_cone_edges,
    line_of_force,
    line_of_motion,
    line_of_pushing,
    voting_theorem,
)
from mechmanip.convex.push_simulation import PushTrajectory, as_slider_polygon, simulate_pushing
from mechmanip.convex.stable_pushing import StablePushingRegion, stable_pushing_region

__all__ = [
    "DirectedLine",
    "IcStrip",
    "PushTrajectory",
    "PushedMotion",
    "PusherContact",
    "StablePushingRegion",
    "Vote",
    "as_slider_polygon",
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
