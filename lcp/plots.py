"""Drawings of contact modes, force-dual wrench sets, the sliding rod and tray tilting.

Every function takes ``ax=None`` (a new figure when None), draws, and returns the
axes. Matplotlib is imported only when a function is called.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from mechmanip.lcp.plots import plot_tilt_map
>>> from mechmanip.lcp.tray import allen_wrench, tilt_mode_map
>>> ax = plot_tilt_map(tilt_mode_map(allen_wrench(), "corner"))
>>> sorted(t.get_text() for t in ax.texts)
['ffff', 'llss', 'ssrr', 'ssss']
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.errors import ValidationError
from mechmanip.lcp.mode_arrangement import (
    ContactModeArrangement,
    contact_mode_arrangement,
    contact_wrench_rows,
    mode_of_twist,
)
from mechmanip.lcp.mode_cones import ModeWrenchCone
from mechmanip.lcp.mode_consistency import solve_mode
from mechmanip.lcp.tray import STARTS, TiltModeMap, TiltSimulation, tray_body, tray_outline
from mechmanip.plotting import axes_or_new
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, as_vector

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "plot_allen_wrench",
    "plot_mode_arrangement",
    "plot_mode_wrench_cone",
    "plot_sliding_rod_consistency",
    "plot_tilt_map",
    "plot_tilt_simulation",
]

MINUS = "\N{MINUS SIGN}"


def plot_mode_arrangement(
    arrangement: ContactModeArrangement | Sequence[Contact],
    ax: Axes | None = None,
    *,
    extent: float | None = None,
    sheet: int = 1,
    center: ArrayLike | None = None,
) -> Axes:
    """Draw Reuleaux's construction for contact modes (figure 8.8).

    The contacts' normals (solid) and tangents (dashed) are drawn through the
    contact points, and every region of rotation centres on the chosen sheet
    (``+1`` counter-clockwise, ``-1`` clockwise) inside the drawn square is
    labelled with its mode (found on a grid, labelled at its deepest point);
    the modes that occur only on points and segments are listed in the title.

    Parameters
    ----------
    arrangement : ContactModeArrangement or sequence of Contact
    ax : matplotlib.axes.Axes, optional
    extent : float, optional
        Half-width of the drawn square (default: twice the contacts' spread
        from their centroid).
    sheet : {1, -1}
    center : array_like, shape (2,), optional
        Centre of the drawn square (default: the contacts' centroid); with a
        small ``extent``, a zoom on a cluster of cells.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.contact import Contact
    >>> ax = plot_mode_arrangement([Contact([0, 0], [0, 1]), Contact([1, 0], [0, 1])])
    >>> len(ax.lines)      # two normals, two tangents, and the point fs
    5
    >>> sorted({t.get_text() for t in ax.texts} - {"1", "2"})   # counter-clockwise modes
    ['fs', 'ls', 'rs', 'ss']
    """
    if sheet not in (1, -1):
        raise ValidationError(f"Expected sheet +1 or -1, got {sheet!r}")
    arr = (
        arrangement
        if isinstance(arrangement, ContactModeArrangement)
        else contact_mode_arrangement(arrangement)
    )
    ax = axes_or_new(ax)
    pts = np.array([c.point for c in arr.contacts])
    mid = pts.mean(axis=0)
    spread = float(np.abs(pts - mid).max()) if len(pts) > 1 else 1.0
    spread = spread if spread > 0.0 else 1.0  # coincident contacts: a unit square
    half = 2.0 * spread if extent is None else as_positive(extent, name="extent")
    if center is not None:
        mid = as_vector(center, 2, name="center")
    for i, c in enumerate(arr.contacts):
        n = c.normal
        t = np.array([n[1], -n[0]])
        for d, style in ((n, "-"), (t, "--")):
            ends = np.array([c.point - 4 * half * d, c.point + 4 * half * d])
            ax.plot(ends[:, 0], ends[:, 1], style, color=f"C{i % 10}", lw=1)
        ax.annotate(
            str(i + 1),
            (c.point[0], c.point[1]),
            xytext=(c.point[0] + 0.08 * half * n[0], c.point[1] + 0.08 * half * n[1]),
            color=f"C{i % 10}",
            fontsize=9,
        )
    # label each connected region of the chosen sheet at a grid point deep inside it
    from scipy import ndimage

    res = 241
    xs = np.linspace(mid[0] - half, mid[0] + half, res)
    gx, gy = np.meshgrid(xs, xs - mid[0] + mid[1])
    # the twist of centre (x, y) on the sheet: sheet * (y, -x, 1)
    tw = sheet * np.stack((gy.ravel(), -gx.ravel(), np.ones(gx.size)), axis=1)
    jn, jr = contact_wrench_rows(arr.contacts)
    vn, vt = tw @ jn.T, tw @ jr.T
    letters = np.where(vn < 0, 4, np.where(vn > 0, 0, np.where(vt > 0, 2, 1)))
    codes = (letters * (5 ** np.arange(len(arr.contacts)))).sum(axis=1).reshape(res, res)
    alphabet = "slrfp"
    for code in np.unique(codes):
        mode = "".join(alphabet[(int(code) // 5**k) % 5] for k in range(len(arr.contacts)))
        if "p" in mode:
            continue
        comps, count = ndimage.label(codes == code)
        for lab in range(1, count + 1):
            inside = comps == lab
            if inside.sum() < 20:
                continue
            depth = ndimage.distance_transform_edt(np.pad(inside, 1))[1:-1, 1:-1]
            if depth.max() < 2.0:  # a grid row on a line (a segment, labelled below)
                continue
            row, col = np.unravel_index(int(np.argmax(depth)), depth.shape)
            ax.text(gx[row, col], gy[row, col], mode, ha="center", va="center", fontsize=8)
    # segments: runs of one feasible mode along each normal and tangent line
    for c in arr.contacts:
        n = c.normal
        for d in (n, np.array([n[1], -n[0]])):
            along = np.linspace(-3 * half, 3 * half, 1201)
            pts_line = c.point[None, :] + along[:, None] * d[None, :]
            keep = np.all(np.abs(pts_line - mid) <= half, axis=1)
            pts_line = pts_line[keep]
            if pts_line.shape[0] == 0:
                continue
            modes = [
                mode_of_twist(arr.contacts, sheet * np.array([q[1], -q[0], 1.0])) for q in pts_line
            ]
            start = 0
            for k in range(1, len(modes) + 1):
                if k == len(modes) or modes[k] != modes[start]:
                    if "p" not in modes[start] and k - start >= 8:
                        q = pts_line[(start + k - 1) // 2]
                        ax.text(
                            q[0], q[1], modes[start], ha="center", va="bottom", fontsize=7,
                            rotation=math.degrees(math.atan2(d[1], d[0])) % 180 - 0.0,
                            rotation_mode="anchor", color="C7",
                        )  # fmt: skip
                    start = k
    # points: finite centres on this sheet
    for cell in arr.cells:
        if cell.dimension != 0:
            continue
        centre = cell.center
        if centre.sign != sheet:
            continue
        q = centre.euclidean
        if np.all(np.abs(q - mid) <= half):
            ax.plot(q[0], q[1], "k.", ms=5)
            ax.annotate(cell.mode, (q[0], q[1]), xytext=(3, -9), textcoords="offset points",
                        fontsize=7)  # fmt: skip
    regions = {c.mode for c in arr.cells if c.dimension == 2}
    lower = sorted({c.mode for c in arr.cells} - regions)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_aspect("equal")
    sign = "+" if sheet > 0 else MINUS
    ax.set_title(f"contact modes, {sign} rotation centres")
    ax.set_xlabel("on points and segments only: " + ", ".join(lower), fontsize=7)
    return ax


def plot_mode_wrench_cone(cone: ModeWrenchCone, ax: Axes | None = None) -> Axes:
    """Draw the force-dual construction of the applied wrenches of a mode (figure 8.9).

    In the frame of the centre of mass with the radius of gyration as unit
    (where the dual of a dynamic load is its acceleration centre), the force
    duals of the dynamic loads (``a``, filled) and of the negated contact
    wrenches (``-c``, hollow) are plotted, and, when they are all finite and on
    one sheet, their convex hull is shaded (eq. 8.141).

    Parameters
    ----------
    cone : ModeWrenchCone
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.modes import mode_wrench_cone
    >>> from mechmanip.lcp.tray import allen_wrench, tray_body
    >>> ax = plot_mode_wrench_cone(mode_wrench_cone(tray_body(allen_wrench()), "rsrs"))
    >>> len(ax.patches)     # the triangle
    1
    """
    from matplotlib.patches import Polygon
    from scipy.spatial import ConvexHull

    ax = axes_or_new(ax)
    duals = cone.force_duals
    na = cone.dynamic.shape[0]
    # the book's names: a (acceleration centres), -c_i (negated forces of contact i)
    names = ["a" if na == 1 else f"a{j + 1}" for j in range(na)]
    for i, letter in enumerate(cone.mode):
        if letter in "lr":
            names.append(f"{MINUS}c{i + 1}")
        elif letter == "f":
            names.extend((f"{MINUS}c{i + 1}\u2032", f"{MINUS}c{i + 1}\u2033"))
    if len(names) != len(duals):  # a frictionless fixed contact has one generator, not two
        names = names[:na] + [f"{MINUS}c"] * (len(duals) - na)
    finite = [d for d in duals if d.sign != 0]
    for k, d in enumerate(duals):
        if d.sign == 0:
            continue
        p = d.euclidean
        dyn = k < na
        ax.plot(p[0], p[1], "o", color="C0" if dyn else "C3", mfc="C0" if dyn else "none", ms=6)
        label = names[k] + ("" if d.sign > 0 else f" ({MINUS})")
        ax.annotate(label, (p[0], p[1]), xytext=(4, 4), textcoords="offset points", fontsize=8)
    if finite and len(finite) == len(duals) and len({d.sign for d in duals}) == 1:
        pts = np.array([d.euclidean for d in duals])
        if len(pts) >= 3 and np.linalg.matrix_rank(pts - pts[0]) == 2:
            hull = pts[ConvexHull(pts).vertices]
        else:
            hull = pts
        ax.add_patch(Polygon(hull, closed=True, alpha=0.25, color="C2"))
    ax.plot([0.0], [0.0], "k+", ms=10)  # the centre of mass
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(f"mode {cone.mode}: force duals of applied wrenches (units of rho)")
    return ax


def plot_sliding_rod_consistency(
    mass: float = 1.0,
    inertia: float = 1.0,
    half_length: float = 4.0,
    ax: Axes | None = None,
    *,
    n: int = 25,
    mark: tuple[float, float] | None = (30.0, 75.0),
) -> Axes:
    """Where the sliding rod of figure 8.5 has no consistent mode (eq. 8.127, figure 8.6).

    On an ``n x n`` grid of rod angles ``theta`` and friction angles ``phi``
    (degrees) the rod, sliding left without rotating under gravity, is solved
    numerically (:func:`mechmanip.lcp.modes.solve_mode` for ``s`` and ``l``);
    grid points with no consistent mode are marked, and the curve where eq.
    8.127's factor vanishes is drawn for comparison.

    Parameters
    ----------
    mass, inertia, half_length : float
    ax : matplotlib.axes.Axes, optional
    n : int
        Grid size.
    mark : (theta, phi) in degrees, optional
        A point to mark (default the book's 30 and 75 degrees).

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> ax = plot_sliding_rod_consistency(n=6)
    >>> ax.get_xlabel()
    'rod angle theta (deg)'
    """
    ax = axes_or_new(ax)
    thetas = np.linspace(2.0, 88.0, n)
    phis = np.linspace(2.0, 88.0, n)
    bad: list[tuple[float, float]] = []
    good: list[tuple[float, float]] = []
    for t in thetas:
        for p in phis:
            tr, mu = math.radians(t), math.tan(math.radians(p))
            end = [-half_length * math.cos(tr), -half_length * math.sin(tr)]
            body = RigidBody(mass, inertia, contacts=[Contact(end, [0.0, 1.0], mu=mu)])
            w, v = [0.0, -9.81 * mass, 0.0], [-1.0, 0.0, 0.0]
            ok = any(solve_mode(body, m, w, velocity=v).holds for m in ("s", "l"))
            (good if ok else bad).append((t, p))
    if bad:
        b = np.array(bad)
        ax.plot(b[:, 0], b[:, 1], "s", color="C3", ms=4, label="no consistent mode")
    if good:
        g = np.array(good)
        ax.plot(g[:, 0], g[:, 1], ".", color="C0", ms=3, label="left sliding")
    # eq. 8.127: 1/m + l^2 cos(theta) cos(theta + phi) / (I cos(phi)) = 0
    tt = np.radians(np.linspace(1.0, 89.0, 400))
    pp = np.linspace(0.01, math.pi / 2 - 0.01, 400)
    grid = 1 / mass + half_length**2 * np.cos(tt)[None, :] * np.cos(tt[None, :] + pp[:, None]) / (
        inertia * np.cos(pp[:, None])
    )
    ax.contour(np.degrees(tt), np.degrees(pp), grid, levels=[0.0], colors="k")
    if mark is not None:
        ax.plot([mark[0]], [mark[1]], "k*", ms=12, label="book example")
    ax.set_xlabel("rod angle theta (deg)")
    ax.set_ylabel("friction angle phi (deg)")
    ax.legend(loc="lower left", fontsize=8)
    return ax


def plot_tilt_map(mode_map: TiltModeMap, ax: Axes | None = None) -> Axes:
    """Draw a tilt map as coloured sectors of the circle of tilt directions (figs. 10.3-10.4).

    Each mode's arc of tilt directions ``phi`` (downhill direction in the tray)
    is a wedge labelled with the mode.

    Parameters
    ----------
    mode_map : TiltModeMap
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.tray import allen_wrench, tilt_mode_map
    >>> len(plot_tilt_map(tilt_mode_map(allen_wrench(), "wall")).patches)
    4
    """
    from matplotlib.patches import Wedge

    ax = axes_or_new(ax)
    for k, (mode, start, width) in enumerate(mode_map.arcs):
        a0, a1 = math.degrees(start), math.degrees(start + width)
        ax.add_patch(Wedge((0.0, 0.0), 1.0, a0, a1, color=f"C{k % 10}", alpha=0.5))
        mid = start + 0.5 * width
        ax.text(0.65 * math.cos(mid), 0.65 * math.sin(mid), mode, ha="center", va="center")
    ax.set_xlim(-1.1, 1.1)
    ax.set_ylim(-1.1, 1.1)
    ax.set_aspect("equal")
    ax.set_title(f"tilt directions from the {mode_map.start} start")
    return ax


def _outline(wrench: RigidBody, pose: FloatArray) -> FloatArray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    rot = np.array([[c, -s], [s, c]])
    return np.asarray((tray_outline(wrench).vertices - wrench.com) @ rot.T + pose[:2])


def _extent(wrench: RigidBody) -> float:
    return float(np.ptp(tray_outline(wrench).vertices, axis=0).max())


def plot_allen_wrench(
    wrench: RigidBody,
    start: str = "corner",
    ax: Axes | None = None,
    *,
    offset: float = 0.05,
) -> Axes:
    """Draw the allen wrench in the tray with its numbered contacts (figures 8.8, 10.1).

    Parameters
    ----------
    wrench : RigidBody
        A polygonal body resting in the corner (e.g.
        :func:`~mechmanip.lcp.tray.allen_wrench`).
    start : {"corner", "wall"}
    ax : matplotlib.axes.Axes, optional
    offset : float
        Distance from the corner of the wall start.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.tray import allen_wrench
    >>> [t.get_text() for t in plot_allen_wrench(allen_wrench()).texts]
    ['1', '2', '3', '4']
    """
    from matplotlib.patches import Polygon

    if start not in STARTS:
        raise ValidationError(f"Expected start in {STARTS}, got {start!r}")
    ax = axes_or_new(ax)
    dx = 0.0 if start == "corner" else offset
    placed = tray_body(wrench, start, dx)
    ax.add_patch(Polygon(tray_outline(placed).vertices, closed=True, color="0.6"))
    size = _extent(wrench) + dx
    ax.plot([0, 0, 1.2 * size], [1.2 * size, 0, 0], "k-", lw=2)
    contacts = placed.contacts
    first = 1 if start == "corner" else 3
    for i, c in enumerate(contacts):
        ax.plot(*c.point, "ko", ms=4)
        ax.annotate(
            str(first + i), (c.point[0], c.point[1]), xytext=(4, 4), textcoords="offset points"
        )
    ax.plot(wrench.com[0] + dx, wrench.com[1], "k+", ms=8)
    ax.set_aspect("equal")
    ax.set_xlim(-0.1 * size, 1.2 * size)
    ax.set_ylim(-0.1 * size, 0.6 * size)
    return ax


def plot_tilt_simulation(
    wrench: RigidBody, run: TiltSimulation, ax: Axes | None = None, *, frames: int = 6
) -> Axes:
    """Draw a simulated tilt: the centre-of-mass path and outlines at ``frames`` times.

    Parameters
    ----------
    wrench : RigidBody
    run : TiltSimulation
    ax : matplotlib.axes.Axes, optional
    frames : int

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.lcp.tray import allen_wrench, simulate_tilt
    >>> w = allen_wrench()
    >>> ax = plot_tilt_simulation(w, simulate_tilt(w, "wall", 3.8, duration=0.2), frames=3)
    >>> len(ax.patches)
    3
    """
    from matplotlib.patches import Polygon

    ax = axes_or_new(ax)
    poses = run.trajectory.poses[:, 0, :]
    ax.plot(poses[:, 0], poses[:, 1], "C0-", lw=1)
    for k, i in enumerate(np.linspace(0, poses.shape[0] - 1, max(frames, 1)).astype(int)):
        alpha = 0.15 + 0.6 * k / max(frames - 1, 1)
        ax.add_patch(Polygon(_outline(wrench, poses[i]), closed=True, alpha=alpha, color="C1"))
    size = float(np.abs(poses[:, :2]).max()) + _extent(wrench)
    ax.plot([0, 0, size], [0.5 * size, 0, 0], "k-", lw=2)
    ax.set_aspect("equal")
    ax.set_xlim(-0.05 * size, size)
    ax.set_ylim(-0.05 * size, 0.5 * size)
    verdict = "in the corner" if run.in_corner else "not in the corner"
    ax.set_title(f"{run.start} start, phi = {math.degrees(run.direction):.1f} deg: {verdict}")
    return ax
