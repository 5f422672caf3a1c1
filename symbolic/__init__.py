"""mechmanip.symbolic: SymPy derivations (Lie brackets, inertia, Euler's equations, impact).

Entry points, importable from here or from their modules:
:func:`lie_bracket`, :func:`accessibility_rank`, :func:`frobenius_test`
(:mod:`mechmanip.symbolic.nonholonomic`); :func:`cylinder`, :func:`box`,
:func:`parallel_axis` (:mod:`mechmanip.symbolic.inertia`);
:func:`principal_euler_equations`, :func:`torque_free_motion`
(:mod:`mechmanip.symbolic.euler`); :func:`routh_impact`, :func:`particle_impact`
(:mod:`mechmanip.symbolic.impact`); :func:`to_numpy`, :func:`to_casadi`
(:mod:`mechmanip.symbolic.compile`).

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic import lie_bracket
>>> x, y, t = sp.symbols("x y t")
>>> lie_bracket([0, 0, 1], [sp.cos(t), sp.sin(t), 0], [x, y, t]).T
Matrix([[-sin(t), cos(t), 0]])
"""

from __future__ import annotations

from mechmanip.symbolic.compile import to_casadi, to_numpy
from mechmanip.symbolic.euler import principal_euler_equations, torque_free_motion
from mechmanip.symbolic.impact import particle_impact, routh_impact
from mechmanip.symbolic.inertia import box, cylinder, parallel_axis
from mechmanip.symbolic.nonholonomic import accessibility_rank, frobenius_test, lie_bracket

__all__ = [
    "accessibility_rank",
    "box",
    "cylinder",
    "frobenius_test",
    "lie_bracket",
    "parallel_axis",
    "particle_impact",
    "principal_euler_equations",
    "routh_impact",
    "to_casadi",
    "to_numpy",
    "torque_free_motion",
]
