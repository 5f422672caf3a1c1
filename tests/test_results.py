"""The one result protocol and the solver seam."""

from __future__ import annotations

import clarabel
import numpy as np
import pytest
from scipy import sparse

from mechmanip.errors import ValidationError
from mechmanip.results import (
    CERTIFICATE_NAMES,
    NEGATIVE,
    POSITIVE,
    UNDECIDED,
    Decision,
    SolverStats,
    Status,
)
from mechmanip.solvers import CLARABEL_STATUS, HIGHS_STATUS, solve_conic, solve_lp


def test_groups_partition_the_vocabulary() -> None:
    members = set(Status)
    assert members == POSITIVE | NEGATIVE | UNDECIDED
    assert not (POSITIVE & NEGATIVE) and not (POSITIVE & UNDECIDED) and not (NEGATIVE & UNDECIDED)


@pytest.mark.parametrize(
    ("alias", "canonical"),
    [
        ("CLOSURE", "HOLDS"),
        ("EQUILIBRIUM", "HOLDS"),
        ("SOLVED", "HOLDS"),
        ("FOUND", "HOLDS"),
        ("EXISTS", "HOLDS"),
        ("OPTIMAL", "HOLDS"),
        ("NOT_CLOSURE", "FAILS"),
        ("NO_EQUILIBRIUM", "FAILS"),
        ("INFEASIBLE", "FAILS"),
        ("NO_PATH", "FAILS"),
        ("NONE", "FAILS"),
        ("ITERATION_LIMIT", "LIMIT"),
    ],
)
def test_domain_words_are_aliases(alias: str, canonical: str) -> None:
    assert Status[alias] is Status[canonical]


def test_decision_accessors() -> None:
    assert Status.JAMMED.holds and not Status.FREE.holds
    assert Status.INCONSISTENT.decided and not Status.INACCURATE.decided


def test_decision_mixin_and_deprecated_accessor() -> None:
    from dataclasses import dataclass

    @dataclass(frozen=True)
    class Answer(Decision):
        status: Status
        stats: SolverStats

        @property
        def solved(self) -> bool:
            return self._deprecated_holds("solved")

    yes = Answer(Status.SOLVED, SolverStats("lemke", "solved", 3, 0.1))
    no = Answer(Status.RAY_TERMINATION, SolverStats("lemke", "ray", 3, 0.1))
    assert yes.holds and yes.decided and not no.holds and not no.decided
    with pytest.warns(DeprecationWarning, match="use .holds"):
        assert yes.solved


def test_solver_stats_validation() -> None:
    with pytest.raises(TypeError):
        SolverStats(3, "x")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        SolverStats("x", "y", iterations=1.5)  # type: ignore[arg-type]
    assert SolverStats("a", "b", attempts=["lemke", "qp"]).attempts == ("lemke", "qp")


def test_certificate_names_are_documented() -> None:
    assert {"multipliers", "contact_forces", "escape_twist", "z"} <= set(CERTIFICATE_NAMES)


def test_status_maps_cover_the_solvers_words() -> None:
    words = {
        "Solved", "AlmostSolved", "PrimalInfeasible", "AlmostPrimalInfeasible",
        "DualInfeasible", "AlmostDualInfeasible", "MaxIterations", "MaxTime",
        "NumericalError", "InsufficientProgress",
    }  # fmt: skip
    assert words <= set(CLARABEL_STATUS)
    assert all(inaccurate == w.startswith("Almost") for w, (_, inaccurate) in
               CLARABEL_STATUS.items() if w in words)  # fmt: skip
    assert set(HIGHS_STATUS) == {0, 1, 2, 3, 4}


def test_solve_conic_optimal_infeasible_unbounded() -> None:
    zero = sparse.csc_matrix((1, 1))
    ok = solve_conic(
        zero, [1.0], sparse.csc_matrix([[-1.0]]), [-2.0], [clarabel.NonnegativeConeT(1)]
    )
    assert ok.status is Status.OPTIMAL and ok.x[0] == pytest.approx(2.0)
    assert ok.stats.solver == "clarabel" and ok.stats.status == "Solved" and ok.stats.iterations > 0
    bad = solve_conic(zero, [1.0], sparse.csc_matrix([[1.0], [-1.0]]), [-1.0, -1.0],
                      [clarabel.NonnegativeConeT(2)])  # fmt: skip
    assert bad.status is Status.INFEASIBLE
    free = solve_conic(zero, [1.0], sparse.csc_matrix([[1.0]]), [-1.0],
                       [clarabel.NonnegativeConeT(1)])  # fmt: skip
    assert free.status is Status.UNBOUNDED
    limited = solve_conic(
        sparse.csc_matrix((2, 2)), [1.0, 1.0], sparse.csc_matrix(-np.eye(2)), [0.0, 0.0],
        [clarabel.NonnegativeConeT(2)], settings={"max_iter": 1},
    )  # fmt: skip
    assert limited.status in (Status.LIMIT, Status.OPTIMAL)
    with pytest.raises(ValidationError):
        solve_conic(zero, [1.0], sparse.csc_matrix([[-1.0]]), [-2.0],
                    [clarabel.NonnegativeConeT(1)], settings={"no_such_setting": 1})  # fmt: skip


def test_solve_lp_statuses() -> None:
    ok = solve_lp([1.0, 2.0], a_ub=[[-1.0, -1.0]], b_ub=[-1.0], bounds=[(0, None)] * 2)
    assert ok.status is Status.OPTIMAL and ok.objective == pytest.approx(1.0)
    assert ok.ineqlin is not None and ok.ineqlin[0] == pytest.approx(-1.0)
    assert solve_lp([1.0], a_ub=[[1.0]], b_ub=[-1.0], bounds=[(0, None)]).status is Status.FAILS
    unb = solve_lp([-1.0], bounds=[(0, None)])
    assert unb.status is Status.UNBOUNDED and unb.stats.solver == "highs"
