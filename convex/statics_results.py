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
from mechmanip.contact import Contact
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.typing import FloatArray, IntArray

__all__ = [
    "ClosureResult",
    "EquilibriumResult",
    "cone_blocks",
    "per_contact_wrenches",
    "scale_moments",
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
        spatial) on which every contact wrench does non-negative power,
        ``W^T power_covector(t) >= 0``: a motion no contact can resist.
    rank : int
        Rank of ``W``.
    stats : SolverStats
        ``"nnls"`` / ``"bvls"`` / ``"highs"`` / ``"closed-form"`` (pyramid),
        ``"clarabel"`` or ``"cvxpy/<solver>"`` (exact), with the solver's own
        status word, whether it flagged reduced accuracy, and the wall time.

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

    def __post_init__(self) -> None:
        for array in (self.wrenches, self.owner, self.multipliers, self.escape_twist):
            if array is not None:
                array.setflags(write=False)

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
    owner : numpy.ndarray of int, shape (K,)
    stats : SolverStats
        ``"nnls"``, ``"highs"``, ``"clarabel"`` or ``"cvxpy/<solver>"``, as
        that solver reported.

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

    def __post_init__(self) -> None:
        self._freeze_arrays()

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
