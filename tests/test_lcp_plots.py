"""Plots of contact modes, force duals, the sliding rod and tray tilting (Agg backend)."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.axes import Axes

from mechmanip.errors import ValidationError
from mechmanip.lcp.modes import mode_wrench_cone
from mechmanip.lcp.plots import (
    plot_allen_wrench,
    plot_mode_arrangement,
    plot_mode_wrench_cone,
    plot_sliding_rod_consistency,
    plot_tilt_map,
    plot_tilt_simulation,
)
from mechmanip.lcp.tray import allen_wrench, simulate_tilt, tilt_mode_map, tray_body, tray_contacts

WRENCH = allen_wrench()


def render(ax: Axes) -> None:
    ax.figure.canvas.draw()


def test_arrangement_labels_the_modes_of_figure_8_8() -> None:
    ax = plot_mode_arrangement(tray_contacts(WRENCH, "corner"), extent=0.07)
    render(ax)
    labels = {t.get_text() for t in ax.texts}
    assert {"ssss", "lsss", "rsrs", "fsss"} <= labels  # regions, segments and points (+ sheet)
    ax = plot_mode_arrangement(tray_contacts(WRENCH, "corner"), extent=0.07, sheet=-1)
    assert {"sssf", "sssr"} <= {t.get_text() for t in ax.texts}  # clockwise about contact 4
    with pytest.raises(ValidationError):
        plot_mode_arrangement(tray_contacts(WRENCH, "corner"), sheet=0)
    with pytest.raises(ValidationError):
        plot_mode_arrangement(tray_contacts(WRENCH, "corner"), extent=0.0)


def test_arrangement_zoom_separates_the_points_near_contact_1() -> None:
    # fsss (centre at contact 1) and rsrs (crossing of normals 1 and 3) are 2 mm apart
    ax = plot_mode_arrangement(tray_contacts(WRENCH, "corner"), extent=0.004, center=(0.001, 0.03))
    render(ax)
    assert ax.get_xlim() == pytest.approx((-0.003, 0.005))
    where = {t.get_text(): t.xy for t in ax.texts if hasattr(t, "xy")}
    assert {"fsss", "rsrs"} <= set(where)
    np.testing.assert_allclose(where["fsss"], (0.0, 0.03), atol=1e-12)
    np.testing.assert_allclose(where["rsrs"], (0.002, 0.03), atol=1e-12)
    # grid rows that fall on the line of contact 1 are not mistaken for regions
    regions = [t.get_text() for t in ax.texts if not hasattr(t, "xy") and t.get_color() != "C7"]
    assert sorted(set(regions) - {"1", "2", "3", "4"}) == ["ssss"]


def test_wrench_cone_triangle_has_the_force_duals_as_corners() -> None:
    cone = mode_wrench_cone(tray_body(WRENCH), "rsrs")
    ax = plot_mode_wrench_cone(cone)
    render(ax)
    (tri,) = ax.patches
    corners = np.asarray(tri.get_xy())[:3]  # type: ignore[attr-defined]
    expected = np.array([d.euclidean for d in cone.force_duals])
    assert sorted(map(tuple, corners.round(9))) == sorted(map(tuple, expected.round(9)))
    # figure 8.9's names: the acceleration centre and the negated forces of contacts 1 and 3
    assert [t.get_text() for t in ax.texts] == ["a", "\N{MINUS SIGN}c1", "\N{MINUS SIGN}c3"]
    fixed = plot_mode_wrench_cone(mode_wrench_cone(tray_body(WRENCH), "fsss"))
    assert [t.get_text() for t in fixed.texts][-2:] == [
        "\N{MINUS SIGN}c1\u2032",
        "\N{MINUS SIGN}c1\u2033",
    ]


def test_sliding_rod_plot_marks_the_book_case_inconsistent() -> None:
    ax = plot_sliding_rod_consistency(n=5, mark=(30.0, 75.0))
    render(ax)
    bad = ax.lines[0]
    assert bad.get_label() == "no consistent mode"
    assert len(np.asarray(bad.get_xydata())) > 0


def test_tilt_map_wedges_cover_the_circle() -> None:
    m = tilt_mode_map(WRENCH, "corner")
    ax = plot_tilt_map(m)
    render(ax)
    widths = [p.theta2 - p.theta1 for p in ax.patches]  # type: ignore[attr-defined]
    assert sum(widths) == pytest.approx(360.0)


def test_wrench_and_simulation_drawings() -> None:
    ax = plot_allen_wrench(WRENCH, "wall")
    assert [t.get_text() for t in ax.texts] == ["3", "4"]
    run = simulate_tilt(WRENCH, "wall", 1.2 * math.pi, duration=0.3)
    ax = plot_tilt_simulation(WRENCH, run, frames=4)
    render(ax)
    assert len(ax.patches) == 4
    np.testing.assert_allclose(np.asarray(ax.lines[0].get_xydata())[-1], run.final_pose[:2])
    with pytest.raises(ValidationError):
        plot_allen_wrench(WRENCH, "ceiling")
