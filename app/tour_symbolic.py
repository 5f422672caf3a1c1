"""Book examples of the symbolic engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.app.tour_symbolic import unicycle_bracket
>>> unicycle_bracket().agrees
True
"""

from __future__ import annotations

import math

import sympy as sp

from mechmanip.app.tour import TourExample, TourResult
from mechmanip.lcp.routh import routh_impact
from mechmanip.symbolic.contact_dynamics import (
    sliding_rod,
    sliding_rod_consistency,
    standing_rod,
)
from mechmanip.symbolic.euler import SpinStatus, spin_stability
from mechmanip.symbolic.examples import kinematic_car, unicycle, unsteered_cart
from mechmanip.symbolic.impact import compression_line_expr, sticking_line_expr
from mechmanip.symbolic.inertia import cylinder
from mechmanip.symbolic.nonholonomic import (
    accessibility_rank,
    bracket_motion,
    frobenius_test,
    lie_bracket,
    pfaffian_vector_fields,
)

__all__ = [
    "EXAMPLES",
    "car_accessibility",
    "cart_is_holonomic",
    "cylinder_moments",
    "impact_example_1",
    "impact_example_2",
    "intermediate_axis",
    "sliding_rod_inconsistent",
    "standing_rod_indeterminate",
    "unicycle_bracket",
]


def unicycle_bracket() -> TourResult:
    """Eq. 2.20: the unicycle's bracket [g1, g2] and its parallel-parking motion.

    Examples
    --------
    >>> unicycle_bracket().computed.startswith("[g1, g2] = (-sin(theta), cos(theta), 0)")
    True
    """
    s = unicycle()
    t = s.q[2]
    g1, g2 = s.fields
    b = lie_bracket(g1, g2, s.q)
    ok = b == sp.Matrix([-sp.sin(t), sp.cos(t), 0])
    res = frobenius_test(s.fields, s.q)
    motion = bracket_motion(g1, g2, s.q, [0.0, 0.0, 0.0], 0.01)
    ok = ok and not res.holds and motion.relative_error < 0.05
    return TourResult(
        "unicycle: Lie bracket and holonomy",
        "section 2.5, eq. 2.14-2.20",
        f"[g1, g2] = ({', '.join(str(e) for e in b)}); nonholonomic: {not res.holds}; "
        f"f,g,-f,-g with eps = 0.01 moves {motion.displacement[1]:.3e} sideways",
        "[g1, g2] = (-sin(theta), cos(theta), 0), nonholonomic, eps^2 = 1e-4 sideways",
        bool(ok),
    )


def cart_is_holonomic() -> TourResult:
    """Eq. 2.10-2.13: the unsteered cart's distribution is involutive.

    Examples
    --------
    >>> cart_is_holonomic().agrees
    True
    """
    s = unsteered_cart()
    fields = pfaffian_vector_fields(s.constraints, s.q)
    res = frobenius_test(fields, s.q)
    return TourResult(
        "unsteered cart: holonomic",
        "section 2.5, eq. 2.10-2.13",
        f"{len(fields)} field(s) {[str(list(f)) for f in fields]}; holonomic: {res.holds}",
        "one field (cos theta, sin theta, 0); holonomic (leaves are lines)",
        res.holds and len(fields) == 1,
    )


def car_accessibility() -> TourResult:
    """Section 4.2: the kinematic car (x, y, theta, phi) has accessibility rank 4.

    Examples
    --------
    >>> car_accessibility().agrees
    True
    """
    s = kinematic_car()
    rank = accessibility_rank(s.fields, s.q)
    at0 = accessibility_rank(s.fields, s.q, at=[0, 0, 0, 0])
    return TourResult(
        "kinematic car: accessibility rank",
        "section 4.2",
        f"generic rank {rank}, rank at the origin {at0}",
        "4 (every configuration reachable)",
        rank == 4 and at0 == 4,
    )


def cylinder_moments() -> TourResult:
    """Eq. 8.93-8.95: the unit cylinder's principal moments about its centre of mass.

    Examples
    --------
    >>> cylinder_moments().agrees
    True
    """
    c = cylinder(1, 1)
    d = list(c.inertia.diagonal())
    ok = d == [sp.pi / 3, sp.pi / 3, sp.pi / 2] and c.inertia.is_diagonal()
    return TourResult(
        "uniform cylinder, density 1, height 1, radius 1",
        "section 8.6, eq. 8.81-8.95",
        f"Ixx, Iyy, Izz = {d[0]}, {d[1]}, {d[2]}",
        "pi/3, pi/3, pi/2",
        bool(ok),
    )


def intermediate_axis() -> TourResult:
    """Exercise 8.2: spin about the intermediate principal axis is unstable.

    Examples
    --------
    >>> intermediate_axis().agrees
    True
    """
    res = [spin_stability((1, 2, 3), k) for k in range(3)]
    statuses = [r.status for r in res]
    ok = statuses == [SpinStatus.NEUTRAL, SpinStatus.UNSTABLE, SpinStatus.NEUTRAL]
    return TourResult(
        "torque-free spin about principal axes, I = (1, 2, 3)",
        "section 8.7, exercise 8.2",
        ", ".join(
            f"axis {k + 1}: {r.status.value} (lambda^2 = {r.growth_squared})"
            for k, r in enumerate(res)
        ),
        "axes 1 and 3 neutral (linearised), axis 2 (intermediate) unstable",
        ok,
    )


