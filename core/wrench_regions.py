"""Reuleaux's method, moment labeling and the force dual (Mason 2001, sections 2.5, 5.6-5.8, 6.4).

The three graphical methods of the table of section 5.9, each the drawing of a
cone of the oriented plane (:class:`~mechmanip.cone_regions.ConeRegion`):

* **Reuleaux** (sections 2.5, 5.6): the centres of the first-order feasible
  twists ``T = {t : w_i . t >= 0}`` of unilateral contacts with normal
  wrenches ``w_i``; in triples ``{h : d_i . h >= 0}``, ``d_i = dual(w_i)``.
* **Moment labeling** (section 5.7): the same construction for any wrenches
  (contact normals or friction-cone edges): the projection of the cone
  supplementary to the wrench cone ``W = pos({w_i})``. A wrench is in ``W``
  exactly when its moment is non-negative about every ``+`` point and
  non-positive about every ``-`` point of the labeling, that is when its line
  of action has the ``+`` region on its left and the ``-`` region on its
  right (figure 5.14).
* **Force dual** (section 5.8): the projection of ``W`` itself through the
  dual map, the hull of the duals of the generators; it covers the oriented
  plane exactly when ``W`` is all of wrench space (force closure).

Examples
--------
Two antiparallel frictionless fingers on a square (figure 2.19a): the body can
only turn clockwise about centres in the strip between the normals.

>>> from mechmanip import Contact
>>> from mechmanip.wrench_regions import reuleaux
>>> fingers = [Contact([-0.5, -1.0], [0.0, 1.0]), Contact([0.5, 1.0], [0.0, -1.0])]
>>> region = reuleaux(fingers, box=(-2, 2, -2, 2))
>>> region.label([0.0, 0.0]), region.label([1.0, 0.0])
('-', '')
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from mechmanip.cone_regions import (
    BOTH,
    MINUS,
    PLUS,
    ConeRegion,
    RegionKind,
    cone_region,
    triple_cone,
    viewing_box,
)
from mechmanip.contact import Contact, validate_contacts
from mechmanip.errors import ValidationError
from mechmanip.planar_twists import duals_of_wrenches
from mechmanip.tolerances import CONE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_positive, as_vector

__all__ = [
    "force_dual_hull",
    "friction_cone_segment",
    "moment_label",
    "moment_labeling",
    "reuleaux",
]


def _wrench_rows(wrenches: Any, name: str) -> FloatArray:
    """Contacts (their wrench generators: friction edges or normals) or wrench rows."""
    if isinstance(wrenches, Contact):
        wrenches = [wrenches]
    if isinstance(wrenches, (list, tuple)) and wrenches and isinstance(wrenches[0], Contact):
        items = validate_contacts(list(wrenches))
        if not items[0].is_planar:
            raise ValidationError("Expected planar contacts (2-d points), got spatial contacts")
        return np.vstack([c.wrench_generators() for c in items])
    a = as_finite_array(wrenches, name=name)
    if a.size == 0:
        return np.zeros((0, 3))
    return as_finite_array(a, name=name, shape=(None, 3))


def _normal_rows(contacts: Sequence[Contact]) -> FloatArray:
    items = validate_contacts(list(contacts))
    if not items[0].is_planar:
        raise ValidationError("Expected planar contacts (2-d points), got spatial contacts")
    return np.array([c.normal_wrench() for c in items], dtype=np.float64)


def _contact_points(contacts: Any) -> FloatArray | None:
    if isinstance(contacts, Contact):
        return np.array([contacts.point])
    if isinstance(contacts, (list, tuple)) and contacts and isinstance(contacts[0], Contact):
        return np.array([c.point for c in contacts if isinstance(c, Contact)])
    return None


def moment_label(wrench: ArrayLike, xy: ArrayLike, *, atol: float = CONE_ATOL) -> str:
    """The moment label of the point ``(x, y)`` for one wrench: ``'+'``, ``'-'`` or ``'+/-'``.

    The sign of the wrench's moment about the point: ``'+'`` left of the line
    of action, ``'-'`` right of it, ``'+/-'`` on it (section 5.7). For the
    normal wrench of a unilateral contact it is Reuleaux's label (figure
    2.18): the rotations about the point that do not push into the contact.

    Parameters
    ----------
    wrench : array_like of shape (3,)
    xy : array_like of shape (2,)
    atol : float
        The point is on the line when ``|moment| <= atol * |wrench|``.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> w = Contact([0.0, 0.0], [0.0, 1.0]).normal_wrench()  # pushing up at the origin
    >>> moment_label(w, [-1, 0]), moment_label(w, [1, 0]), moment_label(w, [0, 3])
    ('+', '-', '+/-')
    """
    w = as_vector(wrench, 3, name="planar wrench (fx, fy, n)")
    p = as_vector(xy, 2, name="point (x, y)")
    if not np.any(w):
        raise ValidationError("Expected a non-zero planar wrench, got (0, 0, 0): it labels nothing")
    m = float(-w[1] * p[0] + w[0] * p[1] + w[2])
    if abs(m) <= atol * float(np.linalg.norm(w)):
        return BOTH
    return PLUS if m > 0 else MINUS


def reuleaux(
    contacts: Sequence[Contact], *, box: ArrayLike | None = None, atol: float = CONE_ATOL
) -> ConeRegion:
    """Reuleaux's method: the signed rotation centres allowed by unilateral contacts.

    Each contact normal labels the plane: centres to its left admit only
    positive rotations, to its right only negative ones, and on it both
    (figure 2.18); the consistently labelled points remain (figure 2.19).
    Exactly, the region is the central projection of the cone of first-order
    feasible twists ``T = {t : w_i . t >= 0}`` (eq. 5.39, section 5.6) through
    the instantaneous-centre map, including centres at infinity
    (translations). Friction does not change the kinematics: only the normals
    are used.

    Parameters
    ----------
    contacts : sequence of Contact
        Planar contacts.
    box : array_like of shape (4,), optional
        Viewing box ``(xmin, xmax, ymin, ymax)``; default around the contacts.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``REULEAUX``; empty when the contacts immobilise the body to
        first order (form closure).

    Raises
    ------
    ValidationError
        For an empty, spatial or mixed contact list.

    References
    ----------
    Mason 2001, sections 2.5 and 5.6, figures 2.18-2.19.

    Examples
    --------
    Three fingers on a triangle (figure 2.19b) leave a triangle of centres:

    >>> from mechmanip import Contact
    >>> fingers = [Contact([0.0, 0.0], [0.0, 1.0]),
    ...            Contact.from_direction([1.5, 0.866], [-0.866, -0.5]),
    ...            Contact.from_direction([-0.5, 0.866], [0.866, -0.5])]
    >>> r = reuleaux(fingers)
    >>> len(r.positive), len(r.negative), r.is_empty
    (0, 3, False)
    """
    tol = as_positive(atol, name="atol")
    w = _normal_rows(contacts)
    d = duals_of_wrenches(w)
    cone = triple_cone(d, tol).dual()
    return cone_region(RegionKind.REULEAUX, cone, viewing_box(box, _contact_points(contacts)), tol)


def moment_labeling(
    wrenches: Sequence[Contact] | ArrayLike,
    *,
    box: ArrayLike | None = None,
    atol: float = CONE_ATOL,
) -> ConeRegion:
    """Moment labeling: the labeled regions that represent the cone of possible resultants.

    Each wrench labels the plane by the sign of its moment (``+`` left of its
    line of action, ``-`` right); the consistently labelled points remain
    (section 5.7, figure 5.13). The region is the projection of the cone
    supplementary to ``W = pos({w_i})``; a wrench is a possible resultant
    exactly when :meth:`ConeRegion.contains_wrench` holds (figure 5.14). Empty
    regions (no ``+``, no ``-``, no ideal point) mean ``W`` is all of wrench
    space: force closure (figure 6.10).

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts (their friction-cone edges, or normals when
        frictionless) or wrench rows ``(fx, fy, n)``.
    box : array_like of shape (4,), optional
        Viewing box; default around the contacts.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``MOMENT_LABELING``.

    References
    ----------
    Mason 2001, section 5.7, figures 5.11-5.14; section 6.4, figures 6.7-6.8, 6.10.

    Examples
    --------
    A block on a table (figure 6.8): support corners at ``x = -1, 1``, ``mu = 0.5``.
    Gravity through the centre of mass is balanced; a sideways push beyond
    friction is not.

    >>> from mechmanip import Contact
    >>> block = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.5), Contact([1.0, 0.0], [0.0, 1.0], mu=0.5)]
    >>> m = moment_labeling(block)
    >>> m.contains_wrench([0.0, 1.0, 0.0]), m.contains_wrench([-0.6, 1.0, 0.0])
    (True, False)
    """
    tol = as_positive(atol, name="atol")
    w = _wrench_rows(wrenches, "wrenches")
    cone = triple_cone(duals_of_wrenches(w), tol).dual()
    return cone_region(
        RegionKind.MOMENT_LABELING, cone, viewing_box(box, _contact_points(wrenches)), tol
    )


def force_dual_hull(
    wrenches: Sequence[Contact] | ArrayLike,
    *,
    box: ArrayLike | None = None,
    atol: float = CONE_ATOL,
) -> ConeRegion:
    """The force-dual method: the hull of the duals of the wrenches (section 5.8).

    Each wrench ``(fx, fy, n)`` maps to its dual ``(-fy, fx, n)`` (eq. 5.42);
    the hull of the duals is the projection of the wrench cone ``W`` itself,
    each point the dual of a possible resultant (figure 5.17). It covers the
    oriented plane exactly when ``W`` is all of wrench space: force closure
    (first-order form closure for frictionless contacts).

    Parameters
    ----------
    wrenches : sequence of Contact, or array_like of shape (k, 3)
        Planar contacts (friction-cone edges or normals) or wrench rows.
    box : array_like of shape (4,), optional
        Viewing box; default around the finite duals within 20 of the origin.
    atol : float
        Tolerance on unit triples (default :data:`CONE_ATOL`).

    Returns
    -------
    ConeRegion
        Of kind ``FORCE_DUAL``.

    References
    ----------
    Mason 2001, section 5.8, figure 5.17; section 6.4, figure 6.7.

    Examples
    --------
    The square with four frictionless fingers (figure 5.8) is in form closure:

    >>> from mechmanip import Contact
    >>> fingers = [Contact([-1, -1], [0, 1]), Contact([-1, -1], [1, 0]),
    ...            Contact([1, 1], [0, -1]), Contact([1, 1], [-1, 0])]
    >>> force_dual_hull(fingers).covers_plane
    True
    """
    tol = as_positive(atol, name="atol")
    d = duals_of_wrenches(_wrench_rows(wrenches, "wrenches"))
    finite = d[np.abs(d[:, 2]) > tol * np.linalg.norm(d, axis=1)] if d.shape[0] else d
    xy = finite[:, :2] / finite[:, 2:3] if finite.shape[0] else None
    return cone_region(
        RegionKind.FORCE_DUAL, triple_cone(d, tol), viewing_box(box, xy, far=True), tol
    )


def friction_cone_segment(
    contact: Contact, *, box: ArrayLike | None = None, atol: float = CONE_ATOL
) -> ConeRegion:
    """The force dual of one planar friction cone: a segment of the oriented plane (figure 6.7).

    The cone ``pos(n - mu t, n + mu t)`` of a Coulomb contact maps to the
    oriented segment between the duals of its two edges (a point when
    ``mu = 0``). Its moment labeling (:func:`moment_labeling` of the contact)
    is the outside of the cone drawn the usual way.

    Parameters
    ----------
    contact : Contact
        A planar contact.
    box : array_like of shape (4,), optional
    atol : float

    Returns
    -------
    ConeRegion
        Of kind ``FORCE_DUAL``.

    References
    ----------
    Mason 2001, section 6.4, figure 6.7.

    Examples
    --------
    >>> from mechmanip import Contact
    >>> seg = friction_cone_segment(Contact([1.0, -1.0], [0.0, 1.0], mu=0.5), box=(-3, 3, -3, 3))
    >>> np.round(seg.positive, 6)  # both edges have positive moment: a + segment
    array([[-2.      , -1.      ],
           [-0.666667,  0.333333]])
    """
    if not isinstance(contact, Contact) or not contact.is_planar:
        raise ValidationError(f"Expected a planar Contact, got {contact!r}")
    return force_dual_hull([contact], box=box, atol=atol)
