"""One velocity-level time step: the Stewart-Trinkle LCP and Anitescu's convex relaxations.

Given the generalised mass matrix ``M``, the free-flight velocity
``v* = v + h M^-1 f`` and the active contacts
(:class:`~mechmanip.lcp.contact_detection.ActiveContacts`), the step finds the
contact impulses and the velocity ``v+`` at the end of the step:

``"stewart-trinkle"`` (:func:`stewart_trinkle_step`)
    the LCP in normal impulses ``c_n``, pyramid friction impulses ``beta``
    and sliding speeds ``lambda`` (Stewart and Trinkle 1996)::

        0 <= c_n    _|_  J_n v+ + phi/h          >= 0
        0 <= beta   _|_  J_d v+ + E lambda       >= 0
        0 <= lambda _|_  mu c_n - E^T beta       >= 0

    with ``v+ = v* + M^-1 (J_n^T c_n + J_d^T beta)``, solved by
    :func:`mechmanip.lcp.complementarity.lemke`;
``"anitescu-qp"`` (:func:`anitescu_step`)
    Anitescu's convex relaxation with pyramid friction:
    ``min 1/2 v^T M v - v^T M v*`` subject to ``(J_n + mu D_j) v + phi/h >= 0``
    for every pyramid edge ``j``, solved by Clarabel
    (:func:`mechmanip.solvers.solve_conic`);
``"anitescu-socp"``
    the same with exact cones, ``||mu J_t v|| <= J_n v + phi/h``.

Examples
--------
A unit point mass on the floor under gravity for one step of 0.01 s: the floor
takes the impulse ``m g h``.

>>> import numpy as np
>>> from mechmanip.lcp.contact_detection import halfspace_contacts
>>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
>>> floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
>>> v_star = np.array([0.0, -0.0981, 0.0])
>>> contacts = halfspace_contacts([np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor],
...     [contact_frame(floor.normal, 2)], np.zeros(3), v_star, h=0.01, activation=1e-3,
...     impact_speed=1e-3)
>>> step = stewart_trinkle_step(np.eye(3), v_star, contacts)
>>> round(float(step.normal_impulses[0]), 6), step.velocity.round(12) + 0.0
(0.0981, array([0., 0., 0.]))
"""

from __future__ import annotations

import enum
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import SolverError, ValidationError
from mechmanip.lcp.complementarity import lemke
from mechmanip.lcp.contact_detection import ActiveContacts
from mechmanip.results import SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.tolerances import (
    STEP_LCP_RTOL,
    STEP_POLISH_MAX_ITERATIONS,
    STEP_REGULARISATION_RTOL,
)
from mechmanip.typing import FloatArray

__all__ = [
    "Method",
    "StepImpulses",
    "anitescu_step",
    "step_lcp_residual",
    "stewart_trinkle_lcp",
    "stewart_trinkle_step",
]


class Method(enum.Enum):
    """Time-stepping formulation."""

    STEWART_TRINKLE = "stewart-trinkle"
    ANITESCU_QP = "anitescu-qp"
    ANITESCU_SOCP = "anitescu-socp"


@dataclass(frozen=True, slots=True, eq=False)
class StepImpulses(ArrayValue):
    """The answer of one step's contact problem.

    Attributes
    ----------
    velocity : numpy.ndarray, shape (N,)
        ``v+``, the velocity at the end of the step.
    normal_impulses : numpy.ndarray, shape (c,)
    friction_impulses : numpy.ndarray, shape (c, d - 1)
        In each contact's tangent basis.
    stats : SolverStats
        Lemke's or Clarabel's statistics (Clarabel's own status word, and
        ``inaccurate`` for its reduced-accuracy answers).

    Examples
    --------
    >>> StepImpulses(np.zeros(3), np.zeros(0), np.zeros((0, 1)),
    ...              SolverStats("lemke", "solved")).stats.solver
    'lemke'
    """

    velocity: FloatArray
    normal_impulses: FloatArray
    friction_impulses: FloatArray
    stats: SolverStats

    def __post_init__(self) -> None:
        self._freeze_arrays()


