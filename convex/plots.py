"""Plots of limit surfaces and pushing (Mason 2001, figures 6.15, 7.10-7.19).

Every function takes ``ax=None`` (a new figure is made) and returns the axes.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.convex.limit_surface import barbell
>>> ax = plot_limit_surface_section(barbell(), (0, 2), count=16)
>>> ax.get_xlabel(), ax.get_ylabel()
('fx', 'n')
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip.convex.ic_bounds import push_bounds
from mechmanip.convex.limit_surface import (
    EllipsoidLimitSurface,
    SupportDistribution,
    frictional_load,
    limit_surface_facets,
    limit_surface_section,
)
from mechmanip.convex.push_simulation import PushTrajectory
from mechmanip.convex.stable_pushing import StablePushingRegion
from mechmanip.errors import ValidationError
from mechmanip.geometry import Polygon
from mechmanip.plotting import axes_or_new
from mechmanip.typing import ArrayLike
from mechmanip.validation import as_finite_array, as_vector

__all__ = [
    "plot_ic_bounds",
    "plot_limit_surface",
    "plot_limit_surface_section",
    "plot_push_trajectory",
    "plot_stable_pushing_region",
]

_LABELS = ("fx", "fy", "n")

# plot_push_plan draws a plan of the planning layer: it moved there (one release).
__getattr__ = module_getattr(
    "mechmanip.convex.plots",
    {"plot_push_plan": ("mechmanip.planning.push_plots", "plot_push_plan")},
)


def _outline(slider: Polygon | ArrayLike) -> Any:
    """Vertices of a slider outline given as a Polygon or as an array."""
    if isinstance(slider, Polygon):
        return slider.vertices
    return as_finite_array(slider, name="slider", shape=(None, 2))


def plot_limit_surface_section(
    support: SupportDistribution,
    axes: tuple[int, int] = (0, 2),
    *,
    count: int = 120,
    ellipsoid: EllipsoidLimitSurface | None = None,
    ax: Any = None,
) -> Any:
    """Plot the section of the limit set by a coordinate plane through the origin.

    ``axes`` picks the plane's coordinates (0 = fx, 1 = fy, 2 = n); the
    barbell's ``(0, 2)`` section is the square of figure 6.15 and the dinner
    plate's is the curve of exercise 6.8. An ``ellipsoid`` (exercise 6.6)
    adds its section as a dashed curve (valid when its centre is the origin).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.convex.limit_surface import barbell, fit_ellipsoid
    >>> ax = plot_limit_surface_section(barbell(), count=8, ellipsoid=fit_ellipsoid(barbell()))
    >>> len(ax.lines)
    2
    """
    sec = limit_surface_section(support, axes, count=count)
    i, j = axes
    ax = axes_or_new(ax)
    closed = np.vstack([sec, sec[:1]])
    ax.plot(closed[:, i], closed[:, j], "-", color="C0", label="limit surface")
    if ellipsoid is not None:
        t = np.linspace(0, 2 * math.pi, 200)
        radii = np.array([ellipsoid.a, ellipsoid.a, ellipsoid.c])
        ax.plot(radii[i] * np.cos(t), radii[j] * np.sin(t), "--", color="C1", label="ellipsoid fit")
    ax.set_xlabel(_LABELS[i])
    ax.set_ylabel(_LABELS[j])
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="upper right", fontsize="small")
    return ax


def plot_limit_surface(
    support: SupportDistribution, *, count: int = 40, facets: bool = True, ax: Any = None
) -> Any:
    """Plot the limit surface in ``(fx, fy, n)`` space as a mesh of loads (figure 6.15).

    Loads of the twists on a latitude-longitude grid of the unit sphere are
    drawn as a wire-frame; with ``facets=True`` the facets of discrete
    supports (rotations about a support) are filled.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.convex.limit_surface import barbell
    >>> ax = plot_limit_surface(barbell(), count=8)
    >>> ax.name, len(ax.collections)
    ('3d', 5)
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax = axes_or_new(ax, "3d")
    lat = np.linspace(-math.pi / 2, math.pi / 2, count)
    lon = np.linspace(0, 2 * math.pi, 2 * count)
    grid = np.zeros((count, 2 * count, 3))
    for a, phi in enumerate(lat):
        for b, th in enumerate(lon):
            q = np.array(
                [math.cos(phi) * math.cos(th), math.cos(phi) * math.sin(th), math.sin(phi)]
            )
            grid[a, b] = frictional_load(support, q).load
    ax.plot_wireframe(grid[..., 0], grid[..., 1], grid[..., 2], linewidth=0.4, color="C0")
    if facets:
        t = np.linspace(0, 2 * math.pi, 48)
        disc = np.stack([np.cos(t), np.sin(t)])
        for f in limit_surface_facets(support):
            rim = f.loads.load[:, None] + f.loads.disc_axes[0] @ disc
            ax.add_collection3d(Poly3DCollection([rim.T], alpha=0.5, color="C3"))
    ax.set_xlabel("fx")
    ax.set_ylabel("fy")
    ax.set_zlabel("n")
    return ax


