"""Contact-dynamics timings: mechmanip's Simulator against MuJoCo, its Lemke against Siconos.

Run with ``python benchmarks/bench_dynamics.py`` after ``pip install -e ".[bench]"``
(MuJoCo) and, for Siconos, Debian's ``python3-siconos`` (built for the system
Python and its NumPy 1.x, so it is run in a subprocess of ``/usr/bin/python3``
on problems passed as an ``.npz`` file). A missing peer prints ``skipped: ...``
and the rest runs.

Scenes (the same in both engines, the same step size, friction 0.5, gravity
9.81 m/s^2, boxes of 1 kg starting at rest exactly in contact):

* ``box``: one 0.2 x 0.2 x 0.1 m box resting on a plane (4 contacts), at
  h = 1e-3 and h = 1e-2;
* ``slide``: the same box sliding at 0.5 m/s; it must stop after
  ``v0^2 / (2 mu g)`` (closed form);
* ``stack3`` / ``stack10``: 3 and 10 aligned 0.1 m cubes (coincident corners,
  the hard case), and ``stack3-offset`` / ``stack10-offset``: cubes of
  decreasing edge (0.2, 0.19, ... m), corners not coincident.

For each scene mechmanip runs first (within ``--budget`` wall seconds; the
steps it finished are the scene's length), then MuJoCo runs the same number of
steps. Steps per second count the step calls only (MuJoCo's with
``mj_step(..., nstep)`` on a fresh state). The physical comparison is made on
the same measure for both engines, computed from the poses after every step:
the final centre heights against the resting heights, the largest penetration
(box into floor, box into the box below), the horizontal drift and the tilt.
A check that fails (an engine raising; a box sinking, drifting or tilting by
more than 5 % of its height, or penetrating by more than 2 %; a slide missing
the closed form by more than 5 %; Siconos and mechmanip disagreeing on
``w = Mz + q``) is printed and makes the run exit with status 1, after every
table has been printed. ``--edges 4`` gives mechmanip the four-sided friction
pyramid of MuJoCo's ``cone="pyramidal"`` (condim 3); the default is mechmanip's
own default, :data:`mechmanip.tolerances.PYRAMID_EDGES`.

The LCP part times ``mechmanip.lcp.lemke`` and Siconos's ``SICONOS_LCP_LEMKE``
on n = 10 problems: random positive definite ``M = A A^T / n + I`` with
``q ~ N(0, 1)``, and a contact-like PSD problem, the Delassus matrix
``J M^-1 J^T`` of a box on two corners (normal and four pyramid rows each,
rank 6 < 10) with ``q = w0 - M z0`` for a random complementary pair, so that
it is solvable by construction. Siconos is timed with the problem built once
(the reference for the ratio) and with the problem built on every call.

The last table (Markdown) lists the ratios and the issue's targets
(one box >= 10,000 steps/s, 3-box stack >= 2,000, 10-box stack >= 300,
n = 10 LCP within 3x of Siconos).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # mechmanip is imported after ``--at`` has chosen which one
    from mechmanip.lcp.dynamics import Simulator

MU = 0.5
GRAVITY = 9.81
MASS = 1.0
# a box sinking, drifting or tilting (rad) by this fraction of its height fails
REST_RTOL = 0.05
# a penetration (box into floor or box) deeper than this fraction of the box height fails;
# MuJoCo's soft contacts reach about 1 % at h = 1e-2
PENETRATION_RTOL = 0.02
SLIDE_RTOL = 0.05
# the issue's point 5 bounds for mechmanip's resting stacks (reported, not asserted here)
ISSUE_PENETRATION = 1e-4
ISSUE_DRIFT = 1e-6
TARGETS = {"box": 10_000.0, "slide": 10_000.0, "stack3": 2_000.0, "stack10": 300.0}
LCP_TARGET = 3.0
SICONOS_PYTHON = "/usr/bin/python3"
PACKAGE_FOLDERS = ("core", "symbolic", "convex", "lcp", "planning", "app")


# -- scenes ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Scene:
    """Boxes resting on the plane z = 0 (a stack when several), body 0 optionally sliding."""

    name: str
    sizes: tuple[tuple[float, float, float], ...]
    h: float
    duration: float
    slide: float = 0.0  # initial x velocity of body 0

    @property
    def heights(self) -> np.ndarray:
        """Resting centre heights: each box on the one below."""
        tops = np.cumsum([s[2] for s in self.sizes])
        return tops - 0.5 * np.array([s[2] for s in self.sizes])

    @property
    def kind(self) -> str:
        return self.name.split("-")[0]


def scenes(duration: float, stack_duration: float) -> list[Scene]:
    box = ((0.2, 0.2, 0.1),)
    cube = (0.1, 0.1, 0.1)
    taper = [(e, e, e) for e in np.round(0.2 - 0.01 * np.arange(10), 6)]
    out = [
        Scene("box", box, 1e-3, duration),
        Scene("box", box, 1e-2, duration),
        Scene("slide", box, 1e-3, min(duration, 0.5), slide=0.5),
    ]
    for n in (3, 10):
        out.append(Scene(f"stack{n}", (cube,) * n, 1e-3, stack_duration))
        out.append(Scene(f"stack{n}-offset", tuple(taper[:n]), 1e-3, stack_duration))
    return out


@dataclass
class Run:
    """What one engine did on one scene."""

    engine: str
    steps: int = 0
    seconds: float = 0.0
    step_times: list[float] = field(default_factory=list)
    positions: list[np.ndarray] = field(default_factory=list)
    rotations: list[np.ndarray] = field(default_factory=list)
    error: str | None = None
    note: str = ""

    @property
    def rate(self) -> float:
        return self.steps / self.seconds if self.seconds > 0 else float("nan")

    @property
    def median_rate(self) -> float:
        """Steps per second of the median step (robust to a loaded machine)."""
        return 1.0 / float(np.median(self.step_times)) if self.step_times else self.rate


def corners(size: tuple[float, float, float]) -> np.ndarray:
    half = 0.5 * np.asarray(size)
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return signs * half


def penetrations(scene: Scene, p: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Per sample: the largest penetration (m) of a box into the floor or the box below.

    ``p`` has shape (samples, boxes, 3), ``r`` (samples, boxes, 3, 3) body-to-world.
    A vertex of one box inside the footprint of its neighbour (with a margin of
    1e-6 of the box size) counts by its depth below that box's top (or above its
    bottom) face.
    """
    world = [
        p[:, i, None, :] + corners(s) @ r[:, i].transpose(0, 2, 1)
        for i, s in enumerate(scene.sizes)
    ]
    deepest = np.maximum(0.0, -np.min(world[0][:, :, 2], axis=1))
    for i in range(1, len(scene.sizes)):
        for lower, upper, sign in ((i - 1, i, 1.0), (i, i - 1, -1.0)):
            # vertices of `upper` in the frame of `lower` (sign 1: below lower's top face)
            local = np.einsum("skj,sjm->skm", world[upper] - p[:, lower, None, :], r[:, lower])
            half = 0.5 * np.asarray(scene.sizes[lower])
            margin = 1e-6 * max(half)
            inside = np.all(np.abs(local[:, :, :2]) <= half[:2] + margin, axis=2)
            inside &= np.abs(local[:, :, 2]) <= half[2] + margin
            depth = np.where(inside, half[2] - sign * local[:, :, 2], 0.0)
            deepest = np.maximum(deepest, np.max(np.clip(depth, 0.0, None), axis=1))
    return deepest


