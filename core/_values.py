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

__all__ = ["ArrayValue"]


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
