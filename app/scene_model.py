"""The validated scene: its values, and their conversion to the engines' inputs.

:func:`mechmanip.app.scene.parse_scene` reads a scene file into a
:class:`Scene`; this module holds the values it is made of. Bodies are the
model's one body type, :class:`mechmanip.RigidBody` (named, in the file's body
frame: ``body.com`` is the centre of mass in that frame); the only scene-level
extra of a body, whether it is held fixed, is :attr:`Scene.fixed_bodies`.

Conversion to the engines (:meth:`Scene.engine_contacts`,
:meth:`Scene.load_wrench`, :meth:`Scene.simulator`) imports
:mod:`mechmanip.lcp` only when a simulator is built, so reading a scene stays
light.

Examples
--------
>>> from mechmanip.app.scene import parse_scene
>>> s = parse_scene('[[bodies]]\\nname = "b"\\nshape = "box"\\nsize = [2.0, 1.0]\\nmass = 6.0')
>>> s.bodies[0].name, s.bodies[0].moment, s.fixed_bodies
('b', 2.5, ())
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.errors import MechmanipError, ValidationError
from mechmanip.tolerances import PYRAMID_EDGES, SCENE_PENETRATION_RTOL
from mechmanip.typing import FloatArray

if TYPE_CHECKING:  # pragma: no cover
    from mechmanip.lcp.dynamics import Simulator

__all__ = [
    "AnalysisSettings",
    "ContactSpec",
    "HalfSpaceSpec",
    "InitialState",
    "LoadSpec",
    "Scene",
    "SceneError",
    "SceneInfo",
    "SimulationSettings",
    "com_pose",
]


class SceneError(ValidationError):
    """A scene file cannot be read or does not describe a valid scene.

    The message is one line: ``FILE: FIELD: expected WHAT, got VALUE``.
    """


@dataclass(frozen=True, slots=True)
class SceneInfo:
    """Scene metadata: a name, the book reference and a description.

    Examples
    --------
    >>> SceneInfo("pipe clamp", "Mason 2001, figure 5.15").name
    'pipe clamp'
    """

    name: str = ""
    reference: str = ""
    description: str = ""


@dataclass(frozen=True, slots=True)
class ContactSpec:
    """A point contact: ``point``, unit inward ``normal``, ``mu``, ``model``, ``torsion``.

    Examples
    --------
    >>> c = ContactSpec((0.0, 0.0), (0.0, 1.0), 0.5, "coulomb", 0.0)
    >>> c.to_contact().wrench_generators().shape
    (2, 3)
    """

    point: tuple[float, ...]
    normal: tuple[float, ...]
    mu: float
    model: str
    torsion: float

    def to_contact(self) -> Contact:
        """The engine's :class:`mechmanip.contact.Contact`.

        Examples
        --------
        >>> ContactSpec((1.0, 0.0), (-1.0, 0.0), 0.0, "frictionless", 0.0).to_contact().mu
        0.0
        """
        return Contact(self.point, self.normal, self.mu, self.model, self.torsion)


@dataclass(frozen=True, slots=True)
class LoadSpec:
    """An applied wrench (``(fx, fy, n)`` or ``(f, n0)`` about the origin or the body centre).

    Examples
    --------
    >>> LoadSpec((-1.0, 0.0, 5.0), None).wrench
    (-1.0, 0.0, 5.0)
    """

    wrench: tuple[float, ...]
    body: str | None


@dataclass(frozen=True, slots=True)
class HalfSpaceSpec:
    """Fixed geometry ``{x : normal . x >= offset}``.

    Examples
    --------
    >>> HalfSpaceSpec((0.0, 1.0), 0.0, 0.25, 0.0).mu
    0.25
    """

    normal: tuple[float, ...]
    offset: float
    mu: float
    restitution: float


@dataclass(frozen=True, slots=True)
class InitialState:
    """Initial pose and velocity of a named body (pose of the file's body frame).

    Examples
    --------
    >>> InitialState("b", (0.0, 1.0, 0.0), (0.0, 0.0, 0.0)).pose
    (0.0, 1.0, 0.0)
    """

    body: str
    pose: tuple[float, ...]
    velocity: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class SimulationSettings:
    """Time step, duration, gravity and the stepping method of ``simulate``.

    ``edges`` (friction-pyramid edges of spatial contacts) defaults to
    :data:`mechmanip.tolerances.PYRAMID_EDGES`, as everywhere.

    Examples
    --------
    >>> SimulationSettings().steps, SimulationSettings().edges
    (1000, 8)
    """

    h: float = 1e-3
    duration: float = 1.0
    gravity: tuple[float, ...] | None = None
    method: str = "stewart-trinkle"
    edges: int = PYRAMID_EDGES
    activation: float = 1e-3
    impact_speed: float = 1e-3

    @property
    def steps(self) -> int:
        """Number of steps, ``round(duration / h)``."""
        return round(self.duration / self.h)


@dataclass(frozen=True, slots=True)
class AnalysisSettings:
    """Friction model, pyramid, reference point and length scale of ``closure`` and ``equilibrium``.

    ``reference`` is ``"centroid"`` (the contacts' centroid, default),
    ``"com"`` (the centre of mass of the scene's one movable body) or a point;
    ``length_scale`` (former name ``torque_scale``) divides the moments of
    closure, equilibrium and quality (``None``: the grasp's radius about the
    reference).

    Examples
    --------
    >>> AnalysisSettings().friction, AnalysisSettings().edges, AnalysisSettings().reference
    ('pyramid', 8, 'centroid')
    """

    friction: str = "pyramid"
    edges: int = PYRAMID_EDGES
    torque_scale: float | None = None
    reference: str | tuple[float, ...] = "centroid"
    length_scale: float | None = None

    @property
    def scale(self) -> float | None:
        """The length dividing the moments: ``length_scale``, else ``torque_scale`` (its
        former name), else ``None`` (the grasp's radius about the reference point).

        Examples
        --------
        >>> AnalysisSettings(torque_scale=2.0).scale, AnalysisSettings().scale
        (2.0, None)
        """
        return self.length_scale if self.length_scale is not None else self.torque_scale


@dataclass(frozen=True, slots=True)
class Scene:
    """A validated scene (see :mod:`mechmanip.app.scene` for the file format).

    Attributes
    ----------
    source : str
        The file name used in messages.
    dim : int
        2 (planar) or 3 (spatial).
    info : SceneInfo
    contacts : tuple of ContactSpec
    loads : tuple of LoadSpec
    bodies : tuple of mechmanip.RigidBody
        Named bodies in the file's body frame (``body.com`` is the centre of
        mass there; ``body.points`` are relative to it).
    fixed : tuple of HalfSpaceSpec
        Fixed half-spaces.
    initial : tuple of InitialState
    simulation : SimulationSettings
    analysis : AnalysisSettings
    fixed_bodies : tuple of str
        Names of the bodies held fixed (``fixed = true``): fixed geometry with
        faces that the other bodies touch.
    tables : tuple of str
        The top-level tables the file gives (``"contacts"``, ``"simulation"``,
        ...), in file order, so that a command can say which it does not use.

    Examples
    --------
    >>> from mechmanip.app.scene import parse_scene
    >>> s = parse_scene('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n'
    ...                 '[[loads]]\\nforce = [0, -2]')
    >>> s.load_wrench().tolist()
    [0.0, -2.0, 0.0]
    """

    source: str
    dim: int
    info: SceneInfo
    contacts: tuple[ContactSpec, ...]
    loads: tuple[LoadSpec, ...]
    bodies: tuple[RigidBody, ...]
    fixed: tuple[HalfSpaceSpec, ...]
    initial: tuple[InitialState, ...]
    simulation: SimulationSettings
    analysis: AnalysisSettings
    fixed_bodies: tuple[str, ...] = ()
    tables: tuple[str, ...] = ()

    @property
    def wrench_dim(self) -> int:
        """3 for planar scenes, 6 for spatial ones."""
        return 3 if self.dim == 2 else 6

    def engine_contacts(self) -> list[Contact]:
        """The contacts as :class:`mechmanip.contact.Contact` values.

        Raises
        ------
        SceneError
            If the scene has no contacts.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> parse_scene('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]').engine_contacts()[0].dim
        2
        """
        if not self.contacts:
            raise SceneError(f"{self.source}: contacts: expected at least one [[contacts]] entry")
        return [c.to_contact() for c in self.contacts]

    def load_wrench(self) -> FloatArray:
        """The sum of all loads (a wrench about the origin).

        Raises
        ------
        SceneError
            If the scene has no loads.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('[[loads]]\\nforce = [-1, 0]\\npoint = [0, 5]\\n'
        ...                 '[[loads]]\\nwrench = [0, 0, 1]')
        >>> s.load_wrench().tolist()
        [-1.0, 0.0, 6.0]
        """
        if not self.loads:
            raise SceneError(f"{self.source}: loads: expected at least one [[loads]] entry")
        total = np.zeros(self.wrench_dim)
        for load in self.loads:
            total += np.asarray(load.wrench, dtype=np.float64)
        return total

    def weights(self) -> list[tuple[RigidBody, FloatArray]]:
        """The weight wrench of each movable body with mass, when ``[simulation] gravity`` is set.

        Each is ``m g`` applied at the body's centre of mass (moments about the
        origin of the file frame); empty without gravity. Bodies held fixed
        carry no weight.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('[[bodies]]\\nname = "box"\\nshape = "box"\\nsize = [2, 1]\\n'
        ...                 'mass = 3.0\\n[simulation]\\ngravity = [0, -10]')
        >>> [(b.name, w.tolist()) for b, w in s.weights()]
        [('box', [0.0, -30.0, 0.0])]
        """
        g = self.simulation.gravity
        if g is None:
            return []
        out = []
        for body in self.bodies:
            if body.name in self.fixed_bodies or not body.mass > 0.0:
                continue
            force = body.mass * np.asarray(g, dtype=np.float64)
            com = np.asarray(body.com, dtype=np.float64)
            if self.dim == 2:
                moment = np.array([com[0] * force[1] - com[1] * force[0]])
            else:
                moment = np.cross(com, force)
            out.append((body, np.concatenate((force, moment)) + 0.0))
        return out

    def reference_point(self) -> FloatArray | None:
        """The ``[analysis] reference`` point: ``None`` for the contacts' centroid.

        Raises
        ------
        SceneError
            For ``"com"`` unless the scene has exactly one movable body.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> parse_scene('[analysis]\\nreference = [1, 2]').reference_point().tolist()
        [1.0, 2.0]
        >>> parse_scene('[analysis]\\nreference = "centroid"').reference_point() is None
        True
        """
        ref = self.analysis.reference
        if ref == "centroid":
            return None
        if ref == "com":
            movable = [b for b in self.bodies if b.name not in self.fixed_bodies]
            if len(movable) != 1:
                raise SceneError(
                    f"{self.source}: analysis.reference: expected one movable [[bodies]] entry "
                    f'for "com", got {len(movable)}'
                )
            return np.asarray(movable[0].com, dtype=np.float64)
        return np.asarray(ref, dtype=np.float64)

    def unused_tables(self, used: set[str]) -> list[str]:
        """The file's tables not in ``used`` (``[[contacts]]``-style names, in file order).

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n'
        ...                 '[simulation]\\nh = 0.01')
        >>> s.unused_tables({"contacts"})
        ['[simulation]']
        """
        arrays = {"contacts", "loads", "bodies", "fixed", "initial"}
        return [
            f"[[{t}]]" if t in arrays else f"[{t}]"
            for t in self.tables
            if t not in used and t != "scene"
        ]

    def body_index(self, name: str) -> int:
        """Index of the body called ``name``.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('[[bodies]]\\nname = "a"\\nshape = "disc"\\nradius = 1.0\\nmass = 1.0')
        >>> s.body_index("a")
        0
        """
        for i, b in enumerate(self.bodies):
            if b.name == name:
                return i
        raise SceneError(f"{self.source}: expected a body named {name!r}")

    def is_fixed(self, name: str) -> bool:
        """Whether the body called ``name`` is held fixed (``fixed = true`` in the file).

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('[[bodies]]\\nname = "a"\\nshape = "box"\\nsize = [1, 1]\\n'
        ...                 'mass = 1.0\\nfixed = true')
        >>> s.is_fixed("a")
        True
        """
        self.body_index(name)
        return name in self.fixed_bodies

    def simulator(
        self, *, penetration_rtol: float = SCENE_PENETRATION_RTOL, **deprecated: float
    ) -> Simulator:
        """A :class:`mechmanip.lcp.dynamics.Simulator` placed in the initial state.

        The simulator takes the scene's :class:`mechmanip.RigidBody` values;
        each initial pose (of the file's body frame; bodies without an
        ``[[initial]]`` entry have pose zero) is converted to the centre of
        mass, and each initial velocity is that of the centre of mass. Loads
        with a ``body`` (default: the first body) are applied as constant
        wrenches.

        Parameters
        ----------
        penetration_rtol : float
            Largest initial penetration of a body into a fixed half-space,
            relative to the body's size (its largest point distance from the
            centre of mass plus its radius). The old keyword
            ``penetration_tol`` is accepted for one release, with a
            DeprecationWarning.

        Raises
        ------
        SceneError
            If the scene has no bodies, a body starts inside fixed geometry
            (deeper than ``penetration_rtol``), or the engine rejects a value.

        Examples
        --------
        >>> from mechmanip.app.scene import parse_scene
        >>> s = parse_scene('''
        ... [[bodies]]
        ... name = "disc"
        ... shape = "disc"
        ... radius = 0.5
        ... mass = 1.0
        ... [[fixed]]
        ... normal = [0.0, 1.0]
        ... [[initial]]
        ... body = "disc"
        ... pose = [0.0, 0.5, 0.0]
        ... [simulation]
        ... h = 0.01
        ... duration = 0.1
        ... gravity = [0.0, -9.81]
        ... ''')
        >>> sim = s.simulator()
        >>> round(float(sim.run(s.simulation.duration).poses[-1, 0, 1]), 6)
        0.5
        """
        rtol = _penetration_rtol(penetration_rtol, deprecated)
        if not self.bodies:
            raise SceneError(f"{self.source}: bodies: expected at least one [[bodies]] entry")
        from mechmanip.lcp.dynamics import HalfSpace, Simulator

        try:
            halfspaces = [HalfSpace(f.normal, f.offset, f.mu, f.restitution) for f in self.fixed]
            settings = self.simulation
            sim = Simulator(
                list(self.bodies),
                halfspaces,
                h=settings.h,
                gravity=settings.gravity,
                method=settings.method,
                edges=settings.edges,
                activation=settings.activation,
                impact_speed=settings.impact_speed,
            )
            states = {state.body: state for state in self.initial}
            n = 3 if self.dim == 2 else 6
            for i, b in enumerate(self.bodies):
                # bodies without an [[initial]] entry start with their file frame at the origin
                state = states.get(b.name, InitialState(b.name, (0.0,) * n, (0.0,) * n))
                sim.place(i, com_pose(b, state.pose), state.velocity)
            for i, b in enumerate(self.bodies):
                if b.name in self.fixed_bodies:
                    sim.fix(i)
            if self.fixed:
                _check_penetration(self, sim.gaps(), rtol)
            for load in self.loads:
                i = 0 if load.body is None else self.body_index(load.body)
                sim.apply(i, np.asarray(sim.applied[i]) + np.asarray(load.wrench))
        except SceneError:
            raise
        except MechmanipError as exc:
            raise SceneError(f"{self.source}: {' '.join(str(exc).split())}") from None
        return sim


def com_pose(body: RigidBody, pose: tuple[float, ...] | FloatArray) -> FloatArray:
    """The pose of a body's centre of mass, given the pose of its file (body) frame.

    Planar poses are ``(x, y, theta)``: the centre of mass ``body.com`` of the
    body frame moves to ``(x, y) + R(theta) com``. Spatial scene bodies have
    their centre of mass at the frame origin, so their poses are unchanged.

    Examples
    --------
    >>> from mechmanip import Polygon, RigidBody
    >>> b = RigidBody.from_shape(Polygon([[0, 0], [2, 0], [2, 2], [0, 2]]), mass=1.0)
    >>> com_pose(b, (0.0, 0.0, math.pi / 2)).round(12).tolist()
    [-1.0, 1.0, 1.570796326795]
    """
    p = np.array(pose, dtype=np.float64)
    if body.dim == 2:
        c, s = math.cos(p[2]), math.sin(p[2])
        cx, cy = body.com
        p = p + np.array([c * cx - s * cy, s * cx + c * cy, 0.0])
    return p


def _penetration_rtol(rtol: float, deprecated: dict[str, float]) -> float:
    """``penetration_rtol``, or the deprecated ``penetration_tol`` (with a warning)."""
    unknown = set(deprecated) - {"penetration_tol"}
    if unknown:
        raise TypeError(f"simulator() got an unexpected keyword argument {sorted(unknown)[0]!r}")
    if "penetration_tol" in deprecated:
        warnings.warn(
            "Scene.simulator(penetration_tol=...) is deprecated; use penetration_rtol "
            "(the old keyword goes in the next release)",
            DeprecationWarning,
            stacklevel=3,
        )
        return float(deprecated["penetration_tol"])
    return float(rtol)


def _check_penetration(scene: Scene, gaps: FloatArray, rtol: float) -> None:
    """Reject an initial state with a body inside a fixed half-space (gaps: body, point, plane)."""
    for i, b in enumerate(scene.bodies):
        if b.name in scene.fixed_bodies:
            continue
        size = float(np.abs(np.asarray(b.points)).max(initial=0.0)) + b.radius
        depth = -float(np.min(gaps[i][np.isfinite(gaps[i])], initial=0.0))
        if depth > rtol * size:
            j = int(np.unravel_index(np.argmin(np.where(np.isfinite(gaps[i]), gaps[i], np.inf)),
                                     gaps[i].shape)[1])  # fmt: skip
            states = [k for k, s in enumerate(scene.initial) if s.body == b.name]
            where = f"initial[{states[0]}].pose" if states else f"bodies[{i}] (no [[initial]] pose)"
            raise SceneError(
                f"{scene.source}: {where}: expected body {b.name!r} outside the fixed "
                f"geometry, got it {depth:.3g} deep inside fixed[{j}]"
            )
