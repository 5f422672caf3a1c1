"""Scene files: bodies, contacts, loads, fixed geometry and simulation settings in TOML or JSON.

A scene file describes one mechanical situation for the ``mechmanip`` command
line (``closure``, ``equilibrium``, ``simulate``). It is read with the standard
library only (:mod:`tomllib` or :mod:`json`); nothing in it is evaluated, so a
scene file can never run code. Every field is checked: unknown keys, wrong
types, NaN or infinity, zero normals, negative friction, numbers beyond
:data:`MAX_MAGNITUDE`, too many items: each raises a :class:`SceneError` whose
one-line message names the file, the field path and what was expected, e.g.
``grasp.toml: contacts[2].normal: expected a non-zero vector, got [0.0, 0.0]``.

Format (every table optional; each command says what it needs)::

    [scene]                      # metadata
    name = "square with four frictionless fingers"
    reference = "Mason 2001, figure 5.8"
    description = "..."
    dim = 2                      # optional; otherwise inferred and checked

    [[contacts]]                 # closure, equilibrium
    point = [-1.0, -1.0]         # 2 (planar) or 3 (spatial) coordinates
    normal = [0.0, 1.0]          # pushes on the body; any non-zero length, normalised
    mu = 0.0                     # >= 0 (default 0)
    model = "frictionless"       # "frictionless", "coulomb" (default), "soft_finger"
    torsion = 0.0                # soft fingers only (a length)

    [[loads]]                    # equilibrium: summed, moments about the origin;
                                 # simulate: a constant wrench on one body, point
                                 # relative to its centre of mass (world axes)
    force = [-1.0, 0.0]
    point = [0.0, 5.0]           # where the force acts (default: origin / centre of mass)
    torque = 0.0                 # planar moment, or a 3-vector in space
    # or: wrench = [fx, fy, n] / [fx, fy, fz, nx, ny, nz]
    body = "wrench"              # simulate: the body it acts on (default: the first)

    [[bodies]]                   # simulate
    name = "wrench"              # unique
    shape = "polygon"            # "box" (size = [w, h] or [a, b, c]), "disc" or
                                 # "sphere" (radius = r), "polygon" (planar, simple;
                                 # vertices in the file frame), "points" (points =
                                 # [[x, y], ...], radius, mass and inertia required)
    vertices = [[0, 0], [3, 0], [3, 0.2], [0.2, 0.2], [0.2, 1], [0, 1]]
    density = 1.0                # or mass = ... (uniform bodies)
    # inertia = 0.74             # overrides: planar moment about the centre of mass,
                                 # or a 3 x 3 symmetric positive-definite matrix
    mu = 0.0                     # surface friction (bodies touching use the geometric mean)
    fixed = false                # boxes only: fixed geometry whose faces others touch

    [[fixed]]                    # fixed half-spaces n . x >= offset
    normal = [0.0, 1.0]
    offset = 0.0
    mu = 0.25
    restitution = 0.0

    [[initial]]                  # initial state of a named body
    body = "wrench"
    pose = [0.5, 0.0, 0.0]       # (x, y, theta) or (x, y, z, rx, ry, rz) of the file frame
    velocity = [0.0, 0.0, 0.0]

    [simulation]
    h = 0.005                    # time step, 1e-9 <= h <= 1 (default 0.001)
    duration = 1.5               # at most MAX_STEPS steps (default 1)
    gravity = [-4.7, -8.6]       # default zero
    method = "stewart-trinkle"   # or "anitescu-qp", "anitescu-socp"
    edges = 4                    # friction-pyramid edges of spatial contacts
    activation = 0.001           # contacts with a smaller gap (plus the step's
                                 # travel toward the surface) enter a step
    impact_speed = 0.001         # faster approaches use Newton restitution

    [analysis]                   # closure and equilibrium settings
    friction = "pyramid"         # or "cone"
    edges = 8
    torque_scale = 1.0

Conversion to the engines' inputs (:meth:`Scene.engine_contacts`,
:meth:`Scene.load_wrench`, :meth:`Scene.simulator`) imports :mod:`mechmanip.lcp`
only when a simulator is built, so ``import mechmanip`` stays light.

Examples
--------
>>> from mechmanip.app.scene import parse_scene
>>> scene = parse_scene('''
... [[contacts]]
... point = [1.0, 0.0]
... normal = [-2.0, 0.0]
... mu = 0.5
... ''', source="grasp.toml")
>>> scene.dim, scene.contacts[0].normal
(2, (-1.0, 0.0))
>>> parse_scene('[[contacts]]\\npoint = [1.0, 0.0]\\nnormal = [0, 0]', source="bad.toml")
Traceback (most recent call last):
...
mechmanip.app.scene.SceneError: bad.toml: contacts[0].normal: expected a non-zero vector, got [0, 0]
"""

from __future__ import annotations

import json
import math
import tomllib
import unicodedata
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, NoReturn

import numpy as np

from mechmanip.contact import Contact, ContactModel
from mechmanip.errors import MechmanipError, ValidationError
from mechmanip.typing import FloatArray

