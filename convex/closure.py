"""Form and force closure of grasps and fixtures, with certificates (Mason 2001, 5.3, 7.1).

A set of contacts is in **force closure** when the wrenches the contacts can
apply positively span wrench space (def. 7.1): any external wrench can be
balanced. **First-order form closure** is force closure with frictionless
contacts (def. 7.3), i.e. of the contact normals alone.

Two formulations are provided:

``friction="pyramid"`` (default)
    Each friction cone is replaced by its generators (planar: the two exact
    edges; spatial: an inscribed pyramid with ``edges`` edges; soft fingers add
    two torsion edges). Closure is then :func:`~mechmanip.convex.cones.cone_is_full_space`
    of the generators: one non-negative least-squares solve that yields the
    strictly positive multipliers ``k`` with ``W k = 0`` when closure holds,
    or a non-zero twist ``t`` with ``W^T t >= 0`` when it does not.
``friction="cone"``
    The exact second-order cones, decided by Clarabel (a conic feasibility
    problem). Closure holds iff ``sum_i B_i y_i = -sum_i B_i e_0`` has a
    solution with every ``y_i`` in its second-order cone and ``rank B = d``;
    the forces ``y_i + e_0`` are strictly inside their cones and sum to zero.
    When infeasible, Clarabel's certificate is a twist ``t`` with
    ``B_i^T t`` in the cone for every contact: every wrench any contact can
    apply does non-negative power on ``t``.

Every certificate is re-checked in NumPy before the result is returned; a
failed check raises :class:`~mechmanip.errors.CertificateError`.

Examples
--------
The square of figure 5.8 with four frictionless fingers (signs restored):

>>> from mechmanip import Contact
>>> from mechmanip.convex.closure import form_closure
>>> fingers = [Contact.frictionless([-1, -1], [0, 1]), Contact.frictionless([-1, -1], [1, 0]),
...            Contact.frictionless([1, 1], [0, -1]), Contact.frictionless([1, 1], [-1, 0])]
>>> form_closure(fingers).holds
True
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np

from mechmanip._deprecation import module_getattr, renamed_keyword
from mechmanip.contact import Contact, stacked_wrench_matrix, validate_contacts
from mechmanip.convex.cones import full_space_test
from mechmanip.convex.statics_results import (
    ClosureResult,
    StaticsFrame,
    caller_escape,
    check_balance,
    cone_blocks,
    cone_escape_to_caller,
    statics_frame,
)
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.results import SolverStats, Status
from mechmanip.screws import power_covector
from mechmanip.tolerances import (
    CERTIFICATE_ATOL,
    PYRAMID_EDGES,
    RANK_RTOL,
    SCALE_FLOOR,
    STATICS_CONE_ATOL,
    UNIT_ATOL,
)
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_edge_count, as_finite_array, as_positive, frozen_copy

__all__ = [
    "ClosureResult",
    "force_closure",
    "force_closure_batch",
    "force_closure_planar_batch",
    "form_closure",
]


# ClosureStatus is now the one vocabulary mechmanip.results.Status (CLOSURE is HOLDS,
# NOT_CLOSURE is FAILS); the old name stays for one release and warns.
__getattr__ = module_getattr(
    "mechmanip.convex.closure", {"ClosureStatus": ("mechmanip.results", "Status")}
)


#: Rounding allowance of a caller-frame re-check, 64 units in the last place of its terms.
_ROUNDING = 64.0 * float(np.finfo(np.float64).eps)
#: Rows of a planar (3) or spatial (6) wrench that are forces (1) or moments (lever).
_CARRY_FORCE = {2: np.array([1.0, 1.0, 0.0]), 3: np.repeat([1.0, 0.0], 3)}
_CARRY_LEVER = {2: np.array([0.0, 0.0, 1.0]), 3: np.repeat([0.0, 1.0], 3)}


def _elapsed(stats: SolverStats, start: float) -> SolverStats:
    """``stats`` with the wall time of the whole decision."""
    return SolverStats(
        stats.solver, stats.status, stats.iterations, time.perf_counter() - start,
        stats.attempts, stats.inaccurate,
    )  # fmt: skip


def _pyramid_closure(
    contacts: list[Contact],
    *,
    edges: int,
    inscribed: bool,
    frame: StaticsFrame,
    atol: float,
    rtol: float,
    start: float,
) -> ClosureResult:
    as_edge_count(edges)
    w, owner = stacked_wrench_matrix(contacts, int(edges), bool(inscribed))
    wn = frame.normalise(w, owner, contacts)
    test = full_space_test(wn.T, atol=atol, rtol=rtol, start=start)
    w.setflags(write=False)  # freshly built here: freeze in place instead of copying
    norms = np.sqrt(np.einsum("ij,ij->j", wn, wn))
    band = atol * float(norms.max())
    escape = None
    if test.separating_vector is not None:
        # the normalised check allows band = atol max|g|; caller_escape allows tol |g_j|
        ratio = float(norms.max()) / max(float(norms.min()), SCALE_FLOOR)
        escape = caller_escape(frame, test.separating_vector, w, wn, 2.0 * atol * ratio)
    if test.multipliers is not None:
        _check_caller_balance(frame, w, test.multipliers, band, float(norms.max()))
    return ClosureResult(
        test.status,
        test.margin,
        w,
        owner,
        test.multipliers,
        escape,
        test.rank,
        test.stats,  # timed from ``start``: the whole decision
        frame.point,
        frame.length,
    )


def _check_caller_balance(
    frame: StaticsFrame, w: FloatArray, k: FloatArray, band: float, size: float
) -> None:
    """Re-check closure multipliers in the caller's frame: ``|(W k)_i|`` within the
    normalised check's ``band`` carried over by the frame's map (``|T_i| band``: 1 for a
    force row, ``sqrt(L^2 + |r|^2)`` for a moment row) plus the rounding of the terms
    (``size`` is the largest normalised generator norm)."""
    dim = frame.dim
    r = frame.point
    lever = math.sqrt(frame.length * frame.length + float(r @ r))
    carry = _CARRY_LEVER[dim] * lever + _CARRY_FORCE[dim]
    allowed = (2.0 * band + _ROUNDING * size) * carry + _ROUNDING * (np.abs(w) @ k)
    if not bool((np.abs(w @ k) <= allowed).all()):  # k > 0: |k| = k
        raise CertificateError("closure: the multipliers do not balance in the caller's frame")


def _check_cone_closure(
    blocks: list[FloatArray], y: FloatArray, atol: float
) -> tuple[FloatArray, float]:
    """Re-check exact-cone closure forces; return them scaled to sum 1 and the margin."""
    forces = []
    depth = np.inf
    offset = 0
    for b in blocks:
        m = b.shape[1]
        yi = y[offset : offset + m].copy()
        yi[0] += 1.0
        slack = yi[0] - float(np.linalg.norm(yi[1:]))
        depth = min(depth, slack / yi[0])
        forces.append(yi)
        offset += m
    k = np.concatenate(forces)
    k = k / float(np.sum(np.concatenate([f[:1] for f in forces])))
    resid = float(np.linalg.norm(np.hstack(blocks) @ k))
    if not depth > 0.0 or resid > atol * max(1.0, float(np.abs(np.hstack(blocks)).max())):
        raise CertificateError(
            f"exact-cone closure: force check failed (min depth {depth:.3g}, |B y| = {resid:.3g})"
        )
    return k, float(depth)


def _clarabel_cone_closure(
    contacts: list[Contact], *, frame: StaticsFrame, atol: float, rtol: float, start: float
) -> ClosureResult:
    from mechmanip.convex.socp import project_onto_cone_sum

    cblocks = cone_blocks(contacts)
    b_all = np.hstack(cblocks)
    d, _ = b_all.shape
    owner = np.concatenate([np.full(b.shape[1], i, dtype=np.int64) for i, b in enumerate(cblocks)])
    nb_all = frame.normalise(b_all, owner, contacts)
    blocks = [nb_all[:, owner == i] for i in range(len(cblocks))]
    sv = np.linalg.svd(nb_all, compute_uv=False)
    rank = int(np.sum(sv > rtol * float(sv[0])))

    def result(
        status: Status,
        margin: float,
        k: FloatArray | None,
        t: FloatArray | None,
        stats: SolverStats,
    ) -> ClosureResult:
        twist = None if t is None else frozen_copy(power_covector(t))
        multipliers = None if k is None else frozen_copy(k)
        return ClosureResult(
            status, margin, frozen_copy(b_all), owner, multipliers, twist, rank,
            _elapsed(stats, start), frame.point, frame.length,
        )  # fmt: skip

    if rank < d:
        _, _, vt = np.linalg.svd(nb_all.T)
        u = vt[-1] if vt.shape[0] == d else np.eye(d)[0]
        # a null twist has zero power against every contact: t and -t both escape
        t = cone_escape_to_caller(frame, u, cblocks, blocks, max(atol, rtol), "exact-cone closure")
        return result(Status.FAILS, -1.0, None, t, SolverStats("closed-form", "rank-deficient"))
    axes = np.column_stack([b[:, 0] for b in blocks]).sum(axis=1)
    proj = project_onto_cone_sum(blocks, -axes)
    scale = max(float(np.abs(nb_all).max()), SCALE_FLOOR)
    # an answer Clarabel flags as inaccurate is re-checked exactly as a clean one
    if proj.distance <= atol * scale * len(blocks):
        k, depth = _check_cone_closure(blocks, np.array(proj.forces), 10.0 * atol * len(blocks))
        check_balance(b_all, k, 10.0 * atol * len(blocks), "exact-cone closure")
        return result(Status.HOLDS, depth, k, None, proj.stats)
    t = cone_escape_to_caller(
        frame, np.array(proj.separating), cblocks, blocks, atol, "exact-cone closure"
    )
    margin = -proj.distance / max(float(np.linalg.norm(axes)), SCALE_FLOOR)
    return result(Status.FAILS, margin, None, t, proj.stats)


def force_closure(
    contacts: Sequence[Contact],
    *,
    friction: str = "pyramid",
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    torque_scale: float | None = None,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
    cone_atol: float = STATICS_CONE_ATOL,
    backend: str = "direct",
) -> ClosureResult:
    """Decide force closure of planar or spatial contacts (def. 7.1), with a certificate.

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial; each contact's own ``mu`` and model are used.
    friction : {"pyramid", "cone"}
        Linearised friction cones (exact in the plane) or exact second-order
        cones (solved with Clarabel).
    edges : int
        Pyramid edges per spatial Coulomb contact (default
        :data:`mechmanip.tolerances.PYRAMID_EDGES`).
    inscribed : bool
        Inscribed (conservative) or circumscribed pyramids.
    origin : array_like, optional
        The reference point wrenches are formed about to decide (e.g. the
        body's centre of mass); default the contacts' centroid. The decision
        does not depend on it, nor on where the coordinate origin is: the
        problem is solved about this point with moments divided by
        ``length_scale``, so its tolerances are relative to the grasp's own
        force and length scales. Certificates are in the caller's frame.
    length_scale : float, optional
        The length dividing moments (default: the largest distance from the
        reference point to a contact). It changes the margin, never the decision.
    torque_scale : float, optional
        The former name of ``length_scale``: deprecated (warns), goes in the next release.
    atol, rtol : float
        Certificate tolerance (relative to the normalised data, whose
        generators have unit normal force) and rank tolerance.
    cone_atol : float
        Tolerance of the exact-cone (Clarabel) answers, relative to the
        normalised data (:data:`mechmanip.tolerances.STATICS_CONE_ATOL`).
    backend : {"direct", "cvxpy"}
        ``"direct"`` (NNLS, Clarabel called directly) or the cvxpy model of
        :func:`mechmanip.convex.modeling.closure_problem` (slower; same decisions
        away from margins below about ``1e-7``).

    Returns
    -------
    ClosureResult

    Notes
    -----
    The boundary band: certificates are checked at ``atol`` times the largest
    normalised generator (an escape's powers ``>= -atol max|g|``; multipliers
    ``> 0`` with ``|W k| <= atol max|g|``), so the pyramid decision is the
    exact one whenever the signed distance of 0 to the boundary of the
    generators' hull exceeds ``atol`` (``1e-9``) relative to their size; within
    that band either answer may come, its certificate re-checked at ``atol``.

    Raises
    ------
    ValidationError
        Empty or mixed contact lists, unknown ``friction``.
    CertificateError, SolverError
        If the solver's answer fails its re-check.

    Examples
    --------
    Two frictional fingers squeezing a disc along a diameter: with
    ``mu = 0.5`` the grasp is in force closure in the plane, wherever it is:

    >>> from mechmanip import Contact
    >>> grasp = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
    >>> r = force_closure(grasp)
    >>> r.holds, r.reference, r.length_scale
    (True, array([0., 0.]), 1.0)
    >>> far = [Contact(c.point + 1e6, c.normal, mu=0.5) for c in grasp]
    >>> force_closure(far).holds
    True
    >>> no = force_closure([Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])])
    >>> no.holds, no.escape_twist      # turning about the centroid
    (False, array([0., 0., 1.]))
    """
    start = time.perf_counter()
    items = validate_contacts(contacts)
    frame = statics_frame(
        items, origin=origin, length_scale=_length("force_closure", length_scale, torque_scale)
    )
    if backend == "cvxpy":
        from mechmanip.convex.modeling import solve_closure_cvxpy

        return solve_closure_cvxpy(
            items, friction=friction, edges=edges, inscribed=inscribed, origin=frame.point,
            length_scale=frame.length,
        )  # fmt: skip
    if backend != "direct":
        raise ValidationError(f"Expected backend to be 'direct' or 'cvxpy', got {backend!r}")
    if friction == "pyramid":
        return _pyramid_closure(
            items, edges=edges, inscribed=inscribed, frame=frame, atol=atol, rtol=rtol,
            start=start,
        )  # fmt: skip
    if friction == "cone":
        if items[0].dim == 2:
            # planar friction cones have two edges: the pyramid is the exact cone
            return _pyramid_closure(
                items, edges=4, inscribed=True, frame=frame, atol=atol, rtol=rtol, start=start
            )
        return _clarabel_cone_closure(items, frame=frame, atol=cone_atol, rtol=rtol, start=start)
    raise ValidationError(f"Expected friction to be 'pyramid' or 'cone', got {friction!r}")


def form_closure(
    contacts: Sequence[Contact],
    *,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
    torque_scale: float | None = None,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
) -> ClosureResult:
    """First-order form closure (def. 7.3): force closure of the contact normals alone.

    Friction coefficients are ignored. In the plane at least 4 contacts are
    needed, in space at least 7 (theorem 5.6). ``origin``, ``length_scale``
    (former name ``torque_scale``, deprecated), ``atol`` and ``rtol`` are those of
    :func:`force_closure`: the decision is formed about the contacts' centroid
    (or ``origin``) and does not depend on the caller's frame.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> three = [Contact([0, -1], [0, 1]), Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])]
    >>> form_closure(three).holds
    False
    """
    start = time.perf_counter()
    items = [Contact.frictionless(c.point, c.normal) for c in validate_contacts(contacts)]
    frame = statics_frame(
        items, origin=origin, length_scale=_length("form_closure", length_scale, torque_scale)
    )
    return _pyramid_closure(
        items, edges=4, inscribed=True, frame=frame, atol=atol, rtol=rtol, start=start
    )


def _length(function: str, length_scale: float | None, torque_scale: float | None) -> float | None:
    """The one length scale of ``length_scale=`` and its former name ``torque_scale=``
    (which warns)."""
    if torque_scale is None:
        return length_scale
    value: float = renamed_keyword(
        function, ("torque_scale", torque_scale), ("length_scale", length_scale), torque_scale
    )
    return as_positive(value, name="torque_scale")


# ----------------------------------------------------------------------------
# Batched planar closure (exact, vectorised)
# ----------------------------------------------------------------------------


#: Grasps per block in the batched planar test (keeps the (block, pairs, K) arrays in cache).
_BATCH_CHUNK = 512


def _any_last(flags: np.ndarray) -> np.ndarray:
    """``flags.any(axis=-1)`` for a C-contiguous bool array whose last axis is a multiple of 8."""
    words = np.ascontiguousarray(flags).view(np.uint64)
    return np.asarray(words.any(axis=-1) if words.shape[-1] > 1 else words[..., 0] != 0)


def _planar_chunk(
    w: FloatArray, ii: IntArray, jj: IntArray, atol: float
) -> tuple[np.ndarray, FloatArray]:
    """Exact planar closure of a block of grasps by the pair test (see the caller)."""
    a, b = w[:, ii, :], w[:, jj, :]
    t = np.empty_like(a)  # normals of the planes through the origin and two generators
    t[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    t[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    t[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    tnorm = np.sqrt(np.einsum("bpd,bpd->bp", t, t))
    scale = np.sqrt(np.max(np.einsum("bkd,bkd->bk", w, w), axis=1))  # (B,)
    valid = tnorm > atol * (scale * scale)[:, None]
    # powers against the generators padded with zeros to a multiple of 8, so that each
    # row of 8 booleans can be tested at once as one 64-bit word (zero columns are
    # neither negative nor positive)
    padded = np.zeros((w.shape[0], -(-w.shape[1] // 8) * 8, 3))
    padded[:, : w.shape[1]] = w
    powers = np.matmul(t, padded.transpose(0, 2, 1))  # (B, P, K8)
    tol = (atol * scale)[:, None, None] * tnorm[..., None]
    negative = _any_last(powers < -tol)
    positive = _any_last(powers > tol)
    separating = valid & ~(negative & positive)
    any_sep = separating.any(axis=1)
    rank_short = ~valid.any(axis=1)  # every pair degenerate: generators on one line
    holds = ~(any_sep | rank_short)
    escape = np.zeros((w.shape[0], 3))
    idx = np.nonzero(any_sep)[0]
    if idx.size:
        first = np.argmax(separating[idx], axis=1)
        sign = np.where(negative[idx, first], -1.0, 1.0)
        escape[idx] = (sign / tnorm[idx, first])[:, None] * t[idx, first]
    for k in np.nonzero(rank_short & ~any_sep)[0]:
        escape[k] = np.linalg.svd(w[k])[2][-1]
    return holds, escape


def _batch_inputs(
    points: ArrayLike, normals: ArrayLike, mu: ArrayLike | float, dim: int, unit_atol: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Validated ``(B, n, dim)`` points and unit normals, and ``(B, n)`` friction."""
    p = as_finite_array(points, name="points", shape=(None, None, dim))
    nrm = as_finite_array(normals, name="normals", shape=p.shape)
    bsz, n, _ = p.shape
    if n == 0:
        raise ValidationError("Expected at least one contact per grasp, got n = 0")
    if np.any(np.abs(np.linalg.norm(nrm, axis=2) - 1.0) > unit_atol):
        raise ValidationError("Expected unit normals, got some normals with |n| != 1")
    m = np.broadcast_to(np.asarray(mu, dtype=np.float64), (bsz, n))
    if not np.all(np.isfinite(m)) or np.any(m < 0.0):
        raise ValidationError("Expected friction coefficients that are finite and >= 0")
    return p, nrm, m


