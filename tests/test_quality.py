"""Ferrari-Canny epsilon (L1 and L-infinity): book cases, references and invariants."""

from __future__ import annotations

import dataclasses
import itertools

import cvxpy as cp
import numpy as np
import pytest
from scipy.spatial import ConvexHull

from mechmanip import Contact, ShapeError, ValidationError
from mechmanip.convex.closure import force_closure
from mechmanip.convex.quality import FerrariCannyResult, ferrari_canny
from mechmanip.results import SolverStats, Status

F = Contact.frictionless
#: figure 5.8 (signs restored): wrenches (0,1,-1), (1,0,1), (0,-1,-1), (-1,0,1)
SQUARE = [F([-1, -1], [0, 1]), F([-1, -1], [1, 0]), F([1, 1], [0, -1]), F([1, 1], [-1, 0])]


# ----------------------------------------------------------------------------
# helpers: random grasps and independent references
# ----------------------------------------------------------------------------


def _planar_grasp(rng: np.random.Generator, n: int) -> list[Contact]:
    ang = rng.uniform(0, 2 * np.pi, n)
    pts = np.column_stack([np.cos(ang), np.sin(ang)]) * rng.uniform(0.5, 1.5, (n, 1))
    nang = ang + np.pi + rng.normal(0, 0.6, n)
    normals = np.column_stack([np.cos(nang), np.sin(nang)])
    mus = np.where(rng.random(n) < 0.3, 0.0, rng.uniform(0, 0.6, n))
    return [Contact(p, q, mu=float(m)) for p, q, m in zip(pts, normals, mus, strict=True)]


def _spatial_grasp(rng: np.random.Generator, n: int, mu: float | None = None) -> list[Contact]:
    out = []
    for _ in range(n):
        q = rng.normal(size=3)
        q /= np.linalg.norm(q)
        normal = -q + 0.5 * rng.normal(size=3)
        normal /= np.linalg.norm(normal)
        m = float(rng.uniform(0, 0.6)) if mu is None else mu
        out.append(Contact(q * rng.uniform(0.5, 1.5), normal, mu=m))
    return out


def _closure_grasp(rng: np.random.Generator, maker, *args) -> list[Contact]:
    for _ in range(1000):
        grasp = maker(rng, *args)
        if force_closure(grasp).holds:
            return grasp
    raise AssertionError("no closure grasp drawn")


def _rows(result: FerrariCannyResult) -> np.ndarray:
    return np.asarray(result.wrenches).T


def _blocks(result: FerrariCannyResult) -> list[np.ndarray]:
    g = _rows(result)
    return [g[result.owner == i] for i in range(int(result.owner.max()) + 1)]


def _support(result: FerrariCannyResult, a: np.ndarray) -> float:
    """Reference support function h_P(a) of the L1 or L-infinity set of a result."""
    if result.norm == "L1":
        return float(np.max(_rows(result) @ a))
    return sum(max(0.0, float(np.max(b @ a))) for b in _blocks(result))


def _brute_linf(blocks: list[np.ndarray]) -> float:
    """Reference: hull of all prod(k_i + 1) sums, no pruning."""
    summands = [np.vstack((np.zeros(b.shape[1]), b)) for b in blocks]
    sums = np.array([np.sum(choice, axis=0) for choice in itertools.product(*summands)])
    hull = ConvexHull(sums)
    return float(np.min(-hull.equations[:, -1]))


def _distance_to_hull(points: np.ndarray) -> float:
    """Reference: distance from the origin to conv(points) by a cvxpy QP."""
    lam = cp.Variable(points.shape[0], nonneg=True)
    problem = cp.Problem(cp.Minimize(cp.sum_squares(points.T @ lam)), [cp.sum(lam) == 1])
    problem.solve()
    return float(np.linalg.norm(points.T @ lam.value))


def _rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


# ----------------------------------------------------------------------------
# hand-computed cases
# ----------------------------------------------------------------------------


