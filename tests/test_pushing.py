"""Quasistatic pushing (Mason 2001, sections 7.2-7.3)."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from matplotlib.path import Path
from scipy.optimize import brentq
from scipy.spatial import ConvexHull

from mechmanip.convex.limit_surface import (
    SupportDistribution,
    center_of_friction,
    frictional_load,
    point_supports,
    polygon_support,
    ring_support,
)
from mechmanip.convex.pushing import (
    DirectedLine,
    PusherContact,
    friction_cone_edges,
    ic_satisfies_bounds,
    line_of_motion,
    minimum_power_motion,
    push_bounds,
    simulate_pushing,
    stable_pushing_region,
    vertical_strip_bound,
    voting_theorem,
)
from mechmanip.errors import CertificateError, ShapeError, ValidationError
from mechmanip.planar import OrientedPoint, twist_from_center

SQUARE = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
RECT = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
BROST = np.array([[0.0, -4.0], [6.0, -4.0], [-6.0, 8.0]])  # centroid at the origin
BROST_LITERAL = np.array([[0.0, 4.0], [6.0, 4.0], [6.0, 8.0]])  # as extracted


def _velocity(q: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.array([q[0] - q[2] * p[1], q[1] + q[2] * p[0]])


def _independent_load(s: SupportDistribution, q: np.ndarray) -> np.ndarray:
    """Eq. 6.24-6.25 with the load sign, written out (not the module's code)."""
    x, y = s.points[:, 0], s.points[:, 1]
    vx, vy = q[0] - q[2] * y, q[1] + q[2] * x
    speed = np.hypot(vx, vy)
    fx, fy = s.radii * vx / speed, s.radii * vy / speed
    return np.array([fx.sum(), fy.sum(), (x * fy - y * fx).sum()])


def _support_in(
    region: np.ndarray, center: np.ndarray, rng: np.random.Generator, count: int
) -> SupportDistribution:
    """Random point supports inside a convex region with their centroid at ``center``."""
    path = Path(region)
    lo, hi = region.min(0), region.max(0)
    pts: list[np.ndarray] = []
    while len(pts) < count:
        x = rng.uniform(lo, hi)
        if path.contains_point(x):
            pts.append(x)
    p = np.array(pts)
    w = rng.uniform(0.05, 1.0, count)
    g = w @ p / w.sum()
    edges = np.roll(region, -1, axis=0) - region
    dist = np.abs(
        edges[:, 0] * (center - region)[:, 1] - edges[:, 1] * (center - region)[:, 0]
    ) / np.linalg.norm(edges, axis=1)
    rho = 0.5 * float(dist.min())
    off = float(np.linalg.norm(center - g))
    if off > 1e-12:  # one compensating support, inside the region, fixes the centroid
        p = np.vstack([p, center + (center - g) / off * rho])
        w = np.append(w, w.sum() * off / rho)
    s = point_supports(p, w, rng.uniform(0.2, 1.0))
    assert np.allclose(center_of_friction(s), center)
    return s


def _intermediate_edge(tri: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lengths = [np.linalg.norm(tri[(i + 1) % 3] - tri[i]) for i in range(3)]
    i = int(np.argsort(lengths)[1])
    a, b = tri[i], tri[(i + 1) % 3]
    e = b - a
    n = np.array([-e[1], e[0]]) / np.linalg.norm(e)
    if float((tri.mean(0) - a) @ n) < 0:
        n = -n
    return np.array([a, b]), n


# --- lines and the voting theorem -------------------------------------------


def test_friction_cone_edges_and_lines() -> None:
    left, right = friction_cone_edges([0, 0], [0, 1], math.tan(0.3))
    assert math.atan2(left.direction[1], left.direction[0]) == pytest.approx(math.pi / 2 + 0.3)
    assert math.atan2(right.direction[1], right.direction[0]) == pytest.approx(math.pi / 2 - 0.3)
    assert DirectedLine([2, 0], [0, 1]).moment_about([0, 0]) == pytest.approx(2.0)
    assert np.allclose(line_of_motion([0, 0], [1, 0, 0]).direction, [1, 0])
    with pytest.raises(ValidationError):
        DirectedLine([0, 0], [0, 0])
    with pytest.raises(ValidationError):
        voting_theorem([0, -1], [0, 1], 0.3, [0, -1], [0, 0])  # pulls away


def _random_push(
    rng: np.random.Generator,
) -> tuple[np.ndarray, SupportDistribution, np.ndarray, np.ndarray, np.ndarray, float]:
    """A random convex slider, supports inside it, and a push on a random edge."""
    pts = rng.normal(size=(8, 2)) * rng.uniform(0.5, 2.0, 2)
    hull = pts[ConvexHull(pts).vertices]  # counter-clockwise
    i = int(rng.integers(len(hull)))
    a, b = hull[i], hull[(i + 1) % len(hull)]
    e = b - a
    normal = np.array([-e[1], e[0]]) / np.linalg.norm(e)  # inward
    p = a + rng.uniform(0.05, 0.95) * e
    ang = rng.uniform(-1.4, 1.4)
    v = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]]) @ normal
    if rng.uniform() < 0.3:
        s = polygon_support(hull, 1.0, rng.uniform(0.1, 1.0), subdivisions=3)
    else:
        path = Path(hull)
        lo, hi = hull.min(0), hull.max(0)
        inside: list[np.ndarray] = []
        count = int(rng.integers(2, 10))
        while len(inside) < count:
            x = rng.uniform(lo, hi)
            if path.contains_point(x):
                inside.append(x)
        s = point_supports(np.array(inside), rng.uniform(0.05, 1, count), rng.uniform(0.1, 1))
    return hull, s, p, normal, v, float(rng.uniform(0.0, 1.2))