if TYPE_CHECKING:  # pragma: no cover
    from mechmanip.lcp.dynamics import Simulator

__all__ = [
    "MAX_BYTES",
    "MAX_ITEMS",
    "MAX_MAGNITUDE",
    "MAX_STEPS",
    "AnalysisSettings",
    "BodySpec",
    "ContactSpec",
    "HalfSpaceSpec",
    "InitialState",
    "LoadSpec",
    "Scene",
    "SceneError",
    "SceneInfo",
    "SimulationSettings",
    "load_scene",
    "parse_scene",
]

#: Largest absolute value of any number in a scene file.
MAX_MAGNITUDE = 1e9
#: Largest number of items in any list (contacts, bodies, vertices, ...).
MAX_ITEMS = 1000
#: Largest scene file, in bytes.
MAX_BYTES = 2_000_000
#: Largest number of simulation steps (``duration / h``).
MAX_STEPS = 10_000_000
#: Shortest time step accepted.
_MIN_STEP = 1e-9
#: Shortest normal or direction accepted (it is normalised).
_MIN_NORM = 1e-9

_BODY_SHAPES = ("box", "disc", "sphere", "polygon", "points")
_METHODS = ("stewart-trinkle", "anitescu-qp", "anitescu-socp")


class SceneError(ValidationError):
    """A scene file cannot be read or does not describe a valid scene.

    The message is one line: ``FILE: FIELD: expected WHAT, got VALUE``.
    """


