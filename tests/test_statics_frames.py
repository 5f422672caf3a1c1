"""Frame- and scale-free statics (issue 17): decisions survive translation, rotation and
scaling against an independent LP reference; answers right at the boundary; readable results."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import linprog

from mechmanip import Contact
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.examples import beam_in_chasm, pipe_clamp
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.screws import power_covector


def _reference_margin(points: np.ndarray, normals: np.ndarray, mu: float, edges: int) -> float:
    """max s: G t >= s |t|_inf <= 1 on centroid-referenced, radius-scaled generators (linprog).

    Positive: an escape exists (no closure); 0: closure (or the boundary)."""
    c = points.mean(axis=0)
    q = points - c
    scale = float(np.max(np.linalg.norm(q, axis=1)))
    rows = []
    for p, n in zip(q, normals, strict=True):
        if p.shape[0] == 2:
            t = np.array([-n[1], n[0]])
            for f in (n - mu * t, n + mu * t):
                rows.append([f[0], f[1], (p[0] * f[1] - p[1] * f[0]) / scale])
        else:
            a = np.eye(3)[np.argmin(np.abs(n))]
            t1 = np.cross(a, n)
            t1 /= np.linalg.norm(t1)
            t2 = np.cross(n, t1)
            for ang in 2 * np.pi * np.arange(edges) / edges:
                f = n + mu * (np.cos(ang) * t1 + np.sin(ang) * t2)
                rows.append([*f, *(np.cross(p, f) / scale)])
    g = np.array(rows)
    k, d = g.shape
    res = linprog(
        np.r_[np.zeros(d), -1.0], A_ub=np.hstack([-g, np.ones((k, 1))]), b_ub=np.zeros(k),
        bounds=[(-1, 1)] * d + [(None, None)], method="highs",
    )  # fmt: skip
    return float(-res.fun)


def _transforms(dim: int, rng: np.random.Generator):
    q, _ = np.linalg.qr(rng.normal(size=(dim, dim)))
    yield "identity", np.eye(dim), 1.0, np.zeros(dim)
    yield "shift 1e6", np.eye(dim), 1.0, np.full(dim, 1e6)
    yield "shift 577", np.eye(dim), 1.0, np.full(dim, 577.0)
    yield "rotate", q, 1.0, np.zeros(dim)
    for s in (1e-12, 1e-3, 1e3, 1e12):
        yield f"scale {s:g}", q, s, rng.normal(size=dim) * s * 10


def _moved(points, normals, mu, rot, s, shift):
    return [
        Contact(s * (rot @ p) + shift, rot @ n, mu=mu) for p, n in zip(points, normals, strict=True)
    ]


@pytest.mark.parametrize("dim", [2, 3])
def test_random_grasps_keep_their_decisions_in_any_frame(dim: int) -> None:
    rng = np.random.default_rng(17 + dim)
    checked = 0
    for _ in range(40 if dim == 2 else 25):
        n = int(rng.integers(2, 5)) if dim == 2 else int(rng.integers(3, 6))
        points = rng.normal(size=(n, dim))
        normals = rng.normal(size=(n, dim))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        mu = float(rng.uniform(0.0, 0.8))
        margin = _reference_margin(points, normals, mu, 8)
        if 0.0 < margin < 1e-7:
            continue  # too near the boundary for a sharp reference
        expected = margin <= 0.0
        for name, rot, s, shift in _transforms(dim, rng):
            contacts = _moved(points, normals, mu, rot, s, shift)
            result = force_closure(contacts)
            assert result.holds is expected, (name, margin)
            if not result.holds:  # the escape twist checks in the caller's frame
                u = power_covector(result.escape_twist)
                assert (
                    np.min(result.wrenches.T @ u)
                    >= -1e-8 * (np.abs(u) @ np.abs(result.wrenches)).max()
                )
            checked += 1
    assert checked > 100


def test_shifted_cone_closure_is_bracketed_by_the_pyramids() -> None:
    """The issue's reproducer: a grasp the circumscribed pyramid rejects is never reported as
    closure by the exact cones, at the origin or shifted by 577 (or 1e4, 1e6) per axis."""
    rng = np.random.default_rng(577)
    rejected = 0
    for _ in range(60):
        points = rng.normal(size=(5, 3))
        normals = -points / np.linalg.norm(points, axis=1, keepdims=True)
        normals += 0.6 * rng.normal(size=(5, 3))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        mu = float(rng.uniform(0.05, 0.5))
        base = [Contact(p, n, mu=mu) for p, n in zip(points, normals, strict=True)]
        outer = force_closure(base, inscribed=False)
        inner = force_closure(base)
        if not outer.holds and outer.margin < -1e-3:
            rejected += 1
        for shift in (0.0, 577.0, 1e4, 1e6):
            moved = [Contact(c.point + shift, c.normal, mu=mu) for c in base]
            cone = force_closure(moved, friction="cone")
            if not outer.holds and outer.margin < -1e-3:
                assert not cone.holds, shift
            if inner.holds and inner.margin > 1e-3:
                assert cone.holds, shift
    assert rejected >= 5


def test_origin_and_length_scale_do_not_change_decisions() -> None:
    contacts = beam_in_chasm(0.3)
    for origin in ([0.0, 0.0], [1e6, -1e6], [0.3, 5.0]):
        r = force_closure(contacts, origin=origin)
        assert r.holds and np.allclose(r.reference, origin)
    assert force_closure(contacts, length_scale=1e-6).holds
    assert not force_closure(beam_in_chasm(0.1), origin=[1e5, 0.0]).holds
    pairs = (([-1, -1], [0, 1]), ([-1, -1], [1, 0]), ([1, 1], [0, -1]), ([1, 1], [-1, 0]))
    square = [Contact.frictionless(p, n) for p, n in pairs]
    r = form_closure([Contact.frictionless(c.point * 1e9 + 3e6, c.normal) for c in square])
    assert r.holds and r.length_scale == pytest.approx(math.sqrt(2) * 1e9)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_bisection_to_the_boundary_never_raises(sign: float) -> None:
    mu0 = math.tan(0.2)
    for exponent in range(7, 13):
        for friction in ("pyramid", "cone"):
            r = force_closure(beam_in_chasm(mu0 * (1 + sign * 10.0**-exponent)), friction=friction)
            assert r.holds or r.escape_twist is not None
    # bisection of the pipe clamp's critical distance (d = 4), both equilibrium backends
    lo, hi = 3.0, 5.0
    for _ in range(45):
        mid = 0.5 * (lo + hi)
        contacts, load = pipe_clamp(mid)
        holds = equilibrium(contacts, load).holds
        lo, hi = (lo, mid) if holds else (mid, hi)
    assert hi - lo < 1e-12 and abs(hi - 4.0) < 1e-7  # the residual tolerance is 1e-9 * K
    for d in (lo, hi, 4.0):
        contacts, load = pipe_clamp(d)
        for friction in ("pyramid", "cone"):
            r = equilibrium(contacts, load, friction=friction, backend="cvxpy")
            assert r.holds or r.escape_twist is not None


def test_cvxpy_equilibrium_answers_between_3_98_and_3_999() -> None:
    for d in np.linspace(3.98, 3.999, 15):
        contacts, load = pipe_clamp(float(d))
        r = equilibrium(contacts, load, backend="cvxpy")
        assert not r.holds and r.stats.attempts
        u = power_covector(r.escape_twist)
        assert load @ u > 0 and np.min(r.wrenches.T @ u) >= -1e-7


def test_equilibrium_is_frame_free_and_results_are_readable() -> None:
    feet = [Contact([-1, 0], [0, 1], mu=0.5), Contact([1, 0], [0, 1], mu=0.5)]
    shift = np.array([1e6, -2e6])
    for a, expected in ((math.atan(0.49), True), (math.atan(0.51), False)):
        force = np.array([-math.sin(a), -math.cos(a)])
        at = np.array([0.0, 0.1])
        for s, off in ((1.0, np.zeros(2)), (1e3, shift), (1e-3, shift)):
            moved = [Contact(s * c.point + off, c.normal, mu=0.5) for c in feet]
            p = s * at + off
            load = np.r_[force, p[0] * force[1] - p[1] * force[0]]  # moment about the origin
            r = equilibrium(moved, load, origin=p)
            assert r.holds is expected
            if r.holds:
                assert len(r.per_contact) == 2 and all(k.shape == (2,) for k in r.per_contact)
                assert np.allclose(r.contact_forces.sum(axis=0), -force)
    # noise below the tolerance prints as 0
    r = force_closure([Contact([1, 0], [-1, 0]), Contact([-1, 0], [1, 0])])
    assert set(np.abs(r.escape_twist).tolist()) <= {0.0, 1.0}
