"""Scene files: the examples match the book scenes coded in Python; bad input is rejected."""

from __future__ import annotations

import dataclasses
import json
import math
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from mechmanip.app.scene import MAX_MAGNITUDE, Scene, SceneError, load_scene, parse_scene
from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.convex import examples as book
from mechmanip.errors import ValidationError
from mechmanip.geometry import Box, Disc, PointSet, Polygon, Sphere

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _same_contacts(a: list[Contact], b: list[Contact]) -> None:
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_allclose(x.point, y.point, atol=1e-12)
        np.testing.assert_allclose(x.normal, y.normal, atol=1e-12)
        assert x.mu == pytest.approx(y.mu) and x.model is y.model


# ----------------------------------------------------------------------------
# the example files are the book's scenes
# ----------------------------------------------------------------------------


def test_every_example_file_loads_and_names_its_figure() -> None:
    files = sorted(EXAMPLES.glob("*.toml"))
    assert len(files) >= 9
    for f in files:
        scene = load_scene(f)
        assert scene.info.reference.startswith("Mason 2001")
        header = f.read_text().splitlines()[0]
        assert header.startswith("# ") and "Mason 2001" in header
        assert "Expected answer" in f.read_text()


def test_grasp_files_match_the_python_book_scenes() -> None:
    _same_contacts(load_scene(EXAMPLES / "square_fingers.toml").engine_contacts(),
                   book.square_fingers())  # fmt: skip
    _same_contacts(load_scene(EXAMPLES / "pinwheel.toml").engine_contacts(),
                   book.pinwheel_fingers())  # fmt: skip
    _same_contacts(load_scene(EXAMPLES / "triangle_grasp.toml").engine_contacts(),
                   book.triangle_grasp(0.5))  # fmt: skip


@pytest.mark.parametrize(("name", "distance"), [("jams", 5.0), ("slips", 3.0)])
def test_pipe_clamp_files_match(name: str, distance: float) -> None:
    scene = load_scene(EXAMPLES / f"pipe_clamp_{name}.toml")
    contacts, load = book.pipe_clamp(distance)
    _same_contacts(scene.engine_contacts(), contacts)
    np.testing.assert_allclose(scene.load_wrench(), load, atol=1e-12)


@pytest.mark.parametrize(("name", "tan_a"), [("holds", 0.45), ("slides", 0.55)])
def test_incline_files_match_up_to_the_weight_scale(name: str, tan_a: float) -> None:
    scene = load_scene(EXAMPLES / f"block_on_incline_{name}.toml")
    contacts, load = book.block_on_incline(math.atan(tan_a), 0.5)
    _same_contacts(scene.engine_contacts(), contacts)
    # the file writes the unit weight scaled by 1 / cos(a)
    np.testing.assert_allclose(scene.load_wrench() * math.cos(math.atan(tan_a)), load, atol=1e-12)


def test_cube_file_is_spatial_with_seven_frictionless_fingers() -> None:
    scene = load_scene(EXAMPLES / "cube_seven_fingers.toml")
    assert scene.dim == 3 and len(scene.contacts) == 7
    assert {c.model for c in scene.contacts} == {"frictionless"}
    for c in scene.engine_contacts():  # each finger is on a face, pushing inward
        k = int(np.argmax(np.abs(c.normal)))
        assert abs(c.point[k]) == 0.5 and c.point[k] * c.normal[k] < 0


