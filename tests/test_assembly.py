"""Assembly (7.5): peg-in-hole wedging and jamming, Simunovic's point, RCC; and/or graphs."""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable
from typing import Any

import numpy as np
import pytest
from scipy.optimize import linprog

from mechmanip import Contact
from mechmanip.contact import wrench_matrix
from mechmanip.convex.assembly import (
    PegInHole,
    analyse_peg,
    compliance_centre_jams,
    jamming_strip,
    nguyen_wedged,
    peg_in_hole,
    rcc_axis_interval,
    simunovic_point,
)
from mechmanip.convex.closure import force_closure
from mechmanip.convex.cones import cone_contains
from mechmanip.errors import FrictionError, ValidationError
from mechmanip.planning.assembly import and_or_graph, dressing_separable, egg_separable
from mechmanip.results import Status


def _random_peg(rng: np.random.Generator) -> PegInHole:
    d = 1.0
    big = d * (1.0 + rng.uniform(0.002, 0.15))
    ell_min = math.sqrt(max(big**2 - d**2, 0.0))
    ell = ell_min + rng.uniform(0.005, 1.0)
    return peg_in_hole(d, big, ell, rng.uniform(0.0, 1.0))


def _lp_balanced(contacts: list[Contact], w: np.ndarray) -> bool:
    """Independent check: is there lambda >= 0 with W lambda = -w (scipy linprog)?"""
    W, _ = wrench_matrix(contacts)
    res = linprog(np.zeros(W.shape[1]), A_eq=W, b_eq=-w, bounds=(0, None), method="highs")
    return bool(res.status == 0)


def test_two_point_geometry() -> None:
    peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    a, b = peg.contacts
    assert a.point[0] == pytest.approx(0.65) and b.point.tolist() == [-0.65, 0.0]
    # d cos psi + l sin psi = D, and the mouth corner is on the peg's left side at depth l
    psi = peg.tilt
    assert math.cos(psi) + 1.2 * math.sin(psi) == pytest.approx(1.3)
    left_corner = peg.tip + 0.5 * np.array([-math.cos(psi), -math.sin(psi)])
    np.testing.assert_allclose(left_corner + 1.2 * peg.axis, b.point, atol=1e-12)
    # the shallowest two-point contact (the peg's diagonal spans the hole) despite rounding
    ell = math.sqrt(1.1**2 - 1.0)
    assert peg_in_hole(1.0, 1.1, ell, 0.3).tilt == pytest.approx(math.atan2(ell, 1.0), abs=1e-6)
    # the peg's outline stays inside the hole below the mouth
    corners = peg.peg_corners(3.0)
    assert np.all(np.abs(corners[:2, 0]) <= 0.65 + 1e-12)


def test_wedging_is_force_closure_and_nguyen() -> None:
    rng = np.random.default_rng(0)
    wedged = 0
    for _ in range(300):
        peg = _random_peg(rng)
        r = analyse_peg(peg, [0.0, -1.0, 0.0])
        assert r.wedged == force_closure(list(peg.contacts)).holds
        assert r.wedged == nguyen_wedged(peg)
        wedged += r.wedged
        if r.wedged:
            assert r.status is Status.WEDGED and r.jammed
    assert 15 < wedged < 285  # both cases are exercised


def test_shallow_insertion_wedges_and_deep_does_not() -> None:
    """Section 7.5: avoid two-point contact at shallow depth; beyond l = mu d it cannot wedge."""
    mu = 0.3
    assert analyse_peg(peg_in_hole(1.0, 1.02, 0.25, mu), [0, -1, 0]).wedged
    assert not analyse_peg(peg_in_hole(1.0, 1.02, 0.31, mu), [0, -1, 0]).wedged
    assert not analyse_peg(peg_in_hole(1.0, 1.02, 0.25, 0.0), [0, -1, 0]).wedged  # frictionless


