"""The statics commands on scenes: weights from mass and gravity, reference point and length
scale of the quality, unused tables, certificates without solver noise, per-contact output."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from mechmanip import Contact
from mechmanip.app.cli import EXIT_OK, EXIT_USAGE, main
from mechmanip.app.scene import SceneError, parse_scene
from mechmanip.convex.quality import ferrari_canny

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run(capsys: pytest.CaptureFixture[str], *argv: Any) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def run_json(capsys: pytest.CaptureFixture[str], *argv: Any) -> dict[str, Any]:
    code, out, err = run(capsys, *argv, "--json")
    assert code == EXIT_OK, err
    data: dict[str, Any] = json.loads(out)
    return data


def incline(
    alpha: float, mu: float, *, mass: float = 1.0, size: float = 1.0, g: float = 9.81
) -> str:
    """A box on an incline, in the incline's frame, with its weight only from mass and gravity."""
    w, h = 2.0 * size, 0.2 * size
    corners = "".join(
        f"[[contacts]]\npoint = [{x!r}, {-h / 2!r}]\nnormal = [0.0, 1.0]\nmu = {mu!r}\n"
        for x in (-w / 2, w / 2)
    )
    gravity = [-g * math.sin(alpha), -g * math.cos(alpha)]
    return (
        f'[[bodies]]\nname = "box"\nshape = "box"\nsize = [{w!r}, {h!r}]\nmass = {mass!r}\n'
        f"{corners}[simulation]\ngravity = [{gravity[0]!r}, {gravity[1]!r}]\n"
    )