def test_square_l1_epsilon_is_distance_to_tetrahedron_facets() -> None:
    # facets of conv{(0,1,-1), (1,0,1), (0,-1,-1), (-1,0,1)}: normals (+-2,0,-1)/sqrt5 and
    # (0,+-2,1)/sqrt5, all at distance 1/sqrt5 (e.g. (2,0,-1).(0,1,-1)/sqrt5 = 1/sqrt5);
    # the book's value is about the square's centre (the centroid) with unit length scale
    r = ferrari_canny(SQUARE, length_scale=1.0)
    assert r.status is Status.CLOSURE and r.holds and r.exact_hull
    assert r.epsilon == pytest.approx(1 / np.sqrt(5), abs=1e-12)
    np.testing.assert_allclose(r.facet_offsets, np.full(4, 1 / np.sqrt(5)), atol=1e-12)
    normals = np.array([[2, 0, -1], [-2, 0, -1], [0, 2, 1], [0, -2, 1]]) / np.sqrt(5)
    assert np.min(np.linalg.norm(normals - r.worst_direction, axis=1)) < 1e-12
    np.testing.assert_allclose(
        np.sort(r.wrenches, axis=1), np.sort([[0, 1, 0, -1], [1, 0, -1, 0], [-1, 1, -1, 1]])
    )


@pytest.mark.parametrize("s", [0.5, 2.0, 3.0])
def test_square_length_scale_matches_hand_formula(s: float) -> None:
    # moments divided by s: facet (2, 0, -s) . (0, 1, -1/s) = 1, so epsilon = 1 / sqrt(4 + s^2)
    r = ferrari_canny(SQUARE, length_scale=s)
    assert r.epsilon == pytest.approx(1 / np.sqrt(4 + s * s), abs=1e-12)
    assert r.length_scale == s and r.reference.tolist() == [0.0, 0.0]


def test_square_default_scale_is_the_radius_at_every_size() -> None:
    # radius sqrt(2) about the centroid: epsilon = 1 / sqrt(4 + 2); the square scaled
    # by 10 scored 0.499 (moments about the origin, scale 1) instead of the unscaled 0.447
    for k in (1e-12, 1e-3, 1.0, 10.0, 1e3, 1e12):
        big = [F(k * np.asarray(c.point), c.normal) for c in SQUARE]
        # L-inf: h(+-e1) = h(+-e2) = 1 still bound the zonotope, the other facets are farther
        for norm, value in (("L1", 1 / np.sqrt(6)), ("Linf", 1.0)):
            r = ferrari_canny(big, norm=norm)
            assert r.epsilon == pytest.approx(value, rel=1e-9), (k, norm)
            assert r.length_scale == pytest.approx(k * np.sqrt(2), rel=1e-15)
    assert ferrari_canny(SQUARE, length_scale=1.0, norm="Linf").epsilon == pytest.approx(1.0)


@pytest.mark.parametrize("method", ["support", "hull"])
def test_square_linf_epsilon_is_zonotope_facet_distance(method: str) -> None:
    # P_inf = sum of segments [0, w_k], a zonotope; its facet normals are w_i x w_j.
    # (0,1,-1) x (0,-1,-1) = (-2,0,0): h(+-e1) = 1; (1,0,1) x (-1,0,1) ~ e2: h = 1;
    # the other four pairs give normals like (1,-1,-1)/sqrt3 with h = 2/sqrt3 > 1.
    r = ferrari_canny(SQUARE, norm="Linf", method=method, length_scale=1.0)
    assert r.holds and r.norm == "Linf"
    assert r.epsilon == pytest.approx(1.0, abs=1e-12)
    axes = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    assert np.min(np.linalg.norm(axes - r.worst_direction, axis=1)) < 1e-9
    assert r.exact_hull is (method == "hull")


def test_single_finger_signed_distance_is_negative() -> None:
    r = ferrari_canny([F([0, 0], [0, 1])])
    assert r.status is Status.DEGENERATE and r.degenerate and not r.holds
    assert r.epsilon == pytest.approx(-1.0, abs=1e-12)
    np.testing.assert_allclose(r.worst_direction, [0, -1, 0], atol=1e-12)
    # two parallel pushes at x = +-1: segment (0,1,-1)-(0,1,1), nearest point (0,1,0)
    two = ferrari_canny([F([1, 0], [0, 1]), F([-1, 0], [0, 1])])
    assert two.degenerate and two.epsilon == pytest.approx(-1.0, abs=1e-12)
    # L-infinity set contains 0: epsilon is 0, never negative
    assert ferrari_canny([F([0, 0], [0, 1])], norm="Linf").epsilon == 0.0


