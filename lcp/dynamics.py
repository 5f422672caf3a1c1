"""Multi-contact rigid-body time stepping: Stewart-Trinkle LCP and Anitescu relaxations.

Bodies are planar (pose ``(x, y, theta)``, velocity ``(vx, vy, omega)`` of the
centre of mass) or spatial (position, rotation matrix, centre-of-mass velocity
and world angular velocity). Each body carries contact points fixed in its
frame and a radius (0 for polygon/box corners; a disc or sphere is one point
with a radius). Contacts are against fixed half-spaces ``n . x >= c`` (the gap
of a point ``p`` is ``n . p - c - radius``) and between one body's points and
another body's faces (:meth:`Body.planar_box` has four, :meth:`Body.box` six);
:meth:`Simulator.fix` turns a body into fixed geometry (a polygon or box), and
:meth:`Simulator.apply` adds a constant applied wrench.

Each step of length ``h`` is posed, on the contacts whose gap is below
``activation`` plus the distance the point would travel toward the surface in
the step at its free-flight velocity (so a fast body is caught before it
penetrates), as

``"stewart-trinkle"``
    the LCP in normal impulses ``c_n``, pyramid friction impulses ``beta`` and
    sliding speeds ``lambda`` (Stewart and Trinkle 1996), solved by
    :func:`mechmanip.lcp.complementarity.lemke`;
``"anitescu-qp"``
    Anitescu's convex relaxation with pyramid friction:
    ``min 1/2 v^T M v - v^T M v*`` subject to ``(J_n + mu D_j) v + phi/h >= 0``
    for every pyramid edge ``j``, solved by Clarabel;
``"anitescu-socp"``
    the same with exact cones, ``||mu J_t v|| <= J_n v + phi/h``.

Known artefacts, which the tests state: Anitescu's relaxation makes a sliding
contact separate at normal speed ``mu |u_t|`` (it "lifts off while sliding",
by ``h mu |u_t|`` per step); pyramids make friction anisotropic (the friction
force points along a pyramid edge, not against the sliding direction). Newton
restitution with coefficient ``e`` replaces the gap term of an impacting
contact by ``e u_n^-``.

Examples
--------
A block released at rest on a slope steeper than its friction angle slides
with acceleration ``g (sin a - mu cos a)``:

>>> import numpy as np
>>> from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator
>>> a, mu = 0.5, 0.3
>>> block = Body.planar_box(0.2, 0.1, mass=1.0)
>>> slope = HalfSpace([-np.sin(a), np.cos(a)], 0.0, mu=mu)
>>> sim = Simulator([block], [slope], h=0.01, gravity=[0.0, -9.81])
>>> sim.place(0, [0.0, 0.05 / np.cos(a) + 1e-9, a])
>>> run = sim.run(0.5)
>>> speed = np.hypot(*run.velocities[-1, 0, :2])
>>> round(float(speed / 0.5 / (9.81 * (np.sin(a) - mu * np.cos(a)))), 3)
1.0
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.errors import SolverError, ValidationError
from mechmanip.geometry import Faces, PointSet
from mechmanip.lcp.complementarity import LCPStatus, lemke
from mechmanip.rotation import rotation_from_axis_angle
from mechmanip.tolerances import SYMMETRY_RTOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import (
    as_edge_count,
    as_finite_array,
    as_friction,
    as_positive,
    as_unit_vector,
    as_vector,
    frozen_copy,
)

__all__ = [
    "Body",
    "HalfSpace",
    "Method",
    "Simulator",
    "StepResult",
    "Trajectory",
]


class Method(enum.Enum):
    """Time-stepping formulation."""

    STEWART_TRINKLE = "stewart-trinkle"
    ANITESCU_QP = "anitescu-qp"
    ANITESCU_SOCP = "anitescu-socp"


@dataclass(frozen=True, slots=True, eq=False, init=False)
class Body(ArrayValue):
    """A rigid body's inertia and contact geometry (planar or spatial).

    Attributes
    ----------
    mass : float
    inertia : numpy.ndarray
        ``(1, 1)`` planar moment about the centre of mass, or the ``(3, 3)``
        body-frame inertia matrix.
    points : numpy.ndarray, shape (k, 2) or (k, 3)
        Contact candidate points in the body frame (centre of mass at the origin).
    radius : float
        Offset of the contact surface beyond each point (discs, spheres).
    faces : numpy.ndarray, shape (f, 5) planar or (f, 11) spatial
        Faces other bodies' points can touch, in the body frame. Planar rows
        ``(nx, ny, c, s_min, s_max)``: the edge ``n . x = c`` (outward unit normal
        ``n``, body on ``n . x <= c``) between coordinates ``s_min`` and ``s_max``
        along ``(-ny, nx)``. Spatial rows ``(n, c, t1, a_min, a_max, b_min,
        b_max)``: the rectangle of the plane ``n . x = c`` with coordinates
        along ``t1`` and ``t2 = n x t1`` in the given ranges.
    mu : float
        Surface friction; two bodies touch with the geometric mean of theirs.

    Examples
    --------
    >>> Body.planar_box(2.0, 1.0, mass=3.0).points.shape
    (4, 2)
    """

    mass: float
    inertia: FloatArray
    points: FloatArray
    radius: float
    faces: FloatArray
    mu: float

    def __init__(
        self,
        mass: float,
        inertia: ArrayLike,
        points: ArrayLike,
        radius: float = 0.0,
        *,
        faces: ArrayLike | None = None,
        mu: float = 0.0,
    ) -> None:
        m = as_positive(mass, name="mass")
        pts = as_finite_array(points, name="points", shape=(None, None))
        if pts.shape[1] not in (2, 3) or pts.shape[0] == 0:
            raise ValidationError(f"Expected points of shape (k, 2) or (k, 3), got {pts.shape}")
        dim = pts.shape[1]
        inertia_in = np.atleast_2d(np.asarray(inertia, dtype=np.float64))
        inertia_arr = as_finite_array(inertia_in, name="inertia")
        expected = (1, 1) if dim == 2 else (3, 3)
        if inertia_arr.shape != expected:
            raise ValidationError(f"Expected inertia of shape {expected}, got {inertia_arr.shape}")
        asym = float(np.abs(inertia_arr - inertia_arr.T).max())
        if dim == 3 and asym > SYMMETRY_RTOL * float(np.abs(inertia_arr).max()):
            raise ValidationError("Expected a symmetric inertia matrix")
        if float(np.linalg.eigvalsh(0.5 * (inertia_arr + inertia_arr.T)).min()) <= 0.0:
            raise ValidationError("Expected a positive-definite inertia")
        object.__setattr__(self, "mass", m)
        object.__setattr__(self, "inertia", frozen_copy(inertia_arr))
        object.__setattr__(self, "points", frozen_copy(pts))
        object.__setattr__(self, "radius", as_positive(radius, name="radius", allow_zero=True))
        width = 5 if dim == 2 else 11
        face_arr = (
            np.zeros((0, width))
            if faces is None
            else as_finite_array(faces, name="faces", shape=(None, width))
        )
        if face_arr.shape[0]:
            normal_len = np.linalg.norm(face_arr[:, :dim], axis=1)
            if np.any(np.abs(normal_len - 1.0) > UNIT_ATOL):
                raise ValidationError("Expected unit face normals")
            if dim == 3:
                t1 = face_arr[:, 4:7]
                if np.any(np.abs(np.linalg.norm(t1, axis=1) - 1.0) > UNIT_ATOL) or np.any(
                    np.abs(np.einsum("ij,ij->i", t1, face_arr[:, :3])) > UNIT_ATOL
                ):
                    raise ValidationError("Expected face tangents t1 of unit length, normal to n")
        object.__setattr__(self, "faces", frozen_copy(face_arr))
        object.__setattr__(self, "mu", as_friction(mu))

    @property
    def dim(self) -> int:
        """2 (planar) or 3 (spatial)."""
        return int(self.points.shape[1])

    @classmethod
    def planar_box(cls, width: float, height: float, mass: float = 1.0, *, mu: float = 0.0) -> Body:
        """A uniform ``width x height`` rectangle with its four corners as contact points.

        Examples
        --------
        >>> float(Body.planar_box(1.0, 1.0, mass=6.0).inertia[0, 0])
        1.0
        """
        w = as_positive(width, name="width") / 2
        hh = as_positive(height, name="height") / 2
        m = as_positive(mass, name="mass")
        corners = np.array([[-w, -hh], [w, -hh], [w, hh], [-w, hh]])
        # faces: outward normal, offset, and the extent along the tangent (-ny, nx)
        faces = np.array(
            [
                [0.0, 1.0, hh, -w, w],
                [0.0, -1.0, hh, -w, w],
                [1.0, 0.0, w, -hh, hh],
                [-1.0, 0.0, w, -hh, hh],
            ]
        )
        inertia = np.array([[m * (4 * w * w + 4 * hh * hh) / 12]])
        return cls(m, inertia, corners, faces=faces, mu=mu)

    @classmethod
    def disc(cls, radius: float, mass: float = 1.0) -> Body:
        """A uniform disc: one contact point at the centre with the disc's radius.

        Examples
        --------
        >>> Body.disc(0.5, mass=2.0).radius
        0.5
        """
        r = as_positive(radius, name="radius")
        m = as_positive(mass, name="mass")
        return cls(m, np.array([[0.5 * m * r * r]]), np.zeros((1, 2)), r)

    @classmethod
    def box(cls, size: ArrayLike, mass: float = 1.0, *, mu: float = 0.0) -> Body:
        """A uniform box with side lengths ``size`` and its eight corners as contact points.

        Examples
        --------
        >>> Body.box([1.0, 1.0, 1.0], mass=6.0).inertia.diagonal()
        array([1., 1., 1.])
        """
        a, b, c = (as_positive(s, name="size") for s in as_vector(size, 3, name="size"))
        m = as_positive(mass, name="mass")
        corners = np.array(
            [[x, y, z] for x in (-a / 2, a / 2) for y in (-b / 2, b / 2) for z in (-c / 2, c / 2)]
        )
        inertia = np.diag(
            [m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12]
        )
        half = np.array([a, b, c]) / 2
        rows = []
        for k in range(3):
            for sign in (1.0, -1.0):
                n, t1 = np.zeros(3), np.zeros(3)
                n[k], t1[(k + 1) % 3] = sign, 1.0
                h1, h2 = half[(k + 1) % 3], half[(k + 2) % 3]
                rows.append([*n, half[k], *t1, -h1, h1, -h2, h2])
        return cls(m, inertia, corners, faces=np.array(rows), mu=mu)

    @classmethod
    def sphere(cls, radius: float, mass: float = 1.0) -> Body:
        """A uniform ball: one contact point at the centre with the ball's radius.

        Examples
        --------
        >>> Body.sphere(1.0, mass=5.0).inertia.diagonal()
        array([2., 2., 2.])
        """
        r = as_positive(radius, name="radius")
        m = as_positive(mass, name="mass")
        return cls(m, 0.4 * m * r * r * np.eye(3), np.zeros((1, 3)), r)


@dataclass(frozen=True, slots=True, eq=False, init=False)
class HalfSpace(ArrayValue):
    """Fixed geometry ``{x : n . x >= offset}`` with friction ``mu`` and restitution.

    Examples
    --------
    >>> HalfSpace([0.0, 1.0], 0.0, mu=0.5).normal
    array([0., 1.])
    """

    normal: FloatArray
    offset: float
    mu: float
    restitution: float

    def __init__(
        self, normal: ArrayLike, offset: float = 0.0, mu: float = 0.0, restitution: float = 0.0
    ) -> None:
        n = np.asarray(normal, dtype=np.float64)
        object.__setattr__(
            self,
            "normal",
            frozen_copy(as_unit_vector(n, n.shape[0] if n.ndim == 1 else 3, name="normal")),
        )
        if self.normal.shape[0] not in (2, 3):
            raise ValidationError("Expected a planar (2,) or spatial (3,) half-space normal")
        off = float(offset)
        if not math.isfinite(off):
            raise ValidationError(f"Expected a finite offset, got {offset!r}")
        object.__setattr__(self, "offset", off)
        object.__setattr__(self, "mu", as_friction(mu))
        e = float(restitution)
        if not 0.0 <= e <= 1.0:
            raise ValidationError(f"Expected restitution in [0, 1], got {restitution!r}")
        object.__setattr__(self, "restitution", e)


@dataclass(frozen=True, slots=True, eq=False)
class StepResult(ArrayValue):
    """What one step found: active contacts, impulses, modes and the solver's status.

    Attributes
    ----------
    contacts : numpy.ndarray of int, shape (c, 3)
        Rows ``(body, point, half-space)`` of the active contacts.
    normal_impulses : numpy.ndarray, shape (c,)
    friction_impulses : numpy.ndarray, shape (c, d - 1)
        Tangential impulse of each contact in its tangent basis.
    modes : str
        Per contact ``s`` (separating, no impulse), ``f`` (fixed) or ``l``/``r``
        (sliding), from the post-step contact velocity. Planar ``r`` is sliding
        along ``(ny, -nx)``, so on a floor (``n = +y``) right is ``+x``, as in
        :mod:`mechmanip.symbolic.contact_dynamics`; spatial ``r`` is sliding with a
        positive component along the first tangent of the contact basis.
    solver_status : str

    Examples
    --------
    >>> none = np.zeros((0, 3), dtype=np.int64)
    >>> StepResult(none, np.zeros(0), np.zeros((0, 1)), "", "none").modes
    ''
    """

    contacts: np.ndarray
    normal_impulses: FloatArray
    friction_impulses: FloatArray
    modes: str
    solver_status: str


@dataclass(frozen=True, slots=True, eq=False)
class Trajectory(ArrayValue):
    """Recorded simulation.

    Attributes
    ----------
    times : numpy.ndarray, shape (T,)
    poses : numpy.ndarray, shape (T, bodies, 3) planar or (T, bodies, 12) spatial
        (spatial rows: position then the row-major rotation matrix).
    velocities : numpy.ndarray, shape (T, bodies, 3) or (T, bodies, 6)
        Planar ``(vx, vy, omega)``; spatial ``(v, omega)`` (world frame).
    energy : numpy.ndarray, shape (T,)
        Kinetic plus gravitational potential energy.
    penetration : numpy.ndarray, shape (T,)
        Largest penetration depth (``max(0, -gap)``) at each time.
    steps : list of StepResult

    Examples
    --------
    >>> sim = Simulator([Body.disc(1.0)], [], h=0.1, gravity=[0.0, -1.0])
    >>> sim.run(0.3).times.shape
    (4,)
    """

    times: FloatArray
    poses: FloatArray
    velocities: FloatArray
    energy: FloatArray
    penetration: FloatArray
    steps: list[StepResult] = field(default_factory=list)


@dataclass(frozen=True, slots=True, eq=False)
class _Contacts:
    """The active contacts of one step, as arrays (``c`` contacts, ``N`` velocity entries)."""

    keys: np.ndarray  # (c, 3) body, point, half-space
    jn: FloatArray  # (c, N) normal rows
    jt: FloatArray  # (c, d - 1, N) rows of the tangent bases
    basis: FloatArray  # (c, d - 1, d) the tangent bases
    jd: FloatArray  # (c, k, N) rows of the pyramid directions
    dirs: FloatArray  # (c, k, d) the pyramid directions
    mu: FloatArray  # (c,)
    target: FloatArray  # (c,) phi / h, or e u_n- at an impact


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a x b`` for 3-vectors or rows of 3-vectors (``numpy.cross`` is slow on tiny inputs)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _tangents(n: FloatArray, edges: int) -> FloatArray:
    if n.shape[0] == 2:
        t = np.array([-n[1], n[0]])
        return np.vstack((t, -t)) if edges else t[None, :]
    axis = np.zeros(3)
    axis[int(np.argmin(np.abs(n)))] = 1.0
    t1 = _cross(axis, n)
    t1 /= math.sqrt(float(t1 @ t1))
    t2 = _cross(n, t1)
    if edges == 0:
        return np.vstack((t1, t2))
    a = 2.0 * np.pi * np.arange(edges) / edges
    return np.cos(a)[:, None] * t1 + np.sin(a)[:, None] * t2


def _as_rigid_body(body: object) -> RigidBody:
    """The simulator's body type: a RigidBody (an old :class:`Body` is converted)."""
    if isinstance(body, RigidBody):
        return body
    if isinstance(body, Body):
        d = body.dim
        rows = body.faces
        faces = (
            Faces(rows[:, :2], rows[:, 2], np.column_stack((-rows[:, 1], rows[:, 0])),
                  rows[:, 3:4], rows[:, 4:5])
            if d == 2
            else Faces(rows[:, :3], rows[:, 3], rows[:, 4:7], rows[:, 7:11:2], rows[:, 8:11:2])
        )  # fmt: skip
        shape = PointSet(body.points, body.radius, faces=faces)
        return RigidBody(body.mass, body.inertia, shape, com=np.zeros(d), mu=body.mu)
    raise ValidationError(f"Expected a mechmanip.RigidBody, got {type(body).__name__}")


