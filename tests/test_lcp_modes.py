"""Contact modes: the arrangement of figure 8.8, dynamics per mode (8.8), force duals (8.9-8.10)."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
import sympy as sp

from mechmanip.body import RigidBody
from mechmanip.contact import Contact
from mechmanip.errors import CertificateError, ValidationError
from mechmanip.lcp.complementarity import all_lcp_solutions
from mechmanip.lcp.modes import (
    ModeConeMembership,
    contact_mode_arrangement,
    mode_dynamics,
    mode_of_twist,
    mode_wrench_cone,
    solve_mode,
)
from mechmanip.lcp.tray import allen_wrench, tray_body, tray_contacts
from mechmanip.results import Status
from mechmanip.symbolic.contact_dynamics import (
    single_contact_mode,
    sliding_rod_consistency,
    standing_rod,
)

#: The modes written in the cells of figure 8.8 (allen wrench in the corner).
FIGURE_8_8 = {
    "ssss", "lsss", "fsss", "rsss", "llss", "rsrs", "ssrr", "ssrs",
    "sssl", "slsl", "slss", "sssf", "sssr",
}  # fmt: skip


def _body(
    mass: float, inertia: float, contacts: list[Contact], com: object = (0.0, 0.0)
) -> RigidBody:
    """A planar body with contacts in the world frame (the former PlanarBody's signature)."""
    return RigidBody(mass, inertia, com=np.asarray(com, dtype=float), contacts=contacts)


def _random_contacts(rng: np.random.Generator, k: int, mu: float | None = None) -> list[Contact]:
    out = []
    for _ in range(k):
        a = rng.uniform(0, 2 * math.pi)
        m = rng.uniform(0.0, 1.0) if mu is None else mu
        out.append(Contact(rng.normal(size=2), [math.cos(a), math.sin(a)], mu=m))
    return out


# -- kinematics ---------------------------------------------------------------


def test_allen_wrench_in_the_corner_has_the_modes_of_figure_8_8() -> None:
    arr = contact_mode_arrangement(tray_contacts(allen_wrench(), "corner"))
    assert set(arr.modes) == FIGURE_8_8
    assert arr.vertices - arr.edges + arr.faces == 2
    # rsrs is the single point where the normals of contacts 1 and 3 cross (counter-clockwise)
    (cell,) = arr.cells_of("rsrs")
    assert cell.dimension == 0 and cell.center.sign == 1
    np.testing.assert_allclose(cell.center.euclidean, [0.002, 0.03], atol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_arrangement_cells_against_sampled_twists(seed: int) -> None:
    rng = np.random.default_rng(seed)
    contacts = _random_contacts(rng, 1 + seed % 4)
    arr = contact_mode_arrangement(contacts)
    assert arr.vertices - arr.edges + arr.faces == 2  # Euler: a cell complex on the sphere
    for cell in arr.cells:
        assert mode_of_twist(contacts, cell.twist) == cell.mode
        assert len(cell.rays) >= 1
        for ray in cell.rays:  # the closure's rays: each letter agrees or is a limit of it
            m = mode_of_twist(contacts, ray)
            assert "p" not in m
            for a, b in zip(cell.mode, m, strict=True):
                assert b == a or b == "f" or (a == "s" and b in "lr")
    # independent: random twists (generic, so in regions) land only in enumerated regions
    twists = rng.normal(size=(4000, 3))
    sampled = {mode_of_twist(contacts, t) for t in twists} - {""}
    regions = {c.mode for c in arr.cells if c.dimension == 2}
    feasible = {m for m in sampled if "p" not in m}
    assert feasible <= regions
    assert feasible == regions or len(regions - feasible) <= 1  # a tiny region may be missed


def test_mode_of_twist_conventions() -> None:
    floor = Contact([0.0, 0.0], [0.0, 1.0])
    wall = Contact([0.0, 0.0], [1.0, 0.0])  # a left wall: right is down
    assert mode_of_twist([floor], [1.0, 0.0, 0.0]) == "r"
    assert mode_of_twist([wall], [0.0, -1.0, 0.0]) == "r"
    assert mode_of_twist([floor], [0.0, -1.0, 0.0]) == "p"
    assert mode_of_twist([floor, wall], [0.0, 0.0, 1.0]) == "ff"


def test_coincident_contacts_and_bad_input() -> None:
    corner = [Contact([0, 0], [0, 1]), Contact([0, 0], [1, 0])]
    arr = contact_mode_arrangement(corner)
    assert set(arr.modes) == {"ff", "rs", "sl", "ss"}
    assert arr.vertices - arr.edges + arr.faces == 2
    with pytest.raises(ValidationError):
        contact_mode_arrangement([])
    with pytest.raises(ValidationError):
        contact_mode_arrangement([Contact([0, 0, 0], [0, 0, 1])])
    body = _body(1.0, 1.0, corner)
    with pytest.raises(ValidationError):
        solve_mode(body, "fx", [0, 0, 0])
    with pytest.raises(ValidationError):
        solve_mode(body, "f", [0, 0, 0])
    with pytest.raises(ValidationError):  # approaching the floor: an impact
        mode_dynamics(body, [0, 0, 0], velocity=[0.0, -1.0, 0.0])
    with pytest.raises(ValidationError):  # sliding right cannot be "l"
        solve_mode(body, "ls", [0, 0, 0], velocity=[1.0, 0.0, 0.0])
    with pytest.raises(ValidationError):
        _body(0.0, 1.0, corner)


# -- dynamics: the book's cases -------------------------------------------------


def _rod(theta: float, mu: float, half: float = 4.0) -> RigidBody:
    end = [-half * math.cos(theta), -half * math.sin(theta)]
    return _body(1.0, 1.0, [Contact(end, [0.0, 1.0], mu=mu)])


def test_sliding_rod_is_inconsistent_for_the_book_parameters() -> None:
    """m = I = 1, l = 4, theta = 30 deg, friction angle 75 deg: no mode (eq. 8.127)."""
    t, mu = math.radians(30), math.tan(math.radians(75))
    r = mode_dynamics(_rod(t, mu), [0.0, -9.81, 0.0], velocity=[-1.0, 0.0, 0.0])
    assert r.status is Status.INCONSISTENT and r.candidates == ("l", "s")
    assert float(sliding_rod_consistency(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)))) < 0


