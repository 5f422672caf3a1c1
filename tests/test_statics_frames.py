"""Frame- and scale-free statics (issue 17): decisions survive translation, rotation and
scaling against an independent LP reference; answers right at the boundary; readable results."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

from mechmanip import Contact
from mechmanip.convex.closure import force_closure, form_closure
from mechmanip.convex.examples import beam_in_chasm, pipe_clamp
from mechmanip.convex.static_equilibrium import equilibrium
from mechmanip.screws import power_covector


def _reference_generators(
    points: np.ndarray, normals: np.ndarray, mu: float | np.ndarray, edges: int
) -> np.ndarray:
    """Rows: the inscribed-pyramid wrench generators about the centroid, moments / radius."""
    c = points.mean(axis=0)
    q = points - c
    scale = float(np.max(np.linalg.norm(q, axis=1)))
    rows = []
    for p, n, m in zip(q, normals, np.broadcast_to(mu, len(q)), strict=True):
        if p.shape[0] == 2:
            t = np.array([-n[1], n[0]])
            for f in (n - m * t, n + m * t):
                rows.append([f[0], f[1], (p[0] * f[1] - p[1] * f[0]) / scale])
        else:
            a = np.eye(3)[np.argmin(np.abs(n))]
            t1 = np.cross(a, n)
            t1 /= np.linalg.norm(t1)
            t2 = np.cross(n, t1)
            for ang in 2 * np.pi * np.arange(edges) / edges:
                f = n + m * (np.cos(ang) * t1 + np.sin(ang) * t2)
                rows.append([*f, *(np.cross(p, f) / scale)])
    return np.array(rows)


def _reference_margin(points: np.ndarray, normals: np.ndarray, mu: float, edges: int) -> float:
    """max s: G t >= s |t|_inf <= 1 on centroid-referenced, radius-scaled generators (linprog).

    Positive: an escape exists (no closure); 0: closure (or the boundary)."""
    g = _reference_generators(points, normals, mu, edges)
    k, d = g.shape
    res = linprog(
        np.r_[np.zeros(d), -1.0], A_ub=np.hstack([-g, np.ones((k, 1))]), b_ub=np.zeros(k),
        bounds=[(-1, 1)] * d + [(None, None)], method="highs",
    )  # fmt: skip
    return float(-res.fun)


def _hull_epsilon(g: np.ndarray) -> float:
    """Reference (qhull): the depth of 0 inside conv(rows of g) relative to max|g_i|;
    negative (a facet's violation, at most the distance) when 0 is outside."""
    try:
        hull = ConvexHull(g)
    except QhullError:
        return -math.inf
    return float(np.min(-hull.equations[:, -1])) / float(np.max(np.linalg.norm(g, axis=1)))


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


# --- the boundary band (issue 17, point 3): right outside 1e-9, certified inside ---------

#: The relative margin outside which every decision must match the reference.
BAND = 1e-9

#: Found by the qhull reference: hull epsilon 7.44e-9 (5.4e-9 relative), once answered "no"
#: by an escape that only almost separated (powers >= -3e-8).
NEAR_CLOSURE = [
    [[-0.17269709928934013, -1.1248397897807594, 0.11365941918812233],
     [-0.782949840939441, 0.41056817596135736, 0.46735780667564325], 0.396068238510583],
    [[-0.8690206705676363, 0.8397192222753503, 0.8023759604190973],
     [0.7284040574211333, -0.6809580473984028, -0.07565491930988419], 0.45396314291853923],
    [[0.7844849903695092, -0.34283018676025284, 0.3720978919985014],
     [-0.9837096471671106, -0.014297486274452858, -0.17919517838544322], 0.2514485763516634],
    [[-0.22692597677206205, -0.6680691100339293, -0.58273073248166],
     [0.3294889167757814, 0.40183240465217285, 0.85438151448482], 0.3869692571049369],
]  # fmt: skip


def _assert_certificate(r, g_ref: np.ndarray, shift: np.ndarray | None = None) -> None:
    """The certificate re-checks at the stated band, on the reference's own generators."""
    size = float(np.max(np.linalg.norm(g_ref, axis=1)))
    if r.holds:
        k = r.multipliers
        assert k is not None and float(k.min()) > 0.0 and k.sum() == pytest.approx(1.0)
        assert float(np.linalg.norm(g_ref.T @ k)) <= 2 * BAND * size
        w = np.asarray(r.wrenches)
        scale = np.abs(w) @ np.abs(k)
        assert np.all(np.abs(w @ k) <= 1e-8 * np.maximum(scale, 1.0))
    else:
        t = r.escape_twist
        assert t is not None
        u = power_covector(t)
        dim = 2 if g_ref.shape[1] == 3 else 3
        # the caller's covector as one of the reference frame: moments about the centroid
        ref = np.asarray(r.reference)
        nu = u.copy()
        if dim == 2:
            nu[:2] = u[:2] + u[2] * np.array([-ref[1], ref[0]])
        else:
            nu[:3] = u[:3] - np.cross(ref, u[3:])
        nu[dim:] *= r.length_scale
        nu /= np.linalg.norm(nu)
        assert float((g_ref @ nu).min()) >= -2 * BAND * size


def test_reproducer_close_to_the_boundary_is_closure() -> None:
    pts = np.array([c[0] for c in NEAR_CLOSURE])
    nrm = np.array([c[1] for c in NEAR_CLOSURE])
    mu = np.array([c[2] for c in NEAR_CLOSURE])
    g_ref = _reference_generators(pts, nrm, mu, 8)
    eps = _hull_epsilon(g_ref)
    assert 5e-9 < eps < 6e-9  # inside closure, above the band
    for shift in (0.0, 1e3, 1e6):
        r = force_closure([Contact(np.add(p, shift), n, mu=m) for p, n, m in NEAR_CLOSURE])
        assert r.holds, (shift, r.stats)
        _assert_certificate(r, g_ref)


def test_beam_in_chasm_just_inside_answers_with_a_rechecked_certificate() -> None:
    mu0 = math.tan(0.2)
    r = force_closure(beam_in_chasm(mu0 * (1 + 1e-7)))
    assert r.holds and r.margin == pytest.approx(1e-7, rel=1e-3)
    for e in (1e-10, 1e-11, 1e-12, -1e-10, -1e-11, -1e-12):
        contacts = beam_in_chasm(mu0 * (1 + e))
        pts = np.array([c.point for c in contacts])
        nrm = np.array([c.normal for c in contacts])
        g_ref = _reference_generators(pts, nrm, mu0 * (1 + e), 8)
        for friction in ("pyramid", "cone"):
            r = force_closure(contacts, friction=friction)
            if friction == "pyramid":
                _assert_certificate(r, g_ref)


def _random_grasp(rng: np.random.Generator, dim: int, n: int):
    if dim == 2:
        ang = rng.uniform(0, 2 * np.pi, n)
        pts = np.column_stack([np.cos(ang), np.sin(ang)]) * rng.uniform(0.5, 1.5, (n, 1))
        nang = ang + np.pi + rng.normal(0, 0.6, n)
        nrm = np.column_stack([np.cos(nang), np.sin(nang)])
    else:
        pts = rng.normal(size=(n, 3))
        nrm = -pts / np.linalg.norm(pts, axis=1, keepdims=True) + rng.normal(0, 0.5, (n, 3))
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return pts, nrm, rng.uniform(0.2, 0.6, n)


def _critical_friction(pts, nrm, mu) -> float | None:
    """The factor of ``mu`` at which the reference hull starts to contain 0 (bisection)."""
    lo, hi = 0.0, 4.0
    if _hull_epsilon(_reference_generators(pts, nrm, mu * hi, 8)) <= 0:
        return None
    if _hull_epsilon(_reference_generators(pts, nrm, mu * lo, 8)) > 0:
        return None
    for _ in range(70):
        mid = 0.5 * (lo + hi)
        inside = _hull_epsilon(_reference_generators(pts, nrm, mu * mid, 8)) > 0
        lo, hi = (lo, mid) if inside else (mid, hi)
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("dim,n", [(2, 3), (2, 4), (3, 3), (3, 4)])
def test_bisected_grasps_answer_right_outside_the_band(dim: int, n: int) -> None:
    rng = np.random.default_rng(17 + 10 * dim + n)
    outside = grasps = 0
    while grasps < 5:
        pts, nrm, mu = _random_grasp(rng, dim, n)
        lam = _critical_friction(pts, nrm, mu)
        if lam is None:
            continue
        grasps += 1
        for e in (1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12):
            for sign in (1.0, -1.0):
                m = mu * lam * (1 + sign * e)
                g_ref = _reference_generators(pts, nrm, m, 8)
                eps = _hull_epsilon(g_ref)
                for shift in (0.0, 1e6):
                    r = force_closure([Contact(p + shift, q, mu=float(mi))
                                       for p, q, mi in zip(pts, nrm, m, strict=True)])  # fmt: skip
                    if abs(eps) > BAND:
                        outside += 1
                        assert r.holds == (eps > 0), (dim, n, sign * e, eps, shift, r.stats)
                    if shift == 0.0:
                        _assert_certificate(r, g_ref)
    assert outside >= 20  # the band does not swallow the test


def test_torque_scale_is_deprecated() -> None:
    pair = [Contact([1, 0], [-1, 0], mu=0.5), Contact([-1, 0], [1, 0], mu=0.5)]
    with pytest.warns(DeprecationWarning, match="torque_scale"):
        old = force_closure(pair, torque_scale=2.0)
    assert old.length_scale == 2.0 and old.holds
    with pytest.warns(DeprecationWarning, match="torque_scale"):
        assert form_closure(pair, torque_scale=2.0).length_scale == 2.0
    from mechmanip import ValidationError

    with pytest.raises(ValidationError):
        force_closure(pair, torque_scale=2.0, length_scale=2.0)


@pytest.mark.parametrize("dim", [2, 3])
def test_batch_decisions_and_escapes_are_frame_free(dim: int) -> None:
    """force_closure_batch decides about each grasp's centroid: moving a batch by 1e6 or
    scaling it by 1e-6..1e6 keeps every decision, and every escape twist is a
    certificate in the caller's frame (each generator does non-negative power)."""
    from mechmanip import Contact
    from mechmanip.convex.closure import force_closure_batch
    from mechmanip.screws import power_covector

    rng = np.random.default_rng(17 + dim)
    b, n = 300, 4 if dim == 3 else 3
    d = rng.normal(size=(b, n, dim))
    d /= np.linalg.norm(d, axis=2, keepdims=True)
    pts = -d * rng.uniform(0.5, 1.5, size=(b, n, 1))
    mu = rng.uniform(0.05, 0.8, size=(b, n))
    base, _ = force_closure_batch(pts, d, mu)
    assert 0 < base.sum() < b  # both answers occur
    for shift, scale in ((1e6, 1.0), (0.0, 1e-6), (0.0, 1e6), (1e6, 1e3)):
        moved = pts * scale + shift
        holds, escape = force_closure_batch(moved, d, mu)
        assert np.array_equal(holds, base), (shift, scale)
        for k in np.nonzero(~holds)[0][:40]:
            g = np.vstack(
                [Contact(moved[k, i], d[k, i], mu[k, i]).wrench_generators() for i in range(n)]
            )
            power = g @ power_covector(escape[k])
            size = np.abs(g) @ np.abs(power_covector(escape[k]))
            assert np.all(power >= -1e-9 * size), (shift, scale, k)
