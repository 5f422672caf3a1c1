"""Scenes the time stepper must get right (issue 16, point 5), against closed forms and
invariants: the restitution drop, stacks at rest, a box pushed by a box, a rolling
sphere, an applied torque; and the fallbacks that keep a solvable step from failing.

The 5-second stacks at h = 1e-3 take minutes; they run when MECHMANIP_SLOW=1.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from mechmanip import RigidBody, SolverError
from mechmanip.lcp import time_stepping
from mechmanip.lcp.contact_detection import face_contacts
from mechmanip.lcp.dynamics import HalfSpace, Simulator

G = 9.81
SLOW = pytest.mark.skipif(
    os.environ.get("MECHMANIP_SLOW") != "1", reason="minutes long: set MECHMANIP_SLOW=1"
)


def _drop(dim: int, h: float, e: float, height: float) -> Simulator:
    if dim == 2:
        box = RigidBody.planar_box(0.2, 0.1, mass=1.0, mu=0.5)
        floor = HalfSpace([0.0, 1.0], 0.0, mu=0.5, restitution=e)
        sim = Simulator([box], [floor], h=h, gravity=[0.0, -G])
        sim.place(0, [0.0, height + 0.05, 0.0])
    else:
        box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0, mu=0.5)
        floor = HalfSpace([0.0, 0.0, 1.0], 0.0, mu=0.5, restitution=e)
        sim = Simulator([box], [floor], h=h, gravity=[0.0, 0.0, -G])
        sim.place(0, [0.0, 0.0, height + 0.05, 0.0, 0.0, 0.0])
    return sim


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("h", [1e-3, 1e-2])
def test_restitution_drop_rebounds_to_e_squared(dim: int, h: float) -> None:
    """A box dropped flat with e = 0.5 rebounds to e^2 of its height: within 2% at
    h = 1e-3. At h = 1e-2 the impact is caught up to one step's travel v h above the floor
    (first order in h), and the rebound starts there: the bound is v h / (e^2 height)
    (25%; measured 11%)."""
    e, height = 0.5, 0.5
    sim = _drop(dim, h, e, height)
    run = sim.run(1.0)
    up = run.poses[:, 0, dim - 1] - 0.05
    after = up[run.times > math.sqrt(2 * height / G) + 0.02]
    speed = math.sqrt(2 * G * height)
    rel = 2e-2 if h <= 1e-3 else speed * h / (e**2 * height)
    assert after.max() == pytest.approx(e**2 * height, rel=rel)
    assert run.penetration.max() < 1e-4


def _stack(sizes: list[float], h: float, shift: tuple[float, float] = (0.0, 0.0)) -> Simulator:
    bodies = [RigidBody.box([s, s, s], mass=1.0, mu=0.5) for s in sizes]
    sim = Simulator(bodies, [HalfSpace([0.0, 0.0, 1.0], 0.0, mu=0.5)], h=h, gravity=[0, 0, -G])
    z = 0.0
    for i, s in enumerate(sizes):
        sim.place(i, [shift[0] * i, shift[1] * i, z + s / 2, 0.0, 0.0, 0.0])
        z += s
    return sim


def _assert_rests(sim: Simulator, duration: float) -> None:
    start = sim._pose_rows().copy()
    run = sim.run(duration, record_steps=True)
    assert run.penetration.max() < 1e-4
    assert np.abs(run.poses[-1] - start).max() < 1e-6
    assert np.abs(run.velocities[-1]).max() < 1e-6
    # the floor carries the whole weight at the last step
    last = run.steps[-1]
    on_floor = last.contacts[:, 2] >= 0
    weight = sum(b.mass for b in sim.bodies) * G * sim.h
    assert last.normal_impulses[on_floor].sum() == pytest.approx(weight, rel=1e-6)


STACKS = {
    "aligned": ([0.1] * 3, (0.0, 0.0)),
    "offset": ([0.1] * 3, (0.03, 0.02)),
    "tapered": ([0.2, 0.18, 0.16], (0.0, 0.0)),
}


@pytest.mark.parametrize("kind", sorted(STACKS))
def test_three_box_stacks_rest(kind: str) -> None:
    """Aligned corners (coincident corners on every edge), offset corners and the
    0.2/0.18/0.16 m stack rest 5 s at h = 1e-2 and 0.3 s at h = 1e-3."""
    sizes, shift = STACKS[kind]
    _assert_rests(_stack(sizes, 1e-2, shift), 5.0)
    _assert_rests(_stack(sizes, 1e-3, shift), 0.3)


@SLOW
@pytest.mark.parametrize("kind", sorted(STACKS))
def test_three_box_stacks_rest_5s_at_1ms(kind: str) -> None:
    sizes, shift = STACKS[kind]
    _assert_rests(_stack(sizes, 1e-3, shift), 5.0)


def test_ten_box_stack_rests() -> None:
    _assert_rests(_stack([0.1] * 10, 1e-2), 1.0)


@SLOW
@pytest.mark.parametrize("shift", [(0.0, 0.0), (0.01, 0.005)])
@pytest.mark.parametrize("h", [1e-3, 1e-2])
def test_ten_box_stack_rests_5s(shift: tuple[float, float], h: float) -> None:
    _assert_rests(_stack([0.1] * 10, h, shift), 5.0)


def test_coincident_corners_get_the_face_normal_and_keep_it_on_ties() -> None:
    """Aligned boxes: every upper corner lies on a lower side face as well as the top
    face; the contact normals are the top face's (least penetration), at every corner of
    the overlap, and a choice made on a tie is kept."""
    box = RigidBody.box([1.0, 1.0, 1.0])
    pos = np.array([[0.0, 0.0, 0.5], [0.0, 0.0, 1.5]])
    choices: dict[tuple[int, ...], int] = {}
    found = face_contacts(
        pos, [np.eye(3)] * 2, [box.points, box.points], [box.faces(), box.faces()],
        [0.0, 0.0], [0.5, 0.5], edges=4, h=0.01, activation=1e-3, choices=choices,
    )  # fmt: skip
    assert found.count == 4
    assert np.allclose(np.abs(found.jn[:, 2]), 1.0) and np.allclose(found.jn[:, :2], 0.0)
    first = dict(choices)
    again = face_contacts(
        pos, [np.eye(3)] * 2, [box.points, box.points], [box.faces(), box.faces()],
        [0.0, 0.0], [0.5, 0.5], edges=4, h=0.01, activation=1e-3, choices=choices,
    )  # fmt: skip
    assert choices == first and np.array_equal(again.jn, found.jn)
    # offset corners: the overlap square's four corners (two are edge crossings)
    pos[1, :2] = [0.25, 0.25]
    found = face_contacts(
        pos, [np.eye(3)] * 2, [box.points, box.points], [box.faces(), box.faces()],
        [0.0, 0.0], [0.5, 0.5], edges=4, h=0.01, activation=1e-3,
    )  # fmt: skip
    points = {tuple(np.round(found.jn[i, :3], 9)) for i in range(found.count)}
    assert found.count == 4 and len(points) == 1


@pytest.mark.parametrize("scale", [1.0, 1e-3, 1e3])
def test_a_box_pushed_by_a_box(scale: float) -> None:
    """A force on the rear box pushes both: a = (F - mu (m1 + m2) g) / (m1 + m2), at
    several length scales (the pushing contact carries m2 (a + mu g))."""
    mu, m1, m2, push = 0.3, 1.0, 2.0, 20.0
    a = (push - mu * (m1 + m2) * G) / (m1 + m2)
    s = 0.1 * scale
    rear = RigidBody.planar_box(s, s, mass=m1, mu=mu)
    front = RigidBody.planar_box(s, s, mass=m2, mu=mu)
    sim = Simulator([rear, front], [HalfSpace([0.0, 1.0], 0.0, mu=mu)], h=1e-3, gravity=[0, -G])
    sim.place(0, [0.0, s / 2, 0.0])
    sim.place(1, [s, s / 2, 0.0])
    sim.apply(0, [push, 0.0, 0.0])
    run = sim.run(0.2)
    assert run.velocities[-1, 0, 0] == pytest.approx(a * 0.2, rel=1e-6)
    assert run.velocities[-1, 1, 0] == pytest.approx(a * 0.2, rel=1e-6)
    assert np.abs(run.velocities[:, :, 2]).max() * s < 1e-9  # neither box tips
    assert run.penetration.max() < 1e-9


def test_a_sphere_rolls_without_slipping() -> None:
    """A sphere launched sliding with no spin ends rolling: v = omega r = 5/7 v0 (the
    friction impulse about the contact point conserves angular momentum)."""
    r, v0 = 0.1, 1.0
    ball = RigidBody.sphere(r, mass=1.0)
    sim = Simulator([ball], [HalfSpace([0.0, 0.0, 1.0], 0.0, mu=0.4)], h=1e-3, gravity=[0, 0, -G])
    sim.place(0, [0.0, 0.0, r, 0.0, 0.0, 0.0], [v0, 0.0, 0.0, 0.0, 0.0, 0.0])
    run = sim.run(0.5)
    v, w = run.velocities[-1, 0, :3], run.velocities[-1, 0, 3:]
    assert v[0] == pytest.approx(5.0 / 7.0 * v0, rel=1e-6)
    assert w[1] * r == pytest.approx(v[0], rel=1e-6)  # rolling about +y moves along +x
    assert abs(v[1]) < 1e-9 and abs(v[2]) < 1e-9
    assert run.penetration.max() < 1e-9


def test_an_applied_torque_spins_a_spatial_box() -> None:
    """A torque about a principal axis: omega_z = n t / I_zz (the gyroscopic term adds to
    applied torques instead of replacing them); on the floor too, without friction."""
    box = RigidBody.box([0.2, 0.2, 0.1], mass=1.0)
    izz = float(box.inertia[2, 2])
    sim = Simulator([box], [], h=1e-3)
    sim.apply(0, [0.0, 0.0, 0.0, 0.0, 0.0, 2.0 * izz])
    assert sim.run(1.0).velocities[-1, 0, 5] == pytest.approx(2.0, rel=1e-12)
    sim = Simulator([box], [HalfSpace([0, 0, 1.0], 0.0)], h=1e-3, gravity=[0, 0, -G])
    sim.place(0, [0.0, 0.0, 0.05, 0.0, 0.0, 0.0])
    sim.apply(0, [0.0, 0.0, 0.0, 0.0, 0.0, 2.0 * izz])
    run = sim.run(1.0)
    assert run.velocities[-1, 0, 5] == pytest.approx(2.0, rel=1e-9)
    assert run.penetration.max() < 1e-9


def test_a_step_lemke_cannot_finish_is_answered_by_the_next_formulation(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """With Lemke failing every time, the QP relaxation answers and the attempts say so;
    with nothing to fall back on, the run raises and names step, time and contacts."""

    def broken(*args: object, **kwargs: object) -> object:
        raise SolverError("lemke: forced failure")

    monkeypatch.setattr(time_stepping, "lemke", broken)
    sim = _drop(2, 1e-2, 0.0, 0.0)
    r = sim.step()
    assert r.holds and "anitescu-qp" in r.stats.solver
    assert r.stats.attempts[0].startswith("lemke: SolverError") and len(r.stats.attempts) >= 4
    assert float(r.normal_impulses.sum()) == pytest.approx(G * 1e-2, rel=1e-6)

    def no_qp(*args: object, **kwargs: object) -> object:
        raise SolverError("clarabel: forced failure")

    monkeypatch.setattr(time_stepping, "anitescu_step", no_qp)
    with pytest.raises(SolverError, match=r"step 2 at t = 0.01 s .*contacts .*\[0, 0, 0\]"):
        sim.step()


@pytest.mark.parametrize("scale,lift", [(1e-3, 0.0), (1e3, 0.0), (1.0, 1e6)])
def test_a_stack_rests_at_other_scales_and_far_from_the_origin(scale: float, lift: float) -> None:
    """The 3-box stack scaled by 1e-3 and 1e3 (lengths times s, times times sqrt(s): the
    same motion, so the same bounds relative to the size), and moved 1e6 m up with its
    floor."""
    s, h = 0.1 * scale, 1e-2 * math.sqrt(scale)
    bodies = [RigidBody.box([s, s, s], mass=1.0, mu=0.5) for _ in range(3)]
    floor = HalfSpace([0.0, 0.0, 1.0], lift, mu=0.5)
    sim = Simulator(bodies, [floor], h=h, gravity=[0, 0, -G], activation=1e-2 * s)
    for i in range(3):
        sim.place(i, [0.0, 0.0, lift + s * (i + 0.5), 0.0, 0.0, 0.0])
    run = sim.run(50 * h, record_steps=True)
    # the bounds of the 0.1 m stack (1e-4 m, 1e-6 m) relative to the size, plus rounding
    # of coordinates near 1e6
    assert run.penetration.max() < 1e-3 * s + 1e-9 * lift
    assert np.abs(run.poses[-1, :, :3] - run.poses[0, :, :3]).max() < 1e-5 * s + 1e-9 * lift
    assert np.abs(run.poses[-1, :, 3:] - run.poses[0, :, 3:]).max() < 1e-9  # no tilt
    assert all(step.holds for step in run.steps)