def test_voting_theorem_and_ic_bounds_agree_with_minimum_power() -> None:
    rng = np.random.default_rng(7)
    votes = bounds = 0
    trials = 200
    for _ in range(trials):
        hull, s, p, normal, v, mu = _random_push(rng)
        c = center_of_friction(s)
        m = minimum_power_motion(s, [PusherContact(p, normal, v)], mu)
        vote = voting_theorem(p, normal, mu, v, c)
        assert vote.rotation != 0
        votes += int(np.sign(m.twist[2]) == vote.rotation)
        force = m.forces[0, 0] * normal + m.forces[0, 1] * np.array([-normal[1], normal[0]])
        radius = float(np.max(np.linalg.norm(hull - c, axis=1)))  # circumscribing disc
        ok = ic_satisfies_bounds(m.twist, p, force, hull, center=c, radius=radius)
        bounds += int(all(ok))
    assert votes == trials and bounds == trials


def test_single_support_outside_the_friction_cone_has_no_quasistatic_motion() -> None:
    s = point_supports([[-1.0, 1.0]], [1.0], 0.5)
    with pytest.raises(ValidationError):  # the line to the support is 45 deg off the normal
        minimum_power_motion(s, [PusherContact([0.0, 0.0], [0, 1], [0, 1])], 0.3)
    m = minimum_power_motion(s, [PusherContact([0.0, 0.0], [0, 1], [0, 1])], 1.5)
    assert m.modes == "f"  # inside the cone: the force points at the support
    assert abs(m.forces[0, 1] / m.forces[0, 0] - 1.0) < 1e-6  # along (-1, 1)


def test_ic_bounds_for_translations() -> None:
    """Ideal centres: a translation passes a bound only along the bound's axis."""
    sq = SQUARE
    # along p - c = (0, -1) (and along the force): every bound holds
    assert ic_satisfies_bounds([0.0, 1.0, 0.0], [0.0, -1.0], [0, 1], sq) == (True, True, True)
    # along the force but not along p - c: the Peshkin-bisector strip is crossed
    assert ic_satisfies_bounds([0.0, 1.0, 0.0], [0.5, -1.0], [0, 1], sq) == (False, False, True)
    # along neither
    assert ic_satisfies_bounds([1.0, 1.0, 0.0], [0.0, -1.0], [0, 1], sq) == (False, False, False)


def test_peshkin_tip_line_is_slightly_fuzzy_for_dipods() -> None:
    """The book (section 7.3): the locus of centres bulges slightly past the tip line.

    A dipod (supports at distances 1 and 0.98 on either side of the centre of
    friction, circumscribing radius a = 1) pushed without friction: the centre
    lies about 0.028 a^2 past Peshkin's tip line (an independent cvxpy solve
    of the review found the same), while the bisector and strip bounds hold.
    The randomized tests above, with supports spread inside the slider, never
    reach the band.
    """
    e = np.array([math.cos(1.2), math.sin(1.2)])
    s = point_supports([e, -0.98 * e], [0.98, 1.0], 0.5)
    assert np.allclose(center_of_friction(s), 0.0)
    p = np.array([-0.61, -0.72])
    n = np.array([0.13, 0.99]) / np.hypot(0.13, 0.99)
    m = minimum_power_motion(s, [PusherContact(p, n, n)], 0.0)
    x = np.array([-m.twist[1], m.twist[0]]) / m.twist[2]
    excess = -1.0 - float(x @ p)  # (x - c).(p - c) >= -a^2 violated by this much
    assert 0.02 < excess < 0.04
    peshkin, bisector, strip = ic_satisfies_bounds(
        m.twist, p, n, np.array([e, -0.98 * e]), center=[0, 0], radius=1.0
    )
    assert (peshkin, bisector, strip) == (False, True, True)


def test_bounds_are_not_vacuous() -> None:
    strip = push_bounds([0, -1], [0, 0], 1.0)
    assert strip.contains([3, 0]) and strip.contains([0, 0.6])
    assert not strip.contains([0, -0.6]) and not strip.contains([0, 2])
    assert not vertical_strip_bound(SQUARE, [0, 1]).contains([0, 1.5])
    q = twist_from_center(OrientedPoint.finite(-9.0, 0.0, sign=1))  # too slow a turn
    assert ic_satisfies_bounds(q, [0.5, -1], [0, 1], SQUARE)[0] is False


# --- minimum power: independent checks ---------------------------------------


