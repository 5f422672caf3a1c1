"""Tests of mechmanip.rotation: rotations, quaternions, Euler angles and transforms.

SciPy's ``Rotation`` is the independent reference. Its quaternions are
scalar-last ``(x, y, z, w)``; ours are scalar-first ``(w, x, y, z)``. SciPy's
uppercase ``"ZYZ"`` is the intrinsic sequence, i.e. our
``rot(z, alpha) rot(y, beta) rot(z, gamma)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats
from scipy.spatial.transform import Rotation

from mechmanip.errors import (
    MechmanipError,
    NonFiniteError,
    NormalError,
    ShapeError,
    ValidationError,
)
from mechmanip.rotation import (
    axis_angle_from_rotation,
    compose_transforms,
    cross_matrix,
    differential_rotation,
    euler_zyz_from_rotation,
    invert_transform,
    quaternion_angle,
    quaternion_conjugate,
    quaternion_distance,
    quaternion_from_axis_angle,
    quaternion_from_rotation,
    quaternion_inverse,
    quaternion_multiply,
    quaternion_rotate,
    random_quaternions,
    random_rotations,
    rotation_angle,
    rotation_from_axis_angle,
    rotation_from_euler_zyz,
    rotation_from_quaternion,
    transform,
    transform_parts,
    transform_point,
    uncross_matrix,
)

ATOL = 1e-12
PI = math.pi
SQRT3 = math.sqrt(3.0)

# Axes at which the matrix -> axis-angle conversion is delicate (angle pi puts
# the information in the symmetric part; (1,1,1)/sqrt3 has no dominant entry).
SPECIAL_AXES = [
    (1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, 0.0, 1.0),
    (-1.0, 0.0, 0.0),
    (1 / SQRT3, 1 / SQRT3, 1 / SQRT3),
    (1 / SQRT3, -1 / SQRT3, 1 / SQRT3),
    (0.0, -1 / math.sqrt(2.0), 1 / math.sqrt(2.0)),
    (0.6, 0.0, -0.8),
]
SPECIAL_ANGLES = [0.0, 1e-10, 1e-6, 0.5, PI / 2, 2.0, PI - 1e-6, PI - 1e-10, PI]


def _scipy_quat(q: np.ndarray) -> np.ndarray:
    """Our scalar-first quaternion in SciPy's scalar-last order."""
    return np.roll(np.asarray(q, dtype=float), -1)


def _from_scipy_quat(q: np.ndarray) -> np.ndarray:
    return np.roll(np.asarray(q, dtype=float), 1)


def _same_quaternion(p: np.ndarray, q: np.ndarray) -> float:
    """Distance between quaternions up to the sign (q and -q are one rotation)."""
    return float(min(np.abs(p - q).max(), np.abs(p + q).max()))