def force_closure_planar_batch(
    points: ArrayLike,
    normals: ArrayLike,
    mu: ArrayLike | float = 0.0,
    *,
    atol: float = CERTIFICATE_ATOL,
    unit_atol: float = UNIT_ATOL,
) -> tuple[np.ndarray, FloatArray]:
    """Force closure of many planar grasps at once, exactly, without a solver.

    In the plane, wrench space is 3-dimensional and ``pos(W) != R^3`` iff some
    plane through the origin has every generator on one side. Such a plane
    can always be turned until it contains two generators (or the generators
    span less than the space), so it suffices to test the normals
    ``t = w_i x w_j`` of all pairs: closure fails iff for some pair
    ``W^T t >= 0`` or ``W^T t <= 0`` (with ``t != 0``), or all pairs are
    degenerate. This is vectorised over the batch.

    Parameters
    ----------
    points, normals : array_like, shape (B, n, 2)
        Contact points and unit inward normals of ``B`` grasps of ``n`` contacts.
    mu : float or array_like, shape (B, n)
        Friction coefficients (0 for frictionless).
    atol : float
        Relative tolerance on the sign tests.
    unit_atol : float
        Accepted deviation of ``|n|`` from 1.

    Returns
    -------
    holds : numpy.ndarray of bool, shape (B,)
    escape : numpy.ndarray, shape (B, 3)
        For grasps not in closure, a unit twist ``t`` with ``W^T t >= 0``
        (re-checked); zero rows where closure holds.

    Examples
    --------
    >>> import numpy as np
    >>> p = np.array([[[-1, -1], [-1, -1], [1, 1], [1, 1]]], dtype=float)
    >>> n = np.array([[[0, 1], [1, 0], [0, -1], [-1, 0]]], dtype=float)
    >>> holds, _ = force_closure_planar_batch(p, n)
    >>> holds
    array([ True])
    """
    p, nrm, m = _batch_inputs(points, normals, mu, 2, unit_atol)
    bsz, n, _ = p.shape
    tang = np.stack((-nrm[..., 1], nrm[..., 0]), axis=-1)
    dirs = np.concatenate((nrm - m[..., None] * tang, nrm + m[..., None] * tang), axis=1)
    pts = np.concatenate((p, p), axis=1)
    w = np.empty((bsz, 2 * n, 3))
    w[..., :2] = dirs
    w[..., 2] = pts[..., 0] * dirs[..., 1] - pts[..., 1] * dirs[..., 0]
    holds = np.empty(bsz, dtype=bool)
    escape = np.zeros((bsz, 3))
    ii, jj = np.triu_indices(2 * n, 1)
    for lo in range(0, bsz, _BATCH_CHUNK):
        chunk = slice(lo, min(lo + _BATCH_CHUNK, bsz))
        holds[chunk], escape[chunk] = _planar_chunk(w[chunk], ii, jj, atol)
    check = np.einsum("bd,bkd->bk", escape, w)
    scale = np.sqrt(np.max(np.einsum("bkd,bkd->bk", w, w), axis=1))
    bad = (~holds) & np.any(check < -10.0 * atol * scale[:, None], axis=1)
    if np.any(bad):
        raise CertificateError(
            f"planar batch closure: escape twist check failed for {int(bad.sum())} grasps"
        )
    return holds, escape


