"""The arrangement of contact modes on the sphere of unit twists (Mason 2001, section 8.10).

A planar rigid body touches fixed surfaces at ``k`` point contacts
(:class:`mechmanip.Contact`, normals pushing on the body, world coordinates).
Each contact is in one of the modes

* ``s`` separating (the contact point moves, or accelerates, off the surface),
* ``l`` left sliding, ``r`` right sliding,
* ``f`` fixed (rolling, or sticking), and ``p`` penetrating (infeasible),

and the body's mode is the string of the contacts' letters in the order the
contacts are given, e.g. ``"rsrs"``. *Right* at a contact with inward normal
``n = (nx, ny)`` is the tangent ``t_r = (ny, -nx)``: on a floor (``n = +y``)
right is ``+x``, on a left wall (``n = +x``) right is down. This is the
convention of :mod:`mechmanip.lcp.dynamics` and
:mod:`mechmanip.symbolic.contact_dynamics` (where left sliding has friction
``+mu fn`` along ``x``).

Twists ``(vx, vy, omega)`` are about the world origin (the velocity of the body
point at the origin), wrenches ``(fx, fy, n)`` have their moment about the
origin (the package conventions). A contact's normal and tangent wrenches
``J_n = (n, p x n)`` and ``J_r = (t_r, p x t_r)`` (:func:`contact_wrench_rows`)
are linear functionals on twist space: the contact point's normal and
right-tangential speeds are ``J_n . v`` and ``J_r . v``. In the oriented plane
of rotation centres the zero sets of these functionals are the contact normal
and the contact tangent (Reuleaux's construction, figure 8.8); in twist space
they are planes through the origin, and their arrangement on the sphere of unit
twists has cells (points, arcs and regions) on each of which the contact mode is
constant. :func:`contact_mode_arrangement` builds these cells exactly (vertices
from pairs of planes, arcs between consecutive vertices on each circle, regions
on either side of each arc).

The mode analysis takes the model's one body type, :class:`mechmanip.RigidBody`
(planar, with its contacts in the world frame: the body frame of a body at rest
at the origin); :func:`as_mode_body` checks one and :func:`check_mode` a mode
string for it.

Examples
--------
>>> from mechmanip.contact import Contact
>>> floor = [Contact([0, 0], [0, 1]), Contact([1, 0], [0, 1])]
>>> mode_of_twist(floor, [0.0, 0.0, 1.0]), len(contact_mode_arrangement(floor).modes)
('fs', 9)
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.contact import Contact, validate_contacts
from mechmanip.errors import ValidationError
from mechmanip.geometry import cross2, perp
from mechmanip.planar import OrientedPoint, instantaneous_center
from mechmanip.tolerances import MODE_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_vector, frozen_copy

__all__ = [
    "MODE_LETTERS",
    "ContactModeArrangement",
    "ModeCell",
    "as_mode_body",
    "check_mode",
    "contact_mode_arrangement",
    "contact_wrench_rows",
    "mode_of_twist",
]

#: Letters of a contact's mode (section 8.10): separate, left, right, fixed, penetrate.
MODE_LETTERS: tuple[str, ...] = ("s", "l", "r", "f", "p")


# ---------------------------------------------------------------------------
# bodies, contacts and their rows
# ---------------------------------------------------------------------------


def _planar_contacts(contacts: Sequence[Contact] | RigidBody) -> tuple[Contact, ...]:
    if isinstance(contacts, RigidBody):
        contacts = contacts.contacts
    out = tuple(validate_contacts(contacts))  # non-empty, all Contacts, one dimension
    if not out[0].is_planar:
        raise ValidationError("Expected planar contacts, got spatial ones")
    return out


def as_mode_body(body: RigidBody) -> RigidBody:
    """Check a body for the mode analysis: a planar :class:`~mechmanip.RigidBody` with contacts.

    Parameters
    ----------
    body : RigidBody
        Planar, with at least one planar contact (world frame, the body at rest
        at the origin).

    Returns
    -------
    RigidBody
        ``body`` itself.

    Raises
    ------
    ValidationError
        For another type, a spatial body, or a body without contacts.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> rod = RigidBody(1.0, 1.0 / 3.0, contacts=[Contact([0, -1], [0, 1], mu=0.5)])
    >>> as_mode_body(rod) is rod
    True
    """
    if not isinstance(body, RigidBody):
        raise ValidationError(
            f"Expected a mechmanip.RigidBody with contacts, got {type(body).__name__}"
        )
    if body.dim != 2:
        raise ValidationError(
            "Expected a planar body (a number for its inertia), got a spatial one"
        )
    _planar_contacts(body.contacts)
    return body


def check_mode(body: RigidBody, mode: str) -> str:
    """Check a mode string for a body: one letter from ``s``, ``l``, ``r``, ``f`` per contact.

    Examples
    --------
    >>> from mechmanip.body import RigidBody
    >>> from mechmanip.contact import Contact
    >>> check_mode(RigidBody(1.0, 1.0, contacts=[Contact([0, 0], [0, 1])]), "r")
    'r'
    """
    k = len(body.contacts)
    if not isinstance(mode, str) or len(mode) != k:
        raise ValidationError(f"Expected a mode string of {k} letters, got {mode!r}")
    if set(mode) - set("slrf"):
        raise ValidationError(f"Expected mode letters from 's', 'l', 'r', 'f', got {mode!r}")
    return mode


def contact_wrench_rows(
    contacts: Sequence[Contact], origin: ArrayLike = (0.0, 0.0)
) -> tuple[FloatArray, FloatArray]:
    """Normal and right-tangent wrench rows ``J_n``, ``J_r`` (each ``(k, 3)``) of planar contacts.

    Row ``i`` of ``J_n`` is ``(n_i, (p_i - o) x n_i)`` and of ``J_r`` is
    ``(t_i, (p_i - o) x t_i)`` with the right tangent ``t_i = (n_y, -n_x)``:
    for a twist ``v`` about ``o`` the contact points' normal and right speeds
    are ``J_n v`` and ``J_r v``.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> jn, jr = contact_wrench_rows([Contact([1, 0], [0, 1])])
    >>> jn, jr
    (array([[0., 1., 1.]]), array([[1., 0., 0.]]))
    """
    o = as_vector(origin, 2, name="origin")
    cs = tuple(contacts)
    p = np.array([c.point for c in cs]).reshape(len(cs), 2) - o
    n = np.array([c.normal for c in cs]).reshape(len(cs), 2)
    t = -perp(n)
    jn = np.column_stack((n, cross2(p, n)))
    jr = np.column_stack((t, cross2(p, t)))
    return jn + 0.0, jr + 0.0


def _letters(vn: FloatArray, vt: FloatArray, tol: FloatArray) -> str:
    out = []
    for a, b, t in zip(vn, vt, tol, strict=True):
        if a < -t:
            out.append("p")
        elif a > t:
            out.append("s")
        elif b > t:
            out.append("r")
        elif b < -t:
            out.append("l")
        else:
            out.append("f")
    return "".join(out)


def mode_of_twist(
    contacts: Sequence[Contact] | RigidBody, twist: ArrayLike, *, atol: float = MODE_ATOL
) -> str:
    """The contact mode string of a body moving with ``twist`` (section 8.10).

    Contact ``i`` is ``p`` if its point moves into the surface (``J_n . v <
    0``), ``s`` if it moves away, and otherwise ``r``, ``l`` or ``f`` as its
    tangential speed ``J_r . v`` along ``t_r = (ny, -nx)`` is positive,
    negative or zero. Speeds within ``atol * |v| * max(1, |p|)`` of zero count
    as zero.

    Parameters
    ----------
    contacts : sequence of planar Contact, or RigidBody
        The contacts (a body's own, for a body).
    twist : array_like, shape (3,)
        ``(vx, vy, omega)`` about the origin (or an acceleration twist of a body
        at rest).
    atol : float
        Relative tolerance of the zero tests.

    Returns
    -------
    str

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> floor = [Contact([0, 0], [0, 1]), Contact([1, 0], [0, 1])]
    >>> mode_of_twist(floor, [1.0, 0.0, 0.0]), mode_of_twist(floor, [0.0, 0.0, 1.0])
    ('rr', 'fs')
    """
    cs = _planar_contacts(contacts)
    v = as_vector(twist, 3, name="twist")
    jn, jr = contact_wrench_rows(cs)
    scale = float(np.linalg.norm(v)) * np.maximum(1.0, [np.linalg.norm(c.point) for c in cs])
    return _letters(jn @ v, jr @ v, atol * scale)


# ---------------------------------------------------------------------------
# kinematic enumeration: the arrangement of normals and tangents (figure 8.8)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class ModeCell(ArrayValue):
    """One cell of the arrangement of contact normals and tangents: a mode and its centres.

    Attributes
    ----------
    mode : str
        The contact mode string shared by every twist of the cell.
    dimension : int
        0 (a point of the oriented plane), 1 (a segment or ray) or 2 (a region).
    twist : numpy.ndarray, shape (3,)
        A unit twist in the relative interior of the cell.
    rays : numpy.ndarray, shape (r, 3)
        Unit twists generating the closure of the cell as a cone: its vertices,
        and for cells bounded by antipodal vertices also points of its arcs.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> cells = contact_mode_arrangement([Contact([0, 0], [0, 1])]).cells
    >>> sorted(c.mode for c in cells if c.dimension == 0)
    ['f', 'f']
    """

    mode: str
    dimension: int
    twist: FloatArray
    rays: FloatArray

    @property
    def center(self) -> OrientedPoint:
        """The rotation (or, at rest, acceleration) centre of :attr:`twist`."""
        return instantaneous_center(self.twist)

    @property
    def centers(self) -> tuple[OrientedPoint, ...]:
        """The rotation centres of :attr:`rays` (the cell's corners in the oriented plane)."""
        return tuple(instantaneous_center(r) for r in self.rays)


@dataclass(frozen=True, slots=True, eq=False)
class ContactModeArrangement(ArrayValue):
    """The kinematically feasible contact modes of a planar body (figure 8.8).

    Attributes
    ----------
    contacts : tuple of Contact
    cells : tuple of ModeCell
        The cells without a penetrating contact, regions first, then segments,
        then points.
    vertices, edges, faces : int
        Counts of all cells of the arrangement on the sphere of unit twists
        (penetrating ones included); ``vertices - edges + faces == 2``.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> arr = contact_mode_arrangement([Contact([0, 0], [0, 1])])
    >>> arr.modes
    ('f', 'l', 'r', 's')
    >>> arr.vertices - arr.edges + arr.faces
    2
    """

    contacts: tuple[Contact, ...]
    cells: tuple[ModeCell, ...]
    vertices: int
    edges: int
    faces: int

    @property
    def modes(self) -> tuple[str, ...]:
        """The distinct feasible modes, sorted."""
        return tuple(sorted({c.mode for c in self.cells}))

    def cells_of(self, mode: str) -> tuple[ModeCell, ...]:
        """The cells whose twists have contact mode ``mode``.

        Examples
        --------
        >>> from mechmanip.contact import Contact
        >>> arr = contact_mode_arrangement([Contact([0, 0], [0, 1])])
        >>> [c.dimension for c in arr.cells_of("r")]
        [1]
        """
        return tuple(c for c in self.cells if c.mode == mode)


def _unit(x: FloatArray) -> FloatArray:
    return np.asarray(x / np.linalg.norm(x), dtype=np.float64)


def _distinct_planes(rows: FloatArray, atol: float) -> FloatArray:
    planes: list[FloatArray] = []
    for r in rows:
        u = _unit(r)
        if all(np.linalg.norm(np.cross(u, q)) > atol for q in planes):
            planes.append(u)
    return np.array(planes)


def _signs(values: FloatArray, atol: float) -> tuple[int, ...]:
    return tuple(int(s) for s in np.where(np.abs(values) <= atol, 0, np.sign(values)))


def contact_mode_arrangement(
    contacts: Sequence[Contact] | RigidBody, *, atol: float = MODE_ATOL
) -> ContactModeArrangement:
    """Enumerate the cells of the contact normals and tangents and their modes (figure 8.8).

    Each contact contributes two lines of the oriented plane of rotation centres
    (its normal and its tangent), i.e. two planes ``J_n . v = 0`` and
    ``J_r . v = 0`` through the origin of twist space. The planes cut the
    sphere of unit twists into vertices (pairs of planes meet in antipodal
    points), arcs (between consecutive vertices on a circle) and regions
    (found on either side of every arc); each cell has one sign vector and
    hence one contact mode (:func:`mode_of_twist`). Cells with a penetrating
    contact are dropped. The number of cells grows as ``k^2`` (section 8.10).

    Parameters
    ----------
    contacts : sequence of planar Contact, or RigidBody
        World coordinates; twists are about the origin. For a body, its own
        contacts.
    atol : float
        Tolerance for parallel planes and zero signs (on unit vectors).

    Returns
    -------
    ContactModeArrangement

    Raises
    ------
    ValidationError
        For no contacts or spatial contacts.

    References
    ----------
    Mason 2001, section 8.10 and figure 8.8 (Reuleaux's method for contact modes).

    Examples
    --------
    A block on a floor with two corner contacts: translations left and right
    slide both, rotations about either corner lift the other:

    >>> from mechmanip.contact import Contact
    >>> floor = [Contact([0, 0], [0, 1]), Contact([1, 0], [0, 1])]
    >>> contact_mode_arrangement(floor).modes
    ('fs', 'll', 'ls', 'rr', 'rs', 'sf', 'sl', 'sr', 'ss')
    """
    cs = _planar_contacts(contacts)
    jn, jr = contact_wrench_rows(cs)
    funcs = np.vstack((jn, jr))
    funcs = funcs / np.linalg.norm(funcs, axis=1)[:, None]
    planes = _distinct_planes(funcs, atol)
    verts = _arrangement_vertices(planes, atol)
    arcs = _arrangement_arcs(planes, verts, atol)
    regions = _arrangement_regions(planes, arcs)
    found = _cells_by_sign(funcs, planes, (verts, [a for a, _ in arcs], regions), atol)
    counts = [sum(1 for d, _ in found.values() if d == dim) for dim in (0, 1, 2)]
    cells = _feasible_cells(found, len(cs))
    return ContactModeArrangement(cs, tuple(cells), counts[0], counts[1], counts[2])


def _arrangement_vertices(planes: FloatArray, atol: float) -> list[FloatArray]:
    """The vertices on the sphere of unit twists: pairs of planes meet in two antipodal points."""
    verts: list[FloatArray] = []
    for a, b in itertools.combinations(range(planes.shape[0]), 2):
        d = _unit(np.cross(planes[a], planes[b]))
        for x in (d, -d):
            if all(np.linalg.norm(x - y) > 1e3 * atol for y in verts):
                verts.append(x)
    return verts


def _arrangement_arcs(
    planes: FloatArray, verts: list[FloatArray], atol: float
) -> list[tuple[FloatArray, int]]:
    """A point inside each arc (the midpoint between consecutive vertices on each plane's
    great circle), with the index of its plane."""
    arcs: list[tuple[FloatArray, int]] = []
    for j, h in enumerate(planes):
        u1 = _unit(np.cross(h, np.eye(3)[int(np.argmin(np.abs(h)))]))
        u2 = np.cross(h, u1)
        on = [x for x in verts if abs(float(h @ x)) <= 1e3 * atol]
        angles = np.unique(np.round([math.atan2(float(x @ u2), float(x @ u1)) for x in on], 12))
        for i in range(angles.shape[0]):
            a0 = angles[i]
            a1 = angles[(i + 1) % angles.shape[0]] + (2 * math.pi if i + 1 == len(angles) else 0)
            mid = 0.5 * (a0 + a1)
            arcs.append((math.cos(mid) * u1 + math.sin(mid) * u2, j))
    return arcs


def _arrangement_regions(
    planes: FloatArray, arcs: list[tuple[FloatArray, int]]
) -> list[FloatArray]:
    """A point of the region on either side of each arc: a step off the arc's plane by less
    than the distance to the other planes."""
    regions: list[FloatArray] = []
    for x, j in arcs:
        others = np.abs(np.delete(planes, j, axis=0) @ x)
        eps = 0.5 * min(float(others.min()) if others.size else 1.0, 1.0)
        regions.extend(_unit(x + s * eps * planes[j]) for s in (1.0, -1.0))
    return regions


def _cells_by_sign(
    funcs: FloatArray,
    planes: FloatArray,
    points: tuple[list[FloatArray], list[FloatArray], list[FloatArray]],
    atol: float,
) -> dict[tuple[int, ...], tuple[int, FloatArray]]:
    """One representative ``(dimension, twist)`` per sign vector of ``funcs``, lowest
    dimension first, from the vertices, arc points and region points ``points``.

    Sign vectors name the cells, except that when every plane contains one line (a single
    contact point) its two ends have the same signs: the side of that line's direction
    tells them apart (an extra sign).
    """
    common = _unit(np.cross(planes[0], planes[1]))
    essential = bool(np.abs(planes @ common).max() > 1e3 * atol)
    found: dict[tuple[int, ...], tuple[int, FloatArray]] = {}
    for dim, pts in enumerate(points):
        for x in pts:
            extra = () if essential else _signs(np.array([common @ x]), 1e3 * atol)
            found.setdefault(_signs(funcs @ x, atol) + extra, (dim, x))
    return found


def _mode_of_signs(sn: Sequence[int], st: Sequence[int]) -> str:
    """The mode string of the signs of the normal and right-tangential speeds."""
    return "".join(
        "p" if a < 0 else "s" if a > 0 else "r" if b > 0 else "l" if b < 0 else "f"
        for a, b in zip(sn, st, strict=True)
    )


def _feasible_cells(found: dict[tuple[int, ...], tuple[int, FloatArray]], k: int) -> list[ModeCell]:
    """The cells without a penetrating contact, regions first, each with the rays of its
    closure: the representatives of the cells on its boundary (signs zero or its own)."""
    items = list(found.items())
    cells: list[ModeCell] = []
    for sig, (dim, x) in sorted(items, key=lambda kv: -kv[1][0]):
        own = sig[: 2 * k]
        mode = _mode_of_signs(own[:k], own[k:])
        if "p" in mode:
            continue
        rays = (
            [x]
            if dim == 0
            else [
                y
                for sig2, (d2, y) in items
                if d2 <= dim
                and all(b == a or (b == 0 and a != 0) for a, b in zip(own, sig2, strict=False))
            ]
        )
        cells.append(ModeCell(mode, dim, frozen_copy(x), frozen_copy(np.array(rays))))
    return cells
