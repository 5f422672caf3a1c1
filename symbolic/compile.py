"""Compile SymPy expressions into NumPy, pure-Python and CasADi functions.

This is the one place where mechmanip's symbolic results leave SymPy. The
derivations elsewhere in :mod:`mechmanip.symbolic` take explicit symbol vectors
and return ``ImmutableMatrix`` objects or expressions; this module turns them
into callables:

- :func:`to_numpy` uses ``sympy.lambdify(..., cse=True)`` with the ``numpy``
  module (arrays in, arrays out) or the ``math`` module (floats in, a tuple of
  floats out: the fastest choice for a handful of scalars);
- :func:`to_casadi` builds a ``casadi.Function`` over ``SX`` scalars by walking
  the expression tree, so the result can be differentiated and embedded in
  CasADi optimisation problems.

Both are tested against ``expr.subs(...).evalf()`` at seeded random points.

Examples
--------
>>> import sympy as sp
>>> from mechmanip.symbolic.compile import to_casadi, to_numpy
>>> x, y = sp.symbols("x y")
>>> f = to_numpy(sp.Matrix([x * y, sp.sin(x)]), [x, y])
>>> f(2.0, 3.0).round(6).tolist()
[[6.0], [0.909297]]
>>> F = to_casadi(sp.Matrix([x * y, sp.sin(x)]), [x, y])
>>> [round(float(v), 6) for v in F(2.0, 3.0).full().ravel()]
[6.0, 0.909297]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Literal

import sympy as sp

from mechmanip.errors import SolverNotAvailableError, ValidationError

__all__ = ["as_symbols", "to_casadi", "to_numpy"]


def as_symbols(args: Sequence[Any], *, name: str = "args") -> tuple[sp.Symbol, ...]:
    """Check that ``args`` is a non-empty sequence of distinct SymPy symbols.

    Parameters
    ----------
    args : sequence of sympy.Symbol
        The symbols (a list, tuple or column matrix of symbols).
    name : str
        Argument name used in error messages.

    Returns
    -------
    tuple of sympy.Symbol

    Raises
    ------
    ValidationError
        If an entry is not a symbol, a symbol repeats, or the sequence is empty.

    Examples
    --------
    >>> import sympy as sp
    >>> as_symbols(sp.symbols("x y"))
    (x, y)
    """
    items = list(args)
    if not items:
        raise ValidationError(f"Expected {name} as a non-empty sequence of symbols, got none")
    for i, s in enumerate(items):
        if not isinstance(s, sp.Symbol):
            raise ValidationError(
                f"Expected {name}[{i}] to be a sympy Symbol, got {type(s).__name__}: {s!r}"
            )
    if len(set(items)) != len(items):
        raise ValidationError(f"Expected distinct symbols in {name}, got {items}")
    return tuple(items)


def _check_free(expr: sp.Basic, symbols: tuple[sp.Symbol, ...]) -> None:
    missing = expr.free_symbols - set(symbols)
    if missing:
        names = ", ".join(sorted(str(s) for s in missing))
        raise ValidationError(
            f"Expected every free symbol of the expression among the arguments, "
            f"but {names} not in {list(symbols)}"
        )


def _sympify(expr: Any) -> sp.Basic:
    try:
        out = sp.sympify(expr)
    except (sp.SympifyError, TypeError) as exc:
        raise ValidationError(f"Expected a SymPy expression or matrix, got {expr!r}") from exc
    if isinstance(out, sp.MatrixBase):
        return sp.ImmutableMatrix(out)
    return out


def to_numpy(
    expr: Any,
    args: Sequence[Any],
    *,
    backend: Literal["numpy", "math"] = "numpy",
    cse: bool = True,
) -> Callable[..., Any]:
    """Compile an expression or matrix into a Python function with ``sympy.lambdify``.

    Parameters
    ----------
    expr : sympy expression or matrix
        What to evaluate.
    args : sequence of sympy.Symbol
        The positional arguments of the compiled function, in order; every free
        symbol of ``expr`` must be among them.
    backend : {"numpy", "math"}
        ``"numpy"`` returns a function that accepts scalars or broadcastable
        arrays and returns an array of the matrix's shape (or a scalar).
        ``"math"`` returns a function of floats returning a float (for a scalar
        expression) or a flat tuple of floats (matrix entries in row-major
        order); for a few scalars it is several times faster than NumPy.
    cse : bool
        Eliminate common subexpressions (default True).

    Returns
    -------
    callable

    Raises
    ------
    ValidationError
        If ``args`` are not distinct symbols, ``expr`` has other free symbols,
        or ``backend`` is unknown.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b = sp.symbols("a b")
    >>> to_numpy(sp.Matrix([a + b, a * b]), [a, b], backend="math")(1.0, 2.0)
    (3.0, 2.0)
    """
    symbols = as_symbols(args)
    e = _sympify(expr)
    _check_free(e, symbols)
    if backend not in ("numpy", "math"):
        raise ValidationError(f"Expected backend 'numpy' or 'math', got {backend!r}")
    if backend == "math" and isinstance(e, sp.MatrixBase):
        e = tuple(e)
    fn: Callable[..., Any] = sp.lambdify(symbols, e, modules=backend, cse=cse)
    return fn


def _casadi_unary() -> dict[type, Callable[[Any], Any]]:
    import casadi as ca

    return {
        sp.sin: ca.sin,
        sp.cos: ca.cos,
        sp.tan: ca.tan,
        sp.asin: ca.asin,
        sp.acos: ca.acos,
        sp.atan: ca.atan,
        sp.sinh: ca.sinh,
        sp.cosh: ca.cosh,
        sp.tanh: ca.tanh,
        sp.exp: ca.exp,
        sp.log: ca.log,
        sp.Abs: ca.fabs,
        sp.sign: ca.sign,
        sp.floor: ca.floor,
        sp.ceiling: ca.ceil,
    }


def _to_sx(e: sp.Basic, env: dict[sp.Basic, Any], unary: dict[type, Callable[[Any], Any]]) -> Any:
    if e in env:
        return env[e]
    import casadi as ca

    if e.is_number and e.is_real is False:
        raise ValidationError(f"Expected real numbers for CasADi, got {e}")
    if e.is_Number or e in (sp.pi, sp.E):
        out: Any = float(e)
    elif isinstance(e, sp.Add):
        parts = [_to_sx(a, env, unary) for a in e.args]
        out = parts[0]
        for p in parts[1:]:
            out = out + p
    elif isinstance(e, sp.Mul):
        parts = [_to_sx(a, env, unary) for a in e.args]
        out = parts[0]
        for p in parts[1:]:
            out = out * p
    elif isinstance(e, sp.Pow):
        base = _to_sx(e.args[0], env, unary)
        ex = e.args[1]
        if ex == sp.Rational(1, 2):
            out = ca.sqrt(base)
        elif ex.is_Integer:
            out = base ** int(ex) if int(ex) >= 0 else 1.0 / base ** (-int(ex))
        else:
            out = base ** _to_sx(ex, env, unary)
    elif type(e) in unary:
        out = unary[type(e)](_to_sx(e.args[0], env, unary))
    elif isinstance(e, sp.atan2):
        out = ca.atan2(_to_sx(e.args[0], env, unary), _to_sx(e.args[1], env, unary))
    elif isinstance(e, sp.Min | sp.Max):
        fn = ca.fmin if isinstance(e, sp.Min) else ca.fmax
        parts = [_to_sx(a, env, unary) for a in e.args]
        out = parts[0]
        for p in parts[1:]:
            out = fn(out, p)
    else:
        raise ValidationError(
            f"Cannot translate {type(e).__name__} ({e}) to CasADi; supported: numbers, +, *, **, "
            "sqrt, trigonometric, hyperbolic, exp, log, Abs, sign, floor, ceiling, atan2, Min, Max"
        )
    env[e] = out
    return out


def to_casadi(expr: Any, args: Sequence[Any], *, name: str = "f") -> Any:
    """Translate an expression or matrix into a ``casadi.Function`` of scalar ``SX`` inputs.

    Each SymPy node is translated once (shared subexpressions become shared
    CasADi nodes). The function has one scalar input per symbol in ``args`` and
    one output, a dense matrix of the expression's shape (``1 x 1`` for a scalar).

    Parameters
    ----------
    expr : sympy expression or matrix
        What to evaluate.
    args : sequence of sympy.Symbol
        The inputs, in order; every free symbol of ``expr`` must be among them.
    name : str
        The CasADi function's name.

    Returns
    -------
    casadi.Function

    Raises
    ------
    ValidationError
        If the arguments are bad or the expression uses an unsupported function.
    SolverNotAvailableError
        If CasADi cannot be imported.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> F = to_casadi(sp.sqrt(t) + sp.atan2(t, 1), [t])
    >>> round(float(F(4.0)), 6)
    3.325818
    """
    symbols = as_symbols(args)
    e = _sympify(expr)
    _check_free(e, symbols)
    try:
        import casadi as ca
    except ImportError as exc:  # pragma: no cover - casadi is a dependency
        raise SolverNotAvailableError("to_casadi needs casadi (pip install casadi)") from exc
    inputs = [ca.SX.sym(str(s)) for s in symbols]
    env: dict[sp.Basic, Any] = dict(zip(symbols, inputs, strict=True))
    unary = _casadi_unary()
    if isinstance(e, sp.MatrixBase):
        rows, cols = e.shape
        out = ca.SX(rows, cols)
        for i in range(rows):
            for j in range(cols):
                out[i, j] = _to_sx(e[i, j], env, unary)
    else:
        out = ca.SX(_to_sx(e, env, unary))
    return ca.Function(name, inputs, [out])
