"""The Lie-group operations of mechmanip.se3 against high-precision references."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from mechmanip.errors import NonFiniteError, ShapeError, ValidationError
from mechmanip.rotation import (
    invert_transform,
    random_rotations,
    rotation_from_axis_angle,
    transform,
)
from mechmanip.screws import Twist, Wrench, screw_from_displacement
from mechmanip.se3 import (
    ad,
    adjoint,
    project_to_se3,
    project_to_so3,
    rotation_from_rotation_vector,
    rotation_vector_from_rotation,
    screw_interpolation,
    transform_from_twist,
    transform_twists,
    transform_wrenches,
    twist_from_transform,
    twist_hat,
    twist_vee,
)

PI = math.pi
SINGULAR = (0.0, 1e-12, 1e-6, 0.1249, 0.1251, 1.0, PI - 1e-9, PI)


def _hat_mp(xi: np.ndarray) -> mpmath.matrix:
    w, v = xi[:3], xi[3:]
    return mpmath.matrix(
        [
            [0, -w[2], w[1], v[0]],
            [w[2], 0, -w[0], v[1]],
            [-w[1], w[0], 0, v[2]],
            [0, 0, 0, 0],
        ]
    )


def _expm_reference(xi: np.ndarray) -> np.ndarray:
    with mpmath.workdps(50):
        m = mpmath.expm(_hat_mp([mpmath.mpf(float(x)) for x in xi]))
        return np.array([[float(m[i, j]) for j in range(4)] for i in range(4)])


def _axes(n: int, seed: int) -> np.ndarray:
    v = np.random.default_rng(seed).standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


@pytest.mark.parametrize("angle", SINGULAR)
def test_exponential_matches_the_high_precision_matrix_exponential(angle: float) -> None:
    for n, v in zip(_axes(5, 1), np.random.default_rng(2).standard_normal((5, 3)), strict=True):
        xi = np.concatenate((angle * n, v))
        np.testing.assert_allclose(
            transform_from_twist(xi), _expm_reference(xi), rtol=0, atol=2e-15
        )


@pytest.mark.parametrize("angle", SINGULAR)
def test_rotation_vectors_in_and_out_at_the_singular_angles(angle: float) -> None:
    for n in _axes(5, 3):
        r = rotation_from_rotation_vector(angle * n)
        ref = _expm_reference(np.concatenate((angle * n, np.zeros(3))))[:3, :3]
        np.testing.assert_allclose(r, ref, rtol=0, atol=2e-15)
        back = rotation_vector_from_rotation(ref)
        if angle < PI - 1e-6:
            np.testing.assert_allclose(back, angle * n, rtol=0, atol=1e-15 * max(1.0, angle))
        else:  # at pi the rotation vector is +-pi n; the rotation is what must agree
            assert abs(np.linalg.norm(back) - angle) < 1e-15
            assert min(np.abs(back - angle * n).max(), np.abs(back + angle * n).max()) < 2e-8
        np.testing.assert_allclose(rotation_from_rotation_vector(back), ref, rtol=0, atol=1e-15)
        scipy = Rotation.from_rotvec(angle * n).as_matrix()
        np.testing.assert_allclose(r, scipy, rtol=0, atol=1e-15)


def test_tiny_rotation_vectors_keep_their_relative_accuracy() -> None:
    v = np.array([3e-13, -4e-13, 1.2e-12])
    r = rotation_from_rotation_vector(v)
    np.testing.assert_allclose(rotation_vector_from_rotation(r), v, rtol=1e-3)
    # the off-diagonal entries are the vector itself to first order
    np.testing.assert_allclose([r[2, 1], r[0, 2], r[1, 0]], v, rtol=1e-12)
    assert np.array_equal(rotation_vector_from_rotation(np.eye(3)), np.zeros(3))


@pytest.mark.parametrize("angle", SINGULAR)
def test_log_inverts_the_exponential_and_agrees_with_chasles(angle: float) -> None:
    rng = np.random.default_rng(4)
    for n, v in zip(_axes(5, 5), rng.standard_normal((5, 3)), strict=True):
        xi = np.concatenate((angle * n, v))
        t = _expm_reference(xi)
        log = twist_from_transform(t)
        np.testing.assert_allclose(transform_from_twist(log), t, rtol=0, atol=1e-14)
        if angle < PI - 1e-6:
            np.testing.assert_allclose(log, xi, rtol=0, atol=1e-13)
        if angle > 1e-9:  # screw_from_displacement calls smaller angles pure translations
            chasles = screw_from_displacement(t).twist_coordinates()
            np.testing.assert_allclose(log, chasles, rtol=0, atol=1e-12)


def test_pure_translations_and_the_identity() -> None:
    np.testing.assert_array_equal(
        transform_from_twist([0, 0, 0, 1, 2, 3]), transform(np.eye(3), [1, 2, 3])
    )
    np.testing.assert_array_equal(transform_from_twist(np.zeros(6)), np.eye(4))
    np.testing.assert_array_equal(twist_from_transform(np.eye(4)), np.zeros(6))
    np.testing.assert_allclose(transform_from_twist([0, 0, 1, 1, 0, 0], 0.0), np.eye(4))


@pytest.mark.parametrize("scale", [1e-12, 1.0, 1e6, 1e12])
def test_exp_and_log_are_scale_covariant_in_the_translation(scale: float) -> None:
    rng = np.random.default_rng(6)
    w = 2.0 * _axes(200, 7)
    v = scale * rng.standard_normal((200, 3))
    xi = np.concatenate((w, v), axis=1)
    t = transform_from_twist(xi)
    back = twist_from_transform(t)
    np.testing.assert_allclose(back[:, :3], w, rtol=0, atol=1e-14)
    err = np.abs(back[:, 3:] - v).max(axis=1) / np.linalg.norm(v, axis=1)
    assert err.max() < 1e-14


def test_stacks_agree_with_single_items() -> None:
    rng = np.random.default_rng(8)
    xi = np.concatenate((rng.uniform(-2, 2, (300, 3)), rng.standard_normal((300, 3))), axis=1)
    theta = rng.uniform(-1, 1, 300)
    t = transform_from_twist(xi, theta)
    assert t.shape == (300, 4, 4)
    log = twist_from_transform(t)
    for i in range(0, 300, 7):
        np.testing.assert_allclose(t[i], transform_from_twist(xi[i], theta[i]), rtol=0, atol=1e-15)
        np.testing.assert_allclose(log[i], twist_from_transform(t[i]), rtol=0, atol=1e-15)
    grid = transform_from_twist(xi[:4], theta[:3, None])  # broadcasting (3, 1) with (4, 6)
    assert grid.shape == (3, 4, 4, 4)


def test_hat_vee_adjoint_and_ad() -> None:
    rng = np.random.default_rng(9)
    x, y = rng.standard_normal((2, 6))
    np.testing.assert_array_equal(twist_vee(twist_hat(x)), x)
    tr = transform(random_rotations(1, rng=1)[0], 1e6 * rng.standard_normal(3))
    # Ad_T xi is the hat of T hat(xi) T^-1, and what Twist.transformed and Wrench.transformed do
    left = twist_hat(adjoint(tr) @ x)
    right = tr @ twist_hat(x) @ invert_transform(tr)
    np.testing.assert_allclose(left, right, rtol=0, atol=1e-9 * np.abs(right).max())
    np.testing.assert_allclose(
        adjoint(tr) @ x, Twist.from_vector(x).transformed(tr).vector, rtol=1e-12
    )
    np.testing.assert_allclose(
        transform_wrenches(tr, y), Wrench.from_vector(y).transformed(tr).vector, rtol=1e-12
    )
    # power is invariant
    p0 = x[:3] @ y[3:] + x[3:] @ y[:3]
    tx, ty = transform_twists(tr, x), transform_wrenches(tr, y)
    assert abs(tx[:3] @ ty[3:] + tx[3:] @ ty[:3] - p0) < 1e-12 * np.abs(tx).max() * np.abs(ty).max()
    # ad x y is the bracket
    hx, hy = twist_hat(x), twist_hat(y)
    np.testing.assert_allclose(twist_hat(ad(x) @ y), hx @ hy - hy @ hx, rtol=0, atol=1e-14)
    # d/dt Ad_exp(t x) at t = 0 is ad_x
    h = 1e-6
    deriv = (adjoint(transform_from_twist(x, h)) - adjoint(transform_from_twist(x, -h))) / (2 * h)
    np.testing.assert_allclose(deriv, ad(x), rtol=0, atol=1e-8)
    assert adjoint(np.stack([tr] * 5)).shape == (5, 6, 6)
    assert ad(np.zeros((2, 3, 6))).shape == (2, 3, 6, 6)
    with pytest.raises(ValidationError, match="skew-symmetric"):
        twist_vee(np.eye(4))
    with pytest.raises(ShapeError):
        twist_vee(np.eye(3))
    with pytest.raises(NonFiniteError):
        twist_hat([0, 0, np.nan, 0, 0, 0])


def test_screw_interpolation() -> None:
    rng = np.random.default_rng(10)
    t0 = transform(random_rotations(1, rng=2)[0], rng.standard_normal(3))
    t1 = transform(random_rotations(1, rng=3)[0], rng.standard_normal(3))
    np.testing.assert_allclose(screw_interpolation(t0, t1, 0.0), t0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(screw_interpolation(t0, t1, 1.0), t1, rtol=0, atol=1e-14)
    half = screw_interpolation(t0, t1, 0.5)
    # the half step, repeated, is the whole step
    step = invert_transform(t0) @ half
    np.testing.assert_allclose(t0 @ step @ step, t1, rtol=0, atol=1e-14)
    path = screw_interpolation(t0, t1, np.linspace(0, 1, 11))
    assert path.shape == (11, 4, 4)
    # a tiny motion interpolates without 0/0
    tiny = transform(rotation_from_axis_angle([0, 0, 1], 1e-12), [1e-12, 0, 0])
    mid = screw_interpolation(np.eye(4), tiny, 0.5)
    np.testing.assert_allclose(mid[:3, 3], [5e-13, 0, 0], rtol=1e-9, atol=1e-24)
    assert abs(mid[1, 0] - 5e-13) < 1e-24


def test_projection_onto_so3_and_se3() -> None:
    rng = np.random.default_rng(12)
    r = random_rotations(100, rng=4)
    noisy = r.astype(np.float32)
    fixed = project_to_so3(noisy)
    gram = np.einsum("nki,nkj->nij", fixed, fixed) - np.eye(3)
    assert np.abs(gram).max() < 4e-15
    np.testing.assert_allclose(np.linalg.det(fixed), 1.0, rtol=0, atol=4e-15)
    assert np.abs(fixed - r).max() < 1e-6
    np.testing.assert_allclose(project_to_so3(r), r, rtol=0, atol=1e-15)  # idempotent on SO(3)
    # nearest: no other rotation nearby is closer in the Frobenius norm
    m = r[0] + 0.1 * rng.standard_normal((3, 3))
    p = project_to_so3(m)
    for _ in range(50):
        other = rotation_from_rotation_vector(0.05 * rng.standard_normal(3)) @ p
        assert np.linalg.norm(m - other) >= np.linalg.norm(m - p) - 1e-15
    # a reflection projects to a rotation (det +1)
    assert np.linalg.det(project_to_so3(np.diag([1.0, 1.0, -1.0]))) > 0.0
    with pytest.raises(ValidationError, match="rank"):
        project_to_so3(np.zeros((3, 3)))
    t = np.eye(4, dtype=np.float32)
    t[:3, :3] = noisy[0]
    t[:3, 3] = (1e6, 2.0, 3.0)
    t[3, 1] = 1e-7
    fixed_t = project_to_se3(t)
    assert np.array_equal(fixed_t[3], [0.0, 0.0, 0.0, 1.0])
    assert fixed_t[0, 3] == 1e6
    invert_transform(fixed_t)  # accepted by the checked functions


def test_poses_have_one_form_in_and_out() -> None:
    from mechmanip.se3 import pose_from_transform, transform_from_pose

    rng = np.random.default_rng(30)
    v = _axes(1000, 31) * rng.uniform(0, PI - 1e-6, 1000)[:, None]
    poses = np.concatenate((1e6 + rng.standard_normal((1000, 3)), v), axis=1)
    t = transform_from_pose(poses)
    np.testing.assert_allclose(pose_from_transform(t), poses, rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        t[:, :3, :3], Rotation.from_rotvec(v).as_matrix(), rtol=0, atol=1e-15
    )
    # the simulator's reading of a pose is the same transform
    for i in range(0, 1000, 100):
        angle = np.linalg.norm(v[i])
        np.testing.assert_allclose(
            t[i, :3, :3], rotation_from_axis_angle(v[i] / angle, angle), atol=1e-15
        )
    np.testing.assert_array_equal(transform_from_pose(np.zeros(6)), np.eye(4))
    with pytest.raises(ShapeError):
        transform_from_pose([0, 0, 0, 1, 2])