def tilt(r0: np.ndarray, r: np.ndarray) -> float:
    """Largest rotation angle (rad) of any box from its start, over the samples."""
    rel = np.einsum("bji,sbjk->sbik", r0, r)
    cos = np.clip((np.trace(rel, axis1=2, axis2=3) - 1.0) / 2.0, -1.0, 1.0)
    return float(np.max(np.arccos(cos)))


# -- engines --------------------------------------------------------------------------
def mechmanip_simulator(scene: Scene, edges: int | None = None) -> Simulator:
    from mechmanip import RigidBody
    from mechmanip.lcp.dynamics import HalfSpace, Simulator

    bodies = [RigidBody.box(list(s), mass=MASS, mu=MU) for s in scene.sizes]
    floor = HalfSpace([0.0, 0.0, 1.0], 0.0, mu=MU)
    extra = {} if edges is None else {"edges": edges}
    sim = Simulator(bodies, [floor], h=scene.h, gravity=[0.0, 0.0, -GRAVITY], **extra)
    for i, z in enumerate(scene.heights):
        v = [scene.slide if i == 0 else 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        sim.place(i, [0.0, 0.0, float(z), 0.0, 0.0, 0.0], v)
    return sim


def run_mechmanip(scene: Scene, budget: float, edges: int | None = None) -> Run:
    warm = mechmanip_simulator(scene, edges)  # compiles the kernels for this scene's shapes
    try:
        warm.step()
        warm.step()
    except Exception:
        pass  # the timed run reports it
    sim = mechmanip_simulator(scene, edges)
    run = Run("mechmanip", positions=[sim.position.copy()], rotations=[sim.rotation.copy()])
    solvers: Counter[str] = Counter()
    steps = round(scene.duration / scene.h)
    clock = time.perf_counter
    started = clock()
    for _ in range(steps):
        t = clock()
        try:
            result = sim.step()
        except Exception as exc:
            run.seconds += clock() - t
            run.error = f"{type(exc).__name__} at t = {sim.time:.3f} s: {str(exc)[:160]}"
            break
        run.step_times.append(clock() - t)
        run.seconds += run.step_times[-1]
        run.steps += 1
        solvers[result.stats.solver] += 1
        if result.stats.attempts:
            solvers["(with retries)"] += 1
        run.positions.append(sim.position.copy())
        run.rotations.append(sim.rotation.copy())
        if clock() - started > budget:
            run.note = f"budget {budget:.0f} s reached"
            break
    run.note = "; ".join(
        x for x in (run.note, ", ".join(f"{k}: {v}" for k, v in solvers.most_common())) if x
    )
    return run


def mujoco_xml(scene: Scene) -> str:
    friction = f'friction="{MU} 0.005 0.0001"'
    bodies = "".join(
        f'<body pos="0 0 {float(z)!r}"><freejoint/>'
        f'<geom type="box" size="{s[0] / 2:.17g} {s[1] / 2:.17g} {s[2] / 2:.17g}" mass="{MASS}" '
        f"{friction}/></body>"
        for s, z in zip(scene.sizes, scene.heights, strict=True)
    )
    return (
        f'<mujoco><option timestep="{scene.h!r}" gravity="0 0 {-GRAVITY}" cone="pyramidal"/>'
        f'<worldbody><geom type="plane" size="0 0 1" {friction}/>{bodies}</worldbody></mujoco>'
    )


def run_mujoco(scene: Scene, steps: int) -> Run | str:
    try:
        import mujoco
    except ImportError:
        return "skipped: MuJoCo is not installed (pip install -e '.[bench]')"
    model = mujoco.MjModel.from_xml_string(mujoco_xml(scene))

    def fresh() -> object:
        data = mujoco.MjData(model)
        data.qvel[0] = scene.slide
        mujoco.mj_forward(model, data)
        return data

    data = fresh()
    run = Run("mujoco", positions=[data.xpos[1:].copy()])
    run.rotations = [data.xmat[1:].reshape(-1, 3, 3).copy()]
    for _ in range(steps):  # the poses after every step, for the physical comparison
        mujoco.mj_step(model, data)
        run.positions.append(data.xpos[1:].copy())
        run.rotations.append(data.xmat[1:].reshape(-1, 3, 3).copy())
    best = float("inf")
    for _ in range(3):  # the timing: a fresh state, the same steps in one call
        data = fresh()
        t = time.perf_counter()
        mujoco.mj_step(model, data, nstep=max(steps, 1))
        best = min(best, time.perf_counter() - t)
    run.steps, run.seconds = steps, best
    run.note = f"mujoco {mujoco.__version__}, {data.ncon} contacts at the end"
    return run


# -- physical comparison --------------------------------------------------------------
@dataclass
class Physics:
    final: np.ndarray  # final centre heights
    sink: float  # largest |final height - resting height|
    penetration: float
    drift: float  # largest horizontal displacement of a centre from its start
    turn: float  # largest rotation from the start (rad)
    slide: float  # x travelled by body 0


def physics(scene: Scene, run: Run) -> Physics:
    p, r = np.array(run.positions), np.array(run.rotations)
    return Physics(
        p[-1, :, 2],
        float(np.max(np.abs(p[-1, :, 2] - scene.heights))),
        float(np.max(penetrations(scene, p, r))) + 0.0,  # no -0.0
        float(np.max(np.linalg.norm(p[:, :, :2] - p[0, None, :, :2], axis=2))),
        tilt(r[0], r),
        float(p[-1, 0, 0] - p[0, 0, 0]),
    )


def checks(scene: Scene, run: Run, ph: Physics) -> list[str]:
    """Failed agreement checks of one engine on one scene (empty when it agrees)."""
    label = f"{scene.name} h={scene.h:g} {run.engine}"
    if run.error:
        return [f"{label}: raised {run.error}"]
    size = min(s[2] for s in scene.sizes)
    bound = REST_RTOL * size
    failed = []
    if scene.slide:
        # closed form, plus one step of travel for the time discretisation
        expected = scene.slide**2 / (2.0 * MU * GRAVITY)
        stop_time = scene.slide / (MU * GRAVITY)
        if run.steps * scene.h > stop_time:
            slack = SLIDE_RTOL * expected + scene.slide * scene.h
            if abs(ph.slide - expected) > slack:
                failed.append(f"{label}: slid {ph.slide:.5f} m, closed form {expected:.5f} m")
    elif ph.drift > bound:
        failed.append(f"{label}: drifted {ph.drift:.2e} m > {bound:.1e} m")
    if ph.sink > bound:
        failed.append(f"{label}: a centre is {ph.sink:.2e} m from its resting height")
    deepest = PENETRATION_RTOL * size
    if ph.penetration > deepest:
        failed.append(f"{label}: penetration {ph.penetration:.2e} m > {deepest:.1e} m")
    if ph.turn > REST_RTOL:
        failed.append(f"{label}: a box turned {ph.turn:.3f} rad")
    return failed


# -- the LCP of n = 10 against Siconos ------------------------------------------------
def lcp_problems(kind: str, count: int, n: int = 10) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(0 if kind == "random PD" else 1)
    ms, qs = [], []
    for _ in range(count):
        if kind == "random PD":
            a = rng.normal(size=(n, n))
            m, q = a @ a.T / n + np.eye(n), rng.normal(size=n)
        else:
            m = delassus(rng, n // 5)
            z0, w0 = rng.uniform(0.0, 1.0, n), rng.uniform(0.0, 1.0, n)
            active = rng.random(n) < 0.5
            z0[~active], w0[active] = 0.0, 0.0
            q = w0 - m @ z0
        ms.append(m)
        qs.append(q)
    return np.array(ms), np.array(qs)


def delassus(rng: np.random.Generator, contacts: int) -> np.ndarray:
    """``J M^-1 J^T`` of a 0.2 x 0.2 x 0.1 m box on ``contacts`` bottom corners, 4-edge pyramids."""
    size = np.array([0.2, 0.2, 0.1])
    inertia = (
        MASS
        / 12.0
        * np.diag(
            [size[1] ** 2 + size[2] ** 2, size[0] ** 2 + size[2] ** 2, size[0] ** 2 + size[1] ** 2]
        )
    )
    tip = rng.normal(size=3) * 0.05
    angle = float(np.linalg.norm(tip))
    k = np.array([[0.0, -tip[2], tip[1]], [tip[2], 0.0, -tip[0]], [-tip[1], tip[0], 0.0]]) / angle
    rot = np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * k @ k
    minv = np.zeros((6, 6))
    minv[:3, :3] = np.eye(3) / MASS
    minv[3:, 3:] = rot @ np.linalg.inv(inertia) @ rot.T
    rows = []
    bottom = corners(tuple(size))[::2]  # the four z = -h/2 corners
    for c in bottom[:contacts]:
        arm = rot @ c
        for d in ([0, 0, 1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]):
            d = np.asarray(d, float)
            rows.append(np.concatenate((d, np.cross(arm, d))))  # (force; moment) rows
    j = np.array(rows)
    return j @ minv @ j.T


def best_time(fn: Callable[[], object], repeat: int) -> float:
    fn()
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - t) / repeat)
    return best


