"""Compiled NumPy, math and CasADi functions agree with SymPy's own evaluation."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip.errors import ValidationError
from mechmanip.symbolic.compile import as_symbols, to_casadi, to_numpy

x, y, z = sp.symbols("x y z", real=True)
EXPRS = [
    x * y + z**2,
    sp.sin(x) * sp.cos(y) - sp.tan(z / 3),
    sp.sqrt(x**2 + y**2 + 1) / (1 + z**2),
    sp.exp(-(x**2)) + sp.log(2 + sp.cos(y)) + sp.atan2(y, x),
    sp.Abs(x - y) + sp.Max(x, z) - sp.Min(y, z) + sp.Rational(3, 7) * sp.pi,
    (x**2 + 1) ** sp.Rational(3, 2) + y**-2,
    sp.sinh(x) * sp.cosh(y) + sp.tanh(z) + sp.asin(x / 3) + sp.acos(y / 3) + sp.atan(z),
]
MATRIX = sp.Matrix([[EXPRS[0], EXPRS[1]], [EXPRS[2], EXPRS[3]], [EXPRS[4], EXPRS[6]]])


def _points(rng: np.random.Generator, k: int = 6) -> np.ndarray:
    return rng.uniform(-1.5, 1.5, size=(k, 3)) + np.array([0, 0.1, 0])  # y != 0


def _reference(e: sp.Basic, p: np.ndarray) -> np.ndarray:
    vals = sp.sympify(e).subs(dict(zip((x, y, z), (sp.Float(v, 30) for v in p), strict=True)))
    return np.array(sp.Matrix([vals]).evalf(30), dtype=float).reshape(sp.Matrix([vals]).shape)


@pytest.mark.parametrize("k", range(len(EXPRS)))
def test_scalar_expressions_agree(k: int, rng: np.random.Generator) -> None:
    e = EXPRS[k]
    f_np = to_numpy(e, [x, y, z])
    f_math = to_numpy(e, [x, y, z], backend="math")
    f_ca = to_casadi(e, [x, y, z])
    for p in _points(rng):
        ref = float(_reference(e, p).ravel()[0])
        assert float(f_np(*p)) == pytest.approx(ref, abs=1e-12, rel=1e-12)
        assert f_math(*p) == pytest.approx(ref, abs=1e-12, rel=1e-12)
        assert float(f_ca(*p)) == pytest.approx(ref, abs=1e-12, rel=1e-12)


def test_matrix_expression_agrees(rng: np.random.Generator) -> None:
    f_np = to_numpy(MATRIX, [x, y, z])
    f_math = to_numpy(MATRIX, [x, y, z], backend="math")
    f_ca = to_casadi(MATRIX, [x, y, z])
    for p in _points(rng):
        ref = _reference(MATRIX, p)
        np.testing.assert_allclose(f_np(*p), ref, atol=1e-12, rtol=1e-12)
        np.testing.assert_allclose(np.array(f_math(*p)).reshape(3, 2), ref, atol=1e-12, rtol=1e-12)
        np.testing.assert_allclose(f_ca(*p).full(), ref, atol=1e-12, rtol=1e-12)


def test_numpy_backend_broadcasts_over_arrays(rng: np.random.Generator) -> None:
    f = to_numpy(EXPRS[1], [x, y, z])
    p = _points(rng, 20)
    out = f(p[:, 0], p[:, 1], p[:, 2])
    assert out.shape == (20,)
    assert out[3] == pytest.approx(float(f(*p[3])), abs=1e-15)


def test_casadi_function_differentiates() -> None:
    import casadi as ca

    F = to_casadi(sp.sin(x) * y, [x, y])
    J = F.jacobian()
    assert isinstance(F, ca.Function)
    assert F.n_in() == 2 and F.size_out(0) == (1, 1)
    assert float(J(0.3, 2.0, 0.0)[0]) == pytest.approx(2.0 * np.cos(0.3), abs=1e-14)


def test_constants_only() -> None:
    assert float(to_casadi(sp.Integer(3), [x])(0.0)) == 3.0
    assert to_numpy(sp.pi, [x], backend="math")(1.0) == pytest.approx(np.pi)


def test_bad_arguments() -> None:
    with pytest.raises(ValidationError, match="y not in"):
        to_numpy(x + y, [x])
    with pytest.raises(ValidationError, match="Symbol"):
        as_symbols([x, 1])
    with pytest.raises(ValidationError, match="non-empty"):
        as_symbols([])
    with pytest.raises(ValidationError, match="backend"):
        to_numpy(x, [x], backend="fortran")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="Cannot translate"):
        to_casadi(sp.gamma(x), [x])
    with pytest.raises(ValidationError, match="real"):
        to_casadi(x + sp.I, [x])
