"""Book examples of the convex engine for ``mechmanip tour``.

Examples
--------
>>> from mechmanip.convex.tour import square_and_pinwheel
>>> square_and_pinwheel().agrees
True
"""

from __future__ import annotations

import math

import numpy as np

from mechmanip.contact import Contact
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.equilibrium import equilibrium
from mechmanip.convex.examples import (
    beam_in_chasm,
    block_on_incline,
    pinwheel_fingers,
    pipe_clamp,
    square_fingers,
    triangle_grasp,
)
from mechmanip.tour import TourExample, TourResult

__all__ = [
    "EXAMPLES",
    "beam_in_the_chasm",
    "block_on_the_incline",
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
        abs(hi - 4.0) < 1e-6,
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
        abs(lo - math.atan(mu)) < 1e-6,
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

    eps = ferrari_canny(square_fingers(), norm="L1").epsilon
    return TourResult(
        "grasp quality of the square's four fingers",
        "section 7.1 (Ferrari-Canny epsilon, L1), figure 5.8",
        f"epsilon = {eps:.9f}",
        f"1/sqrt(5) = {1 / math.sqrt(5):.9f} (by hand: the tetrahedron's nearest facet)",
        abs(eps - 1 / math.sqrt(5)) < 1e-9,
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


EXAMPLES: list[TourExample] = [
    square_and_pinwheel,
    minimum_frictionless_fingers,
    block_on_the_incline,
    pipe_clamp_distance,
    beam_in_the_chasm,
    triangle_with_friction,
    square_grasp_quality,
    grasp_synthesis_on_a_polygon,
]
