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

import dataclasses
import math
import time
from collections.abc import Sequence

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.cones import HIGHS_TIGHT
from mechmanip.convex.nnls import nnls_checked
from mechmanip.convex.statics_results import (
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
from mechmanip.solvers import LPSolution, solve_lp
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    PYRAMID_EDGES,
    SCALE_FLOOR,
    STATICS_CONE_ATOL,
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


def _escape_result(
    frame: StaticsFrame,
    u: FloatArray,
    w: FloatArray,
    wn: FloatArray,
    load: FloatArray,
    owner: IntArray,
    residual: float,
    tol: float,
    stats: SolverStats,
) -> EquilibriumResult:
    """No equilibrium: the normalised escape ``u`` as a caller-frame twist, re-checked."""
    twist = caller_escape(frame, u, w, wn, tol)
    if float(load @ power_covector(twist)) <= 0.0:
        raise CertificateError("equilibrium: the load does no work on the escape twist")
    return EquilibriumResult(
        Status.FAILS, frozen_copy(load), None, None, None, twist, residual, frozen_copy(w),
        owner, stats, frame.point, frame.length,
    )  # fmt: skip


def _equilibrium_pyramid(
    items: list[Contact],
    load: FloatArray,
    *,
    frame: StaticsFrame,
    edges: int,
    inscribed: bool,
    atol: float,
    start: float,
) -> EquilibriumResult:
    w, owner = wrench_matrix(items, edges=edges, inscribed=inscribed)
    wn = frame.normalise(w, owner, items)
    ln = frame.normalise_load(load)
    scale = max(float(np.abs(wn).max()), float(np.abs(ln).max()), SCALE_FLOOR)
    tol = atol * scale * max(1.0, float(w.shape[1]))
    check = 10.0 * atol * max(1.0, float(w.shape[1]))
    try:
        k = nnls_checked(wn, -ln)
    except SolverError:
        return _equilibrium_lp(items, frame, load, w, wn, ln, owner, tol=tol, start=start)
    r = wn @ k + ln
    res = math.sqrt(float(r @ r))
    if res > tol and (float((wn.T @ r).min()) < -tol * res or float(ln @ r) <= 0.0):
        # a residual too small to give a clean certificate: decide by LP
        return _equilibrium_lp(items, frame, load, w, wn, ln, owner, tol=tol, start=start)
    stats = _stats("nnls", "solved", start)
    try:
        if res <= tol:
            return balanced_result(items, frame, k, w, load, owner, res, check, stats, atol)
        t = _check_infeasible(wn, ln, r, tol)
        return _escape_result(frame, t, w, wn, load, owner, res, check, stats)
    except CertificateError:
        return _equilibrium_lp(items, frame, load, w, wn, ln, owner, tol=tol, start=start)


def _equilibrium_lp(
    items: list[Contact],
    frame: StaticsFrame,
    load: FloatArray,
    w: FloatArray,
    wn: FloatArray,
    ln: FloatArray,
    owner: IntArray,
    *,
    tol: float,
    start: float,
) -> EquilibriumResult:
    """Decide ``-load in pos(W)`` by LP (HiGHS, tight tolerances) where NNLS is ambiguous.

    The escape LP ``max load . u : W^T u >= 0, |u|_inf <= 1`` is solved: its optimum is 0 exactly
    when equilibrium holds (Farkas), and then the forces come from
    ``min |W k + load|_1, k >= 0``. Both run on the normalised data.
    """
    d, m = wn.shape
    check = 10.0 * tol / max(1.0, float(np.abs(wn).max())) * math.sqrt(d)
    escape = solve_lp(
        -ln, a_ub=-wn.T, b_ub=np.zeros(m), bounds=[(-1.0, 1.0)] * d, options=HIGHS_TIGHT
    )
    if escape.status is not Status.OPTIMAL or escape.x is None:
        raise SolverError(f"equilibrium: HiGHS failed on the escape LP ({escape.stats.status})")
    u = escape.x
    if -escape.objective > tol and np.any(u):
        t = _check_infeasible(wn, ln, u, tol * math.sqrt(d))
        return _escape_result(
            frame, t, w, wn, load, owner, math.nan, check, _lp_stats(escape, start)
        )
    cost = np.concatenate([np.zeros(m), np.ones(2 * d)])
    balance = solve_lp(
        cost, a_eq=np.hstack([wn, np.eye(d), -np.eye(d)]), b_eq=-ln, bounds=(0.0, None),
        options=HIGHS_TIGHT,
    )  # fmt: skip
    if balance.status is not Status.OPTIMAL or balance.x is None:
        raise SolverError(f"equilibrium: HiGHS failed on the balance LP ({balance.stats.status})")
    k = np.maximum(np.asarray(balance.x[:m], dtype=np.float64), 0.0)
    r = wn @ k + ln
    res = math.sqrt(float(r @ r))
    if res > 10.0 * tol:
        raise CertificateError(f"equilibrium: the LP forces leave a residual of {res:.3g}")
    return balanced_result(
        items, frame, k, w, load, owner, res, check, _lp_stats(balance, start), CERTIFICATE_ATOL
    )


def _equilibrium_cone(
    items: list[Contact],
    load: FloatArray,
    *,
    frame: StaticsFrame,
    cone_atol: float,
    start: float,
) -> EquilibriumResult:
    from mechmanip.convex.socp import project_onto_cone_sum

    cblocks = [np.array(c.friction_cone().basis) for c in items]
    b_all = np.hstack(cblocks)
    sizes = [b.shape[1] for b in cblocks]
    owner = np.repeat(np.arange(len(items), dtype=np.int64), sizes)
    nb_all = frame.normalise(b_all, owner, items)
    blocks = [nb_all[:, owner == i] for i in range(len(items))]
    ln = frame.normalise_load(load)
    proj = project_onto_cone_sum(blocks, -ln)
    scale = max(float(np.abs(nb_all).max()), float(np.abs(ln).max()), SCALE_FLOOR)
    tol = cone_atol * scale * len(blocks)
    check = 10.0 * cone_atol * len(blocks)
    stats = _elapsed(proj.stats, start)
    if proj.distance <= tol:
        y = np.array(proj.forces)
        return balanced_result(
            items, frame, y, b_all, load, owner, proj.distance, check, stats, cone_atol
        )
    u = np.array(proj.separating)
    if float(ln @ u) <= 0.0:
        raise CertificateError("equilibrium (exact cones): the load does no work on the twist")
    t = cone_escape_to_caller(frame, u, cblocks, blocks, check, "equilibrium (exact cones)")
    if float(load @ t) <= 0.0:
        raise CertificateError("equilibrium (exact cones): the load does no work on the twist")
    return EquilibriumResult(
        Status.FAILS, frozen_copy(load), None, None, None,
        frozen_copy(power_covector(t)), proj.distance, frozen_copy(b_all), owner,
        stats, frame.point, frame.length,
    )  # fmt: skip


def equilibrium(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    atol: float = CERTIFICATE_ATOL,
    cone_atol: float = STATICS_CONE_ATOL,
    backend: str = "direct",
) -> EquilibriumResult:
    """Can the contacts balance ``load``? Returns the forces, or a twist that proves not (6.5).

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial.
    load : array_like, shape (3,) or (6,), or PlanarWrench / Wrench
        The applied wrench (e.g. gravity) that the contact wrenches must cancel,
        with its moment about the coordinate origin (as every wrench of the
        library): a weight ``m g`` at the centre of mass ``c`` is
        ``(m g, c x m g)``.
    friction : {"pyramid", "cone"}
        Linearised friction cones (exact in the plane) or exact second-order cones.
    edges, inscribed
        Pyramid settings for spatial Coulomb contacts.
    origin : array_like, optional
        The reference point the problem is solved about (e.g. the centre of
        mass); default the contacts' centroid. The load is moved to it and
        all moments are divided by ``length_scale``, so that the decision
        does not depend on the caller's origin or units; results are reported
        in the caller's frame.
    length_scale : float, optional
        Default: the largest distance from the reference point to a contact.
    atol : float
        Tolerance of the balance residual, relative to the normalised data.
    cone_atol : float
        Tolerance of the exact-cone (Clarabel) answers, relative to the
        normalised data (:data:`mechmanip.tolerances.STATICS_CONE_ATOL`).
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
        Only when no method (NNLS, HiGHS at tight tolerances, Clarabel; for
        ``backend="cvxpy"`` Clarabel at tightening accuracies, then the direct
        solvers) produces an answer that re-checks.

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
    frame = statics_frame(items, origin=origin, length_scale=length_scale)
    if backend == "cvxpy":
        from mechmanip.convex.modeling import solve_equilibrium_cvxpy

        try:
            return solve_equilibrium_cvxpy(
                items, w0, friction=friction, edges=edges, inscribed=inscribed,
                origin=frame.point, length_scale=frame.length,
            )  # fmt: skip
        except (CertificateError, SolverError):
            pass  # no cvxpy answer re-checks: the direct solvers decide, and stats say so
        answer = equilibrium(
            items, w0, friction=friction, edges=edges, inscribed=inscribed,
            origin=frame.point, length_scale=frame.length, atol=atol, cone_atol=cone_atol,
        )  # fmt: skip
        st = answer.stats
        stats = SolverStats(
            st.solver, st.status, st.iterations, time.perf_counter() - start,
            ("cvxpy/clarabel", *(st.attempts or (st.solver,))), st.inaccurate,
        )  # fmt: skip
        return dataclasses.replace(answer, stats=stats)
    if backend != "direct":
        raise ValidationError(f"Expected backend to be 'direct' or 'cvxpy', got {backend!r}")
    if friction == "pyramid":
        return _equilibrium_pyramid(
            items, w0, frame=frame, edges=edges, inscribed=inscribed, atol=atol, start=start
        )
    if friction == "cone":
        if items[0].dim == 2:
            # planar friction cones have two edges: the pyramid is the exact cone
            return _equilibrium_pyramid(
                items, w0, frame=frame, edges=4, inscribed=True, atol=atol, start=start
            )
        return _equilibrium_cone(items, w0, frame=frame, cone_atol=cone_atol, start=start)
    raise ValidationError(f"Expected friction to be 'pyramid' or 'cone', got {friction!r}")
