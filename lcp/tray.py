"""Quasidynamic tray tilting: moving an allen wrench into the corner of a tray (section 10.1).

Mason 2001, section 10.1, figures 10.1-10.4. A tray with a left wall
(``x >= 0``) and a bottom wall (``y >= 0``) is tilted; the tray's floor is
frictionless, so the only load in the tray's plane is gravity's component
``g sin(tilt) (cos phi, sin phi)`` through the centre of mass, where ``phi`` is
the *tilt direction* (the downhill direction in the tray plane; ``phi = pi``
points at the left wall, ``3 pi / 2`` at the bottom wall). Quasidynamic
analysis (the body starts at rest, velocities stay negligible) makes the
contact mode a function of ``phi`` alone: a mode is produced by the tilt
directions whose gravity wrench lies in the mode's cone of applied wrenches
(:func:`mechmanip.lcp.modes.mode_wrench_cone`), i.e. the cone's intersection
with the plane of forces through the centre of mass (the book's moment
labelling with the centre-of-mass point added, figure 10.2).

The allen wrench (:func:`allen_wrench`, a :class:`mechmanip.RigidBody` whose
shape is the :class:`~mechmanip.geometry.Polygon` of its outline,
:func:`allen_wrench_outline`) is an L of uniform thickness: a long
leg lying along the bottom wall and a short leg standing up at its left end,
so that sliding left brings the short leg flush against the left wall (the
"short end aligned with the wall" of figure 10.1). Its outer elbow is
chamfered (a real wrench's bend is rounded), so in the corner it touches the
walls at four distinct points, numbered counter-clockwise around the wrench as
in figure 8.8:

1. top of the short leg on the left wall, ``(0, short)``;
2. bottom of the short leg on the left wall, ``(0, chamfer)``;
3. the elbow on the bottom wall, ``(chamfer, 0)``;
4. the tip of the long leg on the bottom wall, ``(long, 0)``.

Against the bottom wall alone it touches at contacts 3 and 4 (mode strings
of two letters in that order). The contacts of a start are the outline's
vertices on the walls (:func:`tray_contacts`), so any polygonal body placed in
the corner works the same way; :func:`tray_body` is the body at a start with
those contacts, for :mod:`mechmanip.lcp.modes`. Letters follow :mod:`mechmanip.lcp.modes`:
on the left wall ``l`` is up and ``r`` down; on the bottom wall ``l`` is
toward the corner and ``r`` away.

Examples
--------
>>> from mechmanip.lcp.tray import allen_wrench, tilt_mode_map
>>> tilt_mode_map(allen_wrench(), "corner").modes
('ffff', 'llss', 'ssrr', 'ssss')
"""

from __future__ import annotations

import itertools
import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.errors import ValidationError
from mechmanip.geometry import Polygon
from mechmanip.lcp.dynamics import HalfSpace, Simulator, Trajectory
from mechmanip.lcp.mode_arrangement import contact_mode_arrangement
from mechmanip.lcp.mode_cones import mode_wrench_cone
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import GEOMETRY_ATOL, MODE_ATOL, TILT_CORNER_ATOL
from mechmanip.typing import FloatArray
from mechmanip.validation import as_positive, as_real, frozen_copy

__all__ = [
    "STARTS",
    "TiltModeMap",
    "TiltPlan",
    "TiltSimulation",
    "allen_wrench",
    "allen_wrench_outline",
    "simulate_tilt",
    "tilt_mode_map",
    "tilt_plan",
    "tray_body",
    "tray_contacts",
    "tray_outline",
]

#: The two starting configurations of figure 10.4.
STARTS: tuple[str, ...] = ("corner", "wall")

#: Standard gravity (m/s^2).
G = 9.81


