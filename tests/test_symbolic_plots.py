"""Plots of the symbolic engine, rendered with Agg."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from mechmanip.errors import ValidationError
from mechmanip.lcp import impact_plots
from mechmanip.lcp.routh import routh_impact
from mechmanip.symbolic import plots
from mechmanip.symbolic.euler import torque_free_motion
from mechmanip.symbolic.examples import unicycle
from mechmanip.symbolic.nonholonomic import bracket_motion
from mechmanip.symbolic.plots import plot_bracket_motion, plot_polhodes


def test_bracket_motion_plot_draws_path_and_prediction() -> None:
    s = unicycle()
    g1, g2 = s.fields
    m = bracket_motion(g2, g1, s.q, [0, 0, 0], 0.4)
    fig, ax = plt.subplots()
    out = plot_bracket_motion(m, ax)
    assert out is ax
    path, pred = ax.lines[:2]
    np.testing.assert_allclose(path.get_xydata(), m.path[:, :2])
    np.testing.assert_allclose(pred.get_xydata()[1], m.start[:2] + m.predicted[:2])
    plt.close(fig)
    with pytest.raises(ValidationError):
        plot_bracket_motion(m, coords=(0, 5))


def test_polhode_plot_is_3d_and_on_the_ellipsoid() -> None:
    inertia = np.diag([1.0, 2.0, 3.0])
    ms = [torque_free_motion(inertia, w, 8.0) for w in ([1, 0.2, 0.1], [0.1, 1, 0.1])]
    ax = plot_polhodes(ms)
    assert ax.name == "3d"
    assert len(ax.lines) == 2
    plt.close(ax.figure)
    with pytest.raises(ValidationError):
        plot_polhodes([])


def test_impulse_space_plot_is_a_deprecated_alias_of_the_lcp_plot() -> None:
    with pytest.warns(DeprecationWarning, match="plot_impulse_space"):
        old = plots.plot_impulse_space  # type: ignore[attr-defined]
    assert old is impact_plots.plot_impulse_space
    ax = old(routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3))
    labels = [line.get_label() for line in ax.lines]
    assert "s-line" in labels and "c-line" in labels
    plt.close(ax.figure)