def stewart_trinkle_lcp(
    minv: FloatArray, v_star: FloatArray, contacts: ActiveContacts
) -> tuple[FloatArray, FloatArray]:
    """The Stewart-Trinkle LCP ``(M, q)`` of one step, in ``z = (c_n, beta, lambda)``.

    Parameters
    ----------
    minv : numpy.ndarray, shape (N, N)
        Inverse generalised mass matrix (zero blocks for fixed bodies).
    v_star : numpy.ndarray, shape (N,)
    contacts : ActiveContacts
        At least one contact.

    Returns
    -------
    m : numpy.ndarray, shape (n, n)
        ``n = c (k + 2)`` for ``c`` contacts with ``k`` pyramid edges each.
    q : numpy.ndarray, shape (n,)

    Examples
    --------
    >>> from mechmanip.lcp.contact_detection import halfspace_contacts
    >>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
    >>> floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    >>> c = halfspace_contacts([np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor],
    ...     [contact_frame(floor.normal, 2)], np.zeros(3), np.zeros(3), h=0.01,
    ...     activation=1e-3, impact_speed=1e-3)
    >>> m, q = stewart_trinkle_lcp(np.eye(3), np.array([0.0, -0.1, 0.0]), c)
    >>> m.shape, q.tolist()
    ((4, 4), [-0.1, 0.0, 0.0, 0.0])
    """
    nc = contacts.count
    k = contacts.jd.shape[1]
    jn = contacts.jn
    jd = contacts.jd.reshape(nc * k, -1)
    a = np.vstack((jn, jd))
    size = nc + nc * k + nc
    m = np.zeros((size, size))
    m[: nc + nc * k, : nc + nc * k] = _delassus(a, minv, 3 if contacts.jt.shape[1] == 1 else 6)
    e = np.repeat(np.eye(nc), k, axis=0)  # (nc k, nc): contact of each pyramid edge
    m[nc : nc + nc * k, nc + nc * k :] = e
    m[nc + nc * k :, :nc] = np.diag(contacts.mu)
    m[nc + nc * k :, nc : nc + nc * k] = -e.T
    q = np.concatenate((jn @ v_star + contacts.target, jd @ v_star, np.zeros(nc)))
    return m, q


def _delassus(a: FloatArray, minv: FloatArray, dof: int) -> FloatArray:
    """``A M^-1 A^T``, body by body when ``M^-1`` is block diagonal (each contact row
    touches at most two bodies: small products instead of one large one)."""
    n = minv.shape[0]
    blocks = [slice(k, k + dof) for k in range(0, n, dof)]
    if n % dof or len(blocks) == 1:
        return np.asarray(a @ minv @ a.T)
    diagonal = np.zeros_like(minv)
    for blk in blocks:
        diagonal[blk, blk] = minv[blk, blk]
    if not np.array_equal(diagonal, minv):
        return np.asarray(a @ minv @ a.T)
    out = np.zeros((a.shape[0], a.shape[0]))
    for blk in blocks:
        rows = np.nonzero(np.any(a[:, blk] != 0.0, axis=1))[0]
        mb = minv[blk, blk]
        if rows.size == 0 or not mb.any():
            continue  # untouched or fixed
        ab = a[rows, blk]
        out[np.ix_(rows, rows)] += ab @ mb @ ab.T
    return out