def allen_wrench_outline(
    long: float = 0.09, short: float = 0.03, thickness: float = 0.006, chamfer: float = 0.002
) -> Polygon:
    """The outline of the L-shaped allen wrench in the corner of the tray (7 vertices).

    The long leg lies along the bottom wall (``y = 0``), the short leg stands
    against the left wall (``x = 0``), and the outer elbow is cut by a chamfer
    (counter-clockwise from the elbow on the bottom wall).

    Parameters
    ----------
    long, short : float
        Outer lengths of the legs, ``short <= long``.
    thickness : float
        Bar thickness, ``thickness < short``.
    chamfer : float
        The elbow's chamfer, ``chamfer < thickness``.

    Returns
    -------
    mechmanip.geometry.Polygon

    Raises
    ------
    ValidationError
        Unless ``0 < chamfer < thickness < short <= long``.

    Examples
    --------
    >>> allen_wrench_outline(3.0, 2.0, 1.0, 0.5).vertices.tolist()[:3]
    [[0.5, 0.0], [3.0, 0.0], [3.0, 1.0]]
    """
    a = as_positive(long, name="long")
    b = as_positive(short, name="short")
    t = as_positive(thickness, name="thickness")
    c = as_positive(chamfer, name="chamfer")
    if not (c < t < b <= a):
        raise ValidationError(
            f"Expected chamfer < thickness < short <= long, got {c:g}, {t:g}, {b:g}, {a:g}"
        )
    return Polygon([[c, 0.0], [a, 0.0], [a, t], [t, t], [t, b], [0.0, b], [0.0, c]])


def allen_wrench(
    long: float = 0.09,
    short: float = 0.03,
    thickness: float = 0.006,
    chamfer: float = 0.002,
    *,
    mass: float = 1.0,
    mu: float = 0.25,
) -> RigidBody:
    """The allen wrench of figures 8.8-8.9 and 10.1-10.4 (dimensions in metres).

    A uniform :class:`mechmanip.RigidBody` whose shape is
    :func:`allen_wrench_outline` in the corner position, centre of mass its
    centroid and inertia ``Polygon.inertia(mass)``. Defaults: a 90 mm long
    leg, 30 mm short leg, 6 mm bar and a 2 mm chamfer at the elbow; friction
    0.25 against the walls (the book's exercise 8.13 uses the same
    coefficient); mass 1 (quasidynamic answers do not depend on it).

    Examples
    --------
    >>> w = allen_wrench()
    >>> w.shape.vertices.shape, w.mu, bool(w.com[0] > w.com[1] > 0)
    ((7, 2), 0.25, True)
    """
    outline = allen_wrench_outline(long, short, thickness, chamfer)
    return RigidBody.from_shape(outline, mass=mass, mu=mu, name="allen wrench")


def AllenWrench(  # the deprecated class name, kept callable for one release
    long: float,
    short: float,
    thickness: float,
    chamfer: float,
    mass: float = 1.0,
    mu: float = 0.25,
) -> RigidBody:
    """Deprecated: :func:`allen_wrench` (a :class:`mechmanip.RigidBody`).

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", DeprecationWarning)
    ...     w = AllenWrench(0.09, 0.03, 0.006, 0.002)
    >>> w.name
    'allen wrench'
    """
    warnings.warn(
        "mechmanip.lcp.tray.AllenWrench is deprecated; use allen_wrench(...), a "
        "mechmanip.RigidBody (the old name goes in the next release)",
        DeprecationWarning,
        stacklevel=2,
    )
    return allen_wrench(long, short, thickness, chamfer, mass=mass, mu=mu)


def tray_outline(body: RigidBody) -> Polygon:
    """The polygonal outline of a body for the tray (its shape), checked.

    Raises
    ------
    ValidationError
        For anything but a planar :class:`mechmanip.RigidBody` with a Polygon shape.

    Examples
    --------
    >>> tray_outline(allen_wrench()).vertices.shape
    (7, 2)
    """
    if not isinstance(body, RigidBody) or not isinstance(body.shape, Polygon):
        raise ValidationError(
            f"Expected a planar RigidBody with a Polygon shape, got {type(body).__name__}"
        )
    return body.shape


