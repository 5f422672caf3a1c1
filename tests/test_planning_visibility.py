"""Visibility-graph shortest paths (figure 4.1) checked against independent references."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from mechmanip.errors import ShapeError
from mechmanip.planning.cspace import convex_hull, place_polygon, polygon_grid
from mechmanip.planning.visibility import (
    translating_polygon_path,
    visibility_graph,
    visibility_shortest_path,
)
from mechmanip.results import Status

SHRINK = 1e-7  # independent collision test: a segment collides if it meets the eroded obstacles


def random_scene(rng: np.random.Generator, k: int, size: float = 10.0) -> list[np.ndarray]:
    polys = []
    for _ in range(k):
        centre = rng.uniform(2, size - 2, 2)
        polys.append(convex_hull(centre + rng.normal(0, 0.9, size=(int(rng.integers(3, 6)), 2))))
    return polys


def free_point(rng: np.random.Generator, region, margin: float, size: float = 10.0) -> np.ndarray:
    while True:
        q = rng.uniform(0.3, size - 0.3, 2)
        if region.distance(shapely.Point(q)) > margin:
            return q


def eroded(polys):
    return shapely.unary_union([shapely.Polygon(p) for p in polys]).buffer(-SHRINK)


def floyd_reference(polys, start, goal) -> float:
    """Independent shortest path: eroded-obstacle segment test and Floyd-Warshall."""
    region = shapely.unary_union([shapely.Polygon(p) for p in polys])
    verts = [np.asarray(g.exterior.coords)[:-1] for g in getattr(region, "geoms", [region])]
    nodes = np.vstack([start, goal, *verts])
    n = len(nodes)
    ero = region.buffer(-SHRINK)
    d = np.full((n, n), np.inf)
    np.fill_diagonal(d, 0.0)
    for i in range(n):
        for j in range(i + 1, n):
            if not shapely.LineString([nodes[i], nodes[j]]).intersects(ero):
                d[i, j] = d[j, i] = float(np.linalg.norm(nodes[i] - nodes[j]))
    for k in range(n):
        d = np.minimum(d, d[:, k : k + 1] + d[k : k + 1, :])
    return float(d[0, 1])


def grid_upper_bound(polys, start, goal, cells: int = 120, size: float = 10.0) -> float:
    """Length of a collision-free 8-connected path on a conservative grid (>= the optimum)."""
    g = polygon_grid(polys, [0, 0], [size, size], (cells, cells))
    free = ~g.occupied
    idx = np.arange(cells * cells).reshape(cells, cells)
    rows, cols, w = [], [], []
    h = float(g.step[0])
    for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
        a = free[max(0, -di) : cells - max(0, di), max(0, -dj) : cells - max(0, dj)]
        shifted = free[
            max(0, di) : cells + min(0, di) or None, max(0, dj) : cells + min(0, dj) or None
        ]
        ok = a & shifted
        if di and dj:  # a diagonal move needs both cells it cuts the corner of
            side1 = free[max(0, di) : cells + min(0, di) or None, max(0, -dj) : cells - max(0, dj)]
            side2 = free[max(0, -di) : cells - max(0, di), max(0, dj) : cells + min(0, dj) or None]
            ok = ok & side1 & side2
        src = idx[max(0, -di) : cells - max(0, di), max(0, -dj) : cells - max(0, dj)][ok]
        dst = idx[max(0, di) : cells + min(0, di) or None, max(0, dj) : cells + min(0, dj) or None][
            ok
        ]
        rows += [src, dst]
        cols += [dst, src]
        w += [np.full(src.size, h * math.hypot(di, dj))] * 2
    graph = csr_matrix(
        (np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))), shape=(cells**2,) * 2
    )
    s, t = g.index(start), g.index(goal)
    assert g.is_free(s) and g.is_free(t)
    dist = dijkstra(graph, indices=idx[s])[idx[t]]
    return float(dist + np.linalg.norm(start - g.center(s)) + np.linalg.norm(goal - g.center(t)))


def assert_collision_free(path: np.ndarray, polys) -> None:
    line = shapely.LineString(path) if len(path) > 1 else shapely.Point(path[0])
    assert not line.intersects(eroded(polys))


@pytest.mark.parametrize("seed", range(8))
def test_shortest_path_equals_independent_reference(seed: int) -> None:
    rng = np.random.default_rng(seed)
    polys = random_scene(rng, int(rng.integers(2, 5)))
    region = shapely.unary_union([shapely.Polygon(p) for p in polys])
    start, goal = free_point(rng, region, 0.1), free_point(rng, region, 0.1)
    r = visibility_shortest_path(polys, start, goal)
    assert r.status is Status.FOUND
    assert np.allclose(r.path[0], start) and np.allclose(r.path[-1], goal)
    assert_collision_free(r.path, polys)
    assert r.length == pytest.approx(np.linalg.norm(np.diff(r.path, axis=0), axis=1).sum())
    assert r.length == pytest.approx(floyd_reference(polys, start, goal), rel=1e-9)


@pytest.mark.parametrize("seed", range(3))
def test_shorter_than_a_collision_free_grid_path(seed: int) -> None:
    rng = np.random.default_rng(50 + seed)
    polys = random_scene(rng, 4)
    region = shapely.unary_union([shapely.Polygon(p) for p in polys])
    start, goal = free_point(rng, region, 0.3), free_point(rng, region, 0.3)
    r = visibility_shortest_path(polys, start, goal)
    upper = grid_upper_bound(polys, start, goal)
    assert r.length <= upper + 1e-9
    # an 8-connected grid path is within the octile factor (1.0824) plus a few cells of optimal
    assert upper <= 1.0824 * r.length + 6 * 10 / 120


def test_book_figure_4_1_like_scene() -> None:
    polys = [
        [[2, 1], [4, 1], [3, 3]],
        [[5, 3], [7, 2], [8, 4], [6, 5]],
        [[3, 5], [5, 6], [4, 8], [2, 7]],
    ]
    r = visibility_shortest_path(polys, [0.5, 0.5], [9, 8])
    assert r.holds
    assert_collision_free(r.path, polys)
    # every interior path vertex is an obstacle vertex (the path bends only at corners)
    verts = np.vstack([np.array(p, float) for p in polys])
    for p in r.path[1:-1]:
        assert np.min(np.linalg.norm(verts - p, axis=1)) < 1e-12


def test_edge_cases() -> None:
    box = [[1, 1], [2, 1], [2, 2], [1, 2]]
    free = visibility_shortest_path([], [0, 0], [3, 4])
    assert free.holds and free.length == pytest.approx(5.0) and len(free.path) == 2
    same = visibility_shortest_path([box], [0, 0], [0, 0])
    assert same.holds and same.length == 0.0 and same.path.shape == (1, 2)
    inside = visibility_shortest_path([box], [1.5, 1.5], [0, 0])
    assert inside.status is Status.START_IN_COLLISION and not inside.holds
    assert visibility_shortest_path([box], [0, 0], [1.5, 1.5]).status is Status.GOAL_IN_COLLISION
    # a start on an obstacle's boundary is allowed (paths touch obstacles)
    assert visibility_shortest_path([box], [1, 1.5], [0, 0]).holds
    # enclosed goal: a ring of four overlapping bars
    bars = [
        [[0, 0], [5, 0], [5, 1], [0, 1]],
        [[4, 0], [5, 0], [5, 5], [4, 5]],
        [[0, 4], [5, 4], [5, 5], [0, 5]],
        [[0, 0], [1, 0], [1, 5], [0, 5]],
    ]
    boxed = visibility_shortest_path(bars, [2.5, 2.5], [7, 7])
    assert boxed.status is Status.NO_PATH and boxed.length == math.inf
    # overlapping obstacles are united: no node buried inside another obstacle
    g = visibility_graph([box, [[1.5, 1.5], [3, 1.5], [3, 3], [1.5, 3]]], [0, 0], [4, 4])
    assert not any(np.allclose(n, [2, 2]) for n in g.nodes)
    with pytest.raises(ShapeError):
        visibility_shortest_path([box], [0, 0, 0], [1, 1])
    assert not g.nodes.flags.writeable


def test_translating_polygon_is_collision_free_and_shortest() -> None:
    square = np.array([[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]])
    walls = [
        [[2, 0], [3, 0], [3, 6], [2, 6]],
        [[5, 4], [6, 4], [6, 10], [5, 10]],
        [[7, 1], [9, 3], [8, 4]],
    ]
    r = translating_polygon_path(square, walls, [1, 1], [9, 9])
    assert r.holds
    bodies = shapely.unary_union([shapely.Polygon(w) for w in walls])
    for a, b in zip(r.path[:-1], r.path[1:], strict=True):
        for t in np.linspace(0, 1, 40):
            placed = shapely.Polygon(place_polygon(square, (1 - t) * a + t * b))
            assert placed.intersection(bodies).area < 1e-9
    # the point problem on the explicit grown obstacles gives the same length
    grown = [shapely.Polygon(w).buffer(0.4, join_style="mitre") for w in walls]
    point = visibility_shortest_path(shapely.unary_union(grown), [1, 1], [9, 9])
    assert r.length == pytest.approx(point.length, rel=1e-9)


def test_visibility_path_is_a_decision_and_found_is_deprecated() -> None:
    r = visibility_shortest_path([[[1, -1], [2, -1], [2, 1], [1, 1]]], [0, 0], [3, 0.5])
    assert r.holds and r.decided and r.stats.solver == "dijkstra" and r.stats.iterations > 0
    with pytest.warns(DeprecationWarning, match="found"):
        assert r.found
    inside = visibility_shortest_path([[[1, -1], [2, -1], [2, 1], [1, 1]]], [1.5, 0], [3, 0])
    assert not inside.holds and inside.decided and inside.stats.iterations == 0
