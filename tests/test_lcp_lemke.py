"""Lemke's method against independent references, on the LCP classes it must solve."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from mechmanip import Status, ValidationError
from mechmanip.lcp.complementarity import (
    all_lcp_solutions,
    lcp_relative_residual,
    lcp_residual,
    lemke,
    solve_lcp,
)


def _feasible(m: np.ndarray, q: np.ndarray) -> bool:
    """Independent reference for PSD and copositive-plus M: the LCP is solvable iff
    {z >= 0, M z + q >= 0} is non-empty (Cottle, Pang and Stone, thm. 3.8.6), an LP."""
    n = q.shape[0]
    res = linprog(np.zeros(n), A_ub=-m, b_ub=q, bounds=(0, None), method="highs")
    return bool(res.status == 0)


def _check(r, m, q) -> None:
    assert r.holds
    assert lcp_residual(m, q, r.z) <= 1e-9 * max(1.0, np.abs(r.z).max())
    assert np.allclose(r.w, m @ r.z + q)
    assert r.relative_residual == lcp_relative_residual(m, q, r.z) <= 1e-9


def _check_certificate(r, m, q) -> None:
    """An independent re-check of a Farkas vector: y >= 0, M'y <= 0, q.y < 0."""
    y = r.infeasibility
    assert r.status is Status.INFEASIBLE and y is not None and y.max() == 1.0
    assert y.min() >= 0.0
    assert np.all(m.T @ y <= 1e-9 * (np.abs(m).T @ y))
    assert q @ y < -1e-9 * (np.abs(q) @ y)


@pytest.mark.parametrize("compiled", [True, False])
def test_p_matrix_lcps_have_the_unique_solution(compiled: bool, rng) -> None:
    for _ in range(200):
        n = int(rng.integers(1, 9))
        a = rng.normal(size=(n, n))
        m = a @ a.T + 0.1 * np.eye(n) + 0.5 * (a - a.T)  # positive definite (not symmetric): P
        q = rng.normal(size=n) * 3
        r = lemke(m, q, compiled=compiled)
        _check(r, m, q)
        sols = all_lcp_solutions(m, q)
        assert len(sols) == 1 and np.allclose(sols[0], r.z, atol=1e-8)


def test_psd_lcps_solve_iff_feasible(rng) -> None:
    solved = rays = 0
    for _ in range(200):
        n = int(rng.integers(2, 7))
        a = rng.normal(size=(n, int(rng.integers(1, n))))
        m = a @ a.T  # symmetric PSD, singular
        q = rng.normal(size=n)
        r = lemke(m, q)
        reference = _feasible(m, q)
        if r.holds:
            _check(r, m, q)
            solved += 1
            assert reference
            qp = solve_lcp(m, q, method="qp")
            assert (
                qp.holds
                and abs(qp.z @ m @ qp.z / 2 + q @ qp.z - (r.z @ m @ r.z / 2 + q @ r.z)) < 1e-6
            )
        else:  # PSD is copositive-plus: the ray's z-part is a certificate
            assert r.status is Status.INFEASIBLE and not r.stats.attempts
            _check_certificate(r, m, q)
            rays += 1
            assert not reference
    assert solved > 20 and rays > 20


def test_copositive_plus_and_degenerate_problems(rng) -> None:
    # strictly positive M are strictly copositive (so copositive-plus, always solvable);
    # sums with skew-symmetric parts stay copositive-plus; degenerate q has zeros and
    # repeated rows, which need the lexicographic rule
    for _ in range(150):
        n = int(rng.integers(2, 8))
        m = rng.uniform(0.1, 1, (n, n))
        q = rng.integers(-2, 3, n).astype(float)
        if rng.uniform() < 0.5:
            s_ = rng.normal(size=(n, n))
            m = m + (s_ - s_.T)
        elif n > 2:  # a repeated row keeps M positive
            m[1] = m[0]
            q[1] = q[0]
        r = lemke(m, q)
        assert r.holds == _feasible(m, q), (m, q)
        if r.holds:
            _check(r, m, q)
        else:
            _check_certificate(r, m, q)


def test_ray_termination_when_there_is_no_solution() -> None:
    m = -np.eye(2)
    q = np.array([1.0, -1.0])
    r = lemke(m, q)
    assert r.status is Status.INFEASIBLE  # M = -I is not copositive, but y = e2 proves it
    _check_certificate(r, m, q)
    assert all_lcp_solutions(m, q) == []


def test_multiple_solutions_are_enumerated() -> None:
    m = np.array([[1.0, 2.0], [2.0, 1.0]])
    q = np.array([-1.0, -1.0])
    sols = all_lcp_solutions(m, q)
    assert len(sols) == 3
    r = lemke(m, q)
    assert any(np.allclose(r.z, s) for s in sols)


def test_compiled_and_python_kernels_agree(rng) -> None:
    for _ in range(100):
        n = int(rng.integers(1, 12))
        a = rng.normal(size=(n, n))
        m = a @ a.T + np.eye(n)
        q = rng.normal(size=n)
        a1, a2 = lemke(m, q), lemke(m, q, compiled=False)
        assert a1.stats.iterations == a2.stats.iterations
        assert np.allclose(a1.z, a2.z, atol=1e-10)


