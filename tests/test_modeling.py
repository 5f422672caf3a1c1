"""The cvxpy models give the same decisions as the direct solvers, and users can extend them."""

from __future__ import annotations

import cvxpy as cp
import numpy as np
import pytest

from mechmanip import Contact, ValidationError
from mechmanip.convex.closure import force_closure
from mechmanip.convex.modeling import closure_problem, equilibrium_problem
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.screws import power_covector


def _grasp(rng: np.random.Generator, dim: int, n: int) -> list[Contact]:
    return [
        Contact.from_direction(p, -p + rng.normal(0, 0.5, dim), mu=float(rng.uniform(0, 0.8)))
        for p in rng.normal(size=(n, dim))
    ]


@pytest.mark.parametrize("dim,friction", [(2, "pyramid"), (3, "pyramid"), (3, "cone")])
def test_cvxpy_closure_matches_direct(dim: int, friction: str, rng) -> None:
    compared = 0
    for _ in range(40):
        contacts = _grasp(rng, dim, 3 if dim == 2 else 4)
        direct = force_closure(contacts, friction=friction, edges=6)
        via = force_closure(contacts, friction=friction, edges=6, backend="cvxpy")
        if abs(direct.margin) < 1e-5:
            continue
        compared += 1
        assert via.holds == direct.holds
        assert via.stats.solver.startswith("cvxpy")
        if not via.holds:
            assert via.escape_twist is not None
            if friction == "pyramid":
                assert np.min(via.wrenches.T @ power_covector(via.escape_twist)) >= -1e-6
    assert compared > 25


@pytest.mark.parametrize("dim,friction", [(2, "pyramid"), (3, "pyramid"), (3, "cone")])
def test_cvxpy_equilibrium_matches_direct(dim: int, friction: str, rng) -> None:
    compared = 0
    for _ in range(40):
        contacts = _grasp(rng, dim, int(rng.integers(1, 4)))
        load = rng.normal(size=3 if dim == 2 else 6)
        direct = equilibrium(contacts, load, friction=friction, edges=6)
        via = equilibrium(contacts, load, friction=friction, edges=6, backend="cvxpy")
        if direct.residual < 1e-5 and not direct.holds:
            continue
        compared += 1
        assert via.holds == direct.holds
    assert compared > 25


def test_users_can_add_constraints_to_the_models() -> None:
    feet = [Contact([-1, 0], [0, 1], mu=0.5), Contact([1, 0], [0, 1], mu=0.5)]
    model = equilibrium_problem(feet, [0.0, -2.0, 1.0])  # weight 2 acting at x = -0.5
    # cap each normal force at 1.2: the left foot must carry 1.5, so this is infeasible
    capped = cp.Problem(
        model.problem.objective, [*model.problem.constraints, model.normal_forces <= 1.2]
    )
    capped.solve(solver=cp.CLARABEL)
    assert capped.status == "infeasible"
    model.problem.solve(solver=cp.CLARABEL)
    assert model.problem.status == "optimal"
    assert np.allclose(model.normal_forces.value, [1.5, 0.5], atol=1e-6)
    closure = closure_problem(feet)
    closure.problem.solve(solver=cp.CLARABEL)
    assert closure.problem.status == "infeasible"  # two supports from below never close


def test_unknown_backend_is_rejected() -> None:
    with pytest.raises(ValidationError, match="'direct' or 'cvxpy'"):
        force_closure([Contact([0, 0], [0, 1])], backend="mosek")
    with pytest.raises(ValidationError, match="'direct' or 'cvxpy'"):
        equilibrium([Contact([0, 0], [0, 1])], [0, -1, 0], backend="mosek")
