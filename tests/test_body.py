"""The one rigid-body type: mass properties from shapes, frames, validation."""

from __future__ import annotations

import numpy as np
import pytest

from mechmanip import Contact, RigidBody
from mechmanip.errors import ShapeError, ValidationError
from mechmanip.geometry import Box, Disc, PointSet, Polygon, Sphere


def test_from_shape_uses_the_shapes_mass_properties() -> None:
    tri = Polygon([[0, 0], [3, 0], [0, 3]])
    b = RigidBody.from_shape(tri, density=2.0, mu=0.4, name="tri")
    assert b.mass == pytest.approx(2.0 * 4.5)
    np.testing.assert_allclose(b.com, [1.0, 1.0])
    assert b.moment == pytest.approx(tri.inertia(b.mass))
    assert (b.mu, b.name, b.dim) == (0.4, "tri", 2)


def test_points_and_faces_are_relative_to_the_centre_of_mass() -> None:
    shape = Polygon.rectangle(2.0, 1.0, center=[10.0, 5.0])
    b = RigidBody.from_shape(shape, mass=1.0)
    np.testing.assert_allclose(b.points, shape.vertices - [10.0, 5.0])
    f = b.faces()
    ref = Polygon.rectangle(2.0, 1.0).faces()
    np.testing.assert_allclose(f.offset, ref.offset, atol=1e-12)
    np.testing.assert_allclose(f.lower, ref.lower, atol=1e-12)
    np.testing.assert_allclose(f.upper, ref.upper, atol=1e-12)


def test_spatial_faces_shift_with_the_centre_of_mass() -> None:
    box = Box([1.0, 2.0, 3.0], center=[4.0, -2.0, 7.0])
    b = RigidBody.from_shape(box, mass=6.0)
    ref = RigidBody.box([1.0, 2.0, 3.0], mass=6.0)
    np.testing.assert_allclose(b.points, ref.points)
    np.testing.assert_allclose(b.faces().offset, ref.faces().offset, atol=1e-12)
    np.testing.assert_allclose(b.faces().lower, ref.faces().lower, atol=1e-12)
    np.testing.assert_allclose(b.inertia, ref.inertia)


def test_builders_match_closed_forms() -> None:
    assert RigidBody.disc(0.5, mass=2.0).moment == pytest.approx(0.25)
    assert RigidBody.disc(0.5).radius == 0.5
    np.testing.assert_allclose(RigidBody.sphere(1.0, mass=5.0).inertia, 2.0 * np.eye(3))
    assert RigidBody.planar_box(1.0, 1.0, mass=6.0).moment == pytest.approx(1.0)
    assert RigidBody.polygon([[0, 0], [2, 0], [2, 2], [0, 2]], mass=3.0).moment == pytest.approx(
        3.0 * 8.0 / 12.0
    )
    assert RigidBody.from_shape(Sphere(2.0), density=1.0).mass == pytest.approx(
        4.0 / 3.0 * np.pi * 8.0
    )
    assert RigidBody.from_shape(Disc(1.0), mass=1.0).points.shape == (1, 2)


def test_mass_matrix_planar_and_spatial() -> None:
    b = RigidBody(2.0, 0.5, com=[1.0, -1.0])
    d = b.mass_matrix()
    # power-invariant: the kinetic energy of a twist about the origin equals
    # 1/2 (m |v_c|^2 + I w^2) with v_c the velocity of the centre of mass
    t = np.array([0.3, -0.2, 0.7])
    vc = t[:2] + t[2] * np.array([1.0, 1.0])  # omega x c for c = (1, -1): (-w cy, w cx)
    assert 0.5 * t @ d @ t == pytest.approx(0.5 * (2.0 * vc @ vc + 0.5 * 0.7**2))
    np.testing.assert_allclose(d, d.T)
    s = RigidBody.box([1.0, 1.0, 1.0], mass=6.0).mass_matrix()
    np.testing.assert_allclose(np.diag(s), [1, 1, 1, 6, 6, 6])


def test_body_without_shape_is_a_point_mass_with_contacts() -> None:
    rod = RigidBody(1.0, 1.0 / 3.0, contacts=[Contact([0, -1], [0, 1], mu=0.5)])
    assert rod.points.shape == (1, 2) and rod.radius == 0.0 and rod.faces().count == 0
    assert rod.with_contacts([]).contacts == ()
    assert rod.radius_of_gyration == pytest.approx(np.sqrt(1 / 3))


@pytest.mark.parametrize(
    ("args", "kwargs", "error"),
    [
        ((0.0, 1.0), {}, ValidationError),
        ((1.0, -1.0), {}, ValidationError),
        ((1.0, np.eye(2)), {}, ValidationError),
        ((1.0, [[1.0, 0.5, 0], [0, 1.0, 0], [0, 0, 1.0]]), {}, ValidationError),
        ((1.0, np.diag([1.0, 1.0, -1.0])), {}, ValidationError),
        ((1.0, 1.0, Box([1, 1, 1])), {}, ShapeError),
        ((1.0, 1.0), {"contacts": [Contact([0, 0, 0], [0, 0, 1])]}, ShapeError),
        ((1.0, 1.0), {"contacts": Contact([0, 0], [0, 1])}, ValidationError),
        ((1.0, 1.0), {"contacts": ["x"]}, ValidationError),
        ((1.0, 1.0, "square"), {}, ValidationError),
        ((1.0, 1.0), {"com": [0, 0, 0]}, ValidationError),
        ((1.0, 1.0), {"mu": -0.1}, ValidationError),
        ((1.0, 1.0), {"name": 3}, ValidationError),
    ],
)
def test_bad_bodies_are_refused(args: tuple, kwargs: dict, error: type) -> None:
    with pytest.raises(error):
        RigidBody(*args, **kwargs)


def test_from_shape_needs_mass_or_density_and_a_solid() -> None:
    with pytest.raises(ValidationError):
        RigidBody.from_shape(Disc(1.0))
    with pytest.raises(ValidationError):
        RigidBody.from_shape(Disc(1.0), mass=1.0, density=1.0)
    with pytest.raises(ValidationError, match="point set"):
        RigidBody.from_shape(PointSet([[0, 0]]), mass=1.0)  # type: ignore[arg-type]


def test_spatial_moment_is_refused_and_bodies_are_frozen() -> None:
    b = RigidBody.box([1.0, 2.0, 3.0])
    with pytest.raises(ValidationError):
        _ = b.moment
    with pytest.raises(ValueError):
        b.inertia[0, 0] = 3.0
    assert b == RigidBody.box([1.0, 2.0, 3.0])
