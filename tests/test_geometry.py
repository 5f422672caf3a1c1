"""Shapes of the model: mass properties against independent references, invariants, edge cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import (
    Box,
    Disc,
    Faces,
    PointSet,
    Polygon,
    Sphere,
    cross2,
    perp,
    polygon_area,
)


def _random_convex(rng: np.random.Generator, k: int = 7, scale: float = 1.0) -> np.ndarray:
    pts = rng.normal(size=(40, 2)) * scale
    hull = shapely.MultiPoint(pts).convex_hull
    return np.asarray(hull.exterior.coords)[:-1]


def _star(rng: np.random.Generator, k: int = 9) -> np.ndarray:
    """A simple, generally non-convex polygon: radii varying around a star."""
    t = np.sort(rng.uniform(0, 2 * np.pi, k))
    r = rng.uniform(0.3, 1.0, k)
    return np.stack([r * np.cos(t), r * np.sin(t)], axis=1)


def _monte_carlo(v: np.ndarray, rng: np.random.Generator, n: int = 400_000):
    lo, hi = v.min(0), v.max(0)
    pts = rng.uniform(lo, hi, size=(n, 2))
    inside = shapely.contains_xy(shapely.Polygon(v), pts[:, 0], pts[:, 1])
    box = float(np.prod(hi - lo))
    area = box * inside.mean()
    c = pts[inside].mean(0)
    j = box * np.mean(np.where(inside, ((pts - c) ** 2).sum(1), 0.0))
    return area, c, j


def test_planar_helpers() -> None:
    assert float(cross2([2.0, 0.0], [0.0, 3.0])) == 6.0
    np.testing.assert_array_equal(perp([[1.0, 2.0]]), [[-2.0, 1.0]])
    with pytest.raises(ShapeError):
        cross2([1.0, 2.0, 3.0], [1.0, 0.0])
    with pytest.raises(ShapeError):
        perp([1.0])


def test_rectangle_mass_properties_closed_form() -> None:
    r = Polygon.rectangle(3.0, 2.0, center=[5.0, -1.0])
    assert r.area == pytest.approx(6.0)
    np.testing.assert_allclose(r.centroid, [5.0, -1.0])
    assert r.inertia(mass=2.0) == pytest.approx(2.0 * (9.0 + 4.0) / 12.0)
    assert r.is_convex


@pytest.mark.parametrize("seed", range(4))
def test_polygon_mass_properties_against_monte_carlo(seed: int) -> None:
    rng = np.random.default_rng(seed)
    v = _star(rng) if seed % 2 else _random_convex(rng)
    p = Polygon(v)
    area, c, j = _monte_carlo(p.vertices, rng)
    assert p.area == pytest.approx(shapely.Polygon(v).area, rel=1e-12)
    np.testing.assert_allclose(p.centroid, np.asarray(shapely.Polygon(v).centroid.coords)[0],
                               atol=1e-12)  # fmt: skip
    assert p.area == pytest.approx(area, rel=1e-2)
    np.testing.assert_allclose(p.centroid, c, atol=1e-2)
    assert p.second_moment() == pytest.approx(j, rel=2e-2)


@given(
    st.floats(-1e6, 1e6),
    st.floats(-1e6, 1e6),
    st.floats(-math.pi, math.pi),
    st.sampled_from([1e-12, 1e-3, 1.0, 1e3, 1e12]),
)
@settings(max_examples=60, deadline=None)
def test_mass_properties_are_frame_and_scale_covariant(
    tx: float, ty: float, theta: float, s: float
) -> None:
    base = Polygon(np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 0.4], [0.0, 1.0]]))
    moved = Polygon(base.vertices * s).transformed(theta, [tx * s, ty * s])
    assert moved.area == pytest.approx(base.area * s * s, rel=1e-9)
    c, sn = math.cos(theta), math.sin(theta)
    expect = np.array([[c, -sn], [sn, c]]) @ (base.centroid * s) + [tx * s, ty * s]
    np.testing.assert_allclose(
        moved.centroid, expect, rtol=1e-9, atol=1e-9 * s * (1 + abs(tx) + abs(ty))
    )
    assert moved.inertia(mass=3.0) == pytest.approx(base.inertia(mass=3.0) * s * s, rel=1e-6)


def test_far_from_origin_centroid_keeps_its_digits() -> None:
    p = Polygon.rectangle(1.0, 1.0, center=[1e8, -1e8])
    np.testing.assert_allclose(p.centroid, [1e8, -1e8], rtol=0, atol=1e-7)
    assert p.inertia(mass=6.0) == pytest.approx(1.0, rel=1e-6)


def test_clockwise_input_is_reversed_or_refused() -> None:
    cw = [[0, 0], [0, 1], [1, 1], [1, 0]]
    assert polygon_area(cw) == -1.0
    assert Polygon(cw).area == 1.0
    with pytest.raises(ShapeError, match="counter-clockwise"):
        Polygon(cw, orient=False)


@pytest.mark.parametrize(
    "bad",
    [
        [[0, 0], [1, 0]],  # too few
        [[0, 0], [1, 0], [2, 0]],  # flat
        [[0, 0], [1, 0], [1, 0], [0, 1]],  # repeated vertex
        [[0, 0], [1, 1], [1, 0], [0, 1]],  # bow tie
    ],
)
def test_degenerate_polygons_are_refused(bad: list[list[float]]) -> None:
    with pytest.raises(ShapeError):
        Polygon(bad)


def test_non_finite_polygon_is_refused() -> None:
    with pytest.raises(ValidationError):
        Polygon([[0, 0], [1, 0], [np.nan, 1]])


def test_faces_of_a_polygon_contain_its_edges() -> None:
    rng = np.random.default_rng(3)
    p = Polygon(_random_convex(rng))
    f = p.faces()
    v = p.vertices
    w = np.roll(v, -1, axis=0)
    for k in range(f.count):
        for point in (v[k], w[k]):
            assert f.normal[k] @ point == pytest.approx(f.offset[k], abs=1e-12)
            s = f.tangent[k] @ point
            assert f.lower[k, 0] - 1e-12 <= s <= f.upper[k, 0] + 1e-12
        # the whole polygon is on the inner side of every face
        assert np.all(v @ f.normal[k] <= f.offset[k] + 1e-12)
    np.testing.assert_allclose(f.tangent, perp(f.normal))


def _halfplane_box(n: np.ndarray, c: float) -> np.ndarray:
    """A large square covering the part of the 10-box where n . x <= c."""
    nn = n / np.linalg.norm(n)
    t = np.array([-nn[1], nn[0]])
    base = nn * c / np.linalg.norm(n)
    big = 100.0
    return np.array(
        [base + big * t, base - big * t, base - big * t - big * nn, base + big * t - big * nn]
    )


@pytest.mark.parametrize("seed", range(6))
def test_clip_agrees_with_shapely(seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = Polygon(_random_convex(rng) if seed % 2 == 0 else _star(rng))
    n, c = rng.normal(size=2), float(rng.uniform(-0.3, 0.3))
    piece = p.clip(n, c)
    ref = shapely.Polygon(p.vertices).intersection(shapely.Polygon(_halfplane_box(n, c)))
    largest = max((g.area for g in getattr(ref, "geoms", [ref])), default=0.0)
    if piece is None:
        assert largest == pytest.approx(0.0, abs=1e-12)
    else:
        assert piece.area == pytest.approx(largest, rel=1e-9)
        assert np.all(piece.vertices @ n <= c + 1e-9)
    assert Polygon.rectangle(1.0, 1.0).clip([1.0, 0.0], -5.0) is None


def test_contains_and_support() -> None:
    p = Polygon.regular(6, 1.0)
    assert p.contains([[0.0, 0.0], [0.99, 0.0], [1.01, 0.0]]).tolist() == [True, True, False]
    np.testing.assert_allclose(p.support([1.0, 0.0]), [1.0, 0.0])


def test_disc_box_sphere_closed_forms() -> None:
    assert Disc(2.0).area == pytest.approx(4 * math.pi)
    assert Disc(2.0).inertia(mass=3.0) == pytest.approx(6.0)
    b = Box([1.0, 2.0, 3.0], center=[1.0, 1.0, 1.0])
    assert b.volume == 6.0
    np.testing.assert_allclose(np.diag(b.inertia(12.0)), [13.0, 10.0, 5.0])
    assert b.contact_points.shape == (8, 3)
    assert Sphere(0.5).volume == pytest.approx(math.pi / 6)
    np.testing.assert_allclose(Sphere(1.0).inertia(5.0), 2.0 * np.eye(3))


def test_box_faces_hold_its_corners() -> None:
    b = Box([1.0, 2.0, 3.0], center=[0.5, -1.0, 2.0])
    f = b.faces()
    corners = b.contact_points
    for k in range(6):
        t2 = np.cross(f.normal[k], f.tangent[k])
        on = np.isclose(corners @ f.normal[k], f.offset[k])
        assert on.sum() == 4
        assert np.all(corners @ f.normal[k] <= f.offset[k] + 1e-12)
        for corner in corners[on]:
            a, bb = corner @ f.tangent[k], corner @ t2
            assert f.lower[k, 0] - 1e-12 <= a <= f.upper[k, 0] + 1e-12
            assert f.lower[k, 1] - 1e-12 <= bb <= f.upper[k, 1] + 1e-12


def test_point_sets_and_faces_validation() -> None:
    ps = PointSet([[0, 0, 0], [1, 0, 0]], radius=0.1)
    assert ps.dim == 3 and ps.measure == 0.0 and ps.faces().count == 0
    with pytest.raises(ShapeError):
        PointSet(np.zeros((0, 2)))
    with pytest.raises(ShapeError):
        PointSet([[0, 0]], faces=Faces.empty(3))
    with pytest.raises(ValidationError):
        Faces.empty(4)
    with pytest.raises(ValidationError):
        Disc(-1.0)
    with pytest.raises(ValidationError):
        Box([1.0, 0.0, 1.0])
    with pytest.raises(ValidationError):
        Polygon.regular(2, 1.0)


def test_shapes_are_frozen_values() -> None:
    p = Polygon.rectangle(1.0, 1.0)
    with pytest.raises(ValueError):
        p.vertices[0, 0] = 5.0
    assert p == Polygon.rectangle(1.0, 1.0)
    assert len({p, Polygon.rectangle(1.0, 1.0)}) == 1


def test_a_polygon_is_accepted_wherever_vertices_are() -> None:
    from mechmanip.convex.synthesis import polygon_boundary_contacts
    from mechmanip.planning.orienting import plan_pushes

    sq = Polygon.rectangle(4.0, 2.0)
    np.testing.assert_array_equal(np.asarray(sq), sq.vertices)
    assert plan_pushes(sq).holds == plan_pushes(sq.vertices).holds
    assert len(polygon_boundary_contacts(sq)) == len(polygon_boundary_contacts(sq.vertices))


@pytest.mark.parametrize("scale", [1e-9, 1.0, 1e9])
def test_convexity_is_scale_free(scale: float) -> None:
    with_collinear = Polygon(np.array([[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]) * scale)
    assert with_collinear.is_convex and not with_collinear.convexity(strict=True)
    assert Polygon.rectangle(2 * scale, scale).convexity(strict=True)
    assert not Polygon(_star(np.random.default_rng(1)) * scale).is_convex