def step_lcp_residual(
    m: FloatArray, q: FloatArray, z: FloatArray, blocks: Sequence[int] | None = None
) -> float:
    """Scale-free complementarity residual of an LCP answer, block by block.

    Each row ``i`` is measured in the units of ``w_i``: the violation
    ``max(-w_i, -z_i, |min(a_i z_i, w_i)|)`` (``a_i`` the row's largest
    ``|M_ij|``, which turns ``z_i`` into ``w`` units) over its block's scale
    ``max_i ((|M| |z|)_i + |q_i|)``. The Stewart-Trinkle LCP has three blocks
    of rows in different units (normal speeds, pyramid speeds, impulses), so
    each is measured against its own scale.

    Parameters
    ----------
    m, q, z : numpy.ndarray
        The LCP and a candidate ``z``.
    blocks : sequence of int, optional
        Sizes of consecutive row blocks (default: one block); for
        :func:`stewart_trinkle_lcp` ``(c, c k, c)``.

    Returns
    -------
    float
        0 for an exact answer; ``inf`` when a block of zero scale is violated.

    Examples
    --------
    >>> m, q = np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-5.0, -6.0])
    >>> step_lcp_residual(m, q, np.array([4.0, 7.0]) / 3.0) < 1e-15
    True
    >>> bool(step_lcp_residual(1e12 * m, 1e12 * q, np.array([1.3, 2.3])) > 1e-3)
    True
    """
    zz = np.asarray(z, dtype=np.float64)
    w = m @ zz + q
    a = np.abs(m).max(axis=1)
    a = np.where(a > 0.0, a, 1.0)
    violation = np.maximum(
        np.maximum(-w, -zz), np.abs(np.minimum(a * np.maximum(zz, 0.0), np.maximum(w, 0.0)))
    )
    scale = np.abs(m) @ np.abs(zz) + np.abs(q)
    sizes = [q.shape[0]] if blocks is None else [int(b) for b in blocks]
    if sum(sizes) != q.shape[0]:
        raise ValidationError(f"Expected block sizes summing to {q.shape[0]}, got {sizes}")
    worst, lo = 0.0, 0
    for size in sizes:
        hi = lo + size
        if hi > lo:
            v, s = float(violation[lo:hi].max()), float(scale[lo:hi].max())
            if v > 0.0:
                worst = max(worst, v / s if s > 0.0 else math.inf)
        lo = hi
    return worst


def _reason(error: BaseException) -> str:
    return f"{type(error).__name__}: {error}"


def _lemke_attempt(
    m: FloatArray, q: FloatArray
) -> tuple[FloatArray | None, FloatArray | None, SolverStats, str]:
    """One Lemke solve: ``(z, last, stats, why)``: ``z`` when Lemke says solved, else
    ``None`` with Lemke's last point ``last`` (if any) and why it gave no answer."""
    try:
        sol = lemke(m, q)
    except SolverError as error:  # a failed re-check (CertificateError) or a kernel failure
        return None, None, SolverStats("lemke", "error"), _reason(error)
    z = np.asarray(sol.z, dtype=np.float64)
    if sol.status is not Status.SOLVED:
        return None, z, sol.stats, f"{sol.status.value} ({sol.stats.status})"
    return z, None, sol.stats, ""


def _polish(
    m: FloatArray, q: FloatArray, guess: FloatArray, blocks: Sequence[int], rtol: float
) -> tuple[FloatArray, int] | None:
    """Block principal pivoting (Judice and Pires 1994) from a near-solution: the basis
    ``S = {z_i > w_i}`` is solved exactly (least squares for the singular blocks of
    redundant contacts) and the infeasible indices flipped, a few times."""
    w = m @ guess + q
    basic = guess > w
    for iteration in range(1, STEP_POLISH_MAX_ITERATIONS + 1):
        z = np.zeros_like(q)
        if basic.any():
            sub = m[np.ix_(basic, basic)]
            z[basic] = np.linalg.lstsq(sub, -q[basic], rcond=None)[0]
        if step_lcp_residual(m, q, z, blocks=blocks) <= rtol:
            return z, iteration
        w = m @ z + q
        drop, add = basic & (z < 0.0), ~basic & (w < 0.0)
        if not (drop.any() or add.any()):
            return None
        basic = (basic & ~drop) | add
    return None


