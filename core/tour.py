"""The book-example tour: each example computes a result and compares it with the book.

An example is a function returning a :class:`TourResult`. Each package keeps
its own examples in a module listed in :data:`TOUR_MODULES`, exposing a list
named ``EXAMPLES``; :func:`run_tour` imports those modules by name (the tour is
the application layer, so the model package does not import the engines at
import time). ``mechmanip tour`` prints the results and exits non-zero if any
example disagrees with the book.

Examples
--------
>>> from mechmanip.tour import run_tour
>>> results = run_tour()
>>> all(r.agrees for r in results)
True
"""

from __future__ import annotations

import importlib
import importlib.util
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mechmanip.contact import Contact
from mechmanip.screws import (
    contact_screw,
    line_angle,
    line_distance,
    line_through,
    reciprocal_product,
    reciprocal_twists,
    screw_axis,
    screw_pitch,
)

__all__ = ["EXAMPLES", "TOUR_MODULES", "TourResult", "collect_examples", "run_tour"]


@dataclass(frozen=True, slots=True)
class TourResult:
    """One book example: what was computed, what the book says, and whether they agree.

    Examples
    --------
    >>> cube_face_diagonals().agrees
    True
    """

    name: str
    reference: str
    computed: str
    expected: str
    agrees: bool


TourExample = Callable[[], TourResult]

#: Modules holding ``EXAMPLES`` lists, in chapter order. Missing modules are skipped.
TOUR_MODULES: tuple[str, ...] = (
    "mechmanip.tour",
    "mechmanip.planning.tour",
    "mechmanip.symbolic.tour",
    "mechmanip.convex.tour",
    "mechmanip.lcp.tour",
    "mechmanip.lcp.impact_tour",
)


def _close(a: float, b: float, tol: float = 1e-9) -> bool:
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


def cube_face_diagonals() -> TourResult:
    """Figure 3.9: diagonals of adjacent cube faces (eq. 3.122-3.129)."""
    l1 = line_through([1, 0, 0], [0, 1, 1])
    l2 = line_through([0, 1, 1], [1, 0, -1])
    rp = reciprocal_product(l1, l2)
    d = line_distance(l1, l2)
    s = math.sin(line_angle(l1, l2))
    ok = _close(rp, -1.0) and _close(d, 1 / math.sqrt(3)) and _close(s, math.sqrt(3) / 2)
    return TourResult(
        "cube face diagonals: moment, distance, angle",
        "section 3.2, eq. 3.122-3.129",
        f"l1*l2 = {rp:.6g}, d = {d:.6f}, sin(theta) = {s:.6f}",
        "l1*l2 = -1, d = 1/sqrt(3) = 0.577350, sin(theta) = sqrt(3)/2 = 0.866025",
        ok,
    )


def six_fingers_on_cube() -> TourResult:
    """Figure 3.11: six bilateral fingers leave rotations about a cube diagonal (eq. 3.160)."""
    a, b = np.array([0.0, 0.0, 1.0]), np.array([1.0, 1.0, 0.0])
    normals_a = ([1, 0, 0], [0, 1, 0], [0, 0, -1])
    normals_b = ([-1, 0, 0], [0, -1, 0], [0, 0, 1])
    screws = [contact_screw(a, n) for n in normals_a] + [contact_screw(b, n) for n in normals_b]
    basis = reciprocal_twists(screws)
    ok = basis.shape[0] == 1
    detail = f"{basis.shape[0]}-dimensional"
    if ok:
        t = basis[0] / basis[0][0]
        axis = screw_axis(t)
        h = screw_pitch(t)
        expected = np.array([1, 1, -1, -1, 1, 0], dtype=float)
        ok = bool(np.allclose(t, expected, atol=1e-9)) and abs(h) < 1e-9
        ok = ok and axis.contains(a) and axis.contains(b)
        shown = np.round(t, 9) + 0.0
        detail = (
            f"k({', '.join(f'{x:g}' for x in shown)}), pitch {round(abs(h), 12):g}, "
            "axis through (0,0,1) and (1,1,0)"
        )
    return TourResult(
        "six fingers on a cube: feasible twists",
        "section 3.3, example 1, eq. 3.160",
        detail,
        "one-dimensional: rotations about the cube diagonal, k(1,1,-1,-1,1,0) (signs restored)",
        ok,
    )