class Simulator:
    """Steps bodies against fixed half-spaces and records what happens.

    Parameters
    ----------
    bodies : sequence of RigidBody
        All planar or all spatial (:class:`mechmanip.RigidBody`: contact
        points ``body.points`` and faces ``body.faces()`` relative to the
        centre of mass, ``body.radius``, ``body.mass``, ``body.inertia``,
        ``body.mu``).
    halfspaces : sequence of HalfSpace
    h : float
        Time step (s).
    gravity : array_like, shape (2,) or (3,)
    method : Method or str
        ``"stewart-trinkle"`` (default), ``"anitescu-qp"`` or ``"anitescu-socp"``.
    edges : int
        Friction-pyramid edges for spatial contacts (planar pyramids have the
        two exact edges).
    activation : float
        Contacts with a gap below this are included in a step.
    impact_speed : float
        Approach speeds above this use Newton restitution.

    Examples
    --------
    >>> floor = HalfSpace([0.0, 1.0], 0.0)
    >>> sim = Simulator([Body.disc(0.5)], [floor], h=0.01, gravity=[0.0, -9.81])
    >>> sim.place(0, [0.0, 0.5, 0.0])
    >>> run = sim.run(0.2)
    >>> bool(abs(run.poses[-1, 0, 1] - 0.5) < 1e-6)    # the disc rests on the floor
    True
    """

    def __init__(
        self,
        bodies: Sequence[Body],
        halfspaces: Sequence[HalfSpace],
        *,
        h: float = 1e-3,
        gravity: ArrayLike | None = None,
        method: Method | str = Method.STEWART_TRINKLE,
        edges: int = 4,
        activation: float = 1e-3,
        impact_speed: float = 1e-3,
    ) -> None:
        self.bodies = [_as_rigid_body(b) for b in bodies]
        if not self.bodies:
            raise ValidationError("Expected at least one body")
        dims = {b.dim for b in self.bodies} | {p.normal.shape[0] for p in halfspaces}
        if len(dims) != 1:
            raise ValidationError("Expected bodies and half-spaces all planar or all spatial")
        self.dim = self.bodies[0].dim
        self.halfspaces = list(halfspaces)
        self.h = as_positive(h, name="h")
        self.gravity = (
            np.zeros(self.dim) if gravity is None else as_vector(gravity, self.dim, name="gravity")
        )
        try:
            self.method = Method(method)
        except ValueError:
            raise ValidationError(
                f"Expected method in {[m.value for m in Method]}, got {method!r}"
            ) from None
        as_edge_count(edges)
        self.edges = int(edges)
        self.activation = as_positive(activation, name="activation", allow_zero=True)
        self.impact_speed = as_positive(impact_speed, name="impact_speed", allow_zero=True)
        self.dof = 3 if self.dim == 2 else 6
        pyramid = 2 if self.dim == 2 else self.edges
        self._bases = [_tangents(p.normal, 0) for p in self.halfspaces]
        self._inertia_inverse = [np.linalg.inv(b.inertia) for b in self.bodies]
        # contact features relative to the centre of mass, read once
        self._points = [np.asarray(b.points, dtype=np.float64) for b in self.bodies]
        self._faces = [b.faces() for b in self.bodies]
        self._pyramids = [_tangents(p.normal, pyramid) for p in self.halfspaces]
        # per half-space: the normal, the tangent basis and the pyramid edges, stacked, so
        # one Jacobian evaluation gives all three row blocks of a contact
        self._directions = [
            np.vstack((p.normal[None, :], t, e))
            for p, t, e in zip(self.halfspaces, self._bases, self._pyramids, strict=True)
        ]
        nb = len(self.bodies)
        self.position = np.zeros((nb, self.dim))
        self.angle = np.zeros(nb)  # planar
        self.rotation = np.tile(np.eye(3), (nb, 1, 1))  # spatial
        self.velocity = np.zeros((nb, self.dof))
        self.time = 0.0
        self.fixed = np.zeros(nb, dtype=bool)
        self.applied = np.zeros((nb, self.dof))

    # -- state -----------------------------------------------------------------
    def place(self, index: int, pose: ArrayLike, velocity: ArrayLike | None = None) -> None:
        """Set body ``index``'s pose and velocity.

        Planar pose ``(x, y, theta)``; spatial pose ``(x, y, z, rx, ry, rz)``
        with the rotation vector ``r`` (axis times angle).

        Examples
        --------
        >>> sim = Simulator([Body.disc(1.0)], [])
        >>> sim.place(0, [1.0, 2.0, 0.0], [0.0, 0.0, 1.0])
        >>> sim.velocity[0]
        array([0., 0., 1.])
        """
        if self.dim == 2:
            p = as_vector(pose, 3, name="pose")
            self.position[index] = p[:2]
            self.angle[index] = p[2]
        else:
            p = as_vector(pose, 6, name="pose")
            self.position[index] = p[:3]
            angle = float(np.linalg.norm(p[3:]))
            self.rotation[index] = (
                np.eye(3) if angle == 0.0 else rotation_from_axis_angle(p[3:] / angle, angle)
            )
        self.velocity[index] = (
            np.zeros(self.dof)
            if velocity is None
            else as_vector(velocity, self.dof, name="velocity")
        )

    def apply(self, index: int, wrench: ArrayLike) -> None:
        """Apply a constant wrench to body ``index`` (at its centre of mass) from now on.

        Planar ``(fx, fy, n)``; spatial ``(f, n)`` with the torque in the world frame.
        Gravity is separate (``gravity=``); ``apply(i, 0)`` removes the wrench.

        Examples
        --------
        >>> sim = Simulator([Body.disc(1.0, mass=2.0)], [], h=0.5)
        >>> sim.apply(0, [4.0, 0.0, 0.0])
        >>> float(sim.run(1.0).velocities[-1, 0, 0])
        2.0
        """
        if not 0 <= int(index) < len(self.bodies):
            raise ValidationError(
                f"Expected a body index in [0, {len(self.bodies)}), got {index!r}"
            )
        w = np.broadcast_to(np.asarray(wrench, dtype=np.float64), (self.dof,))
        self.applied[int(index)] = as_vector(np.array(w), self.dof, name="wrench")

    def fix(self, index: int) -> None:
        """Hold body ``index`` still: fixed geometry (a polygon or box) that others touch.

        A fixed body keeps its pose, has zero velocity, and takes any contact
        impulse (its inverse mass is zero in the LCP; the relaxations constrain
        its velocity to zero). Place it first.

        Examples
        --------
        >>> sim = Simulator([Body.planar_box(1.0, 1.0), Body.disc(0.1)], [], gravity=[0, -9.81])
        >>> sim.fix(0)
        >>> sim.run(0.1).velocities[-1, 0].tolist()
        [0.0, 0.0, 0.0]
        """
        if not 0 <= int(index) < len(self.bodies):
            raise ValidationError(
                f"Expected a body index in [0, {len(self.bodies)}), got {index!r}"
            )
        self.fixed[int(index)] = True
        self.velocity[int(index)] = 0.0

    def _world_points(self, i: int) -> FloatArray:
        b = self.bodies[i]
        if self.dim == 2:
            c, s = math.cos(self.angle[i]), math.sin(self.angle[i])
            rot = np.array([[c, -s], [s, c]])
        else:
            rot = self.rotation[i]
        return np.asarray(self._points[i] @ rot.T, dtype=np.float64)  # offsets from the centre of mass

    def _mass_matrix(self, *, inverse: bool = False) -> FloatArray:
        """Block-diagonal generalised mass matrix (or its inverse, block by block)."""
        n = self.dof * len(self.bodies)
        out = np.zeros((n, n))
        for i, b in enumerate(self.bodies):
            k = i * self.dof
            if inverse and self.fixed[i]:
                continue  # infinite mass: a zero block in the inverse
            m = 1.0 / b.mass if inverse else b.mass
            if self.dim == 2:
                inertia = float(b.inertia[0, 0])
                out[k, k] = out[k + 1, k + 1] = m
                out[k + 2, k + 2] = 1.0 / inertia if inverse else inertia
            else:
                r = self.rotation[i]
                body = self._inertia_inverse[i] if inverse else b.inertia
                out[k : k + 3, k : k + 3] = m * np.eye(3)
                out[k + 3 : k + 6, k + 3 : k + 6] = r @ body @ r.T
        return out

    def _forces(self) -> FloatArray:
        f = self.applied.reshape(-1).copy()
        for i, b in enumerate(self.bodies):
            f[i * self.dof : i * self.dof + self.dim] += b.mass * self.gravity
            if self.dim == 3:  # gyroscopic torque -omega x (I omega) in the world frame
                r = self.rotation[i]
                w = self.velocity[i, 3:]
                f[i * self.dof + 3 : i * self.dof + 6] = -_cross(w, r @ b.inertia @ r.T @ w)
        return f

    def gaps(self) -> FloatArray:
        """Gaps of every (body, point, half-space) triple, shape (bodies, points, half-spaces).

        Examples
        --------
        >>> sim = Simulator([Body.disc(1.0)], [HalfSpace([0.0, 1.0], 0.0)])
        >>> sim.place(0, [0.0, 3.0, 0.0])
        >>> float(sim.gaps()[0, 0, 0])
        2.0
        """
        k = max(p.shape[0] for p in self._points)
        out = np.full((len(self.bodies), k, len(self.halfspaces)), np.inf)
        for i, b in enumerate(self.bodies):
            world = self._world_points(i) + self.position[i]
            for j, plane in enumerate(self.halfspaces):
                out[i, : self._points[i].shape[0], j] = world @ plane.normal - plane.offset - b.radius
        return out

    # -- one step ------------------------------------------------------------
    def _rows(self, i: int, r: FloatArray, directions: FloatArray) -> FloatArray:
        """Jacobian rows, shape ``(c, m, N)``: the speeds of the contact points ``r`` (rows,
        relative to body ``i``'s centre of mass) along each of the ``m`` ``directions``."""
        c, m = r.shape[0], directions.shape[0]
        k = i * self.dof
        rows = np.zeros((c, m, self.dof * len(self.bodies)))
        rows[:, :, k : k + self.dim] = directions[None, :, :]
        if self.dim == 2:
            rows[:, :, k + 2] = (
                r[:, None, 0] * directions[None, :, 1] - r[:, None, 1] * directions[None, :, 0]
            )
        else:
            rows[:, :, k + 3 : k + 6] = _cross(r[:, None, :], directions[None, :, :])
        return rows

    def _active(self, v: FloatArray, v_star: FloatArray) -> _Contacts | None:
        gaps = self.gaps()
        parts: list[tuple[np.ndarray, ...]] = []
        for i, body in enumerate(self.bodies):
            offsets = self._world_points(i)
            k = i * self.dof
            # no point moves faster than |v| (1 + max |r|) at the free-flight velocity
            reach = self.h * float(np.linalg.norm(v_star[k : k + self.dof]))
            reach *= 1.0 + float(np.max(np.linalg.norm(offsets, axis=1), initial=0.0))
            for j, plane in enumerate(self.halfspaces):
                n = plane.normal
                g = gaps[i, : self._points[i].shape[0], j]
                idx = np.nonzero(g <= self.activation + reach)[0]
                if idx.size == 0:
                    continue
                rows = self._rows(i, offsets[idx] - body.radius * n, self._directions[j])
                jn = rows[:, 0, :]
                # a point that would close its gap within this step (at the free-flight
                # velocity) is a contact now, so fast bodies are caught before they
                # penetrate (a later gap / h correction would throw them back out)
                near = g[idx] <= self.activation + self.h * np.maximum(0.0, -(jn @ v_star))
                if not np.all(near):
                    idx, rows, jn = idx[near], rows[near], jn[near]
                    if idx.size == 0:
                        continue
                nt = self._bases[j].shape[0]
                target = gaps[i, idx, j] / self.h
                if plane.restitution > 0.0:
                    un = jn @ v
                    hit = un < -self.impact_speed
                    target = np.where(hit, plane.restitution * un, target)  # u_n+ >= -e u_n-
                c = idx.size
                parts.append(
                    (
                        np.column_stack((np.full(c, i), idx, np.full(c, j))),
                        jn,
                        rows[:, 1 : 1 + nt, :],
                        np.broadcast_to(self._bases[j], (c, *self._bases[j].shape)),
                        rows[:, 1 + nt :, :],
                        np.broadcast_to(self._pyramids[j], (c, *self._pyramids[j].shape)),
                        np.full(c, plane.mu),
                        target,
                    )
                )
        if len(self.bodies) > 1:
            parts.extend(self._body_contacts(v))
        if not parts:
            return None
        return _Contacts(*(np.concatenate(field_parts) for field_parts in zip(*parts, strict=True)))

    def _body_contacts(self, v: FloatArray) -> list[tuple[np.ndarray, ...]]:
        """Contacts between one body's points and another body's faces.

        Each point takes the face of the other body with the largest gap among those
        whose extent it projects onto (the nearest face for a convex body); it is a
        contact when that gap is below ``activation``. The third key column is
        ``-1 - b`` for the body ``b`` whose face is touched.
        """
        parts: list[tuple[np.ndarray, ...]] = []
        d = self.dim
        pyramid = 2 if d == 2 else self.edges
        for b, other in enumerate(self.bodies):
            faces = self._faces[b]
            if faces.count == 0:
                continue
            if d == 2:
                c_b, s_b = math.cos(self.angle[b]), math.sin(self.angle[b])
                rot_b = np.array([[c_b, -s_b], [s_b, c_b]])
            else:
                rot_b = self.rotation[b]
            normals = faces.normal @ rot_b.T  # world normals
            offsets = faces.offset
            if d == 2:
                axes = [np.column_stack((-normals[:, 1], normals[:, 0]))]
            else:
                t1 = faces.tangent @ rot_b.T
                axes = [t1, _cross(normals, t1)]
            ranges = [np.column_stack((faces.lower[:, k], faces.upper[:, k])) for k in range(d - 1)]
            for a, body in enumerate(self.bodies):
                if a == b:
                    continue
                p = self._world_points(a) + self.position[a]
                rel = p - self.position[b]
                gap = rel @ normals.T - offsets - body.radius  # (k, f)
                inside = np.ones(gap.shape, dtype=bool)
                for axis, limits in zip(axes, ranges, strict=True):
                    along = rel @ axis.T
                    inside &= (along >= limits[:, 0]) & (along <= limits[:, 1])
                gap = np.where(inside, gap, -np.inf)
                face = np.argmax(gap, axis=1)
                best = gap[np.arange(p.shape[0]), face]
                idx = np.nonzero(np.isfinite(best) & (best <= self.activation))[0]
                for k in idx:
                    n = normals[face[k]]
                    basis = _tangents(n, 0)
                    dirs = _tangents(n, pyramid)
                    contact = p[k] - body.radius * n
                    r_a = (contact - self.position[a])[None, :]
                    r_b = (contact - self.position[b])[None, :]
                    jn = (self._rows(a, r_a, n[None, :]) - self._rows(b, r_b, n[None, :]))[:, 0, :]
                    jt = self._rows(a, r_a, basis) - self._rows(b, r_b, basis)
                    jd = self._rows(a, r_a, dirs) - self._rows(b, r_b, dirs)
                    parts.append(
                        (
                            np.array([[a, k, -1 - b]]),
                            jn,
                            jt,
                            basis[None, :, :],
                            jd,
                            dirs[None, :, :],
                            np.array([math.sqrt(body.mu * other.mu)]),
                            np.array([best[k] / self.h]),
                        )
                    )
        return parts

    def step(self) -> StepResult:
        """Advance one time step; returns the active contacts and their impulses.

        Examples
        --------
        >>> floor = HalfSpace([0.0, 1.0], 0.0)
        >>> sim = Simulator([Body.disc(1.0)], [floor], h=0.01, gravity=[0, -9.81])
        >>> sim.place(0, [0.0, 1.0, 0.0])
        >>> r = sim.step()
        >>> r.modes, round(float(r.normal_impulses[0]), 6)
        ('f', 0.0981)
        """
        mass = self._mass_matrix()
        minv = self._mass_matrix(inverse=True)
        v = self.velocity.reshape(-1)
        v_star = v + self.h * (minv @ self._forces())
        contacts = self._active(v, v_star)
        if contacts is None:
            self._integrate(v_star)
            empty = np.zeros((0, self.dim - 1))
            return StepResult(np.zeros((0, 3), dtype=np.int64), np.zeros(0), empty, "", "free")
        if self.method is Method.STEWART_TRINKLE:
            new_v, cn, ft, status = self._stewart_trinkle(minv, v_star, contacts)
        else:
            new_v, cn, ft, status = self._anitescu(mass, v_star, contacts)
        un = contacts.jn @ new_v
        ut = np.einsum("cmn,n->cm", contacts.jt, new_v)
        speed = np.linalg.norm(ut, axis=1)
        # the planar basis is (-ny, nx); "right" is along (ny, -nx)
        right = ut[:, 0] < 0 if self.dim == 2 else ut[:, 0] > 0
        modes = "".join(
            "s" if cn[c] <= 1e-12 and un[c] > 1e-9 else "f" if speed[c] <= 1e-6
            else ("r" if right[c] else "l")
            for c in range(cn.shape[0])
        )  # fmt: skip
        self._integrate(new_v)
        return StepResult(
            contacts.keys.astype(np.int64), frozen_copy(cn), frozen_copy(ft), modes, status
        )

    def _stewart_trinkle(
        self, minv: FloatArray, v_star: FloatArray, contacts: _Contacts
    ) -> tuple[FloatArray, FloatArray, FloatArray, str]:
        """The Stewart-Trinkle LCP in ``(c_n, beta, lambda)``, solved by Lemke."""
        nc, k = contacts.jd.shape[0], contacts.jd.shape[1]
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
        if sol.status is not LCPStatus.SOLVED:
            raise SolverError(f"Stewart-Trinkle step: Lemke ended with {sol.status.value}")
        cn = np.array(sol.z[:nc])
        beta = np.array(sol.z[nc : nc + nc * k]).reshape(nc, k)
        new_v = v_star + minv @ (jn.T @ cn + jd.T @ beta.reshape(-1))
        ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, beta)
        return new_v, cn, ft, "lemke"

    def _anitescu(
        self, mass: FloatArray, v_star: FloatArray, contacts: _Contacts
    ) -> tuple[FloatArray, FloatArray, FloatArray, str]:
        """Anitescu's relaxation as a QP (pyramids) or SOCP (exact cones), solved by Clarabel."""
        import clarabel
        from scipy import sparse

        nc, k = contacts.jd.shape[0], contacts.jd.shape[1]
        mu = contacts.mu
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        cones: list[object]
        if self.method is Method.ANITESCU_QP:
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
        held = np.nonzero(np.repeat(self.fixed, self.dof))[0]
        if held.size:  # fixed bodies: v = 0 on their entries, as equality rows first
            eye = np.eye(g.shape[1])[held]
            g = np.vstack((-eye, g))
            b = np.concatenate((np.zeros(held.size), b))
            cones = [clarabel.ZeroConeT(held.size), *cones]
        solver = clarabel.DefaultSolver(
            sparse.triu(sparse.csc_matrix(mass)).tocsc(), -mass @ v_star, sparse.csc_matrix(-g),
            b, cones, settings,
        )  # fmt: skip
        sol = solver.solve()
        if str(sol.status) not in ("Solved", "AlmostSolved"):
            raise SolverError(f"Anitescu step: Clarabel ended with {sol.status}")
        new_v = np.asarray(sol.x, dtype=np.float64)
        new_v[held] = 0.0  # exactly, not to the solver's tolerance
        z = np.asarray(sol.z, dtype=np.float64)[held.size :]  # impulses of the contact rows
        if self.method is Method.ANITESCU_QP:
            zc = z.reshape(nc, k)
            cn = zc.sum(axis=1)
            ft = np.einsum("cmd,ckd,ck->cm", contacts.basis, contacts.dirs, mu[:, None] * zc)
        else:
            zc = z.reshape(nc, -1)
            cn = zc[:, 0].copy()
            ft = mu[:, None] * zc[:, 1:]
        return new_v, cn, ft, "clarabel"

    def _integrate(self, new_v: FloatArray) -> None:
        h = self.h
        self.velocity = new_v.reshape(len(self.bodies), self.dof).copy()
        for i in range(len(self.bodies)):
            v = self.velocity[i]
            self.position[i] = self.position[i] + h * v[: self.dim]
            if self.dim == 2:
                self.angle[i] += h * v[2]
            else:
                w = v[3:]
                angle = float(np.linalg.norm(w)) * h
                if angle > 0.0:
                    self.rotation[i] = (
                        rotation_from_axis_angle(w / np.linalg.norm(w), angle) @ self.rotation[i]
                    )
        self.time += h

    def energy(self) -> float:
        """Kinetic plus gravitational potential energy (zero potential at the origin).

        Examples
        --------
        >>> sim = Simulator([Body.disc(1.0, mass=2.0)], [], gravity=[0.0, -10.0])
        >>> sim.place(0, [0.0, 1.0, 0.0], [3.0, 0.0, 0.0])
        >>> sim.energy()
        29.0
        """
        v = self.velocity.reshape(-1)
        kinetic = 0.5 * float(v @ self._mass_matrix() @ v)
        potential = -sum(
            b.mass * float(self.gravity @ self.position[i]) for i, b in enumerate(self.bodies)
        )
        return kinetic + potential

    def _pose_rows(self) -> FloatArray:
        if self.dim == 2:
            return np.column_stack((self.position, self.angle))
        return np.hstack((self.position, self.rotation.reshape(len(self.bodies), 9)))

    def run(
        self, duration: float, *, record_steps: bool = False, progress: bool = False
    ) -> Trajectory:
        """Step for ``duration`` seconds and record the trajectory.

        Parameters
        ----------
        duration : float
            Simulated time, rounded to a whole number of steps.
        record_steps : bool
            Keep every step's :class:`StepResult` (contacts, impulses, modes).
        progress : bool
            Show a tqdm progress bar over the steps (on stderr).

        Examples
        --------
        >>> sim = Simulator([Body.disc(1.0)], [], h=0.5, gravity=[0.0, -2.0])
        >>> run = sim.run(1.0)
        >>> float(run.velocities[-1, 0, 1])
        -2.0
        """
        from tqdm import tqdm

        steps_n = round(as_positive(duration, name="duration", allow_zero=True) / self.h)
        times = [self.time]
        poses = [self._pose_rows()]
        vels = [self.velocity.copy()]
        energy = [self.energy()]
        pen = [max(0.0, -float(np.min(self.gaps()))) if self.halfspaces else 0.0]
        steps: list[StepResult] = []
        for _ in tqdm(range(steps_n), desc="simulate", unit="step", disable=not progress):
            r = self.step()
            if record_steps:
                steps.append(r)
            times.append(self.time)
            poses.append(self._pose_rows())
            vels.append(self.velocity.copy())
            energy.append(self.energy())
            pen.append(max(0.0, -float(np.min(self.gaps()))) if self.halfspaces else 0.0)
        return Trajectory(
            frozen_copy(np.array(times)), frozen_copy(np.array(poses)), frozen_copy(np.array(vels)),
            frozen_copy(np.array(energy)), frozen_copy(np.array(pen)), steps,
        )  # fmt: skip
