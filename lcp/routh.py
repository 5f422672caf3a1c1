"""Routh's method: the one numeric tracer of a frictional impact in impulse space.

Mason 2001, chapter 9. Contact coordinates are ``(t, n)``: ``n`` the unit
normal of the half-plane pointing into the body, ``t`` the tangent with
``t x n = +z`` (for the floor ``n = (0, 1)``, ``t = (1, 0)``). The contact-point
velocity ``c = (ct, cn)`` is approaching when ``cn < 0``; "left sliding" is
``ct < 0``. An impulse ``P = (It, In)`` changes it by ``K P`` with the
symmetric positive definite contact impulse matrix ``K`` (eq. 9.36), which
the symbolic engine derives exactly
(:func:`mechmanip.symbolic.impact.impulse_matrix_expr`); this module evaluates
that derivation, compiled once with :func:`mechmanip.symbolic.compile.to_numpy`
on first use, and its sticking line ``ct = c0t + K_tt It + K_tn In = 0`` and
compression line ``cn = c0n + K_nt It + K_nn In = 0``
(:func:`~mechmanip.symbolic.impact.sticking_line_expr`,
:func:`~mechmanip.symbolic.impact.compression_line_expr`; eq. 9.37-9.38).

Routh's construction (section 9.2) parameterises the impact by the normal
impulse ``In``, which only grows. The impulse moves along an edge of the
friction cone while the contact slides (left sliding: direction ``(mu, 1)``,
right sliding: ``(-mu, 1)``), along the sticking line ``ct = 0`` when that line
lies inside the cone (slope ``dIt/dIn = -K_tn / K_tt``, ``|slope| <= mu``), or
reverses onto the other edge otherwise. The compression line ``cn = 0`` gives
the compression impulse ``Inc``; Poisson's restitution ends the impact at
``In = (1 + e) Inc`` (eq. 9.14-9.17), Newton's at ``cn = -e c0n`` (eq. 9.13).

Three facts of the construction, used as re-checked certificates: a stage
whose direction is a sticking or a reversed-sliding one always separates
(``dcn/dIn = det K / K_tt > 0`` along the sticking line, and more along a
reversal), so there is exactly one end of compression; the impulse stays in the
friction cone; and under Poisson's law the kinetic energy never increases.
Newton's law can increase it (see :func:`routh_impact` with ``law="newton"``).
A failed re-check raises :class:`~mechmanip.errors.CertificateError`.

:func:`body_impact` resolves the impact of a body given by its velocities
(eq. 9.30-9.31). The particle models of section 9.1 are
:func:`particle_impact` (Routh's staged model, ``K = I/m``) and
:func:`particle_impact_naive_coulomb` (``It = mu In`` for the whole impact,
which can gain energy). The results (:class:`RouthImpact`,
:class:`BodyImpact`, :class:`ImpactStage`) live in
:mod:`mechmanip.lcp.impact_results`; ``ImpactStatus`` is a deprecated alias of
:class:`mechmanip.results.Status`.

Examples
--------
>>> from mechmanip.lcp.routh import routh_impact
>>> r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)  # example 1
>>> [s.label for s in r.stages]
['l/compression', 'r/compression', 'r/restitution']
>>> round(float(r.impulse[1] / r.compression_impulse), 12)
1.5
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable
from typing import Literal

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.lcp.impact_results import BodyImpact, ImpactStage, RouthImpact
from mechmanip.results import SolverStats, Status
from mechmanip.tolerances import GEOMETRY_ATOL, IMPACT_CHECK_RTOL, SYMMETRY_RTOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_friction, as_matrix, as_positive, as_unit_vector, as_vector

__all__ = [
    "BodyImpact",
    "ImpactStage",
    "RouthImpact",
    "body_impact",
    "contact_impulse_matrix",
    "impulse_space_impact",
    "particle_impact",
    "particle_impact_naive_coulomb",
    "routh_impact",
]

__getattr__ = module_getattr(__name__, {"ImpactStatus": ("mechmanip.results", "Status")})

Law = Literal["poisson", "newton"]

_Stage = tuple[str, str, float, float, float, float]


@functools.cache
def _compiled_matrix() -> Callable[[float, float, float, float], tuple[float, ...]]:
    """``(m, rho, rt, rn) -> (K_tt, K_tn, K_nt, K_nn)``, the symbolic derivation compiled once."""
    import sympy as sp

    from mechmanip.symbolic.compile import to_numpy
    from mechmanip.symbolic.impact import impulse_matrix_expr

    m, rho, rt, rn = sp.symbols("m rho r_t r_n")
    return to_numpy(impulse_matrix_expr(m, rho, (rt, rn)), [m, rho, rt, rn], backend="math")


def _matrix_entries(m: float, rho: float, rt: float, rn: float) -> tuple[float, float, float]:
    k00, k01, _, k11 = _compiled_matrix()(m, rho, rt, rn)
    return k00, k01, k11


def _restitution(e: float) -> float:
    try:
        ev = float(e)
    except (TypeError, ValueError):
        raise ValidationError(
            f"Expected a coefficient of restitution in [0, 1], got {e!r}"
        ) from None
    if not math.isfinite(ev) or not 0.0 <= ev <= 1.0:
        raise ValidationError(f"Expected a coefficient of restitution in [0, 1], got {e!r}")
    return ev


def _law(law: str) -> Law:
    if law == "poisson":
        return "poisson"
    if law == "newton":
        return "newton"
    raise ValidationError(f"Expected law 'poisson' or 'newton', got {law!r}")


def contact_impulse_matrix(mass: float, rho: float, r: ArrayLike) -> FloatArray:
    """The matrix ``K`` mapping impulse ``(It, In)`` to contact-velocity change (eq. 9.36).

    Parameters
    ----------
    mass, rho : float
        Mass and radius of gyration (both > 0).
    r : array_like, shape (2,)
        Contact point from the centre of mass in contact coordinates ``(rt, rn)``.

    Returns
    -------
    numpy.ndarray, shape (2, 2)
        ``(1/(m rho^2)) [[rho^2 + rn^2, -rt rn], [-rt rn, rho^2 + rt^2]]``,
        evaluated from the exact derivation
        :func:`mechmanip.symbolic.impact.impulse_matrix_expr`.

    Examples
    --------
    >>> contact_impulse_matrix(1, 1, (1, -2)).tolist()
    [[5.0, 2.0], [2.0, 2.0]]
    """
    m = as_positive(mass, name="mass")
    k = as_positive(rho, name="rho")
    rt, rn = as_vector(r, 2, name="r")
    k00, k01, k11 = _matrix_entries(m, k, float(rt), float(rn))
    return np.array([[k00, k01], [k01, k11]])


def _trace(
    k00: float,
    k01: float,
    k11: float,
    ct0: float,
    cn0: float,
    e: float,
    mu: float,
    law: Law,
    atol: float,
) -> tuple[Status, list[_Stage], float]:
    """Routh's path in floats: (status, [(mode, phase, It0, In0, It1, In1)], Inc)."""
    vscale = max(1.0, abs(ct0), abs(cn0))
    vtol = atol * vscale
    if cn0 > vtol:
        return Status.SEPARATING, [], 0.0
    slope_stick = -k01 / k00
    It = In = 0.0
    stages: list[_Stage] = []
    compression = True
    Inc = 0.0
    end_In = math.inf
    target_cn = 0.0
    for _ in range(8):  # at most: a sliding stage, a sticking/reversal stage, each split once
        ct = ct0 + k00 * It + k01 * In
        cn = cn0 + k01 * It + k11 * In
        if abs(ct) <= vtol:
            if abs(slope_stick) <= mu + atol:
                # within atol of the cone edge the sticking line is clipped onto it, so that
                # the impulse never leaves the cone (mu = 0 with a near-zero K_tn)
                mode, dt = "f", min(mu, max(-mu, slope_stick))
            elif slope_stick > 0.0:
                mode, dt = "l", mu
            else:
                mode, dt = "r", -mu
        elif ct < 0.0:
            mode, dt = "l", mu
        else:
            mode, dt = "r", -mu
        rate_t = k00 * dt + k01
        rate_n = k01 * dt + k11
        moving_to_zero = abs(ct) > vtol and ct * rate_t < 0.0
        h_stick = -ct / rate_t if mode != "f" and moving_to_zero else math.inf
        if compression:
            if not stages and cn >= -vtol and rate_n >= 0.0:
                return Status.GRAZING, [], 0.0
            h_event = -cn / rate_n if rate_n > 0.0 else math.inf
            if h_event < 0.0:
                h_event = 0.0
        elif law == "poisson":
            h_event = end_In - In
        else:
            h_event = (target_cn - cn) / rate_n if rate_n > 0.0 else math.inf
        h = min(h_stick, h_event)
        if not math.isfinite(h):
            raise SolverError(
                "Routh's construction found no end of compression (the impulse grows "
                "without bound); check K and the friction coefficient"
            )
        phase = "compression" if compression else "restitution"
        if h > 0.0 or not stages:
            stages.append((mode, phase, It, In, It + h * dt, In + h))
        It, In = It + h * dt, In + h
        if h_event - h <= atol * max(1.0, h):
            if not compression:
                return Status.IMPACT, stages, Inc
            compression = False
            Inc = In
            if law == "poisson":
                end_In = (1.0 + e) * Inc
                if e == 0.0:
                    return Status.IMPACT, stages, Inc
            else:
                target_cn = -e * cn0
                if e == 0.0 or target_cn <= 0.0:
                    return Status.IMPACT, stages, Inc
    raise SolverError("Routh's construction did not end within its stage budget")


