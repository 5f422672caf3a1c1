"""Lie brackets, closures, Frobenius and bracket motions (Mason 2001, section 2.5)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.symbolic.compile import to_numpy
from mechmanip.symbolic.examples import kinematic_car, unicycle, unsteered_cart
from mechmanip.symbolic.nonholonomic import (
    accessibility_rank,
    bracket_motion,
    frobenius_test,
    involutive_closure,
    is_involutive,
    iterated_bracket,
    lie_bracket,
    pfaffian_vector_fields,
)


def test_unicycle_bracket_eq_2_20() -> None:
    s = unicycle()
    g1, g2 = s.fields
    t = s.q[2]
    assert lie_bracket(g1, g2, s.q) == sp.Matrix([-sp.sin(t), sp.cos(t), 0])
    assert lie_bracket(g2, g1, s.q) == sp.Matrix([sp.sin(t), -sp.cos(t), 0])
    r = frobenius_test(s.fields, s.q)
    assert not r.holds and r.distribution_rank == 2 and r.closure_rank == 3
    assert r.witness == sp.Matrix([-sp.sin(t), sp.cos(t), 0])
    # the bracket violates the constraint: it is the sideways (parallel-parking) motion
    assert sp.simplify((s.constraints * r.witness)[0]) == -1


def test_unicycle_fields_from_its_constraint() -> None:
    s = unicycle()
    fields = pfaffian_vector_fields(s.constraints, s.q)
    assert len(fields) == 2
    for f in fields:
        assert sp.simplify(s.constraints * f) == sp.zeros(1, 1)
    assert accessibility_rank(fields, s.q) == 3


def test_unsteered_cart_is_holonomic() -> None:
    s = unsteered_cart()
    fields = pfaffian_vector_fields(s.constraints, s.q)
    assert len(fields) == 1
    assert frobenius_test(fields, s.q).holds
    assert accessibility_rank(fields, s.q) == 1


def test_exercise_2_10_planar_body_two_constraints_holonomic(rng: np.random.Generator) -> None:
    x, y, t = sp.symbols("x y theta")
    for _ in range(3):
        a = [sp.Rational(int(v), 7) for v in rng.integers(-9, 10, size=6)]
        W = sp.Matrix(
            [
                [a[0] + sp.sin(t), a[1] * x, a[2] + y],
                [a[3] * y, a[4] + sp.cos(t), a[5] + x * y],
            ]
        )
        fields = pfaffian_vector_fields(W, [x, y, t])
        assert len(fields) == 1
        assert frobenius_test(fields, [x, y, t]).holds


def test_kinematic_car_rank_4_and_word_lengths() -> None:
    s = kinematic_car()
    c = involutive_closure(s.fields, s.q)
    assert c.rank == 4 and c.distribution_rank == 2 and not c.involutive
    assert c.depth == 3
    assert accessibility_rank(s.fields, s.q, at=[0, 0, 0, 0]) == 4
    for f in s.fields:
        assert sp.simplify(s.constraints * f) == sp.zeros(2, 1)


def _poly_field(rng: np.random.Generator, q: list[sp.Symbol]) -> sp.Matrix:
    out = []
    for _ in q:
        e = sp.Integer(0)
        for _ in range(3):
            c = int(rng.integers(-3, 4))
            powers = rng.integers(0, 3, size=len(q))
            e += c * sp.Mul(*[v ** int(p) for v, p in zip(q, powers, strict=True)])
        out.append(e)
    return sp.Matrix(out)


def _numeric_jacobian(
    fn: Callable[[np.ndarray], np.ndarray], x: np.ndarray, h: float = 1e-6
) -> np.ndarray:
    n = len(x)
    J = np.zeros((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = h
        J[:, j] = (np.array(fn(*(x + e))) - np.array(fn(*(x - e)))) / (2 * h)
    return J


def test_bracket_matches_finite_differences_on_random_polynomial_fields(
    rng: np.random.Generator,
) -> None:
    q = list(sp.symbols("q0:3"))
    for _ in range(5):
        f, g = _poly_field(rng, q), _poly_field(rng, q)
        b = to_numpy(lie_bracket(f, g, q), q, backend="math")
        fn, gn = to_numpy(f, q, backend="math"), to_numpy(g, q, backend="math")
        x = rng.uniform(-1, 1, size=3)
        ref = _numeric_jacobian(gn, x) @ np.array(fn(*x)) - _numeric_jacobian(fn, x) @ np.array(
            gn(*x)
        )
        np.testing.assert_allclose(np.array(b(*x)), ref, atol=1e-6)


def test_bracket_antisymmetry_and_jacobi(rng: np.random.Generator) -> None:
    q = list(sp.symbols("q0:3"))
    f, g, h = (_poly_field(rng, q) for _ in range(3))
    assert (lie_bracket(f, g, q) + lie_bracket(g, f, q)).expand() == sp.zeros(3, 1)
    assert lie_bracket(f, f, q) == sp.zeros(3, 1)
    jac = (
        lie_bracket(f, lie_bracket(g, h, q), q)
        + lie_bracket(g, lie_bracket(h, f, q), q)
        + lie_bracket(h, lie_bracket(f, g, q), q)
    )
    assert jac.expand() == sp.zeros(3, 1)


def test_closure_rank_agrees_with_independent_exact_rank(rng: np.random.Generator) -> None:
    q = list(sp.symbols("q0:3"))
    for _ in range(4):
        f, g = _poly_field(rng, q), _poly_field(rng, q)
        words = [(0,), (1,), (0, 1), (0, 0, 1), (1, 0, 1)]
        cols = [iterated_bracket([f, g], w, q) for w in words]
        point = {s: sp.Rational(int(v), 5) for s, v in zip(q, rng.integers(-5, 6, 3), strict=True)}
        exact = sp.Matrix.hstack(*cols).subs(point).rank()
        assert accessibility_rank([f, g], q) == exact
        assert accessibility_rank([f, g], q, at=point) == exact


def test_rank_at_a_singular_point_uses_higher_brackets() -> None:
    x, y = sp.symbols("x y")
    f, g = sp.Matrix([1, 0]), sp.Matrix([0, x])
    # generic rank 2 without brackets; at x = 0 g vanishes but [f, g] = (0, 1)
    assert accessibility_rank([f, g], [x, y]) == 2
    assert accessibility_rank([f, g], [x, y], at=[0, 0]) == 2
    assert accessibility_rank([g], [x, y], at={x: 0, y: 0}) == 0
    assert accessibility_rank([f, g], [x, y], at=[0.0, 0.0]) == 2


def test_zero_and_dependent_fields() -> None:
    x, y = sp.symbols("x y")
    assert accessibility_rank([sp.zeros(2, 1)], [x, y]) == 0
    c = involutive_closure([sp.Matrix([1, x]), sp.Matrix([2, 2 * x])], [x, y])
    assert c.rank == 1 and c.involutive and len(c.basis) == 1
    assert is_involutive([sp.Matrix([1, 0]), sp.Matrix([0, 1])], [x, y])


@pytest.mark.parametrize("eps", [0.05, 0.02, 0.01])
def test_bracket_motion_moves_eps_squared_along_bracket(eps: float) -> None:
    s = unicycle()
    m = bracket_motion(*s.fields, s.q, [0.3, -0.2, 0.7], eps)
    assert m.relative_error < 2 * eps
    assert np.linalg.norm(m.displacement) == pytest.approx(eps**2, rel=2 * eps)
    assert m.path.shape == (4 * 25 + 1, 3)
    assert not m.path.flags.writeable


def test_bracket_motion_error_is_third_order() -> None:
    s = kinematic_car()
    errs = []
    for eps in (0.04, 0.02):
        m = bracket_motion(*s.fields, s.q, [0, 0, 0.1, 0.2], eps)
        errs.append(np.linalg.norm(m.displacement - m.predicted))
    assert errs[0] / errs[1] == pytest.approx(8.0, rel=0.2)


def test_bad_inputs() -> None:
    x, y = sp.symbols("x y")
    with pytest.raises(ShapeError, match=r"shape \(2, 1\)"):
        lie_bracket([1, 0, 0], [0, 1], [x, y])
    with pytest.raises(ValidationError, match="Symbol"):
        lie_bracket([1, 0], [0, 1], [x, 2])
    with pytest.raises(ValidationError, match="distinct"):
        lie_bracket([1, 0], [0, 1], [x, x])
    with pytest.raises(ValidationError, match="at least one"):
        involutive_closure([], [x, y])
    with pytest.raises(ValidationError, match="range"):
        iterated_bracket([sp.Matrix([1, 0])], (0, 1), [x, y])
    with pytest.raises(ShapeError):
        pfaffian_vector_fields(sp.Matrix([[1, 0, 0]]), [x, y])
    with pytest.raises(ValidationError, match="missing"):
        accessibility_rank([sp.Matrix([1, 0])], [x, y], at={x: 0})
    with pytest.raises(ValidationError, match="eps"):
        bracket_motion([1, 0], [0, x], [x, y], [0, 0], -0.1)


_coeffs = st.lists(st.integers(-3, 3), min_size=6, max_size=6)


@settings(max_examples=15, deadline=None)
@given(cf=_coeffs, cg=_coeffs, ca=st.lists(st.integers(-3, 3), min_size=3, max_size=3))
def test_bracket_leibniz_rule_property(cf: list[int], cg: list[int], ca: list[int]) -> None:
    # [f, a g] = a [f, g] + (L_f a) g for any scalar function a (a derivation property)
    x, y = sp.symbols("x y")
    q = [x, y]
    f = sp.Matrix([cf[0] + cf[1] * x * y, cf[2] * x**2 + cf[3] * y + cf[4] * x + cf[5]])
    g = sp.Matrix([cg[0] * y**2 + cg[1], cg[2] * x + cg[3] * x * y + cg[4] * y + cg[5]])
    a = ca[0] + ca[1] * x + ca[2] * x * y
    lie_a = (sp.Matrix([a]).jacobian(sp.Matrix(q)) * f)[0]
    lhs = lie_bracket(f, a * g, q)
    rhs = a * lie_bracket(f, g, q) + lie_a * g
    assert (lhs - rhs).expand() == sp.zeros(2, 1)
    assert (lie_bracket(f, g, q) + lie_bracket(g, f, q)).expand() == sp.zeros(2, 1)


def test_frobenius_reports_the_full_closure_rank() -> None:
    car = kinematic_car()
    r = frobenius_test(car.fields, car.q)
    assert not r.holds and r.distribution_rank == 2 and r.closure_rank == 4
    assert r.witness_word == (0, 1)


def test_frobenius_result_is_a_decision_and_holonomic_warns() -> None:
    from mechmanip.results import SolverStats, Status

    x, y, t = sp.symbols("x y theta")
    r = frobenius_test([sp.Matrix([0, 0, 1]), sp.Matrix([sp.cos(t), sp.sin(t), 0])], [x, y, t])
    assert r.status is Status.FAILS and not r.holds and r.decided
    assert isinstance(r.stats, SolverStats) and r.stats.solver == "generic-rank"
    assert r.stats.iterations == r.closure_rank - r.distribution_rank == 1
    h = frobenius_test([sp.Matrix([sp.cos(t), sp.sin(t), 0])], [x, y, t])
    assert h.status is Status.HOLDS and h.holds and h.witness is None
    with pytest.warns(DeprecationWarning, match="holonomic"):
        assert h.holonomic is True
