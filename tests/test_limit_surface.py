"""Planar sliding and limit surfaces (Mason 2001, section 6.6)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import nnls

from mechmanip.convex.limit_surface import (
    EllipsoidLimitSurface,
    SupportDistribution,
    barbell,
    center_of_friction,
    dissipated_power,
    fit_ellipsoid,
    friction_on_slider,
    frictional_load,
    limit_surface_facets,
    limit_surface_gauge,
    limit_surface_section,
    limit_surface_vertices,
    point_supports,
    polygon_support,
    ring_support,
    sample_limit_surface,
    twist_from_load,
)
from mechmanip.errors import ShapeError, ValidationError

RNG_SEED = 20260613


def _random_support(rng: np.random.Generator) -> SupportDistribution:
    n = int(rng.integers(1, 8))
    return point_supports(rng.normal(size=(n, 2)), rng.uniform(0.1, 1.0, n), rng.uniform(0.1, 1.0))


def _admissible_loads(s: SupportDistribution, rng: np.random.Generator, count: int) -> np.ndarray:
    """Random loads sum_i J_i^T f_i with |f_i| <= mu N_i (independent of the module)."""
    ang = rng.uniform(0, 2 * math.pi, (count, len(s.forces)))
    mag = s.radii * np.sqrt(rng.uniform(0, 1, (count, len(s.forces))))
    fx, fy = mag * np.cos(ang), mag * np.sin(ang)
    x, y = s.points[:, 0], s.points[:, 1]
    return np.stack([fx.sum(1), fy.sum(1), (x * fy - y * fx).sum(1)], axis=1)


def _independent_load(s: SupportDistribution, q: np.ndarray) -> np.ndarray:
    """Eq. 6.24-6.25 with the load sign, written out (not the module's code)."""
    x, y = s.points[:, 0], s.points[:, 1]
    vx, vy = q[0] - q[2] * y, q[1] + q[2] * x
    speed = np.hypot(vx, vy)
    fx, fy = s.radii * vx / speed, s.radii * vy / speed
    return np.array([fx.sum(), fy.sum(), (x * fy - y * fx).sum()])


# --- book examples -----------------------------------------------------------


@pytest.mark.parametrize("axis", ["x", "y"])
def test_barbell_extremes_exercise_6_7(axis: str) -> None:
    bar = barbell(2.0, 1.0, axis=axis)
    for k in range(3):
        d = np.zeros(3)
        d[k] = 1.0
        # the maximum of each coordinate over the limit set is the support function
        assert dissipated_power(bar, d) == pytest.approx(2.0)
        assert limit_surface_gauge(bar, d) == pytest.approx(0.5, abs=1e-7)


def test_barbell_load_sets_exercise_6_7_book_orientation() -> None:
    bar = barbell()  # supports (0, -1), (0, 1): LS_a in the plane n - fx = 0
    a = frictional_load(bar, [1, 0, 0])
    b = frictional_load(bar, [0, 1, 0])
    c = frictional_load(bar, [0, 0, 1])
    d = frictional_load(bar, [1, 0, 1])
    assert a.unique and np.allclose(a.load, [2, 0, 0])
    assert b.unique and np.allclose(b.load, [0, 2, 0])
    assert c.unique and np.allclose(c.load, [0, 0, 2])
    # (d) rotation about the support (0, 1): the facet {(1 + u, v, 1 - u) : u^2 + v^2 <= 1}
    assert not d.unique and d.stationary == (1,)
    for u, v in [(0.0, 0.0), (1.0, 0.0), (0.6, -0.8), (-0.3, 0.2)]:
        assert d.contains([1 + u, v, 1 - u])
    assert not d.contains([2.5, 0.0, -0.5])
    assert not d.contains([1.0, 0.0, 1.5])
    # its loads all yield the same motion: the normal cone at each is that twist
    for p in d.sample(5, seed=1):
        if np.linalg.norm(p - [1, 0, 1]) < 0.95:
            cone = twist_from_load(bar, p)
            assert cone.gauge == pytest.approx(1.0, abs=1e-7)
            assert np.allclose(cone.generators[0], np.array([1, 0, 1]) / math.sqrt(2), atol=1e-6)


def test_barbell_x_axis_load_sets() -> None:
    bar = barbell(axis="x")  # supports (-1, 0), (1, 0)
    assert np.allclose(frictional_load(bar, [1, 0, 0]).load, [2, 0, 0])
    assert np.allclose(frictional_load(bar, [0, 1, 0]).load, [0, 2, 0])
    assert np.allclose(frictional_load(bar, [0, 0, 1]).load, [0, 0, 2])
    r2 = math.sqrt(2)
    assert np.allclose(frictional_load(bar, [1, 0, 1]).load, [r2, 0, r2])
    assert not frictional_load(bar, [0, 1, 1]).unique  # about the support (-1, 0)


def test_barbell_facets_and_vertices_figure_6_15() -> None:
    bar = barbell()
    facets = limit_surface_facets(bar)
    assert len(facets) == 4
    for f in facets:
        assert not f.loads.unique
        assert f.loads.stationary == (f.index,)
    vertices = limit_surface_vertices(bar)
    assert len(vertices) == 4
    loads = sorted(tuple(np.round(v.load, 9)) for v in vertices)
    assert loads == sorted([(2.0, 0.0, 0.0), (-2.0, 0.0, 0.0), (0.0, 0.0, 2.0), (0.0, 0.0, -2.0)])
    for v in vertices:
        # every twist of the cone gives the vertex's load
        for w in np.linspace(0.05, 0.95, 5):
            q = w * v.generators[0] + (1 - w) * v.generators[1]
            assert np.allclose(frictional_load(bar, q).load, v.load, atol=1e-12)
        cone = twist_from_load(bar, v.load)
        assert cone.is_vertex
        got = sorted(tuple(np.round(g, 6)) for g in cone.generators)
        assert got == sorted(tuple(np.round(g, 6)) for g in v.generators)


def test_collinear_vertices_cones_map_to_their_loads() -> None:
    """Every twist of each vertex's cone gives the vertex load (independent eq. 6.24-6.25).

    Regression: the translation vertices' generators were chosen by the sign
    of a dot product of twists and came out negated for some line directions.
    """
    rng = np.random.default_rng(RNG_SEED + 5)
    checked = 0
    for _ in range(12):
        k = int(rng.integers(2, 6))
        d = rng.normal(size=2)
        d /= np.linalg.norm(d)
        pts = rng.normal(size=2) + np.sort(rng.uniform(-2, 2, k))[:, None] * d
        s = point_supports(pts, rng.uniform(0.1, 1, k), rng.uniform(0.2, 1))
        vertices = limit_surface_vertices(s)
        assert len(vertices) == 2 * k
        for v in vertices:
            for w in np.linspace(0.05, 0.95, 5):
                q = w * v.generators[0] + (1 - w) * v.generators[1]
                assert np.allclose(_independent_load(s, q), v.load, rtol=0, atol=1e-10)
            cone = twist_from_load(s, v.load)
            assert cone.is_vertex and cone.generators.shape == (2, 3)
            for g in v.generators:
                assert np.min(np.linalg.norm(cone.generators - g, axis=1)) < 1e-5
            checked += 1
    assert checked >= 2 * 2 * 12


def test_barbell_sections_circle_and_square() -> None:
    bar = barbell()
    square = limit_surface_section(bar, (0, 2), count=16)  # fy = 0: |fx| + |n| <= 2
    assert np.allclose(np.abs(square[:, 0]) + np.abs(square[:, 2]), 2.0, atol=1e-6)
    circle = limit_surface_section(bar, (1, 2), count=16)  # fx = 0: fy^2 + n^2 = 4
    assert np.allclose(np.hypot(circle[:, 1], circle[:, 2]), 2.0, atol=1e-6)
    disc = limit_surface_section(bar, (0, 1), count=16)  # n = 0: the force circle mu f0
    assert np.allclose(np.hypot(disc[:, 0], disc[:, 1]), 2.0, atol=1e-6)


def test_dinner_plate_exercise_6_8() -> None:
    plate = ring_support(1.0, 1.0, 0.25, nodes=512)
    assert np.allclose(frictional_load(plate, [1, 0, 0]).load, [0.25, 0, 0], atol=1e-12)
    assert np.allclose(frictional_load(plate, [0, 0, 1]).load, [0, 0, 0.25], atol=1e-12)
    # section in the fx-n plane (vy = 0, vary vx / omega): symmetric and convex,
    # between the inscribed diamond and the circumscribed square
    for ratio in np.linspace(-3, 3, 13):
        p = frictional_load(plate, [ratio, 0.0, 1.0]).load
        assert abs(p[1]) < 1e-12
        assert abs(p[0]) + abs(p[2]) >= 0.25 - 1e-9
        assert max(abs(p[0]), abs(p[2])) <= 0.25 + 1e-12
    # closed form for the IC at (0, 1), on the ring: the point at angle pi/2 + phi
    # moves along (sin(phi/2), -cos(phi/2)) with moment arm sin(phi/2) about the
    # origin, so averaging over the ring gives mu w (2/pi, 0, 2/pi)
    expected = 0.25 * np.array([2 / math.pi, 0.0, 2 / math.pi])
    assert np.allclose(frictional_load(plate, [1, 0, 1]).load, expected, rtol=0, atol=1e-5)


# --- invariants on random distributions --------------------------------------


def test_random_loads_on_surface_max_power_and_inverse() -> None:
    rng = np.random.default_rng(RNG_SEED)
    inverted = 0
    for _ in range(150):
        s = _random_support(rng)
        q = rng.normal(size=3)
        ls = frictional_load(s, q)
        p = ls.load
        # on the limit surface: the support function is attained, the gauge is 1
        assert float(p @ q) == pytest.approx(dissipated_power(s, q), rel=1e-12)
        assert limit_surface_gauge(s, p) == pytest.approx(1.0, abs=1e-7)
        # the maximum-power inequality against sampled admissible loads
        others = _admissible_loads(s, rng, 200)
        assert np.all((p - others) @ q >= -1e-12)
        # the load -> twist map inverts it
        cone = twist_from_load(s, p)
        assert not cone.on_facet  # a generic twist moves every support
        qn = q / np.linalg.norm(q)
        if cone.is_vertex:
            _coef, res = nnls(cone.generators.T, qn)
            assert res < 1e-6
        else:
            # the returned twist maps back to the load (load space: well conditioned)
            assert np.allclose(_independent_load(s, cone.generators[0]), p, rtol=0, atol=1e-8)
            # and is the twist itself. Two supports are collinear: near the vertices
            # (centres near their line) the inverse is ill conditioned, and a twist
            # 0.1 away maps to the same load to 1e-9 (seen here), so only the load is
            # compared there
            if len(s.forces) > 2:
                assert np.allclose(cone.generators[0], qn, atol=1e-5)
        inverted += 1
    assert inverted == 150


def test_inverse_map_is_polished_to_full_accuracy() -> None:
    """Regression: the Newton polish of the twist once took huge steps along the
    twist itself (the load's Jacobian is singular there) and gave up, leaving
    the interior-point twist, whose load was 2e-6 off."""
    s = point_supports(
        [[4.04, -2.13], [0.75, -1.35], [-0.05, -2.53], [3.73, -1.94]], [1.57, 1.11, 1.26, 0.16], 0.5
    )
    q = np.array([-0.56, -0.13, -1.17])
    p = frictional_load(s, q).load
    assert np.allclose(p, _independent_load(s, q), rtol=0, atol=1e-14)
    cone = twist_from_load(s, p)
    assert np.allclose(_independent_load(s, cone.generators[0]), p, rtol=0, atol=1e-9)
    assert np.allclose(cone.generators[0], q / np.linalg.norm(q), rtol=0, atol=1e-8)


def test_facet_loads_invert_to_the_rotation_about_the_support() -> None:
    rng = np.random.default_rng(RNG_SEED + 1)
    for _ in range(10):
        s = point_supports(rng.normal(size=(4, 2)), rng.uniform(0.2, 1, 4), 0.5)
        for facet in limit_surface_facets(s):
            p = facet.loads.load + 0.5 * facet.loads.disc_axes[0] @ rng.normal(size=2) / 2
            if not facet.loads.contains(p):
                continue
            cone = twist_from_load(s, p)
            assert cone.gauge == pytest.approx(1.0, abs=1e-7)
            assert np.allclose(cone.twist, facet.twist / np.linalg.norm(facet.twist), atol=1e-5)
            assert cone.on_facet and cone.resting == (facet.index,) and not cone.is_vertex


def test_non_collinear_supports_have_no_vertices_and_quadrature_no_facets() -> None:
    tri = point_supports([[0, 0], [1, 0], [0, 1]], [1, 1, 1], 0.5)
    assert limit_surface_vertices(tri) == []
    assert len(limit_surface_facets(tri)) == 6
    poly = polygon_support([[0, 0], [1, 0], [0, 1]], 1.0, 0.5)
    assert poly.continuous and limit_surface_facets(poly) == []
    line = point_supports([[0, 0], [1, 1], [3, 3]], [1, 2, 1], 0.5)
    assert len(limit_surface_vertices(line)) == 6


def test_sliding_force_against_independent_quadrature_eq_6_24() -> None:
    square = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    s = polygon_support(square, 4.0, 0.5, subdivisions=40)
    # independent midpoint grid over the square, uniform pressure 1
    g = (np.arange(400) + 0.5) / 400 * 2 - 1
    x, y = np.meshgrid(g, g)
    r = np.stack([x.ravel(), y.ravel()], axis=1)
    da = (2 / 400) ** 2
    ric = np.array([0.3, 1.7])  # IC, omega > 0
    d = r - ric
    v = np.stack([-d[:, 1], d[:, 0]], axis=1)
    u = v / np.linalg.norm(v, axis=1, keepdims=True)
    f = -0.5 * (u.sum(0) * da)  # eq. 6.24: friction on the slider
    n = -0.5 * float(np.sum(r[:, 0] * u[:, 1] - r[:, 1] * u[:, 0]) * da)
    q = np.array([ric[1], -ric[0], 1.0])
    got = friction_on_slider(s, q)
    assert np.allclose(got, [f[0], f[1], n], atol=5e-4)


def test_center_of_friction_theorem_6_1() -> None:
    poly = [[0, 0], [4, 0], [4, 1], [1, 1], [1, 3], [0, 3]]  # an L shape (non-convex)
    s = polygon_support(poly, 2.0, 0.3, subdivisions=3)
    x, y = np.array(poly, float).T
    cr = x * np.roll(y, -1) - np.roll(x, -1) * y
    area = cr.sum() / 2
    centroid = np.array([((x + np.roll(x, -1)) * cr).sum(), ((y + np.roll(y, -1)) * cr).sum()]) / (
        6 * area
    )
    r0 = center_of_friction(s)
    assert np.allclose(r0, centroid, atol=1e-12)
    # pure translation: a force mu f0 along the velocity, through the centre of friction
    v = np.array([0.6, -0.8])
    p = frictional_load(s, [v[0], v[1], 0.0]).load
    assert np.allclose(p[:2], 0.3 * 2.0 * v, atol=1e-12)
    assert p[2] == pytest.approx(r0[0] * p[1] - r0[1] * p[0], abs=1e-12)


def test_ellipsoid_exercise_6_6() -> None:
    rng = np.random.default_rng(RNG_SEED + 2)
    e = EllipsoidLimitSurface(1.5, 0.7, [0.3, -0.2])
    for _ in range(20):
        q = rng.normal(size=3)
        p = e.load(q)
        assert e.level(p) == pytest.approx(1.0, rel=1e-12)
        assert np.allclose(e.twist(p), q / np.linalg.norm(q), atol=1e-12)  # (b) inverts (c)
        # (c) maximises power over sampled points of the ellipsoid
        others = [e.load(rng.normal(size=3)) for _ in range(50)]
        assert all(float((p - o) @ q) >= -1e-12 for o in others)


def test_fit_ellipsoid_matches_the_axes_and_approximates() -> None:
    s = polygon_support([[-1, -1], [1, -1], [1, 1], [-1, 1]], 1.0, 0.5, subdivisions=6)
    e = fit_ellipsoid(s)
    assert e.a == pytest.approx(0.5)
    assert e.level(frictional_load(s, [0, 0, 1]).load) == pytest.approx(1.0, rel=1e-12)
    levels = [e.level(p) for p in sample_limit_surface(s, 50, seed=3)]
    assert min(levels) > 0.8 and max(levels) < 1.2  # within ~10% radially (Howe, Cutkosky)
    ls = fit_ellipsoid(s, method="least_squares")
    assert abs(ls.a - e.a) / e.a < 0.1


# --- edge cases ----------------------------------------------------------------


def test_bad_inputs() -> None:
    with pytest.raises(ShapeError):
        point_supports([[0, 0, 0]], [1.0], 0.5)
    with pytest.raises(ShapeError):
        point_supports([[0, 0], [1, 1]], [1.0], 0.5)
    with pytest.raises(ValidationError):
        point_supports([[0, 0]], [-1.0], 0.5)
    with pytest.raises(ValidationError):
        point_supports([[0, 0]], [0.0], 0.5)
    with pytest.raises(ValidationError):
        point_supports([[0, 0]], [1.0], -0.1)
    with pytest.raises(ValidationError):
        frictional_load(barbell(), [0, 0, 0])
    with pytest.raises(ValidationError):
        twist_from_load(barbell(), [0, 0, 0])
    with pytest.raises(ValidationError):
        polygon_support([[0, 0], [1, 1], [2, 2]], 1.0, 0.5)
    with pytest.raises(ValidationError):
        barbell(axis="z")
    with pytest.raises(ValidationError):
        limit_surface_section(barbell(), (0, 0))


def test_zero_friction_and_single_support() -> None:
    s = point_supports([[0, 0], [1, 0]], [1, 1], 0.0)
    assert np.allclose(frictional_load(s, [1, 2, 3]).load, 0.0)
    with pytest.raises(ValidationError):
        twist_from_load(s, [1, 0, 0])
    one = point_supports([[1.0, 2.0]], [1.0], 0.5)
    assert limit_surface_vertices(one) == []
    p = frictional_load(one, [1, 0, 0]).load  # moment of the single force about the origin
    assert np.allclose(p, [0.5, 0, -1.0])
    assert frictional_load(one, [2, -1, 1]).stationary == (0,)  # rotation about the support


def test_normal_cone_records_the_solver_and_the_old_tol_keyword_warns() -> None:
    from mechmanip.convex.limit_surface import barbell, twist_from_load

    cone = twist_from_load(barbell(), [1.0, 0.0, 1.0])
    assert cone.stats.solver == "clarabel" and cone.stats.status in ("Solved", "AlmostSolved")
    assert cone.stats.iterations > 0 and cone.stats.seconds > 0.0
    with pytest.warns(DeprecationWarning, match="solver_rtol"):
        old = twist_from_load(barbell(), [1.0, 0.0, 1.0], tol=1e-9)
    assert np.allclose(
        old.twist, twist_from_load(barbell(), [1.0, 0.0, 1.0], solver_rtol=1e-9).twist
    )
