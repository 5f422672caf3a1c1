"""The ``derive`` command: the book's equations derived with SymPy, as text or LaTeX.

``euler`` gives Euler's equations in principal axes (Mason 2001, eq. 8.56),
``lie SYSTEM`` the Lie brackets and accessibility rank of the unicycle, the
cart or the kinematic car (sections 2.5 and 4.2), and ``impact`` the
impulse-to-velocity matrix and Routh's sticking and compression lines
(eq. 9.32-9.38). SymPy and the symbolic engine are imported only when a
derivation runs.

Examples
--------
>>> from mechmanip.app.cli import build_parser
>>> code = derive_command(build_parser().parse_args(["derive", "euler", "--latex"]))
... # doctest: +ELLIPSIS
Euler's equations in principal axes (Mason 2001, eq. 8.56)
  \\dot{\\omega}_1 = ...
  \\dot{\\omega}_2 = ...
  \\dot{\\omega}_3 = ...
"""

from __future__ import annotations

import argparse
from fractions import Fraction
from typing import Any

from mechmanip.app.cli_common import EXIT_OK, emit_json
from mechmanip.errors import ValidationError

__all__ = ["derive_command"]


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


def derive_command(args: argparse.Namespace) -> int:
    """``mechmanip derive WHAT``: print a derivation (``euler``, ``lie SYSTEM`` or ``impact``).

    Returns the exit status (0); non-positive moments, masses or radii of
    gyration raise :class:`~mechmanip.errors.ValidationError`.

    Examples
    --------
    >>> from mechmanip.app.cli import build_parser
    >>> code = derive_command(build_parser().parse_args(["derive", "impact", "--mass", "1",
    ...                                                  "--rho", "1", "--point", "1", "-1"]))
    planar impact: impulse space (Mason 2001, eq. 9.32-9.38)
      K = [2, 1; 1, 2]
      sticking line (c_t = 0): I_n + 2*I_t + c_t = 0
      compression line (c_n = 0): 2*I_n + I_t + c_n = 0
    >>> code
    0
    """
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
            compression_line_expr,
            impulse_matrix_expr,
            sticking_line_expr,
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
        K = impulse_matrix_expr(m, rho, r)
        equations.append({"lhs": "K", "rhs": _expr_out(sp.simplify(K), latex)})
        equations.append(
            {
                "lhs": "sticking line (c_t = 0)",
                "rhs": _expr_out(sticking_line_expr(m, rho, r, c0), latex),
            }
        )
        equations.append(
            {
                "lhs": "compression line (c_n = 0)",
                "rhs": _expr_out(compression_line_expr(m, rho, r, c0), latex),
            }
        )
    if args.json:
        emit_json({"what": args.what, "title": title, "latex": latex, "equations": equations,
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
