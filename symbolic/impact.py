"""Routh's impulse space, derived exactly: the contact impulse matrix and its two lines.

Mason 2001, chapter 9. Contact coordinates are ``(t, n)``: tangent along the
surface and normal into the body (``t x n = +z``); the approaching normal
velocity is negative.

A planar rigid body of mass ``m`` and radius of gyration ``rho`` touches at
``r = (rt, rn)`` from its centre of mass. An impulse ``P = (It, In)`` at the
contact changes the centre-of-mass velocity by ``P / m`` and the angular
velocity by ``(r x P) / (m rho^2)`` (eq. 9.30-9.31); the contact-point velocity
``c = v + omega z x r`` therefore changes by ``K P`` with (eq. 9.32-9.36)

.. math:: K = \\frac{1}{m\\rho^2}
    \\begin{pmatrix} \\rho^2 + r_n^2 & -r_t r_n \\\\ -r_t r_n & \\rho^2 + r_t^2 \\end{pmatrix} ,

and the sticking line ``ct = 0`` and the compression line ``cn = 0`` are lines
in impulse space (eq. 9.37-9.38). This module *derives* them in SymPy from the
impulse-momentum equations (symbols or exact numbers in, ``ImmutableMatrix`` and
expressions out). The one numeric tracer of Routh's method,
:func:`mechmanip.lcp.routh.routh_impact`, evaluates :func:`impulse_matrix_expr`
compiled once through :func:`mechmanip.symbolic.compile.to_numpy`.

The floating-point tracer that used to live here, and its names
``routh_impact``, ``particle_impact``, ``particle_impact_naive_coulomb``,
``ImpactStage`` and ``PlanarImpact``, are deprecated aliases of the numeric
engine's (:mod:`mechmanip.lcp.routh`) for one release; ``contact_impulse_matrix``,
``sticking_line`` and ``compression_line`` are deprecated aliases of the
``*_expr`` functions.

Examples
--------
>>> from mechmanip.symbolic.impact import compression_line_expr, sticking_line_expr
>>> sticking_line_expr(1, 1, (1, -2), (-1, -1))
2*I_n + 5*I_t - 1
>>> compression_line_expr(1, 1, (1, -2), (-1, -1))
2*I_n + 2*I_t - 1
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy as sp

from mechmanip._deprecation import module_getattr
from mechmanip.errors import ShapeError, ValidationError

__all__ = [
    "IMPULSE_SYMBOLS",
    "compression_line_expr",
    "impulse_matrix_expr",
    "sticking_line_expr",
    "sticking_slope_expr",
]

#: The impulse-space coordinates ``(I_t, I_n)`` used by the line expressions.
IMPULSE_SYMBOLS: tuple[sp.Symbol, sp.Symbol] = (sp.Symbol("I_t"), sp.Symbol("I_n"))

_NUMERIC = "mechmanip.lcp.routh"
__getattr__ = module_getattr(
    __name__,
    {
        "contact_impulse_matrix": (__name__, "impulse_matrix_expr"),
        "sticking_line": (__name__, "sticking_line_expr"),
        "compression_line": (__name__, "compression_line_expr"),
        "routh_impact": (_NUMERIC, "routh_impact"),
        "particle_impact": (_NUMERIC, "particle_impact"),
        "particle_impact_naive_coulomb": (_NUMERIC, "particle_impact_naive_coulomb"),
        "ImpactStage": (_NUMERIC, "ImpactStage"),
        "PlanarImpact": (_NUMERIC, "RouthImpact"),
    },
)


def _exact(x: Any) -> sp.Expr:
    """A SymPy expression; a float becomes the rational it prints as (``sympy.nsimplify``)."""
    return sp.nsimplify(x, rational=True) if isinstance(x, float) else sp.sympify(x)


def _pair(v: Any, name: str) -> tuple[sp.Expr, sp.Expr]:
    try:
        items = [_exact(x) for x in v]
    except (TypeError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected {name} as a pair (t, n), got {v!r}") from exc
    if len(items) != 2:
        raise ShapeError(f"Expected {name} as a pair (t, n), got {len(items)} entries")
    return items[0], items[1]


def _positive(value: Any, name: str) -> sp.Expr:
    v = _exact(value)
    if v.is_number and not v.is_positive:
        raise ValidationError(f"Expected {name} > 0, got {v}")
    return v


def impulse_matrix_expr(mass: Any, rho: Any, r: Sequence[Any]) -> sp.ImmutableMatrix:
    """The contact impulse matrix ``K``, derived from the impulse-momentum equations (eq. 9.36).

    ``dv = P / m`` and ``d omega = (rt In - rn It) / (m rho^2)`` (eq. 9.30-9.31)
    change the contact-point velocity ``c = v + omega (-rn, rt)`` by ``K P``;
    ``K`` is the Jacobian ``d(dc)/dP``, put over the common denominator:
    ``(1/(m rho^2)) [[rho^2 + rn^2, -rt rn], [-rt rn, rho^2 + rt^2]]``,
    symmetric positive definite. Floats are converted to exact rationals
    (``sympy.nsimplify``).

    Parameters
    ----------
    mass, rho : sympy expressions or numbers
        Mass and radius of gyration (positive when numeric).
    r : (rt, rn)
        Contact point relative to the centre of mass, in contact coordinates.

    Returns
    -------
    sympy.ImmutableMatrix, shape (2, 2)

    Raises
    ------
    ValidationError
        If a numeric mass or radius of gyration is not positive.
    ShapeError
        If ``r`` is not a pair.

    Examples
    --------
    >>> impulse_matrix_expr(1, 1, (1, -2))  # example 1 of section 9.2
    Matrix([
    [5, 2],
    [2, 2]])
    >>> impulse_matrix_expr(1, 1, (-1, -4))  # example 2, the sliding rod
    Matrix([
    [17, -4],
    [-4,  2]])
    """
    m, k = _positive(mass, "mass"), _positive(rho, "rho")
    rt, rn = _pair(r, "r")
    It, In = IMPULSE_SYMBOLS
    dw = (rt * In - rn * It) / (m * k**2)  # angular impulse / inertia (eq. 9.31)
    dc = sp.Matrix([It / m - dw * rn, In / m + dw * rt])  # dv + d omega z x r (eq. 9.32)
    K = dc.jacobian(sp.Matrix([It, In])).applyfunc(sp.cancel)
    return sp.ImmutableMatrix(K)


def sticking_line_expr(mass: Any, rho: Any, r: Sequence[Any], c0: Sequence[Any]) -> sp.Expr:
    """The sticking line ``ct = 0`` in impulse space (Mason 2001, eq. 9.37).

    ``ct = c0t + K_tt It + K_tn In``, an expression in :data:`IMPULSE_SYMBOLS`.

    Examples
    --------
    >>> import sympy as sp
    >>> m, k, rt, rn, ct, cn = sp.symbols("m rho r_t r_n c_t c_n")
    >>> sp.expand(sticking_line_expr(m, k, (rt, rn), (ct, cn)) * m * k**2)
    -I_n*r_n*r_t + I_t*r_n**2 + I_t*rho**2 + c_t*m*rho**2
    """
    K = impulse_matrix_expr(mass, rho, r)
    c0t, _ = _pair(c0, "c0")
    It, In = IMPULSE_SYMBOLS
    return sp.expand(c0t + K[0, 0] * It + K[0, 1] * In)


def compression_line_expr(mass: Any, rho: Any, r: Sequence[Any], c0: Sequence[Any]) -> sp.Expr:
    """The compression line ``cn = 0`` in impulse space (Mason 2001, eq. 9.38).

    ``cn = c0n + K_nt It + K_nn In``, an expression in :data:`IMPULSE_SYMBOLS`.

    Examples
    --------
    >>> compression_line_expr(1, 1, (0, -1), (0, -1))
    I_n - 1
    """
    K = impulse_matrix_expr(mass, rho, r)
    _, c0n = _pair(c0, "c0")
    It, In = IMPULSE_SYMBOLS
    return sp.expand(c0n + K[1, 0] * It + K[1, 1] * In)


def sticking_slope_expr(mass: Any, rho: Any, r: Sequence[Any]) -> sp.Expr:
    """``dIt/dIn`` along the sticking line, ``-K_tn / K_tt = rt rn / (rho^2 + rn^2)``.

    The contact can stick when ``|slope| <= mu``; otherwise the sliding
    reverses (exercise 9.3).

    Examples
    --------
    >>> sticking_slope_expr(1, 1, (1, -2))  # example 1: sticking needs mu >= 2/5
    -2/5
    """
    K = impulse_matrix_expr(mass, rho, r)
    return sp.cancel(-K[0, 1] / K[0, 0])
