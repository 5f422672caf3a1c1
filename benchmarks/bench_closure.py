"""Force-closure timings: mechmanip against cvxpy+Clarabel, scipy linprog and qhull, in one run.

Run with ``python benchmarks/bench_closure.py [--grasps N]``. Prints the time per
grasp of each method and the ratio to mechmanip. Not part of the unit suite.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # the targets are for one core
os.environ.setdefault("OMP_NUM_THREADS", "1")

import cvxpy as cp
import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

from mechmanip import Contact, wrench_matrix
from mechmanip.convex.closure import force_closure, force_closure_batch


def planar_grasp(rng: np.random.Generator, n: int = 4) -> list[Contact]:
    ang = rng.uniform(0, 2 * np.pi, n)
    pts = np.column_stack([np.cos(ang), np.sin(ang)])
    nang = ang + np.pi + rng.normal(0, 0.5, n)
    nrm = np.column_stack([np.cos(nang), np.sin(nang)])
    return [Contact(p, q, mu=0.3) for p, q in zip(pts, nrm, strict=True)]


def spatial_grasp(rng: np.random.Generator, n: int = 4) -> list[Contact]:
    pts = rng.normal(size=(n, 3))
    return [Contact.from_direction(p, -p + rng.normal(0, 0.3, 3), mu=0.5) for p in pts]


def by_cvxpy(w: np.ndarray) -> bool:
    k = cp.Variable(w.shape[1])
    s = cp.Variable()
    prob = cp.Problem(cp.Maximize(s), [w @ k == 0, k >= s, cp.sum(k) == 1])
    prob.solve(solver=cp.CLARABEL)
    return bool(prob.value > 1e-9) and np.linalg.matrix_rank(w) == w.shape[0]


def by_linprog(w: np.ndarray) -> bool:
    d, k = w.shape
    c = np.zeros(k + 1)
    c[-1] = -1.0
    a_eq = np.vstack([np.hstack([w, np.zeros((d, 1))]), np.hstack([np.ones(k), [0.0]])])
    b_eq = np.concatenate([np.zeros(d), [1.0]])
    a_ub = np.hstack([-np.eye(k), np.ones((k, 1))])
    lp = linprog(c, A_ub=a_ub, b_ub=np.zeros(k), A_eq=a_eq, b_eq=b_eq, bounds=(None, None))
    return bool(-lp.fun > 1e-9) and np.linalg.matrix_rank(w) == d


def by_qhull(w: np.ndarray) -> bool:
    try:
        hull = ConvexHull(w.T)
    except QhullError:
        return False
    return bool(np.all(hull.equations[:, -1] < 0))


def per_call(fn: Callable[[], object], repeat: int, blocks: int = 5) -> float:
    """Best mean time per call over ``blocks`` blocks of ``repeat`` calls."""
    fn()
    best = float("inf")
    for _ in range(blocks):
        start = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - start) / repeat)
    return best


def best_of(runs: int, fn: Callable[[], object]) -> float:
    """Best wall time of ``runs`` calls (batches: excludes one-off cache misses)."""
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--grasps", type=int, default=10_000, help="batch size")
    parser.add_argument("--repeat", type=int, default=300, help="repetitions of single calls")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    for label, make, edges in (
        ("planar, 4 contacts", planar_grasp, 8),
        ("spatial, 4 x 8 edges", spatial_grasp, 8),
    ):
        grasp = make(rng)
        w, _ = wrench_matrix(grasp, edges=edges)
        times = {
            "mechmanip": per_call(lambda g=grasp, e=edges: force_closure(g, edges=e), args.repeat),
            "cvxpy+clarabel": per_call(lambda w=w: by_cvxpy(w), max(10, args.repeat // 30)),
            "scipy linprog": per_call(lambda w=w: by_linprog(w), max(20, args.repeat // 10)),
            "qhull": per_call(lambda w=w: by_qhull(w), args.repeat),
        }
        base = times["mechmanip"]
        print(f"\n{label}: one grasp")
        for name, t in times.items():
            print(f"  {name:16s} {t * 1e6:10.1f} us   ratio to mechmanip {t / base:8.2f}")
    # batches: fresh grasps as arrays
    n = args.grasps
    grasps = [planar_grasp(rng) for _ in range(n)]
    pts = np.array([[c.point for c in g] for g in grasps])
    nrm = np.array([[c.normal for c in g] for g in grasps])
    t_batch = best_of(3, lambda: force_closure_batch(pts, nrm, 0.3))
    sample = grasps[: max(1, n // 10)]
    start = time.perf_counter()
    for g in sample:
        by_qhull(wrench_matrix(g)[0])
    t_qhull = (time.perf_counter() - start) * n / len(sample)
    print(
        f"\nplanar batch of {n}: mechmanip {n / t_batch:,.0f} grasps/s; "
        f"qhull loop {n / t_qhull:,.0f} grasps/s; ratio {t_qhull / t_batch:.1f}"
    )
    sgrasps = [spatial_grasp(rng) for _ in range(n)]
    spts = np.array([[c.point for c in g] for g in sgrasps])
    snrm = np.array([[c.normal for c in g] for g in sgrasps])
    t_s = best_of(3, lambda: force_closure_batch(spts, snrm, 0.5, edges=8))
    ssample = sgrasps[: max(1, n // 50)]
    start = time.perf_counter()
    for g in ssample:
        by_qhull(wrench_matrix(g)[0])
    t_sq = (time.perf_counter() - start) * n / len(ssample)
    print(
        f"spatial batch of {n}: mechmanip {n / t_s:,.0f} grasps/s; "
        f"qhull loop {n / t_sq:,.0f} grasps/s; ratio {t_sq / t_s:.1f}"
    )


if __name__ == "__main__":
    main()
