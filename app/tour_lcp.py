"""Book and physics examples of the LCP engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.app.tour_lcp import sliding_block_on_incline
>>> sliding_block_on_incline().agrees
True
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.app.tour import TourExample, TourResult
from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.lcp.complementarity import all_lcp_solutions, lemke
from mechmanip.lcp.dynamics import HalfSpace, Simulator
from mechmanip.lcp.modes import (
    contact_mode_arrangement,
    mode_dynamics,
    mode_wrench_cone,
)
from mechmanip.lcp.tray import (
    allen_wrench,
    simulate_tilt,
    tilt_mode_map,
    tilt_plan,
    tray_body,
    tray_contacts,
)
from mechmanip.results import Status
from mechmanip.tolerances import TOUR_ATOL, TOUR_SOLVER_ATOL, TOUR_TIME_STEP

__all__ = [
    "EXAMPLES",
    "allen_wrench_contact_modes",
    "ball_bounce_height",
    "box_bounce_height",
    "lemke_nonunique_lcp",
    "rsrs_not_by_tilting",
    "sliding_block_on_incline",
    "sliding_box_stopping_distance",
    "sliding_rod_inconsistency",
    "standing_rod_indeterminacy",
    "tray_tilt_plan",
    "tray_tilting_corner_modes",
]

G = 9.81


def lemke_nonunique_lcp() -> TourResult:
    """An LCP with three solutions: Lemke finds one, enumeration finds all.

    Examples
    --------
    >>> lemke_nonunique_lcp().agrees
    True
    """
    m = np.array([[1.0, 2.0], [2.0, 1.0]])
    q = np.array([-1.0, -1.0])
    r = lemke(m, q)
    sols = all_lcp_solutions(m, q)
    ok = r.holds and len(sols) == 3 and any(np.allclose(r.z, s) for s in sols)
    return TourResult(
        "LCP with M = [[1, 2], [2, 1]], q = (-1, -1)",
        "section 5.10 (LCP formulations); non-uniqueness as in Painleve's problems",
        f"Lemke: z = ({r.z[0]:.4f}, {r.z[1]:.4f}) after {r.stats.iterations} pivots; "
        f"{len(sols)} solutions by enumeration",
        "three solutions: (1, 0), (0, 1), (1/3, 1/3)",
        ok,
    )


def sliding_block_on_incline() -> TourResult:
    """A block on a slope steeper than its friction angle accelerates at g (sin a - mu cos a).

    Examples
    --------
    >>> sliding_block_on_incline().agrees
    True
    """
    a, mu, t = 0.5, 0.3, 0.5
    block = RigidBody.planar_box(0.2, 0.1, mass=1.0)
    slope = HalfSpace([-math.sin(a), math.cos(a)], 0.0, mu=mu)
    sim = Simulator([block], [slope], h=0.005, gravity=[0.0, -G])
    sim.place(0, [0.0, 0.05 / math.cos(a), a])
    run = sim.run(t)
    accel = float(np.hypot(*run.velocities[-1, 0, :2])) / t
    exact = G * (math.sin(a) - mu * math.cos(a))
    return TourResult(
        "block sliding down an incline (Stewart-Trinkle time stepping)",
        "section 6.1; alpha = 0.5 rad, mu = 0.3",
        f"acceleration {accel:.6f} m/s^2",
        f"g (sin a - mu cos a) = {exact:.6f} m/s^2",
        abs(accel - exact) < TOUR_SOLVER_ATOL * exact,
    )


def sliding_box_stopping_distance() -> TourResult:
    """A box sliding at v on a plane stops after v^2 / (2 mu g).

    Examples
    --------
    >>> sliding_box_stopping_distance().agrees
    True
    """
    mu, v0 = 0.4, 2.0
    box = RigidBody.planar_box(0.2, 0.1, mass=1.0)
    sim = Simulator([box], [HalfSpace([0.0, 1.0], 0.0, mu=mu)], h=0.001, gravity=[0.0, -G])
    sim.place(0, [0.0, 0.05, 0.0], [v0, 0.0, 0.0])
    run = sim.run(0.8)
    distance = float(run.poses[-1, 0, 0])
    exact = v0 * v0 / (2 * mu * G)
    return TourResult(
        "box sliding to rest (Stewart-Trinkle, h = 1 ms)",
        "Coulomb friction, v = 2 m/s, mu = 0.4",
        f"stopped after {distance:.4f} m",
        f"v^2 / (2 mu g) = {exact:.4f} m (to first order in h)",
        abs(distance - exact) < 5e-3 * exact,
    )


def ball_bounce_height() -> TourResult:
    """A ball dropped with Newton restitution e rebounds to e^2 of its height.

    Examples
    --------
    >>> ball_bounce_height().agrees
    True
    """
    e, h0 = 0.7, 1.0
    ball = RigidBody.disc(0.1, mass=1.0)
    sim = Simulator(
        [ball], [HalfSpace([0.0, 1.0], 0.0, restitution=e)], h=TOUR_TIME_STEP, gravity=[0, -G]
    )
    sim.place(0, [0.0, h0 + 0.1, 0.0])
    run = sim.run(1.2)
    after = run.poses[run.times > math.sqrt(2 * h0 / G) + 0.01, 0, 1] - 0.1
    ratio = float(after.max()) / h0
    return TourResult(
        "ball bouncing with restitution e = 0.7",
        "section 9.1 (Newton restitution)",
        f"rebound height ratio {ratio:.4f}",
        f"e^2 = {e * e:.4f}",
        abs(ratio - e * e) < 0.02 * e * e,
    )


def box_bounce_height() -> TourResult:
    """A box dropped flat with restitution e = 0.5 (four corners hitting at once, the
    Stewart-Trinkle LCP that used to fail mid-run) rebounds to e^2 of its height.

    Examples
    --------
    >>> box_bounce_height().agrees
    True
    """
    e, h0 = 0.5, 0.5
    box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0, mu=0.5)
    floor = HalfSpace([0.0, 0.0, 1.0], 0.0, mu=0.5, restitution=e)
    sim = Simulator([box], [floor], h=10 * TOUR_TIME_STEP, gravity=[0, 0, -G])
    sim.place(0, [0.0, 0.0, h0 + 0.05, 0.0, 0.0, 0.0])
    run = sim.run(1.0, record_steps=True)
    after = run.poses[run.times > math.sqrt(2 * h0 / G) + 0.02, 0, 2] - 0.05
    ratio = float(after.max()) / h0
    answered = {s.stats.solver for s in run.steps if s.stats.solver != "free"}
    return TourResult(
        "box (4 corners) dropped flat with restitution e = 0.5",
        "section 9.1 (Newton restitution), Stewart-Trinkle time stepping",
        f"rebound height ratio {ratio:.4f}; steps answered by {sorted(answered)}",
        f"e^2 = {e * e:.4f}",
        abs(ratio - e * e) < 0.02 * e * e,
    )


def _rod(theta: float, mu: float) -> RigidBody:
    end = [-4.0 * math.cos(theta), -4.0 * math.sin(theta)]
    return RigidBody(1.0, 1.0, contacts=[Contact(end, [0.0, 1.0], mu=mu)])


def sliding_rod_inconsistency() -> TourResult:
    """The sliding rod has no consistent contact mode (figure 8.6, eq. 8.127).

    Examples
    --------
    >>> sliding_rod_inconsistency().agrees
    True
    """
    t, mu = math.radians(30), math.tan(math.radians(75))
    r = mode_dynamics(_rod(t, mu), [0.0, -G, 0.0], velocity=[-1.0, 0.0, 0.0])
    return TourResult(
        "sliding rod: Painleve inconsistency",
        "section 8.8, eq. 8.127; m = I = 1, l = 4, theta = 30 deg, friction angle 75 deg",
        f"{r.status.value}: consistent modes {list(r.modes)} of candidates {list(r.candidates)}",
        "no contact mode works (inconsistent)",
        r.status is Status.INCONSISTENT,
    )


def standing_rod_indeterminacy() -> TourResult:
    """The motionless rod with gravity along -x can skim down or pivot (figure 8.7).

    Examples
    --------
    >>> standing_rod_indeterminacy().agrees
    True
    """
    t, mu = math.radians(30), math.tan(math.radians(75))
    r = mode_dynamics(_rod(t, mu), [-G, 0.0, 0.0])
    fn = G * 16.0 * math.sin(t) * math.cos(t) / (1.0 + 16.0)  # g m^2 l^2 sin cos / (I + m l^2)
    fixed = [s for s in r.solutions if s.mode == "f"]
    ok = r.status is Status.INDETERMINATE and r.modes == ("f", "l") and bool(fixed)
    ok = ok and abs(float(fixed[0].contact_forces[0, 1]) - fn) < TOUR_ATOL * fn
    return TourResult(
        "standing rod: frictional indeterminacy",
        "section 8.8, figure 8.7, eq. 8.128-8.134 (same rod, gravity along -x)",
        f"{r.status.value}: modes {list(r.modes)}; fixed-mode normal force "
        f"{float(fixed[0].contact_forces[0, 1]) if fixed else float('nan'):.6f}",
        f"left sliding with no force, or fixed with fn = {fn:.6f}",
        ok,
    )


#: The modes written in the cells of figure 8.8.
FIGURE_8_8 = (
    "fsss", "llss", "lsss", "rsrs", "rsss", "slsl", "slss", "ssrr", "ssrs", "sssf", "sssl",
    "sssr", "ssss",
)  # fmt: skip


def allen_wrench_contact_modes() -> TourResult:
    """Reuleaux's method for contact modes: the allen wrench in the corner (figure 8.8).

    Examples
    --------
    >>> allen_wrench_contact_modes().agrees
    True
    """
    arr = contact_mode_arrangement(tray_contacts(allen_wrench(), "corner"))
    return TourResult(
        "allen wrench in the corner: kinematically feasible contact modes",
        "section 8.10, figure 8.8 (contacts numbered counter-clockwise from the left wall's top)",
        f"{len(arr.modes)} modes: {' '.join(arr.modes)}",
        f"{len(FIGURE_8_8)} modes: {' '.join(FIGURE_8_8)}",
        arr.modes == FIGURE_8_8,
    )


def rsrs_not_by_tilting() -> TourResult:
    """Mode rsrs needs applied wrenches whose force duals form a finite triangle (figure 8.9).

    Examples
    --------
    >>> rsrs_not_by_tilting().agrees
    True
    """
    w = allen_wrench()
    cone = mode_wrench_cone(tray_body(w, "corner"), "rsrs")
    moments = cone.about_com()[:, 2]
    tilt = tilt_mode_map(w, "corner").modes
    ok = cone.generators.shape[0] == 3 and bool(np.all(moments > 0)) and "rsrs" not in tilt
    return TourResult(
        "allen wrench mode rsrs: force-dual triangle",
        "sections 8.10 and 10.1, figure 8.9",
        f"{cone.generators.shape[0]} force duals, all on the + sheet: {bool(np.all(moments > 0))}; "
        f"rsrs produced by tilting: {'rsrs' in tilt}",
        "a triangle that misses the line at infinity: no tilt produces rsrs",
        ok,
    )


def tray_tilting_corner_modes() -> TourResult:
    """Only ssrr, llss, ssss and ffff can be produced by tilting the tray (figure 10.3).

    Examples
    --------
    >>> tray_tilting_corner_modes().agrees
    True
    """
    m = tilt_mode_map(allen_wrench(), "corner")
    return TourResult(
        "tray tilting: modes of the wrench in the corner",
        "section 10.1, figure 10.3",
        " ".join(m.modes),
        "ffff llss ssrr ssss",
        m.modes == ("ffff", "llss", "ssrr", "ssss"),
    )


def tray_tilt_plan() -> TourResult:
    """A tilt range that brings the wrench into the corner from either start (figure 10.4).

    Examples
    --------
    >>> tray_tilt_plan().agrees
    True
    """
    w = allen_wrench()
    plan = tilt_plan(w)
    runs = [simulate_tilt(w, start, plan.direction) for start in ("corner", "wall")]
    lo, hi = math.degrees(plan.start), math.degrees(plan.start + plan.width)
    return TourResult(
        "tray tilting plan, verified by Stewart-Trinkle simulation",
        "section 10.1, figure 10.4 (combined map); tilt 0.2 rad, wrench 5 cm from the corner",
        f"tilt directions ({lo:.2f}, {hi:.2f}) deg; at {math.degrees(plan.direction):.2f} deg "
        f"in the corner from corner / wall: {runs[0].in_corner} / {runs[1].in_corner}",
        "a range of tilt angles that reaches the corner from both starts",
        plan.width > 0 and all(r.in_corner for r in runs),
    )


EXAMPLES: list[TourExample] = [
    lemke_nonunique_lcp,
    sliding_block_on_incline,
    sliding_box_stopping_distance,
    ball_bounce_height,
    box_bounce_height,
    sliding_rod_inconsistency,
    standing_rod_indeterminacy,
    allen_wrench_contact_modes,
    rsrs_not_by_tilting,
    tray_tilting_corner_modes,
    tray_tilt_plan,
]
