"""Input checks shared by the symbolic modules.

Examples
--------
>>> from mechmanip.symbolic._checks import column_vector
>>> column_vector([1, 2, 3], 3, "v").shape
(3, 1)
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from mechmanip.errors import ShapeError

__all__ = ["column_vector"]


def column_vector(v: Any, n: int, name: str) -> sp.ImmutableMatrix:
    """``v`` as an ``(n, 1)`` SymPy column (a row of length ``n`` is transposed).

    Raises
    ------
    ShapeError
        If ``v`` is not a vector of ``n`` entries.

    Examples
    --------
    >>> column_vector([[1, 2]], 2, "r").T
    Matrix([[1, 2]])
    >>> column_vector([1, 2], 3, "r")
    Traceback (most recent call last):
    ...
    mechmanip.errors.ShapeError: Expected r as a 3-vector of shape (3, 1), got shape (2, 1)
    """
    try:
        m = sp.ImmutableMatrix(v)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"Expected {name} as a {n}-vector, got {v!r}") from exc
    if m.shape == (1, n):
        m = m.T
    if m.shape != (n, 1):
        raise ShapeError(f"Expected {name} as a {n}-vector of shape ({n}, 1), got shape {m.shape}")
    return m