def _certify(
    k00: float,
    k01: float,
    k11: float,
    ct0: float,
    cn0: float,
    mu: float,
    e: float,
    law: Law,
    stages: list[_Stage],
    Inc: float,
) -> None:
    """Re-check the path: cone, consistent modes, phase switch, restitution, energy."""
    It, In = stages[-1][4], stages[-1][5]
    tol = IMPACT_CHECK_RTOL * max(1.0, abs(It), In)
    vtol = IMPACT_CHECK_RTOL * max(1.0, abs(ct0), abs(cn0), max(k00, k11) * max(1.0, In))
    if abs(It) > mu * In + tol:
        raise CertificateError(f"Impulse ({It}, {In}) leaves the friction cone mu = {mu}")
    for mode, phase, a_t, a_n, b_t, b_n in stages:
        mt, mn = (a_t + b_t) / 2.0, (a_n + b_n) / 2.0
        ct, cn = ct0 + k00 * mt + k01 * mn, cn0 + k01 * mt + k11 * mn
        dt, dn = b_t - a_t, b_n - a_n
        if mode == "l":
            ok = ct <= vtol and abs(dt - mu * dn) <= tol
        elif mode == "r":
            ok = ct >= -vtol and abs(dt + mu * dn) <= tol
        else:
            ok = abs(ct) <= vtol and abs(dt) <= mu * dn + tol
        in_phase = cn <= vtol if phase == "compression" else cn >= -vtol
        if not ok or not in_phase:
            raise CertificateError(
                f"Stage {mode}/{phase} contradicts its contact velocity ({ct}, {cn})"
            )
    cn1 = cn0 + k01 * It + k11 * In
    if law == "poisson":
        if abs(In - (1.0 + e) * Inc) > tol or cn1 < -vtol:
            raise CertificateError("Poisson's restitution In = (1 + e) Inc is not met")
        dT = It * ct0 + In * cn0 + 0.5 * (k00 * It * It + 2.0 * k01 * It * In + k11 * In * In)
        if dT > vtol * max(1.0, In):
            raise CertificateError(f"Poisson impact gained energy {dT}")
    elif abs(cn1 - max(-e * cn0, 0.0)) > vtol:
        raise CertificateError("Newton's restitution cn = -e c0n is not met")