def _spatial_generators(
    p: FloatArray, nrm: FloatArray, mu: FloatArray, edges: int, inscribed: bool
) -> FloatArray:
    """Pyramid generators of ``B`` spatial grasps at once, shape ``(B, n * edges, 6)``."""
    bsz, n, _ = p.shape
    axis = np.zeros_like(nrm)
    np.put_along_axis(axis, np.argmin(np.abs(nrm), axis=2)[..., None], 1.0, axis=2)
    t1 = np.cross(axis, nrm)
    t1 /= np.linalg.norm(t1, axis=2, keepdims=True)
    t2 = np.cross(nrm, t1)
    a = 2.0 * np.pi * np.arange(edges) / edges
    scale = 1.0 if inscribed else 1.0 / np.cos(np.pi / edges)
    tang = np.cos(a)[:, None] * t1[:, :, None, :] + np.sin(a)[:, None] * t2[:, :, None, :]
    f = nrm[:, :, None, :] + (scale * mu)[:, :, None, None] * tang  # (B, n, edges, 3)
    moments = np.cross(np.broadcast_to(p[:, :, None, :], f.shape), f)
    return np.concatenate((f, moments), axis=3).reshape(bsz, n * edges, 6)


def force_closure_batch(
    points: ArrayLike,
    normals: ArrayLike,
    mu: ArrayLike | float = 0.0,
    *,
    edges: int = PYRAMID_EDGES,
    inscribed: bool = True,
    atol: float = CERTIFICATE_ATOL,
    rtol: float = RANK_RTOL,
    unit_atol: float = UNIT_ATOL,
) -> tuple[np.ndarray, FloatArray]:
    """Force closure of many grasps of ``n`` Coulomb (or frictionless) contacts at once.

    Planar grasps use the exact vectorised pair test of
    :func:`force_closure_planar_batch`. Spatial grasps build every pyramid at
    once and decide each grasp by one NNLS solve with its certificate checked
    (the fallbacks of :func:`force_closure` take over for a grasp whose fast
    certificate fails).

    Parameters
    ----------
    points, normals : array_like, shape (B, n, 2) or (B, n, 3)
        Contact points and unit inward normals.
    mu : float or array_like, shape (B, n)
    edges, inscribed
        Pyramid settings (spatial).
    atol, rtol, unit_atol : float
        Certificate, rank and unit-normal tolerances.

    Returns
    -------
    holds : numpy.ndarray of bool, shape (B,)
    escape : numpy.ndarray, shape (B, 3) or (B, 6)
        Unit escape twists (zero rows where closure holds), in twist coordinates.

    Examples
    --------
    >>> import numpy as np
    >>> corners = np.array([[[1, 1, 1], [-1, -1, 1], [1, -1, -1], [-1, 1, -1]]], dtype=float)
    >>> holds, _ = force_closure_batch(corners, -corners / np.sqrt(3), 0.5)
    >>> holds
    array([ True])
    """
    p = np.asarray(points, dtype=np.float64)
    planar = p.ndim == 3 and p.shape[2] == 2
    p, nrm, m = _batch_inputs(points, normals, mu, 2 if planar else 3, unit_atol)
    # Frame-free, as force_closure: each grasp is decided about its contacts'
    # centroid with moments divided by its radius (an invertible linear map of
    # wrench space, so the decision is the same and only the rounding improves);
    # escape twists are mapped back to the caller's frame (power is preserved).
    centre = p.mean(axis=1, keepdims=True)
    radius = np.linalg.norm(p - centre, axis=2).max(axis=1)
    radius = np.where(radius > 0.0, radius, 1.0)
    local = (p - centre) / radius[:, None, None]
    if planar:
        holds, escape = force_closure_planar_batch(local, nrm, m, atol=atol, unit_atol=unit_atol)
    else:
        bsz = p.shape[0]
        as_edge_count(edges)
        g_all = _spatial_generators(local, nrm, m, int(edges), inscribed)
        holds = np.empty(bsz, dtype=bool)
        escape = np.zeros((bsz, 6))
        for b in range(bsz):
            test = full_space_test(g_all[b], atol=atol, rtol=rtol, start=0.0)
            holds[b] = test.holds
            if test.separating_vector is not None:
                escape[b] = power_covector(test.separating_vector)
    return holds, _batch_twists_to_caller(escape, centre[:, 0, :], radius)


def _batch_twists_to_caller(
    twists: FloatArray, centre: FloatArray, radius: FloatArray
) -> FloatArray:
    """Unit twists of the centred, radius-scaled frame, as unit twists of the caller's frame.

    With caller wrenches ``(f, R n' + c x f)``, the twist of equal power is
    ``omega = omega' / R`` and ``v0 = v' + c x omega`` (planar:
    ``v = v' + omega (c_y, -c_x)``). Zero rows stay zero.
    """
    out = np.array(twists, dtype=np.float64, copy=True)
    if out.shape[1] == 3:
        omega = out[:, 2] / radius
        out[:, 0] += omega * centre[:, 1]
        out[:, 1] -= omega * centre[:, 0]
        out[:, 2] = omega
    else:
        omega = out[:, :3] / radius[:, None]
        out[:, 3:] += np.cross(centre, omega)
        out[:, :3] = omega
    norm = np.linalg.norm(out, axis=1)
    nonzero = norm > 0.0
    out[nonzero] /= norm[nonzero, None]
    return out
