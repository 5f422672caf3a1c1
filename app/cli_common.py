"""What the ``mechmanip`` commands share: exit codes, number formatting, JSON and result fields.

Every command module (:mod:`mechmanip.app.statics_commands`,
:mod:`mechmanip.app.simulate_command`, :mod:`mechmanip.app.derive_command`)
prints through these helpers, so that text and ``--json`` output round
numbers the same way and read results through one protocol
(:mod:`mechmanip.results`: ``holds``, ``status``, ``stats``, and the
certificates under their one name each: ``multipliers``, ``escape_twist``,
``contact_forces``).

Examples
--------
>>> floats([1.0, -0.0, 1 / 3])
[1.0, 0.0, 0.333333333333]
>>> EXIT_USAGE
2
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from mechmanip.tolerances import CLI_DISPLAY_RTOL

if TYPE_CHECKING:  # pragma: no cover
    from mechmanip.app.scene_model import Scene

__all__ = [
    "EXIT_BROKEN_PIPE",
    "EXIT_CHECK_FAILED",
    "EXIT_INTERNAL",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_SOLVER",
    "EXIT_TERMINATED",
    "EXIT_USAGE",
    "by_contact",
    "certificate_text",
    "emit_json",
    "floats",
    "per_contact",
    "print_error",
    "print_warning",
    "scene_header",
    "solver_fields",
    "vector_text",
    "warn_unused_tables",
]

#: Success: the answer was computed and printed, whether it is yes or no.
EXIT_OK = 0
#: ``--check`` was given and the answer is no, or a tour example disagrees.
EXIT_CHECK_FAILED = 1
#: Bad usage or a bad scene file.
EXIT_USAGE = 2
#: A solver failed (its answer did not pass the re-check).
EXIT_SOLVER = 3
#: An internal error (a bug).
EXIT_INTERNAL = 4
#: Interrupted (Ctrl-C).
EXIT_INTERRUPTED = 130
#: Standard output was closed early.
EXIT_BROKEN_PIPE = 141
#: Terminated (SIGTERM).
EXIT_TERMINATED = 143


def floats(values: Any, digits: int = 12) -> list[float]:
    """Rounded plain floats for printing and JSON (negative zeros cleared).

    Examples
    --------
    >>> floats([[0.1 + 0.2, -0.0]])
    [0.3, 0.0]
    """
    return [round(float(x), digits) + 0.0 for x in np.asarray(values, dtype=np.float64).ravel()]


def vector_text(values: Any) -> str:
    """A vector as ``(a, b, c)`` with 6 significant digits.

    Examples
    --------
    >>> vector_text([1.0, 2.5, -1 / 3])
    '(1, 2.5, -0.333333)'
    """
    return "(" + ", ".join(f"{x:.6g}" for x in floats(values)) + ")"


def certificate_text(values: Any, rtol: float = CLI_DISPLAY_RTOL) -> str:
    """A certificate vector as text, with solver noise printed as 0.

    Entries at most ``rtol`` times the largest entry's magnitude (default
    :data:`mechmanip.tolerances.CLI_DISPLAY_RTOL`, below the 6 significant
    digits of the text) print as exact zeros.

    Examples
    --------
    >>> certificate_text([3.5856e-08, 0.0, -1.0])
    '(0, 0, -1)'
    >>> certificate_text([0.0, 2.4e-11, 1e-11])  # all of one scale: kept
    '(0, 2.4e-11, 1e-11)'
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    top = float(np.max(np.abs(v))) if v.size else 0.0
    return vector_text(np.where(np.abs(v) <= rtol * top, 0.0, v))