# ----------------------------------------------------------------------------
# The schema
# ----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class SceneInfo:
    """Scene metadata: a name, the book reference and a description.

    Examples
    --------
    >>> parse_scene('[scene]\\nname = "pipe clamp"').info.name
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
class BodySpec:
    """A rigid body for ``simulate``: shape, inertia, contact points and friction.

    Attributes
    ----------
    name : str
    shape : str
        ``"box"``, ``"disc"``, ``"sphere"``, ``"polygon"`` or ``"points"``.
    mass : float
    inertia : tuple of tuple of float
        ``((I,),)`` planar about the centre of mass, or the 3 x 3 body matrix.
    points : tuple of tuple of float
        Contact points relative to the centre of mass.
    radius : float
        Disc or sphere radius (0 for corner points).
    size : tuple of float
        Box side lengths (empty otherwise).
    centroid : tuple of float
        Centre of mass in the file's body frame (non-zero for polygons).
    mu : float
    fixed : bool

    Examples
    --------
    >>> s = parse_scene('[[bodies]]\\nname = "b"\\nshape = "box"\\nsize = [2.0, 1.0]\\nmass = 6.0')
    >>> s.bodies[0].inertia
    ((2.5,),)
    """

    name: str
    shape: str
    mass: float
    inertia: tuple[tuple[float, ...], ...]
    points: tuple[tuple[float, ...], ...]
    radius: float
    size: tuple[float, ...]
    centroid: tuple[float, ...]
    mu: float
    fixed: bool


@dataclass(frozen=True, slots=True)
class HalfSpaceSpec:
    """Fixed geometry ``{x : normal . x >= offset}``.

    Examples
    --------
    >>> parse_scene('[[fixed]]\\nnormal = [0, 3]\\noffset = 1').fixed[0].normal
    (0.0, 1.0)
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

    Examples
    --------
    >>> SimulationSettings().steps
    1000
    """

    h: float = 1e-3
    duration: float = 1.0
    gravity: tuple[float, ...] | None = None
    method: str = "stewart-trinkle"
    edges: int = 4
    activation: float = 1e-3
    impact_speed: float = 1e-3

    @property
    def steps(self) -> int:
        """Number of steps, ``round(duration / h)``."""
        return round(self.duration / self.h)


@dataclass(frozen=True, slots=True)
class AnalysisSettings:
    """Friction model and pyramid settings of ``closure`` and ``equilibrium``.

    Examples
    --------
    >>> AnalysisSettings().friction
    'pyramid'
    """

    friction: str = "pyramid"
    edges: int = 8
    torque_scale: float = 1.0


@dataclass(frozen=True, slots=True)
class Scene:
    """A validated scene (see the module docstring for the file format).

    Examples
    --------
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
    bodies: tuple[BodySpec, ...]
    fixed: tuple[HalfSpaceSpec, ...]
    initial: tuple[InitialState, ...]
    simulation: SimulationSettings
    analysis: AnalysisSettings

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

    def body_index(self, name: str) -> int:
        """Index of the body called ``name``.

        Examples
        --------
        >>> s = parse_scene('[[bodies]]\\nname = "a"\\nshape = "disc"\\nradius = 1.0\\nmass = 1.0')
        >>> s.body_index("a")
        0
        """
        for i, b in enumerate(self.bodies):
            if b.name == name:
                return i
        raise SceneError(f"{self.source}: expected a body named {name!r}")

    def simulator(self, *, penetration_tol: float = 1e-6) -> Simulator:
        """A :class:`mechmanip.lcp.dynamics.Simulator` placed in the initial state.

        Bodies are built in their centre-of-mass frames; each initial pose (of
        the file's body frame; bodies without an ``[[initial]]`` entry have
        pose zero) is converted to the centre of mass, and each initial
        velocity is that of the centre of mass. Loads with a ``body``
        (default: the first body) are applied as constant wrenches.

        Parameters
        ----------
        penetration_tol : float
            Largest initial penetration of a body into a fixed half-space,
            relative to the body's size (its largest point distance from the
            centre of mass plus its radius).

        Raises
        ------
        SceneError
            If the scene has no bodies, a body starts inside fixed geometry
            (deeper than ``penetration_tol``), or the engine rejects a value.

        Examples
        --------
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
        if not self.bodies:
            raise SceneError(f"{self.source}: bodies: expected at least one [[bodies]] entry")
        from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator

        try:
            bodies = [_engine_body(Body, b) for b in self.bodies]
            halfspaces = [HalfSpace(f.normal, f.offset, f.mu, f.restitution) for f in self.fixed]
            settings = self.simulation
            sim = Simulator(
                bodies,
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
                pose = np.asarray(state.pose, dtype=np.float64)
                if self.dim == 2:
                    c, s = math.cos(pose[2]), math.sin(pose[2])
                    cx, cy = b.centroid
                    pose = pose + np.array([c * cx - s * cy, s * cx + c * cy, 0.0])
                sim.place(i, pose, state.velocity)
            for i, b in enumerate(self.bodies):
                if b.fixed:
                    sim.fix(i)
            if self.fixed:
                _check_penetration(self, sim.gaps(), penetration_tol)
            for load in self.loads:
                i = 0 if load.body is None else self.body_index(load.body)
                sim.apply(i, np.asarray(sim.applied[i]) + np.asarray(load.wrench))
        except SceneError:
            raise
        except MechmanipError as exc:
            raise SceneError(f"{self.source}: {_one_line(str(exc))}") from None
        return sim


def _check_penetration(scene: Scene, gaps: FloatArray, tol: float) -> None:
    """Reject an initial state with a body inside a fixed half-space (gaps: body, point, plane)."""
    for i, b in enumerate(scene.bodies):
        if b.fixed:
            continue
        size = float(np.abs(np.asarray(b.points)).max(initial=0.0)) + b.radius
        depth = -float(np.min(gaps[i][np.isfinite(gaps[i])], initial=0.0))
        if depth > tol * max(size, 1e-300):
            j = int(np.unravel_index(np.argmin(np.where(np.isfinite(gaps[i]), gaps[i], np.inf)),
                                     gaps[i].shape)[1])  # fmt: skip
            states = [k for k, s in enumerate(scene.initial) if s.body == b.name]
            where = f"initial[{states[0]}].pose" if states else f"bodies[{i}] (no [[initial]] pose)"
            raise SceneError(
                f"{scene.source}: {where}: expected body {b.name!r} outside the fixed "
                f"geometry, got it {depth:.3g} deep inside fixed[{j}]"
            )


def _engine_body(body_cls: Any, b: BodySpec) -> Any:
    inertia = np.asarray(b.inertia, dtype=np.float64)
    points = np.asarray(b.points, dtype=np.float64)
    faces = None
    if b.shape == "box":
        template = (
            body_cls.planar_box(b.size[0], b.size[1], b.mass, mu=b.mu)
            if len(b.size) == 2
            else body_cls.box(b.size, b.mass, mu=b.mu)
        )
        faces = template.faces
    return body_cls(b.mass, inertia, points, b.radius, faces=faces, mu=b.mu)


# ----------------------------------------------------------------------------
# Reading
# ----------------------------------------------------------------------------


def load_scene(path: str | Path) -> Scene:
    """Read and validate a ``.toml`` or ``.json`` scene file.

    Parameters
    ----------
    path : str or pathlib.Path
        The file; its suffix chooses the parser (``.toml`` or ``.json``).

    Returns
    -------
    Scene

    Raises
    ------
    SceneError
        If the file cannot be read, parsed or validated (one-line message
        naming the file, the field and what was expected).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "s.json"
    ...     _ = p.write_text('{"contacts": [{"point": [0, 0], "normal": [0, 1]}]}')
    ...     load_scene(p).contacts[0].model
    'coulomb'
    """
    p = Path(path)
    source = str(path)
    suffix = p.suffix.lower()
    if suffix not in (".toml", ".json"):
        raise SceneError(f"{source}: expected a .toml or .json scene file, got suffix {suffix!r}")
    try:
        with p.open("rb") as handle:
            data = handle.read(MAX_BYTES + 1)
    except OSError as exc:
        raise SceneError(f"{source}: cannot read the file: {exc.strerror or exc}") from None
    if len(data) > MAX_BYTES:
        raise SceneError(f"{source}: expected a file of at most {MAX_BYTES} bytes")
    try:
        text = data.decode("utf-8-sig")  # a byte-order mark (some editors write one) is skipped
    except UnicodeDecodeError as exc:
        raise SceneError(
            f"{source}: expected UTF-8 text, got an undecodable byte at {exc.start}"
        ) from None
    return parse_scene(text, source=source, format=suffix[1:])


def _reject_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"duplicate key {key!r}")
        out[key] = value
    return out


def _one_line(text: str) -> str:
    return " ".join(text.split())


def parse_scene(text: str, *, source: str = "<scene>", format: str = "toml") -> Scene:
    """Parse and validate scene text (``format="toml"`` or ``"json"``).

    Parameters
    ----------
    text : str
        The file content.
    source : str
        Name used in error messages (the file path).
    format : {"toml", "json"}

    Returns
    -------
    Scene

    Raises
    ------
    SceneError

    Examples
    --------
    >>> parse_scene('{"contacts": [{"point": [0, 0], "normal": [0, 1], "mu": -1}]}',
    ...             source="s.json", format="json")
    Traceback (most recent call last):
    ...
    mechmanip.app.scene.SceneError: s.json: contacts[0].mu: expected a number >= 0, got -1
    """
    if not isinstance(text, str):
        raise SceneError(f"{source}: expected scene text (str), got {type(text).__name__}")
    if len(text) > MAX_BYTES:
        raise SceneError(f"{source}: expected at most {MAX_BYTES} characters")
    try:
        if format == "toml":
            raw: Any = tomllib.loads(text)
        elif format == "json":
            # NaN and Infinity parse to floats; the field checks reject them by name
            raw = json.loads(text, object_pairs_hook=_reject_duplicates)
        else:
            raise SceneError(f"{source}: expected format 'toml' or 'json', got {format!r}")
    except SceneError:
        raise
    except RecursionError:
        raise SceneError(f"{source}: expected a shallow document, got nesting too deep") from None
    except (ValueError, TypeError) as exc:  # TOMLDecodeError and JSONDecodeError are ValueErrors
        raise SceneError(
            f"{source}: cannot parse {format.upper()}: {_one_line(str(exc))}"
        ) from None
    return _Reader(source).scene(raw)


# ----------------------------------------------------------------------------
# Validation
# ----------------------------------------------------------------------------


def _show(value: Any) -> str:
    if isinstance(value, _Raw):
        return str(value)
    try:
        text = json.dumps(value) if not isinstance(value, float) else repr(value)
    except (TypeError, ValueError):
        text = repr(value)
    text = _one_line(text)
    return text if len(text) <= 60 else text[:57] + "..."


class _Raw(str):
    """A description shown as is in an error message (not as a value)."""


def _type_name(value: Any) -> Any:
    """What to show for a value of the wrong type: containers by kind, scalars by value."""
    if isinstance(value, Mapping):
        return _Raw("a table")
    if isinstance(value, list):
        return _Raw("a list of " + _count(len(value), "item"))
    return value


class _Geometry(NamedTuple):
    """One body shape: dimension, area or volume, inertia per unit mass, contact points
    (from the centre of mass), radius, box size and the centroid in the file's frame."""

    dim: int
    measure: float
    unit_inertia: Sequence[Sequence[float]]
    points: Sequence[tuple[float, ...]]
    radius: float
    size: tuple[float, ...]
    centroid: tuple[float, ...]


