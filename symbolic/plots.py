"""Matplotlib drawings of the symbolic engine's results: bracket motions and polhodes.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them; none calls ``plt.show``. Matplotlib is
imported when a function is called. Routh's impulse-space diagram is
:func:`mechmanip.lcp.impact_plots.plot_impulse_space` (the name
``plot_impulse_space`` here is a deprecated alias of it for one release; it
takes the impact result only).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import sympy as sp
>>> from mechmanip.symbolic.nonholonomic import bracket_motion
>>> from mechmanip.symbolic.plots import plot_bracket_motion
>>> x, y, t = sp.symbols("x y theta")
>>> m = bracket_motion([0, 0, 1], [sp.cos(t), sp.sin(t), 0], [x, y, t], [0, 0, 0], 0.3)
>>> len(plot_bracket_motion(m).lines)
2
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip.errors import ValidationError
from mechmanip.plotting import axes_or_new
from mechmanip.symbolic.euler import TorqueFreeMotion
from mechmanip.symbolic.nonholonomic import BracketMotion
from mechmanip.tolerances import PLOT_EXTENT_FLOOR

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["plot_bracket_motion", "plot_polhodes"]

__getattr__ = module_getattr(
    __name__, {"plot_impulse_space": ("mechmanip.lcp.impact_plots", "plot_impulse_space")}
)


def plot_bracket_motion(
    motion: BracketMotion,
    ax: Axes | None = None,
    *,
    coords: tuple[int, int] = (0, 1),
    heading: int | None = 2,
    color: str = "C0",
) -> Axes:
    """Draw a Lie-bracket manoeuvre's path in two coordinates, with the predicted net motion.

    Parameters
    ----------
    motion : BracketMotion
        From :func:`mechmanip.symbolic.nonholonomic.bracket_motion`.
    ax : matplotlib Axes, optional
        Where to draw.
    coords : (int, int)
        Which configuration coordinates to plot (default x, y).
    heading : int or None
        Index of a heading angle; short ticks show it at the leg ends.
    color : str
        Path colour.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import sympy as sp
    >>> from mechmanip.symbolic.nonholonomic import bracket_motion
    >>> x, y = sp.symbols("x y")
    >>> ax = plot_bracket_motion(bracket_motion([1, 0], [0, x], [x, y], [0, 0], 0.5), heading=None)
    >>> ax.get_xlabel()
    'q[0]'
    """
    if not isinstance(motion, BracketMotion):
        raise ValidationError(f"Expected a BracketMotion, got {type(motion).__name__}")
    i, j = coords
    n = motion.path.shape[1]
    if not (0 <= i < n and 0 <= j < n) or (heading is not None and not 0 <= heading < n):
        raise ValidationError(f"Expected coordinate indices below {n}, got {coords}, {heading}")
    ax = axes_or_new(ax)
    p = motion.path
    ax.plot(p[:, i], p[:, j], color=color, lw=1.5, label="f, g, -f, -g")
    s, e = motion.start, motion.start + motion.predicted
    ax.plot([s[i], e[i]], [s[j], e[j]], "k--", lw=1, label="eps^2 [f, g]")
    if heading is not None:
        legs = (len(p) - 1) // 4
        scale = 0.15 * max(float(np.ptp(p[:, i])), float(np.ptp(p[:, j])), PLOT_EXTENT_FLOOR)
        for k in range(0, len(p), max(legs, 1)):
            th = p[k, heading]
            ax.arrow(
                p[k, i],
                p[k, j],
                scale * np.cos(th),
                scale * np.sin(th),
                color="C3",
                width=0,
                head_width=0.3 * scale,
                length_includes_head=True,
            )
    ax.set_xlabel(f"q[{i}]")
    ax.set_ylabel(f"q[{j}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_polhodes(
    motions: Sequence[TorqueFreeMotion],
    ax: Any = None,
    *,
    ellipsoid: bool = True,
    colors: Sequence[str] | None = None,
) -> Any:
    """Draw polhodes: the paths of body angular velocity on the energy ellipsoid (section 8.7).

    Each motion's ``omega`` lies on ``w^T I w = 2T``; the first motion's
    ellipsoid is drawn as a wireframe (figure 8.4).

    Parameters
    ----------
    motions : sequence of TorqueFreeMotion
        Integrated motions (same inertia, e.g. several initial conditions).
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        Where to draw (created with ``projection="3d"`` if None).
    ellipsoid : bool
        Draw the ellipsoid of the first motion.
    colors : sequence of str, optional
        One colour per motion.

    Returns
    -------
    Axes3D

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechmanip.symbolic.euler import torque_free_motion
    >>> m = torque_free_motion(np.diag([1.0, 2.0, 3.0]), [0.2, 1.0, 0.2], 10.0)
    >>> ax = plot_polhodes([m])
    >>> ax.name
    '3d'
    """
    if not motions:
        raise ValidationError("Expected at least one TorqueFreeMotion")
    for k, m in enumerate(motions):
        if not isinstance(m, TorqueFreeMotion):
            raise ValidationError(f"Expected motions[{k}] as TorqueFreeMotion")
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure().add_subplot(projection="3d")
    if ellipsoid:
        first = motions[0]
        w, V = np.linalg.eigh(first.inertia)
        radii = np.sqrt(2.0 * first.energy[0] / w)
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 30), np.linspace(0, np.pi, 16))
        pts = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)], axis=-1)
        xyz = (pts * radii) @ V.T
        ax.plot_wireframe(xyz[..., 0], xyz[..., 1], xyz[..., 2], color="0.8", lw=0.4)
    for k, m in enumerate(motions):
        c = colors[k] if colors is not None else f"C{k % 10}"
        ax.plot(m.omega[:, 0], m.omega[:, 1], m.omega[:, 2], color=c, lw=1.5)
    ax.set_xlabel("w1")
    ax.set_ylabel("w2")
    ax.set_zlabel("w3")
    return ax
