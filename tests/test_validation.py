"""Tests of mechmanip.validation (one validator per input kind) and mechmanip.errors."""

from __future__ import annotations

import inspect
import re

import numpy as np
import pytest

import mechmanip
from mechmanip import errors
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
from mechmanip.tolerances import GEOMETRY_ATOL, RANK_RTOL, UNIT_ATOL
from mechmanip.validation import (
    as_finite_array,
    as_friction,
    as_matrix,
    as_positive,
    as_rotation_matrix,
    as_unit_vector,
    as_vector,
    as_vector_of_size,
    frozen_copy,
)

# ----------------------------------------------------------------------------
# The error hierarchy
# ----------------------------------------------------------------------------

HIERARCHY = [
    (ValidationError, ValueError, MechmanipError),
    (ShapeError, ValueError, ValidationError),
    (NonFiniteError, ValueError, ValidationError),
    (NormalError, ValueError, ValidationError),
    (FrictionError, ValueError, ValidationError),
    (SolverError, RuntimeError, MechmanipError),
    (CertificateError, RuntimeError, SolverError),
    (SolverNotAvailableError, ImportError, MechmanipError),
]


@pytest.mark.parametrize(("cls", "builtin", "parent"), HIERARCHY)
def test_every_error_subclasses_the_base_and_its_builtin(
    cls: type, builtin: type, parent: type
) -> None:
    assert issubclass(cls, MechmanipError)
    assert issubclass(cls, builtin)
    assert issubclass(cls, parent)
    with pytest.raises(builtin, match=r"boom"):
        raise cls("boom")
    with pytest.raises(MechmanipError, match=r"boom"):
        raise cls("boom")


def test_validation_and_solver_errors_are_disjoint() -> None:
    for cls in (ValidationError, ShapeError, NonFiniteError, NormalError, FrictionError):
        assert not issubclass(cls, RuntimeError)
        assert not issubclass(cls, ImportError)
    for cls in (SolverError, CertificateError, SolverNotAvailableError):
        assert not issubclass(cls, ValueError)
    assert not issubclass(SolverNotAvailableError, RuntimeError)
    assert not issubclass(SolverError, ImportError)
    assert issubclass(MechmanipError, Exception)
    assert not issubclass(MechmanipError, ValueError)


def test_errors_module_exports_exactly_its_classes() -> None:
    defined = {
        name
        for name, obj in vars(errors).items()
        if inspect.isclass(obj)
        and issubclass(obj, BaseException)
        and obj.__module__ == errors.__name__
    }
    assert defined == set(errors.__all__)
    for name in errors.__all__:
        assert getattr(mechmanip, name) is getattr(errors, name)  # re-exported at the top


def test_tolerance_defaults() -> None:
    assert (UNIT_ATOL, GEOMETRY_ATOL, RANK_RTOL) == (1e-9, 1e-12, 1e-10)


# ----------------------------------------------------------------------------
# as_finite_array / as_matrix
# ----------------------------------------------------------------------------


def test_as_finite_array_returns_a_fresh_float_array() -> None:
    source = np.array([[1, 2], [3, 4]])
    out = as_finite_array(source, shape=(None, 2))
    assert out.dtype == np.float64
    assert out.shape == (2, 2)
    out[0, 0] = 99.0
    assert source[0, 0] == 1  # a copy, not a view
    floats = np.array([1.0, 2.0])
    assert as_finite_array(floats) is not floats
    assert as_finite_array(3).shape == ()
    assert as_finite_array([[1, 2, 3]], shape=(1, 3)).shape == (1, 3)
    assert as_finite_array(np.zeros((0, 6)), shape=(None, 6)).shape == (0, 6)


@pytest.mark.parametrize(
    ("value", "shape", "pattern"),
    [
        (
            [[1, 2, 3]],
            (None, 2),
            r"Expected x as an array of shape \(n, 2\), got an array of shape \(1, 3\)",
        ),
        ([1, 2, 3], (None, 3), r"Expected x as an array of shape \(n, 3\), got .* shape \(3,\)"),
        ([1, 2, 3], (4,), r"Expected x as an array of shape \(4,\), got an array of shape \(3,\)"),
        (np.zeros((2, 2, 2)), (2, 2), r"shape \(2, 2\), got an array of shape \(2, 2, 2\)"),
    ],
)
def test_as_finite_array_shape_errors(value, shape, pattern: str) -> None:
    with pytest.raises(ShapeError, match=pattern):
        as_finite_array(value, name="x", shape=shape)