def _solve(
    k00: float,
    k01: float,
    k11: float,
    ct0: float,
    cn0: float,
    e: float,
    mu: float,
    law: Law,
    atol: float,
    check: bool,
    started: float,
) -> RouthImpact:
    status, raw, Inc = _trace(k00, k01, k11, ct0, cn0, e, mu, law, atol)
    K = np.array([[k00, k01], [k01, k11]])
    c = np.array([ct0, cn0])
    if status is not Status.IMPACT:
        stats = SolverStats("routh", status.value, 0, time.perf_counter() - started)
        return RouthImpact(status, law, np.zeros(2), c.copy(), 0.0, (), 0.0, K, c, e, mu, stats)
    if check:
        _certify(k00, k01, k11, ct0, cn0, mu, e, law, raw, Inc)
    It, In = raw[-1][4], raw[-1][5]
    c1 = np.array([ct0 + k00 * It + k01 * In, cn0 + k01 * It + k11 * In])
    dT = It * ct0 + In * cn0 + 0.5 * (k00 * It * It + 2.0 * k01 * It * In + k11 * In * In)
    stages = tuple(
        ImpactStage(m, ph, np.array([a, b]), np.array([d, f])) for m, ph, a, b, d, f in raw
    )
    stats = SolverStats("routh", status.value, len(stages), time.perf_counter() - started)
    P = np.array([It, In])
    return RouthImpact(status, law, P, c1, Inc, stages, dT, K, c, e, mu, stats)


