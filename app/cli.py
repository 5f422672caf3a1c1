"""The ``mechmanip`` command line: closure, equilibrium, simulation and derivations from files.

Commands
--------
``mechmanip closure FILE``
    First-order form closure and force closure of the scene's contacts, with
    the certificate (strictly positive multipliers, or an escape twist) and the
    Ferrari-Canny quality.
``mechmanip equilibrium FILE``
    Can the contacts balance the scene's loads? Prints one balancing set of
    contact forces, or a twist that proves they cannot.
``mechmanip simulate FILE``
    Time-steps the scene's bodies (Stewart-Trinkle LCP or Anitescu
    relaxations) and writes the trajectory to CSV or JSON, atomically; can plot.
``mechmanip derive WHAT``
    Symbolic derivations: ``euler`` (Euler's equations), ``lie SYSTEM`` (Lie
    brackets and accessibility of the unicycle, the cart or the car),
    ``impact`` (Routh's sticking and compression lines); text or LaTeX.
``mechmanip tour``
    Runs every implemented book example beside the book's value.

Scene files are described in :mod:`mechmanip.app.scene`. Every command takes
``--json`` (one JSON document on stdout, for scripts) and ``--help``.

Exit codes
----------
0
    Success: the answer was computed and printed, whether it is yes or no.
1
    A check failed: ``--check`` was given and the answer is no (no closure,
    no equilibrium), or a ``tour`` example disagrees with the book.
2
    Bad usage or a bad scene file (a one-line message on stderr).
3
    A solver failed (its answer did not pass the re-check).
4
    An internal error (a bug: please report the message).
130
    Interrupted (Ctrl-C); ``simulate`` leaves no partial output file.
141
    Standard output was closed early (e.g. piped into ``head``).
143
    Terminated (SIGTERM); like Ctrl-C, ``simulate`` leaves no partial output file.

Examples
--------
Euler's equations of a body with principal moments 1, 2, 3 (eq. 8.56):

>>> from mechmanip.app.cli import main
>>> main(["derive", "euler", "--moments", "1", "2", "3"])
Euler's equations in principal axes (Mason 2001, eq. 8.56)
  omega_1' = N_1 - omega_2*omega_3
  omega_2' = N_2/2 + omega_1*omega_3
  omega_3' = N_3/3 - omega_1*omega_2/3
0
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from fractions import Fraction
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from mechmanip import __version__
from mechmanip.errors import MechmanipError, SolverError, ValidationError

if TYPE_CHECKING:  # pragma: no cover
    from mechmanip.app.scene import Scene

__all__ = [
    "EXIT_BROKEN_PIPE",
    "EXIT_CHECK_FAILED",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_SOLVER",
    "EXIT_TERMINATED",
    "EXIT_USAGE",
    "build_parser",
    "main",
]

EXIT_OK = 0
EXIT_CHECK_FAILED = 1
EXIT_USAGE = 2
EXIT_SOLVER = 3
EXIT_INTERNAL = 4
EXIT_INTERRUPTED = 130
EXIT_BROKEN_PIPE = 141
EXIT_TERMINATED = 143

#: Runs with fewer steps than this show no progress bar.
_PROGRESS_MIN_STEPS = 200

_EPILOG = (
    "exit codes: 0 success (yes or no, printed); 1 --check given and the answer is no; "
    "2 bad usage or scene file; 3 solver failure; 4 internal error; 130 interrupted; "
    "141 stdout closed early; 143 terminated (SIGTERM)"
)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> Any:  # argparse declares NoReturn; we exit
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _finite(text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(x) or abs(x) > 1e9:
        raise argparse.ArgumentTypeError(f"expected a finite number below 1e9, got {text!r}")
    return x


def _rational(text: str) -> Fraction:
    try:
        x = Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        raise argparse.ArgumentTypeError(
            f"expected a number such as 2, 0.5 or 1/3, got {text!r}"
        ) from None
    if abs(x) > 10**9 or x.denominator > 10**9:
        raise argparse.ArgumentTypeError(f"expected a number below 1e9, got {text!r}")
    return x


def _add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON document (for scripts)")


def _file_command(sub: Any, name: str, *, help: str, description: str) -> argparse.ArgumentParser:
    """A sub-command that reads one scene FILE and takes the common options."""
    p: argparse.ArgumentParser = sub.add_parser(
        name, help=help, description=description, epilog=_EPILOG
    )
    p.add_argument("file", metavar="FILE", help="scene file (.toml or .json)")
    _add_common(p)
    return p


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``mechmanip`` command.

    Examples
    --------
    >>> build_parser().parse_args(["tour", "--json"]).json
    True
    >>> build_parser().parse_args(["closure", "grasp.toml", "--check"]).check
    True
    """
    parser = _Parser(
        prog="mechmanip",
        description=(
            "Mechanics of robotic manipulation (after M. T. Mason, 2001): "
            "check grasps, balance loads, simulate contact and derive the book's "
            "equations from the command line. The scene-file format (TOML or JSON) is "
            "documented by `python -m pydoc mechmanip.app.scene`; see the examples/ folder."
        ),
        epilog=_EPILOG,
    )
    parser.add_argument("--version", action="version", version=f"mechmanip {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    tour = sub.add_parser(
        "tour",
        help="run every implemented book example and compare with the book",
        description=(
            "Compute each implemented worked example of the book and print it beside the "
            "book's value. Exits 1 if any example disagrees."
        ),
        epilog=_EPILOG,
    )
    _add_common(tour)
    tour.add_argument(
        "--quiet", action="store_true", help="print only disagreements and the summary"
    )

    closure = _file_command(
        sub,
        "closure",
        help="form and force closure of a scene's contacts, with certificate and quality",
        description=(
            "Decide first-order form closure (the contact normals alone, def. 7.3) and "
            "force closure (with each contact's friction, def. 7.1) of the [[contacts]] in "
            "FILE. Closure is proved by strictly positive multipliers k with W k = 0; its "
            "absence by an escape twist on which every contact wrench does non-negative "
            "power. Also prints the Ferrari-Canny quality epsilon (> 0 iff force closure). "
            "Friction model and pyramid edges come from the [analysis] table."
        ),
    )
    closure.add_argument(
        "--check", action="store_true", help="exit 1 when the grasp is not in force closure"
    )
    closure.add_argument(
        "--norm", choices=("L1", "Linf"), default="L1", help="effort norm of the quality measure"
    )
    closure.add_argument(
        "--no-quality", action="store_true", help="skip the Ferrari-Canny quality measure"
    )

    eq = _file_command(
        sub,
        "equilibrium",
        help="can the contacts balance the loads? forces or a proof that they cannot",
        description=(
            "Decide whether the [[contacts]] of FILE can balance the sum of its [[loads]] "
            "(section 6.5). Equilibrium is shown by one set of contact forces inside their "
            "friction cones; its absence by a twist on which every contact does "
            "non-negative power while the load does positive power (Farkas's lemma)."
        ),
    )
    eq.add_argument("--check", action="store_true", help="exit 1 when there is no equilibrium")

    sim = _file_command(
        sub,
        "simulate",
        help="time-step the scene's bodies and write the trajectory (CSV or JSON)",
        description=(
            "Simulate the [[bodies]] of FILE against its [[fixed]] half-spaces with the "
            "[simulation] settings (time step h, duration, gravity, method). The trajectory "
            "(time, each body's pose and velocity, energy, penetration; in JSON also each "
            "step's contact modes) is written to "
            "--output atomically: to a temporary file in the same folder, renamed into place "
            "only when complete, and removed if the run is interrupted or fails. Planar poses "
            "are (x, y, theta) of the file's body frame; velocities are those of the centre "
            "of mass."
        ),
    )
    sim.add_argument(
        "-o", "--output", metavar="PATH", help="trajectory file, .csv or .json (by its suffix)"
    )
    sim.add_argument("--plot", metavar="PNG", help="also save a plot of the trajectory (.png)")
    sim.add_argument(
        "--duration", type=_finite, metavar="SECONDS", help="override simulation.duration"
    )
    progress = sim.add_mutually_exclusive_group()
    progress.add_argument(
        "--no-progress",
        action="store_true",
        help=f"no progress bar (by default one is shown on a terminal's stderr for runs of "
        f"{_PROGRESS_MIN_STEPS} steps or more)",
    )
    progress.add_argument(
        "--progress",
        action="store_true",
        help="show the progress bar even when stderr is no terminal",
    )

    derive = sub.add_parser(
        "derive",
        help="symbolic derivations: Euler's equations, Lie brackets, impact lines",
        description="Derive the book's equations with SymPy and print them as text or LaTeX.",
        epilog=_EPILOG,
    )
    what = derive.add_subparsers(dest="what", metavar="WHAT", parser_class=_Parser)
    euler = what.add_parser(
        "euler",
        help="Euler's equations of a rigid body in principal axes (eq. 8.56)",
        description=(
            "Euler's equations solved for the angular acceleration, in principal axes: "
            "I1 w1' = (I2 - I3) w2 w3 + N1 and cyclically (Mason 2001, eq. 8.56, "
            "8.100-8.102). Moments and torques are symbols unless given as numbers."
        ),
    )
    euler.add_argument(
        "--moments",
        nargs=3,
        type=_rational,
        metavar=("I1", "I2", "I3"),
        help="principal moments of inertia, > 0 (numbers such as 2, 0.5 or 1/3)",
    )
    euler.add_argument(
        "--torque",
        nargs=3,
        type=_rational,
        metavar=("N1", "N2", "N3"),
        help="applied torque in the principal axes",
    )
    lie = what.add_parser(
        "lie",
        help="Lie brackets and accessibility rank of a named system (section 2.5, 4.2)",
        description=(
            "Vector fields, their Lie brackets [f, g] = (dg/dq) f - (df/dq) g up to depth 3, "
            "and the generic accessibility rank of a named system: unicycle (eq. 2.14-2.20), "
            "cart (unsteered, eq. 2.10-2.13) or car (kinematic car, section 4.2). A rank "
            "above the number of fields means the constraints are nonholonomic."
        ),
    )
    lie.add_argument("system", choices=("unicycle", "cart", "car"), metavar="SYSTEM",
                     help="unicycle, cart or car")  # fmt: skip
    impact = what.add_parser(
        "impact",
        help="sticking and compression lines of a planar impact (eq. 9.37-9.38)",
        description=(
            "The impulse-to-velocity matrix K (eq. 9.32-9.36) of a planar body with mass m "
            "and radius of gyration rho hit at r = (rt, rn) from its centre of mass, and "
            "the sticking line ct = 0 and compression line cn = 0 in impulse space "
            "(I_t, I_n), for an initial contact velocity (ct, cn). Symbols unless given."
        ),
    )
    impact.add_argument("--mass", type=_rational, metavar="M", help="body mass, > 0")
    impact.add_argument("--rho", type=_rational, metavar="RHO", help="radius of gyration, > 0")
    impact.add_argument(
        "--point",
        nargs=2,
        type=_rational,
        metavar=("RT", "RN"),
        help="contact point from the centre of mass, tangential and normal components",
    )
    impact.add_argument(
        "--velocity",
        nargs=2,
        type=_rational,
        metavar=("CT", "CN"),
        help="initial contact velocity, tangential and normal (CN < 0: approaching)",
    )
    for p in (euler, lie, impact):
        p.epilog = _EPILOG
        _add_common(p)
        p.add_argument("--latex", action="store_true", help="print LaTeX instead of text")
    return parser


