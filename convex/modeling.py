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
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.statics_results import (
    ClosureResult,
    EquilibriumResult,
    StaticsFrame,
    balanced_result,
    caller_escape,
    cone_escape_to_caller,
    statics_frame,
)
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.screws import power_covector
from mechmanip.tolerances import (
    CVXPY_ACCURACY_STEP,
    CVXPY_ATOL,
    PYRAMID_EDGES,
    RANK_RTOL,
    SCALE_FLOOR,
)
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
    contacts: list[Contact], friction: str, edges: int, inscribed: bool, frame: StaticsFrame
) -> tuple[FloatArray, FloatArray, list[FloatArray], str]:
    """Caller-frame columns, the same about the frame's point with scaled moments, the
    normalised columns of each contact, and the kind of cone (``"rays"`` or ``"soc"``)."""
    if friction == "pyramid":
        w, owner = wrench_matrix(contacts, edges=edges, inscribed=inscribed)
        kind = "rays"
    elif friction == "cone":
        cols = [np.array(c.friction_cone().basis) for c in contacts]
        w = np.hstack(cols)
        owner = np.repeat(np.arange(len(cols)), [b.shape[1] for b in cols])
        kind = "soc"
    else:
        raise ValidationError(f"Expected friction to be 'pyramid' or 'cone', got {friction!r}")
    wn = frame.normalise(w, owner, contacts)
    return w, wn, [wn[:, owner == i] for i in range(len(contacts))], kind


def _frame(
    items: list[Contact],
    origin: ArrayLike | None,
    length_scale: float | None,
    torque_scale: float | None,
) -> StaticsFrame:
    if torque_scale is not None:
        if length_scale is not None and length_scale != torque_scale:
            raise ValidationError("Expected one of length_scale and torque_scale, got both")
        length_scale = as_positive(torque_scale, name="torque_scale")
    return statics_frame(items, origin=origin, length_scale=length_scale)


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
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    torque_scale: float | None = None,
) -> ClosureProblem:
    """Build the force-closure problem (def. 7.1) as a cvxpy problem.

    Pyramid: ``max s`` s.t. ``W k = 0``, ``k >= s``, ``sum k = 1``, ``s <= 1``.
    Exact cones: ``max s`` s.t. ``sum B_i y_i = 0``, ``y_i0 - |y_i[1:]| >= s``,
    ``sum y_i0 = 1``, ``s <= 1``. ``W`` (the problem's ``wrenches``) is formed
    about the contacts' centroid (or ``origin``) with moments divided by
    ``length_scale`` (default: the largest distance from that point to a
    contact; ``torque_scale`` is its former name), so that the problem is
    well scaled wherever the grasp is and in any units.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> len(closure_problem([Contact([0, 0], [0, 1])]).forces)
    1
    """
    cp = _cvxpy()
    items = validate_contacts(contacts)
    frame = _frame(items, origin, length_scale, torque_scale)
    _, w, blocks, kind = _blocks(items, friction, edges, inscribed, frame)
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


def _tight(atol: float) -> dict[str, float]:
    """Clarabel's settings for an answer accurate to ``atol`` (feasibility and gaps)."""
    return {"tol_feas": atol, "tol_gap_abs": atol, "tol_gap_rel": atol}


def _solve(problem: Any, solver: str, accuracy: float) -> None:
    """Solve with Clarabel at ``accuracy``, or with another solver at its defaults.

    cvxpy's "Solution may be inaccurate" warning is not passed on: the status
    (``optimal_inaccurate``) is recorded in the result's stats, and the answer
    is re-checked (and retried tighter, or decided by the direct solvers) by
    the caller.
    """
    with warnings.catch_warnings():
        warnings.filterwarnings(
            "ignore", message="Solution may be inaccurate", category=UserWarning
        )
        if solver.upper() == "CLARABEL":
            problem.solve(solver=solver, **_tight(accuracy))
        else:
            problem.solve(solver=solver)


