"""Edges, faces, supplementary cones and twist cones (Mason 2001, sections 5.2 and 5.4)."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip import Contact
from mechmanip.convex.cones import cone_contains, cone_is_full_space
from mechmanip.convex.duality import (
    ConeEdges,
    ConeFaces,
    TwistCone,
    cone_edges,
    cone_faces,
    supplementary_cone,
    twist_cone,
)
from mechmanip.errors import NonFiniteError, ShapeError, ValidationError
from mechmanip.planar import instantaneous_center
from mechmanip.screws import contact_screw, twist_is_feasible

ATOL = 1e-9  # tolerance handed to the library
CHECK = 1e-8  # tolerance of the checks made here
DIMS = (2, 3, 4, 6)


# ----------------------------------------------------------------------------
# Oracles and generators of test cones
# ----------------------------------------------------------------------------


def _unit(rows: np.ndarray) -> np.ndarray:
    rows = np.asarray(rows, dtype=float)
    return rows / np.linalg.norm(rows, axis=1)[:, None]


def _unique(rows: np.ndarray, atol: float = 1e-9) -> np.ndarray:
    out: list[np.ndarray] = []
    for r in rows:
        if all(np.linalg.norm(r - s) > atol for s in out):
            out.append(r)
    return np.array(out).reshape(len(out), rows.shape[1])


def _same_rays(a: np.ndarray, b: np.ndarray, atol: float = 1e-8) -> bool:
    """Equal as sets of unit rays (each row of one matches exactly one row of the other)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return False
    if a.shape[0] == 0:
        return True
    dist = np.linalg.norm(_unit(a)[:, None, :] - _unit(b)[None, :, :], axis=2)
    close = dist <= atol
    return bool(np.all(close.sum(axis=0) == 1) and np.all(close.sum(axis=1) == 1))


def _in_cone(gens: np.ndarray, x: np.ndarray, atol: float = 1e-7) -> bool:
    gens = np.asarray(gens, dtype=float)
    if gens.shape[0] == 0 or not np.any(gens):
        return bool(np.linalg.norm(x) <= atol)
    return cone_contains(gens, x, atol=atol).holds


def _same_cone(a: np.ndarray, b: np.ndarray) -> bool:
    return all(_in_cone(b, x) for x in a) and all(_in_cone(a, x) for x in b)


def _extreme_rays(g: np.ndarray) -> np.ndarray:
    """Extreme rays of a pointed cone, by membership tests (independent of the library)."""
    u = _unique(_unit(g))
    keep = [
        i
        for i in range(u.shape[0])
        if not cone_contains(np.delete(u, i, axis=0), u[i], atol=ATOL).holds
    ]
    return u[keep]


def _brute_facets(g: np.ndarray) -> np.ndarray:
    """Facet normals of a full-dimensional pointed cone: hyperplanes through d - 1 generators
    with every generator on one side."""
    u = _unique(_unit(g))
    d = u.shape[1]
    found: list[np.ndarray] = []
    for combo in itertools.combinations(range(u.shape[0]), d - 1):
        sub = u[list(combo)]
        _, sv, vt = np.linalg.svd(sub.reshape(d - 1, d), full_matrices=True)
        if d > 1 and sv.size and sv[-1] < 1e-9:
            continue
        n = vt[-1]
        dots = u @ n
        if np.all(dots >= -1e-9):
            found.append(n)
        elif np.all(dots <= 1e-9):
            found.append(-n)
    return _unique(np.array(found).reshape(len(found), d), 1e-8)


def _random_pointed(rng: np.random.Generator, k: int, d: int, spread: float = 0.7) -> np.ndarray:
    axis = rng.standard_normal(d)
    axis /= np.linalg.norm(axis)
    rows = []
    while len(rows) < k:
        g = axis + spread * rng.standard_normal(d)
        if g @ axis > 0.05 * np.linalg.norm(g):
            rows.append(g * rng.uniform(0.2, 5.0))
    return np.array(rows)


def _random_basis(rng: np.random.Generator, d: int) -> np.ndarray:
    q, _ = np.linalg.qr(rng.standard_normal((d, d)))
    return q.T  # orthonormal rows


def _random_cone(
    rng: np.random.Generator, d: int, lineality: int, pointed_dim: int, k: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Generators of L ⊕ C' with dim L = lineality and C' pointed of dimension pointed_dim
    in W ⟂ L; returns (generators, L basis, W basis, generators of C' in W coordinates)."""
    q = _random_basis(rng, d)
    lin, w = q[:lineality], q[lineality : lineality + pointed_dim]
    rows = []
    if lineality:
        simplex = np.vstack((np.eye(lineality), -np.ones((1, lineality))))
        rows.append(simplex @ lin)
    h = np.zeros((0, pointed_dim))
    if pointed_dim:
        h = _random_pointed(rng, k, pointed_dim)
        rows.append(h @ w + rng.standard_normal((k, lineality)) @ lin)
    return np.vstack(rows), lin, w, h


# ----------------------------------------------------------------------------
# cone_faces
# ----------------------------------------------------------------------------


def test_first_quadrant_faces_are_the_axes() -> None:
    f = cone_faces([[2.0, 0.0], [1.0, 1.0], [0.0, 3.0], [0.0, 1.0]], atol=ATOL)
    np.testing.assert_array_equal(f.normals, [[1.0, 0.0], [0.0, 1.0]])
    assert f.facet_count == 2 and f.dimension == 2 and f.ambient == 2
    assert f.pointed and not f.full_space
    assert f.lineality.shape == (0, 2)
    np.testing.assert_array_equal(f.span, np.eye(2))


def test_first_octant_with_redundant_generators() -> None:
    g = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 1, 0], [2, 0, 0]]
    f = cone_faces(g, atol=ATOL)
    np.testing.assert_allclose(f.normals, np.eye(3), atol=1e-12)
    assert f.facet_count == 3


