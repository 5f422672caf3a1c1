"""Euler's equations, torque-free motion, polhodes, spin stability (Mason 2001, 8.3-8.7)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from scipy.linalg import expm
from scipy.spatial.transform import Rotation

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.symbolic.compile import to_numpy
from mechmanip.symbolic.euler import (
    SpinStatus,
    angular_acceleration,
    euler_torque,
    newton_euler,
    principal_euler_equations,
    spin_stability,
    torque_free_motion,
)

W = sp.symbols("w1:4", real=True)
WD = sp.symbols("a1:4", real=True)


def _skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _random_inertia(rng: np.random.Generator) -> np.ndarray:
    m = rng.uniform(0.5, 2.0, size=3)
    moments = np.array([m[0] + m[1], m[1] + m[2], m[0] + m[2]])  # triangle inequality holds
    R = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
    return R @ np.diag(moments) @ R.T


def test_euler_torque_matches_derivative_of_world_momentum(rng: np.random.Generator) -> None:
    N = to_numpy(euler_torque(sp.eye(3), W, WD), [*W, *WD])
    for _ in range(5):
        Ib = _random_inertia(rng)
        w, wd = rng.normal(size=3), rng.normal(size=3)
        sym = euler_torque(sp.Matrix(Ib), w.tolist(), wd.tolist())
        hgt = 1e-5

        def L(t: float, Ib: np.ndarray = Ib, w: np.ndarray = w, wd: np.ndarray = wd) -> np.ndarray:
            return expm(_skew(w * t)) @ Ib @ (w + wd * t)

        ref = (L(hgt) - L(-hgt)) / (2 * hgt)
        np.testing.assert_allclose(np.array(sym, dtype=float).ravel(), ref, atol=1e-8)
    # unit inertia: the gyroscopic term vanishes and N = w'
    np.testing.assert_allclose(N(1, 2, 3, 4, 5, 6).ravel(), [4, 5, 6])


def test_general_and_principal_forms_agree() -> None:
    I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
    N = sp.symbols("N1:4")
    general = angular_acceleration(sp.diag(I1, I2, I3), W, N)
    principal = principal_euler_equations((I1, I2, I3), W, N)
    assert (general - principal).applyfunc(sp.simplify) == sp.zeros(3, 1)
    # eq. 8.100: w1' = (I2 - I3)/I1 w2 w3 with zero torque
    assert (
        sp.simplify(principal_euler_equations((I1, I2, I3), W)[0] - (I2 - I3) / I1 * W[1] * W[2])
        == 0
    )


def test_acceleration_inverts_torque(rng: np.random.Generator) -> None:
    Ib = sp.Matrix(_random_inertia(rng))
    w = rng.normal(size=3).tolist()
    N = rng.normal(size=3).tolist()
    wd = angular_acceleration(Ib, w, N)
    back = euler_torque(Ib, w, wd)
    np.testing.assert_allclose(np.array(back, dtype=float).ravel(), N, atol=1e-12)
    a, wd2 = newton_euler(2, Ib, w, [2, 4, 6], N)
    assert a == sp.Matrix([1, 2, 3]) and wd2 == wd


def test_torque_free_motion_conserves_momentum_and_energy(rng: np.random.Generator) -> None:
    Ib = _random_inertia(rng)
    m = torque_free_motion(Ib, rng.normal(size=3), 10.0)
    assert m.momentum_drift < 1e-8
    assert m.energy_drift < 1e-8
    # omega stays on the ellipsoid w^T Ib w = 2T and |Ib w| is constant in body coordinates
    Lb = m.omega @ Ib
    np.testing.assert_allclose(np.linalg.norm(Lb, axis=1), np.linalg.norm(Lb[0]), rtol=1e-8)
    # the orientation stays a rotation
    err = np.abs(np.einsum("kij,kil->kjl", m.rotation, m.rotation) - np.eye(3)).max()
    assert err < 1e-8
    assert not m.omega.flags.writeable


def test_spin_about_principal_axis_is_steady() -> None:
    m = torque_free_motion(np.diag([1.0, 2.0, 3.0]), [0.0, 0.0, 2.0], 5.0, samples=10)
    np.testing.assert_allclose(m.omega, np.tile([0.0, 0.0, 2.0], (10, 1)), atol=1e-12)


def test_exercise_8_2_intermediate_axis_is_unstable() -> None:
    moments = (1, 2, 3)
    results = [spin_stability(moments, k, spin=2) for k in range(3)]
    assert [r.status for r in results] == [
        SpinStatus.NEUTRAL,
        SpinStatus.UNSTABLE,
        SpinStatus.NEUTRAL,
    ]
    # lambda^2 = s^2 (I2 - I1)(I3 - I2)/(I1 I3) = 4 * 1 * 1 / 3 for the middle axis
    assert results[1].growth_squared == sp.Rational(4, 3)
    for r in results:
        numeric = np.sort_complex(np.linalg.eigvals(np.array(r.jacobian, dtype=float)))
        ours = np.sort_complex(np.array([complex(e) for e in r.eigenvalues]))
        np.testing.assert_allclose(numeric, ours, atol=1e-12)
    # simulate: a 1e-6 perturbation grows like exp(lambda t) about the middle axis only
    lam = float(sp.sqrt(results[1].growth_squared))
    mid = torque_free_motion(np.diag([1.0, 2.0, 3.0]), [1e-6, 2.0, 1e-6], 4.0, samples=5)
    growth = np.abs(mid.omega[2, [0, 2]]).max() / 1e-6
    assert growth > 0.3 * np.exp(lam * 2.0)
    stable = torque_free_motion(np.diag([1.0, 2.0, 3.0]), [2.0, 1e-6, 1e-6], 4.0, samples=5)
    assert np.abs(stable.omega[:, 1:]).max() < 1e-5


def test_symbolic_and_degenerate_spin() -> None:
    I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
    r = spin_stability((I1, I2, I3), 0)
    assert r.status is SpinStatus.UNDETERMINED
    assert sp.simplify(r.growth_squared - (I1 - I2) * (I3 - I1) / (I2 * I3)) == 0
    assert spin_stability((1, 1, 2), 0).status is SpinStatus.DEGENERATE


def test_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="non-singular"):
        angular_acceleration(sp.diag(1, 1, 0), W)
    with pytest.raises(ValidationError, match="non-singular"):
        torque_free_motion(np.diag([1.0, 1.0, 0.0]), [1, 0, 0], 1.0)
    with pytest.raises(ValidationError, match="positive principal"):
        principal_euler_equations((1, 0, 1), W)
    with pytest.raises(ValidationError, match="non-zero"):
        torque_free_motion(np.eye(3), [0, 0, 0], 1.0)
    with pytest.raises(ValidationError, match="duration"):
        torque_free_motion(np.eye(3), [0, 0, 1], -1.0)
    with pytest.raises(ShapeError):
        euler_torque(sp.eye(3), [1, 2], [0, 0, 0])
    with pytest.raises(ValidationError, match="axis"):
        spin_stability((1, 2, 3), 3)
    with pytest.raises(ValidationError, match="positive mass"):
        newton_euler(0, sp.eye(3), W, [0, 0, 0], [0, 0, 0])


def test_polhode_is_closed_and_on_both_ellipsoids() -> None:
    from mechmanip.symbolic.euler import polhode

    Ib = np.diag([1.0, 2.0, 3.0])
    w0 = np.array([1.0, 0.3, 0.1])
    p = polhode(Ib, w0)
    np.testing.assert_allclose(p[-1], w0, atol=1e-7)
    T = 0.5 * np.einsum("ki,ij,kj->k", p, Ib, p)
    L2 = np.einsum("ki,ki->k", p @ Ib, p @ Ib)
    np.testing.assert_allclose(T, T[0], rtol=1e-9)
    np.testing.assert_allclose(L2, L2[0], rtol=1e-9)
    assert np.ptp(p[:, 0]) > 0.01  # it moves
    steady = polhode(Ib, [0.0, 0.0, 2.0], samples=5)
    np.testing.assert_allclose(steady, np.tile([0.0, 0.0, 2.0], (5, 1)))
