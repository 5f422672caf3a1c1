"""Planning stable pushes with NHP (Mason 2001, section 7.3, figure 7.20; Lynch and Mason 1996).

A pusher holds an edge of a polygonal slider. Every pusher rotation centre in
the stable pushing region (:func:`mechmanip.convex.pushing.stable_pushing_region`,
figure 7.19) moves the slider rigidly with the pusher, whatever the support
distribution inside the support region (with the given centre of friction).
So the pusher and the slider move as one rigid body, and the slider's pose
``(x, y, theta)`` in the world is planned directly:

* :func:`stable_push_actions` picks a few centres of the region (the sharpest
  and the gentlest turn of each sense within a radius bound, optionally some
  in between) and the straight push, as :class:`PushAction` objects wrapping
  :class:`mechmanip.planning.search.Action`;
* :func:`plan_stable_pushes` runs Barraquand and Latombe's NHP
  (:func:`mechmanip.planning.search.nonholonomic_planner`) with these actions
  among polygonal obstacles and returns a :class:`PushPlan` whose certificate
  (every used centre re-tested in the region, the path re-integrated from
  the actions, collision freedom re-checked with shapely at a finer
  sampling, the goal reached) is checked before return.

Poses are ``(x, y, theta)`` of the slider frame in the world; a centre is an
oriented point in the slider frame (sign +1: counter-clockwise turning). The
pusher frame has its origin at the contact edge's midpoint, its x-axis along
the edge and its y-axis along the pushing normal, so a line pusher with face
``[[-L/2, 0], [L/2, 0]]`` in that frame (see :func:`simulate_pushing`) holds
the edge.

Examples
--------
>>> from mechmanip.planning.push_planning import plan_stable_pushes
>>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
>>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 8, 0], dt=1.0)
>>> plan.holds, plan.status, [(a.name, d) for a, d in plan.segments]
(True, <Status.HOLDS: 'holds'>, [('straight', 8.0)])
"""

from __future__ import annotations

