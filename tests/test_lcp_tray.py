"""Quasidynamic tray tilting (section 10.1): mode maps, the tilt plan, and simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip.body import RigidBody
from mechmanip.errors import ValidationError
from mechmanip.geometry import Polygon
from mechmanip.lcp.modes import mode_dynamics
from mechmanip.lcp.tray import (
    TiltModeMap,
    allen_wrench,
    allen_wrench_outline,
    simulate_tilt,
    tilt_mode_map,
    tilt_plan,
    tray_body,
    tray_contacts,
)
from mechmanip.results import Status

#: The default dimensions of the allen wrench (m): long and short legs, bar, chamfer.
LONG, SHORT, THICKNESS, CHAMFER = 0.09, 0.03, 0.006, 0.002
WRENCH = allen_wrench()
FRICTION_ANGLE = math.atan(WRENCH.mu)


def _gravity(wrench: RigidBody, start: str, phi: float) -> tuple[RigidBody, np.ndarray]:
    body = tray_body(wrench, start)
    f = np.array([math.cos(phi), math.sin(phi)]) * wrench.mass
    c = body.com
    return body, np.array([f[0], f[1], c[0] * f[1] - c[1] * f[0]])


def _arc(m: TiltModeMap, mode: str) -> tuple[float, float]:
    (arc,) = [(a, w) for name, a, w in m.arcs if name == mode]
    return arc


def test_corner_map_has_only_the_four_modes_of_figure_10_3() -> None:
    m = tilt_mode_map(WRENCH, "corner")
    assert m.modes == ("ffff", "llss", "ssrr", "ssss")
    assert sum(w for _, _, w in m.arcs) == pytest.approx(2 * math.pi)  # a partition
    # the arcs' ends: the walls' directions and the friction cones' edges
    assert _arc(m, "ssss") == pytest.approx((0.0, math.pi / 2))
    assert _arc(m, "llss") == pytest.approx((math.pi / 2, math.pi / 2 - FRICTION_ANGLE))
    assert _arc(m, "ffff") == pytest.approx(
        (math.pi - FRICTION_ANGLE, math.pi / 2 + 2 * FRICTION_ANGLE)
    )
    assert _arc(m, "ssrr") == pytest.approx(
        (1.5 * math.pi + FRICTION_ANGLE, math.pi / 2 - FRICTION_ANGLE)
    )


def test_wall_map_has_four_modes_one_toward_the_corner() -> None:
    m = tilt_mode_map(WRENCH, "wall")
    assert m.modes == ("ff", "ll", "rr", "ss")
    assert _arc(m, "ll") == pytest.approx((math.pi, math.pi / 2 - FRICTION_ANGLE))
    assert _arc(m, "ss") == pytest.approx((0.0, math.pi))


@pytest.mark.parametrize("start", ["corner", "wall"])
def test_maps_agree_with_the_mode_dynamics_at_sampled_directions(start: str) -> None:
    """Independent: the cone cut (exact arcs) against the per-mode linear programmes."""
    m = tilt_mode_map(WRENCH, start)
    ends = [a for _, a, _ in m.arcs] + [(a + w) % (2 * math.pi) for _, a, w in m.arcs]
    for phi in np.linspace(0.0, 2 * math.pi, 60, endpoint=False) + 0.013:
        if min(abs(math.remainder(phi - e, 2 * math.pi)) for e in ends) < 1e-3:
            continue
        body, w = _gravity(WRENCH, start, phi)
        assert m.modes_at(phi) == tuple(sorted(mode_dynamics(body, w).modes))


def test_rsrs_cannot_be_produced_by_tilting() -> None:
    """Section 10.1: the triangle of figure 8.9 misses the line at infinity."""
    assert "rsrs" not in tilt_mode_map(WRENCH, "corner").modes


def test_tilt_plan_is_the_combined_map() -> None:
    plan = tilt_plan(WRENCH)
    assert plan.status is Status.FOUND and plan.holds and plan.stats.solver == "cone-cut"
    assert plan.start == pytest.approx(math.pi)
    assert plan.width == pytest.approx(math.pi / 2 - FRICTION_ANGLE)
    corner, wall = plan.maps
    for phi in np.linspace(plan.start, plan.start + plan.width, 9)[1:-1]:
        assert corner.modes_at(phi) == ("ffff",) and wall.modes_at(phi) == ("ll",)
    assert not plan.contains(math.pi - 0.1) and not plan.contains(1.5 * math.pi)


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.8])
@pytest.mark.parametrize("start", ["corner", "wall"])
def test_simulated_wrench_reaches_the_corner_from_both_starts(fraction: float, start: str) -> None:
    plan = tilt_plan(WRENCH)
    phi = plan.start + fraction * plan.width
    run = simulate_tilt(WRENCH, start, phi, duration=1.0)
    assert run.in_corner, run.final_pose - run.corner_pose
    assert run.trajectory.penetration.max() < 1e-3


def test_directions_outside_the_plan_fail_in_simulation() -> None:
    # up the left wall (llss) from the corner; the wall start does not move under 1.5 pi
    up = simulate_tilt(WRENCH, "corner", math.pi - FRICTION_ANGLE - 0.3, duration=0.3)
    assert not up.in_corner and up.final_pose[1] > up.corner_pose[1] + 0.01
    stuck = simulate_tilt(WRENCH, "wall", 1.5 * math.pi, duration=0.3)
    assert not stuck.in_corner
    np.testing.assert_allclose(
        stuck.final_pose, stuck.corner_pose + np.array([0.05, 0.0, 0.0]), atol=1e-9
    )


def test_geometry_and_bad_input() -> None:
    w = WRENCH
    # a uniform L: the centre of mass from the two legs' rectangles, less the chamfer
    legs = [(LONG * THICKNESS, LONG / 2, THICKNESS / 2)]
    legs.append(((SHORT - THICKNESS) * THICKNESS, THICKNESS / 2, (SHORT + THICKNESS) / 2))
    legs.append((-(CHAMFER**2) / 2, CHAMFER / 3, CHAMFER / 3))
    area = sum(a for a, _, _ in legs)
    np.testing.assert_allclose(
        w.com, [sum(a * x for a, x, _ in legs) / area, sum(a * y for a, _, y in legs) / area]
    )
    # the model's body: the outline polygon, its centroid and its inertia
    assert isinstance(w, RigidBody) and isinstance(w.shape, Polygon)
    assert w.shape.area == pytest.approx(area)
    np.testing.assert_allclose(w.com, w.shape.centroid)
    assert w.moment == pytest.approx(w.shape.inertia(w.mass))
    # contacts of figure 8.8, counter-clockwise: left wall top, bottom; bottom wall elbow, tip
    points = [c.point.tolist() for c in tray_contacts(w, "corner")]
    assert points == [[0.0, SHORT], [0.0, CHAMFER], [CHAMFER, 0.0], [LONG, 0.0]]
    assert [c.normal.tolist() for c in tray_contacts(w)] == [[1.0, 0.0]] * 2 + [[0.0, 1.0]] * 2
    shifted = tray_body(w, "wall", 0.01)
    np.testing.assert_allclose(shifted.com, w.com + np.array([0.01, 0.0]))
    np.testing.assert_allclose(shifted.shape.vertices, w.shape.vertices + np.array([0.01, 0.0]))
    with pytest.raises(ValidationError):
        allen_wrench(long=0.01, short=0.03)
    with pytest.raises(ValidationError):
        allen_wrench_outline(chamfer=0.01)
    with pytest.raises(ValidationError):
        tilt_mode_map(w, "middle")
    with pytest.raises(ValidationError):
        tray_contacts(w, "corner", 0.1)
    with pytest.raises(ValidationError):  # not resting in the corner
        tray_contacts(RigidBody.polygon([[1, 1], [2, 1], [1, 2]]))
    with pytest.raises(ValidationError):  # no outline
        tray_contacts(RigidBody.disc(0.1))
    with pytest.raises(ValidationError):
        simulate_tilt(w, "nowhere", 0.0)


def test_plan_reaches_the_corner_in_a_simulator_set_up_here() -> None:
    """Judged check, not through simulate_tilt: the Stewart-Trinkle simulator with the
    outline, walls and in-plane gravity built here, random directions inside the plan,
    tilts and offsets; both starts end at rest in the corner pose."""
    from mechmanip.geometry import PointSet
    from mechmanip.lcp.dynamics import HalfSpace, Simulator

    w, plan = WRENCH, tilt_plan(WRENCH)
    a, b, t, c = LONG, SHORT, THICKNESS, CHAMFER
    outline = np.array([[c, 0], [a, 0], [a, t], [t, t], [t, b], [0, b], [0, c]], dtype=float)
    np.testing.assert_allclose(w.shape.vertices, outline)
    rng = np.random.default_rng(10)
    for _ in range(3):
        phi = plan.start + rng.uniform(0.05, 0.95) * plan.width
        g = 9.81 * math.sin(rng.uniform(0.1, 0.4))
        for offset in (0.0, rng.uniform(0.01, 0.06)):  # the corner start, then the wall start
            walls = [HalfSpace([1.0, 0.0], 0.0, mu=w.mu), HalfSpace([0.0, 1.0], 0.0, mu=w.mu)]
            body = RigidBody(w.mass, w.moment, PointSet(outline - w.com), com=[0, 0], mu=w.mu)
            sim = Simulator([body], walls, h=2e-3, gravity=[g * math.cos(phi), g * math.sin(phi)])
            sim.place(0, [w.com[0] + offset, w.com[1], 0.0])
            final = sim.run(0.8).poses[-1, 0]
            np.testing.assert_allclose(final[:2], w.com, atol=1e-3)
            assert abs(final[2]) * a < 1e-3


def test_a_plan_that_does_not_exist_is_a_result() -> None:
    """A tall thin block in the corner tips before it slides (its centre of mass is high
    over a narrow base, tan = 0.1 < mu = 0.25): no direction works, reported as NO_PATH."""
    tall = RigidBody.polygon([[0, 0], [0.01, 0], [0.01, 0.1], [0, 0.1]], mass=1.0, mu=0.25)
    assert len(tray_contacts(tall)) == 4  # the corner vertex touches both walls
    plan = tilt_plan(tall)
    assert plan.status is Status.NO_PATH and not plan.holds and plan.decided
    assert plan.width == 0.0 and not plan.contains(1.2 * math.pi)
    wall = plan.maps[1]
    assert "ll" not in wall.modes and {"fs", "ls"} <= set(wall.modes)  # it tips


def test_deprecated_names_warn() -> None:
    from mechmanip.lcp.tray import AllenWrench

    with pytest.warns(DeprecationWarning, match="AllenWrench"):
        old = AllenWrench(LONG, SHORT, THICKNESS, CHAMFER)
    assert isinstance(old, RigidBody) and old == WRENCH
    with pytest.warns(DeprecationWarning, match="tolerance"):
        run = simulate_tilt(WRENCH, "corner", 5 * math.pi / 4, duration=0.05, tolerance=1e-3)
    assert run.in_corner
