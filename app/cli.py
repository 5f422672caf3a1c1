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

This module holds the argument parser, the entry point and its error
handling; the commands live in :mod:`mechmanip.app.statics_commands`
(closure, equilibrium), :mod:`mechmanip.app.simulate_command` (with
:mod:`mechmanip.app.trajectory_plot`) and :mod:`mechmanip.app.derive_command`,
sharing :mod:`mechmanip.app.cli_common` (exit codes, output and result fields).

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
import math
import os
import signal
import sys
import threading
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from mechmanip import __version__
from mechmanip.app.cli_common import (
    EXIT_BROKEN_PIPE,
    EXIT_CHECK_FAILED,
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_SOLVER,
    EXIT_TERMINATED,
    EXIT_USAGE,
    emit_json,
    print_error,
)
from mechmanip.app.derive_command import derive_command
from mechmanip.app.simulate_command import PROGRESS_MIN_STEPS, simulate_command
from mechmanip.app.statics_commands import closure_command, equilibrium_command
from mechmanip.errors import MechmanipError, SolverError, ValidationError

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
        f"{PROGRESS_MIN_STEPS} steps or more)",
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
        emit_json({"examples": payload, "failures": len(failures)})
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


# ----------------------------------------------------------------------------
# entry point
# ----------------------------------------------------------------------------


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
        print_error("interrupted")
        return EXIT_INTERRUPTED
    except _Terminated:
        print_error("terminated")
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
            return closure_command(args)
        if args.command == "equilibrium":
            return equilibrium_command(args)
        if args.command == "simulate":
            return simulate_command(args)
        if args.command == "derive":
            if args.what is None:
                print_error(
                    "derive: expected WHAT: euler, lie or impact (see mechmanip derive --help)"
                )
                return EXIT_USAGE
            return derive_command(args)
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print_error("interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # stdout closed early (e.g. piped into head): stop quietly
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except SolverError as exc:
        print_error(f"solver failure: {exc}")
        return EXIT_SOLVER
    except ValidationError as exc:
        print_error(str(exc))
        return EXIT_USAGE
    except MechmanipError as exc:
        print_error(str(exc))
        return EXIT_USAGE
    except OSError as exc:
        print_error(f"{exc.filename or ''}: {exc.strerror or exc}")
        return EXIT_USAGE
    except Exception as exc:  # a bug: report it in one line, not a traceback
        signal_exc = _raised_by_signal(exc)
        if signal_exc is not None:  # compiled code (numba) wraps Ctrl-C in a SystemError
            raise signal_exc from None
        print_error(f"internal error ({type(exc).__name__}: {exc}); please report it")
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
