"""Salisbury's contact types (figure 4.8) and grasp mobility M, M', C, C' (section 4.3)."""

from __future__ import annotations

import numpy as np
import pytest

from mechmanip.errors import ValidationError
from mechmanip.planar import grubler, grubler_loops
from mechmanip.planning.mobility import (
    PLANAR_WITH_FRICTION,
    POINT_WITH_FRICTION,
    POINT_WITHOUT_FRICTION,
    SALISBURY_CONTACTS,
    SOFT_FINGER,
    ContactType,
    Finger,
    GraspMobility,
    figure_4_7_hand,
    grasp_mobility,
    salisbury_satisfied,
)


def test_figure_4_8_table() -> None:
    table = [(c.name, c.freedoms) for c in SALISBURY_CONTACTS]
    assert table == [
        ("no contact", 6),
        ("point contact without friction", 5),
        ("line contact without friction", 4),
        ("point contact with friction", 3),
        ("planar contact without friction", 3),
        ("soft finger", 2),
        ("line contact with friction", 1),
        ("planar contact with friction", 0),
    ]
    assert all(c.freedoms + c.constraints == 6 for c in SALISBURY_CONTACTS)


def test_figure_4_7_book_values() -> None:
    mob = grasp_mobility(figure_4_7_hand())
    assert mob.mobility == 6  # "Grübler's formula gives a mobility of six"
    assert (mob.connectivity, mob.connectivity_locked) == (
        6,
        0,
    )  # "satisfies these criteria with C = 6 and C' = 0"
    # the loop form: 9 revolute + 3 spherical joints, two independent loops
    assert mob.mobility == grubler_loops([1] * 9 + [3] * 3, 2, spatial=True)
    assert salisbury_satisfied(mob)


def test_exercises_4_11_and_4_12() -> None:
    frictionless = grasp_mobility(figure_4_7_hand(POINT_WITHOUT_FRICTION))
    assert (frictionless.connectivity, frictionless.connectivity_locked) == (6, 3)
    soft = grasp_mobility(figure_4_7_hand(SOFT_FINGER))
    assert (soft.connectivity, soft.connectivity_locked) == (3, 0)
    assert not salisbury_satisfied(frictionless) and not salisbury_satisfied(soft)


def idle_connectivity(fingers: list[Finger]) -> int:
    """Independent form C = max(0, M) - max(0, M_idle); M_idle: object welded to the palm."""
    n_links = 1 + sum(len(f.joint_freedoms) for f in fingers)  # palm and object one link
    joints = [j for f in fingers for j in f.joint_freedoms] + [f.contact.freedoms for f in fingers]
    idle = grubler(n_links, joints, spatial=True)
    total = grubler(n_links + 1, joints, spatial=True)
    return max(0, min(6, max(0, total) - max(0, idle)))


def test_connectivity_agrees_with_mobility_minus_idle_motions(rng: np.random.Generator) -> None:
    agreed = 0
    for _ in range(300):
        k = int(rng.integers(1, 5))
        fingers = [
            Finger(
                tuple(int(x) for x in rng.integers(1, 2, int(rng.integers(0, 5)))),
                SALISBURY_CONTACTS[int(rng.integers(0, 8))],
            )
            for _ in range(k)
        ]
        mob = grasp_mobility(fingers)
        assert 0 <= mob.connectivity_locked <= mob.connectivity <= 6
        assert mob.mobility_locked <= mob.mobility
        # the two formulas agree whenever each finger chain alone has at most 6 freedoms
        if all(f.freedoms <= 6 for f in fingers):
            assert mob.connectivity == idle_connectivity(fingers)
            agreed += 1
    assert agreed > 50


def test_single_finger_and_planar() -> None:
    weld = grasp_mobility([Finger((), PLANAR_WITH_FRICTION)])
    assert weld == GraspMobility(0, 0, 0, 0)  # object glued to the palm
    # planar: two 2-joint fingers with point contacts of 1 freedom (rolling, no slip)
    planar = grasp_mobility([Finger((1, 1), ContactType("planar rolling", 1))] * 2, spatial=False)
    assert planar.mobility == grubler(6, [1, 1, 1, 1, 1, 1])
    assert planar.connectivity == 3 and planar.connectivity_locked == 0


def test_bad_input() -> None:
    with pytest.raises(ValidationError):
        ContactType("too many", 7)
    with pytest.raises(ValidationError):
        Finger((1, -1), POINT_WITH_FRICTION)
    with pytest.raises(ValidationError):
        Finger((1,), "point")  # type: ignore[arg-type]
    with pytest.raises(ValidationError):
        grasp_mobility([])
    with pytest.raises(ValidationError, match="at most 3"):
        grasp_mobility([Finger((1,), POINT_WITHOUT_FRICTION)], spatial=False)
