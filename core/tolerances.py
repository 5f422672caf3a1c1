"""The documented default tolerances of mechmanip, one per kind.

Every algorithm takes its tolerance as a keyword argument whose default is one
of these constants; no other bare thresholds appear inside algorithms (a test,
``tests/test_architecture.py``, rejects small float literals anywhere else).

Keywords: one spelling per kind
-------------------------------
==================  =========================================================
keyword             meaning
==================  =========================================================
``atol``            absolute tolerance, in the units of the quantity checked
``rtol``            relative tolerance, a fraction of the problem's own scale
                    (``|M|``, ``|q|``, a length scale, the largest singular
                    value); the default kind wherever a problem has a scale
``<what>_atol``,    a second tolerance of one routine, named for what it
``<what>_rtol``     bounds (``pivot_rtol``, ``unit_atol``, ``cone_atol``,
                    ``goal_atol``); never ``tol``, ``tolerance`` or ``eps``
``max_iterations``  an iteration, pivot or expansion cap
``edges``           pyramid edges of a linearised friction cone; default
                    :data:`PYRAMID_EDGES` everywhere (model, statics, simulator)
==================  =========================================================

Defaults
--------

``UNIT_ATOL``
    How far ``|n|`` may be from 1 for a vector accepted as a unit vector
    (normals, axes). Default ``1e-9``.
``GEOMETRY_ATOL``
    Absolute tolerance for geometric degeneracy: parallel lines, zero rotation
    angle, points at infinity, zero pitch denominators. Default ``1e-12``.
``RANK_RTOL``
    Relative singular-value threshold for numerical rank and null spaces.
    Default ``1e-10``.
``SYMMETRY_RTOL``
    Relative tolerance of input checks that a matrix is symmetric (inertia,
    QP matrices). Default ``1e-12``.
``PLUCKER_RTOL``
    Relative tolerance of the Plücker condition ``q . q0 = 0``. Default ``1e-9``.
``INTERIOR_POINT_ATOL``
    Accuracy, relative to the data scale, accepted from interior-point conic
    solvers (Clarabel) when their answers are re-checked: such solvers meet
    their stopping tolerances (about ``1e-10`` here) in scaled variables, so
    certificates are checked at ``1e-6``. Default ``1e-6``.

``PYRAMID_EDGES``
    Edges of a linearised friction cone (spatial contacts). Default ``8``.

Engine defaults follow below in sections, one per engine, each constant with
a ``#:`` comment saying what it bounds.

Examples
--------
>>> from mechmanip.tolerances import UNIT_ATOL
>>> UNIT_ATOL
1e-09
"""

from __future__ import annotations

UNIT_ATOL: float = 1e-9
GEOMETRY_ATOL: float = 1e-12
RANK_RTOL: float = 1e-10
INTERIOR_POINT_ATOL: float = 1e-6
SYMMETRY_RTOL: float = 1e-12
PLUCKER_RTOL: float = 1e-9
PYRAMID_EDGES: int = 8

# --- model (mechmanip) ---------------------------------------------------------

# --- symbolic engine -------------------------------------------------------------

# --- convex engine ---------------------------------------------------------------

# --- lcp engine ------------------------------------------------------------------

# --- planning --------------------------------------------------------------------

# --- application (command line, scenes, tour) ------------------------------------

#: Every constant above (kept last, so that each section only adds its constants).
__all__ = sorted(name for name in dict(globals()) if name.isupper())