import itertools
import math
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import shapely
from scipy.linalg import expm

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.convex.push_simulation import as_slider_polygon
from mechmanip.convex.stable_pushing import StablePushingRegion, stable_pushing_region
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.geometry import Polygon, perp
from mechmanip.planar import OrientedPoint
from mechmanip.planning.cspace import Geometry, obstacle_geometry, place_polygon
from mechmanip.planning.search import Action, collision_checker, nonholonomic_planner
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.tolerances import (
    GEOMETRY_ATOL,
    PUSH_ACTION_MARGIN,
    PUSH_PLAN_ANGLE_ATOL,
    PUSH_PLAN_CHECK_RTOL,
    PUSH_PLAN_GOAL_RTOL,
    PUSH_PLAN_MAX_ITERATIONS,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_friction, as_positive, as_vector, frozen_copy

__all__ = [
    "PushAction",
    "PushPlan",
    "plan_stable_pushes",
    "stable_push_actions",
]


def _advance(q: FloatArray, twist: FloatArray, t: float) -> FloatArray:
    """The pose reached from ``q`` by the constant body twist ``twist`` for time ``t`` (exact)."""
    th = float(q[2])
    c, s = math.cos(th), math.sin(th)
    w = float(twist[2])
    if abs(w * t) <= PUSH_PLAN_ANGLE_ATOL:
        v = twist[:2] * t
        return np.array([q[0] + c * v[0] - s * v[1], q[1] + s * v[0] + c * v[1], th])
    # body-fixed centre (where the body velocity vanishes), placed in the world
    sb = np.array([-twist[1] / w, twist[0] / w])
    sw = q[:2] + np.array([c * sb[0] - s * sb[1], s * sb[0] + c * sb[1]])
    ang = w * t
    ca, sa = math.cos(ang), math.sin(ang)
    d = q[:2] - sw
    return np.array([sw[0] + ca * d[0] - sa * d[1], sw[1] + sa * d[0] + ca * d[1], th + ang])


@dataclass(frozen=True, slots=True, eq=False)
class PushAction(ArrayValue):
    """One stable push: the slider turns about a body-fixed centre (or translates).

    Attributes
    ----------
    name : str
        ``"straight"``, ``"ccw0"``, ``"ccw1"``, ... or ``"cw0"``, ... (index 0 is
        the sharpest turn of that sense).
    center : OrientedPoint
        The rotation centre in the slider frame (a point at infinity for a
        translation).
    twist : numpy.ndarray, shape (3,)
        The slider's body twist ``(vx, vy, omega)``, scaled so that the contact
        edge's midpoint moves at ``speed``.
    speed : float
        Pusher speed at the contact midpoint.
    action : Action
        The NHP action: ``step(q, t)`` moves the slider pose ``q`` by the twist
        for time ``t`` exactly; cost per unit time ``speed`` (pusher path length).

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> from mechmanip.convex.stable_pushing import stable_pushing_region
    >>> acts = stable_push_actions(stable_pushing_region(rect[:2], [0, 1], 0.5, rect))
    >>> straight = acts[0]
    >>> straight.name, straight.action.step(np.zeros(3), 2.0).round(12) + 0.0
    ('straight', array([0., 2., 0.]))
    """

    name: str
    center: OrientedPoint
    twist: FloatArray
    speed: float
    action: Action

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def turning_radius(self) -> float:
        """Distance from the contact midpoint to the centre (``inf`` for a translation).

        Examples
        --------
        >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
        >>> from mechmanip.convex.stable_pushing import stable_pushing_region
        >>> acts = stable_push_actions(stable_pushing_region(rect[:2], [0, 1], 0.5, rect))
        >>> acts[0].turning_radius
        inf
        """
        w = float(self.twist[2])
        return math.inf if w == 0.0 else self.speed / abs(w)


def _make_action(name: str, twist: FloatArray, speed: float, center: OrientedPoint) -> PushAction:
    tw = frozen_copy(np.asarray(twist, dtype=np.float64))

    def step(q: FloatArray, t: float) -> FloatArray:
        return _advance(np.asarray(q, dtype=np.float64), tw, t)

    return PushAction(name, center, tw, speed, Action(name, step, speed))


def _rotation_action(
    name: str, point: FloatArray, sign: int, mid: FloatArray, speed: float
) -> PushAction:
    r = float(np.linalg.norm(point - mid))
    w = sign * speed / r
    twist = np.array([w * point[1], -w * point[0], w])
    return _make_action(
        name, twist, speed, OrientedPoint.finite(float(point[0]), float(point[1]), sign=sign)
    )


def stable_push_actions(
    region: StablePushingRegion,
    *,
    count: int = 2,
    speed: float = 1.0,
    max_radius: float | None = None,
    margin: float = PUSH_ACTION_MARGIN,
    straight: bool = True,
    axle: ArrayLike | None = None,
) -> tuple[PushAction, ...]:
    """A small set of NHP actions from a stable pushing region (section 7.3).

    As in the book ("the sharpest turning radius to the left, the sharpest
    turning radius to the right, and straight"), for each rotation sense the
    union of the region's pieces of that sense is cut to the disc of radius
    ``max_radius`` about the contact midpoint ``m`` and shrunk by
    ``margin * L`` (``L`` the contact length) so that every chosen centre is
    strictly inside. Then ``count`` centres are taken: the point nearest to
    ``m`` (sharpest turn), the farthest (gentlest turn, for ``count >= 2``),
    and for ``count > 2`` points at evenly spaced distances in between (the
    midpoint of the region's arc at that distance). The straight push
    translates along the pushing normal if that translation is stable, else
    along the middle of the stable translation directions. Each action
    moves the slider as a rigid body about its body-fixed centre with the
    contact midpoint at ``speed``.

    Parameters
    ----------
    region : StablePushingRegion
    count : int
        Centres per rotation sense (default 2; 0 gives only the straight push).
    speed : float
        Pusher speed at the contact midpoint.
    max_radius : float, optional
        Largest turning radius; default half the region's clipping extent.
    margin : float
        Inward offset of the centres, as a fraction of the contact length.
    straight : bool
        Include the straight push (if any translation is stable).
    axle : array_like, shape (2, 2), optional
        ``(point, direction)`` of a line in the slider frame on which the
        centres must lie: the rear axle of a wheeled pusher rigidly holding
        the slider (figure 7.20). The region's pieces are then cut to this
        line ("a line segment in the oriented plane"), and the straight push
        is the translation perpendicular to the axle (towards the slider), if
        stable.

    Returns
    -------
    tuple of PushAction
        Straight push first, then ``ccw0..`` and ``cw0..`` by increasing radius.
        Empty if the region is empty.

    Examples
    --------
    >>> from mechmanip.convex.stable_pushing import stable_pushing_region
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> acts = stable_push_actions(stable_pushing_region(rect[:2], [0, 1], 0.5, rect))
    >>> [a.name for a in acts]
    ['straight', 'ccw0', 'ccw1', 'cw0', 'cw1']
    >>> round(acts[1].turning_radius, 2) == round(acts[3].turning_radius, 2)  # symmetric
    True
    """
    if not isinstance(region, StablePushingRegion):
        raise ValidationError(f"Expected a StablePushingRegion, got {type(region).__name__}")
    if isinstance(count, bool) or not isinstance(count, int | np.integer) or count < 0:
        raise ValidationError(f"Expected count as a non-negative integer, got {count!r}")
    v = as_positive(speed, name="speed")
    seg = region.contact_segment
    mid = 0.5 * (seg[0] + seg[1])
    length = float(np.linalg.norm(seg[1] - seg[0]))
    rmax = 0.5 * region.extent if max_radius is None else as_positive(max_radius, name="max_radius")
    inset = as_positive(margin, name="margin") * length
    out: list[PushAction] = []
    line = None
    if axle is not None:
        ax_ = as_finite_array(axle, name="axle", shape=(2, 2))
        dirn = ax_[1] / as_positive(float(np.linalg.norm(ax_[1])), name="axle direction length")
        reach = 4.0 * (rmax + float(np.linalg.norm(ax_[0] - mid)))
        line = shapely.LineString([ax_[0] - reach * dirn, ax_[0] + reach * dirn])
    if straight and region.translation_angles is not None:
        n = region.normal
        if line is not None:
            head = np.array([-dirn[1], dirn[0]])
            n = head if float(head @ n) >= 0 else -head
        w = np.array([-n[1], n[0]])
        if not region.contains(OrientedPoint.at_infinity(w)) and line is None:
            lo, hi = region.translation_angles
            ang = 0.5 * (lo + hi)
            n = np.array([math.cos(ang), math.sin(ang)])
            w = np.array([-n[1], n[0]])
        if region.contains(OrientedPoint.at_infinity(w)):
            twist = np.array([v * n[0], v * n[1], 0.0])
            out.append(_make_action("straight", twist, v, OrientedPoint.at_infinity(w)))
    centre = shapely.Point(mid)
    disc = centre.buffer(rmax, quad_segs=64)
    for sign, tag in ((1, "ccw"), (-1, "cw")):
        polys = [shapely.Polygon(p) for s, p in region.pieces if s == sign]
        if not polys or count == 0:
            continue
        usable = shapely.unary_union(polys).intersection(disc).buffer(-inset, join_style="mitre")
        if line is not None:
            usable = usable.intersection(line)
        if usable.is_empty:
            continue
        near = np.array(shapely.get_coordinates(shapely.shortest_line(usable, centre))[0])
        boundary = np.array(shapely.get_coordinates(usable))
        far = boundary[int(np.argmax(np.linalg.norm(boundary - mid, axis=1)))]
        r0, r1 = float(np.linalg.norm(near - mid)), float(np.linalg.norm(far - mid))
        points = [near] if count == 1 or r1 - r0 <= GEOMETRY_ATOL else [near, far]
        if count > 2 and len(points) == 2:
            for r in np.linspace(r0, r1, count)[1:-1]:
                arcs = usable.intersection(centre.buffer(float(r), quad_segs=256).exterior)
                if arcs.is_empty:
                    continue
                parts = list(getattr(arcs, "geoms", [arcs]))
                best = max(parts, key=lambda g: g.length)
                pick = best.interpolate(0.5, normalized=True) if best.length > 0 else best
                points.insert(-1, np.array(shapely.get_coordinates(pick)[0]))
        chosen = [
            p
            for p in points
            if region.contains(OrientedPoint.finite(float(p[0]), float(p[1]), sign=sign))
        ]
        for j, p in enumerate(chosen):
            out.append(_rotation_action(f"{tag}{j}", p, sign, mid, v))
    return tuple(out)


@dataclass(frozen=True, slots=True, eq=False)
class PushPlan(ArrayValue, Decision):
    """A stable pushing plan and its re-checked certificate (a result :class:`Decision`).

    Attributes
    ----------
    status : Status
        ``FOUND`` (the alias of ``HOLDS``; :attr:`holds` is the decision),
        ``NO_PATH`` (``FAILS``: no stable push, or the search was exhausted),
        ``START_IN_COLLISION``, ``GOAL_IN_COLLISION`` or ``LIMIT``.
    path : numpy.ndarray, shape (k, 3)
        The certificate: slider poses at the NHP nodes (empty unless FOUND).
    pusher_path : numpy.ndarray, shape (k, 3)
        Poses of the pusher frame (origin at the contact midpoint, x along
        the edge, y along the pushing normal).
    segments : tuple of (PushAction, float)
        Maximal runs of one action and their durations.
    actions : tuple of PushAction
        The action set searched.
    region : StablePushingRegion
    slider : numpy.ndarray, shape (m, 2)
        The slider polygon (slider frame).
    pusher_offset : numpy.ndarray, shape (3,)
        The pusher frame's pose in the slider frame.
    dt : float
    cost : float
        NHP cost (pusher path length plus switch penalties).
    clearance : float
        Least distance from the slider (at the finer sampling) to an obstacle
        (``inf`` without obstacles; 0 unless FOUND).
    stats : SolverStats
        ``solver="nhp"``, the planner's status word, ``iterations`` its
        expansions, ``seconds`` the whole planning with the re-check.

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 4, 0], dt=1.0)
    >>> plan.holds, plan.duration, plan.pusher_path[-1].round(12) + 0.0
    (True, 4.0, array([0., 3., 0.]))
    """

    status: Status
    path: FloatArray
    pusher_path: FloatArray
    segments: tuple[tuple[PushAction, float], ...]
    actions: tuple[PushAction, ...]
    region: StablePushingRegion
    slider: FloatArray
    pusher_offset: FloatArray
    dt: float
    cost: float
    clearance: float
    stats: SolverStats

    def __post_init__(self) -> None:
        if not isinstance(self.status, Status):
            raise ValidationError(f"Expected status as a Status, got {self.status!r}")
        self._freeze_arrays()

    @property
    def found(self) -> bool:
        """Deprecated: use :attr:`holds` (whether a plan was found)."""
        return self._deprecated_holds("found")

    @property
    def expanded(self) -> int:
        """Deprecated: the NHP expansions, now ``stats.iterations``."""
        warnings.warn(
            "PushPlan.expanded is deprecated; use .stats.iterations "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.stats.iterations

    @property
    def duration(self) -> float:
        """Total time of the plan.

        Examples
        --------
        >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
        >>> plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 2, 0], dt=1.0).duration
        2.0
        """
        return float(sum(d for _, d in self.segments))

    def sample(self, per_step: int = 8) -> FloatArray:
        """Slider poses along the plan, ``per_step`` per NHP step (exact integration).

        Examples
        --------
        >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
        >>> plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 1, 0], dt=0.5).sample(2)[:, 1]
        array([0.  , 0.25, 0.5 , 0.75, 1.  ])
        """
        k = int(per_step)
        if k < 1:
            raise ValidationError(f"Expected per_step >= 1, got {per_step!r}")
        if self.path.shape[0] == 0:
            return np.zeros((0, 3))
        out = [self.path[0]]
        q = self.path[0]
        for act, dur in self.segments:
            steps = max(1, round(dur / self.dt)) * k
            start = q
            for j in range(1, steps + 1):
                out.append(act.action.step(start, dur * j / steps))
            q = out[-1]
        return np.array(out)

    def sample_pusher(self, per_step: int = 8) -> FloatArray:
        """Pusher-frame poses at the instants of :meth:`sample` (a path for
        :func:`~mechmanip.convex.pushing.simulate_pushing` with the line pusher
        ``[[-L/2, 0], [L/2, 0]]``).

        Examples
        --------
        >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
        >>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 1, 0], dt=0.5)
        >>> plan.sample_pusher(1)[:, 1]
        array([-1. , -0.5,  0. ])
        """
        return np.array([_compose(q, self.pusher_offset) for q in self.sample(per_step)]).reshape(
            -1, 3
        )


def _compose(pose: FloatArray, offset: FloatArray) -> FloatArray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.array(
        [
            pose[0] + c * offset[0] - s * offset[1],
            pose[1] + s * offset[0] + c * offset[1],
            pose[2] + offset[2],
        ]
    )


def _strictly_convex(poly: Polygon) -> None:
    """Refuse collinear consecutive edges: every edge of the slider must be a face."""
    if not poly.convexity(strict=True):
        raise ValidationError("Expected a strictly convex counter-clockwise slider polygon")


def plan_stable_pushes(
    slider: Polygon | RigidBody | ArrayLike,
    contact_edge: int,
    mu: float,
    support_region: ArrayLike,
    start: ArrayLike,
    goal: ArrayLike,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry = (),
    *,
    workspace: ArrayLike | Geometry | None = None,
    center: ArrayLike | None = None,
    radius: float | None = None,
    count: int = 2,
    speed: float = 1.0,
    max_radius: float | None = None,
    axle: ArrayLike | None = None,
    dt: float | None = None,
    resolution: ArrayLike | None = None,
    goal_atol: float | None = None,
    switch_penalty: float | Callable[[Action, Action], float] = 1.0,
    pusher_depth: float = 0.0,
    samples_per_step: int = 4,
    check_samples: int = 16,
    max_iterations: int = PUSH_PLAN_MAX_ITERATIONS,
    goal_tolerance: float | None = None,
    max_expansions: int | None = None,
) -> PushPlan:
    """Plan a collision-free path of stable pushes with NHP (section 7.3, figure 7.20).

    The pusher holds edge ``contact_edge`` (from vertex ``k`` to ``k + 1``)
    of the slider and pushes along its inward normal. The stable region of
    that contact (:func:`stable_pushing_region`) gives the actions
    (:func:`stable_push_actions`); NHP searches the slider pose with them,
    the slider (plus a pusher blade of depth ``pusher_depth`` behind the
    edge, their convex hull) avoiding ``obstacles`` and staying in
    ``workspace``. The metric on poses is ``|(dx, dy, D/2 dtheta)|`` with
    ``D`` the slider's diameter.

    Before return the certificate is re-checked: every action used has its
    centre in the region (``region.contains``); re-integrating the segments
    from the start reproduces every node; at ``check_samples`` instants per
    step the placed slider does not meet an obstacle and is inside the
    workspace (shapely); the end is within ``goal_atol`` of the goal.

    Parameters
    ----------
    slider : Polygon, RigidBody or array_like, shape (m, 2)
        Strictly convex polygon (a :class:`~mechmanip.geometry.Polygon`, a
        body with a polygon shape, or counter-clockwise vertices), slider frame.
    contact_edge : int
        Index of the pushed edge.
    mu : float
        Pusher-slider friction (a lower bound).
    support_region : array_like, shape (r, 2)
        Convex region containing the supports (slider frame).
    start, goal : array_like, shape (3,)
        Slider poses ``(x, y, theta)``.
    obstacles : polygons or shapely geometry, optional
    workspace : polygon or shapely geometry, optional
    center, radius : optional
        Centre of friction and Peshkin radius (see :func:`stable_pushing_region`).
    count, speed, max_radius, axle :
        Passed to :func:`stable_push_actions` (``axle``: the centres of a
        wheeled pusher lie on its rear axle, figure 7.20).
    dt : float, optional
        NHP step; default ``D / (4 speed)``.
    resolution : array_like, shape (3,), optional
        NHP pruning cells; default ``(D/8, D/8, pi/16)``.
    goal_atol : float, optional
        Default: half the larger of the weighted cell diagonal and the step
        length ``speed * dt``.
    switch_penalty : float or callable
        NHP cost of a change of action (default 1).
    pusher_depth : float
        Depth of the pusher blade for collisions (default 0: slider only).
    samples_per_step, max_iterations : int
        Passed to :func:`nonholonomic_planner` (default 4 and
        :data:`~mechmanip.tolerances.PUSH_PLAN_MAX_ITERATIONS` = 20,000
        expansions: the plane is unbounded without a workspace, so the bound
        ends a hopeless search with status LIMIT).
    check_samples : int
        Instants per step of the certificate's collision re-check.
    goal_tolerance, max_expansions : optional
        Deprecated spellings of ``goal_atol`` and ``max_iterations`` (warn).

    Returns
    -------
    PushPlan
        Infeasible queries (no stable push, start or goal in collision, no
        path) are statuses, not exceptions.

    Raises
    ------
    ValidationError, ShapeError
        For malformed input.
    CertificateError
        If a found plan fails its re-check.

    References
    ----------
    Mason 2001, section 7.3, "Planning a stable pushing path", figure 7.20;
    Lynch and Mason 1996.

    Examples
    --------
    >>> rect = [[-2, -1], [2, -1], [2, 1], [-2, 1]]
    >>> wall = [[-10, 8], [1, 8], [1, 9], [-10, 9]]         # in the way of a straight push
    >>> plan = plan_stable_pushes(rect, 0, 0.5, rect, [0, 0, 0], [0, 14, 0], [wall])
    >>> plan.holds, plan.clearance > 0, len(plan.segments) > 1
    (True, True, True)
    """
    started = time.perf_counter()
    for old, new, value in (
        ("goal_tolerance", "goal_atol", goal_tolerance),
        ("max_expansions", "max_iterations", max_expansions),
    ):
        if value is not None:
            warnings.warn(
                f"plan_stable_pushes({old}=...) is deprecated; use {new}=... "
                "(the old name goes in the next release)",
                DeprecationWarning,
                stacklevel=2,
            )
    goal_atol = goal_tolerance if goal_tolerance is not None else goal_atol
    max_iterations = max_expansions if max_expansions is not None else max_iterations
    shape = as_slider_polygon(slider, orient=False)
    _strictly_convex(shape)
    poly = shape.vertices
    m = poly.shape[0]
    if isinstance(contact_edge, bool) or not isinstance(contact_edge, int | np.integer):
        raise ValidationError(f"Expected contact_edge as an integer, got {contact_edge!r}")
    if not 0 <= contact_edge < m:
        raise ValidationError(f"Expected contact_edge in [0, {m}), got {contact_edge}")
    mu_ = as_friction(mu)
    q0 = as_vector(start, 3, name="start")
    qg = as_vector(goal, 3, name="goal")
    a, b = poly[contact_edge], poly[(contact_edge + 1) % m]
    edge = b - a
    length = float(np.linalg.norm(edge))
    normal = perp(edge) / length
    region = stable_pushing_region(
        np.array([a, b]), normal, mu_, support_region, center=center, radius=radius
    )
    acts = stable_push_actions(region, count=count, speed=speed, max_radius=max_radius, axle=axle)
    diam = float(np.max(np.linalg.norm(poly[:, None] - poly[None], axis=2)))
    v = as_positive(speed, name="speed")
    step = 0.25 * diam / v if dt is None else as_positive(dt, name="dt")
    res = (
        np.array([diam / 8, diam / 8, math.pi / 16])
        if resolution is None
        else as_vector(resolution, 3, name="resolution")
    )
    checks = int(check_samples)
    if checks < 1:
        raise ValidationError(f"Expected check_samples >= 1, got {check_samples!r}")
    depth = as_positive(pusher_depth, name="pusher_depth", allow_zero=True)
    offset = np.array([*(0.5 * (a + b)), math.atan2(edge[1], edge[0])])
    body = poly
    if depth > 0:
        blade = np.array([a, b, b - depth * normal, a - depth * normal])
        body = np.array(shapely.MultiPoint(np.vstack([poly, blade])).convex_hull.exterior.coords)[
            :-1
        ]
    weights = np.array([1.0, 1.0, 0.5 * diam])
    tol = (
        0.5 * max(float(np.linalg.norm(weights * res)), v * step)
        if goal_atol is None
        else as_positive(goal_atol, name="goal_atol", allow_zero=True)
    )
    has_obstacles = not (isinstance(obstacles, Sequence) and len(obstacles) == 0)
    collides = collision_checker(body, obstacles if has_obstacles else (), workspace=workspace)
    empty = np.zeros((0, 3))

    def result(status: Status, stats: SolverStats) -> PushPlan:
        return PushPlan(
            status,
            empty,
            empty,
            (),
            acts,
            region,
            frozen_copy(poly),
            frozen_copy(offset),
            step,
            0.0,
            0.0,
            replace(stats, seconds=time.perf_counter() - started),
        )

    if not acts:
        return result(Status.NO_PATH, SolverStats("nhp", "no stable push"))
    nhp = nonholonomic_planner(
        q0,
        qg,
        [x.action for x in acts],
        collides,
        dt=step,
        resolution=res,
        periods=[None, None, 2 * math.pi],
        weights=weights,
        goal_atol=tol,
        switch_penalty=switch_penalty,
        samples_per_step=samples_per_step,
        max_iterations=max_iterations,
    )
    if not nhp.holds:
        return result(nhp.status, nhp.stats)
    by_name = {x.name: x for x in acts}
    segments = tuple(
        (by_name[name], step * sum(1 for _ in group))
        for name, group in itertools.groupby(nhp.actions)
    )
    clearance = _certify(
        nhp.path,
        nhp.actions,
        by_name,
        region,
        step,
        body,
        obstacles,
        workspace,
        has_obstacles,
        checks,
        qg,
        tol,
        weights,
    )
    pusher = np.array([_compose(q, offset) for q in nhp.path])
    return PushPlan(
        Status.FOUND,
        nhp.path,
        pusher,
        segments,
        acts,
        region,
        frozen_copy(poly),
        frozen_copy(offset),
        step,
        float(nhp.cost),
        clearance,
        replace(nhp.stats, seconds=time.perf_counter() - started),
    )


def _matrix_of(q: FloatArray) -> FloatArray:
    c, s = math.cos(q[2]), math.sin(q[2])
    return np.array([[c, -s, q[0]], [s, c, q[1]], [0.0, 0.0, 1.0]])


def _pose_of(m: FloatArray) -> FloatArray:
    return np.array([m[0, 2], m[1, 2], math.atan2(m[1, 0], m[0, 0])])


def _hat(twist: FloatArray) -> FloatArray:
    return np.array([[0.0, -twist[2], twist[0]], [twist[2], 0.0, twist[1]], [0.0, 0.0, 0.0]])


def _certify(
    path: FloatArray,
    names: tuple[str, ...],
    by_name: dict[str, PushAction],
    region: StablePushingRegion,
    step: float,
    body: FloatArray,
    obstacles: ArrayLike | Sequence[ArrayLike] | Geometry,
    workspace: ArrayLike | Geometry | None,
    has_obstacles: bool,
    checks: int,
    goal: FloatArray,
    tol: float,
    weights: FloatArray,
) -> float:
    """Re-check a found plan; return its clearance (raise CertificateError on failure)."""
    for name in set(names):
        act = by_name[name]
        if not region.contains(act.center):
            raise CertificateError(f"Action {name!r} has its centre outside the stable region")
        # the twist's instantaneous centre is the action's centre
        w = float(act.twist[2])
        if w != 0.0:
            s = np.array([-act.twist[1] / w, act.twist[0] / w])
            if not np.allclose(
                s,
                act.center.euclidean,
                atol=PUSH_PLAN_CHECK_RTOL * max(1.0, float(np.linalg.norm(s))),
            ):
                raise CertificateError(f"Action {name!r} does not turn about its centre")
    geom = obstacle_geometry(obstacles) if has_obstacles else None
    room = obstacle_geometry(workspace) if workspace is not None else None
    clearance = math.inf
    scale = max(1.0, float(np.max(np.abs(path[:, :2]))))
    for k, name in enumerate(names):
        step_of = by_name[name].action.step
        # re-integrate independently: the pose matrix times the matrix exponential of the twist
        nxt = _pose_of(_matrix_of(path[k]) @ expm(_hat(by_name[name].twist) * step))
        diff = nxt - path[k + 1]
        diff[2] = math.remainder(float(diff[2]), 2 * math.pi)
        if not np.allclose(diff, 0.0, atol=PUSH_PLAN_CHECK_RTOL * scale):
            raise CertificateError(f"Step {k} does not reproduce the planned pose")
        for j in range(checks + 1):
            placed = shapely.Polygon(place_polygon(body, step_of(path[k], step * j / checks)))
            if geom is not None:
                dist = float(geom.distance(placed))
                if dist <= 0.0:
                    raise CertificateError(f"The slider meets an obstacle during step {k}")
                clearance = min(clearance, dist)
            if room is not None and not room.covers(placed):
                raise CertificateError(f"The slider leaves the workspace during step {k}")
    d = path[-1] - goal
    d[2] = math.remainder(float(d[2]), 2 * math.pi)
    if float(np.linalg.norm(weights * d)) > tol * (1.0 + PUSH_PLAN_GOAL_RTOL):
        raise CertificateError("The plan does not end within the goal tolerance")
    return clearance