def test_cone_over_a_cube_has_six_non_simplicial_facets() -> None:
    # pos{(±1, ±1, ±1, 1)}: each facet holds four generators (Qhull triangulates it)
    g = np.array([[*s, 1.0] for s in itertools.product((1.0, -1.0), repeat=3)])
    f = cone_faces(g, atol=ATOL)
    expected = [[*(sign * np.eye(3)[i]), 1.0] for i in range(3) for sign in (1.0, -1.0)]
    assert f.facet_count == 6 and _same_rays(f.normals, expected)
    for n in f.normals:
        assert np.sum(np.abs(g @ n) < 1e-12) == 4


S2 = np.sqrt(0.5)
# (generators, expected normals as a set, facet_count, dim lineality, dimension)
PLANE_CASES = {
    "ray": ([[1, 1]], [[S2, S2], [S2, -S2], [-S2, S2]], 1, 0, 1),
    "wedge": ([[1, 1], [1, -1], [1, 0]], [[S2, S2], [S2, -S2]], 2, 0, 2),
    "half-plane": ([[1, 0], [0, 1], [-1, 0]], [[0, 1]], 1, 1, 2),
    "half-plane, three rays": ([[1, 0], [-1, 1], [-1, 0], [1, 1]], [[0, 1]], 1, 1, 2),
    "line": ([[0, 2], [0, -1]], [[1, 0], [-1, 0]], 0, 1, 1),
    "plane": ([[1, 0], [0, 1], [-1, -1]], np.zeros((0, 2)), 0, 2, 2),
    "plane, four rays": ([[1, 0], [0, 1], [-1, 0], [0, -1]], np.zeros((0, 2)), 0, 2, 2),
    "origin": (np.zeros((0, 2)), [[1, 0], [-1, 0], [0, 1], [0, -1]], 0, 0, 0),
    "zero generator": ([[0, 0]], [[1, 0], [-1, 0], [0, 1], [0, -1]], 0, 0, 0),
    "ray and zero": ([[0, 0], [3, 0]], [[1, 0], [0, 1], [0, -1]], 1, 0, 1),
}


@pytest.mark.parametrize("name", sorted(PLANE_CASES))
def test_degenerate_cones_in_the_plane(name: str) -> None:
    g, normals, facets, lin, dim = PLANE_CASES[name]
    f = cone_faces(g, atol=ATOL)
    assert _same_rays(f.normals, np.array(normals, dtype=float).reshape(-1, 2))
    assert f.facet_count == facets
    assert f.lineality.shape == (lin, 2)
    assert f.dimension == dim
    assert f.pointed == (lin == 0)
    assert f.full_space == (lin == 2)
    # the complement pairs come after the facets, u then -u
    pairs = f.normals[f.facet_count :]
    np.testing.assert_allclose(pairs[0::2], -pairs[1::2], atol=1e-15)
    assert pairs.shape[0] == 2 * (2 - dim)


def test_cones_on_the_real_line() -> None:
    np.testing.assert_array_equal(cone_faces([[2.0], [0.5]]).normals, [[1.0]])
    np.testing.assert_array_equal(cone_faces([[-2.0]]).normals, [[-1.0]])
    assert cone_faces([[1.0], [-3.0]]).full_space
    np.testing.assert_array_equal(cone_faces(np.zeros((0, 1))).normals, [[1.0], [-1.0]])


@pytest.mark.parametrize("d", DIMS)
def test_faces_match_brute_force_on_random_pointed_cones(d: int) -> None:
    rng = np.random.default_rng(100 + d)
    for _ in range(6 if d < 6 else 3):
        g = _random_pointed(rng, d + 4, d)
        f = cone_faces(g, atol=ATOL)
        assert f.pointed and f.dimension == d and f.facet_count == f.normals.shape[0]
        np.testing.assert_allclose(np.linalg.norm(f.normals, axis=1), 1.0, atol=1e-12)
        assert _same_rays(f.normals, _brute_facets(g))


