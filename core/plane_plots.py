"""Drawings of the planar model: oriented points, centrodes, four-bars and wrench cones.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them, so drawings compose; none calls
``plt.show``. The drawings of the graphical methods (Reuleaux, moment
labeling, force dual) are in :mod:`mechmanip.graphical_plots`; both are
gathered in :mod:`mechmanip.plotting`. Matplotlib is imported when a function is called, so
``import mechmanip`` stays light.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.planar import OrientedPoint
>>> from mechmanip.plane_plots import plot_oriented_points
>>> ax = plot_oriented_points([OrientedPoint.finite(0, 0), OrientedPoint.at_infinity([1, 0])])
>>> [t.get_text() for t in ax.texts]
['+', '']
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.displacements import Centrodes
from mechmanip.errors import ValidationError
from mechmanip.linkages import four_bar_instantaneous_center, four_bar_joints
from mechmanip.oriented_plane import OrientedPoint
from mechmanip.tolerances import GEOMETRY_ATOL, PLOT_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "MINUS",
    "PLUS",
    "axes_or_new",
    "plot_centrodes",
    "plot_four_bar",
    "plot_oriented_points",
    "plot_wrench_cone",
]

#: The labels written on drawings of the oriented plane.
PLUS = "+"
MINUS = "\N{MINUS SIGN}"


def axes_or_new(ax: Axes | None = None, projection: str | None = None) -> Axes:
    """The given axes, or new axes on a new figure (``projection="3d"`` for 3-D plots).

    Every plotting function of the package takes ``ax=None`` and draws through
    this, so that users can compose plots.

    Examples
    --------
    >>> ax = axes_or_new()
    >>> axes_or_new(ax) is ax
    True
    """
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    fig = plt.figure()
    return fig.add_subplot(projection=projection) if projection else fig.add_subplot()


def plot_oriented_points(
    points: Iterable[OrientedPoint],
    ax: Axes | None = None,
    *,
    color: str = "C0",
    labels: bool = True,
    radius: float | None = None,
    atol: float = GEOMETRY_ATOL,
) -> Axes:
    """Draw points of the oriented plane in Reuleaux's style.

    Finite points are drawn at their Euclidean position, filled for the
    positive plane and hollow for the negative plane, each with a ``+`` or
    ``−`` label beside it, or one ``±`` for an antipodal pair (Mason 2001,
    figures 2.18-2.19, 5.19 and section 5.5).
    Ideal points are drawn as outward arrows on a dashed circle of radius
    ``radius`` that stands for the line at infinity (section 5.5: an ideal
    point is drawn on a circle in its direction).

    Parameters
    ----------
    points : iterable of OrientedPoint
        The points.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is created when None.
    color : str
        Matplotlib colour of the markers, labels and arrows.
    labels : bool
        Write the ``+`` / ``−`` label of each finite point.
    radius : float, optional
        Radius of the circle for ideal points; default 1.25 times the largest
        distance of a finite point from the origin (at least 1.25).
    atol : float
        Ideal-point tolerance passed to :meth:`OrientedPoint.is_finite`
        (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    matplotlib.axes.Axes
        The axes: one line per non-empty sign class (markers), one text per
        finite point when ``labels``, one arrow annotation per ideal point and
        a circle patch when there are ideal points.

    Raises
    ------
    ValidationError
        If an element is not an :class:`~mechmanip.planar.OrientedPoint`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.planar import OrientedPoint
    >>> ax = plot_oriented_points([OrientedPoint.finite(1, 0), OrientedPoint.finite(0, 1, sign=-1)])
    >>> len(ax.lines), sorted(t.get_text() for t in ax.texts)
    (2, ['+', '−'])
    """
    pts = list(points)
    for i, p in enumerate(pts):
        if not isinstance(p, OrientedPoint):
            raise ValidationError(
                f"Expected points[{i}] to be an OrientedPoint, got {type(p).__name__}"
            )
    ax = axes_or_new(ax)
    finite = [p for p in pts if p.is_finite(atol=atol)]
    ideal = [p for p in pts if not p.is_finite(atol=atol)]
    xy: dict[int, list[FloatArray]] = {1: [], -1: []}
    for p in finite:
        h = p.homogeneous
        xy[1 if h[2] > 0 else -1].append(h[:2] / h[2])
    extent = max([float(np.linalg.norm(q)) for q in xy[1] + xy[-1]] + [1.0])
    for sign, face in ((1, color), (-1, "none")):
        if not xy[sign]:
            continue
        arr = np.array(xy[sign])
        ax.plot(
            arr[:, 0],
            arr[:, 1],
            linestyle="none",
            marker="o",
            markerfacecolor=face,
            markeredgecolor=color,
            label="positive" if sign > 0 else "negative",
        )
        if labels:
            offset = 0.04 * extent
            for q in arr:
                antipode = any(
                    float(np.max(np.abs(q - o))) <= PLOT_RTOL * extent for o in xy[-sign]
                )
                if antipode and sign < 0:
                    continue  # an antipodal pair: one label, written with the + point
                ax.text(
                    q[0] + offset,
                    q[1] + offset,
                    "±" if antipode else PLUS if sign > 0 else MINUS,
                    color=color,
                    fontsize="large",
                    fontweight="bold",
                )
    if ideal:
        from matplotlib.patches import Circle

        r = 1.25 * extent if radius is None else float(radius)
        ax.add_patch(Circle((0.0, 0.0), r, fill=False, linestyle="--", color="0.6"))
        for p in ideal:
            d = p.homogeneous[:2] / np.linalg.norm(p.homogeneous[:2])
            ax.annotate(
                "",
                xy=(float((r * 1.12) * d[0]), float((r * 1.12) * d[1])),
                xytext=(float(r * d[0]), float(r * d[1])),
                arrowprops={"arrowstyle": "-|>", "color": color},
            )
        lim = 1.2 * r
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    return ax


def plot_centrodes(
    result: Centrodes,
    ax: Axes | None = None,
    *,
    index: int | None = None,
    fixed_color: str = "C0",
    moving_color: str = "C1",
) -> Axes:
    """Draw the fixed centrode and the moving centrode placed at one pose.

    The fixed centrode is drawn in the fixed frame; the moving centrode is
    carried by the moving frame, so it is drawn where it is at sample
    ``index``: each moving point ``m`` at ``(x, y) + R(theta) m``. The two
    curves touch at that sample's instantaneous centre, which is marked
    (Mason 2001, figure 2.8). Samples whose centre is at infinity leave gaps.

    Parameters
    ----------
    result : Centrodes
        From :func:`mechmanip.planar.centrodes`.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is created when None.
    index : int, optional
        The sample at which to place the moving centrode; default the middle.
    fixed_color, moving_color : str
        Colours of the two curves.

    Returns
    -------
    matplotlib.axes.Axes
        With three lines: the fixed centrode, the placed moving centrode, and
        the instantaneous centre marker (empty when it is at infinity).

    Raises
    ------
    ValidationError
        If ``result`` is not a :class:`~mechmanip.planar.Centrodes` or
        ``index`` is out of range.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from mechmanip.planar import centrodes, elliptic_trammel_poses
    >>> t = np.linspace(0.1, 1.4, 50)
    >>> ax = plot_centrodes(centrodes(elliptic_trammel_poses(1.0, t), t))
    >>> [line.get_label() for line in ax.lines]
    ['fixed centrode', 'moving centrode', 'instantaneous centre']
    """
    if not isinstance(result, Centrodes):
        raise ValidationError(f"Expected a Centrodes result, got {type(result).__name__}")
    n = result.poses.shape[0]
    i = n // 2 if index is None else int(index)
    if not -n <= i < n:
        raise ValidationError(f"Expected index in [-{n}, {n}), got {index!r}")
    ax = axes_or_new(ax)
    x, y, theta = result.poses[i]
    c, s = np.cos(theta), np.sin(theta)
    m = result.moving
    placed = np.column_stack([x + c * m[:, 0] - s * m[:, 1], y + s * m[:, 0] + c * m[:, 1]])
    ax.plot(result.fixed[:, 0], result.fixed[:, 1], color=fixed_color, label="fixed centrode")
    ax.plot(
        placed[:, 0],
        placed[:, 1],
        color=moving_color,
        linestyle="--",
        label="moving centrode",
    )
    ic = result.fixed[i : i + 1] if result.finite[i] else np.empty((0, 2))
    ax.plot(
        ic[:, 0],
        ic[:, 1],
        linestyle="none",
        marker="o",
        color="k",
        label="instantaneous centre",
    )
    ax.set_aspect("equal")
    ax.legend(loc="best")
    return ax


def plot_four_bar(
    ground_a: ArrayLike,
    ground_b: ArrayLike,
    crank: float,
    coupler: float,
    rocker: float,
    crank_angle: float,
    ax: Axes | None = None,
    *,
    branch: int = 1,
    show_center: bool = True,
    atol: float = GEOMETRY_ATOL,
    **line_kw: Any,
) -> Axes:
    """Draw a planar four-bar linkage at one crank angle, with its coupler's centre.

    Draws the ground (dashed), crank, coupler and rocker, the joints, and with
    ``show_center`` the construction of figure 2.7: the crank and rocker
    lines extended (dotted) to their intersection, the coupler's
    instantaneous centre, labelled with the sign of the coupler's rotation
    for a counter-clockwise crank (see
    :func:`mechmanip.planar.four_bar_instantaneous_center`). A centre at
    infinity is written as a text note instead.

    Parameters
    ----------
    ground_a, ground_b : array_like of shape (2,)
        Ground pivots of the crank and of the rocker.
    crank, coupler, rocker : float
        Link lengths.
    crank_angle : float
        Crank angle (radians).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is created when None.
    branch : {1, -1}
        Assembly branch (see :func:`mechmanip.planar.four_bar_joints`).
    show_center : bool
        Draw the instantaneous-centre construction.
    atol : float
        Tolerance passed to the kinematics (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).
    **line_kw
        Extra keyword arguments for the link lines (e.g. ``linewidth``).

    Returns
    -------
    matplotlib.axes.Axes
        With five lines (ground, crank, coupler, rocker, joints), plus two
        dotted construction lines and a centre marker when the centre is
        finite, and text labels ``O_a``, ``O_b``, ``A``, ``B`` (and ``IC``).

    Raises
    ------
    ValidationError
        If the linkage cannot be assembled at ``crank_angle`` (or, with
        ``show_center``, the crank is at a dead point).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ax = plot_four_bar([0, 0], [3, 0.5], 1.0, 3.5, 2.5, 3.0)
    >>> len(ax.lines), [t.get_text() for t in ax.texts]
    (8, ['O_a', 'O_b', 'A', 'B', 'IC +'])
    """
    oa = as_vector(ground_a, 2, name="ground_a")
    ob = as_vector(ground_b, 2, name="ground_b")
    a_all, b_all = four_bar_joints(
        oa, ob, crank, coupler, rocker, [crank_angle], branch=branch, atol=atol
    )
    a, b = a_all[0], b_all[0]
    ax = axes_or_new(ax)
    kw: dict[str, Any] = {"linewidth": 2.5, **line_kw}
    ax.plot([oa[0], ob[0]], [oa[1], ob[1]], color="0.5", linestyle="--", label="ground")
    ax.plot([oa[0], a[0]], [oa[1], a[1]], color="C0", label="crank", **kw)
    ax.plot([a[0], b[0]], [a[1], b[1]], color="C1", label="coupler", **kw)
    ax.plot([ob[0], b[0]], [ob[1], b[1]], color="C2", label="rocker", **kw)
    joints = np.array([oa, a, b, ob])
    ax.plot(
        joints[:, 0],
        joints[:, 1],
        linestyle="none",
        marker="o",
        markerfacecolor="white",
        markeredgecolor="k",
        label="joints",
    )
    for name, p in (("O_a", oa), ("O_b", ob), ("A", a), ("B", b)):
        ax.text(float(p[0]), float(p[1]), name, ha="right", va="bottom")
    if show_center:
        ic = four_bar_instantaneous_center(
            oa, ob, crank, coupler, rocker, crank_angle, branch=branch, atol=atol
        )
        label = PLUS if ic.sign > 0 else MINUS
        if ic.is_finite(atol=atol):
            c = ic.euclidean
            for p in (oa, ob):  # the crank line O_a A and the rocker line O_b B
                ax.plot([p[0], c[0]], [p[1], c[1]], color="0.4", linestyle=":", linewidth=1)
            ax.plot([c[0]], [c[1]], linestyle="none", marker="*", color="k", label="IC")
            ax.text(float(c[0]), float(c[1]), f"IC {label}", ha="left", va="bottom")
        else:
            d = ic.direction
            ax.text(
                0.02,
                0.02,
                f"IC at infinity, direction ({d[0]:.3g}, {d[1]:.3g})",
                transform=ax.transAxes,
            )
    ax.set_aspect("equal")
    return ax


def plot_wrench_cone(
    wrenches: ArrayLike,
    ax: Any = None,
    *,
    color: str = "C0",
    hull: bool = True,
    labels: Iterable[str] | None = None,
) -> Any:
    """Draw planar wrench-cone generators ``(fx, fy, n)`` as rays in 3-D wrench space.

    Each generator is drawn as a segment from the origin (scaled to unit
    length); with ``hull=True`` the convex hull of the unit generators is
    shaded, which is the picture of figure 5.8: the cone is all of wrench space
    exactly when the origin is inside that hull.

    Parameters
    ----------
    wrenches : array_like, shape (k, 3)
        Generator rows (e.g. ``Contact.wrench_generators()`` stacked).
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        3-D axes; a new figure is made when None.
    color : str
    hull : bool
        Shade the convex hull of the unit generators (needs 4 affinely
        independent points; skipped otherwise).
    labels : iterable of str, optional
        One label per generator.

    Returns
    -------
    Axes3D

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ax = plot_wrench_cone([[0, 1, -1], [1, 0, 1], [0, -1, -1], [-1, 0, 1]])
    >>> len(ax.lines) >= 4
    True
    """
    from mechmanip.validation import as_finite_array

    w = as_finite_array(wrenches, name="wrenches", shape=(None, 3))
    if w.shape[0] == 0:
        raise ValidationError("Expected at least one wrench, got none")
    norms = np.linalg.norm(w, axis=1)
    if np.any(norms == 0.0):
        raise ValidationError("Expected non-zero wrench generators, got a zero row")
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(5, 5))
        ax = fig.add_subplot(projection="3d")
    unit = w / norms[:, None]
    names = list(labels) if labels is not None else [""] * w.shape[0]
    if len(names) != w.shape[0]:
        raise ValidationError(f"Expected {w.shape[0]} labels, got {len(names)}")
    for u, name in zip(unit, names, strict=True):
        ax.plot([0, u[0]], [0, u[1]], [0, u[2]], color=color, lw=2)
        if name:
            ax.text(u[0], u[1], u[2], name)
    ax.scatter([0], [0], [0], color="k", s=20)
    if hull and w.shape[0] >= 4:
        from scipy.spatial import ConvexHull, QhullError

        try:
            h = ConvexHull(unit)
        except QhullError:
            h = None
        if h is not None:
            from mpl_toolkits.mplot3d.art3d import Poly3DCollection

            faces = [unit[s] for s in h.simplices]
            ax.add_collection3d(Poly3DCollection(faces, alpha=0.15, facecolor=color))
    ax.set_xlabel("fx")
    ax.set_ylabel("fy")
    ax.set_zlabel("n")
    return ax