def test_jamming_is_negated_cone_membership() -> None:
    rng = np.random.default_rng(1)
    jams = 0
    for _ in range(200):
        peg = _random_peg(rng)
        w = rng.normal(size=3)
        r = analyse_peg(peg, w)
        W, _ = wrench_matrix(list(peg.contacts))
        assert r.jammed == cone_contains(W.T, -w).holds
        assert r.jammed == _lp_balanced(list(peg.contacts), w)
        jams += r.jammed
        if r.jammed:
            # exercise 7.18: the contact forces are in their cones and balance w
            f = r.contact_forces
            assert f is not None
            total = np.zeros(3)
            for c, fc in zip(peg.contacts, f, strict=True):
                fn = float(fc @ c.normal)
                ft = abs(float(fc @ np.array([-c.normal[1], c.normal[0]])))
                assert fn >= -1e-9 and ft <= c.mu * fn + 1e-9
                total += c.force_wrench(fc)
            np.testing.assert_allclose(total, -w, atol=1e-8)
    assert 10 < jams < 190


def test_jamming_strip_matches_cone_membership() -> None:
    rng = np.random.default_rng(2)
    wedged = 0
    for _ in range(40):
        peg = _random_peg(rng)
        f = np.array([rng.normal(), -1.0])
        strip = jamming_strip(peg, f)
        u = strip.direction
        W, _ = wrench_matrix(list(peg.contacts))
        for p in rng.uniform(-5, 5, (20, 2)):
            m = p[0] * u[1] - p[1] * u[0]
            if min(abs(m - strip.moment_low), abs(m - strip.moment_high)) < 1e-7:
                continue  # on a bounding line
            member = cone_contains(W.T, -np.array([u[0], u[1], m])).holds
            assert strip.contains_line(p) == member
        if nguyen_wedged(peg):  # force closure: every line jams (both sides unbounded)
            assert strip.moment_low == -math.inf and strip.moment_high == math.inf
            assert rcc_axis_interval(peg, f) == (-math.inf, math.inf)
            wedged += 1
        # each bounded side is the line through its vertex
        for v, bound in zip(strip.vertices, (strip.moment_low, strip.moment_high), strict=True):
            if math.isfinite(bound):
                assert v[0] * u[1] - v[1] * u[0] == pytest.approx(bound, abs=1e-9)
            else:
                assert np.all(np.isnan(v))
    assert wedged > 0


def test_simunovic_point_bounds_the_jamming_lines() -> None:
    peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    p = simunovic_point(peg)
    for f in ([-0.5, -1.0], [0.0, -1.0], [0.3, -1.0]):
        strip = jamming_strip(peg, f)
        u = strip.direction
        m_p = p[0] * u[1] - p[1] * u[0]
        # the one bounded side of the strip is the line through P (the other is a couple)
        assert math.isfinite(strip.moment_low) != math.isfinite(strip.moment_high)
        bound = strip.moment_low if math.isfinite(strip.moment_low) else strip.moment_high
        assert m_p == pytest.approx(bound, abs=1e-9)
        normal = np.array([-u[1], u[0]])
        sides = compliance_centre_jams(peg, f, [p + 1e-3 * normal, p - 1e-3 * normal])
        assert sides[0] != sides[1]  # the wrong side of P jams, the other does not


def test_rcc_compliance_centre_near_the_tip_avoids_jamming() -> None:
    """Figures 7.29-7.30: a compliance centre at the top jams; near the tip it does not."""
    peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    f = [-0.5, -1.0]
    top, tip, mouth = peg.tip + 3.0 * peg.axis, peg.tip, peg.tip + 1.2 * peg.axis
    assert compliance_centre_jams(peg, f, [top, tip, mouth]).tolist() == [True, False, False]
    lo, hi = rcc_axis_interval(peg, f)
    s = np.linspace(-3, 6, 181)
    jams = compliance_centre_jams(peg, f, peg.tip + s[:, None] * peg.axis)
    inside = (s >= lo) & (s <= hi)
    assert np.array_equal(jams[np.abs(s - lo) > 1e-6], inside[np.abs(s - lo) > 1e-6])
    assert 1.2 < lo < 3.0 and hi == math.inf