def _pair(v: ArrayLike, name: str) -> tuple[float, float]:
    # fast path for plain pairs of finite numbers; anything else is validated below
    if isinstance(v, tuple | list) and len(v) == 2:
        a, b = v
        if isinstance(a, int | float) and isinstance(b, int | float):
            fa, fb = float(a), float(b)
            if math.isfinite(fa) and math.isfinite(fb):
                return fa, fb
    x = as_vector(v, 2, name=name)
    return float(x[0]), float(x[1])


def impulse_space_impact(
    matrix: ArrayLike,
    c0: ArrayLike,
    e: float,
    mu: float,
    *,
    law: str = "poisson",
    atol: float = GEOMETRY_ATOL,
    check: bool = True,
) -> RouthImpact:
    """Routh's staged impulse path for a contact with matrix ``K`` (Mason 2001, section 9.2).

    Parameters
    ----------
    matrix : array_like, shape (2, 2)
        Symmetric positive definite ``K`` with ``Delta c = K P``.
    c0 : array_like, shape (2,)
        Contact-point velocity ``(c0t, c0n)`` before impact.
    e : float
        Coefficient of restitution in [0, 1] (Poisson's or Newton's, per ``law``).
    mu : float
        Coulomb friction coefficient (>= 0).
    law : {"poisson", "newton"}
        Restitution hypothesis: Poisson ends at ``In = (1 + e) Inc``, Newton at
        ``cn = -e c0n`` (which for a tangential impact, ``c0n = 0``, makes elastic
        and plastic impacts identical, as the book remarks).
    atol : float
        Tolerance for "zero" tangential or normal velocity, in units of
        ``max(1, |c0t|, |c0n|)`` (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).
    check : bool
        Re-check the certificate (cone, modes, restitution, energy under
        Poisson); a failed check raises :class:`~mechmanip.errors.CertificateError`.

    Returns
    -------
    RouthImpact
        Status ``Status.SEPARATING`` when ``c0n > 0``, ``GRAZING`` when ``c0n = 0`` and
        the contact separates, otherwise ``IMPACT`` with the stages.

    Raises
    ------
    ValidationError
        If ``K`` is not symmetric positive definite or ``e``, ``mu`` are bad.

    Examples
    --------
    >>> r = impulse_space_impact([[1, 0], [0, 1]], [-1e-3, -1.0], 0.0, 3.0)  # figure 9.3
    >>> r.modes, r.velocity.round(12).tolist()
    ('lf', [0.0, 0.0])
    """
    started = time.perf_counter()
    K = as_matrix(matrix, 2, 2, name="matrix")
    if abs(K[0, 1] - K[1, 0]) > SYMMETRY_RTOL * max(1.0, float(np.abs(K).max())):
        raise ValidationError(f"Expected a symmetric contact matrix, got {K.tolist()}")
    if K[0, 0] <= 0.0 or K[0, 0] * K[1, 1] - K[0, 1] ** 2 <= 0.0:
        raise ValidationError(f"Expected a positive definite contact matrix, got {K.tolist()}")
    c = as_vector(c0, 2, name="c0")
    ev = _restitution(e)
    muv = as_friction(mu)
    lw = _law(law)
    k00, k01, k11 = float(K[0, 0]), float(K[0, 1]), float(K[1, 1])
    return _solve(k00, k01, k11, float(c[0]), float(c[1]), ev, muv, lw, atol, check, started)


