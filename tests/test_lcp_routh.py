"""Tests of mechmanip.lcp.routh: book numbers, an independent fine-step integration, invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.errors import (
    FrictionError,
    NormalError,
    ShapeError,
    ValidationError,
)
from mechmanip.lcp.routh import (
    BodyImpact,
    RouthImpact,
    body_impact,
    contact_impulse_matrix,
    impulse_space_impact,
    particle_impact,
    particle_impact_naive_coulomb,
    routh_impact,
)
from mechmanip.results import POSITIVE, SolverStats, Status

EX1 = (1.0, 1.0, (1.0, -2.0), (-1.0, -1.0))  # m, rho, r, c0 of example 1
EX2 = (1.0, 1.0, (-1.0, -4.0), (-1.0, 0.0))  # the sliding rod of example 2
MU_ROD = math.tan(math.radians(75.0))


# ---------------------------------------------------------------- book numbers


def test_example_1_lines_and_end_of_impact() -> None:
    K = contact_impulse_matrix(1, 1, (1, -2))
    assert K.tolist() == [
        [5.0, 2.0],
        [2.0, 2.0],
    ]  # s-line -1 + 5 It + 2 In, c-line -1 + 2 It + 2 In
    r = routh_impact(*EX1, 0.5, 0.3)
    assert r.status is Status.IMPACT
    assert [s.label for s in r.stages] == ["l/compression", "r/compression", "r/restitution"]
    assert r.impulse[1] == pytest.approx(1.5 * r.compression_impulse, rel=1e-12)
    assert r.sticking_slope == pytest.approx(-0.4)
    # the first stage ends on the sticking line, the second on the compression line
    a, b = r.stages[0].end, r.stages[1].end
    assert -1 + 5 * a[0] + 2 * a[1] == pytest.approx(0.0, abs=1e-12)
    assert -1 + 2 * b[0] + 2 * b[1] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize(
    ("mu", "modes"),
    [(0.0, "lr"), (0.2, "lr"), (0.3999, "lr"), (0.4, "lf"), (0.4001, "lf"), (2.0, "lf")],
)
def test_exercise_9_3_reversal_below_04_sticking_from_04(mu: float, modes: str) -> None:
    r = routh_impact(*EX1, 0.5, mu)
    assert r.modes == modes
    assert r.reverses == (mu < 0.4) and r.sticks == (mu >= 0.4)


def test_example_1_sticking_impulse_by_hand() -> None:
    # mu = 1/2: slide to (1/9, 2/9), stick along slope -2/5 to Inc = 1/2, end at In = 3/4.
    r = routh_impact(*EX1, 0.5, 0.5)
    np.testing.assert_allclose(r.stages[0].end, [1 / 9, 2 / 9], atol=1e-14)
    assert r.compression_impulse == pytest.approx(0.5)
    np.testing.assert_allclose(r.impulse, [-0.1, 0.75], atol=1e-14)
    np.testing.assert_allclose(r.velocity, [0.0, 0.3], atol=1e-14)  # 1.2 per unit In


def test_example_2_tangential_impact_of_the_sliding_rod() -> None:
    K = contact_impulse_matrix(*EX2[:3])
    assert K.tolist() == [
        [17.0, -4.0],
        [-4.0, 2.0],
    ]  # s-line -1 + 17 It - 4 In, c-line -4 It + 2 In
    r = routh_impact(*EX2, 0.5, MU_ROD)
    assert [s.label for s in r.stages] == ["l/compression", "f/compression", "f/restitution"]
    # first stage: left sliding drives the normal velocity negative (no finite-force solution)
    assert r.stages[0].end[1] > 0 and (K @ np.array([MU_ROD, 1.0]))[1] < 0
    assert r.velocity[0] == pytest.approx(0.0, abs=1e-12) and r.velocity[1] > 0
    assert r.impulse[1] == pytest.approx(1.5 * r.compression_impulse)
    # Newton's restitution cannot tell elastic from plastic here (c0n = 0)
    n0 = routh_impact(*EX2, 0.0, MU_ROD, law="newton")
    n1 = routh_impact(*EX2, 1.0, MU_ROD, law="newton")
    np.testing.assert_allclose(n0.impulse, n1.impulse)
    p1 = routh_impact(*EX2, 1.0, MU_ROD)
    assert p1.impulse[1] > n1.impulse[1]


def test_exercise_9_1_initial_angular_velocity() -> None:
    # omega = 1 rad/s (counter-clockwise): contact velocity (-1, -1) + (2, 1) = (1, 0)
    b = body_impact(1, 1, (1, -2), (-1, -1), 1.0, 0.5, 0.3)
    np.testing.assert_allclose(b.contact.initial_velocity, [1.0, 0.0])
    assert b.contact.status is Status.GRAZING  # right sliding lifts the contact for mu < 1
    assert routh_impact(1, 1, (1, -2), (1, 0), 0.5, 0.99).status is Status.GRAZING
    r = routh_impact(1, 1, (1, -2), (1, 0), 0.5, 1.5)  # mu > 1: a tangential impact
    assert r.status is Status.IMPACT and r.modes == "rf"
    # clockwise instead: c0 = (-3, -2)
    b = body_impact(1, 1, (1, -2), (-1, -1), -1.0, 0.5, 0.3)
    np.testing.assert_allclose(b.contact.initial_velocity, [-3.0, -2.0])
    assert b.contact.modes == "lr"  # compression ends while sliding; reversal in restitution


def test_exercise_9_2_radius_of_gyration_two() -> None:
    K = contact_impulse_matrix(1, 2, (1, -2))
    np.testing.assert_allclose(K, [[2.0, 0.5], [0.5, 1.25]])  # -1 + 2 It + In/2, -1 + It/2 + 5 In/4
    assert routh_impact(1, 2, (1, -2), (-1, -1), 0.5, 0.2499).modes == "lr"
    assert routh_impact(1, 2, (1, -2), (-1, -1), 0.5, 0.25).modes == "lf"


def test_newton_gains_energy_in_example_1_poisson_does_not() -> None:
    n = routh_impact(*EX1, 1.0, 0.5, law="newton")
    p = routh_impact(*EX1, 1.0, 0.5)
    assert n.energy_change == pytest.approx(1 / 6)  # ends at c = (0, 1) with P = (-1/3, 4/3)
    np.testing.assert_allclose(n.impulse, [-1 / 3, 4 / 3])
    assert p.energy_change == pytest.approx(-0.1)


# ---------------------------------------------------------------- particles (9.1)


def test_particle_bad_model_gains_energy_staged_does_not() -> None:
    v0 = [-1e-3, -1.0]
    bad = particle_impact_naive_coulomb(1.0, v0, 0.0, 3.0)
    good = particle_impact(1.0, v0, 0.0, 3.0)
    assert bad.velocity.tolist() == pytest.approx([2.999, 0.0])
    assert bad.energy_change > 3.9
    assert good.modes == "lf" and np.allclose(good.velocity, 0.0, atol=1e-12)
    assert good.energy_change == pytest.approx(-0.5 * (1 + 1e-6))
    # elastic: the staged particle rebounds straight up
    up = particle_impact(1.0, v0, 1.0, 3.0)
    np.testing.assert_allclose(up.velocity, [0.0, 1.0], atol=1e-12)


@pytest.mark.parametrize("law", ["poisson", "newton"])
def test_particle_closed_forms_eq_9_13_to_9_25(law: str) -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        m, e = rng.uniform(0.5, 3), rng.uniform(0, 1)
        v0 = np.array([rng.uniform(-2, 2), rng.uniform(-2, -0.1)])
        # frictionless: v1n = -e v0n under either law (eq. 9.13, 9.18), In = (1 + e) m |v0n|
        r = particle_impact(m, v0, e, 0.0, law=law)
        np.testing.assert_allclose(r.velocity, [v0[0], -e * v0[1]], atol=1e-12)
        np.testing.assert_allclose(r.impulse, [0.0, -(1 + e) * m * v0[1]], atol=1e-12)
        mu = rng.uniform(0, 2)
        bad = particle_impact_naive_coulomb(m, v0, e, mu)
        s = 1.0 if v0[0] < 0 else -1.0
        P = np.array([s * mu, 1.0]) * (-(1 + e) * m * v0[1])  # It = s mu In (eq. 9.19)
        np.testing.assert_allclose(bad.impulse, P)
        np.testing.assert_allclose(bad.velocity, v0 + P / m)
        assert bad.stats.solver == "closed-form"


# ---------------------------------------------------------------- random agreement


def _random_case(
    rng: np.random.Generator,
) -> tuple[float, float, tuple[float, float], tuple[float, float], float, float]:
    m, rho = rng.uniform(0.3, 3.0), rng.uniform(0.2, 2.0)
    r = (rng.uniform(-3, 3), rng.uniform(-3, -0.05))
    cn0 = 0.0 if rng.random() < 0.15 else rng.uniform(-2, -0.01)
    c0 = (rng.uniform(-2, 2), cn0)
    return m, rho, r, c0, rng.uniform(0, 1), rng.uniform(0, 2.5)


def _newton_euler_matrix(m: float, rho: float, r: tuple[float, float]) -> np.ndarray:
    """Contact-velocity change per unit impulse, column by column, from ``dv = P/m`` and
    ``d omega = (r x P)/(m rho^2)`` with ``c = v + omega x r`` (in ``(t, n)`` coordinates)."""
    rt, rn = r
    cols = []
    for pt, pn in ((1.0, 0.0), (0.0, 1.0)):
        dw = (rt * pn - rn * pt) / (m * rho * rho)
        cols.append([pt / m - dw * rn, pn / m + dw * rt])
    return np.array(cols).T


def _fine_step(
    K: np.ndarray, c0: np.ndarray, mu: np.ndarray, e: np.ndarray, law: str, steps: int = 4000
) -> tuple[np.ndarray, np.ndarray]:
    """Two passes of :func:`_fine_step_pass`: a coarse one sizes the steps of the fine one."""
    k00, k01, k11 = K[:, 0, 0], K[:, 0, 1], K[:, 1, 1]
    est = (np.abs(c0[:, 0]) / k00 + np.abs(c0[:, 1]) / (k11 - k01**2 / k00)) * 2.0 + 1e-9
    P, _ = _fine_step_pass(K, c0, mu, e, law, est / 400)
    return _fine_step_pass(K, c0, mu, e, law, np.maximum(P[:, 1], 1e-9) * 1.02 / steps)


def _fine_step_pass(
    K: np.ndarray, c0: np.ndarray, mu: np.ndarray, e: np.ndarray, law: str, h: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Independent integration of many impacts at once, in small increments of In.

    Each increment ``dIn = h`` takes the tangential increment in
    ``[-mu h, mu h]`` that brings ``ct`` closest to zero (friction opposes the
    sliding, sticks when it can); compression ends where ``cn`` crosses zero
    (interpolated), the impact where Poisson's ``In = (1 + e) Inc`` or
    Newton's ``cn = -e c0n`` is met. Returns the impulses and an
    "impacted" mask (False for a contact that separates at once).
    """
    n = len(c0)
    P = np.zeros((n, 2))
    k00, k01, k11 = K[:, 0, 0], K[:, 0, 1], K[:, 1, 1]
    active = np.ones(n, dtype=bool)
    impacted = np.zeros(n, dtype=bool)
    compress = np.ones(n, dtype=bool)
    end_In = np.full(n, np.inf)
    for it in range(200_000):
        if not active.any():
            break
        ct = c0[:, 0] + k00 * P[:, 0] + k01 * P[:, 1]
        cn = c0[:, 1] + k01 * P[:, 0] + k11 * P[:, 1]
        hh = np.where(active, h, 0.0)
        if law == "poisson":
            hh = np.where(~compress, np.minimum(hh, end_In - P[:, 1]), hh)
        dIt = np.clip(-(ct + k01 * hh) / k00, -mu * hh, mu * hh)
        cn_new = cn + k01 * dIt + k11 * hh
        if law == "newton":
            target = -e * c0[:, 1]
            over = ~compress & (cn_new > target) & active
            # shorten the step so that cn lands on the target (cn is linear in the step)
            frac = np.where(over, (target - cn) / np.where(over, cn_new - cn, 1.0), 1.0)
            hh, dIt = hh * frac, dIt * frac
            cn_new = cn + k01 * dIt + k11 * hh
        if it == 0:
            grazing = (c0[:, 1] >= 0) & (cn_new > 0)
            active &= ~grazing
            impacted = active.copy()
            hh, dIt = np.where(active, hh, 0.0), np.where(active, dIt, 0.0)
        crossed = compress & active & (cn < 0) & (cn_new >= 0)
        frac = np.where(crossed, -cn / np.where(crossed, cn_new - cn, 1.0), 0.0)
        Inc = P[:, 1] + frac * hh
        P[:, 0] += dIt
        P[:, 1] += hh
        end_In = np.where(crossed, (1 + e) * Inc, end_In)
        compress &= ~crossed
        if law == "poisson":
            done = ~compress & (P[:, 1] >= end_In * (1 - 1e-15))
            done |= crossed & (e == 0)
        else:
            cn_now = c0[:, 1] + k01 * P[:, 0] + k11 * P[:, 1]
            done = ~compress & (cn_now >= -e * c0[:, 1] - 1e-12)
        active &= ~done
    assert not active.any(), "fine-step integration did not finish"
    return P, impacted


