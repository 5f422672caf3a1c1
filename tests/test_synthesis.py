"""GRASP synthesis (Mason 2001, 7.1), Steinitz bounds, and closure existence on polygons."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from mechmanip import Contact, FrictionError, ShapeError, ValidationError, wrench_matrix
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.synthesis import (
    GraspSynthesis,
    closure_exists_on_polygon,
    grasp_synthesis,
    polygon_boundary_contacts,
)
from mechmanip.results import Status
from mechmanip.screws import power_covector

F = Contact.frictionless
SQUARE = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]


def _random_convex_polygon(rng: np.random.Generator) -> np.ndarray:
    pts = rng.normal(size=(int(rng.integers(3, 15)), 2)) * rng.uniform(0.2, 3.0, 2)
    hull = ConvexHull(pts)
    return pts[hull.vertices]  # counter-clockwise in 2-D


def _planar_candidates(rng: np.random.Generator, n: int, mu: float) -> list[Contact]:
    ang = rng.uniform(0, 2 * np.pi, n)
    pts = np.column_stack([np.cos(ang), np.sin(ang)]) * rng.uniform(0.5, 1.5, (n, 1))
    nang = ang + np.pi + rng.normal(0, 0.8, n)
    normals = np.column_stack([np.cos(nang), np.sin(nang)])
    if mu == 0.0:
        return [F(p, q) for p, q in zip(pts, normals, strict=True)]
    return [Contact(p, q, mu=mu) for p, q in zip(pts, normals, strict=True)]


def _spatial_candidates(rng: np.random.Generator, n: int, mu: float) -> list[Contact]:
    out = []
    for _ in range(n):
        q = rng.normal(size=3)
        q /= np.linalg.norm(q)
        normal = -q + 0.7 * rng.normal(size=3)
        normal /= np.linalg.norm(normal)
        point = q * rng.uniform(0.5, 1.5)
        out.append(F(point, normal) if mu == 0.0 else Contact(point, normal, mu=mu))
    return out


def _cube_candidates() -> list[Contact]:
    out = []
    for axis in range(3):
        others = [i for i in range(3) if i != axis]
        for sign in (-1.0, 1.0):
            for u in (-0.5, 0.0, 0.5):
                for v in (-0.5, 0.0, 0.5):
                    p = np.zeros(3)
                    p[axis], p[others[0]], p[others[1]] = sign, u, v
                    n = np.zeros(3)
                    n[axis] = -sign
                    out.append(F(p, n))
    return out


def _assert_minimal(result: GraspSynthesis, candidates: list[Contact], **options) -> None:
    """Closure holds, every kept finger is necessary, and the proofs check out."""
    assert result.holds and result.status is Status.CLOSURE
    kept = [candidates[i] for i in result.kept]
    assert list(result.contacts) == kept
    assert force_closure(kept, **options).holds
    d = kept[0].wrench_dim
    assert result.count <= 2 * d  # Steinitz (theorem 7.2, 7.3)
    assert result.necessity.shape == (result.count, d)
    for r in range(result.count):
        others = kept[:r] + kept[r + 1 :]
        assert not force_closure(others, **options).holds
        # the recorded twist escapes the others: non-negative power, W^T power_covector(t) >= 0
        if options.get("friction", "pyramid") == "pyramid":
            w, _ = wrench_matrix(others, edges=options.get("edges", 8))
            t = result.necessity[r]
            assert np.linalg.norm(t) == pytest.approx(1.0, abs=1e-9)
            assert float(np.min(w.T @ power_covector(t))) >= -1e-7


# ----------------------------------------------------------------------------
# GRASP
# ----------------------------------------------------------------------------


def test_square_boundary_reduces_to_four_frictionless_fingers() -> None:
    candidates = polygon_boundary_contacts(SQUARE, per_edge=5)
    r = grasp_synthesis(candidates)
    _assert_minimal(r, candidates)
    assert r.count == 4  # theorem 5.6: never fewer than 4 in the plane
    assert sorted(r.kept.tolist() + r.removed.tolist()) == list(range(20))
    assert r.closure_tests >= len(candidates)


def test_six_finger_rectangle_is_minimal_steinitz_is_tight() -> None:
    # figure 7.2: three collinear opposed pairs on a rectangle (two horizontal lines and one
    # vertical); their wrenches are +-w1, +-w2, +-w3 with w1, w2, w3 independent: none can go
    six = [
        F([-2, 0.5], [1, 0]), F([2, 0.5], [-1, 0]), F([-2, -0.5], [1, 0]),
        F([2, -0.5], [-1, 0]), F([0.3, -1], [0, 1]), F([0.3, 1], [0, -1]),
    ]  # fmt: skip
    for seed in range(4):
        order = np.random.default_rng(seed).permutation(6)
        r = grasp_synthesis(six, order=order)
        _assert_minimal(r, six)
        assert r.count == 6 and r.removed.size == 0


def test_random_planar_candidates_give_minimal_grasps(rng: np.random.Generator) -> None:
    done = 0
    for k in range(40):
        mu = 0.0 if k % 2 == 0 else 0.3
        candidates = _planar_candidates(rng, 25, mu)
        r = grasp_synthesis(candidates)
        if not r.holds:
            continue
        _assert_minimal(r, candidates)
        assert (4 if mu == 0.0 else 2) <= r.count <= 6
        done += 1
    assert done >= 25


def test_random_spatial_candidates_give_at_most_twelve(rng: np.random.Generator) -> None:
    done = 0
    for k in range(8):
        mu = 0.0 if k % 2 == 0 else 0.4
        candidates = _spatial_candidates(rng, 30, mu)
        r = grasp_synthesis(candidates, edges=6)
        if not r.holds:
            continue
        _assert_minimal(r, candidates, edges=6)
        assert (7 if mu == 0.0 else 2) <= r.count <= 12
        done += 1
    assert done >= 5


def test_cube_faces_reduce_to_seven_to_twelve_fingers() -> None:
    candidates = _cube_candidates()
    assert len(candidates) == 54
    counts = set()
    for seed in range(3):
        order = np.random.default_rng(seed).permutation(len(candidates))
        r = grasp_synthesis(candidates, order=order)
        _assert_minimal(r, candidates)
        assert 7 <= r.count <= 12  # theorem 5.6 and Steinitz
        counts.add(r.count)
    assert counts


def test_exact_cones_are_supported(rng: np.random.Generator) -> None:
    candidates = _spatial_candidates(rng, 12, 0.5)
    r = grasp_synthesis(candidates, friction="cone")
    assert r.holds
    _assert_minimal(r, candidates, friction="cone")
    assert r.closure.stats.solver == "clarabel"


def test_candidates_not_in_closure_are_a_result_not_an_error() -> None:
    three = [F([0, -1], [0, 1]), F([1, 0], [-1, 0]), F([-1, 0], [1, 0])]
    r = grasp_synthesis(three)
    assert r.status is Status.NOT_CLOSURE and not r.holds
    assert r.kept.tolist() == [0, 1, 2] and r.removed.size == 0
    t = r.closure.escape_twist
    assert t is not None
    w, _ = wrench_matrix(three)
    assert float(np.min(w.T @ power_covector(t))) >= -1e-9


def test_order_is_validated_and_changes_only_the_choice(rng: np.random.Generator) -> None:
    candidates = polygon_boundary_contacts(SQUARE, per_edge=3)
    for bad in ([0, 1, 2], [*range(11), 0], [0.5] * 12, "abc", [[0] * 12]):
        with pytest.raises(ValidationError, match="permutation"):
            grasp_synthesis(candidates, order=bad)
    first = grasp_synthesis(candidates)
    last = grasp_synthesis(candidates, order=list(range(11, -1, -1)))
    _assert_minimal(first, candidates)
    _assert_minimal(last, candidates)
    assert first.removed[0] == 0 and last.removed[0] == 11


def test_result_is_frozen() -> None:
    r = grasp_synthesis(polygon_boundary_contacts(SQUARE, per_edge=2))
    assert not r.kept.flags.writeable and not r.necessity.flags.writeable
    assert not r.removed.flags.writeable
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.kept = np.zeros(1, dtype=np.int64)  # type: ignore[misc]


# ----------------------------------------------------------------------------
# polygon candidates
# ----------------------------------------------------------------------------


def test_polygon_boundary_contacts_are_inside_edges_with_inward_normals(
    rng: np.random.Generator,
) -> None:
    for _ in range(10):
        v = _random_convex_polygon(rng)
        contacts = polygon_boundary_contacts(v, per_edge=3, inset=0.2, mu=0.25)
        assert len(contacts) == 3 * len(v)
        for k, c in enumerate(contacts):
            a, b = v[k // 3], v[(k // 3 + 1) % len(v)]
            t = float((c.point - a) @ (b - a) / ((b - a) @ (b - a)))
            assert 0.2 - 1e-12 <= t <= 0.8 + 1e-12
            u, p = b - a, c.point - a
            assert abs(float(u[0] * p[1] - u[1] * p[0])) < 1e-9  # on the edge line
            assert c.mu == 0.25
            # a small step along the normal enters the polygon (all edge half-planes)
            inner = c.point + 1e-6 * c.normal
            e = np.roll(v, -1, axis=0) - v
            assert np.all(e[:, 0] * (inner[1] - v[:, 1]) - e[:, 1] * (inner[0] - v[:, 0]) > 0)
    mid = polygon_boundary_contacts([[0, 0], [2, 0], [0, 2]], per_edge=1)
    np.testing.assert_allclose(mid[1].point, [1, 1])
    np.testing.assert_allclose(mid[1].normal, [-np.sqrt(0.5), -np.sqrt(0.5)])
    assert mid[0].model.value == "frictionless"


def test_polygon_validation() -> None:
    with pytest.raises(ValidationError, match="counter-clockwise"):
        polygon_boundary_contacts(SQUARE[::-1])
    with pytest.raises(ValidationError, match="simple polygon"):
        polygon_boundary_contacts([[0, 0], [1, 1], [1, 0], [0, 1], [-1, 0.5]])  # crossing
    with pytest.raises(ValidationError, match="zero-length"):
        polygon_boundary_contacts([[0, 0], [1, 0], [1, 0], [0, 1]])
    with pytest.raises(ShapeError, match="at least 3"):
        polygon_boundary_contacts([[0, 0], [1, 0]])
    with pytest.raises(ShapeError):
        polygon_boundary_contacts([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    for bad in (0, -1, 1.5, True):
        with pytest.raises(ValidationError, match="per_edge"):
            polygon_boundary_contacts(SQUARE, per_edge=bad)
    for bad in (0.0, 0.5, -0.1):
        with pytest.raises(ValidationError, match="inset"):
            polygon_boundary_contacts(SQUARE, inset=bad)
    with pytest.raises(FrictionError):
        polygon_boundary_contacts(SQUARE, mu=-0.1)


# ----------------------------------------------------------------------------
# existence
# ----------------------------------------------------------------------------


def _assert_witness(result, v: np.ndarray) -> None:
    assert result.holds and result.status is Status.EXISTS
    assert result.endpoint_closure.holds
    assert int(result.endpoint_closure.owner.max()) + 1 == 2 * len(v)  # both ends of every edge
    assert 1 <= len(result.grasp) <= 6
    assert result.closure is not None and result.closure.holds
    assert force_closure(list(result.grasp)).holds  # independent re-check
    assert np.all(result.params > 0) and np.all(result.params < 1)
    for c, e, t in zip(result.grasp, result.edges, result.params, strict=True):
        a, b = v[e], v[(e + 1) % len(v)]
        np.testing.assert_allclose(c.point, a + t * (b - a), atol=1e-12)
    for r in range(len(result.grasp)):  # minimal
        assert not force_closure(list(result.grasp[:r] + result.grasp[r + 1 :])).holds


def test_square_and_triangle_have_frictionless_closure_grasps() -> None:
    square = closure_exists_on_polygon(SQUARE)
    _assert_witness(square, np.array(SQUARE))
    assert len(square.grasp) == 4 and square.inset == 0.1
    triangle = np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 1.0]])
    r = closure_exists_on_polygon(triangle)
    _assert_witness(r, triangle)
    assert len(r.grasp) >= 4  # frictionless: theorem 5.6


def test_random_convex_polygons_always_have_closure(rng: np.random.Generator) -> None:
    for _ in range(25):
        v = _random_convex_polygon(rng)
        r = closure_exists_on_polygon(v)
        _assert_witness(r, v)
        assert len(r.grasp) >= 4
        # agrees with GRASP on dense boundary samples
        assert grasp_synthesis(polygon_boundary_contacts(v, per_edge=4)).holds


def test_friction_allows_fewer_fingers(rng: np.random.Generator) -> None:
    for _ in range(5):
        v = _random_convex_polygon(rng)
        r = closure_exists_on_polygon(v, mu=0.6)
        _assert_witness(r, v)
        assert len(r.grasp) >= 2


def test_nonconvex_polygon_has_closure() -> None:
    arrow = np.array([[0, 0], [4, 0], [4, 3], [2, 1], [0, 3]], dtype=float)
    _assert_witness(closure_exists_on_polygon(arrow), arrow)


def test_regular_64_gon_has_closure_but_a_disc_does_not() -> None:
    a = np.linspace(0, 2 * np.pi, 65)[:-1]
    v = np.column_stack([np.cos(a), np.sin(a)])
    r = closure_exists_on_polygon(v)
    _assert_witness(r, v)
    # a disc is a surface of revolution: all its normals pass through the centre, the
    # moments vanish, and no set of frictionless fingers is in closure (theorem 7.1)
    b = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    disc = [F([np.cos(t), np.sin(t)], [-np.cos(t), -np.sin(t)]) for t in b]
    assert not form_closure(disc).holds
    assert grasp_synthesis(disc).status is Status.NOT_CLOSURE


def test_existence_validation() -> None:
    with pytest.raises(ValidationError, match="inset"):
        closure_exists_on_polygon(SQUARE, inset=0.7)
    with pytest.raises(ValidationError, match="min_inset"):
        closure_exists_on_polygon(SQUARE, min_inset=0.0)
    with pytest.raises(ValidationError, match="counter-clockwise"):
        closure_exists_on_polygon(SQUARE[::-1])


def test_synthesis_results_follow_the_protocol_and_old_names_warn() -> None:
    import mechmanip.convex.synthesis as module

    square = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    g = grasp_synthesis(polygon_boundary_contacts(square, per_edge=2))
    assert g.status is Status.CLOSURE is Status.HOLDS and g.stats.solver == "grasp"
    assert g.stats.iterations == g.closure_tests
    e = closure_exists_on_polygon(square)
    assert e.status is Status.EXISTS and e.holds
    with pytest.warns(DeprecationWarning, match="SynthesisStatus"):
        assert module.SynthesisStatus is Status
    with pytest.warns(DeprecationWarning, match="ExistenceStatus"):
        assert module.ExistenceStatus.NONE is Status.FAILS
    with pytest.warns(DeprecationWarning, match="exists"):
        assert e.exists
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert e.seconds == e.stats.seconds
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert g.seconds == g.stats.seconds
