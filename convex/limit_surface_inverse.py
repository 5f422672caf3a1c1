"""The inverse map of the limit surface: load to twists (Mason 2001, section 6.6).

The limit set ``LS = sum_i {J_i^T f : |f| <= mu N_i}`` of a support distribution
is the Minkowski sum of the per-support discs; its boundary is the limit
surface. The twists whose load (:func:`mechmanip.convex.limit_surface_map.frictional_load`)
is a given ``p`` form the normal cone of ``LS`` at ``p``: a single ray at
smooth points and on facets, and a two-dimensional cone at the vertices that
collinear supports create (many motions, one load). The gauge of ``LS`` (the
least ``t`` with ``p`` in ``t LS``) is a second-order cone program, solved by
Clarabel through :func:`mechmanip.solvers.solve_conic`.

Examples
--------
>>> from mechmanip.convex.support_distributions import barbell
>>> round(limit_surface_gauge(barbell(), [1.0, 0.0, 0.0]), 6)
0.5
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, replace

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.convex.limit_surface_map import dissipated_power, load_jacobians
from mechmanip.convex.support_distributions import (
    SupportDistribution,
)
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.tolerances import (
    FRICTION_SOCP_RTOL,
    INTERIOR_POINT_ATOL,
    LIMIT_SURFACE_CONE_RTOL,
    LIMIT_SURFACE_POLISH_RTOL,
    LIMIT_SURFACE_RAY_ATOL,
    LIMIT_SURFACE_SATURATION_RTOL,
    LIMIT_SURFACE_SPEED_ATOL,
    RANK_RTOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["NormalCone", "limit_surface_gauge", "twist_from_load"]

#: Floor of a norm that divides (never a tolerance: the smallest positive normal double).
_FLOOR = float(np.finfo(np.float64).tiny)

#: Stands in for statistics on a cone built by hand (no solver ran).
_NOT_SOLVED = SolverStats("none", "not solved")


@dataclass(frozen=True, slots=True, eq=False)
class NormalCone(ArrayValue):
    """The twists normal to the limit surface at a load: ``{q : p . q = h(q)}``.

    Attributes
    ----------
    load : numpy.ndarray, shape (3,)
        The load, scaled onto the limit surface.
    gauge : float
        The scale ``g`` with ``input = g * load`` (``g = 1`` on the surface).
    twist : numpy.ndarray, shape (3,)
        One normal twist of unit norm (the dual solution of the gauge SOCP).
    generators : numpy.ndarray, shape (k, 3)
        Unit twists whose non-negative combinations are the cone (``k = 1``:
        a ray, ``k = 2``: a vertex of the limit surface; ``k = 3``: a
        half-plane, at the rim of the flat limit set of a single support).
    forces : numpy.ndarray, shape (n, 2)
        A decomposition ``load = sum_i J_i^T f_i``, ``|f_i| <= mu N_i``.
    resting : tuple of int
        Loaded supports whose force is below its limit: they are at rest in
        every normal twist, so the load is on a facet (rotation about one).
    stats : SolverStats
        The gauge SOCP as Clarabel reported it (``inaccurate`` for its
        ``Almost*`` statuses; the cone is re-checked either way), with the
        seconds of the whole computation.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> cone = twist_from_load(barbell(), [2.0, 0.0, 0.0])   # a vertex
    >>> cone.is_vertex, np.round(cone.generators * math.sqrt(2), 6)
    (True, array([[ 1.,  0.,  1.],
           [ 1.,  0., -1.]]))
    """

    load: FloatArray
    gauge: float
    twist: FloatArray
    generators: FloatArray
    forces: FloatArray
    resting: tuple[int, ...] = ()
    stats: SolverStats = _NOT_SOLVED

    @property
    def is_vertex(self) -> bool:
        """True when several twists (a 2-D cone) give this load."""
        return int(self.generators.shape[0]) > 1

    @property
    def on_facet(self) -> bool:
        """True when the load lies on a flat facet (some support at rest)."""
        return bool(self.resting)


def _gauge_solve(
    support: SupportDistribution, load: FloatArray, solver_rtol: float
) -> tuple[float, FloatArray, FloatArray, SolverStats]:
    import clarabel
    from scipy import sparse

    keep = np.flatnonzero(support.forces > 0.0)
    pts, rad = support.points[keep], support.radii[keep]
    n = pts.shape[0]
    jac = load_jacobians(pts)
    if float(rad.max()) == 0.0:
        raise ValidationError("Expected mu > 0: a frictionless slider has the zero limit set")
    # x = (f_1, ..., f_n, t); minimise t s.t. sum J_i^T f_i = p, |f_i| <= c_i t
    eq = np.zeros((3, 2 * n + 1))
    for i in range(n):
        eq[:, 2 * i : 2 * i + 2] = jac[i].T
    rows = [sparse.csc_matrix(eq)]
    for i in range(n):
        blk = np.zeros((3, 2 * n + 1))
        blk[0, -1] = -rad[i]
        blk[1, 2 * i] = -1.0
        blk[2, 2 * i + 1] = -1.0
        rows.append(sparse.csc_matrix(blk))
    a = sparse.vstack(rows).tocsc()
    b = np.concatenate([load, np.zeros(3 * n)])
    cones: list[object] = [clarabel.ZeroConeT(3)] + [clarabel.SecondOrderConeT(3)] * n
    c = np.zeros(2 * n + 1)
    c[-1] = 1.0
    settings = {"tol_feas": solver_rtol, "tol_gap_abs": solver_rtol, "tol_gap_rel": solver_rtol}
    sol = solve_conic(sparse.csc_matrix((2 * n + 1, 2 * n + 1)), c, a, b, cones, settings=settings)
    if sol.status is not Status.OPTIMAL:
        raise SolverError(f"Clarabel failed on the limit-surface gauge: status {sol.stats.status}")
    forces = np.zeros((support.points.shape[0], 2))
    forces[keep] = sol.x[: 2 * n].reshape(n, 2)
    return float(sol.x[-1]), forces, -sol.z[:3], sol.stats


def limit_surface_gauge(support: SupportDistribution, load: ArrayLike) -> float:
    """The gauge of the limit set: the least ``t`` with ``load`` in ``t * LS``.

    ``load / gauge`` is on the limit surface; a load is inside the limit set
    (the slider can stick) iff its gauge is at most 1. Solved as an SOCP by
    Clarabel, and certified by the decomposition it returns.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> round(limit_surface_gauge(barbell(), [1.0, 0.0, 0.0]), 6)
    0.5
    """
    return twist_from_load(support, load).gauge


def _cone_generators(
    e_rows: FloatArray, g_rows: FloatArray, hint: FloatArray, rtol: float
) -> FloatArray:
    """Unit generators of ``{q : E q = 0, G q >= 0}`` (at most 2-D here)."""
    if e_rows.shape[0]:
        _, s, vt = np.linalg.svd(e_rows)
        rank = int(np.sum(s > rtol * max(1.0, float(s[0]))))
        basis = vt[rank:].T
    else:
        basis = np.eye(3)
    d = basis.shape[1]
    if d == 0:
        return np.zeros((0, 3))
    if d == 1:
        b = basis[:, 0]
        if float(b @ hint) < 0:
            b = -b
        return np.array([b / np.linalg.norm(b)])
    if d == 2:
        g2 = g_rows @ basis if g_rows.shape[0] else np.zeros((0, 2))
        cand: list[FloatArray] = []
        for g in g2:
            perp = np.array([-g[1], g[0]])
            if np.linalg.norm(perp) > 0:
                cand += [perp, -perp]
        h2 = basis.T @ hint
        feas = [c / np.linalg.norm(c) for c in cand if np.all(g2 @ c >= -rtol * np.linalg.norm(c))]
        if not feas:
            return np.array([hint / np.linalg.norm(hint)])
        h2 = h2 / max(float(np.linalg.norm(h2)), _FLOOR)
        ang = [math.atan2(h2[0] * c[1] - h2[1] * c[0], float(h2 @ c)) for c in feas]
        lo, hi = feas[int(np.argmin(ang))], feas[int(np.argmax(ang))]
        gens = [basis @ lo, basis @ hi]
        if np.linalg.norm(gens[0] - gens[1]) <= LIMIT_SURFACE_RAY_ATOL:
            gens = gens[:1]
        elif (
            float(lo @ hi) <= -1.0 + LIMIT_SURFACE_RAY_ATOL
        ):  # a half-plane (a flat limit set's rim)
            mid = np.array([-lo[1], lo[0]])
            if np.any(g2 @ mid < -rtol):
                mid = -mid
            gens.insert(1, basis @ mid)
        return np.array([g / np.linalg.norm(g) for g in gens])
    return np.array([hint / np.linalg.norm(hint)])


def _polish_twist(support: SupportDistribution, p: FloatArray, q0: FloatArray) -> FloatArray:
    """Damped Gauss-Newton on ``load(q) = p`` at a smooth point (every support moving)."""
    jac = load_jacobians(support.points)
    rad = support.radii

    def residual(q: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray] | None:
        v = jac @ q
        sp = np.linalg.norm(v, axis=1)
        if np.any((sp <= LIMIT_SURFACE_SPEED_ATOL) & (rad > 0)):
            return None
        u = v / sp[:, None]
        return np.einsum("nij,ni->j", jac, u * rad[:, None]) - p, u, sp

    q = q0 / np.linalg.norm(q0)
    cur = residual(q)
    if cur is None:
        return q
    for _ in range(10):
        res, u, sp = cur
        norm = float(np.linalg.norm(res))
        if norm <= LIMIT_SURFACE_POLISH_RTOL * max(1.0, float(np.abs(p).max())):
            break
        proj = np.eye(2)[None] - u[:, :, None] * u[:, None, :]
        dload = np.einsum("n,nki,nkl,nlj->ij", rad / sp, jac, proj, jac)
        # dload q = 0 (the load is homogeneous of degree 0): truncate that
        # direction, or round-off in it gives a huge step
        step, *_ = np.linalg.lstsq(dload, -res, rcond=RANK_RTOL)
        for _ in range(20):
            cand = q + step
            cand = cand / np.linalg.norm(cand)
            nxt = residual(cand)
            if nxt is not None and float(np.linalg.norm(nxt[0])) < norm:
                q, cur = cand, nxt
                break
            step = 0.5 * step
        else:
            break
    return q


def twist_from_load(
    support: SupportDistribution,
    load: ArrayLike,
    *,
    solver_rtol: float = FRICTION_SOCP_RTOL,
    saturation_rtol: float = LIMIT_SURFACE_SATURATION_RTOL,
    atol: float = INTERIOR_POINT_ATOL,
    tol: float | None = None,
) -> NormalCone:
    """The inverse map: the twists whose load is ``load`` (the normal cone; section 6.6).

    The gauge SOCP ``min t : load = sum_i J_i^T f_i, |f_i| <= t mu N_i`` gives
    a decomposition ``f`` of the scaled load and, as its dual, one normal
    twist. A twist ``q`` is normal at ``p = load/t`` iff every saturated
    support (``|f_i| = mu N_i``) moves along ``f_i`` (``J_i q = lambda f_i``,
    ``lambda >= 0``) and every unsaturated one is at rest; these linear
    conditions give the whole cone (two generators at a vertex). The result
    is re-checked: ``p . q = h(q)`` for every generator.

    Parameters
    ----------
    support : SupportDistribution
    load : array_like, shape (3,)
        Any non-zero load; it is scaled onto the surface.
    solver_rtol : float
        Clarabel's feasibility and gap tolerances.
    saturation_rtol : float
        Relative slack below which a support force counts as saturated.
    atol : float
        Accuracy of the power check.
    tol : float, optional
        Deprecated spelling of ``solver_rtol`` (warns).

    Raises
    ------
    ValidationError
        For the zero load (it has no normal) or ``mu = 0``.
    CertificateError
        If the power check fails.

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import barbell
    >>> cone = twist_from_load(barbell(), [1.0, 0.0, 1.0])   # the centre of a facet
    >>> round(cone.gauge, 6), np.round(cone.twist * math.sqrt(2), 6), cone.resting
    (1.0, array([1., 0., 1.]), (1,))
    """
    start = time.perf_counter()
    if tol is not None:
        warnings.warn(
            "twist_from_load(tol=...) is deprecated; use solver_rtol=... "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        solver_rtol = tol
    p_in = as_vector(load, 3, name="load (fx, fy, n)")
    if not np.any(p_in):
        raise ValidationError("Expected a non-zero load, got (0, 0, 0): it has no normal twist")
    t, forces, dual, stats = _gauge_solve(support, p_in, solver_rtol)
    if t <= 0:
        raise SolverError(f"Clarabel returned a non-positive gauge {t!r}")
    p = p_in / t
    f = forces / t
    rad = support.radii
    jac = load_jacobians(support.points)
    mags = np.linalg.norm(f, axis=1)
    e_rows: list[FloatArray] = []
    g_rows: list[FloatArray] = []
    resting: list[int] = []
    for i in range(support.points.shape[0]):
        if rad[i] <= 0.0:
            continue
        if mags[i] >= rad[i] * (1.0 - saturation_rtol):
            u = f[i] / mags[i]
            e_rows.append(np.array([-u[1], u[0]]) @ jac[i])
            g_rows.append(u @ jac[i])
        else:
            e_rows.extend(jac[i])
            resting.append(i)
    hint = dual / max(float(np.linalg.norm(dual)), _FLOOR)
    if float(hint @ p) < 0:
        hint = -hint
    gens = _cone_generators(
        np.array(e_rows).reshape(-1, 3),
        np.array(g_rows).reshape(-1, 3),
        hint,
        LIMIT_SURFACE_CONE_RTOL,
    )
    if gens.shape[0] == 0:
        gens = np.array([hint])
    if gens.shape[0] == 1 and all(len(r) for r in g_rows) and len(e_rows) == len(g_rows):
        gens = np.array([_polish_twist(support, p, gens[0])])
    scale = max(1.0, float(np.abs(p).max()))
    for g in [*list(gens), hint]:
        gap = dissipated_power(support, g) - float(p @ g)
        if abs(gap) > atol * scale * 10:
            raise CertificateError(
                f"Normal twist {g} fails the maximum-power check: h(q) - p.q = {gap:.3g}"
            )
    return NormalCone(
        frozen_copy(p + 0.0),
        float(t),
        frozen_copy(hint + 0.0),
        frozen_copy(gens + 0.0),
        frozen_copy(f + 0.0),
        tuple(resting),
        replace(stats, seconds=time.perf_counter() - start),
    )
