"""Minimum-power pushing timings: mechmanip (Clarabel, through its seam) against cvxpy per call.

Run with ``python benchmarks/bench_pushing.py [--trials N]``. For random point
pushes of sliders with ``n`` point supports it times

* ``minimum_power_motion`` (Coulomb friction at the pusher, by fixed-point
  iteration of Clarabel SOCPs built directly and solved through
  ``mechmanip.solvers.solve_conic``);
* the same Coulomb fixed point with each SOCP written in cvxpy and rebuilt per
  iteration (what a user writing the model would do; plain fixed-point updates,
  so it also takes more iterations than mechmanip's secant steps);
* one SOCP with a fixed friction bound, Clarabel directly against cvxpy built
  and solved per call (the per-solve cost, iterations aside);

checks that both give the same twist, and prints the time per motion and the
ratio. Not part of the unit suite.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import cvxpy as cp
import numpy as np

from mechmanip.convex.limit_surface import SupportDistribution, load_jacobians, point_supports
from mechmanip.convex.pushing import PusherContact, minimum_power_motion


def by_cvxpy(s: SupportDistribution, ct: PusherContact, mu: float) -> np.ndarray:
    jac = load_jacobians(s.points)
    jk = load_jacobians(ct.point[None])[0]
    n, t = ct.normal, np.array([-ct.normal[1], ct.normal[0]])
    bound = 0.0
    q_val = np.zeros(3)
    for _ in range(200):
        q = cp.Variable(3)
        w = jk @ q - ct.velocity
        power = sum(r * cp.norm(j @ q) for r, j in zip(s.radii, jac, strict=True))
        normal = n @ w >= 0
        prob = cp.Problem(cp.Minimize(power + bound * cp.abs(t @ w)), [normal])
        prob.solve(solver=cp.CLARABEL)
        lam = float(normal.dual_value)
        q_val = np.asarray(q.value, dtype=np.float64)
        if abs(mu * lam - bound) <= 1e-9 * max(1.0, mu * lam):
            break
        bound = mu * lam
    return q_val


def socp_cvxpy(s: SupportDistribution, ct: PusherContact, bound: float) -> np.ndarray:
    jac = load_jacobians(s.points)
    jk = load_jacobians(ct.point[None])[0]
    n, t = ct.normal, np.array([-ct.normal[1], ct.normal[0]])
    q = cp.Variable(3)
    w = jk @ q - ct.velocity
    power = sum(r * cp.norm(j @ q) for r, j in zip(s.radii, jac, strict=True))
    cp.Problem(cp.Minimize(power + bound * cp.abs(t @ w)), [n @ w >= 0]).solve(solver=cp.CLARABEL)
    return np.asarray(q.value, dtype=np.float64)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--trials", type=int, default=30)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    for n_sup in (4, 16, 64):
        cases = []
        for _ in range(args.trials):
            s = point_supports(rng.uniform(-1, 1, (n_sup, 2)), rng.uniform(0.1, 1, n_sup), 0.5)
            ang = rng.uniform(-1.0, 1.0)
            ct = PusherContact([rng.uniform(-1, 1), -1.0], [0, 1], [np.sin(ang), np.cos(ang)])
            cases.append((s, ct, float(rng.uniform(0.1, 0.8))))
        start = time.perf_counter()
        ours = [minimum_power_motion(s, [ct], mu).twist for s, ct, mu in cases]
        t_ours = (time.perf_counter() - start) / len(cases)
        start = time.perf_counter()
        theirs = [by_cvxpy(s, ct, mu) for s, ct, mu in cases]
        t_cvx = (time.perf_counter() - start) / len(cases)
        from mechmanip.convex.minimum_power import _solve_min_power

        start = time.perf_counter()
        for s, ct, _ in cases:
            _solve_min_power(s, [ct], np.array([0.1]), 1e-10)
        t_one = (time.perf_counter() - start) / len(cases)
        start = time.perf_counter()
        for s, ct, _ in cases:
            socp_cvxpy(s, ct, 0.1)
        t_one_cvx = (time.perf_counter() - start) / len(cases)
        diff = max(float(np.max(np.abs(a - b))) for a, b in zip(ours, theirs, strict=True))
        print(
            f"{n_sup:3d} supports: mechmanip {t_ours * 1e3:7.2f} ms/motion, "
            f"cvxpy rebuilt {t_cvx * 1e3:7.2f} ms/motion, ratio {t_cvx / t_ours:5.1f}x, "
            f"max |twist difference| {diff:.1e}; one SOCP: {t_one * 1e3:.2f} ms vs "
            f"{t_one_cvx * 1e3:.2f} ms ({t_one_cvx / t_one:.1f}x)"
        )


if __name__ == "__main__":
    main()