def test_antipodal_frictionless_pair_is_flat_with_zero_epsilon() -> None:
    r = ferrari_canny([F([1, 0], [-1, 0]), F([-1, 0], [1, 0])])
    assert r.status is Status.DEGENERATE and r.epsilon == 0.0 and r.rank == 1
    # the worst direction is normal to the flat set: h(a) = 0
    assert np.max(np.abs(_rows(r) @ r.worst_direction)) < 1e-12
    assert r.facet_normals.shape == (0, 3)


def test_pinwheel_is_outside_with_reference_distance() -> None:
    # figure 5.8 moved to a pinwheel: every moment positive, the origin is outside
    pin = [F([1, -1], [0, 1]), F([1, 1], [-1, 0]), F([-1, 1], [0, -1]), F([-1, -1], [1, 0])]
    r = ferrari_canny(pin)
    assert not force_closure(pin).holds
    assert r.epsilon < 0 and not r.holds
    assert r.epsilon == pytest.approx(-_distance_to_hull(_rows(r)), abs=1e-6)
    # all moments are 1 (divided by the radius sqrt 2) and the forces sum to 0
    assert r.epsilon == pytest.approx(-(0.5**0.5), abs=1e-12)
    assert ferrari_canny(pin, length_scale=1.0).epsilon == pytest.approx(-1.0, abs=1e-12)
    assert ferrari_canny(pin, norm="Linf").epsilon == 0.0


# ----------------------------------------------------------------------------
# agreement with force closure and with references
# ----------------------------------------------------------------------------


def test_epsilon_positive_iff_force_closure_planar(rng: np.random.Generator) -> None:
    seen = {True: 0, False: 0}
    for _ in range(300):
        grasp = _planar_grasp(rng, int(rng.integers(1, 6)))
        holds = force_closure(grasp).holds
        for norm in ("L1", "Linf"):
            r = ferrari_canny(grasp, norm=norm)
            if abs(r.epsilon) > 1e-7:
                assert (r.epsilon > 0) == holds == r.holds
                seen[holds] += 1
    assert min(seen.values()) > 100


def test_epsilon_positive_iff_force_closure_spatial(rng: np.random.Generator) -> None:
    seen = {True: 0, False: 0}
    for k in range(120):
        grasp = _spatial_grasp(rng, int(rng.integers(2, 6)), mu=0.8 if k % 3 == 0 else None)
        holds = force_closure(grasp).holds
        for norm in ("L1", "Linf"):
            r = ferrari_canny(grasp, norm=norm)
            if abs(r.epsilon) > 1e-7:
                assert (r.epsilon > 0) == holds == r.holds
                seen[holds] += 1
    assert min(seen.values()) > 20


def test_l1_matches_independent_hull_and_distance(rng: np.random.Generator) -> None:
    inside = outside = 0
    for _ in range(60):
        grasp = _planar_grasp(rng, int(rng.integers(3, 6)))
        r = ferrari_canny(grasp)
        g = _rows(r)
        if r.status is Status.CLOSURE:
            hull = ConvexHull(g)
            assert r.epsilon == pytest.approx(float(np.min(-hull.equations[:, -1])), abs=1e-10)
            inside += 1
        elif r.epsilon < -1e-6:
            assert r.epsilon == pytest.approx(-_distance_to_hull(g), abs=1e-6)
            outside += 1
        # epsilon is the support value along the worst direction, a unit vector
        assert np.linalg.norm(r.worst_direction) == pytest.approx(1.0, abs=1e-12)
        assert r.epsilon == pytest.approx(_support(r, r.worst_direction), abs=1e-9)
    assert inside > 5 and outside > 5


def test_linf_matches_brute_force_minkowski_sum(rng: np.random.Generator) -> None:
    for _ in range(15):
        grasp = _closure_grasp(rng, _planar_grasp, 4)
        support = ferrari_canny(grasp, norm="Linf")
        hull = ferrari_canny(grasp, norm="Linf", method="hull")
        reference = _brute_linf(_blocks(support))
        assert support.epsilon == pytest.approx(reference, abs=1e-9)
        assert hull.epsilon == pytest.approx(reference, abs=1e-9)
    for _ in range(3):  # spatial, 3 contacts x 4 edges: 125 sums in 6-D
        grasp = _closure_grasp(rng, _spatial_grasp, 3, 0.9)
        support = ferrari_canny(grasp, norm="Linf", edges=4)
        reference = _brute_linf(_blocks(support))
        assert support.epsilon == pytest.approx(reference, abs=1e-9)
        assert support.gap <= 1e-8


