"""Dynamic manipulation: a puck batted by a bar under Bühler and Koditschek's mirror law.

Mason 2001, sections 10.2-10.3. A puck (a disk of radius ``R``, sliding on an
inclined plane, so gravity ``g`` is the plane's component) is batted by a bar
pivoting about the origin. The bar angle *mirrors* the puck:

.. math:: \\theta(t) = -\\kappa(\\eta)\\,\\varphi(t) + k_x (x - \\bar x) + k_v \\dot x,
    \\qquad \\kappa(\\eta) = \\kappa_0 + \\kappa_1 (\\eta - \\bar\\eta),

with ``phi`` the polar angle of the puck's lowest point ``(x, y - R)`` and
``eta = g (y - R) + ydot^2 / 2`` its vertical energy (constant in flight). Near
the horizontal the bar's contact point moves at ``-kappa`` times the puck's
normal speed, so an impact with restitution ``e`` returns the puck with speed
ratio ``a = kappa (1 + e) + e``: ``kappa_0 = (1 - e)/(1 + e)`` keeps the target
energy ``eta_bar`` fixed and ``kappa_1 < 0`` makes it attracting (the energy
map ``eta' = a(eta)^2 eta`` has slope ``1 + 2 (1 + e) kappa_1 eta_bar`` at the
target). The terms in ``x`` tilt the bar at impact and steer the puck to
``x_bar`` (:meth:`MirrorLaw.tuned` places both horizontal eigenvalues of the
linearised return map at 1/2).

The bar is idealised as following the mirror law exactly. The law's reference
jumps slightly at each impact (the energy and velocity terms see the puck's new
velocity), so just after an impact the reference bar may overlap the departing
puck for an instant; the next impact searched is the first contact after the
puck is clear of the bar. Flight is ballistic and solved exactly; the next
impact is the first root of the bar-to-puck distance (bracketed on a grid,
refined by Brent's method); each
impact is resolved by Routh's method (:func:`mechmanip.lcp.routh.body_impact`,
the bar driven, so of infinite mass), with friction and the puck's spin.

Examples
--------
>>> from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
>>> puck = Puck(radius=0.05, e=0.7, mu=0.2)
>>> law = MirrorLaw.tuned(puck, height=0.5, x_target=0.6)
>>> run = juggle(puck, law, (0.75, 0.9), (0.0, 0.0), impacts=40)
>>> run.status, run.holds, bool(run.converged())
(<Status.HOLDS: 'holds'>, True, True)
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import brentq
from tqdm import tqdm

from mechmanip._values import ArrayValue
from mechmanip.errors import ValidationError
from mechmanip.lcp.routh import body_impact
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import JUGGLE_APEX_RTOL, JUGGLE_IMPACT_TIME_ATOL, JUGGLE_X_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_friction, as_positive, as_real, as_vector

__all__ = ["JuggleResult", "MirrorLaw", "Puck", "juggle"]


@dataclass(frozen=True, slots=True)
class Puck:
    """A round puck: mass, radius, radius of gyration, restitution, friction, gravity.

    Attributes
    ----------
    mass : float
        m > 0.
    radius : float
        R > 0; the contact point is ``R`` below the centre along the bar normal.
    rho : float or None
        Radius of gyration (default ``R / sqrt(2)``, a uniform disk).
    e : float
        Poisson's coefficient of restitution with the bar, in [0, 1).
    mu : float
        Friction coefficient with the bar.
    gravity : float
        Gravity along the plane (``g sin(incline)``), > 0.

    Examples
    --------
    >>> round(Puck(radius=0.1).inertia, 12)
    0.005
    """

    mass: float = 1.0
    radius: float = 0.05
    rho: float | None = None
    e: float = 0.7
    mu: float = 0.2
    gravity: float = 9.81

    def __post_init__(self) -> None:
        for name in ("mass", "radius", "gravity"):
            object.__setattr__(self, name, as_positive(getattr(self, name), name=name))
        if self.rho is not None:
            object.__setattr__(self, "rho", as_positive(self.rho, name="rho"))
        e = as_real(self.e, name="e")
        if not 0.0 <= e < 1.0:
            raise ValidationError(
                f"Expected a coefficient of restitution in [0, 1), got {self.e!r}"
            )
        object.__setattr__(self, "e", e)
        object.__setattr__(self, "mu", as_friction(self.mu))

    @property
    def inertia(self) -> float:
        """Moment of inertia ``m rho^2``."""
        rho = self.radius / math.sqrt(2.0) if self.rho is None else self.rho
        return self.mass * rho * rho


@dataclass(frozen=True, slots=True)
class MirrorLaw:
    """Bühler and Koditschek's mirror law for a bar pivoting about the origin (section 10.2).

    Attributes
    ----------
    energy : float
        Target vertical energy per unit mass ``eta_bar = g H`` (``H`` the apex
        height of the puck's lowest point above the pivot).
    x_target : float
        Target horizontal position of the impacts, > 0 (right of the pivot).
    kappa0, kappa1 : float
        Mirror gain and its energy feedback.
    kx, kv : float
        Horizontal position and velocity feedback (radians per unit).

    Examples
    --------
    >>> law = MirrorLaw.tuned(Puck(e=0.6), height=0.5, x_target=0.6)
    >>> round(law.kappa0, 6), law.kappa1 < 0
    (0.25, True)
    """

    energy: float
    x_target: float
    kappa0: float
    kappa1: float
    kx: float = 0.0
    kv: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "energy", as_positive(self.energy, name="energy"))
        object.__setattr__(self, "x_target", as_positive(self.x_target, name="x_target"))
        for name in ("kappa0", "kappa1", "kx", "kv"):
            object.__setattr__(self, name, as_real(getattr(self, name), name=name))

    @classmethod
    def tuned(
        cls,
        puck: Puck,
        height: float,
        x_target: float,
        *,
        energy_rate: float = 0.4,
        horizontal_pole: float = 0.5,
    ) -> MirrorLaw:
        """Gains from the linearised return maps.

        ``kappa0 = (1 - e)/(1 + e)``; ``kappa1`` puts the energy map's slope at
        the target at ``energy_rate``; ``kx, kv`` put both eigenvalues of the
        horizontal map (tilt ``theta_off/(1 + kappa0)`` at impact, kick
        ``-2 v theta`` per impact, flight time ``2 v / g``) at
        ``horizontal_pole``. Friction, which also damps the horizontal motion,
        is neglected.

        Parameters
        ----------
        puck : Puck
            The puck (its ``e`` and ``gravity`` are used).
        height : float
            Target apex height of the puck's lowest point above the pivot.
        x_target : float
            Target horizontal position.
        energy_rate : float
            Slope of the energy return map at the target, in (-1, 1).
        horizontal_pole : float
            Double eigenvalue of the horizontal return map, in [0, 1).

        Examples
        --------
        >>> law = MirrorLaw.tuned(Puck(e=0.6, gravity=10.0), height=0.5, x_target=0.6)
        >>> round(law.energy, 6), round(law.kappa1 * 2 * 1.6 * law.energy, 6)
        (5.0, -0.6)
        """
        h = as_positive(height, name="height")
        if not -1.0 < energy_rate < 1.0 or not 0.0 <= horizontal_pole < 1.0:
            raise ValidationError(
                "Expected energy_rate in (-1, 1) and horizontal_pole in [0, 1), got "
                f"{energy_rate!r}, {horizontal_pole!r}"
            )
        e, g = puck.e, puck.gravity
        eta = g * h
        kappa0 = (1.0 - e) / (1.0 + e)
        kappa1 = (energy_rate - 1.0) / (2.0 * (1.0 + e) * eta)
        v = math.sqrt(2.0 * eta)
        c = 2.0 * v / (1.0 + kappa0)  # horizontal kick per radian of bar offset
        flight = 2.0 * v / g
        # characteristic polynomial (z - p)^2: det = 1 - c kv, trace = 2 - c kv - c kx T
        p = horizontal_pole
        kv = (1.0 - p * p) / c
        kx = (2.0 - 2.0 * p - c * kv) / (c * flight)
        return cls(eta, x_target, kappa0, kappa1, kx, kv)

    def angle(self, x: float, y: float, vx: float, vy: float, puck: Puck) -> tuple[float, float]:
        """Bar angle and angular velocity for a puck in flight at ``(x, y)``, ``(vx, vy)``.

        Examples
        --------
        >>> law = MirrorLaw(5.0, 0.6, 0.25, -0.05)
        >>> theta, omega = law.angle(0.6, 0.05, 0.0, -3.0, Puck(gravity=10.0))
        >>> round(theta, 12), round(omega, 4)
        (0.0, 1.375)
        """
        g, R = puck.gravity, puck.radius
        yl = y - R
        eta = g * yl + 0.5 * vy * vy
        kappa = self.kappa0 + self.kappa1 * (eta - self.energy)
        rho2 = x * x + yl * yl
        phi = math.atan2(yl, x)
        phidot = (x * vy - yl * vx) / rho2
        theta = -kappa * phi + self.kx * (x - self.x_target) + self.kv * vx
        return theta, -kappa * phidot + self.kx * vx


@dataclass(frozen=True, slots=True, eq=False)
class JuggleResult(Decision, ArrayValue):
    """A simulated juggle: the state after each impact, and how it ended.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (:attr:`holds`: all requested impacts happened, the puck is
        juggling) or ``FAILS`` (dropped: the puck left the bar, with no impact
        within the search horizon or one beyond the bar's length).
    times : numpy.ndarray, shape (k,)
        Impact times.
    states : numpy.ndarray, shape (k + 1, 5)
        ``(x, y, vx, vy, omega)``: the initial state, then the state just after
        each impact.
    bar_angles : numpy.ndarray, shape (k,)
        Bar angle at each impact.
    modes : tuple of str
        Routh's contact modes of each impact (e.g. ``"l"``, ``"rf"``).
    energy_changes : numpy.ndarray, shape (k,)
        Kinetic energy change of each impact in the bar's frame (never positive).
    gravity, radius : float
        The puck's gravity and radius (for the flight arcs).
    law : MirrorLaw
        The controller.
    stats : SolverStats
        ``solver="mirror-law"``, its word for the outcome (``"juggling"`` or
        ``"dropped"``), the impacts resolved (by Routh's method) as iterations,
        and the seconds of the run.

    Examples
    --------
    >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.6, 0.8), (0, 0), impacts=5)
    >>> run.states.shape, len(run.modes)
    ((6, 5), 5)
    """

    status: Status
    times: FloatArray
    states: FloatArray
    bar_angles: FloatArray
    modes: tuple[str, ...]
    energy_changes: FloatArray
    gravity: float
    radius: float
    law: MirrorLaw
    stats: SolverStats

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def apex_heights(self) -> FloatArray:
        """Apex height of the puck's lowest point after the start and after each impact.

        Examples
        --------
        >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.6, 0.8), (0, 0), impacts=3)
        >>> round(float(run.apex_heights[0]), 6)
        0.75
        """
        y, vy = self.states[:, 1], self.states[:, 3]
        return np.asarray(y - self.radius + np.maximum(vy, 0.0) ** 2 / (2.0 * self.gravity))

    def converged(
        self,
        last: int = 5,
        *,
        rtol: float = JUGGLE_APEX_RTOL,
        x_atol: float = JUGGLE_X_ATOL,
        xtol: float | None = None,
    ) -> bool:
        """True when the last ``last`` apexes and impact positions are on target.

        The apex heights within ``rtol`` of the target height, the impact
        positions within ``x_atol`` of the target position (``xtol`` is the
        deprecated spelling of ``x_atol``).

        Examples
        --------
        >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.6, 0.8), (0, 0), impacts=2)
        >>> run.converged()
        False
        """
        if xtol is not None:
            warnings.warn(
                "JuggleResult.converged(xtol=...) is deprecated; use x_atol= "
                "(the old keyword goes in the next release)",
                DeprecationWarning,
                stacklevel=2,
            )
            x_atol = xtol
        if not self.holds or len(self.times) < last:
            return False
        target = self.law.energy / self.gravity
        apex = self.apex_heights[-last:]
        xs = self.states[-last:, 0]
        return bool(
            np.all(np.abs(apex - target) <= rtol * target)
            and np.all(np.abs(xs - self.law.x_target) <= x_atol)
        )

    def trajectory(self, samples: int = 40) -> tuple[FloatArray, FloatArray]:
        """Times and centre positions along the flights, ``samples`` points per flight.

        Examples
        --------
        >>> run = juggle(Puck(), MirrorLaw.tuned(Puck(), 0.5, 0.6), (0.6, 0.8), (0, 0), impacts=2)
        >>> t, xy = run.trajectory(10)
        >>> t.shape, xy.shape
        ((20,), (20, 2))
        """
        if samples < 2:
            raise ValidationError(f"Expected at least 2 samples per flight, got {samples}")
        if len(self.times) == 0:
            return np.zeros(0), np.zeros((0, 2))
        ts, pts = [], []
        starts = np.concatenate([[0.0], self.times[:-1]])
        for k, (t0, t1) in enumerate(zip(starts, self.times, strict=True)):
            x, y, vx, vy, _ = self.states[k]
            tau = np.linspace(0.0, t1 - t0, samples)
            ts.append(t0 + tau)
            pts.append(np.stack([x + vx * tau, y + vy * tau - 0.5 * self.gravity * tau**2], axis=1))
        return np.concatenate(ts), np.concatenate(pts)


def _flight(state: FloatArray, tau: float, g: float) -> tuple[float, float, float, float]:
    x, y, vx, vy = state[0], state[1], state[2], state[3]
    return x + vx * tau, y + vy * tau - 0.5 * g * tau * tau, vx, vy - g * tau


def _gap(tau: float, state: FloatArray, puck: Puck, law: MirrorLaw) -> float:
    """Signed distance of the puck's centre from the bar line, minus the radius."""
    x, y, vx, vy = _flight(state, tau, puck.gravity)
    theta, _ = law.angle(x, y, vx, vy, puck)
    return -math.sin(theta) * x + math.cos(theta) * y - puck.radius


