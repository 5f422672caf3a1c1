"""Quasidynamic tray tilting (section 10.1): mode maps, the tilt plan, and simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip.errors import ValidationError
from mechmanip.lcp.modes import mode_dynamics
from mechmanip.lcp.tray import (
    AllenWrench,
    TiltModeMap,
    allen_wrench,
    simulate_tilt,
    tilt_mode_map,
    tilt_plan,
)

WRENCH = allen_wrench()
FRICTION_ANGLE = math.atan(WRENCH.mu)


def _gravity(wrench: AllenWrench, start: str, phi: float) -> tuple[object, np.ndarray]:
    body = wrench.planar_body(start)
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
        assert m.modes_at(phi) == tuple(sorted(mode_dynamics(body, w).modes))  # type: ignore[arg-type]


def test_rsrs_cannot_be_produced_by_tilting() -> None:
    """Section 10.1: the triangle of figure 8.9 misses the line at infinity."""
    assert "rsrs" not in tilt_mode_map(WRENCH, "corner").modes


def test_tilt_plan_is_the_combined_map() -> None:
    plan = tilt_plan(WRENCH)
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
    legs = [(w.long * w.thickness, w.long / 2, w.thickness / 2)]
    legs.append(
        ((w.short - w.thickness) * w.thickness, w.thickness / 2, (w.short + w.thickness) / 2)
    )
    legs.append((-(w.chamfer**2) / 2, w.chamfer / 3, w.chamfer / 3))
    area = sum(a for a, _, _ in legs)
    np.testing.assert_allclose(
        w.com, [sum(a * x for a, x, _ in legs) / area, sum(a * y for a, _, y in legs) / area]
    )
    with pytest.raises(ValidationError):
        allen_wrench(long=0.01, short=0.03)
    with pytest.raises(ValidationError):
        tilt_mode_map(w, "middle")
    with pytest.raises(ValidationError):
        w.contacts("corner", 0.1)
    with pytest.raises(ValidationError):
        simulate_tilt(w, "nowhere", 0.0)


def test_plan_reaches_the_corner_in_a_simulator_set_up_here() -> None:
    """Judged check, not through simulate_tilt: the Stewart-Trinkle simulator with the
    outline, walls and in-plane gravity built here, random directions inside the plan,
    tilts and offsets; both starts end at rest in the corner pose."""
    from mechmanip.lcp.dynamics import Body, HalfSpace, Simulator

    w, plan = WRENCH, tilt_plan(WRENCH)
    a, b, t, c = w.long, w.short, w.thickness, w.chamfer
    outline = np.array([[c, 0], [a, 0], [a, t], [t, t], [t, b], [0, b], [0, c]], dtype=float)
    rng = np.random.default_rng(10)
    for _ in range(3):
        phi = plan.start + rng.uniform(0.05, 0.95) * plan.width
        g = 9.81 * math.sin(rng.uniform(0.1, 0.4))
        for offset in (0.0, rng.uniform(0.01, 0.06)):  # the corner start, then the wall start
            walls = [HalfSpace([1.0, 0.0], 0.0, mu=w.mu), HalfSpace([0.0, 1.0], 0.0, mu=w.mu)]
            body = Body(w.mass, [[w.inertia]], outline - w.com, mu=w.mu)
            sim = Simulator([body], walls, h=2e-3, gravity=[g * math.cos(phi), g * math.sin(phi)])
            sim.place(0, [w.com[0] + offset, w.com[1], 0.0])
            final = sim.run(0.8).poses[-1, 0]
            np.testing.assert_allclose(final[:2], w.com, atol=1e-3)
            assert abs(final[2]) * a < 1e-3