def test_solvers_agree_where_the_solution_is_unique(rng) -> None:
    for _ in range(20):
        n = int(rng.integers(2, 8))
        a = rng.normal(size=(n, n))
        m = a @ a.T + np.eye(n)
        q = rng.normal(size=n)
        ref = lemke(m, q).z
        for method in ("qp", "casadi-qp", "casadi-nlp"):
            r = solve_lcp(m, q, method=method)
            assert r.holds, method
            assert np.allclose(r.z, ref, atol=1e-5), method


def test_iteration_limit_and_bad_input() -> None:
    n = 6
    m = np.eye(n) + np.triu(np.ones((n, n)), 1) * 2  # Murty-type: many pivots
    q = -np.ones(n)
    r = lemke(m, q, max_iterations=1)
    assert r.status is Status.ITERATION_LIMIT
    with pytest.raises(ValidationError, match=r"shape \(2, 2\)"):
        lemke(np.eye(3), np.ones(2))
    with pytest.raises(ValidationError, match="finite"):
        lemke(np.eye(2), [np.nan, 1.0])
    with pytest.raises(ValidationError, match="covering"):
        lemke(np.eye(2), [-1.0, 1.0], covering=[1.0, 0.0])
    with pytest.raises(ValidationError, match="symmetric"):
        solve_lcp([[1.0, 1.0], [0.0, 1.0]], [-1.0, 1.0], method="qp")
    with pytest.raises(ValidationError, match="method"):
        solve_lcp(np.eye(2), [1.0, 1.0], method="pivot")
    with pytest.raises(ValidationError, match="max_size"):
        all_lcp_solutions(np.eye(20), np.ones(20))


def test_results_follow_the_result_protocol() -> None:
    m, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0])
    r = lemke(m, q)
    assert r.status is Status.SOLVED is Status.HOLDS and r.holds and r.decided
    assert r.stats.solver.startswith("lemke/") and r.stats.status == "solved"
    assert r.stats.iterations == 3 and r.stats.seconds >= 0.0
    none = lemke(-np.eye(2), [1.0, -1.0])
    assert not none.holds and none.decided and none.stats.status.startswith("ray termination")
    limit = lemke(np.eye(6) + np.triu(np.ones((6, 6)), 1) * 2, -np.ones(6), max_iterations=1)
    assert limit.status is Status.LIMIT and limit.stats.iterations == 1
    qp = solve_lcp(m, q, method="qp")
    assert qp.holds and qp.stats.solver == "clarabel-qp" and qp.stats.status == "Solved"
    assert qp.stats.iterations > 0 and qp.stats.inaccurate is False
    # an unbounded QP (M = 0, q < 0): no solution; Lemke proves it, after Clarabel
    none = solve_lcp(np.zeros((1, 1)), [-1.0], method="qp")
    assert none.status is Status.INFEASIBLE and "DualInfeasible" in none.stats.status
    assert none.stats.attempts == ("clarabel-qp", "lemke/numba")
    _check_certificate(none, np.zeros((1, 1)), np.array([-1.0]))


def test_old_names_warn() -> None:
    import mechmanip.lcp.complementarity as lcp_module

    with pytest.warns(DeprecationWarning, match="LCPStatus"):
        old = lcp_module.LCPStatus
    assert old is Status and old.SOLVED is Status.HOLDS
    assert old.ITERATION_LIMIT is Status.LIMIT and old.INFEASIBLE is Status.FAILS
    r = lemke(np.eye(2), [-1.0, 2.0])
    with pytest.warns(DeprecationWarning, match="holds"):
        assert r.solved
    with pytest.warns(DeprecationWarning, match="stats.iterations"):
        assert r.iterations == r.stats.iterations
    with pytest.warns(DeprecationWarning, match="stats.solver"):
        assert r.method == r.stats.solver
    with pytest.warns(DeprecationWarning, match="stats.seconds"):
        assert r.seconds == r.stats.seconds


@pytest.mark.parametrize(
    "old,new,value",
    [("max_iter", "max_iterations", 1), ("pivot_tol", "pivot_atol", 1e-3),
     ("tie_tol", "tie_atol", 1e-3)],
)  # fmt: skip
def test_old_keywords_warn_and_still_work(old: str, new: str, value: float) -> None:
    m = np.eye(6) + np.triu(np.ones((6, 6)), 1) * 2
    q = -np.ones(6)
    with pytest.warns(DeprecationWarning, match=f"{old}=.*{new}="):
        r = lemke(m, q, **{old: value})
    ref = lemke(m, q, **{new: value})
    assert r.status is ref.status and np.array_equal(r.z, ref.z)
    with pytest.raises(TypeError, match="unexpected keyword"):
        lemke(m, q, tolerance=1e-3)


def test_the_old_module_path_is_a_warning_alias() -> None:
    import importlib

    old = importlib.import_module("mechmanip.lcp.lemke")
    with pytest.warns(DeprecationWarning, match="complementarity"):
        fn = old.lemke
    assert fn is lemke