def sliding_rod_inconsistent() -> TourResult:
    """Eq. 8.127: m = I = 1, l = 4, theta = 30 deg, friction angle 75 deg has no consistent mode.

    Examples
    --------
    >>> sliding_rod_inconsistent().agrees
    True
    """
    mu = sp.tan(sp.rad(75))
    factor = float(sliding_rod_consistency(1, 1, 4, sp.pi / 6, mu))
    modes = sliding_rod(1, 1, 4, sp.pi / 6, mu, 9.81)
    ok = factor < 0 and modes["s"].consistent is False and modes["l"].consistent is False
    return TourResult(
        "sliding rod: frictional inconsistency",
        "section 8.8, eq. 8.126-8.127",
        f"1/m + l^2 cos(t) cos(t+phi)/(I cos(phi)) = {factor:.4f}; "
        f"separation {modes['s'].consistent}, left sliding {modes['l'].consistent}",
        "negative: no contact mode is consistent",
        ok,
    )


def standing_rod_indeterminate() -> TourResult:
    """Figure 8.7: the motionless rod with sideways gravity has two consistent modes.

    Examples
    --------
    >>> standing_rod_indeterminate().agrees
    True
    """
    modes = standing_rod(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)
    verdict = {k: v.consistent for k, v in modes.items()}
    fn = float(modes["f"].force[1])
    ok = verdict == {"s": False, "l": True, "f": True}
    return TourResult(
        "rod at rest, gravity along -x: frictional indeterminacy",
        "section 8.8, eq. 8.128-8.134, figure 8.7 (m = I = 1, l = 4, 30 deg, mu = tan 75 deg)",
        f"separation {verdict['s']}, left sliding (zero force) {verdict['l']}, "
        f"fixed {verdict['f']} with fn = {fn:.4f}",
        "two solutions: skim down with no contact force, or pivot about the contact",
        ok,
    )


def impact_example_1() -> TourResult:
    """Section 9.2, example 1: sticking and compression lines, and the end at In = 1.5 Inc.

    Examples
    --------
    >>> impact_example_1().agrees
    True
    """
    It, In = sp.symbols("I_t I_n")
    s = sticking_line_expr(1, 1, (1, -2), (-1, -1))
    c = compression_line_expr(1, 1, (1, -2), (-1, -1))
    r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    ratio = float(r.impulse[1] / r.compression_impulse)
    ok = s == -1 + 5 * It + 2 * In and c == -1 + 2 * It + 2 * In and math.isclose(ratio, 1.5)
    modes = " -> ".join(f"{st.mode}/{st.phase}" for st in r.stages)
    return TourResult(
        "rigid body impact, example 1 (m = 1, rho = 1, r = (1, -2), c0 = (-1, -1))",
        "section 9.2, eq. 9.37-9.40",
        f"s-line {s} = 0, c-line {c} = 0; mu = 0.3, e = 0.5: {modes}, In/Inc = {ratio:g}",
        "-1 + 5 It + 2 In = 0, -1 + 2 It + 2 In = 0; left, right sliding; In = 1.5 Inc",
        bool(ok),
    )


def impact_example_2() -> TourResult:
    """Section 9.2, example 2: the sliding rod's tangential impact (figures 9.7-9.8).

    Examples
    --------
    >>> impact_example_2().agrees
    True
    """
    It, In = sp.symbols("I_t I_n")
    r, c0 = (-1, -4), (-1, 0)
    s = sticking_line_expr(1, 1, r, c0)
    c = compression_line_expr(1, 1, r, c0)
    res = routh_impact(1, 1, r, c0, 0.5, math.tan(math.radians(75)))
    modes = [(st.mode, st.phase) for st in res.stages]
    expected = [("l", "compression"), ("f", "compression"), ("f", "restitution")]
    ok = s == -1 + 17 * It - 4 * In and c == -4 * It + 2 * In and modes == expected
    shown = " -> ".join(f"{m}/{p}" for m, p in modes)
    return TourResult(
        "tangential impact of the sliding rod, example 2 (m = 1, rho = 1, r = (-1, -4))",
        "section 9.2, eq. 9.41-9.42, figure 9.8",
        f"s-line {s} = 0, c-line {c} = 0; {shown}",
        "-1 + 17 It - 4 In = 0, -4 It + 2 In = 0 (minus restored: the map is symmetric); "
        "left sliding, then along the sticking line through compression and restitution",
        bool(ok),
    )


EXAMPLES: list[TourExample] = [
    unicycle_bracket,
    cart_is_holonomic,
    car_accessibility,
    cylinder_moments,
    intermediate_axis,
    sliding_rod_inconsistent,
    standing_rod_indeterminate,
    impact_example_1,
    impact_example_2,
]
