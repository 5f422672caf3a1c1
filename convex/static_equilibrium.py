"""Static equilibrium with frictional contacts (Mason 2001, section 6.5).

Can the contacts balance a given load? With pyramid (or exact planar)
friction cones the question is whether ``-load`` lies in ``pos(W)``; with
exact second-order cones it is a conic feasibility problem solved by
Clarabel. Either way the answer carries its proof:

* **equilibrium**: non-negative generator multipliers ``k`` (or cone forces)
  with ``W k + load = 0``, summed into one force per contact;
* **no equilibrium**: a twist ``t`` on which every wrench any contact can
  apply does non-negative power (``W^T t >= 0``) while the load does positive
  power (``load . t > 0``): the contacts cannot keep the load from moving the
  body along ``t`` (Farkas's lemma).

Examples
--------
A block resting on two supports holds its weight:

>>> from mechmanip import Contact
>>> from mechmanip.convex.static_equilibrium import equilibrium
>>> supports = [Contact([-1, 0], [0, 1], mu=0.3), Contact([1, 0], [0, 1], mu=0.3)]
>>> result = equilibrium(supports, [0.0, -2.0, 0.0])
>>> result.holds, result.contact_forces.sum(axis=0).round(12) + 0.0
(True, array([0., 2.]))

The forces are one balancing choice: two frictional supports can also squeeze
each other, so the individual forces are not unique (section 6.5, example 2).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.nnls import nnls_checked
from mechmanip.convex.statics_results import EquilibriumResult, per_contact_wrenches
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.screws import power_covector
from mechmanip.solvers import LPSolution, solve_lp
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    INTERIOR_POINT_ATOL,
    PYRAMID_EDGES,
    SCALE_FLOOR,
)
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["EquilibriumResult", "equilibrium"]

# EquilibriumStatus is now the one vocabulary mechmanip.results.Status (EQUILIBRIUM is
# HOLDS, NO_EQUILIBRIUM is FAILS); the old name stays for one release and warns.
__getattr__ = module_getattr(
    "mechmanip.convex.static_equilibrium", {"EquilibriumStatus": ("mechmanip.results", "Status")}
)


def _stats(solver: str, status: str, start: float) -> SolverStats:
    return SolverStats(solver, status, 0, time.perf_counter() - start)


def _elapsed(stats: SolverStats, start: float) -> SolverStats:
    """A solver's own report with the wall time of the whole decision."""
    return SolverStats(
        stats.solver, stats.status, stats.iterations, time.perf_counter() - start,
        stats.attempts, stats.inaccurate,
    )  # fmt: skip


def _lp_stats(sol: LPSolution, start: float) -> SolverStats:
    s = sol.stats
    return SolverStats(
        "highs", s.status, s.iterations, time.perf_counter() - start, ("nnls", "highs"),
        s.inaccurate,
    )  # fmt: skip


def _check_infeasible(w: FloatArray, load: FloatArray, t: FloatArray, tol: float) -> FloatArray:
    t = t / float(np.linalg.norm(t)) + 0.0
    if float((w.T @ t).min()) < -tol or float(load @ t) <= 0.0:
        raise CertificateError(
            "equilibrium: the infeasibility twist failed its check "
            f"(min W^T t = {float((w.T @ t).min()):.3g}, load . t = {float(load @ t):.3g})"
        )
    return t