def juggle(
    puck: Puck,
    law: MirrorLaw,
    position: ArrayLike,
    velocity: ArrayLike,
    *,
    omega: float = 0.0,
    impacts: int = 30,
    bar_length: float = math.inf,
    horizon: float = 3.0,
    grid: int = 200,
    progress: bool = False,
) -> JuggleResult:
    """Simulate the mirror-law juggle for a number of impacts (Mason 2001, section 10.2).

    Parameters
    ----------
    puck : Puck
        The puck and its contact parameters.
    law : MirrorLaw
        The bar controller.
    position, velocity : array_like, shape (2,)
        Initial centre position (above the bar) and velocity.
    omega : float
        Initial spin.
    impacts : int
        Number of impacts to simulate.
    bar_length : float
        Half-length of the bar; an impact beyond it drops the puck.
    horizon : float
        The next impact is searched within ``horizon`` times the ballistic
        flight time back to the start height (at least 0.5 s of flight).
    grid : int
        Grid points bracketing the next impact before Brent's method.
    progress : bool
        Show a tqdm progress bar.

    Returns
    -------
    JuggleResult

    Raises
    ------
    ValidationError
        If the puck starts below the bar or the parameters are bad.

    Examples
    --------
    >>> puck = Puck(e=0.6, mu=0.0)
    >>> law = MirrorLaw.tuned(puck, height=0.4, x_target=0.5)
    >>> run = juggle(puck, law, (0.5, 0.7), (0.0, 0.0), impacts=25)
    >>> round(float(run.apex_heights[-1]), 3)
    0.4
    """
    clock = time.perf_counter()
    p = as_vector(position, 2, name="position")
    v = as_vector(velocity, 2, name="velocity")
    w0 = as_real(omega, name="omega")
    if int(impacts) != impacts or impacts < 0:
        raise ValidationError(f"Expected a non-negative whole number of impacts, got {impacts!r}")
    L = as_positive(bar_length, name="bar_length") if math.isfinite(bar_length) else math.inf
    hz = as_positive(horizon, name="horizon")
    if grid < 4:
        raise ValidationError(f"Expected at least 4 grid points, got {grid}")
    state = np.array([p[0], p[1], v[0], v[1], w0])
    if _gap(0.0, state, puck, law) <= 0.0:
        raise ValidationError("Expected the puck to start above the bar (positive gap)")
    g = puck.gravity
    times: list[float] = []
    states = [state.copy()]
    angles: list[float] = []
    modes: list[str] = []
    dE: list[float] = []
    t = 0.0
    status = "juggling"
    bar: Any = tqdm(range(int(impacts)), desc="juggle", disable=not progress, leave=False)
    for _ in bar:
        vy = state[3]
        up = max(vy, 0.0) / g
        fall = math.sqrt(2.0 * max(state[1], puck.radius) / g)
        T = hz * max(up + fall, 0.5)
        taus = np.linspace(T / (grid * 50.0), T, grid)
        gaps = np.array([_gap(tau, state, puck, law) for tau in taus])
        # the energy feedback re-aims the bar at each impact (a small jump of the
        # reference), so the search starts where the puck is clear of the bar
        clear = np.nonzero(gaps > 0.0)[0]
        below = np.nonzero(gaps <= 0.0)[0]
        if len(clear):
            below = below[below > clear[0]]
        if len(clear) == 0 or len(below) == 0:
            status = "dropped"
            break
        i = int(below[0])
        tau = float(
            brentq(
                _gap, taus[i - 1], taus[i], args=(state, puck, law), xtol=JUGGLE_IMPACT_TIME_ATOL
            )
        )
        x, y, vx, vyc = _flight(state, tau, g)
        theta, theta_dot = law.angle(x, y, vx, vyc, puck)
        n = np.array([-math.sin(theta), math.cos(theta)])
        along = math.cos(theta) * x + math.sin(theta) * y
        if abs(along) > L:
            status = "dropped"
            break
        contact = np.array([x, y]) - puck.radius * n
        v_bar = theta_dot * np.array([-contact[1], contact[0]])
        res = body_impact(
            puck.mass,
            puck.inertia,
            -puck.radius * n,
            (vx, vyc),
            state[4],
            puck.e,
            puck.mu,
            normal=n,
            surface_velocity=v_bar,
        )
        if res.contact.status is not Status.IMPACT:
            status = "dropped"
            break
        t += tau
        state = np.array([x, y, res.velocity[0], res.velocity[1], res.omega])
        times.append(t)
        states.append(state.copy())
        angles.append(theta)
        modes.append(res.contact.modes)
        dE.append(res.energy_after - res.energy_before)
    stats = SolverStats("mirror-law", status, len(times), time.perf_counter() - clock)
    return JuggleResult(
        Status.HOLDS if status == "juggling" else Status.FAILS,
        np.array(times),
        np.array(states),
        np.array(angles),
        tuple(modes),
        np.array(dE),
        g,
        puck.radius,
        law,
        stats,
    )