# ----------------------------------------------------------------------------
# helpers
# ----------------------------------------------------------------------------


def _floats(values: Any, digits: int = 12) -> list[float]:
    """Rounded plain floats for printing and JSON (negative zeros cleared)."""
    return [round(float(x), digits) + 0.0 for x in np.asarray(values, dtype=np.float64).ravel()]


def _vec(values: Any) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in _floats(values)) + ")"


def _emit_json(payload: dict[str, Any]) -> None:
    print(json.dumps(payload, indent=2))


def _header(scene: Scene) -> str:
    title = scene.info.name or Path(scene.source).name
    ref = f" [{scene.info.reference}]" if scene.info.reference else ""
    return f"{scene.source}: {title}{ref}"


def _per_contact(values: Any, owner: Any, n: int) -> list[float]:
    out = np.zeros(n)
    np.add.at(out, np.asarray(owner, dtype=np.int64), np.asarray(values, dtype=np.float64))
    return _floats(out)


# ----------------------------------------------------------------------------
# commands
# ----------------------------------------------------------------------------


def _tour(args: argparse.Namespace) -> int:
    from mechmanip.app.tour import run_tour

    results = run_tour()
    failures = [r for r in results if not r.agrees]
    if args.json:
        payload = [
            {
                "name": r.name,
                "reference": r.reference,
                "computed": r.computed,
                "expected": r.expected,
                "agrees": r.agrees,
            }
            for r in results
        ]
        _emit_json({"examples": payload, "failures": len(failures)})
    else:
        for r in results:
            if args.quiet and r.agrees:
                continue
            mark = "ok  " if r.agrees else "FAIL"
            print(f"[{mark}] {r.name} ({r.reference})")
            print(f"         computed: {r.computed}")
            print(f"         book:     {r.expected}")
        if not args.quiet or failures:
            print(f"{len(results) - len(failures)}/{len(results)} book examples agree")
    return EXIT_CHECK_FAILED if failures else EXIT_OK


