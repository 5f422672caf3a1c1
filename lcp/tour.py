"""Book and physics examples of the LCP engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.lcp.tour import sliding_block_on_incline
>>> sliding_block_on_incline().agrees
True
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator
from mechmanip.lcp.lemke import all_lcp_solutions, lemke
from mechmanip.tour import TourExample, TourResult

__all__ = [
    "EXAMPLES",
    "ball_bounce_height",
    "lemke_nonunique_lcp",
    "sliding_block_on_incline",
    "sliding_box_stopping_distance",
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
    ok = r.solved and len(sols) == 3 and any(np.allclose(r.z, s) for s in sols)
    return TourResult(
        "LCP with M = [[1, 2], [2, 1]], q = (-1, -1)",
        "section 5.10 (LCP formulations); non-uniqueness as in Painleve's problems",
        f"Lemke: z = ({r.z[0]:.4f}, {r.z[1]:.4f}) after {r.iterations} pivots; "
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
    block = Body.planar_box(0.2, 0.1, mass=1.0)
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
        abs(accel - exact) < 1e-6 * exact,
    )


def sliding_box_stopping_distance() -> TourResult:
    """A box sliding at v on a plane stops after v^2 / (2 mu g).

    Examples
    --------
    >>> sliding_box_stopping_distance().agrees
    True
    """
    mu, v0 = 0.4, 2.0
    box = Body.planar_box(0.2, 0.1, mass=1.0)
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
    ball = Body.disc(0.1, mass=1.0)
    sim = Simulator([ball], [HalfSpace([0.0, 1.0], 0.0, restitution=e)], h=1e-4, gravity=[0, -G])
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


EXAMPLES: list[TourExample] = [
    lemke_nonunique_lcp,
    sliding_block_on_incline,
    sliding_box_stopping_distance,
    ball_bounce_height,
]
