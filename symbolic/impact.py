"""Impact laws: Newton and Poisson restitution for particles, Routh's method for a planar body.

Mason 2001, chapter 9. Contact coordinates are ``(t, n)``: tangent along the
surface and normal into the body; the approaching normal velocity is negative.

Particle (section 9.1): frictionless impact gives ``v1n = -e v0n`` under either
Newton's (eq. 9.13) or Poisson's (eq. 9.14-9.18) restitution. The naive
Coulomb law ``It = mu In`` over the whole impact can *gain* energy (eq.
9.19-9.25); Routh's staged analysis does not.

Planar rigid body (section 9.2): with radius of gyration ``rho`` and contact
point ``r = (rt, rn)`` from the centre of mass, an impulse ``P = (It, In)``
changes the contact-point velocity by (eq. 9.32-9.36)

.. math:: \\Delta c = \\frac{1}{m\\rho^2}
    \\begin{pmatrix} \\rho^2 + r_n^2 & -r_t r_n \\\\ -r_t r_n & \\rho^2 + r_t^2 \\end{pmatrix} P ,

so the sticking line ``ct = 0`` and the compression line ``cn = 0`` are lines
in impulse space (eq. 9.37-9.38).

Examples
--------
>>> from mechmanip.symbolic.impact import compression_line, sticking_line
>>> sticking_line(1, 1, (1, -2), (-1, -1))
2*I_n + 5*I_t - 1
>>> compression_line(1, 1, (1, -2), (-1, -1))
2*I_n + 2*I_t - 1
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import sympy as sp

from mechmanip._values import ArrayValue
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_friction, as_positive, as_vector

__all__ = [
    "IMPULSE_SYMBOLS",
    "ImpactStage",
    "PlanarImpact",
    "compression_line",
    "contact_impulse_matrix",
    "particle_impact",
    "particle_impact_naive_coulomb",
    "routh_impact",
    "sticking_line",
]

#: The impulse-space coordinates ``(I_t, I_n)`` used by the line expressions.
IMPULSE_SYMBOLS: tuple[sp.Symbol, sp.Symbol] = (sp.Symbol("I_t"), sp.Symbol("I_n"))


def _pair(v: Any, name: str) -> tuple[sp.Expr, sp.Expr]:
    try:
        items = [sp.sympify(x) for x in v]
    except (TypeError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected {name} as a pair (t, n), got {v!r}") from exc
    if len(items) != 2:
        raise ShapeError(f"Expected {name} as a pair (t, n), got {len(items)} entries")
    return items[0], items[1]


def _restitution(e: float) -> float:
    ev = float(e)
    if not np.isfinite(ev) or not 0.0 <= ev <= 1.0:
        raise ValidationError(f"Expected a coefficient of restitution in [0, 1], got {e!r}")
    return ev


def particle_impact(
    mass: float,
    v0: ArrayLike,
    e: float,
    *,
    law: Literal["newton", "poisson"] = "poisson",
) -> tuple[FloatArray, FloatArray]:
    """Frictionless particle impact on a horizontal surface (Mason 2001, eq. 9.5-9.18).

    Newton: ``v1n = -e v0n`` (eq. 9.13). Poisson: compression impulse
    ``Ic = -m v0n`` (eq. 9.15), restitution ``Ir = e Ic`` (9.16), so
    ``In = (1 + e) Ic`` (9.17) and the same final velocity (9.18).

    Parameters
    ----------
    mass : float
        m > 0.
    v0 : array_like, shape (2,)
        Velocity ``(v0t, v0n)`` before impact; an impact needs ``v0n < 0``.
    e : float
        Coefficient of restitution in [0, 1].
    law : {"newton", "poisson"}
        Which definition of restitution (they agree here).

    Returns
    -------
    impulse, v1 : numpy.ndarray, shape (2,)
        ``(It, In)`` (It = 0) and the velocity after impact. No impulse when
        the particle is not approaching.

    Examples
    --------
    >>> impulse, v1 = particle_impact(2.0, [0.5, -1.0], 0.5)
    >>> impulse.tolist(), v1.tolist()
    ([0.0, 3.0], [0.5, 0.5])
    """
    m = as_positive(mass, name="mass")
    v = as_vector(v0, 2, name="v0")
    ev = _restitution(e)
    if law not in ("newton", "poisson"):
        raise ValidationError(f"Expected law 'newton' or 'poisson', got {law!r}")
    if v[1] >= 0:
        return np.zeros(2), v.copy()
    if law == "newton":
        v1 = np.array([v[0], -ev * v[1]])
        return np.array([0.0, m * (v1[1] - v[1])]), v1
    ic = -m * v[1]
    In = (1.0 + ev) * ic
    return np.array([0.0, In]), np.array([v[0], v[1] + In / m])


def particle_impact_naive_coulomb(
    mass: float, v0: ArrayLike, e: float, mu: float
) -> tuple[FloatArray, FloatArray]:
    """The bad friction model ``It = s mu In`` over the whole impact (eq. 9.19-9.25).

    ``s = +1`` for left sliding (``v0t < 0``), ``-1`` for right sliding, 0 when
    fixed; ``In`` is Poisson's. It can reverse the sliding and gain energy.

    Examples
    --------
    >>> impulse, v1 = particle_impact_naive_coulomb(1.0, [-1e-3, -1.0], 0.0, 3.0)
    >>> v1.round(3).tolist()
    [2.999, 0.0]
    """
    m = as_positive(mass, name="mass")
    v = as_vector(v0, 2, name="v0")
    muv = as_friction(mu)
    P, _ = particle_impact(m, v, e)
    s = 1.0 if v[0] < 0 else -1.0 if v[0] > 0 else 0.0
    P = np.array([s * muv * P[1], P[1]])
    return P, v + P / m


def contact_impulse_matrix(mass: Any, rho: Any, r: Sequence[Any]) -> sp.ImmutableMatrix:
    """The 2 x 2 map from impulse ``(It, In)`` to contact-velocity change (eq. 9.32-9.36).

    ``K = (1/(m rho^2)) [[rho^2 + rn^2, -rt rn], [-rt rn, rho^2 + rt^2]]``,
    symmetric positive definite.

    Parameters
    ----------
    mass, rho : sympy expressions
        Mass and radius of gyration (positive).
    r : (rt, rn)
        Contact point relative to the centre of mass.

    Examples
    --------
    >>> contact_impulse_matrix(1, 1, (1, -2))
    Matrix([
    [5, 2],
    [2, 2]])
    """
    m, k = sp.sympify(mass), sp.sympify(rho)
    for name, v in (("mass", m), ("rho", k)):
        if v.is_number and not v.is_positive:
            raise ValidationError(f"Expected {name} > 0, got {v}")
    rt, rn = _pair(r, "r")
    return sp.ImmutableMatrix([[k**2 + rn**2, -rt * rn], [-rt * rn, k**2 + rt**2]]) / (m * k**2)


def sticking_line(mass: Any, rho: Any, r: Sequence[Any], c0: Sequence[Any]) -> sp.Expr:
    """Sticking line ``ct = 0`` in impulse space (Mason 2001, eq. 9.37).

    ``c0t + (rho^2 + rn^2)/(m rho^2) It - rt rn/(m rho^2) In`` in the symbols
    :data:`IMPULSE_SYMBOLS`.

    Examples
    --------
    >>> import sympy as sp
    >>> m, k, rt, rn, ct, cn = sp.symbols("m rho r_t r_n c_t c_n")
    >>> sp.expand(sticking_line(m, k, (rt, rn), (ct, cn)) * m * k**2)
    -I_n*r_n*r_t + I_t*r_n**2 + I_t*rho**2 + c_t*m*rho**2
    """
    K = contact_impulse_matrix(mass, rho, r)
    c0t, _ = _pair(c0, "c0")
    It, In = IMPULSE_SYMBOLS
    return sp.expand(c0t + K[0, 0] * It + K[0, 1] * In)


def compression_line(mass: Any, rho: Any, r: Sequence[Any], c0: Sequence[Any]) -> sp.Expr:
    """Compression line ``cn = 0`` in impulse space (Mason 2001, eq. 9.38).

    ``c0n - rt rn/(m rho^2) It + (rho^2 + rt^2)/(m rho^2) In``.

    Examples
    --------
    >>> compression_line(1, 1, (0, -1), (0, -1))
    I_n - 1
    """
    K = contact_impulse_matrix(mass, rho, r)
    _, c0n = _pair(c0, "c0")
    It, In = IMPULSE_SYMBOLS
    return sp.expand(c0n + K[1, 0] * It + K[1, 1] * In)


@dataclass(frozen=True, slots=True, eq=False)
class ImpactStage(ArrayValue):
    """One straight stage of Routh's impulse path.

    Attributes
    ----------
    mode : str
        ``"l"`` left sliding, ``"r"`` right sliding or ``"f"`` fixed.
    phase : str
        ``"compression"`` or ``"restitution"``.
    start, end : numpy.ndarray, shape (2,)
        Impulse ``(It, In)`` at the ends of the stage.

    Examples
    --------
    >>> routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3).stages[0].mode
    'l'
    """

    mode: str
    phase: str
    start: FloatArray
    end: FloatArray

    def __post_init__(self) -> None:
        self._freeze_arrays()


@dataclass(frozen=True, slots=True, eq=False)
class PlanarImpact(ArrayValue):
    """Result of Routh's analysis of a planar rigid body hitting a half-plane.

    Attributes
    ----------
    impulse : numpy.ndarray, shape (2,)
        Total impulse ``(It, In)``.
    velocity : numpy.ndarray, shape (2,)
        Contact-point velocity after impact.
    compression_impulse : float
        ``Inc``, the normal impulse at the end of compression.
    stages : tuple of ImpactStage
        The piecewise-linear impulse path.
    energy_change : float
        Kinetic energy after minus before (never positive).

    Examples
    --------
    >>> r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    >>> round(float(r.impulse[1] / r.compression_impulse), 12)
    1.5
    """

    impulse: FloatArray
    velocity: FloatArray
    compression_impulse: float
    stages: tuple[ImpactStage, ...]
    energy_change: float

    def __post_init__(self) -> None:
        self._freeze_arrays()


def routh_impact(
    mass: float,
    rho: float,
    r: ArrayLike,
    c0: ArrayLike,
    e: float,
    mu: float,
    *,
    atol: float = GEOMETRY_ATOL,
) -> PlanarImpact:
    """Trace Routh's impulse path with Coulomb friction and Poisson restitution (section 9.2).

    The impulse grows along an edge of the friction cone while sliding (left
    sliding, ``ct < 0``: direction ``(mu, 1)``; right sliding: ``(-mu, 1)``).
    On reaching the sticking line it follows that line if it lies inside the
    cone (``|dIt/dIn| <= mu``), otherwise it continues along the opposite edge
    (sliding reverses). The compression line marks ``Inc``; the impact ends at
    ``In = (1 + e) Inc``.

    Parameters
    ----------
    mass, rho : float
        Mass and radius of gyration.
    r : array_like, shape (2,)
        Contact point from the centre of mass ``(rt, rn)``.
    c0 : array_like, shape (2,)
        Contact-point velocity before impact ``(c0t, c0n)``, with ``c0n <= 0``.
    e : float
        Poisson's coefficient of restitution, in [0, 1].
    mu : float
        Friction coefficient.
    atol : float
        Velocity below which a component counts as zero (default
        :data:`mechmanip.tolerances.GEOMETRY_ATOL`).

    Returns
    -------
    PlanarImpact

    Raises
    ------
    ValidationError
        If the contact is separating (``c0n > 0``), compression never ends, or
        parameters are bad.

    Notes
    -----
    A *tangential* impact (``c0n = 0``, example 2 of section 9.2) is handled:
    if the first stage's impulse drives the normal velocity negative,
    compression runs until ``cn`` returns to zero; otherwise there is no
    impact and the result has zero impulse and no stages.

    Examples
    --------
    >>> r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    >>> [s.mode + "/" + s.phase[0] for s in r.stages]
    ['l/c', 'r/c', 'r/r']
    """
    m = as_positive(mass, name="mass")
    k = as_positive(rho, name="rho")
    rv = as_vector(r, 2, name="r")
    c = as_vector(c0, 2, name="c0")
    ev = _restitution(e)
    muv = as_friction(mu)
    if c[1] > 0:
        raise ValidationError(f"Expected an approaching contact (c0n <= 0), got c0n = {c[1]}")
    K = np.array(contact_impulse_matrix(m, k, rv.tolist()).evalf(), dtype=np.float64)
    stick_slope = -K[0, 1] / K[0, 0]  # dIt/dIn along the sticking line
    P = np.zeros(2)
    stages: list[ImpactStage] = []
    phase = "compression"
    Inc = np.inf
    end_In = np.inf
    for _ in range(8):  # at most: slide, stick or reverse, then each phase boundary
        v = c + K @ P
        if abs(v[0]) <= atol * max(1.0, abs(c[0])):
            if abs(stick_slope) <= muv:
                mode, d = "f", np.array([stick_slope, 1.0])
            elif stick_slope < -muv:
                mode, d = "r", np.array([-muv, 1.0])  # sliding reverses
            else:
                mode, d = "l", np.array([muv, 1.0])
        elif v[0] < 0:
            mode, d = "l", np.array([muv, 1.0])
        else:
            mode, d = "r", np.array([-muv, 1.0])
        rate = K @ d  # velocity change per unit normal impulse
        steps = []
        if mode != "f" and rate[0] != 0 and -v[0] / rate[0] > atol:
            steps.append(-v[0] / rate[0])  # reach the sticking line
        if phase == "compression":
            if not stages and v[1] >= 0 and rate[1] >= 0:
                # tangential contact whose impulse would only separate it: no impact
                return PlanarImpact(np.zeros(2), c.copy(), 0.0, (), 0.0)
            if rate[1] > 0:
                steps.append(-v[1] / rate[1])
        else:
            steps.append(end_In - P[1])
        valid = [s for s in steps if s > atol]
        if not valid:
            raise ValidationError(
                "The impulse grows without bound (no stage ends compression); "
                "check the contact geometry"
            )
        h = min(valid)
        newP = P + h * d
        stages.append(ImpactStage(mode, phase, P.copy(), newP.copy()))
        P = newP
        v = c + K @ P
        if phase == "compression" and abs(v[1]) <= atol * max(1.0, abs(c[1])) * 10:
            phase = "restitution"
            Inc = P[1]
            end_In = (1.0 + ev) * Inc
            if end_In - P[1] <= atol:
                break
        elif phase == "restitution" and end_In - P[1] <= atol * max(1.0, end_In):
            break
    vfinal = c + K @ P
    # work of the total impulse on the body: dT = P . (c0 + K P / 2)
    dT = float(P @ (c + 0.5 * K @ P))
    return PlanarImpact(P, vfinal, float(Inc), tuple(stages), dT)