def plot_ic_bounds(
    contact_point: ArrayLike,
    center: ArrayLike,
    radius: float,
    *,
    support_region: ArrayLike | None = None,
    force: ArrayLike | None = None,
    extent: float | None = None,
    ax: Any = None,
) -> Any:
    """Plot Peshkin's tip line, the bisector and (given a force) the vertical strip.

    Figures 7.11-7.13: the circumscribing disc about the centre of friction,
    the tip line dual to the contact, the perpendicular bisector, and the
    strip of the line of action.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> ax = plot_ic_bounds([0.5, -1], [0, 0], 2 ** 0.5, support_region=sq, force=[0, 1])
    >>> {"tip line", "bisector", "strip"} <= {line.get_label() for line in ax.lines}
    True
    """
    from matplotlib.patches import Circle
    from matplotlib.patches import Polygon as Patch

    p = as_vector(contact_point, 2, name="contact point")
    c = as_vector(center, 2, name="center")
    strip = push_bounds(p, c, radius)
    ax = axes_or_new(ax)
    big = 4.0 * radius if extent is None else extent
    u = strip.axis / float(np.linalg.norm(strip.axis))
    w = np.array([-u[1], u[0]])
    norm_u = float(np.linalg.norm(strip.axis))
    for value, label, style in ((strip.lower, "tip line", "C3-"), (strip.upper, "bisector", "C2-")):
        base = c + u * value / norm_u
        seg = np.array([base - big * w, base + big * w])
        ax.plot(seg[:, 0], seg[:, 1], style, label=label)
    ax.add_patch(Circle(tuple(c), radius, fill=False, linestyle=":", color="0.5"))
    if support_region is not None:
        reg = as_finite_array(support_region, name="support region", shape=(None, 2))
        ax.add_patch(Patch(reg, closed=True, alpha=0.3, color="0.6"))
        if force is not None:
            f = as_vector(force, 2, name="force")
            fu = f / float(np.linalg.norm(f))
            fw = np.array([-fu[1], fu[0]])
            proj = reg @ fu
            for k, value in enumerate((proj.min(), proj.max())):
                base = fu * value
                seg = np.array([base - big * fw, base + big * fw])
                ax.plot(seg[:, 0], seg[:, 1], "C0--", label="strip" if k == 0 else "_strip")
    ax.plot(*p, "ko", label="contact")
    ax.plot(*c, "k+", label="centre of friction")
    ax.set_xlim(c[0] - big, c[0] + big)
    ax.set_ylim(c[1] - big, c[1] + big)
    ax.set_aspect("equal")
    ax.legend(loc="upper left", fontsize="small", framealpha=0.8)
    return ax


