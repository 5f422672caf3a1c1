"""Planar single-contact dynamics in closed form (Mason 2001, section 8.8)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.symbolic.contact_dynamics import (
    planar_contact_acceleration,
    single_contact_mode,
    sliding_rod,
    sliding_rod_consistency,
)

m, Iz, ell, th, mu, g = sp.symbols("m I ell theta mu g", positive=True)


def test_contact_acceleration_matches_differentiated_kinematics(rng: np.random.Generator) -> None:
    # eq. 8.109-8.111: pc = p0 - ell (cos t, sin t); differentiate twice along a trajectory
    t = sp.Symbol("t")
    x0, y0, ang = (sp.Function(n)(t) for n in ("x", "y", "a"))
    pc = sp.Matrix([x0, y0]) - ell * sp.Matrix([sp.cos(ang), sp.sin(ang)])
    f = sp.Matrix(sp.symbols("fx fy"))
    fa, na = sp.Matrix(sp.symbols("ax ay")), sp.Symbol("na")
    r = pc - sp.Matrix([x0, y0])
    alpha = (r[0] * f[1] - r[1] * f[0] + na) / Iz
    newton = {
        sp.diff(x0, t, 2): (f[0] + fa[0]) / m,
        sp.diff(y0, t, 2): (f[1] + fa[1]) / m,
        sp.diff(ang, t, 2): alpha,
    }
    direct = sp.diff(pc, t, 2).subs(newton)
    w = sp.Symbol("w")
    direct = direct.subs(sp.diff(ang, t), w).subs(ang, th)
    ours = planar_contact_acceleration(m, Iz, r.subs(ang, th), w, f, fa, na)
    assert (direct - ours).applyfunc(sp.simplify) == sp.zeros(2, 1)


def test_book_inconsistent_rod_eq_8_127() -> None:
    phi = sp.rad(75)
    factor = sliding_rod_consistency(1, 1, 4, sp.pi / 6, sp.tan(phi))
    assert float(factor) < 0
    # the book's form with the friction angle
    book = 1 + 16 * sp.cos(sp.pi / 6) * sp.cos(sp.pi / 6 + phi) / sp.cos(phi)
    assert float(factor) == pytest.approx(float(book), abs=1e-12)
    modes = sliding_rod(1, 1, 4, sp.pi / 6, sp.tan(phi), 9.81)
    assert modes["s"].consistent is False
    assert modes["l"].consistent is False
    assert float(modes["l"].force[1]) < 0  # the required normal force would pull


def test_rod_consistent_with_low_friction_or_heavy_inertia() -> None:
    modes = sliding_rod(1, 1, 4, sp.pi / 6, sp.Rational(1, 10), 9.81)
    assert modes["l"].consistent is True
    assert sliding_rod(1, 100, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)["l"].consistent is True


def test_symbolic_left_sliding_normal_force_is_g_over_factor() -> None:
    sol = sliding_rod(m, Iz, ell, th, mu, g)["l"]
    factor = sliding_rod_consistency(m, Iz, ell, th, mu)
    assert sp.simplify(sol.force[1] - g / factor) == 0
    assert sp.simplify(sol.force[0] - mu * sol.force[1]) == 0
    assert sp.simplify(sol.acceleration[1]) == 0
    assert sol.consistent is None
    # identity used by the book: cos(t + phi)/cos(phi) = cos t - mu sin t with mu = tan phi
    phi = sp.Symbol("phi")
    lhs = sp.cos(th + phi) / sp.cos(phi)
    assert sp.simplify(lhs - (sp.cos(th) - sp.tan(phi) * sp.sin(th))) == 0


def test_fixed_and_sliding_modes_of_a_resting_block() -> None:
    # a point below the centre of mass, gravity only: sticking needs fn = m g, ft = 0
    fix = single_contact_mode(
        "f", 2, 1, [0, -1], 0, sp.Rational(1, 2), applied_force=[0, -2 * 9.81]
    )
    assert fix.consistent is True
    assert float(fix.force[1]) == pytest.approx(2 * 9.81)
    # push sideways harder than friction can hold: sticking fails
    push = single_contact_mode("f", 1, 1, [0, -1], 0, sp.Rational(1, 10), applied_force=[5, -1])
    assert push.consistent is False
    right = single_contact_mode("r", 1, 1, [0, -1], 0, sp.Rational(1, 10), applied_force=[5, -1])
    assert right.consistent is True and float(right.acceleration[0]) > 0


def test_bad_inputs() -> None:
    with pytest.raises(ValidationError, match="mode"):
        single_contact_mode("x", 1, 1, [0, -1], 0, 1)
    with pytest.raises(ValidationError, match="mu >= 0"):
        single_contact_mode("l", 1, 1, [0, -1], 0, -1)
    with pytest.raises(ValidationError, match="mass > 0"):
        planar_contact_acceleration(0, 1, [0, 1], 0, [0, 0])
    with pytest.raises(ShapeError):
        planar_contact_acceleration(1, 1, [0, 1, 2], 0, [0, 0])


def test_figure_8_7_indeterminate_rod() -> None:
    from mechmanip.symbolic.contact_dynamics import standing_rod

    modes = standing_rod(1, 1, 4, sp.pi / 6, sp.tan(sp.rad(75)), 9.81)
    assert modes["s"].consistent is False
    assert modes["l"].consistent is True and modes["l"].force == sp.zeros(2, 1)
    assert modes["f"].consistent is True and float(modes["f"].force[1]) > 0
    # symbolic fixed-mode normal force and the friction it needs
    sym = standing_rod(m, Iz, ell, th, mu, g)["f"]
    fn = g * m**2 * ell**2 * sp.sin(th) * sp.cos(th) / (Iz + m * ell**2)
    assert sp.simplify(sym.force[1] - fn) == 0
    need = sp.simplify(sym.force[0] / sym.force[1])
    ratio = float(need.subs({m: 1, Iz: 1, ell: 4, th: sp.pi / 6}))
    # below that friction the fixed mode fails and only the skimming slide remains
    low = standing_rod(1, 1, 4, sp.pi / 6, ratio * 0.99, 9.81)
    assert low["f"].consistent is False and low["l"].consistent is True
