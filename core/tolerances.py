"""The documented default tolerances of mechmanip, one per kind.

Every algorithm takes its tolerance as a keyword argument whose default is one
of these constants; no other bare thresholds appear inside algorithms.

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

Examples
--------
>>> from mechmanip.tolerances import UNIT_ATOL
>>> UNIT_ATOL
1e-09
"""

from __future__ import annotations

__all__ = [
    "GEOMETRY_ATOL",
    "INTERIOR_POINT_ATOL",
    "PLUCKER_RTOL",
    "RANK_RTOL",
    "SYMMETRY_RTOL",
    "UNIT_ATOL",
]

UNIT_ATOL: float = 1e-9
GEOMETRY_ATOL: float = 1e-12
RANK_RTOL: float = 1e-10
INTERIOR_POINT_ATOL: float = 1e-6
SYMMETRY_RTOL: float = 1e-12
PLUCKER_RTOL: float = 1e-9
