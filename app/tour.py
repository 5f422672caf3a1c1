"""The book-example tour: each example computes a result and compares it with the book.

An example is a function returning a :class:`TourResult`. Each package keeps
its own examples in a module listed in :data:`TOUR_MODULES`, exposing a list
named ``EXAMPLES``; :func:`run_tour` imports those modules by name (the tour is
the application layer, so the model package does not import the engines at
import time). ``mechmanip tour`` prints the results and exits non-zero if any
example disagrees with the book.

Examples
--------
>>> from mechmanip.app.tour import run_tour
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
from mechmanip.tolerances import TOUR_ATOL, TOUR_EXACT_ATOL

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
    "mechmanip.app.tour",
    "mechmanip.app.tour_planning",
    "mechmanip.app.tour_symbolic",
    "mechmanip.app.tour_convex",
    "mechmanip.app.tour_lcp",
    "mechmanip.app.tour_impact",
)


def _close(a: float, b: float, tol: float = TOUR_ATOL) -> bool:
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
        ok = bool(np.allclose(t, expected, atol=TOUR_ATOL)) and abs(h) < TOUR_ATOL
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
    ok = basis.shape[0] == 3 and zero_parts < TOUR_EXACT_ATOL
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
    from mechmanip.planar import PlanarTwist, instantaneous_center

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


# ---------------------------------------------------------------------------
# Graphical methods of the oriented plane (sections 2.5, 5.5-5.9, 6.4, 7.5)
# ---------------------------------------------------------------------------


def _on_edge(a: list[float], b: list[float], t: float, mu: float = 0.0) -> Contact:
    """A finger at ``a + t (b - a)`` pushing along the inward normal of the CCW edge ``a b``."""
    pa, pb = np.array(a), np.array(b)
    e = pb - pa
    return Contact(pa + t * e, np.array([-e[1], e[0]]) / float(np.linalg.norm(e)), mu=mu)


#: The triangle of figures 2.19b, 5.13, 5.17 and 6.10 (counter-clockwise), one finger per edge.
_TRIANGLE = ([-1.5, -0.8], [1.5, -0.8], [0.0, 1.8])


def _triangle_fingers(mu: float = 0.0) -> list[Contact]:
    v = _TRIANGLE
    return [_on_edge(list(v[i]), list(v[(i + 1) % 3]), 0.6, mu) for i in range(3)]


def _peg(depth: float, mu: float = 0.5) -> list[Contact]:
    return [Contact([-1.0, 0.0], [1.0, 0.0], mu=mu), Contact([1.0, -depth], [-1.0, 0.0], mu=mu)]


def reuleaux_antiparallel() -> TourResult:
    """Figures 2.19a, 5.13, 5.17 (left): two antiparallel fingers on the square [-1, 1]^2."""
    from mechmanip.graphical import force_dual_hull, reuleaux

    fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
    r = reuleaux(fingers, box=(-2, 2, -2, 2))
    d = force_dual_hull(fingers, box=(-3, 3, -3, 3))
    strip = r.negative
    ok = r.positive.shape[0] == 0 and strip.shape[0] == 4
    ok = ok and bool(np.allclose(np.sort(np.unique(strip[:, 0])), [-0.5, 0.5]))
    ok = ok and bool(np.allclose(np.degrees(r.ideal), [[-90, -90], [90, 90]]))
    ok = ok and d.positive.shape[0] == 0 and bool(np.allclose(d.negative, [[-2, 0], [2, 0]]))
    return TourResult(
        "Reuleaux / force dual: two antiparallel fingers",
        "section 2.5, figure 2.19a; section 5.8, figure 5.17 left",
        f"- centres for {strip[:, 0].min():g} <= x <= {strip[:, 0].max():g} and ideal points "
        f"at {', '.join(f'{a:g}' for a in np.degrees(r.ideal[:, 0]))} deg; force dual: - segment "
        f"({d.negative[0, 0]:g}, 0)-({d.negative[1, 0]:g}, 0)",
        "only clockwise rotations about centres between the normals (and sideways "
        "translations, perpendicular to them, both ways: the two ideal points); the force dual "
        "is one segment of a single sign, its ends dual to the normals",
        ok,
    )


def reuleaux_triangle() -> TourResult:
    """Figures 2.19b, 5.17 (right): three fingers on a triangle leave a triangle of centres."""
    from mechmanip.graphical import force_dual_hull, line_of_action, reuleaux

    fingers = _triangle_fingers()
    r = reuleaux(fingers)
    lines = [line_of_action(c.normal_wrench()).covector for c in fingers]
    corners = [np.cross(lines[i], lines[(i + 1) % 3]) for i in range(3)]
    corners_xy = [h[:2] / h[2] for h in corners]
    ok = r.negative.shape[0] == 0 and r.positive.shape[0] == 3 and r.ideal.shape[0] == 0
    ok = ok and all(
        min(float(np.linalg.norm(v - c)) for c in corners_xy) < TOUR_ATOL for v in r.positive
    )
    d = force_dual_hull(fingers)
    ok = ok and not d.covers_plane and d.generators.shape[0] == 3
    return TourResult(
        "Reuleaux: three fingers on a triangle",
        "section 2.5, figure 2.19b; section 5.8, figure 5.17 right",
        f"+ triangle of centres with vertices {np.round(r.positive, 3).tolist()}; force dual: "
        f"a triangle, covers the plane: {d.covers_plane}",
        "a triangle of centres of one sign, its vertices the intersections of the normals; "
        "not immobilised",
        ok,
    )


def block_on_table() -> TourResult:
    """Figure 6.8: a block on a table (mu = 0.5) balances gravity, not a push beyond friction."""
    from mechmanip.graphical import force_dual_hull, moment_labeling

    block = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.5), Contact([1.0, 0.0], [0.0, 1.0], mu=0.5)]
    m = moment_labeling(block)
    d = force_dual_hull(block)
    pushes = [0.0, 0.25, 0.5, 0.51, 1.0]
    balanced = []
    for p in pushes:  # gravity through (0, 0.5) and a push (p, 0) at (-1, 0.5)
        load = np.array([p, -1.0, -0.5 * p])
        balanced.append(m.contains_wrench(-load) and d.contains_wrench(-load))
    expected = [abs(p) <= 0.5 for p in pushes]
    return TourResult(
        "moment labeling / force dual: block on a table",
        "section 6.5, example 1, figure 6.8",
        ", ".join(
            f"push {p:g}: {'held' if b else 'moves'}" for p, b in zip(pushes, balanced, strict=True)
        ),
        "gravity is balanced; a sideways push is balanced while it is <= mu m g = 0.5",
        balanced == expected,
    )


def frictional_triangle() -> TourResult:
    """Figure 6.10: with friction the three-finger triangle is in force closure."""
    from mechmanip.graphical import force_dual_hull, moment_labeling

    grasp = _triangle_fingers(mu=0.5)
    m = moment_labeling(grasp)
    d = force_dual_hull(grasp)
    frictionless = moment_labeling(_triangle_fingers())
    ok = m.is_empty and d.covers_plane and not frictionless.is_empty
    return TourResult(
        "moment labeling: frictional triangle in force closure",
        "section 6.5, example 3, figure 6.10",
        f"mu = 0.5: + region {m.positive.shape[0]} vertices, - region {m.negative.shape[0]}, "
        f"ideal arcs {m.ideal.shape[0]}; force dual covers the plane: {d.covers_plane}; "
        f"mu = 0: labeling empty: {frictionless.is_empty}",
        "both labeled regions empty: the resultants are all of wrench space (force closure); "
        "without friction they are not",
        ok,
    )


def wedged_and_jammed_peg() -> TourResult:
    """Figures 7.28-7.29: a peg of width 2 touching both walls of its hole, mu = 0.5."""
    from mechmanip.graphical import force_dual_hull, moment_labeling

    depths = [0.5, 0.9, 1.1, 3.0]
    wedged = [force_dual_hull(_peg(h)).covers_plane for h in depths]
    jam = moment_labeling(_peg(3.0), box=(-6, 4, -6, 4))
    p = np.array([-3.0, -1.0])  # Simunovic's point: the upper friction-cone edges meet there
    has_p = min(float(np.linalg.norm(v - p)) for v in jam.negative) < TOUR_ATOL
    lines = [-4.0, -3.0, -2.0, 0.0]
    jams = [jam.contains_wrench(np.array([0.0, 1.0, x0])) for x0 in lines]
    ok = wedged == [True, True, False, False] and has_p and jams == [True, True, False, False]
    return TourResult(
        "force dual / moment labeling: wedged and jammed peg",
        "section 7.5, figures 7.27-7.29",
        f"force closure (wedged) at depths {depths}: {wedged}; at depth 3, P = (-3, -1) is a "
        f"vertex: {has_p}; downward push along x = {lines} jams: {jams}",
        "wedged (force closure) iff each friction cone holds the other contact, depth < 2 mu "
        "= 1; jammed peg: P is a labeling vertex and a push passing left of P is balanced",
        ok,
    )


def closure_arrangements_example() -> TourResult:
    """Figure 5.19: irreducible arrangements of 4, 5 and 6 oriented points that cover the plane."""
    from mechmanip.graphical import closure_arrangements, covers_oriented_plane

    sizes, ok = [], True
    for pts in closure_arrangements().values():
        sizes.append(len(pts))
        ok = ok and covers_oriented_plane(pts).holds
        ok = ok and not any(
            covers_oriented_plane(np.delete(pts, i, axis=0)).holds for i in range(len(pts))
        )
    return TourResult(
        "oriented plane: irreducible closure arrangements",
        "section 5.8, figure 5.19",
        f"arrangements of {sorted(sizes)} points cover the plane, none with a point removed",
        "irreducible arrangements have 4, 5 or 6 points",
        ok and sorted(set(sizes)) == [4, 5, 6],
    )


EXAMPLES: list[TourExample] = [
    cube_face_diagonals,
    six_fingers_on_cube,
    planar_restriction,
    frictionless_contact_wrench,
    planar_instantaneous_center,
    grubler_mobility,
    reuleaux_antiparallel,
    reuleaux_triangle,
    closure_arrangements_example,
    block_on_table,
    frictional_triangle,
    wedged_and_jammed_peg,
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
