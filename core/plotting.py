"""Matplotlib drawings of mechmanip's planar constructions.

Every function takes ``ax=None`` (a new figure is created when it is None),
draws on the axes and returns them, so drawings compose; none calls
``plt.show``. Matplotlib is imported when a function is called, so
``import mechmanip`` stays light.

This module gathers :mod:`mechmanip.plane_plots` (oriented points, centrodes,
four-bars, wrench cones, and :func:`axes_or_new`) and
:mod:`mechmanip.graphical_plots` (Reuleaux's method, moment labeling, the
force dual, the zigzag locus).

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

from mechmanip.graphical_plots import (
    plot_cone_region,
    plot_contacts,
    plot_force_dual,
    plot_moment_labels,
    plot_reuleaux,
    plot_zigzag,
)
from mechmanip.plane_plots import (
    MINUS,
    PLUS,
    axes_or_new,
    plot_centrodes,
    plot_four_bar,
    plot_oriented_points,
    plot_wrench_cone,
)

__all__ = [
    "MINUS",
    "PLUS",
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