def _closure_json(r: Any, n: int) -> dict[str, Any]:
    return {
        "holds": r.holds,
        "margin": float(r.margin),
        "rank": int(r.rank),
        "solver": r.solver,
        "multipliers": None if r.multipliers is None else _floats(r.multipliers),
        "multipliers_per_contact": None
        if r.multipliers is None
        else _per_contact(r.multipliers, r.owner, n),
        "owner": [int(i) for i in r.owner],
        # the columns of W, so that scripts can re-check W k = 0 or W^T t >= 0 themselves
        "wrenches": [_floats(w) for w in np.asarray(r.wrenches).T],
        "escape_twist": None if r.escape_twist is None else _floats(r.escape_twist),
    }


def _closure(args: argparse.Namespace) -> int:
    from mechmanip.app.scene import load_scene
    from mechmanip.convex.closure import force_closure, form_closure
    from mechmanip.convex.quality import ferrari_canny

    scene = load_scene(args.file)
    contacts = scene.engine_contacts()
    a = scene.analysis
    n = len(contacts)
    form = form_closure(contacts, torque_scale=a.torque_scale)
    force = force_closure(contacts, friction=a.friction, edges=a.edges, torque_scale=a.torque_scale)
    quality = None
    quality_failure = None  # the closure answers stand even when the quality solve fails
    if not args.no_quality:
        try:
            quality = ferrari_canny(
                contacts, norm=args.norm, edges=a.edges, torque_scale=a.torque_scale
            )
        except SolverError as exc:
            quality_failure = f"solver failure: quality: {exc}"
    twist_names = "(vx, vy, omega)" if scene.dim == 2 else "(omega, v0)"
    # the quality measure always uses friction pyramids for spatial Coulomb contacts
    pyramid = (
        f", friction pyramids of {a.edges} edges"
        if scene.dim == 3 and any(c.mu > 0 for c in scene.contacts)
        else ""
    )
    if args.json:
        payload: dict[str, Any] = {
            "file": scene.source,
            "name": scene.info.name,
            "reference": scene.info.reference,
            "dim": scene.dim,
            "contacts": n,
            "friction": a.friction,
            "form_closure": _closure_json(form, n),
            "force_closure": _closure_json(force, n),
            "quality": None,
        }
        if quality is not None:
            payload["quality"] = {
                "measure": "ferrari-canny",
                "norm": quality.norm,
                "pyramid_edges": a.edges if pyramid else None,
                "epsilon": float(quality.epsilon),
                "status": quality.status.value,
                "worst_direction": _floats(quality.worst_direction),
                "gap": float(quality.gap),
            }
        elif quality_failure is not None:
            payload["quality"] = {"measure": "ferrari-canny", "error": quality_failure}
        _emit_json(payload)
    else:
        kind = "planar" if scene.dim == 2 else "spatial"
        print(_header(scene))
        print(f"  {n} {kind} contacts, friction model: {a.friction}")
        for label, r in (("form closure ", form), ("force closure", force)):
            word = "yes" if r.holds else "no"
            print(f"  {label}: {word} (margin {r.margin:.6g}, rank {r.rank})")
            if r.holds:
                k = _per_contact(r.multipliers, r.owner, n)
                print(f"    certificate: k > 0 with W k = 0, per contact {_vec(k)}")
            else:
                print(f"    certificate: escape twist {twist_names} = {_vec(r.escape_twist)}")
        if quality is not None:
            print(
                f"  quality: Ferrari-Canny epsilon ({quality.norm}{pyramid}) = "
                f"{quality.epsilon:.6g}, "
                f"worst wrench direction {_vec(quality.worst_direction)}"
            )
    if quality_failure is not None:
        _error(quality_failure)
        return EXIT_SOLVER
    return EXIT_CHECK_FAILED if args.check and not force.holds else EXIT_OK


