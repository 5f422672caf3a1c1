"""Scale-free LCP solving (issue 16, points 1-3): scaled, degenerate, Siconos-data and
infeasible LCPs, re-checked answers and certificates, honest QP/CasADi routes."""

from __future__ import annotations

import numpy as np
import pytest

import mechmanip.lcp.complementarity as lcp_module
from mechmanip import Status, ValidationError
from mechmanip.lcp.complementarity import lcp_relative_residual, lemke, solve_lcp

A = np.array([[2.0, 1.0], [1.0, 2.0]])
EXACT = np.array([4.0, 7.0]) / 3.0  # lemke(A, (-5, -6))
SCALES = [10.0**k for k in range(-15, 16, 3)]


def _solution_ok(r, m, q) -> None:
    assert r.status is Status.SOLVED
    assert lcp_relative_residual(m, q, r.z) <= 1e-9
    assert r.z.min() >= 0.0 and r.w.min() >= -1e-9 * (np.abs(m) @ r.z + np.abs(q)).max()


def _certificate_ok(r, m, q) -> None:
    y = r.infeasibility
    assert r.status is Status.INFEASIBLE and y is not None and y.min() >= 0.0 and y.max() == 1
    assert np.all(m.T @ y <= 1e-9 * (np.abs(m).T @ y)) and q @ y < 0.0


@pytest.mark.parametrize(
    "m,q,z",
    [
        (1e13 * A, [-5.0, -6.0], EXACT * 1e-13),
        (A, [-5e-13, -6e-13], EXACT * 1e-13),
        (1e-13 * A, 1e-13 * np.array([-5.0, -6.0]), EXACT),
        ([[0.0, 1.0], [-1.0, 0.0]], [-1e-13, 0.0], [0.0, 1e-13]),
        (1e-300 * np.eye(2), [-1.0, -1.0], [1e300, 1e300]),
        (1e-13 * np.eye(2), [-1.0, -1.0], [1e13, 1e13]),
    ],
)
@pytest.mark.parametrize("compiled", [True, False])
def test_the_issue_reproducers(m, q, z, compiled: bool) -> None:
    m, q = np.asarray(m, dtype=float), np.asarray(q, dtype=float)
    r = lemke(m, q, compiled=compiled)
    _solution_ok(r, m, q)
    assert np.allclose(r.z, z, rtol=1e-12, atol=0.0)


def test_huge_q_does_not_overflow_the_check() -> None:
    m = np.array([[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]])
    q = -2.7e200 * np.array([1.0, 2.0, 3.0])
    r = lemke(m, q)
    _solution_ok(r, m, q)
    assert np.allclose(r.z, np.linalg.solve(m, -q), rtol=1e-12)
    # an unrepresentable solution (|z| ~ 1e400) is never SOLVED: inf/NaN fails the check
    big = lemke(1e-200 * m, q)
    assert big.status is Status.INACCURATE and not big.holds
    assert not np.isfinite(big.relative_residual)


