"""The command line: book answers from the example files, exit codes, atomic output, fuzzing."""

from __future__ import annotations

import copy
import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from mechmanip.app.cli import (
    EXIT_CHECK_FAILED,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_SOLVER,
    EXIT_TERMINATED,
    EXIT_USAGE,
    main,
)
from mechmanip.app.scene import SceneError, load_scene
from mechmanip.convex import examples as book
from mechmanip.convex.closure import force_closure
from mechmanip.errors import SolverError

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> dict[str, Any]:
    code, out, err = run(capsys, *argv, "--json")
    assert code == EXIT_OK, err
    data: dict[str, Any] = json.loads(out)
    return data


# ----------------------------------------------------------------------------
# closure: the book's answers, and certificates re-checked independently
# ----------------------------------------------------------------------------

CLOSURE = [
    ("square_fingers.toml", True, True),
    ("pinwheel.toml", False, False),
    ("triangle_grasp.toml", False, True),
    ("cube_seven_fingers.toml", True, True),
]


@pytest.mark.parametrize(("name", "form", "force"), CLOSURE)
def test_closure_examples_give_the_book_answer(
    capsys: pytest.CaptureFixture[str], name: str, form: bool, force: bool
) -> None:
    data = run_json(capsys, "closure", EXAMPLES / name)
    assert data["form_closure"]["holds"] is form
    assert data["force_closure"]["holds"] is force
    assert (data["quality"]["epsilon"] > 0) is force
    code, out, _ = run(capsys, "closure", EXAMPLES / name, "--check")
    assert code == (EXIT_OK if force else EXIT_CHECK_FAILED)
    assert ("force closure: yes" in out) is force


def _generators(data: dict[str, Any], path: Path, *, mu: float | None = None) -> list[np.ndarray]:
    """Each contact's generator wrenches, computed here from the file (not from the CLI)."""
    text = path.read_text()
    raw = (json.loads(text) if path.suffix == ".json" else tomllib.loads(text))["contacts"]
    out = []
    for c in raw:
        p, n = np.array(c["point"], float), np.array(c["normal"], float)
        n /= np.linalg.norm(n)
        mu = c.get("mu", 0.0) if mu is None else mu
        if p.size == 2:
            t = np.array([-n[1], n[0]])
            forces = [n] if mu == 0 else [n + mu * t, n - mu * t]
            out.append(np.array([[f[0], f[1], p[0] * f[1] - p[1] * f[0]] for f in forces]))
        else:
            assert mu == 0
            out.append(np.array([[*n, *np.cross(p, n)]]))
    return out


@pytest.mark.parametrize(("name", "form", "force"), CLOSURE)
def test_closure_certificates_hold(
    capsys: pytest.CaptureFixture[str], name: str, form: bool, force: bool
) -> None:
    data = run_json(capsys, "closure", EXAMPLES / name)
    gens = _generators(data, EXAMPLES / name)
    r = data["form_closure"]
    normals = np.array([g[0] if g.shape[0] == 1 else 0.5 * (g[0] + g[1]) for g in gens])
    if r["holds"]:
        k = np.array(r["multipliers_per_contact"])
        assert np.all(k > 0) and k.sum() == pytest.approx(1.0)
        np.testing.assert_allclose(k @ normals, 0.0, atol=1e-9)
    else:
        t = np.array(r["escape_twist"])
        # planar power is the dot product; every frictionless wrench does non-negative power
        assert np.linalg.norm(t) == pytest.approx(1.0)
        assert np.all(normals @ t >= -1e-9)
    if not force:
        t = np.array(data["force_closure"]["escape_twist"])
        assert all(np.all(g @ t >= -1e-9) for g in gens)
    # the printed wrench matrix is the file's generators (in some order), so scripts can
    # re-check the certificate W k = 0, k > 0 from the JSON alone
    r = data["force_closure"]
    w = np.array(r["wrenches"])
    mine = np.vstack(gens)
    assert w.shape == mine.shape
    for row in mine:
        assert np.min(np.abs(w - row).max(axis=1)) < 1e-9
    for i, g in enumerate(gens):
        assert np.array(r["owner"]).tolist().count(i) == g.shape[0]
    if force:
        k = np.array(r["multipliers"])
        assert np.all(k > 0)
        np.testing.assert_allclose(w.T @ k, 0.0, atol=1e-9)


def test_pinwheel_escape_is_a_clockwise_rotation(capsys: pytest.CaptureFixture[str]) -> None:
    data = run_json(capsys, "closure", EXAMPLES / "pinwheel.toml")
    np.testing.assert_allclose(data["form_closure"]["escape_twist"], [0, 0, -1], atol=1e-9)


