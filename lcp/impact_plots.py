"""Plots for chapters 9-10: Routh's impulse-space diagram and the mirror-law juggle.

:func:`plot_impulse_space` draws figures 9.3, 9.6 and 9.8: the friction-cone
edges ``It = +-mu In``, the sticking line ``ct = 0`` (s-line), the compression
line ``cn = 0`` (c-line), the levels ``Inc`` and ``(1 + e) Inc``, and the
traced impulse path, one segment per stage coloured by contact mode.
:func:`plot_juggle` draws the puck's flights and the bar at each impact;
:func:`plot_juggle_convergence` the apex heights and impact positions against
the targets.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.lcp.impact_plots import plot_impulse_space
>>> from mechmanip.lcp.routh import routh_impact
>>> ax = plot_impulse_space(routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3))
>>> ax.get_xlabel()
'$I_t$'
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from mechmanip.errors import ValidationError
from mechmanip.lcp.impact_results import RouthImpact
from mechmanip.lcp.juggling import JuggleResult
from mechmanip.plotting import axes_or_new
from mechmanip.results import Status
from mechmanip.tolerances import GEOMETRY_ATOL, IMPULSE_PLOT_FLOOR

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["MODE_COLORS", "plot_impulse_space", "plot_juggle", "plot_juggle_convergence"]

#: Colour of each contact mode in the impulse-space diagram.
MODE_COLORS: dict[str, str] = {"l": "tab:blue", "r": "tab:red", "f": "tab:green"}
_MODE_NAMES = {"l": "left sliding", "r": "right sliding", "f": "fixed (sticking)"}


def _line_in_box(
    a: float, b: float, c: float, box: tuple[float, float, float, float]
) -> tuple[list[float], list[float]] | None:
    """The segment of ``a x + b y + c = 0`` inside ``[x0, x1] x [y0, y1]``, or None."""
    x0, x1, y0, y1 = box
    pts: list[tuple[float, float]] = []
    if abs(b) > 0.0:
        for x in (x0, x1):
            y = -(a * x + c) / b
            if y0 - GEOMETRY_ATOL <= y <= y1 + GEOMETRY_ATOL:
                pts.append((x, y))
    if abs(a) > 0.0:
        for y in (y0, y1):
            x = -(b * y + c) / a
            if x0 - GEOMETRY_ATOL <= x <= x1 + GEOMETRY_ATOL:
                pts.append((x, y))
    if len(pts) < 2:
        return None
    pts.sort()
    (xa, ya), (xb, yb) = pts[0], pts[-1]
    return [xa, xb], [ya, yb]


def plot_impulse_space(
    result: RouthImpact,
    ax: Axes | None = None,
    *,
    box: tuple[float, float, float, float] | None = None,
    annotate: bool = True,
) -> Axes:
    """Routh's impulse-space diagram of one impact (Mason 2001, figures 9.3, 9.6, 9.8).

    The one impulse-space plot of mechmanip (``mechmanip.symbolic.plots.plot_impulse_space``
    is a deprecated alias of it): the result carries ``K``, ``c0`` and ``mu``.

    Parameters
    ----------
    result : RouthImpact
        From :func:`mechmanip.lcp.routh.routh_impact` (or the particle functions).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (a new figure if None).
    box : (It_min, It_max, In_min, In_max), optional
        Plotted region (default: around the path and the lines' crossings).
    annotate : bool
        Number the stages along the path and label the lines.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.routh import routh_impact
    >>> ax = plot_impulse_space(routh_impact(1, 1, (-1, -4), (-1, 0), 0.5, 3.73))
    >>> sorted(t.get_text() for t in ax.texts)
    ['$I_{nc}$', '(1+e) $I_{nc}$', '1', '2', '3', 'c-line', 's-line']
    """
    if not isinstance(result, RouthImpact):
        raise ValidationError(f"Expected a RouthImpact, got {type(result).__name__}")
    ax = axes_or_new(ax)
    K, c0, mu = result.matrix, result.initial_velocity, result.mu
    if box is None:
        pts = [np.zeros(2), result.impulse] + [s.end for s in result.stages]
        In_top = max(float(np.max([p[1] for p in pts])), IMPULSE_PLOT_FLOOR)
        if result.status is not Status.IMPACT:
            # no path: show where the lines cross the first quadrant
            lines_cross = (abs(float(c0[1])) / K[1, 1], abs(float(c0[0])) / K[0, 0])
            In_top = max(*lines_cross, IMPULSE_PLOT_FLOOR) * 2.0
        span_t = max(float(np.max(np.abs([p[0] for p in pts]))), 0.4 * In_top)
        box = (-1.3 * span_t, 1.3 * span_t, -0.1 * In_top, 1.25 * In_top)
    x0, x1, y0, y1 = box
    top = y1
    # friction cone
    ax.fill(
        [0.0, mu * top, -mu * top], [0.0, top, top], color="0.92", zorder=0, label="friction cone"
    )
    ax.plot([0.0, mu * top], [0.0, top], color="0.5", lw=0.8)
    ax.plot([0.0, -mu * top], [0.0, top], color="0.5", lw=0.8)
    lines = [
        ("s-line", (K[0, 0], K[0, 1], c0[0]), "tab:purple", "--"),
        ("c-line", (K[0, 1], K[1, 1], c0[1]), "tab:orange", "--"),
    ]
    for name, (a, b, c), color, ls in lines:
        seg = _line_in_box(float(a), float(b), float(c), box)
        if seg is not None:
            ax.plot(*seg, color=color, ls=ls, lw=1.2, label=name)
            if annotate:  # near the end, inside the box (the end itself is on its edge)
                at = (0.12 * seg[0][0] + 0.88 * seg[0][1], 0.12 * seg[1][0] + 0.88 * seg[1][1])
                ax.annotate(name, at, xytext=(3, 3), textcoords="offset points", color=color,
                            fontsize=9)  # fmt: skip
    if result.status is Status.IMPACT:
        Inc = result.compression_impulse
        ax.axhline(Inc, color="0.4", ls=":", lw=0.8)
        if annotate:
            ax.text(x0, Inc, "$I_{nc}$", va="bottom", fontsize=9)
        if result.law == "poisson" and result.e > 0.0:  # plastic: the same line
            ax.axhline((1 + result.e) * Inc, color="0.2", ls=":", lw=1.0)
            if annotate:
                ax.text(x0, (1 + result.e) * Inc, "(1+e) $I_{nc}$", va="bottom", fontsize=9)
        seen: set[str] = set()
        for k, s in enumerate(result.stages, start=1):
            label = None if s.mode in seen else _MODE_NAMES[s.mode]
            seen.add(s.mode)
            ax.plot(
                [s.start[0], s.end[0]],
                [s.start[1], s.end[1]],
                color=MODE_COLORS[s.mode],
                lw=2.4 if s.phase == "compression" else 1.6,
                marker="o",
                ms=3,
                label=label,
            )
            if annotate:
                mid = (s.start + s.end) / 2
                ax.annotate(
                    f"{k}",
                    (float(mid[0]), float(mid[1])),
                    xytext=(4, 0),
                    textcoords="offset points",
                    fontsize=9,
                    color=MODE_COLORS[s.mode],
                )
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(0.0, color="k", lw=0.5)
    ax.set_xlabel("$I_t$")
    ax.set_ylabel("$I_n$")
    modes = result.modes or "no impact"
    ax.set_title(f"{result.law}, e = {result.e:g}, mu = {mu:g}: {modes}")
    ax.legend(fontsize=8, loc="best")
    return ax


def plot_juggle(
    result: JuggleResult,
    ax: Axes | None = None,
    *,
    samples: int = 40,
    bar_length: float | None = None,
    every: int = 1,
) -> Axes:
    """The puck's flights and the bar at the impacts of a mirror-law juggle (section 10.2).

    Parameters
    ----------
    result : JuggleResult
        From :func:`mechmanip.lcp.juggling.juggle`.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    samples : int
        Points per flight.
    bar_length : float, optional
        Drawn length of the bar on the puck's side of the pivot (default 1.3
        times the target position; a stub of 15 % is drawn on the other side).
    every : int
        Draw the bar at every ``every``-th impact.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
    >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.7, 0.8), (0, 0), impacts=6)
    >>> len(plot_juggle(run).lines) >= 1 + 6
    True
    """
    if not isinstance(result, JuggleResult):
        raise ValidationError(f"Expected a JuggleResult, got {type(result).__name__}")
    if every < 1:
        raise ValidationError(f"Expected every >= 1, got {every}")
    ax = axes_or_new(ax)
    _, xy = result.trajectory(samples) if len(result.times) else (None, result.states[:1, :2])
    ax.plot(xy[:, 0], xy[:, 1], color="tab:blue", lw=1.0, label="puck centre")
    L = 1.3 * result.law.x_target if bar_length is None else float(bar_length)
    cmap_n = max(len(result.bar_angles), 1)
    for k, theta in enumerate(result.bar_angles):
        if k % every:
            continue
        shade = 0.85 - 0.65 * k / cmap_n
        ax.plot(
            [-0.15 * L * math.cos(theta), L * math.cos(theta)],
            [-0.15 * L * math.sin(theta), L * math.sin(theta)],
            color=str(shade),
            lw=1.0,
            label="bar at impact" if k == 0 else None,
        )
    if len(result.times):
        hits = result.states[1:, :2]
        ax.plot(hits[:, 0], hits[:, 1], "o", color="tab:red", ms=3, label="impacts")
    ax.plot([0.0], [0.0], "k^", ms=7, label="pivot")
    ax.axvline(result.law.x_target, color="tab:green", ls=":", lw=0.8, label="target x")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x")
    ax.set_ylabel("y (up the plane)")
    ax.set_title(f"mirror-law juggle: {len(result.times)} impacts, {result.stats.status}")
    ax.legend(fontsize=8, loc="upper right")
    return ax


def plot_juggle_convergence(result: JuggleResult, ax: Axes | None = None) -> Axes:
    """Apex heights and impact positions per impact, against the mirror law's targets.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
    >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.7, 0.8), (0, 0), impacts=6)
    >>> len(plot_juggle_convergence(run).lines)
    4
    """
    if not isinstance(result, JuggleResult):
        raise ValidationError(f"Expected a JuggleResult, got {type(result).__name__}")
    ax = axes_or_new(ax)
    k = np.arange(len(result.states))
    ax.plot(k, result.apex_heights, "o-", ms=3, color="tab:blue", label="apex height")
    ax.axhline(result.law.energy / result.gravity, color="tab:blue", ls=":", lw=0.8)
    ax.plot(k, result.states[:, 0], "s-", ms=3, color="tab:red", label="x after impact")
    ax.axhline(result.law.x_target, color="tab:red", ls=":", lw=0.8)
    ax.set_xlabel("impact")
    ax.set_ylabel("height, position")
    ax.set_title("convergence to the periodic juggle")
    ax.legend(fontsize=8)
    return ax