def _equilibrium_pyramid(
    items: list[Contact],
    load: FloatArray,
    *,
    edges: int,
    inscribed: bool,
    atol: float,
    start: float,
) -> EquilibriumResult:
    w, owner = wrench_matrix(items, edges=edges, inscribed=inscribed)
    scale = max(float(np.abs(w).max()), float(np.abs(load).max()), SCALE_FLOOR)
    tol = atol * scale * max(1.0, float(w.shape[1]))
    try:
        k = nnls_checked(w, -load)
    except SolverError:
        return _equilibrium_lp(items, load, w, owner, tol=tol, start=start)
    r = w @ k + load
    res = math.sqrt(float(r @ r))
    if res > tol and (float((w.T @ r).min()) < -tol * res or float(load @ r) <= 0.0):
        # a residual too small to give a clean certificate: decide by LP
        return _equilibrium_lp(items, load, w, owner, tol=tol, start=start)
    if res <= tol:
        forces, wrenches = per_contact_wrenches(w, owner, k, len(items), items[0].dim)
        return EquilibriumResult(
            Status.HOLDS, frozen_copy(load), frozen_copy(k), frozen_copy(forces),
            frozen_copy(wrenches), None, res, frozen_copy(w), owner,
            _stats("nnls", "solved", start),
        )  # fmt: skip
    t = _check_infeasible(w, load, r, tol)
    return EquilibriumResult(
        Status.FAILS, frozen_copy(load), None, None, None,
        frozen_copy(power_covector(t)), res,
        frozen_copy(w), owner, _stats("nnls", "solved", start),
    )  # fmt: skip


def _equilibrium_lp(
    items: list[Contact],
    load: FloatArray,
    w: FloatArray,
    owner: IntArray,
    *,
    tol: float,
    start: float,
) -> EquilibriumResult:
    """Decide ``-load in pos(W)`` by LP (HiGHS) near the boundary where NNLS is ambiguous.

    The escape LP ``max load . u : W^T u >= 0, |u|_inf <= 1`` is solved: its optimum is 0 exactly
    when equilibrium holds (Farkas), and then the forces come from
    ``min |W k + load|_1, k >= 0``.
    """
    d, m = w.shape
    escape = solve_lp(-load, a_ub=-w.T, b_ub=np.zeros(m), bounds=[(-1.0, 1.0)] * d)
    if escape.status is not Status.OPTIMAL or escape.x is None:
        raise SolverError(f"equilibrium: HiGHS failed on the escape LP ({escape.stats.status})")
    u = escape.x
    if -escape.objective > tol and np.any(u):
        t = _check_infeasible(w, load, u, tol * math.sqrt(d))
        return EquilibriumResult(
            Status.FAILS, frozen_copy(load), None, None, None,
            frozen_copy(power_covector(t)), math.nan, frozen_copy(w), owner,
            _lp_stats(escape, start),
        )  # fmt: skip
    cost = np.concatenate([np.zeros(m), np.ones(2 * d)])
    balance = solve_lp(
        cost, a_eq=np.hstack([w, np.eye(d), -np.eye(d)]), b_eq=-load, bounds=(0.0, None)
    )
    if balance.status is not Status.OPTIMAL or balance.x is None:
        raise SolverError(f"equilibrium: HiGHS failed on the balance LP ({balance.stats.status})")
    k = np.asarray(balance.x[:m], dtype=np.float64)
    r = w @ k + load
    res = math.sqrt(float(r @ r))
    if res > 10.0 * tol or float(k.min(initial=0.0)) < -tol:
        raise CertificateError(
            f"equilibrium: the LP forces leave a residual of {res:.3g} or are negative"
        )
    forces, wrenches = per_contact_wrenches(w, owner, k, len(items), items[0].dim)
    return EquilibriumResult(
        Status.HOLDS, frozen_copy(load), frozen_copy(k), frozen_copy(forces),
        frozen_copy(wrenches), None, res, frozen_copy(w), owner, _lp_stats(balance, start),
    )  # fmt: skip