_SICONOS_SCRIPT = r"""
import json, sys, time
import numpy as np
import siconos.numerics as sn
data = np.load(sys.argv[1])
repeat = int(sys.argv[2])
out = []
for m, q in zip(data["m"], data["q"]):
    m, q = np.ascontiguousarray(m), np.ascontiguousarray(q)
    n = q.shape[0]
    problem, options = sn.LCP(m, q), sn.SolverOptions(sn.SICONOS_LCP_LEMKE)
    z, w = np.zeros(n), np.zeros(n)
    def solve():
        return sn.linearComplementarity_driver(problem, z, w, options)
    def build_and_solve():
        zz, ww = np.zeros(n), np.zeros(n)
        return sn.linearComplementarity_driver(
            sn.LCP(m, q), zz, ww, sn.SolverOptions(sn.SICONOS_LCP_LEMKE))
    times = []
    for fn in (solve, build_and_solve):
        fn(); best = 1e9
        for _ in range(3):
            t = time.perf_counter()
            for _ in range(repeat):
                fn()
            best = min(best, (time.perf_counter() - t) / repeat)
        times.append(best)
    z, w = np.zeros(n), np.zeros(n)
    info = solve()
    out.append({"solve": times[0], "build": times[1], "info": int(info), "z": z.tolist()})
import siconos
print(json.dumps({"version": str(getattr(siconos, "version", "?")), "runs": out}))
"""


