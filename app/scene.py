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

    [[bodies]]                   # simulate; equilibrium (weights); closure (reference "com")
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
    edges = 8                    # friction-pyramid edges of spatial contacts (default 8)
    activation = 0.001           # contacts with a smaller gap (plus the step's
                                 # travel toward the surface) enter a step
    impact_speed = 0.001         # faster approaches use Newton restitution

    [analysis]                   # closure and equilibrium settings
    friction = "pyramid"         # or "cone"
    edges = 8
    reference = "centroid"       # moments about: "centroid" (of the contacts, default),
                                 # "com" (the one movable body's) or [x, y(, z)]
    length_scale = 1.0           # moments divided by this (default: the grasp's radius, the
                                 # largest distance from the reference to a contact); the
                                 # decisions do not depend on either, the quality's scale does
    # torque_scale = 1.0         # former name of length_scale

``equilibrium`` adds the weight ``m g`` of each movable ``[[bodies]]`` entry
with a mass at its centre of mass when ``[simulation] gravity`` is given (then
``[[loads]]`` is optional), and says so. A command that does not use a table
of the file says so in one warning line on standard error.

Each ``[[bodies]]`` entry becomes a :class:`mechmanip.RigidBody` (the model's
one body type) named after it, with its shape from :mod:`mechmanip.geometry`
in the file's body frame (``body.com`` is the centre of mass there); the
names of the bodies with ``fixed = true`` are :attr:`Scene.fixed_bodies`.

Conversion to the engines' inputs (:meth:`Scene.engine_contacts`,
:meth:`Scene.load_wrench`, :meth:`Scene.simulator`) imports :mod:`mechmanip.lcp`
only when a simulator is built, so ``import mechmanip`` stays light.

This module is the documented entry point; the code lives in
:mod:`mechmanip.app.scene_model` (the values of a validated scene and their
conversion to the engines) and :mod:`mechmanip.app.scene_reader` (the strict
TOML/JSON reader, its limits and the field validator).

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
>>> body = parse_scene('[[bodies]]\\nname = "l"\\nshape = "polygon"\\nmass = 1.0\\n'
...                    'vertices = [[0, 0], [3, 0], [0, 3]]').bodies[0]
>>> type(body).__name__, body.name, body.com.tolist()
('RigidBody', 'l', [1.0, 1.0])
>>> try:
...     parse_scene('[[contacts]]\\npoint = [1.0, 0.0]\\nnormal = [0, 0]', source="bad.toml")
... except SceneError as exc:
...     print(exc)
bad.toml: contacts[0].normal: expected a non-zero vector, got [0, 0]
"""

from __future__ import annotations

from mechmanip._deprecation import module_getattr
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
from mechmanip.app.scene_reader import (
    MAX_BYTES,
    MAX_ITEMS,
    MAX_MAGNITUDE,
    MAX_STEPS,
    load_scene,
    parse_scene,
)

__all__ = [
    "MAX_BYTES",
    "MAX_ITEMS",
    "MAX_MAGNITUDE",
    "MAX_STEPS",
    "AnalysisSettings",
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

#: ``BodySpec`` went: scene bodies are :class:`mechmanip.RigidBody` values (one release).
__getattr__ = module_getattr("mechmanip.app.scene", {"BodySpec": ("mechmanip.body", "RigidBody")})