def test_peg_bad_input() -> None:
    with pytest.raises(ValidationError):
        peg_in_hole(1.0, 0.9, 1.0, 0.3)  # no clearance
    with pytest.raises(ValidationError):
        peg_in_hole(1.0, 1.5, 0.5, 0.3)  # too shallow to touch both walls
    with pytest.raises(FrictionError):
        peg_in_hole(1.0, 1.1, 1.0, -0.1)
    with pytest.raises(ValidationError):
        jamming_strip(peg_in_hole(1.0, 1.1, 1.0, 0.3), [0.0, 0.0])
    with pytest.raises(ValidationError):
        analyse_peg([Contact([0, 0, 0], [0, 0, 1])], [0, 0, 0])


def test_egg_has_two_sequences() -> None:
    """Figure 7.26: just two two-handed ways to (un)scramble an egg."""
    g = and_or_graph(["shell", "white", "yolk"], egg_separable)
    trees = list(g.sequences())
    assert len(trees) == g.count_sequences() == 2
    assert len(g.nodes) == 6  # the egg, {white, yolk}, {shell, white} and the three parts
    assert all(len(g.arcs[n]) == 0 for n in g.nodes if len(n) == 1)


def test_counts_without_constraints_are_double_factorials() -> None:
    for n in range(1, 7):
        g = and_or_graph(range(n), lambda a, b: True)
        expected = math.prod(range(1, 2 * n - 2, 2)) if n > 1 else 1  # (2n - 3)!!
        assert g.count_sequences() == expected
        if n <= 5:
            assert len(list(g.sequences())) == expected


def test_every_enumerated_join_is_separable() -> None:
    parts = ["you", "shorts", "pants", "socks", "shoes", "shirt"]
    g = and_or_graph(parts, dressing_separable)
    trees = list(g.sequences())
    assert len(trees) == g.count_sequences() > 0
    for tree in trees:
        joined = frozenset()
        for a, b in g.assembly_order(tree):
            assert dressing_separable(a, b)
            joined = a | b
        assert joined == frozenset(parts)
        # no sequence puts shorts on under long pants that are already on
        for a, b in g.assembly_order(tree):
            for x, y in ((a, b), (b, a)):
                assert not ("pants" in x and "you" in x and "shorts" in y)


def test_stable_predicate_and_bad_input() -> None:
    # a chain a-b-c-d: only connected subassemblies are stable
    order = "abcd"

    def connected(s: frozenset[Hashable]) -> bool:
        idx = sorted(order.index(str(p)) for p in s)
        return idx == list(range(idx[0], idx[0] + len(idx)))

    g = and_or_graph(order, lambda a, b: True, stable=connected)
    assert all(connected(n) for n in g.nodes)
    assert g.count_sequences() == 5  # Catalan number C_3
    with pytest.raises(ValidationError):
        and_or_graph([], egg_separable)
    with pytest.raises(ValidationError):
        and_or_graph(["a", "a"], egg_separable)


def test_jamming_strip_empty_when_no_force_of_that_direction_balances() -> None:
    # two frictionless walls pushing along x cannot balance any vertical force
    walls = [Contact([1.0, 0.0], [-1.0, 0.0]), Contact([-1.0, 1.0], [1.0, 0.0])]
    strip = jamming_strip(walls, [0.0, -1.0])
    assert strip.empty and not strip.contains_line([0.0, 0.0])
    for x in (-3.0, 0.0, 3.0):
        assert not analyse_peg(walls, [0.0, -1.0, -x]).jammed
    # but a horizontal force is balanced on one side (the walls resist one sense of torque)
    strip = jamming_strip(walls, [1.0, 0.0])
    assert not strip.empty and math.isinf(strip.moment_low) != math.isinf(strip.moment_high)


