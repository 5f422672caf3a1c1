"""BFP (section 4.1) and NHP (section 4.2): paths, action sets, infeasible queries, bounds."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest
import shapely

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.planning.cspace import OccupancyGrid, place_polygon, polygon_grid, two_link_cspace
from mechmanip.planning.search import (
    Action,
    best_first_planner,
    collision_checker,
    nonholonomic_planner,
    potential_field,
    refrigerator_actions,
    refrigerator_feet,
    unicycle_actions,
    unicycle_constraint,
)
from mechmanip.results import Status

TWO_PI = 2 * math.pi
TRAP = [[3, 3], [7, 3], [7, 7], [6, 7], [6, 4], [4, 4], [4, 7], [3, 7]]  # a cup opening upward


def bfs_length(grid: OccupancyGrid, start, goal) -> int:
    s, t = grid.index(start), grid.index(goal)
    seen = {s: 0}
    queue = deque([s])
    while queue:
        c = queue.popleft()
        if c == t:
            return seen[c]
        for n in grid.neighbors(c):
            if n not in seen and grid.is_free(n):
                seen[n] = seen[c] + 1
                queue.append(n)
    return -1


def test_bfp_escapes_a_potential_well_collision_free() -> None:
    # figure 4.6: the goal lies below a cup; the straight descent gets trapped inside it
    grid = polygon_grid([TRAP], [0, 0], [10, 10], (50, 50))
    r = best_first_planner(grid, [5, 5], [5, 1])
    assert r.status is Status.FOUND
    for a, b in zip(r.cells[:-1], r.cells[1:], strict=True):
        assert tuple(b) in set(grid.neighbors(tuple(a)))
        assert grid.is_free(tuple(b))
    # conservative cells: the polyline between face-adjacent free centres misses the obstacle
    assert not shapely.LineString(r.path).intersects(shapely.Polygon(TRAP))
    # the search filled the well before leaving it, and is no shorter than the grid optimum
    assert r.visited.sum() > 100 and r.expanded <= r.visited.sum()
    assert len(r.path) - 1 >= bfs_length(grid, [5, 5], [5, 1])
    assert r.length == pytest.approx((len(r.path) - 1) * grid.step[0])


def test_bfp_infeasible_queries_are_results() -> None:
    occ = np.zeros((10, 10), bool)
    occ[5, :] = True
    grid = OccupancyGrid(np.zeros(2), np.full(2, 10.0), occ, (False, False))
    assert best_first_planner(grid, [1, 1], [9, 9]).status is Status.NO_PATH
    assert best_first_planner(grid, [5.5, 1], [9, 9]).status is Status.START_IN_COLLISION
    assert best_first_planner(grid, [1, 1], [5.5, 9]).status is Status.GOAL_IN_COLLISION
    limited = best_first_planner(grid, [1, 1], [1, 9], max_iterations=3)
    assert limited.status is Status.LIMIT and limited.expanded == 3 and limited.path.size == 0
    zero = best_first_planner(grid, [1.2, 1.2], [1.8, 1.7])
    assert zero.holds and zero.path.shape == (1, 2) and zero.length == 0.0
    with pytest.raises(ValidationError, match="inside the grid"):
        best_first_planner(grid, [-1, 1], [1, 1])
    with pytest.raises(ValidationError):
        best_first_planner(grid, [1, 1], [2, 2], max_iterations=0)
    with pytest.raises(ShapeError):
        best_first_planner(grid, [1, 1, 1], [2, 2])


def test_bfp_on_the_two_link_torus() -> None:
    box = [[1.0, 1.0], [1.6, 1.0], [1.6, 1.6], [1.0, 1.6]]
    grid = two_link_cspace([1.0, 1.0], [box], (60, 60))
    r = best_first_planner(grid, [0.0, 0.3], [math.pi - 0.1, -0.3])
    assert r.holds
    for a, b in zip(r.cells[:-1], r.cells[1:], strict=True):
        assert tuple(b) in set(grid.neighbors(tuple(a)))
        assert grid.is_free(tuple(b))
    # wrap-around: the torus path is never longer than the same grid cut open
    flat = OccupancyGrid(grid.lower, grid.upper, grid.occupied, (False, False))
    rf = best_first_planner(flat, [0.0, 0.3], [math.pi - 0.1, -0.3])
    assert rf.holds
    assert bfs_length(grid, [0.0, 0.3], [math.pi - 0.1, -0.3]) <= bfs_length(
        flat, [0.0, 0.3], [math.pi - 0.1, -0.3]
    )


def test_potential_field() -> None:
    grid = polygon_grid([TRAP], [0, 0], [10, 10], (20, 20))
    u0 = potential_field(grid, [5, 1], proximity_weight=0.0)
    c = grid.centers()
    free = ~grid.occupied
    assert np.allclose(u0[free], np.linalg.norm(c - [5, 1], axis=-1)[free])
    assert np.all(np.isinf(u0[grid.occupied]))
    u1 = potential_field(grid, [5, 1], proximity_weight=2.0, proximity_range=1.5)
    assert np.all(u1[free] >= u0[free])
    with pytest.raises(ValidationError):
        potential_field(grid, [5, 1], proximity_range=0.0)


UNICYCLE_OBSTACLES = [
    [[2, -1], [3, -1], [3, 2.2], [2, 2.2]],
    [[4.5, 0.8], [5.5, 0.8], [5.5, 4], [4.5, 4]],
]


def plan_unicycle(**kw):
    collides = collision_checker(
        [[0, 0]],
        UNICYCLE_OBSTACLES,
        workspace=[[-1, -2], [8, -2], [8, 5], [-1, 5]],
        clearance=0.15,
    )
    opts = {
        "dt": 0.5,
        "resolution": [0.25, 0.25, math.pi / 8],
        "periods": [None, None, TWO_PI],
        "weights": [1, 1, 0.3],
        "goal_atol": 0.3,
        "max_iterations": 20_000,
    }
    opts.update(kw)
    return nonholonomic_planner([0, 0, 0], [7, 0, 0], unicycle_actions(), collides, **opts)


def test_nhp_unicycle_never_moves_sideways() -> None:
    r = plan_unicycle()
    assert r.status is Status.FOUND
    actions = {a.name: a for a in unicycle_actions()}
    assert set(r.actions) <= set(actions)
    for q0, q1, name in zip(r.path[:-1], r.path[1:], r.actions, strict=True):
        # each step is exactly the named action applied for dt (the action set is respected)
        assert np.allclose(actions[name].step(q0, 0.5), q1, atol=1e-12)
        d = q1 - q0
        # the rolling constraint (eq. 2.9) holds along the step, at the heading it is taken with
        assert abs(unicycle_constraint(q0, d)) < 1e-12
        assert abs(unicycle_constraint(q1, d)) < 1e-12
        if name in ("left", "right"):
            assert np.allclose(d[:2], 0.0)
        else:
            assert d[2] == 0.0
    # the path of the wheel centre never touches an obstacle (clearance 0.15 > dt speed / 2 / 4)
    line = shapely.LineString(r.path[:, :2])
    assert not line.intersects(
        shapely.unary_union([shapely.Polygon(p) for p in UNICYCLE_OBSTACLES])
    )
    assert np.linalg.norm(r.path[-1, :2] - [7, 0]) <= 0.3
    assert r.switches == sum(a != b for a, b in zip(r.actions[:-1], r.actions[1:], strict=True))


def test_nhp_switch_penalty_reduces_switches() -> None:
    cheap = plan_unicycle(switch_penalty=0.0)
    dear = plan_unicycle(switch_penalty=5.0)
    assert cheap.holds and dear.holds
    assert dear.switches <= cheap.switches


def test_nhp_priced_switches() -> None:
    moves = [
        Action("E", lambda q, t: q + t * np.array([1.0, 0.0])),
        Action("N", lambda q, t: q + t * np.array([0.0, 1.0])),
    ]

    def price(prev: Action, nxt: Action) -> float:
        return 10.0 if (prev.name, nxt.name) == ("E", "N") else 0.1

    opts = {"dt": 1.0, "resolution": [1, 1], "goal_atol": 0.0}
    r = nonholonomic_planner([0, 0], [3, 2], moves, lambda q: False, switch_penalty=price, **opts)
    assert r.actions == ("N", "N", "E", "E", "E")  # the cheap switch, once
    assert r.cost == pytest.approx(5.0 + 0.1)
    flipped = nonholonomic_planner(
        [0, 0],
        [3, 2],
        moves,
        lambda q: False,
        switch_penalty=lambda a, b: 10.0 - price(a, b),
        **opts,
    )
    # the book's pruning keeps the first configuration generated in a cell, so NHP need not
    # find the cheapest path; the cost it reports is still the exact price of its path
    paid = sum(
        10.0 - price(Action(a, moves[0].step), Action(b, moves[0].step))
        for a, b in zip(flipped.actions[:-1], flipped.actions[1:], strict=True)
        if a != b
    )
    assert flipped.holds and flipped.cost == pytest.approx(5.0 + paid)
    with pytest.raises(ValidationError, match="switch_penalty"):
        plan_unicycle(switch_penalty=lambda a, b: -1.0)


def test_nhp_infeasible_queries_are_results() -> None:
    collides = collision_checker([[0, 0]], UNICYCLE_OBSTACLES, clearance=0.1)
    opts = {"dt": 0.5, "resolution": [0.25, 0.25, 0.4], "periods": [None, None, TWO_PI]}
    acts = unicycle_actions()
    r = nonholonomic_planner([2.5, 0, 0], [7, 0, 0], acts, collides, **opts)
    assert r.status is Status.START_IN_COLLISION and r.path.size == 0
    r = nonholonomic_planner([0, 0, 0], [2.5, 0, 0], acts, collides, **opts)
    assert r.status is Status.GOAL_IN_COLLISION
    r = nonholonomic_planner([0, 0, 0], [7, 0, 0], acts, collides, max_iterations=10, **opts)
    assert r.status is Status.LIMIT and r.expanded == 10
    # a goal enclosed by walls inside a bounded room: the search exhausts, NO_PATH
    walls = [
        [[5, -1], [5.2, -1], [5.2, 1], [5, 1]],
        [[8.8, -1], [9, -1], [9, 1], [8.8, 1]],
        [[5, 0.8], [9, 0.8], [9, 1], [5, 1]],
        [[5, -1], [9, -1], [9, -0.8], [5, -0.8]],
    ]
    room = [[-1, -2], [10, -2], [10, 2], [-1, 2]]
    boxed = collision_checker([[0, 0]], walls, workspace=room, clearance=0.05)
    r = nonholonomic_planner([0, 0, 0], [7, 0, 0], acts, boxed, **opts)
    assert r.status is Status.NO_PATH and r.generated.shape[1] == 3
    zero = nonholonomic_planner([0, 0, 0], [0, 0, 0], acts, collides, **opts)
    assert zero.holds and zero.path.shape == (1, 3) and zero.cost == 0.0


def test_nhp_bad_input() -> None:
    acts = unicycle_actions()
    never = lambda q: False  # noqa: E731
    opts = {"dt": 0.5, "resolution": [0.25, 0.25, 0.4]}
    with pytest.raises(ValidationError):
        nonholonomic_planner([0, 0, 0], [1, 0, 0], [], never, **opts)
    with pytest.raises(ValidationError):
        nonholonomic_planner([0, 0, 0], [1, 0, 0], [lambda q, t: q], never, **opts)
    with pytest.raises(ValidationError):
        nonholonomic_planner([0, 0, 0], [1, 0, 0], acts, never, dt=0.0, resolution=[1, 1, 1])
    with pytest.raises(ShapeError):
        nonholonomic_planner([0, 0, 0], [1, 0], acts, never, **opts)
    with pytest.raises(ValidationError):
        nonholonomic_planner([0, 0, 0], [1, 0, 0], acts, never, dt=0.5, resolution=[0, 1, 1])
    bad = Action("teleport", lambda q, t: np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(ValidationError, match="teleport"):
        nonholonomic_planner([0, 0, 0], [1, 0, 0], [bad], never, **opts)
    with pytest.raises(ValidationError):
        Action("x", lambda q, t: q, -1.0)


def test_nhp_accepts_any_action_set() -> None:
    # a holonomic point with four unit moves: NHP becomes a grid search
    def shift(d: tuple[int, int]):
        v = np.asarray(d, dtype=float)
        return lambda q, t: q + t * v

    moves = [
        Action(name, shift(d))
        for name, d in (("E", (1, 0)), ("W", (-1, 0)), ("N", (0, 1)), ("S", (0, -1)))
    ]
    r = nonholonomic_planner(
        [0, 0],
        [3, 2],
        moves,
        lambda q: False,
        dt=1.0,
        resolution=[1, 1],
        goal_atol=0.0,
        switch_penalty=0.0,
    )
    assert r.holds and r.cost == pytest.approx(5.0) and len(r.actions) == 5


KITCHEN = [[0, 0], [6, 0], [6, 5], [0, 5]]


def test_refrigerator_actions_pivot_about_a_foot() -> None:
    feet = refrigerator_feet(1.0, 0.8)
    for k, act in enumerate(refrigerator_actions(1.0, 0.8)):
        q0 = np.array([1.0, 2.0, 0.3])
        q1 = act.step(q0, 0.2)
        f = feet[k // 2]
        world = [place_polygon([f], q)[0] for q in (q0, q1)]
        assert np.allclose(world[0], world[1], atol=1e-12)
        assert q1[2] - q0[2] == pytest.approx(0.2 if k % 2 == 0 else -0.2)


def test_refrigerator_walk_into_the_corner() -> None:
    # exercise 2.4 / 4.9: from the middle of the kitchen into the corner by pivoting on the feet
    width, depth = 1.0, 0.8
    body = np.array([[-0.5, -0.4], [0.5, -0.4], [0.5, 0.4], [-0.5, 0.4]])
    collides = collision_checker(body, workspace=KITCHEN)
    goal = [0.5 + 0.05, 0.4 + 0.05, 0.0]
    r = nonholonomic_planner(
        [3.0, 2.5, 0.0],
        goal,
        refrigerator_actions(width, depth),
        collides,
        dt=math.radians(20),
        resolution=[0.1, 0.1, math.radians(10)],
        periods=[None, None, TWO_PI],
        weights=[1, 1, 0.5],
        goal_atol=0.15,
        switch_penalty=0.05,
        max_iterations=40_000,
    )
    assert r.status is Status.FOUND
    feet = refrigerator_feet(width, depth)
    room = shapely.Polygon(KITCHEN)
    names = [a.name for a in refrigerator_actions(width, depth)]
    for q0, q1, name in zip(r.path[:-1], r.path[1:], r.actions, strict=True):
        f = feet[int(name[4])]
        assert np.allclose(place_polygon([f], q0), place_polygon([f], q1), atol=1e-9)  # a pivot
        assert name in names
        assert room.covers(shapely.Polygon(place_polygon(body, q1)))
        # densely along the pivot, not only at the planner's 4 samples per step
        act = next(a for a in refrigerator_actions(width, depth) if a.name == name)
        for t in np.linspace(0, math.radians(20), 41):
            swept = shapely.Polygon(place_polygon(body, act.step(q0, t)))
            assert swept.difference(room).area < 1e-12
    assert np.linalg.norm((r.path[-1] - goal) * [1, 1, 0.5]) <= 0.15
    # walking needs more than one foot
    assert len({a[:5] for a in r.actions}) >= 2


def test_deprecated_plan_status_is_the_one_status_vocabulary() -> None:
    import mechmanip.planning.search as search

    with pytest.warns(DeprecationWarning, match="PlanStatus"):
        plan_status = search.PlanStatus
    assert plan_status is Status
    assert plan_status.FOUND is Status.HOLDS and plan_status.NO_PATH is Status.FAILS


def test_deprecated_found_accessors_warn_and_agree_with_holds() -> None:
    grid = OccupancyGrid([0], [3], np.zeros(3, bool), (False,))
    bfp = best_first_planner(grid, [0.5], [2.5])
    assert bfp.holds and bfp.stats.solver == "bfp" and bfp.stats.iterations == bfp.expanded
    with pytest.warns(DeprecationWarning, match="found"):
        assert bfp.found
    nhp = nonholonomic_planner(
        [0, 0, 0], [1, 0, 0], unicycle_actions(), lambda q: False, dt=0.5, resolution=[0.1] * 3
    )
    assert nhp.holds and nhp.stats.solver == "nhp" and nhp.stats.iterations == nhp.expanded
    with pytest.warns(DeprecationWarning, match="found"):
        assert nhp.found


def test_deprecated_planner_keywords_warn_and_keep_their_meaning() -> None:
    grid = OccupancyGrid([0], [9], np.zeros(9, bool), (False,))
    with pytest.warns(DeprecationWarning, match="max_expansions"):
        old = best_first_planner(grid, [0.5], [8.5], max_expansions=3)
    assert old.status is Status.LIMIT and old.expanded == 3
    with pytest.raises(ValidationError, match="max_iterations only"):
        best_first_planner(grid, [0.5], [8.5], max_expansions=3, max_iterations=3)
    acts = unicycle_actions()
    opts = {"dt": 0.5, "resolution": [0.1, 0.1, 0.1]}
    with pytest.warns(DeprecationWarning, match="goal_tolerance"):
        near = nonholonomic_planner(
            [0, 0, 0], [0.9, 0, 0], acts, lambda q: False, goal_tolerance=0.2, **opts
        )
    assert near.holds and len(near.actions) == 2
    with pytest.warns(DeprecationWarning, match="max_expansions"):
        capped = nonholonomic_planner(
            [0, 0, 0], [5, 0, 0], acts, lambda q: False, max_expansions=2, **opts
        )
    assert capped.status is Status.LIMIT and capped.stats.status == "limit"


def test_a_lying_action_fails_the_nhp_re_check() -> None:
    from mechmanip.errors import CertificateError

    calls = {"n": 0}

    def drifting(q: np.ndarray, t: float) -> np.ndarray:
        calls["n"] += 1  # not a function of (q, t): the replayed step differs
        return np.asarray(q, dtype=float) + np.array([t, 0.0]) + 1e-3 * calls["n"]

    with pytest.raises(CertificateError, match="re-check"):
        nonholonomic_planner(
            [0, 0],
            [1, 0],
            [Action("drift", drifting)],
            lambda q: False,
            dt=0.5,
            resolution=[0.1, 0.1],
            goal_atol=0.2,
        )
