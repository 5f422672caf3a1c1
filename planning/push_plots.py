"""Plots of stable pushing plans (Mason 2001, section 7.3, figure 7.20).

The function takes ``ax=None`` (a new figure is made) and returns the axes.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.planning.push_planning import plan_stable_pushes
>>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
>>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 2, 0], dt=1.0)
>>> plot_push_plan(plan).get_aspect()
1.0
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from mechmanip.errors import ValidationError
from mechmanip.planning.push_planning import PushPlan
from mechmanip.plotting import axes_or_new
from mechmanip.typing import ArrayLike
from mechmanip.validation import as_finite_array, as_vector

__all__ = ["plot_push_plan"]


def plot_push_plan(
    plan: PushPlan,
    obstacles: Sequence[ArrayLike] = (),
    *,
    goal: ArrayLike | None = None,
    per_step: int = 1,
    ax: Any = None,
) -> Any:
    """Plot a stable pushing plan (figure 7.20): obstacles, slider outlines, pusher.

    Obstacles are grey patches; the slider's outline is drawn at every
    ``per_step``-th fraction of each NHP step (darker later), the pusher as a
    thick segment on the pushed edge at the same instants, the path of the
    contact midpoint as a dashed line, and the goal outline in red.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.planning.push_planning import plan_stable_pushes
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 3, 0], dt=1.0)
    >>> ax = plot_push_plan(plan, goal=[0, 3, 0])
    >>> len(ax.lines)    # 4 outlines, 4 pusher segments, the contact path, the goal
    10
    """
    from matplotlib.patches import Polygon as Patch

    if not isinstance(per_step, int) or per_step < 1:
        raise ValidationError(f"Expected per_step >= 1, got {per_step!r}")
    ax = axes_or_new(ax)
    for k, ob in enumerate(obstacles):
        pts = as_finite_array(ob, name=f"obstacles[{k}]", shape=(None, 2))
        ax.add_patch(
            Patch(pts, closed=True, color="0.55", label="obstacle" if k == 0 else "_obstacle")
        )
    poly = plan.slider
    seg = plan.region.contact_segment
    mid = seg.mean(axis=0)

    def place(q: Any, pts: Any) -> Any:
        rot = np.array([[math.cos(q[2]), -math.sin(q[2])], [math.sin(q[2]), math.cos(q[2])]])
        return pts @ rot.T + q[:2]

    poses = plan.sample(per_step) if plan.holds else np.zeros((0, 3))
    for k, q in enumerate(poses):
        outline = place(q, np.vstack([poly, poly[:1]]))
        shade = 0.25 + 0.75 * k / max(1, len(poses) - 1)
        ax.plot(
            outline[:, 0],
            outline[:, 1],
            "-",
            color="C0",
            alpha=shade,
            label="slider" if k == 0 else "_slider",
        )
        blade = place(q, seg)
        ax.plot(
            blade[:, 0],
            blade[:, 1],
            "-",
            color="k",
            linewidth=3,
            label="pusher" if k == 0 else "_pusher",
        )
    if poses.shape[0]:
        track = np.array([place(q, mid[None, :])[0] for q in poses])
        ax.plot(track[:, 0], track[:, 1], "k--", linewidth=0.8, label="contact path")
    if goal is not None:
        qg = as_vector(goal, 3, name="goal")
        outline = place(qg, np.vstack([poly, poly[:1]]))
        ax.plot(outline[:, 0], outline[:, 1], "r-", linewidth=1.5, label="goal")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.legend(loc="best", fontsize="small", framealpha=0.8)
    return ax
