"""Tests of mechmanip.planar: oriented plane, centres, centrodes, Grübler (Mason 2001, ch. 2, 5)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.errors import MechmanipError, NonFiniteError, ShapeError, ValidationError
from mechmanip.planar import (
    Centrodes,
    OrientedPoint,
    PlanarTwist,
    PlanarWrench,
    centrodes,
    centrodes_from_derivatives,
    displacement_from_points,
    elliptic_trammel_poses,
    force_dual,
    four_bar_instantaneous_center,
    four_bar_joints,
    four_bar_poses,
    grubler,
    grubler_loops,
    instantaneous_center,
    rotation_center,
    rotation_center_of_displacement,
    same_point,
    twist_from_center,
    wrench_from_dual,
)

ATOL = 1e-12

# A generic crank-rocker four-bar (Grashof): ground pivots, crank, coupler, rocker.
FOUR_BAR = ((0.0, 0.0), (3.0, 0.5), 1.0, 3.5, 2.5)
# A crank interval on which its coupler's centre stays within ~10 of the origin.
BOUNDED_CRANK = (2.2, 4.6)
# A crank interval on which the centre passes through the line at infinity (phi ~ 1.6).
THROUGH_INFINITY_CRANK = (1.0, 2.2)


def rot(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def velocity_at(twist: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Velocity of the body point at ``point`` for the planar twist (vx, vy, omega)."""
    vx, vy, w = twist
    return np.array([vx - w * point[1], vy + w * point[0]])


finite_floats = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False)
twists_with_rotation = st.tuples(
    finite_floats,
    finite_floats,
    st.floats(min_value=0.01, max_value=10.0) | st.floats(min_value=-10.0, max_value=-0.01),
)


# ---------------------------------------------------------------------------
# OrientedPoint
# ---------------------------------------------------------------------------


