"""Reading scene files: the strict TOML/JSON reader, its limits and the field validator.

:func:`load_scene` reads a ``.toml`` or ``.json`` file and :func:`parse_scene`
its text; both check every field (unknown keys, wrong types, NaN or
infinity, zero normals, negative friction, numbers beyond
:data:`MAX_MAGNITUDE`, too many items) and raise a
:class:`~mechmanip.app.scene_model.SceneError` whose one-line message names
the file, the field path and what was expected. Bodies are built as
:class:`mechmanip.RigidBody` values from the model's shapes
(:mod:`mechmanip.geometry`), whose constructors also judge polygon validity.
The format is documented in :mod:`mechmanip.app.scene`.

Examples
--------
>>> scene = parse_scene('[[bodies]]\\nname = "b"\\nshape = "polygon"\\ndensity = 2.0\\n'
...                     'vertices = [[0, 0], [1, 0], [1, 1], [0, 1]]')
>>> scene.bodies[0].mass, scene.bodies[0].com.tolist()
(2.0, [0.5, 0.5])
>>> parse_scene('[[bodies]]\\nname = "bow"\\nshape = "polygon"\\nmass = 1.0\\n'
...             'vertices = [[0, 0], [1, 1], [1, 0], [0, 1]]', source="bow.toml")
Traceback (most recent call last):
...
mechmanip.app.scene_model.SceneError: bow.toml: bodies[0].vertices: expected a simple polygon ...
"""

from __future__ import annotations

import json
import math
import tomllib
import unicodedata
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from mechmanip.app.scene_model import (
    AnalysisSettings,
    ContactSpec,
    HalfSpaceSpec,
    InitialState,
    LoadSpec,
    Scene,
    SceneError,
    SceneInfo,
    SimulationSettings,
)
from mechmanip.body import RigidBody
from mechmanip.contact import ContactModel
from mechmanip.errors import MechmanipError
from mechmanip.geometry import Box, Disc, PointSet, Polygon, Shape, Sphere
from mechmanip.tolerances import (
    SCENE_DEFINITE_RTOL,
    SCENE_MIN_NORM,
    SCENE_MIN_STEP,
    SCENE_SYMMETRY_RTOL,
)

__all__ = ["MAX_BYTES", "MAX_ITEMS", "MAX_MAGNITUDE", "MAX_STEPS", "load_scene", "parse_scene"]

#: Largest absolute value of any number in a scene file.
MAX_MAGNITUDE = 1e9
#: Largest number of items in any list (contacts, bodies, vertices, ...).
MAX_ITEMS = 1000
#: Largest scene file, in bytes.
MAX_BYTES = 2_000_000
#: Largest number of simulation steps (``duration / h``).
MAX_STEPS = 10_000_000