@pytest.mark.parametrize("law", ["poisson", "newton"])
def test_agrees_with_independent_fine_step_integration(law: str) -> None:
    rng = np.random.default_rng(2026 if law == "poisson" else 7)
    cases = [_random_case(rng) for _ in range(300)]
    results = [routh_impact(*c, law=law) for c in cases]
    # the reference's contact matrix comes from the impulse-momentum equations, not from K
    K = np.array([_newton_euler_matrix(c[0], c[1], c[2]) for c in cases])
    np.testing.assert_allclose([res.matrix for res in results], K, rtol=1e-12, atol=1e-12)
    c0 = np.array([c[3] for c in cases])
    e = np.array([c[4] for c in cases])
    mu = np.array([c[5] for c in cases])
    P, impacted = _fine_step(K, c0, mu, e, law)
    status = np.array([res.status is Status.IMPACT for res in results])
    np.testing.assert_array_equal(status, impacted)
    exact = np.array([res.impulse for res in results])
    scale = np.abs(exact).max(axis=1, keepdims=True) + 1e-12
    err = np.abs(P - exact) / scale
    assert err.max() < 1e-3, f"worst relative impulse error {err.max():.2e}"
    assert status.sum() > 250  # most random cases are real impacts; some are tangential grazes


def test_invariants_on_random_cases() -> None:
    rng = np.random.default_rng(5)
    gains_newton = 0
    for _ in range(400):
        m, rho, r, c0, e, mu = _random_case(rng)
        p = routh_impact(m, rho, r, c0, e, mu)
        if p.status is not Status.IMPACT:
            assert p.impulse.tolist() == [0.0, 0.0]
            continue
        It, In = p.impulse
        assert abs(It) <= mu * In * (1 + 1e-12) + 1e-14  # inside the friction cone
        for s in p.stages:  # every point of the path is inside it too
            assert abs(s.end[0]) <= mu * s.end[1] * (1 + 1e-12) + 1e-14
            assert s.end[1] >= s.start[1]
        assert p.energy_change <= 1e-12  # Poisson never gains energy
        assert p.velocity[1] >= -1e-9  # and never ends penetrating
        assert p.impulse[1] == pytest.approx((1 + e) * p.compression_impulse)
        # kinetic energy change is the work of the impulse on the contact velocity
        K, c1 = p.matrix, p.velocity
        assert p.energy_change == pytest.approx(
            0.5 * p.impulse @ (p.initial_velocity + c1), abs=1e-12
        )
        np.testing.assert_allclose(c1, p.initial_velocity + K @ p.impulse, atol=1e-12)
        n = routh_impact(m, rho, r, c0, e, mu, law="newton")
        assert n.velocity[1] == pytest.approx(-e * c0[1], abs=1e-9)
        gains_newton += n.energy_change > 1e-9
    assert gains_newton > 0  # Newton's restitution does gain energy on some of them