def test_strip_jams_vectorised_matches_compliance_centres() -> None:
    peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    f = [-0.5, -1.0]
    pts = np.random.default_rng(5).uniform(-4, 4, (100, 2))
    np.testing.assert_array_equal(
        jamming_strip(peg, f).jams(pts), compliance_centre_jams(peg, f, pts)
    )


def _lp_force_closure(contacts: list[Contact]) -> bool:
    """Independent check: the generators span R^3 and some strictly positive mix sums to zero."""
    W, _ = wrench_matrix(contacts)
    if np.linalg.matrix_rank(W, tol=1e-9) < 3:
        return False
    res = linprog(np.zeros(W.shape[1]), A_eq=W, b_eq=np.zeros(3), bounds=(1, None), method="highs")
    return bool(res.status == 0)


def test_wedging_agrees_with_an_independent_lp_including_zero_friction() -> None:
    rng = np.random.default_rng(12)
    counts = {True: 0, False: 0}
    for k in range(200):
        peg = _random_peg(rng)
        if k % 5 == 0:
            peg = peg_in_hole(peg.peg_width, peg.hole_width, peg.depth, 0.0)
        r = analyse_peg(peg, rng.normal(size=3))
        assert r.wedged == _lp_force_closure(list(peg.contacts))
        counts[r.wedged] += 1
        if peg.mu == 0.0:
            assert not r.wedged  # two frictionless contacts never close
    assert min(counts.values()) > 10


def test_simunovic_point_always_jams_and_usually_bounds_the_strip() -> None:
    """The line of action through P is balanced; the strip's edge is P in most geometries only."""
    rng = np.random.default_rng(13)
    on_edge = off_edge = 0
    for _ in range(150):
        peg = _random_peg(rng)
        if nguyen_wedged(peg) or peg.mu == 0.0:
            continue
        f = np.array([rng.normal(scale=0.3), -1.0])
        f /= np.linalg.norm(f)
        p = simunovic_point(peg, f)
        strip = jamming_strip(peg, f)
        m_p = p[0] * f[1] - p[1] * f[0]
        assert strip.moment_low - 1e-9 <= m_p <= strip.moment_high + 1e-9
        # an independent LP: the force through P jams, and so does one further on an unbounded side
        shifts = [0.0]
        if math.isinf(strip.moment_high) != math.isinf(strip.moment_low):
            shifts.append(0.5 if math.isinf(strip.moment_high) else -0.5)
        for dm in shifts:
            assert _lp_balanced(list(peg.contacts), np.array([f[0], f[1], m_p + dm]))
        if min(abs(m_p - strip.moment_low), abs(m_p - strip.moment_high)) < 1e-9:
            on_edge += 1
        else:
            off_edge += 1
    assert on_edge > 5 * off_edge > 0


def test_simunovic_point_off_the_strip_edge_with_more_friction() -> None:
    """mu = 0.59: the mouth's lower cone edge points down, and the edge moves to another vertex."""
    peg = peg_in_hole(1.0, 1.1727, 0.8054, 0.5947)
    f = np.array([0.0, -1.0])
    p = simunovic_point(peg)
    strip = jamming_strip(peg, f)
    assert not nguyen_wedged(peg)
    assert peg.contacts[1].wrench_generators()[0, 1] < 0  # n - mu t points below horizontal
    assert math.isinf(strip.moment_high) and strip.moment_low < -p[0] - 0.4
    # vertical lines just right of P still jam (LP), up to the strip's edge at x = -moment_low
    for x in (p[0] + 1e-3, 0.5 * (p[0] - strip.moment_low)):
        assert _lp_balanced(list(peg.contacts), np.array([0.0, -1.0, -x]))
    assert not _lp_balanced(list(peg.contacts), np.array([0.0, -1.0, -(-strip.moment_low + 1e-3)]))
    # the edge vertex is where the tip's upward edge meets the mouth's downward edge
    assert strip.generators[0].tolist() == [0, 2]  # the row of moment_low