def siconos_lemke(m: np.ndarray, q: np.ndarray, repeat: int) -> dict | str:
    """Siconos's Lemke on each problem, in the system Python; or why it was skipped."""
    if shutil.which(SICONOS_PYTHON) is None:
        return f"skipped: Siconos needs {SICONOS_PYTHON} (apt install python3-siconos)"
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "lcp.npz"
        np.savez(path, m=m, q=q)
        env = {k: v for k, v in os.environ.items() if not k.startswith(("VIRTUAL_ENV", "PYTHON"))}
        try:
            done = subprocess.run(
                [SICONOS_PYTHON, "-c", _SICONOS_SCRIPT, str(path), str(repeat)],
                capture_output=True,
                text=True,
                timeout=600,
                env=env,
                cwd=tmp,
            )
        except (OSError, subprocess.SubprocessError) as exc:
            return f"skipped: Siconos could not run ({type(exc).__name__}: {exc})"
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return f"skipped: Siconos failed in {SICONOS_PYTHON} ({last}; apt install python3-siconos)"
    return dict(json.loads(done.stdout.strip().splitlines()[-1]))


def residual(m: np.ndarray, q: np.ndarray, z: np.ndarray) -> float:
    """Scale-free ``||min(z, Mz + q)|| / (|M| |z| + |q|)``."""
    w = m @ z + q
    scale = np.linalg.norm(m, 2) * np.linalg.norm(z) + np.linalg.norm(q)
    return float(np.linalg.norm(np.minimum(z, w)) / max(scale, np.finfo(float).tiny))


