"""The results of the statics decisions, and the contact-wrench arrays they are built from.

:class:`ClosureResult` (force and form closure, Mason 2001, 5.3 and 7.1) and
:class:`EquilibriumResult` (static equilibrium, 6.5) are returned both by the
direct solvers (:mod:`mechmanip.convex.closure`,
:mod:`mechmanip.convex.static_equilibrium`) and by the cvxpy backend
(:mod:`mechmanip.convex.modeling`); they live here, below all three, so that
no two of those modules import each other. Both follow the one result
protocol (:mod:`mechmanip.results`): ``status`` is a
:class:`~mechmanip.results.Status`, ``holds`` the decision, ``stats`` the
solver's own report, and the proof has its canonical name
(``multipliers``, ``contact_forces``, ``escape_twist``).

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.statics_results import scale_moments
>>> scale_moments(np.array([[1.0], [0.0], [2.0]]), 2.0).ravel()
array([1., 0., 1.])
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, ContactModel
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.screws import power_covector
from mechmanip.typing import ArrayLike, FloatArray, IntArray
from mechmanip.validation import as_positive, as_vector, frozen_copy

__all__ = [
    "ClosureResult",
    "EquilibriumResult",
    "StaticsFrame",
    "balanced_result",
    "caller_escape",
    "check_balance",
    "clean_certificate",
    "cone_blocks",
    "cone_escape_to_caller",
    "cone_gaps",
    "per_contact_wrenches",
    "scale_moments",
    "split_by_contact",
    "statics_frame",
    "warn_renamed",
]


def warn_renamed(owner: object, old: str, new: str) -> None:
    """Warn that attribute ``old`` of ``owner``'s type is deprecated in favour of ``new``.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     warn_renamed(1.0, "solver", "stats.solver")
    >>> str(caught[0].message)
    'float.solver is deprecated; use .stats.solver (the old name goes in the next release)'
    """
    warnings.warn(
        f"{type(owner).__name__}.{old} is deprecated; use .{new} "
        "(the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=3,
    )


def scale_moments(w: FloatArray, torque_scale: float) -> FloatArray:
    """Divide the moment rows of a ``(d, K)`` wrench matrix by a characteristic length.

    Planar wrenches ``(fx, fy, n)`` have one moment row, spatial ``(f, n0)``
    three. Returns a new array.

    Examples
    --------
    >>> scale_moments(np.ones((6, 1)), 4.0).ravel()
    array([1.  , 1.  , 1.  , 0.25, 0.25, 0.25])
    """
    out = np.array(w, dtype=np.float64, copy=True)
    moments = slice(2, 3) if out.shape[0] == 3 else slice(3, 6)
    out[moments] /= torque_scale
    return out


def cone_blocks(contacts: list[Contact], torque_scale: float = 1.0) -> list[FloatArray]:
    """The basis ``B_i`` of each contact's exact friction cone, moments scaled.

    Examples
    --------
    >>> cone_blocks([Contact([0, 0, 0], [0, 0, 1], mu=0.5)])[0].shape
    (6, 3)
    """
    return [scale_moments(np.array(c.friction_cone().basis), torque_scale) for c in contacts]


def per_contact_wrenches(
    w: FloatArray, owner: IntArray, k: FloatArray, n: int, dim: int
) -> tuple[FloatArray, FloatArray]:
    """Sum generator columns times multipliers into one force and one wrench per contact.

    Parameters
    ----------
    w : numpy.ndarray, shape (d, K)
        Generator (or cone-basis) columns.
    owner : numpy.ndarray of int, shape (K,)
        Contact index of each column.
    k : numpy.ndarray, shape (K,)
        Multipliers.
    n, dim : int
        Number of contacts and the dimension of a contact point (2 or 3).

    Returns
    -------
    forces : numpy.ndarray, shape (n, dim)
    wrenches : numpy.ndarray, shape (n, d)

    Examples
    --------
    >>> w = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
    >>> per_contact_wrenches(w, np.array([0, 0]), np.array([2.0, 3.0]), 1, 2)[0]
    array([[2., 3.]])
    """
    wrenches = np.zeros((n, w.shape[0]))
    np.add.at(wrenches, owner, (w * k).T)
    return wrenches[:, :dim].copy(), wrenches


@dataclass(frozen=True, slots=True, eq=False)
class StaticsFrame(ArrayValue):
    """The reference point and length scale a statics decision is formed in.

    Wrenches are taken about ``point`` and their moments divided by ``length``,
    so that the generators are dimensionless and of unit size whatever the
    caller's origin and units: translating, rotating or scaling a grasp leaves
    the normalised problem (and so the decision and the margin) unchanged.
    Inputs (the load) and outputs (escape twists, contact wrenches) stay in the
    caller's frame: moments about the coordinate origin, in the caller's units.

    Attributes
    ----------
    point : numpy.ndarray, shape (2,) or (3,)
        The reference point (default: the contacts' centroid).
    length : float
        The length scale (default: the largest distance from ``point`` to a
        contact; the largest soft-finger torsion, or 1, when that is 0).

    Examples
    --------
    >>> f = statics_frame([Contact([1, 0], [-1, 0]), Contact([3, 0], [1, 0])])
    >>> f.point, f.length
    (array([2., 0.]), 1.0)
    >>> f.normalise_load(np.array([0.0, 1.0, 2.0]))     # the moment about (2, 0) is 0
    array([0., 1., 0.])
    """

    point: FloatArray
    length: float

    @property
    def dim(self) -> int:
        """2 (planar) or 3 (spatial)."""
        return int(self.point.shape[0])

    def normalise(self, w: FloatArray, owner: IntArray, contacts: list[Contact]) -> FloatArray:
        """Generator columns ``w`` (moments about the origin) about :attr:`point`, scaled.

        Moments are recomputed as ``(p_i - point) x f`` from each column's force
        and its contact's point (no cancellation of large lever arms), plus any
        pure moment (soft-finger torsion) the column carries.

        Examples
        --------
        >>> c = [Contact([5, 0], [0, 1])]
        >>> statics_frame(c, origin=[4, 0]).normalise(np.array([[0.0], [1.0], [5.0]]),
        ...                                           np.array([0]), c).ravel()
        array([0., 1., 1.])
        """
        dim = self.dim
        pts = np.array([c.point for c in contacts])[owner]
        f = w[:dim].T
        out = np.empty_like(w)
        out[:dim] = w[:dim]
        if dim == 2:
            q = pts - self.point
            out[2] = (q[:, 0] * f[:, 1] - q[:, 1] * f[:, 0]) / self.length
            return out
        moments = np.cross(pts - self.point, f)
        soft = np.array([c.model is ContactModel.SOFT_FINGER for c in contacts])[owner]
        if np.any(soft):
            moments[soft] += w[3:, soft].T - np.cross(pts[soft], f[soft])
        out[3:] = moments.T / self.length
        return out

    def normalise_load(self, load: FloatArray) -> FloatArray:
        """A wrench about the coordinate origin, moved to :attr:`point` and scaled.

        Examples
        --------
        >>> statics_frame([Contact([0, 0, 1], [0, 0, -1])]).normalise_load(
        ...     np.array([1.0, 0, 0, 0, 0, 0]))
        array([ 1.,  0.,  0.,  0., -1.,  0.])
        """
        out = np.array(load, dtype=np.float64, copy=True)
        r = self.point
        if self.dim == 2:
            out[2] = (load[2] - (r[0] * load[1] - r[1] * load[0])) / self.length
        else:
            out[3:] = (load[3:] - np.cross(r, load[:3])) / self.length
        return out

    def covector_to_caller(self, u: FloatArray) -> FloatArray:
        """A power covector of the normalised problem as one of the caller's frame.

        ``u_caller . w = u . normalise(w)`` for every wrench ``w`` about the origin.

        Examples
        --------
        >>> f = StaticsFrame(np.array([1.0, 0.0]), 2.0)
        >>> f.covector_to_caller(np.array([0.0, 0.0, 2.0]))
        array([ 0., -1.,  1.])
        """
        out = np.array(u, dtype=np.float64, copy=True)
        r, s = self.point, self.length
        if self.dim == 2:
            m = u[2] / s
            out[0] = u[0] + r[1] * m
            out[1] = u[1] - r[0] * m
            out[2] = m
        else:
            m = u[3:] / s
            out[:3] = u[:3] + np.cross(r, m)
            out[3:] = m
        return out


def statics_frame(
    contacts: list[Contact],
    *,
    origin: ArrayLike | None = None,
    length_scale: float | None = None,
) -> StaticsFrame:
    """The :class:`StaticsFrame` of validated contacts: ``origin`` or their centroid.

    Parameters
    ----------
    contacts : list of Contact
        Validated (non-empty, one dimension).
    origin : array_like, optional
        The reference point (e.g. the body's centre of mass), in the contacts'
        coordinates; default the centroid of the contact points.
    length_scale : float, optional
        The length dividing moments; default the largest distance from the
        reference point to a contact.

    Raises
    ------
    ValidationError
        A malformed ``origin`` or a ``length_scale`` that is not positive.

    Examples
    --------
    >>> statics_frame([Contact([0, 0], [0, 1]), Contact([4, 0], [0, 1])], origin=[0, 0]).length
    4.0
    """
    pts = np.array([c.point for c in contacts])
    dim = int(pts.shape[1])
    if origin is None:
        point = pts.mean(axis=0)
    else:
        point = as_vector(np.asarray(origin, dtype=np.float64), dim, name="origin")
    if length_scale is not None:
        length = as_positive(length_scale, name="length_scale")
    else:
        length = float(np.sqrt(np.max(np.sum((pts - point) ** 2, axis=1))))
        if not length > 0.0:
            length = max((c.torsion for c in contacts), default=0.0) or 1.0
    if not np.isfinite(length):
        raise ValidationError(f"Expected a finite length scale, got {length!r}")
    return StaticsFrame(frozen_copy(point), float(length))


def clean_certificate(v: FloatArray, atol: float) -> FloatArray:
    """Components of ``v`` at most ``atol * max|v|`` in size set to exact zeros (no ``-0``).

    Solver noise below the stated tolerance of a certificate then prints as 0;
    callers re-check the cleaned vector.

    Examples
    --------
    >>> clean_certificate(np.array([3.6e-11, -1.0, -2e-17]), 1e-9)
    array([ 0., -1.,  0.])
    """
    out = np.array(v, dtype=np.float64, copy=True)
    big = float(np.max(np.abs(out), initial=0.0))
    out[np.abs(out) <= atol * big] = 0.0
    return out + 0.0


def split_by_contact(values: FloatArray | None, owner: IntArray, n: int) -> tuple[FloatArray, ...]:
    """``values`` (one per generator or cone coordinate) grouped by contact.

    Examples
    --------
    >>> split_by_contact(np.array([1.0, 2.0, 3.0]), np.array([0, 0, 1]), 2)
    (array([1., 2.]), array([3.]))
    """
    if values is None:
        return ()
    return tuple(frozen_copy(values[owner == i]) for i in range(n))


def caller_escape(
    frame: StaticsFrame, u: FloatArray, w: FloatArray, wn: FloatArray, tol: float
) -> FloatArray:
    """A normalised-frame escape covector ``u`` (``wn^T u >= -tol``) as a unit twist of the
    caller's frame, cleaned of components below ``tol`` and re-checked against ``w``.

    The caller-frame check allows the normalised tolerance carried over plus the
    rounding of each power, ``tol`` times the sum of its terms' sizes.

    Examples
    --------
    >>> f = StaticsFrame(np.array([10.0, 0.0]), 1.0)
    >>> w = np.array([[0.0], [1.0], [10.0]])      # a push up at (10, 0)
    >>> caller_escape(f, np.array([0.0, 1.0, 0.0]), w, f.normalise_load(w[:, 0])[:, None], 1e-9)
    array([0., 1., 0.])
    """
    raw = frame.covector_to_caller(u)
    size = float(np.linalg.norm(raw))
    if not size > 0.0:
        raise CertificateError("closure: the escape twist vanished in the caller's frame")
    unit = raw / size
    carried = tol * np.linalg.norm(wn, axis=0) / size
    floor = min(float((unit @ w).min()), 0.0)  # cleaning may not make the check worse
    for candidate in (clean_certificate(unit, tol), unit):
        powers = candidate @ w
        bound = carried + tol * (np.abs(candidate) @ np.abs(w))
        if float(np.min(powers + bound)) >= 0.0 and float(powers.min()) >= floor:
            return frozen_copy(power_covector(candidate) + 0.0)
    raise CertificateError(
        "closure: the escape twist failed its re-check in the caller's frame "
        f"(min power {float((unit @ w).min()):.3g})"
    )


def check_balance(w: FloatArray, k: FloatArray, tol: float, what: str) -> None:
    """Check ``W k = 0`` row by row, relative to the size of each row's terms.

    Raises
    ------
    CertificateError
        When some row's balance exceeds ``tol`` times its terms' sizes.

    Examples
    --------
    >>> check_balance(np.array([[1.0, -1.0]]), np.array([0.5, 0.5]), 1e-9, "test")
    """
    gap = np.abs(w @ k) - tol * (np.abs(w) @ np.abs(k))
    if float(gap.max()) > 0.0:
        raise CertificateError(f"{what}: the multipliers do not balance in the caller's frame")


def cone_gaps(blocks: list[FloatArray], u: FloatArray) -> FloatArray:
    """``v0 - |v[1:]|`` for ``v = B_i^T u`` per contact: ``>= 0`` when ``u`` escapes ``B_i Q_i``.

    Examples
    --------
    >>> cone_gaps([np.eye(2)], np.array([1.0, 0.5]))
    array([0.5])
    """
    gaps = np.empty(len(blocks))
    for i, b in enumerate(blocks):
        v = b.T @ u
        gaps[i] = float(v[0] - np.linalg.norm(v[1:])) if v.size > 1 else float(v[0])
    return gaps


def cone_escape_to_caller(
    frame: StaticsFrame,
    u: FloatArray,
    blocks: list[FloatArray],
    nblocks: list[FloatArray],
    tol: float,
    what: str,
) -> FloatArray:
    """An exact-cone escape covector of the normalised problem as a caller-frame unit twist.

    ``u`` must satisfy ``cone_gaps(nblocks, u) >= -tol |u|``; the caller-frame
    covector is cleaned of components below ``tol`` and re-checked against the
    caller's ``blocks`` (the normalised tolerance carried over plus the rounding
    of each power).

    Examples
    --------
    >>> f = StaticsFrame(np.array([0.0, 0.0]), 1.0)
    >>> cone_escape_to_caller(f, np.array([0.0, 1.0, 0.0]), [np.eye(3)[:, 1:2]],
    ...                       [np.eye(3)[:, 1:2]], 1e-9, "test")
    array([0., 1., 0.])
    """
    u = u / float(np.linalg.norm(u))
    if float(cone_gaps(nblocks, u).min()) < -tol * max(1.0, max(
            float(np.abs(b).max()) for b in nblocks)):  # fmt: skip
        raise CertificateError(f"{what}: the escape twist failed its check")
    raw = frame.covector_to_caller(u)
    size = float(np.linalg.norm(raw))
    unit = raw / size
    floor = min(float(cone_gaps(blocks, unit).min()), 0.0)  # cleaning may not make it worse
    for candidate in (clean_certificate(unit, tol), unit):
        ok = float(cone_gaps(blocks, candidate).min()) >= floor
        for b, nb in zip(blocks, nblocks, strict=True):
            bound = tol * (
                float(np.linalg.norm(nb)) / size + float(np.abs(candidate) @ np.abs(b).sum(axis=1))
            )
            if float(cone_gaps([b], candidate)[0]) < -bound:
                ok = False
                break
        if ok:
            return candidate + 0.0
    raise CertificateError(f"{what}: the escape twist failed its re-check in the caller's frame")


@dataclass(frozen=True, slots=True, eq=False)
class ClosureResult(ArrayValue, Decision):
    """A closure decision with its proof.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (alias ``CLOSURE``) or ``FAILS`` (alias ``NOT_CLOSURE``).
    margin : float
        Positive when closure holds, negative when not (see
        :class:`~mechmanip.convex.cones.FullSpaceTest`; for exact cones, the
        smallest relative depth of a contact force inside its cone).
    wrenches : numpy.ndarray, shape (d, K)
        The generator columns ``W`` used (pyramid) or the cone bases ``B``
        stacked side by side (exact cones).
    owner : numpy.ndarray of int, shape (K,)
        Contact index of each column.
    multipliers : numpy.ndarray or None
        Closure: strictly positive ``k`` (pyramid) or forces ``y`` strictly
        inside their cones (exact), with ``W k = 0``, scaled to ``sum = 1``.
    escape_twist : numpy.ndarray or None
        No closure: a unit twist ``t`` (``(vx, vy, omega)`` planar, ``(omega, v0)``
        spatial, in the caller's frame: velocity of the body point at the
        coordinate origin) on which every contact wrench does non-negative
        power, ``W^T power_covector(t) >= 0``: a motion no contact can resist.
        Components below the certificate tolerance are exact zeros.
    rank : int
        Rank of ``W``.
    stats : SolverStats
        ``"nnls"`` / ``"bvls"`` / ``"highs"`` / ``"closed-form"`` (pyramid),
        ``"clarabel"`` or ``"cvxpy/<solver>"`` (exact), with the solver's own
        status word, whether it flagged reduced accuracy, and the wall time.
    reference : numpy.ndarray or None
        The point moments were taken about to decide (the contacts' centroid
        unless ``origin=`` was given); ``wrenches`` and ``escape_twist`` are
        nevertheless about the coordinate origin.
    length_scale : float
        The length that divided the moments (the margin is measured in it).

    The multipliers grouped by contact are :attr:`per_contact`, and the force
    each contact applies in the closure certificate :attr:`contact_forces`.

    Examples
    --------
    >>> from mechmanip.convex.closure import form_closure
    >>> r = form_closure([Contact.frictionless([0, 0], [0, 1])])
    >>> r.status, r.holds
    (<Status.FAILS: 'fails'>, False)
    """

    status: Status
    margin: float
    wrenches: FloatArray
    owner: IntArray
    multipliers: FloatArray | None
    escape_twist: FloatArray | None
    rank: int
    stats: SolverStats
    reference: FloatArray | None = None
    length_scale: float = 1.0

    def __post_init__(self) -> None:
        for array in (
            self.wrenches, self.owner, self.multipliers, self.escape_twist, self.reference
        ):  # fmt: skip
            if array is not None:
                array.setflags(write=False)

    @property
    def per_contact(self) -> tuple[FloatArray, ...]:
        """The multipliers grouped by contact (one array each; ``()`` without closure).

        Examples
        --------
        >>> from mechmanip.convex.closure import force_closure
        >>> pair = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
        >>> [k.round(3).tolist() for k in force_closure(pair).per_contact]
        [[0.25, 0.25], [0.25, 0.25]]
        """
        return split_by_contact(self.multipliers, self.owner, int(self.owner.max()) + 1)

    @property
    def contact_forces(self) -> FloatArray | None:
        """Closure: the force ``(n, 2)`` or ``(n, 3)`` each contact applies; they balance.

        Examples
        --------
        >>> from mechmanip.convex.closure import force_closure
        >>> pair = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
        >>> force_closure(pair).contact_forces
        array([[-0.5,  0. ],
               [ 0.5,  0. ]])
        """
        if self.multipliers is None:
            return None
        n = int(self.owner.max()) + 1
        dim = 2 if self.wrenches.shape[0] == 3 else 3
        forces = per_contact_wrenches(self.wrenches, self.owner, self.multipliers, n, dim)[0]
        return frozen_copy(forces + 0.0)

    @property
    def solver(self) -> str:
        """Deprecated: ``stats.solver``."""
        warn_renamed(self, "solver", "stats.solver")
        return self.stats.solver

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warn_renamed(self, "seconds", "stats.seconds")
        return self.stats.seconds


@dataclass(frozen=True, slots=True, eq=False)
class EquilibriumResult(ArrayValue, Decision):
    """An equilibrium decision with its proof.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (alias ``EQUILIBRIUM``) or ``FAILS`` (alias ``NO_EQUILIBRIUM``).
    load : numpy.ndarray
        The applied wrench that was to be balanced.
    multipliers : numpy.ndarray or None
        Equilibrium: the non-negative generator multipliers (pyramid) or the
        stacked cone forces (exact), with ``wrenches @ multipliers = -load``.
    contact_forces : numpy.ndarray or None, shape (n, 2) or (n, 3)
        Equilibrium: the force each contact applies to the body.
    contact_wrenches : numpy.ndarray or None, shape (n, d)
        Equilibrium: each contact's wrench (includes soft-finger torsion).
    escape_twist : numpy.ndarray or None
        No equilibrium: a unit twist ``t`` (``(vx, vy, omega)`` planar,
        ``(omega, v0)`` spatial) with ``wrenches^T u >= 0`` and ``load . u > 0``
        for ``u = power_covector(t)``: every contact does non-negative power on
        the motion, the load positive power.
    residual : float
        ``|wrenches @ multipliers + load|`` of the best non-negative combination.
    wrenches : numpy.ndarray, shape (d, K)
        Generator columns (or cone bases), moments about the coordinate origin.
    owner : numpy.ndarray of int, shape (K,)
    stats : SolverStats
        ``"nnls"``, ``"highs"``, ``"clarabel"`` or ``"cvxpy/<solver>"``, as
        that solver reported (``attempts`` lists every method tried).
    reference : numpy.ndarray or None
        The point the decision was formed about (centroid or ``origin=``).
    length_scale : float
        The length that divided the moments.

    All vectors are in the caller's frame: ``load``, ``contact_wrenches`` and
    ``escape_twist`` about the coordinate origin, forces in the contacts'
    coordinates. :attr:`per_contact` groups the multipliers by contact.

    Examples
    --------
    >>> from mechmanip.convex.static_equilibrium import equilibrium
    >>> r = equilibrium([Contact([0, 0], [0, 1])], [0.0, 1.0, 0.0])   # a load pulling away
    >>> r.holds, r.escape_twist
    (False, array([0., 1., 0.]))
    """

    status: Status
    load: FloatArray
    multipliers: FloatArray | None
    contact_forces: FloatArray | None
    contact_wrenches: FloatArray | None
    escape_twist: FloatArray | None
    residual: float
    wrenches: FloatArray
    owner: IntArray
    stats: SolverStats
    reference: FloatArray | None = None
    length_scale: float = 1.0

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def per_contact(self) -> tuple[FloatArray, ...]:
        """The multipliers grouped by contact (one array each; ``()`` without equilibrium).

        Examples
        --------
        >>> from mechmanip.convex.static_equilibrium import equilibrium
        >>> r = equilibrium([Contact([0, 0], [0, 1], mu=0.5)], [0.0, -1.0, 0.0])
        >>> [k.round(6).tolist() for k in r.per_contact]
        [[0.5, 0.5]]
        """
        n = 0 if self.contact_forces is None else int(self.contact_forces.shape[0])
        return split_by_contact(self.multipliers, self.owner, n)

    @property
    def twist(self) -> FloatArray | None:
        """Deprecated name of :attr:`escape_twist`."""
        warn_renamed(self, "twist", "escape_twist")
        return self.escape_twist

    @property
    def solver(self) -> str:
        """Deprecated: ``stats.solver``."""
        warn_renamed(self, "solver", "stats.solver")
        return self.stats.solver

    @property
    def seconds(self) -> float:
        """Deprecated: ``stats.seconds``."""
        warn_renamed(self, "seconds", "stats.seconds")
        return self.stats.seconds


def balanced_result(
    items: list[Contact],
    frame: StaticsFrame,
    k: FloatArray,
    w: FloatArray,
    load: FloatArray,
    owner: IntArray,
    residual: float,
    tol: float,
    stats: SolverStats,
    clean_atol: float = 0.0,
) -> EquilibriumResult:
    """An equilibrium answer: multipliers ``k`` of the caller-frame columns ``w`` that
    balance ``load``, cleaned of noise below ``clean_atol`` (relative to the largest)
    and re-checked row by row at ``tol``.

    Raises
    ------
    CertificateError
        When neither the cleaned nor the raw multipliers balance the load within
        ``tol`` times the size of each row's terms.

    Examples
    --------
    >>> c = [Contact([0, 0], [0, 1])]
    >>> f = statics_frame(c)
    >>> w = np.array([[0.0], [1.0], [0.0]])
    >>> r = balanced_result(c, f, np.array([2.0]), w, np.array([0.0, -2.0, 0.0]),
    ...                     np.array([0]), 0.0, 1e-8, SolverStats("nnls", "solved"), 1e-9)
    >>> r.holds, r.contact_forces
    (True, array([[0., 2.]]))
    """
    for candidate in (clean_certificate(k, clean_atol), k):
        gap = np.abs(w @ candidate + load) - tol * (np.abs(w) @ np.abs(candidate) + np.abs(load))
        if float(gap.max()) <= 0.0:
            break
    else:
        raise CertificateError("equilibrium: the forces do not balance the load")
    forces, wrenches = per_contact_wrenches(w, owner, candidate, len(items), items[0].dim)
    return EquilibriumResult(
        Status.HOLDS, frozen_copy(load), frozen_copy(candidate),
        frozen_copy(clean_certificate(forces, clean_atol)), frozen_copy(wrenches), None, residual,
        frozen_copy(w), owner, stats, frame.point, frame.length,
    )  # fmt: skip
