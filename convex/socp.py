"""Distance from a point to a sum of second-order-cone images, by Clarabel.

Exact friction cones make the contact wrench cone ``C = sum_i B_i Q_i`` (each
``Q_i`` a second-order cone). Membership of a target ``v`` in ``C`` is posed
as the always-feasible SOCP

    minimise s  subject to  ||sum_i B_i y_i - v|| <= s,  y_i in Q_i,

which stays well conditioned at the boundary of ``C`` (a pure feasibility
problem does not). Its optimum gives both answers: ``s = 0`` with the forces
``y``, or the residual ``r = sum B_i y_i - v`` (the nearest point of ``C``
minus ``v``), for which ``B_i^T r`` lies in ``Q_i`` for every contact and
``v . r < 0`` (the optimality conditions of the projection): ``r`` separates
``v`` from ``C``.

Examples
--------
>>> import numpy as np
>>> from mechmanip.convex.socp import project_onto_cone_sum
>>> basis = [np.array([[1.0, 0.0], [0.0, 1.0]])]       # the 2-D cone |y1| <= y0
>>> proj = project_onto_cone_sum(basis, np.array([1.0, 0.5]))
>>> bool(proj.distance < 1e-7), proj.stats.solver
(True, 'clarabel')
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import SolverError
from mechmanip.results import SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.tolerances import SOCP_ATOL
from mechmanip.typing import FloatArray
from mechmanip.validation import frozen_copy

__all__ = ["ConeProjection", "project_onto_cone_sum"]


@dataclass(frozen=True, slots=True, eq=False)
class ConeProjection(ArrayValue):
    """The nearest point of ``sum_i B_i Q_i`` to a target.

    Attributes
    ----------
    forces : numpy.ndarray
        Stacked ``y_i``, projected onto their cones.
    residual : numpy.ndarray
        ``sum_i B_i y_i - target``.
    distance : float
        ``|residual|``.
    separating : numpy.ndarray
        The dual direction ``u = -z`` of the distance constraint, normalised:
        ``B_i^T u`` lies in ``Q_i`` for every block (the solver's dual iterate is
        interior to the cones, so this holds robustly), and ``target . u < 0``
        when the distance is positive.
    stats : SolverStats
        Clarabel's own status word (``"Solved"`` or ``"AlmostSolved"``, the
        latter with ``inaccurate``), iterations and time. Callers re-check the
        forces or the separating direction before using either.

    Examples
    --------
    >>> import numpy as np
    >>> proj = project_onto_cone_sum([np.eye(2)], np.array([-1.0, 0.0]))
    >>> round(proj.distance, 6)
    1.0
    """

    forces: FloatArray
    residual: FloatArray
    distance: float
    separating: FloatArray
    stats: SolverStats

    @property
    def status(self) -> str:
        """Deprecated: Clarabel's status word, ``stats.status``."""
        warnings.warn(
            "ConeProjection.status is deprecated; use .stats.status "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.stats.status


def project_onto_cone_sum(
    blocks: list[FloatArray],
    target: FloatArray,
    *,
    atol: float = SOCP_ATOL,
    tol: float | None = None,
) -> ConeProjection:
    """Project ``target`` onto ``sum_i B_i Q_i`` with Clarabel (see the module docstring).

    Parameters
    ----------
    blocks : list of numpy.ndarray, each (d, m_i)
        Cone bases; ``m_i = 1`` is a ray (``y >= 0``), larger ``m_i`` a
        second-order cone ``||y[1:]|| <= y[0]``.
    target : numpy.ndarray, shape (d,)
    atol : float
        Clarabel's feasibility and gap tolerances
        (:data:`mechmanip.tolerances.SOCP_ATOL`).
    tol : float, optional
        Deprecated spelling of ``atol``.

    Raises
    ------
    SolverError
        When Clarabel does not report a solution.

    Examples
    --------
    >>> import numpy as np
    >>> round(project_onto_cone_sum([np.eye(2)], np.array([0.0, 1.0])).distance, 6)
    0.707107
    """
    import clarabel
    from scipy import sparse

    if tol is not None:
        warnings.warn(
            "project_onto_cone_sum(tol=...) is deprecated; use atol= "
            "(the old keyword goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        atol = tol
    b_all = np.hstack(blocks)
    d, n = b_all.shape
    # x = (y, s);  slacks: (s, B y - v) in SOC(d + 1), then y_i in Q_i
    top = sparse.hstack([sparse.csc_matrix((1, n)), sparse.csc_matrix(np.array([[-1.0]]))])
    mid = sparse.hstack([sparse.csc_matrix(-b_all), sparse.csc_matrix((d, 1))])
    low = sparse.hstack([-sparse.identity(n, format="csc"), sparse.csc_matrix((n, 1))])
    a = sparse.vstack([top, mid, low]).tocsc()
    rhs = np.concatenate([[0.0], -target, np.zeros(n)])
    sizes = [blk.shape[1] for blk in blocks]
    cones: list[object] = [clarabel.SecondOrderConeT(d + 1)]
    cones += [
        clarabel.NonnegativeConeT(1) if m == 1 else clarabel.SecondOrderConeT(m) for m in sizes
    ]
    q = np.zeros(n + 1)
    q[-1] = 1.0
    settings = {"tol_feas": atol, "tol_gap_abs": atol, "tol_gap_rel": atol}
    sol = solve_conic(sparse.csc_matrix((n + 1, n + 1)), q, a, rhs, cones, settings=settings)
    if sol.status is not Status.OPTIMAL:
        raise SolverError(
            f"Clarabel failed to project onto the friction cones: status {sol.stats.status}"
        )
    y = sol.x[:n].copy()
    offset = 0
    for m in sizes:  # interior-point answers sit a hair outside their cones
        block = y[offset : offset + m]
        block[0] = max(block[0], float(np.linalg.norm(block[1:])) if m > 1 else 0.0)
        offset += m
    r = b_all @ y - target
    u = -sol.z[1 : d + 1]
    norm_u = float(np.linalg.norm(u))
    u = u / norm_u if norm_u > 0.0 else u
    return ConeProjection(
        frozen_copy(y), frozen_copy(r), math.sqrt(float(r @ r)), frozen_copy(u + 0.0), sol.stats
    )