def test_sticking_point_push_matches_moment_root_theorem_7_4() -> None:
    """Independent: the IC on the line through the contact solves m_f(x_IC) = 0."""
    s = polygon_support(SQUARE, 1.0, 0.6, subdivisions=6)
    p = np.array([0.4, -1.0])
    m = minimum_power_motion(s, [PusherContact(p, [0, 1], [0, 1])], 1.0)
    assert m.modes == "f"

    def moment(rho: float) -> float:
        q = np.array([0.0, 1.0, 0.0]) + rho * np.array([p[1], -p[0], 1.0])  # + rotation about p
        load = frictional_load(s, q).load
        return float(load[2] - (p[0] * load[1] - p[1] * load[0]))

    rho = brentq(moment, -5.0, 5.0, xtol=1e-14)
    expected = np.array([0.0, 1.0, 0.0]) + rho * np.array([p[1], -p[0], 1.0])
    assert np.allclose(m.twist, expected, atol=1e-6)


def _power_expr(q: object, s: SupportDistribution) -> object:
    """cvxpy expression of the support's frictional power h(q) (written out here)."""
    import cvxpy as cp

    x, y = s.points[:, 0], s.points[:, 1]
    return sum(
        r * cp.norm(cp.hstack([q[0] - q[2] * yi, q[1] + q[2] * xi]))  # type: ignore[index]
        for r, xi, yi in zip(s.radii, x, y, strict=True)
    )


def _enumerate_point_push(
    s: SupportDistribution, p: np.ndarray, n: np.ndarray, v: np.ndarray, mu: float
) -> list[tuple[str, np.ndarray]]:
    """The consistent contact modes of a point push, each by its own force balance.

    Sticking: ``min h(q)`` with the contact point moving with the pusher; the
    multiplier is the contact force, which must lie in the friction cone.
    Sliding: the force is on a cone edge ``n -/+ mu t``, so the load is along
    that edge's wrench and the twist is the limit surface's normal there,
    ``argmin h(q)`` s.t. ``w . q = 1``, scaled to the pusher's normal speed;
    the slip must oppose the friction.
    """
    import cvxpy as cp

    opts = {"tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10}
    t = np.array([-n[1], n[0]])
    out: list[tuple[str, np.ndarray]] = []
    q = cp.Variable(3)
    cons = [q[0] - q[2] * p[1] == v[0], q[1] + q[2] * p[0] == v[1]]
    cp.Problem(cp.Minimize(_power_expr(q, s)), cons).solve(solver=cp.CLARABEL, **opts)
    f = -np.array([c.dual_value for c in cons], dtype=float).ravel()  # cvxpy's sign
    if f @ n >= -1e-7 and abs(f @ t) <= mu * (f @ n) + 1e-7:
        out.append(("f", np.array(q.value)))
    for name, d in (("l", n - mu * t), ("r", n + mu * t)):
        q = cp.Variable(3)
        w = np.array([d[0], d[1], p[0] * d[1] - p[1] * d[0]])
        cp.Problem(cp.Minimize(_power_expr(q, s)), [w @ q == 1]).solve(solver=cp.CLARABEL, **opts)
        qv = np.array(q.value)
        vn = float(_velocity(qv, p) @ n)
        if vn <= 1e-12:
            continue
        qv = qv * float(v @ n) / vn
        slip = float((_velocity(qv, p) - v) @ t)
        if (slip > 1e-7) if name == "l" else (slip < -1e-7):
            out.append((name, qv))
    return out


def _balance_with_resting_supports(
    s: SupportDistribution, q: np.ndarray, contact_cols: np.ndarray, slow: float = 1e-4
) -> tuple[float, np.ndarray, float]:
    """Solve load(q) = contact wrench, the resting supports' forces free (least squares).

    Returns the residual, the contact unknowns, and by how much the largest
    resting-support force exceeds its limit ``mu N_i`` (relative).
    """
    x, y = s.points[:, 0], s.points[:, 1]
    vx, vy = q[0] - q[2] * y, q[1] + q[2] * x
    speed = np.hypot(vx, vy)
    rest = speed <= slow * float(np.linalg.norm(q)) * max(1.0, float(np.abs(s.points).max()))
    mv = ~rest
    fx, fy = s.radii[mv] * vx[mv] / speed[mv], s.radii[mv] * vy[mv] / speed[mv]
    moving = np.array([fx.sum(), fy.sum(), (x[mv] * fy - y[mv] * fx).sum()])
    # unknowns: contact columns, then (fx, fy) at each resting support (loads are the
    # support's, so a resting force enters with a minus sign against the contact)
    cols = [contact_cols] + [
        -np.array([[1.0, 0.0], [0.0, 1.0], [-yi, xi]])
        for xi, yi in zip(x[rest], y[rest], strict=True)
    ]
    a = np.hstack(cols)
    sol, *_ = np.linalg.lstsq(a, moving, rcond=None)
    res = float(np.linalg.norm(a @ sol - moving)) / max(1.0, float(np.abs(moving).max()))
    k = contact_cols.shape[1]
    rf = sol[k:].reshape(-1, 2)
    excess = float(np.max(np.linalg.norm(rf, axis=1) / s.radii[rest] - 1.0, initial=-1.0))
    return res, sol[:k], excess


def test_minimum_power_matches_independent_mode_enumeration() -> None:
    """The review's check: each contact mode of a point push solved directly."""
    rng = np.random.default_rng(31)
    agree = 0
    trials = 40
    for _ in range(trials):
        _hull, s, p, normal, v, mu = _random_push(rng)
        if rng.uniform() < 0.2:
            mu = 0.0
        found = _enumerate_point_push(s, p, normal, v, mu)
        m = minimum_power_motion(s, [PusherContact(p, normal, v)], mu)
        assert len(found) == 1  # quasistatic point pushing has one consistent mode
        name, q = found[0]
        # the reference is an interior-point answer, good to about 1e-5 ...
        assert np.allclose(m.twist, q, rtol=0, atol=1e-4 * max(1.0, float(np.abs(q).max())))
        # ... so the module's answer is also checked in the reference's mode: the
        # contact wrench is the load, where supports at rest (the slider turns
        # about one: a facet) carry any force up to mu N_i
        t = np.array([-normal[1], normal[0]])
        assert abs(float((_velocity(m.twist, p) - v) @ normal)) < 1e-9
        if name == "f":
            assert np.allclose(_velocity(m.twist, p), v, rtol=0, atol=1e-9)
            cols = [[1.0, 0.0, -p[1]], [0.0, 1.0, p[0]]]  # a free force at the contact
        else:
            d = normal - mu * t if name == "l" else normal + mu * t
            cols = [[d[0], d[1], p[0] * d[1] - p[1] * d[0]]]
        res, f_contact, excess = _balance_with_resting_supports(s, m.twist, np.array(cols).T)
        assert res < 1e-7 and excess < 1e-6, (res, excess)
        f = f_contact[0] * normal if name != "f" else f_contact
        if name == "f":
            assert f @ normal > 0 and abs(f @ t) <= mu * (f @ normal) + 1e-9
        else:
            assert f_contact[0] > 0
        # the labels agree too, even at mu = 0 (a slip of 6e-5 |v| was once called 'f')
        agree += int(m.modes == name)
    assert agree == trials


def test_frictionless_support_has_no_quasistatic_motion() -> None:
    s = point_supports(SQUARE, [1, 1, 1, 1], 0.0)
    with pytest.raises(ValidationError, match="frictionless slider"):
        minimum_power_motion(s, [PusherContact([0.0, -1.0], [0, 1], [0, 1])], 0.3)


def test_frictionless_pusher_and_separation() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=4)
    m = minimum_power_motion(s, [PusherContact([0.5, -1.0], [0, 1], [0.3, 1.0])], 0.0)
    assert abs(m.forces[0, 1]) < 1e-9 and m.forces[0, 0] > 0
    away = minimum_power_motion(s, [PusherContact([0.5, -1.0], [0, 1], [0.0, -1.0])], 0.5)
    assert away.modes == "s" and np.allclose(away.twist, 0.0, atol=1e-9)
    assert away.power == 0.0