def test_allen_wrench_scene() -> None:
    scene = load_scene(EXAMPLES / "allen_wrench_tray.toml")
    body = scene.bodies[0]
    assert isinstance(body, RigidBody) and body.name == "wrench"
    assert isinstance(body.shape, Polygon) and len(body.points) == 6
    # independent: the L is a 3 x 0.2 bar plus a 0.2 x 0.8 leg (unit density)
    parts = [(0.6, (1.5, 0.1), (3.0, 0.2)), (0.16, (0.1, 0.6), (0.2, 0.8))]
    mass = sum(m for m, _, _ in parts)
    centre = sum(m * np.array(c) for m, c, _ in parts) / mass
    inertia = sum(
        m * (w * w + h * h) / 12 + m * float(np.sum((np.array(c) - centre) ** 2))
        for m, c, (w, h) in parts
    )
    assert body.mass == pytest.approx(mass)
    np.testing.assert_allclose(body.com, centre, atol=1e-12)
    assert body.inertia[0][0] == pytest.approx(inertia, rel=1e-12)
    g = np.array(scene.simulation.gravity)
    assert np.linalg.norm(g) == pytest.approx(9.81, rel=1e-5)
    assert math.atan2(-g[0], -g[1]) == pytest.approx(0.5, abs=1e-5)


# ----------------------------------------------------------------------------
# format, conversion and invariants
# ----------------------------------------------------------------------------


def test_toml_and_json_give_the_same_scene(tmp_path: Path) -> None:
    for f in sorted(EXAMPLES.glob("*.toml")):
        data = tomllib.loads(f.read_text())
        j = tmp_path / (f.stem + ".json")
        j.write_text(json.dumps(data))
        a, b = load_scene(f), load_scene(j)
        assert dataclasses.replace(a, source="") == dataclasses.replace(b, source="")


def test_scene_values_are_frozen() -> None:
    scene = load_scene(EXAMPLES / "square_fingers.toml")
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.dim = 3  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.contacts[0].mu = 1.0  # type: ignore[misc]
    assert isinstance(hash(scene), int)


def test_polygon_inertia_is_invariant_under_rigid_motion_and_winding() -> None:
    rng = np.random.default_rng(3)
    base = np.array([[0, 0], [3, 0], [3, 0.2], [0.2, 0.2], [0.2, 1], [0, 1]], dtype=float)

    def body(vertices: np.ndarray) -> tuple[float, float, np.ndarray]:
        text = '[[bodies]]\nname = "l"\nshape = "polygon"\ndensity = 2.0\n'
        text += f"vertices = {vertices.tolist()}"
        b = parse_scene(text).bodies[0]
        return b.mass, b.moment, np.array(b.com)

    m0, i0, c0 = body(base)
    for _ in range(20):
        t = rng.uniform(-np.pi, np.pi)
        rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
        shift = rng.uniform(-5, 5, 2)
        moved = base @ rot.T + shift
        if rng.random() < 0.5:
            moved = moved[::-1]
        m, i, c = body(moved)
        assert m == pytest.approx(m0, rel=1e-12) and i == pytest.approx(i0, rel=1e-10)
        np.testing.assert_allclose(c, rot @ c0 + shift, atol=1e-10)


def _face_rows(body: RigidBody) -> np.ndarray:
    """A body's faces as sorted rows (normal, offset, tangent, range): order-free comparison."""
    f = body.faces()
    rows = np.column_stack((f.normal, f.offset, f.tangent, f.lower, f.upper))
    return rows[np.lexsort(rows.T[::-1])]


def test_shapes_build_the_model_bodies_that_the_simulator_takes() -> None:
    scene = parse_scene(
        """
        [[bodies]]
        name = "box"
        shape = "box"
        size = [0.4, 0.2]
        density = 10.0
        mu = 0.3
        [[bodies]]
        name = "disc"
        shape = "disc"
        radius = 0.5
        mass = 2.0
        [simulation]
        gravity = [0.0, -9.81]
        """
    )
    box, disc = scene.bodies
    ref = RigidBody.planar_box(0.4, 0.2, mass=0.8, mu=0.3)
    assert isinstance(box.shape, Polygon) and isinstance(disc.shape, Disc)
    assert (box.name, box.mu, disc.name) == ("box", 0.3, "disc")
    np.testing.assert_allclose(box.inertia, ref.inertia)
    np.testing.assert_allclose(_face_rows(box), _face_rows(ref))
    np.testing.assert_allclose(box.points, ref.points)
    assert disc.moment == pytest.approx(RigidBody.disc(0.5, 2.0).moment)
    sim = scene.simulator()
    assert all(a is b for a, b in zip(sim.bodies, scene.bodies, strict=True))
    spatial = parse_scene(
        '[[bodies]]\nname = "b"\nshape = "box"\nsize = [1, 2, 3]\nmass = 6.0\n'
        '[[bodies]]\nname = "s"\nshape = "sphere"\nradius = 1.0\ndensity = 1.0\n'
    )
    b, ball = spatial.bodies
    assert isinstance(b.shape, Box) and isinstance(ball.shape, Sphere)
    np.testing.assert_allclose(b.inertia, RigidBody.box([1, 2, 3], 6.0).inertia)
    assert ball.mass == pytest.approx(4 / 3 * math.pi)
    spatial.simulator()


