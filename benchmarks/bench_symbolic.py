"""Lambdified Euler equations against hand-written NumPy and pure Python, in one run.

Run with ``python benchmarks/bench_symbolic.py [--calls N]``. Times one
evaluation of the angular acceleration ``w' = I^-1 (N - w x I w)`` (Mason 2001,
eq. 8.54) of a body with a general (non-diagonal) inertia, and of the principal
form (eq. 8.56), for:

- the SymPy derivation compiled by :func:`mechmanip.symbolic.compile.to_numpy`
  with the ``math`` backend (floats in, a tuple of floats out) and with the
  ``numpy`` backend;
- the same compiled to a CasADi ``Function`` (called with floats);
- a hand-written NumPy version (``np.cross`` and ``np.linalg.solve``), the
  SPEC's peer (17.6 µs on the reference machine), and for the principal form
  a hand-written pure-Python version.

The SPEC target is <= 4 µs per call for the lambdified equations. Not part of
the unit suite.
"""

from __future__ import annotations

import argparse
import os
import timeit
from collections.abc import Callable

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
import sympy as sp

from mechmanip.symbolic.compile import to_casadi, to_numpy
from mechmanip.symbolic.euler import angular_acceleration, principal_euler_equations

TARGET_US = 4.0


def per_call_us(fn: Callable[[], object], calls: int) -> float:
    timer = timeit.Timer(fn)
    best = min(timer.repeat(repeat=5, number=calls))
    return best / calls * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=20000)
    args = parser.parse_args()
    calls = args.calls

    inertia = np.array([[2.0, 0.1, -0.2], [0.1, 3.0, 0.3], [-0.2, 0.3, 4.0]])
    w = sp.symbols("w1:4", real=True)
    n = sp.symbols("n1:4", real=True)
    general = angular_acceleration(sp.Matrix(inertia), w, n)
    principal = principal_euler_equations((2.0, 3.0, 4.0), w, n)
    x = (0.3, -1.2, 0.7, 0.1, 0.0, -0.4)

    f_math = to_numpy(general, [*w, *n], backend="math")
    f_np = to_numpy(general, [*w, *n])
    f_ca = to_casadi(general, [*w, *n])
    p_math = to_numpy(principal, [*w, *n], backend="math")
    moments_sym = sp.symbols("I1:4", positive=True)
    p_param = to_numpy(
        principal_euler_equations(moments_sym, w, n), [*moments_sym, *w, *n], backend="math"
    )
    xp = (2.0, 3.0, 4.0, *x)

    def hand_numpy(wv: np.ndarray, nv: np.ndarray) -> np.ndarray:
        return np.linalg.solve(inertia, nv - np.cross(wv, inertia @ wv))

    moments = np.array([2.0, 3.0, 4.0])

    def hand_numpy_principal(wv: np.ndarray, nv: np.ndarray) -> np.ndarray:
        return (nv - np.cross(wv, moments * wv)) / moments

    def hand_python_principal(
        w1: float, w2: float, w3: float, n1: float, n2: float, n3: float
    ) -> tuple[float, float, float]:
        a, b, c = 2.0, 3.0, 4.0
        return (
            ((b - c) * w2 * w3 + n1) / a,
            ((c - a) * w3 * w1 + n2) / b,
            ((a - b) * w1 * w2 + n3) / c,
        )

    wv, nv = np.array(x[:3]), np.array(x[3:])
    ref = hand_numpy(wv, nv)
    assert np.allclose(f_math(*x), ref, atol=1e-12)
    assert np.allclose(np.ravel(f_np(*x)), ref, atol=1e-12)
    assert np.allclose(np.ravel(f_ca(*x).full()), ref, atol=1e-12)
    assert np.allclose(p_math(*x), hand_numpy_principal(wv, nv), atol=1e-12)
    assert np.allclose(p_param(*xp), hand_numpy_principal(wv, nv), atol=1e-12)
    assert np.allclose(hand_python_principal(*x), hand_numpy_principal(wv, nv), atol=1e-12)

    rows = [
        ("general I: lambdify math", per_call_us(lambda: f_math(*x), calls)),
        ("general I: lambdify numpy", per_call_us(lambda: f_np(*x), calls)),
        ("general I: CasADi Function", per_call_us(lambda: f_ca(*x), calls // 4)),
        ("general I: hand NumPy", per_call_us(lambda: hand_numpy(wv, nv), calls)),
        ("principal: lambdify math", per_call_us(lambda: p_math(*x), calls)),
        ("principal, I as inputs: math", per_call_us(lambda: p_param(*xp), calls)),
        ("principal: hand NumPy", per_call_us(lambda: hand_numpy_principal(wv, nv), calls)),
        ("principal: hand pure Python", per_call_us(lambda: hand_python_principal(*x), calls)),
    ]
    base = rows[0][1]
    print("Euler's equations, one evaluation of w' (6 scalars in, 3 out)")
    for name, t in rows:
        print(f"  {name:28s} {t:8.2f} us   ratio to lambdify math {t / base:7.2f}")
    hand = rows[3][1]
    print(f"\nhand NumPy / lambdified (math): {hand / base:.1f}x")
    verdict = "meets" if base <= TARGET_US else "misses"
    print(
        f"lambdified Euler equations: {base:.2f} us per call, "
        f"{verdict} the <= {TARGET_US} us target"
    )


if __name__ == "__main__":
    main()
