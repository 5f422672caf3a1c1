"""One result protocol for every decision mechmanip makes.

Every routine that decides something (closure, equilibrium, an LCP, a contact
mode, an impact, a plan) returns a frozen result with

``status``
    a member of the one vocabulary :class:`Status`;
``holds``
    the decision, ``status in POSITIVE`` (the one accessor: closure holds,
    equilibrium holds, the LCP's conditions hold at ``z``, a plan was found);
``stats``
    a :class:`SolverStats`: the solver (or method) that answered, the status as
    *that solver* said it, iterations, seconds and, when a first method failed
    and another answered, the methods tried in order (``attempts``);

and its proof under the one name of its kind (:data:`CERTIFICATE_NAMES`). The
proof is re-checked in NumPy before the result is returned; a check that fails
is reported as :attr:`Status.INACCURATE` or raised as
:class:`~mechmanip.errors.CertificateError`, never returned as an answer.

:class:`Status` is grouped as cvxpy's statuses are (``SOLUTION_PRESENT``,
``INF_OR_UNB``, ...): :data:`POSITIVE` (the answer is yes, proved),
:data:`NEGATIVE` (the answer is no, proved) and :data:`UNDECIDED` (no answer:
a limit, a ray, an inaccurate solve or a solver error). Domain words are
aliases of the canonical members, so ``Status.CLOSURE is Status.HOLDS`` and
``Status.NO_PATH is Status.FAILS``: code reads like the book and compares
like one vocabulary.

Examples
--------
>>> from mechmanip.results import NEGATIVE, POSITIVE, Status
>>> Status.CLOSURE is Status.HOLDS, Status.SOLVED in POSITIVE
(True, True)
>>> Status.NOT_CLOSURE in NEGATIVE, Status.ITERATION_LIMIT.decided
(True, False)
"""

from __future__ import annotations

import enum
import warnings
from dataclasses import dataclass

__all__ = [
    "CERTIFICATE_NAMES",
    "NEGATIVE",
    "POSITIVE",
    "UNDECIDED",
    "Decision",
    "SolverStats",
    "Status",
]


class Status(enum.Enum):
    """The one status vocabulary of mechmanip (canonical members and their aliases).

    Canonical members (each alias, indented, is the same object):

    - ``HOLDS``: yes, with a re-checked proof. Aliases ``CLOSURE``,
      ``EQUILIBRIUM``, ``SOLVED``, ``FOUND``, ``EXISTS``, ``OPTIMAL``.
    - ``FAILS``: no, with a re-checked counter-certificate. Aliases
      ``NOT_CLOSURE``, ``NO_EQUILIBRIUM``, ``INFEASIBLE``, ``NO_PATH``, ``NONE``.
    - ``DEGENERATE``: no, because the generators span a flat set (quality).
    - ``UNBOUNDED``: no finite optimum (an unbounded program).
    - ``START_IN_COLLISION``, ``GOAL_IN_COLLISION``: an infeasible planning query.
    - ``WEDGED``, ``JAMMED`` (yes: the contacts balance the wrench), ``FREE``
      (no): peg-in-hole (section 7.5).
    - ``UNIQUE``, ``INDETERMINATE`` (yes: a consistent mode exists),
      ``INCONSISTENT`` (no): contact-mode dynamics (section 8.8).
    - ``IMPACT``, ``GRAZING``, ``SEPARATING``: what happened at an impact
      (chapter 9), each a resolved answer.
    - ``RAY_TERMINATION``: Lemke's method ended on a secondary ray (no answer
      for this method).
    - ``LIMIT``: an iteration or expansion limit was reached. Alias
      ``ITERATION_LIMIT``.
    - ``INACCURATE``: the solver answered, but the answer failed its re-check.
    - ``SOLVER_ERROR``: the solver failed.

    Examples
    --------
    >>> Status.EQUILIBRIUM
    <Status.HOLDS: 'holds'>
    >>> Status("fails") is Status.NOT_CLOSURE
    True
    """

    HOLDS = "holds"
    CLOSURE = "holds"
    EQUILIBRIUM = "holds"
    SOLVED = "holds"
    FOUND = "holds"
    EXISTS = "holds"
    OPTIMAL = "holds"

    FAILS = "fails"
    NOT_CLOSURE = "fails"
    NO_EQUILIBRIUM = "fails"
    INFEASIBLE = "fails"
    NO_PATH = "fails"
    NONE = "fails"

    DEGENERATE = "degenerate"
    UNBOUNDED = "unbounded"
    START_IN_COLLISION = "start_in_collision"
    GOAL_IN_COLLISION = "goal_in_collision"

    WEDGED = "wedged"
    JAMMED = "jammed"
    FREE = "free"

    UNIQUE = "unique"
    INDETERMINATE = "indeterminate"
    INCONSISTENT = "inconsistent"

    IMPACT = "impact"
    GRAZING = "grazing"
    SEPARATING = "separating"

    RAY_TERMINATION = "ray_termination"
    LIMIT = "limit"
    ITERATION_LIMIT = "limit"
    INACCURATE = "inaccurate"
    SOLVER_ERROR = "solver_error"

    @property
    def holds(self) -> bool:
        """Whether this status is a proved yes (a member of :data:`POSITIVE`).

        Examples
        --------
        >>> Status.JAMMED.holds, Status.FREE.holds
        (True, False)
        """
        return self in POSITIVE

    @property
    def decided(self) -> bool:
        """Whether this status is an answer, yes or no (not in :data:`UNDECIDED`).

        Examples
        --------
        >>> Status.FAILS.decided, Status.RAY_TERMINATION.decided
        (True, False)
        """
        return self not in UNDECIDED


