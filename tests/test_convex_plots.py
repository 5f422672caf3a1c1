"""Tests of mechmanip.convex.plots, rendered with the Agg backend."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.axes import Axes
from matplotlib.patches import Circle, Polygon

from mechmanip.convex.limit_surface import barbell, fit_ellipsoid, polygon_support, ring_support
from mechmanip.convex.plots import (
    plot_ic_bounds,
    plot_limit_surface,
    plot_limit_surface_section,
    plot_push_trajectory,
    plot_stable_pushing_region,
)
from mechmanip.convex.pushing import simulate_pushing, stable_pushing_region
from mechmanip.errors import ValidationError

SQUARE = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
RECT = [[-2, -1], [2, -1], [2, 1], [-2, 1]]


def render(ax: Axes) -> None:
    ax.figure.canvas.draw()


def test_section_plot_draws_the_barbell_square_and_the_ellipse() -> None:
    bar = barbell()
    ax = plot_limit_surface_section(bar, (0, 2), count=32, ellipsoid=fit_ellipsoid(bar))
    render(ax)
    square, ellipse = ax.lines
    x, y = square.get_data()
    assert np.allclose(np.abs(x) + np.abs(y), 2.0, atol=1e-6)  # |fx| + |n| = 2
    ex, ey = ellipse.get_data()
    assert np.allclose((ex / 2) ** 2 + (ey / 2) ** 2, 1.0)
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("fx", "n")


def test_section_plot_of_the_dinner_plate_uses_given_axes() -> None:
    _fig, ax0 = plt.subplots()
    ax = plot_limit_surface_section(ring_support(1.0, 1.0, 0.25, nodes=64), count=24, ax=ax0)
    assert ax is ax0 and len(ax.lines) == 1
    x, _y = ax.lines[0].get_data()
    assert np.max(np.abs(x)) == pytest.approx(0.25, abs=1e-6)
    render(ax)


def test_surface_plot_fills_the_barbell_facets() -> None:
    ax = plot_limit_surface(barbell(), count=10)
    render(ax)
    assert ax.name == "3d"
    assert len(ax.collections) == 1 + 4  # wire-frame and four facets
    ax2 = plot_limit_surface(polygon_support(SQUARE, 1.0, 0.5, subdivisions=2), count=6)
    assert len(ax2.collections) == 1  # quadrature: no facets drawn


def test_ic_bounds_plot() -> None:
    ax = plot_ic_bounds([0.5, -1.0], [0, 0], 2**0.5, support_region=SQUARE, force=[0, 1])
    render(ax)
    labels = [line.get_label() for line in ax.lines]
    assert labels.count("strip") == 1 and "tip line" in labels and "bisector" in labels
    assert len(ax.lines) == 6  # tip line, bisector, the two strip edges, contact, centre
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend.count("strip") == 1
    assert any(isinstance(p, Circle) for p in ax.patches)
    tip = ax.lines[labels.index("tip line")]
    x, y = tip.get_data()
    # the tip line: (x - c).(p - c) = -a^2
    assert np.allclose(0.5 * np.asarray(x) - np.asarray(y), -2.0)


def test_stable_region_plot() -> None:
    reg = stable_pushing_region([[-2, -1], [2, -1]], [0, 1], 0.5, RECT)
    ax = plot_stable_pushing_region(reg, slider=RECT, window=20)
    render(ax)
    polys = [p for p in ax.patches if isinstance(p, Polygon)]
    assert len(polys) == len(reg.pieces) + 1
    colors = {tuple(np.round(p.get_facecolor()[:3], 3)) for p in polys[:-1]}
    assert len(colors) == 2  # both senses of rotation
    assert ax.get_xlim() == (-20.0, 20.0)
    marks = sorted(t.get_text() for t in ax.texts)
    assert marks == sorted(
        ["+"] * sum(sg > 0 for sg, _ in reg.pieces)
        + ["\N{MINUS SIGN}"] * sum(sg < 0 for sg, _ in reg.pieces)
    )
    legend = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"+ centres (counter-clockwise)", "- centres (clockwise)"} <= legend
    # the + marks sit left of the rectangle (a pusher turning CCW about a centre on the left)
    plus = [t.get_position() for t in ax.texts if t.get_text() == "+"]
    assert all(x < -2.0 for x, _ in plus)
    with pytest.raises(ValidationError):
        plot_stable_pushing_region(reg, window=-1.0)


def test_push_trajectory_plot() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=2)
    path = [[0.3, -1.0 + 0.1 * k, 0.0] for k in range(5)]
    traj = simulate_pushing(SQUARE, s, path, 0.2)
    ax = plot_push_trajectory(traj, SQUARE, every=2)
    render(ax)
    assert len(ax.lines) == 3 + 1  # outlines at steps 0, 2, 4 and the pusher path
    face = [[-1.0, 0.0], [1.0, 0.0]]
    ax2 = plot_push_trajectory(traj, SQUARE, pusher=face, every=4)
    assert len(ax2.lines) == 2 + 2
    with pytest.raises(ValidationError):
        plot_push_trajectory(traj, SQUARE, every=0)
