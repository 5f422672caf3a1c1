"""The applied wrenches that produce a contact mode: force duals of mode wrench cones (8.9-8.10).

Mason 2001, sections 8.9-8.10. For a planar :class:`mechmanip.RigidBody` at
rest, the applied wrenches that produce a mode are ``D a - c`` with ``a`` one of
the mode's acceleration twists (``D`` the body's mass matrix about the origin,
:meth:`~mechmanip.RigidBody.mass_matrix`) and ``c`` a non-negative combination
of the mode's contact wrenches: a convex cone (:func:`mode_wrench_cone`), whose
force duals are the convex hull of the acceleration centres' duals and the
negated contact forces' duals (eq. 8.141, figure 8.9).

Membership in the cone (:meth:`ModeWrenchCone.membership`) is decided by
:func:`mechmanip.convex.cones.cone_contains` and carries a certificate either
way, re-checked before it is returned (:class:`ModeConeMembership`):
non-negative :attr:`~ModeConeMembership.multipliers` of the generators, or an
:attr:`~ModeConeMembership.escape_twist` on which every generator does
non-negative power and the wrench negative power (Farkas's lemma).

Examples
--------
>>> from mechmanip.body import RigidBody
>>> from mechmanip.contact import Contact
>>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1], mu=1.0)])
>>> mode_wrench_cone(body, "f").membership([0.5, -1.0, 0.0]).holds
True
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.geometry import perp
from mechmanip.lcp.mode_arrangement import (
    ContactModeArrangement,
    as_mode_body,
    check_mode,
    contact_mode_arrangement,
)
from mechmanip.planar import OrientedPoint, force_dual
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import MODE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = ["ModeConeMembership", "ModeWrenchCone", "mode_wrench_cone"]


@dataclass(frozen=True, slots=True, eq=False)
class ModeConeMembership(Decision, ArrayValue):
    """Whether an applied wrench is in a mode's wrench cone, with the proof either way.

    Attributes
    ----------
    status : Status
        ``HOLDS`` (in the cone: :attr:`holds`) or ``FAILS``.
    multipliers : numpy.ndarray, shape (k,)
        Non-negative weights ``x`` of the cone's generators (not normalised)
        with ``generators.T @ x = w`` when it holds (the nearest combination
        otherwise).
    escape_twist : numpy.ndarray, shape (3,) or None
        When it fails: a unit twist ``t`` with ``g . t >= 0`` for every
        generator ``g`` and ``w . t < 0``.
    residual : float
        ``|generators.T @ multipliers - w|``.
    stats : SolverStats
        As :func:`~mechmanip.convex.cones.cone_contains` reported it (``"nnls"``,
        or ``"highs"`` when its linear-programming fallback answered), with the
        seconds of the whole decision and its re-check (``"closed-form"`` for
        the cone ``{0}`` of a mode without generators).

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1])])
    >>> m = mode_wrench_cone(body, "s").membership([0.0, -1.0, 0.0])
    >>> m.status, m.escape_twist
    (<Status.FAILS: 'fails'>, array([0., 1., 0.]))
    """

    status: Status
    multipliers: FloatArray
    escape_twist: FloatArray | None
    residual: float
    stats: SolverStats


@dataclass(frozen=True, slots=True, eq=False)
class ModeWrenchCone(ArrayValue):
    """The applied wrenches that start a body at rest in a given contact mode (figure 8.9).

    Attributes
    ----------
    mode : str
    dynamic : numpy.ndarray, shape (a, 3)
        Dynamic loads ``D a`` of the mode's acceleration rays (unit twists).
    contact : numpy.ndarray, shape (c, 3)
        Negated contact wrenches ``-c_i`` of the mode (friction-cone edges).
    generators : numpy.ndarray, shape (a + c, 3)
        Both, stacked: the cone they generate is the closure of the set of
        applied wrenches producing the mode (eq. 8.139). Moments about the
        world origin.
    com : numpy.ndarray, shape (2,)
        The body's centre of mass, the origin of :attr:`force_duals`.
    radius_of_gyration : float
        The book's unit of length in figure 8.9.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1])])
    >>> cone = mode_wrench_cone(body, "s")
    >>> cone.contains([0.0, 1.0, 0.0]), cone.contains([0.0, -1.0, 0.0])
    (True, False)
    """

    mode: str
    dynamic: FloatArray
    contact: FloatArray
    generators: FloatArray
    com: FloatArray
    radius_of_gyration: float

    def about_com(self) -> FloatArray:
        """:attr:`generators` with their moments taken about the centre of mass.

        Examples
        --------
        >>> from mechmanip.body import RigidBody
        >>> from mechmanip.contact import Contact
        >>> body = RigidBody(1.0, 1.0, com=[1, 0], contacts=[Contact([0, 0], [0, 1])])
        >>> mode_wrench_cone(body, "f").about_com()[-1]  # the negated normal force
        array([ 0., -1.,  1.])
        """
        g, c = self.generators, self.com
        return np.column_stack((g[:, :2], g[:, 2] - (c[0] * g[:, 1] - c[1] * g[:, 0]))) + 0.0

    @property
    def force_duals(self) -> tuple[OrientedPoint, ...]:
        """Force duals (eq. 5.42) of the generators about the centre of mass, in units of the
        radius of gyration ``rho``: then the dual of a dynamic load is its acceleration
        centre (eq. 8.140), and the convex hull of the duals is eq. 8.141 (figure 8.9)."""
        rho = self.radius_of_gyration
        return tuple(force_dual(g * [1.0, 1.0, 1.0 / rho]) for g in self.about_com())

    def _unit_generators(self) -> tuple[FloatArray, FloatArray]:
        norms = np.linalg.norm(self.generators, axis=1)
        return self.generators / norms[:, None], norms

    @staticmethod
    def _tolerance(w: FloatArray, atol: float) -> float:
        return 1e3 * atol * max(1.0, float(np.linalg.norm(w)))

    def membership(self, wrench: ArrayLike, *, atol: float = MODE_ATOL) -> ModeConeMembership:
        """Whether ``wrench`` is in the (closed) cone, with a certificate either way.

        Decided by :func:`mechmanip.convex.cones.cone_contains` on the unit
        generators, at the residual tolerance ``1e3 * atol * max(1, |w|)``. Inside,
        the certificate is non-negative :attr:`~ModeConeMembership.multipliers`
        ``x`` of :attr:`generators` (not normalised) with ``generators.T @ x = w``;
        outside, it is a unit :attr:`~ModeConeMembership.escape_twist` ``t`` with
        ``g . t >= 0`` for every generator and ``t . w < 0`` (Farkas's lemma).
        The certificate is re-checked by :meth:`check_membership` before it is
        returned.

        Parameters
        ----------
        wrench : array_like, shape (3,)
            Applied wrench ``(fx, fy, n)``, moment about the world origin.
        atol : float
            Relative tolerance (as for :meth:`contains`).

        Returns
        -------
        ModeConeMembership

        Raises
        ------
        CertificateError
            If the certificate fails its re-check (a solver failure, never an answer).

        Examples
        --------
        >>> from mechmanip.body import RigidBody
        >>> from mechmanip.contact import Contact
        >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1], mu=1.0)])
        >>> cone = mode_wrench_cone(body, "f")  # the negated friction cone
        >>> inside = cone.membership([0.5, -1.0, 0.0])
        >>> inside.holds, bool(inside.multipliers.min() >= 0.0)
        (True, True)
        >>> outside = cone.membership([0.0, 1.0, 0.0])
        >>> outside.holds, bool(outside.escape_twist @ [0.0, 1.0, 0.0] < 0)
        (False, True)
        """
        from mechmanip.convex import cones

        start = time.perf_counter()
        w = as_vector(wrench, 3, name="wrench")
        tol = self._tolerance(w, atol)
        if self.generators.shape[0] == 0:  # the cone {0}
            size = float(np.linalg.norm(w))
            escape = None if size <= tol else frozen_copy(-w / size + 0.0)
            status = Status.HOLDS if escape is None else Status.FAILS
            x, res, used = frozen_copy(np.zeros(0)), size, SolverStats("closed-form", "{0}")
        else:
            unit, norms = self._unit_generators()
            # unit generators: cone_contains's tolerance atol * max(1, |w|) is then ``tol``
            found = cones.cone_contains(unit, w, atol=1e3 * atol)
            x = frozen_copy(np.maximum(found.multipliers, 0.0) / norms + 0.0)
            res = float(np.linalg.norm(self.generators.T @ x - w))
            y = found.separating_vector
            escape = None if y is None else frozen_copy(np.asarray(y, dtype=np.float64) + 0.0)
            status, used = (Status.HOLDS if found.holds else Status.FAILS), found.stats
        stats = dataclasses.replace(used, seconds=time.perf_counter() - start)
        result = ModeConeMembership(status, x, escape, res, stats)
        if not self.check_membership(w, result, atol=atol):
            raise CertificateError(
                f"mode {self.mode!r}: the wrench-cone membership certificate fails its re-check"
            )
        return result

    def check_membership(
        self, wrench: ArrayLike, membership: ModeConeMembership, *, atol: float = MODE_ATOL
    ) -> bool:
        """Re-check a membership certificate of ``wrench`` in NumPy.

        With ``tol = 1e3 * atol * max(1, |w|)`` and the generators ``g_i`` scaled to
        unit length: a claim of membership needs multipliers ``x >= 0`` (one per
        generator) with ``|generators.T @ x - w| <= 10 tol`` (the slack of
        :func:`~mechmanip.convex.cones.cone_contains`'s linear-programming fallback);
        a claim of non-membership needs a non-zero finite escape twist ``t``
        whose unit direction has ``g_i . t >= -sqrt(3) tol`` and ``t . w < 0``.

        Parameters
        ----------
        wrench : array_like, shape (3,)
        membership : ModeConeMembership
            A certificate, e.g. from :meth:`membership`.
        atol : float

        Returns
        -------
        bool
            Whether the certificate proves its claim.

        Examples
        --------
        >>> import dataclasses
        >>> from mechmanip.body import RigidBody
        >>> from mechmanip.contact import Contact
        >>> from mechmanip.results import Status
        >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1], mu=1.0)])
        >>> cone = mode_wrench_cone(body, "f")
        >>> m = cone.membership([0.0, 1.0, 0.0])
        >>> cone.check_membership([0.0, 1.0, 0.0], m)
        True
        >>> cone.check_membership([0.0, 1.0, 0.0], dataclasses.replace(m, status=Status.HOLDS))
        False
        """
        w = as_vector(wrench, 3, name="wrench")
        tol = self._tolerance(w, atol)
        k = self.generators.shape[0]
        if membership.status is Status.HOLDS:
            x = np.asarray(membership.multipliers, dtype=np.float64)
            if x.shape != (k,) or not np.all(np.isfinite(x)) or (k and float(x.min()) < 0.0):
                return False
            fit = self.generators.T @ x if k else np.zeros(3)
            return bool(float(np.linalg.norm(fit - w)) <= 10.0 * tol)
        if membership.status is not Status.FAILS or membership.escape_twist is None:
            return False
        t = np.asarray(membership.escape_twist, dtype=np.float64)
        if t.shape != (3,) or not np.all(np.isfinite(t)) or not np.any(t):
            return False
        t = t / float(np.linalg.norm(t))
        if k and float((self._unit_generators()[0] @ t).min()) < -math.sqrt(3.0) * tol:
            return False
        return bool(float(t @ w) < 0.0)

    def contains(self, wrench: ArrayLike, *, atol: float = MODE_ATOL) -> bool:
        """Whether ``wrench`` is a non-negative combination of the generators (closure).

        The decision of :meth:`membership`, whose certificate has been re-checked.

        Examples
        --------
        >>> from mechmanip.body import RigidBody
        >>> from mechmanip.contact import Contact
        >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1], mu=1.0)])
        >>> mode_wrench_cone(body, "f").contains([0.5, -1.0, 0.0])
        True
        """
        return self.membership(wrench, atol=atol).holds


def mode_wrench_cone(
    body: RigidBody,
    mode: str,
    *,
    arrangement: ContactModeArrangement | None = None,
    atol: float = MODE_ATOL,
) -> ModeWrenchCone:
    """The cone of applied wrenches that produce ``mode`` for the body at rest (8.9-8.10).

    Newton's law ``D a = w + c`` (eq. 8.136, ``D`` =
    :meth:`mechmanip.RigidBody.mass_matrix`) with ``a`` in the mode's set of
    acceleration twists (the union of its cells in
    :func:`~mechmanip.lcp.mode_arrangement.contact_mode_arrangement`, a convex
    cone) and ``c`` in the cone of the mode's contact wrenches gives ``w = D a -
    c``: the cone generated by the dynamic loads of the acceleration rays and
    the negated contact wrenches (eq. 8.139). Its force duals' convex hull is
    the book's construction (eq. 8.141, figure 8.9); the mode of rest ``ff...f``
    has no acceleration and gives the negated contact cone (statics).

    Parameters
    ----------
    body : RigidBody
        Planar, with its contacts (world frame).
    mode : str
    arrangement : ContactModeArrangement, optional
        The body's :func:`~mechmanip.lcp.mode_arrangement.contact_mode_arrangement`,
        if already computed.
    atol : float

    Returns
    -------
    ModeWrenchCone

    Raises
    ------
    ValidationError
        For a malformed mode, or a mode that is not kinematically feasible.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> body = RigidBody(1.0, 1.0, contacts=[Contact([0, -1], [0, 1])])
    >>> cone = mode_wrench_cone(body, "s")
    >>> cone.contact.shape, bool(cone.dynamic.shape[0] > 0)
    ((0, 3), True)
    """
    mode = check_mode(as_mode_body(body), mode)
    d = body.mass_matrix()
    if arrangement is None:
        arrangement = contact_mode_arrangement(body.contacts, atol=atol)
    elif arrangement.contacts != body.contacts:
        raise ValidationError("Expected the arrangement of the body's own contacts")
    cells = arrangement.cells_of(mode)
    if not cells and set(mode) != {"f"}:
        raise ValidationError(f"Expected a kinematically feasible mode, got {mode!r}")
    # the mode of rest adds the zero acceleration, which generates nothing
    rays = (
        np.unique(np.vstack([c.rays for c in cells]).round(12), axis=0)
        if cells
        else np.zeros((0, 3))
    )
    dyn = rays @ d.T
    neg: list[FloatArray] = []
    for ct, letter in zip(body.contacts, mode, strict=True):
        n, tr = ct.normal, -perp(ct.normal)
        if letter in "lr":
            neg.append(-ct.force_wrench(n + (ct.mu if letter == "l" else -ct.mu) * tr))
        elif letter == "f":
            neg.extend(-g for g in ct.wrench_generators())
    con = np.array(neg).reshape(len(neg), 3)
    return ModeWrenchCone(
        mode,
        frozen_copy(dyn + 0.0),
        frozen_copy(con + 0.0),
        frozen_copy(np.vstack((dyn, con)) + 0.0),
        body.com,
        body.radius_of_gyration,
    )
