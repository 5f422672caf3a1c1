"""The ``simulate`` command: time-step a scene's bodies, write the trajectory atomically, plot it.

The scene's :class:`mechmanip.RigidBody` values go to the simulator
(:meth:`mechmanip.app.scene_model.Scene.simulator`); each step's state is one
row (time, each body's pose of its file frame and the velocity of its centre
of mass, energy, penetration). The trajectory is written to ``--output``
(``.csv`` or ``.json``) through a temporary file in the same folder renamed
into place only when complete, so an interrupted or failed run leaves no
partial file; ``--plot`` saves :func:`mechmanip.app.trajectory_plot.plot_trajectory`
the same way. The summary (``--json``) counts the steps answered by each
contact solver (``"solvers"``, from each step's ``stats.solver``) and those
whose solver flagged reduced accuracy (``"inaccurate_steps"``).

Examples
--------
>>> import json, pathlib, tempfile, contextlib, io
>>> from mechmanip.app.cli import build_parser
>>> drop = ('[[bodies]]\\nname = "disc"\\nshape = "disc"\\nradius = 0.5\\nmass = 1.0\\n'
...         '[[fixed]]\\nnormal = [0.0, 1.0]\\n[[initial]]\\nbody = "disc"\\n'
...         'pose = [0.0, 0.5, 0.0]\\n[simulation]\\nh = 0.01\\nduration = 0.05\\n'
...         'gravity = [0.0, -9.81]\\n')
>>> out = io.StringIO()
>>> with tempfile.TemporaryDirectory() as d, contextlib.redirect_stdout(out):
...     f = pathlib.Path(d) / "drop.toml"
...     _ = f.write_text(drop)
...     args = build_parser().parse_args(["simulate", str(f), "--json", "-o", f"{d}/t.csv"])
...     code = simulate_command(args)
...     rows = pathlib.Path(d, "t.csv").read_text().splitlines()
>>> summary = json.loads(out.getvalue())
>>> code, summary["steps"], len(rows), summary["final"]["disc"]["pose"]
(0, 5, 7, [0.0, 0.5, 0.0])
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from mechmanip.app.cli_common import EXIT_OK, emit_json, floats, scene_header, vector_text
from mechmanip.errors import ValidationError

if TYPE_CHECKING:  # pragma: no cover
    from mechmanip.app.scene_model import Scene

__all__ = ["PROGRESS_MIN_STEPS", "simulate_command"]

#: Runs with fewer steps than this show no progress bar.
PROGRESS_MIN_STEPS = 200

FloatRow = list[float]


def _atomic_write(path: Path, write: Callable[[IO[Any]], None], *, binary: bool = False) -> None:
    """Write ``path`` through a temporary file in the same folder and ``os.replace``.

    The temporary file is removed on any error or interruption, so ``path`` is
    either untouched or complete.
    """
    folder = path.parent if str(path.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=folder)
    try:
        handle: IO[Any] = (
            os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", encoding="utf-8", newline="")
        )
        with handle as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file private (0600); give it the permissions of a new file
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _check_output(path: str, suffixes: Sequence[str], option: str, scene_file: str) -> Path:
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise ValidationError(f"{option} {path}: expected a file ending in {' or '.join(suffixes)}")
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise ValidationError(f"{option} {path}: expected an existing folder, {folder} is not one")
    if p.exists() and p.resolve() == Path(scene_file).resolve():
        raise ValidationError(f"{option} {path}: refusing to overwrite the scene file")
    if p.is_dir():
        raise ValidationError(f"{option} {path}: expected a file name, got a folder")
    return p


def _columns(scene: Scene) -> list[str]:
    names = (
        ["x", "y", "theta", "vx", "vy", "omega"]
        if scene.dim == 2
        else ["x", "y", "z"]
        + [f"r{i}{j}" for i in range(1, 4) for j in range(1, 4)]
        + ["vx", "vy", "vz", "wx", "wy", "wz"]
    )
    return (
        ["t"] + [f"{b.name}.{c}" for b in scene.bodies for c in names] + ["energy", "penetration"]
    )


def simulate_command(args: argparse.Namespace) -> int:
    """``mechmanip simulate FILE``: run the scene's simulation, print a summary, write files.

    Returns the exit status (0); bad options or scene files raise
    :class:`~mechmanip.errors.ValidationError` (exit status 2 in
    :func:`mechmanip.app.cli.main`). See the module docstring for an example.

    Examples
    --------
    >>> from mechmanip.app.cli import build_parser
    >>> simulate_command(build_parser().parse_args(["simulate", "no-such-scene.toml"]))
    ... # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    mechmanip.app.scene_model.SceneError: no-such-scene.toml: cannot read the file: ...
    """
    from mechmanip.app.scene_reader import load_scene

    scene = load_scene(args.file)
    output = None if args.output is None else _check_output(
        args.output, (".csv", ".json"), "--output", args.file
    )  # fmt: skip
    plot = None if args.plot is None else _check_output(args.plot, (".png",), "--plot", args.file)
    if not scene.bodies:
        raise ValidationError(f"{scene.source}: bodies: expected at least one [[bodies]] entry")
    settings = scene.simulation
    duration = settings.duration if args.duration is None else args.duration
    if duration < 0:
        raise ValidationError(f"--duration: expected a number >= 0, got {duration:g}")
    from mechmanip.app.scene_reader import MAX_STEPS

    if duration / settings.h > MAX_STEPS:
        raise ValidationError(
            f"--duration: expected at most {MAX_STEPS} steps of h = {settings.h:g}, "
            f"got {duration / settings.h:.3g}"
        )
    steps = round(duration / settings.h)
    sim = scene.simulator()
    from tqdm import tqdm

    nb = len(scene.bodies)
    centres = [np.asarray(b.com, dtype=np.float64) for b in scene.bodies]

    def state() -> FloatRow:
        row = [sim.time]
        for i in range(nb):
            if scene.dim == 2:
                c, s = math.cos(sim.angle[i]), math.sin(sim.angle[i])
                cx, cy = centres[i]  # the file frame's origin is reported
                origin = sim.position[i] - np.array([c * cx - s * cy, s * cx + c * cy])
                row.extend([*origin, sim.angle[i]])
            else:
                row.extend([*sim.position[i], *sim.rotation[i].ravel()])
            row.extend(sim.velocity[i])
        gaps = sim.gaps() if sim.halfspaces else np.zeros(1)
        row.extend([sim.energy(), max(0.0, -float(np.min(gaps)))])
        return [float(x) for x in row]

    start = time.perf_counter()
    rows = [state()]
    modes = [""]  # per step, the contact modes of its active contacts (s, f, l, r)
    solvers: dict[str, int] = {}  # steps answered by each contact solver (stats.solver)
    inaccurate = 0  # steps whose solver flagged its answer as reduced-accuracy
    bar = tqdm(
        total=steps,
        unit="step",
        file=sys.stderr,
        desc="simulate",
        disable=False
        if args.progress
        else (True if args.no_progress or steps < PROGRESS_MIN_STEPS else None),
        leave=False,
    )
    with bar:
        for _ in range(steps):
            step = sim.step()
            modes.append(step.modes)
            solvers[step.stats.solver] = solvers.get(step.stats.solver, 0) + 1
            inaccurate += bool(step.stats.inaccurate)
            rows.append(state())
            bar.update(1)
    seconds = time.perf_counter() - start
    columns = _columns(scene)
    data = np.array(rows)
    if output is not None:
        if output.suffix.lower() == ".csv":
            _atomic_write(output, lambda f: _write_csv(f, columns, rows))
        else:
            _atomic_write(output, lambda f: _write_json(f, scene, columns, data, modes))
    if plot is not None:
        from mechmanip.app.trajectory_plot import plot_trajectory

        figure = plot_trajectory(scene, data)
        _atomic_write(plot, lambda f: figure.savefig(f, format="png", dpi=100), binary=True)
    final = data[-1]
    per = (len(columns) - 3) // nb
    bodies = {
        b.name: {
            "pose": floats(final[1 + i * per : 1 + i * per + _pose_n(scene)]),
            "velocity": floats(final[1 + i * per + _pose_n(scene) : 1 + (i + 1) * per]),
        }
        for i, b in enumerate(scene.bodies)
    }
    summary = {
        "file": scene.source,
        "name": scene.info.name,
        "steps": steps,
        "h": settings.h,
        "duration": round(steps * settings.h, 12),
        "method": settings.method,
        "seconds": round(seconds, 3),
        "final": bodies,
        "energy": {"initial": float(data[0, -2]), "final": float(data[-1, -2])},
        "max_penetration": float(data[:, -1].max()),
        "solvers": dict(sorted(solvers.items())),
        "inaccurate_steps": inaccurate,
        "output": None if output is None else str(output),
        "plot": None if plot is None else str(plot),
    }
    if args.json:
        emit_json(summary)
    else:
        print(scene_header(scene))
        print(
            f"  {steps} steps of h = {settings.h:g} s ({settings.method}) in {seconds:.2f} s; "
            f"max penetration {summary['max_penetration']:.3g}"
        )
        for name, b in bodies.items():
            pose, velocity = vector_text(b["pose"]), vector_text(b["velocity"])
            print(f"  {name}: final pose {pose}, velocity {velocity}")
        print(f"  energy {data[0, -2]:.6g} -> {data[-1, -2]:.6g}")
        if output is not None:
            print(f"  trajectory written to {output}")
        if plot is not None:
            print(f"  plot written to {plot}")
    return EXIT_OK


def _write_csv(f: IO[Any], columns: list[str], rows: list[FloatRow]) -> None:
    """The trajectory as CSV: a header, then one row per step (floats in full precision)."""
    f.write(",".join(columns) + "\n")
    for row in rows:
        f.write(",".join(repr(x) for x in row) + "\n")


def _write_json(f: IO[Any], scene: Scene, columns: list[str], data: Any, modes: list[str]) -> None:
    """The trajectory as one JSON document: per-body poses and velocities, energy, modes."""
    nb = len(scene.bodies)
    per, npose = (len(columns) - 3) // nb, _pose_n(scene)
    doc = {
        "file": scene.source,
        "name": scene.info.name,
        "dim": scene.dim,
        "h": scene.simulation.h,
        "method": scene.simulation.method,
        "columns": columns,
        "times": data[:, 0].tolist(),
        "bodies": {
            b.name: {
                "pose": data[:, 1 + i * per : 1 + i * per + npose].tolist(),
                "velocity": data[:, 1 + i * per + npose : 1 + (i + 1) * per].tolist(),
            }
            for i, b in enumerate(scene.bodies)
        },
        "energy": data[:, -2].tolist(),
        "penetration": data[:, -1].tolist(),
        "modes": modes,
    }
    json.dump(doc, f)
    f.write("\n")


def _pose_n(scene: Scene) -> int:
    return 3 if scene.dim == 2 else 12