def routh_impact(
    mass: float,
    rho: float,
    r: ArrayLike,
    c0: ArrayLike,
    e: float,
    mu: float,
    *,
    law: str = "poisson",
    atol: float = GEOMETRY_ATOL,
    check: bool = True,
) -> RouthImpact:
    """Routh's method for a planar rigid body striking a half-plane (Mason 2001, section 9.2).

    The one implementation of Routh's method (the old
    ``mechmanip.symbolic.impact.routh_impact`` is a deprecated alias of it):
    ``K`` from the exact derivation
    :func:`mechmanip.symbolic.impact.impulse_matrix_expr`, compiled once, then
    the staged path in floats and its re-checked certificate, a few tens of
    microseconds per impact.

    Parameters
    ----------
    mass, rho : float
        Mass and radius of gyration.
    r : array_like, shape (2,)
        Contact point from the centre of mass, ``(rt, rn)``.
    c0 : array_like, shape (2,)
        Contact-point velocity before impact, ``(c0t, c0n)``.
    e, mu : float
        Restitution (in [0, 1]) and friction (>= 0) coefficients.
    law : {"poisson", "newton"}
        Restitution hypothesis (see :func:`impulse_space_impact`).
    atol : float
        Tolerance for zero velocities, in units of ``max(1, |c0t|, |c0n|)``
        (default :data:`mechmanip.tolerances.GEOMETRY_ATOL`).
    check : bool
        Re-check the certificate.

    Returns
    -------
    RouthImpact

    Examples
    --------
    Example 1 (figure 9.6): sliding reverses for mu < 0.4 and sticks for mu >= 0.4
    (exercise 9.3).

    >>> routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.39).modes
    'lr'
    >>> routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.4).modes
    'lf'

    Example 2 (figure 9.8): the sliding rod's tangential impact.

    >>> r = routh_impact(1, 1, (-1, -4), (-1, 0), 0.5, 3.732)
    >>> [s.label for s in r.stages]
    ['l/compression', 'f/compression', 'f/restitution']
    """
    started = time.perf_counter()
    m = as_positive(mass, name="mass")
    k = as_positive(rho, name="rho")
    rt, rn = _pair(r, "r")
    ct0, cn0 = _pair(c0, "c0")
    k00, k01, k11 = _matrix_entries(m, k, rt, rn)
    ev, muv, lw = _restitution(e), as_friction(mu), _law(law)
    return _solve(k00, k01, k11, ct0, cn0, ev, muv, lw, atol, check, started)


def body_impact(
    mass: float,
    inertia: float,
    r: ArrayLike,
    velocity: ArrayLike,
    omega: float,
    e: float,
    mu: float,
    *,
    normal: ArrayLike = (0.0, 1.0),
    surface_velocity: ArrayLike = (0.0, 0.0),
    law: str = "poisson",
    atol: float = GEOMETRY_ATOL,
) -> BodyImpact:
    """Impact of a planar rigid body, given by its velocities, on a half-plane.

    The contact point moves with ``c = v + omega x r - v_s`` relative to the
    surface, whose point at the contact moves with ``v_s`` (the surface is
    driven: infinite mass). Routh's method gives the impulse ``P``; then
    ``v1 = v + P/m`` and ``omega1 = omega + (r x P)/I`` (eq. 9.30-9.31).

    Parameters
    ----------
    mass : float
        Mass ``m > 0``.
    inertia : float
        Moment of inertia about the centre of mass, ``I = m rho^2 > 0``.
    r : array_like, shape (2,)
        Contact point from the centre of mass, world frame.
    velocity : array_like, shape (2,)
        Centre-of-mass velocity before impact.
    omega : float
        Angular velocity before impact (counter-clockwise positive).
    e, mu : float
        Restitution and friction coefficients.
    normal : array_like, shape (2,)
        Unit normal of the half-plane, pointing into the body (default ``+y``).
    surface_velocity : array_like, shape (2,)
        Velocity of the surface at the contact point (default at rest).
    law : {"poisson", "newton"}
        Restitution hypothesis.
    atol : float
        Tolerance for zero velocities (see :func:`routh_impact`).

    Returns
    -------
    BodyImpact

    Examples
    --------
    Exercise 9.1: example 1 with an angular velocity of 1 rad/s counter-clockwise
    gives the contact velocity ``(1, 0)``, a tangential contact that separates
    unless ``mu > 1``.

    >>> body_impact(1, 1, (1, -2), (-1, -1), 1.0, 0.5, 0.3).status.name
    'GRAZING'
    """
    m = as_positive(mass, name="mass")
    inertia_v = as_positive(inertia, name="inertia")
    rx, ry = _pair(r, "r")
    vx, vy = _pair(velocity, "velocity")
    w = float(omega)
    if not math.isfinite(w):
        raise ValidationError(f"Expected a finite angular velocity, got {omega!r}")
    nx, ny = _pair(normal, "normal")
    if abs(math.hypot(nx, ny) - 1.0) > UNIT_ATOL:
        as_unit_vector(normal, 2, name="normal")  # raises with the standard message
    sx, sy = _pair(surface_velocity, "surface_velocity")
    tx, ty = ny, -nx
    cx, cy = vx - w * ry - sx, vy + w * rx - sy
    rt, rn = rx * tx + ry * ty, rx * nx + ry * ny
    rho = math.sqrt(inertia_v / m)
    res = routh_impact(
        m, rho, (rt, rn), (cx * tx + cy * ty, cx * nx + cy * ny), e, mu, law=law, atol=atol
    )
    It, In = float(res.impulse[0]), float(res.impulse[1])
    px, py = It * tx + In * nx, It * ty + In * ny
    v1x, v1y = vx + px / m, vy + py / m
    w1 = w + (rx * py - ry * px) / inertia_v
    before = 0.5 * m * ((vx - sx) ** 2 + (vy - sy) ** 2) + 0.5 * inertia_v * w * w
    after = 0.5 * m * ((v1x - sx) ** 2 + (v1y - sy) ** 2) + 0.5 * inertia_v * w1 * w1
    v1, P = np.array([v1x, v1y]), np.array([px, py])
    return BodyImpact(res, v1, w1, P, before, after, res.status, res.stats)


