"""Exact mass properties of the model's shapes against the numeric model (Mason 2001, 8.6)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mechmanip import RigidBody
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Box, Disc, PointSet, Polygon, Sphere
from mechmanip.symbolic.inertia import MassProperties, box, polygonal_prism
from mechmanip.symbolic.shape_inertia import disc_lamina, polygon_lamina, shape_mass_properties


def _agree(exact: MassProperties, numeric: RigidBody) -> None:
    body = exact.to_body()
    assert body.dim == numeric.dim and body.shape is numeric.shape
    assert body.mass == pytest.approx(numeric.mass, rel=1e-12)
    np.testing.assert_allclose(body.com, numeric.com, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(body.inertia, numeric.inertia, rtol=1e-12, atol=1e-12)


def test_exact_equals_numeric_for_boxes_polygons_discs_spheres(rng: np.random.Generator) -> None:
    for _ in range(4):
        density = round(float(rng.uniform(0.5, 3.0)), 3)
        shapes = [
            Box(rng.uniform(0.2, 3.0, 3).round(3), rng.uniform(-1, 1, 3).round(3)),
            Sphere(round(float(rng.uniform(0.2, 2.0)), 3), rng.uniform(-1, 1, 3).round(3)),
            Disc(round(float(rng.uniform(0.2, 2.0)), 3), rng.uniform(-1, 1, 2).round(3)),
            Polygon.regular(int(rng.integers(3, 8)), 1.5, (0.25, -0.5)),
            Polygon(rng.uniform(-2, 2, (3, 2)).round(2)),
        ]
        for shape in shapes:
            exact = shape_mass_properties(shape, density=sp.nsimplify(density, rational=True))
            _agree(exact, RigidBody.from_shape(shape, density=density))


def test_non_convex_polygon_and_the_prism_agree() -> None:
    ell = Polygon([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (0, 2)])
    assert not ell.is_convex
    exact = shape_mass_properties(ell)
    assert exact.mass == 4
    assert list(exact.center) == [sp.Rational(5, 4), sp.Rational(3, 4), 0]
    _agree(exact, RigidBody.from_shape(ell, density=1.0))
    assert exact.inertia[2, 2] == pytest.approx(ell.second_moment(), rel=1e-14)
    # the lamina's in-plane moments are the thin limit of the prism's (per unit height)
    prism = polygonal_prism([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (0, 2)], 1)
    assert prism.inertia[2, 2] == exact.inertia[2, 2]
    assert prism.center[:2, 0] == exact.center[:2, 0]


def test_symbolic_dimensions_stay_symbolic() -> None:
    a, b, R = sp.symbols("a b R", positive=True)
    rect = polygon_lamina([(-a / 2, -b / 2), (a / 2, -b / 2), (a / 2, b / 2), (-a / 2, b / 2)])
    assert rect.mass == a * b and rect.center == sp.ImmutableMatrix([0, 0, 0])
    assert sp.simplify(rect.inertia[2, 2] - a * b * (a**2 + b**2) / 12) == 0
    # the lamina is the planar section of the box: same Izz per unit thickness
    assert sp.simplify(rect.inertia[2, 2] - box(a, b, 1).inertia[2, 2]) == 0
    d = disc_lamina(R, density=2)
    assert d.mass == 2 * sp.pi * R**2 and d.inertia[2, 2] == d.mass * R**2 / 2
    with pytest.raises(ValidationError, match="symbols"):
        d.to_body()


def test_bad_shapes() -> None:
    with pytest.raises(ValidationError, match="point set"):
        shape_mass_properties(PointSet([[0.0, 0.0], [1.0, 0.0]]))  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="counter-clockwise"):
        polygon_lamina([(0, 0), (0, 1), (1, 0)])
    with pytest.raises(ShapeError):
        polygon_lamina([(0, 0), (1, 0)])
    with pytest.raises(ValidationError, match="radius"):
        disc_lamina(-1)