def test_oriented_point_stores_unit_read_only_triple() -> None:
    p = OrientedPoint.from_homogeneous([3.0, 0.0, 4.0])
    np.testing.assert_allclose(p.homogeneous, [0.6, 0.0, 0.8], atol=ATOL)
    assert not p.homogeneous.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        p.homogeneous[0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.homogeneous = np.zeros(3)  # type: ignore[misc]


def test_oriented_point_input_array_is_copied() -> None:
    h = np.array([1.0, 2.0, 1.0])
    p = OrientedPoint.from_homogeneous(h)
    h[0] = 100.0
    np.testing.assert_allclose(p.euclidean, [1.0, 2.0], atol=ATOL)


def test_finite_constructor_and_labels() -> None:
    p = OrientedPoint.finite(2.0, -1.0)
    q = OrientedPoint.finite(2.0, -1.0, sign=-1)
    assert p.sign == 1 and q.sign == -1
    np.testing.assert_allclose(p.euclidean, [2.0, -1.0], atol=ATOL)
    np.testing.assert_allclose(q.euclidean, [2.0, -1.0], atol=ATOL)
    np.testing.assert_allclose(q.homogeneous, -p.homogeneous, atol=ATOL)
    assert p.is_finite() and not p.is_at_infinity()


def test_negative_plane_euclidean_is_x_over_w() -> None:
    # def. 5.5: for w < 0 the Euclidean coordinates are still (x/w, y/w).
    p = OrientedPoint.from_homogeneous([2.0, -4.0, -2.0])
    assert p.sign == -1
    np.testing.assert_allclose(p.euclidean, [-1.0, 2.0], atol=ATOL)


def test_ideal_point_constructor() -> None:
    p = OrientedPoint.at_infinity([0.0, -3.0])
    assert p.sign == 0 and p.is_at_infinity() and not p.is_finite()
    np.testing.assert_allclose(p.direction, [0.0, -1.0], atol=ATOL)
    np.testing.assert_allclose(np.asarray(p), [0.0, -1.0, 0.0], atol=ATOL)


def test_positive_scale_is_same_point_and_antipode_is_not() -> None:
    p = OrientedPoint.from_homogeneous([1.0, 2.0, 3.0])
    assert same_point(p, [2.0, 4.0, 6.0])
    assert not same_point(p, [-1.0, -2.0, -3.0])
    assert p.antipode().sign == -p.sign
    np.testing.assert_allclose(p.antipode().euclidean, p.euclidean, atol=ATOL)
    assert not same_point(p, p.antipode(), atol=1.0)  # antipodes are 2 apart
    ideal = OrientedPoint.at_infinity([1.0, 0.0])
    assert not same_point(ideal, OrientedPoint.at_infinity([-1.0, 0.0]))


def test_same_point_tolerance_is_used() -> None:
    p = OrientedPoint.finite(1.0, 2.0)
    q = OrientedPoint.from_homogeneous([1.0, 2.0, 1.0 + 1e-7])
    assert not same_point(p, q)
    assert same_point(p, q, atol=1e-6)


def test_equality_and_hash_follow_normalised_triple() -> None:
    p = OrientedPoint.finite(1.0, 2.0)
    assert p == OrientedPoint.from_homogeneous([2.0, 4.0, 2.0])
    assert hash(p) == hash(OrientedPoint.from_homogeneous([2.0, 4.0, 2.0]))
    assert p != p.antipode()
    assert p != (1.0, 2.0, 1.0)  # NotImplemented, not an exception
    assert len({p, OrientedPoint.from_homogeneous([0.5, 1.0, 0.5]), p.antipode()}) == 2


def test_repr_round_trips() -> None:
    for p in (
        OrientedPoint.finite(1.5, -2.0, sign=-1),
        OrientedPoint.at_infinity([0.0, 1.0]),
        OrientedPoint.from_homogeneous([1.0, 0.0, 1e-310]),
    ):
        q = eval(repr(p), {"OrientedPoint": OrientedPoint})
        assert same_point(p, q, atol=1e-15)


def test_array_protocol() -> None:
    p = OrientedPoint.finite(0.0, 0.0, sign=-1)
    np.testing.assert_array_equal(np.asarray(p), [0.0, 0.0, -1.0])
    assert np.asarray(p, dtype=np.float32).dtype == np.float32
    copied = np.array(p, copy=True)
    copied[0] = 5.0
    assert p.homogeneous[0] == 0.0


def test_near_ideal_point_uses_tolerance_keyword() -> None:
    p = OrientedPoint.from_homogeneous([1.0, 0.0, 1e-14])
    assert p.sign == 0 and p.is_at_infinity()
    assert p.is_finite(atol=0.0)
    with pytest.raises(ValidationError, match="at infinity"):
        _ = p.euclidean


def test_zero_triple_is_rejected() -> None:
    with pytest.raises(ValidationError, match=r"not all zero, got \(0, 0, 0\)"):
        OrientedPoint.from_homogeneous([0.0, 0.0, 0.0])
    with pytest.raises(ValidationError, match="non-zero"):
        OrientedPoint.at_infinity([0.0, 0.0])


def test_oriented_point_bad_inputs() -> None:
    with pytest.raises(ShapeError, match=r"shape \(3,\), got an array of shape \(2,\)"):
        OrientedPoint.from_homogeneous([1.0, 2.0])
    with pytest.raises(NonFiniteError, match="NaN"):
        OrientedPoint.from_homogeneous([1.0, np.nan, 1.0])
    with pytest.raises(NonFiniteError, match="infinity"):
        OrientedPoint.finite(np.inf, 0.0)
    with pytest.raises(ValidationError, match="sign to be"):
        OrientedPoint.finite(1.0, 1.0, sign=0)
    with pytest.raises(ValidationError, match="sign to be"):
        OrientedPoint.finite(1.0, 1.0, sign=True)


def test_euclidean_and_direction_guard_their_domains() -> None:
    with pytest.raises(ValidationError, match=r"use \.direction"):
        _ = OrientedPoint.at_infinity([1.0, 0.0]).euclidean
    with pytest.raises(ValidationError, match=r"use \.euclidean"):
        _ = OrientedPoint.finite(1.0, 0.0).direction


def test_huge_triples_do_not_overflow() -> None:
    p = OrientedPoint.from_homogeneous([1e308, 1e308, 1e308])
    np.testing.assert_allclose(p.euclidean, [1.0, 1.0], atol=ATOL)


# ---------------------------------------------------------------------------
# Instantaneous centre (section 5.6)
# ---------------------------------------------------------------------------


def test_ic_of_pure_translation_is_at_infinity() -> None:
    c = instantaneous_center([1.0, 0.0, 0.0])
    assert c.is_at_infinity() and c.sign == 0
    # The ideal point perpendicular to the velocity, rotated +90 degrees: (-vy, vx).
    np.testing.assert_allclose(c.direction, [0.0, 1.0], atol=ATOL)


def test_ic_of_unit_rotation_is_origin_positive() -> None:
    c = instantaneous_center([0.0, 0.0, 1.0])
    assert c.sign == 1
    np.testing.assert_allclose(c.euclidean, [0.0, 0.0], atol=ATOL)
    assert instantaneous_center([0.0, 0.0, -2.0]).sign == -1


def test_ic_book_formula() -> None:
    c = instantaneous_center([1.0, 2.0, 4.0])
    np.testing.assert_allclose(c.euclidean, [-0.5, 0.25], atol=ATOL)


@settings(max_examples=200, deadline=None)
@given(twists_with_rotation)
def test_ic_has_zero_velocity(twist: tuple[float, float, float]) -> None:
    t = np.array(twist)
    c = instantaneous_center(t)
    assert c.sign == int(np.sign(t[2]))
    np.testing.assert_allclose(velocity_at(t, c.euclidean), [0.0, 0.0], atol=1e-9)


def test_ic_accepts_array_protocol_objects() -> None:
    class Twist:
        def __array__(self, dtype: object = None, copy: object = None) -> np.ndarray:
            return np.array([0.0, -2.0, 1.0])

    np.testing.assert_allclose(instantaneous_center(Twist()).euclidean, [2.0, 0.0], atol=ATOL)


def test_ic_and_force_dual_accept_screw_value_types() -> None:
    twist = PlanarTwist.rotation_about([1.0, 2.0], -0.5)
    c = instantaneous_center(twist)
    assert c.sign == -1
    np.testing.assert_allclose(c.euclidean, [1.0, 2.0], atol=ATOL)
    np.testing.assert_allclose(twist.velocity_at(c.euclidean), [0.0, 0.0], atol=ATOL)
    wrench = PlanarWrench.from_force_at([0.0, 1.0], [-1.0, -1.0])  # figure 5.8
    d = force_dual(wrench)
    assert d.sign == -1
    np.testing.assert_allclose(d.euclidean, [1.0, 0.0], atol=ATOL)


def test_ic_scaling_positive_same_negative_antipode() -> None:
    t = np.array([0.3, -1.2, 0.7])
    assert same_point(instantaneous_center(t), instantaneous_center(5.0 * t))
    assert same_point(instantaneous_center(-t), instantaneous_center(t).antipode())


def test_ic_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="zero twist has no instantaneous centre"):
        instantaneous_center([0.0, 0.0, 0.0])
    with pytest.raises(ShapeError, match=r"planar twist .*shape \(3,\)"):
        instantaneous_center([1.0, 2.0, 3.0, 4.0])
    with pytest.raises(NonFiniteError, match="finite"):
        instantaneous_center([np.nan, 0.0, 1.0])


