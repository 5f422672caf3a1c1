"""Routh's impulse space derived exactly (Mason 2001, chapter 9), and the deprecated aliases."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.lcp import routh
from mechmanip.results import Status
from mechmanip.symbolic.compile import to_numpy
from mechmanip.symbolic.impact import (
    IMPULSE_SYMBOLS,
    compression_line_expr,
    impulse_matrix_expr,
    sticking_line_expr,
    sticking_slope_expr,
)

It, In = IMPULSE_SYMBOLS


def test_book_example_1_matrix_and_lines_eq_9_39_9_40() -> None:
    assert impulse_matrix_expr(1, 1, (1, -2)) == sp.ImmutableMatrix([[5, 2], [2, 2]])
    assert sticking_line_expr(1, 1, (1, -2), (-1, -1)) == -1 + 5 * It + 2 * In
    assert compression_line_expr(1, 1, (1, -2), (-1, -1)) == -1 + 2 * It + 2 * In
    # exercise 9.3: along the sticking line dIt/dIn = -2/5, so sticking needs mu >= 2/5
    assert sticking_slope_expr(1, 1, (1, -2)) == sp.Rational(-2, 5)
    s = sticking_line_expr(1, 1, (1, -2), (-1, -1))
    assert -sp.diff(s, In) / sp.diff(s, It) == sp.Rational(-2, 5)


def test_book_example_2_the_sliding_rod() -> None:
    # lines -1 + 17 It - 4 In = 0 and -4 It + 2 In = 0 (the extraction lost the minus of -4 It:
    # the impulse map is symmetric, so both cross terms are -rt rn / (m rho^2) = -4)
    r, c0 = (-1, -4), (-1, 0)
    assert impulse_matrix_expr(1, 1, r) == sp.ImmutableMatrix([[17, -4], [-4, 2]])
    assert sticking_line_expr(1, 1, r, c0) == -1 + 17 * It - 4 * In
    assert compression_line_expr(1, 1, r, c0) == -4 * It + 2 * In


def test_exercise_9_2_and_floats_become_rationals() -> None:
    assert impulse_matrix_expr(1, 2, (1, -2)) == sp.ImmutableMatrix(
        [[2, sp.Rational(1, 2)], [sp.Rational(1, 2), sp.Rational(5, 4)]]
    )
    assert impulse_matrix_expr(1.0, 2.0, (1.0, -2.0)) == impulse_matrix_expr(1, 2, (1, -2))
    assert sticking_slope_expr(1, 2, (1, -2)) == sp.Rational(-1, 4)  # mu >= 1/4 sticks


def test_derivation_is_the_book_closed_form_symbolically() -> None:
    m, k = sp.symbols("m rho", positive=True)
    rt, rn, ct, cn = sp.symbols("r_t r_n c_t c_n", real=True)
    K = impulse_matrix_expr(m, k, (rt, rn))
    book = sp.Matrix([[k**2 + rn**2, -rt * rn], [-rt * rn, k**2 + rt**2]]) / (m * k**2)  # 9.36
    assert (K - book).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert K.is_symmetric()
    c = sp.Matrix([ct, cn]) + K * sp.Matrix([It, In])
    assert sp.simplify(sticking_line_expr(m, k, (rt, rn), (ct, cn)) - c[0]) == 0
    assert sp.simplify(compression_line_expr(m, k, (rt, rn), (ct, cn)) - c[1]) == 0
    assert sp.simplify(sticking_slope_expr(m, k, (rt, rn)) - rt * rn / (k**2 + rn**2)) == 0
    # positive definite: K_tt > 0 and det K = 1 / (m^2 rho^2) (rho^2 + rt^2 + rn^2) > 0
    assert sp.simplify(K.det() - (k**2 + rt**2 + rn**2) / (m**2 * k**2)) == 0


def test_numeric_tracer_uses_the_derivation(rng: np.random.Generator) -> None:
    # the lcp tracer's K, its lines and its sticking slope are the compiled derivation
    m, k, rt, rn, ct, cn = sp.symbols("m rho r_t r_n c_t c_n")
    K_of = to_numpy(impulse_matrix_expr(m, k, (rt, rn)), [m, k, rt, rn])
    s_of = to_numpy(sticking_line_expr(m, k, (rt, rn), (ct, cn)), [m, k, rt, rn, ct, cn, It, In])
    c_of = to_numpy(compression_line_expr(m, k, (rt, rn), (ct, cn)), [m, k, rt, rn, ct, cn, It, In])
    for _ in range(20):
        mass, rho = rng.uniform(0.3, 3.0, 2)
        r = rng.uniform(-3, 3, 2)
        c0 = np.array([rng.uniform(-2, 2), rng.uniform(-2, -0.1)])
        K = routh.contact_impulse_matrix(mass, rho, r)
        np.testing.assert_allclose(K, K_of(mass, rho, *r), rtol=1e-14)
        exact = impulse_matrix_expr(
            sp.Float(mass, 30), sp.Float(rho, 30), (sp.Float(r[0], 30), sp.Float(r[1], 30))
        )
        np.testing.assert_allclose(K, np.array(exact.evalf(), dtype=float), rtol=1e-14)
        res = routh.routh_impact(mass, rho, r, c0, 0.5, 1.0)
        np.testing.assert_allclose(res.matrix, K, rtol=1e-15)
        assert res.sticking_slope == pytest.approx(
            float(sticking_slope_expr(mass, rho, tuple(r))), rel=1e-12
        )
        for P in [s.end for s in res.stages]:
            ct1, cn1 = c0 + K @ P
            assert s_of(mass, rho, *r, *c0, *P) == pytest.approx(ct1, abs=1e-12)
            assert c_of(mass, rho, *r, *c0, *P) == pytest.approx(cn1, abs=1e-12)


def test_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="rho > 0"):
        impulse_matrix_expr(1, 0, (1, 2))
    with pytest.raises(ValidationError, match="mass > 0"):
        impulse_matrix_expr(-1, 1, (1, 2))
    with pytest.raises(ShapeError):
        sticking_line_expr(1, 1, (1, 2, 3), (0, -1))
    with pytest.raises(ShapeError):
        compression_line_expr(1, 1, (1, 2), (0,))


# ------------------------------------------------------ deprecated aliases (one release)


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("contact_impulse_matrix", impulse_matrix_expr),
        ("sticking_line", sticking_line_expr),
        ("compression_line", compression_line_expr),
    ],
)
def test_old_symbolic_names_warn_and_are_the_derivations(old: str, new: object) -> None:
    import mechmanip.symbolic.impact as impact

    with pytest.warns(DeprecationWarning, match=old):
        assert getattr(impact, old) is new


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("routh_impact", "routh_impact"),
        ("particle_impact", "particle_impact"),
        ("particle_impact_naive_coulomb", "particle_impact_naive_coulomb"),
        ("ImpactStage", "ImpactStage"),
        ("PlanarImpact", "RouthImpact"),
    ],
)
def test_old_symbolic_tracer_names_warn_and_are_the_numeric_engine(old: str, new: str) -> None:
    import mechmanip.symbolic.impact as impact

    with pytest.warns(DeprecationWarning, match=old):
        assert getattr(impact, old) is getattr(routh, new)


def test_package_level_aliases_warn_and_return_the_one_result_type() -> None:
    import mechmanip.symbolic as symbolic

    with pytest.warns(DeprecationWarning, match="routh_impact"):
        old = symbolic.routh_impact
    r = old(1, 1, (1, -2), (-1, -1), 0.5, 0.3)
    assert isinstance(r, routh.RouthImpact) and r.status is Status.IMPACT
    with pytest.warns(DeprecationWarning, match="particle_impact"):
        assert symbolic.particle_impact is routh.particle_impact
    with pytest.raises(AttributeError):
        symbolic.no_such_name  # noqa: B018
