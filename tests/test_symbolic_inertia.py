"""Mass properties by integration (Mason 2001, section 8.6)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip.errors import ShapeError, ValidationError
from mechmanip.symbolic.inertia import (
    MassProperties,
    box,
    check_inertia,
    composite,
    cone,
    cylinder,
    inertia_ellipsoid_axes,
    integrate_mass_properties,
    kinetic_energy,
    parallel_axis,
    polygonal_prism,
    principal_axes,
    radius_of_gyration,
    sphere,
)

R, h, a, b, c, rho = sp.symbols("R h a b c rho", positive=True)


def test_book_cylinder_eq_8_93_to_8_95_about_centre_of_mass() -> None:
    body = cylinder(1, 1)
    assert body.mass == sp.pi
    assert body.center == sp.zeros(3, 1)
    assert body.inertia == sp.diag(sp.pi / 3, sp.pi / 3, sp.pi / 2)
    # the book's decomposition: int y^2 dV = pi/4, int z^2 dV = pi/12 (eq. 8.88, 8.90)
    assert body.inertia[0, 0] - body.inertia[2, 2] / 2 == sp.pi / 12


def test_symbolic_dimensions_match_textbook_formulas() -> None:
    cyl = cylinder(R, h, density=rho)
    M = cyl.mass
    assert sp.simplify(M - rho * sp.pi * R**2 * h) == 0
    assert sp.simplify(cyl.inertia[0, 0] - M * (3 * R**2 + h**2) / 12) == 0
    assert sp.simplify(cyl.inertia[2, 2] - M * R**2 / 2) == 0
    bx = box(a, b, c, density=rho)
    assert sp.simplify(bx.inertia[2, 2] - bx.mass * (a**2 + b**2) / 12) == 0
    sph = sphere(R, density=rho)
    assert sp.simplify(sph.inertia[1, 1] - sp.Rational(2, 5) * sph.mass * R**2) == 0
    cn = cone(R, h, density=rho)
    assert sp.simplify(cn.mass - rho * sp.pi * R**2 * h / 3) == 0
    assert sp.simplify(cn.center[2] - h / 4) == 0
    assert sp.simplify(cn.inertia[2, 2] - sp.Rational(3, 10) * cn.mass * R**2) == 0
    expected = sp.Rational(3, 20) * cn.mass * R**2 + sp.Rational(3, 80) * cn.mass * h**2
    assert sp.simplify(cn.inertia[0, 0] - expected) == 0


def test_prism_matches_box_and_monte_carlo(rng: np.random.Generator) -> None:
    sq = polygonal_prism([(0, 0), (a, 0), (a, b), (0, b)], c)
    bx = box(a, b, c)
    assert sp.simplify(sq.inertia - bx.inertia) == sp.zeros(3, 3)
    assert sp.simplify(sq.center - sp.Matrix([a / 2, b / 2, 0])) == sp.zeros(3, 1)
    # an L-shaped (non-convex) prism against Monte Carlo integration
    L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 3), (0, 3)]
    body = polygonal_prism(L, 1)
    assert body.mass == 4
    pts = rng.uniform([0, 0, -0.5], [2, 3, 0.5], size=(400_000, 3))
    inside = (pts[:, 1] <= 1) | (pts[:, 0] <= 1)
    p = pts[inside]
    com = p.mean(axis=0)
    np.testing.assert_allclose(np.array(body.center, dtype=float).ravel(), com, atol=0.01)
    d = p - com
    mc = 4 * np.mean(
        [(d * d).sum(1)[:, None, None] * np.eye(3)[None]][0] - d[:, :, None] * d[:, None, :], axis=0
    )
    np.testing.assert_allclose(np.array(body.inertia, dtype=float), mc, atol=0.03)


def test_clockwise_polygon_rejected() -> None:
    with pytest.raises(ValidationError, match="counter-clockwise"):
        polygonal_prism([(0, 0), (0, 1), (1, 1), (1, 0)], 1)
    with pytest.raises(ShapeError):
        polygonal_prism([(0, 0), (1, 0)], 1)


def test_parallel_axis_and_composite_agree_with_direct_integration() -> None:
    x, y, z = sp.symbols("x y z")
    # a box from x = 0 to 2: inertia about the origin by direct integration
    direct = integrate_mass_properties(1, [x, y, z], [(0, 2), (0, 1), (0, 1)])
    about_origin = direct.inertia_about([0, 0, 0])
    second = sp.Matrix(
        3,
        3,
        lambda i, j: sp.integrate([x, y, z][i] * [x, y, z][j], (x, 0, 2), (y, 0, 1), (z, 0, 1)),
    )
    assert about_origin == second.trace() * sp.eye(3) - second
    halves = [
        box(1, 1, 1).transformed(
            sp.eye(3), [sp.Rational(k, 2), sp.Rational(1, 2), sp.Rational(1, 2)]
        )
        for k in (1, 3)
    ]
    whole = composite(halves)
    assert whole.mass == 2 and whole.center == direct.center and whole.inertia == direct.inertia
    assert parallel_axis(sp.zeros(3, 3), 1, [1, 2, 3]) == sp.Matrix(
        [[13, -2, -3], [-2, 10, -6], [-3, -6, 5]]
    )


def test_rotated_inertia_and_principal_axes(rng: np.random.Generator) -> None:
    from scipy.spatial.transform import Rotation

    body = box(1, 2, 3)
    Rm = sp.Matrix(Rotation.from_rotvec(rng.normal(size=3)).as_matrix())
    Ib = np.array(body.transformed(Rm).inertia, dtype=float)
    pa = principal_axes(sp.Matrix(Ib))
    np.testing.assert_allclose([float(m) for m in pa.moments], [2.5, 5.0, 6.5], atol=1e-12)
    V = np.array(pa.axes, dtype=float)
    np.testing.assert_allclose(V @ np.diag([float(m) for m in pa.moments]) @ V.T, Ib, atol=1e-12)
    assert np.linalg.det(V) == pytest.approx(1.0)
    sym = principal_axes(sp.diag(a, b, c))
    assert sym.moments == (a, b, c)
    with pytest.raises(ValidationError, match="symbolic"):
        principal_axes(sp.Matrix([[a, 1, 0], [1, a, 0], [0, 0, a]]))


def test_radius_of_gyration_ellipsoid_and_energy() -> None:
    cyl = cylinder(1, 1)
    k = radius_of_gyration(cyl.inertia, cyl.mass, [0, 0, 1])
    assert k == sp.sqrt(2) / 2
    semi, _axes = inertia_ellipsoid_axes(cyl.inertia)
    # distance to the ellipsoid along n is sqrt(a)/(sqrt(M) k_n) (eq. 8.79)
    assert sp.simplify(semi[2] - 1 / (sp.sqrt(cyl.mass) * k)) == 0
    w = sp.Matrix(sp.symbols("w1:4"))
    T = kinetic_energy(cyl.mass, [0, 0, 0], cyl.inertia, w)
    assert sp.expand(T - (w.T * cyl.inertia * w)[0] / 2) == 0
    assert kinetic_energy(3, [1, 2, 2], sp.zeros(3, 3), [0, 0, 0]) == sp.Rational(27, 2)


def test_singular_and_unphysical_inertia() -> None:
    rod = MassProperties(1, [0, 0, 0], sp.diag(1, 1, 0))  # a thin rod is physical
    with pytest.raises(ValidationError, match="positive principal moments"):
        inertia_ellipsoid_axes(rod.inertia)
    with pytest.raises(ValidationError, match="symmetric"):
        check_inertia([[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValidationError, match="non-negative"):
        check_inertia(np.diag([-1.0, 1.0, 1.0]))
    with pytest.raises(ShapeError):
        check_inertia(np.eye(2))
    with pytest.raises(ValidationError, match="positive mass"):
        MassProperties(0, [0, 0, 0], sp.eye(3))
    with pytest.raises(ValidationError, match="at least one"):
        composite([])
