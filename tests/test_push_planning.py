"""Stable pushing plans (section 7.3, figure 7.20) checked by quasistatic simulation."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import pytest
import shapely
from scipy.spatial import ConvexHull

from mechmanip.convex.limit_surface import SupportDistribution, point_supports
from mechmanip.convex.pushing import simulate_pushing, stable_pushing_region
from mechmanip.errors import CertificateError, ShapeError, ValidationError
from mechmanip.planar import OrientedPoint
from mechmanip.planning.push_planning import (
    _certify,
    _rotation_action,
    plan_stable_pushes,
    stable_push_actions,
)
from mechmanip.results import Status

RECT = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
FACE = np.array([[-2.0, 0.0], [2.0, 0.0]])  # the line pusher in the pusher frame
WALL = np.array([[-10.0, 8.0], [1.0, 8.0], [1.0, 9.0], [-10.0, 9.0]])


def _symmetric_supports(rng: np.random.Generator, half: np.ndarray, k: int) -> SupportDistribution:
    """Random supports in the box ``|x| <= half`` with their centre of friction at the origin.

    Each random point comes with its reflection through the origin and the
    same random normal force, so the centre of friction is exactly the origin
    (the centre the stable region assumes) while the distribution is otherwise
    arbitrary.
    """
    pts = rng.uniform(-half, half, size=(k, 2))
    w = rng.uniform(0.05, 1.0, k)
    return point_supports(np.vstack([pts, -pts]), np.concatenate([w, w]), rng.uniform(0.2, 1.0))


def _compose(pose: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """The pusher frame's world pose: the slider pose times the offset (homogeneous matrices)."""

    def mat(q: np.ndarray) -> np.ndarray:
        c, s = math.cos(q[2]), math.sin(q[2])
        return np.array([[c, -s, q[0]], [s, c, q[1]], [0.0, 0.0, 1.0]])

    m = mat(pose) @ mat(offset)
    return np.array([m[0, 2], m[1, 2], math.atan2(m[1, 0], m[0, 0])])


def _execute(
    slider: np.ndarray, support: SupportDistribution, poses: np.ndarray, offset: np.ndarray
) -> tuple[np.ndarray, tuple[str, ...]]:
    pusher = np.array([_compose(q, offset) for q in poses])
    traj = simulate_pushing(slider, support, pusher, 0.5, pusher=FACE, slider_pose=poses[0])
    return np.asarray(traj.slider_poses), traj.modes


def _wall_plan() -> object:
    return plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 14, 0], [WALL])


# --- actions ---------------------------------------------------------------------------


def _random_convex(rng: np.random.Generator) -> np.ndarray:
    pts = rng.normal(size=(int(rng.integers(4, 9)), 2)) * rng.uniform(0.5, 2.0, 2)
    hull = pts[ConvexHull(pts).vertices]
    return np.asarray(hull - hull.mean(axis=0))


def test_actions_are_extreme_centres_of_the_region() -> None:
    """The sharpest / gentlest centres are the nearest / farthest region points within the
    radius bound (against 4000 region samples), and every centre is in the region."""
    cases = [(RECT[:2], np.array([0.0, 1.0]), RECT)]
    rng = np.random.default_rng(3)
    while len(cases) < 5:
        poly = _random_convex(rng)
        k = int(rng.integers(poly.shape[0]))
        a, b = poly[k], poly[(k + 1) % poly.shape[0]]
        e = b - a
        cases.append((np.array([a, b]), np.array([-e[1], e[0]]) / np.linalg.norm(e), poly))
    checked = 0
    for seg, n, poly in cases:
        region = stable_pushing_region(seg, n, 0.6, poly)
        rmax = 20.0 * float(np.linalg.norm(seg[1] - seg[0]))
        acts = stable_push_actions(region, count=3, max_radius=rmax)
        mid = seg.mean(axis=0)
        samples = region.sample(4000, seed=1) if region.pieces else []
        for act in acts:
            assert region.contains(act.center)
            if not act.center.is_finite():
                continue
            sign = act.center.sign
            r = float(np.linalg.norm(act.center.euclidean - mid))
            assert math.isclose(act.turning_radius, r, rel_tol=1e-12)
            dists = [
                float(np.linalg.norm(c.euclidean - mid))
                for c in samples
                if c.sign == sign and np.linalg.norm(c.euclidean - mid) <= rmax
            ]
            slack = 0.01 * float(np.linalg.norm(seg[1] - seg[0])) + 0.01 * rmax / 64
            if act.name.endswith("0"):
                assert min(dists) >= r - slack
            if act.name.endswith("2"):
                assert max(dists) <= r + slack
            checked += 1
    assert checked >= 10


