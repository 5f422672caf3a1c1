"""Planar contact modes: Reuleaux-style enumeration, dynamics per mode, force-dual wrench sets.

Mason 2001, sections 8.8-8.10. A planar rigid body touches fixed surfaces at
``k`` point contacts (:class:`mechmanip.Contact`, normals pushing on the body,
world coordinates). Each contact is in one of the modes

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

Contacts are body points (corners of a polygon, the end of a rod) on fixed
flat surfaces, as in the book's analysis: the contact point's acceleration is
that body point's (eq. 8.114, with the centripetal ``-omega^2 r``); the rolling
of curved bodies, whose contact point moves over the body, is not modelled.

Twists ``(vx, vy, omega)`` are about the world origin (the velocity of the body
point at the origin), wrenches ``(fx, fy, n)`` have their moment about the
origin (the package conventions). A contact's normal and tangent wrenches
``J_n = (n, p x n)`` and ``J_r = (t_r, p x t_r)`` are linear functionals on
twist space: the contact point's normal and right-tangential speeds are
``J_n . v`` and ``J_r . v``. In the oriented plane of rotation centres the
zero sets of these functionals are the contact normal and the contact tangent
(Reuleaux's construction, figure 8.8); in twist space they are planes through
the origin, and their arrangement on the sphere of unit twists has cells
(points, arcs and regions) on each of which the contact mode is constant.
:func:`contact_mode_arrangement` builds these cells exactly (vertices from
pairs of planes, arcs between consecutive vertices on each circle, regions on
either side of each arc).

Dynamics (section 8.8). For a body at rest, or moving with a given twist, and
an applied wrench, :func:`solve_mode` decides whether a hypothesised mode is
consistent with Newton's laws and Coulomb friction: the mode fixes which
contact forces act (none for ``s``, the friction-cone edge opposing the
sliding for ``l``/``r``, the whole cone for ``f``) and which contact
accelerations vanish; the remaining inequalities (normal accelerations of
separating contacts positive, sliding directions right, forces in their cones)
are checked by a small linear programme whose solution is re-checked in NumPy.
:func:`mode_dynamics` tries every candidate mode and reports inconsistency (no
mode), a unique mode, or indeterminacy (several modes). Indeterminacy is not
limited to Painlevé's large-friction cases: with several contacts a body at rest
can be both in equilibrium and able to start moving, e.g. the allen wrench in the
corner (:mod:`mechmanip.lcp.tray`) under a load with a counter-clockwise moment
about its centre of mass is consistent with ``ffff`` and with ``rsrs`` for a large
set of loads (each solution re-derived independently in the tests).

Force duals (sections 8.9-8.10). For a body at rest the applied wrenches that
produce a mode are ``D a - c`` with ``a`` one of the mode's acceleration twists
(``D`` the body's mass matrix about the origin) and ``c`` a non-negative
combination of the mode's contact wrenches: a convex cone
(:func:`mode_wrench_cone`), whose force duals are the convex hull of the
acceleration centres' duals and the negated contact forces' duals (eq. 8.141,
figure 8.9). Membership in the cone (:meth:`ModeWrenchCone.membership`) is decided
by :func:`mechmanip.convex.cones.cone_contains` and carries a certificate either
way, re-checked before it is returned: non-negative multipliers of the generators,
or a separating twist that no generator has a positive part along.

Examples
--------
A unit disc resting on a floor, pushed sideways harder than friction allows,
slides right; pushed gently, it stays fixed:

>>> from mechmanip.contact import Contact, validate_contacts
>>> from mechmanip.lcp.modes import PlanarBody, mode_dynamics
>>> body = PlanarBody(1.0, 0.5, [Contact([0.0, -1.0], [0.0, 1.0], mu=0.5)])
>>> mode_dynamics(body, [2.0, -1.0, 0.0]).modes
('r',)
>>> mode_dynamics(body, [0.1, -1.0, 0.0]).modes
('f',)
"""

from __future__ import annotations

import enum
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, validate_contacts
from mechmanip.errors import CertificateError, SolverError, ValidationError
from mechmanip.planar import OrientedPoint, force_dual, instantaneous_center
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_positive, as_vector, frozen_copy

if TYPE_CHECKING:
    from mechmanip.convex.cones import ConeMembership

__all__ = [
    "MODE_LETTERS",
    "ContactModeArrangement",
    "DynamicsStatus",
    "ModeCell",
    "ModeDynamics",
    "ModeSolution",
    "ModeWrenchCone",
    "PlanarBody",
    "contact_mode_arrangement",
    "mode_dynamics",
    "mode_of_twist",
    "mode_wrench_cone",
    "solve_mode",
]