@settings(max_examples=100, deadline=None)
@given(st.tuples(finite_floats, finite_floats, finite_floats))
def test_twist_from_center_inverts_instantaneous_center(twist: tuple[float, float, float]) -> None:
    t = np.array(twist)
    if np.linalg.norm(t) < 1e-3:
        return
    back = twist_from_center(instantaneous_center(t))
    np.testing.assert_allclose(back, t / np.linalg.norm(t), atol=1e-12)


def test_twist_from_center_with_omega() -> None:
    c = OrientedPoint.finite(2.0, -1.0, sign=-1)
    t = twist_from_center(c, omega=-3.0)
    assert t[2] == pytest.approx(-3.0, abs=ATOL)
    np.testing.assert_allclose(velocity_at(t, c.euclidean), [0.0, 0.0], atol=ATOL)
    assert same_point(instantaneous_center(t), c)
    with pytest.raises(ValidationError, match="sign of the centre"):
        twist_from_center(c, omega=3.0)
    with pytest.raises(ValidationError, match="non-zero"):
        twist_from_center(c, omega=0.0)
    with pytest.raises(ValidationError, match="point at infinity"):
        twist_from_center(OrientedPoint.at_infinity([1.0, 0.0]), omega=1.0)


def test_twist_from_ideal_center_is_unit_translation() -> None:
    t = twist_from_center(OrientedPoint.at_infinity([0.0, 1.0]))
    np.testing.assert_allclose(t, [1.0, 0.0, 0.0], atol=ATOL)


# ---------------------------------------------------------------------------
# Force dual (section 5.8, eq. 5.42)
# ---------------------------------------------------------------------------

# Figure 5.8 (signs restored in the spec): frictionless fingers on [-1, 1]^2.
FIGURE_5_8_WRENCHES = np.array(
    [[0.0, 1.0, -1.0], [1.0, 0.0, 1.0], [0.0, -1.0, -1.0], [-1.0, 0.0, 1.0]]
)


def test_force_dual_figure_5_8() -> None:
    expected = [((1.0, 0.0), -1), ((0.0, 1.0), 1), ((-1.0, 0.0), -1), ((0.0, -1.0), 1)]
    for w, (xy, sign) in zip(FIGURE_5_8_WRENCHES, expected, strict=True):
        d = force_dual(w)
        assert d.sign == sign
        np.testing.assert_allclose(d.euclidean, xy, atol=ATOL)


def test_force_dual_of_force_through_origin_is_ideal_and_couple_is_origin() -> None:
    d = force_dual([2.0, 0.0, 0.0])
    assert d.is_at_infinity()
    np.testing.assert_allclose(d.direction, [0.0, 1.0], atol=ATOL)
    couple = force_dual([0.0, 0.0, -5.0])
    assert couple.sign == -1
    np.testing.assert_allclose(couple.euclidean, [0.0, 0.0], atol=ATOL)


@settings(max_examples=200, deadline=None)
@given(
    st.floats(min_value=0.0, max_value=2 * math.pi),
    st.floats(min_value=0.1, max_value=10.0),
    st.floats(min_value=0.1, max_value=5.0) | st.floats(min_value=-5.0, max_value=-0.1),
)
def test_force_dual_geometry_exercise_5_6(angle: float, magnitude: float, moment: float) -> None:
    # Exercise 5.6: the dual lies on the perpendicular from the origin to the line of
    # force, on the opposite side of the origin, at the inverse of the line's distance.
    f = magnitude * np.array([math.cos(angle), math.sin(angle)])
    d = force_dual([f[0], f[1], moment]).euclidean
    foot = moment * np.array([f[1], -f[0]]) / (f @ f)  # nearest point of the line of force
    assert foot[0] * f[1] - foot[1] * f[0] == pytest.approx(moment, rel=1e-12)
    np.testing.assert_allclose(
        d, -foot / np.linalg.norm(foot) / np.linalg.norm(foot), rtol=1e-10, atol=1e-12
    )