def tray_contacts(
    body: RigidBody, start: str = "corner", offset: float = 0.0
) -> tuple[Contact, ...]:
    """The wall contacts of a polygonal body in the tray at a start (the outline's wall vertices).

    The body's outline must rest in the corner (its smallest ``x`` and ``y``
    are 0). ``"corner"``: the vertices on the left wall (top to bottom, normal
    ``+x``), then those on the bottom wall (left to right, normal ``+y``);
    ``"wall"``: the outline shifted ``offset`` to the right, touching the
    bottom wall only. Friction is the body's ``mu``.

    Parameters
    ----------
    body : RigidBody
        Planar, with a :class:`~mechmanip.geometry.Polygon` shape in the corner.
    start : {"corner", "wall"}
    offset : float
        Shift to the right (0 in the corner).

    Returns
    -------
    tuple of Contact

    Raises
    ------
    ValidationError
        For an unknown start, an offset in the corner, or a body that does not
        rest in the corner.

    Examples
    --------
    >>> [c.point.round(6).tolist() for c in tray_contacts(allen_wrench(), "wall", 0.1)]
    [[0.102, 0.0], [0.19, 0.0]]
    """
    if start not in STARTS:
        raise ValidationError(f"Expected start in {STARTS}, got {start!r}")
    dx = as_real(offset, name="offset")
    if start == "corner" and dx != 0.0:
        raise ValidationError("Expected offset = 0 in the corner")
    v = tray_outline(body).vertices
    tol = GEOMETRY_ATOL * float(np.ptp(v, axis=0).max())
    if abs(float(v[:, 0].min())) > tol or abs(float(v[:, 1].min())) > tol:
        raise ValidationError(
            "Expected the body's outline to rest in the corner (min x = min y = 0)"
        )
    left, up = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    on_bottom = v[np.abs(v[:, 1]) <= tol]
    bottom = tuple(
        Contact([p[0] + dx, 0.0], up, mu=body.mu) for p in on_bottom[np.argsort(on_bottom[:, 0])]
    )
    if start == "wall":
        return bottom
    on_left = v[np.abs(v[:, 0]) <= tol]
    return (
        *(Contact([0.0, p[1]], left, mu=body.mu) for p in on_left[np.argsort(-on_left[:, 1])]),
        *bottom,
    )


def tray_body(body: RigidBody, start: str = "corner", offset: float = 0.0) -> RigidBody:
    """The body at a start, with its wall contacts, for :mod:`mechmanip.lcp.modes`.

    The shape and centre of mass are shifted by ``offset`` along the bottom
    wall (wall start); the contacts are :func:`tray_contacts`.

    Examples
    --------
    >>> len(tray_body(allen_wrench(), "corner").contacts)
    4
    """
    contacts = tray_contacts(body, start, offset)
    shift = np.array([float(offset), 0.0])
    return RigidBody(
        body.mass, body.inertia, tray_outline(body).transformed(0.0, shift), com=body.com + shift,
        mu=body.mu, contacts=contacts, name=body.name,
    )  # fmt: skip


def _cone_arc(vectors: FloatArray, atol: float) -> tuple[float, float] | None:
    """The arc ``(start, width)`` of directions of the 2D cone generated by ``vectors``."""
    v = vectors[np.linalg.norm(vectors, axis=1) > atol * float(np.abs(vectors).max(initial=1.0))]
    if v.shape[0] == 0:
        return None
    ang = np.sort(np.mod(np.arctan2(v[:, 1], v[:, 0]), 2 * math.pi))
    gaps = np.diff(np.concatenate((ang, [ang[0] + 2 * math.pi])))
    i = int(np.argmax(gaps))
    if gaps[i] < math.pi - atol:
        return 0.0, 2 * math.pi  # no gap of a half-turn: every direction
    start = float(ang[(i + 1) % ang.shape[0]])
    width = 2 * math.pi - float(gaps[i])
    return start, width


