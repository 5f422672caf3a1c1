"""Tests of mechmanip.graphical: oriented-plane hulls, Reuleaux, moment labeling, force dual.

The judged agreements compare this module's cross-product cone construction
with the independent NNLS / LP computations of :mod:`mechmanip.convex` on a
few hundred random planar contact sets, frictional and degenerate ones
included.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip import Contact
from mechmanip.convex.closure import force_closure
from mechmanip.convex.cones import cone_contains, cone_is_full_space
from mechmanip.convex.duality import twist_cone
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.errors import NormalError, ShapeError, ValidationError
from mechmanip.graphical import (
    ConeRegion,
    OrientedLine,
    RegionKind,
    closure_arrangements,
    covers_oriented_plane,
    dual_line,
    dual_point,
    force_dual_hull,
    friction_cone_segment,
    line_of_action,
    moment_label,
    moment_labeling,
    oriented_hull,
    oriented_line_through,
    reuleaux,
    supplementary_region,
    zigzag_locus,
)
from mechmanip.planar import (
    OrientedPoint,
    force_dual,
    instantaneous_center,
    same_point,
    twist_from_center,
    twists_from_centers,
    wrenches_from_duals,
)

SQUARE = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
ANTIPARALLEL = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
TRIANGLE = np.array([[-1.5, -0.8], [1.5, -0.8], [0.0, 1.8]])


def edge_contact(i: int, t: float = 0.6, mu: float = 0.0) -> Contact:
    a, b = TRIANGLE[i], TRIANGLE[(i + 1) % 3]
    e = b - a
    return Contact(a + t * (b - a), np.array([-e[1], e[0]]) / np.linalg.norm(e), mu=mu)


def peg(depth: float, mu: float = 0.5) -> list[Contact]:
    """A peg of width 2 touching the left wall at (-1, 0) and the right wall ``depth`` lower."""
    return [Contact([-1.0, 0.0], [1.0, 0.0], mu=mu), Contact([1.0, -depth], [-1.0, 0.0], mu=mu)]


def random_contacts(rng: np.random.Generator, k: int, mu: float) -> list[Contact]:
    out = []
    for _ in range(k):
        a = rng.uniform(0.0, 2.0 * math.pi)
        out.append(Contact(rng.normal(size=2), [math.cos(a), math.sin(a)], mu=mu))
    return out


def degenerate_sets(rng: np.random.Generator) -> list[list[Contact]]:
    """Antipodal pairs, all normals through one point, parallel normals, repeated contacts."""
    sets = []
    for _ in range(20):
        c = rng.normal(size=2)
        angles = rng.uniform(0.0, 2.0 * math.pi, size=rng.integers(2, 5))
        through = []
        for a in angles:  # every normal passes through c
            n = np.array([math.cos(a), math.sin(a)])
            through.append(Contact(c - rng.uniform(0.5, 2.0) * n, n))
        sets.append(through)
        p, a = rng.normal(size=2), rng.uniform(0.0, 2.0 * math.pi)
        n = np.array([math.cos(a), math.sin(a)])
        sets.append([Contact(p, n), Contact(p + 2.0 * n, -n)])  # antipodal pair on one line
        sets.append([Contact(p, n), Contact(p + rng.normal(size=2), n)])  # parallel normals
        sets.append([Contact(p, n), Contact(p, n), Contact(p + n, -n)])
    return sets


def test_cone_region_is_frozen() -> None:
    r = reuleaux(ANTIPARALLEL)
    assert isinstance(r, ConeRegion) and r.kind is RegionKind.REULEAUX
    with pytest.raises(ValueError):
        r.generators[0, 0] = 1.0
    with pytest.raises(AttributeError):
        r.atol = 1.0  # type: ignore[misc]


# ---------------------------------------------------------------------------
# Judged agreement 1: Reuleaux region <=> twist in the convex engine's twist cone
# ---------------------------------------------------------------------------


def _in_twist_cone(contacts: list[Contact], twist: np.ndarray) -> bool:
    cone = twist_cone(contacts)
    if cone.immobilized:
        return False
    return cone_contains(cone.generators, twist).holds


def test_reuleaux_agrees_with_convex_twist_cone() -> None:
    rng = np.random.default_rng(20260101)
    sets = [random_contacts(rng, int(rng.integers(1, 6)), 0.0) for _ in range(200)]
    sets += degenerate_sets(rng)
    checked = inside = 0
    for contacts in sets:
        region = reuleaux(contacts)
        cone = twist_cone(contacts)
        queries = [rng.normal(size=3) for _ in range(8)]
        queries += [np.array([*rng.normal(size=2), 0.0])]  # an ideal point (translation)
        queries += list(region.generators)  # boundary points of the region
        for h in queries:
            t = twist_from_center(h)
            ref = False if cone.immobilized else cone_contains(cone.generators, t).holds
            assert region.contains(h) == ref, (contacts, h)
            assert region.contains_twist(t) == ref
            checked += 1
            inside += ref
    assert checked > 2500 and 300 < inside < checked - 300


def test_reuleaux_generators_are_the_convex_twist_cone() -> None:
    rng = np.random.default_rng(7)
    for _ in range(60):
        contacts = random_contacts(rng, int(rng.integers(1, 5)), 0.0)
        region = reuleaux(contacts)
        cone = twist_cone(contacts)
        mine = region.twist_generators()
        if cone.immobilized:
            assert region.is_empty and mine.shape[0] == 0
            continue
        for g in cone.generators:  # each convex generator is in my cone and vice versa
            assert region.contains_twist(g)
        for g in mine:
            assert cone_contains(cone.generators, g).holds


def test_reuleaux_ignores_friction() -> None:
    rng = np.random.default_rng(3)
    contacts = random_contacts(rng, 3, 0.0)
    frictional = [Contact(c.point, c.normal, mu=0.7) for c in contacts]
    a, b = reuleaux(contacts), reuleaux(frictional)
    assert np.allclose(a.generators, b.generators) and np.allclose(a.facets, b.facets)


# ---------------------------------------------------------------------------
# Judged agreement 2: moment labeling <=> wrench in the wrench cone
# ---------------------------------------------------------------------------


def test_moment_labeling_agrees_with_convex_wrench_cone() -> None:
    rng = np.random.default_rng(11)
    checked = inside = 0
    sets = [random_contacts(rng, int(rng.integers(1, 5)), float(rng.choice([0.0, 0.3, 1.0])))
            for _ in range(200)]  # fmt: skip
    sets += degenerate_sets(rng)
    for contacts in sets:
        m = moment_labeling(contacts)
        w_all = np.vstack([c.wrench_generators() for c in contacts])
        queries = [rng.normal(size=3) for _ in range(8)]
        queries += list(w_all)  # the generators: on the boundary
        queries += [w_all.sum(axis=0) + 1e-3 * rng.normal(size=3)]
        for w in queries:
            if not np.any(w):
                continue
            ref = cone_contains(w_all, w).holds
            assert m.contains_wrench(w) == ref, (contacts, w)
            checked += 1
            inside += ref
    assert checked > 2500 and 300 < inside < checked - 300


def test_moment_labeling_reads_as_lines_of_action() -> None:
    """Figure 5.14: a wrench is in the cone iff its line of action keeps every + point of the
    labeling on its left and every - point on its right (read off the clipped polygons, for
    labelings that are bounded and lie inside the box)."""
    rng = np.random.default_rng(5)
    box = (-50.0, 50.0, -50.0, 50.0)
    checked = inside = 0
    while checked < 600:
        contacts = random_contacts(rng, 3, float(rng.choice([0.0, 0.2])))
        m = moment_labeling(contacts, box=box)
        if m.is_empty or m.ideal.shape[0] or m.lineality:
            continue
        verts = np.vstack([m.positive, m.negative])
        if np.abs(verts).max() > 49.0:
            continue  # touches the box: the drawing does not show all of it
        for w in rng.normal(size=(20, 3)):
            line = line_of_action(w)
            ok = all(line.side([x, y, 1.0], atol=1e-9) >= 0 for x, y in m.positive)
            ok = ok and all(line.side([x, y, 1.0], atol=1e-9) <= 0 for x, y in m.negative)
            assert ok == m.contains_wrench(w)
            checked += 1
            inside += ok
    assert 20 < inside < checked - 20


def test_reuleaux_is_moment_labeling_of_the_normals() -> None:
    rng = np.random.default_rng(9)
    for _ in range(30):
        contacts = random_contacts(rng, int(rng.integers(1, 5)), 0.0)
        r = reuleaux(contacts)
        m = moment_labeling([c.normal_wrench() for c in contacts])
        for h in rng.normal(size=(20, 3)):
            assert r.contains(h) == m.contains(h)


# ---------------------------------------------------------------------------
# Judged agreement 3: force-dual hull covers the oriented plane <=> force closure
# ---------------------------------------------------------------------------


def test_force_dual_cover_agrees_with_force_closure() -> None:
    rng = np.random.default_rng(13)
    holds = 0
    sets = [random_contacts(rng, int(rng.integers(2, 6)), float(rng.choice([0.0, 0.2, 0.5, 1.0])))
            for _ in range(300)]  # fmt: skip
    sets += degenerate_sets(rng)
    for contacts in sets:
        ref = force_closure(contacts).holds
        d = force_dual_hull(contacts)
        assert d.covers_plane == ref, contacts
        cover = covers_oriented_plane(
            [force_dual(w) for c in contacts for w in c.wrench_generators()]
        )
        assert cover.holds == ref
        # the moment labeling of the same wrenches is empty exactly then (figure 6.10)
        assert moment_labeling(contacts).is_empty == ref
        holds += ref
    assert 40 < holds < len(sets) - 40


def test_three_wrenches_never_cover_even_near_degenerate() -> None:
    """Theorem 5.6: three planar wrenches never positively span R^3, however nearly
    concurrent their lines (perturbations of 1e-14 to 1e-9 of a common point)."""
    rng = np.random.default_rng(47)
    for _ in range(200):
        c = rng.normal(size=2)
        contacts = []
        for a in rng.uniform(0.0, 2.0 * math.pi, size=3):
            n = np.array([math.cos(a), math.sin(a)])
            jitter = rng.normal(size=2) * 10.0 ** float(rng.integers(-14, -8))
            contacts.append(Contact(c - rng.uniform(0.5, 2.0) * n + jitter, n))
        assert not force_dual_hull(contacts).covers_plane
        assert not moment_labeling(contacts).is_empty
        assert not reuleaux(contacts).is_empty


def test_thin_closure_is_flat_the_tolerance_band_with_the_convex_engine() -> None:
    """The one documented disagreement with ``force_closure``: cones thinner than the tolerance.

    Four frictionless fingers whose normals miss a common point by ``d`` are in form closure
    for every ``d > 0`` (two opposite couples of size ``2 d``). The unit generators then have
    ``s_min / s_max = sqrt(2) d``. The graphical cones are flat below
    ``10 atol sqrt(4) = 2e-8`` (no closure), the convex engine's rank tolerance is
    ``RANK_RTOL = 1e-10``: they agree outside ``1e-10 < sqrt(2) d < 2e-8`` and differ inside.
    """

    def fingers(d: float) -> list[Contact]:
        return [
            Contact([-1.0, d], [1.0, 0.0]),
            Contact([1.0, -d], [-1.0, 0.0]),
            Contact([d, -1.0], [0.0, 1.0]),
            Contact([-d, 1.0], [0.0, -1.0]),
        ]

    for d in (1e-3, 1e-6, 1e-7):  # above the band: both closure
        assert force_dual_hull(fingers(d)).covers_plane and force_closure(fingers(d)).holds
        assert reuleaux(fingers(d)).is_empty and moment_labeling(fingers(d)).is_empty
    for d in (1e-8, 1e-9, 1e-10):  # inside the band: flat here, closure in the engine
        assert not force_dual_hull(fingers(d)).covers_plane and force_closure(fingers(d)).holds
        # flat: the only motions left are the rotations about the near-common point, both ways
        assert reuleaux(fingers(d)).label([0.0, 0.0]) == "+/-"
        assert force_dual_hull(fingers(d), atol=1e-13).covers_plane  # a finer atol decides
    d = 1e-12  # below the band: neither
    assert not force_dual_hull(fingers(d)).covers_plane and not force_closure(fingers(d)).holds


def test_membership_by_line_of_action_is_membership_of_the_wrench() -> None:
    """Figure 5.14: a directed line of action decides like any wrench along it."""
    rng = np.random.default_rng(67)
    for _ in range(40):
        contacts = random_contacts(rng, int(rng.integers(1, 5)), float(rng.choice([0.0, 0.5])))
        regions = (moment_labeling(contacts), force_dual_hull(contacts))
        for w in rng.normal(size=(10, 3)):
            line = line_of_action(w)
            for region in regions:
                assert region.contains_wrench(line) == region.contains_wrench(3.0 * w)


def test_cover_reports_an_nnls_failure(monkeypatch: pytest.MonkeyPatch) -> None:
    import scipy.optimize

    from mechmanip.errors import SolverError

    def fail(*args: object, **kwargs: object) -> None:
        raise RuntimeError("too many iterations")

    monkeypatch.setattr(scipy.optimize, "nnls", fail)
    with pytest.raises(SolverError, match="NNLS"):
        covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]])


def test_cover_certificates_check() -> None:
    rng = np.random.default_rng(17)
    for _ in range(100):
        pts = rng.normal(size=(int(rng.integers(1, 8)), 3))
        cover = covers_oriented_plane(pts)
        assert cover.holds == cone_is_full_space(pts).holds
        unit = pts / np.linalg.norm(pts, axis=1)[:, None]
        if cover.holds:
            assert cover.multipliers is not None and cover.separating_vector is None
            assert np.all(cover.multipliers > 0)
            assert np.allclose(unit.T @ cover.multipliers, 0.0, atol=1e-9)
        else:
            assert cover.separating_vector is not None and cover.multipliers is None
            assert np.all(unit @ cover.separating_vector >= -1e-9)


# ---------------------------------------------------------------------------
# Conversions between the three representations
# ---------------------------------------------------------------------------


def test_supplementary_region_swaps_force_dual_and_moment_labeling() -> None:
    rng = np.random.default_rng(19)
    for _ in range(60):
        contacts = random_contacts(rng, int(rng.integers(1, 5)), float(rng.choice([0.0, 0.5])))
        m, d = moment_labeling(contacts), force_dual_hull(contacts)
        d2 = supplementary_region(m)
        m2 = supplementary_region(d)
        assert d2.kind is RegionKind.FORCE_DUAL and m2.kind is RegionKind.MOMENT_LABELING
        for h in rng.normal(size=(15, 3)):
            assert d2.contains(h) == d.contains(h)
            assert m2.contains(h) == m.contains(h)
        for w in rng.normal(size=(15, 3)):  # the same wrench cone, read three ways
            assert m.contains_wrench(w) == d.contains_wrench(w) == d2.contains_wrench(w)
        for t in rng.normal(size=(15, 3)):
            assert m.contains_twist(t) == d.contains_twist(t)
        # twice is the identity
        back = supplementary_region(supplementary_region(m))
        assert np.allclose(back.generators, m.generators) and np.allclose(back.facets, m.facets)


def test_vertices_of_one_are_edges_of_the_other() -> None:
    """Figures 5.13/5.17: each vertex of the force dual is dual to an edge of the labeling."""
    d = force_dual_hull(ANTIPARALLEL)
    m = moment_labeling(ANTIPARALLEL, box=(-2, 2, -2, 2))
    edges = {round(float(dual_line(OrientedPoint(g)).point_nearest_origin[0]), 12) for g in
             d.generators}  # fmt: skip
    assert edges == {-0.5, 0.5}
    assert np.allclose(m.negative[:, 0].min(), -0.5) and np.allclose(m.negative[:, 0].max(), 0.5)


def test_wrench_and_twist_generators_round_trip() -> None:
    m = moment_labeling(ANTIPARALLEL)
    for w in m.wrench_generators():
        assert m.contains_wrench(w)
    for c in ANTIPARALLEL:
        assert m.contains_wrench(c.normal_wrench())
    d = force_dual_hull(ANTIPARALLEL)
    assert np.allclose(np.sort(d.twist_generators(), axis=0), np.sort(m.twist_generators(), axis=0))


def test_coordinate_maps_invert_the_planar_ones() -> None:
    rng = np.random.default_rng(23)
    for v in rng.normal(size=(20, 3)):
        h = instantaneous_center(v).homogeneous
        t = twists_from_centers(h)
        assert np.allclose(t / np.linalg.norm(t), v / np.linalg.norm(v))
        d = force_dual(v).homogeneous
        w = wrenches_from_duals(d)
        assert np.allclose(w / np.linalg.norm(w), v / np.linalg.norm(v))
    assert twists_from_centers(np.eye(3)).shape == (3, 3)


# ---------------------------------------------------------------------------
# Oriented-plane geometry (section 5.5)
# ---------------------------------------------------------------------------


def test_hull_of_two_points_follows_figure_5_10() -> None:
    box = (-4.0, 4.0, -4.0, 4.0)
    same = oriented_hull([[0, 0, 1], [2, 0, 1]], box=box)
    assert np.allclose(same.positive, [[0, 0], [2, 0]]) and same.negative.shape == (0, 2)
    assert same.ideal.shape == (0, 2)
    # opposite signs: the + ray beyond the + point, the - ray beyond the - point, and the
    # ideal point joining them; the segment between them is not in the hull
    opposite = oriented_hull([[0, 0, 1], [-2, 0, -1]], box=box)
    assert np.allclose(opposite.positive, [[-4, 0], [0, 0]])
    assert np.allclose(opposite.negative, [[2, 0], [4, 0]])
    assert np.allclose(opposite.ideal, [[math.pi, math.pi]])
    assert opposite.label([1.0, 0.0]) == ""
    # antipodes: just the two points
    antipodes = oriented_hull([[1, 1, 1], [-1, -1, -1]], box=box)
    assert np.allclose(antipodes.positive, [[1, 1]]) and np.allclose(antipodes.negative, [[1, 1]])
    assert antipodes.label([1, 1]) == "+/-" and antipodes.label([1.001, 1]) == ""


def test_hull_with_ideal_points_and_the_line_at_infinity() -> None:
    box = (-3.0, 3.0, -3.0, 3.0)
    ray = oriented_hull([[0, 0, 1], [1, 0, 0]], box=box)  # a point and an ideal point: a ray
    assert np.allclose(ray.positive, [[0, 0], [3, 0]]) and np.allclose(ray.ideal, [[0, 0]])
    line = oriented_hull([[1, 0, 0], [0, 1, 0], [-1, -1, 0]], box=box)
    assert line.positive.shape == (0, 2) and np.allclose(line.ideal, [[-math.pi, math.pi]])
    half = oriented_hull([[0, 0, 1], [1, 0, 0], [-1, 0, 0]], box=box)  # a line through the origin
    assert np.allclose(half.positive, [[-3, 0], [3, 0]]) and half.lineality == 1
    whole = oriented_hull([[0, 0, 1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, -1]])
    assert whole.covers_plane and whole.lineality == 3 and whole.dimension == 3
    assert oriented_hull(np.zeros((0, 3))).is_empty


def test_hull_contains_positive_combinations_only() -> None:
    rng = np.random.default_rng(29)
    for _ in range(100):
        pts = rng.normal(size=(int(rng.integers(1, 6)), 3))
        hull = oriented_hull(pts)
        for _ in range(5):
            combo = rng.uniform(0.0, 1.0, size=pts.shape[0]) @ pts
            if np.linalg.norm(combo) > 1e-9:
                assert hull.contains(combo)
        for h in rng.normal(size=(10, 3)):
            assert hull.contains(h) == cone_contains(pts, h).holds


def test_polygons_are_the_labels_inside_the_box() -> None:
    """The clipped polygons agree with point labels (an independent shapely test)."""
    from shapely.geometry import Point, Polygon

    rng = np.random.default_rng(31)
    box = (-3.0, 3.0, -2.0, 2.0)
    for _ in range(40):
        region = oriented_hull(rng.normal(size=(int(rng.integers(2, 5)), 3)), box=box)
        for sign, poly in ((1, region.positive), (-1, region.negative)):
            assert np.all(poly[:, 0] >= box[0] - 1e-9) and np.all(poly[:, 0] <= box[1] + 1e-9)
            assert np.all(poly[:, 1] >= box[2] - 1e-9) and np.all(poly[:, 1] <= box[3] + 1e-9)
            for x, y in poly:
                assert region.contains(sign * np.array([x, y, 1.0]))
            if poly.shape[0] < 3:
                continue
            shape = Polygon(poly)
            assert shape.is_valid and shape.exterior.is_ccw
            for x, y in rng.uniform([box[0], box[2]], [box[1], box[3]], size=(30, 2)):
                if shape.exterior.distance(Point(x, y)) < 1e-6:
                    continue
                assert shape.contains(Point(x, y)) == region.contains(sign * np.array([x, y, 1.0]))


def test_ideal_arcs_are_the_ideal_points_of_the_cone() -> None:
    rng = np.random.default_rng(37)
    for _ in range(80):
        region = oriented_hull(rng.normal(size=(int(rng.integers(1, 5)), 3)))
        for a in rng.uniform(-math.pi, math.pi, size=20):
            inside = any(
                lo - 1e-9 <= a + k * 2 * math.pi <= hi + 1e-9
                for lo, hi in region.ideal
                for k in (-1, 0, 1)
            )
            assert inside == region.contains([math.cos(a), math.sin(a), 0.0])


def test_line_through_and_duality() -> None:
    a, b = OrientedPoint.finite(0, 0), OrientedPoint.finite(1, 1)
    line = oriented_line_through(a, b)
    assert line.side(a) == 0 and line.side(b) == 0 and line.side([0, 1, 1]) == 1
    # the line through two + points is the line of action of a force from a towards b
    w = np.array([1.0, 1.0, 0.0])
    assert np.allclose(line.covector, line_of_action(w).covector)
    assert oriented_line_through([1, 0, 0], [0, 1, 0]).at_infinity
    with pytest.raises(ValidationError):
        oriented_line_through([1, 2, 1], [-1, -2, -1])  # antipodes
    with pytest.raises(ValidationError):
        oriented_line_through([1, 2, 1], [2, 4, 2])


def test_dual_of_a_line_is_at_inverse_distance_exercise_5_6() -> None:
    rng = np.random.default_rng(41)
    for _ in range(30):
        w = rng.normal(size=3)
        line = line_of_action(w)
        p = dual_point(line)
        foot = line.point_nearest_origin
        d = float(np.linalg.norm(foot))
        q = p.euclidean
        assert math.isclose(float(np.linalg.norm(q)), 1.0 / d, rel_tol=1e-9)
        assert math.isclose(float(q @ foot), -1.0, rel_tol=1e-9)  # opposite side, collinear
        assert p.sign == (1 if w[2] > 0 else -1)
        assert same_point(p, force_dual(w))
        # P** = P, and the lines through a point have duals on its dual line
        assert same_point(dual_point(dual_line(p)), p)
        through = oriented_line_through(
            OrientedPoint.finite(*foot), OrientedPoint.finite(*rng.normal(size=2))
        )
        assert abs(dual_line(OrientedPoint.finite(*foot)).side(dual_point(through))) == 0


def test_moment_labels_of_one_contact_figure_2_18() -> None:
    c = Contact([0.0, 0.0], [0.0, 1.0])
    w = c.normal_wrench()
    assert moment_label(w, [-2.0, 5.0]) == "+" and moment_label(w, [2.0, -5.0]) == "-"
    assert moment_label(w, [0.0, -3.0]) == "+/-"
    r = reuleaux([c])
    assert r.label([-2.0, 5.0]) == "+" and r.label([2.0, 5.0]) == "-"
    assert r.label([0.0, 1.0]) == "+/-"
    # left centre, positive rotation: the contact point moves up, away from the finger
    t = twist_from_center(OrientedPoint.finite(-2.0, 0.0), omega=1.0)
    assert t[1] + t[2] * 0.0 > 0


# ---------------------------------------------------------------------------
# Zigzag locus and friction-cone segment (figures 5.18, 6.7)
# ---------------------------------------------------------------------------


def test_zigzag_locus_holds_every_boundary_normal() -> None:
    rng = np.random.default_rng(43)
    poly = np.array([[-1.0, -0.6], [1.4, -0.8], [1.2, 0.9], [-0.3, 1.3]])
    z = zigzag_locus(poly[::-1])  # clockwise input is reordered
    assert np.allclose(z.vertices, poly)
    for _ in range(60):
        i = int(rng.integers(4))
        a, b = poly[i], poly[(i + 1) % 4]
        e = b - a
        n = np.array([-e[1], e[0]]) / np.linalg.norm(e)
        p = a + rng.uniform() * e
        assert z.contains_normal(p, n)
        assert not z.contains_normal(p, -n)
        # a vertex finger: any normal between the two edge normals
        j = (i + 1) % 4
        e2 = poly[(j + 1) % 4] - poly[j]
        n2 = np.array([-e2[1], e2[0]]) / np.linalg.norm(e2)
        s = rng.uniform()
        between = (1 - s) * n + s * n2
        assert z.contains_normal(poly[j], between / np.linalg.norm(between))
    assert not z.contains_normal([0.0, 0.0], [0.0, 1.0])  # an interior point is no contact
    assert z.sample(5).shape == (40, 3)


def test_zigzag_rejects_bad_polygons() -> None:
    with pytest.raises(ValidationError):
        zigzag_locus([[0, 0], [1, 0]])
    with pytest.raises(ValidationError):
        zigzag_locus([[0, 0], [2, 0], [1, 0.2], [2, 2], [0, 2]])  # reflex vertex
    with pytest.raises(ValidationError):
        zigzag_locus([[0, 0], [1, 1], [2, 2]])
    with pytest.raises(ShapeError):
        zigzag_locus([[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_friction_cone_segment_figure_6_7() -> None:
    c = Contact([1.0, -1.0], [0.0, 1.0], mu=0.5)
    seg = friction_cone_segment(c, box=(-3, 3, -3, 3))
    ends = [force_dual(w).euclidean for w in c.wrench_generators()]
    assert np.allclose(np.sort(seg.positive, axis=0), np.sort(np.array(ends), axis=0))
    # every force in the friction cone has its dual on the segment, forces outside do not
    for angle in np.linspace(-math.atan(0.5), math.atan(0.5), 9):
        f = np.array([-math.sin(angle), math.cos(angle)])
        assert seg.contains(force_dual(c.force_wrench(f)))
    f = np.array([-math.sin(0.6), math.cos(0.6)])
    assert not seg.contains(force_dual(c.force_wrench(f)))
    frictionless = friction_cone_segment(Contact([1.0, -1.0], [0.0, 1.0]), box=(-3, 3, -3, 3))
    assert frictionless.positive.shape == (1, 2)
    with pytest.raises(ValidationError):
        friction_cone_segment(Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]))


# ---------------------------------------------------------------------------
# Book examples
# ---------------------------------------------------------------------------


def test_two_antiparallel_contacts_figures_2_19a_5_13_5_17() -> None:
    r = reuleaux(ANTIPARALLEL, box=(-2, 2, -2, 2))
    assert r.positive.shape == (0, 2)
    assert np.allclose(r.negative, [[-0.5, -2], [0.5, -2], [0.5, 2], [-0.5, 2]])
    assert np.allclose(r.ideal, [[-math.pi / 2, -math.pi / 2], [math.pi / 2, math.pi / 2]])
    # the two ideal centres are the sideways translations -x and +x, perpendicular to the
    # normals (velocity of the body point at the origin for a unit rotation about a far centre)
    for (a, _), vx in zip(r.ideal, (-1.0, 1.0), strict=True):
        far = 1e6 * np.array([math.cos(a), math.sin(a)])
        v = np.array([far[1], -far[0]]) / 1e6  # omega k x (0 - c), omega = 1, scaled
        assert np.allclose(v, [vx, 0.0], atol=1e-9)
        assert np.allclose(twists_from_centers([math.cos(a), math.sin(a), 0.0]), [vx, 0.0, 0.0])
    d = force_dual_hull(ANTIPARALLEL, box=(-3, 3, -3, 3))
    assert np.allclose(d.negative, [[-2, 0], [2, 0]]) and d.positive.shape == (0, 2)
    # figure 5.14a: upward forces to the left of the strip, downward to the right
    m = moment_labeling(ANTIPARALLEL)
    for x0 in (-3.0, -0.5, 0.0, 0.4, 0.5, 2.0):
        up = np.array([0.0, 1.0, x0])  # force +y along x = x0
        assert m.contains_wrench(up) == (x0 <= -0.5)
        assert m.contains_wrench(-up) == (x0 >= 0.5)
    assert m.contains_wrench([0.0, 0.0, -1.0]) and not m.contains_wrench([0.0, 0.0, 1.0])


def test_triangle_three_contacts_figures_2_19b_5_17() -> None:
    contacts = [edge_contact(i) for i in range(3)]
    r = reuleaux(contacts)
    assert r.negative.shape == (0, 2) and r.positive.shape == (3, 2) and not np.any(r.ideal)
    lines = [line_of_action(c.normal_wrench()).covector for c in contacts]
    corners = []
    for i in range(3):
        h = np.cross(lines[i], lines[(i + 1) % 3])
        corners.append(h[:2] / h[2])
    for v in r.positive:
        assert min(float(np.linalg.norm(v - c)) for c in corners) < 1e-9
    d = force_dual_hull(contacts)
    assert not d.covers_plane and d.generators.shape[0] == 3


def test_block_on_table_figure_6_8() -> None:
    block = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.5), Contact([1.0, 0.0], [0.0, 1.0], mu=0.5)]
    m = moment_labeling(block)
    d = force_dual_hull(block)
    for push in (0.0, 0.2, 0.45, 0.55, 0.8, -0.3, -0.6):
        # gravity (0, -1) through the centre of mass (0, 0.5) plus a push (push, 0) at (-1, 0.5)
        load = np.array([push, -1.0, -0.5 * push])
        balanced = equilibrium(block, load).holds
        assert balanced == (abs(push) <= 0.5)
        assert m.contains_wrench(-load) == balanced == d.contains_wrench(-load)


def test_frictional_triangle_in_force_closure_figure_6_10() -> None:
    grasp = [edge_contact(i, mu=0.5) for i in range(3)]
    m = moment_labeling(grasp)
    assert m.is_empty and m.positive.shape == (0, 2) and m.negative.shape == (0, 2)
    assert m.ideal.shape == (0, 2) and force_dual_hull(grasp).covers_plane
    assert force_closure(grasp).holds
    frictionless = moment_labeling([edge_contact(i) for i in range(3)])
    assert not frictionless.is_empty


def test_wedged_and_jammed_pegs_figures_7_28_7_29() -> None:
    # wedging = force closure: each friction cone contains the other's base (Nguyen),
    # i.e. the line between the contacts is strictly within atan(mu) of the normals: depth < 2 mu
    for depth in (0.2, 0.5, 0.9, 0.999, 1.001, 1.1, 3.0):
        wedged = force_dual_hull(peg(depth)).covers_plane
        assert wedged == (depth < 1.0) == force_closure(peg(depth)).holds
        assert moment_labeling(peg(depth)).is_empty == wedged
    jammed = moment_labeling(peg(3.0), box=(-6, 4, -6, 4))
    # Simunovic's point P, where the upper edges of the two friction cones meet, is a vertex
    p = np.array([-3.0, -1.0])
    assert min(float(np.linalg.norm(v - p)) for v in jammed.negative) < 1e-9
    # a downward insertion force along x = x0 jams (is balanced) iff it passes left of P
    d = force_dual_hull(peg(3.0))
    for x0 in (-5.0, -3.0, -2.9, 0.0, 3.0):
        insertion = np.array([0.0, -1.0, -x0])
        jams = equilibrium(peg(3.0), insertion).holds
        assert jams == (x0 <= -3.0)
        assert jammed.contains_wrench(-insertion) == jams
        # figure 7.29: the dual of the balanced wrench lies in the region of opposite sign
        assert d.contains(-force_dual(insertion).homogeneous) == jams


def test_irreducible_closure_arrangements_figure_5_19() -> None:
    for name, pts in closure_arrangements().items():
        assert covers_oriented_plane(pts).holds, name
        for i in range(len(pts)):
            assert not covers_oriented_plane(np.delete(pts, i, axis=0)).holds, (name, i)


# ---------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------


def test_bad_input_is_rejected() -> None:
    with pytest.raises(ValidationError):
        reuleaux([])
    with pytest.raises(ValidationError):
        reuleaux([Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])])
    with pytest.raises(ValidationError):
        moment_labeling([Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])])
    with pytest.raises(ValidationError):
        reuleaux(ANTIPARALLEL, box=(1, 0, 0, 1))
    with pytest.raises(ShapeError):
        reuleaux(ANTIPARALLEL, box=(0, 1, 0))
    with pytest.raises(ShapeError):
        moment_labeling([[1.0, 0.0]])
    with pytest.raises(ValidationError):
        oriented_hull([[0, 0, 1]], atol=-1.0)
    with pytest.raises(ValidationError):
        oriented_hull([[0, 0, 1]]).contains([0, 0, 0])
    with pytest.raises(ValidationError):
        OrientedLine([0.0, 0.0, 0.0])
    with pytest.raises(ValidationError):
        line_of_action([0.0, 0.0, 0.0])
    with pytest.raises(ValidationError):
        _ = OrientedLine([0.0, 0.0, 1.0]).direction
    with pytest.raises(ValidationError):
        supplementary_region("region")  # type: ignore[arg-type]
    with pytest.raises(NormalError):
        Contact([0.0, 0.0], [0.0, 2.0])
    with pytest.raises(ValidationError, match=r"non-zero homogeneous triples.*row 1"):
        oriented_hull([[1, 0, 1], [0, 0, 0]])  # (0, 0, 0) is no point of the oriented plane
    with pytest.raises(ValidationError, match="non-zero homogeneous triples"):
        covers_oriented_plane([OrientedPoint.finite(1, 0), [0.0, 0.0, 0.0]])
    assert moment_labeling([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).contains_wrench([0.0, 2.0, 0.0])
    with pytest.raises(ValidationError, match="non-zero planar wrench"):
        moment_label([0.0, 0.0, 0.0], [1.0, 0.0])
    with pytest.raises(ValidationError, match="non-zero normal"):
        zigzag_locus(SQUARE).contains_normal([0.0, -1.0], [0.0, 0.0])


def test_reuleaux_labels_from_contact_velocities_on_a_grid() -> None:
    """Independent of any cone code: a ``+`` centre is one whose counter-clockwise rotation
    moves no contact point into its finger, ``v(p) = omega k x (p - c)``, ``n . v >= 0``.

    Contacts, normals and centres on a coarse grid put many centres exactly on normals and
    many normals through one point: the closed region must hold those boundary centres.
    """
    rng = np.random.default_rng(61)
    checked = boundary = 0
    for _ in range(150):
        contacts = []
        for _ in range(int(rng.integers(1, 6))):
            a = float(rng.integers(0, 8)) * math.pi / 4.0
            contacts.append(
                Contact(rng.integers(-2, 3, 2).astype(float), [math.cos(a), math.sin(a)])
            )
        region = reuleaux(contacts)
        for c in rng.integers(-6, 7, size=(8, 2)) / 2.0:
            expected = ""
            for sign, text in ((1.0, "+"), (-1.0, "-")):
                speeds = []
                for k in contacts:
                    r = k.point - c
                    v = sign * np.array([-r[1], r[0]])  # omega k x r
                    speeds.append(float(k.normal @ v))
                if min(speeds) >= -1e-12:
                    expected = "+/-" if expected else text
                boundary += abs(min(speeds)) <= 1e-12
            assert region.label(c) == expected, (contacts, c)
            checked += 1
    assert checked == 1200 and boundary > 50


@pytest.mark.parametrize(
    ("old", "new_module", "new"),
    [
        ("line_through", "mechmanip.graphical", "oriented_line_through"),
        ("twist_of_center", "mechmanip.planar", "twists_from_centers"),
        ("wrench_of_dual", "mechmanip.planar", "wrenches_from_duals"),
    ],
)
def test_renamed_graphical_names_warn(old: str, new_module: str, new: str) -> None:
    import importlib

    import mechmanip.graphical as graphical

    with pytest.warns(DeprecationWarning, match=f"graphical.{old} is deprecated"):
        value = getattr(graphical, old)
    assert value is getattr(importlib.import_module(new_module), new)


def test_oriented_and_spatial_line_through_are_different_names() -> None:
    """Issue 15: one meaning per name (two oriented points vs a point and a direction)."""
    import mechmanip.graphical as graphical
    from mechmanip import spatial

    assert "line_through" not in graphical.__all__ and "line_through" in spatial.__all__
    assert oriented_line_through([0, 0, 1], [1, 0, 1]).direction.tolist() == [1.0, 0.0]
    assert spatial.line_through([0, 0, 0], [1, 0, 0]).moment.tolist() == [0.0, 0.0, 0.0]


def test_plane_cover_follows_the_result_protocol() -> None:
    from mechmanip.results import Status

    yes = covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1], [0, 0, -1]])
    no = covers_oriented_plane([[1, 0, 1], [0, 1, 1], [-1, -1, 1]])
    assert yes.status is Status.HOLDS and no.status is Status.FAILS and no.decided
    assert yes.stats.solver == "nnls" and no.stats.solver == "facets"
    with pytest.warns(DeprecationWarning, match="separating_vector"):
        assert no.escape is no.separating_vector
