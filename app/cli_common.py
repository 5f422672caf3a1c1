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
    "emit_json",
    "floats",
    "per_contact",
    "print_error",
    "scene_header",
    "solver_fields",
    "vector_text",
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