def test_wrench_from_dual_round_trip_and_moment() -> None:
    rng = np.random.default_rng(5)
    for w in rng.normal(size=(20, 3)):
        back = wrench_from_dual(force_dual(w))
        np.testing.assert_allclose(back, w / np.linalg.norm(w), atol=1e-12)
        scaled = wrench_from_dual(force_dual(w), moment=w[2])
        np.testing.assert_allclose(scaled, w, atol=1e-12)
    with pytest.raises(ValidationError, match="moment with the sign"):
        wrench_from_dual(OrientedPoint.finite(1.0, 0.0), moment=-1.0)


def test_force_dual_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="zero wrench has no force dual"):
        force_dual([0, 0, 0])
    with pytest.raises(ShapeError, match=r"planar wrench .*shape \(3,\)"):
        force_dual([1, 0])


# ---------------------------------------------------------------------------
# Rotation centre of a finite displacement (theorems 2.3-2.4, figure 2.6)
# ---------------------------------------------------------------------------


def test_rotation_center_random_round_trip() -> None:
    rng = np.random.default_rng(20010901)
    for _ in range(500):
        theta = rng.uniform(-math.pi, math.pi)
        d = rng.normal(scale=3.0, size=2)
        a, b = rng.normal(scale=2.0, size=(2, 2))
        r = rot(theta)
        a2, b2 = r @ a + d, r @ b + d
        c = rotation_center(a, b, a2, b2)
        assert c.sign == int(np.sign(theta))
        p = c.euclidean
        np.testing.assert_allclose(r @ p + d, p, atol=1e-8 * (1 + float(np.linalg.norm(p))))
        # Figure 2.6(a): the centre is on both perpendicular bisectors.
        assert np.linalg.norm(p - a) == pytest.approx(np.linalg.norm(p - a2), rel=1e-9)
        assert np.linalg.norm(p - b) == pytest.approx(np.linalg.norm(p - b2), rel=1e-9)
        th, dd = displacement_from_points(a, b, a2, b2)
        assert th == pytest.approx(theta, abs=1e-12)
        np.testing.assert_allclose(dd, d, atol=1e-12)
        assert same_point(c, rotation_center_of_displacement(theta, d), atol=1e-12)


def test_rotation_center_quarter_turn() -> None:
    c = rotation_center([0, 0], [1, 0], [2, 0], [2, 1])
    assert c.sign == 1
    np.testing.assert_allclose(c.euclidean, [1.0, 1.0], atol=ATOL)
    cw = rotation_center([2, 0], [2, 1], [0, 0], [1, 0])  # the inverse: clockwise about (1, 1)
    assert cw.sign == -1
    np.testing.assert_allclose(cw.euclidean, [1.0, 1.0], atol=ATOL)


def test_translation_gives_point_at_infinity_perpendicular() -> None:
    c = rotation_center([0.0, 0.0], [1.0, 1.0], [3.0, 4.0], [4.0, 5.0])
    assert c.is_at_infinity()
    np.testing.assert_allclose(c.direction, [-0.8, 0.6], atol=ATOL)
    # Same convention as the instantaneous centre of the velocity (3, 4, 0).
    assert same_point(c, instantaneous_center([3.0, 4.0, 0.0]))


def test_rotation_center_is_smooth_through_zero_angle() -> None:
    d = np.array([1.0, -2.0])
    limit = rotation_center_of_displacement(0.0, d)
    for sign in (1, -1):
        near = rotation_center_of_displacement(sign * 1e-9, d)
        assert near.sign == sign
        assert same_point(near, limit, atol=1e-9)
        assert same_point(near, instantaneous_center([d[0], d[1], sign * 1e-9]), atol=1e-9)


def test_half_turn() -> None:
    c = rotation_center_of_displacement(math.pi, [2.0, 4.0])
    assert c.sign == 1
    np.testing.assert_allclose(c.euclidean, [1.0, 2.0], atol=ATOL)
    # theta = -pi is the same displacement, reported with theta in (-pi, pi].
    assert same_point(rotation_center_of_displacement(-math.pi, [2.0, 4.0]), c, atol=ATOL)
    from_points = rotation_center([0.0, 0.0], [1.0, 0.0], [2.0, 4.0], [1.0, 4.0])
    assert from_points.sign == 1
    np.testing.assert_allclose(from_points.euclidean, [1.0, 2.0], atol=ATOL)
    theta, _ = displacement_from_points([0.0, 0.0], [1.0, 0.0], [2.0, 4.0], [1.0, 4.0])
    assert theta == math.pi
    # Here atan2 sees cross(u, v) = -0.0 and would return -pi; the result must be +pi.
    theta, _ = displacement_from_points([1.0, 0.0], [0.0, 0.0], [0.0, 0.0], [1.0, 0.0])
    assert theta == math.pi
    swap = rotation_center([1.0, 0.0], [0.0, 0.0], [0.0, 0.0], [1.0, 0.0])
    assert swap.sign == 1
    np.testing.assert_allclose(swap.euclidean, [0.5, 0.0], atol=ATOL)