def _equilibrium(args: argparse.Namespace) -> int:
    from mechmanip.app.scene import load_scene
    from mechmanip.convex.static_equilibrium import equilibrium

    scene = load_scene(args.file)
    contacts = scene.engine_contacts()
    load = scene.load_wrench()
    a = scene.analysis
    r = equilibrium(contacts, load, friction=a.friction, edges=a.edges)
    twist_names = "(vx, vy, omega)" if scene.dim == 2 else "(omega, v0)"
    power = None
    if r.twist is not None:
        from mechmanip.screws import power_covector

        power = float(np.dot(load, power_covector(r.twist)))
    if args.json:
        _emit_json(
            {
                "file": scene.source,
                "name": scene.info.name,
                "reference": scene.info.reference,
                "dim": scene.dim,
                "load": _floats(load),
                "holds": r.holds,
                "contact_forces": None
                if r.contact_forces is None
                else [_floats(f) for f in r.contact_forces],
                "contact_wrenches": None
                if r.contact_wrenches is None
                else [_floats(w) for w in r.contact_wrenches],
                "twist": None if r.twist is None else _floats(r.twist),
                "load_power": power,
                "residual": float(r.residual),
                "solver": r.solver,
            }
        )
    else:
        print(_header(scene))
        print(f"  load {_vec(load)} on {len(contacts)} contacts, friction model: {a.friction}")
        if r.holds:
            print("  equilibrium: yes")
            assert r.contact_forces is not None
            for i, f in enumerate(r.contact_forces):
                print(f"    contact {i} force {_vec(f)}")
            print(f"    residual |W k + load| = {r.residual:.2g} (one balancing choice)")
        else:
            print("  equilibrium: no")
            print(
                f"    certificate: twist {twist_names} = {_vec(r.twist)}: every contact does "
                f"non-negative power on it, the load does {power:.6g} > 0"
            )
    return EXIT_CHECK_FAILED if args.check and not r.holds else EXIT_OK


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