def test_point_bodies_keep_their_points_about_the_centre_of_mass() -> None:
    scene = parse_scene(
        '[[bodies]]\nname = "p"\nshape = "points"\npoints = [[1, 0], [3, 0]]\n'
        "radius = 0.1\nmass = 2.0\ninertia = 0.5\n"
    )
    (p,) = scene.bodies
    assert isinstance(p.shape, PointSet) and p.moment == 0.5 and p.radius == 0.1
    np.testing.assert_allclose(p.com, [0.0, 0.0])  # not the mean of the points
    np.testing.assert_allclose(p.points, [[1.0, 0.0], [3.0, 0.0]])


def test_fixed_bodies_are_named_in_the_scene() -> None:
    scene = parse_scene(
        '[[bodies]]\nname = "table"\nshape = "box"\nsize = [2.0, 0.5]\nmass = 1.0\n'
        "fixed = true\n"
        '[[bodies]]\nname = "cup"\nshape = "disc"\nradius = 0.1\nmass = 1.0\n'
    )
    assert scene.fixed_bodies == ("table",)
    assert scene.is_fixed("table") and not scene.is_fixed("cup")
    with pytest.raises(SceneError, match="expected a body named 'plate'"):
        scene.is_fixed("plate")


def test_a_spatial_inertia_within_the_scene_symmetry_check_is_symmetrised() -> None:
    text = (
        '[[bodies]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\nmass = 1.0\n'
        "inertia = [[1.0, 1e-10, 0], [0, 1.0, 0], [0, 0, 1.0]]\n"
    )
    inertia = parse_scene(text).bodies[0].inertia
    np.testing.assert_array_equal(inertia, inertia.T)
    assert inertia[0, 1] == pytest.approx(5e-11)


def test_body_spec_is_a_deprecated_alias_of_the_rigid_body() -> None:
    import mechmanip.app.scene as module

    with pytest.warns(DeprecationWarning, match="BodySpec is deprecated"):
        alias = module.BodySpec
    assert alias is RigidBody


def test_penetration_tol_is_a_deprecated_keyword() -> None:
    text = (
        '[[bodies]]\nname = "box"\nshape = "box"\nsize = [2.0, 1.0]\nmass = 1.0\n'
        "[[fixed]]\nnormal = [0.0, 1.0]\noffset = -0.5\n"
    )
    scene = parse_scene(text)
    with pytest.warns(DeprecationWarning, match="penetration_rtol"):
        sim = scene.simulator(penetration_tol=1e-6)
    np.testing.assert_allclose(sim.gaps().min(), 0.0, atol=1e-12)
    with pytest.raises(TypeError, match="unexpected keyword argument 'tol'"):
        scene.simulator(tol=1e-6)


def test_initial_pose_is_of_the_file_frame_and_loads_apply() -> None:
    scene = parse_scene(
        """
        [[bodies]]
        name = "l"
        shape = "polygon"
        vertices = [[0, 0], [2, 0], [2, 1], [0, 1]]
        mass = 1.0
        [[initial]]
        body = "l"
        pose = [1.0, 2.0, 1.5707963267948966]
        [[loads]]
        force = [3.0, 0.0]
        point = [0.0, 1.0]
        body = "l"
        """
    )
    sim = scene.simulator()
    # the centroid (1, 0.5) of the file frame, rotated by 90 degrees, is at (1 - 0.5, 2 + 1)
    np.testing.assert_allclose(sim.position[0], [0.5, 3.0], atol=1e-12)
    np.testing.assert_allclose(sim.applied[0], [3.0, 0.0, -3.0])