@dataclass(frozen=True, slots=True)
class TiltModeMap:
    """Which tilt directions produce which contact modes from a start (figures 10.3-10.4).

    Attributes
    ----------
    start : str
        ``"corner"`` or ``"wall"``.
    arcs : tuple of (str, float, float)
        ``(mode, start, width)``: the mode is produced by the tilt directions
        ``phi`` in the open arc from ``start`` counter-clockwise by ``width``
        (radians, ``start`` in ``[0, 2 pi)``). Modes that no tilt produces are
        absent; arcs of zero width (single directions) are dropped.

    Examples
    --------
    >>> m = tilt_mode_map(allen_wrench(), "corner")
    >>> m.modes_at(5 * 3.14159 / 4)      # downhill into the corner: it stays
    ('ffff',)
    """

    start: str
    arcs: tuple[tuple[str, float, float], ...]

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes that some tilt direction produces, sorted."""
        return tuple(sorted({a[0] for a in self.arcs}))

    def modes_at(self, phi: float) -> tuple[str, ...]:
        """The modes the tilt direction ``phi`` produces (several: indeterminate).

        Examples
        --------
        >>> tilt_mode_map(allen_wrench(), "wall").modes_at(3.5)   # down and toward the corner
        ('ll',)
        """
        p = float(phi) % (2 * math.pi)
        out = []
        for mode, a, w in self.arcs:
            d = (p - a) % (2 * math.pi)
            if 0.0 < d < w or w >= 2 * math.pi:
                out.append(mode)
        return tuple(sorted(out))


def tilt_mode_map(
    wrench: RigidBody, start: str = "corner", *, atol: float = MODE_ATOL
) -> TiltModeMap:
    """Map tilt directions to contact modes for the wrench at rest in a start (10.1).

    For every kinematically feasible mode (and the mode of rest), the cone of
    applied wrenches that produce it (:func:`mechmanip.lcp.modes.mode_wrench_cone`)
    is cut by the plane of gravity wrenches, the forces through the centre of
    mass (moment about it zero); the cut is a planar cone of forces, i.e. an arc
    of tilt directions.

    Parameters
    ----------
    wrench : RigidBody
        A polygonal body resting in the corner (e.g. :func:`allen_wrench`).
    start : {"corner", "wall"}
    atol : float

    Returns
    -------
    TiltModeMap

    References
    ----------
    Mason 2001, section 10.1, figures 10.2-10.4.

    Examples
    --------
    >>> tilt_mode_map(allen_wrench(), "wall").modes
    ('ff', 'll', 'rr', 'ss')
    """
    body = tray_body(wrench, start)
    c = body.com
    ell = np.array([c[1], -c[0], 1.0])  # moment about the centre of mass
    arr = contact_mode_arrangement(body.contacts, atol=atol)
    modes = sorted({*arr.modes, "f" * len(body.contacts)})
    arcs = []
    for mode in modes:
        g = mode_wrench_cone(body, mode, arrangement=arr, atol=atol).generators
        g = g / np.linalg.norm(g, axis=1)[:, None]
        lv = g @ ell
        pos, neg = g[lv > atol], g[lv < -atol]
        cut = [g[np.abs(lv) <= atol, :2]]
        if pos.shape[0] and neg.shape[0]:
            lp, ln = pos @ ell, neg @ ell
            comb = -ln[None, :, None] * pos[:, None, :] + lp[:, None, None] * neg[None, :, :]
            cut.append(comb.reshape(-1, 3)[:, :2])
        arc = _cone_arc(np.vstack(cut), 1e3 * atol)
        if arc is not None and arc[1] > 1e3 * atol:
            arcs.append((mode, *arc))
    return TiltModeMap(start, tuple(arcs))


@dataclass(frozen=True, slots=True)
class TiltPlan(Decision):
    """A range of tilt directions that brings the wrench into the corner from either start.

    Attributes
    ----------
    status : Status
        ``FOUND`` (alias of ``HOLDS``: :attr:`holds`) or ``NO_PATH`` (alias of
        ``FAILS``: no tilt direction works from both starts).
    start, width : float
        The open arc of tilt directions (radians, counter-clockwise from ``start``)
        in which the wrench against the bottom wall slides toward the corner
        (mode ``"ll"`` only) and the wrench in the corner stays (``"ffff"`` only);
        ``nan`` and 0 when there is none.
    maps : tuple of TiltModeMap
        The corner and wall maps it was built from (the proof: every direction
        of the arc has exactly those modes in both).
    stats : SolverStats
        ``solver="cone-cut"`` (closed form: no iterative solver runs), its
        answer, and the seconds of the whole plan.

    Examples
    --------
    >>> plan = tilt_plan(allen_wrench())
    >>> plan.status, bool(3.14159 < plan.direction < 3 * 3.14159 / 2)
    (<Status.HOLDS: 'holds'>, True)
    """

    status: Status
    start: float
    width: float
    maps: tuple[TiltModeMap, TiltModeMap]
    stats: SolverStats

    @property
    def direction(self) -> float:
        """The middle of the range."""
        return (self.start + 0.5 * self.width) % (2 * math.pi)

    def contains(self, phi: float) -> bool:
        """Whether the tilt direction ``phi`` is in the range.

        Examples
        --------
        >>> tilt_plan(allen_wrench()).contains(0.0)
        False
        """
        if not self.holds:
            return False
        return 0.0 < (float(phi) - self.start) % (2 * math.pi) < self.width


def tilt_plan(wrench: RigidBody) -> TiltPlan:
    """The widest arc of tilt directions that moves the wrench into the corner from both starts.

    Combines the corner and wall maps (figure 10.4's combined map): a direction
    works when the corner start gives only ``"ffff"`` (it stays) and the wall
    start gives only ``"ll"`` (it slides along the bottom wall toward the
    corner, where it then stays). The range's end points are end points of the
    maps' arcs.

    Parameters
    ----------
    wrench : RigidBody
        A polygonal body resting in the corner with four wall contacts there
        and two against the bottom wall (e.g. :func:`allen_wrench`).

    Returns
    -------
    TiltPlan
        ``NO_PATH`` (a ``FAILS`` status) when no tilt direction works, e.g. a
        wrench too tall to slide without tipping.

    Examples
    --------
    >>> plan = tilt_plan(allen_wrench())
    >>> bool(plan.width > 0.5), plan.contains(plan.direction)
    (True, True)
    """
    clock = time.perf_counter()
    corner, wall = tilt_mode_map(wrench, "corner"), tilt_mode_map(wrench, "wall")
    ends = sorted(
        {0.0}
        | {a[1] % (2 * math.pi) for m in (corner, wall) for a in m.arcs}
        | {(a[1] + a[2]) % (2 * math.pi) for m in (corner, wall) for a in m.arcs}
    )
    ends.append(2 * math.pi)
    good: list[tuple[float, float]] = []
    for a, b in itertools.pairwise(ends):
        if b - a <= 0.0:
            continue
        mid = 0.5 * (a + b)
        if corner.modes_at(mid) == ("ffff",) and wall.modes_at(mid) == ("ll",):
            if good and abs(good[-1][0] + good[-1][1] - a) < GEOMETRY_ATOL:
                good[-1] = (good[-1][0], good[-1][1] + b - a)
            else:
                good.append((a, b - a))
    if not good:
        stats = SolverStats("cone-cut", "no common arc", 0, time.perf_counter() - clock)
        return TiltPlan(Status.NO_PATH, math.nan, 0.0, (corner, wall), stats)
    wraps = abs(good[-1][0] + good[-1][1] - 2 * math.pi) < GEOMETRY_ATOL
    if len(good) > 1 and good[0][0] == 0.0 and wraps:
        first = good.pop(0)
        good[-1] = (good[-1][0], good[-1][1] + first[1])
    best = max(good, key=lambda s: s[1])
    stats = SolverStats("cone-cut", "common arc", 0, time.perf_counter() - clock)
    return TiltPlan(Status.FOUND, best[0], best[1], (corner, wall), stats)


@dataclass(frozen=True, slots=True, eq=False)
class TiltSimulation(ArrayValue):
    """A time-stepped run of the tilted tray and whether the wrench ended in the corner.

    Attributes
    ----------
    start : str
    direction : float
        Tilt direction ``phi`` (radians).
    final_pose : numpy.ndarray, shape (3,)
        ``(x, y, theta)`` of the centre of mass at the end.
    corner_pose : numpy.ndarray, shape (3,)
        The pose of the wrench in the corner.
    in_corner : bool
        Final pose within ``atol`` of the corner pose (positions; angle within
        ``atol / extent``, the outline's extent) and speed below ``atol`` per
        second.
    trajectory : Trajectory

    Examples
    --------
    >>> run = simulate_tilt(allen_wrench(), "corner", 5 * 3.14159 / 4, duration=0.05)
    >>> run.in_corner
    True
    """

    start: str
    direction: float
    final_pose: FloatArray
    corner_pose: FloatArray
    in_corner: bool
    trajectory: Trajectory


def simulate_tilt(
    wrench: RigidBody,
    start: str,
    direction: float,
    *,
    tilt: float = 0.2,
    offset: float = 0.05,
    duration: float = 0.6,
    h: float = 2e-3,
    atol: float = TILT_CORNER_ATOL,
    tolerance: float | None = None,
) -> TiltSimulation:
    """Simulate the tilted tray with :class:`mechmanip.lcp.Simulator` (Stewart-Trinkle).

    The walls are half-spaces ``x >= 0`` and ``y >= 0`` with the wrench's
    friction; gravity in the tray plane is ``g sin(tilt)`` along ``direction``.
    The wrench starts at rest in the corner or ``offset`` to the right along the
    bottom wall, and is stepped for ``duration`` seconds (full dynamics with
    inelastic wall impacts, not the quasidynamic idealisation).

    Parameters
    ----------
    wrench : RigidBody
        A polygonal body resting in the corner (e.g. :func:`allen_wrench`).
    start : {"corner", "wall"}
    direction : float
        Tilt direction ``phi`` (radians).
    tilt : float
        Tilt of the tray from horizontal (radians).
    offset : float
        Distance from the corner of the wall start (m).
    duration, h : float
        Simulated time and time step (s).
    atol : float
        Distance (m) within which the final pose counts as in the corner.
    tolerance : float, optional
        Deprecated spelling of ``atol``.

    Returns
    -------
    TiltSimulation

    Examples
    --------
    >>> plan = tilt_plan(allen_wrench())
    >>> simulate_tilt(allen_wrench(), "wall", plan.direction).in_corner
    True
    """
    if start not in STARTS:
        raise ValidationError(f"Expected start in {STARTS}, got {start!r}")
    phi = as_real(direction, name="direction")
    g = G * math.sin(as_real(tilt, name="tilt"))
    if tolerance is not None:
        warnings.warn(
            "simulate_tilt(tolerance=...) is deprecated; use atol= "
            "(the old keyword goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        atol = tolerance
    extent = float(np.ptp(tray_outline(wrench).vertices, axis=0).max())
    walls = [HalfSpace([1.0, 0.0], 0.0, mu=wrench.mu), HalfSpace([0.0, 1.0], 0.0, mu=wrench.mu)]
    sim = Simulator([wrench], walls, h=h, gravity=[g * math.cos(phi), g * math.sin(phi)])
    corner = np.array([wrench.com[0], wrench.com[1], 0.0])
    dx = 0.0 if start == "corner" else as_positive(offset, name="offset")
    sim.place(0, corner + np.array([dx, 0.0, 0.0]))
    run = sim.run(duration)
    final = np.array(run.poses[-1, 0])
    speed = float(np.linalg.norm(run.velocities[-1, 0, :2]))
    err = np.abs(final - corner)
    tol = as_positive(atol, name="atol")
    ok = bool(err[0] <= tol and err[1] <= tol and err[2] * extent <= tol and speed <= tol)
    return TiltSimulation(start, phi, frozen_copy(final), frozen_copy(corner), ok, run)
