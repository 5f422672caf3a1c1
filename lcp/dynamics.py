"""Multi-contact rigid-body time stepping: Stewart-Trinkle LCP and Anitescu relaxations.

Bodies are :class:`mechmanip.RigidBody` values, planar (pose ``(x, y, theta)``,
velocity ``(vx, vy, omega)`` of the centre of mass) or spatial (position,
rotation matrix, centre-of-mass velocity and world angular velocity). Each
body's contact candidates are ``body.points`` (relative to the centre of mass)
with the surface offset ``body.radius`` (0 for polygon/box corners; a disc or
sphere is one point with a radius). Contacts are against fixed half-spaces
``n . x >= c`` (:class:`HalfSpace`; the gap of a point ``p`` is
``n . p - c - radius``) and between one body's points and another body's faces
(``body.faces()``: a planar box has four, a box six): between two bodies with
faces the normal is that of the face of least penetration (ties keep the
previous step's face) and the contacts are the corners of the overlap of the
two touching faces (:func:`~mechmanip.lcp.contact_detection.face_contacts`), so
stacked boxes with coincident corners get vertical normals; :meth:`Simulator.fix`
turns a body into fixed geometry (a polygon or box), and
:meth:`Simulator.apply` adds a constant applied wrench.

Each step of length ``h`` is posed on the contacts whose gap is below
``activation`` plus the distance the point would travel toward the surface in
the step at its free-flight velocity (:mod:`mechmanip.lcp.contact_detection`),
and solved as (:mod:`mechmanip.lcp.time_stepping`)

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

Spatial friction pyramids have ``edges`` edges (default
:data:`~mechmanip.tolerances.PYRAMID_EDGES`, 8, as everywhere in the package);
planar pyramids are exact (two edges).

Known artefacts, which the tests state: Anitescu's relaxation makes a sliding
contact separate at normal speed ``mu |u_t|`` (it "lifts off while sliding",
by ``h mu |u_t|`` per step); pyramids make friction anisotropic (the friction
force points along a pyramid edge, not against the sliding direction). Newton
restitution with coefficient ``e`` replaces the gap term of an impacting
contact by ``e u_n^-``.

The old body type ``Body`` (faces packed as float rows) is a deprecated
callable for one release: it warns and returns the equivalent RigidBody.

Examples
--------
A block released at rest on a slope steeper than its friction angle slides
with acceleration ``g (sin a - mu cos a)``:

>>> import numpy as np
>>> from mechmanip import RigidBody
>>> from mechmanip.lcp.dynamics import HalfSpace, Simulator
>>> a, mu = 0.5, 0.3
>>> block = RigidBody.planar_box(0.2, 0.1, mass=1.0)
>>> slope = HalfSpace([-np.sin(a), np.cos(a)], 0.0, mu=mu)
>>> sim = Simulator([block], [slope], h=0.01, gravity=[0.0, -9.81])
>>> sim.place(0, [0.0, 0.05 / np.cos(a) + 1e-9, a])
>>> run = sim.run(0.5)
>>> speed = np.hypot(*run.velocities[-1, 0, :2])
>>> round(float(speed / 0.5 / (9.81 * (np.sin(a) - mu * np.cos(a)))), 3)
1.0
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from mechmanip._values import ArrayValue
from mechmanip.body import RigidBody
from mechmanip.errors import SolverError, ValidationError
from mechmanip.lcp.contact_detection import ActiveContacts, face_contacts, halfspace_contacts
from mechmanip.lcp.contact_geometry import Body, HalfSpace, contact_frame, cross3
from mechmanip.lcp.time_stepping import (
    Method,
    StepImpulses,
    anitescu_step,
    stewart_trinkle_step,
)
from mechmanip.results import Decision, SolverStats, Status
from mechmanip.rotation import rotation_from_axis_angle
from mechmanip.tolerances import (
    PYRAMID_EDGES,
    STEP_ACTIVATION,
    STEP_IMPACT_SPEED,
    STEP_IMPULSE_ATOL,
    STEP_SEPARATION_ATOL,
    STEP_SLIP_ATOL,
)
from mechmanip.typing import ArrayLike, FloatArray
from mechmanip.validation import as_edge_count, as_positive, as_vector, frozen_copy

__all__ = [
    "Body",
    "HalfSpace",
    "Method",
    "Simulator",
    "StepResult",
    "Trajectory",
]


@dataclass(frozen=True, slots=True, eq=False)
class StepResult(Decision, ArrayValue):
    """What one step found: active contacts, impulses, modes and the solver's statistics.

    Attributes
    ----------
    contacts : numpy.ndarray of int, shape (c, 3)
        Rows ``(body, point, half-space)`` of the active contacts (the third
        column is ``-1 - b`` for a point on a face of body ``b``).
    normal_impulses : numpy.ndarray, shape (c,)
    friction_impulses : numpy.ndarray, shape (c, d - 1)
        Tangential impulse of each contact in its tangent basis.
    modes : str
        Per contact ``s`` (separating, no impulse), ``f`` (fixed) or ``l``/``r``
        (sliding), from the post-step contact velocity. Planar ``r`` is sliding
        along ``(ny, -nx)``, so on a floor (``n = +y``) right is ``+x``, as in
        :mod:`mechmanip.symbolic.contact_dynamics`; spatial ``r`` is sliding with a
        positive component along the first tangent of the contact basis.
    status : Status
        ``SOLVED`` (alias of ``HOLDS``): the step was taken. A step whose first
        formulation fails is retried by the next (for Stewart-Trinkle: Lemke
        rescaled, regularised, polished by principal pivoting, then Anitescu's
        QP; for the relaxations: the other relaxation, then Stewart-Trinkle);
        only when none answers does the step raise
        :class:`~mechmanip.errors.SolverError`, naming the step, its time, its
        contacts and each formulation's reason.
    stats : SolverStats
        The statistics of the formulation that answered: ``stats.solver`` names
        it (``"lemke/numba"``, ``"lemke/numba (rescaled)"``,
        ``"clarabel (anitescu-qp)"``, ``"clarabel"``, or ``"free"`` for a step
        without contacts), ``stats.attempts`` lists the earlier ones with their
        reasons (empty when the first answered); ``stats.inaccurate`` when the
        answer is a regularised one or Clarabel flagged it. The old
        ``solver_status`` string is a deprecated property.

    Examples
    --------
    >>> none = np.zeros((0, 3), dtype=np.int64)
    >>> r = StepResult(none, np.zeros(0), np.zeros((0, 1)), "", Status.SOLVED,
    ...                SolverStats("free", "no contacts"))
    >>> r.modes, r.holds
    ('', True)
    """

    contacts: np.ndarray
    normal_impulses: FloatArray
    friction_impulses: FloatArray
    modes: str
    status: Status
    stats: SolverStats

    def __post_init__(self) -> None:
        self._freeze_arrays()

    @property
    def solver_status(self) -> str:
        """Deprecated: ``stats.solver`` (``"lemke"``, ``"clarabel"`` or ``"free"``)."""
        warnings.warn(
            "StepResult.solver_status is deprecated; use StepResult.stats.solver "
            "(the old name goes in the next release)",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.stats.solver.split("/")[0]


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
    >>> sim = Simulator([RigidBody.disc(1.0)], [], h=0.1, gravity=[0.0, -1.0])
    >>> sim.run(0.3).times.shape
    (4,)
    """

    times: FloatArray
    poses: FloatArray
    velocities: FloatArray
    energy: FloatArray
    penetration: FloatArray
    steps: list[StepResult] = field(default_factory=list)


