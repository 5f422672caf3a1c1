"""Results of Routh's method: the staged impulse path, the contact impact, the body impact.

Mason 2001, chapter 9. Every impact result follows the one result protocol
(:mod:`mechmanip.results`): ``status`` is a :class:`~mechmanip.results.Status`
(``IMPACT``, ``GRAZING`` or ``SEPARATING``, each a resolved answer, so
``.holds`` is true for all three), ``stats`` a
:class:`~mechmanip.results.SolverStats` (solver ``"routh"`` for the staged
construction, ``"closed-form"`` for the naive Coulomb model) and the
certificate is ``impulse``, re-checked before the result is returned (a failed
re-check raises :class:`~mechmanip.errors.CertificateError`).

The old status enum ``ImpactStatus`` is a deprecated alias of
:class:`~mechmanip.results.Status` (``ImpactStatus.IMPACT is Status.IMPACT``).

Examples
--------
>>> from mechmanip.lcp.routh import routh_impact
>>> r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
>>> r.status, r.holds, r.stats.solver, r.stats.iterations
(<Status.IMPACT: 'impact'>, True, 'routh', 3)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.typing import FloatArray

__all__ = ["BodyImpact", "ImpactStage", "RouthImpact"]

__getattr__ = module_getattr(__name__, {"ImpactStatus": ("mechmanip.results", "Status")})


@dataclass(frozen=True, slots=True, eq=False)
class ImpactStage(ArrayValue):
    """One straight stage of Routh's impulse path.

    Attributes
    ----------
    mode : str
        ``"l"`` left sliding (``ct < 0``), ``"r"`` right sliding or ``"f"`` fixed
        (sticking, along the sticking line).
    phase : str
        ``"compression"`` or ``"restitution"``.
    start, end : numpy.ndarray, shape (2,)
        Impulse ``(It, In)`` at the ends of the stage.

    Examples
    --------
    >>> from mechmanip.lcp.routh import routh_impact
    >>> s = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.5).stages[1]
    >>> s.label, (s.end.round(4) + 0.0).tolist()
    ('f/compression', [0.0, 0.5])
    """

    mode: str
    phase: str
    start: FloatArray
    end: FloatArray

    def __post_init__(self) -> None:
        self.start.setflags(write=False)
        self.end.setflags(write=False)

    @property
    def label(self) -> str:
        """``"mode/phase"``, e.g. ``"l/compression"``."""
        return f"{self.mode}/{self.phase}"


@dataclass(frozen=True, slots=True, eq=False)
class RouthImpact(Decision, ArrayValue):
    """Result of Routh's impulse-space analysis of one impact (Mason 2001, section 9.2).

    Attributes
    ----------
    status : Status
        ``Status.IMPACT`` (an impulse was applied), ``Status.GRAZING`` (the
        normal velocity is zero and every admissible impulse separates the
        contact) or ``Status.SEPARATING`` (the normal velocity is positive).
    law : str
        ``"poisson"``, ``"newton"`` or ``"naive-coulomb"`` (the bad model of 9.1).
    impulse : numpy.ndarray, shape (2,)
        The certificate: total impulse ``(It, In)``, inside the friction cone.
    velocity : numpy.ndarray, shape (2,)
        Contact-point velocity ``(ct, cn)`` after impact.
    compression_impulse : float
        ``Inc``, the normal impulse at the end of compression (0 without impact).
    stages : tuple of ImpactStage
        The piecewise-linear impulse path, in order.
    energy_change : float
        Kinetic energy after minus before (``P . (c0 + K P / 2)``).
    matrix : numpy.ndarray, shape (2, 2)
        The contact impulse matrix ``K``.
    initial_velocity : numpy.ndarray, shape (2,)
        ``c0``.
    e, mu : float
        Restitution and friction coefficients.
    stats : SolverStats
        ``solver`` ``"routh"`` (or ``"closed-form"``), ``status`` the status
        value, ``iterations`` the number of stages, ``seconds`` the wall time
        (re-check included). Not compared by ``==``.

    Examples
    --------
    >>> from mechmanip.lcp.routh import routh_impact
    >>> r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    >>> r.status.name, r.energy_change < 0, r.sticking_slope
    ('IMPACT', True, -0.4)
    """

    status: Status
    law: str
    impulse: FloatArray
    velocity: FloatArray
    compression_impulse: float
    stages: tuple[ImpactStage, ...]
    energy_change: float
    matrix: FloatArray
    initial_velocity: FloatArray
    e: float
    mu: float
    stats: SolverStats = field(compare=False)

    def __post_init__(self) -> None:
        for a in (self.impulse, self.velocity, self.matrix, self.initial_velocity):
            a.setflags(write=False)

    @property
    def sticking_slope(self) -> float:
        """``dIt/dIn`` along the sticking line, ``-K_tn / K_tt``."""
        return float(-self.matrix[0, 1] / self.matrix[0, 0])

    @property
    def modes(self) -> str:
        """The contact modes of the stages with repeats merged, e.g. ``"lr"``."""
        out = ""
        for s in self.stages:
            if not out or out[-1] != s.mode:
                out += s.mode
        return out

    @property
    def reverses(self) -> bool:
        """True when the sliding direction reverses during the impact."""
        return "lr" in self.modes or "rl" in self.modes

    @property
    def sticks(self) -> bool:
        """True when some stage follows the sticking line."""
        return "f" in self.modes


@dataclass(frozen=True, slots=True, eq=False)
class BodyImpact(Decision, ArrayValue):
    """A planar rigid body's velocities after an impact on a half-plane.

    Attributes
    ----------
    contact : RouthImpact
        The impulse-space analysis in contact coordinates.
    velocity : numpy.ndarray, shape (2,)
        Centre-of-mass velocity after impact (world frame).
    omega : float
        Angular velocity after impact.
    impulse : numpy.ndarray, shape (2,)
        The certificate in the world frame, ``It t + In n``.
    energy_before, energy_after : float
        Kinetic energies, measured in the frame of the surface (equal to the
        world frame when the surface is at rest).
    status : Status
        The contact's status (``contact.status``).
    stats : SolverStats
        The contact's statistics (``contact.stats``). Not compared by ``==``.

    Examples
    --------
    >>> from mechmanip.lcp.routh import body_impact
    >>> b = body_impact(1, 1, (1, -2), (-1, -1), 0, 0.5, 0.3)
    >>> b.velocity.round(4).tolist(), round(b.omega, 4), b.energy_after < b.energy_before
    ([-1.0398, -0.2959], 0.6245, True)
    >>> b.holds, b.status is b.contact.status
    (True, True)
    """

    contact: RouthImpact
    velocity: FloatArray
    omega: float
    impulse: FloatArray
    energy_before: float
    energy_after: float
    status: Status
    stats: SolverStats = field(compare=False)

    def __post_init__(self) -> None:
        self.velocity.setflags(write=False)
        self.impulse.setflags(write=False)