def _random_unit_vectors(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _random_rotation_list(seed: int, n: int) -> list[np.ndarray]:
    return list(Rotation.random(n, random_state=seed).as_matrix())


unit_quaternions = (
    st.tuples(*[st.floats(-1.0, 1.0)] * 4)
    .filter(lambda v: float(np.linalg.norm(v)) > 0.1)
    .map(lambda v: np.asarray(v) / np.linalg.norm(v))
)
quaternions = st.tuples(*[st.floats(-3.0, 3.0)] * 4).map(np.asarray)
angles = st.floats(-2 * PI, 2 * PI)


# ----------------------------------------------------------------------------
# Cross-product matrices and differential rotations
# ----------------------------------------------------------------------------


def test_cross_matrix_is_the_cross_product_and_skew() -> None:
    rng = np.random.default_rng(0)
    for _ in range(50):
        v, w = rng.standard_normal((2, 3))
        n = cross_matrix(v)
        np.testing.assert_allclose(n @ w, np.cross(v, w), atol=1e-14)
        np.testing.assert_array_equal(n, -n.T)


def test_cross_matrix_explicit_entries() -> None:
    np.testing.assert_array_equal(
        cross_matrix([1, 2, 3]), [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]
    )


def test_uncross_inverts_cross() -> None:
    rng = np.random.default_rng(1)
    for v in rng.standard_normal((20, 3)):
        np.testing.assert_allclose(uncross_matrix(cross_matrix(v)), v, atol=1e-15)


def test_uncross_rejects_non_skew_and_bad_shape() -> None:
    with pytest.raises(ValidationError, match="skew-symmetric"):
        uncross_matrix(np.eye(3))
    with pytest.raises(ShapeError, match=r"shape \(3, 3\)"):
        uncross_matrix(np.zeros((2, 2)))
    with pytest.raises(ShapeError, match=r"Expected v as a vector of shape \(3,\)"):
        cross_matrix([1.0, 2.0])


def test_uncross_tolerance_is_a_keyword() -> None:
    m = cross_matrix([1.0, 2.0, 3.0])
    m[0, 1] += 1e-6  # slightly non-skew
    with pytest.raises(ValidationError, match="skew"):
        uncross_matrix(m)
    np.testing.assert_allclose(uncross_matrix(m, atol=1e-5), [1.0, 2.0, 3.0], atol=1e-6)


def test_differential_rotation_is_first_order_rodrigues() -> None:
    rng = np.random.default_rng(2)
    for _ in range(10):
        omega = rng.standard_normal(3)
        rate = float(np.linalg.norm(omega))
        axis = omega / rate
        errors = []
        for dt in (1e-2, 1e-3, 1e-4):
            exact = rotation_from_axis_angle(axis, rate * dt)
            err = float(np.abs(differential_rotation(omega, dt) - exact).max())
            assert err <= (rate * dt) ** 2  # the neglected term is (1 - cos) N^2 + O(dt^3)
            errors.append(err)
        # second order: a tenfold smaller step gives a hundredfold smaller error
        assert 70.0 < errors[0] / errors[1] < 130.0
        assert 70.0 < errors[1] / errors[2] < 130.0


def test_differential_rotation_moves_points_by_omega_cross_x() -> None:
    rng = np.random.default_rng(3)
    omega, x = rng.standard_normal((2, 3))
    dt = 0.01
    np.testing.assert_allclose(
        differential_rotation(omega, dt) @ x - x, np.cross(omega, x) * dt, atol=1e-15
    )
    np.testing.assert_allclose(differential_rotation(omega), np.eye(3) + cross_matrix(omega))


# ----------------------------------------------------------------------------
# Axis-angle (Rodrigues)
# ----------------------------------------------------------------------------


def test_rodrigues_matches_scipy_on_random_axes_and_angles() -> None:
    rng = np.random.default_rng(4)
    axes = _random_unit_vectors(rng, 200)
    thetas = rng.uniform(-2 * PI, 2 * PI, 200)
    for n, theta in zip(axes, thetas, strict=True):
        expected = Rotation.from_rotvec(n * theta).as_matrix()
        np.testing.assert_allclose(rotation_from_axis_angle(n, theta), expected, atol=ATOL)


def test_rodrigues_elementary_rotations() -> None:
    np.testing.assert_allclose(
        rotation_from_axis_angle([0, 0, 1], PI / 2), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=ATOL
    )
    np.testing.assert_allclose(
        rotation_from_axis_angle([1, 0, 0], PI / 2) @ [0, 1, 0], [0, 0, 1], atol=ATOL
    )
    np.testing.assert_allclose(
        rotation_from_axis_angle([0, 1, 0], PI / 2) @ [0, 0, 1], [1, 0, 0], atol=ATOL
    )
    # 120 degrees about the cube diagonal cycles the axes x -> y -> z
    np.testing.assert_allclose(
        rotation_from_axis_angle(np.ones(3) / SQRT3, 2 * PI / 3),
        [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
        atol=ATOL,
    )


def test_rodrigues_is_a_rotation_and_fixes_the_axis() -> None:
    rng = np.random.default_rng(5)
    for n, theta in zip(_random_unit_vectors(rng, 50), rng.uniform(-10, 10, 50), strict=True):
        r = rotation_from_axis_angle(n, theta)
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=ATOL)
        assert abs(np.linalg.det(r) - 1.0) < ATOL
        np.testing.assert_allclose(r @ n, n, atol=ATOL)
        np.testing.assert_allclose(np.trace(r), 1 + 2 * math.cos(theta), atol=ATOL)


@pytest.mark.parametrize("axis", SPECIAL_AXES)
@pytest.mark.parametrize("theta", SPECIAL_ANGLES)
def test_axis_angle_round_trip_at_special_angles(axis: tuple, theta: float) -> None:
    r = rotation_from_axis_angle(axis, theta)
    n, angle = axis_angle_from_rotation(r)
    assert 0.0 <= angle <= PI
    assert abs(float(np.linalg.norm(n)) - 1.0) < 1e-15
    assert abs(angle - theta) <= 1e-12
    if theta >= 1e-10:
        # relative accuracy of small angles, too
        assert abs(angle - theta) <= 1e-6 * theta or abs(angle - theta) <= 1e-15
    np.testing.assert_allclose(rotation_from_axis_angle(n, angle), r, atol=ATOL)
    if 0.0 < theta < PI - 1e-3:
        np.testing.assert_allclose(n, axis, atol=1e-9)
    elif theta == PI:
        # at pi, n and -n give the same rotation
        assert min(np.abs(n - axis).max(), np.abs(n + axis).max()) < 1e-12
    elif theta > PI - 1e-3:
        np.testing.assert_allclose(n, axis, atol=1e-5)


def test_axis_angle_of_identity_is_zero_angle_with_a_unit_axis() -> None:
    n, angle = axis_angle_from_rotation(np.eye(3))
    assert angle == 0.0
    np.testing.assert_array_equal(n, [0.0, 0.0, 1.0])


def test_axis_angle_of_half_turns_given_as_exact_matrices() -> None:
    for diag, axis in [
        ((1, -1, -1), (1, 0, 0)),
        ((-1, 1, -1), (0, 1, 0)),
        ((-1, -1, 1), (0, 0, 1)),
    ]:
        n, angle = axis_angle_from_rotation(np.diag(np.array(diag, dtype=float)))
        assert angle == pytest.approx(PI, abs=ATOL)
        assert min(np.abs(n - axis).max(), np.abs(n + axis).max()) < ATOL
    # half turn about (1,1,1)/sqrt3: R = 2 n n^T - I
    u = np.ones(3) / SQRT3
    n, angle = axis_angle_from_rotation(2 * np.outer(u, u) - np.eye(3))
    assert angle == pytest.approx(PI, abs=ATOL)
    assert min(np.abs(n - u).max(), np.abs(n + u).max()) < ATOL


def test_axis_angle_matches_scipy_on_random_rotations() -> None:
    rots = Rotation.random(300, random_state=6)
    for r_scipy in rots:
        n, angle = axis_angle_from_rotation(r_scipy.as_matrix())
        rotvec = r_scipy.as_rotvec()
        assert angle == pytest.approx(np.linalg.norm(rotvec), abs=ATOL)
        np.testing.assert_allclose(n * angle, rotvec, atol=1e-11)


def test_axis_angle_flips_negative_angles_to_the_opposite_axis() -> None:
    n, angle = axis_angle_from_rotation(rotation_from_axis_angle([0, 1, 0], -0.7))
    assert angle == pytest.approx(0.7, abs=ATOL)
    np.testing.assert_allclose(n, [0, -1, 0], atol=ATOL)


def test_rotation_angle_matches_trace_formula() -> None:
    for r in _random_rotation_list(7, 100):
        expected = math.acos(np.clip((np.trace(r) - 1) / 2, -1.0, 1.0))
        assert rotation_angle(r) == pytest.approx(expected, abs=1e-7)  # acos is ill-conditioned
        assert rotation_angle(r) == pytest.approx(Rotation.from_matrix(r).magnitude(), abs=ATOL)


def test_rodrigues_rejects_bad_axes_and_angles() -> None:
    with pytest.raises(NormalError, match="got the zero vector"):
        rotation_from_axis_angle([0, 0, 0], 1.0)
    with pytest.raises(NormalError, match="Expected axis to be a unit vector, got norm 2"):
        rotation_from_axis_angle([0, 0, 2], 1.0)
    with pytest.raises(NonFiniteError, match=r"Expected axis to be finite.*NaN"):
        rotation_from_axis_angle([np.nan, 0, 1], 1.0)
    with pytest.raises(ShapeError, match=r"Expected axis as a vector of shape \(3,\).*\(2,\)"):
        rotation_from_axis_angle([0, 1], 1.0)
    with pytest.raises(ValidationError, match="Expected angle to be finite"):
        rotation_from_axis_angle([0, 0, 1], np.nan)
    with pytest.raises(ValidationError, match="finite"):
        rotation_from_axis_angle([0, 0, 1], np.inf)
    # the unit tolerance is a keyword
    r = rotation_from_axis_angle([0, 0, 1.001], 1.0, atol=0.01)
    np.testing.assert_allclose(r, rotation_from_axis_angle([0, 0, 1], 1.0), atol=ATOL)


def test_axis_angle_from_rotation_rejects_non_rotations() -> None:
    with pytest.raises(ValidationError, match=r"det R = -1"):
        axis_angle_from_rotation(np.diag([1.0, 1.0, -1.0]))  # reflection
    with pytest.raises(ValidationError, match="rotation matrix"):
        axis_angle_from_rotation(2 * np.eye(3))
    with pytest.raises(ValidationError, match="rotation matrix"):
        axis_angle_from_rotation(np.ones((3, 3)))
    with pytest.raises(ShapeError, match=r"shape \(3, 3\)"):
        axis_angle_from_rotation(np.eye(4))
    with pytest.raises(NonFiniteError, match="NaN"):
        axis_angle_from_rotation(np.full((3, 3), np.nan))


# ----------------------------------------------------------------------------
# Quaternions
# ----------------------------------------------------------------------------

ONE = np.array([1.0, 0.0, 0.0, 0.0])
I_ = np.array([0.0, 1.0, 0.0, 0.0])
J_ = np.array([0.0, 0.0, 1.0, 0.0])
K_ = np.array([0.0, 0.0, 0.0, 1.0])


def test_hamilton_units() -> None:
    np.testing.assert_array_equal(quaternion_multiply(I_, J_), K_)
    np.testing.assert_array_equal(quaternion_multiply(J_, I_), -K_)
    np.testing.assert_array_equal(quaternion_multiply(J_, K_), I_)
    np.testing.assert_array_equal(quaternion_multiply(K_, I_), J_)
    for u in (I_, J_, K_):
        np.testing.assert_array_equal(quaternion_multiply(u, u), -ONE)
        np.testing.assert_array_equal(quaternion_multiply(ONE, u), u)
        np.testing.assert_array_equal(quaternion_multiply(u, ONE), u)
    # i j k = -1
    np.testing.assert_array_equal(quaternion_multiply(quaternion_multiply(I_, J_), K_), -ONE)


@settings(max_examples=150, deadline=None)
@given(quaternions, quaternions, quaternions)
def test_quaternion_product_is_associative(p, q, r) -> None:
    left = quaternion_multiply(quaternion_multiply(p, q), r)
    right = quaternion_multiply(p, quaternion_multiply(q, r))
    np.testing.assert_allclose(left, right, atol=1e-11)


@settings(max_examples=150, deadline=None)
@given(quaternions, quaternions)
def test_quaternion_norm_is_multiplicative_and_conjugate_reverses(p, q) -> None:
    pq = quaternion_multiply(p, q)
    assert np.linalg.norm(pq) == pytest.approx(
        np.linalg.norm(p) * np.linalg.norm(q), rel=1e-12, abs=1e-12
    )
    np.testing.assert_allclose(
        quaternion_conjugate(pq),
        quaternion_multiply(quaternion_conjugate(q), quaternion_conjugate(p)),
        atol=1e-12,
    )
    # q q* = |q|^2
    np.testing.assert_allclose(
        quaternion_multiply(q, quaternion_conjugate(q)), [q @ q, 0, 0, 0], atol=1e-12
    )


def test_quaternion_product_is_not_commutative_in_general() -> None:
    rng = np.random.default_rng(8)
    p, q = rng.standard_normal((2, 4))
    assert np.abs(quaternion_multiply(p, q) - quaternion_multiply(q, p)).max() > 1e-3
    # the scalar parts agree; the vector parts differ by 2 pv x qv
    diff = quaternion_multiply(p, q) - quaternion_multiply(q, p)
    np.testing.assert_allclose(
        diff, np.concatenate(([0.0], 2 * np.cross(p[1:], q[1:]))), atol=1e-14
    )


def test_quaternion_product_matches_scipy_composition() -> None:
    rng = np.random.default_rng(9)
    for _ in range(100):
        p, q = rng.standard_normal((2, 4))
        p /= np.linalg.norm(p)
        q /= np.linalg.norm(q)
        expected = (
            Rotation.from_quat(_scipy_quat(p)) * Rotation.from_quat(_scipy_quat(q))
        ).as_quat()
        assert _same_quaternion(quaternion_multiply(p, q), _from_scipy_quat(expected)) < ATOL


def test_quaternion_conjugate_and_inverse() -> None:
    np.testing.assert_array_equal(quaternion_conjugate([1, 2, 3, 4]), [1, -2, -3, -4])
    rng = np.random.default_rng(10)
    for q in rng.standard_normal((20, 4)) * 3:
        inv = quaternion_inverse(q)
        np.testing.assert_allclose(quaternion_multiply(q, inv), ONE, atol=1e-14)
        np.testing.assert_allclose(quaternion_multiply(inv, q), ONE, atol=1e-14)
    u = np.array([0.5, 0.5, 0.5, 0.5])
    np.testing.assert_allclose(quaternion_inverse(u), quaternion_conjugate(u), atol=1e-16)
    with pytest.raises(ValidationError, match="non-zero quaternion"):
        quaternion_inverse([0, 0, 0, 0])
    with pytest.raises(ShapeError, match=r"shape \(4,\)"):
        quaternion_conjugate([1, 2, 3])
    with pytest.raises(ShapeError, match=r"Expected p as a vector of shape \(4,\)"):
        quaternion_multiply([1, 2, 3], ONE)
    with pytest.raises(NonFiniteError, match="NaN"):
        quaternion_multiply(ONE, [np.nan, 0, 0, 0])


def test_quaternion_from_axis_angle_formula_and_scipy() -> None:
    rng = np.random.default_rng(11)
    for n, theta in zip(_random_unit_vectors(rng, 50), rng.uniform(-PI, PI, 50), strict=True):
        q = quaternion_from_axis_angle(n, theta)
        np.testing.assert_allclose(q[0], math.cos(theta / 2), atol=1e-15)
        np.testing.assert_allclose(q[1:], math.sin(theta / 2) * n, atol=1e-15)
        expected = _from_scipy_quat(Rotation.from_rotvec(n * theta).as_quat())
        assert _same_quaternion(q, expected) < ATOL
    with pytest.raises(NormalError, match="unit vector"):
        quaternion_from_axis_angle([1, 1, 0], 0.3)


@settings(max_examples=150, deadline=None)
@given(unit_quaternions, st.tuples(*[st.floats(-10, 10)] * 3))
def test_rotating_a_point_by_q_equals_matrix_and_sandwich_product(q, x) -> None:
    x = np.asarray(x)
    by_matrix = rotation_from_quaternion(q) @ x
    sandwich = quaternion_multiply(
        quaternion_multiply(q, np.concatenate(([0.0], x))), quaternion_conjugate(q)
    )
    np.testing.assert_allclose(quaternion_rotate(q, x), by_matrix, atol=1e-12)
    np.testing.assert_allclose(sandwich[1:], by_matrix, atol=1e-12)
    assert abs(sandwich[0]) < 1e-12
    # q and -q are the same rotation
    np.testing.assert_allclose(quaternion_rotate(-q, x), by_matrix, atol=1e-12)
    np.testing.assert_allclose(
        rotation_from_quaternion(-q), rotation_from_quaternion(q), atol=1e-15
    )


def test_rotation_from_quaternion_matches_scipy_and_is_a_homomorphism() -> None:
    rng = np.random.default_rng(12)
    qs = rng.standard_normal((100, 4))
    qs /= np.linalg.norm(qs, axis=1, keepdims=True)
    for p, q in zip(qs[:50], qs[50:], strict=True):
        np.testing.assert_allclose(
            rotation_from_quaternion(p), Rotation.from_quat(_scipy_quat(p)).as_matrix(), atol=ATOL
        )
        np.testing.assert_allclose(
            rotation_from_quaternion(quaternion_multiply(p, q)),
            rotation_from_quaternion(p) @ rotation_from_quaternion(q),
            atol=ATOL,
        )


def test_quaternion_of_axis_angle_and_of_its_matrix_agree() -> None:
    rng = np.random.default_rng(13)
    for n, theta in zip(_random_unit_vectors(rng, 50), rng.uniform(0, PI, 50), strict=True):
        np.testing.assert_allclose(
            rotation_from_quaternion(quaternion_from_axis_angle(n, theta)),
            rotation_from_axis_angle(n, theta),
            atol=ATOL,
        )


def test_quaternion_from_rotation_matches_scipy_on_random_rotations() -> None:
    rots = Rotation.random(300, random_state=14)
    for r in rots:
        q = quaternion_from_rotation(r.as_matrix())
        assert q[0] >= 0.0
        assert abs(np.linalg.norm(q) - 1.0) < 1e-15
        assert _same_quaternion(q, _from_scipy_quat(r.as_quat())) < ATOL


@pytest.mark.parametrize("axis", SPECIAL_AXES)
@pytest.mark.parametrize("theta", SPECIAL_ANGLES)
def test_matrix_quaternion_round_trips_at_special_angles(axis: tuple, theta: float) -> None:
    r = rotation_from_axis_angle(axis, theta)
    q = quaternion_from_rotation(r)
    assert q[0] >= 0.0
    np.testing.assert_allclose(rotation_from_quaternion(q), r, atol=ATOL)
    assert _same_quaternion(q, quaternion_from_axis_angle(axis, theta)) < ATOL
    assert quaternion_angle(q) == pytest.approx(theta, abs=ATOL)


@settings(max_examples=200, deadline=None)
@given(unit_quaternions)
def test_quaternion_matrix_quaternion_round_trip(q) -> None:
    back = quaternion_from_rotation(rotation_from_quaternion(q))
    assert _same_quaternion(back, q) < ATOL
    assert back[0] >= 0.0


def test_round_trips_on_random_rotations() -> None:
    for r in _random_rotation_list(15, 300):
        q = quaternion_from_rotation(r)
        np.testing.assert_allclose(rotation_from_quaternion(q), r, atol=ATOL)
        n, angle = axis_angle_from_rotation(r)
        np.testing.assert_allclose(rotation_from_axis_angle(n, angle), r, atol=ATOL)
        assert _same_quaternion(quaternion_from_axis_angle(n, angle), q) < ATOL
        np.testing.assert_allclose(
            rotation_from_euler_zyz(*euler_zyz_from_rotation(r)), r, atol=ATOL
        )


def test_quaternion_angle_values() -> None:
    assert quaternion_angle(ONE) == 0.0
    assert quaternion_angle(-ONE) == 0.0
    assert quaternion_angle(I_) == pytest.approx(PI, abs=1e-15)
    q = quaternion_from_axis_angle([0, 1, 0], -2.5)
    assert quaternion_angle(q) == pytest.approx(2.5, abs=ATOL)
    assert quaternion_angle(-q) == pytest.approx(2.5, abs=ATOL)
    with pytest.raises(NormalError, match="unit vector"):
        quaternion_angle([2.0, 0, 0, 0])


def test_quaternion_distance_known_values() -> None:
    a = quaternion_from_axis_angle([0, 0, 1], 0.25)
    b = quaternion_from_axis_angle([0, 0, 1], -0.5)
    assert quaternion_distance(a, b) == pytest.approx(0.75, abs=ATOL)
    assert quaternion_distance(a, -b) == pytest.approx(0.75, abs=ATOL)
    # distance wraps: rotations by +3 and -3 about an axis are 2 pi - 6 apart
    c = quaternion_from_axis_angle([1, 0, 0], 3.0)
    d = quaternion_from_axis_angle([1, 0, 0], -3.0)
    assert quaternion_distance(c, d) == pytest.approx(2 * PI - 6.0, abs=ATOL)
    assert quaternion_distance(ONE, I_) == pytest.approx(PI, abs=ATOL)


def test_quaternion_distance_is_a_metric_on_rotations() -> None:
    rng = np.random.default_rng(16)
    qs = random_quaternions(90, rng=rng)
    for a, b, c in zip(qs[:30], qs[30:60], qs[60:], strict=True):
        dab = quaternion_distance(a, b)
        assert 0.0 <= dab <= PI
        assert dab == pytest.approx(quaternion_distance(b, a), abs=ATOL)  # symmetry
        assert dab <= quaternion_distance(a, c) + quaternion_distance(c, b) + 1e-12
        assert quaternion_distance(a, a) < 1e-7
        assert quaternion_distance(a, -a) < 1e-7  # q and -q: the same rotation
        assert dab > 1e-6  # distinct random rotations are apart
        # agrees with the angle of the relative rotation R_a^T R_b, and with SciPy
        rel = rotation_from_quaternion(a).T @ rotation_from_quaternion(b)
        assert dab == pytest.approx(rotation_angle(rel), abs=1e-10)
        ref = (
            Rotation.from_quat(_scipy_quat(a)).inv() * Rotation.from_quat(_scipy_quat(b))
        ).magnitude()
        assert dab == pytest.approx(ref, abs=1e-10)
        # invariant under left multiplication by a rotation
        g = qs[int(rng.integers(90))]
        assert quaternion_distance(
            quaternion_multiply(g, a), quaternion_multiply(g, b)
        ) == pytest.approx(dab, abs=1e-10)


def test_quaternion_distance_is_zero_only_for_the_same_rotation() -> None:
    a = quaternion_from_axis_angle([0, 1, 0], 1.0)
    assert quaternion_distance(a, a) == 0.0
    assert quaternion_distance(a, -a) == 0.0
    b = quaternion_from_axis_angle([0, 1, 0], 1.0 + 1e-6)
    assert quaternion_distance(a, b) == pytest.approx(1e-6, rel=1e-6)


def test_quaternion_distance_rejects_non_unit_input() -> None:
    with pytest.raises(NormalError, match="Expected p to be a unit vector"):
        quaternion_distance([2, 0, 0, 0], ONE)
    with pytest.raises(NormalError, match="Expected q to be a unit vector"):
        quaternion_distance(ONE, [0, 0, 0, 0])


def test_quaternion_functions_reject_bad_unit_quaternions() -> None:
    with pytest.raises(NormalError, match="got norm 2"):
        rotation_from_quaternion([2, 0, 0, 0])
    with pytest.raises(NormalError, match="got norm 2"):
        quaternion_rotate([0, 2, 0, 0], [1, 0, 0])
    with pytest.raises(ShapeError, match=r"Expected point as a vector of shape \(3,\)"):
        quaternion_rotate(ONE, [1, 0])
    with pytest.raises(NonFiniteError, match="NaN"):
        rotation_from_quaternion([np.nan, 0, 0, 1])


def test_quaternion_from_axis_angle_rejects_non_finite_angles() -> None:
    for bad in (np.nan, np.inf, -np.inf):
        with pytest.raises(ValidationError, match="Expected angle to be finite"):
            quaternion_from_axis_angle([0, 0, 1], bad)


def test_differential_rotation_rejects_nan_step() -> None:
    with pytest.raises(ValidationError, match="finite"):
        differential_rotation([0, 0, 1], np.nan)


# ----------------------------------------------------------------------------
# ZYZ Euler angles
# ----------------------------------------------------------------------------


def _rz(a: float) -> np.ndarray:
    return rotation_from_axis_angle([0, 0, 1], a)


def _ry(b: float) -> np.ndarray:
    return rotation_from_axis_angle([0, 1, 0], b)


def test_euler_zyz_is_the_product_of_elementary_rotations() -> None:
    rng = np.random.default_rng(17)
    for a, b, g in rng.uniform(-2 * PI, 2 * PI, (100, 3)):
        expected = _rz(a) @ _ry(b) @ _rz(g)
        np.testing.assert_allclose(rotation_from_euler_zyz(a, b, g), expected, atol=ATOL)
        np.testing.assert_allclose(
            rotation_from_euler_zyz(a, b, g),
            Rotation.from_euler("ZYZ", [a, b, g]).as_matrix(),
            atol=ATOL,
        )


def test_euler_zyz_matches_scipy_extraction_on_random_rotations() -> None:
    for r in Rotation.random(300, random_state=18):
        a, b, g = euler_zyz_from_rotation(r.as_matrix())
        ref = r.as_euler("ZYZ")
        assert b == pytest.approx(ref[1], abs=1e-10)
        # compare angles modulo 2 pi (SciPy's range is [-pi, pi])
        assert abs(math.remainder(a - ref[0], 2 * PI)) < 1e-9
        assert abs(math.remainder(g - ref[2], 2 * PI)) < 1e-9


@settings(max_examples=200, deadline=None)
@given(angles, angles, angles)
def test_euler_output_ranges_and_matrix_round_trip(a, b, g) -> None:
    r = rotation_from_euler_zyz(a, b, g)
    alpha, beta, gamma = euler_zyz_from_rotation(r)
    assert 0.0 <= beta <= PI
    assert -PI < alpha <= PI
    assert -PI < gamma <= PI
    np.testing.assert_allclose(rotation_from_euler_zyz(alpha, beta, gamma), r, atol=ATOL)


def test_euler_angles_recovered_in_the_regular_range() -> None:
    rng = np.random.default_rng(19)
    for a, b, g in zip(
        rng.uniform(-PI, PI, 200),
        rng.uniform(0.01, PI - 0.01, 200),
        rng.uniform(-PI, PI, 200),
        strict=True,
    ):
        alpha, beta, gamma = euler_zyz_from_rotation(rotation_from_euler_zyz(a, b, g))
        assert (alpha, beta, gamma) == pytest.approx((a, b, g), abs=1e-11)


def test_euler_negative_beta_maps_to_the_equivalent_positive_triple() -> None:
    # (a, -b, g) is the same rotation as (a + pi, b, g + pi)
    alpha, beta, gamma = euler_zyz_from_rotation(rotation_from_euler_zyz(0.3, -1.0, 0.2))
    assert beta == pytest.approx(1.0, abs=ATOL)
    assert alpha == pytest.approx(0.3 - PI, abs=ATOL)
    assert gamma == pytest.approx(0.2 - PI, abs=ATOL)


SINGULAR_BETAS = [0.0, 1e-9, 1e-12, PI - 1e-9, PI - 1e-12, PI]


@pytest.mark.parametrize("beta", SINGULAR_BETAS)
@pytest.mark.parametrize(("alpha", "gamma"), [(0.3, 0.5), (0.3, 2.5), (-2.9, 1.7), (PI, -PI)])
def test_euler_round_trip_near_gimbal_lock(beta: float, alpha: float, gamma: float) -> None:
    r = rotation_from_euler_zyz(alpha, beta, gamma)
    a, b, g = euler_zyz_from_rotation(r)
    assert 0.0 <= b <= PI
    assert -PI < a <= PI
    assert -PI < g <= PI
    # matrix -> Euler -> matrix is well conditioned everywhere
    np.testing.assert_allclose(rotation_from_euler_zyz(a, b, g), r, atol=ATOL)
    assert b == pytest.approx(beta, abs=1e-9)
    # the determined combination is recovered accurately
    if beta < PI / 2:
        assert abs(math.remainder((a + g) - (alpha + gamma), 2 * PI)) < 1e-11
    else:
        assert abs(math.remainder((a - g) - (alpha - gamma), 2 * PI)) < 1e-11


@pytest.mark.parametrize("beta", [1e-9, PI - 1e-9, 1e-6, PI - 1e-6])
def test_euler_near_singular_recovers_all_angles_from_exact_matrix(beta: float) -> None:
    # built by the formula, the small entries carry relative precision, so
    # even the individual angles come back (the singular-case handling must
    # not snap them to the alpha = +/- gamma convention)
    a, b, g = euler_zyz_from_rotation(rotation_from_euler_zyz(0.3, beta, -1.1))
    assert b == pytest.approx(beta, abs=1e-12)
    assert a == pytest.approx(0.3, abs=1e-6)
    assert g == pytest.approx(-1.1, abs=1e-6)


@pytest.mark.parametrize("beta", [0.0, PI])
@pytest.mark.parametrize("axis", SPECIAL_AXES)
def test_euler_of_singular_rotations_built_other_ways(beta: float, axis: tuple) -> None:
    # rotations with sin(beta) = 0 that do not come from the Euler formula
    # (e.g. through a quaternion, with round-off in the "zero" entries)
    r = _rz(0.7) @ _ry(beta) @ rotation_from_quaternion(quaternion_from_axis_angle([0, 0, 1], -1.9))
    a, b, g = euler_zyz_from_rotation(r)
    np.testing.assert_allclose(rotation_from_euler_zyz(a, b, g), r, atol=ATOL)
    assert b == pytest.approx(beta, abs=1e-7)
    r2 = rotation_from_axis_angle(axis, 2.0)
    np.testing.assert_allclose(rotation_from_euler_zyz(*euler_zyz_from_rotation(r2)), r2, atol=ATOL)


def test_euler_exact_special_matrices() -> None:
    for r in (
        np.eye(3),
        np.diag([-1.0, -1.0, 1.0]),
        np.diag([1.0, -1.0, -1.0]),
        np.diag([-1.0, 1.0, -1.0]),
    ):
        a, b, g = euler_zyz_from_rotation(r)
        assert 0.0 <= b <= PI
        np.testing.assert_allclose(rotation_from_euler_zyz(a, b, g), r, atol=ATOL)
    assert euler_zyz_from_rotation(np.eye(3))[1] == 0.0
    assert euler_zyz_from_rotation(np.diag([1.0, -1.0, -1.0]))[1] == pytest.approx(PI, abs=ATOL)


def test_euler_documented_beta_zero_convention_holds_for_its_docstring_example() -> None:
    a, b, g = euler_zyz_from_rotation(rotation_from_euler_zyz(0.3, 0.0, 0.5))
    assert (a, b, g) == pytest.approx((0.4, 0.0, 0.4), abs=ATOL)


@pytest.mark.parametrize("gamma", [0.5, 2.5, -2.5, -0.5, PI, 3.0])
def test_euler_beta_zero_convention_alpha_equals_gamma(gamma: float) -> None:
    # at beta = 0 only alpha + gamma is determined; the documented choice is alpha = gamma
    for r in (
        rotation_from_euler_zyz(0.3, 0.0, gamma),
        rotation_from_axis_angle([0, 0, 1], 0.3 + gamma),
    ):
        a, b, g = euler_zyz_from_rotation(r)
        assert b == 0.0
        assert math.copysign(1.0, b) == 1.0  # not -0.0
        assert a == pytest.approx(g, abs=1e-12)
        assert abs(math.remainder(a + g - (0.3 + gamma), 2 * PI)) < 1e-12


@pytest.mark.parametrize("delta", [0.0, 0.5, 2.5, -2.5, PI])
def test_euler_beta_pi_convention_alpha_equals_minus_gamma(delta: float) -> None:
    # at beta = pi only alpha - gamma is determined; the documented choice is alpha = -gamma.
    # rot(z, delta) diag(-1, 1, -1) = rot(z, delta) rot(y, pi) has exact zeros
    r = rotation_from_axis_angle([0, 0, 1], delta) @ np.diag([-1.0, 1.0, -1.0])
    a, b, g = euler_zyz_from_rotation(r)
    assert b == pytest.approx(PI, abs=1e-15)
    assert abs(math.remainder(a + g, 2 * PI)) < 1e-12
    assert abs(math.remainder(a - g - delta, 2 * PI)) < 1e-12
    np.testing.assert_allclose(rotation_from_euler_zyz(a, b, g), r, atol=ATOL)
    a, b, g = euler_zyz_from_rotation(np.diag([1.0, -1.0, -1.0]))  # half turn about x
    assert abs(math.remainder(a + g, 2 * PI)) < 1e-12


def test_euler_rejects_bad_input() -> None:
    with pytest.raises(NonFiniteError, match="Expected alpha to be finite"):
        rotation_from_euler_zyz(np.nan, 0.0, 0.0)
    with pytest.raises(ValidationError, match=r"det R = -1"):
        euler_zyz_from_rotation(np.diag([-1.0, 1.0, 1.0]))
    with pytest.raises(ShapeError, match=r"shape \(3, 3\)"):
        euler_zyz_from_rotation(np.eye(2))


# ----------------------------------------------------------------------------
# Random rotations
# ----------------------------------------------------------------------------


def test_random_rotations_are_proper_rotations() -> None:
    rs = random_rotations(500, rng=20)
    assert rs.shape == (500, 3, 3)
    assert rs.dtype == np.float64
    np.testing.assert_allclose(
        np.einsum("nji,njk->nik", rs, rs), np.broadcast_to(np.eye(3), rs.shape), atol=1e-14
    )
    np.testing.assert_allclose(np.linalg.det(rs), 1.0, atol=1e-14)


def test_random_rotations_agree_with_random_quaternions() -> None:
    qs = random_quaternions(50, rng=21)
    rs = random_rotations(50, rng=21)
    assert np.all(qs[:, 0] >= 0.0)
    np.testing.assert_allclose(np.linalg.norm(qs, axis=1), 1.0, atol=1e-15)
    for q, r in zip(qs, rs, strict=True):
        np.testing.assert_allclose(rotation_from_quaternion(q), r, atol=1e-15)


def test_random_rotations_are_reproducible_by_seed_and_generator() -> None:
    np.testing.assert_array_equal(random_rotations(5, rng=3), random_rotations(5, rng=3))
    np.testing.assert_array_equal(
        random_rotations(5, rng=np.random.default_rng(3)), random_rotations(5, rng=3)
    )
    assert np.abs(random_rotations(5, rng=3) - random_rotations(5, rng=4)).max() > 0.1
    gen = np.random.default_rng(5)
    first, second = random_rotations(3, rng=gen), random_rotations(3, rng=gen)
    assert np.abs(first - second).max() > 0.1  # the generator advances
    assert random_rotations(0, rng=1).shape == (0, 3, 3)


def test_random_rotation_angles_have_the_haar_density() -> None:
    # For uniform rotations the angle t has density (1 - cos t) / pi on [0, pi],
    # CDF (t - sin t) / pi and mean pi/2 + 2/pi.
    rs = random_rotations(20000, rng=22)
    t = np.arccos(np.clip((np.trace(rs, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0))
    for r, angle in zip(rs[:200], t[:200], strict=True):
        assert rotation_angle(r) == pytest.approx(angle, abs=1e-7)
    assert float(t.mean()) == pytest.approx(PI / 2 + 2 / PI, abs=0.02)
    result = stats.kstest(t, lambda x: (x - np.sin(x)) / PI)
    assert result.pvalue > 1e-3
    # a wrong sampler (uniform angle about a uniform axis) fails the same test
    wrong = np.random.default_rng(22).uniform(0, PI, 20000)
    assert stats.kstest(wrong, lambda x: (x - np.sin(x)) / PI).pvalue < 1e-6


def test_random_rotation_axes_are_isotropic() -> None:
    rs = random_rotations(20000, rng=23)
    # each column of a Haar rotation is uniform on the sphere: mean 0, E[x x^T] = I/3
    cols = rs[:, :, 0]
    np.testing.assert_allclose(cols.mean(axis=0), 0.0, atol=0.02)
    np.testing.assert_allclose(cols.T @ cols / len(cols), np.eye(3) / 3, atol=0.02)
    # uniform on the sphere: z-coordinate uniform on [-1, 1]
    assert stats.kstest(cols[:, 2], "uniform", args=(-1, 2)).pvalue > 1e-3


def test_random_rotations_reject_bad_counts() -> None:
    for bad in (-1, 2.5, True):
        with pytest.raises(ValidationError, match="Expected n to be a non-negative integer"):
            random_rotations(bad, rng=0)
    with pytest.raises(ValidationError, match="non-negative integer"):
        random_quaternions(-3)


# ----------------------------------------------------------------------------
# Homogeneous transforms
# ----------------------------------------------------------------------------


def _random_transforms(seed: int, n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [transform(r, rng.uniform(-5, 5, 3)) for r in random_rotations(n, rng=rng)]


def test_transform_structure() -> None:
    r = rotation_from_axis_angle([0, 0, 1], 0.3)
    t = transform(r, [1, 2, 3])
    np.testing.assert_array_equal(t[:3, :3], r)
    np.testing.assert_array_equal(t[:3, 3], [1, 2, 3])
    np.testing.assert_array_equal(t[3], [0, 0, 0, 1])
    r2, d2 = transform_parts(t)
    np.testing.assert_array_equal(r2, r)
    np.testing.assert_array_equal(d2, [1, 2, 3])
    d2[0] = 99.0  # a copy, not a view
    assert t[0, 3] == 1.0


def test_invert_transform_matches_numpy_inverse() -> None:
    for t in _random_transforms(24, 50):
        inv = invert_transform(t)
        np.testing.assert_allclose(inv, np.linalg.inv(t), atol=ATOL)
        np.testing.assert_allclose(inv @ t, np.eye(4), atol=ATOL)
        np.testing.assert_allclose(invert_transform(inv), t, atol=ATOL)


def test_compose_transforms_matches_matrix_product_and_point_maps() -> None:
    rng = np.random.default_rng(25)
    ts = _random_transforms(26, 40)
    for t2, t1 in zip(ts[:20], ts[20:], strict=True):
        c = compose_transforms(t2, t1)
        np.testing.assert_allclose(c, t2 @ t1, atol=ATOL)
        p = rng.standard_normal(3)
        np.testing.assert_allclose(
            transform_point(c, p), transform_point(t2, transform_point(t1, p)), atol=ATOL
        )
        np.testing.assert_allclose(transform_point(t1, p), (t1 @ np.append(p, 1.0))[:3], atol=ATOL)
        np.testing.assert_allclose(
            compose_transforms(t1, invert_transform(t1)), np.eye(4), atol=ATOL
        )


def test_compose_order_is_t1_first() -> None:
    shift = transform(np.eye(3), [1, 0, 0])
    turn = transform(rotation_from_axis_angle([0, 0, 1], PI / 2), [0, 0, 0])
    # shift first, then turn: origin -> (1, 0, 0) -> (0, 1, 0)
    np.testing.assert_allclose(
        transform_point(compose_transforms(turn, shift), [0, 0, 0]), [0, 1, 0], atol=ATOL
    )
    np.testing.assert_allclose(
        transform_point(compose_transforms(shift, turn), [0, 0, 0]), [1, 0, 0], atol=ATOL
    )


def test_transform_rejects_bad_input() -> None:
    with pytest.raises(ValidationError, match=r"det R = -1"):
        transform(np.diag([1.0, 1.0, -1.0]), [0, 0, 0])
    with pytest.raises(ShapeError, match=r"Expected translation as a vector of shape \(3,\)"):
        transform(np.eye(3), [0, 0])
    with pytest.raises(NonFiniteError, match="translation to be finite"):
        transform(np.eye(3), [0, np.nan, 0])
    bad_row = np.eye(4)
    bad_row[3, 2] = 1.0
    with pytest.raises(ValidationError, match=r"last row \(0, 0, 0, 1\)"):
        transform_parts(bad_row)
    with pytest.raises(ValidationError, match=r"last row"):
        invert_transform(bad_row)
    with pytest.raises(ShapeError, match=r"Expected transform as an array of shape \(4, 4\)"):
        invert_transform(np.eye(3))
    scaled = np.eye(4)
    scaled[:3, :3] *= 2.0
    with pytest.raises(ValidationError, match="transform rotation block to be a rotation matrix"):
        compose_transforms(scaled, np.eye(4))
    with pytest.raises(ShapeError, match=r"Expected point as a vector of shape \(3,\)"):
        transform_point(np.eye(4), [1, 2])


def test_errors_are_catchable_as_builtin_and_package_errors() -> None:
    with pytest.raises(ValueError, match="rotation matrix"):
        quaternion_from_rotation(np.zeros((3, 3)))
    with pytest.raises(MechmanipError, match="unit vector"):
        rotation_from_axis_angle([1, 1, 1], 0.1)