class _Reader:
    """Validates the parsed document, field by field, naming each path in errors."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, expected: str, got: Any = None, *, show: bool = True) -> NoReturn:
        tail = f", got {_show(got)}" if show else ""
        where = f"{path}: " if path else ""
        raise SceneError(f"{self.source}: {where}expected {expected}{tail}")

    # -- primitives --------------------------------------------------------------
    def table(
        self, value: Any, path: str, required: Sequence[str], optional: Sequence[str]
    ) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            self.fail(path, "a table", _type_name(value), show=True)
        allowed = set(required) | set(optional)
        for key in value:
            if key not in allowed:
                keys = ", ".join(sorted(allowed)) or "none"
                where = _join(path, str(key))
                raise SceneError(f"{self.source}: {where}: unknown field; expected one of: {keys}")
        for key in required:
            if key not in value:
                self.fail(_join(path, key), "a value (this field is required)", show=False)
        return dict(value)

    def items(self, value: Any, path: str, *, max_items: int = MAX_ITEMS) -> list[Any]:
        if not isinstance(value, list):
            self.fail(path, "a list", _type_name(value))
        if len(value) > max_items:
            self.fail(path, f"at most {max_items} items", _Raw(_count(len(value), "item")))
        return value

    def real(
        self,
        value: Any,
        path: str,
        *,
        lo: float = -MAX_MAGNITUDE,
        hi: float = MAX_MAGNITUDE,
        lo_open: bool = False,
    ) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            self.fail(path, "a number", _type_name(value))
        try:
            x = float(value)
        except OverflowError:
            self.fail(path, f"a number of magnitude at most {MAX_MAGNITUDE:g}", value)
        if not math.isfinite(x):
            self.fail(path, "a finite number", value)
        if abs(x) > MAX_MAGNITUDE:
            self.fail(path, f"a number of magnitude at most {MAX_MAGNITUDE:g}", value)
        if lo_open and x <= lo:
            self.fail(path, f"a number > {lo:g}", value)
        if x < lo:
            self.fail(path, f"a number >= {lo:g}", value)
        if x > hi:
            self.fail(path, f"a number <= {hi:g}", value)
        return x

    def integer(self, value: Any, path: str, *, lo: int, hi: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(path, "an integer", _type_name(value))
        if not lo <= value <= hi:
            self.fail(path, f"an integer in [{lo}, {hi}]", value)
        return int(value)

    def text(self, value: Any, path: str, *, max_len: int = 10_000, multiline: bool = False) -> str:
        if not isinstance(value, str):
            self.fail(path, "a string", _type_name(value))
        if len(value) > max_len:
            self.fail(
                path, f"a string of at most {max_len} characters", _Raw(f"{len(value)} characters")
            )
        allowed = "\n\t" if multiline else ""
        for i, ch in enumerate(value):
            # control and format characters (NUL, ESC, newlines, bidi overrides) would corrupt
            # the one-line output of the commands or a terminal
            if ch not in allowed and unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp"):
                where = "a single line of " if not multiline else ""
                self.fail(
                    path,
                    f"{where}printable text",
                    _Raw(f"control character U+{ord(ch):04X} at position {i}"),
                )
        return value

    def choice(self, value: Any, path: str, options: Sequence[str]) -> str:
        s = self.text(value, path, max_len=100)
        if s not in options:
            self.fail(path, "one of " + ", ".join(repr(o) for o in options), s)
        return s

    def flag(self, value: Any, path: str) -> bool:
        if not isinstance(value, bool):
            self.fail(path, "true or false", _type_name(value))
        return value

    def vector(
        self, value: Any, path: str, sizes: Sequence[int], *, nonzero: bool = False
    ) -> tuple[float, ...]:
        if not isinstance(value, list):
            self.fail(path, f"a list of {_sizes(sizes)} numbers", _type_name(value))
        if len(value) not in sizes:
            self.fail(path, f"a list of {_sizes(sizes)} numbers", _Raw(_count(len(value), "item")))
        out = tuple(self.real(v, f"{path}[{i}]") for i, v in enumerate(value))
        if nonzero and math.sqrt(sum(x * x for x in out)) < _MIN_NORM:
            self.fail(path, "a non-zero vector", value)
        return out

    def unit(self, value: Any, path: str, sizes: Sequence[int]) -> tuple[float, ...]:
        v = self.vector(value, path, sizes, nonzero=True)
        n = math.sqrt(sum(x * x for x in v))
        return tuple(x / n for x in v)

    # -- the document ----------------------------------------------------------------
    def scene(self, raw: Any) -> Scene:
        top = self.table(
            raw,
            "",
            (),
            ("scene", "contacts", "loads", "bodies", "fixed", "initial", "simulation", "analysis"),
        )
        info, declared = self.info(top.get("scene", {}))
        dims: dict[str, int] = {}
        if declared is not None:
            dims["scene.dim"] = declared
        contacts = tuple(
            self.contact(c, f"contacts[{i}]", dims)
            for i, c in enumerate(self.items(top.get("contacts", []), "contacts"))
        )
        bodies = tuple(
            self.body(b, f"bodies[{i}]", dims)
            for i, b in enumerate(self.items(top.get("bodies", []), "bodies", max_items=100))
        )
        fixed = tuple(
            self.halfspace(f, f"fixed[{i}]", dims)
            for i, f in enumerate(self.items(top.get("fixed", []), "fixed"))
        )
        simulation = self.simulation(top.get("simulation", {}), dims)
        dim = next(iter(dims.values()), 2)
        loads = tuple(
            self.load(x, f"loads[{i}]", dim, dims)
            for i, x in enumerate(self.items(top.get("loads", []), "loads"))
        )
        dim = next(iter(dims.values()), 2)
        initial = tuple(
            self.initial(x, f"initial[{i}]", dim)
            for i, x in enumerate(self.items(top.get("initial", []), "initial", max_items=1000))
        )
        analysis = self.analysis(top.get("analysis", {}))
        names = [b.name for b in bodies]
        for i, b in enumerate(bodies):
            if b.name in names[:i]:
                self.fail(f"bodies[{i}].name", "a name not used by another body", b.name)
        for i, state in enumerate(initial):
            if state.body not in names:
                self.fail(f"initial[{i}].body", "the name of a body in [[bodies]]", state.body)
            if [s.body for s in initial[:i]].count(state.body):
                self.fail(f"initial[{i}].body", "one initial state per body", state.body)
        for i, load in enumerate(loads):
            if load.body is not None and load.body not in names:
                self.fail(f"loads[{i}].body", "the name of a body in [[bodies]]", load.body)
        if bodies and simulation.steps > MAX_STEPS:
            self.fail(
                "simulation.duration",
                f"at most {MAX_STEPS} steps of length h",
                _Raw(f"{simulation.steps} steps"),
                show=True,
            )
        return Scene(
            self.source, dim, info, contacts, loads, bodies, fixed, initial, simulation, analysis
        )

    def dimension(self, dims: dict[str, int], path: str, dim: int) -> None:
        for where, d in dims.items():
            if d != dim:
                self.fail(
                    path,
                    f"{d}-dimensional data like {where} (a scene is all planar or all spatial)",
                    _Raw(f"{dim} coordinates"),
                )
        dims.setdefault(path, dim)

    def info(self, value: Any) -> tuple[SceneInfo, int | None]:
        t = self.table(value, "scene", (), ("name", "reference", "description", "dim"))
        dim = None
        if "dim" in t:
            dim = self.integer(t["dim"], "scene.dim", lo=2, hi=3)
        return (
            SceneInfo(
                self.text(t.get("name", ""), "scene.name"),
                self.text(t.get("reference", ""), "scene.reference"),
                self.text(t.get("description", ""), "scene.description", multiline=True),
            ),
            dim,
        )

    def contact(self, value: Any, path: str, dims: dict[str, int]) -> ContactSpec:
        t = self.table(value, path, ("point", "normal"), ("mu", "model", "torsion"))
        point = self.vector(t["point"], f"{path}.point", (2, 3))
        self.dimension(dims, f"{path}.point", len(point))
        normal = self.unit(t["normal"], f"{path}.normal", (len(point),))
        mu = self.real(t.get("mu", 0.0), f"{path}.mu", lo=0.0)
        options = [m.value for m in ContactModel]
        model = self.choice(t.get("model", "coulomb"), f"{path}.model", options)
        torsion = self.real(t.get("torsion", 0.0), f"{path}.torsion", lo=0.0)
        if model == "frictionless" and mu != 0.0:
            self.fail(f"{path}.mu", "0 for a frictionless contact (or model = 'coulomb')", mu)
        if model == "soft_finger" and len(point) == 2:
            self.fail(f"{path}.model", "'coulomb' or 'frictionless' for a planar contact", model)
        if torsion != 0.0 and model != "soft_finger":
            self.fail(f"{path}.torsion", "0 unless model = 'soft_finger'", torsion)
        return ContactSpec(point, normal, mu, model, torsion)

    def load(self, value: Any, path: str, dim: int, dims: dict[str, int]) -> LoadSpec:
        t = self.table(value, path, (), ("force", "point", "torque", "wrench", "body"))
        body = None if "body" not in t else self.text(t["body"], f"{path}.body", max_len=200)
        if "wrench" in t:
            for key in ("force", "point", "torque"):
                if key in t:
                    self.fail(f"{path}.{key}", "either wrench or force/point/torque, not both",
                              show=False)  # fmt: skip
            w = self.vector(t["wrench"], f"{path}.wrench", (3, 6))
            self.dimension(dims, f"{path}.wrench", 2 if len(w) == 3 else 3)
            return LoadSpec(w, body)
        if "force" not in t:
            self.fail(f"{path}.force", "a value (or a wrench)", show=False)
        f = self.vector(t["force"], f"{path}.force", (2, 3))
        self.dimension(dims, f"{path}.force", len(f))
        p = self.vector(t.get("point", [0.0] * len(f)), f"{path}.point", (len(f),))
        if len(f) == 2:
            torque = self.real(t.get("torque", 0.0), f"{path}.torque")
            moment = p[0] * f[1] - p[1] * f[0] + torque
            return LoadSpec((f[0], f[1], moment), body)
        tq = self.vector(t.get("torque", [0.0, 0.0, 0.0]), f"{path}.torque", (3,))
        m = np.cross(p, f) + np.asarray(tq)
        return LoadSpec((*f, *(float(x) for x in m)), body)

    def body(self, value: Any, path: str, dims: dict[str, int]) -> BodySpec:
        t = self.table(
            value,
            path,
            ("name", "shape"),
            ("size", "radius", "vertices", "points", "mass", "density", "inertia", "mu", "fixed"),
        )
        name = self.text(t["name"], f"{path}.name", max_len=200)
        if not name or any(ch in name for ch in ',\n\r"') or name != name.strip():
            self.fail(f"{path}.name", "a non-empty name without commas, quotes or newlines", name)
        shape = self.choice(t["shape"], f"{path}.shape", _BODY_SHAPES)
        fields = {
            "box": ("size",),
            "disc": ("radius",),
            "sphere": ("radius",),
            "polygon": ("vertices",),
            "points": ("points",),
        }[shape]
        for key in ("size", "radius", "vertices", "points"):
            if key in t and key not in fields and not (shape == "points" and key == "radius"):
                self.fail(f"{path}.{key}", f"no {key} for shape {shape!r}", show=False)
        for key in fields:
            if key not in t:
                self.fail(f"{path}.{key}", f"a value (required for shape {shape!r})", show=False)
        if ("mass" in t) == ("density" in t) and shape != "points":
            self.fail(f"{path}.mass", "exactly one of mass or density", show=False)
        if shape == "points" and ("mass" not in t or "inertia" not in t or "density" in t):
            self.fail(f"{path}.mass", "mass and inertia (not density) for shape 'points'",
                      show=False)  # fmt: skip
        mu = self.real(t.get("mu", 0.0), f"{path}.mu", lo=0.0)
        fixed = self.flag(t.get("fixed", False), f"{path}.fixed")
        if fixed and shape != "box":
            self.fail(f"{path}.fixed", "false unless shape = 'box' (fixed geometry has faces)",
                      fixed)  # fmt: skip

        mass = self.real(t["mass"], f"{path}.mass", lo=0.0, lo_open=True) if "mass" in t else None
        density = (
            self.real(t["density"], f"{path}.density", lo=0.0, lo_open=True)
            if "density" in t
            else None
        )
        g = self.geometry(t, path, shape)
        if mass is not None:
            m = mass
        else:  # uniform density times the area (planar) or volume (spatial)
            assert density is not None
            m = density * g.measure
            if m > MAX_MAGNITUDE:
                found = _Raw(f"mass {m:.3g}")
                self.fail(f"{path}.density", f"a mass of at most {MAX_MAGNITUDE:g}", found)
        dim, radius, size, centroid, points = g.dim, g.radius, g.size, g.centroid, g.points
        inertia = [[m * x for x in row] for row in g.unit_inertia]
        self.dimension(dims, f"{path}.shape", dim)
        if "inertia" in t:
            inertia = self.inertia(t["inertia"], f"{path}.inertia", dim)
        return BodySpec(
            name,
            shape,
            float(m),
            tuple(tuple(float(x) for x in row) for row in inertia),
            tuple(tuple(float(x) for x in p) for p in points),
            radius,
            size,
            centroid,
            mu,
            fixed,
        )

    def geometry(self, t: dict[str, Any], path: str, shape: str) -> _Geometry:
        """Contact points, size and inertia per unit mass of one body shape."""
        if shape == "box":
            size = self.vector(t["size"], f"{path}.size", (2, 3))
            for i, x in enumerate(size):
                if x <= 0.0:
                    self.fail(f"{path}.size[{i}]", "a number > 0", x)
            half = [x / 2 for x in size]
            square = [(-1, -1), (1, -1), (1, 1), (-1, 1)]  # counter-clockwise
            cube = [(i, j, k) for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)]
            signs = square if len(size) == 2 else cube
            corners = [tuple(sg * h for sg, h in zip(c, half, strict=True)) for c in signs]
            sq = [x * x for x in size]
            unit = (
                [[(sq[0] + sq[1]) / 12]]
                if len(size) == 2
                else [
                    [(sum(sq) - sq[i]) / 12 if i == j else 0.0 for j in range(3)] for i in range(3)
                ]
            )
            return _Geometry(
                len(size), math.prod(size), unit, corners, 0.0, size, (0.0,) * len(size)
            )
        if shape in ("disc", "sphere"):
            r = self.real(t["radius"], f"{path}.radius", lo=0.0, lo_open=True)
            if shape == "disc":
                return _Geometry(
                    2, math.pi * r * r, [[0.5 * r * r]], [(0.0, 0.0)], r, (), (0.0, 0.0)
                )
            unit = (0.4 * r * r * np.eye(3)).tolist()
            return _Geometry(3, 4 / 3 * math.pi * r**3, unit, [(0.0,) * 3], r, (), (0.0,) * 3)
        if shape == "polygon":
            rows = self.items(t["vertices"], f"{path}.vertices", max_items=1000)
            verts = [self.vector(v, f"{path}.vertices[{i}]", (2,)) for i, v in enumerate(rows)]
            if len(verts) < 3:
                found = _Raw(_count(len(verts), "vertex", "vertices"))
                self.fail(f"{path}.vertices", "at least 3 vertices", found)
            area, cxy, j_centroid = _polygon_moments(np.array(verts))
            if not _simple_polygon(np.array(verts)) or area <= 0.0:
                self.fail(f"{path}.vertices", "a simple polygon of positive area", rows)
            c = (float(cxy[0]), float(cxy[1]))
            points = [(v[0] - c[0], v[1] - c[1]) for v in verts]
            return _Geometry(2, area, [[j_centroid / area]], points, 0.0, (), c)
        # points: corner points (and a radius) with mass and inertia given in the file
        rows = self.items(t["points"], f"{path}.points")
        if not rows:
            self.fail(f"{path}.points", "at least one point", rows)
        pts = [self.vector(v, f"{path}.points[{i}]", (2, 3)) for i, v in enumerate(rows)]
        dim = len(pts[0])
        for i, q in enumerate(pts):
            if len(q) != dim:
                self.fail(f"{path}.points[{i}]", f"{dim} coordinates like points[0]", rows[i])
        radius = self.real(t.get("radius", 0.0), f"{path}.radius", lo=0.0)
        return _Geometry(dim, 0.0, [], pts, radius, (), (0.0,) * dim)

    def inertia(self, value: Any, path: str, dim: int) -> list[list[float]]:
        if dim == 2:
            return [[self.real(value, path, lo=0.0, lo_open=True)]]
        rows = self.items(value, path, max_items=3)
        if len(rows) != 3:
            self.fail(path, "a 3 x 3 matrix (three rows of three numbers)", value)
        mat = np.array([self.vector(r, f"{path}[{i}]", (3,)) for i, r in enumerate(rows)])
        scale = float(np.abs(mat).max())
        if float(np.abs(mat - mat.T).max()) > 1e-9 * scale:
            self.fail(path, "a symmetric matrix", value)
        if float(np.linalg.eigvalsh(0.5 * (mat + mat.T)).min()) <= 1e-12 * scale:
            self.fail(path, "a positive-definite matrix", value)
        return [[float(x) for x in row] for row in mat]

    def halfspace(self, value: Any, path: str, dims: dict[str, int]) -> HalfSpaceSpec:
        t = self.table(value, path, ("normal",), ("offset", "mu", "restitution"))
        normal = self.unit(t["normal"], f"{path}.normal", (2, 3))
        self.dimension(dims, f"{path}.normal", len(normal))
        return HalfSpaceSpec(
            normal,
            self.real(t.get("offset", 0.0), f"{path}.offset"),
            self.real(t.get("mu", 0.0), f"{path}.mu", lo=0.0),
            self.real(t.get("restitution", 0.0), f"{path}.restitution", lo=0.0, hi=1.0),
        )

    def initial(self, value: Any, path: str, dim: int) -> InitialState:
        t = self.table(value, path, ("body",), ("pose", "velocity"))
        n = 3 if dim == 2 else 6
        body = self.text(t["body"], f"{path}.body", max_len=200)
        pose = self.vector(t.get("pose", [0.0] * n), f"{path}.pose", (n,))
        velocity = self.vector(t.get("velocity", [0.0] * n), f"{path}.velocity", (n,))
        return InitialState(body, pose, velocity)

    def simulation(self, value: Any, dims: dict[str, int]) -> SimulationSettings:
        t = self.table(
            value,
            "simulation",
            (),
            ("h", "duration", "gravity", "method", "edges", "activation", "impact_speed"),
        )
        d = SimulationSettings()
        h = self.real(t.get("h", d.h), "simulation.h", lo=_MIN_STEP, hi=1.0)
        duration = self.real(t.get("duration", d.duration), "simulation.duration", lo=0.0)
        gravity = None
        if "gravity" in t:
            gravity = self.vector(t["gravity"], "simulation.gravity", (2, 3))
            self.dimension(dims, "simulation.gravity", len(gravity))
        method = self.choice(t.get("method", d.method), "simulation.method", _METHODS)
        edges = self.integer(t.get("edges", d.edges), "simulation.edges", lo=3, hi=64)
        activation = self.real(t.get("activation", d.activation), "simulation.activation", lo=0.0)
        impact = self.real(t.get("impact_speed", d.impact_speed), "simulation.impact_speed", lo=0.0)
        return SimulationSettings(h, duration, gravity, method, edges, activation, impact)

    def analysis(self, value: Any) -> AnalysisSettings:
        t = self.table(value, "analysis", (), ("friction", "edges", "torque_scale"))
        d = AnalysisSettings()
        return AnalysisSettings(
            self.choice(t.get("friction", d.friction), "analysis.friction", ("pyramid", "cone")),
            self.integer(t.get("edges", d.edges), "analysis.edges", lo=3, hi=64),
            self.real(
                t.get("torque_scale", d.torque_scale), "analysis.torque_scale", lo=0.0, lo_open=True
            ),
        )


def _count(n: int, one: str, many: str | None = None) -> str:
    return f"{n} {one}" if n == 1 else f"{n} {many or one + 's'}"


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _sizes(sizes: Sequence[int]) -> str:
    return " or ".join(str(s) for s in sizes)


def _polygon_moments(v: FloatArray) -> tuple[float, FloatArray, float]:
    """Area, centroid and polar second moment about the centroid (unit density), any winding."""
    x, y = v[:, 0], v[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * float(cross.sum())
    if area == 0.0:
        return 0.0, np.zeros(2), 0.0
    cx = float(((x + xn) * cross).sum()) / (6 * area)
    cy = float(((y + yn) * cross).sum()) / (6 * area)
    j_origin = float((cross * (x * x + x * xn + xn * xn + y * y + y * yn + yn * yn)).sum()) / 12
    sign = 1.0 if area > 0 else -1.0
    area_abs = abs(area)
    j = sign * j_origin - area_abs * (cx * cx + cy * cy)
    return area_abs, np.array([cx, cy]), j


def _simple_polygon(v: FloatArray) -> bool:
    """Whether the closed polygon has no repeated consecutive vertex and no self-intersection."""
    import shapely  # lazily: only polygon bodies need it

    if np.any(np.all(np.roll(v, -1, axis=0) == v, axis=1)):
        return False
    return bool(shapely.Polygon(v).is_valid)