def plot_stable_pushing_region(
    region: StablePushingRegion,
    *,
    slider: Polygon | ArrayLike | None = None,
    window: float | None = None,
    ax: Any = None,
) -> Any:
    """Plot the stable pushing centres of figure 7.19 (``+`` centres blue, ``-`` red).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.convex.pushing import stable_pushing_region
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> r = stable_pushing_region([[-2, -1], [2, -1]], [0, 1], 0.5, rect)
    >>> ax = plot_stable_pushing_region(r, slider=rect)
    >>> len(ax.patches) == len(r.pieces) + 1
    True
    """
    from matplotlib.patches import Polygon as Patch

    ax = axes_or_new(ax)
    size = float(window) if window is not None else region.extent / 5.0
    if size <= 0:
        raise ValidationError(f"Expected a positive window, got {window!r}")
    labelled: set[int] = set()
    for sign, poly in region.pieces:
        color = "C0" if sign > 0 else "C3"
        name = "+ centres (counter-clockwise)" if sign > 0 else "- centres (clockwise)"
        ax.add_patch(
            Patch(
                poly,
                closed=True,
                alpha=0.35,
                color=color,
                linewidth=0,
                label=name if sign not in labelled else "_" + name,
            )
        )
        labelled.add(sign)
        # a +/- mark inside the visible part of the piece
        lo, hi = region.center - 0.9 * size, region.center + 0.9 * size
        visible = np.clip(poly, lo, hi).mean(axis=0)
        ax.text(
            *visible,
            "+" if sign > 0 else "\N{MINUS SIGN}",
            color=color,
            fontsize=16,
            ha="center",
            va="center",
            fontweight="bold",
        )
    if slider is not None:
        sl = _outline(slider)
        ax.add_patch(Patch(sl, closed=True, fill=False, color="k"))
    seg = region.contact_segment
    ax.plot(seg[:, 0], seg[:, 1], "k-", linewidth=3, label="contact")
    ax.plot(*region.center, "k+", label="centre of friction")
    if region.translation_angles is not None:
        for k, ang in enumerate(region.translation_angles):
            d = np.array([math.cos(ang), math.sin(ang)])
            pts = np.array([region.center, region.center + 0.5 * size * d])
            label = "stable translation directions" if k == 0 else "_translation"
            ax.plot(pts[:, 0], pts[:, 1], "g:", label=label)
    ax.set_xlim(region.center[0] - size, region.center[0] + size)
    ax.set_ylim(region.center[1] - size, region.center[1] + size)
    ax.set_aspect("equal")
    ax.legend(loc="lower left", fontsize="small", framealpha=0.8)
    return ax


def plot_push_trajectory(
    trajectory: PushTrajectory,
    slider: Polygon | ArrayLike,
    *,
    pusher: ArrayLike | None = None,
    every: int = 1,
    ax: Any = None,
) -> Any:
    """Plot the slider's outline and the pusher along a simulated push.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.convex.limit_surface import polygon_support
    >>> from mechmanip.convex.pushing import simulate_pushing
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> path = [[0.3, -1.0 + 0.1 * k, 0.0] for k in range(4)]
    >>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.2)
    >>> len(plot_push_trajectory(traj, sq).lines)
    5
    """
    poly = _outline(slider)
    face = None if pusher is None else as_finite_array(pusher, name="pusher", shape=(2, 2))
    if every < 1:
        raise ValidationError(f"Expected every >= 1, got {every!r}")
    ax = axes_or_new(ax)
    poses = trajectory.slider_poses
    for k in range(0, poses.shape[0], every):
        x, y, th = poses[k]
        rot = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
        outline = poly @ rot.T + np.array([x, y])
        closed = np.vstack([outline, outline[:1]])
        ax.plot(closed[:, 0], closed[:, 1], "-", color="C0", alpha=0.3 + 0.7 * k / len(poses))
    pp = trajectory.pusher_poses
    if face is None:
        ax.plot(pp[:, 0], pp[:, 1], "k.-", label="pusher")
    else:
        for k in range(0, pp.shape[0], every):
            x, y, th = pp[k]
            rot = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
            seg = face @ rot.T + np.array([x, y])
            ax.plot(seg[:, 0], seg[:, 1], "k-", linewidth=2)
    ax.set_aspect("equal", adjustable="datalim")
    return ax