def test_linf_support_expansion_certificate(rng: np.random.Generator) -> None:
    grasp = _closure_grasp(rng, _spatial_grasp, 4, 0.6)
    r = ferrari_canny(grasp, norm="Linf")
    blocks = _blocks(r)
    # epsilon is h(a) at the worst direction: sum over contacts of max(0, max_j a . g_ij)
    assert r.epsilon == pytest.approx(_support(r, r.worst_direction), abs=1e-12)
    assert len(blocks) == 4
    # the inner polytope's points are sums of per-contact choices, inside P_inf, and every
    # point satisfies every facet inequality; its nearest facet is at epsilon (within gap)
    assert np.all(r.points @ r.worst_direction <= r.epsilon + 1e-9)
    assert np.max(r.points @ r.facet_normals.T - r.facet_offsets) < 1e-8
    assert float(np.min(r.facet_offsets)) == pytest.approx(r.epsilon, abs=1e-8)
    assert r.stats.iterations > 0 and not r.exact_hull


def test_linf_contains_l1(rng: np.random.Generator) -> None:
    checked = 0
    for k in range(80):
        grasp = (
            _planar_grasp(rng, int(rng.integers(2, 6))) if k % 4 else _spatial_grasp(rng, 4, mu=0.7)
        )
        l1 = ferrari_canny(grasp)
        linf = ferrari_canny(grasp, norm="Linf")
        assert linf.epsilon >= l1.epsilon - 1e-12
        assert linf.epsilon >= 0.0
        if l1.holds:  # P_inf is inside n * conv({0} u G) = n * P_1
            assert linf.epsilon <= len(grasp) * l1.epsilon + 1e-12
            checked += 1
    assert checked > 10


def test_duplicating_contacts_separates_the_norms() -> None:
    # L1: the union of generators is unchanged; L-inf: the Minkowski sum doubles
    doubled = SQUARE + SQUARE
    assert ferrari_canny(doubled, length_scale=1).epsilon == pytest.approx(0.2**0.5, abs=1e-12)
    assert ferrari_canny(doubled, norm="Linf", length_scale=1).epsilon == pytest.approx(2.0)


# ----------------------------------------------------------------------------
# invariance
# ----------------------------------------------------------------------------


def test_planar_rigid_motion_with_reference_point(rng: np.random.Generator) -> None:
    for _ in range(10):
        grasp = _closure_grasp(rng, _planar_grasp, 4)
        centre = rng.normal(size=2)
        th = rng.uniform(0, 2 * np.pi)
        rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        shift = rng.normal(size=2) * 3
        moved = [Contact(rot @ c.point + shift, rot @ c.normal, mu=c.mu) for c in grasp]
        for norm in ("L1", "Linf"):
            before = ferrari_canny(grasp, norm=norm, origin=centre)
            after = ferrari_canny(moved, norm=norm, origin=rot @ centre + shift)
            assert after.epsilon == pytest.approx(before.epsilon, abs=1e-10)
            # the worst direction moves with the grasp: the support there is still epsilon
            rotated = np.append(rot @ before.worst_direction[:2], before.worst_direction[2])
            assert _support(after, rotated) == pytest.approx(after.epsilon, abs=1e-9)
        # without moving the reference point the moments change, and so does epsilon
        fixed = ferrari_canny(moved, origin=centre)
        assert abs(fixed.epsilon - ferrari_canny(grasp, origin=centre).epsilon) > 1e-6