def test_body_impact_momentum_and_frame_invariance() -> None:
    rng = np.random.default_rng(8)
    for _ in range(50):
        m, inertia = rng.uniform(0.5, 2), rng.uniform(0.1, 2)
        r = np.array([rng.uniform(-1, 1), rng.uniform(-1, -0.1)])
        v, w = rng.uniform(-1, 1, 2) - [0, 1.5], rng.uniform(-1, 1)
        e, mu = rng.uniform(0, 1), rng.uniform(0, 1.5)
        b = body_impact(m, inertia, r, v, w, e, mu)
        np.testing.assert_allclose(m * (b.velocity - v), b.impulse, atol=1e-12)
        assert inertia * (b.omega - w) == pytest.approx(
            r[0] * b.impulse[1] - r[1] * b.impulse[0], abs=1e-12
        )
        assert b.energy_after - b.energy_before == pytest.approx(b.contact.energy_change, abs=1e-12)
        c1 = b.velocity + b.omega * np.array([-r[1], r[0]])
        np.testing.assert_allclose(c1, b.contact.velocity, atol=1e-12)
        # the same scene rotated by an angle: the same impulse, rotated
        a = rng.uniform(0, 2 * np.pi)
        R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        br = body_impact(m, inertia, R @ r, R @ v, w, e, mu, normal=R @ [0.0, 1.0])
        np.testing.assert_allclose(br.impulse, R @ b.impulse, atol=1e-10)
        assert br.omega == pytest.approx(b.omega, abs=1e-10)
        # a moving surface: Galilean invariance of the relative motion
        vs = rng.uniform(-1, 1, 2)
        bm = body_impact(m, inertia, r, v + vs, w, e, mu, surface_velocity=vs)
        np.testing.assert_allclose(bm.velocity - vs, b.velocity, atol=1e-10)


