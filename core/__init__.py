"""mechmanip: the mechanics of robotic manipulation (after M. T. Mason, 2001).

The top-level package holds the shared model: spatial and planar algebra
(:mod:`mechmanip.spatial`, :mod:`mechmanip.planar`), shapes
(:mod:`mechmanip.geometry`), the one rigid-body type (:class:`RigidBody`),
contacts (:class:`Contact`), the result protocol (:mod:`mechmanip.results`),
the solver seam (:mod:`mechmanip.solvers`), tolerances, errors and
validators. The engines are sub-packages: :mod:`mechmanip.symbolic` (SymPy),
:mod:`mechmanip.convex` (convex programs), :mod:`mechmanip.lcp`
(complementarity and dynamics) and :mod:`mechmanip.planning`; the command
line, scene files and tour are the application layer, :mod:`mechmanip.app`.

Examples
--------
>>> import mechmanip as mm
>>> mm.Contact([0.0, 0.0], [0.0, 1.0], mu=0.5).wrench_generators().shape
(2, 3)
"""

from __future__ import annotations

import sys
from typing import Any

from mechmanip import _deprecation
from mechmanip.body import RigidBody
from mechmanip.contact import Contact, ContactModel, ContactSet, wrench_matrix
from mechmanip.errors import (
    CertificateError,
    FrictionError,
    MechmanipError,
    NonFiniteError,
    NormalError,
    ShapeError,
    SolverError,
    SolverNotAvailableError,
    ValidationError,
)
from mechmanip.geometry import Box, Disc, Faces, PointSet, Polygon, Sphere
from mechmanip.planar_twists import PlanarTwist, PlanarWrench
from mechmanip.results import NEGATIVE, POSITIVE, UNDECIDED, SolverStats, Status
from mechmanip.screws import Line, Twist, Wrench

__version__ = "0.1.0"

# Modules that moved to the application layer (mechmanip.app) keep their old
# names for one release, as deprecated aliases (mechmanip._deprecation).
_deprecation.install_moved_modules("mechmanip")


def __getattr__(name: str) -> Any:
    """Resolve ``mechmanip.cli``, ``mechmanip.scene`` and ``mechmanip.tour`` (deprecated)."""
    old = f"mechmanip.{name}"
    if old in _deprecation.MOVED_MODULES:
        return sys.modules[old]
    raise AttributeError(f"module 'mechmanip' has no attribute {name!r}")


__all__ = [
    "NEGATIVE",
    "POSITIVE",
    "UNDECIDED",
    "Box",
    "CertificateError",
    "Contact",
    "ContactModel",
    "ContactSet",
    "Disc",
    "Faces",
    "FrictionError",
    "Line",
    "MechmanipError",
    "NonFiniteError",
    "NormalError",
    "PlanarTwist",
    "PlanarWrench",
    "PointSet",
    "Polygon",
    "RigidBody",
    "ShapeError",
    "SolverError",
    "SolverNotAvailableError",
    "SolverStats",
    "Sphere",
    "Status",
    "Twist",
    "ValidationError",
    "Wrench",
    "__version__",
    "wrench_matrix",
]