def _check_describes(g: np.ndarray, f: ConeFaces, rng: np.random.Generator) -> None:
    """N x >= 0 on the cone, and each face (and each complement pair) is tight."""
    g = np.asarray(g, dtype=float)
    n = f.normals
    assert np.all(g @ n.T >= -CHECK * np.linalg.norm(g, axis=1)[:, None])
    inside = rng.exponential(size=(20, g.shape[0])) @ g
    assert np.all(inside @ n.T >= -CHECK * np.linalg.norm(inside, axis=1)[:, None])
    for j, nj in enumerate(n):
        on_face = g[np.abs(g @ nj) <= 1e-9 * np.linalg.norm(g, axis=1)]
        base = on_face.sum(axis=0) if on_face.size else np.zeros(g.shape[1])
        scale = max(1.0, float(np.linalg.norm(base)))
        assert not _in_cone(g, base - 1e-3 * scale * nj), f"face {j} is not tight"
    for b in f.lineality:
        assert _in_cone(g, b) and _in_cone(g, -b)
    for s in f.span:
        assert np.linalg.matrix_rank(np.vstack((g, s)), tol=1e-8) == f.dimension


@pytest.mark.parametrize("d", DIMS)
def test_faces_and_generators_describe_the_same_cone(d: int) -> None:
    rng = np.random.default_rng(200 + d)
    shapes = [(lin, m) for lin in range(d + 1) for m in range(d + 1 - lin) if (lin, m) != (0, 0)]
    for lin, m in shapes:
        g, lin_basis, w, h = _random_cone(rng, d, lin, m, m + 3)
        f = cone_faces(g, atol=ATOL)
        assert f.lineality.shape[0] == lin and f.dimension == lin + m
        assert f.facet_count == (0 if m == 0 else 1 if m == 1 else _brute_facets(h).shape[0])
        # lineality and span are the constructed subspaces
        np.testing.assert_allclose(f.lineality.T @ f.lineality, lin_basis.T @ lin_basis, atol=1e-8)
        both = np.vstack((lin_basis, w))
        np.testing.assert_allclose(f.span.T @ f.span, both.T @ both, atol=1e-8)
        if m >= 2:
            assert _same_rays(f.facets, _brute_facets(h) @ w)
        _check_describes(g, f, rng)
        # random points, away from the boundary, are classified alike
        for x in rng.standard_normal((30, d)):
            slack = float(np.min(f.normals @ x)) if f.normals.size else 1.0
            if abs(slack) > 1e-6:
                assert (slack > 0) == _in_cone(g, x)


def test_repeated_and_redundant_generators_do_not_change_the_faces(
    rng: np.random.Generator,
) -> None:
    for d in (2, 3, 5):
        g = _random_pointed(rng, d + 3, d)
        more = np.vstack((g, 3.0 * g[:2], rng.exponential(size=(6, g.shape[0])) @ g, g[0] * 1.1))
        more = more[rng.permutation(more.shape[0])]
        assert _same_rays(cone_faces(more, atol=ATOL).normals, cone_faces(g, atol=ATOL).normals)


def test_faces_turn_with_the_cone_and_ignore_positive_scaling(rng: np.random.Generator) -> None:
    for d in (2, 3, 4):
        for lin, m in ((0, d), (1, d - 1), (0, d - 1), (1, 1)):
            g = _random_cone(rng, d, lin, m, m + 2)[0]
            r = _random_basis(rng, d)
            f = cone_faces(g, atol=ATOL)
            turned = cone_faces(g @ r.T, atol=ATOL)
            scaled = cone_faces(g * rng.uniform(0.01, 100.0, size=(g.shape[0], 1)), atol=ATOL)
            assert _same_rays(turned.facets, f.facets @ r.T)
            assert _same_rays(scaled.normals, f.normals)
            assert turned.dimension == f.dimension
            assert turned.lineality.shape == f.lineality.shape


def test_lower_dimensional_cone_gets_complement_pairs() -> None:
    f = cone_faces([[1, 0, 0, 0], [0, 1, 0, 0]], atol=ATOL)
    np.testing.assert_array_equal(
        f.normals,
        [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0], [0, 0, 0, 1], [0, 0, 0, -1]],
    )
    assert f.facet_count == 2 and f.dimension == 2 and f.pointed
    np.testing.assert_array_equal(f.span, np.eye(4)[:2])


def test_non_pointed_cone_has_lineality_and_faces_orthogonal_to_it() -> None:
    f = cone_faces([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0]], atol=ATOL)
    np.testing.assert_array_equal(
        f.normals, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1], [0, 0, 0, -1]]
    )
    np.testing.assert_array_equal(f.lineality, [[0, 0, 1, 0]])
    assert not f.pointed and f.dimension == 3 and f.facet_count == 2


@pytest.mark.parametrize("d", range(1, 7))
def test_positively_spanning_sets_have_no_faces(d: int) -> None:
    rng = np.random.default_rng(300 + d)
    simplex = np.vstack((np.eye(d), -np.ones((1, d))))  # d + 1 vectors (theorem 5.6)
    r = _random_basis(rng, d)
    for g in (simplex, simplex @ r.T, np.vstack((np.eye(d), -np.eye(d)))):
        f = cone_faces(g, atol=ATOL)
        assert f.full_space and f.normals.shape == (0, d) and f.dimension == d
        assert cone_is_full_space(g).holds
    # one vector fewer can never span (theorem 5.6)
    f = cone_faces((simplex @ r.T)[1:], atol=ATOL)
    assert not f.full_space and f.normals.shape[0] >= 1


