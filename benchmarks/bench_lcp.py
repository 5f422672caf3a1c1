"""LCP timings: mechmanip's Lemke against lemkelcp, Clarabel, CasADi and (if installed) Siconos.

Run with ``python benchmarks/bench_lcp.py`` after ``pip install -e ".[bench]"``
(lemkelcp) and, for Siconos, Debian's ``python3-siconos``. Problems are random
``M = A A^T + I`` (symmetric positive definite, so every method applies) with
``q ~ N(0, 1)``. Prints the time per solve and the ratio to mechmanip.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from mechmanip.lcp.lemke import lemke, solve_lcp


def timed(fn: Callable[[], object], repeat: int) -> float:
    fn()
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - start) / repeat)
    return best


def peers(m: np.ndarray, q: np.ndarray) -> dict[str, Callable[[], object]]:
    out: dict[str, Callable[[], object]] = {
        "mechmanip lemke": lambda: lemke(m, q),
        "clarabel qp": lambda: solve_lcp(m, q, method="qp"),
        "casadi daqp": lambda: solve_lcp(m, q, method="casadi-qp"),
    }
    try:
        from lemkelcp.lemkelcp import lemkelcp as lemkelcp_solve

        out["lemkelcp"] = lambda: lemkelcp_solve(m, q, 10_000)
    except ImportError:
        print("  (lemkelcp not installed: pip install -e '.[bench]')")
    try:
        import siconos.numerics as sn

        def siconos_lemke() -> object:
            problem = sn.LCP(m, q)
            z, w = np.zeros(q.shape[0]), np.zeros(q.shape[0])
            options = sn.SolverOptions(sn.SICONOS_LCP_LEMKE)
            return sn.linearComplementarity_driver(problem, z, w, options)

        out["siconos lemke"] = siconos_lemke
    except ImportError:
        print("  (Siconos not installed: apt install python3-siconos)")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 200])
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    for n in args.sizes:
        a = rng.normal(size=(n, n))
        m = a @ a.T / n + np.eye(n)
        q = rng.normal(size=n)
        r = lemke(m, q)
        print(f"\nn = {n}: {r.iterations} pivots, residual {r.residual:.1e}")
        repeat = max(3, int(2000 / n))
        times: dict[str, float] = {}
        for name, fn in peers(m, q).items():
            try:
                times[name] = timed(fn, repeat if "casadi" not in name else max(3, repeat // 5))
            except Exception as exc:  # a broken peer is reported, not fatal
                print(f"  {name:16s} failed: {type(exc).__name__}: {exc}")
        base = times["mechmanip lemke"]
        for name, t in times.items():
            print(f"  {name:16s} {t * 1e6:11.1f} us   ratio to mechmanip {t / base:8.2f}")


if __name__ == "__main__":
    main()