def _equilibrium_cone(
    items: list[Contact], load: FloatArray, *, cone_atol: float, start: float
) -> EquilibriumResult:
    from mechmanip.convex.socp import project_onto_cone_sum

    blocks = [np.array(c.friction_cone().basis) for c in items]
    b_all = np.hstack(blocks)
    sizes = [b.shape[1] for b in blocks]
    owner = np.repeat(np.arange(len(items), dtype=np.int64), sizes)
    proj = project_onto_cone_sum(blocks, -load)
    scale = max(float(np.abs(b_all).max()), float(np.abs(load).max()), SCALE_FLOOR)
    tol = cone_atol * scale * len(blocks)
    if proj.distance <= tol:
        y = np.array(proj.forces)
        forces, wrenches = per_contact_wrenches(b_all, owner, y, len(items), items[0].dim)
        return EquilibriumResult(
            Status.HOLDS, frozen_copy(load), frozen_copy(y), frozen_copy(forces),
            frozen_copy(wrenches), None, proj.distance, frozen_copy(b_all), owner,
            _elapsed(proj.stats, start),
        )  # fmt: skip
    t = np.array(proj.separating)
    for i, b in enumerate(blocks):
        u = b.T @ t
        gap = float(u[0] - (np.linalg.norm(u[1:]) if u.size > 1 else 0.0))
        if gap < -tol:
            raise CertificateError(f"equilibrium (exact cones): twist check failed at contact {i}")
    if float(load @ t) <= 0.0:
        raise CertificateError("equilibrium (exact cones): the load does no work on the twist")
    return EquilibriumResult(
        Status.FAILS, frozen_copy(load), None, None, None,
        frozen_copy(power_covector(t + 0.0)), proj.distance, frozen_copy(b_all), owner,
        _elapsed(proj.stats, start),
    )  # fmt: skip


def equilibrium(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    atol: float = CERTIFICATE_ATOL,
    cone_atol: float = INTERIOR_POINT_ATOL,
    backend: str = "direct",
) -> EquilibriumResult:
    """Can the contacts balance ``load``? Returns the forces, or a twist that proves not (6.5).

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial.
    load : array_like, shape (3,) or (6,), or PlanarWrench / Wrench
        The applied wrench (e.g. gravity) that the contact wrenches must cancel.
    friction : {"pyramid", "cone"}
        Linearised friction cones (exact in the plane) or exact second-order cones.
    edges, inscribed
        Pyramid settings for spatial Coulomb contacts.
    atol : float
        Tolerance of the balance residual, relative to the data scale.
    cone_atol : float
        Tolerance of the exact-cone (Clarabel) answers, relative to the data
        scale (:data:`mechmanip.tolerances.INTERIOR_POINT_ATOL`).
    backend : {"direct", "cvxpy"}
        NNLS / Clarabel called directly, or the cvxpy model of
        :func:`mechmanip.convex.modeling.equilibrium_problem`.

    Returns
    -------
    EquilibriumResult

    Raises
    ------
    ValidationError
        Bad contacts, a load of the wrong dimension, unknown ``friction``.
    CertificateError, SolverError
        If a solver's answer fails its re-check.

    Examples
    --------
    The block on an incline of slope ``alpha`` stays iff ``tan(alpha) <= mu``
    (eq. 6.9): gravity in the incline's frame is ``(-sin a, -cos a)``.

    >>> import math
    >>> from mechmanip import Contact
    >>> feet = [Contact([-1, 0], [0, 1], mu=0.5), Contact([1, 0], [0, 1], mu=0.5)]
    >>> def weight(a): return [-math.sin(a), -math.cos(a), 0.1 * math.sin(a)]
    >>> [equilibrium(feet, weight(math.atan(m))).holds for m in (0.49, 0.51)]
    [True, False]
    """
    start = time.perf_counter()
    items = validate_contacts(contacts)
    d = 3 if items[0].dim == 2 else 6
    w0 = as_vector(np.asarray(load, dtype=np.float64), d, name="load")
    if backend == "cvxpy":
        from mechmanip.convex.modeling import solve_equilibrium_cvxpy

        return solve_equilibrium_cvxpy(
            items, w0, friction=friction, edges=edges, inscribed=inscribed
        )
    if backend != "direct":
        raise ValidationError(f"Expected backend to be 'direct' or 'cvxpy', got {backend!r}")
    if friction == "pyramid":
        return _equilibrium_pyramid(
            items, w0, edges=edges, inscribed=inscribed, atol=atol, start=start
        )
    if friction == "cone":
        if items[0].dim == 2:
            # planar friction cones have two edges: the pyramid is the exact cone
            return _equilibrium_pyramid(items, w0, edges=4, inscribed=True, atol=atol, start=start)
        return _equilibrium_cone(items, w0, cone_atol=cone_atol, start=start)
    raise ValidationError(f"Expected friction to be 'pyramid' or 'cone', got {friction!r}")