def test_faces_of_thin_and_nearly_flat_cones() -> None:
    # a wedge of half-angle 1e-6 and a cone nearly flat in z
    eps = 1e-6
    f = cone_faces([[1.0, eps], [1.0, -eps]], atol=ATOL)
    assert f.facet_count == 2 and f.pointed
    flat = [[1, 0, eps], [0, 1, eps], [-1, -1, eps]]
    g = cone_faces(flat, atol=ATOL)
    assert g.pointed and g.facet_count == 3 and g.dimension == 3
    assert _same_rays(g.normals, _brute_facets(np.array(flat)))


def test_cone_faces_validation() -> None:
    with pytest.raises(ShapeError, match="generators"):
        cone_faces([1.0, 2.0])
    with pytest.raises(ShapeError, match="at least one column"):
        cone_faces(np.zeros((2, 0)))
    with pytest.raises(NonFiniteError):
        cone_faces([[1.0, np.nan]])
    with pytest.raises(ValidationError, match="atol"):
        cone_faces([[1.0, 0.0]], atol=-1.0)
    with pytest.raises(ValidationError, match="atol"):
        supplementary_cone([[1.0, 0.0]], atol=0.0)
    with pytest.raises(NonFiniteError, match="atol"):
        cone_edges([[1.0, 0.0]], atol=float("nan"))
    with pytest.raises(ShapeError, match="normals"):
        cone_edges([[[1.0]]])


def test_results_are_frozen_values() -> None:
    f = cone_faces([[1.0, 0.0], [0.0, 1.0]])
    e = cone_edges([[1.0, 0.0], [0.0, 1.0]])
    t = twist_cone([Contact.frictionless([0, 0], [0, 1])])
    for result, name in ((f, "normals"), (e, "edges"), (t, "generators")):
        assert not getattr(result, name).flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            getattr(result, name)[0, 0] = 5.0
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(result, name, None)
    assert f == cone_faces([[1.0, 0.0], [0.0, 1.0]])
    assert isinstance(e, ConeEdges) and isinstance(t, TwistCone)


# ----------------------------------------------------------------------------
# cone_edges and round trips
# ----------------------------------------------------------------------------


@pytest.mark.parametrize("d", DIMS)
def test_orthant_edges_are_the_axes(d: int) -> None:
    e = cone_edges(np.eye(d), atol=ATOL)
    assert _same_rays(e.edges, np.eye(d))
    assert e.edge_count == d and e.pointed and e.dimension == d
    np.testing.assert_allclose(e.extreme_rays, e.edges, atol=0)


@pytest.mark.parametrize("d", DIMS)
def test_edges_faces_edges_round_trip(d: int) -> None:
    rng = np.random.default_rng(400 + d)
    for _ in range(6 if d < 6 else 3):
        g = _random_pointed(rng, d + 4, d)
        g = np.vstack((g, g[0] * 2.0, g[:3].sum(axis=0)))  # a repeat and a redundant ray
        faces = cone_faces(g, atol=ATOL)
        edges = cone_edges(faces.normals, atol=ATOL)
        assert edges.pointed and edges.dimension == d and edges.edge_count == edges.edges.shape[0]
        assert _same_rays(edges.edges, _extreme_rays(g))
        again = cone_faces(edges.edges, atol=ATOL)
        assert _same_rays(again.normals, faces.normals)


def test_cone_edges_generate_the_intersection_of_half_spaces(rng: np.random.Generator) -> None:
    for d in (2, 3, 4, 6):
        for q in (1, d - 1, d, d + 3):
            n = rng.standard_normal((q, d))
            e = cone_edges(n, atol=ATOL)
            if e.edges.size:
                assert np.all(n @ e.edges.T >= -CHECK)
            for x in rng.standard_normal((25, d)):
                slack = float(np.min(_unit(n) @ x))
                if abs(slack) > 1e-6:
                    assert (slack > 0) == _in_cone(e.edges, x)
            if q <= d:  # independent normals: a cone with interior and a lineality of d - q
                assert e.dimension == d and e.lineality.shape[0] == d - q
                assert e.edge_count == (q if q < d else d)
            else:
                assert e.is_origin == cone_is_full_space(n).holds


