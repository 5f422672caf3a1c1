"""Closure and cone decisions against independent references, with certificate checks."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

from mechmanip import Contact, ValidationError, wrench_matrix
from mechmanip.convex.closure import force_closure, force_closure_planar_batch, form_closure
from mechmanip.convex.cones import cone_contains, cone_is_full_space
from mechmanip.errors import CertificateError
from mechmanip.screws import power_covector


def _qhull_closure(w: np.ndarray) -> tuple[bool, float]:
    """Reference: origin strictly inside conv(columns of w); returns (decision, depth)."""
    try:
        hull = ConvexHull(w.T)
    except QhullError:
        return False, 0.0
    depth = float(np.min(-hull.equations[:, -1]))
    return depth > 0.0, depth


def _random_planar_grasp(rng: np.random.Generator, n: int) -> list[Contact]:
    ang = rng.uniform(0, 2 * np.pi, n)
    pts = np.column_stack([np.cos(ang), np.sin(ang)]) * rng.uniform(0.5, 1.5, (n, 1))
    nang = ang + np.pi + rng.normal(0, 0.6, n)
    normals = np.column_stack([np.cos(nang), np.sin(nang)])
    return [
        Contact(p, q, mu=float(m))
        for p, q, m in zip(pts, normals, rng.uniform(0, 0.6, n), strict=True)
    ]


def _check_certificate(result, w: np.ndarray) -> None:
    if result.holds:
        k = result.multipliers
        assert k is not None and np.all(k > 0)
        assert np.linalg.norm(w @ k) <= 1e-8 * max(1.0, np.abs(w).max())
        assert np.linalg.matrix_rank(w) == w.shape[0]
    else:
        t = result.escape_twist
        assert t is not None and np.linalg.norm(t) == pytest.approx(1.0)
        assert np.min(w.T @ power_covector(t)) >= -1e-8


def test_square_with_four_fingers_is_closure_and_pinwheel_is_not() -> None:
    """Figure 5.8 (signs restored) and the pinwheel variation."""
    square = [
        Contact.frictionless([-1, -1], [0, 1]),
        Contact.frictionless([-1, -1], [1, 0]),
        Contact.frictionless([1, 1], [0, -1]),
        Contact.frictionless([1, 1], [-1, 0]),
    ]
    w, _ = wrench_matrix(square)
    assert w.T.tolist() == [[0, 1, -1], [1, 0, 1], [0, -1, -1], [-1, 0, 1]]
    result = form_closure(square)
    assert result.holds and result.margin > 0
    _check_certificate(result, result.wrenches)
    pinwheel = [
        Contact.frictionless([1, -0.5], [-1, 0]),
        Contact.frictionless([-1, 0.5], [1, 0]),
        Contact.frictionless([0.5, 1], [0, -1]),
        Contact.frictionless([-0.5, -1], [0, 1]),
    ]
    w, _ = wrench_matrix(pinwheel)
    assert np.all(w[2] < 0)  # every moment has the same sign
    result = form_closure(pinwheel)
    assert not result.holds and result.margin < 0
    _check_certificate(result, result.wrenches)
    assert result.escape_twist[2] < 0  # the escape is a rotation against the moments


@pytest.mark.parametrize("dim,count", [(2, 3), (3, 6)])
def test_too_few_frictionless_contacts_never_close(dim: int, count: int, rng) -> None:
    """Theorem 5.6: 4 frictionless contacts are needed in the plane, 7 in space."""
    for _ in range(200):
        pts = rng.normal(size=(count, dim))
        contacts = [Contact.from_direction(p, -p + rng.normal(0, 0.3, dim)) for p in pts]
        result = form_closure(contacts)
        assert not result.holds
        _check_certificate(result, result.wrenches)


def test_planar_decisions_agree_with_qhull_and_batch(rng) -> None:
    n_agree = 0
    grasps = [_random_planar_grasp(rng, int(rng.integers(2, 5))) for _ in range(1500)]
    for contacts in grasps:
        result = force_closure(contacts)
        w, _ = wrench_matrix(contacts)
        ref, depth = _qhull_closure(w)
        _check_certificate(result, w)
        if abs(depth) < 1e-7:
            continue
        assert result.holds == ref
        n_agree += 1
    assert n_agree > 1000
    three = [g for g in grasps if len(g) == 3]
    pts = np.array([[c.point for c in g] for g in three])
    nrm = np.array([[c.normal for c in g] for g in three])
    mus = np.array([[c.mu for c in g] for g in three])
    holds, _ = force_closure_planar_batch(pts, nrm, mus)
    single = np.array([force_closure(g).holds for g in three])
    assert np.array_equal(holds, single)
    assert 0.05 < holds.mean() < 0.95  # the sample exercises both answers


def test_spatial_pyramids_sandwich_the_exact_cone(rng) -> None:
    """Inscribed pyramid closure => exact cone closure => circumscribed pyramid closure."""
    both = 0
    for _ in range(120):
        pts = rng.normal(size=(4, 3))
        contacts = [
            Contact.from_direction(p, -p + rng.normal(0, 0.5, 3), mu=float(rng.uniform(0, 1)))
            for p in pts
        ]
        inner = force_closure(contacts, edges=16)
        exact = force_closure(contacts, friction="cone")
        outer = force_closure(contacts, edges=16, inscribed=False)
        assert (not inner.holds) or exact.holds
        assert (not exact.holds) or outer.holds
        for r in (inner, outer):
            _check_certificate(r, r.wrenches)
        if exact.holds:
            both += 1
            y = exact.multipliers
            assert np.linalg.norm(exact.wrenches @ y) < 1e-6
        else:
            t = power_covector(exact.escape_twist)
            for i, c in enumerate(contacts):
                u = c.friction_cone().basis.T @ t
                assert u[0] >= np.linalg.norm(u[1:]) - 1e-6, i
    assert 10 < both < 110


def test_spatial_decision_agrees_with_linprog(rng) -> None:
    """Independent LP: max s with W k = 0, k >= s, sum k = 1; closure iff s > 0 and rank 6."""
    for _ in range(400):
        pts = rng.normal(size=(4, 3))
        contacts = [Contact.from_direction(p, -p + rng.normal(0, 0.4, 3), mu=0.6) for p in pts]
        result = force_closure(contacts, edges=6)
        w = result.wrenches
        k = w.shape[1]
        c = np.zeros(k + 1)
        c[-1] = -1.0
        a_eq = np.vstack([np.hstack([w, np.zeros((6, 1))]), np.hstack([np.ones(k), [0.0]])])
        b_eq = np.concatenate([np.zeros(6), [1.0]])
        a_ub = np.hstack([-np.eye(k), np.ones((k, 1))])
        lp = linprog(c, A_ub=a_ub, b_ub=np.zeros(k), A_eq=a_eq, b_eq=b_eq, bounds=(None, None))
        s = -lp.fun
        if abs(s) < 1e-7:
            continue
        assert result.holds == (s > 0 and np.linalg.matrix_rank(w) == 6)


def test_closure_is_invariant_under_rigid_motion_and_scaling(rng) -> None:
    for _ in range(100):
        contacts = _random_planar_grasp(rng, 3)
        base = force_closure(contacts).holds
        th = rng.uniform(-np.pi, np.pi)
        rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        shift, scale = rng.normal(size=2) * 3, rng.uniform(0.1, 10)
        moved = [Contact(scale * rot @ c.point + shift, rot @ c.normal, mu=c.mu) for c in contacts]
        assert force_closure(moved).holds == base
        assert force_closure(contacts, length_scale=7.0).holds == base


def test_degenerate_and_bad_input() -> None:
    with pytest.raises(ValidationError, match="empty contact list"):
        force_closure([])
    with pytest.raises(ValidationError, match="'pyramid' or 'cone'"):
        force_closure([Contact([0, 0], [0, 1])], friction="exact")
    mixed = [Contact([0, 0], [0, 1]), Contact([0, 0, 0], [0, 0, 1])]
    with pytest.raises(ValidationError, match="mixture"):
        force_closure(mixed)
    # coincident contacts with opposite normals: a line of force, never closure
    pair = [Contact([0, 0], [0, 1], mu=0.0), Contact([0, 0], [0, -1], mu=0.0)]
    result = force_closure(pair)
    assert not result.holds and result.rank == 1
    # zero friction at two antipodal points: no closure; with friction: closure
    squeeze = [Contact([1, 0], [-1, 0], mu=0.0), Contact([-1, 0], [1, 0], mu=0.0)]
    assert not force_closure(squeeze).holds
    assert not force_closure(squeeze, friction="cone").holds


def test_cone_membership_certificates(rng) -> None:
    for _ in range(200):
        g = rng.normal(size=(int(rng.integers(1, 6)), 3))
        v = rng.normal(size=3)
        m = cone_contains(g, v)
        if m.holds:
            assert np.all(m.multipliers >= 0)
            assert np.allclose(g.T @ m.multipliers, v, atol=1e-8)
        else:
            y = m.separating_vector
            assert np.all(g @ y >= -1e-9) and y @ v < 0
    assert cone_is_full_space(np.vstack([np.eye(3), -np.ones((1, 3))])).holds
    assert not cone_is_full_space(np.eye(3)).holds


def test_spatial_batch_agrees_with_single_calls(rng) -> None:
    from mechmanip.convex.closure import force_closure_batch

    b, n = 300, 4
    p = rng.normal(size=(b, n, 3))
    d = -p + rng.normal(0, 0.3, (b, n, 3))
    d /= np.linalg.norm(d, axis=2, keepdims=True)
    mu = rng.uniform(0, 0.8, (b, n))
    holds, escape = force_closure_batch(p, d, mu, edges=6)
    for k in range(b):
        contacts = [Contact(p[k, i], d[k, i], mu=float(mu[k, i])) for i in range(n)]
        single = force_closure(contacts, edges=6)
        assert holds[k] == single.holds
        if not holds[k]:
            w = single.wrenches
            assert np.min(w.T @ power_covector(escape[k])) >= -1e-8
    assert 0.1 < holds.mean() < 0.9


def test_planar_batch_handles_degenerate_grasps() -> None:
    # all contacts at one point with parallel normals: generators on one line
    p = np.zeros((1, 3, 2))
    n = np.tile([0.0, 1.0], (1, 3, 1))
    holds, escape = force_closure_planar_batch(p, n, 0.0)
    assert not holds[0] and np.linalg.norm(escape[0]) == pytest.approx(1.0)
    with pytest.raises(ValidationError, match="unit normals"):
        force_closure_planar_batch(p, 2 * n, 0.0)
    with pytest.raises(ValidationError, match="friction"):
        force_closure_planar_batch(p, n, -1.0)


def test_results_are_read_only() -> None:
    result = force_closure([Contact([0, 0], [0, 1]), Contact([1, 0], [0, 1])])
    for array in (result.wrenches, result.owner, result.escape_twist):
        assert not array.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        result.owner[0] = 5


def test_soft_fingers_close_where_hard_fingers_cannot() -> None:
    """Two opposed hard fingers leave the rotation about their common line free; soft
    fingers resist it by torsional friction."""
    hard = [Contact([1, 0, 0], [-1, 0, 0], mu=0.5), Contact([-1, 0, 0], [1, 0, 0], mu=0.5)]
    soft = [
        Contact([1, 0, 0], [-1, 0, 0], mu=0.5, model="soft_finger", torsion=0.1),
        Contact([-1, 0, 0], [1, 0, 0], mu=0.5, model="soft_finger", torsion=0.1),
    ]
    for friction in ("pyramid", "cone"):
        h = force_closure(hard, friction=friction)
        assert not h.holds
        twist = h.escape_twist / np.linalg.norm(h.escape_twist)
        assert abs(abs(twist[0]) - 1.0) < 1e-6  # the escape is the rotation about the x axis
        assert force_closure(soft, friction=friction).holds


def test_margin_is_invariant_under_rigid_motion_with_the_reference_point(rng) -> None:
    """Moving a planar grasp rigidly (moments about a point moving with it) is an orthogonal
    map of wrench space, which leaves the NNLS certificate and so the margin unchanged."""
    for _ in range(100):
        contacts = _random_planar_grasp(rng, 4)
        base = force_closure(contacts)
        th = rng.uniform(-np.pi, np.pi)
        rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        moved = [Contact(rot @ c.point, rot @ c.normal, mu=c.mu) for c in contacts]
        again = force_closure(moved)
        assert again.holds == base.holds
        assert again.margin == pytest.approx(base.margin, abs=1e-9)


def test_three_nearly_concurrent_frictionless_normals_never_close(rng) -> None:
    """Theorem 5.6: three planar wrenches never positively span the plane's wrench space,
    however nearly their normals meet in a point (a near-singular triple once passed the
    multiplier test within its tolerance)."""
    for _ in range(300):
        centre = rng.normal(size=2)
        angles = rng.uniform(0.0, 2.0 * np.pi, 3)
        contacts = []
        for a in angles:
            n = np.array([np.cos(a), np.sin(a)])
            jitter = rng.normal(size=2) * 10.0 ** float(rng.integers(-14, -8))
            contacts.append(Contact(centre - rng.uniform(0.5, 2.0) * n + jitter, n))
        result = force_closure(contacts)
        assert not result.holds
        w = np.array([c.normal_wrench() for c in contacts])
        assert float((w @ result.escape_twist).min()) >= -1e-9


def test_at_most_d_generators_never_span(rng) -> None:
    for d in (2, 3, 6):
        for k in range(1, d + 1):
            g = rng.normal(size=(k, d))
            test = cone_is_full_space(g)
            assert not test.holds
            assert float((g @ test.separating_vector).min()) >= -1e-12


def test_membership_in_a_thin_cone_gives_a_checked_answer() -> None:
    """Two nearly parallel generators (1e-7 apart) and one nearly opposite span a thin,
    full-rank cone; v is inside it with multipliers near 1e7 (exact rational solve). The
    LPs must be solved tighter than HiGHS's default 1e-7 feasibility (this once raised)."""
    g = np.array(
        [
            [0.16334993500314796, 0.23627186819462, -0.9578582374413719],
            [0.16334980693031778, 0.23627172921408512, -0.9578582935643529],
            [-0.16334980521441034, -0.23627172404926106, 0.9578582951309678],
        ]
    )
    v = np.array([0.2924279084679994, 0.33150532127887017, 0.896989487292256])
    result = cone_contains(g, v)
    assert result.holds
    exact = [2985341.4706154116, 14403571.698614895, 17388913.902325694]
    assert result.multipliers == pytest.approx(exact, rel=1e-5)
    outside = cone_contains(g, -v)
    assert not outside.holds
    y = outside.separating_vector
    assert float((g @ y).min()) >= -1e-8 and float(y @ -v) < 0.0