def test_action_steps_are_rigid_motions_about_the_centre() -> None:
    region = stable_pushing_region(RECT[:2], [0, 1], 0.5, RECT)
    acts = stable_push_actions(region, speed=2.0)
    assert [a.name for a in acts] == ["straight", "ccw0", "ccw1", "cw0", "cw1"]
    q = np.array([1.0, -2.0, 0.7])
    mid = np.array([0.0, -1.0])
    rot = np.array([[math.cos(0.7), -math.sin(0.7)], [math.sin(0.7), math.cos(0.7)]])
    for act in acts:
        step = act.action.step
        # a one-parameter group: two steps compose to one
        assert np.allclose(step(step(q, 0.3), 0.45), step(q, 0.75), atol=1e-12)
        # the contact midpoint moves at the pusher speed (finite difference)
        h = 1e-6
        p0 = q[:2] + rot @ mid
        q1 = step(q, h)
        r1 = np.array([[math.cos(q1[2]), -math.sin(q1[2])], [math.sin(q1[2]), math.cos(q1[2])]])
        assert math.isclose(float(np.linalg.norm(q1[:2] + r1 @ mid - p0)) / h, 2.0, rel_tol=1e-5)
        if act.center.is_finite():
            # the body-fixed centre does not move in the world
            s = act.center.euclidean
            q2 = step(q, 1.3)
            r2 = np.array([[math.cos(q2[2]), -math.sin(q2[2])], [math.sin(q2[2]), math.cos(q2[2])]])
            assert np.allclose(q2[:2] + r2 @ s, q[:2] + rot @ s, atol=1e-9)
            assert np.sign(q2[2] - q[2]) == act.center.sign
        else:
            assert step(q, 1.0)[2] == q[2]


def test_axle_centres_are_the_extreme_points_of_the_axle_segment() -> None:
    """Figure 7.20: with the centres cut to a rear axle (the line y = -2.5), the sharpest
    turns are the ends of the stable segment of the axle nearest the contact: moving the
    centre along the axle towards the contact by 1% of the edge leaves the region."""
    region = stable_pushing_region(RECT[:2], [0, 1], 0.5, RECT)
    acts = stable_push_actions(region, count=3, axle=[[0.0, -2.5], [1.0, 0.0]])
    names = [a.name for a in acts]
    assert names == ["straight", "ccw0", "ccw1", "ccw2", "cw0", "cw1", "cw2"]
    radii = []
    for act in acts[1:]:
        c = act.center
        assert region.contains(c) and c.euclidean[1] == pytest.approx(-2.5, abs=1e-9)
        radii.append(act.turning_radius)
        if act.name.endswith("0"):
            toward = c.euclidean - np.array([0.04 * np.sign(c.euclidean[0]), 0.0])
            assert not region.contains(OrientedPoint.finite(*toward, sign=c.sign))
    assert radii[0] < radii[1] < radii[2] and radii[3] < radii[4] < radii[5]
    # the straight push of a robot is along its heading, perpendicular to the axle
    assert np.allclose(acts[0].twist, [0.0, 1.0, 0.0])
    # an axle along the pushing direction admits no stable straight push
    along = stable_push_actions(region, count=1, axle=[[-8.0, 0.0], [0.0, 1.0]])
    assert [a.name for a in along] == ["ccw0"]
    assert along[0].center.euclidean[0] == pytest.approx(-8.0)