def _simulate(args: argparse.Namespace) -> int:
    from mechmanip.app.scene import load_scene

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
    from mechmanip.app.scene import MAX_STEPS

    if duration / settings.h > MAX_STEPS:
        raise ValidationError(
            f"--duration: expected at most {MAX_STEPS} steps of h = {settings.h:g}, "
            f"got {duration / settings.h:.3g}"
        )
    steps = round(duration / settings.h)
    sim = scene.simulator()
    from tqdm import tqdm

    nb = len(scene.bodies)
    centroids = [np.asarray(b.centroid, dtype=np.float64) for b in scene.bodies]

    def state() -> FloatRow:
        row = [sim.time]
        for i in range(nb):
            if scene.dim == 2:
                c, s = math.cos(sim.angle[i]), math.sin(sim.angle[i])
                cx, cy = centroids[i]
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
    bar = tqdm(
        total=steps,
        unit="step",
        file=sys.stderr,
        desc="simulate",
        disable=False
        if args.progress
        else (True if args.no_progress or steps < _PROGRESS_MIN_STEPS else None),
        leave=False,
    )
    with bar:
        for _ in range(steps):
            modes.append(sim.step().modes)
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
        figure = _plot_trajectory(scene, data)
        _atomic_write(plot, lambda f: figure.savefig(f, format="png", dpi=100), binary=True)
    final = data[-1]
    per = (len(columns) - 3) // nb
    bodies = {
        b.name: {
            "pose": _floats(final[1 + i * per : 1 + i * per + _pose_n(scene)]),
            "velocity": _floats(final[1 + i * per + _pose_n(scene) : 1 + (i + 1) * per]),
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
        "output": None if output is None else str(output),
        "plot": None if plot is None else str(plot),
    }
    if args.json:
        _emit_json(summary)
    else:
        print(_header(scene))
        print(
            f"  {steps} steps of h = {settings.h:g} s ({settings.method}) in {seconds:.2f} s; "
            f"max penetration {summary['max_penetration']:.3g}"
        )
        for name, b in bodies.items():
            print(f"  {name}: final pose {_vec(b['pose'])}, velocity {_vec(b['velocity'])}")
        print(f"  energy {data[0, -2]:.6g} -> {data[-1, -2]:.6g}")
        if output is not None:
            print(f"  trajectory written to {output}")
        if plot is not None:
            print(f"  plot written to {plot}")
    return EXIT_OK


FloatRow = list[float]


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


def _plot_trajectory(scene: Scene, data: Any) -> Any:
    """Two panels: each body's path (planar bodies drawn at start and end), and its pose in time.

    The path panel is framed on the bodies (with a margin); each fixed half-space is drawn as
    its boundary line with the solid side shaded.
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=(10, 4))
    path_ax, time_ax = figure.subplots(1, 2)
    per = (data.shape[1] - 3) // len(scene.bodies)
    coords = ("x", "y", "theta") if scene.dim == 2 else ("x", "y", "z")
    drawn = [data[:, 1:3]]
    for i, b in enumerate(scene.bodies):
        x, y = data[:, 1 + i * per], data[:, 2 + i * per]
        (line,) = path_ax.plot(x, y, label=f"{b.name} (frame origin)")
        drawn.append(np.column_stack((x, y)))
        if scene.dim == 2 and b.shape in ("box", "polygon"):
            local = np.asarray(b.points) + np.asarray(b.centroid)
            for row, style in ((data[0], ":"), (data[-1], "-")):
                ox, oy, th = row[1 + i * per : 4 + i * per]
                c, s = math.cos(th), math.sin(th)
                world = local @ np.array([[c, s], [-s, c]]) + [ox, oy]
                closed = np.vstack((world, world[:1]))
                path_ax.plot(closed[:, 0], closed[:, 1], style, color=line.get_color(), lw=1)
                drawn.append(world)
        elif b.radius > 0:
            drawn.append(np.column_stack((x, y)) + b.radius)
            drawn.append(np.column_stack((x, y)) - b.radius)
        for k, name in enumerate(coords):
            time_ax.plot(data[:, 0], data[:, 1 + i * per + k], label=f"{b.name}.{name}")
    points = np.vstack(drawn)
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = 0.25 * max(float(np.max(hi - lo)), 1e-3)
    lo, hi = lo - pad, hi + pad
    box = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    for f in scene.fixed if scene.dim == 2 else ():
        n = np.asarray(f.normal)
        solid = _clip_halfplane(box, -n, -f.offset)  # the solid side, n . x <= offset
        if len(solid) >= 3:
            path_ax.fill(solid[:, 0], solid[:, 1], facecolor="0.88", edgecolor="none", zorder=0)
        t = np.array([-n[1], n[0]])
        foot = n * f.offset
        reach = float(np.abs(box - foot).max()) * 2
        edge = np.vstack((foot - reach * t, foot + reach * t))
        path_ax.plot(edge[:, 0], edge[:, 1], color="0.4", lw=2)
    path_ax.set_xlim(lo[0], hi[0])
    path_ax.set_ylim(lo[1], hi[1])
    path_ax.set_xlabel("x")
    path_ax.set_ylabel("y")
    path_ax.set_aspect("equal", adjustable="box")
    path_ax.set_title("paths (dotted: start, solid: end; grey: fixed)", fontsize="medium")
    path_ax.legend(loc="best", fontsize="small")
    time_ax.set_xlabel("t (s)")
    time_ax.set_ylabel("pose (length, rad)")
    time_ax.set_title(scene.info.name or Path(scene.source).name, fontsize="medium")
    time_ax.legend(loc="best", fontsize="small")
    figure.tight_layout()
    return figure


def _clip_halfplane(polygon: Any, normal: Any, offset: float) -> Any:
    """The part of a convex polygon with ``normal . x >= offset`` (one Sutherland-Hodgman pass)."""
    out = []
    n = len(polygon)
    for k in range(n):
        a, b = polygon[k], polygon[(k + 1) % n]
        da, db = float(normal @ a) - offset, float(normal @ b) - offset
        if da >= 0:
            out.append(a)
        if da * db < 0:
            out.append(a + (b - a) * (da / (da - db)))
    return np.array(out).reshape(-1, 2)


# -- derive --------------------------------------------------------------------


def _expr_out(expr: Any, latex: bool) -> str:
    import sympy as sp

    if latex:
        return str(sp.latex(expr))
    if isinstance(expr, sp.MatrixBase):
        if 1 in expr.shape:
            return "(" + ", ".join(sp.sstr(x) for x in expr) + ")"
        rows = (", ".join(sp.sstr(x) for x in expr.row(i)) for i in range(expr.rows))
        return "[" + "; ".join(rows) + "]"
    return str(sp.sstr(expr))


def _number(x: Fraction | None, name: str) -> Any:
    import sympy as sp

    return sp.Symbol(name) if x is None else sp.Rational(x.numerator, x.denominator)


def _derive(args: argparse.Namespace) -> int:
    import sympy as sp

    latex = args.latex
    equations: list[dict[str, str]] = []
    extra: dict[str, Any] = {}
    if args.what == "euler":
        from mechmanip.symbolic.euler import principal_euler_equations

        moments = args.moments or (None, None, None)
        torque = args.torque or (None, None, None)
        for i, m in enumerate(moments):
            if m is not None and m <= 0:
                raise ValidationError(f"--moments: expected positive moments, got I{i + 1} = {m}")
        inertia = [_number(m, f"I_{i + 1}") for i, m in enumerate(moments)]
        torques = [_number(n, f"N_{i + 1}") for i, n in enumerate(torque)]
        w = sp.symbols("omega_1:4", real=True)
        rhs = principal_euler_equations(inertia, w, torques)
        title = "Euler's equations in principal axes (Mason 2001, eq. 8.56)"
        for i in range(3):
            lhs = sp.Symbol(f"\\dot{{\\omega}}_{i + 1}") if latex else sp.Symbol(f"omega_{i + 1}'")
            equations.append({"lhs": _expr_out(lhs, latex), "rhs": _expr_out(rhs[i], latex)})
    elif args.what == "lie":
        from mechmanip.symbolic import examples
        from mechmanip.symbolic.nonholonomic import accessibility_rank, lie_bracket

        system = {
            "unicycle": examples.unicycle,
            "cart": examples.unsteered_cart,
            "car": examples.kinematic_car,
        }[args.system]()
        title = f"{system.name}: vector fields and Lie brackets (Mason 2001, {system.reference})"
        fields = list(system.fields)
        names = [f"g{i + 1}" for i in range(len(fields))]
        for name, f in zip(names, fields, strict=True):
            equations.append({"lhs": name, "rhs": _expr_out(f.T, latex)})
        pairs = [
            (f"[{names[i]}, {names[j]}]", lie_bracket(fields[i], fields[j], system.q))
            for i in range(len(fields))
            for j in range(i + 1, len(fields))
        ]
        triples = [
            (f"[{names[k]}, {label}]", lie_bracket(fields[k], b, system.q))
            for label, b in pairs
            if any(x != 0 for x in b)
            for k in range(len(fields))
        ]
        for label, b in pairs + triples:
            equations.append({"lhs": label, "rhs": _expr_out(sp.simplify(b).T, latex)})
        rank = accessibility_rank(fields, system.q)
        n = len(system.q)
        holonomic = rank == len(fields)
        extra = {
            "coordinates": [str(s) for s in system.q],
            "accessibility_rank": rank,
            "nonholonomic": not holonomic,
        }
        verdict = (
            "holonomic (the distribution is involutive)"
            if holonomic
            else f"nonholonomic: brackets reach {rank} of {n} dimensions"
        )
        extra["summary"] = f"accessibility rank {rank} with {len(fields)} field(s): {verdict}"
    else:  # impact
        from mechmanip.symbolic.impact import (
            compression_line,
            contact_impulse_matrix,
            sticking_line,
        )

        for opt in ("mass", "rho"):
            v = getattr(args, opt)
            if v is not None and v <= 0:
                raise ValidationError(f"--{opt}: expected a positive number, got {v}")
        m, rho = _number(args.mass, "m"), _number(args.rho, "rho")
        point = args.point or (None, None)
        vel = args.velocity or (None, None)
        r = (_number(point[0], "r_t"), _number(point[1], "r_n"))
        c0 = (_number(vel[0], "c_t"), _number(vel[1], "c_n"))
        title = "planar impact: impulse space (Mason 2001, eq. 9.32-9.38)"
        K = contact_impulse_matrix(m, rho, r)
        equations.append({"lhs": "K", "rhs": _expr_out(sp.simplify(K), latex)})
        equations.append(
            {
                "lhs": "sticking line (c_t = 0)",
                "rhs": _expr_out(sticking_line(m, rho, r, c0), latex),
            }
        )
        equations.append(
            {
                "lhs": "compression line (c_n = 0)",
                "rhs": _expr_out(compression_line(m, rho, r, c0), latex),
            }
        )
    if args.json:
        _emit_json({"what": args.what, "title": title, "latex": latex, "equations": equations,
                    **extra})  # fmt: skip
    else:
        print(title)
        for e in equations:
            if args.what == "impact" and e["lhs"] != "K":
                print(f"  {e['lhs']}: {e['rhs']} = 0")
            else:
                print(f"  {e['lhs']} = {e['rhs']}")
        if "summary" in extra:
            print(f"  {extra['summary']}")
    return EXIT_OK


# ----------------------------------------------------------------------------
# entry point
# ----------------------------------------------------------------------------


def _error(message: str) -> None:
    print(f"mechmanip: error: {' '.join(str(message).split())}", file=sys.stderr)


class _Terminated(BaseException):
    """SIGTERM, raised like KeyboardInterrupt so that temporary files are cleaned up."""


def _raise_terminated(signum: int, frame: Any) -> None:
    raise _Terminated


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``mechmanip`` console script; returns the exit status.

    Errors never print a traceback: bad usage and bad scene files print one
    line on stderr and return 2, solver failures return 3 (see the module
    docstring for all exit codes).

    Examples
    --------
    >>> main(["derive", "lie", "cart"])
    unsteered cart: vector fields and Lie brackets (Mason 2001, section 2.5, eq. 2.10-2.13)
      g1 = (cos(theta), sin(theta), 0)
      accessibility rank 1 with 1 field(s): holonomic (the distribution is involutive)
    0
    >>> main(["closure", "no-such-file.toml"])  # one line on stderr, exit status 2
    2
    """
    parser = build_parser()
    try:
        args = parser.parse_args(list(argv) if argv is not None else None)
    except SystemExit as exc:  # --help, --version and usage errors
        return exc.code if isinstance(exc.code, int) else EXIT_USAGE
    on_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _raise_terminated) if on_main_thread else None
    try:
        return _dispatch(parser, args)
    except KeyboardInterrupt:
        _error("interrupted")
        return EXIT_INTERRUPTED
    except _Terminated:
        _error("terminated")
        return EXIT_TERMINATED
    finally:
        if on_main_thread:
            signal.signal(signal.SIGTERM, signal.SIG_DFL if previous is None else previous)


