"""Impact laws (Mason 2001, chapter 9): particles, impulse map, Routh's method."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip.errors import FrictionError, ShapeError, ValidationError
from mechmanip.symbolic.impact import (
    IMPULSE_SYMBOLS,
    compression_line,
    contact_impulse_matrix,
    particle_impact,
    particle_impact_naive_coulomb,
    routh_impact,
    sticking_line,
)

It, In = IMPULSE_SYMBOLS


def test_book_example_1_lines_eq_9_39_9_40() -> None:
    assert sticking_line(1, 1, (1, -2), (-1, -1)) == -1 + 5 * It + 2 * In
    assert compression_line(1, 1, (1, -2), (-1, -1)) == -1 + 2 * It + 2 * In
    # exercise 9.3: along the sticking line dIt/dIn = -2/5
    s = sticking_line(1, 1, (1, -2), (-1, -1))
    assert -sp.diff(s, In) / sp.diff(s, It) == sp.Rational(-2, 5)


def test_book_example_1_trace() -> None:
    r = routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    assert [(s.mode, s.phase) for s in r.stages] == [
        ("l", "compression"),
        ("r", "compression"),
        ("r", "restitution"),
    ]
    assert r.impulse[1] == pytest.approx(1.5 * r.compression_impulse)
    # exercise 9.3: mu >= 0.4 sticks, mu < 0.4 reverses
    assert [s.mode for s in routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.4).stages][1] == "f"
    assert [s.mode for s in routh_impact(1, 1, (1, -2), (-1, -1), 0.5, 0.39).stages][1] == "r"


def test_impulse_map_matches_rigid_body_momentum(rng: np.random.Generator) -> None:
    for _ in range(5):
        m, k = rng.uniform(0.5, 2.0, 2)
        r = rng.normal(size=2)
        P = rng.normal(size=2)
        K = np.array(contact_impulse_matrix(m, k, r.tolist()).evalf(), dtype=float)
        dv = P / m
        dw = (r[0] * P[1] - r[1] * P[0]) / (m * k**2)
        dc = dv + dw * np.array([-r[1], r[0]])
        np.testing.assert_allclose(K @ P, dc, atol=1e-12)
        assert np.all(np.linalg.eigvalsh(K) > 0)


def test_symbolic_lines_match_map() -> None:
    m, k, rt, rn, ct, cn = sp.symbols("m rho r_t r_n c_t c_n")
    K = contact_impulse_matrix(m, k, (rt, rn))
    c = sp.Matrix([ct, cn]) + K * sp.Matrix([It, In])
    assert sp.simplify(sticking_line(m, k, (rt, rn), (ct, cn)) - c[0]) == 0
    assert sp.simplify(compression_line(m, k, (rt, rn), (ct, cn)) - c[1]) == 0


def test_routh_invariants_on_random_impacts(rng: np.random.Generator) -> None:
    for _ in range(40):
        m, k = rng.uniform(0.5, 2.0, 2)
        r = np.array([rng.normal(), -abs(rng.normal()) - 0.1])
        c0 = np.array([rng.normal(), -rng.uniform(0.1, 2.0)])
        e, mu = rng.uniform(0, 1), rng.uniform(0, 1.5)
        res = routh_impact(m, k, r, c0, e, mu)
        assert res.energy_change <= 1e-12
        assert res.impulse[1] == pytest.approx((1 + e) * res.compression_impulse, abs=1e-10)
        assert abs(res.impulse[0]) <= mu * res.impulse[1] + 1e-12
        for s in res.stages:
            d = s.end - s.start
            assert d[1] >= -1e-15 and abs(d[0]) <= mu * d[1] + 1e-12
        assert res.velocity[1] >= -1e-10  # no penetration after impact
        K = np.array(contact_impulse_matrix(m, k, r.tolist()).evalf(), dtype=float)
        np.testing.assert_allclose(res.velocity, c0 + K @ res.impulse, atol=1e-12)


def test_particle_restitution_laws_agree_without_friction() -> None:
    for e in (0.0, 0.3, 1.0):
        Pn, vn = particle_impact(2.0, [0.4, -1.5], e, law="newton")
        Pp, vp = particle_impact(2.0, [0.4, -1.5], e, law="poisson")
        np.testing.assert_allclose(Pn, Pp)
        np.testing.assert_allclose(vn, [0.4, 1.5 * e])
        np.testing.assert_allclose(vp, vn)
    P, v = particle_impact(1.0, [0.0, 1.0], 0.5)
    assert P.tolist() == [0.0, 0.0] and v.tolist() == [0.0, 1.0]


def test_naive_coulomb_gains_energy_routh_does_not() -> None:
    eps = 1e-3
    v0 = np.array([-eps, -1.0])
    _, v1 = particle_impact_naive_coulomb(1.0, v0, 0.0, 3.0)
    assert v1 @ v1 > v0 @ v0  # eq. 9.25: final tangential speed ~3
    # a particle is a body with r = 0 (any rho): Routh ends at rest (figure 9.3)
    res = routh_impact(1.0, 1.0, (0.0, 0.0), v0, 0.0, 3.0)
    np.testing.assert_allclose(res.velocity, [0.0, 0.0], atol=1e-12)
    assert [s.mode for s in res.stages] == ["l", "f"]
    elastic = routh_impact(1.0, 1.0, (0.0, 0.0), v0, 1.0, 3.0)
    np.testing.assert_allclose(elastic.velocity, [0.0, 1.0], atol=1e-12)


def test_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="approaching"):
        routh_impact(1, 1, (1, -2), (-1, 1), 0.5, 0.3)
    with pytest.raises(ValidationError, match="restitution"):
        routh_impact(1, 1, (1, -2), (-1, -1), 1.5, 0.3)
    with pytest.raises(FrictionError):
        routh_impact(1, 1, (1, -2), (-1, -1), 0.5, -0.3)
    with pytest.raises(ValidationError, match="rho > 0"):
        contact_impulse_matrix(1, 0, (1, 2))
    with pytest.raises(ShapeError):
        sticking_line(1, 1, (1, 2, 3), (0, -1))
    with pytest.raises(ValidationError, match="law"):
        particle_impact(1.0, [0, -1], 0.5, law="huygens")  # type: ignore[arg-type]


def test_book_example_2_tangential_impact_of_the_sliding_rod() -> None:
    # lines -1 + 17 It - 4 In = 0 and -4 It + 2 In = 0 (the extraction lost the minus of -4 It:
    # the impulse map is symmetric, so both cross terms are -rt rn / (m rho^2) = -4)
    r, c0 = (-1, -4), (-1, 0)
    assert sticking_line(1, 1, r, c0) == -1 + 17 * It - 4 * In
    assert compression_line(1, 1, r, c0) == -4 * It + 2 * In
    res = routh_impact(1, 1, r, c0, 0.5, float(sp.tan(sp.rad(75))))
    assert [(s.mode, s.phase) for s in res.stages] == [
        ("l", "compression"),
        ("f", "compression"),
        ("f", "restitution"),
    ]
    assert res.velocity[0] == pytest.approx(0.0, abs=1e-12) and res.velocity[1] > 0
    assert res.energy_change < 0


def test_tangential_contact_without_impact() -> None:
    # low friction: left sliding keeps the rod on the surface (8.8), no impulse
    res = routh_impact(1, 1, (-(3**0.5) * 2, -2), (-1, 0), 0.5, 0.1)
    assert res.stages == () and res.impulse.tolist() == [0.0, 0.0]