@pytest.mark.parametrize("theta_deg", [10, 30, 50, 70])
def test_sliding_rod_left_sliding_agrees_with_eq_8_127(theta_deg: int) -> None:
    t = math.radians(theta_deg)
    for phi_deg in (20, 45, 60, 75, 85):
        mu = math.tan(math.radians(phi_deg))
        factor = float(sliding_rod_consistency(1, 1, 4, t, mu))
        s = solve_mode(_rod(t, mu), "l", [0.0, -9.81, 0.0], velocity=[-1.0, 0.0, 0.0])
        assert s.holds == (factor > 0)
        if s.holds:
            assert s.contact_forces[0, 1] == pytest.approx(9.81 / factor, rel=1e-9)
            assert s.contact_forces[0, 0] == pytest.approx(mu * s.contact_forces[0, 1], rel=1e-9)


def test_standing_rod_is_indeterminate_and_matches_the_symbolic_engine() -> None:
    """Figure 8.7: gravity along -x, rod at rest: left sliding with no force, or pivoting."""
    t, mu = math.radians(30), math.tan(math.radians(75))
    r = mode_dynamics(_rod(t, mu), [-9.81, 0.0, 0.0])
    assert r.status is Status.INDETERMINATE and r.modes == ("f", "l")
    sym = standing_rod(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)
    f, slide = r.solutions
    np.testing.assert_allclose(f.contact_forces[0], np.array(sym["f"].force, dtype=float).ravel())
    np.testing.assert_allclose(slide.contact_forces[0], [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(slide.acceleration, [-9.81, 0.0, 0.0], atol=1e-9)
    # the fixed mode rotates about the contact point: the acceleration centre is the end
    centre = f.acceleration_center
    assert centre is not None
    np.testing.assert_allclose(centre.euclidean, _rod(t, mu).contacts[0].point, atol=1e-9)


# -- dynamics: random single contacts against independent enumerations ----------


def _lcp_modes(body: RigidBody, wrench: np.ndarray) -> set[str]:
    """Modes from every solution of the acceleration-level Stewart-Trinkle LCP (at rest)."""
    (ct,) = body.contacts
    r = ct.point - body.com
    n, tr = ct.normal, np.array([ct.normal[1], -ct.normal[0]])
    rows = np.array([[*n, r[0] * n[1] - r[1] * n[0]], [*tr, r[0] * tr[1] - r[1] * tr[0]]])
    minv = np.diag([1 / body.mass, 1 / body.mass, 1 / body.moment])
    wc = np.array(
        [wrench[0], wrench[1], wrench[2] - (body.com[0] * wrench[1] - body.com[1] * wrench[0])]
    )
    w = rows @ minv @ rows.T
    b = rows @ minv @ wc
    # z = (fn, beta+, beta-, lambda); a_n, lambda + a_t, lambda - a_t, mu fn - beta+ - beta-
    m = np.array(
        [
            [w[0, 0], w[0, 1], -w[0, 1], 0.0],
            [w[1, 0], w[1, 1], -w[1, 1], 1.0],
            [-w[1, 0], -w[1, 1], w[1, 1], 1.0],
            [ct.mu, -1.0, -1.0, 0.0],
        ]
    )
    q = np.array([b[0], b[1], -b[1], 0.0])
    out = set()
    for z in all_lcp_solutions(m, q):
        fn, bp, bm, lam = z
        an = w[0, 0] * fn + w[0, 1] * (bp - bm) + b[0]
        at = w[1, 0] * fn + w[1, 1] * (bp - bm) + b[1]
        if an > 1e-9 and fn <= 1e-12:
            out.add("s")
        elif lam > 1e-9:
            out.add("r" if at > 0 else "l")
        else:
            out.add("f")
    return out


def test_random_single_contacts_at_rest_agree_with_lcp_enumeration() -> None:
    rng = np.random.default_rng(7)
    seen: set[tuple[str, ...]] = set()
    for _ in range(150):
        (ct,) = _random_contacts(rng, 1)
        body = _body(rng.uniform(0.2, 3), rng.uniform(0.05, 3), [ct], com=rng.normal(size=2))
        w = rng.normal(size=3) * 3
        modes = mode_dynamics(body, w).modes
        assert set(modes) == _lcp_modes(body, w)
        seen.add(modes)
    assert len(seen) >= 4  # several different answers, including indeterminate ones


def test_random_sliding_contacts_agree_with_the_symbolic_engine() -> None:
    rng = np.random.default_rng(11)
    answers = set()
    for _ in range(20):
        r = rng.normal(size=2)
        r[1] = -abs(r[1]) - 0.1  # the centre of mass above a floor contact
        m, inertia, mu = rng.uniform(0.3, 2), rng.uniform(0.05, 2), rng.uniform(0, 3)
        omega = rng.normal()
        fa = rng.normal(size=2) * 5
        na = rng.normal()
        body = _body(m, inertia, [Contact(r, [0.0, 1.0], mu=mu)])
        # contact point velocity: v_c + omega k x r; choose v_c to make it slide with un = 0
        speed = rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 2)
        vc = np.array([speed + omega * r[1], -omega * r[0]])
        ours = set(mode_dynamics(body, [*fa, na], velocity=[*vc, omega]).modes)
        letter = "r" if speed > 0 else "l"
        theirs = {
            mode
            for mode in ("s", letter)
            if single_contact_mode(
                mode, m, inertia, list(r), omega, mu, applied_force=list(fa), applied_moment=na
            ).consistent
        }
        assert ours == theirs
        answers.add(tuple(sorted(ours)))
    assert len(answers) >= 3


def test_spinning_bodies_with_a_contact_at_rest_agree_with_the_symbolic_engine() -> None:
    """A corner at rest on the floor while the body spins about it (centripetal terms)."""
    rng = np.random.default_rng(13)
    answers = set()
    for _ in range(12):
        r = np.array([rng.normal(), -abs(rng.normal()) - 0.1])
        m, inertia, mu = rng.uniform(0.3, 2), rng.uniform(0.05, 2), rng.uniform(0, 2)
        omega = rng.normal() * 2
        fa, na = rng.normal(size=2) * 5, rng.normal()
        body = _body(m, inertia, [Contact(r, [0.0, 1.0], mu=mu)])
        vc = -omega * np.array([-r[1], r[0]])  # the contact point is at rest
        ours = set(mode_dynamics(body, [*fa, na], velocity=[*vc, omega]).modes)
        theirs = {
            mode
            for mode in "slrf"
            if single_contact_mode(
                mode, m, inertia, list(r), omega, mu, applied_force=list(fa), applied_moment=na,
                at_rest=True,
            ).consistent
        }  # fmt: skip
        assert ours == theirs
        answers.add(tuple(sorted(ours)))
    assert len(answers) >= 2


def test_translations_are_cells_at_infinity() -> None:
    arr = contact_mode_arrangement(tray_contacts(allen_wrench(), "corner"))
    (up,) = arr.cells_of("llss")  # sliding up the left wall: a translation
    assert up.dimension == 0 and up.center.is_at_infinity()
    np.testing.assert_allclose(up.center.direction, [-1.0, 0.0], atol=1e-12)
    (right,) = arr.cells_of("ssrr")
    assert right.center.is_at_infinity()


# -- dynamics: several contacts --------------------------------------------------


def test_arrangement_candidates_give_the_same_answer_as_all_letter_products() -> None:
    rng = np.random.default_rng(3)
    for _ in range(12):
        k = int(rng.integers(2, 4))
        body = _body(1.0, rng.uniform(0.1, 2), _random_contacts(rng, k), com=rng.normal(size=2))
        w = rng.normal(size=3) * 2
        products = ["".join(p) for p in itertools.product("slrf", repeat=k)]
        a = mode_dynamics(body, w)
        b = mode_dynamics(body, w, candidates=products)
        assert set(a.modes) == set(b.modes)


def test_allen_wrench_at_rest_under_gravity_into_the_corner_stays() -> None:
    body = tray_body(allen_wrench(), "corner")
    c = body.com
    f = np.array([-1.0, -1.0])
    r = mode_dynamics(body, [*f, c[0] * f[1] - c[1] * f[0]])
    assert r.modes == ("ffff",)
    total = r.solutions[0].contact_forces.sum(axis=0)
    np.testing.assert_allclose(total, -f, atol=1e-9)  # the walls hold the weight


def test_zero_friction_slides_either_way_with_the_same_force() -> None:
    body = _body(1.0, 1.0, [Contact([0.0, -1.0], [0.0, 1.0], mu=0.0)])
    r = mode_dynamics(body, [1.0, -1.0, 0.0])
    assert r.modes == ("r",)
    np.testing.assert_allclose(r.solutions[0].contact_forces, [[0.0, 1.0]], atol=1e-12)


# -- force duals (figure 8.9) ----------------------------------------------------


def test_figure_8_9_rsrs_is_a_triangle_of_force_duals_off_the_line_at_infinity() -> None:
    body = tray_body(allen_wrench(), "corner")
    cone = mode_wrench_cone(body, "rsrs")
    assert cone.generators.shape == (3, 3)  # one acceleration centre, two friction edges
    c = body.com
    g = cone.generators
    about_com = g[:, 2] - (c[0] * g[:, 1] - c[1] * g[:, 0])
    np.testing.assert_allclose(cone.about_com()[:, 2], about_com)
    assert np.all(about_com > 0)  # all duals on the + sheet: no force through the centre of mass
    duals = cone.force_duals
    assert all(d.sign == 1 for d in duals)
    # the acceleration centre (in units of rho, about the centre of mass) is its load's dual
    (cell,) = contact_mode_arrangement(body.contacts).cells_of("rsrs")
    rho = body.radius_of_gyration
    np.testing.assert_allclose(duals[0].euclidean, (cell.center.euclidean - c) / rho, atol=1e-9)


@pytest.mark.parametrize("mode", ["rsrs", "ssrr", "llss", "ssss", "lsss", "ffff", "sssf"])
def test_wrench_cone_membership_agrees_with_solve_mode(mode: str) -> None:
    """Independent: non-negative least squares on the generators against the linear programme."""
    body = tray_body(allen_wrench(), "corner")
    cone = mode_wrench_cone(body, mode)
    rng = np.random.default_rng(5)
    hits = 0
    for _ in range(60):
        w = rng.normal(size=3) * [1.0, 1.0, 0.03]
        if rng.random() < 0.5:  # bias toward the cone
            w = cone.generators.T @ rng.uniform(0, 1, cone.generators.shape[0])
            w += rng.normal(size=3) * 1e-3
        consistent = solve_mode(body, mode, w).holds
        assert consistent == cone.contains(w)
        hits += consistent
    assert 0 < hits < 60


def test_wrench_cone_of_an_infeasible_mode_is_rejected() -> None:
    body = tray_body(allen_wrench(), "corner")
    with pytest.raises(ValidationError):
        mode_wrench_cone(body, "rrrr")
    other = contact_mode_arrangement(tray_contacts(allen_wrench(), "wall"))
    with pytest.raises(ValidationError):
        mode_wrench_cone(body, "ssss", arrangement=other)
    same = contact_mode_arrangement(body.contacts)
    np.testing.assert_array_equal(
        mode_wrench_cone(body, "ssrr", arrangement=same).generators,
        mode_wrench_cone(body, "ssrr").generators,
    )


def test_allen_wrench_ffff_and_rsrs_both_consistent_is_a_real_indeterminacy() -> None:
    """Loads in both the static cone and the rsrs cone: each solution is re-derived here from
    scratch (a static LP over the friction cones; rsrs as five linear equations), so the
    indeterminacy is Coulomb's rigid-body model, not a bug of the mode programme."""
    from scipy.optimize import linprog

    body = tray_body(allen_wrench(), "corner")
    cs, com, mu = body.contacts, body.com, body.contacts[0].mu
    cone = mode_wrench_cone(body, "rsrs")
    rng = np.random.default_rng(3)

    def cross(a: np.ndarray, b: np.ndarray) -> float:
        return float(a[0] * b[1] - a[1] * b[0])

    both = 0
    for _ in range(40):
        w = rng.exponential(size=3) @ cone.generators
        modes = mode_dynamics(body, w, candidates=["rsrs", "ffff"]).modes
        f, n_c = w[:2], w[2] - cross(com, w[:2])
        # static: sum of forces in the cones balances the load
        a_eq = np.zeros((3, 8))
        for i, c in enumerate(cs):
            t = np.array([c.normal[1], -c.normal[0]])
            for j, d in enumerate((c.normal, t)):
                a_eq[:2, 2 * i + j] = d
                a_eq[2, 2 * i + j] = cross(c.point - com, d)
        a_ub = [np.eye(8)[2 * i + 1] * s - mu * np.eye(8)[2 * i] for i in range(4) for s in (1, -1)]
        lp = linprog(np.zeros(8), A_ub=a_ub, b_ub=np.zeros(8), A_eq=a_eq, b_eq=-np.r_[f, n_c],
                     bounds=[(0, None), (None, None)] * 4)  # fmt: skip
        static = lp.status == 0
        # rsrs: unknowns (a_c, alpha, l1, l3); Newton and zero normal accelerations at 1 and 3
        m = np.zeros((5, 5))
        m[:2, :2], m[2, 2] = body.mass * np.eye(2), body.moment
        for col, i in ((3, 0), (4, 2)):
            n, r = cs[i].normal, cs[i].point - com
            d = n - mu * np.array([n[1], -n[0]])  # right sliding: friction on the left edge
            m[:2, col], m[2, col] = -d, -cross(r, d)
            m[col, :3] = [n[0], n[1], n[1] * r[0] - n[0] * r[1]]
        x = np.linalg.solve(m, np.r_[f, n_c, 0.0, 0.0])

        def acc(i: int, x: np.ndarray = x) -> np.ndarray:
            r = cs[i].point - com
            return np.asarray(x[:2] + x[2] * np.array([-r[1], r[0]]))

        right = [np.array([c.normal[1], -c.normal[0]]) for c in cs]
        rsrs = bool(
            min(x[3], x[4]) >= 0
            and acc(0) @ right[0] > 0
            and acc(2) @ right[2] > 0
            and acc(1) @ cs[1].normal > 0
            and acc(3) @ cs[3].normal > 0
        )
        assert set(modes) == {m_ for m_, ok in (("ffff", static), ("rsrs", rsrs)) if ok}
        both += static and rsrs
    assert both > 5  # the overlap is large, not a boundary effect


def _closed_form_modes(
    body: RigidBody, wrench: np.ndarray, vel: np.ndarray
) -> dict[str, np.ndarray]:
    """One contact, by hand: the contact point's acceleration is ``A f + b`` (Newton-Euler
    about the centre of mass, centripetal term included); each letter is one linear solve."""
    (ct,) = body.contacts
    m, inertia, com = body.mass, body.moment, body.com
    n, t = ct.normal, np.array([ct.normal[1], -ct.normal[0]])
    r = ct.point - com

    def perp(v: np.ndarray) -> np.ndarray:
        return np.array([-v[1], v[0]])

    force, nc = wrench[:2], wrench[2] - (com[0] * wrench[1] - com[1] * wrench[0])
    om = vel[2]
    u = vel[:2] + om * perp(com) + om * perp(r)  # contact-point velocity
    b = force / m + nc / inertia * perp(r) - om * om * r

    def acc(f: np.ndarray) -> np.ndarray:
        return np.asarray(f / m + (r[0] * f[1] - r[1] * f[0]) / inertia * perp(r) + b)

    scale = max(1.0, float(np.linalg.norm(u)))
    if u @ n > 1e-9 * scale:
        return {"s": np.zeros(2)}
    resting = abs(u @ t) <= 1e-9 * scale
    out = {"s": np.zeros(2)} if n @ b > 0 else {}
    for letter in "lr" if resting else ("r" if u @ t > 0 else "l"):
        d = n + (ct.mu if letter == "l" else -ct.mu) * t
        lam = -(n @ b) / (n @ (acc(d) - b))
        sign = -1.0 if letter == "l" else 1.0
        if lam >= 0 and (not resting or sign * (t @ acc(lam * d)) > 0):
            out[letter] = lam * d
    if resting:
        cols = np.column_stack([acc(np.array([1.0, 0.0])) - b, acc(np.array([0.0, 1.0])) - b])
        f = -np.linalg.solve(cols, b)
        if f @ n >= 0 and abs(f @ t) <= ct.mu * (f @ n):
            out["f"] = f
    return out


def test_random_single_contacts_at_rest_sliding_or_separating_agree_with_a_closed_form() -> None:
    """Judged check: consistent modes and their forces against a by-hand case split."""
    rng = np.random.default_rng(2026)
    kinds: dict[str, int] = {}
    answers = set()
    for _ in range(240):
        (ct,) = _random_contacts(rng, 1, mu=float(rng.choice([0.0, rng.uniform(0, 3)])))
        com = rng.uniform(-1, 1, 2)
        body = _body(rng.uniform(0.2, 3), rng.uniform(0.05, 3), [ct], com=com)
        w = rng.normal(size=3) * 3
        kind = str(rng.choice(["rest", "slide", "separate"]))
        vel = np.zeros(3)
        if kind != "rest":  # a body velocity whose contact point does not approach
            om, vc = rng.normal(), rng.normal(size=2)
            r = ct.point - com
            u = vc + om * np.array([-r[1], r[0]])
            vc = vc - (u @ ct.normal) * ct.normal + (kind == "separate") * ct.normal
            vel = np.array([vc[0] + om * com[1], vc[1] - om * com[0], om])
        expected = _closed_form_modes(body, w, vel)
        got = mode_dynamics(body, w, None if kind == "rest" else vel)
        assert set(got.modes) == set(expected), (kind, got.modes, sorted(expected))
        for s in got.solutions:
            np.testing.assert_allclose(s.contact_forces[0], expected[s.mode], rtol=1e-6, atol=1e-9)
        kinds[kind] = kinds.get(kind, 0) + 1
        answers.add(got.status)
    assert min(kinds.values()) > 50 and len(answers) == 3  # unique, indeterminate, inconsistent


# -- certificates of wrench-cone membership ------------------------------------------


def _check_certificate_by_hand(g: np.ndarray, w: np.ndarray, m: ModeConeMembership) -> None:
    """The certificate's inequalities, written out again (Farkas's lemma)."""
    scale = max(1.0, float(np.linalg.norm(w)))
    assert m.status in (Status.HOLDS, Status.FAILS) and m.stats.seconds >= 0.0
    assert m.stats.solver in ("nnls", "highs", "closed-form")
    if m.holds:
        assert m.escape_twist is None
        assert m.multipliers.shape == (g.shape[0],) and np.all(m.multipliers >= 0.0)
        np.testing.assert_allclose(g.T @ m.multipliers, w, atol=1e-5 * scale)
    else:
        assert m.escape_twist is not None
        t = m.escape_twist
        np.testing.assert_allclose(np.linalg.norm(t), 1.0, atol=1e-12)
        unit = g / np.linalg.norm(g, axis=1)[:, None]
        assert float((unit @ t).min()) >= -2e-6 * scale  # every generator does power >= 0
        assert float(t @ w) < 0.0  # ... and the wrench negative power


def test_wrench_cone_certificates_agree_with_solve_mode_on_random_bodies() -> None:
    """Every mode of random bodies (1-3 contacts, some frictionless): the certified
    membership agrees with the mode's linear programme, and the certificate holds."""
    rng = np.random.default_rng(11)
    counts = {True: 0, False: 0}
    for trial in range(12):
        k = 1 + trial % 3
        contacts = _random_contacts(rng, k, mu=0.0 if trial % 4 == 3 else None)
        com = rng.uniform(-0.5, 0.5, 2)
        body = _body(rng.uniform(0.5, 2.0), rng.uniform(0.2, 2.0), contacts, com=com)
        arr = contact_mode_arrangement(body.contacts)
        for mode in sorted({*arr.modes, "f" * k}):
            cone = mode_wrench_cone(body, mode, arrangement=arr)
            g = cone.generators
            for _ in range(8):
                w = rng.normal(size=3)
                if rng.random() < 0.5:  # a generic point inside
                    w = g.T @ rng.exponential(size=g.shape[0])
                m = cone.membership(w)
                assert m.holds == solve_mode(body, mode, w).holds, (trial, mode, w)
                assert cone.contains(w) == m.holds
                assert cone.check_membership(w, m)
                _check_certificate_by_hand(g, w, m)
                counts[m.holds] += 1
    assert min(counts.values()) > 150  # both kinds of certificate are exercised


def test_tampered_wrench_cone_certificates_fail_the_check() -> None:
    body = tray_body(allen_wrench(), "corner")
    cone = mode_wrench_cone(body, "rsrs")
    g = cone.generators
    inside = g.T @ np.array([1.0, 0.5, 2.0])
    outside = -inside
    m_in, m_out = cone.membership(inside), cone.membership(outside)
    assert m_in.holds and not m_out.holds
    assert cone.check_membership(inside, m_in) and cone.check_membership(outside, m_out)
    x, t = m_in.multipliers, m_out.escape_twist
    assert t is not None
    tampered = [
        (inside, dataclasses.replace(m_in, status=Status.FAILS)),  # no escape twist
        (inside, dataclasses.replace(m_in, multipliers=x * 1.5)),  # the wrong combination
        (inside, dataclasses.replace(m_in, multipliers=x[:-1])),  # the wrong length
        (inside, dataclasses.replace(m_in, multipliers=x - 2 * x.max() * np.eye(3)[0])),
        (inside, dataclasses.replace(m_in, multipliers=np.full(3, np.nan))),
        (outside, dataclasses.replace(m_out, status=Status.HOLDS)),  # zero multipliers do not fit
        (outside, dataclasses.replace(m_out, escape_twist=-t)),  # t . w > 0
        (outside, dataclasses.replace(m_out, escape_twist=np.zeros(3))),
        (outside, dataclasses.replace(m_out, escape_twist=-g[0] / np.linalg.norm(g[0]))),
        (outside, dataclasses.replace(m_out, status=Status.INACCURATE)),  # not a decision
        (inside, m_out),  # a certificate for another wrench
    ]
    for w, m in tampered:
        assert not cone.check_membership(w, m)


def test_wrench_cone_membership_reports_a_failed_certificate_as_a_solver_failure(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import mechmanip.convex.cones as cones

    body = tray_body(allen_wrench(), "corner")
    cone = mode_wrench_cone(body, "ssrr")
    w = cone.generators.T @ np.ones(cone.generators.shape[0])
    honest = cones.cone_contains

    def lying(generators: np.ndarray, v: np.ndarray, *, atol: float) -> object:
        return honest(generators, -v, atol=atol)  # a true answer, about another wrench

    monkeypatch.setattr(cones, "cone_contains", lying)
    with pytest.raises(CertificateError):
        cone.membership(w)
    with pytest.raises(CertificateError):
        cone.contains(w)


def test_wrench_cone_membership_edge_cases() -> None:
    # zero friction: the static cone of one floor contact is the ray of the negated normal,
    # with the pure rotations about the contact point (the "f" cells) added
    body = _body(1.0, 1.0, [Contact([0.0, -1.0], [0.0, 1.0], mu=0.0)])
    cone = mode_wrench_cone(body, "f")
    zero = cone.membership([0.0, 0.0, 0.0])  # the apex
    assert zero.holds and np.all(zero.multipliers == 0.0)
    sideways = cone.membership([0.3, -1.0, 0.3])  # a sideways push needs friction ...
    assert not sideways.holds and not solve_mode(body, "f", [0.3, -1.0, 0.3]).holds
    _check_certificate_by_hand(cone.generators, np.array([0.3, -1.0, 0.3]), sideways)
    # ... and a tiny one too: the decision is relative to the load, certified either way
    tiny = np.array([0.0, -1.0, 0.0]) * 1e-9
    assert cone.membership(tiny).holds and cone.check_membership(tiny, cone.membership(tiny))
    with pytest.raises(ValidationError):
        cone.membership([1.0, 0.0])
    with pytest.raises(ValidationError):
        cone.membership([np.nan, 0.0, 0.0])


# -- the model's body, the result protocol and the deprecated names ---------------------


def test_mode_results_follow_the_result_protocol() -> None:
    body = _body(1.0, 1.0, [Contact([0.0, -1.0], [0.0, 1.0], mu=0.5)])
    r = mode_dynamics(body, [2.0, -1.0, 0.0])
    assert r.status is Status.UNIQUE and r.holds and r.decided
    assert r.stats.solver == "highs" and r.stats.iterations >= 0 and not r.stats.inaccurate
    assert "HiGHS" in r.stats.status and r.stats.seconds > 0.0
    (s,) = r.solutions
    assert s.status is Status.HOLDS and s.stats.solver == "highs"
    no = solve_mode(body, "s", [2.0, -1.0, 0.0])
    assert no.status is Status.INCONSISTENT and not no.holds and no.decided
    assert np.all(np.isnan(no.contact_forces))
    t, mu = math.radians(30), math.tan(math.radians(75))
    none = mode_dynamics(_rod(t, mu), [0.0, -9.81, 0.0], velocity=[-1.0, 0.0, 0.0])
    assert none.status is Status.INCONSISTENT and not none.holds


def test_mode_analysis_takes_the_models_rigid_body() -> None:
    """A RigidBody built from a shape (its centre of mass the centroid) gives the answers of
    the same numbers given directly; bodies without contacts or spatial ones are refused."""
    from mechmanip.geometry import Polygon

    square = Polygon.rectangle(2.0, 2.0, center=(0.0, 1.0))
    floor = [Contact([-1.0, 0.0], [0.0, 1.0], mu=0.3), Contact([1.0, 0.0], [0.0, 1.0], mu=0.3)]
    shaped = RigidBody.from_shape(square, mass=2.0, contacts=floor)
    plain = _body(2.0, shaped.moment, floor, com=[0.0, 1.0])
    np.testing.assert_allclose(shaped.mass_matrix(), plain.mass_matrix())
    for w in ([1.0, -19.62, 0.0], [3.0, -19.62, 0.0], [0.0, 5.0, 1.0]):
        assert mode_dynamics(shaped, w).modes == mode_dynamics(plain, w).modes
    with pytest.raises(ValidationError):
        mode_dynamics(RigidBody(1.0, 1.0), [0.0, 0.0, 0.0])
    with pytest.raises(ValidationError):
        mode_wrench_cone(RigidBody.sphere(1.0), "s")
    with pytest.raises(ValidationError):
        solve_mode(floor, "ff", [0.0, 0.0, 0.0])  # type: ignore[arg-type]
    assert contact_mode_arrangement(shaped).modes == contact_mode_arrangement(floor).modes


def test_deprecated_names_warn() -> None:
    import mechmanip.lcp as lcp
    import mechmanip.lcp.modes as modes

    with pytest.warns(DeprecationWarning, match="PlanarBody"):
        old = modes.PlanarBody(2.0, 0.5, [Contact([0, -1], [0, 1])], com=[0.0, 0.0])
    assert isinstance(old, RigidBody) and old.moment == 0.5 and old.radius_of_gyration == 0.5
    with pytest.warns(DeprecationWarning, match="PlanarBody"), pytest.raises(ValidationError):
        modes.PlanarBody(1.0, 1.0, [])
    with pytest.warns(DeprecationWarning, match="DynamicsStatus"):
        assert modes.DynamicsStatus.UNIQUE is Status.UNIQUE  # type: ignore[attr-defined]
    with pytest.warns(DeprecationWarning, match="DynamicsStatus"):
        assert lcp.DynamicsStatus.INCONSISTENT is Status.INCONSISTENT  # type: ignore[attr-defined]
    body = _body(1.0, 1.0, [Contact([0, -1], [0, 1], mu=1.0)])
    s = solve_mode(body, "f", [0.0, -1.0, 0.0])
    with pytest.warns(DeprecationWarning, match="consistent"):
        assert s.consistent is True
    with pytest.warns(DeprecationWarning, match="contact_forces"):
        np.testing.assert_array_equal(s.forces, s.contact_forces)
    with pytest.warns(DeprecationWarning, match="iterations"):
        assert s.iterations == s.stats.iterations
