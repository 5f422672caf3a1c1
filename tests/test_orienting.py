"""Parts orienting (section 7.4): radius, push, diameter and squeeze functions; Goldberg plans.

Plans are checked against an independent world-frame simulation of square
pushes (``simulate_push``: the lowest vertex's lever about the centre of
friction, stepped and bisected), not against the push-function table.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.planning.cspace import convex_hull
from mechmanip.planning.orienting import (
    OrientingPlan,
    PlanAction,
    diameter,
    diameter_function,
    execute_plan,
    plan_orienting,
    plan_pushes,
    plan_squeezes,
    push_function,
    radius,
    radius_function,
    rotational_symmetry,
    simulate_plan,
    simulate_push,
    simulate_squeeze,
    squeeze_function,
)

RECT = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
BROST = np.array([[0.0, -4.0], [6.0, -4.0], [-6.0, 8.0]])  # exercise 7.8, centroid at 0
# dense sample, shifted off the exact unstable orientations of symmetric parts
PHIS = np.linspace(0.0, 2 * math.pi, 720, endpoint=False) + 1e-3 * math.sqrt(2)


def _spread(phi: np.ndarray, period: float, target: float) -> float:
    r = np.mod(phi - target + period / 2, period) - period / 2
    return float(np.max(np.abs(r)))


def _random_polygon(rng: np.random.Generator) -> np.ndarray:
    n = int(rng.integers(3, 9))
    ang = np.sort(rng.uniform(0, 2 * math.pi, n))
    r = rng.uniform(0.5, 1.5, n)
    return convex_hull(np.c_[r * np.cos(ang), r * np.sin(ang)])


def test_radius_function_matches_brute_force_inside_and_outside() -> None:
    rng = np.random.default_rng(0)
    t = rng.uniform(-10, 10, 500)
    for _ in range(20):
        poly = _random_polygon(rng)
        for centre in (poly.mean(axis=0), rng.uniform(-4, 4, 2)):
            f = radius_function(poly, centre)
            np.testing.assert_allclose(f(t), radius(poly, t, centre), atol=1e-12)
            # derivative = lateral offset of the support vertex (central differences)
            h = 1e-6
            num = (radius(poly, t + h, centre) - radius(poly, t - h, centre)) / (2 * h)
            smooth = np.abs(f.derivative(t + h) - f.derivative(t - h)) < 1e-3
            np.testing.assert_allclose(f.derivative(t)[smooth], num[smooth], atol=1e-6)


def test_radius_of_a_square_with_centre_outside_is_negative_somewhere() -> None:
    # exercise 7.10: a reference point on the diagonal, outside the square
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    f = radius_function(square, [-1.0, -1.0])
    t = np.linspace(0, 2 * math.pi, 2001)
    assert np.min(f(t)) < 0
    # the minimum is a sinusoid's minimum (smooth), not a breakpoint: rad = -|v| there
    p = push_function(square, [-1.0, -1.0])
    assert p.stable.size == 1
    theta = float(p.stable[0])
    assert f(theta) == pytest.approx(-math.sqrt(2), abs=1e-12)
    assert min(abs(math.remainder(theta - b, 2 * math.pi)) for b in f.breakpoints) > 0.1


def test_rectangle_push_function_and_two_push_plan() -> None:
    """Figures 7.22-7.25: steps of width pi - 2 atan(1/2) and 2 atan(1/2); plan of two pushes."""
    p = push_function(RECT)
    alpha = math.atan(0.5)
    np.testing.assert_allclose(sorted(p.step_widths), [2 * alpha] * 2 + [math.pi - 2 * alpha] * 2)
    np.testing.assert_allclose(p.stable, np.arange(4) * math.pi / 2, atol=1e-12)
    np.testing.assert_allclose(
        p.unstable,
        np.sort(
            np.mod(
                np.array([alpha, -alpha, math.pi + alpha, math.pi - alpha]) + np.pi / 2, 2 * math.pi
            )
        ),
        atol=1e-12,
    )
    assert p.order == 2
    plan = plan_pushes(RECT)
    assert plan.holds and plan.symmetry_order == 2 and plan.part_symmetry == 2
    assert len(plan.pusher_angles) == 2
    # the book: "a push, followed by a rotation of pi/4 and another push"
    turn = math.remainder(plan.pusher_angles[1] - plan.pusher_angles[0], 2 * math.pi)
    assert turn == pytest.approx(math.pi / 4, abs=1e-12)  # counterclockwise, as in the book
    widths = plan.intervals[:, 1] - plan.intervals[:, 0]
    np.testing.assert_allclose(widths, [math.pi, math.pi - 2 * alpha])
    sim = simulate_plan(RECT, plan, PHIS)
    assert _spread(sim, math.pi, plan.final_orientation) < 1e-9
    # one push alone does not orient it
    one = simulate_push(RECT, PHIS)
    assert np.unique(np.round(np.mod(one, math.pi), 6)).size == 2


def test_push_function_convention_closed_left_open_right() -> None:
    p = push_function(RECT)
    for k in range(p.starts.size):
        s, e, d = p.starts[k], p.ends[k], p.destinations[k]
        assert float(p(s)) == pytest.approx(math.fmod(d, 2 * math.pi) % (2 * math.pi), abs=1e-12)
        assert float(p(e - 1e-7)) == pytest.approx(d % (2 * math.pi), abs=1e-12)
    # an unstable orientation (a maximum) goes to the stable one on its right
    m = float(p.unstable[0])
    assert float(p(m)) == pytest.approx(float(p(m + 1e-6)), abs=1e-12)
    assert float(p(m)) != pytest.approx(float(p(m - 1e-6)), abs=1e-3)


def test_random_push_plans_agree_with_independent_simulation() -> None:
    rng = np.random.default_rng(7)
    for _ in range(12):
        poly = _random_polygon(rng)
        w = rng.dirichlet(np.ones(len(poly)))
        centre = w @ poly
        plan = plan_pushes(poly, centre)
        assert plan.holds
        assert plan.symmetry_order == 1 and plan.period == pytest.approx(2 * math.pi)
        sim = simulate_plan(poly, plan, PHIS, centre)
        assert _spread(sim, plan.period, plan.final_orientation) < 1e-8
        table = execute_plan(push_function(poly, centre), plan, PHIS)
        assert _spread(table, plan.period, plan.final_orientation) < 1e-9
        assert np.all(plan.margins > 0)


def test_random_plans_with_centres_outside_the_part() -> None:
    rng = np.random.default_rng(8)
    for _ in range(6):
        poly = _random_polygon(rng)
        centre = rng.uniform(-3, 3, 2)
        plan = plan_pushes(poly, centre)
        assert plan.holds
        sim = simulate_plan(poly, plan, PHIS, centre)
        assert _spread(sim, plan.period, plan.final_orientation) < 1e-8


def test_random_squeeze_plans_agree_with_simulation() -> None:
    rng = np.random.default_rng(9)
    for _ in range(8):
        poly = _random_polygon(rng)
        plan = plan_squeezes(poly)
        assert plan.holds and plan.action is PlanAction.SQUEEZE
        assert plan.period == pytest.approx(math.pi)  # the jaws are symmetric
        sim = simulate_plan(poly, plan, PHIS)
        assert _spread(sim, plan.period, plan.final_orientation) < 1e-8


def test_diameter_function_of_the_brost_triangle() -> None:
    """Exercise 7.11: diam = max of sinusoids of vertex differences; rad(t) + rad(t + pi)."""
    f = diameter_function(BROST)
    t = np.linspace(0, 2 * math.pi, 1001)
    np.testing.assert_allclose(f(t), diameter(BROST, t), atol=1e-12)
    np.testing.assert_allclose(f(t), f(t + math.pi), atol=1e-12)
    # the minimum width is the altitude onto the longest edge, 72 / (12 sqrt 2)
    longest = np.linalg.norm(BROST[2] - BROST[1])
    a, b = BROST[1] - BROST[0], BROST[2] - BROST[0]
    area = 0.5 * abs(a[0] * b[1] - a[1] * b[0])
    assert float(np.min(f(np.linspace(0, math.pi, 200001)))) == pytest.approx(
        2 * area / longest, abs=1e-7
    )
    # the maximum is the longest edge (-6, 8) - (6, -4)
    assert float(np.max(f(t))) == pytest.approx(longest, abs=1e-4)


def test_squeeze_function_of_the_brost_triangle() -> None:
    """Exercise 7.14: the obtuse triangle has one stable squeeze per half-turn."""
    s = squeeze_function(BROST)
    assert s.order == 2 and s.stable.size == 2
    edge = BROST[2] - BROST[1]  # longest edge, opposite the obtuse vertex (0, -4)
    theta = math.atan2(edge[1], edge[0])
    assert np.min(np.abs(np.remainder(s.stable - theta + 0.5, math.pi) - 0.5)) < 1e-12
    plan = plan_squeezes(BROST)
    assert len(plan.pusher_angles) == 1 and plan.holds
    sim = simulate_squeeze(BROST, PHIS)
    assert _spread(sim, math.pi, plan.final_orientation) < 1e-9


def test_brost_triangle_radius_function_has_a_semi_stable_orientation() -> None:
    """Exercise 7.17: a sinusoid's maximum on a breakpoint (the foot of the centre is a vertex)."""
    p = push_function(BROST)
    f = radius_function(BROST)
    # at theta = 0 the edge y = -4 lies on the pusher and the centre is above its end (0, -4)
    assert any(abs(math.remainder(d, 2 * math.pi)) < 1e-12 for d in p.stable)
    assert float(f.derivative(-1e-12)) == pytest.approx(0.0, abs=1e-10)  # left derivative
    assert float(f.derivative(0.0)) > 1.0  # the other vertex rises on the right
    plan = plan_pushes(BROST)
    assert plan.holds
    sim = simulate_plan(BROST, plan, PHIS)
    assert _spread(sim, plan.period, plan.final_orientation) < 1e-8