def particle_impact(
    mass: float,
    v0: ArrayLike,
    e: float,
    mu: float = 0.0,
    *,
    law: str = "poisson",
) -> RouthImpact:
    """Routh's staged impact of a particle on a horizontal surface (Mason 2001, section 9.1).

    ``K = I/m``: the sticking line is ``It = -m v0t`` and the compression line
    ``In = -m v0n`` (figure 9.2). Frictionless, both laws give
    ``v1n = -e v0n`` (eq. 9.18).

    Parameters
    ----------
    mass : float
        m > 0.
    v0 : array_like, shape (2,)
        Velocity ``(v0t, v0n)`` before impact.
    e, mu : float
        Restitution and friction coefficients.
    law : {"poisson", "newton"}
        Restitution hypothesis.

    Returns
    -------
    RouthImpact
        Its ``velocity`` is the particle's velocity after impact.

    Examples
    --------
    Figure 9.3: plastic impact with mu = 3 and a small leftward drift comes to rest.

    >>> r = particle_impact(1.0, [-1e-3, -1.0], 0.0, 3.0)
    >>> r.modes, r.velocity.round(12).tolist(), r.energy_change <= 0
    ('lf', [0.0, 0.0], True)
    """
    m = as_positive(mass, name="mass")
    return impulse_space_impact(np.eye(2) / m, v0, e, mu, law=law)


def particle_impact_naive_coulomb(mass: float, v0: ArrayLike, e: float, mu: float) -> RouthImpact:
    """The bad friction model ``It = s mu In`` over the whole impact (Mason 2001, eq. 9.19-9.25).

    ``s = +1`` for left sliding (``v0t < 0``), ``-1`` right, 0 fixed; ``In``
    is Poisson's ``(1 + e) m |v0n|``. It ignores the change of contact mode
    during the impact, so it can reverse the sliding and gain energy. No
    certificate: the result is reported as computed, with one stage.

    Examples
    --------
    >>> r = particle_impact_naive_coulomb(1.0, [-1e-3, -1.0], 0.0, 3.0)
    >>> r.velocity.round(3).tolist(), r.energy_change > 0
    ([2.999, 0.0], True)
    """
    started = time.perf_counter()
    m = as_positive(mass, name="mass")
    v = as_vector(v0, 2, name="v0")
    ev = _restitution(e)
    muv = as_friction(mu)
    K = np.eye(2) / m
    if v[1] >= 0.0:
        status = Status.SEPARATING if v[1] > 0.0 else Status.GRAZING
        stats = SolverStats("closed-form", status.value, 0, time.perf_counter() - started)
        return RouthImpact(
            status, "naive-coulomb", np.zeros(2), v.copy(), 0.0, (), 0.0, K, v.copy(), ev, muv,
            stats,
        )  # fmt: skip
    s = 1.0 if v[0] < 0 else -1.0 if v[0] > 0 else 0.0
    Inc = -m * float(v[1])
    In = (1.0 + ev) * Inc
    P = np.array([s * muv * In, In])
    v1 = v + P / m
    dT = float(P @ (v + 0.5 * P / m))
    mode = "l" if s > 0 else "r" if s < 0 else "f"
    stage = ImpactStage(mode, "compression", np.zeros(2), P.copy())
    stats = SolverStats("closed-form", Status.IMPACT.value, 1, time.perf_counter() - started)
    return RouthImpact(
        Status.IMPACT, "naive-coulomb", P, v1, Inc, (stage,), dT, K, v.copy(), ev, muv, stats
    )