def solve_closure_cvxpy(
    contacts: Sequence[Contact],
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    torque_scale: float | None = None,
    atol: float = CVXPY_ATOL,
    rtol: float = RANK_RTOL,
    solver: str = "CLARABEL",
) -> ClosureResult:
    """Decide force closure through cvxpy; the certificate is re-checked like the fast path's.

    ``atol`` is looser than the fast path's because conic solvers are accurate
    to about ``1e-8``; decisions agree away from margins below it. Clarabel is
    asked for ``atol / 100``. The problem is formed as in :func:`closure_problem`;
    the escape twist is reported (and re-checked) in the caller's frame.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> solve_closure_cvxpy([Contact([0, 0], [0, 1])]).holds
    False
    """
    cp = _cvxpy()
    start = time.perf_counter()
    items = validate_contacts(contacts)
    frame = _frame(items, origin, length_scale, torque_scale)
    w_caller, _, _, _ = _blocks(items, friction, edges, inscribed, frame)
    model = closure_problem(
        items, friction=friction, edges=edges, inscribed=inscribed, origin=frame.point,
        length_scale=frame.length,
    )  # fmt: skip
    _solve(model.problem, solver, atol / 100.0)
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
            Status.HOLDS, depth, frozen_copy(w_caller), owner, frozen_copy(k), None, rank, stats,
            frame.point, frame.length,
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
        _solve(escape, solver, atol / 100.0)
        if escape.status not in ("optimal", "optimal_inaccurate"):
            raise SolverError(f"cvxpy ({solver}) failed on the escape problem: {escape.status}")
        t = np.asarray(t_var.value, dtype=np.float64)
    norm = float(np.linalg.norm(t))
    if norm == 0.0:
        raise CertificateError("cvxpy closure: the dual gave no escape twist")
    t = t / norm + 0.0
    _check_escape(w, model.forces, t, friction, 1e3 * atol * scale)
    if friction == "pyramid":
        twist = caller_escape(frame, t, w_caller, w, 1e3 * atol)
    else:
        blocks_c = [w_caller[:, owner == i] for i in range(len(items))]
        blocks_n = [w[:, owner == i] for i in range(len(items))]
        u = cone_escape_to_caller(frame, t, blocks_c, blocks_n, 1e3 * atol, "cvxpy closure")
        twist = frozen_copy(power_covector(u))
    return ClosureResult(
        Status.FAILS, min(depth, 0.0), frozen_copy(w_caller), owner, None, twist, rank, stats,
        frame.point, frame.length,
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
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
) -> EquilibriumProblem:
    """Build static equilibrium (section 6.5) as a cvxpy feasibility problem.

    ``load`` has its moment about the coordinate origin; the problem's
    ``wrenches`` and ``load`` are about the contacts' centroid (or ``origin``)
    with moments divided by ``length_scale`` (default: the largest distance
    from that point to a contact), so that it is well scaled anywhere and in
    any units. The force variables are the caller's (generator multipliers or
    cone coordinates).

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
    frame = statics_frame(items, origin=origin, length_scale=length_scale)
    _, w, blocks, kind = _blocks(items, friction, edges, inscribed, frame)
    wl = frame.normalise_load(w0)
    forces = [cp.Variable(b.shape[1], name=f"contact{i}") for i, b in enumerate(blocks)]
    total = sum(b @ f for b, f in zip(blocks, forces, strict=True))
    constraints = [total + wl == 0]
    if kind == "rays":
        constraints += [f >= 0 for f in forces]
        normals = cp.hstack([cp.sum(f) for f in forces])  # every generator has unit normal part
    else:
        constraints += [f >= 0 if f.shape[0] == 1 else cp.SOC(f[0], f[1:]) for f in forces]
        normals = cp.hstack([f[0] for f in forces])
    problem = cp.Problem(cp.Minimize(0), constraints)
    return EquilibriumProblem(problem, forces, normals, frozen_copy(w), frozen_copy(wl))


#: Clarabel accuracies tried in turn by :func:`solve_equilibrium_cvxpy` (fractions of ``atol``).
_ACCURACY_STEPS = (CVXPY_ACCURACY_STEP, CVXPY_ACCURACY_STEP**2)


def solve_equilibrium_cvxpy(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    atol: float = CVXPY_ATOL,
    solver: str = "CLARABEL",
) -> EquilibriumResult:
    """Decide equilibrium through cvxpy, as the distance ``min |W k + load|`` over the cones.

    The distance is posed as ``min s : |W k + load| <= s`` on the normalised
    data of :func:`equilibrium_problem`; Clarabel is asked for an accuracy of
    ``atol / 100`` and, when the answer does not re-check, ``atol / 1e4``
    (``stats.attempts`` lists the accuracies tried). No equilibrium is proved by
    the dual of the distance constraint, a twist reported (and re-checked) in
    the caller's frame.

    Raises
    ------
    CertificateError, SolverError
        When no accuracy gives an answer that re-checks
        (:func:`~mechmanip.convex.static_equilibrium.equilibrium` then falls
        back to the direct solvers).

    Examples
    --------
    >>> from mechmanip import Contact
    >>> solve_equilibrium_cvxpy([Contact([0, 0], [0, 1])], [0.0, 1.0, 0.0]).holds
    False
    """
    cp = _cvxpy()
    start = time.perf_counter()
    items = validate_contacts(contacts)
    d = 3 if items[0].dim == 2 else 6
    w0 = as_vector(np.asarray(load, dtype=np.float64), d, name="load")
    frame = statics_frame(items, origin=origin, length_scale=length_scale)
    w_caller, _, _, _ = _blocks(items, friction, edges, inscribed, frame)
    model = equilibrium_problem(
        items, w0, friction=friction, edges=edges, inscribed=inscribed, origin=frame.point,
        length_scale=frame.length,
    )  # fmt: skip
    w, wl = np.array(model.wrenches), np.array(model.load)
    owner = np.concatenate(
        [np.full(f.shape[0], i, dtype=np.int64) for i, f in enumerate(model.forces)]
    )
    total = sum(w[:, _slice(model.forces, i)] @ f for i, f in enumerate(model.forces))
    s = cp.Variable(name="distance")
    dist = cp.SOC(s, total + wl)
    distance = cp.Problem(cp.Minimize(s), [dist, *model.problem.constraints[1:]])
    scale = max(float(np.abs(w).max()), float(np.abs(wl).max()), SCALE_FLOOR)
    tried: list[str] = []
    failure = "no attempt"
    for step in _ACCURACY_STEPS if solver.upper() == "CLARABEL" else (1.0,):
        accuracy = atol * step
        tried.append(f"cvxpy/{solver.lower()}@{accuracy:.0e}")
        _solve(distance, solver, accuracy)
        if distance.status not in ("optimal", "optimal_inaccurate"):
            failure = f"status {distance.status}"
            continue
        st = _stats(distance, solver, start)
        stats = SolverStats(
            st.solver, st.status, st.iterations, st.seconds, tuple(tried), st.inaccurate
        )
        k = np.concatenate([np.asarray(f.value, dtype=np.float64) for f in model.forces])
        if friction == "pyramid":
            k = np.maximum(k, 0.0)
        r = w @ k + wl
        res = math.sqrt(float(r @ r))
        try:
            if res <= atol * scale:
                tol = 10.0 * atol * max(1.0, float(len(k)))
                return balanced_result(
                    items, frame, k, w_caller, w0, owner, res, tol, stats, atol / 100.0
                )
            z = r if dist.dual_value is None else np.asarray(dist.dual_value[1]).ravel()
            twist = _equilibrium_escape(frame, friction, model.forces, w, wl, w_caller, owner,
                                        [z, r], atol * scale, 10.0 * atol)  # fmt: skip
        except CertificateError as exc:
            failure = str(exc)
            continue
        if float(w0 @ power_covector(twist)) <= 0.0:
            failure = "the load does no work on the caller-frame twist"
            continue
        return EquilibriumResult(
            Status.FAILS, frozen_copy(w0), None, None, None, twist, res,
            frozen_copy(w_caller), owner, stats, frame.point, frame.length,
        )  # fmt: skip
    raise CertificateError(f"cvxpy ({solver}) equilibrium: no accuracy re-checked ({failure})")


def _equilibrium_escape(
    frame: StaticsFrame,
    friction: str,
    forces: list[Any],
    w: FloatArray,
    wl: FloatArray,
    w_caller: FloatArray,
    owner: Any,
    candidates: list[FloatArray],
    tol: float,
    caller_tol: float,
) -> FloatArray:
    """The first candidate direction ``u`` (the distance constraint's dual, then the
    residual) with ``W^T u`` in the dual cones and ``load . u > 0``, as a caller-frame twist."""
    failure = "no candidate"
    for z in candidates:
        norm = float(np.linalg.norm(z))
        if not norm > 0.0:
            continue
        u = np.asarray(z, dtype=np.float64) / norm
        try:
            _check_escape(w, forces, u, friction, tol)
            if float(wl @ u) <= 0.0:
                raise CertificateError("cvxpy equilibrium: the load does no work on the twist")
            if friction == "pyramid":
                return caller_escape(frame, u, w_caller, w, caller_tol)
            n = int(owner.max()) + 1
            blocks_c = [w_caller[:, owner == i] for i in range(n)]
            blocks_n = [w[:, owner == i] for i in range(n)]
            t = cone_escape_to_caller(frame, u, blocks_c, blocks_n, caller_tol, "cvxpy equilibrium")
            return frozen_copy(power_covector(t))
        except CertificateError as exc:
            failure = str(exc)
    raise CertificateError(failure)


def _slice(forces: list[Any], i: int) -> slice:
    start = sum(f.shape[0] for f in forces[:i])
    return slice(start, start + forces[i].shape[0])
