"""Type aliases shared across mechmanip.

Functions accept :data:`ArrayLike` and return :data:`FloatArray`
(``numpy.ndarray`` of ``float64``).

Examples
--------
>>> import numpy as np
>>> from mechmanip.typing import FloatArray
>>> x: FloatArray = np.zeros(3)
>>> x.dtype
dtype('float64')
"""

from __future__ import annotations

from typing import TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ArrayLike", "BoolArray", "FloatArray", "IntArray"]

FloatArray: TypeAlias = NDArray[np.float64]
IntArray: TypeAlias = NDArray[np.int64]
BoolArray: TypeAlias = NDArray[np.bool_]