def test_rotation_angle_is_wrapped() -> None:
    d = [0.5, -0.25]
    for theta in (0.3, -2.0):
        ref = rotation_center_of_displacement(theta, d)
        for k in (-2, 1, 3):
            assert same_point(
                rotation_center_of_displacement(theta + 2 * math.pi * k, d), ref, atol=1e-9
            )


def test_rotation_center_bad_inputs() -> None:
    with pytest.raises(NonFiniteError, match="Expected a to be finite"):
        rotation_center([np.nan, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0])
    with pytest.raises(ShapeError, match=r"b_moved as a vector of shape \(2,\)"):
        rotation_center([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0, 0.0])
    with pytest.raises(ValidationError, match="distinct points a and b"):
        rotation_center([1.0, 1.0], [1.0, 1.0], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(ValidationError, match="rigid displacement"):
        rotation_center([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.1])
    with pytest.raises(ValidationError, match="identity"):
        rotation_center([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [1.0, 0.0])
    with pytest.raises(ValidationError, match="identity"):
        rotation_center_of_displacement(2 * math.pi, [0.0, 0.0])
    with pytest.raises(NonFiniteError, match="theta to be finite"):
        rotation_center_of_displacement(np.nan, [0.0, 0.0])
    assert issubclass(ValidationError, MechmanipError)


def test_rigidity_tolerance_is_a_keyword() -> None:
    args = ([0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0 + 1e-6])
    with pytest.raises(ValidationError, match="rigid"):
        rotation_center(*args)
    c = rotation_center(*args, rtol=1e-5)
    assert c.sign == 1


# ---------------------------------------------------------------------------
# Centrodes (section 2.2, figures 2.7-2.8)
# ---------------------------------------------------------------------------


def kennedy_centres(phi: np.ndarray) -> list[OrientedPoint]:
    return [four_bar_instantaneous_center(*FOUR_BAR, float(p)) for p in phi]


def to_moving(poses: np.ndarray, points: np.ndarray) -> np.ndarray:
    out = np.empty_like(points)
    for i, ((x, y, t), p) in enumerate(zip(poses, points, strict=True)):
        out[i] = rot(t).T @ (p - [x, y])
    return out


def test_four_bar_centrodes_match_kennedy() -> None:
    phi = np.linspace(*BOUNDED_CRANK, 8001)
    poses = four_bar_poses(*FOUR_BAR, phi)
    result = centrodes(poses, phi)
    assert result.finite.all()
    kennedy = np.array([c.euclidean for c in kennedy_centres(phi)])
    np.testing.assert_allclose(result.fixed, kennedy, atol=1e-6)
    np.testing.assert_allclose(result.moving, to_moving(poses, kennedy), atol=1e-6)


def test_four_bar_centre_passes_through_infinity_with_sign_change() -> None:
    phi = np.linspace(*THROUGH_INFINITY_CRANK, 4001)
    result = centrodes(four_bar_poses(*FOUR_BAR, phi), phi)
    kennedy = kennedy_centres(phi)
    numeric = [result.center(i) for i in range(phi.size)]
    for k, n in zip(kennedy, numeric, strict=True):
        assert same_point(k, n, atol=1e-6)
    signs = {c.sign for c in kennedy}
    assert signs == {1, -1}  # the centre crosses the ideal line (section 5.5)


def test_centrodes_roll_without_slipping() -> None:
    # The moving centrode rolls on the fixed one: equal arc-length rates.
    phi = np.linspace(*BOUNDED_CRANK, 4001)
    result = centrodes(four_bar_poses(*FOUR_BAR, phi), phi)
    fixed_speed = np.linalg.norm(np.gradient(result.fixed, phi, axis=0), axis=1)
    moving_speed = np.linalg.norm(np.gradient(result.moving, phi, axis=0), axis=1)
    np.testing.assert_allclose(fixed_speed[5:-5], moving_speed[5:-5], rtol=1e-4)


def test_elliptic_trammel_centrodes_are_circles() -> None:
    length = 2.0
    theta = np.linspace(-3.0, 3.0, 6001)
    poses = elliptic_trammel_poses(length, theta)
    result = centrodes(poses, theta)
    assert result.finite.all()
    # Fixed centrode: the circle of radius L about the intersection of the slider axes.
    np.testing.assert_allclose(np.linalg.norm(result.fixed, axis=1), length, atol=1e-6)
    np.testing.assert_allclose(
        result.fixed,
        np.column_stack([-length * np.cos(theta), length * np.sin(theta)]),
        atol=1e-6,
    )
    # Moving centrode: the circle on the coupler as diameter (radius L/2 about its midpoint).
    midpoint = np.array([length / 2.0, 0.0])
    np.testing.assert_allclose(
        np.linalg.norm(result.moving - midpoint, axis=1), length / 2.0, atol=1e-6
    )


def test_elliptic_trammel_exact_centrodes() -> None:
    length = 1.5
    theta = np.linspace(0.0, 2 * math.pi, 37)
    poses = elliptic_trammel_poses(length, theta)
    rates = np.column_stack([length * np.sin(theta), np.zeros_like(theta), np.ones_like(theta)])
    result = centrodes_from_derivatives(poses, rates)
    np.testing.assert_allclose(np.linalg.norm(result.fixed, axis=1), length, atol=1e-12)
    np.testing.assert_allclose(
        result.moving,
        np.column_stack([length * np.sin(theta) ** 2, length * np.sin(theta) * np.cos(theta)]),
        atol=1e-12,
    )


def test_elliptic_trammel_ends_stay_on_axes() -> None:
    theta = np.linspace(-2.0, 2.0, 9)
    poses = elliptic_trammel_poses(3.0, theta)
    np.testing.assert_allclose(poses[:, 1], 0.0, atol=ATOL)  # A on the x-axis
    b = poses[:, :2] + 3.0 * np.column_stack([np.cos(theta), np.sin(theta)])
    np.testing.assert_allclose(b[:, 0], 0.0, atol=1e-12)  # B on the y-axis


def test_centrodes_of_rotation_about_fixed_point() -> None:
    centre = np.array([1.0, -2.0])
    m0 = np.array([0.5, 0.25])  # the centre in moving coordinates
    theta = np.linspace(0.0, 1.0, 2001)
    origins = np.array([centre - rot(t) @ m0 for t in theta])
    result = centrodes(np.column_stack([origins, theta]), theta)
    np.testing.assert_allclose(result.fixed, np.tile(centre, (2001, 1)), atol=1e-6)
    np.testing.assert_allclose(result.moving, np.tile(m0, (2001, 1)), atol=1e-6)
    assert all(result.center(i).sign == 1 for i in range(0, 2001, 100))
    # With the exact rates (x', y', theta') = (-R'(theta) m0, 1) the centre is exact.
    rates = np.array([[*(-rot(t + math.pi / 2) @ m0), 1.0] for t in theta])
    exact = centrodes_from_derivatives(np.column_stack([origins, theta]), rates)
    np.testing.assert_allclose(exact.fixed, np.tile(centre, (2001, 1)), atol=1e-12)
    np.testing.assert_allclose(exact.moving, np.tile(m0, (2001, 1)), atol=1e-12)


def test_centrodes_do_not_depend_on_parameterisation() -> None:
    s = np.linspace(0.0, 1.0, 4001)
    phi_uniform = BOUNDED_CRANK[0] + (BOUNDED_CRANK[1] - BOUNDED_CRANK[0]) * s
    phi_warped = BOUNDED_CRANK[0] + (BOUNDED_CRANK[1] - BOUNDED_CRANK[0]) * s**2
    a = centrodes(four_bar_poses(*FOUR_BAR, phi_uniform), s)
    b = centrodes(four_bar_poses(*FOUR_BAR, phi_warped), s)
    kennedy = np.array([c.euclidean for c in kennedy_centres(phi_warped[100::400])])
    np.testing.assert_allclose(b.fixed[100::400], kennedy, atol=1e-5)
    np.testing.assert_allclose(a.fixed[-1], b.fixed[-1], atol=1e-5)


def test_centrodes_unwrap_angles() -> None:
    theta = np.linspace(2.5, 4.0, 101)
    poses = elliptic_trammel_poses(1.0, theta)
    wrapped = poses.copy()
    wrapped[:, 2] = np.angle(np.exp(1j * theta))  # jumps from pi to -pi
    np.testing.assert_allclose(
        centrodes(wrapped, theta).fixed, centrodes(poses, theta).fixed, atol=1e-12
    )


def test_translating_samples_are_at_infinity() -> None:
    s = np.linspace(0.0, 1.0, 5)
    poses = np.column_stack([s, 2 * s, np.zeros(5)])
    result = centrodes(poses, s)
    assert not result.finite.any()
    assert np.isnan(result.fixed).all() and np.isnan(result.moving).all()
    c = result.center(2)
    assert c.is_at_infinity()
    np.testing.assert_allclose(c.direction, np.array([-2.0, 1.0]) / math.sqrt(5), atol=1e-12)


def test_centrodes_result_is_frozen() -> None:
    result = centrodes([[0.0, 0.0, 0.0], [0.0, 0.0, 0.1], [0.0, 0.0, 0.2]])
    assert isinstance(result, Centrodes)
    for arr in (result.poses, result.rates, result.fixed, result.moving, result.finite):
        assert not arr.flags.writeable
    assert result.finite.dtype == np.bool_
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.fixed = np.zeros((3, 2))  # type: ignore[misc]
    np.testing.assert_allclose(result.twists[:, 2], 0.1, atol=1e-12)


def test_centrodes_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="at least 3 poses"):
        centrodes([[0.0, 0.0, 0.0], [1.0, 0.0, 0.1]])
    with pytest.raises(ShapeError, match=r"poses as an array of shape \(n, 3\)"):
        centrodes([[0, 0], [1, 0], [2, 0]])
    with pytest.raises(ValidationError, match="strictly increasing"):
        centrodes([[0.0, 0.0, 0.0], [1.0, 0.0, 0.1], [2.0, 0.0, 0.2]], [0.0, 2.0, 1.0])
    with pytest.raises(ShapeError, match=r"s as an array of shape \(3,\)"):
        centrodes([[0.0, 0.0, 0.0], [1.0, 0.0, 0.1], [2.0, 0.0, 0.2]], [0.0, 1.0])
    with pytest.raises(NonFiniteError, match="poses to be finite"):
        centrodes([[0.0, 0.0, np.nan], [1.0, 0.0, 0.1], [2.0, 0.0, 0.2]])
    with pytest.raises(ShapeError, match="rates with the shape of poses"):
        centrodes_from_derivatives([[0, 0, 0]], [[0, 0, 1], [0, 0, 1]])


# ---------------------------------------------------------------------------
# Four-bar linkage
# ---------------------------------------------------------------------------


def test_four_bar_joints_respect_link_lengths() -> None:
    (oa, ob, crank, coupler, rocker) = FOUR_BAR
    phi = np.linspace(0.0, 2 * math.pi, 91)
    for branch in (1, -1):
        a, b = four_bar_joints(*FOUR_BAR, phi, branch=branch)
        np.testing.assert_allclose(np.linalg.norm(a - oa, axis=1), crank, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(b - a, axis=1), coupler, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(b - ob, axis=1), rocker, atol=1e-12)
        # branch +1 puts B left of the directed line A -> O_b.
        d, e = np.asarray(ob) - a, b - a
        side = np.sign(d[:, 0] * e[:, 1] - d[:, 1] * e[:, 0])
        assert np.all(side == branch)


def test_four_bar_poses_frame_and_continuity() -> None:
    phi = np.linspace(0.0, 4 * math.pi, 400)
    poses = four_bar_poses(*FOUR_BAR, phi)
    a, b = four_bar_joints(*FOUR_BAR, phi)
    np.testing.assert_allclose(poses[:, :2], a, atol=ATOL)
    np.testing.assert_allclose(
        a + FOUR_BAR[3] * np.column_stack([np.cos(poses[:, 2]), np.sin(poses[:, 2])]),
        b,
        atol=1e-12,
    )
    assert np.max(np.abs(np.diff(poses[:, 2]))) < 0.2  # unwrapped


def test_parallelogram_centre_is_ideal_along_the_crank() -> None:
    for phi in (0.3, 1.0, 2.5):
        c = four_bar_instantaneous_center([0, 0], [2, 0], 1.0, 2.0, 1.0, phi)
        assert c.is_at_infinity()
        # The coupler translates with the velocity of A, perp(A - O_a); its centre is
        # the ideal point (-vy, vx), i.e. the direction -(A - O_a).
        np.testing.assert_allclose(c.direction, [-math.cos(phi), -math.sin(phi)], atol=1e-12)


def test_four_bar_centre_sign_matches_coupler_rotation() -> None:
    phi = np.linspace(*BOUNDED_CRANK, 50)
    poses = four_bar_poses(*FOUR_BAR, phi)
    coupler_rate = np.gradient(poses[:, 2], phi)
    for c, w in zip(kennedy_centres(phi), coupler_rate, strict=True):
        assert c.sign == int(np.sign(w))


def test_four_bar_errors() -> None:
    with pytest.raises(ValidationError, match=r"\(index 0\).*cannot be assembled"):
        four_bar_poses([0, 0], [5, 0], 1.0, 1.0, 1.0, [0.0])
    with pytest.raises(ValidationError, match=r"crank angle 3.14159 \(index 1\)"):
        four_bar_poses([0, 0], [2.5, 0], 1.0, 1.0, 1.0, [0.0, math.pi])
    with pytest.raises(ValidationError, match="branch to be"):
        four_bar_poses(*FOUR_BAR, [0.0], branch=0)
    with pytest.raises(ValidationError, match="crank > 0"):
        four_bar_poses([0, 0], [2, 0], -1.0, 2.0, 1.0, [0.0])
    with pytest.raises(ShapeError, match=r"crank_angles as an array of shape \(n,\)"):
        four_bar_poses(*FOUR_BAR, 0.5)
    with pytest.raises(ValidationError, match="dead point"):
        four_bar_instantaneous_center([0, 0], [3, 0], 1.0, 1.0, 1.0, 0.0)


# ---------------------------------------------------------------------------
# Grübler's formula (section 2.6, eq. 2.21-2.25; section 4.3)
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("n_links", "freedoms", "spatial", "mobility"),
    [
        (4, [1, 1, 1, 1], False, 1),  # four-bar (section 2.6)
        (5, [1] * 5, False, 2),  # five-bar
        (3, [1, 1, 1], False, 0),  # triangle truss
        (6, [1] * 7, False, 1),  # Watt six-bar
        (2, [1], False, 1),  # a single revolute joint
        (11, [1] * 9 + [3] * 3, True, 6),  # three-finger hand of figure 4.7 (section 4.3)
        (4, [1, 1, 1, 1], True, -2),  # spatial formula on a planar four-bar undercounts
        (7, [1] * 7, True, 1),  # a generic spatial 7R loop
    ],
)
def test_grubler(n_links: int, freedoms: list[int], spatial: bool, mobility: int) -> None:
    assert grubler(n_links, freedoms, spatial=spatial) == mobility


