"""Tests of mechmanip.lcp.impact_plots, rendered with the Agg backend."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.axes import Axes

from mechmanip.errors import ValidationError
from mechmanip.lcp.impact_plots import (
    MODE_COLORS,
    plot_impulse_space,
    plot_juggle,
    plot_juggle_convergence,
)
from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
from mechmanip.lcp.routh import particle_impact, routh_impact


def render(ax: Axes) -> None:
    ax.figure.canvas.draw()


def _path_lines(ax: Axes) -> list[np.ndarray]:
    """The drawn stage segments (two-point lines in a mode colour)."""
    colors = set(MODE_COLORS.values())
    return [
        np.column_stack(line.get_data())
        for line in ax.lines
        if line.get_color() in colors and len(line.get_xdata()) == 2
    ]


def test_impulse_space_draws_the_traced_path_of_example_1() -> None:
    r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    ax = plot_impulse_space(r)
    render(ax)
    segs = _path_lines(ax)
    assert len(segs) == len(r.stages) == 3
    for seg, s in zip(segs, r.stages, strict=True):
        np.testing.assert_allclose(seg, [s.start, s.end])
    colors = [line.get_color() for line in ax.lines if len(line.get_xdata()) == 2]
    assert MODE_COLORS["l"] in colors and MODE_COLORS["r"] in colors
    labels = [t.get_text() for t in ax.texts]
    assert "s-line" in labels and "c-line" in labels and "(1+e) $I_{nc}$" in labels
    # the s-line drawn satisfies -1 + 5 It + 2 In = 0
    sline = next(line for line in ax.lines if line.get_label() == "s-line")
    x, y = (np.asarray(a, dtype=float) for a in sline.get_data())
    np.testing.assert_allclose(-1 + 5 * x + 2 * y, 0.0, atol=1e-12)
    # the termination level (1 + e) Inc is drawn
    levels = [line.get_ydata()[0] for line in ax.lines if list(line.get_xdata()) == [0, 1]]
    assert any(np.isclose(lv, 1.5 * r.compression_impulse) for lv in levels)


def test_impulse_space_sliding_rod_and_particle_and_no_impact() -> None:
    _fig, axs = plt.subplots(1, 3)
    plot_impulse_space(routh_impact(1, 1, (-1, -4), (-1, 0), 0.5, 3.73), axs[0])
    p = particle_impact(1.0, [-0.1, -1.0], 0.0, 3.0)
    plot_impulse_space(p, axs[1], annotate=False)
    assert len(axs[1].texts) == 0
    graze = routh_impact(1, 1, (1, -2), (1, 0), 0.5, 0.3)
    ax = plot_impulse_space(graze, axs[2], box=(-1, 1, 0, 1))
    render(ax)
    assert _path_lines(ax) == [] and "no impact" in ax.get_title()
    assert ax.get_xlim() == (-1.0, 1.0)
    assert [line.get_color() for line in axs[0].lines].count(MODE_COLORS["f"]) == 2


def test_juggle_plots() -> None:
    puck = Puck()
    run = juggle(puck, MirrorLaw.tuned(puck, 0.5, 0.6), (0.7, 0.8), (0.0, 0.0), impacts=8)
    ax = plot_juggle(run, every=2)
    render(ax)
    assert len([line for line in ax.lines if len(line.get_xdata()) == 2]) >= 4  # bars drawn
    path = next(line for line in ax.lines if line.get_label() == "puck centre")
    assert len(path.get_xdata()) == 8 * 40
    hits = next(line for line in ax.lines if line.get_label() == "impacts")
    np.testing.assert_allclose(hits.get_xdata(), run.states[1:, 0])
    ax2 = plot_juggle_convergence(run)
    render(ax2)
    apex = next(line for line in ax2.lines if line.get_label() == "apex height")
    np.testing.assert_allclose(apex.get_ydata(), run.apex_heights)


def test_plot_input_checks() -> None:
    with pytest.raises(ValidationError, match="RouthImpact"):
        plot_impulse_space("not a result")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="JuggleResult"):
        plot_juggle(routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3))  # type: ignore[arg-type]
    puck = Puck()
    run = juggle(puck, MirrorLaw.tuned(puck, 0.5, 0.6), (0.7, 0.8), (0.0, 0.0), impacts=2)
    with pytest.raises(ValidationError, match="every"):
        plot_juggle(run, every=0)


def test_impulse_space_labels_stay_inside_and_plastic_has_one_level() -> None:
    p = particle_impact(1.0, [-0.3, -1.0], 0.0, 3.0)  # figure 9.3: e = 0, Inc = (1+e) Inc
    ax = plot_impulse_space(p)
    render(ax)
    labels = [t.get_text() for t in ax.texts]
    assert "$I_{nc}$" in labels and "(1+e) $I_{nc}$" not in labels
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    for t in ax.texts:
        if t.get_text() in ("s-line", "c-line"):
            x, y = t.xy  # type: ignore[attr-defined]
            assert x0 < x < x1 and y0 < y < y1, (t.get_text(), x, y)