def test_as_finite_array_content_errors() -> None:
    with pytest.raises(
        NonFiniteError, match=r"Expected x to be finite, got an array containing NaN"
    ):
        as_finite_array([1.0, np.nan], name="x")
    with pytest.raises(NonFiniteError, match=r"got an array containing infinity"):
        as_finite_array([1.0, -np.inf], name="x")
    with pytest.raises(NonFiniteError, match=r"containing NaN"):
        as_finite_array([np.inf, np.nan])
    with pytest.raises(ShapeError, match=r"Expected x as an array of real numbers, got list"):
        as_finite_array([[1, 2], [3]], name="x")
    with pytest.raises(ShapeError, match=r"real numbers"):
        as_finite_array([1 + 2j, 0], name="x")
    with pytest.raises(ShapeError, match=r"real numbers, got str"):
        as_finite_array("abc", name="x")
    with pytest.raises(ShapeError, match=r"real numbers, got object"):
        as_finite_array(object(), name="x")
    # shape is checked before finiteness: the message reports the real problem
    with pytest.raises(ShapeError, match=r"shape"):
        as_finite_array([np.nan], name="x", shape=(2,))


def test_as_matrix() -> None:
    np.testing.assert_array_equal(as_matrix([[1, 0], [0, 1]], 2, 2), np.eye(2))
    with pytest.raises(ShapeError, match=r"Expected A as an array of shape \(2, 3\)"):
        as_matrix(np.eye(2), 2, 3, name="A")
    with pytest.raises(NonFiniteError, match=r"Expected A to be finite"):
        as_matrix([[np.nan]], 1, 1, name="A")


# ----------------------------------------------------------------------------
# Vectors
# ----------------------------------------------------------------------------


