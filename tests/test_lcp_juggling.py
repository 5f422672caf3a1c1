"""Tests of mechmanip.lcp.juggling: the mirror-law juggle against its return maps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mechmanip.errors import FrictionError, ValidationError
from mechmanip.lcp.juggling import MirrorLaw, Puck, juggle
from mechmanip.results import Status


def _energy_map(eta: float, law: MirrorLaw, e: float) -> float:
    """Independent one-dimensional return map ``eta' = a(eta)^2 eta``."""
    kappa = law.kappa0 + law.kappa1 * (eta - law.energy)
    a = kappa * (1.0 + e) + e
    return a * a * eta


def test_vertical_juggle_follows_the_energy_return_map() -> None:
    puck = Puck(radius=0.05, e=0.6, mu=0.0, gravity=10.0)
    law = MirrorLaw(energy=4.0, x_target=0.5, kappa0=0.25, kappa1=-0.02)
    run = juggle(puck, law, (0.5, 1.05), (0.0, 0.0), impacts=12)
    assert run.status is Status.HOLDS and run.holds
    assert run.stats.solver == "mirror-law" and run.stats.status == "juggling"
    assert run.stats.iterations == 12 and run.stats.seconds > 0.0
    eta = puck.gravity * run.apex_heights
    for k in range(len(eta) - 1):
        assert eta[k + 1] == pytest.approx(_energy_map(float(eta[k]), law, puck.e), rel=1e-9)
    np.testing.assert_allclose(run.bar_angles, 0.0, atol=1e-9)  # the mirror meets it level
    np.testing.assert_allclose(run.states[:, 0], 0.5, atol=1e-12)  # no horizontal drift


def test_kappa0_keeps_the_target_energy_fixed() -> None:
    for e in (0.0, 0.3, 0.9):
        puck = Puck(e=e, mu=0.0)
        law = MirrorLaw.tuned(puck, height=0.4, x_target=0.5)
        assert law.kappa0 * (1 + e) + e == pytest.approx(1.0)
        run = juggle(puck, law, (0.5, 0.4 + puck.radius), (0.0, 0.0), impacts=3)
        np.testing.assert_allclose(run.apex_heights, 0.4, rtol=1e-9)


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.8])
def test_converges_to_a_periodic_juggle_from_perturbed_starts(mu: float) -> None:
    rng = np.random.default_rng(int(mu * 10))
    puck = Puck(radius=0.05, e=0.7, mu=mu)
    law = MirrorLaw.tuned(puck, height=0.5, x_target=0.6)
    for _ in range(3):
        x0, y0 = rng.uniform(0.45, 0.8), rng.uniform(0.4, 1.0)
        vx0, w0 = rng.uniform(-0.3, 0.3), rng.uniform(-5, 5)
        run = juggle(puck, law, (x0, y0), (vx0, 0.0), omega=w0, impacts=60)
        assert run.holds
        assert run.converged(5, rtol=1e-3, x_atol=1e-3)
        # periodic: the last two post-impact states agree (spin too, once rolling)
        np.testing.assert_allclose(run.states[-1, :4], run.states[-2, :4], atol=1e-3)
        assert run.energy_changes.max() <= 1e-12  # Poisson impacts never gain energy


def test_flight_is_ballistic_and_never_penetrates_the_bar() -> None:
    puck = Puck(radius=0.05, e=0.7, mu=0.3)
    law = MirrorLaw.tuned(puck, height=0.5, x_target=0.6)
    run = juggle(puck, law, (0.7, 0.9), (0.1, 0.0), impacts=10)
    t, xy = run.trajectory(60)
    starts = np.concatenate([[0.0], run.times[:-1]])
    for k, (t0, t1) in enumerate(zip(starts, run.times, strict=True)):
        sel = np.zeros(len(t), dtype=bool)
        sel[k * 60 : (k + 1) * 60] = True
        tau = t[sel] - t0
        x, y, vx, vy, _ = run.states[k]
        np.testing.assert_allclose(xy[sel, 1], y + vy * tau - 0.5 * puck.gravity * tau**2)
        late = (tau > 0.02 * (t1 - t0)) & (tau < t1 - t0)  # after the reference's jump
        for (px, py), tt in zip(xy[sel][late], tau[late], strict=True):
            vyt = vy - puck.gravity * tt
            theta, _ = law.angle(px, py, vx, vyt, puck)
            gap = -math.sin(theta) * px + math.cos(theta) * py - puck.radius
            assert gap > -1e-9
    # each impact happens on the bar: the puck's centre is R from the bar line
    for k, theta in enumerate(run.bar_angles):
        x, y = run.states[k + 1, :2]
        assert -math.sin(theta) * x + math.cos(theta) * y == pytest.approx(puck.radius, abs=1e-10)


def test_drops_are_results() -> None:
    puck = Puck(e=0.7, mu=0.2)
    bad = MirrorLaw(energy=4.9, x_target=0.6, kappa0=1.5, kappa1=0.5)  # pumps energy up
    run = juggle(puck, bad, (0.6, 0.6), (0.0, 0.0), impacts=30)
    assert run.status is Status.FAILS and not run.holds and not run.converged()
    assert run.stats.status == "dropped" and run.stats.iterations == len(run.times)
    short = juggle(puck, MirrorLaw.tuned(puck, 0.5, 0.6), (1.5, 0.8), (0, 0), bar_length=1.0)
    assert short.status is Status.FAILS and len(short.times) == 0
    assert short.trajectory()[1].shape == (0, 2)


def test_progress_bar_and_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    puck = Puck()
    law = MirrorLaw.tuned(puck, 0.5, 0.6)
    juggle(puck, law, (0.6, 0.8), (0, 0), impacts=3, progress=True)
    assert "juggle" in capsys.readouterr().err
    with pytest.raises(ValidationError, match="above the bar"):
        juggle(puck, law, (0.6, 0.0), (0, 0))
    with pytest.raises(ValidationError, match="impacts"):
        juggle(puck, law, (0.6, 0.8), (0, 0), impacts=-1)
    with pytest.raises(ValidationError, match="restitution"):
        Puck(e=1.0)
    with pytest.raises(FrictionError):
        Puck(mu=-1.0)
    with pytest.raises(ValidationError, match="radius"):
        Puck(radius=0.0)
    with pytest.raises(ValidationError, match="energy_rate"):
        MirrorLaw.tuned(puck, 0.5, 0.6, energy_rate=1.5)
    with pytest.raises(ValidationError, match="x_target"):
        MirrorLaw(4.9, -0.1, 0.2, -0.01)
    with pytest.raises(ValidationError, match="samples"):
        juggle(puck, law, (0.6, 0.8), (0, 0), impacts=1).trajectory(1)


def test_deprecated_tolerance_keyword_warns() -> None:
    puck = Puck(e=0.6, mu=0.0)
    run = juggle(puck, MirrorLaw.tuned(puck, 0.4, 0.5), (0.55, 0.7), (0.0, 0.0), impacts=25)
    assert run.converged(5, rtol=1.0, x_atol=0.1)
    with pytest.warns(DeprecationWarning, match="xtol"):
        assert run.converged(5, rtol=1.0, xtol=0.1)
    with pytest.warns(DeprecationWarning, match="xtol"):  # xtol is used: off target by > 0
        assert not run.converged(5, rtol=1.0, xtol=0.0)