_pos = st.floats(0.05, 20.0)
_vel = st.floats(-5.0, 5.0)


@settings(max_examples=200, deadline=None)
@given(
    m=_pos,
    rho=_pos,
    rt=st.floats(-5.0, 5.0),
    rn=st.floats(-5.0, 5.0),
    ct=_vel,
    cn=st.floats(-5.0, 0.0),
    e=st.floats(0.0, 1.0),
    mu=st.floats(0.0, 5.0),
)
def test_property_cone_energy_and_scaling(
    m: float, rho: float, rt: float, rn: float, ct: float, cn: float, e: float, mu: float
) -> None:
    r = routh_impact(m, rho, (rt, rn), (ct, cn), e, mu)  # certificates re-checked inside
    if r.status is not Status.IMPACT:
        assert cn >= -1e-12 * max(1.0, abs(ct))  # only a (numerically) tangential contact
        return
    It, In = r.impulse
    assert abs(It) <= mu * In * (1 + 1e-9) + 1e-12
    assert r.energy_change <= 1e-9 * max(1.0, ct * ct + cn * cn)
    assert len(r.stages) <= 4
    # impulses are linear in the velocity and in the mass
    r2 = routh_impact(2 * m, rho, (rt, rn), (3 * ct, 3 * cn), e, mu)
    np.testing.assert_allclose(r2.impulse, 6 * r.impulse, rtol=1e-7, atol=1e-9 * max(1.0, In))
    # mirror symmetry: reflecting t flips It and the sliding direction
    rm = routh_impact(m, rho, (-rt, rn), (-ct, cn), e, mu)
    np.testing.assert_allclose(rm.impulse, [-It, In], rtol=1e-7, atol=1e-9 * max(1.0, In))
    assert rm.modes == r.modes.translate(str.maketrans("lr", "rl"))


