"""The cone of first-order feasible twists of a body with unilateral contacts (Mason 2001, 5.4).

Section 5.4 applies the duality of section 5.2 in twist space: the
first-order feasible twists of a body with unilateral frictionless contacts
are the twists that do non-negative power with every contact normal wrench
(eq. 5.39), the supplementary cone of the contact wrench cone (with the
twist-wrench pairing given by power). The cone is described in the
conventions of :mod:`mechmanip.convex.duality` (extreme rays, then ``±``
pairs spanning the lineality space).

Examples
--------
>>> from mechmanip import Contact
>>> from mechmanip.convex.twist_cones import twist_cone
>>> cone = twist_cone([Contact.frictionless([0.0, 0.0], [0.0, 1.0])])
>>> cone.edge_count, cone.dimension, cone.immobilized
(1, 3, False)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts
from mechmanip.convex.cone_duality import cone_edges, cone_faces
from mechmanip.convex.polyhedral import PolyhedralCone
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.tolerances import CERTIFICATE_ATOL
from mechmanip.typing import FloatArray
from mechmanip.validation import as_positive, frozen_copy

__all__ = ["TwistCone", "twist_cone"]


def _freeze_rows(obj: object, names: Sequence[str]) -> None:
    for name in names:
        value = np.asarray(getattr(obj, name), dtype=np.float64)
        if value.ndim != 2:
            raise ShapeError(f"Expected {name} as a 2-d array of rows, got shape {value.shape}")
        object.__setattr__(obj, name, frozen_copy(value))


@dataclass(frozen=True, slots=True, eq=False)
class TwistCone(ArrayValue):
    """The cone of first-order feasible twists of a body with unilateral contacts (section 5.4).

    ``T = {t : w_i * t >= 0 for every contact normal wrench w_i}`` (eq. 5.39),
    where ``*`` is the power of a wrench on a twist: the dot product for planar
    twists ``(vx, vy, omega)`` and wrenches ``(fx, fy, n)``; ``f . v0 + n0 . omega``
    for spatial twists ``(omega, v0)`` and wrenches ``(f, n0)`` (eq. 5.22).

    Attributes
    ----------
    planar : bool
        Planar (3-d twist space) or spatial (6-d).
    wrenches : numpy.ndarray, shape (n, 3) or (n, 6)
        The normal wrench of each contact, in contact order: a unit force along
        the normal, i.e. the contact screw ``(n, p x n)`` (eq. 3.150, 5.33).
    generators : numpy.ndarray, shape (p, 3) or (p, 6)
        Twists with ``T = pos(generators)``: first ``edge_count`` extreme
        rays, then a pair ``b, -b`` per basis twist of the lineality space (as
        in :class:`ConeEdges`). Empty when the body is immobilized.
    edge_count : int
        Number of extreme rays at the start of ``generators``.
    lineality : numpy.ndarray, shape (l, 3) or (l, 6)
        Canonical orthonormal basis (in twist coordinates) of the twists
        reciprocal to every contact wrench: the motions that neither break
        nor press any contact.
    face_wrenches : numpy.ndarray, shape (q, 3) or (q, 6)
        Wrenches ``u`` with ``T = {t : u * t >= 0}``, the faces of ``T`` without
        redundancy, in the form of :class:`ConeFaces` (``facet_count`` facets,
        then ``±`` pairs closing the complement of ``lin(T)``), with the face
        covectors turned back into wrench coordinates.
    facet_count : int
        Number of proper facets at the start of ``face_wrenches``.

    Examples
    --------
    One frictionless contact pushing up at the origin of the plane: the body may
    lift off, slide and spin:

    >>> from mechmanip import Contact
    >>> cone = twist_cone([Contact.frictionless([0.0, 0.0], [0.0, 1.0])])
    >>> cone.generators
    array([[ 0.,  1.,  0.],
           [ 1.,  0.,  0.],
           [-1.,  0.,  0.],
           [ 0.,  0.,  1.],
           [ 0.,  0., -1.]])
    >>> cone.edge_count, cone.dimension, cone.immobilized
    (1, 3, False)
    """

    planar: bool
    wrenches: FloatArray
    generators: FloatArray
    edge_count: int
    lineality: FloatArray
    face_wrenches: FloatArray
    facet_count: int

    def __post_init__(self) -> None:
        _freeze_rows(self, ("wrenches", "generators", "lineality", "face_wrenches"))

    @property
    def dimension(self) -> int:
        """Dimension of the cone of feasible twists (0 when immobilized)."""
        ambient = 3 if self.planar else 6
        return ambient - (int(self.face_wrenches.shape[0]) - self.facet_count) // 2

    @property
    def immobilized(self) -> bool:
        """Whether only the zero twist is feasible: first-order form closure (def. 7.3)."""
        return int(self.generators.shape[0]) == 0

    @property
    def full(self) -> bool:
        """Whether every twist is feasible (no contact constrains the body)."""
        return int(self.lineality.shape[0]) == (3 if self.planar else 6)

    @property
    def cone(self) -> PolyhedralCone:
        """The feasible twists as a cone value: generators and face normals, in twist coordinates.

        The face normals are :attr:`face_wrenches` turned into covectors of
        twists (``normals @ t`` is the power of each face wrench on ``t``).

        Examples
        --------
        >>> from mechmanip import Contact
        >>> t = twist_cone([Contact.frictionless([0.0, 0.0], [0.0, 1.0])]).cone
        >>> t.normals
        array([[0., 1., 0.]])
        """
        return PolyhedralCone(self.generators, _covectors(self.face_wrenches, self.planar))


def _covectors(rows: FloatArray, planar: bool) -> FloatArray:
    """Rows ``a`` with ``a . t`` = power of the wrench rows on a twist ``t`` (and back)."""
    if planar:
        return rows.copy()
    return np.hstack((rows[:, 3:], rows[:, :3]))


def twist_cone(
    contacts: Sequence[Contact],
    *,
    planar: bool | None = None,
    atol: float = CERTIFICATE_ATOL,
) -> TwistCone:
    """The cone of first-order feasible twists for unilateral contacts (section 5.4, eq. 5.39).

    ``T = ∩ half(w_i) = {t : w_i * t >= 0}``, where ``w_i`` is the normal wrench
    (the contact screw) of contact ``i`` and ``*`` the power pairing:
    planar twists ``(vx, vy, omega)`` with planar wrenches ``(fx, fy, n)`` by
    the dot product; spatial twists ``(omega, v0)`` with wrenches ``(f, n0)``
    as ``f . v0 + n0 . omega`` (eq. 5.22). ``T`` is the supplementary cone of
    the wrench cone ``pos({w_i})`` with this pairing. Only the contact normals
    matter: friction does not change which motions are kinematically feasible
    to first order, so frictional contacts count by their normals.

    Parameters
    ----------
    contacts : sequence of Contact
        All planar or all spatial; may be empty when ``planar`` is given.
    planar : bool, optional
        Twist space for an empty contact list; if given with contacts it must
        agree with them.
    atol : float
        As in :func:`cone_faces`, applied to the unit-scaled covectors of the
        contact wrenches (in the units of the contact points).

    Returns
    -------
    TwistCone

    Raises
    ------
    ValidationError
        For a mixture of planar and spatial contacts, a non-contact item, an
        empty list without ``planar``, or ``planar`` contradicting the contacts.
    SolverError
        As in :func:`cone_faces`.

    References
    ----------
    Mason 2001, section 5.4, eq. 5.39; section 3.3 (contact screws, def. 3.3).

    Examples
    --------
    The square of figure 5.8 with four frictionless fingers is immobilized:

    >>> from mechmanip import Contact
    >>> fingers = [Contact.frictionless([-1, -1], [0, 1]), Contact.frictionless([-1, -1], [1, 0]),
    ...            Contact.frictionless([1, 1], [0, -1]), Contact.frictionless([1, 1], [-1, 0])]
    >>> twist_cone(fingers).immobilized
    True

    A block resting on two corners may only lift, tip about a corner, or slide:

    >>> import numpy as np
    >>> block = [Contact.frictionless([-1, 0], [0, 1]), Contact.frictionless([1, 0], [0, 1])]
    >>> cone = twist_cone(block)
    >>> np.round(cone.generators * np.sqrt(2), 12) + 0.0
    array([[ 0.        ,  1.        ,  1.        ],
           [ 0.        ,  1.        , -1.        ],
           [ 1.41421356,  0.        ,  0.        ],
           [-1.41421356,  0.        ,  0.        ]])
    """
    items = list(contacts)
    if items:
        items = validate_contacts(items)
        is_planar = items[0].is_planar
        if planar is not None and bool(planar) != is_planar:
            kind = "planar" if is_planar else "spatial"
            raise ValidationError(f"Expected planar={is_planar} for {kind} contacts, got {planar}")
    elif planar is None:
        raise ValidationError(
            "Expected planar=True or planar=False to fix the twist space of an empty contact list"
        )
    else:
        is_planar = bool(planar)
    atol = as_positive(atol, name="atol")
    d = 3 if is_planar else 6
    wrenches = np.array([c.normal_wrench() for c in items], dtype=np.float64).reshape(-1, d)
    cone = cone_edges(_covectors(wrenches, is_planar), atol=atol)
    faces = cone_faces(cone.edges, atol=atol)
    return TwistCone(
        is_planar,
        wrenches,
        cone.edges,
        cone.edge_count,
        cone.lineality,
        _covectors(faces.normals, is_planar),
        faces.facet_count,
    )