def test_grubler_hand_with_locked_fingers_is_overconstrained() -> None:
    # Section 4.3: with the finger joints locked, palm + object + 3 point contacts with
    # friction (3 freedoms each) give M = 6 (2 - 3 - 1) + 9 = -3 < 0: immobilised.
    assert grubler(2, [3, 3, 3], spatial=True) == -3


def test_grubler_loop_form_agrees() -> None:
    assert grubler_loops([1, 1, 1, 1], 1) == 1
    assert grubler_loops([1] * 9 + [3] * 3, 2, spatial=True) == 6
    rng = np.random.default_rng(7)
    for _ in range(50):
        n = int(rng.integers(2, 12))
        g = int(rng.integers(n - 1, n + 6))
        spatial = bool(rng.integers(0, 2))
        freedoms = [int(f) for f in rng.integers(1, 4, size=g)]
        assert grubler(n, freedoms, spatial=spatial) == grubler_loops(
            freedoms, g - n + 1, spatial=spatial
        )


def test_grubler_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="n_links >= 1"):
        grubler(0, [])
    with pytest.raises(ValidationError, match=r"joint_freedoms\[1\] between 0 and 3"):
        grubler(4, [1, 4, 1, 1])
    with pytest.raises(ValidationError, match=r"joint_freedoms\[0\] to be an integer"):
        grubler(4, [1.5, 1, 1, 1])  # type: ignore[list-item]
    with pytest.raises(ValidationError, match="n_links to be an integer"):
        grubler(True, [1])
    with pytest.raises(ValidationError, match="sequence of integers"):
        grubler(4, "1111")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="n_loops >= 0"):
        grubler_loops([1], -1)
    assert grubler(4, np.array([1, 1, 1, 1])) == 1  # numpy integers are fine


