"""Chapter 4 plots render headless and return their axes."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mechmanip.errors import ShapeError
from mechmanip.planning.cspace import (
    OccupancyGrid,
    cspace_obstacle,
    cspace_obstacle_union,
    cspace_slices,
    polygon_grid,
    two_link_cspace,
)
from mechmanip.planning.plots import (
    plot_bfp,
    plot_cspace_slices,
    plot_nhp,
    plot_occupancy_grid,
    plot_path,
    plot_polygons,
    plot_visibility_graph,
)
from mechmanip.planning.search import (
    best_first_planner,
    collision_checker,
    nonholonomic_planner,
    refrigerator_actions,
)
from mechmanip.planning.visibility import visibility_shortest_path

TRI = np.array([[0, 0], [1, 0], [0.5, math.sqrt(3) / 2]])
TRI3 = TRI + np.array([3.0, 0.0])


def test_polygons_and_cobstacles_compose_on_one_axes() -> None:
    fig, ax = plt.subplots()
    out = plot_polygons([TRI3], ax)
    assert out is ax
    plot_polygons(cspace_obstacle(TRI - TRI.mean(0), TRI3), ax, color="C0", alpha=0.3)
    u = [[0, 0], [3, 0], [3, 2], [2, 2], [2, 1], [1, 1], [1, 2], [0, 2]]
    plot_polygons(cspace_obstacle_union(TRI, u), ax)
    assert len(ax.patches) == 3
    fig.canvas.draw()


def test_graph_path_and_grids() -> None:
    box = [[1, -1], [2, -1], [2, 1], [1, 1]]
    r = visibility_shortest_path([box], [0, 0], [3, 0.5])
    ax = plot_visibility_graph(r.graph, path=r.path, obstacles=[box])
    assert len(ax.lines) == 1 and len(ax.patches) == 1
    ax.figure.canvas.draw()
    g = polygon_grid([box], [-1, -2], [4, 2], (20, 16))
    b = best_first_planner(g, [0, 0], [3, 0.5])
    ax = plot_bfp(b, g)
    assert len(ax.images) == 1 and len(ax.lines) == 1
    arm = two_link_cspace([1, 1], [box], (30, 30))
    ax = plot_occupancy_grid(arm, degrees=True)
    assert ax.images[0].get_extent() == pytest.approx([-180, 180, -180, 180])
    with pytest.raises(ShapeError):
        plot_occupancy_grid(OccupancyGrid([0], [1], np.zeros(3, bool), (False,)))
    assert len(plot_path(np.zeros((0, 2))).lines) == 0


def test_nhp_and_slices() -> None:
    body = np.array([[-0.5, -0.4], [0.5, -0.4], [0.5, 0.4], [-0.5, 0.4]])
    room = [[0, 0], [4, 0], [4, 3], [0, 3]]
    r = nonholonomic_planner(
        [2, 1.5, 0],
        [1.2, 1.5, 0],
        refrigerator_actions(1, 0.8),
        collision_checker(body, workspace=room),
        dt=0.35,
        resolution=[0.1, 0.1, 0.2],
        periods=[None, None, 2 * math.pi],
        goal_atol=0.2,
    )
    assert r.holds
    ax = plot_nhp(r, obstacles=None, robot=body)
    assert len(ax.patches) == len(r.path)
    ax = plot_nhp(r, every=2)
    assert len(ax.collections) >= 2  # generated nodes and heading arrows
    s = cspace_slices(TRI, TRI3, np.deg2rad(np.arange(0, 360, 30)))
    ax = plot_cspace_slices(s)
    assert len(ax.lines) == 12
    ax.figure.canvas.draw()


def test_orienting_plots_draw_the_functions() -> None:
    from mechmanip.planning.orienting import (
        diameter,
        plan_pushes,
        push_function,
        radius,
        squeeze_function,
    )
    from mechmanip.planning.plots import (
        plot_diameter_function,
        plot_push_function,
        plot_radius_function,
        plot_squeeze_function,
    )

    rect = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
    ax = plot_radius_function(rect)
    x, y = ax.lines[4].get_data()
    np.testing.assert_allclose(y, radius(rect, x), atol=1e-12)  # the maximum of the sinusoids
    assert all(np.all(line.get_ydata() <= y + 1e-12) for line in ax.lines[:4])
    ax = plot_push_function(rect, plan=plan_pushes(rect))
    levels = {round(float(line.get_ydata()[0]), 9) for line in ax.lines}
    assert {round(float(d) % (2 * math.pi), 9) for d in push_function(rect).stable} <= levels | {
        0.0
    }
    assert len(ax.patches) == 1  # one interval narrower than the period (the widest step)
    brost = np.array([[0.0, -4.0], [6.0, -4.0], [-6.0, 8.0]])
    ax = plot_diameter_function(brost)
    x, y = ax.lines[0].get_data()
    np.testing.assert_allclose(y, diameter(brost, x), atol=1e-12)
    ax = plot_squeeze_function(brost)
    assert len(ax.lines) >= 3 * squeeze_function(brost).starts.size
    ax.figure.canvas.draw()


def test_peg_plot_marks_simunovic_point() -> None:
    from mechmanip.convex.assembly import peg_in_hole, simunovic_point
    from mechmanip.planning.plots import plot_peg_in_hole

    peg = peg_in_hole(1.0, 1.3, 1.2, 0.3)
    ax = plot_peg_in_hole(peg, insertion=[-0.5, -1.0])
    assert len(ax.patches) == 1
    marks = [line for line in ax.lines if line.get_marker() == "s"]
    np.testing.assert_allclose(np.ravel(marks[0].get_data()), simunovic_point(peg, [-0.5, -1.0]))
    thick = [line for line in ax.lines if line.get_linewidth() == 4]
    assert len(thick) == 1  # the stretch of the axis where a compliance centre jams
    assert len(ax.texts) == 1  # the label P
    ax.figure.canvas.draw()
    from mechmanip.convex.assembly import analyse_peg

    top = peg.tip + 3.0 * peg.axis
    r = analyse_peg(peg, [-0.5, -1.0, float(top[0] * -1.0 - top[1] * -0.5)])
    ax = plot_peg_in_hole(peg, forces=r.contact_forces)
    arrows = [t for t in ax.texts if t.get_text() == ""]
    assert len(arrows) == 2
    assert r.contact_forces is not None
    tips = np.array([a.xy for a in arrows]) - np.array([c.point for c in peg.contacts])
    cosines = np.sum(tips * r.contact_forces, axis=1) / (
        np.linalg.norm(tips, axis=1) * np.linalg.norm(r.contact_forces, axis=1)
    )
    np.testing.assert_allclose(cosines, 1.0, atol=1e-12)  # arrows along the contact forces


def test_peg_plot_draws_the_real_jamming_strip_edge_and_a_legend() -> None:
    """The dotted edge is the strip's bounded edge (through its vertex, along the force), which
    for a high-friction peg is not the line through P."""
    from mechmanip.convex.assembly import jamming_strip, peg_in_hole, simunovic_point
    from mechmanip.planning.plots import plot_peg_in_hole

    peg = peg_in_hole(1.0, 1.1727, 0.8054, 0.5947)
    f = np.array([0.0, -1.0])
    ax = plot_peg_in_hole(peg, insertion=f)
    strip = jamming_strip(peg, f)
    dotted = [line for line in ax.lines if line.get_linestyle() == ":"]
    assert len(dotted) == 1
    xy = np.c_[dotted[0].get_data()]
    assert np.allclose(xy[:, 0], -strip.moment_low)  # vertical line x = -m_low (m = -x for f)
    assert abs(float(simunovic_point(peg)[0]) + strip.moment_low) > 0.4  # not through P
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "Simunovic's point P" in labels and "edge of the jamming strip" in labels


def test_function_plots_label_equilibria_and_pi_ticks() -> None:
    from mechmanip.planning.plots import plot_push_function, plot_radius_function

    rect = [[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]]
    ax = plot_radius_function(rect)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["radius", "stable (minimum)", "unstable (maximum)"]
    np.testing.assert_allclose(ax.get_xticks(), np.arange(5) * math.pi / 2)
    ax = plot_push_function(rect)
    assert [t.get_text() for t in ax.get_yticklabels()] == ["0", "pi/2", "pi", "3pi/2", "2pi"]
    lo, hi = ax.get_ylim()
    assert lo < 0.0 and hi > 2 * math.pi  # the steps at 0 and 2 pi are not clipped