def test_square_quality_about_the_centroid_over_the_radius(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # the book's 1/sqrt(5) is with unit length scale; the default scale is the radius sqrt(2)
    data = run_json(capsys, "closure", EXAMPLES / "square_fingers.toml")
    assert data["quality"]["epsilon"] == pytest.approx(1 / math.sqrt(6), rel=1e-9)
    np.testing.assert_allclose(data["form_closure"]["multipliers_per_contact"], [0.25] * 4)
    linf = run_json(capsys, "closure", EXAMPLES / "square_fingers.toml", "--norm", "Linf")
    assert linf["quality"]["epsilon"] == pytest.approx(1.0)


def test_triangle_closure_threshold_through_the_cli(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Bisect mu through scene files; agrees with the library on the Python scene."""
    text = (EXAMPLES / "triangle_grasp.toml").read_text()
    lo, hi = 0.0, 1.0
    for i in range(14):
        mid = 0.5 * (lo + hi)
        f = tmp_path / f"t{i}.toml"
        f.write_text(text.replace("mu = 0.5", f"mu = {mid!r}"))
        holds = run_json(capsys, "closure", f, "--no-quality")["force_closure"]["holds"]
        lo, hi = (lo, mid) if holds else (mid, hi)
    assert force_closure(book.triangle_grasp(hi + 1e-3)).holds
    assert not force_closure(book.triangle_grasp(lo - 1e-3)).holds
    assert 0.10 < hi < 0.12


def _positively_spans(wrenches: np.ndarray) -> bool:
    """Independent test (SciPy's LP, not mechmanip): rank 3 and some k >= 1 with W k = 0."""
    from scipy.optimize import linprog

    w = wrenches.T
    if np.linalg.matrix_rank(w, tol=1e-9) < w.shape[0]:
        return False
    lp = linprog(np.zeros(w.shape[1]), A_eq=w, b_eq=np.zeros(w.shape[0]),
                 bounds=[(1, None)] * w.shape[1], method="highs")  # fmt: skip
    return bool(lp.status == 0)


def test_random_grasps_agree_with_an_independent_lp(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    rng = np.random.default_rng(11)
    verdicts = {True: 0, False: 0}
    for trial in range(40):
        n = int(rng.integers(2, 6))
        angles = rng.uniform(0, 2 * np.pi, n)
        pts = np.column_stack((np.cos(angles), np.sin(angles)))
        normals = -pts + rng.normal(0, 0.3, pts.shape)
        mu = float(rng.choice([0.0, 0.2, 0.6]))
        doc = {"contacts": [{"point": p.tolist(), "normal": d.tolist(), "mu": mu}
                            for p, d in zip(pts, normals, strict=True)]}  # fmt: skip
        f = tmp_path / f"g{trial}.json"
        f.write_text(json.dumps(doc))
        data = run_json(capsys, "closure", f, "--no-quality")
        gens = np.vstack(_generators(data, f))
        frictionless = np.vstack(_generators(data, f, mu=0.0))
        expected = _positively_spans(gens)
        assert data["force_closure"]["holds"] is expected, trial
        assert data["form_closure"]["holds"] is _positively_spans(frictionless), trial
        verdicts[expected] += 1
    assert min(verdicts.values()) >= 5  # both answers occur


# ----------------------------------------------------------------------------
# equilibrium
# ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "holds"),
    [
        ("pipe_clamp_jams.toml", True),
        ("pipe_clamp_slips.toml", False),
        ("block_on_incline_holds.toml", True),
        ("block_on_incline_slides.toml", False),
        ("box_on_incline_weight_holds.toml", True),
        ("box_on_incline_weight_slides.toml", False),
    ],
)
def test_equilibrium_examples(capsys: pytest.CaptureFixture[str], name: str, holds: bool) -> None:
    path = EXAMPLES / name
    data = run_json(capsys, "equilibrium", path)
    assert data["holds"] is holds
    raw = tomllib.loads(path.read_text())
    load = np.array(data["load"])
    if holds:  # the forces are in their cones and balance the load (checked here)
        forces = np.array(data["contact_forces"])
        total = np.zeros(3)
        for c, f in zip(raw["contacts"], forces, strict=True):
            n = np.array(c["normal"], float) / np.linalg.norm(c["normal"])
            fn, ft = f @ n, f @ np.array([-n[1], n[0]])
            assert fn >= -1e-12 and abs(ft) <= c["mu"] * fn + 1e-9
            p = c["point"]
            total += [f[0], f[1], p[0] * f[1] - p[1] * f[0]]
        np.testing.assert_allclose(total + load, 0.0, atol=1e-9)
    else:
        t = np.array(data["twist"])
        assert load @ t > 0 and data["load_power"] == pytest.approx(load @ t)
        for g in _generators(data, path):
            assert np.all(g @ t >= -1e-9)
    code, _, _ = run(capsys, "equilibrium", path, "--check")
    assert code == (EXIT_OK if holds else EXIT_CHECK_FAILED)


def test_json_reports_the_solver_and_its_own_status(capsys: pytest.CaptureFixture[str]) -> None:
    """Every decision in --json carries stats.solver and stats.status (the solver's words)."""
    from mechmanip.convex.static_equilibrium import equilibrium

    scene = load_scene(EXAMPLES / "square_fingers.toml")
    closure = run_json(capsys, "closure", EXAMPLES / "square_fingers.toml")
    direct = force_closure(scene.engine_contacts(), friction=scene.analysis.friction,
                           edges=scene.analysis.edges)  # fmt: skip
    for part in (closure["form_closure"], closure["force_closure"], closure["quality"]):
        assert isinstance(part["solver"], str) and part["solver"]
        assert isinstance(part["solver_status"], str) and part["solver_status"]
    assert closure["force_closure"]["solver"] == direct.stats.solver
    assert closure["force_closure"]["solver_status"] == direct.stats.status
    path = EXAMPLES / "block_on_incline_slides.toml"
    data = run_json(capsys, "equilibrium", path)
    slides = load_scene(path)
    r = equilibrium(slides.engine_contacts(), slides.load_wrench(),
                    friction=slides.analysis.friction, edges=slides.analysis.edges)  # fmt: skip
    assert (data["solver"], data["solver_status"]) == (r.stats.solver, r.stats.status)
    # the twist certificate under its one name, and under the old key as before
    assert not data["holds"] and data["escape_twist"] == data["twist"]
    np.testing.assert_allclose(data["escape_twist"], r.escape_twist, atol=1e-12)


def test_spatial_equilibrium_of_a_table_on_three_legs(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    legs = [[1.0, 0.0, 0.0], [-0.5, 0.8, 0.0], [-0.5, -0.8, 0.0]]
    contacts = "".join(
        f"[[contacts]]\npoint = {p}\nnormal = [0.0, 0.0, 1.0]\nmu = 0.4\n" for p in legs
    )
    f = tmp_path / "table.toml"
    for force, holds in (([0.5, 0.0, -3.0], True), ([2.0, 0.0, -3.0], False), ([0, 0, 1.0], False)):
        f.write_text(contacts + f"[[loads]]\nforce = {force}\npoint = [0.1, 0.0, 0.5]\n")
        data = run_json(capsys, "equilibrium", f)
        assert data["holds"] is holds
        if holds:
            forces = np.array(data["contact_forces"])
            assert np.all(np.hypot(forces[:, 0], forces[:, 1]) <= 0.4 * forces[:, 2] + 1e-9)
            np.testing.assert_allclose(forces.sum(axis=0) + force, 0.0, atol=1e-9)
            moment = sum(np.cross(p, q) for p, q in zip(legs, forces, strict=True))
            np.testing.assert_allclose(moment + np.cross([0.1, 0, 0.5], force), 0, atol=1e-9)
        else:  # twist (omega, v0): power of a wrench (f, n0) is f . v0 + n0 . omega
            t = np.array(data["twist"])
            w = np.array(data["load"])
            assert w[:3] @ t[3:] + w[3:] @ t[:3] > 0


def test_pipe_clamp_jams_from_four(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    text = (EXAMPLES / "pipe_clamp_jams.toml").read_text()
    for d in (3.5, 3.99, 4.01, 4.5, 8.0):
        f = tmp_path / "clamp.toml"
        f.write_text(text.replace("point = [0.0, 5.0]", f"point = [0.0, {d}]"))
        assert run_json(capsys, "equilibrium", f)["holds"] is (d >= 4.0)


def test_incline_stays_iff_tan_below_mu(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    text = (EXAMPLES / "block_on_incline_holds.toml").read_text()
    for tan_a in (0.0, 0.3, 0.499, 0.501, 0.8):
        f = tmp_path / "incline.toml"
        f.write_text(text.replace("force = [-0.45, -1.0]", f"force = [{-tan_a}, -1.0]"))
        assert run_json(capsys, "equilibrium", f)["holds"] is (tan_a <= 0.5)


# ----------------------------------------------------------------------------
# simulate
# ----------------------------------------------------------------------------


def test_allen_wrench_slides_into_the_corner(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "wrench.csv"
    plot = tmp_path / "wrench.png"
    summary = run_json(
        capsys, "simulate", EXAMPLES / "allen_wrench_tray.toml", "-o", out, "--plot", plot
    )
    np.testing.assert_allclose(summary["final"]["wrench"]["pose"], [0, 0, 0], atol=2e-3)
    np.testing.assert_allclose(summary["final"]["wrench"]["velocity"], [0, 0, 0], atol=1e-6)
    with out.open() as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    x = np.array([float(r["wrench.x"]) for r in rows])
    theta = np.array([float(r["wrench.theta"]) for r in rows])
    a = 9.81 * (math.sin(0.5) - 0.25 * math.cos(0.5))
    sliding = t < 0.55
    np.testing.assert_allclose(x[sliding], 0.5 - 0.5 * a * t[sliding] ** 2, atol=2e-3)
    arrival = t[np.argmax(x < 1e-3)]
    assert arrival == pytest.approx(math.sqrt(2 * 0.5 / a), abs=0.01)
    assert np.abs(theta).max() < 1e-6  # it translates: the short leg stays upright
    after = t >= arrival
    assert np.abs(x[after]).max() < 1e-9  # restitution 0: it stops at the wall, no bounce
    assert max(float(r["penetration"]) for r in rows) < 1e-9
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    doc_path = tmp_path / "wrench.json"
    run_json(capsys, "simulate", EXAMPLES / "allen_wrench_tray.toml", "-o", doc_path)
    modes = json.loads(doc_path.read_text())["modes"]
    doc_path.unlink()
    # both floor contacts slide left until the wrench meets the wall, then all four stick
    assert set(modes[1:300]) == {"ll"} and modes[-1] == "ffff"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["wrench.csv", "wrench.png"]
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # an ordinary new file, not 0600


def test_allen_wrench_meets_the_wall_without_penetrating_or_bouncing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """The wrench reaches the wall at 1.6 m/s, 3.2 mm per step of h = 0.002, more than the
    default activation distance 1e-3. The wall contact must enter the step that would cross
    it (the simulator predicts the step's travel): no penetration, and with restitution 0 no
    rebound. (With activation alone the wrench once entered 1.41 mm and was thrown back at
    gap / h = 0.707 m/s.)"""
    out = tmp_path / "w.json"
    run_json(
        capsys, "simulate", EXAMPLES / "allen_wrench_tray.toml", "-o", out, "--duration", "0.8"
    )
    doc = json.loads(out.read_text())
    x = np.array(doc["bodies"]["wrench"]["pose"])[:, 0]
    vx = np.array(doc["bodies"]["wrench"]["velocity"])[:, 0]
    assert float(x.min()) > -1e-9  # never inside the left wall
    k = int(np.argmax(x < 1e-9))  # the first step at the wall
    assert k > 0 and float(vx[k - 1]) < -1.0  # it arrived fast
    assert np.all(np.abs(vx[k + 1 :]) < 1e-9)  # and stayed: no rebound


def test_box_on_incline_slides_iff_tan_above_mu(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = EXAMPLES / "box_slides_down_incline.toml"
    summary = run_json(capsys, "simulate", path)
    # every step's contact solver is counted from its stats; none flagged inaccurate
    assert sum(summary["solvers"].values()) == summary["steps"] == 100
    assert any(name.startswith("lemke") for name in summary["solvers"])
    assert summary["inaccurate_steps"] == 0
    final = summary["final"]["box"]
    speed = math.hypot(*final["velocity"][:2])
    assert speed == pytest.approx(9.81 * (math.sin(0.5) - 0.3 * math.cos(0.5)) * 0.5, rel=1e-6)
    assert final["pose"][2] == pytest.approx(0.5, abs=1e-9) and final["velocity"][2] == 0.0
    sticky = tmp_path / "sticky.toml"
    sticky.write_text(path.read_text().replace("mu = 0.3", "mu = 0.6"))
    final = run_json(capsys, "simulate", sticky)["final"]["box"]
    assert math.hypot(*final["velocity"]) < 1e-9


def test_box_rests_on_a_fixed_box(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = tmp_path / "stack.toml"
    f.write_text(
        "[[bodies]]\nname = 'table'\nshape = 'box'\nsize = [2.0, 0.5]\nmass = 1.0\nfixed = true\n"
        "[[bodies]]\nname = 'block'\nshape = 'box'\nsize = [0.4, 0.2]\nmass = 1.0\nmu = 0.5\n"
        "[[initial]]\nbody = 'block'\npose = [0.3, 0.35, 0.0]\n"
        "[simulation]\nh = 0.01\nduration = 0.3\ngravity = [0.0, -9.81]\n"
    )
    final = run_json(capsys, "simulate", f)["final"]
    np.testing.assert_allclose(final["table"]["pose"], [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(final["block"]["pose"], [0.3, 0.35, 0.0], atol=1e-6)


def test_spatial_soft_fingers_with_exact_cones(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Two soft fingers squeezing a sphere: closure with torsion, not without (Clarabel cones)."""
    f = tmp_path / "pinch.toml"
    base = (
        "[analysis]\nfriction = 'cone'\n"
        "[[contacts]]\npoint = [1, 0, 0]\nnormal = [-1, 0, 0]\nmu = 0.5\nMODEL\n"
        "[[contacts]]\npoint = [-1, 0, 0]\nnormal = [1, 0, 0]\nmu = 0.5\nMODEL\n"
    )
    f.write_text(base.replace("MODEL", "model = 'soft_finger'\ntorsion = 0.1"))
    data = run_json(capsys, "closure", f, "--no-quality")
    assert data["force_closure"]["holds"] and data["force_closure"]["solver"] == "clarabel"
    assert not data["form_closure"]["holds"]
    f.write_text(base.replace("MODEL", ""))
    hard = run_json(capsys, "closure", f, "--no-quality")["force_closure"]
    t = np.array(hard["escape_twist"])  # (omega, v0): the rotation about the finger axis
    assert not hard["holds"] and abs(t[0]) == pytest.approx(np.linalg.norm(t), rel=1e-6)
    # the quality measure of spatial Coulomb contacts uses pyramids, and says so
    f.write_text(base.replace("MODEL", "model = 'soft_finger'\ntorsion = 0.1"))
    code, out, _ = run(capsys, "closure", f)
    assert code == EXIT_OK and "epsilon (L1, friction pyramids of 8 edges)" in out
    assert run_json(capsys, "closure", f)["quality"]["pyramid_edges"] == 8


def test_trajectory_plot_draws_paths_walls_and_outlines() -> None:
    from mechmanip.app.scene import load_scene
    from mechmanip.app.trajectory_plot import plot_trajectory

    scene = load_scene(EXAMPLES / "allen_wrench_tray.toml")
    t = np.linspace(0, 1, 5)
    data = np.column_stack((t, 0.5 - 0.5 * t, 0 * t, 0 * t, np.zeros((5, 3)), t, 0 * t))
    figure = plot_trajectory(scene, data)
    path_ax, time_ax = figure.axes
    # the path, the outline at start and end, and the two walls
    assert len(path_ax.lines) == 1 + 2 + 2
    start = path_ax.lines[1].get_xydata()
    assert start[:, 0].min() == pytest.approx(0.5) and start[:, 0].max() == pytest.approx(3.5)
    assert [line.get_label() for line in time_ax.lines] == [
        "wrench.x", "wrench.y", "wrench.theta"
    ]  # fmt: skip
    np.testing.assert_allclose(time_ax.lines[0].get_ydata(), 0.5 - 0.5 * t)
    # the view is framed on the wrench (3 x 1 at x in [0, 3.5]), not on the infinite walls
    (x0, x1), (y0, y1) = path_ax.get_xlim(), path_ax.get_ylim()
    assert -1.5 < x0 < 0 and 3.5 < x1 < 5 and -1.5 < y0 < 0 and 1 < y1 < 2.5
    # the solid side of each wall (y <= 0 and x <= 0) is shaded, inside the view
    shaded = [patch.get_xy() for patch in path_ax.patches]
    assert len(shaded) == 2
    assert np.all(shaded[0][:, 1] <= 1e-12) and np.all(shaded[1][:, 0] <= 1e-12)
    for xy in shaded:
        assert xy[:, 0].min() == pytest.approx(x0) and xy[:, 1].min() == pytest.approx(y0)


def _small_scene(tmp_path: Path, duration: float = 0.05) -> Path:
    f = tmp_path / "drop.toml"
    f.write_text(
        "[[bodies]]\nname = 'disc'\nshape = 'disc'\nradius = 0.5\nmass = 2.0\n"
        "[[fixed]]\nnormal = [0.0, 1.0]\n"
        "[[initial]]\nbody = 'disc'\npose = [0.0, 2.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]\n"
        f"[simulation]\nh = 0.01\nduration = {duration}\ngravity = [0.0, -10.0]\n"
    )
    return f


def test_simulate_json_trajectory(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "drop.json"
    code, text, err = run(capsys, "simulate", _small_scene(tmp_path), "-o", out)
    assert code == EXIT_OK and "trajectory written to" in text, err
    doc = json.loads(out.read_text())
    times = np.array(doc["times"])
    pose = np.array(doc["bodies"]["disc"]["pose"])
    vel = np.array(doc["bodies"]["disc"]["velocity"])
    np.testing.assert_allclose(times, np.arange(6) * 0.01, atol=1e-12)
    # free flight, semi-implicit Euler: v_k = -10 k h, y_k = 2 - 10 h^2 k (k + 1) / 2
    k = np.arange(6)
    np.testing.assert_allclose(vel[:, 1], -10 * 0.01 * k, atol=1e-12)
    np.testing.assert_allclose(pose[:, 1], 2 - 10 * 0.01**2 * k * (k + 1) / 2, atol=1e-12)
    np.testing.assert_allclose(pose[:, 0], 0.01 * k, atol=1e-12)
    assert doc["modes"] == [""] * 6  # in free flight no contact is active
    energy = np.array(doc["energy"])
    assert energy[0] == pytest.approx(0.5 * 2 * 1 + 2 * 10 * 2)


def test_simulate_duration_override_and_spatial_columns(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    f = tmp_path / "ball.toml"
    f.write_text(
        "[[bodies]]\nname = 'ball'\nshape = 'sphere'\nradius = 0.5\nmass = 1.0\n"
        "[[fixed]]\nnormal = [0.0, 0.0, 1.0]\n"
        "[[initial]]\nbody = 'ball'\npose = [0, 0, 0.5, 0, 0, 0]\n"
        "[simulation]\nh = 0.01\nduration = 5.0\ngravity = [0.0, 0.0, -9.81]\n"
    )
    out = tmp_path / "ball.csv"
    summary = run_json(capsys, "simulate", f, "-o", out, "--duration", "0.1")
    assert summary["steps"] == 10
    header = out.read_text().splitlines()[0].split(",")
    assert header[:4] == ["t", "ball.x", "ball.y", "ball.z"] and "ball.r33" in header
    assert summary["final"]["ball"]["pose"][2] == pytest.approx(0.5, abs=1e-6)


def test_simulate_output_errors_are_usage_errors(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    scene = _small_scene(tmp_path)
    for args in (
        ["-o", tmp_path / "x.txt"],
        ["-o", tmp_path / "missing" / "x.csv"],
        ["-o", scene.with_suffix(".csv"), "--plot", tmp_path / "p.jpg"],
        ["--duration", "nan"],
        ["--duration", "-1"],
    ):
        code, out, err = run(capsys, "simulate", scene, *args)
        assert code == EXIT_USAGE and out == ""
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    code, _, err = run(capsys, "closure", EXAMPLES / "allen_wrench_tray.toml")
    assert code == EXIT_USAGE and "contacts: expected at least one" in err


def test_interrupted_or_failed_write_leaves_no_partial_file(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    scene = _small_scene(tmp_path)
    out = tmp_path / "drop.csv"
    out.write_text("previous\n")

    def interrupted(src: str, dst: str) -> None:
        assert Path(src).read_text().startswith("t,")  # the temporary file was complete
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", interrupted)
    code, _, err = run(capsys, "simulate", scene, "-o", out)
    assert code == EXIT_INTERRUPTED and "interrupted" in err
    assert out.read_text() == "previous\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["drop.csv", "drop.toml"]
    monkeypatch.undo()

    from mechmanip.lcp.dynamics import Simulator

    calls = {"n": 0}
    original = Simulator.step

    def failing(self: Simulator) -> Any:
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return original(self)

    monkeypatch.setattr(Simulator, "step", failing)
    code, _, _ = run(capsys, "simulate", scene, "-o", tmp_path / "new.csv")
    assert code == EXIT_INTERRUPTED
    assert sorted(p.name for p in tmp_path.iterdir()) == ["drop.csv", "drop.toml"]


def test_ctrl_c_inside_compiled_code_is_an_interrupt(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Numba-compiled Lemke turns a Ctrl-C into a SystemError whose cause is the interrupt."""
    from mechmanip.lcp.dynamics import Simulator

    def wrapped(self: Simulator) -> Any:
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as exc:
            raise SystemError("CPUDispatcher(...) returned a result with an exception set") from exc

    monkeypatch.setattr(Simulator, "step", wrapped)
    scene = _small_scene(tmp_path)
    code, _, err = run(capsys, "simulate", scene, "-o", tmp_path / "x.csv")
    assert (code, err) == (EXIT_INTERRUPTED, "mechmanip: error: interrupted\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["drop.toml"]


def test_a_failed_quality_still_prints_the_closure_answers(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import mechmanip.convex.quality as quality

    def failing(*args: Any, **kwargs: Any) -> Any:
        raise SolverError("epsilon: the nearest-point certificate failed")

    monkeypatch.setattr(quality, "ferrari_canny", failing)
    code, out, err = run(capsys, "closure", EXAMPLES / "square_fingers.toml")
    assert code == EXIT_SOLVER and "force closure: yes" in out and "quality" not in out
    expected = "solver failure: quality: epsilon: the nearest-point certificate failed"
    assert err == f"mechmanip: error: {expected}\n"
    code, out, _ = run(capsys, "closure", EXAMPLES / "square_fingers.toml", "--json")
    data = json.loads(out)
    assert code == EXIT_SOLVER and data["force_closure"]["holds"] is True
    assert data["quality"]["error"].startswith("solver failure: quality:")


def test_solver_failure_has_its_own_exit_code(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from mechmanip.convex import closure
    from mechmanip.errors import CertificateError

    def broken(*args: Any, **kwargs: Any) -> Any:
        raise CertificateError("the multipliers fail the re-check")

    monkeypatch.setattr(closure, "force_closure", broken)
    code, out, err = run(capsys, "closure", EXAMPLES / "square_fingers.toml")
    assert code == EXIT_SOLVER and out == ""
    assert err.strip() == "mechmanip: error: solver failure: the multipliers fail the re-check"


def _spawn(*args: str) -> subprocess.Popen[bytes]:
    return subprocess.Popen(
        [sys.executable, "-m", "mechmanip.app.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )


@pytest.mark.parametrize(
    ("sig", "code", "word"),
    [
        (signal.SIGINT, EXIT_INTERRUPTED, b"interrupted"),
        (signal.SIGTERM, EXIT_TERMINATED, b"terminated"),
    ],
)
def test_a_signal_during_simulate_leaves_no_output(
    tmp_path: Path, sig: signal.Signals, code: int, word: bytes
) -> None:
    scene = _small_scene(tmp_path, duration=2000.0)  # 200,000 steps: far longer than the test
    out = tmp_path / "drop.csv"
    proc = _spawn("simulate", str(scene), "-o", str(out), "--progress")
    assert proc.stderr is not None
    seen = b""
    deadline = time.monotonic() + 60
    while b"step" not in seen and time.monotonic() < deadline:  # the progress bar is running
        chunk = os.read(proc.stderr.fileno(), 256)
        if not chunk:
            break
        seen += chunk
    assert b"step" in seen, seen
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code
    assert b"Traceback" not in err and b"mechmanip: error: " + word in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["drop.toml"]


def test_console_script_help_and_usage_errors() -> None:
    script = Path(sys.executable).with_name("mechmanip")
    done = subprocess.run([str(script), "simulate", "--help"], capture_output=True, text=True)
    assert done.returncode == 0 and "atomically" in done.stdout and "exit codes" in done.stdout
    done = subprocess.run([str(script), "closure"], capture_output=True, text=True)
    assert done.returncode == EXIT_USAGE
    assert len(done.stderr.strip().splitlines()) == 1 and "FILE" in done.stderr


# ----------------------------------------------------------------------------
# derive and tour
# ----------------------------------------------------------------------------


def test_derive_euler(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "derive", "euler")
    assert code == EXIT_OK
    assert "omega_1' = (N_1 + omega_2*omega_3*(I_2 - I_3))/I_1" in out
    data = run_json(capsys, "derive", "euler", "--moments", "1", "2", "3")
    assert [e["rhs"] for e in data["equations"]] == [
        "N_1 - omega_2*omega_3",
        "N_2/2 + omega_1*omega_3",
        "N_3/3 - omega_1*omega_2/3",
    ]
    code, out, _ = run(capsys, "derive", "euler", "--latex", "--moments", "1", "1/2", "3")
    assert "\\dot{\\omega}_1 = N_{1} - \\frac{5 \\omega_{2} \\omega_{3}}{2}" in out
    code, _, err = run(capsys, "derive", "euler", "--moments", "1", "-2", "3")
    assert code == EXIT_USAGE and "positive" in err
    code, _, err = run(capsys, "derive", "euler", "--moments", "1", "__import__('os')", "3")
    assert code == EXIT_USAGE and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("system", "rank", "nonholonomic", "bracket"),
    [
        ("unicycle", 3, True, "[g1, g2] = (-sin(theta), cos(theta), 0)"),
        ("cart", 1, False, None),
        ("car", 4, True, "[g1, [g1, g2]] = (-sin(theta)/cos(phi)**2, cos(theta)/cos(phi)**2"),
    ],
)
def test_derive_lie(
    capsys: pytest.CaptureFixture[str],
    system: str,
    rank: int,
    nonholonomic: bool,
    bracket: str | None,
) -> None:
    data = run_json(capsys, "derive", "lie", system)
    assert data["accessibility_rank"] == rank and data["nonholonomic"] is nonholonomic
    code, out, _ = run(capsys, "derive", "lie", system)
    if bracket:
        assert bracket in out
    code, _, _ = run(capsys, "derive", "lie", "bicycle")
    assert code == EXIT_USAGE


def test_derive_impact_lines(capsys: pytest.CaptureFixture[str]) -> None:
    args = ("derive", "impact", "--mass", "1", "--rho", "1", "--point", "1", "-2")
    data = run_json(capsys, *args, "--velocity", "-1", "-1")
    rhs = {e["lhs"]: e["rhs"] for e in data["equations"]}
    assert rhs["K"] == "[5, 2; 2, 2]"
    assert rhs["sticking line (c_t = 0)"] == "2*I_n + 5*I_t - 1"
    assert rhs["compression line (c_n = 0)"] == "2*I_n + 2*I_t - 1"
    code, out, _ = run(capsys, "derive", "impact", "--latex")
    assert code == EXIT_OK and "\\rho" in out
    code, _, _ = run(capsys, "derive")
    assert code == EXIT_USAGE


def test_tour_exit_code_and_output(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The tour's printing and exit codes, on stand-in results (the doctest runs the real tour)."""
    import mechmanip.app.tour as tour

    good = tour.TourResult("good", "eq. 1", "1", "1", True)
    bad = tour.TourResult("bad", "eq. 2", "2", "3", False)
    monkeypatch.setattr(tour, "run_tour", lambda: [good, bad])
    code, out, _ = run(capsys, "tour")
    assert code == EXIT_CHECK_FAILED
    assert "[ok  ] good (eq. 1)" in out and "[FAIL] bad (eq. 2)" in out and "1/2 book" in out
    code, out, _ = run(capsys, "tour", "--quiet")
    assert "good" not in out and "bad" in out
    code, out, _ = run(capsys, "tour", "--json")
    assert code == EXIT_CHECK_FAILED and json.loads(out)["failures"] == 1
    monkeypatch.setattr(tour, "run_tour", lambda: [good])
    code, out, _ = run(capsys, "tour", "--quiet")
    assert code == EXIT_OK and out == ""


# ----------------------------------------------------------------------------
# fuzz: mutated example files give exit code 2 and one line, never a traceback
# ----------------------------------------------------------------------------


def _command(doc: dict[str, Any]) -> str:
    if "loads" in doc or ("bodies" in doc and "contacts" in doc):  # a weight from the bodies
        return "equilibrium"
    return "simulate" if "bodies" in doc else "closure"


def _leaves(node: Any, path: tuple[Any, ...] = ()) -> list[tuple[tuple[Any, ...], Any]]:
    out: list[tuple[tuple[Any, ...], Any]] = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.extend(_leaves(v, (*path, k)))
    elif isinstance(node, list) and node and isinstance(node[0], dict | list):
        for i, v in enumerate(node):
            out.extend(_leaves(v, (*path, i)))
    else:
        out.append((path, node))
    return out


def _tables(node: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = []
    if isinstance(node, dict):
        out.append(path)
        for k, v in node.items():
            out.extend(_tables(v, (*path, k)))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.extend(_tables(v, (*path, i)))
    return out


def _set(doc: Any, path: tuple[Any, ...], value: Any) -> None:
    for key in path[:-1]:
        doc = doc[key]
    doc[path[-1]] = value


def _get(doc: Any, path: tuple[Any, ...]) -> Any:
    for key in path:
        doc = doc[key]
    return doc


REQUIRED = {
    "contacts": ("point", "normal"),
    "bodies": ("name", "shape"),
    "fixed": ("normal",),
    "initial": ("body",),
    "loads": ("force",),
}


def _mutate(doc: dict[str, Any], text: str, rng: np.random.Generator) -> tuple[str, str, str]:
    """One mutation guaranteed to make the scene invalid: (kind, file suffix, content)."""
    kind = str(
        rng.choice(
            ["type", "missing", "nonfinite", "zero_normal", "negative_mu", "unknown", "huge",
             "deep", "truncated_json", "truncated_toml", "bad_count", "bad_utf8",
             "nonfinite_toml"]
        )
    )  # fmt: skip
    d = copy.deepcopy(doc)
    numeric = [(p, v) for p, v in _leaves(d) if isinstance(v, int | float | list)]
    numbers = [
        (p, v) for p, v in _leaves(d) if isinstance(v, int | float) and not isinstance(v, bool)
    ]
    numbers += [
        ((*p, i), x)
        for p, v in _leaves(d)
        if isinstance(v, list)
        for i, x in enumerate(v)
        if isinstance(x, int | float)
    ]
    if kind == "type":
        path, value = _leaves(d)[int(rng.integers(len(_leaves(d))))]
        if isinstance(value, bool):
            new: Any = 1.5
        elif isinstance(value, str):
            new = [1.0]
        elif isinstance(value, int | float):
            new = str(rng.choice(["1.0", "yes", ""]))
        else:
            new = {"x": 1.0} if rng.random() < 0.5 else 7.0
        _set(d, path, new)
    elif kind == "missing":
        candidates = [
            (t, i, key) for t, keys in REQUIRED.items() if t in d for i in range(len(d[t]))
            for key in keys if key in d[t][i]
        ]  # fmt: skip
        t, i, key = candidates[int(rng.integers(len(candidates)))]
        if t == "loads":
            d[t][i].pop("wrench", None)
        del d[t][i][key]
    elif kind == "nonfinite":
        path, _ = numbers[int(rng.integers(len(numbers)))]
        _set(d, path, float(rng.choice([math.nan, math.inf, -math.inf])))
    elif kind == "zero_normal":
        normals = [p for p, v in _leaves(d) if p and p[-1] == "normal"]
        if not normals:
            d.setdefault("fixed", []).append({"normal": [0.0, 0.0]})
        else:
            path = normals[int(rng.integers(len(normals)))]
            _set(d, path, [0.0] * len(_get(d, path)))
    elif kind == "negative_mu":
        paths = [p for p, v in _leaves(d) if p and p[-1] == "mu"]
        if not paths:
            d["contacts"][0]["mu"] = 0.1
            paths = [("contacts", 0, "mu")]
        _set(d, paths[int(rng.integers(len(paths)))], -float(rng.uniform(1e-6, 2)))
    elif kind == "unknown":
        tables = _tables(d)
        table = _get(d, tables[int(rng.integers(len(tables)))])
        table[str(rng.choice(["colour", "Mu", "normals", "extra", "pose2"]))] = 1.0
    elif kind == "huge":
        path, _ = numbers[int(rng.integers(len(numbers)))]
        _set(d, path, float(rng.choice([1e308, -1e308, 1e300, 1e10])))
    elif kind == "deep":
        path, _ = numeric[int(rng.integers(len(numeric)))]
        depth = int(rng.choice([50, 5000, 200_000]))
        marker = "__deep__"
        _set(d, path, marker)
        content = json.dumps(d).replace(f'"{marker}"', "[" * depth + "1" + "]" * depth)
        return kind, ".json", content
    elif kind == "truncated_json":
        content = json.dumps(d, separators=(",", ":"))
        return kind, ".json", content[: int(rng.integers(0, len(content) - 1))]
    elif kind == "truncated_toml":
        starts = [i for i in range(len(text) - 2) if text[i : i + 3] == "= ["]
        start = starts[int(rng.integers(len(starts)))] + 3
        end = text.index("]", start)  # cut inside the array, before it closes
        return kind, ".toml", text[: int(rng.integers(start, end + 1))]
    elif kind == "bad_count":
        paths = [p for p, v in _leaves(d) if isinstance(v, list) and p[-1] in
                 ("point", "normal", "force", "pose", "velocity", "gravity")]  # fmt: skip
        path = paths[int(rng.integers(len(paths)))]
        _set(d, path, [*_get(d, path), 0.0, 0.0])
    elif kind == "nonfinite_toml":  # a number outside comments and strings becomes nan or inf
        lines = text.splitlines()
        spots = [
            (i, m.start(), m.end())
            for i, line in enumerate(lines)
            if '"' not in line.split("#")[0]  # not inside a string
            for m in re.finditer(r"-?\d+\.\d+", line.split("#")[0])
        ]
        i, a, b = spots[int(rng.integers(len(spots)))]
        lines[i] = lines[i][:a] + str(rng.choice(["nan", "inf", "-inf", "+nan"])) + lines[i][b:]
        return kind, ".toml", "\n".join(lines)
    else:  # bad_utf8
        raw = text.encode()
        i = int(rng.integers(len(raw)))
        return kind, ".toml", (raw[:i] + b"\xff\xfe" + raw[i:]).decode("latin-1")
    return kind, ".json", json.dumps(d)


def test_fuzz_mutated_examples_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    rng = np.random.default_rng(20260601)
    files = sorted(EXAMPLES.glob("*.toml"))
    kinds: dict[str, int] = {}
    for trial in range(400):
        f = files[trial % len(files)]
        text = f.read_text()
        doc = tomllib.loads(text)
        kind, suffix, content = _mutate(doc, text, rng)
        kinds[kind] = kinds.get(kind, 0) + 1
        target = tmp_path / f"m{trial}{suffix}"
        if kind == "bad_utf8":
            target.write_bytes(content.encode("latin-1"))
        else:
            target.write_text(content)
        code, out, err = run(capsys, _command(doc), target)
        lines = err.strip().splitlines()
        context = f"{kind} mutation of {f.name}: {content[:300]!r}"
        assert code == EXIT_USAGE, f"{context}: exit {code}, {err}"
        assert len(lines) == 1 and lines[0].startswith("mechmanip: error: "), context
        assert "Traceback" not in err and out == "", context
        assert str(target) in lines[0], context
    assert len(kinds) == 13 and min(kinds.values()) >= 15


def test_fuzz_byte_truncation_and_wrong_scalars(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Other mutations than the test above: a file cut at any byte, and scalars replaced by
    booleans, integers beyond float range, empty lists, tables, nulls or control characters.
    A cut that still parses and validates must run (exit 0); every other case exits 2."""
    rng = np.random.default_rng(20261213)
    files = sorted(EXAMPLES.glob("*.toml"))
    counts = {"valid": 0, "rejected": 0}
    for trial in range(15 * len(files)):
        f = files[trial % len(files)]
        raw = f.read_bytes()
        cut = raw[: int(rng.integers(0, len(raw)))]
        target = tmp_path / f"cut{trial}.toml"
        target.write_bytes(cut)
        doc = tomllib.loads(raw.decode())
        argv = [_command(doc), target]
        if argv[0] == "simulate":
            argv += ["--duration", "0.004"]  # a couple of steps when the cut still simulates
        try:
            load_scene(target)
            valid = True
        except SceneError:
            valid = False
        code, out, err = run(capsys, *argv)
        if valid and code == EXIT_OK:
            counts["valid"] += 1
            continue
        counts["rejected"] += 1
        lines = err.strip().splitlines()
        assert code == EXIT_USAGE and len(lines) == 1 and str(target) in lines[0], (cut, err)
    replacements: list[Any] = [True, 10**400, [], {"value": 1.0}, [[1.0]], None, "a\u001bb"]
    for trial in range(70):
        f = files[trial % len(files)]
        doc = tomllib.loads(f.read_text())
        leaves = [(p, v) for p, v in _leaves(doc) if not isinstance(v, dict)]
        path, _ = leaves[int(rng.integers(len(leaves)))]
        bad = replacements[trial % len(replacements)]
        if bad is None or isinstance(bad, str):  # JSON null; a string only where one was
            path = next((p for p, v in leaves if isinstance(v, str)), path) if bad else path
        _set(doc, path, bad)
        target = tmp_path / f"type{trial}.json"
        target.write_text(json.dumps(doc))
        code, out, err = run(capsys, _command(doc), target)
        lines = err.strip().splitlines()
        assert code == EXIT_USAGE and out == "", (path, bad, err)
        assert len(lines) == 1 and lines[0].startswith(f"mechmanip: error: {target}: "), err
    assert counts["valid"] >= 3 and counts["rejected"] >= 80