def _equilibration(m: FloatArray, q: FloatArray) -> tuple[FloatArray, float]:
    """Diagonal ``D`` (``z = D z'``) and a ``q`` scale ``t`` so that ``D M D`` has rows of
    largest entry near 1 and ``D q / t`` has largest entry 1."""
    a = np.abs(m).max(axis=1)
    positive = a[a > 0.0]
    fill = float(np.exp(np.log(positive).mean())) if positive.size else 1.0
    d = 1.0 / np.sqrt(np.where(a > 0.0, a, fill))
    t = float(np.abs(d * q).max())
    return d, (t if t > 0.0 else 1.0)


def stewart_trinkle_step(
    minv: FloatArray,
    v_star: FloatArray,
    contacts: ActiveContacts,
    *,
    mass: FloatArray | None = None,
    held: np.ndarray | None = None,
    rtol: float = STEP_LCP_RTOL,
    regularisation_rtol: float = STEP_REGULARISATION_RTOL,
) -> StepImpulses:
    """The Stewart-Trinkle LCP in ``(c_n, beta, lambda)``, solved by Lemke's method,
    with fallbacks so that a solvable step is never abandoned.

    The formulations are tried in order until one gives an answer that passes
    the scale-free re-check (:func:`step_lcp_residual` at most ``rtol``):

    1. Lemke on the LCP as posed (``stats.solver`` is Lemke's, e.g. ``"lemke/numba"``);
    2. Lemke on the equilibrated LCP ``(D M D, D q / t)``
       (``"lemke/numba (rescaled)"``);
    3. Lemke on the regularised equilibrated LCP ``D M D + eps I``, ``eps`` =
       ``regularisation_rtol`` times its largest entry (``"... (regularised)"``;
       ``stats.inaccurate`` when its answer misses ``rtol`` on the original
       LCP but is within ``sqrt(rtol)``);
    4. when ``mass`` is given, Anitescu's convex QP relaxation of the same step
       (:func:`anitescu_step`, ``"clarabel (anitescu-qp)"``), which is always
       solvable; it is a different model (it lifts sliding contacts off by
       ``h mu |u_t|``), and ``stats.attempts`` says that it answered.

    ``stats.attempts`` lists every formulation tried with the reason each
    earlier one gave no answer (empty when the first answered).

    Parameters
    ----------
    minv : numpy.ndarray, shape (N, N)
        Inverse generalised mass matrix (zero blocks for fixed bodies).
    v_star : numpy.ndarray, shape (N,)
        Free-flight velocity at the end of the step.
    contacts : ActiveContacts
    mass : numpy.ndarray, shape (N, N), optional
        Generalised mass matrix, for the QP fallback.
    held : numpy.ndarray of int, optional
        Velocity entries of fixed bodies (for the QP fallback).
    rtol : float
        Scale-free residual an answer must meet
        (:data:`~mechmanip.tolerances.STEP_LCP_RTOL`).
    regularisation_rtol : float
        Relative size of the regularisation ``eps``
        (:data:`~mechmanip.tolerances.STEP_REGULARISATION_RTOL`).

    Returns
    -------
    StepImpulses

    Raises
    ------
    SolverError
        When no formulation gives an answer; the message lists each one and why.

    Examples
    --------
    See the module docstring (a point mass resting on the floor).

    >>> from mechmanip.lcp.contact_detection import ActiveContacts
    >>> none = ActiveContacts.concatenate([], 2, 3)
    >>> stewart_trinkle_step(np.eye(3), np.ones(3), none).velocity
    array([1., 1., 1.])
    """
    nc = contacts.count
    if nc == 0:
        empty = np.zeros((0, contacts.basis.shape[1]))
        return StepImpulses(v_star.copy(), np.zeros(0), empty, SolverStats("none", "no contacts"))
    start = time.perf_counter()
    m, q = stewart_trinkle_lcp(minv, v_star, contacts)
    blocks = (nc, nc * contacts.jd.shape[1], nc)
    tried: list[str] = []

    def finish(z: FloatArray, stats: SolverStats, label: str, inaccurate: bool) -> StepImpulses:
        k = contacts.jd.shape[1]
        cn = np.array(z[:nc])
        beta = np.array(z[nc : nc + nc * k]).reshape(nc, k)
        jd = contacts.jd.reshape(nc * k, -1)
        new_v = v_star + minv @ (contacts.jn.T @ cn + jd.T @ beta.reshape(-1))
        ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, beta)
        attempts = (*tried, label) if tried else ()
        out = SolverStats(
            label, stats.status, stats.iterations, time.perf_counter() - start, attempts,
            inaccurate or stats.inaccurate,
        )  # fmt: skip
        return StepImpulses(new_v, cn, ft, out)

    d, t = _equilibration(m, q)
    ms, qs = d[:, None] * m * d[None, :], d * q / t
    eps = regularisation_rtol * float(np.abs(ms).max())
    # (label, LCP to solve, back to the original z, accepted residual)
    forms = (
        ("", m, q, 1.0, np.ones_like(q), rtol),
        (" (rescaled)", ms, qs, t, d, rtol),
        (" (regularised)", ms + eps * np.eye(ms.shape[0]), qs, t, d, math.sqrt(rtol)),
    )
    for suffix, mm, qq, scale, diag, accept in forms:
        z, last, lemke_stats, why = _lemke_attempt(mm, qq)
        name = lemke_stats.solver + suffix
        if z is None and last is not None and lemke_stats.status == "solved":
            # Lemke's own check refused a pivoting solution (e.g. a row whose terms are
            # all at rounding level): the step's block residual decides
            z, why = last, f"{why}, "
        if z is not None:
            z = diag * z * scale
            residual = step_lcp_residual(m, q, z, blocks=blocks)
            if residual <= accept:
                if why:
                    lemke_stats = replace(lemke_stats, status=f"{why}step residual {residual:.2g}")
                return finish(z, lemke_stats, name, residual > rtol)
            why = f"{why}residual {residual:.3g} > {accept:g}"
        tried.append(f"{name}: {why}")
        guess = z if z is not None else None if last is None else diag * last * scale
        if guess is not None:
            polished = _polish(m, q, guess, blocks, rtol)
            label = f"{name} + principal pivoting"
            if polished is not None:
                return finish(polished[0], SolverStats(label, "solved", polished[1]), label, False)
            tried.append(f"{label}: no basis within {rtol:g}")

    if mass is not None:
        try:
            answer = anitescu_step(mass, v_star, contacts, held=held)
        except SolverError as error:
            tried.append(f"clarabel (anitescu-qp): {_reason(error)}")
        else:
            # the relaxation's impulses as a basis guess for the LCP itself
            kk = contacts.jd.shape[1]
            along = np.einsum("ckd,cmd,cm->ck", contacts.dirs, contacts.basis,
                              answer.friction_impulses)  # fmt: skip
            slip = -np.einsum("ckn,n->ck", contacts.jd, answer.velocity).min(axis=1)
            guess = np.concatenate((
                answer.normal_impulses, np.maximum(along, 0.0).reshape(nc * kk),
                np.maximum(slip, 0.0),
            ))  # fmt: skip
            polished = _polish(m, q, guess, blocks, rtol)
            if polished is not None:
                label = "clarabel (anitescu-qp) + principal pivoting"
                return finish(polished[0], SolverStats(label, "solved", polished[1]), label, False)
            tried.append("clarabel (anitescu-qp) + principal pivoting: no basis within rtol")
            s = answer.stats
            label = f"{s.solver} (anitescu-qp)"
            out = SolverStats(
                label, s.status, s.iterations, time.perf_counter() - start, (*tried, label),
                s.inaccurate,
            )  # fmt: skip
            return StepImpulses(
                answer.velocity, answer.normal_impulses, answer.friction_impulses, out
            )
    raise SolverError(
        f"Stewart-Trinkle step on {nc} contacts (LCP n = {q.shape[0]}, min q = "
        f"{float(q.min()):.3g}): no formulation gave an answer: " + "; ".join(tried)
    )


