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

from mechmanip.lcp.complementarity import lemke, solve_lcp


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
    return out


# Debian's python3-siconos is built for the system Python and its NumPy 1.x, so it is
# timed in a subprocess of that interpreter on the same seeded problems.
_SICONOS_SCRIPT = """
import sys, time, numpy as np, siconos.numerics as sn
rng = np.random.default_rng(0)
for n in map(int, sys.argv[1:]):
    a = rng.normal(size=(n, n)); m = a @ a.T / n + np.eye(n); q = rng.normal(size=n)
    def run():
        z, w = np.zeros(n), np.zeros(n)
        sn.linearComplementarity_driver(sn.LCP(m, q), z, w, sn.SolverOptions(sn.SICONOS_LCP_LEMKE))
    run(); repeat = max(3, 2000 // n); best = 1e9
    for _ in range(3):
        t = time.perf_counter()
        for _ in range(repeat): run()
        best = min(best, (time.perf_counter() - t) / repeat)
    print(n, best)
"""


def siconos_times(sizes: list[int], python: str = "/usr/bin/python3") -> dict[int, float]:
    """Siconos Lemke seconds per solve by size, or {} when it is not installed."""
    import subprocess

    try:
        done = subprocess.run(
            [python, "-c", _SICONOS_SCRIPT, *map(str, sizes)],
            capture_output=True, text=True, timeout=600, check=True,
        )  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        print("(Siconos not available: apt install python3-siconos)")
        return {}
    return {int(a): float(b) for a, b in (line.split() for line in done.stdout.splitlines())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 200])
    args = parser.parse_args()
    siconos = siconos_times(args.sizes)
    rng = np.random.default_rng(0)
    for n in args.sizes:
        a = rng.normal(size=(n, n))
        m = a @ a.T / n + np.eye(n)
        q = rng.normal(size=n)
        r = lemke(m, q)
        print(f"\nn = {n}: {r.stats.iterations} pivots, residual {r.residual:.1e}")
        repeat = max(3, int(2000 / n))
        times: dict[str, float] = {}
        for name, fn in peers(m, q).items():
            try:
                times[name] = timed(fn, repeat if "casadi" not in name else max(3, repeat // 5))
            except Exception as exc:  # a broken peer is reported, not fatal
                print(f"  {name:16s} failed: {type(exc).__name__}: {exc}")
        if n in siconos:
            times["siconos lemke"] = siconos[n]
        base = times["mechmanip lemke"]
        for name, t in times.items():
            print(f"  {name:16s} {t * 1e6:11.1f} us   ratio to mechmanip {t / base:8.2f}")
    box_steps()


def box_steps(repeat: int = 300) -> None:
    """Steps per second of a box sliding on a plane (4 contacts), 4-edge and default pyramids."""
    from mechmanip import RigidBody
    from mechmanip.lcp.dynamics import HalfSpace, Simulator
    from mechmanip.tolerances import PYRAMID_EDGES

    print("\nbox sliding on a plane, 4 contacts, one step:")
    for method in ("stewart-trinkle", "anitescu-qp", "anitescu-socp"):
        rates = []
        for edges in (4, PYRAMID_EDGES):
            box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0)
            floor = HalfSpace([0.0, 0.0, 1.0], 0.0, mu=0.5)
            sim = Simulator(
                [box], [floor], h=1e-3, gravity=[0, 0, -9.81], edges=edges, method=method
            )
            sim.place(0, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0, 0.0, 0.0])
            rates.append(1.0 / timed(sim.step, repeat))
        print(
            f"  {method:16s} {rates[0]:10,.0f} steps/s (4 edges)   {rates[1]:10,.0f} steps/s "
            f"({PYRAMID_EDGES} edges, the default)   ratio {rates[1] / rates[0]:.2f}"
        )


if __name__ == "__main__":
    main()