def test_square_with_centre_at_a_vertex() -> None:
    """Exercise 7.15: rad is 0 on a quarter turn (neutral), yet pushes still orient it."""
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    f = radius_function(square, [0, 0])
    flat = np.linspace(1.5 * math.pi + 1e-3, 2 * math.pi - 1e-3, 50)
    np.testing.assert_allclose(f(flat), 0.0, atol=1e-15)
    p = push_function(square, [0, 0])
    assert p.identity.sum() == 1
    np.testing.assert_allclose(p(flat), flat, atol=1e-15)
    # pushed on the pusher from the flat, the part only translates
    np.testing.assert_allclose(
        simulate_push(square, -flat, 0.0, [0, 0]), np.mod(-flat, 2 * math.pi), atol=1e-12
    )
    plan = plan_pushes(square, [0, 0])
    assert plan.holds
    sim = simulate_plan(square, plan, PHIS, [0, 0])
    assert _spread(sim, 2 * math.pi, plan.final_orientation) < 1e-8


def test_one_push_orients_a_part_with_a_single_stable_orientation() -> None:
    """Exercise 7.16: a polygonal spiral about an interior centre has one stable edge."""
    k = np.arange(12)
    r = 1.2**k
    spiral = np.c_[r * np.cos(k * math.pi / 6), r * np.sin(k * math.pi / 6)]
    p = push_function(spiral)
    assert p.stable.size == 1 and p.unstable.size == 1
    plan = plan_pushes(spiral)
    assert len(plan.pusher_angles) == 1 and plan.holds
    assert _spread(simulate_push(spiral, PHIS), 2 * math.pi, plan.final_orientation) < 1e-9