# ---------------------------------------------------------------- edge cases


def test_zero_friction_and_restitution_extremes() -> None:
    K = contact_impulse_matrix(*EX1[:3])
    r = routh_impact(*EX1, 0.5, 0.0)
    assert r.impulse[0] == 0.0
    assert r.impulse[1] == pytest.approx(1.5 * 1.0 / K[1, 1])  # In = (1 + e) (-c0n) / Knn
    plastic = routh_impact(*EX1, 0.0, 0.3)
    assert plastic.velocity[1] == pytest.approx(0.0, abs=1e-12)
    assert plastic.impulse[1] == plastic.compression_impulse
    elastic = routh_impact(*EX1, 1.0, 0.0)
    assert elastic.energy_change == pytest.approx(0.0, abs=1e-12)
    assert elastic.velocity[1] == pytest.approx(1.0)
    # head-on frictionless particle: both laws give -e v0n
    for law in ("poisson", "newton"):
        assert particle_impact(2.0, [0.5, -1.0], 0.5, law=law).velocity.tolist() == pytest.approx(
            [0.5, 0.5]
        )


def test_frictionless_sticking_line_stays_in_the_cone() -> None:
    # mu = 0 and a contact almost below the centre of mass (K_tn ~ 1e-12): the sticking
    # slope is within the tolerance of the (degenerate) cone, and the impulse must still be
    # purely normal (found by hypothesis: the slope used to leak It = 1.5e-12)
    r = routh_impact(3.0, 1.0, (1.0, 1e-12), (0.0, -1.0), 0.0, 0.0)
    assert r.impulse[0] == 0.0
    assert all(s.end[0] == 0.0 for s in r.stages)
    assert r.impulse[1] == pytest.approx(1.0 / r.matrix[1, 1])