#: Proved yes.
POSITIVE: frozenset[Status] = frozenset(
    {
        Status.HOLDS,
        Status.WEDGED,
        Status.JAMMED,
        Status.UNIQUE,
        Status.INDETERMINATE,
        Status.IMPACT,
        Status.GRAZING,
        Status.SEPARATING,
    }
)
#: Proved no.
NEGATIVE: frozenset[Status] = frozenset(
    {
        Status.FAILS,
        Status.DEGENERATE,
        Status.UNBOUNDED,
        Status.START_IN_COLLISION,
        Status.GOAL_IN_COLLISION,
        Status.FREE,
        Status.INCONSISTENT,
    }
)
#: No answer.
UNDECIDED: frozenset[Status] = frozenset(
    {Status.RAY_TERMINATION, Status.LIMIT, Status.INACCURATE, Status.SOLVER_ERROR}
)

#: The one attribute name of each kind of certificate a result may carry.
CERTIFICATE_NAMES: dict[str, str] = {
    "multipliers": "non-negative weights of generators: W k = 0 or W k = w (membership, closure)",
    "contact_forces": "per-contact forces inside their cones balancing a load (equilibrium)",
    "escape_twist": "a twist on which every contact wrench does non-negative power "
    "(no closure, no equilibrium, not in a wrench cone)",
    "separating_vector": "a vector y with y . g >= 0 on every generator and y . x < 0 "
    "(a point outside a cone, in spaces that are not twist/wrench spaces)",
    "z": "an LCP solution, with w = M z + q",
    "infeasibility": "a Farkas vector y >= 0 with M' y <= 0 and q . y < 0: the LCP (M, q) "
    "has no feasible point, hence no solution",
    "impulse": "a contact impulse inside its cone (impact)",
    "path": "a sequence of configurations re-checked against the obstacles (plans)",
}


@dataclass(frozen=True, slots=True)
class SolverStats:
    """What ran to produce a result, as the solver reported it.

    Attributes
    ----------
    solver : str
        The solver or method that produced the answer (``"clarabel"``,
        ``"highs"``, ``"lemke"``, ``"nnls"``, ``"closed-form"``, ...).
    status : str
        The status as that solver said it (``"Solved"``, ``"AlmostSolved"``,
        ``"optimal"``, ...), not mapped.
    iterations : int
        Iterations or pivots (0 for closed forms).
    seconds : float
        Wall time of the whole decision, re-check included.
    attempts : tuple of str
        Every method tried, in order, ending with the one that answered; empty
        when the first answered.
    inaccurate : bool
        Whether the solver itself flagged its answer as reduced-accuracy
        (Clarabel's ``Almost*``, HiGHS's non-optimal success).

    Examples
    --------
    >>> s = SolverStats("clarabel", "Solved", 9, 0.25)
    >>> s.solver, s.status, s.iterations, s.attempts, s.inaccurate
    ('clarabel', 'Solved', 9, (), False)
    """

    solver: str
    status: str
    iterations: int = 0
    seconds: float = 0.0
    attempts: tuple[str, ...] = ()
    inaccurate: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.solver, str) or not isinstance(self.status, str):
            raise TypeError(
                f"SolverStats: solver and status must be strings, got "
                f"{type(self.solver).__name__} and {type(self.status).__name__}"
            )
        if isinstance(self.iterations, bool) or not isinstance(self.iterations, int):
            raise TypeError(f"SolverStats: iterations must be an int, got {self.iterations!r}")
        if self.attempts and type(self.attempts) is not tuple:
            object.__setattr__(self, "attempts", tuple(str(a) for a in self.attempts))


class Decision:
    """Mixin for result dataclasses that decide something: ``holds`` and ``decided``.

    A subclass declares ``status: Status`` and ``stats: SolverStats`` fields.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Answer(Decision):
    ...     status: Status
    ...     stats: SolverStats
    >>> Answer(Status.CLOSURE, SolverStats("nnls", "ok")).holds
    True
    """

    __slots__ = ()

    status: Status
    stats: SolverStats

    @property
    def holds(self) -> bool:
        """The decision: whether the status is a proved yes (:data:`POSITIVE`)."""
        return self.status in POSITIVE

    @property
    def decided(self) -> bool:
        """Whether the result answers the question (yes or no), not a limit or failure."""
        return self.status not in UNDECIDED

    def _deprecated_holds(self, old: str) -> bool:
        warnings.warn(
            f"{type(self).__name__}.{old} is deprecated; use .holds "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=3,
        )
        return self.holds
