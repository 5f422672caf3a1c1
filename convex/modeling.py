"""The closure and equilibrium problems as cvxpy problems, for users who add constraints.

The fast paths of :mod:`mechmanip.convex.closure` and
:mod:`mechmanip.convex.static_equilibrium` call NNLS and Clarabel directly. The same
problems are built here with cvxpy, so that a user can add constraints (force
limits, a preferred contact, an objective) and solve with any cvxpy solver;
``backend="cvxpy"`` in :func:`force_closure` and :func:`equilibrium` solves these
problems and gives the same decisions.

Never build these inside a hot loop: building a cvxpy problem costs about a
millisecond.

Examples
--------
>>> import cvxpy as cp
>>> from mechmanip import Contact
>>> from mechmanip.convex.modeling import equilibrium_problem
>>> feet = [Contact([-1, 0], [0, 1], mu=0.5), Contact([1, 0], [0, 1], mu=0.5)]
>>> model = equilibrium_problem(feet, [0.0, -2.0, 0.0])
>>> # minimise the larger normal force, then solve
>>> normals = model.normal_forces
>>> problem = cp.Problem(cp.Minimize(cp.max(normals)), model.problem.constraints)
>>> round(float(problem.solve(solver=cp.CLARABEL)), 6)
1.0
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.statics_results import (
    ClosureResult,
    EquilibriumResult,
    cone_blocks,
    per_contact_wrenches,
    scale_moments,
)
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.screws import power_covector
from mechmanip.tolerances import CVXPY_ATOL, PYRAMID_EDGES, RANK_RTOL, SCALE_FLOOR
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, as_vector, frozen_copy

__all__ = [
    "ClosureProblem",
    "EquilibriumProblem",
    "closure_problem",
    "equilibrium_problem",
    "solve_closure_cvxpy",
    "solve_equilibrium_cvxpy",
]


def _stats(problem: Any, solver: str, start: float) -> SolverStats:
    """cvxpy's report: its status word (``optimal``, ``optimal_inaccurate``, ...) and iterations."""
    status = str(problem.status)
    iterations = getattr(problem.solver_stats, "num_iters", None) or 0
    return SolverStats(
        f"cvxpy/{solver.lower()}", status, int(iterations), time.perf_counter() - start,
        inaccurate=status.endswith("_inaccurate"),
    )  # fmt: skip


def _cvxpy() -> Any:
    try:
        import cvxpy as cp
    except ImportError as exc:  # pragma: no cover - cvxpy is a runtime dependency
        from mechmanip.errors import SolverNotAvailableError

        raise SolverNotAvailableError("cvxpy is required for backend='cvxpy'") from exc
    return cp


def _blocks(
    contacts: list[Contact], friction: str, edges: int, inscribed: bool, torque_scale: float
) -> tuple[FloatArray, list[FloatArray], str]:
    if friction == "pyramid":
        w, owner = wrench_matrix(contacts, edges=edges, inscribed=inscribed)
        w = scale_moments(w, torque_scale)
        return w, [w[:, owner == i] for i in range(len(contacts))], "rays"
    if friction == "cone":
        blocks = cone_blocks(contacts, torque_scale)
        return np.hstack(blocks), blocks, "soc"
    raise ValidationError(f"Expected friction to be 'pyramid' or 'cone', got {friction!r}")


@dataclass(frozen=True, slots=True, eq=False)
class ClosureProblem:
    """``max s`` over unit-total contact forces summing to zero wrench, each at depth >= ``s``.

    Attributes
    ----------
    problem : cvxpy.Problem
    forces : list of cvxpy.Variable
        One per contact: generator multipliers (pyramid) or cone coordinates (exact).
    depth : cvxpy.Variable
        ``s``: closure holds iff its optimum is positive and ``rank W = d``.
    wrenches : numpy.ndarray
        The ``W`` (or stacked cone bases) used.
    balance : cvxpy.Constraint
        ``W k = 0``; its dual value gives the escape twist when closure fails.

    Examples
    --------
    >>> import cvxpy as cp
    >>> from mechmanip import Contact
    >>> pair = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
    >>> closure_problem(pair).problem.solve(solver=cp.CLARABEL) > 0
    True
    """

    problem: Any
    forces: list[Any]
    depth: Any
    wrenches: FloatArray
    balance: Any