#: Letters of a contact's mode (section 8.10): separate, left, right, fixed, penetrate.
MODE_LETTERS: tuple[str, ...] = ("s", "l", "r", "f", "p")

#: Relative tolerance of the mode decisions (signs of speeds, accelerations, slacks).
MODE_ATOL: float = 1e-9


# ---------------------------------------------------------------------------
# contact rows
# ---------------------------------------------------------------------------


def _planar_contacts(contacts: Sequence[Contact]) -> tuple[Contact, ...]:
    out = tuple(validate_contacts(contacts))  # non-empty, all Contacts, one dimension
    if not out[0].is_planar:
        raise ValidationError("Expected planar contacts, got spatial ones")
    return out


def _right(n: FloatArray) -> FloatArray:
    return np.array([n[1], -n[0]])


def _wrench(p: FloatArray, f: FloatArray) -> FloatArray:
    return np.array([f[0], f[1], p[0] * f[1] - p[1] * f[0]])


def _rows(contacts: Sequence[Contact], origin: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Normal and right-tangent wrench rows ``(k, 3)`` of contacts at ``p - origin``."""
    jn = np.array([_wrench(c.point - origin, c.normal) for c in contacts])
    jr = np.array([_wrench(c.point - origin, _right(c.normal)) for c in contacts])
    return jn, jr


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


def mode_of_twist(contacts: Sequence[Contact], twist: ArrayLike, *, atol: float = MODE_ATOL) -> str:
    """The contact mode string of a body moving with ``twist`` (section 8.10).

    Contact ``i`` is ``p`` if its point moves into the surface (``J_n . v <
    0``), ``s`` if it moves away, and otherwise ``r``, ``l`` or ``f`` as its
    tangential speed ``J_r . v`` along ``t_r = (ny, -nx)`` is positive,
    negative or zero. Speeds within ``atol * |v| * max(1, |p|)`` of zero count
    as zero.

    Parameters
    ----------
    contacts : sequence of planar Contact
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
    jn, jr = _rows(cs, np.zeros(2))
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
    contacts: Sequence[Contact], *, atol: float = MODE_ATOL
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
    contacts : sequence of planar Contact
        World coordinates; twists are about the origin.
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
    jn, jr = _rows(cs, np.zeros(2))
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


# ---------------------------------------------------------------------------
# dynamics per mode (section 8.8)
# ---------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False, init=False)
class PlanarBody(ArrayValue):
    """A planar rigid body's inertia and its contacts with fixed surfaces (world frame).

    Parameters
    ----------
    mass : float
        Mass m (positive).
    inertia : float
        Angular inertia about the centre of mass (positive).
    contacts : sequence of planar Contact
        Contact points and inward normals in world coordinates.
    com : array_like, shape (2,)
        Centre of mass (default the origin).

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> b = PlanarBody(2.0, 0.5, [Contact([0, -1], [0, 1])], com=[0.0, 0.0])
    >>> b.radius_of_gyration
    0.5
    """

    mass: float
    inertia: float
    contacts: tuple[Contact, ...]
    com: FloatArray

    def __init__(
        self,
        mass: float,
        inertia: float,
        contacts: Sequence[Contact],
        com: ArrayLike = (0.0, 0.0),
    ) -> None:
        object.__setattr__(self, "mass", as_positive(mass, name="mass"))
        object.__setattr__(self, "inertia", as_positive(inertia, name="inertia"))
        object.__setattr__(self, "contacts", _planar_contacts(contacts))
        object.__setattr__(self, "com", frozen_copy(as_vector(com, 2, name="com")))

    @property
    def radius_of_gyration(self) -> float:
        """``sqrt(I / m)``."""
        return math.sqrt(self.inertia / self.mass)

    def mass_matrix(self) -> FloatArray:
        """``D`` with ``D a`` the wrench (about the origin) that gives a body at rest the
        acceleration twist ``a`` (about the origin): ``X^T diag(m, m, I) X``.

        Examples
        --------
        >>> from mechmanip.contact import Contact
        >>> PlanarBody(1.0, 1.0, [Contact([0, 0], [0, 1])], com=[1, 0]).mass_matrix()
        array([[1., 0., 0.],
               [0., 1., 1.],
               [0., 1., 2.]])
        """
        x = _shift(self.com)
        return np.asarray(x.T @ np.diag([self.mass, self.mass, self.inertia]) @ x)


def _shift(c: FloatArray) -> FloatArray:
    """``X`` mapping a twist about the origin to the same twist about ``c``."""
    return np.array([[1.0, 0.0, -c[1]], [0.0, 1.0, c[0]], [0.0, 0.0, 1.0]])


class DynamicsStatus(enum.Enum):
    """How many contact modes are consistent (section 8.8)."""

    UNIQUE = "unique"
    INDETERMINATE = "indeterminate"
    INCONSISTENT = "inconsistent"


@dataclass(frozen=True, slots=True, eq=False)
class ModeSolution(ArrayValue):
    """Whether one contact mode is consistent, with its accelerations and contact forces.

    Attributes
    ----------
    mode : str
    consistent : bool
    acceleration : numpy.ndarray, shape (3,)
        Acceleration twist about the origin: the acceleration of the body point
        at the origin, then the angular acceleration (NaN when inconsistent).
    forces : numpy.ndarray, shape (k, 2)
        Contact forces on the body, world frame (NaN when inconsistent).
    margin : float
        The smallest slack of the mode's strict inequalities, scaled by the load
        (``inf`` when the mode has none; NaN when inconsistent).
    iterations : int
        Solver statistics: the HiGHS iterations of the mode's linear programme.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1], mu=1.0)])
    >>> solve_mode(body, "f", [0.0, -1.0, 0.0]).forces
    array([[0., 1.]])
    """

    mode: str
    consistent: bool
    acceleration: FloatArray
    forces: FloatArray
    margin: float
    iterations: int = 0

    @property
    def acceleration_center(self) -> OrientedPoint | None:
        """The acceleration centre (None for no acceleration or an inconsistent mode)."""
        a = self.acceleration
        if not self.consistent or not np.any(np.abs(a) > 0.0):
            return None
        return instantaneous_center(a)


@dataclass(frozen=True, slots=True)
class ModeDynamics:
    """All consistent contact modes of a body under a load (section 8.8).

    Attributes
    ----------
    status : DynamicsStatus
        ``UNIQUE``, ``INDETERMINATE`` (several modes: Painlevé-type ambiguity)
        or ``INCONSISTENT`` (no mode: Painlevé's paradox, resolved by impact in
        chapter 9).
    solutions : tuple of ModeSolution
        One per consistent mode.
    candidates : tuple of str
        The modes tried.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1])])
    >>> r = mode_dynamics(body, [0.0, 1.0, 0.0])
    >>> r.status.value, r.modes
    ('unique', ('s',))
    """

    status: DynamicsStatus
    solutions: tuple[ModeSolution, ...]
    candidates: tuple[str, ...]

    @property
    def modes(self) -> tuple[str, ...]:
        """The consistent modes."""
        return tuple(s.mode for s in self.solutions)


@dataclass(frozen=True, slots=True)
class _Program:
    """``eq x = beq``, ``ge x >= bge``, ``gt x > bgt`` in ``x = (a_c, forces)``; ``fmap`` maps
    the force variables to ``(k, 2)`` world forces."""

    eq: FloatArray
    beq: FloatArray
    ge: FloatArray
    bge: FloatArray
    gt: FloatArray
    bgt: FloatArray
    fmap: FloatArray


def _state(
    body: PlanarBody, wrench: ArrayLike, velocity: ArrayLike | None
) -> tuple[FloatArray, FloatArray, float, FloatArray, FloatArray]:
    """Applied wrench about the centre of mass, velocity of the centre of mass, omega and the
    contact offsets and contact-point velocities."""
    w = as_vector(wrench, 3, name="applied wrench (fx, fy, n)")
    c = body.com
    wc = np.array([w[0], w[1], w[2] - (c[0] * w[1] - c[1] * w[0])])
    v = np.zeros(3) if velocity is None else as_vector(velocity, 3, name="velocity twist")
    vc = _shift(c) @ v
    omega = float(vc[2])
    r = np.array([ct.point - c for ct in body.contacts])
    u = vc[None, :2] + omega * np.column_stack((-r[:, 1], r[:, 0]))
    return wc, vc, omega, r, u


def _options(
    body: PlanarBody, r: FloatArray, u: FloatArray, omega: float, atol: float
) -> list[str]:
    """Mode letters allowed at each contact by its velocity."""
    out = []
    scale = max(1.0, float(np.abs(u).max()), abs(omega) * float(np.abs(r).max()))
    for i, ct in enumerate(body.contacts):
        un, ut = float(ct.normal @ u[i]), float(_right(ct.normal) @ u[i])
        if un < -atol * scale:
            raise ValidationError(
                f"Expected contact {i} not to approach its surface (normal speed {un:g} < 0): "
                "an approaching contact is an impact, not a contact mode"
            )
        if un > atol * scale:
            out.append("s")
        elif abs(ut) > atol * scale:
            out.append("s" + ("r" if ut > 0 else "l"))
        else:
            out.append("slrf")
    return out


def _force_columns(body: PlanarBody, mode: str) -> tuple[list[FloatArray], list[int]]:
    """World directions of the force variables and the contact each belongs to: one
    friction-cone edge (opposing the sliding) for ``l``/``r``, the normal and right tangent
    for ``f``, none for ``s``."""
    cols: list[FloatArray] = []
    owner: list[int] = []
    for i, (ct, letter) in enumerate(zip(body.contacts, mode, strict=True)):
        n, tr = ct.normal, _right(ct.normal)
        if letter in "lr":
            cols.append(n + (ct.mu if letter == "l" else -ct.mu) * tr)
            owner.append(i)
        elif letter == "f":
            cols.extend((n, tr))
            owner.extend((i, i))
    return cols, owner


@dataclass(slots=True)
class _Rows:
    """The rows of a :class:`_Program` as they are collected, in ``x = (a_c, forces)``."""

    size: int
    eq: list[FloatArray] = field(default_factory=list)
    beq: list[float] = field(default_factory=list)
    ge: list[FloatArray] = field(default_factory=list)
    bge: list[float] = field(default_factory=list)
    gt: list[FloatArray] = field(default_factory=list)
    bgt: list[float] = field(default_factory=list)

    def unit(self, j: int, value: float = 1.0) -> FloatArray:
        """The row selecting force variable ``j`` (times ``value``)."""
        row = np.zeros(self.size)
        row[3 + j] = value
        return row

    def program(self, fmap: FloatArray) -> _Program:
        def arr(rows: list[FloatArray]) -> FloatArray:
            return np.array(rows).reshape(len(rows), self.size)

        return _Program(
            arr(self.eq), np.array(self.beq), arr(self.ge), np.array(self.bge),
            arr(self.gt), np.array(self.bgt), fmap,
        )  # fmt: skip


def _acceleration_row(
    size: int, r: FloatArray, omega: float, d: FloatArray
) -> tuple[FloatArray, float]:
    """Row and constant of the acceleration along ``d`` of the body point at offset ``r``
    from the centre of mass: ``d . (a_c + alpha k x r - omega^2 r)`` (eq. 8.114)."""
    row = np.zeros(size)
    row[:3] = [d[0], d[1], r[0] * d[1] - r[1] * d[0]]
    return row, -(omega**2) * float(d @ r)


def _newton_rows(
    body: PlanarBody, cols: list[FloatArray], owner: list[int], r: FloatArray
) -> FloatArray:
    """Newton-Euler about the centre of mass: ``m a - sum f = F``, ``I alpha - sum r x f = N``."""
    newton = np.zeros((3, 3 + len(cols)))
    newton[:, :3] = np.diag([body.mass, body.mass, body.inertia])
    for j, (d, i) in enumerate(zip(cols, owner, strict=True)):
        newton[:, 3 + j] = -_wrench(r[i], d)
    return newton


def _sliding_rows(
    rows: _Rows, ct: Contact, letter: str, j: int, r: FloatArray, omega: float, resting: bool
) -> None:
    """``l``/``r`` with force variable ``j``: zero normal acceleration, ``fn >= 0``, and, when
    starting to slide from rest, tangential acceleration strictly in the sliding direction."""
    n, tr = ct.normal, _right(ct.normal)
    rn, cn = _acceleration_row(rows.size, r, omega, n)
    rows.eq.append(rn)
    rows.beq.append(-cn)
    rows.ge.append(rows.unit(j))
    rows.bge.append(0.0)
    if resting:
        rt, ctt = _acceleration_row(rows.size, r, omega, tr if letter == "r" else -tr)
        rows.gt.append(rt)
        rows.bgt.append(-ctt)


def _fixed_rows(rows: _Rows, ct: Contact, j: int, r: FloatArray, omega: float) -> None:
    """``f`` with force variables ``j`` (normal) and ``j + 1`` (right tangent): zero contact
    acceleration and the force in the friction cone, ``|ft| <= mu fn``, ``fn >= 0``."""
    n, tr = ct.normal, _right(ct.normal)
    rn, cn = _acceleration_row(rows.size, r, omega, n)
    rt, ctt = _acceleration_row(rows.size, r, omega, tr)
    rows.eq.extend((rn, rt))
    rows.beq.extend((-cn, -ctt))
    for sgn in (1.0, -1.0):
        row = rows.unit(j, ct.mu)
        row[3 + j + 1] = -sgn
        rows.ge.append(row)
        rows.bge.append(0.0)
    rows.ge.append(rows.unit(j))
    rows.bge.append(0.0)


def _program(
    body: PlanarBody, mode: str, wc: FloatArray, omega: float, r: FloatArray, opts: list[str]
) -> _Program:
    """The mode's linear conditions (section 8.8): Newton-Euler, then each contact's rows."""
    k = len(body.contacts)
    cols, owner = _force_columns(body, mode)
    rows = _Rows(3 + len(cols))
    rows.eq.extend(_newton_rows(body, cols, owner, r))
    rows.beq.extend(wc)
    j = 0
    for i, (ct, letter) in enumerate(zip(body.contacts, mode, strict=True)):
        if letter == "s":
            if opts[i] != "s":  # in touch: it must accelerate away
                rn, cn = _acceleration_row(rows.size, r[i], omega, ct.normal)
                rows.gt.append(rn)
                rows.bgt.append(-cn)
        elif letter in "lr":
            _sliding_rows(rows, ct, letter, j, r[i], omega, resting=opts[i] == "slrf")
            j += 1
        else:
            _fixed_rows(rows, ct, j, r[i], omega)
            j += 2
    fmap = np.zeros((k, 2, len(cols)))
    for jj, (d, i) in enumerate(zip(cols, owner, strict=True)):
        fmap[i, :, jj] = d
    return rows.program(fmap)


def _check_mode(body: PlanarBody, mode: str) -> str:
    if not isinstance(mode, str) or len(mode) != len(body.contacts):
        raise ValidationError(
            f"Expected a mode string of {len(body.contacts)} letters, got {mode!r}"
        )
    bad = set(mode) - set("slrf")
    if bad:
        raise ValidationError(f"Expected mode letters from 's', 'l', 'r', 'f', got {mode!r}")
    return mode


def _nan_solution(mode: str, k: int, iterations: int) -> ModeSolution:
    nan3, nank = frozen_copy(np.full(3, np.nan)), frozen_copy(np.full((k, 2), np.nan))
    return ModeSolution(mode, False, nan3, nank, math.nan, iterations)


def _solve(
    body: PlanarBody,
    mode: str,
    wc: FloatArray,
    omega: float,
    r: FloatArray,
    opts: list[str],
    atol: float,
) -> ModeSolution:
    from scipy.optimize import linprog

    k = len(body.contacts)
    prog = _program(body, mode, wc, omega, r, opts)
    # scale forces by the load so that the tolerance is relative
    load = max(
        float(np.abs(wc[:2]).max()),
        abs(float(wc[2])) / max(body.radius_of_gyration, 1e-300),
        body.mass * omega**2 * float(np.abs(r).max()),
    )
    load = load if load > 0.0 else 1.0
    n = prog.eq.shape[1]
    ngt = prog.gt.shape[0]
    # variables (x, t): maximise t subject to gt x - t |row| >= bgt, t <= 1
    gt_norm = np.linalg.norm(prog.gt, axis=1) if ngt else np.zeros(0)
    a_ub = np.vstack(
        (
            np.hstack((-prog.ge, np.zeros((prog.ge.shape[0], 1)))),
            np.hstack((-prog.gt, gt_norm[:, None])),
        )
    )
    b_ub = np.concatenate((-prog.bge, -prog.bgt)) / load
    a_eq = np.hstack((prog.eq, np.zeros((prog.eq.shape[0], 1))))
    b_eq = prog.beq / load
    cost = np.zeros(n + 1)
    cost[-1] = -1.0 if ngt else 0.0
    bounds = [(None, None)] * n + [(None, 1.0 if ngt else 0.0)]
    res = linprog(cost, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=bounds, method="highs")
    nit = int(getattr(res, "nit", 0) or 0)
    if res.status == 2:  # infeasible: the mode's equalities and inequalities exclude each other
        return _nan_solution(mode, k, nit)
    if res.status != 0:
        raise SolverError(f"mode {mode!r}: linprog ended with status {res.status}: {res.message}")
    x = np.asarray(res.x[:n], dtype=np.float64) * load
    margin = float(res.x[n]) if ngt else math.inf
    if ngt and margin <= atol:
        return _nan_solution(mode, k, nit)
    # re-check the certificate in NumPy
    tol = 1e3 * atol * load * (1.0 + float(np.abs(x).max()) / load)
    ok = float(np.abs(prog.eq @ x - prog.beq).max(initial=0.0)) <= tol
    ok = ok and float((prog.ge @ x - prog.bge).min(initial=0.0)) >= -tol
    slack = (prog.gt @ x - prog.bgt) / np.where(gt_norm > 0, gt_norm, 1.0)
    ok = ok and (not ngt or float(slack.min()) > 0.0)
    if not ok:
        raise CertificateError(f"mode {mode!r}: the linear programme's solution fails the re-check")
    ac = x[:3]
    c = body.com
    # acceleration of the body point at the origin: a_c + alpha k x (o - c) - omega^2 (o - c)
    acc = np.array(
        [ac[0] + ac[2] * c[1] + omega**2 * c[0], ac[1] - ac[2] * c[0] + omega**2 * c[1], ac[2]]
    )
    forces = np.einsum("kdj,j->kd", prog.fmap, x[3:]) if x.shape[0] > 3 else np.zeros((k, 2))
    return ModeSolution(
        mode, True, frozen_copy(acc + 0.0), frozen_copy(forces + 0.0),
        float(slack.min() / load) if ngt else math.inf, nit,
    )  # fmt: skip


def solve_mode(
    body: PlanarBody,
    mode: str,
    wrench: ArrayLike,
    velocity: ArrayLike | None = None,
    *,
    atol: float = MODE_ATOL,
) -> ModeSolution:
    """Decide whether a contact mode is consistent with Newton's laws and Coulomb friction.

    The mode fixes, per contact: ``s`` no force and normal acceleration ``> 0``;
    ``l``/``r`` a force ``fn (n +/- mu t_r)`` with ``fn >= 0`` (friction opposes
    the sliding), zero normal acceleration, and, if the contact point is at
    rest, tangential acceleration strictly in the sliding direction; ``f`` zero
    contact acceleration and a force in the friction cone. With Newton's
    equations ``m a_c = F + sum f_i``, ``I alpha = N_c + sum r_i x f_i``
    (eq. 8.109-8.114, including the centripetal ``-omega^2 r``) this is a
    linear feasibility problem, solved by a linear programme that maximises the
    slack of the strict inequalities; the answer is re-checked in NumPy.

    Parameters
    ----------
    body : PlanarBody
    mode : str
        One letter from ``s``, ``l``, ``r``, ``f`` per contact.
    wrench : array_like, shape (3,)
        Applied wrench ``(fx, fy, n)`` (moment about the origin), e.g. gravity.
    velocity : array_like, shape (3,), optional
        The body's twist about the origin (default: at rest). Contacts whose
        points slide must use their sliding letter (or ``s``); separating
        contacts (moving away) must be ``s``.
    atol : float
        Relative slack below which a strict inequality counts as violated.

    Returns
    -------
    ModeSolution

    Raises
    ------
    ValidationError
        For a malformed mode, a contact approaching its surface, or a letter
        that contradicts a sliding contact's velocity.
    SolverError, CertificateError
        If the linear programme fails or its answer fails the re-check.

    References
    ----------
    Mason 2001, section 8.8 (contact modes and consistency).

    Examples
    --------
    The sliding rod (m = I = 1, l = 4, theta = 30 deg, friction angle 75 deg):
    left sliding would need a negative normal force (eq. 8.127):

    >>> import math
    >>> from mechmanip.contact import Contact
    >>> t, mu = math.radians(30), math.tan(math.radians(75))
    >>> end = [-4 * math.cos(t), -4 * math.sin(t)]
    >>> rod = PlanarBody(1.0, 1.0, [Contact(end, [0.0, 1.0], mu=mu)])
    >>> solve_mode(rod, "l", [0.0, -9.81, 0.0], velocity=[-1.0, 0.0, 0.0]).consistent
    False
    """
    mode = _check_mode(body, mode)
    wc, _, omega, r, u = _state(body, wrench, velocity)
    opts = _options(body, r, u, omega, atol)
    for i, (letter, allowed) in enumerate(zip(mode, opts, strict=True)):
        if letter not in allowed:
            raise ValidationError(
                f"Expected contact {i}'s letter in {allowed!r} (allowed by its velocity), "
                f"got {letter!r}"
            )
    return _solve(body, mode, wc, omega, r, opts, atol)


def mode_dynamics(
    body: PlanarBody,
    wrench: ArrayLike,
    velocity: ArrayLike | None = None,
    *,
    candidates: Sequence[str] | None = None,
    atol: float = MODE_ATOL,
) -> ModeDynamics:
    """All contact modes consistent with Newton's laws and Coulomb friction (section 8.8).

    The candidates are, per contact, the letters its velocity allows: ``s``
    only for a separating contact, ``s`` and its sliding letter for a sliding
    one, all of ``s``, ``l``, ``r``, ``f`` for one at rest. For a body at rest
    these are the kinematically feasible modes of the arrangement of contact
    normals and tangents (:func:`contact_mode_arrangement`) and the mode of
    rest ``"ff...f"``; the product of the per-contact letters gives the same
    answer (each mode's acceleration conditions are its cell).

    Parameters
    ----------
    body : PlanarBody
    wrench : array_like, shape (3,)
        Applied wrench about the origin.
    velocity : array_like, shape (3,), optional
        Body twist about the origin (default at rest).
    candidates : sequence of str, optional
        Modes to try instead of the default enumeration.
    atol : float

    Returns
    -------
    ModeDynamics
        ``INCONSISTENT`` when no mode works, ``INDETERMINATE`` when several do.

    Examples
    --------
    Figure 8.7: the motionless rod with gravity along -x can fall skimming the
    surface or pivot about its end (indeterminacy):

    >>> import math
    >>> from mechmanip.contact import Contact
    >>> t, mu = math.radians(30), math.tan(math.radians(75))
    >>> end = [-4 * math.cos(t), -4 * math.sin(t)]
    >>> rod = PlanarBody(1.0, 1.0, [Contact(end, [0.0, 1.0], mu=mu)])
    >>> r = mode_dynamics(rod, [-9.81, 0.0, 0.0])
    >>> r.status.value, r.modes
    ('indeterminate', ('f', 'l'))
    """
    wc, _, omega, r, u = _state(body, wrench, velocity)
    opts = _options(body, r, u, omega, atol)
    if candidates is None:
        if velocity is None or not np.any(as_vector(velocity, 3, name="velocity twist")):
            arr = contact_mode_arrangement(body.contacts, atol=atol)
            cands = sorted({*arr.modes, "f" * len(opts)})
        else:
            cands = sorted("".join(p) for p in itertools.product(*opts))
    else:
        cands = list(dict.fromkeys(_check_mode(body, m) for m in candidates))
    sols = []
    for m in cands:
        if any(letter not in o for letter, o in zip(m, opts, strict=True)):
            continue
        s = _solve(body, m, wc, omega, r, opts, atol)
        if s.consistent:
            sols.append(s)
    status = (
        DynamicsStatus.INCONSISTENT
        if not sols
        else DynamicsStatus.UNIQUE
        if len(sols) == 1
        else DynamicsStatus.INDETERMINATE
    )
    return ModeDynamics(status, tuple(sols), tuple(cands))


# ---------------------------------------------------------------------------
# applied wrenches per mode: the force-dual construction (sections 8.9-8.10)
# ---------------------------------------------------------------------------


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
    >>> from mechmanip.contact import Contact
    >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1])])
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
        >>> from mechmanip.contact import Contact
        >>> body = PlanarBody(1.0, 1.0, [Contact([0, 0], [0, 1])], com=[1, 0])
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

    def membership(self, wrench: ArrayLike, *, atol: float = MODE_ATOL) -> ConeMembership:
        """Whether ``wrench`` is in the (closed) cone, with a certificate either way.

        Decided by :func:`mechmanip.convex.cones.cone_contains` on the unit
        generators, at the residual tolerance ``1e3 * atol * max(1, |w|)``. Inside,
        the certificate is non-negative :attr:`~ConeMembership.multipliers` ``x`` of
        :attr:`generators` (not normalised) with ``generators.T @ x = w``; outside,
        it is a unit :attr:`~ConeMembership.separating` direction ``s`` (a twist)
        with ``g . s <= 0`` for every generator and ``s . w > 0`` (Farkas's lemma).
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
        mechmanip.convex.cones.ConeMembership

        Raises
        ------
        CertificateError
            If the certificate fails its re-check (a solver failure, never an answer).

        Examples
        --------
        >>> from mechmanip.contact import Contact
        >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1], mu=1.0)])
        >>> cone = mode_wrench_cone(body, "f")  # the negated friction cone
        >>> inside = cone.membership([0.5, -1.0, 0.0])
        >>> inside.holds, bool(inside.multipliers.min() >= 0.0)
        (True, True)
        >>> outside = cone.membership([0.0, 1.0, 0.0])
        >>> outside.holds, bool(outside.separating @ [0.0, 1.0, 0.0] > 0)
        (False, True)
        """
        from mechmanip.convex.cones import ConeMembership, cone_contains

        w = as_vector(wrench, 3, name="wrench")
        tol = self._tolerance(w, atol)
        if self.generators.shape[0] == 0:  # the cone {0}
            size = float(np.linalg.norm(w))
            sep = None if size <= tol else frozen_copy(w / size + 0.0)
            result = ConeMembership(sep is None, frozen_copy(np.zeros(0)), sep, size)
        else:
            unit, norms = self._unit_generators()
            # unit generators: cone_contains's tolerance atol * max(1, |w|) is then ``tol``
            found = cone_contains(unit, w, atol=1e3 * atol)
            x = np.maximum(found.multipliers, 0.0) / norms + 0.0
            res = float(np.linalg.norm(self.generators.T @ x - w))
            result = ConeMembership(found.holds, frozen_copy(x), found.separating, res)
        if not self.check_membership(w, result, atol=atol):
            raise CertificateError(
                f"mode {self.mode!r}: the wrench-cone membership certificate fails its re-check"
            )
        return result

    def check_membership(
        self, wrench: ArrayLike, membership: ConeMembership, *, atol: float = MODE_ATOL
    ) -> bool:
        """Re-check a membership certificate of ``wrench`` in NumPy.

        With ``tol = 1e3 * atol * max(1, |w|)`` and the generators ``g_i`` scaled to
        unit length: a claim of membership needs multipliers ``x >= 0`` (one per
        generator) with ``|generators.T @ x - w| <= 10 tol`` (the slack of
        :func:`~mechmanip.convex.cones.cone_contains`'s linear-programming fallback);
        a claim of non-membership needs a non-zero finite ``s`` whose unit
        direction has ``g_i . s <= sqrt(3) tol`` and ``s . w > 0``.

        Parameters
        ----------
        wrench : array_like, shape (3,)
        membership : mechmanip.convex.cones.ConeMembership
            A certificate, e.g. from :meth:`membership`.
        atol : float

        Returns
        -------
        bool
            Whether the certificate proves its claim.

        Examples
        --------
        >>> import dataclasses
        >>> from mechmanip.contact import Contact
        >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1], mu=1.0)])
        >>> cone = mode_wrench_cone(body, "f")
        >>> m = cone.membership([0.0, 1.0, 0.0])
        >>> cone.check_membership([0.0, 1.0, 0.0], m)
        True
        >>> cone.check_membership([0.0, 1.0, 0.0], dataclasses.replace(m, holds=True))
        False
        """
        w = as_vector(wrench, 3, name="wrench")
        tol = self._tolerance(w, atol)
        k = self.generators.shape[0]
        if membership.holds:
            x = np.asarray(membership.multipliers, dtype=np.float64)
            if x.shape != (k,) or not np.all(np.isfinite(x)) or (k and float(x.min()) < 0.0):
                return False
            fit = self.generators.T @ x if k else np.zeros(3)
            return bool(float(np.linalg.norm(fit - w)) <= 10.0 * tol)
        if membership.separating is None:
            return False
        s = np.asarray(membership.separating, dtype=np.float64)
        if s.shape != (3,) or not np.all(np.isfinite(s)) or not np.any(s):
            return False
        s = s / float(np.linalg.norm(s))
        if k and float((self._unit_generators()[0] @ s).max()) > math.sqrt(3.0) * tol:
            return False
        return bool(float(s @ w) > 0.0)

    def contains(self, wrench: ArrayLike, *, atol: float = MODE_ATOL) -> bool:
        """Whether ``wrench`` is a non-negative combination of the generators (closure).

        The decision of :meth:`membership`, whose certificate has been re-checked.

        Examples
        --------
        >>> from mechmanip.contact import Contact
        >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1], mu=1.0)])
        >>> mode_wrench_cone(body, "f").contains([0.5, -1.0, 0.0])
        True
        """
        return self.membership(wrench, atol=atol).holds