def test_spatial_rigid_motion_with_reference_point(rng: np.random.Generator) -> None:
    for _ in range(4):
        # frictionless: no pyramid, so any rotation is exact
        grasp = [F(c.point, c.normal) for c in _spatial_grasp(rng, 9, mu=0.0)]
        if not force_closure(grasp).holds:
            continue
        rot, shift, centre = _rotation(rng), rng.normal(size=3), rng.normal(size=3)
        moved = [F(rot @ c.point + shift, rot @ c.normal) for c in grasp]
        for norm in ("L1", "Linf"):
            before = ferrari_canny(grasp, norm=norm, origin=centre)
            after = ferrari_canny(moved, norm=norm, origin=rot @ centre + shift)
            assert after.epsilon == pytest.approx(before.epsilon, abs=1e-9)
    # with friction pyramids (oriented by the frame): translations are exact
    grasp = _closure_grasp(rng, _spatial_grasp, 4, 0.6)
    shift = np.array([3.0, -2.0, 5.0])
    moved = [Contact(c.point + shift, c.normal, mu=c.mu) for c in grasp]
    ref = np.array([0.1, 0.2, 0.3])
    for norm in ("L1", "Linf"):
        before = ferrari_canny(grasp, norm=norm, origin=ref)
        after = ferrari_canny(moved, norm=norm, origin=shift + ref)
        assert after.epsilon == pytest.approx(before.epsilon, abs=1e-9)


def test_scaling_is_normalised_away(rng: np.random.Generator) -> None:
    grasp = _closure_grasp(rng, _planar_grasp, 4)
    base = {norm: ferrari_canny(grasp, norm=norm).epsilon for norm in ("L1", "Linf")}
    # normals given with any length are normalised: generators have unit normal force
    scaled = [Contact.from_direction(c.point, 7.5 * c.normal, mu=c.mu) for c in grasp]
    # scaling the geometry by s and the length scale by s changes nothing
    big = [Contact(4.0 * c.point, c.normal, mu=c.mu) for c in grasp]
    for norm in ("L1", "Linf"):
        assert ferrari_canny(scaled, norm=norm).epsilon == pytest.approx(base[norm], abs=1e-12)
        one = ferrari_canny(grasp, norm=norm, length_scale=1.0, origin=[0, 0]).epsilon
        assert ferrari_canny(
            big, norm=norm, length_scale=4.0, origin=[0, 0]
        ).epsilon == pytest.approx(one, abs=1e-10)
    normal_parts = [float(np.asarray(ferrari_canny([c]).wrenches)[:2, 0] @ c.normal) for c in grasp]
    np.testing.assert_allclose(normal_parts, 1.0, atol=1e-12)


# ----------------------------------------------------------------------------
# result object and validation
# ----------------------------------------------------------------------------


def test_result_is_frozen_and_compares_by_value() -> None:
    r = ferrari_canny(SQUARE)
    for name in (
        "worst_direction",
        "points",
        "facet_normals",
        "facet_offsets",
        "wrenches",
        "owner",
    ):
        assert not getattr(r, name).flags.writeable
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.epsilon = 1.0  # type: ignore[misc]
    again = ferrari_canny(SQUARE)
    untimed = SolverStats("qhull", "ok")
    assert dataclasses.replace(r, stats=untimed) == dataclasses.replace(again, stats=untimed)
    assert r.stats.seconds >= 0.0 and r.gap <= 1e-9


def test_invalid_arguments_raise_validation_errors() -> None:
    with pytest.raises(ValidationError, match="norm"):
        ferrari_canny(SQUARE, norm="L2")
    with pytest.raises(ValidationError, match="method"):
        ferrari_canny(SQUARE, norm="Linf", method="qhull")
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValidationError, match="length_scale"):
            ferrari_canny(SQUARE, length_scale=bad)
    with pytest.warns(DeprecationWarning, match="length_scale"):
        assert ferrari_canny(SQUARE, torque_scale=1.0).epsilon == pytest.approx(0.2**0.5)
    with pytest.warns(DeprecationWarning), pytest.raises(ValidationError, match="not both"):
        ferrari_canny(SQUARE, torque_scale=1.0, length_scale=2.0)
    with pytest.raises(ShapeError, match="origin"):
        ferrari_canny(SQUARE, origin=[0.0, 0.0, 0.0])
    with pytest.raises(ValidationError, match="at least one contact"):
        ferrari_canny([])
    with pytest.raises(ValidationError, match="edges"):
        ferrari_canny(_spatial_grasp(np.random.default_rng(1), 3), edges=2)