def closure_problem(
    contacts: Sequence[Contact],
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    torque_scale: float = 1.0,
) -> ClosureProblem:
    """Build the force-closure problem (def. 7.1) as a cvxpy problem.

    Pyramid: ``max s`` s.t. ``W k = 0``, ``k >= s``, ``sum k = 1``, ``s <= 1``.
    Exact cones: ``max s`` s.t. ``sum B_i y_i = 0``, ``y_i0 - |y_i[1:]| >= s``,
    ``sum y_i0 = 1``, ``s <= 1``.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> len(closure_problem([Contact([0, 0], [0, 1])]).forces)
    1
    """
    cp = _cvxpy()
    items = validate_contacts(contacts)
    scale = as_positive(torque_scale, name="torque_scale")
    w, blocks, kind = _blocks(items, friction, edges, inscribed, scale)
    s = cp.Variable(name="depth")
    forces = [cp.Variable(b.shape[1], name=f"contact{i}") for i, b in enumerate(blocks)]
    total = sum(b @ f for b, f in zip(blocks, forces, strict=True))
    balance = total == 0
    constraints = [balance, s <= 1]
    if kind == "rays":
        constraints += [f >= s for f in forces]
        constraints.append(sum(cp.sum(f) for f in forces) == 1)
    else:
        for f in forces:
            if f.shape[0] == 1:
                constraints.append(f >= s)
            else:
                constraints.append(cp.SOC(f[0] - s, f[1:]))
        constraints.append(sum(f[0] for f in forces) == 1)
    problem = cp.Problem(cp.Maximize(s), constraints)
    return ClosureProblem(problem, forces, s, frozen_copy(w), balance)


def solve_closure_cvxpy(
    contacts: Sequence[Contact],
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    torque_scale: float = 1.0,
    atol: float = CVXPY_ATOL,
    rtol: float = RANK_RTOL,
    solver: str = "CLARABEL",
) -> ClosureResult:
    """Decide force closure through cvxpy; the certificate is re-checked like the fast path's.

    ``atol`` is looser than the fast path's because conic solvers are accurate
    to about ``1e-8``; decisions agree away from margins below it.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> solve_closure_cvxpy([Contact([0, 0], [0, 1])]).holds
    False
    """
    cp = _cvxpy()
    start = time.perf_counter()
    model = closure_problem(
        contacts, friction=friction, edges=edges, inscribed=inscribed, torque_scale=torque_scale
    )
    model.problem.solve(solver=solver)
    status = model.problem.status
    if status not in ("optimal", "optimal_inaccurate", "infeasible", "infeasible_inaccurate"):
        raise SolverError(f"cvxpy ({solver}) failed on the closure problem: {status}")
    w = np.array(model.wrenches)
    d = w.shape[0]
    owner = np.concatenate(
        [np.full(f.shape[0], i, dtype=np.int64) for i, f in enumerate(model.forces)]
    )
    sv = np.linalg.svd(w, compute_uv=False)
    rank = int(np.sum(sv > rtol * float(sv[0])))
    depth = float(model.depth.value) if status.startswith("optimal") else -math.inf
    stats = _stats(model.problem, solver, start)
    scale = max(float(np.abs(w).max()), SCALE_FLOOR)
    if depth > atol and rank == d:
        k = np.concatenate([np.asarray(f.value, dtype=np.float64) for f in model.forces])
        if float(np.linalg.norm(w @ k)) > 1e3 * atol * scale:
            raise CertificateError("cvxpy closure: the multipliers do not balance")
        return ClosureResult(
            Status.HOLDS, depth, frozen_copy(w), owner, frozen_copy(k), None, rank, stats,
        )  # fmt: skip
    if rank < d:
        t = np.linalg.svd(w.T)[2][-1]
    else:  # Gordan: a twist on which every contact wrench does non-negative power
        t_var = cp.Variable(d)
        powers = [w[:, _slice(model.forces, i)].T @ t_var for i in range(len(model.forces))]
        cones = [
            p >= 0 if friction == "pyramid" or p.shape[0] == 1 else cp.SOC(p[0], p[1:])
            for p in powers
        ]
        escape = cp.Problem(cp.Maximize(sum(p[0] for p in powers)), [*cones, cp.abs(t_var) <= 1])
        escape.solve(solver=solver)
        if escape.status not in ("optimal", "optimal_inaccurate"):
            raise SolverError(f"cvxpy ({solver}) failed on the escape problem: {escape.status}")
        t = np.asarray(t_var.value, dtype=np.float64)
    norm = float(np.linalg.norm(t))
    if norm == 0.0:
        raise CertificateError("cvxpy closure: the dual gave no escape twist")
    t = t / norm + 0.0
    _check_escape(w, model.forces, t, friction, 1e3 * atol * scale)
    return ClosureResult(
        Status.FAILS, min(depth, 0.0), frozen_copy(w), owner, None,
        frozen_copy(power_covector(t)), rank, stats,
    )  # fmt: skip


def _check_escape(
    w: FloatArray, forces: list[Any], t: FloatArray, friction: str, tol: float
) -> None:
    offset = 0
    for i, f in enumerate(forces):
        m = f.shape[0]
        u = w[:, offset : offset + m].T @ t
        offset += m
        gap = (
            float(u.min())
            if friction == "pyramid" or m == 1
            else float(u[0] - np.linalg.norm(u[1:]))
        )
        if gap < -tol:
            raise CertificateError(
                f"cvxpy: the escape twist fails its check at contact {i} ({gap:.3g})"
            )


