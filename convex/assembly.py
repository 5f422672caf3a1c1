"""Planar peg-in-hole: wedging, jamming, Simunovic's point and the RCC (Mason 2001, 7.5).

Geometry (:func:`peg_in_hole`): the hole's mouth is at ``y = 0`` with walls
``x = -D/2`` and ``x = D/2`` going down; a peg of width ``d < D`` is tilted
counter-clockwise by ``psi`` (its top leans left) and touches the hole at two
points: its lower right corner on the right wall (normal ``(-1, 0)``) and its
left side on the left mouth corner ``(-D/2, 0)`` (normal ``(cos psi, sin
psi)``, the peg side's inward normal). With ``l`` the length of the peg
inside the hole measured along the peg's side from its tip to the mouth
contact, two-point contact means ``d cos psi + l sin psi = D``.

* **Wedging** is force closure of the two frictional contacts
  (:func:`mechmanip.convex.closure.force_closure`): any wrench can be balanced
  (figure 7.28). By Nguyen's two-finger condition this happens exactly when
  ``l < mu d`` and ``h < mu D`` with ``h`` the height of the mouth contact
  above the tip contact.
* **Jamming** of an applied (insertion) wrench ``w = (fx, fy, n)`` on the peg:
  the contacts balance it, ``-w`` in the contact wrench cone
  (:func:`mechmanip.convex.cones.cone_contains`; figure 7.29).
* For a force of fixed direction, the lines of action that jam form a strip
  of parallel lines (:func:`jamming_strip`); its boundaries pass through
  intersections of the friction-cone edge lines (vertices of the
  moment-labelling construction). **Simunovic's point P** is the intersection
  of the two friction-cone edges that most oppose the insertion direction (the
  friction of a peg sliding in). Its line of action always lies in the strip,
  so a force passing through P or beyond it on the strip's unbounded side can
  be balanced (Simunovic's wrong side of P). P is usually the strip's
  bounded edge, but not always: when a mouth-contact cone edge points below
  the horizontal (larger friction), the edge can pass through another vertex
  such as the intersection of the tip's upward edge with the mouth's other
  edge. :func:`jamming_strip` gives the exact boundary.
* A compliance centre ``c`` makes the insertion force act through ``c``
  (figure 7.30): :func:`compliance_centre_jams` decides each location, and
  :func:`rcc_axis_interval` gives the stretch of the peg's axis where a
  compliance centre jams.

Examples
--------
>>> from mechmanip.convex.assembly import peg_in_hole, analyse_peg
>>> shallow = peg_in_hole(1.0, 1.02, 0.25, mu=0.3)
>>> analyse_peg(shallow, [0.0, -1.0, 0.0]).status.name
'WEDGED'
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mechmanip._deprecation import module_getattr
from mechmanip._values import ArrayValue
from mechmanip.contact import Contact, planar_cross, validate_contacts, wrench_matrix
from mechmanip.convex.closure import force_closure
from mechmanip.convex.cones import ConeMembership, cone_contains
from mechmanip.convex.statics_results import ClosureResult
from mechmanip.errors import ValidationError
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import GEOMETRY_ATOL
from mechmanip.typing import ArrayLike, BoolArray, FloatArray
from mechmanip.validation import as_finite_array, as_friction, as_positive, as_vector, frozen_copy

__all__ = [
    "JammingStrip",
    "PegAnalysis",
    "PegInHole",
    "analyse_peg",
    "compliance_centre_jams",
    "jamming_strip",
    "nguyen_wedged",
    "peg_in_hole",
    "rcc_axis_interval",
    "simunovic_point",
]


def _rot(psi: float) -> FloatArray:
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True, slots=True, eq=False)
class PegInHole(ArrayValue):
    """A planar peg in two-point contact with a hole.

    Attributes
    ----------
    peg_width, hole_width, depth, mu : float
        ``d``, ``D``, ``l`` (along the peg's side, tip to mouth contact) and the
        friction coefficient of both contacts.
    tilt : float
        ``psi`` (counter-clockwise), from ``d cos psi + l sin psi = D``.
    tip : numpy.ndarray, shape (2,)
        Centre of the peg's tip.
    axis : numpy.ndarray, shape (2,)
        Unit vector up the peg's axis, ``(-sin psi, cos psi)``.
    contacts : tuple of Contact
        The tip contact on the right wall, then the mouth contact on the
        peg's left side.

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> peg.contacts[0].point.round(6).tolist()
    [0.65, -0.866025]
    """

    peg_width: float
    hole_width: float
    depth: float
    mu: float
    tilt: float
    tip: FloatArray
    axis: FloatArray
    contacts: tuple[Contact, Contact]

    def __post_init__(self) -> None:
        self._freeze_arrays()

    def peg_corners(self, length: float) -> FloatArray:
        """The peg's outline (4 corners, counter-clockwise) for a peg of the given length.

        Examples
        --------
        >>> peg_in_hole(1.0, 1.3, 1.2, mu=0.3).peg_corners(3.0).shape
        (4, 2)
        """
        r = _rot(self.tilt)
        h, top = 0.5 * self.peg_width, as_positive(length, name="length")
        local = np.array([[-h, 0.0], [h, 0.0], [h, top], [-h, top]])
        return np.asarray(local @ r.T + self.tip, dtype=np.float64)


def peg_in_hole(peg_width: float, hole_width: float, depth: float, mu: float) -> PegInHole:
    """Build the two-point contact of a tilted peg in a hole (figure 7.27).

    Parameters
    ----------
    peg_width : float
        ``d > 0``.
    hole_width : float
        ``D > d``.
    depth : float
        ``l > 0``: length of the peg's left side inside the hole; it must satisfy
        ``sqrt(d^2 + l^2) >= D`` for two-point contact.
    mu : float
        Coulomb friction of both contacts.

    Returns
    -------
    PegInHole

    Raises
    ------
    ValidationError
        Non-positive sizes, no clearance, or a depth too small to touch both walls.

    Examples
    --------
    >>> round(peg_in_hole(1.0, 1.3, 1.2, mu=0.3).tilt, 6)
    0.288397
    """
    d = as_positive(peg_width, name="peg_width")
    big = as_positive(hole_width, name="hole_width")
    ell = as_positive(depth, name="depth")
    m = as_friction(mu, name="mu")
    if big <= d:
        raise ValidationError(f"Expected hole_width > peg_width, got {big:g} <= {d:g}")
    radius = math.hypot(d, ell)
    if radius < big * (1.0 - GEOMETRY_ATOL):
        raise ValidationError(
            f"Expected sqrt(peg_width^2 + depth^2) >= hole_width for two-point contact, "
            f"got {radius:g} < {big:g}"
        )
    psi = math.atan2(ell, d) - math.acos(min(big / radius, 1.0))
    r = _rot(psi)
    mouth = np.array([-0.5 * big, 0.0])
    tip = mouth - r @ np.array([-0.5 * d, ell])
    corner = r @ np.array([0.5 * d, 0.0]) + tip
    side_normal = r @ np.array([1.0, 0.0])
    contacts = (
        Contact(corner, [-1.0, 0.0], mu=m),
        Contact(mouth, side_normal, mu=m),
    )
    axis = r @ np.array([0.0, 1.0])
    return PegInHole(d, big, ell, m, psi, frozen_copy(tip), frozen_copy(axis), contacts)


def nguyen_wedged(peg: PegInHole) -> bool:
    """Closed-form wedging test: ``l < mu d`` and ``h < mu D`` (Nguyen's two-finger condition).

    Independent of the cone computation: the segment joining the contacts must
    lie strictly inside both friction cones.

    Parameters
    ----------
    peg : PegInHole

    Returns
    -------
    bool

    Examples
    --------
    >>> nguyen_wedged(peg_in_hole(1.0, 1.02, 0.25, mu=0.3))
    True
    """
    a, b = peg.contacts[0].point, peg.contacts[1].point
    h = float(b[1] - a[1])
    return peg.depth < peg.mu * peg.peg_width and h < peg.mu * peg.hole_width


# PegStatus (WEDGED, JAMMED, FREE) is now the one vocabulary mechmanip.results.Status,
# whose members of those names are the same; the old name stays for one release and warns.
__getattr__ = module_getattr(
    "mechmanip.convex.assembly", {"PegStatus": ("mechmanip.results", "Status")}
)


@dataclass(frozen=True, slots=True, eq=False)
class PegAnalysis(ArrayValue, Decision):
    """Wedging and jamming of a two-point peg under an applied wrench, with proofs.

    Attributes
    ----------
    status : Status
        ``WEDGED`` (force closure: every wrench is balanced), ``JAMMED`` (this
        wrench is balanced by the contacts), both with :attr:`holds` true (the
        contacts hold the peg), or ``FREE`` (they cannot balance it).
    wedged : bool
        Force closure of the contacts.
    jammed : bool
        ``-w`` is in the contact wrench cone.
    closure : ClosureResult
        The force-closure decision and its certificate.
    balance : ConeMembership
        Membership of ``-w`` with the contact force multipliers (or a
        separating twist-like direction when the peg moves).
    contact_forces : numpy.ndarray, shape (2, 2) or None
        Balancing forces at the two contacts when jammed (exercise 7.18).
    stats : SolverStats
        ``"nnls"`` (the closure and membership decisions) and the wall time;
        ``attempts`` lists an LP fallback of the membership test.

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> analyse_peg(peg, [0.0, -1.0, 0.0]).status.name
    'FREE'
    """

    status: Status
    wedged: bool
    jammed: bool
    closure: ClosureResult
    balance: ConeMembership
    contact_forces: FloatArray | None
    stats: SolverStats

    def __post_init__(self) -> None:
        self._freeze_arrays()


def _contacts(contacts: PegInHole | Sequence[Contact]) -> list[Contact]:
    items = list(contacts.contacts) if isinstance(contacts, PegInHole) else list(contacts)
    items = validate_contacts(items)
    if items[0].dim != 2:
        raise ValidationError("Expected planar contacts")
    return items


def analyse_peg(peg: PegInHole | Sequence[Contact], wrench: ArrayLike) -> PegAnalysis:
    """Decide wedging (force closure) and jamming (``-w`` in the contact wrench cone).

    Parameters
    ----------
    peg : PegInHole or sequence of planar Contact
    wrench : array_like, shape (3,)
        Applied wrench ``(fx, fy, n)`` on the peg (moment about the origin).

    Returns
    -------
    PegAnalysis

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> top = peg.tip + 3.0 * peg.axis  # a sideways push at the top of the peg
    >>> f = np.array([-0.5, -1.0])
    >>> analyse_peg(peg, [*f, top[0] * f[1] - top[1] * f[0]]).status.name
    'JAMMED'
    """
    start = time.perf_counter()
    items = _contacts(peg)
    w = as_vector(wrench, 3, name="wrench")
    closure = force_closure(items)
    g = wrench_matrix(items)[0].T  # rows: generators
    balance = cone_contains(g, -w)
    forces = None
    if balance.holds:
        per = []
        k = 0
        for c in items:
            gens = c.wrench_generators()
            x = balance.multipliers[k : k + gens.shape[0]]
            per.append(gens[:, :2].T @ x)
            k += gens.shape[0]
        forces = frozen_copy(np.array(per))
    if closure.holds:
        status = Status.WEDGED
    elif balance.holds:
        status = Status.JAMMED
    else:
        status = Status.FREE
    b = balance.stats
    stats = SolverStats(
        b.solver, b.status, b.iterations, time.perf_counter() - start, b.attempts,
        b.inaccurate or closure.stats.inaccurate,
    )  # fmt: skip
    return PegAnalysis(status, closure.holds, balance.holds, closure, balance, forces, stats)


@dataclass(frozen=True, slots=True, eq=False)
class JammingStrip(ArrayValue):
    """Lines of action, of one force direction, that the contacts can balance.

    A unit force ``f`` along a line with moment ``m = p x f`` about the origin
    (``p`` any point of the line) is balanced iff ``moment_low <= m <=
    moment_high``. The bounding lines pass through ``vertices`` (NaN for an
    unbounded side).

    Attributes
    ----------
    direction : numpy.ndarray, shape (2,)
        Unit force direction.
    moment_low, moment_high : float
        Bounds (``-inf``/``inf`` when unbounded; ``low > high`` when empty).
    vertices : numpy.ndarray, shape (2, 2)
        A point on the low and the high bounding line: the intersection of the
        two generator lines whose combination attains the bound.
    generators : numpy.ndarray of int, shape (2, 2)
        Indices (into the stacked contact generators) of those pairs.

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> s = jamming_strip(peg, [0.0, -1.0])
    >>> s.contains_line([0.0, 1.0])  # straight down the hole's axis
    False
    """

    direction: FloatArray
    moment_low: float
    moment_high: float
    vertices: FloatArray
    generators: np.ndarray

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def empty(self) -> bool:
        """No line of this direction can be balanced."""
        return self.moment_low > self.moment_high

    def contains_line(self, point: ArrayLike) -> bool:
        """Whether the line through ``point`` along :attr:`direction` jams."""
        p = as_vector(point, 2, name="point")
        m = planar_cross(p, self.direction)
        return bool(self.moment_low <= m <= self.moment_high)

    def jams(self, points: ArrayLike) -> BoolArray:
        """Vectorised :meth:`contains_line`: the compliance centres (rows) that jam.

        The compliance centres that avoid jamming for this force direction are
        the complement: one or two half-planes bounded by lines through
        :attr:`vertices` parallel to :attr:`direction` (figure 7.30).

        Examples
        --------
        >>> s = jamming_strip(peg_in_hole(1.0, 1.3, 1.2, mu=0.3), [-0.5, -1.0])
        >>> s.jams([[0.0, 0.0], [-2.0, 2.0]]).tolist()
        [False, True]
        """
        p = as_finite_array(points, name="points", shape=(None, 2))
        m = p[:, 0] * self.direction[1] - p[:, 1] * self.direction[0]
        return np.asarray((m >= self.moment_low) & (m <= self.moment_high), dtype=bool)


def _line_intersection(p: FloatArray, u: FloatArray, q: FloatArray, v: FloatArray) -> FloatArray:
    den = planar_cross(u, v)
    if abs(den) <= GEOMETRY_ATOL * max(float(np.linalg.norm(u) * np.linalg.norm(v)), 1.0):
        return np.asarray(p, dtype=np.float64)  # parallel lines through one point (same contact)
    t = planar_cross(q - p, v) / den
    return np.asarray(p + t * u, dtype=np.float64)


def jamming_strip(
    peg: PegInHole | Sequence[Contact], direction: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> JammingStrip:
    """The strip of balanced lines of action for an applied force of given direction (7.5).

    The balancing contact wrench ``(-f, -m)`` must lie in the cone of the
    stacked generators; its moments form an interval whose ends are attained
    by combinations of at most two generators (LP vertices). Each end is a line
    through the intersection of those two generators' lines of action.

    Parameters
    ----------
    peg : PegInHole or sequence of planar Contact
    direction : array_like, shape (2,)
        Direction of the applied force (normalised here).
    atol : float
        Tolerance of the two-generator solves.

    Returns
    -------
    JammingStrip

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> s = jamming_strip(peg, [-0.5, -1.0])
    >>> bool(s.moment_low < s.moment_high)
    True
    """
    items = _contacts(peg)
    f = as_vector(direction, 2, name="direction")
    norm = float(np.linalg.norm(f))
    if norm == 0.0:
        raise ValidationError("Expected a non-zero force direction")
    f = f / norm
    rows: list[FloatArray] = []
    points: list[FloatArray] = []
    for c in items:
        for gen in c.wrench_generators():
            rows.append(gen)
            points.append(c.point)
    g = np.array(rows)
    target = -f
    best_lo, best_hi = math.inf, -math.inf
    arg_lo = arg_hi = (-1, -1)
    n = g.shape[0]
    for i in range(n):
        for j in range(i, n):
            a = np.column_stack((g[i, :2], g[j, :2]))
            if i == j or abs(np.linalg.det(a)) <= atol:
                # one generator (or two parallel ones) along -f
                for k in {i, j}:
                    one = float(g[k, :2] @ target) / float(g[k, :2] @ g[k, :2])
                    if one >= 0 and np.allclose(one * g[k, :2], target, atol=1e3 * atol):
                        mom = one * float(g[k, 2])
                        if mom < best_lo:
                            best_lo, arg_lo = mom, (k, k)
                        if mom > best_hi:
                            best_hi, arg_hi = mom, (k, k)
                continue
            lam = np.asarray(np.linalg.solve(a, target), dtype=np.float64)
            if np.all(lam >= -atol):
                mom = float(lam[0] * g[i, 2] + lam[1] * g[j, 2])
                if mom < best_lo:
                    best_lo, arg_lo = mom, (i, j)
                if mom > best_hi:
                    best_hi, arg_hi = mom, (i, j)
    # pure couples in the cone make a side unbounded (when any line can be balanced); both
    # are decided before either bound changes, so force closure gives the whole plane
    if math.isfinite(best_lo):
        couple_up = cone_contains(g, [0.0, 0.0, 1.0]).holds
        couple_down = cone_contains(g, [0.0, 0.0, -1.0]).holds
        if couple_up:
            best_hi, arg_hi = math.inf, (-1, -1)
        if couple_down:
            best_lo, arg_lo = -math.inf, (-1, -1)
    verts = np.full((2, 2), np.nan)
    for row, (i, j) in enumerate((arg_hi, arg_lo)):
        if i >= 0:
            verts[row] = _line_intersection(points[i], g[i, :2], points[j], g[j, :2])
    # applied moment m balances contact moment -m: m in [-best_hi, -best_lo]
    return JammingStrip(
        frozen_copy(f),
        -best_hi,
        -best_lo,
        frozen_copy(verts),
        np.array([arg_hi, arg_lo], dtype=np.int64),
    )


def simunovic_point(peg: PegInHole, insertion: ArrayLike = (0.0, -1.0)) -> FloatArray:
    """Simunovic's point P: where the friction-cone edges most opposing the insertion meet.

    At each contact take the friction-cone edge with the largest component
    against the insertion direction (the friction on a peg sliding in); P is
    the intersection of their lines (figure 7.29: a vertex of the
    moment-labelling construction). The line of action of an insertion force
    through P can be balanced by the contacts, and so can every line beyond P
    on the unbounded side of the :func:`jamming_strip`; the strip's bounded
    edge passes through P in most geometries but can pass through another
    vertex of the construction (see the module notes).

    Parameters
    ----------
    peg : PegInHole
    insertion : array_like, shape (2,)
        Direction of the insertion force.

    Returns
    -------
    numpy.ndarray, shape (2,)

    Raises
    ------
    ValidationError
        A zero insertion direction, or the two edges are parallel (P is at
        infinity).

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> simunovic_point(peg).round(4).tolist()
    [-1.1485, -0.3265]
    """
    f = as_vector(insertion, 2, name="insertion")
    if not np.any(f):
        raise ValidationError("Expected a non-zero insertion direction")
    edges = []
    for c in peg.contacts:
        gens = c.wrench_generators()[:, :2]
        edges.append((c.point, gens[int(np.argmin(gens @ f / np.linalg.norm(gens, axis=1)))]))
    (p, u), (q, v) = edges
    if abs(planar_cross(u, v)) <= GEOMETRY_ATOL * float(np.linalg.norm(u) * np.linalg.norm(v)):
        raise ValidationError(
            "Expected non-parallel friction-cone edges: Simunovic's point is at infinity"
        )
    return frozen_copy(_line_intersection(p, u, q, v))


def compliance_centre_jams(
    peg: PegInHole | Sequence[Contact], direction: ArrayLike, centres: ArrayLike
) -> BoolArray:
    """Whether an insertion force along ``direction`` through each compliance centre jams.

    A compliance centre makes the force act through it (figure 7.30); each
    location is decided by cone membership of ``-(f, c x f)``.

    Parameters
    ----------
    peg : PegInHole or sequence of planar Contact
    direction : array_like, shape (2,)
    centres : array_like, shape (k, 2)

    Returns
    -------
    numpy.ndarray of bool, shape (k,)

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> top, tip = peg.tip + 3.0 * peg.axis, peg.tip
    >>> compliance_centre_jams(peg, [-0.5, -1.0], [top, tip]).tolist()
    [True, False]
    """
    items = _contacts(peg)
    f = as_vector(direction, 2, name="direction")
    if not np.any(f):
        raise ValidationError("Expected a non-zero force direction")
    f = f / float(np.linalg.norm(f))
    pts = as_finite_array(centres, name="centres", shape=(None, 2))
    g = wrench_matrix(items)[0].T
    out = np.zeros(pts.shape[0], dtype=bool)
    for k, p in enumerate(pts):
        w = np.array([f[0], f[1], p[0] * f[1] - p[1] * f[0]])
        out[k] = cone_contains(g, -w).holds
    return out


def rcc_axis_interval(
    peg: PegInHole, direction: ArrayLike, *, atol: float = GEOMETRY_ATOL
) -> tuple[float, float]:
    """Stretch ``[s_low, s_high]`` of the axis (``tip + s axis``) where a compliance centre jams.

    Outside it (e.g. near the tip, where an RCC projects the compliance
    centre) the insertion force cannot be balanced. Returns ``(inf, -inf)``
    when no point of the axis jams and ``(-inf, inf)`` when every one does.

    Parameters
    ----------
    peg : PegInHole
    direction : array_like, shape (2,)
        Direction of the insertion force.
    atol : float
        Tolerance of the strip computation and of a force parallel to the axis.

    Returns
    -------
    tuple of float
        ``(s_low, s_high)``; ``(-inf, inf)`` for a wedged peg.

    Examples
    --------
    >>> peg = peg_in_hole(1.0, 1.3, 1.2, mu=0.3)
    >>> lo, hi = rcc_axis_interval(peg, [-0.5, -1.0])
    >>> bool(0.0 < lo < 3.0 < hi)
    True
    """
    strip = jamming_strip(peg, direction, atol=atol)
    f = strip.direction
    m0 = planar_cross(peg.tip, f)
    rate = planar_cross(peg.axis, f)
    if strip.empty:
        return math.inf, -math.inf
    if abs(rate) <= atol:
        inside = strip.moment_low <= m0 <= strip.moment_high
        return (-math.inf, math.inf) if inside else (math.inf, -math.inf)
    a = (strip.moment_low - m0) / rate
    b = (strip.moment_high - m0) / rate
    return (min(a, b), max(a, b))