def test_minimum_power_is_fast() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=3)
    ct = [PusherContact([0.5, -1.0], [0, 1], [0.2, 1.0])]
    minimum_power_motion(s, ct, 0.4)
    start = time.perf_counter()
    for _ in range(20):
        minimum_power_motion(s, ct, 0.4)
    assert (time.perf_counter() - start) / 20 < 0.05


def test_friction_measuring_pusher_figure_7_33() -> None:
    """Exercise 7.4: the slider's motion makes the friction angle with the contact normal."""
    mu_c = 0.35
    normal = np.array([math.sin(1.05), math.cos(1.05)])  # 60 degrees from the motion
    for mu_s in (0.2, 0.9):
        disc = ring_support(0.5, 1.0, mu_s, nodes=128)
        p = -0.5 * normal  # the disc's point touching the face
        m = minimum_power_motion(disc, [PusherContact(p, normal, [0.0, 1.0])], mu_c)
        assert m.modes in ("l", "r")
        v = m.twist[:2]  # velocity of the disc centre (the origin)
        angle = math.acos(float(v @ normal) / float(np.linalg.norm(v)))
        assert angle == pytest.approx(math.atan(mu_c), abs=2e-5)  # 128-node ring


# --- stable edge-edge pushing ------------------------------------------------


def _edge_can_carry(load: np.ndarray, seg: np.ndarray, n: np.ndarray, mu: float) -> float:
    """Largest min normal force of forces at the segment's ends, in their cones, giving load."""
    from scipy.optimize import linprog

    t = np.array([-n[1], n[0]])
    cols = []
    for e in seg:
        cols += [[n[0], n[1], e[0] * n[1] - e[1] * n[0]], [t[0], t[1], e[0] * t[1] - e[1] * t[0]]]
    a_eq = np.hstack([np.array(cols).T, np.zeros((3, 1))])  # x = (l1, t1, l2, t2, s)
    a_ub = []
    for k in range(2):
        for sg in (1.0, -1.0):
            row = np.zeros(5)
            row[2 * k], row[2 * k + 1] = -mu, sg
            a_ub.append(row)
        row = np.zeros(5)
        row[2 * k], row[4] = -1.0, 1.0  # s <= l_k
        a_ub.append(row)
    res = linprog(
        -np.eye(5)[4],
        A_ub=np.array(a_ub),
        b_ub=np.zeros(6),
        A_eq=a_eq,
        b_eq=load,
        bounds=[(None, None)] * 4 + [(None, 10.0 * float(np.abs(load).max()))],
        method="highs",
    )
    return float(res.x[4]) if res.status == 0 else -1.0


