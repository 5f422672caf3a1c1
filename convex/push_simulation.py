"""Quasistatic simulation of a pushed slider (Mason 2001, sections 7.2-7.3).

A convex polygonal slider (:class:`mechmanip.geometry.Polygon`, or a
:class:`mechmanip.body.RigidBody` with a polygon shape) on a support
distribution is pushed by a point or a line pusher along a given path; each
step's slider twist is the minimum-power motion
(:func:`mechmanip.convex.minimum_power.minimum_power_motion`).

Examples
--------
>>> from mechmanip.convex.support_distributions import polygon_support
>>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
>>> path = [[0.0, -1.0 + 0.1 * k, 0.0] for k in range(3)]
>>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.3)
>>> traj.modes
('f', 'f')
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.convex.minimum_power import PusherContact, minimum_power_motion
from mechmanip.convex.support_distributions import SupportDistribution
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Polygon, perp
from mechmanip.results import SolverStats
from mechmanip.tolerances import (
    GEOMETRY_ATOL,
    PUSH_ANGLE_ATOL,
    PUSH_CONTACT_ATOL,
    PUSH_PARALLEL_ATOL,
    PUSH_SAME_POINT_ATOL,
    PUSH_SEGMENT_ATOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_finite_array, as_friction, as_positive, as_vector, frozen_copy

__all__ = ["PushTrajectory", "as_slider_polygon", "simulate_pushing"]

#: Stands in for statistics on a trajectory built by hand (no solver ran).
_NOT_RUN = SolverStats("none", "not run")


def as_slider_polygon(slider: Polygon | RigidBody | ArrayLike, *, orient: bool = True) -> Polygon:
    """The slider's outline as the model's convex polygon (slider frame).

    Parameters
    ----------
    slider : Polygon, RigidBody or array_like, shape (m, 2)
        A :class:`~mechmanip.geometry.Polygon`; a
        :class:`~mechmanip.body.RigidBody` whose shape is a polygon (its body
        frame is the slider frame); or the vertices, converted by
        :class:`~mechmanip.geometry.Polygon` (a clockwise list is reversed).
    orient : bool
        With ``False``, a clockwise vertex list is refused instead.

    Raises
    ------
    ShapeError
        Fewer than 3 vertices, zero area, a self-intersecting or (with
        ``orient=False``) clockwise outline.
    ValidationError
        A body without a polygon shape, or a non-convex outline.

    Examples
    --------
    >>> as_slider_polygon([[0, 0], [0, 2], [2, 2], [2, 0]]).vertices[1]   # reversed to CCW
    array([2., 2.])
    >>> as_slider_polygon(RigidBody.planar_box(2.0, 1.0)).area
    2.0
    """
    if isinstance(slider, RigidBody):
        if not isinstance(slider.shape, Polygon):
            raise ValidationError(
                f"Expected a body with a polygon shape, got {type(slider.shape).__name__}"
            )
        poly = slider.shape
    elif isinstance(slider, Polygon):
        poly = slider
    else:
        poly = Polygon(
            as_finite_array(slider, name="slider polygon", shape=(None, 2)), orient=orient
        )
    if not poly.is_convex:
        raise ValidationError("Expected a convex slider polygon")
    return poly


@dataclass(frozen=True, slots=True, eq=False)
class PushTrajectory(ArrayValue):
    """A simulated push.

    Attributes
    ----------
    slider_poses : numpy.ndarray, shape (K + 1, 3)
        ``(x, y, theta)`` of the slider frame in the world.
    pusher_poses : numpy.ndarray, shape (K + 1, 3)
    twists : numpy.ndarray, shape (K, 3)
        Slider world twists.
    modes : tuple of str
        Contact modes per step (empty string: no contact).
    contact_counts : numpy.ndarray, shape (K,)
    stats : SolverStats
        Over the whole push: ``solver="clarabel"``, its word on the last
        motion, ``iterations`` the fixed-point iterations of all motions,
        ``seconds`` the simulation's wall time, ``inaccurate`` when any SOCP
        was reduced-accuracy (every motion is re-checked either way).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import polygon_support
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> path = [[0.0, -1.0 + 0.02 * k, 0.0] for k in range(11)]
    >>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.3)
    >>> np.round(traj.slider_poses[-1], 6)
    array([0. , 0.2, 0. ])
    """

    slider_poses: FloatArray
    pusher_poses: FloatArray
    twists: FloatArray
    modes: tuple[str, ...]
    contact_counts: FloatArray
    stats: SolverStats = _NOT_RUN


def _pose_matrix(pose: FloatArray) -> FloatArray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.array([[c, -s, pose[0]], [s, c, pose[1]], [0.0, 0.0, 1.0]])


def _apply(pose: FloatArray, pts: FloatArray) -> FloatArray:
    t = _pose_matrix(pose)
    return np.asarray(pts @ t[:2, :2].T + t[:2, 2], dtype=np.float64)


def _world_twist(p0: FloatArray, p1: FloatArray, dt: float) -> FloatArray:
    """World twist taking pose p0 to p1 in time dt (exact for constant twist)."""
    dth = math.remainder(p1[2] - p0[2], 2 * math.pi)
    d = p1[:2] - p0[:2]
    if abs(dth) <= GEOMETRY_ATOL:
        return np.array([d[0] / dt, d[1] / dt, 0.0])
    # rotation centre s of the displacement: p1 = R (p0 - s) + s
    rot = np.array([[math.cos(dth), -math.sin(dth)], [math.sin(dth), math.cos(dth)]])
    s = np.linalg.solve(np.eye(2) - rot, p1[:2] - rot @ p0[:2])
    w = dth / dt
    return np.array([w * s[1], -w * s[0], w])


def _integrate(pose: FloatArray, twist: FloatArray, dt: float) -> FloatArray:
    w = twist[2]
    if abs(w * dt) <= PUSH_ANGLE_ATOL:
        return np.array([pose[0] + twist[0] * dt, pose[1] + twist[1] * dt, pose[2]])
    s = np.array([-twist[1] / w, twist[0] / w])
    ang = w * dt
    rot = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]])
    xy = rot @ (pose[:2] - s) + s
    return np.array([xy[0], xy[1], pose[2] + ang])


def _point_contacts(
    poly: FloatArray, pusher_pt: FloatArray, tol: float
) -> list[tuple[FloatArray, FloatArray]]:
    """The contact of a point with a convex polygon: its nearest edge, if within ``tol``."""
    n = poly.shape[0]
    edges = np.roll(poly, -1, axis=0) - poly
    lengths = np.linalg.norm(edges, axis=1)
    inward = perp(edges) / lengths[:, None]
    depths = np.einsum("ij,ij->i", pusher_pt - poly, inward)  # > 0 inside each edge
    k = int(np.argmin(depths))
    if depths[k] < -tol:
        return []
    s = float((pusher_pt - poly[k]) @ edges[k]) / float(lengths[k] ** 2)
    if not -PUSH_SEGMENT_ATOL <= s <= 1 + PUSH_SEGMENT_ATOL and n > 2:
        return []
    point = poly[k] + min(max(s, 0.0), 1.0) * edges[k]
    return [(point, inward[k])]


def _line_contacts(
    poly: FloatArray, a: FloatArray, b: FloatArray, normal: FloatArray, tol: float
) -> list[tuple[FloatArray, FloatArray]]:
    out: list[tuple[FloatArray, FloatArray]] = []
    e = b - a
    length2 = float(e @ e)
    for v in poly:
        gap = float((v - a) @ normal)
        s = float((v - a) @ e) / length2
        if gap <= tol and -PUSH_SEGMENT_ATOL <= s <= 1 + PUSH_SEGMENT_ATOL:
            out.append((v.copy(), normal.copy()))
    for end in (a, b):
        for pt, nrm in _point_contacts(poly, end, tol):
            if abs(float(nrm @ normal)) > 1 - PUSH_PARALLEL_ATOL and all(
                float(np.linalg.norm(pt - o[0])) > PUSH_SAME_POINT_ATOL for o in out
            ):
                out.append((pt, normal.copy()))
    return out


def simulate_pushing(
    slider: Polygon | RigidBody | ArrayLike,
    support: SupportDistribution,
    pusher_path: ArrayLike,
    mu: float,
    *,
    pusher: ArrayLike | None = None,
    slider_pose: ArrayLike = (0.0, 0.0, 0.0),
    duration: float = 1.0,
    contact_atol: float = PUSH_CONTACT_ATOL,
    contact_tol: float | None = None,
) -> PushTrajectory:
    """Quasistatic simulation of a polygonal slider pushed along a pusher path.

    At each step the pusher's twist is the one taking its pose to the next;
    contacts are found (the pusher point on a slider edge; or, for a line
    pusher, slider vertices on the pusher's face and the face's ends on
    slider edges), the slider's twist follows from
    :func:`minimum_power_motion`, and the slider moves by the exact planar
    exponential. Penetration left by the finite step is removed by
    translating the slider along the contact normal.

    Parameters
    ----------
    slider : Polygon, RigidBody or array_like, shape (m, 2)
        The slider's convex outline in the slider frame: a
        :class:`~mechmanip.geometry.Polygon`, a
        :class:`~mechmanip.body.RigidBody` with a polygon shape, or vertices
        (see :func:`as_slider_polygon`).
    support : SupportDistribution
        Supports in the slider frame.
    pusher_path : array_like, shape (K + 1, 3)
        Pusher poses ``(x, y, theta)``.
    mu : float
        Pusher-slider friction.
    pusher : array_like, shape (2, 2), optional
        A line pusher: the ends of its face in the pusher frame, pushing
        along the face's left normal. Default: a point pusher at the pusher
        frame's origin.
    slider_pose : array_like, shape (3,)
    duration : float
        Total time of the path (twists scale with it; quasistatic motion
        does not depend on it).
    contact_atol : float
        Gap below which a contact is active.
    contact_tol : float, optional
        Deprecated spelling of ``contact_atol`` (warns).

    Examples
    --------
    >>> from mechmanip.convex.support_distributions import polygon_support
    >>> sq = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
    >>> path = [[0.5, -1.0 + 0.05 * k, 0.0] for k in range(6)]   # off-centre point push
    >>> traj = simulate_pushing(sq, polygon_support(sq, 1.0, 0.5, subdivisions=2), path, 0.3)
    >>> bool(traj.slider_poses[-1, 2] > 0), traj.modes[0]     # turns CCW, sliding
    (True, 'r')
    """
    start = time.perf_counter()
    if contact_tol is not None:
        warnings.warn(
            "simulate_pushing(contact_tol=...) is deprecated; use contact_atol=... "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        contact_atol = contact_tol
    poly = as_slider_polygon(slider).vertices
    path = as_finite_array(pusher_path, name="pusher path", shape=(None, 3))
    if path.shape[0] < 2:
        raise ShapeError("Expected a pusher path of at least 2 poses")
    m = as_friction(mu)
    pose = as_vector(slider_pose, 3, name="slider pose")
    face = None if pusher is None else as_finite_array(pusher, name="pusher face", shape=(2, 2))
    dt = as_positive(duration, name="duration") / (path.shape[0] - 1)
    poses = [pose.copy()]
    twists: list[FloatArray] = []
    modes: list[str] = []
    counts: list[int] = []
    solved = 0
    word = "not run"
    inaccurate = False
    for k in range(path.shape[0] - 1):
        qp = _world_twist(path[k], path[k + 1], dt)
        world_poly = _apply(pose, poly)
        if face is None:
            found = _point_contacts(world_poly, path[k, :2], contact_atol)
        else:
            ends = _apply(path[k], face)
            e = ends[1] - ends[0]
            found = _line_contacts(
                world_poly, ends[0], ends[1], perp(e) / np.linalg.norm(e), contact_atol
            )
        if not found:
            twists.append(np.zeros(3))
            modes.append("")
            counts.append(0)
            poses.append(pose.copy())
            continue
        ws = support.transformed(float(pose[2]), pose[:2])
        cts = [PusherContact(p, nrm, qp[:2] + qp[2] * perp(p)) for p, nrm in found]
        motion = minimum_power_motion(ws, cts, m)
        solved += motion.stats.iterations
        word = motion.stats.status
        inaccurate = inaccurate or motion.stats.inaccurate
        q = motion.twist
        new_pose = _integrate(pose, q, dt)
        # remove penetration left by the finite step; keep loaded contacts closed
        loaded = any(mode != "s" for mode in motion.modes)
        new_poly = _apply(new_pose, poly)
        pusher_pose = path[k + 1]
        if face is None:
            depth_fix = _point_penetration(new_poly, pusher_pose[:2], close=loaded)
        else:
            ends = _apply(pusher_pose, face)
            e = ends[1] - ends[0]
            nrm = perp(e) / np.linalg.norm(e)
            gaps = (new_poly - ends[0]) @ nrm
            s = (new_poly - ends[0]) @ e / float(e @ e)
            inside = (s >= -PUSH_SEGMENT_ATOL) & (s <= 1 + PUSH_SEGMENT_ATOL)
            depth = float(-np.min(gaps[inside])) if np.any(inside) else 0.0
            depth_fix = nrm * depth if (depth > 0 or loaded) else np.zeros(2)
        new_pose[:2] += depth_fix
        twists.append(q)
        modes.append(motion.modes)
        counts.append(len(cts))
        poses.append(new_pose)
        pose = new_pose
    return PushTrajectory(
        frozen_copy(np.array(poses)),
        frozen_copy(path.copy()),
        frozen_copy(np.array(twists).reshape(-1, 3)),
        tuple(modes),
        frozen_copy(np.array(counts, dtype=np.float64)),
        SolverStats("clarabel", word, solved, time.perf_counter() - start, inaccurate=inaccurate),
    )


def _point_penetration(poly: FloatArray, pt: FloatArray, *, close: bool) -> FloatArray:
    found = _point_contacts(poly, pt, math.inf if close else 0.0)
    if not found:
        return np.zeros(2)
    p, nrm = found[0]
    depth = float((pt - p) @ nrm)
    return np.asarray(nrm * depth, dtype=np.float64) if (depth > 0 or close) else np.zeros(2)
