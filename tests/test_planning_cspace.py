"""C-space obstacles (eq. 4.4), decomposition and union (exercise 4.3), slices, torus grids."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import polygon_area
from mechmanip.planning.cspace import (
    OccupancyGrid,
    convex_hull,
    cspace_obstacle,
    cspace_obstacle_disk,
    cspace_obstacle_union,
    cspace_slices,
    ear_clipping,
    free_components,
    occupancy_grid,
    place_polygon,
    polygon_grid,
    rotate_polygon,
    two_link_cspace,
    two_link_points,
)

BOUNDARY_GAP = (
    1e-7  # samples this close to a C-obstacle boundary are skipped (touching is ambiguous)
)


def random_convex(rng: np.random.Generator, n: int = 7, scale: float = 1.0) -> np.ndarray:
    pts = rng.normal(size=(n, 2)) * scale
    return convex_hull(pts)


def minkowski_edges(b: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Independent construction of B (+) (-A): merge the edge vectors sorted by angle."""
    neg = -a
    polys = []
    for p in (b, neg):
        p = convex_hull(p)
        start = np.lexsort((p[:, 0], p[:, 1]))[0]  # lowest, then leftmost
        polys.append(np.roll(p, -start, axis=0))
    pb, pa = polys
    edges = []
    for p in (pb, pa):
        e = np.roll(p, -1, axis=0) - p
        edges.append(e)
    all_edges = np.vstack(edges)
    ang = np.mod(np.arctan2(all_edges[:, 1], all_edges[:, 0]), 2 * np.pi)
    order = np.argsort(ang, kind="stable")
    start = pb[0] + pa[0]
    pts = [start]
    for e in all_edges[order][:-1]:
        pts.append(pts[-1] + e)
    return np.array(pts)


def test_exercise_4_1_square_and_triangle() -> None:
    square = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) / 2
    tri = np.array([[0, 0], [1, 0], [0.5, math.sqrt(3) / 2]])
    co = cspace_obstacle(square, tri)
    # eq. 4.4 by hand: the triangle grown by the reflected square; area = |B| + |A| + mixed
    assert polygon_area(co) == pytest.approx(1 + math.sqrt(3) / 4 + 1 + math.sqrt(3) / 2)
    assert co.shape == (6, 2)
    # the reflected robot is the same square, so the hull of vertices-of-B-plus-(-A) matches
    assert np.allclose(
        np.sort(co, axis=0), np.sort(convex_hull((tri[:, None] + square).reshape(-1, 2)), axis=0)
    )


def test_sign_convention_is_b_minus_a() -> None:
    # robot: one point at +1 in x from its reference point; obstacle: the origin
    co = cspace_obstacle([[1.0, 0.0]], [[0.0, 0.0]])
    assert np.allclose(
        co, [[-1.0, 0.0]]
    )  # q = b - a: reference point one unit left of the obstacle
    placed = place_polygon([[1.0, 0.0]], co[0])
    assert np.allclose(placed, [[0.0, 0.0]])


