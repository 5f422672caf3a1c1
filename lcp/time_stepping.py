"""One velocity-level time step: the Stewart-Trinkle LCP and Anitescu's convex relaxations.

Given the generalised mass matrix ``M``, the free-flight velocity
``v* = v + h M^-1 f`` and the active contacts
(:class:`~mechmanip.lcp.contact_detection.ActiveContacts`), the step finds the
contact impulses and the velocity ``v+`` at the end of the step:

``"stewart-trinkle"`` (:func:`stewart_trinkle_step`)
    the LCP in normal impulses ``c_n``, pyramid friction impulses ``beta``
    and sliding speeds ``lambda`` (Stewart and Trinkle 1996)::

        0 <= c_n    _|_  J_n v+ + phi/h          >= 0
        0 <= beta   _|_  J_d v+ + E lambda       >= 0
        0 <= lambda _|_  mu c_n - E^T beta       >= 0

    with ``v+ = v* + M^-1 (J_n^T c_n + J_d^T beta)``, solved by
    :func:`mechmanip.lcp.complementarity.lemke`;
``"anitescu-qp"`` (:func:`anitescu_step`)
    Anitescu's convex relaxation with pyramid friction:
    ``min 1/2 v^T M v - v^T M v*`` subject to ``(J_n + mu D_j) v + phi/h >= 0``
    for every pyramid edge ``j``, solved by Clarabel
    (:func:`mechmanip.solvers.solve_conic`);
``"anitescu-socp"``
    the same with exact cones, ``||mu J_t v|| <= J_n v + phi/h``.

Examples
--------
A unit point mass on the floor under gravity for one step of 0.01 s: the floor
takes the impulse ``m g h``.

>>> import numpy as np
>>> from mechmanip.lcp.contact_detection import halfspace_contacts
>>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
>>> floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
>>> v_star = np.array([0.0, -0.0981, 0.0])
>>> contacts = halfspace_contacts([np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor],
...     [contact_frame(floor.normal, 2)], np.zeros(3), v_star, h=0.01, activation=1e-3,
...     impact_speed=1e-3)
>>> step = stewart_trinkle_step(np.eye(3), v_star, contacts)
>>> round(float(step.normal_impulses[0]), 6), step.velocity.round(12) + 0.0
(0.0981, array([0., 0., 0.]))
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.errors import SolverError
from mechmanip.lcp.complementarity import lemke
from mechmanip.lcp.contact_detection import ActiveContacts
from mechmanip.results import SolverStats, Status
from mechmanip.solvers import solve_conic
from mechmanip.typing import FloatArray

__all__ = ["Method", "StepImpulses", "anitescu_step", "stewart_trinkle_step"]


class Method(enum.Enum):
    """Time-stepping formulation."""

    STEWART_TRINKLE = "stewart-trinkle"
    ANITESCU_QP = "anitescu-qp"
    ANITESCU_SOCP = "anitescu-socp"


@dataclass(frozen=True, slots=True, eq=False)
class StepImpulses(ArrayValue):
    """The answer of one step's contact problem.

    Attributes
    ----------
    velocity : numpy.ndarray, shape (N,)
        ``v+``, the velocity at the end of the step.
    normal_impulses : numpy.ndarray, shape (c,)
    friction_impulses : numpy.ndarray, shape (c, d - 1)
        In each contact's tangent basis.
    stats : SolverStats
        Lemke's or Clarabel's statistics (Clarabel's own status word, and
        ``inaccurate`` for its reduced-accuracy answers).

    Examples
    --------
    >>> StepImpulses(np.zeros(3), np.zeros(0), np.zeros((0, 1)),
    ...              SolverStats("lemke", "solved")).stats.solver
    'lemke'
    """

    velocity: FloatArray
    normal_impulses: FloatArray
    friction_impulses: FloatArray
    stats: SolverStats

    def __post_init__(self) -> None:
        self._freeze_arrays()


def stewart_trinkle_step(
    minv: FloatArray, v_star: FloatArray, contacts: ActiveContacts
) -> StepImpulses:
    """The Stewart-Trinkle LCP in ``(c_n, beta, lambda)``, solved by Lemke's method.

    Parameters
    ----------
    minv : numpy.ndarray, shape (N, N)
        Inverse generalised mass matrix (zero blocks for fixed bodies).
    v_star : numpy.ndarray, shape (N,)
        Free-flight velocity at the end of the step.
    contacts : ActiveContacts

    Returns
    -------
    StepImpulses

    Raises
    ------
    SolverError
        When Lemke's method ends without a solution (a ray or the pivot limit).

    Examples
    --------
    See the module docstring (a point mass resting on the floor).

    >>> from mechmanip.lcp.contact_detection import ActiveContacts
    >>> none = ActiveContacts.concatenate([], 2, 3)
    >>> stewart_trinkle_step(np.eye(3), np.ones(3), none).velocity
    array([1., 1., 1.])
    """
    nc = contacts.count
    if nc == 0:
        empty = np.zeros((0, contacts.basis.shape[1]))
        return StepImpulses(v_star.copy(), np.zeros(0), empty, SolverStats("none", "no contacts"))
    k = contacts.jd.shape[1]
    jn = contacts.jn
    jd = contacts.jd.reshape(nc * k, -1)
    a = np.vstack((jn, jd))
    w = a @ minv @ a.T
    size = nc + nc * k + nc
    m = np.zeros((size, size))
    m[: nc + nc * k, : nc + nc * k] = w
    e = np.repeat(np.eye(nc), k, axis=0)  # (nc k, nc): contact of each pyramid edge
    m[nc : nc + nc * k, nc + nc * k :] = e
    m[nc + nc * k :, :nc] = np.diag(contacts.mu)
    m[nc + nc * k :, nc : nc + nc * k] = -e.T
    q = np.concatenate((jn @ v_star + contacts.target, jd @ v_star, np.zeros(nc)))
    sol = lemke(m, q)
    if sol.status is not Status.SOLVED:
        raise SolverError(
            f"Stewart-Trinkle step: Lemke ended with {sol.status.value} ({sol.stats.status})"
        )
    cn = np.array(sol.z[:nc])
    beta = np.array(sol.z[nc : nc + nc * k]).reshape(nc, k)
    new_v = v_star + minv @ (jn.T @ cn + jd.T @ beta.reshape(-1))
    ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, beta)
    return StepImpulses(new_v, cn, ft, sol.stats)


def anitescu_step(
    mass: FloatArray,
    v_star: FloatArray,
    contacts: ActiveContacts,
    *,
    held: np.ndarray | None = None,
    exact_cones: bool = False,
) -> StepImpulses:
    """Anitescu's relaxation as a QP (pyramids) or SOCP (exact cones), solved by Clarabel.

    Parameters
    ----------
    mass : numpy.ndarray, shape (N, N)
        Generalised mass matrix.
    v_star : numpy.ndarray, shape (N,)
    contacts : ActiveContacts
    held : numpy.ndarray of int, optional
        Velocity entries held at zero (fixed bodies), posed as equality rows.
    exact_cones : bool
        Second-order cones ``||mu J_t v|| <= J_n v + phi/h`` instead of one
        inequality per pyramid edge.

    Returns
    -------
    StepImpulses
        Clarabel's statistics (``inaccurate`` when it answered ``AlmostSolved``).

    Raises
    ------
    SolverError
        When Clarabel does not answer ``Solved`` or ``AlmostSolved``.

    Examples
    --------
    >>> from mechmanip.lcp.contact_detection import halfspace_contacts
    >>> from mechmanip.lcp.contact_geometry import HalfSpace, contact_frame
    >>> floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    >>> v_star = np.array([0.0, -0.0981, 0.0])
    >>> contacts = halfspace_contacts([np.zeros((1, 2))], np.zeros((1, 1, 1)), [0.0], [floor],
    ...     [contact_frame(floor.normal, 2)], np.zeros(3), v_star, h=0.01, activation=1e-3,
    ...     impact_speed=1e-3)
    >>> step = anitescu_step(np.eye(3), v_star, contacts, exact_cones=True)
    >>> round(float(step.normal_impulses[0]), 6), step.stats.solver
    (0.0981, 'clarabel')
    """
    import clarabel
    from scipy import sparse

    nc, k = contacts.count, contacts.jd.shape[1]
    mu = contacts.mu
    cones: list[object]
    if not exact_cones:
        # (J_n + mu J_dj) v + phi/h >= 0 for every pyramid edge j
        g = (contacts.jn[:, None, :] + mu[:, None, None] * contacts.jd).reshape(nc * k, -1)
        b = np.repeat(contacts.target, k)
        cones = [clarabel.NonnegativeConeT(g.shape[0])]
    else:
        # (J_n v + phi/h, mu J_t v) in the second-order cone
        m = contacts.jt.shape[1]
        g = np.concatenate((contacts.jn[:, None, :], mu[:, None, None] * contacts.jt), axis=1)
        g = g.reshape(nc * (1 + m), -1)
        b = np.column_stack((contacts.target, np.zeros((nc, m)))).reshape(-1)
        cones = [clarabel.SecondOrderConeT(1 + m) for _ in range(nc)]
    held = np.zeros(0, dtype=np.int64) if held is None else np.asarray(held, dtype=np.int64)
    if held.size:  # fixed bodies: v = 0 on their entries, as equality rows first
        eye = np.eye(g.shape[1])[held]
        g = np.vstack((-eye, g))
        b = np.concatenate((np.zeros(held.size), b))
        cones = [clarabel.ZeroConeT(held.size), *cones]
    sol = solve_conic(
        sparse.triu(sparse.csc_matrix(mass)).tocsc(), -mass @ v_star, sparse.csc_matrix(-g),
        b, cones,
    )  # fmt: skip
    if sol.status is not Status.OPTIMAL:
        raise SolverError(f"Anitescu step: Clarabel ended with {sol.stats.status}")
    new_v = sol.x.copy()
    new_v[held] = 0.0  # exactly, not to the solver's tolerance
    z = sol.z[held.size :]  # impulses of the contact rows
    if not exact_cones:
        zc = z.reshape(nc, k)
        cn = zc.sum(axis=1)
        ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, mu[:, None] * zc)
    else:
        zc = z.reshape(nc, -1)
        cn = zc[:, 0].copy()
        ft = mu[:, None] * zc[:, 1:]
    return StepImpulses(new_v, cn, ft, sol.stats)