def test_quality_results_follow_the_protocol_and_old_names_warn() -> None:
    import mechmanip.convex.quality as module

    r = ferrari_canny(SQUARE, norm="Linf")
    assert r.status is Status.CLOSURE is Status.HOLDS and r.holds
    assert r.stats.solver == "support-expansion" and r.stats.iterations >= 0
    assert ferrari_canny(SQUARE).stats.solver == "qhull"
    with pytest.warns(DeprecationWarning, match="QualityStatus"):
        assert module.QualityStatus is Status
    with pytest.warns(DeprecationWarning, match="iterations"):
        assert r.iterations == r.stats.iterations
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert r.seconds == r.stats.seconds


# ----------------------------------------------------------------------------
# reference point and length scale; the boundary
# ----------------------------------------------------------------------------


def _reference_l1(grasp: list[Contact]) -> float:
    """Independent L1 epsilon: moments about the centroid over the radius, scipy's hull."""
    pts = np.array([c.point for c in grasp])
    centre = pts.mean(axis=0)
    radius = float(np.max(np.linalg.norm(pts - centre, axis=1)))
    rows = []
    for c in grasp:
        t = np.array([-c.normal[1], c.normal[0]])
        for f in (c.normal - c.mu * t, c.normal + c.mu * t) if c.mu > 0 else (c.normal,):
            r = c.point - centre
            rows.append([f[0], f[1], (r[0] * f[1] - r[1] * f[0]) / radius])
    hull = ConvexHull(np.array(rows))
    return float(np.min(-hull.equations[:, -1]))


def test_triangle_scores_the_same_with_the_frame_at_a_corner_or_at_the_centroid() -> None:
    from mechmanip.convex.examples import triangle_grasp

    corner = triangle_grasp(0.5)  # the frame's origin is the vertex (0, 0)
    centroid = np.array([5.0, 3.0]) / 3.0
    centred = [Contact(c.point - centroid, c.normal, mu=c.mu) for c in corner]
    for norm in ("L1", "Linf"):
        a, b = ferrari_canny(corner, norm=norm), ferrari_canny(centred, norm=norm)
        assert a.epsilon > 0.0
        assert b.epsilon == pytest.approx(a.epsilon, rel=1e-12)
        np.testing.assert_allclose(a.reference - b.reference, centroid, atol=1e-12)
    assert ferrari_canny(corner).epsilon == pytest.approx(_reference_l1(corner), abs=1e-12)


def test_translated_rotated_scaled_grasps_keep_epsilon(rng: np.random.Generator) -> None:
    checked = 0
    for _ in range(25):
        grasp = _closure_grasp(rng, _planar_grasp, int(rng.integers(3, 6)))
        base = {norm: ferrari_canny(grasp, norm=norm).epsilon for norm in ("L1", "Linf")}
        assert base["L1"] == pytest.approx(_reference_l1(grasp), rel=1e-9)
        # (a grasp of size 1e-3 at 1e3 has lost 1e-10 of its own coordinates: not tested)
        for shift, k in ((1e6, 1.0), (0.0, 1e-12), (0.0, 1e12), (10.0, 1e-3), (-1e6, 1e3)):
            th = rng.uniform(0, 2 * np.pi)
            rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
            offset = shift * rng.uniform(-1, 1, 2)
            moved = [Contact(k * rot @ c.point + offset, rot @ c.normal, mu=c.mu) for c in grasp]
            for norm in ("L1", "Linf"):
                r = ferrari_canny(moved, norm=norm)
                assert r.epsilon == pytest.approx(base[norm], rel=1e-9), (shift, k, norm)
                assert r.length_scale == pytest.approx(k * ferrari_canny(grasp).length_scale)
                checked += 1
    assert checked == 250
    # spatial, frictionless (no frame-oriented pyramid): translated 1e6, rotated, scaled
    for _ in range(4):
        grasp = [F(c.point, c.normal) for c in _spatial_grasp(rng, 9, mu=0.0)]
        if not force_closure(grasp).holds:
            continue
        base_eps = ferrari_canny(grasp).epsilon
        rot = _rotation(rng)
        for shift, k in ((1e6, 1.0), (0.0, 1e-12), (0.0, 1e12)):
            moved = [F(k * rot @ c.point + shift, rot @ c.normal) for c in grasp]
            assert ferrari_canny(moved).epsilon == pytest.approx(base_eps, rel=1e-9)