def _with_attempts(answer: StepImpulses, failed: str, label: str) -> StepImpulses:
    """``answer`` with the failed first formulation(s) in front of its attempts."""
    s = answer.stats
    name = f"{s.solver} ({label})"
    attempts = (
        (*failed.split("; "), *s.attempts[:-1], name) if s.attempts else (*failed.split("; "), name)
    )
    stats = SolverStats(name, s.status, s.iterations, s.seconds, attempts, s.inaccurate)
    return StepImpulses(answer.velocity, answer.normal_impulses, answer.friction_impulses, stats)


def _as_rigid_body(body: object) -> RigidBody:
    if not isinstance(body, RigidBody):
        raise ValidationError(f"Expected a mechmanip.RigidBody, got {type(body).__name__}")
    return body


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
        Friction-pyramid edges for spatial contacts (default
        :data:`~mechmanip.tolerances.PYRAMID_EDGES`, 8; planar pyramids have
        the two exact edges).
    activation : float
        Contacts with a gap below this are included in a step
        (:data:`~mechmanip.tolerances.STEP_ACTIVATION`, 1 mm).
    impact_speed : float
        Approach speeds above this use Newton restitution
        (:data:`~mechmanip.tolerances.STEP_IMPACT_SPEED`, 1 mm/s).

    Examples
    --------
    >>> floor = HalfSpace([0.0, 1.0], 0.0)
    >>> sim = Simulator([RigidBody.disc(0.5)], [floor], h=0.01, gravity=[0.0, -9.81])
    >>> sim.place(0, [0.0, 0.5, 0.0])
    >>> run = sim.run(0.2)
    >>> bool(abs(run.poses[-1, 0, 1] - 0.5) < 1e-6)    # the disc rests on the floor
    True
    """

    def __init__(
        self,
        bodies: Sequence[RigidBody],
        halfspaces: Sequence[HalfSpace],
        *,
        h: float = 1e-3,
        gravity: ArrayLike | None = None,
        method: Method | str = Method.STEWART_TRINKLE,
        edges: int = PYRAMID_EDGES,
        activation: float = STEP_ACTIVATION,
        impact_speed: float = STEP_IMPACT_SPEED,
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
        self._inertia_inverse = [np.linalg.inv(b.inertia) for b in self.bodies]
        # contact features relative to the centre of mass, read once
        self._points = [np.asarray(b.points, dtype=np.float64) for b in self.bodies]
        self._radii = [b.radius for b in self.bodies]
        self._faces = [b.faces() for b in self.bodies]
        self._mus = [b.mu for b in self.bodies]
        # per half-space: the normal, the tangent basis and the pyramid edges
        self._frames = [contact_frame(p.normal, self.edges) for p in self.halfspaces]
        nb = len(self.bodies)
        self.position = np.zeros((nb, self.dim))
        self.angle = np.zeros(nb)  # planar
        self.rotation = np.tile(np.eye(3), (nb, 1, 1))  # spatial
        self.velocity = np.zeros((nb, self.dof))
        self.time = 0.0
        self._steps = 0
        self._edits = 0  # bumped by place/fix: with _steps, the key of the caches
        self._cache: dict[str, tuple[tuple[int, int], object]] = {}
        self._face_choices: dict[tuple[int, ...], int] = {}  # kept on ties
        self.fixed = np.zeros(nb, dtype=bool)
        self.applied = np.zeros((nb, self.dof))

    # -- state -----------------------------------------------------------------
    def place(self, index: int, pose: ArrayLike, velocity: ArrayLike | None = None) -> None:
        """Set body ``index``'s pose and velocity.

        Planar pose ``(x, y, theta)``; spatial pose ``(x, y, z, rx, ry, rz)``
        with the rotation vector ``r`` (axis times angle).

        Examples
        --------
        >>> sim = Simulator([RigidBody.disc(1.0)], [])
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
        self._edits += 1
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
        >>> sim = Simulator([RigidBody.disc(1.0, mass=2.0)], [], h=0.5)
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
        >>> table, disc = RigidBody.planar_box(1.0, 1.0), RigidBody.disc(0.1)
        >>> sim = Simulator([table, disc], [], gravity=[0, -9.81])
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
        self._edits += 1

    def _rotation(self, i: int) -> FloatArray:
        """Body ``i``'s body-to-world rotation."""
        if self.dim == 2:
            c, s = math.cos(self.angle[i]), math.sin(self.angle[i])
            return np.array([[c, -s], [s, c]])
        return np.asarray(self.rotation[i])

    def _world_points(self, i: int) -> FloatArray:
        # offsets of the candidate points from the centre of mass, in the world frame
        return np.asarray(self._points[i] @ self._rotation(i).T, dtype=np.float64)

    def _cached(self, name: str, planar_constant: bool = False) -> object | None:
        key = (0 if planar_constant and self.dim == 2 else self._steps, self._edits)
        hit = self._cache.get(name)
        return hit[1] if hit is not None and hit[0] == key else None

    def _store(self, name: str, value: FloatArray, planar_constant: bool = False) -> FloatArray:
        key = (0 if planar_constant and self.dim == 2 else self._steps, self._edits)
        self._cache[name] = (key, value)
        return value

    def _mass_matrix(self, *, inverse: bool = False) -> FloatArray:
        """Block-diagonal generalised mass matrix (or its inverse, block by block), cached
        for the current state (planar: for good, until a body is placed or fixed)."""
        name = "minv" if inverse else "mass"
        hit = self._cached(name, planar_constant=True)
        if hit is not None:
            return hit  # type: ignore[return-value]
        matrix = self._build_mass_matrix(inverse=inverse)
        matrix.setflags(write=False)
        return self._store(name, matrix, True)

    def _build_mass_matrix(self, *, inverse: bool = False) -> FloatArray:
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
                f[i * self.dof + 3 : i * self.dof + 6] -= cross3(w, r @ b.inertia @ r.T @ w)
        return f

    def gaps(self) -> FloatArray:
        """Gaps of every (body, point, half-space) triple, shape (bodies, points, half-spaces).

        Examples
        --------
        >>> sim = Simulator([RigidBody.disc(1.0)], [HalfSpace([0.0, 1.0], 0.0)])
        >>> sim.place(0, [0.0, 3.0, 0.0])
        >>> float(sim.gaps()[0, 0, 0])
        2.0
        """
        hit = self._cached("gaps")
        if hit is not None:
            return hit  # type: ignore[return-value]
        k = max(p.shape[0] for p in self._points)
        out = np.full((len(self.bodies), k, len(self.halfspaces)), np.inf)
        for i, b in enumerate(self.bodies):
            world = self._world_points(i) + self.position[i]
            for j, plane in enumerate(self.halfspaces):
                out[i, : self._points[i].shape[0], j] = (
                    world @ plane.normal - plane.offset - b.radius
                )
        out.setflags(write=False)
        return self._store("gaps", out)

    # -- one step ------------------------------------------------------------
    def step(self) -> StepResult:
        """Advance one time step; returns the active contacts and their impulses.

        Examples
        --------
        >>> floor = HalfSpace([0.0, 1.0], 0.0)
        >>> sim = Simulator([RigidBody.disc(1.0)], [floor], h=0.01, gravity=[0, -9.81])
        >>> sim.place(0, [0.0, 1.0, 0.0])
        >>> r = sim.step()
        >>> r.modes, round(float(r.normal_impulses[0]), 6), r.holds
        ('f', 0.0981, True)
        """
        mass = self._mass_matrix()
        minv = self._mass_matrix(inverse=True)
        v = self.velocity.reshape(-1)
        v_star = v + self.h * (minv @ self._forces())
        offsets = [self._world_points(i) for i in range(len(self.bodies))]
        contacts = halfspace_contacts(
            offsets, self.gaps(), self._radii, self.halfspaces, self._frames, v, v_star,
            h=self.h, activation=self.activation, impact_speed=self.impact_speed,
        )  # fmt: skip
        if len(self.bodies) > 1:
            between = face_contacts(
                self.position, [self._rotation(i) for i in range(len(self.bodies))], offsets,
                self._faces, self._radii, self._mus, edges=self.edges, h=self.h,
                activation=self.activation, choices=self._face_choices,
            )  # fmt: skip
            if between.count:
                contacts = type(contacts).concatenate(
                    [p for p in (contacts, between) if p.count], self.dim, v.shape[0]
                )
        if contacts.count == 0:
            self._integrate(v_star)
            empty = np.zeros((0, self.dim - 1))
            return StepResult(
                np.zeros((0, 3), dtype=np.int64), np.zeros(0), empty, "", Status.SOLVED,
                SolverStats("free", "no contacts"),
            )  # fmt: skip
        answer = self._solve(mass, minv, v_star, contacts)
        new_v, cn = answer.velocity, answer.normal_impulses
        un = contacts.jn @ new_v
        ut = np.einsum("cmn,n->cm", contacts.jt, new_v)
        speed = np.linalg.norm(ut, axis=1)
        # the planar basis is (-ny, nx); "right" is along (ny, -nx)
        right = ut[:, 0] < 0 if self.dim == 2 else ut[:, 0] > 0
        modes = "".join(
            "s" if cn[c] <= STEP_IMPULSE_ATOL and un[c] > STEP_SEPARATION_ATOL
            else "f" if speed[c] <= STEP_SLIP_ATOL
            else ("r" if right[c] else "l")
            for c in range(cn.shape[0])
        )  # fmt: skip
        self._integrate(new_v)
        return StepResult(
            contacts.keys.astype(np.int64), frozen_copy(cn),
            frozen_copy(answer.friction_impulses), modes, Status.SOLVED, answer.stats,
        )  # fmt: skip

    def _solve(
        self, mass: FloatArray, minv: FloatArray, v_star: FloatArray, contacts: ActiveContacts
    ) -> StepImpulses:
        """The step's contact problem by the chosen method, then the others if it fails."""
        held = np.nonzero(np.repeat(self.fixed, self.dof))[0]
        try:
            if self.method is Method.STEWART_TRINKLE:
                return stewart_trinkle_step(minv, v_star, contacts, mass=mass, held=held)
            exact = self.method is Method.ANITESCU_SOCP
            try:
                return anitescu_step(mass, v_star, contacts, held=held, exact_cones=exact)
            except SolverError as error:
                first = f"clarabel ({self.method.value}): {error}"
            if exact:  # the pyramid relaxation next, then the LCP
                try:
                    answer = anitescu_step(mass, v_star, contacts, held=held)
                except SolverError as error:
                    first += f"; clarabel (anitescu-qp): {error}"
                else:
                    return _with_attempts(answer, first, "anitescu-qp")
            answer = stewart_trinkle_step(minv, v_star, contacts)
            return _with_attempts(answer, first, "stewart-trinkle")
        except SolverError as error:
            keys = contacts.keys.astype(np.int64).tolist()
            raise SolverError(
                f"step {self._steps + 1} at t = {self.time:.6g} s (h = {self.h:g}): "
                f"contacts (body, point, surface) {keys}: {error}"
            ) from error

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
        self._steps += 1

    def energy(self) -> float:
        """Kinetic plus gravitational potential energy (zero potential at the origin).

        Examples
        --------
        >>> sim = Simulator([RigidBody.disc(1.0, mass=2.0)], [], gravity=[0.0, -10.0])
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
        >>> sim = Simulator([RigidBody.disc(1.0)], [], h=0.5, gravity=[0.0, -2.0])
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