def test_zero_friction_has_no_stable_push_and_plans_nothing() -> None:
    region = stable_pushing_region(RECT[:2], [0, 1], 0.0, RECT)
    assert stable_push_actions(region) == ()
    plan = plan_stable_pushes(RECT, 0, 0.0, RECT, [0, 0, 0], [0, 4, 0])
    assert plan.status is Status.NO_PATH and not plan.holds and plan.path.shape == (0, 3)


# --- execution by the quasistatic simulator ----------------------------------------------


def test_plan_executes_without_slip_or_roll_on_random_supports() -> None:
    """The plan around a wall, executed by the minimum-power simulator with a line
    pusher on 5 random support distributions: both ends of the edge stay fixed
    ('ff') at every step and the slider follows the planned poses."""
    t0 = time.perf_counter()
    plan = _wall_plan()
    assert plan.holds and len({a.name for a, _ in plan.segments}) >= 3
    poses = plan.sample(3)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(5):
        support = _symmetric_supports(rng, np.array([2.0, 1.0]), int(rng.integers(2, 8)))
        got, modes = _execute(RECT, support, poses, plan.pusher_offset)
        assert set(modes) == {"ff"}
        err = got - poses
        err[:, 2] = np.remainder(err[:, 2] + math.pi, 2 * math.pi) - math.pi
        worst = max(worst, float(np.abs(err).max()))
        assert np.allclose(got[-1], plan.path[-1], atol=1e-6)
    assert worst < 1e-6
    assert time.perf_counter() - t0 < 15


def test_random_scenes_execute_as_planned() -> None:
    """8 random scenes (a box obstacle ahead, a random goal pose beyond it): every plan
    found is collision free by its certificate and executes with 'ff' at every step on a
    random support distribution, ending on the planned pose."""
    rng = np.random.default_rng(21)
    found = executed = 0
    for _ in range(8):
        goal = np.array([rng.uniform(-8, 8), rng.uniform(14, 22), rng.uniform(-1, 1)])
        c, h = np.array([rng.uniform(-3, 3), rng.uniform(6, 9)]), rng.uniform(1, 2.5, 2)
        flip = h * np.array([1.0, -1.0])
        block = np.array([c - h, c + flip, c + h, c - flip])
        plan = plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], goal, [block], max_iterations=5000)
        assert plan.status in (Status.FOUND, Status.NO_PATH, Status.LIMIT)
        if not plan.holds:
            continue
        found += 1
        assert plan.clearance > 0
        poses = plan.sample(2)
        got, modes = _execute(
            RECT, _symmetric_supports(rng, np.array([2.0, 1.0]), 4), poses, plan.pusher_offset
        )
        err = got - poses
        err[:, 2] = np.remainder(err[:, 2] + math.pi, 2 * math.pi) - math.pi
        executed += set(modes) == {"ff"} and float(np.abs(err).max()) < 1e-6
    assert found >= 4 and executed == found


def test_simulation_detects_an_unstable_centre() -> None:
    """The check above can fail: turning about a centre outside the stable region
    (CCW about (-5, -5)) makes the slider slip on the pusher."""
    region = stable_pushing_region(RECT[:2], [0, 1], 0.5, RECT)
    centre = np.array([-5.0, -5.0])
    assert not region.contains(OrientedPoint.finite(*centre, sign=1))
    act = _rotation_action("bad", centre, 1, np.array([0.0, -1.0]), 1.0)
    poses = np.array([act.action.step(np.zeros(3), t) for t in np.linspace(0.0, 1.0, 21)])
    support = _symmetric_supports(np.random.default_rng(0), np.array([2.0, 1.0]), 5)
    got, modes = _execute(RECT, support, poses, np.array([0.0, -1.0, 0.0]))
    assert set(modes) != {"ff"} and float(np.abs(got - poses).max()) > 1e-2


# --- obstacles and failures -------------------------------------------------------------