@dataclass(frozen=True, slots=True, eq=False)
class EquilibriumProblem:
    """Contact forces balancing a load, as a cvxpy feasibility problem.

    Attributes
    ----------
    problem : cvxpy.Problem
        ``find forces`` s.t. the contact wrenches cancel the load, forces in their cones.
    forces : list of cvxpy.Variable
        One per contact (generator multipliers or cone coordinates).
    normal_forces : cvxpy.Expression
        The normal force of each contact (a vector of length ``n``).
    wrenches : numpy.ndarray
    load : numpy.ndarray

    Examples
    --------
    >>> from mechmanip import Contact
    >>> model = equilibrium_problem([Contact([0, 0], [0, 1])], [0.0, -1.0, 0.0])
    >>> model.normal_forces.shape
    (1,)
    """

    problem: Any
    forces: list[Any]
    normal_forces: Any
    wrenches: FloatArray
    load: FloatArray


def equilibrium_problem(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
) -> EquilibriumProblem:
    """Build static equilibrium (section 6.5) as a cvxpy feasibility problem.

    Examples
    --------
    >>> import cvxpy as cp
    >>> from mechmanip import Contact
    >>> model = equilibrium_problem([Contact([0, 0], [0, 1])], [0.0, -1.0, 0.0])
    >>> model.problem.solve(solver=cp.CLARABEL)
    0.0
    """
    cp = _cvxpy()
    items = validate_contacts(contacts)
    d = 3 if items[0].dim == 2 else 6
    w0 = as_vector(np.asarray(load, dtype=np.float64), d, name="load")
    w, blocks, kind = _blocks(items, friction, edges, inscribed, 1.0)
    forces = [cp.Variable(b.shape[1], name=f"contact{i}") for i, b in enumerate(blocks)]
    total = sum(b @ f for b, f in zip(blocks, forces, strict=True))
    constraints = [total + w0 == 0]
    if kind == "rays":
        constraints += [f >= 0 for f in forces]
        normals = cp.hstack([cp.sum(f) for f in forces])  # every generator has unit normal part
    else:
        constraints += [f >= 0 if f.shape[0] == 1 else cp.SOC(f[0], f[1:]) for f in forces]
        normals = cp.hstack([f[0] for f in forces])
    problem = cp.Problem(cp.Minimize(0), constraints)
    return EquilibriumProblem(problem, forces, normals, frozen_copy(w), frozen_copy(w0))


def solve_equilibrium_cvxpy(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    atol: float = CVXPY_ATOL,
    solver: str = "CLARABEL",
) -> EquilibriumResult:
    """Decide equilibrium through cvxpy, as the distance ``min |W k + load|`` over the cones.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> solve_equilibrium_cvxpy([Contact([0, 0], [0, 1])], [0.0, 1.0, 0.0]).holds
    False
    """
    cp = _cvxpy()
    start = time.perf_counter()
    items = validate_contacts(contacts)
    model = equilibrium_problem(items, load, friction=friction, edges=edges, inscribed=inscribed)
    w, w0 = np.array(model.wrenches), np.array(model.load)
    total = sum(w[:, _slice(model.forces, i)] @ f for i, f in enumerate(model.forces))
    distance = cp.Problem(cp.Minimize(cp.norm(total + w0)), model.problem.constraints[1:])
    distance.solve(solver=solver)
    if distance.status not in ("optimal", "optimal_inaccurate"):
        raise SolverError(f"cvxpy ({solver}) failed on the equilibrium problem: {distance.status}")
    k = np.concatenate([np.asarray(f.value, dtype=np.float64) for f in model.forces])
    owner = np.concatenate(
        [np.full(f.shape[0], i, dtype=np.int64) for i, f in enumerate(model.forces)]
    )
    r = w @ k + w0
    res = math.sqrt(float(r @ r))
    scale = max(float(np.abs(w).max()), float(np.abs(w0).max()), SCALE_FLOOR)
    stats = _stats(distance, solver, start)
    if res <= atol * scale:
        forces, wrenches = per_contact_wrenches(w, owner, k, len(items), items[0].dim)
        return EquilibriumResult(
            Status.HOLDS, frozen_copy(w0), frozen_copy(k), frozen_copy(forces),
            frozen_copy(wrenches), None, res, frozen_copy(w), owner, stats,
        )  # fmt: skip
    t = r / res + 0.0
    _check_escape(w, model.forces, t, friction, 1e3 * atol * scale)
    if float(w0 @ t) <= 0.0:
        raise CertificateError("cvxpy equilibrium: the load does no work on the twist")
    return EquilibriumResult(
        Status.FAILS, frozen_copy(w0), None, None, None,
        frozen_copy(power_covector(t)), res, frozen_copy(w), owner, stats,
    )  # fmt: skip


def _slice(forces: list[Any], i: int) -> slice:
    start = sum(f.shape[0] for f in forces[:i])
    return slice(start, start + forces[i].shape[0])