def test_no_impact_results() -> None:
    s = routh_impact(*EX1[:3], (-1.0, 0.5), 0.5, 0.3)
    assert s.status is Status.SEPARATING and s.stages == () and s.energy_change == 0.0
    g = routh_impact(1, 1, (0, -1), (0.0, 0.0), 0.5, 0.3)  # resting contact
    assert g.status is Status.GRAZING
    g = routh_impact(1, 1, (0, -1), (1.0, 0.0), 0.5, 0.3)  # sliding, no coupling
    assert g.status is Status.GRAZING
    np.testing.assert_array_equal(g.velocity, [1.0, 0.0])
    assert particle_impact_naive_coulomb(1, [0, 1], 0.5, 1).status is Status.SEPARATING


def test_sliding_starts_from_zero_tangential_velocity() -> None:
    # c0t = 0: sticks when the sticking line is inside the cone, else slides the way it dictates
    assert routh_impact(*EX1[:3], (0.0, -1.0), 0.5, 0.5).modes == "f"
    r = routh_impact(*EX1[:3], (0.0, -1.0), 0.5, 0.1)
    assert r.modes == "r" and r.velocity[0] > 0


def test_bad_input() -> None:
    with pytest.raises(ValidationError, match="restitution"):
        routh_impact(*EX1, 1.5, 0.3)
    with pytest.raises(FrictionError):
        routh_impact(*EX1, 0.5, -0.1)
    with pytest.raises(ValidationError, match="mass"):
        routh_impact(0.0, 1, (1, -2), (-1, -1), 0.5, 0.3)
    with pytest.raises(ValidationError, match="law"):
        routh_impact(*EX1, 0.5, 0.3, law="stronge")
    with pytest.raises(ShapeError):
        routh_impact(1, 1, (1, -2, 0), (-1, -1), 0.5, 0.3)
    with pytest.raises(ValidationError):
        routh_impact(1, 1, (1, float("nan")), (-1, -1), 0.5, 0.3)
    with pytest.raises(ValidationError, match="positive definite"):
        impulse_space_impact([[1, 2], [2, 1]], [-1, -1], 0.5, 0.3)
    with pytest.raises(ValidationError, match="symmetric"):
        impulse_space_impact([[1, 0.5], [0, 1]], [-1, -1], 0.5, 0.3)
    with pytest.raises(NormalError):
        body_impact(1, 1, (1, -2), (-1, -1), 0, 0.5, 0.3, normal=(0, 2))
    with pytest.raises(ValidationError, match="angular"):
        body_impact(1, 1, (1, -2), (-1, -1), float("inf"), 0.5, 0.3)