def test_symmetry_detection() -> None:
    hexagon = [[math.cos(k * math.pi / 3), math.sin(k * math.pi / 3)] for k in range(6)]
    assert rotational_symmetry(hexagon) == 6
    assert push_function(hexagon).order == 6
    plan = plan_pushes(hexagon)
    assert plan.period == pytest.approx(math.pi / 3) and plan.part_symmetry == 6
    sim = simulate_plan(hexagon, plan, PHIS)
    assert _spread(sim, math.pi / 3, plan.final_orientation) < 1e-9
    # an eccentric centre breaks the symmetry (section 7.4)
    assert rotational_symmetry(hexagon, [0.1, 0.0]) == 1
    assert push_function(hexagon, [0.1, 0.05]).order == 1
    assert rotational_symmetry(RECT) == 2 and squeeze_function(RECT).order == 2


def test_plan_orienting_reports_intervals_consistently() -> None:
    rng = np.random.default_rng(3)
    poly = _random_polygon(rng)
    tf = push_function(poly, poly.mean(axis=0))
    plan = plan_orienting(tf)
    widths = plan.intervals[:, 1] - plan.intervals[:, 0]
    assert widths[0] == pytest.approx(tf.period)
    assert np.all(np.diff(widths) < 0)  # each earlier interval is wider
    img = plan.images[:, 1] - plan.images[:, 0]
    assert img[-1] == 0.0
    np.testing.assert_allclose(plan.margins, 0.5 * (widths[1:] - img[:-1]))