def test_planar_does_not_import_the_graphical_methods() -> None:
    """Issue 15: no planar <-> graphical cycle; planar alone loads no graphical module."""
    import subprocess
    import sys

    code = (
        "import sys, mechmanip.planar as p\n"
        "assert 'mechmanip.graphical' not in sys.modules\n"
        "assert 'mechmanip.cone_regions' not in sys.modules\n"
        "assert not any(m in sys.modules for m in ('mechmanip.convex', 'cvxpy', 'sympy'))\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
    import mechmanip.planar as planar

    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        _ = planar.not_a_name  # type: ignore[attr-defined]


def test_graphical_names_in_planar_are_deprecated_aliases() -> None:
    """The 22 graphical names once re-exported by planar still resolve, with a warning."""
    import mechmanip.graphical as graphical
    import mechmanip.planar as planar

    renamed = {
        "line_through": graphical.oriented_line_through,
        "twist_of_center": planar.twists_from_centers,
        "wrench_of_dual": planar.wrenches_from_duals,
    }
    old_names = sorted({*graphical.__all__} - {"oriented_line_through"} | set(renamed))
    assert len(old_names) == 22
    for name in old_names:
        with pytest.warns(DeprecationWarning, match=f"mechmanip.planar.{name} is deprecated"):
            value = getattr(planar, name)
        assert value is (renamed[name] if name in renamed else getattr(graphical, name)), name
        assert name not in planar.__all__


def test_planar_twists_live_in_planar_and_old_homes_warn() -> None:
    """Issue 15: PlanarTwist and PlanarWrench live where planar things live."""
    import mechmanip
    import mechmanip.planar as planar
    from mechmanip import screws, spatial

    assert mechmanip.PlanarTwist is planar.PlanarTwist
    assert mechmanip.PlanarWrench is planar.PlanarWrench
    for module in (screws, spatial):
        for name in ("PlanarTwist", "PlanarWrench"):
            with pytest.warns(DeprecationWarning, match=f"{module.__name__}.{name} is deprecated"):
                assert getattr(module, name) is getattr(planar, name)
            assert name not in module.__all__


def test_row_wise_conversions_agree_with_the_one_point_maps() -> None:
    """duals_of_wrenches / twists_from_centers / wrenches_from_duals, row by row."""
    from mechmanip.planar import duals_of_wrenches, twists_from_centers, wrenches_from_duals

    rng = np.random.default_rng(7)
    rows = rng.normal(size=(50, 3))
    duals = duals_of_wrenches(rows)
    for w, d in zip(rows, duals, strict=True):
        assert same_point(force_dual(w), d)
        assert same_point(instantaneous_center(w), d)  # the same rotation of coordinates
    np.testing.assert_allclose(wrenches_from_duals(duals), rows, atol=ATOL)
    np.testing.assert_allclose(twists_from_centers(duals), rows, atol=ATOL)
    assert twists_from_centers(duals[0]).shape == (3,)
    assert duals_of_wrenches(np.zeros((0, 3))).shape == (0, 3)
    with pytest.raises(ShapeError):
        twists_from_centers([[1.0, 2.0]])
