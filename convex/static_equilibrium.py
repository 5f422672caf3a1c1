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

import enum
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts, wrench_matrix
from mechmanip.convex.cones import CERTIFICATE_ATOL
from mechmanip.convex.nnls import nnls_checked
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.screws import power_covector
from mechmanip.tolerances import INTERIOR_POINT_ATOL
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["EquilibriumResult", "EquilibriumStatus", "equilibrium"]


class EquilibriumStatus(enum.Enum):
    """Outcome of an equilibrium test."""

    EQUILIBRIUM = "equilibrium"
    NO_EQUILIBRIUM = "no_equilibrium"


@dataclass(frozen=True, slots=True, eq=False)
class EquilibriumResult(ArrayValue):
    """An equilibrium decision with its proof.

    Attributes
    ----------
    status : EquilibriumStatus
    load : numpy.ndarray
        The applied wrench that was to be balanced.
    multipliers : numpy.ndarray or None
        Equilibrium: the non-negative generator multipliers (pyramid) or the
        stacked cone forces (exact), with ``wrenches @ multipliers = -load``.
    contact_forces : numpy.ndarray or None, shape (n, 2) or (n, 3)
        Equilibrium: the force each contact applies to the body.
    contact_wrenches : numpy.ndarray or None, shape (n, d)
        Equilibrium: each contact's wrench (includes soft-finger torsion).
    twist : numpy.ndarray or None
        No equilibrium: a unit twist ``t`` (``(vx, vy, omega)`` planar,
        ``(omega, v0)`` spatial) with ``wrenches^T u >= 0`` and ``load . u > 0``
        for ``u = power_covector(t)``: every contact does non-negative power on
        the motion, the load positive power.
    residual : float
        ``|wrenches @ multipliers + load|`` of the best non-negative combination.
    wrenches : numpy.ndarray, shape (d, K)
    owner : numpy.ndarray of int, shape (K,)
    solver : str
    seconds : float

    Examples
    --------
    >>> from mechmanip import Contact
    >>> r = equilibrium([Contact([0, 0], [0, 1])], [0.0, 1.0, 0.0])   # a load pulling away
    >>> r.holds, r.twist
    (False, array([0., 1., 0.]))
    """

    status: EquilibriumStatus
    load: FloatArray
    multipliers: FloatArray | None
    contact_forces: FloatArray | None
    contact_wrenches: FloatArray | None
    twist: FloatArray | None
    residual: float
    wrenches: FloatArray
    owner: IntArray
    solver: str
    seconds: float

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def holds(self) -> bool:
        """Whether the contacts can balance the load."""
        return self.status is EquilibriumStatus.EQUILIBRIUM


def _per_contact(
    w: FloatArray, owner: IntArray, k: FloatArray, n: int, dim: int
) -> tuple[FloatArray, FloatArray]:
    wrenches = np.zeros((n, w.shape[0]))
    np.add.at(wrenches, owner, (w * k).T)
    return wrenches[:, :dim].copy(), wrenches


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
    scale = max(float(np.abs(w).max()), float(np.abs(load).max()), 1e-300)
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
        forces, wrenches = _per_contact(w, owner, k, len(items), items[0].dim)
        return EquilibriumResult(
            EquilibriumStatus.EQUILIBRIUM, frozen_copy(load), frozen_copy(k), frozen_copy(forces),
            frozen_copy(wrenches), None, res, frozen_copy(w), owner, "nnls",
            time.perf_counter() - start,
        )  # fmt: skip
    t = _check_infeasible(w, load, r, tol)
    return EquilibriumResult(
        EquilibriumStatus.NO_EQUILIBRIUM, frozen_copy(load), None, None, None,
        frozen_copy(power_covector(t)), res,
        frozen_copy(w), owner, "nnls", time.perf_counter() - start,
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
    from scipy.optimize import linprog

    d, m = w.shape
    escape = linprog(-load, A_ub=-w.T, b_ub=np.zeros(m), bounds=[(-1.0, 1.0)] * d, method="highs")
    if escape.status != 0:
        raise SolverError(f"equilibrium: HiGHS failed on the escape LP ({escape.message})")
    u = np.asarray(escape.x, dtype=np.float64)
    if -float(escape.fun) > tol and np.any(u):
        t = _check_infeasible(w, load, u, tol * math.sqrt(d))
        return EquilibriumResult(
            EquilibriumStatus.NO_EQUILIBRIUM, frozen_copy(load), None, None, None,
            frozen_copy(power_covector(t)), math.nan, frozen_copy(w), owner, "highs",
            time.perf_counter() - start,
        )  # fmt: skip
    cost = np.concatenate([np.zeros(m), np.ones(2 * d)])
    balance = linprog(
        cost, A_eq=np.hstack([w, np.eye(d), -np.eye(d)]), b_eq=-load, bounds=(0.0, None),
        method="highs",
    )  # fmt: skip
    if balance.status != 0:
        raise SolverError(f"equilibrium: HiGHS failed on the balance LP ({balance.message})")
    k = np.asarray(balance.x[:m], dtype=np.float64)
    r = w @ k + load
    res = math.sqrt(float(r @ r))
    if res > 10.0 * tol:
        raise CertificateError(f"equilibrium: the LP forces leave a residual of {res:.3g}")
    forces, wrenches = _per_contact(w, owner, k, len(items), items[0].dim)
    return EquilibriumResult(
        EquilibriumStatus.EQUILIBRIUM, frozen_copy(load), frozen_copy(k), frozen_copy(forces),
        frozen_copy(wrenches), None, res, frozen_copy(w), owner, "highs",
        time.perf_counter() - start,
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
    scale = max(float(np.abs(b_all).max()), float(np.abs(load).max()), 1e-300)
    tol = cone_atol * scale * len(blocks)
    if proj.distance <= tol:
        y = np.array(proj.forces)
        forces, wrenches = _per_contact(b_all, owner, y, len(items), items[0].dim)
        return EquilibriumResult(
            EquilibriumStatus.EQUILIBRIUM, frozen_copy(load), frozen_copy(y), frozen_copy(forces),
            frozen_copy(wrenches), None, proj.distance, frozen_copy(b_all), owner, "clarabel",
            time.perf_counter() - start,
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
        EquilibriumStatus.NO_EQUILIBRIUM, frozen_copy(load), None, None, None,
        frozen_copy(power_covector(t + 0.0)), proj.distance, frozen_copy(b_all), owner,
        "clarabel", time.perf_counter() - start,
    )  # fmt: skip


def equilibrium(
    contacts: Sequence[Contact],
    load: ArrayLike,
    *,
    friction: str = "pyramid",
    edges: int = 8,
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
