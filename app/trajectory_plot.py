"""The trajectory plot of ``mechmanip simulate --plot``: paths, outlines, fixed geometry, poses.

Examples
--------
>>> from mechmanip.app.scene import parse_scene
>>> import numpy as np
>>> s = parse_scene('[[bodies]]\\nname = "d"\\nshape = "disc"\\nradius = 0.5\\nmass = 1.0')
>>> rows = np.zeros((2, 9))
>>> len(plot_trajectory(s, rows).axes)
2
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.geometry import Polygon

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from mechmanip.app.scene_model import Scene

__all__ = ["plot_trajectory"]

#: The smallest extent of the path view (a body that does not move still gets a frame).
_MIN_VIEW = 1e-3


def plot_trajectory(scene: Scene, data: Any) -> Figure:
    """Two panels: each body's path (planar bodies drawn at start and end), and its pose in time.

    The path panel is framed on the bodies (with a margin); each fixed half-space is drawn as
    its boundary line with the solid side shaded (the view clipped by the model's
    :meth:`mechmanip.geometry.Polygon.clip`).

    Parameters
    ----------
    scene : Scene
    data : numpy.ndarray, shape (steps + 1, columns)
        The trajectory rows of ``simulate``: time, each body's pose and
        velocity, energy, penetration.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> from mechmanip.app.scene import parse_scene
    >>> s = parse_scene('[[bodies]]\\nname = "b"\\nshape = "box"\\nsize = [1, 1]\\nmass = 1.0')
    >>> t = np.linspace(0.0, 1.0, 3)
    >>> rows = np.column_stack((t, t, 0 * t, 0 * t, np.zeros((3, 3)), t, 0 * t))
    >>> [ax.get_title() for ax in plot_trajectory(s, rows).axes][1]
    '<scene>'
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=(10, 4))
    path_ax, time_ax = figure.subplots(1, 2)
    per = (data.shape[1] - 3) // len(scene.bodies)
    coords = ("x", "y", "theta") if scene.dim == 2 else ("x", "y", "z")
    drawn = [data[:, 1:3]]
    for i, b in enumerate(scene.bodies):
        x, y = data[:, 1 + i * per], data[:, 2 + i * per]
        (line,) = path_ax.plot(x, y, label=f"{b.name} (frame origin)")
        drawn.append(np.column_stack((x, y)))
        if isinstance(b.shape, Polygon):  # outlines in the file frame, drawn at start and end
            local = np.asarray(b.shape.vertices)
            for row, style in ((data[0], ":"), (data[-1], "-")):
                ox, oy, th = row[1 + i * per : 4 + i * per]
                c, s = math.cos(th), math.sin(th)
                world = local @ np.array([[c, s], [-s, c]]) + [ox, oy]
                closed = np.vstack((world, world[:1]))
                path_ax.plot(closed[:, 0], closed[:, 1], style, color=line.get_color(), lw=1)
                drawn.append(world)
        elif b.radius > 0:
            drawn.append(np.column_stack((x, y)) + b.radius)
            drawn.append(np.column_stack((x, y)) - b.radius)
        for k, name in enumerate(coords):
            time_ax.plot(data[:, 0], data[:, 1 + i * per + k], label=f"{b.name}.{name}")
    points = np.vstack(drawn)
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = 0.25 * max(float(np.max(hi - lo)), _MIN_VIEW)
    lo, hi = lo - pad, hi + pad
    box = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    view = Polygon(box)
    for f in scene.fixed if scene.dim == 2 else ():
        n = np.asarray(f.normal)
        solid = view.clip(n, f.offset)  # the solid side, n . x <= offset
        if solid is not None:
            xy = solid.vertices
            path_ax.fill(xy[:, 0], xy[:, 1], facecolor="0.88", edgecolor="none", zorder=0)
        t = np.array([-n[1], n[0]])
        foot = n * f.offset
        reach = float(np.abs(box - foot).max()) * 2
        edge = np.vstack((foot - reach * t, foot + reach * t))
        path_ax.plot(edge[:, 0], edge[:, 1], color="0.4", lw=2)
    path_ax.set_xlim(lo[0], hi[0])
    path_ax.set_ylim(lo[1], hi[1])
    path_ax.set_xlabel("x")
    path_ax.set_ylabel("y")
    path_ax.set_aspect("equal", adjustable="box")
    path_ax.set_title("paths (dotted: start, solid: end; grey: fixed)", fontsize="medium")
    path_ax.legend(loc="best", fontsize="small")
    time_ax.set_xlabel("t (s)")
    time_ax.set_ylabel("pose (length, rad)")
    time_ax.set_title(scene.info.name or Path(scene.source).name, fontsize="medium")
    time_ax.legend(loc="best", fontsize="small")
    figure.tight_layout()
    return figure