@pytest.mark.parametrize(
    ("name", "region", "edge"),
    [
        ("rectangle", RECT, (np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0]))),
        ("brost", BROST, _intermediate_edge(BROST)),
        ("brost-literal", BROST_LITERAL, _intermediate_edge(BROST_LITERAL)),
    ],
)
def test_stable_region_keeps_edge_contact(name: str, region: np.ndarray, edge: tuple) -> None:
    seg, normal = edge
    mu = 0.5
    reg = stable_pushing_region(seg, normal, mu, region)
    c = region.mean(axis=0)
    assert not reg.is_empty
    # the straight push through the centre of friction is stable: along the normal
    # when the centre projects inside the contact, else from the contact's midpoint
    t = (c - seg[0]) @ (seg[1] - seg[0]) / float(np.sum((seg[1] - seg[0]) ** 2))
    u = normal if 0.0 < t < 1.0 else (c - seg.mean(axis=0)) / np.linalg.norm(c - seg.mean(axis=0))
    assert math.acos(float(u @ normal)) < math.atan(mu)
    translation = OrientedPoint(np.array([-u[1], u[0], 0.0]))  # the IC of the twist (u, 0)
    assert reg.contains(translation), name
    # ... and so are turns both ways
    assert {s for s, _ in reg.pieces} == {1, -1}
    near = stable_pushing_region(seg, normal, mu, region, extent=6 * np.abs(region - c).max())
    rng = np.random.default_rng(11)
    centres = reg.sample(60, seed=1) + near.sample(60, seed=2)
    stable = 0
    for k, centre in enumerate(centres):
        assert reg.contains(centre)
        s = _support_in(region, c, rng, int(rng.integers(3, 8)))
        qp = twist_from_center(centre)
        cts = [PusherContact(p, normal, _velocity(qp, p)) for p in seg]
        m = minimum_power_motion(s, cts, mu)
        ok = m.modes == "ff" and np.allclose(m.twist, qp, atol=1e-6)
        stable += int(ok and bool(np.all(m.forces[:, 0] > 0)))
        # independent: moving with the pusher is consistent, i.e. the load of the
        # pusher's twist is carried by the two ends, inside their friction cones
        # with positive normal forces (an LP that maximises the smaller normal force)
        assert _edge_can_carry(_independent_load(s, qp), seg, normal, mu) > 0, k
    assert stable == len(centres)


def test_outside_the_stable_region_some_pushes_fail() -> None:
    seg, normal = np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0])
    reg = stable_pushing_region(seg, normal, 0.5, RECT)
    s = polygon_support(RECT, 1.0, 0.5, subdivisions=3)
    modes = set()
    for x, y in ((-2.2, -1.0), (-2.1, -2.0), (-3.0, 2.0), (2.2, -1.0)):
        centre = OrientedPoint.finite(x, y, sign=1 if x < 0 else -1)
        assert not reg.contains(centre)
        qp = twist_from_center(centre)
        m = minimum_power_motion(s, [PusherContact(p, normal, _velocity(qp, p)) for p in seg], 0.5)
        modes.add(m.modes)
    assert len(modes - {"ff"}) >= 2  # slipping (rr, ll) near the ends of the contact


@pytest.mark.parametrize(
    ("region", "edge"),
    [
        (RECT, (np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0]))),
        (BROST, _intermediate_edge(BROST)),
    ],
)
def test_stable_push_simulated_along_a_path_keeps_contact(region: np.ndarray, edge: tuple) -> None:
    seg, normal = edge
    e = seg[1] - seg[0]
    face = seg if float(np.array([-e[1], e[0]]) @ normal) > 0 else seg[::-1]
    reg = stable_pushing_region(seg, normal, 0.5, region)
    s = polygon_support(region, 1.0, 0.4, subdivisions=3)  # uniform: centroid at c
    for centre in reg.sample(3, seed=4):
        sx, sy = centre.euclidean
        step = 0.2 / max(1.0, float(np.hypot(sx, sy)))  # about 0.2 of travel per step
        poses = []
        for k in range(8):  # the pusher turns about the centre
            th = centre.sign * step * k
            rot = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
            xy = rot @ (-np.array([sx, sy])) + np.array([sx, sy])
            poses.append([xy[0], xy[1], th])
        traj = simulate_pushing(region, s, poses, 0.5, pusher=face)
        assert all(mode == "ff" for mode in traj.modes)
        # the slider stays fixed relative to the pusher
        assert np.allclose(traj.slider_poses, traj.pusher_poses, atol=1e-6)