# -- the one result protocol, and the deprecated names ---------------------------------


def test_closure_results_follow_the_protocol() -> None:
    from mechmanip.convex.examples import pinwheel_fingers, square_fingers
    from mechmanip.results import CERTIFICATE_NAMES, SolverStats, Status

    yes, no = form_closure(square_fingers()), form_closure(pinwheel_fingers())
    assert yes.status is Status.CLOSURE is Status.HOLDS and yes.holds and yes.decided
    assert no.status is Status.NOT_CLOSURE and not no.holds and no.decided
    for r in (yes, no):
        assert isinstance(r.stats, SolverStats) and r.stats.solver in ("nnls", "closed-form")
        assert r.stats.seconds >= 0.0 and not r.stats.inaccurate
    assert "escape_twist" in CERTIFICATE_NAMES and no.escape_twist is not None
    spatial = [
        Contact(p, -p / np.linalg.norm(p), mu=0.5)
        for p in np.array([[1, 1, 1], [-1, -1, 1], [1, -1, -1], [-1, 1, -1]], dtype=float)
    ]
    exact = force_closure(spatial, friction="cone")
    assert exact.holds and exact.stats.solver == "clarabel"
    assert exact.stats.status in ("Solved", "AlmostSolved")
    assert exact.stats.inaccurate == (exact.stats.status == "AlmostSolved")


