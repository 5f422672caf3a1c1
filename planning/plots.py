"""Matplotlib drawings for chapter 4: C-obstacles, grids, graphs, searched nodes and paths.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them; none calls ``plt.show``. Matplotlib is
imported when a function is called.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.planning.plots import plot_polygons
>>> ax = plot_polygons([[[0, 0], [1, 0], [0, 1]]])
>>> len(ax.patches)
1
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.planning.cspace import CSpaceSlices, Geometry, OccupancyGrid
from mechmanip.planning.orienting import (
    ANGLE_ATOL,
    OrientingPlan,
    PiecewiseSinusoid,
    TransferFunction,
    diameter_function,
    push_function,
    radius_function,
    squeeze_function,
)
from mechmanip.planning.search import BFPResult, NHPResult
from mechmanip.planning.visibility import VisibilityGraph
from mechmanip.plotting import axes_or_new
from mechmanip.typing import ArrayLike

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from mechmanip.convex.assembly import PegInHole

__all__ = [
    "plot_bfp",
    "plot_cspace_slices",
    "plot_diameter_function",
    "plot_nhp",
    "plot_occupancy_grid",
    "plot_path",
    "plot_peg_in_hole",
    "plot_polygons",
    "plot_push_function",
    "plot_radius_function",
    "plot_squeeze_function",
    "plot_visibility_graph",
]


def _rings(polygons: Any) -> list[tuple[np.ndarray, list[np.ndarray]]]:
    """Exterior and hole rings of polygons given as arrays or shapely geometries."""
    if hasattr(polygons, "geom_type"):
        geoms = list(getattr(polygons, "geoms", [polygons]))
    elif isinstance(polygons, np.ndarray) and polygons.ndim == 2:
        geoms = [polygons]
    else:
        geoms = list(polygons)
        if geoms and not hasattr(geoms[0], "geom_type") and np.ndim(geoms[0]) == 1:
            geoms = [np.asarray(geoms, dtype=float)]
    out = []
    for g in geoms:
        if hasattr(g, "geom_type"):
            if g.geom_type != "Polygon" or g.is_empty:
                continue
            out.append(
                (
                    np.asarray(g.exterior.coords, dtype=float),
                    [np.asarray(r.coords, dtype=float) for r in g.interiors],
                )
            )
        else:
            out.append((np.asarray(g, dtype=float), []))
    return out


def plot_polygons(
    polygons: ArrayLike | Sequence[ArrayLike] | Geometry,
    ax: Axes | None = None,
    *,
    color: str = "0.6",
    edgecolor: str = "k",
    alpha: float = 0.8,
    label: str | None = None,
) -> Axes:
    """Fill polygons (obstacles or C-obstacles; arrays or shapely geometries, holes kept).

    Examples
    --------
    >>> import shapely
    >>> ring = shapely.Point(0, 0).buffer(1).difference(shapely.Point(0, 0).buffer(0.5))
    >>> ax = plot_polygons(ring)
    >>> len(ax.patches)
    1
    """
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path

    ax = axes_or_new(ax)
    first = True
    for exterior, holes in _rings(polygons):
        verts, codes = [], []
        for ring in [exterior, *holes]:
            r = np.vstack([ring, ring[:1]]) if not np.array_equal(ring[0], ring[-1]) else ring
            verts.append(r)
            codes += [Path.MOVETO] + [Path.LINETO] * (len(r) - 2) + [Path.CLOSEPOLY]
        patch = PathPatch(
            Path(np.vstack(verts), codes),
            facecolor=color,
            edgecolor=edgecolor,
            alpha=alpha,
            label=label if first else None,
        )
        ax.add_patch(patch)
        first = False
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def plot_path(
    path: ArrayLike,
    ax: Axes | None = None,
    *,
    color: str = "C3",
    label: str | None = "path",
) -> Axes:
    """Draw a planar path (the first two coordinates of each row) with its end points marked.

    Examples
    --------
    >>> ax = plot_path([[0, 0], [1, 1], [2, 0]])
    >>> len(ax.lines)
    1
    """
    ax = axes_or_new(ax)
    p = np.asarray(path, dtype=float)
    if p.size:
        ax.plot(p[:, 0], p[:, 1], "-", color=color, lw=2, label=label)
        ax.scatter(p[[0, -1], 0], p[[0, -1], 1], color=color, zorder=3)
    return ax


def plot_visibility_graph(
    graph: VisibilityGraph,
    ax: Axes | None = None,
    *,
    path: ArrayLike | None = None,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry | None = None,
) -> Axes:
    """Draw a visibility graph (figure 4.1), optionally its obstacles and a shortest path.

    Examples
    --------
    >>> from mechmanip.planning.visibility import visibility_shortest_path
    >>> box = [[1, -1], [2, -1], [2, 1], [1, 1]]
    >>> r = visibility_shortest_path([box], [0, 0], [3, 0.5])
    >>> ax = plot_visibility_graph(r.graph, path=r.path, obstacles=[box])
    >>> len(ax.collections) >= 2
    True
    """
    from matplotlib.collections import LineCollection

    ax = axes_or_new(ax)
    if obstacles is not None:
        plot_polygons(obstacles, ax)
    segs = graph.nodes[graph.edges] if graph.edges.size else np.zeros((0, 2, 2))
    ax.add_collection(LineCollection(list(segs), colors="C0", linewidths=0.6, alpha=0.6))
    ax.scatter(graph.nodes[:, 0], graph.nodes[:, 1], s=10, color="C0")
    for k, name in ((0, "start"), (1, "goal")):
        ax.annotate(name, graph.nodes[k], textcoords="offset points", xytext=(4, 4))
    if path is not None:
        plot_path(path, ax)
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def plot_occupancy_grid(
    grid: OccupancyGrid,
    ax: Axes | None = None,
    *,
    degrees: bool = False,
    visited: ArrayLike | None = None,
    cmap: str = "Greys",
) -> Axes:
    """Show a 2-D occupancy grid (occupied dark), e.g. the two-link arm C-space of figure 4.5.

    Parameters
    ----------
    grid : OccupancyGrid
        A two-dimensional grid; axis 0 is drawn horizontally.
    degrees : bool
        Label the axes in degrees (for joint angles).
    visited : array_like of bool, optional
        Cells to shade as searched nodes.

    Examples
    --------
    >>> from mechmanip.planning.cspace import two_link_cspace
    >>> ax = plot_occupancy_grid(two_link_cspace([1, 1], [[[1.5, -.2], [2, -.2], [2, .2]]],
    ...                                          (24, 24)), degrees=True)
    >>> len(ax.images)
    1
    """
    if len(grid.shape) != 2:
        from mechmanip.errors import ShapeError

        raise ShapeError(f"Expected a 2-D occupancy grid, got shape {grid.shape}")
    ax = axes_or_new(ax)
    scale = 180.0 / np.pi if degrees else 1.0
    extent = (
        grid.lower[0] * scale,
        grid.upper[0] * scale,
        grid.lower[1] * scale,
        grid.upper[1] * scale,
    )
    ax.imshow(
        grid.occupied.T.astype(float),
        origin="lower",
        extent=extent,
        cmap=cmap,
        vmin=0,
        vmax=1.25,
        interpolation="nearest",
    )
    if visited is not None:
        v = np.asarray(visited, dtype=bool)
        c = grid.centers()[v] * scale
        ax.scatter(c[:, 0], c[:, 1], s=2, color="C1", alpha=0.4, label="searched")
    ax.set_aspect("auto")
    return ax


def plot_bfp(result: BFPResult, grid: OccupancyGrid, ax: Axes | None = None) -> Axes:
    """Draw a BFP search: the grid, the searched (visited) cells and the path found.

    Examples
    --------
    >>> from mechmanip.planning.cspace import polygon_grid
    >>> from mechmanip.planning.search import best_first_planner
    >>> g = polygon_grid([[[4, 0], [6, 0], [6, 7], [4, 7]]], [0, 0], [10, 10], (20, 20))
    >>> ax = plot_bfp(best_first_planner(g, [1, 1], [9, 1]), g)
    >>> len(ax.lines)
    1
    """
    ax = plot_occupancy_grid(grid, ax, visited=result.visited)
    if result.path.size:
        plot_path(result.path, ax)
    ax.set_aspect("equal")
    return ax


def plot_nhp(
    result: NHPResult,
    ax: Axes | None = None,
    *,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry | None = None,
    robot: ArrayLike | None = None,
    every: int = 1,
) -> Axes:
    """Draw an NHP search: generated configurations, the path, and headings or robot outlines.

    Parameters
    ----------
    result : NHPResult
        Configurations ``(x, y, theta)``.
    obstacles : optional
        Obstacles to fill.
    robot : array_like, shape (n, 2), optional
        A robot polygon to outline at every ``every``-th path configuration;
        without it, headings are drawn as arrows.
    every : int
        Stride of the outlines or arrows.

    Examples
    --------
    >>> from mechmanip.planning.search import nonholonomic_planner, unicycle_actions
    >>> r = nonholonomic_planner([0, 0, 0], [0, 1, 0], unicycle_actions(), lambda q: False,
    ...                          dt=0.25, resolution=[0.1, 0.1, 0.1])
    >>> ax = plot_nhp(r)
    >>> len(ax.lines) >= 1
    True
    """
    from mechmanip.planning.cspace import place_polygon

    ax = axes_or_new(ax)
    if obstacles is not None:
        plot_polygons(obstacles, ax)
    g = result.generated
    if g.size:
        ax.scatter(g[:, 0], g[:, 1], s=2, color="C1", alpha=0.3, label="generated")
    p = result.path
    if p.size:
        plot_path(p, ax)
        stride = max(1, int(every))
        if robot is not None:
            for q in p[::stride]:
                outline = place_polygon(robot, q)
                ax.fill(outline[:, 0], outline[:, 1], fill=False, edgecolor="C0", lw=0.8)
        elif p.shape[1] >= 3:
            s = p[::stride]
            ax.quiver(s[:, 0], s[:, 1], np.cos(s[:, 2]), np.sin(s[:, 2]), color="C0", width=0.004)
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def plot_cspace_slices(
    slices: CSpaceSlices,
    ax: Axes | None = None,
    *,
    degrees: bool = True,
    color: str = "C0",
) -> Axes:
    """Stack the theta slices of a rotating robot's C-obstacle in 3-D (figure 4.4).

    Examples
    --------
    >>> from mechmanip.planning.cspace import cspace_slices
    >>> tri, box = [[0, 0], [1, 0], [0, 0.5]], [[2, 0], [3, 0], [3, 1]]
    >>> s = cspace_slices(tri, box, np.linspace(0, 6, 12))
    >>> ax = plot_cspace_slices(s)
    >>> ax.name
    '3d'
    """
    ax = axes_or_new(ax, projection="3d")
    scale = 180.0 / np.pi if degrees else 1.0
    for theta, poly in zip(slices.thetas, slices.polygons, strict=True):
        ring = np.vstack([poly, poly[:1]])
        ax.plot(ring[:, 0], ring[:, 1], np.full(len(ring), theta * scale), color=color, lw=0.7)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("theta (deg)" if degrees else "theta")  # type: ignore[attr-defined]
    return ax


def _sinusoid_plot(
    f: PiecewiseSinusoid, ax: Axes | None, samples: int, show_vertices: bool, label: str
) -> Axes:
    ax = axes_or_new(ax)
    t = np.linspace(0.0, 2 * np.pi, samples)
    if show_vertices:
        # the individual sinusoids whose maximum is the function (figure 7.22)
        for w in np.unique(np.round(f.vectors, 12), axis=0):
            ax.plot(t, w[0] * np.sin(t) - w[1] * np.cos(t), color="0.75", lw=0.8)
    ax.plot(t, f(t), color="C0", lw=2, label=label)
    ax.set_xlim(0.0, 2 * np.pi)
    _pi_ticks(ax, "x")
    ax.set_xlabel("theta (pusher relative to part)")
    ax.set_ylabel(label)
    return ax


def _pi_ticks(ax: Axes, which: str) -> None:
    """Ticks at multiples of pi / 2 on ``[0, 2 pi]``, labelled in units of pi."""
    ticks = np.arange(5) * 0.5 * np.pi
    labels = ["0", "pi/2", "pi", "3pi/2", "2pi"]
    if which == "x":
        ax.set_xticks(ticks, labels)
    else:
        ax.set_yticks(ticks, labels)


def _mark_equilibria(ax: Axes, f: PiecewiseSinusoid, tf: TransferFunction) -> None:
    ax.plot(tf.stable, f(tf.stable), "o", color="C2", label="stable (minimum)")
    ax.plot(tf.unstable, f(tf.unstable), "x", color="C3", mew=2, label="unstable (maximum)")
    ax.legend(loc="best", fontsize="small")


def plot_radius_function(
    polygon: ArrayLike,
    centre: ArrayLike = (0.0, 0.0),
    ax: Axes | None = None,
    *,
    samples: int = 721,
    show_sinusoids: bool = True,
) -> Axes:
    """Draw the radius function and the vertex sinusoids it is the maximum of (figure 7.22).

    Stable orientations (minima) are marked with dots, unstable ones (maxima)
    with crosses.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    centre : array_like, shape (2,)
        Centre of friction.
    ax : matplotlib.axes.Axes, optional
    samples : int
        Number of angles drawn on ``[0, 2 pi]``.
    show_sinusoids : bool
        Also draw each vertex's sinusoid (grey).

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> ax = plot_radius_function([[-2, -1], [2, -1], [2, 1], [-2, 1]])
    >>> len(ax.lines)  # 4 sinusoids, the function, the stable and unstable marks
    7
    """
    f = radius_function(polygon, centre)
    ax = _sinusoid_plot(f, ax, samples, show_sinusoids, "radius")
    _mark_equilibria(ax, f, push_function(polygon, centre))
    return ax


def plot_diameter_function(
    polygon: ArrayLike, ax: Axes | None = None, *, samples: int = 721
) -> Axes:
    """Draw the diameter function with its stable (dots) and unstable (crosses) orientations.

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    ax : matplotlib.axes.Axes, optional
    samples : int
        Number of angles drawn on ``[0, 2 pi]``.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> ax = plot_diameter_function([[0, -4], [6, -4], [-6, 8]])
    >>> len(ax.lines)
    3
    """
    f = diameter_function(polygon)
    ax = _sinusoid_plot(f, ax, samples, False, "diameter")
    _mark_equilibria(ax, f, squeeze_function(polygon))
    return ax


def _steps(tf: TransferFunction, ax: Axes | None, plan: OrientingPlan | None, label: str) -> Axes:
    ax = axes_or_new(ax)
    two_pi = 2 * np.pi
    for s, e, d, ident in zip(tf.starts, tf.ends, tf.destinations, tf.identity, strict=True):
        for shift in (-two_pi, 0.0, two_pi):
            a, b = s + shift, e + shift
            if b < 0.0 or a > two_pi:
                continue
            if ident:
                ax.plot([a, b], [a, b], color="C1", lw=2)
            else:
                ax.plot([a, b], [d + shift, d + shift], color="C0", lw=2)
                ax.plot([a], [d + shift], "o", color="C0", ms=4)  # closed left end
                ax.plot([b], [d + shift], "o", mfc="white", color="C0", ms=4)  # open right
    if plan is not None:
        for i, (lo, hi) in enumerate(plan.intervals):
            if hi - lo < plan.period - ANGLE_ATOL:
                lo_w = lo % two_pi
                ax.axvspan(lo_w, lo_w + (hi - lo), alpha=0.15, color=f"C{2 + i % 6}")
    ax.set_xlim(0.0, two_pi)
    ax.set_ylim(-0.05 * two_pi, 1.05 * two_pi)  # steps at 0 and 2 pi stay visible
    _pi_ticks(ax, "x")
    _pi_ticks(ax, "y")
    ax.grid(True, lw=0.5, alpha=0.5)
    ax.set_xlabel("theta before")
    ax.set_ylabel(label)
    ax.set_aspect("equal")
    return ax


def plot_push_function(
    polygon: ArrayLike,
    centre: ArrayLike = (0.0, 0.0),
    ax: Axes | None = None,
    *,
    plan: OrientingPlan | None = None,
) -> Axes:
    """Draw the push function as steps (figure 7.23); optionally shade a plan's intervals.

    Steps are drawn closed on the left (filled dot) and open on the right
    (hollow dot); identity pieces (flats of the radius function) are
    diagonal segments. With ``plan``, the intervals ``Theta_i`` narrower than
    a period are shaded (figures 7.24-7.25).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    centre : array_like, shape (2,)
        Centre of friction.
    ax : matplotlib.axes.Axes, optional
    plan : OrientingPlan, optional

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> from mechmanip.planning.orienting import plan_pushes
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> ax = plot_push_function(rect, plan=plan_pushes(rect))
    >>> len(ax.patches) >= 1
    True
    """
    return _steps(push_function(polygon, centre), ax, plan, "push(theta)")


def plot_squeeze_function(
    polygon: ArrayLike, ax: Axes | None = None, *, plan: OrientingPlan | None = None
) -> Axes:
    """Draw the squeeze function of a frictionless parallel-jaw gripper (exercise 7.14).

    Parameters
    ----------
    polygon : array_like, shape (n, 2)
    ax : matplotlib.axes.Axes, optional
    plan : OrientingPlan, optional
        A squeeze plan whose intervals are shaded.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> ax = plot_squeeze_function([[0, -4], [6, -4], [-6, 8]])
    >>> len(ax.lines) > 0
    True
    """
    return _steps(squeeze_function(polygon), ax, plan, "squeeze(theta)")


def plot_peg_in_hole(
    peg: PegInHole,
    ax: Axes | None = None,
    *,
    length: float = 3.0,
    insertion: ArrayLike | None = None,
    cone_length: float = 1.0,
    forces: ArrayLike | None = None,
) -> Axes:
    """Draw a peg in two-point contact with its friction cones and Simunovic's point (7.27-7.29).

    With ``insertion`` (a force direction), the line of action through the
    top of the peg, the bounded edge(s) of the :func:`jamming_strip` of that
    direction (usually through P, see :func:`simunovic_point`), and the
    stretch of the peg's axis where a compliance centre would jam (red) are
    drawn (figure 7.30).
    With ``forces`` (shape ``(2, 2)``, e.g. ``PegAnalysis.contact_forces``),
    the contact forces are drawn as arrows at the contacts (exercise 7.18).

    Parameters
    ----------
    peg : PegInHole
    ax : matplotlib.axes.Axes, optional
        A new figure, wide enough for the legend, when None.
    length : float
        Length of the peg drawn from its tip.
    insertion : array_like, shape (2,), optional
        Direction of the insertion force.
    cone_length : float
        Length of the friction-cone edges (and of the largest force arrow).
    forces : array_like, shape (2, 2), optional
        Contact forces at the tip and mouth contacts.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> from mechmanip.convex.assembly import peg_in_hole
    >>> ax = plot_peg_in_hole(peg_in_hole(1.0, 1.3, 1.2, 0.3), insertion=[-0.5, -1.0])
    >>> len(ax.patches)
    1
    """
    from matplotlib.patches import Polygon as MplPolygon

    from mechmanip.convex.assembly import jamming_strip, rcc_axis_interval, simunovic_point

    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure(figsize=(8.0, 5.5)).add_subplot()  # room for the legend
    half = 0.5 * peg.hole_width
    depth = 1.5 * length
    wall = 0.6 * peg.hole_width
    for k, sx in enumerate((-1.0, 1.0)):
        ax.plot(
            [sx * (half + wall), sx * half, sx * half],
            [0.0, 0.0, -depth],
            color="k",
            lw=2,
            label="hole" if k == 0 else None,
        )
    ax.add_patch(
        MplPolygon(peg.peg_corners(length), closed=True, fc="C0", alpha=0.4, ec="C0", label="peg")
    )
    first = True
    for c in peg.contacts:
        for g in c.wrench_generators():
            e = g[:2] / np.linalg.norm(g[:2])
            ax.plot(
                *np.c_[c.point, c.point + cone_length * e],
                color="C1",
                label="friction cone edges" if first else None,
            )
            first = False
    if forces is not None:
        fs = np.asarray(forces, dtype=float).reshape(2, 2)
        largest = float(np.max(np.linalg.norm(fs, axis=1)))
        scale = cone_length / max(largest, float(np.finfo(float).tiny))
        for c, fc in zip(peg.contacts, fs, strict=True):
            ax.annotate(
                "",
                xy=(float(c.point[0] + scale * fc[0]), float(c.point[1] + scale * fc[1])),
                xytext=(float(c.point[0]), float(c.point[1])),
                arrowprops={"arrowstyle": "->", "color": "C2", "lw": 2},
            )
        ax.plot([], [], color="C2", lw=2, label="contact forces")
    p = simunovic_point(peg) if insertion is None else simunovic_point(peg, insertion)
    ax.plot([p[0]], [p[1]], "s", color="C3", label="Simunovic's point P")
    ax.annotate("P", (float(p[0]), float(p[1])), textcoords="offset points", xytext=(6, -12))
    if insertion is not None:
        f = np.asarray(insertion, dtype=float)
        f = f / np.linalg.norm(f)
        top = peg.tip + length * peg.axis
        ax.plot(*np.c_[top - length * f, top + length * f], "--", color="C4", label="force at top")
        strip = jamming_strip(peg, f)
        drawn = False
        for v in strip.vertices:
            if np.all(np.isfinite(v)):
                ax.plot(
                    *np.c_[v - 1.2 * length * f, v + 1.2 * length * f],
                    ":",
                    color="C3",
                    label=None if drawn else "edge of the jamming strip",
                )
                drawn = True
        lo, hi = rcc_axis_interval(peg, f)
        lo, hi = max(lo, 0.0), min(hi, length)
        if lo < hi:
            ax.plot(
                *np.c_[peg.tip + lo * peg.axis, peg.tip + hi * peg.axis],
                color="C3",
                lw=4,
                label="compliance centres that jam",
            )
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax
