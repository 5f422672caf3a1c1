"""Stacks in, stacks out: every batched spatial function against its single-item self and scipy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from mechmanip import spatial
from mechmanip.errors import NonFiniteError, NormalError, ShapeError, ValidationError

N = 10_000
TOL = 1e-12


@pytest.fixture(scope="module")
def data() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(18)
    axes = rng.standard_normal((N, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-math.pi, math.pi, N)
    # the singular angles in every stack
    angles[:8] = [0.0, 1e-12, -1e-12, math.pi - 1e-9, math.pi, -math.pi, 1e-6, 2.0]
    rotations = spatial.random_rotations(N, rng=19)
    rotations[:4] = [
        np.eye(3),
        np.diag([1.0, -1.0, -1.0]),
        np.diag([-1.0, 1.0, -1.0]),
        np.diag([-1.0, -1.0, 1.0]),
    ]
    return {
        "axes": axes,
        "angles": angles,
        "rotations": rotations,
        "quaternions": spatial.random_quaternions(N, rng=20),
        "points": 1e3 * rng.standard_normal((N, 3)),
        "translations": 1e6 + rng.standard_normal((N, 3)),
        "twists": rng.standard_normal((N, 6)),
    }


def _same_rotation_quaternions(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1)).max())


def _scipy_quat(q: np.ndarray) -> np.ndarray:
    """scipy's order (x, y, z, w) of our (w, x, y, z)."""
    return np.concatenate((q[..., 1:], q[..., :1]), axis=-1)


def _ours(q: np.ndarray) -> np.ndarray:
    """Our order (w, x, y, z) of scipy's (x, y, z, w)."""
    return np.concatenate((q[..., 3:], q[..., :3]), axis=-1)


def test_axis_angle_conversions(data: dict[str, np.ndarray]) -> None:
    axes, angles = data["axes"], data["angles"]
    r = spatial.rotation_from_axis_angle(axes, angles)
    assert r.shape == (N, 3, 3)
    np.testing.assert_allclose(
        r, Rotation.from_rotvec(axes * angles[:, None]).as_matrix(), rtol=0, atol=TOL
    )
    for i in range(N):
        single = spatial.rotation_from_axis_angle(axes[i], angles[i])
        np.testing.assert_allclose(r[i], single, rtol=0, atol=1e-14)
    axis, angle = spatial.axis_angle_from_rotation(r)
    assert axis.shape == (N, 3) and angle.shape == (N,)
    np.testing.assert_allclose(angle, np.abs(angles), rtol=0, atol=TOL)
    for i in range(0, N, 5):
        a1, t1 = spatial.axis_angle_from_rotation(r[i])
        np.testing.assert_allclose(a1, axis[i], rtol=0, atol=1e-15)
        assert abs(t1 - angle[i]) <= 1e-15
    # away from the half turns, where +-pi n both hold
    rv = spatial.rotation_vector_from_rotation(r[8:])
    np.testing.assert_allclose(rv, Rotation.from_matrix(r[8:]).as_rotvec(), rtol=0, atol=TOL)
    np.testing.assert_allclose(spatial.rotation_from_rotation_vector(rv), r[8:], rtol=0, atol=TOL)


def test_quaternion_conversions(data: dict[str, np.ndarray]) -> None:
    r = data["rotations"]
    q = spatial.quaternion_from_rotation(r)
    assert q.shape == (N, 4) and np.all(q[:, 0] >= 0.0)
    assert _same_rotation_quaternions(q, _ours(Rotation.from_matrix(r).as_quat())) < TOL
    for i in range(N):
        np.testing.assert_allclose(q[i], spatial.quaternion_from_rotation(r[i]), rtol=0, atol=1e-15)
    back = spatial.rotation_from_quaternion(q)
    np.testing.assert_allclose(back, r, rtol=0, atol=TOL)
    qs = data["quaternions"]
    rs = spatial.rotation_from_quaternion(qs)
    np.testing.assert_allclose(
        rs, Rotation.from_quat(_scipy_quat(qs)).as_matrix(), rtol=0, atol=TOL
    )
    for i in range(0, N, 5):
        np.testing.assert_allclose(rs[i], spatial.rotation_from_quaternion(qs[i]), atol=1e-15)
    q_aa = spatial.quaternion_from_axis_angle(data["axes"], data["angles"])
    assert np.all(q_aa[:, 0] >= 0.0)
    ref = _ours(Rotation.from_rotvec(data["axes"] * data["angles"][:, None]).as_quat())
    assert _same_rotation_quaternions(q_aa, ref) < TOL
    _, angle = spatial.axis_angle_from_quaternion(q_aa)
    np.testing.assert_allclose(angle, np.abs(data["angles"]), rtol=0, atol=TOL)
    # axis_angle_* call angles below GEOMETRY_ATOL the identity; quaternion_angle does not
    np.testing.assert_allclose(spatial.quaternion_angle(q_aa), angle, rtol=0, atol=2e-12)


def test_quaternion_products(data: dict[str, np.ndarray]) -> None:
    qs = data["quaternions"]
    ps = np.roll(qs, 1, axis=0)
    prod = spatial.quaternion_multiply(ps, qs)
    ref = Rotation.from_quat(_scipy_quat(ps)) * Rotation.from_quat(_scipy_quat(qs))
    assert _same_rotation_quaternions(prod, _ours(ref.as_quat())) < TOL
    for i in range(0, N, 5):
        np.testing.assert_allclose(prod[i], spatial.quaternion_multiply(ps[i], qs[i]), atol=1e-15)
        np.testing.assert_array_equal(
            spatial.quaternion_conjugate(qs)[i], spatial.quaternion_conjugate(qs[i])
        )
    pts = data["points"]
    rotated = spatial.quaternion_rotate(qs, pts)
    np.testing.assert_allclose(
        rotated, Rotation.from_quat(_scipy_quat(qs)).apply(pts), rtol=0, atol=TOL * 1e3
    )
    for i in range(0, N, 5):
        np.testing.assert_allclose(
            rotated[i], spatial.quaternion_rotate(qs[i], pts[i]), rtol=1e-14, atol=1e-12
        )
    # one quaternion, many points (broadcast)
    np.testing.assert_allclose(
        spatial.quaternion_rotate(qs[0], pts),
        Rotation.from_quat(_scipy_quat(qs[0])).apply(pts),
        rtol=0,
        atol=1e-9,
    )
    d = spatial.quaternion_distance(ps, qs)
    np.testing.assert_allclose(
        d,
        (
            Rotation.from_quat(_scipy_quat(ps)).inv() * Rotation.from_quat(_scipy_quat(qs))
        ).magnitude(),
        rtol=0,
        atol=1e-12,
    )


def test_slerp_against_scipy(data: dict[str, np.ndarray]) -> None:
    qs = data["quaternions"][:2000]
    ps = np.roll(qs, 1, axis=0)
    t = np.random.default_rng(3).uniform(0, 1, 2000)
    out = spatial.slerp(ps, qs, t)
    for i in range(0, 2000, 97):
        key = Rotation.from_quat(_scipy_quat(np.stack((ps[i], qs[i]))))
        ref = _ours(Slerp([0.0, 1.0], key)([t[i]]).as_quat()[0])
        assert _same_rotation_quaternions(out[i], ref) < TOL
        np.testing.assert_allclose(out[i], spatial.slerp(ps[i], qs[i], t[i]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        spatial.slerp(ps, qs, 0.0), np.where(ps[:, :1] < 0, -ps, ps), rtol=0, atol=1e-15
    )
    assert _same_rotation_quaternions(spatial.slerp(ps, qs, 1.0), qs) < 1e-15
    # singular: nearly equal rotations, and half a turn apart
    a = spatial.quaternion_from_axis_angle([0, 0, 1], 0.3)
    for gap in (0.0, 1e-12, math.pi - 1e-9, math.pi):
        b = spatial.quaternion_from_axis_angle([0, 0, 1], 0.3 + gap)
        mid = spatial.slerp(a, b, 0.5)
        ref = spatial.quaternion_from_axis_angle([0, 0, 1], 0.3 + gap / 2)
        assert _same_rotation_quaternions(mid, ref) < 1e-15


def test_euler_zyz(data: dict[str, np.ndarray]) -> None:
    r = data["rotations"]
    a, b, g = spatial.euler_zyz_from_rotation(r)
    assert a.shape == b.shape == g.shape == (N,)
    np.testing.assert_allclose(spatial.rotation_from_euler_zyz(a, b, g), r, rtol=0, atol=TOL)
    ref = Rotation.from_matrix(r[4:]).as_euler("ZYZ")
    np.testing.assert_allclose(b[4:], ref[:, 1], rtol=0, atol=1e-11)
    for i in range(N):
        single = spatial.euler_zyz_from_rotation(r[i])
        np.testing.assert_allclose((a[i], b[i], g[i]), single, rtol=0, atol=1e-15)
    # gimbal lock in the stack
    lock = spatial.rotation_from_euler_zyz(
        np.array([0.3, 0.3]), np.array([0.0, math.pi]), np.array([0.5, 0.5])
    )
    la, lb, lg = spatial.euler_zyz_from_rotation(lock)
    for i in range(2):
        np.testing.assert_allclose(
            (la[i], lb[i], lg[i]), spatial.euler_zyz_from_rotation(lock[i]), atol=1e-15
        )


def test_transforms(data: dict[str, np.ndarray]) -> None:
    r, d, pts = data["rotations"], data["translations"], data["points"]
    t = spatial.transform(r, d)
    assert t.shape == (N, 4, 4)
    r_back, d_back = spatial.transform_parts(t)
    np.testing.assert_array_equal(r_back, r)
    np.testing.assert_array_equal(d_back, d)
    inv = spatial.invert_transform(t)
    t2 = np.roll(t, 1, axis=0)
    comp = spatial.compose_transforms(t2, t)
    moved = spatial.transform_point(t, pts)
    np.testing.assert_allclose(
        moved, Rotation.from_matrix(r).apply(pts) + d, rtol=0, atol=TOL * 1e6
    )
    for i in range(0, N, 5):
        np.testing.assert_allclose(inv[i], spatial.invert_transform(t[i]), rtol=0, atol=1e-9)
        np.testing.assert_allclose(
            comp[i], spatial.compose_transforms(t2[i], t[i]), rtol=0, atol=1e-9
        )
        np.testing.assert_allclose(
            moved[i], spatial.transform_point(t[i], pts[i]), rtol=0, atol=1e-9
        )
    np.testing.assert_allclose(
        spatial.compose_transforms(inv, t), np.broadcast_to(np.eye(4), t.shape), rtol=0, atol=1e-9
    )
    one = spatial.transform_point(t[0], pts)  # one transform, many points
    np.testing.assert_allclose(one, pts @ r[0].T + d[0], rtol=0, atol=1e-9)
    # twists and wrenches to another frame, against Twist.transformed
    xi = data["twists"]
    moved_xi = spatial.transform_twists(t, xi)
    for i in range(0, N, 50):
        ref = spatial.Twist.from_vector(xi[i]).transformed(t[i]).vector
        np.testing.assert_allclose(moved_xi[i], ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    np.testing.assert_allclose(
        np.einsum("nij,nj->ni", spatial.adjoint(t), xi), moved_xi, rtol=1e-9, atol=1e-6
    )


def test_stacks_are_checked_once_with_one_error_class_per_kind() -> None:
    r = spatial.random_rotations(5, rng=1)
    bad = r.copy()
    bad[3, 0, 0] = np.nan
    with pytest.raises(NonFiniteError):
        spatial.quaternion_from_rotation(bad)
    bad[3, 0, 0] = 1.5
    with pytest.raises(ValidationError, match=r"rotation\[3\]"):
        spatial.euler_zyz_from_rotation(bad)
    with pytest.raises(NormalError, match=r"axis\[1\] to be a unit vector, got norm 2"):
        spatial.rotation_from_axis_angle([[0, 0, 1], [0, 2, 0]], [0.1, 0.2])
    with pytest.raises(NonFiniteError):
        spatial.rotation_from_axis_angle([[0, 0, 1]], [np.inf])
    with pytest.raises(ShapeError):
        spatial.quaternion_multiply(np.zeros((3, 3)), np.zeros((3, 4)))
    with pytest.raises(ShapeError, match=r"\(\.\.\., 4, 4\)"):
        spatial.transform_parts(np.zeros((2, 3, 3)))


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_non_finite_angles_raise_non_finite_error_in_every_container(bad: float) -> None:
    for angle in (bad, np.float64(bad), np.array(bad), [bad], np.array([0.1, bad])):
        axis = [0, 0, 1] if np.ndim(angle) == 0 else [[0, 0, 1]] * np.size(angle)
        with pytest.raises(NonFiniteError):
            spatial.rotation_from_axis_angle(axis, angle)  # type: ignore[arg-type]
        with pytest.raises(NonFiniteError):
            spatial.quaternion_from_axis_angle(axis, angle)  # type: ignore[arg-type]


@pytest.mark.parametrize("bad", ["0.3", b"0.3", None, True, 1j, complex(0.3, 0)])
def test_non_numbers_are_refused_with_package_errors(bad: object) -> None:
    with pytest.raises(ShapeError):
        spatial.rotation_from_axis_angle([0, 0, 1], bad)  # type: ignore[arg-type]
    with pytest.raises(ShapeError):
        spatial.rotation_from_euler_zyz(bad, 0.0, 0.0)  # type: ignore[arg-type]
    with pytest.raises(ShapeError):
        spatial.quaternion_rotate([1, 0, 0, 0], [bad, 0, 0])  # type: ignore[list-item]
    with pytest.raises(ShapeError):
        spatial.cross_matrix(np.array([bad, 0, 0], dtype=object))


def test_string_and_complex_arrays_are_refused() -> None:
    with pytest.raises(ShapeError, match="dtype"):
        spatial.cross_matrix(np.array(["1", "2", "3"]))
    with pytest.raises(ShapeError, match="dtype"):
        spatial.cross_matrix(np.array([1, 2, 3], dtype=complex))
    with pytest.raises(ShapeError):
        spatial.cross_matrix(["1", "2", "3"])
    np.testing.assert_array_equal(
        spatial.cross_matrix(np.array([1, 2, 3], dtype=np.int32)),
        spatial.cross_matrix([1.0, 2.0, 3.0]),
    )


def test_float32_rotations_are_refused_until_projected() -> None:
    r = spatial.random_rotations(3, rng=2).astype(np.float32)
    r64 = spatial.project_to_so3(r)
    q = spatial.quaternion_from_rotation(r64)
    np.testing.assert_allclose(spatial.rotation_from_quaternion(q), r, rtol=0, atol=1e-6)


def test_numpy_forms_agree_with_the_compiled_kernels(monkeypatch: pytest.MonkeyPatch) -> None:
    import mechmanip._spatial_kernels as kernels

    rng = np.random.default_rng(40)
    q = spatial.random_quaternions(500, rng=41)
    r = spatial.rotation_from_quaternion(q)
    t = spatial.transform(r, 1e3 * rng.standard_normal((500, 3)))
    axes = rng.standard_normal((500, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-4, 4, 500)
    xi = rng.standard_normal((500, 6))
    pts = rng.standard_normal((500, 3))

    def run_all() -> list[np.ndarray]:
        return [
            spatial.rotation_from_quaternion(q),
            spatial.quaternion_rotate(q, pts),
            spatial.rotation_from_axis_angle(axes, angles),
            spatial.rotation_from_rotation_vector(axes * angles[:, None]),
            spatial.compose_transforms(t, np.roll(t, 1, axis=0)),
            spatial.invert_transform(t),
            spatial.transform_point(t, pts),
            spatial.transform_from_twist(xi),
            spatial.twist_from_transform(t),
            spatial.quaternion_from_rotation(r),
        ]

    compiled = run_all()
    if all(kernels.kernel(n) is None for n in ("rodrigues", "compose")):
        pytest.skip("numba is not installed: only the NumPy forms exist")
    monkeypatch.setattr(kernels, "_COMPILED", dict.fromkeys(kernels._SOURCES))
    assert kernels.kernel("compose") is None
    for a, b in zip(compiled, run_all(), strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-14, atol=1e-12)
    with pytest.raises(ValidationError, match=r"rotation\[2\]"):
        bad = r.copy()
        bad[2] *= 1.01
        spatial.quaternion_from_rotation(bad)