def anitescu_step(
    mass: FloatArray,
    v_star: FloatArray,
    contacts: ActiveContacts,
    *,
    held: np.ndarray | None = None,
    exact_cones: bool = False,
) -> StepImpulses:
    """Anitescu's relaxation as a QP (pyramids) or SOCP (exact cones), solved by Clarabel.

    Parameters
    ----------
    mass : numpy.ndarray, shape (N, N)
        Generalised mass matrix.
    v_star : numpy.ndarray, shape (N,)
    contacts : ActiveContacts
    held : numpy.ndarray of int, optional
        Velocity entries held at zero (fixed bodies), posed as equality rows.
    exact_cones : bool
        Second-order cones ``||mu J_t v|| <= J_n v + phi/h`` instead of one
        inequality per pyramid edge.

    Returns
    -------
    StepImpulses
        Clarabel's statistics (``inaccurate`` when it answered ``AlmostSolved``).

    Raises
    ------
    SolverError
        When Clarabel does not answer ``Solved`` or ``AlmostSolved``.

    Examples
    --------
    >>> from mechmanip.lcp.contact_detection import halfspace_contacts
    >>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
    >>> floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    >>> v_star = np.array([0.0, -0.0981, 0.0])
    >>> contacts = halfspace_contacts([np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor],
    ...     [contact_frame(floor.normal, 2)], np.zeros(3), v_star, h=0.01, activation=1e-3,
    ...     impact_speed=1e-3)
    >>> step = anitescu_step(np.eye(3), v_star, contacts, exact_cones=True)
    >>> round(float(step.normal_impulses[0]), 6), step.stats.solver
    (0.0981, 'clarabel')
    """
    import clarabel
    from scipy import sparse

    nc, k = contacts.count, contacts.jd.shape[1]
    mu = contacts.mu
    cones: list[object]
    if not exact_cones:
        # (J_n + mu J_dj) v + phi/h >= 0 for every pyramid edge j
        g = (contacts.jn[:, None, :] + mu[:, None, None] * contacts.jd).reshape(nc * k, -1)
        b = np.repeat(contacts.target, k)
        cones = [clarabel.NonnegativeConeT(g.shape[0])]
    else:
        # (J_n v + phi/h, mu J_t v) in the second-order cone
        m = contacts.jt.shape[1]
        g = np.concatenate((contacts.jn[:, None, :], mu[:, None, None] * contacts.jt), axis=1)
        g = g.reshape(nc * (1 + m), -1)
        b = np.column_stack((contacts.target, np.zeros((nc, m)))).reshape(-1)
        cones = [clarabel.SecondOrderConeT(1 + m) for _ in range(nc)]
    held = np.zeros(0, dtype=np.int64) if held is None else np.asarray(held, dtype=np.int64)
    if held.size:  # fixed bodies: v = 0 on their entries, as equality rows first
        eye = np.eye(g.shape[1])[held]
        g = np.vstack((-eye, g))
        b = np.concatenate((np.zeros(held.size), b))
        cones = [clarabel.ZeroConeT(held.size), *cones]
    sol = solve_conic(
        sparse.triu(sparse.csc_matrix(mass)).tocsc(), -mass @ v_star, sparse.csc_matrix(-g),
        b, cones,
    )  # fmt: skip
    if sol.status is not Status.OPTIMAL:
        raise SolverError(f"Anitescu step: Clarabel ended with {sol.stats.status}")
    new_v = sol.x.copy()
    new_v[held] = 0.0  # exactly, not to the solver's tolerance
    z = sol.z[held.size :]  # impulses of the contact rows
    if not exact_cones:
        zc = z.reshape(nc, k)
        cn = zc.sum(axis=1)
        ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, mu[:, None] * zc)
    else:
        zc = z.reshape(nc, -1)
        cn = zc[:, 0].copy()
        ft = mu[:, None] * zc[:, 1:]
    return StepImpulses(new_v, cn, ft, sol.stats)