def test_edges_of_degenerate_intersections() -> None:
    e = cone_edges([[1.0, 0.0, 0.0]], atol=ATOL)  # the half-space x >= 0
    np.testing.assert_array_equal(
        e.edges, [[1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    )
    assert e.edge_count == 1 and not e.pointed and e.dimension == 3
    np.testing.assert_array_equal(e.lineality, [[0, 1, 0], [0, 0, 1]])
    e = cone_edges([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]], atol=ATOL)
    assert e.is_origin and e.edges.shape == (0, 2) and e.span.shape == (0, 2)
    e = cone_edges(np.zeros((0, 3)), atol=ATOL)  # no constraint at all
    assert e.full_space and e.edges.shape == (6, 3) and e.edge_count == 0


# ----------------------------------------------------------------------------
# supplementary cones (def. 5.3)
# ----------------------------------------------------------------------------


def test_supplementary_generators_are_non_negative_on_every_generator(
    rng: np.random.Generator,
) -> None:
    for d in DIMS:
        for lin, m in ((0, d), (0, d - 1), (1, d - 1), (d - 1, 1), (0, 1)):
            g = _random_cone(rng, d, lin, m, m + 3)[0]
            s = supplementary_cone(g, atol=ATOL)
            assert np.all(g @ s.edges.T >= -CHECK * np.linalg.norm(g, axis=1)[:, None])
            # and pos(supp) is all of ∩ half(g_i): random points agree
            for x in rng.standard_normal((20, d)):
                slack = float(np.min(_unit(g) @ x))
                if abs(slack) > 1e-6:
                    assert (slack > 0) == _in_cone(s.edges, x)
            assert s.pointed == (lin + m == d)
            assert s.dimension == d - lin


@pytest.mark.parametrize("d", DIMS)
def test_supp_of_supp_is_the_cone(d: int) -> None:
    rng = np.random.default_rng(500 + d)
    for _ in range(4):
        g = _random_pointed(rng, d + 3, d)
        twice = supplementary_cone(supplementary_cone(g, atol=ATOL).edges, atol=ATOL)
        assert _same_rays(twice.edges, _extreme_rays(g))
    for lin, m in ((1, d - 1), (0, d - 1), (d, 0)):
        g = _random_cone(rng, d, lin, m, m + 2)[0]
        twice = supplementary_cone(supplementary_cone(g, atol=ATOL).edges, atol=ATOL)
        assert _same_cone(twice.edges, g)


@pytest.mark.parametrize("d", DIMS)
def test_supp_of_whole_space_half_space_ray_and_origin(d: int) -> None:
    rng = np.random.default_rng(600 + d)
    r = _random_basis(rng, d)
    whole = np.vstack((np.eye(d), -np.ones((1, d)))) @ r.T
    s = supplementary_cone(whole, atol=ATOL)
    assert s.is_origin and s.edges.shape == (0, d) and s.pointed and s.dimension == 0
    # supp({0}) = R^d
    s0 = supplementary_cone(np.zeros((0, d)), atol=ATOL)
    assert s0.full_space and _same_cone(s0.edges, np.vstack((np.eye(d), -np.eye(d))))
    # a half-space with inward normal n (generated by n and a spanning set of n^perp)
    n, perp = r[0], r[1:]
    half = np.vstack((n, perp, -perp.sum(axis=0)))
    s = supplementary_cone(half, atol=ATOL)
    assert s.edges.shape == (1, d) and s.edge_count == 1 and s.dimension == 1
    np.testing.assert_allclose(s.edges[0], n, atol=1e-10)
    # and the supplementary cone of the ray is the half-space again
    s = supplementary_cone(s.edges, atol=ATOL)
    assert s.edge_count == 1 and s.lineality.shape[0] == d - 1
    np.testing.assert_allclose(s.edges[0], n, atol=1e-10)
    assert _same_cone(s.edges, half)


def test_supp_of_a_wedge_figure_5_6() -> None:
    # the wedge between 30 and 60 degrees; its supplementary cone is bounded by the
    # inward normals of its faces, at 60 - 90 = -30 and 30 + 90 = 120 degrees
    a = np.radians([30.0, 60.0])
    s = supplementary_cone(np.column_stack((np.cos(a), np.sin(a))), atol=ATOL)
    b = np.radians([-30.0, 120.0])
    assert _same_rays(s.edges, np.column_stack((np.cos(b), np.sin(b))))


@settings(max_examples=60, deadline=None)
@given(
    st.integers(1, 4).flatmap(
        lambda d: st.lists(
            st.lists(st.integers(-2, 2), min_size=d, max_size=d), min_size=0, max_size=6
        ).map(lambda rows: np.array(rows, dtype=float).reshape(len(rows), d))
    )
)
def test_duality_invariants_on_integer_cones(g: np.ndarray) -> None:
    d = g.shape[1]
    f = cone_faces(g, atol=ATOL)
    s = supplementary_cone(g, atol=ATOL)
    n = f.normals
    if n.size:
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
        assert np.all(g @ n.T >= -CHECK)
        if f.lineality.size:
            np.testing.assert_allclose(f.lineality @ f.facets.T, 0.0, atol=CHECK)
    # the faces are the edges of the supplementary cone
    np.testing.assert_array_equal(s.edges, n)
    assert s.edge_count == f.facet_count
    assert s.pointed == (f.dimension == d)
    assert s.dimension == d - f.lineality.shape[0]
    assert f.full_space == s.is_origin
    # the faces describe the same cone as the generators, and supp(supp(V)) = V
    assert _same_cone(cone_edges(n, atol=ATOL).edges, g)
    assert _same_cone(supplementary_cone(s.edges, atol=ATOL).edges, g)


# ----------------------------------------------------------------------------
# Twist cones (section 5.4)
# ----------------------------------------------------------------------------

FIGURE_5_8 = [
    Contact.frictionless([-1, -1], [0, 1]),
    Contact.frictionless([-1, -1], [1, 0]),
    Contact.frictionless([1, 1], [0, -1]),
    Contact.frictionless([1, 1], [-1, 0]),
]
# every moment about the centre of the same sign (-1/2): no closure
PINWHEEL = [
    Contact.frictionless([-1, 0.5], [1, 0]),
    Contact.frictionless([0.5, 1], [0, -1]),
    Contact.frictionless([1, -0.5], [-1, 0]),
    Contact.frictionless([-0.5, -1], [0, 1]),
]


def test_block_on_a_table_one_contact_is_a_half_space() -> None:
    cone = twist_cone([Contact.frictionless([0.5, 0.0], [0.0, 1.0])], atol=ATOL)
    np.testing.assert_allclose(cone.wrenches, [[0.0, 1.0, 0.5]])
    assert cone.edge_count == 1 and cone.dimension == 3 and cone.lineality.shape == (2, 3)
    assert not cone.immobilized and not cone.full
    np.testing.assert_allclose(cone.face_wrenches, cone.wrenches / np.linalg.norm(cone.wrenches))
    assert cone.facet_count == 1
    # the edge is the power-dual of the wrench; the lineality twists do no work on it
    np.testing.assert_allclose(cone.generators[0], [0.0, 1.0, 0.5] / np.sqrt(1.25), atol=1e-12)
    np.testing.assert_allclose(cone.lineality @ cone.wrenches[0], 0.0, atol=1e-12)
    # lifting is feasible, pushing down is not, sliding either way is
    assert _in_cone(cone.generators, np.array([0.0, 1.0, 0.0]))
    assert not _in_cone(cone.generators, np.array([0.0, -1.0, 0.0]))
    assert _in_cone(cone.generators, np.array([-1.0, 0.0, 0.0]))


def test_block_on_two_corners() -> None:
    block = [Contact.frictionless([-1, 0], [0, 1]), Contact.frictionless([1, 0], [0, 1])]
    cone = twist_cone(block, atol=ATOL)
    assert cone.edge_count == 2 and cone.dimension == 3
    np.testing.assert_allclose(cone.lineality, [[1.0, 0.0, 0.0]])
    assert _same_rays(cone.generators[:2], [[0, 1, 1], [0, 1, -1]])
    # the extreme rays tip the block about one corner: counter-clockwise about the
    # left corner (-1, 0), clockwise about the right corner (1, 0)
    centres = [instantaneous_center(t) for t in cone.generators[:2]]
    assert {(c.sign, *np.round(c.euclidean, 12)) for c in centres} == {
        (1, -1.0, 0.0),
        (-1, 1.0, 0.0),
    }
    # two faces, one per contact, and one complement pair is absent: full dimension
    assert cone.facet_count == 2 and cone.face_wrenches.shape == (2, 3)
    assert _same_rays(cone.face_wrenches, cone.wrenches)


def test_figure_5_8_square_is_immobilized_and_the_pinwheel_is_not() -> None:
    cone = twist_cone(FIGURE_5_8, atol=ATOL)
    np.testing.assert_allclose(
        cone.wrenches, [[0, 1, -1], [1, 0, 1], [0, -1, -1], [-1, 0, 1]], atol=1e-15
    )
    assert cone.immobilized and cone.dimension == 0 and cone.generators.shape == (0, 3)
    assert cone.face_wrenches.shape == (6, 3) and cone.facet_count == 0
    pin = twist_cone(PINWHEEL, atol=ATOL)
    assert not pin.immobilized
    # feasible twists: clockwise turns with |vx|, |vy| <= -omega / 2 (a pointed 4-edge cone)
    expected = [[sx * 0.5, sy * 0.5, -1.0] for sx in (1, -1) for sy in (1, -1)]
    assert pin.edge_count == 4 and pin.lineality.shape == (0, 3) and pin.dimension == 3
    assert _same_rays(pin.generators, expected)
    assert _same_rays(pin.face_wrenches, pin.wrenches)


def test_six_fingers_on_a_cube_leave_a_line_of_twists() -> None:
    # example 1 of section 3.3 (figure 3.11), unilateral: eq. 5.40
    fingers = [
        ((0, 0, 1), (1, 0, 0)),
        ((0, 0, 1), (0, 1, 0)),
        ((0, 0, 1), (0, 0, -1)),
        ((1, 1, 0), (-1, 0, 0)),
        ((1, 1, 0), (0, -1, 0)),
        ((1, 1, 0), (0, 0, 1)),
    ]
    contacts = [Contact.frictionless(p, n) for p, n in fingers]
    cone = twist_cone(contacts, atol=ATOL)
    for c, w in zip(fingers, cone.wrenches, strict=True):
        np.testing.assert_array_equal(w, contact_screw(*c).vector)
    line = np.array([1.0, 1.0, -1.0, -1.0, 1.0, 0.0]) / np.sqrt(5.0)
    assert cone.dimension == 1 and cone.edge_count == 0 and not cone.immobilized
    assert cone.lineality.shape == (1, 6)
    assert _same_rays(cone.generators, [line, -line])
    assert cone.face_wrenches.shape == (10, 6) and cone.facet_count == 0


def test_no_contacts_leave_every_twist_free() -> None:
    planar = twist_cone([], planar=True)
    assert planar.full and planar.dimension == 3 and planar.generators.shape == (6, 3)
    spatial = twist_cone((), planar=False)
    assert spatial.full and spatial.dimension == 6 and not spatial.immobilized
    assert spatial.face_wrenches.shape == (0, 6) and spatial.wrenches.shape == (0, 6)
    np.testing.assert_array_equal(spatial.lineality, np.eye(6))


def test_twist_cone_validation() -> None:
    with pytest.raises(ValidationError, match="planar=True or planar=False"):
        twist_cone([])
    with pytest.raises(ValidationError, match="planar=False"):
        twist_cone([Contact.frictionless([0, 0, 0], [0, 0, 1])], planar=True)
    with pytest.raises(ValidationError, match="mixture"):
        twist_cone(
            [Contact.frictionless([0, 0], [0, 1]), Contact.frictionless([0, 0, 0], [0, 0, 1])]
        )
    with pytest.raises(ValidationError, match="Contact"):
        twist_cone([[0, 0]])  # type: ignore[list-item]
    with pytest.raises(ValidationError, match="atol"):
        twist_cone([Contact.frictionless([0, 0], [0, 1])], atol=-1e-9)


def test_friction_does_not_change_the_twist_cone() -> None:
    frictionless = twist_cone(PINWHEEL, atol=ATOL)
    rough = twist_cone([Contact(c.point, c.normal, mu=0.7) for c in PINWHEEL], atol=ATOL)
    np.testing.assert_array_equal(rough.generators, frictionless.generators)


def _random_contacts(rng: np.random.Generator, n: int, dim: int) -> list[Contact]:
    out = []
    for _ in range(n):
        normal = rng.standard_normal(dim)
        out.append(Contact.frictionless(rng.uniform(-1, 1, dim), normal / np.linalg.norm(normal)))
    return out


def _power_margin(wrenches: np.ndarray, twist: np.ndarray, planar: bool) -> float:
    covectors = wrenches if planar else np.hstack((wrenches[:, 3:], wrenches[:, :3]))
    return float(np.min(_unit(covectors) @ twist)) / float(np.linalg.norm(twist))


def test_spatial_twist_cone_agrees_with_twist_is_feasible(rng: np.random.Generator) -> None:
    for n in (1, 2, 3, 5, 6, 7, 9):
        for _ in range(3):
            contacts = _random_contacts(rng, n, 3)
            screws = [contact_screw(c.point, c.normal) for c in contacts]
            cone = twist_cone(contacts, atol=ATOL)
            for t in rng.standard_normal((40, 6)):
                if abs(_power_margin(cone.wrenches, t, False)) < 1e-6:
                    continue
                assert _in_cone(cone.generators, t) == twist_is_feasible(t, screws)
            # twists inside the cone are feasible; every generator is feasible
            for t in cone.generators:
                assert twist_is_feasible(t, screws, rtol=1e-8)
            if cone.generators.size:
                inside = rng.exponential(size=(10, cone.generators.shape[0])) @ cone.generators
                assert all(twist_is_feasible(t, screws, rtol=1e-8) for t in inside)
            if n <= 6:
                assert not cone.immobilized  # theorem 5.6: 7 contacts are needed in space


def test_planar_twist_cone_agrees_with_the_spatial_one(rng: np.random.Generator) -> None:
    for n in (1, 2, 3, 4, 5):
        for _ in range(4):
            contacts = _random_contacts(rng, n, 2)
            lifted = [Contact.frictionless([*c.point, 0.0], [*c.normal, 0.0]) for c in contacts]
            planar, spatial = twist_cone(contacts, atol=ATOL), twist_cone(lifted, atol=ATOL)
            for vx, vy, w in rng.standard_normal((30, 3)):
                t = np.array([vx, vy, w])
                if abs(_power_margin(planar.wrenches, t, True)) < 1e-6:
                    continue
                t6 = np.array([0.0, 0.0, w, vx, vy, 0.0])
                assert _in_cone(planar.generators, t) == _in_cone(spatial.generators, t6)
                assert _in_cone(planar.generators, t) == twist_is_feasible(
                    t6, [contact_screw(c.point, c.normal) for c in lifted]
                )
            # out-of-plane twists (omega_x, omega_y, v_z) are unconstrained by planar contacts
            assert spatial.lineality.shape[0] == planar.lineality.shape[0] + 3


def test_immobilized_exactly_when_the_wrenches_positively_span(rng: np.random.Generator) -> None:
    seen = {True: 0, False: 0}
    for _ in range(60):
        n = int(rng.integers(3, 7))
        contacts = _random_contacts(rng, n, 2)
        cone = twist_cone(contacts, atol=ATOL)
        closure = cone_is_full_space(cone.wrenches).holds
        assert cone.immobilized == closure
        seen[closure] += 1
        if n == 3:
            assert not cone.immobilized  # theorem 5.6: 4 contacts are needed in the plane
    assert seen[True] > 0 and seen[False] > 0


def test_planar_generators_obey_reuleaux_labelling(rng: np.random.Generator) -> None:
    # a + centre lies to the left of (or on) every directed contact normal, a - centre
    # to the right; centres at infinity have the translation's normal component >= 0
    checked = 0
    for _ in range(30):
        contacts = _random_contacts(rng, int(rng.integers(1, 4)), 2)
        cone = twist_cone(contacts, atol=ATOL)
        for t in cone.generators:
            x, y, w = np.asarray(instantaneous_center(t))
            for c in contacts:
                (nx, ny), (px, py) = c.normal, c.point
                side = nx * y - ny * x - w * (nx * py - ny * px)
                assert side >= -CHECK
                checked += 1
    assert checked > 100


def test_twist_cone_faces_describe_the_cone(rng: np.random.Generator) -> None:
    for dim in (2, 3):
        for n in (1, 2, 3, 4, 8):
            contacts = _random_contacts(rng, n, dim)
            cone = twist_cone(contacts, atol=ATOL)
            d = 3 if dim == 2 else 6
            cov = (
                cone.face_wrenches
                if dim == 2
                else np.hstack((cone.face_wrenches[:, 3:], cone.face_wrenches[:, :3]))
            )
            if cone.generators.size:
                assert np.all(cone.generators @ cov.T >= -CHECK)
            # for a cone with interior, every facet wrench is one of the contact wrenches
            if cone.dimension == d:
                for u in cone.face_wrenches[: cone.facet_count]:
                    assert any(np.linalg.norm(u - w) < 1e-8 for w in _unit(cone.wrenches))
            assert cone.dimension + cone.face_wrenches[cone.facet_count :].shape[0] // 2 == d


# -- one polyhedral-cone value for cones and duality ------------------------------------


def test_polyhedral_cone_value_is_validated_frozen_and_its_supplement_swaps() -> None:
    from mechmanip.convex.polyhedral import PolyhedralCone

    g = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1.0]])
    cone = PolyhedralCone.from_generators(g)
    assert cone.ambient == 3 and cone.normals is None and not cone.generators.flags.writeable
    supp = cone.supplementary()
    assert supp.generators is None and np.array_equal(supp.normals, g)
    assert supp.supplementary() == cone
    with pytest.raises(ValidationError):
        PolyhedralCone(None, None)
    with pytest.raises(ShapeError):
        PolyhedralCone(np.eye(2), np.eye(3))
    with pytest.raises(NonFiniteError):
        PolyhedralCone.from_normals([[np.nan, 0.0]])


