"""mechmanip.symbolic: SymPy derivations (Lie brackets, inertia, Euler's equations, impact).

Entry points, importable from here or from their modules:
:func:`lie_bracket`, :func:`accessibility_rank`, :func:`frobenius_test`
(:mod:`mechmanip.symbolic.nonholonomic`); :func:`cylinder`, :func:`box`,
:func:`parallel_axis` (:mod:`mechmanip.symbolic.inertia`);
:func:`principal_euler_equations`, :func:`torque_free_motion`
(:mod:`mechmanip.symbolic.euler`); :func:`impulse_matrix_expr`,
:func:`sticking_line_expr`, :func:`compression_line_expr` (Routh's impulse
space derived exactly, :mod:`mechmanip.symbolic.impact`); :func:`to_numpy`,
:func:`to_casadi` (:mod:`mechmanip.symbolic.compile`).

The numeric impact routines are the lcp engine's
(:mod:`mechmanip.lcp.routh`); ``mechmanip.symbolic.routh_impact`` and
``mechmanip.symbolic.particle_impact`` are deprecated aliases of them for one
release.

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic import lie_bracket
>>> x, y, t = sp.symbols("x y t")
>>> lie_bracket([0, 0, 1], [sp.cos(t), sp.sin(t), 0], [x, y, t]).T
Matrix([[-sin(t), cos(t), 0]])
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
from mechmanip.symbolic.compile import to_casadi, to_numpy
from mechmanip.symbolic.euler import principal_euler_equations, torque_free_motion
from mechmanip.symbolic.impact import (
    compression_line_expr,
    impulse_matrix_expr,
    sticking_line_expr,
)
from mechmanip.symbolic.inertia import box, cylinder, parallel_axis
from mechmanip.symbolic.nonholonomic import accessibility_rank, frobenius_test, lie_bracket

__all__ = [
    "accessibility_rank",
    "box",
    "compression_line_expr",
    "cylinder",
    "frobenius_test",
    "impulse_matrix_expr",
    "lie_bracket",
    "parallel_axis",
    "principal_euler_equations",
    "sticking_line_expr",
    "to_casadi",
    "to_numpy",
    "torque_free_motion",
]

__getattr__ = module_getattr(
    "mechmanip.symbolic",
    {
        "routh_impact": ("mechmanip.lcp.routh", "routh_impact"),
        "particle_impact": ("mechmanip.lcp.routh", "particle_impact"),
    },
)