def planar_restriction() -> TourResult:
    """Figure 3.12: three vertical bilateral constraints leave the planar twists (eq. 3.168)."""
    basis = reciprocal_twists([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0], [0, 0, 1, 1, 0, 0]])
    zero_parts = float(np.abs(basis[:, [0, 1, 5]]).max()) if basis.size else math.inf
    ok = basis.shape[0] == 3 and zero_parts < 1e-12
    t = np.array([0.0, 0.0, 2.0, 1.0, 4.0, 0.0])
    centre = screw_axis(t).point_nearest_origin()
    ok = ok and bool(np.allclose(centre, [-4.0 / 2.0, 1.0 / 2.0, 0.0]))
    return TourResult(
        "three vertical constraints: planar twists",
        "section 3.3, example 2, eq. 3.168-3.169",
        f"{basis.shape[0]} free twists, max |t1|,|t2|,|t6| = {zero_parts:.1e}; "
        f"centre of (0,0,2,1,4,0) = ({centre[0]:g}, {centre[1]:g})",
        "twists (0,0,t3,t4,t5,0); centre (-t5/t3, t4/t3) = (-2, 0.5)",
        ok,
    )


def frictionless_contact_wrench() -> TourResult:
    """Section 5.3: a frictionless contact's wrench is the Plücker line of its normal."""
    c = Contact.frictionless([0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    w = c.normal_wrench()
    ok = bool(np.allclose(w, [1, 0, 0, 0, 1, 0]))
    return TourResult(
        "contact screw of a finger at (0,0,1) pushing +x",
        "eq. 3.150 and 3.153",
        f"({', '.join(f'{x:g}' for x in w)})",
        "(1, 0, 0, 0, 1, 0)",
        ok,
    )


def grubler_mobility() -> TourResult:
    """Grübler's formula: the four-bar (M = 1) and the three-finger hand of figure 4.7 (M = 6)."""
    from mechmanip.planar import grubler

    four_bar = grubler(4, [1, 1, 1, 1])
    # palm + 9 finger links + object; 9 revolute joints and 3 spherical (point) contacts
    hand = grubler(11, [1] * 9 + [3] * 3, spatial=True)
    return TourResult(
        "Grübler mobility: four-bar and three-finger hand",
        "section 2.6, eq. 2.21-2.25; section 4.3, figure 4.7",
        f"four-bar M = {four_bar}, hand M = {hand}",
        "four-bar M = 1, hand M = 6",
        four_bar == 1 and hand == 6,
    )


def planar_instantaneous_center() -> TourResult:
    """Section 5.6: the instantaneous centre (-vy/w, vx/w) has zero velocity."""
    from mechmanip.planar import instantaneous_center
    from mechmanip.screws import PlanarTwist

    twist = PlanarTwist(1.0, 4.0, 2.0)
    ic = instantaneous_center(twist)
    c = ic.euclidean
    ok = bool(np.allclose(c, [-2.0, 0.5])) and ic.sign == 1
    ok = ok and bool(np.allclose(twist.velocity_at(c), 0.0))
    ok = ok and instantaneous_center(PlanarTwist(1.0, 0.0, 0.0)).is_at_infinity()
    return TourResult(
        "instantaneous centre of the planar twist (1, 4, 2)",
        "section 5.6, eq. 3.169",
        f"({c[0]:g}, {c[1]:g}) with sign {ic.sign:+d}; (1, 0, 0) at infinity",
        "(-2, 0.5) with sign +1; a translation's centre is at infinity",
        ok,
    )


EXAMPLES: list[TourExample] = [
    cube_face_diagonals,
    six_fingers_on_cube,
    planar_restriction,
    frictionless_contact_wrench,
    planar_instantaneous_center,
    grubler_mobility,
]


def collect_examples() -> list[TourExample]:
    """All registered examples from :data:`TOUR_MODULES` that are installed.

    Examples
    --------
    >>> cube_face_diagonals in collect_examples()
    True
    """
    examples: list[TourExample] = []
    for name in TOUR_MODULES:
        if name == __name__:
            examples.extend(EXAMPLES)
            continue
        try:
            spec = importlib.util.find_spec(name)
        except ModuleNotFoundError:
            spec = None
        if spec is None:
            continue
        module = importlib.import_module(name)
        examples.extend(getattr(module, "EXAMPLES", []))
    return examples


def run_tour() -> list[TourResult]:
    """Run every example; an example that raises is reported as a disagreement.

    Examples
    --------
    >>> len(run_tour()) >= 4
    True
    """
    results: list[TourResult] = []
    for example in collect_examples():
        try:
            results.append(example())
        except Exception as exc:  # an example crashing is a failed check, reported as such
            results.append(
                TourResult(example.__name__, "", f"raised {type(exc).__name__}: {exc}", "", False)
            )
    return results
