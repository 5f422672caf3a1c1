"""Equality and hashing for frozen value types that hold NumPy arrays.

``@dataclass(eq=True)`` compares fields as a tuple, which fails for arrays
("truth value of an array is ambiguous"). Value types derive from
:class:`ArrayValue` and use ``@dataclass(frozen=True, slots=True, eq=False)``:
equality is exact, field by field, and the hash agrees with it.

Examples
--------
>>> from mechmanip.screws import Twist
>>> Twist([0, 0, 1], [0, 0, 0]) == Twist([0, 0, 1], [0, 0, 0])
True
"""

from __future__ import annotations

import dataclasses
from typing import Any, cast

import numpy as np

__all__ = ["ArrayValue", "array_protocol"]


class ArrayValue:
    """Mixin: exact field-wise equality and a matching hash for dataclasses holding arrays.

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> len({Contact([0, 0], [0, 1]), Contact([0, 0], [0, 1])})
    1
    """

    __slots__ = ()

    def _freeze_arrays(self) -> None:
        """Make every array field read-only in place (for results built from fresh arrays)."""
        for value in self._fields():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    def _fields(self) -> tuple[Any, ...]:
        return tuple(
            getattr(self, f.name)
            for f in dataclasses.fields(cast(Any, self))  # a mixin of dataclasses
            if f.compare
        )

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        assert isinstance(other, ArrayValue)
        for a, b in zip(self._fields(), other._fields(), strict=True):
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    def __hash__(self) -> int:
        parts = tuple(
            (v.shape, (v + 0.0).tobytes()) if isinstance(v, np.ndarray) else v
            for v in self._fields()
        )
        return hash((type(self).__name__, parts))


def array_protocol(vector: np.ndarray, dtype: Any = None, copy: bool | None = None) -> np.ndarray:
    """The body of ``__array__`` for values that are one vector: ``np.asarray(value)``.

    Returns ``vector`` itself (read-only values need no copy) unless a copy or
    another dtype is asked for.

    Examples
    --------
    >>> v = np.array([1.0, 2.0])
    >>> array_protocol(v) is v, array_protocol(v, copy=True) is v, array_protocol(v, int).dtype
    (True, False, dtype('int64'))
    """
    if dtype is None or np.dtype(dtype) == vector.dtype:
        return vector.copy() if copy else vector
    return vector.astype(dtype)