def write(tmp_path: Path, text: str, name: str = "scene.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# ----------------------------------------------------------------------------
# equilibrium: the weight from the scene's bodies and gravity
# ----------------------------------------------------------------------------


def test_incline_without_loads_matches_the_angle_of_repose(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    seen = {True: 0, False: 0}
    for alpha in np.linspace(0.05, 1.2, 12):
        for mu in (0.1, 0.3, 0.5, 0.8, 1.2, 2.0):
            if abs(math.tan(alpha) - mu) < 1e-6:
                continue
            for mass, size in ((1.0, 1.0), (1e-6, 1e-3), (1e6, 1e3)):
                path = write(tmp_path, incline(float(alpha), mu, mass=mass, size=size))
                data = run_json(capsys, "equilibrium", path)
                expected = math.tan(alpha) <= mu
                assert data["holds"] is expected, (alpha, mu, mass, size)
                assert data["loads_given"] is None and len(data["weights"]) == 1
                weight = data["weights"][0]
                assert weight["body"] == "box" and weight["mass"] == mass
                np.testing.assert_allclose(data["load"], weight["wrench"], rtol=1e-12)
                seen[expected] += 1
    assert min(seen.values()) > 30


def test_incline_far_from_the_origin_keeps_its_answer(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    # the box and its contacts moved by 1e6 (the weight's moment about the origin is then
    # 1e7): the decision is taken about the contacts' centroid, or the centre of mass
    for alpha, mu in ((0.40, 0.45), (0.44, 0.45), (0.46, 0.45), (0.6, 0.45)):
        for reference in ("centroid", "com"):
            text = incline(alpha, mu)
            moved = (
                text.replace(
                    'shape = "box"\nsize = [2.0, 0.2]',
                    'shape = "polygon"\nvertices = '
                    "[[999999.0, 999999.9], [1000001.0, 999999.9], [1000001.0, 1000000.1], "
                    "[999999.0, 1000000.1]]",
                )
                .replace("[-1.0, -0.1]", "[999999.0, 999999.9]")
                .replace("[1.0, -0.1]", "[1000001.0, 999999.9]")
            )
            assert "999999.0, 999999.9]\nnormal" in moved
            moved += f'[analysis]\nreference = "{reference}"\n'
            data = run_json(capsys, "equilibrium", write(tmp_path, moved))
            assert data["holds"] is (math.tan(alpha) <= mu), (alpha, reference)
            np.testing.assert_allclose(data["weights"][0]["centre_of_mass"], [1e6, 1e6])


def test_the_weight_is_said_and_added_to_given_loads(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    text = incline(0.3, 0.5) + "[[loads]]\nforce = [0.0, -1.0]\npoint = [0.5, 0.1]\n"
    path = write(tmp_path, text)
    code, out, err = run(capsys, "equilibrium", path)
    assert code == EXIT_OK and err == ""
    assert "weight of body 'box': m g = (-2.89905, -9.37185) at its centre of mass (0, 0)" in out
    assert "added to the load" in out and "(file frame" in out
    data = run_json(capsys, "equilibrium", path)
    g = 9.81 * np.array([-math.sin(0.3), -math.cos(0.3), 0.0])
    np.testing.assert_allclose(data["loads_given"], [0.0, -1.0, -0.5], atol=1e-12)
    np.testing.assert_allclose(data["load"], np.add(g, [0.0, -1.0, -0.5]), atol=1e-12)
    # the weight acts at the centre of mass: a body off the origin gets a moment
    moved = parse_scene(
        '[[bodies]]\nname = "p"\nshape = "polygon"\nmass = 2.0\n'
        "vertices = [[1, 0], [4, 0], [1, 3]]\n[simulation]\ngravity = [0, -10]\n"
    )
    ((_, w),) = moved.weights()
    np.testing.assert_allclose(w, [0.0, -20.0, 2.0 * -20.0], atol=1e-12)  # com (2, 1)


def test_fixed_bodies_weigh_nothing_and_no_gravity_means_no_weight() -> None:
    box = '[[bodies]]\nname = "b"\nshape = "box"\nsize = [1, 1]\nmass = 1.0\n'
    assert parse_scene(box).weights() == []
    held = box + "fixed = true\n[simulation]\ngravity = [0, -1]\n"
    assert parse_scene(held).weights() == []


def test_equilibrium_without_loads_or_weight_is_a_usage_error(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = write(tmp_path, "[[contacts]]\npoint = [0, 0]\nnormal = [0, 1]\n")
    code, out, err = run(capsys, "equilibrium", path)
    assert code == EXIT_USAGE and out == ""
    assert "expected at least one [[loads]] entry, or [[bodies]] with a mass" in err
    assert err.count("\n") == 1


def test_spatial_box_weight_on_a_table(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    feet = "".join(
        f"[[contacts]]\npoint = [{x}, {y}, -0.5]\nnormal = [0, 0, 1]\nmu = 0.4\n"
        for x in (-1, 1)
        for y in (-1, 1)
    )
    body = '[[bodies]]\nname = "b"\nshape = "box"\nsize = [2, 2, 1]\nmass = 3.0\n'
    for tilt, holds in ((0.3, True), (0.5, False)):  # tan 0.3 = 0.31 < 0.4 < tan 0.5 = 0.55
        grav = f"[simulation]\ngravity = [{9.81 * math.sin(tilt)}, 0, {-9.81 * math.cos(tilt)}]\n"
        data = run_json(capsys, "equilibrium", write(tmp_path, body + feet + grav))
        assert data["holds"] is holds
        assert len(data["load"]) == 6


# ----------------------------------------------------------------------------
# tables a command does not use
# ----------------------------------------------------------------------------


def test_unused_tables_are_one_warning_line(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "closure", EXAMPLES / "box_on_incline_weight_holds.toml")
    assert code == EXIT_OK
    assert err == (
        "mechmanip: warning: "
        f"{EXAMPLES / 'box_on_incline_weight_holds.toml'}: closure does not use "
        "[[bodies]], [simulation]\n"
    )
    # equilibrium uses the bodies and gravity of this scene: no warning
    code, _, err = run(capsys, "equilibrium", EXAMPLES / "box_on_incline_weight_holds.toml")
    assert code == EXIT_OK and err == ""
    for name in ("square_fingers.toml", "pinwheel.toml", "triangle_grasp.toml"):
        assert run(capsys, "closure", EXAMPLES / name)[2] == ""
    for name in ("pipe_clamp_jams.toml", "block_on_incline_holds.toml"):
        assert run(capsys, "equilibrium", EXAMPLES / name)[2] == ""


def test_equilibrium_reports_unused_simulation_tables(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    text = (
        "[[contacts]]\npoint = [0, 0]\nnormal = [0, 1]\n[[loads]]\nforce = [0, -1]\n"
        '[[bodies]]\nname = "b"\nshape = "disc"\nradius = 1.0\nmass = 1.0\n'
        '[[initial]]\nbody = "b"\npose = [0, 1, 0]\n[[fixed]]\nnormal = [0, 1]\n'
    )
    path = write(tmp_path, text)
    data = run_json(capsys, "equilibrium", path)
    assert data["unused_tables"] == ["[[bodies]]", "[[initial]]", "[[fixed]]"]
    _, _, err = run(capsys, "equilibrium", path)
    assert err.count("\n") == 1 and "does not use [[bodies]], [[initial]], [[fixed]]" in err


# ----------------------------------------------------------------------------
# quality: reference point and length scale
# ----------------------------------------------------------------------------

SQUARE = "".join(
    f"[[contacts]]\npoint = {p}\nnormal = {n}\n"
    for p, n in (
        ([-1, -1], [0, 1]),
        ([-1, -1], [1, 0]),
        ([1, 1], [0, -1]),
        ([1, 1], [-1, 0]),
    )
)


def _square() -> list[Contact]:
    return [
        Contact.frictionless(p, n)
        for p, n in (([-1, -1], [0, 1]), ([-1, -1], [1, 0]), ([1, 1], [0, -1]), ([1, 1], [-1, 0]))
    ]


def test_closure_prints_the_reference_and_the_length_scale(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, out, _ = run(capsys, "closure", write(tmp_path, SQUARE))
    assert code == EXIT_OK
    assert "moments about (0, 0) (the contacts' centroid), divided by the length scale " in out
    assert "1.41421 (the grasp's radius)" in out
    book = SQUARE + "[analysis]\nreference = [0.0, 0.0]\nlength_scale = 1.0\n"
    data = run_json(capsys, "closure", write(tmp_path, book))
    q = data["quality"]
    assert q["epsilon"] == pytest.approx(1 / math.sqrt(5), rel=1e-12)  # the book's convention
    assert q["reference_point"] == [0.0, 0.0] and q["reference_kind"] == "point"
    assert q["length_scale"] == 1.0
    code, out, _ = run(capsys, "closure", write(tmp_path, book))
    assert "(the given point), divided by the length scale 1 (given)" in out


def test_reference_at_a_point_or_at_the_centre_of_mass(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    off = SQUARE + "[analysis]\nreference = [0.5, 0.0]\n"
    q = run_json(capsys, "closure", write(tmp_path, off))["quality"]
    expected = ferrari_canny(_square(), origin=[0.5, 0.0])
    assert q["epsilon"] == pytest.approx(expected.epsilon, rel=1e-12)
    assert q["length_scale"] == pytest.approx(math.hypot(1.5, 1.0))
    com = (
        SQUARE + '[[bodies]]\nname = "p"\nshape = "polygon"\nmass = 1.0\n'
        'vertices = [[-1, -1], [2, -1], [-1, 2]]\n[analysis]\nreference = "com"\n'
    )
    code, out, err = run(capsys, "closure", write(tmp_path, com))
    assert code == EXIT_OK and err == ""  # the bodies are used for the reference
    assert "moments about (0, 0) (the centre of mass)" in out
    moved = com.replace("[[-1, -1], [2, -1], [-1, 2]]", "[[0, -1], [3, -1], [0, 2]]")
    q = run_json(capsys, "closure", write(tmp_path, moved))["quality"]
    assert q["reference_point"] == [1.0, 0.0] and q["reference_kind"] == "com"
    assert q["epsilon"] == pytest.approx(ferrari_canny(_square(), origin=[1, 0]).epsilon)


def test_translated_scene_scores_the_same(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    base = run_json(capsys, "closure", EXAMPLES / "triangle_grasp.toml")["quality"]["epsilon"]
    scene = parse_scene((EXAMPLES / "triangle_grasp.toml").read_text())
    shifted = "".join(
        f"[[contacts]]\npoint = [{c.point[0] + 1e6!r}, {c.point[1] - 1e6!r}]\n"
        f"normal = [{c.normal[0]!r}, {c.normal[1]!r}]\nmu = {c.mu!r}\n"
        for c in scene.contacts
    )
    q = run_json(capsys, "closure", write(tmp_path, shifted))["quality"]
    assert q["epsilon"] == pytest.approx(base, rel=1e-9)


@pytest.mark.parametrize(
    ("analysis", "message"),
    [
        ('reference = "middle"', "analysis.reference: expected one of 'centroid', 'com'"),
        ("reference = [1, 2, 3]", "analysis.reference: expected 2-dimensional data"),
        ("length_scale = 0.0", "analysis.length_scale"),
        ("length_scale = -1.0", "analysis.length_scale"),
        ("reference = [1, 2]\nlength_scale = nan", "analysis.length_scale"),
    ],
)
def test_bad_reference_or_scale_is_a_scene_error(analysis: str, message: str) -> None:
    with pytest.raises(SceneError, match=message.replace("[", r"\[").replace(".", r"\.")):
        parse_scene(SQUARE + "[analysis]\n" + analysis + "\n", source="s.toml")


def test_reference_com_needs_one_movable_body(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, _, err = run(
        capsys, "closure", write(tmp_path, SQUARE + '[analysis]\nreference = "com"\n')
    )
    assert code == EXIT_USAGE
    assert 'analysis.reference: expected one movable [[bodies]] entry for "com", got 0' in err


# ----------------------------------------------------------------------------
# readable certificates
# ----------------------------------------------------------------------------


def test_certificates_print_without_solver_noise_and_name_the_frame(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = run(capsys, "closure", EXAMPLES / "pinwheel.toml")
    assert code == EXIT_OK
    assert "escape twist (vx, vy, omega) = (0, 0, -1) (file frame)" in out
    assert "e-0" not in out.split("quality")[0]  # no tiny numbers in the certificates
    code, out, _ = run(capsys, "equilibrium", EXAMPLES / "block_on_incline_slides.toml")
    assert "(file frame)" in out and "e-" not in out.split("certificate")[1].split(":")[0]


def test_multipliers_grouped_by_contact_in_json(capsys: pytest.CaptureFixture[str]) -> None:
    data = run_json(capsys, "closure", EXAMPLES / "triangle_grasp.toml")
    r = data["force_closure"]
    if r["multipliers"] is not None:
        grouped = r["multipliers_by_contact"]
        assert len(grouped) == data["contacts"]
        assert [len(k) for k in grouped] == [r["owner"].count(i) for i in range(len(grouped))]
        np.testing.assert_allclose([sum(k) for k in grouped], r["multipliers_per_contact"])
    eq = run_json(capsys, "equilibrium", EXAMPLES / "pipe_clamp_jams.toml")
    assert eq["frame"] == "file"
    assert len(eq["multipliers_by_contact"]) == len(eq["contact_forces"]) == 2
    assert all(len(k) == 2 for k in eq["multipliers_by_contact"])  # two cone edges each
