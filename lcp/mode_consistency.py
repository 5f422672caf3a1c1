"""Consistency of contact modes with Newton's laws and Coulomb friction (section 8.8).

Mason 2001, section 8.8. :func:`solve_mode` decides one hypothesised mode of a
planar :class:`mechmanip.RigidBody` (with contacts) at rest or moving, under an
applied wrench: the mode's linear conditions (:mod:`mechmanip.lcp.mode_programs`)
are decided by a linear programme through :func:`mechmanip.solvers.solve_lp`
(HiGHS) that maximises the slack of the strict inequalities, and the answer is
re-checked in NumPy before it is returned (a failed re-check raises
:class:`~mechmanip.errors.CertificateError`, never returns an answer).
:func:`mode_dynamics` tries every candidate mode and reports inconsistency (no
mode), a unique mode, or indeterminacy (several modes).

Indeterminacy is not limited to Painlevé's large-friction cases: with several
contacts a body at rest can be both in equilibrium and able to start moving,
e.g. the allen wrench in the corner (:mod:`mechmanip.lcp.tray`) under a load
with a counter-clockwise moment about its centre of mass is consistent with
``ffff`` and with ``rsrs`` for a large set of loads (each solution re-derived
independently in the tests).

Examples
--------
A unit disc resting on a floor, pushed sideways harder than friction allows,
slides right; pushed gently, it stays fixed:

>>> from mechmanip.body import RigidBody
>>> from mechmanip.contact import Contact
>>> disc = RigidBody(1.0, 0.5, contacts=[Contact([0.0, -1.0], [0.0, 1.0], mu=0.5)])
>>> mode_dynamics(disc, [2.0, -1.0, 0.0]).modes, mode_dynamics(disc, [0.1, -1.0, 0.0]).modes
(('r',), ('f',))
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._deprecation import warn_deprecated
from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.errors import CertificateError, SolverError
from mechmanip.lcp.mode_arrangement import as_mode_body, check_mode, contact_mode_arrangement
from mechmanip.lcp.mode_programs import ModeState, mode_program, mode_state
from mechmanip.planar import OrientedPoint, instantaneous_center
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.solvers import solve_lp
from mechmanip.tolerances import MODE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["ModeDynamics", "ModeSolution", "mode_dynamics", "solve_mode"]


@dataclass(frozen=True, slots=True, eq=False)
class ModeSolution(Decision, ArrayValue):
    """Whether one contact mode is consistent, with its accelerations and contact forces.

    Attributes
    ----------
    mode : str
    status : Status
        ``HOLDS`` (the mode is consistent: :attr:`holds`) or ``INCONSISTENT``.
    acceleration : numpy.ndarray, shape (3,)
        Acceleration twist about the origin: the acceleration of the body point
        at the origin, then the angular acceleration (NaN when inconsistent).
    contact_forces : numpy.ndarray, shape (k, 2)
        Contact forces on the body, world frame (NaN when inconsistent); with
        :attr:`acceleration`, the certificate of consistency, re-checked.
    margin : float
        The smallest slack of the mode's strict inequalities, scaled by the load
        (``inf`` when the mode has none; NaN when inconsistent).
    stats : SolverStats
        HiGHS's own status message, its iterations, the seconds of the
        programme and its re-check, and whether HiGHS flagged its answer.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1], mu=1.0)])
    >>> s = solve_mode(body, "f", [0.0, -1.0, 0.0])
    >>> s.status, s.contact_forces, s.stats.solver
    (<Status.HOLDS: 'holds'>, array([[0., 1.]]), 'highs')
    """

    mode: str
    status: Status
    acceleration: FloatArray
    contact_forces: FloatArray
    margin: float
    stats: SolverStats

    @property
    def consistent(self) -> bool:
        """Deprecated: use :attr:`holds`."""
        return self._deprecated_holds("consistent")

    @property
    def forces(self) -> FloatArray:
        """Deprecated: use :attr:`contact_forces`."""
        warn_deprecated("ModeSolution.forces", "ModeSolution.contact_forces")
        return self.contact_forces

    @property
    def iterations(self) -> int:
        """Deprecated: use ``stats.iterations``."""
        warn_deprecated("ModeSolution.iterations", "ModeSolution.stats.iterations")
        return self.stats.iterations

    @property
    def acceleration_center(self) -> OrientedPoint | None:
        """The acceleration centre (None for no acceleration or an inconsistent mode)."""
        a = self.acceleration
        if not self.holds or not np.any(np.abs(a) > 0.0):
            return None
        return instantaneous_center(a)


@dataclass(frozen=True, slots=True)
class ModeDynamics(Decision):
    """All consistent contact modes of a body under a load (section 8.8).

    Attributes
    ----------
    status : Status
        ``UNIQUE``, ``INDETERMINATE`` (several modes: Painlevé-type ambiguity)
        or ``INCONSISTENT`` (no mode: Painlevé's paradox, resolved by impact in
        chapter 9); :attr:`holds` when some mode is consistent.
    solutions : tuple of ModeSolution
        One per consistent mode.
    candidates : tuple of str
        The modes tried.
    stats : SolverStats
        The programmes together: HiGHS's distinct status messages, the total
        iterations and the seconds of the whole decision.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1])])
    >>> r = mode_dynamics(body, [0.0, 1.0, 0.0])
    >>> r.status, r.holds, r.modes
    (<Status.UNIQUE: 'unique'>, True, ('s',))
    """

    status: Status
    solutions: tuple[ModeSolution, ...]
    candidates: tuple[str, ...]
    stats: SolverStats

    @property
    def modes(self) -> tuple[str, ...]:
        """The consistent modes."""
        return tuple(s.mode for s in self.solutions)


def _inconsistent(mode: str, k: int, stats: SolverStats) -> ModeSolution:
    nan3, nank = frozen_copy(np.full(3, np.nan)), frozen_copy(np.full((k, 2), np.nan))
    return ModeSolution(mode, Status.INCONSISTENT, nan3, nank, math.nan, stats)


def _solve(state: ModeState, mode: str, atol: float) -> ModeSolution:
    start = time.perf_counter()
    body, load, omega = state.body, state.load, state.omega
    k = len(body.contacts)
    prog = mode_program(state, mode)
    n = prog.eq.shape[1]
    ngt = prog.gt.shape[0]
    # variables (x, t): maximise t subject to gt x - t |row| >= bgt, t <= 1
    gt_norm = np.linalg.norm(prog.gt, axis=1) if ngt else np.zeros(0)
    a_ub = np.vstack(
        (
            np.hstack((-prog.ge, np.zeros((prog.ge.shape[0], 1)))),
            np.hstack((-prog.gt, gt_norm[:, None])),
        )
    )
    b_ub = np.concatenate((-prog.bge, -prog.bgt)) / load
    a_eq = np.hstack((prog.eq, np.zeros((prog.eq.shape[0], 1))))
    b_eq = prog.beq / load
    cost = np.zeros(n + 1)
    cost[-1] = -1.0 if ngt else 0.0
    bounds = [(None, None)] * n + [(None, 1.0 if ngt else 0.0)]
    sol = solve_lp(cost, a_ub=a_ub, b_ub=b_ub, a_eq=a_eq, b_eq=b_eq, bounds=bounds)

    def stats() -> SolverStats:
        s = sol.stats
        return SolverStats(
            s.solver, s.status, s.iterations, time.perf_counter() - start,
            inaccurate=s.inaccurate,
        )  # fmt: skip

    if sol.status is Status.INFEASIBLE:  # the mode's equalities and inequalities exclude
        return _inconsistent(mode, k, stats())
    if sol.status is not Status.OPTIMAL or sol.x is None:
        raise SolverError(
            f"mode {mode!r}: HiGHS ended with {sol.status.value!r}: {sol.stats.status}"
        )
    x = sol.x[:n] * load
    margin = float(sol.x[n]) if ngt else math.inf
    if ngt and margin <= atol:
        return _inconsistent(mode, k, stats())
    # re-check the certificate in NumPy
    tol = 1e3 * atol * load * (1.0 + float(np.abs(x).max()) / load)
    ok = float(np.abs(prog.eq @ x - prog.beq).max(initial=0.0)) <= tol
    ok = ok and float((prog.ge @ x - prog.bge).min(initial=0.0)) >= -tol
    slack = (prog.gt @ x - prog.bgt) / np.where(gt_norm > 0, gt_norm, 1.0)
    ok = ok and (not ngt or float(slack.min()) > 0.0)
    if not ok:
        raise CertificateError(f"mode {mode!r}: the linear programme's solution fails the re-check")
    ac = x[:3]
    c = body.com
    # acceleration of the body point at the origin: a_c + alpha k x (o - c) - omega^2 (o - c)
    acc = np.array(
        [ac[0] + ac[2] * c[1] + omega**2 * c[0], ac[1] - ac[2] * c[0] + omega**2 * c[1], ac[2]]
    )
    forces = np.einsum("kdj,j->kd", prog.fmap, x[3:]) if x.shape[0] > 3 else np.zeros((k, 2))
    return ModeSolution(
        mode, Status.HOLDS, frozen_copy(acc + 0.0), frozen_copy(forces + 0.0),
        float(slack.min() / load) if ngt else math.inf, stats(),
    )  # fmt: skip


def solve_mode(
    body: RigidBody,
    mode: str,
    wrench: ArrayLike,
    velocity: ArrayLike | None = None,
    *,
    atol: float = MODE_ATOL,
) -> ModeSolution:
    """Decide whether a contact mode is consistent with Newton's laws and Coulomb friction.

    The mode fixes, per contact: ``s`` no force and normal acceleration ``> 0``;
    ``l``/``r`` a force ``fn (n +/- mu t_r)`` with ``fn >= 0`` (friction opposes
    the sliding), zero normal acceleration, and, if the contact point is at
    rest, tangential acceleration strictly in the sliding direction; ``f`` zero
    contact acceleration and a force in the friction cone. With Newton's
    equations ``m a_c = F + sum f_i``, ``I alpha = N_c + sum r_i x f_i``
    (eq. 8.109-8.114, including the centripetal ``-omega^2 r``) this is a
    linear feasibility problem (:func:`mechmanip.lcp.mode_programs.mode_program`),
    solved by a linear programme that maximises the slack of the strict
    inequalities; the answer is re-checked in NumPy.

    Parameters
    ----------
    body : RigidBody
        Planar, with its contacts (world frame).
    mode : str
        One letter from ``s``, ``l``, ``r``, ``f`` per contact.
    wrench : array_like, shape (3,)
        Applied wrench ``(fx, fy, n)`` (moment about the origin), e.g. gravity.
    velocity : array_like, shape (3,), optional
        The body's twist about the origin (default: at rest). Contacts whose
        points slide must use their sliding letter (or ``s``); separating
        contacts (moving away) must be ``s``.
    atol : float
        Relative slack below which a strict inequality counts as violated.

    Returns
    -------
    ModeSolution

    Raises
    ------
    ValidationError
        For a malformed mode, a contact approaching its surface, or a letter
        that contradicts a sliding contact's velocity.
    SolverError, CertificateError
        If the linear programme fails or its answer fails the re-check.

    References
    ----------
    Mason 2001, section 8.8 (contact modes and consistency).

    Examples
    --------
    The sliding rod (m = I = 1, l = 4, theta = 30 deg, friction angle 75 deg):
    left sliding would need a negative normal force (eq. 8.127):

    >>> import math
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> t, mu = math.radians(30), math.tan(math.radians(75))
    >>> end = [-4 * math.cos(t), -4 * math.sin(t)]
    >>> rod = RigidBody(1.0, 1.0, contacts=[Contact(end, [0.0, 1.0], mu=mu)])
    >>> solve_mode(rod, "l", [0.0, -9.81, 0.0], velocity=[-1.0, 0.0, 0.0]).holds
    False
    """
    check_mode(as_mode_body(body), mode)
    return _solve(mode_state(body, wrench, velocity, atol=atol), mode, atol)


def mode_dynamics(
    body: RigidBody,
    wrench: ArrayLike,
    velocity: ArrayLike | None = None,
    *,
    candidates: Sequence[str] | None = None,
    atol: float = MODE_ATOL,
) -> ModeDynamics:
    """All contact modes consistent with Newton's laws and Coulomb friction (section 8.8).

    The candidates are, per contact, the letters its velocity allows: ``s``
    only for a separating contact, ``s`` and its sliding letter for a sliding
    one, all of ``s``, ``l``, ``r``, ``f`` for one at rest. For a body at rest
    these are the kinematically feasible modes of the arrangement of contact
    normals and tangents (:func:`~mechmanip.lcp.mode_arrangement.contact_mode_arrangement`)
    and the mode of rest ``"ff...f"``; the product of the per-contact letters
    gives the same answer (each mode's acceleration conditions are its cell).

    Parameters
    ----------
    body : RigidBody
        Planar, with its contacts (world frame).
    wrench : array_like, shape (3,)
        Applied wrench about the origin.
    velocity : array_like, shape (3,), optional
        Body twist about the origin (default at rest).
    candidates : sequence of str, optional
        Modes to try instead of the default enumeration.
    atol : float

    Returns
    -------
    ModeDynamics
        ``INCONSISTENT`` when no mode works, ``INDETERMINATE`` when several do.

    Examples
    --------
    Figure 8.7: the motionless rod with gravity along -x can fall skimming the
    surface or pivot about its end (indeterminacy):

    >>> import math
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> t, mu = math.radians(30), math.tan(math.radians(75))
    >>> end = [-4 * math.cos(t), -4 * math.sin(t)]
    >>> rod = RigidBody(1.0, 1.0, contacts=[Contact(end, [0.0, 1.0], mu=mu)])
    >>> r = mode_dynamics(rod, [-9.81, 0.0, 0.0])
    >>> r.status.value, r.modes
    ('indeterminate', ('f', 'l'))
    """
    start = time.perf_counter()
    state = mode_state(body, wrench, velocity, atol=atol)
    opts = state.options
    if candidates is None:
        if velocity is None or not np.any(as_vector(velocity, 3, name="velocity twist")):
            arr = contact_mode_arrangement(body.contacts, atol=atol)
            cands = sorted({*arr.modes, "f" * len(opts)})
        else:
            cands = sorted("".join(p) for p in itertools.product(*opts))
    else:
        cands = list(dict.fromkeys(check_mode(body, m) for m in candidates))
    tried: list[ModeSolution] = []
    for m in cands:
        if any(letter not in o for letter, o in zip(m, opts, strict=True)):
            continue
        tried.append(_solve(state, m, atol))
    sols = tuple(s for s in tried if s.holds)
    status = (
        Status.INCONSISTENT
        if not sols
        else Status.UNIQUE
        if len(sols) == 1
        else Status.INDETERMINATE
    )
    stats = SolverStats(
        "highs",
        "; ".join(sorted({s.stats.status for s in tried})),
        sum(s.stats.iterations for s in tried),
        time.perf_counter() - start,
        inaccurate=any(s.stats.inaccurate for s in tried),
    )
    return ModeDynamics(status, sols, tuple(cands), stats)