def test_a_body_without_initial_state_starts_with_its_file_frame_at_the_origin() -> None:
    # the L of the allen wrench, centroid (0.8, 0.3) by hand: arm 3 x 0.2 (area 0.6, centroid
    # (1.5, 0.1)) plus leg 0.2 x 0.8 (area 0.16, centroid (0.1, 0.6))
    cx = (0.6 * 1.5 + 0.16 * 0.1) / 0.76
    cy = (0.6 * 0.1 + 0.16 * 0.6) / 0.76
    scene = parse_scene(
        """
        [[bodies]]
        name = "wrench"
        shape = "polygon"
        vertices = [[0, 0], [3, 0], [3, 0.2], [0.2, 0.2], [0.2, 1], [0, 1]]
        density = 1.0
        [[fixed]]
        normal = [0.0, 1.0]
        """
    )
    sim = scene.simulator()
    np.testing.assert_allclose(sim.position[0], [cx, cy], atol=1e-12)
    assert float(sim.gaps().min()) == pytest.approx(0.0, abs=1e-12)  # resting on y = 0


@pytest.mark.parametrize(
    ("initial", "where"),
    [("[[initial]]\nbody = \"box\"\npose = [0.0, 0.3, 0.0]", "initial[0].pose"),
     ("", "bodies[0] (no [[initial]] pose)")],
)  # fmt: skip
def test_a_body_starting_inside_fixed_geometry_is_a_scene_error(initial: str, where: str) -> None:
    text = (
        '[[bodies]]\nname = "box"\nshape = "box"\nsize = [2.0, 1.0]\nmass = 1.0\n'
        "[[fixed]]\nnormal = [0.0, 1.0]\noffset = 0.4\n" + initial
    )
    with pytest.raises(SceneError) as info:
        parse_scene(text, source="deep.toml").simulator()
    # the box's lowest face is at y = 0.3 - 0.5 = -0.2 (or -0.5 at the origin): 0.6 or 0.9 deep
    depth = "0.6" if initial else "0.9"
    assert str(info.value) == (
        f"deep.toml: {where}: expected body 'box' outside the fixed geometry, "
        f"got it {depth} deep inside fixed[0]"
    )


@pytest.mark.parametrize("char", ["\u001b", "\u0000", "\n", "\u202e", "\u2028"])
@pytest.mark.parametrize("field", ["scene.name", "scene.reference", "bodies[0].name"])
def test_text_fields_reject_control_characters(char: str, field: str) -> None:
    def doc(name: str, reference: str, body: str) -> str:
        body_table = {"name": body, "shape": "disc", "radius": 1, "mass": 1}
        return json.dumps({"scene": {"name": name, "reference": reference}, "bodies": [body_table]})

    bad = "a" + char + "b"
    text = {
        "scene.name": doc(bad, "r", "b"),
        "scene.reference": doc("n", bad, "b"),
        "bodies[0].name": doc("n", "r", bad),
    }[field]
    expected = (
        f"s.json: {field}: expected a single line of printable text, "
        f"got control character U+{ord(char):04X} at position 1"
    )
    with pytest.raises(SceneError, match=re.escape(expected)):
        parse_scene(text, source="s.json", format="json")
    # any printable unicode is fine in names, and a description may span lines
    assert parse_scene(doc("caf\u00e9 \U0001f600", "r", "b"), format="json").info.name == (
        "caf\u00e9 \U0001f600"
    )
    multi = json.dumps({"scene": {"description": "line 1\nline 2\ttab"}})
    assert parse_scene(multi, format="json").info.description == "line 1\nline 2\ttab"


