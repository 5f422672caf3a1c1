"""Validators: one per kind of input, with messages that state what was expected.

Each validator converts its input to a fresh ``float64`` array (or float) and
raises a subclass of :class:`mechmanip.errors.ValidationError` when the input
cannot be used. Messages name the argument, the expected shape or range, and
what was received, in the style ``Expected normal as a vector of shape (3,),
got an array of shape (5,)``.

Examples
--------
>>> from mechmanip.validation import as_vector, as_unit_vector, as_friction
>>> as_vector([1, 2, 3], 3, name="point")
array([1., 2., 3.])
>>> as_unit_vector([0, 0, 1], 3, name="normal")
array([0., 0., 1.])
>>> as_friction(0.5)
0.5
>>> as_vector([1, 2], 3, name="point")
Traceback (most recent call last):
...
mechmanip.errors.ShapeError: Expected point as a vector of shape (3,), got an array of shape (2,)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import cast

import numpy as np

from mechmanip._spatial_kernels import kernel, run
from mechmanip.errors import (
    FrictionError,
    NonFiniteError,
    NormalError,
    ShapeError,
    ValidationError,
)
from mechmanip.tolerances import ROTATION_ATOL, UNIT_ATOL
from mechmanip.typing import ArrayLike, FloatArray

__all__ = [
    "as_edge_count",
    "as_finite_array",
    "as_friction",
    "as_matrix",
    "as_positive",
    "as_real",
    "as_rotation_matrix",
    "as_rotation_stack",
    "as_unit_vector",
    "as_unit_vector_stack",
    "as_vector",
    "as_vector_of_size",
    "as_vector_stack",
    "frozen_copy",
]


_NON_REAL = (str, bytes, bool, np.bool_, complex, np.complexfloating)


def _refuse_non_real(value: object, name: str) -> None:
    """Refuse what ``numpy`` would silently coerce: strings, bytes, bools, None, complex."""
    if value is None or isinstance(value, _NON_REAL):
        raise ShapeError(f"Expected {name} as real numbers, got {type(value).__name__} {value!r}")


def _to_float_array(value: ArrayLike, name: str) -> FloatArray:
    if isinstance(value, np.ndarray):
        kind = value.dtype.kind
        if kind in "fiu":
            return np.array(value, dtype=np.float64)
        if kind != "O":
            raise ShapeError(
                f"Expected {name} as an array of real numbers, got an array of dtype {value.dtype}"
            )
    else:
        _refuse_non_real(value, name)
        if isinstance(value, list | tuple) and _holds_non_real(value):
            raise ShapeError(
                f"Expected {name} as an array of real numbers, got a {type(value).__name__} "
                "holding a bool, None, complex or string entry"
            )
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise ShapeError(
            f"Expected {name} as an array of real numbers, got {type(value).__name__}: {exc}"
        ) from None
    if raw.dtype.kind not in "fiu" and not (raw.dtype.kind == "O" and _all_real(raw)):
        raise ShapeError(
            f"Expected {name} as an array of real numbers, got {type(value).__name__} "
            f"with entries of dtype {raw.dtype}"
        )
    try:
        array = np.array(raw, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(
            f"Expected {name} as an array of real numbers, got {type(value).__name__}: {exc}"
        ) from None
    return array


def _holds_non_real(items: list[object] | tuple[object, ...]) -> bool:
    """Whether a nested list holds a bool (which NumPy would take as 0 or 1) or another non-real."""
    for item in items:
        if item is None or isinstance(item, _NON_REAL):
            return True
        if isinstance(item, list | tuple) and _holds_non_real(item):
            return True
    return False


def _all_real(raw: np.ndarray) -> bool:
    """Whether an object array holds only real numbers (Fractions, Decimals, SymPy reals...)."""
    return all(item is not None and not isinstance(item, _NON_REAL) for item in raw.flat)


def _check_finite(array: FloatArray, name: str) -> None:
    if not np.all(np.isfinite(array)):
        bad = "NaN" if np.any(np.isnan(array)) else "infinity"
        raise NonFiniteError(f"Expected {name} to be finite, got an array containing {bad}")


def as_finite_array(
    value: ArrayLike, *, name: str = "array", shape: Sequence[int | None] | None = None
) -> FloatArray:
    """Return ``value`` as a finite ``float64`` array, optionally of a given shape.

    Parameters
    ----------
    value : array_like
        The input.
    name : str
        Argument name used in error messages.
    shape : sequence of int or None, optional
        Expected shape; ``None`` entries accept any length along that axis.

    Returns
    -------
    numpy.ndarray
        A new float64 array.

    Raises
    ------
    ShapeError
        If the shape does not match or the input is not numeric.
    NonFiniteError
        If the array contains NaN or infinity.

    Examples
    --------
    >>> as_finite_array([[1, 2], [3, 4]], shape=(None, 2)).shape
    (2, 2)
    """
    array = _to_float_array(value, name)
    if shape is not None:
        expected = tuple(shape)
        ok = array.ndim == len(expected) and all(
            e is None or e == s for e, s in zip(expected, array.shape, strict=True)
        )
        if not ok:
            pretty = "(" + ", ".join("n" if e is None else str(e) for e in expected)
            pretty += ",)" if len(expected) == 1 else ")"
            raise ShapeError(
                f"Expected {name} as an array of shape {pretty}, "
                f"got an array of shape {array.shape}"
            )
    _check_finite(array, name)
    return array


def as_vector(value: ArrayLike, n: int, *, name: str = "vector") -> FloatArray:
    """Return ``value`` as a finite vector of shape ``(n,)``.

    Parameters
    ----------
    value : array_like
        The input, e.g. a list of ``n`` numbers.
    n : int
        Required length.
    name : str
        Argument name used in error messages.

    Returns
    -------
    numpy.ndarray of shape (n,)

    Raises
    ------
    ShapeError, NonFiniteError

    Examples
    --------
    >>> as_vector((1, 0), 2, name="point")
    array([1., 0.])
    """
    array = _to_float_array(value, name)
    if array.shape != (n,):
        raise ShapeError(
            f"Expected {name} as a vector of shape ({n},), got an array of shape {array.shape}"
        )
    _check_finite(array, name)
    return array


def as_vector_of_size(
    value: ArrayLike, sizes: Sequence[int], *, name: str = "vector"
) -> FloatArray:
    """Return ``value`` as a finite vector whose length is one of ``sizes``.

    Used where both planar and spatial inputs are accepted (2 or 3 coordinates,
    3 or 6 screw coordinates).

    Examples
    --------
    >>> as_vector_of_size([1, 2], (2, 3), name="point")
    array([1., 2.])
    """
    array = _to_float_array(value, name)
    if array.ndim != 1 or array.shape[0] not in sizes:
        options = " or ".join(f"({s},)" for s in sizes)
        raise ShapeError(
            f"Expected {name} as a vector of shape {options}, got an array of shape {array.shape}"
        )
    _check_finite(array, name)
    return array


def as_unit_vector(
    value: ArrayLike, n: int, *, name: str = "unit vector", atol: float = UNIT_ATOL
) -> FloatArray:
    """Return ``value`` as a unit vector of shape ``(n,)``, rejecting zero or non-unit input.

    The vector is checked, not silently normalised: a normal of length 2 is
    usually a modelling mistake. Use :func:`numpy.linalg.norm` to normalise
    deliberately, or ``Contact.from_direction``.

    Parameters
    ----------
    value : array_like
        The input.
    n : int
        Required length.
    name : str
        Argument name used in error messages.
    atol : float
        Accepted deviation of the norm from 1 (default
        :data:`mechmanip.tolerances.UNIT_ATOL`).

    Returns
    -------
    numpy.ndarray of shape (n,)
        The vector, rescaled to unit length exactly.

    Raises
    ------
    ShapeError, NonFiniteError
    NormalError
        If the vector is zero or its norm differs from 1 by more than ``atol``.

    Examples
    --------
    >>> as_unit_vector([0, 2], 2, name="normal")
    Traceback (most recent call last):
    ...
    mechmanip.errors.NormalError: Expected normal to be a unit vector, got norm 2
    """
    array = as_vector(value, n, name=name)
    norm = float(np.linalg.norm(array))
    if norm == 0.0:
        raise NormalError(f"Expected {name} to be a unit vector, got the zero vector")
    if abs(norm - 1.0) > atol:
        raise NormalError(f"Expected {name} to be a unit vector, got norm {norm:.17g}")
    return array / norm


def as_friction(value: float, *, name: str = "mu") -> float:
    """Return ``value`` as a Coulomb friction coefficient: a finite float ``>= 0``.

    Examples
    --------
    >>> as_friction(0)
    0.0
    >>> as_friction(-0.1)
    Traceback (most recent call last):
    ...
    mechmanip.errors.FrictionError: Expected mu to be a finite friction coefficient >= 0, got -0.1
    """
    try:
        _refuse_non_real(value, name)
        mu = float(value)
    except (TypeError, ValueError):
        raise FrictionError(
            f"Expected {name} to be a real friction coefficient >= 0, got {value!r}"
        ) from None
    if not math.isfinite(mu) or mu < 0.0:
        raise FrictionError(
            f"Expected {name} to be a finite friction coefficient >= 0, got {value!r}"
        )
    return mu


def as_real(value: float | ArrayLike, *, name: str = "value") -> float:
    """Return ``value`` as a finite float.

    Examples
    --------
    >>> as_real(3, name="angle")
    3.0
    >>> as_real(float("nan"), name="angle")
    Traceback (most recent call last):
    ...
    mechmanip.errors.NonFiniteError: Expected angle to be finite, got nan
    """
    if value is None or isinstance(value, _NON_REAL):
        raise ShapeError(f"Expected {name} to be a real number, got {value!r}")
    if np.ndim(value) != 0:
        raise ShapeError(
            f"Expected {name} to be a real number, got an array of shape {np.shape(value)}"
        )
    try:
        x = float(np.asarray(value, dtype=np.float64))
    except (TypeError, ValueError):
        raise ShapeError(f"Expected {name} to be a real number, got {value!r}") from None
    if not math.isfinite(x):
        raise NonFiniteError(f"Expected {name} to be finite, got {value!r}")
    return x


def as_positive(value: float, *, name: str = "value", allow_zero: bool = False) -> float:
    """Return ``value`` as a finite positive float (or non-negative with ``allow_zero``).

    Examples
    --------
    >>> as_positive(2, name="length")
    2.0
    """
    x = as_real(value, name=name)
    if x < 0.0 or (x == 0.0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise ValidationError(f"Expected {name} {bound}, got {value!r}")
    return x


def as_matrix(value: ArrayLike, rows: int, cols: int, *, name: str = "matrix") -> FloatArray:
    """Return ``value`` as a finite ``(rows, cols)`` matrix.

    Examples
    --------
    >>> as_matrix([[1, 0], [0, 1]], 2, 2).shape
    (2, 2)
    """
    return as_finite_array(value, name=name, shape=(rows, cols))


def as_rotation_matrix(
    value: ArrayLike, *, name: str = "rotation", atol: float = ROTATION_ATOL
) -> FloatArray:
    """Return ``value`` as a 3x3 rotation matrix, checking ``R^T R = I`` and ``det R = +1``.

    Parameters
    ----------
    atol : float
        Accepted max-norm deviation of ``R^T R`` from the identity and of
        ``det R`` from 1 (default :data:`~mechmanip.tolerances.ROTATION_ATOL`
        ``= 1e-8``, generous enough for products of a few thousand rotations).

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        If the matrix is not orthonormal with determinant +1.

    Examples
    --------
    >>> as_rotation_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])[0]
    array([ 0., -1.,  0.])
    """
    r = as_matrix(value, 3, 3, name=name)
    err, det = _rotation_defects_of_one(r)
    if err > atol or abs(det - 1.0) > atol:
        raise ValidationError(
            f"Expected {name} to be a rotation matrix (R^T R = I, det R = 1), "
            f"got max|R^T R - I| = {err:.3g} and det R = {det:.12g}"
        )
    return r


def frozen_copy(array: FloatArray) -> FloatArray:
    """Return a read-only copy of ``array`` (used by frozen value types).

    Examples
    --------
    >>> import numpy as np
    >>> frozen_copy(np.zeros(2)).flags.writeable
    False
    """
    out = np.array(array, dtype=np.float64, copy=True)
    out.setflags(write=False)
    return out


def as_edge_count(edges: int, *, name: str = "edges") -> int:
    """An integer number of friction-pyramid edges, at least 3.

    Examples
    --------
    >>> as_edge_count(8)
    8
    >>> as_edge_count(2)
    Traceback (most recent call last):
    ...
    mechmanip.errors.ValidationError: Expected edges to be an integer >= 3, got 2
    """
    try:
        integral = not isinstance(edges, bool) and float(edges).is_integer()
    except (TypeError, ValueError, OverflowError):
        integral = False
    if not integral or edges < 3:
        raise ValidationError(f"Expected {name} to be an integer >= 3, got {edges!r}")
    return int(edges)


def _pretty_stack(n: tuple[int, ...]) -> str:
    return "(..., " + ", ".join(str(k) for k in n) + ")"


def as_vector_stack(value: ArrayLike, n: int, *, name: str = "vector") -> FloatArray:
    """Return ``value`` as a finite ``float64`` stack of ``n``-vectors, shape ``(..., n)``.

    One vector ``(n,)`` is a stack with no leading axes; the check runs once
    for the whole array.

    Raises
    ------
    ShapeError, NonFiniteError

    Examples
    --------
    >>> as_vector_stack([[1, 2, 3], [4, 5, 6]], 3).shape
    (2, 3)
    >>> as_vector_stack([1, 2], 3, name="p")
    Traceback (most recent call last):
    ...
    mechmanip.errors.ShapeError: Expected p as a vector of shape (3,) or a stack of shape ...
    """
    array = _to_float_array(value, name)
    if array.ndim == 0 or array.shape[-1] != n:
        raise ShapeError(
            f"Expected {name} as a vector of shape ({n},) or a stack of shape "
            f"{_pretty_stack((n,))}, got an array of shape {array.shape}"
        )
    _check_finite(array, name)
    return array


def as_unit_vector_stack(
    value: ArrayLike, n: int, *, name: str = "unit vector", atol: float = UNIT_ATOL
) -> FloatArray:
    """Return a stack of unit ``n``-vectors ``(..., n)``, each checked and rescaled to norm 1.

    Raises
    ------
    ShapeError, NonFiniteError
    NormalError
        Naming the first item whose norm differs from 1 by more than ``atol``.

    Examples
    --------
    >>> as_unit_vector_stack([[0, 0, 1], [0, 1, 0]], 3)[1]
    array([0., 1., 0.])
    """
    array = as_vector_stack(value, n, name=name)
    k = kernel("unit_rows") if array.ndim > 1 and array.size else None
    if k is not None:
        rows, first = k(array.reshape(-1, n), np.array([atol]))
        if first[0] < 0.0:
            unit: FloatArray = rows.reshape(array.shape)
            return unit
    norm = np.sqrt(np.einsum("...i,...i->...", array, array))
    bad = np.abs(norm - 1.0) > atol
    if np.any(bad):
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        where = f"{name}[{', '.join(map(str, index))}]" if index else name
        got = float(norm[index])
        detail = "the zero vector" if got == 0.0 else f"norm {got:.17g}"
        raise NormalError(f"Expected {where} to be a unit vector, got {detail}")
    out: FloatArray = array / norm[..., None]
    return out


def _rotation_defects_of_one(r: FloatArray) -> tuple[float, float]:
    """:func:`_rotation_defects` of one 3x3 matrix, in Python floats (no NumPy call per entry)."""
    (a, b, c), (d, e, f), (g, h, k) = r.tolist()
    err = max(
        abs(a * a + d * d + g * g - 1.0),
        abs(b * b + e * e + h * h - 1.0),
        abs(c * c + f * f + k * k - 1.0),
        abs(a * b + d * e + g * h),
        abs(a * c + d * f + g * k),
        abs(b * c + e * f + h * k),
    )
    return err, a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)


def _rotation_defects(r: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``max|R^T R - I|`` and ``det R`` of a stack, entry by entry (no stacked matmul or LU)."""
    if r.ndim > 2:
        fast = run("rotation_defects", (r, 2))
        if fast is not None:
            return cast(tuple[FloatArray, FloatArray], fast)
    (a, b, c), (d, e, f), (g, h, k) = ((r[..., i, 0], r[..., i, 1], r[..., i, 2]) for i in range(3))
    err = np.abs(a * a + d * d + g * g - 1.0)
    for value in (
        b * b + e * e + h * h - 1.0,
        c * c + f * f + k * k - 1.0,
        a * b + d * e + g * h,
        a * c + d * f + g * k,
        b * c + e * f + h * k,
    ):
        err = np.maximum(err, np.abs(value))
    det = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)
    return err, det