def test_results_are_frozen() -> None:
    r = routh_impact(*EX1, 0.5, 0.3)
    with pytest.raises(ValueError):
        r.impulse[0] = 1.0
    with pytest.raises(ValueError):
        r.stages[0].start[0] = 1.0
    with pytest.raises(AttributeError):
        r.e = 0.0  # type: ignore[misc]
    assert r == routh_impact(*EX1, 0.5, 0.3) and hash(r) == hash(routh_impact(*EX1, 0.5, 0.3))


# ---------------------------------------------------------------- the result protocol


def test_results_follow_the_protocol() -> None:
    r = routh_impact(*EX1, 0.5, 0.3)
    assert isinstance(r, RouthImpact) and r.status is Status.IMPACT and r.holds and r.decided
    assert isinstance(r.stats, SolverStats) and r.stats.solver == "routh"
    assert r.stats.status == "impact" and r.stats.iterations == len(r.stages) == 3
    assert r.stats.seconds >= 0.0
    for res in (
        routh_impact(*EX1[:3], (-1.0, 0.5), 0.5, 0.3),
        routh_impact(1, 1, (0, -1), (1.0, 0.0), 0.5, 0.3),
    ):
        assert res.status in (Status.SEPARATING, Status.GRAZING) and res.status in POSITIVE
        assert res.holds and res.stats.iterations == 0
    b = body_impact(1, 1, (1, -2), (-1, -1), 0, 0.5, 0.3)
    assert isinstance(b, BodyImpact) and b.holds and b.status is b.contact.status
    assert b.stats is b.contact.stats


def test_a_lying_tracer_is_caught_by_the_re_check(monkeypatch: pytest.MonkeyPatch) -> None:
    from mechmanip.errors import CertificateError
    from mechmanip.lcp import routh

    real = routh._trace

    def wrong(*args: object) -> object:
        status, stages, inc = real(*args)  # type: ignore[arg-type]
        m, ph, a, b, d, f = stages[-1]
        return status, [*stages[:-1], (m, ph, a, b, d + 0.1, f)], inc  # leaves the cone

    monkeypatch.setattr(routh, "_trace", wrong)
    with pytest.raises(CertificateError):
        routh_impact(*EX1, 0.5, 0.3)


def test_impact_status_is_a_deprecated_alias_of_status() -> None:
    import mechmanip.lcp
    import mechmanip.lcp.impact_results
    import mechmanip.lcp.routh

    for module in (mechmanip.lcp, mechmanip.lcp.routh, mechmanip.lcp.impact_results):
        with pytest.warns(DeprecationWarning, match="ImpactStatus"):
            old = module.ImpactStatus  # type: ignore[attr-defined]
        assert old is Status and old.IMPACT is Status.IMPACT
