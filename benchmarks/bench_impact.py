"""Impact timings: the one Routh engine against a fine-step NumPy integration.

Run with ``python benchmarks/bench_impact.py [--cases N]``. For random planar
bodies hitting a half-plane (mass, radius of gyration, contact point, contact
velocity, restitution ``e`` and friction ``mu``) it times

* ``mechmanip.lcp.routh.routh_impact`` (closed-form stages on the compiled exact
  ``K`` of ``mechmanip.symbolic.impact.impulse_matrix_expr``, re-checked);
* a fine-step integration of the impulse in NumPy (steps of the normal impulse
  of 1e-4 of the compression impulse scale, friction opposing the sliding
  velocity, sticking when the cone allows, stopped by Poisson's rule), the peer a
  user would write (an adaptive ODE solver chatters at the sticking switch);

checks that the two agree on the final impulse and prints the time per
impact and the ratios. Not part of the unit suite.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from functools import partial

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from mechmanip.lcp.routh import contact_impulse_matrix, routh_impact


def integrated(k: np.ndarray, c0: np.ndarray, e: float, mu: float, step: float) -> np.ndarray:
    """Impulse ``(It, In)`` by fixed steps ``dIn = step`` of ``dc = K dI`` with Coulomb friction.

    While the contact slides, ``dIt = -mu sign(ct) dIn``; when the next step would
    reverse ``ct`` and the sticking ratio ``-K01 / K00`` is inside the cone, the contact
    sticks with that ratio. Compression ends when ``cn >= 0``; Poisson's rule ends the
    impact at ``In = (1 + e) In_c``.
    """
    c = np.array(c0, dtype=np.float64)
    stick = -k[0, 1] / k[0, 0]
    it = i_n = 0.0
    inc = None
    while inc is None or i_n < (1.0 + e) * inc:
        s = -mu * float(np.sign(c[0])) if c[0] != 0.0 else 0.0
        trial = c + k @ np.array([s, 1.0]) * step
        if c[0] == 0.0 or np.sign(trial[0]) != np.sign(c[0]):
            s = stick if abs(stick) <= mu else -mu * float(np.sign(stick))
            trial = c + k @ np.array([s, 1.0]) * step
            if abs(stick) <= mu:
                trial[0] = 0.0
        c, it, i_n = trial, it + s * step, i_n + step
        if inc is None and c[1] >= 0.0:
            inc = i_n
    return np.array([it, i_n])


def timed(fn: Callable[[], object], repeat: int) -> float:
    fn()
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - start) / repeat)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=5, help="random impacts to time")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    rows = []
    while len(rows) < args.cases:
        rho = float(rng.uniform(0.5, 2.0))
        r = rng.uniform(-2.0, 2.0, 2)
        r[1] = -abs(r[1]) - 0.2  # the contact below the centre of mass
        c0 = np.array([rng.uniform(-1.0, 1.0), -rng.uniform(0.2, 1.0)])  # approaching
        e, mu = float(rng.uniform(0.0, 1.0)), float(rng.uniform(0.05, 1.0))
        k = contact_impulse_matrix(1.0, rho, r)
        numeric = routh_impact(1.0, rho, r, c0, e, mu)
        step = 1e-4 * float(-c0[1] / k[1, 1])
        reference = integrated(k, c0, e, mu, step)
        assert np.allclose(numeric.impulse, reference, rtol=1e-2, atol=1e-2), (numeric, reference)
        t_num = timed(partial(routh_impact, 1.0, rho, r, c0, e, mu), 200)
        t_ivp = timed(partial(integrated, k, c0, e, mu, step), 1)
        rows.append((t_num, t_ivp, numeric.modes))
    print("Routh's method, one impact (best of 3):")
    print(f"  {'modes':8s} {'mechmanip':>11s} {'fine-step':>11s}   ratio")
    for t_num, t_ivp, modes in rows:
        print(
            f"  {modes:8s} {t_num * 1e6:9.1f}us {t_ivp * 1e6:9.0f}us"
            f"   fine-step {t_ivp / t_num:6.0f}x slower"
        )


if __name__ == "__main__":
    main()