def test_stable_region_bad_input() -> None:
    with pytest.raises(ValidationError):
        stable_pushing_region([[0, 0], [0, 0]], [0, 1], 0.5, RECT)
    with pytest.raises(ShapeError):
        stable_pushing_region([[0, 0]], [0, 1], 0.5, RECT)
    with pytest.raises(ValidationError):
        stable_pushing_region([[0, 0], [1, 0]], [0, 1], -1.0, RECT)
    frictionless = stable_pushing_region([[-2, -1], [2, -1]], [0, 1], 0.0, RECT)
    assert frictionless.translation_angles is None  # mu = 0: no open friction cone


# --- simulation ----------------------------------------------------------------


def test_centred_point_push_translates() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=3)
    path = [[0.0, -1.0 + 0.05 * k, 0.0] for k in range(11)]
    traj = simulate_pushing(SQUARE, s, path, 0.3)
    assert np.allclose(traj.slider_poses[-1], [0.0, 0.5, 0.0], atol=1e-7)
    assert set(traj.modes) == {"f"}


def test_offcentre_point_push_turns_with_the_vote() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=3)
    path = [[-0.6, -1.0 + 0.02 * k, 0.0] for k in range(21)]
    traj = simulate_pushing(SQUARE, s, path, 0.3)
    vote = voting_theorem([-0.6, -1.0], [0, 1], 0.3, [0, 1], [0, 0])
    assert vote.rotation == -1
    assert np.all(np.diff(traj.slider_poses[:, 2]) < 0)
    assert all(c == 1 for c in traj.contact_counts)


def test_simulation_without_contact_leaves_the_slider() -> None:
    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=2)
    traj = simulate_pushing(SQUARE, s, [[5.0, 5.0, 0.0], [5.0, 6.0, 0.0]], 0.3)
    assert traj.modes == ("",) and np.allclose(traj.slider_poses, 0.0)
    with pytest.raises(ShapeError):
        simulate_pushing(SQUARE, s, [[0.0, 0.0, 0.0]], 0.3)


# --- the exact no-roll condition vs brute force (issue #5) ----------------------


def _brute_stable(
    xs: np.ndarray,
    sign: int,
    seg: np.ndarray,
    n: np.ndarray,
    mu: float,
    region: np.ndarray,
    c: np.ndarray,
    a: float,
    contacts: int = 10_000,
    directions: int = 1440,
) -> np.ndarray:
    """Figure 7.19's three conditions by brute force, for centres ``xs`` turning ``sign``.

    1. both contact ends move into the slider; 2. no slip: the lines through
    ``x`` that meet the region have normals (the force directions whose strips
    hold ``x``, sampled at ``directions`` angles) all strictly inside the
    friction cone (also those through each vertex), and neither cone edge's strip
    holds ``x``; 3. no roll: the
    Peshkin-bisector strips of the ends do not hold ``x`` and the strip of one
    of ``contacts`` evenly spread interior points does.
    """
    out = np.ones(len(xs), dtype=bool)
    for v in seg:  # rotation sign about x moves v by sign * perp(v - x)
        r = v - xs
        out &= sign * (r[:, 0] * n[1] - r[:, 1] * n[0]) > 0
    phi = math.atan(mu)

    def in_strip(d: np.ndarray) -> np.ndarray:  # d: (k, 2); returns (len(xs), k)
        proj = region @ d.T
        s = xs @ d.T
        return (s >= proj.min(0)) & (s <= proj.max(0))

    t = np.array([-n[1], n[0]])
    edges = np.array([n * math.cos(phi) + t * math.sin(phi), n * math.cos(phi) - t * math.sin(phi)])
    out &= ~in_strip(edges).any(axis=1)
    ang = np.arange(directions) * math.pi / directions
    dirs = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    inside_cone = np.abs(dirs @ n) > math.cos(phi)
    out &= ~(in_strip(dirs) & ~inside_cone).any(axis=1)
    # and the lines through x and each vertex (they meet the region; the extreme
    # ones bound the set of such lines, however narrow it is seen from far away)
    for r in region:
        w = xs - r
        k = np.hypot(w[:, 0], w[:, 1])
        out &= np.abs(w[:, 0] * n[0] + w[:, 1] * n[1]) < math.sin(phi) * k
    ts = (np.arange(contacts) + 0.5) / contacts
    us = seg[0] + ts[:, None] * (seg[1] - seg[0]) - c
    half = 0.5 * np.einsum("ij,ij->i", us, us)
    ends = seg - c
    for lo in range(0, len(xs), 256):
        y = xs[lo : lo + 256] - c
        s = y @ us.T
        some = ((s >= -(a**2)) & (s <= half)).any(axis=1)
        se = y @ ends.T
        at_end = ((se >= -(a**2)) & (se <= 0.5 * np.sum(ends**2, axis=1))).any(axis=1)
        out[lo : lo + 256] &= some & ~at_end
    return out


def _boundary_distance(
    xs: np.ndarray, seg: np.ndarray, n: np.ndarray, mu: float, region: np.ndarray, c, a
) -> np.ndarray:
    """Distance from each centre to the nearest line that bounds a condition."""
    lines = [(np.array([n[1], -n[0]]), float(np.array([n[1], -n[0]]) @ v)) for v in seg]
    phi = math.atan(mu)
    t = np.array([-n[1], n[0]])
    for d in (n * math.cos(phi) + t * math.sin(phi), n * math.cos(phi) - t * math.sin(phi)):
        proj = region @ d
        lines += [(d, float(proj.min())), (d, float(proj.max()))]
    for v in seg:
        u = v - c
        k = float(np.linalg.norm(u))
        lines += [(u / k, float(u @ c - a * a) / k), (u / k, float(u @ c + 0.5 * u @ u) / k)]
    return np.min([np.abs(xs @ d - b) for d, b in lines], axis=0)