def by_contact(values: Any, owner: Any, n: int) -> list[list[float]]:
    """Per-generator values grouped into one list per contact (``owner[i]``: the contact of ``i``).

    Examples
    --------
    >>> by_contact([1.0, 2.0, 3.0], [0, 0, 1], 3)
    [[1.0, 2.0], [3.0], []]
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    owners = np.asarray(owner, dtype=np.int64).ravel()
    return [floats(v[owners == i]) for i in range(n)]


def emit_json(payload: dict[str, Any]) -> None:
    """Print one JSON document (indented) on standard output.

    Examples
    --------
    >>> emit_json({"holds": True})
    {
      "holds": true
    }
    """
    print(json.dumps(payload, indent=2))


def scene_header(scene: Scene) -> str:
    """The first line of a command's text output: the file, the scene name and its reference.

    Examples
    --------
    >>> from mechmanip.app.scene import parse_scene
    >>> s = parse_scene('[scene]\\nname = "clamp"\\nreference = "figure 5.15"', source="c.toml")
    >>> scene_header(s)
    'c.toml: clamp [figure 5.15]'
    """
    title = scene.info.name or Path(scene.source).name
    ref = f" [{scene.info.reference}]" if scene.info.reference else ""
    return f"{scene.source}: {title}{ref}"


def per_contact(values: Any, owner: Any, n: int) -> list[float]:
    """Sum per-generator values into one value per contact (``owner[i]``: the contact of ``i``).

    Examples
    --------
    >>> per_contact([1.0, 2.0, 3.0], [0, 0, 1], 2)
    [3.0, 3.0]
    """
    out = np.zeros(n)
    np.add.at(out, np.asarray(owner, dtype=np.int64), np.asarray(values, dtype=np.float64))
    return floats(out)


def print_error(message: str) -> None:
    """Print ``mechmanip: error: MESSAGE`` as one line on standard error.

    Examples
    --------
    >>> import contextlib, io
    >>> err = io.StringIO()
    >>> with contextlib.redirect_stderr(err):
    ...     print_error("bad.toml: contacts:\\n expected a list")
    >>> err.getvalue()
    'mechmanip: error: bad.toml: contacts: expected a list\\n'
    """
    print(f"mechmanip: error: {' '.join(str(message).split())}", file=sys.stderr)


def print_warning(message: str) -> None:
    """Print ``mechmanip: warning: MESSAGE`` as one line on standard error.

    Examples
    --------
    >>> import contextlib, io
    >>> err = io.StringIO()
    >>> with contextlib.redirect_stderr(err):
    ...     print_warning("s.toml: closure does not use [simulation]")
    >>> err.getvalue()
    'mechmanip: warning: s.toml: closure does not use [simulation]\\n'
    """
    print(f"mechmanip: warning: {' '.join(str(message).split())}", file=sys.stderr)


def warn_unused_tables(scene: Scene, command: str, used: set[str]) -> list[str]:
    """Warn (one line on standard error) about the scene's tables that ``command`` ignores.

    Returns the unused tables (also for ``--json`` output).

    Examples
    --------
    >>> import contextlib, io
    >>> from mechmanip.app.scene import parse_scene
    >>> s = parse_scene('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n[simulation]\\nh = 0.01',
    ...                 source="s.toml")
    >>> err = io.StringIO()
    >>> with contextlib.redirect_stderr(err):
    ...     warn_unused_tables(s, "closure", {"contacts"})
    ['[simulation]']
    >>> err.getvalue()
    'mechmanip: warning: s.toml: closure does not use [simulation]\\n'
    """
    unused = scene.unused_tables(used)
    if unused:
        print_warning(f"{scene.source}: {command} does not use {', '.join(unused)}")
    return unused


def solver_fields(result: Any) -> dict[str, Any]:
    """``{"solver": ..., "solver_status": ...}`` of a result, from its ``stats``.

    ``solver_status`` is the status as the solver said it
    (:attr:`mechmanip.results.SolverStats.status`), not the mapped
    :class:`mechmanip.results.Status`.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from mechmanip.results import SolverStats
    >>> solver_fields(SimpleNamespace(stats=SolverStats("clarabel", "Solved", 9, 0.01)))
    {'solver': 'clarabel', 'solver_status': 'Solved'}
    """
    stats = result.stats
    return {"solver": stats.solver, "solver_status": stats.status}