def test_as_vector_accepts_sequences_and_arrays() -> None:
    np.testing.assert_array_equal(as_vector([1, 2, 3], 3, name="point"), [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(as_vector((1, 0), 2), [1.0, 0.0])
    source = np.arange(3)
    out = as_vector(source, 3)
    assert out.dtype == np.float64
    out[0] = 7.0
    assert source[0] == 0


@pytest.mark.parametrize(
    ("value", "got"),
    [([1, 2], r"\(2,\)"), ([[1, 2, 3]], r"\(1, 3\)"), (5.0, r"\(\)"), ([], r"\(0,\)")],
)
def test_as_vector_shape_errors(value, got: str) -> None:
    with pytest.raises(
        ShapeError,
        match=r"^Expected point as a vector of shape \(3,\), got an array of shape " + got,
    ):
        as_vector(value, 3, name="point")


def test_as_vector_rejects_non_finite_and_non_numeric() -> None:
    with pytest.raises(
        NonFiniteError, match=r"^Expected point to be finite, got an array containing NaN$"
    ):
        as_vector([0, np.nan, 0], 3, name="point")
    with pytest.raises(NonFiniteError, match=r"infinity"):
        as_vector([0, np.inf, 0], 3, name="point")
    with pytest.raises(ShapeError, match=r"Expected point as an array of real numbers"):
        as_vector([0, "a", 0], 3, name="point")
    with pytest.raises(ShapeError, match=r"vector of shape"):
        as_vector([1, 2], 3)  # default name
    with pytest.raises(ShapeError, match=r"^Expected vector as"):
        as_vector([1, 2], 3)


def test_as_vector_of_size() -> None:
    np.testing.assert_array_equal(as_vector_of_size([1, 2], (2, 3)), [1.0, 2.0])
    np.testing.assert_array_equal(as_vector_of_size([1, 2, 3], (2, 3)), [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(as_vector_of_size(np.zeros(6), (3, 6)), np.zeros(6))
    with pytest.raises(
        ShapeError,
        match=r"^Expected point as a vector of shape \(2,\) or \(3,\), "
        r"got an array of shape \(4,\)$",
    ):
        as_vector_of_size([1, 2, 3, 4], (2, 3), name="point")
    with pytest.raises(ShapeError, match=r"got an array of shape \(1, 2\)"):
        as_vector_of_size([[1, 2]], (2, 3), name="point")
    with pytest.raises(NonFiniteError, match=r"Expected point to be finite"):
        as_vector_of_size([np.nan, 1.0], (2, 3), name="point")


def test_as_unit_vector() -> None:
    np.testing.assert_array_equal(as_unit_vector([0, 0, 1], 3, name="normal"), [0.0, 0.0, 1.0])
    # accepted within atol and rescaled to unit length exactly
    out = as_unit_vector([0.0, 1.0 + 0.5 * UNIT_ATOL], 2, name="normal")
    assert float(np.linalg.norm(out)) == 1.0
    with pytest.raises(NormalError, match=r"got norm 1"):
        as_unit_vector([0.0, 1.0 + 10 * UNIT_ATOL], 2, name="normal")
    with pytest.raises(NormalError, match=r"^Expected normal to be a unit vector, got norm 2$"):
        as_unit_vector([0, 2], 2, name="normal")
    with pytest.raises(
        NormalError, match=r"^Expected normal to be a unit vector, got the zero vector$"
    ):
        as_unit_vector([0, 0], 2, name="normal")
    with pytest.raises(NormalError, match=r"got norm 0.5"):
        as_unit_vector([0.3, 0.4, 0.0], 3, name="axis")
    np.testing.assert_allclose(
        as_unit_vector([0.6, 0.8001], 2, atol=1e-3), [0.6, 0.8001] / np.hypot(0.6, 0.8001)
    )
    with pytest.raises(ShapeError, match=r"Expected normal as a vector of shape \(3,\)"):
        as_unit_vector([0, 1], 3, name="normal")
    with pytest.raises(NonFiniteError, match=r"Expected normal to be finite"):
        as_unit_vector([np.nan, 1.0], 2, name="normal")


# ----------------------------------------------------------------------------
# Scalars
# ----------------------------------------------------------------------------


def test_as_friction_accepts_non_negative_reals() -> None:
    for value, expected in ((0, 0.0), (0.5, 0.5), (3, 3.0), (np.float32(0.25), 0.25)):
        out = as_friction(value)
        assert out == expected
        assert type(out) is float


@pytest.mark.parametrize(
    ("value", "pattern"),
    [
        (-0.1, r"^Expected mu to be a finite friction coefficient >= 0, got -0.1$"),
        (-1e-300, "got -1e-300"),
        (float("nan"), "got nan"),
        (float("inf"), "got inf"),
        (-float("inf"), "got -inf"),
        ("abc", r"^Expected mu to be a real friction coefficient >= 0, got 'abc'$"),
        (None, "got None"),
        ([0.1, 0.2], r"got \[0.1, 0.2\]"),
    ],
)
def test_as_friction_rejections(value, pattern: str) -> None:
    with pytest.raises(FrictionError, match=pattern):
        as_friction(value)


def test_as_friction_names_the_argument() -> None:
    with pytest.raises(FrictionError, match=r"^Expected torsion to be"):
        as_friction(-1, name="torsion")


def test_as_positive() -> None:
    assert as_positive(2, name="length") == 2.0
    assert type(as_positive(2)) is float
    assert as_positive(0, allow_zero=True) == 0.0
    with pytest.raises(ValidationError, match=r"^Expected length > 0, got 0$"):
        as_positive(0, name="length")
    with pytest.raises(ValidationError, match=r"^Expected length >= 0, got -1$"):
        as_positive(-1, name="length", allow_zero=True)
    with pytest.raises(ValidationError, match=r"Expected length > 0, got -2.5"):
        as_positive(-2.5, name="length")
    with pytest.raises(NonFiniteError, match=r"^Expected length to be finite, got nan$"):
        as_positive(float("nan"), name="length")
    with pytest.raises(NonFiniteError, match=r"got inf"):
        as_positive(float("inf"), name="length")
    with pytest.raises(ShapeError, match=r"^Expected length to be a real number, got 'x'$"):
        as_positive("x", name="length")


def test_as_positive_range_error_is_not_a_shape_error() -> None:
    with pytest.raises(ValidationError) as info:
        as_positive(-1.0, name="length")
    assert not isinstance(info.value, ShapeError)


# ----------------------------------------------------------------------------
# Rotation matrices and frozen copies
# ----------------------------------------------------------------------------


def test_as_rotation_matrix() -> None:
    r = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    out = as_rotation_matrix(r)
    np.testing.assert_array_equal(out, r)
    assert out.dtype == np.float64
    with pytest.raises(
        ValidationError,
        match=re.escape(
            "Expected rotation to be a rotation matrix (R^T R = I, det R = 1), "
            "got max|R^T R - I| = 0 and det R = -1"
        ),
    ):
        as_rotation_matrix(np.diag([1.0, 1.0, -1.0]))  # a reflection
    with pytest.raises(ValidationError, match=r"max\|R\^T R - I\| = 3 and det R = 8"):
        as_rotation_matrix(2 * np.eye(3))
    with pytest.raises(ValidationError, match=r"^Expected R_wb to be a rotation matrix"):
        as_rotation_matrix(np.zeros((3, 3)), name="R_wb")
    with pytest.raises(ShapeError, match=r"Expected rotation as an array of shape \(3, 3\)"):
        as_rotation_matrix(np.eye(4))
    with pytest.raises(NonFiniteError, match=r"Expected rotation to be finite"):
        as_rotation_matrix(np.full((3, 3), np.nan))
    # the tolerance is a keyword
    nearly = np.eye(3)
    nearly[0, 1] = 1e-6
    with pytest.raises(ValidationError, match=r"rotation matrix"):
        as_rotation_matrix(nearly)
    np.testing.assert_array_equal(as_rotation_matrix(nearly, atol=1e-5), nearly)
    # accumulated products of many rotations stay within the default
    rng = np.random.default_rng(0)
    q = rng.standard_normal((1000, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    acc = np.eye(3)
    for w, x, y, z in q:
        acc = acc @ np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )
    as_rotation_matrix(acc)


def test_frozen_copy() -> None:
    source = np.array([1, 2, 3])
    out = frozen_copy(source)
    assert out.dtype == np.float64
    assert not out.flags.writeable
    assert source.flags.writeable  # the input is untouched
    with pytest.raises(ValueError, match=r"read-only"):
        out[0] = 5.0
    source[0] = 9
    np.testing.assert_array_equal(out, [1.0, 2.0, 3.0])  # a copy
    floats = np.array([1.0, 2.0])
    assert not np.shares_memory(frozen_copy(floats), floats)