def test_reference_point_may_be_the_centre_of_mass() -> None:
    # a square about its centroid equals the same square about the (given) centre of mass
    r = ferrari_canny(SQUARE, origin=[0.0, 0.0])
    assert r.epsilon == ferrari_canny(SQUARE).epsilon
    off = ferrari_canny(SQUARE, origin=[0.5, 0.0])
    assert off.reference.tolist() == [0.5, 0.0] and off.epsilon != r.epsilon
    # the radius from (0.5, 0) to (-1, -1)
    assert off.length_scale == pytest.approx(np.hypot(1.5, 1.0))


@pytest.mark.parametrize("rel", [1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_beam_in_chasm_answers_at_the_boundary_consistently_with_force_closure(
    rel: float, side: float
) -> None:
    from mechmanip.convex.examples import beam_in_chasm

    grasp = beam_in_chasm(np.tan(0.2) * (1 + side * rel))
    try:
        closure: bool | None = force_closure(grasp).holds
    except Exception:  # force closure's own boundary answers are not this module's
        closure = None
    for norm in ("L1", "Linf"):
        r = ferrari_canny(grasp, norm=norm)  # never raises
        assert (r.epsilon > 0.0) == r.holds
        if closure is not None:
            assert r.holds == closure
        if not r.holds:
            assert r.epsilon <= 0.0 and (norm == "L1" or r.epsilon == 0.0)
        # the stated certificate: the true value is in [epsilon - gap, epsilon]
        assert r.gap <= 1e-9 * max(1.0, abs(r.epsilon))
    if side < 0 and rel >= 1e-8:  # outside: the signed distance is linear in the margin
        eps = ferrari_canny(grasp).epsilon
        assert eps == pytest.approx(-0.19866933 * rel, rel=1e-6)


def test_bisected_grasps_answer_and_agree_with_force_closure(rng: np.random.Generator) -> None:
    # scale the friction of closure grasps down to the boundary by bisection
    for _ in range(6):
        grasp = _closure_grasp(rng, _planar_grasp, 3)
        lo, hi = 0.0, 1.0  # scale factor of every mu: closure at hi, not at lo

        def at(k: float, g: list[Contact] = grasp) -> list[Contact]:
            return [Contact(c.point, c.normal, mu=k * c.mu) for c in g]

        if force_closure(at(0.0)).holds:
            continue
        while hi - lo > 1e-12 * hi:
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if force_closure(at(mid)).holds else (mid, hi)
        for k in (lo, hi, lo * (1 - 1e-12), hi * (1 + 1e-12)):
            closure = force_closure(at(k)).holds
            for norm in ("L1", "Linf"):
                r = ferrari_canny(at(k), norm=norm)
                assert r.holds == closure == (r.epsilon > 0.0)


def test_pipe_clamp_with_mu_above_one_is_in_force_closure() -> None:
    from mechmanip.convex.examples import pipe_clamp

    for mu, closed in ((0.9, False), (1.0, False), (1.1, True), (3.0, True)):
        contacts, _ = pipe_clamp(0.0, mu)
        assert force_closure(contacts).holds is closed
        assert (ferrari_canny(contacts).epsilon > 0) is closed


def test_linf_falls_back_to_certified_bounds_when_expansion_fails(
    rng: np.random.Generator, monkeypatch: pytest.MonkeyPatch
) -> None:
    import mechmanip.convex.quality as module
    from mechmanip.errors import SolverError

    grasp = _closure_grasp(rng, _planar_grasp, 4)
    reference = _brute_linf(_blocks(ferrari_canny(grasp, norm="Linf")))

    def failing(*args: object, **kwargs: object) -> None:
        raise SolverError("qhull returned an inconsistent inner hull twice")

    monkeypatch.setattr(module, "_linf_expand", failing)
    r = ferrari_canny(grasp, norm="Linf")
    assert r.holds and r.stats.solver == "l1-bounds" and r.stats.attempts[-1] == "l1-bounds"
    assert "inconsistent inner hull" in r.stats.attempts[1]
    assert r.epsilon - r.gap - 1e-12 <= reference <= r.epsilon + 1e-12
    assert r.epsilon == pytest.approx(_support(r, r.worst_direction), abs=1e-12)