def test_plan_goes_around_an_obstacle() -> None:
    plan = _wall_plan()
    assert plan.holds
    # the straight push would hit the wall
    wall = shapely.Polygon(WALL)
    straight = [np.array([0.0, y, 0.0]) for y in np.linspace(0, 14, 57)]
    assert any(wall.intersects(shapely.Polygon(_place(q))) for q in straight)
    # independent collision re-check at 32 samples per step
    dense = plan.sample(32)
    dmin = min(wall.distance(shapely.Polygon(_place(q))) for q in dense)
    assert dmin > 0 and dmin >= plan.clearance - 1e-9
    # the goal is reached within the tolerance and the pusher sits at the edge midpoint
    assert np.linalg.norm((plan.path[-1] - [0, 14, 0]) * [1, 1, math.sqrt(20) / 2]) < 0.6
    q = plan.path[-1]
    assert np.allclose(plan.pusher_path[-1][:2], _place(q)[:2].mean(axis=0), atol=1e-12)
    pushers = plan.sample_pusher(2)
    assert pushers.shape == plan.sample(2).shape
    assert np.allclose(pushers[-1], _compose(q, plan.pusher_offset), atol=1e-12)
    assert plan.duration == pytest.approx(plan.dt * (plan.path.shape[0] - 1))


def _place(q: np.ndarray) -> np.ndarray:
    c, s = math.cos(q[2]), math.sin(q[2])
    return np.asarray(RECT @ np.array([[c, s], [-s, c]]) + q[:2])


def test_enclosed_goal_is_not_found() -> None:
    ring = shapely.Polygon(
        [(-6, 8), (6, 8), (6, 20), (-6, 20)], [[(-4, 10), (4, 10), (4, 18), (-4, 18)]]
    )
    room = [[-12, -4], [12, -4], [12, 24], [-12, 24]]
    t0 = time.perf_counter()
    plan = plan_stable_pushes(
        RECT,
        0,
        0.5,
        RECT,
        [0, 0, 0],
        [0, 14, 0],
        ring,
        workspace=room,
        resolution=[1.0, 1.0, math.pi / 8],
    )
    assert (
        plan.status is Status.NO_PATH and plan.path.shape == (0, 3) and plan.stats.iterations > 10
    )
    assert time.perf_counter() - t0 < 10
    # control: the same ring with a doorway in its bottom wall lets the slider in
    door = ring.difference(shapely.box(-3.2, 7, 3.2, 11))
    opened = plan_stable_pushes(
        RECT,
        0,
        0.5,
        RECT,
        [0, 0, 0],
        [0, 14, 0],
        door,
        workspace=room,
        resolution=[1.0, 1.0, math.pi / 8],
    )
    assert opened.holds and opened.clearance > 0
    blocked = plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 8.5, 0], [0, 14, 0], [WALL])
    assert blocked.status is Status.START_IN_COLLISION


def test_pusher_blade_counts_for_collisions() -> None:
    low = [[-10, -3], [10, -3], [10, -2.5], [-10, -2.5]]
    free = plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 4, 0], [low])
    assert free.holds
    blade = plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 4, 0], [low], pusher_depth=2.0)
    assert blade.status is Status.START_IN_COLLISION


def test_certificate_rejects_a_tampered_path() -> None:
    plan = _wall_plan()
    by_name = {a.name: a for a in plan.actions}
    names = tuple(a.name for a, d in plan.segments for _ in range(round(d / plan.dt)))
    args = (by_name, plan.region, plan.dt, RECT, [WALL], None, True, 4)
    weights = np.array([1.0, 1.0, math.sqrt(20) / 2])
    assert _certify(plan.path, names, *args, plan.path[-1], 0.1, weights) > 0
    bad = plan.path.copy()
    bad[3, 0] += 1e-3
    with pytest.raises(CertificateError):
        _certify(bad, names, *args, plan.path[-1], 0.1, weights)
    with pytest.raises(CertificateError):
        _certify(plan.path, names, *args, plan.path[-1] + 1.0, 0.1, weights)


# --- bad input ---------------------------------------------------------------------------