def test_loads_are_wrenches_about_the_origin() -> None:
    s = parse_scene("[[loads]]\nforce = [1, 2, 3]\npoint = [0, 0, 1]\ntorque = [0, 0, 1]")
    np.testing.assert_allclose(s.load_wrench(), [1, 2, 3, -2, 1, 1])
    assert s.dim == 3


def test_import_stays_light() -> None:
    code = (
        "import sys, mechmanip, mechmanip.app.scene, mechmanip.app.cli\n"
        "heavy = [m for m in sys.modules if m.split('.')[0] in ('sympy', 'cvxpy', 'scipy')"
        " or m.startswith(('mechmanip.lcp', 'mechmanip.convex', 'mechmanip.symbolic'))]\n"
        "assert not heavy, heavy\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


# ----------------------------------------------------------------------------
# errors name the file, the field and what was expected
# ----------------------------------------------------------------------------

GOOD = "[[contacts]]\npoint = [1.0, 0.0]\nnormal = [-1.0, 0.0]\nmu = 0.5\n"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            GOOD + "colour = 1\n",
            "s.toml: contacts[0].colour: unknown field; expected one of: model, mu, normal, point",
        ),
        ("[[contacts]]\npoint = [1.0, 0.0]\n", "contacts[0].normal: expected a value"),
        (GOOD.replace("0.5", '"high"'), 'contacts[0].mu: expected a number, got "high"'),
        (GOOD.replace("0.5", "true"), "contacts[0].mu: expected a number, got true"),
        (GOOD.replace("0.5", "nan"), "contacts[0].mu: expected a finite number, got nan"),
        (GOOD.replace("0.5", "-inf"), "contacts[0].mu: expected a finite number"),
        (GOOD.replace("0.5", "-0.1"), "contacts[0].mu: expected a number >= 0, got -0.1"),
        (GOOD.replace("0.5", "1e308"), "contacts[0].mu: expected a number of magnitude at most"),
        (GOOD.replace("[-1.0, 0.0]", "[0.0, 0.0]"), "contacts[0].normal: expected a non-zero"),
        (
            GOOD.replace("[-1.0, 0.0]", "[0.0, 0.0, 1.0]"),
            "contacts[0].normal: expected a list of 2",
        ),
        (GOOD.replace("[1.0, 0.0]", "[1.0, 0.0, 0.0, 0.0]"), "contacts[0].point: expected a list"),
        (GOOD.replace("[1.0, 0.0]", "[1.0, [0.0]]"), "contacts[0].point[1]: expected a number"),
        (GOOD + 'model = "frictionless"\n', "contacts[0].mu: expected 0 for a frictionless"),
        (GOOD + 'model = "sticky"\n', "contacts[0].model: expected one of 'frictionless'"),
        (GOOD + "[[fixed]]\nnormal = [0, 0, 1]\n", "fixed[0].normal: expected 2-dimensional"),
        (GOOD[:40], "s.toml: cannot parse TOML"),
        ("contacts = 3\n", "contacts: expected a list, got 3"),
        ("[scene]\ndim = 4\n", "scene.dim: expected an integer in [2, 3], got 4"),
        ("[simulation]\nh = 0\n", "simulation.h: expected a number >= 1e-09, got 0"),
        ("[simulation]\nmethod = 'euler'\n", "simulation.method: expected one of"),
        ("[[bodies]]\nname = 'b'\nshape = 'disc'\nradius = 1.0\n", "bodies[0].mass: expected"),
        (
            "[[bodies]]\nname = 'b'\nshape = 'polygon'\nmass = 1.0\n"
            "vertices = [[0, 0], [1, 1], [1, 0], [0, 1]]\n",
            "bodies[0].vertices: expected a simple polygon",
        ),
        (
            "[[bodies]]\nname = 'b'\nshape = 'disc'\nradius = 1.0\nmass = 1.0\n"
            "[[initial]]\nbody = 'c'\n",
            'initial[0].body: expected the name of a body in [[bodies]], got "c"',
        ),
        (
            "[[bodies]]\nname = 'b'\nshape = 'disc'\nradius = 1.0\nmass = 1.0\n"
            "[simulation]\nh = 1e-9\nduration = 1000.0\n",
            "simulation.duration: expected at most",
        ),
        (
            "[[bodies]]\nname = 'b'\nshape = 'points'\npoints = [[0, 0, 0]]\nmass = 1.0\n"
            "inertia = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]\n",
            "bodies[0].inertia: expected a positive-definite matrix",
        ),
        (
            "[[bodies]]\nname = 'b'\nshape = 'box'\nsize = [1e6, 1e6, 1e6]\ndensity = 2.0\n",
            "bodies[0].density: expected a mass of at most 1e+09, got mass 2e+18",
        ),
    ],
)
def test_errors_name_file_field_and_expectation(text: str, message: str) -> None:
    with pytest.raises(SceneError) as info:
        parse_scene(text, source="s.toml")
    assert message in str(info.value)
    assert "\n" not in str(info.value)
    assert isinstance(info.value, ValidationError) and isinstance(info.value, ValueError)