def _random_convex(rng: np.random.Generator) -> np.ndarray:
    pts = rng.normal(size=(int(rng.integers(3, 9)), 2)) * rng.uniform(0.5, 2.0, 2)
    return pts[ConvexHull(pts).vertices]


def _cases() -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray, float]]:
    cases = [
        ("rectangle", RECT, np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0]), 0.5),
        ("brost", BROST, *_intermediate_edge(BROST), 0.5),
    ]
    rng = np.random.default_rng(5)
    for k in range(8):
        hull = _random_convex(rng)
        i = int(rng.integers(len(hull)))
        a, b = hull[i], hull[(i + 1) % len(hull)]
        e = b - a
        cases.append(
            (
                f"random-{k}",
                hull,
                np.array([a, b]),
                np.array([-e[1], e[0]]) / np.linalg.norm(e),
                float(rng.uniform(0.05, 1.2)),
            )
        )
    return cases


@pytest.mark.parametrize(("name", "region", "seg", "normal", "mu"), _cases())
def test_stable_region_matches_dense_brute_force(
    name: str, region: np.ndarray, seg: np.ndarray, normal: np.ndarray, mu: float
) -> None:
    """The exact region against brute force with 10^4 contact points and 1440 force
    directions, on 2 x 2300 centres (1500 within 6 a, 800 within 45 a, 200 from the
    region): they may disagree only within 1e-6 a of a bounding line, at most twice
    per sense (measured: no disagreement in 50 000 classifications)."""
    reg = stable_pushing_region(seg, normal, mu, region)
    x, y = region[:, 0], region[:, 1]  # the area centroid (the default centre of friction)
    cr = x * np.roll(y, -1) - np.roll(x, -1) * y
    c = np.array([(x + np.roll(x, -1)) @ cr, (y + np.roll(y, -1)) @ cr]) / (3.0 * cr.sum())
    assert np.allclose(reg.center, c)
    a = float(np.max(np.linalg.norm(region - c, axis=1)))
    rng = np.random.default_rng(sum(map(ord, name)))
    near = c + rng.uniform(-6 * a, 6 * a, size=(1500, 2))
    far = c + rng.uniform(-45 * a, 45 * a, size=(800, 2))
    xs = np.vstack([near, far] + [p.euclidean[None] for p in reg.sample(200, seed=3)])
    stable_total = 0
    for sign in (1, -1):
        brute = _brute_stable(xs, sign, seg, normal, mu, region, c, a)
        exact = np.array(
            [reg.contains(OrientedPoint.finite(float(x), float(y), sign=sign)) for x, y in xs]
        )
        differ = brute != exact
        dist = _boundary_distance(xs, seg, normal, mu, region, c, a)
        assert np.all(dist[differ] < 1e-6 * a), (name, sign, int(differ.sum()))
        assert int(differ.sum()) <= 2, (name, sign, int(differ.sum()))
        stable_total += int(exact.sum())
    if reg.pieces:
        assert stable_total >= 200  # the sampled centres at least: the test is not vacuous


def test_stable_region_is_exact_far_from_the_slider() -> None:
    """Far centres need contact points closer than 10^-4 apart: sampling would miss them.

    400 sampled contact points once dropped every rotation piece of the rectangle
    for ``extent=1e4``; 10^6 points still find the witnesses of these centres.
    """
    seg, normal = np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0])
    reg = stable_pushing_region(seg, normal, 0.5, RECT, extent=1e4)
    assert {s for s, _ in reg.pieces} == {1, -1}
    centres = reg.sample(2000, seed=9)
    far = [p for p in centres if np.linalg.norm(p.euclidean) > 3e3][:12]
    assert len(far) == 12
    a = math.sqrt(5.0)
    for p in far:
        brute = _brute_stable(
            p.euclidean[None], p.sign, seg, normal, 0.5, RECT, np.zeros(2), a, contacts=10**6
        )
        assert brute[0]
    # far centres that slip (33.7 deg off the tangent, past the 26.6 deg cone) or
    # turn the wrong way (the ends would leave the pusher) are out, by brute force too
    for x, y, sign in ((-3000.0, -2000.0, 1), (-3000.0, 40.0, -1)):
        assert not reg.contains(OrientedPoint.finite(x, y, sign=sign))
        assert not _brute_stable(np.array([[x, y]]), sign, seg, normal, 0.5, RECT, np.zeros(2), a)[
            0
        ]
    assert reg.contains(OrientedPoint.finite(-3000.0, 40.0, sign=1))