@pytest.mark.parametrize("seed", range(6))
def test_random_pairs_equal_independent_minkowski(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(25):
        a = random_convex(rng, int(rng.integers(3, 9)), 0.7) + rng.normal(0, 0.3, 2)
        b = random_convex(rng, int(rng.integers(3, 9)), 1.0) + rng.normal(0, 1.0, 2)
        co = shapely.Polygon(cspace_obstacle(a, b))
        ref = shapely.Polygon(minkowski_edges(b, a))
        assert ref.is_valid
        assert co.symmetric_difference(ref).area < 1e-9 * max(1.0, ref.area)
        assert co.area == pytest.approx(ref.area, rel=1e-10)


@pytest.mark.parametrize("seed", range(4))
def test_reference_point_in_obstacle_exactly_when_bodies_overlap(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    checked = 0
    for _ in range(10):
        a = random_convex(rng, 6, 0.6)
        b = random_convex(rng, 6, 1.0)
        co = shapely.Polygon(cspace_obstacle(a, b))
        body_b = shapely.Polygon(b)
        for q in rng.uniform(-3, 3, size=(100, 2)):
            if co.exterior.distance(shapely.Point(q)) < BOUNDARY_GAP:
                continue
            overlap = shapely.Polygon(place_polygon(a, q)).intersects(body_b)
            assert overlap == co.covers(shapely.Point(q))
            checked += 1
    assert checked > 900


def test_degenerate_inputs() -> None:
    # a point robot: the C-obstacle is the obstacle itself, shifted by minus the point
    b = np.array([[0, 0], [1, 0], [0, 1]], float)
    co = cspace_obstacle([[0.5, 0.5]], b)
    assert polygon_area(co) == pytest.approx(0.5)
    # two parallel segments give a segment; two points a point
    assert cspace_obstacle([[0, 0], [1, 0]], [[0, 0], [2, 0]]).shape == (2, 2)
    assert np.allclose(cspace_obstacle([[1, 1]], [[3, 4]]), [[2, 3]])
    # perpendicular segments give a parallelogram
    assert polygon_area(cspace_obstacle([[0, 0], [1, 0]], [[0, 0], [0, 2]])) == pytest.approx(2.0)


def test_bad_input() -> None:
    with pytest.raises(ShapeError):
        cspace_obstacle([[0, 0, 0]], [[0, 0]])
    with pytest.raises(ShapeError):
        cspace_obstacle(np.zeros((0, 2)), [[0, 0]])
    with pytest.raises(ValidationError, match="finite"):
        cspace_obstacle([[0, np.nan]], [[0, 0]])
    with pytest.raises(ValidationError, match="non-zero area"):
        ear_clipping([[0, 0], [1, 1], [2, 2]])
    with pytest.raises(ValidationError, match="at least 3"):
        ear_clipping([[0, 0], [1, 1]])
    with pytest.raises(ValidationError, match="simple"):
        ear_clipping([[0, 0], [3, 0], [3, 3], [1, -1]])  # crosses itself
    with pytest.raises(ValidationError):
        cspace_obstacle_union([[0, 0], [1, 0], [2, 0]], [[0, 0], [1, 0], [0, 1]])


def random_star(rng: np.random.Generator, n: int = 9) -> np.ndarray:
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.3, 1.0, n)
    return np.stack([r * np.cos(ang), r * np.sin(ang)], axis=1)


@pytest.mark.parametrize("seed", range(4))
def test_ear_clipping_tiles_the_polygon(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(10):
        p = random_star(rng, int(rng.integers(4, 14)))
        if not shapely.Polygon(p).is_valid:
            continue
        tris = ear_clipping(p)
        assert len(tris) <= len(p) - 2
        assert all(polygon_area(t) > 0 for t in tris)
        assert sum(polygon_area(t) for t in tris) == pytest.approx(abs(polygon_area(p)))
        union = shapely.unary_union([shapely.Polygon(t) for t in tris])
        assert union.symmetric_difference(shapely.Polygon(p)).area < 1e-9


def test_ear_clipping_collinear_vertices_and_orientation() -> None:
    square = [[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]  # a collinear vertex on the bottom edge
    tris = ear_clipping(square[::-1])
    assert sum(polygon_area(t) for t in tris) == pytest.approx(4.0)


@pytest.mark.parametrize("seed", range(3))
def test_nonconvex_union_matches_overlap_predicate(seed: int) -> None:
    rng = np.random.default_rng(200 + seed)
    robot = random_star(rng, 7) * 0.6
    obstacle = random_star(rng, 10) * 1.5
    if not (shapely.Polygon(robot).is_valid and shapely.Polygon(obstacle).is_valid):
        pytest.skip("random star not simple")
    co = cspace_obstacle_union(robot, obstacle)
    body_b = shapely.Polygon(obstacle)
    for q in rng.uniform(-2.5, 2.5, size=(300, 2)):
        if co.boundary.distance(shapely.Point(q)) < BOUNDARY_GAP:
            continue
        overlap = shapely.Polygon(place_polygon(robot, q)).intersects(body_b)
        assert overlap == co.covers(shapely.Point(q))


def test_exercise_4_3_notch() -> None:
    # A U-shaped obstacle whose slot is narrower than the triangle: the C-obstacle closes it
    tri = np.array([[0, 0], [1, 0], [0.5, math.sqrt(3) / 2]])
    tri = tri - tri.mean(axis=0)
    u = [[0, 0], [3, 0], [3, 2], [2, 2], [2, 1], [1, 1], [1, 2], [0, 2]]
    co = cspace_obstacle_union(tri, u)
    assert co.covers(shapely.Point(1.5, 1.5))  # the slot is 1 wide, the triangle 1 wide: blocked
    wide = [[0, 0], [4, 0], [4, 2], [3, 2], [3, 1], [1, 1], [1, 2], [0, 2]]
    co_wide = cspace_obstacle_union(tri, wide)
    assert not co_wide.covers(shapely.Point(2.0, 1.8))  # a 2-wide slot admits the triangle
    # several obstacles at once
    both = cspace_obstacle_union(tri, [u, np.add(wide, [10, 0])])
    assert both.geom_type == "MultiPolygon"


def test_rotating_slices_figure_4_4() -> None:
    tri = np.array([[0, 0], [1, 0], [0, 0.5]])
    box = np.array([[2, 0], [3, 0], [3, 1], [2, 1]])
    thetas = np.deg2rad(np.arange(0, 360, 5))
    s = cspace_slices(tri, box, thetas)
    assert len(s.polygons) == 72
    rng = np.random.default_rng(7)
    body = shapely.Polygon(box)
    for k in range(0, 72, 9):
        co = shapely.Polygon(s.polygons[k])
        for q in rng.uniform(0, 4, size=(40, 2)):
            if co.exterior.distance(shapely.Point(q)) < BOUNDARY_GAP:
                continue
            placed = place_polygon(tri, [q[0], q[1], thetas[k]])
            assert body.intersects(shapely.Polygon(placed)) == s.contains([q[0], q[1], thetas[k]])
    assert not s.polygons[0].flags.writeable
    again = cspace_slices(tri, box, thetas)
    assert again == s and hash(again) == hash(s)
    assert cspace_slices(tri, box + 1.0, thetas) != s
    assert np.allclose(rotate_polygon(tri, 2 * np.pi), tri)


def test_occupancy_grid_indexing_and_wrap() -> None:
    g = OccupancyGrid(np.zeros(2), np.array([4.0, 2.0]), np.zeros((4, 2), bool), (True, False))
    assert g.index([-0.5, 0.5]) == (3, 0)
    assert g.index([2.0, 2.0]) == (2, 1)  # the closed upper face of a non-periodic axis
    assert g.index([2.0, -0.1]) is None
    assert sorted(g.neighbors((0, 1))) == [(0, 0), (1, 1), (3, 1)]
    with pytest.raises(ValidationError):
        OccupancyGrid(np.zeros(2), np.zeros(2), np.zeros((2, 2), bool), (False, False))
    with pytest.raises(ShapeError):
        OccupancyGrid(np.zeros(2), np.ones(2), np.zeros((2, 2), bool), (False,))
    with pytest.raises(ValidationError):
        occupancy_grid(lambda q: False, [0], [1], [0])
    assert not g.occupied.flags.writeable


def test_conservative_polygon_grid_contains_centre_grid() -> None:
    obs = [[[1.1, 1.1], [2.3, 1.4], [1.6, 2.9]], [[3, 3], [4, 3], [4, 4]]]
    strict = polygon_grid(obs, [0, 0], [5, 5], (25, 25))
    loose = polygon_grid(obs, [0, 0], [5, 5], (25, 25), conservative=False)
    assert np.all(strict.occupied >= loose.occupied)
    assert strict.occupied.sum() > loose.occupied.sum()


def test_two_link_arm_grid_and_torus() -> None:
    obstacle = [[1.2, -0.2], [1.6, -0.2], [1.6, 0.2], [1.2, 0.2]]
    g = two_link_cspace([1.0, 1.0], obstacle, (72, 72))
    assert g.periodic == (True, True)
    assert g.shape == (72, 72)
    # independent check of each sampled cell against shapely on the arm's segments
    rng = np.random.default_rng(3)
    body = shapely.Polygon(obstacle)
    for _ in range(200):
        i, j = (int(x) for x in rng.integers(0, 72, 2))
        pts = two_link_points([1, 1], g.center((i, j)))
        assert g.occupied[i, j] == shapely.LineString(pts).intersects(body)
    # the obstacle is reached only with theta1 near 0; fully stretched arm hits it
    assert not g.is_free(g.index([0.0, 0.0]))
    assert g.is_free(g.index([math.pi, 0.0]))
    count, labels = free_components(g)
    assert count == 1  # one obstacle on the torus does not disconnect the free space
    assert labels[g.index([0.0, 0.0])] == -1


def test_two_link_free_components_count_walls() -> None:
    # two obstacles that every arm pose with theta1 in two bands hits: the torus splits in two
    far = 5.0
    walls = [
        [[-0.05, 0.2], [0.05, 0.2], [0.05, far], [-0.05, far]],  # along +y: theta1 ~ pi/2
        [[-0.05, -far], [0.05, -far], [0.05, -0.2], [-0.05, -0.2]],  # along -y: theta1 ~ -pi/2
    ]
    g = two_link_cspace([1.0, 0.5], walls, (90, 30))
    count, _ = free_components(g)
    assert count == 2
    # with periodicity off in theta1 the seam would add a third piece
    flat = OccupancyGrid(g.lower, g.upper, g.occupied, (False, True))
    assert free_components(flat)[0] == 3


def test_two_link_bad_input() -> None:
    with pytest.raises(ValidationError):
        two_link_cspace([1.0, -1.0], [[0, 0], [1, 0], [0, 1]])
    with pytest.raises(ShapeError):
        two_link_points([1, 1], [[0, 0, 0]])


coords = st.floats(-5, 5, allow_nan=False, allow_infinity=False)
point_sets = st.lists(st.tuples(coords, coords), min_size=3, max_size=8)


@settings(max_examples=150, deadline=None)
@given(point_sets, point_sets, st.tuples(coords, coords))
def test_cobstacle_is_the_minkowski_difference(a_pts, b_pts, shift) -> None:
    a, b = convex_hull(a_pts), convex_hull(b_pts)
    assume(len(a) >= 3 and len(b) >= 3 and polygon_area(a) > 1e-3 and polygon_area(b) > 1e-3)
    co = cspace_obstacle(a, b)
    ref = shapely.Polygon(minkowski_edges(b, a))
    assert shapely.Polygon(co).symmetric_difference(ref).area < 1e-8 * max(1.0, ref.area)
    # translating the obstacle translates the C-obstacle; translating the robot's points
    # (moving its reference point by -shift) translates it the other way
    s = np.asarray(shift)
    for moved, expected in (
        (cspace_obstacle(a, b + s), co + s),
        (cspace_obstacle(a + s, b), co - s),
    ):
        gap = shapely.Polygon(moved).symmetric_difference(shapely.Polygon(expected)).area
        assert gap < 1e-8 * max(1.0, ref.area)


def test_round_robot_figure_4_2() -> None:
    polys = [[[0, 0], [2, 0], [1, 1.5]], [[3, 0], [4, 0], [4, 3], [3, 3]]]
    r = 0.4
    co = cspace_obstacle_disk(r, polys)
    exact = shapely.unary_union([shapely.Polygon(p) for p in polys])
    rng = np.random.default_rng(11)
    for q in rng.uniform(-1, 5, size=(2000, 2)):
        d = exact.distance(shapely.Point(q))
        if d <= r:
            assert co.covers(shapely.Point(q))  # contains the exact C-obstacle
        elif d > r * 1.0013:
            assert not co.covers(shapely.Point(q))  # and is only slightly larger
    assert cspace_obstacle_disk(0.0, polys).area == pytest.approx(exact.area)
    with pytest.raises(ValidationError):
        cspace_obstacle_disk(-1.0, polys)


def test_hull_keeps_extreme_points_of_nearly_vertical_sets() -> None:
    # found by hypothesis: a tolerance in the orientation test dropped the vertex (0, 0)
    a = [(0.0, 0.0), (0.0, 1.0), (1.0, 0.0)]
    b = [(0.0, 0.0), (3.1704741052234806e-37, -1.0), (-1.0, 0.0)]
    co = cspace_obstacle(a, b)
    assert polygon_area(co) == pytest.approx(2.0)
    assert len(co) == 3
    assert convex_hull([[0, 0], [1e-30, 1], [0, 2]]).shape == (2, 2)
    assert np.allclose(convex_hull([[0, 0], [1e-30, 1], [0, 2]]), [[0, 0], [0, 2]])


def test_deprecated_polygon_area_is_the_geometry_one() -> None:
    import mechmanip.geometry
    import mechmanip.planning.cspace as cspace

    with pytest.warns(DeprecationWarning, match="polygon_area"):
        old = cspace.polygon_area
    assert old is mechmanip.geometry.polygon_area
    assert old([[0, 0], [0, 1], [2, 1], [2, 0]]) == -2.0  # signed: clockwise is negative
