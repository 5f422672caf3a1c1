"""Matplotlib drawings of mechmanip's planar constructions.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them, so drawings compose; none calls
``plt.show``. Matplotlib is imported when a function is called, so
``import mechmanip`` stays light.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.planar import OrientedPoint
>>> from mechmanip.plotting import plot_oriented_points
>>> ax = plot_oriented_points([OrientedPoint.finite(0, 0), OrientedPoint.at_infinity([1, 0])])
>>> [t.get_text() for t in ax.texts]
['+', '']
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.contact import Contact
from mechmanip.errors import ValidationError
from mechmanip.planar import (
    Centrodes,
    OrientedPoint,
    four_bar_instantaneous_center,
    four_bar_joints,
)
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "axes_or_new",
    "plot_centrodes",
    "plot_cone_region",
    "plot_contacts",
    "plot_force_dual",
    "plot_four_bar",
    "plot_moment_labels",
    "plot_oriented_points",
    "plot_reuleaux",
    "plot_wrench_cone",
    "plot_zigzag",
]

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
                antipode = any(float(np.max(np.abs(q - o))) <= 1e-9 * extent for o in xy[-sign])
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


# ---------------------------------------------------------------------------
# Graphical methods of the oriented plane (sections 2.5, 5.5-5.9, 6.4)
# ---------------------------------------------------------------------------

POSITIVE_COLOR = "C0"
NEGATIVE_COLOR = "C3"
IDEAL_COLOR = "C2"


def _box_circle(box: tuple[float, float, float, float]) -> tuple[FloatArray, float]:
    xmin, xmax, ymin, ymax = box
    centre = np.array([0.5 * (xmin + xmax), 0.5 * (ymin + ymax)])
    return centre, 0.5 * float(np.hypot(xmax - xmin, ymax - ymin))


def _label_text(ax: Axes, xy: FloatArray, text: str, color: str) -> None:
    ax.text(
        float(xy[0]),
        float(xy[1]),
        text,
        color=color,
        fontsize="x-large",
        fontweight="bold",
        ha="center",
        va="center",
    )


def _draw_labeled_polygon(
    ax: Axes, vertices: FloatArray, sign: int, color: str, alpha: float, labels: bool
) -> None:
    from matplotlib.patches import Polygon

    name = "positive region" if sign > 0 else "negative region"
    text = PLUS if sign > 0 else MINUS
    if vertices.shape[0] >= 3:
        ax.add_patch(
            Polygon(
                vertices,
                closed=True,
                facecolor=color if sign > 0 else "none",
                alpha=alpha if sign > 0 else 0.9,
                edgecolor=color,
                hatch=None if sign > 0 else "///",
                linewidth=1.5,
                label=name,
            )
        )
    elif vertices.shape[0] == 2:
        ax.plot(vertices[:, 0], vertices[:, 1], color=color, linewidth=4, label=name)
    elif vertices.shape[0] == 1:
        ax.plot(
            vertices[:, 0],
            vertices[:, 1],
            linestyle="none",
            marker="o",
            markersize=9,
            markerfacecolor=color if sign > 0 else "white",
            markeredgecolor=color,
            label=name,
        )
    else:
        return
    if labels:
        centre = vertices.mean(axis=0)
        shift = np.zeros(2)
        if vertices.shape[0] == 2:  # beside the segment, off its middle (often the origin)
            d = vertices[1] - vertices[0]
            centre = vertices[0] + 0.3 * d
            length = float(np.hypot(d[0], d[1]))
            shift = 0.12 * max(length, 1.5) * np.array([-d[1], d[0]]) / max(length, 1e-300)
        elif vertices.shape[0] == 1:
            shift = np.array([0.0, 0.15])
        _label_text(ax, centre + (shift if sign > 0 else -shift), text, color)


def plot_cone_region(
    region: Any,
    ax: Axes | None = None,
    *,
    positive_color: str = POSITIVE_COLOR,
    negative_color: str = NEGATIVE_COLOR,
    ideal_color: str = IDEAL_COLOR,
    alpha: float = 0.3,
    labels: bool = True,
) -> Axes:
    """Draw a region of the oriented plane: the ``+`` and ``-`` parts and the ideal points.

    The ``+`` region is filled, the ``-`` region hatched, each marked with its
    label (segments are drawn as thick lines, single points as markers); the
    line at infinity is a dashed circle around the viewing box on which the
    region's ideal points are drawn as thick arcs (Mason 2001, section 5.5).
    An empty region (the cone ``{0}``) draws nothing but the circle and a note;
    a region covering the whole plane draws a note.

    Parameters
    ----------
    region : mechmanip.graphical.ConeRegion
        From :func:`~mechmanip.graphical.reuleaux`,
        :func:`~mechmanip.graphical.moment_labeling`,
        :func:`~mechmanip.graphical.force_dual_hull` or
        :func:`~mechmanip.graphical.oriented_hull`.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure is created when None.
    positive_color, negative_color, ideal_color : str
        Colours of the ``+`` region, the ``-`` region and the ideal arcs.
    alpha : float
        Opacity of the ``+`` fill.
    labels : bool
        Write ``+`` / ``−`` on the regions.

    Returns
    -------
    matplotlib.axes.Axes
        With the region patches or lines (labels ``'positive region'``,
        ``'negative region'``), the dashed circle of the line at infinity
        and one line ``'ideal points'`` per arc.

    Raises
    ------
    ValidationError
        If ``region`` is not a :class:`~mechmanip.graphical.ConeRegion`.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.graphical import oriented_hull
    >>> ax = plot_cone_region(oriented_hull([[0, 0, 1], [1, 0, 1], [0, 1, 1]]))
    >>> [p.get_label() for p in ax.patches], [t.get_text() for t in ax.texts]
    (['positive region', 'line at infinity'], ['+'])
    """
    from matplotlib.patches import Circle

    from mechmanip.graphical import ConeRegion

    if not isinstance(region, ConeRegion):
        raise ValidationError(f"Expected a ConeRegion, got {type(region).__name__}")
    ax = axes_or_new(ax)
    _draw_labeled_polygon(ax, region.positive, 1, positive_color, alpha, labels)
    _draw_labeled_polygon(ax, region.negative, -1, negative_color, alpha, labels)
    centre, r = _box_circle(region.box)
    ax.add_patch(
        Circle(
            (float(centre[0]), float(centre[1])),
            r,
            fill=False,
            linestyle="--",
            color="0.6",
            label="line at infinity",
        )
    )
    for start, end in region.ideal:
        a = np.linspace(start, end, max(2, int(64 * (end - start) / np.pi) + 2))
        if end - start < 1e-9:
            ax.plot(
                [centre[0] + r * np.cos(start)],
                [centre[1] + r * np.sin(start)],
                linestyle="none",
                marker="D",
                color=ideal_color,
                label="ideal points",
            )
            continue
        ax.plot(
            centre[0] + r * np.cos(a),
            centre[1] + r * np.sin(a),
            color=ideal_color,
            linewidth=5,
            solid_capstyle="round",
            label="ideal points",
        )
    note = ""
    if region.covers_plane:
        note = "the whole oriented plane"
    elif region.is_empty:
        note = "empty: no point"
    if note:
        ax.text(0.02, 0.98, note, transform=ax.transAxes, va="top", fontsize="small")
    lim = 1.08 * r
    ax.set_xlim(float(centre[0] - lim), float(centre[0] + lim))
    ax.set_ylim(float(centre[1] - lim), float(centre[1] + lim))
    ax.set_aspect("equal")
    return ax


def _contacts_list(contacts: Any) -> list[Contact]:
    from mechmanip.contact import validate_contacts

    if isinstance(contacts, Contact):
        contacts = [contacts]
    items = validate_contacts(list(contacts))
    if not items[0].is_planar:
        raise ValidationError("Expected planar contacts (2-d points), got spatial contacts")
    return items


def plot_contacts(
    contacts: Iterable[Contact],
    ax: Axes | None = None,
    *,
    outline: ArrayLike | None = None,
    length: float = 0.5,
    color: str = "k",
    cone_color: str = "C1",
) -> Axes:
    """Draw a planar body outline, its contact normals as arrows and its friction cones.

    Each contact is an arrow of length ``length`` ending at the contact point
    and pointing along the normal (the direction in which the contact pushes
    the body); a frictional contact also gets its friction cone, the two
    edges ``n -/+ mu t`` drawn from the contact point into the body and shaded
    (Mason 2001, figures 2.18, 5.13, 6.7).

    Parameters
    ----------
    contacts : iterable of Contact
        Planar contacts.
    ax : matplotlib.axes.Axes, optional
    outline : array_like of shape (n, 2), optional
        Vertices of the body's outline polygon.
    length : float
        Length of the normal arrows and of the cone edges.
    color, cone_color : str

    Returns
    -------
    matplotlib.axes.Axes
        With one arrow annotation per contact, one shaded wedge patch
        (``'friction cone'``) per frictional contact and the outline patch.

    Raises
    ------
    ValidationError
        For an empty or spatial contact list.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip import Contact
    >>> ax = plot_contacts([Contact([0, 0], [0, 1], mu=0.5)], outline=[[-1, 0], [1, 0], [0, 1]])
    >>> sorted(p.get_label() for p in ax.patches)
    ['friction cone', 'outline']
    """
    from matplotlib.patches import Polygon

    items = _contacts_list(contacts)
    ax = axes_or_new(ax)
    if outline is not None:
        from mechmanip.validation import as_finite_array

        v = as_finite_array(outline, name="outline", shape=(None, 2))
        ax.add_patch(
            Polygon(v, closed=True, facecolor="0.92", edgecolor="k", linewidth=1.5, label="outline")
        )
    for c in items:
        p, n = c.point, c.normal
        tail = p - length * n
        ax.annotate(
            "",
            xy=(float(p[0]), float(p[1])),
            xytext=(float(tail[0]), float(tail[1])),
            arrowprops={"arrowstyle": "-|>", "color": color, "linewidth": 1.5},
        )
        if c.mu > 0.0:
            t = np.array([-n[1], n[0]])
            e1 = p + length * (n - c.mu * t) / np.hypot(1.0, c.mu)
            e2 = p + length * (n + c.mu * t) / np.hypot(1.0, c.mu)
            ax.add_patch(
                Polygon(
                    np.array([p, e1, e2]),
                    closed=True,
                    facecolor=cone_color,
                    alpha=0.35,
                    edgecolor=cone_color,
                    label="friction cone",
                )
            )
    ax.set_aspect("equal")
    return ax


def _clip_line(covector: FloatArray, box: tuple[float, float, float, float]) -> FloatArray | None:
    """The two ends of the Euclidean line ``a x + b y + c = 0`` inside the box, or None."""
    a, b, c = (float(v) for v in covector)
    xmin, xmax, ymin, ymax = box
    pts = []
    if abs(b) > 1e-12:
        for x in (xmin, xmax):
            y = -(a * x + c) / b
            if ymin - 1e-9 <= y <= ymax + 1e-9:
                pts.append((x, y))
    if abs(a) > 1e-12:
        for y in (ymin, ymax):
            x = -(b * y + c) / a
            if xmin - 1e-9 <= x <= xmax + 1e-9:
                pts.append((x, y))
    if len(pts) < 2:
        return None
    arr = np.array(pts)
    far = int(np.argmax(np.linalg.norm(arr - arr[0], axis=1)))
    return np.array([arr[0], arr[far]])


def _draw_labeled_line(
    ax: Axes, covector: FloatArray, anchor: FloatArray, box: tuple[float, float, float, float]
) -> None:
    """A moment-labelled line, dotted, with ``+`` on its left and ``−`` on its right."""
    ends = _clip_line(covector, box)
    if ends is None:
        return
    ax.plot(ends[:, 0], ends[:, 1], color="0.45", linestyle=":", linewidth=1.2, label="line")
    a, b, _ = covector
    left = np.array([a, b]) / float(np.hypot(a, b))  # the positive side of the line
    d = 0.045 * max(box[1] - box[0], box[3] - box[2])
    _label_text(ax, anchor + d * left, PLUS, "0.3")
    _label_text(ax, anchor - d * left, MINUS, "0.3")


def _in_box(xy: FloatArray, box: tuple[float, float, float, float]) -> bool:
    return bool(box[0] <= xy[0] <= box[1] and box[2] <= xy[1] <= box[3])


def _draw_origin(ax: Axes) -> None:
    """Mark the origin of the dual map by ``x`` and ``O`` (a ``+`` would read as a label)."""
    ax.plot([0.0], [0.0], linestyle="none", marker="x", color="0.25", markersize=6, label="origin")
    ax.text(0.0, 0.0, " O", ha="left", va="top", color="0.25")


def _finish_box(ax: Axes, box: tuple[float, float, float, float]) -> None:
    centre, r = _box_circle(box)
    lim = 1.08 * r
    ax.set_xlim(float(centre[0] - lim), float(centre[0] + lim))
    ax.set_ylim(float(centre[1] - lim), float(centre[1] + lim))
    ax.set_aspect("equal")


def plot_reuleaux(
    contacts: Iterable[Contact],
    ax: Axes | None = None,
    *,
    box: ArrayLike | None = None,
    outline: ArrayLike | None = None,
    normal_labels: bool = True,
) -> Axes:
    """Draw Reuleaux's method: contact normals labelled ``+``/``−`` and the feasible centres.

    Each contact normal is extended as a dotted line with ``+`` on its left
    (centres admitting counter-clockwise rotations) and ``−`` on its right
    (figure 2.18); the consistently labelled region of rotation centres from
    :func:`mechmanip.graphical.reuleaux` is drawn over it, with centres at
    infinity (translations) on the circle (figure 2.19).

    Parameters
    ----------
    contacts : iterable of Contact
        Planar contacts (only the normals matter).
    ax : matplotlib.axes.Axes, optional
    box : array_like of shape (4,), optional
        Viewing box ``(xmin, xmax, ymin, ymax)``; default around the contacts.
    outline : array_like of shape (n, 2), optional
        The body's outline.
    normal_labels : bool
        Write the ``+``/``−`` labels beside every normal.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip import Contact
    >>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
    >>> ax = plot_reuleaux(fingers, outline=[[-1, -1], [1, -1], [1, 1], [-1, 1]])
    >>> "negative region" in [p.get_label() for p in ax.patches]
    True
    """
    from mechmanip.graphical import reuleaux

    items = _contacts_list(contacts)
    region = reuleaux(items, box=box)
    ax = axes_or_new(ax)
    plot_contacts([type(c).frictionless(c.point, c.normal) for c in items], ax, outline=outline)
    for c in items:
        w = c.normal_wrench()
        cov = np.array([-w[1], w[0], w[2]])
        if normal_labels:
            _draw_labeled_line(ax, cov, c.point - 0.8 * c.normal, region.box)
    plot_cone_region(region, ax)
    _finish_box(ax, region.box)
    return ax


def plot_moment_labels(
    wrenches: Any,
    ax: Axes | None = None,
    *,
    box: ArrayLike | None = None,
    outline: ArrayLike | None = None,
    line_labels: bool = True,
) -> Axes:
    """Draw moment labeling: labelled lines of action and the consistently labelled regions.

    Every generator wrench (a contact normal or a friction-cone edge) is drawn
    as its line of action with ``+`` on the left and ``−`` on the right
    (section 5.7); the region of :func:`mechmanip.graphical.moment_labeling`
    is drawn over them (figures 5.13, 6.8, 6.10, 7.28-7.29). A wrench is a
    possible resultant when its line of action keeps the ``+`` region on its
    left and the ``−`` region on its right (figure 5.14).

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts (drawn with their friction cones) or wrench rows.
    ax : matplotlib.axes.Axes, optional
    box : array_like of shape (4,), optional
        Viewing box; default around the contacts.
    outline : array_like of shape (n, 2), optional
        The body's outline.
    line_labels : bool
        Write ``+``/``−`` beside every line of action.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip import Contact
    >>> block = [Contact([-1, 0], [0, 1], mu=0.5), Contact([1, 0], [0, 1], mu=0.5)]
    >>> ax = plot_moment_labels(block, outline=[[-1, 0], [1, 0], [1, 1], [-1, 1]])
    >>> sum(line.get_label() == "line" for line in ax.lines)  # four friction-cone edges
    4
    """
    from mechmanip.graphical import moment_labeling

    region = moment_labeling(wrenches, box=box)
    ax = axes_or_new(ax)
    rows, anchors = _generator_rows(wrenches)
    size = max(region.box[1] - region.box[0], region.box[3] - region.box[2])
    if anchors is not None:
        plot_contacts(_contacts_list(wrenches), ax, outline=outline)
    elif outline is not None:
        from matplotlib.patches import Polygon

        ax.add_patch(Polygon(np.asarray(outline, dtype=float), closed=True, facecolor="0.92",
                             edgecolor="k", label="outline"))  # fmt: skip
    for i, w in enumerate(rows):
        cov = np.array([-w[1], w[0], w[2]])
        if float(np.hypot(cov[0], cov[1])) <= GEOMETRY_ATOL:
            continue  # a pure couple: its line is at infinity
        if anchors is not None:
            # behind the contact, far enough that the two edges of a friction cone separate
            f = w[:2] / float(np.linalg.norm(w[:2]))
            anchor = anchors[i] - max(0.8, 0.25 * size) * f
            if not _in_box(anchor, region.box):
                anchor = anchors[i] - 0.8 * f
        else:
            line = cov / float(np.hypot(cov[0], cov[1]))
            anchor = -line[2] * line[:2]
        if line_labels:
            _draw_labeled_line(ax, cov, anchor, region.box)
    plot_cone_region(region, ax)
    _finish_box(ax, region.box)
    return ax


def _generator_rows(wrenches: Any) -> tuple[FloatArray, FloatArray | None]:
    """Wrench rows and, for contacts, the contact point of each row."""
    from mechmanip.validation import as_finite_array

    if isinstance(wrenches, Contact) or (
        isinstance(wrenches, (list, tuple)) and wrenches and isinstance(wrenches[0], Contact)
    ):
        items = _contacts_list(wrenches)
        rows, points = [], []
        for c in items:
            g = c.wrench_generators()
            rows.append(g)
            points.extend([c.point] * g.shape[0])
        return np.vstack(rows), np.array(points)
    return as_finite_array(wrenches, name="wrenches", shape=(None, 3)), None


def plot_force_dual(
    wrenches: Any,
    ax: Axes | None = None,
    *,
    box: ArrayLike | None = None,
    outline: ArrayLike | None = None,
    show_contacts: bool = True,
) -> Axes:
    """Draw the force-dual method: the duals of the wrenches and their hull.

    Each generator wrench is mapped to its dual point (eq. 5.42; filled for
    ``+``, hollow for ``−``, on the circle when ideal) and the hull of
    :func:`mechmanip.graphical.force_dual_hull` is drawn (figures 5.17, 6.7,
    7.28-7.29). The origin of the dual map is marked ``O``. A hull covering
    the whole oriented plane means force closure.

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts or wrench rows.
    ax : matplotlib.axes.Axes, optional
    box : array_like of shape (4,), optional
        Viewing box; default around the finite duals.
    outline : array_like of shape (n, 2), optional
        The body's outline.
    show_contacts : bool
        Also draw the contacts (normals and friction cones).

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip import Contact
    >>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
    >>> ax = plot_force_dual(fingers)
    >>> [line.get_label() for line in ax.lines][:2]
    ['origin', 'negative']
    """
    from mechmanip.graphical import force_dual_hull

    region = force_dual_hull(wrenches, box=box)
    ax = axes_or_new(ax)
    rows, anchors = _generator_rows(wrenches)
    _draw_origin(ax)
    if anchors is not None and show_contacts:
        plot_contacts(_contacts_list(wrenches), ax, outline=outline)
    duals = [OrientedPoint(np.array([-w[1], w[0], w[2]])) for w in rows if np.any(w)]
    finite = [p for p in duals if p.is_finite()]
    ideal = [p for p in duals if not p.is_finite()]
    plot_oriented_points(finite, ax, color="k", labels=False)
    if ideal:
        centre, radius = _box_circle(region.box)
        for p in ideal:
            d = p.direction
            ax.plot(
                [centre[0] + radius * d[0]],
                [centre[1] + radius * d[1]],
                linestyle="none",
                marker="o",
                color="k",
                label="ideal dual",
            )
    plot_cone_region(region, ax)
    _finish_box(ax, region.box)
    return ax


def plot_zigzag(
    locus: Any,
    ax: Axes | None = None,
    *,
    box: ArrayLike | None = None,
    outline: bool = True,
    per_segment: int = 200,
) -> Axes:
    """Draw the zigzag locus: the force duals of all contact normals of a polygon (figure 5.18).

    The locus is sampled along each of its oriented segments; ``+`` parts
    are solid, ``−`` parts dashed, and the curve is broken where it passes
    through infinity (a normal line through the origin).

    Parameters
    ----------
    locus : mechmanip.graphical.ZigzagLocus
    ax : matplotlib.axes.Axes, optional
    box : array_like of shape (4,), optional
        Viewing box; default three times the polygon's extent.
    outline : bool
        Also draw the polygon.
    per_segment : int
        Samples per segment.

    Returns
    -------
    matplotlib.axes.Axes
        With lines labelled ``'zigzag +'`` and ``'zigzag −'``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.graphical import zigzag_locus
    >>> ax = plot_zigzag(zigzag_locus([[-1, -0.5], [1.5, -0.5], [0, 1]]))
    >>> sorted({line.get_label() for line in ax.lines})
    ['origin', 'zigzag +', 'zigzag −']
    """
    from matplotlib.patches import Polygon

    from mechmanip.graphical import ZigzagLocus, _as_box

    if not isinstance(locus, ZigzagLocus):
        raise ValidationError(f"Expected a ZigzagLocus, got {type(locus).__name__}")
    ax = axes_or_new(ax)
    v = locus.vertices
    if box is None:
        half = 1.5 * float(np.max(np.abs(v))) + 1.0
        b = (-half, half, -half, half)
    else:
        b = _as_box(box)
    if outline:
        ax.add_patch(Polygon(v, closed=True, facecolor="0.92", edgecolor="k", label="outline"))
    big = 10.0 * max(abs(x) for x in b)
    samples = locus.sample(per_segment)
    for seg in range(locus.segments.shape[0]):
        h = samples[seg * per_segment : (seg + 1) * per_segment]
        w = h[:, 2]
        for sign in (1, -1):
            with np.errstate(divide="ignore", invalid="ignore"):
                xy = h[:, :2] / w[:, None]
            bad = (sign * w <= 1e-9) | (np.abs(xy) > big).any(axis=1)
            xy[bad] = np.nan
            if np.all(bad):
                continue
            ax.plot(
                xy[:, 0],
                xy[:, 1],
                color=POSITIVE_COLOR if sign > 0 else NEGATIVE_COLOR,
                linestyle="-" if sign > 0 else "--",
                linewidth=2,
                label="zigzag +" if sign > 0 else f"zigzag {MINUS}",
            )
    _draw_origin(ax)
    _finish_box(ax, b)
    return ax
