"""Time stepping against closed forms: incline, sliding to rest, bouncing, resting boxes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip import RigidBody, Status, ValidationError
from mechmanip.geometry import Faces, PointSet
from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator

G = 9.81


def _incline(alpha: float, mu: float, method: str, h: float = 0.005) -> Simulator:
    block = RigidBody.planar_box(0.2, 0.1, mass=2.0)
    slope = HalfSpace([-math.sin(alpha), math.cos(alpha)], 0.0, mu=mu)
    sim = Simulator([block], [slope], h=h, gravity=[0.0, -G], method=method)
    sim.place(0, [0.0, 0.05 / math.cos(alpha), alpha])
    return sim


@pytest.mark.parametrize("method", ["stewart-trinkle", "anitescu-qp", "anitescu-socp"])
@pytest.mark.parametrize("alpha,mu", [(0.3, 0.5), (0.5, 0.3), (0.6, 0.2)])
def test_block_on_incline(method: str, alpha: float, mu: float) -> None:
    """At rest iff tan(alpha) <= mu, else sliding with acceleration g (sin a - mu cos a)."""
    run = _incline(alpha, mu, method).run(0.4)
    v = run.velocities[-1, 0]
    along = np.array([math.cos(alpha), math.sin(alpha)])
    if math.tan(alpha) <= mu:
        assert np.abs(v).max() < 1e-8
    else:
        expected = -G * (math.sin(alpha) - mu * math.cos(alpha)) * 0.4
        speed = float(v[:2] @ along)
        normal = np.array([-math.sin(alpha), math.cos(alpha)])
        if method == "stewart-trinkle":
            assert speed == pytest.approx(expected, rel=1e-6)
            assert abs(float(v[:2] @ normal)) < 1e-9 and abs(v[2]) < 1e-9
        else:
            # the documented artefact: Anitescu's relaxation lifts a sliding contact off at
            # normal speed mu |u_t|; while airborne there is no friction, so the block hops
            # and slides faster than Coulomb's law allows, though slower than frictionless
            frictionless = -G * math.sin(alpha) * 0.4
            assert frictionless < speed < expected
            lifted = max(float(vel[0, :2] @ normal) for vel in run.velocities)
            assert lifted > 1e-3
    assert run.penetration.max() < 1e-9


def test_sliding_box_stops_after_v2_over_2_mu_g() -> None:
    mu, v0 = 0.4, 2.0
    box = RigidBody.planar_box(0.2, 0.1, mass=1.0)
    sim = Simulator([box], [HalfSpace([0.0, 1.0], 0.0, mu=mu)], h=0.001, gravity=[0.0, -G])
    sim.place(0, [0.0, 0.05, 0.0], [v0, 0.0, 0.0])
    run = sim.run(0.8)
    distance = run.poses[-1, 0, 0]
    exact = v0**2 / (2 * mu * G)
    assert distance == pytest.approx(exact, rel=5e-3)  # first-order in h
    assert abs(run.velocities[-1, 0, 0]) < 1e-9
    assert np.all(np.diff(run.energy) <= 1e-9)  # friction only dissipates


def test_spatial_box_slides_along_a_pyramid_edge_and_stops() -> None:
    mu, v0 = 0.5, 1.5
    box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0)
    sim = Simulator(
        [box], [HalfSpace([0.0, 0.0, 1.0], 0.0, mu=mu)], h=0.002, gravity=[0, 0, -G], edges=4
    )
    sim.place(0, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0], [v0, 0.0, 0.0, 0.0, 0.0, 0.0])
    run = sim.run(0.6)
    assert run.poses[-1, 0, 0] == pytest.approx(v0**2 / (2 * mu * G), rel=1e-2)
    assert np.abs(run.velocities[-1, 0]).max() < 1e-8


def test_ball_bounces_to_e_squared_of_its_height() -> None:
    e, h0 = 0.7, 1.0
    ball = RigidBody.disc(0.1, mass=1.0)
    floor = HalfSpace([0.0, 1.0], 0.0, restitution=e)
    sim = Simulator([ball], [floor], h=1e-4, gravity=[0.0, -G])
    sim.place(0, [0.0, h0 + 0.1, 0.0])
    run = sim.run(1.2)
    heights = run.poses[:, 0, 1] - 0.1
    after = heights[run.times > math.sqrt(2 * h0 / G) + 0.01]
    assert after.max() == pytest.approx(e**2 * h0, rel=2e-2)


def test_resting_spatial_box_and_energy_accounting() -> None:
    box = RigidBody.box([1.0, 0.5, 0.25], mass=3.0)
    sim = Simulator([box], [HalfSpace([0, 0, 1.0], 0.0, mu=0.5)], h=0.01, gravity=[0, 0, -G])
    sim.place(0, [0.0, 0.0, 0.125, 0.0, 0.0, 0.0])
    run = sim.run(0.5, record_steps=True)
    assert np.abs(run.velocities[-1, 0]).max() < 1e-9
    assert np.allclose(run.energy, run.energy[0])
    total = sum(float(s.normal_impulses.sum()) for s in run.steps[1:])
    assert total == pytest.approx(
        3.0 * G * 0.5 - 3.0 * G * 0.01, rel=1e-6
    )  # impulses carry the weight
    assert set(run.steps[-1].modes) == {"f"}


def test_simulator_rejects_bad_input() -> None:
    with pytest.raises(ValidationError, match="at least one body"):
        Simulator([], [])
    with pytest.raises(ValidationError, match="planar or all spatial"):
        Simulator([RigidBody.disc(1.0)], [HalfSpace([0, 0, 1.0])])
    with pytest.raises(ValidationError, match="method"):
        Simulator([RigidBody.disc(1.0)], [], method="euler")
    with pytest.raises(ValidationError, match="restitution"):
        HalfSpace([0.0, 1.0], restitution=1.5)
    with pytest.raises(ValidationError, match="unit vector"):
        HalfSpace([0.0, 2.0])
    with pytest.raises(ValidationError, match="positive-definite"):
        RigidBody(1.0, np.zeros((1, 1)), PointSet(np.zeros((1, 2))))
    with pytest.raises(ValidationError, match="RigidBody"):
        Simulator([object()], [])  # type: ignore[list-item]


@pytest.mark.parametrize("method", ["stewart-trinkle", "anitescu-qp", "anitescu-socp"])
def test_a_stack_of_boxes_rests(method: str) -> None:
    """Two boxes stacked on a floor stay put; the impulses carry the weights."""
    lower = RigidBody.planar_box(1.0, 0.5, mass=2.0, mu=0.5)
    upper = RigidBody.planar_box(0.6, 0.4, mass=1.0, mu=0.5)
    floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    h = 0.01
    sim = Simulator([lower, upper], [floor], h=h, gravity=[0.0, -G], method=method)
    sim.place(0, [0.0, 0.25, 0.0])
    sim.place(1, [0.1, 0.7, 0.0])
    run = sim.run(0.5, record_steps=True)
    assert np.abs(run.velocities[-1]).max() < 1e-6
    assert np.abs(run.poses[-1] - run.poses[0]).max() < 1e-6
    last = run.steps[-1]
    on_floor = last.contacts[:, 2] >= 0
    assert last.normal_impulses[on_floor].sum() == pytest.approx(3.0 * G * h, rel=1e-6)
    between = last.contacts[:, 2] == -1  # the upper box's corners on the lower box's faces
    assert last.normal_impulses[between].sum() == pytest.approx(1.0 * G * h, rel=1e-6)
    assert between.sum() == 2


def test_a_box_sliding_on_a_box_is_slowed_by_their_friction() -> None:
    lower = RigidBody.planar_box(4.0, 0.5, mass=100.0, mu=0.4)
    upper = RigidBody.planar_box(0.4, 0.2, mass=1.0, mu=0.4)
    sim = Simulator([lower, upper], [HalfSpace([0.0, 1.0], 0.0, mu=1.0)], h=0.001, gravity=[0, -G])
    sim.place(0, [0.0, 0.25, 0.0])
    sim.place(1, [-1.0, 0.6, 0.0], [1.0, 0.0, 0.0])
    run = sim.run(0.5)
    travelled = run.poses[-1, 1, 0] - run.poses[0, 1, 0]
    assert travelled == pytest.approx(1.0 / (2 * 0.4 * G), rel=1e-2)


@pytest.mark.parametrize("method", ["stewart-trinkle", "anitescu-qp", "anitescu-socp"])
def test_fixed_polygon_geometry(method: str) -> None:
    """A disc dropped on a fixed box comes to rest on its top face; the box never moves."""
    table = RigidBody.planar_box(2.0, 0.5, mass=1.0, mu=0.5)
    disc = RigidBody.disc(0.1, mass=1.0)
    sim = Simulator([table, disc], [], h=0.002, gravity=[0.0, -G], method=method)
    sim.place(0, [0.0, 0.25, 0.0])
    sim.fix(0)
    sim.place(1, [0.3, 0.65, 0.0])
    run = sim.run(0.6)
    assert np.abs(run.poses[:, 0] - run.poses[0, 0]).max() == 0.0
    assert run.poses[-1, 1, 1] == pytest.approx(0.6, abs=1e-6)  # resting on the top face
    assert abs(run.velocities[-1, 1, 1]) < 1e-6
    with pytest.raises(ValidationError, match="body index"):
        sim.fix(5)


def test_relaxations_on_a_sliding_box_and_applied_forces() -> None:
    """What each relaxation gives for the sliding box: the same stopping distance (to h),
    but the Anitescu relaxations lift the sliding box off the table by tens of millimetres,
    while Stewart-Trinkle keeps it on the surface."""
    mu, v0 = 0.4, 2.0
    stops, lifts = {}, {}
    for method in ("stewart-trinkle", "anitescu-qp", "anitescu-socp"):
        box = RigidBody.planar_box(0.2, 0.1, mass=1.0)
        sim = Simulator(
            [box], [HalfSpace([0.0, 1.0], 0.0, mu=mu)], h=0.001, gravity=[0, -G], method=method
        )
        sim.place(0, [0.0, 0.05, 0.0], [v0, 0.0, 0.0])
        run = sim.run(1.5)
        stops[method] = run.poses[-1, 0, 0]
        lifts[method] = float((run.poses[:, 0, 1] - 0.05).max())
    assert lifts["stewart-trinkle"] < 1e-9
    for method in ("anitescu-qp", "anitescu-socp"):
        assert stops[method] == pytest.approx(stops["stewart-trinkle"], rel=1e-2)
        assert lifts[method] > 1e-3
    # an applied push below mu m g leaves a resting box at rest; above it, it slides
    for push, moves in [(0.3 * G, False), (0.5 * G, True)]:
        box = RigidBody.planar_box(0.2, 0.1, mass=1.0)
        sim = Simulator([box], [HalfSpace([0.0, 1.0], 0.0, mu=mu)], h=0.01, gravity=[0, -G])
        sim.place(0, [0.0, 0.05, 0.0])
        sim.apply(0, [push, 0.0, 0.0])
        v = sim.run(0.5).velocities[-1, 0, 0]
        assert bool(v > 1e-6) == moves
        if moves:
            assert v == pytest.approx((push - mu * G) * 0.5, rel=1e-6)


@pytest.mark.parametrize("method", ["stewart-trinkle", "anitescu-socp"])
def test_spatial_stack_and_fixed_box(method: str) -> None:
    """Spatial box-box contacts: a box rests on a box on the floor, and a ball comes to
    rest on a fixed box (fixed spatial geometry)."""
    lower = RigidBody.box([1.0, 1.0, 0.4], mass=2.0, mu=0.5)
    upper = RigidBody.box([0.4, 0.4, 0.2], mass=1.0, mu=0.5)
    h = 0.01
    sim = Simulator(
        [lower, upper],
        [HalfSpace([0, 0, 1.0], 0.0, mu=0.5)],
        h=h,
        gravity=[0, 0, -G],
        method=method,
    )
    sim.place(0, [0.0, 0.0, 0.2, 0.0, 0.0, 0.0])
    sim.place(1, [0.1, -0.1, 0.5, 0.0, 0.0, 0.0])
    run = sim.run(0.3, record_steps=True)
    assert np.abs(run.velocities[-1]).max() < 1e-6
    last = run.steps[-1]
    between = last.contacts[:, 2] == -1
    assert between.sum() == 4  # the upper box's bottom corners on the lower box's top face
    assert last.normal_impulses[between].sum() == pytest.approx(1.0 * G * h, rel=1e-5)
    assert last.normal_impulses[~between].sum() == pytest.approx(3.0 * G * h, rel=1e-5)

    table = RigidBody.box([2.0, 2.0, 0.5], mass=1.0, mu=0.5)
    ball = RigidBody.sphere(0.1, mass=1.0)
    sim = Simulator([table, ball], [], h=0.002, gravity=[0, 0, -G], method=method)
    sim.place(0, [0.0, 0.0, 0.25, 0.0, 0.0, 0.0])
    sim.fix(0)
    sim.place(1, [0.2, 0.3, 0.7, 0.0, 0.0, 0.0])
    run = sim.run(0.6)
    assert run.poses[-1, 1, 2] == pytest.approx(0.6, abs=1e-6)
    assert np.abs(run.poses[:, 0] - run.poses[0, 0]).max() == 0.0


def test_pyramid_friction_is_anisotropic() -> None:
    """With a 4-edge inscribed pyramid (edges along the tangent axes) friction is weaker
    between the edges: sliding at 45 degrees stops sqrt(2) times farther than along an edge."""
    mu, v0 = 0.5, 1.5
    exact = v0**2 / (2 * mu * G)
    distances = []
    for angle in (0.0, math.pi / 4):
        box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0)
        sim = Simulator(
            [box], [HalfSpace([0, 0, 1.0], 0.0, mu=mu)], h=0.001, gravity=[0, 0, -G], edges=4
        )
        v = [v0 * math.cos(angle), v0 * math.sin(angle), 0.0, 0.0, 0.0, 0.0]
        sim.place(0, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0], v)
        run = sim.run(1.0)
        distances.append(float(np.hypot(*run.poses[-1, 0, :2])))
    assert distances[0] == pytest.approx(exact, rel=1e-2)
    assert distances[1] == pytest.approx(math.sqrt(2) * exact, rel=1e-2)


def test_planar_sliding_modes_follow_the_symbolic_convention() -> None:
    """On a floor, sliding toward +x is mode 'r' (as in mechmanip.symbolic.contact_dynamics)."""
    for v, mode in [(1.0, "r"), (-1.0, "l")]:
        box = RigidBody.planar_box(0.2, 0.1)
        sim = Simulator([box], [HalfSpace([0.0, 1.0], 0.0, mu=0.2)], h=0.001, gravity=[0, -G])
        sim.place(0, [0.0, 0.05, 0.0], [v, 0.0, 0.0])
        sim.step()
        assert set(sim.step().modes) == {mode}


@pytest.mark.parametrize("method", ["stewart-trinkle", "anitescu-qp"])
def test_a_fast_plastic_body_is_caught_before_it_penetrates(method: str) -> None:
    """A disc falls at 20 m/s, 0.2 m per step, 200 times the activation distance. The floor
    contact enters the step that would cross it, so the disc stops on the floor: no
    penetration and, with restitution 0, no rebound (a contact found only after it
    penetrated was once pushed out at gap / h)."""
    floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    sim = Simulator([RigidBody.disc(0.1)], [floor], h=0.01, gravity=[0, -9.81], method=method)
    sim.place(0, [0.0, 0.55, 0.0], velocity=[0.0, -20.0, 0.0])
    heights, speeds = [], []
    for _ in range(10):
        sim.step()
        heights.append(float(sim.position[0, 1]))
        speeds.append(float(sim.velocity[0, 1]))
    assert min(heights) >= 0.1 - 1e-9  # the disc's centre never sinks below its radius
    landed = int(np.argmax(np.array(heights) < 0.1 + 1e-9))
    assert landed > 0 and np.allclose(speeds[landed + 1 :], 0.0, atol=1e-6)  # interior point


def test_run_shows_a_progress_bar_on_request(capsys: pytest.CaptureFixture[str]) -> None:
    sim = Simulator([RigidBody.disc(1.0)], [], h=0.1, gravity=[0.0, -1.0])
    quiet = sim.run(1.0)
    assert capsys.readouterr().err == ""
    loud = sim.run(1.0, progress=True)
    assert "10/10" in capsys.readouterr().err
    assert loud.times.shape == quiet.times.shape == (11,)


def test_spatial_pyramids_default_to_the_package_edge_count() -> None:
    from mechmanip.tolerances import PYRAMID_EDGES

    floor = HalfSpace([0, 0, 1.0], 0.0, mu=0.5)
    sim = Simulator([RigidBody.box([0.2, 0.2, 0.1])], [floor], h=0.01, gravity=[0, 0, -G])
    assert sim.edges == PYRAMID_EDGES == 8
    sim.place(0, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0])
    sim.step()
    r = sim.step()
    assert r.contacts.shape[0] == 4 and set(r.modes) == {"f"}
    assert r.normal_impulses.sum() == pytest.approx(G * 0.01, rel=1e-9)


@pytest.mark.parametrize(
    "method,solver,word",
    [("stewart-trinkle", "lemke", "solved"), ("anitescu-qp", "clarabel", "Solved")],
)
def test_step_results_follow_the_result_protocol(method: str, solver: str, word: str) -> None:
    floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5)
    sim = Simulator([RigidBody.disc(0.1)], [floor], h=0.01, gravity=[0, -G], method=method)
    sim.place(0, [0.0, 0.1, 0.0])
    r = sim.step()
    assert r.status is Status.SOLVED and r.holds and r.decided
    assert r.stats.solver.split("/")[0] == solver and r.stats.status == word
    assert r.stats.iterations > 0 and r.stats.seconds >= 0.0
    assert r.stats.inaccurate is False
    sim.place(0, [0.0, 5.0, 0.0])
    free = sim.step()
    assert free.holds and free.stats.solver == "free" and free.contacts.shape == (0, 3)


def test_old_step_status_string_warns() -> None:
    floor = HalfSpace([0.0, 1.0], 0.0)
    sim = Simulator([RigidBody.disc(0.1)], [floor], h=0.01, gravity=[0, -G])
    sim.place(0, [0.0, 0.1, 0.0])
    r = sim.step()
    with pytest.warns(DeprecationWarning, match="solver_status"):
        assert r.solver_status == "lemke"


def test_old_body_type_warns_and_gives_the_equivalent_rigid_body() -> None:
    with pytest.warns(DeprecationWarning, match="Body.planar_box"):
        old = Body.planar_box(0.2, 0.1, mass=2.0, mu=0.3)
    new = RigidBody.planar_box(0.2, 0.1, mass=2.0, mu=0.3)
    assert isinstance(old, RigidBody)
    assert np.array_equal(old.points, new.points) and old.mu == new.mu
    assert np.array_equal(old.inertia, new.inertia)
    for name, args in [("box", ([0.2, 0.3, 0.1],)), ("disc", (0.5,)), ("sphere", (0.5,))]:
        with pytest.warns(DeprecationWarning, match=f"Body.{name}"):
            body = getattr(Body, name)(*args, mass=3.0)
        ref = getattr(RigidBody, name)(*args, mass=3.0)
        assert np.array_equal(body.inertia, ref.inertia) and body.radius == ref.radius
    # hand-built points and packed face rows (width 5): a PointSet with the same faces
    w, hh = 0.1, 0.05
    rows = [[0.0, 1.0, hh, -w, w], [0.0, -1.0, hh, -w, w], [1.0, 0.0, w, -hh, hh],
            [-1.0, 0.0, w, -hh, hh]]  # fmt: skip
    corners = [[-w, -hh], [w, -hh], [w, hh], [-w, hh]]
    with pytest.warns(DeprecationWarning, match="RigidBody"):
        hand = Body(1.0, [[(4 * w * w + 4 * hh * hh) / 12]], corners, faces=rows, mu=0.5)
    assert isinstance(hand.shape, PointSet) and np.array_equal(hand.com, [0.0, 0.0])
    faces = hand.faces()
    assert np.array_equal(faces.tangent, [[-1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    assert np.array_equal(faces.lower[:, 0], [-w, -w, -hh, -hh])
    with pytest.warns(DeprecationWarning), pytest.raises(ValidationError, match="unit face"):
        Body(1.0, [[1.0]], corners, faces=[[0.0, 2.0, hh, -w, w]])
    with pytest.warns(DeprecationWarning), pytest.raises(ValidationError, match="positive-def"):
        Body(1.0, np.zeros((1, 1)), np.zeros((1, 2)))


def test_hand_built_point_sets_with_faces_stack_like_the_builders() -> None:
    """A box as a PointSet with hand-built Faces (spatial: t1 and ranges along t1, n x t1)
    carries another box exactly as the builder's box does."""
    lower = RigidBody.box([1.0, 1.0, 0.4], mass=2.0, mu=0.5)
    f = lower.faces()
    hand = RigidBody(
        2.0,
        lower.inertia,
        PointSet(lower.points, 0.0, Faces(f.normal, f.offset, f.tangent, f.lower, f.upper)),
        com=[0.0, 0.0, 0.0],
        mu=0.5,
    )
    finals = []
    for base in (lower, hand):
        upper = RigidBody.box([0.4, 0.4, 0.2], mass=1.0, mu=0.5)
        floor = HalfSpace([0, 0, 1.0], 0.0, mu=0.5)
        sim = Simulator([base, upper], [floor], h=0.01, gravity=[0, 0, -G])
        sim.place(0, [0.0, 0.0, 0.2, 0.0, 0.0, 0.0])
        sim.place(1, [0.1, -0.1, 0.5, 0.0, 0.0, 0.0])
        run = sim.run(0.2, record_steps=True)
        assert (run.steps[-1].contacts[:, 2] == -1).sum() == 4
        finals.append(run.poses[-1])
    assert np.array_equal(finals[0], finals[1])
