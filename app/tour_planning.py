"""Book examples of chapters 4 and 7 (parts orienting, assembly) for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.app.tour_planning import square_and_triangle
>>> square_and_triangle().agrees
True
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from mechmanip.app.tour import TourExample, TourResult
from mechmanip.geometry import polygon_area
from mechmanip.planning.assembly import and_or_graph, egg_separable
from mechmanip.planning.cspace import (
    cspace_obstacle,
    free_components,
    place_polygon,
    two_link_cspace,
)
from mechmanip.planning.mobility import (
    POINT_WITHOUT_FRICTION,
    SOFT_FINGER,
    figure_4_7_hand,
    grasp_mobility,
)
from mechmanip.planning.orienting import (
    diameter_function,
    plan_pushes,
    plan_squeezes,
    push_function,
    radius_function,
    simulate_plan,
    squeeze_function,
)
from mechmanip.planning.search import (
    collision_checker,
    nonholonomic_planner,
    refrigerator_actions,
    refrigerator_feet,
    unicycle_actions,
    unicycle_constraint,
)
from mechmanip.planning.visibility import translating_polygon_path
from mechmanip.results import Status
from mechmanip.tolerances import (
    TOUR_ANGLE_OFFSET,
    TOUR_ATOL,
    TOUR_EXACT_ATOL,
    TOUR_SOLVER_ATOL,
    TOUR_SPREAD_ATOL,
    TOUR_ZERO_ATOL,
)

__all__ = [
    "EXAMPLES",
    "brost_triangle_squeeze",
    "egg_assembly_sequences",
    "peg_wedging_and_jamming",
    "rectangle_two_push_plan",
    "refrigerator_walk",
    "salisbury_three_fingers",
    "square_and_triangle",
    "square_pushed_about_a_vertex",
    "translating_square_path",
    "two_link_torus",
    "unicycle_never_slides",
]


def square_and_triangle() -> TourResult:
    """Exercise 4.1: C-obstacle of a unit triangle for a translating unit square (eq. 4.4).

    Examples
    --------
    >>> square_and_triangle().computed
    '6 vertices, area 3.299038'
    """
    square = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) / 2
    triangle = np.array([[0, 0], [1, 0], [0.5, math.sqrt(3) / 2]])
    co = cspace_obstacle(square, triangle)
    area = polygon_area(co)
    expected = 2 + 3 * math.sqrt(3) / 4  # |B| + |A| + perimeter-width term
    return TourResult(
        "translating square and triangle obstacle: CO_A(B)",
        "section 4.1, eq. 4.4; exercise 4.1",
        f"{len(co)} vertices, area {area:.6f}",
        f"hexagon (3 + 4 edges, two parallel merge), area 2 + 3 sqrt(3)/4 = {expected:.6f}",
        len(co) == 6 and math.isclose(area, expected, rel_tol=TOUR_EXACT_ATOL),
    )


def translating_square_path() -> TourResult:
    """Figure 4.3: a translating square's shortest path past a wall, via its C-obstacle.

    Examples
    --------
    >>> translating_square_path().agrees
    True
    """
    square = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    wall = [[2, -1], [3, -1], [3, 1], [2, 1]]
    r = translating_polygon_path(square, [wall], [0, 0], [5, 0.5])
    expected = math.hypot(1.5, 1.5) + 2 + math.hypot(1.5, 1.0)
    clear = all(
        shapely.Polygon(place_polygon(square, (1 - t) * a + t * b))
        .intersection(shapely.Polygon(wall))
        .area
        < TOUR_EXACT_ATOL
        for a, b in zip(r.path[:-1], r.path[1:], strict=True)
        for t in np.linspace(0, 1, 11)
    )
    return TourResult(
        "translating square past a wall: visibility graph on C-obstacles",
        "section 4.1, figures 4.1 and 4.3",
        f"length {r.length:.6f} through {len(r.path) - 2} C-obstacle vertices",
        f"length 1.5 sqrt(2) + 2 + sqrt(3.25) = {expected:.6f}, never overlapping the wall",
        r.holds and math.isclose(r.length, expected, rel_tol=TOUR_EXACT_ATOL) and clear,
    )


def two_link_torus() -> TourResult:
    """Figure 4.5 and exercise 4.6: components of a two-link arm's free space on the torus.

    Examples
    --------
    >>> two_link_torus().agrees
    True
    """
    far = 5.0
    walls = [
        [[-0.05, 0.2], [0.05, 0.2], [0.05, far], [-0.05, far]],
        [[-0.05, -far], [0.05, -far], [0.05, -0.2], [-0.05, -0.2]],
    ]
    g = two_link_cspace([1.0, 0.5], walls, (72, 24))
    torus, _ = free_components(g)
    return TourResult(
        "two-link arm between two walls: free components",
        "section 4.1, example 5, figure 4.5; exercise 4.6",
        f"{torus} components on the torus ({int(g.occupied.sum())} of {g.occupied.size} cells hit)",
        "2: the walls cut the theta1 circle twice; theta2 wraps freely",
        torus == 2,
    )


def unicycle_never_slides() -> TourResult:
    """Section 4.2: NHP plans a unicycle path around a wall with no sideways motion (eq. 2.9).

    Examples
    --------
    >>> unicycle_never_slides().agrees
    True
    """
    wall = [[1.5, -1.0], [2.0, -1.0], [2.0, 1.2], [1.5, 1.2]]
    collides = collision_checker([[0, 0]], [wall], clearance=0.15)
    r = nonholonomic_planner(
        [0, 0, 0],
        [3.5, 0, 0],
        unicycle_actions(),
        collides,
        dt=0.5,
        resolution=[0.25, 0.25, math.pi / 8],
        periods=[None, None, 2 * math.pi],
        weights=[1, 1, 0.3],
        goal_atol=0.3,
        max_iterations=20_000,
    )
    worst = max(
        (abs(unicycle_constraint(a, b - a)) for a, b in zip(r.path[:-1], r.path[1:], strict=True)),
        default=0.0,
    )
    return TourResult(
        "unicycle around a wall with NHP",
        "section 4.2 (NHP), section 2.5 eq. 2.9",
        f"{r.stats.status}: {len(r.actions)} actions, {r.switches} switches, "
        f"max |xdot sin - ydot cos| = {worst:.1e}",
        "a path of forward/reverse rolls and turns in place; sideways velocity 0",
        r.status is Status.FOUND and worst < TOUR_EXACT_ATOL,
    )


def refrigerator_walk() -> TourResult:
    """Exercises 2.4 and 4.9: walk a refrigerator into the corner by pivoting on its feet.

    Examples
    --------
    >>> refrigerator_walk().agrees
    True
    """
    body = np.array([[-0.5, -0.4], [0.5, -0.4], [0.5, 0.4], [-0.5, 0.4]])
    kitchen = [[0, 0], [6, 0], [6, 5], [0, 5]]
    goal = [0.55, 0.45, 0.0]
    r = nonholonomic_planner(
        [3.0, 2.5, 0.0],
        goal,
        refrigerator_actions(1.0, 0.8),
        collision_checker(body, workspace=kitchen),
        dt=math.radians(20),
        resolution=[0.1, 0.1, math.radians(10)],
        periods=[None, None, 2 * math.pi],
        weights=[1, 1, 0.5],
        goal_atol=0.15,
        switch_penalty=0.05,
        max_iterations=40_000,
    )
    feet = refrigerator_feet(1.0, 0.8)
    pivots = all(
        np.allclose(place_polygon([feet[int(n[4])]], a), place_polygon([feet[int(n[4])]], b))
        for a, b, n in zip(r.path[:-1], r.path[1:], r.actions, strict=True)
    )
    used = sorted({n[:5] for n in r.actions})
    return TourResult(
        "walking a refrigerator into the corner with NHP",
        "exercise 2.4; exercises 4.8-4.9",
        f"{r.stats.status}: {len(r.actions)} pivots of 20 deg on {', '.join(used)}, "
        f"{r.switches} switches",
        "a sequence of rotations about single feet, inside the walls",
        r.status is Status.FOUND and pivots and len(used) >= 2,
    )


def salisbury_three_fingers() -> TourResult:
    """Figure 4.7: three 3-joint fingers with frictional point contacts: M = 6, C = 6, C' = 0.

    Examples
    --------
    >>> salisbury_three_fingers().computed
    "M = 6, C = 6, C' = 0; frictionless C' = 3; soft C = 3"
    """
    m = grasp_mobility(figure_4_7_hand())
    frictionless = grasp_mobility(figure_4_7_hand(POINT_WITHOUT_FRICTION))
    soft = grasp_mobility(figure_4_7_hand(SOFT_FINGER))
    ok = (m.mobility, m.connectivity, m.connectivity_locked) == (6, 6, 0)
    return TourResult(
        "three-finger hand: Salisbury's mobility and connectivity",
        "section 4.3, figures 4.7-4.8; exercises 4.11-4.12",
        f"M = {m.mobility}, C = {m.connectivity}, C' = {m.connectivity_locked}; "
        f"frictionless C' = {frictionless.connectivity_locked}; soft C = {soft.connectivity}",
        "M = 6, C = 6, C' = 0 (the book); the other two fail Salisbury's criteria",
        ok and frictionless.connectivity_locked > 0 and soft.connectivity < 6,
    )


def _spread(phi: np.ndarray, period: float, target: float) -> float:
    r = np.mod(phi - target + period / 2, period) - period / 2
    return float(np.max(np.abs(r)))


#: Initial orientations for the plan checks, offset from exact unstable equilibria.
_PHIS = np.linspace(0.0, 2 * math.pi, 1440, endpoint=False) + TOUR_ANGLE_OFFSET * math.sqrt(2)


def rectangle_two_push_plan() -> TourResult:
    """Figures 7.22-7.25: the rectangle's push function and its two-push plan.

    Examples
    --------
    >>> rectangle_two_push_plan().agrees
    True
    """
    rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    p = push_function(rect)
    plan = plan_pushes(rect)
    # signed: the book turns the pusher counterclockwise (beta_2 = +pi/4)
    turn = math.remainder(float(plan.pusher_angles[1] - plan.pusher_angles[0]), 2 * math.pi)
    widest = float(np.max(p.step_widths))
    spread = _spread(simulate_plan(rect, plan, _PHIS), math.pi, plan.final_orientation)
    alpha = math.atan(0.5)
    ok = (
        len(plan.pusher_angles) == 2
        and math.isclose(turn, math.pi / 4, abs_tol=TOUR_EXACT_ATOL)
        and math.isclose(widest, math.pi - 2 * alpha, abs_tol=TOUR_EXACT_ATOL)
        and plan.period == math.pi
        and spread < TOUR_SPREAD_ATOL
    )
    return TourResult(
        "rectangle 4 x 2: push function and Goldberg plan",
        "section 7.4, figures 7.22-7.25",
        f"{p.stable.size} stable orientations, widest step {widest:.6f}; plan of "
        f"{len(plan.pusher_angles)} pushes turning {turn / math.pi:.4f} pi; 1440 simulated "
        f"starts end within {spread:.1e} of one orientation mod {plan.period / math.pi:g} pi",
        "push, rotate the pusher counterclockwise by pi/4, push: oriented up to the "
        "180-degree symmetry",
        ok,
    )


def brost_triangle_squeeze() -> TourResult:
    """Exercises 7.11 and 7.14: diameter and squeeze functions of the Brost triangle.

    The vertices (0, -4), (6, -4), (-6, 8) (signs restored so that the centroid
    is the origin, exercise 7.8; the same triangle as ``mechmanip.app.tour_convex``).

    Examples
    --------
    >>> brost_triangle_squeeze().agrees
    True
    """
    tri = [[0, -4], [6, -4], [-6, 8]]
    f = diameter_function(tri)
    t = np.linspace(0, math.pi, 200_001)
    values = f(t)
    sq = squeeze_function(tri)
    plan = plan_squeezes(tri)
    spread = _spread(simulate_plan(tri, plan, _PHIS), math.pi, plan.final_orientation)
    lo, hi = float(values.min()), float(values.max())
    ok = (
        math.isclose(lo, 3 * math.sqrt(2), abs_tol=TOUR_SPREAD_ATOL)
        and math.isclose(hi, 12 * math.sqrt(2), abs_tol=TOUR_SOLVER_ATOL)
        and sq.stable.size == 2
        and len(plan.pusher_angles) == 1
        and spread < TOUR_SPREAD_ATOL
    )
    return TourResult(
        "Brost triangle: diameter and squeeze functions",
        "exercises 7.8, 7.11, 7.14",
        f"diameter in [{lo:.6f}, {hi:.6f}]; {sq.stable.size // 2} stable squeeze per half-turn; "
        f"{len(plan.pusher_angles)} squeeze orients all 1440 starts (spread {spread:.1e})",
        "min = altitude 3 sqrt(2) onto the longest edge, max = 12 sqrt(2); the obtuse "
        "triangle settles only on its longest edge",
        ok,
    )


def square_pushed_about_a_vertex() -> TourResult:
    """Exercise 7.15: a square with its centre of friction at a vertex.

    The radius function is zero on the quarter-turn where the pusher touches
    the centre vertex: the part only translates (neutral equilibria). The
    interval planner still orients it, by sliding part of that quarter-turn
    into a step at each push.

    Examples
    --------
    >>> square_pushed_about_a_vertex().agrees
    True
    """
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    f = radius_function(square, [0, 0])
    flat = np.linspace(1.5 * math.pi + TOUR_ATOL, 2 * math.pi - TOUR_ATOL, 101)
    p = push_function(square, [0, 0])
    plan = plan_pushes(square, [0, 0])
    spread = _spread(
        simulate_plan(square, plan, _PHIS, [0, 0]), 2 * math.pi, plan.final_orientation
    )
    ok = (
        bool(np.all(np.abs(f(flat)) <= TOUR_ZERO_ATOL))
        and int(p.identity.sum()) == 1
        and plan.holds
    )
    ok = ok and spread < TOUR_SPREAD_ATOL
    return TourResult(
        "square pushed with its centre of friction at a vertex",
        "exercise 7.15",
        f"rad = 0 on [3pi/2, 2pi] (push = identity there); plan of {len(plan.pusher_angles)} "
        f"pushes orients all 1440 starts (spread {spread:.1e})",
        "a neutral quarter-turn; orientable (no symmetry), but not by the flat alone",
        ok,
    )


def peg_wedging_and_jamming() -> TourResult:
    """Section 7.5, figures 7.27-7.30: wedging, jamming and the remote centre of compliance.

    Examples
    --------
    >>> peg_wedging_and_jamming().agrees
    True
    """
    from mechmanip.convex.assembly import (
        analyse_peg,
        compliance_centre_jams,
        nguyen_wedged,
        peg_in_hole,
    )

    shallow = peg_in_hole(1.0, 1.02, 0.25, mu=0.3)  # l = 0.25 < mu d = 0.3
    deep = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    f = np.array([-0.5, -1.0])
    top = deep.tip + 3.0 * deep.axis
    w = [f[0], f[1], float(top[0] * f[1] - top[1] * f[0])]
    r_shallow = analyse_peg(shallow, [0.0, -1.0, 0.0])
    r_deep = analyse_peg(deep, w)
    top_jams, tip_jams = compliance_centre_jams(deep, f, [top, deep.tip]).tolist()
    ok = (
        r_shallow.wedged
        and nguyen_wedged(shallow)
        and not r_deep.wedged
        and r_deep.jammed
        and top_jams
        and not tip_jams
    )
    return TourResult(
        "peg in hole: wedged, jammed, and freed by a compliance centre at the tip",
        "section 7.5, figures 7.27-7.30",
        f"shallow (l = 0.25, mu d = 0.3): {r_shallow.status.name}; deep, force at the top: "
        f"{r_deep.status.name}; compliance centre at the top jams: {top_jams}, at the tip: "
        f"{tip_jams}",
        "wedging iff force closure (l < mu d and h < mu D); a force far up the peg jams; an RCC "
        "near the tip does not",
        ok,
    )


def egg_assembly_sequences() -> TourResult:
    """Figure 7.26: an and/or graph with just two two-handed ways to (un)scramble an egg.

    Examples
    --------
    >>> egg_assembly_sequences().computed
    "2 sequences: ('shell', ('white', 'yolk')); (('shell', 'white'), 'yolk')"
    """
    g = and_or_graph(["shell", "white", "yolk"], egg_separable)
    trees = list(g.sequences())
    return TourResult(
        "egg and/or graph: two-handed assembly sequences",
        "section 7.5, figure 7.26",
        f"{len(trees)} sequences: " + "; ".join(map(str, trees)),
        "just two",
        len(trees) == 2 == g.count_sequences(),
    )


EXAMPLES: list[TourExample] = [
    square_and_triangle,
    translating_square_path,
    two_link_torus,
    unicycle_never_slides,
    refrigerator_walk,
    salisbury_three_fingers,
    rectangle_two_push_plan,
    brost_triangle_squeeze,
    square_pushed_about_a_vertex,
    peg_wedging_and_jamming,
    egg_assembly_sequences,
]