def lcp_rows(count: int, repeat: int, failed: list[str]) -> list[tuple]:
    from mechmanip import POSITIVE
    from mechmanip.lcp import lemke

    rows = []
    for kind in ("random PD", "contact PSD"):
        ms, qs = lcp_problems(kind, count)
        mine, res, zs = [], [], []
        for i, (m, q) in enumerate(zip(ms, qs, strict=True)):
            try:
                r = lemke(m, q)
            except Exception as exc:
                failed.append(
                    f"LCP {kind} #{i}: mechmanip lemke raised {type(exc).__name__}: {exc}"
                )
                continue
            if r.status not in POSITIVE:
                failed.append(f"LCP {kind} #{i}: mechmanip lemke answered {r.status}")
            zs.append(np.asarray(r.z))
            res.append(residual(m, q, np.asarray(r.z)))
            mine.append(best_time(lambda m=m, q=q: lemke(m, q), repeat))
        if len(mine) < len(qs):
            print(f"\nLCP {kind}: mechmanip lemke raised, not timed")
            continue
        peer = siconos_lemke(ms, qs, repeat)
        print(f"\nLCP n = {qs.shape[1]}, {kind}, {count} problems:")
        print(
            f"  mechmanip lemke  {np.median(mine) * 1e6:9.1f} us/solve (median), "
            f"scale-free residual <= {max(res):.1e}"
        )
        if isinstance(peer, str):
            print(f"  {peer}")
            rows.append((kind, qs.shape[1], np.median(mine), None, None))
            continue
        solve = [x["solve"] for x in peer["runs"]]
        build = [x["build"] for x in peer["runs"]]
        for i, x in enumerate(peer["runs"]):
            z = np.array(x["z"])
            # w = Mz + q is the same at every solution of a symmetric PSD LCP
            gap = np.linalg.norm(ms[i] @ (z - zs[i]))
            scale = np.linalg.norm(ms[i], 2) * np.linalg.norm(z) + np.linalg.norm(qs[i])
            if x["info"] != 0 or gap > 1e-6 * scale:
                failed.append(
                    f"LCP {kind} #{i}: Siconos info {x['info']}, |w_siconos - w_mechmanip| "
                    f"{gap:.1e} (scale {scale:.1e}), "
                    f"Siconos residual {residual(ms[i], qs[i], z):.1e}"
                )
        print(
            f"  siconos lemke    {np.median(solve) * 1e6:9.1f} us/solve (problem built once), "
            f"{np.median(build) * 1e6:.1f} us building it each call (siconos {peer['version']})"
        )
        rows.append((kind, qs.shape[1], np.median(mine), np.median(solve), np.median(build)))
    return rows


