"""The motion of a pushed slider by the minimum-power principle (Mason 2001, sections 7.2 and
7.6 notes; Peshkin and Sanderson 1989).

A slider on its support distribution (:mod:`mechmanip.convex.support_distributions`)
is pushed at contacts whose velocities are given. With the pusher's friction
bounds held fixed, the quasistatic motion minimises the frictional power, a
second-order cone program (Clarabel, through
:func:`mechmanip.solvers.solve_conic`); a fixed point on the bounds turns them
into Coulomb's law, Newton's method polishes the answer, and the motion is
re-checked by a force balance against the limit surface.

Planar twists are ``(vx, vy, omega)``; at a pusher contact ``normal`` is the
unit normal along which the pusher pushes, and the tangent is the left
direction ``t = (-ny, nx)``. Contact modes are ``"s"`` separate, ``"f"``
fixed (sticking), ``"l"`` the slider slides left relative to the pusher
(force on the right edge of the friction cone), ``"r"`` right.

Examples
--------
>>> from mechmanip.convex.support_distributions import point_supports
>>> square = point_supports([[-1, -1], [1, -1], [1, 1], [-1, 1]], [1, 1, 1, 1], 0.5)
>>> push = minimum_power_motion(square, [PusherContact([0.5, -1.0], [0, 1], [0, 1])], 0.3)
>>> push.modes, bool(push.twist[2] > 0)      # pushed right of centre: turns CCW
('f', True)
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.limit_surface_inverse import limit_surface_gauge
from mechmanip.convex.limit_surface_map import dissipated_power, frictional_load, load_jacobians
from mechmanip.convex.support_distributions import SupportDistribution
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.geometry import cross2, perp
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.tolerances import (
    FRICTION_SOCP_RTOL,
    INTERIOR_POINT_ATOL,
    PUSH_FIXED_POINT_RTOL,
    PUSH_LOADED_RTOL,
    PUSH_POLISH_ATOL,
    PUSH_REST_RTOL,
    PUSH_REST_SPEED_RTOL,
    PUSH_SECANT_RTOL,
    PUSH_STICK_RTOL,
)
from mechmanip.typing import FloatArray
from mechmanip.validation import as_friction, as_unit_vector, as_vector, frozen_copy

__all__ = ["PushedMotion", "PusherContact", "minimum_power_motion"]

#: Floor of a scale that divides (never a tolerance: the smallest positive normal double).
_FLOOR = float(np.finfo(np.float64).tiny)


@dataclass(frozen=True, slots=True, eq=False)
class PusherContact(ArrayValue):
    """A pusher contact: point and pushing normal on the slider, pusher velocity there.

    Examples
    --------
    >>> PusherContact([0, -1], [0, 1], [0, 2]).velocity
    array([0., 2.])
    """

    point: FloatArray
    normal: FloatArray
    velocity: FloatArray

    def __post_init__(self) -> None:
        object.__setattr__(self, "point", frozen_copy(as_vector(self.point, 2, name="point")))
        object.__setattr__(
            self, "normal", frozen_copy(as_unit_vector(self.normal, 2, name="normal"))
        )
        object.__setattr__(
            self, "velocity", frozen_copy(as_vector(self.velocity, 2, name="velocity"))
        )


@dataclass(frozen=True, slots=True, eq=False)
class PushedMotion(ArrayValue, Decision):
    """The slider's quasistatic motion, with contact forces and the balance check.

    A motion is returned only after its re-check (force balance against the
    limit surface, Coulomb's conditions at every contact), so ``status`` is
    ``SOLVED`` (the alias of ``HOLDS``) and :attr:`holds` is True; a failed
    re-check raises :class:`~mechmanip.errors.CertificateError`.

    Attributes
    ----------
    twist : numpy.ndarray, shape (3,)
        Slider twist (zero when the pusher does not push).
    forces : numpy.ndarray, shape (k, 2)
        ``(normal, tangential)`` force of each pusher contact on the slider
        (tangential along the left tangent).
    modes : str
        One of ``s f l r`` per contact; a loaded contact sticks (``f``) when
        its slip is at most ``10 atol`` times the fastest pusher speed.
    power : float
        Frictional power of the support, ``h(q)``.
    residual : float
        ``|load(q) - sum_i J_i^T f_i|`` of the force balance, re-checked with
        the limit surface.
    status : Status
        ``Status.SOLVED``.
    stats : SolverStats
        ``solver="clarabel"``, Clarabel's word on the last SOCP of the fixed
        point, ``iterations`` the fixed-point iterations (one SOCP each),
        ``seconds`` the whole computation with its re-check, ``inaccurate``
        when any SOCP of the sequence was reduced-accuracy.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import point_supports
    >>> s = point_supports([[0, 0]], [1.0], 0.5)
    >>> m = minimum_power_motion(s, [PusherContact([0, -1], [0, 1], [0, 1])], 0.0)
    >>> m.twist.round(9) + 0.0, m.modes, m.holds, m.stats.solver
    (array([0., 1., 0.]), 'f', True, 'clarabel')
    """

    twist: FloatArray
    forces: FloatArray
    modes: str
    power: float
    residual: float
    status: Status
    stats: SolverStats

    @property
    def iterations(self) -> int:
        """Deprecated: the fixed-point iterations, now ``stats.iterations``."""
        warnings.warn(
            "PushedMotion.iterations is deprecated; use .stats.iterations "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.stats.iterations


def _solve_min_power(
    support: SupportDistribution,
    contacts: Sequence[PusherContact],
    bounds: FloatArray,
    solver_rtol: float,
) -> tuple[FloatArray, FloatArray, FloatArray, SolverStats]:
    import clarabel
    from scipy import sparse

    keep = np.flatnonzero(support.forces > 0.0)
    pts, rad = support.points[keep], support.radii[keep]
    ns, nc = pts.shape[0], len(contacts)
    nx = 3 + ns + nc
    cost = np.zeros(nx)
    cost[3 : 3 + ns] = rad
    cost[3 + ns :] = bounds
    rows: list[FloatArray] = []
    rhs: list[float] = []
    for k, ct in enumerate(contacts):
        jk = load_jacobians(ct.point[None])[0]
        tk = perp(ct.normal)
        row = np.zeros(nx)
        row[:3] = -(ct.normal @ jk)
        rows.append(row)
        rhs.append(-float(ct.normal @ ct.velocity))
        for sgn in (1.0, -1.0):
            row = np.zeros(nx)
            row[:3] = sgn * (tk @ jk)
            row[3 + ns + k] = -1.0
            rows.append(row)
            rhs.append(sgn * float(tk @ ct.velocity))
    jac = load_jacobians(pts)
    for j in range(ns):
        blk = np.zeros((3, nx))
        blk[0, 3 + j] = -1.0
        blk[1:, :3] = -jac[j]
        rows.extend(blk)
        rhs.extend([0.0, 0.0, 0.0])
    a = sparse.csc_matrix(np.array(rows))
    b = np.array(rhs)
    cones: list[object] = [clarabel.NonnegativeConeT(3 * nc)] + [clarabel.SecondOrderConeT(3)] * ns
    settings = {"tol_feas": solver_rtol, "tol_gap_abs": solver_rtol, "tol_gap_rel": solver_rtol}
    sol = solve_conic(sparse.csc_matrix((nx, nx)), cost, a, b, cones, settings=settings)
    if sol.status is not Status.OPTIMAL:
        raise SolverError(
            f"Clarabel failed on the minimum-power program: status {sol.stats.status}"
        )
    x, z = sol.x, sol.z
    lam = z[0 : 3 * nc : 3]
    tau = z[2 : 3 * nc : 3] - z[1 : 3 * nc : 3]
    return x[:3].copy(), lam.copy(), tau.copy(), sol.stats


def minimum_power_motion(
    support: SupportDistribution,
    contacts: Sequence[PusherContact],
    mu: float,
    *,
    solver_rtol: float = FRICTION_SOCP_RTOL,
    max_iterations: int = 200,
    fixed_point_rtol: float = PUSH_FIXED_POINT_RTOL,
    atol: float = INTERIOR_POINT_ATOL,
    tol: float | None = None,
) -> PushedMotion:
    """The slider's motion by the minimum-power principle, as a convex program.

    With the friction bounds ``g_k`` of the pusher contacts held fixed, the
    quasistatic motion minimises the power

        h(q) + sum_k g_k |t_k . (J_k q - u_k)|
        subject to  n_k . (J_k q - u_k) >= 0        (no penetration),

    an SOCP (``h(q) = sum_i mu_s N_i |J_i q|``; Clarabel). Its multipliers are
    the contact forces: normal ``lambda_k`` and tangential ``|tau_k| <= g_k``
    opposing slip. Setting ``g_k = mu lambda_k`` and repeating until the
    bounds stop changing (secant steps) turns these Tresca bounds into
    Coulomb's law. Newton's method on the quasistatic equations, in the
    contact modes of that solution, then polishes the interior-point answer.
    The answer is re-checked by a force balance: the load of ``q`` from the limit
    surface (:func:`~mechmanip.convex.limit_surface.frictional_load`) equals
    the contact wrench ``sum_k J_k^T (lambda_k n_k + tau_k t_k)``, with
    Coulomb's conditions at every contact.

    Parameters
    ----------
    support : SupportDistribution
        Slider supports, in the frame of ``contacts``.
    contacts : sequence of PusherContact
    mu : float
        Pusher-slider friction coefficient.
    solver_rtol : float
        Clarabel's feasibility and gap tolerances.
    max_iterations : int
        Cap on fixed-point iterations (damped after the first half).
    fixed_point_rtol : float
        Relative change of the bounds that ends the iteration.
    atol : float
        Relative accuracy of the force-balance check.
    tol : float, optional
        Deprecated spelling of ``solver_rtol`` (warns).

    Raises
    ------
    ValidationError
        If the slider can turn without dissipation (all its support at one
        point whose line to the contact leaves the friction cone, or
        ``mu = 0`` at the support): there is no quasistatic motion.
    SolverError
        If the fixed point is not reached.
    CertificateError
        If the force balance or Coulomb's conditions fail the check.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import point_supports
    >>> bar = point_supports([[-1, 0], [1, 0]], [1, 1], 1.0)
    >>> m = minimum_power_motion(bar, [PusherContact([0, -0.5], [0, 1], [0, 1])], 0.5)
    >>> m.twist.round(9) + 0.0, m.modes       # a centred push translates the barbell
    (array([0., 1., 0.]), 'f')
    """
    start = time.perf_counter()
    if tol is not None:
        warnings.warn(
            "minimum_power_motion(tol=...) is deprecated; use solver_rtol=... "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        solver_rtol = tol
    cts = list(contacts)
    if not cts:
        raise ValidationError("Expected at least one pusher contact")
    m = as_friction(mu)
    if support.mu == 0.0:
        raise ValidationError(
            "Expected support friction mu > 0, got 0: a frictionless slider offers no "
            "resistance and has no quasistatic motion"
        )
    # start above the answer: the support's friction bounds the pushing force's scale
    bounds = np.full(len(cts), m * support.mu * support.total_force)
    scale_u = max(float(np.max([np.linalg.norm(c.velocity) for c in cts])), _FLOOR)
    q = np.zeros(3)
    lam = np.zeros(len(cts))
    tau = np.zeros(len(cts))
    its = 0
    inaccurate = False
    stats = SolverStats("clarabel", "not run")
    prev: tuple[FloatArray, FloatArray] | None = None
    for its in range(1, max_iterations + 1):
        q, lam, tau, stats = _solve_min_power(support, cts, bounds, solver_rtol)
        inaccurate = inaccurate or stats.inaccurate
        lam = np.maximum(lam, 0.0)
        resid = m * lam - bounds  # fixed point: resid = 0
        change = float(np.max(np.abs(resid)))
        ref = max(1.0, float(np.max(np.abs(m * lam))))
        if m == 0.0 or change <= fixed_point_rtol * ref:
            break
        new = bounds + resid
        if prev is not None and its < max_iterations // 2:
            # secant step per contact on resid(g) = 0, safeguarded
            dg, dr = bounds - prev[0], resid - prev[1]
            ok = np.abs(dr) > PUSH_SECANT_RTOL * ref
            sec = np.where(ok, bounds - resid * dg / np.where(ok, dr, 1.0), new)
            new = np.where(sec >= 0.0, sec, new)
        elif its >= max_iterations // 2:
            new = bounds + 0.5 * resid
        prev = (bounds, resid)
        bounds = new
    else:
        raise SolverError(
            f"Minimum-power fixed point not reached in {max_iterations} iterations "
            f"(last change {change:.3g})"
        )
    forces = np.stack([lam, tau], axis=1)
    q, forces = _polish_motion(support, cts, q, forces, m, scale_u)
    modes, residual = _check_push(support, cts, m, q, forces, scale_u, atol)
    if set(modes) == {"s"}:  # the pusher does not push: the slider stays at rest
        pushes = [float(c.normal @ c.velocity) > 1e3 * atol * scale_u for c in cts]
        if any(pushes):
            raise ValidationError(
                "Expected a slider that resists the push, got one that can turn without "
                "dissipation (all its support at one point, whose line to the contact "
                "leaves the friction cone, or mu = 0 at the support): no quasistatic motion"
            )
        q, forces = np.zeros(3), np.zeros_like(forces)
    return PushedMotion(
        frozen_copy(q + 0.0),
        frozen_copy(forces + 0.0),
        modes,
        dissipated_power(support, q) if np.any(q) else 0.0,
        residual,
        Status.SOLVED,
        SolverStats(
            "clarabel",
            stats.status,
            its,
            time.perf_counter() - start,
            inaccurate=inaccurate,
        ),
    )


def _polish_motion(
    support: SupportDistribution,
    cts: Sequence[PusherContact],
    q0: FloatArray,
    forces0: FloatArray,
    mu: float,
    scale_u: float,
) -> tuple[FloatArray, FloatArray]:
    """Newton's method on the quasistatic equations in the solver's contact modes.

    Interior-point answers are accurate to about the square root of the
    solver tolerance where support speeds are small. With the modes read off
    the solution (a contact is loaded, and sticks or slides with the sense of
    its friction), the unknowns are the twist and, per loaded contact, the
    normal force (and the tangential force when it sticks); the equations are
    the force balance ``load(q) = sum_k J_k^T f_k`` and the kinematic
    conditions ``n . w = 0`` (and ``t . w = 0`` when sticking). The system is
    square, and a few damped Newton steps restore full accuracy; the polished
    answer is kept only if it reduces the residual.
    """
    keep = support.forces > 0.0
    jac = load_jacobians(support.points[keep])
    rad = support.radii[keep]
    fscale = max(support.mu * support.total_force, float(np.abs(forces0).max()), _FLOOR)
    if float(np.linalg.norm(q0)) <= PUSH_REST_RTOL * scale_u:
        return q0, forces0  # at rest: nothing to polish
    # per loaded contact: (index, sticking?, sense of friction when sliding)
    plan: list[tuple[int, bool, float]] = []
    for k, (lam, tau) in enumerate(forces0):
        if lam <= PUSH_LOADED_RTOL * fscale:
            continue
        sticking = abs(tau) < mu * lam * (1.0 - PUSH_STICK_RTOL)
        plan.append((k, sticking, 1.0 if tau >= 0 else -1.0))

    def unpack(x: FloatArray) -> FloatArray:
        f = np.zeros_like(forces0)
        i = 3
        for k, sticking, sense in plan:
            if sticking:
                f[k] = x[i : i + 2]
                i += 2
            else:
                f[k] = (x[i], sense * mu * x[i])
                i += 1
        return f

    def system(x: FloatArray) -> tuple[FloatArray, FloatArray] | None:
        q = x[:3]
        v = jac @ q
        sp = np.linalg.norm(v, axis=1)
        if np.any(sp <= PUSH_REST_RTOL * max(1.0, float(np.linalg.norm(q)))):
            return None
        u = v / sp[:, None]
        load = np.einsum("nij,ni->j", jac, u * rad[:, None])
        proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]
        dload = np.einsum("n,nki,nkl,nlj->ij", rad / sp, jac, proj, jac)
        f = unpack(x)
        res = [load / fscale]
        jrows = [np.hstack([dload / fscale, np.zeros((3, x.size - 3))])]
        col = 3
        for k, sticking, sense in plan:
            ct = cts[k]
            t = perp(ct.normal)
            jk = load_jacobians(ct.point[None])[0]
            gn = jk.T @ ct.normal  # wrench of a unit normal force
            gt = jk.T @ t
            res[0] = res[0] - (f[k, 0] * gn + f[k, 1] * gt) / fscale
            w = jk @ q - ct.velocity
            if sticking:
                jrows[0][:, col] = -gn / fscale
                jrows[0][:, col + 1] = -gt / fscale
                col += 2
                res.append(np.array([ct.normal @ w, t @ w]) / scale_u)
                rows = np.zeros((2, x.size))
                rows[0, :3] = ct.normal @ jk / scale_u
                rows[1, :3] = t @ jk / scale_u
            else:
                jrows[0][:, col] = -(gn + sense * mu * gt) / fscale
                col += 1
                res.append(np.array([ct.normal @ w]) / scale_u)
                rows = np.zeros((1, x.size))
                rows[0, :3] = ct.normal @ jk / scale_u
            jrows.append(rows)
        return np.concatenate(res), np.vstack(jrows)

    x0 = [q0]
    for k, sticking, _ in plan:
        x0.append(forces0[k] if sticking else forces0[k, :1])
    x = np.concatenate(x0)
    cur = system(x)
    if cur is None or not plan:
        return q0, forces0
    start_norm = float(np.linalg.norm(cur[0]))
    for _ in range(10):
        res, jmat = cur
        norm = float(np.linalg.norm(res))
        if norm <= PUSH_POLISH_ATOL:
            break
        step, *_ = np.linalg.lstsq(jmat, -res, rcond=None)
        for _ in range(12):
            nxt = system(x + step)
            if nxt is not None and float(np.linalg.norm(nxt[0])) < norm:
                x, cur = x + step, nxt
                break
            step = 0.5 * step
        else:
            break
    if float(np.linalg.norm(cur[0])) >= start_norm:
        return q0, forces0
    return x[:3].copy(), unpack(x)


def _check_push(
    support: SupportDistribution,
    cts: Sequence[PusherContact],
    mu: float,
    q: FloatArray,
    forces: FloatArray,
    scale_u: float,
    atol: float,
) -> tuple[str, float]:
    fscale = max(support.mu * support.total_force, float(np.abs(forces).max()), _FLOOR)
    wrench = np.zeros(3)
    modes = []
    for ct, (lam, tau) in zip(cts, forces, strict=True):
        t = perp(ct.normal)
        f = lam * ct.normal + tau * t
        wrench += np.array([f[0], f[1], float(cross2(ct.point, f))])
        w = q[:2] + q[2] * perp(ct.point) - ct.velocity
        wn, wt = float(w @ ct.normal), float(w @ t)
        if lam < -atol * fscale or abs(tau) > mu * lam + atol * fscale:
            raise CertificateError(f"Contact force ({lam:.3g}, {tau:.3g}) is outside the cone")
        if lam <= 10 * atol * fscale:
            modes.append("s")
            continue
        if abs(wn) > 1e3 * atol * scale_u:
            raise CertificateError(f"A loaded contact separates or penetrates (w.n = {wn:.3g})")
        if abs(wt) <= 10 * atol * scale_u:
            modes.append("f")
        else:
            if abs(tau + np.sign(wt) * mu * lam) > 1e2 * atol * fscale:
                raise CertificateError("A sliding contact's friction does not oppose its slip")
            modes.append("l" if wt > 0 else "r")
    qn = float(np.linalg.norm(q))
    if qn <= 1e3 * atol * scale_u:
        residual = 0.0
        big = float(np.linalg.norm(wrench)) > 1e2 * atol * fscale
        if big and limit_surface_gauge(support, wrench) > 1.0 + 1e2 * atol:
            raise CertificateError("The slider is at rest but the pusher load exceeds friction")
        return "".join(modes), residual
    # slow supports count as at rest: near a facet (rotation about a support)
    # interior-point twists are accurate to about sqrt(solver_rtol) only
    loads = frictional_load(support, q, atol=PUSH_REST_SPEED_RTOL)
    if loads.unique:
        residual = float(np.linalg.norm(loads.load - wrench))
        if residual > 1e2 * atol * fscale:
            raise CertificateError(f"Force balance fails: |load - pusher wrench| = {residual:.3g}")
    else:
        if not loads.contains(wrench, atol=1e2 * atol):
            raise CertificateError("Force balance fails: the pusher wrench is not on the facet")
        residual = 0.0
    return "".join(modes), residual
