"""mechmanip: the mechanics of robotic manipulation (after M. T. Mason, 2001).

The top-level package holds the shared model: spatial and planar algebra
(:mod:`mechmanip.spatial`, :mod:`mechmanip.planar`), contacts
(:class:`Contact`), errors and validators. The engines are sub-packages:
:mod:`mechmanip.symbolic` (SymPy), :mod:`mechmanip.convex` (convex programs)
and :mod:`mechmanip.lcp` (complementarity and dynamics).

Examples
--------
>>> import mechmanip as mm
>>> mm.Contact([0.0, 0.0], [0.0, 1.0], mu=0.5).wrench_generators().shape
(2, 3)
"""

from __future__ import annotations

from mechmanip.contact import Contact, ContactModel, wrench_matrix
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
from mechmanip.screws import Line, PlanarTwist, PlanarWrench, Twist, Wrench

__version__ = "0.1.0"

__all__ = [
    "CertificateError",
    "Contact",
    "ContactModel",
    "FrictionError",
    "Line",
    "MechmanipError",
    "NonFiniteError",
    "NormalError",
    "PlanarTwist",
    "PlanarWrench",
    "ShapeError",
    "SolverError",
    "SolverNotAvailableError",
    "Twist",
    "ValidationError",
    "Wrench",
    "__version__",
    "wrench_matrix",
]
