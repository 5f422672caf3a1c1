"""The solver seam: one Clarabel wrapper and one LP wrapper, each with an explicit status map.

Every engine calls Clarabel through :func:`solve_conic` and SciPy's HiGHS
through :func:`solve_lp`. Both map the solver's own status to the package's
:class:`~mechmanip.results.Status` with a table written out here (nothing is
inferred from a string), keep the solver's words in
:class:`~mechmanip.results.SolverStats`, and flag reduced-accuracy answers
(``inaccurate``) so that callers can re-check them strictly and record it.

Solvers are imported on first use, so importing the model stays light.

Examples
--------
>>> import numpy as np
>>> sol = solve_lp([1.0, 1.0], a_ub=[[-1.0, -1.0]], b_ub=[-1.0], bounds=[(0, None)] * 2)
>>> sol.status, round(float(sol.x.sum()), 6), sol.stats.solver
(<Status.HOLDS: 'holds'>, 1.0, 'highs')
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from mechmanip.errors import SolverNotAvailableError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.typing import FloatArray

__all__ = [
    "CLARABEL_STATUS",
    "HIGHS_STATUS",
    "ConicSolution",
    "LPSolution",
    "solve_conic",
    "solve_lp",
]

#: Clarabel's status name -> (mechmanip status, reduced accuracy).
CLARABEL_STATUS: dict[str, tuple[Status, bool]] = {
    "Solved": (Status.OPTIMAL, False),
    "AlmostSolved": (Status.OPTIMAL, True),
    "PrimalInfeasible": (Status.INFEASIBLE, False),
    "AlmostPrimalInfeasible": (Status.INFEASIBLE, True),
    "DualInfeasible": (Status.UNBOUNDED, False),
    "AlmostDualInfeasible": (Status.UNBOUNDED, True),
    "MaxIterations": (Status.LIMIT, False),
    "MaxTime": (Status.LIMIT, False),
    "NumericalError": (Status.SOLVER_ERROR, False),
    "InsufficientProgress": (Status.SOLVER_ERROR, False),
    "Unsolved": (Status.SOLVER_ERROR, False),
    "CallbackTerminated": (Status.SOLVER_ERROR, False),
}

#: scipy.optimize.linprog's status code -> (mechmanip status, reduced accuracy).
#: 0 optimal, 1 iteration limit, 2 infeasible, 3 unbounded, 4 numerical difficulties.
HIGHS_STATUS: dict[int, tuple[Status, bool]] = {
    0: (Status.OPTIMAL, False),
    1: (Status.LIMIT, False),
    2: (Status.INFEASIBLE, False),
    3: (Status.UNBOUNDED, False),
    4: (Status.SOLVER_ERROR, True),
}


@dataclass(frozen=True, slots=True, eq=False)
class ConicSolution:
    """What Clarabel returned for ``min 1/2 x'Px + q'x  s.t.  Ax + s = b, s in K``.

    Attributes
    ----------
    status : Status
        ``OPTIMAL`` (alias of ``HOLDS``), ``INFEASIBLE`` (alias of ``FAILS``),
        ``UNBOUNDED``, ``LIMIT`` or ``SOLVER_ERROR``.
    x, s, z : numpy.ndarray
        Primal, slack and dual vectors (an infeasible solve's ``z`` is its
        certificate, as Clarabel documents).
    objective : float
    stats : SolverStats
        ``solver="clarabel"``, Clarabel's own status word, iterations, seconds,
        and ``inaccurate`` for the ``Almost*`` statuses.

    Examples
    --------
    >>> import clarabel
    >>> from scipy import sparse
    >>> a = sparse.csc_matrix([[1.0], [-1.0]])  # x <= -1 and x >= 1
    >>> sol = solve_conic(sparse.csc_matrix((1, 1)), [1.0], a, [-1.0, -1.0],
    ...                   [clarabel.NonnegativeConeT(2)])
    >>> sol.status, sol.stats.status
    (<Status.FAILS: 'fails'>, 'PrimalInfeasible')
    """

    status: Status
    x: FloatArray
    s: FloatArray
    z: FloatArray
    objective: float
    stats: SolverStats


@dataclass(frozen=True, slots=True, eq=False)
class LPSolution:
    """What HiGHS (through :func:`scipy.optimize.linprog`) returned.

    Attributes
    ----------
    status : Status
        ``OPTIMAL``, ``INFEASIBLE``, ``UNBOUNDED``, ``LIMIT`` or ``SOLVER_ERROR``.
    x : numpy.ndarray or None
        The primal point (``None`` when HiGHS gave none).
    objective : float
        ``nan`` without a point.
    ineqlin, eqlin : numpy.ndarray or None
        Dual values (marginals) of the inequality and equality rows.
    stats : SolverStats

    Examples
    --------
    >>> solve_lp([-1.0], bounds=[(0, None)]).status
    <Status.UNBOUNDED: 'unbounded'>
    """

    status: Status
    x: FloatArray | None
    objective: float
    ineqlin: FloatArray | None
    eqlin: FloatArray | None
    stats: SolverStats


def _clarabel() -> Any:
    try:
        import clarabel
    except ImportError as exc:  # pragma: no cover - clarabel is a dependency
        raise SolverNotAvailableError("Clarabel is not installed (pip install clarabel)") from exc
    return clarabel


def solve_conic(
    p: Any,
    q: ArrayLike,
    a: Any,
    b: ArrayLike,
    cones: Sequence[Any],
    *,
    settings: dict[str, Any] | None = None,
) -> ConicSolution:
    """Solve a conic program with Clarabel and map its status explicitly.

    Parameters
    ----------
    p : scipy.sparse matrix, shape (n, n)
        Upper triangle of the quadratic cost (an all-zero matrix for LPs/SOCPs).
    q : array_like, shape (n,)
    a : scipy.sparse matrix, shape (m, n)
    b : array_like, shape (m,)
    cones : sequence of Clarabel cone objects
        e.g. ``clarabel.NonnegativeConeT(k)``, ``clarabel.SecondOrderConeT(3)``.
    settings : dict, optional
        Attributes of ``clarabel.DefaultSettings`` to set (``verbose`` is False
        unless given).

    Returns
    -------
    ConicSolution

    Raises
    ------
    ValidationError
        When a settings key is not one of Clarabel's.

    Examples
    --------
    >>> import clarabel
    >>> from scipy import sparse
    >>> sol = solve_conic(sparse.csc_matrix((1, 1)), [1.0], sparse.csc_matrix([[-1.0]]),
    ...                   [-2.0], [clarabel.NonnegativeConeT(1)])
    >>> sol.status, round(float(sol.x[0]), 6)
    (<Status.HOLDS: 'holds'>, 2.0)
    """
    clarabel = _clarabel()
    opts = clarabel.DefaultSettings()
    opts.verbose = False
    for key, value in (settings or {}).items():
        if not hasattr(opts, key):
            raise ValidationError(f"Expected a Clarabel setting name, got {key!r}")
        setattr(opts, key, value)
    start = time.perf_counter()
    solver = clarabel.DefaultSolver(
        p, np.asarray(q, dtype=np.float64), a, np.asarray(b, dtype=np.float64), list(cones), opts
    )
    sol = solver.solve()
    seconds = time.perf_counter() - start
    word = str(sol.status)
    status, inaccurate = CLARABEL_STATUS.get(word, (Status.SOLVER_ERROR, False))
    stats = SolverStats("clarabel", word, int(sol.iterations), seconds, inaccurate=inaccurate)
    return ConicSolution(
        status,
        np.asarray(sol.x, dtype=np.float64),
        np.asarray(sol.s, dtype=np.float64),
        np.asarray(sol.z, dtype=np.float64),
        float(sol.obj_val),
        stats,
    )


def solve_lp(
    c: ArrayLike,
    *,
    a_ub: ArrayLike | None = None,
    b_ub: ArrayLike | None = None,
    a_eq: ArrayLike | None = None,
    b_eq: ArrayLike | None = None,
    bounds: Any = (0, None),
    options: dict[str, Any] | None = None,
) -> LPSolution:
    """Solve ``min c'x  s.t.  A_ub x <= b_ub, A_eq x = b_eq, bounds`` with HiGHS.

    Parameters
    ----------
    c : array_like, shape (n,)
    a_ub, b_ub, a_eq, b_eq : array_like, optional
    bounds : sequence or pair
        As :func:`scipy.optimize.linprog` takes them.
    options : dict, optional
        HiGHS options (e.g. ``{"primal_feasibility_tolerance": 1e-10}``).

    Returns
    -------
    LPSolution

    Examples
    --------
    >>> solve_lp([1.0], a_ub=[[1.0]], b_ub=[-1.0], bounds=[(0, None)]).status
    <Status.FAILS: 'fails'>
    """
    from scipy.optimize import linprog

    start = time.perf_counter()
    res = linprog(
        c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=bounds, method="highs",
        options=options or {},
    )  # fmt: skip
    seconds = time.perf_counter() - start
    status, inaccurate = HIGHS_STATUS.get(int(res.status), (Status.SOLVER_ERROR, False))
    stats = SolverStats(
        "highs", str(res.message), int(getattr(res, "nit", 0) or 0), seconds, inaccurate=inaccurate
    )
    x = None if res.x is None else np.asarray(res.x, dtype=np.float64)
    ineq = getattr(res, "ineqlin", None)
    eq = getattr(res, "eqlin", None)
    return LPSolution(
        status,
        x,
        float(res.fun) if res.fun is not None else float("nan"),
        None if ineq is None else np.asarray(ineq.marginals, dtype=np.float64),
        None if eq is None else np.asarray(eq.marginals, dtype=np.float64),
        stats,
    )