def _dispatch(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    """Run the chosen command, mapping errors to one line on stderr and an exit code."""
    try:
        if args.command == "tour":
            return _tour(args)
        if args.command == "closure":
            return _closure(args)
        if args.command == "equilibrium":
            return _equilibrium(args)
        if args.command == "simulate":
            return _simulate(args)
        if args.command == "derive":
            if args.what is None:
                _error("derive: expected WHAT: euler, lie or impact (see mechmanip derive --help)")
                return EXIT_USAGE
            return _derive(args)
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        _error("interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # stdout closed early (e.g. piped into head): stop quietly
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except SolverError as exc:
        _error(f"solver failure: {exc}")
        return EXIT_SOLVER
    except ValidationError as exc:
        _error(str(exc))
        return EXIT_USAGE
    except MechmanipError as exc:
        _error(str(exc))
        return EXIT_USAGE
    except OSError as exc:
        _error(f"{exc.filename or ''}: {exc.strerror or exc}")
        return EXIT_USAGE
    except Exception as exc:  # a bug: report it in one line, not a traceback
        signal_exc = _raised_by_signal(exc)
        if signal_exc is not None:  # compiled code (numba) wraps Ctrl-C in a SystemError
            raise signal_exc from None
        _error(f"internal error ({type(exc).__name__}: {exc}); please report it")
        return EXIT_INTERNAL


def _raised_by_signal(exc: BaseException) -> BaseException | None:
    """The KeyboardInterrupt or SIGTERM behind ``exc`` (through its causes), if any."""
    seen: set[int] = set()
    current: BaseException | None = exc
    while current is not None and id(current) not in seen:
        if isinstance(current, KeyboardInterrupt | _Terminated):
            return current
        seen.add(id(current))
        current = current.__cause__ or current.__context__
    return None


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
