"""Book examples of chapters 9-10 computed by the numeric impact engine, for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.app.tour_impact import EXAMPLES
>>> all(example().agrees for example in EXAMPLES)
True
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.app.tour import TourExample, TourResult
from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
from mechmanip.lcp.routh import (
    body_impact,
    contact_impulse_matrix,
    particle_impact,
    particle_impact_naive_coulomb,
    routh_impact,
)
from mechmanip.results import Status
from mechmanip.tolerances import TOUR_EXACT_ATOL

__all__ = [
    "EXAMPLES",
    "exercise_9_1_spinning_rectangle",
    "exercise_9_2_larger_gyration",
    "exercise_9_3_least_sticking_friction",
    "mirror_law_juggle",
    "newton_gains_energy",
    "particle_bad_and_staged_models",
    "routh_example_1",
    "routh_example_2",
]

_EX1 = (1.0, 1.0, (1.0, -2.0), (-1.0, -1.0))


def _affine(c: float, a: float, b: float) -> str:
    text = f"{c:g}" if c != 0 else ""
    for coef, name in ((a, "It"), (b, "In")):
        if coef == 0:
            continue
        sign = "-" if coef < 0 else "+"
        text += (
            f" {sign} {abs(coef):g} {name}"
            if text
            else f"{'-' if coef < 0 else ''}{abs(coef):g} {name}"
        )
    return text or "0"


def _lines(K: np.ndarray, c0: tuple[float, float]) -> str:
    s = _affine(c0[0], float(K[0, 0]), float(K[0, 1]))
    c = _affine(c0[1], float(K[0, 1]), float(K[1, 1]))
    return f"s-line {s} = 0, c-line {c} = 0"


def particle_bad_and_staged_models() -> TourResult:
    """Section 9.1, figures 9.1 and 9.3: It = mu In gains energy; Routh's stages do not.

    Examples
    --------
    >>> particle_bad_and_staged_models().agrees
    True
    """
    v0 = (-1e-3, -1.0)
    bad = particle_impact_naive_coulomb(1.0, v0, 0.0, 3.0)
    good = particle_impact(1.0, v0, 0.0, 3.0)
    ok = (
        np.allclose(bad.velocity, [3.0 - 1e-3, 0.0])
        and bad.energy_change > 0
        and good.modes == "lf"
        and np.allclose(good.velocity, 0.0, atol=TOUR_EXACT_ATOL)
        and good.energy_change < 0
    )
    return TourResult(
        "particle, e = 0, mu = 3, v0 = (-eps, -1): naive Coulomb vs Routh",
        "section 9.1, eq. 9.20-9.25, figure 9.3",
        f"naive v1 = ({bad.velocity[0]:.3f}, {bad.velocity[1]:g}), dT = {bad.energy_change:+.3f}; "
        f"staged modes {good.modes}, v1 = ({good.velocity[0]:.3g}, {good.velocity[1]:.3g}), "
        f"dT = {good.energy_change:+.3f}",
        "naive: v1t = 3 (energy gained); staged: left sliding, then fixed, comes to rest",
        bool(ok),
    )


def routh_example_1() -> TourResult:
    """Section 9.2, example 1 (figure 9.6): reverse sliding, the impact ends at In = 1.5 Inc.

    Examples
    --------
    >>> routh_example_1().agrees
    True
    """
    K = contact_impulse_matrix(*_EX1[:3])
    r = routh_impact(*_EX1, 0.5, 0.3)
    ratio = r.impulse[1] / r.compression_impulse
    ok = (
        K.tolist() == [[5.0, 2.0], [2.0, 2.0]]
        and [s.label for s in r.stages] == ["l/compression", "r/compression", "r/restitution"]
        and math.isclose(ratio, 1.5, rel_tol=TOUR_EXACT_ATOL)
    )
    return TourResult(
        "rigid rectangle, m = 1, rho = 1, r = (1, -2), c0 = (-1, -1), e = 1/2 (numeric Routh)",
        "section 9.2, example 1, eq. 9.39-9.40, figure 9.6",
        f"{_lines(K, _EX1[3])}; mu = 0.3: {' -> '.join(s.label for s in r.stages)}, "
        f"In/Inc = {ratio:g}",
        "-1 + 5 It + 2 In = 0, -1 + 2 It + 2 In = 0; left sliding, right sliding (compression), "
        "right sliding (restitution); In = 1.5 Inc",
        bool(ok),
    )


def exercise_9_3_least_sticking_friction() -> TourResult:
    """Exercise 9.3: the least mu that stops without reversing the sliding of example 1 is 2/5.

    Found by bisection on the mode sequence returned by Routh's method, and
    compared with the slope ``-K_tn/K_tt = -2/5`` of the sticking line.

    Examples
    --------
    >>> exercise_9_3_least_sticking_friction().agrees
    True
    """
    lo, hi = 0.0, 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if routh_impact(*_EX1, 0.5, mid).reverses:
            lo = mid
        else:
            hi = mid
    slope = routh_impact(*_EX1, 0.5, 0.3).sticking_slope
    stuck = routh_impact(*_EX1, 0.5, 0.4)
    ok = (
        math.isclose(hi, 0.4, abs_tol=TOUR_EXACT_ATOL)
        and math.isclose(slope, -0.4)
        and stuck.modes == "lf"
    )
    return TourResult(
        "least friction that sticks example 1 (bisection on Routh's modes)",
        "exercise 9.3; section 9.2 (sticking line slope)",
        f"mu* = {hi:.12f}; sticking-line slope dIt/dIn = {slope:g}; at mu = 0.4: "
        f"modes {stuck.modes}, P = ({stuck.impulse[0]:g}, {stuck.impulse[1]:g})",
        "mu = 0.4 (slope -2/5): reversal below, sticking at and above",
        bool(ok),
    )


def exercise_9_1_spinning_rectangle() -> TourResult:
    """Exercise 9.1: example 1 with omega = 1 rad/s is a tangential contact.

    ``c0 = (-1, -1) + omega (2, 1) = (1, 0)``: right sliding along the edge
    ``(-mu, 1)`` changes ``cn`` at ``2 - 2 mu`` per unit ``In``, so the contact
    separates (no impact) for ``mu < 1`` and has a tangential impact above.

    Examples
    --------
    >>> exercise_9_1_spinning_rectangle().agrees
    True
    """
    b = body_impact(1, 1, (1, -2), (-1, -1), 1.0, 0.5, 0.5)
    c0 = tuple(float(x) for x in b.contact.initial_velocity)
    K = b.contact.matrix
    hi = routh_impact(1, 1, (1, -2), (1.0, 0.0), 0.5, 1.5)
    ok = (
        np.allclose(c0, [1.0, 0.0])
        and b.contact.status is Status.GRAZING
        and routh_impact(1, 1, (1, -2), (1.0, 0.0), 0.5, 0.999).status is Status.GRAZING
        and hi.status is Status.IMPACT
        and hi.modes == "rf"
    )
    return TourResult(
        "example 1 with initial angular velocity 1 rad/s (counter-clockwise)",
        "exercise 9.1 (answer derived: c0 = (1, 0))",
        f"c0 = ({c0[0]:g}, {c0[1]:g}); {_lines(K, (c0[0], c0[1]))}; mu = 0.5: "
        f"{b.contact.status.name.lower()}; mu = 1.5: tangential impact {hi.modes}, "
        f"P = ({hi.impulse[0]:.4g}, {hi.impulse[1]:.4g})",
        "s-line 1 + 5 It + 2 In = 0, c-line 2 It + 2 In = 0 through the origin; "
        "no impact for mu < 1, a tangential impact for mu > 1",
        bool(ok),
    )


def exercise_9_2_larger_gyration() -> TourResult:
    """Exercise 9.2: example 1 with radius of gyration 2.

    ``K = [[2, 1/2], [1/2, 5/4]]``; the sticking slope is ``-1/4``. With
    ``mu = 1/2`` the left-sliding edge ``(1/2, 1)`` meets both lines at once at
    ``P = (1/3, 2/3)``; sticking then carries it to ``In = 1.5 Inc = 1``,
    ``P = (1/4, 1)`` (worked by hand). Below ``mu = 1/4`` the sliding reverses
    if it stops before the impact ends, ``1/(2 mu + 1/2) <= 1.5/(mu/2 + 5/4)``,
    that is for ``mu >= 1/5``; below that it slides left throughout.

    Examples
    --------
    >>> exercise_9_2_larger_gyration().agrees
    True
    """
    K = contact_impulse_matrix(1, 2, (1, -2))
    r = routh_impact(1, 2, (1, -2), (-1, -1), 0.5, 0.5)
    slide = routh_impact(1, 2, (1, -2), (-1, -1), 0.5, 0.1)
    rev = routh_impact(1, 2, (1, -2), (-1, -1), 0.5, 0.22)
    ok = (
        np.allclose(K, [[2.0, 0.5], [0.5, 1.25]])
        and np.allclose(r.impulse, [0.25, 1.0])
        and math.isclose(r.compression_impulse, 2 / 3)
        and r.modes == "lf"
        and rev.modes == "lr"
        and slide.modes == "l"
    )
    return TourResult(
        "example 1 with radius of gyration 2",
        "exercise 9.2 (answer derived by hand)",
        f"{_lines(K, (-1.0, -1.0))}; mu = 0.5: P = ({r.impulse[0]:.6g}, {r.impulse[1]:.6g}), "
        f"Inc = {r.compression_impulse:.6g}, modes {r.modes}; mu = 0.22: {rev.modes}; "
        f"mu = 0.1: {slide.modes}",
        "-1 + 2 It + 0.5 In = 0, -1 + 0.5 It + 1.25 In = 0; P = (1/4, 1), Inc = 2/3; "
        "sticking for mu >= 1/4, reversal for 1/5 < mu < 1/4, sliding throughout below 1/5",
        bool(ok),
    )


def routh_example_2() -> TourResult:
    """Section 9.2, example 2 (figures 9.7-9.8): the sliding rod's tangential impact.

    Examples
    --------
    >>> routh_example_2().agrees
    True
    """
    r_rod, c0 = (-1.0, -4.0), (-1.0, 0.0)
    K = contact_impulse_matrix(1, 1, r_rod)
    r = routh_impact(1, 1, r_rod, c0, 0.5, math.tan(math.radians(75.0)))
    labels = [s.label for s in r.stages]
    ok = (
        K.tolist() == [[17.0, -4.0], [-4.0, 2.0]]
        and labels == ["l/compression", "f/compression", "f/restitution"]
        and abs(r.velocity[0]) < TOUR_EXACT_ATOL
        and r.velocity[1] > 0
    )
    return TourResult(
        "sliding rod, tangential impact (c0n = 0, friction angle 75 degrees, e = 1/2)",
        "section 9.2, example 2, eq. 9.41-9.42, figure 9.8",
        f"{_lines(K, c0)}; {' -> '.join(labels)}; c1 = ({r.velocity[0]:.3g}, {r.velocity[1]:.4g})",
        "-1 + 17 It - 4 In = 0, -4 It + 2 In = 0 (signs restored); left sliding compression, "
        "then along the sticking line through compression and restitution",
        bool(ok),
    )


def newton_gains_energy() -> TourResult:
    """Newton's restitution with friction can create energy; Poisson's cannot (section 9.1).

    Example 1 with ``e = 1`` and ``mu = 1/2``: Newton's law runs the sticking
    stage until ``cn = 1``, ending at ``P = (-1/3, 4/3)`` with ``dT = +1/6``;
    Poisson's ends at ``In = 2 Inc = 1``, ``dT = -1/10`` (worked by hand).

    Examples
    --------
    >>> newton_gains_energy().agrees
    True
    """
    n = routh_impact(*_EX1, 1.0, 0.5, law="newton")
    p = routh_impact(*_EX1, 1.0, 0.5)
    ok = math.isclose(n.energy_change, 1 / 6) and math.isclose(p.energy_change, -0.1)
    return TourResult(
        "example 1, e = 1, mu = 1/2: Newton's vs Poisson's restitution",
        "section 9.1 (Poisson's hypothesis adopted because Newton's is unworkable)",
        f"Newton dT = {n.energy_change:+.6f}, Poisson dT = {p.energy_change:+.6f}",
        "Newton +1/6 (energy gained), Poisson -1/10",
        bool(ok),
    )


def mirror_law_juggle() -> TourResult:
    """Section 10.2: a mirror-law bar juggles a puck into a stable periodic bounce.

    Examples
    --------
    >>> mirror_law_juggle().agrees
    True
    """
    puck = Puck(radius=0.05, e=0.7, mu=0.2)
    law = MirrorLaw.tuned(puck, height=0.5, x_target=0.6)
    run = juggle(puck, law, (0.75, 0.9), (0.0, 0.0), impacts=40)
    apex, x = run.apex_heights[-1], run.states[-1, 0]
    ok = run.holds and run.converged(5, rtol=1e-3, x_atol=1e-3)
    return TourResult(
        "puck batted by a mirror-law bar (e = 0.7, mu = 0.2), target apex 0.5 at x = 0.6",
        "section 10.2 (Buhler and Koditschek's mirror law)",
        f"after 40 impacts: apex {apex:.5f}, x {x:.5f}, max impact dT "
        f"{run.energy_changes.max():+.3f} (bar frame)",
        "converges to the periodic juggle: apex 0.5, x 0.6",
        bool(ok),
    )


EXAMPLES: list[TourExample] = [
    particle_bad_and_staged_models,
    routh_example_1,
    exercise_9_3_least_sticking_friction,
    exercise_9_1_spinning_rectangle,
    exercise_9_2_larger_gyration,
    routh_example_2,
    newton_gains_energy,
    mirror_law_juggle,
]