def test_cone_functions_take_the_value_and_agree_with_arrays() -> None:
    from mechmanip.convex.polyhedral import PolyhedralCone

    rng = np.random.default_rng(5)
    for _ in range(20):
        g = rng.normal(size=(int(rng.integers(2, 7)), 3))
        cone = PolyhedralCone.from_generators(g)
        faces = cone_faces(cone, atol=ATOL)
        assert np.array_equal(faces.normals, cone_faces(g, atol=ATOL).normals)
        v = rng.normal(size=3)
        assert cone_contains(cone, v).holds == cone_contains(g, v).holds
        assert cone_is_full_space(cone).holds == cone_is_full_space(g).holds
        # the faces' value describes the same cone: its edges span pos(G)
        by_faces = faces.cone
        assert by_faces.generators is None
        edges = cone_edges(by_faces, atol=ATOL)
        assert _same_cone(edges.edges, g)
        assert _same_cone(cone_edges(cone, atol=ATOL).edges, g)  # edges of a generated cone
        # supp(V) from the value (descriptions exchanged) = supp(V) from the rows
        assert _same_cone(
            supplementary_cone(cone, atol=ATOL).edges, supplementary_cone(g, atol=ATOL).edges
        )
        assert _same_cone(supplementary_cone(by_faces, atol=ATOL).edges, faces.normals)
        both = cone_edges(faces.normals, atol=ATOL).cone
        assert _same_cone(cone_faces(both, atol=ATOL).normals, faces.normals)
    with pytest.raises(ValidationError):
        cone_contains(PolyhedralCone.from_normals(np.eye(2)), [1.0, 1.0])


def test_twist_cone_value_is_the_feasible_twists() -> None:
    block = [Contact.frictionless([-1, 0], [0, 1]), Contact.frictionless([1, 0], [0, 1])]
    t = twist_cone(block, atol=ATOL)
    cone = t.cone
    assert cone.ambient == 3 and np.array_equal(cone.generators, t.generators)
    assert np.all(cone.normals @ cone.generators.T >= -1e-12)