def test_stable_region_samples_is_deprecated_and_degenerate_end() -> None:
    seg, normal = np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0])
    with pytest.warns(DeprecationWarning, match="samples"):
        old = stable_pushing_region(seg, normal, 0.5, RECT, samples=400)
    new = stable_pushing_region(seg, normal, 0.5, RECT)
    assert [s for s, _ in old.pieces] == [s for s, _ in new.pieces]
    assert all(np.array_equal(p, q) for (_, p), (_, q) in zip(old.pieces, new.pieces, strict=True))
    # a contact end at the centre of friction: its strip is the whole plane, no centre
    # is outside it, so no rotation rolls safely
    at_end = stable_pushing_region(seg, normal, 0.5, RECT, center=[-2.0, -1.0])
    assert at_end.pieces == ()


def test_stable_region_rechecks_the_no_roll_witness(monkeypatch: pytest.MonkeyPatch) -> None:
    """The per-piece certificate is live: a witness that fails is an error."""
    import mechmanip.convex.stable_pushing as pushing

    seg, normal = np.array([[-2.0, -1.0], [2.0, -1.0]]), np.array([0.0, 1.0])
    reg = stable_pushing_region(seg, normal, 0.5, RECT)
    for sign, poly in reg.pieces:  # the real witness exists at every vertex-mean too
        t = pushing._roll_witness(poly.mean(axis=0), seg, np.zeros(2), math.sqrt(5.0))
        assert t is not None and 0.0 < t < 1.0, sign
    monkeypatch.setattr(pushing, "_roll_witness", lambda *args, **kwargs: None)
    with pytest.raises(CertificateError, match="no-roll"):
        stable_pushing_region(seg, normal, 0.5, RECT)


# --- the model's polygon, result protocol and deprecated names ------------------------


def test_slider_is_the_models_polygon_or_body() -> None:
    from mechmanip.body import RigidBody
    from mechmanip.convex.pushing import as_slider_polygon
    from mechmanip.geometry import Polygon

    s = polygon_support(SQUARE, 1.0, 0.5, subdivisions=2)
    path = [[0.5, -1.0 + 0.05 * k, 0.0] for k in range(6)]
    ref = simulate_pushing(SQUARE, s, path, 0.3)
    for slider in (Polygon(SQUARE), RigidBody.planar_box(2.0, 2.0, mass=3.0), SQUARE[::-1]):
        traj = simulate_pushing(slider, s, path, 0.3)
        assert np.allclose(traj.slider_poses, ref.slider_poses, atol=1e-12)
        assert traj.modes == ref.modes
    assert ref.stats.solver == "clarabel" and ref.stats.iterations >= len(path) - 1
    with pytest.raises(ValidationError, match="convex"):
        as_slider_polygon([[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]])
    with pytest.raises(ValidationError, match="polygon shape"):
        as_slider_polygon(RigidBody.disc(1.0))
    with pytest.raises(ShapeError):
        as_slider_polygon(SQUARE[::-1], orient=False)


def test_pushed_motion_is_a_decision_with_solver_stats() -> None:
    s = point_supports(SQUARE, [1.0, 1.0, 1.0, 1.0], 0.5)
    m = minimum_power_motion(s, [PusherContact([0.5, -1.0], [0, 1], [0, 1])], 0.3)
    assert m.holds and m.decided and m.status.name == "HOLDS"
    assert m.stats.solver == "clarabel" and m.stats.status in ("Solved", "AlmostSolved")
    assert m.stats.iterations >= 1 and m.stats.seconds > 0.0
    with pytest.warns(DeprecationWarning, match="stats.iterations"):
        assert m.iterations == m.stats.iterations


def test_deprecated_tolerance_keywords_warn_and_act() -> None:
    s = point_supports(SQUARE, [1.0, 1.0, 1.0, 1.0], 0.5)
    ct = [PusherContact([0.5, -1.0], [0, 1], [0, 1])]
    new = minimum_power_motion(s, ct, 0.3, solver_rtol=1e-9)
    with pytest.warns(DeprecationWarning, match="solver_rtol"):
        old = minimum_power_motion(s, ct, 0.3, tol=1e-9)
    assert np.array_equal(old.twist, new.twist)
    sq = polygon_support(SQUARE, 1.0, 0.5, subdivisions=2)
    path = [[0.0, -3.0, 0.0], [0.0, -2.9, 0.0]]  # 2 below the slider
    with pytest.warns(DeprecationWarning, match="contact_atol"):
        far = simulate_pushing(SQUARE, sq, path, 0.3, contact_tol=10.0)
    assert far.contact_counts[0] == 1  # the old keyword still sets the gap
    assert simulate_pushing(SQUARE, sq, path, 0.3, contact_atol=10.0).contact_counts[0] == 1
    assert simulate_pushing(SQUARE, sq, path, 0.3).contact_counts[0] == 0


def test_clipping_through_a_vertex_keeps_the_piece() -> None:
    """The stable region clips the model's Polygon; a cut through a vertex (two strip
    lines meeting at a support-region corner, as in the random-2 case) must not lose it."""
    from mechmanip.geometry import Polygon

    piece = Polygon([[0, 0], [1, 0], [1, 1], [0, 1]]).clip([1.0, 1.0], math.nextafter(1.0, 2.0))
    assert piece is not None and piece.vertices.shape == (3, 2)
    assert piece.area == pytest.approx(0.5, abs=1e-12)
