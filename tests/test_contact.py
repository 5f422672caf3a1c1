"""Tests of mechmanip.contact: point contacts, friction cones and wrench generators."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.contact import (
    Contact,
    ContactModel,
    FrictionConeData,
    planar_cross,
    tangent_basis,
    wrench_matrix,
)
from mechmanip.errors import (
    FrictionError,
    MechmanipError,
    NonFiniteError,
    NormalError,
    ShapeError,
    ValidationError,
)
from mechmanip.screws import contact_screw

ATOL = 1e-12
PI = math.pi

AXES = [
    (1.0, 0.0, 0.0),
    (-1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, -1.0, 0.0),
    (0.0, 0.0, 1.0),
    (0.0, 0.0, -1.0),
]

unit3 = (
    st.tuples(*[st.floats(-1.0, 1.0)] * 3)
    .filter(lambda v: float(np.linalg.norm(v)) > 0.1)
    .map(lambda v: np.asarray(v) / np.linalg.norm(v))
)
point3 = st.tuples(*[st.floats(-5.0, 5.0)] * 3).map(np.asarray)
mus = st.floats(0.01, 3.0)


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _split(force: np.ndarray, normal: np.ndarray) -> tuple[float, float]:
    """Normal component and tangential magnitude of a force."""
    fn = float(force @ normal)
    return fn, float(np.linalg.norm(force - fn * normal))


def _random_contacts(rng: np.random.Generator, dim: int, n: int) -> list[Contact]:
    out = []
    for i in range(n):
        p = rng.standard_normal(dim)
        u = _unit(rng.standard_normal(dim))
        kind = i % 3
        if kind == 0:
            out.append(Contact.frictionless(p, u))
        elif kind == 1:
            out.append(Contact(p, u, mu=float(rng.uniform(0.1, 1.5))))
        else:
            out.append(Contact(p, u, mu=0.0))  # Coulomb with mu = 0: the normal only
    rng.shuffle(out)
    return out


# ----------------------------------------------------------------------------
# Validation
# ----------------------------------------------------------------------------


def test_contact_accepts_planar_and_spatial_input() -> None:
    c = Contact([1, 2], [0, 1], mu=0.5)
    assert (c.dim, c.is_planar, c.wrench_dim) == (2, True, 3)
    assert c.model is ContactModel.COULOMB
    assert isinstance(c.mu, float)
    s = Contact([1, 2, 3], [0, 0, 1], 0.3, "soft_finger", 0.01)
    assert (s.dim, s.is_planar, s.wrench_dim) == (3, False, 6)
    assert s.model is ContactModel.SOFT_FINGER
    assert s.torsion == 0.01
    assert Contact([0, 0], [1, 0], model=ContactModel.FRICTIONLESS).mu == 0.0
    assert Contact([0, 0], [1, 0], model="frictionless").model is ContactModel.FRICTIONLESS
    assert Contact([0, 0], [1, 0], mu=0.0).friction_angle == 0.0
    assert Contact([0, 0], [1, 0], mu=1.0).friction_angle == pytest.approx(PI / 4, abs=ATOL)
    # the unit-normal check tolerates round-off and rescales exactly
    n = Contact([0, 0, 0], [0, 0, 1 + 1e-12]).normal
    assert float(np.linalg.norm(n)) == 1.0


@pytest.mark.parametrize(
    ("kwargs", "error", "pattern"),
    [
        ({"point": [0, np.nan], "normal": [0, 1]}, NonFiniteError, "Expected point to be finite"),
        ({"point": [0, 0], "normal": [np.inf, 0]}, NonFiniteError, "normal to be finite"),
        (
            {"point": [0, 0, 0, 0], "normal": [0, 1]},
            ShapeError,
            r"Expected point as a vector of shape \(2,\) or \(3,\), got an array of shape \(4,\)",
        ),
        (
            {"point": [[0, 0]], "normal": [0, 1]},
            ShapeError,
            r"shape \(2,\) or \(3,\), got an array of shape \(1, 2\)",
        ),
        (
            {"point": [0, 0, 0], "normal": [0, 1]},
            ShapeError,
            r"Expected normal as a vector of shape \(3,\), got an array of shape \(2,\)",
        ),
        ({"point": [0, 0, 0], "normal": [0, 0, 0]}, NormalError, "got the zero vector"),
        ({"point": [0, 0], "normal": [0, 2]}, NormalError, "unit vector, got norm 2"),
        ({"point": [0, 0], "normal": [0.6, 0.7]}, NormalError, "got norm 0.921954"),
        (
            {"point": [0, 0], "normal": [0, 1], "mu": -0.1},
            FrictionError,
            "Expected mu to be a finite friction coefficient >= 0, got -0.1",
        ),
        ({"point": [0, 0], "normal": [0, 1], "mu": np.nan}, FrictionError, "got nan"),
        ({"point": [0, 0], "normal": [0, 1], "mu": np.inf}, FrictionError, "got inf"),
        ({"point": [0, 0], "normal": [0, 1], "mu": "lots"}, FrictionError, "got 'lots'"),
        (
            {"point": [0, 0], "normal": [0, 1], "mu": 0.5, "model": "frictionless"},
            ValidationError,
            "Expected mu = 0 for a frictionless contact, got mu = 0.5",
        ),
        (
            {"point": [0, 0], "normal": [0, 1], "mu": 0.5, "model": "soft_finger"},
            ValidationError,
            "Expected a spatial point for a soft-finger contact",
        ),
        (
            {"point": [0, 0, 0], "normal": [0, 0, 1], "mu": 0.5, "torsion": 0.1},
            ValidationError,
            "Expected torsion = 0 unless model='soft_finger', got torsion = 0.1",
        ),
        (
            {"point": [0, 0, 0], "normal": [0, 0, 1], "model": "soft_finger", "torsion": -1},
            FrictionError,
            "Expected torsion to be a finite friction coefficient >= 0",
        ),
        (
            {"point": [0, 0], "normal": [0, 1], "model": "sticky"},
            ValidationError,
            "Expected model to be one of 'frictionless', 'coulomb', 'soft_finger', got 'sticky'",
        ),
    ],
)
def test_contact_validation(kwargs: dict, error: type, pattern: str) -> None:
    with pytest.raises(error, match=pattern):
        Contact(**kwargs)


def test_contact_errors_are_value_errors_and_package_errors() -> None:
    with pytest.raises(ValueError, match="unit vector"):
        Contact([0, 0], [1, 1])
    with pytest.raises(MechmanipError, match="friction coefficient"):
        Contact([0, 0], [1, 0], mu=-1)


def test_from_direction_normalises() -> None:
    c = Contact.from_direction([0, 0], [0, 5])
    np.testing.assert_array_equal(c.normal, [0, 1])
    rng = np.random.default_rng(0)
    for _ in range(20):
        d = rng.standard_normal(3) * rng.uniform(0.01, 100)
        c = Contact.from_direction([1, 2, 3], d, mu=0.4)
        np.testing.assert_allclose(c.normal, d / np.linalg.norm(d), atol=1e-15)
        assert c.mu == 0.4
    s = Contact.from_direction([0, 0, 0], [0, 0, 3], 0.2, "soft_finger", 0.05)
    assert (s.model, s.torsion) == (ContactModel.SOFT_FINGER, 0.05)
    with pytest.raises(NormalError, match="Expected a non-zero normal direction"):
        Contact.from_direction([0, 0, 0], [0, 0, 0])
    with pytest.raises(
        ShapeError, match=r"Expected direction as a vector of shape \(2,\) or \(3,\)"
    ):
        Contact.from_direction([0, 0], [1, 2, 3, 4])
    with pytest.raises(ShapeError, match=r"Expected normal as a vector of shape \(2,\)"):
        Contact.from_direction([0, 0], [1, 2, 3])
    with pytest.raises(NonFiniteError, match="direction to be finite"):
        Contact.from_direction([0, 0], [np.nan, 1])


def test_from_direction_rejects_unknown_model_with_validation_error() -> None:
    with pytest.raises(ValidationError, match="Expected model to be one of"):
        Contact.from_direction([0, 0], [0, 1], model="sticky")


def test_contact_is_frozen_comparable_and_hashable() -> None:
    c = Contact([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], mu=0.5)
    for name, value in (("point", np.zeros(3)), ("mu", 0.1), ("model", ContactModel.COULOMB)):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(c, name, value)
    for array in (c.point, c.normal):
        assert not array.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0
    source = np.array([1.0, 2.0, 3.0])
    d = Contact(source, [0, 0, 1], mu=0.5)
    source[0] = 9.0  # the contact holds a copy
    assert d.point[0] == 1.0
    assert c == d
    assert c != Contact([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], mu=0.6)
    assert c != Contact([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], mu=0.5, model="soft_finger")
    assert len({c, d}) == 1


def test_equal_contacts_hash_equal_with_signed_zeros() -> None:
    c, d = Contact([0.0, 0.0], [0.0, 1.0]), Contact([-0.0, 0.0], [0.0, 1.0])
    assert c == d
    assert hash(c) == hash(d)


# ----------------------------------------------------------------------------
# Tangent bases
# ----------------------------------------------------------------------------


@pytest.mark.parametrize("normal", AXES)
def test_tangent_basis_at_the_coordinate_axes(normal: tuple) -> None:
    t = tangent_basis(normal)
    assert t.shape == (2, 3)
    frame = np.vstack((t, normal))
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=ATOL)
    np.testing.assert_allclose(np.cross(t[0], t[1]), normal, atol=ATOL)
    assert np.linalg.det(frame) == pytest.approx(1.0, abs=ATOL)


@settings(max_examples=200, deadline=None)
@given(unit3)
def test_tangent_basis_is_orthonormal_and_right_handed(n) -> None:
    t1, t2 = tangent_basis(n)
    frame = np.vstack((t1, t2, n))
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(np.cross(t1, t2), n, atol=1e-12)


def test_planar_tangent_is_the_normal_turned_left() -> None:
    rng = np.random.default_rng(1)
    for n in [_unit(v) for v in rng.standard_normal((20, 2))] + [np.array([0.0, 1.0])]:
        t = tangent_basis(n)
        assert t.shape == (1, 2)
        np.testing.assert_allclose(t[0], [-n[1], n[0]], atol=0)
        assert planar_cross(n, t[0]) == pytest.approx(1.0, abs=ATOL)
        assert abs(float(t[0] @ n)) < ATOL
    np.testing.assert_array_equal(tangent_basis([0.0, 1.0]), [[-1.0, 0.0]])


def test_tangent_basis_validation() -> None:
    with pytest.raises(NormalError, match="got norm 2"):
        tangent_basis([0, 0, 2])
    with pytest.raises(NormalError, match="zero vector"):
        tangent_basis([0, 0])
    with pytest.raises(ShapeError, match=r"Expected normal as a vector of shape \(2,\) or \(3,\)"):
        tangent_basis([1, 0, 0, 0])
    with pytest.raises(NonFiniteError, match="NaN"):
        tangent_basis([np.nan, 0, 1])
    np.testing.assert_allclose(tangent_basis([0, 0, 1.001], atol=0.01)[0] @ [0, 0, 1], 0.0)


def test_tangent_basis_rejects_non_numeric_input_with_shape_error() -> None:
    with pytest.raises(ShapeError, match="real numbers"):
        tangent_basis(["a", "b"])


def test_planar_cross() -> None:
    assert planar_cross([1, 0], [0, 1]) == 1.0
    assert planar_cross([0, 1], [1, 0]) == -1.0
    assert planar_cross([2, 3], [4, 6]) == 0.0
    rng = np.random.default_rng(2)
    a, b = rng.standard_normal((2, 2))
    assert planar_cross(a, b) == pytest.approx(np.cross([*a, 0], [*b, 0])[2], abs=1e-15)
    with pytest.raises(ShapeError, match=r"Expected a as a vector of shape \(2,\)"):
        planar_cross([1, 0, 0], [0, 1])


# ----------------------------------------------------------------------------
# Wrenches and generators
# ----------------------------------------------------------------------------


def test_force_wrench_and_normal_wrench() -> None:
    c = Contact([1, 0], [-1, 0])
    np.testing.assert_array_equal(c.force_wrench([0, 1]), [0, 1, 1])
    np.testing.assert_array_equal(c.normal_wrench(), [-1, 0, 0])
    rng = np.random.default_rng(3)
    for _ in range(20):
        p, u, f = rng.standard_normal((3, 3))
        u = _unit(u)
        s = Contact(p, u, mu=0.5)
        np.testing.assert_allclose(s.force_wrench(f), np.concatenate((f, np.cross(p, f))), atol=0)
        # the normal wrench is the contact screw (eq. 3.150)
        np.testing.assert_allclose(s.normal_wrench(), contact_screw(p, u).vector, atol=1e-15)
    with pytest.raises(ShapeError, match=r"Expected force as a vector of shape \(2,\)"):
        c.force_wrench([0, 1, 0])


def test_frictionless_and_zero_friction_give_the_normal_only() -> None:
    for c in (
        Contact.frictionless([1, 2], [0, 1]),
        Contact([1, 2], [0, 1], mu=0.0),
        Contact.frictionless([1, 2, 3], [0, 0, 1]),
        Contact([1, 2, 3], [0, 0, 1], mu=0.0),
    ):
        g = c.wrench_generators()
        assert g.shape == (1, c.wrench_dim)
        np.testing.assert_allclose(g[0], c.normal_wrench(), atol=0)
    np.testing.assert_array_equal(
        Contact.frictionless([0, 0], [1, 0]).wrench_generators(), [[1.0, 0.0, 0.0]]
    )


def test_planar_coulomb_edges_make_the_friction_angle() -> None:
    rng = np.random.default_rng(4)
    for _ in range(30):
        p = rng.standard_normal(2)
        n = _unit(rng.standard_normal(2))
        mu = float(rng.uniform(0.05, 2.0))
        c = Contact(p, n, mu=mu)
        g = c.wrench_generators()
        assert g.shape == (2, 3)
        sides = []
        for row in g:
            f = row[:2]
            angle = math.atan2(abs(planar_cross(n, f)), float(f @ n))
            assert angle == pytest.approx(math.atan(mu), abs=1e-12)
            assert float(f @ n) == pytest.approx(1.0, abs=1e-12)  # unit normal component
            assert row[2] == pytest.approx(planar_cross(p, f), abs=1e-12)  # moment p x f
            sides.append(math.copysign(1.0, planar_cross(n, f)))
        assert sorted(sides) == [-1.0, 1.0]  # one edge on each side of the normal
    # the module docstring example
    np.testing.assert_allclose(
        Contact([1.0, 0.0], [-1.0, 0.0], mu=0.5).wrench_generators(),
        [[-1.0, 0.5, 0.5], [-1.0, -0.5, -0.5]],
        atol=ATOL,
    )


@pytest.mark.parametrize("edges", [3, 4, 5, 8, 16])
@pytest.mark.parametrize("inscribed", [True, False])
def test_spatial_pyramid_edges(edges: int, inscribed: bool) -> None:
    rng = np.random.default_rng(edges)
    for normal in [*AXES, *(_unit(v) for v in rng.standard_normal((5, 3)))]:
        p = rng.standard_normal(3)
        n = np.asarray(normal)
        mu = float(rng.uniform(0.1, 1.5))
        g = Contact(p, n, mu=mu).wrench_generators(edges=edges, inscribed=inscribed)
        assert g.shape == (edges, 6)
        radius = mu if inscribed else mu / math.cos(PI / edges)
        tangents = []
        for row in g:
            f = row[:3]
            fn, ft = _split(f, n)
            assert fn == pytest.approx(1.0, abs=1e-12)
            assert ft == pytest.approx(radius, abs=1e-12)
            np.testing.assert_allclose(row[3:], np.cross(p, f), atol=1e-12)
            tangents.append(f - fn * n)
        # the edges are evenly spread around the normal
        tangents = np.array(tangents)
        for a, b in zip(tangents, np.roll(tangents, -1, axis=0), strict=True):
            cos_ab = float(a @ b) / radius**2
            assert cos_ab == pytest.approx(math.cos(2 * PI / edges), abs=1e-12)
        # inscribed: edges on the exact cone, faces inside it; circumscribed: the
        # face midlines touch the cone, so the pyramid contains it
        mids = 0.5 * (g[:, :3] + np.roll(g[:, :3], -1, axis=0))
        for m in mids:
            fn, ft = _split(m, n)
            if inscribed:
                assert ft <= mu * fn + 1e-12
            else:
                assert ft == pytest.approx(mu * fn, abs=1e-12)


def test_soft_finger_adds_two_torsion_generators() -> None:
    rng = np.random.default_rng(5)
    p = rng.standard_normal(3)
    n = _unit(rng.standard_normal(3))
    c = Contact(p, n, mu=0.4, model="soft_finger", torsion=0.02)
    coulomb = Contact(p, n, mu=0.4).wrench_generators(edges=6)
    g = c.wrench_generators(edges=6)
    assert g.shape == (8, 6)
    np.testing.assert_allclose(g[:6], coulomb, atol=1e-15)
    base = c.normal_wrench()
    extra = {tuple(np.round(r - base, 12)) for r in g[6:]}
    assert extra == {
        tuple(np.round(np.concatenate((np.zeros(3), 0.02 * n)), 12)),
        tuple(np.round(np.concatenate((np.zeros(3), -0.02 * n)), 12)),
    }
    # soft finger without sliding friction: normal plus the two torsion generators
    g0 = Contact(p, n, mu=0.0, model="soft_finger", torsion=0.02).wrench_generators()
    assert g0.shape == (3, 6)
    for row in g0:
        np.testing.assert_allclose(row[:3], n, atol=1e-15)
    # torsion 0 makes a soft finger a hard finger
    np.testing.assert_allclose(
        Contact(p, n, mu=0.4, model="soft_finger").wrench_generators(),
        Contact(p, n, mu=0.4).wrench_generators(),
        atol=0,
    )


def test_wrench_generators_validates_edges() -> None:
    c = Contact([0, 0, 0], [0, 0, 1], mu=1.0)
    for bad in (2, 0, -4, 4.5, True):
        with pytest.raises(ValidationError, match="Expected edges to be an integer >= 3"):
            c.wrench_generators(edges=bad)
    assert c.wrench_generators(edges=4.0).shape == (4, 6)


# ----------------------------------------------------------------------------
# Exact friction cones as images of second-order cones
# ----------------------------------------------------------------------------


def _random_soc_boundary(rng: np.random.Generator, m: int, n: int) -> np.ndarray:
    """Points y with ||y[1:]|| = y[0] > 0."""
    y0 = rng.uniform(0.1, 3.0, n)
    d = rng.standard_normal((n, m - 1))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.column_stack((y0, y0[:, None] * d))


def test_friction_cone_shapes() -> None:
    assert Contact([0, 0], [0, 1], mu=0.5).friction_cone().basis.shape == (3, 2)
    assert Contact([0, 0, 0], [0, 0, 1], mu=0.5).friction_cone().size == 3
    assert Contact([0, 0, 0], [0, 0, 1], 0.5, "soft_finger", 0.1).friction_cone().size == 4
    assert Contact.frictionless([0, 0, 0], [0, 0, 1]).friction_cone().basis.shape == (6, 1)
    assert Contact.frictionless([0, 0], [0, 1]).friction_cone().size == 1
    cone = Contact([0, 0, 0], [0, 0, 1], mu=0.5).friction_cone()
    assert isinstance(cone, FrictionConeData)
    assert not cone.basis.flags.writeable
    with pytest.raises(dataclasses.FrozenInstanceError):
        cone.basis = np.zeros((6, 3))  # type: ignore[misc]
    np.testing.assert_allclose(cone.basis[:, 0], [0, 0, 1, 0, 0, 0], atol=0)


@settings(max_examples=100, deadline=None)
@given(point3, unit3, mus, st.integers(0, 2**32 - 1))
def test_spatial_friction_cone_boundary_is_the_coulomb_cone(p, n, mu, seed) -> None:
    rng = np.random.default_rng(seed)
    basis = Contact(p, n, mu=mu).friction_cone().basis
    for y in _random_soc_boundary(rng, 3, 10):
        w = basis @ y
        fn, ft = _split(w[:3], n)
        assert fn == pytest.approx(y[0], abs=1e-12)
        assert ft == pytest.approx(mu * fn, rel=1e-10, abs=1e-12)
        np.testing.assert_allclose(w[3:], np.cross(p, w[:3]), atol=1e-10)


def test_friction_cone_reproduces_exactly_the_coulomb_forces() -> None:
    rng = np.random.default_rng(6)
    for _ in range(30):
        p = rng.standard_normal(3)
        n = _unit(rng.standard_normal(3))
        mu = float(rng.uniform(0.1, 2.0))
        c = Contact(p, n, mu=mu)
        basis = c.friction_cone().basis
        t1, t2 = c.tangents()
        for _ in range(10):
            fn = float(rng.uniform(0.1, 2.0))
            ratio = float(rng.uniform(0.0, 1.5))  # |f_t| / (mu f_n): > 1 is outside
            phi = float(rng.uniform(0, 2 * PI))
            f = fn * n + ratio * mu * fn * (math.cos(phi) * t1 + math.sin(phi) * t2)
            w = c.force_wrench(f)
            y, *_ = np.linalg.lstsq(basis, w, rcond=None)
            np.testing.assert_allclose(basis @ y, w, atol=1e-12)  # every contact force is reached
            inside = float(np.linalg.norm(y[1:])) <= y[0] + 1e-12
            assert inside == (ratio <= 1.0 + 1e-12)
        # interior points of the second-order cone map strictly inside
        y = np.array([1.0, 0.3, -0.4])
        fn, ft = _split(basis[:3] @ y, n)
        assert ft == pytest.approx(0.5 * mu * fn, abs=1e-12)


def test_planar_friction_cone_spans_the_edges() -> None:
    rng = np.random.default_rng(7)
    for _ in range(20):
        p = rng.standard_normal(2)
        n = _unit(rng.standard_normal(2))
        mu = float(rng.uniform(0.1, 2.0))
        c = Contact(p, n, mu=mu)
        basis = c.friction_cone().basis
        edges = c.wrench_generators()
        # the two boundary rays y = (1, -1), (1, 1) are the two edges
        np.testing.assert_allclose(basis @ [1.0, -1.0], edges[0], atol=1e-12)
        np.testing.assert_allclose(basis @ [1.0, 1.0], edges[1], atol=1e-12)


def test_soft_finger_cone_is_elliptic() -> None:
    rng = np.random.default_rng(8)
    p = rng.standard_normal(3)
    n = _unit(rng.standard_normal(3))
    mu, tau = 0.6, 0.03
    basis = Contact(p, n, mu=mu, model="soft_finger", torsion=tau).friction_cone().basis
    for y in _random_soc_boundary(rng, 4, 50):
        w = basis @ y
        fn, ft = _split(w[:3], n)
        torsion = float((w[3:] - np.cross(p, w[:3])) @ n)  # moment about the contact point
        assert (ft / mu) ** 2 + (torsion / tau) ** 2 == pytest.approx(fn**2, rel=1e-10)
        # the moment about the contact point is pure torsion about the normal
        np.testing.assert_allclose(w[3:] - np.cross(p, w[:3]), torsion * n, atol=1e-12)


def test_generators_lie_in_the_exact_cone() -> None:
    rng = np.random.default_rng(9)
    for _ in range(20):
        p = rng.standard_normal(3)
        n = _unit(rng.standard_normal(3))
        mu = float(rng.uniform(0.1, 2.0))
        c = Contact(p, n, mu=mu)
        basis = c.friction_cone().basis
        for row in c.wrench_generators(edges=7):
            y, *_ = np.linalg.lstsq(basis, row, rcond=None)
            np.testing.assert_allclose(basis @ y, row, atol=1e-12)
            assert float(np.linalg.norm(y[1:])) <= y[0] + 1e-12


# ----------------------------------------------------------------------------
# wrench_matrix
# ----------------------------------------------------------------------------


def test_wrench_matrix_shapes_and_owners() -> None:
    w, owner = wrench_matrix([Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])])
    assert w.shape == (3, 2)
    assert owner.tolist() == [0, 1]
    assert owner.dtype == np.int64
    contacts = [
        Contact([0, 0, 0], [0, 0, 1], mu=0.5),
        Contact.frictionless([1, 0, 0], [0, 0, 1]),
        Contact([0, 1, 0], [0, 0, 1], 0.3, "soft_finger", 0.01),
    ]
    w, owner = wrench_matrix(contacts, edges=5)
    assert w.shape == (6, 5 + 1 + 7)
    assert owner.tolist() == [0] * 5 + [1] + [2] * 7
    w, owner = wrench_matrix(contacts[:2], edges=3)
    assert w.shape == (6, 4)
    assert owner.tolist() == [0, 0, 0, 1]


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("edges", [3, 4, 7])
@pytest.mark.parametrize("inscribed", [True, False])
def test_wrench_matrix_stacks_the_generators(dim: int, edges: int, inscribed: bool) -> None:
    rng = np.random.default_rng(100 * dim + edges)
    for n_contacts in (1, 2, 5, 9):
        contacts = _random_contacts(rng, dim, n_contacts)
        if dim == 3:  # normals along the axes: ties in the least-aligned axis
            contacts += [Contact(rng.standard_normal(3), a, mu=0.5) for a in AXES[:n_contacts]]
        else:
            contacts.append(Contact(rng.standard_normal(2), [0.0, -1.0], mu=0.5))
        if dim == 3 and n_contacts == 5:
            contacts.append(Contact(rng.standard_normal(3), [0, 1, 0], 0.2, "soft_finger", 0.1))
        w, owner = wrench_matrix(contacts, edges=edges, inscribed=inscribed)
        blocks = [c.wrench_generators(edges=edges, inscribed=inscribed) for c in contacts]
        np.testing.assert_allclose(w, np.vstack(blocks).T, atol=1e-14)
        expected_owner = np.concatenate([np.full(len(b), i) for i, b in enumerate(blocks)])
        np.testing.assert_array_equal(owner, expected_owner)
        assert w.flags.c_contiguous


def test_wrench_matrix_validation() -> None:
    planar, spatial = Contact([0, 0], [0, 1]), Contact([0, 0, 0], [0, 0, 1])
    with pytest.raises(
        ValidationError, match="Expected all contacts to be planar or all spatial, got a mixture"
    ):
        wrench_matrix([planar, spatial])
    with pytest.raises(ValidationError, match="at least one contact"):
        wrench_matrix([])
    with pytest.raises(ValidationError, match=r"Expected contacts\[1\] to be a Contact, got list"):
        wrench_matrix([planar, [0, 0]])
    with pytest.raises(ValidationError, match="edges to be an integer >= 3"):
        wrench_matrix([spatial], edges=2)
    w, _ = wrench_matrix(iter([planar, planar]))  # any iterable
    assert w.shape == (3, 2)


def test_pyramid_edges_default_is_the_one_package_default() -> None:
    """Issue 15: one default number of pyramid edges (tolerances.PYRAMID_EDGES) everywhere."""
    from mechmanip.tolerances import PYRAMID_EDGES

    c = Contact([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu=0.5)
    assert PYRAMID_EDGES == 8
    assert c.wrench_generators().shape == (PYRAMID_EDGES, 6)
    w, owner = wrench_matrix([c, Contact([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu=0.5)])
    assert w.shape == (6, 2 * PYRAMID_EDGES) and owner.tolist() == [0] * 8 + [1] * 8
    np.testing.assert_array_equal(c.wrench_generators(), c.wrench_generators(edges=8))


# ----------------------------------------------------------------------------
# ContactSet: contacts as arrays (issue 18)
# ----------------------------------------------------------------------------


def _random_set(n: int, dim: int, seed: int):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    p = rng.standard_normal((n, dim))
    nrm = rng.standard_normal((n, dim))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return p, nrm, rng.uniform(0.0, 1.0, n)


@pytest.mark.parametrize("dim", [2, 3])
def test_contact_set_round_trips_and_matches_the_contact_list(dim: int) -> None:
    from mechmanip.contact import ContactSet, validate_contacts

    p, nrm, mu = _random_set(500, dim, dim)
    mu[::7] = 0.0
    s = ContactSet(p, nrm, mu)
    items = s.to_contacts()
    assert len(s) == 500 and s.dim == dim and all(isinstance(c, Contact) for c in items)
    for i in (0, 17, 499):
        ref = Contact(p[i], nrm[i], mu[i])
        np.testing.assert_allclose(items[i].normal, ref.normal, rtol=0, atol=1e-15)
        assert items[i].mu == ref.mu and items[i].model is ref.model
        np.testing.assert_array_equal(s[i].point, ref.point)
    back = ContactSet.from_contacts(items)
    np.testing.assert_array_equal(back.points, s.points)
    np.testing.assert_allclose(back.normals, s.normals, rtol=0, atol=1e-15)
    for edges in (3, 8):
        w, owner = s.wrench_matrix(edges=edges)
        w_ref, owner_ref = wrench_matrix(
            [Contact(a, b, m) for a, b, m in zip(p, nrm, mu, strict=True)], edges=edges
        )
        np.testing.assert_allclose(w, w_ref, rtol=0, atol=1e-14)
        np.testing.assert_array_equal(owner, owner_ref)
    assert len(validate_contacts(s)) == 500
    assert len(s[10:20]) == 10 and s[-1].point.tolist() == p[-1].tolist()


def test_contact_set_models_and_statics_accept_it() -> None:
    from mechmanip.contact import ContactSet
    from mechmanip.convex import force_closure

    square = ContactSet(
        [[1, 0], [0, 1], [-1, 0], [0, -1]], [[-1, 0], [0, -1], [1, 0], [0, 1]], mu=0.3
    )
    r = force_closure(square)
    r_list = force_closure(square.to_contacts())
    assert r.holds == r_list.holds and r.status == r_list.status
    soft = ContactSet(
        [[0, 0, 1], [0, 0, -1]], [[0, 0, -1], [0, 0, 1]], mu=0.5, model="soft_finger", torsion=0.1
    )
    w, _ = soft.wrench_matrix(edges=4)
    w_ref, _ = wrench_matrix(soft.to_contacts(), edges=4)
    np.testing.assert_array_equal(w, w_ref)
    frictionless = ContactSet([[0, 0]], [[0, 1]], model="frictionless")
    assert frictionless.wrench_matrix()[0].shape == (3, 1)
    with pytest.raises(ValidationError, match="one model"):
        ContactSet.from_contacts([Contact([0, 0], [0, 1]), Contact.frictionless([1, 0], [0, 1])])


def test_contact_set_validation() -> None:
    from mechmanip.contact import ContactSet, validate_contacts
    from mechmanip.errors import FrictionError, NonFiniteError, NormalError, ShapeError

    with pytest.raises(ShapeError, match=r"\(n, 2\) or \(n, 3\)"):
        ContactSet([[0, 0, 0, 0]], [[0, 0, 0, 1]])
    with pytest.raises(ShapeError, match="normals"):
        ContactSet([[0, 0]], [[0, 0, 1]])
    with pytest.raises(NonFiniteError):
        ContactSet([[np.nan, 0]], [[0, 1]])
    with pytest.raises(NormalError, match=r"normals\[1\] to be a unit vector, got norm 2"):
        ContactSet([[0, 0], [1, 0]], [[0, 1], [0, 2]])
    with pytest.raises(NormalError, match=r"norm 1.00000099"):
        ContactSet([[0, 0]], [[0, 1.000001]])  # .6g would print "norm 1"
    with pytest.raises(FrictionError, match=r"mu\[1\]"):
        ContactSet([[0, 0], [1, 0]], [[0, 1], [0, 1]], mu=[0.1, -0.2])
    with pytest.raises(FrictionError):
        ContactSet([[0, 0]], [[0, 1]], mu=np.nan)
    with pytest.raises(FrictionError):
        ContactSet([[0, 0]], [[0, 1]], mu="0.3")
    with pytest.raises(ShapeError):
        ContactSet([["0", "0"]], [[0, 1]])
    with pytest.raises(ValidationError, match="frictionless"):
        ContactSet([[0, 0]], [[0, 1]], mu=0.2, model="frictionless")
    with pytest.raises(ValidationError, match="soft-finger"):
        ContactSet([[0, 0]], [[0, 1]], model="soft_finger")
    with pytest.raises(ValidationError, match="torsion"):
        ContactSet([[0, 0, 0]], [[0, 0, 1]], torsion=0.1)
    with pytest.raises(ValidationError, match="empty"):
        validate_contacts(ContactSet(np.zeros((0, 2)), np.zeros((0, 2))))