def mode_wrench_cone(
    body: PlanarBody,
    mode: str,
    *,
    arrangement: ContactModeArrangement | None = None,
    atol: float = MODE_ATOL,
) -> ModeWrenchCone:
    """The cone of applied wrenches that produce ``mode`` for the body at rest (8.9-8.10).

    Newton's law ``D a = w + c`` (eq. 8.136, ``D`` = :meth:`PlanarBody.mass_matrix`)
    with ``a`` in the mode's set of acceleration twists (the union of its
    cells in :func:`contact_mode_arrangement`, a convex cone) and ``c`` in the
    cone of the mode's contact wrenches gives ``w = D a - c``: the cone
    generated by the dynamic loads of the acceleration rays and the negated
    contact wrenches (eq. 8.139). Its force duals' convex hull is the
    book's construction (eq. 8.141, figure 8.9); the mode of rest ``ff...f``
    has no acceleration and gives the negated contact cone (statics).

    Parameters
    ----------
    body : PlanarBody
    mode : str
    arrangement : ContactModeArrangement, optional
        The body's :func:`contact_mode_arrangement`, if already computed.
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
    >>> from mechmanip.contact import Contact
    >>> body = PlanarBody(1.0, 1.0, [Contact([0, -1], [0, 1])])
    >>> cone = mode_wrench_cone(body, "s")
    >>> cone.contact.shape, bool(cone.dynamic.shape[0] > 0)
    ((0, 3), True)
    """
    mode = _check_mode(body, mode)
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
        n, tr = ct.normal, _right(ct.normal)
        if letter in "lr":
            neg.append(-_wrench(ct.point, n + (ct.mu if letter == "l" else -ct.mu) * tr))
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