def test_bad_input() -> None:
    with pytest.raises(ShapeError):
        radius_function([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(ValidationError):
        radius_function([[0, 0], [1, 1], [2, 2]])
    with pytest.raises(ValidationError):
        push_function([[0, 0], [1, 0]])
    with pytest.raises(ValidationError):
        plan_pushes(RECT, margin=-1.0)
    with pytest.raises(ValidationError):
        simulate_push(RECT, [0.0], step=0.0)
    with pytest.raises(ShapeError):
        radius(RECT, 0.0, centre=[0, 0, 0])


def test_push_and_squeeze_tables_agree_with_simulation_on_single_actions() -> None:
    rng = np.random.default_rng(11)
    for _ in range(8):
        poly = _random_polygon(rng)
        centre = rng.dirichlet(np.ones(len(poly))) @ poly
        beta = float(rng.uniform(0, 2 * math.pi))
        phi = rng.uniform(0, 2 * math.pi, 200)
        p = push_function(poly, centre)
        table = np.mod(beta - p(beta - phi), 2 * math.pi)
        sim = simulate_push(poly, phi, beta, centre)
        gap = np.abs(np.mod(sim - table + math.pi, 2 * math.pi) - math.pi)
        assert np.max(gap) < 1e-8
        s = squeeze_function(poly)
        table = np.mod(beta - s(beta - phi), math.pi)
        sim = np.mod(simulate_squeeze(poly, phi, beta), math.pi)
        gap = np.abs(np.mod(sim - table + math.pi / 2, math.pi) - math.pi / 2)
        assert np.max(gap) < 1e-8


# --- an exact, event-based reference simulator written for the tests -------------------
#
# Independent of the module: no radius function, push-function table or stepping. The part's
# vertices about the centre of friction are rotated by alpha = phi - beta into the pusher's
# frame; the contact force (0, +F) at the lowest vertex has moment x_c F about the centre, so
# alpha increases when x_c > 0 (theorem 7.6 for a square push). The rotation is advanced in
# closed form to the next event: another vertex becomes level with the contact (an edge is
# flush; it rests if the centre projects onto it) or the lever vanishes (a sinusoid minimum,
# exercise 7.10). A frictionless squeeze uses the couple x_bottom - x_top instead.


def _rot(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def _next_root(alpha: float, sense: int, phase: float) -> float:
    """Smallest t > 0 with sin(alpha + sense t + phase) = 0."""
    t = math.fmod(-sense * (alpha + phase), math.pi)
    t = t + math.pi if t < 0 else t
    return t + math.pi if t <= 1e-12 else t


def _exact_action(v: np.ndarray, phi: float, beta: float, squeeze: bool) -> float:
    alpha = phi - beta
    tol = 1e-9 * max(1.0, float(np.max(np.linalg.norm(v, axis=1))))
    for _ in range(20 * len(v) + 20):
        x, y = (v @ _rot(alpha).T).T
        lows = np.flatnonzero(y <= y.min() + tol)
        highs = np.flatnonzero(y >= y.max() - tol)
        lo, hi = x[lows].min(), x[lows].max()
        if squeeze:
            top_lo, top_hi = x[highs].min(), x[highs].max()
            if lo - tol <= top_hi and top_lo - tol <= hi:
                return (alpha + beta) % (2 * math.pi)
            sense = 1 if lo > top_hi else -1
        else:
            if lo - tol <= 0.0 <= hi + tol:
                return (alpha + beta) % (2 * math.pi)
            sense = 1 if lo > 0 else -1
        y_next = (v @ _rot(alpha + sense * 1e-7).T)[:, 1]
        i = int(lows[np.argmin(y_next[lows])])
        k = int(highs[np.argmax(y_next[highs])])
        t = math.inf
        for j in range(len(v)):
            for a, b in ((i, j), (j, k)) if squeeze else ((i, j),):
                if a != b:
                    d = v[b] - v[a]
                    t = min(t, _next_root(alpha, sense, math.atan2(d[1], d[0])))
        w = v[i] - v[k] if squeeze else v[i]
        t_lever = _next_root(alpha, sense, math.atan2(w[1], w[0]) - math.pi / 2)
        if t_lever < t:
            return (alpha + sense * t_lever + beta) % (2 * math.pi)
        alpha += sense * t
    raise AssertionError("the reference simulation did not come to rest")


def _exact_plan(
    poly: np.ndarray, plan: OrientingPlan, centre: np.ndarray, phis: np.ndarray
) -> np.ndarray:
    v = np.asarray(poly, dtype=float) - centre
    out = []
    for phi in phis:
        for beta in plan.pusher_angles:
            phi = _exact_action(v, float(phi), float(beta), plan.action is PlanAction.SQUEEZE)
        out.append(phi)
    return np.array(out)


def test_exact_reference_simulator_on_book_cases() -> None:
    """The reference itself: the rectangle rests on an edge; the square about a vertex stays."""
    # (and the Brost triangle squeezed rests on its longest edge)
    v = RECT
    assert _exact_action(v, 0.3, 0.0, False) == pytest.approx(0.0, abs=1e-12)
    assert _exact_action(v, 2.0, 0.0, False) == pytest.approx(math.pi / 2, abs=1e-12)
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert _exact_action(square, 0.5, 0.0, False) == pytest.approx(0.5, abs=1e-12)
    # the Brost triangle squeezed comes to rest on its longest edge (direction 3 pi / 4)
    assert _exact_action(BROST, 0.3, 0.0, True) % math.pi == pytest.approx(math.pi / 4)


@pytest.mark.parametrize(("kind", "seed"), [("inside", 21), ("outside", 22), ("squeeze", 23)])
def test_random_plans_agree_with_exact_event_simulation(kind: str, seed: int) -> None:
    """How issue 7 is judged: every start ends in the plan's orientation (up to symmetry)."""
    rng = np.random.default_rng(seed)
    phis = rng.uniform(0, 2 * math.pi, 200)
    for _ in range(8):
        poly = _random_polygon(rng)
        if kind == "inside":
            centre = rng.dirichlet(np.ones(len(poly))) @ poly
        elif kind == "outside":
            centre = rng.uniform(-4, 4, 2)
        else:
            centre = poly.mean(axis=0)
        plan = plan_squeezes(poly) if kind == "squeeze" else plan_pushes(poly, centre)
        assert plan.holds
        assert plan.period == pytest.approx(math.pi if kind == "squeeze" else 2 * math.pi)
        sim = _exact_plan(poly, plan, centre, phis)
        assert _spread(sim, plan.period, plan.final_orientation) < 1e-8


def test_book_parts_agree_with_exact_event_simulation() -> None:
    """Rectangle (mod pi), square about a vertex, Brost triangle pushed and squeezed, hexagon."""
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    hexagon = np.array([[math.cos(k * math.pi / 3), math.sin(k * math.pi / 3)] for k in range(6)])
    phis = np.random.default_rng(4).uniform(0, 2 * math.pi, 200)
    cases = [
        (RECT, (0.0, 0.0), False, math.pi),
        (square, (0.0, 0.0), False, 2 * math.pi),
        (square, (0.5, 0.0), False, 2 * math.pi),  # centre on an edge
        (BROST, (0.0, 0.0), False, 2 * math.pi),
        (BROST, (0.0, 0.0), True, math.pi),
        (hexagon, (0.0, 0.0), False, math.pi / 3),
    ]
    for poly, centre, squeeze, period in cases:
        plan = plan_squeezes(poly) if squeeze else plan_pushes(poly, centre)
        assert plan.holds and plan.period == pytest.approx(period)
        sim = _exact_plan(poly, plan, np.asarray(centre), phis)
        assert _spread(sim, plan.period, plan.final_orientation) < 1e-8


def test_plans_are_rechecked_and_a_tampered_plan_fails() -> None:
    """plan_orienting re-checks its interval chain with the push function; tampering is caught."""
    import dataclasses

    from mechmanip.errors import CertificateError
    from mechmanip.planning.orienting import check_orienting_plan

    rng = np.random.default_rng(31)
    poly = _random_polygon(rng)
    centre = poly.mean(axis=0)
    tf = push_function(poly, centre)
    plan = plan_orienting(tf)
    assert len(plan.pusher_angles) >= 2
    check_orienting_plan(tf, plan)
    turned = plan.pusher_angles.copy()
    turned[1:] += 1.0  # the second push in the wrong direction
    with pytest.raises(CertificateError, match="re-check"):
        check_orienting_plan(tf, dataclasses.replace(plan, pusher_angles=turned))
    with pytest.raises(CertificateError):
        check_orienting_plan(
            tf, dataclasses.replace(plan, final_orientation=plan.final_orientation + 0.1)
        )


def test_diameter_function_does_not_determine_the_shape() -> None:
    """Exercise 7.12: a polygon and its central symmetral (P - P) / 2 share the diameter function
    (widths add under Minkowski sums), hence the squeeze function, yet are not congruent."""
    rng = np.random.default_rng(41)
    t = np.linspace(0, 2 * math.pi, 2001)
    for _ in range(5):
        poly = _random_polygon(rng)
        sym = convex_hull(0.5 * (poly[:, None, :] - poly[None, :, :]).reshape(-1, 2))
        assert rotational_symmetry(sym) % 2 == 0 and sym.shape[0] != poly.shape[0]
        np.testing.assert_allclose(diameter_function(sym)(t), diameter(poly, t), atol=1e-12)
        np.testing.assert_allclose(squeeze_function(sym)(t), squeeze_function(poly)(t), atol=1e-9)


def test_centre_of_friction_at_a_vertex_of_random_triangles() -> None:
    """Regressions: neutral flats made the planner drop an interval whose image just fit (rounding)
    and mis-measure the image of the whole circle (a point sorted after the flat covering it)."""
    triangles = [
        [[0.7985772407445816, 1.8055160455755968], [-0.43896804269319256, 0.4346922957158767]],
        [[1.5872020418501882, 0.541934427888489], [-0.564624832490052, 0.4476691420543222]],
    ]
    thirds = [
        [0.3107767758519966, -0.21525501724251445],
        [-0.0675991340950963, -0.6487946242607897],
    ]
    phis = np.random.default_rng(5).uniform(0, 2 * math.pi, 300)
    for (v0, v1), v2, k in zip(triangles, thirds, (1, 0), strict=True):
        poly = np.array([v0, v1, v2])
        centre = poly[k]
        plan = plan_pushes(poly, centre)
        assert plan.holds
        assert (
            _spread(_exact_plan(poly, plan, centre, phis), plan.period, plan.final_orientation)
            < 1e-8
        )
    rng = np.random.default_rng(51)
    for _ in range(10):
        poly = _random_polygon(rng)
        centre = poly[int(rng.integers(len(poly)))]
        plan = plan_pushes(poly, centre)
        assert plan.holds
        assert (
            _spread(_exact_plan(poly, plan, centre, phis), plan.period, plan.final_orientation)
            < 1e-8
        )


def test_orienting_plans_are_decisions_and_complete_is_deprecated() -> None:
    from mechmanip.results import Status

    plan = plan_pushes(RECT)
    assert plan.status is Status.FOUND and plan.holds and plan.decided
    assert plan.stats.solver == "goldberg" and plan.stats.iterations == len(plan.pusher_angles)
    assert plan.stats.status == "complete" and plan.stats.seconds > 0
    with pytest.warns(DeprecationWarning, match="complete"):
        assert plan.complete
