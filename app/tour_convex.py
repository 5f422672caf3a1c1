"""Book examples of the convex engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.app.tour_convex import square_and_pinwheel
>>> square_and_pinwheel().agrees
True
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.app.tour import TourExample, TourResult
from mechmanip.contact import Contact
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.examples import (
    beam_in_chasm,
    block_on_incline,
    pinwheel_fingers,
    pipe_clamp,
    square_fingers,
    triangle_grasp,
)
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.tolerances import TOUR_ATOL, TOUR_EXACT_ATOL, TOUR_SOLVER_ATOL

__all__ = [
    "EXAMPLES",
    "barbell_limit_surface",
    "beam_in_the_chasm",
    "block_on_the_incline",
    "brost_triangle_stable_pushing",
    "dinner_plate_section",
    "friction_measuring_pusher",
    "grasp_synthesis_on_a_polygon",
    "minimum_frictionless_fingers",
    "pipe_clamp_distance",
    "square_and_pinwheel",
    "square_grasp_quality",
    "triangle_with_friction",
]


def _word(holds: bool) -> str:
    return "closure" if holds else "no closure"


def square_and_pinwheel() -> TourResult:
    """Figure 5.8: four frictionless fingers on the square close it; the pinwheel does not.

    Examples
    --------
    >>> square_and_pinwheel().computed
    'square: closure (margin 1); pinwheel: no closure'
    """
    a, b = form_closure(square_fingers()), form_closure(pinwheel_fingers())
    return TourResult(
        "square with four frictionless fingers, and the pinwheel",
        "section 5.3, figure 5.8",
        f"square: {_word(a.holds)} (margin {a.margin:.3g}); pinwheel: {_word(b.holds)}",
        "square: closure; pinwheel (all moments of one sign): no closure",
        a.holds and not b.holds,
    )


def minimum_frictionless_fingers() -> TourResult:
    """Theorem 5.6: 3 frictionless fingers never close a planar body, 6 never a spatial one.

    Examples
    --------
    >>> minimum_frictionless_fingers().agrees
    True
    """
    rng = np.random.default_rng(5)
    closed = {2: 0, 3: 0}
    for dim, count in ((2, 3), (3, 6)):
        for _ in range(200):
            pts = rng.normal(size=(count, dim))
            fingers = [Contact.from_direction(p, -p + rng.normal(0, 0.3, dim)) for p in pts]
            closed[dim] += form_closure(fingers).holds
    cube = [  # seven frictionless fingers on the cube [-0.5, 0.5]^3 (found by search)
        Contact.frictionless(p, n)
        for p, n in [
            ([-0.5, 0.2, -0.1], [1, 0, 0]), ([0.5, 0.0, 0.0], [-1, 0, 0]),
            ([0.0, -0.5, -0.2], [0, 1, 0]), ([0.1, 0.5, 0.1], [0, -1, 0]),
            ([0.3, -0.1, -0.5], [0, 0, 1]), ([0.3, 0.2, 0.5], [0, 0, -1]),
            ([-0.5, -0.3, 0.1], [1, 0, 0]),
        ]
    ]  # fmt: skip
    seven = form_closure(cube).holds
    return TourResult(
        "minimum number of frictionless fingers",
        "section 5.3, theorem 5.6",
        f"3 planar fingers closed {closed[2]}/200 random grasps; 6 spatial closed "
        f"{closed[3]}/200; a 7-finger cube grasp: {_word(seven)}",
        "3 planar and 6 spatial frictionless fingers never close; 7 can",
        closed[2] == 0 and closed[3] == 0 and seven,
    )


def triangle_with_friction() -> TourResult:
    """Figure 6.10: a three-finger triangle grasp is in force closure only with friction.

    Examples
    --------
    >>> triangle_with_friction().agrees
    True
    """
    lo, hi = 0.0, 2.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if force_closure(triangle_grasp(mid)).holds else (mid, hi)
    frictionless = form_closure(triangle_grasp(0.0)).holds
    return TourResult(
        "triangle grasped by three fingers",
        "section 6.5, example 3, figure 6.10",
        f"mu = 0: {_word(frictionless)}; closure for mu > {hi:.4f}",
        "no closure without friction; closure with sufficient friction",
        not frictionless and 0.0 < hi < 1.0 and force_closure(triangle_grasp(1.0)).holds,
    )


def beam_in_the_chasm() -> TourResult:
    """Figure 6.9: with friction the wedged beam is in force closure and can hold its weight.

    Examples
    --------
    >>> beam_in_the_chasm().agrees
    True
    """
    beam = beam_in_chasm(0.3)
    closure = force_closure(beam).holds
    held = equilibrium(beam, [0.0, -1.0, 0.0]).holds
    smooth = force_closure(beam_in_chasm(0.0)).holds
    return TourResult(
        "beam wedged in a chasm",
        "section 6.5, example 2, figure 6.9",
        f"mu = 0.3: {_word(closure)}, weight balanced: {held}; mu = 0: {_word(smooth)}",
        "force closure with friction (so the weight can be balanced, though zero forces are "
        "also consistent); none without",
        closure and held and not smooth,
    )


def pipe_clamp_distance() -> TourResult:
    """Figure 6.5: the pipe clamp jams only when the force acts at least 4 from the pipe centre.

    Examples
    --------
    >>> pipe_clamp_distance().agrees
    True
    """
    lo, hi = 0.0, 20.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        contacts, load = pipe_clamp(mid)
        lo, hi = (lo, mid) if equilibrium(contacts, load).holds else (mid, hi)
    return TourResult(
        "pipe clamp: minimum distance of the applied force",
        "section 6.2, figure 6.5 (diameter 2, length 2, mu = 0.25)",
        f"equilibrium (jamming) from distance {hi:.6f}",
        "4 from the pipe centre",
        abs(hi - 4.0) < TOUR_SOLVER_ATOL,
    )


def block_on_the_incline() -> TourResult:
    """Eq. 6.9: a block on an incline stays iff ``tan(alpha) <= mu``.

    Examples
    --------
    >>> block_on_the_incline().agrees
    True
    """
    mu = 0.5
    lo, hi = 0.0, 1.5
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        feet, weight = block_on_incline(mid, mu)
        lo, hi = (mid, hi) if equilibrium(feet, weight).holds else (lo, mid)
    return TourResult(
        "block on an incline: angle of repose",
        "section 6.1, eq. 6.9",
        f"mu = 0.5 stays up to alpha = {math.degrees(lo):.6f} deg",
        f"atan(0.5) = {math.degrees(math.atan(mu)):.6f} deg",
        abs(lo - math.atan(mu)) < TOUR_SOLVER_ATOL,
    )


def square_grasp_quality() -> TourResult:
    """Ferrari-Canny epsilon of the square of figure 5.8: ``1/sqrt(5)`` in L1.

    The nearest facet of the generators' tetrahedron, e.g. through
    ``(0, 1, -1)``, ``(1, 0, 1)`` and ``(0, -1, -1)``, lies ``1/sqrt(5)`` from the
    origin.

    Examples
    --------
    >>> square_grasp_quality().agrees
    True
    """
    from mechmanip.convex.quality import ferrari_canny

    # the book's value is about the square's centre with unit length scale (the half side)
    eps = ferrari_canny(square_fingers(), norm="L1", length_scale=1.0).epsilon
    return TourResult(
        "grasp quality of the square's four fingers",
        "section 7.1 (Ferrari-Canny epsilon, L1), figure 5.8",
        f"epsilon = {eps:.9f}",
        f"1/sqrt(5) = {1 / math.sqrt(5):.9f} (by hand: the tetrahedron's nearest facet)",
        abs(eps - 1 / math.sqrt(5)) < TOUR_ATOL,
    )


def grasp_synthesis_on_a_polygon() -> TourResult:
    """The GRASP procedure leaves at most 2d = 6 fingers; any polygon admits closure.

    Examples
    --------
    >>> grasp_synthesis_on_a_polygon().agrees
    True
    """
    from mechmanip.convex.synthesis import (
        closure_exists_on_polygon,
        grasp_synthesis,
        polygon_boundary_contacts,
    )

    hexagon = [[math.cos(t), math.sin(t)] for t in np.linspace(0, 2 * math.pi, 7)[:-1]]
    candidates = polygon_boundary_contacts(hexagon, per_edge=5)
    grasp = grasp_synthesis(candidates)
    exists = closure_exists_on_polygon([[0, 0], [4, 0], [1, 3]])
    ok = grasp.holds and grasp.count <= 6 and exists.grasp is not None
    return TourResult(
        "GRASP: redundant fingers deleted from dense candidates",
        "section 7.1, theorems 7.2-7.3 (Steinitz: at most 2d fingers)",
        f"hexagon: {len(candidates)} candidates -> {grasp.count} fingers in closure; "
        f"triangle: closure exists with {len(exists.grasp or [])} frictionless fingers",
        "at most 6 fingers in the plane; every polygon admits frictionless closure",
        ok,
    )


def barbell_limit_surface() -> TourResult:
    """Figure 6.15 and exercise 6.7: the barbell's limit surface and four load sets.

    Examples
    --------
    >>> barbell_limit_surface().agrees
    True
    """
    from mechmanip.convex.limit_surface import (
        barbell,
        dissipated_power,
        frictional_load,
        limit_surface_facets,
        limit_surface_vertices,
    )

    bar = barbell(2.0, 1.0)  # supports (0, -1), (0, 1): LS_a in the plane n - fx = 0
    extremes = [dissipated_power(bar, e) for e in np.eye(3)]
    sets = [frictional_load(bar, q) for q in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1])]
    facet = sets[3]
    on_facet = all(facet.contains([1 + u, v, 1 - u]) for u, v in [(1, 0), (0, -1), (0.6, 0.8)])
    counts = (len(limit_surface_facets(bar)), len(limit_surface_vertices(bar)))
    x_bar = barbell(2.0, 1.0, axis="x")
    x_extremes = [dissipated_power(x_bar, e) for e in np.eye(3)]
    ok = (
        np.allclose(extremes, 2.0)
        and np.allclose(x_extremes, 2.0)
        and np.allclose(sets[0].load, [2, 0, 0])
        and np.allclose(sets[1].load, [0, 2, 0])
        and np.allclose(sets[2].load, [0, 0, 2])
        and not facet.unique
        and on_facet
        and counts == (4, 4)
    )
    return TourResult(
        "barbell limit surface (2 N over two supports, mu = 1)",
        "section 6.6, figure 6.15, exercise 6.7",
        "max |fx|, |fy|, |n| = "
        + ", ".join(f"{v:g}" for v in extremes)
        + f"; loads (2,0,0), (0,2,0), (0,0,2) for (a)-(c); (d) the facet "
        f"(1+u, v, 1-u), u^2+v^2 <= 1; {counts[0]} facets, {counts[1]} vertices",
        "max 2 on each axis; (d) rotates about a support: a flat elliptical facet; "
        "4 facets, 4 vertices",
        bool(ok),
    )


def dinner_plate_section() -> TourResult:
    """Exercise 6.8: the dinner plate's ring of support, mu = 0.25.

    Examples
    --------
    >>> dinner_plate_section().agrees
    True
    """
    from mechmanip.convex.limit_surface import frictional_load, ring_support

    plate = ring_support(1.0, 1.0, 0.25, nodes=512)
    fx = frictional_load(plate, [1.0, 0.0, 0.0]).load[0]
    n = frictional_load(plate, [0.0, 0.0, 1.0]).load[2]
    ratios = np.linspace(-4.0, 4.0, 33)
    section = np.array([frictional_load(plate, [r, 0.0, 1.0]).load for r in ratios])
    inside = bool(
        np.all(np.maximum(np.abs(section[:, 0]), np.abs(section[:, 2])) <= 0.25 + TOUR_EXACT_ATOL)
    )
    bulge = float(np.min(np.hypot(section[:, 0], section[:, 2])))
    return TourResult(
        "dinner plate: ring of support at radius 1, weight 1",
        "section 6.6, exercise 6.8",
        f"max fx = {fx:.6f} w, max n = {n:.6f} w; the fx-n section (vy = 0) lies in the "
        f"square of side 0.5, nearest the origin at {bulge:.4f} w",
        "max fx = mu w = 0.25 w (translation), max n = mu w r = 0.25 w (rotation about the centre)",
        abs(fx - 0.25) < TOUR_ATOL
        and abs(n - 0.25) < TOUR_ATOL
        and inside
        and bulge > 0.25 / math.sqrt(2),
    )


def _intermediate_edge(tri: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lengths = [float(np.linalg.norm(tri[(i + 1) % 3] - tri[i])) for i in range(3)]
    i = int(np.argsort(lengths)[1])
    a, b = tri[i], tri[(i + 1) % 3]
    e = b - a
    n = np.array([-e[1], e[0]]) / np.linalg.norm(e)
    if float((tri.mean(axis=0) - a) @ n) < 0:
        n = -n
    return np.array([a, b]), n


def brost_triangle_stable_pushing() -> TourResult:
    """Exercise 7.8: stable pushing of the Brost triangle on its intermediate edge.

    The extracted vertices ``(0, 4), (6, 4), (6, 8)`` lost their minus signs;
    the book puts the centre of friction at the origin, which fixes them (up
    to reflection) as ``(0, -4), (6, -4), (-6, 8)``. Pusher friction 0.5.

    Examples
    --------
    >>> brost_triangle_stable_pushing().agrees
    True
    """
    from mechmanip.convex.limit_surface import point_supports
    from mechmanip.convex.pushing import (
        PusherContact,
        minimum_power_motion,
        stable_pushing_region,
    )
    from mechmanip.planar import OrientedPoint, twist_from_center

    tri = np.array([[0.0, -4.0], [6.0, -4.0], [-6.0, 8.0]])
    seg, normal = _intermediate_edge(tri)
    region = stable_pushing_region(seg, normal, 0.5, tri)
    straight = OrientedPoint(np.array([-normal[1], normal[0], 0.0]))
    t = float((-seg[0]) @ (seg[1] - seg[0]) / ((seg[1] - seg[0]) @ (seg[1] - seg[0])))
    rng = np.random.default_rng(0)
    stable = 0
    centres = region.sample(20, seed=1)
    edges = np.roll(tri, -1, axis=0) - tri
    cross = edges[:, 0] * -tri[:, 1] - edges[:, 1] * -tri[:, 0]
    inradius = float(np.min(np.abs(cross) / np.linalg.norm(edges, axis=1)))
    for centre in centres:  # random supports in the triangle, centroid at the origin
        pts = rng.dirichlet(np.ones(3), size=6) @ tri
        wts = rng.uniform(0.1, 1.0, 6)
        g = wts @ pts
        # one compensating support within half the inradius keeps the centroid at 0
        w_last = max(1.0, float(np.linalg.norm(g)) / (0.5 * inradius))
        supp = point_supports(np.vstack([pts, -g / w_last]), np.append(wts, w_last), 0.6)
        qp = twist_from_center(centre)
        cts = [
            PusherContact(p, normal, np.array([qp[0] - qp[2] * p[1], qp[1] + qp[2] * p[0]]))
            for p in seg
        ]
        stable += minimum_power_motion(supp, cts, 0.5).modes == "ff"
    signs = sorted({s for s, _ in region.pieces})
    return TourResult(
        "Brost triangle pushed on its intermediate edge",
        "section 7.3, exercise 7.8, figure 7.19",
        f"edge {seg[0].tolist()}-{seg[1].tolist()}: {len(region.pieces)} regions of centres "
        f"(senses {signs}), straight push along the normal stable: "
        f"{region.contains(straight)}; {stable}/{len(centres)} sampled centres kept the edge "
        "contact (random supports)",
        "non-empty, includes the straight push through the centre of friction and turns both ways",
        bool(
            not region.is_empty
            and 0.0 < t < 1.0
            and region.contains(straight)
            and signs == [-1, 1]
            and stable == len(centres)
        ),
    )


def friction_measuring_pusher() -> TourResult:
    """Figure 7.33 and exercise 7.4: pushing measures the pusher-slider friction angle.

    A disc with a ring of support is pushed by a face inclined 60 degrees to
    its motion, so it slips; the angle between the disc centre's velocity and
    the contact normal is the friction angle, whatever the support friction.

    Examples
    --------
    >>> friction_measuring_pusher().agrees
    True
    """
    from mechmanip.convex.limit_surface import ring_support
    from mechmanip.convex.pushing import PusherContact, minimum_power_motion

    mu_c = 0.35
    normal = np.array([math.sin(math.radians(60)), math.cos(math.radians(60))])
    angles = []
    for mu_s in (0.2, 0.5, 1.0):
        disc = ring_support(0.5, 1.0, mu_s, nodes=128)
        m = minimum_power_motion(
            disc, [PusherContact(-0.5 * normal, normal, np.array([0.0, 1.0]))], mu_c
        )
        v = m.twist[:2]
        angles.append(math.degrees(math.acos(float(v @ normal) / float(np.linalg.norm(v)))))
    expected = math.degrees(math.atan(mu_c))
    return TourResult(
        "friction-measuring pusher",
        "section 7.2, figure 7.33, exercise 7.4",
        "slider motion vs contact normal: "
        + ", ".join(f"{a:.4f}" for a in angles)
        + " deg for support friction 0.2, 0.5, 1",
        f"atan(0.35) = {expected:.4f} deg, independent of the support friction",
        all(abs(a - expected) < 1e-3 for a in angles),
    )


def mobile_robot_stable_pushing_plan() -> TourResult:
    """Figure 7.20: NHP plans stable pushes of a box by a mobile robot around an obstacle.

    The 4 x 2 box of figure 7.19 (pusher friction 0.5) is held on its long
    edge by a robot whose rear axle is 1.5 behind the edge; the centres are
    cut to the axle and, as in the book, the actions are "the sharpest
    turning radius to the left, the sharpest turning radius to the right,
    and straight". The plan is executed by the quasistatic simulator (line
    pusher, minimum-power motion) on a random support distribution with the
    centre of friction at the box's centre.

    Examples
    --------
    >>> mobile_robot_stable_pushing_plan().agrees
    True
    """
    from mechmanip.convex.limit_surface import point_supports
    from mechmanip.convex.pushing import simulate_pushing
    from mechmanip.planning.push_planning import plan_stable_pushes

    box = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
    block = np.array([[-3.0, 16.0], [5.0, 16.0], [5.0, 20.0], [-3.0, 20.0]])
    goal = np.array([0.0, 32.0, 0.0])
    plan = plan_stable_pushes(
        box,
        0,
        0.5,
        box,
        [0.0, 0.0, 0.0],
        goal,
        [block],
        count=1,
        axle=[[0.0, -2.5], [1.0, 0.0]],
        dt=1.5,
        resolution=[0.75, 0.75, math.pi / 12],
    )
    if not plan.holds:
        return TourResult(
            "mobile robot pushing plan",
            "section 7.3, figure 7.20",
            plan.status.name,
            "a stable collision-free pushing path to the goal",
            False,
        )
    rng = np.random.default_rng(7)
    pts = rng.uniform([-2.0, -1.0], [2.0, 1.0], size=(5, 2))
    wts = rng.uniform(0.1, 1.0, 5)
    support = point_supports(np.vstack([pts, -pts]), np.concatenate([wts, wts]), 0.6)
    poses = plan.sample(3)
    pusher = plan.sample_pusher(3)
    traj = simulate_pushing(
        box, support, pusher, 0.5, pusher=[[-2.0, 0.0], [2.0, 0.0]], slider_pose=poses[0]
    )
    err = traj.slider_poses - poses
    err[:, 2] = np.remainder(err[:, 2] + math.pi, 2 * math.pi) - math.pi
    dev = float(np.abs(err).max())
    used = sorted({a.name for a, _ in plan.segments})
    radius = min(a.turning_radius for a, _ in plan.segments)
    miss = float(np.linalg.norm(plan.path[-1][:2] - goal[:2]))
    return TourResult(
        "mobile robot pushing plan",
        "section 7.3, figure 7.20",
        f"found with actions {used} (sharpest radius {radius:.3f}), {len(plan.segments)} "
        f"segments, clearance {plan.clearance:.3f}, ends {miss:.3f} from the goal; simulated "
        f"modes {sorted(set(traj.modes))}, deviation from the plan {dev:.1e}",
        "a collision-free path of stable pushes to the goal: the box stays fixed on the pusher",
        bool(
            set(traj.modes) == {"ff"}
            and dev < TOUR_SOLVER_ATOL
            and plan.clearance > 0
            and len(used) >= 2
        ),
    )


EXAMPLES: list[TourExample] = [
    square_and_pinwheel,
    minimum_frictionless_fingers,
    block_on_the_incline,
    pipe_clamp_distance,
    beam_in_the_chasm,
    triangle_with_friction,
    square_grasp_quality,
    grasp_synthesis_on_a_polygon,
    barbell_limit_surface,
    dinner_plate_section,
    brost_triangle_stable_pushing,
    friction_measuring_pusher,
    mobile_robot_stable_pushing_plan,
]
