"""Exceptions raised by mechmanip for misuse (never for a mechanical answer).

A decision such as "this grasp is not in force closure" is a *result*; the
exceptions below are reserved for inputs that cannot be interpreted and for
solvers that fail or are missing. Every class subclasses
:class:`MechmanipError` and the builtin exception it refines, so callers may
catch either ``MechmanipError`` or, e.g., ``ValueError``.

Examples
--------
>>> from mechmanip.errors import MechmanipError, ShapeError
>>> issubclass(ShapeError, ValueError) and issubclass(ShapeError, MechmanipError)
True
"""

from __future__ import annotations

__all__ = [
    "CertificateError",
    "FrictionError",
    "MechmanipError",
    "NonFiniteError",
    "NormalError",
    "ShapeError",
    "SolverError",
    "SolverNotAvailableError",
    "ValidationError",
]


class MechmanipError(Exception):
    """Base class of every exception raised by mechmanip."""


class ValidationError(MechmanipError, ValueError):
    """An input value cannot be interpreted as what the function expects."""


class ShapeError(ValidationError):
    """An array has the wrong shape (e.g. a 5-vector where a 6-vector is expected)."""


class NonFiniteError(ValidationError):
    """An array contains NaN or infinity where finite numbers are required."""


class NormalError(ValidationError):
    """A direction that must be a unit vector is zero or not of unit length."""


class FrictionError(ValidationError):
    """A friction coefficient is negative, NaN or infinite."""


class SolverError(MechmanipError, RuntimeError):
    """A numerical solver failed to produce a trustworthy answer."""


class CertificateError(SolverError):
    """A solver returned an answer whose certificate fails the NumPy re-check."""


class SolverNotAvailableError(MechmanipError, ImportError):
    """An optional solver or backend that was asked for is not installed."""