def as_rotation_stack(
    value: ArrayLike, *, name: str = "rotation", atol: float = ROTATION_ATOL
) -> FloatArray:
    """Return a stack of rotation matrices ``(..., 3, 3)``, each with ``R^T R = I``, ``det R = 1``.

    Raises
    ------
    ShapeError, NonFiniteError
    ValidationError
        Naming the first matrix that is not a rotation within ``atol``.

    Examples
    --------
    >>> import numpy as np
    >>> as_rotation_stack(np.stack([np.eye(3)] * 4)).shape
    (4, 3, 3)
    """
    r = _to_float_array(value, name)
    if r.ndim < 2 or r.shape[-2:] != (3, 3):
        raise ShapeError(
            f"Expected {name} as an array of shape {_pretty_stack((3, 3))}, "
            f"got an array of shape {r.shape}"
        )
    _check_finite(r, name)
    err, det = _rotation_defects(r)
    bad = (err > atol) | (np.abs(det - 1.0) > atol)
    if np.any(bad):
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        where = f"{name}[{', '.join(map(str, index))}]" if index else name
        raise ValidationError(
            f"Expected {where} to be a rotation matrix (R^T R = I, det R = 1), "
            f"got max|R^T R - I| = {float(err[index]):.3g} and det R = {float(det[index]):.12g}"
        )
    return r