_BODY_SHAPES = ("box", "disc", "sphere", "polygon", "points")
_METHODS = ("stewart-trinkle", "anitescu-qp", "anitescu-socp")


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
    mechmanip.app.scene_model.SceneError: s.json: contacts[0].mu: expected a number >= 0, got -1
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
        if nonzero and math.sqrt(sum(x * x for x in out)) < SCENE_MIN_NORM:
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
        read = [
            self.body(b, f"bodies[{i}]", dims)
            for i, b in enumerate(self.items(top.get("bodies", []), "bodies", max_items=100))
        ]
        bodies = tuple(b for b, _ in read)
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
        analysis = self.analysis(top.get("analysis", {}), dims)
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
        held = tuple(b.name for b, fixed_body in read if fixed_body)
        return Scene(
            self.source, dim, info, contacts, loads, bodies, fixed, initial, simulation, analysis,
            held, tuple(str(k) for k in top),
        )  # fmt: skip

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

    def body(self, value: Any, path: str, dims: dict[str, int]) -> tuple[RigidBody, bool]:
        """One ``[[bodies]]`` entry: the rigid body and whether it is held fixed."""
        t = self.table(
            value,
            path,
            ("name", "shape"),
            ("size", "radius", "vertices", "points", "mass", "density", "inertia", "mu", "fixed"),
        )
        name = self.text(t["name"], f"{path}.name", max_len=200)
        if not name or any(ch in name for ch in ',\n\r"') or name != name.strip():
            self.fail(f"{path}.name", "a non-empty name without commas, quotes or newlines", name)
        kind = self.choice(t["shape"], f"{path}.shape", _BODY_SHAPES)
        fields = {
            "box": ("size",),
            "disc": ("radius",),
            "sphere": ("radius",),
            "polygon": ("vertices",),
            "points": ("points",),
        }[kind]
        for key in ("size", "radius", "vertices", "points"):
            if key in t and key not in fields and not (kind == "points" and key == "radius"):
                self.fail(f"{path}.{key}", f"no {key} for shape {kind!r}", show=False)
        for key in fields:
            if key not in t:
                self.fail(f"{path}.{key}", f"a value (required for shape {kind!r})", show=False)
        if ("mass" in t) == ("density" in t) and kind != "points":
            self.fail(f"{path}.mass", "exactly one of mass or density", show=False)
        if kind == "points" and ("mass" not in t or "inertia" not in t or "density" in t):
            self.fail(f"{path}.mass", "mass and inertia (not density) for shape 'points'",
                      show=False)  # fmt: skip
        mu = self.real(t.get("mu", 0.0), f"{path}.mu", lo=0.0)
        fixed = self.flag(t.get("fixed", False), f"{path}.fixed")
        if fixed and kind != "box":
            self.fail(f"{path}.fixed", "false unless shape = 'box' (fixed geometry has faces)",
                      fixed)  # fmt: skip

        mass = self.real(t["mass"], f"{path}.mass", lo=0.0, lo_open=True) if "mass" in t else None
        density = (
            self.real(t["density"], f"{path}.density", lo=0.0, lo_open=True)
            if "density" in t
            else None
        )
        shape = self.shape(t, path, kind)
        if mass is not None:
            m = mass
        else:  # uniform density times the area (planar) or volume (spatial)
            assert density is not None
            m = density * shape.measure
            if m > MAX_MAGNITUDE:
                found = _Raw(f"mass {m:.3g}")
                self.fail(f"{path}.density", f"a mass of at most {MAX_MAGNITUDE:g}", found)
        self.dimension(dims, f"{path}.shape", shape.dim)
        try:
            if "inertia" in t:
                inertia = self.inertia(t["inertia"], f"{path}.inertia", shape.dim)
                # point sets are given relative to their centre of mass
                com = np.zeros(shape.dim) if isinstance(shape, PointSet) else None
                body = RigidBody(float(m), inertia, shape, com=com, mu=mu, name=name)
            else:
                assert not isinstance(shape, PointSet)
                body = RigidBody.from_shape(shape, mass=float(m), mu=mu, name=name)
        except MechmanipError as exc:  # the reader's checks should leave nothing to reject
            where = f"{path}.inertia" if "inertia" in t else f"{path}.{fields[0]}"
            self.fail(where, "a valid rigid body", _Raw(" ".join(str(exc).split())))
        return body, fixed

    def shape(self, t: dict[str, Any], path: str, kind: str) -> Shape:
        """The model shape of one body, in the file's body frame."""
        if kind == "box":
            size = self.vector(t["size"], f"{path}.size", (2, 3))
            for i, x in enumerate(size):
                if x <= 0.0:
                    self.fail(f"{path}.size[{i}]", "a number > 0", x)
            try:
                return Polygon.rectangle(size[0], size[1]) if len(size) == 2 else Box(size)
            except MechmanipError:  # sides too small to make a polygon of non-zero area
                self.fail(f"{path}.size", "side lengths of a box of non-zero area", list(size))
        if kind == "disc":
            return Disc(self.real(t["radius"], f"{path}.radius", lo=0.0, lo_open=True))
        if kind == "sphere":
            return Sphere(self.real(t["radius"], f"{path}.radius", lo=0.0, lo_open=True))
        if kind == "polygon":
            rows = self.items(t["vertices"], f"{path}.vertices", max_items=1000)
            verts = [self.vector(v, f"{path}.vertices[{i}]", (2,)) for i, v in enumerate(rows)]
            if len(verts) < 3:
                found = _Raw(_count(len(verts), "vertex", "vertices"))
                self.fail(f"{path}.vertices", "at least 3 vertices", found)
            try:  # the model's polygon refuses self-intersecting, flat or repeated vertices
                return Polygon(verts)
            except MechmanipError:
                self.fail(f"{path}.vertices", "a simple polygon of positive area", rows)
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
        return PointSet(pts, radius)

    def inertia(self, value: Any, path: str, dim: int) -> list[list[float]]:
        if dim == 2:
            return [[self.real(value, path, lo=0.0, lo_open=True)]]
        rows = self.items(value, path, max_items=3)
        if len(rows) != 3:
            self.fail(path, "a 3 x 3 matrix (three rows of three numbers)", value)
        mat = np.array([self.vector(r, f"{path}[{i}]", (3,)) for i, r in enumerate(rows)])
        scale = float(np.abs(mat).max())
        if float(np.abs(mat - mat.T).max()) > SCENE_SYMMETRY_RTOL * scale:
            self.fail(path, "a symmetric matrix", value)
        if float(np.linalg.eigvalsh(0.5 * (mat + mat.T)).min()) <= SCENE_DEFINITE_RTOL * scale:
            self.fail(path, "a positive-definite matrix", value)
        return [[float(x) for x in row] for row in 0.5 * (mat + mat.T)]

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
        h = self.real(t.get("h", d.h), "simulation.h", lo=SCENE_MIN_STEP, hi=1.0)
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

    def analysis(self, value: Any, dims: dict[str, int]) -> AnalysisSettings:
        t = self.table(
            value,
            "analysis",
            (),
            ("friction", "edges", "torque_scale", "reference", "length_scale"),
        )
        d = AnalysisSettings()
        reference: str | tuple[float, ...] = d.reference
        if isinstance(t.get("reference"), str):
            reference = self.choice(t["reference"], "analysis.reference", ("centroid", "com"))
        elif "reference" in t:
            reference = self.vector(t["reference"], "analysis.reference", (2, 3))
            self.dimension(dims, "analysis.reference", len(reference))
        length, torque = t.get("length_scale"), t.get("torque_scale")
        return AnalysisSettings(
            self.choice(t.get("friction", d.friction), "analysis.friction", ("pyramid", "cone")),
            self.integer(t.get("edges", d.edges), "analysis.edges", lo=3, hi=64),
            None
            if torque is None
            else self.real(torque, "analysis.torque_scale", lo=0.0, lo_open=True),
            reference,
            None
            if length is None
            else self.real(length, "analysis.length_scale", lo=0.0, lo_open=True),
        )


def _count(n: int, one: str, many: str | None = None) -> str:
    return f"{n} {one}" if n == 1 else f"{n} {many or one + 's'}"


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _sizes(sizes: Sequence[int]) -> str:
    return " or ".join(str(s) for s in sizes)
