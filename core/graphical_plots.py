"""Drawings of Mason's graphical methods: Reuleaux, moment labeling, the force dual, the zigzag.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them, so drawings compose; none calls
``plt.show``. Matplotlib is imported when a function is called (Mason 2001,
sections 2.5, 5.5-5.9, 6.4).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip import Contact
>>> from mechmanip.graphical_plots import plot_reuleaux
>>> ax = plot_reuleaux([Contact([0.0, 0.0], [0.0, 1.0])])
>>> "positive region" in [p.get_label() for p in ax.patches]
True
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.cone_regions import ConeRegion, viewing_box
from mechmanip.contact import Contact, validate_contacts
from mechmanip.errors import ValidationError
from mechmanip.planar_twists import force_dual
from mechmanip.plane_plots import MINUS, PLUS, axes_or_new, plot_oriented_points
from mechmanip.tolerances import GEOMETRY_ATOL, PLOT_RTOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array
from mechmanip.wrench_regions import force_dual_hull, moment_labeling, reuleaux
from mechmanip.zigzag import ZigzagLocus

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "plot_cone_region",
    "plot_contacts",
    "plot_force_dual",
    "plot_moment_labels",
    "plot_reuleaux",
    "plot_zigzag",
]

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
            shift = (
                0.12
                * max(length, 1.5)
                * np.array([-d[1], d[0]])
                / max(length, float(np.finfo(float).tiny))
            )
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
        if end - start < PLOT_RTOL:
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
    tol = PLOT_RTOL * max(1.0, xmax - xmin, ymax - ymin)
    pts = []
    if abs(b) > GEOMETRY_ATOL:
        for x in (xmin, xmax):
            y = -(a * x + c) / b
            if ymin - tol <= y <= ymax + tol:
                pts.append((x, y))
    if abs(a) > GEOMETRY_ATOL:
        for y in (ymin, ymax):
            x = -(b * y + c) / a
            if xmin - tol <= x <= xmax + tol:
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
    region = force_dual_hull(wrenches, box=box)
    ax = axes_or_new(ax)
    rows, anchors = _generator_rows(wrenches)
    _draw_origin(ax)
    if anchors is not None and show_contacts:
        plot_contacts(_contacts_list(wrenches), ax, outline=outline)
    duals = [force_dual(w) for w in rows if np.any(w)]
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

    if not isinstance(locus, ZigzagLocus):
        raise ValidationError(f"Expected a ZigzagLocus, got {type(locus).__name__}")
    ax = axes_or_new(ax)
    v = locus.vertices
    if box is None:
        half = 1.5 * float(np.max(np.abs(v))) + 1.0
        b = (-half, half, -half, half)
    else:
        b = viewing_box(box)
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
            bad = (sign * w <= PLOT_RTOL) | (np.abs(xy) > big).any(axis=1)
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
