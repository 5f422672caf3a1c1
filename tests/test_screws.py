"""Tests of mechmanip.screws: Plücker lines, screws, twists, wrenches (Mason 2001, 3.2-3.3)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.errors import NonFiniteError, ShapeError, ValidationError
from mechmanip.planar import PlanarTwist, PlanarWrench
from mechmanip.rotation import (
    random_rotations,
    rotation_from_axis_angle,
    transform,
    transform_point,
)
from mechmanip.screws import (
    Line,
    PoinsotReduction,
    Reciprocity,
    ScrewMotion,
    Twist,
    Wrench,
    classify_reciprocity,
    contact_screw,
    line_angle,
    line_distance,
    line_moment,
    line_through,
    lines_intersect,
    poinsot_reduction,
    reciprocal_product,
    reciprocal_twists,
    screw_axis,
    screw_from_displacement,
    screw_from_line,
    screw_pitch,
    twist_is_feasible,
)

ATOL = 1e-12
PI = math.pi
SQRT3 = math.sqrt(3.0)

vec3 = st.tuples(*[st.floats(-5.0, 5.0)] * 3).map(np.asarray)
nonzero_vec3 = vec3.filter(lambda v: float(np.linalg.norm(v)) > 0.1)


def _random_transform(rng: np.random.Generator) -> np.ndarray:
    return transform(random_rotations(1, rng=rng)[0], rng.uniform(-5, 5, 3))


def _same_line(a: Line, b: Line, atol: float = 1e-10) -> bool:
    """Same directed line: the normalised Plücker coordinates agree."""
    return bool(np.allclose(a.normalized().vector, b.normalized().vector, atol=atol))


def _closest_distance(p1, q1, p2, q2) -> float:
    """Independent shortest distance between two skew lines by least squares."""
    a = np.column_stack((q1, -q2))
    st_, *_ = np.linalg.lstsq(a, p2 - p1, rcond=None)
    return float(np.linalg.norm(p1 + st_[0] * q1 - p2 - st_[1] * q2))


def _exp_twist(xi: np.ndarray) -> np.ndarray:
    """Matrix exponential of the twist (omega, v0) as a 4x4 se(3) matrix."""
    w, v = xi[:3], xi[3:]
    m = np.zeros((4, 4))
    m[:3, :3] = [[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]
    m[:3, 3] = v
    return scipy.linalg.expm(m)


# ----------------------------------------------------------------------------
# Book example: cube face diagonals (figure 3.9)
# ----------------------------------------------------------------------------

L1 = line_through([1, 0, 0], [0, 1, 1])
L2 = line_through([0, 1, 1], [1, 0, -1])


def test_cube_diagonal_plucker_coordinates() -> None:
    np.testing.assert_array_equal(L1.vector, [0, 1, 1, 0, -1, 1])
    np.testing.assert_array_equal(L2.vector, [1, 0, -1, -1, 1, -1])


def test_cube_diagonal_reciprocal_product_distance_angle() -> None:
    assert reciprocal_product(L1, L2) == pytest.approx(-1.0, abs=ATOL)
    assert reciprocal_product(L2, L1) == pytest.approx(-1.0, abs=ATOL)  # symmetric
    assert line_distance(L1, L2) == pytest.approx(1 / SQRT3, abs=ATOL)
    theta = line_angle(L1, L2)
    assert math.sin(theta) == pytest.approx(SQRT3 / 2, abs=ATOL)
    assert theta == pytest.approx(2 * PI / 3, abs=ATOL)  # directed lines: 120 degrees
    # reversing one line gives the undirected 60 degrees and flips the moment
    l2r = Line(-L2.direction, -L2.moment)
    assert line_angle(L1, l2r) == pytest.approx(PI / 3, abs=ATOL)
    assert reciprocal_product(L1, l2r) == pytest.approx(1.0, abs=ATOL)
    # moment between the lines: (l1 * l2) / (|q1||q2|), of magnitude d sin(theta)
    assert line_moment(L1, L2) == pytest.approx(-0.5, abs=ATOL)
    assert abs(line_moment(L1, L2)) == pytest.approx(
        line_distance(L1, L2) * math.sin(theta), abs=ATOL
    )
    assert not lines_intersect(L1, L2)
    assert line_distance(L1, L2) == pytest.approx(
        _closest_distance(np.array([1.0, 0, 0]), L1.direction, np.array([0.0, 1, 1]), L2.direction),
        abs=ATOL,
    )


def test_line_quantities_are_homogeneous() -> None:
    for k1, k2 in [(2.0, 1.0), (0.5, 3.0), (7.0, 7.0)]:
        a = Line(k1 * L1.direction, k1 * L1.moment)
        b = Line(k2 * L2.direction, k2 * L2.moment)
        assert line_distance(a, b) == pytest.approx(1 / SQRT3, abs=ATOL)
        assert line_angle(a, b) == pytest.approx(2 * PI / 3, abs=ATOL)
        assert line_moment(a, b) == pytest.approx(-0.5, abs=ATOL)
        assert reciprocal_product(a, b) == pytest.approx(-k1 * k2, abs=ATOL)


# ----------------------------------------------------------------------------
# Lines
# ----------------------------------------------------------------------------


def test_line_through_and_points_on_it() -> None:
    rng = np.random.default_rng(0)
    for _ in range(30):
        p, q = rng.standard_normal((2, 3))
        line = line_through(p, q)
        np.testing.assert_allclose(line.moment, np.cross(p, q), atol=1e-15)
        assert abs(line.direction @ line.moment) < 1e-12
        for s in (-3.0, 0.0, 2.5):
            assert line.contains(p + s * q)
        assert not line.contains(p + np.cross(q, rng.standard_normal(3)) + 0.1 * q / 1e3 + 0.5)
        r = line.point_nearest_origin()
        assert line.contains(r)
        assert abs(r @ q) < 1e-12  # perpendicular foot
        assert line.distance_to_origin() == pytest.approx(np.linalg.norm(r), abs=1e-12)
        assert Line.through_points(p, p + 2 * q).normalized().vector == pytest.approx(
            line.normalized().vector, abs=1e-12
        )


def test_line_point_nearest_origin_example() -> None:
    np.testing.assert_allclose(Line([0, 0, 1], [0, -1, 0]).point_nearest_origin(), [1, 0, 0])
    np.testing.assert_allclose(
        line_through([3, 4, 7], [0, 0, 5]).point_nearest_origin(), [3, 4, 0], atol=1e-15
    )


def test_line_normalized_and_from_vector() -> None:
    line = Line([0, 0, 2], [0, -2, 0]).normalized()
    np.testing.assert_array_equal(line.vector, [0, 0, 1, 0, -1, 0])
    inf = Line.at_infinity([0, 3, 4]).normalized()
    np.testing.assert_allclose(inf.moment, [0, 0.6, 0.8], atol=1e-15)
    np.testing.assert_array_equal(Line.from_vector([1, 0, 0, 0, 1, 0]).moment, [0, 1, 0])
    with pytest.raises(
        ShapeError, match=r"Expected Plücker coordinates as a vector of shape \(6,\)"
    ):
        Line.from_vector([1, 0, 0, 0, 1])


def test_line_validation() -> None:
    with pytest.raises(ValidationError, match=r"q \. q0 = 0 \(eq\. 3\.112\), got q \. q0 = 1"):
        Line([1, 0, 0], [1, 0, 0])
    with pytest.raises(ValidationError, match=r"Plücker coordinates \(0, 0\)"):
        Line([0, 0, 0], [0, 0, 0])
    with pytest.raises(ValidationError, match=r"Plücker coordinates \(0, 0\)"):
        Line.at_infinity([0, 0, 0])
    with pytest.raises(ShapeError, match=r"Expected direction as a vector of shape \(3,\)"):
        Line([1, 0], [0, 0, 1])
    with pytest.raises(NonFiniteError, match="Expected moment to be finite"):
        Line([1, 0, 0], [0, np.nan, 0])
    with pytest.raises(ValidationError, match="non-zero line direction"):
        line_through([1, 2, 3], [0, 0, 0])
    with pytest.raises(ValidationError, match="two distinct points"):
        Line.through_points([1, 2, 3], [1, 2, 3])
    # the orthogonality check is relative: large lines with round-off are accepted
    big = line_through([1e6, 2e6, -3e6], [0.3, -0.2, 0.9])
    assert Line(big.direction, big.moment).contains([1e6, 2e6, -3e6], atol=1e-6)


def test_parallel_and_antiparallel_line_distance() -> None:
    rng = np.random.default_rng(1)
    for _ in range(30):
        q = rng.standard_normal(3)
        p1, offset = rng.standard_normal((2, 3))
        offset -= (offset @ q) / (q @ q) * q  # perpendicular offset
        offset *= rng.uniform(0.1, 3.0) / np.linalg.norm(offset)
        d = float(np.linalg.norm(offset))
        for sign, scale in [(1.0, 1.0), (-1.0, 2.5)]:
            l1 = line_through(p1, q)
            l2 = line_through(p1 + offset + rng.standard_normal() * q, sign * scale * q)
            assert line_distance(l1, l2) == pytest.approx(d, abs=1e-12)
            assert line_distance(l2, l1) == pytest.approx(d, abs=1e-12)
            assert lines_intersect(l1, l2)  # parallel lines meet at infinity
            assert line_angle(l1, l2) == pytest.approx(0.0 if sign > 0 else PI, abs=1e-7)
    # the doctest case: antiparallel lines 2 apart
    assert line_distance(
        line_through([0, 0, 0], [1, 0, 0]), line_through([0, 2, 0], [-1, 0, 0])
    ) == pytest.approx(2.0, abs=ATOL)


def test_skew_line_distance_against_least_squares() -> None:
    rng = np.random.default_rng(2)
    for _ in range(100):
        p1, q1, p2, q2 = rng.standard_normal((4, 3))
        expected = _closest_distance(p1, q1, p2, q2)
        assert line_distance(line_through(p1, q1), line_through(p2, q2)) == pytest.approx(
            expected, abs=1e-9
        )
        # |moment| = d sin(theta)
        l1, l2 = line_through(p1, q1), line_through(p2, q2)
        assert abs(line_moment(l1, l2)) == pytest.approx(
            expected * math.sin(line_angle(l1, l2)), abs=1e-9
        )


def test_lines_intersect() -> None:
    rng = np.random.default_rng(3)
    for _ in range(50):
        x, q1, q2 = rng.standard_normal((3, 3))
        l1 = line_through(x + 0.7 * q1, q1)
        l2 = line_through(x - 1.3 * q2, q2)
        assert lines_intersect(l1, l2)
        assert abs(reciprocal_product(l1, l2)) < 1e-12
        # shift l2 off the common point along the common normal: skew
        shift = np.cross(q1, q2)
        shift /= np.linalg.norm(shift)
        l3 = line_through(x + 0.1 * shift, q2)
        assert not lines_intersect(l1, l3)
    assert lines_intersect(line_through([0, 0, 0], [1, 0, 0]), line_through([5, 0, 0], [0, 1, 0]))
    assert not lines_intersect(
        line_through([0, 0, 0], [1, 0, 0]), line_through([0, 0, 1], [0, 1, 0])
    )


def test_lines_intersect_is_invariant_under_rigid_motion() -> None:
    # perpendicular skew lines 0.01 apart, then the same pair moved 1e4 away
    l1 = line_through([0, 0, 0], [1, 0, 0])
    l2 = line_through([0, 0, 0.01], [0, 1, 0])
    assert not lines_intersect(l1, l2)
    far = np.array([1e4, -1e4, 1e4])
    assert not lines_intersect(
        line_through(far, [1, 0, 0]), line_through(far + np.array([0, 0, 0.01]), [0, 1, 0])
    )
    # and intersecting lines far away still intersect, also when scaled
    assert lines_intersect(line_through(far, [1, 0, 0]), line_through(far, [0, 3, 1]))
    rng = np.random.default_rng(21)
    for _ in range(20):
        t = _random_transform(rng) @ transform(np.eye(3), rng.uniform(-1e3, 1e3, 3))
        r, d = t[:3, :3], t[:3, 3]
        p, q1, q2 = rng.standard_normal((3, 3))
        gap = np.cross(q1, q2)
        gap *= 1e-3 / np.linalg.norm(gap)
        for offset, meets in ((np.zeros(3), True), (gap, False)):
            a = line_through(r @ p + d, 5.0 * (r @ q1))
            b = line_through(r @ (p + offset) + d, 0.2 * (r @ q2))
            assert lines_intersect(a, b) is meets
            assert lines_intersect(line_through(p, q1), line_through(p + offset, q2)) is meets


def test_lines_at_infinity() -> None:
    inf = Line.at_infinity([0, 0, 2])
    assert inf.is_at_infinity
    assert not L1.is_at_infinity
    assert inf.distance_to_origin() == math.inf
    assert not inf.contains([0, 0, 0])
    with pytest.raises(ValidationError, match="no finite point"):
        inf.point_nearest_origin()
    for fn in (line_distance, line_angle, line_moment):
        with pytest.raises(ValidationError, match="Expected l1 to be a finite line"):
            fn(inf, L1)
        with pytest.raises(ValidationError, match="Expected l2 to be a finite line"):
            fn(L1, inf)
    # the line at infinity of planes normal to z meets exactly the lines normal to z
    assert lines_intersect(inf, line_through([3, 1, 5], [1, 2, 0]))
    assert not lines_intersect(inf, line_through([3, 1, 5], [1, 2, 1]))
    # a line receding to infinity, normalised by its moment, tends to a line at infinity
    for dist in (1e3, 1e6, 1e9):
        far = line_through([0, 0, dist], [1, 0, 0])
        scaled = far.vector / np.linalg.norm(far.moment)
        np.testing.assert_allclose(scaled, [1 / dist, 0, 0, 0, 1, 0], atol=1e-15)
    np.testing.assert_array_equal(Line.at_infinity([0, 1, 0]).vector, [0, 0, 0, 0, 1, 0])


# ----------------------------------------------------------------------------
# Twists, wrenches and frame changes
# ----------------------------------------------------------------------------


def test_twist_and_wrench_basic_values() -> None:
    t = Twist([0, 0, 1], [0, -1, 0])  # rotation about the line x = 1, y = 0
    np.testing.assert_allclose(t.velocity_at([1, 0, 0]), [0, 0, 0], atol=ATOL)
    np.testing.assert_allclose(t.velocity_at([1, 0, 5]), [0, 0, 0], atol=ATOL)
    np.testing.assert_allclose(t.velocity_at([0, 0, 0]), [0, -1, 0], atol=ATOL)
    np.testing.assert_allclose(t.velocity_at([2, 0, 0]), [0, 1, 0], atol=ATOL)
    assert t.pitch == 0.0
    assert _same_line(t.axis, line_through([1, 0, 0], [0, 0, 1]))
    np.testing.assert_array_equal(Twist.from_vector([1, 2, 3, 4, 5, 6]).linear, [4, 5, 6])
    w = Wrench.from_force_at([0, 0, -1], [1, 0, 0])
    np.testing.assert_allclose(w.moment, [0, 1, 0], atol=ATOL)
    np.testing.assert_allclose(w.moment_about([1, 0, 0]), [0, 0, 0], atol=ATOL)
    np.testing.assert_allclose(w.moment_about([1, 0, 3]), [0, 0, 0], atol=ATOL)
    np.testing.assert_array_equal(Wrench.from_vector([1, 2, 3, 4, 5, 6]).moment, [4, 5, 6])
    assert Twist([0, 0, 0], [1, 0, 0]).power(Wrench([2, 0, 0], [0, 0, 0])) == 2.0
    assert Twist([0, 0, 3], [0, 0, 0]).power(Wrench([0, 0, 0], [0, 0, 2])) == 6.0
    assert Twist([1, 0, 0], [0, 0, 0]).power([0, 0, 0, 5, 0, 0]) == 5.0


def test_twist_and_wrench_validation() -> None:
    with pytest.raises(ShapeError, match=r"Expected angular as a vector of shape \(3,\)"):
        Twist([0, 1], [0, 0, 0])
    with pytest.raises(NonFiniteError, match="Expected linear to be finite"):
        Twist([0, 0, 1], [np.inf, 0, 0])
    with pytest.raises(ShapeError, match=r"Expected twist as a vector of shape \(6,\)"):
        Twist.from_vector(np.zeros(5))
    with pytest.raises(ShapeError, match=r"Expected force as a vector of shape \(3,\)"):
        Wrench([0, 1], [0, 0, 0])
    with pytest.raises(ShapeError, match=r"Expected wrench as a vector of shape \(6,\)"):
        Wrench.from_vector(np.zeros(7))
    with pytest.raises(ShapeError, match=r"Expected point as a vector of shape \(3,\)"):
        Twist([0, 0, 1], [0, 0, 0]).velocity_at([1, 2])
    with pytest.raises(ShapeError, match=r"Expected b as a vector of shape \(6,\)"):
        reciprocal_product(L1, [1, 2, 3])


@settings(max_examples=100, deadline=None)
@given(vec3, vec3, vec3, vec3, st.integers(0, 2**32 - 1))
def test_power_is_frame_invariant(w, v0, f, n0, seed) -> None:
    t = _random_transform(np.random.default_rng(seed))
    twist, wrench = Twist(w, v0), Wrench(f, n0)
    power = twist.power(wrench)
    assert power == pytest.approx(float(w @ n0 + v0 @ f), abs=1e-12)
    assert twist.transformed(t).power(wrench.transformed(t)) == pytest.approx(power, abs=1e-9)
    # twist * wrench is reciprocal_product; the product is symmetric
    assert reciprocal_product(wrench, twist) == pytest.approx(power, abs=1e-12)


def test_transformed_twist_moves_velocities_with_the_body() -> None:
    rng = np.random.default_rng(4)
    for _ in range(30):
        t = _random_transform(rng)
        r = t[:3, :3]
        twist = Twist(*rng.standard_normal((2, 3)))
        moved = twist.transformed(t)
        for p in rng.standard_normal((3, 3)):
            np.testing.assert_allclose(
                moved.velocity_at(transform_point(t, p)), r @ twist.velocity_at(p), atol=1e-12
            )
        # pitch and axis are geometric: moved with the body
        assert moved.pitch == pytest.approx(twist.pitch, abs=1e-10)
        axis_point = twist.axis.point_nearest_origin()
        assert moved.axis.contains(transform_point(t, axis_point), atol=1e-9)
        np.testing.assert_allclose(
            moved.axis.normalized().direction, r @ twist.axis.normalized().direction, atol=1e-12
        )


def test_transformed_wrench_is_the_moved_force() -> None:
    rng = np.random.default_rng(5)
    for _ in range(30):
        t = _random_transform(rng)
        r = t[:3, :3]
        f, p = rng.standard_normal((2, 3))
        moved = Wrench.from_force_at(f, p).transformed(t)
        expected = Wrench.from_force_at(r @ f, transform_point(t, p))
        np.testing.assert_allclose(moved.vector, expected.vector, atol=1e-12)
        w = Wrench(*rng.standard_normal((2, 3)))
        q = rng.standard_normal(3)
        np.testing.assert_allclose(
            w.transformed(t).moment_about(transform_point(t, q)),
            r @ w.moment_about(q),
            atol=1e-12,
        )


def test_twist_transformed_by_a_translation() -> None:
    moved = Twist([0, 0, 1], [0, 0, 0]).transformed(transform(np.eye(3), [1, 0, 0]))
    np.testing.assert_allclose(moved.linear, [0, -1, 0], atol=ATOL)
    np.testing.assert_allclose(moved.velocity_at([1, 0, 0]), [0, 0, 0], atol=ATOL)


# ----------------------------------------------------------------------------
# Pitch, axis, screws on lines (eq. 3.130-3.136)
# ----------------------------------------------------------------------------


def test_pitch_and_axis_examples() -> None:
    assert screw_pitch([0, 0, 1, 0, 0, 2]) == 2.0
    assert screw_pitch([0, 0, 0, 1, 0, 0]) == math.inf
    np.testing.assert_allclose(
        screw_axis([0, 0, 1, 0, -1, 3]).point_nearest_origin(), [1, 0, 0], atol=ATOL
    )
    assert screw_pitch([0, 0, 1, 0, -1, 3]) == 3.0
    # infinite pitch: the axis direction is the translation, through the origin
    axis = screw_axis([0, 0, 0, 0, 3, 4])
    np.testing.assert_allclose(axis.normalized().direction, [0, 0.6, 0.8], atol=ATOL)
    np.testing.assert_allclose(axis.moment, 0.0, atol=ATOL)
    with pytest.raises(ValidationError, match="non-zero screw coordinates"):
        screw_pitch(np.zeros(6))
    with pytest.raises(ShapeError, match=r"Expected screw as a vector of shape \(6,\)"):
        screw_pitch([1, 2, 3])


@settings(max_examples=150, deadline=None)
@given(vec3, nonzero_vec3, st.floats(-10.0, 10.0), st.floats(0.1, 10.0))
def test_screw_from_line_round_trip(point, direction, pitch, scale) -> None:
    line = line_through(point, direction)
    screw = scale * screw_from_line(line, pitch)
    assert screw_pitch(screw) == pytest.approx(pitch, abs=1e-9)
    axis = screw_axis(screw)
    assert _same_line(axis, line, atol=1e-9)
    assert axis.contains(point, atol=1e-9)
    # a twist about the line: points on the axis move along it at h * omega
    twist = Twist.from_vector(screw)
    np.testing.assert_allclose(
        twist.velocity_at(point), pitch * twist.angular, atol=1e-8 * (1 + abs(pitch)) * scale
    )
    assert twist.pitch == pytest.approx(pitch, abs=1e-9)


def test_screw_from_line_explicit_and_infinite_pitch() -> None:
    z = line_through([0, 0, 0], [0, 0, 1])
    np.testing.assert_array_equal(screw_from_line(z, 0.5), [0, 0, 1, 0, 0, 0.5])
    np.testing.assert_array_equal(screw_from_line(L1, 0.0), L1.vector)
    np.testing.assert_array_equal(screw_from_line(L1, math.inf), [0, 0, 0, 0, 1, 1])
    assert screw_pitch(screw_from_line(L1, math.inf)) == math.inf
    with pytest.raises(ValidationError, match="NaN"):
        screw_from_line(L1, math.nan)


def test_wrench_pitch_and_pure_couple() -> None:
    assert Wrench([0, 0, 2], [0, 0, 1]).pitch == 0.5
    assert Wrench([0, 0, 0], [0, 0, 1]).pitch == math.inf
    assert Wrench.from_force_at([1, 2, 3], [4, -5, 6]).pitch == pytest.approx(0.0, abs=1e-15)


def test_pitch_and_axis_are_scale_invariant() -> None:
    # screw coordinates are homogeneous: no absolute threshold may change the answer
    rng = np.random.default_rng(20)
    for _ in range(20):
        screw = rng.standard_normal(6)
        h = screw_pitch(screw)
        for k in (1e-13, 1e-6, 1e6, 1e13):
            assert screw_pitch(k * screw) == pytest.approx(h, rel=1e-12)
            assert _same_line(screw_axis(k * screw), screw_axis(screw), atol=1e-9)
    assert screw_pitch(1e-13 * np.array([1.0, 0, 0, 1.0, 0, 0])) == pytest.approx(1.0, abs=1e-12)
    assert screw_pitch([1e-13, 0, 0, 0, 0, 1e-13]) == 0.0
    assert screw_pitch([1e-13, 0, 0, 0, 0, 0]) == 0.0
    assert screw_pitch([0, 0, 0, 1e-300, 0, 0]) == math.inf


# ----------------------------------------------------------------------------
# Chasles: screw_from_displacement
# ----------------------------------------------------------------------------


def _screw_motion_matrix(m: ScrewMotion) -> np.ndarray:
    """Rotate by m.angle about the axis line, then translate by m.translation along it."""
    n = m.axis.direction
    if m.angle == 0.0:
        return transform(np.eye(3), m.translation * n)
    c = m.axis.point_nearest_origin()
    r = rotation_from_axis_angle(n, m.angle)
    return transform(r, c - r @ c + m.translation * n)


def test_screw_from_displacement_reconstructs_random_transforms() -> None:
    rng = np.random.default_rng(6)
    for _ in range(200):
        t = _random_transform(rng)
        m = screw_from_displacement(t)
        assert 0.0 <= m.angle <= PI
        assert np.linalg.norm(m.axis.direction) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_allclose(_screw_motion_matrix(m), t, atol=1e-10)
        assert m.pitch == pytest.approx(m.translation / m.angle, rel=1e-12)
        # the twist coordinates exponentiate to the displacement (eq. 3.137-3.140)
        np.testing.assert_allclose(_exp_twist(m.twist_coordinates()), t, atol=1e-9)


def test_screw_from_displacement_pure_translation_and_identity() -> None:
    m = screw_from_displacement(transform(np.eye(3), [0, 3, 4]))
    assert m.angle == 0.0
    assert m.pitch == math.inf
    assert m.translation == pytest.approx(5.0, abs=ATOL)
    np.testing.assert_allclose(m.axis.direction, [0, 0.6, 0.8], atol=ATOL)
    np.testing.assert_allclose(m.twist_coordinates(), [0, 0, 0, 0, 3, 4], atol=ATOL)
    np.testing.assert_allclose(_screw_motion_matrix(m), transform(np.eye(3), [0, 3, 4]), atol=ATOL)
    ident = screw_from_displacement(np.eye(4))
    assert (ident.angle, ident.translation, ident.pitch) == (0.0, 0.0, 0.0)
    np.testing.assert_array_equal(ident.twist_coordinates(), np.zeros(6))


def test_screw_from_displacement_half_turn_and_pure_rotation() -> None:
    t = transform(rotation_from_axis_angle([0, 0, 1], PI), [2, 0, 3])
    m = screw_from_displacement(t)
    np.testing.assert_allclose(m.axis.point_nearest_origin(), [1, 0, 0], atol=ATOL)
    assert m.angle == pytest.approx(PI, abs=ATOL)
    assert m.translation == pytest.approx(3.0, abs=ATOL)
    np.testing.assert_allclose(_screw_motion_matrix(m), t, atol=1e-10)
    # half turn about the cube diagonal through (1, 0, 0)
    u = np.ones(3) / SQRT3
    r = rotation_from_axis_angle(u, PI)
    c = np.array([1.0, 0.0, 0.0])
    t2 = transform(r, c - r @ c)
    m2 = screw_from_displacement(t2)
    assert m2.pitch == pytest.approx(0.0, abs=1e-12)
    assert m2.axis.contains(c, atol=1e-10)
    np.testing.assert_allclose(_screw_motion_matrix(m2), t2, atol=1e-10)
    # a pure rotation about a line off the origin has zero pitch and that axis
    r3 = rotation_from_axis_angle([0, 1, 0], 0.8)
    c3 = np.array([2.0, 5.0, -1.0])
    m3 = screw_from_displacement(transform(r3, c3 - r3 @ c3))
    assert m3.translation == pytest.approx(0.0, abs=1e-12)
    assert _same_line(m3.axis, line_through(c3, [0, 1, 0]))


def test_screw_from_displacement_rejects_non_transforms() -> None:
    with pytest.raises(ShapeError, match=r"shape \(4, 4\)"):
        screw_from_displacement(np.eye(3))
    bad = np.eye(4)
    bad[:3, :3] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValidationError, match="rotation matrix"):
        screw_from_displacement(bad)


# ----------------------------------------------------------------------------
# Poinsot reduction
# ----------------------------------------------------------------------------


def test_poinsot_reduction_reproduces_the_wrench() -> None:
    rng = np.random.default_rng(7)
    for _ in range(100):
        f, n0 = rng.standard_normal((2, 3))
        red = poinsot_reduction(Wrench(f, n0))
        assert isinstance(red, PoinsotReduction)
        np.testing.assert_allclose(red.force, f, atol=1e-15)
        assert np.linalg.norm(np.cross(red.couple, red.force)) < 1e-12  # couple parallel to force
        np.testing.assert_allclose(red.couple, red.pitch * red.force, atol=1e-12)
        assert red.pitch == pytest.approx(f @ n0 / (f @ f), abs=1e-12)
        # the force on the line plus the couple is the original wrench
        p = red.line.point_nearest_origin()
        rebuilt = Wrench.from_force_at(red.force, p).vector + np.concatenate(
            (np.zeros(3), red.couple)
        )
        np.testing.assert_allclose(rebuilt, np.concatenate((f, n0)), atol=1e-12)
        # the line is along the force, and the moment about any of its points is the couple
        assert np.linalg.norm(np.cross(red.line.direction, f)) < 1e-12
        for s in (-2.0, 3.0):
            np.testing.assert_allclose(
                Wrench(f, n0).moment_about(p + s * f), red.couple, atol=1e-11
            )


def test_poinsot_reduction_examples() -> None:
    red = poinsot_reduction(Wrench([0, 0, 2], [0, -2, 1]))
    np.testing.assert_allclose(red.line.point_nearest_origin(), [1, 0, 0], atol=ATOL)
    np.testing.assert_allclose(red.couple, [0, 0, 1], atol=ATOL)
    assert red.pitch == 0.5
    couple = poinsot_reduction([0, 0, 0, 0, 0, 3])
    assert couple.pitch == math.inf
    assert couple.line.is_at_infinity
    np.testing.assert_array_equal(couple.force, np.zeros(3))
    np.testing.assert_array_equal(couple.couple, [0, 0, 3])
    np.testing.assert_allclose(couple.line.normalized().moment, [0, 0, 1], atol=ATOL)
    pure_force = poinsot_reduction(Wrench.from_force_at([1, 0, 0], [0, 2, 0]))
    assert pure_force.pitch == pytest.approx(0.0, abs=ATOL)
    assert pure_force.line.contains([5, 2, 0])


def test_poinsot_reduction_arrays_are_read_only() -> None:
    for wrench in (Wrench([0, 0, 2], [0, -2, 1]), Wrench([0, 0, 0], [0, 0, 1])):
        red = poinsot_reduction(wrench)
        assert not red.force.flags.writeable
        assert not red.couple.flags.writeable
        with pytest.raises(dataclasses.FrozenInstanceError):
            red.pitch = 0.0  # type: ignore[misc]


# ----------------------------------------------------------------------------
# Section 3.3: first-order kinematic constraint with contact screws
# ----------------------------------------------------------------------------

# Six fingers on the unit cube [0, 1]^3 (example 1, figure 3.11): three at the
# corner (0, 0, 1) pushing +x, +y, -z and three at (1, 1, 0) pushing -x, -y, +z.
CUBE_FINGERS = [
    ((0, 0, 1), (1, 0, 0)),
    ((0, 0, 1), (0, 1, 0)),
    ((0, 0, 1), (0, 0, -1)),
    ((1, 1, 0), (-1, 0, 0)),
    ((1, 1, 0), (0, -1, 0)),
    ((1, 1, 0), (0, 0, 1)),
]
# The book's (3.153)-(3.158) and (3.160), with the minus signs lost in the text.
BOOK_CUBE_SCREWS_ABS = [
    (1, 0, 0, 0, 1, 0),
    (0, 1, 0, 1, 0, 0),
    (0, 0, 1, 0, 0, 0),
    (1, 0, 0, 0, 0, 1),
    (0, 1, 0, 0, 0, 1),
    (0, 0, 1, 1, 1, 0),
]
BOOK_CUBE_TWIST_ABS = (1, 1, 1, 1, 1, 0)
CUBE_TWIST = np.array([1.0, 1.0, -1.0, -1.0, 1.0, 0.0])


def _cube_screws() -> list[Line]:
    return [contact_screw(p, u) for p, u in CUBE_FINGERS]


def test_contact_screw_is_the_normal_line() -> None:
    np.testing.assert_array_equal(contact_screw([0, 0, 1], [1, 0, 0]).vector, [1, 0, 0, 0, 1, 0])
    rng = np.random.default_rng(8)
    for _ in range(20):
        p, u = rng.standard_normal((2, 3))
        u /= np.linalg.norm(u)
        c = contact_screw(p, u)
        assert screw_pitch(c) == pytest.approx(0.0, abs=1e-14)  # a zero-pitch screw
        # constraint u . v_p equals the reciprocal product (eq. 3.146-3.151)
        twist = Twist(*rng.standard_normal((2, 3)))
        assert reciprocal_product(c, twist) == pytest.approx(u @ twist.velocity_at(p), abs=1e-12)


def test_six_fingers_on_a_cube_screws_match_the_book_up_to_sign() -> None:
    screws = _cube_screws()
    for line, book in zip(screws, BOOK_CUBE_SCREWS_ABS, strict=True):
        np.testing.assert_array_equal(np.abs(line.vector), book)
    # six unit forces whose resultant wrench vanishes
    np.testing.assert_allclose(np.sum([s.vector for s in screws], axis=0), 0.0, atol=ATOL)


def test_six_fingers_on_a_cube_leave_rotation_about_the_diagonal() -> None:
    screws = _cube_screws()
    basis = reciprocal_twists(screws)
    assert basis.shape == (1, 6)
    t = basis[0]
    assert np.linalg.norm(t) == pytest.approx(1.0, abs=ATOL)
    np.testing.assert_allclose(np.abs(t) / np.abs(t).max(), BOOK_CUBE_TWIST_ABS, atol=ATOL)
    unit = CUBE_TWIST / np.linalg.norm(CUBE_TWIST)
    assert min(np.abs(t - unit).max(), np.abs(t + unit).max()) < 1e-12  # parallel
    for s in screws:
        assert abs(reciprocal_product(s, t)) < 1e-12
    assert screw_pitch(t) == pytest.approx(0.0, abs=1e-12)
    axis = screw_axis(t)
    assert axis.contains([0, 0, 1], atol=1e-12)
    assert axis.contains([1, 1, 0], atol=1e-12)
    assert _same_line(screw_axis(CUBE_TWIST), Line.through_points([0, 0, 1], [1, 1, 0]))
    # given as a (6, 6) array, the same answer
    array_basis = reciprocal_twists(np.array([s.vector for s in screws]))
    np.testing.assert_allclose(np.abs(array_basis), np.abs(basis), atol=1e-12)


def test_six_fingers_unilateral_feasible_set_is_the_same_line() -> None:
    # the six contact screws sum to zero, so no twist can repel one without being
    # contrary to another: the unilateral cone equals the bilateral line
    screws = _cube_screws()
    for k in (1.0, -1.0, 0.3, -7.0):
        assert twist_is_feasible(k * CUBE_TWIST, screws, unilateral=True)
        assert twist_is_feasible(k * CUBE_TWIST, screws, unilateral=False)
    rng = np.random.default_rng(9)
    for _ in range(200):
        t = rng.standard_normal(6)
        assert not twist_is_feasible(t, screws, unilateral=True)
        assert not twist_is_feasible(t, screws, unilateral=False)
    assert not twist_is_feasible(CUBE_TWIST + 1e-3 * rng.standard_normal(6), screws)


def test_three_vertical_constraints_give_planar_twists() -> None:
    # example 2 (eq. 3.161-3.168)
    screws = [(0, 0, 1, 0, 0, 0), (0, 0, 1, 0, -1, 0), (0, 0, 1, 1, 0, 0)]
    np.testing.assert_array_equal(contact_screw([0, 0, 0], [0, 0, 1]).vector, screws[0])
    np.testing.assert_array_equal(contact_screw([1, 0, 0], [0, 0, 1]).vector, screws[1])
    np.testing.assert_array_equal(contact_screw([0, 1, 0], [0, 0, 1]).vector, screws[2])
    basis = reciprocal_twists(screws)
    assert basis.shape == (3, 6)
    np.testing.assert_allclose(basis @ basis.T, np.eye(3), atol=ATOL)
    np.testing.assert_allclose(basis[:, [0, 1, 5]], 0.0, atol=ATOL)
    # the span is all of (0, 0, t3, t4, t5, 0)
    for e in (2, 3, 4):
        unit = np.zeros(6)
        unit[e] = 1.0
        np.testing.assert_allclose(basis.T @ (basis @ unit), unit, atol=ATOL)
    rng = np.random.default_rng(10)
    for t3, t4, t5 in rng.standard_normal((20, 3)):
        twist = np.array([0, 0, t3, t4, t5, 0])
        assert twist_is_feasible(twist, screws, unilateral=False)
        # zero pitch; rotation centre (-t5/t3, t4/t3) (eq. 3.169)
        assert screw_pitch(twist) == pytest.approx(0.0, abs=1e-14)
        axis = screw_axis(twist)
        np.testing.assert_allclose(
            axis.point_nearest_origin(), [-t5 / t3, t4 / t3, 0.0], atol=1e-10
        )
        np.testing.assert_allclose(axis.normalized().direction, [0, 0, math.copysign(1, t3)])
        # the same twist as a planar twist (vx, vy, omega) = (t4, t5, t3)
        np.testing.assert_array_equal(PlanarTwist(t4, t5, t3).to_spatial().vector, twist)
        np.testing.assert_allclose(
            PlanarTwist(t4, t5, t3).velocity_at([-t5 / t3, t4 / t3]), 0.0, atol=1e-10
        )
    # t3 = 0: pure translation (t4, t5, 0)
    assert screw_pitch([0, 0, 0, 2, -1, 0]) == math.inf
    assert not twist_is_feasible([0, 0, 0, 0, 0, 1], screws, unilateral=False)
    assert not twist_is_feasible([1, 0, 0, 0, 0, 0], screws, unilateral=False)


def test_reciprocal_twists_generic_counts_and_orthonormality() -> None:
    rng = np.random.default_rng(11)
    for k in range(0, 7):
        screws = rng.standard_normal((k, 6))
        basis = reciprocal_twists(screws) if k else reciprocal_twists(np.zeros((0, 6)))
        assert basis.shape == (6 - k, 6)
        np.testing.assert_allclose(basis @ basis.T, np.eye(6 - k), atol=1e-12)
        for s in screws:
            for t in basis:
                assert abs(reciprocal_product(s, t)) < 1e-12
    # a redundant (rank-deficient) set of screws
    s = rng.standard_normal((2, 6))
    redundant = np.vstack((s, s[0] + 2 * s[1]))
    assert reciprocal_twists(redundant).shape == (4, 6)
    with pytest.raises(ShapeError, match=r"Expected contact screws as an array of shape \(n, 6\)"):
        reciprocal_twists(np.zeros((2, 5)))


def test_reciprocal_twists_of_no_screws_is_everything() -> None:
    np.testing.assert_array_equal(reciprocal_twists([]), np.eye(6))
    np.testing.assert_array_equal(reciprocal_twists(()), np.eye(6))
    np.testing.assert_array_equal(reciprocal_twists(np.zeros((0, 6))), np.eye(6))
    assert twist_is_feasible([1, 2, 3, 4, 5, 6], [], unilateral=False)


def test_twist_is_feasible_unilateral_versus_bilateral() -> None:
    floor = [contact_screw([0, 0, 0], [0, 0, 1])]
    up, down, slide = Twist([0, 0, 0], [0, 0, 1]), Twist([0, 0, 0], [0, 0, -1]), [0, 0, 0, 1, 0, 0]
    assert twist_is_feasible(up, floor)
    assert not twist_is_feasible(up, floor, unilateral=False)
    assert not twist_is_feasible(down, floor)
    assert not twist_is_feasible(down, floor, unilateral=False)
    assert twist_is_feasible(slide, floor)
    assert twist_is_feasible(slide, floor, unilateral=False)
    # rolling about an axis through the contact point is reciprocal
    assert twist_is_feasible([1, 0, 0, 0, 0, 0], floor, unilateral=False)
    # rotation about a horizontal axis above the contact lifts, below it pushes in
    lift = Twist.from_vector(screw_from_line(line_through([1, 0, 0], [0, 1, 0]), 0.0))
    assert twist_is_feasible(lift, floor)
    assert not twist_is_feasible(-1.0 * lift.vector, floor)
    # scale invariance of the decision
    for k in (1e-6, 1.0, 1e6):
        assert twist_is_feasible(k * up.vector, floor)
        assert not twist_is_feasible(k * down.vector, floor)


def test_classify_reciprocity() -> None:
    c = contact_screw([0, 0, 0], [0, 0, 1])
    assert classify_reciprocity(c, Twist([0, 0, 0], [0, 0, 1])) is Reciprocity.REPELLING
    assert classify_reciprocity(c, Twist([0, 0, 0], [0, 0, -2])) is Reciprocity.CONTRARY
    assert classify_reciprocity(c, [1, 0, 0, 5, 0, 0]) is Reciprocity.RECIPROCAL
    assert classify_reciprocity(c.vector, Wrench([0, 0, 0], [0, 0, 1])) is Reciprocity.REPELLING
    # two zero-pitch screws are reciprocal iff their axes meet (section 3.3)
    assert classify_reciprocity(L1, L2) is Reciprocity.CONTRARY
    assert classify_reciprocity(L1, Line(-L2.direction, -L2.moment)) is Reciprocity.REPELLING
    meets = line_through([1, 0, 0], [1, 1, 1])
    assert classify_reciprocity(L1, meets) is Reciprocity.RECIPROCAL
    # relative tolerance
    assert classify_reciprocity(c, [0, 0, 0, 0, 0, 1e-12], rtol=1e-9) is Reciprocity.REPELLING
    assert classify_reciprocity(c, [1, 0, 0, 0, 0, 1e-12], rtol=1e-9) is Reciprocity.RECIPROCAL
    assert Reciprocity.CONTRARY.value == -1 and Reciprocity.REPELLING.value == 1


# ----------------------------------------------------------------------------
# Planar twists and wrenches
# ----------------------------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(
    st.tuples(*[st.floats(-10, 10)] * 3),
    st.tuples(*[st.floats(-10, 10)] * 3),
    st.tuples(*[st.floats(-10, 10)] * 2),
)
def test_planar_embeddings_preserve_power_and_velocity(tw, wr, p) -> None:
    twist, wrench = PlanarTwist(*tw), PlanarWrench(*wr)
    power = twist.power(wrench)
    assert power == pytest.approx(float(np.dot(tw, wr)), abs=1e-12)
    assert twist.to_spatial().power(wrench.to_spatial()) == pytest.approx(power, abs=1e-12)
    spatial_v = twist.to_spatial().velocity_at([p[0], p[1], 0.0])
    np.testing.assert_allclose(twist.velocity_at(p), spatial_v[:2], atol=1e-12)
    assert spatial_v[2] == 0.0
    assert wrench.moment_about(p) == pytest.approx(
        wrench.to_spatial().moment_about([p[0], p[1], 0.0])[2], abs=1e-12
    )


def test_planar_rotation_about_and_from_force_at() -> None:
    rng = np.random.default_rng(12)
    for _ in range(30):
        c, p, f = rng.standard_normal((3, 2))
        w = float(rng.standard_normal())
        twist = PlanarTwist.rotation_about(c, w)
        assert twist.omega == w
        np.testing.assert_allclose(twist.velocity_at(c), [0.0, 0.0], atol=1e-14)
        # velocity at p is omega z x (p - c)
        np.testing.assert_allclose(
            twist.velocity_at(p), w * np.array([-(p - c)[1], (p - c)[0]]), atol=1e-14
        )
        # the spec's instantaneous centre (-vy/w, vx/w)
        np.testing.assert_allclose([-twist.vy / w, twist.vx / w], c, atol=1e-12)
        wrench = PlanarWrench.from_force_at(f, p)
        assert wrench.moment == pytest.approx(p[0] * f[1] - p[1] * f[0], abs=1e-15)
        assert wrench.moment_about(p) == pytest.approx(0.0, abs=1e-14)
        np.testing.assert_allclose(
            wrench.to_spatial().vector,
            Wrench.from_force_at([f[0], f[1], 0.0], [p[0], p[1], 0.0]).vector,
            atol=1e-15,
        )
        # a force through the centre of rotation does no work
        assert twist.power(PlanarWrench.from_force_at(f, c)) == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_array_equal(PlanarTwist.rotation_about([1, 0], 1.0).vector, [0, -1, 1])
    np.testing.assert_array_equal(PlanarWrench.from_force_at([0, 1], [2, 0]).vector, [0, 1, 2])
    np.testing.assert_array_equal(
        PlanarTwist(0.0, -1.0, 1.0).to_spatial().vector, [0, 0, 1, 0, -1, 0]
    )
    np.testing.assert_array_equal(PlanarWrench(1, 2, 3).to_spatial().vector, [1, 2, 0, 0, 0, 3])


def test_planar_validation() -> None:
    with pytest.raises(NonFiniteError, match="Expected planar twist to be finite"):
        PlanarTwist(0.0, np.nan, 1.0)
    with pytest.raises(ShapeError, match=r"Expected planar wrench as a vector of shape \(3,\)"):
        PlanarWrench.from_vector([1, 2])
    with pytest.raises(ShapeError, match=r"Expected center as a vector of shape \(2,\)"):
        PlanarTwist.rotation_about([1, 2, 3], 1.0)
    with pytest.raises(ShapeError, match=r"Expected planar wrench as a vector of shape \(3,\)"):
        PlanarTwist(1, 2, 3).power(Wrench([1, 0, 0], [0, 0, 0]))
    assert PlanarTwist.from_vector([1, 2, 3]) == PlanarTwist(1.0, 2.0, 3.0)
    assert PlanarWrench.from_vector([1, 2, 3]) == PlanarWrench(1.0, 2.0, 3.0)
    assert isinstance(PlanarTwist(1, 2, 3).vx, float)


# ----------------------------------------------------------------------------
# Frozen value types
# ----------------------------------------------------------------------------


def _values():
    return [
        (L1, ("direction", "moment")),
        (Twist([1, 2, 3], [4, 5, 6]), ("angular", "linear")),
        (Wrench([1, 2, 3], [4, 5, 6]), ("force", "moment")),
    ]


def test_value_types_are_frozen_with_read_only_arrays() -> None:
    for value, fields in _values():
        for name in fields:
            with pytest.raises(dataclasses.FrozenInstanceError):
                setattr(value, name, np.zeros(3))
            array = getattr(value, name)
            assert not array.flags.writeable
            with pytest.raises(ValueError, match="read-only"):
                array[0] = 99.0
        with pytest.raises((AttributeError, TypeError)):
            value.extra = 1  # slots: no new attributes
    for value, name in ((PlanarTwist(1, 2, 3), "vx"), (PlanarWrench(1, 2, 3), "fx")):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(value, name, 0.0)
    motion = screw_from_displacement(np.eye(4))
    with pytest.raises(dataclasses.FrozenInstanceError):
        motion.angle = 1.0  # type: ignore[misc]


def test_value_types_copy_their_inputs() -> None:
    w = np.array([1.0, 2.0, 3.0])
    twist = Twist(w, w)
    w[0] = 99.0
    np.testing.assert_array_equal(twist.angular, [1, 2, 3])
    # .vector and np.asarray return fresh arrays
    v = twist.vector
    v[0] = -5.0
    a = np.asarray(twist)
    a[1] = -5.0
    np.testing.assert_array_equal(twist.vector, [1, 2, 3, 1, 2, 3])


def test_np_asarray_works_on_value_types() -> None:
    cases = [
        (L1, L1.vector, (6,)),
        (Twist([1, 2, 3], [4, 5, 6]), [1, 2, 3, 4, 5, 6], (6,)),
        (Wrench([1, 2, 3], [4, 5, 6]), [1, 2, 3, 4, 5, 6], (6,)),
        (PlanarTwist(1, 2, 3), [1, 2, 3], (3,)),
        (PlanarWrench(1, 2, 3), [1, 2, 3], (3,)),
    ]
    for value, expected, shape in cases:
        a = np.asarray(value)
        assert a.shape == shape
        assert a.dtype == np.float64
        np.testing.assert_array_equal(a, expected)
        assert np.asarray(value, dtype=np.float32).dtype == np.float32
        np.testing.assert_array_equal(np.array(value, copy=True), expected)
    # value types mix with arrays in the products
    assert reciprocal_product(Twist([1, 0, 0], [0, 0, 0]), [0, 0, 0, 2, 0, 0]) == 2.0
    stacked = np.array([np.asarray(t) for t in (Twist([1, 0, 0], [0, 0, 0]), L1)])
    assert stacked.shape == (2, 6)


def test_value_types_compare_equal() -> None:
    assert Twist([0, 0, 1], [0, 0, 0]) == Twist([0, 0, 1], [0, 0, 0])
    assert Twist([0, 0, 1], [0, 0, 0]) != Twist([0, 0, 2], [0, 0, 0])
    assert Twist([1, 2, 3], [4, 5, 6]) != Wrench([1, 2, 3], [4, 5, 6])  # different types
    assert Line([0, 0, 1], [0, -1, 0]) == Line.from_vector([0, 0, 1, 0, -1, 0])
    assert Line([0, 0, 1], [0, -1, 0]) != Line([0, 0, 2], [0, -2, 0])  # exact, not projective
    assert hash(Wrench([1, 0, 0], [0, 0, 1])) == hash(Wrench([1, 0, 0], [0, 0, 1]))
    assert len({Twist([0, 0, 1], [0, 0, 0]), Twist([0, 0, 1], [0, 0, 0]), L1}) == 2
    assert screw_from_displacement(np.eye(4)) == screw_from_displacement(np.eye(4))
    assert poinsot_reduction([0, 0, 1, 0, 0, 1]) == poinsot_reduction([0, 0, 1, 0, 0, 1])
    assert PlanarTwist(1, 2, 3) == PlanarTwist(1.0, 2.0, 3.0)
    assert PlanarTwist(1, 2, 3) != PlanarTwist(1, 2, 4)


def test_equal_values_have_equal_hashes_with_signed_zeros() -> None:
    a, b = Twist([0.0, 0, 1], [0, 0, 0]), Twist([-0.0, 0, 1], [0, 0, 0])
    assert a == b
    assert hash(a) == hash(b)
    assert len({a, b}) == 1


def test_feasibility_and_reciprocity_are_invariant_under_rigid_motion() -> None:
    # a translation with a small normal velocity of 1e-6 against a floor contact
    twist = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 1e-6])
    near = [contact_screw([0, 0, 0], [0, 0, 1])]
    far = [contact_screw([1e4, 0, 0], [0, 0, 1])]  # the same scene moved by (1e4, 0, 0)
    assert not twist_is_feasible(twist, near, unilateral=False)
    assert not twist_is_feasible(twist, far, unilateral=False)
    assert classify_reciprocity(near[0], twist) is Reciprocity.REPELLING
    assert classify_reciprocity(far[0], twist) is Reciprocity.REPELLING


def test_relative_tolerance_keyword_is_rtol_and_old_atol_warns() -> None:
    """Issue 15: one spelling per kind; these tolerances are relative (``rtol``)."""
    c = contact_screw([0, 0, 0], [0, 0, 1])
    with pytest.warns(
        DeprecationWarning, match="classify_reciprocity\\(..., atol=\\) is deprecated"
    ):
        old = classify_reciprocity(c, [0, 0, 0, 0, 0, 1e-12], atol=1e-15)
    assert old is classify_reciprocity(c, [0, 0, 0, 0, 0, 1e-12], rtol=1e-15)
    assert old is Reciprocity.REPELLING
    with pytest.warns(DeprecationWarning, match="twist_is_feasible\\(..., atol=\\) is deprecated"):
        assert not twist_is_feasible(Twist([0, 0, 0], [1, 0, -1e-12]), [c], atol=1e-15)
    assert twist_is_feasible(Twist([0, 0, 0], [1, 0, -1e-12]), [c], rtol=1e-9)


# ----------------------------------------------------------------------------
# Lines far from the origin, Line.transformed (issue 18)
# ----------------------------------------------------------------------------


def _exact_distance(p1, q1, p2, q2) -> float:  # type: ignore[no-untyped-def]
    import mpmath

    with mpmath.workdps(40):
        a = [mpmath.mpf(float(x)) for x in p1]
        b = [mpmath.mpf(float(x)) for x in p2]
        u = [mpmath.mpf(float(x)) for x in q1]
        v = [mpmath.mpf(float(x)) for x in q2]
        c = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        return float(abs(sum((b[i] - a[i]) * c[i] for i in range(3))) / mpmath.norm(c))


@pytest.mark.parametrize("offset", [0.0, 1e6, 1e12])
def test_line_distance_is_accurate_far_from_the_origin(offset: float) -> None:
    from mechmanip.lines import line_distance, line_through

    rng = np.random.default_rng(21)
    worst = 0.0
    for _ in range(200):
        p1 = offset + rng.standard_normal(3)
        p2 = offset + rng.standard_normal(3)
        q1, q2 = rng.standard_normal((2, 3))
        exact = _exact_distance(p1, q1, p2, q2)
        got = line_distance(line_through(p1, q1), line_through(p2, q2))
        worst = max(worst, abs(got - exact) / exact)
    assert worst < 1e-12
    # parallel lines far away
    d = line_distance(
        line_through([offset, offset, offset], [1, 1, 0]),
        line_through([offset, offset, offset + 0.5], [2, 2, 0]),
    )
    assert abs(d - 0.5) < 1e-15 * max(1.0, offset)


def test_line_distance_without_anchors_matches_the_plucker_formula() -> None:
    from mechmanip.lines import Line, line_distance, line_through

    l1 = line_through([1, 0, 0], [0, 1, 1])
    l2 = line_through([0, 1, 1], [1, 0, -1])
    bare1, bare2 = Line(l1.direction, l1.moment), Line(l2.direction, l2.moment)
    assert bare1.anchor is None and bare1 == l1  # the anchor is not part of equality
    assert abs(line_distance(bare1, bare2) - 1 / math.sqrt(3)) < 1e-15
    assert abs(line_distance(bare1, l2) - line_distance(l1, l2)) < 1e-15
    with pytest.raises(ValidationError, match="point on the line"):
        Line([0, 0, 1], [0, -1, 0], point=[0, 0, 0])


def test_line_transformed_agrees_with_moving_its_points() -> None:
    from mechmanip.lines import line_through
    from mechmanip.rotation import random_rotations, transform
    from mechmanip.se3 import adjoint

    rng = np.random.default_rng(22)
    for r in random_rotations(20, rng=23):
        t = transform(r, 1e3 * rng.standard_normal(3))
        p, q = rng.standard_normal((2, 3))
        moved = line_through(p, q).transformed(t)
        expected = line_through(r @ p + t[:3, 3], r @ q)
        np.testing.assert_allclose(moved.vector, expected.vector, rtol=0, atol=1e-12)
        np.testing.assert_allclose(moved.vector, adjoint(t) @ line_through(p, q).vector, atol=1e-12)
        assert moved.contains(r @ (p + 3 * q) + t[:3, 3])
        assert moved.anchor is not None


def test_screw_from_line_refuses_non_numbers_with_package_errors() -> None:
    from mechmanip.lines import line_through
    from mechmanip.screws import screw_from_line

    line = line_through([0, 0, 0], [0, 0, 1])
    with pytest.raises(NonFiniteError):
        screw_from_line(line, float("nan"))
    for bad in ("0.3", None, True, 1j, [0.1, 0.2]):
        with pytest.raises(ShapeError):
            screw_from_line(line, bad)  # type: ignore[arg-type]
    assert screw_from_line(line, math.inf)[5] == 1.0
