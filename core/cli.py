"""The ``mechmanip`` command line.

Commands
--------
``mechmanip tour``
    Run every implemented book example, print the computed result beside the
    book's value, and exit with status 1 if any disagree (0 otherwise).

Exit codes: 0 success, 1 a check disagreed, 2 bad usage.

Examples
--------
>>> from mechmanip.cli import main
>>> main(["tour", "--quiet"])
0
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from mechmanip import __version__

__all__ = ["build_parser", "main"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``mechmanip`` command.

    Examples
    --------
    >>> build_parser().parse_args(["tour", "--json"]).json
    True
    """
    parser = argparse.ArgumentParser(
        prog="mechmanip",
        description=(
            "Mechanics of robotic manipulation (after M. T. Mason, 2001): "
            "run the book's examples and analyses from the command line."
        ),
    )
    parser.add_argument("--version", action="version", version=f"mechmanip {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    tour = sub.add_parser(
        "tour",
        help="run every implemented book example and compare with the book",
        description=(
            "Compute each implemented worked example of the book and print it beside the "
            "book's value. Exits 1 if any example disagrees."
        ),
    )
    tour.add_argument("--json", action="store_true", help="print the results as JSON")
    tour.add_argument(
        "--quiet", action="store_true", help="print only disagreements and the summary"
    )
    return parser


def _tour(args: argparse.Namespace) -> int:
    from mechmanip.tour import run_tour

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
        print(json.dumps({"examples": payload, "failures": len(failures)}, indent=2))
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
    return 1 if failures else 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``mechmanip`` console script; returns the exit status.

    Examples
    --------
    >>> main(["tour", "--quiet"])
    0
    """
    parser = build_parser()
    args = parser.parse_args(list(argv) if argv is not None else None)
    if args.command == "tour":
        return _tour(args)
    parser.print_help(sys.stderr)
    return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
