"""The ``closure`` and ``equilibrium`` commands: statics of a scene's contacts (chapters 5-7).

Both read the scene's ``[[contacts]]`` (and ``[[loads]]``) and print the
decision with its certificate, re-checked by the convex engine before it is
returned: strictly positive multipliers or an escape twist for closure, a set
of balancing contact forces or a twist of positive load power for
equilibrium. ``--json`` prints the same as one document, with the solver and
the status it reported (``"solver"``, ``"solver_status"``).

Examples
--------
>>> import pathlib, tempfile
>>> from mechmanip.app.cli import build_parser
>>> with tempfile.TemporaryDirectory() as d:
...     f = pathlib.Path(d) / "rest.toml"
...     _ = f.write_text('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n'
...                      '[[loads]]\\nforce = [0, -1]\\n')
...     args = build_parser().parse_args(["equilibrium", str(f)])
...     code = equilibrium_command(args)  # doctest: +ELLIPSIS
/.../rest.toml: rest.toml
  load (0, -1, 0) on 1 contacts, friction model: pyramid (file frame, moments about its origin)
  equilibrium: yes
    contact 0 force (0, 1) (file frame)
    residual |W k + load| = ... (one balancing choice)
>>> code
0
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from mechmanip.app.cli_common import (
    EXIT_CHECK_FAILED,
    EXIT_OK,
    EXIT_SOLVER,
    by_contact,
    certificate_text,
    emit_json,
    floats,
    per_contact,
    print_error,
    scene_header,
    solver_fields,
    vector_text,
    warn_unused_tables,
)
from mechmanip.app.scene_model import SceneError
from mechmanip.errors import SolverError

__all__ = ["closure_command", "closure_json", "equilibrium_command"]


def closure_json(result: Any, n: int) -> dict[str, Any]:
    """One closure result as JSON: the decision, its certificate, the wrenches and the solver.

    Parameters
    ----------
    result : ClosureResult
        From :func:`mechmanip.convex.closure.form_closure` or ``force_closure``.
    n : int
        Number of contacts (for the per-contact multipliers).

    Examples
    --------
    >>> from mechmanip.contact import Contact
    >>> from mechmanip.convex.closure import form_closure
    >>> r = form_closure([Contact([0, 0], [0, 1])])
    >>> d = closure_json(r, 1)
    >>> d["holds"], d["escape_twist"] is not None, d["multipliers"]
    (False, True, None)
    """
    multipliers, twist = result.multipliers, result.escape_twist
    return {
        "holds": result.holds,
        "margin": float(result.margin),
        "rank": int(result.rank),
        **solver_fields(result),
        "multipliers": None if multipliers is None else floats(multipliers),
        "multipliers_per_contact": None
        if multipliers is None
        else per_contact(multipliers, result.owner, n),
        # one list per contact: the multipliers of its generators (owner maps them back)
        "multipliers_by_contact": None
        if multipliers is None
        else by_contact(multipliers, result.owner, n),
        "owner": [int(i) for i in result.owner],
        # the columns of W, so that scripts can re-check W k = 0 or W^T t >= 0 themselves
        "wrenches": [floats(w) for w in np.asarray(result.wrenches).T],
        "escape_twist": None if twist is None else floats(twist),
    }


def closure_command(args: argparse.Namespace) -> int:
    """``mechmanip closure FILE``: form and force closure with certificates, and the quality.

    Returns the exit status: 0, or 1 with ``--check`` when there is no force
    closure, or 3 when the quality solve failed (the closure answers are
    still printed).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from mechmanip.app.cli import build_parser
    >>> fingers = "".join(
    ...     f"[[contacts]]\\npoint = {p}\\nnormal = {n}\\n"
    ...     for p, n in [([1, 0], [-1, 0]), ([-1, 0], [1, 0]), ([0, 1], [0, -1])])
    >>> with tempfile.TemporaryDirectory() as d:
    ...     f = pathlib.Path(d) / "three.toml"
    ...     _ = f.write_text(fingers)
    ...     args = build_parser().parse_args(["closure", str(f), "--no-quality", "--check"])
    ...     code = closure_command(args)  # doctest: +ELLIPSIS
    /.../three.toml: three.toml
      3 planar contacts, friction model: pyramid
      form closure : no (margin ..., rank ...)
        certificate: escape twist (vx, vy, omega) = (...)
      force closure: no (margin ..., rank ...)
        certificate: escape twist (vx, vy, omega) = (...)
    >>> code
    1
    """
    from mechmanip.app.scene import load_scene
    from mechmanip.convex.closure import force_closure, form_closure
    from mechmanip.convex.quality import ferrari_canny

    scene = load_scene(args.file)
    contacts = scene.engine_contacts()
    a = scene.analysis
    n = len(contacts)
    origin = scene.reference_point()
    used = {"contacts", "analysis"} | ({"bodies"} if a.reference == "com" else set())
    unused = warn_unused_tables(scene, "closure", used)
    # decided about the reference point, moments over the length scale (frame-free)
    form = form_closure(contacts, origin=origin, length_scale=a.scale)
    force = force_closure(
        contacts, friction=a.friction, edges=a.edges, origin=origin, length_scale=a.scale
    )
    quality = None
    quality_failure = None  # the closure answers stand even when the quality solve fails
    if not args.no_quality:
        try:
            quality = ferrari_canny(
                contacts, norm=args.norm, edges=a.edges, origin=origin, length_scale=a.scale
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
            "form_closure": closure_json(form, n),
            "force_closure": closure_json(force, n),
            "quality": None,
            "unused_tables": unused,
        }
        if quality is not None:
            payload["quality"] = {
                "measure": "ferrari-canny",
                "norm": quality.norm,
                "pyramid_edges": a.edges if pyramid else None,
                "epsilon": float(quality.epsilon),
                "status": quality.status.value,
                "worst_direction": floats(quality.worst_direction),
                "gap": float(quality.gap),
                # the moments are about this point, divided by this length
                "reference_point": floats(quality.reference),
                "reference_kind": a.reference if isinstance(a.reference, str) else "point",
                "length_scale": float(quality.length_scale),
            }
            payload["quality"].update(solver_fields(quality))
        elif quality_failure is not None:
            payload["quality"] = {"measure": "ferrari-canny", "error": quality_failure}
        emit_json(payload)
    else:
        kind = "planar" if scene.dim == 2 else "spatial"
        print(scene_header(scene))
        print(f"  {n} {kind} contacts, friction model: {a.friction}")
        for label, r in (("form closure ", form), ("force closure", force)):
            word = "yes" if r.holds else "no"
            print(f"  {label}: {word} (margin {r.margin:.6g}, rank {r.rank})")
            if r.holds:
                k = per_contact(r.multipliers, r.owner, n)
                print(f"    certificate: k > 0 with W k = 0, per contact {vector_text(k)}")
            else:
                t = certificate_text(r.escape_twist)
                print(f"    certificate: escape twist {twist_names} = {t} (file frame)")
        if quality is not None:
            kind = {"centroid": "the contacts' centroid", "com": "the centre of mass"}.get(
                a.reference if isinstance(a.reference, str) else "", "the given point"
            )
            scale = "given" if a.scale is not None else "the grasp's radius"
            print(
                f"  quality: Ferrari-Canny epsilon ({quality.norm}{pyramid}) = "
                f"{quality.epsilon:.6g}, "
                f"worst wrench direction {certificate_text(quality.worst_direction)}"
            )
            print(
                f"    moments about {vector_text(quality.reference)} ({kind}), "
                f"divided by the length scale {quality.length_scale:.6g} ({scale})"
            )
    if quality_failure is not None:
        print_error(quality_failure)
        return EXIT_SOLVER
    return EXIT_CHECK_FAILED if args.check and not force.holds else EXIT_OK


def equilibrium_command(args: argparse.Namespace) -> int:
    """``mechmanip equilibrium FILE``: balancing contact forces, or a twist proving there are none.

    Returns the exit status: 0, or 1 with ``--check`` when there is no
    equilibrium. The JSON document names the twist certificate both
    ``escape_twist`` (its one name in :mod:`mechmanip.results`) and, as
    before, ``twist``.

    Examples
    --------
    >>> import json, pathlib, tempfile, contextlib, io
    >>> from mechmanip.app.cli import build_parser
    >>> out = io.StringIO()
    >>> with tempfile.TemporaryDirectory() as d, contextlib.redirect_stdout(out):
    ...     f = pathlib.Path(d) / "lift.toml"
    ...     _ = f.write_text('[[contacts]]\\npoint = [0, 0]\\nnormal = [0, 1]\\n'
    ...                      '[[loads]]\\nforce = [0, 1]\\n')
    ...     code = equilibrium_command(build_parser().parse_args(["equilibrium", str(f), "--json"]))
    >>> doc = json.loads(out.getvalue())
    >>> code, doc["holds"], doc["load_power"] > 0, doc["twist"] == doc["escape_twist"]
    (0, False, True, True)
    """
    from mechmanip.app.scene import load_scene
    from mechmanip.convex.static_equilibrium import equilibrium

    scene = load_scene(args.file)
    contacts = scene.engine_contacts()
    weights = scene.weights()
    if not scene.loads and not weights:
        raise SceneError(
            f"{scene.source}: loads: expected at least one [[loads]] entry, or [[bodies]] with "
            "a mass and a [simulation] gravity (their weight is the load)"
        )
    given = scene.load_wrench() if scene.loads else np.zeros(scene.wrench_dim)
    load = given + sum((w for _, w in weights), np.zeros(scene.wrench_dim))
    a = scene.analysis
    used = {"contacts", "loads", "analysis"} | ({"bodies", "simulation"} if weights else set())
    origin = scene.reference_point()
    if a.reference == "com":
        used.add("bodies")
    unused = warn_unused_tables(scene, "equilibrium", used)
    r = equilibrium(
        contacts, load, friction=a.friction, edges=a.edges, origin=origin, length_scale=a.scale
    )
    twist_names = "(vx, vy, omega)" if scene.dim == 2 else "(omega, v0)"
    twist, forces = r.escape_twist, r.contact_forces
    power = None
    if twist is not None:
        from mechmanip.screws import power_covector

        power = float(np.dot(load, power_covector(twist)))
    if args.json:
        emit_json(
            {
                "file": scene.source,
                "name": scene.info.name,
                "reference": scene.info.reference,
                "dim": scene.dim,
                "load": floats(load),
                "loads_given": floats(given) if scene.loads else None,
                "weights": [
                    {
                        "body": body.name,
                        "mass": float(body.mass),
                        "centre_of_mass": floats(body.com),
                        "wrench": floats(w),
                    }
                    for body, w in weights
                ],
                # forces and wrenches in the file's frame, moments about its origin
                "frame": "file",
                "holds": r.holds,
                "contact_forces": None if forces is None else [floats(f) for f in forces],
                "multipliers_by_contact": None
                if r.multipliers is None
                else by_contact(r.multipliers, r.owner, len(contacts)),
                "contact_wrenches": None
                if r.contact_wrenches is None
                else [floats(w) for w in r.contact_wrenches],
                "twist": None if twist is None else floats(twist),
                "escape_twist": None if twist is None else floats(twist),
                "load_power": power,
                "residual": float(r.residual),
                **solver_fields(r),
                "unused_tables": unused,
            }
        )
    else:
        print(scene_header(scene))
        for body, w in weights:
            print(
                f"  weight of body {body.name!r}: m g = {vector_text(w[: scene.dim])} at its "
                f"centre of mass {vector_text(body.com)}, added to the load"
            )
        print(
            f"  load {vector_text(load)} on {len(contacts)} contacts, friction model: {a.friction}"
            " (file frame, moments about its origin)"
        )
        if r.holds:
            print("  equilibrium: yes")
            assert forces is not None
            for i, f in enumerate(forces):
                print(f"    contact {i} force {certificate_text(f)} (file frame)")
            print(f"    residual |W k + load| = {r.residual:.2g} (one balancing choice)")
        else:
            print("  equilibrium: no")
            print(
                f"    certificate: twist {twist_names} = {certificate_text(twist)} (file frame): "
                "every contact does "
                f"non-negative power on it, the load does {power:.6g} > 0"
            )
    return EXIT_CHECK_FAILED if args.check and not r.holds else EXIT_OK