def test_cone_results_follow_the_protocol() -> None:
    from mechmanip.results import Status

    inside = cone_contains([[1.0, 0.0], [0.0, 1.0]], [1.0, 1.0])
    outside = cone_contains([[1.0, 0.0], [0.0, 1.0]], [-1.0, 0.5])
    assert inside.status is Status.HOLDS and outside.status is Status.FAILS
    y = outside.separating_vector  # CERTIFICATE_NAMES: y . g >= 0, y . x < 0
    assert y is not None and np.all(np.array([[1.0, 0.0], [0.0, 1.0]]) @ y >= 0.0)
    assert float(y @ [-1.0, 0.5]) < 0.0 and inside.stats.solver == "nnls"
    full = cone_is_full_space(np.eye(3))
    assert full.status is Status.FAILS and full.stats.solver == "closed-form"


def test_deprecated_closure_names_warn() -> None:
    import mechmanip.convex.closure as closure_module
    from mechmanip.results import Status

    with pytest.warns(DeprecationWarning, match="ClosureStatus"):
        old = closure_module.ClosureStatus
    assert old is Status and old.CLOSURE is Status.HOLDS
    r = form_closure([Contact.frictionless([0, 0], [0, 1])])
    with pytest.warns(DeprecationWarning, match="solver"):
        assert r.solver == r.stats.solver
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert r.seconds == r.stats.seconds


