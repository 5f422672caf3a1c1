"""Tests of mechmanip.plotting, rendered with the Agg backend."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.axes import Axes
from matplotlib.patches import Circle
from matplotlib.text import Annotation

from mechmanip.errors import ValidationError
from mechmanip.planar import (
    OrientedPoint,
    centrodes,
    elliptic_trammel_poses,
    four_bar_joints,
)
from mechmanip.plotting import plot_centrodes, plot_four_bar, plot_oriented_points

FOUR_BAR = ((0.0, 0.0), (3.0, 0.5), 1.0, 3.5, 2.5)


def render(ax: Axes) -> None:
    """Draw the figure, so that an invalid artist fails the test."""
    ax.figure.canvas.draw()


def test_plot_oriented_points_labels_and_arrows() -> None:
    points = [
        OrientedPoint.finite(1.0, 0.5),
        OrientedPoint.finite(-1.0, 0.25, sign=-1),
        OrientedPoint.finite(0.0, -2.0, sign=-1),
        OrientedPoint.at_infinity([0.0, 1.0]),
    ]
    ax = plot_oriented_points(points)
    render(ax)
    assert isinstance(ax, Axes)
    assert len(ax.lines) == 2  # one marker line per sign class
    positive, negative = ax.lines
    np.testing.assert_allclose(np.asarray(positive.get_xydata()), [[1.0, 0.5]], atol=1e-12)
    np.testing.assert_allclose(
        np.asarray(negative.get_xydata()), [[-1.0, 0.25], [0.0, -2.0]], atol=1e-12
    )
    labels = [t.get_text() for t in ax.texts if not isinstance(t, Annotation)]
    assert sorted(labels) == sorted(["+", "\N{MINUS SIGN}", "\N{MINUS SIGN}"])
    arrows = [t for t in ax.texts if isinstance(t, Annotation)]
    assert len(arrows) == 1
    head, tail = np.asarray(arrows[0].xy), np.asarray(arrows[0].xyann)
    direction = (head - tail) / np.linalg.norm(head - tail)
    np.testing.assert_allclose(direction, [0.0, 1.0], atol=1e-12)  # points outward, +y
    circles = [p for p in ax.patches if isinstance(p, Circle)]
    assert len(circles) == 1
    assert circles[0].get_radius() == pytest.approx(1.25 * 2.0)
    assert np.linalg.norm(tail) == pytest.approx(1.25 * 2.0)


def test_plot_oriented_points_uses_given_axes_and_options() -> None:
    _fig, given = plt.subplots()
    ax = plot_oriented_points(
        [OrientedPoint.finite(0.0, 0.0), OrientedPoint.at_infinity([-1.0, 0.0])],
        ax=given,
        labels=False,
        radius=3.0,
    )
    render(ax)
    assert ax is given
    assert [t.get_text() for t in ax.texts] == [""]  # only the arrow annotation
    assert ax.patches[0].get_radius() == pytest.approx(3.0)  # type: ignore[attr-defined]
    assert ax.get_xlim()[1] == pytest.approx(3.6)


def test_plot_oriented_points_rejects_non_points() -> None:
    with pytest.raises(ValidationError, match=r"points\[1\] to be an OrientedPoint"):
        plot_oriented_points([OrientedPoint.finite(0, 0), (1.0, 2.0, 1.0)])  # type: ignore[list-item]


def test_plot_centrodes_draws_touching_curves() -> None:
    theta = np.linspace(0.1, 1.4, 200)
    result = centrodes(elliptic_trammel_poses(1.0, theta), theta)
    ax = plot_centrodes(result, index=50)
    render(ax)
    assert [line.get_label() for line in ax.lines] == [
        "fixed centrode",
        "moving centrode",
        "instantaneous centre",
    ]
    fixed, moving, centre = ax.lines
    np.testing.assert_allclose(np.asarray(fixed.get_xydata()), result.fixed, atol=1e-12)
    placed = np.asarray(moving.get_xydata())
    # The moving centrode, carried to sample 50, touches the fixed one at the centre.
    np.testing.assert_allclose(placed[50], result.fixed[50], atol=1e-9)
    np.testing.assert_allclose(np.asarray(centre.get_xydata()), [result.fixed[50]], atol=1e-12)
    # It is drawn as the circle of radius L/2 about the coupler's midpoint at sample 50.
    x, y, t = result.poses[50]
    midpoint = np.array([x, y]) + 0.5 * np.array([np.cos(t), np.sin(t)])
    np.testing.assert_allclose(np.linalg.norm(placed - midpoint, axis=1), 0.5, atol=1e-4)
    assert ax.get_legend() is not None


def test_plot_centrodes_at_infinity_has_empty_marker() -> None:
    s = np.linspace(0.0, 1.0, 5)
    result = centrodes(np.column_stack([s, s, np.zeros(5)]), s)
    ax = plot_centrodes(result)
    render(ax)
    assert len(ax.lines) == 3
    assert len(ax.lines[2].get_xydata()) == 0  # type: ignore[arg-type]


def test_plot_centrodes_bad_inputs() -> None:
    theta = np.linspace(0.1, 1.4, 10)
    result = centrodes(elliptic_trammel_poses(1.0, theta), theta)
    with pytest.raises(ValidationError, match=r"index in \[-10, 10\)"):
        plot_centrodes(result, index=10)
    with pytest.raises(ValidationError, match="Centrodes result"):
        plot_centrodes(np.zeros((3, 2)))  # type: ignore[arg-type]


def test_plot_four_bar_links_and_kennedy_construction() -> None:
    phi = 3.0
    ax = plot_four_bar(*FOUR_BAR, phi)
    render(ax)
    assert len(ax.lines) == 8  # ground, crank, coupler, rocker, joints, 2 lines, centre
    ground, crank, coupler, rocker, joints = ax.lines[:5]
    a, b = (x[0] for x in four_bar_joints(*FOUR_BAR, [phi]))
    np.testing.assert_allclose(np.asarray(coupler.get_xydata()), [a, b], atol=1e-12)
    length = np.linalg.norm(np.diff(np.asarray(coupler.get_xydata()), axis=0))
    assert length == pytest.approx(3.5, abs=1e-12)
    np.testing.assert_allclose(np.asarray(crank.get_xydata())[0], FOUR_BAR[0], atol=1e-12)
    np.testing.assert_allclose(np.asarray(rocker.get_xydata())[0], FOUR_BAR[1], atol=1e-12)
    assert len(np.asarray(joints.get_xydata())) == 4
    assert ground.get_linestyle() == "--"
    # The dotted crank line O_a -> IC passes through A (Kennedy's theorem).
    crank_line = np.asarray(ax.lines[5].get_xydata())
    u, v = crank_line[1] - crank_line[0], a - crank_line[0]
    assert abs(u[0] * v[1] - u[1] * v[0]) < 1e-9
    assert [t.get_text() for t in ax.texts] == ["O_a", "O_b", "A", "B", "IC +"]


def test_plot_four_bar_without_centre_and_at_infinity() -> None:
    ax = plot_four_bar(*FOUR_BAR, 3.0, show_center=False, linewidth=1.0)
    render(ax)
    assert len(ax.lines) == 5
    assert ax.lines[1].get_linewidth() == pytest.approx(1.0)
    parallelogram = plot_four_bar([0, 0], [2, 0], 1.0, 2.0, 1.0, math.pi / 3)
    render(parallelogram)
    assert len(parallelogram.lines) == 5
    assert any("IC at infinity" in t.get_text() for t in parallelogram.texts)


def test_plot_four_bar_cannot_assemble() -> None:
    with pytest.raises(ValidationError, match="cannot be assembled"):
        plot_four_bar([0, 0], [5, 0], 1.0, 1.0, 1.0, 0.0)


def test_plot_wrench_cone_draws_rays_and_hull() -> None:
    from mechmanip.plotting import plot_wrench_cone

    square = [[0, 1, -1], [1, 0, 1], [0, -1, -1], [-1, 0, 1]]
    ax = plot_wrench_cone(square, labels=["a", "b", "c", "d"])
    assert len(ax.lines) == 4 and len(ax.texts) == 4
    assert len(ax.collections) == 2  # the origin marker and the hull
    ax = plot_wrench_cone(square[:3], hull=True)  # too few points for a hull: no shading
    assert len(ax.collections) == 1
    with pytest.raises(ValidationError, match="non-zero"):
        plot_wrench_cone([[0, 0, 0]])
    with pytest.raises(ValidationError, match="labels"):
        plot_wrench_cone(square, labels=["a"])