# -- main -----------------------------------------------------------------------------
def snapshot(rev: str, root: Path) -> tuple[str, Path]:
    """Commit ``rev`` of the repository at ``root`` laid out as an importable ``mechmanip``.

    The folders are mapped to packages as pyproject's ``package-dir`` says, so that a
    commit can be timed while the working tree is being edited.
    """
    import tarfile
    import tomllib

    sha = subprocess.run(
        ["git", "-C", str(root), "rev-parse", "--verify", f"{rev}^{{commit}}"],
        capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    base = Path(tempfile.gettempdir()) / f"mechmanip-bench-{sha[:12]}"
    site = base / "site"
    if not (site / "mechmanip" / "__init__.py").exists():
        src = base / "src"
        src.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(
            ["git", "-C", str(root), "archive", "--format=tar", sha],
            capture_output=True, check=True,
        ).stdout  # fmt: skip
        with tarfile.open(fileobj=__import__("io").BytesIO(archive)) as tar:
            tar.extractall(src, filter="data")
        dirs = tomllib.loads((src / "pyproject.toml").read_text())["tool"]["setuptools"]
        for package, folder in sorted(dirs["package-dir"].items(), key=lambda kv: kv[0].count(".")):
            dest = site.joinpath(*package.split("."))
            if dest.exists() and package != "mechmanip":
                shutil.rmtree(dest)
            shutil.copytree(src / folder, dest, dirs_exist_ok=True)
    return sha, site


def provenance() -> str:
    """Which mechmanip is being timed: the snapshot's commit, or the working tree's state."""
    import mechmanip

    if os.environ.get("MECHMANIP_BENCH_COMMIT"):
        where = Path(mechmanip.__file__).parent
        return f"mechmanip at commit {os.environ['MECHMANIP_BENCH_COMMIT']} (snapshot in {where})"
    root = Path(__file__).resolve().parents[1]
    git = ["git", "-C", str(root)]
    try:
        sha = subprocess.run([*git, "rev-parse", "HEAD"], capture_output=True, text=True)
        dirty = subprocess.run(
            [*git, "status", "--porcelain", "--", *PACKAGE_FOLDERS], capture_output=True, text=True
        )
    except OSError:
        return f"mechmanip from {Path(mechmanip.__file__).parent}"
    changed = len(dirty.stdout.splitlines())
    state = f" + uncommitted changes in {changed} package files" if changed else ""
    return f"mechmanip from the working tree at commit {sha.stdout.strip()}{state}"


def speed_ratio(r: float) -> str:
    """``1/N`` for a slower mechmanip, ``N`` for a faster one."""
    if not math.isfinite(r) or r <= 0:
        return "-"
    if r >= 1:
        return f"{r:.1f}"
    return f"1/{1 / r:.1f}" if r > 0.1 else f"1/{1 / r:,.0f}"


def fmt_rate(x: float | None) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:,.0f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=1.0, help="simulated s, one box")
    parser.add_argument("--stack-duration", type=float, default=1.0, help="simulated s, stacks")
    parser.add_argument("--budget", type=float, default=90.0, help="wall s per mechmanip run")
    parser.add_argument("--lcp-count", type=int, default=5, help="LCPs of each kind")
    parser.add_argument("--lcp-repeat", type=int, default=200, help="solves per timing")
    parser.add_argument("--edges", type=int, default=None, help="mechmanip pyramid edges")
    parser.add_argument("--only", nargs="*", default=None, help="scene names to run")
    parser.add_argument(
        "--at", default=None, metavar="REV", help="time this git commit (a clean snapshot)"
    )
    args = parser.parse_args()
    if args.at:
        root = Path(__file__).resolve().parents[1]
        sha, site = snapshot(args.at, root)
        env = dict(os.environ, PYTHONPATH=str(site), MECHMANIP_BENCH_COMMIT=sha)
        argv = sys.argv[1:]
        at = argv.index("--at") if "--at" in argv else None
        rest = (
            argv[:at] + argv[at + 2 :]
            if at is not None
            else [a for a in argv if not a.startswith("--at=")]
        )
        return subprocess.run([sys.executable, __file__, *rest], env=env, cwd=site).returncode
    print(provenance())

    failed: list[str] = []
    speed_rows, phys_rows = [], []
    for scene in scenes(args.duration, args.stack_duration):
        if args.only and scene.name not in args.only:
            continue
        print(
            f"\n{scene.name}: {len(scene.sizes)} box(es), h = {scene.h:g}, {scene.duration:g} s",
            flush=True,
        )
        mine = run_mechmanip(scene, args.budget, args.edges)
        runs: list[Run] = [mine]
        # the same steps as mechmanip, or the whole scene when mechmanip raised
        peer = run_mujoco(scene, round(scene.duration / scene.h) if mine.error else mine.steps)
        if isinstance(peer, str):
            print(f"  {peer}")
        else:
            runs.append(peer)
        for run in runs:
            ph = physics(scene, run)
            bad = checks(scene, run, ph)
            failed += bad
            status = "ERROR" if run.error else ("ok" if not bad else "DISAGREES")
            print(
                f"  {run.engine:9s} {run.steps:6d} steps {fmt_rate(run.rate):>10s} steps/s  "
                f"top z {ph.final[-1]:.6f} (rest {scene.heights[-1]:.6f})  "
                f"penetration {ph.penetration:.2e}  drift {ph.drift:.2e}  "
                f"slide {ph.slide:.5f}  {status}"
            )
            if run.error:
                print(f"            {run.error}")
            if run.note:
                print(f"            {run.note}")
            phys_rows.append((scene, run, ph, status))
        mj = runs[1].rate if len(runs) > 1 else None
        speed_rows.append((scene, mine, mj))

    lcp = lcp_rows(args.lcp_count, args.lcp_repeat, failed)

    print("\n## Summary (speed ratio = mechmanip's rate / the peer's; 1/40 = 40 times slower)\n")
    print(
        "| scene | h | steps | mechmanip steps/s (median step) | MuJoCo steps/s "
        "| mechmanip / MuJoCo | target steps/s | met |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for scene, mine, mj in speed_rows:
        ratio = "-" if mj is None or not mine.steps else speed_ratio(mine.rate / mj)
        target = TARGETS[scene.kind]
        met = "raised" if mine.error else ("yes" if mine.rate >= target else "no")
        print(
            f"| {scene.name} | {scene.h:g} | {mine.steps} | {fmt_rate(mine.rate)} "
            f"({fmt_rate(mine.median_rate)}) | {fmt_rate(mj)} | {ratio} | {target:,.0f} | {met} |"
        )
    print(
        "\n| scene | h | engine | final top z - rest (m) | max penetration (m) "
        "| horizontal drift (m) | tilt (rad) | status |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for scene, run, ph, status in phys_rows:
        print(
            f"| {scene.name} | {scene.h:g} | {run.engine} "
            f"| {ph.final[-1] - scene.heights[-1]:+.2e} "
            f"| {ph.penetration:.2e} | {ph.drift:.2e} | {ph.turn:.1e} | {status} |"
        )
    print(
        "\n| LCP (n = 10) | mechmanip us | Siconos us (built once) | Siconos us (built each "
        "call) | mechmanip / Siconos | target | met |"
    )
    print("|---|---|---|---|---|---|---|")
    for kind, _n, mine_t, solve_t, build_t in lcp:
        if solve_t is None:
            print(
                f"| {kind} | {mine_t * 1e6:.1f} | skipped | skipped | - | <= {LCP_TARGET:g}x | - |"
            )
            continue
        ratio = mine_t / solve_t
        met = "yes" if ratio <= LCP_TARGET else "no"
        print(
            f"| {kind} | {mine_t * 1e6:.1f} | {solve_t * 1e6:.1f} | {build_t * 1e6:.1f} "
            f"| {ratio:.1f}x slower | <= {LCP_TARGET:g}x | {met} |"
        )
    resting = [
        (scene, ph)
        for scene, run, ph, status in phys_rows
        if run.engine == "mechmanip" and scene.kind.startswith("stack") and not run.error
    ]
    for scene, ph in resting:
        verdict = (
            "within" if ph.penetration < ISSUE_PENETRATION and ph.drift < ISSUE_DRIFT else "outside"
        )
        print(
            f"\nmechmanip {scene.name}: penetration {ph.penetration:.1e} m, "
            f"drift {ph.drift:.1e} m, "
            f"{verdict} the issue's bounds ({ISSUE_PENETRATION:g} m, {ISSUE_DRIFT:g} m)"
        )
    if failed:
        print("\nFAILED checks:")
        for line in failed:
            print(f"  {line}")
        return 1
    print("\nall physical and LCP agreement checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