def test_simunovic_point_at_infinity_raises() -> None:
    # mu = 3, tan(psi) = 2 mu / (mu^2 - 1) = 3/4: the two insertion-opposing edges are parallel
    peg = peg_in_hole(1.0, 1.4, 1.0, 3.0)
    with pytest.raises(ValidationError, match="infinity"):
        simunovic_point(peg)
    with pytest.raises(ValidationError):
        simunovic_point(peg_in_hole(1.0, 1.3, 1.2, 0.3), [0.0, 0.0])


def _random_predicate(rnd: Any, p_true: float) -> Callable[..., bool]:
    """A memoised random predicate of one subassembly or an unordered pair (singletons stable)."""
    table: dict[frozenset[frozenset[Any]], bool] = {}

    def pred(*sets: frozenset[Any]) -> bool:
        if len(sets) == 1 and len(sets[0]) == 1:
            return True
        return table.setdefault(frozenset(sets), rnd.random() < p_true)

    return pred


def test_and_or_graph_against_brute_force_enumeration_of_binary_trees() -> None:
    """Random separability (and stability) predicates: the graph's trees are exactly the feasible
    full binary trees over the parts, enumerated by leaf insertion ((2n - 3)!! of them)."""
    import random

    def all_trees(leaves: list[int]) -> list[object]:
        trees: list[object] = [leaves[0]]
        for x in leaves[1:]:
            trees = [u for t in trees for u in insert(t, x)]
        return trees

    def insert(t: object, x: int) -> list[object]:
        out: list[object] = [(t, x)]
        if isinstance(t, tuple):
            out += [(u, t[1]) for u in insert(t[0], x)] + [(t[0], u) for u in insert(t[1], x)]
        return out

    def leaves(t: object) -> frozenset[object]:
        return leaves(t[0]) | leaves(t[1]) if isinstance(t, tuple) else frozenset([t])

    def canon(t: object) -> object:
        return frozenset([canon(t[0]), canon(t[1])]) if isinstance(t, tuple) else t

    rnd = random.Random(3)
    total = 0
    for _ in range(60):
        n = rnd.randint(1, 6)
        sep = _random_predicate(rnd, rnd.choice([0.3, 0.7, 1.0]))
        stable = _random_predicate(rnd, 0.8) if rnd.random() < 0.3 else None

        def feasible(t: object, sep: Callable[..., bool] = sep, stable: Any = stable) -> bool:
            if not isinstance(t, tuple):
                return True
            a, b = leaves(t[0]), leaves(t[1])
            if stable is not None and not (stable(a) and stable(b)):
                return False
            return sep(a, b) and feasible(t[0]) and feasible(t[1])

        brute = {canon(t) for t in all_trees(list(range(n))) if feasible(t)}
        g = and_or_graph(range(n), sep, stable=stable)
        trees = [canon(t) for t in g.sequences()]
        assert len(trees) == len(set(trees)) == g.count_sequences()
        assert set(trees) == brute
        total += len(brute)
    assert total > 500


def test_peg_results_follow_the_protocol_and_old_names_warn() -> None:
    import mechmanip.convex as convex
    import mechmanip.convex.assembly as module

    shallow, deep = peg_in_hole(1.0, 1.02, 0.25, mu=0.3), peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    wedged, free = analyse_peg(shallow, [0.0, -1.0, 0.0]), analyse_peg(deep, [0.0, -1.0, 0.0])
    assert wedged.status is Status.WEDGED and wedged.holds
    assert free.status is Status.FREE and not free.holds and free.decided
    assert free.stats.solver in ("nnls", "highs") and free.stats.seconds >= 0.0
    with pytest.warns(DeprecationWarning, match="PegStatus"):
        assert module.PegStatus.JAMMED is Status.JAMMED
    with pytest.warns(DeprecationWarning, match="PegStatus"):
        assert convex.PegStatus is Status