def _families(rng, n: int) -> dict[str, np.ndarray]:
    a = rng.normal(size=(n, n))
    b = rng.normal(size=(n, max(1, n // 2)))
    return {
        "pd": a @ a.T + np.eye(n),
        "p": a @ a.T + 0.1 * np.eye(n) + (a - a.T),  # positive definite, not symmetric
        "psd": b @ b.T,  # singular
        "copositive": rng.uniform(0.1, 1.0, (n, n)),
    }


def test_answers_scale_exactly_over_thirty_decades(rng) -> None:
    checked = 0
    for _ in range(12):
        n = int(rng.integers(2, 9))
        for kind, m in _families(rng, n).items():
            q = rng.normal(size=n) * 3
            if kind == "psd":  # a solvable PSD problem: q = -M x + w with x, w >= 0, x.w = 0
                x = np.maximum(rng.normal(size=n), 0.0)
                q = -m @ x + np.where(x > 0, 0.0, rng.uniform(0, 1, n))
            base = lemke(m, q)
            if not base.holds:
                _certificate_ok(base, m, q)
                continue
            for s in SCALES:
                for t in SCALES:
                    r = lemke(s * m, t * q)
                    _solution_ok(r, s * m, t * q)
                    if kind in ("pd", "p"):  # unique solutions scale exactly
                        assert np.allclose(r.z * s / t, base.z, rtol=1e-9, atol=1e-9 * base.z.max())
                    checked += 1
    assert checked > 3000


def test_infeasible_problems_carry_rechecked_certificates_at_every_scale(rng) -> None:
    found = 0
    for _ in range(60):
        n = int(rng.integers(2, 7))
        b = rng.normal(size=(n, 1))
        m = b @ b.T  # PSD rank 1: copositive-plus
        q = rng.normal(size=n)
        r = lemke(m, q)
        if r.holds:
            continue
        found += 1
        for s in (1e-12, 1.0, 1e12):
            for t in (1e-12, 1e12):
                rs = lemke(s * m, t * q)
                _certificate_ok(rs, s * m, t * q)
    assert found > 10
    skew = np.array([[0.0, -1.0], [1.0, 0.0]])  # copositive-plus; q infeasible
    _certificate_ok(lemke(skew, [-1.0, -1.0]), skew, np.array([-1.0, -1.0]))


def test_a_ray_without_a_certificate_is_undecided() -> None:
    # M is not copositive; {z >= 0, Mz + q >= 0} is feasible (z2 large) so no Farkas
    # vector exists, yet there is no solution (w2 = z2 forces z2 = 0, then w1 < 0)
    m = np.array([[-2.0, 1.0], [0.0, 1.0]])
    q = np.array([-2.0, 0.0])
    r = lemke(m, q)
    assert r.status is Status.RAY_TERMINATION and not r.decided and r.infeasibility is None
    assert "a ray, not a proof" in r.stats.status
    assert r.stats.attempts == ("lemke/numba", "lemke/numba (covering 2)", "highs (Farkas LP)")


def test_near_singular_psd_with_large_z_is_accepted() -> None:
    eps = 1e-8
    m = np.array([[1.0, 1.0], [1.0, 1.0 + eps]])
    q = np.array([1.0, -2.0])
    r = lemke(m, q)
    if r.holds:
        _solution_ok(r, m, q)
    else:
        _certificate_ok(r, m, q)
    m3 = np.array([[1.0, -1.0], [-1.0, 1.0 + eps]])
    q3 = np.array([0.0, -1.0])  # z = (1/eps, 1/eps): |z| ~ 1e8
    r3 = lemke(m3, q3)
    _solution_ok(r3, m3, q3)
    assert np.allclose(r3.z, [1 / eps, 1 / eps], rtol=1e-6)


def test_a_lying_kernel_is_never_solved(monkeypatch) -> None:
    m, q = A, np.array([-5.0, -6.0])

    def liar(*args, **kwargs):  # claims SOLVED with z = (0, 3), the old wrong answer
        return np.array([0.0, 3.0]), np.zeros(2), 3, lcp_module.CODE_SOLVED

    monkeypatch.setattr(lcp_module, "lemke_kernel", liar)
    r = lemke(m, q)
    assert r.status is Status.INACCURATE and not r.holds
    assert r.relative_residual > 1e-3 and r.stats.attempts[-1].endswith("(covering 2)")

    def fake_ray(*args, **kwargs):  # claims a ray whose "certificate" is wrong
        return np.zeros(2), np.array([1.0, 1.0]), 1, lcp_module.CODE_RAY

    monkeypatch.setattr(lcp_module, "lemke_kernel", fake_ray)
    r = lemke(m, q)  # solvable: no Farkas vector exists, so no proof of "no solution"
    assert r.status is Status.RAY_TERMINATION and r.infeasibility is None
    assert "not a proof" in r.stats.status and "highs (Farkas LP)" in r.stats.attempts


SICONOS = {  # Siconos numerics/src/LCP/test/data (Cottle, Pang, Stone 2009)
    "CPS_1": ([[1.0, 1.0], [1.0, 1.0]], [-1.0, -1.0]),  # remark 4.1.14: z1 + z2 = 1
    "CPS_5": ([[1.0, -1.0], [-1.0, 1.0]], [1.0, -1.0]),  # example 4.4.16
    "zero M, q >= 0": ([[0.0, 0.0], [0.0, 0.0]], [1.0, 0.0]),
}


@pytest.mark.parametrize("name", sorted(SICONOS))
@pytest.mark.parametrize("method", ["lemke", "qp", "casadi-qp", "casadi-nlp"])
def test_siconos_data_by_every_route(name: str, method: str) -> None:
    m, q = (np.asarray(x, dtype=float) for x in SICONOS[name])
    r = solve_lcp(m, q, method=method)
    _solution_ok(r, m, q)


def test_qp_routes_agree_with_lemke_on_random_psd_problems(rng) -> None:
    counts = {"qp": 0, "casadi-qp": 0}
    for _ in range(50):
        n = int(rng.integers(2, 7))
        b = rng.normal(size=(n, int(rng.integers(1, n + 1))))
        m = b @ b.T
        q = rng.normal(size=n)
        ref = lemke(m, q)
        for method in counts:
            r = solve_lcp(m, q, method=method)
            if ref.holds:
                assert r.status in (Status.SOLVED, Status.INACCURATE), method
                if r.holds:
                    _solution_ok(r, m, q)
                    counts[method] += 1
                    # PSD: every solution has the same w and the same objective
                    assert np.allclose(r.w, ref.w, atol=1e-6 * max(1.0, np.abs(q).max()))
            else:  # never INFEASIBLE without a re-checked certificate
                assert r.status is not Status.INFEASIBLE or r.infeasibility is not None
                if r.status is Status.INFEASIBLE:
                    _certificate_ok(r, m, q)
    assert min(counts.values()) >= 20


def test_qp_route_at_tiny_scale_and_non_psd_refusal() -> None:
    q = 1e-11 * np.array([-5.0, -6.0])
    for method in ("qp", "casadi-qp", "casadi-nlp"):
        r = solve_lcp(A, q, method=method)
        _solution_ok(r, A, q)
        assert np.allclose(r.z, EXACT * 1e-11, rtol=1e-8)
    indefinite = np.array([[1.0, 2.0], [2.0, 1.0]])
    for method in ("qp", "casadi-qp"):
        with pytest.raises(ValidationError, match="positive-semidefinite"):
            solve_lcp(indefinite, [-1.0, -1.0], method=method)


def test_route_failures_fall_back_to_lemke_with_attempts() -> None:
    m, q = np.zeros((2, 2)), np.array([-1.0, 1.0])  # unbounded QP, no LCP solution
    for method in ("qp", "casadi-qp", "casadi-nlp"):
        r = solve_lcp(m, q, method=method)
        _certificate_ok(r, m, q)
        first = {"qp": "clarabel-qp"}.get(method, method)
        assert r.stats.attempts[0] == first and r.stats.attempts[-1].startswith("lemke")


def test_fast_path_and_old_atol_keyword() -> None:
    m, q = np.ascontiguousarray(A), np.array([-5.0, -6.0])
    r = lemke(m, q, validate=False)
    assert r.holds and np.allclose(r.z, EXACT)
    with pytest.warns(DeprecationWarning, match="atol=.*rtol="):
        assert lemke(m, q, atol=1e-9).holds
    with pytest.warns(DeprecationWarning, match="atol=.*rtol="):
        assert solve_lcp(m, q, atol=1e-9).holds