def test_deprecated_cone_names_warn() -> None:
    m = cone_contains([[1.0, 0.0]], [-1.0, 0.0])
    with pytest.warns(DeprecationWarning, match="separating"):
        old = m.separating
    assert old is not None and m.separating_vector is not None
    np.testing.assert_array_equal(old, -m.separating_vector)  # the old sign: G s <= 0
    t = cone_is_full_space(np.eye(2))
    with pytest.warns(DeprecationWarning, match="escape"):
        assert t.escape is t.separating_vector
    with pytest.warns(DeprecationWarning, match="seconds"):
        assert t.seconds == t.stats.seconds


def test_deprecated_socp_names_warn() -> None:
    from mechmanip.convex.socp import project_onto_cone_sum

    with pytest.warns(DeprecationWarning, match="atol"):
        proj = project_onto_cone_sum([np.eye(2)], np.array([-1.0, 0.0]), tol=1e-9)
    with pytest.warns(DeprecationWarning, match="status"):
        assert proj.status == proj.stats.status == "Solved"


def test_the_lp_fallback_records_highs_and_its_certificate_is_rechecked(monkeypatch) -> None:
    import mechmanip.convex.cones as cones
    from mechmanip.errors import SolverError
    from mechmanip.solvers import LPSolution

    g = np.array([[1.0, 0.0], [0.0, 1.0]])

    def no_nnls(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        raise SolverError("forced")

    monkeypatch.setattr(cones, "nnls_checked", no_nnls)
    outside = cone_contains(g, [-1.0, 0.5])
    assert not outside.holds and outside.stats.solver == "highs"
    assert outside.stats.attempts == ("nnls", "highs")
    honest = cones.solve_lp

    def lying(c: object, **kw: object) -> LPSolution:  # a flagged, wrong separation
        sol = honest(c, **kw)  # type: ignore[arg-type]
        assert sol.x is not None
        return LPSolution(sol.status, -sol.x, -sol.objective, None, None, sol.stats)

    monkeypatch.setattr(cones, "solve_lp", lying)
    with pytest.raises(CertificateError):
        cone_contains(g, [-1.0, 0.5])
