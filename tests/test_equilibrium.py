"""Static equilibrium (section 6.5): book examples, an independent LP reference, certificates."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import linprog

from mechmanip import Contact, ValidationError, wrench_matrix
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.examples import block_on_incline, pipe_clamp
from mechmanip.convex.examples import triangle_grasp as _triangle_grasp
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.screws import power_covector


def _check(result, contacts=None) -> None:
    w, load = result.wrenches, result.load
    size = max(np.abs(w).max(), np.abs(load).max())
    if result.holds:
        accuracy = (1e-6 if result.stats.solver == "clarabel" else 1e-8) * size
        assert np.all(result.multipliers >= -1e-12) or result.stats.solver == "clarabel"
        assert np.linalg.norm(w @ result.multipliers + load) < accuracy
        assert np.allclose(result.contact_wrenches.sum(axis=0), -load, atol=accuracy)
        return
    u = power_covector(result.escape_twist)
    assert load @ u > 0
    scale = 1e-8 * max(np.abs(w).max(), np.abs(load).max()) * w.shape[1]
    if result.stats.solver in ("nnls", "highs"):
        assert np.min(w.T @ u) >= -scale
    else:  # exact cones: B_i^T u lies in each second-order cone
        offset = 0
        for i in np.unique(result.owner):
            b = w[:, result.owner == i]
            v = b.T @ u
            assert v[0] >= np.linalg.norm(v[1:]) - scale
            offset += b.shape[1]


def test_pipe_clamp_jams_only_from_distance_four() -> None:
    for d, expected in [(1.0, False), (3.0, False), (3.95, False), (4.05, True), (6.0, True)]:
        contacts, load = pipe_clamp(d)
        for friction in ("pyramid", "cone"):
            result = equilibrium(contacts, load, friction=friction)
            assert result.holds is expected, (d, friction)
            _check(result)
    # in general the critical distance is 1 / mu: with mu = 0.5 it is 2
    contacts, load = pipe_clamp(2.05, mu=0.5)
    assert equilibrium(contacts, load).holds
    contacts, load = pipe_clamp(1.95, mu=0.5)
    assert not equilibrium(contacts, load).holds


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.7, 1.5])
def test_block_on_incline_stays_iff_tan_alpha_at_most_mu(mu: float) -> None:
    """Eq. 6.9: at rest iff tan(alpha) <= mu (low centre of mass, so it cannot tip)."""
    for alpha in np.linspace(0.0, 1.4, 29):
        if abs(math.tan(alpha) - mu) < 1e-6:
            continue
        feet, weight = block_on_incline(float(alpha), mu)
        result = equilibrium(feet, weight)
        assert result.holds == (math.tan(alpha) <= mu), alpha
        _check(result)
        if not result.holds:  # the certificate is a slide down the slope
            assert result.escape_twist[0] < 0


def test_beam_in_the_chasm_is_force_closure_and_can_hold_its_weight() -> None:
    """Figure 6.9: with friction the wedged beam is in force closure; without, it falls."""
    walls = [Contact([-1, 0], [1, 0], mu=0.3), Contact([1, 0], [-1, 0], mu=0.3)]
    gravity = np.array([0.0, -1.0, 0.0])
    assert force_closure(walls).holds
    held = equilibrium(walls, gravity)
    assert held.holds
    _check(held)
    # zero contact forces are also consistent with rigid-body mechanics without a load:
    assert equilibrium(walls, np.zeros(3)).multipliers.sum() == 0.0
    smooth = [Contact([-1, 0], [1, 0]), Contact([1, 0], [-1, 0])]
    assert not force_closure(smooth).holds
    fall = equilibrium(smooth, gravity)
    assert not fall.holds and fall.escape_twist[1] < 0


def test_triangle_needs_friction_for_closure() -> None:
    assert not form_closure(_triangle_grasp(0.0)).holds
    lo, hi = 0.0, 2.0
    assert force_closure(_triangle_grasp(hi)).holds
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if force_closure(_triangle_grasp(mid)).holds else (mid, hi)
    mu_min = hi
    assert 0.0 < mu_min < 1.0
    for mu, expected in [(mu_min * 0.95, False), (mu_min * 1.05, True)]:
        for friction in ("pyramid", "cone"):
            assert force_closure(_triangle_grasp(mu), friction=friction).holds is expected


def test_random_equilibria_agree_with_linprog(rng) -> None:
    decided = 0
    for _ in range(300):
        dim = int(rng.choice([2, 3]))
        n = int(rng.integers(1, 5))
        contacts = [
            Contact.from_direction(p, -p + rng.normal(0, 0.5, dim), mu=float(rng.uniform(0, 1)))
            for p in rng.normal(size=(n, dim))
        ]
        load = rng.normal(size=3 if dim == 2 else 6)
        result = equilibrium(contacts, load, edges=6)
        _check(result)
        w, _ = wrench_matrix(contacts, edges=6)
        # reference: minimise the L1 residual of W k + load over k >= 0
        k = w.shape[1]
        d = w.shape[0]
        c = np.concatenate([np.zeros(k), np.ones(2 * d)])
        a_eq = np.hstack([w, np.eye(d), -np.eye(d)])
        lp = linprog(c, A_eq=a_eq, b_eq=-load, bounds=(0, None))
        if abs(lp.fun) < 1e-9 or lp.fun > 1e-6:
            assert result.holds == (lp.fun < 1e-9)
            decided += 1
    assert decided > 250


def test_pyramid_and_cone_agree_in_the_plane(rng) -> None:
    """In the plane the two-edge friction cone is exact, so both formulations agree."""
    for _ in range(150):
        contacts = [
            Contact.from_direction(p, -p + rng.normal(0, 0.5, 2), mu=float(rng.uniform(0, 1)))
            for p in rng.normal(size=(int(rng.integers(1, 4)), 2))
        ]
        load = rng.normal(size=3)
        a = equilibrium(contacts, load)
        b = equilibrium(contacts, load, friction="cone")
        if a.holds != b.holds:
            assert a.residual < 1e-6  # only at the boundary
        _check(a)
        _check(b)


def test_box_on_a_plane_resists_pushes_up_to_mu_times_weight() -> None:
    corners = [(x, y, 0.0) for x in (-1.0, 1.0) for y in (-1.0, 1.0)]
    box = [Contact(p, [0.0, 0.0, 1.0], mu=0.5) for p in corners]
    for push, expected in [(0.4, True), (0.6, False)]:
        # weight 1 at the centre (0, 0, 0.5) plus a horizontal push along x at the same point
        force = np.array([push, 0.0, -1.0])
        load = np.concatenate([force, np.cross([0.0, 0.0, 0.5], force)])
        for friction in ("pyramid", "cone"):
            result = equilibrium(box, load, friction=friction, edges=16, inscribed=False)
            assert result.holds is expected, (push, friction)
            _check(result)
            if not expected:
                assert result.escape_twist[3] > 0.5  # the escape slides the box along +x


def test_equilibrium_rejects_bad_input() -> None:
    c = [Contact([0, 0], [0, 1])]
    with pytest.raises(ValidationError, match=r"shape \(3,\)"):
        equilibrium(c, [0.0, 1.0])
    with pytest.raises(ValidationError, match="finite"):
        equilibrium(c, [0.0, np.nan, 0.0])
    with pytest.raises(ValidationError, match="'pyramid' or 'cone'"):
        equilibrium(c, [0.0, -1.0, 0.0], friction="exact")
    with pytest.raises(ValidationError, match="empty"):
        equilibrium([], [0.0, -1.0, 0.0])


def test_decisions_at_the_boundary_never_raise_and_certificates_check() -> None:
    """Within 1e-6 of the book's critical values the answer may go either way, but it is
    always a decision whose proof checks (the LP and projection fallbacks are exercised)."""
    for d in np.linspace(4.0 - 1e-6, 4.0 + 1e-6, 41):
        contacts, load = pipe_clamp(float(d))
        for friction in ("pyramid", "cone"):
            _check(equilibrium(contacts, load, friction=friction))
    corners = [(x, y, 0.0) for x in (-1.0, 1.0) for y in (-1.0, 1.0)]
    box = [Contact(p, [0.0, 0.0, 1.0], mu=0.5) for p in corners]
    for push in np.linspace(0.5 - 1e-6, 0.5 + 1e-6, 21):
        force = np.array([push, 0.0, -1.0])
        load = np.concatenate([force, np.cross([0.0, 0.0, 0.5], force)])
        _check(equilibrium(box, load, friction="cone"))
    for mu in np.linspace(0.1083335 - 1e-6, 0.1083335 + 1e-6, 41):
        result = force_closure(_triangle_grasp(float(mu)))
        assert result.holds or result.escape_twist is not None


def test_equilibrium_results_follow_the_protocol_and_old_names_warn() -> None:
    import mechmanip.convex.static_equilibrium as module
    from mechmanip.results import Status

    feet = [Contact([-1, 0], [0, 1], mu=0.3), Contact([1, 0], [0, 1], mu=0.3)]
    stays, falls = equilibrium(feet, [0.0, -2.0, 0.0]), equilibrium(feet, [0.0, 2.0, 0.0])
    assert stays.status is Status.EQUILIBRIUM is Status.HOLDS and stays.holds
    assert falls.status is Status.NO_EQUILIBRIUM and falls.escape_twist is not None
    assert stays.stats.solver == "nnls" and stays.stats.seconds >= 0.0
    with pytest.warns(DeprecationWarning, match="EquilibriumStatus"):
        assert module.EquilibriumStatus is Status
    with pytest.warns(DeprecationWarning, match="escape_twist"):
        assert falls.twist is falls.escape_twist
    with pytest.warns(DeprecationWarning, match="solver"):
        assert falls.solver == "nnls"
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert falls.seconds == falls.stats.seconds


def test_the_balance_lp_is_rechecked(monkeypatch: pytest.MonkeyPatch) -> None:
    """A solver answer that fails its certificate is a solver failure, never an answer."""
    import mechmanip.convex.static_equilibrium as module
    from mechmanip.errors import CertificateError, SolverError
    from mechmanip.solvers import LPSolution

    feet = [Contact([-1, 0], [0, 1], mu=0.3), Contact([1, 0], [0, 1], mu=0.3)]

    def no_nnls(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        raise SolverError("forced")

    monkeypatch.setattr(module, "nnls_checked", no_nnls)
    r = equilibrium(feet, [0.0, -2.0, 0.0])
    assert r.holds and r.stats.solver == "highs" and r.stats.attempts == ("nnls", "highs")
    honest = module.solve_lp

    def lying(c: object, **kw: object) -> LPSolution:
        sol = honest(c, **kw)  # type: ignore[arg-type]
        assert sol.x is not None
        x = sol.x * 2.0 if "a_eq" in kw else sol.x  # balance forces off by a factor
        return LPSolution(sol.status, x, sol.objective, None, None, sol.stats)

    monkeypatch.setattr(module, "solve_lp", lying)
    with pytest.raises(CertificateError):
        equilibrium(feet, [0.0, -2.0, 0.0])