def test_json_specific_errors() -> None:
    dup = '{"contacts": [], "contacts": []}'
    with pytest.raises(SceneError, match="duplicate key 'contacts'"):
        parse_scene(dup, source="s.json", format="json")
    with pytest.raises(
        SceneError, match=r"analysis\.torque_scale: expected a finite number, got nan"
    ):
        parse_scene('{"analysis": {"torque_scale": NaN}}', source="s.json", format="json")
    with pytest.raises(SceneError, match="magnitude at most"):
        parse_scene('{"analysis": {"torque_scale": 1' + "0" * 400 + "}}", format="json")
    deep = '{"contacts": ' + "[" * 100_000 + "]" * 100_000 + "}"
    with pytest.raises(SceneError, match=re.escape("s.json: ")):
        parse_scene(deep, source="s.json", format="json")
    with pytest.raises(SceneError, match="expected a table"):
        parse_scene("[1, 2]", format="json")


def test_file_errors(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="cannot read the file"):
        load_scene(tmp_path / "missing.toml")
    with pytest.raises(SceneError, match=re.escape("expected a .toml or .json scene file")):
        load_scene(tmp_path / "scene.yaml")
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe[[contacts]]")
    with pytest.raises(SceneError, match="expected UTF-8 text"):
        load_scene(bad)
    with pytest.raises(SceneError, match="cannot read the file"):
        load_scene(tmp_path / "dir.toml" if (tmp_path / "dir.toml").mkdir() is None else "")


def test_commands_require_their_tables() -> None:
    empty: Scene = parse_scene("", source="e.toml")
    with pytest.raises(SceneError, match=re.escape("e.toml: contacts: expected at least one")):
        empty.engine_contacts()
    with pytest.raises(SceneError, match=re.escape("e.toml: loads: expected at least one")):
        empty.load_wrench()
    with pytest.raises(SceneError, match=re.escape("e.toml: bodies: expected at least one")):
        empty.simulator()


def test_magnitude_bound_is_documented() -> None:
    assert MAX_MAGNITUDE == 1e9
    parse_scene(GOOD.replace("[1.0, 0.0]", "[1e9, 0.0]"))
    with pytest.raises(SceneError):
        parse_scene(GOOD.replace("[1.0, 0.0]", "[1.0000001e9, 0.0]"))


def test_the_documented_format_is_a_valid_scene() -> None:
    import mechmanip.app.scene as module

    doc = module.__doc__ or ""
    text = "\n".join(_indented(doc.split("::\n\n", 1)[1]))
    scene = parse_scene(text, source="docstring")
    assert scene.dim == 2 and len(scene.contacts) == 1 and scene.bodies[0].name == "wrench"
    assert scene.simulation.method == "stewart-trinkle" and scene.analysis.edges == 8
    scene.simulator()


def _indented(text: str) -> list[str]:
    lines = []
    for line in text.splitlines():
        if line and not line.startswith("    "):
            break
        lines.append(line[4:])
    return lines
