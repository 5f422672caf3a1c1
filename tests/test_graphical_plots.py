"""The graphical-method drawings render (Agg) and draw what the regions hold."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.axes import Axes
from matplotlib.patches import Polygon

from mechmanip import Contact
from mechmanip.errors import ValidationError
from mechmanip.graphical import (
    force_dual_hull,
    moment_labeling,
    oriented_hull,
    reuleaux,
    zigzag_locus,
)
from mechmanip.plotting import (
    plot_cone_region,
    plot_contacts,
    plot_force_dual,
    plot_moment_labels,
    plot_reuleaux,
    plot_zigzag,
)

SQUARE = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
ANTIPARALLEL = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
TRIANGLE = np.array([[-1.5, -0.8], [1.5, -0.8], [0.0, 1.8]])


def edge_contact(i: int, mu: float = 0.0) -> Contact:
    a, b = TRIANGLE[i], TRIANGLE[(i + 1) % 3]
    e = b - a
    return Contact(a + 0.6 * e, np.array([-e[1], e[0]]) / np.linalg.norm(e), mu=mu)


def render(ax: Axes) -> None:
    ax.figure.canvas.draw()


def labelled(ax: Axes, label: str) -> list[object]:
    return [a for a in [*ax.patches, *ax.lines] if a.get_label() == label]


def test_region_polygons_are_drawn_as_computed() -> None:
    region = reuleaux(ANTIPARALLEL, box=(-2, 2, -2, 2))
    ax = plot_cone_region(region)
    render(ax)
    (neg,) = labelled(ax, "negative region")
    assert isinstance(neg, Polygon) and np.allclose(neg.get_xy()[:-1], region.negative)
    assert labelled(ax, "positive region") == []
    assert len(labelled(ax, "ideal points")) == 2  # the two ends of the strip at infinity
    assert "−" in [t.get_text() for t in ax.texts]


def test_segment_point_and_whole_plane_regions() -> None:
    seg = oriented_hull([[0, 0, 1], [1, 0, 1]], box=(-2, 2, -2, 2))
    ax = plot_cone_region(seg)
    render(ax)
    (line,) = labelled(ax, "positive region")
    assert np.allclose(np.column_stack(line.get_data()), seg.positive)
    whole = oriented_hull([[0, 0, 1], [0, 0, -1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    ax = plot_cone_region(whole)
    render(ax)
    assert any("whole oriented plane" in t.get_text() for t in ax.texts)
    empty = moment_labeling([edge_contact(i, mu=0.5) for i in range(3)])  # figure 6.10
    ax = plot_cone_region(empty)
    render(ax)
    assert any("empty" in t.get_text() for t in ax.texts)
    assert labelled(ax, "positive region") == labelled(ax, "negative region") == []
    with pytest.raises(ValidationError):
        plot_cone_region("region")


def test_plot_reuleaux_draws_normals_labels_and_region() -> None:
    _fig, ax = plt.subplots()
    out = plot_reuleaux(ANTIPARALLEL, ax, outline=SQUARE, box=(-3, 3, -3, 3))
    assert out is ax
    render(ax)
    texts = [t.get_text() for t in ax.texts]
    assert texts.count("+") >= 2 and texts.count("−") >= 3  # per-normal labels + region label
    assert len(labelled(ax, "line")) == 2 and len(labelled(ax, "outline")) == 1
    assert len(labelled(ax, "negative region")) == 1


def test_plot_moment_labels_with_friction_cones() -> None:
    block = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.5), Contact([1.0, 0.0], [0.0, 1.0], mu=0.5)]
    ax = plot_moment_labels(block, outline=[[-1, 0], [1, 0], [1, 1], [-1, 1]])
    render(ax)
    assert len(labelled(ax, "friction cone")) == 2
    assert len(labelled(ax, "line")) == 4
    region = moment_labeling(block)
    for name, poly in (("positive region", region.positive), ("negative region", region.negative)):
        drawn = labelled(ax, name)
        assert len(drawn) == (1 if poly.shape[0] else 0)
    # wrench rows instead of contacts
    ax = plot_moment_labels(np.array([[0.0, 1.0, 0.5], [0.0, -1.0, 0.5]]), outline=SQUARE)
    render(ax)
    assert len(labelled(ax, "line")) == 2


def test_plot_force_dual_marks_duals_and_hull() -> None:
    contacts = [edge_contact(i) for i in range(3)]
    ax = plot_force_dual(contacts, outline=TRIANGLE)
    render(ax)
    region = force_dual_hull(contacts)
    assert labelled(ax, "origin")
    markers = labelled(ax, "positive") + labelled(ax, "negative")
    assert sum(len(m.get_xdata()) for m in markers) == 3
    (poly,) = labelled(ax, "positive region")
    assert np.allclose(poly.get_xy()[:-1], region.positive)


def test_plot_force_dual_with_ideal_duals() -> None:
    # a normal through the origin has an ideal dual
    ax = plot_force_dual([Contact([0.0, -1.0], [0.0, 1.0]), Contact([1.0, 0.0], [-1.0, 0.0])])
    render(ax)
    assert len(labelled(ax, "ideal dual")) == 2


def test_plot_zigzag_breaks_at_infinity() -> None:
    z = zigzag_locus(SQUARE)  # normals through the origin send the locus to infinity
    ax = plot_zigzag(z)
    render(ax)
    plus, minus = labelled(ax, "zigzag +"), labelled(ax, "zigzag −")
    assert plus and minus
    assert any(np.isnan(np.asarray(line.get_xdata(), dtype=float)).any() for line in plus + minus)
    with pytest.raises(ValidationError):
        plot_zigzag(SQUARE)


def test_plot_contacts_arrows_point_along_normals() -> None:
    c = Contact([0.0, 0.0], [0.0, 1.0], mu=0.3)
    ax = plot_contacts([c], length=1.0)
    render(ax)
    (arrow,) = [t for t in ax.texts if hasattr(t, "xyann")]
    assert np.allclose(arrow.xy, [0.0, 0.0]) and np.allclose(arrow.xyann, [0.0, -1.0])
    with pytest.raises(ValidationError):
        plot_contacts([Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])])


def _line_label_texts(ax: Axes) -> list[tuple[str, np.ndarray]]:
    """The ``+``/``−`` labels written beside lines of action (grey), with their positions."""
    return [
        (t.get_text(), np.array(t.get_position(), dtype=float))
        for t in ax.texts
        if t.get_text() in ("+", "−") and t.get_color() == "0.3"
    ]


def test_line_labels_are_the_moment_signs_figures_2_18_6_7() -> None:
    """Every + drawn beside a line is where that wrench's moment is positive (CCW), − negative."""
    from mechmanip.graphical import moment_label

    rng = np.random.default_rng(5)
    for _ in range(12):
        a = rng.uniform(0.0, 2.0 * np.pi)
        c = Contact(rng.uniform(-1, 1, 2), [np.cos(a), np.sin(a)], mu=float(rng.choice([0, 0.5])))
        drawn = (
            (plot_reuleaux([c], box=(-3, 3, -3, 3)), c.normal_wrench()[None, :]),
            (plot_moment_labels([c]), c.wrench_generators()),
        )
        for ax, lines in drawn:
            texts = _line_label_texts(ax)
            assert len(texts) == 2 * len(lines)
            for text, xy in texts:
                # the label belongs to the nearest line of action
                dist = np.abs(lines[:, :2] @ [-xy[1], xy[0]] - lines[:, 2])
                w = lines[int(np.argmin(dist / np.linalg.norm(lines[:, :2], axis=1)))]
                # the sign from scratch: the moment (p - xy) x f of the force f at p about xy
                p, f = c.point, w[:2]
                moment = (p[0] - xy[0]) * f[1] - (p[1] - xy[1]) * f[0]
                assert text == ("+" if moment > 0 else "−")
                assert moment_label(w, xy) == ("+" if moment > 0 else "-")
            plt.close(ax.figure)


def test_antipodal_pairs_get_one_plus_minus_label_and_origin_is_not_a_plus() -> None:
    from mechmanip.planar import OrientedPoint
    from mechmanip.plotting import plot_oriented_points

    pts = [
        OrientedPoint.finite(1, 1),
        OrientedPoint.finite(1, 1, sign=-1),
        OrientedPoint.finite(0, 2),
    ]
    ax = plot_oriented_points(pts)
    assert sorted(t.get_text() for t in ax.texts) == ["+", "±"]
    ax = plot_force_dual(ANTIPARALLEL)
    (origin,) = labelled(ax, "origin")
    assert origin.get_marker() != "+"  # a + marker would read as a label of the oriented plane


def test_segment_label_is_beside_the_segment_not_on_the_origin() -> None:
    """Figure 5.17 left: the − segment runs through the origin; its label must not hide there."""
    ax = plot_force_dual(ANTIPARALLEL, box=(-3, 3, -3, 3))
    (label,) = [t for t in ax.texts if t.get_text() == "−" and t.get_color() != "0.3"]
    x, y = label.get_position()
    assert np.hypot(x, y) > 0.5 and abs(y) > 0.1  # off the origin and off the segment y = 0