def test_bad_input() -> None:
    good: dict[str, Any] = {
        "mu": 0.5,
        "support_region": RECT,
        "start": [0, 0, 0],
        "goal": [0, 4, 0],
    }
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT[::-1], 0, **good)  # clockwise
    with pytest.raises(ValidationError):
        plan_stable_pushes([[0, 0], [2, 0], [1, 0.1], [2, 2], [0, 2]], 0, **good)  # not convex
    with pytest.raises(ShapeError):
        plan_stable_pushes([[0, 0], [1, 0]], 0, **good)
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, 4, **good)
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, True, **good)  # type: ignore[arg-type]
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, 0, -0.1, RECT, [0, 0, 0], [0, 4, 0])
    with pytest.raises(ShapeError):
        plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0], [0, 4, 0])
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 4, np.nan])
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 4, 0], dt=0.0)
    with pytest.raises(ValidationError):
        plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 4, 0], check_samples=0)
    region = stable_pushing_region(RECT[:2], [0, 1], 0.5, RECT)
    with pytest.raises(ValidationError):
        stable_push_actions(region, count=-1)
    with pytest.raises(ValidationError):
        stable_push_actions(region, speed=0.0)
    with pytest.raises(ValidationError):
        stable_push_actions("region")  # type: ignore[arg-type]


# --- plot --------------------------------------------------------------------------------


def test_plot_push_plan_draws_obstacles_outlines_and_pusher() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from mechmanip.planning.push_plots import plot_push_plan

    plan = _wall_plan()
    ax = plot_push_plan(plan, [WALL], goal=[0, 14, 0], per_step=2)
    ax.figure.canvas.draw()
    patches = [p for p in ax.patches if isinstance(p, Polygon)]
    assert len(patches) == 1 and np.allclose(patches[0].get_xy()[:4], WALL)
    poses = plan.sample(2)
    outlines = [ln for ln in ax.lines if ln.get_color() == "C0"]
    blades = [ln for ln in ax.lines if ln.get_linewidth() == 3]
    assert len(outlines) == len(blades) == poses.shape[0]
    # the last outline is the slider at the plan's end; each blade lies on the outline's edge 0
    x, y = outlines[-1].get_data()
    assert np.allclose(np.c_[x, y][:4], _place(plan.path[-1]), atol=1e-12)
    bx, by = blades[-1].get_data()
    assert np.allclose(np.c_[bx, by], _place(plan.path[-1])[:2], atol=1e-12)
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"obstacle", "slider", "pusher", "goal", "contact path"} <= labels
    _fig, given = plt.subplots()
    assert plot_push_plan(plan, ax=given) is given
    with pytest.raises(ValidationError):
        plot_push_plan(plan, per_step=0)
    plt.close("all")


# --- deprecated names (kept for one release) -------------------------------------------


def test_deprecated_push_plan_accessors_and_keywords_warn() -> None:
    plan = plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 2, 0], dt=1.0)
    assert plan.holds and plan.status is Status.FOUND and plan.stats.solver == "nhp"
    with pytest.warns(DeprecationWarning, match="holds"):
        assert plan.found is True
    with pytest.warns(DeprecationWarning, match="stats.iterations"):
        assert plan.expanded == plan.stats.iterations
    with pytest.warns(DeprecationWarning, match="goal_atol"):
        old = plan_stable_pushes(
            RECT, 0, 0.5, RECT, [0, 0, 0], [0, 2, 0], dt=1.0, goal_tolerance=0.2
        )
    assert np.array_equal(
        old.path,
        plan_stable_pushes(RECT, 0, 0.5, RECT, [0, 0, 0], [0, 2, 0], dt=1.0, goal_atol=0.2).path,
    )
    with pytest.warns(DeprecationWarning, match="max_iterations"):
        capped = plan_stable_pushes(
            RECT, 0, 0.5, RECT, [0, 0, 0], [0, 40, 0], [WALL], max_expansions=3
        )
    assert capped.status is Status.LIMIT and not capped.holds and not capped.decided


def test_plot_push_plan_moved_to_planning_with_a_deprecated_alias() -> None:
    import mechmanip.convex.plots as old
    from mechmanip.planning.push_plots import plot_push_plan

    with pytest.warns(DeprecationWarning, match="push_plots"):
        assert old.plot_push_plan is plot_push_plan
